//! The resolved satellite: every derived quantity the models need, from a configuration.
//!
//! Positions are measured from the rotor mass centre in platform axes (a3 = spin axis);
//! inertias are about the system mass centre with every body at its nominal position.
//!
//! **Inertia ratio.** R = I_s/√(I1 I2) (Eq. 3's ratio) with I_s = I_rotor,axial + I_fuel,axial
//! (everything that spins at ω_s) and I1 I2 = det of the transverse 2×2 block of the whole
//! satellite's inertia about the system mass centre, *including the fuel body's own transverse
//! inertia* and the damper particle at its nominal position. The fuel body's inertia therefore
//! enters both numerator and denominator; for a spherical fuel body (I_fa = I_ft) the rotor-
//! damping boundary R = 1 is the same whether the fuel inertia is counted in both or in neither
//! (h_r + I_f ω_s = ω_s (I + I_f) ⇔ h_r = ω_s I).

use crate::config::{BodyMode, FuelBodyModel, SatelliteConfig};
use crate::error::{StabilityError, invalid};
use crate::mass::{self, Part};
use crate::roots::brent;
use nalgebra::{Matrix2, Matrix3, Vector3};
use serde::Serialize;

/// The resolved pendulum damper.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Damper {
    /// Active or locked.
    pub mode: BodyMode,
    /// Particle mass m_d \[kg\].
    pub mass: f64,
    /// Arm length b_d \[m\].
    pub arm_length: f64,
    /// Hinge height above the system mass centre \[m\].
    pub hinge_lever: f64,
    /// Particle height above the system mass centre, L1 = hinge lever + b_d \[m\].
    pub particle_lever: f64,
    /// Spring k_d [N·m/rad].
    pub stiffness: f64,
    /// Dashpot c_d [N·s/m].
    pub damping_coefficient: f64,
    /// Undamped frequency √(k_d/(m_d b_d²)) [rad/s].
    pub natural_frequency: f64,
}

/// The resolved fuel body.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fuel {
    /// Active or locked.
    pub mode: BodyMode,
    /// Mass m_f \[kg\].
    pub mass: f64,
    /// Spin-axis inertia I_fa [kg·m²].
    pub axial_inertia: f64,
    /// Transverse inertia I_ft [kg·m²].
    pub transverse_inertia: f64,
    /// Cavity-centre height above the system mass centre \[m\].
    pub lever: f64,
    /// Wetted-area moments (I_s1, I_s3) \[m⁴\] (paper, after Eq. 10).
    pub wetted_moments: (f64, f64),
    /// Skin-friction coefficient c_f [N·s/m³].
    pub skin_friction: f64,
    /// Transverse fuel damping D_f = I_s1 c_f [N·m·s] (Eq. 12).
    pub transverse_damping: f64,
}

/// Report of the decoupling of spin (α3, β) from transverse variables (the paper's mass
/// balancing: x_ac, I_a13, I_a23, y_pc, x_pc, λ1 = 0).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DecouplingReport {
    /// The coupling terms (name, value in SI), e.g. `M[alpha1,alpha3]` = J13 [kg·m²].
    pub terms: Vec<(String, f64)>,
    /// Largest |coupling| relative to the trace of the inertia tensor.
    pub relative: f64,
    /// Whether the spin variables decouple (relative coupling ≤ 1e-12).
    pub decoupled: bool,
}

/// Every derived number of the rigid satellite.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Satellite {
    /// Rotor spin rate ω_s [rad/s].
    pub spin_rate: f64,
    /// Rotor radius used \[m\] (solved when a target inertia ratio was given).
    pub rotor_radius: f64,
    /// Rotor spin inertia I_r [kg·m²].
    pub rotor_spin_inertia: f64,
    /// Rotor transverse inertia about its mass centre [kg·m²].
    pub rotor_transverse_inertia: f64,
    /// Total mass \[kg\].
    pub total_mass: f64,
    /// System mass centre relative to the rotor mass centre \[m\].
    pub mass_centre: [f64; 3],
    /// Whole-satellite inertia about the system mass centre, all bodies rigid [kg·m²].
    pub inertia: Matrix3<f64>,
    /// Same without the fuel body's own rotational inertia (fuel as a point mass) [kg·m²].
    pub carrier_inertia: Matrix3<f64>,
    /// Spinning inertia I_s = I_r + I_fa [kg·m²].
    pub spin_inertia: f64,
    /// Principal transverse inertias (I1 ≤ I2) of the whole satellite [kg·m²].
    pub transverse_inertias: (f64, f64),
    /// Inertia ratio R = I_s/√(I1 I2).
    pub inertia_ratio: f64,
    /// Rigid nutation frequency ω_N = I_s ω_s/√(I1 I2) (Eq. 3) [rad/s].
    pub nutation_frequency: f64,
    /// The damper, unless absent.
    pub damper: Option<Damper>,
    /// The fuel, unless absent.
    pub fuel: Option<Fuel>,
    /// Spin/transverse decoupling.
    pub decoupling: DecouplingReport,
}

/// The rigid parts other than the fuel body's rotational inertia, and the fuel body.
struct Assembly {
    parts: Vec<Part>,
    rotor: (f64, f64),
    fuel_body: Option<(f64, f64, f64)>,
}

fn rotor_inertias(cfg: &SatelliteConfig, radius: f64) -> (f64, f64) {
    let r = &cfg.rotor;
    let (t, a) = mass::cylinder(r.mass, radius, r.height);
    (
        r.transverse_inertia.unwrap_or(t),
        r.spin_inertia.unwrap_or(a),
    )
}

/// Fuel mass and (I_ft, I_fa) of the configured fuel body: the liquid of the cavity less its
/// axial hollow (`nutate_damping::FuelBody::napkin_ring`), with the napkin ring's own inertia or,
/// for [`FuelBodyModel::Sphere`], a solid sphere's 0.4 m R_f² about both axes.
#[must_use]
pub fn fuel_body(cfg: &SatelliteConfig) -> (f64, f64, f64) {
    let f = &cfg.fuel;
    let ring = nutate_damping::FuelBody::napkin_ring(
        f.cavity_radius,
        f.hollow_ratio,
        f.density,
        [0.0, 0.0, f.centre_height],
    );
    match f.body {
        FuelBodyModel::Sphere => {
            let i = 0.4 * ring.mass * f.cavity_radius * f.cavity_radius;
            (ring.mass, i, i)
        }
        FuelBodyModel::NapkinRing => (ring.mass, ring.transverse_inertia, ring.axial_inertia),
    }
}

fn wing_parts(cfg: &SatelliteConfig, sign: f64) -> Vec<Part> {
    let a = &cfg.arrays;
    let mnt = &cfg.array_mount;
    let origin = Vector3::new(mnt.offset[0], mnt.offset[1], mnt.height);
    let c = mass::rot1(mnt.cant_angle);
    let (l, b) = (a.length, a.width);
    let x_mid = sign * (mnt.root_radius + 0.5 * l);
    let x_tip = sign * (mnt.root_radius + l);
    // Parts in wing axes (plane a1–a3 before the cant λ1 about a1), then rotated.
    let mut local = vec![Part {
        mass: a.blanket_areal_density * l * b,
        position: Vector3::new(x_mid, 0.0, 0.0),
        inertia: mass::plate_13(a.blanket_areal_density * l * b, l, b),
    }];
    let n = a.boom_count;
    for k in 0..n {
        let z = if n == 1 {
            0.0
        } else {
            b * (f64::from(k) / f64::from(n - 1) - 0.5)
        };
        let m = a.boom_line_density * l;
        local.push(Part {
            mass: m,
            position: Vector3::new(x_mid, 0.0, z),
            inertia: mass::rod(m, l, 0),
        });
    }
    local.push(Part {
        mass: a.tip_mass,
        position: Vector3::new(x_tip, 0.0, 0.0),
        inertia: mass::rod(a.tip_mass, b, 2),
    });
    local
        .into_iter()
        .map(|p| Part {
            mass: p.mass,
            position: origin + c * p.position,
            inertia: c * p.inertia * c.transpose(),
        })
        .collect()
}

/// The rigid despun parts other than the damper: the platform and (if mounted) every part of
/// the two wings, positions from the rotor mass centre in platform axes.
#[must_use]
pub fn despun_parts(cfg: &SatelliteConfig) -> Vec<Part> {
    let p = &cfg.platform;
    let mut parts = vec![Part {
        mass: p.mass,
        position: Vector3::from(p.cm_position),
        inertia: Matrix3::from_fn(|r, c| p.inertia[r][c]),
    }];
    if cfg.arrays.enabled {
        parts.extend(wing_parts(cfg, 1.0));
        parts.extend(wing_parts(cfg, -1.0));
    }
    parts
}

fn assemble(cfg: &SatelliteConfig, radius: f64) -> Assembly {
    let (rt, ra) = rotor_inertias(cfg, radius);
    let mut parts = vec![Part {
        mass: cfg.rotor.mass,
        position: Vector3::new(cfg.rotor.imbalance[0], cfg.rotor.imbalance[1], 0.0),
        inertia: Matrix3::from_diagonal(&Vector3::new(rt, rt, ra)),
    }];
    parts.extend(despun_parts(cfg));
    if cfg.damper.mode != BodyMode::Absent {
        let d = &cfg.damper;
        parts.push(Part::point(
            d.mass,
            Vector3::new(0.0, 0.0, d.hinge_height + d.arm_length),
        ));
    }
    let mut fuel = None;
    if cfg.fuel.mode != BodyMode::Absent {
        let (m, it, ia) = fuel_body(cfg);
        parts.push(Part::point(
            m,
            Vector3::new(0.0, 0.0, cfg.fuel.centre_height),
        ));
        fuel = Some((m, it, ia));
    }
    Assembly {
        parts,
        rotor: (rt, ra),
        fuel_body: fuel,
    }
}

/// Inertia ratio, ω_N-free part: (R, whole inertia, carrier inertia, cm, mass) at a radius.
fn ratio_at(
    cfg: &SatelliteConfig,
    radius: f64,
) -> (f64, Matrix3<f64>, Matrix3<f64>, Vector3<f64>, f64) {
    let asm = assemble(cfg, radius);
    let (m, cm) = mass::mass_centre(&asm.parts);
    let carrier = mass::inertia_about(&asm.parts, &cm);
    let mut whole = carrier;
    let mut spin = asm.rotor.1;
    if let Some((_, it, ia)) = asm.fuel_body {
        whole += Matrix3::from_diagonal(&Vector3::new(it, it, ia));
        spin += ia;
    }
    let tt = Matrix2::new(whole[(0, 0)], whole[(0, 1)], whole[(1, 0)], whole[(1, 1)]);
    (spin / tt.determinant().sqrt(), whole, carrier, cm, m)
}

impl Satellite {
    /// Resolves a configuration: validates it, solves the rotor radius for a target inertia
    /// ratio, tunes the damper and evaluates the fuel friction.
    ///
    /// # Errors
    /// The first configuration problem; [`StabilityError::NotEquilibrium`] for a rotor
    /// imbalance; [`StabilityError::InvalidParameter`] for an unreachable target ratio.
    pub fn new(cfg: &SatelliteConfig) -> Result<Self, StabilityError> {
        cfg.check()?;
        check_equilibrium(cfg)?;
        let radius = match cfg.rotor.inertia_ratio {
            None => cfg.rotor.radius,
            Some(target) => solve_radius(cfg, target)?,
        };
        let asm = assemble(cfg, radius);
        let (ratio, whole, carrier, cm, m) = ratio_at(cfg, radius);
        let w = cfg.spin_rate;
        let eig = Matrix2::new(whole[(0, 0)], whole[(0, 1)], whole[(1, 0)], whole[(1, 1)])
            .symmetric_eigen()
            .eigenvalues;
        let (i1, i2) = (eig[0].min(eig[1]), eig[0].max(eig[1]));
        let omega_n = ratio * w;
        let damper = (cfg.damper.mode != BodyMode::Absent).then(|| {
            let d = &cfg.damper;
            let k = d
                .stiffness
                .unwrap_or(d.mass * d.arm_length * d.arm_length * omega_n * omega_n);
            Damper {
                mode: d.mode,
                mass: d.mass,
                arm_length: d.arm_length,
                hinge_lever: d.hinge_height - cm.z,
                particle_lever: d.hinge_height + d.arm_length - cm.z,
                stiffness: k,
                damping_coefficient: d.damping_coefficient,
                natural_frequency: (k / (d.mass * d.arm_length * d.arm_length)).sqrt(),
            }
        });
        let fuel = asm.fuel_body.map(|(mf, it, ia)| {
            let f = &cfg.fuel;
            let (is1, is3) = nutate_damping::fuel::wetted_moments(f.cavity_radius, f.hollow_ratio)
                .map_err(|e| StabilityError::Assembly(format!("satellite.fuel: {e}")))?;
            // Eq. 10's Stokes layer at the fuel's oscillation frequency |ω_N − ω_s|.
            let stokes =
                nutate_damping::fuel::stokes_skin_friction(omega_n - w, f.density, f.viscosity);
            let cf = f.skin_friction.unwrap_or(f.calibration_factor * stokes);
            Ok::<_, StabilityError>(Fuel {
                mode: f.mode,
                mass: mf,
                axial_inertia: ia,
                transverse_inertia: it,
                lever: f.centre_height - cm.z,
                wetted_moments: (is1, is3),
                skin_friction: cf,
                transverse_damping: is1 * cf,
            })
        });
        let fuel = fuel.transpose()?;
        let decoupling = decoupling_report(&whole);
        Ok(Self {
            spin_rate: w,
            rotor_radius: radius,
            rotor_spin_inertia: asm.rotor.1,
            rotor_transverse_inertia: asm.rotor.0,
            total_mass: m,
            mass_centre: [cm.x, cm.y, cm.z],
            inertia: whole,
            carrier_inertia: carrier,
            spin_inertia: asm.rotor.1 + fuel.as_ref().map_or(0.0, |f| f.axial_inertia),
            transverse_inertias: (i1, i2),
            inertia_ratio: ratio,
            nutation_frequency: omega_n,
            damper,
            fuel,
            decoupling,
        })
    }

    /// The rotor angular momentum h_r = I_r ω_s [N·m·s].
    #[must_use]
    pub fn rotor_momentum(&self) -> f64 {
        self.rotor_spin_inertia * self.spin_rate
    }
}

/// The inertia ratio a configuration would have with rotor radius `radius` \[m\].
#[must_use]
pub fn inertia_ratio_at_radius(cfg: &SatelliteConfig, radius: f64) -> f64 {
    ratio_at(cfg, radius).0
}

fn solve_radius(cfg: &SatelliteConfig, target: f64) -> Result<f64, StabilityError> {
    if cfg.rotor.spin_inertia.is_some() || cfg.rotor.transverse_inertia.is_some() {
        return Err(invalid(
            "satellite.rotor.inertia_ratio",
            target,
            "a target ratio needs the cylinder rotor model (unset spin_inertia/transverse_inertia)",
        ));
    }
    let (lo, hi) = (1e-4 * cfg.rotor.height, 1e3 * cfg.rotor.height);
    let (rlo, rhi) = (
        inertia_ratio_at_radius(cfg, lo),
        inertia_ratio_at_radius(cfg, hi),
    );
    if !(target > rlo && target < rhi) {
        return Err(invalid(
            "satellite.rotor.inertia_ratio",
            target,
            &format!("reachable by the rotor radius only within ({rlo:.4}, {rhi:.4})"),
        ));
    }
    brent(
        |a| Ok(inertia_ratio_at_radius(cfg, a) - target),
        lo,
        hi,
        1e-14 * cfg.rotor.height,
        200,
        "rotor radius for the inertia ratio",
    )
}

/// [`StabilityError::NotEquilibrium`] for the first nonzero value, named `names[i]`.
fn require_zero(names: [&str; 2], values: [f64; 2], reason: &str) -> Result<(), StabilityError> {
    for (n, v) in names.iter().zip(values) {
        if v != 0.0 {
            return Err(StabilityError::NotEquilibrium {
                term: (*n).to_string(),
                value: v,
                reason: reason.into(),
            });
        }
    }
    Ok(())
}

fn check_equilibrium(cfg: &SatelliteConfig) -> Result<(), StabilityError> {
    let r = &cfg.rotor;
    let names = [
        "satellite.rotor.imbalance[0]",
        "satellite.rotor.imbalance[1]",
    ];
    require_zero(
        names,
        r.imbalance,
        "a rotor mass centre off the spin axis whirls at ω_s: the nominal motion needs a rotating force",
    )?;
    let names = [
        "satellite.rotor.products_of_inertia[0]",
        "satellite.rotor.products_of_inertia[1]",
    ];
    require_zero(
        names,
        r.products_of_inertia,
        "a rotor spin axis that is not principal needs a rotating torque ω_s² J_i3",
    )?;
    Ok(())
}

fn decoupling_report(j: &Matrix3<f64>) -> DecouplingReport {
    let terms = vec![
        ("M[alpha1,alpha3] = J13".to_string(), j[(0, 2)]),
        ("M[alpha2,alpha3] = J23".to_string(), j[(1, 2)]),
    ];
    let relative = terms.iter().map(|t| t.1.abs()).fold(0.0, f64::max) / j.trace();
    DecouplingReport {
        terms,
        relative,
        decoupled: relative <= 1e-12,
    }
}
