//! Whole-run benchmark: the paper's flange-climb example (Sugiyama & Suda 2009, Sec. 4) in each
//! contact mode, from one shared table, timed as users run it.
//!
//! ```text
//! cargo run --release -p wheelrail-sim --example bench_run [-- T_END [REPEATS]]
//! ```
//! (defaults: 0.2 s, 5 repeats; then optionally the hybrid rule `SWITCHING SEEDING
//! TREAD_NEWTON`, e.g. `wheelset previous false`, defaults `wheel table true`). For each mode it prints the median over the repeats of
//! - `simulate`: the wall time of [`simulate`] (what `wr.simulate` calls), i.e. the steps plus
//!   the recording of every output sample (one more contact evaluation and the true-penetration
//!   diagnostic, a full on-line search of both wheels, per sample), the figure in
//!   `Results::stats.wall_time`;
//! - `steps`: the integration alone ([`Simulation::step`] from the settled start), split at
//!   t = 0.1 s (tread phase before, the jump at 0.1025 s and the flange climb after);
//!
//! and the counters: steps, contact evaluations, the share of wheel evaluations done on-line,
//! fallbacks of the hybrid's seeded search to the full search. Then the hybrid and offline
//! trajectories against the online one (max |dy|, |dz|), and the table's generation time.
//! Single-threaded except the table (rayon, all cores).

use std::sync::Arc;
use std::time::Instant;

use wheelrail_core::contact::ContactStats;
use wheelrail_core::units::Side;
use wheelrail_sim::{
    ContactMode, Results, Simulation, generate_table, geometry, scenario, simulate,
};

/// One mode's figures (medians over the repeats).
struct ModeRun {
    mode: ContactMode,
    results: Results,
    simulate_wall: f64,
    steps_wall: f64,
    steps_wall_tread: f64,
    steps: u64,
    stats: ContactStats,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let t_end: f64 = args.next().map_or(0.2, |s| s.parse().expect("T_END [s]"));
    let repeats: usize = args.next().map_or(5, |s| s.parse().expect("REPEATS"));
    let t_split = 0.1f64.min(t_end);
    // optional hybrid rule: SWITCHING SEEDING TREAD_NEWTON (defaults: wheel table true)
    let mut cfg = scenario::flange_climb().expect("scenario");
    if let Some(s) = args.next() {
        cfg.contact.hybrid.switching = s.parse().expect("SWITCHING: wheel | wheelset");
    }
    if let Some(s) = args.next() {
        cfg.contact.hybrid.seeding = s.parse().expect("SEEDING: table | previous");
    }
    if let Some(s) = args.next() {
        cfg.contact.hybrid.tread_newton = s.parse().expect("TREAD_NEWTON: true | false");
    }
    let cfg = cfg;
    let geom = geometry(&cfg).expect("geometry");
    let t0 = Instant::now();
    let table = Arc::new(generate_table(&geom, &cfg, false).expect("table"));
    let table_time = t0.elapsed().as_secs_f64();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());

    let mut runs = Vec::new();
    for mode in [
        ContactMode::Online,
        ContactMode::Offline,
        ContactMode::Hybrid,
    ] {
        let (mut sim_walls, mut step_walls, mut tread_walls) = (vec![], vec![], vec![]);
        let mut last = None;
        for _ in 0..repeats.max(1) {
            // as users run it
            let res = simulate(&cfg, mode, t_end, Some(table.clone())).expect("run");
            sim_walls.push(res.stats.wall_time);
            // the integration alone
            let mut sim =
                Simulation::new(&cfg, mode, geom.clone(), Some(table.clone())).expect("simulation");
            let start = Instant::now();
            let mut tread = None;
            while sim.t < t_end - 1e-12 {
                let stop = if sim.t < t_split - 1e-12 {
                    t_split
                } else {
                    t_end
                };
                sim.step(stop).expect("step");
                if tread.is_none() && sim.t >= t_split - 1e-12 {
                    tread = Some(start.elapsed().as_secs_f64());
                }
            }
            step_walls.push(start.elapsed().as_secs_f64());
            tread_walls.push(tread.unwrap_or(0.0));
            last = Some((res, sim.steps().0, *sim.system().contact().stats()));
        }
        let (results, steps, stats) = last.expect("one run");
        runs.push(ModeRun {
            mode,
            results,
            simulate_wall: median(sim_walls),
            steps_wall: median(step_walls),
            steps_wall_tread: median(tread_walls),
            steps,
            stats,
        });
    }

    println!(
        "flange climb, t_end = {t_end} s, RK4 dt = {:?}, {} output samples, medians of {} runs",
        cfg.integrator,
        runs[0].results.len(),
        repeats.max(1)
    );
    println!(
        "table {:?} generated in {table_time:.2} s on {threads} threads",
        table.shape()
    );
    println!(
        "{:8} {:>6} {:>7} {:>7} {:>11} {:>5} | {:>10} {:>9} | {:>9} {:>9} {:>9} {:>8} {:>8} {:>7} {:>7}",
        "mode",
        "steps",
        "evals",
        "online",
        "R / L",
        "fallb",
        "simulate",
        "x online",
        "steps",
        "t<0.1s",
        "t>0.1s",
        "us/step",
        "us/eval",
        "x real",
        "x onl."
    );
    let online_sim = runs[0].simulate_wall;
    let online_steps = runs[0].steps_wall;
    for r in &runs {
        println!(
            "{:8} {:>6} {:>7} {:>7.3} {:>5.3}/{:>5.3} {:>5} | {:>8.4} s {:>9.2} | {:>7.4} s {:>7.4} s {:>7.4} s {:>8.2} {:>8.2} {:>7.1} {:>7.2}",
            r.mode.name(),
            r.steps,
            r.stats.contact_evaluations,
            r.stats.online_wheel_evaluations as f64
                / (2 * r.stats.contact_evaluations.max(1)) as f64,
            r.stats.online_share(Side::Right),
            r.stats.online_share(Side::Left),
            r.stats.fallbacks,
            r.simulate_wall,
            online_sim / r.simulate_wall,
            r.steps_wall,
            r.steps_wall_tread,
            r.steps_wall - r.steps_wall_tread,
            r.steps_wall / r.steps as f64 * 1e6,
            r.steps_wall / r.stats.contact_evaluations as f64 * 1e6,
            t_end / r.steps_wall,
            online_steps / r.steps_wall,
        );
    }
    let online = &runs[0].results;
    for r in &runs[1..] {
        let h = &r.results;
        let n = h.len().min(online.len());
        let dy = (0..n)
            .map(|i| (h.y[i] - online.y[i]).abs())
            .fold(0.0, f64::max);
        let dz = (0..n)
            .map(|i| (h.z[i] - online.z[i]).abs())
            .fold(0.0, f64::max);
        println!(
            "{} vs online: max |dy| = {:.3e} m, max |dz| = {:.3e} m",
            r.mode.name(),
            dy,
            dz
        );
    }
    println!(
        "hybrid rule: switching {}, seeding {}, tread Newton {}; tread corrections {} ({} kept the table point)",
        cfg.contact.hybrid.switching.name(),
        cfg.contact.hybrid.seeding.name(),
        cfg.contact.hybrid.tread_newton,
        runs[2].stats.tread_corrections,
        runs[2].stats.tread_correction_failures
    );
    println!(
        "columns: online = share of wheel evaluations done on-line, R / L = the same per wheel, fallb = seeded searches that fell \
         back to the full search, simulate = wall time of simulate() with recording, steps = the \
         integration alone (split at t = {t_split} s), x real = simulated time / steps wall time, \
         x online = online time / this mode's time"
    );
}
