//! Profile file readers and writers: two-column text/CSV and the SIMPACK `.prw`/`.prr` format.
//!
//! One module per format or concern:
//! - [`csv`]: reading two-column text / CSV (separators, comments, header line, explicit unit);
//! - [`simpack`]: reading SIMPACK `.prw` (wheel) / `.prr` (rail) files, with the file's own
//!   processing settings (order, units) and the mapping to this library's frames;
//! - [`writer`]: writing a profile's knots as two-column text;
//! - here: the shared types ([`ProfileKind`], [`ProfilePoints`]) and the readers of either
//!   format ([`ProfileFormat`], [`read_points`], [`read_wheel_file`], [`read_rail_file`]).
//!
//! Every reader skips a UTF-8 byte-order mark at the start of the file and returns the points
//! in SI, in the frames of [`crate::units`], in increasing lateral order (a file may come in
//! either order; a lateral coordinate that reverses direction is
//! [`ProfileError::FoldsBack`](crate::error::ProfileError::FoldsBack), a repeated one
//! [`ProfileError::NonIncreasing`](crate::error::ProfileError::NonIncreasing)).
//!
//! A wheel read from a file gets `flange_back = s[0]` (the first point), as
//! [`WheelProfile::from_points`]; set the true face with [`WheelProfile::with_flange_back`]
//! when the data stop short of it (the Manchester S1002 file starts at -69.61 mm; its face is
//! at -70 mm).

pub mod csv;
pub mod simpack;
mod simpack_settings;
mod text;
pub mod writer;

use std::path::Path;

use crate::error::Error;
use crate::units::LengthUnit;

use super::{RailProfile, WheelProfile};
pub use csv::{parse_csv, read_csv_points, read_rail_csv, read_wheel_csv};
pub use simpack::{
    SimpackProfile, parse_simpack, read_simpack, read_simpack_rail, read_simpack_wheel,
};
pub use writer::{format_csv, write_rail_csv, write_wheel_csv};

use simpack::{expect_kind, simpack_length_factor};
use text::{file_error, read_text};

/// Which kind of profile a file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProfileKind {
    /// A wheel profile, $f_w(s)$.
    Wheel,
    /// A rail profile, $z_r(s)$.
    Rail,
}

impl ProfileKind {
    /// `"wheel"` or `"rail"`.
    pub fn name(self) -> &'static str {
        match self {
            ProfileKind::Wheel => "wheel",
            ProfileKind::Rail => "rail",
        }
    }
}

/// Profile points read from a file, in SI and in the library's profile frame, `s` increasing.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfilePoints {
    /// Name (the file stem), e.g. `"MBench_S1002_v3"`.
    pub name: String,
    /// Lateral coordinates \[m\], strictly increasing.
    pub s: Vec<f64>,
    /// Profile values \[m\]: $f_w$ for a wheel, $z_r$ for a rail.
    pub f: Vec<f64>,
    /// Point weights [-] from a SIMPACK third column (1 where absent); `None` for CSV.
    pub weights: Option<Vec<f64>>,
}

/// File format of a profile file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProfileFormat {
    /// Two-column text / CSV.
    Csv,
    /// SIMPACK `.prw`/`.prr`.
    Simpack,
}

impl ProfileFormat {
    /// From the file extension: `.prw`/`.prr` (any case) is SIMPACK, anything else CSV.
    pub fn from_path(path: &Path) -> Self {
        match path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .as_deref()
        {
            Some("prw") | Some("prr") => ProfileFormat::Simpack,
            _ => ProfileFormat::Csv,
        }
    }

    /// Parses `"csv"` or `"simpack"` (also `"prw"`, `"prr"`, `"txt"`).
    pub fn parse(name: &str) -> Option<Self> {
        match name.trim().to_ascii_lowercase().as_str() {
            "csv" | "txt" | "text" => Some(ProfileFormat::Csv),
            "simpack" | "prw" | "prr" => Some(ProfileFormat::Simpack),
            _ => None,
        }
    }
}

/// Reads the points of a profile file of the given kind: SIMPACK files carry their unit
/// (`unit`, when given, must agree with it); CSV files need `unit`.
pub fn read_points(
    path: impl AsRef<Path>,
    kind: ProfileKind,
    unit: Option<LengthUnit>,
    format: Option<ProfileFormat>,
) -> Result<ProfilePoints, Error> {
    let path = path.as_ref();
    let shown = path.display().to_string();
    match format.unwrap_or_else(|| ProfileFormat::from_path(path)) {
        ProfileFormat::Csv => {
            let unit = unit.ok_or_else(|| {
                file_error(
                    &shown,
                    None,
                    "a CSV profile needs its length unit ('m' or 'mm')",
                )
            })?;
            read_csv_points(path, unit)
        }
        ProfileFormat::Simpack => {
            let text = read_text(path)?;
            let p = parse_simpack(&text, &shown)?;
            expect_kind(&p, kind, path)?;
            if let Some(u) = unit {
                let factor = simpack_length_factor(&text);
                if (factor * u.to_metre() - 1.0).abs() > 1e-9 {
                    return Err(file_error(
                        &shown,
                        None,
                        format!(
                            "units {u:?} given, but the SIMPACK file says units.len.f = {factor} \
                             (l[User]/l[m]); SIMPACK files carry their own unit: leave units out"
                        ),
                    ));
                }
            }
            Ok(p.points)
        }
    }
}

/// Reads a wheel profile from a CSV or SIMPACK file (format from the extension unless given).
pub fn read_wheel_file(
    path: impl AsRef<Path>,
    unit: Option<LengthUnit>,
    format: Option<ProfileFormat>,
) -> Result<WheelProfile, Error> {
    let p = read_points(path, ProfileKind::Wheel, unit, format)?;
    Ok(WheelProfile::from_points(p.name, &p.s, &p.f)?)
}

/// Reads a rail profile from a CSV or SIMPACK file (format from the extension unless given).
pub fn read_rail_file(
    path: impl AsRef<Path>,
    unit: Option<LengthUnit>,
    format: Option<ProfileFormat>,
) -> Result<RailProfile, Error> {
    let p = read_points(path, ProfileKind::Rail, unit, format)?;
    Ok(RailProfile::from_points(p.name, &p.s, &p.f)?)
}

from_names!(ProfileFormat, "format", "\"csv\", \"simpack\" (also \"txt\", \"prw\", \"prr\")", {
    "csv" | "txt" | "text" => ProfileFormat::Csv,
    "simpack" | "prw" | "prr" => ProfileFormat::Simpack,
});
