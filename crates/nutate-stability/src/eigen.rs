//! Eigenvalues and right eigenvectors of a state matrix, every pair residual-checked, through
//! the workspace's own dense solver [`nutate_eigen`] (balancing, Hessenberg–QR, Schur
//! back-substitution for the vectors) with faer's general eigendecomposition as the
//! fallback.
//!
//! Each thread keeps one [`nutate_eigen::Workspace`], so a boundary search or a sweep that
//! solves thousands of matrices of the same order allocates its buffers once per thread and
//! no lock is shared between threads. Which solver goes first is the measured decision table
//! of `nutate-eigen` (`docs/eigen.md`); [`Solver`] pins one of them instead.

use crate::error::StabilityError;
use nalgebra::DMatrix;
use nutate_eigen::{Options, Select, SolverChoice, Workspace};
use serde::{Deserialize, Serialize};
use std::cell::RefCell;

pub use nutate_eigen::C64;

/// Which eigen-solver to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Solver {
    /// The first solver by `nutate-eigen`'s measured decision table, the other one when it
    /// does not converge or a residual fails.
    #[default]
    Auto,
    /// `nutate-eigen`'s Hessenberg–QR only (no fallback). `"nalgebra"` is accepted as the
    /// name it had before this solver replaced nalgebra's Schur iteration.
    #[serde(alias = "nalgebra")]
    Nutate,
    /// faer's general eigendecomposition only (no fallback).
    Faer,
}

impl Solver {
    /// The `nutate-eigen` options for this choice, with the residual tolerance `tolerance`.
    fn options(self, tolerance: f64) -> Options {
        let opts = Options::default().with_residual_tolerance(tolerance);
        match self {
            Self::Auto => opts.with_solver(SolverChoice::Auto).with_fallback(true),
            Self::Nutate => opts.with_solver(SolverChoice::Nutate).with_fallback(false),
            Self::Faer => opts.with_solver(SolverChoice::Faer).with_fallback(false),
        }
    }
}

/// Eigenvalues with unit-norm right eigenvectors (phase arbitrary).
#[derive(Debug, Clone, PartialEq)]
pub struct Eigenpairs {
    /// Eigenvalues λ (1/s; real part a growth rate, imaginary part a frequency in rad/s).
    pub values: Vec<C64>,
    /// Right eigenvectors, `vectors\[k\]` for `values\[k\]`, unit 2-norm.
    pub vectors: Vec<Vec<C64>>,
    /// Largest relative residual ‖Av − λv‖/(‖A‖_F‖v‖) over the pairs.
    pub max_residual: f64,
    /// The solver that produced them (`"nutate"` or `"faer"`).
    pub solver: &'static str,
}

thread_local! {
    static WORKSPACE: RefCell<Workspace> = RefCell::new(Workspace::new());
}

/// Runs `f` with this thread's eigen workspace.
fn with_workspace<T>(f: impl FnOnce(&mut Workspace) -> T) -> T {
    WORKSPACE.with(|ws| f(&mut ws.borrow_mut()))
}

/// Eigenvalues only. No residual check is possible without vectors: this is for the places
/// where a tracked pair or a bracketing search supplies the check.
///
/// # Errors
/// [`StabilityError::Eigen`] for a non-finite matrix or when no solver converges.
pub fn eigenvalues(a: &DMatrix<f64>, solver: Solver) -> Result<Vec<C64>, StabilityError> {
    values_split_or_not(a, solver, true)
}

/// [`eigenvalues`] of a matrix known to be irreducible (a block of `crate::blocks`): without
/// `nutate-eigen`'s search for blocks, which would find none.
///
/// # Errors
/// As [`eigenvalues`].
pub(crate) fn eigenvalues_of_irreducible(
    a: &DMatrix<f64>,
    solver: Solver,
) -> Result<Vec<C64>, StabilityError> {
    values_split_or_not(a, solver, false)
}

fn values_split_or_not(
    a: &DMatrix<f64>,
    solver: Solver,
    split: bool,
) -> Result<Vec<C64>, StabilityError> {
    // The tolerance is not used without vectors; the default keeps the options valid.
    let opts = solver
        .options(Options::default().residual_tolerance)
        .with_split_blocks(split);
    Ok(with_workspace(|ws| ws.eigenvalues_checked(a, &opts))?.values)
}

/// Eigenvalues and right eigenvectors of a real square matrix, every pair checked:
/// ‖Av − λv‖/(‖A‖_F‖v‖) ≤ `tolerance` (dimensionless, in (0, 1)).
///
/// # Errors
/// [`StabilityError::Eigen`] for a non-finite matrix, a tolerance out of range, or when the
/// solver fails or a residual exceeds the tolerance (after the fallback under
/// [`Solver::Auto`]).
pub fn eigenpairs(
    a: &DMatrix<f64>,
    solver: Solver,
    tolerance: f64,
) -> Result<Eigenpairs, StabilityError> {
    let opts = solver.options(tolerance);
    let checked = with_workspace(|ws| ws.eigenpairs_checked(a, &opts, Select::All))?;
    let p = checked.pairs;
    // `Select::All` gives one column per eigenvalue, in order.
    let vectors = (0..p.indices.len())
        .map(|j| p.vectors.column(j).iter().copied().collect())
        .collect();
    Ok(Eigenpairs {
        values: p.values,
        vectors,
        max_residual: checked.max_residual,
        solver: p.solver.name(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cyclic companion matrix of x¹⁰ = 1.7748, on which nalgebra 0.35's unbounded Schur
    /// iteration loops forever (its issue #611): the solver must return with the exact moduli.
    #[test]
    fn cyclic_companion_matrix_terminates_with_correct_moduli() {
        let n = 10;
        let mut a = DMatrix::zeros(n, n);
        for i in 1..n {
            a[(i, i - 1)] = 1.0;
        }
        a[(0, n - 1)] = 1.7748;
        let p = eigenpairs(&a, Solver::Auto, 1e-10).unwrap();
        let modulus = 1.7748_f64.powf(0.1);
        for l in &p.values {
            assert!((l.norm() - modulus).abs() < 1e-10, "{l}");
        }
    }

    #[test]
    fn both_solvers_agree_on_a_gyroscopic_matrix() {
        // ẍ + 3 ẏ + 2x = 0, ÿ − 3 ẋ + 5 y = 0 as a first-order system.
        let a = DMatrix::from_row_slice(
            4,
            4,
            &[
                0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, -2.0, 0.0, 0.0, -3.0, 0.0, -5.0, 3.0, 0.0,
            ],
        );
        let nutate = eigenpairs(&a, Solver::Nutate, 1e-12).unwrap();
        let faer = eigenpairs(&a, Solver::Faer, 1e-12).unwrap();
        assert_eq!((nutate.solver, faer.solver), ("nutate", "faer"));
        let (mut x, mut y) = (nutate.values, faer.values);
        let key = |z: &C64| (z.im * 1e6).round() as i64;
        x.sort_by_key(key);
        y.sort_by_key(key);
        for (p, q) in x.iter().zip(&y) {
            assert!((p - q).norm() < 1e-12);
            assert!(
                p.re.abs() < 1e-12,
                "conservative gyroscopic: purely imaginary"
            );
        }
    }

    #[test]
    fn a_non_finite_matrix_is_a_typed_error() {
        let mut a = DMatrix::<f64>::identity(3, 3);
        a[(1, 2)] = f64::NAN;
        let e = eigenpairs(&a, Solver::Auto, 1e-10).unwrap_err();
        assert!(matches!(e, StabilityError::Eigen(_)), "{e}");
        assert!(eigenvalues(&a, Solver::Auto).is_err());
    }
}
