//! Built-in profiles (S1002 wheel, UIC60 rail, stand-ins for the paper's 1067 mm gauge pair) and
//! parametric wheel and rail builders.
//!
//! Every built-in profile is an exact [`AnalyticCurve`](super::AnalyticCurve) (its sections as
//! the standard defines them) sampled uniformly in arc length every
//! [`DEFAULT_SPACING`](super::analytic::DEFAULT_SPACING) = 0.2 mm, with every section joint as a
//! knot, and interpolated by a not-a-knot [`CubicSpline`](super::CubicSpline). The exact curves
//! are available too ([`s1002_sections`], [`ParametricWheel::curve`], [`ParametricRail::curve`])
//! so that the spline can be checked against them.
//!
//! | name | function | what |
//! |---|---|---|
//! | `"S1002"` | [`s1002`] | EN 13715 / UIC 510-2 S1002 wheel, flange back at s = -70 mm, spline from -69.5 mm |
//! | `"UIC60"` | [`uic60`] | UIC60 (60E1) rail head from R300/R80/R13 arcs and the flank, down to 35 mm depth |
//! | `"JP1067-WHEEL-STANDIN"` | [`jp1067_wheel`] | parametric stand-in for the JR wheel of the paper (65°, 1:20) |
//! | `"JP1067-RAIL-STANDIN"` | [`jp1067_rail`] | parametric stand-in for the JIS 50 kgN rail (65 mm head) |
//!
//! One family per module, each with its sections and sources:
//! - [`s1002_wheel`]: the EN 13715 S1002 wheel, sections A–H and the joint correction of C;
//! - [`uic60_rail`]: the UIC60 (60E1) rail head, a [`ParametricRail`] parameter set;
//! - [`jp1067`]: the two parametric stand-ins for the paper's 1067 mm gauge pair;
//! - [`parametric_rail`]: [`ParametricRail`], three tangent arcs and a straight flank;
//! - [`parametric_wheel`]: [`ParametricWheel`], conical tread, flange arcs and flank.
//!
//! Here: the names accepted by [`builtin_wheel`] and [`builtin_rail`].

pub mod jp1067;
pub mod parametric_rail;
pub mod parametric_wheel;
pub mod s1002_wheel;
pub mod uic60_rail;

use crate::error::ProfileError;

use super::{RailProfile, WheelProfile};
pub use jp1067::{jp1067_rail, jp1067_wheel};
pub use parametric_rail::ParametricRail;
pub use parametric_wheel::ParametricWheel;
pub use s1002_wheel::{S1002_START, s1002, s1002_curve, s1002_sections};
pub use uic60_rail::uic60;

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
