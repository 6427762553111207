//! Issue 11, crashes and smaller items on the core side: every case the review reproduced is a
//! named test here. Each one failed (a panic, an abort-sized allocation, a silent NaN, a
//! wrong message or a rejected file) before its fix.
//!
//! Set-up: S1002 wheels on UIC60 rails canted 1:40, gauge 1435 mm, flange back spacing
//! 1360 mm, nominal radius 460 mm (the Manchester benchmark set-up, `shared/data/profiles.md`).
//! No expected value here comes from the code under test: the checks are "an error naming the
//! value", "no panic", and equality with the same input written differently (BOM, mirroring).

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use wheelrail_core::geometry::{ContactGeometry, MAX_LATERAL_SHIFT, Track, Wheelset, WheelsetPose};
use wheelrail_core::profile::builtin::{s1002, uic60};
use wheelrail_core::profile::io::{parse_csv, read_wheel_csv};
use wheelrail_core::search::newton::{NewtonParams, newton_contact, robust_contact};
use wheelrail_core::search::nodal::{NodalParams, NodalSearch};
use wheelrail_core::search::rigid::{RigidParams, RigidSolver};
use wheelrail_core::search::{ContactSearch, SearchParams, SurfaceParams, WheelContacts};
use wheelrail_core::table::synthetic::SyntheticModel;
use wheelrail_core::table::{ContactTable, GenerateParams};
use wheelrail_core::{
    CancelFlag, ContactError, Error, LengthUnit, ParamError, ProfileError, Side, WheelProfile,
};

#[path = "support/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::count_allocs;

fn manchester() -> Arc<ContactGeometry> {
    let ws = Wheelset::new(s1002(), 0.46, 1.360).unwrap();
    let tr = Track::new(uic60(), 1.435, 1.0 / 40.0).unwrap();
    Arc::new(ContactGeometry::new(ws, tr).unwrap())
}

fn pose_y(y: f64) -> WheelsetPose {
    WheelsetPose {
        y,
        ..Default::default()
    }
}

/// The hostile poses of the review, each with the coordinate its error must name.
fn bad_poses() -> Vec<(WheelsetPose, &'static str)> {
    let p = WheelsetPose::default();
    vec![
        (pose_y(1e16), "y"), // the reproduced panic: `t as usize` saturated, `j + 1` wrapped
        (pose_y(-1e16), "y"),
        (pose_y(f64::NAN), "y"),
        (pose_y(f64::INFINITY), "y"),
        (pose_y(0.1 + 1e-9), "y"),
        (WheelsetPose { x: f64::NAN, ..p }, "x"),
        (WheelsetPose { x: 1e300, ..p }, "x"),
        (WheelsetPose { z: 0.2, ..p }, "z"),
        (
            WheelsetPose {
                z: f64::NEG_INFINITY,
                ..p
            },
            "z",
        ),
        (WheelsetPose { roll: 0.5, ..p }, "roll"),
        (
            WheelsetPose {
                roll: f64::NAN,
                ..p
            },
            "roll",
        ),
        (WheelsetPose { yaw: -0.5, ..p }, "yaw"),
        (WheelsetPose { yaw: 1e300, ..p }, "yaw"),
    ]
}

fn param_name(e: &ContactError) -> &'static str {
    match e {
        ContactError::Param(ParamError { name, .. }) => name,
        other => panic!("expected a ParamError, got {other}"),
    }
}

#[test]
fn nodal_separation_far_off_the_track_does_not_panic() {
    // issue 11: `separation(y = 1e16)` panicked (index out of bounds in the rail table)
    let g = manchester();
    let mut nodal = NodalSearch::new(&g, &NodalParams::default()).unwrap();
    for y in [1e16, -1e16, 1e300, f64::INFINITY, f64::MAX] {
        let frame = g.frame(&pose_y(y));
        for side in Side::BOTH {
            // unchecked: no rail lies under any node, so every gap is +inf
            let gap = nodal.separation(&g, side, &frame);
            assert!(gap.iter().all(|&v| v == f64::INFINITY), "y = {y}");
            // checked: a named error
            let e = nodal.try_separation(&g, side, &frame).unwrap_err();
            assert_eq!(e.name, "y", "{e}");
            assert!(e.to_string().contains("[-0.1, 0.1] m"), "{e}");
        }
    }
    // a NaN pose: no panic unchecked, an error checked
    let frame = g.frame(&pose_y(f64::NAN));
    let _ = nodal.separation(&g, Side::Left, &frame);
    assert!(nodal.try_separation(&g, Side::Left, &frame).is_err());
    // and a pose inside the limits still gives finite gaps somewhere
    let frame = g.frame(&pose_y(0.005));
    let gap = nodal.try_separation(&g, Side::Left, &frame).unwrap();
    assert!(gap.iter().any(|v| v.is_finite()));
}

#[test]
fn online_search_rejects_nan_and_far_poses_with_a_named_error() {
    // issue 11: `online_contact(y = 1e16)` panicked; `y = nan` gave NaN arrays
    let g = manchester();
    let mut search = ContactSearch::new(g.clone(), &SearchParams::default()).unwrap();
    let mut out = WheelContacts::new();
    for (pose, name) in bad_poses() {
        let e = g.checked_frame(&pose).unwrap_err();
        assert_eq!(e.name, name, "{pose:?}: {e}");
        let frame = g.frame(&pose);
        for side in Side::BOTH {
            let e = search.wheel_contacts(side, &frame, &mut out).unwrap_err();
            assert_eq!(param_name(&e), name, "{pose:?}");
            assert!(out.is_empty());
            let guess = SurfaceParams::default();
            let e = search.refine(side, &frame, &guess).unwrap_err();
            assert_eq!(param_name(&e), name, "{pose:?}");
            let e = robust_contact(&g, side, &frame, &guess, 2e-3).unwrap_err();
            assert_eq!(param_name(&e), name, "{pose:?}");
        }
    }
    // the limits themselves are inside
    for pose in [
        pose_y(MAX_LATERAL_SHIFT),
        WheelsetPose {
            yaw: 0.49,
            roll: -0.49,
            z: 0.1,
            x: 1e7,
            y: -0.1,
        },
    ] {
        let frame = g.checked_frame(&pose).unwrap();
        for side in Side::BOTH {
            // the search may find no convergent point at such a pose, but the pose check
            // must let it through
            let r = search.wheel_contacts(side, &frame, &mut out);
            assert!(!matches!(r, Err(ContactError::Param(_))), "{pose:?}: {r:?}");
        }
    }
}

#[test]
fn a_frame_that_is_not_a_rotation_is_rejected() {
    let g = manchester();
    let mut frame = g.frame(&WheelsetPose::default());
    frame.rot[(0, 0)] = 2.0;
    let e = g.check_frame(&frame).unwrap_err();
    assert!(e.name.contains("rotation"), "{e}");
    let mut frame = g.frame(&WheelsetPose::default());
    frame.drot_dyaw[(1, 1)] = f64::NAN;
    assert_eq!(g.check_frame(&frame).unwrap_err().name, "wheelset frame");
}

#[test]
fn newton_rejects_a_bad_guess_and_bad_parameters() {
    let g = manchester();
    let frame = g.frame(&WheelsetPose::default());
    let good = SurfaceParams::default();
    let p = NewtonParams::default();
    newton_contact(&g, Side::Left, &frame, &good, &p).unwrap();
    for (guess, name) in [
        (
            SurfaceParams {
                s_wheel: f64::NAN,
                ..good
            },
            "s_wheel",
        ),
        (
            SurfaceParams {
                s_rail: f64::INFINITY,
                ..good
            },
            "s_rail",
        ),
        (
            SurfaceParams {
                angle_wheel: 4.0,
                ..good
            },
            "angle_wheel",
        ),
        (
            SurfaceParams {
                x_rail: 1e300,
                ..good
            },
            "x_rail",
        ),
    ] {
        let e = newton_contact(&g, Side::Left, &frame, &guess, &p).unwrap_err();
        assert_eq!(param_name(&e), name);
    }
    let mut bad = p;
    bad.max_iterations = u32::MAX; // would have looped 4e9 times on a NaN tolerance
    bad.tolerance = f64::NAN;
    let e = newton_contact(&g, Side::Left, &frame, &good, &bad).unwrap_err();
    assert_eq!(param_name(&e), "max_iterations");
    let e = robust_contact(&g, Side::Left, &frame, &good, f64::NAN).unwrap_err();
    assert_eq!(param_name(&e), "half_width");
}

#[test]
fn rigid_solver_rejects_a_bad_start() {
    let mut s = RigidSolver::new(manchester(), &RigidParams::default()).unwrap();
    for (y, yaw, z0, roll0, name) in [
        (1e16, 0.0, 0.0, 0.0, "y"),
        (f64::NAN, 0.0, 0.0, 0.0, "y"),
        (0.0, f64::INFINITY, 0.0, 0.0, "yaw"),
        (0.0, 0.0, f64::NAN, 0.0, "z0"),
        (0.0, 0.0, 1e300, 0.0, "z0"),
        (0.0, 0.0, 0.0, -1e300, "roll0"),
    ] {
        let e = s.solve_from(y, yaw, z0, roll0).unwrap_err();
        assert_eq!(param_name(&e), name);
    }
}

#[test]
fn rigid_error_reports_the_yaw_it_was_given() {
    // issue 11: the "no wheel point lies over the rail head" error said yaw = 0 whatever the
    // yaw. At y = 0.099 m the right wheel's tread has left its rail head (S1002's field
    // side ends about 60 mm from the taping line): no contact exists.
    let mut s = RigidSolver::new(manchester(), &RigidParams::default()).unwrap();
    let yaw = 0.0123;
    let e = s.solve(0.099, yaw).unwrap_err();
    match &e {
        ContactError::RigidNotFound {
            y,
            yaw: got,
            reason,
        } => {
            assert_eq!(*reason, "no wheel point lies over the rail head", "{e}");
            assert_eq!(*y, 0.099, "{e}");
            assert!((got - yaw).abs() < 1e-15, "{e}");
        }
        other => panic!("expected RigidNotFound, got {other}"),
    }
    assert!(e.to_string().contains("yaw = 0.0123"), "{e}");
}

/// As numpy.linspace: the last value is exactly `b`.
fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    let mut v: Vec<f64> = (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect();
    v[n - 1] = b;
    v
}

#[test]
fn table_request_of_1e5_by_1e4_is_rejected_before_allocating() {
    // issue 11: `ContactTable.generate` with 1e5 x 1e4 axes aborted on allocation
    let m = SyntheticModel::default();
    let y = linspace(-0.012, 0.012, 100_000);
    let yaw = linspace(-0.02, 0.02, 10_000);
    let meta = m.meta();
    let calls = AtomicUsize::new(0);
    let (r, allocs) = count_allocs(|| {
        ContactTable::generate(&y, &yaw, meta, &GenerateParams::default(), |a, b| {
            calls.fetch_add(1, Ordering::Relaxed);
            Ok(m.contact(a, b))
        })
    });
    let e = r.unwrap_err();
    assert!(
        matches!(&e, Error::Param(p) if p.name == "y_axis.len() * yaw_axis.len()" && p.value == 1e9),
        "{e}"
    );
    assert!(e.to_string().contains("MAX_TABLE_NODES"), "{e}");
    assert_eq!(calls.load(Ordering::Relaxed), 0);
    // the size is checked before the axes are even copied
    assert_eq!(allocs, 0, "allocations before the size check");
}

#[test]
fn table_generation_cancelled_before_the_call_is_interrupted() {
    let m = SyntheticModel::default();
    let flag = CancelFlag::new();
    flag.cancel();
    let calls = AtomicUsize::new(0);
    let p = GenerateParams::default().with_cancel(flag);
    let (y, yaw) = (linspace(-0.012, 0.012, 25), linspace(-0.02, 0.02, 7));
    let e = ContactTable::generate(&y, &yaw, m.meta(), &p, |a, b| {
        calls.fetch_add(1, Ordering::Relaxed);
        Ok(m.contact(a, b))
    })
    .unwrap_err();
    assert!(matches!(e, Error::Interrupted(_)), "{e}");
    assert_eq!(calls.load(Ordering::Relaxed), 0);
}

#[test]
fn table_generation_cancelled_during_the_jump_refinement_is_interrupted() {
    // The flag is set by the last node solve, so only the rule-3 refinement (which bisects
    // the synthetic flange's 1.3 mm-per-yaw-step edges, see table_generate.rs) can see it.
    let m = SyntheticModel::default();
    let (y, yaw) = (linspace(-0.012, 0.012, 25), linspace(-0.02, 0.02, 7));
    let n = y.len() * yaw.len();
    // control: without the flag the refinement runs (it makes extra solves) and succeeds
    let calls = AtomicUsize::new(0);
    ContactTable::generate(&y, &yaw, m.meta(), &GenerateParams::default(), |a, b| {
        calls.fetch_add(1, Ordering::Relaxed);
        Ok(m.contact(a, b))
    })
    .unwrap();
    assert!(
        calls.load(Ordering::Relaxed) > n,
        "the control needs refinement solves"
    );
    let flag = CancelFlag::new();
    let p = GenerateParams::default().with_cancel(flag.clone());
    let calls = AtomicUsize::new(0);
    let e = ContactTable::generate(&y, &yaw, m.meta(), &p, |a, b| {
        if calls.fetch_add(1, Ordering::Relaxed) + 1 == n {
            flag.cancel();
        }
        Ok(m.contact(a, b))
    })
    .unwrap_err();
    assert!(
        matches!(e, Error::Interrupted(what) if what.contains("refinement")),
        "{e}"
    );
    assert_eq!(
        calls.load(Ordering::Relaxed),
        n,
        "no refinement solve after the flag"
    );
}

#[test]
fn refine_steps_are_bounded() {
    let m = SyntheticModel::default();
    let p = GenerateParams::default().with_refine_steps(u32::MAX);
    let e = m.table(&[0.0, 0.001], &[0.0], &p).unwrap_err();
    assert!(
        matches!(&e, Error::Param(p) if p.name == "refine_steps"),
        "{e}"
    );
}

#[test]
fn csv_with_a_utf8_byte_order_mark_is_read() {
    // issue 11: a spreadsheet's "UTF-8 CSV" starts with U+FEFF; the first line was rejected
    let plain = "-70, 30\n-40, 10\n-10, 1\n0, 0\n30, -1.5\n";
    let with_bom = format!("\u{feff}{plain}");
    let a = parse_csv(plain, "w.csv", LengthUnit::Millimetre).unwrap();
    let b = parse_csv(&with_bom, "w.csv", LengthUnit::Millimetre).unwrap();
    assert_eq!(a, b);
    // and with a header line after the mark, from a file
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bom.csv");
    std::fs::write(&path, format!("\u{feff}s_mm,f_mm\n{plain}")).unwrap();
    let w = read_wheel_csv(&path, LengthUnit::Millimetre).unwrap();
    assert_eq!(w.curve.s(), a.s.as_slice());
    assert_eq!(w.curve.f(), a.f.as_slice());
}

#[test]
fn mirrored_wheel_is_rejected_with_how_to_fix_it() {
    // S1002's flange is at negative s (DESIGN.md); its knots reflected to -s put it on the
    // field side, as a profile drawn for the other wheel would be
    let w = s1002();
    let s_m: Vec<f64> = w.curve.s().iter().rev().map(|v| -v).collect();
    let f_m: Vec<f64> = w.curve.f().iter().rev().copied().collect();
    let e = WheelProfile::from_points("mirrored", &s_m, &f_m).unwrap_err();
    assert!(
        matches!(e, ProfileError::Mirrored { s_tip, rise } if s_tip > 0.0 && rise > 0.025),
        "{e}"
    );
    let msg = e.to_string();
    assert!(
        msg.contains("looks mirrored") && msg.contains("mirror.y = 1"),
        "{msg}"
    );
    assert!(msg.contains("from_points_mirrored"), "{msg}");
    // the fix gives back S1002's knots exactly (negation and reversal are exact)
    let fixed = WheelProfile::from_points_mirrored("fixed", &s_m, &f_m).unwrap();
    assert_eq!(fixed.curve.s(), w.curve.s());
    assert_eq!(fixed.curve.f(), w.curve.f());
    // the flange-back setter (the Python constructors' path) checks it too
    let mut raw = w.clone();
    raw.curve.spline = wheelrail_core::CubicSpline::interpolate(&s_m, &f_m).unwrap();
    let e = raw.with_flange_back(-0.07).unwrap_err();
    assert!(matches!(e, ProfileError::Mirrored { .. }), "{e}");
    // and the file reader, for a mirrored CSV
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mirrored.csv");
    let text: String = s_m
        .iter()
        .zip(&f_m)
        .map(|(s, f)| format!("{s},{f}\n"))
        .collect();
    std::fs::write(&path, text).unwrap();
    let e = read_wheel_csv(&path, LengthUnit::Metre).unwrap_err();
    assert!(
        matches!(e, Error::Profile(ProfileError::Mirrored { .. })),
        "{e}"
    );
    // a reversed cone (radius growing 5 mm toward the field side) is odd but not a flange
    let s: Vec<f64> = (0..=12).map(|i| -0.06 + 0.01 * i as f64).collect();
    let f: Vec<f64> = s.iter().map(|x| 0.05 * x).collect();
    WheelProfile::from_points("reverse cone", &s, &f).unwrap();
}

#[test]
fn analytic_sampling_is_bounded() {
    let c = wheelrail_core::profile::builtin::s1002_curve(-0.07).unwrap();
    for spacing in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-300, 1.0] {
        let e = c.sample(spacing).unwrap_err();
        assert!(
            matches!(&e, ProfileError::Param(p) if p.name == "spacing"),
            "{spacing}: {e}"
        );
    }
    let (s, f) = c.sample(2e-4).unwrap();
    assert_eq!(s.len(), f.len());
}

#[test]
fn nodal_search_rejects_a_profile_wider_than_half_a_metre() {
    // a 2 km wide "rail" would have sized the rail table at 2e10 samples
    let s: Vec<f64> = (0..=400).map(|i| -1000.0 + 5.0 * i as f64).collect();
    let z: Vec<f64> = s.iter().map(|x| -1e-3 * x * x).collect();
    let wide = wheelrail_core::RailProfile::from_points("wide", &s, &z).unwrap();
    let ws = Wheelset::new(s1002(), 0.46, 1.360).unwrap();
    let tr = Track::new(wide, 1.435, 0.0).unwrap();
    let e = ContactGeometry::new(ws, tr).unwrap_err();
    assert!(
        matches!(&e, Error::Param(p) if p.name.contains("rail profile width")),
        "{e}"
    );
}
