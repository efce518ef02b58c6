//! Invariants on random matrices: eigenvalue sets agree with faer's within a bound argued
//! from each eigenvalue's condition number, and every computed pair has a small residual.

use crate::common::{beyond_backward_error, condition_numbers};
use nalgebra::DMatrix;
use nutate_eigen::{Options, Select, Workspace, faer_eigenvalues};
use proptest::prelude::*;

/// Random n×n matrices, entries in [−1, 1], optionally with rows and columns graded by
/// 10^(±g) so that balancing has work to do.
fn matrices() -> impl Strategy<Value = DMatrix<f64>> {
    (1usize..=32, 0.0..3.0f64).prop_flat_map(|(n, g)| {
        (
            proptest::collection::vec(-1.0..1.0f64, n * n),
            proptest::collection::vec(-g..=g, n),
        )
            .prop_map(move |(v, e)| {
                DMatrix::from_fn(n, n, |i, j| v[i + j * n] * 10f64.powf(e[i] - e[j]))
            })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Both solvers are backward stable: each eigenvalue is exact for a matrix within
    /// c n ε ‖A‖_F of A, so it moves by at most c n ε ‖A‖_F κ_k (first order). With c = 10
    /// and both errors added, |λ_nutate − λ_faer| ≤ 20 n ε ‖A‖_F κ_k + (a few ε‖A‖ for the
    /// reference). Eigenvalues so ill-conditioned that the bound exceeds ‖A‖ are skipped
    /// (first-order theory is void there).
    #[test]
    fn eigenvalues_agree_with_faer(a in matrices()) {
        let mut ws = Workspace::new();
        let pairs = ws.eigenpairs(&a, &Options::default()).unwrap();
        let ours = pairs.values.clone();
        let theirs = faer_eigenvalues(&a).unwrap();
        let anorm = a.norm();
        let Some(kappa) = condition_numbers(&pairs.vectors) else { return Ok(()); };
        if let Some((l, d, bound)) = beyond_backward_error(&ours, &kappa, &theirs, anorm) {
            prop_assert!(false, "λ = {l}: distance {d:e} > bound {bound:e}");
        }
        // The eigenvalues-only path gives the same values as the Schur path up to rounding
        // of the same size.
        let only = ws.eigenvalues(&a, &Options::default()).unwrap().to_vec();
        if let Some((l, d, bound)) = beyond_backward_error(&ours, &kappa, &only, anorm) {
            prop_assert!(false, "values-only λ = {l}: {d:e} > {bound:e}");
        }
    }

    /// Every vector of the full decomposition, and of a selection, has relative residual
    /// ≤ 1e-12: backward stability gives O(n ε) ≈ 7e-15 at n = 32 in the balanced
    /// coordinates; undoing a balancing of spread 10^(±3) can raise the residual measured in
    /// A by up to that spread's effect on ‖A‖_F, which the margin of 100 covers.
    #[test]
    fn every_residual_is_small(a in matrices()) {
        let mut ws = Workspace::new();
        let p = ws.eigenpairs(&a, &Options::default()).unwrap();
        for (j, r) in p.residuals(&a).iter().enumerate() {
            prop_assert!(*r <= 1e-12, "pair {j}: residual {r:e}");
        }
        let sel = ws.eigenpairs_selected(&a, &Options::default(), Select::Where(&|l| l.im >= 0.0)).unwrap();
        for (j, r) in sel.residuals(&a).iter().enumerate() {
            prop_assert!(*r <= 1e-12, "selected pair {j}: residual {r:e}");
        }
    }
}
