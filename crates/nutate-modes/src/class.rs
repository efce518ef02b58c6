//! The class-reduced problem: each mode class is one "reduced boom" (the two booms moving as
//! the class prescribes), one string (the blanket), and one tip node with a translation V and
//! a boom-slope rotation θ. This module maps an [`ArrayConfig`] onto that common form.

use crate::config::{ArrayConfig, ModeClass, TipConnection};

/// Number of booms per wing (the class reduction assumes the two-boom FRUSA layout).
pub const BOOMS: f64 = 2.0;

/// What the tip node does in rotation (the boom tip slope θ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TipRotation {
    /// θ free: zero boom moment at the tip (pinned booms).
    Free,
    /// θ carries a rotary inertia J (kg·m²) of the tip bar (moment-connected bending).
    Inertia(f64),
    /// θ held at zero (moment-connected twisting and lateral).
    Clamped,
}

/// The reduced problem of one class, in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClassModel {
    /// The class.
    pub class: ModeClass,
    /// Length L, m.
    pub length: f64,
    /// EI of one boom, N·m².
    pub boom_stiffness: f64,
    /// Mass per length of one boom, kg/m.
    pub boom_line_density: f64,
    /// Axial compression of one boom N = P·W/2, N.
    pub compression: f64,
    /// Tension of the equivalent string T, N (P·W bending, P·W/3 twisting, (P + G·t)·W lateral).
    pub string_tension: f64,
    /// Mass per length of the equivalent string μ, kg/m (σ·W, σ·W/3, σ·W).
    pub string_line_density: f64,
    /// Mass of the tip node in translation, kg (M_t; 4·J_roll/W² for twisting).
    pub tip_mass: f64,
    /// Rotation condition of the tip node.
    pub tip_rotation: TipRotation,
}

impl ClassModel {
    /// The reduced problem of `class` for the array `a` (not validated here).
    #[must_use]
    pub fn new(a: &ArrayConfig, class: ModeClass) -> Self {
        let w = a.width;
        let moment = a.tip_connection == TipConnection::MomentConnected;
        let (string_tension, string_line_density, tip_mass, tip_rotation) = match class {
            ModeClass::Bending => (
                a.tension_per_width * w,
                a.blanket_areal_density * w,
                a.tip_mass,
                if moment {
                    TipRotation::Inertia(a.tip_pitch_inertia)
                } else {
                    TipRotation::Free
                },
            ),
            ModeClass::Twisting => (
                a.tension_per_width * w / 3.0,
                a.blanket_areal_density * w / 3.0,
                4.0 * a.tip_roll_inertia / (w * w),
                if moment {
                    TipRotation::Clamped
                } else {
                    TipRotation::Free
                },
            ),
            ModeClass::Lateral => (
                (a.tension_per_width + a.blanket_shear_stiffness) * w,
                a.blanket_areal_density * w,
                a.tip_mass,
                if moment {
                    TipRotation::Clamped
                } else {
                    TipRotation::Free
                },
            ),
        };
        ClassModel {
            class,
            length: a.length,
            boom_stiffness: a.boom_bending_stiffness,
            boom_line_density: a.boom_line_density,
            compression: a.boom_compression(),
            string_tension,
            string_line_density,
            tip_mass,
            tip_rotation,
        }
    }

    /// Wave speed of the equivalent string c = √(T/μ), m/s.
    #[must_use]
    pub fn string_wave_speed(&self) -> f64 {
        (self.string_tension / self.string_line_density).sqrt()
    }

    /// Dimensionless compression n = N·L²/EI.
    #[must_use]
    pub fn n_hat(&self) -> f64 {
        self.compression * self.length * self.length / self.boom_stiffness
    }

    /// Dimensionless string tension τ = T·L²/EI.
    #[must_use]
    pub fn tau_hat(&self) -> f64 {
        self.string_tension * self.length * self.length / self.boom_stiffness
    }

    /// Dimensionless boom frequency Ω = ω·L²·√(m_b/EI).
    #[must_use]
    pub fn omega_hat(&self, omega: f64) -> f64 {
        omega * self.length * self.length * (self.boom_line_density / self.boom_stiffness).sqrt()
    }

    /// Dimensionless string wavenumber κL = ω·L/c.
    #[must_use]
    pub fn kappa_l(&self, omega: f64) -> f64 {
        omega * self.length / self.string_wave_speed()
    }

    /// Dimensionless tip mass term M·ω²·L³/EI.
    #[must_use]
    pub fn tip_mass_hat(&self, omega: f64) -> f64 {
        self.tip_mass * omega * omega * self.length.powi(3) / self.boom_stiffness
    }

    /// Dimensionless tip rotary-inertia term J·ω²·L/EI (0 unless [`TipRotation::Inertia`]).
    #[must_use]
    pub fn tip_inertia_hat(&self, omega: f64) -> f64 {
        match self.tip_rotation {
            TipRotation::Inertia(j) => j * omega * omega * self.length / self.boom_stiffness,
            _ => 0.0,
        }
    }
}
