//! Python classes for profiles: `WheelProfile`, `RailProfile`, `ParametricWheel`,
//! `ParametricRail` (thin wrappers over `wheelrail_core::profile`).
//!
//! Evaluation is vectorised: a float in gives a float out; an array (or sequence) in gives a
//! numpy array of the same shape out. Every length is SI (m); only `from_file(units=...)` and
//! `to_csv(units=...)` take millimetres, and only when told.

use std::path::PathBuf;

use ndarray::ArrayD;
use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArrayLike1, PyArrayLikeDyn, PyUntypedArray};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use wheelrail_core::LengthUnit;
use wheelrail_core::profile::io::{self, ProfileFormat, ProfileKind, ProfilePoints};
use wheelrail_core::profile::smoothing::{smoothing_spline, smoothing_spline_rms};
use wheelrail_core::profile::{
    CubicSpline, ParametricRail, ParametricWheel, ProfileCurve, RailProfile, SplinePoint,
    WheelProfile, builtin,
};

use crate::errors::PyWrError;
use crate::errors::{Kind, raise as wr_error};

/// Registers the profile classes in the extension module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyWheelProfile>()?;
    m.add_class::<PyRailProfile>()?;
    m.add_class::<PyParametricWheel>()?;
    m.add_class::<PyParametricRail>()?;
    Ok(())
}

fn parse_unit(_py: Python<'_>, units: &str) -> PyResult<LengthUnit> {
    crate::convert::parse(units)
}

fn parse_format(_py: Python<'_>, format: &str) -> PyResult<ProfileFormat> {
    crate::convert::parse(format)
}

/// Value/slope/second derivative of `curve` at `s` (float or array-like), vectorised.
fn eval_map(
    py: Python<'_>,
    curve: &ProfileCurve,
    s: &Bound<'_, PyAny>,
    pick: fn(&SplinePoint) -> f64,
) -> PyResult<Py<PyAny>> {
    if s.cast::<PyUntypedArray>().is_err()
        && let Ok(x) = s.extract::<f64>()
    {
        let p = curve.eval(x).map_err(PyWrError::from)?;
        return Ok(pick(&p).into_pyobject(py)?.into_any().unbind());
    }
    let arr: PyArrayLikeDyn<'_, f64, AllowTypeChange> = s.extract()?;
    let view = arr.as_array();
    let out = py
        .detach(|| -> Result<Vec<f64>, wheelrail_core::ProfileError> {
            let mut hint = 0;
            view.iter()
                .map(|&x| curve.eval_hint(x, &mut hint).map(|p| pick(&p)))
                .collect()
        })
        .map_err(PyWrError::from)?;
    let out =
        ArrayD::from_shape_vec(view.raw_dim(), out).expect("the output has the input's shape");
    Ok(out.into_pyarray(py).into_any().unbind())
}

/// Spline through points, interpolating or smoothing (λ or target RMS, optional weights).
fn make_spline(
    py: Python<'_>,
    s: &[f64],
    f: &[f64],
    smoothing: Option<f64>,
    target_rms: Option<f64>,
    weights: Option<&[f64]>,
) -> PyResult<CubicSpline> {
    let spline = match (smoothing, target_rms) {
        (None, None) => {
            if weights.is_some() {
                return Err(wr_error(
                    py,
                    Kind::Profile,
                    "weights only apply to a smoothing spline: give smoothing or target_rms".into(),
                ));
            }
            CubicSpline::interpolate(s, f)
        }
        (Some(lam), None) => smoothing_spline(s, f, weights, lam).map(|fit| fit.spline),
        (None, Some(rms)) => smoothing_spline_rms(s, f, weights, rms).map(|fit| fit.spline),
        (Some(_), Some(_)) => {
            return Err(wr_error(
                py,
                Kind::Profile,
                "give either smoothing (lambda [m^3]) or target_rms [m], not both".into(),
            ));
        }
    };
    Ok(spline.map_err(PyWrError::from)?)
}

fn read_points(
    py: Python<'_>,
    path: &PathBuf,
    kind: ProfileKind,
    units: Option<&str>,
    format: Option<&str>,
) -> PyResult<ProfilePoints> {
    let format = match format {
        Some(f) => parse_format(py, f)?,
        None => ProfileFormat::from_path(path),
    };
    let unit = match (units, format) {
        (Some(u), _) => Some(parse_unit(py, u)?),
        (None, ProfileFormat::Csv) => Some(LengthUnit::Millimetre),
        (None, ProfileFormat::Simpack) => None,
    };
    Ok(io::read_points(path, kind, unit, Some(format)).map_err(PyWrError::from)?)
}

fn f64_array<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

fn curve_repr(kind: &str, c: &ProfileCurve, extra: &str) -> String {
    let (lo, hi) = c.range();
    format!(
        "{kind}({:?}, s in [{:.3}, {:.3}] mm, {} knots{extra})",
        c.name,
        lo * 1e3,
        hi * 1e3,
        c.s().len()
    )
}

// ---------------------------------------------------------------------------------------------

/// A wheel profile: radius increment f_w(s) \[m\] over the lateral coordinate s \[m\] (positive
/// toward the field side, 0 on the taping line, flange at negative s). Rolling radius
/// r(s) = r_nominal + f_w(s).
#[pyclass(name = "WheelProfile", module = "wheelrail", frozen)]
pub struct PyWheelProfile(pub WheelProfile);

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyWheelProfile {
    /// Built-in wheel profile by name: "S1002" or "JP1067-WHEEL-STANDIN".
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<Self> {
        Ok(Self(builtin::builtin_wheel(name).map_err(PyWrError::from)?))
    }

    /// Names accepted by `builtin`.
    #[staticmethod]
    fn builtin_names() -> Vec<&'static str> {
        builtin::WHEEL_NAMES.to_vec()
    }

    /// Reads a wheel profile file: SIMPACK .prw (carries its unit) or two-column CSV/text
    /// (s, f_w) in `units` ("mm" by default, or "m"). `format` ("csv" or "simpack")
    /// overrides the extension. `flange_back` \[m\] defaults to the first point.
    #[staticmethod]
    #[pyo3(signature = (path, units=None, format=None, *, flange_back=None, smoothing=None, target_rms=None, name=None))]
    fn from_file(
        py: Python<'_>,
        path: PathBuf,
        units: Option<&str>,
        format: Option<&str>,
        flange_back: Option<f64>,
        smoothing: Option<f64>,
        target_rms: Option<f64>,
        name: Option<String>,
    ) -> PyResult<Self> {
        let p = read_points(py, &path, ProfileKind::Wheel, units, format)?;
        let spline = make_spline(
            py,
            &p.s,
            &p.f,
            smoothing,
            target_rms,
            weights_if_smoothing(&p, smoothing, target_rms),
        )?;
        wheel_from(name.unwrap_or(p.name), spline, flange_back)
    }

    /// Wheel profile through points s \[m\], f_w \[m\] (s strictly increasing, at least 4
    /// points): an interpolating spline, or a smoothing spline with `smoothing` = lambda
    /// [m^3] or `target_rms` \[m\] (optional `weights`).
    #[staticmethod]
    #[pyo3(signature = (s, f, name=None, *, flange_back=None, smoothing=None, target_rms=None, weights=None))]
    fn from_points(
        py: Python<'_>,
        s: PyArrayLike1<'_, f64, AllowTypeChange>,
        f: PyArrayLike1<'_, f64, AllowTypeChange>,
        name: Option<String>,
        flange_back: Option<f64>,
        smoothing: Option<f64>,
        target_rms: Option<f64>,
        weights: Option<PyArrayLike1<'_, f64, AllowTypeChange>>,
    ) -> PyResult<Self> {
        let s = s.as_array().to_vec();
        let f = f.as_array().to_vec();
        let w = weights.map(|w| w.as_array().to_vec());
        let spline = make_spline(py, &s, &f, smoothing, target_rms, w.as_deref())?;
        wheel_from(name.unwrap_or_else(|| "points".into()), spline, flange_back)
    }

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

    /// The same knots smoothed: `smoothing` = lambda [m^3] or `target_rms` \[m\].
    #[pyo3(signature = (smoothing=None, target_rms=None, weights=None))]
    fn smoothed(
        &self,
        py: Python<'_>,
        smoothing: Option<f64>,
        target_rms: Option<f64>,
        weights: Option<PyArrayLike1<'_, f64, AllowTypeChange>>,
    ) -> PyResult<Self> {
        let c = &self.0.curve;
        let spline = smoothed_spline(py, c, smoothing, target_rms, weights)?;
        wheel_from(c.name.clone(), spline, Some(self.0.flange_back))
    }

    /// A copy with the flange back face at `flange_back` \[m\] (<= 0).
    fn with_flange_back(&self, flange_back: f64) -> PyResult<Self> {
        Ok(Self(
            self.0
                .clone()
                .with_flange_back(flange_back)
                .map_err(PyWrError::from)?,
        ))
    }

    /// Lateral coordinate of the flange back face \[m\], e.g. -0.070.
    #[getter]
    fn flange_back(&self) -> f64 {
        self.0.flange_back
    }

    /// Flange height above the taping line \[m\], e.g. 0.028 (S1002).
    #[getter]
    fn flange_height(&self) -> PyResult<f64> {
        Ok(self.dims()?.flange_height)
    }

    /// Flange thickness Sd, 10 mm above the taping line, from the flange back \[m\], e.g. 0.0325.
    #[getter]
    fn flange_thickness(&self) -> PyResult<f64> {
        Ok(self.dims()?.flange_thickness)
    }

    /// qR \[m\], e.g. 0.0108 (S1002).
    #[getter]
    fn qr(&self) -> PyResult<f64> {
        Ok(self.dims()?.qr)
    }

    /// Flange angle, the largest flank inclination \[rad\], e.g. 1.2217 (70 deg).
    #[getter]
    fn flange_angle(&self) -> PyResult<f64> {
        Ok(self.dims()?.flange_angle)
    }

    /// All key dimensions as a dict (SI: m, rad).
    fn dimensions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = self.dims()?;
        let out = PyDict::new(py);
        out.set_item("flange_height", d.flange_height)?;
        out.set_item("flange_thickness", d.flange_thickness)?;
        out.set_item("qr", d.qr)?;
        out.set_item("flange_angle", d.flange_angle)?;
        out.set_item("tip_s", d.tip_s)?;
        out.set_item("sd_s", d.sd_s)?;
        out.set_item("qr_s", d.qr_s)?;
        out.set_item("flange_angle_s", d.flange_angle_s)?;
        Ok(out)
    }

    /// Writes the knots as two-column text (s, f_w) in `units` ("mm" or "m").
    #[pyo3(signature = (path, units="mm"))]
    fn to_csv(&self, py: Python<'_>, path: PathBuf, units: &str) -> PyResult<()> {
        let unit = parse_unit(py, units)?;
        Ok(io::write_wheel_csv(path, &self.0, unit).map_err(PyWrError::from)?)
    }

    fn __repr__(&self) -> String {
        curve_repr(
            "WheelProfile",
            &self.0.curve,
            &format!(", flange_back {:.3} mm", self.0.flange_back * 1e3),
        )
    }
}

impl PyWheelProfile {
    fn dims(&self) -> PyResult<wheelrail_core::profile::WheelDimensions> {
        Ok(self.0.dimensions().map_err(PyWrError::from)?)
    }
}

/// Largest |value| of a parametric profile parameter: lengths \[m\], angles \[rad\] and slopes [-]
/// are all far below it (a real profile spans about 0.15 m; the flange angle is < pi/2). It
/// bounds the number of points the constructions sample (their spacing is fixed), so that a
/// hostile value gives OutOfRangeError instead of an impossible allocation.
pub const MAX_PARAMETER: f64 = 2.0;

/// OutOfRangeError unless every parameter is finite with |value| <= [`MAX_PARAMETER`].
fn check_parameters(fields: &[(&str, f64)]) -> PyResult<()> {
    for &(name, v) in fields {
        crate::errors::check_bounded(name, v, MAX_PARAMETER, true)?;
    }
    Ok(())
}

fn weights_if_smoothing(
    p: &ProfilePoints,
    smoothing: Option<f64>,
    target_rms: Option<f64>,
) -> Option<&[f64]> {
    if smoothing.is_some() || target_rms.is_some() {
        p.weights.as_deref()
    } else {
        None
    }
}

fn wheel_from(
    name: String,
    spline: CubicSpline,
    flange_back: Option<f64>,
) -> PyResult<PyWheelProfile> {
    let fb = flange_back.unwrap_or(spline.range().0);
    let w = WheelProfile {
        curve: ProfileCurve { name, spline },
        flange_back: 0.0,
    };
    Ok(PyWheelProfile(
        w.with_flange_back(fb).map_err(PyWrError::from)?,
    ))
}

// ---------------------------------------------------------------------------------------------

/// A rail profile: head height z_r(s) \[m\] (<= 0 below the top of rail, before cant) over the
/// lateral coordinate s \[m\] (positive toward the field side, 0 on the rail axis).
#[pyclass(name = "RailProfile", module = "wheelrail", frozen)]
pub struct PyRailProfile(pub RailProfile);

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyRailProfile {
    /// Built-in rail profile by name: "UIC60" or "JP1067-RAIL-STANDIN".
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<Self> {
        Ok(Self(builtin::builtin_rail(name).map_err(PyWrError::from)?))
    }

    /// Names accepted by `builtin`.
    #[staticmethod]
    fn builtin_names() -> Vec<&'static str> {
        builtin::RAIL_NAMES.to_vec()
    }

    /// Reads a rail profile file: SIMPACK .prr (carries its unit) or two-column CSV/text
    /// (s, z_r) in `units` ("mm" by default, or "m").
    #[staticmethod]
    #[pyo3(signature = (path, units=None, format=None, *, smoothing=None, target_rms=None, name=None))]
    fn from_file(
        py: Python<'_>,
        path: PathBuf,
        units: Option<&str>,
        format: Option<&str>,
        smoothing: Option<f64>,
        target_rms: Option<f64>,
        name: Option<String>,
    ) -> PyResult<Self> {
        let p = read_points(py, &path, ProfileKind::Rail, units, format)?;
        let spline = make_spline(
            py,
            &p.s,
            &p.f,
            smoothing,
            target_rms,
            weights_if_smoothing(&p, smoothing, target_rms),
        )?;
        Ok(rail_from(name.unwrap_or(p.name), spline))
    }

    /// Rail profile through points s \[m\], z_r \[m\]; smoothing as in `WheelProfile.from_points`.
    #[staticmethod]
    #[pyo3(signature = (s, z, name=None, *, smoothing=None, target_rms=None, weights=None))]
    fn from_points(
        py: Python<'_>,
        s: PyArrayLike1<'_, f64, AllowTypeChange>,
        z: PyArrayLike1<'_, f64, AllowTypeChange>,
        name: Option<String>,
        smoothing: Option<f64>,
        target_rms: Option<f64>,
        weights: Option<PyArrayLike1<'_, f64, AllowTypeChange>>,
    ) -> PyResult<Self> {
        let s = s.as_array().to_vec();
        let z = z.as_array().to_vec();
        let w = weights.map(|w| w.as_array().to_vec());
        let spline = make_spline(py, &s, &z, smoothing, target_rms, w.as_deref())?;
        Ok(rail_from(name.unwrap_or_else(|| "points".into()), spline))
    }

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

    /// The same knots smoothed: `smoothing` = lambda [m^3] or `target_rms` \[m\].
    #[pyo3(signature = (smoothing=None, target_rms=None, weights=None))]
    fn smoothed(
        &self,
        py: Python<'_>,
        smoothing: Option<f64>,
        target_rms: Option<f64>,
        weights: Option<PyArrayLike1<'_, f64, AllowTypeChange>>,
    ) -> PyResult<Self> {
        let c = &self.0.curve;
        let spline = smoothed_spline(py, c, smoothing, target_rms, weights)?;
        Ok(rail_from(c.name.clone(), spline))
    }

    /// Crown radius at the top of rail \[m\], e.g. 0.300 (UIC60).
    #[getter]
    fn crown_radius(&self) -> PyResult<f64> {
        Ok(self.dims()?.crown_radius)
    }

    /// Head width 14 mm below the top \[m\], e.g. 0.07196 (UIC60).
    #[getter]
    fn head_width(&self) -> PyResult<f64> {
        Ok(self.dims()?.head_width)
    }

    /// Lateral coordinate of the gauge point, 14 mm below the top on the gauge side \[m\].
    #[getter]
    fn gauge_point(&self) -> PyResult<f64> {
        Ok(self.dims()?.gauge_point_s)
    }

    /// (s, z_r) of the top of rail \[m\].
    #[getter]
    fn top(&self) -> PyResult<(f64, f64)> {
        let d = self.dims()?;
        Ok((d.top_s, d.top_z))
    }

    /// All key dimensions as a dict (SI: m).
    fn dimensions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = self.dims()?;
        let out = PyDict::new(py);
        out.set_item("top_s", d.top_s)?;
        out.set_item("top_z", d.top_z)?;
        out.set_item("crown_radius", d.crown_radius)?;
        out.set_item("gauge_point_s", d.gauge_point_s)?;
        out.set_item("field_point_s", d.field_point_s)?;
        out.set_item("head_width", d.head_width)?;
        Ok(out)
    }

    /// Writes the knots as two-column text (s, z_r) in `units` ("mm" or "m").
    #[pyo3(signature = (path, units="mm"))]
    fn to_csv(&self, py: Python<'_>, path: PathBuf, units: &str) -> PyResult<()> {
        let unit = parse_unit(py, units)?;
        Ok(io::write_rail_csv(path, &self.0, unit).map_err(PyWrError::from)?)
    }

    fn __repr__(&self) -> String {
        curve_repr("RailProfile", &self.0.curve, "")
    }
}

impl PyRailProfile {
    fn dims(&self) -> PyResult<wheelrail_core::profile::RailDimensions> {
        Ok(self.0.dimensions().map_err(PyWrError::from)?)
    }
}

fn rail_from(name: String, spline: CubicSpline) -> PyRailProfile {
    PyRailProfile(RailProfile {
        curve: ProfileCurve { name, spline },
    })
}

// ---------------------------------------------------------------------------------------------

/// The knots of `curve` smoothed (`smoothing` = lambda [m^3] or `target_rms` \[m\]): the shared
/// body of `WheelProfile.smoothed` and `RailProfile.smoothed`.
fn smoothed_spline(
    py: Python<'_>,
    curve: &wheelrail_core::profile::ProfileCurve,
    smoothing: Option<f64>,
    target_rms: Option<f64>,
    weights: Option<PyArrayLike1<'_, f64, AllowTypeChange>>,
) -> PyResult<wheelrail_core::CubicSpline> {
    if smoothing.is_none() && target_rms.is_none() {
        return Err(wr_error(
            py,
            Kind::Profile,
            "give smoothing (lambda [m^3]) or target_rms [m]".into(),
        ));
    }
    let w = weights.map(|w| w.as_array().to_vec());
    make_spline(
        py,
        curve.s(),
        curve.f(),
        smoothing,
        target_rms,
        w.as_deref(),
    )
}

/// The evaluation methods both profile classes share (`f` is f_w for a wheel, z_r for a rail).
macro_rules! curve_methods {
    ($class:ty, $f:literal, $example:literal) => {
        #[wheelrail_py_macros::guarded]
        #[pymethods]
        impl $class {
            #[doc = concat!($f, "(s) [m]; float in, float out; array in, array out.")]
            fn eval(&self, py: Python<'_>, s: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
                eval_map(py, &self.0.curve, s, |p| p.value)
            }

            #[doc = concat!("d", $f, "/ds [-].")]
            fn slope(&self, py: Python<'_>, s: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
                eval_map(py, &self.0.curve, s, |p| p.slope)
            }

            #[doc = concat!("d2", $f, "/ds2 [1/m].")]
            fn second_derivative(
                &self,
                py: Python<'_>,
                s: &Bound<'_, PyAny>,
            ) -> PyResult<Py<PyAny>> {
                eval_map(py, &self.0.curve, s, |p| p.second)
            }

            /// Signed curvature of the profile curve f'' / (1 + f'^2)^1.5 [1/m].
            fn curvature(&self, py: Python<'_>, s: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
                eval_map(py, &self.0.curve, s, |p| p.curvature())
            }

            /// Knots s \[m\] (a copy).
            #[getter]
            fn s<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                f64_array(py, self.0.curve.s())
            }

            #[doc = concat!("Knot values ", $f, " [m] (a copy).")]
            #[getter]
            fn f<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                f64_array(py, self.0.curve.f())
            }

            /// (s_min, s_max) \[m\].
            #[getter]
            fn range(&self) -> (f64, f64) {
                self.0.curve.range()
            }

            #[doc = concat!("Name, e.g. \"", $example, "\".")]
            #[getter]
            fn name(&self) -> String {
                self.0.curve.name.clone()
            }
        }
    };
}

curve_methods!(PyWheelProfile, "f_w", "S1002");
curve_methods!(PyRailProfile, "z_r", "UIC60");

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
    fn build(&self, name: Option<&str>) -> PyResult<PyWheelProfile> {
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
    fn build(&self, name: Option<&str>) -> PyResult<PyRailProfile> {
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
