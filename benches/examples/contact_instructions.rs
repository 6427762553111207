//! Instruction counts of the contact element, for comparisons that machine load cannot spoil.
//!
//! Criterion's wall times on a shared 2-core machine drift by 10-30 % between runs; the number
//! of instructions an evaluation executes does not. This example repeats one `contact_eval`
//! case of `benches/contact.rs` (the same fixtures: the Manchester tread states or the
//! flange-climb states in the first flange contact, walked forward and back) or integrates the
//! whole 0.2 s flange climb, inside the function `timed_loop`, so that callgrind can count that
//! function alone:
//!
//! ```text
//! cargo build --release -p wheelrail-benches --example contact_instructions
//! valgrind --tool=callgrind --toggle-collect='*timed_loop*' \
//!     target/release/examples/contact_instructions CASE MODE N
//! ```
//! with `CASE` `tread` or `flange` (then `N` evaluations) or `run` (then the flange climb to
//! `N` ms in RK4 steps), `MODE` `online`, `offline` or `hybrid`. The count callgrind prints
//! (`Collected`) divided by `N` is the cost of one evaluation; a run takes 1-4 minutes, most of
//! it building the fixture under valgrind. The figures of `docs/performance.md` (issue 12)
//! were taken so, before and after the element moved to core.

use std::hint::black_box;

use wheelrail_core::contact::{ContactForces, WheelsetContact};
use wheelrail_sim::model::{self, State};
use wheelrail_sim::{ContactMode, SimConfig, Simulation};

/// `n` evaluations along `states`, forward and back.
#[inline(never)]
fn timed_loop(
    element: &mut WheelsetContact,
    states: &[State],
    n: usize,
    out: &mut ContactForces,
) -> f64 {
    let mut walk = wheelrail_benches::PingPong::new(states);
    let mut sum = 0.0;
    for _ in 0..n {
        let q = black_box(walk.next());
        element
            .evaluate(&model::pose(q), &model::velocity(q), out)
            .expect("evaluation");
        sum += out.force[2];
    }
    sum
}

/// RK4 steps of `sim` up to `t_end` \[s\].
#[inline(never)]
fn timed_loop_run(sim: &mut Simulation, t_end: f64) -> f64 {
    while sim.t < t_end - 1e-12 {
        sim.step(t_end).expect("step");
    }
    sim.q[model::idx::Y]
}

/// The flange-climb states in the first flange contact of the left wheel (contact angle over
/// 30 deg, loaded), as the `flange` fixture of `benches/contact.rs` takes them.
fn flange_states(cfg: &SimConfig) -> Vec<State> {
    let geom = wheelrail_sim::geometry(cfg).expect("geometry");
    let mut online =
        WheelsetContact::new(ContactMode::Online, geom, None, &cfg.contact).expect("element");
    let mut out = ContactForces::default();
    let mut states = Vec::new();
    for q in wheelrail_benches::run_states(cfg, 0.09, 0.2) {
        online
            .evaluate(&model::pose(&q), &model::velocity(&q), &mut out)
            .expect("evaluation");
        let on_flange = out.wheels[1]
            .iter()
            .any(|p| p.point.contact_angle > 30f64.to_radians() && p.normal_force > 0.0);
        if on_flange {
            states.push(q);
        } else if !states.is_empty() {
            break;
        }
    }
    states
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: contact_instructions tread|flange|run online|offline|hybrid N";
    let [_, case, mode, n] = args.as_slice() else {
        eprintln!("{usage}");
        std::process::exit(2);
    };
    let mode: ContactMode = mode.parse().unwrap_or_else(|e| {
        eprintln!("{e}\n{usage}");
        std::process::exit(2);
    });
    let n: usize = n.parse().unwrap_or_else(|e| {
        eprintln!("N: {e}\n{usage}");
        std::process::exit(2);
    });
    let cfg = match case.as_str() {
        "tread" => wheelrail_benches::manchester_config(),
        "flange" | "run" => wheelrail_sim::scenario::flange_climb().expect("scenario"),
        other => {
            eprintln!("unknown case {other:?}\n{usage}");
            std::process::exit(2);
        }
    };
    let geom = wheelrail_sim::geometry(&cfg).expect("geometry");
    let table = mode.uses_table().then(|| wheelrail_benches::table(&cfg));
    if case == "run" {
        let mut sim = Simulation::new(&cfg, mode, geom, table).expect("simulation");
        let y = timed_loop_run(&mut sim, n as f64 * 1e-3);
        println!("{case} {mode:?}: y = {y:e} m after {} steps", sim.steps().0);
        return;
    }
    let states = if case == "tread" {
        wheelrail_benches::run_states(&cfg, 0.05, 0.07)
    } else {
        flange_states(&cfg)
    };
    let mut element = WheelsetContact::new(mode, geom, table, &cfg.contact).expect("element");
    let mut out = ContactForces::default();
    // warm up: one pass forward (as the criterion bench does), then twice the states'
    // number forward and back
    let mut walk = wheelrail_benches::PingPong::new(&states);
    let warm = states
        .iter()
        .chain((0..2 * states.len()).map(|_| walk.next()));
    for q in warm {
        element
            .evaluate(&model::pose(q), &model::velocity(q), &mut out)
            .expect("evaluation");
    }
    let sum = timed_loop(&mut element, &states, n, &mut out);
    println!(
        "{case} {mode:?}: {n} evaluations over {} states, mean vertical force {:.6e} N",
        states.len(),
        sum / n as f64
    );
}
