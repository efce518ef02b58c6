//! A spacecraft of any topology as data — a bus, rigid bodies fixed to it, rotors, appendages
//! (rigid, the FRUSA array of `nutate-modes`, or modal data of a finite-element model),
//! pendulum dampers and fuel slugs — assembled through the `nutate-lagrange` component builder
//! (Likins' hybrid coordinates for the appendages) into the linear equations of the whole
//! vehicle about its nominal motion.
//!
//! Axes and units: SI throughout; positions in bus axes F_B from the bus frame origin; the
//! bus turns from inertial by 3-2-1 angles (α3, α2, α1), α3 spinning at `bus.spin_rate`
//! (0 for a despun platform, as in the paper). An orientation gives the DCM C of a part's
//! axes from its carrier's (v_part = C v_carrier, the attitude-matrix convention of
//! `nutate-kinematics`).
//!
//! ```
//! use nutate_spacecraft::vehicle::{Bus, Rotor, Vehicle};
//!
//! // A gyrostat: a despun bus with a rotor of spin momentum 3 N m s along a3.
//! let v = Vehicle {
//!     bus: Bus { mass: 100.0, inertia: [[20.0, 0.0, 0.0], [0.0, 20.0, 0.0], [0.0, 0.0, 10.0]], ..Bus::default() },
//!     rotors: vec![Rotor { name: "wheel".into(), mass: 5.0, axial_inertia: 0.3, transverse_inertia: 0.2, spin_rate: 10.0, ..Rotor::default() }],
//!     ..Vehicle::default()
//! };
//! let lin = v.linearize()?;
//! assert_eq!(lin.model.names(), ["alpha3", "alpha2", "alpha1", "wheel.beta"]);
//! # Ok::<(), nutate_spacecraft::SpacecraftError>(())
//! ```

mod build;
mod nutation;
mod parts;
mod preset;
pub mod tank;

pub use build::{CYCLIC_TOL, appendage_mode_count, cyclic_coordinates};
pub use parts::{
    Appendage, AppendageModel, Body, Bus, FRUSA_REFERENCE_MODES, FuelSlug, Orientation,
    PendulumDamper, Rotor,
};
pub use tank::FuelTank;

use crate::error::SpacecraftError;
use serde::{Deserialize, Serialize};

/// Where a part sits: the bus, or a rotor by name (then it spins with the rotor).
pub const BUS: &str = "bus";

/// A spacecraft description of any topology (see the module documentation).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Vehicle {
    /// A name for reports.
    pub name: String,
    /// The main body, whose attitude the 3-2-1 angles describe.
    pub bus: Bus,
    /// Further rigid bodies fixed to the bus (tanks, boxes, instruments).
    pub bodies: Vec<Body>,
    /// Rotors (spinning bodies of revolution) on the bus.
    pub rotors: Vec<Rotor>,
    /// Appendages on the bus or on a rotor.
    pub appendages: Vec<Appendage>,
    /// Pendulum dampers on the bus or on a rotor.
    pub dampers: Vec<PendulumDamper>,
    /// Fuel slugs inside rotors (the paper's boundary-layer model, Eqs. 10–12), each given
    /// by its parameters or by its tank.
    pub fuel: Vec<FuelSlug>,
}

impl Vehicle {
    /// Every problem of the description, each naming the field (`vehicle.rotors[0].axis`),
    /// the value and the constraint.
    #[must_use]
    pub fn validate(&self) -> Vec<SpacecraftError> {
        let mut out = self.bus.validate("vehicle.bus");
        for (i, b) in self.bodies.iter().enumerate() {
            out.extend(b.validate(&format!("vehicle.bodies[{i}]")));
        }
        for (i, r) in self.rotors.iter().enumerate() {
            out.extend(r.validate(&format!("vehicle.rotors[{i}]")));
        }
        for (i, a) in self.appendages.iter().enumerate() {
            out.extend(a.validate(&format!("vehicle.appendages[{i}]")));
        }
        for (i, d) in self.dampers.iter().enumerate() {
            out.extend(d.validate(&format!("vehicle.dampers[{i}]")));
        }
        for (i, f) in self.fuel.iter().enumerate() {
            out.extend(f.validate(&format!("vehicle.fuel[{i}]")));
        }
        out.extend(self.name_problems());
        out
    }

    /// The first problem of [`Self::validate`].
    ///
    /// # Errors
    /// That problem.
    pub fn check(&self) -> Result<(), SpacecraftError> {
        self.validate().into_iter().next().map_or(Ok(()), Err)
    }

    /// Reads every `modal_file` appendage (`nutate-modal`: JSON, modal CSV or node table,
    /// validated and sum-rule checked) and puts its data inline, relative paths taken from
    /// `base` (the configuration file's folder).
    ///
    /// # Errors
    /// [`SpacecraftError::ModalFile`] naming the appendage's field.
    pub fn load_files(&mut self, base: &std::path::Path) -> Result<(), SpacecraftError> {
        for (i, a) in self.appendages.iter_mut().enumerate() {
            if let AppendageModel::ModalFile { file } = &a.model {
                let path = base.join(file);
                let data = nutate_modal::load(&path, &a.name).map_err(|source| {
                    SpacecraftError::ModalFile {
                        field: format!(
                            "vehicle.appendages[{i}].model.modal_file.file = {}",
                            path.display()
                        ),
                        source: crate::error::ModalFileSource(std::sync::Arc::new(source)),
                    }
                })?;
                a.model = AppendageModel::Modal { data };
            }
        }
        Ok(())
    }

    /// Unknown carriers and repeated names.
    fn name_problems(&self) -> Vec<SpacecraftError> {
        let mut out = Vec::new();
        let mut names: Vec<&str> = Vec::new();
        let parts = self
            .bodies
            .iter()
            .map(|b| ("bodies", b.name.as_str()))
            .chain(self.rotors.iter().map(|r| ("rotors", r.name.as_str())))
            .chain(
                self.appendages
                    .iter()
                    .map(|a| ("appendages", a.name.as_str())),
            )
            .chain(self.dampers.iter().map(|d| ("dampers", d.name.as_str())))
            .chain(self.fuel.iter().map(|f| ("fuel", f.name.as_str())));
        let mut index = std::collections::BTreeMap::<&str, usize>::new();
        for (list, name) in parts {
            let i = index.entry(list).or_insert(0);
            if name.is_empty() || name == BUS || names.contains(&name) {
                out.push(SpacecraftError::InvalidSetting {
                    field: format!("vehicle.{list}[{i}].name"),
                    constraint: format!(
                        "name {name:?} must be non-empty, not \"bus\" and unique among the parts"
                    ),
                });
            }
            names.push(name);
            *i += 1;
        }
        let rotor = |name: &str| self.rotors.iter().any(|r| r.name == name);
        let carriers = self
            .appendages
            .iter()
            .enumerate()
            .map(|(i, a)| (format!("vehicle.appendages[{i}].on"), a.on.as_str()))
            .chain(
                self.dampers
                    .iter()
                    .enumerate()
                    .map(|(i, d)| (format!("vehicle.dampers[{i}].on"), d.on.as_str())),
            );
        for (field, on) in carriers {
            if on != BUS && !rotor(on) {
                out.push(SpacecraftError::InvalidSetting {
                    field,
                    constraint: format!("{on:?} is neither \"bus\" nor the name of a rotor"),
                });
            }
        }
        for (i, d) in self.dampers.iter().enumerate() {
            // A moving pendulum on a rotor has its angles measured in the rotor, which turns
            // relative to the bus whose attitude the equations are written in: their coupling
            // is periodic in the relative spin angle, and the linear analysis needs constant
            // coefficients. (A damper on the spin axis could be written in despun angles, as
            // the fuel slug is; that is not implemented.)
            if rotor(&d.on) && d.pendulum.mode == nutate_damping::BodyMode::Active {
                out.push(SpacecraftError::InvalidSetting {
                    field: format!("vehicle.dampers[{i}].on"),
                    constraint: format!(
                        "an active pendulum damper on rotor {:?} has its angles measured in the \
                         rotor, which turns relative to the bus: the linear equations would be \
                         periodic in time (Floquet analysis is not offered): mount it on the bus",
                        d.on
                    ),
                });
            }
        }
        for (i, f) in self.fuel.iter().enumerate() {
            if !rotor(&f.rotor) {
                out.push(SpacecraftError::InvalidSetting {
                    field: format!("vehicle.fuel[{i}].rotor"),
                    constraint: format!("{:?} is not the name of a rotor", f.rotor),
                });
            }
        }
        out
    }
}
