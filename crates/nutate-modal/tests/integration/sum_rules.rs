//! The effective-mass sum rules on a discrete model whose modes are all computed (nalgebra
//! symmetric eigen): equality for the complete set, strict inequality for a truncated one,
//! and refusal of tampered participation factors, naming the rule.

use crate::discrete::{Rng, chain, modes, random_stiffness};
use nutate_modal::{ModalFileError, Reduction, SumRule, SumRuleReport, check};

/// Rounding of the eigen-solution and the sums: n ≤ 30 degrees of freedom, each product a
/// few ulps; 1e-11 relative is ~1e5 ulps, far below any physical discrepancy.
const COMPLETE_TOL: f64 = 1e-11;

#[test]
fn complete_set_carries_all_mass_and_inertia() {
    for rotary in [false, true] {
        let mut rng = Rng(42);
        let nodes = chain(4, rotary, &mut rng);
        let n = if rotary { 24 } else { 12 };
        let k = random_stiffness(n, &mut rng);
        let d = modes(nodes, &k, None)
            .modal_data("chain", Reduction::default())
            .unwrap();
        assert_eq!(d.modes.len(), n);
        let r = check(&d, "chain").unwrap();
        eprintln!(
            "complete (rotary {rotary}): translation excess {:e} kg, rotation excess {:e} kg m^2",
            r.translation_excess, r.rotation_excess
        );
        for f in r.translation_fraction {
            assert!((f - 1.0).abs() < COMPLETE_TOL, "{r:?}");
        }
        for f in r.rotation_fraction {
            assert!((f.unwrap() - 1.0).abs() < COMPLETE_TOL, "{r:?}");
        }
        assert!(r.translation_excess.abs() < COMPLETE_TOL * r.mass);
        assert!(r.rotation_excess.abs() < COMPLETE_TOL * r.inertia_max);
    }
}

#[test]
fn truncated_set_carries_strictly_less() {
    let mut rng = Rng(42);
    let nodes = chain(4, true, &mut rng);
    let k = random_stiffness(24, &mut rng);
    for keep in [1, 6, 12, 23] {
        let d = modes(nodes.clone(), &k, Some(keep))
            .modal_data("chain", Reduction::default())
            .unwrap();
        let r = check(&d, "chain").unwrap();
        eprintln!(
            "{keep:2} of 24 modes: translation {:?}, missing {:.3e}; rotation missing {:.3e}",
            r.translation_fraction, r.translation_missing, r.rotation_missing
        );
        // Dropping modes of a random stiffness (each moves mass) leaves a residual m𝟙 − Σ ≠ 0:
        // its largest eigenvalue is positive (one dropped mode: a rank-one residual).
        assert!(r.translation_missing > 1e-6, "{r:?}");
        assert!(r.rotation_missing > 1e-6, "{r:?}");
        assert!(r.translation_fraction.iter().all(|f| *f < 1.0));
    }
}

#[test]
fn a_doubled_momentum_coefficient_is_refused_naming_the_rule() {
    let mut rng = Rng(3);
    let nodes = chain(3, false, &mut rng);
    let k = random_stiffness(9, &mut rng);
    let mut d = modes(nodes, &k, None)
        .modal_data("t", Reduction::default())
        .unwrap();
    // The mode with the largest translational effective mass: doubling its P quadruples it.
    let r = SumRuleReport::of(&d);
    let i = (0..d.modes.len())
        .max_by(|&a, &b| {
            let s = |i: usize| r.modes[i].translation.iter().sum::<f64>();
            s(a).total_cmp(&s(b))
        })
        .unwrap();
    d.modes[i].momentum *= 2.0;
    // Keep the spin integrals out: the test is about the sum rule, not F's consistency.
    d.spin_integrals = None;
    let e = check(&d, "left wing").unwrap_err();
    let text = e.to_string();
    assert!(
        matches!(e, ModalFileError::SumRule { rule: SumRule::Translation, excess, .. } if excess > 0.1),
        "{e:?}"
    );
    assert!(
        text.contains("left wing") && text.contains("P_i P_i^T"),
        "{text}"
    );

    let mut d2 = modes(
        chain(3, false, &mut Rng(3)),
        &random_stiffness(9, &mut Rng(4)),
        None,
    )
    .modal_data("t", Reduction::default())
    .unwrap();
    d2.spin_integrals = None;
    for m in &mut d2.modes {
        m.angular_momentum *= 1.01;
    }
    let e = check(&d2, "boom").unwrap_err();
    assert!(
        matches!(
            e,
            ModalFileError::SumRule {
                rule: SumRule::Rotation,
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn mass_normalisation_changes_no_effective_mass() {
    let mut rng = Rng(11);
    let nodes = chain(3, true, &mut rng);
    let k = random_stiffness(18, &mut rng);
    let mut table = modes(nodes, &k, Some(7));
    // Scale the given shapes away from unit modal mass.
    for (i, m) in table.modes.iter_mut().enumerate() {
        let s = 0.3 + i as f64;
        m.translation
            .iter_mut()
            .chain(m.rotation.iter_mut())
            .for_each(|v| *v *= s);
    }
    let raw = table.modal_data("t", Reduction::default()).unwrap();
    let unit = table
        .modal_data(
            "t",
            Reduction {
                mass_normalise: true,
            },
        )
        .unwrap();
    assert!(raw.modes.iter().any(|m| (m.modal_mass - 1.0).abs() > 0.1));
    assert!(
        unit.modes
            .iter()
            .all(|m| m.modal_mass.to_bits() == 1.0_f64.to_bits())
    );
    let (a, b) = (SumRuleReport::of(&raw), SumRuleReport::of(&unit));
    for (x, y) in a.modes.iter().zip(&b.modes) {
        for k in 0..3 {
            // P²/m is invariant under φ → sφ; rounding of the two paths only.
            assert!((x.translation[k] - y.translation[k]).abs() <= 1e-13 * a.mass);
            assert!((x.rotation[k] - y.rotation[k]).abs() <= 1e-13 * a.inertia_max);
        }
    }
    check(&unit, "t").unwrap();
}
