//! [`CacheKey`]: an exact, cheaply built and compared description of what an expansion depends
//! on (a component's parameters, a model's coordinates and frames).
//!
//! A key is a sequence of 64-bit words: numbers by their bits (so `0.0` and `-0.0`, or two NaNs
//! with other payloads, are different keys: a hit must mean the same inputs bit for bit), text
//! and lists prefixed by their length (so that no two different sequences of parts encode
//! alike). Building one costs a few stores per number, where the `Debug` text it replaces cost
//! a float-to-decimal conversion per number.

use crate::coords::{CoordId, Coordinate};
use crate::frame_state::FrameId;
use nalgebra::{DMatrix, Matrix3, Vector3};
use nutate_core::{AppendageMode, ModalData, SpinIntegrals};
use nutate_kinematics::Axis;

/// An exact description of the inputs of an expansion (see the module documentation). Two keys
/// are equal only if they were built from the same parts, numbers compared by their bits.
///
/// ```
/// use nutate_lagrange::CacheKey;
/// let a = CacheKey::new("spring").with(&2.0).with(&[1.0, 0.0][..]);
/// assert_eq!(a, CacheKey::new("spring").with(&2.0).with(&[1.0, 0.0][..]));
/// assert_ne!(a, CacheKey::new("spring").with(&2.0).with(&[1.0, -0.0][..]));
/// assert_ne!(a, CacheKey::new("damper").with(&2.0).with(&[1.0, 0.0][..]));
/// ```
#[derive(Debug, Clone, Default, PartialEq, Eq, Hash)]
pub struct CacheKey(Vec<u64>);

impl CacheKey {
    /// A key starting with the name of the kind of thing it describes (e.g. the component
    /// type), so that keys of different kinds never compare equal.
    #[must_use]
    pub fn new(kind: &str) -> Self {
        let mut key = Self(Vec::with_capacity(32));
        kind.add_to(&mut key);
        key
    }

    /// The key with `part` appended.
    #[must_use]
    pub fn with<T: KeyPart + ?Sized>(mut self, part: &T) -> Self {
        part.add_to(&mut self);
        self
    }

    /// Appends `part`.
    pub fn push<T: KeyPart + ?Sized>(&mut self, part: &T) -> &mut Self {
        part.add_to(self);
        self
    }

    /// Appends one raw word.
    pub fn word(&mut self, w: u64) -> &mut Self {
        self.0.push(w);
        self
    }

    /// Number of words (a measure of the key's size).
    #[must_use]
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// Whether the key has no words (only the default key).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// A value that can be appended to a [`CacheKey`]: its encoding must determine the value (bit
/// for bit for numbers) and be self-delimiting (lengths before variable-size contents).
pub trait KeyPart {
    /// Appends this value's words to `key`.
    fn add_to(&self, key: &mut CacheKey);
}

impl KeyPart for f64 {
    fn add_to(&self, key: &mut CacheKey) {
        key.0.push(self.to_bits());
    }
}

impl KeyPart for u64 {
    fn add_to(&self, key: &mut CacheKey) {
        key.0.push(*self);
    }
}

impl KeyPart for usize {
    fn add_to(&self, key: &mut CacheKey) {
        key.0.push(*self as u64);
    }
}

impl KeyPart for bool {
    fn add_to(&self, key: &mut CacheKey) {
        key.0.push(u64::from(*self));
    }
}

impl KeyPart for str {
    fn add_to(&self, key: &mut CacheKey) {
        let bytes = self.as_bytes();
        key.0.push(bytes.len() as u64);
        key.0.extend(bytes.chunks(8).map(|c| {
            let mut w = [0u8; 8];
            w[..c.len()].copy_from_slice(c);
            u64::from_le_bytes(w)
        }));
    }
}

impl KeyPart for String {
    fn add_to(&self, key: &mut CacheKey) {
        self.as_str().add_to(key);
    }
}

impl KeyPart for CacheKey {
    fn add_to(&self, key: &mut CacheKey) {
        key.0.push(self.0.len() as u64);
        key.0.extend_from_slice(&self.0);
    }
}

impl<T: KeyPart> KeyPart for [T] {
    fn add_to(&self, key: &mut CacheKey) {
        key.0.push(self.len() as u64);
        for x in self {
            x.add_to(key);
        }
    }
}

impl<T: KeyPart> KeyPart for Vec<T> {
    fn add_to(&self, key: &mut CacheKey) {
        self.as_slice().add_to(key);
    }
}

impl<T: KeyPart, const N: usize> KeyPart for [T; N] {
    fn add_to(&self, key: &mut CacheKey) {
        // Fixed size: no length needed.
        for x in self {
            x.add_to(key);
        }
    }
}

impl<T: KeyPart> KeyPart for Option<T> {
    fn add_to(&self, key: &mut CacheKey) {
        match self {
            None => key.0.push(0),
            Some(x) => {
                key.0.push(1);
                x.add_to(key);
            }
        }
    }
}

impl<A: KeyPart, B: KeyPart> KeyPart for (A, B) {
    fn add_to(&self, key: &mut CacheKey) {
        self.0.add_to(key);
        self.1.add_to(key);
    }
}

impl<A: KeyPart, B: KeyPart, C: KeyPart> KeyPart for (A, B, C) {
    fn add_to(&self, key: &mut CacheKey) {
        self.0.add_to(key);
        self.1.add_to(key);
        self.2.add_to(key);
    }
}

impl<T: KeyPart + ?Sized> KeyPart for &T {
    fn add_to(&self, key: &mut CacheKey) {
        (**self).add_to(key);
    }
}

impl KeyPart for Vector3<f64> {
    fn add_to(&self, key: &mut CacheKey) {
        key.0.extend(self.iter().map(|x| x.to_bits()));
    }
}

impl KeyPart for Matrix3<f64> {
    fn add_to(&self, key: &mut CacheKey) {
        key.0.extend(self.iter().map(|x| x.to_bits()));
    }
}

impl KeyPart for DMatrix<f64> {
    fn add_to(&self, key: &mut CacheKey) {
        key.0.push(self.nrows() as u64);
        key.0.push(self.ncols() as u64);
        key.0.extend(self.iter().map(|x| x.to_bits()));
    }
}

impl KeyPart for CoordId {
    fn add_to(&self, key: &mut CacheKey) {
        self.0.add_to(key);
    }
}

impl KeyPart for FrameId {
    fn add_to(&self, key: &mut CacheKey) {
        self.0.add_to(key);
    }
}

impl KeyPart for Axis {
    fn add_to(&self, key: &mut CacheKey) {
        key.0.push(match self {
            Axis::One => 1,
            Axis::Two => 2,
            Axis::Three => 3,
        });
    }
}

impl KeyPart for Coordinate {
    fn add_to(&self, key: &mut CacheKey) {
        let Coordinate {
            name,
            group,
            nominal,
        } = self;
        key.push(name).push(group).push(nominal);
    }
}

impl KeyPart for AppendageMode {
    fn add_to(&self, key: &mut CacheKey) {
        let Self {
            name,
            frequency,
            modal_mass,
            momentum,
            angular_momentum,
        } = self;
        key.push(name)
            .push(frequency)
            .push(modal_mass)
            .push(momentum)
            .push(angular_momentum);
    }
}

impl KeyPart for SpinIntegrals {
    fn add_to(&self, key: &mut CacheKey) {
        let Self {
            shape_moments,
            shape_products,
        } = self;
        key.push(shape_moments).push(shape_products);
    }
}

impl KeyPart for ModalData {
    fn add_to(&self, key: &mut CacheKey) {
        let Self {
            mass,
            first_moment,
            inertia,
            modes,
            spin_integrals,
        } = self;
        key.push(mass)
            .push(first_moment)
            .push(inertia)
            .push(modes)
            .push(spin_integrals);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Parts that print alike or sit at other boundaries give other keys.
    #[test]
    fn different_parts_give_different_keys() {
        let k = |parts: &[&str]| {
            let mut key = CacheKey::new("t");
            for p in parts {
                key.push(*p);
            }
            key
        };
        assert_ne!(k(&["ab", "c"]), k(&["a", "bc"]));
        assert_ne!(k(&["abcdefgh"]), k(&["abcdefgh", ""]));
        assert_eq!(k(&["x", "y"]), k(&["x", "y"]));
        let f = |x: f64| CacheKey::new("f").with(&x);
        assert_ne!(f(0.0), f(-0.0));
        assert_eq!(f(f64::NAN), f(f64::NAN));
        assert_ne!(f(1.0), f(1.0 + f64::EPSILON));
        let v = |x: Vec<f64>, y: Vec<f64>| CacheKey::new("v").with(&x).with(&y);
        assert_ne!(v(vec![1.0], vec![]), v(vec![], vec![1.0]));
        assert_ne!(
            CacheKey::new("o").with(&None::<f64>),
            CacheKey::new("o").with(&Some(0.0))
        );
    }
}
