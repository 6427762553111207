//! Wheel/rail contact geometry analysis: the rigid-contact functions engineers read every day
//! (rolling radius difference, contact angles, roll, the contact-point map with its jumps, the
//! second-point gaps) over a list of lateral shifts, and the **equivalent conicity** of
//! EN 15302.
//!
//! | module | holds |
//! |---|---|
//! | [`curves`] | [`GeometryCurves`]: the rigid (Eq. 8) contact at every lateral shift |
//! | [`jump`] | [`ContactJump`]: contact-point jumps along the curves, located by bisection |
//! | [`conicity`] | [`EquivalentConicity`] by the EN 15302 Annex B method, [`ConicityParams`] |
//! | [`accuracy`] | [`table_accuracy`]: a contact table's interpolation against direct solves |

pub mod accuracy;
pub mod conicity;
pub mod curves;
pub mod jump;

pub use accuracy::{ACCURACY_POINTS, TableAccuracy, table_accuracy};
pub use conicity::{
    ConicityParams, EquivalentConicity, equivalent_conicities, equivalent_conicity,
    equivalent_conicity_from_delta_r,
};
pub use curves::{GeometryCurves, geometry_curves};
pub use jump::{ContactJump, JUMP_BISECTIONS, JUMP_REPORT_STEP, JUMP_THRESHOLD};

use crate::error::{ParamError, Result, ensure_param};

/// Checks a list of lateral shifts: non-empty, finite, strictly increasing, inside the rigid
/// solver's range.
fn check_shifts(y: &[f64]) -> Result<(), ParamError> {
    ensure_param(
        !y.is_empty(),
        "y (number of lateral shifts)",
        0.0,
        "at least one lateral shift",
    )?;
    for (i, &v) in y.iter().enumerate() {
        ensure_param(
            v.is_finite() && v.abs() < 0.1,
            "y",
            v,
            "finite lateral shifts in (-0.1, 0.1) m",
        )?;
        if i > 0 {
            ensure_param(
                v > y[i - 1],
                "y",
                v,
                "strictly increasing lateral shifts (this value does not exceed the one before it)",
            )?;
        }
    }
    Ok(())
}
