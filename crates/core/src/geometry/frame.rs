//! Wheelset poses and their frames: the pose limits every search checks (module docs of
//! [`super`], "Pose limits"), [`WheelsetPose`] and the rotation of the intermediate frame
//! [`WheelsetFrame`] with its roll and yaw derivatives.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::{ParamError, ensure_param};

/// Largest lateral shift `|y|` of a wheelset pose \[m\] (module docs, "Pose limits").
pub const MAX_LATERAL_SHIFT: f64 = 0.1;
/// Largest vertical position `|z|` of a wheelset pose from the rest position \[m\].
pub const MAX_VERTICAL: f64 = 0.1;
/// Roll angles must satisfy `|roll| < MAX_ROLL` \[rad\].
pub const MAX_ROLL: f64 = 0.5;
/// Yaw angles must satisfy `|yaw| < MAX_YAW` \[rad\].
pub const MAX_YAW: f64 = 0.5;
/// Largest longitudinal position `|x|` along the track \[m\].
pub const MAX_TRACK_X: f64 = 1e7;

/// A wheelset pose: position of the centre and Euler angles (pitch does not enter the
/// geometry: the wheels are surfaces of revolution about the axle).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelsetPose {
    /// Longitudinal position of the centre along the track \[m\].
    pub x: f64,
    /// Lateral shift \[m\] (+ left).
    pub y: f64,
    /// Vertical position \[m\] (+ up, 0 in the centred rest position).
    pub z: f64,
    /// Roll angle φ \[rad\] (+ lifts the left wheel).
    pub roll: f64,
    /// Yaw angle ψ \[rad\] (+ turns the front to the left).
    pub yaw: f64,
}

impl WheelsetPose {
    /// Checks every coordinate against the pose limits of the [module docs](super) (finite,
    /// [`MAX_LATERAL_SHIFT`], [`MAX_VERTICAL`], [`MAX_ROLL`], [`MAX_YAW`], [`MAX_TRACK_X`]).
    pub fn validate(&self) -> Result<(), ParamError> {
        ensure_param(
            self.x.is_finite() && self.x.abs() <= MAX_TRACK_X,
            "x",
            self.x,
            "a track position in [-1e7, 1e7] m",
        )?;
        ensure_param(
            self.y.is_finite() && self.y.abs() <= MAX_LATERAL_SHIFT,
            "y",
            self.y,
            "a lateral shift in [-0.1, 0.1] m from the track centreline",
        )?;
        ensure_param(
            self.z.is_finite() && self.z.abs() <= MAX_VERTICAL,
            "z",
            self.z,
            "a vertical position in [-0.1, 0.1] m from the rest position",
        )?;
        ensure_param(
            self.roll.is_finite() && self.roll.abs() < MAX_ROLL,
            "roll",
            self.roll,
            "a roll angle in (-0.5, 0.5) rad",
        )?;
        ensure_param(
            self.yaw.is_finite() && self.yaw.abs() < MAX_YAW,
            "yaw",
            self.yaw,
            "a yaw angle in (-0.5, 0.5) rad",
        )
    }
}

impl WheelsetFrame {
    /// Yaw angle ψ of the frame \[rad\] (from the rotation's first column).
    #[inline]
    pub fn yaw(&self) -> f64 {
        self.rot[(1, 0)].atan2(self.rot[(0, 0)])
    }

    /// Roll angle φ of the frame \[rad\] (from the rotation's third row).
    #[inline]
    pub fn roll(&self) -> f64 {
        self.rot[(2, 1)].atan2(self.rot[(2, 2)])
    }
}

/// Position and orientation of the wheelset intermediate frame, with the derivatives of the
/// rotation by roll and yaw (for the rigid-contact Jacobian).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelsetFrame {
    /// Absolute position of the wheelset centre, track frame \[m\].
    pub center: Vector3<f64>,
    /// $\mathbf A^{wi} = \mathbf R_z(\psi)\mathbf R_x(\phi)$.
    pub rot: Matrix3<f64>,
    /// $\partial \mathbf A^{wi}/\partial\phi$.
    pub drot_droll: Matrix3<f64>,
    /// $\partial \mathbf A^{wi}/\partial\psi$.
    pub drot_dyaw: Matrix3<f64>,
}

impl WheelsetFrame {
    /// Frame of `pose`, with the centre at height `rest_height + pose.z`.
    pub fn new(pose: &WheelsetPose, rest_height: f64) -> Self {
        let (sp, cp) = pose.roll.sin_cos();
        let (sy, cy) = pose.yaw.sin_cos();
        let rz = Matrix3::new(cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0);
        let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cp, -sp, 0.0, sp, cp);
        let drz = Matrix3::new(-sy, -cy, 0.0, cy, -sy, 0.0, 0.0, 0.0, 0.0);
        let drx = Matrix3::new(0.0, 0.0, 0.0, 0.0, -sp, -cp, 0.0, cp, -sp);
        Self {
            center: Vector3::new(pose.x, pose.y, rest_height + pose.z),
            rot: rz * rx,
            drot_droll: rz * drx,
            drot_dyaw: drz * rx,
        }
    }

    /// Unit vector of the axle (wheelset Y axis) in the track frame.
    #[inline]
    pub fn axle(&self) -> Vector3<f64> {
        self.rot.column(1).into_owned()
    }
}
