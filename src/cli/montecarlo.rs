//! `nutate montecarlo`: the probability that the configured design (the paper's satellite, or
//! the `[vehicle]` when the configuration has one) is unstable given the uncertainty of its
//! parameters (section `[montecarlo]` of the configuration, see `nutate_montecarlo`).
//!
//! `--samples N` and `--seed S` override `montecarlo.samples` and `montecarlo.seed`;
//! `--figures DIR` writes the decay-time and margin histograms (SVG and PNG); `--csv FILE`
//! writes one line per sample (index, drawn values, outcome).
//!
//! JSON (`--json`): `{"nominal": nutate_montecarlo::Outcome, "summary":
//! nutate_montecarlo::Summary}` (SI: growth rates 1/s, decay times s, frequencies rad/s; the
//! samples themselves only with `--csv`).

use super::{Global, print_json};
use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use nutate::api::montecarlo::{run, write_figures};
use nutate_montecarlo::{Samples, Summary};
use serde::Serialize;
use std::path::PathBuf;

/// Arguments of `nutate montecarlo`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Number of samples (default: `montecarlo.samples`).
    #[arg(long, value_name = "N")]
    pub samples: Option<usize>,
    /// Seed (default: `montecarlo.seed`); sample i draws from stream i of it.
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Write the histogram figures (SVG and PNG) into this directory.
    #[arg(long, value_name = "DIR")]
    pub figures: Option<PathBuf>,
    /// Write every sample as CSV.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

#[derive(Serialize)]
struct Output<'a> {
    nominal: &'a nutate_montecarlo::Outcome,
    summary: &'a Summary,
}

/// Runs `nutate montecarlo`.
pub fn run_montecarlo(args: &Args, g: &Global) -> anyhow::Result<()> {
    let cfg = g.config()?;
    let total = args.samples.unwrap_or(cfg.montecarlo.samples) as u64;
    let bar = if g.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(total)
    };
    bar.set_style(
        ProgressStyle::with_template("montecarlo {bar:40} {pos}/{len} {elapsed} (eta {eta})")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    // Redraws are rate-limited by indicatif, so ticking from every worker is cheap.
    let progress = |done: usize, _total: usize| bar.set_position(done as u64);
    let out = run(&cfg, args.samples, args.seed, &progress).context("Monte Carlo run")?;
    bar.finish_and_clear();
    if let Some(dir) = &args.figures {
        let files = write_figures(&out.summary, cfg.satellite.analysis.epsilon, dir)?;
        if !g.quiet {
            for f in files {
                eprintln!("wrote {}", f.display());
            }
        }
    }
    if let Some(path) = &args.csv {
        std::fs::write(path, samples_csv(&out.samples))
            .with_context(|| format!("writing {}", path.display()))?;
    }
    if g.json {
        return print_json(&Output {
            nominal: &out.nominal,
            summary: &out.summary,
        });
    }
    print_human(&out.nominal, &out.summary);
    Ok(())
}

fn samples_csv(s: &Samples) -> String {
    let mut out = String::from("index");
    for k in &s.keys {
        out.push(',');
        out.push_str(k);
    }
    out.push_str(",stable,max_growth_rate_per_s,nutation_re_per_s,nutation_frequency_rad_s,decay_time_s,discarded\n");
    for e in &s.evaluations {
        out.push_str(&e.index.to_string());
        for v in &e.values {
            out.push_str(&format!(",{v:e}"));
        }
        match (&e.outcome, &e.discarded) {
            (Some(o), _) => out.push_str(&format!(
                ",{},{:e},{:e},{},{:e},\n",
                o.stable, o.max_growth_rate, o.nutation_re, o.nutation_frequency, o.decay_time
            )),
            (None, reason) => out.push_str(&format!(
                ",,,,,,\"{}\"\n",
                reason.as_deref().unwrap_or("").replace('"', "'")
            )),
        }
    }
    out
}

fn print_human(nominal: &nutate_montecarlo::Outcome, s: &Summary) {
    println!(
        "nominal design: {} (max Re λ = {:.4e} 1/s, nutation decay time {:.4} s)",
        if nominal.stable { "stable" } else { "UNSTABLE" },
        nominal.max_growth_rate,
        nominal.decay_time
    );
    println!(
        "{} samples (seed {}, from index {}): {} analysed, {} discarded, {} unstable",
        s.samples, s.seed, s.first_sample, s.evaluated, s.discarded, s.unstable
    );
    if let Some(p) = s.probability_unstable {
        println!(
            "P(unstable) = {p:.6}; {:.0} % intervals: Wilson [{:.6}, {:.6}], Clopper–Pearson [{:.6}, {:.6}]",
            100.0 * s.confidence,
            s.wilson.lower,
            s.wilson.upper,
            s.clopper_pearson.lower,
            s.clopper_pearson.upper
        );
    }
    let d = &s.decay_time;
    let q = |p: f64| {
        d.quantiles
            .iter()
            .find(|x| (x.p - p).abs() < 1e-12)
            .map_or("-".to_string(), |x| format!("{:.4}", x.value))
    };
    println!(
        "nutation decay time over {} decaying samples [s]: 5 % {}, median {}, 95 % {}",
        d.count,
        q(0.05),
        q(0.5),
        q(0.95)
    );
    println!("rank correlation (Spearman) with the margin max Re λ and with instability:");
    let show = |r: Option<f64>| r.map_or("   n/a".to_string(), |v| format!("{v:+.3}"));
    for x in &s.sensitivity {
        println!(
            "  {:<50} {}  {}",
            x.key,
            show(x.spearman_growth_rate),
            show(x.spearman_unstable)
        );
    }
}
