//! The off-line contact table: rigid contact (Eq. 8) pre-computed over a grid of lateral shift
//! `y` and yaw `ψ`, interpolated during a simulation (Sugiyama & Suda 2009, Sec. 3.2-3.3).
//!
//! # What is stored
//! At each node $(y_i, \psi_j)$ the table holds one [`NodeRecord`]: the wheelset vertical
//! position `z` and roll `φ` of the rigid contact, and per wheel the contact point (all the
//! [`ContactPoint`] fields; its penetration is 0 by construction) and, when the separation has
//! a second local minimum on that wheel, the second-point candidate and its gap. Nodes are
//! kept as an array of structs in y-major order (`index = i * n_yaw + j`), so one bilinear
//! lookup reads four records from two contiguous pairs.
//!
//! # Interpolation
//! Inside cell $[y_i, y_{i+1}] \times [\psi_j, \psi_{j+1}]$ with
//! $t = (y - y_i)/(y_{i+1} - y_i)$ and $u = (\psi - \psi_j)/(\psi_{j+1} - \psi_j)$ every field
//! is bilinear,
//! $f = (1-t)(1-u) f_{ij} + t (1-u) f_{i+1,j} + (1-t) u f_{i,j+1} + t u f_{i+1,j+1}$,
//! so nodes are reproduced exactly and the error on a $C^2$ field is at most
//! $\tfrac18 (h_y^2 \max|f_{yy}| + h_\psi^2 \max|f_{\psi\psi}|)$. Each field is interpolated on
//! its own (the contact angle is not recomputed from the interpolated normal); the normal is
//! renormalised afterwards. A second point is returned only when it is present at all four
//! corners (on a cell edge or at a node: at the corners with a nonzero weight, so that nodes
//! are reproduced exactly). A table with a single yaw value interpolates linearly in `y` only.
//!
//! # Contact-point jumps
//! When the contact moves from the tread to the flange, the rigid contact point jumps: the
//! primary point at one node and at its neighbour lie on different branches of the
//! separation function, and blending them would give a point on neither surface region. An
//! edge between two adjacent nodes is a **jump edge** on side `k` when
//! 1. the primary `s_wheel` values at its ends differ by more than
//!    [`GenerateParams::jump_threshold`] (default 1 mm), and
//! 2. the primary at one end lies nearer (in `s_wheel`) to the second-point candidate at the
//!    other end than to that end's primary: a branch switch, not a fast continuous motion.
//!
//! 3. (tables made by [`ContactTable::generate`] only) the primary `s_wheel` changes by more
//!    than the threshold and the solver, bisecting the edge
//!    [`GenerateParams::refine_steps`] times (default 6) toward the larger change, finds more
//!    than half of the change within the last $1/2^6$ of the edge: a discontinuity that the
//!    solver reported no second-point candidate for (S1002/UIC60 1:40 has two: the tread
//!    jump near y = 0.24 mm and the flange-root jump near 6.26 mm).
//!
//! A cell with a jump edge on side `k` is a **jump cell** on side `k`. There, side `k`'s
//! fields are taken from the cell edge of constant `y` nearer to the query (ties go to the
//! lower `y`), linear in yaw along it, or from its nearer end when that edge is itself a jump
//! edge; `z` and `φ`, continuous across the jump, stay bilinear. The jump is therefore placed
//! at the cell's mid-line in `y`, within half a cell of where it really is: use a finer `y`
//! axis near the flange (non-uniform axes are supported). The lookup result says, per side,
//! whether the cell was a jump cell, so that a hybrid search can switch to the on-line
//! Newton search there (paper Sec. 3.3, Fig. 5).
//!
//! # Out-of-table queries
//! See [`OutOfTablePolicy`]: by default the query is clamped to the table edge and the
//! result is flagged [`TableLookup::clamped`]; the alternative is an error.
//!
//! # Files
//! [`ContactTable::save`] / [`ContactTable::load`] (feature `hdf5`) use the HDF5 layout
//! described in the [`hdf5`] module, readable with h5py alone.

mod generate;
#[cfg(feature = "hdf5")]
pub mod hdf5;
mod lookup;
mod rigid_table;
pub mod synthetic;
mod verify;

pub use generate::{GenerateParams, MAX_TABLE_NODES};
pub use lookup::{LookupCache, OutOfTablePolicy, TableLookup};
pub use rigid_table::{model_description, model_json};
pub use verify::{VERIFY_ANGLE_TOL, VERIFY_LENGTH_TOL};

use std::fmt;

use crate::error::{Error, ParamError, Result, TableError};
use crate::search::point::{ContactPoint, RigidContact, RigidWheelContact};
use crate::units::Side;
use lookup::Axis;

/// Number of `f64` values in a [`PointRecord`].
pub const POINT_LEN: usize = 14;

/// The fields of one contact point as stored in a table, in storage order.
///
/// The names are those of the [`ContactPoint`] fields and of the HDF5 datasets; the second
/// point's datasets carry the suffix `_2`.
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

    /// Dataset name, e.g. `"s_wheel"` (the same as the [`ContactPoint`] field).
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

    /// Index of the first component in [`PointRecord::values`].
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

/// `"right.s_wheel"`-style labels for error messages (static, so that errors never allocate).
fn field_label(side: usize, f: PointField, second: bool) -> &'static str {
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

/// Where a table came from: the model it was built from and who built it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TableMeta {
    /// The profiles and parameters the table was built from, as JSON (opaque to the table;
    /// the caller serialises its wheelset/track model), so that a table can be checked
    /// against the inputs it claims.
    pub model_json: String,
    /// Human-readable summary, e.g. `"S1002 / UIC60 1:40, gauge 1.435 m, r0 0.46 m"`.
    pub description: String,
    /// Program and version that built the table, e.g. `"wheelrail-core 0.1.0"`.
    pub created_by: String,
}

impl TableMeta {
    /// Metadata with `created_by` set to this crate and its version.
    pub fn new(model_json: impl Into<String>, description: impl Into<String>) -> Self {
        Self {
            model_json: model_json.into(),
            description: description.into(),
            created_by: CREATED_BY.to_string(),
        }
    }
}

/// `"wheelrail-core <version>"`.
pub const CREATED_BY: &str = concat!("wheelrail-core ", env!("CARGO_PKG_VERSION"));

/// Jump-code bit: the edge along `y` at the cell's lower yaw, nodes `(i, j)`-`(i+1, j)`.
pub const JUMP_EDGE_Y_AT_YAW0: u8 = 1;
/// Jump-code bit: the edge along `y` at the cell's upper yaw, nodes `(i, j+1)`-`(i+1, j+1)`.
pub const JUMP_EDGE_Y_AT_YAW1: u8 = 2;
/// Jump-code bit: the edge along yaw at the cell's lower `y`, nodes `(i, j)`-`(i, j+1)`.
pub const JUMP_EDGE_YAW_AT_Y0: u8 = 4;
/// Jump-code bit: the edge along yaw at the cell's upper `y`, nodes `(i+1, j)`-`(i+1, j+1)`.
pub const JUMP_EDGE_YAW_AT_Y1: u8 = 8;

/// A rigid contact table over a `(y, yaw)` grid; see the [module docs](self).
///
/// Build it with [`ContactTable::generate`] (parallel, from a rigid-contact solver),
/// [`ContactTable::from_nodes`], or [`ContactTable::load`] (feature `hdf5`); query it with
/// [`ContactTable::lookup`], which never allocates.
///
/// # Example
/// With the analytic stand-in for the rigid solver ([`synthetic`]), whose left wheel jumps
/// to the flange at y = 6 mm (at zero yaw):
/// ```
/// use wheelrail_core::table::{synthetic::SyntheticModel, GenerateParams, LookupCache};
/// let y: Vec<f64> = (0..49).map(|i| -0.012 + 0.0005 * i as f64).collect();
/// let table = SyntheticModel::default().table(&y, &[-0.01, 0.0, 0.01], &GenerateParams::default())?;
/// let mut cache = LookupCache::new();
/// let tread = table.lookup(0.002, 0.0, &mut cache)?;
/// let flange = table.lookup(0.0068, -0.005, &mut cache)?;
/// let (t, f) = (&tread.contact.wheels[1], &flange.contact.wheels[1]);
/// assert!(t.primary.contact_angle < 0.1 && t.second.is_none());
/// // flange contact, with the tread point as the second-point candidate; its gap
/// // 0.4 (y - 6 mm - 0.05 yaw) is linear, so interpolated exactly
/// assert!(f.primary.contact_angle > 1.0 && !flange.jump[1]);
/// assert!((f.second_gap() - 0.4 * (0.0068 - 0.00575)).abs() < 1e-12);
/// // outside the table: clamped to the edge and flagged
/// assert!(table.lookup(0.02, 0.0, &mut cache)?.clamped);
/// # Ok::<(), wheelrail_core::Error>(())
/// ```
#[derive(Clone, PartialEq)]
pub struct ContactTable {
    /// Lateral shift axis \[m\], strictly increasing, at least 2 values.
    y: Axis,
    /// Yaw axis \[rad\], strictly increasing, 1 value or more.
    yaw: Axis,
    /// Node records, y-major: node `(i, j)` at `i * n_yaw + j`.
    nodes: Vec<NodeRecord>,
    /// Per side, per cell (y-major, `(n_y - 1) * max(n_yaw - 1, 1)`): jump code, 0 for a
    /// smooth cell, else the `JUMP_EDGE_*` bits of its jump edges.
    jump: [Vec<u8>; 2],
    /// Jump threshold the cells were marked with \[m\].
    jump_threshold: f64,
    /// Provenance.
    meta: TableMeta,
    /// What a lookup outside the axes does.
    policy: OutOfTablePolicy,
}

impl fmt::Debug for ContactTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (ny, nw) = self.shape();
        f.debug_struct("ContactTable")
            .field("shape", &(ny, nw))
            .field("y", &(self.y.first(), self.y.last()))
            .field("yaw", &(self.yaw.first(), self.yaw.last()))
            .field(
                "jump_cells",
                &[
                    self.jump_cell_count(Side::Right),
                    self.jump_cell_count(Side::Left),
                ],
            )
            .field("jump_threshold", &self.jump_threshold)
            .field("description", &self.meta.description)
            .field("created_by", &self.meta.created_by)
            .finish()
    }
}

impl ContactTable {
    /// A table from node records given in y-major order (node `(i, j)` at `i * yaw.len() + j`),
    /// marking jump cells with `jump_threshold` \[m\] by the data rules 1-2 of the
    /// [module docs](self) (rule 3 needs the solver: [`generate`](Self::generate)).
    ///
    /// Errors: an axis with too few points (`y` needs 2, `yaw` 1), not strictly increasing or
    /// not finite ([`TableError::BadAxis`]); a node count that is not `y.len() * yaw.len()`
    /// ([`TableError::Mismatch`]); a node with a NaN or infinite field, except a missing
    /// second point's gap, which must be +inf ([`TableError::Node`]); `jump_threshold` not
    /// finite and > 0.
    pub fn from_nodes(
        y: Vec<f64>,
        yaw: Vec<f64>,
        nodes: Vec<NodeRecord>,
        meta: TableMeta,
        jump_threshold: f64,
    ) -> Result<Self> {
        crate::error::ensure_positive("jump_threshold", jump_threshold)?;
        let y = Axis::new("y", y, 2)?;
        let yaw = Axis::new("yaw", yaw, 1)?;
        let n = y.len() * yaw.len();
        if nodes.len() != n {
            return Err(TableError::Mismatch(format!(
                "{} node records for a {} x {} grid (expected {})",
                nodes.len(),
                y.len(),
                yaw.len(),
                n
            ))
            .into());
        }
        for (idx, node) in nodes.iter().enumerate() {
            if let Err(e) = node.validate() {
                let (i, j) = (idx / yaw.len(), idx % yaw.len());
                return Err(TableError::Node {
                    y: y.values()[i],
                    yaw: yaw.values()[j],
                    source: Box::new(Error::Param(e)),
                }
                .into());
            }
        }
        let mut table = Self {
            y,
            yaw,
            nodes,
            jump: [Vec::new(), Vec::new()],
            jump_threshold,
            meta,
            policy: OutOfTablePolicy::default(),
        };
        for side in Side::BOTH {
            let e = table.data_jump_edges(side);
            table.jump[side.index()] = table.codes_from_edges(&e);
        }
        Ok(table)
    }

    /// Grid shape `(n_y, n_yaw)`.
    #[inline]
    pub fn shape(&self) -> (usize, usize) {
        (self.y.len(), self.yaw.len())
    }

    /// Number of cells along `(y, yaw)`: `(n_y - 1, max(n_yaw - 1, 1))`; a single-yaw table
    /// has one "cell" per `y` interval.
    #[inline]
    pub fn cell_shape(&self) -> (usize, usize) {
        (self.y.len() - 1, self.yaw.len().saturating_sub(1).max(1))
    }

    /// Lateral shift axis \[m\].
    #[inline]
    pub fn y(&self) -> &[f64] {
        self.y.values()
    }

    /// Yaw axis \[rad\].
    #[inline]
    pub fn yaw(&self) -> &[f64] {
        self.yaw.values()
    }

    /// Whether the `y` axis is uniform (O(1) cell index) rather than searched by bisection.
    pub fn y_is_uniform(&self) -> bool {
        self.y.is_uniform()
    }

    /// Whether the yaw axis is uniform (O(1) cell index) rather than searched by bisection.
    pub fn yaw_is_uniform(&self) -> bool {
        self.yaw.is_uniform()
    }

    /// All node records, y-major.
    #[inline]
    pub fn nodes(&self) -> &[NodeRecord] {
        &self.nodes
    }

    /// The record at node `(i, j)` = `(y[i], yaw[j])`. Panics if out of bounds.
    #[inline]
    pub fn node(&self, i: usize, j: usize) -> &NodeRecord {
        &self.nodes[i * self.yaw.len() + j]
    }

    /// Jump codes of one side, per cell, y-major over [`cell_shape`](Self::cell_shape):
    /// 0 for a smooth cell, else an OR of the `JUMP_EDGE_*` bits naming its jump edges.
    pub fn jump_codes(&self, side: Side) -> &[u8] {
        &self.jump[side.index()]
    }

    /// Whether cell `(i, j)` is a jump cell on `side`. Panics if out of bounds.
    pub fn is_jump_cell(&self, side: Side, i: usize, j: usize) -> bool {
        self.jump[side.index()][i * self.cell_shape().1 + j] != 0
    }

    /// Number of jump cells on `side`.
    pub fn jump_cell_count(&self, side: Side) -> usize {
        self.jump[side.index()].iter().filter(|&&c| c != 0).count()
    }

    /// Threshold on the primary `s_wheel` change across an edge used to mark jumps \[m\].
    pub fn jump_threshold(&self) -> f64 {
        self.jump_threshold
    }

    /// Provenance of the table.
    pub fn meta(&self) -> &TableMeta {
        &self.meta
    }

    /// What a lookup outside the axes does (default [`OutOfTablePolicy::Clamp`]).
    pub fn policy(&self) -> OutOfTablePolicy {
        self.policy
    }

    /// Sets what [`lookup`](Self::lookup) does outside the axes.
    pub fn set_policy(&mut self, policy: OutOfTablePolicy) {
        self.policy = policy;
    }

    /// The same table with another out-of-table policy.
    pub fn with_policy(mut self, policy: OutOfTablePolicy) -> Self {
        self.policy = policy;
        self
    }

    /// The rigid contact stored at node `(i, j)`, as the solver returned it (up to the side
    /// and penetration bookkeeping).
    pub fn node_contact(&self, i: usize, j: usize) -> RigidContact {
        self.node(i, j).to_rigid(self.y()[i], self.yaw()[j])
    }

    /// Values of one field over the grid, y-major, `width` components per node (innermost):
    /// `"z"`, `"roll"` (with `side` None), or per side a [`PointField`] name, its `_2`
    /// variant, `"second_gap"` or `"has_second"` (as 0/1).
    ///
    /// Errors: an unknown name, or a per-wheel field without a side ([`TableError::Mismatch`]
    /// naming the valid names).
    pub fn field_values(&self, name: &str, side: Option<Side>) -> Result<(Vec<f64>, usize)> {
        let n = self.nodes.len();
        match (name, side) {
            ("z", None) => return Ok((self.nodes.iter().map(|r| r.z).collect(), 1)),
            ("roll", None) => return Ok((self.nodes.iter().map(|r| r.roll).collect(), 1)),
            _ => {}
        }
        let bad = || {
            Error::from(TableError::Mismatch(format!(
                "no table field {name:?} for side {}; valid: \"z\", \"roll\" (no side), or per \
                 side one of {}, their \"_2\" variants, \"second_gap\", \"has_second\"",
                side.map_or("None", Side::name),
                PointField::ALL.map(PointField::name).join(", ")
            )))
        };
        let Some(side) = side else {
            return Err(bad());
        };
        let k = side.index();
        match name {
            "second_gap" => Ok((
                self.nodes.iter().map(|r| r.wheels[k].second_gap).collect(),
                1,
            )),
            "has_second" => Ok((
                self.nodes
                    .iter()
                    .map(|r| f64::from(u8::from(r.wheels[k].has_second)))
                    .collect(),
                1,
            )),
            _ => {
                let (f, second) = PointField::from_name(name).ok_or_else(bad)?;
                let mut out = Vec::with_capacity(n * f.width());
                for r in &self.nodes {
                    let w = &r.wheels[k];
                    out.extend_from_slice(if second { &w.second } else { &w.primary }.field(f));
                }
                Ok((out, f.width()))
            }
        }
    }

    /// The edges of one side that satisfy `rule(a, b)` for their end records.
    fn edges_where(
        &self,
        side: Side,
        rule: impl Fn(&WheelRecord, &WheelRecord) -> bool,
    ) -> JumpEdges {
        let k = side.index();
        let (ny, nw) = self.shape();
        let wheel = |i: usize, j: usize| &self.nodes[i * nw + j].wheels[k];
        let mut e = JumpEdges::empty(ny, nw);
        for i in 0..ny - 1 {
            for j in 0..nw {
                e.along_y[i * nw + j] = rule(wheel(i, j), wheel(i + 1, j));
            }
        }
        for i in 0..ny {
            for j in 0..nw.saturating_sub(1) {
                e.along_yaw[i * (nw - 1) + j] = rule(wheel(i, j), wheel(i, j + 1));
            }
        }
        e
    }

    /// Jump edges of `side` by the data rules (1 and 2 of the module docs).
    pub(crate) fn data_jump_edges(&self, side: Side) -> JumpEdges {
        let thr = self.jump_threshold;
        self.edges_where(side, |a, b| is_branch_switch(a, b, thr))
    }

    /// Edges of `side` whose primary `s_wheel` changes by more than the threshold: the only
    /// edges that may be jump edges.
    pub(crate) fn large_step_edges(&self, side: Side) -> JumpEdges {
        let thr = self.jump_threshold;
        self.edges_where(side, |a, b| {
            (a.primary.s_wheel() - b.primary.s_wheel()).abs() > thr
        })
    }

    /// Per-cell jump codes from the jump edges.
    pub(crate) fn codes_from_edges(&self, e: &JumpEdges) -> Vec<u8> {
        let (ny, nw) = self.shape();
        let (_, ncw) = self.cell_shape();
        let mut codes = vec![0u8; (ny - 1) * ncw];
        for i in 0..ny - 1 {
            for j in 0..ncw {
                let mut c = 0u8;
                if e.along_y[i * nw + j] {
                    c |= JUMP_EDGE_Y_AT_YAW0;
                }
                if nw > 1 {
                    if e.along_y[i * nw + j + 1] {
                        c |= JUMP_EDGE_Y_AT_YAW1;
                    }
                    if e.along_yaw[i * (nw - 1) + j] {
                        c |= JUMP_EDGE_YAW_AT_Y0;
                    }
                    if e.along_yaw[(i + 1) * (nw - 1) + j] {
                        c |= JUMP_EDGE_YAW_AT_Y1;
                    }
                }
                codes[i * ncw + j] = c;
            }
        }
        codes
    }

    /// The jump edges that per-cell `codes` describe; an error naming the cell when a code has
    /// bits that do not exist, or two cells disagree about the edge they share.
    #[cfg_attr(not(feature = "hdf5"), allow(dead_code))] // used by the HDF5 reader
    pub(crate) fn edges_from_codes(&self, codes: &[u8]) -> std::result::Result<JumpEdges, String> {
        let (ny, nw) = self.shape();
        let (ncy, ncw) = self.cell_shape();
        let allowed = if nw > 1 { 0x0f } else { JUMP_EDGE_Y_AT_YAW0 };
        let mut e = JumpEdges::empty(ny, nw);
        for i in 0..ncy {
            for j in 0..ncw {
                let c = codes[i * ncw + j];
                if c & !allowed != 0 {
                    return Err(format!("cell [{i}, {j}] holds the invalid code {c}"));
                }
                let set = |v: &mut bool, bit: u8| {
                    if c & bit != 0 {
                        *v = true;
                    }
                };
                set(&mut e.along_y[i * nw + j], JUMP_EDGE_Y_AT_YAW0);
                if nw > 1 {
                    set(&mut e.along_y[i * nw + j + 1], JUMP_EDGE_Y_AT_YAW1);
                    set(&mut e.along_yaw[i * (nw - 1) + j], JUMP_EDGE_YAW_AT_Y0);
                    set(
                        &mut e.along_yaw[(i + 1) * (nw - 1) + j],
                        JUMP_EDGE_YAW_AT_Y1,
                    );
                }
            }
        }
        // every cell must agree with the edges (a shared edge marked in both or neither)
        let back = self.codes_from_edges(&e);
        if let Some(c) = (0..codes.len()).find(|&c| back[c] != codes[c]) {
            return Err(format!(
                "cell [{}, {}] (code {}) disagrees with a neighbouring cell about a shared edge",
                c / ncw,
                c % ncw,
                codes[c]
            ));
        }
        Ok(e)
    }

    /// Marks `extra` edges of `side` as jump edges too (the solver-refined rule 3).
    pub(crate) fn add_jump_edges(&mut self, side: Side, extra: &JumpEdges) {
        let mut e = self.data_jump_edges(side);
        e.or(extra);
        self.jump[side.index()] = self.codes_from_edges(&e);
    }

    /// Replaces the jump codes of `side` (already checked by the caller).
    #[cfg_attr(not(feature = "hdf5"), allow(dead_code))] // used by the HDF5 reader
    pub(crate) fn set_jump_codes(&mut self, side: Side, codes: Vec<u8>) {
        self.jump[side.index()] = codes;
    }
}

/// `"between nodes [i, j] and [i+1, j]"` for edge `idx` along y (`along_y`) or along yaw.
#[cfg_attr(not(feature = "hdf5"), allow(dead_code))] // used by the HDF5 reader
pub(crate) fn edge_str(along_y: bool, idx: usize, nw: usize) -> String {
    if along_y {
        let (i, j) = (idx / nw, idx % nw);
        format!("between nodes [{i}, {j}] and [{}, {j}]", i + 1)
    } else {
        let m = nw - 1;
        let (i, j) = (idx / m, idx % m);
        format!("between nodes [{i}, {j}] and [{i}, {}]", j + 1)
    }
}

/// The jump edges of one side: `along_y[i * n_yaw + j]` for the edge `(i, j)`-`(i+1, j)`,
/// `along_yaw[i * (n_yaw - 1) + j]` for `(i, j)`-`(i, j+1)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct JumpEdges {
    pub(crate) along_y: Vec<bool>,
    pub(crate) along_yaw: Vec<bool>,
}

impl JumpEdges {
    pub(crate) fn empty(ny: usize, nw: usize) -> Self {
        Self {
            along_y: vec![false; (ny - 1) * nw],
            along_yaw: vec![false; ny * nw.saturating_sub(1)],
        }
    }

    pub(crate) fn or(&mut self, other: &JumpEdges) {
        for (a, b) in self.along_y.iter_mut().zip(&other.along_y) {
            *a |= *b;
        }
        for (a, b) in self.along_yaw.iter_mut().zip(&other.along_yaw) {
            *a |= *b;
        }
    }

    /// The first edge set here and not in `other`, as (along y?, flat index).
    #[cfg_attr(not(feature = "hdf5"), allow(dead_code))] // used by the HDF5 reader
    pub(crate) fn first_not_in(&self, other: &JumpEdges) -> Option<(bool, usize)> {
        let y = self
            .along_y
            .iter()
            .zip(&other.along_y)
            .position(|(a, b)| *a && !*b);
        if let Some(i) = y {
            return Some((true, i));
        }
        self.along_yaw
            .iter()
            .zip(&other.along_yaw)
            .position(|(a, b)| *a && !*b)
            .map(|i| (false, i))
    }
}

/// Whether the edge between two adjacent nodes (one wheel) is a contact-point jump: the
/// primary `s_wheel` changes by more than `threshold` and the primary at one end is nearer
/// to the other end's second-point candidate than to that end's primary.
pub fn is_branch_switch(a: &WheelRecord, b: &WheelRecord, threshold: f64) -> bool {
    let (sa, sb) = (a.primary.s_wheel(), b.primary.s_wheel());
    let d = (sa - sb).abs();
    if d <= threshold {
        return false;
    }
    (b.has_second && (sa - b.second.s_wheel()).abs() < d)
        || (a.has_second && (sb - a.second.s_wheel()).abs() < d)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(side: Side, s: f64, pen: f64) -> ContactPoint {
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

    #[test]
    fn branch_switch_needs_both_a_large_change_and_a_matching_second_point() {
        let mk = |s: f64, s2: Option<f64>| {
            WheelRecord::from_rigid(&RigidWheelContact {
                primary: point(Side::Left, s, 0.0),
                second: s2.map(|s2| point(Side::Left, s2, -1e-4)),
            })
        };
        // tread at A with flange candidate, flange at B with tread candidate: a switch
        let a = mk(0.000, Some(-0.030));
        let b = mk(-0.031, Some(0.0005));
        assert!(is_branch_switch(&a, &b, 1e-3));
        assert!(is_branch_switch(&b, &a, 1e-3));
        // the same change below the threshold is not a jump
        assert!(!is_branch_switch(&a, &b, 0.05));
        // a fast continuous motion (no second point anywhere) is not a jump
        assert!(!is_branch_switch(&mk(0.0, None), &mk(-0.01, None), 1e-3));
        // a second point that is far from the other primary is not evidence of a switch
        assert!(!is_branch_switch(
            &mk(0.0, Some(0.04)),
            &mk(-0.01, Some(0.05)),
            1e-3
        ));
    }
}
