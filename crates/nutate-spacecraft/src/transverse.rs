//! What an assembly produces: the transverse model of a resolved satellite, and which
//! assembly made it.

use crate::hybrid::ModalDecoupling;
use crate::wing::SatelliteMode;
use nutate_core::LinearModel;
use nutate_lagrange::{CouplingReport, LinearSystem};
use serde::{Deserialize, Serialize};

/// Which assembly builds the transverse model.
///
/// Who uses which: everything — single analyses, sweeps, boundary searches, the figure
/// series of `nutate reproduce` — uses [`AssemblyKind::Lagrange`], the one assembly path.
/// [`AssemblyKind::Reference`], the hand-derived model of the paper's topology, is the test
/// oracle (the same matrices, tested to 1e-10 of each matrix, rigid and flexible), reachable
/// with `nutate eigen --assembly reference`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AssemblyKind {
    /// The `nutate-lagrange` component assembly ([`ComponentAssembly`](crate::assembly::ComponentAssembly)).
    #[default]
    Lagrange,
    /// The hand-derived model ([`ReferenceAssembly`](crate::assembly::ReferenceAssembly)).
    Reference,
}

impl AssemblyKind {
    /// The lower-case name (`"lagrange"` or `"reference"`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Lagrange => "lagrange",
            Self::Reference => "reference",
        }
    }
}

/// The transverse model of a resolved satellite with what its assembly learnt on the way.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Transverse {
    /// The transverse subsystem: the rigid coordinates (α1, α2, then ξ, δ when active), then
    /// the kept modal combinations (group `appendage`).
    pub model: LinearModel,
    /// The modal coordinates in the model, in order (empty for rigid wings; filled by the
    /// reference path).
    pub modes: Vec<SatelliteMode>,
    /// With flexible wings: how the modal combinations split by the balance conditions.
    pub modal_decoupling: Option<ModalDecoupling>,
    /// The builder's group-coupling analysis of the full system (component path; `None`
    /// when built through an [`ExpansionCache`](nutate_lagrange::ExpansionCache), as
    /// [`full`](Self::full)).
    pub builder_coupling: Option<CouplingReport>,
    /// The full linear system, spin and transverse variables (component path; `None` when
    /// built through an [`ExpansionCache`](nutate_lagrange::ExpansionCache), the path of
    /// sweeps and boundaries, which read the transverse model only).
    #[serde(skip)]
    pub full: Option<LinearSystem>,
    /// Which assembly produced it.
    pub assembly: AssemblyKind,
}

impl AsRef<LinearModel> for Transverse {
    fn as_ref(&self) -> &LinearModel {
        &self.model
    }
}
