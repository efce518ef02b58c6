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
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ComplexLu {
    n: usize,
    lu: Vec<C64>,
    swaps: Vec<usize>,
    perturbed: usize,
    /// The complex copy of the real matrix of the last [`Self::factor_shifted`], for
    /// [`Self::refactor_shifted`] (empty after [`Self::factor`]).
    base: Vec<C64>,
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
        // times the conversion itself at these orders).
        self.base
            .extend(a.as_slice().iter().map(|&x| C64::new(x, 0.0)));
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
        self.lu.copy_from_slice(&self.base);
        for i in 0..n {
            self.lu[i + i * n] -= shift;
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
        self.lu.copy_from_slice(m.as_slice());
        let scale = m.iter().fold(0.0_f64, |s, z| s.max(z.norm()));
        self.eliminate(scale);
        Ok(())
    }

    fn resize(&mut self, n: usize) {
        self.n = n;
        self.lu.resize(n * n, C64::new(0.0, 0.0));
        self.swaps.resize(n, 0);
        self.perturbed = 0;
    }

    /// Right-looking elimination, column-major (the inner loops run down columns).
    fn eliminate(&mut self, scale: f64) {
        let n = self.n;
        let floor = (f64::EPSILON * 1e-3 * scale).max(f64::MIN_POSITIVE);
        for k in 0..n {
            let colk = &self.lu[k * n..k * n + n];
            let mut p = k;
            let mut best = colk[k].norm_sqr();
            for (i, z) in colk.iter().enumerate().skip(k + 1) {
                if z.norm_sqr() > best {
                    best = z.norm_sqr();
                    p = i;
                }
            }
            self.swaps[k] = p;
            if p != k {
                for col in self.lu.chunks_exact_mut(n) {
                    col.swap(k, p);
                }
            }
            let (left, right) = self.lu.split_at_mut((k + 1) * n);
            let colk = &mut left[k * n..];
            if colk[k].norm() < floor {
                colk[k] = C64::new(floor, 0.0);
                self.perturbed += 1;
            }
            let inv = cdiv(C64::new(1.0, 0.0), colk[k]);
            for z in &mut colk[k + 1..] {
                *z *= inv;
            }
            let l = &colk[k + 1..];
            for col in right.chunks_exact_mut(n) {
                let u = col[k];
                if u.re == 0.0 && u.im == 0.0 {
                    continue;
                }
                for (c, &li) in col[k + 1..].iter_mut().zip(l) {
                    *c -= li * u;
                }
            }
        }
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
            let col = &self.lu[k * n..k * n + n];
            for (bi, &l) in b[k + 1..].iter_mut().zip(&col[k + 1..]) {
                *bi -= l * yk;
            }
        }
        // U x = y, column-oriented.
        for k in (0..n).rev() {
            let col = &self.lu[k * n..k * n + n];
            b[k] = cdiv(b[k], col[k]);
            let xk = b[k];
            for (bi, &u) in b[..k].iter_mut().zip(&col[..k]) {
                *bi -= u * xk;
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
            let col = &self.lu[i * n..i * n + n];
            let s: C64 = col[..i]
                .iter()
                .zip(&b[..i])
                .fold(b[i], |s, (u, z)| s - u.conj() * z);
            b[i] = cdiv(s, col[i].conj());
        }
        for i in (0..n).rev() {
            let col = &self.lu[i * n..i * n + n];
            let s: C64 = col[i + 1..]
                .iter()
                .zip(&b[i + 1..])
                .fold(b[i], |s, (l, w)| s - l.conj() * w);
            b[i] = s;
        }
        for (k, &p) in self.swaps.iter().enumerate().rev() {
            b.swap(k, p);
        }
        Ok(())
    }
}
