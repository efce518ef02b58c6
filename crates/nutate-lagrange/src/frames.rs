//! Reference frames as functions of the coordinates and of time: orientation, absolute angular
//! velocity and origin position/velocity, all as second-order series.
//!
//! A frame is defined relative to a parent (or to the inertial reference frame N) by an origin
//! offset (in parent axes) and a chain of elementary frame rotations, each through an [`Angle`]
//! that may be fixed, a coordinate, a spinning angle ψ = ω t + β, or any expression of the
//! coordinates and time. Rotations use the passive convention of `nutate_kinematics`
//! (`v_child = R_n(θ) v_parent`); an Euler sequence is three such rotations
//! ([`FrameDef::euler`]).

use crate::component::Context;
use crate::coords::CoordId;
use crate::error::LagrangeError;
use crate::jet::Jet;
use crate::series::Series;
use nalgebra::{Matrix3, Vector3};
use nutate_kinematics::{Axis, EulerSequence, frame_rotation};
use std::sync::Arc;

/// Handle of a frame in a [`System`](crate::System).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct FrameId(pub usize);

/// A user-defined angle: any expression of the coordinates and time, returned as a [`Jet`]
/// (value in rad and its total rate in rad/s).
pub type AngleFn = Arc<dyn Fn(&Context<'_>) -> Result<Jet, LagrangeError> + Send + Sync>;

/// The angle of one elementary rotation.
#[derive(Clone)]
pub enum Angle {
    /// A constant angle (rad).
    Fixed(f64),
    /// A generalized coordinate (rad): value q₀ + δq, rate δq̇.
    Coordinate(CoordId),
    /// Prescribed steady spin plus an optional perturbation coordinate: ψ = rate·t + phase + β,
    /// ψ̇ = rate + β̇ (rate in rad/s, phase in rad). The paper's ψ₃ = ω_s t + β.
    Spinning {
        /// Nominal spin rate ω (rad/s).
        rate: f64,
        /// Phase at t = 0 (rad).
        phase: f64,
        /// The perturbation coordinate β, if the spin angle is free.
        perturbation: Option<CoordId>,
    },
    /// Any expression of the coordinates and time (e.g. the paper's Eq. 11 transformation).
    Custom(AngleFn),
}

impl core::fmt::Debug for Angle {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Fixed(a) => write!(f, "Fixed({a})"),
            Self::Coordinate(c) => write!(f, "Coordinate({})", c.0),
            Self::Spinning {
                rate,
                phase,
                perturbation,
            } => write!(f, "Spinning({rate} t + {phase} + {perturbation:?})"),
            Self::Custom(_) => write!(f, "Custom(..)"),
        }
    }
}

/// A position relative to a frame origin, in that frame's axes (m): a fixed vector plus
/// coordinates times fixed directions, `r = fixed + Σ q_k e_k`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Offset {
    /// The fixed part (m, frame axes).
    pub fixed: Vector3<f64>,
    /// Coordinates (m) and the unit (or scaled) directions they move along.
    pub along: Vec<(CoordId, Vector3<f64>)>,
}

impl Offset {
    /// A fixed offset (m).
    #[must_use]
    pub fn fixed(x: f64, y: f64, z: f64) -> Self {
        Self {
            fixed: Vector3::new(x, y, z),
            along: Vec::new(),
        }
    }

    /// Adds a coordinate moving the point along `direction` (so `r += q·direction`).
    #[must_use]
    pub fn with(mut self, coordinate: CoordId, direction: Vector3<f64>) -> Self {
        self.along.push((coordinate, direction));
        self
    }

    /// The offset as a jet vector (value and rate, frame axes).
    ///
    /// # Errors
    /// [`LagrangeError::UnknownId`] for a coordinate of another system.
    pub fn jet(&self, ctx: &Context<'_>) -> Result<Vector3<Jet>, LagrangeError> {
        let mut r = self.fixed.map(Jet::constant);
        for (id, e) in &self.along {
            let q = ctx.coordinate(*id)?;
            for k in 0..3 {
                if e[k] != 0.0 {
                    r[k] += q.scale(e[k]);
                }
            }
        }
        Ok(r)
    }
}

/// The definition of a frame: parent (None = inertial frame N), origin offset in parent axes,
/// then elementary rotations applied in order about the newest axes.
#[derive(Debug, Clone)]
pub struct FrameDef {
    /// Unique frame name.
    pub name: String,
    /// The parent frame; `None` for the inertial frame.
    pub parent: Option<FrameId>,
    /// Position of this frame's origin relative to the parent origin, in parent axes (m).
    pub origin: Offset,
    /// Elementary rotations from the parent to this frame, applied in order.
    pub rotations: Vec<(Axis, Angle)>,
}

impl FrameDef {
    /// A frame with the same origin and orientation as its parent; add rotations and an
    /// offset with the builder methods.
    #[must_use]
    pub fn new(name: &str, parent: Option<FrameId>) -> Self {
        Self {
            name: name.into(),
            parent,
            origin: Offset::default(),
            rotations: Vec::new(),
        }
    }

    /// Sets the origin offset (parent axes, m).
    #[must_use]
    pub fn at(mut self, origin: Offset) -> Self {
        self.origin = origin;
        self
    }

    /// Appends an elementary rotation.
    #[must_use]
    pub fn rotate(mut self, axis: Axis, angle: Angle) -> Self {
        self.rotations.push((axis, angle));
        self
    }

    /// Appends an Euler sequence: `angles[k]` about `sequence.axes()[k]`, in order (so for the
    /// paper's 3-2-1 sequence pass `[α3, α2, α1]`).
    #[must_use]
    pub fn euler(mut self, sequence: EulerSequence, angles: [Angle; 3]) -> Self {
        for (axis, angle) in sequence.axes().into_iter().zip(angles) {
            self.rotations.push((axis, angle));
        }
        self
    }
}

/// A frame evaluated along the motion, as second-order series.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameState {
    /// Direction cosine matrix C_FN: maps inertial components to this frame's components
    /// (dimensionless).
    pub dcm: Matrix3<Series>,
    /// Absolute angular velocity of the frame in its own axes (rad/s).
    pub angular_velocity: Vector3<Series>,
    /// Origin position in inertial axes (m) with its velocity (m/s).
    pub origin: Vector3<Jet>,
}

impl FrameState {
    /// The inertial frame N.
    #[must_use]
    pub fn inertial() -> Self {
        Self {
            dcm: Matrix3::identity(),
            angular_velocity: Vector3::zeros(),
            origin: Vector3::zeros(),
        }
    }

    /// Position (inertial axes, m) and velocity (m/s) of a point whose position relative to
    /// this frame's origin is `r` in this frame's axes (a jet: it may move in the frame):
    /// `p = o + C_FNᵀ r`, `ṗ = ȯ + C_FNᵀ (ṙ + ω × r)`.
    #[must_use]
    pub fn point(&self, r: &Vector3<Jet>) -> Vector3<Jet> {
        let w = &self.angular_velocity;
        // Local velocity ṙ + ω × r (frame axes), accumulated without temporaries.
        let mut local: [Series; 3] = core::array::from_fn(|k| r[k].rate.clone());
        for k in 0..3 {
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            local[k].add_product(&w[i], &r[j].value, 1.0);
            local[k].add_product(&w[j], &r[i].value, -1.0);
        }
        Vector3::from_fn(|k, _| {
            let mut pos = self.origin[k].value.clone();
            let mut vel = self.origin[k].rate.clone();
            for i in 0..3 {
                // (Cᵀ)_{k i} = C_{i k}
                let c = &self.dcm[(i, k)];
                pos.add_product(c, &r[i].value, 1.0);
                vel.add_product(c, &local[i], 1.0);
            }
            Jet::new(pos, vel)
        })
    }

    /// A point fixed in the frame at `r` (frame axes, m): its inertial position and velocity.
    #[must_use]
    pub fn fixed_point(&self, r: &Vector3<f64>) -> Vector3<Jet> {
        self.point(&r.map(Jet::constant))
    }

    /// The frame obtained by moving the origin by `offset` (this frame's axes, jets) and then
    /// applying the elementary rotations `(axis, angle)` in order:
    /// `C ← R_n(θ) C`, `ω ← R_n(θ) ω + θ̇ e_n`.
    #[must_use]
    pub fn child(&self, offset: &Vector3<Jet>, rotations: &[(Axis, Jet)]) -> Self {
        let origin = self.point(offset);
        let mut dcm = self.dcm.clone();
        let mut omega = self.angular_velocity.clone();
        for (axis, angle) in rotations {
            let r = frame_rotation(*axis, &angle.value);
            dcm = sparse_product(&r, &dcm);
            omega = sparse_product(&r, &omega);
            omega[axis.index()] += &angle.rate;
        }
        Self {
            dcm,
            angular_velocity: omega,
            origin,
        }
    }

    /// Whether every coefficient of the state is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.dcm.iter().all(Series::is_finite)
            && self.angular_velocity.iter().all(Series::is_finite)
            && self
                .origin
                .iter()
                .all(|j| j.value.is_finite() && j.rate.is_finite())
    }
}

/// `r · m` skipping the constant zeros and ones of `r` (an elementary rotation has five of
/// them), which makes the frame chain several times cheaper than a dense product of series.
fn sparse_product<const C: usize>(
    r: &Matrix3<Series>,
    m: &nalgebra::SMatrix<Series, 3, C>,
) -> nalgebra::SMatrix<Series, 3, C> {
    nalgebra::SMatrix::<Series, 3, C>::from_fn(|i, j| {
        let mut acc = Series::constant(0.0);
        for k in 0..3 {
            acc.add_product(&r[(i, k)], &m[(k, j)], 1.0);
        }
        acc
    })
}

/// Evaluates an angle in a context.
pub(crate) fn angle_jet(angle: &Angle, ctx: &Context<'_>) -> Result<Jet, LagrangeError> {
    match angle {
        Angle::Fixed(a) => Ok(Jet::constant(*a)),
        Angle::Coordinate(id) => ctx.coordinate(*id),
        Angle::Spinning {
            rate,
            phase,
            perturbation,
        } => ctx.spinning(*rate, *phase, *perturbation),
        Angle::Custom(f) => f(ctx),
    }
}
