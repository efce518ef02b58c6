//! Parallel grid sweeps (rayon) over inertia ratio, spin rate and damper coefficient, with a
//! progress callback `progress(done, total)` called from worker threads as points finish.

use crate::error::StabilityError;
use crate::family::Family;
use nutate_spacecraft::{AssemblyKind, Spacecraft};
use rayon::prelude::*;
use serde::Serialize;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A progress callback: (points done, points total).
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

/// A no-op progress callback.
pub fn no_progress(_: usize, _: usize) {}

/// `n` evenly spaced values from `a` to `b` inclusive.
#[must_use]
pub fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![a],
        _ => (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect(),
    }
}

/// A thread-safe tick counter reporting to `progress` out of `total`.
pub fn counter<'a>(total: usize, progress: Progress<'a>) -> impl Fn() + Sync + 'a {
    let done = AtomicUsize::new(0);
    move || progress(done.fetch_add(1, Ordering::Relaxed) + 1, total)
}

/// One point of a grid sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepPoint {
    /// Inertia ratio R.
    pub inertia_ratio: f64,
    /// Spin rate (rad/s).
    pub spin_rate: f64,
    /// Damper coefficient (N·s/m).
    pub damping_coefficient: f64,
    /// Re N (1/s).
    pub nutation_re: f64,
    /// Im N (rad/s).
    pub nutation_im: f64,
    /// Largest Re λ over all modes (1/s).
    pub max_growth_rate: f64,
    /// ε verdict.
    pub stable: bool,
}

/// Full eigen-analysis on the grid R × ω_s × c_d (every combination), in parallel, with the
/// component assembly (its records re-evaluated from point to point) and the wing modes
/// computed once.
///
/// # Errors
/// The first failing point.
pub fn grid(
    desc: &Spacecraft,
    ratios: &[f64],
    spin_rates: &[f64],
    cds: &[f64],
    progress: Progress<'_>,
) -> Result<Vec<SweepPoint>, StabilityError> {
    let family = Family::new(desc, AssemblyKind::Lagrange)?;
    let mut jobs = Vec::new();
    for &r in ratios {
        for &w in spin_rates {
            for &c in cds {
                jobs.push((r, w, c));
            }
        }
    }
    let tick = counter(jobs.len(), progress);
    jobs.par_iter()
        .map(|&(r, w, c)| {
            let mut k = family.at(Some(r), Some(w));
            k.satellite.damper.damping_coefficient = c;
            let sat = family.resolve(&k)?;
            let rep = family.analyze(&sat)?;
            tick();
            let n = rep.nutation();
            Ok(SweepPoint {
                inertia_ratio: r,
                spin_rate: w,
                damping_coefficient: c,
                nutation_re: n.re,
                nutation_im: n.im,
                max_growth_rate: rep.verdict.max_growth_rate,
                stable: rep.verdict.is_stable(),
            })
        })
        .collect()
}
