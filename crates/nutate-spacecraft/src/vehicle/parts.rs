//! The parts of a [`Vehicle`](super::Vehicle), each with its own checks.

use super::tank::FuelTank;
use crate::error::{SpacecraftError, invalid};
use nalgebra::{Matrix3, Vector3};
use nutate_core::ModalData;
use nutate_damping::{DamperConfig, FuelBody};
use nutate_kinematics::{EulerSequence, InertiaTensor};
use nutate_modes::ArrayConfig;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

fn finite3(field: &str, v: &[f64; 3]) -> Vec<SpacecraftError> {
    v.iter()
        .enumerate()
        .filter(|(_, x)| !x.is_finite())
        .map(|(i, x)| invalid(&format!("{field}[{i}]"), *x, "must be finite"))
        .collect()
}

fn positive(field: &str, x: f64) -> Option<SpacecraftError> {
    (!(x.is_finite() && x > 0.0)).then(|| invalid(field, x, "must be finite and > 0"))
}

fn non_negative(field: &str, x: f64) -> Option<SpacecraftError> {
    (!(x.is_finite() && x >= 0.0)).then(|| invalid(field, x, "must be finite and >= 0"))
}

/// A physical, positive definite inertia tensor (symmetric, principal moments > 0 obeying the
/// triangle inequality), through `nutate-kinematics`. All zeros (a point mass) is accepted
/// when `point_mass_allowed`: the energy builder takes it as a particle. A single zero moment
/// (a thin rod) is refused: the builder's rigid body needs all three.
fn inertia_problem(
    field: &str,
    j: &[[f64; 3]; 3],
    point_mass_allowed: bool,
) -> Option<SpacecraftError> {
    let m = Matrix3::from_fn(|r, c| j[r][c]);
    if point_mass_allowed && m == Matrix3::zeros() {
        return None;
    }
    if let Some(x) = m.iter().find(|x| !x.is_finite()) {
        return Some(invalid(field, *x, "must be finite"));
    }
    let t = match InertiaTensor::new(m) {
        Ok(t) => t,
        Err(e) => {
            return Some(SpacecraftError::InvalidSetting {
                field: field.into(),
                constraint: e.to_string(),
            });
        }
    };
    if t.require_positive_definite().is_err() {
        let min = m.symmetric_eigen().eigenvalues.min();
        return Some(invalid(
            field,
            min,
            "principal moments must be > 0 (positive definite)",
        ));
    }
    None
}

/// The problems of a body's mass, mass centre and central inertia (`point_mass_allowed`: as
/// [`inertia_problem`]).
fn mass_problems(
    field: &str,
    mass: f64,
    centre: &[f64; 3],
    inertia: &[[f64; 3]; 3],
    point_mass_allowed: bool,
) -> Vec<SpacecraftError> {
    let mut out: Vec<_> = positive(&format!("{field}.mass"), mass)
        .into_iter()
        .collect();
    out.extend(finite3(&format!("{field}.centre"), centre));
    out.extend(inertia_problem(
        &format!("{field}.inertia"),
        inertia,
        point_mass_allowed,
    ));
    out
}

/// The main body: mass properties about its own mass centre and its nominal spin.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Bus {
    /// Mass (kg, > 0).
    pub mass: f64,
    /// Mass centre in bus axes (m).
    pub centre: [f64; 3],
    /// Inertia tensor about the mass centre, bus axes (kg·m², rows; positive definite).
    pub inertia: [[f64; 3]; 3],
    /// Nominal spin rate about the bus axis a3 (rad/s): 0 for a despun platform (dual-spin),
    /// non-zero for a spinner.
    pub spin_rate: f64,
}

impl Default for Bus {
    fn default() -> Self {
        Self {
            mass: 1.0,
            centre: [0.0; 3],
            inertia: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            spin_rate: 0.0,
        }
    }
}

impl Bus {
    pub(crate) fn validate(&self, field: &str) -> Vec<SpacecraftError> {
        let mut out = mass_problems(field, self.mass, &self.centre, &self.inertia, false);
        if !self.spin_rate.is_finite() {
            out.push(invalid(
                &format!("{field}.spin_rate"),
                self.spin_rate,
                "must be finite",
            ));
        }
        out
    }
}

/// A rigid body fixed to the bus.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    /// Unique name.
    pub name: String,
    /// Mass (kg, > 0).
    pub mass: f64,
    /// Mass centre in bus axes (m).
    pub centre: [f64; 3],
    /// Inertia tensor about the mass centre, bus axes (kg·m², rows; positive definite, or all
    /// zeros for a point mass).
    #[serde(default)]
    pub inertia: [[f64; 3]; 3],
}

impl Body {
    pub(crate) fn validate(&self, field: &str) -> Vec<SpacecraftError> {
        mass_problems(field, self.mass, &self.centre, &self.inertia, true)
    }
}

/// A rotor: a body of revolution on the bus spinning about its symmetry axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Rotor {
    /// Unique name.
    pub name: String,
    /// Mass centre in bus axes (m): on the spin axis.
    pub position: [f64; 3],
    /// Spin axis in bus axes (any length > 0; normalised on use).
    pub axis: [f64; 3],
    /// Mass (kg, > 0).
    pub mass: f64,
    /// Moment of inertia about the spin axis (kg·m², > 0).
    pub axial_inertia: f64,
    /// Moment of inertia about a transverse axis through the mass centre (kg·m², ≥ 0).
    pub transverse_inertia: f64,
    /// Nominal spin rate relative to the bus (rad/s, ≠ 0).
    pub spin_rate: f64,
    /// Whether the spin angle is free (a coordinate `<name>.beta`, no motor torque) or held at
    /// its nominal rate by a speed loop (a momentum wheel).
    pub free: bool,
}

impl Default for Rotor {
    fn default() -> Self {
        Self {
            name: "rotor".into(),
            position: [0.0; 3],
            axis: [0.0, 0.0, 1.0],
            mass: 1.0,
            axial_inertia: 1.0,
            transverse_inertia: 0.5,
            spin_rate: 1.0,
            free: true,
        }
    }
}

impl Rotor {
    /// The unit spin axis, or `None` for a zero or non-finite axis.
    #[must_use]
    pub fn unit_axis(&self) -> Option<Vector3<f64>> {
        let a = Vector3::from(self.axis);
        let n = a.norm();
        (n.is_finite() && n > 0.0).then(|| a / n)
    }

    /// The DCM of the rotor's axes (3 along the spin axis) from bus axes: for an axis along a3
    /// the identity; otherwise the axes reached from the bus's by the smallest rotation that
    /// takes a3 to the spin axis.
    #[must_use]
    pub fn dcm(&self) -> Matrix3<f64> {
        let Some(u) = self.unit_axis() else {
            return Matrix3::identity();
        };
        let z = Vector3::z();
        let c = z.dot(&u);
        let k = z.cross(&u);
        let s = k.norm();
        if s < 1e-15 {
            // Along ±a3: the identity, or a half turn about a1.
            return if c > 0.0 {
                Matrix3::identity()
            } else {
                Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0))
            };
        }
        // Rodrigues: R takes bus vectors to rotor-axis vectors (R a3 = u); the DCM is Rᵀ.
        let k = k / s;
        let kx = k.cross_matrix();
        let r = Matrix3::identity() + kx * s + kx * kx * (1.0 - c);
        r.transpose()
    }

    pub(crate) fn validate(&self, field: &str) -> Vec<SpacecraftError> {
        let f = |s: &str| format!("{field}.{s}");
        let mut out = finite3(&f("position"), &self.position);
        if self.unit_axis().is_none() {
            out.push(invalid(
                &f("axis"),
                Vector3::from(self.axis).norm(),
                "must have a finite, non-zero length",
            ));
        }
        out.extend(positive(&f("mass"), self.mass));
        out.extend(positive(&f("axial_inertia"), self.axial_inertia));
        out.extend(non_negative(
            &f("transverse_inertia"),
            self.transverse_inertia,
        ));
        if self.axial_inertia > 2.0 * self.transverse_inertia * (1.0 + 1e-12) {
            out.push(invalid(
                &f("axial_inertia"),
                self.axial_inertia,
                &format!(
                    "a body of revolution has I_axial <= 2 I_transverse = {:e} kg m^2",
                    2.0 * self.transverse_inertia
                ),
            ));
        }
        if !(self.spin_rate.is_finite() && self.spin_rate != 0.0) {
            out.push(invalid(
                &f("spin_rate"),
                self.spin_rate,
                "must be finite and non-zero",
            ));
        }
        out
    }
}

/// The orientation of a part's axes relative to its carrier's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged, deny_unknown_fields)]
pub enum Orientation {
    /// An Euler sequence (`nutate-kinematics`, e.g. `"3-2-1"`) with its angles (rad): the
    /// part's axes are the carrier's turned by the three rotations in order.
    Euler {
        /// The sequence.
        sequence: EulerSequence,
        /// The angles (rad).
        angles: [f64; 3],
    },
    /// The DCM C of the part's axes from the carrier's (v_part = C v_carrier; rows,
    /// orthonormal with det +1).
    Dcm {
        /// The matrix, rows.
        dcm: [[f64; 3]; 3],
    },
}

impl Default for Orientation {
    fn default() -> Self {
        Self::Dcm {
            dcm: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        }
    }
}

/// Tolerance of the orthonormality check of a given DCM: entries printed with 15 significant
/// digits are orthonormal to ~1e-15; 1e-9 also accepts a DCM written with ten digits.
const ORTHONORMAL_TOL: f64 = 1e-9;

impl Orientation {
    /// The DCM C (v_part = C v_carrier).
    ///
    /// # Errors
    /// [`SpacecraftError::InvalidSetting`] (`field`) for a non-orthonormal DCM, non-finite
    /// angles or a sequence the kinematics refuse.
    pub fn dcm(&self, field: &str) -> Result<Matrix3<f64>, SpacecraftError> {
        match self {
            Self::Euler { sequence, angles } => {
                sequence
                    .dcm(angles)
                    .map_err(|e| SpacecraftError::InvalidSetting {
                        field: field.into(),
                        constraint: e.to_string(),
                    })
            }
            Self::Dcm { dcm } => {
                let c = Matrix3::from_fn(|r, k| dcm[r][k]);
                let err = (c * c.transpose() - Matrix3::identity()).abs().max();
                if err.is_nan() || err > ORTHONORMAL_TOL || c.determinant() < 0.0 {
                    return Err(invalid(
                        field,
                        err,
                        "the DCM must be orthonormal (|C Cᵀ − 1| <= 1e-9) with det C = +1",
                    ));
                }
                Ok(c)
            }
        }
    }
}

/// What an appendage is made of.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum AppendageModel {
    /// A rigid appendage: mass properties in its own axes.
    Rigid {
        /// Mass (kg, > 0).
        mass: f64,
        /// Mass centre in appendage axes from the mount point (m).
        centre: [f64; 3],
        /// Inertia tensor about the mass centre, appendage axes (kg·m², rows; positive
        /// definite, or all zeros for a point mass).
        #[serde(default)]
        inertia: [[f64; 3]; 3],
    },
    /// The FRUSA array of `nutate-modes` (wing axes: x along the wing from the root, z normal
    /// to the array plane) with the mode counts (bending, twisting, lateral) retained.
    Frusa {
        /// The array.
        array: ArrayConfig,
        /// Retained modes per class (bending, twisting, lateral), each 0..=20.
        modes: [usize; 3],
    },
    /// Modal data of a cantilevered appendage (`nutate_core::ModalData`), inline.
    Modal {
        /// The data, in appendage axes about the mount point.
        data: ModalData,
    },
    /// Modal data read from a file (the `nutate modal` JSON format; relative paths from the
    /// configuration file's folder are resolved by the caller).
    ModalFile {
        /// The file.
        file: PathBuf,
    },
}

/// An appendage mounted on the bus or a rotor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Appendage {
    /// Unique name (coordinates `<name>.<mode>`).
    pub name: String,
    /// Carrier: `"bus"` or a rotor's name.
    #[serde(default = "bus")]
    pub on: String,
    /// Mount point in the carrier's axes (m).
    #[serde(default)]
    pub position: [f64; 3],
    /// Appendage axes relative to the carrier's.
    #[serde(default)]
    pub orientation: Orientation,
    /// Structural damping ratio ζ of each retained mode (one value for all, or one per mode).
    #[serde(default)]
    pub damping_ratios: Vec<f64>,
    /// The model: one of `{ rigid = {…} }`, `{ frusa = {…} }`, `{ modal = {…} }`,
    /// `{ modal_file = {…} }`.
    pub model: AppendageModel,
    /// Of `modal` or `modal_file` data, keep only this many lowest-frequency modes (all when
    /// absent; a FRUSA appendage keeps `model.frusa.modes`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub retained_modes: Option<usize>,
    /// Add the residual flexibility of the modes not kept (`nutate_modal::residual`): up to
    /// six residual modes, the static response of the truncated modes to the mount's rigid
    /// accelerations, appended to the kept ones (coordinates `<name>.residual1`, …). The
    /// truncated modes are those of the data beyond `retained_modes`, or, for a FRUSA
    /// appendage, modes up to 20 per retained class (a class left out stays rigid).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub residual_flexibility: bool,
}

/// Mode count per class of a FRUSA wing from which its residual flexibility is formed: the
/// most `nutate-modes` computes.
pub const FRUSA_REFERENCE_MODES: usize = 20;

fn bus() -> String {
    super::BUS.into()
}

impl Appendage {
    pub(crate) fn validate(&self, field: &str) -> Vec<SpacecraftError> {
        let f = |s: &str| format!("{field}.{s}");
        let mut out = finite3(&f("position"), &self.position);
        if let Err(e) = self.orientation.dcm(&f("orientation")) {
            out.push(e);
        }
        for (i, z) in self.damping_ratios.iter().enumerate() {
            if !(z.is_finite() && (0.0..1.0).contains(z)) {
                out.push(invalid(
                    &f(&format!("damping_ratios[{i}]")),
                    *z,
                    "must be in [0, 1)",
                ));
            }
        }
        out.extend(self.truncation_problems(field));
        match &self.model {
            AppendageModel::Rigid {
                mass,
                centre,
                inertia,
            } => {
                out.extend(mass_problems(field, *mass, centre, inertia, true));
            }
            AppendageModel::Frusa { array, modes } => {
                out.extend(array.validate().into_iter().map(SpacecraftError::from));
                for (i, n) in modes.iter().enumerate() {
                    if *n > 20 {
                        out.push(invalid(
                            &f(&format!("modes[{i}]")),
                            *n as f64,
                            "must be at most 20",
                        ));
                    }
                }
            }
            AppendageModel::Modal { data } => {
                if let Err(e) = data.validate(&f("data")) {
                    out.push(e.into());
                } else if let Err(source) = nutate_modal::check(data, &self.name) {
                    // Participation factors larger than the rigid mass properties allow (the
                    // effective-mass sum rules): data of another appendage, or mis-scaled.
                    out.push(SpacecraftError::ModalFile {
                        field: f("model.modal.data"),
                        source: crate::error::ModalFileSource(std::sync::Arc::new(source)),
                    });
                }
            }
            AppendageModel::ModalFile { .. } => {}
        }
        out
    }
}

impl Appendage {
    /// The problems of `retained_modes` and `residual_flexibility`: the first applies to
    /// modal data only and may not exceed the modes given; the second needs modes beyond the
    /// kept ones ([`SpacecraftError::NoTruncatedModes`]). A `modal_file` is checked once
    /// loaded (then it is `modal`).
    fn truncation_problems(&self, field: &str) -> Vec<SpacecraftError> {
        let f = |s: &str| format!("{field}.{s}");
        let mut out = Vec::new();
        let modal = matches!(
            self.model,
            AppendageModel::Modal { .. } | AppendageModel::ModalFile { .. }
        );
        if let (Some(r), false) = (self.retained_modes, modal) {
            out.push(invalid(
                &f("retained_modes"),
                r as f64,
                "applies to modal or modal_file data only (a FRUSA appendage keeps \
                 model.frusa.modes)",
            ));
        }
        match &self.model {
            AppendageModel::Rigid { .. } if self.residual_flexibility => {
                out.push(SpacecraftError::InvalidSetting {
                    field: f("residual_flexibility"),
                    constraint: "a rigid appendage has no modes to correct".into(),
                });
            }
            AppendageModel::Frusa { modes, .. } if self.residual_flexibility => {
                let computed = modes.iter().filter(|n| **n > 0).count() * FRUSA_REFERENCE_MODES;
                let kept: usize = modes.iter().sum();
                if kept >= computed {
                    out.push(SpacecraftError::NoTruncatedModes {
                        field: f("residual_flexibility"),
                        kept,
                        available: computed,
                    });
                }
            }
            AppendageModel::Modal { data } => {
                let n = data.modes.len();
                let kept = self.retained_modes.unwrap_or(n);
                if kept > n {
                    out.push(invalid(
                        &f("retained_modes"),
                        kept as f64,
                        &format!("the modal data hold {n} modes"),
                    ));
                } else if self.residual_flexibility && kept == n {
                    out.push(SpacecraftError::NoTruncatedModes {
                        field: f("residual_flexibility"),
                        kept,
                        available: n,
                    });
                }
            }
            _ => {}
        }
        out
    }
}

/// A pendulum damper (`nutate-damping`) on the bus or a rotor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PendulumDamper {
    /// Unique name (coordinates `<name>.delta1`, `<name>.delta2`).
    pub name: String,
    /// Carrier: `"bus"`, or a rotor's name for a locked or absent damper (an active one on a
    /// rotor has its angles measured in the rotor, which turns relative to the bus, and would
    /// make the equations periodic: refused).
    #[serde(default = "bus")]
    pub on: String,
    /// The damper: hinge position and arm direction in the carrier's axes, mass, arm length,
    /// spring (`"tuned"` to the vehicle's rigid nutation frequency seen by the carrier, or a
    /// stiffness), dashpot c_d.
    pub pendulum: DamperConfig,
}

impl PendulumDamper {
    pub(crate) fn validate(&self, field: &str) -> Vec<SpacecraftError> {
        self.pendulum
            .validate()
            .into_iter()
            .map(|e| SpacecraftError::InvalidSetting {
                field: format!("{field}.pendulum"),
                constraint: e.to_string(),
            })
            .collect()
    }
}

/// A fuel slug in a rotor's cavity: the paper's model (Eqs. 10–12), the slug tilting relative
/// to the rotor against its boundary-layer torque. Given either by the slug's parameters
/// (`mass`, `axial_inertia`, `transverse_inertia`, `transverse_damping`, `axial_damping`, all
/// five) or by its `tank` (radius, fill fraction, density, kinematic viscosity), from which
/// they are derived ([`super::tank`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuelSlug {
    /// Unique name (coordinates `<name>.xi1`, `<name>.xi2`).
    pub name: String,
    /// The rotor whose cavity holds it.
    pub rotor: String,
    /// Whether the slug moves (`true`) or is locked to the rotor.
    #[serde(default = "yes")]
    pub active: bool,
    /// Cavity centre in rotor axes from the rotor's mass centre (m); with a `tank`, on the
    /// rotor's spin axis (x = y = 0).
    pub position: [f64; 3],
    /// Mass (kg, > 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Moment of inertia about the spin axis (kg·m²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axial_inertia: Option<f64>,
    /// Moment of inertia about a transverse axis through the cavity centre (kg·m²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transverse_inertia: Option<f64>,
    /// Transverse boundary-layer damping D_f = I_s1 c_f (N·m·s; Eq. 12).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transverse_damping: Option<f64>,
    /// Axial boundary-layer damping I_s3 c_f (N·m·s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axial_damping: Option<f64>,
    /// The tank the slug parameters are derived from, instead of giving them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tank: Option<FuelTank>,
}

fn yes() -> bool {
    true
}

/// The names of the slug parameters a [`FuelSlug`] gives without a tank.
const SLUG_FIELDS: [&str; 5] = [
    "mass",
    "axial_inertia",
    "transverse_inertia",
    "transverse_damping",
    "axial_damping",
];

impl FuelSlug {
    /// A slug given by its parameters (mass kg, position m in rotor axes, axial and
    /// transverse inertia kg·m², transverse and axial damping N·m·s).
    #[must_use]
    pub fn from_parameters(
        name: &str,
        rotor: &str,
        body: &FuelBody,
        transverse_damping: f64,
        axial_damping: f64,
    ) -> Self {
        Self {
            name: name.into(),
            rotor: rotor.into(),
            active: true,
            position: body.position,
            mass: Some(body.mass),
            axial_inertia: Some(body.axial_inertia),
            transverse_inertia: Some(body.transverse_inertia),
            transverse_damping: Some(transverse_damping),
            axial_damping: Some(axial_damping),
            tank: None,
        }
    }

    fn slug_values(&self) -> [Option<f64>; 5] {
        [
            self.mass,
            self.axial_inertia,
            self.transverse_inertia,
            self.transverse_damping,
            self.axial_damping,
        ]
    }

    pub(crate) fn validate(&self, field: &str) -> Vec<SpacecraftError> {
        let f = |s: &str| format!("{field}.{s}");
        let mut out = finite3(&f("position"), &self.position);
        let given: Vec<&str> = SLUG_FIELDS
            .iter()
            .zip(self.slug_values())
            .filter_map(|(n, v)| v.map(|_| *n))
            .collect();
        if let Some(tank) = &self.tank {
            if !given.is_empty() {
                out.push(SpacecraftError::InvalidSetting {
                    field: f("tank"),
                    constraint: format!(
                        "give either the tank or the slug parameters, not both (also given: {})",
                        given.join(", ")
                    ),
                });
            }
            out.extend(tank.validate(&f("tank")));
            let off_axis = self.position[0].hypot(self.position[1]);
            if off_axis > 1e-9 * tank.radius.abs().max(1.0) {
                out.push(invalid(
                    &f("position"),
                    off_axis,
                    "distance from the rotor's spin axis must be 0 for a tank (the vapour core                      of a spinning tank is coaxial with the spin)",
                ));
            }
            return out;
        }
        let missing: Vec<&str> = SLUG_FIELDS
            .iter()
            .zip(self.slug_values())
            .filter_map(|(n, v)| v.is_none().then_some(*n))
            .collect();
        if !missing.is_empty() {
            out.push(SpacecraftError::InvalidSetting {
                field: f(missing[0]),
                constraint: format!(
                    "missing: give all of {} or a tank = {{ radius, fill_fraction, density, \
                     kinematic_viscosity }} (missing: {})",
                    SLUG_FIELDS.join(", "),
                    missing.join(", ")
                ),
            });
        }
        out.extend(self.mass.and_then(|m| positive(&f("mass"), m)));
        for (name, v) in SLUG_FIELDS.iter().zip(self.slug_values()).skip(1) {
            out.extend(v.and_then(|x| non_negative(&f(name), x)));
        }
        out
    }

    /// The rigid slug: given, or the tank's (mass kg, inertias kg·m², position m).
    ///
    /// # Errors
    /// [`SpacecraftError::InvalidSetting`] when a slug parameter is missing.
    pub fn body(&self) -> Result<FuelBody, SpacecraftError> {
        if let Some(t) = &self.tank {
            return Ok(t.body(self.position));
        }
        let need = |v: Option<f64>, n: &str| {
            v.ok_or_else(|| SpacecraftError::InvalidSetting {
                field: format!("vehicle.fuel.{}.{n}", self.name),
                constraint: "missing (give it, or a tank)".into(),
            })
        };
        Ok(FuelBody {
            mass: need(self.mass, "mass")?,
            transverse_inertia: need(self.transverse_inertia, "transverse_inertia")?,
            axial_inertia: need(self.axial_inertia, "axial_inertia")?,
            position: self.position,
        })
    }

    /// The boundary-layer damping (D_f, D_f3) (N·m·s): given, or the tank's at the
    /// frequency Ω_n (rad/s) of the slug's motion relative to its rotor.
    ///
    /// # Errors
    /// A missing slug parameter; the tank's [`FuelTank::damping`] errors.
    pub fn damping(&self, relative_frequency: f64) -> Result<(f64, f64), SpacecraftError> {
        if let Some(t) = &self.tank {
            return t.damping(
                relative_frequency,
                &format!("vehicle.fuel.{}.tank", self.name),
            );
        }
        match (self.transverse_damping, self.axial_damping) {
            (Some(t), Some(a)) => Ok((t, a)),
            _ => Err(SpacecraftError::InvalidSetting {
                field: format!("vehicle.fuel.{}.transverse_damping", self.name),
                constraint: "missing (give transverse_damping and axial_damping, or a tank)".into(),
            }),
        }
    }
}
