//! Conversions between Python objects and the library's inputs and outputs: configuration
//! arguments, JSON trees, numpy arrays, and errors as Python exceptions.

use crate::errors;
use nalgebra::DMatrix;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use nutate::config::NutateConfig;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde_json::Value;

/// A JSON tree as Python objects: objects → dict, arrays → list, numbers → int or float,
/// null → None. Bit-exact: a JSON float is the f64 the library computed.
pub(crate) fn to_py<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any()
            } else if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any()
            } else {
                n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any()
            }
        }
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for x in items {
                list.append(to_py(py, x)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let d = PyDict::new(py);
            for (k, x) in map {
                d.set_item(k, to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// A serialisable value as Python objects: what [`to_py`] gives for its JSON tree, built
/// directly ([`crate::pyser`]).
pub(crate) fn ser_to_py<'py, T: serde::Serialize + ?Sized>(
    py: Python<'py>,
    v: &T,
) -> PyResult<Bound<'py, PyAny>> {
    Ok(crate::pyser::to_python(py, v)?)
}

/// A Python object as a JSON tree: dict (str keys), list/tuple, bool, int, float (finite),
/// str, None; numpy scalars and arrays through `tolist()`.
pub(crate) fn from_py(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Value> {
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if obj.is_instance_of::<PyInt>() {
        if let Ok(i) = obj.extract::<i64>() {
            return Ok(Value::from(i));
        }
        return Ok(Value::from(obj.extract::<u64>()?));
    }
    if obj.is_instance_of::<PyFloat>() {
        let x: f64 = obj.extract()?;
        return serde_json::Number::from_f64(x)
            .map(Value::Number)
            .ok_or_else(|| errors::config(&format!("{what}: {x} is not a finite number")));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.to_cow()?.into_owned()));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut map = serde_json::Map::new();
        for (k, v) in d.iter() {
            let key: String = k.extract().map_err(|_| {
                PyTypeError::new_err(format!("{what}: dict keys must be str, got {k}"))
            })?;
            let sub = format!("{what}.{key}");
            map.insert(key, from_py(&v, &sub)?);
        }
        return Ok(Value::Object(map));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut out = Vec::new();
        for (i, x) in obj.try_iter()?.enumerate() {
            out.push(from_py(&x?, &format!("{what}[{i}]"))?);
        }
        return Ok(Value::Array(out));
    }
    // numpy scalars and arrays.
    if obj.hasattr("tolist")? {
        let plain = obj.call_method0("tolist")?;
        if !plain.is(obj) {
            return from_py(&plain, what);
        }
    }
    Err(PyTypeError::new_err(format!(
        "{what}: cannot use a {} in a configuration",
        obj.get_type().name()?
    )))
}

/// The `--set` expressions of a `set=` dict: a str value is taken as the command line takes
/// it (JSON if it parses, else a string), any other value as its JSON text.
pub(crate) fn overrides(set: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<String>> {
    let Some(set) = set else {
        return Ok(Vec::new());
    };
    let mut out = Vec::new();
    for (k, v) in set.iter() {
        let key: String = k
            .extract()
            .map_err(|_| PyTypeError::new_err(format!("set: keys must be dotted str, got {k}")))?;
        let text = if let Ok(s) = v.cast::<PyString>() {
            s.to_cow()?.into_owned()
        } else {
            serde_json::to_string(&from_py(&v, &format!("set[{key:?}]"))?)
                .map_err(|e| errors::internal(&e.to_string()))?
        };
        out.push(format!("{key}={text}"));
    }
    Ok(out)
}

/// The configuration of `config=` (None: the embedded default; a str or os.PathLike: a .toml
/// or .json file; a dict: the configuration itself) with `set=` applied, checked.
pub(crate) fn load_config(
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyDict>>,
) -> PyResult<NutateConfig> {
    let sets = overrides(set)?;
    let result = match config {
        None => nutate::api::load_checked(None, &sets),
        Some(c) if c.is_none() => nutate::api::load_checked(None, &sets),
        Some(c) if c.is_instance_of::<PyDict>() => {
            let text = serde_json::to_string(&from_py(c, "config")?)
                .map_err(|e| errors::internal(&e.to_string()))?;
            nutate::api::from_json_checked(&text, "config dict", &sets)
        }
        Some(c) => {
            let path: std::path::PathBuf = c.extract().map_err(|_| {
                PyTypeError::new_err(format!(
                    "config must be None, a dict, or a path to a .toml/.json file, got {}",
                    c.get_type().name().map_or("?".into(), |n| n.to_string())
                ))
            })?;
            nutate::api::load_checked(Some(&path), &sets)
        }
    };
    result.map_err(|e| errors::to_py_err(&e))
}

/// A matrix as a C-contiguous (row-major) 2-D numpy array.
pub(crate) fn matrix<'py>(py: Python<'py>, m: &DMatrix<f64>) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((m.nrows(), m.ncols()), |(i, j)| m[(i, j)]).into_pyarray(py)
}

/// Rows as a 2-D numpy array (every row of length `cols`).
pub(crate) fn rows<'py>(
    py: Python<'py>,
    rows: &[Vec<f64>],
    cols: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    Array2::from_shape_vec((rows.len(), cols), flat)
        .map(|a| a.into_pyarray(py))
        .map_err(|e| errors::internal(&e.to_string()))
}

/// A 1-D numpy array.
pub(crate) fn vector<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// A sequence of numbers (list, tuple, numpy array) as a vector.
pub(crate) fn numbers(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    let seq = if obj.hasattr("tolist")? {
        obj.call_method0("tolist")?
    } else {
        obj.clone()
    };
    if let Ok(x) = seq.extract::<f64>() {
        return Ok(vec![x]);
    }
    seq.extract::<Vec<f64>>().map_err(|_| {
        PyTypeError::new_err(format!("{what} must be a number or a sequence of numbers"))
    })
}
