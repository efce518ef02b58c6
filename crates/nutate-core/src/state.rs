//! The first-order form `ẏ = A y` of a linear model, with cyclic coordinates dropped.

use crate::error::CoreError;
use crate::linear::{Coordinate, LinearModel};
use crate::max_abs;
use nalgebra::DMatrix;
use serde::Serialize;

/// The first-order reduced system `ẏ = A y` with y = (q̇ of every coordinate, q of the
/// non-cyclic coordinates): a cyclic coordinate (one that enters only through its rate, as
/// the attitude angles α1, α2 of a spinning satellite) keeps its rate state and loses its
/// displacement state, whose eigenvalue would be an exact zero.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StateSpace {
    /// State matrix A (1/s). In JSON a nested row-major list.
    #[serde(with = "crate::serde_rows::dmatrix")]
    pub a: DMatrix<f64>,
    /// Number of coordinates n (the first n states are their rates).
    pub dof: usize,
    /// Coordinate index of each retained displacement state (states n..).
    pub retained: Vec<usize>,
    /// The coordinates of the model.
    pub coordinates: Vec<Coordinate>,
    /// Diagonal of M: the kinetic-energy weights of the rate states.
    pub mass_diagonal: Vec<f64>,
}

impl StateSpace {
    /// State names: `<coordinate>_dot` for every rate, then the retained displacements.
    #[must_use]
    pub fn state_names(&self) -> Vec<String> {
        self.coordinates
            .iter()
            .map(|c| format!("{}_dot", c.name))
            .chain(
                self.retained
                    .iter()
                    .map(|&j| self.coordinates[j].name.clone()),
            )
            .collect()
    }

    /// Number of states.
    #[must_use]
    pub fn len(&self) -> usize {
        self.a.nrows()
    }

    /// Whether the system has no states.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.a.nrows() == 0
    }
}

/// Relative size below which a cyclic coordinate's column of K or H counts as zero.
const CYCLIC_TOLERANCE: f64 = 1e-12;

impl LinearModel {
    /// The first-order system with the coordinates for which `cyclic` holds reduced to their
    /// rates: `A = [[−M⁻¹(G + D), −M⁻¹(K + H)_r], [E_r, 0]]`, where `_r` keeps the columns of
    /// the retained (non-cyclic) coordinates and E_r picks their rates.
    ///
    /// # Errors
    /// [`CoreError::NotCyclic`] if a cyclic coordinate's column of K or H exceeds 1e-12 of
    /// the largest entry of K and H; [`CoreError::SingularMass`] if M is not positive definite.
    pub fn state_space(
        &self,
        cyclic: impl Fn(&Coordinate) -> bool,
    ) -> Result<StateSpace, CoreError> {
        let n = self.dof();
        let scale = max_abs(self.stiffness.as_slice())
            .max(max_abs(self.circulatory.as_slice()))
            .max(1e-300);
        let mut retained = Vec::with_capacity(n);
        for j in 0..n {
            if cyclic(&self.coordinates[j]) {
                for (mat, label) in [(&self.stiffness, "K"), (&self.circulatory, "H")] {
                    let col = max_abs(&mat.as_slice()[j * n..(j + 1) * n]);
                    if col > CYCLIC_TOLERANCE * scale {
                        return Err(CoreError::NotCyclic {
                            coordinate: self.coordinates[j].name.clone(),
                            matrix: label,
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
            .ok_or_else(|| self.mass_error())?;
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
        Ok(StateSpace {
            a,
            dof: n,
            retained,
            coordinates: self.coordinates.clone(),
            mass_diagonal: (0..n).map(|i| self.mass[(i, i)]).collect(),
        })
    }
}
