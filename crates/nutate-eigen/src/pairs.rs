//! Results: eigenpairs, the selection of the vectors wanted, residuals.

use crate::{C64, EigenError, Solver};
use nalgebra::DMatrix;

/// Which eigenvectors to compute (the eigenvalues are always all computed).
#[derive(Clone, Copy)]
pub enum Select<'a> {
    /// Every eigenvector.
    All,
    /// The eigenvalues at these positions of the solver's `values` (as
    /// [`crate::Workspace::eigenvalues`] returns them for the same matrix and options).
    Indices(&'a [usize]),
    /// The eigenvalues for which the predicate holds (e.g. a frequency band).
    Where(&'a dyn Fn(C64) -> bool),
    /// For each target, the eigenvalue nearest to it (e.g. a tracked estimate from a
    /// neighbouring parameter value); units of the matrix entries.
    Nearest(&'a [C64]),
}

impl std::fmt::Debug for Select<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::All => write!(f, "All"),
            Self::Indices(i) => f.debug_tuple("Indices").field(i).finish(),
            Self::Where(_) => write!(f, "Where(..)"),
            Self::Nearest(t) => f.debug_tuple("Nearest").field(t).finish(),
        }
    }
}

impl Select<'_> {
    /// The positions in `values` this selection names, in increasing order, without
    /// repetitions.
    ///
    /// # Errors
    /// [`EigenError::IndexOutOfRange`] for an index ≥ `values.len()`.
    pub fn resolve(&self, values: &[C64]) -> Result<Vec<usize>, EigenError> {
        let n = values.len();
        let mut out: Vec<usize> = match *self {
            Self::All => (0..n).collect(),
            Self::Indices(idx) => {
                if let Some(&index) = idx.iter().find(|&&k| k >= n) {
                    return Err(EigenError::IndexOutOfRange { index, n });
                }
                idx.to_vec()
            }
            Self::Where(pred) => (0..n).filter(|&k| pred(values[k])).collect(),
            Self::Nearest(targets) => targets.iter().filter_map(|t| nearest(values, *t)).collect(),
        };
        out.sort_unstable();
        out.dedup();
        Ok(out)
    }
}

/// Index of the value nearest to `t` (None for an empty list).
pub(crate) fn nearest(values: &[C64], t: C64) -> Option<usize> {
    (0..values.len()).min_by(|&i, &j| (values[i] - t).norm().total_cmp(&(values[j] - t).norm()))
}

/// Eigenvalues with right eigenvectors for a selection of them.
#[derive(Debug, Clone, PartialEq)]
pub struct Eigenpairs {
    /// Every eigenvalue λ, in the solver's order (this crate: the order of the Schur
    /// diagonal, a complex pair as λ, λ̄ with Im λ > 0 first); units of the matrix entries
    /// (1/s for a state matrix: real part a growth rate, imaginary part a frequency in rad/s).
    pub values: Vec<C64>,
    /// For each column of `vectors`, the position of its eigenvalue in `values`
    /// (increasing).
    pub indices: Vec<usize>,
    /// Right eigenvectors as columns, unit 2-norm, phase arbitrary; column j belongs to
    /// `values[indices[j]]`.
    pub vectors: DMatrix<C64>,
    /// The solver that produced them.
    pub solver: Solver,
}

impl Eigenpairs {
    /// The eigenvalue and vector of column j.
    #[must_use]
    pub fn pair(&self, j: usize) -> (C64, Vec<C64>) {
        (
            self.values[self.indices[j]],
            self.vectors.column(j).iter().copied().collect(),
        )
    }

    /// The column holding the vector of `values[index]`, if it was computed.
    #[must_use]
    pub fn column_of(&self, index: usize) -> Option<usize> {
        self.indices.binary_search(&index).ok()
    }

    /// The relative residual ‖A v − λ v‖₂/(‖A‖_F ‖v‖₂) of every column, for the matrix `a`
    /// they were computed from (dimensionless; about n ε for a backward-stable solver).
    #[must_use]
    pub fn residuals(&self, a: &DMatrix<f64>) -> Vec<f64> {
        let lambdas: Vec<C64> = self.indices.iter().map(|&k| self.values[k]).collect();
        residuals(a, &lambdas, &self.vectors)
    }
}

/// ‖A‖_F.
pub(crate) fn frobenius(a: &DMatrix<f64>) -> f64 {
    crate::balance::norm2(a.as_slice())
}

/// The relative residual ‖A v − λ v‖₂ / (‖A‖_F ‖v‖₂) of one pair for a real matrix A
/// (dimensionless). An exact pair gives 0; a backward-stable solver about n ε.
///
/// # Panics
/// Never for matching sizes; a `v` of the wrong length is reported as an infinite residual.
#[must_use]
pub fn relative_residual(a: &DMatrix<f64>, lambda: C64, v: &[C64]) -> f64 {
    let n = a.nrows();
    if v.len() != a.ncols() {
        return f64::INFINITY;
    }
    let mut r = vec![C64::new(0.0, 0.0); n];
    // Column by column through the contiguous storage (the same order of additions as a
    // walk over nalgebra's column views, without their strided iterators).
    for (col, &vj) in a.as_slice().chunks_exact(n.max(1)).zip(v) {
        for (ri, &aij) in r.iter_mut().zip(col) {
            *ri += vj * aij;
        }
    }
    let rn = r
        .iter()
        .zip(v)
        .map(|(ri, vi)| (ri - lambda * vi).norm_sqr())
        .sum::<f64>()
        .sqrt();
    let vn = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    rn / (frobenius(a).max(f64::MIN_POSITIVE) * vn.max(f64::MIN_POSITIVE))
}

/// Relative residuals of many pairs at once (two real matrix products).
pub(crate) fn residuals(a: &DMatrix<f64>, lambdas: &[C64], v: &DMatrix<C64>) -> Vec<f64> {
    let (n, m) = v.shape();
    if m == 0 {
        return Vec::new();
    }
    let vr = DMatrix::from_fn(n, m, |i, j| v[(i, j)].re);
    let vi = DMatrix::from_fn(n, m, |i, j| v[(i, j)].im);
    let ar = a * &vr;
    let ai = a * &vi;
    let an = frobenius(a).max(f64::MIN_POSITIVE);
    (0..m)
        .map(|j| {
            let l = lambdas[j];
            let mut r2 = 0.0;
            let mut v2 = 0.0;
            for i in 0..n {
                let x = C64::new(vr[(i, j)], vi[(i, j)]);
                let ax = C64::new(ar[(i, j)], ai[(i, j)]);
                r2 += (ax - l * x).norm_sqr();
                v2 += x.norm_sqr();
            }
            r2.sqrt() / (an * v2.sqrt().max(f64::MIN_POSITIVE))
        })
        .collect()
}
