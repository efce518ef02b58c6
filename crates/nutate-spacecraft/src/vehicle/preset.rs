//! The paper's satellite (a resolved [`Satellite`]) as a [`Vehicle`]: the preset that the
//! general description reproduces, and the bridge the single assembly path grows from.

use super::Vehicle;
use super::parts::{Appendage, AppendageModel, Bus, FuelSlug, Orientation, PendulumDamper, Rotor};
use crate::component::WINGS;
use crate::error::SpacecraftError;
use crate::satellite::{Satellite, despun_bodies};
use crate::wing::wing_frame;
use nalgebra::Matrix3;
use nutate_damping::{BodyMode, DamperSpring};
use nutate_kinematics::InertiaTensor;

fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|r| [m[(r, 0)], m[(r, 1)], m[(r, 2)]])
}

impl Vehicle {
    /// The resolved satellite of the paper's topology as a general description: the despun
    /// platform as the bus, the rotor along a3, the pendulum damper with its resolved spring,
    /// the fuel slug with its resolved boundary-layer damping, and the two wings as rigid or
    /// FRUSA appendages placed as [`wing_frame`] places them.
    ///
    /// # Errors
    /// Mass-property failures of the platform; an invalid fuel section.
    pub fn from_satellite(sat: &Satellite) -> Result<Self, SpacecraftError> {
        let desc = &sat.spacecraft;
        let cfg = &desc.satellite;
        let platform = despun_bodies(desc, false)?[0];
        let bus = Bus {
            mass: platform.mass,
            centre: platform.centre.into(),
            inertia: rows(platform.inertia.matrix()),
            spin_rate: 0.0,
        };
        let rotor = Rotor {
            name: "rotor".into(),
            position: [0.0; 3],
            axis: [0.0, 0.0, 1.0],
            mass: cfg.rotor.mass,
            axial_inertia: sat.rotor_spin_inertia,
            transverse_inertia: sat.rotor_transverse_inertia,
            spin_rate: sat.spin_rate,
            free: true,
        };
        let mut appendages = Vec::new();
        if cfg.array_mount.mounted {
            for (name, positive) in [(WINGS[0], true), (WINGS[1], false)] {
                let (root, to_platform) = wing_frame(&cfg.array_mount, positive);
                let (model, damping_ratios) = match &sat.flexible {
                    Some(w) => (
                        AppendageModel::Frusa {
                            array: desc.array.clone(),
                            modes: w.wing.counts,
                        },
                        w.damping_ratios.clone(),
                    ),
                    None => {
                        let r = desc.array.rigid_properties();
                        let centre = r.first_moment / r.mass;
                        let central = r.inertia - InertiaTensor::point_mass_term(r.mass, &centre);
                        let rigid = AppendageModel::Rigid {
                            mass: r.mass,
                            centre: centre.into(),
                            inertia: rows(&central),
                        };
                        (rigid, Vec::new())
                    }
                };
                appendages.push(Appendage {
                    name: name.into(),
                    on: super::BUS.into(),
                    position: root.into(),
                    orientation: Orientation::Dcm {
                        dcm: rows(&to_platform.transpose()),
                    },
                    damping_ratios,
                    model,
                    retained_modes: None,
                    residual_flexibility: false,
                });
            }
        }
        let dampers = sat
            .damper
            .iter()
            .map(|d| PendulumDamper {
                name: "damper".into(),
                on: super::BUS.into(),
                pendulum: nutate_damping::DamperConfig {
                    spring: DamperSpring::Stiffness(d.stiffness),
                    ..cfg.damper.clone()
                },
            })
            .collect();
        let mut fuel = Vec::new();
        if let Some(f) = &sat.fuel {
            let body = cfg.fuel.body()?;
            let mut slug = FuelSlug::from_parameters(
                "fuel",
                "rotor",
                &nutate_damping::FuelBody {
                    mass: f.mass,
                    transverse_inertia: f.transverse_inertia,
                    axial_inertia: f.axial_inertia,
                    position: body.position,
                },
                f.transverse_damping,
                f.wetted_moments.1 * f.skin_friction,
            );
            slug.active = f.mode == BodyMode::Active;
            fuel.push(slug);
        }
        Ok(Self {
            name: "Cherchas & Hughes (1973) dual-spin satellite".into(),
            bus,
            bodies: Vec::new(),
            rotors: vec![rotor],
            appendages,
            dampers,
            fuel,
        })
    }
}
