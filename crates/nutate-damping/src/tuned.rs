//! Closed-form theory of a pendulum damper on a symmetric gyrostat (checks and design aids).
//!
//! For a gyrostat with transverse inertia I (platform + rotor, about the system mass centre),
//! rotor momentum h and a damper particle m_d at distance L1 = (hinge distance + b_d) from the
//! mass centre along the spin axis, the complex transverse coordinates a = α1 + iα2,
//! δ = δ1 + iδ2 obey (derivation in `docs/damping.md`)
//!
//! ```text
//! (s − iω_N)(s² + 2ζω_d s + ω_d²) = ε s³,
//! ω_N = h/I′, I′ = I + m_d L1², ε = m_d L1²/I′, ω_d² = k_d/(m_d b_d²), ζ = c_d/(2 m_d ω_d).
//! ```
//!
//! With Cloutier's tuning ω_d = ω_N and small ε, s = iω_N(1 + x) with
//! 2x² − 2iζx − ε ≈ 0: both roots decay at ζω_N/2 for ζ < √(2ε), they coalesce at the
//! optimum ζ = √(2ε) with the best decay ω_N√(ε/2), and for ζ ≫ √(2ε) the slow root decays at
//! εω_N/(2ζ) = ε m_d ω_N²/c_d (the paper's c_d = 0.015 lb-s/ft lies in that regime).

use crate::DampingError;
use crate::error::{non_negative_damping, positive};
use nalgebra::{Complex, Matrix3};

/// Iteration cap of the bounded Schur solve (three-by-three: converges in a few dozen).
const SCHUR_MAX_ITERATIONS: usize = 10_000;

/// The two numbers that fix a tuned damper's behaviour on a symmetric gyrostat.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TunedDamperTheory {
    /// ω_N = h/I′ (rad/s) (sign: positive for spin along +a3).
    pub nutation_frequency: f64,
    /// ε = m_d L1²/I′ (dimensionless, in (0, 1)).
    pub mass_ratio: f64,
}

impl TunedDamperTheory {
    /// From the gyrostat's transverse inertia without the damper I (kg·m²), rotor momentum h
    /// (N·m·s), damper mass m_d (kg) and particle distance L1 (m) from the mass centre.
    ///
    /// # Errors
    /// Non-positive I, m_d; zero L1; zero or non-finite h ([`DampingError::Untunable`]).
    pub fn from_gyrostat(
        transverse_inertia: f64,
        angular_momentum: f64,
        damper_mass: f64,
        particle_distance: f64,
    ) -> Result<Self, DampingError> {
        let i = positive("transverse_inertia", transverse_inertia)?;
        let m = positive("damper_mass", damper_mass)?;
        let l = positive("particle_distance", particle_distance.abs())?;
        let i_prime = i + m * l * l;
        let w = angular_momentum / i_prime;
        if !(w.is_finite() && w != 0.0) {
            return Err(DampingError::Untunable {
                nutation_frequency: w,
            });
        }
        Ok(Self {
            nutation_frequency: w,
            mass_ratio: m * l * l / i_prime,
        })
    }

    /// The three roots s (1/s) of (s − iω_N)(s² + 2ζω_d s + ω_d²) − ε s³ for damper frequency
    /// ω_d (rad/s) and damping ratio ζ; the real model's other roots are their conjugates and a
    /// double zero.
    ///
    /// # Errors
    /// Invalid ω_d, ζ; a Schur iteration that does not converge.
    pub fn characteristic_roots(
        &self,
        damper_frequency: f64,
        damping_ratio: f64,
    ) -> Result<[Complex<f64>; 3], DampingError> {
        let wd = positive("damper_frequency", damper_frequency)?;
        let z = non_negative_damping("damping_ratio", damping_ratio)?;
        let eps = self.mass_ratio;
        let iw = Complex::new(0.0, self.nutation_frequency);
        // Monic coefficients of s³ + c2 s² + c1 s + c0 after division by (1 − ε).
        let lead = 1.0 - eps;
        let c2 = (Complex::from(2.0 * z * wd) - iw) / lead;
        let c1 = (Complex::from(wd * wd) - iw * (2.0 * z * wd)) / lead;
        let c0 = -(iw * (wd * wd)) / lead;
        let zero = Complex::new(0.0, 0.0);
        let one = Complex::new(1.0, 0.0);
        let companion = Matrix3::new(-c2, -c1, -c0, one, zero, zero, zero, one, zero);
        let schur = companion.try_schur(1e-15, SCHUR_MAX_ITERATIONS).ok_or(
            DampingError::InvalidParameter {
                field: "characteristic_roots".into(),
                value: damping_ratio,
                constraint: "Schur iteration did not converge".into(),
            },
        )?;
        let t = schur.unpack().1;
        Ok([t[(0, 0)], t[(1, 1)], t[(2, 2)]])
    }

    /// The decay rate (1/s) of the slowest nutation-damper root, −max Re s.
    ///
    /// # Errors
    /// As [`Self::characteristic_roots`].
    pub fn slowest_decay_rate(
        &self,
        damper_frequency: f64,
        damping_ratio: f64,
    ) -> Result<f64, DampingError> {
        let roots = self.characteristic_roots(damper_frequency, damping_ratio)?;
        Ok(-roots.iter().map(|r| r.re).fold(f64::NEG_INFINITY, f64::max))
    }

    /// Small-ε optimum damping ratio of the tuned damper, √(2ε).
    #[must_use]
    pub fn optimum_damping_ratio(&self) -> f64 {
        (2.0 * self.mass_ratio).sqrt()
    }

    /// Small-ε best decay rate of the tuned damper, |ω_N| √(ε/2) (1/s).
    #[must_use]
    pub fn best_decay_rate(&self) -> f64 {
        self.nutation_frequency.abs() * (0.5 * self.mass_ratio).sqrt()
    }

    /// Heavy-damping (ζ ≫ √(2ε)) decay rate of the tuned damper, ε|ω_N|/(2ζ) (1/s).
    #[must_use]
    pub fn heavy_damping_decay_rate(&self, damping_ratio: f64) -> f64 {
        self.mass_ratio * self.nutation_frequency.abs() / (2.0 * damping_ratio)
    }

    /// Light-damping (ζ ≪ √(2ε)) decay rate of both tuned hybrid modes, ζ|ω_N|/2 (1/s).
    #[must_use]
    pub fn light_damping_decay_rate(&self, damping_ratio: f64) -> f64 {
        0.5 * damping_ratio * self.nutation_frequency.abs()
    }

    /// First-order decay rate for a detuned or weak damper (1/s):
    /// 2εζω_d ω_N⁴ / [(ω_d² − ω_N²)² + (2ζω_d ω_N)²].
    #[must_use]
    pub fn detuned_decay_rate(&self, damper_frequency: f64, damping_ratio: f64) -> f64 {
        let (w, wd, z) = (self.nutation_frequency, damper_frequency, damping_ratio);
        let den = (wd * wd - w * w).powi(2) + (2.0 * z * wd * w).powi(2);
        2.0 * self.mass_ratio * z * wd * w.powi(4) / den
    }
}
