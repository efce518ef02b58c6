//! What a run produces: the outcome of one sample, the evaluated sample, the samples of a
//! run or chunk, and the progress callback the runs report to.

use serde::{Deserialize, Serialize};

/// A progress callback: (samples done, samples in the run), called from worker threads.
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

/// A no-op progress callback.
pub fn no_progress(_: usize, _: usize) {}

/// What the eigen-analysis of one sample gave.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// The ε verdict over all modes (no Re λ > ε).
    pub stable: bool,
    /// Largest Re λ over all modes (1/s): the stability margin, negative when stable.
    pub max_growth_rate: f64,
    /// Re N of the nutation mode (1/s).
    pub nutation_re: f64,
    /// |Im N| of the nutation mode (rad/s).
    pub nutation_frequency: f64,
    /// Decay time −1/Re N of the nutation (s; negative when it grows).
    pub decay_time: f64,
}

/// One sample: its index, the drawn values (in the order of the keys) and its outcome, or why
/// it was discarded.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// Sample index in the run.
    pub index: u64,
    /// Drawn values, SI, one per uncertain key.
    pub values: Vec<f64>,
    /// The analysis result (`None` if discarded).
    pub outcome: Option<Outcome>,
    /// Why it was discarded (`invalid_samples = "discard"` only).
    pub discarded: Option<String>,
}

/// The evaluated samples of a run or of a chunk of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Samples {
    /// The uncertain keys, in the order of [`Evaluation::values`].
    pub keys: Vec<String>,
    /// The run's seed.
    pub seed: u64,
    /// The samples, by increasing index.
    pub evaluations: Vec<Evaluation>,
}

impl Outcome {
    /// The outcome of an analysis with nutation mode `n` and verdict `verdict`.
    pub(crate) fn of(n: &nutate_stability::Mode, verdict: &nutate_stability::Verdict) -> Self {
        Self {
            stable: verdict.is_stable(),
            max_growth_rate: verdict.max_growth_rate,
            nutation_re: n.re,
            nutation_frequency: n.frequency,
            decay_time: n.decay_time,
        }
    }
}
