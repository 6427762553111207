//! `wheelrail.ParametricWheel` and `wheelrail.ParametricRail`: tangent-continuous profile
//! constructions whose `build()` makes the profile.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use wheelrail_core::profile::{ParametricRail, ParametricWheel};

use crate::errors::PyWrError;

use super::rail::PyRailProfile;
use super::shared::*;
use super::wheel::PyWheelProfile;

/// Parameters of a tangent-continuous wheel profile (conical tread, root arc, straight flank,
/// tip arc, back arc); lengths \[m\], angle \[rad\]. `build()` makes the WheelProfile.
#[pyclass(name = "ParametricWheel", module = "wheelrail", get_all, set_all)]
#[derive(Clone)]
pub struct PyParametricWheel {
    /// Tread conicity [-], e.g. 1/40.
    tread_slope: f64,
    /// Flange height \[m\].
    flange_height: f64,
    /// Flange angle \[rad\].
    flange_angle: f64,
    /// Flange root radius \[m\].
    root_radius: f64,
    /// Flange tip radius \[m\].
    tip_radius: f64,
    /// Flange thickness Sd \[m\].
    flange_thickness: f64,
    /// Flange back position \[m\] (< 0).
    flange_back: f64,
    /// Field-side end of the tread \[m\].
    field_width: f64,
    /// Inset of the spline start from the flange back \[m\].
    back_inset: f64,
}

impl From<&PyParametricWheel> for ParametricWheel {
    fn from(p: &PyParametricWheel) -> Self {
        ParametricWheel {
            tread_slope: p.tread_slope,
            flange_height: p.flange_height,
            flange_angle: p.flange_angle,
            root_radius: p.root_radius,
            tip_radius: p.tip_radius,
            flange_thickness: p.flange_thickness,
            flange_back: p.flange_back,
            field_width: p.field_width,
            back_inset: p.back_inset,
        }
    }
}

impl From<ParametricWheel> for PyParametricWheel {
    fn from(p: ParametricWheel) -> Self {
        PyParametricWheel {
            tread_slope: p.tread_slope,
            flange_height: p.flange_height,
            flange_angle: p.flange_angle,
            root_radius: p.root_radius,
            tip_radius: p.tip_radius,
            flange_thickness: p.flange_thickness,
            flange_back: p.flange_back,
            field_width: p.field_width,
            back_inset: p.back_inset,
        }
    }
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyParametricWheel {
    /// Defaults: tread 1:40, flange 28 mm at 65 deg, root R13, tip R12, Sd 32.5 mm, flange
    /// back at -70 mm, field side to +60 mm, spline from 0.5 mm inside the flange back.
    #[new]
    #[pyo3(signature = (
        *,
        tread_slope = ParametricWheel::default().tread_slope,
        flange_height = ParametricWheel::default().flange_height,
        flange_angle = ParametricWheel::default().flange_angle,
        root_radius = ParametricWheel::default().root_radius,
        tip_radius = ParametricWheel::default().tip_radius,
        flange_thickness = ParametricWheel::default().flange_thickness,
        flange_back = ParametricWheel::default().flange_back,
        field_width = ParametricWheel::default().field_width,
        back_inset = ParametricWheel::default().back_inset,
    ))]
    fn new(
        tread_slope: f64,
        flange_height: f64,
        flange_angle: f64,
        root_radius: f64,
        tip_radius: f64,
        flange_thickness: f64,
        flange_back: f64,
        field_width: f64,
        back_inset: f64,
    ) -> Self {
        Self {
            tread_slope,
            flange_height,
            flange_angle,
            root_radius,
            tip_radius,
            flange_thickness,
            flange_back,
            field_width,
            back_inset,
        }
    }

    /// The parameters of the 1067 mm gauge stand-in wheel (JP1067-WHEEL-STANDIN).
    #[staticmethod]
    fn jp1067() -> Self {
        ParametricWheel::jp1067_standin().into()
    }

    /// Builds the WheelProfile (ProfileError/OutOfRangeError on infeasible parameters).
    #[pyo3(signature = (name=None))]
    pub(super) fn build(&self, name: Option<&str>) -> PyResult<PyWheelProfile> {
        check_parameters(&[
            ("tread_slope", self.tread_slope),
            ("flange_height", self.flange_height),
            ("flange_angle", self.flange_angle),
            ("root_radius", self.root_radius),
            ("tip_radius", self.tip_radius),
            ("flange_thickness", self.flange_thickness),
            ("flange_back", self.flange_back),
            ("field_width", self.field_width),
            ("back_inset", self.back_inset),
        ])?;
        let p = ParametricWheel::from(self);
        let w = p
            .build_named(name.unwrap_or("parametric wheel"))
            .map_err(PyWrError::from)?;
        Ok(PyWheelProfile(w))
    }

    /// Radius of the flange back arc the construction derives \[m\].
    #[getter]
    fn back_radius(&self) -> PyResult<f64> {
        Ok(ParametricWheel::from(self)
            .back_radius()
            .map_err(PyWrError::from)?)
    }

    fn __repr__(&self) -> String {
        format!(
            "ParametricWheel(tread_slope={}, flange_height={}, flange_angle={} ({:.3} deg), \
             root_radius={}, tip_radius={}, flange_thickness={}, flange_back={}, \
             field_width={}, back_inset={})",
            self.tread_slope,
            self.flange_height,
            self.flange_angle,
            self.flange_angle.to_degrees(),
            self.root_radius,
            self.tip_radius,
            self.flange_thickness,
            self.flange_back,
            self.field_width,
            self.back_inset
        )
    }
}

/// Parameters of a rail head from three tangent arcs and a straight flank, symmetric; lengths
/// \[m\]. Give exactly one of `shoulder_width` and `flank_slope`. Defaults: UIC60.
#[pyclass(name = "ParametricRail", module = "wheelrail", get_all, set_all)]
#[derive(Clone)]
pub struct PyParametricRail {
    /// Crown radius \[m\].
    crown_radius: f64,
    /// Crown arc width \[m\].
    crown_width: f64,
    /// Shoulder radius \[m\].
    shoulder_radius: f64,
    /// Shoulder/corner transition width \[m\] or None.
    shoulder_width: Option<f64>,
    /// Gauge corner radius \[m\].
    corner_radius: f64,
    /// Head width at the corner/flank transition \[m\].
    head_width: f64,
    /// Flank inclination (lateral per depth) [-] or None.
    flank_slope: Option<f64>,
    /// Depth where the profile ends \[m\].
    flank_depth: f64,
}

impl From<&PyParametricRail> for ParametricRail {
    fn from(p: &PyParametricRail) -> Self {
        ParametricRail {
            crown_radius: p.crown_radius,
            crown_width: p.crown_width,
            shoulder_radius: p.shoulder_radius,
            shoulder_width: p.shoulder_width,
            corner_radius: p.corner_radius,
            head_width: p.head_width,
            flank_slope: p.flank_slope,
            flank_depth: p.flank_depth,
        }
    }
}

impl From<ParametricRail> for PyParametricRail {
    fn from(p: ParametricRail) -> Self {
        PyParametricRail {
            crown_radius: p.crown_radius,
            crown_width: p.crown_width,
            shoulder_radius: p.shoulder_radius,
            shoulder_width: p.shoulder_width,
            corner_radius: p.corner_radius,
            head_width: p.head_width,
            flank_slope: p.flank_slope,
            flank_depth: p.flank_depth,
        }
    }
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyParametricRail {
    /// Defaults: UIC60 (R300 over 20.456 mm, R80 to 52.053 mm, R13 to 72 mm, flank tangent,
    /// to 35 mm depth). To impose the flank inclination instead, pass shoulder_width=None and
    /// flank_slope=1/20.
    #[new]
    #[pyo3(signature = (
        *,
        crown_radius = ParametricRail::uic60().crown_radius,
        crown_width = ParametricRail::uic60().crown_width,
        shoulder_radius = ParametricRail::uic60().shoulder_radius,
        shoulder_width = ParametricRail::uic60().shoulder_width,
        corner_radius = ParametricRail::uic60().corner_radius,
        head_width = ParametricRail::uic60().head_width,
        flank_slope = ParametricRail::uic60().flank_slope,
        flank_depth = ParametricRail::uic60().flank_depth,
    ))]
    fn new(
        crown_radius: f64,
        crown_width: f64,
        shoulder_radius: f64,
        shoulder_width: Option<f64>,
        corner_radius: f64,
        head_width: f64,
        flank_slope: Option<f64>,
        flank_depth: f64,
    ) -> Self {
        Self {
            crown_radius,
            crown_width,
            shoulder_radius,
            shoulder_width,
            corner_radius,
            head_width,
            flank_slope,
            flank_depth,
        }
    }

    /// The UIC60 parameters.
    #[staticmethod]
    fn uic60() -> Self {
        ParametricRail::uic60().into()
    }

    /// The parameters of the 1067 mm gauge stand-in rail (JP1067-RAIL-STANDIN).
    #[staticmethod]
    fn jp1067() -> Self {
        ParametricRail::jp1067_standin().into()
    }

    /// Builds the RailProfile.
    #[pyo3(signature = (name=None))]
    pub(super) fn build(&self, name: Option<&str>) -> PyResult<PyRailProfile> {
        check_parameters(&[
            ("crown_radius", self.crown_radius),
            ("crown_width", self.crown_width),
            ("shoulder_radius", self.shoulder_radius),
            ("shoulder_width", self.shoulder_width.unwrap_or(0.0)),
            ("corner_radius", self.corner_radius),
            ("head_width", self.head_width),
            ("flank_slope", self.flank_slope.unwrap_or(0.0)),
            ("flank_depth", self.flank_depth),
        ])?;
        let r = ParametricRail::from(self)
            .build_named(name.unwrap_or("parametric rail"))
            .map_err(PyWrError::from)?;
        Ok(PyRailProfile(r))
    }

    /// Flank inclination the construction gives (lateral run per unit depth) [-].
    #[getter]
    fn derived_flank_slope(&self) -> PyResult<f64> {
        Ok(ParametricRail::from(self)
            .derived_flank_slope()
            .map_err(PyWrError::from)?)
    }

    /// Shoulder/corner transition width the construction gives \[m\].
    #[getter]
    fn derived_shoulder_width(&self) -> PyResult<f64> {
        Ok(ParametricRail::from(self)
            .derived_shoulder_width()
            .map_err(PyWrError::from)?)
    }

    fn __repr__(&self) -> String {
        let opt = |v: Option<f64>| v.map_or("None".to_string(), |x| x.to_string());
        format!(
            "ParametricRail(crown_radius={}, crown_width={}, shoulder_radius={}, \
             shoulder_width={}, corner_radius={}, head_width={}, flank_slope={}, flank_depth={})",
            self.crown_radius,
            self.crown_width,
            self.shoulder_radius,
            opt(self.shoulder_width),
            self.corner_radius,
            self.head_width,
            opt(self.flank_slope),
            self.flank_depth
        )
    }
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyRailProfile {
    /// A parametric rail: `RailProfile.parametric(**kw)` is `ParametricRail(**kw).build()`.
    #[staticmethod]
    #[pyo3(signature = (**kwargs))]
    fn parametric(py: Python<'_>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let p = py
            .get_type::<PyParametricRail>()
            .call((), kwargs)?
            .cast_into::<PyParametricRail>()?;
        p.borrow().build(None)
    }
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyWheelProfile {
    /// A parametric wheel: `WheelProfile.parametric(**kw)` is `ParametricWheel(**kw).build()`.
    #[staticmethod]
    #[pyo3(signature = (**kwargs))]
    fn parametric(py: Python<'_>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let p = py
            .get_type::<PyParametricWheel>()
            .call((), kwargs)?
            .cast_into::<PyParametricWheel>()?;
        p.borrow().build(None)
    }
}
