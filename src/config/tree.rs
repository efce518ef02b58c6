//! The strict reading of a configuration tree, before and after serde sees it:
//! non-finite numbers refused (one rule for TOML, JSON and `--set`), values with units
//! converted to SI, a number or flag of the wrong type named by its key, and after parsing
//! no table read from a sequence and no fixed-length list truncated.

use super::ConfigError;
use serde_json::Value;

/// `key.part` or `part` at the top.
fn join(path: &str, part: &str) -> String {
    if path.is_empty() {
        part.to_string()
    } else {
        format!("{path}.{part}")
    }
}

/// Runs `f` with `path` extended by `.key` (`key` at the top), then restores it: a walk of a
/// tree builds its keys in one buffer instead of a string per node.
fn under_key<R>(path: &mut String, key: &str, f: impl FnOnce(&mut String) -> R) -> R {
    let len = path.len();
    if len > 0 {
        path.push('.');
    }
    path.push_str(key);
    let r = f(path);
    path.truncate(len);
    r
}

/// [`under_key`] for the list entry `[i]`.
fn under_index<R>(path: &mut String, i: usize, f: impl FnOnce(&mut String) -> R) -> R {
    use core::fmt::Write;
    let len = path.len();
    // Writing to a String cannot fail.
    let _ = write!(path, "[{i}]");
    let r = f(path);
    path.truncate(len);
    r
}

/// A [`ConfigError::Value`].
pub(crate) fn value_error(origin: &str, key: &str, reason: impl Into<String>) -> ConfigError {
    ConfigError::Value {
        origin: origin.to_string(),
        key: key.to_string(),
        reason: reason.into(),
    }
}

/// A TOML text as a JSON tree; a NaN or an infinity anywhere is refused with its key.
///
/// # Errors
/// [`ConfigError::Parse`] for a syntax error, [`ConfigError::Value`] for a non-finite number.
pub(crate) fn toml_tree(text: &str, origin: &str) -> Result<Value, ConfigError> {
    let table: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| ConfigError::Parse {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
    fn walk(v: &toml::Value, path: &str, origin: &str) -> Result<(), ConfigError> {
        match v {
            toml::Value::Float(x) if !x.is_finite() => Err(value_error(
                origin,
                path,
                format!("{x} is not a configuration value: numbers must be finite"),
            )),
            toml::Value::Array(items) => items
                .iter()
                .enumerate()
                .try_for_each(|(i, x)| walk(x, &format!("{path}[{i}]"), origin)),
            toml::Value::Table(t) => t
                .iter()
                .try_for_each(|(k, x)| walk(x, &join(path, k), origin)),
            _ => Ok(()),
        }
    }
    for (k, v) in &table {
        walk(v, k, origin)?;
    }
    serde_json::to_value(&table).map_err(|e| ConfigError::Parse {
        origin: origin.to_string(),
        message: e.to_string(),
    })
}

/// Replaces every string written for a dimensional key (`"0.015 lbf*s/ft"`) by its SI
/// number; a string where a number is expected and the key has no unit is left for the
/// type check to refuse.
///
/// # Errors
/// [`ConfigError::Value`] naming the key for an unreadable quantity or a wrong dimension.
pub(crate) fn convert_units(
    tree: &mut Value,
    path: &mut String,
    origin: &str,
) -> Result<(), ConfigError> {
    match tree {
        Value::Object(map) => {
            for (k, v) in map.iter_mut() {
                under_key(path, k, |p| convert_units(v, p, origin))?;
            }
        }
        Value::Array(items) => {
            for (i, v) in items.iter_mut().enumerate() {
                under_index(path, i, |p| convert_units(v, p, origin))?;
            }
        }
        Value::String(text) => {
            if let Some(unit) = super::units::unit_of(path) {
                let si = nutate_units::quantity::to_si(text, unit).map_err(|e| {
                    value_error(origin, path, format!("{e} (SI unit of the key: {unit})"))
                })?;
                let n = serde_json::Number::from_f64(si)
                    .ok_or_else(|| value_error(origin, path, "numbers must be finite"))?;
                *tree = Value::Number(n);
            }
        }
        _ => {}
    }
    Ok(())
}

/// Lists of the default configuration whose length is free (every other non-empty list of
/// the default is a fixed-length vector or matrix).
const VARIABLE_LISTS: &[&str] = &["satellite.spin_rates"];

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "a list",
        Value::Object(_) => "a table",
    }
}

/// Where the default has a number, a flag or a table, the input must have the same (or
/// null for an optional value); the key is named, where serde's message would not name it.
///
/// # Errors
/// [`ConfigError::Value`] for the first mismatch.
pub(crate) fn check_types(
    input: &Value,
    default: &Value,
    path: &mut String,
    origin: &str,
) -> Result<(), ConfigError> {
    let wrong = |expected: &str| {
        let hint = match (input, super::units::unit_of(path)) {
            (Value::String(_), Some(u)) => format!(" (or a quantity with a unit, SI unit {u})"),
            (Value::String(_), None) => " (this key takes a bare number)".to_string(),
            _ => String::new(),
        };
        Err(value_error(
            origin,
            path,
            format!("expected {expected}{hint}, found {} {input}", kind(input)),
        ))
    };
    match (default, input) {
        (_, Value::Null) | (Value::Null, _) => Ok(()),
        (Value::Number(_), Value::Number(_)) | (Value::Bool(_), Value::Bool(_)) => Ok(()),
        (Value::Number(_), _) => wrong("a number"),
        (Value::Bool(_), _) => wrong("a boolean (true or false)"),
        (Value::Object(d), Value::Object(i)) => {
            for (k, v) in i {
                if let Some(dv) = d.get(k) {
                    under_key(path, k, |p| check_types(v, dv, p, origin))?;
                }
            }
            Ok(())
        }
        (Value::Object(_), Value::Array(_)) => Err(value_error(
            origin,
            path,
            "is a table of named keys and cannot be given as a list",
        )),
        (Value::Array(d), Value::Array(i)) => {
            let variable = VARIABLE_LISTS.iter().any(|k| path.starts_with(k));
            if !d.is_empty() && !variable && d.len() != i.len() {
                return Err(value_error(
                    origin,
                    path,
                    format!("must have exactly {} entries, found {}", d.len(), i.len()),
                ));
            }
            if let Some(dv) = d.first() {
                for (n, v) in i.iter().enumerate() {
                    under_index(path, n, |p| check_types(v, dv, p, origin))?;
                }
            }
            Ok(())
        }
        _ => Ok(()),
    }
}

/// After parsing: the input tree against the parsed configuration serialised again. A
/// list read into a table, or a list whose length differs from what was kept, means serde
/// read positionally or dropped entries.
///
/// # Errors
/// [`ConfigError::Value`] for the first such key.
pub(crate) fn check_shape(
    input: &Value,
    parsed: &Value,
    path: &mut String,
    origin: &str,
) -> Result<(), ConfigError> {
    match (input, parsed) {
        (Value::Array(_), Value::Object(_)) => Err(value_error(
            origin,
            path,
            "is a table of named keys and cannot be given as a list",
        )),
        (Value::Array(i), Value::Array(p)) => {
            if i.len() != p.len() {
                return Err(value_error(
                    origin,
                    path,
                    format!("must have exactly {} entries, found {}", p.len(), i.len()),
                ));
            }
            for (n, (a, b)) in i.iter().zip(p).enumerate() {
                under_index(path, n, |q| check_shape(a, b, q, origin))?;
            }
            Ok(())
        }
        (Value::Object(i), Value::Object(p)) => {
            for (k, v) in i {
                if let Some(pv) = p.get(k) {
                    under_key(path, k, |q| check_shape(v, pv, q, origin))?;
                }
            }
            Ok(())
        }
        _ => Ok(()),
    }
}
