//! The satellite section of the description (serde section `satellite`), SI units: one type
//! per physical object. The wing is not here: it is the array section ([`ArrayConfig`],
//! `[array]`), configured once and carried by every model; the damper and the fuel are
//! `nutate-damping`'s own configurations.
//!
//! The embedded default is a TACSAT-I-class satellite (documented in `docs/stability.md`). It
//! is *representative*, not the paper's: Cherchas's parameter tables (the paper's ref. 25) are
//! not public. Masses, lengths and coefficients are given in the paper's English units and
//! enter here through `nutate-units`.

use crate::error::{SpacecraftError, invalid, within};
use nutate_damping::{BodyMode, DamperConfig, FuelConfig};
use nutate_modes::ModeClass;
use nutate_units::{ft_to_m, lb_to_kg, slug_ft2_to_kg_m2};
use serde::{Deserialize, Serialize};

#[cfg(doc)]
use nutate_modes::ArrayConfig;

/// Largest accepted rotor spin rate, rad/s (about 10 000 rpm, well above any spinning
/// satellite's).
pub const MAX_SPIN_RATE: f64 = 1e3;

/// The paper's spin rates (rad/s): TACSAT I's 5.65 (54 rpm) and the paper's 7.65 and 9.65.
pub const PAPER_SPIN_RATES: [f64; 3] = [5.65, 7.65, 9.65];

/// The paper's damper coefficient c_d = 0.015 lb-s/ft, in N·s/m.
#[must_use]
pub fn paper_damper_coefficient() -> f64 {
    nutate_damping::pendulum::paper_damping_coefficient()
}

/// The rotor: an equivalent homogeneous cylinder (the paper varies R by its radius), or
/// explicit inertias.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RotorConfig {
    /// Rotor mass without fuel (kg).
    pub mass: f64,
    /// Cylinder height (m).
    pub height: f64,
    /// Cylinder radius (m) (ignored when `inertia_ratio` is set).
    pub radius: f64,
    /// Target inertia ratio R = I_s/√(I1 I2); when set the radius is solved for it.
    pub inertia_ratio: Option<f64>,
    /// Explicit spin-axis inertia about the rotor mass centre (kg·m²; overrides the cylinder).
    pub spin_inertia: Option<f64>,
    /// Explicit transverse inertia about the rotor mass centre (kg·m²; overrides the cylinder).
    pub transverse_inertia: Option<f64>,
    /// Static imbalance: transverse offset of the rotor mass centre from the spin axis (m).
    /// Must be zero (a spinning imbalance makes the nominal motion a non-equilibrium).
    pub imbalance: [f64; 2],
    /// Dynamic imbalance: products of inertia J13, J23 in rotor axes (kg·m²). Must be zero.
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
    /// Platform mass (kg).
    pub mass: f64,
    /// Inertia tensor about the platform mass centre in platform axes (kg·m²), rows of
    /// J = ∫(|r|²𝟙 − r rᵀ) dm (off-diagonals are minus the products of inertia).
    pub inertia: [[f64; 3]; 3],
    /// Mass centre relative to the rotor mass centre (x_ac, y_ac, z) (m); x_ac = y_ac = 0 for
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

/// The despun array mount carrying two identical wings (the `[array]` section) along ±a1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ArrayMountConfig {
    /// Whether the two wings are mounted.
    pub mounted: bool,
    /// Distance of each wing root from the mount reference point along ±a1 (m).
    pub root_radius: f64,
    /// Height of the mount reference point above the rotor mass centre (m).
    pub height: f64,
    /// Transverse offset (x_pc, y_pc) of the mount reference point (m); zero for decoupling.
    pub offset: [f64; 2],
    /// Cant angle λ1 of the array plane about a1 (rad); zero for decoupling.
    pub cant_angle: f64,
}

impl Default for ArrayMountConfig {
    fn default() -> Self {
        Self {
            mounted: true,
            root_radius: ft_to_m(4.6),
            height: ft_to_m(2.0),
            offset: [0.0; 2],
            cant_angle: 0.0,
        }
    }
}

/// Number of retained fixed-base modes per class and per wing: (n_bend, n_twist, n_lat), the
/// paper's "(2,2,1)" notation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModeCounts {
    /// Bending modes ε (out of plane, uniform across the width).
    pub bending: usize,
    /// Twisting modes μ (rotation about the wing centreline).
    pub twisting: usize,
    /// Lateral modes ν (in the array plane).
    pub lateral: usize,
}

impl Default for ModeCounts {
    fn default() -> Self {
        Self::new(1, 1, 1)
    }
}

impl ModeCounts {
    /// (n_bend, n_twist, n_lat).
    #[must_use]
    pub const fn new(bending: usize, twisting: usize, lateral: usize) -> Self {
        Self {
            bending,
            twisting,
            lateral,
        }
    }

    /// The counts in class order (bending, twisting, lateral).
    #[must_use]
    pub const fn as_array(&self) -> [usize; 3] {
        [self.bending, self.twisting, self.lateral]
    }

    /// The count of one class.
    #[must_use]
    pub const fn count(&self, class: ModeClass) -> usize {
        match class {
            ModeClass::Bending => self.bending,
            ModeClass::Twisting => self.twisting,
            ModeClass::Lateral => self.lateral,
        }
    }

    /// The paper's label, e.g. `"(2,2,1)"`.
    #[must_use]
    pub fn label(&self) -> String {
        format!("({},{},{})", self.bending, self.twisting, self.lateral)
    }
}

/// Structural damping ratios of individual wing modes (serde section
/// `satellite.flexible.mode_damping`), fraction of critical, per class and 1-based mode index:
/// `bending = [0.002, 0.004]` gives the first bending mode ζ = 0.2 % and the second 0.4 %.
/// A class's list is empty (every mode takes [`FlexibleConfig::damping_ratio`]) or has exactly
/// one entry per retained mode of the class (`satellite.flexible.modes`); any other length is
/// refused by validation, never truncated. Both wings carry the same ζ for the same wing mode (the
/// wings are identical structures), so the symmetric and antisymmetric combinations of a
/// wing mode share it.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModeDamping {
    /// ζ of bending modes 1, 2, … (fraction of critical).
    pub bending: Vec<f64>,
    /// ζ of twisting modes 1, 2, … (fraction of critical).
    pub twisting: Vec<f64>,
    /// ζ of lateral modes 1, 2, … (fraction of critical).
    pub lateral: Vec<f64>,
}

impl ModeDamping {
    /// The list of one class.
    #[must_use]
    pub fn class(&self, class: ModeClass) -> &[f64] {
        match class {
            ModeClass::Bending => &self.bending,
            ModeClass::Twisting => &self.twisting,
            ModeClass::Lateral => &self.lateral,
        }
    }
}

/// Whether and how the wings flex (serde section `satellite.flexible`). `Default`: rigid
/// wings, (1,1,1) modes, 0 % damping. The wing itself is the `[array]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FlexibleConfig {
    /// Whether the wing modes enter the model (hybrid coordinates). The rigid part of the
    /// wing is the same either way ([`ArrayConfig::rigid_properties`]).
    pub enabled: bool,
    /// Modes per class and wing.
    pub modes: ModeCounts,
    /// Structural damping ζ of every wing mode without its own entry in `mode_damping`,
    /// fraction of critical (paper: 0 and 0.002).
    pub damping_ratio: f64,
    /// Per-mode structural damping overrides.
    pub mode_damping: ModeDamping,
}

impl Default for FlexibleConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            modes: ModeCounts::default(),
            damping_ratio: 0.0,
            mode_damping: ModeDamping::default(),
        }
    }
}

/// Largest number of modes per class accepted: 50 per class and wing is a state of
/// n = 10 + 20·50 = 1010 at most (an eigen-solve of about a second), far beyond the modes a
/// hybrid-coordinate model needs (the nutation eigenvalue changes by 4e-6 relative from 8 to
/// 20 modes per class).
pub const MAX_MODES_PER_CLASS: usize = 50;

impl FlexibleConfig {
    /// An enabled section with mode counts and one damping ratio (fraction of critical).
    #[must_use]
    pub fn new(modes: ModeCounts, damping_ratio: f64) -> Self {
        Self {
            enabled: true,
            modes,
            damping_ratio,
            mode_damping: ModeDamping::default(),
        }
    }

    /// ζ of wing mode `index` (1-based) of `class`: its `mode_damping` entry, else
    /// `damping_ratio` (fraction of critical).
    #[must_use]
    pub fn mode_damping_ratio(&self, class: ModeClass, index: usize) -> f64 {
        index
            .checked_sub(1)
            .and_then(|i| self.mode_damping.class(class).get(i).copied())
            .unwrap_or(self.damping_ratio)
    }

    /// Every problem of the section, each naming field and value (checked whether or not
    /// the section is enabled: a configuration that is valid stays valid when switched on).
    #[must_use]
    pub fn validate(&self) -> Vec<SpacecraftError> {
        let mut out = Vec::new();
        if let Err(e) = within(
            "satellite.flexible.damping_ratio",
            self.damping_ratio,
            0.0,
            1.0,
            "(fraction of critical)",
        ) {
            out.push(e);
        }
        for class in ModeClass::ALL {
            let list = self.mode_damping.class(class);
            let count = self.modes.count(class);
            if !list.is_empty() && list.len() != count {
                out.push(SpacecraftError::InvalidSetting {
                    field: format!("satellite.flexible.mode_damping.{}", class.name()),
                    constraint: format!(
                        "has {} entries but satellite.flexible.modes.{} = {count}: give none \
                         (all take satellite.flexible.damping_ratio) or exactly one per mode",
                        list.len(),
                        class.name()
                    ),
                });
            }
            for (i, &z) in list.iter().enumerate() {
                if let Err(e) = within(
                    format_args!("satellite.flexible.mode_damping.{}[{i}]", class.name()),
                    z,
                    0.0,
                    1.0,
                    "(fraction of critical)",
                ) {
                    out.push(e);
                }
            }
        }
        for class in ModeClass::ALL {
            let n = self.modes.count(class);
            if n > MAX_MODES_PER_CLASS {
                out.push(invalid(
                    &format!("satellite.flexible.modes.{}", class.name()),
                    n as f64,
                    &format!("must be at most {MAX_MODES_PER_CLASS}"),
                ));
            }
        }
        out
    }
}

/// Numerical settings of the analysis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AnalysisConfig {
    /// The paper's ε device (1/s): a mode is unstable only if Re λ > ε.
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
    /// Rotor spin rate ω_s relative to inertial (and to the despun platform) (rad/s).
    pub spin_rate: f64,
    /// Spin rates of the figure series (Figs. 5, 7, 10) (rad/s).
    pub spin_rates: Vec<f64>,
    /// The rotor.
    pub rotor: RotorConfig,
    /// The despun platform and antennas.
    pub platform: PlatformConfig,
    /// The array mount (the wings themselves are the `[array]` section).
    pub array_mount: ArrayMountConfig,
    /// The platform pendulum nutation damper (Eqs. 8–9).
    pub damper: DamperConfig,
    /// The rotor fuel (Eqs. 10–12).
    pub fuel: FuelConfig,
    /// Numerical settings.
    pub analysis: AnalysisConfig,
    /// Whether the wings flex (hybrid coordinates); rigid by default.
    pub flexible: FlexibleConfig,
}

impl Default for SatelliteConfig {
    fn default() -> Self {
        Self {
            spin_rate: 7.65,
            spin_rates: PAPER_SPIN_RATES.to_vec(),
            rotor: RotorConfig::default(),
            platform: PlatformConfig::default(),
            array_mount: ArrayMountConfig::default(),
            damper: DamperConfig::default(),
            fuel: FuelConfig::default(),
            analysis: AnalysisConfig::default(),
            flexible: FlexibleConfig::default(),
        }
    }
}

impl SatelliteConfig {
    /// Every problem of the section, each naming field, value and constraint.
    #[must_use]
    pub fn validate(&self) -> Vec<SpacecraftError> {
        let mut out = Vec::new();
        let mut chk = |r: Result<f64, SpacecraftError>| {
            if let Err(e) = r {
                out.push(e);
            }
        };
        if !self.spin_rate.is_finite() || self.spin_rate == 0.0 {
            chk(Err(SpacecraftError::ZeroSpinRate {
                value: self.spin_rate,
            }));
        } else if self.spin_rate < 0.0 {
            chk(Err(invalid(
                "satellite.spin_rate",
                self.spin_rate,
                "must be > 0 (the spin axis a3 points along the rotor spin)",
            )));
        } else {
            chk(within(
                "satellite.spin_rate",
                self.spin_rate,
                1e-6,
                MAX_SPIN_RATE,
                "rad/s",
            ));
        }
        if self.spin_rates.is_empty() || self.spin_rates.len() > 100 {
            out.push(SpacecraftError::InvalidSetting {
                field: "satellite.spin_rates".into(),
                constraint: format!(
                    "must list 1 to 100 spin rates (rad/s), has {}",
                    self.spin_rates.len()
                ),
            });
        }
        let mut chk = |r: Result<f64, SpacecraftError>| {
            if let Err(e) = r {
                out.push(e);
            }
        };
        for (i, w) in self.spin_rates.iter().enumerate() {
            chk(within(
                format_args!("satellite.spin_rates[{i}]"),
                *w,
                1e-6,
                MAX_SPIN_RATE,
                "rad/s",
            ));
        }
        let r = &self.rotor;
        chk(within("satellite.rotor.mass", r.mass, 1e-6, 1e7, "kg"));
        chk(within("satellite.rotor.height", r.height, 1e-3, 1e3, "m"));
        chk(within("satellite.rotor.radius", r.radius, 1e-3, 1e3, "m"));
        if let Some(x) = r.inertia_ratio {
            chk(within(
                "satellite.rotor.inertia_ratio",
                x,
                1e-3,
                1e3,
                "(dimensionless)",
            ));
        }
        if let Some(x) = r.spin_inertia {
            chk(within(
                "satellite.rotor.spin_inertia",
                x,
                1e-9,
                1e12,
                "kg m^2",
            ));
        }
        if let Some(x) = r.transverse_inertia {
            chk(within(
                "satellite.rotor.transverse_inertia",
                x,
                1e-9,
                1e12,
                "kg m^2",
            ));
        }
        // The nominal motion must be an equilibrium (as `Satellite::new` requires).
        for (name, values) in [
            ("satellite.rotor.imbalance", r.imbalance),
            ("satellite.rotor.products_of_inertia", r.products_of_inertia),
        ] {
            for (i, x) in values.iter().enumerate() {
                if *x != 0.0 {
                    chk(Err(invalid(
                        &format!("{name}[{i}]"),
                        *x,
                        "must be 0: a spinning imbalance makes the nominal motion a \
                         non-equilibrium",
                    )));
                }
            }
        }
        if self.fuel.mode != BodyMode::Absent {
            for i in 0..2 {
                let x = self.fuel.tank_position[i];
                if x != 0.0 {
                    chk(Err(invalid(
                        &format!("satellite.fuel.tank_position[{i}]"),
                        x,
                        "must be 0: a fuel tank off the spin axis whirls with the rotor",
                    )));
                }
            }
        }
        let p = &self.platform;
        chk(within("satellite.platform.mass", p.mass, 1e-6, 1e7, "kg"));
        for i in 0..3 {
            chk(within(
                format_args!("satellite.platform.cm_position[{i}]"),
                p.cm_position[i],
                -1e3,
                1e3,
                "m",
            ));
            for j in 0..3 {
                chk(within(
                    format_args!("satellite.platform.inertia[{i}][{j}]"),
                    p.inertia[i][j],
                    -1e12,
                    1e12,
                    "kg m^2",
                ));
            }
        }
        if let Some(e) = check_inertia_tensor("satellite.platform.inertia", &p.inertia) {
            chk(Err(e));
        }
        let m = &self.array_mount;
        chk(within(
            "satellite.array_mount.root_radius",
            m.root_radius,
            0.0,
            1e3,
            "m",
        ));
        chk(within(
            "satellite.array_mount.height",
            m.height,
            -1e3,
            1e3,
            "m",
        ));
        chk(within(
            "satellite.array_mount.offset[0]",
            m.offset[0],
            -1e3,
            1e3,
            "m",
        ));
        chk(within(
            "satellite.array_mount.offset[1]",
            m.offset[1],
            -1e3,
            1e3,
            "m",
        ));
        chk(within(
            "satellite.array_mount.cant_angle",
            m.cant_angle,
            -std::f64::consts::PI,
            std::f64::consts::PI,
            "rad",
        ));
        let keyed = |e: nutate_damping::DampingError| SpacecraftError::from(e.under("satellite."));
        if self.damper.mode != BodyMode::Absent {
            out.extend(self.damper.validate().into_iter().map(keyed));
        }
        if self.fuel.mode != BodyMode::Absent {
            out.extend(self.fuel.validate().into_iter().map(keyed));
        }
        let mut chk = |r: Result<f64, SpacecraftError>| {
            if let Err(e) = r {
                out.push(e);
            }
        };
        chk(within(
            "satellite.analysis.epsilon",
            self.analysis.epsilon,
            0.0,
            1.0,
            "1/s",
        ));
        // A relative eigen-residual is ~n ε ‖A‖ at best (Golub & Van Loan, 4th ed., §7.5.6):
        // a tolerance below 1e-12 (10⁴ ulps) is one no solver can meet on these models.
        chk(within(
            "satellite.analysis.residual_tolerance",
            self.analysis.residual_tolerance,
            1e-12,
            1e-2,
            "(relative eigen-residual)",
        ));
        out.extend(self.flexible.validate());
        out
    }

    /// The first problem of [`Self::validate`] as an error.
    ///
    /// # Errors
    /// The first problem found.
    pub fn check(&self) -> Result<(), SpacecraftError> {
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

/// The problem with a tensor that is not symmetric positive definite with the triangle
/// inequalities of a physical body, if any.
#[must_use]
pub fn check_inertia_tensor(field: &str, j: &[[f64; 3]; 3]) -> Option<SpacecraftError> {
    let m = nalgebra::Matrix3::from_fn(|r, c| j[r][c]);
    let asym = (m - m.transpose()).abs().max();
    let scale = m.abs().max().max(f64::MIN_POSITIVE);
    if asym.is_nan() || asym > 1e-12 * scale {
        return Some(invalid(field, asym, "inertia tensor must be symmetric"));
    }
    let eig = m.symmetric_eigen().eigenvalues;
    let (a, b, c) = (eig[0], eig[1], eig[2]);
    let min = a.min(b).min(c);
    if min.is_nan() || min <= 0.0 {
        return Some(invalid(field, min, "principal inertias must be > 0"));
    }
    // A real mass distribution satisfies I_i ≤ I_j + I_k for its principal moments.
    let tol = 1e-12 * (a + b + c);
    if a > b + c + tol || b > a + c + tol || c > a + b + tol {
        return Some(invalid(
            field,
            a.max(b).max(c),
            "principal inertias violate the triangle inequality I_i <= I_j + I_k",
        ));
    }
    None
}
