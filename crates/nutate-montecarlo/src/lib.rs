//! Monte Carlo stability margins of a spacecraft: the probability that a design is unstable
//! given the uncertainty of its parameters.
//!
//! The `[montecarlo]` section of the configuration ([`MonteCarloConfig`]) lists uncertain
//! parameters, each a dotted key of the spacecraft description (the keys `--set` takes:
//! `satellite.damper.damping_coefficient`, `satellite.fuel.viscosity`, `array.length`, … for
//! the paper's satellite, [`Plan`]; `vehicle.dampers.0.pendulum.damping_coefficient`,
//! `vehicle.rotors.0.spin_rate`, … for a spacecraft of any topology, [`VehiclePlan`]) with
//! a normal, uniform or log-normal distribution in the key's SI unit. A run ([`SamplePlan::run`])
//! draws every sample from its own random stream (ChaCha8, stream = sample index, so results
//! do not depend on threads or chunking), builds the sample's description, and analyses it
//! with `nutate_stability` (the ε verdict, the nutation eigenvalue N and its decay time
//! −1/Re N), in parallel with rayon. [`summarize`] then gives:
//!
//! * the probability of instability k/n with Wilson's and the Clopper–Pearson confidence
//!   intervals ([`stats`]);
//! * the spread of the nutation decay time (s) and of the margin max Re λ (1/s): mean, std,
//!   quantiles, histogram;
//! * Spearman's rank correlation of each parameter with the margin and with instability —
//!   which parameters drive the risk.
//!
//! Layering: above `nutate-spacecraft` (the descriptions), `nutate-lagrange` (the expansion
//! cache of a vehicle's unchanged parts) and `nutate-stability` (the analysis); the `nutate` command, its Python package and its figures sit above this crate.
//!
//! ```
//! use nutate_montecarlo::{MonteCarloConfig, Plan, SamplePlan, Uncertain, no_progress, summarize};
//! use nutate_spacecraft::Spacecraft;
//!
//! // A ±5 % uniform damper coefficient around the default design (stable, c_d inside its
//! // stabilizing band): every sample stays stable.
//! let base = Spacecraft::default();
//! let cd = base.satellite.damper.damping_coefficient;
//! let cfg = MonteCarloConfig {
//!     parameters: vec![Uncertain::uniform(
//!         "satellite.damper.damping_coefficient",
//!         0.95 * cd,
//!         1.05 * cd,
//!     )],
//!     ..MonteCarloConfig::default()
//! };
//! let plan = Plan::new(&base, &cfg)?;
//! let samples = plan.run(0, 8, &no_progress)?;
//! let s = summarize(&samples, cfg.confidence, cfg.bins);
//! assert_eq!(s.unstable, 0);
//! assert!(s.clopper_pearson.upper < 0.4); // 0 of 8: 1 − 0.025^(1/8) = 0.369
//! # Ok::<(), nutate_montecarlo::MonteCarloError>(())
//! ```

mod config;
mod distribution;
mod draws;
mod error;
mod keys;
mod run;
mod samples;
mod sections;
pub mod stats;
mod summary;
mod vehicle;

pub use config::{
    DistributionKind, InvalidSamples, MAX_BINS, MAX_SAMPLES, MonteCarloConfig, Uncertain,
    check_samples,
};
pub use distribution::{Resolved, stream};
pub use draws::Draws;
pub use error::{MonteCarloError, SampleProblem};
pub use run::{Plan, SamplePlan, merge};
pub use samples::{Evaluation, Outcome, Progress, Samples, no_progress};
pub use summary::{Sensitivity, Summary, summarize};
pub use vehicle::VehiclePlan;

use nutate_spacecraft::Spacecraft;

/// A whole run: its samples and their statistics.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Report {
    /// The statistics.
    pub summary: Summary,
    /// Every sample.
    pub samples: Samples,
}

/// Runs `cfg.samples` samples from index 0 with `cfg.seed` on `base` and summarises them.
///
/// # Errors
/// As [`Plan::new`] and [`Plan::run`].
pub fn run(
    base: &Spacecraft,
    cfg: &MonteCarloConfig,
    progress: Progress<'_>,
) -> Result<Report, MonteCarloError> {
    let plan = Plan::new(base, cfg)?;
    let samples = plan.run(0, cfg.samples, progress)?;
    Ok(Report {
        summary: summarize(&samples, cfg.confidence, cfg.bins),
        samples,
    })
}
