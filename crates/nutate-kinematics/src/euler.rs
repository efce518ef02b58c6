//! The twelve Euler-angle sequences: DCM from angles and the kinematic matrix relating angle
//! rates to angular velocity, generic over [`Real`].
//!
//! # Convention
//! A sequence `a1-a2-a3` (e.g. 3-2-1) means: rotate about axis `a1` of the start frame A by the
//! first angle θ1, then about the *new* axis `a2` by θ2, then about the newest axis `a3` by θ3,
//! arriving at frame B. Rotations are passive (frame rotations, see [`crate::rotation`]), so
//!
//! ```text
//! C_BA = R_a3(θ3) R_a2(θ2) R_a1(θ1),        e.g. 3-2-1:  C = R1(θ3) R2(θ2) R3(θ1)
//! ```
//!
//! The paper writes its 3-2-1 angles with the axis as subscript in the order applied,
//! `(α3, α2, α1)`, so `angles = [α3, α2, α1]` and `C = R1(α1) R2(α2) R3(α3)`.
//!
//! The angular velocity ω of B relative to A, expressed in B, satisfies `Ċ_BA = −[ω×] C_BA` and
//!
//! ```text
//! ω = K(θ) θ̇,   K = [ R_a3(θ3) R_a2(θ2) e_a1 | R_a3(θ3) e_a2 | e_a3 ].
//! ```
//!
//! `det K = ±cos θ2` for the six Tait-Bryan sequences and `±sin θ2` for the six proper Euler
//! sequences: the rates cannot be recovered at θ2 = ±π/2 (Tait-Bryan) or θ2 ∈ {0, π} (proper),
//! the gimbal lock.

use crate::error::{KinematicsError, Result};
use crate::rotation::{Axis, check_finite, sequence_dcm, sequence_rate_columns};
use crate::scalar::Real;
use nalgebra::{Matrix3, Vector3};

/// One of the twelve Euler-angle sequences, named by its axes in the order applied.
///
/// `S321` is the 3-2-1 (yaw-pitch-roll) sequence of the paper. Serialized as `"3-2-1"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum EulerSequence {
    /// Tait-Bryan 1-2-3.
    S123,
    /// Tait-Bryan 1-3-2.
    S132,
    /// Tait-Bryan 2-1-3.
    S213,
    /// Tait-Bryan 2-3-1.
    S231,
    /// Tait-Bryan 3-1-2.
    S312,
    /// Tait-Bryan 3-2-1 (the paper's sequence).
    S321,
    /// Proper Euler 1-2-1.
    S121,
    /// Proper Euler 1-3-1.
    S131,
    /// Proper Euler 2-1-2.
    S212,
    /// Proper Euler 2-3-2.
    S232,
    /// Proper Euler 3-1-3 (the classical precession-nutation-spin sequence).
    S313,
    /// Proper Euler 3-2-3.
    S323,
}

/// Smallest accepted `|det K|` (dimensionless) when solving `θ̇ = K⁻¹ ω`.
///
/// At `|det K| = 1e-9` the rates are amplified by ~1e9, so a round-off error of 1e-16 in ω
/// already gives ~1e-7 relative error in the rates; closer to gimbal lock they are meaningless.
pub const KINEMATIC_SINGULARITY_TOLERANCE: f64 = 1e-9;

impl EulerSequence {
    /// All twelve sequences: the six Tait-Bryan first, then the six proper Euler.
    pub const ALL: [Self; 12] = [
        Self::S123,
        Self::S132,
        Self::S213,
        Self::S231,
        Self::S312,
        Self::S321,
        Self::S121,
        Self::S131,
        Self::S212,
        Self::S232,
        Self::S313,
        Self::S323,
    ];

    /// The rotation axes in the order applied, `[a1, a2, a3]`.
    #[must_use]
    pub const fn axes(self) -> [Axis; 3] {
        use Axis::{One, Three, Two};
        match self {
            Self::S123 => [One, Two, Three],
            Self::S132 => [One, Three, Two],
            Self::S213 => [Two, One, Three],
            Self::S231 => [Two, Three, One],
            Self::S312 => [Three, One, Two],
            Self::S321 => [Three, Two, One],
            Self::S121 => [One, Two, One],
            Self::S131 => [One, Three, One],
            Self::S212 => [Two, One, Two],
            Self::S232 => [Two, Three, Two],
            Self::S313 => [Three, One, Three],
            Self::S323 => [Three, Two, Three],
        }
    }

    /// Whether this is a proper Euler sequence (first and last axes equal); otherwise Tait-Bryan.
    #[must_use]
    pub const fn is_proper(self) -> bool {
        let [a1, _, a3] = self.axes();
        a1.index() == a3.index()
    }

    /// The elementary rotations `[(a1, θ1), (a2, θ2), (a3, θ3)]` of this sequence (rad).
    #[must_use]
    pub fn steps<S: Real>(self, angles: &[S; 3]) -> [(Axis, S); 3] {
        let [a1, a2, a3] = self.axes();
        [
            (a1, angles[0].clone()),
            (a2, angles[1].clone()),
            (a3, angles[2].clone()),
        ]
    }

    /// The direction cosine matrix `C_BA = R_a3(θ3) R_a2(θ2) R_a1(θ1)` for `angles = [θ1, θ2, θ3]`
    /// (rad).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] if an angle's nominal value is not finite.
    pub fn dcm<S: Real>(self, angles: &[S; 3]) -> Result<Matrix3<S>> {
        check_finite("angle", angles)?;
        Ok(self.dcm_unchecked(angles))
    }

    /// [`Self::dcm`] without the finiteness check (non-finite input propagates).
    #[must_use]
    pub fn dcm_unchecked<S: Real>(self, angles: &[S; 3]) -> Matrix3<S> {
        sequence_dcm(&self.steps(angles))
    }

    /// The kinematic matrix `K(θ)` (dimensionless) with `ω = K θ̇`, ω the angular velocity of
    /// the rotated frame B relative to the start frame A, expressed in B (rad/s for θ̇ in rad/s).
    ///
    /// Independent of θ1. See the module documentation for the columns.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] if an angle's nominal value is not finite.
    pub fn kinematic_matrix<S: Real>(self, angles: &[S; 3]) -> Result<Matrix3<S>> {
        check_finite("angle", angles)?;
        Ok(Matrix3::from_columns(&sequence_rate_columns(
            &self.steps(angles),
        )))
    }

    /// The angular velocity of B relative to A, expressed in B (rad/s): `ω = K(θ) θ̇` for angles
    /// θ (rad) and rates θ̇ (rad/s).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] if an angle or rate is not finite.
    pub fn angular_velocity<S: Real>(self, angles: &[S; 3], rates: &[S; 3]) -> Result<Vector3<S>> {
        check_finite("rate", rates)?;
        let k = self.kinematic_matrix(angles)?;
        Ok(k * Vector3::new(rates[0].clone(), rates[1].clone(), rates[2].clone()))
    }

    /// The Euler-angle rates θ̇ (rad/s) producing the angular velocity `omega` (rad/s, expressed
    /// in the rotated frame B) at angles θ (rad): `θ̇ = K(θ)⁻¹ ω`.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] for non-finite input;
    /// [`KinematicsError::SingularKinematicMatrix`] when `|det K| ≤`
    /// [`KINEMATIC_SINGULARITY_TOLERANCE`] (gimbal lock).
    pub fn euler_rates(self, angles: &[f64; 3], omega: &Vector3<f64>) -> Result<[f64; 3]> {
        check_finite("angular velocity", omega.as_slice())?;
        let k = self.kinematic_matrix(angles)?;
        let determinant = k.determinant().abs();
        let singular = || KinematicsError::SingularKinematicMatrix {
            sequence: self,
            middle_angle: angles[1],
            determinant,
            tolerance: KINEMATIC_SINGULARITY_TOLERANCE,
        };
        if determinant <= KINEMATIC_SINGULARITY_TOLERANCE {
            return Err(singular());
        }
        let rates = k.lu().solve(omega).ok_or_else(singular)?;
        Ok([rates[0], rates[1], rates[2]])
    }
}

impl core::fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let [a, b, c] = self.axes();
        write!(f, "{}-{}-{}", a.number(), b.number(), c.number())
    }
}

impl core::str::FromStr for EulerSequence {
    type Err = String;

    /// Parses `"3-2-1"`, `"321"` or `"S321"`.
    fn from_str(s: &str) -> core::result::Result<Self, Self::Err> {
        let digits: String = s.chars().filter(char::is_ascii_digit).collect();
        Self::ALL
            .into_iter()
            .find(|q| q.to_string().replace('-', "") == digits)
            .ok_or_else(|| format!("unknown Euler sequence {s:?} (expected e.g. \"3-2-1\")"))
    }
}

impl TryFrom<String> for EulerSequence {
    type Error = String;
    fn try_from(s: String) -> core::result::Result<Self, Self::Error> {
        s.parse()
    }
}

impl From<EulerSequence> for String {
    fn from(q: EulerSequence) -> Self {
        q.to_string()
    }
}
