//! The computations behind the `nutate` subcommands as library functions: the command line
//! (`src/cli`) and the Python package (`python/`) call the same functions with the same
//! inputs, so they give the same answers to the bit.
//!
//! Each function takes the spacecraft description or the orbit-determination section of a
//! loaded configuration ([`load_checked`], [`from_json_checked`]) and returns the owning
//! crate's types and errors. What stays in `src/cli` is argument parsing, printing and file
//! writing.
//!
//! ```
//! let cfg = nutate::api::load_checked(None, &["satellite.spin_rate=9.65".into()])?;
//! let band = nutate::api::stability::boundary_cd(&cfg.spacecraft(), None, None)?;
//! assert!(band.stable_somewhere);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod linearize;
pub mod montecarlo;
pub mod od;
pub mod stability;
pub mod vary;
pub mod vehicle;
pub mod vehicle_stability;

use crate::config::{ConfigError, NutateConfig};
use std::path::Path;

/// The configuration as every subcommand reads it: `path` (TOML or JSON; the embedded
/// default when `None`), then the `--set` `overrides`, then the physical checks.
///
/// # Errors
/// Any [`ConfigError`]; [`ConfigError::Invalid`] lists every physical problem.
pub fn load_checked(
    path: Option<&Path>,
    overrides: &[String],
) -> Result<NutateConfig, ConfigError> {
    NutateConfig::load(path, overrides)?.checked()
}

/// As [`load_checked`] for a configuration given as JSON text (`origin` names it in
/// messages), e.g. a Python dict; missing fields take their defaults.
///
/// # Errors
/// Any [`ConfigError`].
pub fn from_json_checked(
    text: &str,
    origin: &str,
    overrides: &[String],
) -> Result<NutateConfig, ConfigError> {
    NutateConfig::from_text(text, false, origin)?
        .with_overrides(overrides)?
        .checked()
}
