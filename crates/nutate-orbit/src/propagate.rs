//! Orbit propagation with the variational equations for the state transition matrix.
//!
//! State x = [r; v] (m, m/s). The 6×6 STM Φ(t, t₀) = ∂x(t)/∂x(t₀) obeys Φ̇ = A Φ with
//! A = [[0, I], [G, 0]], G = ∂a/∂r the gravity gradient (conservative field: ∂a/∂v = 0).
//! Step control uses the position and velocity only, scaled by |r| and |v|; the STM rides on
//! the same steps (its accuracy is checked against finite differences in the tests). The
//! sensitivity Ψ = ∂x(t)/∂p to the field parameters p = (μ, J2, J3, J4) obeys
//! Ψ̇ = A Ψ + [0; ∂a/∂p], Ψ(t₀) = 0 (Montenbruck & Gill, *Satellite Orbits*, 2000, §7.1).
//!
//! The `*_dense` ephemerides serve the estimators, which need the state at every range
//! (one a minute): instead of cutting the integrator's natural step at each output time,
//! they integrate with natural steps (capped at [`DENSE_STEP_FRACTION`] of the local time
//! scale r/|v|) and interpolate between the step points with the degree-7 Hermite polynomial
//! through the values and derivatives at four neighbouring steps. The interpolant is linear
//! in the node data, so a common rotation of all nodes rotates it exactly: the symmetry that
//! makes the joint problem rank deficient survives interpolation, and the null space stays at
//! the integrator's noise level (tests compare with the exact ephemeris).

use crate::constants::{FLATTENING, R_EARTH};
use crate::force::ForceModel;
use crate::integrator::{OdeSystem, StepStats, Tolerance, integrate};
use crate::{Matrix6, OrbitError, State6};
use nalgebra::{SMatrix, SVector, Vector3};
use std::convert::Infallible;

struct StateOde<'a>(&'a ForceModel);
struct StmOde<'a>(&'a ForceModel);
/// State, STM and the 6 × 4 sensitivity to (μ, J2, J3, J4): 6 + 36 + 24 components.
struct SensOde<'a>(&'a ForceModel);

/// Sensitivity ∂x(t)/∂p of one state to the field parameters (μ, J2, J3, J4), columns in the
/// order of [`crate::geodesy::GeodeticParameter::ALL`]; units m and m/s per parameter unit.
pub type Sensitivity = SMatrix<f64, 6, 4>;

/// Node spacing of the dense ephemerides, as a fraction of the local time scale r/|v|
/// (1/ω for a circular orbit). At this spacing the degree-7 Hermite interpolation error,
/// ≈ (h ω)⁸ · 2e-5, is below 1e-12 relative — the integrator's own tolerance.
pub const DENSE_STEP_FRACTION: f64 = 0.125;

fn orbit_error_norm<const N: usize>(
    err: &SVector<f64, N>,
    y: &SVector<f64, N>,
    tol: &Tolerance,
) -> f64 {
    let r = Vector3::new(y[0], y[1], y[2]).norm();
    let v = Vector3::new(y[3], y[4], y[5]).norm();
    let er = Vector3::new(err[0], err[1], err[2]).norm();
    let ev = Vector3::new(err[3], err[4], err[5]).norm();
    (er / (tol.atol + tol.rtol * r)).max(ev / (tol.atol * 1e-3 + tol.rtol * v))
}

impl OdeSystem for StateOde<'_> {
    type State = SVector<f64, 6>;
    type Error = Infallible;
    fn derivative(&self, _t: f64, y: &SVector<f64, 6>) -> Result<SVector<f64, 6>, Infallible> {
        let a = self.0.acceleration(&Vector3::new(y[0], y[1], y[2]));
        Ok(SVector::<f64, 6>::new(y[3], y[4], y[5], a.x, a.y, a.z))
    }
    fn error_norm(&self, err: &SVector<f64, 6>, y: &SVector<f64, 6>, tol: &Tolerance) -> f64 {
        orbit_error_norm(err, y, tol)
    }
}

/// The derivative of [r; v] followed by 6-component columns c = [p; q] of the variational
/// equations, ċ = [q; G p] with G = ∂a/∂r, the last `forcing.len()` columns forced:
/// ċ = [q; G p + f] (the sensitivities to the field parameters, f = ∂a/∂p). `N` = 6 + 6·columns.
fn variational<const N: usize>(
    force: &ForceModel,
    y: &SVector<f64, N>,
    forcing: &[Vector3<f64>],
) -> SVector<f64, N> {
    let r = Vector3::new(y[0], y[1], y[2]);
    let a = force.acceleration(&r);
    let g = force.gradient(&r);
    let mut d = SVector::<f64, N>::zeros();
    d[0] = y[3];
    d[1] = y[4];
    d[2] = y[5];
    d[3] = a.x;
    d[4] = a.y;
    d[5] = a.z;
    let columns = (N - 6) / 6;
    let first_forced = columns - forcing.len();
    // Column-major: column j occupies y[6 + 6j .. 12 + 6j]; top three rows ← bottom three,
    // bottom three ← G · top three (+ the forcing).
    for j in 0..columns {
        let o = 6 + 6 * j;
        let top = Vector3::new(y[o], y[o + 1], y[o + 2]);
        let mut gt = g * top;
        if j >= first_forced {
            gt += forcing[j - first_forced];
        }
        d[o] = y[o + 3];
        d[o + 1] = y[o + 4];
        d[o + 2] = y[o + 5];
        d[o + 3] = gt.x;
        d[o + 4] = gt.y;
        d[o + 5] = gt.z;
    }
    d
}

impl OdeSystem for StmOde<'_> {
    type State = SVector<f64, 42>;
    type Error = Infallible;
    fn derivative(&self, _t: f64, y: &SVector<f64, 42>) -> Result<SVector<f64, 42>, Infallible> {
        Ok(variational(self.0, y, &[]))
    }
    fn error_norm(&self, err: &SVector<f64, 42>, y: &SVector<f64, 42>, tol: &Tolerance) -> f64 {
        orbit_error_norm(err, y, tol)
    }
}

impl OdeSystem for SensOde<'_> {
    type State = SVector<f64, 66>;
    type Error = Infallible;
    /// Ten columns: the six of Φ, then the four of Ψ, forced by ∂a/∂p.
    fn derivative(&self, _t: f64, y: &SVector<f64, 66>) -> Result<SVector<f64, 66>, Infallible> {
        let dp = self.0.parameter_partials(&Vector3::new(y[0], y[1], y[2]));
        Ok(variational(self.0, y, &dp))
    }
    fn error_norm(&self, err: &SVector<f64, 66>, y: &SVector<f64, 66>, tol: &Tolerance) -> f64 {
        orbit_error_norm(err, y, tol)
    }
}

/// A numerical propagator: force model plus integrator tolerances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Propagator {
    /// Gravity field.
    pub force: ForceModel,
    /// Integrator tolerances.
    pub tol: Tolerance,
}

/// Smallest geocentric radius accepted (the polar radius), m.
const MIN_RADIUS: f64 = R_EARTH * (1.0 - FLATTENING);

fn check_radius(x: &State6, t: f64) -> Result<(), OrbitError> {
    let r = Vector3::new(x[0], x[1], x[2]).norm();
    if !r.is_finite() {
        return Err(OrbitError::NonFinite {
            what: format!("propagated state at t = {t} s"),
        });
    }
    if r < MIN_RADIUS {
        return Err(OrbitError::Impact { radius: r, t });
    }
    Ok(())
}

fn pack(x: &State6, phi: &Matrix6) -> SVector<f64, 42> {
    let mut y = SVector::<f64, 42>::zeros();
    y.fixed_rows_mut::<6>(0).copy_from(x);
    y.fixed_rows_mut::<36>(6).copy_from_slice(phi.as_slice());
    y
}

fn unpack(y: &SVector<f64, 42>) -> (State6, Matrix6) {
    let x = State6::from_column_slice(&y.as_slice()[..6]);
    let phi = Matrix6::from_column_slice(&y.as_slice()[6..]);
    (x, phi)
}

impl Propagator {
    /// A propagator with default tolerances.
    #[must_use]
    pub fn new(force: ForceModel) -> Self {
        Self {
            force,
            tol: Tolerance::default(),
        }
    }

    fn initial_step(&self, x0: &State6) -> f64 {
        // A fiftieth of the orbital period scale √(r³/μ).
        let r = Vector3::new(x0[0], x0[1], x0[2]).norm();
        ((r.powi(3) / self.force.mu).sqrt() * 0.1).min(self.tol.max_step)
    }

    /// State at `t1` from state `x0` at `t0`.
    ///
    /// # Errors
    /// [`OrbitError::Integration`], [`OrbitError::Impact`], [`OrbitError::NonFinite`].
    pub fn state_at(&self, x0: &State6, t0: f64, t1: f64) -> Result<State6, OrbitError> {
        Ok(self.ephemeris(x0, t0, &[t1])?[0])
    }

    /// State and STM Φ(t1, t0) at `t1`.
    ///
    /// # Errors
    /// As [`Self::state_at`].
    pub fn state_stm_at(
        &self,
        x0: &State6,
        t0: f64,
        t1: f64,
    ) -> Result<(State6, Matrix6), OrbitError> {
        Ok(self.ephemeris_stm(x0, t0, &[t1])?[0])
    }

    /// States at each of `times` (s, monotone in one direction from `t0`).
    ///
    /// # Errors
    /// As [`Self::state_at`].
    pub fn ephemeris(
        &self,
        x0: &State6,
        t0: f64,
        times: &[f64],
    ) -> Result<Vec<State6>, OrbitError> {
        check_radius(x0, t0)?;
        let sys = StateOde(&self.force);
        let mut h = self.initial_step(x0);
        let mut st = StepStats::default();
        let (mut t, mut y) = (t0, *x0);
        let mut out = Vec::with_capacity(times.len());
        for &tk in times {
            y = integrate(&sys, t, &y, tk, &self.tol, &mut h, &mut st)?;
            t = tk;
            check_radius(&y, t)?;
            out.push(y);
        }
        Ok(out)
    }

    /// States and STMs Φ(tₖ, t₀) at each of `times`.
    ///
    /// # Errors
    /// As [`Self::state_at`].
    pub fn ephemeris_stm(
        &self,
        x0: &State6,
        t0: f64,
        times: &[f64],
    ) -> Result<Vec<(State6, Matrix6)>, OrbitError> {
        check_radius(x0, t0)?;
        let sys = StmOde(&self.force);
        let mut h = self.initial_step(x0);
        let mut st = StepStats::default();
        let mut t = t0;
        let mut y = pack(x0, &Matrix6::identity());
        let mut out = Vec::with_capacity(times.len());
        for &tk in times {
            y = integrate(&sys, t, &y, tk, &self.tol, &mut h, &mut st)?;
            t = tk;
            let (x, phi) = unpack(&y);
            check_radius(&x, t)?;
            out.push((x, phi));
        }
        Ok(out)
    }

    /// States at each of `times` by natural-step integration and Hermite interpolation (see
    /// the module documentation); `times` monotone in one direction from `t0`.
    ///
    /// # Errors
    /// As [`Self::state_at`]; [`OrbitError::InvalidParameter`] for non-monotone times.
    pub fn ephemeris_dense(
        &self,
        x0: &State6,
        t0: f64,
        times: &[f64],
    ) -> Result<Vec<State6>, OrbitError> {
        let sys = StateOde(&self.force);
        self.dense(&sys, x0, t0, times)
    }

    /// States and STMs Φ(tₖ, t₀) at each of `times`, dense (see [`Self::ephemeris_dense`]).
    ///
    /// # Errors
    /// As [`Self::ephemeris_dense`].
    pub fn ephemeris_stm_dense(
        &self,
        x0: &State6,
        t0: f64,
        times: &[f64],
    ) -> Result<Vec<(State6, Matrix6)>, OrbitError> {
        let sys = StmOde(&self.force);
        let y0 = pack(x0, &Matrix6::identity());
        let out = self.dense(&sys, &y0, t0, times)?;
        Ok(out.iter().map(unpack).collect())
    }

    /// States, STMs and the sensitivities Ψ(tₖ) = ∂x(tₖ)/∂(μ, J2, J3, J4) at each of
    /// `times`, dense (see [`Self::ephemeris_dense`]).
    ///
    /// # Errors
    /// As [`Self::ephemeris_dense`].
    pub fn ephemeris_sensitivity_dense(
        &self,
        x0: &State6,
        t0: f64,
        times: &[f64],
    ) -> Result<Vec<(State6, Matrix6, Sensitivity)>, OrbitError> {
        let sys = SensOde(&self.force);
        let mut y0 = SVector::<f64, 66>::zeros();
        y0.fixed_rows_mut::<6>(0).copy_from(x0);
        y0.fixed_rows_mut::<36>(6)
            .copy_from_slice(Matrix6::identity().as_slice());
        let out = self.dense(&sys, &y0, t0, times)?;
        Ok(out
            .iter()
            .map(|y| {
                let x = State6::from_column_slice(&y.as_slice()[..6]);
                let phi = Matrix6::from_column_slice(&y.as_slice()[6..42]);
                let psi = Sensitivity::from_column_slice(&y.as_slice()[42..66]);
                (x, phi, psi)
            })
            .collect())
    }

    /// Natural-step nodes from `t0` to the farthest of `times`, then the interpolated values.
    fn dense<const N: usize, S: OdeSystem<State = SVector<f64, N>, Error = Infallible>>(
        &self,
        sys: &S,
        y0: &SVector<f64, N>,
        t0: f64,
        times: &[f64],
    ) -> Result<Vec<SVector<f64, N>>, OrbitError> {
        let x0 = State6::from_column_slice(&y0.as_slice()[..6]);
        check_radius(&x0, t0)?;
        let Some(&t_end) = times.last() else {
            return Ok(Vec::new());
        };
        let dir = if t_end >= t0 { 1.0 } else { -1.0 };
        let mut last = t0;
        for &t in times {
            if !t.is_finite() || (t - last) * dir < 0.0 {
                return Err(OrbitError::invalid(
                    "ephemeris time",
                    t,
                    "times must be finite and monotone in one direction from the start",
                ));
            }
            last = t;
        }
        if (t_end - t0).abs() == 0.0 {
            return Ok(vec![*y0; times.len()]);
        }
        let nodes = self.nodes(sys, y0, t0, t_end, dir)?;
        let mut out = Vec::with_capacity(times.len());
        let mut n = 0;
        for &t in times {
            while n + 2 < nodes.t.len() && (t - nodes.t[n + 1]) * dir >= 0.0 {
                n += 1;
            }
            out.push(nodes.interpolate(n, t));
        }
        Ok(out)
    }

    /// Integrates with natural steps capped at [`DENSE_STEP_FRACTION`] · r/|v| (and at a
    /// third of the span, so that every interval has a four-node stencil).
    fn nodes<const N: usize, S: OdeSystem<State = SVector<f64, N>, Error = Infallible>>(
        &self,
        sys: &S,
        y0: &SVector<f64, N>,
        t0: f64,
        t_end: f64,
        dir: f64,
    ) -> Result<Nodes<N>, OrbitError> {
        let x0 = State6::from_column_slice(&y0.as_slice()[..6]);
        let span_cap = (t_end - t0).abs() / 3.0;
        let mut h = self.initial_step(&x0);
        let mut stats = StepStats::default();
        let mut nodes = Nodes {
            t: vec![t0],
            y: vec![*y0],
            f: vec![never(sys.derivative(t0, y0))],
        };
        let (mut t, mut y) = (t0, *y0);
        while (t_end - t) * dir > 0.0 {
            let step = h.min(DENSE_STEP_FRACTION * time_scale(&y)).min(span_cap);
            let remaining = (t_end - t).abs();
            // A last sliver shorter than a thousandth of a step is merged into this one.
            let t1 = if step >= remaining * (1.0 - 1e-3) {
                t_end
            } else {
                t + dir * step
            };
            h = step;
            y = integrate(sys, t, &y, t1, &self.tol, &mut h, &mut stats)?;
            t = t1;
            check_radius(&State6::from_column_slice(&y.as_slice()[..6]), t)?;
            nodes.t.push(t);
            nodes.f.push(never(sys.derivative(t, &y)));
            nodes.y.push(y);
        }
        Ok(nodes)
    }
}

/// The value of a derivative that cannot fail.
fn never<T>(r: Result<T, Infallible>) -> T {
    match r {
        Ok(v) => v,
        Err(e) => match e {},
    }
}

/// The local time scale r/|v| of a state (1/ω on a circular orbit), s.
fn time_scale<const N: usize>(y: &SVector<f64, N>) -> f64 {
    let r = Vector3::new(y[0], y[1], y[2]).norm();
    let v = Vector3::new(y[3], y[4], y[5]).norm();
    if v > 0.0 { r / v } else { f64::INFINITY }
}

/// Step points of one natural-step integration: times, values and derivatives (≥ 4 points).
struct Nodes<const N: usize> {
    t: Vec<f64>,
    y: Vec<SVector<f64, N>>,
    f: Vec<SVector<f64, N>>,
}

impl<const N: usize> Nodes<N> {
    /// Value at `t` in interval `n` ([tₙ, tₙ₊₁]): the node itself at a node, otherwise the
    /// degree-7 Hermite polynomial through values and derivatives at nodes n−1 … n+2
    /// (shifted inwards at the ends), in Lagrange form: with Lᵢ the cubic Lagrange basis,
    /// y(t) = Σᵢ [(1 − 2 Lᵢ′(tᵢ)(t − tᵢ)) yᵢ + (t − tᵢ) fᵢ] Lᵢ(t)².
    fn interpolate(&self, n: usize, t: f64) -> SVector<f64, N> {
        // At a node the integrated value itself (exact equality is the intent).
        if (t - self.t[n]).abs() == 0.0 {
            return self.y[n];
        }
        if (t - self.t[n + 1]).abs() == 0.0 {
            return self.y[n + 1];
        }
        let k = n.saturating_sub(1).min(self.t.len() - 4);
        let ts = &self.t[k..k + 4];
        let mut out = SVector::<f64, N>::zeros();
        for i in 0..4 {
            let (mut l, mut dl) = (1.0, 0.0);
            for j in 0..4 {
                if j != i {
                    l *= (t - ts[j]) / (ts[i] - ts[j]);
                    dl += 1.0 / (ts[i] - ts[j]);
                }
            }
            let dt = t - ts[i];
            let l2 = l * l;
            out += self.y[k + i] * ((1.0 - 2.0 * dl * dt) * l2);
            out += self.f[k + i] * (dt * l2);
        }
        out
    }
}
