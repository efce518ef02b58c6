//! Rigid-body kinematics for the dual-spin model: rotations, Euler sequences, the paper's frame
//! chain, angular velocity from Euler-angle rates, and inertia tensors.
//!
//! All rotation and angular-velocity code is generic over [`Real`], so that it runs on `f64`
//! and on the truncated-polynomial scalar of `nutate-lagrange` alike.
//!
//! ```
//! use nutate_kinematics::Real;
//! let x = 0.3_f64;
//! assert!((Real::sin(&x).powi(2) + Real::cos(&x).powi(2) - 1.0).abs() < 1e-15);
//! ```

mod dual;
mod error;
pub mod euler;
pub mod extract;
pub mod frames;
pub mod inertia;
pub mod mass;
pub mod quaternion;
pub mod rotation;
mod scalar;

pub use dual::Dual;
pub use error::{KinematicsError, Result};
pub use euler::{EulerSequence, KINEMATIC_SINGULARITY_TOLERANCE};
pub use extract::{EulerDecomposition, GIMBAL_LOCK_TOLERANCE, GimbalState};
pub use frames::{ArrayMountParent, ChainCoordinates, Frame, FrameChain};
pub use inertia::{INERTIA_TOLERANCE, InertiaTensor, PrincipalAxes};
pub use mass::MassProperties;
pub use quaternion::{
    UNIT_QUATERNION_TOLERANCE, compose_quaternions, dcm_from_quaternion, quaternion_from_dcm,
    unit_quaternion,
};
pub use rotation::{
    Axis, DCM_TOLERANCE, compose, frame_rotation, rot1, rot2, rot3, skew, validate_dcm,
};
pub use scalar::Real;
