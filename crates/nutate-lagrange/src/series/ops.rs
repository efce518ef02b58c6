//! The arithmetic operators of [`Series`] (all exact through second order).

use super::Series;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

impl From<f64> for Series {
    fn from(c: f64) -> Self {
        Self::constant(c)
    }
}

impl Add for Series {
    type Output = Self;
    fn add(self, rhs: Self) -> Self {
        self.add_owned(rhs, 1.0)
    }
}
impl Add<&Series> for &Series {
    type Output = Series;
    fn add(self, rhs: &Series) -> Series {
        let mut s = self.clone();
        s.add_scaled(rhs, 1.0);
        s
    }
}
impl Add<f64> for Series {
    type Output = Self;
    fn add(mut self, rhs: f64) -> Self {
        self.c += rhs;
        self
    }
}
impl Sub for Series {
    type Output = Self;
    fn sub(self, rhs: Self) -> Self {
        self.add_owned(rhs, -1.0)
    }
}
impl Sub<&Series> for &Series {
    type Output = Series;
    fn sub(self, rhs: &Series) -> Series {
        let mut s = self.clone();
        s.add_scaled(rhs, -1.0);
        s
    }
}
impl Sub<f64> for Series {
    type Output = Self;
    fn sub(mut self, rhs: f64) -> Self {
        self.c -= rhs;
        self
    }
}
impl Mul for Series {
    type Output = Self;
    fn mul(self, rhs: Self) -> Self {
        // mul_ref's order of cases: a constant right factor first.
        if rhs.m() == 0 || self.m() > 0 {
            self.mul_owned(&rhs)
        } else {
            rhs.mul_owned(&self)
        }
    }
}
impl Mul<&Series> for &Series {
    type Output = Series;
    fn mul(self, rhs: &Series) -> Series {
        self.mul_ref(rhs)
    }
}
impl Mul<f64> for Series {
    type Output = Self;
    fn mul(mut self, rhs: f64) -> Self {
        self.scale_in_place(rhs);
        self
    }
}
impl Mul<f64> for &Series {
    type Output = Series;
    fn mul(self, rhs: f64) -> Series {
        self.scale(rhs)
    }
}
impl Div for Series {
    type Output = Self;
    fn div(self, rhs: Self) -> Self {
        if rhs.nvars() == 0 {
            return self * (1.0 / rhs.c);
        }
        self.mul_ref(&rhs.recip())
    }
}
impl Div<&Series> for &Series {
    type Output = Series;
    fn div(self, rhs: &Series) -> Series {
        self.clone() / rhs.clone()
    }
}
impl Neg for Series {
    type Output = Self;
    fn neg(mut self) -> Self {
        self.scale_in_place(-1.0);
        self
    }
}
impl Neg for &Series {
    type Output = Series;
    fn neg(self) -> Series {
        self.scale(-1.0)
    }
}
impl AddAssign for Series {
    fn add_assign(&mut self, rhs: Self) {
        *self = core::mem::take(self).add_owned(rhs, 1.0);
    }
}
impl AddAssign<&Series> for Series {
    fn add_assign(&mut self, rhs: &Series) {
        self.add_scaled(rhs, 1.0);
    }
}
impl SubAssign for Series {
    fn sub_assign(&mut self, rhs: Self) {
        *self = core::mem::take(self).add_owned(rhs, -1.0);
    }
}
impl SubAssign<&Series> for Series {
    fn sub_assign(&mut self, rhs: &Series) {
        self.add_scaled(rhs, -1.0);
    }
}
impl MulAssign for Series {
    fn mul_assign(&mut self, rhs: Self) {
        *self = core::mem::take(self) * rhs;
    }
}
