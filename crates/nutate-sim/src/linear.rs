//! The time response of a [`Vehicle`]'s linear equations: the time-domain check of a
//! vehicle's eigen-analysis where the nonlinear lumped model ([`crate::lumped`], built from
//! the paper's description) does not apply.
//!
//! The equations are the vehicle's full second-order system `M q̈ + (G + D) q̇ + (K + H) q = 0`
//! on **every** coordinate (the cyclic ones included, which the eigen-analysis reduces to
//! their rates), integrated by classical RK4 from the real part of the nutation eigenvector
//! of the reduced state matrix; the bus rates (α̇1, α̇2) are then fitted by the two-term linear
//! prediction of [`crate::lumped::fit_oscillation`] and compared with the nutation eigenvalue
//! N of `nutate eigen`. What agreement shows: the eigenvalue that the eigen-solver gives and
//! the nutation-mode identification describe how the equations actually move (a mislabelled
//! mode, a wrong eigenpair or a reduction that dropped a force would show as a different
//! decay or frequency); what it cannot show: errors of the linearization itself, for which
//! only a nonlinear model is a second method.
//!
//! RK4 propagates a mode e^{λt} by R(λh) per step, R(z) = 1 + z + z²/2 + z³/6 + z⁴/24, i.e.
//! as the mode ln R(λh)/h = λ − λ⁵h⁴/120 + λ⁶h⁵/144 + …: for a lightly damped mode
//! (|Re λ| ≪ |Im λ|) the decay-rate error is dominated by the second term, ≈ −|λ|⁶h⁵/144.
//! [`LinearSimulation::rk4_eigenvalue`] is that exact discrete image of N, which a fit of a
//! single pure mode must reproduce to rounding — the sharp form of the check.
//!
//! ```
//! use nutate_sim::linear::simulate_vehicle;
//! use nutate_sim::lumped::SimulationOptions;
//! use nutate_spacecraft::vehicle::{Bus, Vehicle};
//! // A torque-free spinner about its major axis (I3 = 140 > 100 kg m²): nutation neutral.
//! let v = Vehicle {
//!     bus: Bus { mass: 400.0, inertia: [[100.0, 0.0, 0.0], [0.0, 100.0, 0.0], [0.0, 0.0, 140.0]], spin_rate: 3.0, ..Bus::default() },
//!     ..Vehicle::default()
//! };
//! let opts = SimulationOptions { step: 0.01, duration: 40.0, settle: 0.0, sample_interval: 0.5 };
//! let run = simulate_vehicle(&v, 1e-4, &opts, &Default::default(), |_| {})?;
//! // Body-frame nutation (I3/I_t − 1) Ω = 1.2 rad/s.
//! assert!((run.fit.frequency - 1.2).abs() < 1e-6);
//! # Ok::<(), nutate_sim::SimError>(())
//! ```

use crate::error::{SimError, invalid, positive};
use crate::lumped::{
    MAX_STEPS, NutationFit, SimulationOptions, fit_oscillation, nearest_eigenvalue,
};
use nalgebra::{DMatrix, DVector};
use nutate_spacecraft::Vehicle;
use nutate_spacecraft::vehicle::cyclic_coordinates;
use nutate_stability::eigen::eigenpairs;
use nutate_stability::{C64, StabilityError, VehicleOptions, analyze_vehicle};
use serde::Serialize;

/// Largest |λ| h accepted for the RK4 step: inside RK4's stability region in every
/// direction of the left half-plane (it reaches 2.79 on the negative real axis and 2.83 on
/// the imaginary one), so that rounding noise in fast modes cannot grow.
pub const RK4_STABLE_STEP: f64 = 2.5;

/// One recorded sample of the linear time history.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearSample {
    /// Time (s).
    pub time: f64,
    /// The coordinates q (rad, m; in the order of [`LinearSimulation::coordinates`]).
    pub q: Vec<f64>,
    /// Their rates q̇ (rad/s, m/s).
    pub q_dot: Vec<f64>,
}

/// A linear time response and its fit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearSimulation {
    /// Re N of the eigen-analysis (1/s).
    pub growth_rate: f64,
    /// Im N of the eigen-analysis (rad/s, > 0).
    pub frequency: f64,
    /// The nutation eigenvalue as RK4 with the step propagates it, ln R(N h)/h
    /// (re 1/s, im rad/s > 0): what the fit must find.
    pub rk4_eigenvalue: (f64, f64),
    /// The fit of (α̇1, α̇2) over t ≥ settle.
    pub fit: NutationFit,
    /// The coordinates' names.
    pub coordinates: Vec<String>,
    /// Samples every `sample_interval` (rounded to whole steps) from t = 0.
    pub samples: Vec<LinearSample>,
    /// RK4 steps taken.
    pub steps: usize,
    /// Largest |λ| of the state matrix (1/s): the step must stay below
    /// [`RK4_STABLE_STEP`]/|λ|.
    pub fastest_rate: f64,
}

/// The second-order system as first-order rates: q̈ = −B q̇ − C q with B = M⁻¹(G + D),
/// C = M⁻¹(K + H).
struct Equations {
    b: DMatrix<f64>,
    c: DMatrix<f64>,
}

impl Equations {
    fn rates(&self, q: &DVector<f64>, v: &DVector<f64>) -> (DVector<f64>, DVector<f64>) {
        (v.clone(), -(&self.b * v) - &self.c * q)
    }

    fn rk4(&self, q: &DVector<f64>, v: &DVector<f64>, h: f64) -> (DVector<f64>, DVector<f64>) {
        let (k1q, k1v) = self.rates(q, v);
        let (k2q, k2v) = self.rates(&(q + &k1q * (h / 2.0)), &(v + &k1v * (h / 2.0)));
        let (k3q, k3v) = self.rates(&(q + &k2q * (h / 2.0)), &(v + &k2v * (h / 2.0)));
        let (k4q, k4v) = self.rates(&(q + &k3q * h), &(v + &k3v * h));
        (
            q + (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0),
            v + (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0),
        )
    }
}

/// Integrates the linear equations of `v` from the real part of its nutation eigenvector,
/// scaled to |(α̇1, α̇2)| = `amplitude` (rad/s; the phase making α̇1 real and positive), and
/// fits the nutation (see the module documentation). `progress` gets the fraction done.
///
/// # Errors
/// The vehicle's assembly or eigen-analysis failures; [`SimError::InvalidParameter`] for a
/// non-positive amplitude, step or sample interval, a duration not above `settle ≥ 0`, a
/// step beyond RK4's stability limit for the fastest mode, too many steps, or no α1, α2
/// coordinates; [`SimError::Diverged`]; the fit's errors.
pub fn simulate_vehicle(
    v: &Vehicle,
    amplitude: f64,
    opts: &SimulationOptions,
    vopts: &VehicleOptions,
    mut progress: impl FnMut(f64),
) -> Result<LinearSimulation, SimError> {
    positive("amplitude", amplitude)?;
    let h = positive("step", opts.step)?;
    positive("sample_interval", opts.sample_interval)?;
    if !(opts.duration.is_finite() && opts.duration > opts.settle && opts.settle >= 0.0) {
        return Err(invalid(
            "duration",
            opts.duration,
            "must be finite and exceed settle >= 0",
        ));
    }
    let steps = (opts.duration / h).round();
    if steps > MAX_STEPS {
        return Err(invalid(
            "duration",
            opts.duration,
            &format!("duration/step = {steps:e} RK4 steps exceeds the library's cap {MAX_STEPS:e}"),
        ));
    }
    let steps = steps as usize;
    let nut = analyze_vehicle(v, vopts)?.nutation().clone();
    let lin = v.linearize()?;
    let model = &lin.model;
    let cyclic = cyclic_coordinates(model);
    let names: Vec<String> = model.coordinates.iter().map(|c| c.name.clone()).collect();
    let sys = model
        .state_space(|c| names.iter().zip(&cyclic).any(|(n, y)| *y && *n == c.name))
        .map_err(StabilityError::from)?;
    let pairs = eigenpairs(&sys.a, vopts.solver, vopts.residual_tolerance)?;
    let fastest_rate = pairs.values.iter().map(|l| l.norm()).fold(0.0, f64::max);
    if fastest_rate * h > RK4_STABLE_STEP {
        return Err(invalid(
            "step",
            h,
            &format!(
                "RK4 on the linear model needs step <= {RK4_STABLE_STEP}/|λ|max = {:.3e} s \
                 (fastest mode |λ| = {fastest_rate:.3e} 1/s)",
                RK4_STABLE_STEP / fastest_rate
            ),
        ));
    }
    let best = nearest_eigenvalue(&pairs.values, C64::new(nut.re, nut.im))
        .ok_or(StabilityError::NoNutationMode)?;
    let x = &pairs.vectors[best];
    let n = sys.dof;
    let index = |name: &str| {
        names
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| invalid(&format!("linear coordinate {name}"), 0.0, "missing"))
    };
    let (i1, i2) = (index("alpha1")?, index("alpha2")?);
    let (w1, w2) = (x[i1], x[i2]);
    let rate_norm = (w1.norm_sqr() + w2.norm_sqr()).sqrt();
    if !(rate_norm > 0.0 && rate_norm.is_finite()) {
        return Err(StabilityError::NoNutationMode.into());
    }
    let phase = if w1.norm() > 0.0 {
        w1.conj() / w1.norm()
    } else {
        C64::new(1.0, 0.0)
    };
    let value = |z: C64| (z * phase).re * amplitude / rate_norm;
    let mut vel = DVector::from_fn(n, |i, _| value(x[i]));
    let mut q = DVector::zeros(n);
    for (p, &j) in sys.retained.iter().enumerate() {
        q[j] = value(x[n + p]);
    }
    let chol = model.mass.clone().cholesky().ok_or_else(|| {
        invalid(
            "mass matrix",
            model.mass[(0, 0)],
            "must be positive definite",
        )
    })?;
    let eq = Equations {
        b: chol.solve(&(&model.gyroscopic + &model.damping)),
        c: chol.solve(&(&model.stiffness + &model.circulatory)),
    };
    let stride = ((opts.sample_interval / h).round() as usize).max(1);
    let report = (steps / 50).max(1);
    let sample = |time: f64, q: &DVector<f64>, v: &DVector<f64>| LinearSample {
        time,
        q: q.iter().copied().collect(),
        q_dot: v.iter().copied().collect(),
    };
    let mut samples = vec![sample(0.0, &q, &vel)];
    for i in 1..=steps {
        (q, vel) = eq.rk4(&q, &vel, h);
        if !(q.iter().chain(vel.iter()).all(|z| z.is_finite())) {
            return Err(SimError::Diverged {
                time: i as f64 * h,
                step: h,
            });
        }
        if i % stride == 0 {
            samples.push(sample(i as f64 * h, &q, &vel));
        }
        if i % report == 0 {
            progress(i as f64 / steps as f64);
        }
    }
    let rates: Vec<(f64, [f64; 2])> = samples
        .iter()
        .map(|s| (s.time, [s.q_dot[i1], s.q_dot[i2]]))
        .collect();
    let fit = fit_oscillation(&rates, opts.settle)?;
    let rk4 = rk4_image(C64::new(nut.re, nut.im.abs()), h);
    Ok(LinearSimulation {
        growth_rate: nut.re,
        frequency: nut.im.abs(),
        rk4_eigenvalue: (rk4.re, rk4.im),
        fit,
        coordinates: names,
        samples,
        steps,
        fastest_rate,
    })
}

/// ln R(λh)/h: the mode λ (1/s) as classical RK4 with step h (s) propagates it, R the
/// method's stability polynomial 1 + z + z²/2 + z³/6 + z⁴/24.
#[must_use]
pub fn rk4_image(lambda: C64, h: f64) -> C64 {
    let z = lambda * h;
    let r = C64::new(1.0, 0.0) + z * (C64::new(1.0, 0.0) + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
    r.ln() / h
}
