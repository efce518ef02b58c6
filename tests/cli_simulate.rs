//! `nutate simulate`: the nonlinear time-domain check from the command line (issue 7, item 5):
//! JSON fields, the CSV time history, and agreement with the eigenvalue it reports.

use common::nutate;

use crate::common;

#[test]
fn simulate_json_and_csv_agree_with_the_flexible_eigenvalue() {
    let csv = std::env::temp_dir().join(format!("nutate_simulate_{}.csv", std::process::id()));
    let csv_arg = csv.to_string_lossy().to_string();
    let out = nutate(&[
        "simulate",
        "--json",
        "--quiet",
        "--segments",
        "4",
        "--duration",
        "60",
        "--csv",
        &csv_arg,
        "--set",
        "satellite.flexible.enabled=true",
        "--set",
        "satellite.fuel.mode=locked",
        "--set",
        "satellite.flexible.damping_ratio=0.002",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    let re = v["linear"]["re"].as_f64().unwrap();
    let im = v["linear"]["im"].as_f64().unwrap();
    let fit_re = v["fit"]["growth_rate"].as_f64().unwrap();
    let fit_im = v["fit"]["frequency"].as_f64().unwrap();
    assert_eq!(v["segments"].as_u64(), Some(4));
    assert_eq!(v["steps"].as_u64(), Some(6000));
    // (1,1,1) at R = 0.45: the 4-strip lumping error is ~1e-4 on the rate and ~1e-5 on the
    // frequency (library tests); 1e-3 and 1e-4 catch a wrong model or a broken mapping of
    // the eigenvector, which give errors of order one.
    assert!((fit_re / re - 1.0).abs() < 1e-3, "{fit_re} vs {re}");
    assert!((fit_im / im - 1.0).abs() < 1e-4, "{fit_im} vs {im}");
    let rel = v["relative_difference"]["re"].as_f64().unwrap();
    assert!((rel - (fit_re / re - 1.0)).abs() < 1e-12);
    let text = std::fs::read_to_string(&csv).expect("CSV written");
    let _ = std::fs::remove_file(&csv);
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "time_s");
    assert!(header.contains(&"eps1_a_m") && header.contains(&"nu1_b_m"));
    assert_eq!(header.last(), Some(&"energy_j"));
    let rows: Vec<&str> = lines.collect();
    // Samples every 1/8 nutation period (~0.23 s) over 60 s, plus t = 0.
    assert!(rows.len() > 200, "{} rows", rows.len());
    assert!(rows.iter().all(|r| r.split(',').count() == header.len()));
}

/// A start far outside the small-motion range (|α̇| = 1 rad/s on the nutation eigenvector)
/// makes the explicit integration diverge within a second: a typed, explanatory error, not a
/// NaN fit.
#[test]
fn a_diverging_run_is_a_named_error() {
    let o = nutate(&[
        "simulate",
        "--quiet",
        "--amplitude",
        "1",
        "--duration",
        "20",
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("diverged at t =") && err.contains("reduce the amplitude"),
        "{err}"
    );
}
