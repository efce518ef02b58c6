//! `nutate boundary` and `nutate sweep` on a `[vehicle]` description (`nutate::api::vehicle`
//! says what the paper satellite's options mean there).
//!
//! - `boundary cd [--damper NAME] [--spin W]`: the band [c_d1, c_d2] of the damper's c_d
//!   over which the nutation family decays, searched over the same c_d range as the paper's
//!   band (1e-9 … 1e4 lbf·s/ft) by `nutate::api::vary::band_key`; JSON
//!   `nutate/boundary-cd-vehicle/1`.
//! - `boundary ratio` and `--ratio`/`--ratios`: refused with the dotted keys to vary instead.
//! - `sweep [--spins LIST] [--cds LIST --damper NAME]`: the nutation eigenvalue on the grid
//!   of the vehicle's spin rate × the damper's c_d (`nutate::api::vary::grid_keys`); JSON
//!   `nutate/sweep-vehicle/1`, CSV otherwise (one column per key).

use super::stability::{
    BoundaryArgs, BoundaryKind, SweepArgs, parse_list, print_band_ends, quantity,
};
use super::{Global, print_json};
use anyhow::Context;
use nutate::api::vary::{BandSearch, band_key, grid_keys, with_value};
use nutate::api::vehicle::{damper_key, ratio_refusal, spin_key};
use nutate::config::NutateConfig;
use nutate_spacecraft::Vehicle;
use nutate_stability::boundary::BoundaryOptions;

/// Relative tolerance of a band end, as the paper's band (`BoundaryOptions::cd_rel_tol`).
fn ln_tolerance() -> f64 {
    BoundaryOptions::default().cd_rel_tol
}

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
        BoundaryKind::Ratio { .. } => {
            return Err(ratio_refusal(v, "boundary ratio", "(the R boundary)").into());
        }
    };
    if let Some(r) = ratio {
        return Err(ratio_refusal(v, "--ratio", &r.to_string()).into());
    }
    let (key, name) = damper_key(v, damper.as_deref())?;
    let cfg = match spin {
        Some(text) => {
            let w = quantity("--spin", text, "rad/s")?;
            let spin = spin_key(v, "--spin", text)?;
            with_value(cfg, &spin, w).with_context(|| format!("--spin {text}"))?
        }
        None => cfg.clone(),
    };
    let start = cfg
        .vehicle
        .as_ref()
        .and_then(|v| v.dampers.iter().find(|d| d.name == name))
        .map_or(0.0, |d| d.pendulum.damping_coefficient);
    let b = BoundaryOptions::default();
    let search = BandSearch {
        min: b.cd_min,
        max: b.cd_max,
        start,
        threshold: b.threshold,
        ln_tolerance: ln_tolerance(),
    };
    let band = band_key(&cfg, &key, &search).context("c_d band of the vehicle")?;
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
    if let Some(r) = &args.ratios {
        return Err(ratio_refusal(v, "--ratios", r).into());
    }
    let max = g.max_points;
    let mut axes: Vec<(String, Vec<f64>)> = Vec::new();
    if let Some(s) = &args.spins {
        axes.push((
            spin_key(v, "--spins", s)?,
            parse_list("--spins", s, "rad/s", max)?,
        ));
    }
    // The damper is checked even without --cds: a wrong name is an error, not ignored.
    let damper = if args.cds.is_some() || args.damper.is_some() {
        Some(damper_key(v, args.damper.as_deref())?)
    } else {
        None
    };
    if let (Some(c), Some((key, _))) = (&args.cds, &damper) {
        axes.push((key.clone(), parse_list("--cds", c, "N*s/m", max)?));
    }
    let total: usize = axes.iter().map(|(_, x)| x.len()).product();
    anyhow::ensure!(
        total <= max,
        "sweep of {} = {total} grid points exceeds --max-points {max}",
        axes.iter()
            .map(|(k, x)| format!("{} {k}", x.len()))
            .collect::<Vec<_>>()
            .join(" × ")
    );
    let refs: Vec<(&str, &[f64])> = axes
        .iter()
        .map(|(k, x)| (k.as_str(), x.as_slice()))
        .collect();
    let points = grid_keys(cfg, &refs).context("sweep of the vehicle")?;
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
