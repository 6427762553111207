//! Stand-ins for the paper's 1067 mm gauge wheel and rail (Sugiyama & Suda 2009, Sec. 4): the
//! parameter sets [`ParametricWheel::jp1067_standin`] and [`ParametricRail::jp1067_standin`] and
//! the built-in profiles [`jp1067_wheel`] and [`jp1067_rail`].
//!
//! Neither is the real profile: the JR "modified arc" tread and the JIS 50 kgN rail are not
//! public as data. Both are built from the parametric builders with the paper's flange angle
//! (65°), a 1:20 tread and a 65 mm head, and placed so that a wheelset of 1067 mm gauge stock
//! has the paper's taping line spacing.

use crate::profile::{RailProfile, WheelProfile};

use super::parametric_rail::ParametricRail;
use super::parametric_wheel::ParametricWheel;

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

impl ParametricRail {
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
}
