//! Eigenvalue stability of the rigid dual-spin satellite (Cherchas & Hughes 1973): the
//! linearized nutation equations, their eigen-analysis with labelled modes, nutation decay
//! times, and stability boundaries in the damper coefficient c_d and inertia ratio R found by
//! root finding (Figs. 5, 7 and 10 of the paper, array rigid).
//!
//! ```
//! use nutate_stability::{analyze, SatelliteConfig};
//! let report = analyze(&SatelliteConfig::default()).unwrap();
//! // The default (R = 0.45, ω_s = 7.65 rad/s, c_d = 0.015 lb-s/ft) is stable, and its
//! // nutation frequency is close to Eq. 3's ω_N = R ω_s.
//! assert!(report.verdict.is_stable());
//! let n = &report.modes[report.nutation_mode];
//! assert!((n.frequency / report.eq3_nutation_frequency - 1.0).abs() < 0.05);
//! ```

pub mod analysis;
pub mod assembly;
pub mod boundary;
pub mod config;
pub mod eigen;
mod error;
pub mod flexible;
pub mod linalg;
pub mod mass;
pub mod model;
pub mod nonlinear;
pub mod path;
pub mod reference;
pub mod roots;
pub mod satellite;
pub mod sweep;
pub mod track;

pub use analysis::{EigenReport, Mode, Verdict, analyze, analyze_model};
pub use config::{BodyMode, FuelBodyModel, SatelliteConfig};
pub use error::StabilityError;
pub use model::{Group, MatrixModel, StateSystem};
pub use satellite::Satellite;
