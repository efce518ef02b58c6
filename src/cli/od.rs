//! `nutate od`: range-only orbit determination (scaffold until nutate-orbit lands).

use super::Global;

/// Arguments of `nutate od`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Runs `nutate od`.
pub fn run(_args: &Args, _g: &Global) -> anyhow::Result<()> {
    anyhow::bail!("`nutate od` is not available yet")
}
