//! A documented built-in model: a rigid dual-spin satellite (despun platform, spinning rotor,
//! rotor fuel body with the Eq. 11/12 treatment, platform pendulum damper), with SI numbers
//! close to the TACSAT-I-class set of the project notes (§2). Used by `nutate linearize` until
//! the satellite configuration of `nutate-stability` is available, by the benchmark, and as a
//! worked example of assembling a model.

use crate::component::{Component, Context, Contribution, debug_key};
use crate::components::{CoordinateDamper, CoordinateSpring, Particle, RigidBody, despun_to_rotor};
use crate::coords::CoordId;
use crate::error::LagrangeError;
use crate::frames::{Angle, FrameDef, Offset};
use crate::jet::Jet;
use crate::key::CacheKey;
use crate::system::System;
use nalgebra::{Matrix3, Vector3};
use nutate_kinematics::{Axis, EulerSequence};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Parameters of the built-in dual-spin example (SI). The platform frame's origin is the rotor
/// mass centre on the spin axis (axis 3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DualSpinExample {
    /// Rotor spin rate relative to the platform ω_s (rad/s).
    pub spin_rate: f64,
    /// Rotor mass (kg).
    pub rotor_mass: f64,
    /// Rotor transverse and axial inertia about its mass centre (kg m²).
    pub rotor_inertia: [f64; 2],
    /// Platform mass (kg).
    pub platform_mass: f64,
    /// Platform mass centre (platform axes, m).
    pub platform_centre: [f64; 3],
    /// Platform principal inertias about its mass centre (kg m²).
    pub platform_inertia: [f64; 3],
    /// Fuel body mass (kg), centred on the rotor mass centre.
    pub fuel_mass: f64,
    /// Fuel body transverse and axial inertia (kg m²).
    pub fuel_inertia: [f64; 2],
    /// Fuel boundary-layer damping D_f = I_s1 c_f (N m s), Eq. 12.
    pub fuel_damping: f64,
    /// Damper mass m_d (kg).
    pub damper_mass: f64,
    /// Damper arm b_d (m).
    pub damper_arm: f64,
    /// Damper hinge position (platform axes, m).
    pub damper_hinge: [f64; 3],
    /// Damper hinge spring k_d (N m/rad), each axis.
    pub damper_stiffness: f64,
    /// Damper coefficient c_d (N s/m); the hinge torque is c_d b_d² δ̇ (Eq. 9).
    pub damper_coefficient: f64,
}

impl Default for DualSpinExample {
    /// Rotor: homogeneous cylinder 476.3 kg, radius 1.372 m, height 1.676 m
    /// (I_s = ½ m a² = 448.3 kg m², I_t = m(3a² + h²)/12 = 335.6 kg m²); platform 149.7 kg with
    /// its mass centre 1.372 m up the spin axis; hydrazine fuel body 53.3 kg; damper 0.227 kg
    /// on a 0.152 m arm hinged 1.524 m up, c_d = 0.2189 N s/m (0.015 lb-s/ft); ω_s = 7.65 rad/s.
    fn default() -> Self {
        Self {
            spin_rate: 7.65,
            rotor_mass: 476.3,
            rotor_inertia: [335.6, 448.3],
            platform_mass: 149.7,
            platform_centre: [0.0, 0.0, 1.372],
            platform_inertia: [200.0, 300.0, 150.0],
            fuel_mass: 53.3,
            fuel_inertia: [1.27, 1.5],
            fuel_damping: 0.397,
            damper_mass: 0.227,
            damper_arm: 0.152,
            damper_hinge: [0.0, 0.0, 1.524],
            damper_stiffness: 0.0623,
            damper_coefficient: 0.2189,
        }
    }
}

/// The fuel's viscous torque τ = −D_f φ̇ in fuel (rotor) axes, mapped to the despun tilts ξ by
/// virtual work through φ = C(ψ₃) ξ (Eq. 11), which yields Eq. 12.
#[derive(Debug)]
struct FuelTorque {
    damping: f64,
    spin_rate: f64,
    beta: CoordId,
    xi: [CoordId; 2],
}

fn fuel_tilts(
    ctx: &Context<'_>,
    spin_rate: f64,
    beta: CoordId,
    xi: [CoordId; 2],
) -> Result<[Jet; 2], LagrangeError> {
    let psi = ctx.spinning(spin_rate, 0.0, Some(beta))?;
    let (x1, x2) = (ctx.coordinate(xi[0])?, ctx.coordinate(xi[1])?);
    Ok(despun_to_rotor(&psi, [&x1, &x2]))
}

impl Component for FuelTorque {
    fn cache_key(&self) -> Option<CacheKey> {
        debug_key(self)
    }

    fn name(&self) -> &str {
        "fuel boundary-layer torque"
    }
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let [p1, p2] = fuel_tilts(ctx, self.spin_rate, self.beta, self.xi)?;
        let forces = [p1.rate.scale(-self.damping), p2.rate.scale(-self.damping)];
        out.add_virtual_work(&forces, &[p1.value, p2.value]);
        Ok(())
    }
}

fn diag(v: [f64; 3]) -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::from(v))
}

impl DualSpinExample {
    /// Assembles the model. Coordinates: `alpha3` (group `despin`), `alpha2`, `alpha1`
    /// (`nutation`; 3-2-1 platform angles), `beta` (`spin`; ψ₃ = ω_s t + β), `xi1`, `xi2`
    /// (`fuel`; despun fuel tilts of Eq. 11), `delta1`, `delta2` (`damper`; F_A → F_D by
    /// 0, δ2, δ1). Kinetic energy about the system mass centre (Eq. 7).
    ///
    /// # Errors
    /// Any [`LagrangeError`] from invalid parameters.
    pub fn build(&self) -> Result<System, LagrangeError> {
        let mut sys = System::new();
        let a3 = sys.add_coordinate("alpha3", "despin")?;
        let a2 = sys.add_coordinate("alpha2", "nutation")?;
        let a1 = sys.add_coordinate("alpha1", "nutation")?;
        let beta = sys.add_coordinate("beta", "spin")?;
        let x1 = sys.add_coordinate("xi1", "fuel")?;
        let x2 = sys.add_coordinate("xi2", "fuel")?;
        let d1 = sys.add_coordinate("delta1", "damper")?;
        let d2 = sys.add_coordinate("delta2", "damper")?;
        let platform = sys.add_frame(FrameDef::new("platform", None).euler(
            EulerSequence::S321,
            [
                Angle::Coordinate(a3),
                Angle::Coordinate(a2),
                Angle::Coordinate(a1),
            ],
        ))?;
        let spin = Angle::Spinning {
            rate: self.spin_rate,
            phase: 0.0,
            perturbation: Some(beta),
        };
        let rotor =
            sys.add_frame(FrameDef::new("rotor", Some(platform)).rotate(Axis::Three, spin))?;
        let w = self.spin_rate;
        let tilt = |k: usize| -> Angle {
            Angle::Described {
                description: format!(
                    "Eq. 11 fuel tilt {k} at ω = {w:?}, β = {beta:?}, ξ = {:?}",
                    [x1, x2]
                ),
                angle: Arc::new(move |ctx: &Context<'_>| {
                    Ok(fuel_tilts(ctx, w, beta, [x1, x2])?[k].clone())
                }),
            }
        };
        let fuel = sys.add_frame(
            FrameDef::new("fuel", Some(rotor))
                .rotate(Axis::Two, tilt(1))
                .rotate(Axis::One, tilt(0)),
        )?;
        let h = self.damper_hinge;
        let damper = sys.add_frame(
            FrameDef::new("damper arm", Some(platform))
                .at(Offset::fixed(h[0], h[1], h[2]))
                .rotate(Axis::Two, Angle::Coordinate(d2))
                .rotate(Axis::One, Angle::Coordinate(d1)),
        )?;
        let [rt, rs] = self.rotor_inertia;
        let [ft, fs] = self.fuel_inertia;
        sys.add(RigidBody::new(
            "platform",
            platform,
            self.platform_mass,
            Vector3::from(self.platform_centre),
            diag(self.platform_inertia),
        )?);
        sys.add(RigidBody::new(
            "rotor",
            rotor,
            self.rotor_mass,
            Vector3::zeros(),
            diag([rt, rt, rs]),
        )?);
        sys.add(RigidBody::new(
            "fuel",
            fuel,
            self.fuel_mass,
            Vector3::zeros(),
            diag([ft, ft, fs]),
        )?);
        sys.add(FuelTorque {
            damping: self.fuel_damping,
            spin_rate: w,
            beta,
            xi: [x1, x2],
        });
        // The damper mass hangs along −3 from the hinge: tilting δ moves it transversely.
        sys.add(Particle::new(
            "damper mass",
            damper,
            self.damper_mass,
            Offset::fixed(0.0, 0.0, -self.damper_arm),
        )?);
        let c = self.damper_coefficient * self.damper_arm * self.damper_arm;
        for d in [d1, d2] {
            sys.add(CoordinateSpring::new(d, self.damper_stiffness, 0.0)?);
            sys.add(CoordinateDamper::new(d, c)?);
        }
        sys.about_mass_centre(true);
        Ok(sys)
    }
}
