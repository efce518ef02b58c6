//! Rauch–Tung–Striebel fixed-interval smoother over a filter run:
//! C_k = P_k Φ_{k+1}ᵀ (P⁻_{k+1})⁻¹, x̂ˢ_k = x̂_k + C_k (x̂ˢ_{k+1} − x̂⁻_{k+1}),
//! Pˢ_k = P_k + C_k (Pˢ_{k+1} − P⁻_{k+1}) C_kᵀ. With no process noise the smoothed epoch
//! state is the batch solution with the same prior (to linearization error) — a test.

use super::ekf::FilterRun;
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
    if let Some(c) = m.clone().cholesky() {
        return c.inverse();
    }
    // Fixed-gauge states have zero rows: the pseudo-inverse leaves them untouched.
    m.clone().pseudo_inverse(1e-14 * m.norm()).unwrap_or_else(|_| DMatrix::zeros(m.nrows(), m.ncols()))
}

/// Smooths `run`; element k corresponds to `run.steps[k]`.
#[must_use]
pub fn smooth(run: &FilterRun) -> Vec<SmoothedStep> {
    let n = run.steps.len();
    let mut out = vec![
        SmoothedStep { t: 0.0, x: DVector::zeros(0), p: DMatrix::zeros(0, 0) };
        n
    ];
    let last = &run.steps[n - 1];
    out[n - 1] = SmoothedStep { t: last.t, x: last.x.clone(), p: last.p.clone() };
    for k in (0..n - 1).rev() {
        let cur = &run.steps[k];
        let next = &run.steps[k + 1];
        let c = &cur.p * next.phi.transpose() * inverse_psd(&next.p_pred);
        let x = &cur.x + &c * (&out[k + 1].x - &next.x_pred);
        let mut p = &cur.p + &c * (&out[k + 1].p - &next.p_pred) * c.transpose();
        p = (&p + p.transpose()) * 0.5;
        out[k] = SmoothedStep { t: cur.t, x, p };
    }
    out
}
