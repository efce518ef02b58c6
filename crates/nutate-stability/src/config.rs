//! The satellite configuration (serde section `satellite`), SI units throughout.
//!
//! The embedded default is the TACSAT-I-class set of the project's physics notes §2. It is
//! *representative*, not the paper's: Cherchas's parameter tables (ref. 25) are not public.
//! Masses, lengths and coefficients are given there in the paper's English units and enter
//! here through `nutate-units`.

use crate::error::{StabilityError, finite, invalid, non_negative, positive};
use nutate_units::{ft_to_m, lb_ft2_to_kg_m2, lb_per_ft_to_kg_per_m, lb_to_kg};
use nutate_units::{
    lbf_s_ft2_to_pa_s, lbf_s_per_ft_to_n_s_per_m, slug_ft2_to_kg_m2, slug_ft3_to_kg_m3,
};
use serde::{Deserialize, Serialize};

/// The paper's spin rates [rad/s]: TACSAT I's 5.65 (54 rpm) and the paper's 7.65 and 9.65.
pub const PAPER_SPIN_RATES: [f64; 3] = [5.65, 7.65, 9.65];

/// The paper's damper coefficient c_d = 0.015 lb-s/ft, in N·s/m.
#[must_use]
pub fn paper_damper_coefficient() -> f64 {
    lbf_s_per_ft_to_n_s_per_m(0.015)
}

/// How a body with internal freedom (the damper pendulum, the fuel) takes part in the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyMode {
    /// Free to move relative to its carrier, with its own coordinates.
    Active,
    /// Rigidly locked to its carrier (mass and inertia kept, no coordinates, no damping):
    /// the paper's "damping efficiency of the damper reduced to zero".
    Locked,
    /// Removed from the satellite (no mass, no coordinates).
    Absent,
}

/// Inertia model of the rigid fuel body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FuelBodyModel {
    /// I_fa = I_ft = (2/5) m_f R_f² (the notes' approximation): a body whose free precession
    /// rate equals its spin rate, so the exact rotor-damping boundary is R = 1.
    Sphere,
    /// The exact rigid "napkin ring" left by the axial hollow: I_fa = m_f(2R_f² + 3r_f²)/5,
    /// I_ft = m_f(2R_f²/5 + r_f²/10).
    NapkinRing,
}

/// The rotor: an equivalent homogeneous cylinder (the paper varies R by its radius), or
/// explicit inertias.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RotorConfig {
    /// Rotor mass without fuel \[kg\].
    pub mass: f64,
    /// Cylinder height \[m\].
    pub height: f64,
    /// Cylinder radius \[m\] (ignored when `inertia_ratio` is set).
    pub radius: f64,
    /// Target inertia ratio R = I_s/√(I1 I2); when set the radius is solved for it.
    pub inertia_ratio: Option<f64>,
    /// Explicit spin-axis inertia about the rotor mass centre [kg·m²] (overrides the cylinder).
    pub spin_inertia: Option<f64>,
    /// Explicit transverse inertia about the rotor mass centre [kg·m²] (overrides the cylinder).
    pub transverse_inertia: Option<f64>,
    /// Static imbalance: transverse offset of the rotor mass centre from the spin axis \[m\].
    /// Must be zero (a spinning imbalance makes the nominal motion a non-equilibrium).
    pub imbalance: [f64; 2],
    /// Dynamic imbalance: products of inertia J13, J23 in rotor axes [kg·m²]. Must be zero.
    pub products_of_inertia: [f64; 2],
}

impl Default for RotorConfig {
    fn default() -> Self {
        Self {
            mass: lb_to_kg(1050.0),
            height: ft_to_m(5.5),
            radius: ft_to_m(4.5),
            inertia_ratio: None,
            spin_inertia: None,
            transverse_inertia: None,
            imbalance: [0.0; 2],
            products_of_inertia: [0.0; 2],
        }
    }
}

/// The despun platform with its antennas (origin of all positions: the rotor mass centre).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlatformConfig {
    /// Platform mass \[kg\].
    pub mass: f64,
    /// Inertia tensor about the platform mass centre in platform axes [kg·m²], rows of
    /// J = ∫(|r|²𝟙 − r rᵀ) dm (off-diagonals are minus the products of inertia).
    pub inertia: [[f64; 3]; 3],
    /// Mass centre relative to the rotor mass centre (x_ac, y_ac, z) \[m\]; x_ac = y_ac = 0 for
    /// the paper's decoupling.
    pub cm_position: [f64; 3],
}

impl Default for PlatformConfig {
    fn default() -> Self {
        let i = slug_ft2_to_kg_m2(100.0);
        Self {
            mass: lb_to_kg(330.0),
            inertia: [[i, 0.0, 0.0], [0.0, i, 0.0], [0.0, 0.0, i]],
            cm_position: [0.0, 0.0, ft_to_m(4.5)],
        }
    }
}

/// The despun array mount carrying two wings along ±a1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ArrayMountConfig {
    /// Distance of each wing root from the mount reference point along ±a1 \[m\].
    pub root_radius: f64,
    /// Height of the mount reference point above the rotor mass centre \[m\].
    pub height: f64,
    /// Transverse offset (x_pc, y_pc) of the mount reference point \[m\]; zero for decoupling.
    pub offset: [f64; 2],
    /// Cant angle λ1 of the array plane about a1 \[rad\]; zero for decoupling.
    pub cant_angle: f64,
}

impl Default for ArrayMountConfig {
    fn default() -> Self {
        Self {
            root_radius: ft_to_m(4.6),
            height: ft_to_m(2.0),
            offset: [0.0; 2],
            cant_angle: 0.0,
        }
    }
}

/// One rigid wing (two identical wings are mounted): blanket plate, booms along its edges and
/// a tip bar (Table 1 values by default).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RigidArrayConfig {
    /// Whether the arrays are mounted.
    pub enabled: bool,
    /// Wing length L \[m\] (Table 1: 18.2 ft).
    pub length: f64,
    /// Wing width b \[m\] (Table 1: 6 ft).
    pub width: f64,
    /// Blanket areal density σ [kg/m²] (Table 1: 0.25 lb/ft²).
    pub blanket_areal_density: f64,
    /// Boom line density m_b [kg/m] (Table 1: 0.195 lb/ft).
    pub boom_line_density: f64,
    /// Booms per wing, spread evenly across the width (edges for two).
    pub boom_count: u32,
    /// Tip-piece mass \[kg\] (a uniform bar across the width at the tip).
    pub tip_mass: f64,
}

impl Default for RigidArrayConfig {
    fn default() -> Self {
        Self {
            enabled: true,
            length: ft_to_m(18.2),
            width: ft_to_m(6.0),
            blanket_areal_density: lb_ft2_to_kg_m2(0.25),
            boom_line_density: lb_per_ft_to_kg_per_m(0.195),
            boom_count: 2,
            tip_mass: lb_to_kg(2.0),
        }
    }
}

/// The platform pendulum nutation damper (Eqs. 8–9), hinged on the spin axis, arm along +a3.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DamperConfig {
    /// Active, locked ("damping efficiency zero") or absent.
    pub mode: BodyMode,
    /// Particle mass m_d \[kg\].
    pub mass: f64,
    /// Arm length b_d \[m\].
    pub arm_length: f64,
    /// Hinge height above the rotor mass centre \[m\].
    pub hinge_height: f64,
    /// Dashpot coefficient c_d [N·s/m]; torque c_d b_d² δ̇ (Eq. 9).
    pub damping_coefficient: f64,
    /// Spring k_d [N·m/rad]; `None` = Cloutier's tuning k_d = m_d b_d² ω_N² (Eq. 3 ω_N).
    pub stiffness: Option<f64>,
}

impl Default for DamperConfig {
    fn default() -> Self {
        Self {
            mode: BodyMode::Active,
            mass: lb_to_kg(0.5),
            arm_length: ft_to_m(0.5),
            hinge_height: ft_to_m(5.0),
            damping_coefficient: paper_damper_coefficient(),
            stiffness: None,
        }
    }
}

/// The rotor fuel: a rigid body in a spherical cavity with an axial hollow, damped by the
/// Stokes boundary layer (Eqs. 10–12).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FuelConfig {
    /// Active, locked to the rotor, or absent.
    pub mode: BodyMode,
    /// Cavity radius R_f \[m\].
    pub cavity_radius: f64,
    /// Hollow ratio c = r_f/R_f in [0, 1).
    pub hollow_ratio: f64,
    /// Fuel density ρ_f [kg/m³].
    pub density: f64,
    /// Fuel viscosity μ [Pa·s].
    pub viscosity: f64,
    /// Calibration factor κ_f on the Stokes c_f (physics notes §2.4; 1 = pure Stokes).
    pub calibration_factor: f64,
    /// Explicit skin-friction coefficient c_f [N·s/m³]; `None` = κ_f (Ω_n ρ_f μ/2)^½ with
    /// Ω_n = |ω_N − ω_s|.
    pub skin_friction: Option<f64>,
    /// Inertia model of the fuel body.
    pub body: FuelBodyModel,
    /// Height of the cavity centre above the rotor mass centre \[m\] (on the spin axis).
    pub centre_height: f64,
}

impl Default for FuelConfig {
    fn default() -> Self {
        Self {
            mode: BodyMode::Active,
            cavity_radius: ft_to_m(0.8),
            hollow_ratio: 0.3,
            density: slug_ft3_to_kg_m3(1.96),
            viscosity: lbf_s_ft2_to_pa_s(2.03e-5),
            calibration_factor: 10.0,
            skin_friction: None,
            body: FuelBodyModel::Sphere,
            centre_height: 0.0,
        }
    }
}

/// Numerical settings of the analysis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AnalysisConfig {
    /// The paper's ε device [1/s]: a mode is unstable only if Re λ > ε.
    pub epsilon: f64,
    /// Largest accepted eigen-residual ‖Av − λv‖/(‖A‖‖v‖).
    pub residual_tolerance: f64,
}

impl Default for AnalysisConfig {
    fn default() -> Self {
        Self {
            epsilon: 1e-9,
            residual_tolerance: 1e-9,
        }
    }
}

/// The dual-spin satellite (serde section `satellite`), SI units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SatelliteConfig {
    /// Rotor spin rate ω_s relative to inertial (and to the despun platform) [rad/s].
    pub spin_rate: f64,
    /// Spin rates of the figure series (Figs. 5, 7, 10) [rad/s].
    pub spin_rates: Vec<f64>,
    /// The rotor.
    pub rotor: RotorConfig,
    /// The despun platform and antennas.
    pub platform: PlatformConfig,
    /// The array mount.
    pub array_mount: ArrayMountConfig,
    /// The (rigid) arrays.
    pub arrays: RigidArrayConfig,
    /// The nutation damper.
    pub damper: DamperConfig,
    /// The rotor fuel.
    pub fuel: FuelConfig,
    /// Numerical settings.
    pub analysis: AnalysisConfig,
    /// The flexible array (hybrid coordinates); disabled by default.
    pub flexible: crate::flexible::FlexibleConfig,
}

impl Default for SatelliteConfig {
    fn default() -> Self {
        Self {
            spin_rate: 7.65,
            spin_rates: PAPER_SPIN_RATES.to_vec(),
            rotor: RotorConfig::default(),
            platform: PlatformConfig::default(),
            array_mount: ArrayMountConfig::default(),
            arrays: RigidArrayConfig::default(),
            damper: DamperConfig::default(),
            fuel: FuelConfig::default(),
            analysis: AnalysisConfig::default(),
            flexible: crate::flexible::FlexibleConfig::default(),
        }
    }
}

impl SatelliteConfig {
    /// Every problem of the section, each naming field, value and constraint.
    #[must_use]
    pub fn validate(&self) -> Vec<StabilityError> {
        let mut out = Vec::new();
        let mut chk = |r: Result<f64, StabilityError>| {
            if let Err(e) = r {
                out.push(e);
            }
        };
        if self.spin_rate.is_finite() && self.spin_rate == 0.0 || !self.spin_rate.is_finite() {
            out_push_spin(&mut chk, self.spin_rate);
        } else if self.spin_rate < 0.0 {
            chk(Err(invalid(
                "satellite.spin_rate",
                self.spin_rate,
                "must be > 0 (the spin axis a3 points along the rotor spin)",
            )));
        }
        for (i, w) in self.spin_rates.iter().enumerate() {
            chk(positive(&format!("satellite.spin_rates[{i}]"), *w));
        }
        let r = &self.rotor;
        chk(positive("satellite.rotor.mass", r.mass));
        chk(positive("satellite.rotor.height", r.height));
        chk(positive("satellite.rotor.radius", r.radius));
        if let Some(x) = r.inertia_ratio {
            chk(positive("satellite.rotor.inertia_ratio", x));
        }
        if let Some(x) = r.spin_inertia {
            chk(positive("satellite.rotor.spin_inertia", x));
        }
        if let Some(x) = r.transverse_inertia {
            chk(positive("satellite.rotor.transverse_inertia", x));
        }
        for (i, x) in r
            .imbalance
            .iter()
            .chain(r.products_of_inertia.iter())
            .enumerate()
        {
            chk(finite(
                &format!("satellite.rotor.imbalance/products[{i}]"),
                *x,
            ));
        }
        let p = &self.platform;
        chk(positive("satellite.platform.mass", p.mass));
        for i in 0..3 {
            chk(finite(
                &format!("satellite.platform.cm_position[{i}]"),
                p.cm_position[i],
            ));
            for j in 0..3 {
                chk(finite(
                    &format!("satellite.platform.inertia[{i}][{j}]"),
                    p.inertia[i][j],
                ));
            }
        }
        if let Some(e) = crate::mass::check_inertia_tensor("satellite.platform.inertia", &p.inertia)
        {
            chk(Err(e));
        }
        let m = &self.array_mount;
        chk(non_negative(
            "satellite.array_mount.root_radius",
            m.root_radius,
        ));
        chk(finite("satellite.array_mount.height", m.height));
        chk(finite("satellite.array_mount.offset[0]", m.offset[0]));
        chk(finite("satellite.array_mount.offset[1]", m.offset[1]));
        chk(finite("satellite.array_mount.cant_angle", m.cant_angle));
        let a = &self.arrays;
        if a.enabled {
            chk(positive("satellite.arrays.length", a.length));
            chk(positive("satellite.arrays.width", a.width));
            chk(non_negative(
                "satellite.arrays.blanket_areal_density",
                a.blanket_areal_density,
            ));
            chk(non_negative(
                "satellite.arrays.boom_line_density",
                a.boom_line_density,
            ));
            chk(non_negative("satellite.arrays.tip_mass", a.tip_mass));
        }
        let d = &self.damper;
        if d.mode != BodyMode::Absent {
            chk(positive("satellite.damper.mass", d.mass));
            chk(positive("satellite.damper.arm_length", d.arm_length));
            chk(finite("satellite.damper.hinge_height", d.hinge_height));
            chk(non_negative(
                "satellite.damper.damping_coefficient",
                d.damping_coefficient,
            ));
            if let Some(k) = d.stiffness {
                chk(non_negative("satellite.damper.stiffness", k));
            }
        }
        let f = &self.fuel;
        if f.mode != BodyMode::Absent {
            chk(positive("satellite.fuel.cavity_radius", f.cavity_radius));
            if !(f.hollow_ratio.is_finite() && (0.0..1.0).contains(&f.hollow_ratio)) {
                chk(Err(invalid(
                    "satellite.fuel.hollow_ratio",
                    f.hollow_ratio,
                    "must lie in [0, 1)",
                )));
            }
            chk(positive("satellite.fuel.density", f.density));
            chk(non_negative("satellite.fuel.viscosity", f.viscosity));
            chk(non_negative(
                "satellite.fuel.calibration_factor",
                f.calibration_factor,
            ));
            if let Some(c) = f.skin_friction {
                chk(non_negative("satellite.fuel.skin_friction", c));
            }
            chk(finite("satellite.fuel.centre_height", f.centre_height));
        }
        chk(non_negative(
            "satellite.analysis.epsilon",
            self.analysis.epsilon,
        ));
        chk(positive(
            "satellite.analysis.residual_tolerance",
            self.analysis.residual_tolerance,
        ));
        out
    }

    /// The first problem of [`Self::validate`] as an error.
    ///
    /// # Errors
    /// The first problem found.
    pub fn check(&self) -> Result<(), StabilityError> {
        self.validate().into_iter().next().map_or(Ok(()), Err)
    }

    /// The paper's Fig. 10 configuration, rigid: damping only in the rotor (the damper's
    /// efficiency reduced to zero: the pendulum is locked to the platform), the default's
    /// asymmetric despun section (I1 ≠ I2) and symmetric rotor.
    #[must_use]
    pub fn fig10_rigid() -> Self {
        let mut c = Self::default();
        c.damper.mode = BodyMode::Locked;
        c
    }
}

fn out_push_spin(chk: &mut impl FnMut(Result<f64, StabilityError>), w: f64) {
    chk(Err(StabilityError::ZeroSpinRate { value: w }));
}
