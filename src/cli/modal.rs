//! `nutate modal`: modal data files of an appendage (`nutate-modal`, docs/modal.md).
//!
//! * `nutate modal export --out FILE [--format json|csv]` writes the configured FRUSA wing
//!   (`array` section of the configuration, its mode counts per class as `nutate modes`
//!   uses them, or `--modes B,T,L`) as a modal file: rigid mass properties about the wing root, the modes with
//!   P_i and H_i, wing axes, SI.
//! * `nutate modal check FILE [--mass-normalise] [--json]` reads a modal file (JSON, modal
//!   CSV or node table, told apart by content), validates it and prints the effective-mass
//!   sum-rule report. JSON (`--json`, schema `nutate/modal-check/1`): `file`, `format`,
//!   `appendage` {`mass` kg, `first_moment` kg m, `inertia` kg m², `modes`, `frequencies`
//!   rad/s, `spin_integrals`}, `sum_rules` (`nutate_modal::SumRuleReport`). A file that
//!   violates a sum rule or any other check is an error (non-zero exit) naming it.

use super::{Global, print_json};
use anyhow::Context;
use nutate::output::{ModalAppendageSummary, ModalCheckOutput, schema};
use nutate_modal::{Reduction, SumRuleReport, WriteFormat};
use nutate_modes::Wing;
use std::path::{Path, PathBuf};

/// Form of the exported file.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// JSON document, schema `nutate/modal/1`.
    Json,
    /// Modal CSV (`[rigid]` and `[modes]` sections).
    Csv,
}

/// Arguments of `nutate modal`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Subcommand, Debug)]
enum Command {
    /// Write the configured FRUSA wing as a modal file.
    Export {
        /// The file to write.
        #[arg(long, value_name = "FILE")]
        out: PathBuf,
        /// Form of the file.
        #[arg(long, value_enum, default_value_t = Format::Json)]
        format: Format,
        /// Mode counts bending,twisting,lateral (e.g. `1,1,1`, the default flexible
        /// satellite's `satellite.flexible.modes`); without it the array's own counts
        /// (`array.bending_modes`, …), as `nutate modes` uses them.
        #[arg(long, value_name = "B,T,L", value_delimiter = ',')]
        modes: Option<Vec<usize>>,
    },
    /// Read and validate a modal file or node table; print the sum-rule report.
    Check {
        /// The modal file (JSON, modal CSV or node table).
        file: PathBuf,
        /// Scale node-table shapes to unit modal mass before reporting.
        #[arg(long)]
        mass_normalise: bool,
    },
}

/// Runs `nutate modal`.
pub fn run(args: &Args, g: &Global) -> anyhow::Result<()> {
    match &args.command {
        Command::Export { out, format, modes } => export(out, *format, modes.as_deref(), g),
        Command::Check {
            file,
            mass_normalise,
        } => check(file, *mass_normalise, g),
    }
}

fn export(out: &Path, format: Format, modes: Option<&[usize]>, g: &Global) -> anyhow::Result<()> {
    let cfg = g.config()?;
    let a = &cfg.array;
    let counts = match modes {
        Some(&[b, t, l]) => [b, t, l],
        Some(other) => anyhow::bail!("--modes needs three counts B,T,L, got {other:?}"),
        None => [a.bending_modes, a.twisting_modes, a.lateral_modes],
    };
    let wing = Wing::new(a, counts).context("wing modes of the configured array")?;
    let data = wing.modal_data();
    let form = match format {
        Format::Json => WriteFormat::Json,
        Format::Csv => WriteFormat::Csv,
    };
    nutate_modal::write(out, &data, "wing", form)?;
    if !g.quiet {
        eprintln!(
            "wrote {}: the configured FRUSA wing, {} modes (bending, twisting, lateral = {:?})",
            out.display(),
            data.modes.len(),
            counts
        );
    }
    Ok(())
}

fn check(file: &Path, mass_normalise: bool, g: &Global) -> anyhow::Result<()> {
    let name = file
        .file_stem()
        .map_or_else(|| "appendage".into(), |s| s.to_string_lossy().into_owned());
    let loaded = nutate_modal::load_with(file, &name, Reduction { mass_normalise })?;
    let d = &loaded.data;
    let j = &d.inertia;
    let report = ModalCheckOutput {
        schema: schema("modal-check"),
        file: file.display().to_string(),
        format: loaded.format,
        appendage: ModalAppendageSummary {
            mass: d.mass,
            first_moment: [d.first_moment.x, d.first_moment.y, d.first_moment.z],
            inertia: std::array::from_fn(|r| std::array::from_fn(|c| j[(r, c)])),
            modes: d.modes.iter().map(|m| m.name.clone()).collect(),
            frequencies: d.modes.iter().map(|m| m.frequency).collect(),
            spin_integrals: d.spin_integrals.is_some(),
        },
        sum_rules: loaded.sum_rules,
    };
    if g.json {
        return print_json(&report);
    }
    print_table(&report);
    Ok(())
}

fn fraction(f: Option<f64>) -> String {
    f.map_or_else(|| "-".into(), |x| format!("{x:.6}"))
}

fn print_table(r: &ModalCheckOutput) {
    let a = &r.appendage;
    let s: &SumRuleReport = &r.sum_rules;
    println!(
        "{} ({:?}): mass {:.6} kg, {} modes, spin integrals {}",
        r.file,
        r.format,
        a.mass,
        a.modes.len(),
        if a.spin_integrals {
            "present"
        } else {
            "absent"
        }
    );
    println!(
        "{:>14} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11}",
        "mode", "f (Hz)", "m_x (kg)", "m_y (kg)", "m_z (kg)", "J_x", "J_y", "J_z"
    );
    for (m, f) in s.modes.iter().zip(&a.frequencies) {
        println!(
            "{:>14} {:>11.6} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e}",
            m.name,
            nutate_units::rad_s_to_hz(*f),
            m.translation[0],
            m.translation[1],
            m.translation[2],
            m.rotation[0],
            m.rotation[1],
            m.rotation[2]
        );
    }
    let t = s.translation_fraction;
    let q = s.rotation_fraction;
    println!(
        "effective-mass fractions: translation x {:.6}, y {:.6}, z {:.6}; rotation (about the \
         mount) x {}, y {}, z {}",
        t[0],
        t[1],
        t[2],
        fraction(q[0]),
        fraction(q[1]),
        fraction(q[2])
    );
    println!(
        "sum rules hold (tolerance {:e} relative): largest missing share {:.3e} of the mass, \
         {:.3e} of the largest principal inertia",
        s.tolerance, s.translation_missing, s.rotation_missing
    );
}
