//! `nutate modes`: the lateral frequency accepted as direct input (issue 3); `nutate modal
//! export|check`: the configured wing as a modal file, read back (issue 17).

use common::nutate;

use crate::common;

#[test]
fn lateral_frequency_as_direct_input_is_honoured() {
    let o = nutate(&["modes", "--lateral-hz", "8.375", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let f1 = v["lateral"][0].as_f64().unwrap();
    // G·t is solved by Brent to 1e-12 relative in frequency; 1e-9 leaves room for the
    // re-evaluation of the root in the output path.
    assert!((f1 / 8.375 - 1.0).abs() < 1e-9, "first lateral {f1} Hz");
    // Bending and twisting do not involve the blanket's in-plane stiffness.
    let o = nutate(&["modes", "--json"]);
    let d: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["bending"], d["bending"]);
    assert_eq!(v["twisting"], d["twisting"]);
    let gt = v["array"]["blanket_shear_stiffness"].as_f64().unwrap();
    let gt0 = d["array"]["blanket_shear_stiffness"].as_f64().unwrap();
    assert!(
        gt > gt0,
        "a higher lateral frequency needs a stiffer blanket: {gt} vs {gt0}"
    );
}

#[test]
fn unreachable_lateral_frequency_is_a_named_error() {
    let o = nutate(&["modes", "--lateral-hz", "0.1"]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--lateral-hz 0.1") && err.contains("unreachable"),
        "{err}"
    );
}

/// Issue 17: `nutate modal export` writes the configured wing; `nutate modal check` reads it
/// back (both forms), reports the sum rules, and the data re-read by the library equal the
/// wing of `nutate-modes` bit for bit; `--set` reaches the exported wing; a tampered file
/// is refused naming the rule.
#[test]
fn modal_export_check_and_reread_the_configured_wing() {
    let dir = tempfile::tempdir().unwrap();
    let a = nutate::config::NutateConfig::default().array;
    let wing = nutate::modes::Wing::new(&a, [a.bending_modes, a.twisting_modes, a.lateral_modes])
        .unwrap()
        .modal_data();
    for format in ["json", "csv"] {
        let path = dir.path().join(format!("wing.{format}"));
        let p = path.to_str().unwrap();
        let o = nutate(&["modal", "export", "--out", p, "--format", format, "-q"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let back = nutate::modal::load(&path, "wing").unwrap();
        assert_eq!(back, wing, "{format}");
        let o = nutate(&["modal", "check", p, "--json"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["schema"], "nutate/modal-check/1");
        assert_eq!(v["format"], format);
        assert_eq!(
            v["appendage"]["modes"].as_array().unwrap().len(),
            wing.modes.len()
        );
        let fy = v["sum_rules"]["translation_fraction"][1].as_f64().unwrap();
        assert!(fy > 0.5 && fy < 1.0, "{v}");
        // The human table names the fractions.
        let o = nutate(&["modal", "check", p]);
        assert!(String::from_utf8_lossy(&o.stdout).contains("effective-mass fractions"));
    }
    // Explicit mode counts: the default flexible satellite's (1, 1, 1).
    let small = dir.path().join("small.json");
    let o = nutate(&[
        "modal",
        "export",
        "--out",
        small.to_str().unwrap(),
        "--modes",
        "1,1,1",
        "-q",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let want = nutate::modes::Wing::new(&a, [1, 1, 1])
        .unwrap()
        .modal_data();
    assert_eq!(nutate::modal::load(&small, "small").unwrap(), want);
    // A configuration override changes the exported wing.
    let heavy = dir.path().join("heavy.json");
    let o = nutate(&[
        "modal",
        "export",
        "--out",
        heavy.to_str().unwrap(),
        "-q",
        "--set",
        &format!("array.tip_mass={}", 2.0 * a.tip_mass),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let h = nutate::modal::load(&heavy, "heavy").unwrap();
    assert!((h.mass - wing.mass - a.tip_mass).abs() < 1e-12 * h.mass);
    // Doubling every momentum coefficient P_i of the first bending mode breaks the sum rule.
    let text = std::fs::read_to_string(dir.path().join("wing.csv")).unwrap();
    let bad: String = text
        .lines()
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            if f.len() == 9 && f[0] == wing.modes[0].name {
                let mut g: Vec<String> = f.iter().map(|s| s.to_string()).collect();
                for c in 3..6 {
                    g[c] = (2.0 * f[c].parse::<f64>().unwrap()).to_string();
                }
                g.join(",")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let tampered = dir.path().join("tampered.csv");
    std::fs::write(&tampered, bad).unwrap();
    let o = nutate(&["modal", "check", tampered.to_str().unwrap()]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        e.contains("appendage tampered") && e.contains("P_i P_i^T"),
        "{e}"
    );
}
