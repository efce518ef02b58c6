//! What every plan shares, whatever it analyses: the nominal description as a JSON tree, the
//! uncertain keys resolved in it with their distributions, the seeded draw of a sample, and
//! the parallel evaluation of a range of sample indices in index order.

use crate::config::{InvalidSamples, MonteCarloConfig, check_samples};
use crate::distribution::{Resolved, stream};
use crate::error::{MonteCarloError, SampleProblem};
use crate::keys::KeyPath;
use crate::samples::{Evaluation, Outcome, Progress, Samples};
use crate::sections::cannot_store;
use nutate_stability::StabilityError;
use rayon::prelude::*;
use serde_json::Value;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The uncertain keys of a plan resolved against its nominal description (as a JSON tree),
/// their distributions, and the seeded draw of each sample ([`crate::SamplePlan::draws`]).
#[derive(Debug, Clone)]
pub struct Draws {
    pub(crate) tree: Value,
    pub(crate) keys: Vec<String>,
    pub(crate) paths: Vec<KeyPath>,
    pub(crate) distributions: Vec<Resolved>,
    pub(crate) invalid: InvalidSamples,
    pub(crate) seed: u64,
}

impl Draws {
    /// Checks the section and resolves every key in `tree`, whose top-level fields `roots`
    /// are the ones keys may start with.
    ///
    /// # Errors
    /// The first problem of the section, an empty parameter list, a key that names no number
    /// or a distribution without its centre.
    pub(crate) fn new(
        tree: Value,
        cfg: &MonteCarloConfig,
        roots: &[&str],
    ) -> Result<Self, MonteCarloError> {
        if let Some(e) = cfg.validate().into_iter().next() {
            return Err(e);
        }
        if cfg.parameters.is_empty() {
            return Err(MonteCarloError::NoParameters);
        }
        let mut paths = Vec::new();
        let mut distributions = Vec::new();
        for (index, p) in cfg.parameters.iter().enumerate() {
            let key_err = |reason: String| MonteCarloError::Key {
                index,
                key: p.key.clone(),
                reason,
            };
            let (path, nominal) = KeyPath::resolve(&tree, &p.key, roots).map_err(key_err)?;
            let d = Resolved::new(p, nominal).ok_or_else(|| {
                key_err(format!(
                    "the configuration has no value there (null); give {} explicitly",
                    if p.distribution == crate::DistributionKind::Normal {
                        "mean"
                    } else {
                        "median"
                    }
                ))
            })?;
            paths.push(path);
            distributions.push(d);
        }
        Ok(Self {
            tree,
            keys: cfg.parameters.iter().map(|p| p.key.clone()).collect(),
            paths,
            distributions,
            invalid: cfg.invalid_samples,
            seed: cfg.seed,
        })
    }

    /// The uncertain keys, in the order of the drawn values.
    #[must_use]
    pub fn keys(&self) -> &[String] {
        &self.keys
    }

    /// The resolved distributions, in the order of the keys.
    #[must_use]
    pub fn distributions(&self) -> &[Resolved] {
        &self.distributions
    }

    /// The run's seed.
    #[must_use]
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The values drawn for sample `index`, SI, one per key (a function of seed and index
    /// alone: sample i draws from ChaCha8 stream i of the seed).
    #[must_use]
    pub fn draw(&self, index: u64) -> Vec<f64> {
        let mut rng = stream(self.seed, index);
        self.distributions
            .iter()
            .map(|d| d.draw(&mut rng))
            .collect()
    }

    /// The nominal tree with the drawn `values` set, in key order.
    ///
    /// # Errors
    /// [`SampleProblem::Type`] for the first value that cannot be stored (not finite).
    pub(crate) fn tree_with(&self, values: &[f64]) -> Result<Value, SampleProblem> {
        let mut tree = self.tree.clone();
        for (path, &x) in self.paths.iter().zip(values) {
            if !path.set(&mut tree, x) {
                return Err(cannot_store(x));
            }
        }
        Ok(tree)
    }

    /// `key = value` of every drawn parameter, for messages.
    pub(crate) fn label(&self, values: &[f64]) -> String {
        self.keys
            .iter()
            .zip(values)
            .map(|(k, v)| format!("{k} = {v:e}"))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Sample `index` with the drawn `values`: `described` is the sample's description (or
    /// why it is not valid), `analyze` its analysis. An invalid sample is an error or
    /// discarded as the section says; a failed analysis of a valid one is an error.
    pub(crate) fn evaluation<T>(
        &self,
        index: u64,
        values: Vec<f64>,
        described: Result<T, SampleProblem>,
        analyze: impl FnOnce(T) -> Result<Outcome, StabilityError>,
    ) -> Result<Evaluation, MonteCarloError> {
        let desc = match described {
            Ok(desc) => desc,
            Err(problem) => {
                return match self.invalid {
                    InvalidSamples::Error => Err(MonteCarloError::InvalidSample {
                        index,
                        values: self.label(&values),
                        source: Box::new(problem),
                    }),
                    InvalidSamples::Discard => Ok(Evaluation {
                        index,
                        values,
                        outcome: None,
                        discarded: Some(problem.to_string()),
                    }),
                };
            }
        };
        let outcome = analyze(desc).map_err(|source| MonteCarloError::Analysis {
            index,
            values: self.label(&values),
            source: Box::new(source),
        })?;
        Ok(Evaluation {
            index,
            values,
            outcome: Some(outcome),
            discarded: None,
        })
    }

    /// Evaluates samples `start .. start + count` in parallel (rayon), each worker with its
    /// own scratch state made by `init` (which must not change any result: results depend
    /// on (seed, index) alone).
    ///
    /// # Errors
    /// A sample count of 0 or above [`crate::MAX_SAMPLES`]; the failure of the lowest-index
    /// failing sample.
    pub(crate) fn run<S>(
        &self,
        start: u64,
        count: usize,
        progress: Progress<'_>,
        init: impl Fn() -> S + Sync + Send,
        evaluate: impl Fn(&mut S, u64) -> Result<Evaluation, MonteCarloError> + Sync + Send,
    ) -> Result<Samples, MonteCarloError> {
        check_samples(count)?;
        let done = AtomicUsize::new(0);
        let results: Vec<Result<Evaluation, MonteCarloError>> = (0..count as u64)
            .into_par_iter()
            .map_init(&init, |scratch, k| {
                let r = evaluate(scratch, start + k);
                progress(done.fetch_add(1, Ordering::Relaxed) + 1, count);
                r
            })
            .collect();
        // Collected in index order, so the error reported is the lowest index's whatever the
        // scheduling.
        let evaluations = results.into_iter().collect::<Result<Vec<_>, _>>()?;
        Ok(Samples {
            keys: self.keys.clone(),
            seed: self.seed,
            evaluations,
        })
    }
}
