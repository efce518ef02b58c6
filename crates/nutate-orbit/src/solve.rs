//! One-call orbit determination for a configured scenario: build the problem, run the chosen
//! estimator (EKF + RTS smoother, or batch), and assemble a serialisable report.

use crate::config::{EstimatorKind, GaugeKind, SolveFor, state_index};
use crate::elements::ClassicalElements;
use crate::estimate::batch::{self, BatchOptions, to_rows};
use crate::estimate::ekf::{self, EkfOptions, FilterRun};
use crate::estimate::smoother::{self, SmoothedStep};
use crate::estimate::{Problem, Residual, ResidualStats, dimension};
use crate::measurement::Observation;
use crate::observability::{ObservabilityReport, best_rotation};
use crate::simulate::Scenario;
use crate::{OrbitError, State6};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Estimate of one satellite at the epoch t = 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SatelliteEstimate {
    /// "tracker" or "target".
    pub name: String,
    /// Epoch state [x, y, z, vx, vy, vz], m and m/s.
    pub state: [f64; 6],
    /// Formal 1σ of each component, m and m/s.
    pub sigma: [f64; 6],
    /// The paper's elements (a in m, angles in rad, T in s).
    pub elements: ClassicalElements,
    /// Semi-major axis in Earth radii (the paper's unit).
    pub semi_major_axis_er: f64,
    /// Estimate minus the configured truth orbit, per component (m, m/s).
    pub error_vs_config_truth: [f64; 6],
    /// Position error magnitude vs the configured truth, m.
    pub position_error: f64,
}

/// The report of one estimation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EstimateReport {
    /// "ekf" or "batch".
    pub estimator: EstimatorKind,
    /// "target" or "both".
    pub solve_for: SolveFor,
    /// Gauge in force.
    pub gauge: GaugeKind,
    /// Epoch states (EKF: RTS-smoothed to the epoch; batch: the fit).
    pub satellites: Vec<SatelliteEstimate>,
    /// Formal covariance of the epoch state (rows), m², m²/s, m²/s².
    pub covariance: Vec<Vec<f64>>,
    /// Residual statistics (EKF: innovations; batch: post-fit).
    pub residuals: ResidualStats,
    /// Observability of the data.
    pub observability: ObservabilityReport,
    /// Gauss–Newton iterations (batch) or filter passes (EKF).
    pub iterations: usize,
    /// EKF only: mean normalised innovation squared (≈ 1 when consistent).
    pub mean_nis: Option<f64>,
    /// EKF only: χ² decrease one Gauss–Newton step would still achieve from the filter's
    /// estimate (≈ 0 for a consistent single pass; warned above [`GAP_WARNING`]).
    pub optimality_gap: Option<f64>,
    /// EKF only: filtered state at the last observation time, and that time (s).
    pub final_state: Option<(f64, Vec<f64>)>,
    /// Joint fits: the best common rotation (rad, about x, y, z) between estimate and
    /// configured truth, and the position errors (m) that remain after removing it.
    pub common_rotation: Option<([f64; 3], Vec<f64>)>,
    /// Plain-language warnings (empty when none).
    pub warnings: Vec<String>,
}

/// χ² gap above which the EKF is warned as not at its own least-squares optimum: a
/// χ²(12) variable exceeds 25 with probability 1.5%, the linearized-optimal filter gives ≈ 0.
pub const GAP_WARNING: f64 = 25.0;

/// Everything an estimation produced (the report plus the raw runs for plotting).
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The report.
    pub report: EstimateReport,
    /// Epoch state estimate.
    pub state: DVector<f64>,
    /// Its covariance.
    pub covariance: DMatrix<f64>,
    /// Residuals.
    pub residuals: Vec<Residual>,
    /// EKF run (last pass), if the EKF was used.
    pub filter: Option<FilterRun>,
    /// Smoothed steps, if the EKF was used.
    pub smoothed: Option<Vec<SmoothedStep>>,
}

fn fixed_indices(sc: &Scenario, solve_for: SolveFor) -> Result<Vec<usize>, OrbitError> {
    let mut out = Vec::new();
    for name in &sc.config.estimator.fixed {
        let i = state_index(name)?;
        let i = match solve_for {
            SolveFor::Both => i,
            SolveFor::Target if i >= 6 => i - 6,
            SolveFor::Target => {
                return Err(OrbitError::invalid(
                    &format!("fixed[{name}]"),
                    i as f64,
                    "the tracker is not estimated with solve_for = target",
                ));
            }
        };
        out.push(i);
    }
    Ok(out)
}

/// Batch options from the configuration, with the prior centred on `guess`.
#[must_use]
pub fn batch_options(sc: &Scenario, guess: &DVector<f64>, fixed: Vec<usize>) -> BatchOptions {
    let e = &sc.config.estimator;
    BatchOptions {
        gauge: e.gauge,
        prior: Some((guess.clone(), sc.prior_covariance(guess.len()))),
        fixed,
        edit_sigma: e.edit_sigma,
        max_iterations: e.max_iterations,
        convergence: e.convergence,
        rank_tolerance: e.rank_tolerance,
        weak_tolerance: e.weak_tolerance,
    }
}

/// EKF options from the configuration.
#[must_use]
pub fn ekf_options(sc: &Scenario, fixed: Vec<usize>) -> EkfOptions {
    let e = &sc.config.estimator;
    EkfOptions {
        gauge: e.gauge,
        fixed,
        process_noise: e.process_noise,
        edit_sigma: e.edit_sigma,
        rank_tolerance: e.rank_tolerance,
        weak_tolerance: e.weak_tolerance,
    }
}

/// Runs the configured estimator on `observations`, starting from `guess` (the estimated
/// epoch vector; [`Scenario::initial_guess`] gives the simulated one).
///
/// # Errors
/// Every estimator error, notably [`OrbitError::RankDeficient`] for a joint fit with
/// `gauge = "none"`.
pub fn estimate(
    sc: &Scenario,
    observations: &[Observation],
    kind: EstimatorKind,
    solve_for: SolveFor,
    guess: &DVector<f64>,
) -> Result<Outcome, OrbitError> {
    let dim = dimension(solve_for);
    let fixed = fixed_indices(sc, solve_for)?;
    let problem = Problem::new(
        &sc.model,
        sc.estimation,
        observations,
        solve_for,
        sc.tracker0,
    )?;
    let mut gap = None;
    let (state, cov, residuals, stats, obs_rep, iterations, nis, final_state, filter, smoothed) =
        match kind {
            EstimatorKind::Batch => {
                let sol = batch::fit(&problem, guess, &batch_options(sc, guess, fixed))?;
                (
                    sol.state_vector(),
                    sol.covariance_matrix(),
                    sol.residuals.clone(),
                    sol.stats,
                    sol.observability,
                    sol.iterations,
                    None,
                    None,
                    None,
                    None,
                )
            }
            EstimatorKind::Ekf => {
                let opts = ekf_options(sc, fixed);
                let p0 = sc.prior_covariance(dim);
                let passes = sc.config.estimator.ekf_passes.max(1);
                let mut start = guess.clone();
                let mut last = None;
                for _ in 0..passes {
                    let run = ekf::run(&problem, &start, &p0, &opts)?;
                    let sm = smoother::smooth(&problem, &run)?;
                    start = sm[0].x.clone();
                    last = Some((run, sm));
                }
                let (run, sm) = last.ok_or_else(|| OrbitError::Unsupported {
                    reason: "no EKF pass".into(),
                })?;
                gap = run.optimality_gap;
                let lastp = run
                    .steps
                    .last()
                    .map(|s| (s.t, s.x.iter().copied().collect::<Vec<f64>>()));
                (
                    sm[0].x.clone(),
                    sm[0].p.clone(),
                    run.residuals.clone(),
                    run.stats,
                    run.observability.clone(),
                    passes,
                    Some(run.mean_nis),
                    lastp,
                    Some(run),
                    Some(sm),
                )
            }
        };
    let truth = sc.truth_vector(dim);
    let names: Vec<&str> = match solve_for {
        SolveFor::Target => vec!["target"],
        SolveFor::Both => vec!["tracker", "target"],
    };
    let mu = sc.config.estimation_force.mu;
    let mut satellites = Vec::new();
    for (b, name) in names.iter().enumerate() {
        let x = State6::from_column_slice(&state.as_slice()[6 * b..6 * b + 6]);
        let t = State6::from_column_slice(&truth.as_slice()[6 * b..6 * b + 6]);
        let elements = ClassicalElements::from_state(&x, mu, 0.0)?;
        let err = x - t;
        satellites.push(SatelliteEstimate {
            name: (*name).to_string(),
            state: std::array::from_fn(|i| x[i]),
            sigma: std::array::from_fn(|i| cov[(6 * b + i, 6 * b + i)].max(0.0).sqrt()),
            semi_major_axis_er: elements.semi_major_axis_er(),
            elements,
            error_vs_config_truth: std::array::from_fn(|i| err[i]),
            position_error: err.fixed_rows::<3>(0).norm(),
        });
    }
    let common_rotation = (solve_for == SolveFor::Both).then(|| {
        let w = best_rotation(&state, &truth);
        let rot = nalgebra::Rotation3::new(w);
        let errs = (0..2)
            .map(|b| {
                let r = nalgebra::Vector3::new(state[6 * b], state[6 * b + 1], state[6 * b + 2]);
                let rt = nalgebra::Vector3::new(truth[6 * b], truth[6 * b + 1], truth[6 * b + 2]);
                (rot * r - rt).norm()
            })
            .collect();
        ([w.x, w.y, w.z], errs)
    });
    let mut warnings = Vec::new();
    if obs_rep.flagged {
        warnings.push(obs_rep.verdict.clone());
    }
    if let Some(gap) = gap.filter(|g| *g > GAP_WARNING) {
        warnings.push(format!(
            "the EKF estimate is not at the least-squares optimum of its own data: one \
             Gauss-Newton step would still lower chi-square by {gap:.1} (linearization about a \
             poor nominal); its covariance is overconfident — use ekf_passes > 1 or the batch"
        ));
    }
    if let Some(n) = nis.filter(|n| !(0.5..=2.0).contains(n)) {
        warnings.push(format!(
            "mean NIS {n:.2} is far from 1: the filter is inconsistent"
        ));
    }
    if !(0.8..=1.25).contains(&stats.weighted_rms) && kind == EstimatorKind::Batch {
        warnings.push(format!(
            "weighted RMS {:.3} differs from 1: noise or force model mismatch",
            stats.weighted_rms
        ));
    }
    let report = EstimateReport {
        estimator: kind,
        solve_for,
        gauge: sc.config.estimator.gauge,
        satellites,
        covariance: to_rows(&cov),
        residuals: stats,
        observability: obs_rep,
        iterations,
        mean_nis: nis,
        optimality_gap: gap,
        final_state,
        common_rotation,
        warnings,
    };
    Ok(Outcome {
        report,
        state,
        covariance: cov,
        residuals,
        filter,
        smoothed,
    })
}
