//! The exact characteristic function of a class and the Wittrick–Williams mode count.
//!
//! Unknowns of the class problem at a trial frequency ω: the four coefficients c of the
//! reduced boom v(ξ) = Σ c_j φ_j(ξ) and the blanket amplitude A of u(ξ) = A sin κLξ (which
//! already satisfies u(0) = 0). The five homogeneous conditions (dimensionless rows) are
//!
//! 1. v(0) = 0, 2. v′(0) = 0 (clamped root),
//! 3. v(1) − A sin κL = 0 (boom tip and blanket tip share the translation V),
//! 4. −2(v‴ + n v′)(1) − m̂ v(1) + τ κL cos κL · A = 0 (tip force balance; m̂ = Mω²L³/EI),
//! 5. tip rotation: v″(1) = 0 (free), 2v″(1) − ĵ v′(1) = 0 (inertia), or v′(1) = 0 (clamped).
//!
//! Writing the blanket as A sin κLξ instead of V sin κLξ / sin κL is what removes the poles
//! at the fixed–fixed string frequencies: every entry is bounded and the determinant
//! [`characteristic`] is an entire function of ω whose zeros are exactly the natural
//! frequencies. The tip dynamic stiffness (`tip_stiffness`, which does have poles) is used
//! only for its sign count in the Wittrick–Williams count [`mode_count`].

use crate::class::{BOOMS, ClassModel, TipRotation};
use crate::field::BoomBasis;
use nalgebra::{Matrix5, Vector4};

/// Dimensionless quantities of a class at one frequency.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Point {
    pub basis: BoomBasis,
    pub n: f64,
    pub tau: f64,
    pub kl: f64,
    pub m_tip: f64,
    pub j_tip: f64,
}

impl Point {
    pub(crate) fn new(m: &ClassModel, omega: f64) -> Self {
        let n = m.n_hat();
        Point {
            basis: BoomBasis::new(n, m.omega_hat(omega)),
            n,
            tau: m.tau_hat(),
            kl: m.kappa_l(omega),
            m_tip: m.tip_mass_hat(omega),
            j_tip: m.tip_inertia_hat(omega),
        }
    }
}

/// The 5×5 characteristic matrix (rows as in the module docs, columns c₁..c₄, A).
pub(crate) fn characteristic_matrix(m: &ClassModel, p: &Point) -> Matrix5<f64> {
    let root = p.basis.derivatives(0.0);
    let tip = p.basis.derivatives(1.0);
    let (v0, d0) = (root[0], root[1]);
    let [v1, d1, s1, t1] = tip;
    let (sk, ck) = p.kl.sin_cos();
    let mut c = Matrix5::zeros();
    for j in 0..4 {
        c[(0, j)] = v0[j];
        c[(1, j)] = d0[j];
        c[(2, j)] = v1[j];
        c[(3, j)] = -BOOMS * (t1[j] + p.n * d1[j]) - p.m_tip * v1[j];
        c[(4, j)] = match m.tip_rotation {
            TipRotation::Free => s1[j],
            TipRotation::Inertia(_) => BOOMS * s1[j] - p.j_tip * d1[j],
            TipRotation::Clamped => d1[j],
        };
    }
    c[(2, 4)] = -sk;
    c[(3, 4)] = p.tau * p.kl * ck;
    c
}

/// The scaled, pole-free characteristic function χ(ω) of a class: zero exactly at the
/// natural frequencies (ω in rad/s). Continuous in ω and bounded by a polynomial in ω (no
/// hyperbolic growth), so it can be bracketed and refined anywhere.
#[must_use]
pub fn characteristic(m: &ClassModel, omega: f64) -> f64 {
    let p = Point::new(m, omega);
    let c = characteristic_matrix(m, &p);
    crate::small::det::<5>(std::array::from_fn(|i| std::array::from_fn(|j| c[(i, j)])))
        * p.basis.det_scale()
}

/// Tip dynamic stiffness of the reduced problem, dimensionless (congruent to the physical
/// one, so the sign count is the same): `(K_VV, K_Vθ, K_θθ)`, with `K_Vθ = K_θθ = 0` and
/// `rotational = false` when the tip slope is clamped. `None` at a boom pole (ω is then a
/// clamped–clamped boom frequency).
pub(crate) fn tip_stiffness(m: &ClassModel, p: &Point) -> Option<([f64; 3], bool)> {
    let root = p.basis.derivatives(0.0);
    let [v1, d1, s1, t1] = p.basis.derivatives(1.0);
    let x = crate::small::solve(
        [root[0], root[1], v1, d1],
        [[0.0, 0.0], [0.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
    )?;
    let cv = Vector4::new(x[0][0], x[1][0], x[2][0], x[3][0]);
    let ct = Vector4::new(x[0][1], x[1][1], x[2][1], x[3][1]);
    let force = |c: &Vector4<f64>| (0..4).map(|j| -(t1[j] + p.n * d1[j]) * c[j]).sum::<f64>();
    let moment = |c: &Vector4<f64>| (0..4).map(|j| s1[j] * c[j]).sum::<f64>();
    let kvv = BOOMS * force(&cv) + p.tau * string_cot(p.kl) - p.m_tip;
    // Symmetrise: the two off-diagonal evaluations agree to rounding.
    let kvt = BOOMS * 0.5 * (force(&ct) + moment(&cv));
    let ktt = BOOMS * moment(&ct) - p.j_tip;
    let out = match m.tip_rotation {
        TipRotation::Clamped => ([kvv, 0.0, 0.0], false),
        _ => ([kvv, kvt, ktt], true),
    };
    (out.0.iter().all(|x| x.is_finite())).then_some(out)
}

/// κL·cot κL, with its limit 1 at κL → 0.
fn string_cot(kl: f64) -> f64 {
    if kl.abs() < 1e-8 { 1.0 } else { kl / kl.tan() }
}

/// Number of negative eigenvalues of the tip dynamic stiffness (the Wittrick–Williams s{K}).
fn sign_count(k: [f64; 3], rotational: bool) -> usize {
    let [a, b, d] = k;
    if !rotational {
        return usize::from(a < 0.0);
    }
    let mean = 0.5 * (a + d);
    let rad = (0.5 * (a - d)).hypot(b);
    usize::from(mean - rad < 0.0) + usize::from(mean + rad < 0.0)
}

/// Number of fixed–fixed string frequencies strictly below ω: ⌊κL/π⌋.
fn string_count(kl: f64) -> usize {
    (kl / std::f64::consts::PI).floor() as usize
}

/// Number of clamped–clamped frequencies of the reduced boom strictly below ω (the
/// beam-column member count of Wittrick–Williams): J_b = i − ½[1 − (−1)^i sgn D], with
/// i = ⌊a/π⌋ and D = 1 − cos a cosh b − (n/2ab) sin a sinh b, evaluated as D/cosh b.
/// Valid for n below the clamped–clamped buckling value 4π².
pub(crate) fn boom_count(p: &Point) -> usize {
    let (a, b, n) = (p.basis.a, p.basis.b, p.n);
    let tanh_over_b = if b < 1e-8 { 1.0 } else { b.tanh() / b };
    let d = 1.0 / b.cosh() - a.cos() - n / (2.0 * a) * a.sin() * tanh_over_b;
    let i = (a / std::f64::consts::PI).floor() as usize;
    // ½[1 − (−1)^i sgn D] is 1 exactly when (−1)^i and sgn D differ; i ≥ 1 whenever it is
    // 1 (D > 0 for a < π).
    let even = i.is_multiple_of(2);
    let correction = usize::from(even != (d >= 0.0));
    i.saturating_sub(correction)
}

/// Parts of the Wittrick–Williams count J(ω) = J_string + J_boom + s{K(ω)}.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModeCount {
    /// Fixed–fixed blanket frequencies below ω.
    pub string: usize,
    /// Clamped–clamped reduced-boom frequencies below ω.
    pub boom: usize,
    /// Negative eigenvalues of the tip dynamic stiffness at ω.
    pub sign: usize,
}

impl ModeCount {
    /// J(ω): the number of natural frequencies of the class strictly below ω.
    #[must_use]
    pub fn total(&self) -> usize {
        self.string + self.boom + self.sign
    }
}

/// The Wittrick–Williams count of a class at ω (rad/s): how many natural frequencies lie
/// strictly below ω. Exact (no scan, so no mode can be missed). At the measure-zero set of
/// boom poles ω is nudged by one part in 10¹³.
#[must_use]
pub fn mode_count(m: &ClassModel, omega: f64) -> ModeCount {
    let mut w = omega;
    for _ in 0..4 {
        let p = Point::new(m, w);
        if let Some((k, rot)) = tip_stiffness(m, &p) {
            return ModeCount {
                string: string_count(p.kl),
                boom: boom_count(&p),
                sign: sign_count(k, rot),
            };
        }
        w *= 1.0 + 1e-13;
    }
    // Unreachable for finite input: poles are isolated. Fall back to the member counts.
    let p = Point::new(m, w);
    ModeCount {
        string: string_count(p.kl),
        boom: boom_count(&p),
        sign: 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix4;
    use proptest::prelude::*;

    /// Scaled clamped–clamped determinant of the reduced boom (rows v(0), v′(0), v(1), v′(1)).
    fn clamped_clamped(n: f64, omega_hat: f64) -> f64 {
        let bb = BoomBasis::new(n, omega_hat);
        let rows = [
            bb.eval(0, 0.0),
            bb.eval(1, 0.0),
            bb.eval(0, 1.0),
            bb.eval(1, 1.0),
        ];
        Matrix4::from_fn(|i, j| rows[i][j]).determinant() * bb.det_scale()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// The closed-form member count J_b equals the number of sign changes of the
        /// clamped–clamped determinant found by a dense scan (4000 points up to Ω = 3000,
        /// i.e. about the 17th clamped–clamped frequency; cells far narrower than the
        /// root spacing, which grows with Ω).
        #[test]
        fn boom_count_matches_dense_scan(n in 0.0f64..(4.0 * std::f64::consts::PI.powi(2) * 0.98)) {
            let points = 4000;
            let top: f64 = 3000.0;
            let mut changes = 0;
            let mut prev = clamped_clamped(n, top / points as f64 * 1e-3);
            for i in 1..=points {
                // Quadratic spacing: uniform in a ∝ √Ω, where the roots are evenly spaced.
                let w = top * (i as f64 / points as f64).powi(2);
                let d = clamped_clamped(n, w);
                if d.signum() != prev.signum() {
                    changes += 1;
                }
                prev = d;
                if i % 100 == 0 {
                    let p = Point {
                        basis: BoomBasis::new(n, w),
                        n,
                        tau: 1.0,
                        kl: 0.0,
                        m_tip: 0.0,
                        j_tip: 0.0,
                    };
                    prop_assert_eq!(boom_count(&p), changes, "n = {}, Ω = {}", n, w);
                }
            }
        }
    }

    /// The 2×2 tip stiffness is symmetric (reciprocity), before the symmetrisation.
    #[test]
    fn tip_stiffness_is_reciprocal() {
        let m = ClassModel::new(&crate::ArrayConfig::default(), crate::ModeClass::Bending);
        for &w in &[0.1, 3.0, 40.0, 900.0] {
            let p = Point::new(&m, w);
            let bb = &p.basis;
            let rows = [
                bb.eval(0, 0.0),
                bb.eval(1, 0.0),
                bb.eval(0, 1.0),
                bb.eval(1, 1.0),
            ];
            let lu = Matrix4::from_fn(|i, j| rows[i][j]).lu();
            let cv = lu.solve(&Vector4::new(0.0, 0.0, 1.0, 0.0)).unwrap();
            let ct = lu.solve(&Vector4::new(0.0, 0.0, 0.0, 1.0)).unwrap();
            let d1 = bb.eval(1, 1.0);
            let s1 = bb.eval(2, 1.0);
            let t1 = bb.eval(3, 1.0);
            let f_theta: f64 = (0..4).map(|j| -(t1[j] + p.n * d1[j]) * ct[j]).sum();
            let m_v: f64 = (0..4).map(|j| s1[j] * cv[j]).sum();
            assert!(
                (f_theta - m_v).abs() < 1e-9 * (1.0 + m_v.abs()),
                "{f_theta} vs {m_v}"
            );
        }
    }
}
