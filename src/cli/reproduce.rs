//! `nutate reproduce [--out DIR] [--quick] [--only IDS]`: every figure of the first paper and
//! the orbit-determination scenario of the second, as PNG and SVG plots, the data behind each
//! as CSV and JSON, and `report.md` / `report.html` setting each claim of the paper beside the
//! computed result.
//!
//! Files in DIR: for each computed plot `<id>.png`, `<id>.svg`, `<id>.csv` (columns `series`,
//! x, y, with units in the header) and `<id>.json` (the plot: axes with units, series, and
//! `numbers`, the recipe's named scalar results, when it has any);
//! `report.md`, `report.html`, `config.toml` (the configuration used) and `manifest.json`
//! (the run record, also printed by `--json`; fields in [`record`]).
//!
//! DIR is built in a temporary sibling and swapped in at the end (see [`atomic`]): on any error
//! an existing DIR is left as it was. A figure whose science the workspace does not have yet is
//! reported as "not yet computed (capability missing)", never drawn from stand-in data.

mod atomic;
mod claims;
mod data;
mod model;
mod plot;
mod progress;
mod recipes;
mod record;
mod report;

use super::{Global, print_json};
use anyhow::{Context, bail};
use model::Outcome;
use record::{PartRecord, RunRecord, Status};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `nutate reproduce`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Output directory; replaced whole, atomically, at the end of a successful run.
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
    /// Coarse grids: the same files in a fraction of the time.
    #[arg(long)]
    pub quick: bool,
    /// Only these parts (comma-separated): fig3, model, fig5, fig6, fig7, fig8, fig9, fig10,
    /// timedomain, od.
    #[arg(long, value_delimiter = ',', value_name = "IDS")]
    pub only: Vec<String>,
}

/// Runs `nutate reproduce`.
pub fn run(args: &Args, g: &Global) -> anyhow::Result<()> {
    let start = Instant::now();
    let started_utc = record::now_utc();
    for id in &args.only {
        if recipes::find(id).is_none() {
            let ids: Vec<&str> = recipes::RECIPES.iter().map(|r| r.id).collect();
            bail!("--only {id}: no such part (known: {})", ids.join(", "));
        }
    }
    // Configuration first: a bad one must fail before anything touches the disk.
    let cfg = g.config()?;
    let config_toml = cfg.to_toml().context("serialising the configuration")?;
    let staging = atomic::Staging::new(&args.out)?;
    let progress = progress::Progress::new(g.quiet);
    let ctx = recipes::Ctx {
        cfg: &cfg,
        quick: args.quick,
        progress: &progress,
    };

    let total = progress.bar(recipes::RECIPES.len() as u64, "reproduce");
    let mut parts = Vec::new();
    for r in recipes::RECIPES {
        total.set_message(r.id);
        let selected = args.only.is_empty() || args.only.iter().any(|o| o == r.id);
        parts.push(run_part(r, &ctx, selected, staging.path())?);
        total.inc(1);
    }
    total.finish_and_clear();

    let claims = record::resolve_claims(&parts);
    let mut run = RunRecord {
        generator: "nutate reproduce",
        version: env!("CARGO_PKG_VERSION"),
        quick: args.quick,
        started_utc,
        total_seconds: 0.0,
        out_dir: staging.target().display().to_string(),
        parts,
        claims,
        versions: record::versions(),
    };
    let dir = staging.path();
    let write = |name: &str, text: &str| {
        std::fs::write(dir.join(name), text).with_context(|| format!("writing {name}"))
    };
    write("config.toml", &config_toml)?;
    run.total_seconds = start.elapsed().as_secs_f64();
    write("report.md", &report::markdown(&run, &config_toml))?;
    write("report.html", &report::html(&run, &config_toml))?;
    data::write_json(&run, &dir.join(atomic::MARKER))?;
    let out = staging.target().to_path_buf();
    staging.commit()?;

    if g.json {
        print_json(&run)
    } else {
        print_summary(&run, &out);
        Ok(())
    }
}

/// Computes one recipe and writes its files into `dir`.
fn run_part(
    r: &'static recipes::Recipe,
    ctx: &recipes::Ctx,
    selected: bool,
    dir: &Path,
) -> anyhow::Result<PartRecord> {
    let mut part = PartRecord {
        id: r.id,
        title: r.title,
        paper: r.paper,
        status: Status::Skipped,
        missing_capability: None,
        compute_seconds: 0.0,
        write_seconds: 0.0,
        files: Vec::new(),
        data: model::FigureData::default(),
    };
    if !selected {
        return Ok(part);
    }
    let t0 = Instant::now();
    let outcome = (r.run)(ctx).with_context(|| format!("{} ({}): {}", r.paper, r.id, r.title))?;
    part.compute_seconds = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    match outcome {
        Outcome::Missing(what) => {
            part.status = Status::Missing;
            part.missing_capability = Some(what);
        }
        Outcome::Computed(data) => {
            part.status = Status::Computed;
            for p in &data.plots {
                let file = |ext: &str| format!("{}.{ext}", p.id);
                plot::write_png(p, &dir.join(file("png")))?;
                plot::write_svg(p, &dir.join(file("svg")))?;
                data::write_csv(p, &dir.join(file("csv")))?;
                data::write_plot_json(p, &data.numbers, &dir.join(file("json")))?;
                part.files.extend(["png", "svg", "csv", "json"].map(file));
            }
            part.data = data;
        }
    }
    part.write_seconds = t1.elapsed().as_secs_f64();
    Ok(part)
}

/// The human summary on stdout.
fn print_summary(run: &RunRecord, out: &Path) {
    println!("{:<7} {:<9} {:>9}  title", "part", "status", "time [s]");
    for p in &run.parts {
        let status = format!("{:?}", p.status).to_lowercase();
        let time = p.compute_seconds + p.write_seconds;
        println!("{:<7} {:<9} {:>9.3}  {}", p.id, status, time, p.title);
    }
    let n = |v: model::Verdict| run.claims.iter().filter(|c| c.verdict == v).count();
    println!(
        "claims: {} agree, {} partly, {} disagree, {} not yet computed",
        n(model::Verdict::Agrees),
        n(model::Verdict::Partly),
        n(model::Verdict::Disagrees),
        n(model::Verdict::NotComputed)
    );
    println!(
        "total {:.2} s; report: {}",
        run.total_seconds,
        out.join("report.md").display()
    );
}
