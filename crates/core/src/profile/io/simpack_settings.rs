//! The processing settings of a SIMPACK profile file's `spline.begin` block and their
//! application to the points, in the order the format numbers them (see [`super::simpack`]):
//! (1) `point.dist.min`, (2) `shift.y`, `shift.z`, (3) `rotate` (only 0), (4) `bound.y`,
//! `bound.z` (active when min < max), (5) `mirror.y`, `mirror.z`, (6) `inversion`, (7) the
//! length unit, `units.len.f` = `l[User]/l\[m\]` or `units.len` = `'m'`, `'cm'`, `'mm'` (both
//! given must agree); `approx.smooth` must be 0.

use crate::error::Error;

use super::text::file_error;

pub(super) struct SplineSettings {
    pub(super) approx_smooth: f64,
    pub(super) dist_min: f64,
    pub(super) shift: [f64; 2],
    pub(super) rotate: f64,
    pub(super) bound_y: [f64; 2],
    pub(super) bound_z: [f64; 2],
    pub(super) mirror: [bool; 2],
    pub(super) inversion: bool,
    pub(super) len_factor: Option<f64>,
    pub(super) len_name: Option<String>,
    pub(super) comment: String,
}

impl Default for SplineSettings {
    /// The format's defaults: no processing, bounds inactive (min > max), unit not given.
    fn default() -> Self {
        Self {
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
        }
    }
}

/// Applies the SIMPACK processing settings (1)-(7) and converts to metres.
pub(super) fn process(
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
