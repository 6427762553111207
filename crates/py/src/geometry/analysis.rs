//! Conicity and geometry-curve results: `EquivalentConicity`, `GeometryCurves`, and the
//! conicity call shared by `ContactGeometry.equivalent_conicity` and the module function.

use std::sync::Arc;

use ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArray2, PyArrayLike1, PyUntypedArray};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use wheelrail_core::analysis::{
    ConicityParams, ContactJump, EquivalentConicity, GeometryCurves, equivalent_conicities,
};
use wheelrail_core::geometry::ContactGeometry;

use super::shared::{MAX_CURVE_POINTS, check_count, pair, parse_side};
use crate::errors::PyWrError;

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

pub(super) fn conicity(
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
    pub(super) curves: GeometryCurves,
    pub(super) geom: Arc<ContactGeometry>,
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
