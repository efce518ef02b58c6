//! Exports the satellite state matrices of the eigen benches, and times this workspace's
//! solvers on one of them, for `benches/compare_numpy.py`:
//!
//! ```text
//! cargo run --release --example eigen_compare -- export [OUT_DIR] [k1,k2,...]
//! cargo run --release --example eigen_compare -- time OUT_DIR LABEL
//! OPENBLAS_NUM_THREADS=1 python3 benches/compare_numpy.py [OUT_DIR]
//! ```
//!
//! `export` writes `OUT_DIR/matrices.json` (default `target/eigen-matrices`): a list of
//! `{label, n, data}` with `data` the row-major entries (1/s), plus nutate-eigen's eigenvalues
//! (`values_re`, `values_im`) for the agreement check. `time` prints one JSON object with the
//! median time (s) of nutate-eigen's `eigenvalues`, `eigenpairs`, `selected` (the three
//! slowest oscillatory modes), `checked_auto` (`eigenpairs_checked` with the decision table,
//! residuals included), and faer's `eigenvalues`/`eigen`; each is the median over 7 repeats
//! of the mean of a batch lasting ≥ 0.2 s, single-threaded. The script alternates `time`
//! with its numpy timings matrix by matrix, so that both see the same machine load.
#![allow(missing_docs)]

#[path = "../benches/common/satellite_matrices.rs"]
mod satellite_matrices;

use nalgebra::DMatrix;
use nutate_eigen::{C64, Options, Select, Workspace};
use std::hint::black_box;
use std::time::Instant;

/// Median over 7 repeats of the mean time of a batch lasting ≥ 0.2 s (s).
fn time(mut f: impl FnMut()) -> f64 {
    let t0 = Instant::now();
    f();
    let once = t0.elapsed().as_secs_f64().max(1e-7);
    let batch = ((0.2 / once).ceil() as usize).max(1);
    let mut v: Vec<f64> = (0..7)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..batch {
                f();
            }
            t.elapsed().as_secs_f64() / batch as f64
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[3]
}

fn export(out: &str, ks: &[usize]) -> std::io::Result<()> {
    std::fs::create_dir_all(out)?;
    let opts = Options::default();
    let mut ws = Workspace::new();
    let mut items = Vec::new();
    for c in satellite_matrices::cases(ks) {
        let n = c.a.nrows();
        let data: Vec<f64> = (0..n)
            .flat_map(|r| (0..n).map(move |j| (r, j)))
            .map(|(r, j)| c.a[(r, j)])
            .collect();
        let values = ws.eigenvalues(&c.a, &opts).expect("eigenvalues");
        items.push(serde_json::json!({
            "label": c.label,
            "n": n,
            "data": data,
            "values_re": values.iter().map(|z| z.re).collect::<Vec<_>>(),
            "values_im": values.iter().map(|z| z.im).collect::<Vec<_>>(),
        }));
        eprintln!("{:>14}: n = {n}", c.label);
    }
    let path = format!("{out}/matrices.json");
    std::fs::write(&path, serde_json::to_string(&items).expect("json"))?;
    eprintln!("wrote {path}");
    Ok(())
}

fn load(dir: &str, label: &str) -> DMatrix<f64> {
    let text = std::fs::read_to_string(format!("{dir}/matrices.json")).expect("matrices.json");
    let items: Vec<serde_json::Value> = serde_json::from_str(&text).expect("json");
    let item = items
        .iter()
        .find(|i| i["label"] == label)
        .unwrap_or_else(|| panic!("no matrix {label}"));
    let n = item["n"].as_u64().expect("n") as usize;
    let data: Vec<f64> = item["data"]
        .as_array()
        .expect("data")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect();
    DMatrix::from_row_slice(n, n, &data)
}

/// The three slowest oscillatory modes (Im λ > 0).
fn slowest_three(values: &[C64]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..values.len()).filter(|&k| values[k].im > 0.0).collect();
    idx.sort_by(|&i, &j| values[i].im.total_cmp(&values[j].im));
    idx.truncate(3);
    idx
}

fn time_one(dir: &str, label: &str) {
    let a = load(dir, label);
    let n = a.nrows();
    let opts = Options::default();
    let mut ws = Workspace::new();
    let pick = slowest_three(ws.eigenvalues(&a, &opts).expect("eigenvalues"));
    let fm = faer::Mat::<f64>::from_fn(n, n, |r, j| a[(r, j)]);
    let tv = time(|| {
        black_box(ws.eigenvalues(black_box(&a), &opts).expect("eigenvalues"));
    });
    // The same solve without the split into irreducible blocks (the whole matrix at once).
    let whole = opts.with_split_blocks(false);
    let tw = time(|| {
        black_box(ws.eigenvalues(black_box(&a), &whole).expect("eigenvalues"));
    });
    let tp = time(|| {
        black_box(ws.eigenpairs(black_box(&a), &opts).expect("eigenpairs"));
    });
    let ts = time(|| {
        black_box(
            ws.eigenpairs_selected(black_box(&a), &opts, Select::Indices(&pick))
                .expect("selected"),
        );
    });
    let tc = time(|| {
        black_box(
            ws.eigenpairs_checked(black_box(&a), &opts, Select::All)
                .expect("checked"),
        );
    });
    // Which solver the decision table picks for all eigenpairs of this matrix.
    let auto_solver = ws
        .eigenpairs_checked(&a, &opts, Select::All)
        .expect("checked")
        .pairs
        .solver;
    let fv = time(|| {
        black_box(black_box(&fm).eigenvalues().expect("faer"));
    });
    let fp = time(|| {
        black_box(black_box(&fm).eigen().expect("faer"));
    });
    println!(
        "{}",
        serde_json::json!({
            "label": label, "n": n, "eigenvalues": tv, "eigenvalues_whole": tw,
            "eigenpairs": tp, "selected": ts,
            "checked_auto": tc, "faer_eigenvalues": fv, "faer_eigen": fp,
            "auto_solver": format!("{auto_solver:?}"),
        })
    );
}

fn main() -> std::io::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("time") if args.len() == 3 => {
            time_one(&args[1], &args[2]);
            Ok(())
        }
        Some("export") | None => {
            let out = args.get(1).map_or("target/eigen-matrices", String::as_str);
            let ks: Vec<usize> = args.get(2).map_or_else(
                || satellite_matrices::BENCH_K.to_vec(),
                |s| s.split(',').map(|x| x.trim().parse().expect("k")).collect(),
            );
            export(out, &ks)
        }
        _ => {
            eprintln!("usage: eigen_compare export [OUT_DIR] [k,...] | time OUT_DIR LABEL");
            std::process::exit(2);
        }
    }
}
