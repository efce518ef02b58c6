//! The [`System`]: coordinates, frames and components, expanded to second order and turned
//! into [`LinearSystem`]s.

use crate::component::{Component, Context, Contribution};
use crate::coords::{CoordId, Coordinate, CoordinateRegistry};
use crate::error::LagrangeError;
use crate::frame_state::{FrameId, FrameState};
use crate::frames::{Angle, FrameDef, angle_jet};
use crate::jet::Jet;
use crate::linear::LinearSystem;
use crate::series::{Pool, Series};
use nalgebra::{DMatrix, Vector3};
use nutate_core::max_abs;
use std::rc::Rc;

mod affine;
mod cache;
mod extract;
mod reuse;

use affine::AffineRecord;
pub use cache::ExpansionCache;

use extract::{MomentumParts, Raw, extract};

/// A source of expansions by time: fresh ([`System::expand`]) or partly recorded.
/// Shared, so that an instant visited twice is not copied.
type Expander<'a> = dyn FnMut(f64) -> Result<Rc<Expansion>, LagrangeError> + 'a;

/// Relative tolerance of the checks on the extracted matrices (residual f0, time
/// independence). Coefficients are sums of products of O(1)-conditioned terms, so rounding is
/// ~1e-15 of the largest term; 1e-9 leaves six orders of margin yet catches any physical
/// residual or periodic coefficient.
pub const CHECK_TOLERANCE: f64 = 1e-9;

/// The whole second-order expansion at one time: totals of every component plus the system
/// terms (mass-centre correction, gravity).
#[derive(Debug, Clone, PartialEq)]
pub struct Expansion {
    /// Time (s).
    pub time: f64,
    /// The summed contribution.
    pub total: Contribution,
}

/// A mechanical model: generalized coordinates, frames and components.
///
/// ```
/// use nutate_lagrange::{System, components::{CoordinateInertia, CoordinateSpring}};
/// let mut sys = System::new();
/// let x = sys.add_coordinate("x", "oscillator").unwrap();
/// sys.add(CoordinateInertia::new(x, 2.0).unwrap());      // T = ½·2·ẋ²
/// sys.add(CoordinateSpring::new(x, 50.0, 0.0).unwrap()); // U = ½·50·x²
/// let lin = sys.linearize().unwrap();
/// let omega2 = lin.stiffness[(0, 0)] / lin.mass[(0, 0)];
/// assert!((omega2 - 25.0).abs() < 1e-12);
/// ```
pub struct System {
    registry: CoordinateRegistry,
    frames: Vec<FrameDef>,
    /// The frames' names, in order (what a [`Context`] looks frames up by).
    frame_names: Vec<String>,
    components: Vec<Box<dyn Component>>,
    gravity: Option<Vector3<f64>>,
    about_mass_centre: bool,
    reference_time: f64,
    time_samples: usize,
    check_tolerance: f64,
}

impl Default for System {
    fn default() -> Self {
        Self::new()
    }
}

impl core::fmt::Debug for System {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("System")
            .field("coordinates", &self.registry.names())
            .field(
                "frames",
                &self.frames.iter().map(|d| &d.name).collect::<Vec<_>>(),
            )
            .field(
                "components",
                &self.components.iter().map(|c| c.name()).collect::<Vec<_>>(),
            )
            .field("gravity", &self.gravity)
            .field("about_mass_centre", &self.about_mass_centre)
            .finish_non_exhaustive()
    }
}

impl System {
    /// An empty system: no coordinates, inertial reference, no gravity, expansion at t = 0
    /// with two extra time samples for the time-independence check.
    #[must_use]
    pub fn new() -> Self {
        Self {
            registry: CoordinateRegistry::new(),
            frames: Vec::new(),
            frame_names: Vec::new(),
            components: Vec::new(),
            gravity: None,
            about_mass_centre: false,
            reference_time: 0.0,
            time_samples: 2,
            check_tolerance: CHECK_TOLERANCE,
        }
    }

    /// Adds a generalized coordinate with nominal value 0.
    ///
    /// # Errors
    /// [`LagrangeError::DuplicateName`] if the name is taken.
    pub fn add_coordinate(&mut self, name: &str, group: &str) -> Result<CoordId, LagrangeError> {
        self.registry.add(name, group, 0.0)
    }

    /// Adds a generalized coordinate expanded about `nominal` (rad or m).
    ///
    /// # Errors
    /// [`LagrangeError::DuplicateName`] if the name is taken;
    /// [`LagrangeError::InvalidParameter`] if `nominal` is not finite.
    pub fn add_coordinate_at(
        &mut self,
        name: &str,
        group: &str,
        nominal: f64,
    ) -> Result<CoordId, LagrangeError> {
        self.registry.add(name, group, nominal)
    }

    /// The coordinate registry.
    #[must_use]
    pub fn registry(&self) -> &CoordinateRegistry {
        &self.registry
    }

    /// Adds a frame; its parent (if any) and every coordinate it uses must already exist.
    ///
    /// # Errors
    /// [`LagrangeError::DuplicateName`] for a repeated frame name,
    /// [`LagrangeError::FrameOrder`] for a parent defined later,
    /// [`LagrangeError::UnknownId`] for a coordinate of another system.
    pub fn add_frame(&mut self, def: FrameDef) -> Result<FrameId, LagrangeError> {
        if self.frames.iter().any(|f| f.name == def.name) {
            return Err(LagrangeError::DuplicateName { name: def.name });
        }
        if let Some(p) = def.parent
            && p.0 >= self.frames.len()
        {
            return Err(LagrangeError::FrameOrder { frame: def.name });
        }
        let check = |id: CoordId| self.registry.get(id).map(|_| ());
        for (_, a) in &def.rotations {
            match a {
                Angle::Coordinate(id)
                | Angle::Spinning {
                    perturbation: Some(id),
                    ..
                } => check(*id)?,
                _ => {}
            }
        }
        for (id, _) in &def.origin.along {
            check(*id)?;
        }
        self.frame_names.push(def.name.clone());
        self.frames.push(def);
        Ok(FrameId(self.frames.len() - 1))
    }

    /// The id of the frame called `name`.
    #[must_use]
    pub fn frame_id(&self, name: &str) -> Option<FrameId> {
        self.frames.iter().position(|f| f.name == name).map(FrameId)
    }

    /// Adds a component.
    pub fn add<C: Component + 'static>(&mut self, component: C) -> &mut Self {
        self.components.push(Box::new(component));
        self
    }

    /// Adds a boxed component.
    pub fn add_boxed(&mut self, component: Box<dyn Component>) -> &mut Self {
        self.components.push(component);
        self
    }

    /// Names of the components in order.
    #[must_use]
    pub fn component_names(&self) -> Vec<&str> {
        self.components.iter().map(|c| c.name()).collect()
    }

    /// Uniform gravity `g` (m/s², inertial axes): U −= g · Σ m r.
    pub fn set_gravity(&mut self, g: Vector3<f64>) -> &mut Self {
        self.gravity = Some(g);
        self
    }

    /// Refers the kinetic energy to the system mass centre: T −= |Σ m ṙ|² / (2 Σ m), the
    /// −(1/2m)|Σ m ρ̇|² and ∫ḋ dm terms of the paper's Eq. 7 (a free spacecraft whose mass
    /// centre moves uniformly).
    pub fn about_mass_centre(&mut self, on: bool) -> &mut Self {
        self.about_mass_centre = on;
        self
    }

    /// The time of the expansion t₀ (s); default 0.
    pub fn set_reference_time(&mut self, t: f64) -> &mut Self {
        self.reference_time = t;
        self
    }

    /// Number of extra times at which the expansion is repeated to verify that the
    /// linearized coefficients do not depend on time (default 2, at most 4; 0 disables the
    /// check — the explicit-time terms are always included).
    pub fn set_time_samples(&mut self, n: usize) -> &mut Self {
        self.time_samples = n;
        self
    }

    /// Relative tolerance of the residual and time-independence checks (default
    /// [`CHECK_TOLERANCE`]).
    pub fn set_check_tolerance(&mut self, tol: f64) -> &mut Self {
        self.check_tolerance = tol;
        self
    }

    /// Evaluates every frame at time `t`.
    fn frame_states(&self, t: f64) -> Result<Vec<FrameState>, LagrangeError> {
        let mut states: Vec<FrameState> = Vec::with_capacity(self.frames.len());
        let inertial = FrameState::inertial();
        let pool = Series::thread_pool();
        for def in &self.frames {
            let ctx = Context {
                registry: &self.registry,
                time: t,
                frames: &states,
                frame_names: &self.frame_names,
                shared: None,
                pool: pool.as_ref(),
            };
            let parent = match def.parent {
                Some(p) => ctx.frame(p)?,
                None => &inertial,
            };
            let offset = def.origin.jet(&ctx)?;
            let rotations = def
                .rotations
                .iter()
                .map(|(axis, a)| Ok((*axis, angle_jet(a, &ctx)?)))
                .collect::<Result<Vec<_>, LagrangeError>>()?;
            // Finiteness is checked lazily (see `expand`): scanning every frame costs more than
            // the rare error it would name earlier.
            states.push(parent.child(&offset, &rotations));
        }
        Ok(states)
    }

    /// The second-order expansion of every energy and force at time `t` (s).
    ///
    /// # Errors
    /// Any component's error; [`LagrangeError::SingularExpansion`] naming the component whose
    /// contribution has non-finite coefficients.
    pub fn expand(&self, t: f64) -> Result<Expansion, LagrangeError> {
        let states = self.frame_states(t)?;
        let pool = Series::thread_pool();
        let ctx = self.context(t, &states, pool.as_ref());
        let mut total = self.empty_total();
        for c in &self.components {
            total.absorb(&self.contribution(c.as_ref(), &ctx)?);
        }
        Ok(self.close(t, total))
    }

    fn context<'a>(
        &'a self,
        t: f64,
        states: &'a [FrameState],
        pool: Option<&'a Rc<Pool>>,
    ) -> Context<'a> {
        Context {
            registry: &self.registry,
            time: t,
            frames: states,
            frame_names: &self.frame_names,
            shared: None,
            pool,
        }
    }

    /// The zero total, its energies and mass moments stored on every variable so that no
    /// contribution re-stores them.
    fn empty_total(&self) -> Contribution {
        let dof = self.registry.len();
        let mut total = Contribution::new(dof);
        let all = Series::zero_on_all(2 * dof);
        for s in [
            &mut total.kinetic,
            &mut total.potential,
            &mut total.dissipation,
        ] {
            *s = all.clone();
        }
        for j in total.mass_moment.iter_mut() {
            *j = Jet::new(all.clone(), all.clone());
        }
        total
    }

    /// One component's contribution in `ctx`, checked to be finite.
    fn contribution(
        &self,
        c: &dyn Component,
        ctx: &Context<'_>,
    ) -> Result<Contribution, LagrangeError> {
        self.checked_contribution(c, ctx, |out| c.contribute(ctx, out))
    }

    /// What `contribute` writes into an empty contribution, checked to be finite (errors
    /// naming `c`, or the first singular frame).
    fn checked_contribution(
        &self,
        c: &dyn Component,
        ctx: &Context<'_>,
        contribute: impl FnOnce(&mut Contribution) -> Result<(), LagrangeError>,
    ) -> Result<Contribution, LagrangeError> {
        let mut part = Contribution::new(self.registry.len());
        contribute(&mut part)?;
        if let Some(what) = part.first_non_finite() {
            // Name the first singular frame if there is one: it is the cause.
            if let Some(k) = ctx.frames.iter().position(|f| !f.is_finite()) {
                return Err(LagrangeError::SingularExpansion {
                    component: format!("frame {}", ctx.frame_names[k]),
                    what: "orientation or velocity".into(),
                });
            }
            return Err(LagrangeError::SingularExpansion {
                component: c.name().into(),
                what: what.into(),
            });
        }
        Ok(part)
    }

    /// The expansion from the summed contributions: the mass-centre correction and gravity.
    fn close(&self, t: f64, mut total: Contribution) -> Expansion {
        // Disjoint fields: the momenta are read in place while T and U are updated.
        let Contribution {
            kinetic,
            potential,
            mass,
            mass_moment,
            ..
        } = &mut total;
        if self.about_mass_centre && *mass > 0.0 {
            let k = -0.5 / *mass;
            for j in 0..3 {
                let p = &mass_moment[j].rate;
                kinetic.add_product(p, p, k);
            }
        }
        if let Some(g) = self.gravity {
            for k in 0..3 {
                potential.add_scaled(&mass_moment[k].value, -g[k]);
            }
        }
        Expansion { time: t, total }
    }

    /// Linearizes about the nominal motion and checks it: M positive definite, coefficients
    /// independent of time, and the nominal motion a solution (f0 = 0 within the tolerance).
    ///
    /// # Errors
    /// [`LagrangeError::NominalNotSolution`] with the residual by coordinate,
    /// [`LagrangeError::TimeDependent`], [`LagrangeError::SingularMassMatrix`], or any
    /// expansion error.
    pub fn linearize(&self) -> Result<LinearSystem, LagrangeError> {
        self.checked(self.linearize_with_residual()?)
    }

    /// As [`linearize`](Self::linearize) but returns the system even when the nominal motion
    /// is not a solution; the caller must inspect `nominal_force` (see
    /// [`LinearSystem::residuals_above`]).
    ///
    /// # Errors
    /// As [`linearize`](Self::linearize) except [`LagrangeError::NominalNotSolution`].
    pub fn linearize_with_residual(&self) -> Result<LinearSystem, LagrangeError> {
        self.linearize_by(&mut self.once(|t| self.expand(t)))
    }

    /// `expand` memoized for the instants that both the time-independence attempt and the
    /// general path visit (the reference time and the sample times), so that each is expanded
    /// (or summed from a record) once.
    fn once<'a>(
        &'a self,
        mut expand: impl FnMut(f64) -> Result<Expansion, LagrangeError> + 'a,
    ) -> impl FnMut(f64) -> Result<Rc<Expansion>, LagrangeError> + 'a {
        let mut seen: Vec<(u64, Rc<Expansion>)> = Vec::new();
        move |t| {
            let bits = t.to_bits();
            if let Some((_, e)) = seen.iter().find(|(b, _)| *b == bits) {
                return Ok(Rc::clone(e));
            }
            let e = Rc::new(expand(t)?);
            if seen.len() <= self.time_samples {
                seen.push((bits, Rc::clone(&e)));
            }
            Ok(e)
        }
    }

    /// The linearization with expansions from `expand` (fresh or recorded).
    fn linearize_by(&self, expand: &mut Expander<'_>) -> Result<LinearSystem, LagrangeError> {
        // The coefficients the time-independence attempt extracted (reference and sample
        // times), which the general path extracts again from the same expansions.
        let mut extracted = Vec::new();
        let reference = match self.steady_coefficients(expand, &mut extracted)? {
            Some(raw) => raw,
            None => self.general_coefficients(expand, &mut extracted)?,
        };
        // The energies of the reference instant, from its (memoized) expansion.
        let energies = extract::energies(&self.registry, &*expand(self.reference_time)?);
        let lin = reference.into_linear(&self.registry, energies);
        if lin.dof() > 0 {
            check_mass(&lin)?;
        }
        Ok(lin)
    }

    /// The residual check of [`linearize`](Self::linearize).
    fn checked(&self, lin: LinearSystem) -> Result<LinearSystem, LagrangeError> {
        let bad = residual_violations(&lin, self.check_tolerance);
        if !bad.is_empty() {
            return Err(LagrangeError::NominalNotSolution { residuals: bad });
        }
        Ok(lin)
    }

    /// The coefficients of a system whose equations do not change in time, from one expansion
    /// at the reference time compared with one at each sample time; `None` if they differ (or
    /// the check is disabled), which leaves the decision to
    /// [`general_coefficients`](Self::general_coefficients).
    ///
    /// Coefficients that agree at irrational fractions of every spin period are constant, so
    /// their explicit time derivatives vanish and the single expansion is the whole answer:
    /// exactly what the general path returns once its time differences are cleaned to zero,
    /// in a fifth of its expansions.
    ///
    /// When it returns `None`, `extracted` holds the coefficients it extracted, for
    /// [`general_coefficients`](Self::general_coefficients).
    fn steady_coefficients(
        &self,
        expand: &mut Expander<'_>,
        extracted: &mut Vec<Raw>,
    ) -> Result<Option<Raw>, LagrangeError> {
        if self.time_samples == 0 {
            return Ok(None);
        }
        let reference = extract(&self.registry, &*expand(self.reference_time)?);
        for t in self.sample_times() {
            let other = extract(&self.registry, &*expand(t)?);
            if compare_in_time(
                &reference,
                &other,
                self.check_tolerance,
                self.registry.coordinates(),
            )
            .is_err()
            {
                extracted.push(reference);
                extracted.push(other);
                return Ok(None);
            }
            extracted.push(other);
        }
        Ok(Some(reference))
    }

    /// The coefficients with the explicit-time terms of Lagrange's equations (Richardson time
    /// differences about the reference time), checked for time independence at the sample
    /// times when anything depends on time explicitly.
    fn general_coefficients(
        &self,
        expand: &mut Expander<'_>,
        extracted: &mut Vec<Raw>,
    ) -> Result<Raw, LagrangeError> {
        let (reference, time_dependent) =
            self.coefficients_at(self.reference_time, expand, extracted)?;
        if time_dependent {
            for t in self.sample_times() {
                let (other, _) = self.coefficients_at(t, expand, extracted)?;
                compare_in_time(
                    &reference,
                    &other,
                    self.check_tolerance,
                    self.registry.coordinates(),
                )?;
            }
        }
        Ok(reference)
    }

    /// Step of the time differences: 1e-3 of the shortest spin period scale 1/ω (1 ms without
    /// spinning frames). With one Richardson step the truncation error is ~(ωh)⁴ ≈ 1e-12 and
    /// rounding ~1e-16/(ωh) ≈ 1e-13, both relative to the coefficient's own rate.
    fn time_step(&self) -> f64 {
        1e-3 * self.time_scale()
    }

    /// The equation coefficients at time `t`, including the explicit-time terms of
    /// d/dt ∂L/∂q̇ (Ṁ q̇ + Ḃ q + ṗ₀, see docs/lagrange.md), and whether anything depends on
    /// time explicitly (the expansions at t ± h differ).
    ///
    /// The coefficients extracted at `t` earlier (`extracted`, from the same expansion) are
    /// taken instead of extracted again.
    fn coefficients_at(
        &self,
        t: f64,
        expand: &mut Expander<'_>,
        extracted: &mut Vec<Raw>,
    ) -> Result<(Raw, bool), LagrangeError> {
        let e0 = expand(t)?;
        let mut raw = match extracted
            .iter()
            .position(|r| r.time.to_bits() == t.to_bits())
        {
            Some(k) => extracted.swap_remove(k),
            None => extract(&self.registry, &e0),
        };
        let h = self.time_step();
        let plus = expand(t + h)?;
        let minus = expand(t - h)?;
        if plus.total == minus.total && plus.total == e0.total {
            return Ok((raw, false));
        }
        let half_plus = expand(t + 0.5 * h)?;
        let half_minus = expand(t - 0.5 * h)?;
        let n = self.registry.len();
        let (mut rate, mut other) = explicit_time_rates(
            n,
            h,
            [
                &plus.total,
                &minus.total,
                &half_plus.total,
                &half_minus.total,
            ],
        );
        other.refill(&e0.total);
        add_explicit_time_terms(&mut raw, &mut rate, &other, h);
        Ok((raw, true))
    }

    /// Extra sample times for the time-independence check: irrational fractions of the
    /// shortest spin period (1 s without spinning frames), so that no periodic coefficient of
    /// the spin frequency or its harmonics can agree at all of them by accident.
    fn sample_times(&self) -> Vec<f64> {
        let tau = self.time_scale();
        [0.723_606_798, 1.931_851_653, 3.316_624_79, 4.123_105_626]
            .iter()
            .take(self.time_samples)
            .map(|k| self.reference_time + k * tau)
            .collect()
    }

    /// 1/ω for the fastest spinning frame (s); 1 s without spinning frames.
    fn time_scale(&self) -> f64 {
        let max_rate = self
            .frames
            .iter()
            .flat_map(|f| f.rotations.iter())
            .filter_map(|(_, a)| match a {
                Angle::Spinning { rate, .. } => Some(rate.abs()),
                _ => None,
            })
            .fold(0.0, f64::max);
        if max_rate > 0.0 { 1.0 / max_rate } else { 1.0 }
    }
}

/// The explicit time derivatives of the momentum parts Ṁ, Ḃ, ṗ₀ at an instant, from the
/// totals at `[t + h, t − h, t + h/2, t − h/2]`: Richardson's (4·D(h/2) − D(h))/3 with central
/// differences D, formed entry by entry in three reused buffers; with the third buffer (free
/// for the caller to refill).
fn explicit_time_rates(
    n: usize,
    h: f64,
    [plus, minus, half_plus, half_minus]: [&Contribution; 4],
) -> (MomentumParts, MomentumParts) {
    let (s_half, s_full) = (4.0 / h, 1.0 / (2.0 * h));
    let mut rate = MomentumParts::of(half_plus, n);
    let mut other = MomentumParts::of(half_minus, n);
    rate.combine(&other, |a, b| (a - b) * s_half);
    let mut full = MomentumParts::of(plus, n);
    other.refill(minus);
    full.combine(&other, |a, b| (a - b) * s_full);
    rate.combine(&full, |a, b| (a - b) / 3.0);
    (rate, other)
}

/// Adds the explicit-time terms `rate` (Ṁ q̇ + Ḃ q + ṗ₀ of d/dt ∂L/∂q̇) to the coefficients,
/// after setting to zero what is below their resolution: rounding in the coefficients (~1e2 ε
/// of their scale, the largest of the instant's momentum parts `parts`) divided by the step
/// h. Anything below 1e3 ε·scale/h is noise, so that time-independent systems get exactly
/// time-independent equations.
fn add_explicit_time_terms(raw: &mut Raw, rate: &mut MomentumParts, parts: &MomentumParts, h: f64) {
    let floor = 1e3 * f64::EPSILON * parts.amax() / h;
    rate.clean(floor);
    raw.c += &rate.m;
    raw.k += &rate.b;
    for i in 0..raw.f0.len() {
        raw.f0[i] -= rate.p0[i];
    }
}

/// Per-row scale of the equations: the largest coefficient magnitude in row `i` of M, C
/// (velocity) and K (displacement).
fn row_scale(matrices: &[DMatrix<f64>; 3], i: usize) -> f64 {
    let mut s: f64 = 0.0;
    for m in matrices {
        s = s.max(m.row(i).amax());
    }
    s
}

fn residual_violations(lin: &LinearSystem, rtol: f64) -> Vec<(String, f64)> {
    // Formed once, not per row: the sums G + D and K + H are n × n each.
    let matrices = [
        lin.mass.clone(),
        lin.velocity_matrix(),
        lin.displacement_matrix(),
    ];
    (0..lin.dof())
        .filter(|&i| {
            let f = lin.nominal_force[i];
            !f.is_finite() || f.abs() > rtol * row_scale(&matrices, i).max(f64::MIN_POSITIVE)
        })
        .map(|i| (lin.coordinates[i].name.clone(), lin.nominal_force[i]))
        .collect()
}

fn compare_in_time(
    a: &Raw,
    b: &Raw,
    rtol: f64,
    coordinates: &[Coordinate],
) -> Result<(), LagrangeError> {
    let scale = max_abs(a.m.as_slice())
        .max(max_abs(a.c.as_slice()))
        .max(max_abs(a.k.as_slice()))
        .max(max_abs(a.f0.as_slice()))
        .max(max_abs(a.p0.as_slice()))
        .max(f64::MIN_POSITIVE);
    let tol = rtol * scale;
    let differ = |x: &f64, y: &f64| (x - y).abs() > tol;
    let pairs: [(&'static str, &DMatrix<f64>, &DMatrix<f64>); 3] =
        [("M", &a.m, &b.m), ("C", &a.c, &b.c), ("K", &a.k, &b.k)];
    let n = a.m.nrows();
    let name = |i: usize| {
        coordinates
            .get(i)
            .map(|c| c.name.clone())
            .unwrap_or_default()
    };
    for (q, x, y) in pairs {
        for i in 0..n {
            for j in 0..n {
                if differ(&x[(i, j)], &y[(i, j)]) {
                    return Err(time_error(q, name(i), name(j), x[(i, j)], y[(i, j)], a, b));
                }
            }
        }
    }
    for (q, x, y) in [("f0", &a.f0, &b.f0), ("p0", &a.p0, &b.p0)] {
        for i in 0..n {
            if differ(&x[i], &y[i]) {
                return Err(time_error(q, name(i), String::new(), x[i], y[i], a, b));
            }
        }
    }
    Ok(())
}

fn time_error(
    quantity: &'static str,
    row: String,
    col: String,
    at_reference: f64,
    at_sample: f64,
    a: &Raw,
    b: &Raw,
) -> LagrangeError {
    LagrangeError::TimeDependent {
        quantity,
        row,
        col,
        at_reference,
        at_sample,
        reference_time: a.time,
        sample_time: b.time,
    }
}

/// M must be symmetric positive definite: smallest eigenvalue above 1e-12 of the largest
/// (the mass-matrix eigenvalues of a gimbal-locked sequence are rounding-level, ~1e-16).
fn check_mass(lin: &LinearSystem) -> Result<(), LagrangeError> {
    if clearly_definite(&lin.mass) || definite_by_eigenvalues(&lin.mass) {
        Ok(())
    } else {
        Err(lin.mass_error())
    }
}

/// [`check_mass`]'s condition from the eigenvalues: λ_min > 1e-12 λ_max, both finite.
fn definite_by_eigenvalues(m: &DMatrix<f64>) -> bool {
    let eig = m.clone().symmetric_eigen();
    let min = eig.eigenvalues.min();
    let max = eig.eigenvalues.max();
    min.is_finite() && max.is_finite() && min > 1e-12 * max.abs().max(f64::MIN_POSITIVE)
}

/// A sufficient test for [`check_mass`]'s condition λ_min > 1e-12 λ_max, for about half the
/// cost of the eigenvalues (the rigid satellite's M: ~22 k instructions instead of ~40 k):
/// B = ‖M‖_∞ bounds λ_max, so a Cholesky factorization of M − 2e-12 B I proves
/// λ_min > 2e-12 B ≥ 2e-12 λ_max, up to the factorization's backward error (n ε B ≪ 1e-12 B).
/// Where it fails, the eigenvalues decide (and name the culprit), so no decision changes
/// (test `tests::the_quick_test_never_accepts_what_the_eigenvalues_refuse`).
fn clearly_definite(m: &DMatrix<f64>) -> bool {
    let b = m
        .row_iter()
        .map(|r| r.iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    if !(b.is_finite() && b > 0.0) {
        return false;
    }
    let mut shifted = m.clone();
    for i in 0..m.nrows() {
        shifted[(i, i)] -= 2e-12 * b;
    }
    shifted.cholesky().is_some()
}

#[cfg(test)]
mod tests {
    use super::{clearly_definite, definite_by_eigenvalues};
    use nalgebra::{DMatrix, DVector};
    use proptest::prelude::*;

    proptest! {
        /// On symmetric matrices Q diag(λ) Qᵀ with λ_min/λ_max from 1e-15 to 1 (and some
        /// negative): whatever the quick Cholesky test accepts, the eigenvalues accept too,
        /// and it accepts every matrix clear of the threshold (λ_min ≥ 1e-10 λ_max, 100 × the
        /// threshold; the ∞-norm can exceed λ_max by √n ≤ 3.2 here), so the fast path is the
        /// one taken in practice.
        #[test]
        fn the_quick_test_never_accepts_what_the_eigenvalues_refuse(
            n in 1usize..=10,
            entries in proptest::collection::vec(-1.0f64..1.0, 100),
            log_ratio in -15.0f64..0.0,
            negative in any::<bool>(),
            scale in -3.0f64..6.0,
        ) {
            let a = DMatrix::from_fn(n, n, |i, j| entries[i * 10 + j]);
            let q = a.qr().q();
            let top = 10f64.powf(scale);
            let mut lambda = DVector::from_fn(n, |i, _| {
                top * 10f64.powf(log_ratio * i as f64 / (n.max(2) - 1) as f64)
            });
            if negative {
                lambda[n - 1] = -lambda[n - 1];
            }
            let m = &q * DMatrix::from_diagonal(&lambda) * q.transpose();
            let m = (&m + m.transpose()) * 0.5;
            if clearly_definite(&m) {
                prop_assert!(definite_by_eigenvalues(&m), "λ = {lambda}");
            }
            if !negative && log_ratio >= -10.0 {
                prop_assert!(clearly_definite(&m), "λ = {lambda}");
            }
        }
    }
}
