//! `nutate od`: range-only orbit determination of a synchronous tracker and a subsynchronous
//! target (the second paper).
//!
//! * `nutate od simulate [--out FILE.csv|FILE.json] [--units si|paper]` — the configured
//!   scenario's ranges (CSV on stdout without `--out`).
//! * `nutate od estimate --measurements FILE [--estimator ekf|batch] [--solve-for target|both]
//!   [--gauge none|a-priori|fixed|minimum-norm]` — estimated epoch states, covariance,
//!   residual statistics and the observability report. `--json` prints
//!   `nutate_orbit::solve::EstimateReport` (fields: `estimator`, `solve_for`, `gauge`,
//!   `satellites[]` {`name`, `state` [m, m/s], `sigma`, `elements` {semi_major_axis m,
//!   eccentricity, inclination rad, raan rad, arg_perigee rad, time_of_perigee s},
//!   `semi_major_axis_er`, `error_vs_config_truth`, `position_error`}, `covariance` (rows),
//!   `residuals` {count, used, rejected, mean, rms, weighted_rms}, `observability`
//!   {dimension, rank, singular_values, condition_number, weakest[], rotation_cosines,
//!   verdict, flagged}, `iterations`, `mean_nis`, `final_state`, `common_rotation`,
//!   `warnings`).
//! * `nutate od observability` — singular-value spectra of the three cases (target only,
//!   joint point mass, joint J2).
//! * `nutate od series` — the plot data (position error with 3σ, residuals) as JSON.
//! * `nutate od monte-carlo [--runs N] [--hours H]` — NEES consistency of the batch fit.

use super::{Global, print_json};
use anyhow::Context;
use nutate_orbit::config::{EstimatorKind, GaugeKind, SolveFor, Units};
use nutate_orbit::estimate::dimension;
use nutate_orbit::simulate::Scenario;
use nutate_orbit::solve::{EstimateReport, estimate};
use std::path::PathBuf;

/// Arguments of `nutate od`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(subcommand)]
    command: OdCommand,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum EstimatorArg {
    Ekf,
    Batch,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum SolveForArg {
    Target,
    Both,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum GaugeArg {
    None,
    APriori,
    Fixed,
    MinimumNorm,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum UnitsArg {
    Si,
    Paper,
}

#[derive(clap::Subcommand, Debug)]
enum OdCommand {
    /// Simulate the configured scenario's ranges.
    Simulate {
        /// Output file (.csv or .json); CSV on stdout without it.
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
        /// Units of the CSV ranges (SI metres or the paper's Earth radii).
        #[arg(long, value_enum, default_value = "si")]
        units: UnitsArg,
    },
    /// Estimate the orbits from a measurement file.
    Estimate {
        /// Measurement file written by `nutate od simulate` (CSV or JSON).
        #[arg(long, value_name = "FILE")]
        measurements: PathBuf,
        /// Estimator (default: the configuration's `od.estimator.kind`).
        #[arg(long, value_enum)]
        estimator: Option<EstimatorArg>,
        /// States estimated (default: the configuration's `od.estimator.solve_for`).
        #[arg(long, value_enum)]
        solve_for: Option<SolveForArg>,
        /// Gauge of the joint problem (default: the configuration's `od.estimator.gauge`).
        #[arg(long, value_enum)]
        gauge: Option<GaugeArg>,
    },
    /// Singular-value spectra: target only, joint point mass, joint with the configured field.
    Observability,
    /// Plot data for the configured scenario (position error with 3σ, residuals), JSON.
    Series,
    /// Monte Carlo NEES consistency of the target-only batch fit.
    MonteCarlo {
        /// Number of runs.
        #[arg(long, default_value_t = 20)]
        runs: usize,
        /// Arc length per run, hours.
        #[arg(long, default_value_t = 6.0)]
        hours: f64,
    },
}

fn progress(g: &Global, msg: &str) {
    if !g.quiet {
        eprintln!("{msg}");
    }
}

/// Runs `nutate od`.
pub fn run(args: &Args, g: &Global) -> anyhow::Result<()> {
    let cfg = g.config()?;
    match &args.command {
        OdCommand::Simulate { out, units } => {
            let sc = Scenario::new(&cfg.od)?;
            progress(g, "simulating ranges…");
            let sim = sc.simulate(cfg.od.measurements.seed)?;
            let units = match units {
                UnitsArg::Si => Units::Si,
                UnitsArg::Paper => Units::Paper,
            };
            let is_json = out
                .as_ref()
                .is_some_and(|p| p.extension().is_some_and(|e| e == "json"));
            let text = if is_json {
                nutate_orbit::io::to_json(&sim.observations)?
            } else {
                nutate_orbit::io::to_csv(&sim.observations, units)
            };
            match out {
                Some(p) => {
                    std::fs::write(p, text).with_context(|| format!("writing {}", p.display()))?;
                    progress(
                        g,
                        &format!("wrote {} ranges to {}", sim.observations.len(), p.display()),
                    );
                    if g.json {
                        print_json(
                            &serde_json::json!({"file": p, "count": sim.observations.len(), "scheduled": sim.times.len()}),
                        )?;
                    }
                }
                None => {
                    // A closed pipe (`| head`) ends the output quietly instead of panicking.
                    use std::io::Write as _;
                    match std::io::stdout().lock().write_all(text.as_bytes()) {
                        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {}
                        other => other.context("writing measurements to stdout")?,
                    }
                }
            }
            Ok(())
        }
        OdCommand::Estimate {
            measurements,
            estimator,
            solve_for,
            gauge,
        } => {
            let mut od = cfg.od.clone();
            if let Some(gg) = gauge {
                od.estimator.gauge = match gg {
                    GaugeArg::None => GaugeKind::None,
                    GaugeArg::APriori => GaugeKind::APriori,
                    GaugeArg::Fixed => GaugeKind::Fixed,
                    GaugeArg::MinimumNorm => GaugeKind::MinimumNorm,
                };
                if let Some(e) = od.validate().into_iter().next() {
                    anyhow::bail!("invalid configuration: {e}");
                }
            }
            let kind = match estimator {
                Some(EstimatorArg::Ekf) => EstimatorKind::Ekf,
                Some(EstimatorArg::Batch) => EstimatorKind::Batch,
                None => od.estimator.kind,
            };
            let sf = match solve_for {
                Some(SolveForArg::Target) => SolveFor::Target,
                Some(SolveForArg::Both) => SolveFor::Both,
                None => od.estimator.solve_for,
            };
            let text = std::fs::read_to_string(measurements)
                .with_context(|| format!("reading {}", measurements.display()))?;
            let mut obs = nutate_orbit::io::parse(&text)?;
            obs.sort_by(|a, b| a.t.total_cmp(&b.t));
            let sc = Scenario::new(&od)?;
            let dim = dimension(sf);
            let guess = if od.estimator.perturb_guess {
                sc.initial_guess(dim, od.estimator.guess_seed)
            } else {
                sc.truth_vector(dim)
            };
            progress(
                g,
                &format!("estimating ({kind:?}, {sf:?}) from {} ranges…", obs.len()),
            );
            let out = estimate(&sc, &obs, kind, sf, &guess)?;
            if g.json {
                print_json(&out.report)
            } else {
                print_report(&out.report);
                Ok(())
            }
        }
        OdCommand::Observability => {
            progress(g, "linearizing the three cases…");
            let spectra = nutate_orbit::plots::observability_spectra(&cfg.od)?;
            if g.json {
                return print_json(&spectra);
            }
            for s in &spectra {
                println!("{} — rank {}", s.case, s.rank);
                let sv: Vec<String> = s
                    .singular_values
                    .iter()
                    .map(|v| format!("{v:.3e}"))
                    .collect();
                println!("  singular values: {}", sv.join(" "));
                println!("  rotation cosines: {:?}", s.rotation_cosines);
                println!("  {}", s.verdict);
            }
            Ok(())
        }
        OdCommand::Series => {
            progress(
                g,
                "running EKF, smoother and batch on the configured scenario…",
            );
            let err = nutate_orbit::plots::position_error_series(&cfg.od)?;
            let res = nutate_orbit::plots::residual_series(&cfg.od)?;
            let spectra = nutate_orbit::plots::observability_spectra(&cfg.od)?;
            print_json(
                &serde_json::json!({"position_error": err, "residuals": res, "observability": spectra}),
            )
        }
        OdCommand::MonteCarlo { runs, hours } => {
            anyhow::ensure!(
                *runs >= 1 && hours.is_finite() && *hours > 0.0,
                "--runs >= 1 and --hours > 0 required"
            );
            progress(g, &format!("{runs} Monte Carlo runs of {hours} h…"));
            let rep = nutate_orbit::plots::nees_monte_carlo(&cfg.od, *runs, hours * 3600.0)?;
            if g.json {
                return print_json(&rep);
            }
            println!(
                "NEES total {:.2} over {} dof; 99% bounds [{:.2}, {:.2}]: {}",
                rep.total,
                rep.dof,
                rep.bounds.0,
                rep.bounds.1,
                if rep.consistent {
                    "consistent"
                } else {
                    "INCONSISTENT"
                }
            );
            Ok(())
        }
    }
}

fn print_report(r: &EstimateReport) {
    println!(
        "estimator {:?}, solve for {:?}, gauge {:?}, iterations/passes {}",
        r.estimator, r.solve_for, r.gauge, r.iterations
    );
    for s in &r.satellites {
        println!("{}:", s.name);
        let names = ["x", "y", "z", "vx", "vy", "vz"];
        for i in 0..6 {
            let unit = if i < 3 { "m  " } else { "m/s" };
            println!(
                "  {:>2} = {:>20.6} {unit} ± {:<12.4e} (error vs configured truth {:+.4e})",
                names[i], s.state[i], s.sigma[i], s.error_vs_config_truth[i]
            );
        }
        let e = &s.elements;
        println!(
            "  a = {:.3} m ({:.7} ER)  e = {:.7}  i = {:.5}°  Ω = {:.5}°  ω = {:.5}°  T = {:.3} s",
            e.semi_major_axis,
            s.semi_major_axis_er,
            e.eccentricity,
            e.inclination.to_degrees(),
            e.raan.to_degrees(),
            e.arg_perigee.to_degrees(),
            e.time_of_perigee
        );
        println!(
            "  position error vs configured truth: {:.3} m",
            s.position_error
        );
    }
    let st = &r.residuals;
    println!(
        "residuals: {} of {} used ({} edited), mean {:.3} m, RMS {:.3} m, weighted RMS {:.3}",
        st.used, st.count, st.rejected, st.mean, st.rms, st.weighted_rms
    );
    if let Some(n) = r.mean_nis {
        println!("mean NIS {n:.3}");
    }
    let o = &r.observability;
    let sv: Vec<String> = o
        .singular_values
        .iter()
        .map(|v| format!("{v:.2e}"))
        .collect();
    println!(
        "observability: rank {} of {}, singular values {}",
        o.rank,
        o.dimension,
        sv.join(" ")
    );
    println!("  {}", o.verdict);
    if let Some((w, errs)) = &r.common_rotation {
        println!(
            "  best common rotation vs truth: ({:.3}, {:.3}, {:.3}) arcsec; position errors after removing it: {:.3?} m",
            w[0].to_degrees() * 3600.0,
            w[1].to_degrees() * 3600.0,
            w[2].to_degrees() * 3600.0,
            errs
        );
    }
    for w in &r.warnings {
        println!("WARNING: {w}");
    }
}
