//! `nutate linearize`: labelled linearized equations (scaffold until nutate-lagrange lands).

use super::Global;

/// Arguments of `nutate linearize`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Runs `nutate linearize`.
pub fn run(_args: &Args, _g: &Global) -> anyhow::Result<()> {
    anyhow::bail!("`nutate linearize` is not available yet")
}
