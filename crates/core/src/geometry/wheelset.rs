//! The rigid wheelset: a wheel profile and a nominal rolling radius per side, and the flange
//! back spacing that places the wheels on the axle (paper Sec. 2, Eq. 1-2).

use serde::{Deserialize, Serialize};

use crate::error::{ParamError, ensure_param, ensure_positive};
use crate::profile::WheelProfile;
use crate::units::Side;

/// A rigid wheelset: a wheel profile and a nominal radius per side, and the flange back
/// spacing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Wheelset {
    /// Wheel profiles, index 0 right, 1 left (they may differ, e.g. one worn wheel).
    pub wheels: [WheelProfile; 2],
    /// Nominal rolling radius $r_0$ of each wheel at its taping line \[m\], e.g. 0.46 m.
    pub nominal_radius: [f64; 2],
    /// Distance between the flange back faces \[m\], e.g. 1.360 m.
    pub flange_back_spacing: f64,
}

impl Wheelset {
    /// A wheelset with the same profile and nominal radius on both wheels.
    pub fn new(
        wheel: WheelProfile,
        nominal_radius: f64,
        flange_back_spacing: f64,
    ) -> Result<Self, ParamError> {
        Self::with_wheels(
            [wheel.clone(), wheel],
            [nominal_radius, nominal_radius],
            flange_back_spacing,
        )
    }

    /// A wheelset with its own profile and radius per wheel (index 0 right, 1 left).
    pub fn with_wheels(
        wheels: [WheelProfile; 2],
        nominal_radius: [f64; 2],
        flange_back_spacing: f64,
    ) -> Result<Self, ParamError> {
        for (r, w) in nominal_radius.iter().zip(&wheels) {
            ensure_positive("nominal_radius", *r)?;
            // the radius must stay positive over the whole profile
            let fmin = w.curve.f().iter().copied().fold(f64::INFINITY, f64::min);
            ensure_param(
                r + fmin > 0.0,
                "nominal_radius",
                *r,
                "larger than the deepest point of the wheel profile below the taping line",
            )?;
        }
        ensure_positive("flange_back_spacing", flange_back_spacing)?;
        ensure_param(
            flange_back_spacing < 3.0,
            "flange_back_spacing",
            flange_back_spacing,
            "a length in (0, 3) m (e.g. 1.360 m)",
        )?;
        Ok(Self {
            wheels,
            nominal_radius,
            flange_back_spacing,
        })
    }

    /// Lateral distance $d_k$ of wheel `side`'s taping line (profile `s = 0`) from the wheelset
    /// centre \[m\]: half the flange back spacing plus the flange-back-to-taping-line distance.
    #[inline]
    pub fn taping_line_offset(&self, side: Side) -> f64 {
        0.5 * self.flange_back_spacing - self.wheels[side.index()].flange_back
    }
}
