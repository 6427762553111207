//! The parametric wheel profile [`ParametricWheel`]: conical tread, flange root arc, straight
//! flank at the flange angle, flange tip arc and flange back arc, all tangent-continuous.

use std::f64::consts::PI;

use crate::error::{ProfileError, ensure_param, ensure_positive};

use crate::profile::analytic::{AnalyticCurve, DEFAULT_SPACING, Piece, Segment};
use crate::profile::dimensions::SD_HEIGHT;
use crate::profile::{ProfileCurve, WheelProfile};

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
