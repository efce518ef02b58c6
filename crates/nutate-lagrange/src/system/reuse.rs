//! Linearization that reuses recorded expansions ([`ExpansionCache`]).

use super::{Expansion, System};
use crate::cache::ExpansionCache;
use crate::error::LagrangeError;
use crate::linear::LinearSystem;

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
            Some(mut expand) => {
                let lin = self.linearize_by(&mut expand)?;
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
        cache.select(&model);
        let keys: Vec<Option<String>> = self.components.iter().map(|c| c.cache_key()).collect();
        Some(move |t| self.expand_reusing(t, cache, &keys))
    }

    /// A description of the coordinates, frames and instants (everything a component's
    /// contribution depends on besides the component); `None` if a frame has an undescribed
    /// custom angle.
    fn model_key(&self) -> Option<String> {
        let described = self
            .frames
            .iter()
            .all(|f| f.rotations.iter().all(|(_, a)| a.is_described()));
        described.then(|| {
            format!(
                "{:?}|{:?}|{}|{}",
                self.registry, self.frames, self.reference_time, self.time_samples
            )
        })
    }

    /// [`expand`](Self::expand) with the frames and the recorded contributions of unchanged
    /// components taken from `cache`.
    fn expand_reusing(
        &self,
        t: f64,
        cache: &mut ExpansionCache,
        keys: &[Option<String>],
    ) -> Result<Expansion, LagrangeError> {
        let names = self.frame_names();
        let slot = cache.slot(t, self.components.len(), || self.frame_states(t))?;
        let ctx = self.context(t, &slot.states, &names);
        let mut total = self.empty_total();
        let mut reused = 0;
        for ((c, key), recorded) in self.components.iter().zip(keys).zip(&mut slot.parts) {
            match (recorded.as_ref(), key) {
                (Some((k, part)), Some(key)) if k == key => {
                    total.absorb(part);
                    reused += 1;
                }
                _ => {
                    let part = self.contribution(c.as_ref(), &ctx)?;
                    total.absorb(&part);
                    *recorded = key.clone().map(|k| (k, part));
                }
            }
        }
        cache.tally(reused, self.components.len() - reused);
        Ok(self.close(t, total))
    }
}
