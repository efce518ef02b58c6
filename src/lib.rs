//! Nutate: attitude stability of dual-spin spacecraft with large flexible appendages, and
//! range-only orbit determination.
//!
//! This facade re-exports the member crates, each usable on its own:
//!
//! | module | crate | what it is for |
//! |---|---|---|
//! | [`units`] | `nutate-units` | explicit English ↔ SI conversions at the edges |
//! | [`kinematics`] | `nutate-kinematics` | rotations, Euler sequences, frame chain, inertia |
//! | [`modes`] | `nutate-modes` | exact natural modes of a FRUSA-type solar array |
//! | [`lagrange`] | `nutate-lagrange` | energies → labelled linearized equations |
//! | [`damping`] | `nutate-damping` | nutation damper, rotor fuel, structural damping |
//! | [`stability`] | `nutate-stability` | eigenvalue stability, decay times, boundaries |
//! | [`orbit`] | `nutate-orbit` | range-only orbit determination |
//!
//! [`config`] holds the whole-program configuration that the `nutate` command reads.
//!
//! ```
//! let cfg = nutate::config::NutateConfig::default();
//! assert!(cfg.problems().is_empty());
//! ```

pub mod config;

pub use nutate_damping as damping;
pub use nutate_kinematics as kinematics;
pub use nutate_lagrange as lagrange;
pub use nutate_modes as modes;
pub use nutate_orbit as orbit;
pub use nutate_stability as stability;
pub use nutate_units as units;
