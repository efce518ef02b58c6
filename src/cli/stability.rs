//! `nutate eigen`, `nutate boundary`, `nutate sweep` (scaffold until nutate-stability lands).

use super::Global;

/// Arguments of `nutate eigen`.
#[derive(clap::Args, Debug)]
pub struct EigenArgs {}

/// Arguments of `nutate boundary`.
#[derive(clap::Args, Debug)]
pub struct BoundaryArgs {}

/// Arguments of `nutate sweep`.
#[derive(clap::Args, Debug)]
pub struct SweepArgs {}

/// Runs `nutate eigen`.
pub fn run_eigen(_args: &EigenArgs, _g: &Global) -> anyhow::Result<()> {
    anyhow::bail!("`nutate eigen` is not available yet")
}

/// Runs `nutate boundary`.
pub fn run_boundary(_args: &BoundaryArgs, _g: &Global) -> anyhow::Result<()> {
    anyhow::bail!("`nutate boundary` is not available yet")
}

/// Runs `nutate sweep`.
pub fn run_sweep(_args: &SweepArgs, _g: &Global) -> anyhow::Result<()> {
    anyhow::bail!("`nutate sweep` is not available yet")
}
