//! Re-evaluation from recorded linear maps ([`System::linearize_affine`], docs/lagrange.md
//! §9.7).
//!
//! Everything from the expansions' totals to the linear equations is linear in the totals:
//! Lagrange's blocks, the explicit-time differences and the energies (the mass-centre
//! correction is not, but it depends only on masses, which no linear coefficient carries).
//! A model whose components contribute `fixed + Σ_k p_k · unit_k` in their linear
//! coefficients p ([`Component::linear_coefficients`]) therefore has equations
//! `F + Σ_k p_k U_k`, with F read off the expansions of the fixed parts and U_k off those of
//! the units. They are recorded once per structure; a point is their sum, and the checks of
//! a fresh linearization (time independence, M positive definite, nominal residual) are run on
//! that sum.

use super::ExpansionCache;
use super::extract::{Energies, MomentumParts, Raw, energies, extract};
use super::{
    Expansion, System, add_explicit_time_terms, check_mass, compare_in_time, explicit_time_rates,
};
use crate::component::{Component, Contribution, Part};
use crate::error::LagrangeError;
use crate::key::CacheKey;
use crate::linear::LinearSystem;
use crate::series::Series;
use nutate_core::max_abs;

/// What a linearization reads at one instant: Lagrange's blocks, the explicit time derivatives
/// of the momentum parts (Richardson differences, not yet cleaned of noise) and the momentum
/// parts themselves (whose size sets the noise floor).
#[derive(Clone)]
struct Terms {
    raw: Raw,
    rate: MomentumParts,
    parts: MomentumParts,
}

/// The terms of one piece of the model (the fixed parts, or one unit) at the reference time
/// and at each sample time, and its energies at the reference time.
#[derive(Clone)]
struct Piece {
    reference: Terms,
    samples: Vec<Terms>,
    energies: Energies,
}

impl Piece {
    /// Every number of the piece, as slices in a fixed order.
    fn fields(&self) -> Vec<&[f64]> {
        let mut out = Vec::with_capacity(42);
        for t in core::iter::once(&self.reference).chain(&self.samples) {
            out.extend(t.raw.fields());
            out.extend(t.rate.fields());
            out.extend(t.parts.fields());
        }
        out.extend(self.energies.fields());
        out
    }

    /// [`fields`](Self::fields), mutable.
    fn fields_mut(&mut self) -> Vec<&mut [f64]> {
        let mut out = Vec::with_capacity(42);
        for t in core::iter::once(&mut self.reference).chain(&mut self.samples) {
            out.extend(t.raw.fields_mut());
            out.extend(t.rate.fields_mut());
            out.extend(t.parts.fields_mut());
        }
        out.extend(self.energies.fields_mut());
        out
    }
}

/// A unit's piece by its non-zero numbers: a unit touches the few coordinates its coefficient
/// acts on, so adding it entry by entry costs a fraction of a dense sum.
struct SparsePiece {
    /// (field, index, value) in the order of [`Piece::fields`].
    entries: Vec<(u32, u32, f64)>,
}

impl SparsePiece {
    fn of(piece: &Piece) -> Self {
        let mut entries = Vec::new();
        for (f, x) in piece.fields().into_iter().enumerate() {
            for (i, &v) in x.iter().enumerate() {
                if v != 0.0 {
                    entries.push((f as u32, i as u32, v));
                }
            }
        }
        Self { entries }
    }

    /// `sum += k·self`.
    fn add_to(&self, sum: &mut Piece, k: f64) {
        let mut fields = sum.fields_mut();
        for &(f, i, v) in &self.entries {
            fields[f as usize][i as usize] += k * v;
        }
    }
}

/// The linear maps of one model structure: the fixed pieces and, per component with linear
/// coefficients (by index), one piece per coefficient.
struct Maps {
    fixed: Piece,
    units: Vec<(usize, Vec<SparsePiece>)>,
}

/// The record of one model structure ([`ExpansionCache`] keeps a few).
pub(crate) struct AffineRecord {
    /// The model's coordinates and frames, and each component's structure (its
    /// [`LinearCoefficients::structure`](crate::LinearCoefficients) or, without linear
    /// coefficients, its whole cache key).
    pub(crate) key: CacheKey,
    /// `None` when the sum did not reproduce the linearization at the recording point (a
    /// component that does not keep its promise): that structure is then linearized through
    /// the expansion record.
    maps: Option<Maps>,
}

/// The five instants of one extracted instant t: t, t + h, t − h, t + h/2, t − h/2.
const STENCIL: usize = 5;

impl System {
    /// [`linearize`](Self::linearize) of a model rebuilt for another point of a sweep or a
    /// boundary, re-evaluated from linear maps recorded in `cache` when its components changed
    /// only in coefficients they are linear in ([`Component::linear_coefficients`]: moments
    /// of inertia, spring stiffnesses, damping coefficients): the equations are then a sum of
    /// recorded matrices, `F + Σ_k p_k U_k`, with no expansion at all. The maps are recorded
    /// at the first point of each structure (coordinates, frames and everything but those
    /// coefficients), and checked there against the expansion-level linearization
    /// ([`linearize_reusing`](Self::linearize_reusing)); a structure whose sum does not
    /// reproduce it to the check tolerance is linearized that way at every point. The checks
    /// of [`linearize`](Self::linearize) are run on every sum.
    ///
    /// The result equals a fresh build's to rounding (the same sums in another order), not
    /// bit for bit, and depends only on the model: not on which points were visited before.
    ///
    /// ```
    /// use nutate_lagrange::{ExpansionCache, example::DualSpinExample};
    /// let mut cache = ExpansionCache::new();
    /// let mut ex = DualSpinExample::default();
    /// ex.build().unwrap().linearize_affine(&mut cache).unwrap();
    /// ex.damper_coefficient *= 2.0;
    /// ex.rotor_inertia = [340.0, 450.0];
    /// let sum = ex.build().unwrap().linearize_affine(&mut cache).unwrap();
    /// let fresh = ex.build().unwrap().linearize().unwrap();
    /// assert!((&sum.damping - &fresh.damping).amax() <= 1e-12 * fresh.damping.amax());
    /// assert_eq!(cache.re_evaluated(), 2);
    /// ```
    ///
    /// # Errors
    /// As [`linearize`](Self::linearize).
    pub fn linearize_affine(
        &self,
        cache: &mut ExpansionCache,
    ) -> Result<LinearSystem, LagrangeError> {
        let Some((key, values)) = self.affine_key() else {
            return self.linearize_reusing(cache);
        };
        if let Some(record) = cache.affine_record(&key) {
            return match &record.maps {
                Some(maps) => {
                    let lin = self.evaluate(maps, &values);
                    cache.count_re_evaluation();
                    lin
                }
                None => self.linearize_reusing(cache),
            };
        }
        let lin = self.linearize_reusing(cache)?;
        let maps = self.record_maps(cache, &values)?;
        let (maps, result) = match self.evaluate(&maps, &values) {
            Ok(sum) if self.agrees(&sum, &lin) => {
                cache.count_re_evaluation();
                (Some(maps), sum)
            }
            _ => (None, lin),
        };
        cache.put_affine_record(AffineRecord { key, maps });
        Ok(result)
    }

    /// The structure key and each component's linear coefficients (empty without); `None`
    /// if no component has linear coefficients or one cannot be described.
    fn affine_key(&self) -> Option<(CacheKey, Vec<Vec<f64>>)> {
        let mut key = CacheKey::new("affine structure").with(&self.model_key()?);
        let mut values = Vec::with_capacity(self.components.len());
        for c in &self.components {
            match c.linear_coefficients() {
                Some(l) => {
                    key.push(&true).push(&l.structure).push(&l.values.len());
                    values.push(l.values);
                }
                None => {
                    key.push(&false).push(&c.cache_key()?);
                    values.push(Vec::new());
                }
            }
        }
        values
            .iter()
            .any(|v| !v.is_empty())
            .then_some((key, values))
    }

    /// The linear maps of this model's structure: the fixed pieces (every component without
    /// linear coefficients whole, the others' fixed parts, the mass-centre correction and
    /// gravity) and every unit, at every instant a linearization may read; `values` are the
    /// components' linear coefficients (of [`affine_key`](Self::affine_key)), read for their
    /// number only. The frames and the
    /// contributions of components without linear coefficients come from `cache`'s record of
    /// the linearization just made (the same numbers a fresh expansion gives).
    fn record_maps(
        &self,
        cache: &mut ExpansionCache,
        values: &[Vec<f64>],
    ) -> Result<Maps, LagrangeError> {
        let h = self.time_step();
        let n = self.components.len();
        let times: Vec<f64> = core::iter::once(self.reference_time)
            .chain(self.sample_times())
            .flat_map(|t| [t, t + h, t - h, t + 0.5 * h, t - 0.5 * h])
            .collect();
        let counts: Vec<usize> = values.iter().map(Vec::len).collect();
        let keys: Vec<Option<CacheKey>> = self.components.iter().map(|c| c.cache_key()).collect();
        let pool = Series::thread_pool();
        let mut fixed = Vec::with_capacity(times.len());
        let mut units: Vec<Vec<Vec<Expansion>>> = counts
            .iter()
            .map(|&m| vec![Vec::with_capacity(times.len()); m])
            .collect();
        for &t in &times {
            let slot = cache.slot(t, n, || self.frame_states(t))?;
            let ctx = self.context(t, &slot.states, pool.as_ref());
            let mut total = self.empty_total();
            for (i, c) in self.components.iter().enumerate() {
                let recorded = match (&slot.parts[i], &keys[i]) {
                    (Some((k, part)), Some(key)) if counts[i] == 0 && k == key => Some(part),
                    _ => None,
                };
                match recorded {
                    Some(part) => total.absorb(part),
                    None => {
                        let part = (counts[i] > 0).then_some(Part::Fixed);
                        total.absorb(&self.contribution_part(c.as_ref(), part, &ctx)?);
                    }
                }
                for (k, unit) in units[i].iter_mut().enumerate() {
                    let total = self.contribution_part(c.as_ref(), Some(Part::Unit(k)), &ctx)?;
                    unit.push(Expansion { time: t, total });
                }
            }
            fixed.push(self.close(t, total));
        }
        let fixed = self.piece(&fixed)?;
        let units = units
            .into_iter()
            .enumerate()
            .filter(|(_, u)| !u.is_empty())
            .map(|(i, u)| {
                let pieces = u
                    .iter()
                    .map(|e| self.piece(e).map(|p| SparsePiece::of(&p)))
                    .collect::<Result<Vec<_>, _>>()?;
                Ok((i, pieces))
            })
            .collect::<Result<Vec<_>, LagrangeError>>()?;
        Ok(Maps { fixed, units })
    }

    /// One piece's terms from its expansions at the recorded times (five per extracted
    /// instant, [`STENCIL`]).
    fn piece(&self, expansions: &[Expansion]) -> Result<Piece, LagrangeError> {
        let n = self.registry.len();
        let h = self.time_step();
        let mut instants = expansions.chunks(STENCIL).map(|e| {
            let (rate, mut parts) =
                explicit_time_rates(n, h, [&e[1].total, &e[2].total, &e[3].total, &e[4].total]);
            parts.refill(&e[0].total);
            Terms {
                raw: extract(&self.registry, &e[0]),
                rate,
                parts,
            }
        });
        match (instants.next(), expansions.first()) {
            (Some(reference), Some(e0)) => Ok(Piece {
                reference,
                samples: instants.collect(),
                energies: energies(&self.registry, e0),
            }),
            _ => Err(LagrangeError::Unsupported {
                component: "system".into(),
                reason: "no instant to record".into(),
            }),
        }
    }

    /// The equations at coefficients `values`: the sum of the maps, then the decisions and
    /// checks of [`linearize`](Self::linearize) on it (time independence at the sample times,
    /// the explicit-time terms of a time-dependent Lagrangian cleaned of noise, M positive
    /// definite, the nominal residual).
    fn evaluate(&self, maps: &Maps, values: &[Vec<f64>]) -> Result<LinearSystem, LagrangeError> {
        let mut sum = maps.fixed.clone();
        for (i, units) in &maps.units {
            for (unit, &p) in units.iter().zip(&values[*i]) {
                unit.add_to(&mut sum, p);
            }
        }
        let Piece {
            reference,
            samples,
            energies,
        } = sum;
        let (tol, coordinates) = (self.check_tolerance, self.registry.coordinates());
        let steady = !samples.is_empty()
            && samples
                .iter()
                .all(|s| compare_in_time(&reference.raw, &s.raw, tol, coordinates).is_ok());
        let raw = if steady {
            reference.raw
        } else {
            let h = self.time_step();
            let with_rates = |mut t: Terms| {
                let dependent = !t.rate.is_zero();
                add_explicit_time_terms(&mut t.raw, &mut t.rate, &t.parts, h);
                (t.raw, dependent)
            };
            let (raw, dependent) = with_rates(reference);
            if dependent {
                for s in samples {
                    compare_in_time(&raw, &with_rates(s).0, tol, coordinates)?;
                }
            }
            raw
        };
        let lin = raw.into_linear(&self.registry, energies);
        if lin.dof() > 0 {
            check_mass(&lin)?;
        }
        self.checked(lin)
    }

    /// Whether the sum reproduces the expansion-level linearization: every coefficient of
    /// M, G, D, K, H and f0 within the check tolerance of their largest magnitude.
    fn agrees(&self, sum: &LinearSystem, lin: &LinearSystem) -> bool {
        let (a, b) = (&sum.model, &lin.model);
        let pairs = [
            (a.mass.as_slice(), b.mass.as_slice()),
            (a.gyroscopic.as_slice(), b.gyroscopic.as_slice()),
            (a.damping.as_slice(), b.damping.as_slice()),
            (a.stiffness.as_slice(), b.stiffness.as_slice()),
            (a.circulatory.as_slice(), b.circulatory.as_slice()),
            (sum.nominal_force.as_slice(), lin.nominal_force.as_slice()),
        ];
        let scale = pairs
            .iter()
            .map(|(_, y)| max_abs(y))
            .fold(f64::MIN_POSITIVE, f64::max);
        let tol = self.check_tolerance * scale;
        pairs
            .iter()
            .all(|(x, y)| x.len() == y.len() && x.iter().zip(*y).all(|(u, v)| (u - v).abs() <= tol))
    }

    /// One component's contribution, or its part `part`, in `ctx`, checked to be finite.
    fn contribution_part(
        &self,
        c: &dyn Component,
        part: Option<Part>,
        ctx: &crate::Context<'_>,
    ) -> Result<Contribution, LagrangeError> {
        match part {
            None => self.contribution(c, ctx),
            Some(part) => {
                self.checked_contribution(c, ctx, |out| c.contribute_part(part, ctx, out))
            }
        }
    }
}
