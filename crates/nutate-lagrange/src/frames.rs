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
use crate::frame_state::FrameId;
use crate::jet::Jet;
use crate::key::{CacheKey, KeyPart};
use nalgebra::Vector3;
use nutate_kinematics::{Axis, EulerSequence};
use std::sync::Arc;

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
    /// A frame with such an angle is never reused by an
    /// [`ExpansionCache`](crate::ExpansionCache): the closure's parameters are unknown.
    Custom(AngleFn),
    /// A [`Custom`](Self::Custom) angle with a complete description of what it depends on
    /// (every parameter the closure captures, e.g. `format!("{params:?}")`): two angles with
    /// the same description must be the same function, which lets an
    /// [`ExpansionCache`](crate::ExpansionCache) reuse the frames that contain it.
    Described {
        /// Everything the function depends on besides the context.
        description: String,
        /// The angle.
        angle: AngleFn,
    },
}

impl Angle {
    /// Whether the angle is known by its description alone (every variant but
    /// [`Custom`](Self::Custom)).
    #[must_use]
    pub fn is_described(&self) -> bool {
        !matches!(self, Self::Custom(_))
    }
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
            Self::Described { description, .. } => write!(f, "Described({description})"),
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
        Angle::Custom(f) | Angle::Described { angle: f, .. } => f(ctx),
    }
}

// The cache keys of the frame types (`crate::key`): with the types, so that the key module
// depends on no model module above it.

impl KeyPart for Offset {
    fn add_to(&self, key: &mut CacheKey) {
        let Self { fixed, along } = self;
        key.push(fixed).push(along);
    }
}

impl KeyPart for Angle {
    /// A [`Custom`](Angle::Custom) angle has no description: it is encoded as a marker only,
    /// and a model that contains one is never recorded (see `System::model_key`).
    fn add_to(&self, key: &mut CacheKey) {
        match self {
            Self::Fixed(a) => key.word(1).push(a),
            Self::Coordinate(c) => key.word(2).push(c),
            Self::Spinning {
                rate,
                phase,
                perturbation,
            } => key.word(3).push(rate).push(phase).push(perturbation),
            Self::Custom(_) => key.word(4),
            Self::Described { description, .. } => key.word(5).push(description),
        };
    }
}

impl KeyPart for FrameDef {
    fn add_to(&self, key: &mut CacheKey) {
        let Self {
            name,
            parent,
            origin,
            rotations,
        } = self;
        key.push(name).push(parent).push(origin).push(rotations);
    }
}
