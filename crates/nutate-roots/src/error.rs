//! The crate's error type.

use std::convert::Infallible;

/// Why a root was not found. `E` is the error type of a fallible function (see
/// [`try_brent`](crate::try_brent)); for a plain `f64 → f64` function it is [`Infallible`], so
/// the [`RootError::Function`] variant cannot occur.
///
/// Every variant carries the values that caused it; `x` and the interval ends are in the
/// units of the function's argument, function values in the units of its result.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RootError<E = Infallible> {
    /// f(a) and f(b) are non-zero with the same sign, so `[a, b]` does not bracket a root.
    #[error(
        "[{a:e}, {b:e}] does not bracket a root: f(a) = {fa:e} and f(b) = {fb:e} have the same sign"
    )]
    NotBracketed {
        /// The first end of the interval as given.
        a: f64,
        /// The second end of the interval as given.
        b: f64,
        /// f(a).
        fa: f64,
        /// f(b).
        fb: f64,
    },
    /// The function returned NaN or ±∞.
    #[error("f({x:e}) = {value} is not finite")]
    NonFinite {
        /// Where the function was evaluated.
        x: f64,
        /// What it returned.
        value: f64,
    },
    /// An end of the interval is NaN or ±∞.
    #[error("invalid interval [{a}, {b}]: both ends must be finite")]
    InvalidInterval {
        /// The first end as given.
        a: f64,
        /// The second end as given.
        b: f64,
    },
    /// A tolerance in [`Options`](crate::Options) is outside its range.
    #[error("invalid tolerance {name} = {value:e}: {constraint}")]
    InvalidTolerance {
        /// The field of [`Options`](crate::Options) (`xtol` or `rtol`).
        name: &'static str,
        /// Its value.
        value: f64,
        /// The range it must lie in.
        constraint: &'static str,
    },
    /// The bracket did not shrink below the tolerance within the iteration cap.
    #[error(
        "no convergence within {iterations} iterations: the solution is still only known to lie in \
         [{lo:e}, {hi:e}]"
    )]
    NoConvergence {
        /// The iteration cap that was reached.
        iterations: usize,
        /// Lower end of the last bracket.
        lo: f64,
        /// Upper end of the last bracket.
        hi: f64,
    },
    /// The caller's function failed; its error is passed through unchanged.
    #[error("the function failed at x = {x:e}")]
    Function {
        /// Where the function was evaluated.
        x: f64,
        /// The function's own error.
        source: E,
    },
}

impl<E> RootError<E> {
    /// Separates the solver's own failures from the function's: `Ok` with the solver's
    /// error (now free of `E`), or `Err` with the error the function returned. Lets a caller
    /// whose function already fails with its own error type pass that error on unchanged.
    ///
    /// # Errors
    /// `Err(source)` for [`RootError::Function`].
    pub fn solver_error(self) -> Result<RootError, E> {
        Ok(match self {
            Self::NotBracketed { a, b, fa, fb } => RootError::NotBracketed { a, b, fa, fb },
            Self::NonFinite { x, value } => RootError::NonFinite { x, value },
            Self::InvalidInterval { a, b } => RootError::InvalidInterval { a, b },
            Self::InvalidTolerance {
                name,
                value,
                constraint,
            } => RootError::InvalidTolerance {
                name,
                value,
                constraint,
            },
            Self::NoConvergence { iterations, lo, hi } => {
                RootError::NoConvergence { iterations, lo, hi }
            }
            Self::Function { source, .. } => return Err(source),
        })
    }
}
