//! Helpers shared by the profile file readers (leaf module): file errors with a line number,
//! the profile name from the file stem, reading the file, the byte-order mark, field splitting
//! and the lateral ordering of the points.

use std::path::Path;

use crate::error::{Error, FileFormatError, ProfileError};

pub(super) fn file_error(path: &str, line: Option<usize>, message: impl Into<String>) -> Error {
    Error::FileFormat(FileFormatError {
        path: path.to_owned(),
        line,
        message: message.into(),
    })
}

pub(super) fn stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| path.display().to_string())
}

pub(super) fn read_text(path: &Path) -> Result<String, Error> {
    std::fs::read_to_string(path).map_err(|e| Error::io(path, e))
}

/// Puts points in increasing lateral order (reversing a decreasing file) and rejects a
/// lateral coordinate that reverses direction.
pub(super) fn orient(
    s: &mut [f64],
    f: &mut [f64],
    w: Option<&mut [f64]>,
) -> Result<(), ProfileError> {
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
pub(super) fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

pub(super) fn split_fields(line: &str) -> Vec<&str> {
    line.split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|f| !f.is_empty())
        .collect()
}
