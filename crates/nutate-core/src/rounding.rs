//! Couplings that are rounding, not physics: the off-diagonal entries of a linear model that
//! an assembly made non-zero only by the order of its floating-point operations.
//!
//! A model assembled numerically (energies expanded through frames, a mirror wing turned by
//! `sin(π) = 1.2e-16`, modal coordinates combined as (a ± b)/√2) has entries like
//! M[α1, α2] = 3e-14 kg·m² where the physics has an exact zero (the hand-derived model has
//! it). They change no eigenvalue beyond rounding, but they hide the block structure of the
//! state matrix, which decides how much an eigen-solve costs (`nutate-stability` solves
//! block by block). [`LinearModel::drop_rounding_couplings`] removes them by an argued floor.

use crate::linear::{LinearModel, MatrixKind};

impl LinearModel {
    /// Sets to zero every off-diagonal pair (i, j), (j, i) of M, G, D, K and H that is within
    /// inner-product rounding of zero, and returns how many entries it set.
    ///
    /// The floor is read in mass-normalized coordinates, where every coordinate has unit
    /// modal mass and the matrices are comparable whatever the units (rad, m):
    /// X̃ = S X S with S = diag(M_ii^(−1/2)), so M̃ has a unit diagonal, |M̃_ij| ≤ 1, and K̃,
    /// G̃, D̃, H̃ are in s⁻² and s⁻¹. A pair is dropped when both |X̃_ij| and |X̃_ji| are at
    /// most γ_n · max|X̃|, with γ_n = n u / (1 − n u), u = ε/2 the unit roundoff and n the
    /// number of coordinates: the bound on the rounding of an inner product of length n
    /// (Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., §3.1), the error
    /// any entry of Tᵀ X T or of a sum of n products can carry. The change it makes is a
    /// perturbation of the mass-normalized state matrix of size about γ_n ‖Ã‖, the same as
    /// the backward error of the QR algorithm that solves it (Golub & Van Loan, §7.5.6),
    /// which deflates by the same kind of test; so no eigenvalue moves beyond what the solve
    /// itself leaves.
    ///
    /// Diagonals are never touched, and neither is anything when M's diagonal is not
    /// positive and finite (the model is then not a mechanical one; `check_structure` says
    /// why).
    ///
    /// ```
    /// use nutate_core::{Coordinate, LinearModel};
    ///
    /// let coords = vec![Coordinate::new("alpha1", "nutation"), Coordinate::new("alpha2", "nutation")];
    /// let mut m = LinearModel::zeros(coords);
    /// m.mass[(0, 0)] = 708.0; // kg·m²
    /// m.mass[(1, 1)] = 1420.0;
    /// m.mass[(0, 1)] = 3.1e-14; // a product of inertia that is rounding
    /// m.mass[(1, 0)] = 3.1e-14;
    /// m.stiffness[(0, 1)] = 0.5; // a real coupling (N·m/rad)
    /// m.stiffness[(1, 0)] = 0.5;
    /// assert_eq!(m.drop_rounding_couplings(), 2);
    /// assert_eq!(m.mass[(0, 1)], 0.0);
    /// assert_eq!(m.stiffness[(0, 1)], 0.5);
    /// ```
    pub fn drop_rounding_couplings(&mut self) -> usize {
        let n = self.dof();
        let Some(scale) = mass_scaling(self) else {
            return 0;
        };
        let u = f64::EPSILON / 2.0;
        #[allow(clippy::cast_precision_loss)] // a model's dimension, far below 2^52
        let nu = n as f64 * u;
        let gamma = nu / (1.0 - nu);
        let mut dropped = 0;
        for kind in MatrixKind::ALL {
            let x = self.matrix_mut(kind);
            let scaled = |x: &nalgebra::DMatrix<f64>, i: usize, j: usize| {
                (x[(i, j)] * scale[i] * scale[j]).abs()
            };
            let mut largest = 0.0_f64;
            for j in 0..n {
                for i in 0..n {
                    largest = largest.max(scaled(x, i, j));
                }
            }
            let floor = gamma * largest;
            for j in 0..n {
                for i in 0..j {
                    let pair = (x[(i, j)], x[(j, i)]);
                    if pair == (0.0, 0.0) {
                        continue;
                    }
                    if scaled(x, i, j) <= floor && scaled(x, j, i) <= floor {
                        dropped += usize::from(pair.0 != 0.0) + usize::from(pair.1 != 0.0);
                        x[(i, j)] = 0.0;
                        x[(j, i)] = 0.0;
                    }
                }
            }
        }
        dropped
    }
}

/// S = diag(M_ii^(−1/2)), or `None` if a diagonal entry of M is not positive and finite.
fn mass_scaling(model: &LinearModel) -> Option<Vec<f64>> {
    (0..model.dof())
        .map(|i| {
            let m = model.mass[(i, i)];
            (m.is_finite() && m > 0.0).then(|| m.sqrt().recip())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use crate::{Coordinate, LinearModel};
    use nalgebra::DMatrix;
    use proptest::prelude::*;

    fn model(n: usize) -> LinearModel {
        LinearModel::zeros(
            (0..n)
                .map(|i| Coordinate::new(&format!("q{i}"), "g"))
                .collect(),
        )
    }

    /// A random gyroscopic model with masses over six decades (angles against metres) and
    /// real couplings of every size from 1e-10 of the largest entry up.
    fn random_model(n: usize, values: &[f64]) -> LinearModel {
        let mut m = model(n);
        let mut v = values.iter().copied().cycle();
        let mut next = || v.next().unwrap_or(0.5);
        for i in 0..n {
            m.mass[(i, i)] = 10f64.powf(6.0 * next() - 3.0);
        }
        let s: Vec<f64> = (0..n).map(|i| m.mass[(i, i)].sqrt()).collect();
        for j in 0..n {
            for i in 0..j {
                // Couplings of relative size 1e-10 .. 0.1 in the mass-normalized matrices.
                let rel = |r: f64| 10f64.powf(9.0 * r - 10.0);
                let (mr, gr, kr) = (rel(next()), rel(next()), rel(next()));
                m.mass[(i, j)] = mr * s[i] * s[j];
                m.mass[(j, i)] = m.mass[(i, j)];
                m.gyroscopic[(i, j)] = gr * s[i] * s[j];
                m.gyroscopic[(j, i)] = -m.gyroscopic[(i, j)];
                m.stiffness[(i, j)] = kr * s[i] * s[j];
                m.stiffness[(j, i)] = m.stiffness[(i, j)];
            }
            m.stiffness[(j, j)] = (1.0 + 100.0 * next()) * s[j] * s[j];
        }
        m
    }

    proptest! {
        /// Real couplings, down to 1e-10 of the largest entry, are all kept; the same model
        /// with rounding-sized entries (a few ε of each pair's scale) added where it had zeros
        /// gets exactly its zeros back, whatever the units of each coordinate.
        #[test]
        fn drops_rounding_and_keeps_physics(
            n in 3usize..12,
            values in proptest::collection::vec(0.0f64..1.0, 64),
            holes in proptest::collection::vec(any::<bool>(), 66),
        ) {
            let mut clean = random_model(n, &values);
            let mut pairs = 0;
            let mut hole = holes.iter().cycle();
            for j in 0..n {
                for i in 0..j {
                    // (0, 1) stays: the scale the rounding is measured against.
                    if *hole.next().unwrap_or(&false) && (i, j) != (0, 1) {
                        clean.gyroscopic[(i, j)] = 0.0;
                        clean.gyroscopic[(j, i)] = 0.0;
                        pairs += 1;
                    }
                }
            }
            let mut kept = clean.clone();
            prop_assert_eq!(kept.drop_rounding_couplings(), 0);
            prop_assert_eq!(&kept, &clean);

            let mut noisy = clean.clone();
            let g_max = (0..n)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .map(|(i, j)| {
                    (clean.gyroscopic[(i, j)]
                        / (clean.mass[(i, i)] * clean.mass[(j, j)]).sqrt())
                    .abs()
                })
                .fold(0.0, f64::max);
            for j in 0..n {
                for i in 0..j {
                    if clean.gyroscopic[(i, j)] == 0.0 {
                        // One rounding unit of the largest scaled entry: what a
                        // cancellation in an O(max) sum leaves.
                        let e = f64::EPSILON * g_max
                            * (clean.mass[(i, i)] * clean.mass[(j, j)]).sqrt();
                        noisy.gyroscopic[(i, j)] = e;
                        noisy.gyroscopic[(j, i)] = -e;
                    }
                }
            }
            prop_assert_eq!(noisy.drop_rounding_couplings(), 2 * pairs);
            prop_assert_eq!(&noisy, &clean);
        }
    }

    /// An entry dropped on one side only would break the symmetry of M: the pair goes
    /// together or stays together.
    #[test]
    fn pairs_are_dropped_together() {
        let mut m = model(2);
        m.mass = DMatrix::from_row_slice(2, 2, &[1.0, 1e-20, 0.3, 1.0]);
        assert_eq!(m.drop_rounding_couplings(), 0);
        assert_eq!(m.mass[(0, 1)].to_bits(), 1e-20_f64.to_bits());
    }

    /// A model whose M has a non-positive diagonal is not scaled and not touched.
    #[test]
    fn a_singular_mass_leaves_the_model_alone() {
        let mut m = model(2);
        m.mass[(0, 0)] = 1.0;
        m.stiffness[(0, 1)] = 1e-30;
        m.stiffness[(1, 0)] = 1e-30;
        m.stiffness[(0, 0)] = 1.0;
        assert_eq!(m.drop_rounding_couplings(), 0);
        assert_eq!(m.stiffness[(0, 1)].to_bits(), 1e-30_f64.to_bits());
    }
}
