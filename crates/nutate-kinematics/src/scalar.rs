//! The scalar abstraction shared by every generic rotation and angular-velocity routine.
//!
//! The same code must run on plain `f64` and on the truncated multivariate polynomial of
//! `nutate-lagrange`, so that rotation matrices of the paper's frame chain come out already
//! expanded to second order in the generalized coordinates. [`Real`] is the minimum that code
//! needs: ring arithmetic, division, `sin`, `cos`, `sqrt`, and access to the nominal
//! (constant) value, through which generic code may branch on the operating point only.

use core::ops::{Div, Neg};
use nalgebra::{ClosedAddAssign, ClosedMulAssign, ClosedSubAssign};
use num_traits::{One, Zero};

/// A real-number-like scalar: `f64`, a dual number, or a truncated power series.
///
/// Implementors must behave as a commutative ring with the elementary functions below
/// evaluated as Taylor expansions about [`Real::value`]. `Clone` rather than `Copy` so that
/// heap-backed series qualify.
pub trait Real:
    nalgebra::Scalar
    + Zero
    + One
    + ClosedAddAssign
    + ClosedSubAssign
    + ClosedMulAssign
    + Neg<Output = Self>
    + Div<Output = Self>
{
    /// Embeds a constant.
    fn from_f64(x: f64) -> Self;
    /// The nominal (constant-term) value.
    fn value(&self) -> f64;
    /// Sine.
    #[must_use]
    fn sin(&self) -> Self;
    /// Cosine.
    #[must_use]
    fn cos(&self) -> Self;
    /// Square root; the nominal value must be positive for a series.
    #[must_use]
    fn sqrt(&self) -> Self;
}

impl Real for f64 {
    fn from_f64(x: f64) -> Self {
        x
    }
    fn value(&self) -> f64 {
        *self
    }
    fn sin(&self) -> Self {
        f64::sin(*self)
    }
    fn cos(&self) -> Self {
        f64::cos(*self)
    }
    fn sqrt(&self) -> Self {
        f64::sqrt(*self)
    }
}
