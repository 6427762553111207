//! Key dimensions of wheel and rail profiles: what an engineer checks first.
//!
//! Wheel (EN 15313 / EN 13715 definitions, in the [`WheelProfile`] frame, taping line at
//! `s = 0`):
//! - **flange height** $S_h$: $f_w$ at the flange tip (the highest point of the flange, $s < 0$)
//!   minus $f_w(0)$;
//! - **flange thickness** $S_d$: lateral distance from the flange back to the flank point
//!   10 mm above the taping line;
//! - **qR**: lateral distance between the flank point 10 mm above the taping line and the flank
//!   point 2 mm below the flange tip;
//! - **flange angle**: the largest inclination of the flank, $\max \arctan(-f_w')$ between the
//!   tip and the taping line.
//!
//! S1002 new: $S_h$ = 28 mm, $S_d$ = 32.5 mm, qR = 10.8 mm, flange angle 70°.
//!
//! Rail (in the [`RailProfile`] frame): the top of rail (highest point), the **crown radius**
//! $1/|z_r''|$ there, and the **gauge point**: the point on the gauge side (negative `s`)
//! 14 mm below the top (profiles.md; EN 13848-1). The **head width** is measured at the same
//! depth, between the gauge-side and the field-side points.

use crate::error::ProfileError;

use super::spline::CubicSpline;
use super::{RailProfile, WheelProfile};

/// Height above the taping line of the flange thickness point \[m\].
pub const SD_HEIGHT: f64 = 0.010;
/// Depth below the flange tip of the qR point \[m\].
pub const QR_DEPTH: f64 = 0.002;
/// Depth below the top of rail of the gauge point \[m\].
pub const GAUGE_POINT_DEPTH: f64 = 0.014;

/// Key dimensions of a wheel profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelDimensions {
    /// Flange height $S_h$ above the taping line \[m\], e.g. 0.028 (S1002).
    pub flange_height: f64,
    /// Flange thickness $S_d$ \[m\], e.g. 0.0325 (S1002 new).
    pub flange_thickness: f64,
    /// qR dimension \[m\], e.g. 0.0108 (S1002 new); negative for a flange lower than 12 mm.
    pub qr: f64,
    /// Flange angle: largest flank inclination from the horizontal \[rad\], e.g. 1.2217 (70°).
    pub flange_angle: f64,
    /// Lateral coordinate of the flange tip \[m\], e.g. -0.055 (S1002).
    pub tip_s: f64,
    /// Lateral coordinate of the flank point 10 mm above the taping line \[m\], e.g. -0.0375.
    pub sd_s: f64,
    /// Lateral coordinate of the flank point 2 mm below the flange tip \[m\], e.g. -0.04829.
    pub qr_s: f64,
    /// Lateral coordinate where the flank is steepest \[m\].
    pub flange_angle_s: f64,
}

/// Key dimensions of a rail profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RailDimensions {
    /// Lateral coordinate of the top of rail (highest point) \[m\], e.g. 0 (UIC60).
    pub top_s: f64,
    /// Height of the top of rail $z_r$ \[m\], e.g. 0 (built-in rails).
    pub top_z: f64,
    /// Crown radius at the top, $1/|z_r''|$ \[m\], e.g. 0.300 (UIC60); infinite on a flat top.
    pub crown_radius: f64,
    /// Lateral coordinate of the gauge point, 14 mm below the top on the gauge side (negative
    /// `s`) \[m\], e.g. -0.035981 (UIC60), -0.043031 (the canted Manchester rail).
    pub gauge_point_s: f64,
    /// Lateral coordinate of the field-side point 14 mm below the top \[m\].
    pub field_point_s: f64,
    /// Head width 14 mm below the top \[m\], e.g. 0.071963 (UIC60, whose nominal 72 mm is the
    /// width at the corner/flank transitions 14.30 mm below the top).
    pub head_width: f64,
}

impl WheelProfile {
    /// Key dimensions (module docs); an error when the profile has no flange that reaches
    /// 10 mm above the taping line, or does not contain the taping line `s = 0`.
    pub fn dimensions(&self) -> Result<WheelDimensions, ProfileError> {
        let sp = &self.curve.spline;
        let (lo, hi) = sp.range();
        if !(lo < 0.0 && hi >= 0.0) {
            return Err(ProfileError::Geometry(format!(
                "wheel profile {:?} spans [{lo}, {hi}] m and does not contain the taping \
                 line s = 0 with the flange at s < 0",
                self.name()
            )));
        }
        let f0 = self.curve.eval_clamped(0.0, &mut 0).value;
        let (tip_s, tip_f) = maximum(sp, lo, 0.0);
        let flange_height = tip_f - f0;
        let sd_level = f0 + SD_HEIGHT;
        let sd_s = first_crossing(sp, tip_s, 0.0, sd_level).ok_or_else(|| {
            ProfileError::Geometry(format!(
                "wheel profile {:?}: no flank point 10 mm above the taping line (flange \
                 height {:.6} m)",
                self.name(),
                flange_height
            ))
        })?;
        // Searched up to the taping line, so that a flange lower than 12 mm (qR point below
        // the Sd point) gives a negative qR rather than no value.
        let qr_s = first_crossing(sp, tip_s, 0.0, tip_f - QR_DEPTH).ok_or_else(|| {
            ProfileError::Geometry(format!(
                "wheel profile {:?}: no flank point 2 mm below the flange tip",
                self.name()
            ))
        })?;
        let (flange_angle_s, max_drop) = max_negative_slope(sp, tip_s, 0.0);
        Ok(WheelDimensions {
            flange_height,
            flange_thickness: sd_s - self.flange_back,
            qr: sd_s - qr_s,
            flange_angle: max_drop.atan(),
            tip_s,
            sd_s,
            qr_s,
            flange_angle_s,
        })
    }
}

impl RailProfile {
    /// Key dimensions (module docs); an error when the head does not reach 14 mm below its
    /// top on both sides.
    pub fn dimensions(&self) -> Result<RailDimensions, ProfileError> {
        let sp = &self.curve.spline;
        let (lo, hi) = sp.range();
        let (top_s, top_z) = maximum(sp, lo, hi);
        let second = self.curve.eval_clamped(top_s, &mut 0).second;
        let crown_radius = if second < 0.0 {
            -1.0 / second
        } else {
            f64::INFINITY
        };
        let level = top_z - GAUGE_POINT_DEPTH;
        let missing = |side: &str| {
            ProfileError::Geometry(format!(
                "rail profile {:?} does not reach 14 mm below its top (z = {top_z} m at \
                 s = {top_s} m) on the {side} side",
                self.name()
            ))
        };
        let gauge_point_s = last_crossing(sp, lo, top_s, level).ok_or_else(|| missing("gauge"))?;
        let field_point_s = first_crossing(sp, top_s, hi, level).ok_or_else(|| missing("field"))?;
        Ok(RailDimensions {
            top_s,
            top_z,
            crown_radius,
            gauge_point_s,
            field_point_s,
            head_width: field_point_s - gauge_point_s,
        })
    }
}

/// Cubic coefficients [a, b, c, d] of interval `i` (same arithmetic as `CubicSpline::from_parts`).
fn coeffs(sp: &CubicSpline, i: usize) -> [f64; 4] {
    let (x, y, m) = (sp.knots(), sp.values(), sp.knot_second_derivatives());
    let h = x[i + 1] - x[i];
    [
        y[i],
        (y[i + 1] - y[i]) / h - h * (2.0 * m[i] + m[i + 1]) / 6.0,
        0.5 * m[i],
        (m[i + 1] - m[i]) / (6.0 * h),
    ]
}

/// Intervals overlapping [a, b], each with the part of it inside [a, b] as offsets t0..t1.
fn pieces(sp: &CubicSpline, a: f64, b: f64) -> impl Iterator<Item = (usize, f64, f64)> + '_ {
    let x = sp.knots();
    let first = x.partition_point(|&k| k <= a).saturating_sub(1);
    (first..x.len() - 1)
        .take_while(move |&i| x[i] < b)
        .map(move |i| (i, a.max(x[i]) - x[i], b.min(x[i + 1]) - x[i]))
}

fn poly(c: &[f64; 4], t: f64) -> f64 {
    c[0] + t * (c[1] + t * (c[2] + t * c[3]))
}

/// Roots of b + 2 c t + 3 d t^2 in (t0, t1).
fn critical_points(c: &[f64; 4], t0: f64, t1: f64) -> impl Iterator<Item = f64> {
    let (qa, qb, qc) = (3.0 * c[3], 2.0 * c[2], c[1]);
    let mut r = [f64::NAN; 2];
    if qa.abs() > 1e-300 {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let sq = disc.sqrt();
            let q = -0.5 * (qb + qb.signum() * sq);
            r = [q / qa, if q != 0.0 { qc / q } else { f64::NAN }];
        }
    } else if qb != 0.0 {
        r[0] = -qc / qb;
    }
    r.into_iter().filter(move |t| *t > t0 && *t < t1)
}

/// Position and value of the maximum of the spline on [a, b].
fn maximum(sp: &CubicSpline, a: f64, b: f64) -> (f64, f64) {
    let mut best = (a, f64::NEG_INFINITY);
    for (i, t0, t1) in pieces(sp, a, b) {
        let c = coeffs(sp, i);
        for t in [t0, t1].into_iter().chain(critical_points(&c, t0, t1)) {
            let v = poly(&c, t);
            if v > best.1 {
                best = (sp.knots()[i] + t, v);
            }
        }
    }
    best
}

/// Position and value of the largest -f' on [a, b].
fn max_negative_slope(sp: &CubicSpline, a: f64, b: f64) -> (f64, f64) {
    let mut best = (a, f64::NEG_INFINITY);
    for (i, t0, t1) in pieces(sp, a, b) {
        let c = coeffs(sp, i);
        let slope = |t: f64| c[1] + t * (2.0 * c[2] + 3.0 * t * c[3]);
        let mut ts = vec![t0, t1];
        if c[3] != 0.0 {
            let tv = -c[2] / (3.0 * c[3]);
            if tv > t0 && tv < t1 {
                ts.push(tv);
            }
        }
        for t in ts {
            let v = -slope(t);
            if v > best.1 {
                best = (sp.knots()[i] + t, v);
            }
        }
    }
    best
}

/// Root of poly(c) - level on [t0, t1] where the sign changes (bisection to round-off).
fn solve_on(c: &[f64; 4], mut t0: f64, mut t1: f64, level: f64) -> f64 {
    let g0 = poly(c, t0) - level;
    for _ in 0..200 {
        let tm = 0.5 * (t0 + t1);
        if tm <= t0 || tm >= t1 {
            break;
        }
        let gm = poly(c, tm) - level;
        if (gm < 0.0) == (g0 < 0.0) && gm != 0.0 {
            t0 = tm;
        } else {
            t1 = tm;
        }
    }
    0.5 * (t0 + t1)
}

/// Sub-intervals of interval `c` on [t0, t1] split at the critical points (monotone parts).
fn monotone_parts(c: &[f64; 4], t0: f64, t1: f64) -> Vec<(f64, f64)> {
    let mut cuts: Vec<f64> = critical_points(c, t0, t1).collect();
    cuts.sort_by(f64::total_cmp);
    let mut out = Vec::with_capacity(3);
    let mut prev = t0;
    for t in cuts.into_iter().chain([t1]) {
        if t > prev {
            out.push((prev, t));
        }
        prev = t;
    }
    out
}

/// First `s` in [a, b] (scanning from `a`) where the spline crosses `level`.
fn first_crossing(sp: &CubicSpline, a: f64, b: f64, level: f64) -> Option<f64> {
    for (i, t0, t1) in pieces(sp, a, b) {
        let c = coeffs(sp, i);
        for (u0, u1) in monotone_parts(&c, t0, t1) {
            let (g0, g1) = (poly(&c, u0) - level, poly(&c, u1) - level);
            if g0 == 0.0 {
                return Some(sp.knots()[i] + u0);
            }
            if g1 == 0.0 {
                return Some(sp.knots()[i] + u1);
            }
            if (g0 < 0.0) != (g1 < 0.0) {
                return Some(sp.knots()[i] + solve_on(&c, u0, u1, level));
            }
        }
    }
    None
}

/// Last `s` in [a, b] (scanning from `b` down) where the spline crosses `level`.
fn last_crossing(sp: &CubicSpline, a: f64, b: f64, level: f64) -> Option<f64> {
    let parts: Vec<(usize, f64, f64)> = pieces(sp, a, b).collect();
    for &(i, t0, t1) in parts.iter().rev() {
        let c = coeffs(sp, i);
        for (u0, u1) in monotone_parts(&c, t0, t1).into_iter().rev() {
            let (g0, g1) = (poly(&c, u0) - level, poly(&c, u1) - level);
            if g1 == 0.0 {
                return Some(sp.knots()[i] + u1);
            }
            if g0 == 0.0 {
                return Some(sp.knots()[i] + u0);
            }
            if (g0 < 0.0) != (g1 < 0.0) {
                return Some(sp.knots()[i] + solve_on(&c, u0, u1, level));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossings_and_maximum_on_a_parabola() {
        // f = 1 - s^2 on [-1, 1] (a cubic spline reproduces it exactly)
        let s: Vec<f64> = (0..=20).map(|i| -1.0 + 0.1 * i as f64).collect();
        let f: Vec<f64> = s.iter().map(|x| 1.0 - x * x).collect();
        let sp = CubicSpline::interpolate(&s, &f).unwrap();
        let (xm, fm) = maximum(&sp, -1.0, 1.0);
        assert!(xm.abs() < 1e-12 && (fm - 1.0).abs() < 1e-12);
        let r = first_crossing(&sp, 0.0, 1.0, 0.75).unwrap();
        assert!((r - 0.5).abs() < 1e-12, "{r}");
        let l = last_crossing(&sp, -1.0, 0.0, 0.75).unwrap();
        assert!((l + 0.5).abs() < 1e-12, "{l}");
        // between knots: 1 - s^2 = 0.5 at s = -1/sqrt(2)
        let l = last_crossing(&sp, -1.0, 0.0, 0.5).unwrap();
        assert!((l + 0.5f64.sqrt()).abs() < 1e-12, "{l}");
        assert!(first_crossing(&sp, 0.0, 1.0, 1.5).is_none());
        let (xs, v) = max_negative_slope(&sp, 0.0, 1.0);
        assert!((xs - 1.0).abs() < 1e-12 && (v - 2.0).abs() < 1e-9);
    }
}
