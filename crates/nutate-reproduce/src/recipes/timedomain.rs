//! The nonlinear time-domain checks of the linearized equations: the lumped-mass nonlinear
//! model of `nutate_sim::lumped` at the near-resonant point of docs/flexible.md §2.3, and the
//! rigid nonlinear model of `nutate_sim::rigid` at the configuration's own point, each integrated by RK4 from a small nutation and set beside the
//! envelope ±A·exp(Re N·t) of the linear eigenvalue N.
//!
//! The plots carry the time history ω₁(t); the fitted and linear numbers go into the plot JSON
//! (`numbers`), the report table and the claims.

use super::Ctx;
use crate::error::{Result, Within, undetermined};
use crate::model::{Axis, FigureData, Finding, Outcome, Plot, Series, Style, Table, Verdict};
use nutate_core::ode::rk4_step;
use nutate_damping::BodyMode;
use nutate_modes::ArrayConfig;
use nutate_sim::lumped::{LumpedModel, Simulation, SimulationOptions};
use nutate_sim::rigid::{NonlinearModel, fit_nutation_rate};
use nutate_spacecraft::{AssemblyKind, FlexibleConfig, ModeCounts, SatelliteConfig, Spacecraft};
use nutate_stability::{AnalysisOptions, Solver, analyze};

/// Initial transverse rate |(ω₁, ω₂)| [rad/s]: the nonlinear terms shift the rate by
/// ≈ −21.5 |α̇|², 2e-7 relative here (docs/flexible.md §2.3).
const AMPLITUDE: f64 = 1e-4;
/// RK4 step [s]: halving it changes the fitted numbers by 1e-7 (§2.3).
const STEP: f64 = 0.01;
/// rad/s → mrad/s for the plotted rates.
const MRAD: f64 = 1e3;
/// Lumping error of the 8-strip model measured in docs/flexible.md §2.3 (relative, on Re N
/// and Im N), falling as h⁴ with the strip length h (ratios 14–21 per halving there).
const LUMPING_AT_8: (f64, f64) = (1.0e-5, 5.0e-7);
/// Tolerance = this × the h⁴-scaled lumping error: wide enough for the step, amplitude and
/// fit-window effects (each ≤ 2e-7), narrow enough that a wrong coupling term (a change of
/// the mode, ≥ 1e-3 at resonance) cannot pass.
const MARGIN: f64 = 10.0;
/// The rigid module's own test tolerance (crates/nutate-sim/tests/integration/rigid.rs, measured
/// 1e-5 at its hardest point): the energy-envelope fit of a window that starts with the damper
/// and fuel modes excited.
const RIGID_TOLERANCE: f64 = 1e-3;

/// The near-resonant point of docs/flexible.md §2.3 on the configured satellite: low array
/// (2,2,1) with ζ = 0.2 %, R = 0.42, ω_s = 7.65 rad/s (f_N = 0.511 Hz against the first
/// bending 0.513 Hz), damper active, fuel locked.
fn resonant_point(base: &SatelliteConfig) -> Spacecraft {
    let mut cfg = base.clone();
    cfg.rotor.inertia_ratio = Some(0.42);
    cfg.spin_rate = 7.65;
    cfg.damper.mode = BodyMode::Active;
    cfg.fuel.mode = BodyMode::Locked;
    cfg.flexible = FlexibleConfig::new(ModeCounts::new(2, 2, 1), 0.002);
    Spacecraft::new(cfg, ArrayConfig::default())
}

/// Least-squares amplitude A of y(t) ≈ e^{σt}(a cos ωt + b sin ωt) with σ, ω given: the
/// envelope height the eigenvalue predicts for this history (the only number taken from it).
fn envelope_amplitude(t: &[f64], y: &[f64], sigma: f64, omega: f64) -> Result<f64> {
    let (mut cc, mut cs, mut ss, mut yc, mut ys) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (&t, &y) in t.iter().zip(y) {
        let e = (sigma * t).exp();
        let (c, s) = (e * (omega * t).cos(), e * (omega * t).sin());
        cc += c * c;
        cs += c * s;
        ss += s * s;
        yc += y * c;
        ys += y * s;
    }
    let det = cc * ss - cs * cs;
    // Fewer than two independent samples leave the two-function fit undetermined.
    // NaN-safe: a NaN determinant fails the comparison and is refused too.
    let determined = det > 1e-12 * (cc * ss).max(f64::MIN_POSITIVE);
    if !determined {
        return Err(undetermined(format!(
            "envelope fit: {} samples do not determine the amplitude",
            t.len()
        )));
    }
    let a = (yc * ss - ys * cs) / det;
    let b = (ys * cc - yc * cs) / det;
    Ok(a.hypot(b))
}

/// The history ω₁(t) [mrad/s] and the eigenvalue's envelope ±A·exp(Re N·t) as plot series.
fn history_series(
    label: String,
    t: &[f64],
    w1: &[f64],
    sigma: f64,
    omega: f64,
) -> Result<Vec<Series>> {
    let a = envelope_amplitude(t, w1, sigma, omega)?;
    let env: Vec<f64> = t.iter().map(|&t| a * (sigma * t).exp() * MRAD).collect();
    let neg: Vec<f64> = env.iter().map(|v| -v).collect();
    Ok(vec![
        Series::new(
            label,
            Style::Line,
            t.to_vec(),
            w1.iter().map(|v| v * MRAD).collect(),
        )
        .color(0),
        Series::new(
            format!("+A·exp(Re N·t), eigenvalue Re N = {sigma:.6e} 1/s"),
            Style::Dashed,
            t.to_vec(),
            env,
        )
        .color(3),
        Series::new("−A·exp(Re N·t)", Style::Dashed, t.to_vec(), neg).color(3),
    ])
}

/// A rate plot with a symmetric ordinate leaving room for the legend above the band.
fn rate_plot(id: &str, title: String, series: Vec<Series>) -> Plot {
    let top = series
        .iter()
        .flat_map(|s| &s.y)
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    Plot {
        id: id.into(),
        title,
        x: Axis::linear("time t", "s"),
        y: Axis::linear("transverse rate ω₁", "mrad/s"),
        y_range: Some([-1.25 * top, 1.7 * top]),
        series,
    }
}

/// Verdict on relative differences `rel` against tolerances `tol`: agrees within them, partly
/// within 1 % (the eigenvalue still the right mode), disagrees beyond.
fn verdict(rel: &[f64], tol: &[f64]) -> Verdict {
    if rel.iter().zip(tol).all(|(r, t)| r.abs() <= *t) {
        Verdict::Agrees
    } else if rel.iter().all(|r| r.abs() <= 1e-2) {
        Verdict::Partly
    } else {
        Verdict::Disagrees
    }
}

/// The flexible check: lumped nonlinear model vs the hybrid-coordinate eigenvalue.
struct FlexibleRun {
    segments: usize,
    particles: usize,
    duration: f64,
    re: f64,
    im: f64,
    sim: Simulation,
}

fn flexible_run(ctx: &Ctx) -> Result<FlexibleRun> {
    let cfg = resonant_point(&ctx.inputs.spacecraft.satellite);
    let segments = ctx.points(8, 4);
    let duration = if ctx.quick { 100.0 } else { 200.0 };
    let model = LumpedModel::new(&cfg, segments).within("building the lumped model")?;
    let start = model
        .linear_start(&cfg, AMPLITUDE)
        .within("linear nutation eigenvector")?;
    let opts = SimulationOptions {
        step: STEP,
        duration,
        settle: 0.0,
        sample_interval: std::f64::consts::TAU / model.eq3_nutation_frequency() / 8.0,
    };
    let bar = ctx.progress.task(100, "timedomain flexible RK4");
    let sim = model
        .simulate(&start.state, &opts, |f| {
            bar.set_position((100.0 * f) as u64)
        })
        .within("integrating the lumped model")?;
    bar.finish();
    Ok(FlexibleRun {
        segments,
        particles: model.particle_count(),
        duration,
        re: start.growth_rate,
        im: start.frequency,
        sim,
    })
}

/// The rigid check at the configuration's point: the module's energy-envelope fit and the
/// history it fits.
struct RigidRun {
    ratio: f64,
    duration: f64,
    settle: f64,
    re: f64,
    im: f64,
    fitted: f64,
    time: Vec<f64>,
    omega1: Vec<f64>,
}

fn rigid_run(ctx: &Ctx) -> Result<RigidRun> {
    let desc = &ctx.inputs.spacecraft;
    let options = AnalysisOptions {
        assembly: AssemblyKind::Lagrange,
        solver: Solver::Auto,
    };
    let report = analyze(desc, &options)?;
    let nut = report.nutation().clone();
    let sat = desc.resolve()?;
    // The start ω₁ alone excites the damper and fuel modes too; they decay in a few seconds at
    // the default point (|Re λ| ≥ 0.3 1/s), so 40 s leaves them at e⁻¹².
    let (settle, duration) = (40.0, if ctx.quick { 140.0 } else { 240.0 });
    let fit = fit_nutation_rate(&sat, AMPLITUDE, duration, settle, STEP)?;
    let model = NonlinearModel::new(&sat)?;
    let stride = ((std::f64::consts::TAU / nut.im / 8.0 / STEP).round() as usize).max(1);
    let steps = (duration / STEP).round() as usize;
    let mut s = model.initial(AMPLITUDE);
    let (mut time, mut omega1) = (vec![0.0], vec![s.omega.x]);
    for i in 1..=steps {
        s = match rk4_step(&model, (i - 1) as f64 * STEP, &s, STEP) {
            Ok(next) => next,
            Err(never) => match never {},
        };
        if i % stride == 0 {
            time.push(i as f64 * STEP);
            omega1.push(s.omega.x);
        }
    }
    Ok(RigidRun {
        ratio: report.inertia_ratio,
        duration,
        settle,
        re: nut.re,
        im: nut.im,
        fitted: fit.growth_rate,
        time,
        omega1,
    })
}

/// The `timedomain` recipe.
pub fn timedomain(ctx: &Ctx) -> Result<Outcome> {
    // The two integrations are independent: side by side they take the longer one's time
    // (the flexible run) instead of the sum.
    let (f, r) = rayon::join(|| flexible_run(ctx), || rigid_run(ctx));
    let (f, r) = (f?, r?);
    let mut data = FigureData::default();

    let t: Vec<f64> = f.sim.samples.iter().map(|s| s.time).collect();
    let w1: Vec<f64> = f.sim.samples.iter().map(|s| s.omega[0]).collect();
    let label = format!(
        "ω₁(t), nonlinear lumped model, {} strips/wing ({} particles)",
        f.segments, f.particles
    );
    data.plots.push(rate_plot(
        "timedomain",
        "Nonlinear time-domain check: flexible (2,2,1) low array, R = 0.42, ω_s = 7.65 rad/s"
            .into(),
        history_series(label, &t, &w1, f.re, f.im)?,
    ));
    // Only t ≥ settle: the damper and fuel modes excited by the start are not the nutation.
    let keep = r.time.iter().position(|&t| t >= r.settle).unwrap_or(0);
    let rigid_series = history_series(
        format!(
            "ω₁(t), rigid nonlinear model (Newton–Euler), fitted for t ≥ {} s",
            r.settle
        ),
        &r.time[keep..],
        &r.omega1[keep..],
        r.re,
        r.im,
    )?;
    let mut all = vec![
        Series::new(
            "ω₁(t) while the damper and fuel modes settle",
            Style::Line,
            r.time[..=keep].to_vec(),
            r.omega1[..=keep].iter().map(|v| v * MRAD).collect(),
        )
        .color(7),
    ];
    all.extend(rigid_series);
    data.plots.push(rate_plot(
        "timedomain_rigid",
        format!(
            "Nonlinear time-domain check: rigid array at the configured point, ω_s = {} rad/s",
            ctx.inputs.spacecraft.satellite.spin_rate
        ),
        all,
    ));

    let rel = (
        f.sim.fit.growth_rate / f.re - 1.0,
        f.sim.fit.frequency / f.im - 1.0,
    );
    let scale = (8.0 / f.segments as f64).powi(4);
    let tol = (
        MARGIN * LUMPING_AT_8.0 * scale,
        MARGIN * LUMPING_AT_8.1 * scale,
    );
    let rigid_rel = r.fitted / r.re - 1.0;
    let numbers = [
        ("flexible.segments_per_wing", f.segments as f64),
        ("flexible.particles", f.particles as f64),
        ("flexible.amplitude_rad_s", AMPLITUDE),
        ("flexible.step_s", STEP),
        ("flexible.duration_s", f.duration),
        ("flexible.eigenvalue_re_per_s", f.re),
        ("flexible.eigenvalue_im_rad_s", f.im),
        ("flexible.fitted_re_per_s", f.sim.fit.growth_rate),
        ("flexible.fitted_im_rad_s", f.sim.fit.frequency),
        ("flexible.relative_difference_re", rel.0),
        ("flexible.relative_difference_im", rel.1),
        ("flexible.tolerance_re", tol.0),
        ("flexible.tolerance_im", tol.1),
        ("flexible.fit_samples", f.sim.fit.samples as f64),
        ("flexible.fit_residual", f.sim.fit.residual),
        ("rigid.amplitude_rad_s", AMPLITUDE),
        ("rigid.step_s", STEP),
        ("rigid.duration_s", r.duration),
        ("rigid.settle_s", r.settle),
        ("rigid.eigenvalue_re_per_s", r.re),
        ("rigid.eigenvalue_im_rad_s", r.im),
        ("rigid.fitted_re_per_s", r.fitted),
        ("rigid.relative_difference_re", rigid_rel),
        ("rigid.tolerance_re", RIGID_TOLERANCE),
    ];
    data.numbers = numbers
        .iter()
        .map(|(k, v)| ((*k).to_string(), *v))
        .collect();

    data.tables.push(Table {
        title: "Fitted nutation of the nonlinear runs against the linear eigenvalue N".into(),
        header: [
            "model",
            "quantity",
            "eigenvalue",
            "nonlinear fit",
            "rel. diff.",
            "tolerance",
        ]
        .map(String::from)
        .to_vec(),
        rows: vec![
            vec![
                format!("flexible, {} strips/wing", f.segments),
                "Re N [1/s]".into(),
                format!("{:.10e}", f.re),
                format!("{:.10e}", f.sim.fit.growth_rate),
                format!("{:+.2e}", rel.0),
                format!("{:.1e}", tol.0),
            ],
            vec![
                format!("flexible, {} strips/wing", f.segments),
                "Im N [rad/s]".into(),
                format!("{:.10}", f.im),
                format!("{:.10}", f.sim.fit.frequency),
                format!("{:+.2e}", rel.1),
                format!("{:.1e}", tol.1),
            ],
            vec![
                "rigid (configured point)".into(),
                "Re N [1/s]".into(),
                format!("{:.10e}", r.re),
                format!("{:.10e}", r.fitted),
                format!("{:+.2e}", rigid_rel),
                format!("{RIGID_TOLERANCE:.0e}"),
            ],
        ],
    });

    let quick = if ctx.quick {
        " (--quick: 4 strips per wing over 100 s instead of 8 over 200 s; rigid 140 s \
         instead of 240 s)"
    } else {
        ""
    };
    data.findings.push(Finding {
        claim: "nonlinear-flexible",
        computed: format!(
            "lumped nonlinear model, {} strips/wing ({} particles), |ω⊥(0)| = {AMPLITUDE:e} \
             rad/s, RK4 h = {STEP} s over {} s{quick}: fitted Re N = {:.6e} 1/s vs eigenvalue \
             {:.6e} 1/s (relative {:+.1e}), Im N = {:.8} vs {:.8} rad/s ({:+.1e})",
            f.segments,
            f.particles,
            f.duration,
            f.sim.fit.growth_rate,
            f.re,
            rel.0,
            f.sim.fit.frequency,
            f.im,
            rel.1
        ),
        verdict: verdict(&[rel.0, rel.1], &[tol.0, tol.1]),
        why: format!(
            "the lumped model shares no coupling coefficient with the hybrid-coordinate one; its \
             lumping error, measured at 8 strips as 1.0e-5 (Re) and 5.0e-7 (Im) and falling as \
             h⁴ (docs/flexible.md §2.3), sets the tolerance {MARGIN}× that: {:.1e} and {:.1e} \
             at {} strips; agrees within it, partly within 1 %",
            tol.0, tol.1, f.segments
        ),
    });
    data.findings.push(Finding {
        claim: "nonlinear-rigid",
        computed: format!(
            "rigid nonlinear model from ω₁(0) = {AMPLITUDE:e} rad/s, RK4 h = {STEP} s over {} s, \
             fitted after {} s: Re N = {:.6e} 1/s vs eigenvalue {:.6e} 1/s (relative {:+.1e})",
            r.duration, r.settle, r.fitted, r.re, rigid_rel
        ),
        verdict: verdict(&[rigid_rel], &[RIGID_TOLERANCE]),
        why: format!(
            "Newton–Euler equations written independently of the linearizer, energy-envelope \
             fit; tolerance {RIGID_TOLERANCE:.0e} as in the rigid module's own test"
        ),
    });
    data.notes.push(format!(
        "Flexible run at docs/flexible.md §2.3's near-resonant point on the configured \
         satellite: low array (2,2,1), ζ = 0.2 %, R = 0.42, ω_s = 7.65 rad/s, damper active, \
         fuel locked; start on the real part of the linear nutation eigenvector. Rigid run at \
         the configured point (R = {:.4}, ω_s = {} rad/s) from a pure ω₁. The envelope height A \
         is the least-squares amplitude of ω₁(t)·exp(−Re N·t) at the eigenvalue's Re N, Im N \
         (over t ≥ settle for the rigid run).",
        r.ratio, ctx.inputs.spacecraft.satellite.spin_rate
    ));
    Ok(Outcome::Computed(data))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn envelope_amplitude_recovers_a_damped_oscillation() {
        // y = A e^{σt} cos(ωt + φ) is in the two-function basis exactly, so the least-squares
        // amplitude is A to rounding (1e-12 relative over 400 samples).
        let (a, sigma, omega, phi) = (7.5e-5, -4.5e-3, 3.1, 0.7);
        let t: Vec<f64> = (0..400).map(|k| 0.25 * f64::from(k)).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| a * (sigma * t).exp() * (omega * t + phi).cos())
            .collect();
        let fitted = envelope_amplitude(&t, &y, sigma, omega).unwrap();
        assert!((fitted / a - 1.0).abs() < 1e-12, "{fitted}");
        // One sample cannot fix both coefficients: an error, not a NaN envelope.
        assert!(envelope_amplitude(&t[..1], &y[..1], sigma, omega).is_err());
    }

    #[test]
    fn verdict_grades_by_tolerance_then_one_percent() {
        assert_eq!(verdict(&[1e-5, -4e-6], &[1e-4, 5e-6]), Verdict::Agrees);
        assert_eq!(verdict(&[1e-5, -6e-6], &[1e-4, 5e-6]), Verdict::Partly);
        assert_eq!(verdict(&[2e-2], &[1e-3]), Verdict::Disagrees);
    }
}
