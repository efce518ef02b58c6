//! Damping models of the dual-spin satellite: platform pendulum nutation damper, rotor fuel
//! boundary layer, appendage structural damping — and the energy-sink estimates to set beside
//! eigenvalues.
//!
//! Every model implements [`Dissipator`]: it acts on named generalized coordinates through
//! `Q = −D q̇ − H q` (damping `D`, circulatory `H`) and reports the power it dissipates. Each
//! has a serde configuration section with `validate()` and the docs/stability.md §1 defaults:
//! [`DamperConfig`] → [`PendulumDamper`] (Eqs. 3, 8, 9), [`FuelConfig`] → [`FuelDamper`] +
//! [`FuelBody`] (Eqs. 10–12), [`ModalDampingConfig`] → [`ModalDamper`]. SI units throughout.
//!
//! ```
//! use nutate_damping::{DamperConfig, Dissipator, FuelConfig};
//!
//! // The default (paper-class) damper tuned to ω_N = 3.441 rad/s (docs/stability.md §1).
//! let damper = DamperConfig::default().damper(3.441, ["delta1", "delta2"]).unwrap();
//! assert!((damper.natural_frequency() - 3.441).abs() < 1e-12);
//! // Its tuned spring, 0.0623 N·m/rad.
//! assert!((damper.stiffness() - 0.0623).abs() < 1e-4);
//!
//! // Rotor fuel at ω_s = 7.65 rad/s: Eq. 12 gives damping D_f and circulation D_f ω_s.
//! let fuel = FuelConfig::default().damper(3.441, 7.65, ["xi1", "xi2"]).unwrap();
//! let h = fuel.circulatory_matrix();
//! assert!((h[(0, 1)] - fuel.transverse_damping() * 7.65).abs() < 1e-12);
//! // Dissipated power is never negative, whatever the motion.
//! assert!(fuel.dissipated_power(&[0.1, -0.2], &[0.3, 0.05]).unwrap() >= 0.0);
//! ```

pub mod components;
mod dissipator;
pub mod energy_sink;
mod error;
pub mod fuel;
pub mod modal;
mod mode;
pub mod pendulum;
pub mod tuned;

pub use components::{
    DissipatorComponent, FuelBoundaryLayer, FuelHandles, PendulumDamperComponent,
    PendulumDamperSpring, RotorSpin, attach_dissipator, attach_fuel, attach_pendulum_damper,
};
pub use dissipator::{Dissipator, rayleigh_power_factor};
pub use energy_sink::{EnergySink, RotorDampingRule};
pub use error::DampingError;
pub use fuel::{FuelBody, FuelBodyModel, FuelConfig, FuelDamper};
pub use modal::{ModalDamper, ModalDampingConfig};
pub use mode::BodyMode;
pub use pendulum::{DamperConfig, DamperSpring, PendulumDamper};
pub use tuned::TunedDamperTheory;
