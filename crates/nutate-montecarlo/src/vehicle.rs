//! A run on a spacecraft of any topology ([`Vehicle`], the `[vehicle]` section of a
//! configuration): uncertain keys `vehicle.…` (the keys `--set` takes, e.g.
//! `vehicle.dampers.0.pendulum.damping_coefficient`, `vehicle.rotors.0.spin_rate`,
//! `vehicle.bus.inertia.0.0`), each sample the nominal vehicle's JSON tree with the drawn
//! values set, read back, checked as every description is checked ([`Vehicle::validate`]),
//! and analysed by [`nutate_stability::analyze_vehicle`].
//!
//! Each worker thread keeps one [`ExpansionCache`] for the parts of the vehicle that a sample
//! does not change; the cache changes no number (`analyze_vehicle_reusing` gives the report of
//! a fresh analysis bit for bit), so results still depend on (seed, index) alone.

use crate::config::MonteCarloConfig;
use crate::draws::Draws;
use crate::error::{MonteCarloError, SampleProblem};
use crate::run::SamplePlan;
use crate::samples::{Evaluation, Outcome, Progress, Samples};
use nutate_lagrange::ExpansionCache;
use nutate_spacecraft::Vehicle;
use nutate_stability::{VehicleOptions, analyze_vehicle_reusing};
use serde::Deserialize;
use serde_json::Value;

/// The top-level field of the tree that keys start with.
const ROOT: &str = "vehicle";

/// A run on a [`Vehicle`], ready to evaluate samples.
///
/// ```
/// use nutate_montecarlo::{MonteCarloConfig, SamplePlan, Uncertain, VehiclePlan, no_progress};
/// use nutate_spacecraft::vehicle::{Bus, Vehicle};
/// use nutate_stability::VehicleOptions;
///
/// // A rigid body spinning about its major axis (I3 = 30 kg m²): neutrally stable (no Re λ
/// // above ε) for every drawn transverse moment I1 below I3.
/// let v = Vehicle {
///     bus: Bus {
///         mass: 100.0,
///         inertia: [[20.0, 0.0, 0.0], [0.0, 20.0, 0.0], [0.0, 0.0, 30.0]],
///         spin_rate: 1.0,
///         ..Bus::default()
///     },
///     ..Vehicle::default()
/// };
/// let cfg = MonteCarloConfig {
///     parameters: vec![Uncertain::uniform("vehicle.bus.inertia.0.0", 18.0, 22.0)],
///     ..MonteCarloConfig::default()
/// };
/// let plan = VehiclePlan::new(&v, &cfg, VehicleOptions::default())?;
/// let samples = plan.run(0, 4, &no_progress)?;
/// assert!(samples.evaluations.iter().all(|e| e.outcome.unwrap().stable));
/// # Ok::<(), nutate_montecarlo::MonteCarloError>(())
/// ```
#[derive(Debug, Clone)]
pub struct VehiclePlan {
    draws: Draws,
    options: VehicleOptions,
}

impl VehiclePlan {
    /// Checks the section and resolves every key (`vehicle.…`) against the nominal vehicle
    /// `base` (modal files already loaded: their data are part of the description).
    ///
    /// # Errors
    /// The first problem of the section, an empty parameter list, a key that names no number,
    /// a distribution without its centre, or a nominal vehicle that is not a valid
    /// description.
    pub fn new(
        base: &Vehicle,
        cfg: &MonteCarloConfig,
        options: VehicleOptions,
    ) -> Result<Self, MonteCarloError> {
        base.check()
            .map_err(|e| MonteCarloError::Nominal(Box::new(e.into())))?;
        let vehicle = serde_json::to_value(base).map_err(|e| MonteCarloError::Key {
            index: 0,
            key: String::new(),
            reason: format!("the vehicle does not serialise: {e}"),
        })?;
        let mut tree = serde_json::Map::new();
        tree.insert(ROOT.into(), vehicle);
        let draws = Draws::new(Value::Object(tree), cfg, &[ROOT])?;
        Ok(Self { draws, options })
    }

    /// The vehicle of a sample with the drawn `values`, checked as a description.
    ///
    /// # Errors
    /// [`SampleProblem::Type`] if a value does not fit its field (a non-finite value, a
    /// fraction where a count is expected); [`SampleProblem::Physics`] with the first
    /// problem of [`Vehicle::validate`] (it names the field and the value).
    pub fn description(&self, values: &[f64]) -> Result<Vehicle, SampleProblem> {
        read(self.draws.tree_with(values)?)
    }

    fn outcome(
        &self,
        v: &Vehicle,
        cache: &mut ExpansionCache,
    ) -> Result<Outcome, nutate_stability::StabilityError> {
        let rep = analyze_vehicle_reusing(v, &self.options, cache)?;
        Ok(Outcome::of(rep.nutation(), &rep.verdict))
    }

    /// Draws and evaluates sample `index`.
    ///
    /// # Errors
    /// An invalid sample (with `invalid_samples = "error"`) or a failed eigen-analysis.
    pub fn evaluate(&self, index: u64) -> Result<Evaluation, MonteCarloError> {
        self.evaluate_with(index, &mut ExpansionCache::new())
    }

    fn evaluate_with(
        &self,
        index: u64,
        cache: &mut ExpansionCache,
    ) -> Result<Evaluation, MonteCarloError> {
        let values = self.draws.draw(index);
        let described = self.description(&values);
        self.draws
            .evaluation(index, values, described, |v| self.outcome(&v, cache))
    }
}

/// The vehicle of a plan's tree `{"vehicle": …}`, checked as a description.
fn read(tree: Value) -> Result<Vehicle, SampleProblem> {
    let vehicle = match tree {
        Value::Object(mut map) => map.remove(ROOT).unwrap_or(Value::Null),
        other => other,
    };
    let v = Vehicle::deserialize(vehicle).map_err(|e| SampleProblem::Type(e.to_string()))?;
    v.check()?;
    Ok(v)
}

/// Each worker thread keeps one expansion cache.
impl SamplePlan for VehiclePlan {
    fn draws(&self) -> &Draws {
        &self.draws
    }

    /// The nominal vehicle (nothing drawn), read back and analysed as every sample is.
    fn nominal(&self) -> Result<Outcome, MonteCarloError> {
        let v = read(self.draws.tree.clone()).map_err(|e| MonteCarloError::InvalidSample {
            index: 0,
            values: "the nominal vehicle, nothing drawn".into(),
            source: Box::new(e),
        })?;
        self.outcome(&v, &mut ExpansionCache::new())
            .map_err(|e| MonteCarloError::Nominal(Box::new(e)))
    }

    fn run(
        &self,
        start: u64,
        count: usize,
        progress: Progress<'_>,
    ) -> Result<Samples, MonteCarloError> {
        self.draws
            .run(start, count, progress, ExpansionCache::new, |cache, k| {
                self.evaluate_with(k, cache)
            })
    }
}
