//! The package's exceptions and the mapping of each crate's error type onto them. The message
//! is the error's text with its causes (`outer: inner: …`), as the command line prints it.

use pyo3::exceptions::PyException;
use pyo3::prelude::*;

pyo3::create_exception!(
    _nutate,
    NutateError,
    PyException,
    "Base class of every error raised by nutate."
);
pyo3::create_exception!(
    _nutate,
    ConfigError,
    NutateError,
    "The configuration (config= or set=) cannot be read, names an unknown key, or has a \
     physical problem, or an argument does not apply to it (the paper satellite's inertia \
     ratio for a [vehicle], a vehicle's damper for the paper's satellite); the message names \
     the field or option and the value."
);
pyo3::create_exception!(
    _nutate,
    StabilityError,
    NutateError,
    "The eigen-analysis, a boundary search or a sweep failed."
);
pyo3::create_exception!(
    _nutate,
    ModelError,
    NutateError,
    "The spacecraft description cannot be resolved, assembled or linearized."
);
pyo3::create_exception!(
    _nutate,
    ModesError,
    NutateError,
    "The solar-array natural modes cannot be computed."
);
pyo3::create_exception!(
    _nutate,
    OrbitError,
    NutateError,
    "Orbit determination (simulation, measurement files, estimation) failed."
);
pyo3::create_exception!(
    _nutate,
    MonteCarloError,
    NutateError,
    "A Monte Carlo run cannot start (its [montecarlo] section) or a sample failed."
);

/// The text of an error and its causes, joined by ": ".
pub(crate) fn chain(e: &(dyn std::error::Error + 'static)) -> String {
    let mut out = e.to_string();
    let mut cur = e.source();
    while let Some(s) = cur {
        let t = s.to_string();
        if !out.ends_with(&t) {
            out.push_str(": ");
            out.push_str(&t);
        }
        cur = s.source();
    }
    out
}

/// Errors that have a Python exception class.
pub(crate) trait Classified: std::error::Error + 'static {
    /// The exception for this error with `message`.
    fn exception(&self, message: String) -> PyErr;
}

macro_rules! classify {
    ($t:ty, $exc:ident) => {
        impl Classified for $t {
            fn exception(&self, message: String) -> PyErr {
                $exc::new_err(message)
            }
        }
    };
}

classify!(nutate::config::ConfigError, ConfigError);
classify!(nutate::stability::StabilityError, StabilityError);
classify!(nutate::spacecraft::SpacecraftError, ModelError);
classify!(nutate::lagrange::LagrangeError, ModelError);
classify!(nutate::modes::ModesError, ModesError);
classify!(nutate::orbit::OrbitError, OrbitError);
classify!(nutate::montecarlo::MonteCarloError, MonteCarloError);
classify!(nutate::reproduce::ReproduceError, NutateError);

impl Classified for nutate::api::stability::QueryError {
    fn exception(&self, message: String) -> PyErr {
        match self {
            Self::Input(e) => e.exception(message),
            Self::Stability(e) => e.exception(message),
        }
    }
}

impl Classified for nutate::api::vary::VaryError {
    fn exception(&self, message: String) -> PyErr {
        use nutate::api::vary::VaryError as V;
        match self {
            V::Config { source, .. } => source.exception(message),
            V::Analysis { source, .. } => source.exception(message),
            V::Root { .. } => StabilityError::new_err(message),
            V::Argument { source, .. } => source.exception(message),
            // What was asked does not fit the configuration: an argument problem.
            _ => ConfigError::new_err(message),
        }
    }
}

/// The Python exception of a library error.
pub(crate) fn to_py_err<E: Classified>(e: &E) -> PyErr {
    e.exception(chain(e))
}

/// A [`ConfigError`] with `message`.
pub(crate) fn config(message: &str) -> PyErr {
    ConfigError::new_err(message.to_string())
}

/// A [`NutateError`] for a failure that is not the caller's (a serialisation bug).
pub(crate) fn internal(message: &str) -> PyErr {
    NutateError::new_err(format!("internal error: {message}"))
}
