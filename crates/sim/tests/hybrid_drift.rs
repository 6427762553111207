//! Hybrid against online over the whole flange climb (Sugiyama & Suda 2009, Sec. 4) in
//! variants of speed and initial yaw, with the default hybrid rule (per-wheel switching, table
//! seeding, tread Newton correction).
//!
//! The reference is the online mode (nodal detection plus Newton at every evaluation). The
//! hybrid's table points are corrected by Newton on Eq. 5 on the tread and searched by Newton
//! on-line elsewhere, so both modes use the same Eq. 5 points up to Newton's 1e-12 tolerance.
//! Achieved (`cargo run --release -p wheelrail-sim --example hybrid_drift`, after the contact
//! element moved into core, issue 12), max |dy| and |dz| over the six variants: 4.1e-14 m
//! (ψ0 = +20 mrad), the others 3e-16 to 3.3e-14 m. Bound 1e-12 m: twenty times the worst, the size of Newton's
//! tolerance, and far below the 0.05 mm. Without the tread correction the same
//! variants drift by 3.6e-7 to 7.8e-6 m.
//!
//! Until the nodal search took each yawed wheel circle at its contact-locus point
//! (`wheelrail_core::search::nodal`), μ = 0.3 drifted by 0.54 mm and ψ0 = +20 mrad by
//! 0.07 mm: the online run's nodal detection missed flange overlaps of up to 55 µm at 45 mrad
//! of yaw that the hybrid's Newton from the table point found.

use std::sync::Arc;

use wheelrail_sim::scenario::{FlangeClimbParams, flange_climb_with};
use wheelrail_sim::{ContactMode, generate_table, geometry, simulate};

/// Bound on max |dy| and max |dz| \[m\] (see the module docs).
const BOUND: f64 = 1e-12;

#[test]
fn hybrid_stays_on_the_online_trajectory_in_speed_friction_and_yaw_variants() {
    let d = FlangeClimbParams::default();
    // speed and initial yaw do not change the profiles or the track: one table serves all
    let cfg0 = flange_climb_with(&d).unwrap();
    let geom = geometry(&cfg0).unwrap();
    let table = Arc::new(generate_table(&geom, &cfg0, false).unwrap());
    // friction does not change the table either
    for (name, speed, friction, yaw0) in [
        ("defaults", d.speed, d.friction, 0.0),
        ("4 m/s", 4.0, d.friction, 0.0),
        ("12 m/s", 12.0, d.friction, 0.0),
        ("mu 0.3", d.speed, 0.3, 0.0),
        ("yaw +20 mrad", d.speed, d.friction, 0.02),
        ("yaw -20 mrad", d.speed, d.friction, -0.02),
    ] {
        let p = FlangeClimbParams {
            speed,
            friction,
            ..d
        };
        let mut cfg = flange_climb_with(&p).unwrap();
        cfg.initial.yaw = yaw0;
        let o = simulate(&cfg, ContactMode::Online, 0.2, Some(table.clone())).unwrap();
        let h = simulate(&cfg, ContactMode::Hybrid, 0.2, Some(table.clone())).unwrap();
        assert_eq!(o.len(), h.len());
        let max = |a: &[f64], b: &[f64]| {
            a.iter()
                .zip(b)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max)
        };
        let (dy, dz) = (max(&o.y, &h.y), max(&o.z, &h.z));
        eprintln!(
            "{name}: max |dy| = {dy:.2e} m, max |dz| = {dz:.2e} m, on-line share {:.3}",
            h.stats.online_share()
        );
        assert!(dy < BOUND && dz < BOUND, "{name}: dy {dy}, dz {dz}");
        // and the hybrid did leave work to the table
        assert!(h.stats.online_share() < 0.9, "{name}");
    }
}
