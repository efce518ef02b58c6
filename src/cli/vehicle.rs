//! `nutate boundary` and `nutate sweep` on a `[vehicle]` description (`nutate::api::vehicle`
//! says what the paper satellite's options mean there).
//!
//! - `boundary cd [--damper NAME] [--spin W]`: the band [c_d1, c_d2] of the damper's c_d
//!   over which the nutation family decays, searched over the same c_d range as the paper's
//!   band (1e-9 … 1e4 lbf·s/ft) by `nutate::api::vehicle_stability::boundary_cd`; JSON
//!   `nutate/boundary-cd-vehicle/1`.
//! - `boundary ratio` and `--ratio`/`--ratios`: refused with the dotted keys to vary instead.
//! - `sweep [--spins LIST] [--cds LIST --damper NAME]`: the nutation eigenvalue on the grid
//!   of the vehicle's spin rate × the damper's c_d (`nutate::api::vehicle_stability::sweep`);
//!   JSON
//!   `nutate/sweep-vehicle/1`, CSV otherwise (one column per key).

use super::stability::{BoundaryArgs, BoundaryKind, SweepArgs, print_band_ends, quantity};
use super::{Global, print_json};
use anyhow::Context;
use nutate::api::vary::VaryError;
use nutate::api::vehicle::boundary_ratio_refusal;
use nutate::api::vehicle_stability::{Given, boundary_cd, sweep, sweep_axes};
use nutate::config::NutateConfig;
use nutate_spacecraft::Vehicle;

/// Runs `nutate boundary`: the damper band of a `[vehicle]`, else the paper satellite's
/// boundaries (`super::stability::run_boundary`).
pub fn run_boundary(args: &BoundaryArgs, g: &Global) -> anyhow::Result<()> {
    let cfg = g.config()?;
    match &cfg.vehicle {
        Some(v) => vehicle_boundary(&cfg, v, &args.kind, g),
        None => super::stability::run_boundary(cfg, args, g),
    }
}

/// Runs `nutate sweep`: the spin × c_d grid of a `[vehicle]`, else the paper satellite's
/// sweep (`super::stability::run_sweep`).
pub fn run_sweep(args: &SweepArgs, g: &Global) -> anyhow::Result<()> {
    let cfg = g.config()?;
    match &cfg.vehicle {
        Some(v) => vehicle_sweep(&cfg, v, args, g),
        None => super::stability::run_sweep(cfg, args, g),
    }
}

/// Runs `nutate boundary` on the configuration's vehicle `v`.
fn vehicle_boundary(
    cfg: &NutateConfig,
    v: &Vehicle,
    kind: &BoundaryKind,
    g: &Global,
) -> anyhow::Result<()> {
    let (ratio, spin, damper) = match kind {
        BoundaryKind::Cd {
            ratio,
            spin,
            damper,
        } => (ratio, spin, damper),
        BoundaryKind::Ratio { .. } => return Err(boundary_ratio_refusal(v).into()),
    };
    let spin = spin
        .as_deref()
        .map(|text| quantity("--spin", text, "rad/s").map(|value| Given { value, text }))
        .transpose()?;
    let found = boundary_cd(cfg, damper.as_deref(), *ratio, spin);
    // The refusals and the option errors say what to change; the search's own failures get
    // the command's context.
    let found = match found {
        Err(
            e @ (VaryError::Root { .. } | VaryError::Analysis { .. } | VaryError::Config { .. }),
        ) => {
            return Err(anyhow::Error::new(e).context("c_d band of the vehicle"));
        }
        other => other?,
    };
    let (name, band) = (found.damper, found.band);
    let out = nutate::output::BoundaryCdVehicleOutput::new(&v.name, &name, band);
    if g.json {
        return print_json(&out);
    }
    let b = &out.band;
    println!("vehicle {:?}, damper {:?} ({})", v.name, name, b.key);
    print_band_ends(b.stable_somewhere, b.lower, b.upper, b.best.1);
    println!(
        "  most stabilizing c_d ≈ {:.4e} N s/m, Re N = {:.4e} 1/s ({} evaluations)",
        b.best.0, b.best.1, b.evaluations
    );
    Ok(())
}

/// Runs `nutate sweep` on the configuration's vehicle `v`.
fn vehicle_sweep(
    cfg: &NutateConfig,
    v: &Vehicle,
    args: &SweepArgs,
    g: &Global,
) -> anyhow::Result<()> {
    let max = g.max_points;
    let (spins, cds) = args.spin_and_cd_lists(max)?;
    let spins = spins.zip(args.spins.as_deref());
    let axes = sweep_axes(
        cfg,
        args.ratios.as_deref(),
        spins,
        cds,
        args.damper.as_deref(),
    )?;
    let total: usize = axes.iter().map(|(_, x)| x.len()).product();
    anyhow::ensure!(
        total <= max,
        "sweep of {} = {total} grid points exceeds --max-points {max}",
        axes.iter()
            .map(|(k, x)| format!("{} {k}", x.len()))
            .collect::<Vec<_>>()
            .join(" × ")
    );
    let points = sweep(cfg, &axes).context("sweep of the vehicle")?;
    let keys: Vec<String> = axes.into_iter().map(|(k, _)| k).collect();
    if g.json {
        return print_json(&nutate::output::SweepVehicleOutput {
            schema: nutate::output::schema("sweep-vehicle"),
            name: v.name.clone(),
            keys,
            points,
        });
    }
    let mut w = csv::Writer::from_writer(std::io::stdout());
    let mut header = keys.clone();
    header.extend(
        [
            "nutation_re_per_s",
            "nutation_im_rad_s",
            "max_growth_rate_per_s",
            "stable",
        ]
        .map(String::from),
    );
    w.write_record(&header)?;
    for p in &points {
        let mut row: Vec<String> = p.values.iter().map(|x| format!("{x:e}")).collect();
        row.extend([
            format!("{:e}", p.re),
            format!("{}", p.im),
            format!("{:e}", p.max_growth_rate),
            format!("{}", p.stable),
        ]);
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}
