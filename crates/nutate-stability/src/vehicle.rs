//! Eigen-analysis of a spacecraft of any topology ([`Vehicle`]): the whole linear model (no
//! transverse/spin split), cyclic coordinates reduced to their rates, modes labelled by
//! coordinate group, the nutation mode and the ε verdict.

use crate::analysis::{Mode, Verdict, make_mode, nutation_index, verdict};
use crate::eigen::{Solver, eigenpairs};
use crate::error::StabilityError;
use nutate_core::StateSpace;
use nutate_lagrange::ExpansionCache;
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

impl VehicleOptions {
    /// The options every vehicle command uses: `solver`, with the ε (1/s) and the residual
    /// tolerance of the configuration's analysis settings (`satellite.analysis`).
    #[must_use]
    pub fn from_config(analysis: &nutate_spacecraft::AnalysisConfig, solver: Solver) -> Self {
        Self {
            solver,
            epsilon: analysis.epsilon,
            residual_tolerance: analysis.residual_tolerance,
        }
    }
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
    state_space_of(v, None)
}

fn state_space_of(
    v: &Vehicle,
    cache: Option<&mut ExpansionCache>,
) -> Result<(StateSpace, Vec<String>), StabilityError> {
    let lin = match cache {
        Some(c) => v.linearize_reusing(c)?,
        None => v.linearize()?,
    };
    let names = cyclic_names(&lin.model);
    let sys = lin.model.state_space(|c| names.contains(&c.name))?;
    Ok((sys, names))
}

/// The names of the coordinates of a vehicle's linear model that the analysis keeps as rates
/// only: those whose value enters no force ([`cyclic_coordinates`]), in model order.
#[must_use]
pub fn cyclic_names(model: &nutate_core::LinearModel) -> Vec<String> {
    model
        .coordinates
        .iter()
        .zip(cyclic_coordinates(model))
        .filter(|(_, c)| *c)
        .map(|(x, _)| x.name.clone())
        .collect()
}

/// Eigen-analysis of a vehicle.
///
/// # Errors
/// Description, assembly, reduction, eigen-solver or nutation-identification failures.
pub fn analyze_vehicle(
    v: &Vehicle,
    opts: &VehicleOptions,
) -> Result<VehicleReport, StabilityError> {
    report_of(v, opts, None)
}

/// [`analyze_vehicle`] re-evaluated from what `cache` recorded at an earlier call
/// ([`Vehicle::linearize_reusing`]): the same report to rounding, independent of the points
/// visited before, for sweeps over a few fields of one vehicle.
///
/// # Errors
/// As [`analyze_vehicle`].
pub fn analyze_vehicle_reusing(
    v: &Vehicle,
    opts: &VehicleOptions,
    cache: &mut ExpansionCache,
) -> Result<VehicleReport, StabilityError> {
    report_of(v, opts, Some(cache))
}

fn report_of(
    v: &Vehicle,
    opts: &VehicleOptions,
    cache: Option<&mut ExpansionCache>,
) -> Result<VehicleReport, StabilityError> {
    let (sys, cyclic) = state_space_of(v, cache)?;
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

/// The nutation eigenvalue of one truncated model and its distance from the previous step
/// and from the reference.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TruncatedNutation {
    /// Appendage modes in the model (residual modes included).
    pub total_modes: usize,
    /// Re N (1/s).
    pub re: f64,
    /// Im N (rad/s).
    pub im: f64,
    /// |N_k − N_{k−1}| / |N_k| (none at the first step).
    pub change: Option<f64>,
    /// |Re N − Re N_ref| / |Re N_ref| against [`ModeConvergence::reference`] (none without
    /// a reference, or when Re N_ref = 0).
    pub re_error: Option<f64>,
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
    /// |Re N − Re N_ref| / |Re N_ref| against the reference (none without one).
    pub re_error: Option<f64>,
    /// The same truncation with the residual flexibility of the modes left out
    /// ([`truncated_with_residual`]); equal to the plain step where nothing is left out.
    pub residual: TruncatedNutation,
}

/// The nutation eigenvalue with every mode available: FRUSA appendages at
/// `FRUSA_REFERENCE_MODES` (20) per retained class, modal appendages with all their modes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConvergenceReference {
    /// Modes per class of the FRUSA appendages (20), or the most modes of any modal one.
    pub modes_per_appendage: usize,
    /// Appendage modes in the model.
    pub total_modes: usize,
    /// Re N (1/s).
    pub re: f64,
    /// Im N (rad/s).
    pub im: f64,
}

/// A mode-convergence study: the steps and the reference they converge to.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeConvergence {
    /// One step per number of modes retained.
    pub steps: Vec<ConvergenceStep>,
    /// The all-modes answer.
    pub reference: ConvergenceReference,
}

/// The vehicle with its flexible appendages truncated to `k` modes: a FRUSA appendage keeps
/// `min(k, 20)` modes per class (a class it leaves out stays out), a modal appendage its `k`
/// lowest-frequency modes (with their spin integrals and damping ratios). Any residual
/// flexibility of the description is switched off: this is the plain truncation.
#[must_use]
pub fn truncated(v: &Vehicle, k: usize) -> Vehicle {
    use nutate_spacecraft::vehicle::AppendageModel;
    let mut w = v.clone();
    for a in &mut w.appendages {
        a.residual_flexibility = false;
        a.retained_modes = None;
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
                let order = lowest_modes(&data.modes, k);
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

/// Indices of the `k` lowest-frequency modes, in the modes' order.
fn lowest_modes(modes: &[nutate_core::AppendageMode], k: usize) -> Vec<usize> {
    let mut order: Vec<usize> = (0..modes.len()).collect();
    order.sort_by(|&i, &j| modes[i].frequency.total_cmp(&modes[j].frequency));
    order.truncate(k);
    order.sort_unstable();
    order
}

/// The truncation of [`truncated`] with the residual flexibility (static correction) of the
/// modes it leaves out: a FRUSA appendage keeps `min(k, 20)` modes per class and corrects
/// for the rest of its 20 per class, a modal appendage keeps its `k` lowest modes
/// (`retained_modes`) and corrects for the others; an appendage with nothing left out is as
/// in [`truncated`]. Per-mode damping ratios of a modal appendage follow its kept modes (the
/// residual modes are undamped, see `nutate-spacecraft`).
#[must_use]
pub fn truncated_with_residual(v: &Vehicle, k: usize) -> Vehicle {
    use nutate_spacecraft::vehicle::{AppendageModel, FRUSA_REFERENCE_MODES};
    let mut w = v.clone();
    for a in &mut w.appendages {
        a.residual_flexibility = false;
        a.retained_modes = None;
        match &mut a.model {
            AppendageModel::Frusa { modes, .. } => {
                let keep = k.min(FRUSA_REFERENCE_MODES);
                for m in modes.iter_mut().filter(|m| **m > 0) {
                    *m = keep;
                }
                a.residual_flexibility =
                    modes.iter().any(|m| *m > 0) && keep < FRUSA_REFERENCE_MODES;
                if a.damping_ratios.len() > 1 {
                    a.damping_ratios.truncate(1);
                }
            }
            AppendageModel::Modal { data } => {
                let n = data.modes.len();
                if k < n {
                    a.retained_modes = Some(k);
                    a.residual_flexibility = true;
                    if a.damping_ratios.len() == n {
                        let order = lowest_modes(&data.modes, k);
                        a.damping_ratios = order.iter().map(|&i| a.damping_ratios[i]).collect();
                    }
                }
            }
            _ => {}
        }
    }
    w
}

/// The vehicle with every mode available ([`ConvergenceReference`]) and its modes per
/// appendage.
fn reference_vehicle(v: &Vehicle) -> (Vehicle, usize) {
    use nutate_spacecraft::vehicle::{AppendageModel, FRUSA_REFERENCE_MODES};
    let mut most = 0;
    for a in &v.appendages {
        match &a.model {
            AppendageModel::Frusa { .. } => most = most.max(FRUSA_REFERENCE_MODES),
            AppendageModel::Modal { data } => most = most.max(data.modes.len()),
            _ => {}
        }
    }
    (truncated(v, most), most)
}

/// The nutation eigenvalue of a vehicle and its appendage mode count.
fn nutation_of(v: &Vehicle, opts: &VehicleOptions) -> Result<(f64, f64, usize), StabilityError> {
    let rep = analyze_vehicle(v, opts)?;
    let n = rep.nutation();
    Ok((
        n.re,
        n.im,
        nutate_spacecraft::vehicle::appendage_mode_count(v)?,
    ))
}

/// The nutation eigenvalue for 1, 2, …, `max_modes` modes per appendage ([`truncated`]), with
/// the relative change per step, and beside it the same truncation with the residual
/// flexibility of the modes left out ([`truncated_with_residual`]): how many appendage
/// modes the answer needs (the hybrid-coordinate model converges slowly with truncation).
/// Without a reference (see [`mode_convergence_study`]) the errors are `None`.
///
/// # Errors
/// As [`analyze_vehicle`] at any step.
pub fn mode_convergence(
    v: &Vehicle,
    max_modes: usize,
    opts: &VehicleOptions,
) -> Result<Vec<ConvergenceStep>, StabilityError> {
    convergence_steps(v, max_modes, opts, None)
}

/// [`mode_convergence`] with the reference ([`ConvergenceReference`]: every mode available)
/// and each step's relative error in Re N against it.
///
/// # Errors
/// As [`analyze_vehicle`] at any step or for the reference.
pub fn mode_convergence_study(
    v: &Vehicle,
    max_modes: usize,
    opts: &VehicleOptions,
) -> Result<ModeConvergence, StabilityError> {
    let (rv, per) = reference_vehicle(v);
    let (re, im, total_modes) = nutation_of(&rv, opts)?;
    let steps = convergence_steps(v, max_modes, opts, Some(re))?;
    Ok(ModeConvergence {
        steps,
        reference: ConvergenceReference {
            modes_per_appendage: per,
            total_modes,
            re,
            im,
        },
    })
}

fn convergence_steps(
    v: &Vehicle,
    max_modes: usize,
    opts: &VehicleOptions,
    reference_re: Option<f64>,
) -> Result<Vec<ConvergenceStep>, StabilityError> {
    let change = |prev: Option<(f64, f64)>, re: f64, im: f64| {
        prev.map(|(pr, pi)| (re - pr).hypot(im - pi) / re.hypot(im))
    };
    let re_error = |re: f64| {
        reference_re
            .filter(|r| *r != 0.0)
            .map(|r| ((re - r) / r).abs())
    };
    let mut out: Vec<ConvergenceStep> = Vec::with_capacity(max_modes);
    for k in 1..=max_modes {
        let (re, im, total_modes) = nutation_of(&truncated(v, k), opts)?;
        let (rre, rim, rtotal) = nutation_of(&truncated_with_residual(v, k), opts)?;
        let prev = out.last();
        out.push(ConvergenceStep {
            modes_per_appendage: k,
            total_modes,
            re,
            im,
            change: change(prev.map(|p| (p.re, p.im)), re, im),
            re_error: re_error(re),
            residual: TruncatedNutation {
                total_modes: rtotal,
                re: rre,
                im: rim,
                change: change(prev.map(|p| (p.residual.re, p.residual.im)), rre, rim),
                re_error: re_error(rre),
            },
        });
    }
    Ok(out)
}
