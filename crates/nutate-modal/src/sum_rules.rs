//! The effective-mass sum rules of fixed-base modes (Craig & Kurdila, *Fundamentals of
//! Structural Dynamics*, 2nd ed., §17.5 on modal effective mass; Likins' hybrid-coordinate
//! integrals). A rigid motion of the clamped structure, a unit translation e (displacement e
//! at every point) or a unit rotation n (displacement n × r, rotation n), expanded in the
//! mass-orthogonal modes φ_i, has coefficients c_i = φ_iᵀ M u / m_i, which are P_i·e/m_i and
//! H_i·n/m_i. Bessel's inequality in the mass inner product then gives
//!
//! Σ_i (P_i·e)²/m_i ≤ eᵀ M e = m,   Σ_i (H_i·n)²/m_i ≤ nᵀ J_mount n,
//!
//! for every direction, i.e. Σ P_i P_iᵀ/m_i ≼ m𝟙 and Σ H_i H_iᵀ/m_i ≼ J_mount, with equality
//! (Parseval) when the modes span all mass-carrying degrees of freedom of a discrete model,
//! i.e. when all its modes are given and no mass sits on a clamped node. The share of m and
//! J that the retained modes carry is the effective-mass fraction.

use crate::error::{ModalFileError, SumRule};
use nalgebra::{Matrix3, SymmetricEigen};
use nutate_core::ModalData;
use serde::Serialize;

/// Relative tolerance of the sum rules: the excess (largest eigenvalue of
/// Σ P Pᵀ/m_i − m𝟙, or Σ H Hᵀ/m_i − J) may reach this fraction of m (or of the largest
/// principal moment of J) before the data are refused. A complete set whose shapes and mass
/// properties carry eight significant digits (a finite-element print) meets its sums to about
/// 1e-8 times the mode count; 1e-6 accepts that with margin for a thousand modes, and is
/// the mass-orthogonality tolerance of `nutate_core::SpinIntegrals::validate`. A real
/// inconsistency (a participation factor off by a few per cent in a mode that carries a
/// large share) is orders of magnitude larger.
pub const SUM_RULE_TOL: f64 = 1e-6;

/// One mode's effective mass and inertia: the diagonals of P_i P_iᵀ/m_i and H_i H_iᵀ/m_i.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeEffectiveMass {
    /// Mode name.
    pub name: String,
    /// P_{i,k}²/m_i for k = x, y, z (kg).
    pub translation: [f64; 3],
    /// H_{i,k}²/m_i for k = x, y, z (kg·m²).
    pub rotation: [f64; 3],
}

/// The sum-rule report of an appendage's modal data: what share of its mass and inertia
/// about the mount the retained modes carry, and how far the sums are from violating the
/// rules.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SumRuleReport {
    /// Appendage mass m (kg).
    pub mass: f64,
    /// Diagonal of the inertia about the mount, J_xx, J_yy, J_zz (kg·m²).
    pub inertia_diagonal: [f64; 3],
    /// Largest principal moment of the inertia about the mount (kg·m²): the scale of the
    /// rotational tolerance.
    pub inertia_max: f64,
    /// Σ_i P_{i,k}²/m_i / m for k = x, y, z: the translational effective-mass fractions
    /// (dimensionless, 1 for a complete set).
    pub translation_fraction: [f64; 3],
    /// Σ_i H_{i,k}²/m_i / J_kk for k = x, y, z: the rotational effective-inertia fractions
    /// (dimensionless; `None` where J_kk = 0, e.g. about the axis of a line of point masses).
    pub rotation_fraction: [Option<f64>; 3],
    /// Largest eigenvalue of Σ P_i P_iᵀ/m_i − m𝟙 (kg): ≤ 0 when the rule holds, ≈ 0 for a
    /// complete set.
    pub translation_excess: f64,
    /// Largest eigenvalue of Σ H_i H_iᵀ/m_i − J_mount (kg·m²).
    pub rotation_excess: f64,
    /// Largest eigenvalue of m𝟙 − Σ P_i P_iᵀ/m_i relative to m: the share of the mass the
    /// retained modes miss in the direction they represent worst (dimensionless; 0 for a
    /// complete set, > 0 when any mode that moves mass is left out).
    pub translation_missing: f64,
    /// Largest eigenvalue of J − Σ H_i H_iᵀ/m_i relative to the largest principal moment
    /// of J (dimensionless).
    pub rotation_missing: f64,
    /// The relative tolerance applied, [`SUM_RULE_TOL`].
    pub tolerance: f64,
    /// Each mode's effective mass and inertia.
    pub modes: Vec<ModeEffectiveMass>,
}

impl SumRuleReport {
    /// The sums of `data` (assumed validated: positive modal masses).
    #[must_use]
    pub fn of(data: &ModalData) -> Self {
        let mut tp = Matrix3::zeros();
        let mut th = Matrix3::zeros();
        let mut modes = Vec::with_capacity(data.modes.len());
        for m in &data.modes {
            let p = m.momentum * m.momentum.transpose() / m.modal_mass;
            let h = m.angular_momentum * m.angular_momentum.transpose() / m.modal_mass;
            tp += p;
            th += h;
            modes.push(ModeEffectiveMass {
                name: m.name.clone(),
                translation: [p[(0, 0)], p[(1, 1)], p[(2, 2)]],
                rotation: [h[(0, 0)], h[(1, 1)], h[(2, 2)]],
            });
        }
        let j = &data.inertia;
        let j_max = SymmetricEigen::new(*j).eigenvalues.max().max(0.0);
        let dp = SymmetricEigen::new(tp - Matrix3::identity() * data.mass).eigenvalues;
        let dh = SymmetricEigen::new(th - j).eigenvalues;
        Self {
            mass: data.mass,
            inertia_diagonal: [j[(0, 0)], j[(1, 1)], j[(2, 2)]],
            inertia_max: j_max,
            translation_fraction: std::array::from_fn(|k| tp[(k, k)] / data.mass),
            rotation_fraction: std::array::from_fn(|k| {
                (j[(k, k)] > 0.0).then(|| th[(k, k)] / j[(k, k)])
            }),
            translation_excess: dp.max(),
            rotation_excess: dh.max(),
            translation_missing: -dp.min() / data.mass,
            rotation_missing: if j_max > 0.0 { -dh.min() / j_max } else { 0.0 },
            tolerance: SUM_RULE_TOL,
            modes,
        }
    }

    /// `Ok` when both rules hold within [`SUM_RULE_TOL`] (of m, and of the largest principal
    /// moment of J).
    ///
    /// # Errors
    /// [`ModalFileError::SumRule`] naming `appendage`, the rule and the excess.
    pub fn check(&self, appendage: &str) -> Result<(), ModalFileError> {
        let rules = [
            (
                SumRule::Translation,
                self.translation_excess,
                self.mass,
                "kg",
            ),
            (
                SumRule::Rotation,
                self.rotation_excess,
                self.inertia_max,
                "kg m^2",
            ),
        ];
        for (rule, excess, scale, unit) in rules {
            let tolerance = SUM_RULE_TOL * scale;
            if excess > tolerance {
                return Err(ModalFileError::SumRule {
                    appendage: appendage.into(),
                    rule,
                    excess,
                    tolerance,
                    unit,
                });
            }
        }
        Ok(())
    }
}
