//! Accuracy of a contact table: its interpolation compared with direct rigid solves at
//! off-node points of the smooth tread cells, where a bilinear interpolation's error is
//! largest (cell centres and quarter points), away from contact-point jumps.

use crate::error::{Result, ensure_param};
use crate::search::rigid::RigidSolver;
use crate::units::Side;

/// Largest differences between a contact table's interpolation and direct rigid solves at
/// off-node points on the tread (see [`table_accuracy`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TableAccuracy {
    /// Points compared.
    pub points: usize,
    /// Cells sampled (smooth tread cells away from jump cells).
    pub cells: usize,
    /// Largest |Δ s_wheel| (contact position on the wheel) \[m\].
    pub s_wheel: f64,
    /// Largest |Δ s_rail| (contact position on the rail) \[m\].
    pub s_rail: f64,
    /// Largest |Δ contact angle| \[rad\].
    pub contact_angle: f64,
    /// Largest |Δ rolling radius| \[m\].
    pub rolling_radius: f64,
    /// Largest |Δ z| \[m\].
    pub z: f64,
    /// Largest |Δ roll| \[rad\].
    pub roll: f64,
    /// (y, yaw) of the largest contact-position error \[m, rad\].
    pub worst_s_wheel_at: (f64, f64),
}

/// Fractional positions (t along y, u along yaw) inside a cell where [`table_accuracy`]
/// compares: the centre, where a bilinear interpolation's error is largest for a field with
/// curvature along both axes, and two quarter points.
pub const ACCURACY_POINTS: [(f64, f64); 3] = [(0.5, 0.5), (0.25, 0.75), (0.75, 0.25)];

/// Compares `table` with direct solves of `solver` (the same wheelset and track) at the
/// [`ACCURACY_POINTS`] of every cell that lies on the tread and away from contact jumps: no
/// jump cell on either side in the cell or its neighbours along y, and at all four corners
/// both primary contact angles at most `max_contact_angle` \[rad\] (e.g. 5° = 0.0873 rad, the
/// hybrid method's tread limit). Returns the largest absolute differences.
pub fn table_accuracy(
    table: &crate::table::ContactTable,
    solver: &mut RigidSolver,
    max_contact_angle: f64,
) -> Result<TableAccuracy> {
    ensure_param(
        max_contact_angle.is_finite() && max_contact_angle > 0.0,
        "max_contact_angle",
        max_contact_angle,
        "an angle > 0 rad (e.g. 0.0873, 5 degrees)",
    )?;
    let (_, nw) = table.shape();
    let (cy, cw) = table.cell_shape();
    let (yv, wv) = (table.y(), table.yaw());
    let jump = |i: usize, j: usize| Side::BOTH.iter().any(|&s| table.is_jump_cell(s, i, j));
    let mut acc = TableAccuracy::default();
    let mut cache = crate::table::LookupCache::new();
    for i in 0..cy {
        for j in 0..cw {
            if jump(i, j) || (i > 0 && jump(i - 1, j)) || (i + 1 < cy && jump(i + 1, j)) {
                continue;
            }
            let corners = [
                (i, j),
                (i + 1, j),
                (i, (j + 1).min(nw - 1)),
                (i + 1, (j + 1).min(nw - 1)),
            ];
            let tread = corners.iter().all(|&(a, b)| {
                let n = table.node(a, b);
                n.wheels.iter().all(|w| {
                    w.primary.field(crate::table::PointField::ContactAngle)[0].abs()
                        <= max_contact_angle
                })
            });
            if !tread {
                continue;
            }
            acc.cells += 1;
            for (t, u) in ACCURACY_POINTS {
                let y = yv[i] + t * (yv[i + 1] - yv[i]);
                let yaw = if nw > 1 {
                    wv[j] + u * (wv[j + 1] - wv[j])
                } else {
                    wv[0]
                };
                let look = table.lookup(y, yaw, &mut cache)?.contact;
                let direct = solver.solve(y, yaw)?;
                acc.points += 1;
                acc.z = acc.z.max((look.z - direct.z).abs());
                acc.roll = acc.roll.max((look.roll - direct.roll).abs());
                for k in 0..2 {
                    let (a, b) = (&look.wheels[k].primary, &direct.wheels[k].primary);
                    let ds = (a.s_wheel - b.s_wheel).abs();
                    if ds > acc.s_wheel {
                        acc.s_wheel = ds;
                        acc.worst_s_wheel_at = (y, yaw);
                    }
                    acc.s_rail = acc.s_rail.max((a.s_rail - b.s_rail).abs());
                    acc.contact_angle = acc
                        .contact_angle
                        .max((a.contact_angle - b.contact_angle).abs());
                    acc.rolling_radius = acc
                        .rolling_radius
                        .max((a.rolling_radius - b.rolling_radius).abs());
                }
            }
        }
    }
    Ok(acc)
}
