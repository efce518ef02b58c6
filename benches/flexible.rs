//! Criterion benches of the flexible-array (hybrid-coordinate) satellite model: one
//! eigen-analysis of the (2,2,1) model (hand build and nutate-lagrange component assembly),
//! the mode-shape computation it needs, and the Fig. 6 boundary set at the paper's resolution
//! (figures in docs/flexible.md).
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use nutate_stability::SatelliteConfig;
use nutate_stability::analyze_model;
use nutate_stability::assembly::assemble;
use nutate_stability::eigen::Solver;
use nutate_stability::flexible::figures::{Fig6Options, fig6};
use nutate_stability::flexible::{
    ArrayModes, ArrayPreset, FlexibleConfig, FlexibleModel, ModeCounts, prepared, synced_config,
};
use nutate_stability::satellite::Satellite;
use std::hint::black_box;

fn eigen_221(c: &mut Criterion) {
    let flex = FlexibleConfig::new(ArrayPreset::Low, ModeCounts::new(2, 2, 1), 0.0);
    let modes = ArrayModes::new(&flex).expect("modes");
    let cfg = synced_config(&SatelliteConfig::default(), &modes.array);
    let sat = Satellite::new(&cfg).expect("satellite");
    let zeta = flex.wing_damping_ratios(&modes.wing);
    c.bench_function("flexible_modes_221", |b| {
        b.iter(|| black_box(ArrayModes::new(black_box(&flex)).expect("modes")))
    });
    c.bench_function("flexible_build_and_eigen_221", |b| {
        b.iter(|| {
            let fm = FlexibleModel::build(&cfg, &sat, &modes, &zeta).expect("model");
            black_box(analyze_model(&fm.satellite, &fm.model, &cfg, Solver::Auto).expect("eigen"))
        })
    });
}

/// The same (2,2,1) model through the main path: the nutate-lagrange component assembly
/// (platform, rotor, fuel, damper, two modal-appendage wings with modal damping), linearized,
/// changed to wing combinations, split, then the same eigen-analysis.
fn lagrange_eigen_221(c: &mut Criterion) {
    let base = SatelliteConfig {
        flexible: FlexibleConfig::new(ArrayPreset::Low, ModeCounts::new(2, 2, 1), 0.0),
        ..SatelliteConfig::default()
    };
    let cfg = prepared(&base).expect("prepared");
    let sat = Satellite::new(&cfg).expect("satellite");
    c.bench_function("flexible_lagrange_build_and_eigen_221", |b| {
        b.iter(|| {
            let asm = assemble(black_box(&cfg), &sat).expect("assembly");
            black_box(analyze_model(&sat, &asm.transverse, &cfg, Solver::Auto).expect("eigen"))
        })
    });
}

fn fig6_set(c: &mut Criterion) {
    let base = SatelliteConfig::default();
    let opts = Fig6Options::default();
    let mut g = c.benchmark_group("flexible_fig6");
    g.sample_size(10);
    g.bench_function("fig6_boundary_set", |b| {
        b.iter(|| black_box(fig6(&base, &opts).expect("fig6")))
    });
    g.finish();
}

criterion_group!(benches, eigen_221, lagrange_eigen_221, fig6_set);
criterion_main!(benches);
