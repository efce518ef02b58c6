//! The solver's scratch space and its unchecked entry points.

use crate::balance::{Balanced, back_transform, balance, norm2};
use crate::hessenberg::{
    BLOCKED_FROM, Extent, apply_q, clear_below_subdiagonal, form_q, reduce, reduce_block_blocked,
};

use crate::multishift::{Params, Scratch, multishift_qr};
use crate::pairs::{Eigenpairs, Select};
use crate::qr::Stall;
use crate::reducible::Components;
use crate::{C64, EigenError, Options, Solver};
use nalgebra::{DMatrix, DMatrixView, DMatrixViewMut};

/// The order above which [`Workspace::eigenpairs`] splits a matrix into unlinked blocks (the
/// bound of [`crate::DECISION_TABLE`]'s whole-matrix row for all eigenpairs).
pub const PAIRS_SPLIT_ABOVE: usize = 100;

/// Scratch buffers for eigen-analyses, reused across calls: repeated solves of the same
/// order allocate nothing but their owned results (and [`Workspace::eigenvalues`] not even
/// those). One workspace serves any order; it grows to the largest one seen.
#[derive(Debug, Clone, Default)]
pub struct Workspace {
    n: usize,
    /// The working matrix: balanced, then Hessenberg, then (quasi-)triangular.
    h: Vec<f64>,
    /// Schur vectors Z, or the Hessenberg matrix kept for inverse iteration.
    z: Vec<f64>,
    /// Eigenvectors of T, then of A.
    x: Vec<f64>,
    /// Z X.
    y: Vec<f64>,
    scale: Vec<f64>,
    tau: Vec<f64>,
    work: Vec<f64>,
    wr: Vec<f64>,
    wi: Vec<f64>,
    pub(crate) values: Vec<C64>,
    lu: Vec<C64>,
    piv: Vec<(C64, bool)>,
    cv: Vec<C64>,
    balanced: Option<Balanced>,
    sweeps: usize,
    /// Buffers of the multishift iteration with aggressive early deflation.
    multishift: Scratch,
    /// The irreducible blocks of the last matrix ([`Options::split_blocks`]).
    components: Components,
}

/// Square and finite, or the typed reason why not.
pub(crate) fn check_input(a: &DMatrix<f64>) -> Result<(), EigenError> {
    if a.nrows() != a.ncols() {
        return Err(EigenError::NotSquare {
            rows: a.nrows(),
            cols: a.ncols(),
        });
    }
    let n = a.nrows();
    if let Some((k, &value)) = a
        .as_slice()
        .iter()
        .enumerate()
        .find(|(_, x)| !x.is_finite())
    {
        return Err(EigenError::NonFinite {
            row: k % n,
            col: k / n,
            value,
        });
    }
    Ok(())
}

fn fit<T: Clone + Default>(v: &mut Vec<T>, len: usize) {
    if v.len() != len {
        v.resize(len, T::default());
    }
}

impl Workspace {
    /// An empty workspace.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// A workspace with its buffers sized for order n (avoids the growth on the first
    /// call).
    #[must_use]
    pub fn with_order(n: usize) -> Self {
        let mut w = Self::new();
        w.size(n);
        w
    }

    /// QR sweeps of the last successful iteration (a cost measure). Below the multishift
    /// crossovers each sweep chases one double-shift bulge (about 2–4 per eigenvalue pair for
    /// a well-behaved matrix); above them a sweep chases a chain of up to ns/2 bulges
    /// (ns = 10–36 shifts, docs/eigen.md) and counts once, and the sweeps of the
    /// double-shift iteration that finishes small blocks are added.
    #[must_use]
    pub fn last_sweeps(&self) -> usize {
        self.sweeps
    }

    fn size(&mut self, n: usize) {
        self.n = n;
        fit(&mut self.h, n * n);
        fit(&mut self.scale, n);
        fit(&mut self.tau, n);
        fit(&mut self.work, 2 * n);
        fit(&mut self.wr, n);
        fit(&mut self.wi, n);
        fit(&mut self.values, n);
    }

    /// Validates, sizes, copies `a` and balances it.
    fn start(&mut self, a: &DMatrix<f64>, opts: &Options) -> Result<usize, EigenError> {
        opts.validate()?;
        check_input(a)?;
        let n = a.nrows();
        self.size(n);
        self.balanced = None;
        if n > 0 {
            self.h.copy_from_slice(a.as_slice());
            self.balanced = Some(balance(&mut self.h, n, &mut self.scale, opts.balancing));
        }
        Ok(n)
    }

    /// The Hessenberg reduction of the balanced block of `h` (this crate's, keeping the
    /// reflectors for Q).
    fn reduce(&mut self, b: Balanced, extent: Extent) {
        reduce(
            &mut self.h,
            self.n,
            b.ilo,
            b.ihi,
            &mut self.tau,
            &mut self.work,
            extent,
        );
    }

    fn qr(&mut self, b: Balanced, schur: bool, opts: &Options) -> Result<(), EigenError> {
        let n = self.n;
        let z = if schur {
            Some(self.z.as_mut_slice())
        } else {
            None
        };
        let r = multishift_qr(
            &mut self.h,
            n,
            b.ilo,
            b.ihi,
            &mut self.wr,
            &mut self.wi,
            z,
            opts.iteration_factor,
            Params::for_order(b.ihi + 1 - b.ilo, schur),
            &mut self.multishift,
        );
        match r {
            Ok(s) => {
                self.sweeps = s;
                for ((v, &re), &im) in self.values.iter_mut().zip(&self.wr).zip(&self.wi) {
                    *v = C64::new(re, im);
                }
                Ok(())
            }
            Err(Stall { index, iterations }) => Err(EigenError::NoConvergence {
                solver: Solver::Nutate,
                index,
                n,
                iterations,
            }),
        }
    }

    /// All eigenvalues of a real square matrix, without vectors: balancing, Hessenberg
    /// reduction (blocked, by faer's routine, from a block of order 100) and Francis QR on
    /// the active block only (about 10 n³ flops). With [`Options::split_blocks`] (the
    /// default) a reducible matrix is first split into its irreducible diagonal blocks
    /// ([`Components`]), whose eigenvalues are exactly A's, and each block is solved alone:
    /// Σ 10 n_k³ flops instead of 10 n³. The slice is valid until the next call; a complex
    /// pair appears as λ, λ̄ with Im λ > 0 first (block after block when split).
    ///
    /// # Errors
    /// [`EigenError::NotSquare`], [`EigenError::NonFinite`], [`EigenError::InvalidOption`],
    /// [`EigenError::NoConvergence`].
    pub fn eigenvalues(&mut self, a: &DMatrix<f64>, opts: &Options) -> Result<&[C64], EigenError> {
        if opts.split_blocks && a.nrows() > 2 {
            opts.validate()?;
            check_input(a)?;
            if self.components.find(a.nrows(), |i, j| a[(i, j)] != 0.0) > 1 {
                return self.eigenvalues_by_blocks(a, opts);
            }
        }
        self.eigenvalues_whole(a, opts)
    }

    /// [`Self::eigenvalues`] block by block over `self.components` (found for `a`).
    fn eigenvalues_by_blocks(
        &mut self,
        a: &DMatrix<f64>,
        opts: &Options,
    ) -> Result<&[C64], EigenError> {
        let components = core::mem::take(&mut self.components);
        let mut values = Vec::with_capacity(a.nrows());
        let mut sweeps = 0;
        let mut solved = Ok(());
        for s in components.iter() {
            if let [i] = *s {
                values.push(C64::new(a[(i, i)], 0.0));
                continue;
            }
            let block = DMatrix::from_fn(s.len(), s.len(), |r, c| a[(s[r], s[c])]);
            match self.eigenvalues_whole(&block, opts) {
                Ok(v) => values.extend_from_slice(v),
                Err(e) => {
                    solved = Err(e);
                    break;
                }
            }
            sweeps += self.sweeps;
        }
        self.components = components;
        solved?;
        self.sweeps = sweeps;
        self.values = values;
        Ok(&self.values)
    }

    /// [`Self::eigenvalues`] of the whole matrix, as one block.
    fn eigenvalues_whole(
        &mut self,
        a: &DMatrix<f64>,
        opts: &Options,
    ) -> Result<&[C64], EigenError> {
        let n = self.start(a, opts)?;
        if let Some(b) = self.balanced {
            if b.ihi + 1 - b.ilo >= BLOCKED_FROM {
                reduce_block_blocked(&mut self.h, n, b.ilo, b.ihi);
            } else {
                self.reduce(b, Extent::Block);
            }
            self.qr(b, false, opts)?;
        }
        Ok(&self.values)
    }

    /// All eigenvalues and all right eigenvectors: real Schur form T = Zᵀ B Z with Z
    /// accumulated, eigenvectors of T by back-substitution, V = Z X, the balancing undone,
    /// each column scaled to unit 2-norm (about 25 n³ flops in all).
    ///
    /// # Errors
    /// As [`Self::eigenvalues`].
    ///
    /// Above order [`PAIRS_SPLIT_ABOVE`], with [`Options::split_blocks`], a matrix whose
    /// irreducible blocks are unlinked (block diagonal after a permutation, as the uncoupled
    /// appendage modes of a spacecraft are) is solved block by block: each block's
    /// eigenvectors, embedded, are the matrix's. Below it the whole solve is kept: it is
    /// already ahead of LAPACK there (docs/eigen.md), and the analyses' numbers stay those of
    /// one solve.
    pub fn eigenpairs(
        &mut self,
        a: &DMatrix<f64>,
        opts: &Options,
    ) -> Result<Eigenpairs, EigenError> {
        if self.splits_pairs(a, opts)? {
            return self.eigenpairs_by_blocks(a, opts);
        }
        self.eigenpairs_whole(a, opts)
    }

    /// Whether [`Self::eigenpairs`] solves `a` block by block (`self.components` then holds
    /// the blocks).
    pub(crate) fn splits_pairs(
        &mut self,
        a: &DMatrix<f64>,
        opts: &Options,
    ) -> Result<bool, EigenError> {
        let n = a.nrows();
        if !(opts.split_blocks && n > PAIRS_SPLIT_ABOVE) {
            return Ok(false);
        }
        opts.validate()?;
        check_input(a)?;
        let edge = |i: usize, j: usize| a[(i, j)] != 0.0;
        Ok(self.components.find(n, edge) > 1 && self.components.unlinked(n, edge))
    }

    /// [`Self::eigenpairs`] block by block over the unlinked `self.components` of `a`.
    fn eigenpairs_by_blocks(
        &mut self,
        a: &DMatrix<f64>,
        opts: &Options,
    ) -> Result<Eigenpairs, EigenError> {
        let n = a.nrows();
        let components = core::mem::take(&mut self.components);
        let mut values = Vec::with_capacity(n);
        let mut vectors = DMatrix::from_element(n, n, C64::new(0.0, 0.0));
        let mut solved = Ok(());
        for s in components.iter() {
            if let [i] = *s {
                vectors[(i, values.len())] = C64::new(1.0, 0.0);
                values.push(C64::new(a[(i, i)], 0.0));
                continue;
            }
            let block = DMatrix::from_fn(s.len(), s.len(), |r, c| a[(s[r], s[c])]);
            match self.eigenpairs_whole(&block, opts) {
                Ok(p) => {
                    for (j, &k) in p.indices.iter().enumerate() {
                        for (r, &row) in s.iter().enumerate() {
                            vectors[(row, values.len())] = p.vectors[(r, j)];
                        }
                        values.push(p.values[k]);
                    }
                }
                Err(e) => {
                    solved = Err(e);
                    break;
                }
            }
        }
        self.components = components;
        solved?;
        self.values.clone_from(&values);
        Ok(Eigenpairs {
            values,
            indices: (0..n).collect(),
            vectors,
            solver: Solver::Nutate,
        })
    }

    /// [`Self::eigenpairs`] of the whole matrix, as one block.
    fn eigenpairs_whole(
        &mut self,
        a: &DMatrix<f64>,
        opts: &Options,
    ) -> Result<Eigenpairs, EigenError> {
        let n = self.start(a, opts)?;
        let Some(b) = self.balanced else {
            return Ok(empty_pairs());
        };
        fit(&mut self.z, n * n);
        fit(&mut self.x, n * n);
        fit(&mut self.y, n * n);
        self.reduce(b, Extent::Full);
        form_q(&self.h, n, b.ilo, b.ihi, &self.tau, &mut self.z);
        clear_below_subdiagonal(&mut self.h, n);
        self.qr(b, true, opts)?;
        crate::trevc::schur_vectors(&self.h, n, &self.wi, &mut self.x);
        {
            let zv = DMatrixView::from_slice(&self.z, n, n);
            let xv = DMatrixView::from_slice(&self.x, n, n);
            let mut yv = DMatrixViewMut::from_slice(&mut self.y, n, n);
            yv.gemm(1.0, &zv, &xv, 0.0);
        }
        back_transform(&mut self.y, n, b, &self.scale);
        let indices: Vec<usize> = (0..n).collect();
        let vectors = packed_to_complex(&self.y, n, &self.wi, &indices)?;
        Ok(Eigenpairs {
            values: self.values.clone(),
            indices,
            vectors,
            solver: Solver::Nutate,
        })
    }

    /// All eigenvalues and the right eigenvectors of the selected ones: the eigenvalues as in
    /// [`Self::eigenvalues`] (on the fully reduced H, kept), then for each selected λ inverse
    /// iteration with the O(n²) Hessenberg LU of H − λ𝟙, back-transformed by the Householder
    /// reflectors and the balancing, unit 2-norm. About 10 n³ + O(k n²) flops for k vectors:
    /// the path for "the nutation mode and its neighbours".
    ///
    /// Eigenvalues equal to within ε‖H‖₁ are moved apart by that much before the iteration
    /// (as LAPACK `dhsein` does), so that repeated eigenvalues get distinct vectors where
    /// the matrix has them.
    ///
    /// # Errors
    /// As [`Self::eigenvalues`], and [`EigenError::IndexOutOfRange`] for a bad index.
    pub fn eigenpairs_selected(
        &mut self,
        a: &DMatrix<f64>,
        opts: &Options,
        select: Select<'_>,
    ) -> Result<Eigenpairs, EigenError> {
        let n = self.start(a, opts)?;
        let Some(b) = self.balanced else {
            select.resolve(&[])?;
            return Ok(empty_pairs());
        };
        fit(&mut self.z, n * n);
        self.reduce(b, Extent::Full);
        self.z.copy_from_slice(&self.h);
        self.qr(b, false, opts)?;
        let indices = select.resolve(&self.values)?;
        let m = indices.len();
        fit(&mut self.y, 2 * n * m);
        fit(&mut self.lu, n * n);
        fit(&mut self.piv, n);
        fit(&mut self.cv, n);
        // ‖H‖₁ of the Hessenberg part.
        let hnorm = (0..n)
            .map(|j| {
                self.z[j * n..j * n + (j + 2).min(n)]
                    .iter()
                    .map(|x| x.abs())
                    .sum::<f64>()
            })
            .fold(0.0_f64, f64::max);
        let eps3 = (hnorm * f64::EPSILON).max(f64::MIN_POSITIVE / f64::EPSILON);
        let mut used: Vec<C64> = Vec::with_capacity(m);
        for (c, &k) in indices.iter().enumerate() {
            let mut lambda = self.values[k];
            // Conjugate partner already done: its conjugate vector. The QR stores a pair as
            // (a, ω), (a, −ω) from one standardized block, so the comparison is exact.
            if let Some(prev) = indices[..c].iter().position(|&p| {
                let v = self.values[p];
                v.im != 0.0 && v == lambda.conj()
            }) {
                let (done, rest) = self.y.split_at_mut(2 * n * c);
                let src = &done[2 * n * prev..2 * n * prev + 2 * n];
                let dst = &mut rest[..2 * n];
                dst[..n].copy_from_slice(&src[..n]);
                for (d, s) in dst[n..].iter_mut().zip(&src[n..]) {
                    *d = -*s;
                }
                used.push(lambda);
                continue;
            }
            for _ in 0..n {
                if used.iter().any(|u| (u - lambda).norm() < eps3) {
                    lambda.re += eps3;
                } else {
                    break;
                }
            }
            used.push(lambda);
            crate::hsein::inverse_iteration(
                &self.z,
                n,
                lambda,
                eps3,
                &mut self.lu,
                &mut self.piv,
                &mut self.cv,
            );
            let col = &mut self.y[2 * n * c..2 * n * (c + 1)];
            for (i, z) in self.cv.iter().enumerate() {
                col[i] = z.re;
                col[n + i] = z.im;
            }
        }
        // Back-transform real and imaginary parts as 2m real columns.
        apply_q(&self.z, n, b.ilo, b.ihi, &self.tau, &mut self.y);
        back_transform(&mut self.y, n, b, &self.scale);
        let mut vectors = DMatrix::from_element(n, m, C64::new(0.0, 0.0));
        for c in 0..m {
            let col = &self.y[2 * n * c..2 * n * (c + 1)];
            let norm = norm2(col);
            if !(norm > 0.0 && norm.is_finite()) {
                return Err(EigenError::Unnormalizable { norm });
            }
            for i in 0..n {
                vectors[(i, c)] = C64::new(col[i] / norm, col[n + i] / norm);
            }
        }
        Ok(Eigenpairs {
            values: self.values.clone(),
            indices,
            vectors,
            solver: Solver::Nutate,
        })
    }
}

fn empty_pairs() -> Eigenpairs {
    Eigenpairs {
        values: Vec::new(),
        indices: Vec::new(),
        vectors: DMatrix::from_element(0, 0, C64::new(0.0, 0.0)),
        solver: Solver::Nutate,
    }
}

/// Complex unit-norm columns for the `indices` from LAPACK-packed real columns (a real
/// eigenvalue: its column; a pair at k, k+1: real part in k, imaginary part in k+1).
fn packed_to_complex(
    y: &[f64],
    n: usize,
    wi: &[f64],
    indices: &[usize],
) -> Result<DMatrix<C64>, EigenError> {
    let mut out = DMatrix::from_element(n, indices.len(), C64::new(0.0, 0.0));
    for (c, &k) in indices.iter().enumerate() {
        let (re, im, sign) = if wi[k] == 0.0 {
            (&y[k * n..k * n + n], None, 1.0)
        } else if wi[k] > 0.0 {
            (
                &y[k * n..k * n + n],
                Some(&y[(k + 1) * n..(k + 2) * n]),
                1.0,
            )
        } else {
            (&y[(k - 1) * n..k * n], Some(&y[k * n..(k + 1) * n]), -1.0)
        };
        let norm = im.map_or(norm2(re), |im| norm2(re).hypot(norm2(im)));
        if !(norm > 0.0 && norm.is_finite()) {
            return Err(EigenError::Unnormalizable { norm });
        }
        let inv = 1.0 / norm;
        for i in 0..n {
            let imv = im.map_or(0.0, |v| v[i]);
            out[(i, c)] = C64::new(re[i] * inv, sign * imv * inv);
        }
    }
    Ok(out)
}
