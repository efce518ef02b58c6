//! A fuel slug given by its tank: spherical cavity radius, fill fraction, propellant density
//! and kinematic viscosity, from which the slug parameters of the paper's fuel model
//! (Cherchas & Hughes 1973, Eqs. 10–12; `nutate_damping::fuel`) are derived.
//!
//! # The model and its sources
//! - **Free surface.** In a tank spinning with its rotor, with the centrifugal acceleration
//!   Ω²R_f dominating every other acceleration (weightlessness), the liquid in rigid rotation
//!   has its free surface on a surface of constant centrifugal potential: a cylinder coaxial
//!   with the spin axis. The liquid is the sphere less that cylinder (a "napkin ring"), of
//!   volume (4/3)π R_f³ (1 − c²)^{3/2} for a core of radius c R_f, so a fill fraction f gives
//!   **c = (1 − f^{2/3})^{1/2}** exactly.
//! - **Slug.** The liquid moves relative to the cavity as one rigid body through small tilt
//!   angles (the paper's model): mass m_f = ρ_f f (4/3)π R_f³ and the napkin ring's exact
//!   inertia about the cavity centre, I_fa = m_f (2R_f² + 3c²R_f²)/5 about the spin axis and
//!   I_ft = m_f (2R_f²/5 + c²R_f²/10) transversely (`nutate_damping::FuelBody::napkin_ring`).
//! - **Dissipation.** The relative motion is resisted only by the viscous boundary layer on the
//!   wetted sphere: an oscillating (Stokes) layer of thickness δ = (2ν/Ω_n)^{1/2} at the
//!   frequency Ω_n of the motion relative to the cavity (the nutation seen in the rotor's
//!   axes), whose wall shear per unit slip speed is c_f = ρ_f (ν Ω_n/2)^{1/2} = μ/δ (Stokes'
//!   second problem: L. D. Landau & E. M. Lifshitz, *Fluid Mechanics*, 2nd ed., §24; H.
//!   Schlichting & K. Gersten, *Boundary-Layer Theory*). Integrated over the wetted zone
//!   (I_s1, I_s3 of the paper, after Eq. 10) it gives D_f = κ_f I_s1 c_f and D_f3 =
//!   κ_f I_s3 c_f, κ_f the calibration factor (1: the pure model).
//!
//! # Assumptions and validity
//! Weightless spinning tank (a coaxial cylindrical free surface: the tank's centre must be on
//! its rotor's spin axis); a thin boundary layer, δ ≤ [`MAX_LAYER_FRACTION`] of the liquid's
//! depth R_f(1 − c) at the equator (checked when the vehicle is built, since Ω_n depends on
//! the whole vehicle); small tilts at one frequency. Not modelled: slosh and the inertial
//! waves of a spinning liquid, which resonate near particular nutation-to-spin ratios and can
//! dissipate far more than the boundary layer (K. Stewartson, "On the stability of a spinning
//! top containing liquid", J. Fluid Mech. 5 (1959); H. P. Greenspan, *The Theory of Rotating
//! Fluids*, 1968); baffles, diaphragms and roughness (κ_f is where a calibration enters, as the
//! paper's satellite uses κ_f = 10).
//!
//! Closed-form limits (tests): a full tank (f = 1) is the rigid sphere, m = ρ(4/3)πR³,
//! I = (2/5) m R² about every axis; ν = 0 dissipates nothing.

use crate::error::{SpacecraftError, invalid};
use nutate_damping::FuelBody;
use nutate_damping::fuel::{stokes_skin_friction, wetted_moments};
use serde::{Deserialize, Serialize};

/// Largest Stokes-layer thickness accepted, as a fraction of the liquid's depth R_f(1 − c)
/// at the equator: the boundary-layer model needs a layer thin against the liquid.
pub const MAX_LAYER_FRACTION: f64 = 0.1;

/// A spherical propellant tank in a rotor (the alternative to giving a slug's parameters).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuelTank {
    /// Radius R_f of the spherical cavity (m, > 0).
    pub radius: f64,
    /// Fill fraction f = liquid volume / cavity volume (dimensionless, in (0, 1]).
    pub fill_fraction: f64,
    /// Propellant density ρ_f (kg/m³, > 0).
    pub density: f64,
    /// Propellant kinematic viscosity ν = μ/ρ_f (m²/s, ≥ 0; the hydrazine of the paper's
    /// satellite, μ = 9.7e-4 Pa·s and ρ_f = 1010 kg/m³, has ν = 9.6e-7).
    pub kinematic_viscosity: f64,
    /// Calibration factor κ_f ≥ 0 multiplying the boundary-layer damping (dimensionless;
    /// default 1, the pure Stokes-layer model).
    #[serde(default = "one")]
    pub calibration_factor: f64,
}

fn one() -> f64 {
    1.0
}

/// The problem of `x` at `field` if it is not finite and within `ok`.
fn check(field: &str, x: f64, ok: bool, constraint: &str) -> Option<SpacecraftError> {
    (!(x.is_finite() && ok)).then(|| invalid(field, x, constraint))
}

impl FuelTank {
    /// Every problem of the tank (`field` is its dotted path), each naming the field and the
    /// value.
    pub(crate) fn validate(&self, field: &str) -> Vec<SpacecraftError> {
        let f = |s: &str| format!("{field}.{s}");
        let mut out: Vec<SpacecraftError> = [
            check(
                &f("radius"),
                self.radius,
                self.radius > 0.0,
                "must be finite and > 0 (m)",
            ),
            check(
                &f("fill_fraction"),
                self.fill_fraction,
                self.fill_fraction > 0.0 && self.fill_fraction <= 1.0,
                "must be in (0, 1] (liquid volume / cavity volume)",
            ),
            check(
                &f("density"),
                self.density,
                self.density > 0.0,
                "must be finite and > 0 (kg/m^3)",
            ),
            check(
                &f("kinematic_viscosity"),
                self.kinematic_viscosity,
                self.kinematic_viscosity >= 0.0,
                "must be finite and >= 0 (m^2/s)",
            ),
            check(
                &f("calibration_factor"),
                self.calibration_factor,
                self.calibration_factor >= 0.0,
                "must be finite and >= 0",
            ),
        ]
        .into_iter()
        .flatten()
        .collect();
        if out.is_empty() && self.hollow_ratio() >= 1.0 {
            out.push(invalid(
                &f("fill_fraction"),
                self.fill_fraction,
                "is too small: the vapour core fills the tank to rounding",
            ));
        }
        out
    }

    /// The radius ratio c = r_f/R_f of the cylindrical vapour core, (1 − f^{2/3})^{1/2}
    /// (dimensionless; 0 for a full tank).
    #[must_use]
    pub fn hollow_ratio(&self) -> f64 {
        (1.0 - self.fill_fraction.powf(2.0 / 3.0)).max(0.0).sqrt()
    }

    /// The rigid slug at cavity centre `position` (m, rotor axes): mass (kg) and the napkin
    /// ring's inertia about the cavity centre (kg·m²).
    #[must_use]
    pub fn body(&self, position: [f64; 3]) -> FuelBody {
        FuelBody::napkin_ring(self.radius, self.hollow_ratio(), self.density, position)
    }

    /// The Stokes-layer thickness δ = (2ν/Ω_n)^{1/2} (m) at the relative frequency Ω_n
    /// (rad/s); 0 for ν = 0, +∞ for Ω_n = 0 < ν.
    #[must_use]
    pub fn stokes_layer(&self, relative_frequency: f64) -> f64 {
        if self.kinematic_viscosity == 0.0 {
            0.0
        } else {
            (2.0 * self.kinematic_viscosity / relative_frequency.abs()).sqrt()
        }
    }

    /// The boundary-layer damping (D_f, D_f3) (N·m·s) of the slug for its motion relative to
    /// the cavity at Ω_n (rad/s): κ_f (I_s1, I_s3) c_f with c_f = ρ_f (ν Ω_n/2)^{1/2}.
    /// `field` names the tank in errors.
    ///
    /// # Errors
    /// [`SpacecraftError::InvalidParameter`] naming `field.kinematic_viscosity` when the
    /// Stokes layer is not thin ([`MAX_LAYER_FRACTION`] of the liquid's depth); the tank's
    /// own problems.
    pub fn damping(
        &self,
        relative_frequency: f64,
        field: &str,
    ) -> Result<(f64, f64), SpacecraftError> {
        if let Some(e) = self.validate(field).into_iter().next() {
            return Err(e);
        }
        let c = self.hollow_ratio();
        let depth = self.radius * (1.0 - c);
        let delta = self.stokes_layer(relative_frequency);
        if delta.is_nan() || delta > MAX_LAYER_FRACTION * depth {
            return Err(invalid(
                &format!("{field}.kinematic_viscosity"),
                self.kinematic_viscosity,
                &format!(
                    "the Stokes layer (2ν/Ω_n)^½ = {delta:.3e} m at Ω_n = {:.4e} rad/s (the \
                     nutation seen by the rotor) is not thin: the boundary-layer model needs \
                     it ≤ {MAX_LAYER_FRACTION} of the liquid's depth R_f(1 − c) = {depth:.3e} m",
                    relative_frequency.abs()
                ),
            ));
        }
        let (i_s1, i_s3) = wetted_moments(self.radius, c)?;
        let mu = self.density * self.kinematic_viscosity;
        let c_f =
            self.calibration_factor * stokes_skin_friction(relative_frequency, self.density, mu);
        Ok((i_s1 * c_f, i_s3 * c_f))
    }
}
