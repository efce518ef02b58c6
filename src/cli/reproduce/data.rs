//! The data behind each plot as CSV (long format: one row per point) and JSON.

use super::model::Plot;
use anyhow::Context;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;

/// Writes `plot` as CSV with columns `series`, then the x and y axis titles (with units).
/// Gaps (non-finite values) are written as empty cells.
pub fn write_csv(plot: &Plot, path: &Path) -> anyhow::Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("creating {}", path.display()))?;
    w.write_record(["series", &plot.x.title(), &plot.y.title()])?;
    let cell = |v: f64| {
        if v.is_finite() {
            format!("{v:e}")
        } else {
            String::new()
        }
    };
    for s in &plot.series {
        for (&x, &y) in s.x.iter().zip(&s.y) {
            w.write_record([s.label.as_str(), &cell(x), &cell(y)])?;
        }
    }
    w.flush()
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// Writes `plot` as JSON, with `numbers` (named scalar results of its recipe) added as the
/// field `numbers` when not empty.
pub fn write_plot_json(
    plot: &Plot,
    numbers: &BTreeMap<String, f64>,
    path: &Path,
) -> anyhow::Result<()> {
    let mut value = serde_json::to_value(plot).context("serialising JSON")?;
    if let (false, Some(map)) = (numbers.is_empty(), value.as_object_mut()) {
        map.insert(
            "numbers".into(),
            serde_json::to_value(numbers).context("serialising JSON")?,
        );
    }
    write_json(&value, path)
}

/// Writes any value as pretty JSON (non-finite numbers become `null`).
pub fn write_json<T: Serialize>(value: &T, path: &Path) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(value).context("serialising JSON")?;
    std::fs::write(path, text + "\n").with_context(|| format!("writing {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::reproduce::model::{Axis, Series, Style};

    #[test]
    fn csv_round_trips_values_and_marks_gaps() {
        let plot = Plot {
            id: "t".into(),
            title: "t".into(),
            x: Axis::linear("R", ""),
            y: Axis::log("c_d", "N s/m"),
            y_range: None,
            series: vec![Series::new(
                "ω_s = 5.65 rad/s",
                Style::Line,
                vec![0.1, 0.2],
                vec![1.0 / 3.0, f64::NAN],
            )],
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.csv");
        write_csv(&plot, &path).unwrap();
        let mut r = csv::Reader::from_path(&path).unwrap();
        assert_eq!(r.headers().unwrap(), vec!["series", "R", "c_d [N s/m]"]);
        let rows: Vec<csv::StringRecord> = r.records().map(Result::unwrap).collect();
        // `{:e}` prints the shortest representation that round-trips exactly.
        assert_eq!(
            rows[0][2].parse::<f64>().unwrap().to_bits(),
            (1.0f64 / 3.0).to_bits()
        );
        assert_eq!(&rows[1][2], "");
        let json = dir.path().join("t.json");
        write_json(&plot, &json).unwrap();
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
        assert!(v["series"][0]["y"][1].is_null());
    }
}
