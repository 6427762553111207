//! Exact piecewise-analytic profile curves (straight lines, circular arcs, polynomials) and
//! their sampling into spline knots.
//!
//! Standard profiles are defined by sections: EN 13715 gives S1002 as polynomials, circular arcs
//! and straight lines; rail heads (UIC60/60E1) are tangent-continuous arcs and a straight flank.
//! An [`AnalyticCurve`] holds such a definition as a function $f(s)$ (SI, same frames as
//! [`super::WheelProfile`] and [`super::RailProfile`]), evaluates it exactly with its first two
//! derivatives, and turns it into a [`CubicSpline`] by [sampling](AnalyticCurve::sample) it
//! uniformly in arc length with every section joint as a knot.
//!
//! Arcs in function form: an arc of radius $R$ centred at $(c_s, c_f)$ is
//! $f = c_f \pm \sqrt{R^2 - (s - c_s)^2}$ (`+`: upper half, the curve bulges toward $+f$),
//! with $f' = \mp (s - c_s)/w$ and $f'' = \mp R^2 / w^3$, $w = \sqrt{R^2 - (s - c_s)^2}$.

use crate::error::ProfileError;

use super::spline::{CubicSpline, SplinePoint};

/// One analytic section $f(s)$ of a profile.
#[derive(Clone, Debug, PartialEq)]
pub enum Segment {
    /// Straight line $f = a + b\,s$.
    Line {
        /// Value at s = 0 \[m\].
        a: f64,
        /// Slope [-].
        b: f64,
    },
    /// Circular arc $f = c_f \pm \sqrt{R^2 - (s - c_s)^2}$.
    Arc {
        /// Lateral coordinate of the centre \[m\].
        cs: f64,
        /// Height of the centre \[m\].
        cf: f64,
        /// Radius \[m\], > 0.
        r: f64,
        /// `true`: upper half (`+`, centre below the curve); `false`: lower half.
        upper: bool,
    },
    /// Polynomial $f = \sum_k c_k s^k$.
    Poly {
        /// Coefficients $c_0, c_1, \dots$ (SI: $c_k$ in [m^(1-k)]).
        coeffs: Vec<f64>,
    },
}

impl Segment {
    /// Value, slope and second derivative at `s` (no range check; an arc evaluated beyond its
    /// circle returns NaN).
    pub fn eval(&self, s: f64) -> SplinePoint {
        match self {
            Segment::Line { a, b } => SplinePoint {
                value: a + b * s,
                slope: *b,
                second: 0.0,
            },
            Segment::Arc { cs, cf, r, upper } => {
                let u = s - cs;
                let w2 = r * r - u * u;
                // At a vertical tangent (|u| = r) rounding may leave w2 a few ulps negative.
                let w = if w2 < 0.0 && w2 > -1e-12 * r * r {
                    0.0
                } else {
                    w2.sqrt()
                };
                let sign = if *upper { 1.0 } else { -1.0 };
                SplinePoint {
                    value: cf + sign * w,
                    slope: -sign * u / w,
                    second: -sign * r * r / (w * w * w),
                }
            }
            Segment::Poly { coeffs } => {
                let (mut v, mut d1, mut d2) = (0.0, 0.0, 0.0);
                for &c in coeffs.iter().rev() {
                    d2 = d2 * s + 2.0 * d1;
                    d1 = d1 * s + v;
                    v = v * s + c;
                }
                SplinePoint {
                    value: v,
                    slope: d1,
                    second: d2,
                }
            }
        }
    }
}

/// A section of a profile: a [`Segment`] on the interval `[s0, s1]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Piece {
    /// Start of the section \[m\].
    pub s0: f64,
    /// End of the section \[m\], > `s0`.
    pub s1: f64,
    /// The function on `[s0, s1]`.
    pub segment: Segment,
    /// Name of the section, e.g. `"A"` (EN 13715) or `"root arc"`.
    pub label: &'static str,
}

/// A profile function defined exactly by contiguous analytic sections.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalyticCurve {
    pieces: Vec<Piece>,
}

/// Knot spacing along the curve used by the built-in profiles: 0.2 mm of arc length.
pub const DEFAULT_SPACING: f64 = 0.2e-3;

impl AnalyticCurve {
    /// Builds a curve from sections ordered by `s`, each starting where the previous one ends
    /// (to 1e-12 m), with every value finite on its interval.
    pub fn new(pieces: Vec<Piece>) -> Result<Self, ProfileError> {
        if pieces.is_empty() {
            return Err(ProfileError::Geometry(
                "an analytic curve needs at least one section".into(),
            ));
        }
        for (i, p) in pieces.iter().enumerate() {
            if !(p.s0.is_finite() && p.s1.is_finite() && p.s1 > p.s0) {
                return Err(ProfileError::Geometry(format!(
                    "section {i} ({}) has an empty or invalid interval [{}, {}] m",
                    p.label, p.s0, p.s1
                )));
            }
            if i > 0 && (p.s0 - pieces[i - 1].s1).abs() > 1e-12 {
                return Err(ProfileError::Geometry(format!(
                    "section {i} ({}) starts at s = {} m but the previous one ends at {} m",
                    p.label,
                    p.s0,
                    pieces[i - 1].s1
                )));
            }
            for s in [p.s0, 0.5 * (p.s0 + p.s1), p.s1] {
                let v = p.segment.eval(s);
                // The end of an arc may sit exactly on its vertical tangent: value finite.
                if !v.value.is_finite() {
                    return Err(ProfileError::Geometry(format!(
                        "section {i} ({}) is not defined at s = {s} m",
                        p.label
                    )));
                }
            }
        }
        Ok(Self { pieces })
    }

    /// The sections.
    pub fn pieces(&self) -> &[Piece] {
        &self.pieces
    }

    /// Lowest and highest lateral coordinate \[m\].
    pub fn range(&self) -> (f64, f64) {
        (self.pieces[0].s0, self.pieces[self.pieces.len() - 1].s1)
    }

    /// Index of the section holding `s` (at a joint: the section on the right, except at the
    /// right end), or `None` outside the range.
    pub fn piece_index(&self, s: f64) -> Option<usize> {
        let (lo, hi) = self.range();
        if !(s >= lo && s <= hi) {
            return None;
        }
        let i = self.pieces.partition_point(|p| p.s0 <= s).saturating_sub(1);
        Some(i.min(self.pieces.len() - 1))
    }

    /// Exact value and derivatives at `s` \[m\], or `None` outside the range.
    pub fn eval(&self, s: f64) -> Option<SplinePoint> {
        self.piece_index(s).map(|i| self.pieces[i].segment.eval(s))
    }

    /// Knots `(s, f)` spaced about `spacing` \[m\] apart in arc length, with every section joint
    /// (and both ends) as a knot. At a joint the value is the mean of the two sections' values
    /// (they agree to 1.2e-7 m for S1002, exactly for the built-up profiles).
    ///
    /// `spacing` must be finite and in [1e-5, 1e-2] m, and each section at most
    /// [`MAX_SECTION_NODES`] fine steps of spacing/32 long (1.25 m of arc at the default
    /// 0.2 mm, 6 cm at 1e-5 m): otherwise a [`ParamError`](crate::ParamError) naming it.
    pub fn sample(&self, spacing: f64) -> Result<(Vec<f64>, Vec<f64>), ProfileError> {
        crate::error::ensure_param(
            spacing.is_finite() && (1e-5..=1e-2).contains(&spacing),
            "spacing",
            spacing,
            "a knot spacing in [1e-5, 1e-2] m (e.g. 2e-4)",
        )?;
        let mut s_out = Vec::new();
        let mut f_out = Vec::new();
        for (i, p) in self.pieces.iter().enumerate() {
            let ts = arc_length_nodes(&p.segment, p.s0, p.s1, spacing)?;
            let start = if i == 0 { 0 } else { 1 };
            for (k, &s) in ts.iter().enumerate().skip(start) {
                let mut f = p.segment.eval(s).value;
                if k == ts.len() - 1 && i + 1 < self.pieces.len() {
                    f = 0.5 * (f + self.pieces[i + 1].segment.eval(s).value);
                }
                s_out.push(s);
                f_out.push(f);
            }
        }
        Ok((s_out, f_out))
    }

    /// Interpolating spline through [`sample`](Self::sample)`(spacing)`.
    pub fn to_spline(&self, spacing: f64) -> Result<CubicSpline, ProfileError> {
        let (s, f) = self.sample(spacing)?;
        CubicSpline::interpolate(&s, &f)
    }
}

/// Smallest knot spacing, at section joints and ends, as a fraction of the nominal spacing.
const JOINT_REFINEMENT: f64 = 1.0 / 32.0;
/// Growth of the knot spacing per unit arc length away from a joint [-].
const GRADING: f64 = 0.25;

/// Nodes on `[s0, s1]` (both ends included) about `spacing` apart in arc length, graded
/// finer toward both ends.
///
/// The spacing at arc-length distance $d$ from the nearer end is
/// $h(d) = \min(H, H/32 + 0.25\,d)$ with $H$ = `spacing`: 1/32 of it at the joint, the full
/// spacing from 0.78 mm of arc on (for $H$ = 0.2 mm). The refinement damps the ringing that a C2 spline
/// shows next to a jump in curvature (arc/line joints), which otherwise shifts the slope by
/// ~0.05° next to the S1002 flank. Nodes are placed at equal steps of
/// $N(l) = \int_0^l d\lambda / h(\lambda)$; the arc length is tabulated on fine chords of the
/// exact curve (relative error ~1e-6) and inverted by linear interpolation.
fn arc_length_nodes(
    seg: &Segment,
    s0: f64,
    s1: f64,
    spacing: f64,
) -> Result<Vec<f64>, ProfileError> {
    let point = |s: f64| seg.eval(s).value;
    // First pass: a coarse length estimate to size the table.
    let coarse = 256;
    let mut len = 0.0;
    let mut prev = point(s0);
    for j in 1..=coarse {
        let s = s0 + (s1 - s0) * j as f64 / coarse as f64;
        let v = point(s);
        len += ((s1 - s0) / coarse as f64).hypot(v - prev);
        prev = v;
    }
    let h0 = spacing * JOINT_REFINEMENT;
    // bound the tables before allocating them (the cast would saturate, `* 8` overflow)
    crate::error::ensure_param(
        len.is_finite() && len / h0 <= MAX_SECTION_NODES as f64,
        "section arc length / (spacing / 32)",
        len / h0,
        "at most MAX_SECTION_NODES = 200000 fine steps per section",
    )?;
    let m = (((len / h0).ceil() as usize) * 8).max(coarse);
    let mut table_s = Vec::with_capacity(m + 1);
    let mut table_l = Vec::with_capacity(m + 1);
    table_s.push(s0);
    table_l.push(0.0);
    let mut prev = point(s0);
    let mut acc = 0.0;
    for j in 1..=m {
        let s = s0 + (s1 - s0) * j as f64 / m as f64;
        let v = point(s);
        acc += ((s1 - s0) / m as f64).hypot(v - prev);
        prev = v;
        table_s.push(s);
        table_l.push(acc);
    }
    // Cumulative interval count N(l) on the table (trapezoid rule on 1/h).
    let h = |l: f64| spacing.min(h0 + GRADING * l.min(acc - l).max(0.0));
    let mut table_n = Vec::with_capacity(m + 1);
    table_n.push(0.0);
    for j in 1..=m {
        let (la, lb) = (table_l[j - 1], table_l[j]);
        let dn = 0.5 * (lb - la) * (1.0 / h(la) + 1.0 / h(lb));
        table_n.push(table_n[j - 1] + dn);
    }
    let n_tot = table_n[m];
    let n = (n_tot.round() as usize).max(1);
    let mut nodes = Vec::with_capacity(n + 1);
    nodes.push(s0);
    let mut j = 0;
    for k in 1..n {
        let target = n_tot * k as f64 / n as f64;
        while table_n[j + 1] < target {
            j += 1;
        }
        let t = (target - table_n[j]) / (table_n[j + 1] - table_n[j]);
        nodes.push(table_s[j] + t * (table_s[j + 1] - table_s[j]));
    }
    nodes.push(s1);
    Ok(nodes)
}

/// Largest arc length of one section in units of the finest knot spacing (spacing / 32):
/// its fine table then holds at most 1.6e6 entries (about 40 MB); the finest built-in
/// sampling (S1002 at 0.2 mm) needs 1e4.
pub const MAX_SECTION_NODES: usize = 200_000;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_derivatives_match_finite_differences() {
        let segs = [
            Segment::Line { a: 0.1, b: -0.05 },
            Segment::Arc {
                cs: 0.01,
                cf: 0.02,
                r: 0.013,
                upper: false,
            },
            Segment::Arc {
                cs: 0.0,
                cf: 0.01,
                r: 0.02,
                upper: true,
            },
            Segment::Poly {
                coeffs: vec![1e-3, -0.03, 1.5, -28.0, 60.0],
            },
        ];
        let h = 1e-6;
        for seg in &segs {
            for s in [-0.002, 0.0, 0.004, 0.012] {
                let p = seg.eval(s);
                let (m, q) = (seg.eval(s - h), seg.eval(s + h));
                let d1 = (q.value - m.value) / (2.0 * h);
                let d2 = (q.slope - m.slope) / (2.0 * h);
                assert!(
                    (p.slope - d1).abs() < 1e-6 * (1.0 + d1.abs()),
                    "{seg:?} at {s}"
                );
                assert!(
                    (p.second - d2).abs() < 1e-5 * (1.0 + d2.abs()),
                    "{seg:?} at {s}"
                );
            }
        }
    }

    #[test]
    fn nodes_are_uniform_in_arc_length_on_an_arc_away_from_the_ends() {
        // Upper half circle of radius 10 mm from -9 mm to +9 mm (22.4 mm of arc): in the
        // middle the arc between nodes must be the nominal 0.2 mm (equal angle steps); at the
        // ends 1/32 of it.
        let seg = Segment::Arc {
            cs: 0.0,
            cf: 0.0,
            r: 0.01,
            upper: true,
        };
        let nodes = arc_length_nodes(&seg, -0.009, 0.009, 0.2e-3).unwrap();
        let arc: Vec<f64> = nodes.iter().map(|&s| 0.01 * (s / 0.01).asin()).collect();
        let steps: Vec<f64> = arc.windows(2).map(|w| w[1] - w[0]).collect();
        let mid = &steps[steps.len() / 2 - 20..steps.len() / 2 + 20];
        for d in mid {
            assert!((d - 0.2e-3).abs() < 0.01e-3, "middle step {d}");
        }
        assert!(
            (steps[0] - 0.2e-3 / 32.0).abs() < 0.003e-3,
            "first step {}",
            steps[0]
        );
        for w in steps[..steps.len() / 2].windows(2) {
            assert!(w[1] >= w[0] * 0.999, "steps grow away from the end");
        }
    }
}
