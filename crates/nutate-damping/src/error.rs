//! The error type of the crate.

/// Everything that can go wrong while building or evaluating a damping model.
///
/// Every variant carries the offending value so that the message alone locates the problem.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DampingError {
    /// A parameter is outside its physical range (non-finite, non-positive, …).
    #[error("invalid parameter {field} = {value:e}: {constraint}")]
    InvalidParameter {
        /// Dotted name of the parameter, e.g. `damper.mass`.
        field: String,
        /// The offending value.
        value: f64,
        /// The constraint it violates.
        constraint: String,
    },
    /// A damping coefficient or damping ratio is negative: it would feed energy in.
    #[error("negative damping {field} = {value:e}: a damper must not supply energy")]
    NegativeDamping {
        /// Dotted name of the parameter.
        field: String,
        /// The offending value.
        value: f64,
    },
    /// The hollow ratio c = r_f/R_f of the fuel's cylindrical void is outside [0, 1).
    #[error(
        "invalid parameter fuel.hollow_ratio = {value:e}: the hollow ratio c = r_f/R_f must be in [0, 1)"
    )]
    HollowRatioOutOfRange {
        /// The offending value.
        value: f64,
    },
    /// The pendulum arm b_d is zero (or negative): the damper angles would be inert.
    #[error(
        "invalid parameter damper.arm_length = {value:e} m: the pendulum arm b_d must be finite and > 0"
    )]
    ZeroArm {
        /// The offending value (m).
        value: f64,
    },
    /// The damper arm is (nearly) perpendicular to the spin axis: one damper angle moves nothing.
    #[error(
        "damper.arm_direction = {direction:?} has spin-axis component {axial:e} (need |a3 · u| ≥ 1e-6 \
         after normalisation): rotation about the arm itself would be an inert coordinate"
    )]
    DegenerateArmDirection {
        /// The direction as given (platform axes).
        direction: [f64; 3],
        /// Its normalised component along the spin axis a3.
        axial: f64,
    },
    /// The damper cannot be tuned to the nutation frequency (Eq. 3): ω_N is zero or not finite,
    /// typically because there is no spin.
    #[error(
        "damper cannot be tuned: nutation frequency ω_N = {nutation_frequency:e} rad/s (no spin?)"
    )]
    Untunable {
        /// The nutation frequency offered for tuning (rad/s).
        nutation_frequency: f64,
    },
    /// An energy-sink estimate with the nutation frequency equal to a body's spin rate.
    #[error(
        "energy sink singular: nutation frequency λ = {lambda:e} rad/s equals body spin rate Ω = {body_rate:e} rad/s"
    )]
    SingularEnergySink {
        /// Inertial nutation frequency λ (rad/s).
        lambda: f64,
        /// Body spin rate Ω_k (rad/s).
        body_rate: f64,
    },
    /// A damper coordinate is missing from the coordinate list it is scattered into.
    #[error("coordinate '{name}' of the damper is not among the system's coordinates")]
    UnknownCoordinate {
        /// The missing coordinate name.
        name: String,
    },
    /// The Lagrange builder refused a coordinate, frame or component this crate added.
    #[error("lagrange builder: {0}")]
    Lagrange(#[from] nutate_lagrange::LagrangeError),
    /// A motion vector does not have one entry per coordinate of the model.
    #[error("{what}: expected length {expected}, got {got}")]
    DimensionMismatch {
        /// Which argument.
        what: String,
        /// Expected length.
        expected: usize,
        /// Supplied length.
        got: usize,
    },
}

impl DampingError {
    /// The error as seen from an enclosing configuration section `prefix` (e.g.
    /// `"satellite."`): every parameter error becomes an [`DampingError::InvalidParameter`] or
    /// [`DampingError::NegativeDamping`] whose field is the full dotted key.
    #[must_use]
    pub fn under(self, prefix: &str) -> Self {
        let key = |f: &str| format!("{prefix}{f}");
        match self {
            Self::InvalidParameter {
                field,
                value,
                constraint,
            } => Self::InvalidParameter {
                field: key(&field),
                value,
                constraint,
            },
            Self::NegativeDamping { field, value } => Self::NegativeDamping {
                field: key(&field),
                value,
            },
            Self::ZeroArm { value } => Self::InvalidParameter {
                field: key("damper.arm_length"),
                value,
                constraint: "the pendulum arm b_d must be finite and > 0 (m)".into(),
            },
            Self::HollowRatioOutOfRange { value } => Self::InvalidParameter {
                field: key("fuel.hollow_ratio"),
                value,
                constraint: "the hollow ratio c = r_f/R_f must be in [0, 1)".into(),
            },
            Self::DegenerateArmDirection { direction, axial } => Self::InvalidParameter {
                field: key("damper.arm_direction"),
                value: axial,
                constraint: format!(
                    "the normalised direction {direction:?} needs a spin-axis component |a3 · u| \
                     >= 1e-6 (rotation about the arm itself would be an inert coordinate)"
                ),
            },
            other => other,
        }
    }
}

/// `Err(InvalidParameter)` unless `value` is finite and in `[min, max]` (unit `unit`).
pub(crate) fn within(
    field: impl core::fmt::Display,
    value: f64,
    min: f64,
    max: f64,
    unit: &str,
) -> Result<f64, DampingError> {
    if value.is_finite() && (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(DampingError::InvalidParameter {
            field: field.to_string(),
            value,
            constraint: format!("must be finite and in [{min:e}, {max:e}] {unit}"),
        })
    }
}

/// `Err(InvalidParameter)` unless `value` is finite and `> 0`.
pub(crate) fn positive(field: &str, value: f64) -> Result<f64, DampingError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(DampingError::InvalidParameter {
            field: field.to_string(),
            value,
            constraint: "must be finite and > 0".into(),
        })
    }
}

/// `Err` unless `value` is a finite, non-negative damping quantity.
pub(crate) fn non_negative_damping(field: &str, value: f64) -> Result<f64, DampingError> {
    if !value.is_finite() {
        Err(DampingError::InvalidParameter {
            field: field.to_string(),
            value,
            constraint: "must be finite".into(),
        })
    } else if value < 0.0 {
        Err(DampingError::NegativeDamping {
            field: field.to_string(),
            value,
        })
    } else {
        Ok(value)
    }
}

/// `Err(InvalidParameter)` unless `value` is finite.
pub(crate) fn finite(field: &str, value: f64) -> Result<f64, DampingError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(DampingError::InvalidParameter {
            field: field.to_string(),
            value,
            constraint: "must be finite".into(),
        })
    }
}
