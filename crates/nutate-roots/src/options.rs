//! Termination settings.

use crate::RootError;

/// The smallest admissible relative tolerance, 4ε ≈ 8.9e-16: a bracket narrower than
/// 4ε|x| is about two floating-point spacings wide, and steps below it could not move x.
pub const MIN_RTOL: f64 = 4.0 * f64::EPSILON;

/// When to stop. The search ends once the bracket known to hold the sign change is no wider
/// than `xtol + rtol·|x|` (x the current best point), or f(x) = 0 exactly.
///
/// The defaults are those of SciPy's `brentq`, so results compare one to one:
/// `xtol = 2e-12`, `rtol = 4ε` ([`MIN_RTOL`]), `max_iter = 100`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[must_use]
pub struct Options {
    /// Absolute tolerance on x, in the units of x; finite and ≥ 0. Set it > 0 if the root
    /// may be at x = 0, where the relative part vanishes.
    pub xtol: f64,
    /// Relative tolerance on x (dimensionless); finite and ≥ [`MIN_RTOL`].
    pub rtol: f64,
    /// Cap on the function evaluations after the two at the interval ends.
    pub max_iter: usize,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            xtol: 2e-12,
            rtol: MIN_RTOL,
            max_iter: 100,
        }
    }
}

impl Options {
    /// These options with absolute tolerance `xtol` (units of x).
    pub const fn with_xtol(self, xtol: f64) -> Self {
        Self { xtol, ..self }
    }

    /// These options with relative tolerance `rtol`.
    pub const fn with_rtol(self, rtol: f64) -> Self {
        Self { rtol, ..self }
    }

    /// These options with iteration cap `max_iter`.
    pub const fn with_max_iter(self, max_iter: usize) -> Self {
        Self { max_iter, ..self }
    }

    /// Checks the tolerances' ranges.
    ///
    /// # Errors
    /// [`RootError::InvalidTolerance`] naming the first field out of range.
    pub fn validate<E>(&self) -> Result<(), RootError<E>> {
        if !(self.xtol.is_finite() && self.xtol >= 0.0) {
            return Err(RootError::InvalidTolerance {
                name: "xtol",
                value: self.xtol,
                constraint: "must be finite and >= 0",
            });
        }
        if !(self.rtol.is_finite() && self.rtol >= MIN_RTOL) {
            return Err(RootError::InvalidTolerance {
                name: "rtol",
                value: self.rtol,
                constraint: "must be finite and >= 4 * f64::EPSILON",
            });
        }
        Ok(())
    }

    /// Half the admissible bracket width at `x`: Brent's `tol1`, also the smallest step.
    /// Written as (rtol/2)|x| + xtol/2 so that with rtol = 4ε it is bit for bit Brent's
    /// 2ε|x| + xtol/2 (halving is exact).
    pub(crate) fn half_tolerance(&self, x: f64) -> f64 {
        0.5 * self.rtol * x.abs() + 0.5 * self.xtol
    }
}
