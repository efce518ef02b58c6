//! The lumped rotary inertia, checked by a second method: a node of mass m and central
//! inertia J is replaced by six point masses m/6 at ±a_k q_k along its principal axes q_k
//! (2·(m/6)·a_k² = s_k, the principal second moments s = ½ tr J − I_k), which have the same
//! mass, first moment and inertia, and move rigidly with the node: φ + θ × ρ. Every integral
//! of the two tables must agree; and ∂J/∂η_i = 2 tr(E_i)𝟙 − E_i − E_iᵀ (the identity of
//! `nutate_core::SpinIntegrals`) must match a central difference of the deformed inertia.

use crate::discrete::{Rng, chain, modes, random_stiffness};
use nalgebra::{Matrix3, Rotation3, Vector3};
use nutate_modal::{Node, NodeMode, NodeTable, Reduction};

fn expand(t: &NodeTable) -> NodeTable {
    let mut nodes = Vec::new();
    let mut offsets = Vec::new(); // (source node, ρ)
    for (k, n) in t.nodes.iter().enumerate() {
        let Some(j) = n.rotary_inertia else {
            nodes.push(Node {
                rotary_inertia: None,
                ..n.clone()
            });
            offsets.push((k, Vector3::zeros()));
            continue;
        };
        let e = j.symmetric_eigen();
        let tr = e.eigenvalues.sum();
        for axis in 0..3 {
            let s = 0.5 * tr - e.eigenvalues[axis];
            let a = (3.0 * s / n.mass).sqrt();
            for sign in [1.0, -1.0] {
                let rho = e.eigenvectors.column(axis) * (sign * a);
                nodes.push(Node {
                    id: format!("{}:{axis}{sign}", n.id),
                    position: n.position + rho,
                    mass: n.mass / 6.0,
                    rotary_inertia: None,
                });
                offsets.push((k, rho));
            }
        }
    }
    let modes = t
        .modes
        .iter()
        .map(|m| NodeMode {
            name: m.name.clone(),
            frequency: m.frequency,
            translation: offsets
                .iter()
                .map(|(k, rho)| m.translation[*k] + m.rotation[*k].cross(rho))
                .collect(),
            rotation: vec![Vector3::zeros(); offsets.len()],
        })
        .collect();
    NodeTable { nodes, modes }
}

fn table() -> NodeTable {
    let mut rng = Rng(5);
    let nodes = chain(3, true, &mut rng);
    let k = random_stiffness(18, &mut rng);
    modes(nodes, &k, Some(6))
}

/// |a − b| relative to the scale of the quantity; the two sums differ by rounding only
/// (≈ 30 terms of a few ulps), so 1e-12 relative is ample and still catches a missing J θ
/// or S [θ×] term, which is ~1e-2 of the total here.
fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-12 * scale
}

#[test]
fn rotary_inertia_equals_its_point_mass_expansion() {
    let t = table();
    let a = t.modal_data("a", Reduction::default()).unwrap();
    let b = expand(&t).modal_data("b", Reduction::default()).unwrap();
    let sm = a.mass;
    let sj = a.inertia.abs().max();
    assert!(close(a.mass, b.mass, sm));
    assert!((a.first_moment - b.first_moment).abs().max() <= 1e-12 * sm);
    assert!((a.inertia - b.inertia).abs().max() <= 1e-12 * sj);
    let (sa, sb) = (a.spin_integrals.unwrap(), b.spin_integrals.unwrap());
    let mut rotary_share: f64 = 0.0;
    for (i, (ma, mb)) in a.modes.iter().zip(&b.modes).enumerate() {
        assert!(close(ma.modal_mass, mb.modal_mass, 1.0), "{i}");
        assert!((ma.momentum - mb.momentum).abs().max() <= 1e-12 * sm.sqrt());
        assert!(
            (ma.angular_momentum - mb.angular_momentum).abs().max() <= 1e-12 * sj.sqrt() * 10.0
        );
        assert!((sa.shape_moments[i] - sb.shape_moments[i]).abs().max() <= 1e-11);
        // How much of H the J θ term carries (so the test is not vacuous).
        let jtheta: Vector3<f64> = t
            .nodes
            .iter()
            .zip(&t.modes[i].rotation)
            .map(|(n, th)| n.rotary_inertia.unwrap() * th)
            .sum();
        rotary_share = rotary_share.max(jtheta.norm() / ma.angular_momentum.norm());
    }
    for (fa, fb) in sa.shape_products.iter().zip(&sb.shape_products) {
        assert!((fa - fb).abs().max() <= 1e-11);
    }
    eprintln!("largest share of |H_i| from J theta: {rotary_share:.3e}");
    assert!(rotary_share > 1e-3);
}

fn deformed_inertia(t: &NodeTable, i: usize, eta: f64) -> Matrix3<f64> {
    let m = &t.modes[i];
    let nodes = t
        .nodes
        .iter()
        .zip(m.translation.iter().zip(&m.rotation))
        .map(|(n, (phi, th))| {
            let r = Rotation3::new(th * eta).into_inner();
            Node {
                position: n.position + phi * eta,
                rotary_inertia: n.rotary_inertia.map(|j| r * j * r.transpose()),
                ..n.clone()
            }
        })
        .collect();
    NodeTable {
        nodes,
        modes: vec![],
    }
    .rigid_properties()
    .2
}

#[test]
fn shape_moments_give_the_rate_of_change_of_the_inertia() {
    let t = table();
    let d = t.modal_data("a", Reduction::default()).unwrap();
    let si = d.spin_integrals.unwrap();
    let h = 1e-4;
    for i in 0..t.modes.len() {
        let e = si.shape_moments[i];
        let want = Matrix3::identity() * (2.0 * e.trace()) - e - e.transpose();
        let fd = (deformed_inertia(&t, i, h) - deformed_inertia(&t, i, -h)) / (2.0 * h);
        // Central difference: error O(h²)·|∂³J| ≈ 1e-8 relative here, rounding
        // ε|J|/h ≈ 1e-12; 1e-6 of |J| separates that from a missing term (≈1e-2).
        let err = (fd - want).abs().max() / d.inertia.abs().max();
        assert!(err < 1e-6, "mode {i}: {err:e}");
    }
}
