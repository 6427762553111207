//! On the tread the hybrid mode takes its contact points from the table, and its forces must
//! be those of the on-line search (issue 7: "the same forces to 0.1 %").
//!
//! States come from on-line runs on the Manchester track (S1002/UIC60 1:40, 1435/1360 mm,
//! r0 = 0.46 m, the default 241 x 21 table over y = ±12 mm, yaw = ±20 mrad), started at rest
//! at several lateral shifts and yaw angles so that the contact points sweep the treads (the
//! contact angles stay below the 5 deg switching threshold, checked). At each state the
//! hybrid and the online `WheelsetContact::evaluate` are compared. The reference is the online
//! evaluation (Newton on Eq. 5 at the actual pose); the tolerance is the 0.1 %:
//! - per wheel, the normal force of the loaded patch, relative to itself;
//! - per wheel, the total contact force vector (normal plus creep forces), relative to its
//!   magnitude;
//! - the wheelset's total contact force, relative to its magnitude, and the moment about the
//!   wheelset centre, relative to |F| times 0.75 m (the half distance between the contacts: the
//!   moment is a small difference of the two wheels' large moments, so its own size is no
//!   scale).

mod common;

use std::sync::Arc;

use nalgebra::Vector3;
use wheelrail_core::contact::{ContactForces, WheelsetContact};
use wheelrail_core::units::Side;
use wheelrail_sim::model::{self, State, idx};
use wheelrail_sim::simulation::{Simulation, generate_table, geometry};
use wheelrail_sim::{ContactMode, SimConfig, TableSpec};

/// Relative tolerance of issue 7, for the table path without the tread correction
/// (`tread_newton = false`; achieved 7.0e-4, so this is at the edge: regression value).
const TOL: f64 = 1e-3;
/// Relative tolerance with the default tread Newton correction: both modes then use the same
/// Eq. 5 point (Newton tolerance 1e-12); achieved 2.1e-11, bound about 5 times that.
const TOL_NEWTON: f64 = 1e-10;
/// Lever arm that scales the moment error \[m\]: half the distance between the contact points.
const ARM: f64 = 0.75;

fn manchester() -> SimConfig {
    let mut cfg = common::straight_track();
    cfg.table = TableSpec {
        y_min: -0.012,
        y_max: 0.012,
        ny: 241,
        yaw_max: 0.02,
        nyaw: 21,
    };
    cfg
}

/// Every 20th state of an on-line run from rest at (y0, yaw0), t in (0.01, 0.07] s.
fn states(cfg: &SimConfig, y0: f64, yaw0: f64) -> Vec<State> {
    let mut cfg = cfg.clone();
    cfg.initial.y = y0;
    cfg.initial.yaw = yaw0;
    let geom = geometry(&cfg).unwrap();
    let mut sim = Simulation::new(&cfg, ContactMode::Online, geom, None).unwrap();
    let mut out = Vec::new();
    let mut k = 0;
    while sim.t < 0.07 - 1e-12 {
        sim.step(0.07).unwrap();
        k += 1;
        if sim.t > 0.01 && k % 20 == 0 {
            out.push(sim.q);
        }
    }
    out
}

fn rel(a: Vector3<f64>, b: Vector3<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn hybrid_tread_forces_equal_online_to_a_tenth_of_a_percent() {
    let mut cfg = manchester();
    cfg.contact.hybrid.tread_newton = false;
    tread_forces(&cfg, TOL);
}

#[test]
fn with_the_tread_newton_correction_they_equal_online_to_round_off() {
    let cfg = manchester();
    assert!(cfg.contact.hybrid.tread_newton, "on by default");
    tread_forces(&cfg, TOL_NEWTON);
}

fn tread_forces(cfg: &SimConfig, tol: f64) {
    let cfg = cfg.clone();
    let geom = geometry(&cfg).unwrap();
    let table = Arc::new(generate_table(&geom, &cfg, false).unwrap());
    let mut hybrid = WheelsetContact::new(
        ContactMode::Hybrid,
        geom.clone(),
        Some(table.clone()),
        &cfg.contact,
    )
    .unwrap();
    let mut online =
        WheelsetContact::new(ContactMode::Online, geom.clone(), None, &cfg.contact).unwrap();
    let (mut sh, mut so) = (ContactForces::default(), ContactForces::default());
    let mut worst = [0.0f64; 4]; // normal force, wheel force, total force, moment
    let mut n = 0;
    for (y0, yaw0) in [
        (0.001, 0.0),
        (0.002, 0.0),
        (-0.0015, 0.0),
        (0.0015, 0.002),
        (-0.001, -0.003),
    ] {
        for q in states(&cfg, y0, yaw0) {
            let (pose, velocity) = (model::pose(&q), model::velocity(&q));
            hybrid.evaluate(&pose, &velocity, &mut sh).unwrap();
            online.evaluate(&pose, &velocity, &mut so).unwrap();
            let at = format!(
                "y0 = {y0}, yaw0 = {yaw0}, y = {:.3e} m, yaw = {:.3e}",
                q[idx::Y],
                q[idx::YAW]
            );
            // the test is about the table path: hybrid must have stayed off-line
            assert_eq!(sh.online, [false, false], "hybrid went on-line at {at}");
            for side in Side::BOTH {
                let (ph, po) = (sh.main_patch(side), so.main_patch(side));
                let (ph, po) = (ph.expect(&at), po.expect(&at));
                assert!(po.point.contact_angle.abs() < 5f64.to_radians(), "{at}");
                let e_n = (ph.normal_force - po.normal_force).abs() / po.normal_force;
                let e_w = rel(sh.wheel_force(side), so.wheel_force(side));
                assert!(e_n < tol, "{side:?} normal force off by {e_n:.2e} at {at}");
                assert!(e_w < tol, "{side:?} wheel force off by {e_w:.2e} at {at}");
                worst[0] = worst[0].max(e_n);
                worst[1] = worst[1].max(e_w);
            }
            let (fh, fo) = (Vector3::from(sh.force), Vector3::from(so.force));
            let e_f = rel(fh, fo);
            let e_m =
                (Vector3::from(sh.moment) - Vector3::from(so.moment)).norm() / (fo.norm() * ARM);
            assert!(e_f < tol, "total force off by {e_f:.2e} at {at}");
            assert!(
                e_m < tol,
                "moment off by {e_m:.2e} (of |F| x 0.75 m) at {at}"
            );
            worst[2] = worst[2].max(e_f);
            worst[3] = worst[3].max(e_m);
            n += 1;
        }
    }
    assert!(n >= 50, "only {n} states");
    eprintln!(
        "hybrid vs online on {n} tread states: max relative error of the normal force {:.2e}, \
         of a wheel's contact force {:.2e}, of the total force {:.2e}, of the moment (of |F| x \
         0.75 m) {:.2e}",
        worst[0], worst[1], worst[2], worst[3]
    );
}
