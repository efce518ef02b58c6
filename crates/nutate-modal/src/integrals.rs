//! The hybrid-coordinate integrals of a node table (Likins' appendage integrals evaluated
//! over lumped bodies). Each node is a rigid body of mass m_k and central inertia J_k at r_k
//! that moves with the node's translation φ_k and small rotation θ_k, so a point ρ of it moves
//! by φ_k + θ_k × ρ. With S_k = ∫ρρᵀ dm = ½ tr(J_k) 𝟙 − J_k its second moment, every integral
//! is exact for that body (∫ρ dm = 0 removes the cross terms):
//!
//! * m = Σ m_k, ∫r dm = Σ m_k r_k, J_mount = Σ m_k(|r_k|²𝟙 − r_k r_kᵀ) + J_k;
//! * m_i = Σ m_k |φ_ik|² + θ_ikᵀ J_k θ_ik;
//! * P_i = Σ m_k φ_ik;  H_i = Σ m_k r_k × φ_ik + J_k θ_ik;
//! * E_i = Σ m_k r_k φ_ikᵀ − S_k [θ_ik×];  F_ij = Σ m_k φ_ik φ_jkᵀ − [θ_ik×] S_k [θ_jk×].
//!
//! So the rotary inertia is not neglected anywhere: tr F_ii = m_i holds with it, and
//! ∂J/∂η_i = 2 tr(E_i)𝟙 − E_i − E_iᵀ includes the rotation of each node's own inertia,
//! [θ_i×] J_k − J_k [θ_i×].

use crate::error::ModalFileError;
use crate::node_table::{Node, NodeTable};
use nalgebra::{Matrix3, Vector3};
use nutate_core::{AppendageMode, ModalData, SpinIntegrals};

/// How [`NodeTable::modal_data`] treats the shapes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Reduction {
    /// Scale every shape by 1/√m_i so that each modal mass is 1 kg (the normalisation of
    /// `nutate-modes`); otherwise the shapes are used as given.
    pub mass_normalise: bool,
}

/// Relative tolerance of the check that a node's inertia is physical (its second moment
/// S = ½ tr J 𝟙 − J positive semi-definite): inertias printed with eight significant
/// digits are exact to about 1e-8 of their largest entry; 1e-9 more would be rounding noise.
const INERTIA_TOL: f64 = 1e-8;

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    v.cross_matrix()
}

/// S = ∫ρρᵀ dm of a node (zero for a point mass).
fn second_moment(n: &Node) -> Matrix3<f64> {
    n.rotary_inertia.map_or_else(Matrix3::zeros, |j| {
        Matrix3::identity() * (0.5 * j.trace()) - j
    })
}

impl NodeTable {
    fn problem(origin: &str, field: String, value: f64, problem: &str) -> ModalFileError {
        ModalFileError::NodeTable {
            origin: origin.into(),
            field,
            value,
            problem: problem.into(),
        }
    }

    /// Checks the table: at least one node, finite positions, masses ≥ 0 with a positive
    /// total, physical rotary inertias (symmetric, second moment ½ tr J 𝟙 − J ≽ 0, i.e.
    /// principal moments obeying the triangle inequality), frequencies finite and ≥ 0, shapes
    /// finite and of the table's length, and a positive modal mass for every mode.
    ///
    /// # Errors
    /// [`ModalFileError::NodeTable`] naming the node or mode and the value.
    pub fn validate(&self, origin: &str) -> Result<(), ModalFileError> {
        let bad = |field: String, value: f64, problem: &str| {
            Err(Self::problem(origin, field, value, problem))
        };
        if self.nodes.is_empty() {
            return bad("nodes".into(), 0.0, "the table has no node");
        }
        for n in &self.nodes {
            if let Some(x) = n.position.iter().find(|x| !x.is_finite()) {
                return bad(format!("node {}.position", n.id), *x, "must be finite");
            }
            if !(n.mass.is_finite() && n.mass >= 0.0) {
                return bad(
                    format!("node {}.mass", n.id),
                    n.mass,
                    "must be finite and >= 0",
                );
            }
            if let Some(j) = &n.rotary_inertia {
                let field = format!("node {}.rotary_inertia", n.id);
                if let Some(x) = j.iter().find(|x| !x.is_finite()) {
                    return bad(field, *x, "must be finite");
                }
                let scale = j.abs().max();
                let asym = (j - j.transpose()).abs().max();
                if asym > INERTIA_TOL * scale {
                    return bad(field, asym, "must be symmetric");
                }
                let s_min = second_moment(n).symmetric_eigen().eigenvalues.min();
                if s_min < -INERTIA_TOL * scale {
                    return bad(
                        field,
                        s_min,
                        "not a physical inertia: the principal moments violate \
                         I_i <= I_j + I_k (smallest eigenvalue of 1/2 tr(J) 1 - J shown)",
                    );
                }
            }
        }
        let total: f64 = self.nodes.iter().map(|n| n.mass).sum();
        if total <= 0.0 {
            return bad("nodes.mass".into(), total, "the total mass must be > 0");
        }
        let count = self.nodes.len();
        for m in &self.modes {
            let field = |s: &str| format!("mode {}.{s}", m.name);
            if !(m.frequency.is_finite() && m.frequency >= 0.0) {
                return bad(field("frequency"), m.frequency, "must be finite and >= 0");
            }
            if m.translation.len() != count || m.rotation.len() != count {
                return bad(
                    field("shape"),
                    m.translation.len().min(m.rotation.len()) as f64,
                    "needs one translation and one rotation per node",
                );
            }
            let all = m
                .translation
                .iter()
                .chain(&m.rotation)
                .flat_map(|v| v.iter());
            if let Some(x) = all.copied().find(|x| !x.is_finite()) {
                return bad(field("shape"), x, "must be finite");
            }
            let mi = self.modal_mass(m);
            if !(mi.is_finite() && mi > 0.0) {
                return bad(
                    field("modal_mass"),
                    mi,
                    "the shape moves no mass (all its nodes are massless or clamped)",
                );
            }
        }
        Ok(())
    }

    /// m_i = Σ m_k |φ_ik|² + θ_ikᵀ J_k θ_ik (kg per unit η²).
    fn modal_mass(&self, m: &crate::node_table::NodeMode) -> f64 {
        self.nodes
            .iter()
            .zip(m.translation.iter().zip(&m.rotation))
            .map(|(n, (phi, theta))| {
                let rot = n.rotary_inertia.map_or(0.0, |j| theta.dot(&(j * theta)));
                n.mass * phi.norm_squared() + rot
            })
            .sum()
    }

    /// Rigid mass properties about the mount: mass (kg), first moment (kg·m), inertia
    /// (kg·m²), including each node's own rotary inertia.
    #[must_use]
    pub fn rigid_properties(&self) -> (f64, Vector3<f64>, Matrix3<f64>) {
        let mut mass = 0.0;
        let mut first = Vector3::zeros();
        let mut inertia = Matrix3::zeros();
        for n in &self.nodes {
            let r = n.position;
            mass += n.mass;
            first += r * n.mass;
            inertia += (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * n.mass;
            if let Some(j) = n.rotary_inertia {
                inertia += j;
            }
        }
        (mass, first, inertia)
    }

    /// The appendage's modal data: rigid properties, every mode's modal mass, P_i, H_i and
    /// the spin integrals E_i, F_ij (formulas in the module documentation of
    /// `integrals`), optionally mass-normalised. The table is validated first; the
    /// result is not checked against the sum rules here (see [`crate::check`]).
    ///
    /// # Errors
    /// [`ModalFileError::NodeTable`] from [`NodeTable::validate`].
    pub fn modal_data(
        &self,
        origin: &str,
        reduction: Reduction,
    ) -> Result<ModalData, ModalFileError> {
        self.validate(origin)?;
        let (mass, first_moment, inertia) = self.rigid_properties();
        let scale: Vec<f64> = self
            .modes
            .iter()
            .map(|m| {
                if reduction.mass_normalise {
                    1.0 / self.modal_mass(m).sqrt()
                } else {
                    1.0
                }
            })
            .collect();
        let second: Vec<Matrix3<f64>> = self.nodes.iter().map(second_moment).collect();
        let mut modes = Vec::with_capacity(self.modes.len());
        let mut moments = Vec::with_capacity(self.modes.len());
        for (m, s) in self.modes.iter().zip(&scale) {
            let mut p = Vector3::zeros();
            let mut h = Vector3::zeros();
            let mut e = Matrix3::zeros();
            for ((n, sk), (phi, theta)) in self
                .nodes
                .iter()
                .zip(&second)
                .zip(m.translation.iter().zip(&m.rotation))
            {
                p += phi * n.mass;
                h += n.position.cross(phi) * n.mass;
                e += n.position * phi.transpose() * n.mass - sk * skew(theta);
                if let Some(j) = n.rotary_inertia {
                    h += j * theta;
                }
            }
            let modal_mass = if reduction.mass_normalise {
                1.0
            } else {
                self.modal_mass(m)
            };
            modes.push(AppendageMode {
                name: m.name.clone(),
                frequency: m.frequency,
                modal_mass,
                momentum: p * *s,
                angular_momentum: h * *s,
            });
            moments.push(e * *s);
        }
        let count = self.modes.len();
        let mut products = Vec::with_capacity(count * count);
        for (a, ma) in self.modes.iter().enumerate() {
            for (b, mb) in self.modes.iter().enumerate() {
                let mut f = Matrix3::zeros();
                for (k, (n, sk)) in self.nodes.iter().zip(&second).enumerate() {
                    f += ma.translation[k] * mb.translation[k].transpose() * n.mass
                        - skew(&ma.rotation[k]) * sk * skew(&mb.rotation[k]);
                }
                products.push(f * (scale[a] * scale[b]));
            }
        }
        Ok(ModalData {
            mass,
            first_moment,
            inertia,
            modes,
            spin_integrals: Some(SpinIntegrals {
                shape_moments: moments,
                shape_products: products,
            }),
        })
    }
}
