//! `nutate boundary` and `nutate sweep` on a `[vehicle]` description: what the paper
//! satellite's options mean for a spacecraft of any topology, answered by the generic
//! machinery of [`crate::api::vary`] (each point the configuration with a dotted key set,
//! validated and analysed, one `ExpansionCache` per run).
//!
//! - the damper coefficient c_d is `vehicle.dampers.<i>.pendulum.damping_coefficient` of the
//!   damper named by `--damper` (needed when there are several: [`damper_key`]);
//! - the spin rate ω_s is that of the vehicle's one spinning part: its only rotor
//!   (`vehicle.rotors.0.spin_rate`, relative to the bus) or, without rotors, the bus
//!   (`vehicle.bus.spin_rate`); with several rotors it is ambiguous ([`spin_key`]);
//! - the inertia ratio R = I_s/√(I1 I2) of the paper has no single meaning for a general
//!   vehicle (which rotor, which inertia varies with it): [`ratio_refusal`] names the keys
//!   to vary with `nutate vary` instead;
//! - the hand-derived reference assembly is the paper satellite's only
//!   ([`assembly_for_vehicle`]), and `--damper` has no meaning without a vehicle
//!   ([`only_for_vehicle`]).
//!
//! The computations themselves are [`crate::api::vehicle_stability`]'s.
//!
//! ```
//! let v = nutate_spacecraft::Vehicle::default();
//! // A vehicle without dampers has no c_d to vary.
//! assert!(nutate::api::vehicle::damper_key(&v, None).is_err());
//! ```

use crate::api::vary::VaryError;
use nutate_spacecraft::{AssemblyKind, Vehicle};

/// The dotted key of the damping coefficient c_d (N·s/m) of the damper `name` (`None`: the
/// vehicle's only damper), and that damper's name.
///
/// # Errors
/// [`VaryError::Damper`] naming the available dampers: none at all, several and no name,
/// or an unknown name.
pub fn damper_key(v: &Vehicle, name: Option<&str>) -> Result<(String, String), VaryError> {
    let available: Vec<String> = v.dampers.iter().map(|d| d.name.clone()).collect();
    let err = |given: &str, reason: &str| VaryError::Damper {
        given: given.into(),
        reason: reason.into(),
        available: available.clone(),
    };
    let index = match name {
        Some(n) => v
            .dampers
            .iter()
            .position(|d| d.name == n)
            .ok_or_else(|| err(n, "no pendulum damper of that name"))?,
        None => match v.dampers.len() {
            0 => return Err(err("(none)", "the vehicle has no pendulum damper to vary")),
            1 => 0,
            _ => {
                return Err(err(
                    "(none)",
                    "the vehicle has several pendulum dampers: name one with --damper",
                ));
            }
        },
    };
    Ok((
        format!("vehicle.dampers.{index}.pendulum.damping_coefficient"),
        v.dampers[index].name.clone(),
    ))
}

/// The dotted key of the vehicle's spin rate (rad/s): its only rotor's spin relative to the
/// bus, or, without rotors, the bus's own spin. `option` and `value` name what was given
/// (for the error).
///
/// # Errors
/// [`VaryError::NotForVehicle`] when the vehicle has several rotors, naming their keys.
pub fn spin_key(v: &Vehicle, option: &str, value: &str) -> Result<String, VaryError> {
    match v.rotors.len() {
        0 => Ok("vehicle.bus.spin_rate".into()),
        1 => Ok("vehicle.rotors.0.spin_rate".into()),
        _ => {
            let keys: Vec<String> = v
                .rotors
                .iter()
                .enumerate()
                .map(|(i, r)| format!("vehicle.rotors.{i}.spin_rate ({})", r.name))
                .collect();
            Err(VaryError::NotForVehicle {
                option: option.into(),
                value: value.into(),
                instead: format!(
                    "the vehicle has {} rotors, so the spin rate is ambiguous; set one with \
                     --set KEY=VALUE or vary it with `nutate vary sweep --key KEY`, KEY one of {}",
                    v.rotors.len(),
                    keys.join(", ")
                ),
            })
        }
    }
}

/// The refusal of an inertia-ratio option (`boundary ratio`, `boundary cd --ratio`,
/// `sweep --ratios`) on a vehicle, pointing to the dotted keys that `nutate vary` varies.
#[must_use]
pub fn ratio_refusal(v: &Vehicle, option: &str, value: &str) -> VaryError {
    let key = if v.rotors.is_empty() {
        "vehicle.bus.inertia.2.2 (the spin-axis moment: the major/minor-axis ratio)".to_string()
    } else {
        let keys: Vec<String> = (0..v.rotors.len())
            .map(|i| format!("vehicle.rotors.{i}.axial_inertia"))
            .collect();
        format!(
            "{} (a rotor's spin inertia) or vehicle.bus.inertia",
            keys.join(", ")
        )
    };
    VaryError::NotForVehicle {
        option: option.into(),
        value: value.into(),
        instead: format!(
            "the paper's inertia ratio R = I_s/sqrt(I1 I2) is defined for its one rotor and \
             despun platform (R is set by solving for the rotor radius), not for a general \
             vehicle; vary the inertia you mean by its dotted key: `nutate vary boundary --key \
             KEY --range LO:HI` (or `vary sweep`), KEY e.g. {key}"
        ),
    }
}

/// The refusal of `nutate boundary ratio` on a vehicle ([`ratio_refusal`]).
#[must_use]
pub fn boundary_ratio_refusal(v: &Vehicle) -> VaryError {
    ratio_refusal(v, "boundary ratio", "(the R boundary)")
}

/// `Ok` for the assembly of a vehicle (`nutate-lagrange` components), the refusal of the
/// hand-derived reference assembly, which exists for the paper's satellite only.
///
/// # Errors
/// [`VaryError::NotForVehicle`] for [`AssemblyKind::Reference`].
pub fn assembly_for_vehicle(assembly: AssemblyKind) -> Result<(), VaryError> {
    match assembly {
        AssemblyKind::Lagrange => Ok(()),
        AssemblyKind::Reference => Err(VaryError::NotForVehicle {
            option: "--assembly".into(),
            value: assembly.name().into(),
            instead: "the reference assembly is the hand-derived model of the paper's \
                      satellite; a vehicle is assembled from nutate-lagrange components \
                      (--assembly lagrange, the default)"
                .into(),
        }),
    }
}

/// `Ok` unless an option that selects a part of a `[vehicle]` description (`option`, e.g.
/// `--damper`, with its `value`) was given for the paper's satellite.
///
/// # Errors
/// [`VaryError::NeedsVehicle`] naming the option and its value.
pub fn only_for_vehicle(option: &str, value: Option<&str>) -> Result<(), VaryError> {
    match value {
        Some(v) => Err(VaryError::NeedsVehicle {
            option: option.into(),
            value: v.into(),
        }),
        None => Ok(()),
    }
}
