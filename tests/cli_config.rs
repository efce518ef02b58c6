//! Integration tests of `nutate config default [--json]`, `nutate config check --config FILE`
//! and of `--set` errors: broken files and overrides must name the field and the value.

use common::{nutate, stderr, stdout};
use nutate::config::NutateConfig;
use serde_json::Value;
use std::path::Path;

use crate::common;

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

#[test]
fn default_prints_the_embedded_configuration_as_toml_and_json() {
    let o = nutate(&["config", "default"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let from_toml = NutateConfig::from_text(&stdout(&o), true, "stdout").unwrap();
    assert_eq!(from_toml, NutateConfig::default());

    let o = nutate(&["config", "default", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    for section in ["array", "satellite", "od"] {
        assert!(v[section].is_object(), "no {section} section in {v}");
    }
    // serde_json's `float_roundtrip` feature is on, so JSON round-trips to the last bit too.
    let from_json = NutateConfig::from_text(&stdout(&o), false, "stdout").unwrap();
    assert_eq!(from_json, NutateConfig::default());
}

#[test]
fn check_accepts_the_default_written_to_a_file_in_both_formats() {
    let dir = tempfile::tempdir().unwrap();
    let toml = write(
        dir.path(),
        "c.toml",
        &stdout(&nutate(&["config", "default"])),
    );
    let json = write(
        dir.path(),
        "c.json",
        &stdout(&nutate(&["config", "default", "--json"])),
    );
    for file in [&toml, &json] {
        let o = nutate(&["config", "check", "--config", file]);
        assert!(o.status.success(), "{file}: {}", stderr(&o));
        assert!(stdout(&o).contains("valid"));
        let o = nutate(&["config", "check", "--config", file, "--json"]);
        assert!(o.status.success());
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["valid"], true);
        assert_eq!(v["problems"], serde_json::json!([]));
    }
}

#[test]
fn broken_files_are_refused_naming_what_is_wrong() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("unknown.toml", "[bogus_section]\nx = 1\n", "bogus_section"),
        ("syntax.toml", "array = = 3\n", "syntax.toml"),
        (
            "unknown.json",
            "{\"od\": {\"no_such_field\": 1}}",
            "no_such_field",
        ),
        ("syntax.json", "{\"array\": ", "syntax.json"),
        ("config.yaml", "array: {}\n", ".toml or .json"),
    ];
    for (name, body, needle) in cases {
        let file = write(dir.path(), name, body);
        let o = nutate(&["config", "check", "--config", &file]);
        assert!(!o.status.success(), "{name} accepted");
        let err = stderr(&o);
        assert!(
            err.starts_with("error:") && err.contains(needle),
            "{name}: {needle} not in {err}"
        );
    }
    let o = nutate(&["config", "check", "--config", "/no/such/file.toml"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("/no/such/file.toml"));
}

/// The first numeric leaf of the default configuration, as a dotted key and its value.
fn first_number(v: &Value, prefix: &str) -> Option<(String, f64)> {
    match v {
        Value::Object(map) => map.iter().find_map(|(k, v)| {
            let key = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            first_number(v, &key)
        }),
        Value::Number(n) => n.as_f64().map(|x| (prefix.to_string(), x)),
        _ => None,
    }
}

#[test]
fn set_errors_name_the_key_or_the_expression() {
    let cases: [(&str, &str); 4] = [
        ("array.no_such_key=3", "no_such_key"),
        ("no_such_section.x=1", "no_such_section"),
        ("justtext", "dotted.key=value"),
        ("=3", "empty key"),
    ];
    for (expr, needle) in cases {
        let o = nutate(&["config", "check", "--set", expr]);
        assert!(!o.status.success(), "--set {expr} accepted");
        let err = stderr(&o);
        assert!(
            err.contains(expr) && err.contains(needle),
            "--set {expr}: {err}"
        );
    }
    // A value of the wrong type for an existing field is named too.
    let default: Value =
        serde_json::from_slice(&nutate(&["config", "default", "--json"]).stdout).unwrap();
    if let Some((key, _)) = first_number(&default, "") {
        let o = nutate(&[
            "config",
            "check",
            "--set",
            &format!("{key}=\"not a number\""),
        ]);
        assert!(!o.status.success(), "{key} took a string");
        assert!(stderr(&o).contains("not a number"), "{}", stderr(&o));
    }
    // A valid override (the default value itself) is accepted.
    if let Some((key, value)) = first_number(&default, "") {
        let o = nutate(&[
            "config",
            "check",
            "--json",
            "--set",
            &format!("{key}={value}"),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
}

#[test]
fn physical_problems_name_the_field_and_the_value() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(
        dir.path(),
        "bad.toml",
        "[array]\nlength = -1.0\n[satellite.damper]\ndamping_coefficient = -0.5\n",
    );
    let o = nutate(&["config", "check", "--config", &file, "--json"]);
    assert!(!o.status.success());
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["valid"], false);
    let problems: Vec<&str> = v["problems"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p.as_str().unwrap())
        .collect();
    assert!(
        problems.iter().any(|p| p.contains("length = -1")),
        "{problems:?}"
    );
    assert!(
        problems
            .iter()
            .any(|p| p.contains("damping_coefficient = -5e-1")),
        "{problems:?}"
    );
    // The human form lists the same problems, one a line.
    let o = nutate(&["config", "check", "--config", &file]);
    assert!(!o.status.success());
    assert_eq!(stdout(&o).lines().count(), problems.len());
    // A wrong type in a file names the key and the value.
    let file = write(dir.path(), "type.toml", "[array]\nlength = \"long\"\n");
    let o = nutate(&["config", "check", "--config", &file]);
    assert!(!o.status.success());
    let err = stderr(&o);
    // `array.length` takes a quantity with a unit, so the string is read as one.
    assert!(
        err.contains("array.length") && err.contains("'long'"),
        "{err}"
    );
    // Overrides are validated the same way.
    let o = nutate(&["config", "check", "--set", "satellite.spin_rate=0"]);
    assert!(!o.status.success());
    assert!(
        stdout(&o).contains("satellite.spin_rate = 0e0"),
        "{}",
        stdout(&o)
    );
}
