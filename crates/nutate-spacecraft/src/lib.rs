//! The dual-spin spacecraft of Cherchas & Hughes (1973) as data: its description (one
//! configuration type per physical object), the numbers resolved from it, and the two
//! assemblers that turn it into the labelled linear transverse model.
//!
//! * [`Spacecraft`] — the description: the [`SatelliteConfig`] (rotor, despun platform, array
//!   mount, `nutate-damping`'s [`DamperConfig`](nutate_damping::DamperConfig) and
//!   [`FuelConfig`](nutate_damping::FuelConfig), flexibility options) and the wing, a
//!   `nutate-modes` [`ArrayConfig`](nutate_modes::ArrayConfig) configured once and carried by
//!   every model.
//! * [`Satellite`] — the resolved numbers: rotor radius for a target inertia ratio R, mass
//!   centre, inertias, Eq. 3's nutation frequency, the tuned damper, the fuel friction and,
//!   for flexible wings, the wing modes.
//! * [`ComponentAssembly`] (the `nutate-lagrange` energy builder, the main path) and
//!   [`ReferenceAssembly`] (the hand-derived model, the test oracle),
//!   both [`nutate_core::Assembler`]s giving a [`Transverse`] model.
//!
//! ```
//! use nutate_core::Assembler;
//! use nutate_spacecraft::{ComponentAssembly, ReferenceAssembly, Spacecraft};
//!
//! let sat = Spacecraft::default().resolve()?;
//! // The default satellite: R ≈ 0.448 at ω_s = 7.65 rad/s, so ω_N = R ω_s (Eq. 3).
//! assert!((sat.inertia_ratio - 0.448).abs() < 1e-3);
//! assert!((sat.nutation_frequency - sat.inertia_ratio * sat.spin_rate).abs() < 1e-12);
//! // The two assemblies give the same transverse model.
//! let a = ComponentAssembly.assemble(&sat)?;
//! let b = ReferenceAssembly.assemble(&sat)?;
//! assert_eq!(a.model.names(), b.model.names());
//! assert!(a.model.max_difference(&b.model) < 1e-10 * b.model.mass.amax());
//! # Ok::<(), nutate_spacecraft::SpacecraftError>(())
//! ```

pub mod assembly;
pub mod component;
pub mod config;
mod error;
pub mod groups;
pub mod hybrid;
pub mod reference;
pub mod satellite;
mod spacecraft;
mod transverse;
pub mod vehicle;
pub mod wing;

pub use assembly::{AssemblyKind, ComponentAssembly, ReferenceAssembly, Transverse};
pub use config::{
    AnalysisConfig, ArrayMountConfig, FlexibleConfig, ModeCounts, ModeDamping, PlatformConfig,
    RotorConfig, SatelliteConfig,
};
pub use error::{ModalFileSource, SpacecraftError};
pub use hybrid::{MassMover, ModalDecoupling, couple_modes};
pub use satellite::{Damper, DecouplingReport, FlexibleWings, Fuel, Satellite};
pub use spacecraft::Spacecraft;
pub use vehicle::Vehicle;
pub use wing::{SatelliteMode, Symmetry};
