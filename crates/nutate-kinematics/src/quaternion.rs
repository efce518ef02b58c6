//! Quaternions (nalgebra's [`UnitQuaternion`]) and their conversions to and from DCMs and Euler
//! angles.
//!
//! # Convention
//! The quaternion `q_BA` of frame B relative to frame A is the nalgebra unit quaternion whose
//! (active) rotation carries A's basis vectors onto B's, so that
//!
//! ```text
//! C_BA = R(q_BA)ᵀ,      q_CA = q_BA * q_CB   (because C_CA = C_CB C_BA).
//! ```
//!
//! E.g. a frame rotation by θ about axis 3 is `UnitQuaternion::from_axis_angle(&Vector3::z_axis(),
//! θ)` and its DCM is [`crate::rot3`]`(θ)`. `q` and `−q` give the same DCM; conversions from a DCM
//! return the one with non-negative scalar part.

use crate::error::{KinematicsError, Result};
use crate::euler::EulerSequence;
use crate::extract::EulerDecomposition;
use crate::rotation::{check_finite, validate_dcm};
use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion};

/// Largest accepted `|‖q‖ − 1|` for a quaternion offered as a unit quaternion.
///
/// 1e-9, the same margin as [`crate::DCM_TOLERANCE`]: a unit quaternion stored with ten
/// significant digits passes; anything else is not a rotation and is rejected rather than
/// silently normalised.
pub const UNIT_QUATERNION_TOLERANCE: f64 = 1e-9;

/// Validates a quaternion `w + x i + y j + z k` (dimensionless) as a rotation and renormalises
/// it to round-off.
///
/// # Errors
/// [`KinematicsError::NonFinite`] for a non-finite component;
/// [`KinematicsError::NonUnitQuaternion`] if `|‖q‖ − 1| >` [`UNIT_QUATERNION_TOLERANCE`].
pub fn unit_quaternion(q: &Quaternion<f64>) -> Result<UnitQuaternion<f64>> {
    check_finite("quaternion", &[q.w, q.i, q.j, q.k])?;
    let norm = q.norm();
    if (norm - 1.0).abs() > UNIT_QUATERNION_TOLERANCE {
        return Err(KinematicsError::NonUnitQuaternion {
            norm,
            tolerance: UNIT_QUATERNION_TOLERANCE,
        });
    }
    Ok(UnitQuaternion::from_quaternion(*q))
}

/// The DCM `C_BA` of the quaternion `q_BA` (dimensionless).
#[must_use]
pub fn dcm_from_quaternion(q: &UnitQuaternion<f64>) -> Matrix3<f64> {
    q.to_rotation_matrix().matrix().transpose()
}

/// The quaternion `q_BA` (non-negative scalar part) of the DCM `C_BA`.
///
/// # Errors
/// [`KinematicsError::NonOrthonormal`] if `c` is not a proper rotation within
/// [`crate::DCM_TOLERANCE`].
pub fn quaternion_from_dcm(c: &Matrix3<f64>) -> Result<UnitQuaternion<f64>> {
    validate_dcm(c)?;
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(c.transpose()));
    Ok(if q.w < 0.0 {
        UnitQuaternion::new_unchecked(-q.into_inner())
    } else {
        q
    })
}

/// Composes quaternions: `q_CA` from `q_CB` (C relative to B) and `q_BA` (B relative to A),
/// matching `C_CA = C_CB C_BA`.
#[must_use]
pub fn compose_quaternions(
    q_cb: &UnitQuaternion<f64>,
    q_ba: &UnitQuaternion<f64>,
) -> UnitQuaternion<f64> {
    q_ba * q_cb
}

impl EulerSequence {
    /// The quaternion `q_BA` of Euler angles `[θ1, θ2, θ3]` (rad) of this sequence.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] for a non-finite angle.
    pub fn quaternion(self, angles: &[f64; 3]) -> Result<UnitQuaternion<f64>> {
        check_finite("angle", angles)?;
        let [a1, a2, a3] = self.axes();
        let q = |axis: crate::Axis, angle: f64| {
            UnitQuaternion::from_axis_angle(
                &nalgebra::Unit::new_unchecked(axis.unit_vector()),
                angle,
            )
        };
        // q_BA = q1 * q2 * q3: first rotation outermost (active composition order).
        Ok(q(a1, angles[0]) * q(a2, angles[1]) * q(a3, angles[2]))
    }

    /// Euler angles of this sequence from the quaternion `q_BA` (via its DCM; same ranges and
    /// gimbal-lock convention as [`EulerSequence::angles_from_dcm`]).
    ///
    /// # Errors
    /// Never for a genuine unit quaternion; [`KinematicsError::NonOrthonormal`] if `q` was built
    /// unchecked from a non-unit quaternion.
    pub fn angles_from_quaternion(self, q: &UnitQuaternion<f64>) -> Result<EulerDecomposition> {
        self.angles_from_dcm(&dcm_from_quaternion(q))
    }
}
