//! The paper's flange-climb example (Sugiyama & Suda 2009, Sec. 4, Fig. 7-9) in all three
//! contact modes, from one shared contact table.
//!
//! The reference for the hybrid mode is the online mode (the independent method: nodal
//! detection plus Newton every evaluation); the paper gives the qualitative behaviour (jump to
//! the flange near 0.105 s, climb, contact angle up to the 65 deg flange angle).

use std::sync::{Arc, OnceLock};

use wheelrail_sim::config::Switching;
use wheelrail_sim::simulation::{generate_table, geometry};
use wheelrail_sim::{ContactMode, Results, scenario, simulate};

fn runs() -> &'static [Results; 3] {
    static RUNS: OnceLock<[Results; 3]> = OnceLock::new();
    RUNS.get_or_init(|| {
        let cfg = scenario::flange_climb().unwrap();
        let geom = geometry(&cfg).unwrap();
        let table = Arc::new(generate_table(&geom, &cfg, false).unwrap());
        ContactMode::ALL.map(|m| simulate(&cfg, m, 0.2, Some(table.clone())).unwrap())
    })
}

const LEFT: usize = 1;

fn max_of(v: impl Iterator<Item = f64>) -> f64 {
    v.filter(|x| x.is_finite())
        .fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn hybrid_follows_the_online_trajectory() {
    let [online, _, hybrid] = runs();
    assert_eq!(online.len(), hybrid.len());
    let dy = max_of((0..online.len()).map(|i| (online.y[i] - hybrid.y[i]).abs()));
    let dz = max_of((0..online.len()).map(|i| (online.z[i] - hybrid.z[i]).abs()));
    eprintln!(
        "hybrid vs online: max |dy| = {:.2e} m, max |dz| = {:.2e} m",
        dy, dz
    );
    // With the default rule (per-wheel switching, table seeding, tread Newton correction)
    // both modes use the same Eq. 5 points, to Newton's 1e-12 tolerance: achieved 5.5e-15 m
    // and 1.1e-14 m (round-off); the bound is the Newton tolerance. (Without the tread
    // correction: 5.7e-7 m and 1.1e-6 m.)
    assert!(dy < 1e-12, "max |dy| = {dy} m");
    assert!(dz < 1e-12, "max |dz| = {dz} m");
    // and it was cheaper: a share of its wheel evaluations stayed on the table. Achieved
    // 0.533 (right 0.563, left 0.503); regression value of this code, bounds +-0.07: the
    // left wheel is on its flange for the second half of the run, the right on its flange
    // tip from 0.088 s, both on the table before.
    let share = hybrid.stats.online_share();
    assert!(share > 0.46 && share < 0.60, "on-line share {share}");
}

#[test]
fn hybrid_follows_online_in_a_variant_with_flights() {
    // Right rail 3 mm from the flange tip, 7 m/s: the wheelset flies off the left flange and
    // lands again several times. With the table's points taken only while the pose is near
    // the table's rigid pose (pose tolerance), the hybrid stays on the online trajectory.
    use wheelrail_sim::scenario::{FlangeClimbParams, flange_climb_with};
    let cfg = flange_climb_with(&FlangeClimbParams {
        speed: 7.0,
        tip_offset: 0.003,
        ..FlangeClimbParams::default()
    })
    .unwrap();
    let geom = geometry(&cfg).unwrap();
    let table = Arc::new(generate_table(&geom, &cfg, false).unwrap());
    let o = simulate(&cfg, ContactMode::Online, 0.2, Some(table.clone())).unwrap();
    let h = simulate(&cfg, ContactMode::Hybrid, 0.2, Some(table)).unwrap();
    let dy = max_of((0..o.len()).map(|i| (o.y[i] - h.y[i]).abs()));
    let dz = max_of((0..o.len()).map(|i| (o.z[i] - h.z[i]).abs()));
    eprintln!("variant: max |dy| = {dy:.2e} m, max |dz| = {dz:.2e} m");
    // achieved 6.0e-6 m and 5.2e-6 m (the landings: first touches found at different
    // stages by the two searches); bound about 3 times that
    assert!(dy < 2e-5 && dz < 2e-5, "dy {dy}, dz {dz}");
}

#[test]
fn the_wheel_rule_takes_one_wheel_online_at_a_time() {
    // The paper's rule (Sec. 3.3, the default `switching = "wheel"`): each wheel leaves the
    // table on its own trigger. In the climb the right wheel rides its flange tip (above the
    // 5 deg threshold from about 0.088 s) while the left one is still on its tread, and the
    // left wheel's flight phases leave it off its rail while the right is on the table: there
    // are samples with exactly one wheel on-line. Under `"wheelset"` there are none, by
    // construction.
    let [_, _, h] = runs();
    assert_eq!(
        scenario::flange_climb().unwrap().contact.hybrid.switching,
        Switching::Wheel
    );
    let one = |r: &Results| r.online.iter().filter(|o| o[0] != o[1]).count();
    let right_only = h.online.iter().filter(|o| o[0] && !o[1]).count();
    eprintln!(
        "wheel rule: {} of {} samples with one wheel on-line ({} right only)",
        one(h),
        h.len(),
        right_only
    );
    assert!(one(h) > 0);
    let mut cfg = scenario::flange_climb().unwrap();
    cfg.contact.hybrid.switching = Switching::Wheelset;
    let geom = geometry(&cfg).unwrap();
    let table = Arc::new(generate_table(&geom, &cfg, false).unwrap());
    let w = simulate(&cfg, ContactMode::Hybrid, 0.2, Some(table)).unwrap();
    assert_eq!(one(&w), 0);
}

#[test]
fn hybrid_climbs_the_flange_after_the_jump() {
    let [_, _, h] = runs();
    let jump = (0..h.len())
        .find(|&i| h.contact_angle[i][LEFT] > 30f64.to_radians())
        .map(|i| h.t[i])
        .expect("no jump to the flange");
    eprintln!("jump to the flange at {jump} s (paper: about 0.105 s)");
    assert!((jump - 0.105).abs() < 0.01, "jump at {jump} s");
    let angle = max_of(h.contact_angle.iter().map(|a| a[LEFT]));
    assert!(
        angle > 60f64.to_radians(),
        "max contact angle {} deg",
        angle.to_degrees()
    );
    let z = max_of(h.z.iter().copied());
    assert!(z > 3e-3, "the wheelset rose only {z} m");
    // the switch happened: on the tread before the jump the table was used, on the flange the
    // on-line search
    let i_before = h.t.iter().position(|&t| t > jump - 0.03).unwrap();
    assert!(!h.online[i_before][LEFT]);
    let i_flange = (0..h.len())
        .find(|&i| h.contact_angle[i][LEFT] > 60f64.to_radians())
        .unwrap();
    assert!(h.online[i_flange][LEFT]);
}

#[test]
fn offline_misjudges_the_flange_penetration() {
    // The table's rigid contact points, used with Hertz at the flange, give a penetration
    // unrelated to the true overlap of the surfaces (Sec. 3.2-3.3 and Fig. 9 of the paper):
    // here it exceeds 1 mm while the on-line modes never see more than 0.35 mm.
    let [online, offline, hybrid] = runs();
    let pen = |r: &Results| max_of(r.penetration.iter().map(|p| p[LEFT]));
    let true_pen = |r: &Results| max_of(r.true_penetration.iter().map(|p| p[LEFT]));
    eprintln!(
        "max left penetration: offline {:.3} mm (true overlap {:.3} mm), hybrid {:.3} mm, online {:.3} mm",
        pen(offline) * 1e3,
        true_pen(offline) * 1e3,
        pen(hybrid) * 1e3,
        pen(online) * 1e3
    );
    assert!(pen(offline) > 1e-3);
    assert!(pen(online) < 0.35e-3 && pen(hybrid) < 0.35e-3);
    // in the on-line modes the penetration is the true overlap
    assert!((true_pen(online) - pen(online)).abs() < 1e-6);
    // the offline trajectory departs from the on-line one
    let dz = max_of((0..online.len()).map(|i| (online.z[i] - offline.z[i]).abs()));
    assert!(dz > 5e-4, "offline z within {dz} m of online");
}
