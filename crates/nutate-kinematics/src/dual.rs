//! Forward-mode dual numbers `a + b ε` (ε² = 0): a second [`Real`] scalar proving that the
//! rotation code is generic, and a cheap exact first derivative.
//!
//! Evaluating a generic function at `Dual::variable(x)` returns `f(x)` in [`Dual::re`] and
//! `f'(x)` in [`Dual::eps`], exact to round-off (no truncation error).

use crate::scalar::Real;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};
use num_traits::{One, Zero};

/// A dual number `re + eps·ε` with ε² = 0; `eps` carries the derivative with respect to the
/// seeded variable (units of `re` per unit of that variable).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Dual {
    /// The value.
    pub re: f64,
    /// The derivative (infinitesimal) part.
    pub eps: f64,
}

impl Dual {
    /// `re + eps·ε`.
    #[must_use]
    pub const fn new(re: f64, eps: f64) -> Self {
        Self { re, eps }
    }

    /// A constant (zero derivative).
    #[must_use]
    pub const fn constant(re: f64) -> Self {
        Self { re, eps: 0.0 }
    }

    /// The independent variable at `x`: derivative part 1.
    #[must_use]
    pub const fn variable(x: f64) -> Self {
        Self { re: x, eps: 1.0 }
    }
}

impl Add for Dual {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.eps + o.eps)
    }
}

impl Sub for Dual {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.eps - o.eps)
    }
}

impl Mul for Dual {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self::new(self.re * o.re, self.re * o.eps + self.eps * o.re)
    }
}

impl Div for Dual {
    type Output = Self;
    /// Quotient rule; a zero real part of the divisor gives a non-finite result, as for `f64`.
    fn div(self, o: Self) -> Self {
        Self::new(
            self.re / o.re,
            (self.eps * o.re - self.re * o.eps) / (o.re * o.re),
        )
    }
}

impl Neg for Dual {
    type Output = Self;
    fn neg(self) -> Self {
        Self::new(-self.re, -self.eps)
    }
}

impl AddAssign for Dual {
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl SubAssign for Dual {
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl MulAssign for Dual {
    fn mul_assign(&mut self, o: Self) {
        *self = *self * o;
    }
}

impl Zero for Dual {
    fn zero() -> Self {
        Self::constant(0.0)
    }
    fn is_zero(&self) -> bool {
        self.re == 0.0 && self.eps == 0.0
    }
}

impl One for Dual {
    fn one() -> Self {
        Self::constant(1.0)
    }
}

impl Real for Dual {
    fn from_f64(x: f64) -> Self {
        Self::constant(x)
    }
    fn value(&self) -> f64 {
        self.re
    }
    fn sin(&self) -> Self {
        Self::new(self.re.sin(), self.re.cos() * self.eps)
    }
    fn cos(&self) -> Self {
        Self::new(self.re.cos(), -self.re.sin() * self.eps)
    }
    /// `√re + eps/(2√re) ε`; non-finite derivative at `re = 0`, as the true derivative is.
    fn sqrt(&self) -> Self {
        let r = self.re.sqrt();
        Self::new(r, self.eps / (2.0 * r))
    }
}
