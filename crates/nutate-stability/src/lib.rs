//! Eigenvalue stability of the dual-spin satellite (Cherchas & Hughes 1973), rigid or with
//! flexible wings: the eigen-analysis of the transverse model with labelled modes, the
//! nutation mode and its decay time, the ε verdict, and stability boundaries in the damper
//! coefficient c_d and the inertia ratio R found by root finding on a growth-rate problem
//! ([`nutate_core::GrowthRate`]).
//!
//! Layers: [`eigen`] (solvers with a residual check) → [`analysis`] (modes, participation,
//! nutation mode, verdict; [`analyze`] is the one entry point for a single analysis) →
//! [`family`] (a description with R, ω_s, c_d varied, wing modes computed once) →
//! [`track`]/[`path`] (the nutation family followed along a parameter) → [`boundary`] (the
//! solvers) → [`refine`] (adaptive curves), [`sweep`] (grids).
//!
//! ```
//! use nutate_spacecraft::Spacecraft;
//! use nutate_stability::{AnalysisOptions, analyze};
//! let report = analyze(&Spacecraft::default(), &AnalysisOptions::default())?;
//! // The default (R = 0.448, ω_s = 7.65 rad/s, c_d = 0.015 lb-s/ft) is stable, and its
//! // nutation frequency is close to Eq. 3's ω_N = R ω_s.
//! assert!(report.verdict.is_stable());
//! let n = report.nutation();
//! assert!((n.frequency / report.eq3_nutation_frequency - 1.0).abs() < 0.05);
//! # Ok::<(), nutate_stability::StabilityError>(())
//! ```

mod affine;
pub mod analysis;
mod blocks;
pub mod boundary;
pub mod eigen;
mod error;
pub mod family;
pub(crate) mod linalg;
pub mod path;
pub mod refine;
mod roots;
pub mod sweep;
pub mod track;
pub mod vehicle;

pub use analysis::{AnalysisOptions, EigenReport, Mode, Verdict, analyze, analyze_model};
pub use eigen::C64;
pub use eigen::Solver;
pub use error::StabilityError;
pub use family::{Family, Parameter, with_parameter};
pub use nutate_eigen::EigenError;
pub use vehicle::{VehicleOptions, VehicleReport, analyze_vehicle, analyze_vehicle_reusing};
