//! Issue 15, case by case: each input the issue found accepted silently, refused late, or
//! answered with a panic, a hang or a vague message, run through the `nutate` binary.

use crate::common;

use common::{json, nutate, stderr, stdout};
use std::path::Path;

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

/// Runs and expects a failure whose message (stderr, or the problem list `config check`
/// prints on stdout) contains every one of `needles`.
fn refused(args: &[&str], needles: &[&str]) {
    let o = nutate(args);
    let e = format!("{}{}", stdout(&o), stderr(&o));
    assert!(!o.status.success(), "{args:?} succeeded");
    assert!(!e.contains("panicked"), "{args:?}: {e}");
    for n in needles {
        assert!(e.contains(n), "{args:?}: {n:?} not in {e}");
    }
}

#[test]
fn tables_from_lists_and_overlong_lists_are_refused() {
    let d = tempfile::tempdir().unwrap();
    let a = write(d.path(), "a.toml", "array = [1.0, 2.0]\n");
    refused(&["--config", &a, "modes"], &["array", "table"]);
    let b = write(
        d.path(),
        "b.toml",
        "[satellite.rotor]\nimbalance = [0.0, 0.0, 0.5]\n",
    );
    refused(
        &["--config", &b, "config", "check"],
        &["satellite.rotor.imbalance", "exactly 2"],
    );
    let c = write(
        d.path(),
        "c.toml",
        "[satellite.platform]\ncm_position = [0, 0, 1.3716, 77]\n",
    );
    refused(
        &["--config", &c, "config", "check"],
        &["cm_position", "exactly 3"],
    );
}

#[test]
fn mode_damping_needs_one_entry_per_mode() {
    // The README's old example: two entries for the one twisting mode of the default.
    refused(
        &[
            "eigen",
            "--set",
            "satellite.flexible.enabled=true",
            "--set",
            "satellite.flexible.mode_damping.twisting=[0.002,0.005]",
        ],
        &["satellite.flexible.mode_damping.twisting", "has 2 entries"],
    );
    // The README's example as it is now: with two twisting modes it runs.
    let o = nutate(&[
        "eigen",
        "--set",
        "satellite.flexible.enabled=true",
        "--set",
        "satellite.flexible.modes.twisting=2",
        "--set",
        "satellite.flexible.mode_damping.twisting=[0.002,0.005]",
        "--json",
    ]);
    assert!(json(&o)["modes"].as_array().is_some());
}

#[test]
fn absurd_values_are_refused_by_check_before_any_command() {
    for set in [
        "array.boom_line_density=1e300",
        "array.blanket_areal_density=1e100",
        "satellite.rotor.height=1e300",
        "array.length=1e300",
        "satellite.damper.damping_coefficient=1e300",
        "satellite.rotor.imbalance=[0.1,0]",
        "satellite.array_mount.cant_angle=-7",
        "satellite.flexible.modes.bending=1000",
        "satellite.flexible.damping_ratio=-0.1",
    ] {
        let key = set.split('=').next().unwrap();
        // `config check` and the command refuse it alike, naming the key.
        refused(&["--set", set, "config", "check"], &[key]);
        refused(&["--set", set, "modes"], &[key]);
        refused(&["--set", set, "eigen"], &[key]);
    }
    // Values print in scientific notation, never as a 301-digit integer.
    let o = nutate(&["--set", "array.length=1e300", "config", "check"]);
    assert!(
        stdout(&o).contains("array.length = 1e300"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn non_finite_numbers_are_refused_in_files_and_overrides_alike() {
    let d = tempfile::tempdir().unwrap();
    let f = write(d.path(), "n.toml", "[od.measurements]\ngmst0_deg = nan\n");
    refused(
        &["--config", &f, "config", "check"],
        &["od.measurements.gmst0_deg", "finite"],
    );
    refused(
        &[
            "--set",
            "satellite.flexible.damping_ratio=nan",
            "config",
            "check",
        ],
        &["finite"],
    );
    refused(
        &["--set", "satellite.spin_rate=-inf", "config", "check"],
        &["finite"],
    );
}

#[test]
fn only_regular_files_are_read_and_os_errors_are_not_doubled() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("dir.toml");
    std::fs::create_dir(&dir).unwrap();
    refused(
        &["--config", &dir.display().to_string(), "config", "check"],
        &["not a regular file"],
    );
    #[cfg(unix)]
    {
        let fifo = d.path().join("cfg.toml");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .is_ok_and(|s| s.success());
        if made {
            // Would block forever if the FIFO were opened for reading.
            refused(
                &["--config", &fifo.display().to_string(), "config", "check"],
                &["not a regular file"],
            );
        }
    }
    let o = nutate(&["--config", "/no/such/file.toml", "config", "check"]);
    let e = stderr(&o);
    assert_eq!(e.matches("os error 2").count(), 1, "{e}");
}

#[test]
fn negative_option_values_parse_without_an_equals_sign() {
    // Parsed as a number, then refused by the validation, not by the argument parser.
    let o = nutate(&["boundary", "cd", "--ratio", "-1"]);
    let e = stderr(&o);
    assert!(!o.status.success());
    assert!(!e.contains("unexpected argument"), "{e}");
    assert!(e.contains("inertia_ratio"), "{e}");
    let o = nutate(&["boundary", "ratio", "--epsilon", "-1e-3"]);
    let e = stderr(&o);
    assert!(
        !e.contains("unexpected argument") && e.contains("--epsilon"),
        "{e}"
    );
}

#[test]
fn work_is_capped_before_it_starts() {
    refused(
        &["simulate", "--duration", "1e300", "--step", "1e-9"],
        &["--max-steps"],
    );
    refused(&["sweep", "--ratios", "0.3:1.1:1000000"], &["--max-points"]);
}

#[test]
fn quantities_with_units_equal_their_si_numbers() {
    // The default c_d is the paper's 0.015 lb-s/ft, stored in N·s/m.
    let si = json(&nutate(&["boundary", "ratio", "--json"]));
    let with_unit = json(&nutate(&[
        "boundary",
        "ratio",
        "--cd",
        "0.015 lbf*s/ft",
        "--json",
    ]));
    let a = si["damping_coefficient"].as_f64().unwrap();
    let b = with_unit["damping_coefficient"].as_f64().unwrap();
    // Both are 0.015 × 4.4482216152605 / 0.3048 formed in one or two roundings: 4 ulps.
    assert!((a - b).abs() <= 4.0 * f64::EPSILON * a, "{a} vs {b}");
    assert_eq!(si["inertia_ratio"], with_unit["inertia_ratio"]);
    // In a file and in --set the same.
    let o = nutate(&[
        "--set",
        "satellite.damper.damping_coefficient=0.015 lbf*s/ft",
        "config",
        "check",
        "--json",
    ]);
    assert_eq!(json(&o)["valid"], true);
    refused(
        &[
            "--set",
            "satellite.damper.damping_coefficient=3 kg",
            "config",
            "check",
        ],
        &["satellite.damper.damping_coefficient"],
    );
}
