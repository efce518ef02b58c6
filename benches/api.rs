//! Criterion benches of the work behind the Python package's calls and of the Monte Carlo:
//! the Rust side of `nutate.eigen()` (embedded configuration loaded and checked, then one
//! eigen-analysis: the binding's calls with the binding's inputs, before it converts the
//! result), its two parts, and one rigid Monte Carlo sample and a run of 1000 on the
//! machine's threads. python/bench/eigen_overhead.py times `nutate.eigen()` against
//! `python_baseline/eigen_default_config`; the difference is the binding's overhead.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use nutate::config::NutateConfig;
use nutate::montecarlo::{MonteCarloConfig, Plan, SamplePlan, Uncertain, no_progress};
use nutate::spacecraft::AssemblyKind;
use nutate::stability::Family;
use std::hint::black_box;

#[path = "common/python_baseline.rs"]
mod python_baseline;
use python_baseline::{eigen_like_python, python_default_options};

fn python_baseline(c: &mut Criterion) {
    let mut g = c.benchmark_group("python_baseline");
    g.bench_function("eigen_default_config", |b| {
        b.iter(|| black_box(eigen_like_python()))
    });
    // Its two parts: loading and checking the embedded configuration, and the analysis of
    // the checked description.
    g.bench_function("load_checked_default_config", |b| {
        b.iter(|| black_box(nutate::api::load_checked(None, &[]).unwrap()))
    });
    let desc = nutate::api::load_checked(None, &[]).unwrap().spacecraft();
    let options = python_default_options();
    g.bench_function("eigen_checked_description", |b| {
        b.iter(|| black_box(nutate::api::stability::eigen(black_box(&desc), &options).unwrap()))
    });
    g.finish();
}

/// The rigid satellite with a log-normal damper coefficient (σ of ln c_d = 1) and a normal
/// spin rate (σ = 0.3 rad/s), as in the crate's tests.
fn rigid_plan() -> Plan {
    let cfg = NutateConfig::default();
    let mc = MonteCarloConfig {
        parameters: vec![
            Uncertain::log_normal("satellite.damper.damping_coefficient", None, 1.0),
            Uncertain::normal("satellite.spin_rate", None, 0.3),
        ],
        ..MonteCarloConfig::default()
    };
    Plan::new(&cfg.spacecraft(), &mc).unwrap()
}

fn montecarlo(c: &mut Criterion) {
    let plan = rigid_plan();
    let mut g = c.benchmark_group("montecarlo_rigid");
    // The stages of one sample: the draw, the sample's description, its resolution (the
    // satellite section's check and the derived numbers), assembly and eigen-analysis.
    let values = plan.draws().draw(7);
    g.bench_function("stage_draw", |b| {
        b.iter(|| black_box(plan.draws().draw(black_box(7))))
    });
    g.bench_function("stage_description", |b| {
        b.iter(|| black_box(plan.description(black_box(&values)).unwrap()))
    });
    // The same description read back from the whole nominal tree (the definition the
    // per-section read is tested equal to).
    g.bench_function("stage_description_whole_tree", |b| {
        b.iter(|| black_box(plan.description_from_tree(black_box(&values)).unwrap()))
    });
    let family = Family::new(
        &NutateConfig::default().spacecraft(),
        AssemblyKind::Lagrange,
    )
    .unwrap();
    let desc = plan.description(&values).unwrap();
    g.bench_function("stage_resolve", |b| {
        b.iter(|| black_box(family.resolve(black_box(&desc)).unwrap()))
    });
    let sat = family.resolve(&desc).unwrap();
    g.bench_function("stage_assemble", |b| {
        b.iter(|| black_box(family.model(black_box(&sat)).unwrap()))
    });
    g.bench_function("stage_analyze", |b| {
        b.iter(|| black_box(family.analyze(black_box(&sat)).unwrap()))
    });
    let mut i = 0u64;
    g.bench_function("one_sample", |b| {
        b.iter(|| {
            i += 1;
            black_box(plan.evaluate(black_box(i)).unwrap())
        })
    });
    g.sample_size(10);
    g.bench_function("run_1000_samples_all_threads", |b| {
        b.iter(|| black_box(plan.run(0, 1000, &no_progress).unwrap()))
    });
    g.finish();
}

criterion_group!(benches, python_baseline, montecarlo);
criterion_main!(benches);
