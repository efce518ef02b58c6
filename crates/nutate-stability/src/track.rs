//! Continuous tracking of eigenvalues along a parameter path by two-sided Rayleigh-quotient
//! iteration: each step factorizes (A − μ𝟙) once, solves for the right and (by the adjoint
//! solve of the same factors) the left vector, and updates μ = wᴴAv/wᴴv, which converges
//! cubically-like for a simple eigenvalue. A full eigendecomposition is needed only to start.

use crate::error::StabilityError;
use crate::linalg::{dot_h, mat_vec_into, normalize};
use nalgebra::DMatrix;
use nutate_eigen::{C64, ComplexLu, relative_residual};

/// A tracked eigen-triple: eigenvalue, right and left vectors (unit 2-norm).
#[derive(Debug, Clone, PartialEq)]
pub struct Tracked {
    /// Eigenvalue [1/s].
    pub lambda: C64,
    /// Right vector.
    pub right: Vec<C64>,
    /// Left vector (wᴴ A = λ wᴴ).
    pub left: Vec<C64>,
    /// Factorizations used by the last refinement.
    pub factorizations: usize,
}

/// Refines an eigen-triple of `a` from a nearby estimate (the triple of a neighbouring
/// parameter value): Rayleigh steps until one corrects μ by ≤ 1e-6 (|μ| + 1) (cubic
/// convergence then leaves ~1e-18), with residual ≤ `tolerance`.
///
/// # Errors
/// [`StabilityError::NoConvergence`] after 40 steps; [`StabilityError::TrackingResidual`]
/// for a residual above `tolerance`; [`StabilityError::Eigen`] for a non-finite matrix.
pub fn refine(
    a: &DMatrix<f64>,
    start: &Tracked,
    tolerance: f64,
) -> Result<Tracked, StabilityError> {
    refine_in(&mut ComplexLu::new(), a, start, tolerance)
}

/// [`refine`] with the factorization buffers of `lu` (reused across calls of the same order,
/// so a tracking loop does not allocate them per point); the result is bit for bit that of
/// [`refine`].
///
/// # Errors
/// As [`refine`].
pub fn refine_in(
    lu: &mut ComplexLu,
    a: &DMatrix<f64>,
    start: &Tracked,
    tolerance: f64,
) -> Result<Tracked, StabilityError> {
    let mut mu = start.lambda;
    let mut v = start.right.clone();
    let mut w = start.left.clone();
    let mut av = vec![C64::new(0.0, 0.0); a.nrows()];
    for it in 1..=40 {
        // The matrix is checked and converted once; later steps change only the shift.
        if it == 1 {
            lu.factor_shifted(a, mu)?;
        } else {
            lu.refactor_shifted(mu)?;
        }
        lu.solve(&mut v)?;
        normalize(&mut v)?;
        lu.solve_adjoint(&mut w)?;
        normalize(&mut w)?;
        let den = dot_h(&w, &v);
        mat_vec_into(a, &v, &mut av);
        let next = if den.norm() > 1e-8 {
            dot_h(&w, &av) / den
        } else {
            // Nearly defective: fall back on the one-sided quotient.
            dot_h(&v, &av)
        };
        let step = (next - mu).norm();
        mu = next;
        // Two-sided Rayleigh iteration converges cubically for a simple eigenvalue: once a
        // step corrects the shift by ≤ 1e-6 (|μ| + 1), the remaining error is O(1e-18) × the
        // eigenvector conditioning, below the 1e-13 the boundaries need; the residual test
        // below guards the assumption.
        if step <= 1e-6 * (mu.norm() + 1.0) {
            let res = relative_residual(a, mu, &v);
            if res > tolerance {
                return Err(StabilityError::TrackingResidual {
                    re: mu.re,
                    im: mu.im,
                    residual: res,
                    tolerance,
                });
            }
            return Ok(Tracked {
                lambda: mu,
                right: v,
                left: w,
                factorizations: it,
            });
        }
    }
    Err(StabilityError::NoConvergence {
        what: "Rayleigh-quotient eigenvalue tracking".into(),
        iterations: 40,
    })
}

/// A left eigenvector for a converged right pair, by one adjoint inverse-iteration step.
///
/// # Errors
/// [`StabilityError::Eigen`] if the vector cannot be normalized.
pub fn left_vector(a: &DMatrix<f64>, lambda: C64) -> Result<Vec<C64>, StabilityError> {
    let n = a.nrows();
    let offset = 1e-10 * (a.norm() + lambda.norm()).max(1.0);
    let lu = ComplexLu::shifted(a, lambda + C64::new(offset, offset))?;
    let mut w: Vec<C64> = (0..n)
        .map(|i| C64::new(0.7 - 0.03 * i as f64, 0.2 + 0.1 * i as f64))
        .collect();
    for _ in 0..2 {
        lu.solve_adjoint(&mut w)?;
        normalize(&mut w)?;
    }
    Ok(w)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped oscillator (−0.05 ± 2i) coupled to two real modes.
    fn matrix(shift: f64) -> DMatrix<f64> {
        #[rustfmt::skip]
        let a = DMatrix::from_row_slice(4, 4, &[
            -0.05, 2.0, 0.1, 0.0,
            -2.0, -0.05, 0.0, 0.2,
            0.3, 0.0, -1.0 + shift, 0.1,
            0.0, 0.1, 0.0, -3.0,
        ]);
        a
    }

    #[test]
    fn refining_with_reused_buffers_equals_a_fresh_refinement() {
        let a = matrix(0.0);
        let lambda = C64::new(-0.05, 2.0);
        let start = Tracked {
            lambda: lambda + C64::new(1e-3, -2e-3),
            right: vec![
                C64::new(0.7, 0.0),
                C64::new(0.0, 0.7),
                C64::new(0.01, 0.0),
                C64::new(0.0, 0.01),
            ],
            left: left_vector(&a, lambda).unwrap(),
            factorizations: 0,
        };
        let fresh = refine(&a, &start, 1e-10).unwrap();
        assert!((fresh.lambda - lambda).norm() < 0.05, "{}", fresh.lambda);
        assert!(relative_residual(&a, fresh.lambda, &fresh.right) < 1e-12);
        // The buffers last held another matrix's factors (and of another order).
        let mut lu = ComplexLu::shifted(&DMatrix::identity(6, 6), C64::new(0.5, 0.5)).unwrap();
        refine_in(&mut lu, &matrix(0.4), &start, 1e-10).unwrap();
        let reused = refine_in(&mut lu, &a, &start, 1e-10).unwrap();
        assert_eq!(reused, fresh);
        assert_eq!(
            (reused.lambda.re.to_bits(), reused.lambda.im.to_bits()),
            (fresh.lambda.re.to_bits(), fresh.lambda.im.to_bits())
        );
    }
}
