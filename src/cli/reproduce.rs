//! `nutate reproduce`: every figure of the paper (scaffold until its issue lands).

use super::Global;

/// Arguments of `nutate reproduce`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Runs `nutate reproduce`.
pub fn run(_args: &Args, _g: &Global) -> anyhow::Result<()> {
    anyhow::bail!("`nutate reproduce` is not available yet")
}
