//! The `[montecarlo]` section of the configuration: how many samples, the seed, the statistics'
//! settings and the uncertain parameters, each a dotted configuration key with a distribution.

use crate::error::MonteCarloError;
use nutate_spacecraft::AssemblyKind;
use serde::{Deserialize, Serialize};

/// Most samples one run accepts. At ≈ 80 µs per rigid sample this is under two minutes on two
/// cores and ≈ 200 MB of per-sample records; larger studies are split into chunks by first
/// sample index (each chunk reproducible on its own) and merged with [`crate::merge`].
pub const MAX_SAMPLES: usize = 2_000_000;

/// Most histogram bins.
pub const MAX_BINS: usize = 10_000;

/// A probability distribution family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DistributionKind {
    /// Normal N(mean, std²): fields `mean` (default: the configured value) and `std` (≥ 0).
    Normal,
    /// Uniform on [low, high): fields `low` ≤ `high`.
    Uniform,
    /// Log-normal, ln X ~ N(ln median, sigma²): fields `median` (> 0; default: the configured
    /// value) and `sigma` (≥ 0, the standard deviation of ln X).
    LogNormal,
}

impl DistributionKind {
    /// The name used in the configuration.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Normal => "normal",
            Self::Uniform => "uniform",
            Self::LogNormal => "log_normal",
        }
    }

    /// The fields this family takes.
    const fn fields(self) -> &'static [&'static str] {
        match self {
            Self::Normal => &["mean", "std"],
            Self::Uniform => &["low", "high"],
            Self::LogNormal => &["median", "sigma"],
        }
    }
}

/// One uncertain parameter: a dotted key of the spacecraft description (as `--set` takes it,
/// `satellite.…` or `array.…` for the paper's satellite, `vehicle.…` for a `[vehicle]`, list
/// entries by index) and its distribution, in the key's SI unit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Uncertain {
    /// Dotted key, e.g. `satellite.damper.damping_coefficient` or
    /// `vehicle.dampers.0.pendulum.damping_coefficient` (N s/m).
    pub key: String,
    /// The distribution family.
    pub distribution: DistributionKind,
    /// Normal: the mean (default: the configured value).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mean: Option<f64>,
    /// Normal: the standard deviation (≥ 0; 0 draws the mean exactly).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub std: Option<f64>,
    /// Uniform: the lower end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub low: Option<f64>,
    /// Uniform: the upper end (≥ low; equal ends draw that value exactly).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub high: Option<f64>,
    /// Log-normal: the median e^μ (> 0; default: the configured value).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub median: Option<f64>,
    /// Log-normal: σ of ln X (≥ 0; 0 draws the median exactly).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sigma: Option<f64>,
}

impl Uncertain {
    /// A normal parameter.
    #[must_use]
    pub fn normal(key: &str, mean: Option<f64>, std: f64) -> Self {
        Self {
            mean,
            std: Some(std),
            ..Self::empty(key, DistributionKind::Normal)
        }
    }

    /// A uniform parameter on [low, high).
    #[must_use]
    pub fn uniform(key: &str, low: f64, high: f64) -> Self {
        Self {
            low: Some(low),
            high: Some(high),
            ..Self::empty(key, DistributionKind::Uniform)
        }
    }

    /// A log-normal parameter.
    #[must_use]
    pub fn log_normal(key: &str, median: Option<f64>, sigma: f64) -> Self {
        Self {
            median,
            sigma: Some(sigma),
            ..Self::empty(key, DistributionKind::LogNormal)
        }
    }

    fn empty(key: &str, distribution: DistributionKind) -> Self {
        Self {
            key: key.to_string(),
            distribution,
            mean: None,
            std: None,
            low: None,
            high: None,
            median: None,
            sigma: None,
        }
    }

    /// The optional numeric fields by name.
    fn fields(&self) -> [(&'static str, Option<f64>); 6] {
        [
            ("mean", self.mean),
            ("std", self.std),
            ("low", self.low),
            ("high", self.high),
            ("median", self.median),
            ("sigma", self.sigma),
        ]
    }

    /// Every problem of this parameter (position `index` in the list), naming field and value.
    #[must_use]
    pub fn validate(&self, index: usize) -> Vec<MonteCarloError> {
        let field = |name: &str| format!("montecarlo.parameters[{index}].{name}");
        let kind = self.distribution;
        let mut out = Vec::new();
        for (name, value) in self.fields() {
            let own = kind.fields().contains(&name);
            match value {
                Some(v) if !own => out.push(setting(
                    &field(name),
                    v,
                    &format!("does not apply to distribution = \"{}\"", kind.name()),
                )),
                Some(v) if !v.is_finite() => out.push(setting(&field(name), v, "must be finite")),
                _ => {}
            }
        }
        let need = |name: &str, v: Option<f64>, out: &mut Vec<MonteCarloError>| {
            if v.is_none() {
                out.push(MonteCarloError::InvalidSetting {
                    field: field(name),
                    value: "missing".into(),
                    constraint: format!("is required for distribution = \"{}\"", kind.name()),
                });
            }
        };
        match kind {
            DistributionKind::Normal => {
                need("std", self.std, &mut out);
                if let Some(s) = self.std.filter(|s| *s < 0.0) {
                    out.push(setting(&field("std"), s, "must be >= 0"));
                }
            }
            DistributionKind::Uniform => {
                need("low", self.low, &mut out);
                need("high", self.high, &mut out);
                if let (Some(lo), Some(hi)) = (self.low, self.high)
                    && hi < lo
                {
                    out.push(setting(
                        &field("high"),
                        hi,
                        &format!("must be >= low = {lo:e}"),
                    ));
                }
            }
            DistributionKind::LogNormal => {
                need("sigma", self.sigma, &mut out);
                if let Some(s) = self.sigma.filter(|s| *s < 0.0) {
                    out.push(setting(&field("sigma"), s, "must be >= 0"));
                }
                if let Some(m) = self.median.filter(|m| *m <= 0.0) {
                    out.push(setting(&field("median"), m, "must be > 0"));
                }
            }
        }
        out
    }
}

/// What to do with a sample whose drawn values make an unphysical description (a negative
/// mass from a wide normal, say).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InvalidSamples {
    /// Stop with an error naming the sample, its values and the violated constraint.
    #[default]
    Error,
    /// Count it as discarded and leave it out of the statistics, which are then conditional
    /// on a valid description (the distributions truncated to the valid region).
    Discard,
}

/// The `[montecarlo]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MonteCarloConfig {
    /// Number of samples (`--samples` overrides it); at most [`MAX_SAMPLES`].
    pub samples: usize,
    /// Seed of the run (`--seed` overrides it): sample i draws from ChaCha8 stream i of it.
    pub seed: u64,
    /// Confidence level of the interval on the probability of instability, in (0, 1).
    pub confidence: f64,
    /// Histogram bins of the decay-time and growth-rate spreads.
    pub bins: usize,
    /// Which assembly builds each sample's model of the paper's satellite (default: the
    /// component builder, the one assembly path of the sweeps and boundary searches; the
    /// hand-derived `reference` oracle, tested equal to it, is faster where a sample changes
    /// more than the coefficients the builder re-evaluates); a `[vehicle]` is always
    /// assembled by the component builder.
    pub assembly: AssemblyKind,
    /// What to do with unphysical samples.
    pub invalid_samples: InvalidSamples,
    /// The uncertain parameters.
    pub parameters: Vec<Uncertain>,
}

impl Default for MonteCarloConfig {
    fn default() -> Self {
        Self {
            samples: 1000,
            seed: 1,
            confidence: 0.95,
            bins: 30,
            assembly: AssemblyKind::Lagrange,
            invalid_samples: InvalidSamples::Error,
            parameters: Vec::new(),
        }
    }
}

impl MonteCarloConfig {
    /// Every problem of the section, each naming field and value. An empty parameter list is
    /// not a problem of the section (the default configuration has none); a run refuses it
    /// ([`MonteCarloError::NoParameters`]).
    #[must_use]
    pub fn validate(&self) -> Vec<MonteCarloError> {
        let mut out = Vec::new();
        if let Err(e) = check_samples(self.samples) {
            out.push(e);
        }
        if !(self.confidence > 0.0 && self.confidence < 1.0) {
            out.push(setting(
                "montecarlo.confidence",
                self.confidence,
                "must be in (0, 1)",
            ));
        }
        if self.bins == 0 || self.bins > MAX_BINS {
            out.push(MonteCarloError::InvalidSetting {
                field: "montecarlo.bins".into(),
                value: self.bins.to_string(),
                constraint: format!("must be in 1..={MAX_BINS}"),
            });
        }
        for (i, p) in self.parameters.iter().enumerate() {
            out.extend(p.validate(i));
            if let Some(j) = self.parameters[..i].iter().position(|q| q.key == p.key) {
                out.push(MonteCarloError::Key {
                    index: i,
                    key: p.key.clone(),
                    reason: format!("the same key as montecarlo.parameters[{j}]"),
                });
            }
        }
        out
    }
}

/// Checks a sample count: at least 1, at most [`MAX_SAMPLES`].
///
/// # Errors
/// [`MonteCarloError::TooManySamples`] or [`MonteCarloError::InvalidSetting`] for zero.
pub fn check_samples(samples: usize) -> Result<(), MonteCarloError> {
    if samples == 0 {
        return Err(MonteCarloError::InvalidSetting {
            field: "montecarlo.samples".into(),
            value: "0".into(),
            constraint: "must be >= 1".into(),
        });
    }
    if samples > MAX_SAMPLES {
        return Err(MonteCarloError::TooManySamples {
            requested: samples,
            max: MAX_SAMPLES,
        });
    }
    Ok(())
}

fn setting(field: &str, value: f64, constraint: &str) -> MonteCarloError {
    MonteCarloError::InvalidSetting {
        field: field.to_string(),
        value: format!("{value:e}"),
        constraint: constraint.to_string(),
    }
}
