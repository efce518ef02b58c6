//! The shared types of the Nutate workspace: what two or more of its crates exchange.
//!
//! * [`LinearModel`] — labelled linear equations of motion `M q̈ + (G + D) q̇ + (K + H) q = 0`
//!   (every row and column a named [`Coordinate`] in a group), with the reduction to a
//!   first-order [`StateSpace`] that drops cyclic coordinates (the paper's treatment of the
//!   attitude angles α1, α2, whose rates alone enter).
//! * [`ModalData`] — an appendage in hybrid coordinates (Likins): its rigid mass properties
//!   about its mount and its fixed-base modes with the momentum and angular-momentum
//!   coefficients P_i, H_i. Produced by `nutate-modes` (or a modal file), consumed by the
//!   energy builder of `nutate-lagrange`.
//! * [`ode`] — the first-order system trait [`OdeSystem`] and its integrators: classical RK4
//!   ([`ode::rk4_step`]) and adaptive Runge–Kutta–Fehlberg 7(8) ([`ode::integrate`]).
//! * [`Assembler`] and [`GrowthRate`] — the traits through which a spacecraft description
//!   becomes a linear model and a stability boundary becomes a root-finding problem.
//! * [`serde_rows`] — matrices as nested row-major lists in JSON and TOML.
//! * [`max_abs`] — the largest magnitude of a slice, as nalgebra's `amax`, vectorized.
//!
//! ```
//! use nutate_core::{Coordinate, LinearModel};
//!
//! // A spinning symmetric rigid body (I_t = 2, spin momentum h = 3): two cyclic rates.
//! let coords = vec![Coordinate::new("alpha1", "nutation"), Coordinate::new("alpha2", "nutation")];
//! let mut m = LinearModel::zeros(coords);
//! m.mass[(0, 0)] = 2.0;
//! m.mass[(1, 1)] = 2.0;
//! m.gyroscopic[(0, 1)] = 3.0;
//! m.gyroscopic[(1, 0)] = -3.0;
//! let ss = m.state_space(|c| c.group == "nutation")?;
//! assert_eq!(ss.a.nrows(), 2); // rates only: the angles are cyclic
//! // Nutation frequency h / I_t = 1.5 rad/s: A = [[0, -1.5], [1.5, 0]].
//! assert!((ss.a[(1, 0)] - 1.5).abs() < 1e-15);
//! # Ok::<(), nutate_core::CoreError>(())
//! ```

mod error;
mod linear;
mod max_abs;
mod modal;
pub mod ode;
mod rounding;
pub mod serde_rows;
mod state;
mod traits;

pub use error::CoreError;
pub use linear::{Coordinate, LinearModel, MatrixKind};
pub use max_abs::max_abs;
pub use modal::{AppendageMode, ModalData, SpinIntegrals};
pub use ode::{OdeState, OdeSystem, VectorState};
pub use state::StateSpace;
pub use traits::{Assembler, GrowthRate};
