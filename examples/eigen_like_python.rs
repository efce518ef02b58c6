//! The Rust work of `nutate.eigen()` (the embedded configuration loaded and checked, then one
//! eigen-analysis, as the binding makes them) `N` times, for counting its instructions
//! against the Python call's (`python python/bench/eigen_overhead.py --callgrind`):
//!
//! ```text
//! cargo build --example eigen_like_python
//! valgrind --tool=callgrind target/debug/examples/eigen_like_python N
//! ```
//!
//! Instruction counts do not depend on the machine's load, where times on a shared machine
//! scatter by several percent; the difference between `N = 21` and `N = 1` is twenty calls.
#![allow(missing_docs)]

#[path = "../benches/common/python_baseline.rs"]
mod python_baseline;

fn main() {
    let n: usize = match std::env::args().nth(1).map(|a| a.parse()) {
        None => 1,
        Some(Ok(n)) => n,
        Some(Err(e)) => {
            eprintln!("usage: eigen_like_python [N]: {e}");
            std::process::exit(2);
        }
    };
    for _ in 0..n {
        std::hint::black_box(python_baseline::eigen_like_python());
    }
}
