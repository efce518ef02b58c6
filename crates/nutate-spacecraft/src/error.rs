//! The error type of the crate.

use nutate_roots::RootError;

/// Everything that can go wrong while describing, resolving or assembling the spacecraft.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SpacecraftError {
    /// A configuration parameter is outside its physical range.
    #[error("invalid parameter {field} = {value:e}: {constraint}")]
    InvalidParameter {
        /// Dotted name of the parameter.
        field: String,
        /// The offending value.
        value: f64,
        /// The constraint it violates.
        constraint: String,
    },
    /// A non-numeric setting is missing or contradicts another.
    #[error("invalid setting {field}: {constraint}")]
    InvalidSetting {
        /// Dotted name of the setting.
        field: String,
        /// What it must be.
        constraint: String,
    },
    /// The rotor spin rate is zero or not finite: there is no dual-spin nominal motion.
    #[error(
        "satellite.spin_rate = {value:e} rad/s: a dual-spin analysis needs a non-zero finite rotor rate"
    )]
    ZeroSpinRate {
        /// The offending spin rate (rad/s).
        value: f64,
    },
    /// The nominal motion (despun platform, rotor spinning at ω_s) is not a solution of the
    /// equations of motion, so linearizing about it would be meaningless.
    #[error("nominal motion is not an equilibrium: {term} = {value:e} ({reason})")]
    NotEquilibrium {
        /// The offending term (a configuration key, or a residual generalized force).
        term: String,
        /// Its value (SI).
        value: f64,
        /// Why it breaks the nominal motion.
        reason: String,
    },
    /// Spin and transverse variables are coupled (the paper's mass balancing is violated),
    /// so the transverse equations cannot be analysed alone.
    #[error(
        "spin and transverse variables are coupled: {term} = {value:e} (the paper's decoupling \
         conditions: balance satellite.platform.cm_position, the products of \
         satellite.platform.inertia and satellite.array_mount.offset/cant_angle)"
    )]
    NotDecoupled {
        /// The largest coupling entry, as `matrix[row, column]`.
        term: String,
        /// Its value (SI).
        value: f64,
    },
    /// The hand-derived reference model does not cover this configuration (it is the paper's
    /// topology only: damper hinged on the spin axis with its arm along it, fuel tank on the
    /// axis).
    #[error("the reference (hand-derived) model does not cover {field}: {reason}")]
    ReferenceUnsupported {
        /// The configuration key outside the reference model.
        field: String,
        /// What the reference model assumes.
        reason: String,
    },
    /// A root search (rotor radius for a target inertia ratio) failed.
    #[error("{what}: {source}")]
    Root {
        /// What was searched.
        what: String,
        /// The root finder's error.
        #[source]
        source: RootError,
    },
    /// The array (wing) section is invalid or its modes failed.
    #[error("wing: {0}")]
    Modes(#[from] nutate_modes::ModesError),
    /// A damper or fuel section is invalid.
    #[error("{0}")]
    Damping(#[from] nutate_damping::DampingError),
    /// The energy builder refused the model.
    #[error("energy builder: {0}")]
    Lagrange(#[from] nutate_lagrange::LagrangeError),
    /// A mass-property computation failed.
    #[error("mass properties: {0}")]
    Kinematics(#[from] nutate_kinematics::KinematicsError),
    /// A linear-model operation failed.
    #[error(transparent)]
    Core(#[from] nutate_core::CoreError),
    /// The residual flexibility is asked for but no mode is truncated: the appendage keeps
    /// every mode its data hold (or, for a FRUSA wing, every mode computed per class).
    #[error(
        "{field}: the residual flexibility corrects truncated modes, but all {available} \
         modes of the appendage are kept ({kept}): keep fewer (retained_modes, \
         model.frusa.modes) or give more modes"
    )]
    NoTruncatedModes {
        /// The field (`vehicle.appendages[0].residual_flexibility`).
        field: String,
        /// Modes kept.
        kept: usize,
        /// Modes available (in the data, or computed).
        available: usize,
    },
    /// The equations of motion depend on time because a part mounted on a rotor turns with
    /// it relative to the bus, in whose axes the equations are written, and is not symmetric
    /// about the spin axis.
    #[error(
        "{field}: {part:?} turns with rotor {rotor:?} relative to the bus and is not symmetric \
         about its spin axis, so the linear equations are periodic in time (Floquet analysis \
         is not offered): mount it on the bus, or make it axisymmetric on the spin axis \
         ({source})"
    )]
    Periodic {
        /// The mount's field (`vehicle.appendages[i].on`, `vehicle.dampers[i].on`).
        field: String,
        /// The part's name.
        part: String,
        /// The rotor it is mounted on.
        rotor: String,
        /// The builder's finding: the first coefficient that changes in time (boxed: the
        /// error stays small).
        #[source]
        source: Box<nutate_lagrange::LagrangeError>,
    },
    /// A modal file of an appendage could not be read or fails its checks.
    #[error("{field}")]
    ModalFile {
        /// The appendage's field (`vehicle.appendages[i].model.modal_file.file`).
        field: String,
        /// The reader's error.
        #[source]
        source: ModalFileSource,
    },
}

/// A `nutate-modal` error shared behind an `Arc`, so that [`SpacecraftError`] stays `Clone`
/// and `PartialEq` (two are equal when they say the same).
#[derive(Debug, Clone)]
pub struct ModalFileSource(pub std::sync::Arc<nutate_modal::ModalFileError>);

impl std::fmt::Display for ModalFileSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

impl std::error::Error for ModalFileSource {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.0.source()
    }
}

impl PartialEq for ModalFileSource {
    fn eq(&self, other: &Self) -> bool {
        self.0.to_string() == other.0.to_string()
    }
}

/// Checks `value` is finite and `>= 0`.
pub(crate) fn non_negative(field: &str, value: f64) -> Result<f64, SpacecraftError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(invalid(field, value, "must be finite and >= 0"))
    }
}

/// Checks `value` is finite and in `[min, max]` (unit `unit`).
pub(crate) fn within(
    field: impl core::fmt::Display,
    value: f64,
    min: f64,
    max: f64,
    unit: &str,
) -> Result<f64, SpacecraftError> {
    if value.is_finite() && (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(invalid(
            &field.to_string(),
            value,
            &format!("must be finite and in [{min:e}, {max:e}] {unit}"),
        ))
    }
}

/// A [`SpacecraftError::InvalidParameter`].
pub(crate) fn invalid(field: &str, value: f64, constraint: &str) -> SpacecraftError {
    SpacecraftError::InvalidParameter {
        field: field.to_string(),
        value,
        constraint: constraint.to_string(),
    }
}
