//! Criterion benches of the rigid dual-spin stability analysis: one eigen-analysis by either
//! assembly, the eigen-solvers on the same 10×10 state matrix, one c_d boundary to 1e-8
//! relative, and the full Fig. 5 set (3 spin rates × 100 inertia ratios) on one core, by the
//! hand model and through the component builder.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use nutate_core::Assembler;
use nutate_reproduce::series::rigid::{fig5, fig5_by};
use nutate_spacecraft::config::PAPER_SPIN_RATES;
use nutate_spacecraft::{AssemblyKind, ReferenceAssembly, Spacecraft};
use nutate_stability::analysis::state_space;
use nutate_stability::boundary::{BoundaryOptions, cd_band};
use nutate_stability::eigen::{Solver, eigenpairs, eigenvalues};
use nutate_stability::sweep::{linspace, no_progress};
use nutate_stability::{AnalysisOptions, analyze};
use std::hint::black_box;

fn state_matrix() -> nalgebra::DMatrix<f64> {
    let sat = Spacecraft::default().resolve().unwrap();
    state_space(&ReferenceAssembly.assemble(&sat).unwrap().model)
        .unwrap()
        .a
}

fn eigen(c: &mut Criterion) {
    faer::set_global_parallelism(faer::Par::Seq);
    let desc = Spacecraft::default();
    let a = state_matrix();
    let with = |assembly| AnalysisOptions {
        assembly,
        solver: Solver::Auto,
    };
    let mut g = c.benchmark_group("rigid_eigen");
    g.bench_function("analyze_reference_model", |b| {
        b.iter(|| black_box(analyze(black_box(&desc), &with(AssemblyKind::Reference)).unwrap()))
    });
    g.bench_function("analyze_lagrange_assembly", |b| {
        b.iter(|| black_box(analyze(black_box(&desc), &with(AssemblyKind::Lagrange)).unwrap()))
    });
    g.bench_function("values_nutate", |b| {
        b.iter(|| black_box(eigenvalues(black_box(&a), Solver::Nutate).unwrap()))
    });
    g.bench_function("values_faer", |b| {
        b.iter(|| black_box(eigenvalues(black_box(&a), Solver::Faer).unwrap()))
    });
    g.bench_function("pairs_nutate_schur_vectors", |b| {
        b.iter(|| black_box(eigenpairs(black_box(&a), Solver::Nutate, 1e-9).unwrap()))
    });
    g.bench_function("pairs_faer", |b| {
        b.iter(|| black_box(eigenpairs(black_box(&a), Solver::Faer, 1e-9).unwrap()))
    });
    g.finish();
}

fn boundaries(c: &mut Criterion) {
    let desc = Spacecraft::default();
    let opts = BoundaryOptions::default();
    let mut g = c.benchmark_group("rigid_boundary");
    g.bench_function("cd_band_both_limits_1e-8", |b| {
        b.iter(|| black_box(cd_band(black_box(&desc), &opts).unwrap()))
    });
    g.sample_size(10);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let ratios = linspace(0.2, 1.1, 100);
    // The main path: every member assembled by the nutate-lagrange builder, re-evaluating
    // the linear maps recorded for its structure (issue 17's target: <= 0.2 s).
    g.bench_function("fig5_3_spins_x_100_ratios_one_core", |b| {
        b.iter(|| {
            pool.install(|| {
                black_box(fig5(&desc, &ratios, &PAPER_SPIN_RATES, &opts, &no_progress).unwrap())
            })
        })
    });
    // The same set through the hand-derived oracle, for the assembly's share of the time.
    g.bench_function(
        "fig5_3_spins_x_100_ratios_one_core_hand_model_oracle",
        |b| {
            b.iter(|| {
                pool.install(|| {
                    let set = fig5_by(
                        &desc,
                        &ratios,
                        &PAPER_SPIN_RATES,
                        &opts,
                        &no_progress,
                        AssemblyKind::Reference,
                    );
                    black_box(set.unwrap())
                })
            })
        },
    );
    g.finish();
}

criterion_group!(benches, eigen, boundaries);
criterion_main!(benches);
