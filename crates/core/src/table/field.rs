//! The stored fields of one contact point: their order in a
//! [`PointRecord`](super::PointRecord) ([`POINT_LEN`] values), their dataset names (those of the
//! [`ContactPoint`](crate::search::point::ContactPoint) fields; the second point's carry the
//! suffix `_2`), SI units and descriptions as written to a table file, and the static labels
//! that the validation errors of a [`NodeRecord`](super::NodeRecord) name.

/// Number of `f64` values in a [`PointRecord`](super::PointRecord).
pub const POINT_LEN: usize = 14;

/// The fields of one contact point as stored in a table, in storage order.
///
/// The names are those of the [`ContactPoint`](crate::search::point::ContactPoint) fields and
/// of the HDF5 datasets; the second point's datasets carry the suffix `_2`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PointField {
    /// Wheel lateral surface parameter $s^w_1$ \[m\].
    SWheel,
    /// Wheel circumferential surface parameter $s^w_2$ \[rad\].
    AngleWheel,
    /// Rail lateral surface parameter $s^r_2$ \[m\].
    SRail,
    /// Rail longitudinal surface parameter $s^r_1$ \[m\].
    XRail,
    /// Contact point on the rail, track frame \[m\] (3 components).
    Position,
    /// Unit contact normal, rail to wheel, track frame [-] (3 components).
    Normal,
    /// Rolling radius \[m\].
    RollingRadius,
    /// Contact angle δ \[rad\].
    ContactAngle,
    /// Lateral curvature of the wheel profile [1/m].
    CurvatureWheel,
    /// Lateral curvature of the rail profile [1/m].
    CurvatureRail,
}

impl PointField {
    /// All fields, in storage order.
    pub const ALL: [PointField; 10] = [
        PointField::SWheel,
        PointField::AngleWheel,
        PointField::SRail,
        PointField::XRail,
        PointField::Position,
        PointField::Normal,
        PointField::RollingRadius,
        PointField::ContactAngle,
        PointField::CurvatureWheel,
        PointField::CurvatureRail,
    ];

    /// Dataset name, e.g. `"s_wheel"` (the same as the
    /// [`ContactPoint`](crate::search::point::ContactPoint) field).
    pub fn name(self) -> &'static str {
        match self {
            PointField::SWheel => "s_wheel",
            PointField::AngleWheel => "angle_wheel",
            PointField::SRail => "s_rail",
            PointField::XRail => "x_rail",
            PointField::Position => "position",
            PointField::Normal => "normal",
            PointField::RollingRadius => "rolling_radius",
            PointField::ContactAngle => "contact_angle",
            PointField::CurvatureWheel => "curvature_wheel",
            PointField::CurvatureRail => "curvature_rail",
        }
    }

    /// Name of the second point's dataset, e.g. `"s_wheel_2"`.
    pub fn name_second(self) -> &'static str {
        match self {
            PointField::SWheel => "s_wheel_2",
            PointField::AngleWheel => "angle_wheel_2",
            PointField::SRail => "s_rail_2",
            PointField::XRail => "x_rail_2",
            PointField::Position => "position_2",
            PointField::Normal => "normal_2",
            PointField::RollingRadius => "rolling_radius_2",
            PointField::ContactAngle => "contact_angle_2",
            PointField::CurvatureWheel => "curvature_wheel_2",
            PointField::CurvatureRail => "curvature_rail_2",
        }
    }

    /// Field with dataset name `name` (with or without the `_2` suffix), and whether it is
    /// the second point's.
    pub fn from_name(name: &str) -> Option<(PointField, bool)> {
        PointField::ALL.iter().find_map(|&f| {
            if f.name() == name {
                Some((f, false))
            } else if f.name_second() == name {
                Some((f, true))
            } else {
                None
            }
        })
    }

    /// SI unit, as written in the file's `units` attribute: `"m"`, `"rad"`, `"1"` or `"1/m"`.
    pub fn units(self) -> &'static str {
        match self {
            PointField::SWheel
            | PointField::SRail
            | PointField::XRail
            | PointField::Position
            | PointField::RollingRadius => "m",
            PointField::AngleWheel | PointField::ContactAngle => "rad",
            PointField::Normal => "1",
            PointField::CurvatureWheel | PointField::CurvatureRail => "1/m",
        }
    }

    /// One-line description (written as the dataset's `description` attribute).
    pub fn description(self) -> &'static str {
        match self {
            PointField::SWheel => "wheel lateral profile coordinate s_w, + toward the field side",
            PointField::AngleWheel => {
                "wheel circumferential angle from the point below the axle, + toward +X"
            }
            PointField::SRail => "rail lateral profile coordinate s_r, + toward the field side",
            PointField::XRail => "rail longitudinal coordinate (track X) of the contact point",
            PointField::Position => "contact point on the rail surface, track frame (X, Y, Z)",
            PointField::Normal => "unit contact normal from the rail into the wheel, track frame",
            PointField::RollingRadius => "rolling radius r0 + f_w(s_w)",
            PointField::ContactAngle => {
                "contact angle from the vertical, + leaning toward the track centre"
            }
            PointField::CurvatureWheel => "wheel profile lateral curvature, + convex toward rail",
            PointField::CurvatureRail => "rail profile lateral curvature, + convex toward wheel",
        }
    }

    /// Number of components: 3 for `position` and `normal`, 1 otherwise.
    pub fn width(self) -> usize {
        match self {
            PointField::Position | PointField::Normal => 3,
            _ => 1,
        }
    }

    /// Index of the first component in [`PointRecord::values`](super::PointRecord::values).
    pub fn offset(self) -> usize {
        match self {
            PointField::SWheel => 0,
            PointField::AngleWheel => 1,
            PointField::SRail => 2,
            PointField::XRail => 3,
            PointField::Position => 4,
            PointField::Normal => 7,
            PointField::RollingRadius => 10,
            PointField::ContactAngle => 11,
            PointField::CurvatureWheel => 12,
            PointField::CurvatureRail => 13,
        }
    }
}

/// `"right.s_wheel"`-style labels for error messages (static, so that errors never allocate).
pub(super) fn field_label(side: usize, f: PointField, second: bool) -> &'static str {
    const R: [&str; 10] = [
        "right.s_wheel",
        "right.angle_wheel",
        "right.s_rail",
        "right.x_rail",
        "right.position",
        "right.normal",
        "right.rolling_radius",
        "right.contact_angle",
        "right.curvature_wheel",
        "right.curvature_rail",
    ];
    const L: [&str; 10] = [
        "left.s_wheel",
        "left.angle_wheel",
        "left.s_rail",
        "left.x_rail",
        "left.position",
        "left.normal",
        "left.rolling_radius",
        "left.contact_angle",
        "left.curvature_wheel",
        "left.curvature_rail",
    ];
    const R2: [&str; 10] = [
        "right.s_wheel_2",
        "right.angle_wheel_2",
        "right.s_rail_2",
        "right.x_rail_2",
        "right.position_2",
        "right.normal_2",
        "right.rolling_radius_2",
        "right.contact_angle_2",
        "right.curvature_wheel_2",
        "right.curvature_rail_2",
    ];
    const L2: [&str; 10] = [
        "left.s_wheel_2",
        "left.angle_wheel_2",
        "left.s_rail_2",
        "left.x_rail_2",
        "left.position_2",
        "left.normal_2",
        "left.rolling_radius_2",
        "left.contact_angle_2",
        "left.curvature_wheel_2",
        "left.curvature_rail_2",
    ];
    let i = PointField::ALL.iter().position(|&g| g == f).unwrap_or(0);
    match (side, second) {
        (0, false) => R[i],
        (0, true) => R2[i],
        (_, false) => L[i],
        (_, true) => L2[i],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_offsets_cover_the_record_once() {
        let mut seen = [0; POINT_LEN];
        for f in PointField::ALL {
            for c in 0..f.width() {
                seen[f.offset() + c] += 1;
            }
            assert_eq!(PointField::from_name(f.name()), Some((f, false)));
            assert_eq!(PointField::from_name(f.name_second()), Some((f, true)));
        }
        assert_eq!(seen, [1; POINT_LEN]);
        // the labels used in errors agree with the names
        assert_eq!(field_label(0, PointField::Normal, false), "right.normal");
        assert_eq!(
            field_label(1, PointField::CurvatureRail, true),
            "left.curvature_rail_2"
        );
    }
}
