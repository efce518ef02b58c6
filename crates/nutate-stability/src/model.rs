//! Labelled second-order models `M q̈ + (G + D) q̇ + (K + H) q = 0` and the paper's reduction to
//! a first-order state `ẏ = A y` that keeps the rates of the cyclic attitude angles α1, α2 and
//! drops the angles themselves.

use crate::error::StabilityError;
use nalgebra::DMatrix;
use serde::Serialize;

/// Coordinate group, for participation and labels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, PartialOrd, Ord)]
#[serde(rename_all = "snake_case")]
pub enum Group {
    /// Transverse attitude α1, α2 (nutation).
    Nutation,
    /// Platform damper δ1, δ2.
    Damper,
    /// Fuel tilt ξ1, ξ2.
    Fuel,
    /// Appendage (array) modal coordinates.
    Appendage,
}

impl Group {
    /// All groups in label order.
    pub const ALL: [Self; 4] = [Self::Nutation, Self::Damper, Self::Fuel, Self::Appendage];

    /// Lower-case name.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Nutation => "nutation",
            Self::Damper => "damper",
            Self::Fuel => "fuel",
            Self::Appendage => "appendage",
        }
    }
}

/// A labelled linear model (SI: rows are generalized forces in N·m for angles).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MatrixModel {
    /// Coordinate names in equation order.
    pub names: Vec<String>,
    /// Group of each coordinate.
    pub groups: Vec<Group>,
    /// Mass matrix M (symmetric positive definite) [kg·m²].
    pub mass: DMatrix<f64>,
    /// Gyroscopic matrix G (skew) [N·m·s].
    pub gyroscopic: DMatrix<f64>,
    /// Damping matrix D (symmetric) [N·m·s].
    pub damping: DMatrix<f64>,
    /// Stiffness matrix K (symmetric) [N·m].
    pub stiffness: DMatrix<f64>,
    /// Circulatory matrix H (skew) [N·m].
    pub circulatory: DMatrix<f64>,
}

/// The first-order reduced system `ẏ = A y`, y = (q̇ of every coordinate, q of the
/// non-cyclic coordinates).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StateSystem {
    /// State matrix A (1/s).
    pub a: DMatrix<f64>,
    /// Number of coordinates n (the first n states are their rates).
    pub dof: usize,
    /// Coordinate index of each retained displacement state (states n..).
    pub retained: Vec<usize>,
    /// Group of each coordinate.
    pub groups: Vec<Group>,
    /// Coordinate names.
    pub names: Vec<String>,
    /// Diagonal of M (kinetic-energy weights of the rate states).
    pub mass_diagonal: Vec<f64>,
}

impl MatrixModel {
    /// An all-zero model on the given coordinates.
    #[must_use]
    pub fn zeros(names: Vec<String>, groups: Vec<Group>) -> Self {
        let n = names.len();
        let z = DMatrix::zeros(n, n);
        Self {
            names,
            groups,
            mass: z.clone(),
            gyroscopic: z.clone(),
            damping: z.clone(),
            stiffness: z.clone(),
            circulatory: z,
        }
    }

    /// Number of coordinates.
    #[must_use]
    pub fn dof(&self) -> usize {
        self.names.len()
    }

    /// Index of a coordinate by name.
    #[must_use]
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// The largest absolute difference between two models' matrices (same coordinates).
    #[must_use]
    pub fn max_difference(&self, other: &Self) -> f64 {
        let pairs = [
            (&self.mass, &other.mass),
            (&self.gyroscopic, &other.gyroscopic),
            (&self.damping, &other.damping),
            (&self.stiffness, &other.stiffness),
            (&self.circulatory, &other.circulatory),
        ];
        pairs
            .iter()
            .map(|(a, b)| {
                if a.shape() == b.shape() {
                    (*a - *b).abs().max()
                } else {
                    f64::INFINITY
                }
            })
            .fold(0.0, f64::max)
    }

    /// The paper's reduction: drops the displacements of the nutation coordinates (they must
    /// be cyclic: zero columns in K and H) and keeps their rates.
    ///
    /// # Errors
    /// [`StabilityError::NotCyclic`] if an α column of K or H is non-zero;
    /// [`StabilityError::SingularMass`] if M is not positive definite.
    pub fn reduce(&self) -> Result<StateSystem, StabilityError> {
        let n = self.dof();
        let scale = self
            .stiffness
            .abs()
            .max()
            .max(self.circulatory.abs().max())
            .max(1e-300);
        let mut retained = Vec::with_capacity(n);
        for j in 0..n {
            if self.groups[j] == Group::Nutation {
                for (mat, label) in [(&self.stiffness, "K"), (&self.circulatory, "H")] {
                    let col = mat.column(j).abs().max();
                    if col > 1e-12 * scale {
                        return Err(StabilityError::NotCyclic {
                            coordinate: self.names[j].clone(),
                            matrix: label.into(),
                            value: col,
                        });
                    }
                }
            } else {
                retained.push(j);
            }
        }
        let chol = self
            .mass
            .clone()
            .cholesky()
            .ok_or_else(|| StabilityError::SingularMass {
                pivot: self.mass.clone().symmetric_eigen().eigenvalues.min(),
            })?;
        let c = &self.gyroscopic + &self.damping;
        let k = &self.stiffness + &self.circulatory;
        let k_r = DMatrix::from_fn(n, retained.len(), |i, j| k[(i, retained[j])]);
        let minv_c = chol.solve(&c);
        let minv_k = chol.solve(&k_r);
        let r = retained.len();
        let mut a = DMatrix::zeros(n + r, n + r);
        a.view_mut((0, 0), (n, n)).copy_from(&(-minv_c));
        a.view_mut((0, n), (n, r)).copy_from(&(-minv_k));
        for (row, &j) in retained.iter().enumerate() {
            a[(n + row, j)] = 1.0;
        }
        Ok(StateSystem {
            a,
            dof: n,
            retained,
            groups: self.groups.clone(),
            names: self.names.clone(),
            mass_diagonal: (0..n).map(|i| self.mass[(i, i)]).collect(),
        })
    }
}
