//! The two flexible wings as `nutate-lagrange` components, for the component assembly of the
//! satellite ([`crate::assembly`], the main path): each wing is a [`ModalAppendage`] (rigid
//! wing + fixed-base modes from `nutate-modes`) on a wing frame at its root, with its
//! structural damping as a `nutate-damping` [`ModalDamper`]. The modal coordinates are per
//! wing, `wing_a.<class><index>` and `wing_b.<class><index>` (group `appendage`), the paper's
//! ε_a, ε_b, μ_a, μ_b, ν_a, ν_b. [`combine`] changes them, in the linearized equations, to the
//! symmetric/antisymmetric combinations of [`super::wing`]
//! (η_a = (η_s + η_n)/√2, η_b = s_c (η_s − η_n)/√2), an orthonormal congruence, and
//! `modal_couplings` reads off the entries that decide the balance conditions.

use super::wing::{
    Symmetry, combination_name, lagrange_wing, mirror_sign, wing_frame_def, wing_mode_name,
};
use super::{ArrayModes, ModalCouplings};
use crate::config::ArrayMountConfig;
use crate::error::StabilityError;
use nalgebra::DMatrix;
use nutate_damping::{ModalDamper, attach_dissipator};
use nutate_lagrange::components::ModalAppendage;
use nutate_lagrange::{Coordinate, FrameId, LinearSystem, MatrixKind, QuadraticForm, System};
use nutate_modes::ModeClass;
use std::f64::consts::FRAC_1_SQRT_2;

/// The two wings' component names (a on +a1, b on −a1).
pub const WINGS: [&str; 2] = ["wing_a", "wing_b"];

/// Coordinate group of the modal coordinates (per wing and combined).
pub const APPENDAGE_GROUP: &str = "appendage";

fn lag(e: impl std::fmt::Display) -> StabilityError {
    StabilityError::Assembly(format!("flexible wings: {e}"))
}

/// Adds both wings to `sys` on the platform frame `platform` (whose origin is the rotor mass
/// centre, axes the platform's). The caller must leave the wings out of its rigid bodies.
///
/// # Errors
/// [`StabilityError::Assembly`] for a builder failure (duplicate names, invalid data).
pub fn add_wings(
    sys: &mut System,
    platform: FrameId,
    mount: &ArrayMountConfig,
    modes: &ArrayModes,
) -> Result<(), StabilityError> {
    for (name, positive) in [(WINGS[0], true), (WINGS[1], false)] {
        let frame = sys
            .add_frame(wing_frame_def(name, platform, mount, positive))
            .map_err(lag)?;
        let app = ModalAppendage::new(
            sys,
            name,
            APPENDAGE_GROUP,
            frame,
            lagrange_wing(&modes.array, &modes.wing),
        )
        .map_err(lag)?;
        sys.add(app);
    }
    Ok(())
}

/// The per-wing coordinate name of wing mode (`class`, `index`) on `wing` (as
/// [`ModalAppendage`] names it from [`lagrange_wing`]'s mode names), e.g. `wing_a.bending1`.
#[must_use]
pub fn wing_coordinate(wing: &str, class: ModeClass, index: usize) -> String {
    format!("{wing}.{}", wing_mode_name(class, index))
}

/// Structural damping of both wings: Q_η = −2 ζ_i ω_i m_i η̇_i on every per-wing coordinate,
/// ζ_i = `damping_ratios[i]` (fraction of critical) for wing mode i of `modes.wing` on both
/// wings, as a `nutate-damping` [`ModalDamper`] attached to `sys` (after [`add_wings`]).
/// Equal ζ on both wings keeps the damping diagonal in the combinations.
///
/// # Errors
/// [`StabilityError::InvalidParameter`] for a wrong number of ratios;
/// [`StabilityError::Assembly`] for invalid ratios or missing wing coordinates.
pub fn add_wing_damping(
    sys: &mut System,
    modes: &ArrayModes,
    damping_ratios: &[f64],
) -> Result<(), StabilityError> {
    if damping_ratios.len() != modes.wing.len() {
        return Err(crate::error::invalid(
            "modal damping ratios",
            damping_ratios.len() as f64,
            &format!("need one per wing mode ({})", modes.wing.len()),
        ));
    }
    let mut names = Vec::new();
    let (mut masses, mut freqs, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
    for wing in WINGS {
        for (m, &z) in modes.wing.iter().zip(damping_ratios) {
            names.push(wing_coordinate(wing, m.class, m.index));
            masses.push(m.modal_mass);
            freqs.push(m.frequency_rad_s);
            ratios.push(z);
        }
    }
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let damper = ModalDamper::new(&refs, &masses, &freqs, &ratios)
        .map_err(|e| StabilityError::Assembly(format!("wing structural damping: {e}")))?;
    attach_dissipator(sys, "wing structural damping", &damper).map_err(lag)?;
    Ok(())
}

/// One symmetric or antisymmetric combination of a wing mode and the per-wing coordinates it
/// is made of: η_a = w_a η + …, η_b = w_b η + … (w = (1/√2, ±s_c/√2)).
#[derive(Debug, Clone, PartialEq)]
pub struct Combination {
    /// The combination's coordinate name, as [`super::satellite_modes`] names it
    /// (`eps1_sym`, `mu2_anti`, …).
    pub name: String,
    /// Mode class.
    pub class: ModeClass,
    /// 1-based index within the class.
    pub index: usize,
    /// Which combination.
    pub symmetry: Symmetry,
    /// The per-wing coordinates (wing a, wing b).
    pub wing_coordinates: [String; 2],
    /// Their weights (w_a, w_b): the column of the orthonormal change of coordinates.
    pub weights: [f64; 2],
}

/// The combinations of every wing mode, in the order of [`super::satellite_modes`] (per wing
/// mode: symmetric, antisymmetric).
#[must_use]
pub fn combinations(modes: &ArrayModes) -> Vec<Combination> {
    let mut out = Vec::with_capacity(2 * modes.wing.len());
    for m in &modes.wing {
        let s = mirror_sign(m.class);
        for (symmetry, sign) in [(Symmetry::Symmetric, s), (Symmetry::Antisymmetric, -s)] {
            out.push(Combination {
                name: combination_name(m.class, m.index, symmetry),
                class: m.class,
                index: m.index,
                symmetry,
                wing_coordinates: WINGS.map(|w| wing_coordinate(w, m.class, m.index)),
                weights: [FRAC_1_SQRT_2, sign * FRAC_1_SQRT_2],
            });
        }
    }
    out
}

/// Tᵀ A T for a square matrix.
fn congruence(t: &DMatrix<f64>, a: &DMatrix<f64>) -> DMatrix<f64> {
    t.transpose() * a * t
}

fn transform_form(b: &DMatrix<f64>, f: &QuadraticForm) -> QuadraticForm {
    QuadraticForm {
        constant: f.constant,
        gradient: b.transpose() * &f.gradient,
        hessian: congruence(b, &f.hessian),
    }
}

/// The linear system in combination coordinates: every coordinate that is not a per-wing
/// modal coordinate keeps its place and name; the per-wing coordinates are replaced, at the
/// end and in the order of [`combinations`], by the combinations (group
/// [`APPENDAGE_GROUP`]). q_old = T q_new with T orthonormal, so M, G, D, K, H and the energies'
/// Hessians transform by congruence (Tᵀ X T) and the nominal force by Tᵀ.
///
/// # Errors
/// [`StabilityError::Assembly`] if a per-wing coordinate of `modes` is missing from `lin`.
pub fn combine(lin: &LinearSystem, modes: &ArrayModes) -> Result<LinearSystem, StabilityError> {
    let combos = combinations(modes);
    let n = lin.dof();
    let find = |name: &str| {
        lin.index(name)
            .ok_or_else(|| lag(format!("the linear system has no coordinate {name}")))
    };
    let mut per_wing = vec![false; n];
    let mut cols = Vec::with_capacity(combos.len());
    for c in &combos {
        let (a, b) = (find(&c.wing_coordinates[0])?, find(&c.wing_coordinates[1])?);
        per_wing[a] = true;
        per_wing[b] = true;
        cols.push([a, b]);
    }
    let kept: Vec<usize> = (0..n).filter(|&i| !per_wing[i]).collect();
    if kept.len() + combos.len() != n {
        return Err(lag(format!(
            "{} per-wing coordinates for {} combinations",
            n - kept.len(),
            combos.len()
        )));
    }
    let mut t = DMatrix::zeros(n, n);
    for (k, &i) in kept.iter().enumerate() {
        t[(i, k)] = 1.0;
    }
    for (k, (c, rows)) in combos.iter().zip(&cols).enumerate() {
        let col = kept.len() + k;
        t[(rows[0], col)] = c.weights[0];
        t[(rows[1], col)] = c.weights[1];
    }
    let mut b = DMatrix::zeros(2 * n, 2 * n);
    b.view_mut((0, 0), (n, n)).copy_from(&t);
    b.view_mut((n, n), (n, n)).copy_from(&t);
    let coordinates = kept
        .iter()
        .map(|&i| lin.coordinates[i].clone())
        .chain(combos.iter().map(|c| Coordinate {
            name: c.name.clone(),
            group: APPENDAGE_GROUP.into(),
            nominal: 0.0,
        }))
        .collect();
    Ok(LinearSystem {
        coordinates,
        mass: congruence(&t, &lin.mass),
        gyroscopic: congruence(&t, &lin.gyroscopic),
        damping: congruence(&t, &lin.damping),
        stiffness: congruence(&t, &lin.stiffness),
        circulatory: congruence(&t, &lin.circulatory),
        nominal_force: t.transpose() * &lin.nominal_force,
        kinetic: transform_form(&b, &lin.kinetic),
        potential: transform_form(&b, &lin.potential),
        dissipation: transform_form(&b, &lin.dissipation),
        time: lin.time,
    })
}

/// The entry of largest magnitude (signed) among M, G, D, K, H at (`row`, `col`) or
/// (`col`, `row`).
fn largest(sys: &LinearSystem, row: usize, col: usize) -> f64 {
    MatrixKind::ALL
        .iter()
        .flat_map(|&k| {
            let m = sys.matrix(k);
            [m[(row, col)], m[(col, row)]]
        })
        .fold(
            0.0,
            |best: f64, v| if v.abs() > best.abs() { v } else { best },
        )
}

/// The balance-condition couplings of the modal coordinates `modal` (indices into `sys`, a
/// system in combination coordinates) with the spin-subsystem coordinates `spin` (α3, β) and
/// the rigid transverse coordinates `transverse`, read off every matrix of the linear
/// equations, for [`super::classify`].
pub(crate) fn modal_couplings(
    sys: &LinearSystem,
    spin: &[usize],
    transverse: &[usize],
    modal: &[usize],
) -> ModalCouplings {
    let strongest = |rows: &[usize], col: usize| {
        rows.iter()
            .map(|&r| largest(sys, r, col))
            .fold(
                0.0,
                |best: f64, v| if v.abs() > best.abs() { v } else { best },
            )
    };
    let nm = modal.len();
    ModalCouplings {
        names: modal
            .iter()
            .map(|&i| sys.coordinates[i].name.clone())
            .collect(),
        spin: modal.iter().map(|&i| strongest(spin, i)).collect(),
        transverse: modal
            .iter()
            .map(|&i| strongest(transverse, i).abs())
            .collect(),
        modal: DMatrix::from_fn(nm, nm, |i, j| largest(sys, modal[i], modal[j])),
        modal_mass: modal.iter().map(|&i| sys.mass[(i, i)]).collect(),
    }
}
