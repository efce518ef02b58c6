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
//! | [`modal`] | `nutate-modal` | modal data files of an appendage: JSON, CSV, node tables, sum rules |
//! | [`lagrange`] | `nutate-lagrange` | energies → labelled linearized equations |
//! | [`damping`] | `nutate-damping` | nutation damper, rotor fuel, structural damping |
//! | [`core`] | `nutate-core` | shared types: linear model, modal data, ODE integrators, traits |
//! | [`spacecraft`] | `nutate-spacecraft` | the spacecraft description, resolution and assembly |
//! | [`stability`] | `nutate-stability` | eigenvalue stability, decay times, boundaries |
//! | [`montecarlo`] | `nutate-montecarlo` | Monte Carlo stability margins: probability of instability |
//! | [`sim`] | `nutate-sim` | nonlinear time-domain simulation |
//! | [`orbit`] | `nutate-orbit` | range-only orbit determination |
//! | [`reproduce`] | `nutate-reproduce` | the papers' figures, claims and report |
//!
//! [`config`] holds the whole-program configuration that the `nutate` command reads;
//! [`api`] holds the computations behind each subcommand, shared with the Python package;
//! [`output`] documents the JSON each command prints with `--json`.
//!
//! ```
//! let cfg = nutate::config::NutateConfig::default();
//! assert!(cfg.problems().is_empty());
//! ```

pub mod api;
pub mod config;
pub mod output;
pub mod schema;

pub use nutate_core as core;
pub use nutate_damping as damping;
pub use nutate_kinematics as kinematics;
pub use nutate_lagrange as lagrange;
pub use nutate_modal as modal;
pub use nutate_modes as modes;
pub use nutate_montecarlo as montecarlo;
pub use nutate_orbit as orbit;
pub use nutate_reproduce as reproduce;
pub use nutate_roots as roots;
pub use nutate_sim as sim;
pub use nutate_spacecraft as spacecraft;
pub use nutate_stability as stability;
pub use nutate_units as units;
