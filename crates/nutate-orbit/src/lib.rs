//! Range-only orbit determination.
//!
//! (Scaffold: the crate's own issue fills this in.)
//!
//! ```
//! let _ = nutate_orbit::OdConfig::default();
//! ```

use serde::{Deserialize, Serialize};

/// Errors of this crate.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum OrbitError {
    /// A configuration or input parameter is outside its physical range.
    #[error("invalid parameter {field} = {value}: {constraint}")]
    InvalidParameter {
        /// Dotted name of the parameter.
        field: String,
        /// The offending value.
        value: f64,
        /// The constraint it violates.
        constraint: String,
    },
}

/// Configuration section of this crate (embedded default through [`Default`]).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OdConfig {}

impl OdConfig {
    /// Every problem of the section, each naming field, value and constraint.
    #[must_use]
    pub fn validate(&self) -> Vec<OrbitError> {
        Vec::new()
    }
}
