//! Inertia tensors (`f64`, SI: kg·m²): validation, rotation, parallel-axis shift, principal axes.
//!
//! An [`InertiaTensor`] is the matrix `I = ∫ (|r|² 1 − r rᵀ) dm` of a body about a stated point,
//! with components in a stated frame: diagonal entries are the moments of inertia, off-diagonal
//! entries are the *negated* products of inertia (`I_12 = −∫ x y dm`).

use crate::error::{KinematicsError, Result};
use crate::rotation::validate_dcm;
use nalgebra::{Matrix3, SymmetricEigen, Vector3};

/// Relative tolerance (dimensionless, times the trace) for the symmetry, semi-definiteness and
/// triangle-inequality checks.
///
/// The triangle inequality holds with *equality* for a thin plate (`I3 = I1 + I2`) and a
/// moment is exactly zero for a thin rod or point mass; rotating or composing such bodies
/// leaves round-off of ~1e-15 of the trace. 1e-10 absorbs that with margin and still rejects
/// any physically wrong tensor (a real violation is a sizeable fraction of the trace).
pub const INERTIA_TOLERANCE: f64 = 1e-10;

/// A validated inertia tensor (kg·m²): finite, symmetric, positive semi-definite, with
/// principal moments obeying the triangle inequalities `I_a + I_b ≥ I_c`.
///
/// Semi-definite rather than definite so that the idealised bodies (thin rod: zero axial
/// moment; point mass: zero tensor about its own position) are representable; use
/// [`InertiaTensor::require_positive_definite`] where the tensor must be invertible.
///
/// Serialized as a row-major `[[f64; 3]; 3]` (kg·m²); deserialization validates.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "[[f64; 3]; 3]", into = "[[f64; 3]; 3]")]
pub struct InertiaTensor {
    matrix: Matrix3<f64>,
}

/// Principal moments and axes of an inertia tensor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrincipalAxes {
    /// Principal moments, ascending, kg·m².
    pub moments: [f64; 3],
    /// Columns: the unit principal axes (in the tensor's frame), right-handed (det +1), in the
    /// order of `moments`. Its transpose is the DCM `C_PF` from the tensor's frame F to the
    /// principal frame P, so that `C_PF I C_PFᵀ = diag(moments)`.
    pub axes: Matrix3<f64>,
}

impl InertiaTensor {
    /// The zero tensor (a point mass about its own position), kg·m².
    #[must_use]
    pub fn zero() -> Self {
        Self {
            matrix: Matrix3::zeros(),
        }
    }

    /// Validates `matrix` (kg·m²) as an inertia tensor; the result is exactly symmetrised.
    ///
    /// # Errors
    /// [`KinematicsError::NonFiniteEntry`], [`KinematicsError::AsymmetricInertia`],
    /// [`KinematicsError::NotPositiveDefinite`] (a principal moment below
    /// −[`INERTIA_TOLERANCE`]·trace) or [`KinematicsError::TriangleInequality`].
    pub fn new(matrix: Matrix3<f64>) -> Result<Self> {
        check_finite_matrix("inertia tensor", &matrix)?;
        let scale = matrix.diagonal().abs().sum();
        for (row, col) in [(0, 1), (0, 2), (1, 2)] {
            let (upper, lower) = (matrix[(row, col)], matrix[(col, row)]);
            if (upper - lower).abs() > INERTIA_TOLERANCE * scale {
                return Err(KinematicsError::AsymmetricInertia {
                    row,
                    col,
                    upper,
                    lower,
                });
            }
        }
        let tensor = Self {
            matrix: (matrix + matrix.transpose()) * 0.5,
        };
        let moments = tensor.principal().moments;
        let tol = INERTIA_TOLERANCE * scale;
        if moments[0] < -tol {
            return Err(KinematicsError::NotPositiveDefinite {
                min_moment: moments[0],
            });
        }
        let sum_of_two = moments[0] + moments[1];
        if sum_of_two < moments[2] - tol {
            return Err(KinematicsError::TriangleInequality {
                moments,
                sum_of_two,
                largest: moments[2],
            });
        }
        Ok(tensor)
    }

    /// `diag(i1, i2, i3)`, kg·m² (a tensor in its principal frame).
    ///
    /// # Errors
    /// As [`InertiaTensor::new`].
    pub fn from_principal(moments: [f64; 3]) -> Result<Self> {
        Self::new(Matrix3::from_diagonal(&Vector3::from(moments)))
    }

    /// Wraps a matrix known to be a valid tensor (sums and congruences of valid tensors).
    pub(crate) fn from_trusted(matrix: Matrix3<f64>) -> Self {
        Self {
            matrix: (matrix + matrix.transpose()) * 0.5,
        }
    }

    /// The tensor's matrix, kg·m².
    #[must_use]
    pub const fn matrix(&self) -> &Matrix3<f64> {
        &self.matrix
    }

    /// Trace (sum of principal moments), kg·m²; invariant under rotation.
    #[must_use]
    pub fn trace(&self) -> f64 {
        self.matrix.trace()
    }

    /// Determinant (product of principal moments), kg³·m⁶; invariant under rotation.
    #[must_use]
    pub fn determinant(&self) -> f64 {
        self.matrix.determinant()
    }

    /// Checks strict positive definiteness (smallest principal moment above
    /// [`INERTIA_TOLERANCE`]·trace), as needed when the tensor is inverted.
    ///
    /// # Errors
    /// [`KinematicsError::NotPositiveDefinite`] with the smallest moment.
    pub fn require_positive_definite(&self) -> Result<()> {
        let min_moment = self.principal().moments[0];
        if min_moment > INERTIA_TOLERANCE * self.trace() {
            Ok(())
        } else {
            Err(KinematicsError::NotPositiveDefinite { min_moment })
        }
    }

    /// The same tensor with components in frame B, given the DCM `C_BA` from its current frame
    /// A: `I_B = C_BA I_A C_BAᵀ`.
    ///
    /// # Errors
    /// [`KinematicsError::NonOrthonormal`] if `c_ba` is not a proper rotation.
    pub fn rotated(&self, c_ba: &Matrix3<f64>) -> Result<Self> {
        validate_dcm(c_ba)?;
        Ok(Self::from_trusted(c_ba * self.matrix * c_ba.transpose()))
    }

    /// The parallel-axis term `m (|d|² 1 − d dᵀ)` (kg·m²) of a mass `mass` (kg) at offset `d` (m).
    #[must_use]
    pub fn point_mass_term(mass: f64, d: &Vector3<f64>) -> Matrix3<f64> {
        (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * mass
    }

    /// Parallel-axis theorem: this tensor is about the mass centre of a body of mass `mass`
    /// (kg); returns the tensor about the point O where `centre_from_point` (m) is the mass
    /// centre's position relative to O: `I_O = I_C + m (|d|² 1 − d dᵀ)`.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidMass`] or [`KinematicsError::NonFiniteEntry`] for bad input.
    pub fn shifted_from_centre(&self, mass: f64, centre_from_point: &Vector3<f64>) -> Result<Self> {
        check_mass(mass)?;
        check_finite_vector("offset", centre_from_point)?;
        Ok(Self::from_trusted(
            self.matrix + Self::point_mass_term(mass, centre_from_point),
        ))
    }

    /// Inverse parallel-axis shift: this tensor is about a point O; returns the tensor about
    /// the mass centre, `I_C = I_O − m (|d|² 1 − d dᵀ)` (d = centre relative to O, m).
    ///
    /// # Errors
    /// As [`InertiaTensor::new`] if the result is not a valid tensor (O was not consistent with
    /// this mass and centre), plus the input checks of [`Self::shifted_from_centre`].
    pub fn shifted_to_centre(&self, mass: f64, centre_from_point: &Vector3<f64>) -> Result<Self> {
        check_mass(mass)?;
        check_finite_vector("offset", centre_from_point)?;
        Self::new(self.matrix - Self::point_mass_term(mass, centre_from_point))
    }

    /// Principal moments (ascending, kg·m²) and right-handed principal axes.
    #[must_use]
    pub fn principal(&self) -> PrincipalAxes {
        let eig = SymmetricEigen::new(self.matrix);
        let mut order = [0usize, 1, 2];
        order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
        let moments = order.map(|k| eig.eigenvalues[k]);
        let mut axes =
            Matrix3::from_columns(&order.map(|k| eig.eigenvectors.column(k).into_owned()));
        if axes.determinant() < 0.0 {
            axes.set_column(2, &(-axes.column(2)));
        }
        PrincipalAxes { moments, axes }
    }
}

impl TryFrom<[[f64; 3]; 3]> for InertiaTensor {
    type Error = KinematicsError;
    /// Validates a row-major matrix (kg·m²) with [`InertiaTensor::new`].
    fn try_from(rows: [[f64; 3]; 3]) -> Result<Self> {
        Self::new(Matrix3::from_fn(|r, c| rows[r][c]))
    }
}

impl From<InertiaTensor> for [[f64; 3]; 3] {
    fn from(t: InertiaTensor) -> Self {
        core::array::from_fn(|r| core::array::from_fn(|c| t.matrix[(r, c)]))
    }
}

impl core::ops::Add for InertiaTensor {
    type Output = Self;
    /// Sum of tensors about the same point in the same frame (a valid tensor).
    fn add(self, other: Self) -> Self {
        Self::from_trusted(self.matrix + other.matrix)
    }
}

/// Checks a mass (kg) is finite and positive.
pub(crate) fn check_mass(mass: f64) -> Result<()> {
    if mass.is_finite() && mass > 0.0 {
        Ok(())
    } else {
        Err(KinematicsError::InvalidMass { value: mass })
    }
}

pub(crate) fn check_finite_vector(what: &'static str, v: &Vector3<f64>) -> Result<()> {
    match v.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(row) => Err(KinematicsError::NonFiniteEntry {
            what,
            row,
            col: 0,
            value: v[row],
        }),
    }
}

fn check_finite_matrix(what: &'static str, m: &Matrix3<f64>) -> Result<()> {
    for row in 0..3 {
        for col in 0..3 {
            if !m[(row, col)].is_finite() {
                return Err(KinematicsError::NonFiniteEntry {
                    what,
                    row,
                    col,
                    value: m[(row, col)],
                });
            }
        }
    }
    Ok(())
}
