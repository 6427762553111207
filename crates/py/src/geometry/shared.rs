//! What the geometry classes share: side names, the size limit of curve sweeps, and the
//! process-wide geometry cache (module docs of [`super`]).

use std::sync::{Arc, Mutex, Weak};

use numpy::PyArray1;
use pyo3::prelude::*;
use wheelrail_core::geometry::{ContactGeometry, Track, Wheelset};
use wheelrail_core::units::Side;

use super::models::{PyTrack, PyWheelset};
use crate::errors::Count;
use crate::errors::PyWrError;

/// "right" / "left" (OutOfRangeError otherwise).
pub(crate) fn parse_side(_py: Python<'_>, side: &str) -> PyResult<Side> {
    crate::convert::parse(side)
}

/// Largest number of lateral shifts of `geometry_curves` (and of amplitudes of
/// `equivalent_conicity`, and of the Δr samples it takes): one rigid solve each, about 7 s at
/// the limit on one core (0.7 ms per solve measured for S1002/UIC60), so that a call without
/// a cancellation hook stays short. EN 15302 curves need a few hundred (0.05 mm steps).
pub const MAX_CURVE_POINTS: usize = 10_000;

/// `OutOfRangeError` unless the length `n` of array `name` lies in [min, max].
pub(super) fn check_count(name: &str, n: usize, min: usize, max: usize) -> PyResult<()> {
    Count::from(n)
        .check(&format!("len({name})"), min, max)
        .map(|_| ())
}

/// Two numpy arrays of the same length, e.g. (s, gap) or (Y, Z).
pub(super) type Xy<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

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

/// A (right, left) pair as a Python tuple.
pub(super) fn pair(v: [f64; 2]) -> (f64, f64) {
    (v[0], v[1])
}
