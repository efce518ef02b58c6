//! `nutate modes`: array natural frequencies (scaffold until nutate-modes lands).

use super::Global;

/// Arguments of `nutate modes`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Runs `nutate modes`.
pub fn run(_args: &Args, g: &Global) -> anyhow::Result<()> {
    let _cfg = g.config()?;
    anyhow::bail!("`nutate modes` is not available yet")
}
