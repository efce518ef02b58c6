//! Criterion benches: flexible (scaffold; the flexible issue adds the real measurements).
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn scaffold(c: &mut Criterion) {
    c.bench_function("flexible_scaffold_sum", |b| {
        b.iter(|| black_box((0..100u64).sum::<u64>()))
    });
}

criterion_group!(benches, scaffold);
criterion_main!(benches);
