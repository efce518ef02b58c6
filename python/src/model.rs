//! `modes` and `linearize` with its `LinearModel` class.

use crate::convert::{load_config, matrix, ser_to_py, to_py, vector};
use crate::errors::{self, to_py_err};
use nalgebra::Vector3;
use nutate::api::linearize::{
    Cyclic, linearize_system, satellite_system, state_space, vehicle_system,
};
use nutate::lagrange::LinearSystem;
use nutate::modes::{
    ModeClass, array_critical_tension, array_frequencies, euler_tension, modal_data,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use serde::{Deserialize, Serialize};

/// Natural frequencies of the configured solar-array wing (``nutate modes``).
///
/// ``modal``: also return the modal data about the wing root; ``lateral_hz``: first lateral
/// frequency [Hz] as direct input (the blanket's in-plane shear stiffness is solved for it).
/// Returns a dict: ``bending``, ``twisting``, ``lateral`` (numpy arrays, Hz),
/// ``critical_tension`` (class, tension_per_width [N/m], euler_tension [N/m]), ``array``
/// (the wing's configuration, SI), and with ``modal`` ``modal_data`` (per class: class,
/// index, mode {name, frequency [rad/s], modal_mass [kg], momentum [kg],
/// angular_momentum [kg m]}, strain_stiffness [N/m]).
///
/// As the command, always of the configuration's ``[array]`` wing (the paper's FRUSA
/// wing), also when the configuration has a ``[vehicle]``, whose appendages carry their own
/// modal data.
#[pyfunction]
#[pyo3(signature = (*, config=None, set=None, modal=false, lateral_hz=None))]
pub(crate) fn modes<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
    set: Option<&Bound<'py, PyDict>>,
    modal: bool,
    lateral_hz: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut cfg = load_config(config, set)?;
    if let Some(hz) = lateral_hz {
        let target = nutate::units::hz_to_rad_s(hz);
        cfg.array.blanket_shear_stiffness = nutate::modes::calibrate::shear_stiffness_for_lateral(
            &cfg.array, target,
        )
        .map_err(|e| errors::config(&format!("lateral_hz = {hz}: {}", errors::chain(&e))))?;
    }
    let a = cfg.array;
    let computed = py.detach(|| {
        let f = array_frequencies(&a)?;
        let critical = array_critical_tension(&a)?;
        let modal = if modal {
            let mut list = Vec::new();
            for c in ModeClass::ALL {
                list.push((
                    c.name(),
                    modal_data(&a, c, a.modes_for(c), &Vector3::zeros())?,
                ));
            }
            Some(list)
        } else {
            None
        };
        Ok::<_, nutate::modes::ModesError>((f, critical, modal))
    });
    let (f, (class, p), modal) = computed.map_err(|e| to_py_err(&e))?;
    let d = PyDict::new(py);
    d.set_item("bending", vector(py, f.bending))?;
    d.set_item("twisting", vector(py, f.twisting))?;
    d.set_item("lateral", vector(py, f.lateral))?;
    let c = PyDict::new(py);
    c.set_item("class", ser_to_py(py, &class)?)?;
    c.set_item("tension_per_width", p)?;
    c.set_item("euler_tension", euler_tension(&a))?;
    d.set_item("critical_tension", c)?;
    d.set_item("array", ser_to_py(py, &a)?)?;
    if let Some(list) = modal {
        let m = PyDict::new(py);
        for (name, data) in list {
            m.set_item(name, ser_to_py(py, &data)?)?;
        }
        d.set_item("modal_data", m)?;
    }
    Ok(d)
}

/// What a pickled `LinearModel` carries.
#[derive(Serialize, Deserialize)]
struct Stored {
    system: LinearSystem,
    coupling: serde_json::Value,
    residual: Option<String>,
    /// The coordinates `state_space` keeps as rates only.
    cyclic: Vec<String>,
}

/// The labelled linearized equations M q̈ + (G + D) q̇ + (K + H) q = f0 of the satellite.
///
/// Matrices are numpy 2-D arrays (row-major), rows and columns in the order of
/// ``coordinates``; SI units (kg m², N m s/rad, N m/rad for the attitude angles; kg, N s/m,
/// N/m for translations).
#[pyclass(module = "nutate._nutate", frozen)]
pub(crate) struct LinearModel {
    stored: Stored,
}

#[pymethods]
impl LinearModel {
    /// Mass matrix M.
    #[getter(M)]
    fn mass<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        matrix(py, &self.stored.system.mass).into_any()
    }
    /// Gyroscopic matrix G (skew-symmetric).
    #[getter(G)]
    fn gyroscopic<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        matrix(py, &self.stored.system.gyroscopic).into_any()
    }
    /// Damping matrix D (symmetric).
    #[getter(D)]
    fn damping<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        matrix(py, &self.stored.system.damping).into_any()
    }
    /// Stiffness matrix K (symmetric).
    #[getter(K)]
    fn stiffness<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        matrix(py, &self.stored.system.stiffness).into_any()
    }
    /// Circulatory matrix H (skew-symmetric).
    #[getter(H)]
    fn circulatory<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        matrix(py, &self.stored.system.circulatory).into_any()
    }
    /// Residual generalized force of the nominal motion f0 (zero when it is a solution).
    #[getter]
    fn f0<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vector(
            py,
            self.stored.system.nominal_force.iter().copied().collect(),
        )
        .into_any()
    }
    /// The coordinates: list of dicts {name, group, nominal}.
    #[getter]
    fn coordinates<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        ser_to_py(py, &self.stored.system.coordinates)
    }
    /// Coordinate names, in matrix order.
    #[getter]
    fn names(&self) -> Vec<String> {
        self.stored
            .system
            .coordinates
            .iter()
            .map(|c| c.name.clone())
            .collect()
    }
    /// Coordinate groups (nutation, spin, despin, damper, fuel, appendage), in matrix order.
    #[getter]
    fn groups(&self) -> Vec<String> {
        self.stored
            .system
            .coordinates
            .iter()
            .map(|c| c.group.clone())
            .collect()
    }
    /// The decoupling analysis (groups, links, blocks, relative_tolerance).
    #[getter]
    fn coupling<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.stored.coupling)
    }
    /// The coordinates ``state_space()`` keeps as rates only, as ``eigen`` does: the attitude
    /// angles (group nutation) of the paper's satellite; every coordinate whose value enters
    /// no force (zero K and H rows and columns) of a ``[vehicle]``.
    #[getter]
    fn cyclic(&self) -> Vec<String> {
        self.stored.cyclic.clone()
    }
    /// Why the nominal motion is not a solution (None when it is).
    #[getter]
    fn residual(&self) -> Option<String> {
        self.stored.residual.clone()
    }
    /// The whole linearization as the command line's ``system`` JSON (energies included).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        ser_to_py(py, &self.stored.system)
    }
    /// First-order form ẏ = A y + B u, x = C y + D u: y = (q̇ of every coordinate, q of the
    /// non-cyclic ones, see ``cyclic``), u the generalized forces on the coordinates,
    /// B = [M⁻¹; 0], C = I, D = 0. A's eigenvalues are those of ``eigen``: for a
    /// ``[vehicle]`` exactly those (and ``state_names`` are ``eigen``'s); for the paper's
    /// satellite those plus the zero eigenvalues of the spin and despin coordinates that
    /// ``eigen`` leaves out when they decouple (its ``decoupling`` report). Returns a dict
    /// {A, B, C, D, state_names, input_names} (hand A, B, C, D to ``control.ss``).
    fn state_space<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let ss = state_space(&self.stored.system.model, &self.stored.cyclic)
            .map_err(|e| to_py_err(&e))?;
        let d = PyDict::new(py);
        d.set_item("A", matrix(py, &ss.a))?;
        d.set_item("B", matrix(py, &ss.b))?;
        d.set_item("C", matrix(py, &ss.c))?;
        let zeros = nalgebra::DMatrix::zeros(ss.c.nrows(), ss.b.ncols());
        d.set_item("D", matrix(py, &zeros))?;
        d.set_item("state_names", ss.state_names)?;
        d.set_item("input_names", ss.input_names)?;
        Ok(d)
    }
    fn __repr__(&self) -> String {
        format!(
            "LinearModel({} coordinates: {})",
            self.stored.system.coordinates.len(),
            self.names().join(", ")
        )
    }
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let text = serde_json::to_string(&slf.get().stored)
            .map_err(|e| errors::internal(&e.to_string()))?;
        let f = py
            .import("nutate._nutate")?
            .getattr("_linear_model_from_json")?;
        Ok((f, PyTuple::new(py, [text])?))
    }
}

/// Rebuilds a pickled `LinearModel`.
#[pyfunction]
pub(crate) fn _linear_model_from_json(text: &str) -> PyResult<LinearModel> {
    let stored: Stored =
        serde_json::from_str(text).map_err(|e| errors::internal(&e.to_string()))?;
    Ok(LinearModel { stored })
}

/// The labelled linearized equations of the configured satellite, or of its ``[vehicle]``
/// (``nutate linearize``).
///
/// ``coupling_tolerance``: entries below this fraction of their matrix's largest entry count
/// as zero in the decoupling analysis. Returns a ``LinearModel`` (attributes M, G, D, K, H,
/// f0, coordinates, names, groups, coupling, residual, cyclic; ``state_space()``).
#[pyfunction]
#[pyo3(signature = (*, config=None, set=None, coupling_tolerance=1e-12))]
pub(crate) fn linearize(
    py: Python<'_>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyDict>>,
    coupling_tolerance: f64,
) -> PyResult<LinearModel> {
    let cfg = load_config(config, set)?;
    let (lin, cyclic) = py.detach(|| {
        let (sys, cyclic) = match &cfg.vehicle {
            Some(v) => (vehicle_system(v), Cyclic::Unforced),
            None => (satellite_system(&cfg.spacecraft()), Cyclic::AttitudeAngles),
        };
        let sys = sys.map_err(|e| to_py_err(&e))?;
        let lin = linearize_system(&sys, coupling_tolerance).map_err(|e| to_py_err(&e))?;
        Ok::<_, PyErr>((lin, cyclic))
    })?;
    let coupling =
        serde_json::to_value(&lin.coupling).map_err(|e| errors::internal(&e.to_string()))?;
    Ok(LinearModel {
        stored: Stored {
            cyclic: cyclic.names(&lin.system.model),
            system: lin.system,
            coupling,
            residual: lin.residual.map(|e| errors::chain(&e)),
        },
    })
}
