//! A reducible matrix split into its irreducible diagonal blocks (`Options::split_blocks`)
//! has the eigenvalues of the whole-matrix solve, on random block-triangular matrices hidden
//! by a random permutation, and on the satellite-like block-diagonal case.

use crate::common::{beyond_backward_error, condition_numbers};
use nalgebra::DMatrix;
use nutate_eigen::{Components, Options, Workspace};
use proptest::prelude::*;

/// A random matrix whose pattern has `sizes.len()` irreducible blocks: each diagonal block
/// dense, the blocks below the diagonal zero, those above dense when `coupled` (block
/// triangular) or zero (block diagonal); then rows and columns permuted by `perm`.
fn reducible(sizes: &[usize], values: &[f64], coupled: bool, perm: &[usize]) -> DMatrix<f64> {
    let n: usize = sizes.iter().sum();
    let mut block = vec![0; n];
    let mut at = 0;
    for (k, &s) in sizes.iter().enumerate() {
        block[at..at + s].fill(k);
        at += s;
    }
    let mut v = values.iter().copied().cycle();
    let t = DMatrix::from_fn(n, n, |i, j| {
        let x = v.next().unwrap_or(0.5);
        // Entries bounded away from zero: the pattern is what the sizes say.
        let x = if x >= 0.0 { 0.1 + x } else { x - 0.1 };
        if block[i] == block[j] || (coupled && block[i] < block[j]) {
            x
        } else {
            0.0
        }
    });
    DMatrix::from_fn(n, n, |i, j| t[(perm[i], perm[j])])
}

fn case() -> impl Strategy<Value = (Vec<usize>, Vec<f64>, bool, Vec<usize>)> {
    proptest::collection::vec(1usize..7, 2..7).prop_flat_map(|sizes| {
        let n: usize = sizes.iter().sum();
        (
            Just(sizes),
            proptest::collection::vec(-1.0..1.0f64, n * n),
            any::<bool>(),
            Just((0..n).collect::<Vec<usize>>()).prop_shuffle(),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    /// The split finds exactly the blocks that were built (their number), and its
    /// eigenvalues match the whole-matrix solve's within the backward-error bound of both
    /// (20 n ε ‖A‖_F κ_k + 8 ε ‖A‖_F, as `eigenvalues_agree_with_faer` argues; each block's
    /// solve is backward stable for a perturbation of that block, which is a perturbation of
    /// A of no larger norm).
    #[test]
    fn split_eigenvalues_are_the_whole_matrix_ones((sizes, values, coupled, perm) in case()) {
        let a = reducible(&sizes, &values, coupled, &perm);
        let n = a.nrows();
        let mut c = Components::new();
        let found = c.find(n, |i, j| a[(i, j)] != 0.0);
        // A random dense block is irreducible, so the components are the blocks.
        prop_assert_eq!(found, sizes.len());
        prop_assert_eq!(c.unlinked(n, |i, j| a[(i, j)] != 0.0), !coupled);
        let mut ws = Workspace::new();
        let whole_opts = Options::default().with_split_blocks(false);
        let pairs = ws.eigenpairs(&a, &whole_opts).unwrap();
        let Some(kappa) = condition_numbers(&pairs.vectors) else { return Ok(()); };
        let split = ws.eigenvalues(&a, &Options::default()).unwrap().to_vec();
        prop_assert_eq!(split.len(), n);
        if let Some((l, d, bound)) = beyond_backward_error(&pairs.values, &kappa, &split, a.norm()) {
            prop_assert!(false, "λ = {l}: {d:e} > {bound:e}");
        }
    }
}

/// An irreducible matrix is solved whole: the split changes nothing, to the bit.
#[test]
fn an_irreducible_matrix_is_solved_whole() {
    let a = DMatrix::from_fn(12, 12, |i, j| ((3 * i + 7 * j) % 11) as f64 - 5.0 + 0.5);
    let mut ws = Workspace::new();
    let split = ws.eigenvalues(&a, &Options::default()).unwrap().to_vec();
    let whole = ws
        .eigenvalues(&a, &Options::default().with_split_blocks(false))
        .unwrap()
        .to_vec();
    assert_eq!(split, whole);
}

/// Diagonal and triangular matrices split into 1 × 1 blocks: the eigenvalues are the
/// diagonal, exactly.
#[test]
fn a_triangular_matrix_gives_its_diagonal() {
    let a = DMatrix::from_fn(8, 8, |i, j| {
        if i <= j {
            (i + 2 * j) as f64 + 1.0
        } else {
            0.0
        }
    });
    let mut ws = Workspace::new();
    let mut got: Vec<f64> = ws
        .eigenvalues(&a, &Options::default())
        .unwrap()
        .iter()
        .map(|z| {
            assert_eq!(z.im.abs().to_bits(), 0, "a real eigenvalue");
            z.re
        })
        .collect();
    got.sort_by(f64::total_cmp);
    let mut want: Vec<f64> = (0..8).map(|i| a[(i, i)]).collect();
    want.sort_by(f64::total_cmp);
    assert_eq!(got, want);
}

/// Above `PAIRS_SPLIT_ABOVE` an unlinked block-diagonal matrix (hidden by a permutation) is
/// solved block by block: every pair's residual ‖Av − λv‖/(‖A‖_F‖v‖) is at the rounding of
/// a block solve (≤ 1e-12, as `every_residual_is_small` argues for n ≤ 32 blocks of O(1)
/// entries), the eigenvalues are the whole solve's within the backward-error bound, and the
/// checked entry point picks this crate under `Auto`.
#[test]
fn unlinked_blocks_give_the_eigenpairs_block_by_block() {
    let sizes = [30, 2, 25, 2, 1, 30, 2, 20];
    let n: usize = sizes.iter().sum();
    assert!(n > nutate_eigen::PAIRS_SPLIT_ABOVE);
    // A xorshift stream in [−1, 1): no repeated rows, no accidental singular blocks.
    let mut x = 0x9E37_79B9_7F4A_7C15_u64;
    let values: Vec<f64> = (0..n * n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect();
    let perm: Vec<usize> = (0..n).map(|i| (i * 37) % n).collect();
    let a = reducible(&sizes, &values, false, &perm);
    let mut ws = Workspace::new();
    let split = ws.eigenpairs(&a, &Options::default()).unwrap();
    let anorm = a.norm();
    for j in 0..n {
        let (l, v) = (split.values[split.indices[j]], split.vectors.column(j));
        let av = a.map(|x| nutate_eigen::C64::new(x, 0.0)) * v;
        let r = (av - v * l).norm() / (anorm * v.norm());
        assert!(r <= 1e-12, "pair {j}: λ = {l}, residual {r:e}");
    }
    let whole = ws
        .eigenpairs(&a, &Options::default().with_split_blocks(false))
        .unwrap();
    let kappa = condition_numbers(&whole.vectors).expect("diagonalizable");
    if let Some((l, d, bound)) = beyond_backward_error(&whole.values, &kappa, &split.values, anorm)
    {
        panic!("λ = {l}: {d:e} > {bound:e}");
    }
    let checked = ws
        .eigenpairs_checked(&a, &Options::default(), nutate_eigen::Select::All)
        .unwrap();
    assert_eq!(checked.pairs.solver, nutate_eigen::Solver::Nutate);
    assert!(checked.max_residual <= 1e-12);
}
