//! The rigid vehicle's nutation frequency: the torque-free gyrostat (all parts frozen, the
//! rotors spinning) linearized about its nominal spin.
//!
//! A rotor held at its rate relative to the bus (a momentum wheel's speed loop) is part of
//! the inertia J about the mass centre and carries the constant relative momentum I_a ω_r u.
//! A free rotor (no motor torque) keeps its absolute axial momentum I_a (Ω u·a3 + ω_r) u:
//! its axial inertia I_a u uᵀ leaves J (the bus can turn about u without turning it). The
//! fuel in a rotor spins with it. With J so formed, h the sum of the rotors' momenta, Ω the
//! bus spin rate about a3 and H = J Ω a3 + h, Euler's equations J ω̇ + ω × (J ω + h) = 0
//! perturbed about ω = Ω a3 give J δω̇ = ([H×] − Ω [a3×] J) δω. At an equilibrium
//! (Ω a3 × H = 0) the matrix A = J⁻¹([H×] − Ω[a3×]J) has trace 0 and determinant 0 (|H|²
//! is conserved), so its characteristic polynomial is λ (λ² + c₂), c₂ the sum of its
//! principal 2 × 2 minors, and the bus sees the nutation at ν = √c₂. Closed forms this
//! reproduces: h/√(I1 I2) for a despun bus with a rotor along a principal a3 (the paper's
//! Eq. 3), √(hᵀ J h / det J) for a bus at rest with a tilted wheel, and
//! Ω √((I3 − I1)(I3 − I2)/(I1 I2)) for a single spinner (Hughes, *Spacecraft Attitude
//! Dynamics*, Wiley 1986, ch. 4 and 6).

use super::Vehicle;
use crate::error::SpacecraftError;
use nalgebra::{Complex, Matrix3, Vector3};

impl Vehicle {
    /// The rigid vehicle's nutation frequency in inertial space (rad/s): Ω + s ν, where ν is
    /// the nutation frequency the bus sees (module documentation: the gyrostat's √c₂) and
    /// s = ±1 the sense of the nutation about +a3 (prograde about a major axis). For the
    /// paper's dual-spin satellite it is Eq. 3's ω_N = H/√(I1 I2); for a single spinner about
    /// a3, I3 Ω/I_t when I1 = I2 = I_t. A carrier spinning at rate r relative to the bus sees
    /// |Ω + s ν − Ω − r|, which tunes dampers and fuel models.
    ///
    /// A rigid vehicle without a nutation oscillation (c₂ ≤ 0: spin about the intermediate
    /// axis, or not an equilibrium) gets the estimate |H·a3|/√(I1 I2) instead, with I1, I2
    /// the principal moments of the transverse block of J: only its stability matters then,
    /// and the eigen-analysis tells it.
    ///
    /// # Errors
    /// As [`Self::mass_properties`].
    pub fn inertial_nutation_frequency(&self) -> Result<f64, SpacecraftError> {
        let omega = self.bus.spin_rate;
        let (j, h) = self.gyrostat()?;
        let big_h = j * Vector3::z() * omega + h;
        Ok(match gyrostat_nutation(&j, &big_h, omega) {
            Some(seen) => (omega + seen).abs(),
            None => {
                let t = nalgebra::Matrix2::new(j[(0, 0)], j[(0, 1)], j[(1, 0)], j[(1, 1)])
                    .symmetric_eigen()
                    .eigenvalues;
                big_h.z.abs() / (t[0] * t[1]).sqrt()
            }
        })
    }

    /// The gyrostat of the rigid vehicle (module documentation): the inertia tensor about the
    /// mass centre without the free rotors' axial inertia (kg m², bus axes) and the rotors'
    /// angular momentum (N m s, bus axes), held rotors relative to the bus, free rotors
    /// absolute.
    fn gyrostat(&self) -> Result<(Matrix3<f64>, Vector3<f64>), SpacecraftError> {
        let mut j = *self.mass_properties()?.inertia.matrix();
        let mut h = Vector3::zeros();
        for r in &self.rotors {
            let Some(u) = r.unit_axis() else { continue };
            let mut axial = r.axial_inertia;
            for f in self.fuel.iter().filter(|f| f.rotor == r.name) {
                axial += f.body()?.axial_inertia;
            }
            if r.free {
                j -= u * u.transpose() * axial;
                h += u * (axial * (self.bus.spin_rate * u.z + r.spin_rate));
            } else {
                h += u * (axial * r.spin_rate);
            }
        }
        Ok((j, h))
    }
}

/// The signed nutation frequency s ν (rad/s) the bus sees (module documentation), or `None`
/// when the linearized gyrostat has no oscillation (c₂ ≤ 0, or a singular J).
fn gyrostat_nutation(j: &Matrix3<f64>, big_h: &Vector3<f64>, omega: f64) -> Option<f64> {
    let a = j.try_inverse()? * (big_h.cross_matrix() - Vector3::z().cross_matrix() * j * omega);
    let minor = |p: usize, q: usize| a[(p, p)] * a[(q, q)] - a[(p, q)] * a[(q, p)];
    let c2 = minor(0, 1) + minor(0, 2) + minor(1, 2);
    if c2.is_nan() || c2 <= 0.0 {
        return None;
    }
    let nu = c2.sqrt();
    Some(nu * sense_about_a3(&a, nu))
}

/// The sense (±1) about +a3 in which δω circulates in the mode e^{iνt} v of `a`: with
/// v = p + i q, δω(t) = p cos νt − q sin νt turns about −(p × q). The eigenvector is a cross
/// product of two rows of A − iν𝟙 (the rows with the largest cross product, as the matrix
/// has rank 2).
fn sense_about_a3(a: &Matrix3<f64>, nu: f64) -> f64 {
    let m = a.map(|x| Complex::new(x, 0.0)) - Matrix3::identity() * Complex::new(0.0, nu);
    let row = |k: usize| Vector3::new(m[(k, 0)], m[(k, 1)], m[(k, 2)]);
    let v = [(0, 1), (0, 2), (1, 2)]
        .into_iter()
        .map(|(p, q)| row(p).cross(&row(q)))
        .max_by(|x, y| x.norm_squared().total_cmp(&y.norm_squared()))
        .unwrap_or_else(Vector3::zeros);
    let (p, q) = (v.map(|c| c.re), v.map(|c| c.im));
    if -(p.cross(&q)).z < 0.0 { -1.0 } else { 1.0 }
}
