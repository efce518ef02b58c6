//! Orders at and above the multishift crossovers, where the QR iteration is the
//! aggressive-early-deflation / multishift path (with the Schur form from n = 60, for
//! eigenvalues only from n = 250): the same invariants as `properties` and closed forms with
//! known spectra, through the public entry points. Below n = 250 the eigenvalues-only path is
//! the double-shift iteration, so comparing it with the eigenpairs' values compares the two
//! iterations.

use crate::common::{
    condition_numbers, cyclic_companion, cyclic_roots, match_distances, pseudo_random, worst_match,
};
use nalgebra::DMatrix;
use nutate_eigen::{
    Balancing, C64, EigenError, Options, Select, Solver, SolverChoice, Workspace, faer_eigenvalues,
};
use proptest::prelude::*;

const EPS: f64 = f64::EPSILON;

/// Random n×n matrices, n in 75..=140, entries in [−1, 1], rows and columns graded by
/// 10^(±g), g ≤ 2.
fn large_matrices() -> impl Strategy<Value = DMatrix<f64>> {
    (75usize..=140, 0.0..2.0f64, 1u64..100_000).prop_flat_map(|(n, g, seed)| {
        proptest::collection::vec(-g..=g, n).prop_map(move |e| {
            let m = pseudo_random(n, seed);
            DMatrix::from_fn(n, n, |i, j| m[(i, j)] * 10f64.powf(e[i] - e[j]))
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// As `properties::eigenvalues_agree_with_faer` (the same argued bound
    /// 20 n ε ‖A‖_F κ_k + 8 ε ‖A‖_F), at the orders of the multishift path; the vectors'
    /// residuals ≤ 1e-12 (O(n ε) ≈ 3e-14 in the balanced coordinates, the balancing spread of
    /// 10^(±2) and the margin of the small-order test on top).
    #[test]
    fn multishift_eigenvalues_agree_with_faer(a in large_matrices()) {
        let n = a.nrows();
        let mut ws = Workspace::new();
        let pairs = ws.eigenpairs(&a, &Options::default()).unwrap();
        for (j, r) in pairs.residuals(&a).iter().enumerate() {
            prop_assert!(*r <= 1e-12, "pair {j}: residual {r:e}");
        }
        let only = ws.eigenvalues(&a, &Options::default()).unwrap().to_vec();
        let theirs = faer_eigenvalues(&a).unwrap();
        let anorm = a.norm();
        let Some(kappa) = condition_numbers(&pairs.vectors) else { return Ok(()); };
        for other in [&theirs, &only] {
            let mut used = vec![false; n];
            for (k, l) in pairs.values.iter().enumerate() {
                let bound = 20.0 * n as f64 * EPS * anorm * kappa[k] + 8.0 * EPS * anorm;
                let (j, d) = other.iter().enumerate().filter(|(j, _)| !used[*j])
                    .map(|(j, t)| (j, (t - l).norm()))
                    .min_by(|x, y| x.1.total_cmp(&y.1)).unwrap();
                used[j] = true;
                if bound < anorm {
                    prop_assert!(d <= bound, "λ = {l}: {d:e} > {bound:e} (κ = {:e})", kappa[k]);
                }
            }
        }
    }
}

/// x^n = c: the cyclic companion matrix (the double-shift iteration's hard case, needing
/// exceptional shifts). Its roots c^(1/n) e^(2πik/n) are perfectly conditioned after the
/// diagonal similarity that balancing approximates: within 20 n ε ‖A‖_F.
#[test]
fn large_cyclic_companion_matrices() {
    for (n, c) in [(120, 1.7748), (90, 1.0), (200, 0.5), (260, 1.7748)] {
        let a = cyclic_companion(n, c);
        let exact = cyclic_roots(n, c);
        let mut ws = Workspace::new();
        let got = ws.eigenvalues(&a, &Options::default()).unwrap().to_vec();
        let tol = 20.0 * n as f64 * EPS * a.norm();
        let worst = worst_match(&got, &exact);
        assert!(worst <= tol, "n = {n}: {worst:e} > {tol:e}");
        assert!(ws.last_sweeps() < 30 * n, "{} sweeps", ws.last_sweeps());
        let p = ws.eigenpairs(&a, &Options::default()).unwrap();
        let worst_res = p.residuals(&a).into_iter().fold(0.0_f64, f64::max);
        assert!(worst_res <= 1e-12, "n = {n}: residual {worst_res:e}");
    }
}

/// 80 lightly damped modes λ = −ζω ± iω (ζ = 0.002, a flexible spacecraft's spectrum),
/// mixed by an orthogonal similarity: a normal matrix (κ = 1), eigenvalues within
/// 20 n ε ‖A‖_F, eigenvectors with residuals ≤ 1e-13.
#[test]
fn many_lightly_damped_pairs() {
    let m = 80;
    let n = 2 * m;
    let mut d = DMatrix::zeros(n, n);
    let mut exact = Vec::new();
    for k in 0..m {
        let w = 0.05 * (k + 1) as f64;
        let re = -0.002 * w;
        d[(2 * k, 2 * k)] = re;
        d[(2 * k + 1, 2 * k + 1)] = re;
        d[(2 * k, 2 * k + 1)] = w;
        d[(2 * k + 1, 2 * k)] = -w;
        exact.push(C64::new(re, w));
        exact.push(C64::new(re, -w));
    }
    let q = pseudo_random(n, 17).qr().q();
    let a = &q * d * q.transpose();
    let mut ws = Workspace::new();
    let got = ws.eigenvalues(&a, &Options::default()).unwrap().to_vec();
    let tol = 20.0 * n as f64 * EPS * a.norm();
    let worst = worst_match(&got, &exact);
    assert!(worst <= tol, "{worst:e} > {tol:e}");
    let checked = ws
        .eigenpairs_checked(
            &a,
            &Options::default()
                .with_solver(SolverChoice::Nutate)
                .with_residual_tolerance(1e-13),
            Select::All,
        )
        .unwrap();
    assert_eq!(checked.pairs.solver, Solver::Nutate);
    assert!(checked.primary_failure.is_none());
}

/// The iteration budget holds on the multishift path too: with one iteration per
/// deflation and no balancing, the result is either correct or a typed NoConvergence
/// naming the budget max(10, n)·1.
#[test]
fn the_multishift_budget_is_bounded_and_typed() {
    let n = 100;
    let a = cyclic_companion(n, 1.7748);
    let opts = Options::default()
        .with_iteration_factor(1)
        .with_balancing(Balancing::None);
    match Workspace::new().eigenvalues(&a, &opts) {
        Ok(values) => {
            let r = f64::powf(1.7748, 1.0 / n as f64);
            for v in values {
                assert!((v.norm() - r).abs() <= 20.0 * n as f64 * EPS * a.norm());
            }
        }
        Err(EigenError::NoConvergence {
            solver: Solver::Nutate,
            n: 100,
            iterations,
            ..
        }) => assert_eq!(iterations, 100),
        Err(e) => panic!("unexpected error {e}"),
    }
}

/// One random matrix of order 256 (both paths on the multishift iteration): eigenvalues
/// only, eigenpairs and faer agree within the κ-bound of `multishift_eigenvalues_agree_with_faer`.
#[test]
fn order_256_through_both_multishift_paths() {
    let n = 256;
    let a = pseudo_random(n, 256);
    let mut ws = Workspace::new();
    let pairs = ws.eigenpairs(&a, &Options::default()).unwrap();
    let worst_res = pairs.residuals(&a).into_iter().fold(0.0_f64, f64::max);
    assert!(worst_res <= 1e-12, "residual {worst_res:e}");
    let only = ws.eigenvalues(&a, &Options::default()).unwrap().to_vec();
    let theirs = faer_eigenvalues(&a).unwrap();
    let kappa = condition_numbers(&pairs.vectors).expect("distinct eigenvalues");
    let anorm = a.norm();
    for other in [&theirs, &only] {
        let distances = match_distances(other, &pairs.values);
        for (k, (l, d)) in pairs.values.iter().zip(distances).enumerate() {
            let bound = 20.0 * n as f64 * EPS * anorm * kappa[k] + 8.0 * EPS * anorm;
            assert!(d <= bound, "λ = {l}: {d:e} > {bound:e}");
        }
    }
}
