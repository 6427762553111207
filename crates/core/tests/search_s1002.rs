//! On-line contact search (issue 4) on S1002 wheels over UIC60 rails canted 1:40, gauge
//! 1435 mm, flange back spacing 1360 mm, nominal radius 460 mm (the Manchester benchmark
//! set-up, `shared/data/profiles.md`).
//!
//! Expected values are not taken from outside here: each test checks one method against an
//! independent one (Newton against the nodal search, Newton against the rigid solver), an exact
//! property (residual, symmetry), or the convergence order.

use std::sync::Arc;

use proptest::prelude::*;
use wheelrail_core::geometry::{ContactGeometry, Track, Wheelset, WheelsetPose};
use wheelrail_core::profile::builtin::{s1002, uic60};
use wheelrail_core::search::newton::residual;
use wheelrail_core::search::rigid::{RigidParams, RigidSolver};
use wheelrail_core::search::{
    ContactSearch, MAX_MINIMA, NodalMinimum, SearchParams, SurfaceParams, WheelContacts,
};
use wheelrail_core::units::Side;

fn manchester() -> Arc<ContactGeometry> {
    let ws = Wheelset::new(s1002(), 0.46, 1.360).unwrap();
    let tr = Track::new(uic60(), 1.435, 1.0 / 40.0).unwrap();
    Arc::new(ContactGeometry::new(ws, tr).unwrap())
}

/// A pose pressed `press` below the rigid contact at (y, yaw): both wheels overlap a little.
fn pressed(g: &Arc<ContactGeometry>, y: f64, yaw: f64, press: f64) -> WheelsetPose {
    let mut rigid = RigidSolver::new(g.clone(), &RigidParams::default()).unwrap();
    let rc = rigid.solve(y, yaw).unwrap();
    WheelsetPose {
        x: 0.0,
        y,
        z: rc.z - press,
        roll: rc.roll,
        yaw,
    }
}

fn max_abs(r: &[f64; 4]) -> f64 {
    r.iter().fold(0.0, |m, v| m.max(v.abs()))
}

#[test]
fn newton_agrees_with_the_nodal_search_and_has_the_smaller_residual() {
    let g = manchester();
    let mut search = ContactSearch::new(g.clone(), &SearchParams::default()).unwrap();
    let h = search.params().nodal.node_spacing;
    for &(y, yaw) in &[
        (0.0, 0.0),
        (0.002, 0.0),
        (-0.003, 0.004),
        (0.004, -0.006),
        (0.0055, 0.002),
    ] {
        let pose = pressed(&g, y, yaw, 5e-5);
        let frame = g.frame(&pose);
        for side in Side::BOTH {
            let mut minima = arrayvec::ArrayVec::<NodalMinimum, MAX_MINIMA>::new();
            search.nodal().minima(&g, side, &frame, 0.0, &mut minima);
            assert!(
                !minima.is_empty(),
                "no overlap found at y={y} yaw={yaw} {side:?}"
            );
            for m in &minima {
                let guess = SurfaceParams {
                    s_wheel: m.s_wheel,
                    angle_wheel: m.angle_wheel,
                    x_rail: m.x_rail,
                    s_rail: m.s_rail,
                };
                let (p, info) = search.refine(side, &frame, &guess).unwrap();
                assert!(
                    (p.s_wheel - m.s_wheel).abs() <= h,
                    "Newton s_w {} more than one node ({h}) from the nodal {} (y={y}, yaw={yaw}, {side:?})",
                    p.s_wheel,
                    m.s_wheel
                );
                let r_nodal = max_abs(&residual(&g, side, &frame, &guess));
                assert!(
                    info.residual_norm() < r_nodal,
                    "{} !< {r_nodal}",
                    info.residual_norm()
                );
                // Eq. 5 holds to 1e-12 (m for rows 1-2, rad for the tangency rows 3-4)
                assert!(
                    info.residual_norm() <= 1e-12,
                    "residual {:?}",
                    info.residual
                );
            }
        }
    }
}

#[test]
fn newton_converges_quadratically() {
    // Above round-off, each residual is at most C times the square of the previous one
    // (C of the order of the inverse contact length scale, 1/(1 mm) here); linear convergence
    // would keep a fixed ratio instead.
    let g = manchester();
    let search = ContactSearch::new(g.clone(), &SearchParams::default()).unwrap();
    for &(y, yaw) in &[(0.001, 0.0), (0.003, 0.005), (-0.004, -0.003)] {
        let pose = pressed(&g, y, yaw, 5e-5);
        let frame = g.frame(&pose);
        for side in Side::BOTH {
            let mut out = WheelContacts::new();
            let mut s2 = ContactSearch::new(g.clone(), &SearchParams::default()).unwrap();
            s2.wheel_contacts(side, &frame, &mut out).unwrap();
            let p = out[0];
            // start 3 mm off on the wheel and 2 mm off on the rail
            let guess = SurfaceParams {
                s_wheel: p.s_wheel + 0.003,
                angle_wheel: p.angle_wheel + 0.002,
                x_rail: p.x_rail,
                s_rail: p.s_rail - 0.002,
            };
            let (q, info) = search.refine(side, &frame, &guess).unwrap();
            assert!((q.s_wheel - p.s_wheel).abs() < 1e-9);
            let hist = &info.history;
            let mut checked = 0;
            for w in hist.windows(2) {
                if w[0] < 1e-3 && w[0] > 1e-7 {
                    // (below 1e-7 the next residual would be under the 1e-16 round-off floor)
                    assert!(w[1] <= 1e3 * w[0] * w[0], "history {hist:?}");
                    checked += 1;
                }
            }
            assert!(
                checked >= 1,
                "no iteration in the quadratic range: {hist:?}"
            );
            assert!(
                info.iterations <= 10,
                "{} iterations: {hist:?}",
                info.iterations
            );
        }
    }
}

#[test]
fn rigid_contact_and_online_newton_agree_on_the_tread() {
    // At the rigid pose the on-line search sees zero penetration at the rigid points, and at
    // zero yaw the wheel and rail points coincide (also laterally).
    let g = manchester();
    let mut rigid = RigidSolver::new(g.clone(), &RigidParams::default()).unwrap();
    let mut search =
        ContactSearch::new(g.clone(), &SearchParams::default().with_max_gap(1e-6)).unwrap();
    for &y in &[0.0, 0.001, 0.002, 0.003, 0.004, -0.002] {
        let rc = rigid.solve(y, 0.0).unwrap();
        let frame = g.frame(&WheelsetPose {
            x: 0.0,
            y,
            z: rc.z,
            roll: rc.roll,
            yaw: 0.0,
        });
        for side in Side::BOTH {
            let mut out = WheelContacts::new();
            search.wheel_contacts(side, &frame, &mut out).unwrap();
            let p = out
                .iter()
                .min_by(|a, b| a.penetration.abs().total_cmp(&b.penetration.abs()))
                .unwrap();
            let r = rc.wheels[side.index()].primary;
            assert!(
                (p.s_wheel - r.s_wheel).abs() < 1e-9,
                "s_w {} vs {}",
                p.s_wheel,
                r.s_wheel
            );
            assert!((p.s_rail - r.s_rail).abs() < 1e-9);
            assert!(p.penetration.abs() < 1e-9);
            assert!(p.angle_wheel.abs() < 1e-12 && p.x_rail.abs() < 1e-12);
            let wheel = g
                .wheel_point(side, &frame, p.s_wheel, p.angle_wheel, &mut 0)
                .position;
            assert!(
                (wheel.y - p.position[1]).abs() < 1e-9,
                "lateral {} vs {}",
                wheel.y,
                p.position[1]
            );
        }
    }
}

#[test]
fn mirrored_pose_gives_mirrored_points() {
    let g = manchester();
    let mut search = ContactSearch::new(g.clone(), &SearchParams::default()).unwrap();
    let pose = pressed(&g, 0.003, 0.004, 5e-5);
    let mirror = WheelsetPose {
        y: -pose.y,
        roll: -pose.roll,
        yaw: -pose.yaw,
        ..pose
    };
    let (f, fm) = (g.frame(&pose), g.frame(&mirror));
    for (side, other) in [(Side::Right, Side::Left), (Side::Left, Side::Right)] {
        let (mut a, mut b) = (WheelContacts::new(), WheelContacts::new());
        search.wheel_contacts(side, &f, &mut a).unwrap();
        search.wheel_contacts(other, &fm, &mut b).unwrap();
        assert_eq!(a.len(), b.len());
        for (p, q) in a.iter().zip(&b) {
            assert!((p.s_wheel - q.s_wheel).abs() < 1e-10);
            assert!((p.s_rail - q.s_rail).abs() < 1e-10);
            assert!((p.position[0] - q.position[0]).abs() < 1e-10);
            assert!((p.position[1] + q.position[1]).abs() < 1e-10);
            assert!((p.position[2] - q.position[2]).abs() < 1e-10);
            assert!((p.contact_angle - q.contact_angle).abs() < 1e-9);
            assert!((p.penetration - q.penetration).abs() < 1e-12);
        }
    }
}

#[test]
fn flanging_wheel_jumps_to_the_flange_with_two_points_in_a_range_of_shifts() {
    // Press the wheelset 0.05 mm below its rigid pose and sweep the lateral shift: the left
    // (flanging) wheel's contact moves from the tread to the flange, and for a range of shifts
    // both points overlap at once.
    let g = manchester();
    let mut search = ContactSearch::new(g.clone(), &SearchParams::default()).unwrap();
    let mut two_point = Vec::new();
    let mut flange_from = None;
    for i in 0..=160 {
        let y = i as f64 * 0.05e-3;
        let pose = pressed(&g, y, 0.0, 5e-5);
        let mut out = WheelContacts::new();
        search
            .wheel_contacts(Side::Left, &g.frame(&pose), &mut out)
            .unwrap();
        if out.len() >= 2 {
            two_point.push(y);
        }
        let max_angle = out.iter().map(|p| p.contact_angle).fold(0.0, f64::max);
        if flange_from.is_none() && max_angle > 60f64.to_radians() {
            flange_from = Some(y);
        }
    }
    eprintln!(
        "two points at y = {:?} mm",
        two_point.iter().map(|y| y * 1e3).collect::<Vec<_>>()
    );
    eprintln!(
        "flange (> 60 deg) from y = {:?} mm",
        flange_from.map(|y| y * 1e3)
    );
    assert!(
        !two_point.is_empty(),
        "never two points on the flanging wheel"
    );
    let flange_from = flange_from.expect("the contact never reached the flange");
    // REGRESSION value (an earlier run of this code, not a reference): the first shift of the
    // 0.05 mm sweep with a flange contact is 6.30 mm. The sweep quantises it to 0.05 mm, so
    // the bound is one step (plus round-off): a change that moves the onset by a step fails.
    // For comparison, not a reference for this pressed pose: the rigid onset of the table
    // module is 6.26 mm, and CONTACT's example (yaw 2.4 mrad/mm) jumps between 6.0 and
    // 6.5 mm. (It replaces a 4-8 mm window.)
    const REGRESSION_FLANGE_FROM: f64 = 6.30e-3;
    assert!(
        (flange_from - REGRESSION_FLANGE_FROM).abs() < 0.05e-3 + 1e-9,
        "flange at {flange_from}"
    );
}

/// Every overlap of a yawed, flanging wheelset is found at the default 0.5 mm nodes.
///
/// The reference is independent of the nodal search: Newton on Eq. 5 started from a dense grid
/// of guesses (every 1 mm of the wheel, five wheel angles up to ±0.12 rad, the rail point
/// under it), keeping each converged point in overlap. At 45 mrad yaw a flange contact leads
/// the axle plane by 46 mm (θ ≈ 0.1 rad); a lead computed from the rail's slope under the
/// circle's lowest point misjudged the gap there by 0.5 mm and missed overlaps of 55 µm
/// (found in a yawed flange climb, issue 11). Bound on the penetration difference: 1e-9 m,
/// both sides converge Newton to 1e-12.
#[test]
fn yawed_flange_overlaps_are_all_detected() {
    let g = manchester();
    let mut search = ContactSearch::new(g.clone(), &SearchParams::default()).unwrap();
    let mut found = WheelContacts::new();
    let (mut checked, mut flange) = (0, 0);
    // both flanging wheels: the left at y > 0, the right at y < 0
    for &y in &[-0.009, -0.008, -0.007, -0.006, 0.006, 0.007, 0.008, 0.009] {
        for &yaw in &[-0.045, -0.02, 0.02, 0.045] {
            for &press in &[2e-5, 1e-4] {
                let pose = pressed(&g, y, yaw, press);
                let frame = g.frame(&pose);
                for side in Side::BOTH {
                    // the reference: Newton from a dense grid of guesses
                    let mut reference: Vec<(f64, f64, f64)> = Vec::new();
                    let (lo, hi) = g.wheel(side).curve.range();
                    let mut s = lo;
                    while s <= hi {
                        for &angle in &[-0.12, -0.06, 0.0, 0.06, 0.12] {
                            let guess = SurfaceParams {
                                s_wheel: s,
                                angle_wheel: angle,
                                x_rail: frame.center.x + 0.46 * angle,
                                s_rail: s,
                            };
                            if let Ok((p, _)) = search.refine(side, &frame, &guess)
                                && p.penetration > 0.0
                                && !reference.iter().any(|q| (q.0 - p.s_wheel).abs() < 2e-4)
                            {
                                reference.push((p.s_wheel, p.penetration, p.contact_angle));
                            }
                        }
                        s += 1e-3;
                    }
                    search.minima_within(side, &frame, 0.0, &mut found).unwrap();
                    for &(s_ref, pen_ref, angle) in &reference {
                        let hit = found.iter().find(|p| (p.s_wheel - s_ref).abs() < 2e-4);
                        let Some(hit) = hit else {
                            panic!(
                                "y={y} yaw={yaw} press={press} {side:?}: the overlap of {pen_ref:.3e} m \
                                 at s_w={s_ref:.5} m was not detected (found {found:?})"
                            );
                        };
                        assert!(
                            (hit.penetration - pen_ref).abs() < 1e-9,
                            "y={y} yaw={yaw} {side:?}: {} vs {pen_ref}",
                            hit.penetration
                        );
                        checked += 1;
                        flange += usize::from(angle.abs() > 1.0);
                    }
                }
            }
        }
    }
    // every pose and wheel has its point, and the flanging wheel is on its flange (> 57 deg)
    assert!(checked >= 2 * 64, "only {checked} reference points");
    assert!(
        flange >= 20,
        "only {flange} flange points (24 at this commit, 12 per side)"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn random_poses_never_panic_or_return_nan(
        y in -0.012f64..0.012, z in -0.003f64..0.01, roll in -0.01f64..0.01, yaw in -0.03f64..0.03,
    ) {
        let g = manchester();
        let mut search = ContactSearch::new(g.clone(), &SearchParams::default().with_max_gap(1e-3)).unwrap();
        let frame = g.frame(&WheelsetPose { x: 0.0, y, z, roll, yaw });
        for side in Side::BOTH {
            let mut out = WheelContacts::new();
            if search.wheel_contacts(side, &frame, &mut out).is_ok() {
                for p in &out {
                    prop_assert!(p.penetration.is_finite() && p.s_wheel.is_finite());
                    prop_assert!(p.position.iter().chain(&p.normal).all(|v| v.is_finite()));
                    prop_assert!(p.contact_angle.is_finite() && p.rolling_radius > 0.0);
                }
            }
        }
    }
}
