//! The trait every plan implements ([`SamplePlan`]), the plan of a run on the paper's
//! satellite (its draws, and the family whose wing modes are shared), and the merge of
//! chunks.

use crate::config::MonteCarloConfig;
use crate::draws::Draws;
use crate::error::{MonteCarloError, SampleProblem};
use crate::samples::{Evaluation, Outcome, Progress, Samples};
use crate::sections::Sections;
use nutate_spacecraft::Spacecraft;
use nutate_stability::Family;
use serde::Deserialize;

/// A run of samples, whatever the description it perturbs: the paper's satellite
/// ([`Plan`]) or a spacecraft of any topology ([`crate::VehiclePlan`]). The command line and
/// the Python package run either through this trait.
pub trait SamplePlan: Sync {
    /// The uncertain keys, their distributions, the seed and the draw of each sample.
    fn draws(&self) -> &Draws;

    /// The deterministic outcome of the nominal description (nothing drawn), with the same
    /// assembly and solver as every sample.
    ///
    /// # Errors
    /// A failed analysis of the nominal description.
    fn nominal(&self) -> Result<Outcome, MonteCarloError>;

    /// Evaluates samples `start .. start + count` in parallel (rayon); the result depends on
    /// the seed and the indices alone, not on threads or chunks.
    ///
    /// # Errors
    /// A sample count of 0 or above [`crate::MAX_SAMPLES`]; the failure of the lowest-index
    /// failing sample.
    fn run(
        &self,
        start: u64,
        count: usize,
        progress: Progress<'_>,
    ) -> Result<Samples, MonteCarloError>;
}

/// A run on the paper's satellite, ready to evaluate samples.
#[derive(Debug, Clone)]
pub struct Plan {
    draws: Draws,
    family: Family,
    /// The sections the keys lie in, re-read per sample (`None`: the whole tree is).
    sections: Option<Sections>,
    /// Whether every sample has the nominal wing (no key under `array.` or
    /// `satellite.flexible.`), so the family's wing modes serve every sample.
    shared_wing: bool,
}

impl Plan {
    /// Checks the section and resolves every key (`satellite.…` or `array.…`) against the
    /// nominal description `base`.
    ///
    /// # Errors
    /// The first problem of the section, an empty parameter list, a key that names no number,
    /// a distribution without its centre, or a nominal description that cannot be analysed.
    pub fn new(base: &Spacecraft, cfg: &MonteCarloConfig) -> Result<Self, MonteCarloError> {
        let tree = serde_json::to_value(base).map_err(|e| MonteCarloError::Key {
            index: 0,
            key: String::new(),
            reason: format!("the description does not serialise: {e}"),
        })?;
        let draws = Draws::new(tree, cfg, &["satellite", "array"])?;
        let shared_wing = cfg.parameters.iter().all(|p| {
            let k = p.key.trim();
            !(k.starts_with("array.") || k.starts_with("satellite.flexible."))
        });
        let family =
            Family::new(base, cfg.assembly).map_err(|e| MonteCarloError::Nominal(Box::new(e)))?;
        Ok(Self {
            sections: Sections::new(base, &draws.tree, &draws.paths),
            draws,
            family,
            shared_wing,
        })
    }

    /// The description of a sample with the drawn `values`: the nominal description with
    /// the sections holding the keys re-read with the values set (the same description as
    /// [`Self::description_from_tree`], to the bit, for less work).
    ///
    /// # Errors
    /// [`SampleProblem::Type`] if a value does not fit its field.
    pub fn description(&self, values: &[f64]) -> Result<Spacecraft, SampleProblem> {
        match &self.sections {
            Some(sections) => sections.description(self.family.base(), values),
            None => self.description_from_tree(values),
        }
    }

    /// The description of a sample with the drawn `values`, read back from the whole
    /// nominal description's JSON tree with the values set: the definition of a sample's
    /// description (the keys mean what `--set` means), which [`Self::description`] follows.
    ///
    /// # Errors
    /// [`SampleProblem::Type`] if a value does not fit its field.
    pub fn description_from_tree(&self, values: &[f64]) -> Result<Spacecraft, SampleProblem> {
        let tree = self.draws.tree_with(values)?;
        Spacecraft::deserialize(tree).map_err(|e| SampleProblem::Type(e.to_string()))
    }

    /// Whether [`Self::description`] re-reads only the sections of the keys (otherwise it
    /// is [`Self::description_from_tree`]).
    #[must_use]
    pub fn reads_sections(&self) -> bool {
        self.sections.is_some()
    }

    /// Draws and evaluates sample `index`.
    ///
    /// # Errors
    /// An invalid sample (with `invalid_samples = "error"`) or a failed eigen-analysis.
    pub fn evaluate(&self, index: u64) -> Result<Evaluation, MonteCarloError> {
        let values = self.draws.draw(index);
        let resolved = self.description(&values).and_then(|desc| {
            if self.shared_wing {
                self.family.resolve(&desc).map_err(SampleProblem::from)
            } else {
                desc.resolve().map_err(SampleProblem::from)
            }
        });
        self.draws.evaluation(index, values, resolved, |sat| {
            Ok(outcome(&self.family.analyze(&sat)?))
        })
    }
}

impl SamplePlan for Plan {
    fn draws(&self) -> &Draws {
        &self.draws
    }

    fn nominal(&self) -> Result<Outcome, MonteCarloError> {
        let sat = self
            .family
            .resolve(self.family.base())
            .map_err(|e| MonteCarloError::Nominal(Box::new(e)))?;
        let rep = self
            .family
            .analyze(&sat)
            .map_err(|e| MonteCarloError::Nominal(Box::new(e)))?;
        Ok(outcome(&rep))
    }

    fn run(
        &self,
        start: u64,
        count: usize,
        progress: Progress<'_>,
    ) -> Result<Samples, MonteCarloError> {
        self.draws
            .run(start, count, progress, || (), |(), k| self.evaluate(k))
    }
}

fn outcome(rep: &nutate_stability::EigenReport) -> Outcome {
    Outcome::of(rep.nutation(), &rep.verdict)
}

/// Merges chunks of one run (same keys, same seed) into one sample set ordered by index.
///
/// # Errors
/// [`MonteCarloError::Merge`] for no chunks, different keys or seeds, or an index twice.
pub fn merge(parts: Vec<Samples>) -> Result<Samples, MonteCarloError> {
    let merge_err = |reason: String| MonteCarloError::Merge { reason };
    let mut it = parts.into_iter();
    let mut all = it
        .next()
        .ok_or_else(|| merge_err("no sample sets".into()))?;
    for p in it {
        if p.keys != all.keys {
            return Err(merge_err(format!(
                "keys differ: {:?} and {:?}",
                all.keys, p.keys
            )));
        }
        if p.seed != all.seed {
            return Err(merge_err(format!(
                "seeds differ: {} and {}",
                all.seed, p.seed
            )));
        }
        all.evaluations.extend(p.evaluations);
    }
    all.evaluations.sort_by_key(|e| e.index);
    if let Some(w) = all
        .evaluations
        .windows(2)
        .find(|w| w[0].index == w[1].index)
    {
        return Err(merge_err(format!("sample {} appears twice", w[0].index)));
    }
    Ok(all)
}
