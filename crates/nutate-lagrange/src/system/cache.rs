//! [`ExpansionCache`]: reuse the expansions of the parts of a model that did not change when
//! the model is rebuilt for the next point of a sweep or a boundary search.
//!
//! Deriving the linear equations is the expensive step of the component builder: every
//! component's energies are expanded to second order at up to fifteen instants (the reference
//! time, the time differences of the explicit-time terms and the time-independence samples).
//! A sweep over one parameter (a damper coefficient, a rotor inertia) changes one or two
//! components and leaves the frame chain and the other components as they were. The cache
//! records, per instant, the frame states and each component's contribution together with a
//! complete description of what produced it (the model's coordinates and frames, the
//! component's [`cache_key`](crate::Component::cache_key)); a rebuilt model expands only the
//! components whose description changed and sums the rest from the record, in the same order,
//! so that its equations are bit-for-bit those of a fresh build. The cache also keeps the
//! linear maps of a few model structures for
//! [`System::linearize_affine`](crate::System::linearize_affine), which sums them instead of
//! expanding when only coefficients a model is linear in changed (docs/lagrange.md §9.7).

use super::AffineRecord;
use crate::component::Contribution;
use crate::frame_state::FrameState;
use crate::key::CacheKey;
use crate::shared::Shared;

/// Recorded expansions of one model topology (see the module documentation). Create one per
/// sweep and pass it to [`System::linearize_reusing`](crate::System::linearize_reusing) for
/// every point; a model with other coordinates or frames (e.g. another spin rate) replaces the
/// record.
#[derive(Debug, Default)]
pub struct ExpansionCache {
    /// The description of the coordinates and frames the record belongs to.
    model: Option<CacheKey>,
    slots: Vec<Slot>,
    reused: usize,
    expanded: usize,
    /// The linear maps of the last few model structures ([`System::linearize_affine`](crate::System::linearize_affine)),
    /// the most recently recorded last.
    affine: Vec<AffineRecord>,
    re_evaluated: usize,
}

/// Model structures whose linear maps a cache keeps (a sweep over spin rates and inertia
/// ratios alternates between a few).
const AFFINE_RECORDS: usize = 4;

impl core::fmt::Debug for AffineRecord {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("AffineRecord")
            .field("key words", &self.key.len())
            .finish_non_exhaustive()
    }
}

/// The record of one instant.
#[derive(Debug)]
pub(crate) struct Slot {
    /// The instant (s), by its bits: instants are recomputed exactly from the same settings.
    time_bits: u64,
    /// The frames at that instant.
    pub(crate) states: Vec<FrameState>,
    /// Per component: its key and its contribution (`None`: not recorded).
    pub(crate) parts: Vec<Option<(CacheKey, Contribution)>>,
    /// `(k, S)`: the running total S of the first k recorded parts, summed in order from the
    /// empty total (what a rebuild in which they are unchanged starts from).
    pub(crate) prefix: Option<(usize, Contribution)>,
    /// The values components shared at this instant ([`Context::shared`](crate::Context::shared)).
    pub(crate) shared: Shared,
}

impl ExpansionCache {
    /// An empty cache.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Component expansions taken from the record so far.
    #[must_use]
    pub fn reused(&self) -> usize {
        self.reused
    }

    /// Component expansions computed so far.
    #[must_use]
    pub fn expanded(&self) -> usize {
        self.expanded
    }

    /// Linearizations summed from recorded linear maps so far
    /// ([`System::linearize_affine`](crate::System::linearize_affine)).
    #[must_use]
    pub fn re_evaluated(&self) -> usize {
        self.re_evaluated
    }

    /// Forgets the record and the linear maps (the counters are kept).
    pub fn clear(&mut self) {
        self.model = None;
        self.slots.clear();
        self.affine.clear();
    }

    /// The linear maps recorded for the structure `key`.
    pub(crate) fn affine_record(&self, key: &CacheKey) -> Option<&AffineRecord> {
        self.affine.iter().rev().find(|r| &r.key == key)
    }

    /// Keeps `record`, forgetting the oldest beyond [`AFFINE_RECORDS`].
    pub(crate) fn put_affine_record(&mut self, record: AffineRecord) {
        if self.affine.len() >= AFFINE_RECORDS {
            self.affine.remove(0);
        }
        self.affine.push(record);
    }

    /// Counts a linearization summed from linear maps.
    pub(crate) fn count_re_evaluation(&mut self) {
        self.re_evaluated += 1;
    }

    /// Keeps the record if it belongs to `model`, forgets it otherwise.
    pub(crate) fn select(&mut self, model: CacheKey) {
        if self.model.as_ref() != Some(&model) {
            self.slots.clear();
            self.model = Some(model);
        }
    }

    /// The record of instant `t`, created with the frame states `states()` if missing.
    pub(crate) fn slot<E>(
        &mut self,
        t: f64,
        components: usize,
        states: impl FnOnce() -> Result<Vec<FrameState>, E>,
    ) -> Result<&mut Slot, E> {
        let bits = t.to_bits();
        let k = match self.slots.iter().position(|s| s.time_bits == bits) {
            Some(k) => k,
            None => {
                self.slots.push(Slot {
                    time_bits: bits,
                    states: states()?,
                    parts: Vec::new(),
                    prefix: None,
                    shared: Shared::default(),
                });
                self.slots.len() - 1
            }
        };
        let slot = &mut self.slots[k];
        slot.parts.resize_with(components, || None);
        Ok(slot)
    }

    /// Counts component expansions, reused and computed.
    pub(crate) fn tally(&mut self, reused: usize, expanded: usize) {
        self.reused += reused;
        self.expanded += expanded;
    }
}
