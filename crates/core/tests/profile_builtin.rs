//! Built-in profiles against their standard definitions.
//!
//! References: the EN 13715 S1002 sections and check values, and the UIC60 arcs, derived
//! centres and check depths, all as listed in `shared/data/profiles.md` (mm there, SI here).
//! Measured errors are printed (`cargo test -- --nocapture`) for the report.

use wheelrail_core::ProfileError;
use wheelrail_core::profile::analytic::AnalyticCurve;
use wheelrail_core::profile::builtin::{
    ParametricRail, ParametricWheel, RAIL_NAMES, S1002_START, WHEEL_NAMES, builtin_rail,
    builtin_wheel, jp1067_rail, jp1067_wheel, s1002, s1002_curve, s1002_sections, uic60,
};
use wheelrail_core::profile::{CubicSpline, RailProfile, WheelProfile};

const MM: f64 = 1e-3;
const UM: f64 = 1e-6;

/// Max |spline - exact| over `n` points per knot interval (interior points, where the
/// interpolation error lives) within [a, b]; also the max of the error measured normal to
/// the curve, |df| / sqrt(1 + f'^2). Returns (vertical, normal, s at the vertical max).
fn max_error(sp: &CubicSpline, exact: &AnalyticCurve, a: f64, b: f64, n: usize) -> (f64, f64, f64) {
    let x = sp.knots();
    let (mut ev, mut en, mut at) = (0.0f64, 0.0f64, a);
    let mut hint = 0;
    for i in 0..x.len() - 1 {
        for k in 0..=n {
            let s = x[i] + (x[i + 1] - x[i]) * k as f64 / n as f64;
            if s < a || s > b {
                continue;
            }
            let e = exact.eval(s).unwrap();
            let v = sp.eval(s, &mut hint).unwrap().value;
            let d = (v - e.value).abs();
            if d > ev {
                ev = d;
                at = s;
            }
            en = en.max(d / (1.0 + e.slope * e.slope).sqrt());
        }
    }
    (ev, en, at)
}

#[test]
fn s1002_matches_the_en13715_check_values() {
    // profiles.md check values F(S) [mm], printed to 1 µm (so the rounding is up to 0.5 µm).
    let checks = [
        (-55.0, 28.000),
        (-50.0, 26.909),
        (-40.0, 16.291),
        (-35.0, 6.867),
        (-30.0, 3.922),
        (-20.0, 1.597),
        (-10.0, 0.523),
        (0.0, 0.0),
        (10.0, -0.208),
        (20.0, -0.312),
        (30.0, -0.646),
        (40.0, -1.302),
        (60.0, -2.636),
    ];
    let w = s1002();
    let mut worst = 0.0f64;
    for (s_mm, f_mm) in checks {
        let v = w.curve.eval(s_mm * MM).unwrap().value;
        let err = (v - f_mm * MM).abs();
        worst = worst.max(err);
        assert!(
            err <= 1.0 * UM,
            "F({s_mm}) = {} mm, expected {f_mm} mm",
            v / MM
        );
    }
    println!(
        "S1002 spline vs check values: max |error| = {:.3} µm",
        worst / UM
    );
    assert_eq!(w.flange_back, -0.070);
    assert_eq!(w.curve.range(), (S1002_START, 0.060));
    assert_eq!(w.name(), "S1002");
}

#[test]
fn s1002_spline_follows_the_analytic_sections_between_knots() {
    let raw = s1002_sections(S1002_START).unwrap();
    let exact = s1002_curve(S1002_START).unwrap();
    let w = s1002();
    let sp = &w.curve.spline;
    // The joined curve differs from the standard's sections by at most the joint jumps.
    let mut corr = 0.0f64;
    for k in 0..=9000 {
        let s = -0.035 + 0.009 * k as f64 / 9000.0;
        corr = corr.max((exact.eval(s).unwrap().value - raw.eval(s).unwrap().value).abs());
    }
    println!("S1002 section C correction: max {:.4} µm", corr / UM);
    assert!(corr <= 1.2e-4 * MM, "{corr}");
    let (raw_t, _, _) = max_error(sp, &raw, -0.026, 0.060, 16);
    let (raw_f, _, _) = max_error(sp, &raw, S1002_START, -0.026, 16);
    println!(
        "S1002 spline vs the standard's raw sections: tread max {:.4} µm, flange max {:.4} µm",
        raw_t / UM,
        raw_f / UM
    );
    assert!(raw_t < 0.5 * UM && raw_f < 0.5 * UM);
    // Tread: sections A and B, [-26, 60] mm; flange: C..H, [-69.5, -26] mm.
    let (tread, tread_n, at_t) = max_error(sp, &exact, -0.026, 0.060, 16);
    let (flange, flange_n, at_f) = max_error(sp, &exact, S1002_START, -0.026, 16);
    println!(
        "S1002 spline vs sections, {} knots: tread max {:.4} µm (at {:.3} mm), flange max {:.4} µm \
         vertical / {:.4} µm normal (at {:.3} mm)",
        sp.knots().len(),
        tread / UM,
        at_t / MM,
        flange / UM,
        flange_n / UM,
        at_f / MM
    );
    let _ = tread_n;
    // Budget: 1 µm against the check values, which carry up to 0.5 µm of rounding.
    assert!(tread < 0.5 * UM, "tread error {tread}");
    assert!(flange < 0.5 * UM, "flange error {flange}");
}

#[test]
fn s1002_sections_are_continuous_as_the_standard_says() {
    // profiles.md: joints continuous to about 1e-4 mm (jumps 1.2e-4 mm at -35, 3.6e-5 mm at -26).
    let exact = s1002_sections(-0.070).unwrap();
    let p = exact.pieces();
    let mut worst = 0.0f64;
    for w in p.windows(2) {
        let s = w[0].s1;
        let jump = (w[0].segment.eval(s).value - w[1].segment.eval(s).value).abs();
        let kink = (w[0].segment.eval(s).slope - w[1].segment.eval(s).slope).abs();
        println!(
            "joint {}|{} at {:.6} mm: value jump {:.2e} mm, slope jump {:.2e}",
            w[0].label,
            w[1].label,
            s / MM,
            jump / MM,
            kink
        );
        worst = worst.max(jump);
    }
    assert!(worst < 1.3e-4 * MM, "worst joint jump {worst}");
    // The flange back: section H reaches the vertical tangent at S = -70 mm, F = AH.
    let h = p[0].segment.eval(-0.070);
    assert!((h.value - 9.519259302 * MM).abs() < 1e-12);
    // The straight flank (E) is at 70 degrees.
    let e = exact.eval(-0.039).unwrap();
    assert!((e.slope.abs().atan().to_degrees() - 70.0).abs() < 1e-6);
}

#[test]
fn s1002_key_dimensions_match_the_published_values() {
    // EN 13715 S1002 new: flange height 28 mm, Sd 32.5 mm, qR 10.8 mm, flange angle 70°.
    let d = s1002().dimensions().unwrap();
    println!(
        "S1002: flange height {:.4} mm, Sd {:.4} mm, qR {:.4} mm, flange angle {:.4} deg, tip at {:.4} mm",
        d.flange_height / MM,
        d.flange_thickness / MM,
        d.qr / MM,
        d.flange_angle.to_degrees(),
        d.tip_s / MM
    );
    assert!((d.flange_height - 28.0 * MM).abs() < 1.0 * UM);
    assert!((d.tip_s + 55.0 * MM).abs() < 5.0 * UM);
    assert!((d.flange_thickness - 32.5 * MM).abs() < 1.0 * UM);
    // qR from the sections (F = 26 mm on arc F, F = 10 mm on arc D): 10.7937 mm; published ~10.8.
    assert!((d.qr - 10.7937 * MM).abs() < 1.0 * UM);
    assert!((d.qr - 10.8 * MM).abs() < 0.05 * MM);
    assert!((d.flange_angle.to_degrees() - 70.0).abs() < 0.01);
}

#[test]
fn uic60_matches_the_arcs_and_check_depths() {
    // profiles.md: d(10) = 0.16671, d(20) = 1.11041, d(30) = 3.98447, d(35) = 9.91085 mm,
    // symmetric; z_r = -d, 0 on the crown.
    let r = uic60();
    for (x, d) in [
        (10.0, 0.16671),
        (20.0, 1.11041),
        (30.0, 3.98447),
        (35.0, 9.91085),
    ] {
        for side in [-1.0, 1.0] {
            let z = r.curve.eval(side * x * MM).unwrap().value;
            assert!(
                (z + d * MM).abs() <= 1.0 * UM,
                "d({}) = {} mm, expected {d}",
                side * x,
                -z / MM
            );
        }
    }
    assert!(r.curve.eval(0.0).unwrap().value.abs() < 1e-12);
    // Derived centres (profiles.md) and the flank start.
    let p = ParametricRail::uic60();
    let exact = p.curve().unwrap();
    let pieces = exact.pieces();
    let centre = |i: usize| match pieces[i].segment {
        wheelrail_core::profile::analytic::Segment::Arc { cs, cf, .. } => (cs / MM, -cf / MM),
        _ => panic!("not an arc"),
    };
    let (x2, d2) = centre(4);
    let (x3, d3) = centre(5);
    assert!(
        (x2 - 7.500533).abs() < 1e-6 && (d2 - 80.127896).abs() < 1e-6,
        "{x2} {d2}"
    );
    assert!(
        (x3 - 23.016030).abs() < 1e-6 && (d3 - 14.949147).abs() < 1e-6,
        "{x3} {d3}"
    );
    assert!((p.flank_start_depth().unwrap() / MM - 14.303753).abs() < 1e-6);
    assert!((exact.eval(10.228 * MM).unwrap().value / MM + 0.174404).abs() < 1e-6);
    assert!((exact.eval(26.0265 * MM).unwrap().value / MM + 2.302524).abs() < 1e-6);
    let m = p.derived_flank_slope().unwrap();
    println!(
        "UIC60 flank inclination 1:{:.4}, range {:?} m",
        1.0 / m,
        r.curve.range()
    );
    assert!((1.0 / m - 20.1179).abs() < 1e-3);
    // Spline against the exact head, over the whole head and on the crown/shoulders.
    let (lo, hi) = r.curve.range();
    let (all_v, all_n, at) = max_error(&r.curve.spline, &exact, lo, hi, 16);
    let (top_v, _, _) = max_error(&r.curve.spline, &exact, -36.0 * MM, 36.0 * MM, 16);
    println!(
        "UIC60 spline vs arcs, {} knots: |x| <= 36 mm max {:.4} µm; whole head max {:.4} µm vertical \
         (at {:.3} mm) / {:.4} µm normal",
        r.curve.s().len(),
        top_v / UM,
        all_v / UM,
        at / MM,
        all_n / UM
    );
    assert!(top_v < 0.5 * UM);
    assert!(all_n < 0.5 * UM);
}

#[test]
fn uic60_key_dimensions() {
    let d = uic60().dimensions().unwrap();
    println!(
        "UIC60: crown radius {:.4} mm, head width at 14 mm {:.4} mm, gauge point {:.4} mm",
        d.crown_radius / MM,
        d.head_width / MM,
        d.gauge_point_s / MM
    );
    assert!(d.top_s.abs() < 1e-9 && d.top_z.abs() < 1e-12);
    // The spline's curvature at the crown against 1/300 mm.
    assert!((d.crown_radius - 0.300).abs() < 0.300 * 1e-4);
    // 14 mm below the top lies on the R13 arc: x = 23.016030 + sqrt(13^2 - (14.949147 - 14)^2).
    let x14 = 23.016030 + (13.0f64.powi(2) - (14.949147f64 - 14.0).powi(2)).sqrt();
    assert!((d.gauge_point_s + x14 * MM).abs() < 1.0 * UM);
    assert!((d.head_width - 2.0 * x14 * MM).abs() < 2.0 * UM);
}

#[test]
fn parametric_rail_in_slope_mode_reproduces_uic60_closely() {
    // Imposing the nominal 1:20 flank instead of the 52.053 mm shoulder width moves the R13
    // centre by 0.19 µm laterally; the depth at x = 35 mm changes by 0.41 µm (Python check in
    // the report).
    let p = ParametricRail {
        shoulder_width: None,
        flank_slope: Some(1.0 / 20.0),
        ..ParametricRail::uic60()
    };
    let r = p.build().unwrap();
    for (x, d) in [
        (10.0, 0.16671),
        (20.0, 1.11041),
        (30.0, 3.98447),
        (35.0, 9.91085),
    ] {
        let z = r.curve.eval(x * MM).unwrap().value;
        assert!((z + d * MM).abs() <= 1.0 * UM, "x = {x}: {}", -z / MM);
    }
    let w2 = p.derived_shoulder_width().unwrap();
    assert!((w2 - 0.052053).abs() < 2.0 * UM, "{w2}");
}

#[test]
fn parametric_rail_rejects_bad_parameters() {
    let base = ParametricRail::uic60();
    let neg = ParametricRail {
        corner_radius: -0.013,
        ..base.clone()
    };
    assert!(matches!(neg.build(), Err(ProfileError::Param(e)) if e.name == "corner_radius"));
    let both = ParametricRail {
        flank_slope: Some(0.05),
        ..base.clone()
    };
    assert!(matches!(both.build(), Err(ProfileError::Geometry(_))));
    let order = ParametricRail {
        shoulder_radius: 0.5,
        ..base.clone()
    };
    assert!(matches!(order.build(), Err(ProfileError::Param(e)) if e.name == "shoulder_radius"));
    // A head so narrow that the corner arc would end past its vertical tangent.
    let overhang = ParametricRail {
        head_width: 0.075,
        ..base.clone()
    };
    let e = overhang.build().unwrap_err();
    assert!(matches!(e, ProfileError::Geometry(_)), "{e}");
    let shallow = ParametricRail {
        flank_depth: 0.010,
        ..base
    };
    assert!(matches!(shallow.build(), Err(ProfileError::Param(e)) if e.name == "flank_depth"));
}

fn check_parametric_wheel(p: &ParametricWheel, w: &WheelProfile) {
    let exact = p.curve().unwrap();
    // Tangent continuity of the construction at every joint.
    for pair in exact.pieces().windows(2) {
        let s = pair[0].s1;
        let (l, r) = (pair[0].segment.eval(s), pair[1].segment.eval(s));
        assert!(
            (l.value - r.value).abs() < 1e-12,
            "{} | {}",
            pair[0].label,
            pair[1].label
        );
        assert!(
            (l.slope - r.slope).abs() < 1e-9,
            "{} | {}: {} vs {}",
            pair[0].label,
            pair[1].label,
            l.slope,
            r.slope
        );
    }
    let d = w.dimensions().unwrap();
    assert!(
        (d.flange_height - p.flange_height).abs() < 1.0 * UM,
        "{d:?}"
    );
    assert!(
        (d.flange_thickness - p.flange_thickness).abs() < 1.0 * UM,
        "{d:?}"
    );
    assert!(
        (d.flange_angle - p.flange_angle).abs() < 0.01f64.to_radians(),
        "{d:?}"
    );
    let f0 = w.curve.eval(0.0).unwrap();
    assert!(f0.value.abs() < 1e-12);
    assert!((f0.slope + p.tread_slope).abs() < 1e-9);
    let (lo, hi) = w.curve.range();
    assert!((lo - (p.flange_back + p.back_inset)).abs() < 1e-15 && hi == p.field_width);
    let (ev, _, _) = max_error(&w.curve.spline, &exact, lo, hi, 16);
    println!(
        "{}: Sd {:.4} mm, h {:.4} mm, angle {:.4} deg, qR {:.4} mm, back radius {:.3} mm, spline max error {:.4} µm",
        w.name(),
        d.flange_thickness / MM,
        d.flange_height / MM,
        d.flange_angle.to_degrees(),
        d.qr / MM,
        p.back_radius().unwrap() / MM,
        ev / UM
    );
    assert!(ev < 0.5 * UM);
}

#[test]
fn parametric_wheel_meets_its_parameters() {
    let p = ParametricWheel::default();
    check_parametric_wheel(&p, &p.build().unwrap());
    let p = ParametricWheel::jp1067_standin();
    check_parametric_wheel(&p, &jp1067_wheel());
    // The 10 mm point on the straight flank (small root radius) and on the tip arc (low flange).
    let p = ParametricWheel {
        root_radius: 0.004,
        flange_angle: 70f64.to_radians(),
        ..ParametricWheel::default()
    };
    check_parametric_wheel(&p, &p.build().unwrap());
    let p = ParametricWheel {
        flange_height: 0.018,
        tip_radius: 0.010,
        root_radius: 0.005,
        flange_thickness: 0.028,
        ..ParametricWheel::default()
    };
    check_parametric_wheel(&p, &p.build().unwrap());
}

#[test]
fn parametric_wheel_rejects_bad_parameters() {
    let base = ParametricWheel::default();
    let cases: Vec<(ParametricWheel, &str)> = vec![
        (
            ParametricWheel {
                root_radius: -0.01,
                ..base.clone()
            },
            "root_radius",
        ),
        (
            ParametricWheel {
                tip_radius: 0.0,
                ..base.clone()
            },
            "tip_radius",
        ),
        (
            ParametricWheel {
                flange_angle: 95f64.to_radians(),
                ..base.clone()
            },
            "flange_angle",
        ),
        (
            ParametricWheel {
                flange_angle: 0.0,
                ..base.clone()
            },
            "flange_angle",
        ),
        (
            ParametricWheel {
                flange_height: 0.008,
                ..base.clone()
            },
            "flange_height",
        ),
        (
            ParametricWheel {
                tread_slope: f64::NAN,
                ..base.clone()
            },
            "tread_slope",
        ),
        (
            ParametricWheel {
                flange_back: 0.01,
                ..base.clone()
            },
            "flange_back",
        ),
    ];
    for (p, name) in cases {
        match p.build() {
            Err(ProfileError::Param(e)) => assert_eq!(e.name, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    // Infeasible tangencies: radii too large to leave a flank, root reaching the taping line.
    let fat = ParametricWheel {
        root_radius: 0.03,
        tip_radius: 0.03,
        ..base.clone()
    };
    let e = fat.build().unwrap_err();
    assert!(matches!(e, ProfileError::Geometry(_)), "{e}");
    let wide = ParametricWheel {
        flange_thickness: 0.068,
        ..base
    };
    let e = wide.build().unwrap_err();
    assert!(matches!(e, ProfileError::Geometry(_)), "{e}");
}

#[test]
fn stand_ins_and_lookups() {
    let r = jp1067_rail();
    let d = r.dimensions().unwrap();
    println!(
        "JP1067 rail stand-in: crown radius {:.3} mm, head width at 14 mm {:.4} mm, shoulder width {:.4} mm",
        d.crown_radius / MM,
        d.head_width / MM,
        ParametricRail::jp1067_standin()
            .derived_shoulder_width()
            .unwrap()
            / MM
    );
    assert!((d.crown_radius - 0.300).abs() < 0.300 * 1e-4);
    let m = ParametricRail::jp1067_standin()
        .derived_flank_slope()
        .unwrap();
    assert_eq!(m, 1.0 / 20.0);
    for n in WHEEL_NAMES {
        assert_eq!(builtin_wheel(n).unwrap().name(), *n);
        assert!(builtin_wheel(&n.to_lowercase()).is_ok());
    }
    for n in RAIL_NAMES {
        assert_eq!(builtin_rail(n).unwrap().name(), *n);
    }
    let e = builtin_wheel("S1003").unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("S1003") && msg.contains("S1002") && msg.contains("JP1067-WHEEL-STANDIN"),
        "{msg}"
    );
    let e = builtin_rail("UIC54").unwrap_err();
    assert!(matches!(e, ProfileError::UnknownBuiltin { .. }));
    assert!(e.to_string().contains("UIC60"));
    let _: RailProfile = uic60();
}

/// Max |f''_spline - f''_exact| over interval interiors within [a, b], skipping points closer
/// than `keep_off` \[m\] to a section joint (where the exact f'' jumps and a C2 spline cannot).
fn max_second_error(
    sp: &CubicSpline,
    exact: &AnalyticCurve,
    a: f64,
    b: f64,
    keep_off: f64,
) -> (f64, f64) {
    let joints: Vec<f64> = exact.pieces().iter().map(|p| p.s0).collect();
    let x = sp.knots();
    let (mut worst, mut at) = (0.0f64, a);
    let mut hint = 0;
    for i in 0..x.len() - 1 {
        for k in 0..=8 {
            let s = x[i] + (x[i + 1] - x[i]) * k as f64 / 8.0;
            if s < a || s > b || joints.iter().any(|j| (s - j).abs() < keep_off) {
                continue;
            }
            let e = exact.eval(s).unwrap().second;
            let d = (sp.eval(s, &mut hint).unwrap().second - e).abs();
            if d > worst {
                worst = d;
                at = s;
            }
        }
    }
    (worst, at)
}

#[test]
fn spline_curvature_follows_the_exact_curvature() {
    // Hertz contact uses f''. On the S1002 tread (|f''| up to 0.3 1/m... about 3 1/m near -26 mm)
    // and on the UIC60 crown (1/0.3 = 3.33 1/m) the spline's f'' must agree with the sections'.
    let exact = s1002_curve(S1002_START).unwrap();
    let sp = &s1002().curve.spline;
    let (tread, at) = max_second_error(sp, &exact, -0.026, 0.060, 0.0);
    let (tread_off, at_off) = max_second_error(sp, &exact, -0.026, 0.060, 0.5e-3);
    let (flange, at_f) = max_second_error(sp, &exact, S1002_START, -0.026, 0.5e-3);
    println!(
        "S1002 f'' error: tread max {tread:.3e} 1/m at {:.3} mm ({tread_off:.3e} 1/m at {:.3} mm \
         0.5 mm off joints); flange (0.5 mm off joints) {flange:.3e} 1/m at {:.3} mm",
        at / MM,
        at_off / MM,
        at_f / MM
    );
    assert!(tread_off < 1e-3, "{tread_off}");
    let r = uic60();
    let rex = ParametricRail::uic60().curve().unwrap();
    let (crown, at_c) = max_second_error(&r.curve.spline, &rex, -0.026, 0.026, 0.5e-3);
    println!(
        "UIC60 f'' error on |x| <= 26 mm, 0.5 mm off joints: {crown:.3e} 1/m at {:.3} mm",
        at_c / MM
    );
    assert!(crown < 1e-3, "{crown}");
}
