//! Issue 15's fuzz target: the default configuration is mutated (numbers to NaN, ±inf, 0,
//! negative, 1e±300; types swapped; lists resized; tables given as lists; keys dropped or
//! added; `--set` overrides with the same values) and run through what every command runs:
//! the strict loading, the one validation of `nutate config check`, then the computation
//! entry points of `config check`, `modes`, `eigen`, `boundary cd --ratio 0.5` and
//! `od simulate`. For every case: no panic, and either an error that names a configuration
//! key or a result whose numbers are all finite. A configuration that the validation accepts
//! must never be refused later for a parameter reason.
//!
//! 2 000 cases run in `cargo test` (set `PROPTEST_CASES` for more).

use nutate::config::{ConfigError, NutateConfig, spacecraft_problems};
use nutate::modes::array_frequencies;
use nutate::orbit::OrbitError;
use nutate::orbit::simulate::Scenario;
use nutate::stability::boundary::{BoundaryOptions, cd_band};
use nutate::stability::{AnalysisOptions, analyze};
use proptest::prelude::*;
use toml::Value;

/// One step of a path into the tree.
#[derive(Debug, Clone)]
enum Step {
    Key(String),
    Index(usize),
}

/// Every node of `v` below the root, as paths.
fn paths(v: &Value, prefix: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
    match v {
        Value::Table(t) => {
            for (k, x) in t {
                prefix.push(Step::Key(k.clone()));
                out.push(prefix.clone());
                paths(x, prefix, out);
                prefix.pop();
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                prefix.push(Step::Index(i));
                out.push(prefix.clone());
                paths(x, prefix, out);
                prefix.pop();
            }
        }
        _ => {}
    }
}

fn node_mut<'a>(mut v: &'a mut Value, path: &[Step]) -> Option<&'a mut Value> {
    for s in path {
        v = match (s, v) {
            (Step::Key(k), Value::Table(t)) => t.get_mut(k)?,
            (Step::Index(i), Value::Array(a)) => a.get_mut(*i)?,
            _ => return None,
        };
    }
    Some(v)
}

/// The dotted `--set` key of a path (indices as numbers).
fn dotted(path: &[Step]) -> String {
    path.iter()
        .map(|s| match s {
            Step::Key(k) => k.clone(),
            Step::Index(i) => i.to_string(),
        })
        .collect::<Vec<_>>()
        .join(".")
}

/// The key names along a path: what an error about this mutation may name.
fn names(path: &[Step]) -> Vec<String> {
    path.iter()
        .filter_map(|s| match s {
            Step::Key(k) => Some(k.clone()),
            Step::Index(_) => None,
        })
        .collect()
}

const EXTREMES: [f64; 12] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    -1.0,
    1e300,
    -1e300,
    1e-300,
    1e100,
    -1e-3,
    5e-324,
];
const INTEGERS: [i64; 6] = [0, -1, 21, 1000, 1_000_000, i64::MAX];
const SET_VALUES: [&str; 14] = [
    "nan",
    "-inf",
    "inf",
    "-1e300",
    "1e300",
    "0",
    "-1",
    "1e-300",
    "[1,2,3]",
    "{}",
    "true",
    "\"x\"",
    "0.015 lbf*s/ft",
    "3 kg",
];

/// Applies mutation `(pick, op, value)` to the tree; returns the key names it touched.
fn mutate(root: &mut Value, pick: usize, op: u8, value: usize) -> Vec<String> {
    let mut all = Vec::new();
    paths(root, &mut Vec::new(), &mut all);
    let path = all[pick % all.len()].clone();
    let mut touched = names(&path);
    let (parent_path, last) = path.split_at(path.len() - 1);
    match op % 8 {
        0 | 1 => {
            let node = node_mut(root, &path).unwrap();
            *node = match node {
                Value::Integer(_) if op % 8 == 1 => {
                    Value::Integer(INTEGERS[value % INTEGERS.len()])
                }
                Value::Float(x) if op % 8 == 1 => {
                    // A factor of 10^-6 … 10^6, or the negative.
                    let k = (value % 13) as i32 - 6;
                    Value::Float(if value.is_multiple_of(2) {
                        -*x
                    } else {
                        *x * 10f64.powi(k)
                    })
                }
                _ => Value::Float(EXTREMES[value % EXTREMES.len()]),
            };
        }
        2 => {
            let swaps = [
                Value::String("abc".into()),
                Value::Boolean(true),
                Value::Integer(7),
                Value::Array(vec![]),
                Value::Array(vec![Value::Float(1.0), Value::Float(2.0)]),
                Value::Table(toml::Table::new()),
                Value::String("1e300 kg".into()),
            ];
            *node_mut(root, &path).unwrap() = swaps[value % swaps.len()].clone();
        }
        3 => {
            // Resize a list, or give a table as the list of its values.
            let node = node_mut(root, &path).unwrap();
            match node {
                Value::Array(a) if value.is_multiple_of(2) && !a.is_empty() => {
                    a.pop();
                }
                Value::Array(a) => {
                    let extra = a.first().cloned().unwrap_or(Value::Float(0.5));
                    a.push(extra);
                }
                Value::Table(t) => {
                    let items: Vec<Value> = t.values().cloned().collect();
                    *node = Value::Array(items);
                }
                _ => *node = Value::Array(vec![node.clone(), node.clone()]),
            }
        }
        4 => {
            // Drop the key (or the list entry).
            match (node_mut(root, parent_path).unwrap(), &last[0]) {
                (Value::Table(t), Step::Key(k)) => {
                    t.remove(k);
                }
                (Value::Array(a), Step::Index(i)) => {
                    a.remove(*i);
                }
                _ => {}
            }
        }
        5 => {
            // Add an unknown key beside it.
            if let Value::Table(t) = node_mut(root, parent_path).unwrap() {
                t.insert("extra_key".into(), Value::Float(1.0));
                touched.push("extra_key".into());
            }
        }
        _ => {
            let node = node_mut(root, &path).unwrap();
            *node = Value::Float(EXTREMES[value % EXTREMES.len()]);
        }
    }
    touched
}

/// The error text with its whole source chain.
fn chain(e: &dyn std::error::Error) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        text.push_str(": ");
        text.push_str(&s.to_string());
        source = s.source();
    }
    text
}

fn all_finite(xs: impl IntoIterator<Item = f64>) -> bool {
    xs.into_iter().all(f64::is_finite)
}

/// What every command does after loading: the validation, then the computations. Panics
/// (the test fails) on a non-finite result or on a refusal after an accepted validation.
fn run_commands(cfg: &NutateConfig) -> Result<(), String> {
    if let Err(e) = cfg.validate() {
        let ConfigError::Invalid { problems } = &e else {
            panic!("validate gives only Invalid: {e}");
        };
        // Every problem names a dotted key of a section.
        for p in problems {
            assert!(
                ["array.", "satellite.", "od.", "montecarlo."]
                    .iter()
                    .any(|s| p.contains(s)),
                "problem without a key: {p}"
            );
        }
        return Err(e.to_string());
    }
    // `nutate modes`
    let f = array_frequencies(&cfg.array).unwrap_or_else(|e| panic!("modes after check: {e}"));
    assert!(all_finite(
        f.bending
            .iter()
            .chain(&f.twisting)
            .chain(&f.lateral)
            .copied()
    ));
    assert!(
        f.bending.iter().all(|x| *x > 0.0),
        "a 0 Hz frequency: {f:?}"
    );
    // `nutate eigen`
    let desc = cfg.spacecraft();
    let rep = analyze(&desc, &AnalysisOptions::default())
        .unwrap_or_else(|e| panic!("eigen after check: {}", chain(&e)));
    assert!(all_finite(rep.modes.iter().flat_map(|m| [m.re, m.im])));
    // `nutate boundary cd --ratio 0.5`: the changed description is validated again.
    let mut changed = desc.clone();
    changed.satellite.rotor.inertia_ratio = Some(0.5);
    if spacecraft_problems(&changed).is_empty() {
        match cd_band(&changed, &BoundaryOptions::default()) {
            Ok(band) => {
                let limits = [band.lower, band.upper].into_iter().flatten();
                assert!(all_finite(limits.chain([band.best.0, band.best.1])));
            }
            Err(e) => panic!("boundary cd after check: {}", chain(&e)),
        }
    }
    // `nutate od simulate`
    let sc = Scenario::new(&cfg.od).unwrap_or_else(|e| panic!("od after check: {e}"));
    match sc.simulate(cfg.od.measurements.seed) {
        Ok(sim) => assert!(all_finite(sim.observations.iter().map(|o| o.range))),
        // Nothing in view is a result of the geometry, not a parameter refusal.
        Err(OrbitError::NoMeasurements { .. }) => {}
        Err(e) => panic!("od simulate after check: {}", chain(&e)),
    }
    Ok(())
}

/// An error of loading must name one of the keys the mutations touched.
fn assert_names_a_key(e: &ConfigError, touched: &[String]) {
    let text = chain(e);
    assert!(
        touched.iter().any(|k| text.contains(k.as_str())),
        "the error names none of {touched:?}: {text}"
    );
}

fn default_tree() -> Value {
    Value::try_from(NutateConfig::default()).expect("the default serialises to TOML")
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(2000),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    /// Mutated files (TOML, where NaN and infinities can be written).
    #[test]
    fn mutated_files_never_panic_and_name_the_key(
        mutations in prop::collection::vec((any::<usize>(), any::<u8>(), any::<usize>()), 1..4)
    ) {
        let mut tree = default_tree();
        let mut touched = Vec::new();
        for (pick, op, value) in mutations {
            touched.extend(mutate(&mut tree, pick, op, value));
        }
        let Ok(text) = toml::to_string(&tree) else {
            // A tree TOML cannot write (e.g. a value after a table): not a configuration.
            return Ok(());
        };
        match NutateConfig::from_text(&text, true, "fuzz.toml") {
            Err(e) => assert_names_a_key(&e, &touched),
            Ok(cfg) => {
                let _ = run_commands(&cfg);
            }
        }
    }

    /// `--set key=value` overrides with the same kinds of values.
    #[test]
    fn mutated_overrides_never_panic_and_name_the_key(
        pick in any::<usize>(),
        value in 0..SET_VALUES.len(),
    ) {
        let tree = default_tree();
        let mut all = Vec::new();
        paths(&tree, &mut Vec::new(), &mut all);
        let path = &all[pick % all.len()];
        let expr = format!("{}={}", dotted(path), SET_VALUES[value]);
        match NutateConfig::load(None, std::slice::from_ref(&expr)) {
            Err(e) => {
                let text = chain(&e);
                assert!(text.contains(&dotted(path)) || text.contains(&expr), "{text}");
            }
            Ok(cfg) => {
                let _ = run_commands(&cfg);
            }
        }
    }
}
