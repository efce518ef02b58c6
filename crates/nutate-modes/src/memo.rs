//! The last results of the array's two expensive pure functions, its validation
//! ([`ArrayConfig::validate`], whose critical-tension search is the cost) and a wing's modes
//! ([`Wing::new`](crate::Wing::new)), kept by the exact bits of their inputs.
//!
//! A sweep or a boundary search of a spacecraft description rebuilds and validates the whole
//! description at every point, also when the point changes nothing of an array: a damper
//! coefficient, a rotor speed. Both wings of a mirror-image pair and both validations of a
//! point (the configuration's and the builder's) ask again for the same array. The answer is
//! a pure function of the array's fields, so a repeated question gets a copy of the answer
//! computed first, bit for bit the same.

use crate::config::ArrayConfig;
use std::sync::{Mutex, PoisonError};

/// Answers kept per function: a few arrays are in play at a time (the wings of one
/// spacecraft, the few values a sweep steps through).
const KEPT: usize = 8;

/// The last [`KEPT`] answers of one function, by the bits of its inputs.
pub(crate) struct Memo<V>(Mutex<Vec<(Vec<u64>, V)>>);

impl<V: Clone> Memo<V> {
    /// An empty memo.
    pub(crate) const fn new() -> Self {
        Self(Mutex::new(Vec::new()))
    }

    /// The answer recorded for `key`, or `compute()` recorded under it. The lock is not held
    /// while computing, so two threads may compute the same answer once each.
    pub(crate) fn get_or(&self, key: Vec<u64>, compute: impl FnOnce() -> V) -> V {
        let lock = || self.0.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some((_, v)) = lock().iter().find(|(k, _)| *k == key) {
            return v.clone();
        }
        let v = compute();
        let mut kept = lock();
        if !kept.iter().any(|(k, _)| *k == key) {
            if kept.len() >= KEPT {
                kept.remove(0);
            }
            kept.push((key, v.clone()));
        }
        v
    }
}

impl ArrayConfig {
    /// Every field's exact bits, in declaration order (`every_field_changes_the_key` fails
    /// when a field of the configuration is missing here).
    pub(crate) fn bits(&self) -> Vec<u64> {
        let counts = [self.bending_modes, self.twisting_modes, self.lateral_modes];
        self.real_parameters()
            .into_iter()
            .map(f64::to_bits)
            .chain([self.tip_connection as u64])
            .chain(counts.into_iter().map(|n| n as u64))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::Memo;
    use crate::config::ArrayConfig;

    #[test]
    fn a_repeated_key_is_answered_from_the_record() {
        let memo = Memo::new();
        let mut calls = 0;
        let mut ask = |key: Vec<u64>| {
            memo.get_or(key, || {
                calls += 1;
                75_u32
            })
        };
        for _ in 0..3 {
            assert_eq!(ask(vec![1, 2]), 75);
        }
        // Beyond KEPT keys the oldest goes and is computed again.
        for k in 0..super::KEPT as u64 {
            ask(vec![10 + k]);
        }
        assert_eq!(ask(vec![1, 2]), 75);
        assert_eq!(calls, 1 + super::KEPT + 1);
    }

    /// The recorded answers are the computed ones: a wing and a validation asked for twice
    /// equal their computation afresh, an invalid array's errors included.
    #[test]
    fn recorded_answers_are_the_computed_ones() {
        let a = ArrayConfig::default();
        let first = crate::Wing::new(&a, [2, 1, 1]).unwrap();
        let again = crate::Wing::new(&a, [2, 1, 1]).unwrap();
        let fresh = crate::Wing::compute(&a, [2, 1, 1]).unwrap();
        assert_eq!(first, fresh);
        assert_eq!(again, fresh);
        let mut taut = a.clone();
        taut.tension_per_width *= 1e3;
        assert!(!taut.validate().is_empty());
        assert_eq!(taut.validate(), taut.validate_afresh());
        assert_eq!(
            crate::Wing::new(&taut, [1, 1, 1]),
            crate::Wing::compute(&taut, [1, 1, 1])
        );
    }

    #[test]
    fn every_field_changes_the_key() {
        let a = ArrayConfig::default();
        let mut variants = Vec::new();
        for k in 0..14 {
            let mut b = a.clone();
            match k {
                0 => b.length *= 1.5,
                1 => b.width *= 1.5,
                2 => b.boom_line_density *= 1.5,
                3 => b.boom_bending_stiffness *= 1.5,
                4 => b.blanket_areal_density *= 1.5,
                5 => b.tension_per_width *= 1.5,
                6 => b.blanket_shear_stiffness *= 1.5,
                7 => b.tip_mass += 1.0,
                8 => b.tip_roll_inertia += 1.0,
                9 => b.tip_pitch_inertia += 1.0,
                10 => b.tip_connection = crate::config::TipConnection::Pinned,
                11 => b.bending_modes += 1,
                12 => b.twisting_modes += 1,
                _ => b.lateral_modes += 1,
            }
            assert_ne!(b.bits(), a.bits(), "field {k}");
            variants.push(b.bits());
        }
        variants.sort();
        variants.dedup();
        assert_eq!(variants.len(), 14);
        // A field added to the configuration must be added to the key (and above).
        let fields = serde_json::to_value(&a).unwrap().as_object().unwrap().len();
        assert_eq!((fields, a.bits().len()), (14, 14));
    }
}
