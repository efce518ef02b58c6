//! Eigen-analysis of a spacecraft of any topology ([`Vehicle`]): the whole linear model (no
//! transverse/spin split), cyclic coordinates reduced to their rates, modes labelled by
//! coordinate group, the nutation mode and the ε verdict.

use crate::analysis::{Mode, Verdict, make_mode, nutation_index, verdict};
use crate::eigen::{Solver, eigenpairs};
use crate::error::StabilityError;
use nutate_core::StateSpace;
use nutate_spacecraft::Vehicle;
use nutate_spacecraft::vehicle::cyclic_coordinates;
use serde::Serialize;

/// Settings of a vehicle analysis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VehicleOptions {
    /// Which eigen-solver.
    pub solver: Solver,
    /// The ε of the verdict (1/s): |Re λ| ≤ ε is neutral.
    pub epsilon: f64,
    /// Largest accepted eigen-residual ‖A v − λ v‖/(‖A‖ ‖v‖) before the second solver is used.
    pub residual_tolerance: f64,
}

impl Default for VehicleOptions {
    fn default() -> Self {
        Self {
            solver: Solver::Auto,
            epsilon: 1e-9,
            residual_tolerance: 1e-9,
        }
    }
}

/// The result of a vehicle analysis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VehicleReport {
    /// The vehicle's name.
    pub name: String,
    /// Every mode, by increasing |Im λ| (the positive-frequency member of a pair first), then
    /// by increasing Re λ.
    pub modes: Vec<Mode>,
    /// Index of the nutation mode in `modes`.
    pub nutation_mode: usize,
    /// The rigid vehicle's nutation frequency in inertial space H/√(I1 I2) (rad/s).
    pub inertial_nutation_frequency: f64,
    /// The same frequency as seen in bus axes, |H/√(I1 I2) − Ω_bus| (rad/s): what the
    /// nutation mode's |Im λ| is compared with.
    pub bus_nutation_frequency: f64,
    /// The verdict.
    pub verdict: Verdict,
    /// Solver used.
    pub solver: String,
    /// Largest eigen-residual.
    pub max_residual: f64,
    /// Names of the state variables (rates, then the non-cyclic displacements).
    pub state_names: Vec<String>,
    /// The coordinates found cyclic (only their rates are states).
    pub cyclic: Vec<String>,
}

impl VehicleReport {
    /// The nutation mode.
    #[must_use]
    pub fn nutation(&self) -> &Mode {
        &self.modes[self.nutation_mode]
    }
}

/// The reduced state system of a vehicle's linear model (cyclic coordinates as rates only)
/// and the names of the cyclic coordinates.
///
/// # Errors
/// Assembly failures; a singular mass matrix.
pub fn vehicle_state_space(v: &Vehicle) -> Result<(StateSpace, Vec<String>), StabilityError> {
    let lin = v.linearize()?;
    let cyclic = cyclic_coordinates(&lin.model);
    let names: Vec<String> = lin
        .model
        .coordinates
        .iter()
        .zip(&cyclic)
        .filter(|(_, c)| **c)
        .map(|(x, _)| x.name.clone())
        .collect();
    let sys = lin.model.state_space(|c| names.contains(&c.name))?;
    Ok((sys, names))
}

/// Eigen-analysis of a vehicle.
///
/// # Errors
/// Description, assembly, reduction, eigen-solver or nutation-identification failures.
pub fn analyze_vehicle(
    v: &Vehicle,
    opts: &VehicleOptions,
) -> Result<VehicleReport, StabilityError> {
    let (sys, cyclic) = vehicle_state_space(v)?;
    let pairs = eigenpairs(&sys.a, opts.solver, opts.residual_tolerance)?;
    let mut modes: Vec<Mode> = pairs
        .values
        .iter()
        .zip(&pairs.vectors)
        .map(|(l, x)| make_mode(&sys, *l, x))
        .collect();
    modes.sort_by(|a, b| {
        a.im.abs()
            .total_cmp(&b.im.abs())
            .then(b.im.total_cmp(&a.im))
            .then(a.re.total_cmp(&b.re))
    });
    let inertial = v.inertial_nutation_frequency()?;
    let seen = (inertial - v.bus.spin_rate).abs();
    let nutation_mode = nutation_index(&modes, seen)?;
    Ok(VehicleReport {
        name: v.name.clone(),
        verdict: verdict(&modes, opts.epsilon),
        modes,
        nutation_mode,
        inertial_nutation_frequency: inertial,
        bus_nutation_frequency: seen,
        solver: pairs.solver.to_string(),
        max_residual: pairs.max_residual,
        state_names: sys.state_names(),
        cyclic,
    })
}
