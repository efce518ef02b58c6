//! Invariants on random node tables (random lumped masses, rotary inertias, positions and
//! stiffness; all or some of the modes): positive modal masses, tr F_ii = m_i (and the whole
//! `SpinIntegrals::validate`), effective-mass sums within the totals, equal for the complete
//! set.

use crate::discrete::{Rng, chain, dofs, modes, random_stiffness};
use nutate_modal::{Reduction, SumRuleReport, check};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn random_node_tables_obey_the_invariants(
        seed in any::<u64>(),
        n in 1usize..6,
        rotary in any::<bool>(),
        keep_fraction in 0.0f64..1.0,
        normalise in any::<bool>(),
    ) {
        let mut rng = Rng(seed);
        let nodes = chain(n, rotary, &mut rng);
        let size = dofs(&nodes).len();
        let k = random_stiffness(size, &mut rng);
        let keep = 1 + ((size - 1) as f64 * keep_fraction) as usize;
        let mut table = modes(nodes, &k, Some(keep));
        // Arbitrary shape scaling, so the modal masses are not all 1.
        for m in &mut table.modes {
            let s = 0.5 + rng.next().abs() * 3.0;
            m.translation.iter_mut().chain(m.rotation.iter_mut()).for_each(|v| *v *= s);
        }
        let d = table.modal_data("p", Reduction { mass_normalise: normalise }).unwrap();
        let si = d.spin_integrals.as_ref().unwrap();
        for (i, m) in d.modes.iter().enumerate() {
            prop_assert!(m.modal_mass > 0.0);
            // tr F_ii = m_i up to the rounding of the two sums (a few ulps per node).
            prop_assert!((si.product(i, i).trace() - m.modal_mass).abs() <= 1e-12 * m.modal_mass);
        }
        si.validate("p.spin_integrals", &d.modes).unwrap();
        let r = check(&d, "p").unwrap();
        for f in r.translation_fraction {
            prop_assert!(f <= 1.0 + 1e-12);
        }
        for f in r.rotation_fraction.into_iter().flatten() {
            prop_assert!(f <= 1.0 + 1e-12);
        }
        let complete = keep == size;
        if complete {
            prop_assert!(r.translation_missing.abs() < 1e-10 && r.rotation_missing.abs() < 1e-10, "{r:?}");
        } else {
            prop_assert!(r.translation_missing >= -1e-12 && r.rotation_missing >= -1e-12);
        }
        // The effective masses of the modes add up to the report's sums.
        let sum: f64 = r.modes.iter().map(|m| m.translation[2]).sum();
        prop_assert!((sum / r.mass - r.translation_fraction[2]).abs() < 1e-12);
        let again = SumRuleReport::of(&d);
        prop_assert_eq!(again, r);
    }
}
