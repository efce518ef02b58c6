//! Helpers shared by the run tests.

use nutate_montecarlo::{SamplePlan, Samples, no_progress};

/// Samples `start .. start + count` of `plan` on a rayon pool of `threads` threads.
pub fn run_on(plan: &dyn SamplePlan, threads: usize, start: u64, count: usize) -> Samples {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(|| plan.run(start, count, &no_progress).unwrap())
}
