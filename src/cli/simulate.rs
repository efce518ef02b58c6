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
//!
//! With a `[vehicle]` (any topology) the lumped model does not apply (it is built from the
//! paper's description): the vehicle's full linear equations are integrated instead
//! (`nutate_sim::linear`, a check of the eigen-analysis, not of the linearization; see
//! docs/spacecraft.md); JSON `nutate/simulate-vehicle/1`, CSV columns `time_s`, then each
//! coordinate `<name>` (rad or m) and its rate `<name>_dot` (rad/s or m/s); `--segments` is
//! not used.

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
    let config = g.config()?;
    check_times(args, g)?;
    if let Some(v) = &config.vehicle {
        return run_vehicle(v, &config.satellite.analysis, args, g);
    }
    let desc = config.spacecraft();
    let cfg = &desc.satellite;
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
         |α̇| = {:e} rad/s, h = {} s, {} s ({} steps)\n{}",
        args.segments,
        model.particle_count(),
        args.amplitude,
        args.step,
        args.duration,
        sim.steps,
        comparison(start.growth_rate, start.frequency, &sim.fit, &rel),
    );
    super::print_stdout(&text)
}

/// The text table of the nutation eigenvalue N = `re` + i `im` (1/s, rad/s) against the
/// simulation's fit, with their relative differences, and the fit's sample count and
/// residual, for either model.
fn comparison(re: f64, im: f64, fit: &nutate_sim::lumped::NutationFit, rel: &Complex) -> String {
    format!(
        "{:<14} {:>18} {:>18} {:>12}\n\
         {:<14} {:>18.10e} {:>18.10e} {:>12.3e}\n\
         {:<14} {:>18.10} {:>18.10} {:>12.3e}\n\
         fit: {} samples, one-step residual {:.1e}",
        "",
        "eigenvalue",
        "simulation",
        "rel. diff.",
        "Re N [1/s]",
        re,
        fit.growth_rate,
        rel.re,
        "Im N [rad/s]",
        im,
        fit.frequency,
        rel.im,
        fit.samples,
        fit.residual,
    )
}

/// The checks of `--step`, `--duration` and the step cap, for either model.
fn check_times(args: &SimulateArgs, g: &Global) -> anyhow::Result<()> {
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
    )
}

/// `nutate simulate` on a `[vehicle]`: its linear equations in the time domain.
fn run_vehicle(
    v: &nutate_spacecraft::Vehicle,
    analysis: &nutate_spacecraft::AnalysisConfig,
    args: &SimulateArgs,
    g: &Global,
) -> anyhow::Result<()> {
    // The sampling default from the rigid estimate of the nutation seen in bus axes (the
    // one the eigen-analysis identifies the nutation mode by).
    let seen = (v.inertial_nutation_frequency()? - v.bus.spin_rate).abs();
    let sample_interval = match args.sample_interval {
        Some(s) => s,
        None => {
            anyhow::ensure!(
                seen > 0.0 && seen.is_finite(),
                "the vehicle's rigid nutation frequency is {seen:e} rad/s: give --sample-interval"
            );
            std::f64::consts::TAU / seen / 8.0
        }
    };
    let opts = SimulationOptions {
        step: args.step,
        duration: args.duration,
        settle: args.settle,
        sample_interval,
    };
    let vopts = nutate_stability::VehicleOptions {
        epsilon: analysis.epsilon,
        residual_tolerance: analysis.residual_tolerance,
        ..nutate_stability::VehicleOptions::default()
    };
    let quiet = g.quiet;
    let sim = nutate_sim::linear::simulate_vehicle(v, args.amplitude, &opts, &vopts, |f| {
        if !quiet {
            eprint!("\rsimulate {:3.0} %", 100.0 * f);
        }
    })
    .context("linear time response of the vehicle")?;
    if !quiet {
        eprintln!();
    }
    if let Some(path) = &args.csv {
        write_linear_csv(path, &sim)?;
    }
    let rel = Complex {
        re: sim.fit.growth_rate / sim.growth_rate - 1.0,
        im: sim.fit.frequency / sim.frequency - 1.0,
    };
    let linear = Complex {
        re: sim.growth_rate,
        im: sim.frequency,
    };
    let rk4 = Complex {
        re: sim.rk4_eigenvalue.0,
        im: sim.rk4_eigenvalue.1,
    };
    let rk4_rel = Complex {
        re: sim.fit.growth_rate / rk4.re - 1.0,
        im: sim.fit.frequency / rk4.im - 1.0,
    };
    if g.json {
        return print_json(&nutate::output::SimulateVehicleOutput {
            schema: nutate::output::schema("simulate-vehicle"),
            name: v.name.clone(),
            model: "linear".into(),
            coordinates: sim.coordinates.len(),
            amplitude: args.amplitude,
            step: args.step,
            duration: args.duration,
            settle: args.settle,
            steps: sim.steps,
            fastest_rate: sim.fastest_rate,
            linear,
            rk4,
            fit: sim.fit,
            relative_difference: rel,
            rk4_relative_difference: rk4_rel,
        });
    }
    let text = format!(
        "linear time response of vehicle {:?} (M, G, D, K, H of `nutate linearize`, {} \
         coordinates, RK4), |α̇| = {:e} rad/s, h = {} s, {} s ({} steps)\n{}; against N as \
         RK4 propagates it (ln R(N h)/h = {:.10e} ± {:.10}i): {:.2e} (Re), {:.2e} (Im)",
        v.name,
        sim.coordinates.len(),
        args.amplitude,
        args.step,
        args.duration,
        sim.steps,
        comparison(sim.growth_rate, sim.frequency, &sim.fit, &rel),
        rk4.re,
        rk4.im,
        rk4_rel.re,
        rk4_rel.im,
    );
    super::print_stdout(&text)
}

fn write_linear_csv(
    path: &PathBuf,
    sim: &nutate_sim::linear::LinearSimulation,
) -> anyhow::Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("creating {}", path.display()))?;
    let mut header = vec!["time_s".to_string()];
    header.extend(sim.coordinates.iter().cloned());
    header.extend(sim.coordinates.iter().map(|c| format!("{c}_dot")));
    w.write_record(&header)?;
    for s in &sim.samples {
        let mut row = vec![format!("{}", s.time)];
        row.extend(s.q.iter().chain(&s.q_dot).map(|x| format!("{x:e}")));
        w.write_record(&row)?;
    }
    w.flush()
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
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
