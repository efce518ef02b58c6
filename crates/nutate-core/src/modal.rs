//! An appendage in hybrid coordinates (Likins): rigid mass properties about its mount and
//! fixed-base modes.

use crate::error::{CoreError, invalid};
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// One fixed-base natural mode φ_i(r) of a cantilevered appendage, in the appendage's mount
/// axes. With the deformation d(r, t) = Σ φ_i(r) η_i(t) the modal coordinate η_i carries the
/// normalisation of φ_i (dimensionless for the mass-normalised shapes of `nutate-modes`, whose
/// modal mass is then 1 kg).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AppendageMode {
    /// Mode label, unique within the appendage (e.g. `"bending1"`).
    pub name: String,
    /// Fixed-base natural frequency ω_i (rad/s, ≥ 0).
    pub frequency: f64,
    /// Modal mass m_i = ∫ φ_i·φ_i dm (kg per unit η², > 0).
    pub modal_mass: f64,
    /// Momentum coefficient P_i = ∫ φ_i dm, mount axes (kg per unit η).
    pub momentum: Vector3<f64>,
    /// Angular-momentum coefficient H_i = ∫ r × φ_i dm about the mount point, mount axes
    /// (kg·m per unit η).
    pub angular_momentum: Vector3<f64>,
}

impl AppendageMode {
    /// Modal stiffness k_i = m_i ω_i² (N per unit η).
    #[must_use]
    pub fn modal_stiffness(&self) -> f64 {
        self.modal_mass * self.frequency * self.frequency
    }
}

/// An appendage's rigid and modal data, all in its mount axes and about its mount point (the
/// origin of the frame it is attached to). Fixed-base modes are orthogonal, so the modal mass
/// and stiffness matrices are diagonal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalData {
    /// Total mass m (kg, > 0).
    pub mass: f64,
    /// First moment ∫ r dm = m r_c of the undeformed appendage (kg·m).
    pub first_moment: Vector3<f64>,
    /// Inertia tensor ∫ (|r|² 𝟙 − r rᵀ) dm of the undeformed appendage about the mount point
    /// (kg·m²; rows in JSON and TOML).
    #[serde(with = "crate::serde_rows::matrix3")]
    pub inertia: Matrix3<f64>,
    /// The retained modes.
    pub modes: Vec<AppendageMode>,
    /// The shape integrals a spinning attachment frame needs (centrifugal and Coriolis terms
    /// of the deformation); `None` limits the appendage to a frame without nominal spin.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spin_integrals: Option<SpinIntegrals>,
}

/// The second-order shape integrals of an appendage on a spinning frame: with ω the frame's
/// angular velocity and d = Σ φ_i η_i the deformation, the kinetic energy gains
/// ∫(ω×r)·(ω×d) dm + ½∫|ω×d|² dm + ∫(ω×d)·ḋ dm, which these integrals express exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpinIntegrals {
    /// E_i = ∫ r φ_iᵀ dm for each mode, mount axes (kg·m per unit η; rows in JSON): the
    /// inertia tensor about the mount changes with η_i at the rate
    /// ∂J/∂η_i = 2 tr(E_i) 𝟙 − E_i − E_iᵀ.
    #[serde(with = "crate::serde_rows::vec_matrix3")]
    pub shape_moments: Vec<Matrix3<f64>>,
    /// F_ij = ∫ φ_i φ_jᵀ dm for every pair of modes, row-major over (i, j): n² matrices
    /// (kg per unit η²). Mass orthogonality makes tr F_ij = m_i δ_ij.
    #[serde(with = "crate::serde_rows::vec_matrix3")]
    pub shape_products: Vec<Matrix3<f64>>,
}

impl SpinIntegrals {
    /// F_ij (kg per unit η²).
    #[must_use]
    pub fn product(&self, i: usize, j: usize) -> &Matrix3<f64> {
        &self.shape_products[i * self.shape_moments.len() + j]
    }
}

impl ModalData {
    /// The same appendage described in another frame: its mount at `position` (m) in that
    /// frame's axes, with `dcm` taking mount-axis components to the frame's (v_frame = C
    /// v_mount, C orthonormal). Every integral is moved exactly (r' = p + C r): S' = C S + m p,
    /// J' = C J Cᵀ + m(|p|² 𝟙 − p pᵀ) + 2(p·C S)𝟙 − p (C S)ᵀ − (C S) pᵀ, P_i' = C P_i,
    /// H_i' = C H_i + p × P_i', E_i' = C E_i Cᵀ + p P_i'ᵀ, F_ij' = C F_ij Cᵀ. Frequencies and
    /// modal masses are unchanged.
    #[must_use]
    pub fn placed(&self, position: &Vector3<f64>, dcm: &Matrix3<f64>) -> Self {
        let p = *position;
        let s_rot = dcm * self.first_moment;
        // ∫ |p + r|² 𝟙 − (p + r)(p + r)ᵀ dm with ∫ r dm = S (rotated), ∫ r rᵀ-terms in J.
        let cross = 2.0 * p.dot(&s_rot) * Matrix3::identity()
            - p * s_rot.transpose()
            - s_rot * p.transpose();
        let point = self.mass * (p.norm_squared() * Matrix3::identity() - p * p.transpose());
        let inertia = dcm * self.inertia * dcm.transpose() + point + cross;
        let modes = self
            .modes
            .iter()
            .map(|m| {
                let momentum = dcm * m.momentum;
                AppendageMode {
                    momentum,
                    angular_momentum: dcm * m.angular_momentum + p.cross(&momentum),
                    ..m.clone()
                }
            })
            .collect::<Vec<_>>();
        let spin_integrals = self.spin_integrals.as_ref().map(|si| SpinIntegrals {
            shape_moments: si
                .shape_moments
                .iter()
                .zip(&modes)
                .map(|(e, m)| dcm * e * dcm.transpose() + p * m.momentum.transpose())
                .collect(),
            shape_products: si
                .shape_products
                .iter()
                .map(|f| dcm * f * dcm.transpose())
                .collect(),
        });
        Self {
            mass: self.mass,
            first_moment: s_rot + self.mass * p,
            inertia,
            modes,
            spin_integrals,
        }
    }

    /// Checks the data of an appendage named `name`: positive finite mass, finite first
    /// moment, a symmetric inertia tensor whose principal moments are non-negative and obey
    /// the triangle inequality, positive modal masses, non-negative frequencies, finite
    /// coefficients and unique mode names.
    ///
    /// # Errors
    /// [`CoreError::InvalidValue`] naming `<name>.<field>` and the value;
    /// [`CoreError::Coordinate`] for a repeated mode name.
    pub fn validate(&self, name: &str) -> Result<(), CoreError> {
        let field = |f: &str| format!("{name}.{f}");
        if !(self.mass.is_finite() && self.mass > 0.0) {
            return Err(invalid(&field("mass"), self.mass, "must be finite and > 0"));
        }
        if let Some(x) = self.first_moment.iter().find(|x| !x.is_finite()) {
            return Err(invalid(&field("first_moment"), *x, "must be finite"));
        }
        check_inertia(&field("inertia"), &self.inertia)?;
        for (i, m) in self.modes.iter().enumerate() {
            let f = |s: &str| field(&format!("modes[{i}].{s}"));
            if !(m.modal_mass.is_finite() && m.modal_mass > 0.0) {
                return Err(invalid(
                    &f("modal_mass"),
                    m.modal_mass,
                    "must be finite and > 0",
                ));
            }
            if !(m.frequency.is_finite() && m.frequency >= 0.0) {
                return Err(invalid(
                    &f("frequency"),
                    m.frequency,
                    "must be finite and >= 0",
                ));
            }
            if let Some(x) = m
                .momentum
                .iter()
                .chain(m.angular_momentum.iter())
                .find(|x| !x.is_finite())
            {
                return Err(invalid(
                    &f("momentum/angular_momentum"),
                    *x,
                    "must be finite",
                ));
            }
            if self.modes[..i].iter().any(|o| o.name == m.name) {
                return Err(CoreError::Coordinate {
                    name: m.name.clone(),
                    problem: "mode name used twice in one appendage",
                });
            }
        }
        if let Some(si) = &self.spin_integrals {
            si.validate(&field("spin_integrals"), &self.modes)?;
        }
        Ok(())
    }
}

/// Relative tolerance of the mass-orthogonality check tr F_ij = m_i δ_ij: shapes read from a
/// finite-element output with eight significant digits are orthogonal to about 1e-7, so 1e-6
/// of √(m_i m_j) accepts them and still refuses shapes that belong to other modes.
const ORTHOGONALITY_TOL: f64 = 1e-6;

impl SpinIntegrals {
    /// Checks the counts (n shape moments, n² products), finiteness, F_ji = F_ijᵀ and mass
    /// orthogonality tr F_ij = m_i δ_ij against the modes' modal masses.
    ///
    /// # Errors
    /// [`CoreError::InvalidValue`] naming `<field>.<entry>` and the offending value.
    pub fn validate(&self, field: &str, modes: &[AppendageMode]) -> Result<(), CoreError> {
        let n = modes.len();
        if self.shape_moments.len() != n {
            return Err(invalid(
                &format!("{field}.shape_moments"),
                self.shape_moments.len() as f64,
                &format!("needs one matrix per mode ({n})"),
            ));
        }
        if self.shape_products.len() != n * n {
            return Err(invalid(
                &format!("{field}.shape_products"),
                self.shape_products.len() as f64,
                &format!("needs n² = {} matrices, row-major over mode pairs", n * n),
            ));
        }
        let all = self.shape_moments.iter().chain(&self.shape_products);
        if let Some(x) = all.flat_map(|m| m.iter()).find(|x| !x.is_finite()) {
            return Err(invalid(field, *x, "must be finite"));
        }
        for i in 0..n {
            for j in 0..n {
                let f = self.product(i, j);
                let scale = (modes[i].modal_mass * modes[j].modal_mass).sqrt();
                let asym = (f - self.product(j, i).transpose()).abs().max();
                if asym > ORTHOGONALITY_TOL * scale {
                    return Err(invalid(
                        &format!("{field}.shape_products[{i},{j}]"),
                        asym,
                        "F_ji must equal F_ijᵀ",
                    ));
                }
                let want = if i == j { modes[i].modal_mass } else { 0.0 };
                let tr = f.trace();
                if (tr - want).abs() > ORTHOGONALITY_TOL * scale {
                    return Err(invalid(
                        &format!("{field}.shape_products[{i},{j}]"),
                        tr,
                        &format!("trace must be m_i δ_ij = {want:e} (mass orthogonality)"),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// Checks that `j` is a physical inertia tensor: finite, symmetric, principal moments ≥ 0
/// obeying I_i ≤ I_j + I_k (a point mass or a rod has a zero moment, which is allowed here).
fn check_inertia(field: &str, j: &Matrix3<f64>) -> Result<(), CoreError> {
    if let Some(x) = j.iter().find(|x| !x.is_finite()) {
        return Err(invalid(field, *x, "must be finite"));
    }
    let scale = j.abs().max();
    let asym = (j - j.transpose()).abs().max();
    if asym > 1e-12 * scale {
        return Err(invalid(field, asym, "inertia tensor must be symmetric"));
    }
    let e = j.symmetric_eigen().eigenvalues;
    let tol = 1e-12 * scale.max(f64::MIN_POSITIVE);
    let min = e.min();
    if min < -tol {
        return Err(invalid(field, min, "principal moments must be >= 0"));
    }
    let (a, b, c) = (e[0], e[1], e[2]);
    if a > b + c + tol || b > a + c + tol || c > a + b + tol {
        return Err(invalid(
            field,
            e.max(),
            "principal moments violate the triangle inequality I_i <= I_j + I_k",
        ));
    }
    Ok(())
}
