//! An elastic appendage in hybrid coordinates (Likins): a body attached to a frame, deforming
//! in fixed-base modes with modal coordinates ηᵢ.

use super::bodies::rotational_energy;
use super::check_nonneg;
use crate::component::{Component, Context, Contribution};
use crate::coords::CoordId;
use crate::error::LagrangeError;
use crate::frame_state::FrameId;
use crate::jet::Jet;
use crate::key::CacheKey;
use crate::series::Series;
use crate::system::System;
use nalgebra::{Matrix3, Vector3};

pub use nutate_core::{AppendageMode, ModalData};

/// Checks appendage data for the energy builder: the shared checks of
/// [`ModalData::validate`] (finite values, physical inertia, unique names), with the builder's
/// own error variants for what its tests and callers match on.
///
/// # Errors
/// [`LagrangeError::NonPositiveModalMass`] for a modal mass ≤ 0;
/// [`LagrangeError::InvalidParameter`] for a non-positive mass or a negative frequency;
/// [`LagrangeError::Core`] for the other problems.
pub fn validate_modal_data(name: &str, data: &ModalData) -> Result<(), LagrangeError> {
    check_nonneg(name, "mass", data.mass, true)?;
    for (i, m) in data.modes.iter().enumerate() {
        if !(m.modal_mass.is_finite() && m.modal_mass > 0.0) {
            return Err(LagrangeError::NonPositiveModalMass {
                component: name.into(),
                mode: i,
                modal_mass: m.modal_mass,
            });
        }
        check_nonneg(name, "modal frequency", m.frequency, false)?;
    }
    // The inertia about the mount may have a zero moment (a boom's about its own axis): the
    // shared check (symmetric, moments ≥ 0, triangle inequality) is the right one here, not a
    // rigid body's positive definiteness.
    data.validate(name)?;
    Ok(())
}

/// An elastic appendage (e.g. a solar-array wing) in hybrid coordinates. With u = C ȯ the
/// frame-origin velocity and ω the frame's angular velocity (both frame axes),
///
/// ```text
/// T = ½ m|u|² + u·(ω × S) + u·Σ(Pᵢ η̇ᵢ + ω × Pᵢ ηᵢ) + ½ ωᵀJω + ω·Σ Hᵢ η̇ᵢ + ½ Σ mᵢ η̇ᵢ²,
/// U = ½ Σ kᵢ ηᵢ²
/// ```
///
/// — the appendage terms of Eq. 7 (the −(1/m)(Σ m ρ̇)·∫ḋ dm and −(1/2m)|∫ḋ dm|² terms follow
/// from [`System::about_mass_centre`]). The terms ∫(ω×r)·(ω×d), ∫|ω×d|² and ∫(ω×d)·ḋ are of
/// third order when the frame's nominal angular velocity is zero (a despun array, as in the
/// paper); on a spinning frame they are added from the data's
/// [`SpinIntegrals`](nutate_core::SpinIntegrals), which are then required. The geometric
/// stiffening by a centrifugal preload is not part of modal data and is not modelled: mount a
/// spinning appendage where the nominal centrifugal load on its modes vanishes (a boom along
/// the spin axis), otherwise the nominal motion is reported as no solution.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalAppendage {
    name: String,
    frame: FrameId,
    data: ModalData,
    coordinates: Vec<CoordId>,
}

impl ModalAppendage {
    /// Validates the data and declares one coordinate `<name>.<mode name>` per mode in group
    /// `group`.
    ///
    /// # Errors
    /// As [`validate_modal_data`]; [`LagrangeError::DuplicateName`] for a repeated name.
    pub fn new(
        system: &mut System,
        name: &str,
        group: &str,
        frame: FrameId,
        data: ModalData,
    ) -> Result<Self, LagrangeError> {
        validate_modal_data(name, &data)?;
        let coordinates = data
            .modes
            .iter()
            .map(|m| system.add_coordinate(&format!("{name}.{}", m.name), group))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            name: name.into(),
            frame,
            data,
            coordinates,
        })
    }

    /// The modal coordinates, in mode order.
    #[must_use]
    pub fn coordinates(&self) -> &[CoordId] {
        &self.coordinates
    }
}

fn dot(a: &Vector3<Series>, b: &Vector3<Series>) -> Series {
    let mut s = Series::constant(0.0);
    for k in 0..3 {
        s.add_product(&a[k], &b[k], 1.0);
    }
    s
}

/// ωᵀ A ω for a constant matrix A.
fn quadratic(a: &Matrix3<f64>, omega: &Vector3<Series>) -> Series {
    let mut s = Series::constant(0.0);
    for r in 0..3 {
        for c in 0..3 {
            if a[(r, c)] != 0.0 {
                s.add_product(&omega[r], &omega[c], a[(r, c)]);
            }
        }
    }
    s
}

/// tr(A) 𝟙 − A: with A = ∫ r dᵀ dm, ωᵀ(tr(A) 𝟙 − A)ω = ∫ (ω×r)·(ω×d) dm.
fn centrifugal(a: &Matrix3<f64>) -> Matrix3<f64> {
    Matrix3::identity() * a.trace() - a
}

/// The axial vector of ∫ φ_i × φ_j dm from F_ij = ∫ φ_i φ_jᵀ dm.
fn coriolis(f: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        f[(1, 2)] - f[(2, 1)],
        f[(2, 0)] - f[(0, 2)],
        f[(0, 1)] - f[(1, 0)],
    )
}

impl ModalAppendage {
    /// The kinetic-energy terms of the deformation on a spinning frame (ω frame axes):
    ///
    /// ```text
    /// ∫(ω×r)·(ω×d) dm + ½∫|ω×d|² dm + ∫(ω×d)·ḋ dm
    ///   = Σ_i η_i ωᵀ(tr E_i 𝟙 − E_i)ω + ½ Σ_ij η_i η_j ωᵀ(tr F_ij 𝟙 − F_ij)ω
    ///   + Σ_ij η_i η̇_j ω·∫φ_i×φ_j dm.
    /// ```
    ///
    /// The first is the centrifugal load on the undeformed shape (a nominal force unless the
    /// mount is balanced, e.g. a boom along the spin axis), the second the centrifugal
    /// softening, the third the Coriolis coupling. The geometric stiffening by a centrifugal
    /// preload is not in modal data and is therefore not modelled.
    fn spin_terms(
        &self,
        ctx: &Context<'_>,
        omega: &Vector3<Series>,
    ) -> Result<Series, LagrangeError> {
        let si = self
            .data
            .spin_integrals
            .as_ref()
            .ok_or_else(|| LagrangeError::Unsupported {
                component: self.name.clone(),
                reason: "spin integrals missing".into(),
            })?;
        let mut eta = Vec::with_capacity(self.coordinates.len());
        for id in &self.coordinates {
            let j = ctx.coordinate(*id)?;
            eta.push((j.value.perturbation(), j.rate));
        }
        let mut t = Series::constant(0.0);
        for (i, (ei, _)) in eta.iter().enumerate() {
            let load = quadratic(&centrifugal(&si.shape_moments[i]), omega);
            t.add_product(ei, &load, 1.0);
            for (j, (ej, rj)) in eta.iter().enumerate() {
                let f = si.product(i, j);
                let soft = quadratic(&centrifugal(f), omega);
                t.add_product(&(ei * ej), &soft, 0.5);
                let g = coriolis(f);
                let w = &(&omega[0] * g.x + &omega[1] * g.y) + &(&omega[2] * g.z);
                t.add_product(&(ei * rj), &w, 1.0);
            }
        }
        Ok(t)
    }
}

impl Component for ModalAppendage {
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            name,
            frame,
            data,
            coordinates,
        } = self;
        Some(
            CacheKey::new("ModalAppendage")
                .with(name)
                .with(frame)
                .with(data)
                .with(coordinates),
        )
    }

    fn name(&self) -> &str {
        &self.name
    }
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let f = ctx.frame(self.frame)?;
        let omega = &f.angular_velocity;
        let spin = omega.map(|w| w.constant_term()).amax();
        if spin != 0.0 && self.data.spin_integrals.is_none() {
            return Err(LagrangeError::Unsupported {
                component: self.name.clone(),
                reason: format!(
                    "the attachment frame spins at {spin:e} rad/s nominally; the modal data need \
                     their spin integrals (shape moments E_i and products F_ij) there"
                ),
            });
        }
        let u: Vector3<Series> = &f.dcm * &f.origin.map(|j| j.rate);
        // Deformation first moment Σ Pᵢ ηᵢ and its rate (frame axes).
        let mut p_eta: Vector3<Series> = Vector3::zeros();
        let mut p_etadot: Vector3<Series> = Vector3::zeros();
        let mut t = Series::constant(0.0);
        let mut u_pot = Series::constant(0.0);
        for (mode, id) in self.data.modes.iter().zip(&self.coordinates) {
            let eta = ctx.coordinate(*id)?;
            let deta = eta.value.perturbation();
            let p = mode.momentum;
            for k in 0..3 {
                p_eta[k].add_scaled(&deta, p[k]);
                p_etadot[k].add_scaled(&eta.rate, p[k]);
            }
            let h = mode.angular_momentum;
            for k in 0..3 {
                t.add_scaled(&(&omega[k] * &eta.rate), h[k]);
            }
            t.add_scaled(&(&eta.rate * &eta.rate), 0.5 * mode.modal_mass);
            u_pot.add_scaled(&(&deta * &deta), 0.5 * mode.modal_stiffness());
        }
        if spin != 0.0 {
            // On a despun frame these terms are of third order and vanish.
            t += self.spin_terms(ctx, omega)?;
        }
        let s = self.data.first_moment.map(Series::constant);
        let j = self.data.inertia;
        t.add_scaled(&dot(&u, &u), 0.5 * self.data.mass);
        t += dot(&u, &omega.cross(&s));
        t += dot(&u, &(&p_etadot + omega.cross(&p_eta)));
        t += rotational_energy(&j, omega);
        out.add_kinetic(t);
        out.add_potential(u_pot);
        // Mass moment m·o + Cᵀ(S + Σ Pᵢ ηᵢ): a point at (S + Pη)/m moving with η̇.
        let inv_m = 1.0 / self.data.mass;
        let r: Vector3<Jet> = Vector3::from_fn(|k, _| {
            Jet::new((&s[k] + &p_eta[k]).scale(inv_m), p_etadot[k].scale(inv_m))
        });
        out.add_mass(self.data.mass, &f.point(&r));
        Ok(())
    }
}
