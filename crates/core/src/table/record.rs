//! What the table stores at one grid node, and the checks of a stored node.
//!
//! At each node $(y_i, \psi_j)$ the table holds one [`NodeRecord`]: the wheelset vertical
//! position `z` and roll `φ` of the rigid contact, and per wheel ([`WheelRecord`]) the contact
//! point (all the [`ContactPoint`] fields as a flat [`PointRecord`]; its penetration is 0 by
//! construction) and, when the separation has a second local minimum on that wheel, the
//! second-point candidate and its gap. [`NodeRecord::validate`] checks a record on
//! construction of a table and on load: NaN-free, +inf only as the gap of a missing second
//! point, unit normals, rolling radius > 0, contact angle inside (-90, 90) deg.

use crate::error::ParamError;
use crate::search::point::{ContactPoint, RigidContact, RigidWheelContact};
use crate::units::Side;

use super::field::{POINT_LEN, PointField, field_label};

/// The fields of one contact point (a [`ContactPoint`] without its side and penetration), as
/// a flat array in the order of [`PointField::ALL`], so that interpolation is one loop.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PointRecord {
    /// Values in storage order; see [`PointField::offset`] (SI units of each field).
    pub values: [f64; POINT_LEN],
}

impl PointRecord {
    /// The stored fields of `p` (its side and penetration are dropped).
    pub fn from_contact(p: &ContactPoint) -> Self {
        let mut v = [0.0; POINT_LEN];
        v[0] = p.s_wheel;
        v[1] = p.angle_wheel;
        v[2] = p.s_rail;
        v[3] = p.x_rail;
        v[4..7].copy_from_slice(&p.position);
        v[7..10].copy_from_slice(&p.normal);
        v[10] = p.rolling_radius;
        v[11] = p.contact_angle;
        v[12] = p.curvature_wheel;
        v[13] = p.curvature_rail;
        Self { values: v }
    }

    /// The contact point with these fields on side `side` with penetration `penetration` \[m\].
    pub fn to_contact(&self, side: Side, penetration: f64) -> ContactPoint {
        let v = &self.values;
        ContactPoint {
            side,
            s_wheel: v[0],
            angle_wheel: v[1],
            s_rail: v[2],
            x_rail: v[3],
            position: [v[4], v[5], v[6]],
            normal: [v[7], v[8], v[9]],
            rolling_radius: v[10],
            contact_angle: v[11],
            curvature_wheel: v[12],
            curvature_rail: v[13],
            penetration,
        }
    }

    /// Wheel lateral surface parameter \[m\].
    #[inline]
    pub fn s_wheel(&self) -> f64 {
        self.values[0]
    }

    /// The components of one field (length 1 or 3).
    #[inline]
    pub fn field(&self, f: PointField) -> &[f64] {
        &self.values[f.offset()..f.offset() + f.width()]
    }
}

/// One wheel's part of a [`NodeRecord`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelRecord {
    /// The contact point (zero gap).
    pub primary: PointRecord,
    /// The second-point candidate; all zeros when [`has_second`](Self::has_second) is false.
    pub second: PointRecord,
    /// Gap at the second point \[m\], >= 0; +infinity when there is none.
    pub second_gap: f64,
    /// Whether a second-point candidate exists at this node.
    pub has_second: bool,
}

impl WheelRecord {
    /// The stored form of one wheel's rigid contact.
    pub fn from_rigid(w: &RigidWheelContact) -> Self {
        match &w.second {
            Some(p) => Self {
                primary: PointRecord::from_contact(&w.primary),
                second: PointRecord::from_contact(p),
                second_gap: -p.penetration,
                has_second: true,
            },
            None => Self {
                primary: PointRecord::from_contact(&w.primary),
                second: PointRecord::default(),
                second_gap: f64::INFINITY,
                has_second: false,
            },
        }
    }

    /// Back to the contact type: the primary with penetration 0, the second with
    /// penetration `-second_gap`.
    pub fn to_rigid(&self, side: Side) -> RigidWheelContact {
        RigidWheelContact {
            primary: self.primary.to_contact(side, 0.0),
            second: self
                .has_second
                .then(|| self.second.to_contact(side, -self.second_gap)),
        }
    }
}

/// Everything the table stores at one grid node: the fields of a [`RigidContact`] without
/// its `(y, yaw)`, which are the node's coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NodeRecord {
    /// Wheelset vertical position \[m\] (+ up).
    pub z: f64,
    /// Wheelset roll angle φ \[rad\] (+ lifts the left wheel).
    pub roll: f64,
    /// Per wheel, index 0 right, 1 left.
    pub wheels: [WheelRecord; 2],
}

impl NodeRecord {
    /// The stored form of a rigid-contact result.
    pub fn from_rigid(rc: &RigidContact) -> Self {
        Self {
            z: rc.z,
            roll: rc.roll,
            wheels: [
                WheelRecord::from_rigid(&rc.wheels[0]),
                WheelRecord::from_rigid(&rc.wheels[1]),
            ],
        }
    }

    /// The rigid contact at `(y, yaw)` that this record describes.
    pub fn to_rigid(&self, y: f64, yaw: f64) -> RigidContact {
        RigidContact {
            y,
            yaw,
            z: self.z,
            roll: self.roll,
            wheels: [
                self.wheels[0].to_rigid(Side::Right),
                self.wheels[1].to_rigid(Side::Left),
            ],
        }
    }

    /// Checks that the record is NaN-free, that +infinity appears only as the gap of a
    /// missing second point, and that every stored point is physically possible: a unit
    /// normal (|n| within 1e-6 of 1), a rolling radius > 0 and a contact angle inside
    /// (-90, 90) deg (a contact tilted beyond the vertical is no wheel-on-rail contact). The
    /// error names the offending field.
    pub fn validate(&self) -> std::result::Result<(), ParamError> {
        let finite = |name: &'static str, v: f64| {
            crate::error::ensure_param(v.is_finite(), name, v, "a finite value")
        };
        finite("z", self.z)?;
        finite("roll", self.roll)?;
        for (k, w) in self.wheels.iter().enumerate() {
            for f in PointField::ALL {
                for &v in w.primary.field(f) {
                    finite(field_label(k, f, false), v)?;
                }
                for &v in w.second.field(f) {
                    finite(field_label(k, f, true), v)?;
                }
            }
            let points: &[(&PointRecord, bool)] = if w.has_second {
                &[(&w.primary, false), (&w.second, true)]
            } else {
                &[(&w.primary, false)]
            };
            for &(p, second) in points {
                let n = p.field(PointField::Normal);
                let norm = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                crate::error::ensure_param(
                    (norm - 1.0).abs() <= 1e-6,
                    field_label(k, PointField::Normal, second),
                    norm,
                    "a unit normal (length within 1e-6 of 1)",
                )?;
                let r = p.field(PointField::RollingRadius)[0];
                crate::error::ensure_param(
                    r > 0.0,
                    field_label(k, PointField::RollingRadius, second),
                    r,
                    "a rolling radius > 0 m",
                )?;
                let angle = p.field(PointField::ContactAngle)[0];
                crate::error::ensure_param(
                    angle.abs() < std::f64::consts::FRAC_PI_2,
                    field_label(k, PointField::ContactAngle, second),
                    angle,
                    "a contact angle in (-pi/2, pi/2) rad",
                )?;
            }
            let gap_name = if k == 0 {
                "right.second_gap"
            } else {
                "left.second_gap"
            };
            if w.has_second {
                finite(gap_name, w.second_gap)?;
            } else {
                crate::error::ensure_param(
                    w.second_gap == f64::INFINITY,
                    gap_name,
                    w.second_gap,
                    "+inf when there is no second point",
                )?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A contact point with distinct finite fields, lateral position `s` and penetration `pen`.
    pub(crate) fn point(side: Side, s: f64, pen: f64) -> ContactPoint {
        ContactPoint {
            side,
            s_wheel: s,
            angle_wheel: 0.1,
            s_rail: 0.2,
            x_rail: 0.3,
            position: [0.4, 0.5, 0.6],
            normal: [0.0, 0.6, 0.8],
            rolling_radius: 0.46,
            contact_angle: 0.7,
            curvature_wheel: 1.0,
            curvature_rail: 2.0,
            penetration: pen,
        }
    }

    #[test]
    fn record_round_trips_a_contact_point() {
        let p = point(Side::Left, 0.01, 0.0);
        assert_eq!(PointRecord::from_contact(&p).to_contact(Side::Left, 0.0), p);
        let w = RigidWheelContact {
            primary: p,
            second: Some(point(Side::Left, -0.03, -2e-3)),
        };
        let r = WheelRecord::from_rigid(&w);
        assert_eq!(r.second_gap, 2e-3);
        assert_eq!(r.to_rigid(Side::Left), w);
        let none = RigidWheelContact {
            primary: p,
            second: None,
        };
        let r = WheelRecord::from_rigid(&none);
        assert!(!r.has_second && r.second_gap == f64::INFINITY);
        assert_eq!(r.to_rigid(Side::Left), none);
    }

    #[test]
    fn validate_rejects_nan_and_misplaced_inf() {
        let mut n = NodeRecord::from_rigid(&RigidContact {
            y: 0.0,
            yaw: 0.0,
            z: 0.0,
            roll: 0.0,
            wheels: [
                RigidWheelContact {
                    primary: point(Side::Right, 0.0, 0.0),
                    second: None,
                },
                RigidWheelContact {
                    primary: point(Side::Left, 0.0, 0.0),
                    second: None,
                },
            ],
        });
        assert!(n.validate().is_ok());
        let normal_y = n.wheels[1].primary.values[8];
        n.wheels[1].primary.values[8] = f64::NAN;
        let e = n.validate().unwrap_err();
        assert_eq!(e.name, "left.normal");
        n.wheels[1].primary.values[8] = normal_y + 0.1; // finite, but not a unit normal
        let e = n.validate().unwrap_err();
        assert_eq!(e.name, "left.normal");
        n.wheels[1].primary.values[8] = normal_y;
        n.wheels[0].second_gap = 1e-3; // no second point but a finite gap
        assert_eq!(n.validate().unwrap_err().name, "right.second_gap");
        n.wheels[0].has_second = true;
        // a second point is checked like a primary one: all zeros has no unit normal
        assert_eq!(n.validate().unwrap_err().name, "right.normal_2");
        n.wheels[0].second = n.wheels[0].primary;
        assert!(n.validate().is_ok());
        n.wheels[0].second_gap = f64::INFINITY; // a second point with an infinite gap
        assert_eq!(n.validate().unwrap_err().name, "right.second_gap");
    }
}
