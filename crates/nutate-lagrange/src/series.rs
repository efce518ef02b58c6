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
#[derive(Debug, Default)]
pub struct Series {
    c: f64,
    /// Number of variables with storage (0 for a constant).
    n: usize,
    /// Linear coefficients gᵢ (first `n` entries) followed by the quadratic coefficients hᵢⱼ
    /// (i ≤ j) packed row by row; empty for a constant. One allocation per series.
    d: Vec<f64>,
}

thread_local! {
    /// Recycled coefficient buffers. A 16-variable series needs 1.2 kB, above glibc's
    /// thread-cache size, so recycling them here instead of in malloc halves the cost of an
    /// expansion.
    static POOL: core::cell::RefCell<Vec<Vec<f64>>> = const { core::cell::RefCell::new(Vec::new()) };
}

/// Most buffers kept per thread.
const POOL_LIMIT: usize = 512;

/// A zeroed buffer of `len` coefficients, recycled if possible.
fn buffer(len: usize) -> Vec<f64> {
    let recycled = POOL.with(|p| p.borrow_mut().pop());
    match recycled {
        Some(mut v) => {
            v.clear();
            v.resize(len, 0.0);
            v
        }
        None => vec![0.0; len],
    }
}

impl Drop for Series {
    fn drop(&mut self) {
        if self.d.capacity() > 0 {
            let v = core::mem::take(&mut self.d);
            // `try_with`: during thread teardown the pool may already be gone.
            let _ = POOL.try_with(|p| {
                let mut p = p.borrow_mut();
                if p.len() < POOL_LIMIT {
                    p.push(v);
                }
            });
        }
    }
}

impl Clone for Series {
    fn clone(&self) -> Self {
        let mut d = buffer(0);
        d.extend_from_slice(&self.d);
        Self {
            c: self.c,
            n: self.n,
            d,
        }
    }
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
            n: 0,
            d: Vec::new(),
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
        s.d[index] = 1.0;
        s
    }

    /// The zero series with storage for `nvars` variables.
    fn zeros(nvars: usize) -> Self {
        Self {
            c: 0.0,
            n: nvars,
            d: buffer(nvars + nvars * (nvars + 1) / 2),
        }
    }

    #[inline]
    fn g(&self) -> &[f64] {
        &self.d[..self.n]
    }

    #[inline]
    fn h(&self) -> &[f64] {
        &self.d[self.n..]
    }

    /// Number of variables with storage (0 for a constant).
    #[must_use]
    pub fn nvars(&self) -> usize {
        self.n
    }

    /// The constant term f(0).
    #[must_use]
    pub const fn constant_term(&self) -> f64 {
        self.c
    }

    /// The first derivative ∂f/∂xᵢ at the nominal point (0 beyond the storage).
    #[must_use]
    pub fn gradient(&self, i: usize) -> f64 {
        if i < self.n { self.d[i] } else { 0.0 }
    }

    /// The second derivative ∂²f/∂xᵢ∂xⱼ at the nominal point (symmetric in i, j; 0 beyond the
    /// storage). Note the factor 2 on the diagonal relative to the stored coefficient.
    #[must_use]
    pub fn hessian(&self, i: usize, j: usize) -> f64 {
        let n = self.n;
        if i >= n || j >= n {
            return 0.0;
        }
        let (a, b) = if i <= j { (i, j) } else { (j, i) };
        let v = self.d[n + packed(n, a, b)];
        if a == b { 2.0 * v } else { v }
    }

    /// Whether every coefficient is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.c.is_finite() && self.d.iter().all(|v| v.is_finite())
    }

    /// The largest absolute coefficient (constant, linear or quadratic).
    #[must_use]
    pub fn max_abs_coefficient(&self) -> f64 {
        self.d.iter().fold(self.c.abs(), |m, v| m.max(v.abs()))
    }

    /// The value at the perturbation `x` (missing trailing variables are zero), exact for the
    /// stored polynomial.
    #[must_use]
    pub fn eval(&self, x: &[f64]) -> f64 {
        let n = self.n;
        let xi = |i: usize| x.get(i).copied().unwrap_or(0.0);
        let (g, h) = (self.g(), self.h());
        let mut v = self.c;
        for i in 0..n {
            let x_i = xi(i);
            if x_i == 0.0 {
                continue;
            }
            v += g[i] * x_i;
            for j in i..n {
                v += h[packed(n, i, j)] * x_i * xi(j);
            }
        }
        v
    }

    /// ∂f/∂xᵢ as a series. Exact through first order; its quadratic part is zero because the
    /// cubic terms of `f` are not stored.
    #[must_use]
    pub fn partial(&self, i: usize) -> Self {
        let n = self.n;
        if i >= n {
            return Self::constant(0.0);
        }
        let mut d = Self::zeros(n);
        d.c = self.d[i];
        let h = self.h();
        for j in 0..n {
            let (a, b) = if i <= j { (i, j) } else { (j, i) };
            let coef = h[packed(n, a, b)];
            d.d[j] = if i == j { 2.0 * coef } else { coef };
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
    fn widened(self, n: usize) -> Self {
        let m = self.n;
        if m >= n {
            return self;
        }
        let mut out = Self::zeros(n);
        out.c = self.c;
        if m == 0 {
            return out;
        }
        out.d[..m].copy_from_slice(self.g());
        let h = self.h();
        for i in 0..m {
            for j in i..m {
                out.d[n + packed(n, i, j)] = h[packed(m, i, j)];
            }
        }
        out
    }

    /// `f(self)` from the Taylor coefficients of `f` at the nominal value:
    /// `f0 + f1·δ + ½ f2·δ²` with `δ = self − value`.
    #[must_use]
    pub fn compose(&self, f0: f64, f1: f64, f2: f64) -> Self {
        if self.n == 0 {
            return Self::constant(f0);
        }
        let mut out = self.clone();
        out.scale_in_place(f1);
        out.c = f0;
        let half = 0.5 * f2;
        if half != 0.0 {
            let n = self.n;
            let (_, h) = out.d.split_at_mut(n);
            add_outer(h, n, self.g(), self.g(), half);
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
        if k == 0.0 {
            return Self::constant(0.0);
        }
        let mut s = self.clone();
        s.scale_in_place(k);
        s
    }

    fn scale_in_place(&mut self, k: f64) {
        self.c *= k;
        self.d.iter_mut().for_each(|v| *v *= k);
    }

    /// `self += k·other`.
    pub fn add_scaled(&mut self, other: &Self, k: f64) {
        self.c += k * other.c;
        let m = other.n;
        if m == 0 || k == 0.0 {
            return;
        }
        if self.n == 0 {
            let c = self.c;
            *self = other.scale(k);
            self.c = c;
            return;
        }
        let n = self.n.max(m);
        if self.n < n {
            *self = core::mem::take(self).widened(n);
        }
        if m == n {
            for (a, b) in self.d.iter_mut().zip(&other.d) {
                *a += k * b;
            }
        } else {
            let (g, h) = (other.g(), other.h());
            for i in 0..m {
                self.d[i] += k * g[i];
                for j in i..m {
                    self.d[n + packed(n, i, j)] += k * h[packed(m, i, j)];
                }
            }
        }
    }

    /// `self += k·a·b` without allocating a temporary (the fused form of `self += a * b * k`).
    pub fn add_product(&mut self, a: &Self, b: &Self, k: f64) {
        if a.n == 0 || b.n == 0 || a.n != b.n {
            if a.n == 0 {
                self.add_scaled(b, k * a.c);
            } else if b.n == 0 {
                self.add_scaled(a, k * b.c);
            } else {
                self.add_scaled(&a.mul_ref(b), k);
            }
            return;
        }
        let n = a.n;
        if self.n < n {
            *self = core::mem::take(self).widened(n);
        } else if self.n > n {
            self.add_scaled(&a.mul_ref(b), k);
            return;
        }
        let (ka0, kb0) = (k * a.c, k * b.c);
        self.c += ka0 * b.c;
        for ((s, x), y) in self.d.iter_mut().zip(&a.d).zip(&b.d) {
            *s += ka0 * y + kb0 * x;
        }
        let (_, h) = self.d.split_at_mut(n);
        add_outer(h, n, a.g(), b.g(), k);
    }

    fn mul_ref(&self, other: &Self) -> Self {
        if other.n == 0 {
            return self.scale(other.c);
        }
        if self.n == 0 {
            return other.scale(self.c);
        }
        if self.n != other.n {
            let n = self.n.max(other.n);
            let a = self.clone().widened(n);
            let b = other.clone().widened(n);
            return a.mul_ref(&b);
        }
        let n = self.n;
        let (a0, b0) = (self.c, other.c);
        let mut d = buffer(0);
        d.extend(self.d.iter().zip(&other.d).map(|(a, b)| a0 * b + b0 * a));
        let mut out = Self { c: a0 * b0, n, d };
        let (_, h) = out.d.split_at_mut(n);
        add_outer(h, n, self.g(), other.g(), 1.0);
        out
    }
}

/// `h += k · sym(a bᵀ)` in packed form, i.e. adds the coefficients of `k (a·x)(b·x)`:
/// `hᵢⱼ += k(aᵢbⱼ + aⱼbᵢ)` for i < j and `hᵢᵢ += k aᵢbᵢ`. Kinematic gradients are sparse, so
/// only the indices where `a` or `b` is non-zero are visited.
fn add_outer(h: &mut [f64], n: usize, a: &[f64], b: &[f64], k: f64) {
    let mut idx = [0usize; 64];
    let mut m = 0;
    for i in 0..n {
        if a[i] != 0.0 || b[i] != 0.0 {
            if m == idx.len() {
                return add_outer_dense(h, n, a, b, k);
            }
            idx[m] = i;
            m += 1;
        }
    }
    let idx = &idx[..m];
    for (p, &i) in idx.iter().enumerate() {
        let (ai, bi) = (k * a[i], k * b[i]);
        let base = packed(n, i, i);
        h[base] += ai * b[i];
        for &j in &idx[p + 1..] {
            h[base + (j - i)] += ai * b[j] + bi * a[j];
        }
    }
}

fn add_outer_dense(h: &mut [f64], n: usize, a: &[f64], b: &[f64], k: f64) {
    for i in 0..n {
        let (ai, bi) = (k * a[i], k * b[i]);
        let base = packed(n, i, i);
        h[base] += ai * b[i];
        let row = &mut h[base + 1..base + (n - i)];
        for ((hv, aj), bj) in row.iter_mut().zip(&a[i + 1..]).zip(&b[i + 1..]) {
            *hv += ai * bj + bi * aj;
        }
    }
}

impl PartialEq for Series {
    /// Equal as polynomials (missing storage counts as zero coefficients).
    fn eq(&self, other: &Self) -> bool {
        if self.n == other.n {
            return self.c == other.c && self.d == other.d;
        }
        let n = self.n.max(other.n);
        let a = self.clone().widened(n);
        let b = other.clone().widened(n);
        a.c == b.c && a.d == b.d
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
        self.c == 0.0 && self.d.iter().all(|v| *v == 0.0)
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
