//! The hand-derived rigid model (physics notes §5.2, every term re-derived in
//! `docs/stability.md`), q = (α1, α2, ξ1, ξ2, δ1, δ2) with the fuel and damper coordinates
//! present only when those bodies are active.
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

use crate::config::BodyMode;
use crate::error::StabilityError;
use crate::model::{Group, MatrixModel};
use crate::satellite::Satellite;
use nalgebra::DMatrix;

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

/// The hand-derived rigid model of a resolved satellite.
///
/// # Errors
/// [`StabilityError::NotDecoupled`] if the spin variables couple to the transverse ones.
pub fn rigid_model(sat: &Satellite) -> Result<MatrixModel, StabilityError> {
    if !sat.decoupling.decoupled {
        let (term, value) = sat
            .decoupling
            .terms
            .iter()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .cloned()
            .unwrap_or_default();
        return Err(StabilityError::NotDecoupled { term, value });
    }
    let fuel = sat.fuel.as_ref();
    let fuel_active = fuel.filter(|f| f.mode == BodyMode::Active);
    let damper_active = sat.damper.as_ref().filter(|d| d.mode == BodyMode::Active);
    let mut names = vec!["alpha1".to_string(), "alpha2".to_string()];
    let mut groups = vec![Group::Nutation, Group::Nutation];
    let xi = fuel_active.map(|_| {
        names.extend(["xi1".to_string(), "xi2".to_string()]);
        groups.extend([Group::Fuel, Group::Fuel]);
        names.len() - 2
    });
    let de = damper_active.map(|_| {
        names.extend(["delta1".to_string(), "delta2".to_string()]);
        groups.extend([Group::Damper, Group::Damper]);
        names.len() - 2
    });
    let mut m = MatrixModel::zeros(names, groups);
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
