//! `eigen`, `boundary_cd` and `sweep` on a configuration with a `[vehicle]`: the functions of
//! `nutate::api::vehicle_stability` that the command line calls, their results as dicts and
//! numpy arrays. `stability.rs` dispatches here when the configuration has a vehicle.

use crate::convert::ser_to_py;
use crate::errors::to_py_err;
use crate::result::{EigenResult, Lazy};
use crate::spectrum::spectrum_items;
use crate::strings::Strings;
use numpy::IntoPyArray;
use numpy::PyArray1;
use numpy::ndarray::Array2;
use nutate::api::vehicle_stability::{self as api, Given};
use nutate::config::NutateConfig;
use nutate::spacecraft::Vehicle;
use nutate::stability::{Solver, VehicleReport};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;

/// A number's text in messages, as the command line's user would type it (`9.65`, `3`).
pub(crate) fn text(x: f64) -> String {
    x.to_string()
}

/// A list's text in messages: the command line's comma list (`0.4,0.8`).
pub(crate) fn list_text(xs: &[f64]) -> String {
    xs.iter().map(|x| text(*x)).collect::<Vec<_>>().join(",")
}

/// `eigen` of the vehicle `v` of `cfg` (`nutate eigen --json` on it).
pub(crate) fn eigen<'py>(
    py: Python<'py>,
    cfg: &NutateConfig,
    v: &Vehicle,
    solver: Solver,
) -> PyResult<EigenResult> {
    let rep = py
        .detach(|| api::eigen(v, &cfg.satellite.analysis, solver))
        .map_err(|e| to_py_err(&e))?;
    let d = report_dict(py, &rep)?;
    let lazy = Lazy {
        epsilon: rep.verdict.epsilon,
        modes: rep.modes,
        coupling: None,
    };
    Ok(EigenResult::new(d, Arc::new(lazy)))
}

/// The dict of a vehicle report: the spectrum as for the paper's satellite
/// ([`spectrum_items`]) and the vehicle's own fields (`nutate/eigen-vehicle/1`).
fn report_dict<'py>(py: Python<'py>, rep: &VehicleReport) -> PyResult<Bound<'py, PyDict>> {
    let s = Strings::new(py);
    let d = PyDict::new(py);
    d.set_item(intern!(py, "name"), &rep.name)?;
    d.set_item(
        intern!(py, "inertial_nutation_frequency"),
        rep.inertial_nutation_frequency,
    )?;
    d.set_item(
        intern!(py, "bus_nutation_frequency"),
        rep.bus_nutation_frequency,
    )?;
    spectrum_items(&d, &s, &rep.modes, rep.nutation_mode, &rep.verdict)?;
    d.set_item(intern!(py, "solver"), &rep.solver)?;
    d.set_item(intern!(py, "max_residual"), rep.max_residual)?;
    d.set_item(intern!(py, "state_names"), &rep.state_names)?;
    d.set_item(intern!(py, "cyclic"), &rep.cyclic)?;
    Ok(d)
}

/// `boundary_cd` on the vehicle of `cfg` (`nutate boundary cd --json` on it, without the
/// schema tag; `best` a tuple).
pub(crate) fn boundary_cd<'py>(
    py: Python<'py>,
    cfg: &NutateConfig,
    v: &Vehicle,
    damper: Option<&str>,
    ratio: Option<f64>,
    spin: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let spin_text = spin.map(text);
    let spin = spin
        .zip(spin_text.as_deref())
        .map(|(value, text)| Given { value, text });
    let found = py
        .detach(|| api::boundary_cd(cfg, damper, ratio, spin))
        .map_err(|e| to_py_err(&e))?;
    let best = found.band.best;
    let out = nutate::output::BoundaryCdVehicleOutput::new(&v.name, &found.damper, found.band);
    let out = ser_to_py(py, &out)?;
    let d = out.cast::<PyDict>()?;
    d.del_item("schema")?;
    d.set_item("best", best)?;
    Ok(out)
}

/// `sweep` on the vehicle of `cfg` (`nutate sweep --json` on it, as numpy columns).
pub(crate) fn sweep<'py>(
    py: Python<'py>,
    cfg: &NutateConfig,
    v: &Vehicle,
    ratios: Option<&[f64]>,
    spins: Option<Vec<f64>>,
    cds: Option<Vec<f64>>,
    damper: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let ratios = ratios.map(list_text);
    let spins_text = spins.as_deref().map(list_text);
    let spins = spins.zip(spins_text.as_deref());
    let axes =
        api::sweep_axes(cfg, ratios.as_deref(), spins, cds, damper).map_err(|e| to_py_err(&e))?;
    let points = py
        .detach(|| api::sweep(cfg, &axes))
        .map_err(|e| to_py_err(&e))?;
    let d = PyDict::new(py);
    d.set_item("name", &v.name)?;
    let keys: Vec<&str> = axes.iter().map(|(k, _)| k.as_str()).collect();
    d.set_item("keys", keys)?;
    let flat: Vec<f64> = points
        .iter()
        .flat_map(|p| p.values.iter().copied())
        .collect();
    let values = Array2::from_shape_vec((points.len(), axes.len()), flat)
        .map_err(|e| crate::errors::internal(&e.to_string()))?;
    d.set_item("values", values.into_pyarray(py))?;
    let col = |f: fn(&nutate::api::vary::GridPoint) -> f64| {
        PyArray1::from_vec(py, points.iter().map(f).collect())
    };
    d.set_item("nutation_re", col(|p| p.re))?;
    d.set_item("nutation_im", col(|p| p.im))?;
    d.set_item("max_growth_rate", col(|p| p.max_growth_rate))?;
    let stable: Vec<bool> = points.iter().map(|p| p.stable).collect();
    d.set_item("stable", PyArray1::from_vec(py, stable))?;
    let shape: Vec<usize> = axes.iter().map(|(_, x)| x.len()).collect();
    d.set_item("shape", pyo3::types::PyTuple::new(py, shape)?)?;
    Ok(d)
}
