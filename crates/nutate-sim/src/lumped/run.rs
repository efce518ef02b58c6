//! Running the lumped model: the start on the linear nutation eigenvector, the RK4 time
//! history and the two-term linear-prediction fit of the nutation (see the parent module).

use super::{LumpedModel, LumpedState};
use crate::error::{SimError, invalid, positive};
use nalgebra::{UnitQuaternion, Vector3};
use nutate_spacecraft::component::{Combination, combinations};
use nutate_spacecraft::{AssemblyKind, Spacecraft, groups};
use nutate_stability::analysis::state_space;
use nutate_stability::eigen::{Solver, eigenpairs};
use nutate_stability::{C64, StabilityError, analyze_model};
use serde::Serialize;

/// The start on the linear nutation eigenvector and the linear eigenvalue it belongs to.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearStart {
    /// Re N of the linear (hybrid-coordinate or rigid) model [1/s].
    pub growth_rate: f64,
    /// Im N [rad/s].
    pub frequency: f64,
    /// The state: real part of the eigenvector, scaled to |(ω1, ω2)| = amplitude.
    pub state: LumpedState,
}

/// Largest number of RK4 steps one simulation may take (a safeguard against a step count
/// that overflows memory; the `nutate simulate` command has its own, lower, `--max-steps`).
pub const MAX_STEPS: f64 = 1e9;

/// Integration and fit settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SimulationOptions {
    /// RK4 step \[s\].
    pub step: f64,
    /// Integrated time \[s\].
    pub duration: f64,
    /// Samples before this time \[s\] are recorded but not fitted.
    pub settle: f64,
    /// Sampling interval \[s\] (rounded to a whole number of steps); for the fit it should be
    /// a few (≥ 4) samples per nutation period.
    pub sample_interval: f64,
}

/// One recorded sample of the time history.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sample {
    /// Time \[s\].
    pub time: f64,
    /// Carrier rates ω1, ω2, ω3 [rad/s].
    pub omega: [f64; 3],
    /// Damper angles δ1, δ2 \[rad\].
    pub delta: [f64; 2],
    /// Modal coordinates η, wing a then b \[m\].
    pub eta: Vec<f64>,
    /// |H| about the mass centre [N·m·s].
    pub angular_momentum: f64,
    /// Jacobi integral E \[J\] (module docs).
    pub energy: f64,
}

/// The fitted nutation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NutationFit {
    /// Growth rate σ of the oscillation in ω1, ω2 [1/s] (negative: decay).
    pub growth_rate: f64,
    /// Angular frequency [rad/s].
    pub frequency: f64,
    /// Samples fitted.
    pub samples: usize,
    /// RMS one-step prediction residual relative to the RMS signal (0 for one pure mode).
    pub residual: f64,
}

/// A simulation: the time history and its fit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Simulation {
    /// Samples every `sample_interval`, from t = 0.
    pub samples: Vec<Sample>,
    /// The fit over t ≥ settle.
    pub fit: NutationFit,
    /// RK4 steps taken.
    pub steps: usize,
}

impl LumpedModel {
    /// The linear model's nutation eigenvalue and the state on the real part of its
    /// eigenvector (phase: α̇1 real), scaled to |(ω1, ω2)| = `amplitude` (rad/s). The linear
    /// model is the component assembly's of the same description (hybrid coordinates with
    /// flexible wings, the combinations found by name).
    /// An active fuel body's tilt ξ and rate ξ̇ map to its attitude and rate (first order).
    ///
    /// # Errors
    /// Linear-model or eigen failures; [`SimError::InvalidParameter`] for a non-positive
    /// amplitude or a linear mode this model does not carry.
    pub fn linear_start(&self, desc: &Spacecraft, amplitude: f64) -> Result<LinearStart, SimError> {
        positive("amplitude", amplitude)?;
        let sat = desc.resolve()?;
        let transverse = AssemblyKind::Lagrange.assemble(&sat)?;
        // The modal coordinates of the linear model are wing combinations, found by name.
        let combos = sat.flexible.as_ref().map(combinations).unwrap_or_default();
        let nut = analyze_model(&sat, &transverse, Solver::Auto)?
            .nutation()
            .clone();
        let sys = state_space(&transverse.model)?;
        let tol = desc.satellite.analysis.residual_tolerance;
        let pairs = eigenpairs(&sys.a, Solver::Auto, tol)?;
        let best = nearest_eigenvalue(&pairs.values, C64::new(nut.re, nut.im))
            .ok_or(StabilityError::NoNutationMode)?;
        let v = &pairs.vectors[best];
        let n = sys.dof;
        let alpha = |name: &str| {
            sys.coordinates
                .iter()
                .position(|x| x.name == name)
                .filter(|&i| i < v.len())
                .ok_or_else(|| invalid(&format!("linear coordinate {name}"), 0.0, "missing"))
        };
        let (w1, w2) = (v[alpha("alpha1")?], v[alpha("alpha2")?]);
        let rate_norm = (w1.norm_sqr() + w2.norm_sqr()).sqrt();
        if rate_norm == 0.0 || !rate_norm.is_finite() {
            return Err(StabilityError::NoNutationMode.into());
        }
        // Phase making α̇1 real and positive, then the real part at the requested amplitude.
        let phase = if w1.norm() > 0.0 {
            w1.conj() / w1.norm()
        } else {
            C64::new(1.0, 0.0)
        };
        let scale = amplitude / rate_norm;
        let value = |z: C64| (z * phase).re * scale;
        let displacement = |i: usize| {
            sys.retained
                .iter()
                .position(|&r| r == i)
                .and_then(|p| v.get(n + p))
                .map_or(0.0, |z| value(*z))
        };
        let mut state = self.nominal(Vector3::new(value(w1), value(w2), 0.0));
        let (mut xi, mut xi_rate) = ([0.0; 2], [0.0; 2]);
        for (i, coord) in sys.coordinates.iter().enumerate() {
            let name = &coord.name;
            match name.as_str() {
                "delta1" | "delta2" if self.damper.is_some() => {
                    let k = usize::from(name == "delta2");
                    state.delta[k] = displacement(i);
                    state.delta[2 + k] = value(v[i]);
                }
                "xi1" | "xi2" if self.fuel.is_some() => {
                    let k = usize::from(name == "xi2");
                    xi[k] = displacement(i);
                    xi_rate[k] = value(v[i]);
                }
                _ if coord.group == groups::APPENDAGE => {
                    let combo = combos.iter().find(|c| c.name == *name).ok_or_else(|| {
                        invalid("linear appendage coordinate", i as f64, "no mode data")
                    })?;
                    self.add_combination(&mut state, combo, displacement(i), value(v[i]))?;
                }
                _ => {}
            }
        }
        // Fuel tilt relative to the carrier: the symmetry axis at (ξ2, −ξ1, 1), a rotation
        // (ξ1, ξ2, 0); the fuel's absolute rate in its own axes is (α̇ + ξ̇, ω_s) to first
        // order (the spin ω_s about the tilted axis and the tilt rotation cancel in fuel axes).
        state.fuel_attitude =
            *UnitQuaternion::from_scaled_axis(Vector3::new(xi[0], xi[1], 0.0)).quaternion();
        state.fuel_rate = Vector3::new(
            state.omega.x + xi_rate[0],
            state.omega.y + xi_rate[1],
            self.spin_rate,
        );
        Ok(LinearStart {
            growth_rate: nut.re,
            frequency: nut.im,
            state,
        })
    }

    /// Adds a symmetric/antisymmetric coordinate (η, η̇) to the per-wing coordinates:
    /// η_a += w_a η, η_b += w_b η with the combination's weights (1/√2, ±s_c/√2).
    fn add_combination(
        &self,
        s: &mut LumpedState,
        combo: &Combination,
        eta: f64,
        rate: f64,
    ) -> Result<(), SimError> {
        let find = |wing: usize| {
            self.modes
                .iter()
                .position(|m| m.wing == wing && m.class == combo.class && m.index == combo.index)
                .ok_or_else(|| invalid(&format!("linear mode {}", combo.name), 0.0, "not lumped"))
        };
        for (wing, w) in combo.weights.into_iter().enumerate() {
            let k = find(wing)?;
            s.eta[k] += eta * w;
            s.eta_rate[k] += rate * w;
        }
        Ok(())
    }

    /// Integrates from `start` and fits the nutation over t ≥ `settle`; `progress` is called
    /// with the fraction done (0–1) every few per cent.
    ///
    /// # Errors
    /// [`SimError::InvalidParameter`] for non-positive or inconsistent times;
    /// [`SimError::Diverged`] when the state leaves the finite numbers; as
    /// [`Self::derivative`] and [`fit_nutation`].
    pub fn simulate(
        &self,
        start: &LumpedState,
        opts: &SimulationOptions,
        mut progress: impl FnMut(f64),
    ) -> Result<Simulation, SimError> {
        let h = positive("step", opts.step)?;
        positive("sample_interval", opts.sample_interval)?;
        if !(opts.duration > opts.settle && opts.settle >= 0.0) {
            return Err(invalid(
                "duration",
                opts.duration,
                "must exceed settle >= 0",
            ));
        }
        // The step count sizes the sample buffer: refuse an absurd one before casting.
        let steps = (opts.duration / h).round();
        if steps.is_nan() || steps > MAX_STEPS {
            return Err(invalid(
                "duration",
                opts.duration,
                &format!(
                    "duration/step = {steps:e} RK4 steps exceeds the library's cap {MAX_STEPS:e}"
                ),
            ));
        }
        let steps = steps as usize;
        let stride = ((opts.sample_interval / h).round() as usize).max(1);
        let report = (steps / 50).max(1);
        let mut s = start.clone();
        let mut samples = vec![self.sample(&s, 0.0)?];
        for i in 1..=steps {
            let diverged = SimError::Diverged {
                time: i as f64 * h,
                step: h,
            };
            // A non-finite stage of the step (the derivative's own check) is divergence too.
            s = match self.rk4_step(&s, h) {
                Ok(next) if next.is_finite() => next,
                Ok(_) => return Err(diverged),
                Err(SimError::NonFiniteState) => return Err(diverged),
                Err(e) => return Err(e),
            };
            if i % stride == 0 {
                samples.push(self.sample(&s, i as f64 * h)?);
            }
            if i % report == 0 {
                progress(i as f64 / steps as f64);
            }
        }
        let fit = fit_nutation(&samples, opts.settle)?;
        Ok(Simulation {
            samples,
            fit,
            steps,
        })
    }

    fn sample(&self, s: &LumpedState, time: f64) -> Result<Sample, SimError> {
        Ok(Sample {
            time,
            omega: [s.omega.x, s.omega.y, s.omega.z],
            delta: [s.delta[0], s.delta[1]],
            eta: s.eta.iter().copied().collect(),
            angular_momentum: self.angular_momentum(s)?.norm(),
            energy: self.energy(s)?,
        })
    }
}

/// Fits one damped oscillation to ω1, ω2 of the samples with t ≥ `settle` (uniformly spaced):
/// least squares for s_{n+1} = a1 s_n + a2 s_{n−1} pooled over both components, then
/// e^{2σΔ} = −a2 and cos(ωΔ) = a1/(2 e^{σΔ}).
///
/// # Errors
/// [`SimError::InvalidParameter`] for fewer than 8 samples, non-uniform spacing, or a
/// signal that is not an oscillation at the sampling (−a2 ≤ 0 or |cos ωΔ| ≥ 1).
pub fn fit_nutation(samples: &[Sample], settle: f64) -> Result<NutationFit, SimError> {
    let rates: Vec<(f64, [f64; 2])> = samples
        .iter()
        .map(|s| (s.time, [s.omega[0], s.omega[1]]))
        .collect();
    fit_oscillation(&rates, settle)
}

/// [`fit_nutation`] on any two signals: `(time [s], [x1, x2])` samples, uniformly spaced,
/// those with time ≥ `settle` fitted (the signals' units cancel).
///
/// # Errors
/// As [`fit_nutation`].
pub fn fit_oscillation(samples: &[(f64, [f64; 2])], settle: f64) -> Result<NutationFit, SimError> {
    let used: Vec<&(f64, [f64; 2])> = samples.iter().filter(|s| s.0 >= settle).collect();
    if used.len() < 8 {
        return Err(invalid(
            "fitted samples",
            used.len() as f64,
            "need at least 8",
        ));
    }
    let dt = used[1].0 - used[0].0;
    let uniform = used
        .windows(2)
        .all(|p| ((p[1].0 - p[0].0) - dt).abs() <= 1e-9 * dt);
    if !(dt > 0.0 && uniform) {
        return Err(invalid("sample spacing", dt, "must be uniform and > 0"));
    }
    let (mut g11, mut g12, mut g22, mut r1, mut r2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for c in 0..2 {
        for t in used.windows(3) {
            let (x0, x1, x2) = (t[0].1[c], t[1].1[c], t[2].1[c]);
            g11 += x1 * x1;
            g12 += x1 * x0;
            g22 += x0 * x0;
            r1 += x2 * x1;
            r2 += x2 * x0;
        }
    }
    let det = g11 * g22 - g12 * g12;
    let a1 = (r1 * g22 - r2 * g12) / det;
    let a2 = (g11 * r2 - g12 * r1) / det;
    let decay = -a2;
    let cos = a1 / (2.0 * decay.sqrt());
    if !(decay > 0.0 && cos.abs() < 1.0 && det > 0.0) {
        return Err(invalid(
            "nutation fit",
            a2,
            "the sampled rates are not one damped oscillation (check sampling and settle)",
        ));
    }
    let (mut res, mut sig) = (0.0, 0.0);
    for c in 0..2 {
        for t in used.windows(3) {
            let e = t[2].1[c] - a1 * t[1].1[c] - a2 * t[0].1[c];
            res += e * e;
            sig += t[2].1[c] * t[2].1[c];
        }
    }
    Ok(NutationFit {
        growth_rate: 0.5 * decay.ln() / dt,
        frequency: cos.acos() / dt,
        samples: used.len(),
        residual: (res / sig.max(1e-300)).sqrt(),
    })
}

/// Index of the eigenvalue of `values` nearest to `target` (1-norm of the difference): the
/// nutation eigenvalue of a model found again among all the eigenvalues of its state matrix.
/// `None` for no eigenvalues.
pub(crate) fn nearest_eigenvalue(values: &[C64], target: C64) -> Option<usize> {
    let distance = |l: &C64| (l.re - target.re).abs() + (l.im - target.im).abs();
    values
        .iter()
        .enumerate()
        .min_by(|a, b| distance(a.1).total_cmp(&distance(b.1)))
        .map(|(i, _)| i)
}
