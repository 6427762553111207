//! Provenance of a table: the model it was built from (as JSON, see
//! [`model_json`](super::model_json)), a human-readable description and the program that
//! built it.

/// Where a table came from: the model it was built from and who built it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TableMeta {
    /// The profiles and parameters the table was built from, as JSON (opaque to the table;
    /// the caller serialises its wheelset/track model), so that a table can be checked
    /// against the inputs it claims.
    pub model_json: String,
    /// Human-readable summary, e.g. `"S1002 / UIC60 1:40, gauge 1.435 m, r0 0.46 m"`.
    pub description: String,
    /// Program and version that built the table, e.g. `"wheelrail-core 0.1.0"`.
    pub created_by: String,
}

impl TableMeta {
    /// Metadata with `created_by` set to this crate and its version.
    pub fn new(model_json: impl Into<String>, description: impl Into<String>) -> Self {
        Self {
            model_json: model_json.into(),
            description: description.into(),
            created_by: CREATED_BY.to_string(),
        }
    }
}

/// `"wheelrail-core <version>"`.
pub const CREATED_BY: &str = concat!("wheelrail-core ", env!("CARGO_PKG_VERSION"));
