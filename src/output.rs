//! The JSON that `nutate … --json` prints: one documented type per command, SI throughout
//! with the unit in the field's documentation (or in its name, `_lb_s_per_ft`).
//!
//! Conventions every command follows:
//! - every top-level object has `"schema": "nutate/<command>/<version>"` ([`schema`]); a
//!   change that removes or retypes a field raises the version; the JSON Schema of each
//!   command is `docs/schema/<command>.json` (checked by the `json_schema` test);
//! - a complex number is `{"re", "im"}` ([`Complex`]);
//! - a matrix is a nested row-major list (one list per row) next to the labels of its rows
//!   and columns (`nutate_core::serde_rows`);
//! - a mode without a decay (|Re λ| ≤ ε, neutral) has `"decay_time": null`, never a huge
//!   number of either sign;
//! - lists that are the result (grids, sweeps) sit in a named field of the object.
//!
//! ```
//! let s = nutate::output::schema("eigen");
//! assert_eq!(s, "nutate/eigen/1");
//! ```

use nutate_stability::{EigenReport, Mode};
use serde::Serialize;
use std::collections::BTreeMap;

pub use crate::schema::{VERSION, schema};

/// Any serialisable object with the `schema` field in front of its own fields (for the
/// library types that commands print as they are, e.g. `nutate_orbit::solve::EstimateReport`
/// for `od estimate`, `nutate_reproduce::record::RunRecord` for `reproduce`).
#[derive(Debug, Clone, Serialize)]
pub struct Tagged<T: Serialize> {
    /// `nutate/<command>/<version>`.
    pub schema: String,
    /// The command's object.
    #[serde(flatten)]
    pub body: T,
}

impl<T: Serialize> Tagged<T> {
    /// `body` tagged as `command`'s output.
    pub fn new(command: &str, body: T) -> Self {
        Self {
            schema: schema(command),
            body,
        }
    }
}

/// A complex number.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Complex {
    /// Real part (for an eigenvalue: growth rate, 1/s).
    pub re: f64,
    /// Imaginary part (for an eigenvalue: frequency, rad/s).
    pub im: f64,
}

/// One mode of `nutate eigen`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeOutput {
    /// Re λ, growth rate, 1/s (negative: decaying).
    pub re: f64,
    /// Im λ, rad/s.
    pub im: f64,
    /// |Im λ|, rad/s.
    pub frequency: f64,
    /// Decay time −1/Re λ, s (negative for a growing mode); `null` for a neutral mode
    /// (|Re λ| ≤ ε).
    pub decay_time: Option<f64>,
    /// Coordinate group with the largest participation (`nutation`, `damper`, `fuel`,
    /// `appendage`).
    pub label: String,
    /// Participation by coordinate group (fractions summing to 1).
    pub participation: BTreeMap<String, f64>,
}

impl ModeOutput {
    /// The mode with the neutral convention of threshold `epsilon` (1/s).
    #[must_use]
    pub fn new(m: &Mode, epsilon: f64) -> Self {
        Self {
            re: m.re,
            im: m.im,
            frequency: m.frequency,
            decay_time: decay_time(m.re, epsilon),
            label: m.label.clone(),
            participation: m.participation.clone(),
        }
    }
}

/// −1/Re λ (s), or `None` for a neutral mode (|Re λ| ≤ ε).
#[must_use]
pub fn decay_time(re: f64, epsilon: f64) -> Option<f64> {
    (re.abs() > epsilon && re.is_finite()).then(|| -1.0 / re)
}

/// The nutation mode of `nutate eigen`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NutationOutput {
    /// Re N, 1/s.
    pub re: f64,
    /// Im N, rad/s.
    pub im: f64,
    /// |Im N|, rad/s.
    pub frequency: f64,
    /// −1/Re N, s; `null` when neutral.
    pub decay_time: Option<f64>,
}

/// The verdict of `nutate eigen`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VerdictOutput {
    /// No mode has Re λ > ε.
    pub stable: bool,
    /// ε, 1/s.
    pub epsilon: f64,
    /// Largest Re λ over all modes, 1/s.
    pub max_growth_rate: f64,
    /// Indices (into `modes`) with Re λ > ε.
    pub unstable_modes: Vec<usize>,
    /// Indices with |Re λ| ≤ ε.
    pub neutral_modes: Vec<usize>,
}

/// `nutate eigen --json` (schema `nutate/eigen/1`).
#[derive(Debug, Clone, Serialize)]
pub struct EigenOutput {
    /// `nutate/eigen/1`.
    pub schema: String,
    /// Inertia ratio R = I_s/√(I1 I2) (dimensionless).
    pub inertia_ratio: f64,
    /// Rotor spin rate ω_s, rad/s.
    pub spin_rate: f64,
    /// Eq. 3's rigid nutation frequency, rad/s.
    pub eq3_nutation_frequency: f64,
    /// Every eigenvalue λ (re 1/s, im rad/s), in the order of `modes`.
    pub eigenvalues: Vec<Complex>,
    /// The modes, by frequency then growth rate.
    pub modes: Vec<ModeOutput>,
    /// Index of the nutation mode in `modes` and `eigenvalues`.
    pub nutation_mode: usize,
    /// The nutation mode.
    pub nutation: NutationOutput,
    /// The ε verdict.
    pub verdict: VerdictOutput,
    /// Eigen-solver that produced the eigenvalues.
    pub solver: String,
    /// Largest relative eigen-residual ‖Av − λv‖/(‖A‖‖v‖).
    pub max_residual: f64,
    /// Names of the state variables (labels of the state-space rows and columns).
    pub state_names: Vec<String>,
    /// Rigid decoupling terms (`nutate_spacecraft::DecouplingReport`).
    pub decoupling: nutate_spacecraft::DecouplingReport,
    /// Coupling report of the energy builder (Lagrange assembly only).
    pub builder_coupling: Option<nutate_lagrange::CouplingReport>,
    /// Which assembly (`lagrange` or `reference`).
    pub assembly: nutate_spacecraft::AssemblyKind,
}

impl EigenOutput {
    /// The output of one eigen-analysis.
    #[must_use]
    pub fn new(rep: &EigenReport) -> Self {
        let (eigenvalues, modes, nutation, verdict) =
            spectrum(&rep.modes, rep.nutation_mode, &rep.verdict);
        Self {
            schema: schema("eigen"),
            inertia_ratio: rep.inertia_ratio,
            spin_rate: rep.spin_rate,
            eq3_nutation_frequency: rep.eq3_nutation_frequency,
            eigenvalues,
            modes,
            nutation_mode: rep.nutation_mode,
            nutation,
            verdict,
            solver: rep.solver.clone(),
            max_residual: rep.max_residual,
            state_names: rep.state_names.clone(),
            decoupling: rep.decoupling.clone(),
            builder_coupling: rep.builder_coupling.clone(),
            assembly: rep.assembly,
        }
    }
}

/// The eigenvalues, modes, nutation mode and verdict of one analysis in output form (the
/// neutral convention of the verdict's ε).
fn spectrum(
    modes: &[Mode],
    nutation_mode: usize,
    verdict: &nutate_stability::Verdict,
) -> (Vec<Complex>, Vec<ModeOutput>, NutationOutput, VerdictOutput) {
    let eps = verdict.epsilon;
    let n = &modes[nutation_mode];
    (
        modes
            .iter()
            .map(|m| Complex { re: m.re, im: m.im })
            .collect(),
        modes.iter().map(|m| ModeOutput::new(m, eps)).collect(),
        NutationOutput {
            re: n.re,
            im: n.im,
            frequency: n.frequency,
            decay_time: decay_time(n.re, eps),
        },
        VerdictOutput::new(verdict),
    )
}

/// `nutate eigen --json` for a `[vehicle]` description (schema `nutate/eigen-vehicle/1`).
#[derive(Debug, Clone, Serialize)]
pub struct VehicleEigenOutput {
    /// `nutate/eigen-vehicle/1`.
    pub schema: String,
    /// The vehicle's name.
    pub name: String,
    /// The rigid vehicle's inertial nutation frequency H/√(I1 I2), rad/s.
    pub inertial_nutation_frequency: f64,
    /// The same as seen in bus axes, rad/s.
    pub bus_nutation_frequency: f64,
    /// Every eigenvalue λ (re 1/s, im rad/s), in the order of `modes`.
    pub eigenvalues: Vec<Complex>,
    /// The modes, by frequency then growth rate.
    pub modes: Vec<ModeOutput>,
    /// Index of the nutation mode in `modes` and `eigenvalues`.
    pub nutation_mode: usize,
    /// The nutation mode.
    pub nutation: NutationOutput,
    /// The ε verdict.
    pub verdict: VerdictOutput,
    /// Eigen-solver that produced the eigenvalues.
    pub solver: String,
    /// Largest relative eigen-residual ‖Av − λv‖/(‖A‖‖v‖).
    pub max_residual: f64,
    /// Names of the state variables.
    pub state_names: Vec<String>,
    /// The coordinates found cyclic (only their rates are states).
    pub cyclic: Vec<String>,
}

impl VehicleEigenOutput {
    /// The output of one vehicle analysis.
    #[must_use]
    pub fn new(rep: &nutate_stability::VehicleReport) -> Self {
        let (eigenvalues, modes, nutation, verdict) =
            spectrum(&rep.modes, rep.nutation_mode, &rep.verdict);
        Self {
            schema: schema("eigen-vehicle"),
            name: rep.name.clone(),
            inertial_nutation_frequency: rep.inertial_nutation_frequency,
            bus_nutation_frequency: rep.bus_nutation_frequency,
            eigenvalues,
            modes,
            nutation_mode: rep.nutation_mode,
            nutation,
            verdict,
            solver: rep.solver.clone(),
            max_residual: rep.max_residual,
            state_names: rep.state_names.clone(),
            cyclic: rep.cyclic.clone(),
        }
    }
}

impl VerdictOutput {
    /// From an analysis verdict.
    #[must_use]
    pub fn new(v: &nutate_stability::Verdict) -> Self {
        Self {
            stable: v.is_stable(),
            epsilon: v.epsilon,
            max_growth_rate: v.max_growth_rate,
            unstable_modes: v.unstable_modes.clone(),
            neutral_modes: v.neutral_modes.clone(),
        }
    }
}

/// `nutate eigen --mode-convergence N --json` (schema `nutate/eigen-mode-convergence/1`).
#[derive(Debug, Clone, Serialize)]
pub struct ModeConvergenceOutput {
    /// `nutate/eigen-mode-convergence/1`.
    pub schema: String,
    /// The vehicle's name.
    pub name: String,
    /// One step per number of modes retained: `modes_per_appendage`, `total_modes`, `re`
    /// (1/s), `im` (rad/s) of the nutation eigenvalue, `change` (relative, `null` first),
    /// `re_error` (|Re N − Re N_ref|/|Re N_ref|, dimensionless), and `residual`: the same
    /// truncation with the residual flexibility of the modes left out (`total_modes`
    /// including the residual modes, `re`, `im`, `change`, `re_error`).
    pub steps: Vec<nutate_stability::vehicle::ConvergenceStep>,
    /// The answer with every mode (FRUSA: 20 per class; modal data: all modes):
    /// `modes_per_appendage`, `total_modes`, `re` (1/s), `im` (rad/s).
    pub reference: nutate_stability::vehicle::ConvergenceReference,
}

/// `nutate boundary cd --json` (schema `nutate/boundary-cd/1`).
#[derive(Debug, Clone, Serialize)]
pub struct BoundaryCdOutput {
    /// `nutate/boundary-cd/1`.
    pub schema: String,
    /// The band, SI (`lower`, `upper`, `best` c_d in N·s/m, growth rate in 1/s).
    #[serde(flatten)]
    pub band: nutate_stability::boundary::CdBand,
    /// `lower` in lbf·s/ft (the paper's unit).
    pub lower_lb_s_per_ft: Option<f64>,
    /// `upper` in lbf·s/ft.
    pub upper_lb_s_per_ft: Option<f64>,
}

impl BoundaryCdOutput {
    /// The output of one band search, with the limits also in lbf·s/ft.
    #[must_use]
    pub fn new(band: nutate_stability::boundary::CdBand) -> Self {
        let lb = |x: Option<f64>| x.map(nutate_units::n_s_per_m_to_lbf_s_per_ft);
        Self {
            schema: schema("boundary-cd"),
            lower_lb_s_per_ft: lb(band.lower),
            upper_lb_s_per_ft: lb(band.upper),
            band,
        }
    }
}

/// `nutate boundary cd --json` for a `[vehicle]` (schema `nutate/boundary-cd-vehicle/1`):
/// the band of one pendulum damper's c_d, found by `nutate::api::vary::band_key`.
#[derive(Debug, Clone, Serialize)]
pub struct BoundaryCdVehicleOutput {
    /// `nutate/boundary-cd-vehicle/1`.
    pub schema: String,
    /// The vehicle's name.
    pub name: String,
    /// The damper whose c_d was varied (`vehicle.dampers[].name`).
    pub damper: String,
    /// The band, SI (`key` varied, `lower`, `upper` and `best` c_d in N·s/m, `best`'s growth
    /// rate and `threshold` in 1/s, `evaluations`).
    #[serde(flatten)]
    pub band: crate::api::vary::KeyBand,
    /// `lower` in lbf·s/ft (the paper's unit).
    pub lower_lb_s_per_ft: Option<f64>,
    /// `upper` in lbf·s/ft.
    pub upper_lb_s_per_ft: Option<f64>,
}

impl BoundaryCdVehicleOutput {
    /// The output of one band search on the damper `damper` of vehicle `name`.
    #[must_use]
    pub fn new(name: &str, damper: &str, band: crate::api::vary::KeyBand) -> Self {
        let lb = |x: Option<f64>| x.map(nutate_units::n_s_per_m_to_lbf_s_per_ft);
        Self {
            schema: schema("boundary-cd-vehicle"),
            name: name.into(),
            damper: damper.into(),
            lower_lb_s_per_ft: lb(band.lower),
            upper_lb_s_per_ft: lb(band.upper),
            band,
        }
    }
}

/// `nutate sweep --json` for a `[vehicle]` (schema `nutate/sweep-vehicle/1`).
#[derive(Debug, Clone, Serialize)]
pub struct SweepVehicleOutput {
    /// `nutate/sweep-vehicle/1`.
    pub schema: String,
    /// The vehicle's name.
    pub name: String,
    /// The dotted keys varied, outermost first (the spin rate in rad/s, a damper's c_d in
    /// N·s/m); empty for the configured point alone.
    pub keys: Vec<String>,
    /// Every grid point: `values` (one per key, SI), `re` (1/s) and `im` (rad/s) of the
    /// nutation family's least stable mode, `max_growth_rate` (1/s), `stable`.
    pub points: Vec<crate::api::vary::GridPoint>,
}

/// `nutate boundary ratio --json` (schema `nutate/boundary-ratio/1`).
#[derive(Debug, Clone, Serialize)]
pub struct BoundaryRatioOutput {
    /// `nutate/boundary-ratio/1`.
    pub schema: String,
    /// Damper coefficient c_d, N·s/m.
    pub damping_coefficient: f64,
    /// Spin rate ω_s, rad/s.
    pub spin_rate: f64,
    /// Instability threshold ε, 1/s.
    pub threshold: f64,
    /// The boundary R*; `null` if stable over the whole searched range.
    pub inertia_ratio: Option<f64>,
}

impl BoundaryRatioOutput {
    /// The output of one inertia-ratio boundary search.
    #[must_use]
    pub fn new(r: &crate::api::stability::RatioBoundary) -> Self {
        Self {
            schema: schema("boundary-ratio"),
            damping_coefficient: r.damping_coefficient,
            spin_rate: r.spin_rate,
            threshold: r.threshold,
            inertia_ratio: r.inertia_ratio,
        }
    }
}

/// `nutate sweep --json` (schema `nutate/sweep/1`).
#[derive(Debug, Clone, Serialize)]
pub struct SweepOutput {
    /// `nutate/sweep/1`.
    pub schema: String,
    /// Every grid point (R × ω_s × c_d), SI: `nutate_stability::sweep::SweepPoint`.
    pub points: Vec<nutate_stability::sweep::SweepPoint>,
}

/// The critical tension in `nutate modes --json`.
#[derive(Debug, Clone, Serialize)]
pub struct CriticalTension {
    /// The class that buckles first.
    pub class: nutate_modes::ModeClass,
    /// Its critical blanket tension per width, N/m.
    pub tension_per_width: f64,
    /// The Euler load 2π²EI/(W L²), N/m.
    pub euler_tension: f64,
}

/// `nutate modes --json` (schema `nutate/modes/1`).
#[derive(Debug, Clone, Serialize)]
pub struct ModesOutput {
    /// `nutate/modes/1`.
    pub schema: String,
    /// Bending natural frequencies, Hz.
    pub bending: Vec<f64>,
    /// Twisting natural frequencies, Hz.
    pub twisting: Vec<f64>,
    /// Lateral natural frequencies, Hz.
    pub lateral: Vec<f64>,
    /// The critical tension.
    pub critical_tension: CriticalTension,
    /// The array section, SI.
    pub array: nutate_modes::ArrayConfig,
    /// With `--modal`: per class, the modal data about the wing root
    /// (`nutate_modes::WingMode`: frequency rad/s, modal mass kg, momentum kg, angular
    /// momentum kg·m, strain stiffness N/m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub modal_data: Option<BTreeMap<&'static str, Vec<nutate_modes::WingMode>>>,
}

/// `nutate modes --sweep-tension --json` (schema `nutate/modes-sweep/1`).
#[derive(Debug, Clone, Serialize)]
pub struct TensionSweepOutput {
    /// `nutate/modes-sweep/1`.
    pub schema: String,
    /// One point per tension (`nutate_modes::SweepPoint`: tension N/m and lbf/ft, ratio to
    /// the Euler load, bending and twisting frequencies in Hz).
    pub points: Vec<nutate_modes::SweepPoint>,
}

/// `nutate simulate --json` (schema `nutate/simulate/1`).
#[derive(Debug, Clone, Serialize)]
pub struct SimulateOutput {
    /// `nutate/simulate/1`.
    pub schema: String,
    /// Strips per wing.
    pub segments: usize,
    /// Particles of the lumped model.
    pub particles: usize,
    /// Initial transverse rate, rad/s.
    pub amplitude: f64,
    /// RK4 step, s.
    pub step: f64,
    /// Integrated time, s.
    pub duration: f64,
    /// Time before which samples are not fitted, s.
    pub settle: f64,
    /// RK4 steps taken.
    pub steps: usize,
    /// The linear nutation eigenvalue N (re 1/s, im rad/s).
    pub linear: Complex,
    /// The fit of the simulated history (`nutate_sim::lumped::NutationFit`: growth rate 1/s,
    /// frequency rad/s).
    pub fit: nutate_sim::lumped::NutationFit,
    /// Relative differences fit/linear − 1 of the growth rate (`re`) and frequency (`im`).
    pub relative_difference: Complex,
}

/// `nutate simulate --json` for a `[vehicle]` (schema `nutate/simulate-vehicle/1`): the
/// time response of its linear equations (`nutate_sim::linear`).
#[derive(Debug, Clone, Serialize)]
pub struct SimulateVehicleOutput {
    /// `nutate/simulate-vehicle/1`.
    pub schema: String,
    /// The vehicle's name.
    pub name: String,
    /// Which equations were integrated: `linear` (M, G, D, K, H of the vehicle).
    pub model: String,
    /// Coordinates of the integrated equations (the cyclic ones included).
    pub coordinates: usize,
    /// Initial transverse rate |(α̇1, α̇2)|, rad/s.
    pub amplitude: f64,
    /// RK4 step, s.
    pub step: f64,
    /// Integrated time, s.
    pub duration: f64,
    /// Time before which samples are not fitted, s.
    pub settle: f64,
    /// RK4 steps taken.
    pub steps: usize,
    /// Largest |λ| of the state matrix, 1/s (RK4 needs step·|λ| ≤ 2.5).
    pub fastest_rate: f64,
    /// The nutation eigenvalue N of the eigen-analysis (re 1/s, im rad/s).
    pub linear: Complex,
    /// N as RK4 with `step` propagates it, ln R(N h)/h (re 1/s, im rad/s): what a fit of the
    /// pure mode must find.
    pub rk4: Complex,
    /// The fit of the simulated (α̇1, α̇2) (growth rate 1/s, frequency rad/s).
    pub fit: nutate_sim::lumped::NutationFit,
    /// Relative differences fit/linear − 1 of the growth rate (`re`) and frequency (`im`).
    pub relative_difference: Complex,
    /// Relative differences fit/rk4 − 1 (the integrator's own error removed).
    pub rk4_relative_difference: Complex,
}

/// `nutate config check --json` (schema `nutate/config-check/1`).
#[derive(Debug, Clone, Serialize)]
pub struct ConfigCheckOutput {
    /// `nutate/config-check/1`.
    pub schema: String,
    /// No problem found.
    pub valid: bool,
    /// One line per problem, naming the dotted key, the value and the constraint.
    pub problems: Vec<String>,
}

/// The appendage summary of `nutate modal check --json`.
#[derive(Debug, Clone, Serialize)]
pub struct ModalAppendageSummary {
    /// Mass, kg.
    pub mass: f64,
    /// First moment ∫ r dm about the mount, mount axes, kg·m.
    pub first_moment: [f64; 3],
    /// Inertia about the mount, rows, kg·m².
    pub inertia: [[f64; 3]; 3],
    /// Mode names, in file order.
    pub modes: Vec<String>,
    /// Natural frequencies, rad/s, in file order.
    pub frequencies: Vec<f64>,
    /// Whether the spin integrals (E_i, F_ij) are present (and consistent: checked).
    pub spin_integrals: bool,
}

/// `nutate modal check --json` (schema `nutate/modal-check/1`).
#[derive(Debug, Clone, Serialize)]
pub struct ModalCheckOutput {
    /// `nutate/modal-check/1`.
    pub schema: String,
    /// The file checked.
    pub file: String,
    /// Its form: `json`, `csv` or `node-table`.
    pub format: nutate_modal::Format,
    /// The appendage read (SI, mount axes).
    pub appendage: ModalAppendageSummary,
    /// The effective-mass sum rules (`nutate_modal::SumRuleReport`: fractions
    /// dimensionless, excesses kg and kg·m², per-mode effective masses kg and kg·m²).
    pub sum_rules: nutate_modal::SumRuleReport,
}
