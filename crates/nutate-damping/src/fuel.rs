//! Rotor fuel: a rigid fuel body in a spherical cavity with a cylindrical vapour core, damped
//! by the viscous (Stokes) boundary layer on the wetted wall (paper Eqs. 10–12).
//!
//! # Model
//! The liquid fills a spherical cavity of radius R_f except an axial cylindrical hollow of
//! radius r_f = c R_f (the free surface of a spinning, partly filled tank). It moves as a rigid
//! body relative to the rotor through three small angles φ (rotor axes F_R → fuel axes F_F,
//! 3-2-1). The boundary layer on the wetted spherical zone resists that motion with the torque
//! (Eq. 10, with the paper's (as printed) typo corrected: it multiplies the *rates* φ̇)
//!
//! ```text
//! τ_f = −diag(I_s1 c_f, I_s1 c_f, I_s3 c_f) φ̇,      c_f = κ_f (Ω_n ρ_f μ / 2)^½,
//! I_s1 = (2/3) π R_f⁴ (4 − c²)(1 − c²)^½,   I_s3 = (4/3) π R_f⁴ (2 + c²)(1 − c²)^½.
//! ```
//!
//! c_f (N·s/m³) is the wall shear stress per unit slip velocity of an oscillating Stokes layer
//! of frequency Ω_n: μ/δ with δ = (2μ/(ρ_f Ω_n))^½. I_s1, I_s3 (m⁴) are ∫ d² dA over the wetted
//! spherical zone |z| ≤ R_f(1 − c²)^½ (d = distance from the axis; the inner cylinder is a free
//! surface and carries no shear) — derived in `docs/damping.md`.
//!
//! Eq. 11 re-expresses the relative tilt in despun axes: φ = C(ψ3) ξ with ψ3 = ω_s t + β the
//! rotor angle relative to the platform, which gives φ̇ = C (ξ̇ + ω_s S ξ) and, by virtual work,
//! the constant-coefficient generalized forces of Eq. 12 (the paper's (as printed) Q_ξ3 carries I_s1: a typo)
//!
//! ```text
//! Q_ξ1 = −D_f (ξ̇1 + ω_s ξ2),  Q_ξ2 = −D_f (ξ̇2 − ω_s ξ1),  Q_ξ3 = −D_f3 ξ̇3,
//! D_f = I_s1 c_f, D_f3 = I_s3 c_f:  damping D = D_f 𝟙 and circulatory H = D_f ω_s S.
//! ```

use crate::DampingError;
use crate::dissipator::Dissipator;
use crate::error::{finite, non_negative_damping, positive, within};
use crate::mode::BodyMode;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The calibration factor κ_f the default configuration uses (see [`FuelConfig`]).
pub const DEFAULT_CALIBRATION_FACTOR: f64 = 10.0;

/// Inertia model of the rigid fuel body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FuelBodyModel {
    /// I_fa = I_ft = (2/5) m_f R_f²: a body whose free precession rate equals its spin rate,
    /// so that the exact rotor-damping boundary is R = 1 (the model of the default).
    #[default]
    Sphere,
    /// The exact rigid "napkin ring" left by the axial hollow ([`FuelBody::napkin_ring`]):
    /// I_fa = m_f(2R_f² + 3r_f²)/5, I_ft = m_f(2R_f²/5 + r_f²/10).
    NapkinRing,
}

/// Rotor fuel parameters (serde section `satellite.fuel`), SI units — the workspace's one
/// description of the rotor fuel.
///
/// `Default` is the TACSAT-I-class set of the default satellite (`docs/damping.md`): hydrazine
/// (ρ_f = 1.96 slug/ft³, μ = 2.03e-5 lbf·s/ft²) in a spherical tank of radius 0.8 ft with
/// hollow ratio 0.3 centred on the rotor mass centre, κ_f = 10.
///
/// **Calibration factor κ_f.** The pure Stokes-layer value (κ_f = 1) makes hydrazine's
/// destabilising effect tiny (growth ≈ 1e-5 s⁻¹, hours). The paper's Fig. 5 shows an *upper*
/// c_d limit near its c_d = 0.015 lb-s/ft, which needs a rotor sink about ten times stronger:
/// κ_f = 10 (equivalently an effective viscosity ≈ 100 × hydrazine's, since c_f ∝ √μ, standing
/// for baffles, wall roughness and slosh that the Stokes model omits). It is a calibration
/// choice, not a measured value; set it to 1 for the pure model and 0 to switch fuel damping off.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FuelConfig {
    /// Active, locked to the rotor, or absent.
    pub mode: BodyMode,
    /// Radius R_f of the spherical cavity (m).
    pub cavity_radius: f64,
    /// Hollow ratio c = r_f/R_f of the axial vapour core, in [0, 1).
    pub hollow_ratio: f64,
    /// Fuel mass density ρ_f (kg/m³).
    pub density: f64,
    /// Fuel dynamic viscosity μ (Pa·s).
    pub viscosity: f64,
    /// Ω_n, the frequency of the fuel's oscillation relative to the cavity (rad/s); `None`
    /// means |ω_N − ω_s| (the nutation frequency seen in rotor axes).
    pub relative_frequency: Option<f64>,
    /// Calibration factor κ_f ≥ 0 multiplying the Stokes c_f (dimensionless).
    pub calibration_factor: f64,
    /// Explicit skin-friction coefficient c_f (N·s/m³); `None` means κ_f (Ω_n ρ_f μ/2)^½.
    pub skin_friction: Option<f64>,
    /// Inertia model of the rigid fuel body.
    pub body: FuelBodyModel,
    /// Centre of the cavity in rotor axes relative to the rotor mass centre (m).
    pub tank_position: [f64; 3],
}

impl Default for FuelConfig {
    fn default() -> Self {
        Self {
            mode: BodyMode::Active,
            cavity_radius: nutate_units::ft_to_m(0.8),
            hollow_ratio: 0.3,
            density: nutate_units::slug_ft3_to_kg_m3(1.96),
            viscosity: nutate_units::lbf_s_ft2_to_pa_s(2.03e-5),
            relative_frequency: None,
            calibration_factor: DEFAULT_CALIBRATION_FACTOR,
            skin_friction: None,
            body: FuelBodyModel::Sphere,
            tank_position: [0.0; 3],
        }
    }
}

impl FuelConfig {
    /// Every problem of the section, each naming field and value.
    #[must_use]
    pub fn validate(&self) -> Vec<DampingError> {
        let mut out = Vec::new();
        let mut push = |r: Result<f64, DampingError>| {
            if let Err(e) = r {
                out.push(e);
            }
        };
        push(
            positive("fuel.cavity_radius", self.cavity_radius)
                .and_then(|r| within("fuel.cavity_radius", r, 1e-6, 1e2, "m")),
        );
        push(hollow_ratio(self.hollow_ratio));
        push(
            positive("fuel.density", self.density)
                .and_then(|r| within("fuel.density", r, 1e-6, 1e5, "kg/m^3")),
        );
        push(
            non_negative_damping("fuel.viscosity", self.viscosity)
                .and_then(|v| within("fuel.viscosity", v, 0.0, 1e6, "Pa s")),
        );
        push(
            non_negative_damping("fuel.calibration_factor", self.calibration_factor)
                .and_then(|v| within("fuel.calibration_factor", v, 0.0, 1e6, "(dimensionless)")),
        );
        if let Some(w) = self.relative_frequency {
            push(
                non_negative_damping("fuel.relative_frequency", w)
                    .and_then(|v| within("fuel.relative_frequency", v, 0.0, 1e4, "rad/s")),
            );
        }
        if let Some(c) = self.skin_friction {
            push(
                non_negative_damping("fuel.skin_friction", c)
                    .and_then(|v| within("fuel.skin_friction", v, 0.0, 1e9, "N s/m^3")),
            );
        }
        for (i, x) in self.tank_position.iter().enumerate() {
            push(within(
                format_args!("fuel.tank_position[{i}]"),
                *x,
                -1e3,
                1e3,
                "m",
            ));
        }
        out
    }

    /// The first problem found by [`Self::validate`], as an error.
    fn check(&self) -> Result<(), DampingError> {
        self.validate().into_iter().next().map_or(Ok(()), Err)
    }

    /// The rigid fuel body (mass, inertia, position) to add to the rotor: the liquid of the
    /// cavity less its axial hollow ([`FuelBody::napkin_ring`]), with the napkin ring's own
    /// inertia or, for [`FuelBodyModel::Sphere`], a solid sphere's 0.4 m_f R_f² about every
    /// axis.
    ///
    /// # Errors
    /// The first problem of [`Self::validate`].
    pub fn body(&self) -> Result<FuelBody, DampingError> {
        self.check()?;
        let ring = FuelBody::napkin_ring(
            self.cavity_radius,
            self.hollow_ratio,
            self.density,
            self.tank_position,
        );
        Ok(match self.body {
            FuelBodyModel::NapkinRing => ring,
            FuelBodyModel::Sphere => {
                let i = 0.4 * ring.mass * self.cavity_radius * self.cavity_radius;
                FuelBody {
                    transverse_inertia: i,
                    axial_inertia: i,
                    ..ring
                }
            }
        })
    }

    /// Ω_n (rad/s): the override, or |ω_N − ω_s|.
    #[must_use]
    pub fn oscillation_frequency(&self, nutation_frequency: f64, spin_rate: f64) -> f64 {
        self.relative_frequency
            .unwrap_or((nutation_frequency - spin_rate).abs())
    }

    /// The skin-friction coefficient (N·s/m³): the explicit `skin_friction`, else
    /// c_f = κ_f (Ω_n ρ_f μ/2)^½ for a nutation frequency ω_N and rotor spin rate ω_s (rad/s)
    /// (Eq. 10; Ω_n = |ω_N − ω_s| unless `relative_frequency` overrides it).
    ///
    /// # Errors
    /// Invalid configuration, or non-finite ω_N, ω_s.
    pub fn skin_friction(
        &self,
        nutation_frequency: f64,
        spin_rate: f64,
    ) -> Result<f64, DampingError> {
        self.check()?;
        finite("nutation_frequency", nutation_frequency)?;
        finite("spin_rate", spin_rate)?;
        if let Some(c) = self.skin_friction {
            return Ok(c);
        }
        let omega_n = self.oscillation_frequency(nutation_frequency, spin_rate);
        Ok(self.calibration_factor * stokes_skin_friction(omega_n, self.density, self.viscosity))
    }

    /// The resolved fuel damper of Eq. 12 for a configuration with nutation frequency ω_N
    /// (rad/s) and rotor spin rate ω_s relative to the despun axes (rad/s), acting on the
    /// transverse despun-axis tilts named `names` (ξ1, ξ2).
    ///
    /// # Errors
    /// Invalid configuration, or non-finite ω_N, ω_s.
    pub fn damper(
        &self,
        nutation_frequency: f64,
        spin_rate: f64,
        names: [&str; 2],
    ) -> Result<FuelDamper, DampingError> {
        let c_f = self.skin_friction(nutation_frequency, spin_rate)?;
        let (i_s1, i_s3) = wetted_moments(self.cavity_radius, self.hollow_ratio)?;
        FuelDamper::new(
            i_s1 * c_f,
            i_s3 * c_f,
            spin_rate,
            names.map(String::from).to_vec(),
        )
    }
}

fn hollow_ratio(c: f64) -> Result<f64, DampingError> {
    if c.is_finite() && (0.0..1.0).contains(&c) {
        Ok(c)
    } else {
        Err(DampingError::HollowRatioOutOfRange { value: c })
    }
}

/// The wetted-area moments (I_s1, I_s3) (m⁴) of the spherical zone of radius R_f (m) left by
/// an axial hollow of ratio c (paper, after Eq. 10):
/// I_s1 = (2/3)πR_f⁴(4 − c²)(1 − c²)^½ about a transverse axis,
/// I_s3 = (4/3)πR_f⁴(2 + c²)(1 − c²)^½ about the spin axis.
///
/// # Errors
/// Non-positive radius, c outside [0, 1).
pub fn wetted_moments(cavity_radius: f64, hollow_ratio_c: f64) -> Result<(f64, f64), DampingError> {
    let r = positive("fuel.cavity_radius", cavity_radius)?;
    let c = hollow_ratio(hollow_ratio_c)?;
    let k = (1.0 - c * c).sqrt();
    let r4 = r.powi(4);
    Ok((
        2.0 / 3.0 * PI * r4 * (4.0 - c * c) * k,
        4.0 / 3.0 * PI * r4 * (2.0 + c * c) * k,
    ))
}

/// The Stokes-layer wall shear per unit slip velocity, (Ω_n ρ_f μ/2)^½ (N·s/m³), for an
/// oscillation frequency Ω_n (rad/s), density ρ_f (kg/m³) and viscosity μ (Pa·s) (κ_f = 1).
#[must_use]
pub fn stokes_skin_friction(oscillation_frequency: f64, density: f64, viscosity: f64) -> f64 {
    (oscillation_frequency.abs() * density * viscosity / 2.0).sqrt()
}

/// The rigid fuel body: the liquid of a spherical cavity less its axial hollow (a "napkin ring").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FuelBody {
    /// Fuel mass m_f (kg).
    pub mass: f64,
    /// Moment of inertia about a transverse axis through the cavity centre, I_ft (kg·m²).
    pub transverse_inertia: f64,
    /// Moment of inertia about the spin axis, I_fa (kg·m²).
    pub axial_inertia: f64,
    /// Cavity centre in rotor axes relative to the rotor mass centre (m).
    pub position: [f64; 3],
}

impl FuelBody {
    /// Exact mass properties of a sphere of radius R (m) less a coaxial cylinder of radius
    /// r = cR, density ρ (kg/m³): with h = R(1 − c²)^½ the half-height of the ring,
    /// m = (4/3)πρh³, I_fa = m(2R² + 3r²)/5, I_ft = m(2R²/5 + r²/10) (c = 0: the solid sphere's
    /// 2mR²/5). Arguments are assumed valid (see [`FuelConfig::body`]).
    #[must_use]
    pub fn napkin_ring(radius: f64, hollow_ratio_c: f64, density: f64, position: [f64; 3]) -> Self {
        let r_hole = hollow_ratio_c * radius;
        let h = radius * (1.0 - hollow_ratio_c * hollow_ratio_c).sqrt();
        let mass = 4.0 / 3.0 * PI * density * h.powi(3);
        Self {
            mass,
            transverse_inertia: mass * (0.4 * radius * radius + 0.1 * r_hole * r_hole),
            axial_inertia: mass * (0.4 * radius * radius + 0.6 * r_hole * r_hole),
            position,
        }
    }
}

/// S = [[0, 1], [−1, 0]]: the skew matrix of Eq. 12 (`S ξ = (ξ2, −ξ1)`).
#[must_use]
pub fn skew2() -> DMatrix<f64> {
    DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, 0.0])
}

/// Eq. 11: the rotor-axis tilt φ = C(ψ3) ξ of a despun-axis tilt ξ = (ξ1, ξ2, ξ3), with
/// C = [[cos ψ3, sin ψ3, 0], [−sin ψ3, cos ψ3, 0], [0, 0, 1]] and ψ3 (rad) the rotor angle.
#[must_use]
pub fn despun_to_rotor(psi3: f64, xi: [f64; 3]) -> [f64; 3] {
    let (s, c) = psi3.sin_cos();
    [c * xi[0] + s * xi[1], -s * xi[0] + c * xi[1], xi[2]]
}

/// The rotor-axis relative rate φ̇ = C(ψ3)(ξ̇ + ω_s S ξ) that Eq. 11 implies for a rotor spinning
/// at ψ̇3 = ω_s (rad/s) (third component ξ̇3) (rad/s).
#[must_use]
pub fn rotor_relative_rate(psi3: f64, spin_rate: f64, xi: [f64; 3], xi_dot: [f64; 3]) -> [f64; 3] {
    despun_to_rotor(
        psi3,
        [
            xi_dot[0] + spin_rate * xi[1],
            xi_dot[1] - spin_rate * xi[0],
            xi_dot[2],
        ],
    )
}

/// The fuel boundary-layer damper of Eq. 12 on the despun-axis fuel tilts.
///
/// Coordinates: (ξ1, ξ2) or (ξ1, ξ2, ξ3). `D = diag(D_f, D_f[, D_f3])`,
/// `H = D_f ω_s S` on (ξ1, ξ2); power `P = D_f |ξ̇ + ω_s S ξ|² + D_f3 ξ̇3²`, the heat of the
/// slip rate relative to the cavity.
#[derive(Debug, Clone, PartialEq)]
pub struct FuelDamper {
    transverse: f64,
    axial: f64,
    spin_rate: f64,
    names: Vec<String>,
}

impl FuelDamper {
    /// A fuel damper with transverse and axial coefficients D_f = I_s1 c_f, D_f3 = I_s3 c_f
    /// (N·m·s/rad), rotor spin rate relative to the despun axes ω_s (rad/s) and two (transverse
    /// only) or three coordinate names.
    ///
    /// # Errors
    /// Negative or non-finite coefficient, non-finite spin rate, not 2 or 3 names.
    pub fn new(
        transverse: f64,
        axial: f64,
        spin_rate: f64,
        names: Vec<String>,
    ) -> Result<Self, DampingError> {
        non_negative_damping("fuel.transverse_damping", transverse)?;
        non_negative_damping("fuel.axial_damping", axial)?;
        finite("spin_rate", spin_rate)?;
        if !(2..=3).contains(&names.len()) {
            return Err(DampingError::DimensionMismatch {
                what: "fuel coordinate names".into(),
                expected: 3,
                got: names.len(),
            });
        }
        Ok(Self {
            transverse,
            axial,
            spin_rate,
            names,
        })
    }

    /// The same damper acting also on the axial tilt ξ3 named `name` (damping D_f3 only).
    #[must_use]
    pub fn with_axial(mut self, name: &str) -> Self {
        self.names.truncate(2);
        self.names.push(name.to_string());
        self
    }

    /// D_f = I_s1 c_f (N·m·s/rad).
    #[must_use]
    pub fn transverse_damping(&self) -> f64 {
        self.transverse
    }

    /// D_f3 = I_s3 c_f (N·m·s/rad).
    #[must_use]
    pub fn axial_damping(&self) -> f64 {
        self.axial
    }

    /// ω_s (rad/s), the rotor rate relative to the despun axes.
    #[must_use]
    pub fn spin_rate(&self) -> f64 {
        self.spin_rate
    }

    /// The map [ξ; ξ̇] → slip rate φ̇ in the ψ3 = 0 rotor axes (a rotation away from the true
    /// one, which leaves the power unchanged), times √(coefficient) per row.
    fn slip_map(&self) -> DMatrix<f64> {
        let n = self.names.len();
        let mut b = DMatrix::zeros(n, 2 * n);
        let sq = self.transverse.sqrt();
        b[(0, n)] = sq;
        b[(0, 1)] = sq * self.spin_rate;
        b[(1, n + 1)] = sq;
        b[(1, 0)] = -sq * self.spin_rate;
        if n == 3 {
            b[(2, 2 * n - 1)] = self.axial.sqrt();
        }
        b
    }
}

impl Dissipator for FuelDamper {
    fn coordinates(&self) -> Vec<String> {
        self.names.clone()
    }

    fn damping_matrix(&self) -> DMatrix<f64> {
        let n = self.names.len();
        let mut d = DMatrix::zeros(n, n);
        d[(0, 0)] = self.transverse;
        d[(1, 1)] = self.transverse;
        if n == 3 {
            d[(2, 2)] = self.axial;
        }
        d
    }

    fn circulatory_matrix(&self) -> DMatrix<f64> {
        let n = self.names.len();
        let mut h = DMatrix::zeros(n, n);
        h.view_mut((0, 0), (2, 2))
            .copy_from(&(skew2() * (self.transverse * self.spin_rate)));
        h
    }

    fn power_factor(&self) -> DMatrix<f64> {
        self.slip_map()
    }
}
