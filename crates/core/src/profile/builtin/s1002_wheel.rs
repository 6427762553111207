//! The S1002 wheel of EN 13715 / UIC 510-2: the standard's sections A–H, the joint
//! correction of section C, and the built-in spline [`s1002`].
//!
//! # S1002 (EN 13715)
//! Sections A–H, lengths in mm, $S$ lateral (flange at negative $S$, taping line at 0), $F(S)$
//! the radius increment (the coefficients are in [`s1002_sections`]):
//! A $[32.158, 60]$ line (1:15); B $[-26, 32.158]$ 8th-degree polynomial; C $[-35, -26]$
//! 7th-degree polynomial; D $[-38.427, -35]$ arc R13 (flange root); E $[-39.764, -38.427]$
//! straight flank at 70°; F $[-49.663, -39.764]$ arc R20; G $[-62.765, -49.663]$ arc R12 (flange
//! tip, $F(-55) = 28$); H $[-70, -62.765]$ arc R20.5 (flange back). The library is SI:
//! $s = S/1000$, $f_w = F(S)/1000$. Section C is joined to B and D by a correction of at most
//! 1.2e-4 mm that removes the rounding jumps of the standard's coefficients ([`s1002_curve`]).
//!
//! Section H has a vertical tangent at the flange back $S = -70$ mm, where $f_w(s)$ stops being
//! a function with a bounded slope; the spline therefore **starts at $S = -69.5$ mm** (slope
//! $f_w' = 4.44$, i.e. 77.3° from the horizontal) and [`WheelProfile::flange_back`] is set to
//! -0.070 m explicitly. The 0.5 mm strip of flange back left out is never in contact with a
//! rail head.

use crate::error::{ProfileError, ensure_param};

use crate::profile::analytic::{AnalyticCurve, DEFAULT_SPACING, Piece, Segment};
use crate::profile::{ProfileCurve, WheelProfile};

/// Start of the S1002 spline, 0.5 mm inside the flange back \[m\] (see the [module docs](self)).
pub const S1002_START: f64 = -0.0695;

/// EN 13715 S1002 coefficients, lengths in mm (profiles.md).
mod s1002_mm {
    pub const AA: f64 = 1.364323640;
    pub const BA: f64 = 0.066666667;
    pub const AB: f64 = 0.0;
    pub const BB: f64 = 3.358537058e-02;
    pub const CB: f64 = 1.565681624e-03;
    pub const DB: f64 = 2.810427944e-05;
    pub const EB: f64 = 5.844240864e-08;
    pub const FB: f64 = 1.562379023e-08;
    pub const GB: f64 = 5.309217349e-15;
    pub const HB: f64 = 5.957839843e-12;
    pub const IB: f64 = 2.646656573e-13;
    pub const AC: f64 = 4.320221063e+03;
    pub const BC: f64 = 1.038384026e+03;
    pub const CC: f64 = 1.065501873e+02;
    pub const DC: f64 = 6.051367875;
    pub const EC: f64 = 2.054332446e-01;
    pub const FC: f64 = 4.169739389e-03;
    pub const GC: f64 = 4.687195829e-05;
    pub const HC: f64 = 2.252755540e-07;
    pub const AD: f64 = 16.446;
    pub const BD: f64 = 13.;
    pub const CD: f64 = 26.210665;
    pub const AE: f64 = 93.576667419;
    pub const BE: f64 = 2.747477419;
    pub const AF: f64 = 8.834924130;
    pub const BF: f64 = 20.;
    pub const CF: f64 = 58.558326413;
    pub const AG: f64 = 16.;
    pub const BG: f64 = 12.;
    pub const CG: f64 = 55.;
    pub const AH: f64 = 9.519259302;
    pub const BH: f64 = 20.5;
    pub const CH: f64 = 49.5;
    /// Section joints, ascending: H|G, G|F, F|E, E|D, D|C, C|B, B|A.
    pub const JOINTS: [f64; 7] = [
        -62.764705882,
        -49.662510381,
        -39.764473993,
        -38.426669071,
        -35.0,
        -26.0,
        32.15796,
    ];
}

/// Polynomial coefficients in mm (F in mm of S in mm) converted to SI: $c_k 10^{3(k-1)}$.
fn poly_mm_to_si(c_mm: &[f64]) -> Segment {
    let coeffs = c_mm
        .iter()
        .enumerate()
        .map(|(k, &c)| c * 1000f64.powi(k as i32 - 1))
        .collect();
    Segment::Poly { coeffs }
}

/// Arc given in mm as $F = c_F \pm \sqrt{R^2 - (S - c_S)^2}$, converted to SI.
fn arc_mm(cs: f64, cf: f64, r: f64, upper: bool) -> Segment {
    Segment::Arc {
        cs: cs * 1e-3,
        cf: cf * 1e-3,
        r: r * 1e-3,
        upper,
    }
}

/// The S1002 curve the built-in spline interpolates: [`s1002_sections`] with section C joined
/// to its neighbours in value and slope (see below), from `start` \[m\] to +0.060 m.
///
/// EN 13715 designs section C to join B (at S = -26 mm) and D (at -35 mm) with continuous
/// value, slope and curvature, but its rounded 10-digit coefficients leave value jumps of
/// 3.7e-5 mm and 1.2e-4 mm and slope jumps of 3.2e-6 and 7.7e-6. A spline with knots a few
/// µm apart at the joints turns those into curvature spikes of several hundred 1/m (a
/// "radius" of 2 mm in the flange root). So section C gets the cubic Hermite correction
/// $p(S)$ that makes both joints C1: at most 1.2e-4 mm, below the standard's own rounding;
/// the curvature it adds is below 1e-5 1/mm.
pub fn s1002_curve(start: f64) -> Result<AnalyticCurve, ProfileError> {
    let raw = s1002_sections(start)?;
    let mut pieces = raw.pieces().to_vec();
    let ic = pieces
        .iter()
        .position(|p| p.label == "C")
        .expect("section C");
    let (sa, sb) = (pieces[ic].s0, pieces[ic].s1);
    let c = &pieces[ic].segment;
    let (d, b) = (
        pieces[ic - 1].segment.eval(sa),
        pieces[ic + 1].segment.eval(sb),
    );
    let (ca, cb) = (c.eval(sa), c.eval(sb));
    // Hermite data of the correction at both ends, local variable t = s - sa on [0, l].
    let l = sb - sa;
    let (p0, m0) = (d.value - ca.value, d.slope - ca.slope);
    let (p1, m1) = (b.value - cb.value, b.slope - cb.slope);
    let a2 = (3.0 * (p1 - p0) / l - 2.0 * m0 - m1) / l;
    let a3 = (m0 + m1 - 2.0 * (p1 - p0) / l) / (l * l);
    // p = p0 + m0 t + a2 t^2 + a3 t^3 with t = s - sa, expanded in powers of s.
    let corr = [
        p0 - m0 * sa + a2 * sa * sa - a3 * sa * sa * sa,
        m0 - 2.0 * a2 * sa + 3.0 * a3 * sa * sa,
        a2 - 3.0 * a3 * sa,
        a3,
    ];
    if let Segment::Poly { coeffs } = &mut pieces[ic].segment {
        for (k, v) in corr.iter().enumerate() {
            coeffs[k] += v;
        }
    }
    AnalyticCurve::new(pieces)
}

/// The EN 13715 S1002 sections A–H in SI exactly as the standard gives them, from `start`
/// \[m\] (the flange back is at -0.070 m; the built-in spline starts at [`S1002_START`]) to
/// the field side at +0.060 m. The built-in profile uses [`s1002_curve`], which joins section
/// C to its neighbours.
pub fn s1002_sections(start: f64) -> Result<AnalyticCurve, ProfileError> {
    use s1002_mm::*;
    ensure_param(
        (-0.070..JOINTS[0] * 1e-3).contains(&start),
        "start",
        start,
        "a lateral coordinate in [-0.070, -0.0627647) m (section H)",
    )?;
    let j: Vec<f64> = JOINTS.iter().map(|x| x * 1e-3).collect();
    let pieces = vec![
        Piece {
            s0: start,
            s1: j[0],
            segment: arc_mm(-CH, AH, BH, true),
            label: "H",
        },
        Piece {
            s0: j[0],
            s1: j[1],
            segment: arc_mm(-CG, AG, BG, true),
            label: "G",
        },
        Piece {
            s0: j[1],
            s1: j[2],
            segment: arc_mm(-CF, AF, BF, true),
            label: "F",
        },
        Piece {
            s0: j[2],
            s1: j[3],
            segment: Segment::Line {
                a: -AE * 1e-3,
                b: -BE,
            },
            label: "E",
        },
        Piece {
            s0: j[3],
            s1: j[4],
            segment: arc_mm(-CD, AD, BD, false),
            label: "D",
        },
        Piece {
            s0: j[4],
            s1: j[5],
            segment: poly_mm_to_si(&[-AC, -BC, -CC, -DC, -EC, -FC, -GC, -HC]),
            label: "C",
        },
        Piece {
            s0: j[5],
            s1: j[6],
            segment: poly_mm_to_si(&[AB, -BB, CB, -DB, EB, -FB, GB, -HB, IB]),
            label: "B",
        },
        Piece {
            s0: j[6],
            s1: 0.060,
            segment: Segment::Line {
                a: AA * 1e-3,
                b: -BA,
            },
            label: "A",
        },
    ];
    AnalyticCurve::new(pieces)
}

/// The S1002 wheel (EN 13715), flange angle 70°, flange height 28 mm, flange thickness
/// 32.5 mm, qR 10.8 mm; spline from s = -69.5 mm to +60 mm, `flange_back` = -0.070 m.
///
/// ```
/// let w = wheelrail_core::profile::builtin::s1002();
/// let f = w.curve.eval(-0.055).unwrap().value; // flange tip, F(-55 mm) = 28 mm
/// assert!((f - 0.028).abs() < 1e-6);
/// ```
pub fn s1002() -> WheelProfile {
    let curve = s1002_curve(S1002_START).expect("the S1002 sections are valid");
    let spline = curve
        .to_spline(DEFAULT_SPACING)
        .expect("the S1002 samples are increasing and finite");
    WheelProfile {
        curve: ProfileCurve {
            name: "S1002".into(),
            spline,
        },
        flange_back: -0.070,
    }
}
