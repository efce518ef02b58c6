//! The platform pendulum nutation damper (paper Eqs. 6/9, 8 and the tuning paragraph).
//!
//! A particle of mass m_d on a massless arm of length b_d hinged on the despun platform. Its
//! frame F_D follows the platform frame F_A through the Euler sequence (0, δ2, δ1) — 3-2-1 with
//! no third-axis turn — so C_DA = R1(δ1) R2(δ2); the arm lies along a fixed unit vector u of
//! F_D (nominally u expressed in F_A, default a3, the spin axis). The particle's position in
//! platform axes is `r_h + b_d C_DAᵀ u`. A torsion spring and a viscous dashpot act on the
//! angles:
//!
//! ```text
//! U = ½ k_d (δ1² + δ2²)            (Eq. 8; the paper's (as printed) "k_d(δ1²+δ2²)" lacks the ½)
//! Q_δi = −c_d b_d² δ̇i             (Eq. 9; the paper numbers it 6 a second time)
//! ```
//!
//! c_d (N·s/m) is the dashpot coefficient on the particle's tangential speed b_d δ̇, so the
//! torque is c_d b_d² δ̇. Cloutier's tuning (paper ref. 27) sets the damper's undamped frequency
//! √(k_d/(m_d b_d²)) equal to the rigid nutation frequency ω_N of Eq. 3.

use crate::DampingError;
use crate::dissipator::{Dissipator, rayleigh_power_factor};
use crate::error::{non_negative_damping, positive, within};
use crate::mode::BodyMode;
use nalgebra::{DMatrix, Vector3};
use serde::{Deserialize, Serialize};

/// How the damper spring k_d is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum DamperSpring {
    /// Cloutier's tuning: k_d = m_d b_d² ω_N² with ω_N the rigid nutation frequency (Eq. 3).
    Tuned,
    /// An explicit torsional stiffness k_d (N·m/rad).
    Stiffness(f64),
}

/// Pendulum damper parameters (serde section `satellite.damper`), SI — the workspace's one
/// description of a pendulum nutation damper.
///
/// `Default` is the TACSAT-I-class set of the project's default satellite (`docs/damping.md`):
/// m_d = 0.5 lb, b_d = 0.5 ft, hinge 5.0 ft along the spin axis a3 from the platform-frame
/// origin (the rotor mass centre in the default satellite), arm along +a3, tuned spring,
/// c_d = 0.015 lbf·s/ft (the paper's value, via `nutate-units`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DamperConfig {
    /// Active, locked to the platform ("damping efficiency zero") or absent.
    pub mode: BodyMode,
    /// Particle mass m_d (kg).
    pub mass: f64,
    /// Arm length b_d (m).
    pub arm_length: f64,
    /// Hinge position r_h in platform axes F_A (m), from the platform-frame origin.
    pub hinge_position: [f64; 3],
    /// Arm direction u in platform axes (normalised on use; needs a component along a3).
    pub arm_direction: [f64; 3],
    /// Spring: `"tuned"` or `{ stiffness = k_d }` (N·m/rad).
    pub spring: DamperSpring,
    /// Dashpot coefficient c_d (N·s/m) (≥ 0; 0 switches platform damping off).
    pub damping_coefficient: f64,
}

/// The paper's damper coefficient, 0.015 lbf·s/ft, in N·s/m.
#[must_use]
pub fn paper_damping_coefficient() -> f64 {
    nutate_units::lbf_s_per_ft_to_n_s_per_m(0.015)
}

impl Default for DamperConfig {
    fn default() -> Self {
        Self {
            mode: BodyMode::Active,
            mass: nutate_units::lb_to_kg(0.5),
            arm_length: nutate_units::ft_to_m(0.5),
            hinge_position: [0.0, 0.0, nutate_units::ft_to_m(5.0)],
            arm_direction: [0.0, 0.0, 1.0],
            spring: DamperSpring::Tuned,
            damping_coefficient: paper_damping_coefficient(),
        }
    }
}

/// Smallest admissible |a3 · u| of the normalised arm direction.
const MIN_AXIAL_COMPONENT: f64 = 1e-6;

impl DamperConfig {
    /// Every problem of the section, each naming field and value.
    #[must_use]
    pub fn validate(&self) -> Vec<DampingError> {
        let mut out = Vec::new();
        if let Err(e) = positive("damper.mass", self.mass)
            .and_then(|m| within("damper.mass", m, 1e-9, 1e4, "kg"))
        {
            out.push(e);
        }
        if !(self.arm_length.is_finite() && self.arm_length > 0.0) {
            out.push(DampingError::ZeroArm {
                value: self.arm_length,
            });
        } else if let Err(e) = within("damper.arm_length", self.arm_length, 1e-6, 1e2, "m") {
            out.push(e);
        }
        for (i, x) in self.hinge_position.iter().enumerate() {
            if let Err(e) = within(
                format_args!("damper.hinge_position[{i}]"),
                *x,
                -1e3,
                1e3,
                "m",
            ) {
                out.push(e);
            }
        }
        if let Err(e) = unit_arm(self.arm_direction) {
            out.push(e);
        }
        if let DamperSpring::Stiffness(k) = self.spring
            && let Err(e) = non_negative_damping("damper.spring.stiffness", k)
                .and_then(|k| within("damper.spring.stiffness", k, 0.0, 1e9, "N m/rad"))
        {
            out.push(e);
        }
        if let Err(e) = non_negative_damping("damper.damping_coefficient", self.damping_coefficient)
            .and_then(|c| within("damper.damping_coefficient", c, 0.0, 1e6, "N s/m"))
        {
            out.push(e);
        }
        out
    }

    /// The spring k_d (N·m/rad) for a configuration whose rigid nutation frequency is ω_N
    /// (rad/s) (used only by [`DamperSpring::Tuned`]: k_d = m_d b_d² ω_N², Eq. 3 + Cloutier).
    ///
    /// # Errors
    /// [`DampingError::Untunable`] if tuned and ω_N is zero or not finite.
    pub fn spring_stiffness(&self, nutation_frequency: f64) -> Result<f64, DampingError> {
        match self.spring {
            DamperSpring::Stiffness(k) => non_negative_damping("damper.spring.stiffness", k),
            DamperSpring::Tuned => {
                if nutation_frequency.is_finite() && nutation_frequency != 0.0 {
                    let (b, w) = (self.arm_length, nutation_frequency);
                    Ok(self.mass * b * b * w * w)
                } else {
                    Err(DampingError::Untunable { nutation_frequency })
                }
            }
        }
    }

    /// The resolved damper for nutation frequency ω_N (rad/s), with damper angles named
    /// `names` (δ1, δ2).
    ///
    /// # Errors
    /// The first problem of [`Self::validate`], or [`DampingError::Untunable`].
    pub fn damper(
        &self,
        nutation_frequency: f64,
        names: [&str; 2],
    ) -> Result<PendulumDamper, DampingError> {
        if let Some(e) = self.validate().into_iter().next() {
            return Err(e);
        }
        Ok(PendulumDamper {
            mass: self.mass,
            arm_length: self.arm_length,
            hinge_position: Vector3::from(self.hinge_position),
            arm_direction: unit_arm(self.arm_direction)?,
            stiffness: self.spring_stiffness(nutation_frequency)?,
            damping_coefficient: self.damping_coefficient,
            names: names.map(String::from),
        })
    }
}

fn unit_arm(u: [f64; 3]) -> Result<Vector3<f64>, DampingError> {
    let v = Vector3::from(u);
    let n = v.norm();
    if !(n.is_finite() && n > 0.0) {
        return Err(DampingError::InvalidParameter {
            field: "damper.arm_direction".into(),
            value: n,
            constraint: "norm must be finite and > 0".into(),
        });
    }
    let v = v / n;
    if v.z.abs() < MIN_AXIAL_COMPONENT {
        return Err(DampingError::DegenerateArmDirection {
            direction: u,
            axial: v.z,
        });
    }
    Ok(v)
}

/// A resolved pendulum damper: all parameters fixed, spring included.
#[derive(Debug, Clone, PartialEq)]
pub struct PendulumDamper {
    mass: f64,
    arm_length: f64,
    hinge_position: Vector3<f64>,
    arm_direction: Vector3<f64>,
    stiffness: f64,
    damping_coefficient: f64,
    names: [String; 2],
}

impl PendulumDamper {
    /// m_d (kg).
    #[must_use]
    pub fn mass(&self) -> f64 {
        self.mass
    }
    /// b_d (m).
    #[must_use]
    pub fn arm_length(&self) -> f64 {
        self.arm_length
    }
    /// Hinge position r_h in platform axes (m).
    #[must_use]
    pub fn hinge_position(&self) -> Vector3<f64> {
        self.hinge_position
    }
    /// Unit arm direction u (platform axes at δ = 0).
    #[must_use]
    pub fn arm_direction(&self) -> Vector3<f64> {
        self.arm_direction
    }
    /// k_d (N·m/rad).
    #[must_use]
    pub fn stiffness(&self) -> f64 {
        self.stiffness
    }
    /// c_d (N·s/m).
    #[must_use]
    pub fn damping_coefficient(&self) -> f64 {
        self.damping_coefficient
    }
    /// The damper angles' names (δ1, δ2).
    #[must_use]
    pub fn names(&self) -> &[String; 2] {
        &self.names
    }
    /// The damper's undamped frequency on a fixed base, ω_d = √(k_d/(m_d b_d²)) (rad/s).
    #[must_use]
    pub fn natural_frequency(&self) -> f64 {
        (self.stiffness / (self.mass * self.arm_length.powi(2))).sqrt()
    }
    /// The damping ratio ζ = c_d/(2 m_d ω_d) (infinite for a spring-less damper).
    #[must_use]
    pub fn damping_ratio(&self) -> f64 {
        self.damping_coefficient / (2.0 * self.mass * self.natural_frequency())
    }
    /// The particle's nominal position r_h + b_d u in platform axes (m).
    #[must_use]
    pub fn nominal_particle_position(&self) -> Vector3<f64> {
        self.hinge_position + self.arm_direction * self.arm_length
    }
    /// The particle's position in platform axes at damper angles δ (rad):
    /// `r_h + b_d C_DAᵀ u`, C_DA = R1(δ1) R2(δ2), generic so that a truncated series gives the
    /// second-order expansion. `R1`, `R2` are the frame rotations of `nutate-kinematics`.
    #[must_use]
    pub fn particle_position<S: nutate_kinematics::Real>(&self, delta: [&S; 2]) -> Vector3<S> {
        let c_da = nutate_kinematics::rot1(delta[0]) * nutate_kinematics::rot2(delta[1]);
        let u = self.arm_direction.map(S::from_f64);
        let arm = c_da.transpose() * u * S::from_f64(self.arm_length);
        self.hinge_position.map(S::from_f64) + arm
    }
    /// The spring stiffness matrix K = k_d 𝟙₂ on (δ1, δ2) (N·m/rad).
    #[must_use]
    pub fn stiffness_matrix(&self) -> DMatrix<f64> {
        DMatrix::identity(2, 2) * self.stiffness
    }
}

impl Dissipator for PendulumDamper {
    fn coordinates(&self) -> Vec<String> {
        self.names.to_vec()
    }
    fn damping_matrix(&self) -> DMatrix<f64> {
        DMatrix::identity(2, 2) * (self.damping_coefficient * self.arm_length.powi(2))
    }
    fn circulatory_matrix(&self) -> DMatrix<f64> {
        DMatrix::zeros(2, 2)
    }
    fn power_factor(&self) -> DMatrix<f64> {
        rayleigh_power_factor(&self.damping_matrix())
    }
}
