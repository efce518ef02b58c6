//! The rigid-array results from `nutate-stability`: model checks, Figs. 5, 7 and 10.

use super::Ctx;
use crate::cli::reproduce::model::Outcome;

/// Eq. 3, the spin/transverse decoupling and platform-only damping.
pub fn model_checks(_ctx: &Ctx) -> anyhow::Result<Outcome> {
    Ok(Outcome::Missing(
        "nutate-stability: eigen-analysis of the rigid satellite (nutation mode, decoupling \
         check)"
            .into(),
    ))
}

/// Fig. 5: the c_d band [c_d1(R), c_d2(R)] for each spin rate.
pub fn fig5(_ctx: &Ctx) -> anyhow::Result<Outcome> {
    Ok(Outcome::Missing(
        "nutate-stability: c_d stability boundaries against inertia ratio".into(),
    ))
}

/// Fig. 7: −Re(N) of the nutation mode against R for each spin rate at the configured c_d.
pub fn fig7(_ctx: &Ctx) -> anyhow::Result<Outcome> {
    Ok(Outcome::Missing(
        "nutate-stability: nutation-mode eigenvalue against inertia ratio".into(),
    ))
}

/// Fig. 10: the inertia-ratio boundary with damping only in the rotor, rigid and flexible.
pub fn fig10(_ctx: &Ctx) -> anyhow::Result<Outcome> {
    Ok(Outcome::Missing(
        "nutate-stability: inertia-ratio boundary with rotor damping only".into(),
    ))
}
