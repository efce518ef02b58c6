//! The hand-derived model of the paper's topology (every term derived in `docs/stability.md`
//! and `docs/flexible.md`): q = (α1, α2, ξ1, ξ2, δ1, δ2) with the fuel and damper coordinates
//! present only when those bodies are active, then the wings' modal combinations in hybrid
//! coordinates ([`crate::hybrid`]). Kept as the test oracle of the component assembly and as
//! the fast path of sweeps and boundaries (the two are tested equal to rounding).
//!
//! With b = α + ξ the fuel body's absolute tilt and the damper particle at L1 e3 + b_d(δ2, −δ1, 0)
//! from the system mass centre:
//!
//! ```text
//! T = ½ α̇ᵀ J_c α̇ + ½ I_ft |ḃ|² + ½ m_d |L1 (α̇2, −α̇1) + b_d (δ̇2, −δ̇1)|² − m_d² b_d²|δ̇|²/(2m) + gyroscopic
//! M = [[J_tt, I_ft, m_d L1 b_d], [I_ft, I_ft, 0], [m_d L1 b_d, 0, m_d b_d² (1 − m_d/m)]] (2×2 blocks)
//! G = (h_r + h_f) S on αα, h_f S on αξ, ξα, ξξ     (S = [[0, 1], [−1, 0]], h = I ω_s)
//! D = D_f on ξξ, c_d b_d² on δδ;  K = k_d on δδ;  H = D_f ω_s S on ξξ   (Eq. 12)
//! ```
//!
//! J_tt is the transverse block of the whole satellite's inertia about the system mass centre
//! (fuel body inertia included, damper particle at its nominal place); it carries I12 if the
//! platform has a transverse product of inertia.

use crate::config::SatelliteConfig;
use crate::error::SpacecraftError;
use crate::groups;
use crate::satellite::Satellite;
use crate::transverse::{AssemblyKind, Transverse};
use nalgebra::DMatrix;
use nutate_core::{Coordinate, LinearModel};
use nutate_damping::BodyMode;

/// Adds `value·X` (X = 𝟙 or S) on the 2×2 block (row block `r`, column block `c`).
fn add_block(m: &mut DMatrix<f64>, r: usize, c: usize, value: f64, skew: bool) {
    if skew {
        m[(r, c + 1)] += value;
        m[(r + 1, c)] -= value;
    } else {
        m[(r, c)] += value;
        m[(r + 1, c + 1)] += value;
    }
}

/// Whether the hand-derived model covers a satellite section: the damper hinged on the spin
/// axis with its arm along +a3 (or no damper). Outside it the component assembly is the
/// only model.
///
/// # Errors
/// [`SpacecraftError::ReferenceUnsupported`] naming the first field outside the hand model.
pub fn covers(cfg: &SatelliteConfig) -> Result<(), SpacecraftError> {
    let unsupported = |field: &str, reason: &str| SpacecraftError::ReferenceUnsupported {
        field: field.into(),
        reason: reason.into(),
    };
    if cfg.damper.mode != BodyMode::Absent {
        let h = cfg.damper.hinge_position;
        let u = cfg.damper.arm_direction;
        if h[0] != 0.0 || h[1] != 0.0 {
            return Err(unsupported(
                "satellite.damper.hinge_position",
                "the damper hinge on the spin axis (x = y = 0)",
            ));
        }
        if u[0] != 0.0 || u[1] != 0.0 || u[2] <= 0.0 {
            return Err(unsupported(
                "satellite.damper.arm_direction",
                "the damper arm along +a3",
            ));
        }
    }
    Ok(())
}

/// The hand-derived rigid transverse model of a resolved satellite (wings rigid, whatever
/// `satellite.flexible` says).
///
/// # Errors
/// [`SpacecraftError::NotDecoupled`] if the spin variables couple to the transverse ones;
/// [`SpacecraftError::ReferenceUnsupported`] outside the paper's topology.
pub fn rigid_model(sat: &Satellite) -> Result<LinearModel, SpacecraftError> {
    covers(sat.config())?;
    if !sat.decoupling.decoupled {
        let (term, value) = sat
            .decoupling
            .terms
            .iter()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .cloned()
            .unwrap_or_default();
        return Err(SpacecraftError::NotDecoupled { term, value });
    }
    let fuel = sat.fuel.as_ref();
    let fuel_active = fuel.filter(|f| f.mode == BodyMode::Active);
    let damper_active = sat.damper.as_ref().filter(|d| d.mode == BodyMode::Active);
    let mut coords = vec![
        Coordinate::new("alpha1", groups::NUTATION),
        Coordinate::new("alpha2", groups::NUTATION),
    ];
    let xi = fuel_active.map(|_| {
        coords.push(Coordinate::new("xi1", groups::FUEL));
        coords.push(Coordinate::new("xi2", groups::FUEL));
        coords.len() - 2
    });
    let de = damper_active.map(|_| {
        coords.push(Coordinate::new("delta1", groups::DAMPER));
        coords.push(Coordinate::new("delta2", groups::DAMPER));
        coords.len() - 2
    });
    let mut m = LinearModel::zeros(coords);
    let w = sat.spin_rate;
    for r in 0..2 {
        for c in 0..2 {
            m.mass[(r, c)] = sat.inertia[(r, c)];
        }
    }
    let h_f = fuel.map_or(0.0, |f| f.axial_inertia * w);
    add_block(&mut m.gyroscopic, 0, 0, sat.rotor_momentum() + h_f, true);
    if let (Some(i), Some(f)) = (xi, fuel_active) {
        let it = f.transverse_inertia;
        add_block(&mut m.mass, 0, i, it, false);
        add_block(&mut m.mass, i, 0, it, false);
        add_block(&mut m.mass, i, i, it, false);
        add_block(&mut m.gyroscopic, 0, i, h_f, true);
        add_block(&mut m.gyroscopic, i, 0, h_f, true);
        add_block(&mut m.gyroscopic, i, i, h_f, true);
        add_block(&mut m.damping, i, i, f.transverse_damping, false);
        add_block(&mut m.circulatory, i, i, f.transverse_damping * w, true);
    }
    if let (Some(j), Some(d)) = (de, damper_active) {
        let (md, bd, l1) = (d.mass, d.arm_length, d.particle_lever);
        add_block(&mut m.mass, 0, j, md * l1 * bd, false);
        add_block(&mut m.mass, j, 0, md * l1 * bd, false);
        add_block(
            &mut m.mass,
            j,
            j,
            md * bd * bd * (1.0 - md / sat.total_mass),
            false,
        );
        add_block(&mut m.damping, j, j, d.damping_coefficient * bd * bd, false);
        add_block(&mut m.stiffness, j, j, d.stiffness, false);
    }
    Ok(m)
}

/// The hand-derived transverse model of a resolved satellite: [`rigid_model`], with the
/// flexible wings' transverse-subsystem modal coordinates appended when
/// `satellite.flexible.enabled` (`crate::hybrid`).
///
/// # Errors
/// As [`rigid_model`]; [`SpacecraftError::NotDecoupled`] if a mode couples both to the spin
/// axis and to the transverse variables.
pub fn transverse(sat: &Satellite) -> Result<Transverse, SpacecraftError> {
    let rigid = rigid_model(sat)?;
    match &sat.flexible {
        None => Ok(Transverse {
            model: rigid,
            modes: Vec::new(),
            modal_decoupling: None,
            builder_coupling: None,
            full: None,
            assembly: AssemblyKind::Reference,
        }),
        Some(f) => {
            let (model, modes, split) = crate::hybrid::flexible_model(sat, &rigid, f)?;
            Ok(Transverse {
                model,
                modes,
                modal_decoupling: Some(split),
                builder_coupling: None,
                full: None,
                assembly: AssemblyKind::Reference,
            })
        }
    }
}
