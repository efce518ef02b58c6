//! From kinetic and potential energy to labelled linear equations of motion, automatically.
//!
//! The first paper writes T (Eq. 7), U (Eq. 8) and generalized forces (Eqs. 9–12) and
//! linearizes Lagrange's equations (Eq. 4) by hand. Here a model is a [`System`] of
//! generalized coordinates ([`CoordinateRegistry`]), frames ([`FrameDef`]) and
//! [`Component`]s; every energy is computed with the truncated second-order polynomial scalar
//! [`Series`] (and [`Jet`], a series with its time derivative), which implements
//! [`nutate_kinematics::Real`] so that the generic rotation code of `nutate-kinematics` yields
//! rotation matrices and angular velocities already expanded to second order. From the
//! second-order Lagrangian the linear equations
//!
//! ```text
//! M q̈ + (G + D) q̇ + (K + H) q = f0
//! ```
//!
//! follow exactly ([`LinearSystem`]), with M, K, D symmetric, G, H skew, every row and column
//! labelled, and f0 the residual of the nominal motion (checked to be zero by
//! [`System::linearize`]). See `docs/lagrange.md`.
//!
//! ```
//! use nutate_lagrange::{System, components::{CoordinateInertia, CoordinateSpring}};
//! let mut sys = System::new();
//! let x = sys.add_coordinate("x", "oscillator").unwrap();
//! sys.add(CoordinateInertia::new(x, 3.0).unwrap());
//! sys.add(CoordinateSpring::new(x, 12.0, 0.0).unwrap());
//! let lin = sys.linearize().unwrap();
//! assert_eq!(lin.names(), vec!["x"]);
//! assert!((lin.stiffness[(0, 0)] / lin.mass[(0, 0)] - 4.0).abs() < 1e-12);
//! ```

mod component;
pub mod components;
mod coords;
mod coupling;
mod error;
pub mod example;
mod frame_state;
mod frames;
mod jet;
mod key;
mod linear;
pub mod listing;
mod series;
mod shared;
mod system;

pub use component::{Component, Context, Contribution, LinearCoefficients, Part, debug_key};
pub use coords::{CoordId, Coordinate, CoordinateRegistry};
pub use coupling::{CouplingEntry, CouplingReport, GroupLink};
pub use error::{JsonError, LagrangeError};
pub use frame_state::{FrameId, FrameState};
pub use frames::{Angle, AngleFn, FrameDef, Offset};
pub use jet::Jet;
pub use key::{CacheKey, KeyPart};
pub use linear::{LinearSystem, MatrixKind, QuadraticForm};
pub use nutate_kinematics::{Axis, EulerSequence};
pub use series::Series;
pub use system::{CHECK_TOLERANCE, Expansion, ExpansionCache, System};
