//! `ContactGeometry` (a wheelset paired with a track, with the searches as methods) and
//! `OnlineContact`, the result of its on-line search.

use std::sync::Arc;

use numpy::{AllowTypeChange, PyArray1, PyArrayLike1};
use pyo3::prelude::*;
use wheelrail_core::analysis::GeometryCurves;
use wheelrail_core::geometry::{ContactGeometry, WheelsetPose};
use wheelrail_core::search::rigid::{RigidParams, RigidSolver};
use wheelrail_core::search::{
    ContactSearch, NodalParams, NodalSearch, SearchParams, WheelContacts,
};
use wheelrail_core::table::{model_description, model_json};
use wheelrail_core::units::Side;

use super::analysis::{PyGeometryCurves, conicity};
use super::models::{PyTrack, PyWheelset};
use super::shared::{MAX_CURVE_POINTS, Xy, check_count, geometry_for, pair, parse_side};
use crate::contact::{PyContactPoint, PyRigidContact};
use crate::errors::PyWrError;
use crate::errors::{Count, check_pose};
use wheelrail_core::geometry::MAX_SECTION_POINTS;

/// A wheelset paired with a track: gauge points found, rails placed, rest position solved.
/// Built once per (wheelset, track) pair and reused (see the module docs of
/// ``wheelrail.rigid_contact``); its methods are the module functions without the pair.
#[pyclass(name = "ContactGeometry", module = "wheelrail", frozen)]
pub struct PyContactGeometry {
    /// The geometry.
    pub geom: Arc<ContactGeometry>,
    wheelset: Py<PyWheelset>,
    track: Py<PyTrack>,
}

fn pose(y: f64, z: f64, roll: f64, yaw: f64) -> WheelsetPose {
    WheelsetPose {
        x: 0.0,
        y,
        z,
        roll,
        yaw,
    }
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyContactGeometry {
    #[new]
    pub(super) fn new(
        py: Python<'_>,
        wheelset: Bound<'_, PyWheelset>,
        track: Bound<'_, PyTrack>,
    ) -> PyResult<Self> {
        let geom = geometry_for(py, wheelset.get(), track.get())?;
        Ok(Self {
            geom,
            wheelset: wheelset.unbind(),
            track: track.unbind(),
        })
    }

    /// The wheelset.
    #[getter]
    fn wheelset(&self, py: Python<'_>) -> Py<PyWheelset> {
        self.wheelset.clone_ref(py)
    }

    /// The track.
    #[getter]
    fn track(&self, py: Python<'_>) -> Py<PyTrack> {
        self.track.clone_ref(py)
    }

    /// Height of the wheelset centre above the rail profile origins in the centred rest
    /// position \[m\] (z = 0 there), e.g. 0.46.
    #[getter]
    fn rest_height(&self) -> f64 {
        self.geom.rest_height
    }

    /// Lateral distance of each rail profile origin (rail axis) from the track centreline
    /// \[m\], (right, left).
    #[getter]
    fn rail_offset(&self) -> (f64, f64) {
        pair(self.geom.rail_offset)
    }

    /// Lateral distance of each wheel's taping line from the wheelset centre \[m\],
    /// (right, left), e.g. 0.75 for S1002 at 1360 mm.
    #[getter]
    fn wheel_offset(&self) -> (f64, f64) {
        pair(self.geom.wheel_offset)
    }

    /// Height of the top of each canted rail above its profile origin \[m\], (right, left).
    #[getter]
    fn rail_top(&self) -> (f64, f64) {
        pair(self.geom.rail_top)
    }

    /// ``{"wheelset": ..., "track": ...}`` as JSON: the string a contact table built from
    /// this geometry stores as its ``model_json``.
    #[getter]
    fn model_json(&self) -> String {
        model_json(&self.geom)
    }

    /// One-line summary of the model.
    #[getter]
    fn description(&self) -> String {
        model_description(&self.geom)
    }

    /// Rigid (Eq. 8) contact at lateral shift ``y`` \[m\] and yaw \[rad\].
    #[pyo3(signature = (y, yaw = 0.0))]
    fn rigid_contact(&self, py: Python<'_>, y: f64, yaw: f64) -> PyResult<PyRigidContact> {
        check_pose(y, 0.0, 0.0, yaw)?;
        let g = self.geom.clone();
        let rc = py
            .detach(|| -> wheelrail_core::Result<_> {
                let mut s = RigidSolver::new(g, &RigidParams::default())?;
                Ok(s.solve(y, yaw)?)
            })
            .map_err(PyWrError::from)?;
        Ok(PyRigidContact::from_rigid(rc))
    }

    /// On-line contact search at a pose (see ``wheelrail.online_contact``).
    #[pyo3(signature = (y, z = 0.0, roll = 0.0, yaw = 0.0, max_gap = 0.0, node_spacing = 5e-4))]
    pub(super) fn online_contact(
        &self,
        py: Python<'_>,
        y: f64,
        z: f64,
        roll: f64,
        yaw: f64,
        max_gap: f64,
        node_spacing: f64,
    ) -> PyResult<PyOnlineContact> {
        check_pose(y, z, roll, yaw)?;
        let g = self.geom.clone();
        let points = py
            .detach(|| -> wheelrail_core::Result<[WheelContacts; 2]> {
                let params = SearchParams::default()
                    .with_max_gap(max_gap)
                    .with_node_spacing(node_spacing);
                let mut search = ContactSearch::new(g, &params)?;
                let frame = search.frame(&pose(y, z, roll, yaw));
                let mut out = [WheelContacts::new(), WheelContacts::new()];
                for side in Side::BOTH {
                    search.wheel_contacts(side, &frame, &mut out[side.index()])?;
                }
                Ok(out)
            })
            .map_err(PyWrError::from)?;
        Ok(PyOnlineContact {
            pose: [y, z, roll, yaw],
            points,
        })
    }

    /// Nodal separation across wheel ``side`` (see ``wheelrail.separation``).
    #[pyo3(signature = (side = "left", y = 0.0, z = 0.0, roll = 0.0, yaw = 0.0, node_spacing = 5e-4))]
    pub(super) fn separation<'py>(
        &self,
        py: Python<'py>,
        side: &str,
        y: f64,
        z: f64,
        roll: f64,
        yaw: f64,
        node_spacing: f64,
    ) -> PyResult<Xy<'py>> {
        let side = parse_side(py, side)?;
        check_pose(y, z, roll, yaw)?;
        let g = &self.geom;
        let (s, gap) = py
            .detach(|| -> wheelrail_core::Result<(Vec<f64>, Vec<f64>)> {
                let mut p = NodalParams::default();
                p.node_spacing = node_spacing;
                let mut nodal = NodalSearch::new(g, &p)?;
                let frame = g.frame(&pose(y, z, roll, yaw));
                let gap = nodal.separation(g, side, &frame).to_vec();
                Ok((nodal.nodes(side).to_vec(), gap))
            })
            .map_err(PyWrError::from)?;
        Ok((PyArray1::from_vec(py, s), PyArray1::from_vec(py, gap)))
    }

    /// Rigid-contact curves over the lateral shifts ``y`` (see ``wheelrail.geometry_curves``).
    #[pyo3(signature = (y, yaw = 0.0))]
    pub(super) fn geometry_curves(
        &self,
        py: Python<'_>,
        y: PyArrayLike1<'_, f64, AllowTypeChange>,
        yaw: f64,
    ) -> PyResult<PyGeometryCurves> {
        let y = y.as_array().to_vec();
        check_count("y", y.len(), 1, MAX_CURVE_POINTS)?;
        for &v in &y {
            check_pose(v, 0.0, 0.0, yaw)?;
        }
        let g = self.geom.clone();
        let curves = py
            .detach(|| -> wheelrail_core::Result<GeometryCurves> {
                let mut s = RigidSolver::new(g, &RigidParams::default())?;
                GeometryCurves::compute(&mut s, &y, yaw)
            })
            .map_err(PyWrError::from)?;
        Ok(PyGeometryCurves {
            curves,
            geom: self.geom.clone(),
        })
    }

    /// Equivalent conicity (see ``wheelrail.equivalent_conicity``).
    #[pyo3(signature = (amplitude = None, yaw = 0.0, details = false, y_step = 5e-5))]
    fn equivalent_conicity(
        &self,
        py: Python<'_>,
        amplitude: Option<&Bound<'_, PyAny>>,
        yaw: f64,
        details: bool,
        y_step: f64,
    ) -> PyResult<Py<PyAny>> {
        conicity(py, &self.geom, amplitude, yaw, details, y_step)
    }

    /// Wheel cross-section through the axle (circumferential angle 0, the lowest point of
    /// each wheel circle at zero roll) at a pose, in track coordinates: (Y, Z) \[m\], each of
    /// shape (n,), over the whole wheel profile of ``side``. ``n`` in [2, 1e6]; the pose
    /// within |y|, |z| <= 0.1 m, |roll|, |yaw| < 0.5 rad (OutOfRangeError otherwise).
    #[pyo3(signature = (side, y = 0.0, z = 0.0, roll = 0.0, yaw = 0.0, n = Count::Small(600)),
           text_signature = "($self, side, y=0.0, z=0.0, roll=0.0, yaw=0.0, n=600)")]
    fn wheel_section<'py>(
        &self,
        py: Python<'py>,
        side: &str,
        y: f64,
        z: f64,
        roll: f64,
        yaw: f64,
        n: Count,
    ) -> PyResult<Xy<'py>> {
        let side = parse_side(py, side)?;
        let n = n.check("n", 2, MAX_SECTION_POINTS)?;
        check_pose(y, z, roll, yaw)?;
        let sec = self
            .geom
            .wheel_section(side, &pose(y, z, roll, yaw), n)
            .map_err(PyWrError::from)?;
        Ok((PyArray1::from_vec(py, sec.y), PyArray1::from_vec(py, sec.z)))
    }

    /// Rail cross-section of ``side`` (canted, placed) in track coordinates at x = 0:
    /// (Y, Z) \[m\], each of shape (n,), ``n`` in [2, 1e6].
    #[pyo3(signature = (side, n = Count::Small(600)), text_signature = "($self, side, n=600)")]
    fn rail_section<'py>(&self, py: Python<'py>, side: &str, n: Count) -> PyResult<Xy<'py>> {
        let side = parse_side(py, side)?;
        let n = n.check("n", 2, MAX_SECTION_POINTS)?;
        let sec = self
            .geom
            .rail_section(side, 0.0, n)
            .map_err(PyWrError::from)?;
        Ok((PyArray1::from_vec(py, sec.y), PyArray1::from_vec(py, sec.z)))
    }

    fn __repr__(&self) -> String {
        format!(
            "ContactGeometry({}, rest_height={}, rail_offset=({}, {}), wheel_offset=({}, {}))",
            model_description(&self.geom),
            self.geom.rest_height,
            self.geom.rail_offset[0],
            self.geom.rail_offset[1],
            self.geom.wheel_offset[0],
            self.geom.wheel_offset[1]
        )
    }
}

/// Result of an on-line contact search at one pose: per wheel a list of ContactPoint (tread
/// first, i.e. ascending contact angle), each with its penetration (Eq. 6, + overlap, - gap);
/// an empty list means no contact (no point within ``max_gap``).
#[pyclass(name = "OnlineContact", module = "wheelrail", frozen)]
pub struct PyOnlineContact {
    pose: [f64; 4],
    points: [WheelContacts; 2],
}

impl PyOnlineContact {
    fn list(&self, k: usize) -> Vec<PyContactPoint> {
        self.points[k]
            .iter()
            .map(|p| PyContactPoint::new(*p))
            .collect()
    }
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyOnlineContact {
    /// Contact points of the right wheel (tread first).
    #[getter]
    fn right(&self) -> Vec<PyContactPoint> {
        self.list(0)
    }

    /// Contact points of the left wheel (tread first).
    #[getter]
    fn left(&self) -> Vec<PyContactPoint> {
        self.list(1)
    }

    /// Number of points per wheel, (right, left).
    #[getter]
    fn n_contacts(&self) -> (usize, usize) {
        (self.points[0].len(), self.points[1].len())
    }

    /// Lateral shift \[m\].
    #[getter]
    fn y(&self) -> f64 {
        self.pose[0]
    }

    /// Vertical position \[m\] relative to the rest position.
    #[getter]
    fn z(&self) -> f64 {
        self.pose[1]
    }

    /// Roll angle \[rad\].
    #[getter]
    fn roll(&self) -> f64 {
        self.pose[2]
    }

    /// Yaw angle \[rad\].
    #[getter]
    fn yaw(&self) -> f64 {
        self.pose[3]
    }

    fn __repr__(&self) -> String {
        let fmt = |k: usize| {
            let v: Vec<String> = self.points[k]
                .iter()
                .map(|p| {
                    format!(
                        "(s_wheel={:.6}, penetration={:.3e})",
                        p.s_wheel, p.penetration
                    )
                })
                .collect();
            format!("[{}]", v.join(", "))
        };
        format!(
            "OnlineContact(y={}, z={}, roll={}, yaw={}, right={}, left={})",
            self.pose[0],
            self.pose[1],
            self.pose[2],
            self.pose[3],
            fmt(0),
            fmt(1)
        )
    }
}
