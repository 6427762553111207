//! The UIC60 (60E1) rail head, the parameter set [`ParametricRail::uic60`] of the parametric rail
//! and the built-in rail [`uic60`].
//!
//! # UIC60 (60E1) rail head
//! Symmetric about the rail axis; $x$ lateral, $d$ depth below the crown: arc R300 centred at
//! $(0, 300)$ for $|x| \le 10.228$, arc R80 to $|x| = 26.0265$, arc R13 to $|x| = 36$, each
//! tangent to the previous; then the straight flank tangent to the R13 arc at
//! $(36, 14.303753)$, inclined 1:20.12 from the vertical (the nominal 1:20 of the drawing: the
//! arc end at exactly $x = 36$ and tangency fix it), down to a depth of 35 mm. In the library's
//! frame $s = x/1000$ and $z_r = -d/1000$ ($z_r = 0$ on the crown).

use crate::profile::RailProfile;

use super::parametric_rail::ParametricRail;

/// The UIC60 (60E1) rail head: R300/R80/R13 and the flank, to 35 mm depth ([module docs](self)).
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

impl Default for ParametricRail {
    /// UIC60.
    fn default() -> Self {
        Self::uic60()
    }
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
}
