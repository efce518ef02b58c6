//! The `nutate` command: every capability of the workspace behind one binary.
//!
//! Conventions shared by all subcommands: `--config FILE` (TOML or JSON by extension; the
//! embedded default without it), repeated `--set dotted.key=value` overrides applied after
//! loading, `--json` for machine-readable output on stdout, errors on stderr with a non-zero
//! exit code.

mod cli;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Attitude stability of dual-spin spacecraft with flexible appendages, and range-only orbit
/// determination.
#[derive(Parser, Debug)]
#[command(name = "nutate", version, about, long_about = None)]
struct Cli {
    #[command(flatten)]
    global: cli::Global,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Print or check the configuration.
    Config(cli::config_cmd::Args),
    /// Natural frequencies of the solar array (Fig. 3 with --sweep-tension).
    Modes(cli::modes::Args),
    /// Modal data files of an appendage: export the configured wing, check a file.
    Modal(cli::modal::Args),
    /// Labelled linearized equations of motion of the satellite.
    Linearize(cli::linearize::Args),
    /// Eigenvalues, mode labels, nutation mode, decay time and stability verdict.
    Eigen(cli::stability::EigenArgs),
    /// Stability boundaries by root finding (c_d band, inertia-ratio boundary).
    Boundary(cli::stability::BoundaryArgs),
    /// Grids over inertia ratio, spin rate and damper coefficient.
    Sweep(cli::stability::SweepArgs),
    /// Nonlinear time-domain check: lumped-mass simulation vs the nutation eigenvalue.
    Simulate(cli::simulate::SimulateArgs),
    /// Range-only orbit determination.
    Od(cli::od::Args),
    /// Regenerate every figure of the paper with plots, data and a report.
    Reproduce(cli::reproduce::Args),
    /// Probability of instability under parameter uncertainty (section [montecarlo]).
    Montecarlo(cli::montecarlo::Args),
    /// Any numeric configuration value varied by its dotted key: sweep or boundary.
    Vary(cli::vary::Args),
}

fn main() -> ExitCode {
    quiet_on_closed_stdout();
    let cli = Cli::parse();
    let g = &cli.global;
    let result = match &cli.command {
        Command::Config(a) => cli::config_cmd::run(a, g),
        Command::Modes(a) => cli::modes::run(a, g),
        Command::Modal(a) => cli::modal::run(a, g),
        Command::Linearize(a) => cli::linearize::run(a, g),
        Command::Eigen(a) => cli::stability::run_eigen(a, g),
        Command::Boundary(a) => cli::vehicle::run_boundary(a, g),
        Command::Sweep(a) => cli::vehicle::run_sweep(a, g),
        Command::Simulate(a) => cli::simulate::run_simulate(a, g),
        Command::Od(a) => cli::od::run(a, g),
        Command::Reproduce(a) => cli::reproduce::run(a, g),
        Command::Montecarlo(a) => cli::montecarlo::run_montecarlo(a, g),
        Command::Vary(a) => cli::vary::run(a, g),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// `println!` panics when the reader of stdout has gone (`nutate ... | head`); that is the
/// reader's choice, not a failure of ours, so end quietly instead of printing a panic.
fn quiet_on_closed_stdout() {
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let payload = info.payload();
        let msg = payload
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| payload.downcast_ref::<&str>().copied())
            .unwrap_or("");
        if msg.starts_with("failed printing to stdout") && msg.contains("Broken pipe") {
            std::process::exit(0);
        }
        default_hook(info);
    }));
}
