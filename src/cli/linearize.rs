//! `nutate linearize`: the labelled linearized equations M q̈ + (G + D) q̇ + (K + H) q = f0 of
//! the rigid dual-spin satellite, with the second-order energies and the decoupling analysis.
//!
//! Model: until `nutate-stability` exposes its satellite assembled through `nutate-lagrange`,
//! this command linearizes the documented built-in example
//! `nutate_lagrange::example::DualSpinExample` (despun platform, rotor spinning at ω_s, rotor
//! fuel body in despun tilts ξ by Eq. 11 with the Eq. 12 torque, platform pendulum damper) and
//! says so in its output; `--config`/`--set` do not affect it yet.
//!
//! `--json` prints one object:
//! - `source` (string): which model was linearized;
//! - `parameters` (object): the example's SI parameters (field names as in `DualSpinExample`);
//! - `system` (object): `nutate_lagrange::LinearSystem` — `coordinates` [{`name`, `group`,
//!   `nominal`}], `mass`, `gyroscopic`, `damping`, `stiffness`, `circulatory` (nalgebra
//!   matrices: `[column-major data, rows, cols]`), `nominal_force` (f0), `kinetic`,
//!   `potential`, `dissipation` ({`constant`, `gradient`, `hessian`} in the variables
//!   (δq, δq̇)), `time` (s);
//! - `coupling` (object): `nutate_lagrange::CouplingReport` — `groups`, `links`
//!   [{`a`, `b`, `entries` [{`matrix`, `row`, `col`, `value`}]}], `blocks`,
//!   `relative_tolerance`.

use super::{Global, print_json};
use anyhow::Context;
use nutate_lagrange::example::DualSpinExample;
use nutate_lagrange::{CouplingReport, LinearSystem};
use serde::Serialize;
use std::path::PathBuf;

/// Arguments of `nutate linearize`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Rotor spin rate ω_s of the built-in example (rad/s).
    #[arg(long, value_name = "RAD_PER_S")]
    pub spin_rate: Option<f64>,
    /// Entries below this fraction of their matrix's largest entry count as zero in the
    /// decoupling analysis.
    #[arg(long, default_value_t = 1e-12, value_name = "REL")]
    pub coupling_tolerance: f64,
    /// Also write every non-zero entry of M, G, D, K, H and f0 as CSV (matrix,row,col,value).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

#[derive(Serialize)]
struct Output<'a> {
    source: &'static str,
    parameters: &'a DualSpinExample,
    system: &'a LinearSystem,
    coupling: &'a CouplingReport,
}

const SOURCE: &str = "built-in example nutate_lagrange::example::DualSpinExample (the satellite \
                      configuration is not yet assembled through nutate-lagrange; --config/--set \
                      are not used by this command)";

/// Runs `nutate linearize`.
pub fn run(args: &Args, g: &Global) -> anyhow::Result<()> {
    if !g.quiet && (g.config.is_some() || !g.set.is_empty()) {
        eprintln!("note: `nutate linearize` uses the built-in example; --config/--set ignored");
    }
    let mut params = DualSpinExample::default();
    if let Some(w) = args.spin_rate {
        anyhow::ensure!(w.is_finite(), "--spin-rate must be finite, got {w}");
        params.spin_rate = w;
    }
    let lin = params
        .build()
        .and_then(|s| s.linearize())
        .context("linearizing the built-in dual-spin example")?;
    let coupling = lin.coupling(args.coupling_tolerance);
    if let Some(path) = &args.csv {
        std::fs::write(path, lin.to_csv_long())
            .with_context(|| format!("writing {}", path.display()))?;
    }
    if g.json {
        return print_json(&Output {
            source: SOURCE,
            parameters: &params,
            system: &lin,
            coupling: &coupling,
        });
    }
    println!("Model: {SOURCE}\n");
    print!("{}", lin.listing());
    println!(
        "\nDecoupling (relative tolerance {:e}):",
        coupling.relative_tolerance
    );
    for block in &coupling.blocks {
        println!("  block: {}", block.join(", "));
    }
    for link in &coupling.links {
        let entries: Vec<String> = link
            .entries
            .iter()
            .map(|e| format!("{}[{},{}]={:.4e}", e.matrix.symbol(), e.row, e.col, e.value))
            .collect();
        println!("  {} – {}: {}", link.a, link.b, entries.join(" "));
    }
    Ok(())
}
