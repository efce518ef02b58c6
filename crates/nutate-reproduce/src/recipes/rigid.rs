//! The rigid-array results from `nutate-stability`: model checks, Figs. 5, 7 and 10.
//!
//! The inertia ratio R is varied as the paper does, by the rotor radius (the library solves
//! the radius for `rotor.inertia_ratio`); the spin rates are the configuration's
//! `satellite.spin_rates`.

use super::Ctx;
use crate::error::Result;
use crate::model::{Axis, FigureData, Finding, Outcome, Plot, Series, Style, Verdict};
use crate::progress::Task;
use crate::series::rigid as series_of;
use nutate_damping::BodyMode;
use nutate_spacecraft::{AssemblyKind, Spacecraft};
use nutate_stability::boundary::BoundaryOptions;
use nutate_stability::sweep::{self, linspace};
use nutate_stability::{AnalysisOptions, analyze};

/// The single analyses of the report use the component assembly, as the sweeps do (one
/// assembly path; the hand-derived model is the test oracle).
const MAIN_PATH: AnalysisOptions = AnalysisOptions {
    assembly: AssemblyKind::Lagrange,
    solver: nutate_stability::Solver::Auto,
};

/// The inertia-ratio range of Figs. 5 and 7: rotor radius 3–9 ft in the reference set.
const RATIO_RANGE: (f64, f64) = (0.2, 1.1);

/// Eq. 3, the spin/transverse decoupling and platform-only damping.
pub fn model_checks(ctx: &Ctx) -> Result<Outcome> {
    let desc = &ctx.inputs.spacecraft;
    let mut data = FigureData::default();

    // Eq. 3: with every dissipative body locked the model is a rigid gyrostat, whose nutation
    // frequency is exactly h/√(I1 I2) (despun platform); with the damper active it shifts.
    let mut undamped = desc.clone();
    undamped.satellite.damper.mode = BodyMode::Locked;
    undamped.satellite.fuel.mode = BodyMode::Locked;
    let rep = analyze(&undamped, &MAIN_PATH)?;
    let rel = (rep.nutation().frequency / rep.eq3_nutation_frequency - 1.0).abs();
    let damped = analyze(desc, &MAIN_PATH)?;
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

    data.findings.push(platform_only(desc)?);
    Ok(Outcome::Computed(data))
}

/// Damping on the platform only (fuel locked): stable for every R and c_d on a wide grid.
fn platform_only(desc: &Spacecraft) -> Result<Finding> {
    let mut base = desc.clone();
    base.satellite.fuel.mode = BodyMode::Locked;
    let cfg = &desc.satellite;
    let ratios = linspace(0.25, 1.5, 6);
    let cd0 = cfg.damper.damping_coefficient;
    let cds: Vec<f64> = [1e-2, 1e-1, 1.0, 1e1, 1e2]
        .iter()
        .map(|k| k * cd0)
        .collect();
    let points = sweep::grid(&base, &ratios, &cfg.spin_rates, &cds, &sweep::no_progress)?;
    let unstable = points.iter().filter(|p| !p.stable).count();
    let worst = points
        .iter()
        .map(|p| p.max_growth_rate)
        .fold(f64::NEG_INFINITY, f64::max);
    Ok(Finding {
        claim: "platform-only",
        computed: format!(
            "{} points (R 0.25–1.5, every spin rate, c_d × 0.01–100): {unstable} unstable; \
             largest Re λ {worst:.2e} 1/s",
            points.len()
        ),
        verdict: if unstable == 0 && !points.is_empty() {
            Verdict::Agrees
        } else {
            Verdict::Disagrees
        },
        why: "eigenvalues with the fuel locked to the rotor, the paper's ε device".into(),
    })
}

/// A progress callback for the library's sweeps, driving `task`.
pub(super) fn tick<'a>(task: &'a dyn Task) -> impl Fn(usize, usize) + Sync + 'a {
    move |done, total| {
        task.set_length(total as u64);
        task.set_position(done as u64);
    }
}

/// Fig. 5: the c_d band [c_d1(R), c_d2(R)] for each spin rate.
pub fn fig5(ctx: &Ctx) -> Result<Outcome> {
    let desc = &ctx.inputs.spacecraft;
    let cfg = &desc.satellite;
    let ratios = linspace(RATIO_RANGE.0, RATIO_RANGE.1, ctx.points(46, 10));
    let opts = BoundaryOptions::default();
    let bar = ctx.progress.task(1, "fig5 c_d bands");
    let series = series_of::fig5(desc, &ratios, &cfg.spin_rates, &opts, &tick(bar.as_ref()))?;
    bar.finish();
    let mut lines = Vec::new();
    for (i, s) in series.iter().enumerate() {
        let x: Vec<f64> = s.points.iter().map(|p| p.band.inertia_ratio).collect();
        let lo = s
            .points
            .iter()
            .map(|p| p.lower_lb_s_per_ft.unwrap_or(f64::NAN))
            .collect();
        let hi = s
            .points
            .iter()
            .map(|p| p.upper_lb_s_per_ft.unwrap_or(f64::NAN))
            .collect();
        let w = s.spin_rate;
        lines.push(
            Series::new(
                format!("ω_s = {w} rad/s: lower c_d1"),
                Style::Line,
                x.clone(),
                lo,
            )
            .color(i),
        );
        lines.push(
            Series::new(format!("ω_s = {w} rad/s: upper c_d2"), Style::Dashed, x, hi).color(i),
        );
    }
    let cd = nutate_units::n_s_per_m_to_lbf_s_per_ft(cfg.damper.damping_coefficient);
    lines.push(
        Series::new(
            format!("configured c_d = {cd:.3} lb-s/ft"),
            Style::Dashed,
            vec![RATIO_RANGE.0, RATIO_RANGE.1],
            vec![cd, cd],
        )
        .color(7),
    );
    let plot = Plot {
        id: "fig5".into(),
        title: "Fig. 5: c_d stability boundaries, rigid array, Re(N) > 0".into(),
        x: Axis::linear("inertia ratio R = I_s/√(I₁I₂)", ""),
        y: Axis::log("damper coefficient c_d", "lb-s/ft"),
        y_range: None,
        series: lines,
    };
    let mut data = FigureData {
        plots: vec![plot],
        ..FigureData::default()
    };
    data.findings.extend(band_findings(&series));
    data.notes.push(format!(
        "c_d searched over [{:.0e}, {:.0e}] lb-s/ft (outside: open / unbounded); boundaries \
         by root finding on the tracked nutation eigenvalue to {:.0e} relative.",
        nutate_units::n_s_per_m_to_lbf_s_per_ft(opts.cd_min),
        nutate_units::n_s_per_m_to_lbf_s_per_ft(opts.cd_max),
        opts.cd_rel_tol
    ));
    Ok(Outcome::Computed(data))
}

/// The Fig. 5 claims: a finite band below R = 1 that widens towards 1, a lowest R, and no
/// upper limit above 1.
///
/// Grid points within 1e-6 of R = 1 belong to neither side: there the rotor-relative
/// nutation frequency vanishes, the fuel does nothing and the band is unbounded both ways.
fn band_findings(series: &[series_of::Fig5Series]) -> Vec<Finding> {
    const AT_ONE: f64 = 1e-6;
    let below: Vec<&series_of::Fig5Point> = series
        .iter()
        .flat_map(|s| &s.points)
        .filter(|p| p.band.inertia_ratio < 1.0 - AT_ONE && p.band.stable_somewhere)
        .collect();
    let finite = below
        .iter()
        .filter(|p| p.band.lower.is_some() && p.band.upper.is_some())
        .count();
    let open: Vec<String> = below
        .iter()
        .filter(|p| p.band.lower.is_none() || p.band.upper.is_none())
        .map(|p| {
            format!(
                "R = {:.3} at ω_s = {}",
                p.band.inertia_ratio, p.band.spin_rate
            )
        })
        .collect();
    let mut widening = (0, 0);
    for s in series {
        let widths: Vec<f64> = s
            .points
            .iter()
            .filter(|p| p.band.inertia_ratio < 1.0 - AT_ONE)
            .filter_map(|p| Some((p.band.upper? / p.band.lower?).ln()))
            .collect();
        for w in widths.windows(2) {
            widening.1 += 1;
            widening.0 += usize::from(w[1] > w[0]);
        }
    }
    let above: Vec<&series_of::Fig5Point> = series
        .iter()
        .flat_map(|s| &s.points)
        .filter(|p| p.band.inertia_ratio > 1.0 + AT_ONE)
        .collect();
    let open_above = above
        .iter()
        .filter(|p| p.band.stable_somewhere && p.band.upper.is_none())
        .count();
    let lowest: Vec<String> = series
        .iter()
        .map(|s| match s.lowest_ratio {
            Some(r) => format!("R = {r:.4} at ω_s = {}", s.spin_rate),
            None => format!("none in range at ω_s = {}", s.spin_rate),
        })
        .collect();
    let all_lowest = series.iter().all(|s| s.lowest_ratio.is_some());
    let ratio = |a: usize, b: usize| format!("{a} of {b}");
    vec![
        Finding {
            claim: "cd-band",
            computed: format!(
                "finite band (both c_d1 and c_d2) at {} stabilizable grid points with R < 1{}",
                ratio(finite, below.len()),
                if open.is_empty() {
                    String::new()
                } else {
                    format!(
                        "; a limit lies outside the searched c_d range at {}",
                        open.join(", ")
                    )
                }
            ),
            verdict: if finite == below.len() && finite > 0 {
                Verdict::Agrees
            } else {
                Verdict::Partly
            },
            why: "c_d limits found by root finding on the nutation growth rate at each (R, ω_s); \
                  near R = 1 the band outgrows any finite search range, so such points confirm \
                  the claim only in part"
                .into(),
        },
        Finding {
            claim: "cd-band-widens",
            computed: format!(
                "ln(c_d2/c_d1) grows with R in {} grid steps below R = 1",
                ratio(widening.0, widening.1)
            ),
            verdict: if widening.0 == widening.1 && widening.1 > 0 {
                Verdict::Agrees
            } else {
                Verdict::Partly
            },
            why: "band width on a log scale compared between neighbouring R".into(),
        },
        Finding {
            claim: "lowest-ratio",
            computed: format!("lowest stabilizable inertia ratio: {}", lowest.join(", ")),
            verdict: if all_lowest {
                Verdict::Agrees
            } else {
                Verdict::Partly
            },
            why: "Brent on R of the most stabilizing growth rate min over c_d of Re(N)".into(),
        },
        Finding {
            claim: "above-one",
            computed: format!(
                "no upper c_d limit at {} grid points with R > 1",
                ratio(open_above, above.len())
            ),
            verdict: if open_above == above.len() && !above.is_empty() {
                Verdict::Agrees
            } else {
                Verdict::Partly
            },
            why: format!(
                "above R = 1 the band is open up to the search limit (all R > 1 points stable: {})",
                above.iter().all(|p| p.band.stable_somewhere)
            ),
        },
    ]
}

/// Fig. 7: −Re(N) of the nutation mode against R for each spin rate at the configured c_d
/// (each spin rate one eigenvalue path tracked in R by the library).
pub fn fig7(ctx: &Ctx) -> Result<Outcome> {
    let desc = &ctx.inputs.spacecraft;
    let cfg = &desc.satellite;
    let ratios = linspace(RATIO_RANGE.0, RATIO_RANGE.1, ctx.points(91, 19));
    let bar = ctx.progress.task(1, "fig7 −Re(N) vs R");
    let paths = series_of::fig7(desc, &ratios, &cfg.spin_rates, &tick(bar.as_ref()))?;
    bar.finish();
    let curves: Vec<Vec<f64>> = paths
        .iter()
        .map(|p| p.iter().map(|q| q.decay_rate).collect())
        .collect();
    let series = curves
        .iter()
        .zip(&cfg.spin_rates)
        .enumerate()
        .map(|(i, (y, w))| {
            Series::new(
                format!("ω_s = {w} rad/s"),
                Style::Line,
                ratios.clone(),
                y.clone(),
            )
            .color(i)
        })
        .collect();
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

/// Fig. 10: the inertia-ratio boundary with damping only in the rotor (the damper locked:
/// "damping efficiency reduced to zero"), rigid; the flexible curve is added by
/// [`super::flexible::fig10_flexible`] when that capability exists.
pub fn fig10(ctx: &Ctx) -> Result<Outcome> {
    let mut desc = ctx.inputs.spacecraft.clone();
    desc.satellite.damper.mode = BodyMode::Locked;
    let (lo, hi) = desc
        .satellite
        .spin_rates
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &w| {
            (a.min(w), b.max(w))
        });
    let spins = linspace(0.5 * lo, 1.5 * hi, ctx.points(21, 5));
    let bar = ctx.progress.task(1, "fig10 R boundary");
    let points = series_of::fig10_rigid(
        &desc,
        &spins,
        &BoundaryOptions::default(),
        &tick(bar.as_ref()),
    )?;
    bar.finish();
    let get = |f: fn(&series_of::Fig10Point) -> Option<f64>| -> Vec<f64> {
        points.iter().map(|p| f(p).unwrap_or(f64::NAN)).collect()
    };
    // The rigid boundary (Re N > 0) coincides with the harmonic-mean rule to 1e-8: it is
    // drawn as markers on top of the rule's dashed line, so neither hides the other.
    let mut series = vec![
        Series::new(
            "harmonic-mean rule 2√(I₁I₂)/(I₁+I₂) (dashed; the rigid Re(N) > 0 markers lie on it)",
            Style::Dashed,
            spins.clone(),
            get(|p| p.harmonic_rule),
        )
        .color(2),
        Series::new(
            "rigid, Re(N) > 0",
            Style::Points,
            spins.clone(),
            get(|p| p.boundary),
        )
        .color(0),
        Series::new(
            "rigid, Re(N) > 10⁻⁶",
            Style::Points,
            spins.clone(),
            get(|p| p.boundary_eps),
        )
        .color(0),
        Series::new(
            "energy-sink rule (I₁+I₂)/(2√(I₁I₂)), Eq. 1",
            Style::Dashed,
            spins.clone(),
            get(|p| p.energy_sink_rule),
        )
        .color(3),
        Series::new(
            "geometric-mean rule R = 1, Eq. 2",
            Style::Dashed,
            spins.clone(),
            vec![1.0; spins.len()],
        )
        .color(7),
    ];
    let mut data = FigureData::default();
    data.findings.push(rigid_boundary_finding(&points));
    let (flexible, finding) = super::flexible::fig10_flexible(ctx, &spins)?;
    series.extend(flexible);
    data.findings.push(finding);
    data.plots.push(Plot {
        id: "fig10".into(),
        title: "Fig. 10: inertia-ratio stability boundary, damping in the rotor only".into(),
        x: Axis::linear("rotor spin rate ω_s", "rad/s"),
        y: Axis::linear("boundary inertia ratio R", ""),
        y_range: None,
        series,
    });
    Ok(Outcome::Computed(data))
}

/// `= x (spread d)` when `lo` and `hi` print alike to 4 decimals, else `between lo and hi`
/// (issue 15: "between 0.9749 and 0.9749" read as a misprint).
fn value_or_range(lo: f64, hi: f64) -> String {
    if format!("{lo:.4}") == format!("{hi:.4}") {
        format!("= {:.4} (spread {:.1e})", 0.5 * (lo + hi), hi - lo)
    } else {
        format!("between {lo:.4} and {hi:.4}")
    }
}

/// The paper: R = 1 for the rigid system. The model's boundary set beside the three rules.
fn rigid_boundary_finding(points: &[series_of::Fig10Point]) -> Finding {
    let found: Vec<&series_of::Fig10Point> =
        points.iter().filter(|p| p.boundary.is_some()).collect();
    let dev = |f: fn(&series_of::Fig10Point) -> Option<f64>| {
        found
            .iter()
            .filter_map(|p| Some((p.boundary? - f(p)?).abs()))
            .fold(0.0_f64, f64::max)
    };
    let (lo, hi) = found
        .iter()
        .filter_map(|p| p.boundary)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
            (a.min(r), b.max(r))
        });
    let from_one = dev(|_| Some(1.0));
    let from_harmonic = dev(|p| p.harmonic_rule);
    let from_sink = dev(|p| p.energy_sink_rule);
    // 1e-3: boundaries are solved to 1e-10; a larger gap is a model difference.
    let verdict = if found.is_empty() {
        Verdict::NotComputed
    } else if from_one < 1e-3 {
        Verdict::Agrees
    } else {
        Verdict::Disagrees
    };
    let closest = if from_harmonic <= from_sink.min(from_one) {
        "the harmonic-mean rule"
    } else if from_sink <= from_one {
        "the energy-sink rule (Eq. 1)"
    } else {
        "R = 1 (Eq. 2)"
    };
    Finding {
        claim: "rigid-ratio-boundary",
        computed: format!(
            "boundary R {} over {} spin rates; largest distance from \
             R = 1: {from_one:.4}, from the harmonic-mean rule: {from_harmonic:.2e}, from the \
             energy-sink rule: {from_sink:.4}",
            value_or_range(lo, hi),
            found.len()
        ),
        verdict,
        why: if verdict == Verdict::Disagrees {
            format!(
                "root finding in R with the damper locked and the fuel damping active; the \
                 computed boundary follows {closest}, not Eq. 2's R = 1, for this asymmetric \
                 platform (I₁ ≠ I₂); for I₁ = I₂ all three rules coincide"
            )
        } else {
            format!("root finding in R with the damper locked; the boundary follows {closest}")
        },
    }
}
