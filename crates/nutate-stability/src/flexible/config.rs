//! The flexible-array section of the satellite configuration (`satellite.flexible`).

use crate::error::{StabilityError, invalid};
use nutate_modes::ArrayConfig;
use serde::{Deserialize, Serialize};

/// Which array the flexible model uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ArrayPreset {
    /// The paper's low-frequency array (Fig. 6 caption: bending 0.513, twisting 0.542,
    /// lateral 4.52 Hz first modes), as calibrated by `nutate-modes` (`ArrayConfig::default`).
    #[default]
    Low,
    /// The paper's high-frequency array (1.026 / 1.084 / 8.375 Hz first modes),
    /// `ArrayConfig::high_frequency`.
    High,
    /// The explicit array of [`FlexibleConfig::custom`].
    Custom,
}

/// Number of retained fixed-base modes per class and per wing: (n_bend, n_twist, n_lat), the
/// paper's "(2,2,1)" notation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModeCounts {
    /// Bending modes ε (out of plane, uniform across the width).
    pub bending: usize,
    /// Twisting modes μ (rotation about the wing centreline).
    pub twisting: usize,
    /// Lateral modes ν (in the array plane).
    pub lateral: usize,
}

impl Default for ModeCounts {
    fn default() -> Self {
        Self::new(1, 1, 1)
    }
}

impl ModeCounts {
    /// (n_bend, n_twist, n_lat).
    #[must_use]
    pub const fn new(bending: usize, twisting: usize, lateral: usize) -> Self {
        Self {
            bending,
            twisting,
            lateral,
        }
    }

    /// The paper's label, e.g. `"(2,2,1)"`.
    #[must_use]
    pub fn label(&self) -> String {
        format!("({},{},{})", self.bending, self.twisting, self.lateral)
    }
}

/// The flexible solar array (serde section `satellite.flexible`). `Default`: disabled (the
/// rigid array of `satellite.arrays`), low-frequency array, (1,1,1) modes, 0 % damping.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FlexibleConfig {
    /// Whether the array modes enter the model (hybrid coordinates). When enabled the rigid
    /// wing geometry of `satellite.arrays` is replaced by the modes array's (length, width,
    /// densities, tip mass), so that rigid and flexible models carry the same wing.
    pub enabled: bool,
    /// Which array.
    pub array: ArrayPreset,
    /// The explicit array for [`ArrayPreset::Custom`] (its own mode counts are ignored).
    pub custom: Option<ArrayConfig>,
    /// Modes per class and wing.
    pub modes: ModeCounts,
    /// Structural damping ζ of every array mode, fraction of critical (paper: 0 and 0.002).
    pub damping_ratio: f64,
}

impl Default for FlexibleConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            array: ArrayPreset::Low,
            custom: None,
            modes: ModeCounts::default(),
            damping_ratio: 0.0,
        }
    }
}

/// Largest number of modes per class accepted (keeps the state matrix small).
pub const MAX_MODES_PER_CLASS: usize = 20;

impl FlexibleConfig {
    /// An enabled configuration for a preset, mode counts and damping ratio.
    #[must_use]
    pub fn new(array: ArrayPreset, modes: ModeCounts, damping_ratio: f64) -> Self {
        Self {
            enabled: true,
            array,
            custom: None,
            modes,
            damping_ratio,
        }
    }

    /// The array the model uses, with the mode counts of this section.
    ///
    /// # Errors
    /// [`StabilityError::InvalidParameter`] for `custom` without an array.
    pub fn array_config(&self) -> Result<ArrayConfig, StabilityError> {
        let mut a = match self.array {
            ArrayPreset::Low => ArrayConfig::default(),
            ArrayPreset::High => ArrayConfig::high_frequency(),
            ArrayPreset::Custom => self.custom.clone().ok_or_else(|| {
                invalid(
                    "satellite.flexible.custom",
                    f64::NAN,
                    "array = \"custom\" needs a custom array section",
                )
            })?,
        };
        a.bending_modes = self.modes.bending;
        a.twisting_modes = self.modes.twisting;
        a.lateral_modes = self.modes.lateral;
        Ok(a)
    }

    /// Every problem of the section, each naming field and value.
    #[must_use]
    pub fn validate(&self) -> Vec<StabilityError> {
        let mut out = Vec::new();
        if !(self.damping_ratio.is_finite() && self.damping_ratio >= 0.0) {
            out.push(invalid(
                "satellite.flexible.damping_ratio",
                self.damping_ratio,
                "must be finite and >= 0",
            ));
        }
        let counts = [
            ("bending", self.modes.bending),
            ("twisting", self.modes.twisting),
            ("lateral", self.modes.lateral),
        ];
        for (name, n) in counts {
            if n > MAX_MODES_PER_CLASS {
                out.push(invalid(
                    &format!("satellite.flexible.modes.{name}"),
                    n as f64,
                    &format!("must be at most {MAX_MODES_PER_CLASS}"),
                ));
            }
        }
        if self.enabled {
            match self.array_config() {
                Err(e) => out.push(e),
                Ok(a) => {
                    // Zero counts are allowed here (a class left out); the modes crate needs ≥ 1
                    // per class only for the classes asked for.
                    let mut probe = a.clone();
                    probe.bending_modes = probe.bending_modes.max(1);
                    probe.twisting_modes = probe.twisting_modes.max(1);
                    probe.lateral_modes = probe.lateral_modes.max(1);
                    for e in probe.validate() {
                        out.push(StabilityError::Assembly(format!(
                            "satellite.flexible array: {e}"
                        )));
                    }
                }
            }
        }
        out
    }
}
