//! `wheelrail.Alignment`: the track's alignment along s (`wheelrail_core::geometry::alignment`):
//! straights, arcs and clothoid transitions with cant. Conversions only.

use numpy::{AllowTypeChange, IntoPyArray, PyArrayLike1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use wheelrail_core::geometry::{Alignment, CurveDirection, Segment, balanced_cant};

use super::shared::check_count;
use crate::convert::parse;
use crate::errors::{PyWrError, out_of_range};

/// Most track coordinates of one `at` call.
pub const MAX_QUERY_POINTS: usize = 10_000_000;

/// The track's alignment along the track coordinate s \[m\]: straights, circular arcs and
/// clothoid transitions, with cant (superelevation) as an angle \[rad\] ramped along the
/// transitions. Curvature and cant are signed: + for a curve to the left (the right rail is
/// then the outer, raised one). Build it with ``Alignment.straight()``,
/// ``Alignment.curve(...)`` or ``Alignment.from_segments([...])``; bad segments raise
/// OutOfRangeError naming the segment and the value.
#[pyclass(name = "Alignment", module = "wheelrail", frozen)]
#[derive(Clone)]
pub struct PyAlignment(pub Alignment);

/// A segment from a dict: ``{"kind": "straight", "length": L}``, ``{"kind": "arc", "length":
/// L, "radius": R, "direction": "left", "cant_angle": c}`` or ``{"kind": "transition",
/// "length": L}``.
fn segment_of(i: usize, d: &Bound<'_, PyAny>) -> PyResult<Segment> {
    let d = d.cast::<PyDict>().map_err(|_| {
        out_of_range(format!(
            "segments[{i}] must be a dict with \"kind\" and \"length\""
        ))
    })?;
    let get = |key: &str| -> PyResult<Option<Bound<'_, PyAny>>> { d.get_item(key) };
    let float = |key: &str| -> PyResult<f64> {
        match get(key)? {
            Some(v) => v
                .extract::<f64>()
                .map_err(|_| out_of_range(format!("segments[{i}][\"{key}\"] must be a number"))),
            None => Err(out_of_range(format!("segments[{i}] has no \"{key}\""))),
        }
    };
    let kind: String = match get("kind")? {
        Some(k) => k
            .extract()
            .map_err(|_| out_of_range(format!("segments[{i}][\"kind\"] must be a string")))?,
        None => return Err(out_of_range(format!("segments[{i}] has no \"kind\""))),
    };
    let allowed: &[&str] = match kind.trim().to_ascii_lowercase().as_str() {
        "straight" | "transition" => &["kind", "length"],
        "arc" => &["kind", "length", "radius", "direction", "cant_angle"],
        _ => {
            return Err(out_of_range(format!(
                "unknown segment kind \"{kind}\" in segments[{i}]; valid kinds: \"straight\", \
                 \"arc\", \"transition\""
            )));
        }
    };
    for key in d.keys() {
        let k: String = key.extract().unwrap_or_else(|_| format!("{key}"));
        if !allowed.contains(&k.as_str()) {
            return Err(out_of_range(format!(
                "segments[{i}] ({kind}) has the unknown key \"{k}\"; valid keys: {allowed:?}"
            )));
        }
    }
    let length = float("length")?;
    Ok(match kind.trim().to_ascii_lowercase().as_str() {
        "straight" => Segment::Straight { length },
        "transition" => Segment::Transition { length },
        _ => {
            let direction: CurveDirection = match get("direction")? {
                Some(v) => parse(&v.extract::<String>().map_err(|_| {
                    out_of_range(format!("segments[{i}][\"direction\"] must be a string"))
                })?)?,
                None => CurveDirection::Left,
            };
            let cant_angle = match get("cant_angle")? {
                Some(_) => float("cant_angle")?,
                None => 0.0,
            };
            Segment::Arc {
                length,
                radius: float("radius")?,
                direction,
                cant_angle,
            }
        }
    })
}

#[wheelrail_py_macros::guarded]
#[pymethods]
impl PyAlignment {
    /// An endless straight (the default track).
    #[staticmethod]
    fn straight() -> Self {
        Self(Alignment::straight())
    }

    /// The usual curve: ``entry`` \[m\] of straight (none if 0), a clothoid transition of
    /// ``transition`` \[m\] ramping curvature and cant (none if 0), the arc of ``radius``
    /// \[m\] to ``direction`` ("left" | "right") with ``cant_angle`` \[rad\] (>= 0, the outer
    /// rail raised) over ``arc`` \[m\]; a finite arc is followed by the mirror transition and
    /// an endless straight, an endless one (the default) goes on for ever. A cant with no
    /// transition to ramp it is a step in the rail: OutOfRangeError.
    #[staticmethod]
    #[pyo3(signature = (radius, cant_angle = 0.0, transition = 0.0, entry = 0.0,
        arc = f64::INFINITY, direction = "left"))]
    fn curve(
        radius: f64,
        cant_angle: f64,
        transition: f64,
        entry: f64,
        arc: f64,
        direction: &str,
    ) -> PyResult<Self> {
        let direction: CurveDirection = parse(direction)?;
        Alignment::curve(radius, cant_angle, transition, entry, arc, direction)
            .map(Self)
            .map_err(|e| PyWrError::from(e).into())
    }

    /// From a list of segment dicts in order (s = 0 at the start of the first):
    /// ``{"kind": "straight", "length": L}``, ``{"kind": "arc", "length": L, "radius": R,
    /// "direction": "left", "cant_angle": 0.0}``, ``{"kind": "transition", "length": L}``
    /// (a clothoid from the segment before to the one after). The last straight or arc may
    /// have ``length = inf``.
    #[staticmethod]
    fn from_segments(segments: &Bound<'_, PyAny>) -> PyResult<Self> {
        let n = segments.len()?;
        check_count(
            "segments",
            n,
            1,
            wheelrail_core::geometry::alignment::MAX_SEGMENTS,
        )?;
        let mut segs = Vec::with_capacity(n);
        for (i, item) in segments.try_iter()?.enumerate() {
            segs.push(segment_of(i, &item?)?);
        }
        Alignment::from_segments(&segs)
            .map(Self)
            .map_err(|e| PyWrError::from(e).into())
    }

    /// The cant angle \[rad\] that balances the centrifugal acceleration of ``speed`` \[m/s\]
    /// on ``radius`` \[m\]: atan(V² / (g R)), g = ``gravity`` \[m/s²\] (default 9.81, as
    /// `wheelrail_core::geometry::alignment::GRAVITY`).
    #[staticmethod]
    #[pyo3(signature = (speed, radius, gravity = 9.81))]
    fn balanced_cant(speed: f64, radius: f64, gravity: f64) -> PyResult<f64> {
        balanced_cant(speed, radius, gravity).map_err(|e| PyWrError::from(e).into())
    }

    /// Total length \[m\] (inf if the last segment is endless).
    #[getter]
    fn length(&self) -> f64 {
        self.0.length()
    }

    /// The segments as dicts (the form ``from_segments`` takes).
    #[getter]
    fn segments<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for seg in self.0.segments() {
            let d = PyDict::new(py);
            d.set_item("kind", seg.kind())?;
            d.set_item("length", seg.length())?;
            if let Segment::Arc {
                radius,
                direction,
                cant_angle,
                ..
            } = *seg
            {
                d.set_item("radius", radius)?;
                d.set_item("direction", direction.name())?;
                d.set_item("cant_angle", cant_angle)?;
            }
            list.append(d)?;
        }
        Ok(list)
    }

    /// Track coordinates \[m\] where the segments start.
    #[getter]
    fn segment_starts(&self) -> Vec<f64> {
        self.0.segment_starts().collect()
    }

    /// The alignment at track coordinates ``s`` \[m\] (a float or an array): a dict of
    /// arrays of the same length, ``curvature`` [1/m] and ``curvature_rate`` [1/m²],
    /// ``cant_angle`` \[rad\] and ``cant_rate`` [rad/m] (signed, + for a left curve),
    /// ``heading`` \[rad\] and the plan position ``x``, ``y`` \[m\] of the centreline from the
    /// start (x along the start's direction, y to its left). An s outside [0, length] or not
    /// finite raises OutOfRangeError naming it.
    fn at<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
        let s: Vec<f64> = match s.extract::<f64>() {
            Ok(v) => vec![v],
            Err(_) => {
                let arr: PyArrayLike1<'_, f64, AllowTypeChange> = s.extract()?;
                check_count("s", arr.as_array().len(), 0, MAX_QUERY_POINTS)?;
                arr.as_array().to_vec()
            }
        };
        let n = s.len();
        let mut cols: [Vec<f64>; 7] = std::array::from_fn(|_| Vec::with_capacity(n));
        for &si in &s {
            let p = self.0.at(si).map_err(PyWrError::from)?;
            for (c, v) in cols.iter_mut().zip([
                p.curvature,
                p.curvature_rate,
                p.cant_angle,
                p.cant_rate,
                p.heading,
                p.position[0],
                p.position[1],
            ]) {
                c.push(v);
            }
        }
        let d = PyDict::new(py);
        let names = [
            "curvature",
            "curvature_rate",
            "cant_angle",
            "cant_rate",
            "heading",
            "x",
            "y",
        ];
        for (name, c) in names.into_iter().zip(cols) {
            d.set_item(name, c.into_pyarray(py))?;
        }
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let kinds: Vec<&str> = self.0.segments().iter().map(|s| s.kind()).collect();
        format!(
            "Alignment({} segments: {}; length {} m)",
            kinds.len(),
            kinds.join(", "),
            self.0.length()
        )
    }
}
