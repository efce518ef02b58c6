//! A sample's description built from the nominal one by re-reading only the sections its
//! uncertain keys lie in (`satellite.damper`, `satellite.spin_rate`, `array`, …), instead of
//! the whole description's JSON tree: the same value, to the bit, for a fraction of the work.
//!
//! Why it is the same: serde's derived `Deserialize` of a struct reads each field from its own
//! subtree, so the whole tree read back is, field by field, each section read back; an
//! unperturbed section read back is the nominal section when the nominal description
//! survives its JSON round trip (checked once, in [`Sections::new`]; otherwise the plan keeps
//! the whole-tree path). Sections are read in the order the whole tree's object map visits
//! them (sorted field names), so the first error of a sample is the same error.

use crate::error::SampleProblem;
use crate::keys::KeyPath;
use nutate_spacecraft::Spacecraft;
use serde::Deserialize;
use serde_json::Value;

/// One section: where it is, the nominal subtree, and the uncertain leaves under it.
#[derive(Debug, Clone)]
struct Section {
    /// `["array"]` or `["satellite", field]`.
    name: Vec<String>,
    /// The nominal description's subtree there.
    nominal: Value,
    /// (parameter index, path below the section) of each key in it.
    leaves: Vec<(usize, KeyPath)>,
}

/// The sections of a plan's keys, sorted as the whole tree's maps sort them.
#[derive(Debug, Clone)]
pub(crate) struct Sections {
    sections: Vec<Section>,
}

impl Sections {
    /// The sections of `paths` (resolved in `tree`, the serialised `base`), or `None` when
    /// the section path cannot be used: `base` does not survive its round trip, or a key's
    /// section is not one [`assign`] knows.
    pub(crate) fn new(base: &Spacecraft, tree: &Value, paths: &[KeyPath]) -> Option<Self> {
        if Spacecraft::deserialize(tree).ok()? != *base {
            return None;
        }
        let mut sections: Vec<Section> = Vec::new();
        for (index, path) in paths.iter().enumerate() {
            let depth = if path.split(1).0.first().map(String::as_str) == Some("array") {
                1
            } else {
                2
            };
            let (name, rest) = path.split(depth);
            if name.len() != depth || !known(&name) {
                return None;
            }
            match sections.iter_mut().find(|s| s.name == name) {
                Some(s) => s.leaves.push((index, rest)),
                None => sections.push(Section {
                    nominal: KeyPath::fields(&name).get(tree)?.clone(),
                    name,
                    leaves: vec![(index, rest)],
                }),
            }
        }
        sections.sort_by(|a, b| a.name.cmp(&b.name));
        Some(Self { sections })
    }

    /// The description of a sample: `base` with every section holding a key re-read from
    /// its nominal subtree with the drawn `values` set.
    ///
    /// # Errors
    /// As the whole-tree path: [`SampleProblem::Type`] for the first value (in key order)
    /// that cannot be stored, then for the first section (in the tree's order) that does not
    /// read.
    pub(crate) fn description(
        &self,
        base: &Spacecraft,
        values: &[f64],
    ) -> Result<Spacecraft, SampleProblem> {
        // The whole-tree path stores every value, in key order, before it reads: a value
        // fails to store exactly when it is not finite.
        if let Some(x) = values.iter().find(|x| !x.is_finite()) {
            return Err(cannot_store(*x));
        }
        let mut desc = base.clone();
        for s in &self.sections {
            let mut t = s.nominal.clone();
            for (i, path) in &s.leaves {
                if !path.set(&mut t, values[*i]) {
                    return Err(cannot_store(values[*i]));
                }
            }
            assign(&mut desc, &s.name, Some(t)).map_err(|e| SampleProblem::Type(e.to_string()))?;
        }
        Ok(desc)
    }
}

/// The problem of a value the tree cannot hold.
pub(crate) fn cannot_store(x: f64) -> SampleProblem {
    SampleProblem::Type(format!("{x:e} cannot be stored"))
}

/// Whether [`assign`] reads section `name`.
fn known(name: &[String]) -> bool {
    matches!(assign(&mut Spacecraft::default(), name, None), Ok(true))
}

/// Reads `tree` (if given; `None` only asks) into section `name` of `desc`; `Ok(false)` for
/// a section it does not know.
fn assign(
    desc: &mut Spacecraft,
    name: &[String],
    tree: Option<Value>,
) -> Result<bool, serde_json::Error> {
    macro_rules! read {
        ($field:expr) => {{
            if let Some(t) = tree {
                $field = Deserialize::deserialize(t)?;
            }
            Ok(true)
        }};
    }
    let sat = &mut desc.satellite;
    match name
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        ["array"] => read!(desc.array),
        ["satellite", "spin_rate"] => read!(sat.spin_rate),
        ["satellite", "spin_rates"] => read!(sat.spin_rates),
        ["satellite", "rotor"] => read!(sat.rotor),
        ["satellite", "platform"] => read!(sat.platform),
        ["satellite", "array_mount"] => read!(sat.array_mount),
        ["satellite", "damper"] => read!(sat.damper),
        ["satellite", "fuel"] => read!(sat.fuel),
        ["satellite", "analysis"] => read!(sat.analysis),
        ["satellite", "flexible"] => read!(sat.flexible),
        _ => Ok(false),
    }
}
