//! The complex LU: solves by the matrix and by its adjoint reproduce the right-hand side.

use crate::common::pseudo_random;
use nalgebra::DMatrix;
use nutate_eigen::{C64, ComplexLu, EigenError, cdiv};
use proptest::prelude::*;

fn shifted(a: &DMatrix<f64>, s: C64) -> DMatrix<C64> {
    DMatrix::from_fn(a.nrows(), a.ncols(), |i, j| {
        C64::new(a[(i, j)], 0.0) - if i == j { s } else { C64::new(0.0, 0.0) }
    })
}

proptest! {
    /// ‖M x − b‖ ≤ c n ε ‖M‖ ‖x‖ for partial pivoting with modest growth (random matrices:
    /// growth ≲ n^(1/2)); c = 100 bounds the constant for n ≤ 30.
    #[test]
    fn solve_and_adjoint_solve_have_small_backward_error(
        n in 1usize..30, seed in 0u64..1000, sr in -2.0..2.0f64, si in -2.0..2.0f64,
    ) {
        let a = pseudo_random(n, seed);
        let s = C64::new(sr, si);
        let m = shifted(&a, s);
        let lu = ComplexLu::shifted(&a, s).unwrap();
        let b: Vec<C64> = (0..n).map(|i| C64::new(1.0 + i as f64, 0.5 - i as f64 * 0.1)).collect();
        let mnorm = m.norm();
        let mut x = b.clone();
        lu.solve(&mut x).unwrap();
        let xv = nalgebra::DVector::from_column_slice(&x);
        let r = &m * &xv - nalgebra::DVector::from_column_slice(&b);
        prop_assert!(r.norm() <= 100.0 * n as f64 * f64::EPSILON * mnorm * xv.norm());
        let mut y = b.clone();
        lu.solve_adjoint(&mut y).unwrap();
        let yv = nalgebra::DVector::from_column_slice(&y);
        let r = m.adjoint() * &yv - nalgebra::DVector::from_column_slice(&b);
        prop_assert!(r.norm() <= 100.0 * n as f64 * f64::EPSILON * mnorm * yv.norm());
    }
}

#[test]
fn complex_matrix_factorization_and_reuse() {
    let a = pseudo_random(6, 4);
    let m = DMatrix::from_fn(6, 6, |i, j| C64::new(a[(i, j)], 0.3 * a[(j, i)]));
    let mut lu = ComplexLu::new();
    lu.factor(&m).unwrap();
    let b: Vec<C64> = (0..6).map(|i| C64::new(i as f64, 1.0)).collect();
    let mut x = b.clone();
    lu.solve(&mut x).unwrap();
    let r =
        &m * nalgebra::DVector::from_column_slice(&x) - nalgebra::DVector::from_column_slice(&b);
    assert!(r.norm() < 1e-13);
    // Refactorize with another shift in the same buffers.
    lu.factor_shifted(&a, C64::new(0.1, 0.2)).unwrap();
    assert_eq!(lu.order(), 6);
    assert_eq!(lu.perturbed_pivots(), 0);
}

#[test]
fn exactly_singular_shift_is_floored_not_infinite() {
    // diag(1, 2, 3) shifted by its eigenvalue 2: one zero pivot, replaced by the floor.
    let a = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&[1.0, 2.0, 3.0]));
    let lu = ComplexLu::shifted(&a, C64::new(2.0, 0.0)).unwrap();
    assert_eq!(lu.perturbed_pivots(), 1);
    let mut x = vec![C64::new(1.0, 0.0); 3];
    lu.solve(&mut x).unwrap();
    assert!(x.iter().all(|z| z.re.is_finite() && z.im.is_finite()));
    // Inverse iteration: the solve is dominated by the eigenvector e₂.
    assert!(x[1].norm() > 1e10 * (x[0].norm() + x[2].norm()));
}

#[test]
fn lu_errors_are_typed() {
    let a = DMatrix::<f64>::zeros(2, 3);
    assert!(matches!(
        ComplexLu::shifted(&a, C64::new(0.0, 0.0)),
        Err(EigenError::NotSquare { .. })
    ));
    let b = DMatrix::<f64>::identity(2, 2);
    assert!(matches!(
        ComplexLu::shifted(&b, C64::new(f64::NAN, 0.0)),
        Err(EigenError::NonFinite { .. })
    ));
    let lu = ComplexLu::shifted(&b, C64::new(0.5, 0.0)).unwrap();
    let mut short = vec![C64::new(1.0, 0.0)];
    assert!(matches!(
        lu.solve(&mut short),
        Err(EigenError::DimensionMismatch {
            expected: 2,
            found: 1
        })
    ));
    assert!(matches!(
        lu.solve_adjoint(&mut short),
        Err(EigenError::DimensionMismatch { .. })
    ));
}

proptest! {
    /// Refactoring with a new shift gives, bit for bit, the factors (and solves) of a fresh
    /// `factor_shifted` with that shift: the tracking loop relies on it to change only the
    /// shift between Rayleigh steps without moving any reported digit.
    #[test]
    fn refactoring_a_shift_equals_a_fresh_factorization(
        n in 1usize..20, seed in 0u64..1000,
        s1 in (-2.0..2.0f64, -2.0..2.0f64), s2 in (-2.0..2.0f64, -2.0..2.0f64),
    ) {
        let a = pseudo_random(n, seed);
        let (s1, s2) = (C64::new(s1.0, s1.1), C64::new(s2.0, s2.1));
        let mut reused = ComplexLu::shifted(&a, s1).unwrap();
        reused.refactor_shifted(s2).unwrap();
        let fresh = ComplexLu::shifted(&a, s2).unwrap();
        prop_assert_eq!(reused.perturbed_pivots(), fresh.perturbed_pivots());
        let b: Vec<C64> = (0..n).map(|i| C64::new(1.0 - 0.2 * i as f64, 0.1 * i as f64)).collect();
        let bits = |v: &[C64]| v.iter().map(|z| (z.re.to_bits(), z.im.to_bits())).collect::<Vec<_>>();
        let (mut x1, mut x2) = (b.clone(), b.clone());
        reused.solve(&mut x1).unwrap();
        fresh.solve(&mut x2).unwrap();
        prop_assert_eq!(bits(&x1), bits(&x2));
        let (mut y1, mut y2) = (b.clone(), b);
        reused.solve_adjoint(&mut y1).unwrap();
        fresh.solve_adjoint(&mut y2).unwrap();
        prop_assert_eq!(bits(&y1), bits(&y2));
    }
}

#[test]
fn refactoring_needs_a_real_matrix_and_a_finite_shift() {
    let mut lu = ComplexLu::new();
    let m = DMatrix::from_element(2, 2, C64::new(1.0, 0.5)) + DMatrix::identity(2, 2);
    lu.factor(&m).unwrap();
    // After a complex factorization there is no real matrix to shift.
    assert!(matches!(
        lu.refactor_shifted(C64::new(0.1, 0.0)),
        Err(EigenError::DimensionMismatch {
            expected: 4,
            found: 0
        })
    ));
    lu.factor_shifted(&DMatrix::identity(2, 2), C64::new(0.5, 0.0))
        .unwrap();
    assert!(matches!(
        lu.refactor_shifted(C64::new(0.0, f64::INFINITY)),
        Err(EigenError::NonFinite { .. })
    ));
    lu.refactor_shifted(C64::new(0.25, 0.0)).unwrap();
    let mut x = vec![C64::new(1.0, 0.0); 2];
    lu.solve(&mut x).unwrap();
    assert!((x[0].re - 1.0 / 0.75).abs() < 1e-15 && x[0].im == 0.0);
}

/// The textbook interleaved-complex elimination and solves (Golub & Van Loan Alg. 3.4.1,
/// num-complex arithmetic and the crate's Smith division): the oracle of the split-storage
/// [`ComplexLu`]. The
/// pivot floor is left out; the matrices below are comfortably non-singular.
struct Interleaved {
    n: usize,
    lu: Vec<C64>,
    swaps: Vec<usize>,
}

impl Interleaved {
    fn new(m: &DMatrix<C64>) -> Self {
        let n = m.nrows();
        let mut lu = m.as_slice().to_vec();
        let mut swaps = vec![0; n];
        for k in 0..n {
            let mut p = k;
            for i in k + 1..n {
                if lu[k * n + i].norm_sqr() > lu[k * n + p].norm_sqr() {
                    p = i;
                }
            }
            swaps[k] = p;
            for j in 0..n {
                lu.swap(j * n + k, j * n + p);
            }
            let inv = cdiv(C64::new(1.0, 0.0), lu[k * n + k]);
            for i in k + 1..n {
                lu[k * n + i] *= inv;
            }
            for j in k + 1..n {
                let u = lu[j * n + k];
                if u.re == 0.0 && u.im == 0.0 {
                    continue;
                }
                for i in k + 1..n {
                    let l = lu[k * n + i];
                    lu[j * n + i] -= l * u;
                }
            }
        }
        Self { n, lu, swaps }
    }

    fn solve(&self, b: &mut [C64]) {
        let (n, lu) = (self.n, &self.lu);
        for (k, &p) in self.swaps.iter().enumerate() {
            b.swap(k, p);
        }
        for k in 0..n {
            for i in k + 1..n {
                b[i] -= lu[k * n + i] * b[k];
            }
        }
        for k in (0..n).rev() {
            b[k] = cdiv(b[k], lu[k * n + k]);
            for i in 0..k {
                b[i] -= lu[k * n + i] * b[k];
            }
        }
    }

    fn solve_adjoint(&self, b: &mut [C64]) {
        let (n, lu) = (self.n, &self.lu);
        for i in 0..n {
            let mut s = b[i];
            for j in 0..i {
                s -= lu[i * n + j].conj() * b[j];
            }
            b[i] = cdiv(s, lu[i * n + i].conj());
        }
        for i in (0..n).rev() {
            let mut s = b[i];
            for j in i + 1..n {
                s -= lu[i * n + j].conj() * b[j];
            }
            b[i] = s;
        }
        for (k, &p) in self.swaps.iter().enumerate().rev() {
            b.swap(k, p);
        }
    }
}

proptest! {
    /// The split real/imaginary storage changes no rounding: factors and solves equal, bit for
    /// bit, the textbook elimination in interleaved complex arithmetic, for shifted real
    /// matrices (the tracking loop's) and for complex ones.
    #[test]
    fn split_storage_rounds_as_interleaved_complex_arithmetic(
        n in 1usize..16, seed in 0u64..1000, s in (-2.0..2.0f64, -2.0..2.0f64), complex in any::<bool>(),
    ) {
        let a = pseudo_random(n, seed);
        let s = C64::new(s.0, s.1);
        let (m, lu) = if complex {
            let m = DMatrix::from_fn(n, n, |i, j| C64::new(a[(i, j)], 0.3 * a[(j, i)]));
            let mut lu = ComplexLu::new();
            lu.factor(&m).unwrap();
            (m, lu)
        } else {
            (shifted(&a, s), ComplexLu::shifted(&a, s).unwrap())
        };
        prop_assume!(lu.perturbed_pivots() == 0);
        let oracle = Interleaved::new(&m);
        let b: Vec<C64> = (0..n).map(|i| C64::new(0.7 - 0.3 * i as f64, 0.2 * i as f64 - 1.0)).collect();
        let bits = |v: &[C64]| v.iter().map(|z| (z.re.to_bits(), z.im.to_bits())).collect::<Vec<_>>();
        let (mut x1, mut x2) = (b.clone(), b.clone());
        lu.solve(&mut x1).unwrap();
        oracle.solve(&mut x2);
        prop_assert_eq!(bits(&x1), bits(&x2));
        let (mut y1, mut y2) = (b.clone(), b);
        lu.solve_adjoint(&mut y1).unwrap();
        oracle.solve_adjoint(&mut y2);
        prop_assert_eq!(bits(&y1), bits(&y2));
    }
}
