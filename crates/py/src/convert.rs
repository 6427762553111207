//! Strings from Python to the core's enums, in one place: every option parses through its
//! core `FromStr` (surrounding blanks and case ignored), so that every bad string raises the
//! same `OutOfRangeError` naming the option, the value and the valid names.

use std::str::FromStr;

use pyo3::PyResult;
use wheelrail_core::NameError;

use crate::errors::PyWrError;

/// `value` as the enum `T` (a side, a mode, a creep-model option, a unit, ...).
pub(crate) fn parse<T: FromStr<Err = NameError>>(value: &str) -> PyResult<T> {
    value
        .parse::<T>()
        .map_err(|e| PyWrError(wheelrail_core::Error::Name(e)).into())
}
