//! Exact natural modes of a FRUSA-type solar array wing (Cherchas & Hughes, "Solar Array
//! Flexibility", Table 1, Figs. 2–3, Fig. 6 caption), with a Wittrick–Williams guarantee that
//! no mode is missed.
//!
//! Model: two Euler–Bernoulli beam-column booms clamped at the root and compressed by the
//! blanket tension (N = P·W/2 each); a membrane blanket in uniform tension P per unit width,
//! attached only at the root and at the rigid tip piece; pinned or moment-connected tip.
//! Three classes (bending, twisting, lateral) each reduce to one beam-column, one string and
//! one tip node. The characteristic function is an entire 5×5 determinant (no string poles,
//! no cosh overflow); roots are isolated by the exact mode count and refined by Brent to
//! 1e-12 relative. Mass-normalised mode shapes and the modal integrals of the hybrid-coordinate
//! method are in [`shapes`]; an independent finite-element model in [`fe`]; calibration to
//! target frequencies in [`calibrate`]; the tension sweep of Fig. 3 in [`sweep`].
//! See docs/modes.md for the derivation and the validation record.
//!
//! ```
//! use nutate_modes::{ArrayConfig, ModeClass, natural_frequencies_hz};
//! let array = ArrayConfig::default(); // the paper's low-frequency array, calibrated
//! let f = natural_frequencies_hz(&array, ModeClass::Bending, 3).unwrap();
//! assert!((f[0] - 0.513).abs() < 1e-6);
//! let t = natural_frequencies_hz(&array, ModeClass::Twisting, 1).unwrap();
//! assert!((t[0] - 0.542).abs() < 1e-6);
//! ```

pub mod calibrate;
pub mod class;
pub mod config;
pub mod critical;
pub mod dynamic;
mod error;
pub mod fe;
pub mod field;
pub mod frequencies;
mod memo;
mod quadrature;
pub mod roots;
pub mod shapes;
mod small;
pub mod sweep;
mod validation;
mod wing;
mod wing_mode;

pub use config::{ArrayConfig, ModeClass, Table1English, TipConnection};
pub use critical::{array_critical_tension, critical_tension, euler_tension};
pub use error::ModesError;
pub use frequencies::{
    ArrayFrequencies, array_frequencies, count_below, natural_frequencies, natural_frequencies_hz,
};
pub use shapes::{ModeShape, modal_data, mode_shapes};
pub use sweep::{SweepPoint, tension_sweep};
pub use wing::{RigidWing, Wing};
pub use wing_mode::{WingMode, mode_name};

/// Largest number of modes one call may ask for per class.
pub const MAX_MODES: usize = 2000;
