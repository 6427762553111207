//! The parametric rail head [`ParametricRail`]: three tangent arcs (crown, shoulder, gauge
//! corner) and a straight flank, mirrored about the rail axis.
//!
//! The arcs tighten toward the gauge corner (R1 > R2 > R3), each tangent to the previous; the
//! flank is tangent to the corner arc. Six numbers fix the head (see [`ParametricRail`]); UIC60
//! is the parameter set [`ParametricRail::uic60`] and the `Default` ([`super::uic60_rail`]).

use crate::error::{ParamError, ProfileError, ensure_param, ensure_positive};

use crate::profile::analytic::{AnalyticCurve, DEFAULT_SPACING, Piece, Segment};
use crate::profile::{ProfileCurve, RailProfile};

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
