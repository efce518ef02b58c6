//! The error type of the crate.

/// Everything that can go wrong while building or analysing the satellite model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StabilityError {
    /// A configuration or input parameter is outside its physical range.
    #[error("invalid parameter {field} = {value}: {constraint}")]
    InvalidParameter {
        /// Dotted name of the parameter.
        field: String,
        /// The offending value.
        value: f64,
        /// The constraint it violates.
        constraint: String,
    },
    /// A non-numeric setting is missing or contradicts another (the field and what it needs).
    #[error("invalid setting {field}: {constraint}")]
    InvalidSetting {
        /// Dotted name of the setting.
        field: String,
        /// What it must be.
        constraint: String,
    },
    /// The rotor spin rate is zero (or non-finite): there is no dual-spin nominal motion.
    #[error("spin rate {value} rad/s: a dual-spin analysis needs a non-zero finite rotor rate")]
    ZeroSpinRate {
        /// The offending spin rate [rad/s].
        value: f64,
    },
    /// The nominal motion (despun platform, rotor spinning at ω_s) is not a solution of the
    /// equations of motion, so linearizing about it would be meaningless.
    #[error("nominal motion is not an equilibrium: {term} = {value} ({reason})")]
    NotEquilibrium {
        /// The offending term (e.g. `rotor.cm_offset[0]`, or a residual generalized force).
        term: String,
        /// Its value (SI).
        value: f64,
        /// Why it breaks the nominal motion.
        reason: String,
    },
    /// Spin and transverse variables are coupled (the paper's mass balancing is violated),
    /// so the transverse equations cannot be analysed alone.
    #[error(
        "spin and transverse variables are coupled: {term} = {value:e} (balance the platform/array mount, paper's decoupling conditions)"
    )]
    NotDecoupled {
        /// The largest coupling entry, as `matrix[row, column]`.
        term: String,
        /// Its value (SI).
        value: f64,
    },
    /// An attitude angle α1 or α2 appears undifferentiated: the paper's reduction that keeps
    /// only their rates is not valid.
    #[error("attitude angle {coordinate} is not cyclic: |{matrix} column| = {value:e}")]
    NotCyclic {
        /// The coordinate.
        coordinate: String,
        /// The matrix with the non-zero column (K or H).
        matrix: String,
        /// Largest entry of the column.
        value: f64,
    },
    /// The mass matrix is not positive definite.
    #[error("mass matrix is not positive definite (smallest pivot {pivot:e})")]
    SingularMass {
        /// The offending pivot.
        pivot: f64,
    },
    /// The eigen-solver failed or an eigenpair failed its residual check.
    #[error("eigen-solver failure: {0}")]
    Eigen(String),
    /// No nutation mode could be identified.
    #[error("no mode with nutation (alpha-rate) content was found")]
    NoNutationMode,
    /// A root bracket does not bracket a sign change.
    #[error(
        "no sign change of {what} between {lo:e} and {hi:e}{}",
        bracket_values(*.f_lo, *.f_hi)
    )]
    NoBracket {
        /// What was searched.
        what: String,
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
        /// The searched function at the lower end, where it was evaluated.
        f_lo: Option<f64>,
        /// The searched function at the upper end, where it was evaluated.
        f_hi: Option<f64>,
    },
    /// A time integration left the finite numbers: the motion diverged (too large an
    /// amplitude for the model, or too long a step for its fastest mode).
    #[error(
        "the integration diverged at t = {time} s (step {step} s): the state is no longer finite; reduce the amplitude or the step"
    )]
    Diverged {
        /// Time reached \[s\].
        time: f64,
        /// Step used \[s\].
        step: f64,
    },
    /// An iteration did not converge.
    #[error("{what} did not converge after {iterations} iterations")]
    NoConvergence {
        /// What was iterated.
        what: String,
        /// Iterations used.
        iterations: usize,
    },
    /// The assembly through nutate-lagrange failed.
    #[error("assembly: {0}")]
    Assembly(String),
    /// A root search failed other than by a missing sign change or the iteration cap (those
    /// are [`Self::NoBracket`] and [`Self::NoConvergence`]): a non-finite function value, end
    /// or tolerance.
    #[error("{what}: {error}")]
    Root {
        /// What was searched.
        what: String,
        /// The root finder's error, with the offending values.
        error: nutate_roots::RootError,
    },
}

/// Checks `value` is finite and `> 0`.
pub(crate) fn positive(field: &str, value: f64) -> Result<f64, StabilityError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(field, value, "must be finite and > 0"))
    }
}

/// Checks `value` is finite and `>= 0`.
pub(crate) fn non_negative(field: &str, value: f64) -> Result<f64, StabilityError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(invalid(field, value, "must be finite and >= 0"))
    }
}

/// Checks `value` is finite.
pub(crate) fn finite(field: &str, value: f64) -> Result<f64, StabilityError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(invalid(field, value, "must be finite"))
    }
}

/// An [`StabilityError::InvalidParameter`].
pub(crate) fn invalid(field: &str, value: f64, constraint: &str) -> StabilityError {
    StabilityError::InvalidParameter {
        field: field.to_string(),
        value,
        constraint: constraint.to_string(),
    }
}

/// The evaluated end values of a failed bracket, for [`StabilityError::NoBracket`]'s message.
fn bracket_values(f_lo: Option<f64>, f_hi: Option<f64>) -> String {
    match (f_lo, f_hi) {
        (Some(a), Some(b)) => format!(" (f = {a:e} and {b:e})"),
        (Some(a), None) => format!(" (f = {a:e} at the lower end)"),
        (None, Some(b)) => format!(" (f = {b:e} at the upper end)"),
        (None, None) => String::new(),
    }
}
