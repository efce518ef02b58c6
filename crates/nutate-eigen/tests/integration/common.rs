//! Helpers shared by the integration tests (included with `mod common;`).
#![allow(dead_code)]

use nalgebra::DMatrix;
use nutate_eigen::C64;

/// The companion matrix of the monic polynomial xⁿ + c[n−1] xⁿ⁻¹ + … + c[0]: ones on the
/// subdiagonal, −c in the last column.
pub fn companion(c: &[f64]) -> DMatrix<f64> {
    let n = c.len();
    let mut a = DMatrix::zeros(n, n);
    for i in 1..n {
        a[(i, i - 1)] = 1.0;
    }
    for i in 0..n {
        a[(i, n - 1)] = -c[i];
    }
    a
}

/// Coefficients c (low to high, monic omitted) of ∏ (x − r_k) for real roots.
pub fn poly_from_real_roots(roots: &[f64]) -> Vec<f64> {
    let mut p = vec![1.0];
    for &r in roots {
        let mut q = vec![0.0; p.len() + 1];
        for (k, &pk) in p.iter().enumerate() {
            q[k + 1] += pk;
            q[k] -= r * pk;
        }
        p = q;
    }
    p.pop();
    p
}

/// For each expected value, the distance to the nearest computed one, with each computed
/// value used once (greedy on the expected order).
pub fn match_distances(computed: &[C64], expected: &[C64]) -> Vec<f64> {
    assert_eq!(computed.len(), expected.len());
    let mut used = vec![false; computed.len()];
    expected
        .iter()
        .map(|e| {
            let (k, d) = computed
                .iter()
                .enumerate()
                .filter(|(k, _)| !used[*k])
                .map(|(k, c)| (k, (c - e).norm()))
                .min_by(|x, y| x.1.total_cmp(&y.1))
                .expect("a value left");
            used[k] = true;
            d
        })
        .collect()
}

/// The first eigenvalue of `reference` (with condition numbers `kappa`) whose match in
/// `computed` ([`match_distances`]) is farther than the bound of two backward-stable solves
/// of A: each eigenvalue is exact for a matrix within c n ε ‖A‖_F of A, so it moves by at
/// most c n ε ‖A‖_F κ_k (first order); with c = 10 and both errors added, 20 n ε ‖A‖_F κ_k,
/// plus 8 ε ‖A‖_F for the reference's own rounding. Eigenvalues whose bound exceeds ‖A‖_F
/// are skipped (first-order theory is void there). Returns (λ, distance, bound).
pub fn beyond_backward_error(
    reference: &[C64],
    kappa: &[f64],
    computed: &[C64],
    anorm: f64,
) -> Option<(C64, f64, f64)> {
    let n = reference.len() as f64;
    match_distances(computed, reference)
        .into_iter()
        .zip(reference)
        .zip(kappa)
        .map(|((d, &l), &k)| {
            let bound = 20.0 * n * f64::EPSILON * anorm * k + 8.0 * f64::EPSILON * anorm;
            (l, d, bound)
        })
        .find(|&(_, d, bound)| bound < anorm && d > bound)
}

/// The largest of [`match_distances`]: the worst error of the computed values.
pub fn worst_match(computed: &[C64], expected: &[C64]) -> f64 {
    match_distances(computed, expected)
        .into_iter()
        .fold(0.0, f64::max)
}

/// A deterministic pseudo-random matrix with entries in [−1, 1) (xorshift).
pub fn pseudo_random(n: usize, seed: u64) -> DMatrix<f64> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    DMatrix::from_fn(n, n, |_, _| {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    })
}

/// The cyclic companion matrix of xⁿ = c (ones on the subdiagonal, c in the top right
/// corner): its eigenvalues are c^(1/n) e^(2πik/n), k = 0 … n − 1.
pub fn cyclic_companion(n: usize, c: f64) -> DMatrix<f64> {
    let mut a = DMatrix::zeros(n, n);
    for i in 1..n {
        a[(i, i - 1)] = 1.0;
    }
    a[(0, n - 1)] = c;
    a
}

/// The roots of xⁿ = c (the eigenvalues of [`cyclic_companion`]).
pub fn cyclic_roots(n: usize, c: f64) -> Vec<C64> {
    let r = c.powf(1.0 / n as f64);
    (0..n)
        .map(|k| C64::from_polar(r, 2.0 * std::f64::consts::PI * k as f64 / n as f64))
        .collect()
}

/// Condition numbers κ_k = ‖y_k‖‖x_k‖/|y_kᴴx_k| from the right vectors V (unit columns) and
/// the left ones, the rows of V⁻¹ (y_kᴴ V = e_kᵀ, so y_kᴴ x_k = 1). None if V is singular
/// to working precision (a defective matrix, where the first-order bound does not hold).
pub fn condition_numbers(v: &DMatrix<C64>) -> Option<Vec<f64>> {
    let inv = v.clone().try_inverse()?;
    Some(
        (0..v.ncols())
            .map(|k| inv.row(k).norm() * v.column(k).norm())
            .collect(),
    )
}
