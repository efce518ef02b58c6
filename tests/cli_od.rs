//! `nutate od` from the command line (issue 18): TDM in and out, OEM out, lossless
//! CSV → TDM → CSV, strict input (every bad file an error that names the problem, nothing
//! written), geodetic parameters and the studies with `--json`.

use common::{json, nutate, stderr};
use std::path::Path;

use crate::common;

/// Three hours of ranges: enough for every path through the commands, quick to fit.
const SHORT: &str = "od.measurements.duration=10800";

fn p(path: &Path) -> String {
    path.to_string_lossy().into_owned()
}

#[test]
fn simulate_a_tdm_then_estimate_from_it_and_write_an_oem() {
    let dir = tempfile::tempdir().unwrap();
    let tdm = dir.path().join("ranges.tdm");
    let oem = dir.path().join("orbits.oem");
    let v = json(&nutate(&[
        "od",
        "simulate",
        "--out",
        &p(&tdm),
        "--json",
        "--quiet",
        "--set",
        SHORT,
    ]));
    assert_eq!(v["format"], "tdm");
    let count = v["count"].as_u64().unwrap();
    let text = std::fs::read_to_string(&tdm).unwrap();
    for k in [
        "CCSDS_TDM_VERS = 2.0",
        "TIME_SYSTEM = UTC",
        "PARTICIPANT_1 = TRACKER",
        "PARTICIPANT_2 = TARGET",
        "MODE = SEQUENTIAL",
        "PATH = 2,1",
        "RANGE_UNITS = km",
    ] {
        assert!(text.contains(k), "{k}");
    }
    assert_eq!(text.matches("\nRANGE = ").count() as u64, count);
    let r = json(&nutate(&[
        "od",
        "estimate",
        "--measurements",
        &p(&tdm),
        "--estimator",
        "batch",
        "--solve-for",
        "both",
        "--oem",
        &p(&oem),
        "--oem-step",
        "300",
        "--json",
        "--quiet",
        "--set",
        SHORT,
    ]));
    assert_eq!(r["convergence"]["converged"], true);
    assert_eq!(r["residuals"]["count"].as_u64(), Some(count));
    assert_eq!(r["satellites"].as_array().unwrap().len(), 2);
    assert!(r["second_order"]["covariance"].is_array());
    let o = std::fs::read_to_string(&oem).unwrap();
    assert!(o.starts_with("CCSDS_OEM_VERS = 3.0\n"));
    assert_eq!(o.matches("META_START").count(), 2);
    assert_eq!(o.matches("COVARIANCE_START").count(), 2);
    assert!(o.contains("OBJECT_NAME = TRACKER") && o.contains("REF_FRAME = EME2000"));
}

#[test]
fn csv_to_tdm_to_csv_is_lossless_with_a_ground_station() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b, c) = (
        dir.path().join("a.csv"),
        dir.path().join("b.tdm"),
        dir.path().join("c.csv"),
    );
    let station =
        r#"od.measurements.stations=[{"name":"KOUROU","latitude_deg":5.25,"longitude_deg":-52.8}]"#;
    for (args, what) in [
        (vec!["od", "simulate", "--out", &p(&a)], "simulate"),
        (
            vec!["od", "convert", "--input", &p(&a), "--output", &p(&b)],
            "to TDM",
        ),
        (
            vec!["od", "convert", "--input", &p(&b), "--output", &p(&c)],
            "back",
        ),
    ] {
        let mut full = args.clone();
        full.extend(["--quiet", "--set", SHORT, "--set", station]);
        let out = nutate(&full);
        assert!(out.status.success(), "{what}: {}", stderr(&out));
    }
    let tdm = std::fs::read_to_string(&b).unwrap();
    assert!(tdm.contains("PARTICIPANT_1 = KOUROU"));
    assert_eq!(
        std::fs::read_to_string(&a).unwrap(),
        std::fs::read_to_string(&c).unwrap()
    );
}

#[test]
fn bad_measurement_files_are_clear_errors_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let h = "time_s,link,station,satellite,range_m,sigma_m\n";
    let files: Vec<(&str, String, &[&str])> = vec![
        ("ranges.toml", "[\n]\n".into(), &["extension", ".csv"]),
        (
            "ranges",
            format!("{h}0,crosslink,,,3.5e7,10\n"),
            &["extension"],
        ),
        (
            "cut.csv",
            format!("{h}0,crosslink,,,35000000,10\n60,crosslink,,,35000100,1.0"),
            &["line 3", "newline"],
        ),
        (
            "dup.csv",
            format!("{h}0,crosslink,,,35000000,10\n0,crosslink,,,35000001,10\n"),
            &["line 3", "line 2", "duplicate"],
        ),
        (
            "bad.csv",
            format!("{h}0,crosslink,,,35000000,10\n60,crosslink,,,3.5e7x,10\n"),
            &["line 3", "range"],
        ),
        ("empty.csv", h.to_string(), &["no range"]),
        (
            "tai.tdm",
            "CCSDS_TDM_VERS = 2.0\nCREATION_DATE = 2024-01-01T00:00:00\nORIGINATOR = X\n\
             META_START\nTIME_SYSTEM = TAI\nPARTICIPANT_1 = TRACKER\nMETA_STOP\nDATA_START\n\
             DATA_STOP\n"
                .into(),
            &["line 5", "UTC"],
        ),
        (
            "broken.json",
            "[\n  {\"t\": 0, \"link\"\n".into(),
            &["not closed"],
        ),
    ];
    for (name, content, wants) in files {
        let input = dir.path().join(name);
        std::fs::write(&input, &content).unwrap();
        let oem = dir.path().join(format!("{name}.oem"));
        let out = nutate(&[
            "od",
            "estimate",
            "--measurements",
            &p(&input),
            "--estimator",
            "batch",
            "--oem",
            &p(&oem),
            "--quiet",
        ]);
        assert!(!out.status.success(), "{name} was accepted");
        let err = stderr(&out);
        for w in wants {
            assert!(err.contains(w), "{name}: `{w}` not in {err}");
        }
        assert!(!oem.exists(), "{name}: an OEM was written");
        let conv = dir.path().join(format!("{name}.out.csv"));
        let out = nutate(&[
            "od",
            "convert",
            "--input",
            &p(&input),
            "--output",
            &p(&conv),
            "--quiet",
        ]);
        assert!(!out.status.success() && !conv.exists(), "{name}: converted");
    }
    let missing = dir.path().join("missing.csv");
    let out = nutate(&["od", "estimate", "--measurements", &p(&missing), "--quiet"]);
    assert!(!out.status.success() && stderr(&out).contains("missing.csv"));
    // Unknown output extensions are refused before anything is computed or written.
    let txt = dir.path().join("ranges.txt");
    let out = nutate(&[
        "od",
        "simulate",
        "--out",
        &p(&txt),
        "--quiet",
        "--set",
        SHORT,
    ]);
    assert!(!out.status.success() && !txt.exists());
    assert!(stderr(&out).contains("extension"));
}

#[test]
fn geodetic_parameters_from_the_command_line() {
    // A day: J2 is determined by the ranges (over three hours its a priori still weighs).
    const DAY: &str = "od.measurements.duration=86400";
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("r.csv");
    let out = nutate(&["od", "simulate", "--out", &p(&csv), "--quiet", "--set", DAY]);
    assert!(out.status.success(), "{}", stderr(&out));
    let r = json(&nutate(&[
        "od",
        "estimate",
        "--measurements",
        &p(&csv),
        "--estimator",
        "batch",
        "--estimate-parameters",
        "j2",
        "--consider",
        "j3",
        "--json",
        "--quiet",
        "--set",
        DAY,
    ]));
    assert_eq!(r["parameters"][0]["parameter"], "j2");
    assert!(r["parameters"][0]["data_share"].as_f64().unwrap() > 0.9);
    assert!(r["consider_covariance"].is_array());
    let out = nutate(&[
        "od",
        "estimate",
        "--measurements",
        &p(&csv),
        "--estimate-parameters",
        "j7",
        "--quiet",
    ]);
    assert!(!out.status.success() && stderr(&out).contains("j7"));
    // The EKF cannot estimate parameters: said so.
    let out = nutate(&[
        "od",
        "estimate",
        "--measurements",
        &p(&csv),
        "--estimator",
        "ekf",
        "--estimate-parameters",
        "j2",
        "--quiet",
        "--set",
        SHORT,
    ]);
    assert!(!out.status.success() && stderr(&out).contains("batch"));
}

#[test]
fn the_studies_answer_in_json() {
    let mc = json(&nutate(&[
        "od",
        "study",
        "monte-carlo",
        "--seeds",
        "1",
        "--guesses",
        "2",
        "--hours",
        "6",
        "--json",
        "--quiet",
    ]));
    assert_eq!(mc["runs"].as_array().unwrap().len(), 2);
    assert_eq!(mc["dof"], 12);
    assert!(mc["chart"]["fraction_inside"].is_number());
    let gs = json(&nutate(&[
        "od",
        "study",
        "ground-station",
        "--json",
        "--quiet",
        "--set",
        "od.measurements.duration=21600",
    ]));
    assert_eq!(gs["with_station"]["rank"][0], 12);
    assert_eq!(gs["crosslink_only"]["rank"][0], 11);
    let j2 = json(&nutate(&[
        "od",
        "study",
        "j2",
        "--json",
        "--quiet",
        "--set",
        "od.measurements.duration=21600",
    ]));
    assert_eq!(j2["cases"].as_array().unwrap().len(), 2);
    assert!(j2["cases"][0]["sigma"].as_f64().unwrap() > 0.0);
}
