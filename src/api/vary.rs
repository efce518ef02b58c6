//! Any numeric configuration value varied by its dotted key (`satellite.damper.mass`,
//! `vehicle.dampers.0.pendulum.damping_coefficient`, `vehicle.rotors.1.spin_rate`, …): the
//! nutation eigenvalue along a list of values, and the value at which the nutation's growth
//! rate crosses ε. Each point is the configuration with `key=value` applied as `--set` applies
//! it and validated as every command validates, then analysed — the paper's satellite, or the
//! `[vehicle]` when the configuration has one.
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
use nutate_roots::{Options, RootError, try_brent};
use nutate_stability::{
    AnalysisOptions, StabilityError, VehicleOptions, analyze, analyze_vehicle_reusing,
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
    let wrap = |source: ConfigError| VaryError::Config {
        key: key.into(),
        value,
        source: Box::new(source),
    };
    cfg.clone()
        .with_overrides(&[format!("{key}={value:?}")])
        .map_err(wrap)?
        .checked()
        .map_err(wrap)
}

/// The nutation eigenvalue of `cfg` with `key = value`.
///
/// # Errors
/// [`VaryError::Config`], [`VaryError::Analysis`].
pub fn nutation_at(cfg: &NutateConfig, key: &str, value: f64) -> Result<KeyPoint, VaryError> {
    nutation_reusing(cfg, key, value, &mut ExpansionCache::new())
}

/// [`nutation_at`], a vehicle's unchanged parts taken from `cache` (the same numbers bit for
/// bit: see `System::linearize_reusing`).
fn nutation_reusing(
    cfg: &NutateConfig,
    key: &str,
    value: f64,
    cache: &mut ExpansionCache,
) -> Result<KeyPoint, VaryError> {
    let c = with_value(cfg, key, value)?;
    let wrap = |source: StabilityError| VaryError::Analysis {
        key: key.into(),
        value,
        source: Box::new(source),
    };
    let (modes, omega_n, stable) = match &c.vehicle {
        Some(v) => {
            let a = &c.satellite.analysis;
            let opts = VehicleOptions {
                epsilon: a.epsilon,
                residual_tolerance: a.residual_tolerance,
                ..VehicleOptions::default()
            };
            let rep = analyze_vehicle_reusing(v, &opts, cache).map_err(wrap)?;
            let stable = rep.verdict.is_stable();
            (rep.modes, rep.bus_nutation_frequency, stable)
        }
        None => {
            let rep = analyze(&c.spacecraft(), &AnalysisOptions::default()).map_err(wrap)?;
            let stable = rep.verdict.is_stable();
            (rep.modes, rep.eq3_nutation_frequency, stable)
        }
    };
    let n = least_stable(&modes, omega_n).ok_or_else(|| VaryError::Analysis {
        key: key.into(),
        value,
        source: Box::new(StabilityError::NoNutationMode),
    })?;
    Ok(KeyPoint {
        value,
        re: n.re,
        im: n.im,
        stable,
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
