//! [`Shared`]: the values components share between rebuilds at one instant
//! ([`Context::shared`](crate::Context::shared)), kept in an [`ExpansionCache`](crate::ExpansionCache)'s
//! record of that instant. A module of its own so that the context (which reads them) and the
//! cache (which keeps them) both depend on it, not on each other.

use crate::key::CacheKey;
use core::any::Any;
use core::cell::RefCell;

/// Values recorded by [`Context::shared`](crate::Context::shared) at one instant, by key.
#[derive(Default)]
pub(crate) struct Shared(RefCell<Vec<(CacheKey, Box<dyn Any>)>>);

/// Shared values kept per instant: a model has a few components that share parts; beyond
/// that (keys that change with every point) the oldest go.
const SHARED_KEPT: usize = 32;

impl Shared {
    /// A copy of the value recorded under `key`, if it is a `T`.
    pub(crate) fn get<T: Clone + 'static>(&self, key: &CacheKey) -> Option<T> {
        let values = self.0.borrow();
        let (_, v) = values.iter().find(|(k, _)| k == key)?;
        v.downcast_ref::<T>().cloned()
    }

    /// Records `value` under `key` (replacing a value of another type under the same key).
    pub(crate) fn put<T: 'static>(&self, key: CacheKey, value: T) {
        let mut values = self.0.borrow_mut();
        values.retain(|(k, _)| *k != key);
        if values.len() >= SHARED_KEPT {
            values.remove(0);
        }
        values.push((key, Box::new(value)));
    }
}

impl core::fmt::Debug for Shared {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let n = self.0.try_borrow().map_or(0, |v| v.len());
        write!(f, "Shared({n} values)")
    }
}
