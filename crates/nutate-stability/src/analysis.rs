//! Mode labels, participation, the nutation mode and the stability verdict.
//!
//! **Participation.** For an eigenvector v of ẏ = A y the first n entries are the coordinate
//! rates q̇ (the displacement entries repeat them divided by λ). Mode k's participation in a
//! coordinate group g is p_g = Σ_{i∈g} M_ii |q̇_i|² / Σ_i M_ii |q̇_i|² — the share of the diagonal
//! kinetic energy — so that a light damper with large angles does not outweigh the body.
//!
//! **Nutation mode.** Among modes with Im λ > 0, the one with the largest nutation (α̇)
//! participation; within 10 % of that largest share the one whose frequency is closest to
//! Eq. 3's ω_N (ties arise for the two hybrid modes of a lightly damped tuned damper). The
//! slowest mode is often the fuel-relative one, so it is never used.
//!
//! **Verdict** (the paper's ε device): a mode is unstable if Re λ > ε, neutral if |Re λ| ≤ ε,
//! so that undamped "purely appendage" modes and the exact neutral co-rotating fuel mode are
//! not called unstable.

use crate::eigen::C64;
use crate::eigen::{Solver, eigenpairs};
use crate::error::StabilityError;
use nutate_core::StateSpace;
use nutate_spacecraft::{
    AssemblyKind, DecouplingReport, Satellite, Spacecraft, Transverse, groups,
};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One eigenmode (the member of a conjugate pair with Im λ ≥ 0 is reported for both).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Re λ, the growth rate [1/s] (negative: decaying).
    pub re: f64,
    /// Im λ [rad/s].
    pub im: f64,
    /// |Im λ| [rad/s].
    pub frequency: f64,
    /// Decay time −1/Re λ \[s\] (negative for a growing mode, infinite for a neutral one).
    pub decay_time: f64,
    /// Coordinate group with the largest participation (`nutation`, `damper`, `fuel`,
    /// `appendage`).
    pub label: String,
    /// Participation by coordinate group (fractions summing to 1).
    pub participation: BTreeMap<String, f64>,
}

/// The stability verdict with the paper's ε device.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verdict {
    /// ε [1/s].
    pub epsilon: f64,
    /// Largest Re λ over all modes [1/s].
    pub max_growth_rate: f64,
    /// Modes with Re λ > ε.
    pub unstable_modes: Vec<usize>,
    /// Modes with |Re λ| ≤ ε.
    pub neutral_modes: Vec<usize>,
}

impl Verdict {
    /// No mode has Re λ > ε.
    #[must_use]
    pub fn is_stable(&self) -> bool {
        self.unstable_modes.is_empty()
    }
}

/// The result of one eigen-analysis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EigenReport {
    /// Every mode, by increasing |Im λ| (the positive-frequency member of a pair first), then
    /// by increasing Re λ.
    pub modes: Vec<Mode>,
    /// Index of the nutation mode in `modes`.
    pub nutation_mode: usize,
    /// Eq. 3's rigid nutation frequency ω_N = I_s ω_s/√(I1 I2) [rad/s].
    pub eq3_nutation_frequency: f64,
    /// Inertia ratio R.
    pub inertia_ratio: f64,
    /// Rotor spin rate [rad/s].
    pub spin_rate: f64,
    /// The verdict.
    pub verdict: Verdict,
    /// Solver used and its largest residual.
    pub solver: String,
    /// Largest eigen-residual.
    pub max_residual: f64,
    /// Names of the state variables (rates then retained displacements).
    pub state_names: Vec<String>,
    /// The decoupling report (inertia products of the resolved satellite).
    pub decoupling: DecouplingReport,
    /// The Lagrange builder's group-coupling analysis, when the model came from it.
    pub builder_coupling: Option<nutate_lagrange::CouplingReport>,
    /// Which assembly produced the model (`"lagrange"` or `"reference"`).
    pub assembly: AssemblyKind,
}

impl EigenReport {
    /// The nutation eigenvalue N.
    #[must_use]
    pub fn nutation(&self) -> &Mode {
        &self.modes[self.nutation_mode]
    }
}

/// Participation by coordinate group of an eigenvector of a reduced state system.
#[must_use]
pub fn participation(sys: &StateSpace, v: &[C64]) -> BTreeMap<String, f64> {
    let mut p: BTreeMap<String, f64> = BTreeMap::new();
    let mut total = 0.0;
    for i in 0..sys.dof {
        let e = sys.mass_diagonal[i] * v[i].norm_sqr();
        let group = &sys.coordinates[i].group;
        // The group's name is copied only the first time it is met.
        match p.get_mut(group) {
            Some(x) => *x += e,
            None => {
                p.insert(group.clone(), 0.0 + e);
            }
        }
        total += e;
    }
    if total > 0.0 {
        for x in p.values_mut() {
            *x /= total;
        }
    }
    p
}

/// The nutation (α̇) share of an eigenvector of a reduced state system: the nutation group's
/// entry of [`participation`], without building the map (it is evaluated at every step of a
/// tracked boundary search).
#[must_use]
pub fn nutation_share(sys: &StateSpace, v: &[C64]) -> f64 {
    let (mut nutation, mut total) = (0.0, 0.0);
    for i in 0..sys.dof {
        let e = sys.mass_diagonal[i] * v[i].norm_sqr();
        if sys.coordinates[i].group == groups::NUTATION {
            nutation += e;
        }
        total += e;
    }
    if total > 0.0 { nutation / total } else { 0.0 }
}

pub(crate) fn make_mode(sys: &StateSpace, l: C64, v: &[C64]) -> Mode {
    let participation = participation(sys, v);
    let label = participation
        .iter()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map_or_else(|| groups::NUTATION.to_string(), |(g, _)| g.clone());
    Mode {
        re: l.re,
        im: l.im,
        frequency: l.im.abs(),
        decay_time: if l.re == 0.0 {
            f64::INFINITY
        } else {
            -1.0 / l.re
        },
        label,
        participation,
    }
}

/// A mode's nutation (α̇) share.
fn share(m: &Mode) -> f64 {
    m.participation
        .get(groups::NUTATION)
        .copied()
        .unwrap_or(0.0)
}

/// The largest nutation share among the oscillatory modes (Im λ > 0).
fn best_share(modes: &[Mode]) -> f64 {
    modes
        .iter()
        .filter(|m| m.im > 0.0)
        .map(share)
        .fold(0.0, f64::max)
}

/// The nutation mode's index among `modes`, relative to the expected frequency `omega_n`.
///
/// # Errors
/// [`StabilityError::NoNutationMode`] if no oscillatory mode has α̇ content.
pub fn nutation_index(modes: &[Mode], omega_n: f64) -> Result<usize, StabilityError> {
    let best = best_share(modes);
    if best.is_nan() || best <= 0.0 {
        return Err(StabilityError::NoNutationMode);
    }
    let dist = |m: &Mode| (m.frequency / omega_n).ln().abs();
    modes
        .iter()
        .enumerate()
        .filter(|(_, m)| m.im > 0.0 && share(m) >= 0.9 * best)
        .min_by(|a, b| dist(a.1).total_cmp(&dist(b.1)))
        .map(|(i, _)| i)
        .ok_or(StabilityError::NoNutationMode)
}

/// The nutation family: the oscillatory modes (Im λ > 0) whose nutation share is at least half
/// the largest and whose frequency is within a factor 2 of the rigid estimate `omega_n` — both
/// members of a tuned damper's hybrid pair, not the fuel, damper-only or (for a spinner) the
/// inertial coning modes. The largest Re λ over it is the growth rate whose sign change is a
/// stability boundary.
#[must_use]
pub fn nutation_family(modes: &[Mode], omega_n: f64) -> Vec<usize> {
    let best = best_share(modes);
    (0..modes.len())
        .filter(|&i| {
            let m = &modes[i];
            m.im > 0.0
                && share(m) >= 0.5 * best
                && (m.frequency / omega_n).ln().abs() <= std::f64::consts::LN_2
        })
        .collect()
}

/// The ε verdict over all modes.
#[must_use]
pub fn verdict(modes: &[Mode], epsilon: f64) -> Verdict {
    Verdict {
        epsilon,
        max_growth_rate: modes.iter().map(|m| m.re).fold(f64::NEG_INFINITY, f64::max),
        unstable_modes: (0..modes.len())
            .filter(|&i| modes[i].re > epsilon)
            .collect(),
        neutral_modes: (0..modes.len())
            .filter(|&i| modes[i].re.abs() <= epsilon)
            .collect(),
    }
}

/// The reduced state system of a transverse model: the attitude angles α1, α2 (group
/// `nutation`) are cyclic, so only their rates are states.
///
/// # Errors
/// [`nutate_core::CoreError::NotCyclic`] or a singular mass matrix.
pub fn state_space(model: &nutate_core::LinearModel) -> Result<StateSpace, StabilityError> {
    Ok(model.state_space(|c| c.group == groups::NUTATION)?)
}

/// Eigen-analysis of an assembled transverse model of a resolved satellite.
///
/// # Errors
/// Reduction, eigen-solver or nutation-identification failures.
pub fn analyze_model(
    sat: &Satellite,
    transverse: &Transverse,
    solver: Solver,
) -> Result<EigenReport, StabilityError> {
    let sys = state_space(&transverse.model)?;
    let analysis = &sat.config().analysis;
    let pairs = eigenpairs(&sys.a, solver, analysis.residual_tolerance)?;
    let mut modes: Vec<Mode> = pairs
        .values
        .iter()
        .zip(&pairs.vectors)
        .map(|(l, v)| make_mode(&sys, *l, v))
        .collect();
    // A solver-independent order: by frequency, the positive-frequency member of a pair
    // first, then by growth rate.
    modes.sort_by(|a, b| {
        a.im.abs()
            .total_cmp(&b.im.abs())
            .then(b.im.total_cmp(&a.im))
            .then(a.re.total_cmp(&b.re))
    });
    let nutation_mode = nutation_index(&modes, sat.nutation_frequency)?;
    Ok(EigenReport {
        verdict: verdict(&modes, analysis.epsilon),
        modes,
        nutation_mode,
        eq3_nutation_frequency: sat.nutation_frequency,
        inertia_ratio: sat.inertia_ratio,
        spin_rate: sat.spin_rate,
        solver: pairs.solver.to_string(),
        max_residual: pairs.max_residual,
        state_names: sys.state_names(),
        decoupling: sat.decoupling.clone(),
        builder_coupling: transverse.builder_coupling.clone(),
        assembly: transverse.assembly,
    })
}

/// How [`analyze`] builds and solves the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct AnalysisOptions {
    /// Which assembly builds the transverse model (default: the `nutate-lagrange` component
    /// assembly; the hand-derived reference gives the same matrices to rounding).
    pub assembly: AssemblyKind,
    /// Which eigen-solver.
    pub solver: Solver,
}

/// Eigen-analysis of a resolved satellite.
///
/// # Errors
/// Assembly, reduction, eigen-solver or nutation-identification failures.
pub fn analyze_satellite(
    sat: &Satellite,
    options: &AnalysisOptions,
) -> Result<EigenReport, StabilityError> {
    let transverse = options.assembly.assemble(sat)?;
    analyze_model(sat, &transverse, options.solver)
}

/// Eigen-analysis of a spacecraft description: resolve it, assemble its transverse model,
/// solve, label the modes, find the nutation mode and give the ε verdict. The one entry point
/// for a single analysis; sweeps and boundaries go through [`crate::Family`].
///
/// # Errors
/// Description, assembly, reduction, eigen-solver or nutation-identification failures.
pub fn analyze(
    description: &Spacecraft,
    options: &AnalysisOptions,
) -> Result<EigenReport, StabilityError> {
    let sat = description.resolve()?;
    analyze_satellite(&sat, options)
}
