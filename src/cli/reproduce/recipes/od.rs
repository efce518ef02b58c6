//! The range-only orbit-determination scenario from `nutate-orbit`.

use super::Ctx;
use crate::cli::reproduce::model::Outcome;

/// Position error against time with 3σ bounds, residuals and the observability spectrum.
pub fn scenario(_ctx: &Ctx) -> anyhow::Result<Outcome> {
    Ok(Outcome::Missing(
        "nutate-orbit: scenario simulation, recursive estimator and observability report".into(),
    ))
}
