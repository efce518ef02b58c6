//! Unit tests of the block swaps ([`crate::reorder`]), aggressive early deflation
//! ([`crate::aed`]) and the multishift iteration ([`crate::multishift`]) with forced
//! parameters, so that small matrices exercise the large-matrix path.
//!
//! Tolerances: an orthogonal similarity computed with k Householder reflectors or Givens
//! rotations per entry has backward error of order k ε ‖A‖ (Golub & Van Loan §5.1.10,
//! Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., §19.3); the QR
//! iterations apply O(n) transformations to every entry, so ‖A Z − Z T‖_F ≤ c n ε ‖A‖_F and
//! ‖ZᵀZ − 𝟙‖_F ≤ c n ε with c = 10 cover them with margin (the observed constants are 0.1–1).
//! Two backward-stable results for the same matrix have eigenvalues within
//! 2 c n ε ‖A‖_F κ_k of each other (κ_k the condition number of eigenvalue k, first order);
//! for normal matrices κ_k = 1.

use crate::bulges::{ShiftPair, SweepScratch, multishift_sweep};
use crate::hessenberg::{Extent, clear_below_subdiagonal, form_q, reduce};
use crate::multishift::{Params, Scratch, multishift_qr};
use crate::qr::francis_qr;
use crate::reorder::{block_order, move_up, swap_blocks};
use crate::{C64, Select, faer_eigenpairs};
use nalgebra::DMatrix;
use proptest::prelude::*;

const EPS: f64 = f64::EPSILON;

fn at(n: usize, i: usize, j: usize) -> usize {
    i + j * n
}

/// Deterministic entries in [−1, 1) (xorshift).
fn pseudo_random(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    (0..n * n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect()
}

fn to_matrix(a: &[f64], n: usize) -> DMatrix<f64> {
    DMatrix::from_column_slice(n, n, a)
}

/// An orthogonal matrix from the QR factorization of a pseudo-random one.
fn orthogonal(n: usize, seed: u64) -> DMatrix<f64> {
    to_matrix(&pseudo_random(n, seed), n).qr().q()
}

/// ‖A Z − Z T‖_F / ‖A‖_F and ‖ZᵀZ − 𝟙‖_F.
fn schur_errors(a: &DMatrix<f64>, z: &[f64], t: &[f64], n: usize) -> (f64, f64) {
    let zm = to_matrix(z, n);
    let tm = to_matrix(t, n);
    let back = (a * &zm - &zm * tm).norm() / a.norm().max(f64::MIN_POSITIVE);
    let orth = (zm.transpose() * &zm - DMatrix::identity(n, n)).norm();
    (back, orth)
}

/// T is quasi-triangular with standardized 2×2 blocks: zero below the subdiagonal, no two
/// consecutive non-zero subdiagonal entries, and each 2×2 block with equal diagonal entries
/// and off-diagonal entries of opposite sign.
fn assert_standard_schur(t: &[f64], n: usize) {
    for j in 0..n {
        for i in j + 2..n {
            assert!(t[at(n, i, j)] == 0.0, "T({i}, {j}) = {:e}", t[at(n, i, j)]);
        }
    }
    for j in 0..n.saturating_sub(1) {
        let c = t[at(n, j + 1, j)];
        if c != 0.0 {
            assert!(
                j + 2 >= n || t[at(n, j + 2, j + 1)] == 0.0,
                "two consecutive subdiagonal entries at {j}"
            );
            let (a, b, d) = (t[at(n, j, j)], t[at(n, j, j + 1)], t[at(n, j + 1, j + 1)]);
            assert!(
                (a - d).abs() <= 4.0 * EPS * a.abs().max(d.abs()),
                "block {j}: {a} vs {d}"
            );
            assert!(b * c < 0.0, "block {j}: b = {b:e}, c = {c:e} of equal sign");
        }
    }
}

/// Eigenvalues of the diagonal blocks of a standardized Schur form.
fn schur_eigenvalues(t: &[f64], n: usize) -> Vec<C64> {
    let mut out = Vec::with_capacity(n);
    let mut j = 0;
    while j < n {
        if block_order(t, n, j) == 2 {
            let (a, b, c) = (t[at(n, j, j)], t[at(n, j, j + 1)], t[at(n, j + 1, j)]);
            let w = (b.abs() * c.abs()).sqrt();
            out.push(C64::new(a, w));
            out.push(C64::new(a, -w));
            j += 2;
        } else {
            out.push(C64::new(t[at(n, j, j)], 0.0));
            j += 1;
        }
    }
    out
}

/// Largest distance from each of `x` to the nearest unused of `y`, each divided by its
/// bound (greedy matching).
fn worst_ratio(x: &[C64], y: &[C64], bound: impl Fn(usize) -> f64) -> f64 {
    let mut used = vec![false; y.len()];
    let mut worst = 0.0_f64;
    for (k, v) in x.iter().enumerate() {
        let (j, d) = y
            .iter()
            .enumerate()
            .filter(|(j, _)| !used[*j])
            .map(|(j, w)| (j, (w - v).norm()))
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .expect("as many values as expected");
        used[j] = true;
        worst = worst.max(d / bound(k));
    }
    worst
}

// ---------------------------------------------------------------------------------------
// Block swaps.

/// A quasi-triangular T of order n with standardized blocks of the given orders and
/// eigenvalues (`eig[k]` = (re, im ≥ 0) for block k), pseudo-random strictly upper part.
fn quasi_triangular(orders: &[usize], eig: &[(f64, f64)], seed: u64) -> (Vec<f64>, usize) {
    let n: usize = orders.iter().sum();
    let r = pseudo_random(n, seed);
    let mut t = vec![0.0; n * n];
    for j in 0..n {
        for i in 0..j {
            t[at(n, i, j)] = r[at(n, i, j)];
        }
    }
    let mut p = 0;
    for (&o, &(re, im)) in orders.iter().zip(eig) {
        if o == 1 {
            t[at(n, p, p)] = re;
        } else {
            // [re, b; c, re] with b c = −im², |b| ≠ |c| in general.
            let b = 1.5 * im.max(1e-3);
            let c = -im * im / b;
            t[at(n, p, p)] = re;
            t[at(n, p + 1, p + 1)] = re;
            t[at(n, p, p + 1)] = b;
            t[at(n, p + 1, p)] = c;
        }
        p += o;
    }
    (t, n)
}

fn identity(n: usize) -> Vec<f64> {
    let mut z = vec![0.0; n * n];
    for i in 0..n {
        z[at(n, i, i)] = 1.0;
    }
    z
}

fn block_values(t: &[f64], n: usize, p: usize, o: usize) -> Vec<C64> {
    let mut sub = vec![0.0; o * o];
    for j in 0..o {
        for i in 0..o {
            sub[at(o, i, j)] = t[at(n, p + i, p + j)];
        }
    }
    schur_eigenvalues(&sub, o)
}

fn check_swap(
    n1: usize,
    n2: usize,
    e1: (f64, f64),
    e2: (f64, f64),
    seed: u64,
) -> Result<(), TestCaseError> {
    // Blocks: a 1×1 in front, then the pair at j1 = 1, then a 1×1 behind.
    let orders = [1, n1, n2, 1];
    let eig = [(0.3, 0.0), e1, e2, (-0.7, 0.0)];
    let (t0, n) = quasi_triangular(&orders, &eig, seed);
    let a = to_matrix(&t0, n);
    let mut t = t0.clone();
    let mut z = identity(n);
    let before2 = block_values(&t0, n, 1 + n1, n2);
    let before1 = block_values(&t0, n, 1, n1);
    match swap_blocks(&mut t, n, Some(&mut z), 1, n1, n2) {
        Ok(()) => {
            let (back, orth) = schur_errors(&a, &z, &t, n);
            prop_assert!(back <= 10.0 * n as f64 * EPS, "‖AZ − ZT‖/‖A‖ = {back:e}");
            prop_assert!(orth <= 10.0 * n as f64 * EPS, "‖ZᵀZ − 1‖ = {orth:e}");
            assert_standard_schur(&t, n);
            prop_assert!(t[at(n, 1 + n2, n2)] == 0.0, "the blocks are still coupled");
            prop_assert_eq!(block_order(&t, n, 1), if e2.1 > 0.0 { n2 } else { 1 });
            // The exchanged blocks carry each other's eigenvalues. Their sensitivity is
            // ‖T‖/sep (sep ≥ the gap between the blocks' eigenvalues); 1e3 ε ‖T‖/gap
            // bounds it with the constant of the swap's backward error.
            let gap = before1
                .iter()
                .flat_map(|x| before2.iter().map(move |y| (x - y).norm()))
                .fold(f64::INFINITY, f64::min);
            let tol = 1e3 * EPS * a.norm() / gap.max(1e-3);
            let after1 = block_values(&t, n, 1, n2);
            let after2 = block_values(&t, n, 1 + n2, n1);
            prop_assert!(
                worst_ratio(&after1, &before2, |_| tol) <= 1.0,
                "{after1:?} vs {before2:?}"
            );
            prop_assert!(
                worst_ratio(&after2, &before1, |_| tol) <= 1.0,
                "{after2:?} vs {before1:?}"
            );
        }
        Err(r) => {
            // A refused swap changes nothing.
            prop_assert!(r.residual > r.threshold);
            prop_assert!(t == t0 && z == identity(n), "a refused swap changed T or Z");
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Every combination of block orders, eigenvalues in a box: the swap is an orthogonal
    /// similarity to ~n ε, leaves a standardized Schur form, and exchanges the eigenvalues;
    /// or it is refused and nothing changes.
    #[test]
    fn swapping_blocks_preserves_eigenvalues_and_orthogonality(
        n1 in 1usize..=2, n2 in 1usize..=2,
        r1 in -3.0..3.0f64, i1 in 0.2..2.0f64, r2 in -3.0..3.0f64, i2 in 0.2..2.0f64,
        seed in 1u64..1000,
    ) {
        let e1 = (r1, if n1 == 2 { i1 } else { 0.0 });
        let e2 = (r2, if n2 == 2 { i2 } else { 0.0 });
        check_swap(n1, n2, e1, e2, seed)?;
    }
}

#[test]
fn nearly_equal_blocks_are_swapped_accurately_or_refused() {
    // Equal complex pairs and equal real eigenvalues: the Sylvester equation is singular.
    for (n1, n2) in [(1, 1), (1, 2), (2, 1), (2, 2)] {
        let e = (0.5, if n1 == 2 { 1.0 } else { 0.0 });
        let f = (0.5, if n2 == 2 { 1.0 } else { 0.0 });
        for seed in 1..20 {
            check_swap(n1, n2, e, f, seed).unwrap();
        }
    }
}

#[test]
fn moving_a_block_to_the_top_keeps_the_schur_form() {
    let orders = [2, 1, 2, 1, 1, 2, 1, 2];
    let eig = [
        (1.0, 0.5),
        (-2.0, 0.0),
        (0.3, 1.7),
        (2.5, 0.0),
        (-0.4, 0.0),
        (-1.5, 0.8),
        (0.9, 0.0),
        (3.0, 0.25),
    ];
    let (t0, n) = quasi_triangular(&orders, &eig, 7);
    let a = to_matrix(&t0, n);
    let all = schur_eigenvalues(&t0, n);
    for from in [n - 2, n - 3] {
        let mut t = t0.clone();
        let mut z = identity(n);
        let o = block_order(&t, n, from);
        let moving = block_values(&t0, n, from, o);
        let got = move_up(&mut t, n, Some(&mut z), from, 0).expect("well separated blocks move");
        assert_eq!(got, 0);
        let (back, orth) = schur_errors(&a, &z, &t, n);
        assert!(
            back <= 10.0 * n as f64 * EPS && orth <= 10.0 * n as f64 * EPS,
            "{back:e} {orth:e}"
        );
        assert_standard_schur(&t, n);
        let tol = 1e3 * EPS * a.norm();
        assert!(worst_ratio(&block_values(&t, n, 0, o), &moving, |_| tol) <= 1.0);
        assert!(worst_ratio(&schur_eigenvalues(&t, n), &all, |_| tol) <= 1.0);
    }
}

// ---------------------------------------------------------------------------------------
// The multishift iteration with aggressive early deflation.

/// H = Qᵀ A Q (Hessenberg) and Q.
fn hessenberg(a: &[f64], n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut h = a.to_vec();
    let mut tau = vec![0.0; n];
    let mut work = vec![0.0; 2 * n];
    reduce(&mut h, n, 0, n - 1, &mut tau, &mut work, Extent::Full);
    let mut q = vec![0.0; n * n];
    form_q(&h, n, 0, n - 1, &tau, &mut q);
    clear_below_subdiagonal(&mut h, n);
    (h, q)
}

/// Condition numbers of A's eigenvalues (faer's right vectors, the rows of their inverse
/// as left vectors), matched to `values`; None when the vectors are singular.
fn condition_numbers(a: &DMatrix<f64>, values: &[C64]) -> Option<Vec<f64>> {
    let p = faer_eigenpairs(a, Select::All, None).ok()?;
    let inv = p.vectors.clone().try_inverse()?;
    let kappa: Vec<f64> = (0..a.nrows())
        .map(|k| inv.row(k).norm() * p.vectors.column(k).norm())
        .collect();
    // κ of the faer value nearest to each of ours.
    Some(
        values
            .iter()
            .map(|v| {
                let (k, _) = p
                    .values
                    .iter()
                    .enumerate()
                    .map(|(k, w)| (k, (w - v).norm()))
                    .min_by(|x, y| x.1.total_cmp(&y.1))
                    .expect("non-empty");
                kappa[k]
            })
            .collect(),
    )
}

/// Runs the multishift iteration (forced parameters) on A's Hessenberg form twice — without
/// and with the Schur vectors — and the double-shift iteration once; checks the Schur form
/// and that all three give the same eigenvalues within the κ-bound. Returns the sweeps.
fn check_multishift(a: &[f64], n: usize, params: Params, exact: Option<&[C64]>) -> usize {
    let am = to_matrix(a, n);
    let (h0, q) = hessenberg(a, n);
    let mut scratch = Scratch::default();
    let (mut wr, mut wi) = (vec![0.0; n], vec![0.0; n]);
    // Double-shift reference.
    let mut hd = h0.clone();
    francis_qr(&mut hd, n, 0, n - 1, &mut wr, &mut wi, None, 30).expect("double shift converges");
    let reference: Vec<C64> = wr.iter().zip(&wi).map(|(&r, &i)| C64::new(r, i)).collect();
    // Eigenvalues only.
    let mut hv = h0.clone();
    let sweeps = multishift_qr(
        &mut hv,
        n,
        0,
        n - 1,
        &mut wr,
        &mut wi,
        None,
        30,
        params,
        &mut scratch,
    )
    .expect("multishift converges");
    let only: Vec<C64> = wr.iter().zip(&wi).map(|(&r, &i)| C64::new(r, i)).collect();
    // Schur form.
    let mut t = h0.clone();
    let mut z = q.clone();
    multishift_qr(
        &mut t,
        n,
        0,
        n - 1,
        &mut wr,
        &mut wi,
        Some(&mut z),
        30,
        params,
        &mut scratch,
    )
    .expect("multishift converges with vectors");
    let schur: Vec<C64> = wr.iter().zip(&wi).map(|(&r, &i)| C64::new(r, i)).collect();
    let (back, orth) = schur_errors(&am, &z, &t, n);
    assert!(back <= 10.0 * n as f64 * EPS, "‖AZ − ZT‖/‖A‖ = {back:e}");
    assert!(orth <= 10.0 * n as f64 * EPS, "‖ZᵀZ − 1‖ = {orth:e}");
    assert_standard_schur(&t, n);
    // The reported values are those of T's blocks.
    assert!(worst_ratio(&schur_eigenvalues(&t, n), &schur, |_| 4.0 * EPS * am.norm()) <= 1.0);
    let anorm = am.norm();
    let kappa = condition_numbers(&am, &only).unwrap_or_else(|| vec![1.0; n]);
    let bound = |k: usize| 20.0 * n as f64 * EPS * anorm * kappa[k].max(1.0);
    assert!(
        worst_ratio(&only, &reference, bound) <= 1.0,
        "values-only vs double shift"
    );
    assert!(
        worst_ratio(&schur, &reference, bound) <= 1.0,
        "Schur vs double shift"
    );
    if let Some(e) = exact {
        assert!(worst_ratio(&only, e, bound) <= 1.0, "values-only vs exact");
    }
    sweeps
}

fn forced(window: usize, shifts: usize) -> Params {
    Params {
        crossover: 12,
        small: 12,
        window,
        shifts,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    /// Random dense matrices of order 13–70 through the large-matrix path with small
    /// windows and shift counts.
    #[test]
    fn multishift_agrees_with_double_shift_on_random_matrices(
        n in 13usize..=70, seed in 1u64..10_000, window in 2usize..=16, shifts in 1usize..=6,
    ) {
        check_multishift(&pseudo_random(n, seed), n, forced(window, 2 * shifts), None);
    }
}

/// Q D Qᵀ for a block-diagonal D (1×1 reals, 2×2 rotations-and-scalings), Q orthogonal:
/// a normal matrix with the given spectrum (κ = 1).
fn normal_with_spectrum(values: &[(f64, f64)], seed: u64) -> (Vec<f64>, usize, Vec<C64>) {
    let n: usize = values.iter().map(|v| if v.1 != 0.0 { 2 } else { 1 }).sum();
    let mut d = DMatrix::zeros(n, n);
    let mut exact = Vec::new();
    let mut p = 0;
    for &(re, im) in values {
        if im == 0.0 {
            d[(p, p)] = re;
            exact.push(C64::new(re, 0.0));
            p += 1;
        } else {
            d[(p, p)] = re;
            d[(p + 1, p + 1)] = re;
            d[(p, p + 1)] = im;
            d[(p + 1, p)] = -im;
            exact.push(C64::new(re, im));
            exact.push(C64::new(re, -im));
            p += 2;
        }
    }
    let q = orthogonal(n, seed);
    let a = &q * d * q.transpose();
    (a.as_slice().to_vec(), n, exact)
}

#[test]
fn many_complex_pairs() {
    // 40 lightly damped modes: λ = −ζω ± iω, as in a flexible spacecraft.
    let values: Vec<(f64, f64)> = (1..=40)
        .map(|k| (-0.002 * k as f64, 0.3 * k as f64))
        .collect();
    let (a, n, exact) = normal_with_spectrum(&values, 11);
    for (w, s) in [(6, 4), (16, 10), (30, 12)] {
        check_multishift(&a, n, forced(w, s), Some(&exact));
    }
}

#[test]
fn clustered_eigenvalues() {
    // Three tight clusters (spacing 1e-9) and a few well separated values.
    let mut values: Vec<(f64, f64)> = Vec::new();
    for c in [1.0, -2.0, 0.5] {
        for k in 0..12 {
            values.push((c + 1e-9 * k as f64, 0.0));
        }
    }
    for k in 0..6 {
        values.push((0.1 * k as f64, 1.0 + 1e-9 * k as f64));
    }
    let (a, n, exact) = normal_with_spectrum(&values, 5);
    check_multishift(&a, n, forced(10, 6), Some(&exact));
}

#[test]
fn cyclic_companion_matrices() {
    // x^n = c: ones on the subdiagonal, c in the corner; roots c^(1/n) e^(2πik/n). The
    // double-shift iteration needs exceptional shifts here; the roots are perfectly
    // conditioned for the diagonally similar normal matrix c^(1/n) P, and the Hessenberg
    // form is the matrix itself.
    for (n, c) in [(40, 1.7748), (64, 1.0), (33, 0.3)] {
        let mut a = vec![0.0; n * n];
        for i in 1..n {
            a[at(n, i, i - 1)] = 1.0;
        }
        a[at(n, 0, n - 1)] = c;
        let r = f64::powf(c, 1.0 / n as f64);
        let exact: Vec<C64> = (0..n)
            .map(|k| C64::from_polar(r, 2.0 * std::f64::consts::PI * k as f64 / n as f64))
            .collect();
        let sweeps = check_multishift(&a, n, forced(10, 6), Some(&exact));
        assert!(sweeps < 30 * n, "{sweeps} sweeps at n = {n}");
    }
}

#[test]
fn graded_matrices() {
    // D M D⁻¹ with D = diag(10^(k/4)): entries spanning many decades, no balancing here.
    let n = 36;
    let m = pseudo_random(n, 3);
    let a: Vec<f64> = (0..n * n)
        .map(|idx| {
            let (i, j) = (idx % n, idx / n);
            m[idx] * 10f64.powf((i as f64 - j as f64) / 4.0)
        })
        .collect();
    check_multishift(&a, n, forced(8, 4), None);
}

#[test]
fn already_triangular_blocks() {
    // Upper triangular with a few coupled blocks: many subdiagonal entries exactly zero.
    let n = 48;
    let r = pseudo_random(n, 9);
    let mut a = vec![0.0; n * n];
    for j in 0..n {
        for i in 0..=j {
            a[at(n, i, j)] = r[at(n, i, j)];
        }
        if j % 7 != 6 && j + 1 < n && j > 20 {
            a[at(n, j + 1, j)] = 0.5 + r[at(n, j + 1, j)].abs();
        }
    }
    check_multishift(&a, n, forced(10, 6), None);
    // Entirely triangular: nothing to iterate.
    let mut t = vec![0.0; n * n];
    for j in 0..n {
        for i in 0..=j {
            t[at(n, i, j)] = r[at(n, i, j)];
        }
    }
    let exact: Vec<C64> = (0..n).map(|i| C64::new(t[at(n, i, i)], 0.0)).collect();
    check_multishift(&t, n, forced(10, 6), Some(&exact));
}

#[test]
fn window_covering_the_whole_matrix() {
    for n in [13, 20, 31] {
        let a = pseudo_random(n, n as u64);
        check_multishift(&a, n, forced(n + 5, 4), None);
        check_multishift(&a, n, forced(n - 1, 2), None);
    }
}

#[test]
fn a_multishift_sweep_is_an_orthogonal_similarity() {
    // One sweep with 8 pairs of shifts, chunks of accumulated reflectors, on a 60×60
    // Hessenberg matrix: H stays Hessenberg-similar to A to ~n ε.
    let n = 60;
    let a = pseudo_random(n, 21);
    let am = to_matrix(&a, n);
    let (mut h, mut z) = hessenberg(&a, n);
    let pairs: Vec<ShiftPair> = (0..8)
        .map(|k| ShiftPair {
            sr1: 0.1 * k as f64,
            si1: 0.5,
            sr2: 0.1 * k as f64,
            si2: -0.5,
        })
        .collect();
    let mut s = SweepScratch::default();
    multishift_sweep(&mut h, n, 0, n - 1, &pairs, true, Some(&mut z), &mut s);
    // Clear the (rounding-level) bulge remnants below the subdiagonal before comparing.
    for j in 0..n {
        for i in j + 2..n {
            assert!(h[at(n, i, j)].abs() <= 1e-12, "bulge left at ({i}, {j})");
            h[at(n, i, j)] = 0.0;
        }
    }
    let (back, orth) = schur_errors(&am, &z, &h, n);
    assert!(
        back <= 10.0 * n as f64 * EPS && orth <= 10.0 * n as f64 * EPS,
        "{back:e} {orth:e}"
    );
}
