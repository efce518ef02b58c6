//! Dotted configuration keys resolved once against the description's JSON tree and set per
//! sample: the same keys, with the same meaning, as the command line's `--set`.

use serde_json::Value;

/// One step of a key: an object field or a list index.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Step {
    Field(String),
    Index(usize),
}

/// A key checked against the tree: every step exists and the leaf is a number or null.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct KeyPath {
    steps: Vec<Step>,
}

impl KeyPath {
    /// Resolves `key` in `tree` (a serialised description: the paper's
    /// [`nutate_spacecraft::Spacecraft`], or `{"vehicle": …}`), whose first step must be one
    /// of `roots`; returns the path and the configured value there (`None` for null, an
    /// unset optional).
    ///
    /// # Errors
    /// A reason naming the missing part or the non-numeric leaf.
    pub(crate) fn resolve(
        tree: &Value,
        key: &str,
        roots: &[&str],
    ) -> Result<(Self, Option<f64>), String> {
        let key = key.trim();
        let first = key.split('.').next().unwrap_or("");
        if !roots.contains(&first) {
            let starts: Vec<String> = roots.iter().map(|r| format!("\"{r}.\"")).collect();
            return Err(format!(
                "uncertain keys are in the spacecraft description: they start with {}, not \
                 \"{first}\"",
                starts.join(" or ")
            ));
        }
        let mut node = tree;
        let mut steps = Vec::new();
        for part in key.split('.') {
            node = match node {
                Value::Object(map) => {
                    steps.push(Step::Field(part.to_string()));
                    map.get(part)
                        .ok_or_else(|| format!("no key '{part}' in the configuration"))?
                }
                Value::Array(items) => {
                    let i: usize = part
                        .parse()
                        .map_err(|_| format!("'{part}' is not an index"))?;
                    steps.push(Step::Index(i));
                    items
                        .get(i)
                        .ok_or_else(|| format!("index {i} out of range (length {})", items.len()))?
                }
                _ => return Err(format!("'{part}' goes below a plain value")),
            };
        }
        match node {
            Value::Number(n) => Ok((Self { steps }, n.as_f64())),
            Value::Null => Ok((Self { steps }, None)),
            other => Err(format!("the configured value {other} is not a number")),
        }
    }

    /// The leading object fields of the path (at most `depth` of them) and the path below
    /// them.
    pub(crate) fn split(&self, depth: usize) -> (Vec<String>, Self) {
        let fields = self
            .steps
            .iter()
            .take(depth)
            .map_while(|s| match s {
                Step::Field(f) => Some(f.clone()),
                Step::Index(_) => None,
            })
            .collect::<Vec<_>>();
        let rest = Self {
            steps: self.steps[fields.len()..].to_vec(),
        };
        (fields, rest)
    }

    /// The node at this path (`None` if the tree has another shape).
    pub(crate) fn get<'a>(&self, tree: &'a Value) -> Option<&'a Value> {
        let mut node = tree;
        for step in &self.steps {
            node = match (step, node) {
                (Step::Field(f), Value::Object(map)) => map.get(f)?,
                (Step::Index(i), Value::Array(items)) => items.get(*i)?,
                _ => return None,
            };
        }
        Some(node)
    }

    /// The path of object fields `fields`.
    pub(crate) fn fields(fields: &[String]) -> Self {
        Self {
            steps: fields.iter().cloned().map(Step::Field).collect(),
        }
    }

    /// Sets the leaf to `x` (a finite number; the tree was resolved against, so every step
    /// exists). Returns false if the tree has changed shape.
    pub(crate) fn set(&self, tree: &mut Value, x: f64) -> bool {
        let mut node = tree;
        for step in &self.steps {
            let next = match (step, node) {
                (Step::Field(f), Value::Object(map)) => map.get_mut(f),
                (Step::Index(i), Value::Array(items)) => items.get_mut(*i),
                _ => None,
            };
            match next {
                Some(n) => node = n,
                None => return false,
            }
        }
        match serde_json::Number::from_f64(x) {
            Some(n) => {
                *node = Value::Number(n);
                true
            }
            None => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROOTS: &[&str] = &["satellite", "array"];

    #[test]
    fn resolves_fields_indices_and_nulls() {
        let tree = serde_json::json!({"satellite": {"a": 2.5, "list": [1.0, 3.0], "opt": null},
                                      "array": {"b": 1}});
        let (p, v) = KeyPath::resolve(&tree, "satellite.list.1", ROOTS).unwrap();
        assert_eq!(v, Some(3.0));
        let mut t = tree.clone();
        assert!(p.set(&mut t, 4.0));
        assert_eq!(t["satellite"]["list"][1], 4.0);
        assert_eq!(
            KeyPath::resolve(&tree, "satellite.opt", ROOTS).unwrap().1,
            None
        );
        assert!(KeyPath::resolve(&tree, "satellite.nope", ROOTS).is_err());
        assert!(
            KeyPath::resolve(&tree, "od.x", ROOTS)
                .unwrap_err()
                .contains("\"od\"")
        );
        assert!(KeyPath::resolve(&tree, "satellite.list.7", ROOTS).is_err());
    }
}
