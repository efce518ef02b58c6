//! `nutate vary sweep|boundary --key KEY`: any numeric configuration value varied by its
//! dotted key (`--set` syntax; list entries by index, e.g.
//! `vehicle.dampers.0.pendulum.damping_coefficient`), on the paper's satellite or on the
//! `[vehicle]` of the configuration. Values are SI (bare numbers), as everywhere.
//!
//! JSON (`--json`): `nutate/vary-sweep/1` (`key`, `points` [{`value`, `re`, `im`, `stable`}])
//! and `nutate/vary-boundary/1` (`key`, `boundary` {`value`, `bracket_width`, `epsilon`,
//! `ends`, `evaluations`}), schemas in `docs/schema/`.

use super::{Global, print_json};
use anyhow::Context;
use nutate::api::vary::{boundary_key, sweep_key};
use serde::Serialize;

/// Arguments of `nutate vary`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(subcommand)]
    action: Action,
}

#[derive(clap::Subcommand, Debug)]
enum Action {
    /// The nutation eigenvalue at each value of the key.
    Sweep {
        /// The dotted key, e.g. `satellite.damper.mass` or `vehicle.rotors.0.spin_rate`.
        #[arg(long)]
        key: String,
        /// Values `start:stop:count` (inclusive) or a comma list (SI).
        #[arg(long, allow_hyphen_values = true)]
        values: String,
    },
    /// The value of the key in a range where the nutation growth rate Re N crosses ε.
    Boundary {
        /// The dotted key.
        #[arg(long)]
        key: String,
        /// The range `lo:hi` (SI); Re N − ε must change sign over it.
        #[arg(long, allow_hyphen_values = true)]
        range: String,
        /// The threshold ε (1/s).
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        epsilon: f64,
    },
}

#[derive(Serialize)]
struct SweepOut<'a> {
    schema: String,
    key: &'a str,
    points: Vec<nutate::api::vary::KeyPoint>,
}

#[derive(Serialize)]
struct BoundaryOut<'a> {
    schema: String,
    key: &'a str,
    boundary: nutate::api::vary::KeyBoundary,
}

/// Runs `nutate vary`.
pub fn run(args: &Args, g: &Global) -> anyhow::Result<()> {
    let cfg = g.config()?;
    match &args.action {
        Action::Sweep { key, values } => {
            let xs = super::stability::parse_list("--values", values, "1", g.max_points)?;
            let points = sweep_key(&cfg, key, &xs).context("vary sweep")?;
            if g.json {
                return print_json(&SweepOut {
                    schema: nutate::output::schema("vary-sweep"),
                    key,
                    points,
                });
            }
            println!(
                "{:>16} {:>16} {:>14}  verdict",
                key, "Re N [1/s]", "Im N [rad/s]"
            );
            for p in &points {
                println!(
                    "{:>16.8e} {:>16.9e} {:>14.9}  {}",
                    p.value,
                    p.re,
                    p.im,
                    if p.stable { "stable" } else { "UNSTABLE" }
                );
            }
            Ok(())
        }
        Action::Boundary {
            key,
            range,
            epsilon,
        } => {
            let (lo, hi) = range
                .split_once(':')
                .with_context(|| format!("--range '{range}': expected lo:hi"))?;
            let parse = |s: &str| {
                s.trim()
                    .parse::<f64>()
                    .with_context(|| format!("--range: '{s}' is not a number"))
            };
            let (lo, hi) = (parse(lo)?, parse(hi)?);
            let b = boundary_key(&cfg, key, lo, hi, *epsilon).context("vary boundary")?;
            if g.json {
                return print_json(&BoundaryOut {
                    schema: nutate::output::schema("vary-boundary"),
                    key,
                    boundary: b,
                });
            }
            println!(
                "{key} = {:.10e} (bracket {:.1e}) where Re N = ε = {:e}; Re N = {:.4e} at {:e}, {:.4e} at {:e} ({} evaluations)",
                b.value,
                b.bracket_width,
                b.epsilon,
                b.ends[0].re,
                b.ends[0].value,
                b.ends[1].re,
                b.ends[1].value,
                b.evaluations
            );
            Ok(())
        }
    }
}
