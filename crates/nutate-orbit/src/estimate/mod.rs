//! Estimators sharing one measurement model and one linearization: the paper's recursive
//! rectification (sequential EKF, [`ekf`]), iterated batch least squares ([`batch`]) and the
//! Rauch–Tung–Striebel smoother ([`smoother`]).
//!
//! The estimated vector is the state at the epoch t = 0: the target's [r; v] (tracker known),
//! or [tracker; target] (12 states). The dynamics are block diagonal — the satellites do not
//! interact — so only the measurement couples them.

pub mod batch;
pub mod ekf;
pub mod smoother;

use crate::config::SolveFor;
use crate::measurement::{Link, MeasurementModel, Observation};
use crate::propagate::Propagator;
use crate::{OrbitError, State6};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// An estimation problem: model, propagator, data, and what is solved for.
#[derive(Debug, Clone)]
pub struct Problem<'a, M: MeasurementModel> {
    /// Measurement model.
    pub model: &'a M,
    /// Estimation propagator.
    pub propagator: Propagator,
    /// Observations, sorted by time, t ≥ 0.
    pub observations: &'a [Observation],
    /// Estimated states.
    pub solve_for: SolveFor,
    /// Tracker state at the epoch (known in target-only mode; ignored otherwise).
    pub tracker0: State6,
    known_tracker: Vec<State6>,
}

/// The linearized problem at one reference: residuals and the partials w.r.t. the epoch state.
#[derive(Debug, Clone)]
pub struct Linearization {
    /// Observed minus computed ranges, m.
    pub residuals: DVector<f64>,
    /// ∂ρ/∂x₀ (rows: observations; columns: estimated epoch states).
    pub jacobian: DMatrix<f64>,
    /// Noise σ of each observation, m.
    pub sigma: DVector<f64>,
    /// Line of sight clear at the reference.
    pub visible: Vec<bool>,
}

/// One residual of a finished estimate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Residual {
    /// Time, s.
    pub t: f64,
    /// Link.
    pub link: Link,
    /// Observed − computed, m (post-fit for the batch, pre-fit innovation for the filter).
    pub residual: f64,
    /// Noise σ, m.
    pub sigma: f64,
    /// Used in the solution (not edited).
    pub used: bool,
}

/// Residual statistics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ResidualStats {
    /// Observations.
    pub count: usize,
    /// Observations used.
    pub used: usize,
    /// Observations edited as outliers.
    pub rejected: usize,
    /// Mean of the used residuals, m.
    pub mean: f64,
    /// RMS of the used residuals, m.
    pub rms: f64,
    /// RMS of the used residuals divided by their σ (≈ 1 for a consistent fit).
    pub weighted_rms: f64,
}

impl ResidualStats {
    /// Statistics of `res`.
    #[must_use]
    pub fn of(res: &[Residual]) -> Self {
        let used: Vec<&Residual> = res.iter().filter(|r| r.used).collect();
        let n = used.len().max(1) as f64;
        let mean = used.iter().map(|r| r.residual).sum::<f64>() / n;
        let rms = (used.iter().map(|r| r.residual.powi(2)).sum::<f64>() / n).sqrt();
        let wrms = (used
            .iter()
            .map(|r| (r.residual / r.sigma).powi(2))
            .sum::<f64>()
            / n)
            .sqrt();
        Self {
            count: res.len(),
            used: used.len(),
            rejected: res.len() - used.len(),
            mean,
            rms,
            weighted_rms: wrms,
        }
    }
}

fn check_observations(obs: &[Observation]) -> Result<(), OrbitError> {
    if obs.is_empty() {
        return Err(OrbitError::NoMeasurements {
            reason: "the measurement list is empty".into(),
        });
    }
    let mut last = 0.0;
    for (i, o) in obs.iter().enumerate() {
        if !(o.t.is_finite() && o.range.is_finite() && o.sigma.is_finite()) {
            return Err(OrbitError::NonFinite {
                what: format!("observation {i}"),
            });
        }
        if o.t < last {
            return Err(OrbitError::invalid(
                &format!("observations[{i}].t"),
                o.t,
                "must be >= 0 and sorted by time",
            ));
        }
        if o.sigma <= 0.0 {
            return Err(OrbitError::invalid(
                &format!("observations[{i}].sigma"),
                o.sigma,
                "must be > 0",
            ));
        }
        if o.range <= 0.0 {
            return Err(OrbitError::invalid(
                &format!("observations[{i}].range"),
                o.range,
                "must be > 0",
            ));
        }
        last = o.t;
    }
    Ok(())
}

/// Splits an estimated vector into (tracker, target) epoch states.
#[must_use]
pub fn split_states(solve_for: SolveFor, x: &DVector<f64>, tracker0: &State6) -> (State6, State6) {
    match solve_for {
        SolveFor::Target => (*tracker0, State6::from_column_slice(&x.as_slice()[..6])),
        SolveFor::Both => (
            State6::from_column_slice(&x.as_slice()[..6]),
            State6::from_column_slice(&x.as_slice()[6..12]),
        ),
    }
}

/// Dimension of the estimated vector.
#[must_use]
pub fn dimension(solve_for: SolveFor) -> usize {
    match solve_for {
        SolveFor::Target => 6,
        SolveFor::Both => 12,
    }
}

/// The generators of a common rotation about the geocentre, as columns (dim × 3): for each
/// estimated satellite δr = k̂ × r, δv = k̂ × v, k̂ = x̂, ŷ, ẑ.
#[must_use]
pub fn rotation_generators(x: &DVector<f64>) -> DMatrix<f64> {
    let dim = x.len();
    let mut g = DMatrix::zeros(dim, 3);
    for k in 0..3 {
        let axis = nalgebra::Vector3::ith(k, 1.0);
        let mut o = 0;
        while o + 6 <= dim {
            let r = nalgebra::Vector3::new(x[o], x[o + 1], x[o + 2]);
            let v = nalgebra::Vector3::new(x[o + 3], x[o + 4], x[o + 5]);
            let dr = axis.cross(&r);
            let dv = axis.cross(&v);
            for i in 0..3 {
                g[(o + i, k)] = dr[i];
                g[(o + 3 + i, k)] = dv[i];
            }
            o += 6;
        }
    }
    g
}

impl<'a, M: MeasurementModel> Problem<'a, M> {
    /// Builds the problem; in target-only mode the known tracker ephemeris is computed once.
    ///
    /// # Errors
    /// [`OrbitError::NoMeasurements`] for no data; invalid observations; propagation errors.
    pub fn new(
        model: &'a M,
        propagator: Propagator,
        observations: &'a [Observation],
        solve_for: SolveFor,
        tracker0: State6,
    ) -> Result<Self, OrbitError> {
        check_observations(observations)?;
        let known_tracker = match solve_for {
            SolveFor::Target => {
                let times: Vec<f64> = observations.iter().map(|o| o.t).collect();
                propagator.ephemeris(&tracker0, 0.0, &times)?
            }
            SolveFor::Both => Vec::new(),
        };
        Ok(Self {
            model,
            propagator,
            observations,
            solve_for,
            tracker0,
            known_tracker,
        })
    }

    /// Dimension of the estimated vector (6 or 12).
    #[must_use]
    pub fn dim(&self) -> usize {
        dimension(self.solve_for)
    }

    /// Known tracker state at observation `k` (target-only mode).
    #[must_use]
    pub fn known_tracker(&self, k: usize) -> Option<&State6> {
        self.known_tracker.get(k)
    }

    /// Residuals and partials ∂ρ/∂x₀ at the reference epoch state `x0`.
    ///
    /// # Errors
    /// Propagation or measurement errors.
    pub fn linearize(&self, x0: &DVector<f64>) -> Result<Linearization, OrbitError> {
        let n = self.observations.len();
        let dim = self.dim();
        let times: Vec<f64> = self.observations.iter().map(|o| o.t).collect();
        let (s0, t0) = split_states(self.solve_for, x0, &self.tracker0);
        let target = self.propagator.ephemeris_stm(&t0, 0.0, &times)?;
        let tracker = match self.solve_for {
            SolveFor::Both => Some(self.propagator.ephemeris_stm(&s0, 0.0, &times)?),
            SolveFor::Target => None,
        };
        let mut residuals = DVector::zeros(n);
        let mut jacobian = DMatrix::zeros(n, dim);
        let mut sigma = DVector::zeros(n);
        let mut visible = Vec::with_capacity(n);
        for (k, o) in self.observations.iter().enumerate() {
            let (xs, phis) = match &tracker {
                Some(tr) => (tr[k].0, Some(&tr[k].1)),
                None => (self.known_tracker[k], None),
            };
            let (xt, phit) = (&target[k].0, &target[k].1);
            let p = self.model.predict(o.t, &o.link, &xs, xt)?;
            residuals[k] = o.range - p.range;
            sigma[k] = o.sigma;
            visible.push(p.visible);
            let ht = p.d_target * phit;
            match phis {
                Some(phis) => {
                    let hs = p.d_tracker * phis;
                    for j in 0..6 {
                        jacobian[(k, j)] = hs[j];
                        jacobian[(k, 6 + j)] = ht[j];
                    }
                }
                None => {
                    for j in 0..6 {
                        jacobian[(k, j)] = ht[j];
                    }
                }
            }
        }
        Ok(Linearization {
            residuals,
            jacobian,
            sigma,
            visible,
        })
    }
}

/// Whitened Jacobian (rows divided by σ) of the observations flagged in `used`.
#[must_use]
pub fn whitened_jacobian(lin: &Linearization, used: &[bool]) -> DMatrix<f64> {
    let rows: Vec<usize> = (0..lin.residuals.len()).filter(|&i| used[i]).collect();
    DMatrix::from_fn(rows.len(), lin.jacobian.ncols(), |i, j| {
        lin.jacobian[(rows[i], j)] / lin.sigma[rows[i]]
    })
}
