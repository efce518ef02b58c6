//! `nutate eigen`, `nutate boundary` and `nutate sweep` as functions: the one implementation
//! behind the command line and the Python package. Each takes SI values (the command line
//! converts its quantities with units before calling), applies them to the description,
//! checks the changed description as `nutate config check` would, and computes. What the
//! callers add is presentation: the command's tables, CSV and JSON, the package's dicts and
//! numpy arrays.

use crate::config::{ConfigError, spacecraft_problems};
use nutate_spacecraft::Spacecraft;
use nutate_stability::boundary::{BoundaryOptions, CdBand, cd_band, ratio_boundary};
use nutate_stability::sweep::{Progress, SweepPoint, grid, linspace};
use nutate_stability::{AnalysisOptions, EigenReport, StabilityError, analyze};
use serde::Serialize;

/// Why a stability query failed: its inputs (a [`ConfigError::Invalid`] naming the argument
/// or the configuration problem it caused), or the computation.
#[derive(Debug, thiserror::Error)]
pub enum QueryError {
    /// An argument is out of its domain, or the description it changed has problems.
    #[error(transparent)]
    Input(#[from] ConfigError),
    /// The eigen-analysis, a boundary search or a grid point failed.
    #[error(transparent)]
    Stability(#[from] StabilityError),
}

/// The eigen-analysis of `desc` (`nutate eigen`; the description as loaded and checked).
///
/// # Errors
/// Resolution, assembly or eigen failures.
pub fn eigen(desc: &Spacecraft, options: &AnalysisOptions) -> Result<EigenReport, QueryError> {
    Ok(analyze(desc, options)?)
}

/// The arguments given, as `name = value` (for messages).
fn given(args: &[(&str, Option<f64>)]) -> Vec<String> {
    args.iter()
        .filter_map(|(name, v)| v.map(|x| format!("{name} = {x:e}")))
        .collect()
}

/// `Err` listing the problems of `desc` once the arguments `given` (as `name = value`) were
/// applied: the check of `nutate config check` on the changed description.
fn recheck(desc: &Spacecraft, given: &[String]) -> Result<(), ConfigError> {
    if given.is_empty() {
        // Nothing changed: the description is the checked configuration's.
        return Ok(());
    }
    let problems = spacecraft_problems(desc);
    if problems.is_empty() {
        return Ok(());
    }
    let with = given.join(", ");
    Err(ConfigError::Invalid {
        problems: problems
            .into_iter()
            .map(|p| format!("with {with}: {p}"))
            .collect(),
    })
}

/// `Err` unless `x` (argument `name`, in `unit`) is finite and ≥ 0.
fn non_negative(name: &str, x: f64, unit: &str) -> Result<(), ConfigError> {
    if x.is_finite() && x >= 0.0 {
        Ok(())
    } else {
        Err(ConfigError::Invalid {
            problems: vec![format!("{name} = {x:e} {unit}: must be finite and >= 0")],
        })
    }
}

/// The band [c_d1, c_d2] of stabilizing damper coefficients (N s/m) of `desc` at inertia
/// ratio `ratio` and spin rate `spin` (rad/s) (`None`: as configured).
///
/// # Errors
/// [`QueryError::Input`] if the changed description has problems; resolution or
/// root-finding failures.
pub fn boundary_cd(
    desc: &Spacecraft,
    ratio: Option<f64>,
    spin: Option<f64>,
) -> Result<CdBand, QueryError> {
    let mut desc = desc.clone();
    if let Some(r) = ratio {
        desc.satellite.rotor.inertia_ratio = Some(r);
    }
    if let Some(w) = spin {
        desc.satellite.spin_rate = w;
    }
    recheck(&desc, &given(&[("ratio", ratio), ("spin", spin)]))?;
    Ok(cd_band(&desc, &BoundaryOptions::default())?)
}

/// What [`boundary_ratio`] searches at.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RatioQuery {
    /// Damper coefficient c_d (N s/m; `None`: as configured).
    pub damping_coefficient: Option<f64>,
    /// Spin rate ω_s (rad/s; `None`: as configured).
    pub spin_rate: Option<f64>,
    /// Damping in the rotor only (damper locked, the paper's Fig. 10).
    pub rotor_only: bool,
    /// Instability threshold ε (1/s): unstable when Re N > ε (finite, ≥ 0).
    pub epsilon: f64,
}

/// The inertia-ratio boundary at one damper coefficient (`nutate boundary ratio --json`
/// without its schema tag).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RatioBoundary {
    /// Damper coefficient c_d (N s/m).
    pub damping_coefficient: f64,
    /// Spin rate ω_s (rad/s).
    pub spin_rate: f64,
    /// The threshold ε (1/s).
    pub threshold: f64,
    /// R* (unstable below, stable above); `None` if stable over [`ratio_search_range`].
    pub inertia_ratio: Option<f64>,
}

/// The inertia-ratio interval [`boundary_ratio`] searches.
#[must_use]
pub fn ratio_search_range() -> (f64, f64) {
    BoundaryOptions::default().ratio_range
}

/// The inertia-ratio boundary R* of `desc` at `query`.
///
/// # Errors
/// [`QueryError::Input`] for a negative or non-finite ε or a changed description with
/// problems; resolution or root-finding failures.
pub fn boundary_ratio(desc: &Spacecraft, query: &RatioQuery) -> Result<RatioBoundary, QueryError> {
    let mut desc = desc.clone();
    let cfg = &mut desc.satellite;
    if let Some(c) = query.damping_coefficient {
        cfg.damper.damping_coefficient = c;
    }
    if let Some(w) = query.spin_rate {
        cfg.spin_rate = w;
    }
    if query.rotor_only {
        cfg.damper.mode = nutate_damping::BodyMode::Locked;
    }
    non_negative("epsilon", query.epsilon, "1/s")?;
    let (damping_coefficient, spin_rate) = (cfg.damper.damping_coefficient, cfg.spin_rate);
    let mut changed = given(&[("cd", query.damping_coefficient), ("spin", query.spin_rate)]);
    if query.rotor_only {
        changed.push("rotor_only".into());
    }
    recheck(&desc, &changed)?;
    let opts = BoundaryOptions {
        threshold: query.epsilon,
        ..BoundaryOptions::default()
    };
    Ok(RatioBoundary {
        damping_coefficient,
        spin_rate,
        threshold: query.epsilon,
        inertia_ratio: ratio_boundary(&desc, &opts)?,
    })
}

/// The inertia ratios `nutate sweep` takes when none are given: 0.3 to 1.1 in 9 even steps
/// (the command line's `0.3:1.1:9`).
#[must_use]
pub fn default_ratios() -> Vec<f64> {
    linspace(0.3, 1.1, 9)
}

/// The axes of a [`sweep`]: inertia ratios, spin rates (rad/s) and damper coefficients
/// (N s/m), the configured `spin_rates` and c_d where not given.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepAxes {
    /// Inertia ratios R.
    pub ratios: Vec<f64>,
    /// Spin rates ω_s (rad/s).
    pub spins: Vec<f64>,
    /// Damper coefficients c_d (N s/m).
    pub cds: Vec<f64>,
}

impl SweepAxes {
    /// The axes with `spins` and `cds` defaulted from `desc`.
    #[must_use]
    pub fn new(
        desc: &Spacecraft,
        ratios: &[f64],
        spins: Option<&[f64]>,
        cds: Option<&[f64]>,
    ) -> Self {
        let cfg = &desc.satellite;
        Self {
            ratios: ratios.to_vec(),
            spins: spins.map_or_else(|| cfg.spin_rates.clone(), <[f64]>::to_vec),
            cds: cds.map_or_else(|| vec![cfg.damper.damping_coefficient], <[f64]>::to_vec),
        }
    }

    /// Grid points: len(ratios) × len(spins) × len(cds).
    #[must_use]
    pub fn points(&self) -> usize {
        self.ratios.len() * self.spins.len() * self.cds.len()
    }

    /// `Err` for the first value that is not finite and ≥ 0 (every grid point must be a
    /// configuration `config check` accepts).
    fn check(&self) -> Result<(), ConfigError> {
        for (name, values, unit) in [
            ("ratios", &self.ratios, ""),
            ("spins", &self.spins, "rad/s"),
            ("cds", &self.cds, "N s/m"),
        ] {
            if let Some(&x) = values.iter().find(|x| !x.is_finite() || **x < 0.0) {
                non_negative(name, x, unit)?;
            }
        }
        Ok(())
    }
}

/// The eigen-analysis on the grid `axes`, R outermost, c_d innermost, in parallel.
///
/// # Errors
/// [`QueryError::Input`] for a negative or non-finite axis value; the first failing point.
pub fn sweep(
    desc: &Spacecraft,
    axes: &SweepAxes,
    progress: Progress<'_>,
) -> Result<Vec<SweepPoint>, QueryError> {
    axes.check()?;
    Ok(grid(desc, &axes.ratios, &axes.spins, &axes.cds, progress)?)
}
