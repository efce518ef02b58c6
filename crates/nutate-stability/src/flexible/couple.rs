//! Adding modal coordinates to a labelled linear model (hybrid coordinates, Likins).
//!
//! For appendage modes η_i (fixed-base shapes φ_i) on a despun carrier whose attitude rates are
//! α̇1, α̇2, the second-order kinetic energy about the system mass centre is (Eq. 7)
//!
//! ```text
//! T = T_rigid + Σ_i α̇·H_i η̇_i + ½ Σ_ij (m_i δ_ij − P_i·P_j/m) η̇_i η̇_j − (1/m) Σ_j,i (∂S/∂q_j)·P_i q̇_j η̇_i
//! U = U_rigid + ½ Σ k_i η_i²,   Q_ηi = −2 ζ_i ω_i m_i η̇_i
//! ```
//!
//! with H_i = ∫(r − r_cm)×φ_i dm (about the mass centre), P_i = ∫φ_i dm, m the total mass and
//! S = Σ m r the first moment of every other moving mass (e.g. the damper particle). The
//! terms ∫(ω×r)·(ω×d) dm, ∫|ω×d|² dm, ∫(ω×d)·ḋ dm are third order for a despun array.

use super::wing::SatelliteMode;
use crate::error::{StabilityError, invalid};
use crate::model::{Group, MatrixModel};
use nalgebra::{DMatrix, Vector3};

/// A non-appendage coordinate that moves mass: `coordinate` index and ∂S/∂q (the rate of the
/// first moment of mass per unit rate, platform axes, kg·m per unit q).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassMover {
    /// Coordinate index in the model.
    pub coordinate: usize,
    /// ∂(Σ m r)/∂q (kg·m per unit q).
    pub first_moment_rate: Vector3<f64>,
}

/// The model with the modes appended (group [`Group::Appendage`]), coupled through the
/// attitude coordinates `attitude` (indices of α1, α2 in the model), with modal damping
/// coefficients `damping(i)` = 2 ζ_i ω_i m_i (N·s/m).
///
/// # Errors
/// [`StabilityError::InvalidParameter`] for a non-positive total mass, unequal lengths or a
/// bad index.
pub fn couple_modes(
    model: &MatrixModel,
    attitude: [usize; 2],
    modes: &[SatelliteMode],
    damping: &[f64],
    total_mass: f64,
    movers: &[MassMover],
) -> Result<MatrixModel, StabilityError> {
    if !(total_mass.is_finite() && total_mass > 0.0) {
        return Err(invalid("total mass", total_mass, "must be finite and > 0"));
    }
    if damping.len() != modes.len() {
        return Err(invalid(
            "modal damping coefficients",
            damping.len() as f64,
            "one per mode",
        ));
    }
    let n0 = model.dof();
    for &i in attitude.iter().chain(movers.iter().map(|m| &m.coordinate)) {
        if i >= n0 {
            return Err(invalid("coordinate index", i as f64, "outside the model"));
        }
    }
    let n = n0 + modes.len();
    let grow = |m: &DMatrix<f64>| {
        let mut g = DMatrix::zeros(n, n);
        g.view_mut((0, 0), (n0, n0)).copy_from(m);
        g
    };
    let mut names = model.names.clone();
    let mut groups = model.groups.clone();
    names.extend(modes.iter().map(|m| m.name.clone()));
    groups.extend(modes.iter().map(|_| Group::Appendage));
    let mut out = MatrixModel {
        names,
        groups,
        mass: grow(&model.mass),
        gyroscopic: grow(&model.gyroscopic),
        damping: grow(&model.damping),
        stiffness: grow(&model.stiffness),
        circulatory: grow(&model.circulatory),
    };
    for (i, mi) in modes.iter().enumerate() {
        let r = n0 + i;
        for (k, &a) in attitude.iter().enumerate() {
            out.mass[(a, r)] = mi.angular_momentum[k];
            out.mass[(r, a)] = mi.angular_momentum[k];
        }
        for mv in movers {
            let c = -mv.first_moment_rate.dot(&mi.momentum) / total_mass;
            out.mass[(mv.coordinate, r)] += c;
            out.mass[(r, mv.coordinate)] += c;
        }
        for (j, mj) in modes.iter().enumerate() {
            let diag = if i == j { mi.modal_mass } else { 0.0 };
            out.mass[(r, n0 + j)] = diag - mi.momentum.dot(&mj.momentum) / total_mass;
        }
        out.stiffness[(r, r)] = mi.modal_stiffness;
        out.damping[(r, r)] = damping[i];
    }
    Ok(out)
}
