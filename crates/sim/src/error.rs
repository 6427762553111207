//! Errors of the simulation: bad configuration (before the run starts) and a run that stops.

use wheelrail_core::error::{ContactError, Error as CoreError, ParamError};

/// A simulation error.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// A configuration parameter out of range.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// An unknown contact mode name.
    #[error("unknown contact mode {0:?}; valid modes: \"online\", \"offline\", \"hybrid\"")]
    UnknownMode(String),
    /// An unknown name for a string-valued option (`switching`, `seeding`, `table_exit`).
    #[error("unknown {option} {value:?}; valid values: {valid}")]
    UnknownOption {
        /// The option's name.
        option: &'static str,
        /// The value received.
        value: String,
        /// The valid values.
        valid: &'static str,
    },
    /// The wheelset left the contact table's axes with `ContactParams::table_exit = "error"`.
    #[error(
        "at t = {time} s the wheelset (y = {y} m, yaw = {yaw} rad) is outside the contact \
         table (y in [{y_min}, {y_max}] m, yaw in [{yaw_min}, {yaw_max}] rad)"
    )]
    OutsideTable {
        /// Simulation time \[s\].
        time: f64,
        /// Lateral shift \[m\].
        y: f64,
        /// Yaw angle \[rad\].
        yaw: f64,
        /// The table's lowest lateral shift \[m\].
        y_min: f64,
        /// The table's highest lateral shift \[m\].
        y_max: f64,
        /// The table's lowest yaw \[rad\].
        yaw_min: f64,
        /// The table's highest yaw \[rad\].
        yaw_max: f64,
    },
    /// A contact table that does not fit the model.
    #[error("contact table does not match the model: {0}")]
    TableMismatch(String),
    /// An error from the contact library (profiles, geometry, table, search).
    #[error(transparent)]
    Core(#[from] CoreError),
    /// A contact search that failed during the run.
    #[error("contact search failed at t = {time} s on the {side} wheel: {source}")]
    Contact {
        /// Simulation time \[s\].
        time: f64,
        /// `"right"` or `"left"`.
        side: &'static str,
        /// The failure.
        source: ContactError,
    },
    /// A state variable became NaN or infinite.
    #[error("state variable {variable} became {value} at t = {time} s")]
    NonFinite {
        /// Simulation time \[s\].
        time: f64,
        /// Name and unit of the variable.
        variable: &'static str,
        /// Its value.
        value: f64,
    },
    /// A state variable left its plausible range (the run diverged).
    #[error(
        "state variable {variable} = {value} exceeds its limit {limit} at t = {time} s (runaway)"
    )]
    Runaway {
        /// Simulation time \[s\].
        time: f64,
        /// Name and unit of the variable.
        variable: &'static str,
        /// Its value.
        value: f64,
        /// The limit.
        limit: f64,
    },
    /// The adaptive integrator needed a step below its minimum.
    #[error("step size {dt} s fell below the minimum {min_dt} s at t = {time} s")]
    StepTooSmall {
        /// Simulation time \[s\].
        time: f64,
        /// Step tried \[s\].
        dt: f64,
        /// Minimum \[s\].
        min_dt: f64,
    },
    /// A run that would need more steps or samples than its configured limit (checked before
    /// the run starts; nothing is allocated).
    #[error(
        "{quantity} = {value} exceeds the limit {limit} ({setting}); \
         shorten t_end, enlarge the step or output interval, or raise the limit"
    )]
    Limit {
        /// What was counted, e.g. `"samples ceil(t_end / output_dt) + 1"`.
        quantity: &'static str,
        /// The count the run would need.
        value: f64,
        /// The limit.
        limit: f64,
        /// The setting that holds the limit, e.g. `"SimConfig.max_samples"`.
        setting: &'static str,
    },
    /// An adaptive run that reached its step limit (accepted plus rejected steps).
    #[error(
        "the run took {steps} steps (accepted and rejected) by t = {time} s, the limit \
         SimConfig.max_steps = {limit}; loosen the tolerances or raise the limit"
    )]
    StepLimit {
        /// Simulation time reached \[s\].
        time: f64,
        /// Steps taken.
        steps: u64,
        /// The limit.
        limit: u64,
    },
    /// The run was stopped through its [`CancelFlag`](wheelrail_core::CancelFlag).
    #[error("run interrupted at t = {time} s")]
    Interrupted {
        /// Simulation time reached \[s\].
        time: f64,
    },
    /// Writing or reading a results file failed.
    #[error("results file {path}: {message}")]
    File {
        /// Path.
        path: String,
        /// What went wrong.
        message: String,
    },
}

impl From<ContactError> for SimError {
    fn from(e: ContactError) -> Self {
        SimError::Core(CoreError::Contact(e))
    }
}

impl From<wheelrail_core::ProfileError> for SimError {
    fn from(e: wheelrail_core::ProfileError) -> Self {
        SimError::Core(CoreError::Profile(e))
    }
}

impl From<wheelrail_core::TableError> for SimError {
    fn from(e: wheelrail_core::TableError) -> Self {
        SimError::Core(CoreError::Table(e))
    }
}
