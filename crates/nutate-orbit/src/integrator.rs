//! Adaptive Runge–Kutta–Fehlberg 7(8) integrator (Fehlberg 1968, NASA TR R-287).
//!
//! Thirteen stages; the eighth-order solution is propagated (local extrapolation) and the
//! difference to the seventh-order one, 41/840 (k₁ + k₁₁ − k₁₂ − k₁₃) h, controls the step.
//! The coefficients are rational; the tests check their consistency (row sums equal the
//! nodes, weights sum to one), the order conditions up to order 5, and the observed order
//! of convergence on the two-body problem.

use crate::OrbitError;
use nalgebra::SVector;

/// Nodes c_i.
pub const C: [f64; 13] = [
    0.0,
    2.0 / 27.0,
    1.0 / 9.0,
    1.0 / 6.0,
    5.0 / 12.0,
    1.0 / 2.0,
    5.0 / 6.0,
    1.0 / 6.0,
    2.0 / 3.0,
    1.0 / 3.0,
    1.0,
    0.0,
    1.0,
];

/// Stage coefficients a_ij (lower triangle, row i has i entries).
pub const A: [[f64; 12]; 13] = [
    [0.0; 12],
    [2.0 / 27.0, 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.],
    [
        1.0 / 36.0,
        1.0 / 12.0,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        1.0 / 24.0,
        0.0,
        1.0 / 8.0,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        5.0 / 12.0,
        0.0,
        -25.0 / 16.0,
        25.0 / 16.0,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        1.0 / 20.0,
        0.0,
        0.0,
        1.0 / 4.0,
        1.0 / 5.0,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        -25.0 / 108.0,
        0.0,
        0.0,
        125.0 / 108.0,
        -65.0 / 27.0,
        125.0 / 54.0,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        31.0 / 300.0,
        0.0,
        0.0,
        0.0,
        61.0 / 225.0,
        -2.0 / 9.0,
        13.0 / 900.0,
        0.,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        2.0,
        0.0,
        0.0,
        -53.0 / 6.0,
        704.0 / 45.0,
        -107.0 / 9.0,
        67.0 / 90.0,
        3.0,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        -91.0 / 108.0,
        0.0,
        0.0,
        23.0 / 108.0,
        -976.0 / 135.0,
        311.0 / 54.0,
        -19.0 / 60.0,
        17.0 / 6.0,
        -1.0 / 12.0,
        0.,
        0.,
        0.,
    ],
    [
        2383.0 / 4100.0,
        0.0,
        0.0,
        -341.0 / 164.0,
        4496.0 / 1025.0,
        -301.0 / 82.0,
        2133.0 / 4100.0,
        45.0 / 82.0,
        45.0 / 164.0,
        18.0 / 41.0,
        0.,
        0.,
    ],
    [
        3.0 / 205.0,
        0.0,
        0.0,
        0.0,
        0.0,
        -6.0 / 41.0,
        -3.0 / 205.0,
        -3.0 / 41.0,
        3.0 / 41.0,
        6.0 / 41.0,
        0.0,
        0.,
    ],
    [
        -1777.0 / 4100.0,
        0.0,
        0.0,
        -341.0 / 164.0,
        4496.0 / 1025.0,
        -289.0 / 82.0,
        2193.0 / 4100.0,
        51.0 / 82.0,
        33.0 / 164.0,
        12.0 / 41.0,
        0.0,
        1.0,
    ],
];

/// Eighth-order weights.
pub const B8: [f64; 13] = [
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    34.0 / 105.0,
    9.0 / 35.0,
    9.0 / 35.0,
    9.0 / 280.0,
    9.0 / 280.0,
    0.0,
    41.0 / 840.0,
    41.0 / 840.0,
];

/// Seventh-order weights.
pub const B7: [f64; 13] = [
    41.0 / 840.0,
    0.0,
    0.0,
    0.0,
    0.0,
    34.0 / 105.0,
    9.0 / 35.0,
    9.0 / 35.0,
    9.0 / 280.0,
    9.0 / 280.0,
    41.0 / 840.0,
    0.0,
    0.0,
];

/// A first-order system y' = f(t, y) of fixed dimension N.
pub trait OdeSystem<const N: usize> {
    /// The derivative f(t, y).
    fn derivative(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;

    /// Scaled size of a local error estimate `err` at state `y`; a step is accepted when ≤ 1.
    /// The default is the max-norm of errᵢ / (atol + rtol |yᵢ|).
    fn error_norm(&self, err: &SVector<f64, N>, y: &SVector<f64, N>, tol: &Tolerance) -> f64 {
        err.iter()
            .zip(y.iter())
            .map(|(e, v)| e.abs() / (tol.atol + tol.rtol * v.abs()))
            .fold(0.0, f64::max)
    }
}

/// Error tolerances of the adaptive integrator.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Tolerance {
    /// Relative tolerance per step.
    pub rtol: f64,
    /// Absolute tolerance per step (units of the state).
    pub atol: f64,
    /// Largest allowed step, s.
    pub max_step: f64,
    /// Most steps allowed in one call.
    pub max_steps: usize,
}

impl Default for Tolerance {
    fn default() -> Self {
        Self {
            rtol: 1e-12,
            atol: 1e-6,
            max_step: 3600.0,
            max_steps: 200_000,
        }
    }
}

/// Step counts of one integration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct StepStats {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
}

/// One RKF7(8) step of size `h`: (eighth-order solution, error estimate).
pub fn rkf78_step<const N: usize, S: OdeSystem<N>>(
    sys: &S,
    t: f64,
    y: &SVector<f64, N>,
    h: f64,
) -> (SVector<f64, N>, SVector<f64, N>) {
    let mut k = [SVector::<f64, N>::zeros(); 13];
    for i in 0..13 {
        let mut yi = *y;
        for j in 0..i {
            if A[i][j] != 0.0 {
                yi += k[j] * (h * A[i][j]);
            }
        }
        k[i] = sys.derivative(t + C[i] * h, &yi);
    }
    let mut y8 = *y;
    for i in 0..13 {
        if B8[i] != 0.0 {
            y8 += k[i] * (h * B8[i]);
        }
    }
    let err = (k[0] + k[10] - k[11] - k[12]) * (h * 41.0 / 840.0);
    (y8, err)
}

/// Integrates from (t0, y0) to t1 (either direction) with adaptive steps. `h_guess` is the
/// first trial step magnitude (updated to the last proposed step on return, so consecutive
/// calls over an ephemeris reuse it).
///
/// # Errors
/// [`OrbitError::Integration`] when the step underflows, the state stops being finite, or
/// `max_steps` is exceeded.
pub fn integrate<const N: usize, S: OdeSystem<N>>(
    sys: &S,
    t0: f64,
    y0: &SVector<f64, N>,
    t1: f64,
    tol: &Tolerance,
    h_guess: &mut f64,
    stats: &mut StepStats,
) -> Result<SVector<f64, N>, OrbitError> {
    let dir = if t1 >= t0 { 1.0 } else { -1.0 };
    let mut t = t0;
    let mut y = *y0;
    let mut h = h_guess.abs().min(tol.max_step).max(1e-6);
    let mut steps = 0usize;
    while (t1 - t) * dir > 0.0 {
        let remaining = (t1 - t).abs();
        let last = h >= remaining;
        let h_try = if last { remaining } else { h };
        let (y_new, err) = rkf78_step(sys, t, &y, dir * h_try);
        let en = sys.error_norm(&err, &y_new, tol);
        if !en.is_finite() || !y_new.iter().all(|v| v.is_finite()) {
            h = h_try * 0.25;
            stats.rejected += 1;
        } else if en <= 1.0 {
            t = if last { t1 } else { t + dir * h_try };
            y = y_new;
            stats.accepted += 1;
            let fac = if en == 0.0 {
                4.0
            } else {
                (0.9 * en.powf(-1.0 / 8.0)).clamp(0.2, 4.0)
            };
            // A clamped final step says nothing about the natural size: keep the larger.
            h = (h_try * fac)
                .max(if last { h } else { 0.0 })
                .min(tol.max_step);
        } else {
            h = h_try * (0.9 * en.powf(-1.0 / 8.0)).clamp(0.2, 1.0);
            stats.rejected += 1;
        }
        steps += 1;
        if steps > tol.max_steps {
            return Err(OrbitError::Integration {
                t,
                reason: format!("more than {} steps", tol.max_steps),
            });
        }
        if h < 1e-9 * (1.0 + t.abs()) {
            return Err(OrbitError::Integration {
                t,
                reason: format!("step size underflow (h = {h} s)"),
            });
        }
    }
    *h_guess = h;
    Ok(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tableau_is_consistent() {
        for i in 0..13 {
            let s: f64 = A[i].iter().sum();
            // Rational entries in binary: sums exact to a few ulps of the largest term (~16).
            assert!((s - C[i]).abs() < 1e-13, "row {i}: {s} vs {}", C[i]);
        }
        assert!((B8.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert!((B7.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn order_conditions_up_to_five() {
        // Σ b c^{q−1} = 1/q for q ≤ 8 (quadrature conditions), and the "tall tree" conditions
        // Σ b_i a_ij c_j^{q-1} = 1/(q(q+1)) for q ≤ 4 — both fail for a single mistyped entry.
        for q in 1..=8 {
            let s: f64 = (0..13).map(|i| B8[i] * C[i].powi(q - 1)).sum();
            assert!(
                (s - 1.0 / f64::from(q)).abs() < 1e-14,
                "quadrature q={q}: {s}"
            );
        }
        for q in 1..=4 {
            let mut s = 0.0;
            for i in 0..13 {
                for j in 0..i {
                    s += B8[i] * A[i][j] * C[j].powi(q - 1);
                }
            }
            let want = 1.0 / f64::from(q * (q + 1));
            assert!((s - want).abs() < 1e-13, "q={q}: {s} vs {want}");
        }
        // Σ b_i c_i a_ij c_j = 1/8 (order-4 tree) and Σ b_i a_ij a_jk c_k = 1/24.
        let mut s1 = 0.0;
        let mut s2 = 0.0;
        for i in 0..13 {
            for j in 0..i {
                s1 += B8[i] * C[i] * A[i][j] * C[j];
                for k in 0..j {
                    s2 += B8[i] * A[i][j] * A[j][k] * C[k];
                }
            }
        }
        assert!((s1 - 1.0 / 8.0).abs() < 1e-13);
        assert!((s2 - 1.0 / 24.0).abs() < 1e-13);
    }

    struct Harmonic;
    impl OdeSystem<2> for Harmonic {
        fn derivative(&self, _t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
            SVector::<f64, 2>::new(y[1], -y[0])
        }
    }

    #[test]
    fn fixed_step_convergence_is_eighth_order() {
        // Error after t = 10 with N steps must fall by ≈ 2⁸ when N doubles.
        let run = |n: usize| {
            let h = 10.0 / n as f64;
            let mut y = SVector::<f64, 2>::new(1.0, 0.0);
            for s in 0..n {
                y = rkf78_step(&Harmonic, s as f64 * h, &y, h).0;
            }
            ((y[0] - 10f64.cos()).powi(2) + (y[1] + 10f64.sin()).powi(2)).sqrt()
        };
        let (e1, e2) = (run(10), run(20));
        let order = (e1 / e2).log2();
        assert!(
            order > 7.5 && order < 9.5,
            "observed order {order} ({e1}, {e2})"
        );
    }

    #[test]
    fn adaptive_harmonic_meets_tolerance_backwards_too() {
        let tol = Tolerance {
            rtol: 1e-12,
            atol: 1e-12,
            max_step: 1.0,
            max_steps: 100_000,
        };
        let y0 = SVector::<f64, 2>::new(1.0, 0.0);
        let mut h = 0.1;
        let mut st = StepStats::default();
        let y = integrate(&Harmonic, 0.0, &y0, 50.0, &tol, &mut h, &mut st).unwrap();
        // ~10³ steps of local error ≤ 1e-12 each: global error ≲ 1e-9.
        assert!((y[0] - 50f64.cos()).abs() < 1e-9);
        let back = integrate(&Harmonic, 50.0, &y, 0.0, &tol, &mut h, &mut st).unwrap();
        assert!((back - y0).norm() < 2e-9);
    }
}
