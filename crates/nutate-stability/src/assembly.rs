//! The main assembly path: the satellite as a list of `nutate-lagrange` components (rigid
//! bodies on a frame chain, the `nutate-damping` pendulum and fuel components), linearized
//! automatically, with the builder's decoupling analysis of spin versus transverse variables.
//!
//! Frames: platform F_A from inertial by the 3-2-1 angles (α3, α2, α1); rotor F_R turned by
//! ψ3 = ω_s t + β about a3; fuel F_F inside the rotor turned by φ = C(ψ3) ξ (Eq. 11); damper
//! arm F_D from F_A by (0, δ2, δ1). Coordinate groups: `despin` (α3), `spin` (β), `nutation`
//! (α1, α2), `fuel` (ξ1, ξ2), `damper` (δ1, δ2). Kinetic energy about the system mass centre
//! (Eq. 7's −(1/2m)|Σ m ρ̇|² terms). With the flexible array (`satellite.flexible.enabled`) the
//! wings leave the rigid body and enter as two `nutate-lagrange` modal appendages with
//! `nutate-damping` modal damping (group `appendage`, per-wing coordinates `wing_a.bending1`, …);
//! after linearization they are changed to the symmetric/antisymmetric combinations and split by
//! the balance conditions, giving the hybrid-coordinate transverse model of
//! [`crate::flexible::FlexibleModel`] by an independent route (`docs/flexible.md` §1.7).

use crate::config::{BodyMode, SatelliteConfig};
use crate::error::StabilityError;
use crate::flexible::lagrange::{
    add_wing_damping, add_wings, combinations, combine, modal_couplings,
};
use crate::flexible::{ArrayModes, ModalDecoupling, cached_modes, classify};
use crate::model::{Group, MatrixModel};
use crate::satellite::{Satellite, despun_parts};
use nalgebra::{DMatrix, Matrix3, Vector3};
use nutate_damping::components::{RotorSpin, attach_fuel, attach_pendulum_damper};
use nutate_damping::fuel::{FuelBody, FuelDamper};
use nutate_damping::pendulum::{DamperConfig as PendulumConfig, DamperSpring};
use nutate_lagrange::components::{Particle, RigidBody};
use nutate_lagrange::{
    Angle, Axis, CouplingReport, EulerSequence, FrameDef, LinearSystem, Offset, System,
};
use serde::Serialize;

/// The transverse coordinates in the order of the hand model.
const TRANSVERSE: [(&str, Group); 6] = [
    ("alpha1", Group::Nutation),
    ("alpha2", Group::Nutation),
    ("xi1", Group::Fuel),
    ("xi2", Group::Fuel),
    ("delta1", Group::Damper),
    ("delta2", Group::Damper),
];

/// The assembled model with its decoupling report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Assembled {
    /// The full linear system (spin and transverse variables).
    pub full: LinearSystem,
    /// The builder's group coupling analysis of `full` (with the flexible array the modal
    /// combinations are in group `appendage` or, for spin-subsystem modes,
    /// [`SPIN_APPENDAGE_GROUP`]).
    pub coupling: CouplingReport,
    /// The transverse subsystem in the hand model's coordinate order.
    pub transverse: MatrixModel,
    /// With the flexible array: how the modal combinations split by the balance conditions
    /// (as [`crate::flexible::FlexibleModel::decoupling`]).
    pub modal_decoupling: Option<ModalDecoupling>,
}

fn lag(e: impl std::fmt::Display) -> StabilityError {
    StabilityError::Assembly(e.to_string())
}

/// Builds the component list of a resolved satellite (configuration `cfg` for the geometry).
/// With `cfg.flexible.enabled` the rigid body is the platform alone and the two wings are
/// [`crate::flexible::lagrange::add_wings`] modal appendages (modes of
/// [`crate::flexible::cached_modes`]) with their structural damping
/// ([`crate::flexible::lagrange::add_wing_damping`], ζ of
/// [`crate::flexible::FlexibleConfig::wing_damping_ratios`]); `cfg` must then be
/// [`crate::flexible::prepared`] and `sat` resolved from it.
///
/// # Errors
/// [`StabilityError::Assembly`] if a component refuses its parameters or a flexible `cfg` is
/// not prepared; mode-shape failures.
pub fn build_system(cfg: &SatelliteConfig, sat: &Satellite) -> Result<System, StabilityError> {
    let mut sys = System::new();
    let a3 = sys.add_coordinate("alpha3", "despin").map_err(lag)?;
    let a2 = sys.add_coordinate("alpha2", "nutation").map_err(lag)?;
    let a1 = sys.add_coordinate("alpha1", "nutation").map_err(lag)?;
    let beta = sys.add_coordinate("beta", "spin").map_err(lag)?;
    let platform = sys
        .add_frame(FrameDef::new("platform", None).euler(
            EulerSequence::S321,
            [
                Angle::Coordinate(a3),
                Angle::Coordinate(a2),
                Angle::Coordinate(a1),
            ],
        ))
        .map_err(lag)?;
    let spin = RotorSpin {
        rate: sat.spin_rate,
        phase: 0.0,
        perturbation: Some(beta),
    };
    let rotor = sys
        .add_frame(FrameDef::new("rotor", Some(platform)).rotate(
            Axis::Three,
            Angle::Spinning {
                rate: spin.rate,
                phase: spin.phase,
                perturbation: spin.perturbation,
            },
        ))
        .map_err(lag)?;
    // Rigid: platform and wings as one rigid body (a wing's rods alone have a zero principal
    // moment, which the builder rightly refuses for a body). Flexible: the platform alone, the
    // wings (rigid part and modes) being modal appendages.
    let flexible = flexible_wings(cfg)?;
    let mut despun = cfg.clone();
    despun.arrays.enabled &= flexible.is_none();
    let parts = despun_parts(&despun);
    let (m_p, c_p) = crate::mass::mass_centre(&parts);
    let j_p = crate::mass::inertia_about(&parts, &c_p);
    let body = if flexible.is_some() {
        "platform"
    } else {
        "platform and arrays"
    };
    sys.add(RigidBody::new(body, platform, m_p, c_p, j_p).map_err(lag)?);
    if let Some((modes, zeta)) = &flexible {
        add_wings(&mut sys, platform, &cfg.array_mount, modes)?;
        add_wing_damping(&mut sys, modes, zeta)?;
    }
    let (rt, ra) = (sat.rotor_transverse_inertia, sat.rotor_spin_inertia);
    sys.add(
        RigidBody::new(
            "rotor",
            rotor,
            cfg.rotor.mass,
            Vector3::zeros(),
            Matrix3::from_diagonal(&Vector3::new(rt, rt, ra)),
        )
        .map_err(lag)?,
    );
    if let Some(f) = &sat.fuel {
        let position = [0.0, 0.0, cfg.fuel.centre_height];
        let body = FuelBody {
            mass: f.mass,
            transverse_inertia: f.transverse_inertia,
            axial_inertia: f.axial_inertia,
            position,
        };
        match f.mode {
            BodyMode::Active => {
                let damper = FuelDamper::new(
                    f.transverse_damping,
                    f.wetted_moments.1 * f.skin_friction,
                    sat.spin_rate,
                    vec!["xi1".into(), "xi2".into()],
                )
                .map_err(lag)?;
                attach_fuel(&mut sys, &body, &damper, rotor, spin).map_err(lag)?;
            }
            _ => {
                let j = Matrix3::from_diagonal(&Vector3::new(
                    f.transverse_inertia,
                    f.transverse_inertia,
                    f.axial_inertia,
                ));
                sys.add(
                    RigidBody::new("fuel (locked)", rotor, f.mass, Vector3::from(position), j)
                        .map_err(lag)?,
                );
            }
        }
    }
    if let Some(d) = &sat.damper {
        let hinge = [0.0, 0.0, cfg.damper.hinge_height];
        match d.mode {
            BodyMode::Active => {
                let pc = PendulumConfig {
                    mass: d.mass,
                    arm_length: d.arm_length,
                    hinge_position: hinge,
                    arm_direction: [0.0, 0.0, 1.0],
                    spring: DamperSpring::Stiffness(d.stiffness),
                    damping_coefficient: d.damping_coefficient,
                };
                let pd = pc
                    .damper(sat.nutation_frequency, ["delta1", "delta2"])
                    .map_err(lag)?;
                attach_pendulum_damper(&mut sys, &pd, platform).map_err(lag)?;
            }
            _ => {
                let at = Offset::fixed(0.0, 0.0, cfg.damper.hinge_height + d.arm_length);
                sys.add(Particle::new("damper (locked)", platform, d.mass, at).map_err(lag)?);
            }
        }
    }
    sys.about_mass_centre(true);
    Ok(sys)
}

/// The flexible wings' modes and per-wing-mode damping ratios ζ when `cfg.flexible.enabled`
/// (the configuration must then be [`crate::flexible::prepared`], so that the resolved
/// satellite carries the same wing as the modes).
fn flexible_wings(cfg: &SatelliteConfig) -> Result<Option<(ArrayModes, Vec<f64>)>, StabilityError> {
    if !cfg.flexible.enabled {
        return Ok(None);
    }
    if crate::flexible::prepared(cfg)? != *cfg {
        return Err(StabilityError::Assembly(
            "with satellite.flexible enabled the rigid wing must be synced to the modes array: \
             resolve the satellite from flexible::prepared(cfg)"
                .into(),
        ));
    }
    let modes = cached_modes(&cfg.flexible)?;
    let zeta = cfg.flexible.wing_damping_ratios(&modes.wing);
    Ok(Some((modes, zeta)))
}

/// Linearizes, turning a residual nominal force into [`StabilityError::NotEquilibrium`].
fn linearize(sys: &System) -> Result<LinearSystem, StabilityError> {
    match sys.linearize() {
        Ok(l) => Ok(l),
        Err(nutate_lagrange::LagrangeError::NominalNotSolution { .. }) => {
            let l = sys.linearize_with_residual().map_err(lag)?;
            let (term, value) = l
                .residuals_above(0.0)
                .into_iter()
                .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                .unwrap_or_default();
            Err(StabilityError::NotEquilibrium {
                term: format!("generalized force on {term}"),
                value,
                reason: "the nominal motion does not satisfy the equations of motion".into(),
            })
        }
        Err(e) => Err(lag(e)),
    }
}

/// [`StabilityError::NotDecoupled`] for the largest entry linking the spin groups to the
/// rigid transverse groups.
fn check_rigid_decoupling(coupling: &CouplingReport) -> Result<(), StabilityError> {
    for spin in SPIN_GROUPS {
        for other in ["nutation", "fuel", "damper"] {
            if let Some(e) = coupling
                .entries(spin, other)
                .into_iter()
                .max_by(|a, b| a.value.abs().total_cmp(&b.value.abs()))
            {
                return Err(StabilityError::NotDecoupled {
                    term: format!("{}[{},{}]", e.matrix.symbol(), e.row, e.col),
                    value: e.value,
                });
            }
        }
    }
    Ok(())
}

/// The groups of the spin subsystem (α3, β).
const SPIN_GROUPS: [&str; 2] = ["despin", "spin"];

/// Coordinate group of the modal combinations that belong to the spin subsystem (coupled
/// only to α3, e.g. antisymmetric bending) in [`Assembled::full`]; the others keep the group
/// `appendage`.
pub const SPIN_APPENDAGE_GROUP: &str = "spin_appendage";

/// Assembles and linearizes through nutate-lagrange, checks the nominal motion and the
/// spin/transverse decoupling, and extracts the transverse model. With the flexible array the
/// per-wing modal coordinates are first changed to the symmetric/antisymmetric combinations
/// ([`crate::flexible::lagrange::combine`]); `full` is then in those coordinates, the modes
/// are split by the balance conditions as in [`crate::flexible::FlexibleModel::build`]
/// (spin-subsystem modes left out), and the transverse model has the hand model's names and
/// order: rigid transverse coordinates, then the kept combinations.
///
/// # Errors
/// [`StabilityError::NotEquilibrium`] for a residual nominal force;
/// [`StabilityError::NotDecoupled`] if the `despin`/`spin` groups couple to the transverse
/// ones, or a mode couples to both; [`StabilityError::Assembly`] for other builder failures
/// (and an unsynced flexible configuration, see [`build_system`]).
pub fn assemble(cfg: &SatelliteConfig, sat: &Satellite) -> Result<Assembled, StabilityError> {
    let sys = build_system(cfg, sat)?;
    let lin = linearize(&sys)?;
    let flexible = flexible_wings(cfg)?;
    let mut full = match &flexible {
        Some((modes, _)) => combine(&lin, modes)?,
        None => lin,
    };
    let mut coupling = full.coupling(1e-12);
    check_rigid_decoupling(&coupling)?;
    let mut picked: Vec<(usize, String, Group)> = TRANSVERSE
        .iter()
        .filter_map(|(n, g)| full.index(n).map(|i| (i, (*n).to_string(), *g)))
        .collect();
    let mut modal_decoupling = None;
    if let Some((modes, _)) = &flexible {
        let in_groups = |groups: &[&str]| -> Vec<usize> {
            (0..full.dof())
                .filter(|&i| groups.contains(&full.coordinates[i].group.as_str()))
                .collect()
        };
        let spin = in_groups(&SPIN_GROUPS);
        let rigid: Vec<usize> = picked.iter().map(|p| p.0).collect();
        let modal: Vec<usize> = combinations(modes)
            .iter()
            .map(|c| {
                full.index(&c.name)
                    .ok_or_else(|| lag(format!("no combination {}", c.name)))
            })
            .collect::<Result<_, _>>()?;
        let (split, keep) = classify(&modal_couplings(&full, &spin, &rigid, &modal))?;
        for (&i, &k) in modal.iter().zip(&keep) {
            if k {
                picked.push((i, full.coordinates[i].name.clone(), Group::Appendage));
            } else {
                // So that the builder's group report shows the split: spin-subsystem modes
                // join the despin block, the rest the transverse one.
                full.coordinates[i].group = SPIN_APPENDAGE_GROUP.into();
            }
        }
        coupling = full.coupling(1e-12);
        modal_decoupling = Some(split);
    }
    let sub = |m: &DMatrix<f64>| {
        DMatrix::from_fn(picked.len(), picked.len(), |r, c| {
            m[(picked[r].0, picked[c].0)]
        })
    };
    let transverse = MatrixModel {
        names: picked.iter().map(|p| p.1.clone()).collect(),
        groups: picked.iter().map(|p| p.2).collect(),
        mass: sub(&full.mass),
        gyroscopic: sub(&full.gyroscopic),
        damping: sub(&full.damping),
        stiffness: sub(&full.stiffness),
        circulatory: sub(&full.circulatory),
    };
    Ok(Assembled {
        full,
        coupling,
        transverse,
        modal_decoupling,
    })
}
