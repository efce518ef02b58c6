//! Runs on a `[vehicle]` description: zero-width distributions reproduce the deterministic
//! vehicle analysis bit for bit, results depend on (seed, index) alone although each worker
//! keeps its own expansion cache, and the probability of instability of the paper's
//! satellite written as a vehicle is bracketed by the one known exactly from the c_d band of
//! the hand-derived model (a second method).

mod common;

use nutate_montecarlo::{
    InvalidSamples, MonteCarloConfig, MonteCarloError, SamplePlan, Uncertain, VehiclePlan, merge,
    no_progress, summarize,
};
use nutate_spacecraft::{Spacecraft, Vehicle};
use nutate_stability::boundary::{BoundaryOptions, cd_band};
use nutate_stability::{VehicleOptions, analyze_vehicle};

const CD: &str = "vehicle.dampers.0.pendulum.damping_coefficient";

fn config(parameters: Vec<Uncertain>, seed: u64) -> MonteCarloConfig {
    MonteCarloConfig {
        parameters,
        seed,
        ..MonteCarloConfig::default()
    }
}

/// The paper's default satellite (rigid wings) as a general description.
fn paper_vehicle() -> Vehicle {
    Vehicle::from_satellite(&Spacecraft::default().resolve().unwrap()).unwrap()
}

fn cd(v: &Vehicle) -> f64 {
    v.dampers[0].pendulum.damping_coefficient
}

#[test]
fn zero_width_distributions_reproduce_the_vehicle_analysis() {
    let v = paper_vehicle();
    let spin = v.rotors[0].spin_rate;
    let cfg = config(
        vec![
            Uncertain::normal(CD, None, 0.0),
            Uncertain::uniform("vehicle.rotors.0.spin_rate", spin, spin),
            Uncertain::log_normal("vehicle.bus.mass", None, 0.0),
        ],
        1,
    );
    let plan = VehiclePlan::new(&v, &cfg, VehicleOptions::default()).unwrap();
    let reference = analyze_vehicle(&v, &VehicleOptions::default()).unwrap();
    let n = reference.nutation();
    let nominal = plan.nominal().unwrap();
    let samples = plan.run(0, 4, &no_progress).unwrap();
    for o in samples
        .evaluations
        .iter()
        .map(|e| e.outcome.unwrap())
        .chain([nominal])
    {
        // The drawn values are the configured ones to the bit (JSON round trips f64 exactly),
        // and the cache re-evaluates recorded linear maps: the fresh analysis to rounding.
        // Tolerances as for the paper's satellite (runs.rs): matrices to 1e-12 of their
        // largest entry, a well-separated nutation eigenvalue to 1e-9 relative, the largest
        // growth rate (often a neutral mode, zero to rounding) to 1e-12 s⁻¹ absolute.
        assert_eq!(o.stable, reference.verdict.is_stable());
        for (a, b) in [
            (o.nutation_re, n.re),
            (o.nutation_frequency, n.frequency),
            (o.decay_time, n.decay_time),
        ] {
            assert!((a - b).abs() <= 1e-9 * b.abs(), "{a:e} vs {b:e}");
        }
        let (g, h) = (o.max_growth_rate, reference.verdict.max_growth_rate);
        assert!((g - h).abs() <= 1e-12 + 1e-9 * h.abs(), "{g:e} vs {h:e}");
    }
    assert_eq!(
        samples.evaluations[2].values,
        vec![cd(&v), spin, v.bus.mass]
    );
}

#[test]
fn results_do_not_depend_on_threads_chunks_or_caches() {
    let v = paper_vehicle();
    let cfg = config(
        vec![
            Uncertain::log_normal(CD, None, 1.0),
            Uncertain::normal("vehicle.rotors.0.spin_rate", None, 0.3),
        ],
        7,
    );
    let plan = VehiclePlan::new(&v, &cfg, VehicleOptions::default()).unwrap();
    let on = |threads, start, count| common::run_on(&plan, threads, start, count);
    let one = on(1, 0, 12);
    assert_eq!(one, on(2, 0, 12));
    assert_eq!(merge(vec![on(2, 8, 4), on(1, 0, 8)]).unwrap(), one);
    // One sample alone, with a fresh cache, is the same sample.
    assert_eq!(plan.evaluate(5).unwrap(), one.evaluations[5]);
    assert_eq!(one.evaluations[5].values, plan.draws().draw(5));
    // Through the trait object the command line uses.
    let dynamic: &dyn SamplePlan = &plan;
    assert_eq!(dynamic.run(0, 12, &no_progress).unwrap(), one);
}

/// c_d uniform on [a, b] around the band [c_d1, c_d2] of the hand-derived model's
/// `boundary cd`: the exact probability of instability is 1 − (c_d2 − c_d1)/(b − a). The
/// vehicle's samples go through the component builder, the band through the paper's own
/// equations; the vehicle reproduces the band to ≤ 1e-8 relative, so no sample's verdict
/// can differ unless it lands that close to an end. With 300 samples the 99 %
/// Clopper–Pearson interval (half-width ≈ 0.07) must contain the exact value.
#[test]
fn interval_covers_the_probability_known_from_the_paper_band() {
    let band = cd_band(&Spacecraft::default(), &BoundaryOptions::default()).unwrap();
    let (lo, hi) = (band.lower.unwrap(), band.upper.unwrap());
    let (a, b) = (0.5 * lo, hi + 0.5 * (hi - lo));
    let exact = 1.0 - (hi - lo) / (b - a);
    let cfg = config(vec![Uncertain::uniform(CD, a, b)], 3);
    let plan = VehiclePlan::new(&paper_vehicle(), &cfg, VehicleOptions::default()).unwrap();
    let samples = plan.run(0, 300, &no_progress).unwrap();
    let s = summarize(&samples, 0.99, 20);
    assert!(
        s.clopper_pearson.contains(exact),
        "exact {exact}, estimate {:?}, CP {:?}",
        s.probability_unstable,
        s.clopper_pearson
    );
    for e in &samples.evaluations {
        let c = e.values[0];
        let near_an_end = ((c - lo) / lo).abs() < 1e-6 || ((c - hi) / hi).abs() < 1e-6;
        if !near_an_end {
            assert_eq!(e.outcome.unwrap().stable, c > lo && c < hi, "c_d = {c:e}");
        }
    }
}

#[test]
fn unphysical_samples_name_the_field_or_are_discarded() {
    let v = paper_vehicle();
    // A mass spread of 100 % of the damper's mass: some samples are negative.
    let m = v.dampers[0].pendulum.mass;
    let mut cfg = config(
        vec![Uncertain::normal(
            "vehicle.dampers.0.pendulum.mass",
            None,
            m,
        )],
        2,
    );
    let plan = VehiclePlan::new(&v, &cfg, VehicleOptions::default()).unwrap();
    let e = plan.run(0, 40, &no_progress).unwrap_err();
    let text = format!("{e}: {}", std::error::Error::source(&e).unwrap());
    assert!(
        matches!(e, MonteCarloError::InvalidSample { .. })
            && text.contains("vehicle.dampers[0]")
            && text.contains("mass"),
        "{text}"
    );
    cfg.invalid_samples = InvalidSamples::Discard;
    let samples = VehiclePlan::new(&v, &cfg, VehicleOptions::default())
        .unwrap()
        .run(0, 40, &no_progress)
        .unwrap();
    let s = summarize(&samples, 0.95, 10);
    assert!(s.discarded > 0 && s.discarded < 40, "{}", s.discarded);
}

#[test]
fn keys_must_be_in_the_vehicle() {
    let v = paper_vehicle();
    let opts = VehicleOptions::default();
    let e = VehiclePlan::new(
        &v,
        &config(
            vec![Uncertain::normal("satellite.damper.mass", None, 0.1)],
            1,
        ),
        opts,
    )
    .unwrap_err();
    assert!(e.to_string().contains("\"vehicle.\""), "{e}");
    let e = VehiclePlan::new(
        &v,
        &config(
            vec![Uncertain::normal(
                "vehicle.dampers.3.pendulum.mass",
                None,
                0.1,
            )],
            1,
        ),
        opts,
    )
    .unwrap_err();
    assert!(e.to_string().contains("out of range"), "{e}");
    let e = VehiclePlan::new(
        &v,
        &config(vec![Uncertain::normal("vehicle.name", None, 0.1)], 1),
        opts,
    )
    .unwrap_err();
    assert!(e.to_string().contains("not a number"), "{e}");
}
