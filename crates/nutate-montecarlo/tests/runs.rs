//! Runs on the paper's satellite: zero-width distributions reproduce the deterministic
//! analysis, results depend on (seed, index) alone, and the estimated probability of
//! instability brackets one known exactly from the c_d boundary.

mod common;

use nutate_montecarlo::{
    InvalidSamples, MonteCarloConfig, MonteCarloError, Plan, SamplePlan, Uncertain, merge,
    no_progress, summarize,
};
use nutate_spacecraft::{AssemblyKind, Spacecraft};
use nutate_stability::boundary::{BoundaryOptions, cd_band};
use nutate_stability::{AnalysisOptions, analyze};

const CD: &str = "satellite.damper.damping_coefficient";

fn config(parameters: Vec<Uncertain>) -> MonteCarloConfig {
    MonteCarloConfig {
        parameters,
        ..MonteCarloConfig::default()
    }
}

#[test]
fn zero_width_distributions_reproduce_the_deterministic_analysis() {
    let base = Spacecraft::default();
    let cfg = config(vec![
        Uncertain::normal(CD, None, 0.0),
        Uncertain::uniform("satellite.spin_rate", 7.65, 7.65),
        Uncertain::log_normal("satellite.fuel.viscosity", None, 0.0),
    ]);
    // The hand-derived oracle, whose every build is the same function of the description:
    // bit-for-bit equality tests the sampling machinery alone (the default component
    // assembly re-evaluates recorded maps, equal to rounding:
    // `samples_through_the_builder_equal_their_analyses_to_rounding`).
    let cfg = MonteCarloConfig {
        assembly: AssemblyKind::Reference,
        ..cfg
    };
    let plan = Plan::new(&base, &cfg).unwrap();
    let samples = plan.run(0, 5, &no_progress).unwrap();
    let reference = analyze(
        &base,
        &AnalysisOptions {
            assembly: AssemblyKind::Reference,
            ..AnalysisOptions::default()
        },
    )
    .unwrap();
    let n = reference.nutation();
    for e in &samples.evaluations {
        // The drawn values are the configured ones to the bit, so the analysis is identical.
        assert_eq!(
            e.values,
            vec![
                base.satellite.damper.damping_coefficient,
                7.65,
                base.satellite.fuel.viscosity
            ]
        );
        let o = e.outcome.unwrap();
        assert_eq!(o.stable, reference.verdict.is_stable());
        assert_eq!(o.nutation_re.to_bits(), n.re.to_bits());
        assert_eq!(o.decay_time.to_bits(), n.decay_time.to_bits());
        assert_eq!(
            o.max_growth_rate.to_bits(),
            reference.verdict.max_growth_rate.to_bits()
        );
    }
    let s = summarize(&samples, 0.95, 10);
    assert_eq!(s.unstable, 0);
    // Constant parameters have no rank correlation.
    assert!(
        s.sensitivity
            .iter()
            .all(|x| x.spearman_growth_rate.is_none())
    );
}

fn uncertain_cd_plan(seed: u64) -> Plan {
    let base = Spacecraft::default();
    let cd = base.satellite.damper.damping_coefficient;
    let mut cfg = config(vec![
        Uncertain::log_normal(CD, Some(cd), 1.0),
        Uncertain::normal("satellite.spin_rate", None, 0.3),
    ]);
    cfg.seed = seed;
    Plan::new(&base, &cfg).unwrap()
}

#[test]
fn results_do_not_depend_on_threads_or_chunks() {
    let plan = uncertain_cd_plan(7);
    let on = |threads, start, count| common::run_on(&plan, threads, start, count);
    let one = on(1, 0, 24);
    let two = on(2, 0, 24);
    assert_eq!(one, two);
    let chunks = merge(vec![on(2, 16, 8), on(1, 0, 10), on(2, 10, 6)]).unwrap();
    assert_eq!(chunks, one);
    assert_eq!(summarize(&chunks, 0.95, 20), summarize(&one, 0.95, 20));
    // Another seed draws other values.
    let other = uncertain_cd_plan(8).run(0, 24, &no_progress).unwrap();
    assert_ne!(other.evaluations[0].values, one.evaluations[0].values);
    // A sample's values are the plan's draw for its index.
    assert_eq!(one.evaluations[5].values, plan.draws().draw(5));
}

#[test]
fn merge_refuses_foreign_chunks() {
    let a = uncertain_cd_plan(1).run(0, 2, &no_progress).unwrap();
    let b = uncertain_cd_plan(2).run(2, 2, &no_progress).unwrap();
    let e = merge(vec![a.clone(), b]).unwrap_err();
    assert!(e.to_string().contains("seeds differ"), "{e}");
    let e = merge(vec![a.clone(), a]).unwrap_err();
    assert!(e.to_string().contains("sample 0 appears twice"), "{e}");
}

/// c_d uniform on [a, b] around the stabilizing band [c_d1, c_d2] of `boundary cd`: the
/// exact probability of instability is 1 − (c_d2 − c_d1)/(b − a). With 600 samples the
/// 99 % Clopper–Pearson interval must contain it (it would miss a sampler or verdict bias of
/// a few percent: its half-width here is ≈ 0.05).
#[test]
fn interval_covers_the_probability_known_from_the_cd_band() {
    let base = Spacecraft::default();
    let band = cd_band(&base, &BoundaryOptions::default()).unwrap();
    let (lo, hi) = (band.lower.unwrap(), band.upper.unwrap());
    let (a, b) = (0.5 * lo, hi + 0.5 * (hi - lo));
    let exact = 1.0 - (hi - lo) / (b - a);
    let mut cfg = config(vec![Uncertain::uniform(CD, a, b)]);
    cfg.seed = 3;
    let plan = Plan::new(&base, &cfg).unwrap();
    let samples = plan.run(0, 600, &no_progress).unwrap();
    let s = summarize(&samples, 0.99, 30);
    assert!(
        s.clopper_pearson.contains(exact) && s.wilson.contains(exact),
        "exact {exact}, estimate {:?}, CP {:?}, Wilson {:?}",
        s.probability_unstable,
        s.clopper_pearson,
        s.wilson
    );
    // Every sample's verdict is the band's: unstable exactly outside [c_d1, c_d2] (the band
    // ends are roots to 1e-10 relative or better; no sample lands that close here).
    for e in &samples.evaluations {
        let c = e.values[0];
        let inside = c > lo && c < hi;
        assert_eq!(e.outcome.unwrap().stable, inside, "c_d = {c:e}");
    }
    // Raising c_d above the band and lowering it below both destabilise: ρ with the
    // indicator is weak, but the margin rises away from the optimum, so it is well defined.
    assert!(s.sensitivity[0].spearman_growth_rate.is_some());
}

#[test]
fn unphysical_samples_are_named_or_discarded() {
    let base = Spacecraft::default();
    let mut cfg = config(vec![Uncertain::normal(
        CD,
        None,
        10.0 * base.satellite.damper.damping_coefficient,
    )]);
    let plan = Plan::new(&base, &cfg).unwrap();
    let e = plan.run(0, 50, &no_progress).unwrap_err();
    let text = e.to_string();
    assert!(
        matches!(e, MonteCarloError::InvalidSample { .. }) && text.contains(CD),
        "{text}"
    );
    cfg.invalid_samples = InvalidSamples::Discard;
    let samples = Plan::new(&base, &cfg)
        .unwrap()
        .run(0, 50, &no_progress)
        .unwrap();
    let s = summarize(&samples, 0.95, 10);
    assert!(s.discarded > 0 && s.discarded < 50, "{}", s.discarded);
    assert_eq!(s.evaluated + s.discarded, 50);
}

#[test]
fn configuration_errors_name_the_field() {
    let base = Spacecraft::default();
    let e = Plan::new(&base, &config(vec![])).unwrap_err();
    assert!(matches!(e, MonteCarloError::NoParameters));
    let e = Plan::new(
        &base,
        &config(vec![Uncertain::normal("satellite.nope", None, 1.0)]),
    )
    .unwrap_err();
    assert!(e.to_string().contains("satellite.nope"), "{e}");
    let e = Plan::new(
        &base,
        &config(vec![Uncertain::normal(
            "satellite.rotor.inertia_ratio",
            None,
            0.1,
        )]),
    )
    .unwrap_err();
    assert!(e.to_string().contains("give mean"), "{e}");
    let e = Plan::new(&base, &config(vec![Uncertain::uniform(CD, 2.0, 1.0)])).unwrap_err();
    assert!(e.to_string().contains("parameters[0].high"), "{e}");
    let mut p = Uncertain::normal(CD, None, 1.0);
    p.low = Some(0.0);
    let e = Plan::new(&base, &config(vec![p])).unwrap_err();
    assert!(e.to_string().contains("does not apply"), "{e}");
    let plan = Plan::new(&base, &config(vec![Uncertain::normal(CD, None, 0.01)])).unwrap();
    let e = plan
        .run(0, nutate_montecarlo::MAX_SAMPLES + 1, &no_progress)
        .unwrap_err();
    assert!(matches!(e, MonteCarloError::TooManySamples { .. }), "{e}");
}

/// Keys in six sections (list entries, an optional given its centre, the wing, an integer
/// mode count that no real draw fits, a spread wide enough for unphysical samples), so that
/// every kind of sample occurs.
fn many_sections_plan(seed: u64, assembly: AssemblyKind) -> Plan {
    let base = Spacecraft::default();
    let mut cfg = config(vec![
        Uncertain::log_normal(CD, None, 1.0),
        Uncertain::normal("satellite.spin_rate", None, 2.0),
        Uncertain::normal("satellite.spin_rates.1", None, 0.5),
        Uncertain::log_normal("satellite.fuel.viscosity", None, 0.5),
        Uncertain::normal("satellite.rotor.inertia_ratio", Some(0.9), 0.2),
        Uncertain::uniform("array.length", 10.0, 20.0),
        Uncertain::normal("satellite.damper.mass", None, 0.5),
    ]);
    cfg.seed = seed;
    cfg.invalid_samples = InvalidSamples::Discard;
    cfg.assembly = assembly;
    Plan::new(&base, &cfg).unwrap()
}

#[test]
fn section_descriptions_equal_the_whole_tree_read_back() {
    // The per-sample description re-reads only the sections of the keys; the definition is
    // the whole description's JSON tree with the values set, read back. Same value, same
    // error, for every sample (valid or not).
    let plan = many_sections_plan(3, AssemblyKind::Reference);
    assert!(plan.reads_sections());
    let (mut valid, mut invalid) = (0, 0);
    for index in 0..300 {
        let values = plan.draws().draw(index);
        let fast = plan.description(&values);
        let tree = plan.description_from_tree(&values);
        assert_eq!(fast, tree, "sample {index}");
        // Field by field equality of f64 is bitwise here except for signed zeros and NaN,
        // neither of which a finite description holds; compare the JSON text as well.
        assert_eq!(
            fast.as_ref()
                .map(|d| serde_json::to_string(d).unwrap())
                .ok(),
            tree.as_ref()
                .map(|d| serde_json::to_string(d).unwrap())
                .ok()
        );
        match plan.evaluate(index).unwrap().outcome {
            Some(_) => valid += 1,
            None => invalid += 1,
        }
    }
    // Both kinds of sample occurred, so both paths were compared on both.
    assert!(
        valid > 0 && invalid > 0,
        "{valid} valid, {invalid} discarded"
    );
    // An integer field: no drawn float fits it, the same refusal on both paths.
    let base = Spacecraft::default();
    let cfg = MonteCarloConfig {
        invalid_samples: InvalidSamples::Discard,
        ..config(vec![Uncertain::normal(
            "satellite.flexible.modes.bending",
            Some(2.0),
            0.5,
        )])
    };
    let plan = Plan::new(&base, &cfg).unwrap();
    assert!(plan.reads_sections());
    let values = plan.draws().draw(0);
    let fast = plan.description(&values).unwrap_err();
    assert_eq!(fast, plan.description_from_tree(&values).unwrap_err());
    assert!(fast.to_string().contains("expected usize"), "{fast}");
    // A non-finite value cannot be stored, the same message on both paths.
    let inf = [f64::INFINITY];
    assert_eq!(
        plan.description(&inf).unwrap_err(),
        plan.description_from_tree(&inf).unwrap_err()
    );
}

/// The default assembly (the component builder, each thread re-evaluating the maps it
/// recorded) gives each sample the deterministic analysis of its description to rounding.
/// Tolerances: the re-evaluated matrices equal a fresh build's to 1e-12 of each matrix's
/// largest entry (nutate-spacecraft's `affine_rebuilds_equal_fresh_builds_to_rounding`); the
/// nutation eigenvalue is well separated (conditioning ~1), so 1e-9 relative is a
/// thousandfold margin. The largest growth rate is often the fuel's neutral co-rotating mode,
/// zero to rounding (±1e-15 s⁻¹), so it is compared absolutely, to 1e-12 s⁻¹, far below the
/// verdict's ε = 1e-9 s⁻¹.
#[test]
fn samples_through_the_builder_equal_their_analyses_to_rounding() {
    let plan = many_sections_plan(8, AssemblyKind::Lagrange);
    let samples = plan.run(0, 40, &no_progress).unwrap();
    let mut compared = 0;
    for e in &samples.evaluations {
        let Some(o) = e.outcome else { continue };
        let desc = plan.description_from_tree(&e.values).unwrap();
        let rep = analyze(&desc, &AnalysisOptions::default()).unwrap();
        let n = rep.nutation();
        assert_eq!(o.stable, rep.verdict.is_stable(), "sample {}", e.index);
        for (what, a, b) in [
            ("Re N", o.nutation_re, n.re),
            ("Im N", o.nutation_frequency, n.frequency),
            ("decay time", o.decay_time, n.decay_time),
        ] {
            assert!(
                (a - b).abs() <= 1e-9 * b.abs(),
                "sample {}: {what} {a:e} vs {b:e}",
                e.index
            );
        }
        let (g, h) = (o.max_growth_rate, rep.verdict.max_growth_rate);
        assert!(
            (g - h).abs() <= 1e-12 + 1e-9 * h.abs(),
            "sample {}: max growth {g:e} vs {h:e}",
            e.index
        );
        compared += 1;
    }
    assert!(compared > 10, "{compared}");
}

#[test]
fn sample_outcomes_equal_the_single_sample_analysis() {
    // Each sample's outcome is the deterministic analysis of its description (the whole
    // tree read back, then analysed as `analyze` does with the reference assembly), bit
    // for bit.
    let plan = many_sections_plan(8, AssemblyKind::Reference);
    let samples = plan.run(0, 60, &no_progress).unwrap();
    let options = AnalysisOptions {
        assembly: AssemblyKind::Reference,
        ..AnalysisOptions::default()
    };
    let mut compared = 0;
    for e in &samples.evaluations {
        let Some(o) = e.outcome else { continue };
        let desc = plan.description_from_tree(&e.values).unwrap();
        let rep = analyze(&desc, &options).unwrap();
        let n = rep.nutation();
        assert_eq!(o.stable, rep.verdict.is_stable());
        for (a, b) in [
            (o.max_growth_rate, rep.verdict.max_growth_rate),
            (o.nutation_re, n.re),
            (o.nutation_frequency, n.frequency),
            (o.decay_time, n.decay_time),
        ] {
            assert_eq!(a.to_bits(), b.to_bits(), "sample {}", e.index);
        }
        compared += 1;
    }
    assert!(compared > 10, "{compared}");
}
