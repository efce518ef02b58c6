//! The flexible-array results (hybrid coordinates, [`crate::series::flexible`]): Figs. 6, 8,
//! 9 and the flexible curve of Fig. 10.
//!
//! The arrays are the library's presets: the low-frequency array (`ArrayConfig::default`) and
//! the high-frequency one (`ArrayConfig::high_frequency`), calibrated by `nutate-modes` to the
//! first frequencies of the Fig. 6 caption. The caption's frequencies are shown beside the
//! computed ones as the paper's reference values.

use super::Ctx;
use crate::error::Result;
use crate::model::{Axis, FigureData, Finding, Outcome, Plot, Series, Style, Table, Verdict};
use crate::series::flexible::{
    self as figures, ArrayKind, BoundaryCorner, BoundaryCurve, Fig6Options, Fig10Options, Limit,
    PerformanceCurve,
};
use nutate_damping::BodyMode;
use nutate_modes::{ArrayConfig, ModeClass, calibrate, natural_frequencies_hz};
use nutate_spacecraft::{FlexibleConfig, ModeCounts, SatelliteConfig};
use nutate_stability::boundary::CdBoundaries;
use nutate_stability::sweep::linspace;
use nutate_units::n_s_per_m_to_lbf_s_per_ft as lb;

/// First bending and twisting frequencies of an array [Hz]: the resonances the nutation can
/// meet (the lateral ones lie far above every nutation frequency here).
fn resonances(a: &ArrayConfig, n: usize) -> Result<Vec<f64>> {
    let mut f = natural_frequencies_hz(a, ModeClass::Bending, n)?;
    f.extend(natural_frequencies_hz(a, ModeClass::Twisting, n)?);
    Ok(f)
}

/// Relative distance of `f` from the nearest of `freqs`.
fn detuning(f: f64, freqs: &[f64]) -> f64 {
    freqs
        .iter()
        .map(|&g| (f / g - 1.0).abs())
        .fold(f64::INFINITY, f64::min)
}

/// Fig. 6: c_d boundaries, rigid and with the low- and high-frequency arrays.
pub fn fig6(ctx: &Ctx) -> Result<Outcome> {
    let base = &ctx.inputs.spacecraft.satellite;
    let mut opts = Fig6Options::default();
    if ctx.quick {
        opts.ratios = linspace(0.3, 1.0, 8);
        opts.refine = None;
    }
    let kinds = [ArrayKind::Rigid, ArrayKind::Low, ArrayKind::High];
    let bar = ctx
        .progress
        .task(kinds.len() as u64, "fig6 flexible c_d bands");
    let mut curves: Vec<BoundaryCurve> = Vec::new();
    for kind in kinds {
        let o = Fig6Options {
            arrays: vec![kind],
            ..opts.clone()
        };
        curves.extend(figures::fig6(base, &o)?);
        bar.inc(1);
    }
    bar.finish();

    let mut series = Vec::new();
    for (i, c) in curves.iter().enumerate() {
        let x: Vec<f64> = c.points.iter().map(|p| p.inertia_ratio).collect();
        let get = |f: fn(&CdBoundaries) -> Option<f64>| {
            c.points
                .iter()
                .map(|p| f(p).map_or(f64::NAN, lb))
                .collect::<Vec<_>>()
        };
        let name = format!("{}, ω_s = {} rad/s", kind_name(c.array), c.spin_rate);
        series.push(Series::new(name, Style::Line, x.clone(), get(|p| p.lower)).color(i));
        series.push(Series::new("", Style::Dashed, x, get(|p| p.upper)).color(i));
    }
    let plot = Plot {
        id: "fig6".into(),
        title: "Fig. 6: c_d boundaries, Re(N) > 10⁻⁴ (solid c_d1, dashed c_d2)".into(),
        x: Axis::linear("inertia ratio R = I_s/√(I₁I₂)", ""),
        y: Axis::log("damper coefficient c_d", "lb-s/ft"),
        y_range: None,
        series,
    };

    let low = ArrayConfig::default();
    let high = ArrayConfig::high_frequency();
    let mut data = FigureData {
        plots: vec![plot],
        ..FigureData::default()
    };
    let (finding, table) = array_frequencies(&low, &high)?;
    data.findings.push(finding);
    data.tables.push(table);
    let corners = low_array_corners(base, &opts, &curves)?;
    data.findings.extend(boundary_shift_findings(
        &curves,
        &resonances(&low, 1)?,
        &resonances(&high, 1)?,
        &corners,
        &resolution_summary(&opts, &curves),
    ));
    data.notes.push(format!(
        "One mode per class and wing (1,1,1), no array damping; ε = {:.0e} 1/s; c_d scanned \
         {} points per decade over [{:.0e}, {:.0e}] lb-s/ft and refined by Brent.",
        opts.scan.epsilon,
        opts.scan.cd_per_decade,
        lb(opts.scan.cd_range.0),
        lb(opts.scan.cd_range.1)
    ));
    data.notes.push(resolution_note(&opts, &curves));
    Ok(Outcome::Computed(data))
}

/// The Fig. 6 R window around the low-array resonance at ω_s = 7.65 and 9.65 rad/s (f_N from
/// 0.37 to 0.77 Hz), where its corners are sought.
const CORNER_WINDOW: (f64, f64) = (0.30, 0.50);

/// The sharpest corner of each low-array lower limit c_d1 in [`CORNER_WINDOW`] (the paper's
/// "inflection point"), with the modes there.
fn low_array_corners(
    base: &SatelliteConfig,
    opts: &Fig6Options,
    curves: &[BoundaryCurve],
) -> Result<Vec<BoundaryCorner>> {
    let ev = ArrayKind::Low.family(base, opts.counts, 0.0)?;
    let mut out = Vec::new();
    for c in curves.iter().filter(|c| c.array == ArrayKind::Low) {
        if let Some(k) =
            figures::sharpest_corner(&ev, c, Limit::Lower, CORNER_WINDOW, opts.scan.epsilon)?
        {
            out.push(k);
        }
    }
    Ok(out)
}

/// The resolution in a few words, for the claim text.
fn resolution_summary(opts: &Fig6Options, curves: &[BoundaryCurve]) -> String {
    let n = curves.iter().map(|c| c.point_count);
    let (lo, hi) = (n.clone().min().unwrap_or(0), n.max().unwrap_or(0));
    match &opts.refine {
        Some(r) => format!(
            "curves refined in R to {} decade of c_d ({lo}–{hi} points each, cliffs located to \
             ΔR = {:.1e})",
            r.tolerance_decades,
            2.0 * r.min_spacing
        ),
        None => format!("uniform R grid of {} points", opts.ratios.len()),
    }
}

/// How finely the curves were computed in R (the plot's resolution).
fn resolution_note(opts: &Fig6Options, curves: &[BoundaryCurve]) -> String {
    let counts: Vec<String> = curves
        .iter()
        .map(|c| {
            format!(
                "{} ω_s = {}: {}",
                kind_name(c.array),
                c.spin_rate,
                c.point_count
            )
        })
        .collect();
    match &opts.refine {
        Some(r) => format!(
            "Resolution in R: start grid of {} points, each interval bisected while its \
             midpoint's c_d1 or c_d2 is off the straight segment by more than {} decade \
             (0.1–0.2 % of the plot's height) or the stable set changes shape, two levels \
             always, down to ΔR = {:.1e}; steeper cliffs are located to ΔR = {:.1e}. Points per \
             curve: {}.",
            opts.ratios.len(),
            r.tolerance_decades,
            r.min_spacing,
            2.0 * r.min_spacing,
            counts.join(", ")
        ),
        None => format!(
            "Resolution in R: uniform grid of {} points (not refined). Points per curve: {}.",
            opts.ratios.len(),
            counts.join(", ")
        ),
    }
}

fn kind_name(k: ArrayKind) -> &'static str {
    match k {
        ArrayKind::Rigid => "rigid",
        ArrayKind::Low => "low-frequency array",
        ArrayKind::High => "high-frequency array",
    }
}

/// The calibrated arrays' frequencies beside the Fig. 6 caption's (paper, reference).
fn array_frequencies(low: &ArrayConfig, high: &ArrayConfig) -> Result<(Finding, Table)> {
    // Fig. 6 caption, cps (paper values, shown as reference only).
    const PAPER: [(&str, [f64; 7]); 2] = [
        ("low", [0.513, 1.064, 1.627, 0.542, 1.095, 1.651, 4.52]),
        ("high", [1.026, 2.127, 3.255, 1.084, 2.189, 3.301, 8.375]),
    ];
    let mut rows = Vec::new();
    // (relative difference, "array mode") of the first modes and of the higher ones.
    let (mut worst_first, mut worst_higher) = ((0.0_f64, String::new()), (0.0_f64, String::new()));
    for ((name, paper), a) in PAPER.iter().zip([low, high]) {
        let f = nutate_modes::array_frequencies(a)?;
        let computed = [
            f.bending.first(),
            f.bending.get(1),
            f.bending.get(2),
            f.twisting.first(),
            f.twisting.get(1),
            f.twisting.get(2),
            f.lateral.first(),
        ];
        let labels = [
            "bending 1",
            "bending 2",
            "bending 3",
            "twisting 1",
            "twisting 2",
            "twisting 3",
            "lateral 1",
        ];
        for (k, (label, (&p, c))) in labels.iter().zip(paper.iter().zip(computed)).enumerate() {
            let c = c.copied().unwrap_or(f64::NAN);
            let rel = c / p - 1.0;
            let slot = if matches!(k, 0 | 3 | 6) {
                &mut worst_first
            } else {
                &mut worst_higher
            };
            // A NaN difference (missing mode) counts as the worst.
            if rel.is_nan() || rel.abs() > slot.0 {
                *slot = (rel.abs(), format!("{name} {label}"));
            }
            rows.push(vec![
                (*name).to_string(),
                (*label).to_string(),
                format!("{p}"),
                format!("{c:.4}"),
                format!("{:+.2} %", 100.0 * rel),
            ]);
        }
    }
    let table1 = ArrayConfig::table1();
    let (_, wmax) = calibrate::max_first_frequency(&table1, ModeClass::Bending)?;
    let table = Table {
        title: "Array natural frequencies [Hz]: Fig. 6 caption (paper, reference) and computed"
            .into(),
        header: vec![
            "array".into(),
            "mode".into(),
            "paper".into(),
            "computed".into(),
            "difference".into(),
        ],
        rows,
    };
    let finding = Finding {
        claim: "array-frequencies",
        computed: format!(
            "first mode of each class: largest difference {:.2} % ({}); higher modes: largest \
             {:.2} % ({}); the Table 1 booms cannot reach 0.513 Hz at any tension (at most \
             {:.3} Hz), so the calibrated low-frequency array has EI = {:.0} N m² (Table 1: \
             {:.1} N m²)",
            100.0 * worst_first.0,
            worst_first.1,
            100.0 * worst_higher.0,
            worst_higher.1,
            nutate_units::rad_s_to_hz(wmax),
            low.boom_bending_stiffness,
            table1.boom_bending_stiffness
        ),
        verdict: if worst_first.0 < 0.01 && worst_higher.0 < 0.01 {
            Verdict::Agrees
        } else if worst_first.0 < 0.01 {
            Verdict::Partly
        } else {
            Verdict::Disagrees
        },
        why: "the low array's boom stiffness, tension and blanket shear stiffness are solved \
              for the caption's first bending, twisting and lateral frequencies; the high array \
              scales tension and boom stiffness by 4 (bending and twisting double exactly, the \
              shear stiffness is not rescaled); higher modes are predictions (agrees: every \
              mode within 1 %)"
            .into(),
    };
    Ok((finding, table))
}

/// |ln(c_flex/c_rigid)| of the lower and upper limits at one point; infinite when one side
/// has the limit and the other not (the stable set changed shape).
fn shifts(flex: &CdBoundaries, rigid: &CdBoundaries) -> [f64; 2] {
    let one = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) => (a / b).ln().abs(),
        (None, None) => 0.0,
        _ => f64::INFINITY,
    };
    if flex.stable_somewhere != rigid.stable_somewhere {
        return [f64::INFINITY; 2];
    }
    [one(flex.lower, rigid.lower), one(flex.upper, rigid.upper)]
}

/// Fig. 6 claims: small shifts far below the array frequencies, large within ~25 %.
///
/// The two limits are reported apart: the upper one is set by the damper against the fuel at
/// rates well above ε, the lower one by rates comparable to ε = 10⁻⁴ 1/s, so small changes of
/// the growth rate move it by large factors.
fn boundary_shift_findings(
    curves: &[BoundaryCurve],
    low_f: &[f64],
    high_f: &[f64],
    corners: &[BoundaryCorner],
    resolution: &str,
) -> Vec<Finding> {
    // (detuning, below every array frequency, [lower, upper] shifts) for every flexible point
    // against the rigid twin at the same (R, ω_s). Refined curves differ in their R points;
    // the start grid and its first two bisection levels are common to all (the same R
    // values, bit for bit), and only those are compared (no interpolation error).
    let mut pts = Vec::new();
    for c in curves.iter().filter(|c| c.array != ArrayKind::Rigid) {
        let freqs = if c.array == ArrayKind::Low {
            low_f
        } else {
            high_f
        };
        let twin = curves
            .iter()
            .find(|r| r.array == ArrayKind::Rigid && (r.spin_rate - c.spin_rate).abs() < 1e-12);
        let Some(r) = twin else { continue };
        for p in &c.points {
            let Some(q) = r
                .points
                .iter()
                .find(|q| (q.inertia_ratio - p.inertia_ratio).abs() <= 1e-12)
            else {
                continue;
            };
            let below = freqs.iter().all(|&g| p.nutation_frequency_hz < g);
            pts.push((
                detuning(p.nutation_frequency_hz, freqs),
                below,
                shifts(p, q),
            ));
        }
    }
    let far = |d: f64, below: bool| below && d > 0.5;
    let near = |d: f64, _: bool| d <= 0.25;
    let between = |d: f64, _: bool| d > 0.25 && d <= 0.5;
    // Per limit: the largest finite shift, and how many points have the limit on one side
    // only (the band vanished, or the limit left the scanned c_d range at a slightly different
    // R): those are counted, not folded into the largest shift.
    let group = |f: &dyn Fn(f64, bool) -> bool| {
        let sel: Vec<&[f64; 2]> = pts.iter().filter(|p| f(p.0, p.1)).map(|p| &p.2).collect();
        let max = |k: usize| {
            sel.iter()
                .map(|s| s[k])
                .filter(|v| v.is_finite())
                .fold(0.0_f64, f64::max)
        };
        let changed = |k: usize| sel.iter().filter(|s| !s[k].is_finite()).count();
        (sel.len(), [max(0), max(1)], [changed(0), changed(1)])
    };
    let (n_far, s_far, c_far) = group(&far);
    let (n_near, s_near, c_near) = group(&near);
    let (n_between, s_between, c_between) = group(&between);
    let pct = |s: f64, changed: usize| {
        let v = if s.exp() < 2.0 {
            format!("{:.1} %", 100.0 * (s.exp() - 1.0))
        } else {
            format!("×{:.1}", s.exp())
        };
        if changed > 0 {
            format!("{v} (present on one side only at {changed} points)")
        } else {
            v
        }
    };
    let both = |s: [f64; 2], c: [usize; 2]| {
        format!(
            "upper c_d2 {}, lower c_d1 {}",
            pct(s[1], c[1]),
            pct(s[0], c[0])
        )
    };
    // Agrees: both limits within 1 % (the flexible issue's criterion); partly: the
    // well-conditioned upper limit within 10 %.
    let far_verdict = if n_far == 0 {
        Verdict::NotComputed
    } else if s_far[0] < 0.01 && s_far[1] < 0.01 {
        Verdict::Agrees
    } else if s_far[1] < 0.1 {
        Verdict::Partly
    } else {
        Verdict::Disagrees
    };
    // Near resonance: some limit moves by more than 10 % and by ten times its far shift.
    let marked = |near: [f64; 2], other: [f64; 2]| {
        (0..2).any(|k| near[k] > 0.1 && near[k] > 10.0 * other[k])
    };
    // The inflection part: the main nutation mode at the sharpest corner of c_d1 within 10 %
    // of 0.5 Hz ("approximately 0.5 cps", one significant digit).
    let corner_ok = !corners.is_empty()
        && corners
            .iter()
            .all(|k| (k.nutation_mode.frequency_hz / 0.5 - 1.0).abs() <= 0.1);
    let resonance_verdict = if n_near == 0 {
        Verdict::NotComputed
    } else if marked(s_near, s_far) && corner_ok {
        Verdict::Agrees
    } else if marked(s_near, s_far) || s_near[0] > 0.1 || s_near[1] > 0.1 {
        Verdict::Partly
    } else {
        Verdict::Disagrees
    };
    let band_verdict = if n_near == 0 || n_between == 0 {
        Verdict::NotComputed
    } else if marked(s_near, s_between) {
        Verdict::Agrees
    } else {
        Verdict::Partly
    };
    vec![
        Finding {
            claim: "flex-far",
            computed: format!(
                "{n_far} points with the nutation frequency below half of every array \
                 frequency: largest shift from rigid {}",
                both(s_far, c_far)
            ),
            verdict: far_verdict,
            why: "flexible and rigid c_d boundaries at the same (R, ω_s); agrees: both within \
                  1 %; partly: the upper limit within 10 % (the lower one is set by growth \
                  rates comparable to ε and moves by larger factors)"
                .into(),
        },
        Finding {
            claim: "flex-resonance",
            computed: format!(
                "{resolution}: {n_near} points within 25 % of an array frequency: largest shift \
                 {}; far below resonance: {}; {}",
                both(s_near, c_near),
                both(s_far, c_far),
                corner_text(corners)
            ),
            verdict: resonance_verdict,
            why: "agrees when a limit moves by more than 10 % near resonance and by ten times \
                  its shift far from it, and the main nutation mode at the sharpest corner of \
                  the low-array c_d1 (R ∈ [0.30, 0.50], curves refined to the plot tolerance, \
                  corner located to the minimum spacing) is within 10 % of 0.5 Hz; partly when \
                  only the shifts hold"
                .into(),
        },
        Finding {
            claim: "flex-25-percent",
            computed: format!(
                "largest shift at detuning ≤ 25 % ({n_near} points): {}; 25–50 % ({n_between}): \
                 {}",
                both(s_near, c_near),
                both(s_between, c_between)
            ),
            verdict: band_verdict,
            why: "detuning |f_N/f_n − 1| of the Eq. 3 nutation frequency from the nearest first \
                  bending or twisting frequency; agrees when the shift within 25 % exceeds ten \
                  times that at 25–50 %"
                .into(),
        },
    ]
}

/// The corners of the low-array c_d1 curves and the modes that set the boundary there.
fn corner_text(corners: &[BoundaryCorner]) -> String {
    let one = |k: &BoundaryCorner| {
        let crit: Vec<String> = k
            .critical_modes
            .iter()
            .map(|m| format!("{:.3}", m.frequency_hz))
            .collect();
        format!(
            "ω_s = {} at R = {:.4} (Eq. 3 f_N {:.3} Hz): main nutation mode {:.3} Hz, boundary \
             set by modes at {} Hz",
            k.spin_rate,
            k.inertia_ratio,
            k.eq3_frequency_hz,
            k.nutation_mode.frequency_hz,
            crit.join(", ")
        )
    };
    if corners.is_empty() {
        return "no corner of the low-array c_d1 found".into();
    }
    format!(
        "sharpest corner of the low-array c_d1 (the paper's inflection): {}",
        corners.iter().map(one).collect::<Vec<_>>().join("; ")
    )
}

/// −Re(N) curves with the rigid twin (same wing geometry) as dashed reference.
fn performance_plot(
    id: &str,
    title: &str,
    flex: &[PerformanceCurve],
    rigid: &[PerformanceCurve],
) -> Plot {
    let mut series = Vec::new();
    for (i, (f, r)) in flex.iter().zip(rigid).enumerate() {
        let x = |c: &PerformanceCurve| c.points.iter().map(|p| p.inertia_ratio).collect::<Vec<_>>();
        let y = |c: &PerformanceCurve| c.points.iter().map(|p| p.minus_re_n).collect::<Vec<_>>();
        series.push(
            Series::new(
                format!("flexible, ω_s = {} rad/s", f.spin_rate),
                Style::Line,
                x(f),
                y(f),
            )
            .color(i),
        );
        series.push(
            Series::new(
                format!("rigid, ω_s = {} rad/s", r.spin_rate),
                Style::Dashed,
                x(r),
                y(r),
            )
            .color(i),
        );
    }
    Plot {
        id: id.into(),
        title: title.into(),
        x: Axis::linear("inertia ratio R = I_s/√(I₁I₂)", ""),
        y: Axis::linear("−Re(N)", "1/s"),
        y_range: None,
        series,
    }
}

/// The R grid of Figs. 8 and 9.
fn performance_grid(ctx: &Ctx) -> Vec<f64> {
    if ctx.quick {
        linspace(0.25, 1.05, 17)
    } else {
        figures::performance_ratios()
    }
}

/// Flexible and rigid-twin performance curves for one array damping ratio.
fn performance_pair(
    ctx: &Ctx,
    zeta: f64,
    what: &str,
) -> Result<(Vec<PerformanceCurve>, Vec<PerformanceCurve>)> {
    let base = &ctx.inputs.spacecraft.satellite;
    let ratios = performance_grid(ctx);
    let spins = figures::PERFORMANCE_SPIN_RATES;
    let bar = ctx.progress.task(2, what);
    let f = FlexibleConfig::new(ModeCounts::new(2, 2, 1), zeta);
    let flex = figures::performance(base, Some(&f), &spins, &ratios)?;
    bar.inc(1);
    let rigid = figures::performance(base, None, &spins, &ratios)?;
    bar.finish();
    Ok((flex, rigid))
}

/// The deepest drop of flexible −Re(N) relative to rigid, and the nutation frequency there.
fn deepest_drop(
    flex: &[PerformanceCurve],
    rigid: &[PerformanceCurve],
) -> Option<(f64, f64, f64, f64)> {
    let mut best: Option<(f64, f64, f64, f64)> = None;
    for (f, r) in flex.iter().zip(rigid) {
        for (p, q) in f.points.iter().zip(&r.points) {
            if q.minus_re_n > 0.0 {
                let ratio = p.minus_re_n / q.minus_re_n;
                if best.is_none_or(|b| ratio < b.0) {
                    best = Some((ratio, p.nutation_frequency_hz, p.inertia_ratio, f.spin_rate));
                }
            }
        }
    }
    best
}

/// Fig. 8: −Re(N) with the (2,2,1) low-frequency array, no array damping.
pub fn fig8(ctx: &Ctx) -> Result<Outcome> {
    let (flex, rigid) = performance_pair(ctx, 0.0, "fig8 flexible −Re(N)")?;
    let freqs = resonances(&ArrayConfig::default(), 2)?;
    let plot = performance_plot(
        "fig8",
        "Fig. 8: −Re(N), flexible (2,2,1) low-frequency array, 0 % array damping",
        &flex,
        &rigid,
    );
    let mut data = FigureData {
        plots: vec![plot],
        ..FigureData::default()
    };
    let finding =
        match deepest_drop(&flex, &rigid) {
            Some((ratio, f_n, r, w)) => {
                let d = detuning(f_n, &freqs);
                Finding {
                claim: "flex-drop",
                computed: format!(
                    "deepest drop: flexible −Re(N) = {:.2} × rigid at R = {r:.3}, ω_s = {w}, \
                     where the nutation mode is at {f_n:.3} Hz ({:.1} % from the nearest array \
                     frequency; array bending/twisting {:?} Hz)",
                    ratio,
                    100.0 * d,
                    freqs.iter().map(|f| (f * 1000.0).round() / 1000.0).collect::<Vec<_>>()
                ),
                verdict: if ratio < 0.5 && d <= 0.25 { Verdict::Agrees } else { Verdict::Partly },
                why: "agrees when the decay rate falls below half the rigid one within 25 % of an \
                      array frequency"
                    .into(),
            }
            }
            None => Finding {
                claim: "flex-drop",
                computed: "no rigid point with a decaying nutation mode".into(),
                verdict: Verdict::NotComputed,
                why: "nothing to compare".into(),
            },
        };
    data.findings.push(finding);
    Ok(Outcome::Computed(data))
}

/// Fig. 9: as Fig. 8 with 0.2 % critical damping in each array mode.
pub fn fig9(ctx: &Ctx) -> Result<Outcome> {
    let (damped, rigid) = performance_pair(ctx, 0.002, "fig9 damped-array −Re(N)")?;
    let (undamped, _) = performance_pair(ctx, 0.0, "fig9 undamped reference")?;
    let plot = performance_plot(
        "fig9",
        "Fig. 9: −Re(N), flexible (2,2,1) low-frequency array, 0.2 % array damping",
        &damped,
        &rigid,
    );
    // Points unstable without array damping and stable with it.
    let mut rescued = Vec::new();
    let mut total = 0;
    for (d, u) in damped.iter().zip(&undamped) {
        for (p, q) in d.points.iter().zip(&u.points) {
            total += 1;
            if p.stable && !q.stable {
                rescued.push(format!(
                    "R = {:.2} at ω_s = {}",
                    p.inertia_ratio, d.spin_rate
                ));
            }
        }
    }
    let drop_u = deepest_drop(&undamped, &rigid).map_or(f64::NAN, |d| d.0);
    let drop_d = deepest_drop(&damped, &rigid).map_or(f64::NAN, |d| d.0);
    let mut data = FigureData {
        plots: vec![plot],
        ..FigureData::default()
    };
    data.findings.push(Finding {
        claim: "array-damping-masks",
        computed: format!(
            "deepest flexible/rigid decay-rate ratio: {drop_u:.2} without array damping, \
             {drop_d:.2} with 0.2 %; {} of {total} points are unstable without array damping \
             and stable with it{}",
            rescued.len(),
            rescued
                .first()
                .map_or(String::new(), |r| format!(" (first: {r})"))
        ),
        verdict: if drop_d > drop_u && !rescued.is_empty() {
            Verdict::Agrees
        } else if drop_d > drop_u {
            Verdict::Partly
        } else {
            Verdict::Disagrees
        },
        why: "the same (R, ω_s) grid with ζ = 0 and ζ = 0.002 in every array mode; agrees when \
              the damping lifts the drop and is alone what keeps some points stable"
            .into(),
    });
    Ok(Outcome::Computed(data))
}

/// The flexible (1,1,1) high-frequency curve R*(ω_s) of Fig. 10, with the library's rigid
/// twin (same wing geometry and ε), as extra series for the rigid plot, and its finding.
pub fn fig10_flexible(ctx: &Ctx, spins: &[f64]) -> Result<(Vec<Series>, Finding)> {
    let mut base: SatelliteConfig = ctx.inputs.spacecraft.satellite.clone();
    base.damper.mode = BodyMode::Locked;
    let opts = Fig10Options {
        spin_rates: spins.to_vec(),
        ..Fig10Options::default()
    };
    let bar = ctx.progress.task(2, "fig10 flexible R*");
    let points = figures::fig10(&base, &opts)?;
    bar.inc(1);
    // The array-driven instabilities above R = 1 grow at 1e-9 – 3e-7 1/s, under the caption's
    // ε = 1e-6: the same boundary with ε = 1e-8 shows them (docs/flexible.md, 2.2 (d)).
    let mut fine = opts.clone();
    fine.scan.epsilon = 1e-8;
    let fine_points = figures::fig10(&base, &fine)?;
    bar.finish();
    let fine_star: Vec<f64> = fine_points
        .iter()
        .map(|p| p.flexible.unwrap_or(f64::NAN))
        .collect();
    let fine_range = fine_star
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let get = |f: fn(&figures::Fig10Point) -> Option<f64>| -> Vec<f64> {
        points.iter().map(|p| f(p).unwrap_or(f64::NAN)).collect()
    };
    let series = vec![
        Series::new(
            "flexible (1,1,1) high array R*, Re(N) > 10⁻⁶",
            Style::Line,
            spins.to_vec(),
            get(|p| p.flexible),
        )
        .color(1),
        Series::new(
            "rigid twin (same wing), Re(N) > 10⁻⁶ (on the ▲: the high array has the default's mass)",
            Style::Points,
            spins.to_vec(),
            get(|p| p.rigid),
        )
        .color(4),
        Series::new(
            "flexible R*, Re(N) > 10⁻⁸",
            Style::Dashed,
            spins.to_vec(),
            fine_star,
        )
        .color(1),
    ];
    let pairs: Vec<(f64, f64, f64)> = points
        .iter()
        .filter_map(|p| Some((p.spin_rate, p.flexible?, p.rigid?)))
        .collect();
    let min_gap = pairs
        .iter()
        .map(|p| p.1 - p.2)
        .fold(f64::INFINITY, f64::min);
    let max_gap = pairs
        .iter()
        .map(|p| p.1 - p.2)
        .fold(f64::NEG_INFINITY, f64::max);
    let min_star = pairs.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let verdict = if pairs.is_empty() {
        Verdict::NotComputed
    } else if min_gap >= -1e-6 && min_star >= 1.0 {
        Verdict::Agrees
    } else if min_gap >= -1e-6 {
        Verdict::Partly
    } else {
        Verdict::Disagrees
    };
    let finding = Finding {
        claim: "flex-ratio-boundary",
        computed: format!(
            "with the caption's ε = 10⁻⁶: R* − R_rigid between {min_gap:.4} and {max_gap:.4} \
             over {} spin rates, smallest R* {min_star:.4}; with ε = 10⁻⁸: R* from {:.4} to \
             {:.4}",
            pairs.len(),
            fine_range.0,
            fine_range.1
        ),
        verdict,
        why: format!(
            "boundaries by scan and Brent in R with the damper locked, the high-frequency array \
             undamped, one mode per class; verdict at the caption's ε: agrees when R* ≥ R_rigid \
             and R* ≥ 1 (the paper's statement), partly when only R* ≥ R_rigid{}",
            if fine_range.1 > 1.0 && min_star < 1.0 {
                "; R* > 1 appears only at ε = 10⁻⁸: the array-driven instabilities above R = 1 \
                 grow more slowly than the caption's ε in this model"
            } else {
                ""
            }
        ),
    };
    Ok((series, finding))
}
