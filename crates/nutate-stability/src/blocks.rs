//! The irreducible diagonal blocks of a state matrix's sparsity pattern, for all-mode growth
//! rates that solve only the blocks a parameter changes.
//!
//! Order the states by the strongly connected components of the directed graph with an edge
//! i → j wherever A_ij ≠ 0, components in topological order: the permuted matrix is block
//! upper triangular, so the eigenvalues of A are exactly those of its diagonal blocks A[S, S]
//! (Golub & Van Loan, *Matrix Computations*, 4th ed., §7.1; the same structural argument by
//! which LAPACK's `dgebal` isolates 1×1 blocks). The flexible satellite has such blocks: an
//! appendage mode whose class and symmetry do not couple with the transverse motion (with
//! one mode per class, the coordinates `mu1_anti` and `nu1_sym`) is a 2×2 block of its own, undamped and independent of c_d. With A(c) = A(c_ref) + (c − c_ref) ∂A/∂c, a
//! pattern taken over both terms holds for every c (an entry zero in both is zero at every c),
//! so the blocks are found once per satellite; blocks without a c_d-dependent entry are solved
//! once, and each evaluation solves only the rest (for the default flexible satellite, 16 of
//! 20 states instead of 20).

use crate::eigen::{Solver, eigenvalues_of_irreducible};
use crate::error::StabilityError;
use nalgebra::DMatrix;

/// The block structure of A(c) and the largest Re λ of its c-independent blocks.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Blocks {
    /// State indices of each c-dependent diagonal block.
    varying: Vec<Vec<usize>>,
    /// Largest Re λ over the c-independent blocks (1/s; −∞ if there are none).
    fixed_max: f64,
}

impl Blocks {
    /// The blocks of `a` + (c − c_ref)·`slope`, or `None` when the whole matrix is one
    /// c-dependent block (nothing to gain). The c-independent blocks are solved here.
    ///
    /// # Errors
    /// Eigenvalue failures of the c-independent blocks.
    pub fn new(a: &DMatrix<f64>, slope: &DMatrix<f64>) -> Result<Option<Self>, StabilityError> {
        let n = a.nrows();
        let edge = |i: usize, j: usize| a[(i, j)] != 0.0 || slope[(i, j)] != 0.0;
        let components = strongly_connected(n, edge);
        if components.len() < 2 {
            return Ok(None);
        }
        let mut varying = Vec::new();
        let mut fixed_max = f64::NEG_INFINITY;
        for s in components {
            let depends = s.iter().any(|&i| s.iter().any(|&j| slope[(i, j)] != 0.0));
            if depends {
                varying.push(s);
            } else {
                fixed_max = fixed_max.max(block_max(a, &s)?);
            }
        }
        Ok(Some(Self { varying, fixed_max }))
    }

    /// Largest Re λ of the full matrix `a` (1/s), which must have this structure with its
    /// c-independent blocks unchanged (A(c) of the affine form the blocks were made for).
    ///
    /// # Errors
    /// Eigenvalue failures.
    pub fn max_real_eigenvalue(&self, a: &DMatrix<f64>) -> Result<f64, StabilityError> {
        let mut m = self.fixed_max;
        for s in &self.varying {
            m = m.max(block_max(a, s)?);
        }
        Ok(m)
    }
}

/// Largest Re λ of a matrix (1/s), solved block by block (its own pattern's irreducible
/// blocks; one solve of the whole matrix when it is irreducible).
///
/// # Errors
/// Eigenvalue failures.
pub(crate) fn max_real_eigenvalue(a: &DMatrix<f64>) -> Result<f64, StabilityError> {
    let components = strongly_connected(a.nrows(), |i, j| a[(i, j)] != 0.0);
    if components.len() < 2 {
        return solve_max(a);
    }
    components
        .iter()
        .try_fold(f64::NEG_INFINITY, |m, s| Ok(m.max(block_max(a, s)?)))
}

/// Largest Re λ of an irreducible matrix by one eigenvalue solve.
fn solve_max(a: &DMatrix<f64>) -> Result<f64, StabilityError> {
    let ev = eigenvalues_of_irreducible(a, Solver::Auto)?;
    Ok(ev.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max))
}

/// Largest Re λ of the diagonal block a[s, s].
fn block_max(a: &DMatrix<f64>, s: &[usize]) -> Result<f64, StabilityError> {
    if let [i] = s {
        return Ok(a[(*i, *i)]);
    }
    let b = DMatrix::from_fn(s.len(), s.len(), |r, c| a[(s[r], s[c])]);
    solve_max(&b)
}

/// The strongly connected components of the graph on 0..n with edges i → j where
/// `edge(i, j)` (`nutate_eigen::Components`: Tarjan's algorithm), each ascending.
fn strongly_connected(n: usize, edge: impl Fn(usize, usize) -> bool) -> Vec<Vec<usize>> {
    let mut c = nutate_eigen::Components::new();
    c.find(n, edge);
    c.iter().map(<[usize]>::to_vec).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The blocks' largest Re λ equals the full matrix's at every c, for a matrix with a
    /// c-dependent 3×3 block coupled one way to a fixed 2×2 oscillator and a fixed 1×1 state.
    #[test]
    fn block_growth_equals_the_full_solve() {
        #[rustfmt::skip]
        let a = DMatrix::from_row_slice(6, 6, &[
            -0.1, 1.0, 0.0,  0.3, 0.0, 0.2,
            -2.0, -0.2, 0.5, 0.0, 0.1, 0.0,
             0.4, 0.0, -0.3, 0.0, 0.0, 0.0,
             0.0, 0.0, 0.0,  0.0, 1.0, 0.0,
             0.0, 0.0, 0.0, -4.0, 0.0, 0.0,
             0.0, 0.0, 0.0,  0.0, 0.0, -0.7,
        ]);
        let mut slope = DMatrix::zeros(6, 6);
        slope[(1, 1)] = -1.0;
        slope[(2, 0)] = 0.5;
        let blocks = Blocks::new(&a, &slope).unwrap().expect("three blocks");
        assert_eq!(blocks.varying, vec![vec![0, 1, 2]]);
        // The oscillator's ±2i: Re 0 (the 1×1 block is −0.7).
        assert!(blocks.fixed_max.abs() < 1e-14, "{}", blocks.fixed_max);
        for c in [-1.0, 0.0, 0.3, 2.0, 10.0] {
            let ac = &a + &slope * c;
            let full = solve_max(&ac).unwrap();
            let by_own_pattern = max_real_eigenvalue(&ac).unwrap();
            assert!(
                (full - by_own_pattern).abs() < 1e-13,
                "c = {c}: {full} vs {by_own_pattern}"
            );
            let by_blocks = blocks.max_real_eigenvalue(&ac).unwrap();
            // Both are backward-stable solves of similar matrices: agreement to rounding
            // (‖A‖ ~ 10, so a few 1e-15).
            assert!(
                (full - by_blocks).abs() < 1e-13,
                "c = {c}: {full} vs {by_blocks}"
            );
        }
    }

    /// An irreducible matrix gives no block structure.
    #[test]
    fn one_block_is_none() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, 0.0]);
        assert_eq!(Blocks::new(&a, &DMatrix::zeros(2, 2)).unwrap(), None);
    }
}
