//! Residual flexibility: the static correction of truncated modes as extra modes in modal
//! space (the modal-truncation augmentation of J. M. Dickens, J. M. Nakagawa and
//! M. J. Wittbrodt, "A critique of mode acceleration and modal truncation augmentation
//! methods for modal response analysis", Computers & Structures 62 (1997); the static
//! correction / mode-acceleration idea of R. R. Craig and A. J. Kurdila, *Fundamentals of
//! Structural Dynamics*, 2nd ed., Wiley 2006, on mode acceleration and modal truncation
//! vectors).
//!
//! A fixed-base mode i with modal mass m_i, stiffness k_i = m_i ω_i² and participation
//! L_i = (P_i, H_i) is driven by the mount's rigid acceleration (a, α) through the load
//! −(P_i·a + H_i·α) = −L_iᵀ (a, α). Well below its frequency it responds quasi-statically,
//! η_i = −L_iᵀ(a, α)/k_i, so the truncated modes i ∉ kept respond to the six unit loads e_r
//! with the six Ritz vectors ψ_r = Σ_{i∉kept} φ_i L_{i,r}/k_i, which lie in their span.
//! Every integral of a combination ψ = Σ c_i φ_i follows from the modes' own data by mass
//! and stiffness orthogonality: participation Σ c_i L_i, modal mass Σ c_i² m_i, stiffness
//! Σ c_i² k_i, E_ψ = Σ c_i E_i, F_ψψ' = Σ c_i c'_j F_ij. The ψ_r are made mass- and
//! stiffness-orthogonal (the generalized symmetric eigenproblem of their 6×6 stiffness and
//! mass matrices), dependent directions are dropped ([`RANK_TOL`]), and the result is
//! appended to the kept modes as ordinary modes: a Rayleigh–Ritz basis of the kept modes
//! plus the static response of the others, so any model built on it stays a standard
//! Lagrangian one. The static flexibility Σ L Lᵀ/k of kept + residual modes equals that of
//! all modes given (the residual modes' stiffness matrix is the truncated modes' flexibility
//! G = Σ_{i∉kept} L_i L_iᵀ/k_i, which their participation reproduces exactly on the range of
//! G), and the sum rules still hold (the set stays mass-orthogonal within the span of the
//! given modes, so Bessel's inequality applies).

use crate::error::ModalFileError;
use nalgebra::{DMatrix, Matrix3, SymmetricEigen, Vector6};
use nutate_core::{AppendageMode, ModalData, SpinIntegrals};

/// Relative size (of the largest eigenvalue of the truncated modes' flexibility, in units
/// where a translation is weighed by the appendage's mass and a rotation by its largest
/// principal moment about the mount) below which a load direction counts as carrying no
/// flexibility and gives no residual mode. The flexibility is a sum of n squares computed to
/// ~n·ε ≈ 1e-14 relative of its largest eigenvalue for n ≲ 100 modes, so an eigenvalue of
/// 1e-8 is far above rounding; the residual mode of a direction that small would have its
/// shape determined to only ~ε/1e-8 ≈ 1e-8, and dropping it changes the static flexibility
/// by at most 1e-8 of its largest value, negligible against the correction itself.
pub const RANK_TOL: f64 = 1e-8;

/// Kept modes followed by the residual modes of the truncated ones.
#[derive(Debug, Clone, PartialEq)]
pub struct ResidualFlexibility {
    /// The augmented data: the rigid part unchanged, the kept modes in the order asked for,
    /// then the residual modes by increasing frequency (unit modal mass, 1 kg per unit η²,
    /// named `residual1`, `residual2`, … with `_` appended on a clash with a kept name).
    pub data: ModalData,
    /// Number of residual modes appended (0..=6).
    pub residual: usize,
    /// For each residual mode, its coefficients c_i on the given modes (zero on the kept
    /// ones): the shape is Σ c_i φ_i (dimensionless ratios of the modes' η units).
    pub combinations: Vec<Vec<f64>>,
}

fn participation(m: &AppendageMode) -> Vector6<f64> {
    Vector6::new(
        m.momentum.x,
        m.momentum.y,
        m.momentum.z,
        m.angular_momentum.x,
        m.angular_momentum.y,
        m.angular_momentum.z,
    )
}

fn residual_error(appendage: &str, mode: String, value: f64, problem: &str) -> ModalFileError {
    ModalFileError::Residual {
        appendage: appendage.into(),
        mode,
        value,
        problem: problem.into(),
    }
}

/// The modes of `full` listed in `kept` (indices into `full.modes`, in that order) followed
/// by the residual modes of all the others (see the module documentation). With nothing
/// truncated, or truncated modes that carry no participation, no mode is added.
///
/// # Errors
/// [`ModalFileError::Residual`] for an index out of range or repeated, or a truncated mode
/// with participation but zero frequency (no static response); [`ModalFileError::Invalid`]
/// if `full` fails [`ModalData::validate`].
pub fn residual_flexibility(
    full: &ModalData,
    kept: &[usize],
    appendage: &str,
) -> Result<ResidualFlexibility, ModalFileError> {
    full.validate(appendage)
        .map_err(|source| ModalFileError::Invalid {
            appendage: appendage.into(),
            source,
        })?;
    let n = full.modes.len();
    let plain = retained_modes(full, kept, appendage)?;
    let truncated: Vec<usize> = (0..n).filter(|i| !kept.contains(i)).collect();
    let loads: Vec<Vector6<f64>> = full.modes.iter().map(participation).collect();
    for &i in &truncated {
        let m = &full.modes[i];
        if m.frequency == 0.0 && loads[i] != Vector6::zeros() {
            return Err(residual_error(
                appendage,
                m.name.clone(),
                m.frequency,
                "a truncated mode with participation needs a frequency > 0 (a zero-frequency \
                 mode has no static response): keep it",
            ));
        }
    }
    let combinations = residual_combinations(full, &truncated, &loads);
    let mut modes = plain.modes;
    for (j, c) in combinations.iter().enumerate() {
        let mut name = format!("residual{}", j + 1);
        while modes.iter().any(|m| m.name == name) {
            name.push('_');
        }
        modes.push(combined_mode(full, c, name));
    }
    let spin_integrals = full
        .spin_integrals
        .as_ref()
        .map(|si| combined_spin_integrals(si, n, kept, &combinations));
    let data = ModalData {
        mass: full.mass,
        first_moment: full.first_moment,
        inertia: full.inertia,
        modes,
        spin_integrals,
    };
    data.validate(appendage)
        .map_err(|source| ModalFileError::Invalid {
            appendage: appendage.into(),
            source,
        })?;
    Ok(ResidualFlexibility {
        data,
        residual: combinations.len(),
        combinations,
    })
}

/// The modes of `full` listed in `kept` (indices, in that order) with their spin integrals:
/// the plain truncation that [`residual_flexibility`] corrects.
///
/// # Errors
/// As [`residual_flexibility`] for a bad index.
pub fn retained_modes(
    full: &ModalData,
    kept: &[usize],
    appendage: &str,
) -> Result<ModalData, ModalFileError> {
    let n = full.modes.len();
    for (j, &i) in kept.iter().enumerate() {
        if i >= n || kept[..j].contains(&i) {
            return Err(residual_error(
                appendage,
                format!("kept[{j}]"),
                i as f64,
                &format!("a kept mode must be an index below {n}, listed once"),
            ));
        }
    }
    Ok(ModalData {
        modes: kept.iter().map(|&i| full.modes[i].clone()).collect(),
        spin_integrals: full
            .spin_integrals
            .as_ref()
            .map(|si| combined_spin_integrals(si, n, kept, &[])),
        ..full.clone()
    })
}

/// The coefficients (over all of `full`'s modes) of the orthogonalized, unit-modal-mass
/// residual modes, by increasing frequency.
fn residual_combinations(
    full: &ModalData,
    truncated: &[usize],
    loads: &[Vector6<f64>],
) -> Vec<Vec<f64>> {
    let n = full.modes.len();
    // Weigh translations by the mass and rotations by the largest principal moment, so that
    // the six load directions compare in one unit (effective-mass fractions per stiffness).
    let j_max = full.inertia.symmetric_eigen().eigenvalues.max();
    let w_t = 1.0 / full.mass.sqrt();
    let w_r = if j_max > 0.0 { 1.0 / j_max.sqrt() } else { 0.0 };
    let weights = Vector6::new(w_t, w_t, w_t, w_r, w_r, w_r);
    let stiffness = |i: usize| full.modes[i].modal_stiffness();
    let mut g = nalgebra::Matrix6::<f64>::zeros();
    for &i in truncated.iter().filter(|&&i| stiffness(i) > 0.0) {
        let l = loads[i].component_mul(&weights);
        g += l * l.transpose() / stiffness(i);
    }
    let eig = SymmetricEigen::new(g);
    let g_max = eig.eigenvalues.max();
    if g_max.is_nan() || g_max <= 0.0 {
        return Vec::new();
    }
    // The independent load directions v_j (weighted units) and their static responses
    // c_{j,i} = L_iᵀ W v_j / k_i: stiffness matrix diag(g_j), mass matrix below.
    let dirs: Vec<(f64, Vector6<f64>)> = (0..6)
        .filter(|&j| eig.eigenvalues[j] > RANK_TOL * g_max)
        .map(|j| {
            (
                eig.eigenvalues[j],
                eig.eigenvectors.column(j).component_mul(&weights),
            )
        })
        .collect();
    let q = dirs.len();
    let response = DMatrix::from_fn(q, n, |j, i| {
        if truncated.contains(&i) && stiffness(i) > 0.0 {
            loads[i].dot(&dirs[j].1) / stiffness(i)
        } else {
            0.0
        }
    });
    // Scaled by 1/√g_j the stiffness matrix is the identity; the eigenvectors z of the
    // scaled mass matrix (eigenvalue μ = 1/ω²) give orthogonal modes.
    let scaled = DMatrix::from_fn(q, n, |j, i| response[(j, i)] / dirs[j].0.sqrt());
    let masses = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
        n,
        full.modes.iter().map(|m| m.modal_mass),
    ));
    let m_b = &scaled * &masses * scaled.transpose();
    let m_b = (&m_b + m_b.transpose()) * 0.5;
    let e = m_b.symmetric_eigen();
    let mut order: Vec<usize> = (0..q).collect();
    // Increasing frequency: decreasing μ.
    order.sort_by(|&a, &b| e.eigenvalues[b].total_cmp(&e.eigenvalues[a]));
    order
        .into_iter()
        .filter(|&j| e.eigenvalues[j] > 0.0)
        .map(|j| {
            let c = scaled.transpose() * e.eigenvectors.column(j);
            let mass: f64 = c
                .iter()
                .zip(&full.modes)
                .map(|(c, m)| c * c * m.modal_mass)
                .sum();
            // Unit modal mass; the sign makes the largest coefficient positive.
            let big = c
                .iter()
                .copied()
                .fold(0.0_f64, |a, x| if x.abs() > a.abs() { x } else { a });
            let s = big.signum() / mass.sqrt();
            c.iter().map(|x| x * s).collect()
        })
        .collect()
}

/// The mode Σ c_i φ_i from the given modes' data.
fn combined_mode(full: &ModalData, c: &[f64], name: String) -> AppendageMode {
    let mut momentum = nalgebra::Vector3::zeros();
    let mut angular_momentum = nalgebra::Vector3::zeros();
    let (mut mass, mut stiffness) = (0.0, 0.0);
    for (ci, m) in c.iter().zip(&full.modes) {
        momentum += m.momentum * *ci;
        angular_momentum += m.angular_momentum * *ci;
        mass += ci * ci * m.modal_mass;
        stiffness += ci * ci * m.modal_stiffness();
    }
    AppendageMode {
        name,
        frequency: (stiffness / mass).sqrt(),
        modal_mass: mass,
        momentum,
        angular_momentum,
    }
}

/// E and F of the kept modes and the combinations: E_ψ = Σ c_i E_i, F_ab = Σ_ij a_i b_j F_ij.
fn combined_spin_integrals(
    si: &SpinIntegrals,
    n: usize,
    kept: &[usize],
    combinations: &[Vec<f64>],
) -> SpinIntegrals {
    let unit = |i: usize| {
        let mut v = vec![0.0; n];
        v[i] = 1.0;
        v
    };
    let all: Vec<Vec<f64>> = kept
        .iter()
        .map(|&i| unit(i))
        .chain(combinations.iter().cloned())
        .collect();
    let nonzero = |w: &[f64]| -> Vec<(usize, f64)> {
        w.iter()
            .enumerate()
            .filter(|(_, x)| **x != 0.0)
            .map(|(i, x)| (i, *x))
            .collect()
    };
    let sparse: Vec<Vec<(usize, f64)>> = all.iter().map(|w| nonzero(w)).collect();
    let shape_moments = sparse
        .iter()
        .map(|w| {
            w.iter().fold(Matrix3::zeros(), |acc, (i, c)| {
                acc + si.shape_moments[*i] * *c
            })
        })
        .collect();
    let mut shape_products = Vec::with_capacity(all.len() * all.len());
    for a in &sparse {
        for b in &sparse {
            let mut f = Matrix3::zeros();
            for (i, ca) in a {
                for (j, cb) in b {
                    f += si.product(*i, *j) * (ca * cb);
                }
            }
            shape_products.push(f);
        }
    }
    SpinIntegrals {
        shape_moments,
        shape_products,
    }
}
