//! The report of a run: the probability of instability with its confidence intervals, the
//! spread of the nutation decay time and of the stability margin, and which parameters drive
//! the risk.

use crate::samples::Samples;
use crate::stats::{Interval, Spread, clopper_pearson, spearman, spread, wilson};
use serde::{Deserialize, Serialize};

/// How one uncertain parameter relates to the risk.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sensitivity {
    /// The dotted key.
    pub key: String,
    /// Spearman's ρ of the parameter with the largest growth rate max Re λ (the margin;
    /// positive: raising the parameter moves the design towards instability). `None` when
    /// either is constant.
    pub spearman_growth_rate: Option<f64>,
    /// Spearman's ρ of the parameter with the instability indicator (0 stable, 1 unstable).
    /// `None` when either is constant.
    pub spearman_unstable: Option<f64>,
}

/// The statistics of a set of samples.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// The uncertain keys.
    pub keys: Vec<String>,
    /// The run's seed.
    pub seed: u64,
    /// Lowest sample index.
    pub first_sample: u64,
    /// Samples drawn.
    pub samples: usize,
    /// Samples analysed (drawn less discarded).
    pub evaluated: usize,
    /// Samples discarded as unphysical.
    pub discarded: usize,
    /// Analysed samples with an unstable verdict (some Re λ > ε).
    pub unstable: usize,
    /// unstable / evaluated (`None` when nothing was analysed).
    pub probability_unstable: Option<f64>,
    /// Confidence level of the intervals.
    pub confidence: f64,
    /// Wilson's score interval on the probability of instability.
    pub wilson: Interval,
    /// The Clopper–Pearson interval on it (conservative).
    pub clopper_pearson: Interval,
    /// Decay time −1/Re N (s) of the samples whose nutation decays (Re N < 0).
    pub decay_time: Spread,
    /// The margin max Re λ (1/s) over all analysed samples.
    pub max_growth_rate: Spread,
    /// Per uncertain key, its rank correlation with the risk.
    pub sensitivity: Vec<Sensitivity>,
}

/// The statistics of `samples` at `confidence` with `bins`-bin histograms. A function of the
/// set of samples alone: chunks merged with [`crate::merge`] summarise exactly as one run.
#[must_use]
pub fn summarize(samples: &Samples, confidence: f64, bins: usize) -> Summary {
    let evaluated: Vec<_> = samples
        .evaluations
        .iter()
        .filter_map(|e| e.outcome.map(|o| (e, o)))
        .collect();
    let n = evaluated.len();
    let unstable = evaluated.iter().filter(|(_, o)| !o.stable).count();
    let decay: Vec<f64> = evaluated
        .iter()
        .filter(|(_, o)| o.nutation_re < 0.0)
        .map(|(_, o)| o.decay_time)
        .collect();
    let growth: Vec<f64> = evaluated.iter().map(|(_, o)| o.max_growth_rate).collect();
    let indicator: Vec<f64> = evaluated
        .iter()
        .map(|(_, o)| if o.stable { 0.0 } else { 1.0 })
        .collect();
    let sensitivity = samples
        .keys
        .iter()
        .enumerate()
        .map(|(j, key)| {
            let x: Vec<f64> = evaluated.iter().map(|(e, _)| e.values[j]).collect();
            Sensitivity {
                key: key.clone(),
                spearman_growth_rate: spearman(&x, &growth),
                spearman_unstable: spearman(&x, &indicator),
            }
        })
        .collect();
    Summary {
        keys: samples.keys.clone(),
        seed: samples.seed,
        first_sample: samples.evaluations.first().map_or(0, |e| e.index),
        samples: samples.evaluations.len(),
        evaluated: n,
        discarded: samples.evaluations.len() - n,
        unstable,
        probability_unstable: (n > 0).then(|| unstable as f64 / n as f64),
        confidence,
        wilson: wilson(unstable, n, confidence),
        clopper_pearson: clopper_pearson(unstable, n, confidence),
        decay_time: spread(&decay, bins),
        max_growth_rate: spread(&growth, bins),
        sensitivity,
    }
}
