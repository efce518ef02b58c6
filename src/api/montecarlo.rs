//! `nutate montecarlo` as functions: a run, a chunk of one (for clusters), the summary of
//! merged chunks, and the histogram figures.

use crate::config::NutateConfig;
use nutate_montecarlo::{
    MonteCarloConfig, MonteCarloError, Outcome, Plan, Progress, SamplePlan, Samples, Summary,
    VehiclePlan, merge, summarize,
};
use nutate_reproduce::model::{Axis, Plot, Series, Style};
use nutate_stability::VehicleOptions;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// A run: the nominal design's outcome, the statistics and every sample.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloOutput {
    /// The configured design, nothing drawn (same assembly and solver as the samples).
    pub nominal: Outcome,
    /// The statistics.
    pub summary: Summary,
    /// Every sample.
    pub samples: Samples,
}

/// The `[montecarlo]` section with `samples` and `seed` overridden where given.
#[must_use]
pub fn settings(cfg: &NutateConfig, samples: Option<usize>, seed: Option<u64>) -> MonteCarloConfig {
    let mut mc = cfg.montecarlo.clone();
    if let Some(n) = samples {
        mc.samples = n;
    }
    if let Some(s) = seed {
        mc.seed = s;
    }
    mc
}

/// The plan of a run on the configured spacecraft: the `[vehicle]` when the configuration has
/// one (keys `vehicle.…`, analysed with the configuration's ε and residual tolerance), the
/// paper's satellite otherwise (keys `satellite.…`, `array.…`).
///
/// # Errors
/// As [`Plan::new`] and [`VehiclePlan::new`].
pub fn plan(
    cfg: &NutateConfig,
    mc: &MonteCarloConfig,
) -> Result<Box<dyn SamplePlan>, MonteCarloError> {
    Ok(match &cfg.vehicle {
        Some(v) => {
            let a = &cfg.satellite.analysis;
            let options = VehicleOptions {
                epsilon: a.epsilon,
                residual_tolerance: a.residual_tolerance,
                ..VehicleOptions::default()
            };
            Box::new(VehiclePlan::new(v, mc, options)?)
        }
        None => Box::new(Plan::new(&cfg.spacecraft(), mc)?),
    })
}

/// Runs `samples` samples (default `montecarlo.samples`) from index 0 with `seed` (default
/// `montecarlo.seed`) on the configured spacecraft ([`plan`]).
///
/// # Errors
/// As [`plan`] and [`SamplePlan::run`].
pub fn run(
    cfg: &NutateConfig,
    samples: Option<usize>,
    seed: Option<u64>,
    progress: Progress<'_>,
) -> Result<MonteCarloOutput, MonteCarloError> {
    let mc = settings(cfg, samples, seed);
    let plan = plan(cfg, &mc)?;
    let nominal = plan.nominal()?;
    let samples = plan.run(0, mc.samples, progress)?;
    Ok(MonteCarloOutput {
        nominal,
        summary: summarize(&samples, mc.confidence, mc.bins),
        samples,
    })
}

/// Samples `start .. start + count` of the run with `seed` (default `montecarlo.seed`): the
/// same values and outcomes as those samples of a whole run.
///
/// # Errors
/// As [`plan`] and [`SamplePlan::run`].
pub fn chunk(
    cfg: &NutateConfig,
    start: u64,
    count: usize,
    seed: Option<u64>,
    progress: Progress<'_>,
) -> Result<Samples, MonteCarloError> {
    let mc = settings(cfg, None, seed);
    plan(cfg, &mc)?.run(start, count, progress)
}

/// The statistics of merged chunks, with the configuration's confidence level and bins.
///
/// # Errors
/// [`MonteCarloError::Merge`] for chunks of different runs.
pub fn summarize_chunks(
    cfg: &NutateConfig,
    parts: Vec<Samples>,
) -> Result<Summary, MonteCarloError> {
    let all = merge(parts)?;
    Ok(summarize(
        &all,
        cfg.montecarlo.confidence,
        cfg.montecarlo.bins,
    ))
}

/// A histogram's outline as a staircase (x, y) through every bin top, closed to zero.
fn staircase(h: &nutate_montecarlo::stats::Histogram) -> (Vec<f64>, Vec<f64>) {
    let (mut x, mut y) = (Vec::new(), Vec::new());
    if h.counts.is_empty() {
        return (x, y);
    }
    x.push(h.edges[0]);
    y.push(0.0);
    for (i, &c) in h.counts.iter().enumerate() {
        x.extend([h.edges[i], h.edges[i + 1]]);
        y.extend([c as f64, c as f64]);
    }
    x.push(h.edges[h.counts.len()]);
    y.push(0.0);
    (x, y)
}

/// The two figures of a run: the nutation decay-time histogram and the margin (max Re λ)
/// histogram with the instability threshold ε.
#[must_use]
pub fn figures(summary: &Summary, epsilon: f64) -> Vec<Plot> {
    let p = summary.probability_unstable.unwrap_or(f64::NAN);
    let ci = &summary.clopper_pearson;
    let tag = format!(
        "{} samples, seed {}: P(unstable) = {p:.4} [{:.4}, {:.4}] ({:.0} % Clopper–Pearson)",
        summary.samples,
        summary.seed,
        ci.lower,
        ci.upper,
        100.0 * summary.confidence
    );
    let (dx, dy) = staircase(&summary.decay_time.histogram);
    let (gx, gy) = staircase(&summary.max_growth_rate.histogram);
    let top = gy.iter().copied().fold(0.0, f64::max);
    vec![
        Plot {
            id: "montecarlo_decay_time".into(),
            title: format!("Nutation decay time −1/Re N, decaying samples; {tag}"),
            x: Axis::linear("decay time", "s"),
            y: Axis::linear("samples per bin", ""),
            y_range: None,
            series: vec![Series::new("decay time", Style::Line, dx, dy)],
        },
        Plot {
            id: "montecarlo_growth_rate".into(),
            title: format!("Stability margin max Re λ; {tag}"),
            x: Axis::linear("max Re λ", "1/s"),
            y: Axis::linear("samples per bin", ""),
            y_range: None,
            series: vec![
                Series::new("max Re λ", Style::Line, gx, gy),
                Series::new(
                    format!("threshold ε = {epsilon:e} 1/s"),
                    Style::Dashed,
                    vec![epsilon, epsilon],
                    vec![0.0, top],
                )
                .color(3),
            ],
        },
    ]
}

/// Writes [`figures`] as `<id>.svg` and `<id>.png` into `dir` (created if missing); returns the
/// files written.
///
/// # Errors
/// Directory creation or drawing failures, naming the file.
pub fn write_figures(
    summary: &Summary,
    epsilon: f64,
    dir: &Path,
) -> Result<Vec<PathBuf>, nutate_reproduce::ReproduceError> {
    std::fs::create_dir_all(dir).map_err(|e| nutate_reproduce::ReproduceError::Plot {
        path: dir.to_path_buf(),
        reason: e.to_string(),
    })?;
    let mut out = Vec::new();
    for plot in figures(summary, epsilon) {
        let svg = dir.join(format!("{}.svg", plot.id));
        nutate_reproduce::plot::write_svg(&plot, &svg)?;
        let png = dir.join(format!("{}.png", plot.id));
        nutate_reproduce::plot::write_png(&plot, &png)?;
        out.extend([svg, png]);
    }
    Ok(out)
}
