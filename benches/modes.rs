//! Criterion benches of nutate-modes: the first 10 frequencies of one class at one tension
//! (target ≤ 100 µs) and the 200-point tension sweep of Fig. 3.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use nutate_modes::{ArrayConfig, ModeClass, natural_frequencies, tension_sweep};
use std::hint::black_box;

fn first_ten(c: &mut Criterion) {
    let a = ArrayConfig::default();
    for class in [ModeClass::Bending, ModeClass::Twisting, ModeClass::Lateral] {
        c.bench_function(&format!("modes_first10_{class}"), |b| {
            b.iter(|| natural_frequencies(black_box(&a), class, 10).unwrap())
        });
    }
}

fn sweep(c: &mut Criterion) {
    let a = ArrayConfig::default();
    c.bench_function("modes_tension_sweep_200x3", |b| {
        b.iter(|| tension_sweep(black_box(&a), 200, 3).unwrap())
    });
}

criterion_group!(benches, first_ten, sweep);
criterion_main!(benches);
