//! The Python strings of one conversion, each made once.
//!
//! A result repeats a few short strings many times: struct field names (`"re"`, `"value"`,
//! ...), coordinate and group names (`"alpha1"`, `"nutation"`, ...). Making a new Python
//! string for each occurrence costs an allocation, a UTF-8 decode and, as a dict key, a
//! SipHash of its bytes; handing out the same (immutable) object again costs a reference
//! count, and its hash is computed once and kept by the object. The dicts and lists built
//! are equal to those built with fresh strings.
//!
//! The look-up must cost less than what it saves (a new Python string of a short name is a
//! few hundred instructions), so it is a direct-mapped table, as a CPU cache is: a name has
//! one slot, found from its address (a field name, `&'static str`) or from an FNV-1a hash
//! of its bytes (other text); a slot holding another name is overwritten. A miss costs a
//! new string, as without the table; no look-up costs a general hash map's probing.

use pyo3::prelude::*;
use pyo3::types::PyString;
use std::cell::RefCell;

/// Slots per table (a power of two): more than the distinct names of a typical result.
const SLOTS: usize = 64;

/// The slot of a 64-bit hash: its top bits after a Fibonacci-hashing multiply (Knuth, TAOCP
/// vol. 3, §6.4), which spreads nearby addresses.
fn slot(h: u64) -> usize {
    (h.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> (64 - SLOTS.trailing_zeros())) as usize
}

/// FNV-1a, 64-bit (Fowler–Noll–Vo; IETF draft-eastlake-fnv): a fast hash of short text.
fn fnv1a(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// A field name's slot: its address and length, and its string.
type KeySlot<'py> = Option<(usize, usize, Bound<'py, PyString>)>;

/// A text's slot: the text and its string.
type TextSlot<'py> = Option<(Box<str>, Bound<'py, PyString>)>;

/// The strings made so far in one conversion (dropped with it: no state outlives a call).
pub(crate) struct Strings<'py> {
    py: Python<'py>,
    /// Field names, by address.
    keys: RefCell<Vec<KeySlot<'py>>>,
    /// Other text, by content.
    text: RefCell<Vec<TextSlot<'py>>>,
}

impl<'py> Strings<'py> {
    /// An empty set of strings.
    pub(crate) fn new(py: Python<'py>) -> Self {
        Self {
            py,
            keys: RefCell::new(vec![None; SLOTS]),
            text: RefCell::new(vec![None; SLOTS]),
        }
    }

    /// The interpreter token.
    pub(crate) fn py(&self) -> Python<'py> {
        self.py
    }

    /// The field name `s` as a Python string: the one made earlier in this conversion for
    /// the same `&'static str` if its slot still holds it, else a new one.
    pub(crate) fn key(&self, s: &'static str) -> Bound<'py, PyString> {
        let (addr, len) = (s.as_ptr() as usize, s.len());
        let mut keys = self.keys.borrow_mut();
        let entry = &mut keys[slot(addr as u64)];
        match entry {
            Some((a, l, p)) if *a == addr && *l == len => p.clone(),
            _ => {
                let p = PyString::new(self.py, s);
                *entry = Some((addr, len, p.clone()));
                p
            }
        }
    }

    /// `s` as a Python string: the one made earlier in this conversion if its slot still
    /// holds it, else a new one.
    pub(crate) fn get(&self, s: &str) -> Bound<'py, PyString> {
        let mut text = self.text.borrow_mut();
        let entry = &mut text[slot(fnv1a(s))];
        match entry {
            Some((t, p)) if **t == *s => p.clone(),
            _ => {
                let p = PyString::new(self.py, s);
                *entry = Some((s.into(), p.clone()));
                p
            }
        }
    }
}
