//! Built-in profiles (S1002 wheel, UIC60 rail, stand-ins for the paper's 1067 mm gauge pair) and
//! parametric wheel and rail builders.
//!
//! Every built-in profile is an exact [`AnalyticCurve`] (its sections as the standard defines
//! them) sampled uniformly in arc length every [`DEFAULT_SPACING`] = 0.2 mm, with every section
//! joint as a knot, and interpolated by a not-a-knot [`CubicSpline`](super::CubicSpline). The exact curves are
//! available too ([`s1002_sections`], [`ParametricWheel::curve`], [`ParametricRail::curve`]) so
//! that the spline can be checked against them.
//!
//! | name | function | what |
//! |---|---|---|
//! | `"S1002"` | [`s1002`] | EN 13715 / UIC 510-2 S1002 wheel, flange back at s = -70 mm, spline from -69.5 mm |
//! | `"UIC60"` | [`uic60`] | UIC60 (60E1) rail head from R300/R80/R13 arcs and the flank, down to 35 mm depth |
//! | `"JP1067-WHEEL-STANDIN"` | [`jp1067_wheel`] | parametric stand-in for the JR wheel of the paper (65°, 1:20) |
//! | `"JP1067-RAIL-STANDIN"` | [`jp1067_rail`] | parametric stand-in for the JIS 50 kgN rail (65 mm head) |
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
//!
//! # UIC60 (60E1) rail head
//! Symmetric about the rail axis; $x$ lateral, $d$ depth below the crown: arc R300 centred at
//! $(0, 300)$ for $|x| \le 10.228$, arc R80 to $|x| = 26.0265$, arc R13 to $|x| = 36$, each
//! tangent to the previous; then the straight flank tangent to the R13 arc at
//! $(36, 14.303753)$, inclined 1:20.12 from the vertical (the nominal 1:20 of the drawing: the
//! arc end at exactly $x = 36$ and tangency fix it), down to a depth of 35 mm. In the library's
//! frame $s = x/1000$ and $z_r = -d/1000$ ($z_r = 0$ on the crown).
//!
//! # Parametric profiles
//! [`ParametricWheel`]: conical tread, flange root arc, straight flank at the flange angle, flange
//! tip arc and flange back arc, all tangent-continuous. [`ParametricRail`]: three tangent arcs
//! (crown, shoulder, gauge corner) and a straight flank, mirrored about the rail axis; UIC60 is
//! [`ParametricRail::uic60`].

use std::f64::consts::PI;

use crate::error::{ParamError, ProfileError, ensure_param, ensure_positive};

use super::analytic::{AnalyticCurve, DEFAULT_SPACING, Piece, Segment};
use super::dimensions::SD_HEIGHT;
use super::{ProfileCurve, RailProfile, WheelProfile};

/// Names accepted by [`builtin_wheel`].
pub const WHEEL_NAMES: &[&str] = &["S1002", "JP1067-WHEEL-STANDIN"];
/// Names accepted by [`builtin_rail`].
pub const RAIL_NAMES: &[&str] = &["UIC60", "JP1067-RAIL-STANDIN"];

/// Built-in wheel profile by name (case-insensitive): one of [`WHEEL_NAMES`].
///
/// ```
/// let w = wheelrail_core::profile::builtin::builtin_wheel("S1002").unwrap();
/// assert_eq!(w.flange_back, -0.070);
/// assert!(wheelrail_core::profile::builtin::builtin_wheel("S1003").is_err());
/// ```
pub fn builtin_wheel(name: &str) -> Result<WheelProfile, ProfileError> {
    match name.to_ascii_uppercase().as_str() {
        "S1002" => Ok(s1002()),
        "JP1067-WHEEL-STANDIN" => Ok(jp1067_wheel()),
        _ => Err(ProfileError::UnknownBuiltin {
            name: name.to_owned(),
            valid: WHEEL_NAMES.join(", "),
        }),
    }
}

/// Built-in rail profile by name (case-insensitive): one of [`RAIL_NAMES`].
pub fn builtin_rail(name: &str) -> Result<RailProfile, ProfileError> {
    match name.to_ascii_uppercase().as_str() {
        "UIC60" | "60E1" => Ok(uic60()),
        "JP1067-RAIL-STANDIN" => Ok(jp1067_rail()),
        _ => Err(ProfileError::UnknownBuiltin {
            name: name.to_owned(),
            valid: RAIL_NAMES.join(", "),
        }),
    }
}

// ---------------------------------------------------------------------------------------------
// S1002
// ---------------------------------------------------------------------------------------------

/// Start of the S1002 spline, 0.5 mm inside the flange back \[m\] (see the module docs).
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

// ---------------------------------------------------------------------------------------------
// Rails
// ---------------------------------------------------------------------------------------------

/// The UIC60 (60E1) rail head: R300/R80/R13 and the flank, to 35 mm depth (module docs).
///
/// ```
/// let r = wheelrail_core::profile::builtin::uic60();
/// let z = r.curve.eval(0.020).unwrap().value; // d(20 mm) = 1.11041 mm
/// assert!((z + 1.11041e-3).abs() < 1e-6);
/// ```
pub fn uic60() -> RailProfile {
    ParametricRail::uic60()
        .build_named("UIC60")
        .expect("the UIC60 parameters are valid")
}

/// Stand-in for the JIS 50 kgN rail of the paper's 1067 mm gauge example (**not** the JIS
/// profile, which is not public as data): a 65 mm wide head built like UIC60 from arcs,
/// [`ParametricRail::jp1067_standin`]: crown R300 over 18.5 mm (the UIC60 crown width scaled by
/// 65/72), shoulder R80, gauge corner R13, head width 65 mm, flank inclined 1:20 (the shoulder
/// transition follows from the tangencies: 43.98 mm wide), down to 35 mm depth. Intended with a
/// 1067 mm gauge; its gauge point (14 mm below the top) is 32.516 mm from the rail axis.
pub fn jp1067_rail() -> RailProfile {
    ParametricRail::jp1067_standin()
        .build_named("JP1067-RAIL-STANDIN")
        .expect("the JP1067 rail stand-in parameters are valid")
}

/// Stand-in for the JR wheel of the paper's 1067 mm gauge example (**not** the JR "modified
/// arc" tread, which is not public as data), [`ParametricWheel::jp1067_standin`]: conical tread
/// 1:20, flange angle 65° (as in the paper, Sec. 4), flange height 27 mm, flange root radius
/// 15 mm, flange tip radius 10 mm, flange thickness 30 mm (10 mm above the taping line), flange
/// back 57.5 mm from the taping line, field side 60 mm (wheel width 117.5 mm). Intended with a
/// nominal rolling radius of about 0.43 m. The flange back distance puts the taping lines of a
/// wheelset with the usual 990 mm back-to-back spacing of 1067 mm gauge stock at the paper's
/// 2a = 1.105 m, which leaves 8.5 mm of flangeway clearance per side on 1067 mm track.
pub fn jp1067_wheel() -> WheelProfile {
    ParametricWheel::jp1067_standin()
        .build_named("JP1067-WHEEL-STANDIN")
        .expect("the JP1067 wheel stand-in parameters are valid")
}

/// Tangent-continuous rail head: crown arc, shoulder arc, gauge corner arc, straight flank,
/// symmetric about the rail axis (`s = 0`). All lengths in \[m\].
///
/// Six numbers fix the three arcs and the flank: the radii, the crown width, the head width and
/// **exactly one** of `shoulder_width` (then the flank inclination follows from tangency) or
/// `flank_slope` (then the shoulder/corner transition follows). UIC60 is given by its widths
/// ([`uic60`](Self::uic60)); a 1:20 flank can be imposed instead with `flank_slope`.
#[derive(Clone, Debug, PartialEq)]
pub struct ParametricRail {
    /// Crown radius R1 \[m\], e.g. 0.300 (UIC60).
    pub crown_radius: f64,
    /// Width of the crown arc, 2·x1 \[m\], e.g. 0.020456 (UIC60).
    pub crown_width: f64,
    /// Shoulder radius R2 \[m\], < R1, e.g. 0.080.
    pub shoulder_radius: f64,
    /// Width at the shoulder/corner transition, 2·x2 \[m\], e.g. `Some(0.052053)` (UIC60); `None`
    /// when `flank_slope` is given.
    pub shoulder_width: Option<f64>,
    /// Gauge corner radius R3 \[m\], < R2, e.g. 0.013.
    pub corner_radius: f64,
    /// Head width at the corner/flank transition, 2·x3 \[m\], e.g. 0.072.
    pub head_width: f64,
    /// Flank inclination, lateral run per unit depth [-], e.g. `Some(1.0 / 20.0)`; `None` when
    /// `shoulder_width` is given.
    pub flank_slope: Option<f64>,
    /// Depth below the crown where the profile ends, on the flank \[m\], e.g. 0.035.
    pub flank_depth: f64,
}

impl Default for ParametricRail {
    /// UIC60.
    fn default() -> Self {
        Self::uic60()
    }
}

/// Derived geometry of one half (x >= 0) of a parametric rail head, (x, d) in \[m\].
#[derive(Clone, Copy, Debug)]
struct RailHalf {
    c1: (f64, f64),
    c2: (f64, f64),
    c3: (f64, f64),
    x1: f64,
    x2: f64,
    x3: f64,
    d3: f64,
    /// dx/dd of the flank.
    m: f64,
    x_end: f64,
}

impl ParametricRail {
    /// UIC60 (60E1): R300 over 20.456 mm, R80 to 52.053 mm, R13 to 72 mm, flank tangent to the
    /// R13 arc (1:20.12), to 35 mm depth.
    pub fn uic60() -> Self {
        Self {
            crown_radius: 0.300,
            crown_width: 0.020456,
            shoulder_radius: 0.080,
            shoulder_width: Some(0.052053),
            corner_radius: 0.013,
            head_width: 0.072,
            flank_slope: None,
            flank_depth: 0.035,
        }
    }

    /// The 1067 mm gauge rail stand-in of [`jp1067_rail`].
    pub fn jp1067_standin() -> Self {
        Self {
            crown_radius: 0.300,
            crown_width: 0.020456 * 65.0 / 72.0,
            shoulder_radius: 0.080,
            shoulder_width: None,
            corner_radius: 0.013,
            head_width: 0.065,
            flank_slope: Some(1.0 / 20.0),
            flank_depth: 0.035,
        }
    }

    fn validate(&self) -> Result<(), ProfileError> {
        ensure_positive("crown_radius", self.crown_radius)?;
        ensure_positive("shoulder_radius", self.shoulder_radius)?;
        ensure_positive("corner_radius", self.corner_radius)?;
        ensure_positive("crown_width", self.crown_width)?;
        ensure_positive("head_width", self.head_width)?;
        ensure_positive("flank_depth", self.flank_depth)?;
        ensure_param(
            self.shoulder_radius < self.crown_radius,
            "shoulder_radius",
            self.shoulder_radius,
            "a radius smaller than crown_radius (the arcs tighten toward the gauge corner)",
        )?;
        ensure_param(
            self.corner_radius < self.shoulder_radius,
            "corner_radius",
            self.corner_radius,
            "a radius smaller than shoulder_radius",
        )?;
        ensure_param(
            self.crown_width < self.head_width,
            "crown_width",
            self.crown_width,
            "a width smaller than head_width",
        )?;
        ensure_param(
            self.crown_width < 2.0 * self.crown_radius,
            "crown_width",
            self.crown_width,
            "a width smaller than twice crown_radius",
        )?;
        match (self.shoulder_width, self.flank_slope) {
            (Some(w2), None) => {
                ensure_param(
                    w2.is_finite() && w2 > self.crown_width && w2 < self.head_width,
                    "shoulder_width",
                    w2,
                    "a width between crown_width and head_width",
                )?;
            }
            (None, Some(m)) => {
                ensure_param(
                    m.is_finite() && m > 0.0 && m < 1.0,
                    "flank_slope",
                    m,
                    "an inclination in (0, 1), lateral run per unit depth, e.g. 0.05 (1:20)",
                )?;
            }
            (sw, fs) => {
                let show = |v: Option<f64>| v.map_or("None".to_string(), |x| format!("{x} m"));
                return Err(ProfileError::Geometry(format!(
                    "give exactly one of shoulder_width (here {}) and flank_slope (here {}): \
                     with both the head is over-determined, with neither under-determined",
                    show(sw),
                    show(fs).replace(" m", "")
                )));
            }
        }
        Ok(())
    }

    fn half(&self) -> Result<RailHalf, ProfileError> {
        self.validate()?;
        let (r1, r2, r3) = (self.crown_radius, self.shoulder_radius, self.corner_radius);
        let x1 = 0.5 * self.crown_width;
        let x3 = 0.5 * self.head_width;
        let c1 = (0.0, r1);
        let p1 = (x1, r1 - (r1 * r1 - x1 * x1).sqrt());
        let k = (r1 - r2) / r1;
        let c2 = (c1.0 + k * (p1.0 - c1.0), c1.1 + k * (p1.1 - c1.1));
        let (c3, x2, d3, m) = match (self.shoulder_width, self.flank_slope) {
            (Some(w2), _) => {
                let x2 = 0.5 * w2;
                let u = x2 - c2.0;
                if u.abs() >= r2 {
                    return Err(ProfileError::Geometry(format!(
                        "shoulder_width {w2} m is beyond the reach of the shoulder arc \
                         (centre at x = {} m, radius {r2} m)",
                        c2.0
                    )));
                }
                let p2 = (x2, c2.1 - (r2 * r2 - u * u).sqrt());
                let k = (r2 - r3) / r2;
                let c3 = (c2.0 + k * (p2.0 - c2.0), c2.1 + k * (p2.1 - c2.1));
                let u3 = x3 - c3.0;
                if u3 <= 0.0 || u3 >= r3 {
                    return Err(ProfileError::Geometry(format!(
                        "head_width {} m cannot end the gauge corner arc (centre at x = {} m, \
                         radius {r3} m): the flank would be vertical or overhanging",
                        self.head_width, c3.0
                    )));
                }
                let w = (r3 * r3 - u3 * u3).sqrt();
                let d3 = c3.1 - w;
                (c3, x2, d3, w / u3)
            }
            (None, Some(m)) => {
                let q = (1.0 + m * m).sqrt();
                let cx = x3 - r3 / q;
                let dx = cx - c2.0;
                if dx.abs() >= r2 - r3 {
                    return Err(ProfileError::Geometry(format!(
                        "the gauge corner arc (radius {r3} m) tangent to the flank at \
                         x = {x3} m cannot touch the shoulder arc (radius {r2} m)"
                    )));
                }
                let cy = c2.1 - ((r2 - r3) * (r2 - r3) - dx * dx).sqrt();
                let c3 = (cx, cy);
                let d3 = cy - r3 * m / q;
                let k = r2 / (r2 - r3);
                let x2 = c2.0 + k * (c3.0 - c2.0);
                (c3, x2, d3, m)
            }
            (None, None) => unreachable!("validated"),
        };
        if !(x2 > x1 && x2 < x3) {
            return Err(ProfileError::Geometry(format!(
                "the shoulder/corner transition at x = {x2} m is not between the crown edge \
                 x = {x1} m and the head edge x = {x3} m: adjust the radii or widths"
            )));
        }
        if self.flank_depth <= d3 {
            return Err(ProfileError::Param(ParamError::new(
                "flank_depth",
                self.flank_depth,
                "a depth below the corner/flank transition",
            )));
        }
        let x_end = x3 + m * (self.flank_depth - d3);
        Ok(RailHalf {
            c1,
            c2,
            c3,
            x1,
            x2,
            x3,
            d3,
            m,
            x_end,
        })
    }

    /// Flank inclination (lateral run per unit depth) [-]: the given `flank_slope`, or the one
    /// tangency gives (1/20.118 for UIC60).
    pub fn derived_flank_slope(&self) -> Result<f64, ProfileError> {
        Ok(self.half()?.m)
    }

    /// Width at the shoulder/corner transition, 2·x2 \[m\]: the given `shoulder_width`, or the
    /// one tangency gives.
    pub fn derived_shoulder_width(&self) -> Result<f64, ProfileError> {
        Ok(2.0 * self.half()?.x2)
    }

    /// Depth of the corner/flank transition below the crown \[m\] (14.303753 mm for UIC60).
    pub fn flank_start_depth(&self) -> Result<f64, ProfileError> {
        Ok(self.half()?.d3)
    }

    /// The exact head $z_r(s)$ (sections from the gauge-side flank at negative `s` to the
    /// field-side flank).
    pub fn curve(&self) -> Result<AnalyticCurve, ProfileError> {
        let h = self.half()?;
        let arc = |c: (f64, f64), r: f64, side: f64| Segment::Arc {
            cs: side * c.0,
            cf: -c.1,
            r,
            upper: true,
        };
        let (r1, r2, r3) = (self.crown_radius, self.shoulder_radius, self.corner_radius);
        // z_r = -d on the flank: d = d3 + (|s| - x3) / m.
        let flank = |side: f64| Segment::Line {
            a: -h.d3 + h.x3 / h.m,
            b: -side / h.m,
        };
        let pieces = vec![
            Piece {
                s0: -h.x_end,
                s1: -h.x3,
                segment: flank(-1.0),
                label: "gauge flank",
            },
            Piece {
                s0: -h.x3,
                s1: -h.x2,
                segment: arc(h.c3, r3, -1.0),
                label: "gauge corner arc",
            },
            Piece {
                s0: -h.x2,
                s1: -h.x1,
                segment: arc(h.c2, r2, -1.0),
                label: "gauge shoulder arc",
            },
            Piece {
                s0: -h.x1,
                s1: h.x1,
                segment: arc(h.c1, r1, 1.0),
                label: "crown arc",
            },
            Piece {
                s0: h.x1,
                s1: h.x2,
                segment: arc(h.c2, r2, 1.0),
                label: "field shoulder arc",
            },
            Piece {
                s0: h.x2,
                s1: h.x3,
                segment: arc(h.c3, r3, 1.0),
                label: "field corner arc",
            },
            Piece {
                s0: h.x3,
                s1: h.x_end,
                segment: flank(1.0),
                label: "field flank",
            },
        ];
        AnalyticCurve::new(pieces)
    }

    /// Builds the rail profile, named `"parametric rail"`.
    pub fn build(&self) -> Result<RailProfile, ProfileError> {
        self.build_named("parametric rail")
    }

    /// Builds the rail profile with a name.
    pub fn build_named(&self, name: &str) -> Result<RailProfile, ProfileError> {
        let spline = self.curve()?.to_spline(DEFAULT_SPACING)?;
        Ok(RailProfile {
            curve: ProfileCurve {
                name: name.into(),
                spline,
            },
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Parametric wheel
// ---------------------------------------------------------------------------------------------

/// Tangent-continuous wheel profile: conical tread, flange root arc, straight flank at the
/// flange angle, flange tip arc, flange back arc. All lengths in \[m\], angles in \[rad\]; frame as
/// [`WheelProfile`] (`s = 0` on the taping line, flange at negative `s`, $f_w$ up the flange).
///
/// Construction, from the field side: the tread line $f_w = -k\,s$ through the taping line;
/// the root arc (radius `root_radius`) tangent to it and to the flank line of slope
/// $-\tan\alpha$; the tip arc (radius `tip_radius`) tangent to the flank with its top at
/// $f_w = $ `flange_height`; from the top, the back arc, whose radius is whatever brings its
/// vertical tangent to `flange_back`. The flank is placed so that the flange thickness measured
/// 10 mm above the taping line is `flange_thickness`. The spline starts `back_inset` inside the
/// vertical tangent.
#[derive(Clone, Debug, PartialEq)]
pub struct ParametricWheel {
    /// Conicity of the tread, $k = -f_w'$ on the tread [-], e.g. 1/20 or 1/40.
    pub tread_slope: f64,
    /// Flange height above the taping line \[m\], e.g. 0.028.
    pub flange_height: f64,
    /// Flange angle α, the flank's inclination from the horizontal \[rad\], in (0, 90°), e.g.
    /// 65° = 1.1345 (default).
    pub flange_angle: f64,
    /// Flange root radius \[m\], e.g. 0.013.
    pub root_radius: f64,
    /// Flange tip radius \[m\], e.g. 0.012.
    pub tip_radius: f64,
    /// Flange thickness Sd: lateral distance from the flange back to the flank point 10 mm
    /// above the taping line \[m\], e.g. 0.0325.
    pub flange_thickness: f64,
    /// Lateral coordinate of the flange back face \[m\], < 0, e.g. -0.070 (70 mm from the taping
    /// line).
    pub flange_back: f64,
    /// Lateral coordinate of the field-side end of the tread \[m\], > 0, e.g. 0.060.
    pub field_width: f64,
    /// Distance from the flange back at which the spline starts \[m\], e.g. 0.5e-3 (the back
    /// face itself is vertical).
    pub back_inset: f64,
}

impl Default for ParametricWheel {
    /// A generic new wheel: tread 1:40, flange 28 mm high at 65°, root R13, tip R12,
    /// Sd 32.5 mm, flange back 70 mm from the taping line, field side 60 mm.
    fn default() -> Self {
        Self {
            tread_slope: 1.0 / 40.0,
            flange_height: 0.028,
            flange_angle: 65f64.to_radians(),
            root_radius: 0.013,
            tip_radius: 0.012,
            flange_thickness: 0.0325,
            flange_back: -0.070,
            field_width: 0.060,
            back_inset: 0.5e-3,
        }
    }
}

/// Derived geometry of a parametric wheel, (s, f) in \[m\].
#[derive(Clone, Copy, Debug)]
struct WheelGeom {
    /// Root arc centre.
    cr: (f64, f64),
    /// Tip arc centre (s_t, h - R_t); the tip top is at (s_t, h).
    st: f64,
    /// Tangent points: tread/root, root/flank, flank/tip.
    t1: (f64, f64),
    t2: (f64, f64),
    t3: (f64, f64),
    /// Back arc radius.
    rb: f64,
}

impl ParametricWheel {
    /// The 1067 mm gauge wheel stand-in of [`jp1067_wheel`].
    pub fn jp1067_standin() -> Self {
        Self {
            tread_slope: 1.0 / 20.0,
            flange_height: 0.027,
            flange_angle: 65f64.to_radians(),
            root_radius: 0.015,
            tip_radius: 0.010,
            flange_thickness: 0.030,
            flange_back: -0.0575,
            field_width: 0.060,
            back_inset: 0.5e-3,
        }
    }

    fn validate(&self) -> Result<(), ProfileError> {
        ensure_param(
            self.flange_angle.is_finite()
                && self.flange_angle > 0.0
                && self.flange_angle < 0.5 * PI,
            "flange_angle",
            self.flange_angle,
            "an angle in (0, pi/2) rad, i.e. (0, 90) deg, e.g. 1.1345 (65 deg)",
        )?;
        ensure_param(
            self.tread_slope.is_finite()
                && self.tread_slope >= 0.0
                && self.tread_slope < self.flange_angle.tan(),
            "tread_slope",
            self.tread_slope,
            "a conicity >= 0 and below tan(flange_angle), e.g. 0.025 (1:40)",
        )?;
        ensure_param(
            self.flange_height.is_finite() && self.flange_height > SD_HEIGHT,
            "flange_height",
            self.flange_height,
            "a height > 0.010 m (the flange thickness is measured 10 mm above the taping line)",
        )?;
        ensure_positive("root_radius", self.root_radius)?;
        ensure_positive("tip_radius", self.tip_radius)?;
        ensure_positive("flange_thickness", self.flange_thickness)?;
        ensure_param(
            self.flange_back.is_finite() && self.flange_back < 0.0,
            "flange_back",
            self.flange_back,
            "a lateral coordinate < 0 m (the flange is at negative s)",
        )?;
        ensure_positive("field_width", self.field_width)?;
        ensure_positive("back_inset", self.back_inset)?;
        Ok(())
    }

    fn geometry(&self) -> Result<WheelGeom, ProfileError> {
        self.validate()?;
        let k = self.tread_slope;
        let t = self.flange_angle.tan();
        let (qk, qt) = ((1.0 + k * k).sqrt(), (1.0 + t * t).sqrt());
        let (rr, rt, h) = (self.root_radius, self.tip_radius, self.flange_height);
        let l = SD_HEIGHT;
        let s10 = self.flange_back + self.flange_thickness;
        // Flank line f = -t (s - a). Root centre and tangent points as functions of a.
        let root = |a: f64| {
            let sc = (t * a + rr * (qt - qk)) / (t - k);
            let fc = rr * qk - k * sc;
            let t1 = (sc - rr * k / qk, fc - rr / qk);
            let t2 = (sc - rr * t / qt, fc - rr / qt);
            ((sc, fc), t1, t2)
        };
        let tip_offset = (h - rt + rt * qt) / t; // a - s_t
        let f_t3 = h - rt + rt / qt;
        let a = if l > f_t3 {
            // Sd point on the tip arc: s10 = s_t + sqrt(rt^2 - (l - h + rt)^2).
            let v = l - h + rt;
            if v.abs() >= rt {
                return Err(ProfileError::Geometry(format!(
                    "the flank point 10 mm above the taping line cannot lie on the tip arc of \
                     radius {rt} m with flange height {h} m"
                )));
            }
            s10 - (rt * rt - v * v).sqrt() + tip_offset
        } else {
            let a1 = s10 + l / t;
            let (_, _, t2) = root(a1);
            if t2.1 <= l {
                a1
            } else {
                // Sd point on the root arc: solve for the root centre s_c (larger root).
                let e = rr * qk - l;
                let qa = 1.0 + k * k;
                let qb = -2.0 * (s10 + k * e);
                let qc = s10 * s10 + e * e - rr * rr;
                let disc = qb * qb - 4.0 * qa * qc;
                if disc < 0.0 {
                    return Err(ProfileError::Geometry(format!(
                        "no flange root arc of radius {rr} m passes through the flange \
                         thickness point (s = {s10} m, 10 mm above the taping line)"
                    )));
                }
                let sc = (-qb + disc.sqrt()) / (2.0 * qa);
                ((t - k) * sc - rr * (qt - qk)) / t
            }
        };
        let ((sc, fc), t1, t2) = root(a);
        let st = a - tip_offset;
        let t3 = (st + rt * t / qt, f_t3);
        if t3.0 > t2.0 + 1e-12 {
            return Err(ProfileError::Geometry(format!(
                "root radius {rr} m and tip radius {rt} m leave no straight flank for a \
                 {h} m high flange at {:.3} deg (tip arc ends at f = {:.6} m, root arc at \
                 f = {:.6} m): reduce the radii or raise the flange",
                self.flange_angle.to_degrees(),
                t3.1,
                t2.1
            )));
        }
        if t1.0 >= 0.0 {
            return Err(ProfileError::Geometry(format!(
                "the flange root arc reaches the taping line (tangent point at s = {} m): \
                 reduce root_radius or move the flange away (flange_back, flange_thickness)",
                t1.0
            )));
        }
        let rb = st - self.flange_back;
        if rb <= self.back_inset {
            return Err(ProfileError::Geometry(format!(
                "the flange tip (s = {st} m) is not far enough from the flange back \
                 ({} m) for a back arc: increase flange_thickness or tip_radius, or reduce \
                 back_inset",
                self.flange_back
            )));
        }
        Ok(WheelGeom {
            cr: (sc, fc),
            st,
            t1,
            t2,
            t3,
            rb,
        })
    }

    /// Radius of the flange back arc, from the tip top to the vertical back face \[m\].
    pub fn back_radius(&self) -> Result<f64, ProfileError> {
        Ok(self.geometry()?.rb)
    }

    /// Lateral coordinate of the flange tip (highest point) \[m\].
    pub fn tip_position(&self) -> Result<f64, ProfileError> {
        Ok(self.geometry()?.st)
    }

    /// The exact profile $f_w(s)$ from `flange_back + back_inset` to `field_width`.
    pub fn curve(&self) -> Result<AnalyticCurve, ProfileError> {
        let g = self.geometry()?;
        let h = self.flange_height;
        let t = self.flange_angle.tan();
        let mut pieces = vec![
            Piece {
                s0: self.flange_back + self.back_inset,
                s1: g.st,
                segment: Segment::Arc {
                    cs: g.st,
                    cf: h - g.rb,
                    r: g.rb,
                    upper: true,
                },
                label: "back arc",
            },
            Piece {
                s0: g.st,
                s1: g.t3.0,
                segment: Segment::Arc {
                    cs: g.st,
                    cf: h - self.tip_radius,
                    r: self.tip_radius,
                    upper: true,
                },
                label: "tip arc",
            },
        ];
        if g.t2.0 - g.t3.0 > 1e-9 {
            pieces.push(Piece {
                s0: g.t3.0,
                s1: g.t2.0,
                segment: Segment::Line {
                    a: g.t3.1 + t * g.t3.0,
                    b: -t,
                },
                label: "flank",
            });
        } else {
            pieces[1].s1 = g.t2.0;
        }
        pieces.push(Piece {
            s0: g.t2.0,
            s1: g.t1.0,
            segment: Segment::Arc {
                cs: g.cr.0,
                cf: g.cr.1,
                r: self.root_radius,
                upper: false,
            },
            label: "root arc",
        });
        pieces.push(Piece {
            s0: g.t1.0,
            s1: self.field_width,
            segment: Segment::Line {
                a: 0.0,
                b: -self.tread_slope,
            },
            label: "tread",
        });
        AnalyticCurve::new(pieces)
    }

    /// Builds the wheel profile, named `"parametric wheel"`, with `flange_back` set.
    pub fn build(&self) -> Result<WheelProfile, ProfileError> {
        self.build_named("parametric wheel")
    }

    /// Builds the wheel profile with a name.
    pub fn build_named(&self, name: &str) -> Result<WheelProfile, ProfileError> {
        let spline = self.curve()?.to_spline(DEFAULT_SPACING)?;
        Ok(WheelProfile {
            curve: ProfileCurve {
                name: name.into(),
                spline,
            },
            flange_back: self.flange_back,
        })
    }
}
