//! Writing a profile's knots as two-column text in the format [`super::csv`] reads: a commented
//! description, an `s,f` header line and one point per line, values in shortest round-trip form.

use std::fmt::Write as _;
use std::path::Path;

use crate::error::Error;
use crate::profile::{ProfileCurve, RailProfile, WheelProfile};
use crate::units::LengthUnit;

use super::ProfileKind;

/// The knots of a profile as two-column text in `unit`, with a commented description and a
/// `s,f` header line; values in shortest round-trip form.
pub fn format_csv(curve: &ProfileCurve, kind: ProfileKind, unit: LengthUnit) -> String {
    let (u, scale) = match unit {
        LengthUnit::Metre => ("m", 1.0),
        LengthUnit::Millimetre => ("mm", 1e3),
    };
    let what = match kind {
        ProfileKind::Wheel => "f = radius increment f_w, positive toward the flange tip",
        ProfileKind::Rail => "f = head height z_r below the top of rail (<= 0), before cant",
    };
    let mut out = String::new();
    let _ = writeln!(out, "# wheelrail {} profile {:?}", kind.name(), curve.name);
    let _ = writeln!(
        out,
        "# s = lateral coordinate toward the field side [{u}]; {what} [{u}]"
    );
    let _ = writeln!(out, "s,f");
    for (s, f) in curve.s().iter().zip(curve.f()) {
        let _ = writeln!(out, "{},{}", s * scale, f * scale);
    }
    out
}

fn write_text(path: &Path, text: &str) -> Result<(), Error> {
    std::fs::write(path, text).map_err(|e| Error::io(path, e))
}

/// Writes the knots of a wheel profile as two-column text in `unit` (the spline is
/// reproduced exactly on reading back when it interpolates its knots; a smoothing spline's
/// natural ends become not-a-knot ends).
pub fn write_wheel_csv(
    path: impl AsRef<Path>,
    wheel: &WheelProfile,
    unit: LengthUnit,
) -> Result<(), Error> {
    write_text(
        path.as_ref(),
        &format_csv(&wheel.curve, ProfileKind::Wheel, unit),
    )
}

/// Writes the knots of a rail profile as two-column text in `unit`.
pub fn write_rail_csv(
    path: impl AsRef<Path>,
    rail: &RailProfile,
    unit: LengthUnit,
) -> Result<(), Error> {
    write_text(
        path.as_ref(),
        &format_csv(&rail.curve, ProfileKind::Rail, unit),
    )
}
