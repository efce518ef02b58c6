//! Subcommand implementations; one module per capability, each owning its clap arguments.

pub mod config_cmd;
pub mod linearize;
pub mod modal;
pub mod modes;
pub mod montecarlo;
pub mod od;
pub mod reproduce;
pub mod simulate;
pub mod stability;
pub mod vary;
pub mod vehicle;

use anyhow::Context;
use nutate::config::NutateConfig;
use serde::Serialize;
use std::path::PathBuf;

/// Options every subcommand accepts.
#[derive(clap::Args, Debug, Clone)]
pub struct Global {
    /// Configuration file (.toml or .json); the embedded default without it.
    #[arg(long, global = true, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Override a configuration value after loading, e.g. `--set satellite.spin_rate=9.65`.
    #[arg(long = "set", global = true, value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Machine-readable JSON on stdout instead of human tables.
    #[arg(long, global = true)]
    pub json: bool,
    /// No progress output on stderr.
    #[arg(long, short, global = true)]
    pub quiet: bool,
    /// Cap on the RK4 steps one simulation may ask for (`simulate`: duration/step); a run
    /// asking for more is refused before it starts.
    #[arg(long, global = true, value_name = "N", default_value_t = 10_000_000)]
    pub max_steps: usize,
    /// Cap on the grid points or samples one command may ask for (`sweep` grids, `modes
    /// --sweep-tension --points`, `od monte-carlo --runs`, `od study monte-carlo` seeds ×
    /// guesses); a run asking for more is refused before it starts.
    #[arg(long, global = true, value_name = "N", default_value_t = 100_000)]
    pub max_points: usize,
}

impl Global {
    /// `Ok` when `count` (what the run asks for) is within `cap`; else an error naming the
    /// option that raises the cap.
    pub fn within_cap(what: &str, count: f64, cap: usize, option: &str) -> anyhow::Result<()> {
        anyhow::ensure!(
            count.is_finite() && count <= cap as f64,
            "{what} = {count:e} exceeds the cap {option} {cap} (raise {option} to allow it)"
        );
        Ok(())
    }
}

impl Global {
    /// Loads the configuration and refuses one with physical problems: exactly the check of
    /// `nutate config check` ([`NutateConfig::validate`]).
    pub fn config(&self) -> anyhow::Result<NutateConfig> {
        let cfg = self.config_unchecked()?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// Loads the configuration without the physical checks.
    pub fn config_unchecked(&self) -> anyhow::Result<NutateConfig> {
        Ok(NutateConfig::load(self.config.as_deref(), &self.set)?)
    }
}

/// Reads an input file given on the command line; only a regular file is read (a FIFO or a
/// directory is refused at once, never waited on).
pub fn read_input(path: &std::path::Path, what: &str) -> anyhow::Result<String> {
    let meta = std::fs::metadata(path).with_context(|| format!("{what} {}", path.display()))?;
    anyhow::ensure!(
        meta.is_file(),
        "{what} {} is not a regular file",
        path.display()
    );
    std::fs::read_to_string(path).with_context(|| format!("reading {what} {}", path.display()))
}

/// Prints a value as pretty JSON on stdout.
pub fn print_json<T: Serialize>(value: &T) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(value).context("serialising JSON output")?;
    print_stdout(&text)
}

/// Writes `text` and a newline to stdout; a closed pipe (`nutate ... | head`) is not an error.
pub fn print_stdout(text: &str) -> anyhow::Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{text}").and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other.context("writing to stdout"),
    }
}
