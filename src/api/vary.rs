//! Any numeric configuration value varied by its dotted key (`satellite.damper.mass`,
//! `vehicle.dampers.0.pendulum.damping_coefficient`, `vehicle.rotors.1.spin_rate`, …): the
//! nutation eigenvalue along a list of values, and the value at which the nutation's growth
//! rate crosses ε. Each point is the configuration with `key=value` applied as `--set` applies
//! it, then analysed — the paper's satellite, or the `[vehicle]` when the configuration has
//! one. The configuration is validated once per run as every command validates it; a point
//! checks the parameter windows of the sections its key changes
//! ([`NutateConfig::problems_after_setting`]) and leaves the model's assembly to its analysis,
//! which builds it once (a vehicle's unchanged parts taken from the run's `ExpansionCache`).
//!
//! ```
//! let cfg = nutate::config::NutateConfig::default();
//! let pts = nutate::api::vary::sweep_key(&cfg, "satellite.damper.mass", &[0.1, 0.2])?;
//! assert_eq!(pts.len(), 2);
//! assert!(pts.iter().all(|p| p.re < 0.0)); // the default damper stabilizes
//! # Ok::<(), nutate::api::vary::VaryError>(())
//! ```

use crate::config::{ConfigError, NutateConfig};
use nutate_lagrange::ExpansionCache;
use nutate_roots::{Options, RootError, golden_section, try_brent};
use nutate_stability::{
    AnalysisOptions, Solver, StabilityError, VehicleOptions, analyze, analyze_vehicle_reusing,
};
use serde::Serialize;

/// What can go wrong varying a key.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum VaryError {
    /// The key does not exist, the value is refused, or the varied configuration is invalid.
    #[error("{key} = {value:e}")]
    Config {
        /// The key.
        key: String,
        /// The value.
        value: f64,
        /// The configuration error.
        #[source]
        source: Box<ConfigError>,
    },
    /// The analysis failed at a value.
    #[error("analysis at {key} = {value:e}")]
    Analysis {
        /// The key.
        key: String,
        /// The value.
        value: f64,
        /// The analysis error.
        #[source]
        source: Box<StabilityError>,
    },
    /// The boundary search failed (no sign change of Re N − ε over the range, …).
    #[error("boundary in {key}")]
    Root {
        /// The key.
        key: String,
        /// The root finder's error.
        #[source]
        source: RootError<Box<VaryError>>,
    },
    /// The configuration is invalid before any key is set.
    #[error("the configuration to vary")]
    Base(#[source] Box<ConfigError>),
    /// A `[vehicle]` command names a damper that the vehicle does not have, or none when it
    /// has several.
    #[error("--damper {given}: {reason}; the vehicle's pendulum dampers (vehicle.dampers[].name): {}",
        if available.is_empty() { "none".to_string() } else { available.join(", ") })]
    Damper {
        /// The name given (`(none)` when the option was not given).
        given: String,
        /// What is wrong with it.
        reason: String,
        /// The names of `vehicle.dampers`.
        available: Vec<String>,
    },
    /// A command-line option of the paper's satellite that has no meaning for a general
    /// `[vehicle]`, with what to use instead.
    #[error("{option} = {value} does not apply to a [vehicle] description: {instead}")]
    NotForVehicle {
        /// The option (`--ratio`, `--spin`, …).
        option: String,
        /// Its value as given.
        value: String,
        /// What to do instead (the dotted key to vary, the command to use).
        instead: String,
    },
    /// An option that selects a part of a `[vehicle]` description (`--damper`) given for the
    /// paper's satellite.
    #[error(
        "{option} {value}: selects a part of a [vehicle] description; this configuration is \
         the paper's satellite ([satellite], one damper: satellite.damper)"
    )]
    NeedsVehicle {
        /// The option (`--damper`).
        option: String,
        /// Its value as given.
        value: String,
    },
    /// A `[vehicle]` command's option whose value could not be applied (`--spin` on a
    /// vehicle: the configuration with the spin rate set is invalid).
    #[error("{option} {value}")]
    Argument {
        /// The option (`--spin`).
        option: String,
        /// Its value as given.
        value: String,
        /// Why it could not be applied.
        #[source]
        source: Box<VaryError>,
    },
    /// A function of `[vehicle]` descriptions was given a configuration without one.
    #[error("{command} of a [vehicle] description: this configuration has no [vehicle] section")]
    NoVehicle {
        /// The function.
        command: String,
    },
}

/// The nutation family's least stable mode at one value of the key
/// ([`nutate_stability::analysis::nutation_family`]: both members of a tuned damper's hybrid
/// pair count, so that the boundary is where the first of them turns unstable).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KeyPoint {
    /// The key's value (SI).
    pub value: f64,
    /// Largest Re λ over the nutation family (1/s).
    pub re: f64,
    /// Im λ of that mode (rad/s).
    pub im: f64,
    /// No mode at all with Re λ > ε.
    pub stable: bool,
}

/// The least stable mode of the nutation family.
fn least_stable(modes: &[nutate_stability::Mode], omega_n: f64) -> Option<&nutate_stability::Mode> {
    nutate_stability::analysis::nutation_family(modes, omega_n)
        .into_iter()
        .map(|i| &modes[i])
        .max_by(|a, b| a.re.total_cmp(&b.re))
}

/// The configuration with `key = value` (SI), validated.
///
/// # Errors
/// [`VaryError::Config`].
pub fn with_value(cfg: &NutateConfig, key: &str, value: f64) -> Result<NutateConfig, VaryError> {
    with_values(cfg, &[(key, value)])
}

/// The configuration with every `(key, value)` of `sets` applied in order (SI), validated
/// once all are applied.
///
/// # Errors
/// [`VaryError::Config`] naming the key whose override is refused, or, when the changed
/// configuration is invalid, the last key of `sets` (the problems name their own keys).
pub fn with_values(cfg: &NutateConfig, sets: &[(&str, f64)]) -> Result<NutateConfig, VaryError> {
    let c = set_values(cfg, sets)?;
    match sets.last() {
        Some(&(key, value)) => c.checked().map_err(config_error(key, value)),
        None => Ok(c),
    }
}

/// The [`VaryError::Config`] of `key = value`.
fn config_error(key: &str, value: f64) -> impl Fn(ConfigError) -> VaryError + '_ {
    move |source| VaryError::Config {
        key: key.into(),
        value,
        source: Box::new(source),
    }
}

/// `Ok` when `cfg`, the configuration a run varies, is valid: checked once per run, so that
/// each point checks only what its keys change ([`point_config`]).
fn check_base(cfg: &NutateConfig) -> Result<(), VaryError> {
    cfg.validate().map_err(|e| VaryError::Base(Box::new(e)))
}

/// A point of a sweep or a boundary search: `cfg` (valid: checked once by the caller) with
/// `sets` applied and the sections they change checked
/// ([`NutateConfig::problems_after_setting`]); the model itself is assembled once, by the
/// analysis of the point.
fn point_config(cfg: &NutateConfig, sets: &[(&str, f64)]) -> Result<NutateConfig, VaryError> {
    let c = set_values(cfg, sets)?;
    let keys: Vec<&str> = sets.iter().map(|&(k, _)| k).collect();
    let problems = c.problems_after_setting(&keys);
    match sets.last() {
        Some(&(key, value)) if !problems.is_empty() => {
            Err(config_error(key, value)(ConfigError::Invalid { problems }))
        }
        _ => Ok(c),
    }
}

/// `cfg` with every `(key, value)` of `sets` applied in order, not validated.
fn set_values(cfg: &NutateConfig, sets: &[(&str, f64)]) -> Result<NutateConfig, VaryError> {
    let mut c = cfg.clone();
    for &(key, value) in sets {
        c = c
            .with_overrides(&[format!("{key}={value:?}")])
            .map_err(config_error(key, value))?;
    }
    Ok(c)
}

/// The nutation eigenvalue of `cfg` with `key = value`.
///
/// # Errors
/// [`VaryError::Config`], [`VaryError::Analysis`].
pub fn nutation_at(cfg: &NutateConfig, key: &str, value: f64) -> Result<KeyPoint, VaryError> {
    check_base(cfg)?;
    nutation_reusing(cfg, key, value, &mut ExpansionCache::new())
}

/// [`nutation_at`], a vehicle re-evaluated from what `cache` recorded (a fresh analysis's
/// numbers to rounding, independent of the points before: see `System::linearize_affine`).
fn nutation_reusing(
    cfg: &NutateConfig,
    key: &str,
    value: f64,
    cache: &mut ExpansionCache,
) -> Result<KeyPoint, VaryError> {
    let e = evaluate(cfg, &[(key, value)], cache)?;
    Ok(KeyPoint {
        value,
        re: e.re,
        im: e.im,
        stable: e.stable,
    })
}

/// What one analysis gives a sweep or a boundary.
struct Evaluated {
    re: f64,
    im: f64,
    stable: bool,
    max_growth_rate: f64,
}

/// The analysis of `cfg` with `sets` applied: the nutation family's least stable mode and
/// the verdict (the vehicle's parts that did not change taken from `cache`).
fn evaluate(
    cfg: &NutateConfig,
    sets: &[(&str, f64)],
    cache: &mut ExpansionCache,
) -> Result<Evaluated, VaryError> {
    let c = point_config(cfg, sets)?;
    let (key, value) = sets.last().map_or(("(none)", f64::NAN), |&(k, v)| (k, v));
    let wrap = |source: StabilityError| VaryError::Analysis {
        key: key.into(),
        value,
        source: Box::new(source),
    };
    let (modes, omega_n, verdict) = match &c.vehicle {
        Some(v) => {
            let opts = VehicleOptions::from_config(&c.satellite.analysis, Solver::Auto);
            let rep = analyze_vehicle_reusing(v, &opts, cache).map_err(wrap)?;
            (rep.modes, rep.bus_nutation_frequency, rep.verdict)
        }
        None => {
            let rep = analyze(&c.spacecraft(), &AnalysisOptions::default()).map_err(wrap)?;
            (rep.modes, rep.eq3_nutation_frequency, rep.verdict)
        }
    };
    let n = least_stable(&modes, omega_n).ok_or_else(|| VaryError::Analysis {
        key: key.into(),
        value,
        source: Box::new(StabilityError::NoNutationMode),
    })?;
    Ok(Evaluated {
        re: n.re,
        im: n.im,
        stable: verdict.is_stable(),
        max_growth_rate: verdict.max_growth_rate,
    })
}

/// The nutation eigenvalue at each of `values`.
///
/// # Errors
/// The first point's failure.
pub fn sweep_key(
    cfg: &NutateConfig,
    key: &str,
    values: &[f64],
) -> Result<Vec<KeyPoint>, VaryError> {
    check_base(cfg)?;
    let mut cache = ExpansionCache::new();
    values
        .iter()
        .map(|&x| nutation_reusing(cfg, key, x, &mut cache))
        .collect()
}

/// The value of `key` in `[lo, hi]` where the nutation family's growth rate equals ε (Brent's
/// method; the family identified afresh at every evaluation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KeyBoundary {
    /// The boundary value (SI).
    pub value: f64,
    /// The final bracket width (SI).
    pub bracket_width: f64,
    /// The threshold ε (1/s).
    pub epsilon: f64,
    /// The nutation at the range's ends.
    pub ends: [KeyPoint; 2],
    /// Evaluations used.
    pub evaluations: usize,
}

/// The boundary of `key` in `[lo, hi]`: where Re N crosses `epsilon`, to a relative
/// tolerance of 1e-10 of the value.
///
/// # Errors
/// [`VaryError::Root`] when Re N − ε has the same sign at both ends (the message gives both),
/// or a point's failure.
pub fn boundary_key(
    cfg: &NutateConfig,
    key: &str,
    lo: f64,
    hi: f64,
    epsilon: f64,
) -> Result<KeyBoundary, VaryError> {
    check_base(cfg)?;
    let mut cache = ExpansionCache::new();
    let ends = [
        nutation_reusing(cfg, key, lo, &mut cache)?,
        nutation_reusing(cfg, key, hi, &mut cache)?,
    ];
    let mut evaluations = 2;
    let f = |x: f64| -> Result<f64, Box<VaryError>> {
        evaluations += 1;
        let point = nutation_reusing(cfg, key, x, &mut cache).map_err(Box::new)?;
        Ok(point.re - epsilon)
    };
    let opts = Options::default().with_rtol(1e-10);
    let root = try_brent(f, lo, hi, opts).map_err(|source| VaryError::Root {
        key: key.into(),
        source,
    })?;
    Ok(KeyBoundary {
        value: root.x,
        bracket_width: root.bracket_width,
        epsilon,
        ends,
        evaluations,
    })
}

/// The interval of `key` (SI, > 0) over which the nutation family's growth rate stays below
/// a threshold: the generic form of `nutate boundary cd`'s band, searched as that band is
/// (nutate_stability::boundary::cd_band_of) but on the re-identified nutation family of
/// [`sweep_key`] and in ln x: from the start (or, if that is not stable, the minimum of the
/// growth by golden section within a factor e⁸ of it) outwards in half-decades to the first
/// crossing each way, refined by Brent's method.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KeyBand {
    /// The key varied.
    pub key: String,
    /// Whether some value in the searched range has Re N below the threshold.
    pub stable_somewhere: bool,
    /// Lower end of the band (SI); `None` when stable down to the search minimum, or never
    /// stable.
    pub lower: Option<f64>,
    /// Upper end of the band (SI); `None` when stable up to the search maximum, or never
    /// stable.
    pub upper: Option<f64>,
    /// The most stabilizing value found (SI) and its Re N (1/s).
    pub best: (f64, f64),
    /// The threshold ε (1/s).
    pub threshold: f64,
    /// Analyses used.
    pub evaluations: usize,
}

/// Where and how finely [`band_key`] searches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandSearch {
    /// Smallest value searched (SI, > 0).
    pub min: f64,
    /// Largest value searched (SI, > min).
    pub max: f64,
    /// The starting value (SI; clamped into [min, max]; the geometric middle when ≤ 0).
    pub start: f64,
    /// The threshold ε (1/s).
    pub threshold: f64,
    /// Tolerance of a band end, absolute in ln x (relative in x).
    pub ln_tolerance: f64,
}

/// The band of `key` over `search` (see [`KeyBand`]), one [`ExpansionCache`] for the run.
///
/// # Errors
/// [`VaryError::Root`] for a failed search (a non-finite growth rate, …); a point's
/// failure.
pub fn band_key(cfg: &NutateConfig, key: &str, search: &BandSearch) -> Result<KeyBand, VaryError> {
    let (lo, hi) = (search.min.ln(), search.max.ln());
    let eps = search.threshold;
    let x0 = if search.start > 0.0 {
        search.start.ln().clamp(lo, hi)
    } else {
        0.5 * (lo + hi)
    };
    check_base(cfg)?;
    let mut cache = ExpansionCache::new();
    let mut evaluations = 0;
    // Re N − ε at ln x.
    let mut g = |y: f64| -> Result<f64, Box<VaryError>> {
        evaluations += 1;
        let p = nutation_reusing(cfg, key, y.exp(), &mut cache).map_err(Box::new)?;
        Ok(p.re - eps)
    };
    let root = |source| VaryError::Root {
        key: key.into(),
        source,
    };
    let unbox = |e: Box<VaryError>| *e;
    let mut best = (x0, g(x0).map_err(unbox)?);
    if best.1 >= 0.0 {
        let opts = Options::default().with_xtol(1e-3);
        let m =
            golden_section(&mut g, (x0 - 8.0).max(lo), (x0 + 8.0).min(hi), opts).map_err(root)?;
        best = (m.x, m.fx);
    }
    let make = |stable, lower: Option<f64>, upper: Option<f64>, n| KeyBand {
        key: key.into(),
        stable_somewhere: stable,
        lower: lower.map(f64::exp),
        upper: upper.map(f64::exp),
        best: (best.0.exp(), best.1 + eps),
        threshold: eps,
        evaluations: n,
    };
    if best.1 >= 0.0 {
        return Ok(make(false, None, None, evaluations));
    }
    let opts = Options::default()
        .with_xtol(search.ln_tolerance)
        .with_rtol(nutate_roots::MIN_RTOL);
    let step = std::f64::consts::LN_10 / 2.0;
    let mut ends = [None, None];
    for (end, (dir, limit)) in ends.iter_mut().zip([(1.0, hi), (-1.0, lo)]) {
        let mut x = best.0;
        *end = loop {
            let next = x + dir * step;
            let past = dir * (next - limit) > 0.0;
            let probe = if past { limit } else { next };
            if g(probe).map_err(unbox)? >= 0.0 {
                break Some(try_brent(&mut g, x, probe, opts).map_err(root)?.x);
            }
            if past {
                break None;
            }
            x = next;
        };
    }
    Ok(make(true, ends[1], ends[0], evaluations))
}

/// One point of [`grid_keys`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GridPoint {
    /// The value of each key, in the order of the keys (SI).
    pub values: Vec<f64>,
    /// Re λ of the nutation family's least stable mode (1/s).
    pub re: f64,
    /// Im λ of that mode (rad/s).
    pub im: f64,
    /// Largest Re λ over all modes (1/s).
    pub max_growth_rate: f64,
    /// No mode at all with Re λ > ε.
    pub stable: bool,
}

/// The nutation eigenvalue on the grid `axes` (a key and its values each; the first axis
/// outermost), one [`ExpansionCache`] for the run.
///
/// # Errors
/// The first point's failure.
pub fn grid_keys(cfg: &NutateConfig, axes: &[(&str, &[f64])]) -> Result<Vec<GridPoint>, VaryError> {
    check_base(cfg)?;
    let mut cache = ExpansionCache::new();
    let total: usize = axes.iter().map(|(_, v)| v.len()).product();
    let mut out = Vec::with_capacity(total);
    for n in 0..total {
        // Mixed-radix digits of n, the last axis fastest.
        let mut rest = n;
        let mut sets = vec![("", 0.0); axes.len()];
        for (slot, (key, values)) in sets.iter_mut().zip(axes).rev() {
            *slot = (*key, values[rest % values.len()]);
            rest /= values.len();
        }
        let e = evaluate(cfg, &sets, &mut cache)?;
        out.push(GridPoint {
            values: sets.iter().map(|(_, v)| *v).collect(),
            re: e.re,
            im: e.im,
            max_growth_rate: e.max_growth_rate,
            stable: e.stable,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A run checks its configuration once, before any point: an invalid one is refused as
    /// such, not as the first point's failure; a point's bad value names its key and value.
    #[test]
    fn the_base_is_checked_once_and_a_point_names_its_key() {
        let bad = NutateConfig::default()
            .with_overrides(&["satellite.damper.mass=-1".to_string()])
            .unwrap();
        let e = sweep_key(&bad, "satellite.spin_rate", &[7.0]).unwrap_err();
        assert!(matches!(e, VaryError::Base(_)), "{e}");
        let e = sweep_key(
            &NutateConfig::default(),
            "satellite.damper.mass",
            &[0.1, -1.0],
        )
        .unwrap_err();
        assert!(
            matches!(&e, VaryError::Config { key, value, .. }
                if key == "satellite.damper.mass" && value.to_bits() == (-1.0f64).to_bits()),
            "{e}"
        );
    }
}
