//! Range-only orbit determination of a synchronous tracker and a subsynchronous target.
//!
//! WIP
//!
//! ```
//! let _ = nutate_orbit::OdConfig::default();
//! ```

pub mod config;
pub mod constants;
pub mod elements;
mod error;
pub mod force;
pub mod integrator;
pub mod io;
pub mod estimate;
pub mod kepler;
pub mod measurement;
pub mod observability;
pub mod plots;
pub mod propagate;
pub mod simulate;
pub mod solve;

pub use error::OrbitError;

/// Cartesian state [r; v] of one satellite, m and m/s, geocentric inertial frame.
pub type State6 = nalgebra::Vector6<f64>;
/// 6×6 matrix (state transition matrix, covariance of one satellite).
pub type Matrix6 = nalgebra::Matrix6<f64>;

pub use config::OdConfig;
