//! Rigid-body mass properties: parts, standard solids and the parallel-axis theorem.

use crate::error::{StabilityError, invalid};
use nalgebra::{Matrix3, Vector3};

/// A rigid part: mass \[kg\], mass-centre position \[m\] and inertia tensor about its own mass
/// centre [kg·m²], all in platform axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Part {
    /// Mass \[kg\].
    pub mass: f64,
    /// Mass centre \[m\].
    pub position: Vector3<f64>,
    /// Inertia tensor about the part's mass centre [kg·m²].
    pub inertia: Matrix3<f64>,
}

impl Part {
    /// A point mass.
    #[must_use]
    pub fn point(mass: f64, position: Vector3<f64>) -> Self {
        Self {
            mass,
            position,
            inertia: Matrix3::zeros(),
        }
    }

    /// The inertia tensor about `point` (parallel-axis theorem): J + m(|d|²𝟙 − d dᵀ).
    #[must_use]
    pub fn inertia_about(&self, point: &Vector3<f64>) -> Matrix3<f64> {
        self.inertia + parallel_axis(self.mass, &(self.position - point))
    }
}

/// The parallel-axis term m(|d|²𝟙 − d dᵀ) [kg·m²] for an offset `d` \[m\].
#[must_use]
pub fn parallel_axis(mass: f64, d: &Vector3<f64>) -> Matrix3<f64> {
    mass * (Matrix3::identity() * d.norm_squared() - d * d.transpose())
}

/// Total mass \[kg\] and mass centre \[m\] of a set of parts.
#[must_use]
pub fn mass_centre(parts: &[Part]) -> (f64, Vector3<f64>) {
    let m: f64 = parts.iter().map(|p| p.mass).sum();
    let first: Vector3<f64> = parts.iter().map(|p| p.mass * p.position).sum();
    if m > 0.0 {
        (m, first / m)
    } else {
        (0.0, Vector3::zeros())
    }
}

/// Inertia of a set of parts about `point` [kg·m²].
#[must_use]
pub fn inertia_about(parts: &[Part], point: &Vector3<f64>) -> Matrix3<f64> {
    parts.iter().map(|p| p.inertia_about(point)).sum()
}

/// Homogeneous solid cylinder about its mass centre, axis along a3: (I_t, I_t, I_a) with
/// I_a = m a²/2, I_t = m(3a² + h²)/12 [kg·m²].
#[must_use]
pub fn cylinder(mass: f64, radius: f64, height: f64) -> (f64, f64) {
    let axial = 0.5 * mass * radius * radius;
    let transverse = mass * (3.0 * radius * radius + height * height) / 12.0;
    (transverse, axial)
}

/// Thin uniform rod of length `l` \[m\] along axis `axis` (0, 1 or 2), about its centre.
#[must_use]
pub fn rod(mass: f64, l: f64, axis: usize) -> Matrix3<f64> {
    let i = mass * l * l / 12.0;
    let mut j = Matrix3::identity() * i;
    j[(axis, axis)] = 0.0;
    j
}

/// Thin uniform rectangular plate with sides `l` along a1 and `b` along a3 (normal a2), about
/// its centre: diag(m b²/12, m(l² + b²)/12, m l²/12).
#[must_use]
pub fn plate_13(mass: f64, l: f64, b: f64) -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(
        mass * b * b / 12.0,
        mass * (l * l + b * b) / 12.0,
        mass * l * l / 12.0,
    ))
}

/// Rotation matrix (vector rotation) by `angle` \[rad\] about a1.
#[must_use]
pub fn rot1(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// The problem with a tensor that is not symmetric positive definite with the triangle
/// inequalities of a physical body, if any.
#[must_use]
pub fn check_inertia_tensor(field: &str, j: &[[f64; 3]; 3]) -> Option<StabilityError> {
    let m = Matrix3::from_fn(|r, c| j[r][c]);
    let asym = (m - m.transpose()).abs().max();
    let scale = m.abs().max().max(f64::MIN_POSITIVE);
    if asym.is_nan() || asym > 1e-12 * scale {
        return Some(invalid(field, asym, "inertia tensor must be symmetric"));
    }
    let eig = m.symmetric_eigen().eigenvalues;
    let (a, b, c) = (eig[0], eig[1], eig[2]);
    let min = a.min(b).min(c);
    if min.is_nan() || min <= 0.0 {
        return Some(invalid(field, min, "principal inertias must be > 0"));
    }
    // A real mass distribution satisfies I_i ≤ I_j + I_k for its principal moments.
    let tol = 1e-12 * (a + b + c);
    if a > b + c + tol || b > a + c + tol || c > a + b + tol {
        return Some(invalid(
            field,
            a.max(b).max(c),
            "principal inertias violate the triangle inequality I_i <= I_j + I_k",
        ));
    }
    None
}
