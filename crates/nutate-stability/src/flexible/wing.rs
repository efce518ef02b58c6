//! One wing's fixed-base modes from `nutate-modes`, placed on the satellite: the two wings
//! (a on +a1, b on −a1), their symmetric and antisymmetric combinations, and the
//! angular-momentum coefficients about the system mass centre (Eq. 7's correction).
//!
//! **Wing placement.** `nutate-modes` wing axes are x along the wing from the root, y across
//! the width in the array plane, z normal to it. The array plane is a1–a3 (it contains the spin
//! axis), so wing a has x → a1, y → a3, z → −a2, and wing b is wing a turned by π about the spin
//! axis a3: x → −a1, y → a3, z → +a2. A cant λ1 about a1 turns both (as the rigid wing of
//! [`crate::satellite`]). Roots at the mount reference point ± root_radius along a1.
//!
//! **Combinations.** The mirror image of wing a's mode through the a2–a3 plane is s_c times
//! wing b's mode, with s_c = −1 for the out-of-plane classes (bending, twisting: the π turn
//! flips their normal) and +1 for lateral. With η_a = (η_s + η_n)/√2 and
//! η_b = s_c (η_s − η_n)/√2 the *symmetric* coordinate η_s moves the wings as mirror images
//! (both bend towards +a2; both twist the same way about a1; both deflect towards +a3) and the
//! *antisymmetric* η_n as opposites. The transformation is orthonormal, so modal masses and
//! stiffnesses stay diagonal, and P, H of a combination are (P_a ± s_c P_b)/√2.

use crate::config::ArrayMountConfig;
use crate::error::StabilityError;
use crate::mass::rot1;
use nalgebra::{Matrix3, Vector3};
use nutate_modes::shapes::{ModalData, modal_data};
use nutate_modes::{ArrayConfig, ModeClass};
use serde::Serialize;
use std::f64::consts::FRAC_1_SQRT_2;

/// Which wing combination a modal coordinate is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Symmetry {
    /// Mirror-image motion of the two wings (η_s).
    Symmetric,
    /// Opposite motion (η_n).
    Antisymmetric,
}

impl Symmetry {
    /// Short tag used in coordinate names.
    #[must_use]
    pub const fn tag(self) -> &'static str {
        match self {
            Self::Symmetric => "sym",
            Self::Antisymmetric => "anti",
        }
    }
}

/// The paper's coordinate letter of a class: ε bending, μ twisting, ν lateral.
#[must_use]
pub const fn class_symbol(class: ModeClass) -> &'static str {
    match class {
        ModeClass::Bending => "eps",
        ModeClass::Twisting => "mu",
        ModeClass::Lateral => "nu",
    }
}

/// The coordinate name of a wing-mode combination, e.g. `eps1_sym`, `mu2_anti`.
#[must_use]
pub fn combination_name(class: ModeClass, index: usize, symmetry: Symmetry) -> String {
    format!("{}{}_{}", class_symbol(class), index, symmetry.tag())
}

/// The name of wing mode (`class`, `index`) on one wing, e.g. `bending1` (the mode names of
/// [`lagrange_wing`]).
#[must_use]
pub fn wing_mode_name(class: ModeClass, index: usize) -> String {
    format!("{}{}", class.name(), index)
}

/// One modal coordinate of the two-wing array in satellite (platform) axes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SatelliteMode {
    /// Coordinate name, e.g. `eps1_sym`, `mu2_anti`.
    pub name: String,
    /// Mode class.
    pub class: ModeClass,
    /// 1-based index within the class.
    pub index: usize,
    /// Wing combination.
    pub symmetry: Symmetry,
    /// Fixed-base natural frequency ω_i (rad/s).
    pub frequency: f64,
    /// Modal mass m_i (kg) (1 for the mass-normalised shapes of `nutate-modes`).
    pub modal_mass: f64,
    /// Modal stiffness k_i = m_i ω_i² (N/m).
    pub modal_stiffness: f64,
    /// Momentum coefficient P_i = ∫ φ_i dm over both wings, platform axes (kg).
    pub momentum: Vector3<f64>,
    /// Angular-momentum coefficient H_i = ∫ (r − r_cm) × φ_i dm over both wings, about the
    /// system mass centre, platform axes (kg·m) (Eq. 7's mass-centre correction applied).
    pub angular_momentum: Vector3<f64>,
}

/// Wing axes → platform axes for wing a (+a1) or b (−a1), before the cant.
#[must_use]
pub fn wing_axes(on_positive_side: bool) -> Matrix3<f64> {
    if on_positive_side {
        Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0)
    } else {
        Matrix3::new(-1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0)
    }
}

/// Mirror sign s_c of a class (see the module docs).
#[must_use]
pub const fn mirror_sign(class: ModeClass) -> f64 {
    match class {
        ModeClass::Bending | ModeClass::Twisting => -1.0,
        ModeClass::Lateral => 1.0,
    }
}

/// The fixed-base modes of one wing (wing axes, angular momenta about the root), in class
/// order bending, twisting, lateral, `counts` of each (a zero count leaves a class out).
///
/// # Errors
/// Any `nutate-modes` failure, as [`StabilityError::Assembly`].
pub fn wing_modes(
    array: &ArrayConfig,
    counts: [usize; 3],
) -> Result<Vec<ModalData>, StabilityError> {
    // `modal_data` takes the count explicitly; the array's own count fields only have to pass
    // its validation (≥ 1), also for a class left out here.
    let mut array = array.clone();
    array.bending_modes = array.bending_modes.max(1);
    array.twisting_modes = array.twisting_modes.max(1);
    array.lateral_modes = array.lateral_modes.max(1);
    let mut out = Vec::new();
    for (class, n) in ModeClass::ALL.into_iter().zip(counts) {
        if n == 0 {
            continue;
        }
        let modes = modal_data(&array, class, n, &Vector3::zeros())
            .map_err(|e| StabilityError::Assembly(format!("array {class} modes: {e}")))?;
        out.extend(modes);
    }
    Ok(out)
}

/// Root position (platform axes, relative to the rotor mass centre) and axes of a wing.
#[must_use]
pub fn wing_frame(
    mount: &ArrayMountConfig,
    on_positive_side: bool,
) -> (Vector3<f64>, Matrix3<f64>) {
    let cant = rot1(mount.cant_angle);
    let origin = Vector3::new(mount.offset[0], mount.offset[1], mount.height);
    let sign = if on_positive_side { 1.0 } else { -1.0 };
    let root = origin + cant * Vector3::new(sign * mount.root_radius, 0.0, 0.0);
    (root, cant * wing_axes(on_positive_side))
}

/// Momentum and angular momentum (about `point`, platform axes) of one wing's mode.
fn placed(
    mode: &ModalData,
    mount: &ArrayMountConfig,
    positive: bool,
    point: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let (root, c) = wing_frame(mount, positive);
    let p = c * mode.momentum;
    // H about the point = C H_root + (root − point) × C P.
    let h = c * mode.angular_momentum + (root - point).cross(&p);
    (p, h)
}

/// The symmetric and antisymmetric satellite modes of every wing mode, with angular momenta
/// about `mass_centre` (platform axes, relative to the rotor mass centre, m).
#[must_use]
pub fn satellite_modes(
    wing: &[ModalData],
    mount: &ArrayMountConfig,
    mass_centre: &Vector3<f64>,
) -> Vec<SatelliteMode> {
    let mut out = Vec::with_capacity(2 * wing.len());
    for mode in wing {
        let s = mirror_sign(mode.class);
        let (pa, ha) = placed(mode, mount, true, mass_centre);
        let (pb, hb) = placed(mode, mount, false, mass_centre);
        for (sym, sign) in [(Symmetry::Symmetric, s), (Symmetry::Antisymmetric, -s)] {
            out.push(SatelliteMode {
                name: combination_name(mode.class, mode.index, sym),
                class: mode.class,
                index: mode.index,
                symmetry: sym,
                frequency: mode.frequency_rad_s,
                modal_mass: mode.modal_mass,
                modal_stiffness: mode.modal_mass * mode.frequency_rad_s * mode.frequency_rad_s,
                momentum: (pa + pb * sign) * FRAC_1_SQRT_2,
                angular_momentum: (ha + hb * sign) * FRAC_1_SQRT_2,
            });
        }
    }
    out
}

/// Rigid mass properties of one undeformed wing in wing axes about its root: mass (kg), first
/// moment ∫ r dm (kg·m), inertia ∫(|r|²𝟙 − r rᵀ) dm (kg·m²) — the same parts as the rigid wing
/// of [`crate::satellite`]: blanket plate, two edge booms (thin rods), tip bar across the width.
#[must_use]
pub fn wing_mass_properties(array: &ArrayConfig) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let (l, w) = (array.length, array.width);
    let blanket = array.blanket_areal_density * l * w;
    let booms = 2.0 * array.boom_line_density * l;
    let tip = array.tip_mass;
    let mass = blanket + booms + tip;
    let first = Vector3::new((blanket + booms) * l / 2.0 + tip * l, 0.0, 0.0);
    // About the root: x from 0 to L, y across ±W/2, z = 0 (plane).
    let x2 = (blanket + booms) * l * l / 3.0 + tip * l * l;
    let y2 = blanket * w * w / 12.0 + booms * w * w / 4.0 + tip * w * w / 12.0;
    let inertia = Matrix3::from_diagonal(&Vector3::new(y2, x2, x2 + y2));
    (mass, first, inertia)
}

/// One wing as `nutate-lagrange` modal-appendage data (wing axes, about the root): the rigid
/// wing of [`wing_mass_properties`] and the modes `wing` named `<class><index>` (e.g.
/// `bending1`). Attach it to the frame of [`wing_frame_def`].
#[must_use]
pub fn lagrange_wing(
    array: &ArrayConfig,
    wing: &[ModalData],
) -> nutate_lagrange::components::ModalData {
    let (mass, first, inertia) = wing_mass_properties(array);
    nutate_lagrange::components::ModalData {
        mass,
        first_moment: first.into(),
        inertia: [
            [inertia[(0, 0)], inertia[(0, 1)], inertia[(0, 2)]],
            [inertia[(1, 0)], inertia[(1, 1)], inertia[(1, 2)]],
            [inertia[(2, 0)], inertia[(2, 1)], inertia[(2, 2)]],
        ],
        modes: wing
            .iter()
            .map(|m| nutate_lagrange::components::ModeData {
                name: wing_mode_name(m.class, m.index),
                modal_mass: m.modal_mass,
                modal_stiffness: m.modal_mass * m.frequency_rad_s * m.frequency_rad_s,
                momentum: m.momentum.into(),
                angular_momentum: m.angular_momentum.into(),
            })
            .collect(),
    }
}

/// The wing frame as a `nutate-lagrange` frame definition on the platform frame `platform`
/// (positions relative to the platform frame origin, which must be the rotor mass centre as in
/// [`wing_frame`]): origin at the root, axes R1(λ1) (cant), then for wing b R3(π), then R1(π/2)
/// (child axes turned by +angle), so that its axes are [`wing_frame`]'s.
#[must_use]
pub fn wing_frame_def(
    name: &str,
    platform: nutate_lagrange::FrameId,
    mount: &ArrayMountConfig,
    on_positive_side: bool,
) -> nutate_lagrange::FrameDef {
    use nutate_lagrange::{Angle, Axis, FrameDef, Offset};
    let (root, _) = wing_frame(mount, on_positive_side);
    let mut def = FrameDef::new(name, Some(platform))
        .at(Offset::fixed(root.x, root.y, root.z))
        .rotate(Axis::One, Angle::Fixed(mount.cant_angle));
    if !on_positive_side {
        def = def.rotate(Axis::Three, Angle::Fixed(std::f64::consts::PI));
    }
    def.rotate(Axis::One, Angle::Fixed(std::f64::consts::FRAC_PI_2))
}
