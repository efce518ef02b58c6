//! The program configuration: one section per crate, loaded from TOML or JSON, with dotted
//! `key=value` overrides applied after loading.
//!
//! Loading is strict, in the same steps for a file and for every `--set` override:
//!
//! 1. only a regular file is read (a FIFO or a directory is refused, never waited on);
//! 2. the text becomes a tree; **numbers must be finite**: TOML's `nan`/`inf` and `--set
//!    key=nan` are refused naming the key (JSON has no such literal);
//! 3. a dimensional value may be a string with its unit, `"0.015 lbf*s/ft"`, converted to SI
//!    by `nutate-units` ([`units::KEY_UNITS`] lists each key's SI unit); **a bare number is SI**;
//! 4. numbers, flags and tables must have their type, named by key; fixed-length lists must
//!    have exactly their length;
//! 5. the tree is parsed into [`NutateConfig`] (missing keys take their defaults, unknown
//!    keys are refused) and compared with the parsed result: a table given as a list, or a
//!    list that would be truncated, is refused.
//!
//! Overrides apply to the complete configuration (so a key must exist), one at a time, each
//! blamed by its expression. Physical validity is [`NutateConfig::validate`], the one check
//! that `nutate config check` and every command run before computing.

pub mod tree;
pub mod units;

use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// The whole configuration of the `nutate` command: the spacecraft (its wing `[array]` and
/// the rest `[satellite]`, together a [`nutate_spacecraft::Spacecraft`]) and the
/// orbit-determination scenario.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NutateConfig {
    /// The solar-array wing (see `nutate_modes`): both wings of the satellite are this one,
    /// rigid or flexible, and `nutate modes` computes its frequencies.
    pub array: nutate_modes::ArrayConfig,
    /// The dual-spin satellite without its wing (see `nutate_spacecraft`).
    pub satellite: nutate_spacecraft::SatelliteConfig,
    /// The range-only orbit-determination scenario (see `nutate_orbit`).
    pub od: nutate_orbit::OdConfig,
    /// The uncertain parameters and settings of `nutate montecarlo` (see `nutate_montecarlo`).
    pub montecarlo: nutate_montecarlo::MonteCarloConfig,
    /// A spacecraft of any topology (see `nutate_spacecraft::vehicle` and
    /// `docs/spacecraft.md`); when given, `nutate eigen`, `linearize`, `boundary cd`, `sweep`,
    /// `simulate` and `vary` analyse it instead of the paper's satellite of `[satellite]` and
    /// `[array]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vehicle: Option<nutate_spacecraft::Vehicle>,
}

/// Keys of earlier configurations that are gone, with what replaces them (reported when a
/// configuration still uses one).
const REPLACED_KEYS: &[(&str, &str)] = &[
    (
        "arrays",
        "satellite.arrays was removed: the wing is configured once, in [array] (tip piece \
         array.tip_mass, array.tip_roll_inertia, array.tip_pitch_inertia); \
         satellite.array_mount.mounted switches the wings on and off",
    ),
    (
        "custom",
        "satellite.flexible.custom was removed: the flexible wing is the [array] section",
    ),
    (
        "hinge_height",
        "satellite.damper.hinge_height was replaced by satellite.damper.hinge_position = [0, 0, h] (m)",
    ),
    (
        "stiffness",
        "satellite.damper.stiffness was replaced by satellite.damper.spring = \"tuned\" or \
         { stiffness = k } (N m/rad)",
    ),
    (
        "centre_height",
        "satellite.fuel.centre_height was replaced by satellite.fuel.tank_position = [0, 0, h] (m)",
    ),
];

/// The replacement hint for a parser message that names a removed key, if any.
fn replaced_key_hint(message: &str) -> Option<&'static str> {
    REPLACED_KEYS
        .iter()
        .find(|(key, _)| message.contains(&format!("unknown field `{key}`")))
        .map(|(_, hint)| *hint)
}

/// The hint for serde's "unknown field `x`, expected one of …" message: where the key is
/// (its dotted path in `input`) and the nearest known key, by edit distance, if one is close
/// enough to be a typing slip (at most a third of its letters, and at least 2, differ).
fn unknown_key_hint(message: &str, input: &Value) -> Option<String> {
    let after = message.split("unknown field `").nth(1)?;
    let key = after.split('`').next()?;
    let expected: Vec<&str> = after
        .split("expected ")
        .nth(1)
        .map(|list| list.split('`').skip(1).step_by(2).collect())
        .unwrap_or_default();
    let path = find_key(input, key, "").unwrap_or_else(|| key.to_string());
    let section = path
        .rsplit_once('.')
        .map(|(s, _)| format!("{s}."))
        .unwrap_or_default();
    let nearest = expected
        .iter()
        .map(|k| (edit_distance(key, k), *k))
        .min()
        .filter(|(d, _)| *d <= (key.chars().count() / 3).max(2))
        .map(|(_, k)| k);
    Some(match nearest {
        Some(k) => format!("{path} is not a configuration key; did you mean {section}{k}?"),
        None => format!("{path} is not a configuration key"),
    })
}

/// The dotted path of the first table entry named `key` in `tree`.
fn find_key(tree: &Value, key: &str, path: &str) -> Option<String> {
    let join = |k: &str| {
        if path.is_empty() {
            k.to_string()
        } else {
            format!("{path}.{k}")
        }
    };
    match tree {
        Value::Object(map) => map.iter().find_map(|(k, v)| {
            if k == key {
                Some(join(k))
            } else {
                find_key(v, key, &join(k))
            }
        }),
        Value::Array(items) => items
            .iter()
            .enumerate()
            .find_map(|(i, v)| find_key(v, key, &format!("{path}[{i}]"))),
        _ => None,
    }
}

/// Levenshtein distance (insertions, deletions, substitutions) between two keys.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != *cb));
            diagonal = above;
        }
    }
    row[b.len()]
}

/// The hints for a parser message: a removed key's replacement, else the unknown key's
/// location and nearest known key.
fn parse_hint(message: &str, input: &Value) -> Option<String> {
    replaced_key_hint(message)
        .map(str::to_string)
        .or_else(|| unknown_key_hint(message, input))
}

/// Errors while loading a configuration.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ConfigError {
    /// A `[vehicle]` appendage's modal file could not be loaded.
    #[error("configuration {path}: loading the vehicle's modal files")]
    Vehicle {
        /// The configuration file.
        path: PathBuf,
        /// What failed.
        #[source]
        source: Box<nutate_spacecraft::SpacecraftError>,
    },
    /// The file could not be read.
    #[error("cannot read configuration {path}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },
    /// The path is not a regular file (a directory, a FIFO, a device): it is not read, so a
    /// FIFO cannot block the program.
    #[error("configuration {path} is not a regular file")]
    NotRegularFile {
        /// The path.
        path: PathBuf,
    },
    /// One value is refused: non-finite, of the wrong type or length, a table given as a
    /// list, or a quantity with an unreadable unit.
    #[error("configuration {origin}: {key}: {reason}")]
    Value {
        /// Where the text came from (a path, `--set EXPR`, or `default`).
        origin: String,
        /// The dotted key.
        key: String,
        /// What is wrong.
        reason: String,
    },
    /// The configuration reads but is not physical: every problem, each naming the dotted
    /// key, the value and the constraint.
    #[error("invalid configuration:\n  {}", problems.join("\n  "))]
    Invalid {
        /// One line per problem.
        problems: Vec<String>,
    },
    /// The file extension is neither `.toml` nor `.json`.
    #[error("configuration {path} must end in .toml or .json")]
    Extension {
        /// The file.
        path: PathBuf,
    },
    /// The text does not parse, or a field has the wrong type or an unknown name.
    #[error("configuration {origin}: {message}")]
    Parse {
        /// Where the text came from (a path, or `--set` overrides).
        origin: String,
        /// The parser's message (it names the field).
        message: String,
    },
    /// A `--set` expression is malformed or names a key that does not exist.
    #[error("--set {expr}: {reason}")]
    Override {
        /// The expression as given.
        expr: String,
        /// What is wrong with it.
        reason: String,
    },
}

/// The default configuration as a tree, serialised once (every reading of a configuration
/// checks its types against it, and a sweep reads one per point).
fn default_tree() -> Result<&'static Value, ConfigError> {
    static TREE: std::sync::OnceLock<Result<Value, String>> = std::sync::OnceLock::new();
    TREE.get_or_init(|| serde_json::to_value(NutateConfig::default()).map_err(|e| e.to_string()))
        .as_ref()
        .map_err(|message| ConfigError::Parse {
            origin: "default".into(),
            message: message.clone(),
        })
}

impl NutateConfig {
    /// Every problem of the configuration, one line each naming the dotted key, the value (in
    /// scientific notation) and the constraint: each section's parameter windows, then, once
    /// those hold, what the models check when they are built (the spacecraft resolved and
    /// assembled as `nutate eigen` assembles it, the OD scenario set up). Empty exactly when
    /// [`Self::validate`] succeeds; `nutate config check` prints it and every command runs it
    /// before computing, so a configuration the check accepts is never refused later for a
    /// parameter reason.
    #[must_use]
    pub fn problems(&self) -> Vec<String> {
        let mut out = spacecraft_problems(&self.spacecraft());
        if let Some(v) = &self.vehicle {
            out.extend(vehicle_problems(v));
        }
        out.extend(od_problems(&self.od));
        out.extend(self.montecarlo_problems());
        out
    }

    /// The problems of the `[montecarlo]` section, one line each.
    fn montecarlo_problems(&self) -> Vec<String> {
        self.montecarlo
            .validate()
            .iter()
            .map(|e| format!("montecarlo: {e}"))
            .collect()
    }

    /// The problems that setting the dotted `keys` can have brought into this configuration,
    /// when it had none before they were set: the parameter windows of the sections the keys
    /// lie in (`satellite`/`array`, `vehicle`, `od`, `montecarlo`), checked as
    /// [`Self::problems`] checks them. The model of a changed `[satellite]` or `[vehicle]` is
    /// not resolved or assembled here: the analysis that follows does that once (a sweep
    /// point, a boundary evaluation) and reports a failure with the key and value, instead
    /// of assembling it twice per point. A key in no known section gives all of
    /// [`Self::problems`].
    #[must_use]
    pub fn problems_after_setting(&self, keys: &[&str]) -> Vec<String> {
        let section = |k: &&str| k.trim().split('.').next().unwrap_or("").to_string();
        let sections: std::collections::BTreeSet<String> = keys.iter().map(section).collect();
        let known = ["satellite", "array", "vehicle", "od", "montecarlo"];
        if sections.iter().any(|s| !known.contains(&s.as_str())) {
            return self.problems();
        }
        let touched = |name: &str| sections.contains(name);
        let mut out = Vec::new();
        if touched("satellite") || touched("array") {
            out.extend(spacecraft_field_problems(&self.spacecraft()));
        }
        if touched("vehicle")
            && let Some(v) = &self.vehicle
        {
            out.extend(v.validate().iter().map(ToString::to_string));
        }
        if touched("od") {
            out.extend(od_problems(&self.od));
        }
        if touched("montecarlo") {
            out.extend(self.montecarlo_problems());
        }
        out
    }

    /// The configuration if it has no [`Self::problems`].
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] listing every problem.
    pub fn checked(self) -> Result<Self, ConfigError> {
        self.validate()?;
        Ok(self)
    }

    /// `Ok` when [`Self::problems`] is empty.
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] with every problem.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let problems = self.problems();
        if problems.is_empty() {
            Ok(())
        } else {
            Err(ConfigError::Invalid { problems })
        }
    }

    /// The spacecraft description: the satellite section with its wing.
    #[must_use]
    pub fn spacecraft(&self) -> nutate_spacecraft::Spacecraft {
        nutate_spacecraft::Spacecraft::new(self.satellite.clone(), self.array.clone())
    }

    /// Parses a configuration text; `toml` selects TOML, otherwise JSON (the strict steps of
    /// the module documentation).
    ///
    /// # Errors
    /// [`ConfigError::Parse`] with the parser's message, [`ConfigError::Value`] naming a key.
    pub fn from_text(text: &str, toml: bool, origin: &str) -> Result<Self, ConfigError> {
        let tree = if toml {
            tree::toml_tree(text, origin)?
        } else {
            serde_json::from_str(text).map_err(|e| ConfigError::Parse {
                origin: origin.to_string(),
                message: e.to_string(),
            })?
        };
        Self::from_tree(tree, origin)
    }

    /// Parses a JSON tree strictly (units converted, types, lengths and shapes checked).
    ///
    /// # Errors
    /// [`ConfigError::Parse`] with serde's message, [`ConfigError::Value`] naming a key.
    pub fn from_tree(mut tree: Value, origin: &str) -> Result<Self, ConfigError> {
        if !tree.is_object() {
            return Err(ConfigError::Parse {
                origin: origin.to_string(),
                message: "the configuration must be a table of sections".into(),
            });
        }
        // `nutate config default --json` tags its output; the tag is not a section.
        if let Value::Object(map) = &mut tree
            && let Some(tag) = map.remove("schema")
            && tag != Value::String(crate::schema::schema("config"))
        {
            return Err(tree::value_error(
                origin,
                "schema",
                format!("{tag} is not {}", crate::schema::schema("config")),
            ));
        }
        tree::convert_units(&mut tree, &mut String::new(), origin)?;
        tree::check_types(&tree, default_tree()?, &mut String::new(), origin)?;
        // serde's own messages name no key: the path it was at is added.
        let cfg: Self = serde_path_to_error::deserialize(&tree).map_err(|e| {
            let key = e.path().to_string();
            let message = e.into_inner().to_string();
            let message = match parse_hint(&message, &tree) {
                Some(hint) => format!("{message}\n  {hint}"),
                None => message,
            };
            if key == "." {
                ConfigError::Parse {
                    origin: origin.to_string(),
                    message,
                }
            } else {
                tree::value_error(origin, &key, message)
            }
        })?;
        let parsed = serde_json::to_value(&cfg).map_err(|e| ConfigError::Parse {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        tree::check_shape(&tree, &parsed, &mut String::new(), origin)?;
        Ok(cfg)
    }

    /// Loads `path` (or the embedded default when `None`) and applies `overrides`, each of the
    /// form `dotted.key=value`; the value is read as JSON when it parses as JSON (numbers,
    /// booleans, arrays) and as a string otherwise (a quantity with its unit, a name);
    /// `nan`, `inf` and `infinity` are refused as in files.
    ///
    /// # Errors
    /// Any [`ConfigError`]; physical validity is checked separately by [`Self::validate`].
    pub fn load(path: Option<&Path>, overrides: &[String]) -> Result<Self, ConfigError> {
        let base = match path {
            None => Self::default(),
            Some(p) => {
                let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
                let toml = match ext {
                    "toml" => true,
                    "json" => false,
                    _ => {
                        return Err(ConfigError::Extension {
                            path: p.to_path_buf(),
                        });
                    }
                };
                let text = read_regular_file(p)?;
                let mut cfg = Self::from_text(&text, toml, &p.display().to_string())?;
                if let Some(v) = &mut cfg.vehicle {
                    let dir = p.parent().unwrap_or_else(|| Path::new("."));
                    v.load_files(dir).map_err(|source| ConfigError::Vehicle {
                        path: p.to_path_buf(),
                        source: Box::new(source),
                    })?;
                }
                cfg
            }
        };
        base.with_overrides(overrides)
    }

    /// Applies `overrides` (each `dotted.key=value`, as [`Self::load`] reads them) to this
    /// configuration.
    ///
    /// # Errors
    /// [`ConfigError::Override`] naming the expression.
    pub fn with_overrides(self, overrides: &[String]) -> Result<Self, ConfigError> {
        let mut cfg = self;
        for expr in overrides {
            // Parse after each override so that a value of the wrong type is blamed on the
            // expression that brought it in.
            let mut tree = serde_json::to_value(&cfg).map_err(|e| ConfigError::Parse {
                origin: "default".into(),
                message: e.to_string(),
            })?;
            apply_override(&mut tree, expr)?;
            let origin = format!("--set {expr}");
            cfg = Self::from_tree(tree, &origin).map_err(|e| match e {
                ConfigError::Parse { message, .. } => ConfigError::Override {
                    expr: expr.clone(),
                    // from_tree's message already carries the hints.
                    reason: message,
                },
                other => other,
            })?;
        }
        Ok(cfg)
    }

    /// The configuration as pretty TOML.
    ///
    /// # Errors
    /// [`ConfigError::Parse`] if a value has no TOML form (e.g. a non-finite number).
    pub fn to_toml(&self) -> Result<String, ConfigError> {
        toml::to_string_pretty(self).map_err(|e| ConfigError::Parse {
            origin: "serialise".into(),
            message: e.to_string(),
        })
    }
}

/// Reads `path` if it is a regular file (following symbolic links).
///
/// # Errors
/// [`ConfigError::NotRegularFile`] for a FIFO, a directory or a device; [`ConfigError::Io`].
pub fn read_regular_file(path: &Path) -> Result<String, ConfigError> {
    let io = |source| ConfigError::Io {
        path: path.to_path_buf(),
        source,
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(ConfigError::NotRegularFile {
            path: path.to_path_buf(),
        });
    }
    std::fs::read_to_string(path).map_err(io)
}

/// Every problem of a spacecraft description, as [`NutateConfig::problems`] reports them:
/// the wing's parameter windows (always: `nutate modes` uses the wing even when it is not
/// mounted), the satellite section's, then, once those hold, the description resolved and
/// assembled through nutate-lagrange (nominal motion, decoupling). Commands that change
/// the description (`boundary cd --ratio`) run it again on the changed description.
#[must_use]
pub fn spacecraft_problems(desc: &nutate_spacecraft::Spacecraft) -> Vec<String> {
    let mut out = spacecraft_field_problems(desc);
    if out.is_empty() {
        let model = desc
            .resolve()
            .and_then(|sat| nutate_spacecraft::component::transverse(&sat).map(|_| ()));
        if let Err(e) = model {
            let text = e.to_string();
            // Builder messages name coordinates, not keys: say which keys set them.
            let hint = if text.contains("satellite.") || text.contains("array.") {
                ""
            } else {
                " (set by the masses, inertias and lengths of satellite.rotor, \
                 satellite.platform, satellite.damper (coordinates delta), satellite.fuel and \
                 array)"
            };
            out.push(format!("the model: {text}{hint}"));
        }
    }
    out
}

/// The parameter windows of the paper's satellite and its wing, without resolving or
/// assembling the model (the first part of [`spacecraft_problems`]).
fn spacecraft_field_problems(desc: &nutate_spacecraft::Spacecraft) -> Vec<String> {
    let mut out: Vec<String> = desc
        .array
        .validate()
        .iter()
        .map(ToString::to_string)
        .collect();
    let mounted = desc.satellite.array_mount.mounted;
    out.extend(
        desc.validate()
            .into_iter()
            .filter(|e| !(mounted && matches!(e, nutate_spacecraft::SpacecraftError::Modes(_))))
            .map(|e| e.to_string()),
    );
    out
}

/// Every problem of a vehicle description: its parts' checks, then, once those hold, the
/// assembly and linearization through nutate-lagrange (nominal motion).
#[must_use]
pub fn vehicle_problems(v: &nutate_spacecraft::Vehicle) -> Vec<String> {
    let mut out: Vec<String> = v.validate().iter().map(ToString::to_string).collect();
    if out.is_empty()
        && let Err(e) = v.linearize()
    {
        out.push(format!("the vehicle model: {e}"));
    }
    out
}

/// Every problem of the OD section: its parameter windows, then the scenario and the
/// CCSDS names set up as `nutate od` sets them up.
#[must_use]
pub fn od_problems(od: &nutate_orbit::OdConfig) -> Vec<String> {
    let mut out: Vec<String> = od
        .validate()
        .into_iter()
        .map(|e| e.under("od.").to_string())
        .collect();
    if out.is_empty() {
        if let Err(e) = nutate_orbit::simulate::Scenario::new(od) {
            out.push(format!("the OD scenario: {}", e.under("od.")));
        }
        if let Err(e) = nutate_orbit::ccsds::tdm::TdmContext::from_config(od) {
            out.push(format!("the OD file names: {}", e.under("od.")));
        }
    }
    out
}

/// Applies one `dotted.key=value` override to a JSON tree; the key must already exist.
fn apply_override(tree: &mut Value, expr: &str) -> Result<(), ConfigError> {
    let err = |reason: &str| ConfigError::Override {
        expr: expr.to_string(),
        reason: reason.to_string(),
    };
    let (key, raw) = expr
        .split_once('=')
        .ok_or_else(|| err("expected dotted.key=value"))?;
    let key = key.trim();
    if key.is_empty() {
        return Err(err("empty key"));
    }
    let mut node = tree;
    for part in key.split('.') {
        node = match node {
            Value::Object(map) => {
                let nearest = map
                    .keys()
                    .map(|k| (edit_distance(part, k), k.clone()))
                    .min()
                    .filter(|(d, _)| *d <= (part.chars().count() / 3).max(2));
                map.get_mut(part).ok_or_else(|| {
                    let hint = REPLACED_KEYS
                        .iter()
                        .find(|(k, _)| *k == part)
                        .map(|(_, h)| format!(" ({h})"))
                        .or_else(|| nearest.map(|(_, k)| format!("; did you mean '{k}'?")))
                        .unwrap_or_default();
                    err(&format!("no key '{part}' in the configuration{hint}"))
                })?
            }
            Value::Array(items) => {
                let i: usize = part
                    .parse()
                    .map_err(|_| err(&format!("'{part}' is not an index")))?;
                let len = items.len();
                items
                    .get_mut(i)
                    .ok_or_else(|| err(&format!("index {i} out of range (length {len})")))?
            }
            _ => return Err(err(&format!("'{part}' goes below a plain value"))),
        };
    }
    let raw = raw.trim();
    let lower = raw.trim_start_matches(['+', '-']).to_ascii_lowercase();
    if matches!(lower.as_str(), "nan" | "inf" | "infinity") {
        return Err(err(&format!(
            "{raw} is not a configuration value: numbers must be finite (as in files)"
        )));
    }
    *node = serde_json::from_str(raw).unwrap_or_else(|_| Value::String(raw.to_string()));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_round_trips_through_toml_and_json() {
        let cfg = NutateConfig::default();
        let toml_text = cfg.to_toml().unwrap();
        assert_eq!(NutateConfig::from_text(&toml_text, true, "t").unwrap(), cfg);
        let json = serde_json::to_string(&cfg).unwrap();
        assert_eq!(NutateConfig::from_text(&json, false, "j").unwrap(), cfg);
    }

    #[test]
    fn override_of_unknown_key_is_an_error() {
        let e = NutateConfig::load(None, &["satellite.no_such_key=3".into()]).unwrap_err();
        assert!(e.to_string().contains("no_such_key"), "{e}");
        let e = NutateConfig::load(None, &["novalue".into()]).unwrap_err();
        assert!(matches!(e, ConfigError::Override { .. }));
    }

    #[test]
    fn override_of_wrong_type_names_the_expression() {
        let e = NutateConfig::load(None, &["satellite.spin_rate=fast".into()]).unwrap_err();
        let text = e.to_string();
        assert!(text.contains("satellite.spin_rate=fast"), "{text}");
        let ok = NutateConfig::load(None, &["satellite.spin_rate=9.65".into()]).unwrap();
        assert!((ok.satellite.spin_rate - 9.65).abs() < 1e-15);
    }

    #[test]
    fn unknown_field_in_file_is_named() {
        let e = NutateConfig::from_text("[bogus]\nx = 1\n", true, "f").unwrap_err();
        assert!(e.to_string().contains("bogus"), "{e}");
    }

    #[test]
    fn a_misspelt_key_is_located_and_the_nearest_key_suggested() {
        let e = NutateConfig::from_text("[array]\nlenght = 3.0\n", true, "f").unwrap_err();
        let text = e.to_string();
        assert!(text.contains("did you mean array.length?"), "{text}");
        let e = NutateConfig::from_text("[satellite.rotor]\nmas = 3.0\n", true, "f").unwrap_err();
        assert!(
            e.to_string().contains("did you mean satellite.rotor.mass?"),
            "{e}"
        );
        // Nothing close: no suggestion, but the key is still located.
        let e = NutateConfig::from_text("[array]\nzzzzzzzz = 1\n", true, "f").unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("array.zzzzzzzz is not a configuration key"),
            "{text}"
        );
        assert!(!text.contains("did you mean"), "{text}");
        let e = NutateConfig::load(None, &["array.widht=2".into()]).unwrap_err();
        assert!(e.to_string().contains("did you mean 'width'?"), "{e}");
    }

    /// A point of a sweep checks the windows of the sections its keys change: the same
    /// problem lines as the full check for a field out of its window, nothing for an
    /// untouched section, and the full check for a key outside every known section.
    #[test]
    fn problems_after_setting_checks_the_changed_sections() {
        let set = |expr: &str| {
            NutateConfig::default()
                .with_overrides(&[expr.to_string()])
                .unwrap()
        };
        let bad = set("satellite.damper.mass=-1");
        let after = bad.problems_after_setting(&["satellite.damper.mass"]);
        assert!(!after.is_empty());
        assert!(
            after.iter().all(|p| bad.problems().contains(p)),
            "{after:?}"
        );
        assert!(after.iter().any(|p| p.contains("damper")), "{after:?}");
        // The bad damper is not in the od section.
        assert!(bad.problems_after_setting(&["od.seed"]).is_empty());
        let mut vehicle = NutateConfig::default();
        vehicle.vehicle = Some(nutate_spacecraft::Vehicle {
            bus: nutate_spacecraft::vehicle::Bus {
                mass: -3.0,
                ..nutate_spacecraft::vehicle::Bus::default()
            },
            ..nutate_spacecraft::Vehicle::default()
        });
        let after = vehicle.problems_after_setting(&["vehicle.bus.mass"]);
        assert!(after.iter().any(|p| p.contains("vehicle.bus")), "{after:?}");
        assert_eq!(bad.problems_after_setting(&["elsewhere.x"]), bad.problems());
    }

    #[test]
    fn edit_distance_counts_insertions_deletions_and_substitutions() {
        assert_eq!(edit_distance("length", "length"), 0);
        assert_eq!(edit_distance("lenght", "length"), 2);
        assert_eq!(edit_distance("mas", "mass"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }
}
