//! Rigid bodies and particles attached to frames.

use super::check_nonneg;
use crate::component::{Component, Context, Contribution, LinearCoefficients, Part};
use crate::error::LagrangeError;
use crate::frame_state::FrameId;
use crate::frames::Offset;
use crate::jet::Jet;
use crate::key::CacheKey;
use crate::series::Series;
use nalgebra::{Matrix3, Vector3};

/// Relative tolerance on the symmetry and triangle inequalities of an inertia tensor: inertias
/// entered with ~12 significant digits pass, genuinely invalid tensors fail.
const INERTIA_TOLERANCE: f64 = 1e-10;

/// Checks an inertia tensor (kg m²): finite, symmetric, principal moments > 0 and satisfying
/// the triangle inequalities I_a + I_b ≥ I_c.
///
/// # Errors
/// [`LagrangeError::DegenerateInertia`] naming the problem and the numbers.
pub fn validate_inertia(component: &str, inertia: &Matrix3<f64>) -> Result<(), LagrangeError> {
    let fail = |reason: String| {
        Err(LagrangeError::DegenerateInertia {
            component: component.into(),
            reason,
        })
    };
    if !inertia.iter().all(|v| v.is_finite()) {
        return fail(format!("non-finite entries {inertia:?}"));
    }
    let scale = inertia.amax();
    let asym = (inertia - inertia.transpose()).amax();
    if asym > INERTIA_TOLERANCE * scale {
        return fail(format!("not symmetric (max |I − Iᵀ| = {asym:e} kg m²)"));
    }
    let p = inertia.symmetric_eigen().eigenvalues;
    let (a, b, c) = (p[0], p[1], p[2]);
    if p.min() <= INERTIA_TOLERANCE * scale {
        return fail(format!(
            "principal moments {a:e}, {b:e}, {c:e} kg m² must all be > 0"
        ));
    }
    let tol = INERTIA_TOLERANCE * scale;
    if a + b < c - tol || b + c < a - tol || a + c < b - tol {
        return fail(format!(
            "principal moments {a:e}, {b:e}, {c:e} kg m² violate the triangle inequality"
        ));
    }
    Ok(())
}

/// Squared norm of a series vector.
pub(crate) fn norm2(v: &Vector3<Series>) -> Series {
    let mut s = Series::constant(0.0);
    for x in v.iter() {
        s.add_product(x, x, 1.0);
    }
    s
}

/// Velocity part of a jet vector.
pub(crate) fn rates(v: &Vector3<Jet>) -> Vector3<Series> {
    v.map(|j| j.rate)
}

/// `½ ωᵀ I ω` for a constant inertia tensor (kg m², same axes as ω).
pub(crate) fn rotational_energy(inertia: &Matrix3<f64>, omega: &Vector3<Series>) -> Series {
    let mut t = Series::constant(0.0);
    for i in 0..3 {
        for j in i..3 {
            let k = inertia[(i, j)] * if i == j { 0.5 } else { 1.0 };
            if k != 0.0 {
                t.add_product(&omega[i], &omega[j], k);
            }
        }
    }
    t
}

/// A rigid body fixed in a frame: mass m (kg), mass centre `centre` (frame axes, m) and
/// inertia about the mass centre (frame axes, kg m²). T = ½ m |v_c|² + ½ ωᵀ I_c ω (the first
/// two sums of Eq. 7).
#[derive(Debug, Clone, PartialEq)]
pub struct RigidBody {
    name: String,
    frame: FrameId,
    mass: f64,
    centre: Vector3<f64>,
    inertia: Matrix3<f64>,
}

impl RigidBody {
    /// A rigid body in `frame`.
    ///
    /// # Errors
    /// [`LagrangeError::InvalidParameter`] for a non-positive mass or non-finite centre,
    /// [`LagrangeError::DegenerateInertia`] for an invalid inertia tensor.
    pub fn new(
        name: &str,
        frame: FrameId,
        mass: f64,
        centre: Vector3<f64>,
        inertia: Matrix3<f64>,
    ) -> Result<Self, LagrangeError> {
        check_nonneg(name, "mass", mass, true)?;
        for c in centre.iter() {
            check_nonneg(name, "|mass-centre offset|", c.abs(), false)?;
        }
        validate_inertia(name, &inertia)?;
        Ok(Self {
            name: name.into(),
            frame,
            mass,
            centre,
            inertia,
        })
    }

    /// Mass (kg).
    #[must_use]
    pub const fn mass(&self) -> f64 {
        self.mass
    }

    /// Inertia about the mass centre, frame axes (kg m²).
    #[must_use]
    pub const fn inertia(&self) -> &Matrix3<f64> {
        &self.inertia
    }
}

impl Component for RigidBody {
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            name,
            frame,
            mass,
            centre,
            inertia,
        } = self;
        Some(
            CacheKey::new("RigidBody")
                .with(name)
                .with(frame)
                .with(mass)
                .with(centre)
                .with(inertia),
        )
    }

    fn name(&self) -> &str {
        &self.name
    }
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let f = ctx.frame(self.frame)?;
        let c = f.fixed_point(&self.centre);
        let mut t = norm2(&rates(&c)).scale(0.5 * self.mass);
        t += rotational_energy(&self.inertia, &f.angular_velocity);
        out.add_kinetic(t);
        out.add_mass(self.mass, &c);
        Ok(())
    }

    /// The non-zero entries I_ij (i ≤ j, kg m²) of the inertia tensor, row by row: the
    /// rotational energy ½ ωᵀ I ω is linear in them. The structure holds which entries are
    /// non-zero, so that a tensor with a new non-zero entry is another structure.
    fn linear_coefficients(&self) -> Option<LinearCoefficients> {
        let Self {
            name,
            frame,
            mass,
            centre,
            inertia,
        } = self;
        let entries = inertia_entries(inertia);
        let mut structure = CacheKey::new("RigidBody, linear in its inertia")
            .with(name)
            .with(frame)
            .with(mass)
            .with(centre);
        for &(i, j) in &entries {
            structure.push(&(3 * i + j));
        }
        Some(LinearCoefficients {
            structure,
            values: entries.iter().map(|&(i, j)| inertia[(i, j)]).collect(),
        })
    }

    /// Fixed: the translational energy ½ m |v_c|² and the mass; unit k: ω_i ω_j (or ½ ω_i²)
    /// of the k-th non-zero entry.
    fn contribute_part(
        &self,
        part: Part,
        ctx: &Context<'_>,
        out: &mut Contribution,
    ) -> Result<(), LagrangeError> {
        let f = ctx.frame(self.frame)?;
        match part {
            Part::Fixed => {
                let c = f.fixed_point(&self.centre);
                out.add_kinetic(norm2(&rates(&c)).scale(0.5 * self.mass));
                out.add_mass(self.mass, &c);
            }
            Part::Unit(k) => {
                let &(i, j) = inertia_entries(&self.inertia).get(k).ok_or_else(|| {
                    LagrangeError::Unsupported {
                        component: self.name.clone(),
                        reason: format!("no inertia coefficient {k}"),
                    }
                })?;
                let w = &f.angular_velocity;
                let mut t = Series::constant(0.0);
                t.add_product(&w[i], &w[j], if i == j { 0.5 } else { 1.0 });
                out.add_kinetic(t);
            }
        }
        Ok(())
    }
}

/// The positions (i, j), i ≤ j, of the non-zero entries of an inertia tensor, row by row
/// (the terms [`rotational_energy`] sums).
fn inertia_entries(inertia: &Matrix3<f64>) -> Vec<(usize, usize)> {
    (0..3)
        .flat_map(|i| (i..3).map(move |j| (i, j)))
        .filter(|&(i, j)| inertia[(i, j)] != 0.0)
        .collect()
}

/// A point mass (kg) at `position` relative to a frame's origin (frame axes; may move along
/// coordinates). T = ½ m |v|².
#[derive(Debug, Clone, PartialEq)]
pub struct Particle {
    name: String,
    frame: FrameId,
    mass: f64,
    position: Offset,
}

impl Particle {
    /// A particle of mass `mass` (> 0) in `frame`.
    ///
    /// # Errors
    /// [`LagrangeError::InvalidParameter`] for a non-positive mass or non-finite position.
    pub fn new(
        name: &str,
        frame: FrameId,
        mass: f64,
        position: Offset,
    ) -> Result<Self, LagrangeError> {
        check_nonneg(name, "mass", mass, true)?;
        let dirs = position.along.iter().flat_map(|(_, d)| d.iter());
        for c in position.fixed.iter().chain(dirs) {
            check_nonneg(name, "|position component|", c.abs(), false)?;
        }
        Ok(Self {
            name: name.into(),
            frame,
            mass,
            position,
        })
    }
}

impl Component for Particle {
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            name,
            frame,
            mass,
            position,
        } = self;
        Some(
            CacheKey::new("Particle")
                .with(name)
                .with(frame)
                .with(mass)
                .with(position),
        )
    }

    fn name(&self) -> &str {
        &self.name
    }
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let f = ctx.frame(self.frame)?;
        let p = f.point(&self.position.jet(ctx)?);
        out.add_kinetic(norm2(&rates(&p)).scale(0.5 * self.mass));
        out.add_mass(self.mass, &p);
        Ok(())
    }
}
