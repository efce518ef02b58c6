//! `nutate eigen`, `nutate boundary`, `nutate sweep`: eigenvalue stability of the rigid
//! dual-spin satellite (section `satellite` of the configuration).
//!
//! The inertia ratio is most conveniently set with `--set satellite.rotor.inertia_ratio=0.8`
//! (the rotor radius is then solved for it, as the paper varies R) or directly with
//! `--set satellite.rotor.radius=2.0` [m].
//!
//! Bare numbers on the command line are SI (`--cd` and `--cds` in N·s/m, `--spin`/`--spins`
//! in rad/s); each may carry its unit instead (`--cd "0.015 lbf*s/ft"`, `--spin "54 rpm"`).
//!
//! JSON (`--json`): the types of `nutate::output` (`EigenOutput`, `BoundaryCdOutput`,
//! `BoundaryRatioOutput`, `SweepOutput`), each tagged `"schema": "nutate/<command>/1"`, with
//! the JSON Schemas in `docs/schema/`; CSV for `sweep` otherwise.

use super::{Global, print_json};
use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use nutate::api::stability::{
    RatioQuery, SweepAxes, boundary_cd, boundary_ratio, default_ratios, eigen, ratio_search_range,
    sweep,
};
use nutate::api::vehicle::{assembly_for_vehicle, only_for_vehicle};
use nutate_spacecraft::{AssemblyKind, groups};
use nutate_stability::eigen::Solver;
use nutate_stability::sweep::{SweepPoint, linspace};
use nutate_stability::{AnalysisOptions, EigenReport};
use nutate_units::n_s_per_m_to_lbf_s_per_ft;

/// Eigen-solver choice on the command line.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolverArg {
    /// nutate-eigen or faer by the measured decision table, the other one as fallback.
    Auto,
    /// nutate-eigen's Hessenberg–QR only (`nalgebra`, its former name, is accepted).
    #[value(alias = "nalgebra")]
    Nutate,
    /// faer only.
    Faer,
}

/// Arguments of `nutate eigen`.
#[derive(clap::Args, Debug)]
pub struct EigenArgs {
    /// Eigen-solver.
    #[arg(long, value_enum, default_value_t = SolverArg::Auto)]
    pub solver: SolverArg,
    /// Model assembly: the nutate-lagrange components (default) or the hand-derived
    /// reference model (identical matrices, tested).
    #[arg(long, value_enum, default_value_t = AssemblyArg::Lagrange)]
    pub assembly: AssemblyArg,
    /// Report the nutation eigenvalue for 1, 2, …, N modes per flexible appendage (FRUSA:
    /// per class; modal data: the N lowest) with the change per step, beside it the same
    /// with the residual flexibility (static correction) of the modes left out, and both
    /// against the reference with every mode (FRUSA: 20 per class), instead of one
    /// analysis. The paper's satellite (no `[vehicle]`) is taken as its vehicle preset.
    #[arg(long, value_name = "N")]
    pub mode_convergence: Option<usize>,
}

/// Assembly choice on the command line.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum AssemblyArg {
    /// nutate-lagrange components.
    Lagrange,
    /// Hand-derived reference model.
    Reference,
}

/// Which boundary.
#[derive(clap::Subcommand, Debug)]
pub enum BoundaryKind {
    /// The band [c_d1, c_d2] of stabilizing damper coefficients at one inertia ratio (for a
    /// `[vehicle]`: of its pendulum damper `--damper`).
    Cd {
        /// Inertia ratio R (default: the configuration's; not for a `[vehicle]`, whose
        /// inertias are varied by their dotted keys with `nutate vary`).
        #[arg(long, allow_hyphen_values = true)]
        ratio: Option<f64>,
        /// Spin rate: a bare number in rad/s, or with a unit (`"54 rpm"`) (default: the
        /// configuration's; for a `[vehicle]` its only rotor's, or without rotors the bus's).
        #[arg(long, allow_hyphen_values = true)]
        spin: Option<String>,
        /// The `[vehicle]`'s pendulum damper whose c_d is varied (`vehicle.dampers[].name`;
        /// needed when it has several).
        #[arg(long, value_name = "NAME")]
        damper: Option<String>,
    },
    /// The inertia-ratio boundary at one damper coefficient.
    Ratio {
        /// Damper coefficient: a bare number in N·s/m (SI, as everywhere), or with a unit
        /// (`"0.015 lbf*s/ft"`) (default: the configuration's).
        #[arg(long, allow_hyphen_values = true)]
        cd: Option<String>,
        /// Spin rate: a bare number in rad/s, or with a unit (`"54 rpm"`) (default: the
        /// configuration's).
        #[arg(long, allow_hyphen_values = true)]
        spin: Option<String>,
        /// Damping in the rotor only (damper locked, the paper's Fig. 10).
        #[arg(long)]
        rotor_only: bool,
        /// Instability threshold ε [1/s] (the paper's Re N > ε; Fig. 10 uses 1e-6).
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        epsilon: f64,
    },
}

/// Arguments of `nutate boundary`.
#[derive(clap::Args, Debug)]
pub struct BoundaryArgs {
    /// Which boundary.
    #[command(subcommand)]
    pub kind: BoundaryKind,
}

/// Arguments of `nutate sweep`.
#[derive(clap::Args, Debug)]
pub struct SweepArgs {
    /// Inertia ratios `start:stop:count` (inclusive, evenly spaced) or a comma list
    /// (default `0.3:1.1:9`; not for a `[vehicle]`).
    #[arg(long, allow_hyphen_values = true)]
    pub ratios: Option<String>,
    /// Spin rates, `start:stop:count` or a comma list; bare numbers in rad/s, or each with a
    /// unit (`"50 rpm:60 rpm:3"`) (default: the configuration's `spin_rates`).
    #[arg(long, allow_hyphen_values = true)]
    pub spins: Option<String>,
    /// Damper coefficients, `start:stop:count` or a comma list; bare numbers in N·s/m (SI),
    /// or each with a unit (`"0.005 lbf*s/ft:0.05 lbf*s/ft:10"`) (default: the
    /// configuration's c_d).
    #[arg(long, allow_hyphen_values = true)]
    pub cds: Option<String>,
    /// The `[vehicle]`'s pendulum damper whose c_d `--cds` varies (`vehicle.dampers[].name`;
    /// needed when it has several).
    #[arg(long, value_name = "NAME")]
    pub damper: Option<String>,
}

fn assembly(a: AssemblyArg) -> AssemblyKind {
    match a {
        AssemblyArg::Lagrange => AssemblyKind::Lagrange,
        AssemblyArg::Reference => AssemblyKind::Reference,
    }
}

fn solver(s: SolverArg) -> Solver {
    match s {
        SolverArg::Auto => Solver::Auto,
        SolverArg::Nutate => Solver::Nutate,
        SolverArg::Faer => Solver::Faer,
    }
}

/// `nutate eigen --mode-convergence N`.
fn run_mode_convergence(
    cfg: &nutate::config::NutateConfig,
    n: usize,
    args: &EigenArgs,
    g: &Global,
) -> anyhow::Result<()> {
    anyhow::ensure!(
        (1..=20).contains(&n),
        "--mode-convergence {n}: must be in 1..=20 (the FRUSA mode limit per class)"
    );
    let v = match &cfg.vehicle {
        Some(v) => v.clone(),
        None => {
            let sat = cfg.spacecraft().resolve()?;
            anyhow::ensure!(
                sat.flexible.is_some(),
                "--mode-convergence needs flexible appendages: set satellite.flexible.enabled=true or give a [vehicle]"
            );
            nutate_spacecraft::Vehicle::from_satellite(&sat)?
        }
    };
    let opts =
        nutate_stability::VehicleOptions::from_config(&cfg.satellite.analysis, solver(args.solver));
    let study = nutate_stability::vehicle::mode_convergence_study(&v, n, &opts)
        .context("mode convergence")?;
    if g.json {
        return print_json(&nutate::output::ModeConvergenceOutput {
            schema: nutate::output::schema("eigen-mode-convergence"),
            name: v.name.clone(),
            steps: study.steps,
            reference: study.reference,
        });
    }
    println!(
        "nutation eigenvalue N against the appendage modes retained ({:?}); \
         + residual: with the static correction of the modes left out",
        v.name
    );
    println!(
        "{:>3} {:>6} {:>16} {:>13} {:>9} {:>9} | {:>6} {:>16} {:>13} {:>9}",
        "k",
        "modes",
        "Re N [1/s]",
        "Im N [rad/s]",
        "|ΔN|/|N|",
        "Re error",
        "modes",
        "+ residual Re N",
        "Im N",
        "Re error"
    );
    let opt = |x: Option<f64>| x.map_or("—".to_string(), |c| format!("{c:.2e}"));
    for s in &study.steps {
        println!(
            "{:>3} {:>6} {:>16.9e} {:>13.9} {:>9} {:>9} | {:>6} {:>16.9e} {:>13.9} {:>9}",
            s.modes_per_appendage,
            s.total_modes,
            s.re,
            s.im,
            opt(s.change),
            opt(s.re_error),
            s.residual.total_modes,
            s.residual.re,
            s.residual.im,
            opt(s.residual.re_error),
        );
    }
    let r = &study.reference;
    println!(
        "reference ({} modes per appendage, {} modes): Re N = {:.9e} 1/s, Im N = {:.9} rad/s",
        r.modes_per_appendage, r.total_modes, r.re, r.im
    );
    Ok(())
}

/// `nutate eigen` on a `[vehicle]` description: the whole model through nutate-lagrange.
fn run_vehicle_eigen(
    v: &nutate_spacecraft::Vehicle,
    analysis: &nutate_spacecraft::AnalysisConfig,
    args: &EigenArgs,
    g: &Global,
) -> anyhow::Result<()> {
    assembly_for_vehicle(assembly(args.assembly))?;
    let rep = nutate::api::vehicle_stability::eigen(v, analysis, solver(args.solver))
        .context("eigen-analysis of the vehicle")?;
    if g.json {
        return print_json(&nutate::output::VehicleEigenOutput::new(&rep));
    }
    println!(
        "vehicle {:?}: rigid nutation frequency {:.6} rad/s inertial, {:.6} rad/s in bus axes; solver {} (max residual {:.1e}); cyclic: {}",
        rep.name,
        rep.inertial_nutation_frequency,
        rep.bus_nutation_frequency,
        rep.solver,
        rep.max_residual,
        rep.cyclic.join(", ")
    );
    println!(
        "{:>3} {:>14} {:>12} {:>12}  {:<14} participation",
        "#", "Re [1/s]", "Im [rad/s]", "decay [s]", "label"
    );
    for (i, m) in rep.modes.iter().enumerate() {
        let parts: Vec<String> = m
            .participation
            .iter()
            .filter(|(_, p)| **p >= 0.005)
            .map(|(k, p)| format!("{k} {p:.3}"))
            .collect();
        println!(
            "{:>3} {:>14.6e} {:>12.6} {:>12}  {:<14} {}{}",
            i,
            m.re,
            m.im,
            if m.re.abs() <= rep.verdict.epsilon {
                "neutral".to_string()
            } else {
                format!("{:.4e}", m.decay_time)
            },
            m.label,
            parts.join(", "),
            if i == rep.nutation_mode { "  <- N" } else { "" }
        );
    }
    let n = rep.nutation();
    print_nutation(n, &rep.verdict);
    Ok(())
}

/// The closing line of `nutate eigen`: the nutation mode and the verdict.
fn print_nutation(n: &nutate_stability::Mode, verdict: &nutate_stability::Verdict) {
    println!(
        "nutation mode N = {:.6e} ± {:.6}i: decay time {:.4} s; verdict: {} (max Re {:.3e}, ε = {:e})",
        n.re,
        n.frequency,
        n.decay_time,
        if verdict.is_stable() {
            "stable"
        } else {
            "UNSTABLE"
        },
        verdict.max_growth_rate,
        verdict.epsilon
    );
}

/// Runs `nutate eigen`.
pub fn run_eigen(args: &EigenArgs, g: &Global) -> anyhow::Result<()> {
    let cfg = g.config()?;
    if let Some(n) = args.mode_convergence {
        return run_mode_convergence(&cfg, n, args, g);
    }
    if let Some(v) = &cfg.vehicle {
        return run_vehicle_eigen(v, &cfg.satellite.analysis, args, g);
    }
    let desc = cfg.spacecraft();
    // Either assembly carries the flexible wings when `satellite.flexible.enabled`.
    let options = AnalysisOptions {
        assembly: assembly(args.assembly),
        solver: solver(args.solver),
    };
    let rep: EigenReport = eigen(&desc, &options).context("eigen-analysis")?;
    let n = rep.nutation();
    if g.json {
        return print_json(&nutate::output::EigenOutput::new(&rep));
    }
    println!(
        "R = {:.6}, ω_s = {:.4} rad/s, Eq. 3 ω_N = {:.6} rad/s; {} assembly, solver {} (max residual {:.1e})",
        rep.inertia_ratio,
        rep.spin_rate,
        rep.eq3_nutation_frequency,
        rep.assembly.name(),
        rep.solver,
        rep.max_residual
    );
    if let Some(c) = &rep.builder_coupling {
        let spin_free = ["nutation", "fuel", "damper", "appendage"]
            .iter()
            .all(|g| c.decoupled("despin", g) && c.decoupled("spin", g));
        println!(
            "decoupling (builder): spin/despin variables {} the transverse ones; blocks {:?}",
            if spin_free {
                "decouple from"
            } else {
                "COUPLE to"
            },
            c.blocks
        );
    }
    println!(
        "{:>3} {:>14} {:>12} {:>12}  {:<9} {:>9} {:>9} {:>9}",
        "#", "Re [1/s]", "Im [rad/s]", "decay [s]", "label", "nutation", "damper", "fuel"
    );
    for (i, m) in rep.modes.iter().enumerate() {
        let p = |k: &str| m.participation.get(k).copied().unwrap_or(0.0);
        println!(
            "{:>3} {:>14.6e} {:>12.6} {:>12}  {:<9} {:>9.4} {:>9.4} {:>9.4}{}",
            i,
            m.re,
            m.im,
            if m.re.abs() <= rep.verdict.epsilon {
                "neutral".to_string()
            } else {
                format!("{:.4e}", m.decay_time)
            },
            m.label,
            p(groups::NUTATION),
            p(groups::DAMPER),
            p(groups::FUEL),
            if i == rep.nutation_mode { "  <- N" } else { "" }
        );
    }
    print_nutation(n, &rep.verdict);
    Ok(())
}

/// Runs `nutate boundary` on the paper satellite of `cfg` (a `[vehicle]` is dispatched by
/// `super::vehicle::run_boundary`).
pub fn run_boundary(
    cfg: nutate::config::NutateConfig,
    args: &BoundaryArgs,
    g: &Global,
) -> anyhow::Result<()> {
    let desc = cfg.spacecraft();
    match &args.kind {
        BoundaryKind::Cd {
            ratio,
            spin,
            damper,
        } => {
            only_for_vehicle("--damper", damper.as_deref())?;
            let spin = spin
                .as_deref()
                .map(|w| quantity("--spin", w, "rad/s"))
                .transpose()?;
            let band = boundary_cd(&desc, *ratio, spin)
                .with_context(|| options_given(&[("--ratio", *ratio), ("--spin", spin)]))?;
            let out = nutate::output::BoundaryCdOutput::new(band);
            if g.json {
                return print_json(&out);
            }
            let b = &out.band;
            println!("R = {:.6}, ω_s = {:.4} rad/s", b.inertia_ratio, b.spin_rate);
            print_band_ends(b.stable_somewhere, b.lower, b.upper, b.best.1);
            println!(
                "  most stabilizing c_d ≈ {:.4e} lb-s/ft, Re N = {:.4e} 1/s ({} evaluations)",
                n_s_per_m_to_lbf_s_per_ft(b.best.0),
                b.best.1,
                b.evaluations
            );
        }
        BoundaryKind::Ratio {
            cd,
            spin,
            rotor_only,
            epsilon,
        } => {
            let query = RatioQuery {
                damping_coefficient: cd
                    .as_deref()
                    .map(|c| quantity("--cd", c, "N*s/m"))
                    .transpose()?,
                spin_rate: spin
                    .as_deref()
                    .map(|w| quantity("--spin", w, "rad/s"))
                    .transpose()?,
                rotor_only: *rotor_only,
                epsilon: *epsilon,
            };
            let r = boundary_ratio(&desc, &query).with_context(|| {
                options_given(&[
                    ("--cd", query.damping_coefficient),
                    ("--spin", query.spin_rate),
                    ("--epsilon", Some(query.epsilon)),
                ])
            })?;
            let out = nutate::output::BoundaryRatioOutput::new(&r);
            if g.json {
                return print_json(&out);
            }
            match r.inertia_ratio {
                Some(ratio) => println!(
                    "inertia-ratio boundary R* = {ratio:.10} (c_d = {:.6e} lb-s/ft, ω_s = {} rad/s, Re N > {:e}): unstable below, stable above",
                    n_s_per_m_to_lbf_s_per_ft(out.damping_coefficient),
                    out.spin_rate,
                    epsilon
                ),
                None => println!(
                    "stable over the whole searched range {:?}",
                    ratio_search_range()
                ),
            }
        }
    }
    Ok(())
}

/// The command-line options given, with their SI values, for an error's context.
fn options_given(options: &[(&str, Option<f64>)]) -> String {
    let given: Vec<String> = options
        .iter()
        .filter_map(|(name, v)| v.map(|x| format!("{name} {x:e}")))
        .collect();
    if given.is_empty() {
        "with the configured values".into()
    } else {
        format!("with {}", given.join(", "))
    }
}

/// A command-line quantity: a bare number in `unit` (SI), or a number with its unit.
pub(super) fn quantity(option: &str, text: &str, unit: &str) -> anyhow::Result<f64> {
    nutate_units::quantity::to_si(text, unit).with_context(|| format!("{option} {text}"))
}

/// A grid axis given on the command line, `None` when the option is absent.
type GivenList = Option<Vec<f64>>;

impl SweepArgs {
    /// `--spins` (rad/s) and `--cds` (N·s/m) as lists, each `None` when not given; `max` caps
    /// each count.
    pub(super) fn spin_and_cd_lists(&self, max: usize) -> anyhow::Result<(GivenList, GivenList)> {
        let list = |option, s: &Option<String>, unit| {
            s.as_deref()
                .map(|s| parse_list(option, s, unit, max))
                .transpose()
        };
        Ok((
            list("--spins", &self.spins, "rad/s")?,
            list("--cds", &self.cds, "N*s/m")?,
        ))
    }
}

/// Parses `start:stop:count` or a comma list of quantities in `unit` (bare numbers are SI);
/// `max` caps the count.
pub(super) fn parse_list(
    option: &str,
    s: &str,
    unit: &str,
    max: usize,
) -> anyhow::Result<Vec<f64>> {
    let parts: Vec<&str> = s.split(':').collect();
    let list = if parts.len() == 3 {
        let a = quantity(option, parts[0], unit).context("range start")?;
        let b = quantity(option, parts[1], unit).context("range stop")?;
        let n: usize = parts[2]
            .trim()
            .parse()
            .with_context(|| format!("{option}: range count '{}'", parts[2]))?;
        anyhow::ensure!(
            (1..=max).contains(&n),
            "{option}: range count {n} must be between 1 and {max} (--max-points)"
        );
        linspace(a, b, n)
    } else {
        s.split(',')
            .map(|x| quantity(option, x, unit))
            .collect::<anyhow::Result<Vec<f64>>>()?
    };
    anyhow::ensure!(
        list.len() <= max,
        "{option}: {} values exceed --max-points {max}",
        list.len()
    );
    Ok(list)
}

/// Runs `nutate sweep` on the paper satellite of `cfg` (a `[vehicle]` is dispatched by
/// `super::vehicle::run_sweep`).
pub fn run_sweep(
    cfg: nutate::config::NutateConfig,
    args: &SweepArgs,
    g: &Global,
) -> anyhow::Result<()> {
    only_for_vehicle("--damper", args.damper.as_deref())?;
    let desc = cfg.spacecraft();
    let max = g.max_points;
    let ratios = match &args.ratios {
        Some(r) => parse_list("--ratios", r, "1", max)?,
        None => default_ratios(),
    };
    let (spins, cds) = args.spin_and_cd_lists(max)?;
    let axes = SweepAxes::new(&desc, &ratios, spins.as_deref(), cds.as_deref());
    let total = axes.points();
    anyhow::ensure!(
        total <= max,
        "sweep of {} ratios × {} spin rates × {} c_d = {total} grid points exceeds \
         --max-points {max}",
        axes.ratios.len(),
        axes.spins.len(),
        axes.cds.len()
    );
    let bar = if g.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(total as u64)
    };
    bar.set_style(
        ProgressStyle::with_template("sweep {bar:40} {pos}/{len} {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let progress = |done: usize, _total: usize| bar.set_position(done as u64);
    let points: Vec<SweepPoint> =
        sweep(&desc, &axes, &progress).context("sweep of --ratios × --spins × --cds")?;
    bar.finish_and_clear();
    if g.json {
        return print_json(&nutate::output::SweepOutput {
            schema: nutate::output::schema("sweep"),
            points,
        });
    }
    let mut w = csv::Writer::from_writer(std::io::stdout());
    w.write_record([
        "inertia_ratio",
        "spin_rate_rad_s",
        "damping_coefficient_n_s_per_m",
        "damping_coefficient_lb_s_per_ft",
        "nutation_re_per_s",
        "nutation_im_rad_s",
        "max_growth_rate_per_s",
        "stable",
    ])?;
    for p in &points {
        w.write_record([
            format!("{}", p.inertia_ratio),
            format!("{}", p.spin_rate),
            format!("{:e}", p.damping_coefficient),
            format!("{:e}", n_s_per_m_to_lbf_s_per_ft(p.damping_coefficient)),
            format!("{:e}", p.nutation_re),
            format!("{}", p.nutation_im),
            format!("{:e}", p.max_growth_rate),
            format!("{}", p.stable),
        ])?;
    }
    w.flush()?;
    Ok(())
}

/// Prints the ends of a c_d band (N·s/m; `None`: the band reaches that end of the search
/// range), in lbf·s/ft and N·s/m, or, when no c_d stabilizes the nutation, the best growth
/// rate reached (1/s).
pub(super) fn print_band_ends(
    stable_somewhere: bool,
    lower: Option<f64>,
    upper: Option<f64>,
    best_re: f64,
) {
    let show = |x: Option<f64>, open: &str| {
        x.map_or(open.to_string(), |v| {
            format!(
                "{:.8e} lb-s/ft ({:.8e} N s/m)",
                n_s_per_m_to_lbf_s_per_ft(v),
                v
            )
        })
    };
    if stable_somewhere {
        let lower = show(lower, "none (stable down to the search minimum)");
        let upper = show(upper, "none (stable up to the search maximum)");
        println!("  lower c_d1: {lower}");
        println!("  upper c_d2: {upper}");
    } else {
        println!("  no c_d stabilizes the nutation (best Re N = {best_re:.3e} 1/s)");
    }
}
