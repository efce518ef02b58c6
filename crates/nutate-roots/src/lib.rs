//! Bracketed scalar root finding for the Nutate workspace: given a continuous f and an
//! interval [a, b] over which f changes sign, find x with f(x) = 0 to a stated tolerance, or
//! say precisely why not.
//!
//! One method, Brent's (1973): superlinear on smooth functions, guaranteed to converge on
//! any continuous one (at worst in about the square of the bisection count), and it never
//! leaves the bracket. Every natural frequency of
//! `nutate-modes` and every stability boundary of `nutate-stability` is refined by it.
//!
//! - [`brent`] for a plain `f64 → f64` function, [`try_brent`] for one that can fail (its
//!   error is passed through in [`RootError::Function`]);
//! - [`Options`]: absolute and relative x tolerance and an iteration cap, SciPy's defaults;
//! - [`Root`]: x, f(x), the evaluations used and the final bracket width;
//! - [`RootError`]: not bracketed, non-finite value, invalid interval or tolerance, no
//!   convergence, each with the offending values;
//! - [`golden_section`]: the minimum of a unimodal function on a bracket (same options and
//!   errors), for the searches that look for an extremum rather than a zero.
//!
//! The algorithm, its termination test and the error semantics are in `docs/roots.md`.
//!
//! # Example
//! Kepler's equation E − e sin E = M for the eccentric anomaly E (rad), bracketed by
//! [M − e, M + e] since |E − M| = e|sin E| ≤ e:
//! ```
//! use nutate_roots::{Options, brent};
//! let (e, m) = (0.3_f64, 1.0_f64);
//! let opts = Options::default().with_xtol(1e-14);
//! let root = brent(|ea| ea - e * ea.sin() - m, m - e, m + e, opts)?;
//! assert!(root.bracket_width <= 1e-14 + opts.rtol * root.x.abs());
//! // |f'| ≤ 1 + e, so the residual is at most (1 + e)·width plus rounding.
//! let residual = root.x - e * root.x.sin() - m;
//! assert!(residual.abs() <= (1.0 + e) * root.bracket_width + 4.0 * f64::EPSILON);
//! # Ok::<(), nutate_roots::RootError>(())
//! ```
//!
//! A function that can fail keeps its own error type:
//! ```
//! use nutate_roots::{Options, try_brent};
//! let ln = |x: f64| if x > 0.0 { Ok(x.ln()) } else { Err("ln of a non-positive number") };
//! let err = try_brent(ln, -1.0, 2.0, Options::default()).unwrap_err();
//! assert_eq!(err.solver_error(), Err("ln of a non-positive number"));
//! let root = try_brent(ln, 0.5, 2.0, Options::default()).unwrap();
//! assert!((root.x - 1.0).abs() <= root.bracket_width);
//! ```

mod brent;
mod error;
mod golden;
mod options;

pub use brent::{Root, brent, try_brent};
pub use error::RootError;
pub use golden::{Minimum, golden_section};
pub use options::{MIN_RTOL, Options};
