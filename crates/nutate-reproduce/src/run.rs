//! One reproduction run: every selected recipe computed and written into a directory, with
//! the claims resolved and the report, the configuration and the manifest beside them.

use crate::error::{ReproduceError, Result, Within};
use crate::model::{FigureData, Outcome};
use crate::progress::Progress;
use crate::recipes::{Ctx, RECIPES, Recipe};
use crate::record::{self, PartRecord, RunRecord, Status};
use crate::{Inputs, data, report};
use rayon::prelude::*;
use std::path::Path;
use std::time::Instant;

/// The manifest of a run directory (the run record as JSON; also the marker by which the
/// `nutate` command recognises a directory it may replace).
pub const MANIFEST: &str = "manifest.json";

/// Recipes started before the others, longest first (measured `compute_seconds` of the
/// report's timing table; the rest keep report order).
const LONGEST_FIRST: &[&str] = &["timedomain", "fig6", "fig10"];

/// What to run.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct RunOptions {
    /// Coarse grids: the same files in a fraction of the time.
    pub quick: bool,
    /// Only these recipe ids (all when empty).
    pub only: Vec<String>,
    /// The directory the files will end up in (recorded in the manifest; the run itself
    /// writes into the directory given to [`run`]).
    pub out_dir: String,
    /// The configuration text recorded as `config.toml` and in the report.
    pub config_toml: String,
}

/// Checks that every id of `only` names a recipe.
///
/// # Errors
/// [`ReproduceError::Undetermined`] naming the unknown id and the known ones.
pub fn check_only(only: &[String]) -> Result<()> {
    for id in only {
        if crate::recipes::find(id).is_none() {
            let ids: Vec<&str> = RECIPES.iter().map(|r| r.id).collect();
            return Err(ReproduceError::Undetermined {
                what: format!("--only {id}: no such part (known: {})", ids.join(", ")),
            });
        }
    }
    Ok(())
}

/// Runs the selected recipes into `dir` (which must exist) and writes `report.md`,
/// `report.html`, `config.toml` and [`MANIFEST`] there.
///
/// # Errors
/// The first recipe, drawing or writing failure.
pub fn run(
    inputs: &Inputs,
    options: &RunOptions,
    dir: &Path,
    progress: &dyn Progress,
) -> Result<RunRecord> {
    let start = Instant::now();
    let started_utc = record::now_utc();
    check_only(&options.only)?;
    let ctx = Ctx {
        inputs,
        quick: options.quick,
        progress,
    };
    let total = progress.task(RECIPES.len() as u64, "reproduce");
    // The parts are independent: run them side by side, the longest first (the time-domain
    // check is two long integrations that do not spread over the cores by themselves; started
    // last, it would set the run's wall time alone), then put them back in report order.
    let mut order: Vec<usize> = (0..RECIPES.len()).collect();
    order.sort_by_key(|&i| {
        LONGEST_FIRST
            .iter()
            .position(|&id| id == RECIPES[i].id)
            .unwrap_or(LONGEST_FIRST.len())
    });
    let mut parts = order
        .par_iter()
        .map(|&i| {
            let r = &RECIPES[i];
            let selected = options.only.is_empty() || options.only.iter().any(|o| o == r.id);
            let part = run_part(r, &ctx, selected, dir);
            total.inc(1);
            part.map(|p| (i, p))
        })
        .collect::<Result<Vec<_>>>()?;
    parts.sort_by_key(|&(i, _)| i);
    let parts: Vec<PartRecord> = parts.into_iter().map(|(_, p)| p).collect();
    total.finish();
    let claims = record::resolve_claims(&parts);
    let mut run = RunRecord {
        generator: "nutate reproduce",
        version: env!("CARGO_PKG_VERSION"),
        quick: options.quick,
        started_utc,
        total_seconds: 0.0,
        threads: rayon::current_num_threads(),
        out_dir: options.out_dir.clone(),
        parts,
        claims,
        versions: record::versions(),
    };
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|source| ReproduceError::Io { path, source })
    };
    write("config.toml", &options.config_toml)?;
    run.total_seconds = start.elapsed().as_secs_f64();
    write("report.md", &report::markdown(&run, &options.config_toml))?;
    write("report.html", &report::html(&run, &options.config_toml))?;
    data::write_json(&run, &dir.join(MANIFEST))?;
    Ok(run)
}

/// Computes one recipe and writes its files into `dir`.
fn run_part(r: &'static Recipe, ctx: &Ctx, selected: bool, dir: &Path) -> Result<PartRecord> {
    let mut part = PartRecord {
        id: r.id,
        title: r.title,
        paper: r.paper,
        status: Status::Skipped,
        missing_capability: None,
        compute_seconds: 0.0,
        write_seconds: 0.0,
        files: Vec::new(),
        data: FigureData::default(),
    };
    if !selected {
        return Ok(part);
    }
    let t0 = Instant::now();
    let outcome = (r.run)(ctx).within(&format!("{} ({}): {}", r.paper, r.id, r.title))?;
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
                #[cfg(feature = "plot")]
                {
                    crate::plot::write_png(p, &dir.join(file("png")))?;
                    crate::plot::write_svg(p, &dir.join(file("svg")))?;
                    part.files.extend(["png", "svg"].map(file));
                }
                data::write_csv(p, &dir.join(file("csv")))?;
                data::write_plot_json(p, &data.numbers, &dir.join(file("json")))?;
                part.files.extend(["csv", "json"].map(file));
            }
            part.data = data;
        }
    }
    part.write_seconds = t1.elapsed().as_secs_f64();
    Ok(part)
}
