//! Fig. 3 from `nutate-modes`.

use super::Ctx;
use crate::cli::reproduce::model::Outcome;

/// Fig. 3: first three bending and twisting frequencies from near-zero tension to the critical
/// load.
pub fn fig3(_ctx: &Ctx) -> anyhow::Result<Outcome> {
    Ok(Outcome::Missing(
        "nutate-modes: natural frequencies per class against blanket tension, and the boom \
         critical load"
            .into(),
    ))
}
