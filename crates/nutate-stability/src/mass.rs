//! Rigid-body mass properties: parts, standard solids and the parallel-axis theorem.
//!
//! The mechanics (parallel-axis shift, composite mass centre and inertia, the solid cylinder)
//! is [`nutate_kinematics`]'s [`MassProperties`] and [`InertiaTensor`]; this module keeps the
//! crate's [`Part`] (which, unlike [`MassProperties`], may be massless, as an empty array
//! blanket or boom is) and thin wrappers over them.

use crate::error::{StabilityError, invalid};
use nalgebra::{Matrix3, Vector3};
use nutate_kinematics::{InertiaTensor, MassProperties};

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

    /// The part as validated [`MassProperties`].
    ///
    /// # Errors
    /// As [`MassProperties::new`] and [`InertiaTensor::new`] (a massless part is refused).
    pub fn mass_properties(&self) -> nutate_kinematics::Result<MassProperties> {
        MassProperties::new(self.mass, self.position, InertiaTensor::new(self.inertia)?)
    }
}

/// The parallel-axis term m(|d|²𝟙 − d dᵀ) [kg·m²] for an offset `d` \[m\]
/// ([`InertiaTensor::point_mass_term`]).
#[must_use]
pub fn parallel_axis(mass: f64, d: &Vector3<f64>) -> Matrix3<f64> {
    InertiaTensor::point_mass_term(mass, d)
}

/// The composite ([`MassProperties::composite`]) of the massive parts, and the summed inertia
/// of the massless ones (which no shift changes); `Ok(None)` composite if every part is
/// massless.
fn composite(parts: &[Part]) -> nutate_kinematics::Result<(Option<MassProperties>, Matrix3<f64>)> {
    let massless = parts
        .iter()
        .filter(|p| p.mass == 0.0)
        .map(|p| p.inertia)
        .sum();
    let massive = parts
        .iter()
        .filter(|p| p.mass != 0.0)
        .map(Part::mass_properties)
        .collect::<nutate_kinematics::Result<Vec<_>>>()?;
    if massive.is_empty() {
        return Ok((None, massless));
    }
    Ok((Some(MassProperties::composite(&massive)?), massless))
}

/// Total mass \[kg\] and mass centre \[m\] of a set of parts: zero and the origin if they are
/// all massless, NaN for parts that are not valid mass properties.
#[must_use]
pub fn mass_centre(parts: &[Part]) -> (f64, Vector3<f64>) {
    match composite(parts) {
        Ok((Some(c), _)) => (c.mass, c.centre),
        Ok((None, _)) => (0.0, Vector3::zeros()),
        Err(_) => (f64::NAN, Vector3::repeat(f64::NAN)),
    }
}

/// Inertia of a set of parts about `point` [kg·m²] (NaN for parts that are not valid mass
/// properties or a non-finite point).
#[must_use]
pub fn inertia_about(parts: &[Part], point: &Vector3<f64>) -> Matrix3<f64> {
    let nan = || Matrix3::repeat(f64::NAN);
    match composite(parts) {
        Ok((Some(c), massless)) => c
            .inertia_about(point)
            .map_or_else(|_| nan(), |j| j.matrix() + massless),
        Ok((None, massless)) => massless,
        Err(_) => nan(),
    }
}

/// Homogeneous solid cylinder about its mass centre, axis along a3: (I_t, I_t, I_a) with
/// I_a = m a²/2, I_t = m(3a² + h²)/12 [kg·m²] ([`MassProperties::solid_cylinder`]; NaN for a
/// mass ≤ 0 or a negative or non-finite dimension).
#[must_use]
pub fn cylinder(mass: f64, radius: f64, height: f64) -> (f64, f64) {
    MassProperties::solid_cylinder(mass, radius, height).map_or((f64::NAN, f64::NAN), |c| {
        let j = c.inertia.matrix();
        (j[(0, 0)], j[(2, 2)])
    })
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
