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

/// A component whose energy is k·s for a "shape" s = (a q)² that depends on `a` only: it
/// shares s through `Context::shared` and counts how often s is computed.
struct Shaped {
    q: nutate_lagrange::CoordId,
    a: f64,
    k: f64,
    made: std::sync::Arc<std::sync::atomic::AtomicUsize>,
}

impl nutate_lagrange::Component for Shaped {
    fn name(&self) -> &str {
        "shaped"
    }

    fn contribute(
        &self,
        ctx: &nutate_lagrange::Context<'_>,
        out: &mut nutate_lagrange::Contribution,
    ) -> Result<(), nutate_lagrange::LagrangeError> {
        let key = nutate_lagrange::CacheKey::new("shape")
            .with(&self.q)
            .with(&self.a);
        let s = ctx.shared(&key, || {
            self.made.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
            let d = ctx.q(self.q)?.scale(self.a);
            Ok(&d * &d)
        })?;
        out.add_potential(s.scale(self.k));
        Ok(())
    }

    fn cache_key(&self) -> Option<nutate_lagrange::CacheKey> {
        Some(
            nutate_lagrange::CacheKey::new("Shaped")
                .with(&self.q)
                .with(&self.a)
                .with(&self.k),
        )
    }
}

fn shaped(
    a: f64,
    k: f64,
    made: &std::sync::Arc<std::sync::atomic::AtomicUsize>,
) -> nutate_lagrange::System {
    let mut sys = nutate_lagrange::System::new();
    let q = sys.add_coordinate("q", "demo").unwrap();
    sys.add(nutate_lagrange::components::CoordinateInertia::new(q, 2.0).unwrap());
    sys.add(Shaped {
        q,
        a,
        k,
        made: std::sync::Arc::clone(made),
    });
    sys
}

/// A shared part is computed once per instant for a new k (a hit: same shape key), again for
/// a new a (a miss: another key, also for zeros of either sign); every rebuild equals a fresh
/// build bit for bit; a fresh build always computes it.
#[test]
fn shared_parts_hit_for_the_same_key_and_miss_for_another() {
    use std::sync::atomic::Ordering::SeqCst;
    let made = std::sync::Arc::default();
    let count = |m: &std::sync::Arc<std::sync::atomic::AtomicUsize>| m.load(SeqCst);
    let mut cache = ExpansionCache::new();
    let first = shaped(1.0, 3.0, &made)
        .linearize_reusing(&mut cache)
        .unwrap();
    let instants = count(&made);
    assert!(instants > 0);
    assert_eq!(first, shaped(1.0, 3.0, &made).linearize().unwrap());
    let after_fresh = count(&made);
    assert_eq!(
        after_fresh,
        2 * instants,
        "a fresh build computes the shape"
    );

    let again = shaped(1.0, 5.0, &made)
        .linearize_reusing(&mut cache)
        .unwrap();
    assert_eq!(count(&made), after_fresh, "a new k reuses the shape");
    assert_eq!(again, shaped(1.0, 5.0, &made).linearize().unwrap());
    assert!((again.stiffness[(0, 0)] - 10.0).abs() < 1e-12);

    for a in [0.0, -0.0, 2.0] {
        let before = count(&made);
        let lin = shaped(a, 5.0, &made).linearize_reusing(&mut cache).unwrap();
        assert_eq!(
            count(&made),
            before + instants,
            "a = {a:?} is another shape"
        );
        assert_eq!(lin, shaped(a, 5.0, &made).linearize().unwrap());
    }
}

/// The model key tells frames apart by the bits of their numbers: a fixed angle of −0 instead
/// of 0 re-expands everything, the same model again re-expands nothing.
#[test]
fn the_model_key_compares_numbers_by_their_bits() {
    use nutate_lagrange::components::RigidBody;
    use nutate_lagrange::{Angle, Axis, FrameDef};
    let build = |angle: f64| {
        let mut sys = nutate_lagrange::System::new();
        let a = sys.add_coordinate("a", "attitude").unwrap();
        let tilt = sys
            .add_frame(FrameDef::new("tilt", None).rotate(Axis::One, Angle::Fixed(angle)))
            .unwrap();
        let body = sys
            .add_frame(FrameDef::new("body", Some(tilt)).rotate(Axis::Three, Angle::Coordinate(a)))
            .unwrap();
        let inertia = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(1.0, 2.0, 2.5));
        sys.add(RigidBody::new("body", body, 3.0, nalgebra::Vector3::zeros(), inertia).unwrap());
        sys
    };
    let mut cache = ExpansionCache::new();
    build(0.0).linearize_reusing(&mut cache).unwrap();
    let expanded = cache.expanded();
    build(0.0).linearize_reusing(&mut cache).unwrap();
    assert_eq!(cache.expanded(), expanded, "the same model is reused");
    let lin = build(-0.0).linearize_reusing(&mut cache).unwrap();
    assert_eq!(cache.expanded(), 2 * expanded, "−0 is another model");
    assert_eq!(lin, build(-0.0).linearize().unwrap());
}

/// The largest entry-by-entry difference of the matrices and nominal forces of two linear
/// systems, relative to the largest entry of each matrix.
fn relative_difference(a: &LinearSystem, b: &LinearSystem) -> f64 {
    use nutate_lagrange::MatrixKind;
    let mut worst: f64 = 0.0;
    for kind in MatrixKind::ALL {
        let (x, y) = (a.model.matrix(kind), b.model.matrix(kind));
        worst = worst.max((x - y).amax() / y.amax().max(f64::MIN_POSITIVE));
    }
    let f = (&a.nominal_force - &b.nominal_force).amax();
    worst.max(f / b.mass.amax())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Rebuilds summed from recorded linear maps (`linearize_affine`) equal fresh builds to
    /// rounding whatever changed, and the same model gives the same bits whatever was visited
    /// before. Damper, rotor, fuel and platform parameters are linear coefficients (a
    /// platform's principal moments are; its mass and the damper mass are not, and re-record);
    /// a new spin rate is a new structure.
    ///
    /// Tolerance: each coefficient is a sum of a few dozen products added in another order
    /// than the fresh build's, a rounding of ~1e-15 of its matrix's largest entry; 1e-12 leaves
    /// a thousandfold margin and fails on any physical difference (a coefficient entering
    /// nonlinearly is off by O(1)).
    #[test]
    fn affine_rebuilds_equal_fresh_builds_to_rounding(
        steps in prop::collection::vec((0usize..6, 0.5..2.0f64), 1..5),
    ) {
        let mut ex = DualSpinExample::default();
        let mut cache = ExpansionCache::new();
        let affine = |ex: &DualSpinExample, cache: &mut ExpansionCache| {
            ex.build().unwrap().linearize_affine(cache).unwrap()
        };
        let first = affine(&ex, &mut cache);
        prop_assert!(relative_difference(&first, &fresh(&ex)) <= 1e-12);
        for (which, k) in steps {
            vary(&mut ex, which, k);
            let lin = affine(&ex, &mut cache);
            prop_assert!(relative_difference(&lin, &fresh(&ex)) <= 1e-12);
            let mut other = ExpansionCache::new();
            prop_assert_eq!(&lin, &affine(&ex, &mut other), "independent of the history");
        }
    }
}

/// A damper-coefficient change is summed from the maps with no expansion; a component that
/// declares a coefficient it does not enter linearly is caught where the maps are recorded,
/// and its structure is linearized through the expansion record instead.
#[test]
fn a_broken_linearity_promise_falls_back_to_expanding() {
    use nutate_lagrange::{
        Component, Context, Contribution, LagrangeError, LinearCoefficients, Part,
    };
    let mut ex = DualSpinExample::default();
    let mut cache = ExpansionCache::new();
    ex.build().unwrap().linearize_affine(&mut cache).unwrap();
    let expanded = cache.expanded();
    ex.damper_coefficient *= 3.0;
    let lin = ex.build().unwrap().linearize_affine(&mut cache).unwrap();
    assert_eq!(cache.expanded(), expanded, "nothing expanded");
    assert_eq!(cache.re_evaluated(), 2);
    assert!(relative_difference(&lin, &fresh(&ex)) <= 1e-12);

    /// U = ½ k² q², declared linear in k.
    struct Squared {
        q: nutate_lagrange::CoordId,
        k: f64,
    }
    impl Component for Squared {
        fn name(&self) -> &str {
            "squared"
        }
        fn contribute(
            &self,
            ctx: &Context<'_>,
            out: &mut Contribution,
        ) -> Result<(), LagrangeError> {
            let q = ctx.q(self.q)?;
            out.add_potential((&q * &q).scale(0.5 * self.k * self.k));
            Ok(())
        }
        fn cache_key(&self) -> Option<nutate_lagrange::CacheKey> {
            Some(
                nutate_lagrange::CacheKey::new("Squared")
                    .with(&self.q)
                    .with(&self.k),
            )
        }
        fn linear_coefficients(&self) -> Option<LinearCoefficients> {
            Some(LinearCoefficients {
                structure: nutate_lagrange::CacheKey::new("Squared").with(&self.q),
                values: vec![self.k],
            })
        }
        fn contribute_part(
            &self,
            part: Part,
            ctx: &Context<'_>,
            out: &mut Contribution,
        ) -> Result<(), LagrangeError> {
            if part == Part::Unit(0) {
                let q = ctx.q(self.q)?;
                out.add_potential((&q * &q).scale(0.5));
            }
            Ok(())
        }
    }
    let build = |k: f64| {
        let mut sys = nutate_lagrange::System::new();
        let q = sys.add_coordinate("q", "demo").unwrap();
        sys.add(nutate_lagrange::components::CoordinateInertia::new(q, 2.0).unwrap());
        sys.add(Squared { q, k });
        sys
    };
    let mut cache = ExpansionCache::new();
    for k in [3.0, 5.0] {
        let lin = build(k).linearize_affine(&mut cache).unwrap();
        assert_eq!(lin, build(k).linearize().unwrap(), "k = {k}");
        assert!((lin.stiffness[(0, 0)] - k * k).abs() <= 1e-12 * k * k);
    }
    // CoordinateInertia is linear too, but the structure's maps were refused as a whole.
    assert_eq!(cache.re_evaluated(), 0);
}
