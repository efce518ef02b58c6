//! Euler angles from a direction cosine matrix (`f64`), for all twelve sequences, with the
//! gimbal lock handled explicitly.
//!
//! # Method
//! With `C = R_a3(θ3) R_a2(θ2) R_a1(θ1)`, axes `i = a1`, `j = a2`, and ε = ε_ijk the
//! Levi-Civita sign of the three distinct axes (`k` the axis other than `i`, `j`):
//!
//! * Tait-Bryan (`a3 = k`): `C_ki = ε sin θ2`, `C_kj = −ε cos θ2 sin θ1`, `C_kk = cos θ2 cos θ1`;
//!   θ2 ∈ [−π/2, π/2].
//! * proper Euler (`a3 = i`): `C_ii = cos θ2`, `C_ij = sin θ2 sin θ1`, `C_ik = −ε sin θ2 cos θ1`;
//!   θ2 ∈ [0, π].
//!
//! θ2 is taken from `atan2` of the row `a3` (accurate everywhere, unlike `asin`/`acos`), θ1 from
//! the same row, and θ3 from the well-conditioned column `j` of `M = C R_a1(θ1)ᵀ = R_a3(θ3)
//! R_a2(θ2)`, `M e_j = cos θ3 e_j − sin θ3 (e_a3 × e_j)`. Fitting θ3 to the θ1 actually
//! returned keeps the rebuilt DCM within round-off of the input even near gimbal lock, where θ1
//! alone is ill-conditioned.
//!
//! # Gimbal lock
//! When `|cos θ2|` (Tait-Bryan) or `|sin θ2|` (proper) is at most [`GIMBAL_LOCK_TOLERANCE`],
//! only θ1 ± θ3 is defined. The result then has **θ3 = 0** and θ1 carrying the whole rotation
//! about the (coincident) first and third axes, with [`GimbalState::Locked`]. The rebuilt DCM
//! equals the input to within the tolerance.

use crate::error::Result;
use crate::euler::EulerSequence;
use crate::rotation::{Axis, frame_rotation, validate_dcm};
use nalgebra::{Matrix3, Vector3};

/// `|cos θ2|` (Tait-Bryan) or `|sin θ2|` (proper Euler) at or below which the decomposition is
/// treated as gimbal-locked (dimensionless).
///
/// Setting θ3 = 0 there changes the rebuilt DCM by O(tolerance) = 1e-12, far below
/// [`crate::DCM_TOLERANCE`], while the regular branch stays well-conditioned down to it.
pub const GIMBAL_LOCK_TOLERANCE: f64 = 1e-12;

/// Whether an Euler decomposition was regular or at the gimbal lock.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
pub enum GimbalState {
    /// The three angles are unique (within the documented ranges).
    Regular,
    /// Gimbal lock: the first and third axes coincide; θ3 was set to 0 by convention.
    Locked,
}

/// Euler angles extracted from a DCM.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EulerDecomposition {
    /// `[θ1, θ2, θ3]`, rad. θ1, θ3 ∈ (−π, π]; θ2 ∈ [−π/2, π/2] (Tait-Bryan) or [0, π] (proper).
    pub angles: [f64; 3],
    /// Regular, or gimbal-locked with θ3 = 0.
    pub gimbal: GimbalState,
}

/// Levi-Civita sign of three distinct axes.
fn levi_civita(i: usize, j: usize, k: usize) -> f64 {
    if (j + 3 - i) % 3 == 1 && (k + 3 - j) % 3 == 1 {
        1.0
    } else {
        -1.0
    }
}

impl EulerSequence {
    /// Euler angles `[θ1, θ2, θ3]` (rad) of this sequence whose DCM is `c`
    /// (`C_BA = R_a3(θ3) R_a2(θ2) R_a1(θ1)`). See the module documentation for ranges and the
    /// gimbal-lock convention (θ3 = 0, flagged [`GimbalState::Locked`]).
    ///
    /// # Errors
    /// [`crate::KinematicsError::NonOrthonormal`] if `c` is not a proper rotation within
    /// [`crate::DCM_TOLERANCE`].
    pub fn angles_from_dcm(self, c: &Matrix3<f64>) -> Result<EulerDecomposition> {
        validate_dcm(c)?;
        let [a1, a2, a3] = self.axes();
        let (i, j) = (a1.index(), a2.index());
        let k = 3 - i - j;
        let eps = levi_civita(i, j, k);
        let (theta2, lock_measure, theta1_regular) = if self.is_proper() {
            let s2 = c[(i, j)].hypot(c[(i, k)]);
            let theta1 = c[(i, j)].atan2(-eps * c[(i, k)]);
            (s2.atan2(c[(i, i)]), s2, theta1)
        } else {
            let c2 = c[(k, j)].hypot(c[(k, k)]);
            let theta1 = (-eps * c[(k, j)]).atan2(c[(k, k)]);
            ((eps * c[(k, i)]).atan2(c2), c2, theta1)
        };
        if lock_measure <= GIMBAL_LOCK_TOLERANCE {
            // C = R_j(θ2) R_i(θ1): row j is e_jᵀ R_i(θ1) = cos θ1 e_j + ε sin θ1 e_k.
            let theta1 = (eps * c[(j, k)]).atan2(c[(j, j)]);
            return Ok(EulerDecomposition {
                angles: [theta1, theta2, 0.0],
                gimbal: GimbalState::Locked,
            });
        }
        let theta3 = third_angle(c, a1, a2, a3, theta1_regular);
        Ok(EulerDecomposition {
            angles: [theta1_regular, theta2, theta3],
            gimbal: GimbalState::Regular,
        })
    }
}

/// θ3 from column `a2` of `M = C R_a1(θ1)ᵀ = R_a3(θ3) R_a2(θ2)`.
fn third_angle(c: &Matrix3<f64>, a1: Axis, a2: Axis, a3: Axis, theta1: f64) -> f64 {
    let m_col = c * frame_rotation(a1, &theta1).transpose() * a2.unit_vector::<f64>();
    let e_j: Vector3<f64> = a2.unit_vector();
    let e_perp = a3.unit_vector::<f64>().cross(&e_j);
    (-e_perp.dot(&m_col)).atan2(e_j.dot(&m_col))
}
