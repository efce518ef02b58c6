//! Data for the figures of the orbit-determination chapter, computed for any configuration
//! (the `reproduce` command plots them for [`OdConfig::default`]).
//!
//! * [`position_error_series`] — target position error against time with the formal 3σ
//!   bound, for the EKF (filtered), the RTS smoother and the batch fit (mapped by Φ P₀ Φᵀ).
//! * [`residual_series`] — EKF innovations and batch post-fit residuals against time.
//! * [`observability_spectra`] — equilibrated singular values for target-only, joint with a
//!   point-mass field (rank 9) and joint with J2 (rank 11).
//! * [`nees_monte_carlo`] — normalised estimation error squared of the batch fit over
//!   independent noise and initial-guess draws, with its two-sided χ² bounds.

use crate::OdConfig;
use crate::config::{EstimatorKind, GaugeKind, SolveFor};
use crate::estimate::ekf::FilterRun;
use crate::estimate::{Problem, dimension, rotation_generators, whitened_jacobian};
use crate::force::ForceModel;
use crate::observability::analyse;
use crate::simulate::{Scenario, Simulation};
use crate::solve::{Outcome, estimate};
use crate::{OrbitError, State6};
use serde::{Deserialize, Serialize};

/// Position error of the target against time (m), with formal 3σ bounds (m).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ErrorSeries {
    /// Time, s (the filter steps: epoch, then every observation).
    pub t: Vec<f64>,
    /// |r̂ − r| of the EKF (filtered), m.
    pub filter_error: Vec<f64>,
    /// 3 √(trace P_rr) of the EKF, m.
    pub filter_3sigma: Vec<f64>,
    /// |r̂ − r| of the RTS smoother, m.
    pub smoother_error: Vec<f64>,
    /// 3 √(trace P_rr) of the smoother, m.
    pub smoother_3sigma: Vec<f64>,
    /// |r̂ − r| of the batch fit propagated to t, m.
    pub batch_error: Vec<f64>,
    /// 3 √(trace Φ P₀ Φᵀ)_rr of the batch fit, m.
    pub batch_3sigma: Vec<f64>,
}

/// Residuals against time, m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResidualSeries {
    /// Time, s.
    pub t: Vec<f64>,
    /// EKF innovations (pre-fit), m.
    pub ekf_innovation: Vec<f64>,
    /// EKF innovation 1σ √(H P⁻ Hᵀ + σ²), m.
    pub ekf_innovation_sigma: Vec<f64>,
    /// Batch post-fit residuals, m.
    pub batch_postfit: Vec<f64>,
    /// Measurement σ, m.
    pub sigma: Vec<f64>,
}

/// One singular-value spectrum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Spectrum {
    /// Case name.
    pub case: String,
    /// Singular values of the whitened, equilibrated Jacobian, descending.
    pub singular_values: Vec<f64>,
    /// Numerical rank.
    pub rank: usize,
    /// Principal cosines between the weakest directions and the rotation generators.
    pub rotation_cosines: Vec<f64>,
    /// Verdict.
    pub verdict: String,
}

/// Monte Carlo consistency of the batch fit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NeesReport {
    /// NEES eᵀ P⁻¹ e of each run (6 degrees of freedom each).
    pub nees: Vec<f64>,
    /// Sum over runs, χ² with 6 × runs degrees of freedom when consistent.
    pub total: f64,
    /// Degrees of freedom of `total`.
    pub dof: usize,
    /// Two-sided 99% bounds of χ²(dof) (Wilson–Hilferty).
    pub bounds: (f64, f64),
    /// Whether `total` lies within `bounds`.
    pub consistent: bool,
}

/// The configured scenario, its simulated data, and the target-only EKF and batch fits from
/// the configured initial guess.
struct TargetFits {
    sc: Scenario,
    sim: Simulation,
    ekf: Outcome,
    bat: Outcome,
}

fn target_fits(cfg: &OdConfig) -> Result<TargetFits, OrbitError> {
    let sc = Scenario::new(cfg)?;
    let sim = sc.simulate(cfg.measurements.seed)?;
    let guess = sc.initial_guess(6, cfg.estimator.guess_seed);
    let fit = |kind| estimate(&sc, &sim.observations, kind, SolveFor::Target, &guess);
    let ekf = fit(EstimatorKind::Ekf)?;
    let bat = fit(EstimatorKind::Batch)?;
    Ok(TargetFits { sc, sim, ekf, bat })
}

/// The filter run of an EKF outcome.
fn filter_run(ekf: &Outcome) -> Result<&FilterRun, OrbitError> {
    ekf.filter.as_ref().ok_or_else(|| OrbitError::Unsupported {
        reason: "no filter run".into(),
    })
}

/// Target position error against time for the configured scenario (target-only estimation).
///
/// # Errors
/// Simulation and estimation errors.
pub fn position_error_series(cfg: &OdConfig) -> Result<ErrorSeries, OrbitError> {
    let TargetFits { sc, ekf, bat, .. } = target_fits(cfg)?;
    let run = filter_run(&ekf)?;
    let sm = ekf
        .smoothed
        .as_ref()
        .ok_or_else(|| OrbitError::Unsupported {
            reason: "no smoother run".into(),
        })?;
    let t: Vec<f64> = run.steps.iter().map(|s| s.t).collect();
    // Truth at every step time (step 0 is the epoch).
    let truth = sc.truth.ephemeris(&sc.target0, 0.0, &t)?;
    let b0 = State6::from_column_slice(bat.state.as_slice());
    let bat_traj = sc.estimation.ephemeris_stm(&b0, 0.0, &t)?;
    let p0 = &bat.covariance;
    let err = |x: &[f64], k: usize| {
        ((x[0] - truth[k][0]).powi(2) + (x[1] - truth[k][1]).powi(2) + (x[2] - truth[k][2]).powi(2))
            .sqrt()
    };
    let tr3 =
        |p: &nalgebra::DMatrix<f64>| 3.0 * (p[(0, 0)] + p[(1, 1)] + p[(2, 2)]).max(0.0).sqrt();
    let mut out = ErrorSeries {
        t: t.clone(),
        filter_error: Vec::new(),
        filter_3sigma: Vec::new(),
        smoother_error: Vec::new(),
        smoother_3sigma: Vec::new(),
        batch_error: Vec::new(),
        batch_3sigma: Vec::new(),
    };
    for k in 0..t.len() {
        out.filter_error.push(err(run.steps[k].x.as_slice(), k));
        out.filter_3sigma.push(tr3(&run.steps[k].p));
        out.smoother_error.push(err(sm[k].x.as_slice(), k));
        out.smoother_3sigma.push(tr3(&sm[k].p));
        let (xb, phi) = &bat_traj[k];
        out.batch_error.push(err(xb.as_slice(), k));
        let phi = nalgebra::DMatrix::from_column_slice(6, 6, phi.as_slice());
        out.batch_3sigma.push(tr3(&(&phi * p0 * phi.transpose())));
    }
    Ok(out)
}

/// Residuals of the configured scenario (target-only).
///
/// # Errors
/// Simulation and estimation errors.
pub fn residual_series(cfg: &OdConfig) -> Result<ResidualSeries, OrbitError> {
    let TargetFits { sim, ekf, bat, .. } = target_fits(cfg)?;
    let run = filter_run(&ekf)?;
    Ok(ResidualSeries {
        t: sim.observations.iter().map(|o| o.t).collect(),
        ekf_innovation: run.steps[1..].iter().map(|s| s.innovation).collect(),
        ekf_innovation_sigma: run.steps[1..].iter().map(|s| s.innovation_sigma).collect(),
        batch_postfit: bat.residuals.iter().map(|r| r.residual).collect(),
        sigma: sim.observations.iter().map(|o| o.sigma).collect(),
    })
}

/// Singular-value spectra at the truth (data only) for: target alone, joint with a
/// point-mass field, joint with the configured field.
///
/// # Errors
/// Simulation errors.
pub fn observability_spectra(cfg: &OdConfig) -> Result<Vec<Spectrum>, OrbitError> {
    let mut point = cfg.clone();
    point.truth_force = ForceModel {
        j2: 0.0,
        j3: 0.0,
        j4: 0.0,
        ..cfg.truth_force
    };
    point.estimation_force = ForceModel {
        j2: 0.0,
        j3: 0.0,
        j4: 0.0,
        ..cfg.estimation_force
    };
    let cases = [
        ("target only (tracker known)", cfg.clone(), SolveFor::Target),
        ("both satellites, point-mass gravity", point, SolveFor::Both),
        (
            "both satellites, zonal gravity (configured)",
            cfg.clone(),
            SolveFor::Both,
        ),
    ];
    let mut out = Vec::new();
    for (name, c, sf) in cases {
        let sc = Scenario::new(&c)?;
        let sim = sc.simulate(c.measurements.seed)?;
        let problem = Problem::new(&sc.model, sc.estimation, &sim.observations, sf, sc.tracker0)?;
        let x = sc.truth_vector(dimension(sf));
        let lin = problem.linearize(&x)?;
        let jw = whitened_jacobian(&lin, &lin.visible);
        let rep = analyse(
            &jw,
            &rotation_generators(&x),
            None,
            c.estimator.rank_tolerance,
            c.estimator.weak_tolerance,
        );
        out.push(Spectrum {
            case: name.to_string(),
            singular_values: rep.singular_values,
            rank: rep.rank,
            rotation_cosines: rep.rotation_cosines,
            verdict: rep.verdict,
        });
    }
    Ok(out)
}

/// Upper-tail standard normal quantiles used for the 99% two-sided bounds.
const Z_995: f64 = 2.575_829_303_548_901;

/// Wilson–Hilferty approximation of the χ²(k) quantile at standard-normal deviate z
/// (relative error < 1e-3 for k ≥ 10).
#[must_use]
pub fn chi2_quantile(k: f64, z: f64) -> f64 {
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + z * a.sqrt()).powi(3)
}

/// Monte Carlo NEES of the target-only batch fit: `runs` independent noise and initial-guess
/// draws over an arc of `duration` s.
///
/// # Errors
/// Simulation and estimation errors.
pub fn nees_monte_carlo(
    cfg: &OdConfig,
    runs: usize,
    duration: f64,
) -> Result<NeesReport, OrbitError> {
    let mut c = cfg.clone();
    c.measurements.duration = duration;
    c.estimator.gauge = GaugeKind::APriori;
    let sc = Scenario::new(&c)?;
    let truth = sc.truth_vector(6);
    let mut nees = Vec::with_capacity(runs);
    for r in 0..runs {
        let seed = c.measurements.seed.wrapping_add(1000 + r as u64);
        let sim = sc.simulate(seed)?;
        let guess = sc.initial_guess(6, c.estimator.guess_seed.wrapping_add(2000 + r as u64));
        let out = estimate(
            &sc,
            &sim.observations,
            EstimatorKind::Batch,
            SolveFor::Target,
            &guess,
        )?;
        let e = &out.state - &truth;
        let pinv =
            out.covariance
                .clone()
                .cholesky()
                .ok_or_else(|| OrbitError::NotPositiveDefinite {
                    what: "batch covariance".into(),
                })?;
        nees.push(e.dot(&pinv.solve(&e)));
    }
    let dof = 6 * runs;
    let total: f64 = nees.iter().sum();
    let k = dof as f64;
    let bounds = (chi2_quantile(k, -Z_995), chi2_quantile(k, Z_995));
    Ok(NeesReport {
        consistent: total >= bounds.0 && total <= bounds.1,
        nees,
        total,
        dof,
        bounds,
    })
}
