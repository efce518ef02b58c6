//! The compiled module `nutate._nutate` of the `nutate` Python package: thin PyO3 bindings
//! of the Nutate library's [`nutate::api`] functions (the ones the `nutate` command calls),
//! converting configurations from dicts/paths and results to numpy arrays and dicts. Every
//! function releases the GIL while it computes; the Python package (`python/nutate`)
//! re-exports them with the `od` submodule. Built by maturin (`pip install ./python`).

mod convert;
mod errors;
mod model;
mod montecarlo;
mod od;
mod pyser;
mod result;
mod spectrum;
mod stability;
mod strings;
mod vehicle;

use pyo3::prelude::*;

/// The embedded default configuration as a dict (``nutate config default --json``).
#[pyfunction]
fn config_default(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    convert::ser_to_py(py, &nutate::config::NutateConfig::default())
}

/// The effective configuration as a dict: ``config`` (None, a dict, or a .toml/.json path)
/// with ``set`` (dotted key → value, as ``--set``) applied and checked; raises
/// ``ConfigError`` naming every problem.
#[pyfunction]
#[pyo3(signature = (config=None, set=None))]
fn load_config<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
    set: Option<&Bound<'py, pyo3::types::PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let cfg = convert::load_config(config, set)?;
    convert::ser_to_py(py, &cfg)
}

/// lb-s/ft → N s/m (damper coefficients).
#[pyfunction]
fn lbf_s_per_ft_to_n_s_per_m(x: f64) -> f64 {
    nutate::units::lbf_s_per_ft_to_n_s_per_m(x)
}

/// N s/m → lb-s/ft (damper coefficients).
#[pyfunction]
fn n_s_per_m_to_lbf_s_per_ft(x: f64) -> f64 {
    nutate::units::n_s_per_m_to_lbf_s_per_ft(x)
}

/// The module.
#[pymodule]
fn _nutate(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_function(wrap_pyfunction!(config_default, m)?)?;
    m.add_function(wrap_pyfunction!(load_config, m)?)?;
    m.add_function(wrap_pyfunction!(lbf_s_per_ft_to_n_s_per_m, m)?)?;
    m.add_function(wrap_pyfunction!(n_s_per_m_to_lbf_s_per_ft, m)?)?;
    m.add_function(wrap_pyfunction!(model::modes, m)?)?;
    m.add_function(wrap_pyfunction!(model::linearize, m)?)?;
    m.add_function(wrap_pyfunction!(model::_linear_model_from_json, m)?)?;
    m.add_class::<model::LinearModel>()?;
    m.add_class::<result::EigenResult>()?;
    // Reads as a dict: a Mapping for isinstance and for code that dispatches on it.
    py.import("collections.abc")?
        .getattr("Mapping")?
        .call_method1("register", (py.get_type::<result::EigenResult>(),))?;
    m.add_function(wrap_pyfunction!(stability::eigen, m)?)?;
    m.add_function(wrap_pyfunction!(stability::_eigen_boundary, m)?)?;
    m.add_function(wrap_pyfunction!(stability::_eigen_work, m)?)?;
    m.add_function(wrap_pyfunction!(stability::boundary_cd, m)?)?;
    m.add_function(wrap_pyfunction!(stability::boundary_ratio, m)?)?;
    m.add_function(wrap_pyfunction!(stability::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(od::od_simulate, m)?)?;
    m.add_function(wrap_pyfunction!(od::od_estimate, m)?)?;
    m.add_function(wrap_pyfunction!(montecarlo::montecarlo, m)?)?;
    m.add_function(wrap_pyfunction!(montecarlo::montecarlo_samples, m)?)?;
    m.add_function(wrap_pyfunction!(montecarlo::montecarlo_summary, m)?)?;
    m.add_function(wrap_pyfunction!(montecarlo::_samples_from_json, m)?)?;
    m.add_class::<montecarlo::MonteCarloSamples>()?;
    m.add("NutateError", py.get_type::<errors::NutateError>())?;
    m.add("ConfigError", py.get_type::<errors::ConfigError>())?;
    m.add("StabilityError", py.get_type::<errors::StabilityError>())?;
    m.add("ModelError", py.get_type::<errors::ModelError>())?;
    m.add("ModesError", py.get_type::<errors::ModesError>())?;
    m.add("OrbitError", py.get_type::<errors::OrbitError>())?;
    m.add("MonteCarloError", py.get_type::<errors::MonteCarloError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
