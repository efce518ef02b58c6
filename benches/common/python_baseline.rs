//! The Rust work of `nutate.eigen()` with its defaults, shared by the criterion bench
//! (`benches/api.rs`) and the instruction-count example (`examples/eigen_like_python.rs`).

use nutate::spacecraft::AssemblyKind;
use nutate::stability::{AnalysisOptions, EigenReport, Solver};

/// The options of `nutate.eigen(solver="auto", assembly="lagrange")`.
pub fn python_default_options() -> AnalysisOptions {
    AnalysisOptions {
        assembly: AssemblyKind::Lagrange,
        solver: Solver::Auto,
    }
}

/// `nutate.eigen()` without the Python boundary, call for call as the binding
/// (`python/src/stability.rs`, `eigen`) makes them: `load_config(None, None)` is
/// `load_checked(None, &[])` (no `set=`, so no overrides), then, the default having no
/// `[vehicle]`, `spacecraft()` and `api::stability::eigen` with the default options. The
/// binding adds only argument parsing, the GIL release around the analysis, and the result
/// (`EigenResult`).
pub fn eigen_like_python() -> EigenReport {
    let cfg = nutate::api::load_checked(None, &[]).unwrap();
    assert!(
        cfg.vehicle.is_none(),
        "the embedded default has no [vehicle]"
    );
    let desc = cfg.spacecraft();
    nutate::api::stability::eigen(&desc, &python_default_options()).unwrap()
}
