//! Criterion benches for nutate-lagrange: assembling and linearizing the rigid dual-spin model
//! (platform + rotor + Eq. 11 fuel body + pendulum damper, 8 coordinates), and the raw series
//! product the expansion is built from.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use nutate_lagrange::example::DualSpinExample;
use nutate_lagrange::{ExpansionCache, Series};
use std::hint::black_box;

fn dual_spin(c: &mut Criterion) {
    let ex = DualSpinExample::default();
    c.bench_function("lagrange_dual_spin_build_and_linearize", |b| {
        b.iter(|| {
            let sys = black_box(&ex).build().expect("model");
            black_box(sys.linearize().expect("linear system"))
        });
    });
    let sys = ex.build().expect("model");
    c.bench_function("lagrange_dual_spin_single_expansion", |b| {
        b.iter(|| black_box(sys.expand(black_box(0.0)).expect("expansion")));
    });
    // A sweep point: rebuilt with another damper coefficient (alternating between two values),
    // the unchanged components' expansions taken from the cache.
    let mut cache = ExpansionCache::new();
    let models: Vec<_> = [1.0, 1.5]
        .iter()
        .map(|k| {
            let mut e = ex.clone();
            e.damper_coefficient *= k;
            e
        })
        .collect();
    let mut k = 0;
    c.bench_function(
        "lagrange_dual_spin_rebuild_reusing_after_damper_change",
        |b| {
            b.iter(|| {
                k += 1;
                let sys = models[k % 2].build().expect("model");
                black_box(sys.linearize_reusing(&mut cache).expect("linear system"))
            });
        },
    );
    let mut unchecked = ex.build().expect("model");
    unchecked.set_time_samples(0);
    c.bench_function("lagrange_dual_spin_linearize_without_time_check", |b| {
        b.iter(|| black_box(unchecked.linearize().expect("linear system")));
    });
}

fn series_product(c: &mut Criterion) {
    // 16 variables (8 coordinates and rates), dense operands.
    let n = 16;
    let mut a = Series::constant(1.0);
    let mut b = Series::constant(2.0);
    for i in 0..n {
        a += Series::variable(n, i, 0.0) * (0.1 * i as f64 + 0.3);
        b += Series::variable(n, i, 0.0) * (0.2 - 0.05 * i as f64);
    }
    let a = a.clone() * b.clone();
    c.bench_function("lagrange_series_product_16_vars", |bch| {
        bch.iter(|| black_box(&a) * black_box(&b));
    });
}

criterion_group!(benches, dual_spin, series_product);
criterion_main!(benches);
