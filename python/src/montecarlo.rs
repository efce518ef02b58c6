//! `montecarlo`, `montecarlo_samples`, `montecarlo_summary` and the `MonteCarloSamples` class.

use crate::convert::{load_config, ser_to_py, vector};
use crate::errors::{self, to_py_err};
use numpy::IntoPyArray;
use numpy::PyArray1;
use numpy::ndarray::Array2;
use nutate::api::montecarlo::{chunk, run, summarize_chunks, write_figures};
use nutate::montecarlo::{Outcome, Samples};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

/// The samples of a Monte Carlo run or of a chunk of one: what each sample drew and what its
/// eigen-analysis gave. Picklable (for Dask); merge chunks with ``montecarlo_summary``.
#[pyclass(module = "nutate._nutate", frozen)]
pub(crate) struct MonteCarloSamples {
    samples: Samples,
}

impl MonteCarloSamples {
    fn outcome_column(&self, f: fn(&Outcome) -> f64) -> Vec<f64> {
        self.samples
            .evaluations
            .iter()
            .map(|e| e.outcome.as_ref().map_or(f64::NAN, f))
            .collect()
    }
}

#[pymethods]
impl MonteCarloSamples {
    /// The uncertain configuration keys (columns of ``values``).
    #[getter]
    fn keys(&self) -> Vec<String> {
        self.samples.keys.clone()
    }
    /// The run's seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.samples.seed
    }
    /// Sample indices (numpy uint64).
    #[getter]
    fn index<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u64>> {
        PyArray1::from_vec(
            py,
            self.samples.evaluations.iter().map(|e| e.index).collect(),
        )
    }
    /// Drawn values, numpy (samples, keys), SI units of each key.
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let k = self.samples.keys.len();
        let flat: Vec<f64> = self
            .samples
            .evaluations
            .iter()
            .flat_map(|e| e.values.iter().copied())
            .collect();
        Array2::from_shape_vec((self.samples.evaluations.len(), k), flat)
            .map(|a| a.into_pyarray(py).into_any())
            .map_err(|e| errors::internal(&e.to_string()))
    }
    /// ε verdict per sample (False also for discarded samples; see ``discarded``).
    #[getter]
    fn stable<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        let v = self
            .samples
            .evaluations
            .iter()
            .map(|e| e.outcome.is_some_and(|o| o.stable))
            .collect();
        PyArray1::from_vec(py, v)
    }
    /// Largest Re λ per sample [1/s] (NaN if discarded).
    #[getter]
    fn max_growth_rate<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vector(py, self.outcome_column(|o| o.max_growth_rate)).into_any()
    }
    /// Re N of the nutation mode per sample [1/s] (NaN if discarded).
    #[getter]
    fn nutation_re<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vector(py, self.outcome_column(|o| o.nutation_re)).into_any()
    }
    /// Nutation frequency per sample [rad/s] (NaN if discarded).
    #[getter]
    fn nutation_frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vector(py, self.outcome_column(|o| o.nutation_frequency)).into_any()
    }
    /// Nutation decay time −1/Re N per sample [s] (negative when growing; NaN if
    /// discarded).
    #[getter]
    fn decay_time<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vector(py, self.outcome_column(|o| o.decay_time)).into_any()
    }
    /// Discarded samples: list of (index, reason).
    #[getter]
    fn discarded(&self) -> Vec<(u64, String)> {
        self.samples
            .evaluations
            .iter()
            .filter_map(|e| e.discarded.clone().map(|r| (e.index, r)))
            .collect()
    }
    fn __len__(&self) -> usize {
        self.samples.evaluations.len()
    }
    fn __repr__(&self) -> String {
        let first = self.samples.evaluations.first().map_or(0, |e| e.index);
        format!(
            "MonteCarloSamples({} samples from index {first}, seed {}, keys {:?})",
            self.samples.evaluations.len(),
            self.samples.seed,
            self.samples.keys
        )
    }
    /// The samples as JSON text (bit-exact floats).
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.samples).map_err(|e| errors::internal(&e.to_string()))
    }
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let text = slf.get().to_json()?;
        let f = py.import("nutate._nutate")?.getattr("_samples_from_json")?;
        Ok((f, PyTuple::new(py, [text])?))
    }
}

/// Rebuilds pickled `MonteCarloSamples`.
#[pyfunction]
pub(crate) fn _samples_from_json(text: &str) -> PyResult<MonteCarloSamples> {
    let samples: Samples =
        serde_json::from_str(text).map_err(|e| errors::internal(&e.to_string()))?;
    Ok(MonteCarloSamples { samples })
}

/// Monte Carlo stability margins (``nutate montecarlo``): the probability that the configured
/// design is unstable given the distributions of its ``[montecarlo]`` parameters.
///
/// ``samples``, ``seed``: override ``montecarlo.samples`` and ``montecarlo.seed``;
/// ``figures``: a directory to write the decay-time and margin histograms into (SVG, PNG).
/// Returns a dict: ``nominal`` (the configured design: stable, max_growth_rate [1/s],
/// nutation_re [1/s], nutation_frequency [rad/s], decay_time [s]), ``summary`` (as the command
/// line's JSON: samples, evaluated, discarded, unstable, probability_unstable, confidence,
/// wilson and clopper_pearson {lower, upper}, decay_time and max_growth_rate spreads {count,
/// mean, std, min, max, quantiles, histogram}, sensitivity [{key, spearman_growth_rate,
/// spearman_unstable}]) and ``samples`` (a ``MonteCarloSamples``).
#[pyfunction]
#[pyo3(signature = (samples=None, seed=None, *, config=None, set=None, figures=None))]
pub(crate) fn montecarlo<'py>(
    py: Python<'py>,
    samples: Option<usize>,
    seed: Option<u64>,
    config: Option<&Bound<'py, PyAny>>,
    set: Option<&Bound<'py, PyDict>>,
    figures: Option<std::path::PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let cfg = load_config(config, set)?;
    let none = |_: usize, _: usize| {};
    let out = py
        .detach(|| run(&cfg, samples, seed, &none))
        .map_err(|e| to_py_err(&e))?;
    if let Some(dir) = figures {
        let eps = cfg.satellite.analysis.epsilon;
        py.detach(|| write_figures(&out.summary, eps, &dir))
            .map_err(|e| to_py_err(&e))?;
    }
    let d = PyDict::new(py);
    d.set_item("nominal", ser_to_py(py, &out.nominal)?)?;
    d.set_item("summary", ser_to_py(py, &out.summary)?)?;
    d.set_item(
        "samples",
        MonteCarloSamples {
            samples: out.samples,
        },
    )?;
    Ok(d)
}

/// Samples ``start .. start + count`` of the Monte Carlo run with ``seed`` (default
/// ``montecarlo.seed``): exactly those samples of a whole run (each sample draws from its own
/// random stream). The unit of work to spread over a cluster; merge with
/// ``montecarlo_summary``.
#[pyfunction]
#[pyo3(signature = (start, count, seed=None, *, config=None, set=None))]
pub(crate) fn montecarlo_samples(
    py: Python<'_>,
    start: u64,
    count: usize,
    seed: Option<u64>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyDict>>,
) -> PyResult<MonteCarloSamples> {
    let cfg = load_config(config, set)?;
    let none = |_: usize, _: usize| {};
    let samples = py
        .detach(|| chunk(&cfg, start, count, seed, &none))
        .map_err(|e| to_py_err(&e))?;
    Ok(MonteCarloSamples { samples })
}

/// The statistics of merged chunks (a list of ``MonteCarloSamples`` of one run), with the
/// configuration's confidence level and histogram bins: the ``summary`` of ``montecarlo``
/// for the same samples, to the bit.
#[pyfunction]
#[pyo3(signature = (parts, *, config=None, set=None))]
pub(crate) fn montecarlo_summary<'py>(
    py: Python<'py>,
    parts: Vec<PyRef<'py, MonteCarloSamples>>,
    config: Option<&Bound<'py, PyAny>>,
    set: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let cfg = load_config(config, set)?;
    let parts: Vec<Samples> = parts.iter().map(|p| p.samples.clone()).collect();
    let summary = py
        .detach(|| summarize_chunks(&cfg, parts))
        .map_err(|e| to_py_err(&e))?;
    ser_to_py(py, &summary)
}
