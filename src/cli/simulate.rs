//! `nutate simulate`: the nonlinear time-domain check of the eigen-analysis. Integrates the
//! lumped-mass nonlinear model of `nutate_sim::lumped` (rigid wings, or the flexible
//! wings when `satellite.flexible.enabled`) from the real part of the linear nutation
//! eigenvector at a small amplitude, fits the nutation growth rate and frequency and prints
//! them against Re N and Im N of the linear model.
//!
//! JSON (`--json`): `{"segments", "particles", "amplitude" [rad/s], "step" [s], "duration" [s],
//! "settle" [s], "steps", "linear": {"re" [1/s], "im" [rad/s]}, "fit": {"growth_rate" [1/s],
//! "frequency" [rad/s], "samples", "residual"}, "relative_difference": {"re", "im"}}`.
//! `--csv FILE`: the time history, columns `time_s, omega1_rad_s, omega2_rad_s, omega3_rad_s,
//! delta1_rad, delta2_rad, <mode>_m... (per-wing modal coordinates, e.g. eps1_a),
//! angular_momentum_n_m_s, energy_j`.

use super::{Global, print_json};
use anyhow::Context;
use nutate::output::Complex;
use nutate_sim::lumped::{LumpedModel, Simulation, SimulationOptions};
use std::path::PathBuf;

/// Arguments of `nutate simulate`.
#[derive(clap::Args, Debug)]
pub struct SimulateArgs {
    /// Strips per wing of the lumped-mass model (each strip: 2-point Gauss particles).
    #[arg(long, default_value_t = 8)]
    pub segments: usize,
    /// Initial transverse rate |(ω1, ω2)| on the nutation eigenvector [rad/s].
    #[arg(long, default_value_t = 1e-4, allow_hyphen_values = true)]
    pub amplitude: f64,
    /// RK4 step [s].
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    pub step: f64,
    /// Integrated time [s].
    #[arg(long, default_value_t = 200.0, allow_hyphen_values = true)]
    pub duration: f64,
    /// Time before which samples are not fitted [s].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub settle: f64,
    /// Sampling interval [s]; default 1/8 of Eq. 3's nutation period.
    #[arg(long, allow_hyphen_values = true)]
    pub sample_interval: Option<f64>,
    /// Also write the time history as CSV.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

/// Runs `nutate simulate`.
///
/// # Errors
/// Configuration, model, integration or fit failures; CSV write failures.
pub fn run_simulate(args: &SimulateArgs, g: &Global) -> anyhow::Result<()> {
    let desc = g.config()?.paper_spacecraft("simulate")?;
    let cfg = &desc.satellite;
    for (name, v) in [("--step", args.step), ("--duration", args.duration)] {
        anyhow::ensure!(
            v.is_finite() && v > 0.0,
            "{name} = {v:e} s: must be finite and > 0"
        );
    }
    Global::within_cap(
        "simulate: --duration/--step RK4 steps",
        (args.duration / args.step).round(),
        g.max_steps,
        "--max-steps",
    )?;
    anyhow::ensure!(
        (1..=1000).contains(&args.segments),
        "--segments = {}: must be between 1 and 1000",
        args.segments
    );
    let model = LumpedModel::new(&desc, args.segments).context("building the lumped model")?;
    let start = model
        .linear_start(&desc, args.amplitude)
        .context("linear nutation eigenvector")?;
    let period = std::f64::consts::TAU / model.eq3_nutation_frequency();
    let opts = SimulationOptions {
        step: args.step,
        duration: args.duration,
        settle: args.settle,
        sample_interval: args.sample_interval.unwrap_or(period / 8.0),
    };
    let quiet = g.quiet;
    let sim = model
        .simulate(&start.state, &opts, |f| {
            if !quiet {
                eprint!("\rsimulate {:3.0} %", 100.0 * f);
            }
        })
        .context("integration")?;
    if !quiet {
        eprintln!();
    }
    if let Some(path) = &args.csv {
        write_csv(path, &model, &sim)?;
    }
    let rel = Complex {
        re: sim.fit.growth_rate / start.growth_rate - 1.0,
        im: sim.fit.frequency / start.frequency - 1.0,
    };
    if g.json {
        return print_json(&nutate::output::SimulateOutput {
            schema: nutate::output::schema("simulate"),
            segments: args.segments,
            particles: model.particle_count(),
            amplitude: args.amplitude,
            step: args.step,
            duration: args.duration,
            settle: args.settle,
            steps: sim.steps,
            linear: Complex {
                re: start.growth_rate,
                im: start.frequency,
            },
            fit: sim.fit,
            relative_difference: rel,
        });
    }
    let kind = if cfg.flexible.enabled {
        format!("flexible array {}", cfg.flexible.modes.label())
    } else {
        "rigid wings".to_string()
    };
    let text = format!(
        "nonlinear lumped-mass simulation ({kind}, {} strips/wing, {} particles), \
         |α̇| = {:e} rad/s, h = {} s, {} s ({} steps)\n\
         {:<14} {:>18} {:>18} {:>12}\n\
         {:<14} {:>18.10e} {:>18.10e} {:>12.3e}\n\
         {:<14} {:>18.10} {:>18.10} {:>12.3e}\n\
         fit: {} samples, one-step residual {:.1e}",
        args.segments,
        model.particle_count(),
        args.amplitude,
        args.step,
        args.duration,
        sim.steps,
        "",
        "eigenvalue",
        "simulation",
        "rel. diff.",
        "Re N [1/s]",
        start.growth_rate,
        sim.fit.growth_rate,
        rel.re,
        "Im N [rad/s]",
        start.frequency,
        sim.fit.frequency,
        rel.im,
        sim.fit.samples,
        sim.fit.residual,
    );
    super::print_stdout(&text)
}

fn write_csv(path: &PathBuf, model: &LumpedModel, sim: &Simulation) -> anyhow::Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("creating {}", path.display()))?;
    let mut header: Vec<String> = [
        "time_s",
        "omega1_rad_s",
        "omega2_rad_s",
        "omega3_rad_s",
        "delta1_rad",
        "delta2_rad",
    ]
    .iter()
    .map(|s| (*s).to_string())
    .collect();
    header.extend(model.modes().iter().map(|m| format!("{}_m", m.name)));
    header.extend(["angular_momentum_n_m_s".into(), "energy_j".into()]);
    w.write_record(&header)?;
    for s in &sim.samples {
        let mut row = vec![format!("{}", s.time)];
        row.extend(
            s.omega
                .iter()
                .chain(&s.delta)
                .chain(&s.eta)
                .map(|x| format!("{x:e}")),
        );
        row.push(format!("{:e}", s.angular_momentum));
        row.push(format!("{:e}", s.energy));
        w.write_record(&row)?;
    }
    w.flush()
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}
