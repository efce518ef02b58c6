//! Appendage structural damping: linear viscous damping ζ_i of critical per fixed-base mode.
//!
//! A modal coordinate η_i of modal mass m_i [kg·m² or kg, per the mode normalisation] and
//! fixed-base natural frequency ω_i (rad/s) receives `Q_ηi = −2 ζ_i ω_i m_i η̇_i`. The paper's
//! cases are ζ = 0 (Fig. 8) and ζ = 0.002, "0.2 % critical" (Fig. 9); it warns that the linear
//! viscous model is not an accurate statement of array damping mechanisms.

use crate::DampingError;
use crate::dissipator::{Dissipator, rayleigh_power_factor};
use crate::error::{non_negative_damping, positive};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// Appendage damping parameters (serde section of the satellite configuration).
///
/// `Default`: ζ = 0 for every mode (the paper's undamped flexible case, Fig. 8); set
/// `damping_ratio = 0.002` for Fig. 9.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModalDampingConfig {
    /// ζ for every mode without its own entry in `per_mode` (fraction of critical, ≥ 0).
    pub damping_ratio: f64,
    /// ζ_i of the first modes, in the order of the appendage's mode list (overrides).
    pub per_mode: Vec<f64>,
}

impl ModalDampingConfig {
    /// Every problem of the section, each naming field and value.
    #[must_use]
    pub fn validate(&self) -> Vec<DampingError> {
        std::iter::once(non_negative_damping(
            "modal.damping_ratio",
            self.damping_ratio,
        ))
        .chain(
            self.per_mode
                .iter()
                .enumerate()
                .map(|(i, z)| non_negative_damping(&format!("modal.per_mode[{i}]"), *z)),
        )
        .filter_map(Result::err)
        .collect()
    }

    /// ζ of mode `index` (0-based).
    #[must_use]
    pub fn ratio(&self, index: usize) -> f64 {
        self.per_mode
            .get(index)
            .copied()
            .unwrap_or(self.damping_ratio)
    }

    /// The damper for modes named `names` with modal masses and natural frequencies (rad/s).
    ///
    /// # Errors
    /// Invalid ratios, non-positive masses or negative frequencies, unequal lengths.
    pub fn damper(
        &self,
        names: &[&str],
        modal_masses: &[f64],
        frequencies: &[f64],
    ) -> Result<ModalDamper, DampingError> {
        if let Some(e) = self.validate().into_iter().next() {
            return Err(e);
        }
        let ratios: Vec<f64> = (0..names.len()).map(|i| self.ratio(i)).collect();
        ModalDamper::new(names, modal_masses, frequencies, &ratios)
    }
}

/// Modal viscous damping D = diag(2 ζ_i ω_i m_i) on appendage coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalDamper {
    names: Vec<String>,
    coefficients: Vec<f64>,
}

impl ModalDamper {
    /// From names, modal masses m_i (> 0), fixed-base frequencies ω_i (rad/s) (≥ 0) and
    /// damping ratios ζ_i (≥ 0), all of one length.
    ///
    /// # Errors
    /// Invalid values or unequal lengths.
    pub fn new(
        names: &[&str],
        modal_masses: &[f64],
        frequencies: &[f64],
        ratios: &[f64],
    ) -> Result<Self, DampingError> {
        let n = names.len();
        for (what, len) in [
            ("modal_masses", modal_masses.len()),
            ("frequencies", frequencies.len()),
            ("ratios", ratios.len()),
        ] {
            if len != n {
                return Err(DampingError::DimensionMismatch {
                    what: what.into(),
                    expected: n,
                    got: len,
                });
            }
        }
        let mut coefficients = Vec::with_capacity(n);
        for i in 0..n {
            let m = positive(&format!("modal_masses[{i}]"), modal_masses[i])?;
            let w = non_negative_damping(&format!("frequencies[{i}]"), frequencies[i])?;
            let z = non_negative_damping(&format!("ratios[{i}]"), ratios[i])?;
            coefficients.push(2.0 * z * w * m);
        }
        Ok(Self {
            names: names.iter().map(|s| (*s).to_string()).collect(),
            coefficients,
        })
    }

    /// The coefficients 2 ζ_i ω_i m_i (generalized force per modal rate).
    #[must_use]
    pub fn coefficients(&self) -> &[f64] {
        &self.coefficients
    }
}

impl Dissipator for ModalDamper {
    fn coordinates(&self) -> Vec<String> {
        self.names.clone()
    }
    fn damping_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(&self.coefficients))
    }
    fn circulatory_matrix(&self) -> DMatrix<f64> {
        let n = self.names.len();
        DMatrix::zeros(n, n)
    }
    fn power_factor(&self) -> DMatrix<f64> {
        rayleigh_power_factor(&self.damping_matrix())
    }
}
