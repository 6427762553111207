//! Static equilibrium on the rails and free flight (contact off): exact balances the model must
//! keep, whatever the contact mode.

mod common;

use std::sync::Arc;

use wheelrail_sim::integrate::Integrator;
use wheelrail_sim::model::{State, angular_momentum, idx, kinetic_energy};
use wheelrail_sim::simulation::{Simulation, generate_table, geometry};
use wheelrail_sim::{ContactMode, Results};

#[test]
fn centred_wheelset_at_rest_carries_load_and_weight() {
    // Newton's second law in the vertical: at rest the normal forces carry m g + load (0.1 %).
    // The run starts from the static settle and rolls for 20 ms at 6 m/s on straight track.
    let cfg = common::straight_track();
    let geom = geometry(&cfg).unwrap();
    let table = Arc::new(generate_table(&geom, &cfg, false).unwrap());
    let weight = cfg.body.mass * cfg.gravity + cfg.vertical_load;
    for mode in ContactMode::ALL {
        let mut sim = Simulation::new(&cfg, mode, geom.clone(), Some(table.clone())).unwrap();
        let mut res = Results::new(&cfg, mode);
        sim.run(0.02, &mut res).unwrap();
        for i in 0..res.len() {
            let fz = res.vertical_force[i][0] + res.vertical_force[i][1];
            assert!(
                (fz / weight - 1.0).abs() < 1e-3,
                "{mode:?} t={}: {fz} vs {weight}",
                res.t[i]
            );
            // symmetric: each wheel half of it, and the wheelset stays centred
            assert!((res.vertical_force[i][0] / res.vertical_force[i][1] - 1.0).abs() < 1e-3);
            assert!(
                res.y[i].abs() < 1e-6 && res.yaw[i].abs() < 1e-6,
                "{mode:?} drifted"
            );
        }
    }
}

fn lifted_state(cfg: &wheelrail_sim::SimConfig) -> State {
    let mut q = State::zeros();
    q[idx::Z] = 0.05; // 50 mm above the rest position: no contact
    q[idx::VX] = cfg.speed;
    q[idx::VY] = 0.2;
    q[idx::VZ] = 0.1;
    q[idx::YAW_RATE] = 0.3;
    q[idx::ROLL_RATE] = -0.2;
    q[idx::PITCH_RATE] = cfg.speed / 0.46;
    q
}

#[test]
fn free_flight_conserves_energy_and_momentum() {
    // Contact off (wheelset lifted), no springs, no gravity or load: kinetic energy, linear and
    // angular momentum are constants of the motion; RK4 at 1e-4 s keeps them to ~1e-9.
    let mut cfg = common::straight_track();
    cfg.gravity = 0.0;
    cfg.vertical_load = 0.0;
    cfg.suspension.kx = 0.0;
    cfg.suspension.ky = 0.0;
    cfg.integrator = Integrator::Rk4 { dt: 1e-4 };
    let geom = geometry(&cfg).unwrap();
    let q0 = lifted_state(&cfg);
    let mut sim = Simulation::with_state(&cfg, ContactMode::Online, geom, None, q0).unwrap();
    let e0 = kinetic_energy(&cfg.body, &q0);
    let f0 = sim
        .system()
        .contact()
        .geometry()
        .frame(&wheelrail_sim::model::pose(&q0));
    let l0 = angular_momentum(&cfg.body, &q0, &f0);
    for _ in 0..500 {
        sim.step(1.0).unwrap();
    }
    let q = sim.q;
    let e = kinetic_energy(&cfg.body, &q);
    let fr = sim
        .system()
        .contact()
        .geometry()
        .frame(&wheelrail_sim::model::pose(&q));
    let l = angular_momentum(&cfg.body, &q, &fr);
    assert!(((e - e0) / e0).abs() < 1e-9, "energy {e0} -> {e}");
    assert!(
        (l - l0).norm() / l0.norm() < 1e-9,
        "angular momentum {l0:?} -> {l:?}"
    );
    for i in 6..9 {
        assert!(
            (q[i] - q0[i]).abs() < 1e-12,
            "linear momentum component {i}"
        );
    }
    assert!(
        sim.system()
            .contact_state()
            .wheels
            .iter()
            .all(|w| w.is_empty())
    );
}

#[test]
fn free_fall_converts_potential_to_kinetic_energy() {
    // With gravity and load on and contact off, d(KE)/dt = (m g + load) * (-vz): after 20 ms
    // of fall the energy balance holds to the integrator's accuracy.
    let mut cfg = common::straight_track();
    cfg.suspension.kx = 0.0;
    cfg.suspension.ky = 0.0;
    let geom = geometry(&cfg).unwrap();
    let mut q0 = lifted_state(&cfg);
    q0[idx::Z] = 0.08;
    let mut sim = Simulation::with_state(&cfg, ContactMode::Online, geom, None, q0).unwrap();
    for _ in 0..200 {
        sim.step(1.0).unwrap();
    }
    let w = cfg.body.mass * cfg.gravity + cfg.vertical_load;
    let total = |q: &State| kinetic_energy(&cfg.body, q) + w * q[idx::Z];
    let (a, b) = (total(&q0), total(&sim.q));
    assert!(((b - a) / a).abs() < 1e-9, "{a} -> {b}");
}
