//! The array configuration section ([`ArrayConfig`]): every physical parameter of the model,
//! in SI, with the paper's Table 1 accepted in English units through [`Table1English`].

use crate::error::{ModesError, invalid};
use serde::{Deserialize, Serialize};

/// How the booms are joined to the rigid tip piece.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TipConnection {
    /// Booms hinged to the tip piece: zero boom moment at the tip.
    Pinned,
    /// Booms rigidly joined to a rigid tip bar: the boom tip slope is the bar's rotation.
    /// Bending: the bar pitches with inertia `tip_pitch_inertia`; twisting and lateral: the
    /// booms' tip slopes are held at zero (a rigid bar cannot give opposite slopes, and bar yaw
    /// would stretch the axially rigid booms).
    #[default]
    MomentConnected,
}

/// One of the three mode classes of the paper ("Solar Array Flexibility").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeClass {
    /// Out of plane; booms deflect equally; blanket deflection uniform across the width.
    Bending,
    /// Rotation about the array centreline; booms opposite; blanket linear across the width.
    Twisting,
    /// In the array plane; both booms deflect equally.
    Lateral,
}

impl ModeClass {
    /// The three classes in the paper's order.
    pub const ALL: [ModeClass; 3] = [ModeClass::Bending, ModeClass::Twisting, ModeClass::Lateral];

    /// Lower-case name ("bending", "twisting", "lateral").
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            ModeClass::Bending => "bending",
            ModeClass::Twisting => "twisting",
            ModeClass::Lateral => "lateral",
        }
    }
}

impl std::fmt::Display for ModeClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One FRUSA-type wing: two booms (clamped at the root, compressed by the blanket tension),
/// a tensioned blanket attached at the root and at the tip piece only, and a rigid tip piece.
///
/// SI throughout. Wing axes: x along the wing from the root, y across the width in the array
/// plane (booms at y = ±width/2), z normal to the array plane.
///
/// `Default` is the paper's low-frequency array (Fig. 6 caption: bending 0.513 Hz, twisting
/// 0.542 Hz, lateral 4.52 Hz first modes) as calibrated by this crate from Table 1's length,
/// width and densities with a 2 lb tip bar across the width (the wing of the default
/// satellite, `ArrayConfig::with_tip_bar`): see
/// [`crate::calibrate::calibrate_low_frequency_array`] and the test that re-runs it.
/// [`ArrayConfig::high_frequency`] gives the paper's high-frequency array. Both are named
/// configurations of this one type: the wing of every model (rigid or flexible) is an
/// `ArrayConfig`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ArrayConfig {
    /// Wing length L from root to tip piece, m (Table 1: 18.2 ft).
    pub length: f64,
    /// Blanket width W = boom spacing, m (Table 1: 6 ft).
    pub width: f64,
    /// Mass per unit length of one boom, kg/m (Table 1: 0.195 lb/ft).
    pub boom_line_density: f64,
    /// Bending stiffness EI of one boom (same in and out of plane), N·m²
    /// (Table 1: 3.32e5 lb·in²; the default is the calibrated value, see the type docs).
    pub boom_bending_stiffness: f64,
    /// Blanket mass per unit area σ, kg/m² (Table 1: 0.25 lb/ft²).
    pub blanket_areal_density: f64,
    /// Blanket longitudinal tension per unit width P, N/m. Each boom carries N = P·W/2.
    pub tension_per_width: f64,
    /// Effective in-plane shear stiffness of the blanket per unit width G·t, N/m: the lateral
    /// class treats the blanket as a string of tension (P + G·t)·W (see docs/modes.md).
    pub blanket_shear_stiffness: f64,
    /// Mass of the rigid tip piece, kg.
    pub tip_mass: f64,
    /// Roll inertia of the tip piece about the wing's x axis, kg·m² (twisting class).
    pub tip_roll_inertia: f64,
    /// Pitch inertia of the tip piece about the y axis (the bar's long axis), kg·m²
    /// (bending class, moment-connected tip only).
    pub tip_pitch_inertia: f64,
    /// Boom-to-tip connection.
    pub tip_connection: TipConnection,
    /// Number of bending modes wanted (≥ 1).
    pub bending_modes: usize,
    /// Number of twisting modes wanted (≥ 1).
    pub twisting_modes: usize,
    /// Number of lateral modes wanted (≥ 1).
    pub lateral_modes: usize,
}

/// Calibrated boom bending stiffness of the default (low-frequency) array, N·m².
/// Produced by [`crate::calibrate::calibrate_low_frequency_array`]; a test re-runs it.
pub const LOW_ARRAY_BOOM_STIFFNESS: f64 = 7_718.308_952_264_789;
/// Calibrated blanket tension per unit width of the default array, N/m.
pub const LOW_ARRAY_TENSION: f64 = 44.549_904_387_439_22;
/// Calibrated effective blanket shear stiffness of the default array, N/m.
pub const LOW_ARRAY_SHEAR_STIFFNESS: f64 = 13_899.115_679_535_595;

/// The admissible window of one array parameter: `min < value <= max` (or `min <= value`
/// when `min` is 0 and zero is allowed), in the SI unit `unit`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParameterRange {
    /// Dotted configuration key (section `array`).
    pub key: &'static str,
    /// Smallest admissible value (inclusive when `zero_allowed` and 0).
    pub min: f64,
    /// Largest admissible value (inclusive).
    pub max: f64,
    /// Whether zero is admissible (tip properties, shear stiffness).
    pub zero_allowed: bool,
    /// SI unit of the value.
    pub unit: &'static str,
}

impl ParameterRange {
    /// `Ok` inside the window, else the [`ModesError::InvalidParameter`] naming the key, the
    /// value and the window.
    ///
    /// # Errors
    /// Outside the window, or not finite.
    pub fn check(&self, value: f64) -> Result<(), ModesError> {
        let ok = value.is_finite()
            && value <= self.max
            && (value >= self.min || (self.zero_allowed && value == 0.0));
        if ok {
            return Ok(());
        }
        let window = if self.zero_allowed {
            format!("0 or in [{:e}, {:e}] {}", self.min, self.max, self.unit)
        } else {
            format!("in [{:e}, {:e}] {}", self.min, self.max, self.unit)
        };
        Err(invalid(
            self.key,
            value,
            &format!("must be finite and {window}"),
        ))
    }
}

/// The windows of the array's physical parameters, in field order. They bound what a
/// spacecraft wing can be (1 mm to 1 km long, up to 10 t/m of boom, …) with decades to spare
/// on both sides of every wing in the paper, and keep the frequency equations inside the
/// range where f64 arithmetic represents them: beyond about 1e100 kg/m² the first frequency
/// underflows to 0 Hz, beyond 1e100 kg/m the mode-count bisection overflows.
pub const PARAMETER_RANGES: [ParameterRange; 10] = [
    ParameterRange {
        key: "array.length",
        min: 1e-3,
        max: 1e3,
        zero_allowed: false,
        unit: "m",
    },
    ParameterRange {
        key: "array.width",
        min: 1e-3,
        max: 1e3,
        zero_allowed: false,
        unit: "m",
    },
    ParameterRange {
        key: "array.boom_line_density",
        min: 1e-6,
        max: 1e4,
        zero_allowed: false,
        unit: "kg/m",
    },
    ParameterRange {
        key: "array.boom_bending_stiffness",
        min: 1e-6,
        max: 1e12,
        zero_allowed: false,
        unit: "N m^2",
    },
    ParameterRange {
        key: "array.blanket_areal_density",
        min: 1e-6,
        max: 1e4,
        zero_allowed: false,
        unit: "kg/m^2",
    },
    ParameterRange {
        key: "array.tension_per_width",
        min: 1e-9,
        max: 1e9,
        zero_allowed: false,
        unit: "N/m",
    },
    ParameterRange {
        key: "array.blanket_shear_stiffness",
        min: 1e-9,
        max: 1e12,
        zero_allowed: true,
        unit: "N/m",
    },
    ParameterRange {
        key: "array.tip_mass",
        min: 1e-9,
        max: 1e6,
        zero_allowed: true,
        unit: "kg",
    },
    ParameterRange {
        key: "array.tip_roll_inertia",
        min: 1e-12,
        max: 1e9,
        zero_allowed: true,
        unit: "kg m^2",
    },
    ParameterRange {
        key: "array.tip_pitch_inertia",
        min: 1e-12,
        max: 1e9,
        zero_allowed: true,
        unit: "kg m^2",
    },
];

/// Mass of the default wing's tip piece, a thin bar across the width: 2 lb.
#[must_use]
pub fn default_tip_mass() -> f64 {
    nutate_units::lb_to_kg(2.0)
}

impl Default for ArrayConfig {
    fn default() -> Self {
        let mut a = Self::table1().with_tip_bar(default_tip_mass());
        a.boom_bending_stiffness = LOW_ARRAY_BOOM_STIFFNESS;
        a.tension_per_width = LOW_ARRAY_TENSION;
        a.blanket_shear_stiffness = LOW_ARRAY_SHEAR_STIFFNESS;
        a
    }
}

/// The paper's Table 1 in its own English units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table1English {
    /// Length, ft.
    pub length_ft: f64,
    /// Width, ft.
    pub width_ft: f64,
    /// Support boom mass density, lb/ft (pound-mass per foot).
    pub boom_density_lb_per_ft: f64,
    /// Support boom bending stiffness, lbf·in².
    pub boom_stiffness_lbf_in2: f64,
    /// Blanket mass density, lb/ft² (pound-mass per square foot).
    pub blanket_density_lb_per_ft2: f64,
    /// Blanket Young's modulus, psi (enters only through the implied thickness of
    /// [`crate::calibrate::implied_blanket_thickness`]).
    pub blanket_modulus_psi: f64,
}

impl Table1English {
    /// Table 1 exactly as printed.
    pub const PAPER: Table1English = Table1English {
        length_ft: 18.2,
        width_ft: 6.0,
        boom_density_lb_per_ft: 0.195,
        boom_stiffness_lbf_in2: 3.32e5,
        blanket_density_lb_per_ft2: 0.25,
        blanket_modulus_psi: 7.0e6,
    };

    /// Blanket Young's modulus in Pa.
    #[must_use]
    pub fn blanket_modulus_pa(&self) -> f64 {
        nutate_units::psi_to_pa(self.blanket_modulus_psi)
    }
}

impl ArrayConfig {
    /// An array from Table 1 in English units, with a blanket tension in lbf/ft; no tip piece,
    /// no blanket in-plane shear stiffness, moment-connected tip, 3 modes per class.
    /// The conversions happen here and nowhere else.
    #[must_use]
    pub fn from_table1_english(t: &Table1English, tension_lbf_per_ft: f64) -> Self {
        use nutate_units as u;
        ArrayConfig {
            length: u::ft_to_m(t.length_ft),
            width: u::ft_to_m(t.width_ft),
            boom_line_density: u::lb_per_ft_to_kg_per_m(t.boom_density_lb_per_ft),
            boom_bending_stiffness: u::lbf_in2_to_n_m2(t.boom_stiffness_lbf_in2),
            blanket_areal_density: u::lb_ft2_to_kg_m2(t.blanket_density_lb_per_ft2),
            tension_per_width: u::lbf_per_ft_to_n_per_m(tension_lbf_per_ft),
            blanket_shear_stiffness: 0.0,
            tip_mass: 0.0,
            tip_roll_inertia: 0.0,
            tip_pitch_inertia: 0.0,
            tip_connection: TipConnection::MomentConnected,
            bending_modes: 3,
            twisting_modes: 3,
            lateral_modes: 3,
        }
    }

    /// Table 1 as printed, at a blanket tension of 2.71 lbf/ft (the tension whose bare
    /// fixed–fixed string frequency is 0.513 Hz).
    #[must_use]
    pub fn table1() -> Self {
        Self::from_table1_english(&Table1English::PAPER, 2.71)
    }

    /// The paper's high-frequency array (Fig. 6 caption: 1.026 / 1.084 / 8.375 Hz first
    /// modes): the default array with tension and boom stiffness both ×4 (boom diameter ×2 at
    /// the same mass per length, I ∝ A·D²). Every bending and twisting frequency doubles
    /// exactly (scaling law, tested); the blanket shear stiffness does not scale, so the
    /// lateral frequency less than doubles.
    #[must_use]
    pub fn high_frequency() -> Self {
        let mut a = Self::default();
        a.tension_per_width *= 4.0;
        a.boom_bending_stiffness *= 4.0;
        a
    }

    /// Number of modes wanted for a class.
    #[must_use]
    pub fn modes_for(&self, class: ModeClass) -> usize {
        match class {
            ModeClass::Bending => self.bending_modes,
            ModeClass::Twisting => self.twisting_modes,
            ModeClass::Lateral => self.lateral_modes,
        }
    }

    /// Compression of one boom, N = P·W/2, in N.
    #[must_use]
    pub fn boom_compression(&self) -> f64 {
        self.tension_per_width * self.width / 2.0
    }

    /// Mass of one wing (two booms, blanket, tip piece), kg.
    #[must_use]
    pub fn wing_mass(&self) -> f64 {
        2.0 * self.boom_line_density * self.length
            + self.blanket_areal_density * self.width * self.length
            + self.tip_mass
    }

    /// Roll inertia of one wing about its x axis (the centreline), kg·m²: the sum-rule limit
    /// of the twisting class.
    #[must_use]
    pub fn wing_roll_inertia(&self) -> f64 {
        let half = self.width / 2.0;
        2.0 * self.boom_line_density * self.length * half * half
            + self.blanket_areal_density * self.length * self.width.powi(3) / 12.0
            + self.tip_roll_inertia
    }

    /// The real-valued parameters, in declaration order (that of [`PARAMETER_RANGES`]).
    pub(crate) fn real_parameters(&self) -> [f64; 10] {
        [
            self.length,
            self.width,
            self.boom_line_density,
            self.boom_bending_stiffness,
            self.blanket_areal_density,
            self.tension_per_width,
            self.blanket_shear_stiffness,
            self.tip_mass,
            self.tip_roll_inertia,
            self.tip_pitch_inertia,
        ]
    }

    /// Problems with the geometry, densities, stiffnesses and mode counts (not the tension
    /// against its critical value, which needs these to be valid first). Each parameter must
    /// lie in its [`PARAMETER_RANGES`] window, checked before anything is allocated or solved.
    pub(crate) fn parameter_problems(&self) -> Vec<ModesError> {
        let mut out = Vec::new();
        for (range, v) in PARAMETER_RANGES.iter().zip(self.real_parameters()) {
            if let Err(e) = range.check(v) {
                out.push(e);
            }
        }
        for class in ModeClass::ALL {
            let n = self.modes_for(class);
            if n == 0 || n > crate::MAX_MODES {
                out.push(invalid(
                    &format!("array.{}_modes", class.name()),
                    n as f64,
                    &format!("must be between 1 and {}", crate::MAX_MODES),
                ));
            }
        }
        out
    }
}
