//! `nutate linearize`: the labelled linearized equations M q̈ + (G + D) q̇ + (K + H) q = f0 of
//! the rigid dual-spin satellite or of a `[vehicle]`, with the second-order energies and the
//! decoupling analysis.
//!
//! Model: the spacecraft of the configuration (`--config`, `--set satellite.…`, `--set
//! array.…`), assembled by `nutate_spacecraft::component::build_system` from
//! `nutate-lagrange` and `nutate-damping` components (the wings rigid, or modal appendages
//! with `satellite.flexible.enabled`), or its `[vehicle]` when it has one
//! (`nutate_spacecraft::Vehicle::build_system`). With `--example`, the documented built-in example
//! `nutate_lagrange::example::DualSpinExample` instead (despun platform, rotor spinning at ω_s,
//! rotor fuel body in despun tilts ξ by Eq. 11 with the Eq. 12 torque, platform pendulum
//! damper), whose spin rate `--spin-rate` sets.
//!
//! If the nominal motion is not a solution, the listing (with f0) is still printed and the
//! command then fails naming the residual generalized force of each offending coordinate.
//!
//! `--json` prints one object:
//! - `source` (string): which model was linearized;
//! - `parameters` (object): the spacecraft description (`satellite`, `array`), or the
//!   example's SI parameters (field names as in `DualSpinExample`);
//! - `system` (object): `nutate_lagrange::LinearSystem` — `coordinates` [{`name`, `group`,
//!   `nominal`}], `mass`, `gyroscopic`, `damping`, `stiffness`, `circulatory` (nested
//!   row-major lists, rows and columns in the order of `coordinates`), `nominal_force` (f0), `kinetic`,
//!   `potential`, `dissipation` ({`constant`, `gradient`, `hessian`} in the variables
//!   (δq, δq̇)), `time` (s);
//! - `coupling` (object): `nutate_lagrange::CouplingReport` — `groups`, `links`
//!   [{`a`, `b`, `entries` [{`matrix`, `row`, `col`, `value`}]}], `blocks`,
//!   `relative_tolerance`.

use super::{Global, print_json};
use anyhow::Context;
use nutate::api::linearize::{linearize_system, satellite_system, vehicle_system};
use nutate_lagrange::example::DualSpinExample;
use nutate_lagrange::{CouplingReport, LinearSystem, System};
use serde::Serialize;
use std::path::PathBuf;

/// Arguments of `nutate linearize`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Linearize the built-in dual-spin example instead of the configured satellite.
    #[arg(long)]
    pub example: bool,
    /// Rotor spin rate ω_s of the built-in example (rad/s; with --example only).
    #[arg(long, value_name = "RAD_PER_S", allow_hyphen_values = true)]
    pub spin_rate: Option<f64>,
    /// Entries below this fraction of their matrix's largest entry count as zero in the
    /// decoupling analysis.
    #[arg(
        long,
        default_value_t = 1e-12,
        value_name = "REL",
        allow_hyphen_values = true
    )]
    pub coupling_tolerance: f64,
    /// Also write every non-zero entry of M, G, D, K, H and f0 as CSV (matrix,row,col,value).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

#[derive(Serialize)]
struct Output<'a> {
    source: &'static str,
    parameters: serde_json::Value,
    system: &'a LinearSystem,
    coupling: &'a CouplingReport,
}

const SATELLITE: &str =
    "spacecraft configuration, assembled by nutate_spacecraft::component::build_system";
const VEHICLE: &str =
    "vehicle description ([vehicle]), assembled by nutate_spacecraft::Vehicle::build_system";
const EXAMPLE: &str = "built-in example nutate_lagrange::example::DualSpinExample";

/// The model to linearize, its description and its parameters as JSON.
fn model(args: &Args, g: &Global) -> anyhow::Result<(System, &'static str, serde_json::Value)> {
    if args.example {
        let mut params = DualSpinExample::default();
        if let Some(w) = args.spin_rate {
            anyhow::ensure!(w.is_finite(), "--spin-rate must be finite, got {w}");
            params.spin_rate = w;
        }
        let sys = params
            .build()
            .context("building the built-in dual-spin example")?;
        return Ok((sys, EXAMPLE, serde_json::to_value(&params)?));
    }
    anyhow::ensure!(
        args.spin_rate.is_none(),
        "--spin-rate applies to --example; set the satellite's spin with --set satellite.…"
    );
    let cfg = g.config()?;
    if let Some(v) = &cfg.vehicle {
        let sys = vehicle_system(v).context("assembling the vehicle")?;
        return Ok((sys, VEHICLE, serde_json::to_value(v)?));
    }
    let desc = cfg.spacecraft();
    let sys = satellite_system(&desc).context("resolving and assembling the spacecraft")?;
    Ok((sys, SATELLITE, serde_json::to_value(&desc)?))
}

/// Runs `nutate linearize`.
pub fn run(args: &Args, g: &Global) -> anyhow::Result<()> {
    let (sys, source, parameters) = model(args, g)?;
    // A residual is reported after the output, never dropped.
    let out = linearize_system(&sys, args.coupling_tolerance).context("linearizing")?;
    let (lin, coupling, residual) = (out.system, out.coupling, out.residual);
    if let Some(path) = &args.csv {
        std::fs::write(path, lin.to_csv_long())
            .with_context(|| format!("writing {}", path.display()))?;
    }
    if g.json {
        print_json(&nutate::output::Tagged::new(
            "linearize",
            Output {
                source,
                parameters,
                system: &lin,
                coupling: &coupling,
            },
        ))?;
    } else {
        print_human(source, &lin, &coupling);
    }
    match residual {
        Some(e) => Err(anyhow::anyhow!(e)),
        None => Ok(()),
    }
}

fn print_human(source: &str, lin: &LinearSystem, coupling: &CouplingReport) {
    println!("Model: {source}\n");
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
}
