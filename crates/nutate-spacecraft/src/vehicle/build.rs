//! A [`Vehicle`] as `nutate-lagrange` components, linearized about its nominal motion.

use super::parts::{
    Appendage, AppendageModel, FRUSA_REFERENCE_MODES, FuelSlug, PendulumDamper, Rotor,
};
use super::{BUS, Vehicle};
use crate::error::SpacecraftError;
use crate::groups;
use nalgebra::{Matrix3, Vector3};
use nutate_core::{LinearModel, ModalData};
use nutate_damping::components::{RotorSpin, attach_fuel, attach_pendulum_damper};
use nutate_damping::fuel::FuelDamper;
use nutate_damping::{BodyMode, ModalDamper, attach_dissipator};
use nutate_kinematics::{InertiaTensor, MassProperties};
use nutate_lagrange::components::{ModalAppendage, Particle, RigidBody};
use nutate_lagrange::{
    Angle, Axis, EulerSequence, FrameDef, FrameId, LinearSystem, Offset, System,
};
use nutate_modes::Wing;

/// Relative size (of the largest stiffness entry) below which a coordinate's stiffness and
/// circulatory columns count as zero, making it cyclic: the builder's expansions leave
/// rounding of ~1e-16 relative where a term cancels.
pub const CYCLIC_TOL: f64 = 1e-12;

/// The cyclic coordinates of a linear model: those whose own value enters no force (zero K
/// and H columns and rows), so that only their rates are states (the paper's treatment of the
/// attitude angles of a despun platform; a spinning bus's tilt angles are not cyclic).
#[must_use]
pub fn cyclic_coordinates(model: &LinearModel) -> Vec<bool> {
    let (k, h) = (&model.stiffness, &model.circulatory);
    let scale = k.amax().max(h.amax()).max(f64::MIN_POSITIVE);
    (0..model.dof())
        .map(|i| {
            let line = |m: &nalgebra::DMatrix<f64>| m.column(i).amax().max(m.row(i).amax());
            line(k).max(line(h)) <= CYCLIC_TOL * scale
        })
        .collect()
}

/// A rigid body, or a particle when its inertia about its centre is zero (a point mass).
fn add_rigid(
    sys: &mut System,
    name: &str,
    frame: FrameId,
    mass: f64,
    centre: Vector3<f64>,
    inertia: Matrix3<f64>,
) -> Result<(), SpacecraftError> {
    if inertia == Matrix3::zeros() {
        sys.add(Particle::new(
            name,
            frame,
            mass,
            Offset::fixed(centre.x, centre.y, centre.z),
        )?);
    } else {
        sys.add(RigidBody::new(name, frame, mass, centre, inertia)?);
    }
    Ok(())
}

/// A rigid part's mass centre and central inertia in its carrier's axes, from the part's own
/// axes (mount at `at`, DCM `c` of the part's axes from the carrier's).
fn placed_body(
    centre: &[f64; 3],
    inertia: &[[f64; 3]; 3],
    at: &Vector3<f64>,
    c: &Matrix3<f64>,
) -> (Vector3<f64>, Matrix3<f64>) {
    let j = Matrix3::from_fn(|r, k| inertia[r][k]);
    (
        at + c.transpose() * Vector3::from(*centre),
        c.transpose() * j * c,
    )
}

/// The modal data of an appendage in its own axes (FRUSA modes computed here), as the
/// model uses them: the retained modes, then any residual modes.
///
/// # Errors
/// A mode-shape failure; [`SpacecraftError::InvalidSetting`] for a file not yet loaded.
pub(crate) fn appendage_data(
    a: &Appendage,
    field: &str,
) -> Result<Option<ModalData>, SpacecraftError> {
    Ok(appendage_modes(a, field)?.map(|(d, _)| d))
}

/// As [`appendage_data`], with the number of retained modes (the rest are residual modes).
///
/// # Errors
/// As [`appendage_data`]; [`SpacecraftError::ModalFile`] when the residual flexibility
/// cannot be formed.
pub(crate) fn appendage_modes(
    a: &Appendage,
    field: &str,
) -> Result<Option<(ModalData, usize)>, SpacecraftError> {
    let residual_error = |source| SpacecraftError::ModalFile {
        field: format!("{field}.residual_flexibility"),
        source: crate::error::ModalFileSource(std::sync::Arc::new(source)),
    };
    Ok(match &a.model {
        AppendageModel::Rigid { .. } => None,
        AppendageModel::Frusa { array, modes } if a.residual_flexibility => {
            // Every retained class computed to the reference count; the first `modes[c]` of
            // each kept, the rest corrected statically.
            let full = modes.map(|n| if n > 0 { FRUSA_REFERENCE_MODES } else { 0 });
            let data = Wing::new(array, full)?.modal_data();
            let mut kept = Vec::new();
            let mut offset = 0;
            for n in modes.iter().filter(|n| **n > 0) {
                kept.extend(offset..offset + n);
                offset += FRUSA_REFERENCE_MODES;
            }
            let r = nutate_modal::residual_flexibility(&data, &kept, &a.name)
                .map_err(residual_error)?;
            Some((r.data, kept.len()))
        }
        AppendageModel::Frusa { array, modes } => {
            let d = Wing::new(array, *modes)?.modal_data();
            let n = d.modes.len();
            Some((d, n))
        }
        AppendageModel::Modal { data } => {
            let n = data.modes.len();
            let r = a.retained_modes.unwrap_or(n).min(n);
            if r == n && !a.residual_flexibility {
                return Ok(Some((data.clone(), n)));
            }
            // The r lowest-frequency modes, in the data's order.
            let mut kept: Vec<usize> = (0..n).collect();
            kept.sort_by(|&i, &j| data.modes[i].frequency.total_cmp(&data.modes[j].frequency));
            kept.truncate(r);
            kept.sort_unstable();
            let d = if a.residual_flexibility {
                nutate_modal::residual_flexibility(data, &kept, &a.name)
                    .map_err(residual_error)?
                    .data
            } else {
                nutate_modal::retained_modes(data, &kept, &a.name).map_err(residual_error)?
            };
            Some((d, r))
        }
        AppendageModel::ModalFile { file } => {
            return Err(SpacecraftError::InvalidSetting {
                field: format!("{field}.model.modal_file"),
                constraint: format!(
                    "{} must be loaded before assembly (Vehicle::load_files)",
                    file.display()
                ),
            });
        }
    })
}

/// The number of appendage modes of a vehicle (FRUSA modes as retained, modal data as given
/// or retained, residual modes included).
///
/// # Errors
/// Mode-shape failures of FRUSA appendages; a modal file not loaded.
pub fn appendage_mode_count(v: &Vehicle) -> Result<usize, SpacecraftError> {
    let mut n = 0;
    for (i, a) in v.appendages.iter().enumerate() {
        n += match &a.model {
            AppendageModel::Frusa { modes, .. } if !a.residual_flexibility => modes.iter().sum(),
            _ => {
                appendage_data(a, &format!("vehicle.appendages[{i}]"))?.map_or(0, |d| d.modes.len())
            }
        };
    }
    Ok(n)
}

/// The undeformed (rigid) part of an appendage's modal data, without its modes: what the
/// mass properties need. A FRUSA wing's comes from `ArrayConfig::rigid_properties` (the rigid
/// part of `Wing::modal_data`), so no mode shapes are computed for it here.
///
/// # Errors
/// As [`appendage_data`] for a modal file not yet loaded.
fn rigid_part(a: &Appendage, field: &str) -> Result<Option<ModalData>, SpacecraftError> {
    let rigid = |mass, first_moment, inertia| ModalData {
        mass,
        first_moment,
        inertia,
        modes: Vec::new(),
        spin_integrals: None,
    };
    Ok(match &a.model {
        AppendageModel::Frusa { array, .. } => {
            let r = array.rigid_properties();
            Some(rigid(r.mass, r.first_moment, r.inertia))
        }
        AppendageModel::Modal { data } => Some(rigid(data.mass, data.first_moment, data.inertia)),
        _ => appendage_data(a, field)?,
    })
}

/// The frames of the assembled vehicle, by carrier name.
struct Frames {
    bus: FrameId,
    rotors: Vec<(String, FrameId, RotorSpin, f64)>,
}

impl Frames {
    fn carrier(&self, on: &str) -> Option<(FrameId, f64)> {
        if on == BUS {
            return Some((self.bus, 0.0));
        }
        self.rotors.iter().find(|r| r.0 == on).map(|r| (r.1, r.3))
    }
}

impl Vehicle {
    /// The total mass properties (kg, m, kg·m² about the mass centre, bus axes) of the
    /// undeformed vehicle at its nominal configuration.
    ///
    /// # Errors
    /// Invalid parts; mode-shape failures of FRUSA appendages.
    pub fn mass_properties(&self) -> Result<MassProperties, SpacecraftError> {
        let frames_dcm = |on: &str| -> Matrix3<f64> {
            self.rotors
                .iter()
                .find(|r| r.name == on)
                .map_or(Matrix3::identity(), Rotor::dcm)
        };
        let origin = |on: &str| -> Vector3<f64> {
            self.rotors
                .iter()
                .find(|r| r.name == on)
                .map_or(Vector3::zeros(), |r| Vector3::from(r.position))
        };
        let tensor = |j: Matrix3<f64>| InertiaTensor::new(j);
        let b = &self.bus;
        let mut parts = vec![MassProperties::new(
            b.mass,
            Vector3::from(b.centre),
            tensor(Matrix3::from_fn(|r, c| b.inertia[r][c]))?,
        )?];
        for body in &self.bodies {
            parts.push(MassProperties::new(
                body.mass,
                Vector3::from(body.centre),
                tensor(Matrix3::from_fn(|r, c| body.inertia[r][c]))?,
            )?);
        }
        for r in &self.rotors {
            let c = r.dcm();
            let j = Matrix3::from_diagonal(&Vector3::new(
                r.transverse_inertia,
                r.transverse_inertia,
                r.axial_inertia,
            ));
            parts.push(MassProperties::new(
                r.mass,
                Vector3::from(r.position),
                tensor(c.transpose() * j * c)?,
            )?);
        }
        for (i, a) in self.appendages.iter().enumerate() {
            let field = format!("vehicle.appendages[{i}]");
            let cc = a.orientation.dcm(&format!("{field}.orientation"))?;
            // Carrier axes to bus axes, and the carrier origin in bus axes.
            let (ct, o) = (frames_dcm(&a.on).transpose(), origin(&a.on));
            let at = Vector3::from(a.position);
            match (&a.model, rigid_part(a, &field)?) {
                (
                    AppendageModel::Rigid {
                        mass,
                        centre,
                        inertia,
                    },
                    _,
                ) => {
                    let (p, j) = placed_body(centre, inertia, &at, &cc);
                    parts.push(MassProperties::new(
                        *mass,
                        o + ct * p,
                        tensor(ct * j * ct.transpose())?,
                    )?);
                }
                (_, Some(d)) => {
                    let d = d.placed(&at, &cc.transpose()).placed(&o, &ct);
                    let centre = d.first_moment / d.mass;
                    let central = d.inertia - InertiaTensor::point_mass_term(d.mass, &centre);
                    parts.push(MassProperties::new(d.mass, centre, tensor(central)?)?);
                }
                (_, None) => {}
            }
        }
        for d in &self.dampers {
            if d.pendulum.mode != BodyMode::Absent {
                let p = d
                    .pendulum
                    .damper(1.0, ["a", "b"])?
                    .nominal_particle_position();
                parts.push(MassProperties::point_mass(
                    d.pendulum.mass,
                    origin(&d.on) + frames_dcm(&d.on).transpose() * p,
                )?);
            }
        }
        for f in &self.fuel {
            let (c, o) = (frames_dcm(&f.rotor), origin(&f.rotor));
            let body = f.body()?;
            let j = Matrix3::from_diagonal(&Vector3::new(
                body.transverse_inertia,
                body.transverse_inertia,
                body.axial_inertia,
            ));
            parts.push(MassProperties::new(
                body.mass,
                o + c.transpose() * Vector3::from(f.position),
                tensor(c.transpose() * j * c)?,
            )?);
        }
        Ok(MassProperties::composite(&parts)?)
    }

    /// The components of the vehicle in a `nutate-lagrange` system (kinetic energy about the
    /// system mass centre).
    ///
    /// # Errors
    /// The first problem of [`Self::validate`]; builder and damper failures.
    pub fn build_system(&self) -> Result<System, SpacecraftError> {
        self.check()?;
        let omega_inertial = self.inertial_nutation_frequency()?;
        let mut sys = System::new();
        let spinning = self.bus.spin_rate != 0.0;
        let a3 = sys.add_coordinate(
            "alpha3",
            if spinning {
                groups::SPIN
            } else {
                groups::DESPIN
            },
        )?;
        let a2 = sys.add_coordinate("alpha2", groups::NUTATION)?;
        let a1 = sys.add_coordinate("alpha1", groups::NUTATION)?;
        let yaw = if spinning {
            Angle::Spinning {
                rate: self.bus.spin_rate,
                phase: 0.0,
                perturbation: Some(a3),
            }
        } else {
            Angle::Coordinate(a3)
        };
        let bus = sys.add_frame(FrameDef::new(BUS, None).euler(
            EulerSequence::S321,
            [yaw, Angle::Coordinate(a2), Angle::Coordinate(a1)],
        ))?;
        let b = &self.bus;
        sys.add(RigidBody::new(
            BUS,
            bus,
            b.mass,
            Vector3::from(b.centre),
            Matrix3::from_fn(|r, c| b.inertia[r][c]),
        )?);
        for body in &self.bodies {
            add_rigid(
                &mut sys,
                &body.name,
                bus,
                body.mass,
                Vector3::from(body.centre),
                Matrix3::from_fn(|r, c| body.inertia[r][c]),
            )?;
        }
        let mut frames = Frames {
            bus,
            rotors: Vec::new(),
        };
        for r in &self.rotors {
            let (frame, spin) = add_rotor(&mut sys, bus, r)?;
            frames
                .rotors
                .push((r.name.clone(), frame, spin, r.spin_rate));
        }
        for (i, a) in self.appendages.iter().enumerate() {
            add_appendage(&mut sys, &frames, a, &format!("vehicle.appendages[{i}]"))?;
        }
        for d in &self.dampers {
            add_damper(&mut sys, &frames, d, self.bus.spin_rate, omega_inertial)?;
        }
        for f in &self.fuel {
            add_fuel(&mut sys, &frames, f, self.bus.spin_rate, omega_inertial)?;
        }
        sys.about_mass_centre(true);
        Ok(sys)
    }

    /// The linear equations of the whole vehicle about its nominal motion (every coordinate:
    /// attitude angles, rotor spin perturbations, appendage modes, damper and fuel angles).
    ///
    /// # Errors
    /// [`SpacecraftError::NotEquilibrium`] when the nominal motion is not a solution (an
    /// unbalanced spinning part, a centrifugal load on a spinning appendage's modes);
    /// as [`Self::build_system`].
    pub fn linearize(&self) -> Result<LinearSystem, SpacecraftError> {
        self.linearize_by(None)
    }

    /// [`linearize`](Self::linearize) re-evaluated from what `cache` recorded at an earlier
    /// call (nutate-lagrange's `System::linearize_affine`): a vehicle differing only in
    /// coefficients its components enter linearly (moments of inertia, damper k_d and c_d,
    /// fuel D_f) is a sum of recorded matrices, equal to a fresh linearization to rounding and
    /// the same bits whatever was visited before; any other change re-expands the changed
    /// parts only. For sweeps that vary a few fields of one vehicle.
    ///
    /// # Errors
    /// As [`linearize`](Self::linearize).
    pub fn linearize_reusing(
        &self,
        cache: &mut nutate_lagrange::ExpansionCache,
    ) -> Result<LinearSystem, SpacecraftError> {
        self.linearize_by(Some(cache))
    }

    fn linearize_by(
        &self,
        cache: Option<&mut nutate_lagrange::ExpansionCache>,
    ) -> Result<LinearSystem, SpacecraftError> {
        let sys = self.build_system()?;
        let linear = match cache {
            Some(c) => sys.linearize_affine(c),
            None => sys.linearize(),
        };
        match linear {
            Ok(l) => Ok(l),
            Err(nutate_lagrange::LagrangeError::NominalNotSolution { residuals }) => {
                let (term, value) = residuals
                    .into_iter()
                    .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                    .unwrap_or_default();
                Err(SpacecraftError::NotEquilibrium {
                    term: format!("generalized force on {term}"),
                    value,
                    reason: "the nominal motion does not satisfy the equations of motion: a \
                             spinning part is unbalanced (its mass centre off its spin axis, or \
                             the spin axis not principal) or a spinning appendage's modes carry a \
                             centrifugal load"
                        .into(),
                })
            }
            Err(e @ nutate_lagrange::LagrangeError::TimeDependent { .. }) => {
                Err(self.periodic_because(e))
            }
            Err(e) => Err(e.into()),
        }
    }

    /// A time-dependence finding `e` explained by the first part mounted on a rotor, if
    /// there is one (its equations turn with the rotor); the finding as it is otherwise.
    fn periodic_because(&self, e: nutate_lagrange::LagrangeError) -> SpacecraftError {
        let on_rotor = |on: &str| self.rotors.iter().any(|r| r.name == on);
        let appendages = self
            .appendages
            .iter()
            .enumerate()
            .map(|(i, a)| (format!("vehicle.appendages[{i}].on"), &a.name, &a.on));
        let dampers = self
            .dampers
            .iter()
            .enumerate()
            .map(|(i, d)| (format!("vehicle.dampers[{i}].on"), &d.name, &d.on));
        match appendages.chain(dampers).find(|(_, _, on)| on_rotor(on)) {
            Some((field, part, rotor)) => SpacecraftError::Periodic {
                field,
                part: part.clone(),
                rotor: rotor.clone(),
                source: Box::new(e),
            },
            None => e.into(),
        }
    }
}

/// A rotor frame: the rotor's axes fixed in the bus (3 along the spin axis, origin at its
/// mass centre), then the spin about 3.
fn add_rotor(
    sys: &mut System,
    bus: FrameId,
    r: &Rotor,
) -> Result<(FrameId, RotorSpin), SpacecraftError> {
    let c = r.dcm();
    let mut def = FrameDef::new(&format!("{}.axes", r.name), Some(bus)).at(Offset::fixed(
        r.position[0],
        r.position[1],
        r.position[2],
    ));
    if c != Matrix3::identity() {
        let angles = EulerSequence::S321.angles_from_dcm(&c)?.angles;
        def = def.euler(EulerSequence::S321, angles.map(Angle::Fixed));
    }
    let axes = sys.add_frame(def)?;
    let beta = if r.free {
        Some(sys.add_coordinate(&format!("{}.beta", r.name), groups::SPIN)?)
    } else {
        None
    };
    let spin = RotorSpin {
        rate: r.spin_rate,
        phase: 0.0,
        perturbation: beta,
    };
    let frame = sys.add_frame(FrameDef::new(&r.name, Some(axes)).rotate(
        Axis::Three,
        Angle::Spinning {
            rate: spin.rate,
            phase: spin.phase,
            perturbation: spin.perturbation,
        },
    ))?;
    let j = Matrix3::from_diagonal(&Vector3::new(
        r.transverse_inertia,
        r.transverse_inertia,
        r.axial_inertia,
    ));
    sys.add(RigidBody::new(&r.name, frame, r.mass, Vector3::zeros(), j)?);
    Ok((frame, spin))
}

fn add_appendage(
    sys: &mut System,
    frames: &Frames,
    a: &Appendage,
    field: &str,
) -> Result<(), SpacecraftError> {
    let (frame, _) = frames
        .carrier(&a.on)
        .ok_or_else(|| SpacecraftError::InvalidSetting {
            field: format!("{field}.on"),
            constraint: format!("{:?} is neither \"bus\" nor a rotor", a.on),
        })?;
    let c = a.orientation.dcm(&format!("{field}.orientation"))?;
    let at = Vector3::from(a.position);
    if let AppendageModel::Rigid {
        mass,
        centre,
        inertia,
    } = &a.model
    {
        let (p, j) = placed_body(centre, inertia, &at, &c);
        return add_rigid(sys, &a.name, frame, *mass, p, j);
    }
    let Some((data, kept)) = appendage_modes(a, field)? else {
        return Ok(());
    };
    let data = data.placed(&at, &c.transpose());
    let n = data.modes.len();
    let ratios: Vec<f64> = match a.damping_ratios.len() {
        0 => vec![0.0; n],
        1 => vec![a.damping_ratios[0]; n],
        k if k == n => a.damping_ratios.clone(),
        // Ratios of the retained modes only: the residual modes stand for the quasi-static
        // response of the truncated modes, whose damping force 2ζ ω_i m_i η̇_i is small by
        // ω/ω_i against their stiffness force at the frequencies ω ≪ ω_i they serve.
        k if k == kept => {
            let mut z = a.damping_ratios.clone();
            z.resize(n, 0.0);
            z
        }
        k if kept < n => {
            return Err(SpacecraftError::InvalidParameter {
                field: format!("{field}.damping_ratios"),
                value: k as f64,
                constraint: format!(
                    "one ratio for all modes, one per retained mode ({kept}) or one per mode \
                     with the residual ones ({n})"
                ),
            });
        }
        k => {
            return Err(SpacecraftError::InvalidParameter {
                field: format!("{field}.damping_ratios"),
                value: k as f64,
                constraint: format!("one ratio for all modes or one per mode ({n})"),
            });
        }
    };
    let names: Vec<String> = data
        .modes
        .iter()
        .map(|m| format!("{}.{}", a.name, m.name))
        .collect();
    let masses: Vec<f64> = data.modes.iter().map(|m| m.modal_mass).collect();
    let freqs: Vec<f64> = data.modes.iter().map(|m| m.frequency).collect();
    let app = ModalAppendage::new(sys, &a.name, groups::APPENDAGE, frame, data)?;
    sys.add(app);
    if ratios.iter().any(|z| *z > 0.0) {
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let damper = ModalDamper::new(&refs, &masses, &freqs, &ratios)?;
        attach_dissipator(sys, &format!("{} structural damping", a.name), &damper)?;
    }
    Ok(())
}

fn add_damper(
    sys: &mut System,
    frames: &Frames,
    d: &PendulumDamper,
    bus_rate: f64,
    omega_inertial: f64,
) -> Result<(), SpacecraftError> {
    let (frame, rate) = frames
        .carrier(&d.on)
        .ok_or_else(|| SpacecraftError::InvalidSetting {
            field: format!("vehicle.dampers.{}.on", d.name),
            constraint: format!("{:?} is neither \"bus\" nor a rotor", d.on),
        })?;
    // The nutation frequency the carrier sees: inertial minus the carrier's own spin.
    let seen = (omega_inertial - bus_rate - rate).abs();
    let names = [format!("{}.delta1", d.name), format!("{}.delta2", d.name)];
    match d.pendulum.mode {
        BodyMode::Absent => {}
        BodyMode::Active => {
            let pd = d.pendulum.damper(seen, [&names[0], &names[1]])?;
            attach_pendulum_damper(sys, &pd, frame)?;
        }
        _ => {
            let p = d
                .pendulum
                .damper(seen.max(1.0), [&names[0], &names[1]])?
                .nominal_particle_position();
            sys.add(Particle::new(
                &format!("{} (locked)", d.name),
                frame,
                d.pendulum.mass,
                Offset::fixed(p.x, p.y, p.z),
            )?);
        }
    }
    Ok(())
}

fn add_fuel(
    sys: &mut System,
    frames: &Frames,
    f: &FuelSlug,
    bus_rate: f64,
    omega_inertial: f64,
) -> Result<(), SpacecraftError> {
    let Some((_, frame, spin, rate)) = frames.rotors.iter().find(|r| r.0 == f.rotor) else {
        return Err(SpacecraftError::InvalidSetting {
            field: format!("vehicle.fuel.{}.rotor", f.name),
            constraint: format!("{:?} is not a rotor", f.rotor),
        });
    };
    let body = f.body()?;
    if f.active {
        // The slug moves relative to its cavity at the nutation frequency the rotor sees
        // (the paper's Ω_n = |ω_N − ω_s| for a despun bus), as a damper's carrier sees it.
        let relative = (omega_inertial - bus_rate - rate).abs();
        let (transverse, axial) = f.damping(relative)?;
        let names = vec![format!("{}.xi1", f.name), format!("{}.xi2", f.name)];
        let damper = FuelDamper::new(transverse, axial, spin.rate, names)?;
        attach_fuel(sys, &body, &damper, *frame, *spin)?;
    } else {
        let j = Matrix3::from_diagonal(&Vector3::new(
            body.transverse_inertia,
            body.transverse_inertia,
            body.axial_inertia,
        ));
        sys.add(RigidBody::new(
            &format!("{} (locked)", f.name),
            *frame,
            body.mass,
            Vector3::from(f.position),
            j,
        )?);
    }
    Ok(())
}
