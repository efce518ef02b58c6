//! Criterion benches of the flexible-wing (hybrid-coordinate) satellite: the mode-shape
//! computation of one wing, one build + eigen-analysis of the (2,2,1) model by either
//! assembly, and the Fig. 6 boundary set at the report's resolution (figures in
//! docs/flexible.md).
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use nutate_core::Assembler;
use nutate_modes::Wing;
use nutate_reproduce::series::flexible::{Fig6Options, fig6};
use nutate_spacecraft::{
    AssemblyKind, ComponentAssembly, FlexibleConfig, ModeCounts, ReferenceAssembly,
    SatelliteConfig, Spacecraft,
};
use nutate_stability::{Family, Solver, analyze_model};
use std::hint::black_box;

fn flexible_221() -> Spacecraft {
    let mut d = Spacecraft::default();
    d.satellite.flexible = FlexibleConfig::new(ModeCounts::new(2, 2, 1), 0.0);
    d
}

fn eigen_221(c: &mut Criterion) {
    let desc = flexible_221();
    let sat = desc.resolve().expect("satellite");
    c.bench_function("flexible_modes_221", |b| {
        b.iter(|| black_box(Wing::compute(black_box(&desc.array), [2, 2, 1]).expect("modes")))
    });
    c.bench_function("flexible_build_and_eigen_221", |b| {
        b.iter(|| {
            let t = ReferenceAssembly.assemble(black_box(&sat)).expect("model");
            black_box(analyze_model(&sat, &t, Solver::Auto).expect("eigen"))
        })
    });
}

/// The same (2,2,1) model through the main path: the nutate-lagrange component assembly
/// (platform, rotor, fuel, damper, two modal-appendage wings with modal damping), linearized,
/// changed to wing combinations, split, then the same eigen-analysis.
fn lagrange_eigen_221(c: &mut Criterion) {
    let sat = flexible_221().resolve().expect("satellite");
    c.bench_function("flexible_lagrange_build_and_eigen_221", |b| {
        b.iter(|| {
            let t = ComponentAssembly
                .assemble(black_box(&sat))
                .expect("assembly");
            black_box(analyze_model(&sat, &t, Solver::Auto).expect("eigen"))
        })
    });
}

/// A sweep point through the builder: the (2,2,1) model re-assembled after the inertia ratio
/// changed (alternating between two values, so every iteration re-expands the rotor and the
/// parts that follow R) with the unchanged components' expansions taken from the family's
/// records, then the same eigen-analysis.
fn lagrange_reassemble_221(c: &mut Criterion) {
    let family = Family::new(&flexible_221(), AssemblyKind::Lagrange).expect("family");
    let members: Vec<_> = [0.8, 0.9]
        .iter()
        .map(|&r| family.satellite(Some(r), None).expect("member"))
        .collect();
    let mut k = 0;
    c.bench_function(
        "flexible_lagrange_reassemble_and_eigen_221_new_ratio",
        |b| {
            b.iter(|| {
                k += 1;
                let sat = &members[k % 2];
                let t = family.model(black_box(sat)).expect("assembly");
                black_box(analyze_model(sat, &t, Solver::Auto).expect("eigen"))
            })
        },
    );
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

criterion_group!(
    benches,
    eigen_221,
    lagrange_eigen_221,
    lagrange_reassemble_221,
    fig6_set
);
criterion_main!(benches);
