//! The damping models as components of the `nutate-lagrange` builder.
//!
//! * [`attach_pendulum_damper`] adds the damper angles (δ1, δ2), a
//!   [`PendulumDamperComponent`] (the particle's kinetic energy: it moves with the platform
//!   frame and through F_A → F_D = (0, δ2, δ1)) and a [`PendulumDamperSpring`]
//!   (U = ½k_d(δ1² + δ2²) and the Rayleigh function ½c_d b_d²(δ̇1² + δ̇2²) of Eq. 9). Two
//!   components, so that a sweep of k_d or c_d (a tuned spring follows the nutation frequency,
//!   i.e. every inertia ratio) re-expands only the two-variable spring and dashpot and reuses
//!   the particle's expansion (`nutate_lagrange::ExpansionCache`).
//! * [`attach_fuel`] adds the fuel tilts (ξ1, ξ2), a frame "fuel" inside the rotor frame turned
//!   by φ = C(ψ3) ξ (Eq. 11), the rigid fuel body (a `nutate_lagrange::components::RigidBody`)
//!   and a [`FuelBoundaryLayer`] whose Rayleigh function ½D_f|φ̇|² yields exactly the Eq. 12
//!   forces: damping D_f on ξ plus the circulatory D_f ω_s S (from its ξ̇–ξ cross terms).
//! * [`attach_dissipator`] plugs any [`Dissipator`] (modal damping on appendage coordinates, or
//!   a user's device) onto existing coordinates: R = ½ q̇ᵀ D q̇ and forces −H q.
//!
//! The builder's `LinearSystem.dissipation` is the Rayleigh function R, which is *not* the
//! heat for the fuel (see [`crate::Dissipator`]): use the dampers' own `dissipated_power`.

use crate::DampingError;
use crate::dissipator::Dissipator;
use crate::fuel::{FuelBody, FuelDamper};
use crate::pendulum::PendulumDamper;
use nalgebra::{DMatrix, Matrix3, Vector3};
use nutate_lagrange::components::{RigidBody, despun_to_rotor};
use nutate_lagrange::{
    Angle, Axis, CacheKey, Component, Context, Contribution, CoordId, FrameDef, FrameId, Jet,
    KeyPart, LagrangeError, LinearCoefficients, Offset, Part, Series, System,
};
use std::sync::Arc;

/// Coordinate group of the damper angles (for the builder's decoupling analysis).
pub const DAMPER_GROUP: &str = "damper";
/// Coordinate group of the fuel tilts.
pub const FUEL_GROUP: &str = "fuel";

/// Coordinate group of the fuel's axial rotation ξ3 relative to the rotor: a spin-subsystem
/// variable, kept apart from [`FUEL_GROUP`] so that the builder's decoupling analysis of spin
/// against transverse variables sees it on the spin side.
pub const FUEL_AXIAL_GROUP: &str = "fuel_axial";

/// The particle of the platform pendulum damper as a builder component: its kinetic energy
/// and mass (see the module documentation; the spring and dashpot are
/// [`PendulumDamperSpring`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PendulumDamperComponent {
    damper: PendulumDamper,
    platform: FrameId,
    delta: [CoordId; 2],
}

impl PendulumDamperComponent {
    /// The damper hinged in `platform` (the despun frame F_A) with angles `delta` = (δ1, δ2).
    #[must_use]
    pub fn new(damper: PendulumDamper, platform: FrameId, delta: [CoordId; 2]) -> Self {
        Self {
            damper,
            platform,
            delta,
        }
    }
}

impl Component for PendulumDamperComponent {
    /// Everything the particle's motion depends on, and nothing else: the spring stiffness and
    /// the damping coefficient (which change with every point of an R or c_d sweep) belong to
    /// [`PendulumDamperSpring`].
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            damper: d,
            platform,
            delta,
        } = self;
        Some(
            CacheKey::new("PendulumDamperParticle")
                .with(&d.mass())
                .with(&d.arm_length())
                .with(&d.hinge_position())
                .with(&d.arm_direction())
                .with(platform)
                .with(delta),
        )
    }

    fn name(&self) -> &str {
        "pendulum damper"
    }

    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let d1 = ctx.coordinate(self.delta[0])?;
        let d2 = ctx.coordinate(self.delta[1])?;
        let r = self.damper.particle_position::<Jet>([&d1, &d2]);
        let p = ctx.frame(self.platform)?.point(&r);
        let m = self.damper.mass();
        let v2 = p
            .iter()
            .fold(Series::constant(0.0), |acc, c| acc + &c.rate * &c.rate);
        out.add_kinetic(v2.scale(0.5 * m));
        out.add_mass(m, &p);
        Ok(())
    }
}

/// The spring and dashpot of the platform pendulum damper as a builder component:
/// U = ½k_d(δ1² + δ2²) (J) and R = ½c_d b_d²(δ̇1² + δ̇2²) (W), Eq. 9.
#[derive(Debug, Clone, PartialEq)]
pub struct PendulumDamperSpring {
    /// k_d (N·m/rad).
    stiffness: f64,
    /// c_d b_d² (N·m·s/rad).
    angular_damping: f64,
    delta: [CoordId; 2],
}

impl PendulumDamperSpring {
    /// The spring and dashpot of `damper` on its angles `delta` = (δ1, δ2).
    #[must_use]
    pub fn new(damper: &PendulumDamper, delta: [CoordId; 2]) -> Self {
        Self {
            stiffness: damper.stiffness(),
            angular_damping: damper.damping_coefficient() * damper.arm_length().powi(2),
            delta,
        }
    }
}

impl Component for PendulumDamperSpring {
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            stiffness,
            angular_damping,
            delta,
        } = self;
        Some(
            CacheKey::new("PendulumDamperSpring")
                .with(stiffness)
                .with(angular_damping)
                .with(delta),
        )
    }

    fn name(&self) -> &str {
        "pendulum damper spring and dashpot"
    }

    /// δ1² + δ2² and δ̇1² + δ̇2² depend on the angles only: a rebuild for another k_d or c_d
    /// (every point of an R sweep or a c_d search) takes them from the previous one
    /// ([`Context::shared`]) and only scales them.
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let key = CacheKey::new("pendulum damper angles squared").with(&self.delta);
        let (angles2, rates2) = ctx.shared(&key, || {
            let d1 = ctx.coordinate(self.delta[0])?;
            let d2 = ctx.coordinate(self.delta[1])?;
            Ok((
                &d1.value * &d1.value + &d2.value * &d2.value,
                &d1.rate * &d1.rate + &d2.rate * &d2.rate,
            ))
        })?;
        out.add_potential(angles2.scale(0.5 * self.stiffness));
        out.add_dissipation(rates2.scale(0.5 * self.angular_damping));
        Ok(())
    }

    /// k_d (N·m/rad) and c_d b_d² (N·m·s/rad).
    fn linear_coefficients(&self) -> Option<LinearCoefficients> {
        Some(LinearCoefficients {
            structure: CacheKey::new("PendulumDamperSpring, linear").with(&self.delta),
            values: vec![self.stiffness, self.angular_damping],
        })
    }

    /// Unit 0: ½(δ1² + δ2²) as U; unit 1: ½(δ̇1² + δ̇2²) as R; nothing fixed.
    fn contribute_part(
        &self,
        part: Part,
        ctx: &Context<'_>,
        out: &mut Contribution,
    ) -> Result<(), LagrangeError> {
        let Part::Unit(k) = part else { return Ok(()) };
        let d1 = ctx.coordinate(self.delta[0])?;
        let d2 = ctx.coordinate(self.delta[1])?;
        match k {
            0 => out.add_potential((&d1.value * &d1.value + &d2.value * &d2.value).scale(0.5)),
            _ => out.add_dissipation((&d1.rate * &d1.rate + &d2.rate * &d2.rate).scale(0.5)),
        }
        Ok(())
    }
}

/// Adds the damper's two angles (named by [`PendulumDamper::names`], group
/// [`DAMPER_GROUP`]) and its components (the particle, then the spring and dashpot) to
/// `system`; returns the angles' ids.
///
/// # Errors
/// [`DampingError::Lagrange`] if a name is taken.
pub fn attach_pendulum_damper(
    system: &mut System,
    damper: &PendulumDamper,
    platform: FrameId,
) -> Result<[CoordId; 2], DampingError> {
    let [n1, n2] = damper.names();
    let delta = [
        system.add_coordinate(n1, DAMPER_GROUP)?,
        system.add_coordinate(n2, DAMPER_GROUP)?,
    ];
    system.add(PendulumDamperComponent::new(
        damper.clone(),
        platform,
        delta,
    ));
    system.add(PendulumDamperSpring::new(damper, delta));
    Ok(delta)
}

/// The rotor angle relative to the platform, ψ3 = rate·t + phase (+ β): it must be the same
/// `Angle::Spinning` that turns the rotor frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorSpin {
    /// ω_s (rad/s).
    pub rate: f64,
    /// Phase at t = 0 (rad).
    pub phase: f64,
    /// The spin perturbation coordinate β, if the rotor angle is free.
    pub perturbation: Option<CoordId>,
}

impl KeyPart for RotorSpin {
    fn add_to(&self, key: &mut CacheKey) {
        let Self {
            rate,
            phase,
            perturbation,
        } = self;
        key.push(rate).push(phase).push(perturbation);
    }
}

impl RotorSpin {
    /// ψ3 as a jet.
    fn psi(&self, ctx: &Context<'_>) -> Result<Jet, LagrangeError> {
        ctx.spinning(self.rate, self.phase, self.perturbation)
    }

    /// φ = C(ψ3) ξ (Eq. 11) as jets.
    fn phi(&self, ctx: &Context<'_>, xi: [CoordId; 2]) -> Result<[Jet; 2], LagrangeError> {
        let (x1, x2) = (ctx.coordinate(xi[0])?, ctx.coordinate(xi[1])?);
        Ok(despun_to_rotor(&self.psi(ctx)?, [&x1, &x2]))
    }
}

/// The fuel's boundary-layer torque (Eqs. 10–12) as a Rayleigh function of the slip rate φ̇.
#[derive(Debug, Clone, PartialEq)]
pub struct FuelBoundaryLayer {
    transverse: f64,
    spin: RotorSpin,
    xi: [CoordId; 2],
    axial: Option<(CoordId, f64)>,
}

impl FuelBoundaryLayer {
    /// Damping D_f = I_s1 c_f (N·m·s/rad) on the slip of the despun tilts `xi` for the rotor
    /// angle `spin`.
    ///
    /// # Errors
    /// Negative or non-finite D_f.
    pub fn new(transverse: f64, spin: RotorSpin, xi: [CoordId; 2]) -> Result<Self, DampingError> {
        crate::error::non_negative_damping("fuel.transverse_damping", transverse)?;
        Ok(Self {
            transverse,
            spin,
            xi,
            axial: None,
        })
    }

    /// Adds the axial slip: the fuel's rotation ξ3 relative to the rotor (coordinate `xi3`)
    /// damped by D_f3 = I_s3 c_f (N·m·s/rad), R += ½ D_f3 ξ̇3² (Eq. 12's axial component).
    ///
    /// # Errors
    /// Negative or non-finite D_f3.
    pub fn with_axial(mut self, xi3: CoordId, axial: f64) -> Result<Self, DampingError> {
        crate::error::non_negative_damping("fuel.axial_damping", axial)?;
        self.axial = Some((xi3, axial));
        Ok(self)
    }
}

impl Component for FuelBoundaryLayer {
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            transverse,
            spin,
            xi,
            axial,
        } = self;
        Some(
            CacheKey::new("FuelBoundaryLayer")
                .with(transverse)
                .with(spin)
                .with(xi)
                .with(axial),
        )
    }

    fn name(&self) -> &str {
        "fuel boundary layer"
    }

    /// The squared slip rate |φ̇|² depends on the rotor angle and the tilts only: a rebuild
    /// for another D_f (every point of an inertia-ratio sweep, c_f following Ω_n) takes it
    /// from the previous one ([`Context::shared`]) and only scales it.
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let key = CacheKey::new("fuel slip rate squared")
            .with(&self.spin)
            .with(&self.xi);
        let slip2 = ctx.shared(&key, || {
            let [p1, p2] = self.spin.phi(ctx, self.xi)?;
            Ok(&p1.rate * &p1.rate + &p2.rate * &p2.rate)
        })?;
        out.add_dissipation(slip2.scale(0.5 * self.transverse));
        if let Some((xi3, d3)) = self.axial {
            let x3 = ctx.coordinate(xi3)?;
            out.add_dissipation((&x3.rate * &x3.rate).scale(0.5 * d3));
        }
        Ok(())
    }

    /// D_f, then D_f3 if the axial slip is modelled (N·m·s/rad).
    fn linear_coefficients(&self) -> Option<LinearCoefficients> {
        let Self {
            transverse,
            spin,
            xi,
            axial,
        } = self;
        let mut values = vec![*transverse];
        values.extend(axial.map(|(_, d3)| d3));
        Some(LinearCoefficients {
            structure: CacheKey::new("FuelBoundaryLayer, linear")
                .with(spin)
                .with(xi)
                .with(&axial.map(|(x3, _)| x3)),
            values,
        })
    }

    /// Unit 0: ½|φ̇|²; unit 1: ½ξ̇3²; nothing fixed.
    fn contribute_part(
        &self,
        part: Part,
        ctx: &Context<'_>,
        out: &mut Contribution,
    ) -> Result<(), LagrangeError> {
        match (part, self.axial) {
            (Part::Unit(0), _) => {
                let [p1, p2] = self.spin.phi(ctx, self.xi)?;
                out.add_dissipation((&p1.rate * &p1.rate + &p2.rate * &p2.rate).scale(0.5));
            }
            (Part::Unit(_), Some((xi3, _))) => {
                let x3 = ctx.coordinate(xi3)?;
                out.add_dissipation((&x3.rate * &x3.rate).scale(0.5));
            }
            _ => {}
        }
        Ok(())
    }
}

/// What [`attach_fuel`] added.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FuelHandles {
    /// The despun fuel tilts (ξ1, ξ2).
    pub xi: [CoordId; 2],
    /// The axial rotation ξ3 relative to the rotor, when the damper names three coordinates
    /// ([`FuelDamper::with_axial`]).
    pub axial: Option<CoordId>,
    /// The fuel body's frame (child of the rotor frame).
    pub frame: FrameId,
}

/// Adds the rotor fuel: tilts ξ1, ξ2 (named by the damper's coordinates, group
/// [`FUEL_GROUP`]), the frame "fuel" (origin at `body.position` in rotor axes from the rotor
/// frame origin, turned by (φ2, φ1) = Eq. 11 of ξ), the rigid body with inertia
/// diag(I_ft, I_ft, I_fa), and the [`FuelBoundaryLayer`] of `damper`. A damper with a third
/// coordinate ([`FuelDamper::with_axial`]) also adds the axial rotation ξ3 of the fuel relative
/// to the rotor (group [`FUEL_AXIAL_GROUP`], a spin-subsystem variable: the fuel frame turns by
/// ξ3 about its own 3-axis after the tilts) with the axial boundary-layer damping
/// D_f3 = I_s3 c_f.
///
/// # Errors
/// [`DampingError::Lagrange`] for a taken name or an invalid body; a `damper` whose spin rate
/// differs from `spin.rate`.
pub fn attach_fuel(
    system: &mut System,
    body: &FuelBody,
    damper: &FuelDamper,
    rotor: FrameId,
    spin: RotorSpin,
) -> Result<FuelHandles, DampingError> {
    if (damper.spin_rate() - spin.rate).abs() > 1e-12 * spin.rate.abs().max(1.0) {
        return Err(DampingError::InvalidParameter {
            field: "fuel damper spin rate".into(),
            value: damper.spin_rate(),
            constraint: format!("must equal the rotor spin rate {}", spin.rate),
        });
    }
    let names = damper.coordinates();
    let xi = [
        system.add_coordinate(&names[0], FUEL_GROUP)?,
        system.add_coordinate(&names[1], FUEL_GROUP)?,
    ];
    let angle = |k: usize| Angle::Described {
        description: format!("Eq. 11 fuel angle φ{} of {spin:?}, ξ = {xi:?}", k + 1),
        angle: Arc::new(move |ctx: &Context<'_>| Ok(spin.phi(ctx, xi)?[k].clone())),
    };
    let axial = match names.get(2) {
        Some(n) => Some(system.add_coordinate(n, FUEL_AXIAL_GROUP)?),
        None => None,
    };
    let [x, y, z] = body.position;
    let mut def = FrameDef::new("fuel", Some(rotor))
        .at(Offset::fixed(x, y, z))
        .rotate(Axis::Two, angle(1))
        .rotate(Axis::One, angle(0));
    if let Some(x3) = axial {
        def = def.rotate(Axis::Three, Angle::Coordinate(x3));
    }
    let frame = system.add_frame(def)?;
    let inertia = Matrix3::from_diagonal(&Vector3::new(
        body.transverse_inertia,
        body.transverse_inertia,
        body.axial_inertia,
    ));
    system.add(RigidBody::new(
        "fuel",
        frame,
        body.mass,
        Vector3::zeros(),
        inertia,
    )?);
    let mut layer = FuelBoundaryLayer::new(damper.transverse_damping(), spin, xi)?;
    if let Some(x3) = axial {
        layer = layer.with_axial(x3, damper.axial_damping())?;
    }
    system.add(layer);
    Ok(FuelHandles { xi, axial, frame })
}

/// Any [`Dissipator`] on existing coordinates, as a component: R = ½ q̇ᵀ D q̇, Q = −H q.
#[derive(Debug, Clone, PartialEq)]
pub struct DissipatorComponent {
    name: String,
    ids: Vec<CoordId>,
    damping: DMatrix<f64>,
    circulatory: DMatrix<f64>,
}

impl Component for DissipatorComponent {
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            name,
            ids,
            damping,
            circulatory,
        } = self;
        Some(
            CacheKey::new("DissipatorComponent")
                .with(name)
                .with(ids)
                .with(damping)
                .with(circulatory),
        )
    }

    fn name(&self) -> &str {
        &self.name
    }

    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let q = self
            .ids
            .iter()
            .map(|&id| ctx.q(id).map(|s| s.perturbation()))
            .collect::<Result<Vec<_>, _>>()?;
        let q_dot = self
            .ids
            .iter()
            .map(|&id| ctx.qdot(id))
            .collect::<Result<Vec<_>, _>>()?;
        let mut r = Series::constant(0.0);
        for (i, &id) in self.ids.iter().enumerate() {
            let mut force = Series::constant(0.0);
            for j in 0..self.ids.len() {
                let d = self.damping[(i, j)];
                if d != 0.0 {
                    r += (&q_dot[i] * &q_dot[j]).scale(0.5 * d);
                }
                let h = self.circulatory[(i, j)];
                if h != 0.0 {
                    force += q[j].scale(-h);
                }
            }
            out.add_force(id, force)?;
        }
        out.add_dissipation(r);
        Ok(())
    }
}

/// Adds `dissipator` to `system` on the coordinates of the same names (which must exist).
///
/// # Errors
/// [`DampingError::UnknownCoordinate`] for a name the system lacks.
pub fn attach_dissipator(
    system: &mut System,
    name: &str,
    dissipator: &dyn Dissipator,
) -> Result<Vec<CoordId>, DampingError> {
    let ids = dissipator
        .coordinates()
        .iter()
        .map(|n| {
            system
                .registry()
                .find(n)
                .ok_or_else(|| DampingError::UnknownCoordinate { name: n.clone() })
        })
        .collect::<Result<Vec<_>, _>>()?;
    system.add(DissipatorComponent {
        name: name.to_string(),
        ids: ids.clone(),
        damping: dissipator.damping_matrix(),
        circulatory: dissipator.circulatory_matrix(),
    });
    Ok(ids)
}
