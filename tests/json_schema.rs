//! Issue 15: every command's `--json` output matches the JSON Schema shipped for it in
//! `docs/schema/<command>.json`, and carries `"schema": "nutate/<command>/<version>"`.
//!
//! The schemas use the subset of JSON Schema (draft 2020-12) checked here: `type` (one name
//! or a list), `properties`, `required`, `items`, `const`, `enum`, `minItems`/`maxItems`.
//! Extra fields in the output are allowed (adding a field does not change the version;
//! removing or retyping one does, and fails here until the schema is updated).

use crate::common;

use common::{json, nutate, stderr};
use serde_json::Value;
use std::path::Path;

fn schema(name: &str) -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("docs/schema")
        .join(format!("{name}.json"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn type_matches(name: &str, v: &Value) -> bool {
    match name {
        "null" => v.is_null(),
        "boolean" => v.is_boolean(),
        "object" => v.is_object(),
        "array" => v.is_array(),
        "string" => v.is_string(),
        "number" => v.is_number(),
        "integer" => v.is_u64() || v.is_i64(),
        other => panic!("unsupported type {other}"),
    }
}

/// Every violation of `schema` by `v`, with its JSON path.
fn violations(schema: &Value, v: &Value, path: &str, out: &mut Vec<String>) {
    if let Some(t) = schema.get("type") {
        let names: Vec<&str> = match t {
            Value::String(s) => vec![s.as_str()],
            Value::Array(a) => a.iter().filter_map(Value::as_str).collect(),
            _ => panic!("{path}: bad type in schema"),
        };
        if !names.iter().any(|n| type_matches(n, v)) {
            out.push(format!("{path}: {v} is not {names:?}"));
            return;
        }
    }
    if let Some(c) = schema.get("const")
        && c != v
    {
        out.push(format!("{path}: {v} is not {c}"));
    }
    if let Some(Value::Array(options)) = schema.get("enum")
        && !options.contains(v)
    {
        out.push(format!("{path}: {v} is not one of {options:?}"));
    }
    if let Value::Object(map) = v {
        if let Some(Value::Array(req)) = schema.get("required") {
            for k in req.iter().filter_map(Value::as_str) {
                if !map.contains_key(k) {
                    out.push(format!("{path}: missing {k}"));
                }
            }
        }
        if let Some(Value::Object(props)) = schema.get("properties") {
            for (k, s) in props {
                if let Some(x) = map.get(k) {
                    violations(s, x, &format!("{path}.{k}"), out);
                }
            }
        }
    }
    if let Value::Array(items) = v {
        let len = items.len() as u64;
        if let Some(min) = schema.get("minItems").and_then(Value::as_u64)
            && len < min
        {
            out.push(format!("{path}: {len} items < {min}"));
        }
        if let Some(max) = schema.get("maxItems").and_then(Value::as_u64)
            && len > max
        {
            out.push(format!("{path}: {len} items > {max}"));
        }
        if let Some(s) = schema.get("items") {
            for (i, x) in items.iter().enumerate() {
                violations(s, x, &format!("{path}[{i}]"), out);
            }
        }
    }
}

fn check(name: &str, args: &[&str]) {
    let o = nutate(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    let v = json(&o);
    let s = schema(name);
    assert_eq!(
        s["properties"]["schema"]["const"],
        Value::String(format!("nutate/{name}/1")),
        "docs/schema/{name}.json names its command"
    );
    let mut out = Vec::new();
    violations(&s, &v, "$", &mut out);
    assert!(out.is_empty(), "{name}: {out:#?}");
}

#[test]
fn the_validator_catches_missing_retyped_and_wrong_constant_fields() {
    let s: Value = serde_json::json!({
        "type": "object",
        "required": ["schema", "x"],
        "properties": {
            "schema": {"const": "nutate/t/1"},
            "x": {"type": "array", "items": {"type": ["number", "null"]}}
        }
    });
    let mut out = Vec::new();
    violations(
        &s,
        &serde_json::json!({"schema": "nutate/t/1", "x": [1, null]}),
        "$",
        &mut out,
    );
    assert!(out.is_empty(), "{out:?}");
    for bad in [
        serde_json::json!({"schema": "nutate/t/1"}),
        serde_json::json!({"schema": "nutate/t/2", "x": []}),
        serde_json::json!({"schema": "nutate/t/1", "x": ["a"]}),
        serde_json::json!([]),
    ] {
        let mut out = Vec::new();
        violations(&s, &bad, "$", &mut out);
        assert!(!out.is_empty(), "{bad} passed");
    }
}

#[test]
fn stability_outputs_match_their_schemas() {
    check("eigen", &["eigen", "--json"]);
    check(
        "eigen-mode-convergence",
        &[
            "eigen",
            "--mode-convergence",
            "3",
            "--set",
            "satellite.flexible.enabled=true",
            "--json",
        ],
    );
    check(
        "boundary-cd",
        &["boundary", "cd", "--ratio", "0.8", "--json"],
    );
    check("boundary-ratio", &["boundary", "ratio", "--json"]);
    check(
        "sweep",
        &["sweep", "--ratios", "0.4,0.8", "--spins", "7.65", "--json"],
    );
}

/// Every spacecraft example runs with `nutate eigen --config FILE` and its output matches the
/// vehicle schema; the paper preset gives the nutation eigenvalue of the paper model with
/// flexible wings (to 1e-9 of its frequency: same Lagrangian, matrices equal to ~1e-13,
/// eigenvalue condition ≲ 1e4).
#[test]
fn spacecraft_examples_run_and_match_the_vehicle_schema() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/spacecraft");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 3, "{files:?}");
    for f in &files {
        check(
            "eigen-vehicle",
            &["eigen", "--config", f.to_str().unwrap(), "--json"],
        );
    }
    let preset = json(&nutate(&[
        "eigen",
        "--json",
        "--config",
        dir.join("paper.toml").to_str().unwrap(),
    ]));
    let paper = json(&nutate(&[
        "eigen",
        "--json",
        "--set",
        "satellite.flexible.enabled=true",
    ]));
    let (a, b) = (&preset["nutation"], &paper["nutation"]);
    let f = b["frequency"].as_f64().unwrap();
    for k in ["re", "im"] {
        let d = a[k].as_f64().unwrap() - b[k].as_f64().unwrap();
        assert!(d.abs() < 1e-9 * f, "{k}: {a} vs {b}");
    }
    // The wings from the exported modal file (FRUSA → nutate/modal/1 → modal appendage):
    // every eigenvalue equal to the preset's to 1e-9 relative (the JSON round trip is
    // bit-exact, so any difference would be the path's, not the file's).
    let from_file = json(&nutate(&[
        "eigen",
        "--json",
        "--config",
        dir.join("paper_modal.toml").to_str().unwrap(),
    ]));
    let (x, y) = (
        preset["eigenvalues"].as_array().unwrap(),
        from_file["eigenvalues"].as_array().unwrap(),
    );
    assert_eq!(x.len(), y.len());
    for (p, q) in x.iter().zip(y) {
        let (pr, pi) = (p["re"].as_f64().unwrap(), p["im"].as_f64().unwrap());
        let (qr, qi) = (q["re"].as_f64().unwrap(), q["im"].as_f64().unwrap());
        assert!(
            (pr - qr).hypot(pi - qi) <= 1e-9 * pr.hypot(pi).max(1.0),
            "{p} vs {q}"
        );
    }
}

/// `nutate vary boundary` on the damper coefficient finds the two limits of `nutate boundary
/// cd` by an independent route (Brent on the nutation family re-identified at each point,
/// against the tracked family of the c_d band): both to their root tolerances (1e-8 in
/// ln c_d for the band, 1e-10 relative here), checked at 1e-7 relative.
#[test]
fn vary_finds_the_damper_band_and_matches_its_schemas() {
    let r = ["--set", "satellite.rotor.inertia_ratio=0.5"];
    let band = json(&nutate(&[&r[..], &["boundary", "cd", "--json"]].concat()));
    let key = "satellite.damper.damping_coefficient";
    for (limit, range) in [("lower", "1e-5:1e-2"), ("upper", "1:10")] {
        let args = [
            &r[..],
            &["vary", "boundary", "--key", key, "--range", range, "--json"],
        ]
        .concat();
        check("vary-boundary", &args);
        let b = json(&nutate(&args));
        let (x, want) = (
            b["boundary"]["value"].as_f64().unwrap(),
            band[limit].as_f64().unwrap(),
        );
        assert!((x / want - 1.0).abs() < 1e-7, "{limit}: {x} vs {want}");
    }
    check(
        "vary-sweep",
        &[
            "vary",
            "sweep",
            "--key",
            key,
            "--values",
            "1e-5,1e-3",
            "--json",
        ],
    );
    let spinner =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/spacecraft/single_spin_sink.toml");
    let s = spinner.to_str().unwrap();
    let v = json(&nutate(&[
        "--config",
        s,
        "vary",
        "sweep",
        "--key",
        "vehicle.bus.inertia.2.2",
        "--values",
        "70,140",
        "--json",
    ]));
    let pts = v["points"].as_array().unwrap();
    assert!(
        pts[0]["re"].as_f64().unwrap() > 0.0 && pts[1]["re"].as_f64().unwrap() < 0.0,
        "{v}"
    );
}

/// `boundary cd`, `sweep` and `simulate` on a `[vehicle]` print their vehicle schemas.
#[test]
fn vehicle_command_outputs_match_their_schemas() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/spacecraft");
    let spinner = dir.join("single_spin_sink.toml");
    let s = spinner.to_str().unwrap();
    check(
        "boundary-cd-vehicle",
        &["boundary", "cd", "--config", s, "--json"],
    );
    check(
        "sweep-vehicle",
        &[
            "sweep", "--config", s, "--cds", "5,20", "--spins", "3", "--json",
        ],
    );
    check(
        "simulate-vehicle",
        &[
            "simulate",
            "--config",
            s,
            "--duration",
            "40",
            "-q",
            "--json",
        ],
    );
}

#[test]
fn other_outputs_match_their_schemas() {
    check("modes", &["modes", "--json"]);
    check(
        "modes-sweep",
        &["modes", "--sweep-tension", "--points", "3", "--json"],
    );
    check("config-check", &["config", "check", "--json"]);
    check("config", &["config", "default", "--json"]);
    check("linearize", &["linearize", "--json"]);
    check(
        "simulate",
        &["simulate", "--segments", "2", "--duration", "20", "--json"],
    );
    check(
        "od-observability",
        &[
            "od",
            "observability",
            "--set",
            "od.measurements.duration=7200",
            "--json",
        ],
    );
}

/// `nutate modal check --json` matches its schema, and the modal file `nutate modal export`
/// writes matches `docs/schema/modal.json`.
#[test]
fn modal_file_and_check_output_match_their_schemas() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("wing.json");
    let p = path.to_str().unwrap();
    let o = nutate(&["modal", "export", "--out", p, "-q"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let file: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let s = schema("modal");
    assert_eq!(s["properties"]["schema"]["const"], "nutate/modal/1");
    let mut out = Vec::new();
    violations(&s, &file, "$", &mut out);
    assert!(out.is_empty(), "modal: {out:#?}");
    check("modal-check", &["modal", "check", p, "--json"]);
}

/// Neutral modes have `decay_time: null` (not a huge number of either sign).
#[test]
fn neutral_modes_have_a_null_decay_time() {
    // Without damper and fuel the rigid satellite is undamped: every mode is neutral.
    let o = nutate(&[
        "eigen",
        "--set",
        "satellite.damper.mode=\"absent\"",
        "--set",
        "satellite.fuel.mode=\"absent\"",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    let modes = v["modes"].as_array().unwrap();
    let neutral = &v["verdict"]["neutral_modes"];
    for i in neutral.as_array().unwrap() {
        let m = &modes[i.as_u64().unwrap() as usize];
        assert!(m["decay_time"].is_null(), "{m}");
    }
    for m in modes {
        if let Some(t) = m["decay_time"].as_f64() {
            assert!(t.abs() < 1e12, "{m}");
        }
    }
}
