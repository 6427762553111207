//! `wheelrail.ContactTable`: the off-line rigid contact table (load/save HDF5, lookups,
//! fields as numpy arrays), and `_synthetic_table`, a test-support constructor.

use std::path::PathBuf;
use std::sync::Arc;

use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArrayDyn, PyArrayLike1, PyArrayLikeDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use wheelrail_core::Side;
use wheelrail_core::search::rigid::RigidParams;
use wheelrail_core::table::synthetic::SyntheticModel;
use wheelrail_core::table::{
    ContactTable, GenerateParams, LookupCache, LookupColumns, OutOfTablePolicy, PointField,
};

use crate::contact::PyRigidContact;
use crate::errors::{Count, PyWrError, interruptible};

/// Rigid contact pre-computed over a (y, yaw) grid and interpolated bilinearly, never across
/// a contact-point jump (tread to flange). Load one with ``ContactTable.load(path)``.
#[pyclass(name = "ContactTable", module = "wheelrail", frozen)]
pub struct PyContactTable(pub Arc<ContactTable>);

fn parse_side(side: &str) -> PyResult<Side> {
    crate::convert::parse(side)
}

fn parse_policy(out_of_table: &str) -> PyResult<OutOfTablePolicy> {
    crate::convert::parse(out_of_table)
}

/// A numpy array of `shape` from a flat C-order vector.
fn nd<'py, T: numpy::Element>(
    py: Python<'py>,
    shape: &[usize],
    v: Vec<T>,
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    let arr = ArrayD::from_shape_vec(IxDyn(shape), v)
        .map_err(|e| PyValueError::new_err(format!("internal shape error {shape:?}: {e}")))?;
    Ok(arr.into_pyarray(py))
}

/// The columns of `lookup_arrays` as numpy arrays of the query's shape.
struct Batch(LookupColumns);

impl Batch {
    fn into_dict<'py>(self, py: Python<'py>, shape: &[usize]) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let s2: Vec<usize> = shape.iter().copied().chain([2]).collect();
        let s23: Vec<usize> = shape.iter().copied().chain([2, 3]).collect();
        let c = self.0;
        for (name, v) in [("y", c.y), ("yaw", c.yaw), ("z", c.z), ("roll", c.roll)] {
            d.set_item(name, nd(py, shape, v)?)?;
        }
        d.set_item("clamped", nd(py, shape, c.clamped)?)?;
        d.set_item("jump", nd(py, &s2, c.jump)?)?;
        d.set_item("has_second", nd(py, &s2, c.has_second)?)?;
        d.set_item("second_gap", nd(py, &s2, c.second_gap)?)?;
        for ((f, p), s) in PointField::ALL.iter().zip(c.primary).zip(c.second) {
            let sh = if f.width() == 3 { &s23 } else { &s2 };
            d.set_item(f.name(), nd(py, sh, p)?)?;
            d.set_item(f.name_second(), nd(py, sh, s)?)?;
        }
        Ok(d)
    }
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyContactTable {
    /// Reads a table written by ``save`` (HDF5), validating its format, shapes, units and
    /// values; a corrupt or foreign file raises FileFormatError naming the dataset.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        #[cfg(feature = "hdf5")]
        {
            let t = py
                .detach(|| ContactTable::load(&path))
                .map_err(PyWrError::from)?;
            Ok(Self(Arc::new(t)))
        }
        #[cfg(not(feature = "hdf5"))]
        {
            let _ = (py, path);
            Err(no_hdf5())
        }
    }

    /// Checks the table against ``geometry`` (a ``ContactGeometry``): the stored model equals
    /// the geometry's, every stored point lies on the profiles, and five nodes (the grid's
    /// corners and the node nearest its centre) recomputed with the rigid solver agree with
    /// the stored ones (1 um, 1e-5 rad). Raises TableError naming the first disagreement.
    /// ``simulate`` runs this check on every table it is given.
    fn verify(
        &self,
        py: Python<'_>,
        geometry: PyRef<'_, crate::geometry::PyContactGeometry>,
    ) -> PyResult<()> {
        let (t, g) = (&self.0, geometry.geom.clone());
        py.detach(|| t.verify(&g)).map_err(PyWrError::from)?;
        Ok(())
    }

    /// Writes the table to an HDF5 file (readable with h5py alone; layout in the docs).
    fn save(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        #[cfg(feature = "hdf5")]
        {
            let t = &self.0;
            py.detach(|| t.save(&path)).map_err(PyWrError::from)?;
            Ok(())
        }
        #[cfg(not(feature = "hdf5"))]
        {
            let _ = (py, path);
            Err(no_hdf5())
        }
    }

    /// Builds the rigid contact table of ``wheelset`` on ``track`` over the lateral shifts
    /// ``y`` \[m\] (default ``np.linspace(-0.012, 0.012, 241)``) and yaw angles ``yaw`` \[rad\]
    /// (default ``np.linspace(-0.02, 0.02, 21)``), both strictly increasing: the rigid
    /// (Eq. 8) solver at every node, in parallel (one solver per rayon work chunk), with the
    /// GIL released and a progress bar on stderr (``progress``; shown on a terminal only).
    /// Jump cells are marked with ``jump_threshold`` \[m\] on the wheel contact position. The
    /// table's ``model_json`` is that of ``ContactGeometry(wheelset, track).model_json``.
    #[staticmethod]
    #[pyo3(signature = (wheelset, track, y = None, yaw = None, progress = true, jump_threshold = 1e-3))]
    fn generate(
        py: Python<'_>,
        wheelset: PyRef<'_, crate::geometry::PyWheelset>,
        track: PyRef<'_, crate::geometry::PyTrack>,
        y: Option<PyArrayLike1<'_, f64, AllowTypeChange>>,
        yaw: Option<PyArrayLike1<'_, f64, AllowTypeChange>>,
        progress: bool,
        jump_threshold: f64,
    ) -> PyResult<Self> {
        // as numpy.linspace computes it (i * step + start, the end point exact), so that the
        // default axes equal np.linspace(...) bit for bit
        let lin = |a: f64, b: f64, n: usize| -> Vec<f64> {
            let step = (b - a) / (n - 1) as f64;
            let mut v: Vec<f64> = (0..n).map(|i| i as f64 * step + a).collect();
            v[n - 1] = b;
            v
        };
        let y = y.map_or_else(|| lin(-0.012, 0.012, 241), |a| a.as_array().to_vec());
        let yaw = yaw.map_or_else(|| lin(-0.02, 0.02, 21), |a| a.as_array().to_vec());
        let geom = crate::geometry::geometry_for(py, &wheelset, &track)?;
        let t = interruptible(py, |flag| {
            let params = GenerateParams::default()
                .with_progress(progress)
                .with_jump_threshold(jump_threshold)
                .with_cancel(flag.clone());
            ContactTable::generate_rigid(&geom, &y, &yaw, &params, &RigidParams::default())
                .map_err(PyWrError::from)
        })?;
        Ok(Self(Arc::new(t)))
    }

    /// Interpolated rigid contact at lateral shift ``y`` \[m\] and yaw ``yaw`` \[rad\]. Outside
    /// the table: ``out_of_table="clamp"`` (default) evaluates at the edge and sets
    /// ``clamped``; ``"error"`` raises OutOfRangeError.
    #[pyo3(signature = (y, yaw = 0.0, out_of_table = "clamp"))]
    fn lookup(&self, y: f64, yaw: f64, out_of_table: &str) -> PyResult<PyRigidContact> {
        let policy = parse_policy(out_of_table)?;
        let r = self
            .0
            .lookup_with(y, yaw, policy, &mut LookupCache::new())
            .map_err(PyWrError::from)?;
        Ok(PyRigidContact::from_lookup(&r))
    }

    /// Vectorised lookup (GIL released). ``y`` and ``yaw`` are array-likes of one shape S, or
    /// one of them a scalar. Returns a dict of numpy arrays: ``y, yaw, z, roll, clamped`` (S);
    /// per wheel (S + (2,), column 0 right, 1 left): ``jump, has_second, second_gap`` (inf
    /// where there is no second point) and every ContactPoint field (``s_wheel, angle_wheel,
    /// s_rail, x_rail, rolling_radius, contact_angle, curvature_wheel, curvature_rail``;
    /// ``position, normal`` S + (2, 3)), plus the same with suffix ``_2`` for the second
    /// point, 0 where ``has_second`` is False.
    #[pyo3(signature = (y, yaw = None, out_of_table = "clamp"))]
    fn lookup_arrays<'py>(
        &self,
        py: Python<'py>,
        y: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
        yaw: Option<PyArrayLikeDyn<'py, f64, AllowTypeChange>>,
        out_of_table: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        let policy = parse_policy(out_of_table)?;
        let yv: Vec<f64> = y.as_array().iter().copied().collect();
        let (wv, wshape): (Vec<f64>, Vec<usize>) = match &yaw {
            Some(w) => (
                w.as_array().iter().copied().collect(),
                w.as_array().shape().to_vec(),
            ),
            None => (vec![0.0], vec![]),
        };
        let yshape = y.as_array().shape().to_vec();
        // same shapes, or broadcast a single value
        let shape = if (yv.len() == wv.len() && yshape == wshape) || wv.len() == 1 {
            yshape
        } else if yv.len() == 1 {
            wshape
        } else {
            return Err(PyValueError::new_err(format!(
                "y and yaw must have the same shape or one be a scalar; got shapes \
                 {yshape:?} and {wshape:?}"
            )));
        };
        let n: usize = shape.iter().product();
        let t = &self.0;
        let columns = py
            .detach(|| t.lookup_columns(n, &yv, &wv, policy))
            .map_err(PyWrError::from)?;
        Batch(columns).into_dict(py, &shape)
    }

    /// Lateral shift axis \[m\], shape (n_y,).
    #[getter]
    fn y<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.0.y())
    }

    /// Yaw axis \[rad\], shape (n_yaw,).
    #[getter]
    fn yaw<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.0.yaw())
    }

    /// (n_y, n_yaw).
    #[getter]
    fn shape(&self) -> (usize, usize) {
        self.0.shape()
    }

    /// Number of cells (n_y - 1, max(n_yaw - 1, 1)), the shape of ``jump_mask``.
    #[getter]
    fn cell_shape(&self) -> (usize, usize) {
        self.0.cell_shape()
    }

    /// A stored field on the grid: ``"z"``, ``"roll"`` (no side), or with ``side`` =
    /// ``"right"``/``"left"`` a ContactPoint field name (``"s_wheel"``, ``"position"``, ...),
    /// its ``_2`` variant (0 where there is no second point), ``"second_gap"`` (inf where
    /// none) or ``"has_second"`` (bool). Shape (n_y, n_yaw), or (n_y, n_yaw, 3) for
    /// ``position``/``normal``.
    #[pyo3(signature = (name, side = None))]
    fn field<'py>(
        &self,
        py: Python<'py>,
        name: &str,
        side: Option<&str>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let side = side.map(parse_side).transpose()?;
        let (v, width) = self.0.field_values(name, side).map_err(PyWrError::from)?;
        let (ny, nw) = self.0.shape();
        let shape: &[usize] = if width == 3 { &[ny, nw, 3] } else { &[ny, nw] };
        if name == "has_second" {
            let b: Vec<bool> = v.iter().map(|&x| x != 0.0).collect();
            return Ok(nd(py, shape, b)?.into_any());
        }
        Ok(nd(py, shape, v)?.into_any())
    }

    /// Boolean mask of the jump cells on ``side``, shape ``cell_shape``.
    fn jump_mask<'py>(
        &self,
        py: Python<'py>,
        side: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<bool>>> {
        let side = parse_side(side)?;
        let (a, b) = self.0.cell_shape();
        let v = self.0.jump_codes(side).iter().map(|&c| c != 0).collect();
        nd(py, &[a, b], v)
    }

    /// Jump codes on ``side`` (uint8, shape ``cell_shape``): 0 smooth, else the OR of 1, 2
    /// (jump edge along y at the cell's lower/upper yaw) and 4, 8 (along yaw at its lower/upper y).
    fn jump_codes<'py>(&self, py: Python<'py>, side: &str) -> PyResult<Bound<'py, PyArrayDyn<u8>>> {
        let side = parse_side(side)?;
        let (a, b) = self.0.cell_shape();
        nd(py, &[a, b], self.0.jump_codes(side).to_vec())
    }

    /// The rigid contact stored at node (i, j) = (y[i], yaw[j]).
    fn node(&self, i: Count, j: Count) -> PyResult<PyRigidContact> {
        let (ny, nw) = self.0.shape();
        let i = i.check("i", 0, ny - 1)?;
        let j = j.check("j", 0, nw - 1)?;
        if i >= ny || j >= nw {
            return Err(PyValueError::new_err(format!(
                "node ({i}, {j}) is outside the grid of shape ({ny}, {nw})"
            )));
        }
        Ok(PyRigidContact::from_rigid(self.0.node_contact(i, j)))
    }

    /// Metadata: ``model_json``, ``description``, ``created_by`` (str) and ``jump_threshold`` \[m\].
    #[getter]
    fn meta<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = self.0.meta();
        let d = PyDict::new(py);
        d.set_item("model_json", &m.model_json)?;
        d.set_item("description", &m.description)?;
        d.set_item("created_by", &m.created_by)?;
        d.set_item("jump_threshold", self.0.jump_threshold())?;
        Ok(d)
    }

    /// The JSON description of the model (profiles and parameters) the table was built from.
    #[getter]
    fn model_json(&self) -> &str {
        &self.0.meta().model_json
    }

    /// Human-readable summary of the model.
    #[getter]
    fn description(&self) -> &str {
        &self.0.meta().description
    }

    /// Threshold on the primary s_wheel change across a cell edge used to mark jumps \[m\].
    #[getter]
    fn jump_threshold(&self) -> f64 {
        self.0.jump_threshold()
    }

    fn __repr__(&self) -> String {
        let t = &self.0;
        let (ny, nw) = t.shape();
        let (y, w) = (t.y(), t.yaw());
        format!(
            "ContactTable(shape=({ny}, {nw}), y=[{}, {}] m, yaw=[{}, {}] rad, jump cells: \
             right {}, left {}, description={:?})",
            y[0],
            y[ny - 1],
            w[0],
            w[nw - 1],
            t.jump_cell_count(Side::Right),
            t.jump_cell_count(Side::Left),
            t.meta().description
        )
    }
}

#[cfg(not(feature = "hdf5"))]
fn no_hdf5() -> PyErr {
    crate::errors::WheelRailError::new_err(
        "this build of wheelrail has no HDF5 support (cargo feature \"hdf5\" off)",
    )
}

/// Builds a table from any rigid-contact solver with the GIL released: the shared part of
/// `_synthetic_table` (`ContactTable.generate` calls `ContactTable::generate_rigid`). `init` makes one
/// solver state per rayon work chunk, `solve(&mut state, y, yaw)` solves one node
/// ([`ContactTable::generate_with`]).
pub(crate) fn generate_table<S, I, F>(
    py: Python<'_>,
    y: &[f64],
    yaw: &[f64],
    meta: wheelrail_core::TableMeta,
    progress: bool,
    jump_threshold: f64,
    init: I,
    solve: F,
) -> PyResult<PyContactTable>
where
    I: Fn() -> S + Sync + Send,
    F: Fn(&mut S, f64, f64) -> wheelrail_core::Result<wheelrail_core::RigidContact> + Sync + Send,
{
    let t = interruptible(py, |flag| {
        let params = GenerateParams::default()
            .with_progress(progress)
            .with_jump_threshold(jump_threshold)
            .with_cancel(flag.clone());
        ContactTable::generate_with(y, yaw, meta, &params, init, solve).map_err(PyWrError::from)
    })?;
    Ok(PyContactTable(Arc::new(t)))
}

/// **Test support, not physics.** A ContactTable of the closed-form synthetic model of
/// ``wheelrail_core::table::synthetic`` (smooth tread and flange branches with a contact-point
/// jump at ``sigma*y = jump_y + jump_yaw_slope*sigma*yaw``), built with the real generation
/// driver, for tests and examples before a rigid solver is at hand.
#[wheelrail_py_macros::guarded]
#[pyfunction]
#[pyo3(signature = (y, yaw, jump_y = 0.006, jump_yaw_slope = 0.05, second_band = 0.003, jump_threshold = 1e-3))]
fn _synthetic_table(
    py: Python<'_>,
    y: Vec<f64>,
    yaw: Vec<f64>,
    jump_y: f64,
    jump_yaw_slope: f64,
    second_band: f64,
    jump_threshold: f64,
) -> PyResult<PyContactTable> {
    let m = SyntheticModel {
        jump_y,
        jump_yaw_slope,
        second_band,
    };
    generate_table(
        py,
        &y,
        &yaw,
        m.meta(),
        false,
        jump_threshold,
        || (),
        |_, a, b| Ok(m.contact(a, b)),
    )
}

/// Adds the class and the test-support function to the module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyContactTable>()?;
    m.add_function(wrap_pyfunction!(_synthetic_table, m)?)?;
    Ok(())
}
