//! The frozen model classes `Wheelset` and `Track`.

use std::sync::Arc;

use pyo3::prelude::*;
use wheelrail_core::geometry::{Track, Wheelset};

use crate::errors::PyWrError;
use crate::profile::{PyRailProfile, PyWheelProfile};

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
