//! [`Jet`]: a [`Series`] together with its total time derivative, so that velocities come out
//! of position code automatically.
//!
//! A jet is the pair `(f, ḟ)` where `ḟ = Σ ∂f/∂qᵢ q̇ᵢ + ∂f/∂t` along any motion. Arithmetic
//! follows the product and chain rules (`(fg)˙ = ḟg + fġ`, `(sin f)˙ = cos f · ḟ`, ...). Both
//! parts are second-order series; because truncation is a ring homomorphism, both are the exact
//! second-order expansions of the value and of the rate. A generalized coordinate enters as
//! `(q₀ + δq, δq̇)`, a spinning angle ψ = ω t + β as `(ω t + β₀ + δβ, ω + δβ̇)` and time itself
//! as `(t, 1)` — the only way explicit time dependence enters a model.

use crate::series::Series;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};
use num_traits::{One, Zero};
use nutate_kinematics::Real;

/// A second-order series and its total time derivative (units of the quantity, and per
/// second).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Jet {
    /// The value f (second-order series).
    pub value: Series,
    /// The total time derivative ḟ (second-order series).
    pub rate: Series,
}

impl Jet {
    /// A jet from its value and rate.
    #[must_use]
    pub const fn new(value: Series, rate: Series) -> Self {
        Self { value, rate }
    }

    /// A constant (zero rate).
    #[must_use]
    pub const fn constant(x: f64) -> Self {
        Self::new(Series::constant(x), Series::constant(0.0))
    }

    /// `self * k` for a plain number.
    #[must_use]
    pub fn scale(&self, k: f64) -> Self {
        Self::new(self.value.scale(k), self.rate.scale(k))
    }

    fn mul_ref(&self, o: &Self) -> Self {
        let value = &self.value * &o.value;
        let mut rate = &self.rate * &o.value;
        rate += &self.value * &o.rate;
        Self::new(value, rate)
    }
}

impl From<f64> for Jet {
    fn from(x: f64) -> Self {
        Self::constant(x)
    }
}

impl Add for Jet {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::new(self.value + o.value, self.rate + o.rate)
    }
}
impl Add<&Jet> for &Jet {
    type Output = Jet;
    fn add(self, o: &Jet) -> Jet {
        Jet::new(&self.value + &o.value, &self.rate + &o.rate)
    }
}
impl Sub for Jet {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self::new(self.value - o.value, self.rate - o.rate)
    }
}
impl Sub<&Jet> for &Jet {
    type Output = Jet;
    fn sub(self, o: &Jet) -> Jet {
        Jet::new(&self.value - &o.value, &self.rate - &o.rate)
    }
}
impl Mul for Jet {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        // mul_ref's products and sum, each factor consumed at its last use, so that a product
        // with a constant factor rescales the other one's storage instead of copying it.
        let mut rate = self.rate.mul_owned(&o.value);
        rate += self.value.mul_into(o.rate);
        Self::new(self.value * o.value, rate)
    }
}
impl Mul<&Jet> for &Jet {
    type Output = Jet;
    fn mul(self, o: &Jet) -> Jet {
        self.mul_ref(o)
    }
}
impl Mul<f64> for Jet {
    type Output = Self;
    fn mul(self, k: f64) -> Self {
        Self::new(self.value.into_scaled(k), self.rate.into_scaled(k))
    }
}
impl Div for Jet {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        let inv = o.value.recip();
        let value = &self.value * &inv;
        let rate = &(&self.rate - &(&value * &o.rate)) * &inv;
        Self::new(value, rate)
    }
}
impl Neg for Jet {
    type Output = Self;
    fn neg(self) -> Self {
        Self::new(-self.value, -self.rate)
    }
}
impl AddAssign for Jet {
    fn add_assign(&mut self, o: Self) {
        self.value += o.value;
        self.rate += o.rate;
    }
}
impl AddAssign<&Jet> for Jet {
    fn add_assign(&mut self, o: &Jet) {
        self.value += &o.value;
        self.rate += &o.rate;
    }
}
impl SubAssign for Jet {
    fn sub_assign(&mut self, o: Self) {
        self.value -= o.value;
        self.rate -= o.rate;
    }
}
impl MulAssign for Jet {
    fn mul_assign(&mut self, o: Self) {
        *self = core::mem::take(self) * o;
    }
}
impl Zero for Jet {
    fn zero() -> Self {
        Self::constant(0.0)
    }
    fn is_zero(&self) -> bool {
        self.value.is_zero() && self.rate.is_zero()
    }
}
impl One for Jet {
    fn one() -> Self {
        Self::constant(1.0)
    }
}

impl Real for Jet {
    fn from_f64(x: f64) -> Self {
        Self::constant(x)
    }
    fn value(&self) -> f64 {
        self.value.constant_term()
    }
    fn sin(&self) -> Self {
        let c = self.value.cos();
        Self::new(self.value.sin(), &c * &self.rate)
    }
    fn cos(&self) -> Self {
        let s = self.value.sin();
        Self::new(self.value.cos(), -(&s * &self.rate))
    }
    fn sqrt(&self) -> Self {
        let r = self.value.sqrt();
        let rate = &self.rate * &(&r * 2.0).recip();
        Self::new(r, rate)
    }
}
