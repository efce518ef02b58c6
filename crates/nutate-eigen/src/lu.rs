//! A dense complex LU factorization with partial pivoting (Golub & Van Loan, 4th ed.,
//! Algorithm 3.4.1), with solves by the matrix and by its adjoint from the same factors: the
//! one factorization per step that shifted inverse iteration and two-sided Rayleigh-quotient
//! iteration need. Buffers are kept across factorizations of the same order, so a tracking
//! loop allocates nothing.

use crate::cdiv::cdiv;
use crate::{C64, EigenError};
use nalgebra::DMatrix;

/// A finite shift, or [`EigenError::NonFinite`] with the offending part.
fn check_shift(shift: C64) -> Result<(), EigenError> {
    if shift.re.is_finite() && shift.im.is_finite() {
        Ok(())
    } else {
        Err(EigenError::NonFinite {
            row: 0,
            col: 0,
            value: if shift.re.is_finite() {
                shift.im
            } else {
                shift.re
            },
        })
    }
}

/// LU factors P(M) = L U of a complex square matrix M, column-major, with the row
/// interchanges as a sequence (row k swapped with `swaps[k]`, LAPACK `ipiv` style).
///
/// The factors are stored split, real parts and imaginary parts in two arrays, so that the
/// inner loops of the elimination (one column updated by a multiple of another) run over
/// contiguous `f64`s, which the compiler vectorizes. Every entry is computed by the same
/// operations, in the same order, as with interleaved complex numbers: the layout changes no
/// rounding.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ComplexLu {
    n: usize,
    /// Real parts of the factors (column-major).
    re: Vec<f64>,
    /// Imaginary parts of the factors (column-major).
    im: Vec<f64>,
    swaps: Vec<usize>,
    perturbed: usize,
    /// The real matrix of the last [`Self::factor_shifted`], for
    /// [`Self::refactor_shifted`] (empty after [`Self::factor`]).
    base: Vec<f64>,
    /// max |a_ij| of that matrix.
    base_max: f64,
}

impl ComplexLu {
    /// An empty factorization (order 0); buffers grow on the first factorization.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Factorizes `a − shift·𝟙` for a real square `a` (units of `shift`: those of the
    /// entries of `a`, 1/s for a state matrix).
    ///
    /// # Errors
    /// [`EigenError::NotSquare`], [`EigenError::NonFinite`] (for `a` or the shift).
    pub fn shifted(a: &DMatrix<f64>, shift: C64) -> Result<Self, EigenError> {
        let mut lu = Self::new();
        lu.factor_shifted(a, shift)?;
        Ok(lu)
    }

    /// Factorizes `a − shift·𝟙` in place of the previous factors (no allocation when the
    /// order is unchanged). A pivot that is exactly or nearly zero (below 1e-3 ε·max(‖A‖_max,
    /// |shift|)) is replaced by that floor and counted in [`Self::perturbed_pivots`]: inverse
    /// iteration *wants* a nearly singular matrix, and the floor keeps its solves finite.
    ///
    /// # Errors
    /// [`EigenError::NotSquare`], [`EigenError::NonFinite`] (for `a` or the shift).
    pub fn factor_shifted(&mut self, a: &DMatrix<f64>, shift: C64) -> Result<(), EigenError> {
        crate::workspace::check_input(a)?;
        check_shift(shift)?;
        let n = a.nrows();
        self.resize(n);
        self.base.clear();
        // Through the contiguous storage (nalgebra's strided element iterator costs several
        // times the copy itself at these orders).
        self.base.extend_from_slice(a.as_slice());
        // Exact (max returns one of its operands), so the scale is that of the fold over
        // |shift| and every |a_ij| in any order.
        self.base_max = a.as_slice().iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        self.shift_and_eliminate(shift);
        Ok(())
    }

    /// Factorizes `a − shift·𝟙` for the real matrix `a` of the last
    /// [`Self::factor_shifted`] (units of `shift`: those of the entries of `a`), without
    /// checking and converting `a` again: the inner step of an iteration that changes only
    /// the shift (Rayleigh-quotient iteration). The factors are bit for bit those
    /// `factor_shifted(a, shift)` gives.
    ///
    /// # Errors
    /// [`EigenError::NonFinite`] for a non-finite shift; [`EigenError::DimensionMismatch`]
    /// when no real matrix has been factorized (after [`Self::new`] or [`Self::factor`]).
    pub fn refactor_shifted(&mut self, shift: C64) -> Result<(), EigenError> {
        check_shift(shift)?;
        if self.base.len() != self.n * self.n {
            return Err(EigenError::DimensionMismatch {
                expected: self.n * self.n,
                found: self.base.len(),
            });
        }
        self.perturbed = 0;
        self.shift_and_eliminate(shift);
        Ok(())
    }

    /// The factors of `base − shift·𝟙` (`base` and `base_max` set, buffers sized).
    fn shift_and_eliminate(&mut self, shift: C64) {
        let n = self.n;
        self.re.copy_from_slice(&self.base);
        self.im.fill(0.0);
        // (a + 0i) − shift, part by part: the imaginary part is 0 − Im shift (not −Im shift,
        // which differs for a zero shift in the sign of the zero).
        for i in 0..n {
            self.re[i + i * n] -= shift.re;
            self.im[i + i * n] = 0.0 - shift.im;
        }
        let scale = shift.norm().max(self.base_max);
        self.eliminate(scale);
    }

    /// Factorizes a complex square matrix.
    ///
    /// # Errors
    /// [`EigenError::NotSquare`], [`EigenError::NonFinite`].
    pub fn factor(&mut self, m: &DMatrix<C64>) -> Result<(), EigenError> {
        if m.nrows() != m.ncols() {
            return Err(EigenError::NotSquare {
                rows: m.nrows(),
                cols: m.ncols(),
            });
        }
        if let Some((k, z)) = m
            .iter()
            .enumerate()
            .find(|(_, z)| !(z.re.is_finite() && z.im.is_finite()))
        {
            return Err(EigenError::NonFinite {
                row: k % m.nrows(),
                col: k / m.nrows(),
                value: if z.re.is_finite() { z.im } else { z.re },
            });
        }
        let n = m.nrows();
        self.resize(n);
        self.base.clear();
        for (k, z) in m.as_slice().iter().enumerate() {
            self.re[k] = z.re;
            self.im[k] = z.im;
        }
        let scale = m.iter().fold(0.0_f64, |s, z| s.max(z.norm()));
        self.eliminate(scale);
        Ok(())
    }

    fn resize(&mut self, n: usize) {
        self.n = n;
        self.re.resize(n * n, 0.0);
        self.im.resize(n * n, 0.0);
        self.swaps.resize(n, 0);
        self.perturbed = 0;
    }

    /// Right-looking elimination, column-major (the inner loops run down columns).
    fn eliminate(&mut self, scale: f64) {
        let n = self.n;
        let floor = (f64::EPSILON * 1e-3 * scale).max(f64::MIN_POSITIVE);
        for k in 0..n {
            let p = pivot_row(&self.re[k * n..k * n + n], &self.im[k * n..k * n + n], k);
            self.swaps[k] = p;
            if p != k {
                for j in 0..n {
                    self.re.swap(j * n + k, j * n + p);
                    self.im.swap(j * n + k, j * n + p);
                }
            }
            let (left_re, right_re) = self.re.split_at_mut((k + 1) * n);
            let (left_im, right_im) = self.im.split_at_mut((k + 1) * n);
            let (col_re, col_im) = (&mut left_re[k * n..], &mut left_im[k * n..]);
            // |pivot| < floor needs the norm only when both parts are below the floor (the
            // norm is at least the larger part): the same decision without a hypot per column.
            let (pr, pi) = (col_re[k], col_im[k]);
            if pr.abs() < floor && pi.abs() < floor && C64::new(pr, pi).norm() < floor {
                col_re[k] = floor;
                col_im[k] = 0.0;
                self.perturbed += 1;
            }
            let inv = cdiv(C64::new(1.0, 0.0), C64::new(col_re[k], col_im[k]));
            // z *= inv as num-complex's `MulAssign` rounds it.
            for (r, i) in col_re[k + 1..].iter_mut().zip(&mut col_im[k + 1..]) {
                let (a, b) = (*r, *i);
                *r = a * inv.re - b * inv.im;
                *i = b * inv.re + a * inv.im;
            }
            let (l_re, l_im) = (&col_re[k + 1..], &col_im[k + 1..]);
            for (c_re, c_im) in right_re
                .chunks_exact_mut(n)
                .zip(right_im.chunks_exact_mut(n))
            {
                let (u_re, u_im) = (c_re[k], c_im[k]);
                if u_re == 0.0 && u_im == 0.0 {
                    continue;
                }
                sub_product(
                    &mut c_re[k + 1..],
                    &mut c_im[k + 1..],
                    l_re,
                    l_im,
                    u_re,
                    u_im,
                );
            }
        }
    }

    /// Column `k` of the factors, split parts.
    #[inline]
    fn column(&self, k: usize) -> (&[f64], &[f64]) {
        let n = self.n;
        (&self.re[k * n..k * n + n], &self.im[k * n..k * n + n])
    }

    /// Order of the factorized matrix.
    #[must_use]
    pub fn order(&self) -> usize {
        self.n
    }

    /// Number of pivots replaced by the floor in the last factorization (0 for a matrix
    /// comfortably non-singular).
    #[must_use]
    pub fn perturbed_pivots(&self) -> usize {
        self.perturbed
    }

    fn check_len(&self, b: &[C64]) -> Result<(), EigenError> {
        if b.len() == self.n {
            Ok(())
        } else {
            Err(EigenError::DimensionMismatch {
                expected: self.n,
                found: b.len(),
            })
        }
    }

    /// Solves M x = b in place (M the factorized matrix).
    ///
    /// # Errors
    /// [`EigenError::DimensionMismatch`] if `b` has the wrong length.
    pub fn solve(&self, b: &mut [C64]) -> Result<(), EigenError> {
        self.check_len(b)?;
        let n = self.n;
        for (k, &p) in self.swaps.iter().enumerate() {
            b.swap(k, p);
        }
        // L y = P b (unit lower), column-oriented.
        for k in 0..n {
            let yk = b[k];
            let (col_re, col_im) = self.column(k);
            for ((bi, &lr), &li) in b[k + 1..]
                .iter_mut()
                .zip(&col_re[k + 1..])
                .zip(&col_im[k + 1..])
            {
                *bi -= C64::new(lr, li) * yk;
            }
        }
        // U x = y, column-oriented.
        for k in (0..n).rev() {
            let (col_re, col_im) = self.column(k);
            b[k] = cdiv(b[k], C64::new(col_re[k], col_im[k]));
            let xk = b[k];
            for ((bi, &ur), &ui) in b[..k].iter_mut().zip(col_re).zip(col_im) {
                *bi -= C64::new(ur, ui) * xk;
            }
        }
        Ok(())
    }

    /// Solves Mᴴ x = b in place: with P M = L U, Mᴴ = Uᴴ Lᴴ P, so Uᴴ z = b, Lᴴ w = z, x = Pᵀ w.
    ///
    /// # Errors
    /// [`EigenError::DimensionMismatch`] if `b` has the wrong length.
    pub fn solve_adjoint(&self, b: &mut [C64]) -> Result<(), EigenError> {
        self.check_len(b)?;
        let n = self.n;
        for i in 0..n {
            let (col_re, col_im) = self.column(i);
            let s: C64 = col_re[..i]
                .iter()
                .zip(&col_im[..i])
                .zip(&b[..i])
                .fold(b[i], |s, ((&ur, &ui), z)| s - C64::new(ur, ui).conj() * z);
            b[i] = cdiv(s, C64::new(col_re[i], col_im[i]).conj());
        }
        for i in (0..n).rev() {
            let (col_re, col_im) = self.column(i);
            let s: C64 = col_re[i + 1..]
                .iter()
                .zip(&col_im[i + 1..])
                .zip(&b[i + 1..])
                .fold(b[i], |s, ((&lr, &li), w)| s - C64::new(lr, li).conj() * w);
            b[i] = s;
        }
        for (k, &p) in self.swaps.iter().enumerate().rev() {
            b.swap(k, p);
        }
        Ok(())
    }
}

/// The row of the largest |z|² in `col[k..]` (split parts), the first one on ties: partial
/// pivoting.
fn pivot_row(re: &[f64], im: &[f64], k: usize) -> usize {
    let norm_sqr = |i: usize| re[i] * re[i] + im[i] * im[i];
    let mut p = k;
    let mut best = norm_sqr(k);
    for i in k + 1..re.len() {
        let v = norm_sqr(i);
        if v > best {
            best = v;
            p = i;
        }
    }
    p
}

/// `c −= l·u` entry by entry on split parts, rounded as num-complex's `c -= l * u`:
/// `l·u = (l_re u_re − l_im u_im) + (l_re u_im + l_im u_re) i`.
#[inline]
fn sub_product(
    c_re: &mut [f64],
    c_im: &mut [f64],
    l_re: &[f64],
    l_im: &[f64],
    u_re: f64,
    u_im: f64,
) {
    // One length for all four, so that the loop runs without bounds checks (and vectorizes).
    let m = c_re.len().min(c_im.len()).min(l_re.len()).min(l_im.len());
    let (c_re, c_im, l_re, l_im) = (&mut c_re[..m], &mut c_im[..m], &l_re[..m], &l_im[..m]);
    for i in 0..m {
        let (a, b) = (l_re[i], l_im[i]);
        c_re[i] -= a * u_re - b * u_im;
        c_im[i] -= a * u_im + b * u_re;
    }
}
