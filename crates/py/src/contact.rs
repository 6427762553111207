//! Python classes for contact results: `wheelrail.ContactPoint` and `wheelrail.RigidContact`.
//!
//! Thin, frozen snapshots of the core types: every getter returns a new Python value (a
//! float, a numpy array of shape (3,), a tuple). Missing second points are `None`, never NaN,
//! except `second_gap`, which is `inf` when there is no second point.

use numpy::PyArray1;
use pyo3::prelude::*;
use wheelrail_core::{ContactPoint, RigidContact, RigidWheelContact, TableLookup};

/// One contact point between a wheel and its rail (SI units, track frame), with the
/// wheel's second-point candidate when the point comes from a rigid solve or a table.
#[pyclass(name = "ContactPoint", module = "wheelrail", frozen)]
#[derive(Clone, Debug)]
pub struct PyContactPoint {
    /// The point.
    pub point: ContactPoint,
    /// The second-point candidate on the same wheel (rigid/table results only).
    pub second: Option<ContactPoint>,
}

impl PyContactPoint {
    /// A point with no second-point candidate (e.g. one point of an on-line search).
    pub fn new(point: ContactPoint) -> Self {
        Self {
            point,
            second: None,
        }
    }

    /// `repr()` of the point.
    fn repr(&self) -> String {
        let p = &self.point;
        let second = match self.second {
            Some(s) => format!(", second_gap={}, s_wheel_2={}", -s.penetration, s.s_wheel),
            None => String::new(),
        };
        format!(
            "ContactPoint(side='{}', s_wheel={}, s_rail={}, contact_angle={}, \
             rolling_radius={}, penetration={}{second})",
            p.side.name(),
            p.s_wheel,
            p.s_rail,
            p.contact_angle,
            p.rolling_radius,
            p.penetration
        )
    }

    /// The primary point of a rigid wheel contact, carrying its second point.
    pub fn from_wheel(w: &RigidWheelContact) -> Self {
        Self {
            point: w.primary,
            second: w.second,
        }
    }
}

fn vec3<'py>(py: Python<'py>, v: &[f64; 3]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyContactPoint {
    /// Wheel lateral profile coordinate s_w \[m\], + toward the field side.
    #[getter]
    fn s_wheel(&self) -> f64 {
        self.point.s_wheel
    }

    /// Wheel circumferential angle \[rad\] from the point below the axle, + toward +X.
    #[getter]
    fn angle_wheel(&self) -> f64 {
        self.point.angle_wheel
    }

    /// Rail lateral profile coordinate s_r \[m\], + toward the field side.
    #[getter]
    fn s_rail(&self) -> f64 {
        self.point.s_rail
    }

    /// Alias of `x_rail` \[m\].
    #[getter]
    fn x(&self) -> f64 {
        self.point.x_rail
    }

    /// Rail longitudinal coordinate (track X) of the contact point \[m\].
    #[getter]
    fn x_rail(&self) -> f64 {
        self.point.x_rail
    }

    /// Contact point on the rail, track frame (X, Y, Z) \[m\], shape (3,).
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3(py, &self.point.position)
    }

    /// Unit contact normal from the rail into the wheel, track frame, shape (3,).
    #[getter]
    fn normal<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3(py, &self.point.normal)
    }

    /// Rolling radius \[m\], e.g. 0.46.
    #[getter]
    fn rolling_radius(&self) -> f64 {
        self.point.rolling_radius
    }

    /// Contact angle \[rad\] from the vertical, + leaning toward the track centre.
    #[getter]
    fn contact_angle(&self) -> f64 {
        self.point.contact_angle
    }

    /// Lateral curvature of the wheel profile [1/m], + convex toward the rail.
    #[getter]
    fn curvature_wheel(&self) -> f64 {
        self.point.curvature_wheel
    }

    /// Lateral curvature of the rail profile [1/m], + convex toward the wheel.
    #[getter]
    fn curvature_rail(&self) -> f64 {
        self.point.curvature_rail
    }

    /// (curvature_wheel, curvature_rail) [1/m].
    #[getter]
    fn curvatures(&self) -> (f64, f64) {
        (self.point.curvature_wheel, self.point.curvature_rail)
    }

    /// Penetration \[m\]: + overlap, - gap (0 for a rigid or table point).
    #[getter]
    fn penetration(&self) -> f64 {
        self.point.penetration
    }

    /// "right" or "left".
    #[getter]
    fn side(&self) -> &'static str {
        self.point.side.name()
    }

    /// Gap at the second-point candidate \[m\]; inf when there is none.
    #[getter]
    fn second_gap(&self) -> f64 {
        self.second.map_or(f64::INFINITY, |p| -p.penetration)
    }

    /// Wheel lateral coordinate of the second point \[m\], or None.
    #[getter]
    fn s_wheel_2(&self) -> Option<f64> {
        self.second.map(|p| p.s_wheel)
    }

    /// Rail lateral coordinate of the second point \[m\], or None.
    #[getter]
    fn s_rail_2(&self) -> Option<f64> {
        self.second.map(|p| p.s_rail)
    }

    /// Contact angle of the second point \[rad\], or None.
    #[getter]
    fn contact_angle_2(&self) -> Option<f64> {
        self.second.map(|p| p.contact_angle)
    }

    /// The second-point candidate as a ContactPoint (penetration = -gap), or None.
    #[getter]
    fn second(&self) -> Option<PyContactPoint> {
        self.second.map(PyContactPoint::new)
    }

    fn __repr__(&self) -> String {
        self.repr()
    }
}

/// Rigid (non-conformal, Eq. 8) contact of a wheelset at (y, yaw): its z and roll and one
/// ContactPoint per wheel. From a table lookup it also says whether each side fell in a
/// jump cell and whether the query was clamped to the table edge.
#[pyclass(name = "RigidContact", module = "wheelrail", frozen)]
#[derive(Clone, Debug)]
pub struct PyRigidContact {
    /// The contact.
    pub contact: RigidContact,
    /// Per side (right, left), from a table lookup: the query fell in a jump cell.
    pub jump: Option<[bool; 2]>,
    /// From a table lookup: the query was clamped to the table edge.
    pub clamped: Option<bool>,
}

impl PyRigidContact {
    /// The contact point of side index `k` (0 right, 1 left).
    fn side(&self, k: usize) -> PyContactPoint {
        PyContactPoint::from_wheel(&self.contact.wheels[k])
    }

    /// A solver result (no table flags).
    pub fn from_rigid(contact: RigidContact) -> Self {
        Self {
            contact,
            jump: None,
            clamped: None,
        }
    }

    /// A table lookup result, with its flags.
    pub fn from_lookup(r: &TableLookup) -> Self {
        Self {
            contact: r.contact,
            jump: Some(r.jump),
            clamped: Some(r.clamped),
        }
    }
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyRigidContact {
    /// Wheelset lateral shift \[m\] (+ left); for a clamped lookup, the clamped value.
    #[getter]
    fn y(&self) -> f64 {
        self.contact.y
    }

    /// Wheelset yaw angle \[rad\]; for a clamped lookup, the clamped value.
    #[getter]
    fn yaw(&self) -> f64 {
        self.contact.yaw
    }

    /// Wheelset vertical position \[m\] (+ up, 0 in the centred rest position).
    #[getter]
    fn z(&self) -> f64 {
        self.contact.z
    }

    /// Wheelset roll angle \[rad\] (+ lifts the left wheel).
    #[getter]
    fn roll(&self) -> f64 {
        self.contact.roll
    }

    /// Contact point of the right wheel (side index 0).
    #[getter]
    fn right(&self) -> PyContactPoint {
        self.side(0)
    }

    /// Contact point of the left wheel (side index 1).
    #[getter]
    fn left(&self) -> PyContactPoint {
        self.side(1)
    }

    /// (right, left) contact points.
    #[getter]
    fn wheels(&self) -> (PyContactPoint, PyContactPoint) {
        (self.side(0), self.side(1))
    }

    /// Table lookups: (right, left) True where the query fell in a jump cell on that side
    /// (the point was taken from one branch); None for a solver result.
    #[getter]
    fn jump(&self) -> Option<(bool, bool)> {
        self.jump.map(|j| (j[0], j[1]))
    }

    /// Table lookups: True when the query was outside the table and clamped to its edge;
    /// None for a solver result.
    #[getter]
    fn clamped(&self) -> Option<bool> {
        self.clamped
    }

    fn __repr__(&self) -> String {
        let c = &self.contact;
        let flags = match (self.jump, self.clamped) {
            (Some(j), Some(cl)) => format!(
                ", jump=({}, {}), clamped={}",
                py_bool(j[0]),
                py_bool(j[1]),
                py_bool(cl)
            ),
            _ => String::new(),
        };
        format!(
            "RigidContact(y={}, yaw={}, z={}, roll={}, right={}, left={}{flags})",
            c.y,
            c.yaw,
            c.z,
            c.roll,
            self.side(0).repr(),
            self.side(1).repr()
        )
    }
}

fn py_bool(b: bool) -> &'static str {
    if b { "True" } else { "False" }
}

/// Adds the classes to the module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyContactPoint>()?;
    m.add_class::<PyRigidContact>()?;
    Ok(())
}
