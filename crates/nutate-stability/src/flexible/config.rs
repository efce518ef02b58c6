//! The flexible-array section of the satellite configuration (`satellite.flexible`).

use crate::error::{StabilityError, invalid};
use nutate_modes::shapes::ModalData;
use nutate_modes::{ArrayConfig, ModeClass};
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

/// Structural damping ratios of individual wing modes (serde section
/// `satellite.flexible.mode_damping`), fraction of critical, per class and 1-based mode index:
/// `bending = [0.002, 0.004]` gives the first bending mode ζ = 0.2 % and the second 0.4 %.
/// A mode without an entry takes [`FlexibleConfig::damping_ratio`]; entries beyond the
/// retained mode count are unused (so one list serves (1,1,1) and (3,3,2) runs). Both wings
/// carry the same ζ for the same wing mode (the wings are identical structures), so the
/// symmetric and antisymmetric combinations of a wing mode share it.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModeDamping {
    /// ζ of bending modes 1, 2, … (fraction of critical).
    pub bending: Vec<f64>,
    /// ζ of twisting modes 1, 2, … (fraction of critical).
    pub twisting: Vec<f64>,
    /// ζ of lateral modes 1, 2, … (fraction of critical).
    pub lateral: Vec<f64>,
}

impl ModeDamping {
    /// The list of one class.
    #[must_use]
    pub fn class(&self, class: ModeClass) -> &[f64] {
        match class {
            ModeClass::Bending => &self.bending,
            ModeClass::Twisting => &self.twisting,
            ModeClass::Lateral => &self.lateral,
        }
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
    /// Structural damping ζ of every array mode without its own entry in `mode_damping`,
    /// fraction of critical (paper: 0 and 0.002).
    pub damping_ratio: f64,
    /// Per-mode structural damping overrides.
    pub mode_damping: ModeDamping,
}

impl Default for FlexibleConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            array: ArrayPreset::Low,
            custom: None,
            modes: ModeCounts::default(),
            damping_ratio: 0.0,
            mode_damping: ModeDamping::default(),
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
            mode_damping: ModeDamping::default(),
        }
    }

    /// ζ of wing mode `index` (1-based) of `class`: its `mode_damping` entry, else
    /// `damping_ratio` (fraction of critical).
    #[must_use]
    pub fn mode_damping_ratio(&self, class: ModeClass, index: usize) -> f64 {
        index
            .checked_sub(1)
            .and_then(|i| self.mode_damping.class(class).get(i).copied())
            .unwrap_or(self.damping_ratio)
    }

    /// ζ of each of the wing modes `wing` (in their order), by [`Self::mode_damping_ratio`].
    #[must_use]
    pub fn wing_damping_ratios(&self, wing: &[ModalData]) -> Vec<f64> {
        wing.iter()
            .map(|m| self.mode_damping_ratio(m.class, m.index))
            .collect()
    }

    /// The array the model uses, with the mode counts of this section.
    ///
    /// # Errors
    /// [`StabilityError::InvalidParameter`] for `custom` without an array.
    pub fn array_config(&self) -> Result<ArrayConfig, StabilityError> {
        let mut a = match self.array {
            ArrayPreset::Low => ArrayConfig::default(),
            ArrayPreset::High => ArrayConfig::high_frequency(),
            ArrayPreset::Custom => {
                self.custom
                    .clone()
                    .ok_or_else(|| StabilityError::InvalidSetting {
                        field: "satellite.flexible.custom".into(),
                        constraint: "array = \"custom\" needs a custom array section".into(),
                    })?
            }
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
        for class in ModeClass::ALL {
            for (i, &z) in self.mode_damping.class(class).iter().enumerate() {
                if !(z.is_finite() && z >= 0.0) {
                    out.push(invalid(
                        &format!("satellite.flexible.mode_damping.{}[{i}]", class.name()),
                        z,
                        "must be finite and >= 0",
                    ));
                }
            }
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
