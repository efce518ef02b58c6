//! `EigenResult`, what `eigen` returns: a read-only mapping with the keys and values of the
//! dict it returned before, of which the mode list (`modes`: a dict per mode, most of the
//! objects) and the rarely used coupling reports of the paper's satellite (`decoupling`,
//! `builder_coupling`) become Python objects only when first asked for, and then once.
//!
//! Everything else is converted when `eigen` returns, into an ordinary dict held inside. The
//! mapping answers what a dict answers for reading (`r[key]`, `get`, `in`, `len`, iteration,
//! `keys`, `values`, `items`, `==` with a dict or another result), registers as a
//! `collections.abc.Mapping`, and `to_dict()` (or `dict(r)`) gives the plain dict, every key
//! converted; it pickles as that dict.

use crate::pyser::to_python_with;
use crate::spectrum::modes_list;
use crate::strings::Strings;
use nutate::lagrange::CouplingReport;
use nutate::spacecraft::DecouplingReport;
use nutate::stability::Mode;
use pyo3::exceptions::{PyKeyError, PyTypeError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyList, PyString, PyTuple};
use std::sync::Arc;

/// The keys converted on first access, in their order after the others: the mode list, then
/// (the paper's satellite only) the coupling reports.
const LAZY: [&str; 3] = ["modes", "decoupling", "builder_coupling"];

/// The parts of a result kept in Rust until asked for.
pub(crate) struct Lazy {
    /// Every mode (`modes`).
    pub(crate) modes: Vec<Mode>,
    /// The verdict's ε [1/s]: a mode with |Re λ| ≤ ε has the decay time `inf`.
    pub(crate) epsilon: f64,
    /// The coupling reports (`None`: a vehicle's report has none).
    pub(crate) coupling: Option<Coupling>,
}

/// The coupling reports of the paper satellite's analysis.
pub(crate) struct Coupling {
    /// The rigid decoupling terms (`decoupling`).
    pub(crate) decoupling: DecouplingReport,
    /// The energy builder's coupling report (`builder_coupling`).
    pub(crate) builder_coupling: Option<CouplingReport>,
}

/// The result of ``eigen()``: a read-only mapping with the keys its docstring lists.
///
/// Reads as a dict does (``r["decay_time"]``, ``r.get(k)``, ``k in r``, ``len(r)``,
/// iteration, ``keys()``, ``values()``, ``items()``, ``==``); ``modes``, ``decoupling`` and
/// ``builder_coupling`` are converted on first access (and come last in iteration). ``to_dict()`` (or ``dict(r)``) gives a
/// plain, mutable dict of every key; a result pickles as that dict.
#[pyclass(module = "nutate._nutate", frozen, mapping)]
pub(crate) struct EigenResult {
    /// Every key but the lazy ones, converted.
    eager: Py<PyDict>,
    /// The lazy parts; shared, so that the benchmark hook can make many results of one
    /// report without copying them.
    lazy: Arc<Lazy>,
    /// The lazy parts, converted on first access.
    converted: PyOnceLock<Py<PyDict>>,
}

impl EigenResult {
    /// The result of the converted keys `eager` and the `lazy` parts.
    pub(crate) fn new(eager: Bound<'_, PyDict>, lazy: Arc<Lazy>) -> Self {
        Self {
            eager: eager.unbind(),
            lazy,
            converted: PyOnceLock::new(),
        }
    }

    /// The lazy keys of this result, in order.
    fn lazy_keys(&self) -> &'static [&'static str] {
        if self.lazy.coupling.is_some() {
            &LAZY
        } else {
            &LAZY[..1]
        }
    }

    /// The lazy keys, each converted once.
    fn lazy_items<'py>(&self, py: Python<'py>) -> PyResult<&Bound<'py, PyDict>> {
        let d = self.converted.get_or_try_init(py, || {
            let d = PyDict::new(py);
            let s = Strings::new(py);
            let lazy = &*self.lazy;
            d.set_item(LAZY[0], modes_list(&s, &lazy.modes, lazy.epsilon)?)?;
            if let Some(c) = &lazy.coupling {
                d.set_item(LAZY[1], to_python_with(&s, &c.decoupling)?)?;
                d.set_item(LAZY[2], to_python_with(&s, &c.builder_coupling)?)?;
            }
            Ok::<_, PyErr>(d.unbind())
        })?;
        Ok(d.bind(py))
    }

    /// Whether `key` is one of the lazy keys of this result.
    fn is_lazy(&self, key: &Bound<'_, PyAny>) -> bool {
        key.cast::<PyString>().is_ok_and(|k| {
            k.to_cow()
                .is_ok_and(|k| self.lazy_keys().contains(&k.as_ref()))
        })
    }

    /// Every key, in order: the converted ones, then the lazy ones.
    fn key_list<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let keys = self.eager.bind(py).keys();
        for k in self.lazy_keys() {
            keys.append(k)?;
        }
        Ok(keys)
    }
}

#[pymethods]
impl EigenResult {
    fn __getitem__(&self, py: Python<'_>, key: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        if let Some(v) = self.eager.bind(py).get_item(key)? {
            return Ok(v.unbind());
        }
        if self.is_lazy(key)
            && let Some(v) = self.lazy_items(py)?.get_item(key)?
        {
            return Ok(v.unbind());
        }
        Err(PyKeyError::new_err(key.clone().unbind()))
    }

    fn __len__(&self, py: Python<'_>) -> usize {
        self.eager.bind(py).len() + self.lazy_keys().len()
    }

    fn __contains__(&self, py: Python<'_>, key: &Bound<'_, PyAny>) -> PyResult<bool> {
        Ok(self.eager.bind(py).contains(key)? || self.is_lazy(key))
    }

    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(self.key_list(py)?.into_any().try_iter()?.into_any())
    }

    /// The keys, as a dict's ``keys()`` view (set-like).
    fn keys<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        // The view of a dict with the same keys: nothing is converted.
        let d = PyDict::new(py);
        for k in self.key_list(py)? {
            d.set_item(k, py.None())?;
        }
        d.call_method0("keys")
    }

    /// The values, in the order of ``keys()`` (every key converted).
    fn values<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.to_dict(py)?.call_method0("values")
    }

    /// The (key, value) pairs, in the order of ``keys()`` (every key converted).
    fn items<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.to_dict(py)?.call_method0("items")
    }

    /// ``self[key]`` if ``key`` is a key, else ``default``.
    #[pyo3(signature = (key, default=None))]
    fn get(
        &self,
        py: Python<'_>,
        key: &Bound<'_, PyAny>,
        default: Option<Py<PyAny>>,
    ) -> PyResult<Py<PyAny>> {
        if self.__contains__(py, key)? {
            self.__getitem__(py, key)
        } else {
            Ok(default.unwrap_or_else(|| py.None()))
        }
    }

    /// A plain dict of every key (a new one at each call, its values shared with this result).
    pub(crate) fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = self.eager.bind(py).copy()?;
        d.update(self.lazy_items(py)?.as_mapping())?;
        Ok(d)
    }

    /// ``to_dict()``: a dict's ``copy()`` is a dict.
    fn copy<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.to_dict(py)
    }

    fn __eq__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Py<PyAny>> {
        let theirs = if let Ok(r) = other.cast::<EigenResult>() {
            r.get().to_dict(py)?.into_any()
        } else if other.is_instance_of::<PyDict>() {
            other.clone()
        } else {
            return Ok(py.NotImplemented());
        };
        Ok(self
            .to_dict(py)?
            .eq(theirs)?
            .into_pyobject(py)?
            .to_owned()
            .into_any()
            .unbind())
    }

    fn __hash__(&self) -> PyResult<isize> {
        Err(PyTypeError::new_err("unhashable type: 'EigenResult'"))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!("EigenResult({})", self.to_dict(py)?.repr()?))
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let dict = py.get_type::<PyDict>().into_any();
        Ok((dict, PyTuple::new(py, [self.to_dict(py)?])?))
    }
}
