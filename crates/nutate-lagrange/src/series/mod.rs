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

mod ops;
mod storage;

use nalgebra::{DMatrix, DVector};
use num_traits::{One, Zero};
use nutate_kinematics::Real;
use std::rc::Rc;
pub(crate) use storage::Pool;
use storage::{
    STACK_POSITIONS, buffers, outer, outer_same, packed, pool_or_thread, recycle, scatter,
    storage_len, union_into, union_into_slice, with_positions,
};

/// A second-order truncated Taylor polynomial in a fixed number of variables (see the module
/// documentation). Units are those of the quantity it represents.
///
/// Coefficients are stored only on the series' support, the sorted indices of the variables it
/// may depend on (a product's support is the union of its factors'); every other coefficient is
/// zero.
#[derive(Debug, Default)]
pub struct Series {
    c: f64,
    /// Number of variables of the system the series belongs to (0 for a constant).
    n: usize,
    /// The support: sorted variable indices with storage (empty for a constant).
    idx: Vec<u32>,
    /// Gradient over the support followed by the packed upper triangle of the Hessian over the
    /// support (see `storage`).
    d: Vec<f64>,
    /// The pool the storage returns to when dropped (`None` for a constant); series computed
    /// from this one take their storage from it.
    pool: Option<Rc<Pool>>,
}

/// A [`Series`] stored on every variable of its system, read by variable index: the same
/// numbers as [`Series::gradient`] and [`Series::hessian`], without the support look-ups.
pub(crate) struct OnAll<'a> {
    m: usize,
    g: &'a [f64],
    h: &'a [f64],
}

impl OnAll<'_> {
    /// ∂f/∂xᵢ.
    #[inline]
    pub(crate) fn gradient(&self, i: usize) -> f64 {
        self.g[i]
    }

    /// ∂²f/∂xᵢ∂xⱼ: twice the stored coefficient on the diagonal.
    #[inline]
    pub(crate) fn hessian(&self, i: usize, j: usize) -> f64 {
        hessian_entry(self.h, self.m, i, j)
    }
}

/// ∂²f/∂x_p∂x_q from the packed upper triangle `h` over `m` support positions p, q (either
/// order): twice the stored coefficient on the diagonal.
#[inline]
fn hessian_entry(h: &[f64], m: usize, p: usize, q: usize) -> f64 {
    let (a, b) = if p <= q { (p, q) } else { (q, p) };
    let v = h[packed(m, a, b)];
    if a == b { 2.0 * v } else { v }
}

impl Drop for Series {
    fn drop(&mut self) {
        if let Some(pool) = self.pool.take() {
            recycle(
                &pool,
                core::mem::take(&mut self.d),
                core::mem::take(&mut self.idx),
            );
        }
    }
}

impl Clone for Series {
    fn clone(&self) -> Self {
        if self.idx.is_empty() && self.d.is_empty() {
            // A constant needs no storage: taking (and later returning) a pool buffer pair for
            // it cost two pool accesses per clone (a contribution's forces are such clones).
            return Self {
                c: self.c,
                n: self.n,
                idx: Vec::new(),
                d: Vec::new(),
                pool: None,
            };
        }
        let (mut d, mut idx, pool) = buffers(self.pool.as_ref(), 0);
        d.extend_from_slice(&self.d);
        idx.extend_from_slice(&self.idx);
        Self {
            c: self.c,
            n: self.n,
            idx,
            d,
            pool,
        }
    }
}

impl Series {
    /// A constant (no variable dependence).
    #[must_use]
    pub const fn constant(c: f64) -> Self {
        Self {
            c,
            n: 0,
            idx: Vec::new(),
            d: Vec::new(),
            pool: None,
        }
    }

    /// The series `value + x_index` in `nvars` variables: a variable about its nominal value.
    ///
    /// An `index ≥ nvars` yields the constant `value` (never a panic); [`Context`](crate::Context)
    /// only produces valid indices.
    #[must_use]
    pub fn variable(nvars: usize, index: usize, value: f64) -> Self {
        Self::variable_in(None, nvars, index, value)
    }

    /// This thread's buffer pool (`None` during thread teardown), for
    /// [`variable_in`](Self::variable_in): one look-up for the many variables of an instant.
    pub(crate) fn thread_pool() -> Option<Rc<Pool>> {
        pool_or_thread(None)
    }

    /// [`variable`](Self::variable) with storage from `pool` (`None`: the thread's).
    pub(crate) fn variable_in(
        pool: Option<&Rc<Pool>>,
        nvars: usize,
        index: usize,
        value: f64,
    ) -> Self {
        let Ok(i) = u32::try_from(index) else {
            return Self::constant(value);
        };
        if index >= nvars {
            return Self::constant(value);
        }
        let (mut d, mut idx, pool) = buffers(pool, 2);
        idx.push(i);
        d[0] = 1.0;
        Self {
            c: value,
            n: nvars,
            idx,
            d,
            pool,
        }
    }

    /// The zero series of `nvars` variables stored on the support `support` (sorted), with
    /// storage from `pool` (or the thread's).
    fn on_support(nvars: usize, support: &[u32], pool: Option<&Rc<Pool>>) -> Self {
        let (d, mut idx, pool) = buffers(pool, storage_len(support.len()));
        idx.extend_from_slice(support);
        Self {
            c: 0.0,
            n: nvars,
            idx,
            d,
            pool,
        }
    }

    /// The zero series stored on all `nvars` variables: an accumulator that every series of
    /// the system adds into without re-storing.
    pub(crate) fn zero_on_all(nvars: usize) -> Self {
        let all: Vec<u32> = (0..nvars).filter_map(|i| u32::try_from(i).ok()).collect();
        Self::on_support(nvars, &all, None)
    }

    /// The zero series of `nvars` variables stored on the union of two supports, with
    /// storage from `pool` (or the thread's).
    fn on_union(nvars: usize, a: &[u32], b: &[u32], pool: Option<&Rc<Pool>>) -> Self {
        let (mut d, mut idx, pool) = buffers(pool, 0);
        union_into(a, b, &mut idx);
        d.resize(storage_len(idx.len()), 0.0);
        Self {
            c: 0.0,
            n: nvars,
            idx,
            d,
            pool,
        }
    }

    /// Size of the support.
    #[inline]
    fn m(&self) -> usize {
        self.idx.len()
    }

    #[inline]
    fn g(&self) -> &[f64] {
        &self.d[..self.m()]
    }

    #[inline]
    fn h(&self) -> &[f64] {
        &self.d[self.m()..]
    }

    /// Position of variable `i` in the support.
    #[inline]
    fn position(&self, i: usize) -> Option<usize> {
        let i = u32::try_from(i).ok()?;
        self.idx.binary_search(&i).ok()
    }

    /// Number of variables of the system the series belongs to (0 for a constant).
    #[must_use]
    pub fn nvars(&self) -> usize {
        self.n
    }

    /// The variables this series may depend on (sorted); empty for a constant.
    pub(crate) fn support(&self) -> impl Iterator<Item = usize> + '_ {
        self.idx.iter().map(|&i| i as usize)
    }

    /// The constant term f(0).
    #[must_use]
    pub const fn constant_term(&self) -> f64 {
        self.c
    }

    /// The first derivative ∂f/∂xᵢ at the nominal point (0 off the support).
    #[must_use]
    pub fn gradient(&self, i: usize) -> f64 {
        self.position(i).map_or(0.0, |p| self.d[p])
    }

    /// The second derivative ∂²f/∂xᵢ∂xⱼ at the nominal point (symmetric in i, j; 0 off the
    /// support). Note the factor 2 on the diagonal relative to the stored coefficient.
    #[must_use]
    pub fn hessian(&self, i: usize, j: usize) -> f64 {
        let (Some(p), Some(q)) = (self.position(i), self.position(j)) else {
            return 0.0;
        };
        hessian_entry(self.h(), self.m(), p, q)
    }

    /// The gradient and Hessian as dense arrays over the first `nv` variables (the support
    /// beyond `nv` is ignored).
    pub(crate) fn dense(&self, nv: usize) -> (DVector<f64>, DMatrix<f64>) {
        // `vec!` zeroes by memset; nalgebra's `zeros` writes element by element.
        let mut g = DVector::from_vec(vec![0.0; nv]);
        let mut hess = DMatrix::from_vec(nv, nv, vec![0.0; nv * nv]);
        let m = self.m();
        let (sg, sh) = (self.g(), self.h());
        if m == nv && self.n == nv {
            // Stored on every variable (the system's totals): positions are indices, and row p
            // of the packed upper triangle is column p of the lower one, below the diagonal.
            g.as_mut_slice().copy_from_slice(sg);
            let h = hess.as_mut_slice();
            for p in 0..m {
                let base = packed(m, p, p);
                h[p * nv + p] = 2.0 * sh[base];
                h[p * nv + p + 1..(p + 1) * nv].copy_from_slice(&sh[base + 1..base + (m - p)]);
            }
            hess.fill_upper_triangle_with_lower_triangle();
            return (g, hess);
        }
        for p in 0..m {
            let i = self.idx[p] as usize;
            if i >= nv {
                break;
            }
            g[i] = sg[p];
            let base = packed(m, p, p);
            hess[(i, i)] = 2.0 * sh[base];
            for q in p + 1..m {
                let j = self.idx[q] as usize;
                if j >= nv {
                    break;
                }
                let v = sh[base + (q - p)];
                hess[(i, j)] = v;
                hess[(j, i)] = v;
            }
        }
        (g, hess)
    }

    /// The series read by variable index, if it is stored on every one of the `nv`
    /// variables of its system (as the system's totals are); `None` otherwise.
    pub(crate) fn on_all(&self, nv: usize) -> Option<OnAll<'_>> {
        (self.m() == nv && self.n == nv).then(|| OnAll {
            m: nv,
            g: self.g(),
            h: self.h(),
        })
    }

    /// Adds `sign` times the rate rows of the gradient and the Hessian (variables n..2n of a
    /// system of n coordinates) to column-major n × n blocks: `m += sign·∂²f/∂q̇∂q̇`,
    /// `b += sign·∂²f/∂q̇∂q` and `p0 += sign·∂f/∂q̇` (each entry once, the diagonal of `m` with
    /// the factor 2 of [`hessian`](Self::hessian)). Only the lower triangle of `m` is
    /// written: the caller mirrors it once all terms are in.
    pub(crate) fn add_rate_rows(
        &self,
        n: usize,
        sign: f64,
        m: &mut [f64],
        b: &mut [f64],
        p0: &mut [f64],
    ) {
        let len = self.m();
        let (sg, sh) = (self.g(), self.h());
        if len == 2 * n && self.n == 2 * n {
            self.add_rate_rows_all(n, sign, m, b, p0);
            return;
        }
        let (n32, nv32) = (n as u32, 2 * n as u32);
        // Positions r0..r1 of the rates in the support.
        let r0 = self.idx.partition_point(|&v| v < n32);
        let r1 = self.idx.partition_point(|&v| v < nv32);
        for q in r0..r1 {
            p0[self.idx[q] as usize - n] += sign * sg[q];
        }
        for p in 0..r1 {
            let i = self.idx[p] as usize;
            let base = packed(len, p, p);
            for q in p.max(r0)..r1 {
                let j = self.idx[q] as usize - n;
                let v = sh[base + (q - p)];
                if i >= n {
                    let i = i - n;
                    if p == q {
                        m[i + i * n] += sign * (2.0 * v);
                    } else {
                        m[j + i * n] += sign * v;
                    }
                } else {
                    b[j + i * n] += sign * v;
                }
            }
        }
    }

    /// [`add_rate_rows`](Self::add_rate_rows) for a series stored on all 2n variables
    /// (positions are indices): the same entries with the same values, row by row.
    fn add_rate_rows_all(&self, n: usize, sign: f64, m: &mut [f64], b: &mut [f64], p0: &mut [f64]) {
        let len = 2 * n;
        let (sg, sh) = (self.g(), self.h());
        for (p, g) in p0.iter_mut().zip(&sg[n..len]) {
            *p += sign * g;
        }
        // Rows of coordinates: ∂²f/∂q_p∂q̇_j into column p of b.
        for p in 0..n {
            let base = packed(len, p, p);
            let row = &sh[base + (n - p)..base + (len - p)];
            for (bj, v) in b[p * n..(p + 1) * n].iter_mut().zip(row) {
                *bj += sign * v;
            }
        }
        // Rows of rates: row p of the packed upper triangle is column i of m's lower one.
        for p in n..len {
            let i = p - n;
            let base = packed(len, p, p);
            m[i + i * n] += sign * (2.0 * sh[base]);
            let row = &sh[base + 1..base + (len - p)];
            for (mj, v) in m[i * n + i + 1..(i + 1) * n].iter_mut().zip(row) {
                *mj += sign * v;
            }
        }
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
        let m = self.m();
        let xi = |p: usize| x.get(self.idx[p] as usize).copied().unwrap_or(0.0);
        let (g, h) = (self.g(), self.h());
        let mut v = self.c;
        for p in 0..m {
            let x_p = xi(p);
            if x_p == 0.0 {
                continue;
            }
            v += g[p] * x_p;
            for q in p..m {
                v += h[packed(m, p, q)] * x_p * xi(q);
            }
        }
        v
    }

    /// ∂f/∂xᵢ as a series. Exact through first order; its quadratic part is zero because the
    /// cubic terms of `f` are not stored.
    #[must_use]
    pub fn partial(&self, i: usize) -> Self {
        let Some(p) = self.position(i) else {
            return Self::constant(0.0);
        };
        let m = self.m();
        let mut d = Self::on_support(self.n, &self.idx, self.pool.as_ref());
        d.c = self.d[p];
        let h = self.h();
        for q in 0..m {
            let (a, b) = if p <= q { (p, q) } else { (q, p) };
            let coef = h[packed(m, a, b)];
            d.d[q] = if p == q { 2.0 * coef } else { coef };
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

    /// The same polynomial stored on a support that contains the current one.
    fn spread_onto(&self, mut out: Self) -> Self {
        out.c = self.c;
        let big = out.m();
        let placed = with_positions(&self.idx, &out.idx, |p| {
            scatter(&mut out.d, big, &self.d, p, 1.0);
        });
        debug_assert!(
            placed.is_some(),
            "spread onto a support that does not contain it"
        );
        out
    }

    /// Makes the support contain `a`'s and `b`'s (re-storing the coefficients if it grows, in
    /// storage from `pool`, the pool of the series `a` belongs to).
    fn cover(&mut self, a: &[u32], b: &[u32], pool: Option<&Rc<Pool>>) {
        if within_all(&self.idx, self.n, a) && within_all(&self.idx, self.n, b) {
            return;
        }
        let inside = |s: &[u32]| s == self.idx || with_positions(s, &self.idx, |_| ()).is_some();
        if inside(a) && inside(b) {
            return;
        }
        // The union of the two new supports on the stack: a pool buffer for it cost two pool
        // accesses per growth.
        let mut stack = [0u32; 2 * STACK_POSITIONS];
        let grown = if a.len() + b.len() <= stack.len() {
            let len = union_into_slice(a, b, &mut stack);
            Self::on_union(self.n, &self.idx, &stack[..len], pool)
        } else {
            let mut ab = Vec::new();
            union_into(a, b, &mut ab);
            Self::on_union(self.n, &self.idx, &ab, pool)
        };
        *self = self.spread_onto(grown);
    }

    /// `f(self)` from the Taylor coefficients of `f` at the nominal value:
    /// `f0 + f1·δ + ½ f2·δ²` with `δ = self − value`.
    #[must_use]
    pub fn compose(&self, f0: f64, f1: f64, f2: f64) -> Self {
        if self.m() == 0 {
            return Self::constant(f0);
        }
        let mut out = self.clone();
        out.scale_in_place(f1);
        out.c = f0;
        let half = 0.5 * f2;
        if half != 0.0 {
            let m = self.m();
            let (_, h) = out.d.split_at_mut(m);
            outer_same(h, m, self.g(), self.g(), half);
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

    /// [`scale`](Self::scale) of an owned series: the same coefficients, rescaled in its own
    /// storage instead of a copy.
    #[must_use]
    pub(crate) fn into_scaled(mut self, k: f64) -> Self {
        if k == 0.0 {
            return Self::constant(0.0);
        }
        self.scale_in_place(k);
        self
    }

    /// `self · other` for an owned `self`: bit for bit `&self * other`, rescaling `self` in
    /// place when `other` is a constant.
    #[must_use]
    pub(crate) fn mul_owned(self, other: &Self) -> Self {
        if other.m() == 0 {
            return self.into_scaled(other.c);
        }
        self.mul_ref(other)
    }

    /// `self · other` for an owned `other`: bit for bit `self * &other`, rescaling `other` in
    /// place when `self` is a constant.
    #[must_use]
    pub(crate) fn mul_into(&self, other: Self) -> Self {
        if other.m() > 0 && self.m() == 0 {
            return other.into_scaled(self.c);
        }
        self.mul_ref(&other)
    }

    /// `self + k·other` for owned operands: bit for bit [`add_scaled`](Self::add_scaled), taking
    /// `other`'s storage when `self` has none instead of copying it.
    #[must_use]
    pub(crate) fn add_owned(mut self, other: Self, k: f64) -> Self {
        if self.m() == 0 && other.m() > 0 && k != 0.0 {
            // add_scaled's branch for a storage-less self: k·other with the summed constant.
            let c = self.c + k * other.c;
            let mut out = other.into_scaled(k);
            out.c = c;
            return out;
        }
        self.add_scaled(&other, k);
        self
    }

    fn scale_in_place(&mut self, k: f64) {
        self.c *= k;
        self.d.iter_mut().for_each(|v| *v *= k);
    }

    /// `self += k·other`.
    pub fn add_scaled(&mut self, other: &Self, k: f64) {
        self.c += k * other.c;
        if other.m() == 0 || k == 0.0 {
            return;
        }
        self.n = self.n.max(other.n);
        if self.m() == 0 {
            let c = self.c;
            *self = other.scale(k);
            self.c = c;
            self.n = self.n.max(other.n);
            return;
        }
        self.cover(&other.idx, &[], other.pool.as_ref());
        if self.idx == other.idx {
            for (a, b) in self.d.iter_mut().zip(&other.d) {
                *a += k * b;
            }
            return;
        }
        let big = self.m();
        let (d, idx) = (&mut self.d, &self.idx);
        let _ = positions_in(idx, self.n, &other.idx, |p| scatter(d, big, &other.d, p, k));
    }

    /// `self += k·a·b` without allocating a temporary (the fused form of `self += a * b * k`).
    pub fn add_product(&mut self, a: &Self, b: &Self, k: f64) {
        if a.m() == 0 {
            self.add_scaled(b, k * a.c);
            return;
        }
        if b.m() == 0 {
            self.add_scaled(a, k * b.c);
            return;
        }
        self.n = self.n.max(a.n).max(b.n);
        let (ka0, kb0) = (k * a.c, k * b.c);
        self.c += ka0 * b.c;
        self.cover(&a.idx, &b.idx, a.pool.as_ref());
        if a.idx == b.idx && self.idx == a.idx {
            let m = a.m();
            for ((s, x), y) in self.d.iter_mut().zip(&a.d).zip(&b.d) {
                *s += ka0 * y + kb0 * x;
            }
            let (_, h) = self.d.split_at_mut(m);
            outer_same(h, m, a.g(), b.g(), k);
            return;
        }
        self.add_product_parts(a, b, k);
    }

    fn mul_ref(&self, other: &Self) -> Self {
        if other.m() == 0 {
            return self.scale(other.c);
        }
        if self.m() == 0 {
            return other.scale(self.c);
        }
        let (a0, b0) = (self.c, other.c);
        let n = self.n.max(other.n);
        if self.idx == other.idx {
            let m = self.m();
            let (mut d, mut idx, pool) = buffers(self.pool.as_ref(), 0);
            d.extend(self.d.iter().zip(&other.d).map(|(a, b)| a0 * b + b0 * a));
            idx.extend_from_slice(&self.idx);
            let mut out = Self {
                c: a0 * b0,
                n,
                idx,
                d,
                pool,
            };
            let (_, h) = out.d.split_at_mut(m);
            outer_same(h, m, self.g(), other.g(), 1.0);
            return out;
        }
        let mut out = Self::on_union(n, &self.idx, &other.idx, self.pool.as_ref());
        out.c = a0 * b0;
        out.add_product_parts(self, other, 1.0);
        out
    }

    /// Adds the non-constant part of `k·a·b` to a series whose support contains both.
    fn add_product_parts(&mut self, a: &Self, b: &Self, k: f64) {
        let big = self.m();
        let (d, idx, n) = (&mut self.d, &self.idx, self.n);
        let _ = positions_in(idx, n, &a.idx, |pa| {
            positions_in(idx, n, &b.idx, |pb| {
                scatter(d, big, &b.d, pb, k * a.c);
                scatter(d, big, &a.d, pa, k * b.c);
                outer(&mut d[big..], big, a.g(), pa, b.g(), pb, k);
            })
        });
    }
}

/// Whether the support `idx` of a series of `n` variables is all of them and contains `sub`:
/// then every variable's position is its index. Accumulators (the system's totals) are stored
/// that way, and this spares them the search for positions.
#[inline]
fn within_all(idx: &[u32], n: usize, sub: &[u32]) -> bool {
    idx.len() == n && sub.last().is_none_or(|&l| (l as usize) < n)
}

/// Calls `f` with the positions in `idx` (the support of a series of `n` variables) of the
/// entries of `sub`, or returns `None` if `sub` is not contained in `idx`.
#[inline]
fn positions_in<R>(idx: &[u32], n: usize, sub: &[u32], f: impl FnOnce(&[u32]) -> R) -> Option<R> {
    if within_all(idx, n, sub) {
        Some(f(sub))
    } else {
        with_positions(sub, idx, f)
    }
}

impl PartialEq for Series {
    /// Equal as polynomials (coefficients off the support count as zero).
    fn eq(&self, other: &Self) -> bool {
        if self.c != other.c {
            return false;
        }
        if self.idx == other.idx {
            return self.d == other.d;
        }
        let pool = self.pool.as_ref().or(other.pool.as_ref());
        let a = self.spread_onto(Self::on_union(self.n, &self.idx, &other.idx, pool));
        let b = other.spread_onto(Self::on_union(self.n, &self.idx, &other.idx, pool));
        a.d == b.d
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
