//! `nutate eigen`, `nutate boundary` and `nutate sweep` on a `[vehicle]` description as
//! functions: the one implementation behind the command line (`src/cli/stability.rs`,
//! `src/cli/vehicle.rs`) and the Python package. What the paper satellite's options mean for
//! a vehicle, and which are refused, is [`crate::api::vehicle`]'s; each point of a search or a
//! grid is the configuration with a dotted key set, validated and analysed
//! ([`crate::api::vary`]).
//!
//! The searches and grids take the whole configuration (each point is it with a key set) and
//! refuse one without a `[vehicle]` ([`VaryError::NoVehicle`]).
//!
//! ```
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/spacecraft/single_spin_sink.toml");
//! let cfg = nutate::api::load_checked(Some(path.as_ref()), &[])?;
//! let v = cfg.vehicle.as_ref().expect("the example is a [vehicle]");
//! let solver = nutate::stability::Solver::Auto;
//! let rep = nutate::api::vehicle_stability::eigen(v, &cfg.satellite.analysis, solver)?;
//! assert!(rep.verdict.is_stable()); // the damper on the major axis: the nutation decays
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use crate::api::vary::{
    BandSearch, GridPoint, KeyBand, VaryError, band_key, grid_keys, with_value,
};
use crate::api::vehicle::{damper_key, ratio_refusal, spin_key};
use crate::config::NutateConfig;
use nutate_spacecraft::{AnalysisConfig, Vehicle};
use nutate_stability::boundary::BoundaryOptions;
use nutate_stability::eigen::Solver;
use nutate_stability::{StabilityError, VehicleOptions, VehicleReport, analyze_vehicle};

/// A value given for an option: SI, with its text as given (messages quote the text, as the
/// command line's user typed it: `"54 rpm"`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Given<'a> {
    /// The value (SI).
    pub value: f64,
    /// Its text as given.
    pub text: &'a str,
}

/// The configuration's vehicle, or [`VaryError::NoVehicle`] naming `command`.
fn vehicle_of<'a>(cfg: &'a NutateConfig, command: &str) -> Result<&'a Vehicle, VaryError> {
    cfg.vehicle.as_ref().ok_or_else(|| VaryError::NoVehicle {
        command: command.into(),
    })
}

/// The eigen-analysis of a vehicle (`nutate eigen` on a `[vehicle]`): the whole model
/// through nutate-lagrange, with `solver` and the ε (1/s) and residual tolerance of
/// `analysis` (the configuration's `satellite.analysis`, as every vehicle command uses them).
///
/// # Errors
/// Description, assembly, reduction, eigen-solver or nutation-identification failures.
pub fn eigen(
    v: &Vehicle,
    analysis: &AnalysisConfig,
    solver: Solver,
) -> Result<VehicleReport, StabilityError> {
    analyze_vehicle(v, &VehicleOptions::from_config(analysis, solver))
}

/// The band of one pendulum damper's c_d and the damper's name (`vehicle.dampers[].name`).
#[derive(Debug, Clone, PartialEq)]
pub struct DamperBand {
    /// The damper whose c_d was varied.
    pub damper: String,
    /// The band (c_d in N·s/m, growth rates in 1/s).
    pub band: KeyBand,
}

/// `nutate boundary cd` on the configuration's vehicle: the band of c_d (N·s/m) of the
/// pendulum damper `damper` (`None`: the only one) over which the nutation family decays,
/// searched over the paper band's range (`BoundaryOptions::default()`, 1e-9 … 1e4 lbf·s/ft)
/// from the damper's configured c_d, each end to the paper band's relative tolerance; `spin`
/// (rad/s) sets the vehicle's spin rate first ([`spin_key`]). `ratio` (the paper's inertia
/// ratio) is refused with the keys to vary instead.
///
/// # Errors
/// [`VaryError::NoVehicle`]; [`VaryError::NotForVehicle`] for `ratio` or for a spin rate of
/// a vehicle with several rotors; [`VaryError::Damper`]; [`VaryError::Argument`] when the
/// configuration with `spin` is invalid; the search's failures.
pub fn boundary_cd(
    cfg: &NutateConfig,
    damper: Option<&str>,
    ratio: Option<f64>,
    spin: Option<Given<'_>>,
) -> Result<DamperBand, VaryError> {
    let v = vehicle_of(cfg, "boundary cd")?;
    if let Some(r) = ratio {
        return Err(ratio_refusal(v, "--ratio", &r.to_string()));
    }
    let (key, name) = damper_key(v, damper)?;
    let spun = match spin {
        Some(w) => {
            let key = spin_key(v, "--spin", w.text)?;
            Some(
                with_value(cfg, &key, w.value).map_err(|e| VaryError::Argument {
                    option: "--spin".into(),
                    value: w.text.into(),
                    source: Box::new(e),
                })?,
            )
        }
        None => None,
    };
    let cfg = spun.as_ref().unwrap_or(cfg);
    // The search starts at the damper's c_d of the configuration searched (spin applied).
    let start = cfg
        .vehicle
        .as_ref()
        .and_then(|v| v.dampers.iter().find(|d| d.name == name))
        .map_or(0.0, |d| d.pendulum.damping_coefficient);
    let b = BoundaryOptions::default();
    let search = BandSearch {
        min: b.cd_min,
        max: b.cd_max,
        start,
        threshold: b.threshold,
        ln_tolerance: b.cd_rel_tol,
    };
    let band = band_key(cfg, &key, &search)?;
    Ok(DamperBand { damper: name, band })
}

/// One axis of a vehicle's sweep: a dotted key and its values (SI).
pub type Axis = (String, Vec<f64>);

/// The axes of `nutate sweep` on the configuration's vehicle, outermost first: `spins`
/// (rad/s) on the vehicle's spin rate ([`spin_key`]), then `cds` (N·s/m) on the c_d of the
/// pendulum damper `damper` (`None`: the only one; checked when given, even without `cds`).
/// `ratios` (the text of an inertia-ratio list) is refused with the keys to vary instead.
/// Without spins and cds: no axis, the configured point alone.
///
/// # Errors
/// [`VaryError::NoVehicle`]; [`VaryError::NotForVehicle`] for `ratios` or for spins of a
/// vehicle with several rotors; [`VaryError::Damper`].
pub fn sweep_axes(
    cfg: &NutateConfig,
    ratios: Option<&str>,
    spins: Option<(Vec<f64>, &str)>,
    cds: Option<Vec<f64>>,
    damper: Option<&str>,
) -> Result<Vec<Axis>, VaryError> {
    let v = vehicle_of(cfg, "sweep")?;
    if let Some(r) = ratios {
        return Err(ratio_refusal(v, "--ratios", r));
    }
    let mut axes = Vec::new();
    if let Some((values, text)) = spins {
        axes.push((spin_key(v, "--spins", text)?, values));
    }
    // The damper is checked even without cds: a wrong name is an error, not ignored.
    let damper = if cds.is_some() || damper.is_some() {
        Some(damper_key(v, damper)?)
    } else {
        None
    };
    if let (Some(values), Some((key, _))) = (cds, damper) {
        axes.push((key, values));
    }
    Ok(axes)
}

/// `nutate sweep` on the configuration's vehicle: the nutation eigenvalue on the grid of
/// `axes` ([`sweep_axes`]; the last axis fastest), one expansion cache for the run
/// ([`grid_keys`]).
///
/// # Errors
/// [`VaryError::NoVehicle`]; the first point's failure.
pub fn sweep(cfg: &NutateConfig, axes: &[Axis]) -> Result<Vec<GridPoint>, VaryError> {
    vehicle_of(cfg, "sweep")?;
    let refs: Vec<(&str, &[f64])> = axes
        .iter()
        .map(|(k, x)| (k.as_str(), x.as_slice()))
        .collect();
    grid_keys(cfg, &refs)
}
