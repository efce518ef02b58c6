//! The labelled linear equations of motion M q̈ + (G + D) q̇ + (K + H) q = f0 and the
//! second-order energies they came from.

use crate::coords::Coordinate;
use crate::error::LagrangeError;
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// A function of the perturbation variables (δq, δq̇) expanded to second order:
/// `c + gᵀx + ½ xᵀ H x` with `x = (δq₁..δq_n, δq̇₁..δq̇_n)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct QuadraticForm {
    /// Value at the nominal point.
    pub constant: f64,
    /// Gradient with respect to x (length 2n).
    pub gradient: DVector<f64>,
    /// Hessian with respect to x (2n × 2n, symmetric).
    pub hessian: DMatrix<f64>,
}

/// Which of the five coefficient matrices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum MatrixKind {
    /// M, symmetric (kg, kg m, kg m²).
    Mass,
    /// G, skew-symmetric gyroscopic matrix.
    Gyroscopic,
    /// D, symmetric damping matrix.
    Damping,
    /// K, symmetric stiffness matrix.
    Stiffness,
    /// H, skew-symmetric circulatory matrix.
    Circulatory,
}

impl MatrixKind {
    /// All five, in the order M, G, D, K, H.
    pub const ALL: [Self; 5] = [
        Self::Mass,
        Self::Gyroscopic,
        Self::Damping,
        Self::Stiffness,
        Self::Circulatory,
    ];

    /// The one-letter symbol used in the paper-style equations.
    #[must_use]
    pub const fn symbol(self) -> &'static str {
        match self {
            Self::Mass => "M",
            Self::Gyroscopic => "G",
            Self::Damping => "D",
            Self::Stiffness => "K",
            Self::Circulatory => "H",
        }
    }
}

/// Linearized equations `M q̈ + (G + D) q̇ + (K + H) q = f0` about a nominal motion, every row
/// and column labelled by a [`Coordinate`]. SI units throughout: row i is a generalized force
/// (N for a length coordinate, N m for an angle); M is symmetric positive definite, G skew,
/// D symmetric, K symmetric, H skew (these splits are exact: G and D are the skew and symmetric
/// parts of the full velocity coefficient, K and H of the full displacement coefficient).
/// `f0` is the residual generalized force of the nominal motion (zero when the nominal motion
/// is a solution).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinearSystem {
    /// Row/column labels, in equation order.
    pub coordinates: Vec<Coordinate>,
    /// Mass matrix M.
    pub mass: DMatrix<f64>,
    /// Gyroscopic matrix G (skew).
    pub gyroscopic: DMatrix<f64>,
    /// Damping matrix D (symmetric).
    pub damping: DMatrix<f64>,
    /// Stiffness matrix K (symmetric; includes centrifugal terms −∂²T/∂q²).
    pub stiffness: DMatrix<f64>,
    /// Circulatory matrix H (skew).
    pub circulatory: DMatrix<f64>,
    /// Residual generalized force of the nominal motion, f0.
    pub nominal_force: DVector<f64>,
    /// Kinetic energy T to second order (J).
    pub kinetic: QuadraticForm,
    /// Potential energy U to second order (J).
    pub potential: QuadraticForm,
    /// Rayleigh dissipation function R to second order (W).
    pub dissipation: QuadraticForm,
    /// Time of the expansion (s).
    pub time: f64,
}

impl LinearSystem {
    /// Number of degrees of freedom.
    #[must_use]
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }

    /// Coordinate names in equation order.
    #[must_use]
    pub fn names(&self) -> Vec<&str> {
        self.coordinates.iter().map(|c| c.name.as_str()).collect()
    }

    /// Equation index of a coordinate.
    #[must_use]
    pub fn index(&self, name: &str) -> Option<usize> {
        self.coordinates.iter().position(|c| c.name == name)
    }

    /// One of the five matrices.
    #[must_use]
    pub fn matrix(&self, kind: MatrixKind) -> &DMatrix<f64> {
        match kind {
            MatrixKind::Mass => &self.mass,
            MatrixKind::Gyroscopic => &self.gyroscopic,
            MatrixKind::Damping => &self.damping,
            MatrixKind::Stiffness => &self.stiffness,
            MatrixKind::Circulatory => &self.circulatory,
        }
    }

    /// The entry of a matrix by row and column coordinate name.
    #[must_use]
    pub fn entry(&self, kind: MatrixKind, row: &str, col: &str) -> Option<f64> {
        Some(self.matrix(kind)[(self.index(row)?, self.index(col)?)])
    }

    /// The velocity coefficient G + D.
    #[must_use]
    pub fn velocity_matrix(&self) -> DMatrix<f64> {
        &self.gyroscopic + &self.damping
    }

    /// The displacement coefficient K + H.
    #[must_use]
    pub fn displacement_matrix(&self) -> DMatrix<f64> {
        &self.stiffness + &self.circulatory
    }

    /// First-order state matrix A of `ẏ = A y`, `y = (q, q̇)`:
    /// `A = [[0, I], [−M⁻¹(K + H), −M⁻¹(G + D)]]` (1/s² and 1/s blocks).
    ///
    /// # Errors
    /// [`LagrangeError::SingularMassMatrix`] if M cannot be Cholesky-factorized.
    pub fn state_matrix(&self) -> Result<DMatrix<f64>, LagrangeError> {
        let n = self.dof();
        let chol = self
            .mass
            .clone()
            .cholesky()
            .ok_or_else(|| self.mass_error())?;
        let a21 = -chol.solve(&self.displacement_matrix());
        let a22 = -chol.solve(&self.velocity_matrix());
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n)).copy_from(&a21);
        a.view_mut((n, n), (n, n)).copy_from(&a22);
        Ok(a)
    }

    /// The residual f0 by coordinate name, for every entry with |f0ᵢ| > `tolerance`
    /// (N or N m).
    #[must_use]
    pub fn residuals_above(&self, tolerance: f64) -> Vec<(String, f64)> {
        self.coordinates
            .iter()
            .zip(self.nominal_force.iter())
            .filter(|(_, f)| f.abs() > tolerance || !f.is_finite())
            .map(|(c, f)| (c.name.clone(), *f))
            .collect()
    }

    /// The mass-matrix error with the smallest eigenvalue and the coordinate most involved.
    pub(crate) fn mass_error(&self) -> LagrangeError {
        let eig = self.mass.clone().symmetric_eigen();
        let (imin, min) =
            eig.eigenvalues
                .iter()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |(i0, m0), (i, &m)| if m < m0 { (i, m) } else { (i0, m0) },
                );
        let max = eig
            .eigenvalues
            .iter()
            .fold(f64::NEG_INFINITY, |m, &v| m.max(v));
        let v = eig.eigenvectors.column(imin);
        let k = v.iamax();
        LagrangeError::SingularMassMatrix {
            min_eigenvalue: min,
            max_eigenvalue: max,
            coordinate: self
                .coordinates
                .get(k)
                .map_or_else(String::new, |c| c.name.clone()),
        }
    }

    /// The whole system as pretty JSON (serde field names as in this struct; matrices as
    /// nalgebra serializes them: column-major `[data, rows, cols]`).
    ///
    /// # Errors
    /// [`LagrangeError::Export`] if serialization fails.
    pub fn to_json(&self) -> Result<String, LagrangeError> {
        serde_json::to_string_pretty(self).map_err(|e| LagrangeError::Export(e.to_string()))
    }

    /// One matrix as CSV: a header row `coordinate,<names...>` then one row per coordinate
    /// (full precision, `{:e}` formatting).
    #[must_use]
    pub fn to_csv(&self, kind: MatrixKind) -> String {
        let m = self.matrix(kind);
        let mut s = String::from(kind.symbol());
        for c in &self.coordinates {
            s.push(',');
            s.push_str(&c.name);
        }
        s.push('\n');
        for (i, c) in self.coordinates.iter().enumerate() {
            s.push_str(&c.name);
            for j in 0..self.dof() {
                s.push_str(&format!(",{:e}", m[(i, j)]));
            }
            s.push('\n');
        }
        s
    }

    /// All five matrices and f0 as one long CSV table `matrix,row,col,value` (only non-zero
    /// entries), convenient for scripts.
    #[must_use]
    pub fn to_csv_long(&self) -> String {
        let mut s = String::from("matrix,row,col,value\n");
        for kind in MatrixKind::ALL {
            let m = self.matrix(kind);
            for i in 0..self.dof() {
                for j in 0..self.dof() {
                    if m[(i, j)] != 0.0 {
                        s.push_str(&format!(
                            "{},{},{},{:e}\n",
                            kind.symbol(),
                            self.coordinates[i].name,
                            self.coordinates[j].name,
                            m[(i, j)]
                        ));
                    }
                }
            }
        }
        for (c, f) in self.coordinates.iter().zip(self.nominal_force.iter()) {
            if *f != 0.0 {
                s.push_str(&format!("f0,{},,{:e}\n", c.name, f));
            }
        }
        s
    }
}
