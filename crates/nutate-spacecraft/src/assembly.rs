//! The two assemblers of the transverse model — the `nutate-lagrange` component path (the
//! main path) and the hand-derived reference path (the test oracle) — behind one trait,
//! [`nutate_core::Assembler`], and their common output [`Transverse`].

use crate::config::SatelliteConfig;
use crate::error::SpacecraftError;
use crate::satellite::Satellite;
pub use crate::transverse::{AssemblyKind, Transverse};
use nutate_core::Assembler;

impl AssemblyKind {
    /// The fastest assembly that covers `cfg`: the hand-derived model inside the paper's
    /// topology ([`crate::reference::covers`]), the component assembly elsewhere. Both give
    /// the same matrices where both apply.
    #[must_use]
    pub fn fastest_for(cfg: &SatelliteConfig) -> Self {
        if crate::reference::covers(cfg).is_ok() {
            Self::Reference
        } else {
            Self::Lagrange
        }
    }

    /// The transverse model of `sat` by this assembly.
    ///
    /// # Errors
    /// As the assembler's.
    pub fn assemble(self, sat: &Satellite) -> Result<Transverse, SpacecraftError> {
        match self {
            Self::Lagrange => ComponentAssembly.assemble(sat),
            Self::Reference => ReferenceAssembly.assemble(sat),
        }
    }

    /// [`assemble`](Self::assemble), the component assembly re-evaluated from what `cache`
    /// recorded ([`crate::component::transverse_reusing`]; the same model to rounding). The
    /// hand-derived model has nothing to record and ignores it.
    ///
    /// # Errors
    /// As the assembler's.
    pub fn assemble_reusing(
        self,
        sat: &Satellite,
        cache: &mut nutate_lagrange::ExpansionCache,
    ) -> Result<Transverse, SpacecraftError> {
        match self {
            Self::Lagrange => crate::component::transverse_reusing(sat, cache),
            Self::Reference => ReferenceAssembly.assemble(sat),
        }
    }
}

/// The hand-derived model ([`crate::reference::transverse`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ReferenceAssembly;

impl Assembler<Satellite> for ReferenceAssembly {
    type Output = Transverse;
    type Error = SpacecraftError;
    fn assemble(&self, sat: &Satellite) -> Result<Transverse, SpacecraftError> {
        crate::reference::transverse(sat)
    }
}

/// The `nutate-lagrange` component assembly ([`crate::component::transverse`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ComponentAssembly;

impl Assembler<Satellite> for ComponentAssembly {
    type Output = Transverse;
    type Error = SpacecraftError;
    fn assemble(&self, sat: &Satellite) -> Result<Transverse, SpacecraftError> {
        crate::component::transverse(sat)
    }
}
