//! Python classes and functions for wheelset/track geometry: `Wheelset`, `Track`,
//! `ContactGeometry`, `rigid_contact`, `online_contact`, `separation`, `geometry_curves`,
//! `equivalent_conicity` (thin wrappers over `wheelrail_core::{geometry, rigid, search,
//! analysis}`).
//!
//! **Geometry cache.** Pairing a wheelset with a track (`ContactGeometry::new`) finds the gauge
//! points and solves the rest position, so it is not redone on every call: the module-level
//! functions look the pair up in a small process-wide cache (the 16 most recently used pairs)
//! keyed by the identity of the two objects (`Wheelset` and `Track` are frozen, so an object
//! always describes the same model). The cache holds weak references to the two models: an
//! entry whose wheelset or track has been garbage-collected is dropped, so an id reused by
//! Python never returns a stale geometry. `ContactGeometry(wheelset, track)` gives the same
//! object explicitly; its methods are the module functions without the pair.

use std::sync::{Arc, Mutex, Weak};

use ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArray2, PyArrayLike1, PyUntypedArray};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use wheelrail_core::analysis::{
    ConicityParams, ContactJump, EquivalentConicity, GeometryCurves, equivalent_conicities,
};
use wheelrail_core::geometry::{ContactGeometry, Track, Wheelset, WheelsetPose};
use wheelrail_core::search::rigid::{RigidParams, RigidSolver};
use wheelrail_core::search::{
    ContactSearch, NodalParams, NodalSearch, SearchParams, WheelContacts,
};
use wheelrail_core::table::{model_description, model_json};
use wheelrail_core::units::Side;

use crate::contact::{PyContactPoint, PyRigidContact};
use crate::errors::PyWrError;
use crate::errors::{Count, Kind, MAX_SECTION_POINTS, check_pose, raise as wr_error};
use crate::profile::{PyRailProfile, PyWheelProfile};

/// "right" / "left" (OutOfRangeError otherwise).
pub(crate) fn parse_side(py: Python<'_>, side: &str) -> PyResult<Side> {
    match side {
        "right" => Ok(Side::Right),
        "left" => Ok(Side::Left),
        other => Err(wr_error(
            py,
            Kind::OutOfRange,
            format!("side = {other:?} is invalid: expected \"right\" or \"left\""),
        )),
    }
}

// ---------------------------------------------------------------------------------------------

/// A rigid wheelset: wheel profiles and nominal rolling radii (right, left) and the flange back
/// spacing. ``wheel`` and ``nominal_radius`` apply to both wheels unless ``left_wheel`` /
/// ``left_radius`` are given (then they are the right wheel's).
#[pyclass(name = "Wheelset", module = "wheelrail", frozen)]
pub struct PyWheelset(pub Arc<Wheelset>);

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyWheelset {
    #[new]
    #[pyo3(signature = (wheel, nominal_radius = 0.46, flange_back_spacing = 1.360, left_wheel = None, left_radius = None))]
    fn new(
        wheel: PyRef<'_, PyWheelProfile>,
        nominal_radius: f64,
        flange_back_spacing: f64,
        left_wheel: Option<PyRef<'_, PyWheelProfile>>,
        left_radius: Option<f64>,
    ) -> PyResult<Self> {
        let right = wheel.0.clone();
        let left = left_wheel.map_or_else(|| right.clone(), |w| w.0.clone());
        let ws = Wheelset::with_wheels(
            [right, left],
            [nominal_radius, left_radius.unwrap_or(nominal_radius)],
            flange_back_spacing,
        )
        .map_err(PyWrError::from)?;
        Ok(Self(Arc::new(ws)))
    }

    /// Right wheel profile (the ``wheel`` argument).
    #[getter]
    fn wheel(&self) -> PyWheelProfile {
        PyWheelProfile(self.0.wheels[0].clone())
    }

    /// Left wheel profile.
    #[getter]
    fn left_wheel(&self) -> PyWheelProfile {
        PyWheelProfile(self.0.wheels[1].clone())
    }

    /// Nominal rolling radius of the right wheel \[m\].
    #[getter]
    fn nominal_radius(&self) -> f64 {
        self.0.nominal_radius[0]
    }

    /// Nominal rolling radius of the left wheel \[m\].
    #[getter]
    fn left_radius(&self) -> f64 {
        self.0.nominal_radius[1]
    }

    /// Distance between the flange back faces \[m\].
    #[getter]
    fn flange_back_spacing(&self) -> f64 {
        self.0.flange_back_spacing
    }

    /// The wheelset as JSON (serde; profiles as their spline knots).
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&*self.0)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
    }

    fn __repr__(&self) -> String {
        let w = &self.0;
        format!(
            "Wheelset(wheel={:?}, nominal_radius={}, flange_back_spacing={}, left_wheel={:?}, \
             left_radius={})",
            w.wheels[0].name(),
            w.nominal_radius[0],
            w.flange_back_spacing,
            w.wheels[1].name(),
            w.nominal_radius[1]
        )
    }
}

/// A straight track: rail profiles (right, left), gauge between the gauge points
/// ``gauge_depth`` below the top of rail, and the rail cant as an inclination (tan of the
/// angle). ``rail`` applies to both sides unless ``left_rail`` is given.
#[pyclass(name = "Track", module = "wheelrail", frozen)]
pub struct PyTrack(pub Arc<Track>);

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyTrack {
    #[new]
    #[pyo3(signature = (rail, gauge = 1.435, cant = 0.025, left_rail = None, gauge_depth = 0.014))]
    fn new(
        rail: PyRef<'_, PyRailProfile>,
        gauge: f64,
        cant: f64,
        left_rail: Option<PyRef<'_, PyRailProfile>>,
        gauge_depth: f64,
    ) -> PyResult<Self> {
        let right = rail.0.clone();
        let left = left_rail.map_or_else(|| right.clone(), |r| r.0.clone());
        let tr = Track::with_rails([right, left], gauge, cant)
            .and_then(|t| t.with_gauge_depth(gauge_depth))
            .map_err(PyWrError::from)?;
        Ok(Self(Arc::new(tr)))
    }

    /// Right rail profile (the ``rail`` argument).
    #[getter]
    fn rail(&self) -> PyRailProfile {
        PyRailProfile(self.0.rails[0].clone())
    }

    /// Left rail profile.
    #[getter]
    fn left_rail(&self) -> PyRailProfile {
        PyRailProfile(self.0.rails[1].clone())
    }

    /// Track gauge \[m\].
    #[getter]
    fn gauge(&self) -> f64 {
        self.0.gauge
    }

    /// Rail cant (inclination toward the track centre, tan of the angle) [-].
    #[getter]
    fn cant(&self) -> f64 {
        self.0.cant
    }

    /// Depth of the gauge points below the top of rail \[m\].
    #[getter]
    fn gauge_depth(&self) -> f64 {
        self.0.gauge_depth
    }

    /// The track as JSON (serde; profiles as their spline knots).
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&*self.0)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
    }

    fn __repr__(&self) -> String {
        let t = &self.0;
        format!(
            "Track(rail={:?}, gauge={}, cant={}, left_rail={:?}, gauge_depth={})",
            t.rails[0].name(),
            t.gauge,
            t.cant,
            t.rails[1].name(),
            t.gauge_depth
        )
    }
}

// ---------------------------------------------------------------------------------------------

/// Largest number of lateral shifts of `geometry_curves` (and of amplitudes of
/// `equivalent_conicity`, and of the Δr samples it takes): one rigid solve each, about 7 s at
/// the limit on one core (0.7 ms per solve measured for S1002/UIC60), so that a call without
/// a cancellation hook stays short. EN 15302 curves need a few hundred (0.05 mm steps).
pub const MAX_CURVE_POINTS: usize = 10_000;

/// `OutOfRangeError` unless the length `n` of array `name` lies in [min, max].
fn check_count(name: &str, n: usize, min: usize, max: usize) -> PyResult<()> {
    Count::from(n)
        .check(&format!("len({name})"), min, max)
        .map(|_| ())
}

/// Two numpy arrays of the same length, e.g. (s, gap) or (Y, Z).
type Xy<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// Cache entry: weak references to the two models and the geometry built from them.
type Entry = (Weak<Wheelset>, Weak<Track>, Arc<ContactGeometry>);

static CACHE: Mutex<Vec<Entry>> = Mutex::new(Vec::new());
const CACHE_SIZE: usize = 16;

/// The geometry of (wheelset, track), from the cache or built (GIL released) and cached.
pub(crate) fn geometry_for(
    py: Python<'_>,
    wheelset: &PyWheelset,
    track: &PyTrack,
) -> PyResult<Arc<ContactGeometry>> {
    let (ws, tr) = (&wheelset.0, &track.0);
    {
        let mut cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
        cache.retain(|(w, t, _)| w.strong_count() > 0 && t.strong_count() > 0);
        if let Some(pos) = cache.iter().position(|(w, t, _)| {
            std::ptr::eq(w.as_ptr(), Arc::as_ptr(ws)) && std::ptr::eq(t.as_ptr(), Arc::as_ptr(tr))
        }) {
            let entry = cache.remove(pos);
            let g = entry.2.clone();
            cache.push(entry); // most recently used last
            return Ok(g);
        }
    }
    let (w, t) = ((**ws).clone(), (**tr).clone());
    let g = Arc::new(
        py.detach(|| ContactGeometry::new(w, t))
            .map_err(PyWrError::from)?,
    );
    let mut cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
    if cache.len() >= CACHE_SIZE {
        cache.remove(0);
    }
    cache.push((Arc::downgrade(ws), Arc::downgrade(tr), g.clone()));
    Ok(g)
}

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

fn pair(v: [f64; 2]) -> (f64, f64) {
    (v[0], v[1])
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyContactGeometry {
    #[new]
    fn new(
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
    fn online_contact(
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
    fn separation<'py>(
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
    fn geometry_curves(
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
        let g = &self.geom;
        let frame = g.frame(&pose(y, z, roll, yaw));
        let (lo, hi) = g.wheel(side).curve.range();
        let (mut ys, mut zs) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let mut hint = 0;
        for i in 0..n {
            let s = lo + (hi - lo) * i as f64 / (n - 1) as f64;
            let p = g.wheel_point(side, &frame, s, 0.0, &mut hint).position;
            ys.push(p.y);
            zs.push(p.z);
        }
        Ok((PyArray1::from_vec(py, ys), PyArray1::from_vec(py, zs)))
    }

    /// Rail cross-section of ``side`` (canted, placed) in track coordinates at x = 0:
    /// (Y, Z) \[m\], each of shape (n,), ``n`` in [2, 1e6].
    #[pyo3(signature = (side, n = Count::Small(600)), text_signature = "($self, side, n=600)")]
    fn rail_section<'py>(&self, py: Python<'py>, side: &str, n: Count) -> PyResult<Xy<'py>> {
        let side = parse_side(py, side)?;
        let n = n.check("n", 2, MAX_SECTION_POINTS)?;
        let g = &self.geom;
        let (lo, hi) = g.rail(side).curve.range();
        let (mut ys, mut zs) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let mut hint = 0;
        for i in 0..n {
            let s = lo + (hi - lo) * i as f64 / (n - 1) as f64;
            let (yy, zz) = g.rail_yz(side, 0.0, s, &mut hint);
            ys.push(yy);
            zs.push(zz);
        }
        Ok((PyArray1::from_vec(py, ys), PyArray1::from_vec(py, zs)))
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

/// Amplitudes from a float or an array-like; whether a float was given.
fn amplitudes(a: Option<&Bound<'_, PyAny>>) -> PyResult<(Vec<f64>, bool)> {
    match a {
        None => Ok((vec![0.003], true)),
        Some(a) if a.cast::<PyUntypedArray>().is_err() && a.extract::<f64>().is_ok() => {
            Ok((vec![a.extract::<f64>()?], true))
        }
        Some(a) => {
            let arr: PyArrayLike1<'_, f64, AllowTypeChange> = a.extract()?;
            Ok((arr.as_array().to_vec(), false))
        }
    }
}

fn conicity(
    py: Python<'_>,
    geom: &Arc<ContactGeometry>,
    amplitude: Option<&Bound<'_, PyAny>>,
    yaw: f64,
    details: bool,
    y_step: f64,
) -> PyResult<Py<PyAny>> {
    let (amps, scalar) = amplitudes(amplitude)?;
    check_count("amplitude", amps.len(), 1, MAX_CURVE_POINTS)?;
    let mut params = ConicityParams::default();
    params.y_step = y_step;
    // the Δr grid has 2 ceil((max amplitude + margin) / y_step) + 1 points (bad values are
    // left to the core's own checks)
    let a_max = amps.iter().copied().fold(0.0, f64::max);
    if y_step.is_finite() && y_step > 0.0 && a_max.is_finite() {
        let points = 2.0 * ((a_max.min(0.02) + params.margin) / y_step).ceil() + 1.0;
        if points > MAX_CURVE_POINTS as f64 {
            return Err(crate::errors::out_of_range(format!(
                "y_step = {y_step} with amplitudes up to {a_max} m needs {points} rigid \
                 solves; the limit is MAX_CURVE_POINTS = {MAX_CURVE_POINTS}: increase y_step"
            )));
        }
    }
    let res = py
        .detach(|| equivalent_conicities(geom, &amps, yaw, &params))
        .map_err(PyWrError::from)?;
    if details {
        let objs: Vec<PyEquivalentConicity> = res.into_iter().map(PyEquivalentConicity).collect();
        return if scalar {
            Ok(Py::new(py, objs[0])?.into_any())
        } else {
            Ok(PyList::new(py, objs)?.into_any().unbind())
        };
    }
    let t: Vec<f64> = res.iter().map(|c| c.tan_gamma_e).collect();
    if scalar {
        Ok(t[0].into_pyobject(py)?.into_any().unbind())
    } else {
        Ok(PyArray1::from_vec(py, t).into_any().unbind())
    }
}

// ---------------------------------------------------------------------------------------------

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

/// Equivalent conicity of one amplitude (EN 15302, Annex B method) with the kinematic
/// oscillation it comes from.
#[pyclass(name = "EquivalentConicity", module = "wheelrail", frozen)]
#[derive(Clone, Copy)]
pub struct PyEquivalentConicity(pub EquivalentConicity);

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyEquivalentConicity {
    /// Lateral amplitude \[m\].
    #[getter]
    fn amplitude(&self) -> f64 {
        self.0.amplitude
    }

    /// Equivalent conicity tan(gamma_e) [-].
    #[getter]
    fn tan_gamma_e(&self) -> f64 {
        self.0.tan_gamma_e
    }

    /// Wavelength of the kinematic oscillation \[m\].
    #[getter]
    fn wavelength(&self) -> f64 {
        self.0.wavelength
    }

    /// Turning points (y1, y2) of the oscillation \[m\], y2 - y1 = 2 amplitude.
    #[getter]
    fn turning_points(&self) -> (f64, f64) {
        pair(self.0.turning_points)
    }

    /// Distance between the contact points used for the wavelength \[m\].
    #[getter]
    fn contact_distance(&self) -> f64 {
        self.0.contact_distance
    }

    /// Nominal rolling radius used for the wavelength \[m\].
    #[getter]
    fn nominal_radius(&self) -> f64 {
        self.0.nominal_radius
    }

    fn __float__(&self) -> f64 {
        self.0.tan_gamma_e
    }

    fn __repr__(&self) -> String {
        let c = &self.0;
        format!(
            "EquivalentConicity(amplitude={}, tan_gamma_e={}, wavelength={}, \
             turning_points=({}, {}))",
            c.amplitude, c.tan_gamma_e, c.wavelength, c.turning_points[0], c.turning_points[1]
        )
    }
}

/// Rigid-contact geometry curves over a list of lateral shifts: numpy arrays, per-wheel ones
/// of shape (n, 2) with column 0 right, 1 left. Second-point fields are NaN where a wheel has
/// no second point (``has_second`` False; ``second_gap`` inf there).
#[pyclass(name = "GeometryCurves", module = "wheelrail", frozen)]
pub struct PyGeometryCurves {
    curves: GeometryCurves,
    geom: Arc<ContactGeometry>,
}

fn cols<'py>(py: Python<'py>, v: &[Vec<f64>; 2]) -> Bound<'py, PyArray2<f64>> {
    let n = v[0].len();
    let flat: Vec<f64> = (0..n).flat_map(|i| [v[0][i], v[1][i]]).collect();
    Array2::from_shape_vec((n, 2), flat)
        .expect("two columns of n values")
        .into_pyarray(py)
}

fn jump_dict<'py>(py: Python<'py>, j: &ContactJump) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("index", j.index)?;
    d.set_item("y", j.y)?;
    d.set_item("s_wheel_before", j.s_wheel_before)?;
    d.set_item("s_wheel_after", j.s_wheel_after)?;
    d.set_item("contact_angle_before", j.contact_angle_before)?;
    d.set_item("contact_angle_after", j.contact_angle_after)?;
    Ok(d)
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyGeometryCurves {
    /// Lateral shifts \[m\], (n,).
    #[getter]
    fn y<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.curves.y)
    }

    /// Yaw angle of the curves \[rad\].
    #[getter]
    fn yaw(&self) -> f64 {
        self.curves.yaw
    }

    /// Wheelset vertical position \[m\], (n,).
    #[getter]
    fn z<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.curves.z)
    }

    /// Wheelset roll angle \[rad\], (n,).
    #[getter]
    fn roll<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.curves.roll)
    }

    /// Rolling radius difference r_left - r_right \[m\], (n,).
    #[getter]
    fn delta_r<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.curves.delta_r)
    }

    /// Rolling radius \[m\], (n, 2).
    #[getter]
    fn rolling_radius<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        cols(py, &self.curves.rolling_radius)
    }

    /// Contact angle \[rad\], (n, 2).
    #[getter]
    fn contact_angle<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        cols(py, &self.curves.contact_angle)
    }

    /// Contact position on the wheel, lateral profile coordinate \[m\], (n, 2).
    #[getter]
    fn s_wheel<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        cols(py, &self.curves.s_wheel)
    }

    /// Contact position on the rail, lateral profile coordinate \[m\], (n, 2).
    #[getter]
    fn s_rail<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        cols(py, &self.curves.s_rail)
    }

    /// Track lateral coordinate Y of the contact point \[m\], (n, 2).
    #[getter]
    fn contact_y<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        cols(py, &self.curves.contact_y)
    }

    /// Track vertical coordinate Z of the contact point \[m\], (n, 2).
    #[getter]
    fn contact_z<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        cols(py, &self.curves.contact_z)
    }

    /// Whether the wheel has a second-point candidate, (n, 2) bool.
    #[getter]
    fn has_second<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<bool>> {
        let h = &self.curves.has_second;
        let n = h[0].len();
        let flat: Vec<bool> = (0..n).flat_map(|i| [h[0][i], h[1][i]]).collect();
        Array2::from_shape_vec((n, 2), flat)
            .expect("two columns of n values")
            .into_pyarray(py)
    }

    /// Gap at the second-point candidate \[m\] (inf where none), (n, 2).
    #[getter]
    fn second_gap<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        cols(py, &self.curves.second_gap)
    }

    /// Wheel lateral coordinate of the second point \[m\] (NaN where none), (n, 2).
    #[getter]
    fn s_wheel_2<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        cols(py, &self.curves.s_wheel_2)
    }

    /// Rail lateral coordinate of the second point \[m\] (NaN where none), (n, 2).
    #[getter]
    fn s_rail_2<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        cols(py, &self.curves.s_rail_2)
    }

    /// Contact angle of the second point \[rad\] (NaN where none), (n, 2).
    #[getter]
    fn contact_angle_2<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        cols(py, &self.curves.contact_angle_2)
    }

    /// Contact-point jumps on wheel ``side``, located by bisection with the rigid solver: a
    /// list of dicts with ``index`` (interval y[index]..y[index+1]), ``y`` \[m\],
    /// ``s_wheel_before``/``s_wheel_after`` \[m\], ``contact_angle_before``/``_after`` \[rad\].
    #[pyo3(signature = (side = "left"))]
    fn jumps<'py>(&self, py: Python<'py>, side: &str) -> PyResult<Bound<'py, PyList>> {
        let k = parse_side(py, side)?.index();
        let items = self.curves.jumps[k]
            .iter()
            .map(|j| jump_dict(py, j))
            .collect::<PyResult<Vec<_>>>()?;
        PyList::new(py, items)
    }

    /// Equivalent conicity from these curves' Δr (EN 15302, Annex B method) for
    /// ``amplitude`` \[m\]; the curves must span the oscillation and be finely sampled (0.05 to
    /// 0.1 mm). e is the contact-point distance at the shift nearest 0, r0 the mean nominal
    /// radius (they only scale the wavelength).
    fn equivalent_conicity(&self, amplitude: f64) -> PyResult<PyEquivalentConicity> {
        let c = &self.curves;
        let i0 = (0..c.len())
            .min_by(|&a, &b| c.y[a].abs().total_cmp(&c.y[b].abs()))
            .unwrap_or(0);
        let e = c.contact_y[1][i0] - c.contact_y[0][i0];
        let r = self.geom.wheelset.nominal_radius;
        let res = c
            .equivalent_conicity(amplitude, e, 0.5 * (r[0] + r[1]))
            .map_err(PyWrError::from)?;
        Ok(PyEquivalentConicity(res))
    }

    /// Every array above in a dict (keys as the attribute names).
    fn as_dict<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        let d = PyDict::new(py);
        for name in [
            "y",
            "z",
            "roll",
            "delta_r",
            "rolling_radius",
            "contact_angle",
            "s_wheel",
            "s_rail",
            "contact_y",
            "contact_z",
            "has_second",
            "second_gap",
            "s_wheel_2",
            "s_rail_2",
            "contact_angle_2",
        ] {
            d.set_item(name, slf.getattr(name)?)?;
        }
        Ok(d)
    }

    fn __len__(&self) -> usize {
        self.curves.len()
    }

    fn __repr__(&self) -> String {
        let c = &self.curves;
        format!(
            "GeometryCurves(n={}, y=[{}, {}] m, yaw={}, jumps: right {}, left {})",
            c.len(),
            c.y[0],
            c.y[c.len() - 1],
            c.yaw,
            c.jumps[0].len(),
            c.jumps[1].len()
        )
    }
}

// ---------------------------------------------------------------------------------------------

/// Rigid (non-conformal, Eq. 8) contact of ``wheelset`` on ``track`` at lateral shift ``y``
/// \[m\] (+ left) and ``yaw`` \[rad\]: z, roll and a ContactPoint per wheel with its second-point
/// candidate.
#[wheelrail_py_macros::guarded]
#[pyfunction]
#[pyo3(signature = (wheelset, track, y, yaw = 0.0))]
fn rigid_contact(
    py: Python<'_>,
    wheelset: PyRef<'_, PyWheelset>,
    track: PyRef<'_, PyTrack>,
    y: f64,
    yaw: f64,
) -> PyResult<PyRigidContact> {
    check_pose(y, 0.0, 0.0, yaw)?;
    let geom = geometry_for(py, &wheelset, &track)?;
    let rc = py
        .detach(|| -> wheelrail_core::Result<_> {
            let mut s = RigidSolver::new(geom, &RigidParams::default())?;
            Ok(s.solve(y, yaw)?)
        })
        .map_err(PyWrError::from)?;
    Ok(PyRigidContact::from_rigid(rc))
}

/// The geometry object of a pair (cached).
fn geometry_object(
    py: Python<'_>,
    wheelset: Bound<'_, PyWheelset>,
    track: Bound<'_, PyTrack>,
) -> PyResult<PyContactGeometry> {
    PyContactGeometry::new(py, wheelset, track)
}

/// On-line contact search (nodal detection of every separation minimum, each refined by the
/// Newton search of Eq. 5) at the pose (y, z, roll, yaw) [m, m, rad, rad]; z relative to the
/// rest position. Reports every point with penetration >= -``max_gap`` \[m\] per wheel, tread
/// first. ``node_spacing`` \[m\] is the wheel node spacing of the nodal detection. A Newton
/// failure on an overlapping candidate raises ConvergenceError. Poses outside |y|, |z| <=
/// 0.1 m, |roll|, |yaw| < 0.5 rad (or NaN/inf) raise OutOfRangeError.
#[wheelrail_py_macros::guarded]
#[pyfunction]
#[pyo3(signature = (wheelset, track, y, z = 0.0, roll = 0.0, yaw = 0.0, max_gap = 0.0, node_spacing = 5e-4))]
fn online_contact(
    py: Python<'_>,
    wheelset: Bound<'_, PyWheelset>,
    track: Bound<'_, PyTrack>,
    y: f64,
    z: f64,
    roll: f64,
    yaw: f64,
    max_gap: f64,
    node_spacing: f64,
) -> PyResult<PyOnlineContact> {
    geometry_object(py, wheelset, track)?.online_contact(py, y, z, roll, yaw, max_gap, node_spacing)
}

/// Nodal separation function across wheel ``side`` ("right" or "left") at the pose: returns
/// (s_nodes, gap), the wheel lateral profile coordinate of each node \[m\] and the yaw-corrected
/// vertical gap between that wheel circle and the rail \[m\] (+ gap, - overlap), both (n,);
/// +inf where no rail lies under the node.
#[wheelrail_py_macros::guarded]
#[pyfunction]
#[pyo3(signature = (wheelset, track, side = "left", y = 0.0, z = 0.0, roll = 0.0, yaw = 0.0, node_spacing = 5e-4))]
fn separation<'py>(
    py: Python<'py>,
    wheelset: Bound<'py, PyWheelset>,
    track: Bound<'py, PyTrack>,
    side: &str,
    y: f64,
    z: f64,
    roll: f64,
    yaw: f64,
    node_spacing: f64,
) -> PyResult<Xy<'py>> {
    geometry_object(py, wheelset, track)?.separation(py, side, y, z, roll, yaw, node_spacing)
}

/// Rigid-contact curves over the lateral shifts ``y`` \[m\] (strictly increasing, |y| < 0.1)
/// (at most 10000 of them) at ``yaw`` \[rad\]: a GeometryCurves object of numpy arrays (Δr, roll, z, rolling radii,
/// contact angles, contact positions on wheel and rail, second points) and the located
/// contact jumps.
#[wheelrail_py_macros::guarded]
#[pyfunction]
#[pyo3(signature = (wheelset, track, y, yaw = 0.0))]
fn geometry_curves(
    py: Python<'_>,
    wheelset: Bound<'_, PyWheelset>,
    track: Bound<'_, PyTrack>,
    y: PyArrayLike1<'_, f64, AllowTypeChange>,
    yaw: f64,
) -> PyResult<PyGeometryCurves> {
    geometry_object(py, wheelset, track)?.geometry_curves(py, y, yaw)
}

/// Equivalent conicity tan(gamma_e) by EN 15302 (Annex B: wavelength of the nonlinear
/// kinematic oscillation of amplitude ``amplitude`` \[m\], matched by Klingel's formula) from
/// Δr sampled by rigid solves every ``y_step`` \[m\] at ``yaw``. A float amplitude (default
/// 0.003) gives a float, an array gives an array; ``details=True`` gives EquivalentConicity
/// objects (wavelength, turning points) instead. Amplitudes must lie in (0, 0.02] m, and the
/// Δr grid (2 (max amplitude + 0.5 mm) / ``y_step`` points) within 10000 rigid solves.
#[wheelrail_py_macros::guarded]
#[pyfunction]
#[pyo3(signature = (wheelset, track, amplitude = None, yaw = 0.0, details = false, y_step = 5e-5))]
fn equivalent_conicity(
    py: Python<'_>,
    wheelset: PyRef<'_, PyWheelset>,
    track: PyRef<'_, PyTrack>,
    amplitude: Option<&Bound<'_, PyAny>>,
    yaw: f64,
    details: bool,
    y_step: f64,
) -> PyResult<Py<PyAny>> {
    let geom = geometry_for(py, &wheelset, &track)?;
    conicity(py, &geom, amplitude, yaw, details, y_step)
}

/// Adds the classes and functions to the module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyWheelset>()?;
    m.add_class::<PyTrack>()?;
    m.add_class::<PyContactGeometry>()?;
    m.add_class::<PyOnlineContact>()?;
    m.add_class::<PyGeometryCurves>()?;
    m.add_class::<PyEquivalentConicity>()?;
    m.add_function(wrap_pyfunction!(rigid_contact, m)?)?;
    m.add_function(wrap_pyfunction!(online_contact, m)?)?;
    m.add_function(wrap_pyfunction!(separation, m)?)?;
    m.add_function(wrap_pyfunction!(geometry_curves, m)?)?;
    m.add_function(wrap_pyfunction!(equivalent_conicity, m)?)?;
    Ok(())
}
