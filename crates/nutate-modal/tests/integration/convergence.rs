//! A uniform Euler–Bernoulli cantilever discretised into N lumped masses (trapezoidal
//! weights: μh per interior node, μh/2 at the tip and on the clamp) with its exact first mode
//! shape sampled at the nodes: m_1, P_1, H_1 and E_1 converge to the continuum integrals at
//! the trapezoidal rule's rate h².

use nalgebra::Vector3;
use nutate_modal::{Node, NodeMode, NodeTable, Reduction};

/// β₁L of the first cantilever mode (root of 1 + cos βL cosh βL = 0).
const BETA_L: f64 = 1.875_104_068_711_961;
const LENGTH: f64 = 2.0; // m
const MU: f64 = 3.0; // kg/m

fn sigma() -> f64 {
    (BETA_L.cosh() + BETA_L.cos()) / (BETA_L.sinh() + BETA_L.sin())
}

/// φ(x) = cosh βx − cos βx − σ(sinh βx − sin βx), normalised so that ∫₀ᴸ φ² dx = L.
fn phi(x: f64) -> f64 {
    let b = BETA_L / LENGTH * x;
    b.cosh() - b.cos() - sigma() * (b.sinh() - b.sin())
}

/// Continuum integrals of φ (Blevins, *Formulas for Natural Frequency and Mode Shape*,
/// Table 8-1 normalisation): ∫φ² dx = L, ∫φ dx = 2σL/β₁L, ∫xφ dx = 2L²/(β₁L)².
fn exact() -> (f64, f64, f64) {
    (
        MU * LENGTH,
        MU * 2.0 * sigma() * LENGTH / BETA_L,
        MU * 2.0 * LENGTH * LENGTH / (BETA_L * BETA_L),
    )
}

fn table(n: usize) -> NodeTable {
    let h = LENGTH / n as f64;
    let nodes: Vec<Node> = (0..=n)
        .map(|k| Node {
            id: k.to_string(),
            position: Vector3::new(k as f64 * h, 0.0, 0.0),
            mass: if k == 0 || k == n {
                MU * h / 2.0
            } else {
                MU * h
            },
            rotary_inertia: None,
        })
        .collect();
    let translation = nodes
        .iter()
        .map(|nd| Vector3::new(0.0, 0.0, phi(nd.position.x)))
        .collect();
    NodeTable {
        modes: vec![NodeMode {
            name: "bending1".into(),
            frequency: 1.0,
            translation,
            rotation: vec![Vector3::zeros(); n + 1],
        }],
        nodes,
    }
}

#[test]
fn lumped_cantilever_integrals_converge_at_second_order() {
    let (m_ex, p_ex, x_ex) = exact();
    let sizes = [10, 20, 40, 80, 160, 320];
    let errors: Vec<[f64; 4]> = sizes
        .iter()
        .map(|&n| {
            let d = table(n).modal_data("beam", Reduction::default()).unwrap();
            let mode = &d.modes[0];
            let e = d.spin_integrals.as_ref().unwrap().shape_moments[0];
            // r × φ = (x,0,0) × (0,0,φ) = (0, −xφ, 0); E = Σ m r φᵀ has only the (x, z) entry.
            assert_eq!(mode.momentum.x.to_bits(), 0.0_f64.to_bits());
            assert_eq!(mode.angular_momentum.z.to_bits(), 0.0_f64.to_bits());
            [
                (mode.modal_mass - m_ex).abs() / m_ex,
                (mode.momentum.z - p_ex).abs() / p_ex,
                (mode.angular_momentum.y + x_ex).abs() / x_ex,
                (e[(0, 2)] - x_ex).abs() / x_ex,
            ]
        })
        .collect();
    for (n, e) in sizes.iter().zip(&errors) {
        eprintln!(
            "N = {n:4}: relative errors m_1 {:.3e}, P_z {:.3e}, H_y {:.3e}, E_xz {:.3e}",
            e[0], e[1], e[2], e[3]
        );
    }
    for w in errors.windows(2) {
        for q in 0..4 {
            let order = (w[0][q] / w[1][q]).log2();
            eprintln!("  observed order ({q}): {order:.4}");
            // The trapezoidal rule on a smooth integrand: error c h² + O(h⁴), so halving h
            // divides it by 4 up to O(h²) relative corrections (≤ 1 % at N ≥ 10).
            assert!((order - 2.0).abs() < 0.05, "quantity {q}: order {order}");
        }
    }
    assert!(errors.last().unwrap().iter().all(|e| *e < 1e-4));
}
