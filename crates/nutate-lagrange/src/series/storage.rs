//! Coefficient storage of [`Series`](super::Series): recycled buffers, supports (sorted
//! variable indices) and the scatter kernels that add a series stored on one support into a
//! series stored on a larger one.
//!
//! A series stores coefficients only for the variables it depends on (its support), as a
//! gradient over the support followed by the packed upper triangle of the Hessian over the
//! support. A component's energy depends on the attitude of its frame chain and on its own
//! coordinates only, so its series are a few variables wide even when the system has many: the
//! products that dominate an expansion cost O(m²) in the support size m, not in 2·dof.

use core::cell::RefCell;
use std::rc::Rc;

/// Recycled (coefficients, support) buffer pairs of one thread: a 36-variable series needs
/// 5.6 kB, above glibc's thread-cache size, so recycling them here instead of in malloc halves
/// an expansion. Pairs, so that a series costs one pool access to create and one to drop.
///
/// Every series with storage holds a handle to the pool its buffers came from, and a series
/// computed from others takes its buffers from an operand's pool: only a new variable (and a
/// new accumulator) looks the thread's pool up. A thread-local look-up inside a `dlopen`ed
/// library (the Python extension) is a call to `__tls_get_addr`; one per series made and one
/// per series dropped were 1.7 % of a Python `eigen()` (docs/python.md).
#[derive(Default)]
pub(crate) struct Pool(RefCell<Vec<(Vec<f64>, Vec<u32>)>>);

impl core::fmt::Debug for Pool {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let n = self.0.try_borrow().map_or(0, |v| v.len());
        write!(f, "Pool({n} buffer pairs)")
    }
}

thread_local! {
    /// The pool of this thread, handed to new variables and accumulators.
    static POOL: Rc<Pool> = Rc::new(Pool::default());
}

/// Most buffer pairs kept per pool.
const POOL_LIMIT: usize = 512;

/// Supports up to this size map their positions on the stack.
pub(super) const STACK_POSITIONS: usize = 64;

/// Number of stored coefficients (gradient and packed Hessian) on a support of size `m`.
#[inline]
pub(super) const fn storage_len(m: usize) -> usize {
    m + m * (m + 1) / 2
}

/// Index of `(i, j)`, `i ≤ j`, in the packed upper triangle of an `m × m` matrix.
#[inline]
pub(super) fn packed(m: usize, i: usize, j: usize) -> usize {
    debug_assert!(i <= j && j < m);
    i * (2 * m - i + 1) / 2 + (j - i)
}

/// The pool of `from` (the pool of an operand), or this thread's pool if there is none;
/// `None` only during thread teardown (the buffers are then allocated and freed).
pub(super) fn pool_or_thread(from: Option<&Rc<Pool>>) -> Option<Rc<Pool>> {
    match from {
        Some(p) => Some(Rc::clone(p)),
        None => POOL.try_with(Rc::clone).ok(),
    }
}

/// A zeroed coefficient buffer of `len` entries, an empty support buffer, and the pool they
/// return to: the pool of `from` (an operand's) or this thread's, recycled from it if it has
/// a pair.
pub(super) fn buffers(
    from: Option<&Rc<Pool>>,
    len: usize,
) -> (Vec<f64>, Vec<u32>, Option<Rc<Pool>>) {
    let pool = pool_or_thread(from);
    match pool.as_ref().and_then(|p| p.0.borrow_mut().pop()) {
        Some((mut d, mut idx)) => {
            d.clear();
            d.resize(len, 0.0);
            idx.clear();
            (d, idx, pool)
        }
        None => (vec![0.0; len], Vec::new(), pool),
    }
}

/// Returns buffers to `pool` (while it holds fewer than its limit).
pub(super) fn recycle(pool: &Pool, d: Vec<f64>, idx: Vec<u32>) {
    if d.capacity() > 0 || idx.capacity() > 0 {
        let mut p = pool.0.borrow_mut();
        if p.len() < POOL_LIMIT {
            p.push((d, idx));
        }
    }
}

/// The sorted union of two sorted supports, written into `out`.
pub(super) fn union_into(a: &[u32], b: &[u32], out: &mut Vec<u32>) {
    out.clear();
    out.reserve(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        match a[i].cmp(&b[j]) {
            core::cmp::Ordering::Less => {
                out.push(a[i]);
                i += 1;
            }
            core::cmp::Ordering::Greater => {
                out.push(b[j]);
                j += 1;
            }
            core::cmp::Ordering::Equal => {
                out.push(a[i]);
                i += 1;
                j += 1;
            }
        }
    }
    out.extend_from_slice(&a[i..]);
    out.extend_from_slice(&b[j..]);
}

/// The sorted union of two sorted supports written into the front of `out` (at least
/// `a.len() + b.len()` long); returns its length.
pub(super) fn union_into_slice(a: &[u32], b: &[u32], out: &mut [u32]) -> usize {
    let (mut i, mut j, mut k) = (0, 0, 0);
    while i < a.len() || j < b.len() {
        let v = match (a.get(i), b.get(j)) {
            (Some(&x), Some(&y)) if x == y => {
                i += 1;
                j += 1;
                x
            }
            (Some(&x), Some(&y)) if x < y => {
                i += 1;
                x
            }
            (Some(&x), None) => {
                i += 1;
                x
            }
            (_, Some(&y)) => {
                j += 1;
                y
            }
            (None, None) => break,
        };
        out[k] = v;
        k += 1;
    }
    k
}

/// Writes the position in `sup` of every entry of `sub` into `out`; false if some entry of
/// `sub` is not in `sup` (both sorted).
fn fill_positions(sub: &[u32], sup: &[u32], out: &mut [u32]) -> bool {
    let mut k = 0;
    for (o, &v) in out.iter_mut().zip(sub) {
        while k < sup.len() && sup[k] < v {
            k += 1;
        }
        if k == sup.len() || sup[k] != v {
            return false;
        }
        // Supports are far below u32::MAX entries (a series of 2^16 variables would need
        // 2^31 coefficients).
        *o = k as u32;
    }
    true
}

/// Calls `f` with the positions in `sup` of the entries of `sub`, or returns `None` if `sub`
/// is not contained in `sup`.
pub(super) fn with_positions<R>(
    sub: &[u32],
    sup: &[u32],
    f: impl FnOnce(&[u32]) -> R,
) -> Option<R> {
    if sub.len() <= STACK_POSITIONS {
        let mut buf = [0u32; STACK_POSITIONS];
        let p = &mut buf[..sub.len()];
        fill_positions(sub, sup, p).then(|| f(p))
    } else {
        let mut p = vec![0u32; sub.len()];
        fill_positions(sub, sup, &mut p).then(|| f(&p))
    }
}

/// `dst += k·src` where `src` (support size `m`) sits at positions `p` of `dst`'s support
/// (size `big`): gradient and Hessian.
pub(super) fn scatter(dst: &mut [f64], big: usize, src: &[f64], p: &[u32], k: f64) {
    let m = p.len();
    let (dg, dh) = dst.split_at_mut(big);
    let (sg, sh) = src.split_at(m);
    for (&pi, &v) in p.iter().zip(sg) {
        dg[pi as usize] += k * v;
    }
    for i in 0..m {
        let pi = p[i] as usize;
        let (base_s, base_d) = (packed(m, i, i), packed(big, pi, pi));
        for j in i..m {
            dh[base_d + (p[j] as usize - pi)] += k * sh[base_s + (j - i)];
        }
    }
}

/// `h += k · sym(a bᵀ)` on a support of size `big`, where the gradients `a` and `b` sit at
/// positions `pa` and `pb`: the coefficients of `k (a·x)(b·x)` (`hᵢⱼ += k(aᵢbⱼ + aⱼbᵢ)` for
/// i < j, `hᵢᵢ += k aᵢbᵢ`). Zero entries are skipped: kinematic gradients are sparse.
pub(super) fn outer(
    h: &mut [f64],
    big: usize,
    a: &[f64],
    pa: &[u32],
    b: &[f64],
    pb: &[u32],
    k: f64,
) {
    for (&x, &p) in a.iter().zip(pa) {
        if x == 0.0 {
            continue;
        }
        let kx = k * x;
        for (&y, &q) in b.iter().zip(pb) {
            if y == 0.0 {
                continue;
            }
            let (lo, hi) = if p <= q { (p, q) } else { (q, p) };
            h[packed(big, lo as usize, hi as usize)] += kx * y;
        }
    }
}

/// `h += k · sym(a bᵀ)` for gradients on the same support as `h` (size `m`); see [`outer`].
pub(super) fn outer_same(h: &mut [f64], m: usize, a: &[f64], b: &[f64], k: f64) {
    let mut idx = [0usize; STACK_POSITIONS];
    let mut nz = 0;
    for i in 0..m {
        if a[i] != 0.0 || b[i] != 0.0 {
            if nz == idx.len() {
                return outer_dense(h, m, a, b, k);
            }
            idx[nz] = i;
            nz += 1;
        }
    }
    let idx = &idx[..nz];
    for (p, &i) in idx.iter().enumerate() {
        let (ai, bi) = (k * a[i], k * b[i]);
        let base = packed(m, i, i);
        h[base] += ai * b[i];
        for &j in &idx[p + 1..] {
            h[base + (j - i)] += ai * b[j] + bi * a[j];
        }
    }
}

fn outer_dense(h: &mut [f64], m: usize, a: &[f64], b: &[f64], k: f64) {
    for i in 0..m {
        let (ai, bi) = (k * a[i], k * b[i]);
        let base = packed(m, i, i);
        h[base] += ai * b[i];
        let row = &mut h[base + 1..base + (m - i)];
        for ((hv, aj), bj) in row.iter_mut().zip(&a[i + 1..]).zip(&b[i + 1..]) {
            *hv += ai * bj + bi * aj;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::Series;
    use super::{union_into, union_into_slice};
    use proptest::prelude::*;
    use std::rc::Rc;

    /// A series computed from others takes its storage from their pool and returns it there
    /// when dropped, so that only new variables look the thread's pool up.
    #[test]
    fn storage_comes_from_and_returns_to_the_operands_pool() {
        let x = Series::variable(4, 1, 0.5);
        let y = Series::variable(4, 2, 0.25);
        let pool = Rc::clone(x.pool.as_ref().expect("a variable has storage"));
        assert!(Rc::ptr_eq(&pool, y.pool.as_ref().expect("storage")));
        pool.0.borrow_mut().clear();
        let product = &x * &y;
        assert!(Rc::ptr_eq(&pool, product.pool.as_ref().expect("storage")));
        drop(product);
        assert_eq!(pool.0.borrow().len(), 1, "the product's buffers went back");
        let scaled = &x * 2.0;
        assert_eq!(pool.0.borrow().len(), 0, "the scaled copy reused them");
        assert!(Rc::ptr_eq(&pool, scaled.pool.as_ref().expect("storage")));
        // A sum that grows its support re-stores its copy of `x` on the union: the copy's
        // buffers go back to the pool.
        let sum = &x + &y;
        assert_eq!(pool.0.borrow().len(), 1);
        assert!(Rc::ptr_eq(&pool, sum.pool.as_ref().expect("storage")));
        assert!(Series::constant(2.0).pool.is_none());
    }

    proptest! {
        /// The stack union is the heap union: same entries, same order.
        #[test]
        fn the_slice_union_is_the_vector_union(
            a in prop::collection::btree_set(0u32..40, 0..20),
            b in prop::collection::btree_set(0u32..40, 0..20),
        ) {
            let (a, b): (Vec<u32>, Vec<u32>) = (a.into_iter().collect(), b.into_iter().collect());
            let mut heap = Vec::new();
            union_into(&a, &b, &mut heap);
            let mut stack = [0u32; 40];
            let len = union_into_slice(&a, &b, &mut stack);
            prop_assert_eq!(&stack[..len], &heap[..]);
        }
    }
}
