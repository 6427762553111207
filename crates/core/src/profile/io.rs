//! Profile file readers and writers: two-column text/CSV and the SIMPACK `.prw`/`.prr` format.
//!
//! # Two-column text / CSV
//! One point `s, f` per line (a UTF-8 byte-order mark at the start of the file is skipped, as in
//! every reader here); the separator may be a comma, a semicolon, spaces or tabs (mixed
//! freely); `#`, `!` and `%` start a comment (whole line or trailing); the first non-comment
//! line may be a header of column names (a line with no numeric field). The
//! length unit is an explicit argument ([`LengthUnit`]), never guessed. What `f` is depends on
//! the function called: [`read_wheel_csv`] reads the radius increment $f_w$ (positive toward
//! the flange tip), [`read_rail_csv`] the head height $z_r$ (<= 0 below the top of rail), both
//! in the frames of [`crate::units`]. Points may come in either lateral order; a lateral
//! coordinate that reverses direction is [`ProfileError::FoldsBack`], a repeated one
//! [`ProfileError::NonIncreasing`].
//!
//! # SIMPACK `.prw` (wheel) / `.prr` (rail)
//! A `header.begin ... header.end` block (`type = 1` wheel, `0` rail) and a
//! `spline.begin ... spline.end` block of `key = value` settings and the points between
//! `point.begin` and `point.end`, one `y z [weight]` row each; `!` starts a comment. The
//! processing settings are applied in the order the format numbers them: (1) `point.dist.min`
//! (points closer than this to the previous kept point are dropped), (2) `shift.y`,
//! `shift.z`, (3) `rotate` (only 0 is supported: a non-zero value is an error), (4)
//! `bound.y.min/max`, `bound.z.min/max` (active when min < max), (5) `mirror.y`, `mirror.z`
//! (negate), (6) `inversion` (reverse the point order), (7) `units.len.f` = `l[User]/l\[m\]`
//! (1000: the file is in mm; default 1). `approx.smooth` must be 0 (use [`super::smoothing`]
//! instead). Unknown keys or blocks are errors, so that no setting is silently ignored.
//!
//! Mapping to this library's frames, after the file's own processing: **wheel** `s = y`,
//! $f_w = z$ (SIMPACK's z points down, so a larger z is a larger radius); **rail** `s = y`,
//! $z_r = -z$. The Manchester benchmark files (Shackleton & Iwnicki 2008, from the CONTACT
//! repository) then give the S1002 wheel with its flange back at y = -70 mm, and the UIC60
//! rail canted 1:40 with its gauge side at negative y, as [`super::builtin`] does.
//!
//! A wheel read from a file gets `flange_back = s[0]` (the first point), as
//! [`WheelProfile::from_points`]; set the true face with [`WheelProfile::with_flange_back`]
//! when the data stop short of it (the Manchester S1002 file starts at -69.61 mm; its face is
//! at -70 mm).

use std::fmt::Write as _;
use std::path::Path;

use crate::error::{Error, FileFormatError, ProfileError};
use crate::units::LengthUnit;

use super::{ProfileCurve, RailProfile, WheelProfile};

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

fn file_error(path: &str, line: Option<usize>, message: impl Into<String>) -> Error {
    Error::FileFormat(FileFormatError {
        path: path.to_owned(),
        line,
        message: message.into(),
    })
}

fn stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| path.display().to_string())
}

fn read_text(path: &Path) -> Result<String, Error> {
    std::fs::read_to_string(path).map_err(|e| Error::io(path, e))
}

/// Puts points in increasing lateral order (reversing a decreasing file) and rejects a
/// lateral coordinate that reverses direction.
fn orient(s: &mut [f64], f: &mut [f64], w: Option<&mut [f64]>) -> Result<(), ProfileError> {
    let mut dir = 0.0;
    for i in 1..s.len() {
        let d = s[i] - s[i - 1];
        if d == 0.0 || d.is_nan() {
            continue; // a duplicate or NaN is reported by the spline's validation
        }
        if dir == 0.0 {
            dir = d.signum();
        } else if d.signum() != dir {
            return Err(ProfileError::FoldsBack { index: i, s: s[i] });
        }
    }
    if dir < 0.0 {
        s.reverse();
        f.reverse();
        if let Some(w) = w {
            w.reverse();
        }
    }
    Ok(())
}

/// The text without a leading UTF-8 byte-order mark (U+FEFF), which spreadsheet programs
/// write at the start of "UTF-8" CSV files.
fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

// ---------------------------------------------------------------------------------------------
// CSV
// ---------------------------------------------------------------------------------------------

fn strip_comment<'a>(line: &'a str, chars: &[char]) -> &'a str {
    match line.find(|c| chars.contains(&c)) {
        Some(i) => &line[..i],
        None => line,
    }
}

fn split_fields(line: &str) -> Vec<&str> {
    line.split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|f| !f.is_empty())
        .collect()
}

/// Parses two-column text (module docs); `path` is only used in error messages.
pub fn parse_csv(text: &str, path: &str, unit: LengthUnit) -> Result<ProfilePoints, Error> {
    let text = strip_bom(text);
    let scale = unit.to_metre();
    let (mut s, mut f) = (Vec::new(), Vec::new());
    let mut seen_data_line = false;
    for (k, raw) in text.lines().enumerate() {
        let line_no = k + 1;
        let line = strip_comment(raw, &['#', '!', '%']).trim();
        if line.is_empty() {
            continue;
        }
        // Consecutive separators such as "1,,2" leave an empty field: not a valid row.
        let has_empty_field = line.split([',', ';']).any(|field| field.trim().is_empty());
        let fields = split_fields(line);
        let numbers: Vec<Option<f64>> = fields.iter().map(|x| x.parse::<f64>().ok()).collect();
        if !seen_data_line && numbers.iter().all(Option::is_none) {
            seen_data_line = true; // a header line of column names
            continue;
        }
        seen_data_line = true;
        if has_empty_field || fields.len() != 2 {
            return Err(file_error(
                path,
                Some(line_no),
                format!(
                    "expected two columns 's, f' (separated by a comma, semicolon, spaces or \
                     tabs), found {} in {raw:?}",
                    fields.len()
                ),
            ));
        }
        match (numbers[0], numbers[1]) {
            (Some(a), Some(b)) => {
                s.push(a * scale);
                f.push(b * scale);
            }
            _ => {
                return Err(file_error(
                    path,
                    Some(line_no),
                    format!("malformed number in {raw:?}"),
                ));
            }
        }
    }
    if s.is_empty() {
        return Err(file_error(path, None, "no profile points found"));
    }
    orient(&mut s, &mut f, None)?;
    Ok(ProfilePoints {
        name: stem(Path::new(path)),
        s,
        f,
        weights: None,
    })
}

/// Reads two-column text points from a file (module docs).
pub fn read_csv_points(path: impl AsRef<Path>, unit: LengthUnit) -> Result<ProfilePoints, Error> {
    let path = path.as_ref();
    parse_csv(&read_text(path)?, &path.display().to_string(), unit)
}

/// Reads a wheel profile `(s, f_w)` from two-column text in `unit`; `flange_back = s[0]`.
pub fn read_wheel_csv(path: impl AsRef<Path>, unit: LengthUnit) -> Result<WheelProfile, Error> {
    let p = read_csv_points(path, unit)?;
    Ok(WheelProfile::from_points(p.name, &p.s, &p.f)?)
}

/// Reads a rail profile `(s, z_r)` from two-column text in `unit`.
pub fn read_rail_csv(path: impl AsRef<Path>, unit: LengthUnit) -> Result<RailProfile, Error> {
    let p = read_csv_points(path, unit)?;
    Ok(RailProfile::from_points(p.name, &p.s, &p.f)?)
}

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

// ---------------------------------------------------------------------------------------------
// SIMPACK
// ---------------------------------------------------------------------------------------------

/// A SIMPACK profile file after its own processing settings, in the library's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct SimpackProfile {
    /// Wheel (`type = 1`) or rail (`type = 0`).
    pub kind: ProfileKind,
    /// The points, SI, `s` increasing; `weights` from the third column.
    pub points: ProfilePoints,
    /// The `comment` setting, if any.
    pub comment: String,
}

#[derive(PartialEq)]
enum Block {
    Top,
    Header,
    Spline,
    Points,
}

/// Removes a `!` comment that is not inside single quotes.
fn strip_simpack_comment(line: &str) -> &str {
    let mut quoted = false;
    for (i, c) in line.char_indices() {
        match c {
            '\'' => quoted = !quoted,
            '!' if !quoted => return &line[..i],
            _ => {}
        }
    }
    line
}

struct SplineSettings {
    approx_smooth: f64,
    dist_min: f64,
    shift: [f64; 2],
    rotate: f64,
    bound_y: [f64; 2],
    bound_z: [f64; 2],
    mirror: [bool; 2],
    inversion: bool,
    len_factor: Option<f64>,
    len_name: Option<String>,
    comment: String,
}

/// Parses SIMPACK profile text (module docs); `path` names the file in error messages and
/// gives the profile its name.
pub fn parse_simpack(text: &str, path: &str) -> Result<SimpackProfile, Error> {
    let text = strip_bom(text);
    let mut block = Block::Top;
    let mut kind: Option<(ProfileKind, usize)> = None;
    let mut seen_spline = false;
    let mut seen_points = false;
    let mut set = SplineSettings {
        approx_smooth: 0.0,
        dist_min: 0.0,
        shift: [0.0; 2],
        rotate: 0.0,
        bound_y: [1.0, 0.0],
        bound_z: [1.0, 0.0],
        mirror: [false; 2],
        inversion: false,
        len_factor: None,
        len_name: None,
        comment: String::new(),
    };
    let mut rows: Vec<(f64, f64, f64)> = Vec::new();
    let mut last_line = 0;
    for (k, raw) in text.lines().enumerate() {
        let line_no = k + 1;
        last_line = line_no;
        let line = strip_simpack_comment(raw).trim();
        if line.is_empty() {
            continue;
        }
        let err = |msg: String| file_error(path, Some(line_no), msg);
        match block {
            Block::Top => match line {
                "header.begin" => block = Block::Header,
                "spline.begin" => {
                    if seen_spline {
                        return Err(err("a second spline.begin block".into()));
                    }
                    seen_spline = true;
                    block = Block::Spline;
                }
                _ => {
                    return Err(err(format!(
                        "unexpected {line:?} outside the header.begin/spline.begin blocks"
                    )));
                }
            },
            Block::Header => {
                if line == "header.end" {
                    block = Block::Top;
                    continue;
                }
                let (key, value) = key_value(line).ok_or_else(|| {
                    err(format!(
                        "expected 'key = value' or header.end, found {line:?}"
                    ))
                })?;
                match key {
                    "version" => {
                        number(value).ok_or_else(|| err(format!("malformed version {value:?}")))?;
                    }
                    "type" => {
                        kind = Some(match number(value) {
                            Some(1.0) => (ProfileKind::Wheel, line_no),
                            Some(0.0) => (ProfileKind::Rail, line_no),
                            _ => {
                                return Err(err(format!(
                                    "header type = {value:?}: expected 0 (rail) or 1 (wheel)"
                                )));
                            }
                        });
                    }
                    _ => return Err(err(format!("unknown header setting {key:?}"))),
                }
            }
            Block::Spline => {
                if line == "spline.end" {
                    block = Block::Top;
                    continue;
                }
                if line == "point.begin" {
                    if seen_points {
                        return Err(err("a second point.begin block".into()));
                    }
                    seen_points = true;
                    block = Block::Points;
                    continue;
                }
                let (key, value) = key_value(line).ok_or_else(|| {
                    err(format!(
                        "expected 'key = value', point.begin or spline.end, found {line:?}"
                    ))
                })?;
                let num = || {
                    number(value)
                        .ok_or_else(|| err(format!("malformed number {value:?} for {key}")))
                };
                match key {
                    "approx.smooth" => set.approx_smooth = num()?,
                    "file" | "file.mtime" | "type" | "units.ang" => {}
                    "comment" => set.comment = value.trim_matches('\'').to_owned(),
                    "point.dist.min" => set.dist_min = num()?,
                    "shift.y" => set.shift[0] = num()?,
                    "shift.z" => set.shift[1] = num()?,
                    "rotate" => set.rotate = num()?,
                    "bound.y.min" => set.bound_y[0] = num()?,
                    "bound.y.max" => set.bound_y[1] = num()?,
                    "bound.z.min" => set.bound_z[0] = num()?,
                    "bound.z.max" => set.bound_z[1] = num()?,
                    "mirror.y" => set.mirror[0] = flag(num()?, key).map_err(err)?,
                    "mirror.z" => set.mirror[1] = flag(num()?, key).map_err(err)?,
                    "inversion" => set.inversion = flag(num()?, key).map_err(err)?,
                    "units.len.f" => {
                        let v = num()?;
                        if !(v.is_finite() && v > 0.0) {
                            return Err(err(format!("units.len.f = {v} must be > 0")));
                        }
                        set.len_factor = Some(v);
                    }
                    "units.len" => set.len_name = Some(value.trim_matches('\'').trim().to_owned()),
                    "units.ang.f" => {
                        num()?;
                    }
                    _ => return Err(err(format!("unknown spline setting {key:?}"))),
                }
            }
            Block::Points => {
                if line == "point.end" {
                    block = Block::Spline;
                    continue;
                }
                let fields = split_fields(line);
                let nums: Option<Vec<f64>> = fields.iter().map(|x| x.parse().ok()).collect();
                match nums.as_deref() {
                    Some([y, z]) => rows.push((*y, *z, 1.0)),
                    Some([y, z, w]) => rows.push((*y, *z, *w)),
                    _ => {
                        return Err(err(format!(
                            "expected a point row 'y z [weight]' (2 or 3 numbers), found {raw:?}"
                        )));
                    }
                }
            }
        }
    }
    if block != Block::Top {
        return Err(file_error(
            path,
            Some(last_line),
            "file ends inside a block (missing header.end, point.end or spline.end)",
        ));
    }
    let (kind, _) = kind.ok_or_else(|| {
        file_error(
            path,
            None,
            "no header.begin block with 'type = 0' (rail) or 'type = 1' (wheel)",
        )
    })?;
    if !seen_points || rows.is_empty() {
        return Err(file_error(
            path,
            None,
            "no points (point.begin ... point.end) found",
        ));
    }
    let points = process(rows, &set, path)?;
    let (mut s, mut f, mut w): (Vec<f64>, Vec<f64>, Vec<f64>) = (
        points.iter().map(|p| p.0).collect(),
        points
            .iter()
            .map(|p| match kind {
                ProfileKind::Wheel => p.1,
                ProfileKind::Rail => -p.1,
            })
            .collect(),
        points.iter().map(|p| p.2).collect(),
    );
    orient(&mut s, &mut f, Some(&mut w[..]))?;
    Ok(SimpackProfile {
        kind,
        points: ProfilePoints {
            name: stem(Path::new(path)),
            s,
            f,
            weights: Some(w),
        },
        comment: set.comment,
    })
}

/// Applies the SIMPACK processing settings (1)-(7) and converts to metres.
fn process(
    rows: Vec<(f64, f64, f64)>,
    set: &SplineSettings,
    path: &str,
) -> Result<Vec<(f64, f64, f64)>, Error> {
    if set.approx_smooth != 0.0 {
        return Err(file_error(
            path,
            None,
            format!(
                "approx.smooth = {} is not supported: set it to 0 and use wheelrail's smoothing \
                 spline instead",
                set.approx_smooth
            ),
        ));
    }
    if set.rotate != 0.0 {
        return Err(file_error(
            path,
            None,
            format!(
                "rotate = {} is not supported (only 0): rotate the points before export, or \
                 give the rail's cant to the track",
                set.rotate
            ),
        ));
    }
    let factor = match (set.len_factor, set.len_name.as_deref()) {
        (Some(f), None) => f,
        (None, None) => 1.0,
        (factor, Some(name)) => {
            let named = match name {
                "m" => 1.0,
                "mm" => 1000.0,
                "cm" => 100.0,
                _ => {
                    return Err(file_error(
                        path,
                        None,
                        format!("units.len = {name:?}: expected 'm', 'cm' or 'mm'"),
                    ));
                }
            };
            match factor {
                Some(f) if (f - named).abs() > 1e-9 * named => {
                    return Err(file_error(
                        path,
                        None,
                        format!("units.len = {name:?} contradicts units.len.f = {f}"),
                    ));
                }
                _ => named,
            }
        }
    };
    // (1) minimum point distance
    let mut kept: Vec<(f64, f64, f64)> = Vec::with_capacity(rows.len());
    for r in rows {
        if let Some(p) = kept.last()
            && set.dist_min > 0.0
            && (r.0 - p.0).hypot(r.1 - p.1) < set.dist_min
        {
            continue;
        }
        kept.push(r);
    }
    let within = |v: f64, b: [f64; 2]| b[0] >= b[1] || (v >= b[0] && v <= b[1]);
    let mut out: Vec<(f64, f64, f64)> = kept
        .into_iter()
        // (2) shift
        .map(|(y, z, w)| (y + set.shift[0], z + set.shift[1], w))
        // (4) bounds
        .filter(|&(y, z, _)| within(y, set.bound_y) && within(z, set.bound_z))
        // (5) mirror
        .map(|(y, z, w)| {
            (
                if set.mirror[0] { -y } else { y },
                if set.mirror[1] { -z } else { z },
                w,
            )
        })
        // (7) units
        .map(|(y, z, w)| (y / factor, z / factor, w))
        .collect();
    // (6) inversion
    if set.inversion {
        out.reverse();
    }
    if out.is_empty() {
        return Err(file_error(
            path,
            None,
            "no points left inside bound.y/bound.z",
        ));
    }
    Ok(out)
}

fn key_value(line: &str) -> Option<(&str, &str)> {
    let (k, v) = line.split_once('=')?;
    let k = k.trim();
    (!k.is_empty() && !k.contains(char::is_whitespace)).then_some((k, v.trim()))
}

fn number(v: &str) -> Option<f64> {
    v.trim().parse::<f64>().ok().filter(|x| x.is_finite())
}

fn flag(v: f64, key: &str) -> Result<bool, String> {
    match v {
        0.0 => Ok(false),
        1.0 => Ok(true),
        _ => Err(format!("{key} = {v}: expected 0 or 1")),
    }
}

/// Reads a SIMPACK profile file of either kind.
pub fn read_simpack(path: impl AsRef<Path>) -> Result<SimpackProfile, Error> {
    let path = path.as_ref();
    parse_simpack(&read_text(path)?, &path.display().to_string())
}

fn expect_kind(p: &SimpackProfile, want: ProfileKind, path: &Path) -> Result<(), Error> {
    if p.kind != want {
        let (t, reader) = match p.kind {
            ProfileKind::Wheel => (1, "read_simpack_wheel / WheelProfile.from_file"),
            ProfileKind::Rail => (0, "read_simpack_rail / RailProfile.from_file"),
        };
        return Err(file_error(
            &path.display().to_string(),
            None,
            format!(
                "this is a SIMPACK {} profile (header type = {t}), not a {} profile; read it \
                 with {reader}",
                p.kind.name(),
                want.name()
            ),
        ));
    }
    Ok(())
}

/// Reads a SIMPACK wheel profile (`.prw`, `type = 1`); `flange_back = s[0]`.
pub fn read_simpack_wheel(path: impl AsRef<Path>) -> Result<WheelProfile, Error> {
    let path = path.as_ref();
    let p = read_simpack(path)?;
    expect_kind(&p, ProfileKind::Wheel, path)?;
    Ok(WheelProfile::from_points(
        p.points.name,
        &p.points.s,
        &p.points.f,
    )?)
}

/// Reads a SIMPACK rail profile (`.prr`, `type = 0`).
pub fn read_simpack_rail(path: impl AsRef<Path>) -> Result<RailProfile, Error> {
    let path = path.as_ref();
    let p = read_simpack(path)?;
    expect_kind(&p, ProfileKind::Rail, path)?;
    Ok(RailProfile::from_points(
        p.points.name,
        &p.points.s,
        &p.points.f,
    )?)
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

/// The `units.len.f` of SIMPACK text (1 when absent or unreadable; the parser has already
/// validated it).
fn simpack_length_factor(text: &str) -> f64 {
    text.lines()
        .filter_map(|l| key_value(strip_simpack_comment(l).trim()))
        .find(|(k, _)| *k == "units.len.f")
        .and_then(|(_, v)| number(v))
        .or_else(|| {
            text.lines()
                .filter_map(|l| key_value(strip_simpack_comment(l).trim()))
                .find(|(k, _)| *k == "units.len")
                .map(|(_, v)| match v.trim_matches('\'').trim() {
                    "mm" => 1000.0,
                    "cm" => 100.0,
                    _ => 1.0,
                })
        })
        .unwrap_or(1.0)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_separators_comments_and_header() {
        let text = "% measured\n s [mm] ; f [mm]\n0, 1\n1;2 # trailing\n2\t3\n3   4 ! x\n\n";
        let p = parse_csv(text, "x.csv", LengthUnit::Millimetre).unwrap();
        assert_eq!(p.s, vec![0.0, 1e-3, 2e-3, 3e-3]);
        assert_eq!(p.f, vec![1e-3, 2e-3, 3e-3, 4e-3]);
        assert_eq!(p.name, "x");
    }

    #[test]
    fn csv_errors_name_the_line() {
        let e = parse_csv("s,f\n0,1\n1,2x\n", "p.csv", LengthUnit::Metre).unwrap_err();
        assert_eq!(e.to_string().split(':').nth(1), Some("3"), "{e}");
        let e = parse_csv("0,1\n1,,2\n", "p.csv", LengthUnit::Metre).unwrap_err();
        assert!(e.to_string().starts_with("p.csv:2:"), "{e}");
        let e = parse_csv("0 1 2\n", "p.csv", LengthUnit::Metre).unwrap_err();
        assert!(e.to_string().starts_with("p.csv:1:"), "{e}");
        let e = parse_csv("# only\n", "p.csv", LengthUnit::Metre).unwrap_err();
        assert!(matches!(
            e,
            Error::FileFormat(FileFormatError { line: None, .. })
        ));
    }

    #[test]
    fn decreasing_files_are_reversed_and_folds_rejected() {
        let p = parse_csv("3,0\n2,1\n1,2\n0,3\n", "d.csv", LengthUnit::Metre).unwrap();
        assert_eq!(p.s, vec![0.0, 1.0, 2.0, 3.0]);
        assert_eq!(p.f, vec![3.0, 2.0, 1.0, 0.0]);
        let e = parse_csv("0,0\n1,1\n2,2\n1.5,3\n", "d.csv", LengthUnit::Metre).unwrap_err();
        assert!(
            matches!(e, Error::Profile(ProfileError::FoldsBack { index: 3, .. })),
            "{e}"
        );
    }

    const PRW: &str = "header.begin\n type = 1 ! wheel\nheader.end\nspline.begin\n \
        comment = 'a ! b'\n mirror.y = 1\n inversion = 1\n units.len.f = 1000\n \
        point.begin\n 2 0.5\n 1 0.25 2.0\n 0 0\n -1 -0.1\n point.end\nspline.end\n";

    #[test]
    fn simpack_settings_are_applied() {
        let p = parse_simpack(PRW, "w.prw").unwrap();
        assert_eq!(p.kind, ProfileKind::Wheel);
        assert_eq!(p.comment, "a ! b");
        // mirrored y: -2, -1, 0, 1 mm; f_w = z
        assert_eq!(p.points.s, vec![-2e-3, -1e-3, 0.0, 1e-3]);
        assert_eq!(p.points.f, vec![0.5e-3, 0.25e-3, 0.0, -0.1e-3]);
        assert_eq!(p.points.weights.as_deref(), Some(&[1.0, 2.0, 1.0, 1.0][..]));
        let rail = PRW
            .replace("type = 1", "type = 0")
            .replace("mirror.y = 1", "mirror.y = 0");
        let p = parse_simpack(&rail, "r.prr").unwrap();
        assert_eq!(p.kind, ProfileKind::Rail);
        assert_eq!(p.points.s, vec![-1e-3, 0.0, 1e-3, 2e-3]);
        assert_eq!(p.points.f, vec![0.1e-3, 0.0, -0.25e-3, -0.5e-3]); // z_r = -z
        let shifted = PRW.replace(
            " inversion = 1\n",
            " inversion = 1\n shift.y = 1\n shift.z = 1\n",
        );
        let p = parse_simpack(&shifted, "w.prw").unwrap();
        assert_eq!(p.points.s, vec![-3e-3, -2e-3, -1e-3, 0.0]);
        assert_eq!(p.points.f[0], 1.5e-3);
        let bounded = PRW.replace(
            " inversion = 1\n",
            " inversion = 1\n bound.y.min = -0.5\n bound.y.max = 1.5\n",
        );
        let p = parse_simpack(&bounded, "w.prw").unwrap();
        assert_eq!(p.points.s, vec![-1e-3, 0.0]);
    }

    #[test]
    fn simpack_errors() {
        let bad = PRW.replace(" 1 0.25 2.0\n", " 1 0.2x5\n");
        let e = parse_simpack(&bad, "w.prw").unwrap_err();
        assert!(e.to_string().starts_with("w.prw:11:"), "{e}");
        let e = parse_simpack(&PRW.replace("mirror.y", "mirror.q"), "w.prw").unwrap_err();
        assert!(
            e.to_string()
                .contains("unknown spline setting \"mirror.q\""),
            "{e}"
        );
        let e = parse_simpack(&PRW.replace("mirror.y = 1", "rotate = 0.025"), "w.prw").unwrap_err();
        assert!(e.to_string().contains("rotate"), "{e}");
        let e = parse_simpack(&PRW.replace("point.end\n", ""), "w.prw").unwrap_err();
        assert!(e.to_string().contains("expected a point row"), "{e}");
        let e = parse_simpack(&PRW.replace("header.end\n", ""), "w.prw").unwrap_err();
        assert!(e.to_string().starts_with("w.prw:3:"), "{e}");
        let e = parse_simpack(&PRW.replace(" 0 0\n", " 1.5 0\n"), "w.prw").unwrap_err();
        assert!(
            matches!(e, Error::Profile(ProfileError::FoldsBack { .. })),
            "{e}"
        );
        let e = parse_simpack(&PRW.replace(" type = 1 ! wheel\n", ""), "w.prw").unwrap_err();
        assert!(e.to_string().contains("type"), "{e}");
    }
}
