//! Mass properties of rigid bodies (SI: kg, m, kg·m²), standard solids and composite bodies.
//!
//! Every standard solid is returned in its own principal frame with its mass centre at the
//! origin and its symmetry (or normal) axis along axis 3. Place it in a body frame with
//! [`MassProperties::rotated`] and [`MassProperties::translated`], then add the parts.

use crate::error::{KinematicsError, Result};
use crate::inertia::{InertiaTensor, check_finite_vector, check_mass};
use crate::rotation::validate_dcm;
use nalgebra::{Matrix3, Vector3};

/// Mass, mass centre and central inertia of a rigid body, all in one reference frame F.
///
/// Serializes as `{ mass, centre: [x, y, z], inertia: [[..]; 3] }`; deserialization validates.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "RawMassProperties", into = "RawMassProperties")]
pub struct MassProperties {
    /// Mass, kg (finite, > 0).
    pub mass: f64,
    /// Mass-centre position relative to F's origin, components in F, m.
    pub centre: Vector3<f64>,
    /// Inertia about the mass centre, components in F, kg·m².
    pub inertia: InertiaTensor,
}

/// Unvalidated serde form of [`MassProperties`].
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMassProperties {
    mass: f64,
    centre: [f64; 3],
    inertia: InertiaTensor,
}

impl TryFrom<RawMassProperties> for MassProperties {
    type Error = KinematicsError;
    fn try_from(raw: RawMassProperties) -> Result<Self> {
        Self::new(raw.mass, Vector3::from(raw.centre), raw.inertia)
    }
}

impl From<MassProperties> for RawMassProperties {
    fn from(p: MassProperties) -> Self {
        Self {
            mass: p.mass,
            centre: p.centre.into(),
            inertia: p.inertia,
        }
    }
}

fn check_length(what: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(KinematicsError::InvalidLength { what, value })
    }
}

impl MassProperties {
    /// Validated mass properties: mass (kg), centre (m), central inertia (kg·m²).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidMass`], [`KinematicsError::NonFiniteEntry`].
    pub fn new(mass: f64, centre: Vector3<f64>, inertia: InertiaTensor) -> Result<Self> {
        check_mass(mass)?;
        check_finite_vector("centre", &centre)?;
        Ok(Self {
            mass,
            centre,
            inertia,
        })
    }

    fn centred(mass: f64, moments: [f64; 3]) -> Result<Self> {
        check_mass(mass)?;
        Self::new(
            mass,
            Vector3::zeros(),
            InertiaTensor::from_principal(moments)?,
        )
    }

    /// Point mass `mass` (kg) at `position` (m): zero central inertia.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidMass`], [`KinematicsError::NonFiniteEntry`].
    pub fn point_mass(mass: f64, position: Vector3<f64>) -> Result<Self> {
        Self::new(mass, position, InertiaTensor::zero())
    }

    /// Homogeneous solid circular cylinder of mass `mass` (kg), radius `radius` (m) and height
    /// `height` (m), axis along 3: `I3 = m a²/2`, `I1 = I2 = m (3a² + h²)/12` (kg·m²).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidMass`], [`KinematicsError::InvalidLength`].
    pub fn solid_cylinder(mass: f64, radius: f64, height: f64) -> Result<Self> {
        check_length("radius", radius)?;
        check_length("height", height)?;
        let (a2, h2) = (radius * radius, height * height);
        let transverse = mass * (3.0 * a2 + h2) / 12.0;
        Self::centred(mass, [transverse, transverse, mass * a2 / 2.0])
    }

    /// Homogeneous solid sphere, mass (kg), radius (m): `I = 2 m r²/5` (kg·m²).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidMass`], [`KinematicsError::InvalidLength`].
    pub fn solid_sphere(mass: f64, radius: f64) -> Result<Self> {
        check_length("radius", radius)?;
        let i = 0.4 * mass * radius * radius;
        Self::centred(mass, [i, i, i])
    }

    /// Thin spherical shell (hollow sphere), mass (kg), radius (m): `I = 2 m r²/3` (kg·m²).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidMass`], [`KinematicsError::InvalidLength`].
    pub fn hollow_sphere(mass: f64, radius: f64) -> Result<Self> {
        check_length("radius", radius)?;
        let i = 2.0 * mass * radius * radius / 3.0;
        Self::centred(mass, [i, i, i])
    }

    /// Thin straight rod, mass (kg), length (m), along axis 3: `I1 = I2 = m L²/12`, `I3 = 0`.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidMass`], [`KinematicsError::InvalidLength`].
    pub fn thin_rod(mass: f64, length: f64) -> Result<Self> {
        check_length("length", length)?;
        let i = mass * length * length / 12.0;
        Self::centred(mass, [i, i, 0.0])
    }

    /// Thin rectangular plate, mass (kg), side `side1` along axis 1 and `side2` along axis 2
    /// (m), normal along 3: `I1 = m b²/12`, `I2 = m a²/12`, `I3 = m (a² + b²)/12` (kg·m²).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidMass`], [`KinematicsError::InvalidLength`].
    pub fn thin_plate(mass: f64, side1: f64, side2: f64) -> Result<Self> {
        Self::solid_cuboid(mass, side1, side2, 0.0)
    }

    /// Homogeneous rectangular box with sides along axes 1, 2, 3 (m), mass (kg):
    /// `I1 = m (b² + c²)/12` and cyclically (kg·m²).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidMass`], [`KinematicsError::InvalidLength`].
    pub fn solid_cuboid(mass: f64, side1: f64, side2: f64, side3: f64) -> Result<Self> {
        check_length("side1", side1)?;
        check_length("side2", side2)?;
        check_length("side3", side3)?;
        let [a2, b2, c2] = [side1, side2, side3].map(|s| s * s);
        let k = mass / 12.0;
        Self::centred(mass, [k * (b2 + c2), k * (a2 + c2), k * (a2 + b2)])
    }

    /// The same body with its mass centre moved by `offset` (m, components in F).
    ///
    /// # Errors
    /// [`KinematicsError::NonFiniteEntry`] for a non-finite offset.
    pub fn translated(&self, offset: &Vector3<f64>) -> Result<Self> {
        check_finite_vector("offset", offset)?;
        Ok(Self {
            centre: self.centre + offset,
            ..*self
        })
    }

    /// The same body with components expressed in frame B, given `C_BF` (F the current frame,
    /// sharing B's origin): centre `C c`, inertia `C I Cᵀ`. To place a solid whose own axes are
    /// B' in a body frame F, pass `C_FB'`.
    ///
    /// # Errors
    /// [`KinematicsError::NonOrthonormal`] if `c_bf` is not a proper rotation.
    pub fn rotated(&self, c_bf: &Matrix3<f64>) -> Result<Self> {
        validate_dcm(c_bf)?;
        Ok(Self {
            mass: self.mass,
            centre: c_bf * self.centre,
            inertia: self.inertia.rotated(c_bf)?,
        })
    }

    /// Inertia about the point `point` (m, components in F): parallel-axis shift of the central
    /// inertia (kg·m²).
    ///
    /// # Errors
    /// [`KinematicsError::NonFiniteEntry`] for a non-finite point.
    pub fn inertia_about(&self, point: &Vector3<f64>) -> Result<InertiaTensor> {
        check_finite_vector("point", point)?;
        self.inertia
            .shifted_from_centre(self.mass, &(self.centre - point))
    }

    /// First moment of mass about F's origin, `m c` (kg·m).
    #[must_use]
    pub fn first_moment(&self) -> Vector3<f64> {
        self.centre * self.mass
    }

    /// The composite of several bodies (all in the same frame): total mass, mass centre and
    /// inertia about the composite mass centre.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidMass`] (value 0) for an empty list.
    pub fn composite(parts: &[Self]) -> Result<Self> {
        let (first, rest) = parts
            .split_first()
            .ok_or(KinematicsError::InvalidMass { value: 0.0 })?;
        Ok(rest.iter().fold(*first, |acc, p| acc + *p))
    }
}

impl core::ops::Add for MassProperties {
    type Output = Self;

    /// Composite of two bodies in the same frame: `m = m_a + m_b`,
    /// `c = (m_a c_a + m_b c_b)/m`, `I = Σ [I_i + m_i (|d_i|² 1 − d_i d_iᵀ)]`, `d_i = c_i − c`.
    fn add(self, other: Self) -> Self {
        let mass = self.mass + other.mass;
        let centre = (self.first_moment() + other.first_moment()) / mass;
        let shifted = |p: &Self| {
            p.inertia.matrix() + InertiaTensor::point_mass_term(p.mass, &(p.centre - centre))
        };
        Self {
            mass,
            centre,
            inertia: InertiaTensor::from_trusted(shifted(&self) + shifted(&other)),
        }
    }
}
