//! Nonlinear time-domain models of the dual-spin satellite, written independently of the
//! linearizer and integrated on the shared ODE trait of `nutate-core` (classical RK4): the
//! second method that checks the eigenvalues in the time domain.
//!
//! * [`rigid`] — Newton–Euler for the carrier and the fuel body, Lagrange for the pendulum
//!   with the two-body reduced mass; the fitted envelope decay rate against Re N.
//! * [`lumped`] — the flexible satellite as a lumped-mass model (the wings as Gauss-point
//!   particles moving on their continuum mode shapes, Kane's equations with every kinematic
//!   nonlinearity kept); started on the linear nutation eigenvector and fitted for the growth
//!   rate and frequency.
//! * [`linear`] — a vehicle of any topology (`nutate_spacecraft::Vehicle`): its full linear
//!   equations integrated from the nutation eigenvector, the fit against the eigenvalue (a
//!   check of the eigen-analysis, not of the linearization).
//!
//! ```
//! use nutate_sim::rigid::fit_nutation_rate;
//! use nutate_spacecraft::Spacecraft;
//! let sat = Spacecraft::default().resolve()?;
//! // 60 s of a small nutation (h = 0.01 s): the envelope decays (Re N < 0).
//! let fit = fit_nutation_rate(&sat, 1e-4, 60.0, 10.0, 0.01)?;
//! assert!(fit.growth_rate < 0.0);
//! # Ok::<(), nutate_sim::SimError>(())
//! ```

mod error;
pub mod linear;
pub mod lumped;
pub mod pendulum;
pub mod rigid;

pub use error::SimError;
