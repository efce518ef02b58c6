//! The part of `eigen`'s result that the paper satellite's report and a vehicle's share: the
//! eigenvalues, the modes, the nutation mode and the verdict, as `nutate eigen --json` gives
//! them (`nutate::output`'s conventions, a neutral mode's decay time `inf` where the JSON
//! has `null`).

use crate::strings::Strings;
use numpy::{Complex64, PyArray1};
use nutate::spacecraft::groups;
use nutate::stability::{Mode, Verdict};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};

/// Decay time −1/Re λ (s) with the command's neutral convention: `inf` when |Re λ| ≤ ε
/// (`epsilon`, 1/s), where the command prints `null`.
pub(crate) fn decay_time(re: f64, epsilon: f64) -> f64 {
    nutate::output::decay_time(re, epsilon).unwrap_or(f64::INFINITY)
}

/// A mode's dict with its keys and no values, copied for each mode: a copy has its table at
/// the size of six keys already, where a new dict would grow at the sixth.
static MODE: pyo3::sync::PyOnceLock<Py<PyDict>> = pyo3::sync::PyOnceLock::new();

/// A coordinate group's name as a Python string: the interned string of a group of
/// `nutate_spacecraft::groups` (made once per process, as a key), any other name from the
/// call's table.
fn group<'py>(s: &Strings<'py>, name: &str) -> Bound<'py, PyString> {
    let py = s.py();
    let known = match name {
        groups::NUTATION => intern!(py, "nutation"),
        groups::DAMPER => intern!(py, "damper"),
        groups::FUEL => intern!(py, "fuel"),
        groups::APPENDAGE => intern!(py, "appendage"),
        groups::DESPIN => intern!(py, "despin"),
        groups::SPIN => intern!(py, "spin"),
        groups::SPIN_APPENDAGE => intern!(py, "spin_appendage"),
        other => return s.get(other),
    };
    known.clone()
}

/// Sets `eigenvalues` (complex numpy array), `labels`, `nutation_mode`, `nutation`,
/// `decay_time`, `stable` and `verdict` of `d`; `modes` waits for [`modes_list`] (the
/// result converts it on first access: it is most of the result's objects).
///
/// Its cost is that of the Python objects, so none is made twice: the keys are PyO3's
/// interned strings (`intern!`: made on first use, then immutable and shared by every call,
/// the Python equivalent of a string constant), and so are the group names that every mode
/// repeats ([`group`]; other labels come from the call's [`Strings`] table).
pub(crate) fn spectrum_items<'py>(
    d: &Bound<'py, PyDict>,
    s: &Strings<'py>,
    modes: &[Mode],
    nutation_mode: usize,
    verdict: &Verdict,
) -> PyResult<()> {
    let py = d.py();
    let eps = verdict.epsilon;
    let eig: Vec<Complex64> = modes.iter().map(|m| Complex64::new(m.re, m.im)).collect();
    d.set_item(intern!(py, "eigenvalues"), PyArray1::from_vec(py, eig))?;
    let labels = modes.iter().map(|m| group(s, &m.label));
    d.set_item(intern!(py, "labels"), PyList::new(py, labels)?)?;
    d.set_item(intern!(py, "nutation_mode"), nutation_mode)?;
    let n = modes
        .get(nutation_mode)
        .ok_or_else(|| crate::errors::internal("the nutation mode is not among the modes"))?;
    let nd = PyDict::new(py);
    nd.set_item(intern!(py, "re"), n.re)?;
    nd.set_item(intern!(py, "im"), n.im)?;
    nd.set_item(intern!(py, "frequency"), n.frequency)?;
    nd.set_item(intern!(py, "decay_time"), decay_time(n.re, eps))?;
    d.set_item(intern!(py, "nutation"), nd)?;
    d.set_item(intern!(py, "decay_time"), decay_time(n.re, eps))?;
    d.set_item(intern!(py, "stable"), verdict.is_stable())?;
    let v = PyDict::new(py);
    v.set_item(intern!(py, "stable"), verdict.is_stable())?;
    v.set_item(intern!(py, "epsilon"), verdict.epsilon)?;
    v.set_item(intern!(py, "max_growth_rate"), verdict.max_growth_rate)?;
    v.set_item(intern!(py, "unstable_modes"), &verdict.unstable_modes)?;
    v.set_item(intern!(py, "neutral_modes"), &verdict.neutral_modes)?;
    d.set_item(intern!(py, "verdict"), v)?;
    Ok(())
}

/// `modes`: one dict per mode (`re`, `im` [1/s], `frequency` [rad/s], `decay_time` [s, `inf`
/// when |Re λ| ≤ `epsilon`], `label`, `participation`), as `nutate eigen --json` lists them.
pub(crate) fn modes_list<'py>(
    s: &Strings<'py>,
    modes: &[Mode],
    epsilon: f64,
) -> PyResult<Bound<'py, PyList>> {
    let py = s.py();
    let list = PyList::empty(py);
    let template = MODE.get_or_try_init(py, || {
        let t = PyDict::new(py);
        for k in [
            "re",
            "im",
            "frequency",
            "decay_time",
            "label",
            "participation",
        ] {
            t.set_item(PyString::intern(py, k), py.None())?;
        }
        Ok::<_, PyErr>(t.unbind())
    })?;
    for m in modes {
        let md = template.bind(py).copy()?;
        md.set_item(intern!(py, "re"), m.re)?;
        md.set_item(intern!(py, "im"), m.im)?;
        md.set_item(intern!(py, "frequency"), m.frequency)?;
        md.set_item(intern!(py, "decay_time"), decay_time(m.re, epsilon))?;
        md.set_item(intern!(py, "label"), group(s, &m.label))?;
        let part = PyDict::new(py);
        for (group, x) in &m.participation {
            part.set_item(self::group(s, group), x)?;
        }
        md.set_item(intern!(py, "participation"), part)?;
        list.append(md)?;
    }
    Ok(list)
}
