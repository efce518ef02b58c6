//! `eigen`, `boundary_cd`, `boundary_ratio` and `sweep` (a configuration with a `[vehicle]`
//! goes to `vehicle.rs`).

use crate::convert::{load_config, numbers, ser_to_py, vector};
use crate::errors::{self, to_py_err};
use crate::pyser::to_python_with;
use crate::result::{Coupling, EigenResult, Lazy};
use crate::spectrum::{modes_list, spectrum_items};
use crate::strings::Strings;
use numpy::PyArray1;
use nutate::api::stability::{
    RatioQuery, SweepAxes, boundary_cd as band, boundary_ratio as ratio, default_ratios,
    eigen as analyze, sweep as grid,
};
use nutate::api::vehicle::{assembly_for_vehicle, boundary_ratio_refusal, only_for_vehicle};
use nutate::spacecraft::AssemblyKind;
use nutate::stability::{AnalysisOptions, EigenReport, Solver};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;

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

/// Eigen-analysis of the configured satellite, or of its ``[vehicle]`` (``nutate eigen``).
///
/// Returns an ``EigenResult``: a read-only mapping that reads as a dict of the command's
/// ``--json`` (``to_dict()`` gives that dict; ``modes``, ``decoupling`` and
/// ``builder_coupling`` are converted when first read, and iterate last). Keys:
/// ``eigenvalues`` (complex numpy array, Re in 1/s, Im in rad/s, one per mode in the order of
/// ``modes``), ``labels`` (dominant coordinate group of each mode),
/// ``modes`` (list of dicts: re [1/s], im [rad/s], frequency [rad/s], decay_time [s; inf
/// for a neutral mode, |Re| ≤ ε], label, participation), ``nutation_mode`` (index),
/// ``nutation`` (re, im, frequency, decay_time), ``decay_time`` (nutation decay time
/// −1/Re N [s]), ``stable`` (bool), ``verdict`` (stable, epsilon [1/s], max_growth_rate
/// [1/s], unstable_modes, neutral_modes), ``solver``, ``max_residual``, ``state_names``;
/// for the paper's satellite also ``inertia_ratio``, ``spin_rate`` [rad/s],
/// ``eq3_nutation_frequency`` [rad/s], ``decoupling``, ``builder_coupling``, ``assembly``;
/// for a ``[vehicle]`` instead ``name``, ``inertial_nutation_frequency`` (H/√(I1 I2)
/// [rad/s]), ``bus_nutation_frequency`` (the same seen in bus axes [rad/s]) and ``cyclic``
/// (the coordinates kept as rates only).
///
/// ``solver``: "auto" | "nutate" | "faer"; ``assembly``: "lagrange" | "reference" (the
/// paper's satellite only: a ``[vehicle]`` refuses "reference" with ``ConfigError``).
#[pyfunction]
#[pyo3(signature = (*, config=None, set=None, solver="auto", assembly="lagrange"))]
pub(crate) fn eigen<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
    set: Option<&Bound<'py, PyDict>>,
    solver: &str,
    assembly: &str,
) -> PyResult<EigenResult> {
    let cfg = load_config(config, set)?;
    let options = AnalysisOptions {
        assembly: self::assembly(assembly)?,
        solver: self::solver(solver)?,
    };
    if let Some(v) = &cfg.vehicle {
        assembly_for_vehicle(options.assembly).map_err(|e| to_py_err(&e))?;
        return crate::vehicle::eigen(py, &cfg, v, options.solver);
    }
    let desc = cfg.spacecraft();
    let rep = py
        .detach(|| analyze(&desc, &options))
        .map_err(|e| to_py_err(&e))?;
    let d = report_dict(&Strings::new(py), &rep)?;
    let lazy = Lazy {
        epsilon: rep.verdict.epsilon,
        modes: rep.modes,
        coupling: Some(Coupling {
            decoupling: rep.decoupling,
            builder_coupling: rep.builder_coupling,
        }),
    };
    Ok(EigenResult::new(d, Arc::new(lazy)))
}

/// The keys of `eigen`'s result for the paper satellite's `rep` that are converted at once
/// (its docstring lists them; `modes`, `decoupling` and `builder_coupling` wait in [`Lazy`]).
///
/// Its cost is that of the Python objects, so none is made twice: the keys are PyO3's
/// interned strings, the group names that every mode repeats come from one [`Strings`]
/// table per call ([`spectrum_items`]), and a sequence of numbers becomes its list directly.
/// python/bench/eigen_overhead.py measures it.
fn report_dict<'py>(s: &Strings<'py>, rep: &EigenReport) -> PyResult<Bound<'py, PyDict>> {
    let py = s.py();
    let d = PyDict::new(py);
    spectrum_items(&d, s, &rep.modes, rep.nutation_mode, &rep.verdict)?;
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
    d.set_item(intern!(py, "assembly"), rep.assembly.name())?;
    Ok(d)
}

/// The options of ``eigen()`` with its defaults (``solver="auto"``, ``assembly="lagrange"``),
/// which the benchmark hooks use.
fn default_options() -> AnalysisOptions {
    AnalysisOptions {
        assembly: AssemblyKind::Lagrange,
        solver: Solver::Auto,
    }
}

/// Not API: the benchmark hook of python/bench/eigen_overhead.py. One analysis of the
/// default configuration as ``eigen()`` makes it, then ``repeat`` (≥ 1) times the per-call
/// boundary work of ``eigen()`` after its Rust work: a GIL release and re-acquisition
/// around nothing, and the result. ``convert``: "result" — the ``EigenResult`` as
/// ``eigen()`` makes it (its coupling reports shared, where ``eigen()`` moves them); "all"
/// — that result and every key converted (``to_dict()``), the cost for a caller who reads
/// everything; "dict" — a plain dict of every key converted at once, as ``eigen()``
/// returned before the result class (for comparison). Returns the last result (equal to
/// ``eigen()``'s). Timing ``repeat = k + 1`` against ``repeat = 1`` gives k times that work
/// alone.
#[pyfunction]
#[pyo3(signature = (repeat, convert="result"))]
pub(crate) fn _eigen_boundary<'py>(
    py: Python<'py>,
    repeat: usize,
    convert: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let options = default_options();
    let desc = load_config(None, None)?.spacecraft();
    let rep = analyze(&desc, &options).map_err(|e| to_py_err(&e))?;
    // Made once and shared by every result (eigen() moves its report's into a new one).
    let lazy = Arc::new(Lazy {
        epsilon: rep.verdict.epsilon,
        modes: rep.modes.clone(),
        coupling: Some(Coupling {
            decoupling: rep.decoupling.clone(),
            builder_coupling: rep.builder_coupling.clone(),
        }),
    });
    let result = || -> PyResult<EigenResult> {
        Ok(EigenResult::new(
            report_dict(&Strings::new(py), &rep)?,
            Arc::clone(&lazy),
        ))
    };
    let make = || -> PyResult<Bound<'py, PyAny>> {
        match convert {
            "result" => Ok(Bound::new(py, result()?)?.into_any()),
            "all" => {
                let r = result()?;
                std::hint::black_box(r.to_dict(py)?);
                Ok(Bound::new(py, r)?.into_any())
            }
            "dict" => {
                let s = Strings::new(py);
                let d = report_dict(&s, &rep)?;
                d.set_item("modes", modes_list(&s, &rep.modes, rep.verdict.epsilon)?)?;
                d.set_item("decoupling", to_python_with(&s, &rep.decoupling)?)?;
                d.set_item(
                    "builder_coupling",
                    to_python_with(&s, &rep.builder_coupling)?,
                )?;
                Ok(d.into_any())
            }
            other => Err(errors::config(&format!(
                "convert = {other:?}: must be \"result\", \"all\" or \"dict\""
            ))),
        }
    };
    let mut r = make()?;
    for _ in 1..repeat {
        py.detach(|| std::hint::black_box(&rep));
        r = make()?;
    }
    Ok(r)
}

/// Not API: the benchmark hook of python/bench/eigen_overhead.py. The Rust work of
/// ``eigen()`` on the default configuration (the configuration loaded and checked, the
/// analysis) ``repeat`` times inside the extension, with the GIL released and no result
/// made; returns the seconds per repetition, timed inside the loop. Set beside the same loop
/// in an executable (``examples/eigen_like_python.rs``), it separates the cost of running the
/// same code from a ``dlopen``ed library from the cost of the Python boundary.
#[pyfunction]
pub(crate) fn _eigen_work(py: Python<'_>, repeat: usize) -> PyResult<f64> {
    let options = default_options();
    py.detach(|| {
        let start = std::time::Instant::now();
        for _ in 0..repeat {
            let cfg = nutate::api::load_checked(None, &[]).map_err(|e| to_py_err(&e))?;
            let desc = cfg.spacecraft();
            std::hint::black_box(analyze(&desc, &options).map_err(|e| to_py_err(&e))?);
        }
        Ok(start.elapsed().as_secs_f64() / repeat.max(1) as f64)
    })
}

/// The band [c_d1, c_d2] of stabilizing damper coefficients (``nutate boundary cd``).
///
/// ``ratio``: inertia ratio R (default: the configuration's); ``spin``: spin rate [rad/s].
/// Returns a dict: ``inertia_ratio``, ``spin_rate`` [rad/s], ``stable_somewhere``,
/// ``lower``, ``upper`` (c_d1, c_d2 [N s/m]; None where stable to the search end),
/// ``lower_lb_s_per_ft``, ``upper_lb_s_per_ft`` (the same in lb-s/ft), ``best`` ((c_d [N s/m],
/// Re N [1/s]) of the most stabilizing c_d found), ``evaluations``.
///
/// For a ``[vehicle]``: the band of the c_d of its pendulum damper ``damper`` (its
/// ``vehicle.dampers[].name``; needed when it has several), ``spin`` [rad/s] setting its only
/// rotor's spin rate (relative to the bus) or, without rotors, the bus's; ``ratio`` is
/// refused (``ConfigError`` naming the keys to vary with ``nutate vary`` instead). Returns
/// ``name``, ``damper``, ``key`` (the dotted key varied), ``stable_somewhere``, ``lower``,
/// ``upper`` [N s/m], ``lower_lb_s_per_ft``, ``upper_lb_s_per_ft``, ``best`` ((c_d [N s/m],
/// Re N [1/s])), ``threshold`` [1/s], ``evaluations``. ``damper`` on the paper's satellite
/// is refused (``ConfigError``).
#[pyfunction]
#[pyo3(signature = (ratio=None, spin=None, *, damper=None, config=None, set=None))]
pub(crate) fn boundary_cd<'py>(
    py: Python<'py>,
    ratio: Option<f64>,
    spin: Option<f64>,
    damper: Option<&str>,
    config: Option<&Bound<'py, PyAny>>,
    set: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let cfg = load_config(config, set)?;
    if let Some(v) = &cfg.vehicle {
        return crate::vehicle::boundary_cd(py, &cfg, v, damper, ratio, spin);
    }
    only_for_vehicle("--damper", damper).map_err(|e| to_py_err(&e))?;
    let desc = cfg.spacecraft();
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
///
/// A ``[vehicle]`` is refused (``ConfigError``: the paper's inertia ratio has no single
/// meaning for a general vehicle; the message names the keys to vary with ``nutate vary``).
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
    let cfg = load_config(config, set)?;
    if let Some(v) = &cfg.vehicle {
        return Err(to_py_err(&boundary_ratio_refusal(v)));
    }
    let desc = cfg.spacecraft();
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
/// ``ratios``: inertia ratios (default: 0.3 to 1.1 in 9 steps, as the command line's);
/// ``spins``: spin rates [rad/s] (default: the configuration's ``satellite.spin_rates``);
/// ``cds``: damper coefficients [N s/m] (default: the configured one). Returns a dict of 1-D
/// numpy arrays in grid order (R outermost, c_d innermost): ``inertia_ratio``, ``spin_rate``
/// [rad/s], ``damping_coefficient`` [N s/m], ``nutation_re`` [1/s], ``nutation_im``
/// [rad/s], ``max_growth_rate`` [1/s], ``stable`` (bool), and ``shape`` (len(ratios),
/// len(spins), len(cds)) to reshape them. ``damper`` on the paper's satellite is refused
/// (``ConfigError``).
///
/// For a ``[vehicle]``: the grid of its spin rate (``spins`` [rad/s]: its only rotor's, or
/// without rotors the bus's) × the c_d of its pendulum damper ``damper`` (``cds`` [N s/m];
/// ``damper`` needed when it has several), each axis only when given (neither: the
/// configured point alone); ``ratios`` is refused (``ConfigError`` naming the keys to vary
/// instead). Returns ``name``, ``keys`` (the dotted keys varied, outermost first),
/// ``values`` (2-D numpy array, one row per point, one column per key, SI),
/// ``nutation_re`` [1/s] and ``nutation_im`` [rad/s] (the nutation family's least stable
/// mode), ``max_growth_rate`` [1/s], ``stable`` (bool), and ``shape`` (one length per key).
#[pyfunction]
#[pyo3(signature = (ratios=None, spins=None, cds=None, *, damper=None, config=None, set=None))]
pub(crate) fn sweep<'py>(
    py: Python<'py>,
    ratios: Option<&Bound<'py, PyAny>>,
    spins: Option<&Bound<'py, PyAny>>,
    cds: Option<&Bound<'py, PyAny>>,
    damper: Option<&str>,
    config: Option<&Bound<'py, PyAny>>,
    set: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let cfg = load_config(config, set)?;
    let ratios = ratios.map(|r| numbers(r, "ratios")).transpose()?;
    let spins = spins.map(|s| numbers(s, "spins")).transpose()?;
    let cds = cds.map(|c| numbers(c, "cds")).transpose()?;
    if let Some(v) = &cfg.vehicle {
        return crate::vehicle::sweep(py, &cfg, v, ratios.as_deref(), spins, cds, damper);
    }
    only_for_vehicle("--damper", damper).map_err(|e| to_py_err(&e))?;
    let desc = cfg.spacecraft();
    let ratios = ratios.unwrap_or_else(default_ratios);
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
