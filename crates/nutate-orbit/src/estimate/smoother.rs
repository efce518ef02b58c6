//! Rauch–Tung–Striebel fixed-interval smoother over a filter run:
//! C_k = P_k Φ_{k+1}ᵀ (P⁻_{k+1})⁻¹, x̂ˢ_k = x̂_k + C_k (x̂ˢ_{k+1} − x̂⁻_{k+1}),
//! Pˢ_k = P_k + C_k (Pˢ_{k+1} − P⁻_{k+1}) C_kᵀ.
//!
//! Without process noise P⁻_{k+1} = Φ P_k Φᵀ, so C_k = Φ⁻¹ exactly and the recursion is the
//! backward map x̂ˢ_k = x̂_k + Φ⁻¹ (x̂ˢ_{k+1} − x̂⁻_{k+1}), Pˢ_k = Φ⁻¹ Pˢ_{k+1} Φ⁻ᵀ. Two
//! numerical facts shape the implementation:
//! * inverting the ill-conditioned P⁻ (metres against 1e-4 m/s, correlated to 1 − 1e-8) and the
//!   cancellation P_k − C P⁻ Cᵀ lose positive definiteness in double precision, so the
//!   Φ⁻¹ form is used whenever no process noise entered the step;
//! * the linear map Φ⁻¹ applied to x̂ˢ_{k+1} − x̂⁻_{k+1} (hundreds of metres early in the arc,
//!   where the filter is still poor) accumulates second-order errors over a thousand steps in
//!   the best-determined direction (the semi-major axis); so the smoothed state of a
//!   deterministic step is the exact backward propagation of x̂ˢ_{k+1} instead.
//!
//! The smoothed epoch state then equals the batch solution with the same prior to
//! linearization error — a test.

use super::Problem;
use super::ekf::FilterRun;
use crate::measurement::MeasurementModel;
use crate::{OrbitError, State6};
use nalgebra::{DMatrix, DVector};

/// One smoothed step.
#[derive(Debug, Clone, PartialEq)]
pub struct SmoothedStep {
    /// Time, s.
    pub t: f64,
    /// Smoothed state.
    pub x: DVector<f64>,
    /// Smoothed covariance.
    pub p: DMatrix<f64>,
}

fn inverse_psd(m: &DMatrix<f64>) -> DMatrix<f64> {
    // Equilibrate by the diagonal first (mixed units), then Cholesky.
    let n = m.nrows();
    let d = nalgebra::DVector::from_fn(n, |i, _| {
        if m[(i, i)] > 0.0 {
            1.0 / m[(i, i)].sqrt()
        } else {
            1.0
        }
    });
    let dm = DMatrix::from_diagonal(&d);
    if let Some(c) = (&dm * m * &dm).cholesky() {
        return &dm * c.inverse() * &dm;
    }
    // Fixed-gauge states have zero rows: the pseudo-inverse leaves them untouched.
    m.clone()
        .pseudo_inverse(1e-14 * m.norm())
        .unwrap_or_else(|_| DMatrix::zeros(m.nrows(), m.ncols()))
}

fn back_propagate<M: MeasurementModel>(
    problem: &Problem<'_, M>,
    x: &DVector<f64>,
    t1: f64,
    t0: f64,
) -> Result<DVector<f64>, OrbitError> {
    let mut out = x.clone();
    if (t1 - t0).abs() == 0.0 {
        return Ok(out);
    }
    for b in 0..x.len() / 6 {
        let s = State6::from_column_slice(&x.as_slice()[6 * b..6 * b + 6]);
        out.rows_mut(6 * b, 6)
            .copy_from(&problem.propagator.state_at(&s, t1, t0)?);
    }
    Ok(out)
}

/// Smooths `run` (made on `problem`); element k corresponds to `run.steps[k]`.
///
/// # Errors
/// Propagation errors of the backward pass.
pub fn smooth<M: MeasurementModel>(
    problem: &Problem<'_, M>,
    run: &FilterRun,
) -> Result<Vec<SmoothedStep>, OrbitError> {
    let n = run.steps.len();
    let mut out = vec![
        SmoothedStep {
            t: 0.0,
            x: DVector::zeros(0),
            p: DMatrix::zeros(0, 0)
        };
        n
    ];
    let last = &run.steps[n - 1];
    out[n - 1] = SmoothedStep {
        t: last.t,
        x: last.x.clone(),
        p: last.p.clone(),
    };
    for k in (0..n - 1).rev() {
        let cur = &run.steps[k];
        let next = &run.steps[k + 1];
        let phi_inv = if next.process_noise_added {
            None
        } else {
            next.phi.clone().try_inverse()
        };
        let (x, mut p) = match phi_inv {
            Some(pi) => (
                back_propagate(problem, &out[k + 1].x, next.t, cur.t)?,
                &pi * &out[k + 1].p * pi.transpose(),
            ),
            None => {
                let c = &cur.p * next.phi.transpose() * inverse_psd(&next.p_pred);
                let x = &cur.x + &c * (&out[k + 1].x - &next.x_pred);
                (
                    x.clone(),
                    &cur.p + &c * (&out[k + 1].p - &next.p_pred) * c.transpose(),
                )
            }
        };
        p = (&p + p.transpose()) * 0.5;
        out[k] = SmoothedStep { t: cur.t, x, p };
    }
    Ok(out)
}
