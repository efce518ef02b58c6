//! A serde serializer whose output is Python objects: a library value becomes the dicts, lists,
//! floats and ints that `json.loads` of the command's `--json` gives, without the JSON text or
//! tree in between.
//!
//! It follows `serde_json::to_value` (what the command prints) case by case, so the two agree
//! to the bit: a finite f64 is that float; a non-finite one is `None` (JSON has no NaN or
//! infinity); integers are ints; maps need string (or integer, then stringified) keys; unit
//! variants are their name, other variants `{name: content}`; `None` and `()` are `None`.
//! Dict keys come in the order of the struct's fields (the JSON tree sorted them; dict
//! equality does not depend on order).

use crate::strings::Strings;
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};
use serde::ser::{self, Serialize};
use std::fmt;

/// A serialisation failure: a Python error while building the objects, or a value JSON
/// cannot hold (a map key that is not a string or an integer).
#[derive(Debug)]
pub(crate) enum SerError {
    /// Python raised while an object was built.
    Python(PyErr),
    /// serde's own message.
    Message(String),
}

impl fmt::Display for SerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Python(e) => write!(f, "{e}"),
            Self::Message(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for SerError {}

impl ser::Error for SerError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Self::Message(msg.to_string())
    }
}

impl From<PyErr> for SerError {
    fn from(e: PyErr) -> Self {
        Self::Python(e)
    }
}

impl From<SerError> for PyErr {
    fn from(e: SerError) -> Self {
        match e {
            SerError::Python(e) => e,
            SerError::Message(m) => crate::errors::internal(&m),
        }
    }
}

type Res<'py> = Result<Bound<'py, PyAny>, SerError>;

/// `value` as Python objects.
///
/// # Errors
/// A Python error, or a map key that is neither a string nor an integer.
pub(crate) fn to_python<'py, T: Serialize + ?Sized>(py: Python<'py>, value: &T) -> Res<'py> {
    to_python_with(&Strings::new(py), value)
}

/// `value` as Python objects, its strings taken from (and added to) `strings`: a caller
/// converting several values shares one [`Strings`] between them.
///
/// # Errors
/// As [`to_python`].
pub(crate) fn to_python_with<'py, T: Serialize + ?Sized>(
    strings: &Strings<'py>,
    value: &T,
) -> Res<'py> {
    value.serialize(PySerializer {
        py: strings.py(),
        strings,
    })
}

/// The serializer: one per value, holding the interpreter token and the conversion's
/// strings.
#[derive(Clone, Copy)]
pub(crate) struct PySerializer<'a, 'py> {
    py: Python<'py>,
    strings: &'a Strings<'py>,
}

impl<'py> PySerializer<'_, 'py> {
    fn int<I: IntoPyObject<'py>>(self, v: I) -> Res<'py> {
        Ok(v.into_bound_py_any(self.py)?)
    }
}

/// A sequence under construction (lists, tuples, tuple structs and variants).
pub(crate) struct SeqBuilder<'a, 'py> {
    strings: &'a Strings<'py>,
    items: Vec<Bound<'py, PyAny>>,
    /// The variant name for a tuple variant (`{name: [..]}`).
    variant: Option<&'static str>,
}

impl<'py> SeqBuilder<'_, 'py> {
    fn element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), SerError> {
        self.items.push(to_python_with(self.strings, value)?);
        Ok(())
    }

    fn finish(self) -> Res<'py> {
        let list = PyList::new(self.strings.py(), self.items)?.into_any();
        wrap(self.strings, self.variant, list)
    }
}

/// A dict under construction (maps, structs, struct variants).
pub(crate) struct MapBuilder<'a, 'py> {
    strings: &'a Strings<'py>,
    dict: Bound<'py, PyDict>,
    key: Option<Bound<'py, PyAny>>,
    /// The variant name for a struct variant (`{name: {..}}`).
    variant: Option<&'static str>,
}

impl<'a, 'py> MapBuilder<'a, 'py> {
    fn new(strings: &'a Strings<'py>, variant: Option<&'static str>) -> Self {
        Self {
            strings,
            dict: PyDict::new(strings.py()),
            key: None,
            variant,
        }
    }

    fn field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), SerError> {
        self.dict
            .set_item(self.strings.key(key), to_python_with(self.strings, value)?)?;
        Ok(())
    }

    fn finish(self) -> Res<'py> {
        wrap(self.strings, self.variant, self.dict.into_any())
    }
}

/// `{variant: content}` for a variant, `content` otherwise.
fn wrap<'py>(
    strings: &Strings<'py>,
    variant: Option<&'static str>,
    content: Bound<'py, PyAny>,
) -> Res<'py> {
    match variant {
        None => Ok(content),
        Some(name) => {
            let d = PyDict::new(strings.py());
            d.set_item(strings.key(name), content)?;
            Ok(d.into_any())
        }
    }
}

impl<'a, 'py> ser::Serializer for PySerializer<'a, 'py> {
    type Ok = Bound<'py, PyAny>;
    type Error = SerError;
    type SerializeSeq = SeqBuilder<'a, 'py>;
    type SerializeTuple = SeqBuilder<'a, 'py>;
    type SerializeTupleStruct = SeqBuilder<'a, 'py>;
    type SerializeTupleVariant = SeqBuilder<'a, 'py>;
    type SerializeMap = MapBuilder<'a, 'py>;
    type SerializeStruct = MapBuilder<'a, 'py>;
    type SerializeStructVariant = MapBuilder<'a, 'py>;

    fn serialize_bool(self, v: bool) -> Res<'py> {
        Ok(pyo3::types::PyBool::new(self.py, v).to_owned().into_any())
    }
    fn serialize_i8(self, v: i8) -> Res<'py> {
        self.int(v)
    }
    fn serialize_i16(self, v: i16) -> Res<'py> {
        self.int(v)
    }
    fn serialize_i32(self, v: i32) -> Res<'py> {
        self.int(v)
    }
    fn serialize_i64(self, v: i64) -> Res<'py> {
        self.int(v)
    }
    fn serialize_i128(self, v: i128) -> Res<'py> {
        self.int(v)
    }
    fn serialize_u8(self, v: u8) -> Res<'py> {
        self.int(v)
    }
    fn serialize_u16(self, v: u16) -> Res<'py> {
        self.int(v)
    }
    fn serialize_u32(self, v: u32) -> Res<'py> {
        self.int(v)
    }
    fn serialize_u64(self, v: u64) -> Res<'py> {
        self.int(v)
    }
    fn serialize_u128(self, v: u128) -> Res<'py> {
        self.int(v)
    }
    fn serialize_f32(self, v: f32) -> Res<'py> {
        // serde_json widens f32 to f64 for its tree.
        self.serialize_f64(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> Res<'py> {
        if v.is_finite() {
            Ok(v.into_pyobject(self.py).map_err(PyErr::from)?.into_any())
        } else {
            // serde_json::to_value: a non-finite number is null.
            self.serialize_unit()
        }
    }
    fn serialize_char(self, v: char) -> Res<'py> {
        self.serialize_str(v.encode_utf8(&mut [0; 4]))
    }
    fn serialize_str(self, v: &str) -> Res<'py> {
        Ok(self.strings.get(v).into_any())
    }
    fn serialize_bytes(self, v: &[u8]) -> Res<'py> {
        // serde_json: a list of numbers.
        Ok(PyList::new(self.py, v)?.into_any())
    }
    fn serialize_none(self) -> Res<'py> {
        self.serialize_unit()
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Res<'py> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Res<'py> {
        Ok(self.py.None().into_bound(self.py))
    }
    fn serialize_unit_struct(self, _name: &'static str) -> Res<'py> {
        self.serialize_unit()
    }
    fn serialize_unit_variant(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
    ) -> Res<'py> {
        Ok(self.strings.key(variant).into_any())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _name: &'static str,
        value: &T,
    ) -> Res<'py> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
        value: &T,
    ) -> Res<'py> {
        let content = value.serialize(self)?;
        wrap(self.strings, Some(variant), content)
    }
    fn serialize_seq(self, len: Option<usize>) -> Result<SeqBuilder<'a, 'py>, SerError> {
        Ok(SeqBuilder {
            strings: self.strings,
            items: Vec::with_capacity(len.unwrap_or(0)),
            variant: None,
        })
    }
    fn serialize_tuple(self, len: usize) -> Result<SeqBuilder<'a, 'py>, SerError> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_struct(
        self,
        _name: &'static str,
        len: usize,
    ) -> Result<SeqBuilder<'a, 'py>, SerError> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_variant(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
        len: usize,
    ) -> Result<SeqBuilder<'a, 'py>, SerError> {
        let mut s = self.serialize_seq(Some(len))?;
        s.variant = Some(variant);
        Ok(s)
    }
    fn serialize_map(self, _len: Option<usize>) -> Result<MapBuilder<'a, 'py>, SerError> {
        Ok(MapBuilder::new(self.strings, None))
    }
    fn serialize_struct(
        self,
        _name: &'static str,
        _len: usize,
    ) -> Result<MapBuilder<'a, 'py>, SerError> {
        Ok(MapBuilder::new(self.strings, None))
    }
    fn serialize_struct_variant(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
        _len: usize,
    ) -> Result<MapBuilder<'a, 'py>, SerError> {
        Ok(MapBuilder::new(self.strings, Some(variant)))
    }
}

impl<'py> ser::SerializeSeq for SeqBuilder<'_, 'py> {
    type Ok = Bound<'py, PyAny>;
    type Error = SerError;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), SerError> {
        self.element(value)
    }
    fn end(self) -> Res<'py> {
        self.finish()
    }
}

impl<'py> ser::SerializeTuple for SeqBuilder<'_, 'py> {
    type Ok = Bound<'py, PyAny>;
    type Error = SerError;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), SerError> {
        self.element(value)
    }
    fn end(self) -> Res<'py> {
        self.finish()
    }
}

impl<'py> ser::SerializeTupleStruct for SeqBuilder<'_, 'py> {
    type Ok = Bound<'py, PyAny>;
    type Error = SerError;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), SerError> {
        self.element(value)
    }
    fn end(self) -> Res<'py> {
        self.finish()
    }
}

impl<'py> ser::SerializeTupleVariant for SeqBuilder<'_, 'py> {
    type Ok = Bound<'py, PyAny>;
    type Error = SerError;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), SerError> {
        self.element(value)
    }
    fn end(self) -> Res<'py> {
        self.finish()
    }
}

impl<'py> ser::SerializeMap for MapBuilder<'_, 'py> {
    type Ok = Bound<'py, PyAny>;
    type Error = SerError;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), SerError> {
        let k = to_python_with(self.strings, key)?;
        // serde_json: string keys as they are, integer (and bool) keys as their text.
        let k = if k.is_instance_of::<PyString>() {
            k
        } else if k.is_instance_of::<pyo3::types::PyInt>() {
            let text = if k.is_instance_of::<pyo3::types::PyBool>() {
                if k.is_truthy()? { "true" } else { "false" }.to_string()
            } else {
                k.str()?.to_string()
            };
            self.strings.get(&text).into_any()
        } else {
            return Err(SerError::Message("key must be a string".into()));
        };
        self.key = Some(k);
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), SerError> {
        let key = self
            .key
            .take()
            .ok_or_else(|| SerError::Message("map value without a key".into()))?;
        self.dict
            .set_item(key, to_python_with(self.strings, value)?)?;
        Ok(())
    }
    fn end(self) -> Res<'py> {
        self.finish()
    }
}

impl<'py> ser::SerializeStruct for MapBuilder<'_, 'py> {
    type Ok = Bound<'py, PyAny>;
    type Error = SerError;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), SerError> {
        self.field(key, value)
    }
    fn end(self) -> Res<'py> {
        self.finish()
    }
}

impl<'py> ser::SerializeStructVariant for MapBuilder<'_, 'py> {
    type Ok = Bound<'py, PyAny>;
    type Error = SerError;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), SerError> {
        self.field(key, value)
    }
    fn end(self) -> Res<'py> {
        self.finish()
    }
}
