//! Residual flexibility (`nutate_modal::residual_flexibility`): on the FRUSA wing of
//! `nutate-modes` (20 modes per class computed, fewer kept) and on a discrete model whose
//! modes are all known, against quantities computed independently of the modal algebra:
//! the stiffness matrix's own inverse and the integrals of the residual shapes built at the
//! nodes.

use crate::discrete::{Rng, chain, dofs, mass_matrix, modes, random_stiffness};
use nalgebra::{DMatrix, Matrix6, Vector3, Vector6};
use nutate_core::ModalData;
use nutate_modal::{ModalFileError, NodeMode, NodeTable, Reduction, check, residual_flexibility};
use nutate_modes::{ArrayConfig, Wing};

/// Σ L Lᵀ/k over the modes (L = (P, H); kg-, kg m-units per N): the static flexibility of
/// the mount loads.
fn flexibility(d: &ModalData) -> Matrix6<f64> {
    d.modes
        .iter()
        .filter(|m| m.frequency > 0.0)
        .map(|m| {
            let l = Vector6::new(
                m.momentum.x,
                m.momentum.y,
                m.momentum.z,
                m.angular_momentum.x,
                m.angular_momentum.y,
                m.angular_momentum.z,
            );
            l * l.transpose() / m.modal_stiffness()
        })
        .sum()
}

/// Largest entry of |A − B| relative to the largest of |B|.
fn rel(a: &Matrix6<f64>, b: &Matrix6<f64>) -> f64 {
    (a - b).amax() / b.amax()
}

/// The first `k` modes of each class of a 20-per-class FRUSA wing (bending, twisting,
/// lateral, 20 each in that order).
fn kept_per_class(k: usize) -> Vec<usize> {
    (0..3)
        .flat_map(|c| (0..k).map(move |i| 20 * c + i))
        .collect()
}

fn frusa() -> ModalData {
    Wing::new(&ArrayConfig::table1(), [20, 20, 20])
        .unwrap()
        .modal_data()
}

/// Kept + residual modes still obey the effective-mass sum rules (they are mass-orthogonal
/// in the span of the computed modes), and their static flexibility is that of all 60
/// computed modes. Tolerance: the residual modes reproduce the truncated flexibility G on
/// its range exactly in exact arithmetic; the wing's classes decouple into ≤ 2×2 blocks
/// (bending: P_z, H_y; twisting: H_x; lateral: P_y, H_z), each summed over ≤ 59 terms and
/// inverted once, so the rounding is a few hundred ulps of the largest entry; 1e-12 is
/// ~5000 ulps. (P_x is zero for every mode: no axial mode, no residual mode along x.)
#[test]
fn frusa_residual_keeps_sum_rules_and_the_full_static_flexibility() {
    let full = frusa();
    let g_full = flexibility(&full);
    for k in 1..20 {
        let r = residual_flexibility(&full, &kept_per_class(k), "wing").unwrap();
        // Bending modes load P_z and H_y, twisting H_x, lateral P_y and H_z: five directions,
        // fewer when fewer modes of a class are truncated.
        let t = 20 - k;
        let want = t.min(2) + t.min(1) + t.min(2);
        assert_eq!(r.residual, want, "k = {k}");
        assert_eq!(r.data.modes.len(), 3 * k + want);
        check(&r.data, "wing").unwrap();
        let e = rel(&flexibility(&r.data), &g_full);
        assert!(e < 1e-12, "k = {k}: flexibility off by {e:e}");
        // Without the residual modes the kept ones miss a share of it far above that.
        let mut plain = r.data.clone();
        plain.modes.truncate(3 * k);
        let miss = rel(&flexibility(&plain), &g_full);
        eprintln!("k = {k}: plain misses {miss:e}, with residual {e:e}");
        assert!(miss > 1e3 * e.max(f64::EPSILON), "k = {k}");
        // Residual modes are stiffer than every kept mode of their class would suggest:
        // each is a Rayleigh quotient over truncated modes only, so above the lowest of them.
        for m in &r.data.modes[3 * k..] {
            let lowest_truncated = (0..3)
                .map(|c| full.modes[20 * c + k].frequency)
                .fold(f64::INFINITY, f64::min);
            assert!(m.frequency >= lowest_truncated * (1.0 - 1e-12), "{m:?}");
            approx::assert_relative_eq!(m.modal_mass, 1.0, max_relative = 1e-14);
        }
    }
}

/// With every mode kept nothing is truncated and nothing is added; truncated modes that no
/// rigid acceleration excites (participation zero) add nothing either.
#[test]
fn nothing_truncated_or_nothing_excited_adds_nothing() {
    let full = frusa();
    let all: Vec<usize> = (0..full.modes.len()).collect();
    let r = residual_flexibility(&full, &all, "wing").unwrap();
    assert_eq!(r.residual, 0);
    assert_eq!(r.data, full);
    let mut quiet = full.clone();
    for m in &mut quiet.modes[3..] {
        m.momentum = Vector3::zeros();
        m.angular_momentum = Vector3::zeros();
    }
    let r = residual_flexibility(&quiet, &[0, 1, 2], "wing").unwrap();
    assert_eq!(r.residual, 0);
    assert_eq!(r.data.modes, quiet.modes[..3]);
}

/// One truncated mode per class: the truncated flexibility has rank three and its residual
/// modes are the dropped modes themselves (same frequency, participation up to sign):
/// stiffness and mass orthogonality leave no other choice. Rounding: a 3×3 eigenproblem
/// with well-separated eigenvalues, ~1e-15; 1e-12 relative.
#[test]
fn one_truncated_mode_per_class_is_reproduced() {
    let full = frusa();
    let kept = kept_per_class(19);
    let r = residual_flexibility(&full, &kept, "wing").unwrap();
    assert_eq!(r.residual, 3);
    let mut dropped: Vec<_> = [19, 39, 59].iter().map(|&i| &full.modes[i]).collect();
    dropped.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    for (m, d) in r.data.modes[57..].iter().zip(dropped) {
        approx::assert_relative_eq!(m.frequency, d.frequency, max_relative = 1e-12);
        let s = m.momentum.dot(&d.momentum) + m.angular_momentum.dot(&d.angular_momentum);
        let s = s.signum();
        let scale = d.momentum.norm() + d.angular_momentum.norm();
        assert!(
            (m.momentum - d.momentum * s).norm() < 1e-12 * scale,
            "{m:?} vs {d:?}"
        );
        assert!((m.angular_momentum - d.angular_momentum * s).norm() < 1e-12 * scale);
    }
}

/// Bad requests are typed errors naming the entry.
#[test]
fn bad_requests_are_refused() {
    let full = frusa();
    for kept in [vec![0, 60], vec![1, 1]] {
        let e = residual_flexibility(&full, &kept, "wing").unwrap_err();
        assert!(matches!(e, ModalFileError::Residual { .. }), "{e}");
        assert!(e.to_string().contains("kept[1]"), "{e}");
    }
    let mut rigid_mode = full.clone();
    rigid_mode.modes[5].frequency = 0.0;
    let e = residual_flexibility(&rigid_mode, &[0], "wing").unwrap_err();
    assert!(e.to_string().contains(&full.modes[5].name), "{e}");
}

/// The rigid-body influence matrix R of a node model (rows: dofs; columns: unit translations
/// x, y, z and unit rotations about x, y, z of the mount).
fn rigid_influence(nodes: &[nutate_modal::Node]) -> DMatrix<f64> {
    let d = dofs(nodes);
    DMatrix::from_fn(d.len(), 6, |row, col| {
        let (k, c) = d[row];
        match (c < 3, col < 3) {
            (true, true) => f64::from(u8::from(c == col)),
            (true, false) => {
                let mut n = Vector3::zeros();
                n[col - 3] = 1.0;
                n.cross(&nodes[k].position)[c]
            }
            (false, true) => 0.0,
            (false, false) => f64::from(u8::from(c == col)),
        }
    })
}

/// The dof vector of a node-table mode.
fn dof_vector(nodes: &[nutate_modal::Node], m: &NodeMode) -> nalgebra::DVector<f64> {
    let d = dofs(nodes);
    nalgebra::DVector::from_iterator(
        d.len(),
        d.iter().map(|&(k, c)| {
            if c < 3 {
                m.translation[k][c]
            } else {
                m.rotation[k][c - 3]
            }
        }),
    )
}

/// A discrete model with rotary inertias (24 dofs, every mode known): the residual modes'
/// data from the modal algebra equal the integrals of their shapes Σ c_i φ_i built at the
/// nodes (P, H, modal mass, E, F with every kept mode and each other), their frequency the
/// shapes' Rayleigh quotient with K, and the static flexibility of kept + residual equals
/// Rᵀ M K⁻¹ M R from K itself. Tolerances: K = BᵀB + 0.1𝟙 has condition ≲ 1e3, so K⁻¹ and
/// the eigenvectors carry ~1e3 ε ≈ 1e-13 relative; sums over 24 dofs add a few ulps: 1e-9
/// relative of the largest entry leaves four orders of margin and still fails any missing
/// or mis-weighted mode (the plain truncation is off by ≥ 7e-4 here, printed).
#[test]
fn discrete_residual_modes_are_their_shapes() {
    let mut rng = Rng(7);
    let nodes = chain(4, true, &mut rng);
    let k = random_stiffness(24, &mut rng);
    let table = modes(nodes.clone(), &k, None);
    let full = table.modal_data("chain", Reduction::default()).unwrap();
    let m = mass_matrix(&nodes);
    let r6 = rigid_influence(&nodes);
    let exact = &r6.transpose() * &m * k.clone().try_inverse().unwrap() * &m * &r6;
    let exact = Matrix6::from_fn(|i, j| exact[(i, j)]);
    assert!(rel(&flexibility(&full), &exact) < 1e-9);
    for keep in [0, 2, 5, 12] {
        let kept: Vec<usize> = (0..keep).collect();
        let r = residual_flexibility(&full, &kept, "chain").unwrap();
        assert_eq!(
            r.residual, 6,
            "a general 3-D appendage: six independent loads"
        );
        check(&r.data, "chain").unwrap();
        assert!(rel(&flexibility(&r.data), &exact) < 1e-9, "keep {keep}");
        let mut plain = r.data.clone();
        plain.modes.truncate(keep);
        let miss = rel(&flexibility(&plain), &exact);
        eprintln!("keep {keep}: plain truncation misses {miss:e} of the flexibility");
        assert!(miss > 1e-6, "keep {keep}");
        // The shapes at the nodes, then their integrals by the node-table route.
        let shapes: Vec<NodeMode> = kept
            .iter()
            .map(|&i| table.modes[i].clone())
            .chain(r.combinations.iter().enumerate().map(|(j, c)| {
                NodeMode {
                    name: format!("shape{j}"),
                    frequency: r.data.modes[keep + j].frequency,
                    translation: (0..nodes.len())
                        .map(|n| (0..24).map(|i| table.modes[i].translation[n] * c[i]).sum())
                        .collect(),
                    rotation: (0..nodes.len())
                        .map(|n| (0..24).map(|i| table.modes[i].rotation[n] * c[i]).sum())
                        .collect(),
                }
            }))
            .collect();
        let built = NodeTable {
            nodes: nodes.clone(),
            modes: shapes.clone(),
        }
        .modal_data("shapes", Reduction::default())
        .unwrap();
        let si = r.data.spin_integrals.as_ref().unwrap();
        let bi = built.spin_integrals.as_ref().unwrap();
        let p_scale = full.mass.max(full.first_moment.norm());
        for (j, (a, b)) in r.data.modes.iter().zip(&built.modes).enumerate() {
            approx::assert_relative_eq!(a.modal_mass, b.modal_mass, max_relative = 1e-9);
            assert!((a.momentum - b.momentum).norm() < 1e-9 * p_scale, "{j}");
            assert!((a.angular_momentum - b.angular_momentum).norm() < 1e-9 * p_scale);
            assert!((si.shape_moments[j] - bi.shape_moments[j]).amax() < 1e-9 * p_scale);
            let phi = dof_vector(&nodes, &shapes[j]);
            let rayleigh = (phi.transpose() * &k * &phi)[0] / (phi.transpose() * &m * &phi)[0];
            approx::assert_relative_eq!(a.frequency, rayleigh.sqrt(), max_relative = 1e-9);
        }
        let f_scale = si
            .shape_products
            .iter()
            .map(|f| f.amax())
            .fold(0.0, f64::max);
        for (a, b) in si.shape_products.iter().zip(&bi.shape_products) {
            assert!((a - b).amax() < 1e-9 * f_scale);
        }
    }
}
