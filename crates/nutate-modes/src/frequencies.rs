//! Public frequency API: the first n natural frequencies of each class.

use crate::class::ClassModel;
use crate::config::{ArrayConfig, ModeClass};
use crate::critical::check_class_below_critical;
use crate::error::{ModesError, invalid};
use serde::{Deserialize, Serialize};

/// Validates the array for one class: parameters, `n` in range, tension below that class's
/// critical tension.
pub(crate) fn check_class(
    a: &ArrayConfig,
    class: ModeClass,
    n: usize,
) -> Result<ClassModel, ModesError> {
    let mut problems = a.parameter_problems();
    if n == 0 || n > crate::MAX_MODES {
        problems.push(invalid(
            "n (modes requested)",
            n as f64,
            &format!("must be between 1 and {}", crate::MAX_MODES),
        ));
    }
    if let Some(e) = problems.into_iter().next() {
        return Err(e);
    }
    check_class_below_critical(a, class)?;
    Ok(ClassModel::new(a, class))
}

/// The first `n` natural frequencies of `class` in rad/s, ascending, each to 1e-12
/// relative, with none missed (Wittrick–Williams count). Any tension below the class's
/// critical tension is accepted.
///
/// # Errors
/// Invalid parameters, `n` = 0, tension at or above the class's critical tension.
pub fn natural_frequencies(
    a: &ArrayConfig,
    class: ModeClass,
    n: usize,
) -> Result<Vec<f64>, ModesError> {
    let m = check_class(a, class, n)?;
    crate::roots::first_frequencies(&m, n)
}

/// As [`natural_frequencies`], in Hz.
///
/// # Errors
/// As [`natural_frequencies`].
pub fn natural_frequencies_hz(
    a: &ArrayConfig,
    class: ModeClass,
    n: usize,
) -> Result<Vec<f64>, ModesError> {
    Ok(natural_frequencies(a, class, n)?
        .into_iter()
        .map(nutate_units::rad_s_to_hz)
        .collect())
}

/// Number of natural frequencies of `class` strictly below `omega` (rad/s): the
/// Wittrick–Williams count J(ω) = J_string + J_boom + s{K(ω)}.
///
/// # Errors
/// Invalid parameters or tension at or above the class's critical tension.
pub fn count_below(a: &ArrayConfig, class: ModeClass, omega: f64) -> Result<usize, ModesError> {
    let m = check_class(a, class, 1)?;
    if !(omega.is_finite() && omega >= 0.0) {
        return Err(invalid("omega", omega, "must be finite and >= 0"));
    }
    Ok(crate::dynamic::mode_count(&m, omega).total())
}

/// Frequencies of the three classes in Hz, as many per class as the configuration asks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ArrayFrequencies {
    /// Bending frequencies, Hz.
    pub bending: Vec<f64>,
    /// Twisting frequencies, Hz.
    pub twisting: Vec<f64>,
    /// Lateral frequencies, Hz.
    pub lateral: Vec<f64>,
}

/// The configured number of frequencies of every class, in Hz.
///
/// # Errors
/// Any problem [`ArrayConfig::validate`] reports, or a root-finding failure.
pub fn array_frequencies(a: &ArrayConfig) -> Result<ArrayFrequencies, ModesError> {
    a.check()?;
    Ok(ArrayFrequencies {
        bending: natural_frequencies_hz(a, ModeClass::Bending, a.bending_modes)?,
        twisting: natural_frequencies_hz(a, ModeClass::Twisting, a.twisting_modes)?,
        lateral: natural_frequencies_hz(a, ModeClass::Lateral, a.lateral_modes)?,
    })
}
