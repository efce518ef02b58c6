//! `eigen`, `boundary_cd`, `boundary_ratio` and `sweep`.

use crate::convert::{load_config, numbers, ser_to_py, vector};
use crate::errors::{self, to_py_err};
use crate::pyser::to_python_with;
use crate::strings::Strings;
use numpy::{Complex64, PyArray1};
use nutate::api::stability::{
    RatioQuery, SweepAxes, boundary_cd as band, boundary_ratio as ratio, eigen as analyze,
    sweep as grid,
};
use nutate::spacecraft::AssemblyKind;
use nutate::stability::{AnalysisOptions, EigenReport, Solver};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

fn solver(name: &str) -> PyResult<Solver> {
    match name {
        "auto" => Ok(Solver::Auto),
        "nutate" | "nalgebra" => Ok(Solver::Nutate),
        "faer" => Ok(Solver::Faer),
        other => Err(errors::config(&format!(
            "solver = {other:?}: must be \"auto\", \"nutate\" or \"faer\""
        ))),
    }
}

fn assembly(name: &str) -> PyResult<AssemblyKind> {
    match name {
        "lagrange" => Ok(AssemblyKind::Lagrange),
        "reference" => Ok(AssemblyKind::Reference),
        other => Err(errors::config(&format!(
            "assembly = {other:?}: must be \"lagrange\" or \"reference\""
        ))),
    }
}

/// Eigen-analysis of the configured satellite (``nutate eigen``).
///
/// Returns a dict: ``eigenvalues`` (complex numpy array, Re in 1/s, Im in rad/s, one per mode
/// in the order of ``modes``), ``labels`` (dominant coordinate group of each mode),
/// ``modes`` (list of dicts: re [1/s], im [rad/s], frequency [rad/s], decay_time [s],
/// label, participation), ``nutation_mode`` (index), ``nutation`` (re, im, frequency,
/// decay_time), ``decay_time`` (nutation decay time −1/Re N [s]), ``stable`` (bool),
/// ``verdict`` (stable, epsilon [1/s], max_growth_rate [1/s], unstable_modes,
/// neutral_modes), ``inertia_ratio``, ``spin_rate`` [rad/s], ``eq3_nutation_frequency``
/// [rad/s], ``solver``, ``max_residual``, ``state_names``, ``decoupling``,
/// ``builder_coupling``, ``assembly``.
///
/// ``solver``: "auto" | "nutate" | "faer"; ``assembly``: "lagrange" | "reference".
#[pyfunction]
#[pyo3(signature = (*, config=None, set=None, solver="auto", assembly="lagrange"))]
pub(crate) fn eigen<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
    set: Option<&Bound<'py, PyDict>>,
    solver: &str,
    assembly: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let cfg = load_config(config, set)?;
    let options = AnalysisOptions {
        assembly: self::assembly(assembly)?,
        solver: self::solver(solver)?,
    };
    let desc = cfg
        .paper_spacecraft("nutate.eigen")
        .map_err(|e| to_py_err(&e))?;
    let rep = py
        .detach(|| analyze(&desc, &options))
        .map_err(|e| to_py_err(&e))?;
    report_dict(py, &rep)
}

/// The dict `eigen` returns for `rep` (its docstring lists the keys).
///
/// Its cost is that of the Python objects, so none is made twice: the keys are PyO3's
/// interned strings (`intern!`: made on first use, then immutable and shared by every
/// call, the Python equivalent of a string constant), the group and coordinate names that
/// every mode repeats come from one [`Strings`] table per call, and a sequence of numbers
/// becomes its list directly. python/bench/eigen_overhead.py measures it.
fn report_dict<'py>(py: Python<'py>, rep: &EigenReport) -> PyResult<Bound<'py, PyDict>> {
    let s = Strings::new(py);
    let n = rep.nutation();
    let d = PyDict::new(py);
    let eig: Vec<Complex64> = rep
        .modes
        .iter()
        .map(|m| Complex64::new(m.re, m.im))
        .collect();
    d.set_item(intern!(py, "eigenvalues"), PyArray1::from_vec(py, eig))?;
    let labels = rep.modes.iter().map(|m| s.get(&m.label));
    d.set_item(intern!(py, "labels"), PyList::new(py, labels)?)?;
    let modes = PyList::empty(py);
    for m in &rep.modes {
        let md = PyDict::new(py);
        md.set_item(intern!(py, "re"), m.re)?;
        md.set_item(intern!(py, "im"), m.im)?;
        md.set_item(intern!(py, "frequency"), m.frequency)?;
        md.set_item(intern!(py, "decay_time"), m.decay_time)?;
        md.set_item(intern!(py, "label"), s.get(&m.label))?;
        let part = PyDict::new(py);
        for (group, x) in &m.participation {
            part.set_item(s.get(group), x)?;
        }
        md.set_item(intern!(py, "participation"), part)?;
        modes.append(md)?;
    }
    d.set_item(intern!(py, "modes"), modes)?;
    d.set_item(intern!(py, "nutation_mode"), rep.nutation_mode)?;
    let nd = PyDict::new(py);
    nd.set_item(intern!(py, "re"), n.re)?;
    nd.set_item(intern!(py, "im"), n.im)?;
    nd.set_item(intern!(py, "frequency"), n.frequency)?;
    nd.set_item(intern!(py, "decay_time"), n.decay_time)?;
    d.set_item(intern!(py, "nutation"), nd)?;
    d.set_item(intern!(py, "decay_time"), n.decay_time)?;
    d.set_item(intern!(py, "stable"), rep.verdict.is_stable())?;
    let v = PyDict::new(py);
    v.set_item(intern!(py, "stable"), rep.verdict.is_stable())?;
    v.set_item(intern!(py, "epsilon"), rep.verdict.epsilon)?;
    v.set_item(intern!(py, "max_growth_rate"), rep.verdict.max_growth_rate)?;
    v.set_item(intern!(py, "unstable_modes"), &rep.verdict.unstable_modes)?;
    v.set_item(intern!(py, "neutral_modes"), &rep.verdict.neutral_modes)?;
    d.set_item(intern!(py, "verdict"), v)?;
    d.set_item(intern!(py, "inertia_ratio"), rep.inertia_ratio)?;
    d.set_item(intern!(py, "spin_rate"), rep.spin_rate)?;
    d.set_item(
        intern!(py, "eq3_nutation_frequency"),
        rep.eq3_nutation_frequency,
    )?;
    d.set_item(intern!(py, "solver"), &rep.solver)?;
    d.set_item(intern!(py, "max_residual"), rep.max_residual)?;
    // Each name once: made directly, not through the table.
    d.set_item(intern!(py, "state_names"), &rep.state_names)?;
    d.set_item(
        intern!(py, "decoupling"),
        to_python_with(&s, &rep.decoupling)?,
    )?;
    d.set_item(
        intern!(py, "builder_coupling"),
        to_python_with(&s, &rep.builder_coupling)?,
    )?;
    d.set_item(intern!(py, "assembly"), rep.assembly.name())?;
    Ok(d)
}

/// Not API: the benchmark hook of python/bench/eigen_overhead.py. One analysis of the
/// default configuration as ``eigen()`` makes it, then ``repeat`` (≥ 1) times the per-call
/// boundary work of ``eigen()`` after its Rust work: a GIL release and re-acquisition
/// around nothing, and the result's dict. Returns the last dict (equal to ``eigen()``'s).
/// Timing ``repeat = k + 1`` against ``repeat = 1`` gives k times that work alone.
#[pyfunction]
pub(crate) fn _eigen_boundary(py: Python<'_>, repeat: usize) -> PyResult<Bound<'_, PyDict>> {
    let options = AnalysisOptions {
        assembly: AssemblyKind::Lagrange,
        solver: Solver::Auto,
    };
    let desc = load_config(None, None)?
        .paper_spacecraft("nutate.eigen")
        .map_err(|e| to_py_err(&e))?;
    let rep = analyze(&desc, &options).map_err(|e| to_py_err(&e))?;
    let mut d = report_dict(py, &rep)?;
    for _ in 1..repeat {
        py.detach(|| std::hint::black_box(&rep));
        d = report_dict(py, &rep)?;
    }
    Ok(d)
}

/// The band [c_d1, c_d2] of stabilizing damper coefficients (``nutate boundary cd``).
///
/// ``ratio``: inertia ratio R (default: the configuration's); ``spin``: spin rate [rad/s].
/// Returns a dict: ``inertia_ratio``, ``spin_rate`` [rad/s], ``stable_somewhere``,
/// ``lower``, ``upper`` (c_d1, c_d2 [N s/m]; None where stable to the search end),
/// ``lower_lb_s_per_ft``, ``upper_lb_s_per_ft`` (the same in lb-s/ft), ``best`` ((c_d [N s/m],
/// Re N [1/s]) of the most stabilizing c_d found), ``evaluations``.
#[pyfunction]
#[pyo3(signature = (ratio=None, spin=None, *, config=None, set=None))]
pub(crate) fn boundary_cd<'py>(
    py: Python<'py>,
    ratio: Option<f64>,
    spin: Option<f64>,
    config: Option<&Bound<'py, PyAny>>,
    set: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let desc = load_config(config, set)?
        .paper_spacecraft("this function")
        .map_err(|e| to_py_err(&e))?;
    let b = py
        .detach(|| band(&desc, ratio, spin))
        .map_err(|e| to_py_err(&e))?;
    let best = b.best;
    // The command's JSON object, without its schema tag.
    let out = ser_to_py(py, &nutate::output::BoundaryCdOutput::new(b))?;
    let d = out.cast::<PyDict>()?;
    d.del_item("schema")?;
    d.set_item("best", best)?;
    Ok(out)
}

/// The inertia-ratio boundary R* at one damper coefficient (``nutate boundary ratio``).
///
/// ``cd``: damper coefficient [N s/m] (SI, as a bare ``--cd`` of the command line);
/// ``spin``: spin rate [rad/s]; ``rotor_only``: damper locked (the paper's Fig. 10);
/// ``epsilon``: instability threshold ε [1/s]. Returns a dict: ``damping_coefficient``
/// [N s/m], ``spin_rate`` [rad/s], ``threshold`` [1/s], ``inertia_ratio`` (R*, unstable
/// below and stable above; None if stable over the searched range).
#[pyfunction]
#[pyo3(signature = (cd=None, spin=None, *, rotor_only=false, epsilon=0.0, config=None, set=None))]
pub(crate) fn boundary_ratio<'py>(
    py: Python<'py>,
    cd: Option<f64>,
    spin: Option<f64>,
    rotor_only: bool,
    epsilon: f64,
    config: Option<&Bound<'py, PyAny>>,
    set: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let desc = load_config(config, set)?
        .paper_spacecraft("this function")
        .map_err(|e| to_py_err(&e))?;
    let query = RatioQuery {
        damping_coefficient: cd,
        spin_rate: spin,
        rotor_only,
        epsilon,
    };
    let r = py
        .detach(|| ratio(&desc, &query))
        .map_err(|e| to_py_err(&e))?;
    ser_to_py(py, &r)
}

/// Full eigen-analysis on the grid ratios × spins × cds (``nutate sweep``), in parallel.
///
/// ``ratios``: inertia ratios; ``spins``: spin rates [rad/s] (default: the configuration's
/// ``satellite.spin_rates``); ``cds``: damper coefficients [N s/m] (default: the configured
/// one). Returns a dict of 1-D numpy arrays in grid order (R outermost, c_d innermost):
/// ``inertia_ratio``, ``spin_rate`` [rad/s], ``damping_coefficient`` [N s/m],
/// ``nutation_re`` [1/s], ``nutation_im`` [rad/s], ``max_growth_rate`` [1/s], ``stable``
/// (bool), and ``shape`` (len(ratios), len(spins), len(cds)) to reshape them.
#[pyfunction]
#[pyo3(signature = (ratios, spins=None, cds=None, *, config=None, set=None))]
pub(crate) fn sweep<'py>(
    py: Python<'py>,
    ratios: &Bound<'py, PyAny>,
    spins: Option<&Bound<'py, PyAny>>,
    cds: Option<&Bound<'py, PyAny>>,
    config: Option<&Bound<'py, PyAny>>,
    set: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let desc = load_config(config, set)?
        .paper_spacecraft("this function")
        .map_err(|e| to_py_err(&e))?;
    let ratios = numbers(ratios, "ratios")?;
    let spins = spins.map(|s| numbers(s, "spins")).transpose()?;
    let cds = cds.map(|c| numbers(c, "cds")).transpose()?;
    let axes = SweepAxes::new(&desc, &ratios, spins.as_deref(), cds.as_deref());
    let shape = (axes.ratios.len(), axes.spins.len(), axes.cds.len());
    let none = |_: usize, _: usize| {};
    let points = py
        .detach(|| grid(&desc, &axes, &none))
        .map_err(|e| to_py_err(&e))?;
    let d = PyDict::new(py);
    let col = |f: fn(&nutate::stability::sweep::SweepPoint) -> f64| {
        vector(py, points.iter().map(f).collect())
    };
    d.set_item("inertia_ratio", col(|p| p.inertia_ratio))?;
    d.set_item("spin_rate", col(|p| p.spin_rate))?;
    d.set_item("damping_coefficient", col(|p| p.damping_coefficient))?;
    d.set_item("nutation_re", col(|p| p.nutation_re))?;
    d.set_item("nutation_im", col(|p| p.nutation_im))?;
    d.set_item("max_growth_rate", col(|p| p.max_growth_rate))?;
    let stable: Vec<bool> = points.iter().map(|p| p.stable).collect();
    d.set_item("stable", PyArray1::from_vec(py, stable))?;
    d.set_item("shape", shape)?;
    Ok(d)
}
