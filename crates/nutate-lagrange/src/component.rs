//! The [`Component`] trait every part of a model implements, the [`Context`] it reads the
//! coordinates, time and frames from, and the [`Contribution`] it writes its energies and
//! forces into.
//!
//! See [`Component`] for how to write a component.

use crate::coords::{CoordId, CoordinateRegistry};
use crate::error::LagrangeError;
use crate::frame_state::{FrameId, FrameState};
use crate::jet::Jet;
use crate::key::CacheKey;
use crate::series::{Pool, Series};
use crate::shared::Shared;
use nalgebra::Vector3;
use std::rc::Rc;

/// What a component sees while contributing: the coordinates as series, the time and the
/// frames of the system evaluated at that time.
#[derive(Debug, Clone, Copy)]
pub struct Context<'a> {
    pub(crate) registry: &'a CoordinateRegistry,
    pub(crate) time: f64,
    pub(crate) frames: &'a [FrameState],
    /// The names of the system's frames, in the order of `frames` (kept by the system, so
    /// that a context borrows them).
    pub(crate) frame_names: &'a [String],
    /// Values shared between rebuilds at this instant (see [`Context::shared`]); `None` for a
    /// fresh expansion.
    pub(crate) shared: Option<&'a Shared>,
    /// The buffer pool of the coordinates' series (looked up once per instant, not once per
    /// coordinate; `None`: the thread's).
    pub(crate) pool: Option<&'a Rc<Pool>>,
}

impl<'a> Context<'a> {
    /// Number of generalized coordinates.
    #[must_use]
    pub fn dof(&self) -> usize {
        self.registry.len()
    }

    /// Number of series variables (2·dof: δq then δq̇).
    #[must_use]
    pub fn nvars(&self) -> usize {
        2 * self.registry.len()
    }

    /// The registry (names, groups, nominal values).
    #[must_use]
    pub fn registry(&self) -> &CoordinateRegistry {
        self.registry
    }

    /// The time of this expansion (s).
    #[must_use]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Time as a jet `(t, 1)` (s): the way explicit time dependence enters.
    #[must_use]
    pub fn time_jet(&self) -> Jet {
        Jet::new(Series::constant(self.time), Series::constant(1.0))
    }

    /// The coordinate q = q₀ + δq as a series.
    ///
    /// # Errors
    /// [`LagrangeError::UnknownId`] for an id of another system.
    pub fn q(&self, id: CoordId) -> Result<Series, LagrangeError> {
        let c = self.registry.get(id)?;
        Ok(Series::variable_in(
            self.pool,
            self.nvars(),
            id.0,
            c.nominal,
        ))
    }

    /// The rate q̇ = δq̇ as a series (nominal rates are zero).
    ///
    /// # Errors
    /// [`LagrangeError::UnknownId`] for an id of another system.
    pub fn qdot(&self, id: CoordId) -> Result<Series, LagrangeError> {
        self.registry.get(id)?;
        Ok(Series::variable_in(
            self.pool,
            self.nvars(),
            self.dof() + id.0,
            0.0,
        ))
    }

    /// The coordinate as a jet (q, q̇).
    ///
    /// # Errors
    /// [`LagrangeError::UnknownId`] for an id of another system.
    pub fn coordinate(&self, id: CoordId) -> Result<Jet, LagrangeError> {
        Ok(Jet::new(self.q(id)?, self.qdot(id)?))
    }

    /// A spinning angle ψ = rate·t + phase (+ β), ψ̇ = rate (+ β̇), in rad and rad/s: the paper's
    /// ψ₃ = ω_s t + β.
    ///
    /// # Errors
    /// [`LagrangeError::UnknownId`] for a perturbation coordinate of another system.
    pub fn spinning(
        &self,
        rate: f64,
        phase: f64,
        perturbation: Option<CoordId>,
    ) -> Result<Jet, LagrangeError> {
        let mut psi = Jet::new(
            Series::constant(rate * self.time + phase),
            Series::constant(rate),
        );
        if let Some(b) = perturbation {
            psi += self.coordinate(b)?;
        }
        Ok(psi)
    }

    /// A constant series.
    #[must_use]
    pub fn constant(&self, x: f64) -> Series {
        Series::constant(x)
    }

    /// A frame evaluated at this time. Frame definitions may use only frames defined before
    /// them.
    ///
    /// # Errors
    /// [`LagrangeError::UnknownId`] for an id of another system or a frame not yet evaluated.
    pub fn frame(&self, id: FrameId) -> Result<&'a FrameState, LagrangeError> {
        self.frames.get(id.0).ok_or(LagrangeError::UnknownId {
            what: "frame",
            index: id.0,
        })
    }

    /// `make()`, or a copy of the value it gave when an earlier rebuild of the same model
    /// through the same [`ExpansionCache`](crate::ExpansionCache) computed it at this instant
    /// under the same `key`. For the parts of a component's expansion that do not depend on
    /// the parameters a sweep varies (a fuel damper's slip rate, whose square is scaled by the
    /// damping coefficient of each point): the component is then re-expanded for the price of
    /// the rest. `key` must describe everything `make` depends on besides the model's
    /// coordinates and frames and the time (which the cache's record already belongs to):
    /// the value is the one `make` would compute, bit for bit. A fresh expansion (no cache)
    /// always calls `make`.
    ///
    /// # Errors
    /// Those of `make`.
    pub fn shared<T: Clone + 'static>(
        &self,
        key: &CacheKey,
        make: impl FnOnce() -> Result<T, LagrangeError>,
    ) -> Result<T, LagrangeError> {
        let Some(shared) = self.shared else {
            return make();
        };
        if let Some(v) = shared.get::<T>(key) {
            return Ok(v);
        }
        let v = make()?;
        shared.put(key.clone(), v.clone());
        Ok(v)
    }

    /// The id of the frame called `name`, if evaluated.
    #[must_use]
    pub fn find_frame(&self, name: &str) -> Option<FrameId> {
        self.frame_names
            .iter()
            .take(self.frames.len())
            .position(|n| n == name)
            .map(FrameId)
    }
}

/// The energies, dissipation function and generalized forces one component contributes, all as
/// second-order series in (δq, δq̇).
#[derive(Debug, Clone, PartialEq)]
pub struct Contribution {
    /// Kinetic energy T (J).
    pub kinetic: Series,
    /// Potential energy U (J).
    pub potential: Series,
    /// Rayleigh dissipation function R (W); its generalized force is −∂R/∂q̇.
    pub dissipation: Series,
    /// Generalized force on each coordinate (N or N m), constant and linear parts used.
    pub forces: Vec<Series>,
    /// Mass (kg) reported for the mass-centre correction and gravity.
    pub mass: f64,
    /// First moment of mass Σ m r in inertial axes (kg m), with its rate Σ m v, the linear
    /// momentum (kg m/s).
    pub mass_moment: Vector3<Jet>,
}

impl Contribution {
    /// An empty contribution for a system with `dof` coordinates.
    #[must_use]
    pub fn new(dof: usize) -> Self {
        Self {
            kinetic: Series::constant(0.0),
            potential: Series::constant(0.0),
            dissipation: Series::constant(0.0),
            forces: vec![Series::constant(0.0); dof],
            mass: 0.0,
            mass_moment: Vector3::zeros(),
        }
    }

    /// Adds to the kinetic energy T (J).
    pub fn add_kinetic(&mut self, t: Series) {
        self.kinetic += t;
    }

    /// Adds to the potential energy U (J).
    pub fn add_potential(&mut self, u: Series) {
        self.potential += u;
    }

    /// Adds to the Rayleigh dissipation function R (W).
    pub fn add_dissipation(&mut self, r: Series) {
        self.dissipation += r;
    }

    /// Adds a generalized force on one coordinate (N or N m; a series in δq, δq̇ of which the
    /// constant and linear parts are used).
    ///
    /// # Errors
    /// [`LagrangeError::UnknownId`] for a coordinate outside the system.
    pub fn add_force(&mut self, coordinate: CoordId, force: Series) -> Result<(), LagrangeError> {
        let slot = self
            .forces
            .get_mut(coordinate.0)
            .ok_or(LagrangeError::UnknownId {
                what: "coordinate",
                index: coordinate.0,
            })?;
        *slot += force;
        Ok(())
    }

    /// Adds the generalized forces of forces `force[k]` (N or N m, first-order series) acting
    /// through displacements `through[k]` (m or rad, series in the coordinates): by virtual
    /// work, `Q_j += Σ_k force[k] · ∂through[k]/∂q_j`. Pairs beyond the shorter slice are
    /// ignored.
    pub fn add_virtual_work(&mut self, force: &[Series], through: &[Series]) {
        let dof = self.forces.len();
        for (f, x) in force.iter().zip(through) {
            let support: Vec<usize> = x.support().filter(|&j| j < dof).collect();
            for j in support {
                // Skip coordinates the displacement does not depend on (value or gradient).
                let d = x.partial(j);
                if d.max_abs_coefficient() != 0.0 {
                    self.forces[j].add_product(f, &d, 1.0);
                }
            }
        }
    }

    /// Reports a mass `mass` (kg) located at `position` (inertial axes, jet: position in m and
    /// velocity in m/s).
    pub fn add_mass(&mut self, mass: f64, position: &Vector3<Jet>) {
        self.mass += mass;
        for k in 0..3 {
            self.mass_moment[k] += position[k].scale(mass);
        }
    }

    /// Adds another contribution to this one.
    pub fn absorb(&mut self, other: &Self) {
        self.kinetic += &other.kinetic;
        self.potential += &other.potential;
        self.dissipation += &other.dissipation;
        for (a, b) in self.forces.iter_mut().zip(&other.forces) {
            *a += b;
        }
        self.mass += other.mass;
        for k in 0..3 {
            self.mass_moment[k] += &other.mass_moment[k];
        }
    }

    /// Whether every series is finite; the name of the first non-finite quantity otherwise.
    #[must_use]
    pub fn first_non_finite(&self) -> Option<&'static str> {
        if !self.kinetic.is_finite() {
            return Some("kinetic energy");
        }
        if !self.potential.is_finite() {
            return Some("potential energy");
        }
        if !self.dissipation.is_finite() {
            return Some("dissipation function");
        }
        if !self.forces.iter().all(Series::is_finite) {
            return Some("generalized force");
        }
        if !self
            .mass_moment
            .iter()
            .all(|j| j.value.is_finite() && j.rate.is_finite())
        {
            return Some("mass moment");
        }
        None
    }
}

/// A part of a model: contributes energies, dissipation and generalized forces.
///
/// # Writing a component
///
/// A component is any `Send + Sync` type that implements [`Component::contribute`]. It holds
/// the [`CoordId`]s and [`FrameId`](crate::FrameId)s it needs (obtained from the
/// [`System`](crate::System) when the model is assembled, e.g. in the component's
/// constructor, which may also declare new coordinates) and physical parameters in SI units.
/// In `contribute` it:
///
/// 1. reads coordinates as [`Jet`]s (`ctx.coordinate(id)`: value q₀ + δq and rate δq̇),
///    frames (`ctx.frame(id)`: orientation, angular velocity, origin position and velocity)
///    and the time (`ctx.time_jet()`), and computes positions, velocities and angular
///    velocities with ordinary arithmetic on [`Series`]/[`Jet`] — including the generic
///    rotation code of `nutate_kinematics`;
/// 2. adds its kinetic energy T, potential energy U and Rayleigh dissipation function R
///    (J, J and W) with [`Contribution::add_kinetic`], [`add_potential`](Contribution::add_potential),
///    [`add_dissipation`](Contribution::add_dissipation) — the generalized force of R is
///    `Q = −∂R/∂q̇`;
/// 3. adds non-conservative generalized forces that do not come from a Rayleigh function
///    (circulatory terms, follower forces) either per coordinate with
///    [`Contribution::add_force`] (a series in δq, δq̇: `Q_j = f_j − Σ D_jk q̇_k − Σ H_jk q_k`,
///    only its constant and linear parts are used) or as the virtual work of a force through a
///    displacement with [`Contribution::add_virtual_work`];
/// 4. reports its mass and first moment of mass with [`Contribution::add_mass`] so that the
///    system can refer the kinetic energy to the system mass centre (Eq. 7's
///    −(1/2m)|Σ m ρ̇|² terms) and apply uniform gravity.
///
/// Everything must be exact through second order in (δq, δq̇); series arithmetic guarantees
/// that as long as nothing is approximated by hand. The nominal motion has δq = δq̇ = 0; steady
/// nominal rates enter only through prescribed motion (spinning angles or explicit time).
///
/// ```
/// use nutate_lagrange::{Component, Context, Contribution, CoordId, LagrangeError, System};
///
/// /// A torsional spring U = ½ k (q − q_free)² (k in N m/rad).
/// struct Torsion { q: CoordId, k: f64, q_free: f64 }
///
/// impl Component for Torsion {
///     fn name(&self) -> &str { "torsion" }
///     fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
///         let stretch = ctx.coordinate(self.q)?.value - self.q_free;
///         out.add_potential((&stretch * &stretch).scale(0.5 * self.k));
///         Ok(())
///     }
/// }
///
/// let mut sys = System::new();
/// let q = sys.add_coordinate("theta", "demo").unwrap();
/// sys.add(nutate_lagrange::components::CoordinateInertia::new(q, 2.0).unwrap());
/// sys.add(Torsion { q, k: 8.0, q_free: 0.0 });
/// let lin = sys.linearize().unwrap();
/// assert!((lin.stiffness[(0, 0)] - 8.0).abs() < 1e-12);
/// assert!((lin.mass[(0, 0)] - 2.0).abs() < 1e-12);
/// ```
pub trait Component: Send + Sync {
    /// A short name used in error messages and listings.
    fn name(&self) -> &str;

    /// Adds this component's T, U, R, generalized forces and mass to `out`.
    ///
    /// # Errors
    /// Any [`LagrangeError`]; the system adds no context, so name the component in messages.
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError>;

    /// A complete description of this component: every parameter, coordinate and frame its
    /// contribution depends on, so that two components with the same key contribute the same
    /// series in the same model. An [`ExpansionCache`](crate::ExpansionCache) reuses the
    /// recorded contribution of a component whose key is unchanged. `None` (the default) means
    /// "always expand". Build it with [`CacheKey::new`] and [`CacheKey::with`] from every
    /// field (numbers are compared by their bits); for a component made of plain data,
    /// [`debug_key`] is also such a key, slower to build.
    fn cache_key(&self) -> Option<CacheKey> {
        None
    }

    /// The coefficients this component's contribution is linear in (a rotor's moments of
    /// inertia, a spring's stiffness, a dashpot's coefficient), with a key of everything
    /// else it depends on; `None` (the default) if there are none.
    ///
    /// Declaring them promises, for every value of the coefficients p,
    /// `contribute = part(Fixed) + Σ_k p_k · part(Unit(k))` in exact arithmetic
    /// ([`contribute_part`](Self::contribute_part)), and that the units report no mass. Then
    /// [`System::linearize_affine`](crate::System::linearize_affine) re-evaluates a rebuilt model
    /// whose components changed only in such coefficients from recorded linear maps, without
    /// expanding anything (docs/lagrange.md §9.7). The promise is checked numerically when the
    /// maps are recorded.
    fn linear_coefficients(&self) -> Option<LinearCoefficients> {
        None
    }

    /// One part of the contribution split by [`linear_coefficients`](Self::linear_coefficients):
    /// [`Part::Fixed`] is the contribution with every linear coefficient zero, [`Part::Unit`]`(k)`
    /// the contribution per unit of coefficient k alone (without the fixed part and without
    /// mass).
    ///
    /// # Errors
    /// [`LagrangeError::Unsupported`] (the default) for a component without linear
    /// coefficients; otherwise as [`contribute`](Self::contribute).
    fn contribute_part(
        &self,
        part: Part,
        ctx: &Context<'_>,
        out: &mut Contribution,
    ) -> Result<(), LagrangeError> {
        let _ = (part, ctx, out);
        Err(LagrangeError::Unsupported {
            component: self.name().into(),
            reason: "no linear coefficients to split the contribution by".into(),
        })
    }
}

/// The coefficients a component's contribution is linear in ([`Component::linear_coefficients`]).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearCoefficients {
    /// Everything the contribution depends on besides `values` (built as a
    /// [`Component::cache_key`] is), including which coefficients are present: two components
    /// with the same structure differ only in the values of their coefficients.
    pub structure: CacheKey,
    /// The coefficients (SI; each component documents its own).
    pub values: Vec<f64>,
}

/// A part of a contribution split by its linear coefficients ([`Component::contribute_part`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// The contribution with every linear coefficient zero.
    Fixed,
    /// The contribution per unit of the coefficient of this index alone.
    Unit(usize),
}

/// The `Debug` text of a component as its [`Component::cache_key`]: complete for a type whose
/// fields are all plain data with derived `Debug` (floating-point numbers print exactly, to
/// the last bit). A key built from the fields ([`CacheKey::with`]) costs a fraction of it.
pub fn debug_key<T: core::fmt::Debug>(component: &T) -> Option<CacheKey> {
    Some(CacheKey::new("Debug text").with(&format!("{component:?}")))
}
