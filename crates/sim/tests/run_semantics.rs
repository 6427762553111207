//! What a run promises (issue 11, "Simulation semantics"): it ends exactly at `t_end` for any
//! `output_dt`; its trajectory, contact seeds and counters do not depend on `output_dt`
//! (recording is not a step); step and sample limits give a named error before anything is
//! allocated.
//!
//! The expected values here are exact consequences of the specification (sample times
//! `k * output_dt`, then `t_end`; identical arithmetic for identical steps), not numbers from
//! earlier runs, so the comparisons are exact or at 1e-12.

mod common;

use std::sync::Arc;
use std::time::Instant;

use wheelrail_sim::integrate::Integrator;
use wheelrail_sim::model::idx;
use wheelrail_sim::simulation::{Simulation, generate_table, geometry};
use wheelrail_sim::{ContactMode, Results, SimConfig, SimError, scenario, simulate};

/// Runs `cfg` on-line to `t_end` and returns the simulation (its final state) and results.
fn online(cfg: &SimConfig, t_end: f64) -> (Simulation, Results) {
    let geom = geometry(cfg).unwrap();
    let mut sim = Simulation::new(cfg, ContactMode::Online, geom, None).unwrap();
    let mut res = Results::new(cfg, ContactMode::Online);
    sim.run(t_end, &mut res).unwrap();
    (sim, res)
}

#[test]
fn a_run_ends_exactly_at_t_end_for_any_output_dt() {
    // (t_end, output_dt, expected sample times): samples at k * output_dt below t_end, then
    // t_end itself (before the fix 0.2/0.09 stopped at 0.18 s and 0.001/0.09 took no step)
    let cases: [(f64, f64, Vec<f64>); 3] = [
        (0.2, 0.09, vec![0.0, 0.09, 2.0 * 0.09, 0.2]),
        (0.001, 0.09, vec![0.0, 0.001]),
        (0.2, 0.2, vec![0.0, 0.2]),
    ];
    for (t_end, out_dt, expected) in cases {
        let mut cfg = common::straight_track();
        cfg.initial.y = 0.002;
        cfg.output_dt = out_dt;
        let (sim, res) = online(&cfg, t_end);
        assert_eq!(res.t, expected, "t_end {t_end}, output_dt {out_dt}");
        assert_eq!(sim.t, t_end, "the simulation's own time is t_end");
        // the last sample is the final state of the run (no side step at t_end)
        assert_eq!(*res.y.last().unwrap(), sim.q[idx::Y]);
        assert_eq!(*res.z.last().unwrap(), sim.q[idx::Z]);
        // RK4 at dt = 1e-4: ceil(t_end / dt) steps, the last one cut at t_end
        let steps = (t_end / 1e-4 - 1e-9).ceil() as u64;
        assert_eq!(res.stats.steps, steps, "t_end {t_end}");
    }
    // the adaptive integrator lands on t_end too
    let mut cfg = common::straight_track();
    cfg.initial.y = 0.002;
    cfg.output_dt = 0.09;
    cfg.integrator = Integrator::Dopri5 {
        rtol: 1e-6,
        atol: 1e-9,
        max_dt: 1e-3,
        min_dt: 1e-10,
    };
    let (sim, res) = online(&cfg, 0.2);
    assert_eq!(res.t, vec![0.0, 0.09, 2.0 * 0.09, 0.2]);
    assert_eq!(sim.t, 0.2);
}

/// The state series of two runs at their common sample times (every `stride_a`-th sample of
/// `a`, every `stride_b`-th of `b`) agree to 1e-12 (m, rad, m/s, rad/s): the steps are the
/// same, so only the arithmetic of identical operations enters (in practice they are equal).
fn assert_same_trajectory(a: &Results, stride_a: usize, b: &Results, stride_b: usize, what: &str) {
    let n = (a.len() - 1) / stride_a;
    assert_eq!(n, (b.len() - 1) / stride_b, "{what}: sample counts");
    let series: [(&str, &Vec<f64>, &Vec<f64>); 7] = [
        ("x", &a.x, &b.x),
        ("y", &a.y, &b.y),
        ("z", &a.z, &b.z),
        ("roll", &a.roll, &b.roll),
        ("yaw", &a.yaw, &b.yaw),
        ("vy", &a.vy, &b.vy),
        ("pitch_rate", &a.pitch_rate, &b.pitch_rate),
    ];
    for i in 0..=n {
        let (ia, ib) = (i * stride_a, i * stride_b);
        assert_eq!(a.t[ia], b.t[ib], "{what}: sample times");
        for (name, sa, sb) in series {
            let d = (sa[ia] - sb[ib]).abs();
            assert!(
                d <= 1e-12,
                "{what}: {name} differs by {d} at t = {}",
                a.t[ia]
            );
        }
        // the recorded contact forces too: recording evaluated them with the same seeds
        for w in 0..2 {
            let (fa, fb) = (a.normal_force[ia][w], b.normal_force[ib][w]);
            assert!(
                (fa - fb).abs() <= 1e-9 * fa.abs().max(1.0),
                "{what}: normal force {fa} vs {fb} at t = {}",
                a.t[ia]
            );
            assert_eq!(a.online[ia][w], b.online[ib][w], "{what}: online flag");
        }
    }
}

#[test]
fn the_flange_climb_trajectory_does_not_depend_on_output_dt_in_any_mode() {
    let t_end = 0.15;
    let base = scenario::flange_climb().unwrap();
    let geom = geometry(&base).unwrap();
    let table = Arc::new(generate_table(&geom, &base, false).unwrap());
    for mode in ContactMode::ALL {
        let run = |out_dt: f64| {
            let mut cfg = base.clone();
            cfg.output_dt = out_dt;
            let mut sim = Simulation::new(&cfg, mode, geom.clone(), Some(table.clone())).unwrap();
            let mut res = Results::new(&cfg, mode);
            sim.run(t_end, &mut res).unwrap();
            (sim, res)
        };
        let (sim_a, a) = run(5e-4);
        let (sim_b, b) = run(1e-3);
        assert_same_trajectory(&a, 2, &b, 1, mode.name());
        // same final state, same contact seeds, same counters: recording left no trace
        assert_eq!(sim_a.t, t_end);
        assert_eq!(sim_a.q, sim_b.q, "{mode:?}: final state");
        assert_eq!(
            sim_a.system().contact().seeds(),
            sim_b.system().contact().seeds(),
            "{mode:?}: contact seeds at t_end"
        );
        assert_eq!(a.stats.steps, b.stats.steps);
        assert_eq!(a.stats.contact_evaluations, b.stats.contact_evaluations);
        assert_eq!(
            a.stats.online_wheel_evaluations,
            b.stats.online_wheel_evaluations
        );
        if mode == ContactMode::Hybrid {
            // an interval that is no multiple of the step: samples come from side steps,
            // and still the final state is the same
            let (sim_c, c) = run(3.3e-4);
            assert_eq!(sim_c.q, sim_a.q, "side steps changed the trajectory");
            assert_eq!(c.stats.contact_evaluations, a.stats.contact_evaluations);
            assert_eq!(*c.t.last().unwrap(), t_end);
            // a side-stepped sample lies on the trajectory: it matches the neighbouring
            // grid samples of run a to within what one 0.1 ms step moves (|vy| * dt)
            let i = c.t.iter().position(|&t| t > 0.12).unwrap();
            let j = a.t.iter().position(|&t| t >= c.t[i]).unwrap();
            let dy = (c.y[i] - a.y[j]).abs();
            let bound = a.vy[j].abs().max(c.vy[i].abs()) * (a.t[j] - c.t[i]) + 1e-9;
            assert!(
                dy <= 2.0 * bound,
                "side-step sample y {} vs {} ({dy} > 2 * {bound})",
                c.y[i],
                a.y[j]
            );
        }
    }
}

#[test]
fn runs_beyond_the_step_and_sample_limits_fail_at_once_with_a_named_error() {
    let cfg = common::straight_track();
    let quick = |cfg: &SimConfig, t_end: f64| {
        let start = Instant::now();
        let e = simulate(cfg, ContactMode::Online, t_end, None).unwrap_err();
        // up-front: no geometry is built; 1 s is generous for a check of a few numbers
        assert!(start.elapsed().as_secs_f64() < 1.0, "{e}");
        e
    };
    // t_end = 1e30: 2e33 samples at 5e-4 s
    let e = quick(&cfg, 1e30);
    assert!(
        matches!(
            e,
            SimError::Limit {
                setting: "SimConfig.max_samples",
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("10000000"), "{e}");
    // dt = 1e-15: 2e14 steps for 0.2 s
    let mut c = cfg.clone();
    c.integrator = Integrator::Rk4 { dt: 1e-15 };
    let e = quick(&c, 0.2);
    assert!(
        matches!(
            e,
            SimError::Limit {
                setting: "SimConfig.max_steps",
                ..
            }
        ),
        "{e}"
    );
    // output_dt = 1e-12: 2e11 samples
    let mut c = cfg.clone();
    c.output_dt = 1e-12;
    let e = quick(&c, 0.2);
    assert!(matches!(e, SimError::Limit { .. }), "{e}");
    // the limits are settable: 401 samples need max_samples >= 401
    let mut c = cfg.clone();
    c.max_samples = 400;
    assert!(c.check_run(0.2).is_err());
    c.max_samples = 401;
    assert_eq!(c.check_run(0.2).unwrap(), 401);
    // t_end itself: finite and > 0
    for t_end in [f64::NAN, f64::INFINITY, 0.0, -1.0] {
        let e = quick(&cfg, t_end);
        assert!(e.to_string().contains("t_end"), "{e}");
    }
}

#[test]
fn an_adaptive_run_stops_at_its_step_limit() {
    let mut cfg = common::straight_track();
    cfg.integrator = Integrator::Dopri5 {
        rtol: 1e-6,
        atol: 1e-9,
        max_dt: 1e-3,
        min_dt: 1e-10,
    };
    // 12 steps of max_dt would do (the up-front check passes), but the controller starts at
    // max_dt / 10 and grows at most 5x per step, so it needs more
    cfg.max_steps = 12;
    cfg.check_run(0.012).unwrap();
    let e = simulate(&cfg, ContactMode::Online, 0.012, None).unwrap_err();
    assert!(matches!(e, SimError::StepLimit { limit: 12, .. }), "{e}");
    assert!(e.to_string().contains("max_steps"), "{e}");
}

#[test]
fn limits_are_validated_and_old_json_gets_the_defaults() {
    let cfg = common::straight_track();
    let mut c = cfg.clone();
    c.max_steps = 0;
    assert!(c.validate().unwrap_err().to_string().contains("max_steps"));
    let mut c = cfg.clone();
    c.max_samples = 1;
    assert!(
        c.validate()
            .unwrap_err()
            .to_string()
            .contains("max_samples")
    );
    // a configuration written before the limits existed
    let mut v: serde_json::Value = serde_json::from_str(&cfg.to_json()).unwrap();
    let obj = v.as_object_mut().unwrap();
    obj.remove("max_steps");
    obj.remove("max_samples");
    let back = SimConfig::from_json(&v.to_string()).unwrap();
    assert_eq!(back.max_steps, 50_000_000);
    assert_eq!(back.max_samples, 10_000_000);
    assert_eq!(back, cfg);
}
