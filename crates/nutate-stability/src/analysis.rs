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

use crate::SatelliteConfig;
use crate::eigen::{Solver, eigenpairs};
use crate::error::StabilityError;
use crate::linalg::C64;
use crate::model::{Group, MatrixModel, StateSystem};
use crate::satellite::{DecouplingReport, Satellite};
use serde::Serialize;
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
    /// Group with the largest participation.
    pub label: Group,
    /// Participation by group (fractions summing to 1).
    pub participation: BTreeMap<Group, f64>,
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
    /// Every mode, in the solver's order.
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
    pub assembly: String,
}

impl EigenReport {
    /// The nutation eigenvalue N.
    #[must_use]
    pub fn nutation(&self) -> &Mode {
        &self.modes[self.nutation_mode]
    }
}

/// Participation by group of an eigenvector of a reduced state system.
#[must_use]
pub fn participation(sys: &StateSystem, v: &[C64]) -> BTreeMap<Group, f64> {
    let mut p: BTreeMap<Group, f64> = BTreeMap::new();
    let mut total = 0.0;
    for i in 0..sys.dof {
        let e = sys.mass_diagonal[i] * v[i].norm_sqr();
        *p.entry(sys.groups[i]).or_insert(0.0) += e;
        total += e;
    }
    if total > 0.0 {
        for x in p.values_mut() {
            *x /= total;
        }
    }
    p
}

fn make_mode(sys: &StateSystem, l: C64, v: &[C64]) -> Mode {
    let participation = participation(sys, v);
    let label = participation
        .iter()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map_or(Group::Nutation, |(g, _)| *g);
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

/// The nutation mode's index among `modes`, relative to the expected frequency `omega_n`.
///
/// # Errors
/// [`StabilityError::NoNutationMode`] if no oscillatory mode has α̇ content.
pub fn nutation_index(modes: &[Mode], omega_n: f64) -> Result<usize, StabilityError> {
    let share = |m: &Mode| {
        m.participation
            .get(&Group::Nutation)
            .copied()
            .unwrap_or(0.0)
    };
    let best = modes
        .iter()
        .filter(|m| m.im > 0.0)
        .map(share)
        .fold(0.0, f64::max);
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

/// State names: rates of every coordinate, then the retained displacements.
fn state_names(sys: &StateSystem) -> Vec<String> {
    sys.names
        .iter()
        .map(|n| format!("{n}_dot"))
        .chain(sys.retained.iter().map(|&j| sys.names[j].clone()))
        .collect()
}

/// Eigen-analysis of an assembled model for a resolved satellite.
///
/// # Errors
/// Reduction, eigen-solver or nutation-identification failures.
pub fn analyze_model(
    sat: &Satellite,
    model: &MatrixModel,
    cfg: &SatelliteConfig,
    solver: Solver,
) -> Result<EigenReport, StabilityError> {
    let sys = model.reduce()?;
    let pairs = eigenpairs(&sys.a, solver, cfg.analysis.residual_tolerance)?;
    let modes: Vec<Mode> = pairs
        .values
        .iter()
        .zip(&pairs.vectors)
        .map(|(l, v)| make_mode(&sys, *l, v))
        .collect();
    let nutation_mode = nutation_index(&modes, sat.nutation_frequency)?;
    Ok(EigenReport {
        verdict: verdict(&modes, cfg.analysis.epsilon),
        modes,
        nutation_mode,
        eq3_nutation_frequency: sat.nutation_frequency,
        inertia_ratio: sat.inertia_ratio,
        spin_rate: sat.spin_rate,
        solver: pairs.solver.to_string(),
        max_residual: pairs.max_residual,
        state_names: state_names(&sys),
        decoupling: sat.decoupling.clone(),
        builder_coupling: None,
        assembly: "reference".into(),
    })
}

/// Which assembly builds the transverse model (rigid, or hybrid-coordinate with
/// `satellite.flexible.enabled`).
///
/// Who uses which: `nutate eigen` and [`analyze_with`] default to [`Assembly::Lagrange`];
/// [`analyze`], the sweeps, the boundary searches (`boundary`, `flexible::boundary`, the
/// tracked paths) and the figure series use the hand model ([`Assembly::Reference`]), which
/// gives the same matrices (tested to 1e-10 of each matrix, rigid and flexible) at a fraction
/// of the cost.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Assembly {
    /// The `nutate-lagrange` component assembly (main path; rigid ~7 ms per build, the
    /// (2,2,1) flexible satellite see `docs/flexible.md` §3): [`crate::assembly::assemble`].
    #[default]
    Lagrange,
    /// The hand-derived model (≈2 µs rigid; `crate::reference::rigid_model`, with the flexible
    /// array `crate::flexible::FlexibleModel::build`).
    Reference,
}

/// Eigen-analysis of a configuration with a chosen assembly and solver. With
/// `satellite.flexible.enabled` the configuration is first [`crate::flexible::prepared`] (rigid
/// wing synced to the modes array) and both assemblies carry the flexible array.
///
/// # Errors
/// Configuration, modes, equilibrium, decoupling, assembly, reduction or eigen-solver failures.
pub fn analyze_with(
    cfg: &SatelliteConfig,
    assembly: Assembly,
    solver: Solver,
) -> Result<EigenReport, StabilityError> {
    let cfg = &crate::flexible::prepared(cfg)?;
    let sat = Satellite::new(cfg)?;
    match assembly {
        Assembly::Reference => {
            let model = crate::flexible::model_of(cfg, &sat)?;
            analyze_model(&sat, &model, cfg, solver)
        }
        Assembly::Lagrange => {
            let asm = crate::assembly::assemble(cfg, &sat)?;
            let mut rep = analyze_model(&sat, &asm.transverse, cfg, solver)?;
            rep.builder_coupling = Some(asm.coupling);
            rep.assembly = "lagrange".into();
            Ok(rep)
        }
    }
}

/// Eigen-analysis of a configuration with the hand-derived rigid model.
///
/// # Errors
/// Configuration, equilibrium, decoupling, reduction or eigen-solver failures.
pub fn analyze(cfg: &SatelliteConfig) -> Result<EigenReport, StabilityError> {
    if cfg.flexible.enabled {
        return crate::flexible::analyze_flexible(cfg, &cfg.flexible);
    }
    let sat = Satellite::new(cfg)?;
    let model = crate::reference::rigid_model(&sat)?;
    analyze_model(&sat, &model, cfg, Solver::Auto)
}
