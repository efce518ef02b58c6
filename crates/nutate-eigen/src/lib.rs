//! The dense real nonsymmetric eigen-solver of the Nutate workspace: eigenvalues, and right
//! eigenvectors when asked, of a real square matrix such as the first-order state matrix
//! ẏ = A y of a spacecraft (entries in 1/s, eigenvalues λ with Re λ a growth rate in 1/s and
//! Im λ a frequency in rad/s).
//!
//! The classical dense algorithm, written for the small and medium orders (n ≈ 10–300) of
//! satellite models, with every step's cost proportional to what is asked for:
//!
//! 1. balancing (Parlett & Reinsch 1969): isolating permutation and power-of-two scaling;
//! 2. Householder reduction to upper Hessenberg form;
//! 3. Francis double-shift implicit QR with deflation, updating only the active block when
//!    only eigenvalues are wanted, and with a bounded iteration budget (a typed
//!    [`EigenError::NoConvergence`], never an endless loop); above a measured order (60 with
//!    the Schur form, 250 for eigenvalues only) the multishift iteration of LAPACK's
//!    `dhseqr` family instead: aggressive early deflation on a trailing window with
//!    reordering of its Schur form, and chains of small bulges whose reflectors are
//!    accumulated and applied by matrix–matrix products;
//! 4. for all eigenvectors: the real Schur form with Z accumulated, the vectors of the
//!    quasi-triangular factor by back-substitution, V = Z X, balancing undone — O(n³);
//!    for a few eigenvectors: inverse iteration with the O(n²) LU of the Hessenberg H − λ𝟙.
//!
//! Entry points, all on a reusable [`Workspace`] (no allocation for repeated orders):
//! - [`Workspace::eigenvalues`], [`Workspace::eigenpairs`],
//!   [`Workspace::eigenpairs_selected`] ([`Select`]: all, by index, by predicate, nearest to
//!   a target);
//! - [`Workspace::eigenvalues_checked`], [`Workspace::eigenpairs_checked`]: every pair's
//!   relative residual ‖Av − λv‖/(‖A‖_F‖v‖) tested, faer's general eigendecomposition as the
//!   fallback, the producing [`Solver`] reported; the first solver by the measured
//!   [`DECISION_TABLE`];
//! - [`ComplexLu`]: a complex LU with solves by the matrix and its adjoint, for shifted
//!   inverse iteration and Rayleigh-quotient tracking;
//! - [`relative_residual`], [`Options`] (defaults documented, [`Options::validate`]),
//!   [`EigenError`].
//!
//! The algorithms, the validation record and the measured comparison with nalgebra, faer
//! and numpy are in `docs/eigen.md`.
//!
//! # Example
//! The gyroscopic system ẍ + 3ẏ + 2x = 0, ÿ − 3ẋ + 5y = 0 is conservative, so its
//! spectrum is purely imaginary: λ² = −ω² with ω⁴ − 16ω² + 10 = 0.
//! ```
//! use nalgebra::DMatrix;
//! use nutate_eigen::{Options, Select, Workspace};
//! let a = DMatrix::from_row_slice(4, 4, &[
//!     0.0, 0.0, 1.0, 0.0,
//!     0.0, 0.0, 0.0, 1.0,
//!     -2.0, 0.0, 0.0, -3.0,
//!     0.0, -5.0, 3.0, 0.0,
//! ]);
//! let mut ws = Workspace::new();
//! let opts = Options::default();
//! let mut freqs: Vec<f64> = ws.eigenvalues(&a, &opts)?.iter().map(|l| l.im.abs()).collect();
//! freqs.sort_by(f64::total_cmp);
//! let disc = (64.0_f64 - 10.0).sqrt();
//! let exact = [(8.0 - disc).sqrt(), (8.0 + disc).sqrt()];
//! // Backward-stable QR: errors of order ε‖A‖ (‖A‖ ≈ 7 here).
//! assert!((freqs[0] - exact[0]).abs() < 1e-13 && (freqs[3] - exact[1]).abs() < 1e-13);
//! // The vector of the slow mode with its residual checked.
//! let slow = ws.eigenpairs_checked(&a, &opts, Select::Where(&|l| l.im > 0.0 && l.im < 1.0))?;
//! assert_eq!(slow.pairs.indices.len(), 1);
//! assert!(slow.max_residual < 1e-14);
//! # Ok::<(), nutate_eigen::EigenError>(())
//! ```

mod aed;
mod balance;
mod bulges;
mod cdiv;
mod checked;
mod dense;
mod error;
mod hessenberg;
mod householder;
mod hsein;
mod lu;
mod multishift;
mod options;
mod pairs;
mod qr;
mod reducible;
mod reorder;
#[cfg(test)]
mod schur_tests;
mod solver;
mod trevc;
mod workspace;

pub use cdiv::cdiv;
pub use checked::{CheckedPairs, CheckedValues, faer_eigenpairs, faer_eigenvalues, pair_residuals};
pub use error::EigenError;
pub use lu::ComplexLu;
pub use options::{Balancing, Options, SolverChoice};
pub use pairs::{Eigenpairs, Select, relative_residual};
pub use reducible::Components;
pub use solver::{DECISION_TABLE, Solver, Task, preferred};
pub use workspace::{PAIRS_SPLIT_ABOVE, Workspace};

/// Complex scalar of the results (nalgebra's re-export of `num_complex::Complex<f64>`).
pub type C64 = nalgebra::Complex<f64>;

/// All eigenvalues of a real square matrix (a fresh [`Workspace`]; keep one for repeated
/// solves).
///
/// # Errors
/// As [`Workspace::eigenvalues`].
pub fn eigenvalues(a: &nalgebra::DMatrix<f64>, opts: &Options) -> Result<Vec<C64>, EigenError> {
    Workspace::new().eigenvalues(a, opts).map(<[C64]>::to_vec)
}

/// All eigenvalues and right eigenvectors (a fresh [`Workspace`]).
///
/// # Errors
/// As [`Workspace::eigenpairs`].
pub fn eigenpairs(a: &nalgebra::DMatrix<f64>, opts: &Options) -> Result<Eigenpairs, EigenError> {
    Workspace::new().eigenpairs(a, opts)
}
