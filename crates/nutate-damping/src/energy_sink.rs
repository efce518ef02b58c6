//! Energy-sink estimates (Likins) and the rotor-damping stability rules of Eqs. 1–3.
//!
//! # Likins's energy sink
//! For a dual-spin body whose parts spin at Ω_k about the common axis, with total angular
//! momentum h and inertial nutation frequency λ, internal dissipation at the rate P_k ≥ 0 in
//! part k changes that part's axial momentum only; energy and momentum bookkeeping then give
//! the nutation-angle rate (small θ)
//!
//! ```text
//! θ̇ = Σ_k Ė_k / (h θ (λ − Ω_k)),   Ė_k = −P_k,
//! ```
//!
//! so nutation decays iff Σ_k Ė_k/(λ − Ω_k) < 0 and, with P_k ∝ θ², at the rate
//! σ = Σ_k P_k / (h θ² (λ − Ω_k)). A despun platform (Ω = 0) always helps; the rotor
//! (Ω = ω_s) helps iff λ > ω_s, i.e. R > 1 for a symmetric gyrostat. This is a first-order
//! (weak-damping) heuristic, to set beside eigenvalues, not to replace them.
//!
//! # Rotor-only damping rules for an asymmetric platform
//! Eq. 1 (energy sink with I_t = (I1+I2)/2, arithmetic mean), Eq. 2 (the paper's "rigorous"
//! geometric mean) and the first-order perturbation of the paper's own fuel model, which gives
//! the *harmonic* mean 2I1I2/(I1+I2) (derivation in `docs/damping.md`; verified by
//! eigenvalues in the tests). For I1 = I2 all three reduce to R = 1.

use crate::DampingError;
use crate::error::positive;
use serde::{Deserialize, Serialize};

/// The rigid nutation frequency of a gyrostat with a despun platform, Eq. 3:
/// ω_N = I_s ω_s/√(I1 I2) (rad/s), with I_s ω_s the rotor's spin momentum and I1, I2 the
/// system transverse inertias (kg·m²).
///
/// # Errors
/// Non-positive inertias, non-finite spin rate.
pub fn nutation_frequency(
    spin_inertia: f64,
    spin_rate: f64,
    i1: f64,
    i2: f64,
) -> Result<f64, DampingError> {
    positive("spin_inertia", spin_inertia)?;
    crate::error::finite("spin_rate", spin_rate)?;
    Ok(spin_inertia * spin_rate / geometric_mean(i1, i2)?)
}

/// The inertia ratio R = I_s/√(I1 I2) (dimensionless).
///
/// # Errors
/// Non-positive inertias.
pub fn inertia_ratio(spin_inertia: f64, i1: f64, i2: f64) -> Result<f64, DampingError> {
    Ok(positive("spin_inertia", spin_inertia)? / geometric_mean(i1, i2)?)
}

fn geometric_mean(i1: f64, i2: f64) -> Result<f64, DampingError> {
    Ok((positive("i1", i1)? * positive("i2", i2)?).sqrt())
}

/// One dissipating part for the energy-sink estimate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EnergySink {
    /// Cycle-mean dissipated power P_k ≥ 0 (W) at the nutation angle the estimate is made for
    /// (e.g. from [`crate::Dissipator::mean_power`]).
    pub power: f64,
    /// Spin rate Ω_k of the part about the common axis (rad/s) (0 for a despun platform).
    pub body_rate: f64,
}

/// Σ_k Ė_k/(λ − Ω_k) with Ė_k = −P_k (J/rad): negative means the nutation decays.
///
/// # Errors
/// [`DampingError::SingularEnergySink`] if λ equals some Ω_k; invalid powers.
pub fn likins_sum(lambda: f64, sinks: &[EnergySink]) -> Result<f64, DampingError> {
    crate::error::finite("lambda", lambda)?;
    let mut sum = 0.0;
    for s in sinks {
        crate::error::non_negative_damping("energy_sink.power", s.power)?;
        let d = lambda - s.body_rate;
        if !(d.is_finite() && d != 0.0) {
            return Err(DampingError::SingularEnergySink {
                lambda,
                body_rate: s.body_rate,
            });
        }
        sum -= s.power / d;
    }
    Ok(sum)
}

/// The energy-sink nutation decay rate σ = −Σ_k Ė_k / (h θ² (λ − Ω_k)) (1/s) (positive =
/// decay) for angular momentum h (N·m·s) and the nutation angle θ (rad) at which the powers
/// were evaluated.
///
/// # Errors
/// As [`likins_sum`]; non-positive h or θ.
pub fn likins_decay_rate(
    angular_momentum: f64,
    lambda: f64,
    nutation_angle: f64,
    sinks: &[EnergySink],
) -> Result<f64, DampingError> {
    positive("angular_momentum", angular_momentum)?;
    positive("nutation_angle", nutation_angle)?;
    Ok(-likins_sum(lambda, sinks)? / (angular_momentum * nutation_angle.powi(2)))
}

/// A rule for when rotor-only damping is stabilising (I_s above a mean of I1, I2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RotorDampingRule {
    /// Eq. 1, Likins's energy sink: I_s ≥ (I1 + I2)/2.
    ArithmeticMean,
    /// Eq. 2, the paper's "rigorous" rule: I_s ≥ √(I1 I2), i.e. R ≥ 1.
    GeometricMean,
    /// First-order perturbation of the paper's isotropic fuel-torque model:
    /// I_s ≥ 2 I1 I2/(I1 + I2).
    HarmonicMean,
}

impl RotorDampingRule {
    /// The critical rotor spin inertia (kg·m²) for transverse inertias I1, I2.
    ///
    /// # Errors
    /// Non-positive inertias.
    pub fn critical_spin_inertia(self, i1: f64, i2: f64) -> Result<f64, DampingError> {
        let g = geometric_mean(i1, i2)?;
        Ok(match self {
            Self::ArithmeticMean => 0.5 * (i1 + i2),
            Self::GeometricMean => g,
            Self::HarmonicMean => 2.0 * i1 * i2 / (i1 + i2),
        })
    }

    /// The critical inertia ratio R = I_s/√(I1 I2) of the rule.
    ///
    /// # Errors
    /// Non-positive inertias.
    pub fn critical_ratio(self, i1: f64, i2: f64) -> Result<f64, DampingError> {
        Ok(self.critical_spin_inertia(i1, i2)? / geometric_mean(i1, i2)?)
    }

    /// Whether rotor damping is stabilising by this rule (I_s > critical).
    ///
    /// # Errors
    /// Non-positive inertias.
    pub fn is_stabilising(self, spin_inertia: f64, i1: f64, i2: f64) -> Result<bool, DampingError> {
        Ok(spin_inertia > self.critical_spin_inertia(i1, i2)?)
    }
}

/// First-order growth rate (1/s) of the nutation of a gyrostat with a despun platform caused by
/// the rotor fuel of Eq. 12 in weak coupling (D_f ≪ fuel inertia × |ω_N − ω_s|):
///
/// σ_f = D_f [1/I_s − (I1 + I2)/(2 I1 I2)] = D_f (1/I_s − 1/I_h),  I_h = 2I1I2/(I1+I2),
///
/// which for I1 = I2 = I is (D_f/I)(1/R − 1). Here I_s = h_r/ω_s is the spin momentum carried
/// by the rotor *without* the (weakly coupled) fuel body divided by ω_s, and I1, I2 are the
/// transverse inertias without the fuel body's own rotational inertia (its mass as a point at
/// the tank centre is included). D_f = I_s1 c_f (N·m·s/rad). Positive = growth.
///
/// # Errors
/// Non-positive inertias, negative D_f.
pub fn fuel_growth_rate(
    d_f: f64,
    spin_inertia: f64,
    i1: f64,
    i2: f64,
) -> Result<f64, DampingError> {
    crate::error::non_negative_damping("d_f", d_f)?;
    let i_h = RotorDampingRule::HarmonicMean.critical_spin_inertia(i1, i2)?;
    Ok(d_f * (1.0 / positive("spin_inertia", spin_inertia)? - 1.0 / i_h))
}
