//! Linearization that reuses recorded expansions ([`ExpansionCache`]).

use super::ExpansionCache;
use super::{Expansion, System};
use crate::component::{Context, Contribution};
use crate::error::LagrangeError;
use crate::key::CacheKey;
use crate::linear::LinearSystem;
use crate::series::Series;

impl System {
    /// [`linearize`](Self::linearize) taking from `cache` the expansions of every component
    /// whose [`cache_key`](crate::Component::cache_key) is unchanged since an earlier call with
    /// the same cache on a model with the same coordinates and frames, and recording the rest.
    /// The result is bit-for-bit that of [`linearize`](Self::linearize): the same
    /// contributions are summed in the same order.
    ///
    /// A model with a frame whose angle is [`Angle::Custom`](crate::Angle::Custom) (no
    /// description) is linearized without the cache.
    ///
    /// ```
    /// use nutate_lagrange::{ExpansionCache, example::DualSpinExample};
    /// let mut cache = ExpansionCache::new();
    /// let mut ex = DualSpinExample::default();
    /// let first = ex.build().unwrap().linearize_reusing(&mut cache).unwrap();
    /// ex.damper_coefficient *= 2.0; // only the damper changes
    /// let second = ex.build().unwrap().linearize_reusing(&mut cache).unwrap();
    /// assert_eq!(second, ex.build().unwrap().linearize().unwrap());
    /// assert!(cache.reused() > cache.expanded() / 2);
    /// # let _ = first;
    /// ```
    ///
    /// # Errors
    /// As [`linearize`](Self::linearize).
    pub fn linearize_reusing(
        &self,
        cache: &mut ExpansionCache,
    ) -> Result<LinearSystem, LagrangeError> {
        match self.recorded(cache) {
            Some(expand) => {
                let lin = self.linearize_by(&mut self.once(expand))?;
                self.checked(lin)
            }
            None => self.linearize(),
        }
    }

    /// Expansions through `cache`, or `None` for a model that cannot be recorded.
    pub(super) fn recorded<'a>(
        &'a self,
        cache: &'a mut ExpansionCache,
    ) -> Option<impl FnMut(f64) -> Result<Expansion, LagrangeError> + 'a> {
        let model = self.model_key()?;
        cache.select(model);
        let keys: Vec<Option<CacheKey>> = self.components.iter().map(|c| c.cache_key()).collect();
        Some(move |t| self.expand_reusing(t, cache, &keys))
    }

    /// A description of the coordinates, frames and instants (everything a component's
    /// contribution depends on besides the component); `None` if a frame has an undescribed
    /// custom angle.
    pub(super) fn model_key(&self) -> Option<CacheKey> {
        let described = self
            .frames
            .iter()
            .all(|f| f.rotations.iter().all(|(_, a)| a.is_described()));
        described.then(|| {
            CacheKey::new("System")
                .with(self.registry.coordinates())
                .with(&self.frames)
                .with(&self.reference_time)
                .with(&self.time_samples)
        })
    }

    /// [`expand`](Self::expand) with the frames and the recorded contributions of unchanged
    /// components taken from `cache`.
    fn expand_reusing(
        &self,
        t: f64,
        cache: &mut ExpansionCache,
        keys: &[Option<CacheKey>],
    ) -> Result<Expansion, LagrangeError> {
        let n = self.components.len();
        let slot = cache.slot(t, n, || self.frame_states(t))?;
        let pool = Series::thread_pool();
        let ctx = Context {
            shared: Some(&slot.shared),
            ..self.context(t, &slot.states, pool.as_ref())
        };
        let unchanged = |(key, recorded): (
            &Option<CacheKey>,
            &Option<(CacheKey, Contribution)>,
        )| matches!((recorded, key), (Some((k, _)), Some(key)) if k == key);
        // Components before the first changed one contribute what they did when the prefix
        // was recorded: their running total is taken as it was summed then.
        let first_changed = keys
            .iter()
            .zip(&slot.parts)
            .position(|p| !unchanged(p))
            .unwrap_or(n);
        let (mut total, start) = match slot.prefix.take() {
            Some((k, p)) if k <= first_changed => (p, k),
            _ => (self.empty_total(), 0),
        };
        let mut expanded = 0;
        for (i, ((c, key), recorded)) in self
            .components
            .iter()
            .zip(keys)
            .zip(&mut slot.parts)
            .enumerate()
            .skip(start)
        {
            if i == first_changed && i > 0 {
                slot.prefix = Some((i, total.clone()));
            }
            match (recorded.as_ref(), key) {
                (Some((k, part)), Some(key)) if k == key => total.absorb(part),
                _ => {
                    let part = self.contribution(c.as_ref(), &ctx)?;
                    total.absorb(&part);
                    *recorded = key.clone().map(|k| (k, part));
                    expanded += 1;
                }
            }
        }
        if first_changed == n && n > 0 {
            slot.prefix = Some((n, total.clone()));
        }
        cache.tally(n - expanded, expanded);
        Ok(self.close(t, total))
    }
}
