//! Python classes for profiles: `WheelProfile`, `RailProfile`, `ParametricWheel`,
//! `ParametricRail` (thin wrappers over `wheelrail_core::profile`).
//!
//! Evaluation is vectorised: a float in gives a float out; an array (or sequence) in gives a
//! numpy array of the same shape out. Every length is SI (m); only `from_file(units=...)` and
//! `to_csv(units=...)` take millimetres, and only when told.

//!
//! | file | what |
//! |---|---|
//! | `shared` | argument conversion, vectorised evaluation, spline fitting, the methods both classes share |
//! | `wheel` | `WheelProfile` |
//! | `rail` | `RailProfile` |
//! | `parametric` | `ParametricWheel`, `ParametricRail` |

use pyo3::prelude::*;

#[macro_use]
mod shared;
mod parametric;
mod rail;
mod wheel;

pub use parametric::{PyParametricRail, PyParametricWheel};
pub use rail::PyRailProfile;
pub use shared::MAX_PARAMETER;
pub use wheel::PyWheelProfile;

/// Registers the profile classes in the extension module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyWheelProfile>()?;
    m.add_class::<PyRailProfile>()?;
    m.add_class::<PyParametricWheel>()?;
    m.add_class::<PyParametricRail>()?;
    Ok(())
}
