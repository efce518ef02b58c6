//! The shared damper interface: dissipation matrices plus the power a motion dissipates.
//!
//! Every model of this crate implements [`Dissipator`]. A damper acts on a few named
//! generalized coordinates `q` (a subset of the satellite's) through the linear generalized force
//!
//! ```text
//! Q = −D q̇ − H q,      D = Dᵀ ⪰ 0 (damping),  H = −Hᵀ (circulatory),
//! ```
//!
//! which enters the equations of motion as `M q̈ + (G + D) q̇ + (K + H) q = 0`. Separately it
//! reports the power it turns into heat, `P = |B x|² ≥ 0` with `x = [q; q̇]` and a "power
//! factor" `B` (so that `W = BᵀB` is positive semidefinite by construction and `P` can never
//! come out negative, not even by rounding). For a damper whose
//! dissipation is a Rayleigh function of `q̇` alone, `P = q̇ᵀ D q̇ = −Q·q̇`; for a damper inside a
//! spinning body described in despun coordinates (the rotor fuel), `−Q·q̇` is *not* the heat:
//! the despin drive exchanges work with the body, and only the rate relative to the damper's own
//! housing dissipates. That is why the power is a separate quadratic form.
//!
//! # Adding a damper
//! A ball-in-tube damper on the platform, a wheel damper in the rotor or any linear viscous
//! device needs only: its coordinate names, its `D`, its `H` (zero unless it sits in a body
//! spinning relative to the coordinates' axes) and its power factor `B` (for a Rayleigh
//! damper `[0, D^½]`, which [`rayleigh_power_factor`] builds). Its inertia and stiffness go to
//! the Lagrange builder as ordinary components (a particle, a spring); see `docs/damping.md`.
//!
//! ```
//! use nalgebra::DMatrix;
//! use nutate_damping::{Dissipator, rayleigh_power_factor};
//!
//! /// A dashpot of coefficient c (N·s/m) on one coordinate x (m).
//! struct Dashpot(f64);
//! impl Dissipator for Dashpot {
//!     fn coordinates(&self) -> Vec<String> { vec!["x".into()] }
//!     fn damping_matrix(&self) -> DMatrix<f64> { DMatrix::from_element(1, 1, self.0) }
//!     fn circulatory_matrix(&self) -> DMatrix<f64> { DMatrix::zeros(1, 1) }
//!     fn power_factor(&self) -> DMatrix<f64> { rayleigh_power_factor(&self.damping_matrix()) }
//! }
//! let p = Dashpot(2.0).dissipated_power(&[0.0], &[3.0]).unwrap();
//! assert!((p - 18.0).abs() < 1e-12); // c ẋ² = 2 · 9 W
//! ```

use crate::DampingError;
use nalgebra::{Complex, DMatrix, DVector};

/// A linear dissipative device acting on named generalized coordinates.
pub trait Dissipator {
    /// The names of the coordinates, in the order of the rows and columns of every matrix.
    fn coordinates(&self) -> Vec<String>;

    /// The symmetric positive-semidefinite damping matrix `D` (`Q = −D q̇ − H q`), in SI units
    /// of generalized force per generalized rate (N·m·s/rad for angles, N·s/m for lengths).
    fn damping_matrix(&self) -> DMatrix<f64>;

    /// The skew-symmetric circulatory matrix `H` (`Q = −D q̇ − H q`), generalized force per
    /// generalized coordinate (N·m/rad for angles).
    fn circulatory_matrix(&self) -> DMatrix<f64>;

    /// The power factor `B` (`r × 2n`, W^½ units): `|B [q; q̇]|²` is the power dissipated (W).
    fn power_factor(&self) -> DMatrix<f64>;

    /// The symmetric positive-semidefinite `2n × 2n` power form `W = BᵀB`
    /// (`P = [q; q̇]ᵀ W [q; q̇]`).
    fn power_form(&self) -> DMatrix<f64> {
        let b = self.power_factor();
        b.transpose() * b
    }

    /// The generalized force `Q = −D q̇ − H q` of a motion `(q, q̇)`.
    ///
    /// # Errors
    /// [`DampingError::DimensionMismatch`] if `q` or `q̇` has the wrong length.
    fn generalized_force(&self, q: &[f64], q_dot: &[f64]) -> Result<DVector<f64>, DampingError> {
        let n = self.coordinates().len();
        check_len("q", n, q.len())?;
        check_len("q_dot", n, q_dot.len())?;
        let q = DVector::from_column_slice(q);
        let q_dot = DVector::from_column_slice(q_dot);
        Ok(-(self.damping_matrix() * q_dot + self.circulatory_matrix() * q))
    }

    /// The instantaneous power dissipated by the motion `(q, q̇)` (W); never negative.
    ///
    /// # Errors
    /// [`DampingError::DimensionMismatch`] if `q` or `q̇` has the wrong length.
    fn dissipated_power(&self, q: &[f64], q_dot: &[f64]) -> Result<f64, DampingError> {
        let n = self.coordinates().len();
        check_len("q", n, q.len())?;
        check_len("q_dot", n, q_dot.len())?;
        let x = DVector::from_iterator(2 * n, q.iter().chain(q_dot).copied());
        Ok((self.power_factor() * x).norm_squared())
    }

    /// The cycle-mean power (W) of the harmonic motion `q(t) = Re(ẑ e^{iωt})`,
    /// `q̇ = Re(iω ẑ e^{iωt})`, i.e. `½ xᴴ W x` with `x = [ẑ; iω ẑ]`. For a lightly decaying
    /// eigenmode, pass its eigenvector and `ω = Im λ`: this is the Ė_k of the Likins energy
    /// sink (see [`crate::energy_sink`]). Equals `½ |B x|²`.
    ///
    /// # Errors
    /// [`DampingError::DimensionMismatch`] if `amplitude` has the wrong length.
    fn mean_power(&self, amplitude: &[Complex<f64>], omega: f64) -> Result<f64, DampingError> {
        let n = self.coordinates().len();
        check_len("amplitude", n, amplitude.len())?;
        let iw = Complex::new(0.0, omega);
        let x = DVector::from_iterator(
            2 * n,
            amplitude
                .iter()
                .copied()
                .chain(amplitude.iter().map(|z| iw * z)),
        );
        let b = self.power_factor().map(|v| Complex::new(v, 0.0));
        Ok(0.5 * (b * x).norm_squared())
    }

    /// `D` and `H` scattered into the rows and columns of the system coordinates `names`
    /// (entries of other coordinates are zero), for direct addition to a linear system.
    ///
    /// # Errors
    /// [`DampingError::UnknownCoordinate`] if a coordinate of this damper is not in `names`.
    fn scatter(&self, names: &[String]) -> Result<(DMatrix<f64>, DMatrix<f64>), DampingError> {
        let local = self.coordinates();
        let index = local
            .iter()
            .map(|c| {
                names
                    .iter()
                    .position(|n| n == c)
                    .ok_or_else(|| DampingError::UnknownCoordinate { name: c.clone() })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let (d, h) = (self.damping_matrix(), self.circulatory_matrix());
        let n = names.len();
        let mut dg = DMatrix::zeros(n, n);
        let mut hg = DMatrix::zeros(n, n);
        for (i, &gi) in index.iter().enumerate() {
            for (j, &gj) in index.iter().enumerate() {
                dg[(gi, gj)] += d[(i, j)];
                hg[(gi, gj)] += h[(i, j)];
            }
        }
        Ok((dg, hg))
    }
}

/// The power factor `B = [0, D^½]` of a Rayleigh damper (`P = q̇ᵀ D q̇`), for a symmetric
/// positive-semidefinite `D`: `D^½ = Λ^½ Vᵀ` from its symmetric eigen-decomposition
/// (diagonal `D` is taken directly). Eigenvalues below zero by rounding are clamped to zero.
#[must_use]
pub fn rayleigh_power_factor(damping: &DMatrix<f64>) -> DMatrix<f64> {
    let n = damping.nrows();
    let mut b = DMatrix::zeros(n, 2 * n);
    if is_diagonal(damping) {
        for i in 0..n {
            b[(i, n + i)] = damping[(i, i)].max(0.0).sqrt();
        }
        return b;
    }
    let sym = (damping + damping.transpose()) * 0.5;
    // Bounded Jacobi-type iteration: a damper's D is small (≤ a few dozen coordinates).
    match nalgebra::SymmetricEigen::try_new(sym, f64::EPSILON, 10_000) {
        Some(e) => {
            let root = DMatrix::from_diagonal(&e.eigenvalues.map(|l| l.max(0.0).sqrt()));
            b.view_mut((0, n), (n, n))
                .copy_from(&(root * e.eigenvectors.transpose()));
        }
        None => {
            // Not reached for finite symmetric input; fall back to the diagonal part.
            for i in 0..n {
                b[(i, n + i)] = damping[(i, i)].max(0.0).sqrt();
            }
        }
    }
    b
}

fn is_diagonal(m: &DMatrix<f64>) -> bool {
    (0..m.nrows()).all(|i| (0..m.ncols()).all(|j| i == j || m[(i, j)] == 0.0))
}

fn check_len(what: &str, expected: usize, got: usize) -> Result<(), DampingError> {
    if expected == got {
        Ok(())
    } else {
        Err(DampingError::DimensionMismatch {
            what: what.to_string(),
            expected,
            got,
        })
    }
}
