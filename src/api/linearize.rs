//! `nutate linearize` as functions: the labelled linear equations of the paper's satellite or
//! of a `[vehicle]`, with a residual generalized force reported rather than refused, and their
//! first-order form with inputs and outputs for control-design tools, its cyclic coordinates
//! those of `nutate eigen` on the same model ([`Cyclic`]).

use nalgebra::DMatrix;
use nutate_core::LinearModel;
use nutate_lagrange::{CouplingReport, LagrangeError, LinearSystem, System};
use nutate_spacecraft::{Spacecraft, SpacecraftError, Vehicle, component::build_system, groups};
use nutate_stability::StabilityError;
use serde::{Deserialize, Serialize};

/// The linearized equations with their decoupling analysis.
#[derive(Debug, Clone)]
pub struct Linearization {
    /// M q̈ + (G + D) q̇ + (K + H) q = f0, labelled, SI.
    pub system: LinearSystem,
    /// Which coordinate groups couple (entries below the tolerance count as zero).
    pub coupling: CouplingReport,
    /// Set when the nominal motion is not a solution: the offending residual forces (the
    /// system is still given, with f0).
    pub residual: Option<LagrangeError>,
}

/// The satellite's system of `nutate-lagrange` components.
///
/// # Errors
/// Resolution or assembly failures.
pub fn satellite_system(desc: &Spacecraft) -> Result<System, SpacecraftError> {
    build_system(&desc.resolve()?)
}

/// A `[vehicle]`'s system of `nutate-lagrange` components (what `nutate eigen` on the vehicle
/// linearizes).
///
/// # Errors
/// Description or assembly failures.
pub fn vehicle_system(v: &Vehicle) -> Result<System, SpacecraftError> {
    v.build_system()
}

/// Which coordinates of a model the first-order form keeps as rates only, as `nutate eigen`
/// does for that kind of model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Cyclic {
    /// The paper's satellite: its attitude angles α1, α2 (group `nutation`), as the paper
    /// drops them.
    AttitudeAngles,
    /// A `[vehicle]`: every coordinate whose value enters no force (its K and H rows and
    /// columns vanish to 1e-12 of the largest stiffness;
    /// [`nutate_stability::vehicle::cyclic_names`]).
    Unforced,
}

impl Cyclic {
    /// The names of `model`'s coordinates that this rule makes cyclic, in model order.
    #[must_use]
    pub fn names(self, model: &LinearModel) -> Vec<String> {
        match self {
            Self::AttitudeAngles => model
                .coordinates
                .iter()
                .filter(|c| c.group == groups::NUTATION)
                .map(|c| c.name.clone())
                .collect(),
            Self::Unforced => nutate_stability::vehicle::cyclic_names(model),
        }
    }
}

/// Linearizes `sys` about its nominal motion; entries below `coupling_tolerance` of their
/// matrix's largest entry count as zero in the decoupling analysis.
///
/// # Errors
/// Linearization failures other than a non-solution nominal motion.
pub fn linearize_system(
    sys: &System,
    coupling_tolerance: f64,
) -> Result<Linearization, LagrangeError> {
    // A residual is reported with the result, never dropped: linearize without the check
    // and keep the error.
    let (system, residual) = match sys.linearize() {
        Ok(l) => (l, None),
        Err(e @ LagrangeError::NominalNotSolution { .. }) => {
            (sys.linearize_with_residual()?, Some(e))
        }
        Err(e) => return Err(e),
    };
    let coupling = system.coupling(coupling_tolerance);
    Ok(Linearization {
        system,
        coupling,
        residual,
    })
}

/// The first-order form ẏ = A y + B u, x = C y of a labelled model: y = (q̇ of every
/// coordinate, q of the non-cyclic ones) as in [`nutate_stability`]'s eigen-analysis (the
/// cyclic coordinates of [`Cyclic`]), u the generalized forces on the coordinates, and C = I
/// (every state is an output).
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpaceIo {
    /// State matrix A (1/s) of the whole model. Its eigenvalues are those `nutate eigen`
    /// reports: for a `[vehicle]` (which the eigen-analysis takes whole) exactly those; for
    /// the paper's satellite those plus the zero eigenvalues of the spin and despin
    /// coordinates that the eigen-analysis leaves out when they decouple.
    pub a: DMatrix<f64>,
    /// Input matrix B = [M⁻¹; 0] (per unit generalized force).
    pub b: DMatrix<f64>,
    /// Output matrix C = I.
    pub c: DMatrix<f64>,
    /// State names: `<coordinate>_dot` for every rate, then the retained displacements.
    pub state_names: Vec<String>,
    /// Input names: the generalized force of each coordinate.
    pub input_names: Vec<String>,
}

/// The first-order form of `model` with inputs and outputs, the coordinates named in `cyclic`
/// ([`Cyclic::names`]) as rates only.
///
/// # Errors
/// A cyclic coordinate with stiffness, or a mass matrix that is not positive definite.
pub fn state_space(model: &LinearModel, cyclic: &[String]) -> Result<StateSpaceIo, StabilityError> {
    let ss = model
        .state_space(|c| cyclic.contains(&c.name))
        .map_err(StabilityError::from)?;
    let n = ss.dof;
    let states = ss.len();
    let m_inv = model
        .mass
        .clone()
        .cholesky()
        .ok_or_else(|| StabilityError::from(model.mass_error()))?
        .inverse();
    let mut b = DMatrix::zeros(states, n);
    b.view_mut((0, 0), (n, n)).copy_from(&m_inv);
    Ok(StateSpaceIo {
        c: DMatrix::identity(states, states),
        b,
        state_names: ss.state_names(),
        input_names: ss
            .coordinates
            .iter()
            .map(|c| format!("force_{}", c.name))
            .collect(),
        a: ss.a,
    })
}
