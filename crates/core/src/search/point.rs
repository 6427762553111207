//! Contact point and rigid-contact result types shared by the on-line search, the rigid
//! (Eq. 8) solver and the contact table.
//!
//! Surface parameters follow Sugiyama & Suda (2009), Sec. 2: the wheel point is fixed by its
//! lateral profile coordinate $s^w_1$ (`s_wheel`) and its circumferential angle $s^w_2$
//! (`angle_wheel`), the rail point by its longitudinal coordinate $s^r_1$ (`x_rail`) and its
//! lateral profile coordinate $s^r_2$ (`s_rail`).

use serde::{Deserialize, Serialize};

use crate::units::Side;

/// One contact point between a wheel and its rail.
///
/// All vectors are in the track frame. The **penetration** is Eq. 6 with the sign of
/// DESIGN.md: $\delta_n = -\mathbf n^r \cdot (\mathbf r^w_P - \mathbf r^r_P)$ with the rail
/// normal $\mathbf n^r$ pointing from the rail into the wheel, so `penetration > 0` is overlap
/// and `penetration < 0` a gap (for a rigid-contact point it is 0 to round-off).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactPoint {
    /// Which wheel/rail pair.
    pub side: Side,
    /// Wheel lateral surface parameter $s^w_1$ \[m\] (profile coordinate, + toward the field side).
    pub s_wheel: f64,
    /// Wheel circumferential surface parameter $s^w_2$ \[rad\]: angle about the axle from the
    /// point straight below it in the wheelset intermediate frame, + toward the front (+X).
    pub angle_wheel: f64,
    /// Rail lateral surface parameter $s^r_2$ \[m\] (profile coordinate, + toward the field side).
    pub s_rail: f64,
    /// Rail longitudinal surface parameter $s^r_1$ \[m\]: track X of the contact point; relative
    /// to the wheelset centre it is the longitudinal offset of the contact due to yaw.
    pub x_rail: f64,
    /// Contact point on the rail surface, track frame \[m\].
    pub position: [f64; 3],
    /// Unit contact normal of the rail surface (rail -> wheel), track frame [-].
    pub normal: [f64; 3],
    /// Rolling radius at the contact point, $r_0 + f_w(s_w)$ \[m\], e.g. 0.46 m.
    pub rolling_radius: f64,
    /// Contact angle δ \[rad\]: angle of the normal from the vertical, + leaning toward the track
    /// centre (flange contact large and positive).
    pub contact_angle: f64,
    /// Lateral curvature of the wheel profile at the point, + where the wheel is convex toward
    /// the rail [1/m] (the concave flange root is negative).
    pub curvature_wheel: f64,
    /// Lateral curvature of the rail profile at the point, + where the rail is convex toward
    /// the wheel [1/m] (a new rail head is positive).
    pub curvature_rail: f64,
    /// Penetration (Eq. 6) \[m\]: + overlap, - gap.
    pub penetration: f64,
}

/// Rigid contact of one wheel: the contact point and, when the separation has a second local
/// minimum on that wheel (e.g. the flange while the tread carries the load), that point with
/// its gap (`-penetration`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigidWheelContact {
    /// The point in contact (zero gap).
    pub primary: ContactPoint,
    /// The second-point candidate, if any (its `penetration` is minus its gap, <= 0).
    pub second: Option<ContactPoint>,
}

impl RigidWheelContact {
    /// Gap at the second-point candidate \[m\], +infinity when there is none.
    pub fn second_gap(&self) -> f64 {
        self.second.map_or(f64::INFINITY, |p| -p.penetration)
    }
}

/// Rigid (non-conformal, Eq. 8) contact of a wheelset at lateral shift `y` and yaw `yaw`:
/// the vertical position and roll at which both wheels touch their rails without indentation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigidContact {
    /// Wheelset lateral shift \[m\] (+ left).
    pub y: f64,
    /// Wheelset yaw angle ψ \[rad\].
    pub yaw: f64,
    /// Wheelset vertical position \[m\] (+ up, 0 in the centred rest position).
    pub z: f64,
    /// Wheelset roll angle φ \[rad\] (+ lifts the left wheel).
    pub roll: f64,
    /// Per wheel, index 0 right, 1 left.
    pub wheels: [RigidWheelContact; 2],
}
