//! The checked entry points: the first solver (by the decision table or the options), every
//! pair's residual tested, and the other solver when the first does not converge or fails
//! the test, with the solver that produced the result reported.

use crate::pairs::{Eigenpairs, Select, nearest, residuals};
use crate::solver::{Task, preferred};
use crate::workspace::check_input;
use crate::{C64, EigenError, Options, Solver, SolverChoice, Workspace};
use nalgebra::DMatrix;

/// Eigenvalues with the solver that produced them.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckedValues {
    /// Every eigenvalue (units of the matrix entries).
    pub values: Vec<C64>,
    /// The solver that produced them.
    pub solver: Solver,
    /// Why the first solver's result was not used, when the fallback produced these.
    pub primary_failure: Option<EigenError>,
}

/// Eigenpairs whose every residual passed the check.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckedPairs {
    /// The pairs (their `solver` field names the solver that produced them).
    pub pairs: Eigenpairs,
    /// The relative residual ‖Av − λv‖/(‖A‖_F‖v‖) of each column of `pairs.vectors`.
    pub residuals: Vec<f64>,
    /// The largest of them (0 when no vector was selected).
    pub max_residual: f64,
    /// Why the first solver's result was not used, when the fallback produced these.
    pub primary_failure: Option<EigenError>,
}

fn first_solver(opts: &Options, task: Task, n: usize) -> Solver {
    match opts.solver {
        SolverChoice::Auto => preferred(task, n),
        SolverChoice::Nutate => Solver::Nutate,
        SolverChoice::Faer => Solver::Faer,
    }
}

fn to_faer(a: &DMatrix<f64>) -> faer::Mat<f64> {
    faer::Mat::<f64>::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)])
}

fn faer_failure(n: usize) -> EigenError {
    EigenError::NoConvergence {
        solver: Solver::Faer,
        index: n.saturating_sub(1),
        n,
        iterations: 0,
    }
}

/// Eigenvalues by faer (`Mat::eigenvalues`).
///
/// # Errors
/// [`EigenError::NotSquare`], [`EigenError::NonFinite`], or [`EigenError::NoConvergence`]
/// (faer reports no position or count: `index` is n − 1 and `iterations` 0).
pub fn faer_eigenvalues(a: &DMatrix<f64>) -> Result<Vec<C64>, EigenError> {
    check_input(a)?;
    if a.nrows() == 0 {
        return Ok(Vec::new());
    }
    to_faer(a)
        .eigenvalues()
        .map_err(|_| faer_failure(a.nrows()))
}

/// All eigenpairs by faer (`Mat::eigen`), columns scaled to unit 2-norm, then the selection.
/// `reference` (eigenvalues of another solver, for [`Select::Indices`]) maps each selected
/// index to faer's eigenvalue nearest to that reference value.
///
/// # Errors
/// As [`faer_eigenvalues`], and [`EigenError::IndexOutOfRange`].
pub fn faer_eigenpairs(
    a: &DMatrix<f64>,
    select: Select<'_>,
    reference: Option<&[C64]>,
) -> Result<Eigenpairs, EigenError> {
    check_input(a)?;
    let n = a.nrows();
    if n == 0 {
        return Ok(Eigenpairs {
            values: Vec::new(),
            indices: Vec::new(),
            vectors: DMatrix::from_element(0, 0, C64::new(0.0, 0.0)),
            solver: Solver::Faer,
        });
    }
    let evd = to_faer(a).eigen().map_err(|_| faer_failure(n))?;
    let (u, s) = (evd.U(), evd.S());
    let values: Vec<C64> = (0..n).map(|k| s.column_vector()[k]).collect();
    let indices = match (select, reference) {
        (Select::Indices(idx), Some(r)) => {
            let targets: Vec<C64> = idx
                .iter()
                .map(|&k| {
                    r.get(k).copied().ok_or(EigenError::IndexOutOfRange {
                        index: k,
                        n: r.len(),
                    })
                })
                .collect::<Result<_, _>>()?;
            let mut v: Vec<usize> = targets
                .iter()
                .filter_map(|&t| nearest(&values, t))
                .collect();
            v.sort_unstable();
            v.dedup();
            v
        }
        _ => select.resolve(&values)?,
    };
    let mut vectors = DMatrix::from_element(n, indices.len(), C64::new(0.0, 0.0));
    for (c, &k) in indices.iter().enumerate() {
        let norm = (0..n).map(|i| u[(i, k)].norm_sqr()).sum::<f64>().sqrt();
        if !(norm > 0.0 && norm.is_finite()) {
            return Err(EigenError::Unnormalizable { norm });
        }
        for i in 0..n {
            vectors[(i, c)] = u[(i, k)] / norm;
        }
    }
    Ok(Eigenpairs {
        values,
        indices,
        vectors,
        solver: Solver::Faer,
    })
}

/// Residual check of a set of pairs against `tolerance`.
fn check(a: &DMatrix<f64>, pairs: Eigenpairs, tolerance: f64) -> Result<CheckedPairs, EigenError> {
    let res = pairs.residuals(a);
    let (worst, max_residual) = res
        .iter()
        .enumerate()
        .fold((0, 0.0_f64), |(wj, w), (j, &r)| {
            if r > w || r.is_nan() { (j, r) } else { (wj, w) }
        });
    if max_residual <= tolerance {
        return Ok(CheckedPairs {
            pairs,
            residuals: res,
            max_residual,
            primary_failure: None,
        });
    }
    let index = pairs.indices[worst];
    let l = pairs.values[index];
    Err(EigenError::ResidualTooLarge {
        solver: pairs.solver,
        index,
        re: l.re,
        im: l.im,
        residual: max_residual,
        tolerance,
    })
}

impl Workspace {
    /// Eigenvalues by the first solver, the other on non-convergence (when
    /// `opts.fallback`). There are no vectors, so no residual test: use
    /// [`Self::eigenpairs_checked`] with a selection when a check is wanted.
    ///
    /// # Errors
    /// Input and option errors at once; [`EigenError::BothFailed`] (or the first solver's
    /// error without fallback).
    pub fn eigenvalues_checked(
        &mut self,
        a: &DMatrix<f64>,
        opts: &Options,
    ) -> Result<CheckedValues, EigenError> {
        opts.validate()?;
        check_input(a)?;
        let first = first_solver(opts, Task::Eigenvalues, a.nrows());
        let primary = self.values_by(first, a, opts);
        match primary {
            Ok(values) => Ok(CheckedValues {
                values,
                solver: first,
                primary_failure: None,
            }),
            Err(e) if opts.fallback => match self.values_by(first.other(), a, opts) {
                Ok(values) => Ok(CheckedValues {
                    values,
                    solver: first.other(),
                    primary_failure: Some(e),
                }),
                Err(f) => Err(EigenError::BothFailed {
                    primary: Box::new(e),
                    fallback: Box::new(f),
                }),
            },
            Err(e) => Err(e),
        }
    }

    fn values_by(
        &mut self,
        solver: Solver,
        a: &DMatrix<f64>,
        opts: &Options,
    ) -> Result<Vec<C64>, EigenError> {
        match solver {
            Solver::Nutate => self.eigenvalues(a, opts).map(<[C64]>::to_vec),
            Solver::Faer => faer_eigenvalues(a),
        }
    }

    /// Eigenvalues and the selected right eigenvectors, every pair checked:
    /// ‖Av − λv‖/(‖A‖_F‖v‖) ≤ `opts.residual_tolerance`. The first solver is this crate's
    /// (Schur back-substitution for [`Select::All`], Hessenberg inverse iteration otherwise)
    /// or faer's, by the options and the decision table; when it does not converge or a
    /// residual fails, the other one is used (when `opts.fallback`), and the result says
    /// which solver produced it and why the first was not used.
    ///
    /// # Errors
    /// Input and option errors at once; [`EigenError::BothFailed`] (or the first solver's
    /// error without fallback).
    pub fn eigenpairs_checked(
        &mut self,
        a: &DMatrix<f64>,
        opts: &Options,
        select: Select<'_>,
    ) -> Result<CheckedPairs, EigenError> {
        opts.validate()?;
        check_input(a)?;
        let n = a.nrows();
        let task = if matches!(select, Select::All) {
            Task::Eigenpairs
        } else {
            Task::Selected
        };
        // A matrix this crate solves block by block goes to this crate under Auto: block by
        // block beats faer's whole-matrix solve at every order measured (docs/eigen.md,
        // "Irreducible blocks": 0.30–0.51 of numpy's `eig` against faer's 0.84–1.10 from 110
        // to 300).
        let splits = task == Task::Eigenpairs && self.splits_pairs(a, opts)?;
        let first = match opts.solver {
            SolverChoice::Auto if splits => Solver::Nutate,
            _ => first_solver(opts, task, n),
        };
        let tol = opts.residual_tolerance;
        let primary = self
            .pairs_by(first, a, opts, select, None)
            .and_then(|p| check(a, p, tol));
        let e = match primary {
            Ok(p) => return Ok(p),
            Err(e @ EigenError::IndexOutOfRange { .. }) => return Err(e),
            Err(e) if opts.fallback => e,
            Err(e) => return Err(e),
        };
        // The first solver's eigenvalues (when it got that far) anchor index selections.
        let reference: Option<Vec<C64>> = match (&e, first) {
            (EigenError::ResidualTooLarge { .. }, Solver::Nutate) => Some(self.values.clone()),
            _ => None,
        };
        match self
            .pairs_by(first.other(), a, opts, select, reference.as_deref())
            .and_then(|p| check(a, p, tol))
        {
            Ok(mut p) => {
                p.primary_failure = Some(e);
                Ok(p)
            }
            Err(f) => Err(EigenError::BothFailed {
                primary: Box::new(e),
                fallback: Box::new(f),
            }),
        }
    }

    fn pairs_by(
        &mut self,
        solver: Solver,
        a: &DMatrix<f64>,
        opts: &Options,
        select: Select<'_>,
        reference: Option<&[C64]>,
    ) -> Result<Eigenpairs, EigenError> {
        match (solver, select) {
            (Solver::Nutate, Select::All) => self.eigenpairs(a, opts),
            (Solver::Nutate, s) => self.eigenpairs_selected(a, opts, s),
            (Solver::Faer, s) => faer_eigenpairs(a, s, reference),
        }
    }
}

/// Residuals of pairs given as separate lists (for callers with their own vectors).
#[must_use]
pub fn pair_residuals(a: &DMatrix<f64>, lambdas: &[C64], vectors: &DMatrix<C64>) -> Vec<f64> {
    residuals(a, lambdas, vectors)
}
