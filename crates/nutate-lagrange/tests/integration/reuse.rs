//! Reusing recorded expansions: the equations of a rebuilt model equal a fresh build's bit for
//! bit whatever changed, and only the changed components are expanded again.

use nutate_lagrange::example::DualSpinExample;
use nutate_lagrange::{ExpansionCache, LinearSystem};
use proptest::prelude::*;

fn fresh(ex: &DualSpinExample) -> LinearSystem {
    ex.build().unwrap().linearize().unwrap()
}

fn reusing(ex: &DualSpinExample, cache: &mut ExpansionCache) -> LinearSystem {
    ex.build().unwrap().linearize_reusing(cache).unwrap()
}

/// One parameter of the example scaled by `k`: a damper, rotor, fuel or platform parameter
/// (one or two components each) or the spin rate (every frame). A body's moments are scaled
/// together so that they stay a valid inertia.
fn vary(ex: &mut DualSpinExample, which: usize, k: f64) {
    match which {
        0 => ex.damper_coefficient *= k,
        1 => ex.damper_mass *= k,
        2 => ex.rotor_inertia.iter_mut().for_each(|i| *i *= k),
        3 => ex.fuel_damping *= k,
        4 => ex.platform_inertia.iter_mut().for_each(|i| *i *= k),
        _ => ex.spin_rate *= k,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// A sequence of rebuilds with random parameter changes through one cache gives exactly
    /// (assert_eq!, no tolerance) the equations of fresh builds: the recorded contributions are
    /// summed in the same order, so there is no rounding to allow for.
    #[test]
    fn rebuilt_models_equal_fresh_builds_bit_for_bit(
        steps in prop::collection::vec((0usize..6, 0.5..2.0f64), 1..5),
    ) {
        let mut ex = DualSpinExample::default();
        let mut cache = ExpansionCache::new();
        prop_assert_eq!(reusing(&ex, &mut cache), fresh(&ex));
        for (which, k) in steps {
            vary(&mut ex, which, k);
            prop_assert_eq!(reusing(&ex, &mut cache), fresh(&ex));
        }
    }
}

/// Changing the damper coefficient re-expands the two viscous dampers of the damper's tilts
/// (two of the example's components) and nothing else; changing the spin rate changes every frame and re-expands everything.
#[test]
fn only_changed_components_are_expanded_again() {
    let mut ex = DualSpinExample::default();
    let components = ex.build().unwrap().component_names().len();
    let mut cache = ExpansionCache::new();
    reusing(&ex, &mut cache);
    // A linearization may expand an instant twice (the time-independence attempt, then the
    // general path): the second time is already a reuse.
    let (first, again) = (cache.expanded(), cache.reused());
    assert_eq!(first % components, 0, "every component at every instant");
    assert_eq!(again % components, 0);
    let instants = first / components;
    let visits = (first + again) / components;

    ex.damper_coefficient *= 3.0;
    reusing(&ex, &mut cache);
    assert_eq!(
        cache.expanded() - first,
        2 * instants,
        "two dampers, once per instant"
    );
    assert_eq!(cache.reused() - again, visits * components - 2 * instants);

    ex.spin_rate *= 1.1;
    let before = cache.expanded();
    reusing(&ex, &mut cache);
    assert_eq!(cache.expanded() - before, instants * components);
}
