//! The rigid-array results from `nutate-stability`: model checks, Figs. 5, 7 and 10.
//!
//! The inertia ratio R is varied as the paper does, by the rotor radius (the library solves
//! the radius for `rotor.inertia_ratio`); the spin rates are the configuration's
//! `satellite.spin_rates`.

use super::Ctx;
use crate::cli::reproduce::model::{
    Axis, FigureData, Finding, Outcome, Plot, Series, Style, Verdict,
};
use nutate_stability::{BodyMode, EigenReport, SatelliteConfig, StabilityError, analyze};
use rayon::prelude::*;

/// The inertia-ratio range of Figs. 5 and 7: rotor radius 3–9 ft in the reference set.
const RATIO_RANGE: (f64, f64) = (0.2, 1.1);

/// `cfg` at inertia ratio `r` and spin rate `w`.
fn at(cfg: &SatelliteConfig, r: f64, w: f64) -> SatelliteConfig {
    let mut c = cfg.clone();
    c.rotor.inertia_ratio = Some(r);
    c.spin_rate = w;
    c
}

/// `n` evenly spaced values over `range`.
fn grid(range: (f64, f64), n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| range.0 + (range.1 - range.0) * i as f64 / (n.max(2) - 1) as f64)
        .collect()
}

/// Eq. 3, the spin/transverse decoupling and platform-only damping.
pub fn model_checks(ctx: &Ctx) -> anyhow::Result<Outcome> {
    let cfg = &ctx.cfg.satellite;
    let mut data = FigureData::default();

    // Eq. 3: with every dissipative body locked the model is a rigid gyrostat, whose nutation
    // frequency is exactly h/√(I1 I2) (despun platform); with the damper active it shifts.
    let mut undamped = cfg.clone();
    undamped.damper.mode = BodyMode::Locked;
    undamped.fuel.mode = BodyMode::Locked;
    let rep = analyze(&undamped)?;
    let rel = (rep.nutation().frequency / rep.eq3_nutation_frequency - 1.0).abs();
    let damped = analyze(cfg)?;
    let rel_damped = (damped.nutation().frequency / damped.eq3_nutation_frequency - 1.0).abs();
    // 1e-9: a closed form against an eigen-solve with residual ≤ 1e-9.
    data.findings.push(Finding {
        claim: "eq3",
        computed: format!(
            "undamped model at R = {:.3}, ω_s = {} rad/s: ω_N = {:.6} rad/s vs Eq. 3 {:.6} rad/s \
             (relative difference {rel:.1e}); with damper and fuel active the nutation mode is at \
             {:.4} rad/s ({:.2} % from Eq. 3)",
            rep.inertia_ratio,
            rep.spin_rate,
            rep.nutation().frequency,
            rep.eq3_nutation_frequency,
            damped.nutation().frequency,
            100.0 * rel_damped
        ),
        verdict: if rel < 1e-9 {
            Verdict::Agrees
        } else {
            Verdict::Disagrees
        },
        why: "Eq. 3 is exact for the undamped rigid gyrostat with a despun platform; the damper \
              and fuel coupling move the mode slightly"
            .into(),
    });

    let d = &damped.decoupling;
    data.findings.push(Finding {
        claim: "decoupling",
        computed: format!(
            "balanced default: spin and transverse variables decouple (largest coupling relative \
             to the inertia trace {:.1e}, {} terms checked)",
            d.relative,
            d.terms.len()
        ),
        verdict: if d.decoupled {
            Verdict::Agrees
        } else {
            Verdict::Disagrees
        },
        why: "the linearized coupling terms vanish when the antenna and array mount are \
              balanced; an unbalanced configuration is refused with the offending term"
            .into(),
    });

    data.findings.push(platform_only(cfg)?);
    Ok(Outcome::Computed(data))
}

/// Damping on the platform only (fuel locked): stable for every R and c_d on a wide grid.
fn platform_only(cfg: &SatelliteConfig) -> anyhow::Result<Finding> {
    let mut base = cfg.clone();
    base.fuel.mode = BodyMode::Locked;
    let ratios = grid((0.25, 1.5), 6);
    let factors = [1e-2, 1e-1, 1.0, 1e1, 1e2];
    let cd0 = cfg.damper.damping_coefficient;
    let mut points = Vec::new();
    for &r in &ratios {
        for &w in &cfg.spin_rates {
            points.extend(factors.iter().map(|&k| (r, w, k)));
        }
    }
    let growth: Vec<(f64, bool)> = points
        .par_iter()
        .map(|&(r, w, k)| {
            let mut c = at(&base, r, w);
            c.damper.damping_coefficient = k * cd0;
            analyze(&c).map(|rep| (rep.verdict.max_growth_rate, rep.verdict.is_stable()))
        })
        .collect::<Result<_, StabilityError>>()?;
    let unstable = growth.iter().filter(|g| !g.1).count();
    let worst = growth.iter().map(|g| g.0).fold(f64::NEG_INFINITY, f64::max);
    Ok(Finding {
        claim: "platform-only",
        computed: format!(
            "{} points (R 0.25–1.5, every spin rate, c_d × 0.01–100): {unstable} unstable; \
             largest Re λ {worst:.2e} 1/s",
            points.len()
        ),
        verdict: if unstable == 0 {
            Verdict::Agrees
        } else {
            Verdict::Disagrees
        },
        why: "eigenvalues with the fuel locked to the rotor, the paper's ε device".into(),
    })
}

/// Fig. 5: the c_d band [c_d1(R), c_d2(R)] for each spin rate.
pub fn fig5(_ctx: &Ctx) -> anyhow::Result<Outcome> {
    Ok(Outcome::Missing(
        "nutate-stability: c_d stability boundaries against inertia ratio".into(),
    ))
}

/// −Re(N) over an R grid for one configuration, with gaps where the analysis fails.
pub(super) fn decay_rates(
    cfg: &SatelliteConfig,
    ratios: &[f64],
    w: f64,
    bar: &indicatif::ProgressBar,
) -> (Vec<f64>, Vec<String>) {
    let results: Vec<Result<EigenReport, StabilityError>> = ratios
        .par_iter()
        .map(|&r| {
            let rep = analyze(&at(cfg, r, w));
            bar.inc(1);
            rep
        })
        .collect();
    let mut errors = Vec::new();
    let y = results
        .into_iter()
        .zip(ratios)
        .map(|(rep, r)| match rep {
            Ok(rep) => -rep.nutation().re,
            Err(e) => {
                errors.push(format!("R = {r:.3}, ω_s = {w}: {e}"));
                f64::NAN
            }
        })
        .collect();
    (y, errors)
}

/// Fig. 7: −Re(N) of the nutation mode against R for each spin rate at the configured c_d.
pub fn fig7(ctx: &Ctx) -> anyhow::Result<Outcome> {
    let cfg = &ctx.cfg.satellite;
    let ratios = grid(RATIO_RANGE, ctx.points(91, 19));
    let bar = ctx.progress.bar(
        (ratios.len() * cfg.spin_rates.len()) as u64,
        "fig7 −Re(N) vs R",
    );
    let mut series = Vec::new();
    let mut curves = Vec::new();
    let mut errors = Vec::new();
    for (i, &w) in cfg.spin_rates.iter().enumerate() {
        let (y, e) = decay_rates(cfg, &ratios, w, &bar);
        errors.extend(e);
        series.push(
            Series::new(
                format!("ω_s = {w} rad/s"),
                Style::Line,
                ratios.clone(),
                y.clone(),
            )
            .color(i),
        );
        curves.push(y);
    }
    bar.finish_and_clear();
    let cd_lbf = nutate_units::n_s_per_m_to_lbf_s_per_ft(cfg.damper.damping_coefficient);
    let plot = Plot {
        id: "fig7".into(),
        title: format!("Fig. 7: nutation decay rate, rigid array, c_d = {cd_lbf:.3} lb-s/ft"),
        x: Axis::linear("inertia ratio R = I_s/√(I₁I₂)", ""),
        y: Axis::linear("−Re(N)", "1/s"),
        y_range: None,
        series,
    };
    let mut data = FigureData {
        plots: vec![plot],
        ..FigureData::default()
    };
    data.findings
        .push(performance_trend(&cfg.spin_rates, &ratios, &curves));
    if !errors.is_empty() {
        data.notes.push(format!(
            "{} grid points failed (gaps in the plot); first: {}",
            errors.len(),
            errors[0]
        ));
    }
    Ok(Outcome::Computed(data))
}

/// Does −Re(N) increase with spin rate (at each R) and with R (along each curve)?
fn performance_trend(spins: &[f64], ratios: &[f64], curves: &[Vec<f64>]) -> Finding {
    let mut order: Vec<usize> = (0..spins.len()).collect();
    order.sort_by(|&a, &b| spins[a].total_cmp(&spins[b]));
    let (mut by_spin, mut n_spin) = (0, 0);
    for k in 0..ratios.len() {
        for w in order.windows(2) {
            let (a, b) = (curves[w[0]][k], curves[w[1]][k]);
            if a.is_finite() && b.is_finite() {
                n_spin += 1;
                by_spin += usize::from(b > a);
            }
        }
    }
    let (mut by_ratio, mut n_ratio) = (0, 0);
    for c in curves {
        for p in c.windows(2) {
            if p[0].is_finite() && p[1].is_finite() {
                n_ratio += 1;
                by_ratio += usize::from(p[1] > p[0]);
            }
        }
    }
    let frac = |k: usize, n: usize| if n == 0 { 0.0 } else { k as f64 / n as f64 };
    let (fs, fr) = (frac(by_spin, n_spin), frac(by_ratio, n_ratio));
    let all = by_spin == n_spin && by_ratio == n_ratio && n_spin + n_ratio > 0;
    let verdict = if all {
        Verdict::Agrees
    } else if fs >= 0.8 && fr >= 0.8 {
        Verdict::Partly
    } else {
        Verdict::Disagrees
    };
    let last: Vec<String> = order
        .iter()
        .map(|&i| {
            let y = curves[i].last().copied().unwrap_or(f64::NAN);
            format!("{:.4} 1/s at ω_s = {}", y, spins[i])
        })
        .collect();
    Finding {
        claim: "performance-trend",
        computed: format!(
            "−Re(N) rises with spin rate at {:.0} % of the R points and with R along {:.0} % of \
             the curve steps; at R = {:.2}: {}",
            100.0 * fs,
            100.0 * fr,
            ratios.last().copied().unwrap_or(f64::NAN),
            last.join(", ")
        ),
        verdict,
        why: "monotonicity of the computed decay rate in ω_s and R (all steps: agrees; ≥ 80 %: \
              partly)"
            .into(),
    }
}

/// Fig. 10: the inertia-ratio boundary with damping only in the rotor, rigid and flexible.
pub fn fig10(_ctx: &Ctx) -> anyhow::Result<Outcome> {
    Ok(Outcome::Missing(
        "nutate-stability: inertia-ratio boundary with rotor damping only".into(),
    ))
}
