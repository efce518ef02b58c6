//! The flexible-array results (hybrid coordinates): Figs. 6, 8 and 9.

use super::Ctx;
use crate::cli::reproduce::model::{FigureData, Finding, Outcome, Verdict};
use nutate_stability::sweep::Fig10Point;

/// Fig. 6: c_d boundaries, rigid and with the low- and high-frequency arrays.
pub fn fig6(_ctx: &Ctx) -> anyhow::Result<Outcome> {
    Ok(Outcome::Missing(
        "nutate-stability: flexible-array satellite model and the calibrated low/high-frequency \
         arrays"
            .into(),
    ))
}

/// Fig. 8: −Re(N) with the (2,2,1) low-frequency array, no array damping.
pub fn fig8(_ctx: &Ctx) -> anyhow::Result<Outcome> {
    Ok(Outcome::Missing(
        "nutate-stability: flexible-array nutation eigenvalue against inertia ratio".into(),
    ))
}

/// Fig. 9: as Fig. 8 with 0.2 % critical damping in each array mode.
pub fn fig9(_ctx: &Ctx) -> anyhow::Result<Outcome> {
    Ok(Outcome::Missing(
        "nutate-stability: flexible-array model with structural damping per mode".into(),
    ))
}

/// The flexible (1,1,1) high-frequency curve of Fig. 10 over `spins`, with its findings, as
/// extra series for the rigid plot (`plots[0].series`).
pub fn fig10_flexible(
    _ctx: &Ctx,
    _spins: &[f64],
    _rigid: &[Fig10Point],
) -> anyhow::Result<FigureData> {
    Ok(FigureData {
        findings: vec![Finding {
            claim: "flex-ratio-boundary",
            computed: "not yet computed (capability missing)".into(),
            verdict: Verdict::NotComputed,
            why: "needs nutate-stability: the flexible-array satellite model".into(),
        }],
        ..FigureData::default()
    })
}
