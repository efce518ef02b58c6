//! A family of satellites: one spacecraft description with a few parameters varied (inertia
//! ratio R, spin rate ω_s, damper coefficient c_d), everything else fixed. The wing modes are
//! computed once for the family and shared by every member, so a sweep or a boundary search
//! pays for them once.

use crate::analysis::{EigenReport, analyze_model, state_space};
use crate::eigen::Solver;
use crate::error::StabilityError;
use core::cell::RefCell;
use nutate_lagrange::ExpansionCache;
use nutate_modes::Wing;
use nutate_spacecraft::{AssemblyKind, Satellite, Spacecraft, Transverse};
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

/// A scalar parameter of the satellite.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Parameter {
    /// Damper coefficient c_d (N·s/m).
    DamperCoefficient,
    /// Inertia ratio R (by the rotor radius).
    InertiaRatio,
    /// Rotor spin rate ω_s (rad/s) (the damper stays tuned, the fuel c_f follows Ω_n).
    SpinRate,
}

/// The description with one parameter set to `x` (SI).
#[must_use]
pub fn with_parameter(desc: &Spacecraft, p: Parameter, x: f64) -> Spacecraft {
    let mut c = desc.clone();
    let s = &mut c.satellite;
    match p {
        Parameter::DamperCoefficient => s.damper.damping_coefficient = x,
        Parameter::InertiaRatio => s.rotor.inertia_ratio = Some(x),
        Parameter::SpinRate => s.spin_rate = x,
    }
    c
}

/// A spacecraft family with its wing modes computed once and the assembly its members use.
///
/// With the component assembly, the family also keeps the expansions of its members'
/// components ([`ExpansionCache`], one per thread that uses the family at the same time), so
/// that a member differing from the previous one in a damper coefficient or a rotor inertia
/// is summed from recorded linear maps (nutate-lagrange's `System::linearize_affine`), and one
/// differing in anything else expands only the changed components; the models equal fresh
/// builds to rounding, and each member's model is the same whatever was computed before.
#[derive(Debug, Clone)]
pub struct Family {
    base: Spacecraft,
    wing: Option<Arc<Wing>>,
    assembly: AssemblyKind,
    records: Arc<Records>,
}

impl PartialEq for Family {
    /// Equal descriptions, wing modes and assembly (the expansion records are a cache).
    fn eq(&self, other: &Self) -> bool {
        self.base == other.base && self.wing == other.wing && self.assembly == other.assembly
    }
}

/// Expansion records for the members' component assemblies, and beside them the rotor radii
/// solved for target inertia ratios ([`Radii`]).
///
/// The records are kept by each thread for itself ([`CACHES`]), under the family's `id`: an
/// expansion's series return their storage to the buffer pool of the thread that made them
/// (nutate-lagrange), so a cache never moves to another thread.
#[derive(Debug)]
struct Records {
    id: u64,
    radii: Radii,
}

impl Default for Records {
    fn default() -> Self {
        static NEXT: AtomicU64 = AtomicU64::new(0);
        Self {
            id: NEXT.fetch_add(1, Ordering::Relaxed),
            radii: Radii::default(),
        }
    }
}

/// Families whose records one thread keeps at most (the most recently used).
const CACHES_PER_THREAD: usize = 4;

thread_local! {
    /// This thread's expansion records, by family id, the most recently used last.
    static CACHES: RefCell<Vec<(u64, ExpansionCache)>> = const { RefCell::new(Vec::new()) };
}

/// Rotor radii solved for target inertia ratios, keyed by the description with its spin rate
/// and damper coefficient cleared: the radius solve (a root search over mass properties,
/// about 100 µs, the costliest part of resolving a rigid member) depends on neither, so the
/// members of a sweep at one R and several spin rates or damper coefficients solve it once.
/// A hit resolves the member at the recorded radius and restores the target in its
/// description, which gives the satellite of a fresh resolution bit for bit (the same radius
/// enters the same mass properties).
#[derive(Debug, Default)]
struct Radii(Mutex<Vec<(Spacecraft, f64)>>);

/// Recorded radii kept at most (a Fig. 5 set uses 100 ratios; beyond the cap the oldest go).
const RADII_KEPT: usize = 512;

impl Radii {
    /// The description as the radius solve sees it: spin rate and damper coefficient cleared.
    fn key(desc: &Spacecraft) -> Spacecraft {
        let mut k = desc.clone();
        k.satellite.spin_rate = 0.0;
        k.satellite.damper.damping_coefficient = 0.0;
        k
    }

    fn get(&self, key: &Spacecraft) -> Option<f64> {
        let radii = self.0.lock().ok()?;
        radii.iter().rev().find(|(k, _)| k == key).map(|&(_, r)| r)
    }

    fn put(&self, key: Spacecraft, radius: f64) {
        if let Ok(mut radii) = self.0.lock() {
            if radii.len() >= RADII_KEPT {
                radii.remove(0);
            }
            radii.push((key, radius));
        }
    }
}

impl Records {
    /// Runs `f` with this thread's cache of the family (a fresh one the first time). The cache
    /// is taken out while `f` runs, so a nested call gets a fresh one instead of a borrow
    /// error.
    fn with<R>(&self, f: impl FnOnce(&mut ExpansionCache) -> R) -> R {
        let taken = CACHES.try_with(|c| {
            let mut c = c.borrow_mut();
            let at = c.iter().position(|(id, _)| *id == self.id)?;
            Some(c.remove(at).1)
        });
        let mut cache = taken.ok().flatten().unwrap_or_default();
        let result = f(&mut cache);
        let _ = CACHES.try_with(|c| {
            let mut c = c.borrow_mut();
            if c.len() >= CACHES_PER_THREAD {
                c.remove(0);
            }
            c.push((self.id, cache));
        });
        result
    }
}

impl Family {
    /// The family of `base` (validated here, once), assembled by `assembly`: the component
    /// builder ([`AssemblyKind::Lagrange`], the main path of every sweep and boundary), or the
    /// hand-derived oracle [`AssemblyKind::Reference`]. Asked for the oracle on a description
    /// outside the paper's topology ([`nutate_spacecraft::reference::covers`]), the family
    /// uses the component assembly instead: both give the same matrices where both apply, so
    /// a description `config check` accepts is never refused here.
    ///
    /// # Errors
    /// Every problem of the description; mode-shape failures.
    pub fn new(base: &Spacecraft, assembly: AssemblyKind) -> Result<Self, StabilityError> {
        base.check()?;
        let assembly = match assembly {
            AssemblyKind::Reference => AssemblyKind::fastest_for(&base.satellite),
            a => a,
        };
        Ok(Self {
            wing: base.wing_modes()?,
            base: base.clone(),
            assembly,
            records: Arc::default(),
        })
    }

    /// The family's description.
    #[must_use]
    pub fn base(&self) -> &Spacecraft {
        &self.base
    }

    /// The assembly the members use.
    #[must_use]
    pub fn assembly(&self) -> AssemblyKind {
        self.assembly
    }

    /// The family's wing modes (`None` with rigid wings).
    #[must_use]
    pub fn wing(&self) -> Option<&Arc<Wing>> {
        self.wing.as_ref()
    }

    /// The same family with rigid wings of the same geometry (for rigid/flexible comparisons).
    #[must_use]
    pub fn rigid_twin(&self) -> Self {
        let mut base = self.base.clone();
        base.satellite.flexible.enabled = false;
        Self {
            base,
            wing: None,
            assembly: self.assembly,
            records: Arc::clone(&self.records),
        }
    }

    /// The same family (same wing modes) with parameter `p` of the base set to `x` (SI).
    #[must_use]
    pub fn with_parameter(&self, p: Parameter, x: f64) -> Self {
        Self {
            base: with_parameter(&self.base, p, x),
            wing: self.wing.clone(),
            assembly: self.assembly,
            records: Arc::clone(&self.records),
        }
    }

    /// The description at inertia ratio `ratio` (by the rotor radius) and spin rate `spin`
    /// (`None`: as in the base).
    #[must_use]
    pub fn at(&self, ratio: Option<f64>, spin: Option<f64>) -> Spacecraft {
        let mut c = self.base.clone();
        if let Some(r) = ratio {
            c.satellite.rotor.inertia_ratio = Some(r);
        }
        if let Some(w) = spin {
            c.satellite.spin_rate = w;
        }
        c
    }

    /// The resolved member at (R, ω_s).
    ///
    /// # Errors
    /// Resolution failures (an unreachable R, a zero spin rate).
    pub fn satellite(
        &self,
        ratio: Option<f64>,
        spin: Option<f64>,
    ) -> Result<Satellite, StabilityError> {
        self.resolve(&self.at(ratio, spin))
    }

    /// The resolved member with parameter `p` at `x`.
    ///
    /// # Errors
    /// Resolution failures.
    pub fn member(&self, p: Parameter, x: f64) -> Result<Satellite, StabilityError> {
        self.resolve(&with_parameter(&self.base, p, x))
    }

    /// Resolves a description of this family (same wing) with the family's wing modes.
    ///
    /// # Errors
    /// Resolution failures.
    pub fn resolve(&self, desc: &Spacecraft) -> Result<Satellite, StabilityError> {
        if desc.satellite.rotor.inertia_ratio.is_none() {
            return Ok(desc.resolve_with(self.wing.clone())?);
        }
        let radii = &self.records.radii;
        let key = Radii::key(desc);
        if let Some(radius) = radii.get(&key) {
            let mut at_radius = desc.clone();
            at_radius.satellite.rotor.inertia_ratio = None;
            at_radius.satellite.rotor.radius = radius;
            // A radius outside the configuration's own bounds (which the solve may reach)
            // fails here: then the full resolution below reports as it always did.
            if let Ok(mut sat) = at_radius.resolve_with(self.wing.clone()) {
                // The description as given (the target, not the radius it led to).
                sat.spacecraft.satellite.rotor = desc.satellite.rotor.clone();
                return Ok(sat);
            }
        }
        let sat = desc.resolve_with(self.wing.clone())?;
        radii.put(key, sat.rotor_radius);
        Ok(sat)
    }

    /// The transverse model of a member.
    ///
    /// # Errors
    /// Assembly failures.
    pub fn model(&self, sat: &Satellite) -> Result<Transverse, StabilityError> {
        match self.assembly {
            AssemblyKind::Lagrange => Ok(self
                .records
                .with(|cache| self.assembly.assemble_reusing(sat, cache))?),
            AssemblyKind::Reference => Ok(self.assembly.assemble(sat)?),
        }
    }

    /// The eigen-analysis of a member.
    ///
    /// # Errors
    /// Assembly, reduction, eigen or nutation-identification failures.
    pub fn analyze(&self, sat: &Satellite) -> Result<EigenReport, StabilityError> {
        analyze_model(sat, &self.model(sat)?, Solver::Auto)
    }

    /// Largest Re λ over all modes of a member (1/s).
    ///
    /// # Errors
    /// Assembly, reduction or eigenvalue failures.
    pub fn max_growth(&self, sat: &Satellite) -> Result<f64, StabilityError> {
        max_growth(&self.model(sat)?)
    }
}

/// Largest real part of the eigenvalues of a transverse model's reduced state matrix (1/s).
///
/// # Errors
/// Reduction or eigenvalue failures.
pub fn max_growth(model: &Transverse) -> Result<f64, StabilityError> {
    max_real_eigenvalue(&state_space(&model.model)?.a)
}

/// Largest real part of the eigenvalues of a state matrix (1/s), solved by irreducible
/// blocks (`crate::blocks`: the same eigenvalues, fewer flops where appendage modes decouple).
///
/// # Errors
/// Eigenvalue failures.
pub(crate) fn max_real_eigenvalue(a: &nalgebra::DMatrix<f64>) -> Result<f64, StabilityError> {
    crate::blocks::max_real_eigenvalue(a)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A member resolved at a recorded radius (same R, another spin rate and c_d) is the
    /// satellite of a fresh resolution, bit for bit; so is one whose R is new.
    #[test]
    fn a_recorded_radius_gives_the_fresh_satellite() {
        let family = Family::new(&Spacecraft::default(), AssemblyKind::Reference).unwrap();
        let first = family.satellite(Some(0.6), Some(7.65)).unwrap();
        assert_eq!(first, family.at(Some(0.6), Some(7.65)).resolve().unwrap());
        let mut other = family.at(Some(0.6), Some(9.65));
        other.satellite.damper.damping_coefficient = 0.37;
        let cached = family.resolve(&other).unwrap();
        assert_eq!(cached, other.resolve().unwrap());
        assert_eq!(cached.rotor_radius.to_bits(), first.rotor_radius.to_bits());
        let new_ratio = family.at(Some(0.61), Some(9.65));
        assert_eq!(
            family.resolve(&new_ratio).unwrap(),
            new_ratio.resolve().unwrap()
        );
    }
}
