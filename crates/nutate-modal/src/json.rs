//! The JSON form of a modal file: `{"schema": "nutate/modal/1", "units": {...},
//! "appendage": <ModalData>}`, read strictly (unknown keys refused, every unit checked) and
//! written so that reading it back gives the same data bit for bit (shortest round-trip
//! decimal of every `f64`, serde_json's `float_roundtrip` on reading).

use crate::error::ModalFileError;
use nutate_core::ModalData;
use serde::{Deserialize, Serialize};

/// The `schema` of a JSON modal document this crate reads and writes.
pub const SCHEMA: &str = "nutate/modal/1";

/// The `units` block of a JSON modal document: the SI unit of every field of the appendage.
/// The reader refuses any other spelling ([`ModalFileError::Unit`]); it never converts.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Units {
    /// Unit of `mass`: `kg`.
    pub mass: String,
    /// Unit of `first_moment`: `kg m`.
    pub first_moment: String,
    /// Unit of `inertia` (about the mount): `kg m^2`.
    pub inertia: String,
    /// Unit of each mode's `frequency`: `rad/s`.
    pub frequency: String,
    /// Unit of each mode's `modal_mass`: `kg` (per unit modal coordinate squared).
    pub modal_mass: String,
    /// Unit of each mode's `momentum` P_i: `kg` (per unit modal coordinate).
    pub momentum: String,
    /// Unit of each mode's `angular_momentum` H_i: `kg m` (per unit modal coordinate).
    pub angular_momentum: String,
    /// Unit of `spin_integrals.shape_moments` E_i: `kg m` (per unit modal coordinate).
    pub shape_moments: String,
    /// Unit of `spin_integrals.shape_products` F_ij: `kg` (per unit modal coordinate
    /// squared).
    pub shape_products: String,
}

/// (field, SI unit) of every entry of [`Units`].
const SI: [(&str, &str); 9] = [
    ("mass", "kg"),
    ("first_moment", "kg m"),
    ("inertia", "kg m^2"),
    ("frequency", "rad/s"),
    ("modal_mass", "kg"),
    ("momentum", "kg"),
    ("angular_momentum", "kg m"),
    ("shape_moments", "kg m"),
    ("shape_products", "kg"),
];

impl Units {
    /// The units this crate stores every field in (SI).
    #[must_use]
    pub fn si() -> Self {
        let u = |i: usize| SI[i].1.to_string();
        Self {
            mass: u(0),
            first_moment: u(1),
            inertia: u(2),
            frequency: u(3),
            modal_mass: u(4),
            momentum: u(5),
            angular_momentum: u(6),
            shape_moments: u(7),
            shape_products: u(8),
        }
    }

    fn entries(&self) -> [&str; 9] {
        [
            &self.mass,
            &self.first_moment,
            &self.inertia,
            &self.frequency,
            &self.modal_mass,
            &self.momentum,
            &self.angular_momentum,
            &self.shape_moments,
            &self.shape_products,
        ]
    }

    /// `Ok` when every unit is the SI one of [`Units::si`].
    ///
    /// # Errors
    /// [`ModalFileError::Unit`] naming the first field whose unit differs.
    pub fn check(&self, origin: &str) -> Result<(), ModalFileError> {
        for ((field, expected), found) in SI.iter().zip(self.entries()) {
            if found != *expected {
                return Err(ModalFileError::Unit {
                    origin: origin.into(),
                    field,
                    found: found.into(),
                    expected,
                });
            }
        }
        Ok(())
    }
}

/// A JSON modal document: one appendage's modal data with its schema and units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalDocument {
    /// [`SCHEMA`].
    pub schema: String,
    /// The units of the fields ([`Units::si`]).
    pub units: Units,
    /// The appendage: rigid mass properties about the mount, the modes and optionally the
    /// spin integrals, all in mount axes (`nutate_core::ModalData`).
    pub appendage: ModalData,
}

/// Just the schema tag, read first so that a document of another schema is named as such
/// rather than as a list of unknown keys.
#[derive(Deserialize)]
struct Head {
    schema: Option<serde_json::Value>,
}

/// Reads a JSON modal document from `text` (`origin` names it in errors). The data are
/// only parsed here, not checked physically: see [`crate::check`].
///
/// # Errors
/// [`ModalFileError::Json`] with line, column and the dotted path of the field for a syntax
/// error, an unknown or missing key or a mistyped value; [`ModalFileError::Schema`] for
/// another schema; [`ModalFileError::Unit`] for a unit that is not the SI one.
pub fn from_json(text: &str, origin: &str) -> Result<ModalData, ModalFileError> {
    let head: Head = parse(text, origin)?;
    match head.schema {
        Some(serde_json::Value::String(s)) if s == SCHEMA => {}
        Some(other) => {
            let found = other
                .as_str()
                .map_or_else(|| other.to_string(), str::to_owned);
            return Err(ModalFileError::Schema {
                origin: origin.into(),
                found,
                expected: SCHEMA,
            });
        }
        // A missing schema is reported by the strict parse below, with its position.
        None => {}
    }
    let doc: ModalDocument = parse(text, origin)?;
    doc.units.check(origin)?;
    Ok(doc.appendage)
}

/// Strict serde parse of `text` with the path of the failing field.
fn parse<T: serde::de::DeserializeOwned>(text: &str, origin: &str) -> Result<T, ModalFileError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let value = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let field = e.path().to_string();
        let source = e.into_inner();
        json_error(origin, field, source)
    })?;
    de.end().map_err(|e| json_error(origin, ".".into(), e))?;
    Ok(value)
}

fn json_error(origin: &str, field: String, source: serde_json::Error) -> ModalFileError {
    ModalFileError::Json {
        origin: origin.into(),
        line: source.line(),
        column: source.column(),
        field,
        source,
    }
}

/// The JSON modal document of `data` (pretty-printed, SI units block, schema
/// [`SCHEMA`]). Reading it back with [`from_json`] gives `data` bit for bit. The data are
/// validated first (`appendage` names them in the error), so no NaN or infinity is ever
/// written.
///
/// # Errors
/// [`ModalFileError::Invalid`] for data that fail [`ModalData::validate`].
pub fn to_json(data: &ModalData, appendage: &str) -> Result<String, ModalFileError> {
    data.validate(appendage)
        .map_err(|source| ModalFileError::Invalid {
            appendage: appendage.into(),
            source,
        })?;
    let doc = ModalDocument {
        schema: SCHEMA.into(),
        units: Units::si(),
        appendage: data.clone(),
    };
    serde_json::to_string_pretty(&doc).map_err(ModalFileError::Serialize)
}
