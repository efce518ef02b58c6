//! The truncated multivariate polynomial scalar [`Series`]: value, gradient and Hessian of a
//! function of the perturbation variables, exact through second order.
//!
//! A [`Series`] holds `f(x) = c + Σ gᵢ xᵢ + Σ_{i≤j} hᵢⱼ xᵢ xⱼ` in `n` variables `x`, where the
//! variables of a [`System`](crate::System) are the coordinate perturbations `δq` followed by
//! the rate perturbations `δq̇` (so `n = 2·dof`). Every operation drops the terms of degree
//! three and higher. Truncation commutes with +, − and × (the degree ≤ 2 part of a product
//! depends only on the degree ≤ 2 parts of its factors), so any expression built from these
//! operations — and from sin, cos, sqrt and division, which are composed with their Taylor
//! series about the nominal value — is the exact second-order expansion of the same expression
//! in exact arithmetic.
//!
//! Constants (from [`Real::from_f64`], [`Zero`], [`One`]) carry no coefficient storage and
//! combine with series of any variable count, so generic code that creates constants without
//! knowing the system works unchanged.
//!
//! Failure is never silent: an operation whose expansion does not exist (division by a series
//! whose constant term is zero, the square root of a non-positive nominal value) produces
//! non-finite coefficients, which [`Series::is_finite`] detects and the system builder turns
//! into [`LagrangeError::SingularExpansion`](crate::LagrangeError::SingularExpansion).

use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};
use num_traits::{One, Zero};
use nutate_kinematics::Real;

/// A second-order truncated Taylor polynomial in a fixed number of variables (see the module
/// documentation). Units are those of the quantity it represents.
#[derive(Clone, Debug, Default)]
pub struct Series {
    c: f64,
    /// Linear coefficients gᵢ; empty for a constant.
    g: Vec<f64>,
    /// Quadratic coefficients hᵢⱼ (i ≤ j), packed row by row; empty for a constant.
    h: Vec<f64>,
}

/// Index of `(i, j)`, `i ≤ j`, in the packed upper triangle of an `n × n` matrix.
#[inline]
fn packed(n: usize, i: usize, j: usize) -> usize {
    debug_assert!(i <= j && j < n);
    i * (2 * n - i + 1) / 2 + (j - i)
}

impl Series {
    /// A constant (no variable dependence).
    #[must_use]
    pub const fn constant(c: f64) -> Self {
        Self {
            c,
            g: Vec::new(),
            h: Vec::new(),
        }
    }

    /// The series `value + x_index` in `nvars` variables: a variable about its nominal value.
    ///
    /// An `index ≥ nvars` yields the constant `value` (never a panic); [`Context`](crate::Context)
    /// only produces valid indices.
    #[must_use]
    pub fn variable(nvars: usize, index: usize, value: f64) -> Self {
        if index >= nvars {
            return Self::constant(value);
        }
        let mut s = Self::zeros(nvars);
        s.c = value;
        s.g[index] = 1.0;
        s
    }

    /// The zero series with storage for `nvars` variables.
    fn zeros(nvars: usize) -> Self {
        Self {
            c: 0.0,
            g: vec![0.0; nvars],
            h: vec![0.0; nvars * (nvars + 1) / 2],
        }
    }

    /// Number of variables with storage (0 for a constant).
    #[must_use]
    pub fn nvars(&self) -> usize {
        self.g.len()
    }

    /// The constant term f(0).
    #[must_use]
    pub const fn constant_term(&self) -> f64 {
        self.c
    }

    /// The first derivative ∂f/∂xᵢ at the nominal point (0 beyond the storage).
    #[must_use]
    pub fn gradient(&self, i: usize) -> f64 {
        self.g.get(i).copied().unwrap_or(0.0)
    }

    /// The second derivative ∂²f/∂xᵢ∂xⱼ at the nominal point (symmetric in i, j; 0 beyond the
    /// storage). Note the factor 2 on the diagonal relative to the stored coefficient.
    #[must_use]
    pub fn hessian(&self, i: usize, j: usize) -> f64 {
        let n = self.nvars();
        if i >= n || j >= n {
            return 0.0;
        }
        let (a, b) = if i <= j { (i, j) } else { (j, i) };
        let v = self.h[packed(n, a, b)];
        if a == b { 2.0 * v } else { v }
    }

    /// Whether every coefficient is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.c.is_finite() && self.g.iter().chain(&self.h).all(|v| v.is_finite())
    }

    /// The largest absolute coefficient (constant, linear or quadratic).
    #[must_use]
    pub fn max_abs_coefficient(&self) -> f64 {
        self.g
            .iter()
            .chain(&self.h)
            .fold(self.c.abs(), |m, v| m.max(v.abs()))
    }

    /// The value at the perturbation `x` (missing trailing variables are zero), exact for the
    /// stored polynomial.
    #[must_use]
    pub fn eval(&self, x: &[f64]) -> f64 {
        let n = self.nvars();
        let xi = |i: usize| x.get(i).copied().unwrap_or(0.0);
        let mut v = self.c;
        for i in 0..n {
            let x_i = xi(i);
            if x_i == 0.0 {
                continue;
            }
            v += self.g[i] * x_i;
            for j in i..n {
                v += self.h[packed(n, i, j)] * x_i * xi(j);
            }
        }
        v
    }

    /// ∂f/∂xᵢ as a series. Exact through first order; its quadratic part is zero because the
    /// cubic terms of `f` are not stored.
    #[must_use]
    pub fn partial(&self, i: usize) -> Self {
        let n = self.nvars();
        if i >= n {
            return Self::constant(0.0);
        }
        let mut d = Self::zeros(n);
        d.c = self.g[i];
        for j in 0..n {
            let (a, b) = if i <= j { (i, j) } else { (j, i) };
            let coef = self.h[packed(n, a, b)];
            d.g[j] = if i == j { 2.0 * coef } else { coef };
        }
        d
    }

    /// The same series with the constant term replaced by zero (the perturbation δf).
    #[must_use]
    pub fn perturbation(&self) -> Self {
        let mut d = self.clone();
        d.c = 0.0;
        d
    }

    /// Storage brought to `n` variables (zero-padded); a no-op if already that size.
    fn widened(mut self, n: usize) -> Self {
        let m = self.nvars();
        if m >= n {
            return self;
        }
        if m == 0 {
            let c = self.c;
            self = Self::zeros(n);
            self.c = c;
            return self;
        }
        let mut out = Self::zeros(n);
        out.c = self.c;
        out.g[..m].copy_from_slice(&self.g);
        for i in 0..m {
            for j in i..m {
                out.h[packed(n, i, j)] = self.h[packed(m, i, j)];
            }
        }
        out
    }

    /// `f(self)` from the Taylor coefficients of `f` at the nominal value:
    /// `f0 + f1·δ + ½ f2·δ²` with `δ = self − value`.
    #[must_use]
    pub fn compose(&self, f0: f64, f1: f64, f2: f64) -> Self {
        let n = self.nvars();
        let mut out = Self::zeros(n);
        out.c = f0;
        if n == 0 {
            return out;
        }
        for k in 0..out.h.len() {
            out.h[k] = f1 * self.h[k];
        }
        for i in 0..n {
            out.g[i] = f1 * self.g[i];
        }
        let half = 0.5 * f2;
        if half != 0.0 {
            add_outer(&mut out.h, n, &self.g, &self.g, half);
        }
        out
    }

    /// The reciprocal 1/f; non-finite (caught downstream) if the constant term is zero.
    #[must_use]
    pub fn recip(&self) -> Self {
        let c = self.c;
        self.compose(1.0 / c, -1.0 / (c * c), 2.0 / (c * c * c))
    }

    /// `self * k` for a plain number.
    #[must_use]
    pub fn scale(&self, k: f64) -> Self {
        let mut s = self.clone();
        s.scale_in_place(k);
        s
    }

    fn scale_in_place(&mut self, k: f64) {
        self.c *= k;
        self.g
            .iter_mut()
            .chain(self.h.iter_mut())
            .for_each(|v| *v *= k);
    }

    /// `self += k·other`.
    pub fn add_scaled(&mut self, other: &Self, k: f64) {
        let n = self.nvars().max(other.nvars());
        if self.nvars() < n {
            *self = core::mem::take(self).widened(n);
        }
        self.c += k * other.c;
        let m = other.nvars();
        if m == n {
            for (a, b) in self.g.iter_mut().zip(&other.g) {
                *a += k * b;
            }
            for (a, b) in self.h.iter_mut().zip(&other.h) {
                *a += k * b;
            }
        } else {
            for i in 0..m {
                self.g[i] += k * other.g[i];
                for j in i..m {
                    self.h[packed(n, i, j)] += k * other.h[packed(m, i, j)];
                }
            }
        }
    }

    fn mul_ref(&self, other: &Self) -> Self {
        if other.nvars() == 0 {
            return self.scale(other.c);
        }
        if self.nvars() == 0 {
            return other.scale(self.c);
        }
        let n = self.nvars().max(other.nvars());
        if self.nvars() != other.nvars() {
            let a = self.clone().widened(n);
            let b = other.clone().widened(n);
            return a.mul_ref(&b);
        }
        let (a0, b0) = (self.c, other.c);
        let mut out = Self::zeros(n);
        out.c = a0 * b0;
        for i in 0..n {
            out.g[i] = a0 * other.g[i] + b0 * self.g[i];
        }
        for k in 0..out.h.len() {
            out.h[k] = a0 * other.h[k] + b0 * self.h[k];
        }
        add_outer(&mut out.h, n, &self.g, &other.g, 1.0);
        out
    }
}

/// `h += k · sym(a bᵀ)` in packed form, i.e. adds the coefficients of `k (a·x)(b·x)`.
/// Loops only over the non-zero entries: kinematic gradients are sparse.
fn add_outer(h: &mut [f64], n: usize, a: &[f64], b: &[f64], k: f64) {
    let mut nz_b: [usize; 64] = [0; 64];
    let nb = b.iter().filter(|v| **v != 0.0).count();
    if nb == 0 {
        return;
    }
    if nb <= nz_b.len() {
        let mut m = 0;
        for (j, v) in b.iter().enumerate() {
            if *v != 0.0 {
                nz_b[m] = j;
                m += 1;
            }
        }
        for (i, ai) in a.iter().enumerate() {
            if *ai == 0.0 {
                continue;
            }
            let kai = k * ai;
            for &j in &nz_b[..m] {
                let (p, q) = if i <= j { (i, j) } else { (j, i) };
                h[packed(n, p, q)] += kai * b[j];
            }
        }
    } else {
        for (i, ai) in a.iter().enumerate() {
            if *ai == 0.0 {
                continue;
            }
            let kai = k * ai;
            for (j, bj) in b.iter().enumerate() {
                let (p, q) = if i <= j { (i, j) } else { (j, i) };
                h[packed(n, p, q)] += kai * bj;
            }
        }
    }
}

impl PartialEq for Series {
    /// Equal as polynomials (missing storage counts as zero coefficients).
    fn eq(&self, other: &Self) -> bool {
        let n = self.nvars().max(other.nvars());
        let a = self.clone().widened(n);
        let b = other.clone().widened(n);
        a.c == b.c && a.g == b.g && a.h == b.h
    }
}

impl From<f64> for Series {
    fn from(c: f64) -> Self {
        Self::constant(c)
    }
}

impl Add for Series {
    type Output = Self;
    fn add(mut self, rhs: Self) -> Self {
        self.add_scaled(&rhs, 1.0);
        self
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
    fn sub(mut self, rhs: Self) -> Self {
        self.add_scaled(&rhs, -1.0);
        self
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
        self.mul_ref(&rhs)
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
        self.add_scaled(&rhs, 1.0);
    }
}
impl AddAssign<&Series> for Series {
    fn add_assign(&mut self, rhs: &Series) {
        self.add_scaled(rhs, 1.0);
    }
}
impl SubAssign for Series {
    fn sub_assign(&mut self, rhs: Self) {
        self.add_scaled(&rhs, -1.0);
    }
}
impl SubAssign<&Series> for Series {
    fn sub_assign(&mut self, rhs: &Series) {
        self.add_scaled(rhs, -1.0);
    }
}
impl MulAssign for Series {
    fn mul_assign(&mut self, rhs: Self) {
        *self = self.mul_ref(&rhs);
    }
}

impl Zero for Series {
    fn zero() -> Self {
        Self::constant(0.0)
    }
    fn is_zero(&self) -> bool {
        self.c == 0.0 && self.g.iter().chain(&self.h).all(|v| *v == 0.0)
    }
}
impl One for Series {
    fn one() -> Self {
        Self::constant(1.0)
    }
}

impl Real for Series {
    fn from_f64(x: f64) -> Self {
        Self::constant(x)
    }
    fn value(&self) -> f64 {
        self.c
    }
    fn sin(&self) -> Self {
        let (s, c) = self.c.sin_cos();
        self.compose(s, c, -s)
    }
    fn cos(&self) -> Self {
        let (s, c) = self.c.sin_cos();
        self.compose(c, -s, -c)
    }
    /// √f about a positive nominal value; non-finite coefficients (reported by the system
    /// builder) if the nominal value is not positive and the series is not constant.
    fn sqrt(&self) -> Self {
        if self.nvars() == 0 {
            return Self::constant(self.c.sqrt());
        }
        let r = self.c.sqrt();
        let (f1, f2) = if self.c > 0.0 {
            (0.5 / r, -0.25 / (r * self.c))
        } else {
            (f64::NAN, f64::NAN)
        };
        self.compose(r, f1, f2)
    }
}
