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

/// One step of a mode-convergence study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConvergenceStep {
    /// Retained modes per class of each FRUSA appendage, and the first this many modes (by
    /// frequency) of each modal appendage.
    pub modes_per_appendage: usize,
    /// Appendage modes in the model at this step.
    pub total_modes: usize,
    /// Re N (1/s).
    pub re: f64,
    /// Im N (rad/s).
    pub im: f64,
    /// |N_k − N_{k−1}| / |N_k| (none at the first step).
    pub change: Option<f64>,
}

/// The vehicle with its flexible appendages truncated to `k` modes: a FRUSA appendage keeps
/// `min(k, 20)` modes per class (a class it leaves out stays out), a modal appendage its `k`
/// lowest-frequency modes (with their spin integrals and damping ratios).
#[must_use]
pub fn truncated(v: &Vehicle, k: usize) -> Vehicle {
    use nutate_spacecraft::vehicle::AppendageModel;
    let mut w = v.clone();
    for a in &mut w.appendages {
        match &mut a.model {
            AppendageModel::Frusa { modes, .. } => {
                for m in modes.iter_mut().filter(|m| **m > 0) {
                    *m = k.min(20);
                }
                if a.damping_ratios.len() > 1 {
                    a.damping_ratios.truncate(1);
                }
            }
            AppendageModel::Modal { data } => {
                let mut order: Vec<usize> = (0..data.modes.len()).collect();
                order.sort_by(|&i, &j| data.modes[i].frequency.total_cmp(&data.modes[j].frequency));
                order.truncate(k);
                order.sort_unstable();
                let n = data.modes.len();
                if let Some(si) = &mut data.spin_integrals {
                    si.shape_products = order
                        .iter()
                        .flat_map(|&i| order.iter().map(move |&j| (i, j)))
                        .map(|(i, j)| si.shape_products[i * n + j])
                        .collect();
                    si.shape_moments = order.iter().map(|&i| si.shape_moments[i]).collect();
                }
                data.modes = order.iter().map(|&i| data.modes[i].clone()).collect();
                if a.damping_ratios.len() == n {
                    a.damping_ratios = order.iter().map(|&i| a.damping_ratios[i]).collect();
                }
            }
            _ => {}
        }
    }
    w
}

/// The nutation eigenvalue for 1, 2, …, `max_modes` modes per appendage ([`truncated`]), with
/// the relative change per step: how many appendage modes the answer needs (the
/// hybrid-coordinate model converges slowly with truncation).
///
/// # Errors
/// As [`analyze_vehicle`] at any step.
pub fn mode_convergence(
    v: &Vehicle,
    max_modes: usize,
    opts: &VehicleOptions,
) -> Result<Vec<ConvergenceStep>, StabilityError> {
    let mut out: Vec<ConvergenceStep> = Vec::with_capacity(max_modes);
    for k in 1..=max_modes {
        let w = truncated(v, k);
        let rep = analyze_vehicle(&w, opts)?;
        let n = rep.nutation();
        let total_modes = nutate_spacecraft::vehicle::appendage_mode_count(&w)?;
        let change = out.last().map(|p: &ConvergenceStep| {
            let (dr, di) = (n.re - p.re, n.im - p.im);
            dr.hypot(di) / n.re.hypot(n.im)
        });
        out.push(ConvergenceStep {
            modes_per_appendage: k,
            total_modes,
            re: n.re,
            im: n.im,
            change,
        });
    }
    Ok(out)
}
