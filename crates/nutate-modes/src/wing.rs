//! One wing as an appendage in hybrid coordinates: its rigid mass properties and its retained
//! fixed-base modes, about the wing root in wing axes (x along the wing, y across the width,
//! z normal to the array plane) — the [`nutate_core::ModalData`] the energy builder and the
//! satellite models consume, with each mode's class and index kept beside it.

use crate::config::{ArrayConfig, ModeClass};
use crate::error::ModesError;
use crate::memo::Memo;
use crate::wing_mode::WingMode;
use nalgebra::{Matrix3, Vector3};
use nutate_core::ModalData;
use serde::{Deserialize, Serialize};

/// Mass, first moment ∫ r dm and inertia ∫(|r|²𝟙 − r rᵀ) dm of one undeformed wing about its
/// root, wing axes (kg, kg·m, kg·m²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidWing {
    /// Mass (kg).
    pub mass: f64,
    /// First moment (kg·m).
    pub first_moment: Vector3<f64>,
    /// Inertia about the root (kg·m²).
    pub inertia: Matrix3<f64>,
}

impl ArrayConfig {
    /// The undeformed wing as a rigid body about its root (wing axes): the blanket (a plate
    /// L × W in the x–y plane), the two edge booms (thin rods along x at y = ±W/2) and the tip
    /// piece at x = L, a rigid body with the configured mass and roll (x) and pitch (y)
    /// inertias about its own centre and, lying in the array plane, yaw inertia
    /// J_z = J_x + J_y (perpendicular-axis theorem). This is the rigid part of every model
    /// that carries the wing, so the rigid and the flexible satellite have one wing; the mode
    /// sum rules converge to it ([`crate::shapes::sum_rule_limits`]).
    #[must_use]
    pub fn rigid_properties(&self) -> RigidWing {
        let (l, w) = (self.length, self.width);
        let blanket = self.blanket_areal_density * l * w;
        let booms = 2.0 * self.boom_line_density * l;
        let tip = self.tip_mass;
        let mass = blanket + booms + tip;
        let first = Vector3::new((blanket + booms) * l / 2.0 + tip * l, 0.0, 0.0);
        // About the root: ∫x² (x from 0 to L) and ∫y² (y across ±W/2), z = 0 in the plane.
        let x2 = (blanket + booms) * l * l / 3.0 + tip * l * l;
        let y2 = blanket * w * w / 12.0 + booms * w * w / 4.0;
        let (jx, jy) = (self.tip_roll_inertia, self.tip_pitch_inertia);
        let inertia = Matrix3::from_diagonal(&Vector3::new(y2 + jx, x2 + jy, x2 + y2 + jx + jy));
        RigidWing {
            mass,
            first_moment: first,
            inertia,
        }
    }

    /// The same array with a tip piece that is a thin uniform bar of mass `mass` (kg) across
    /// the width: roll inertia m W²/12 about the wing axis, pitch inertia 0 about its own
    /// length.
    #[must_use]
    pub fn with_tip_bar(mut self, mass: f64) -> Self {
        self.tip_mass = mass;
        self.tip_roll_inertia = mass * self.width * self.width / 12.0;
        self.tip_pitch_inertia = 0.0;
        self
    }
}

/// One wing's retained fixed-base modes (about the root, wing axes) and rigid properties:
/// computed once per array and mode counts, shared by every model that carries the wing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Wing {
    /// The array.
    pub array: ArrayConfig,
    /// Mode counts (bending, twisting, lateral); a zero count leaves a class out.
    pub counts: [usize; 3],
    /// The modes, bending then twisting then lateral.
    pub modes: Vec<WingMode>,
}

impl Wing {
    /// The first `counts` = (n_bending, n_twisting, n_lateral) modes of `array` (its own
    /// mode-count fields are not used).
    ///
    /// # Errors
    /// An invalid array (every problem of [`ArrayConfig::validate`] for the classes asked
    /// for) or a mode-shape failure.
    pub fn new(array: &ArrayConfig, counts: [usize; 3]) -> Result<Self, ModesError> {
        // Asked again for the same array by every point of a sweep that leaves it unchanged
        // (crate::memo).
        static KEPT: Memo<Result<Wing, ModesError>> = Memo::new();
        let mut key = array.bits();
        key.extend(counts.map(|n| n as u64));
        KEPT.get_or(key, || Self::compute(array, counts))
    }

    /// [`new`](Self::new) computed afresh, the array's validation included, without the
    /// record of earlier answers that `new` keeps: the same wing, at the full cost (what a
    /// benchmark of the mode computation measures).
    ///
    /// # Errors
    /// As [`new`](Self::new).
    pub fn compute(array: &ArrayConfig, counts: [usize; 3]) -> Result<Self, ModesError> {
        // The array's own count fields must only pass its validation (≥ 1), also for a class
        // left out here.
        let mut probe = array.clone();
        probe.bending_modes = counts[0].max(1);
        probe.twisting_modes = counts[1].max(1);
        probe.lateral_modes = counts[2].max(1);
        if let Some(e) = probe.validate_afresh().into_iter().next() {
            return Err(e);
        }
        let mut modes = Vec::new();
        for (class, n) in ModeClass::ALL.into_iter().zip(counts) {
            if n > 0 {
                modes.extend(crate::shapes::modal_data(
                    &probe,
                    class,
                    n,
                    &Vector3::zeros(),
                )?);
            }
        }
        Ok(Self {
            array: array.clone(),
            counts,
            modes,
        })
    }

    /// The wing as appendage modal data (rigid part of [`ArrayConfig::rigid_properties`]).
    #[must_use]
    pub fn modal_data(&self) -> ModalData {
        let r = self.array.rigid_properties();
        ModalData {
            mass: r.mass,
            first_moment: r.first_moment,
            inertia: r.inertia,
            modes: self.modes.iter().map(|m| m.mode.clone()).collect(),
            spin_integrals: None,
        }
    }

    /// The lowest fixed-base frequency of the retained modes (rad/s; ∞ without modes).
    #[must_use]
    pub fn lowest_frequency(&self) -> f64 {
        self.modes
            .iter()
            .map(|m| m.mode.frequency)
            .fold(f64::INFINITY, f64::min)
    }
}
