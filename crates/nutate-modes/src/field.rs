//! Closed-form field solution of one beam-column, EI v'''' + N v'' − m ω² v = 0, in the
//! dimensionless coordinate ξ = x/L, with a basis that never overflows.
//!
//! The solution space is spanned by cos aξ, sin aξ and two hyperbolic functions, with
//! a² − b² = n = N L²/EI and a·b = Ω = ωL²√(m/EI). For b ≤ 1 the hyperbolic pair is
//! {cosh bξ, sinh bξ / b} (regular as b → 0); for b > 1 it is {e^{−bξ}, e^{−b(1−ξ)}}, bounded by
//! 1 on [0, 1] however large b is, so the cosh/sinh overflow of high modes never happens.
//! Determinants in the two bases differ by the positive factor e^{b}/(2b) (see
//! [`BoomBasis::det_scale`]), which keeps the scaled characteristic function continuous.

/// Switch point between the hyperbolic and exponential bases.
const B_SWITCH: f64 = 1.0;

/// The four basis functions of one boom at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoomBasis {
    /// Trigonometric wavenumber a = αL.
    pub a: f64,
    /// Hyperbolic wavenumber b = βL.
    pub b: f64,
    /// `true` for {cosh bξ, sinh bξ/b}, `false` for the exponential pair.
    hyperbolic: bool,
}

impl BoomBasis {
    /// The basis for dimensionless compression `n` (≥ 0) and frequency `omega_hat` (≥ 0).
    #[must_use]
    pub fn new(n: f64, omega_hat: f64) -> Self {
        let root = (n * n + 4.0 * omega_hat * omega_hat).sqrt();
        let a = ((n + root) / 2.0).sqrt();
        // b² = (root − n)/2 written without cancellation.
        let b = if n + root > 0.0 {
            (2.0 * omega_hat * omega_hat / (n + root)).sqrt()
        } else {
            0.0
        };
        BoomBasis {
            a,
            b,
            hyperbolic: b <= B_SWITCH,
        }
    }

    /// Factor that turns a determinant in this basis (one basis in each of four columns) into
    /// the common scaled value det_hyp · e^{−b}.
    #[must_use]
    pub fn det_scale(&self) -> f64 {
        if self.hyperbolic {
            (-self.b).exp()
        } else {
            1.0 / (2.0 * self.b)
        }
    }

    /// Derivatives 0..=3 of the four basis functions at ξ (`out[k][j]` = d^k φ_j/dξ^k),
    /// evaluating each transcendental function once.
    #[must_use]
    pub fn derivatives(&self, xi: f64) -> [[f64; 4]; 4] {
        let (a, b) = (self.a, self.b);
        let (s, c) = (a * xi).sin_cos();
        let trig = [
            [c, s],
            [-a * s, a * c],
            [-a * a * c, -a * a * s],
            [a * a * a * s, -a * a * a * c],
        ];
        let hyp = if self.hyperbolic {
            let ch = (b * xi).cosh();
            let sh = (b * xi).sinh();
            let shb = if b > 0.0 { sh / b } else { xi };
            [
                [ch, shb],
                [b * sh, ch],
                [b * b * ch, b * sh],
                [b * b * b * sh, b * b * ch],
            ]
        } else {
            let e3 = (-b * xi).exp();
            let e4 = (-b * (1.0 - xi)).exp();
            [
                [e3, e4],
                [-b * e3, b * e4],
                [b * b * e3, b * b * e4],
                [-b * b * b * e3, b * b * b * e4],
            ]
        };
        std::array::from_fn(|k| [trig[k][0], trig[k][1], hyp[k][0], hyp[k][1]])
    }

    /// The k-th ξ-derivative (k = 0..=3) of the four basis functions at ξ.
    #[must_use]
    pub fn eval(&self, k: usize, xi: f64) -> [f64; 4] {
        let (a, b) = (self.a, self.b);
        let (s, c) = (a * xi).sin_cos();
        let ak = a.powi(k as i32);
        let trig = match k % 4 {
            0 => [c, s],
            1 => [-s, c],
            2 => [-c, -s],
            _ => [s, -c],
        };
        let (h3, h4) = if self.hyperbolic {
            let ch = (b * xi).cosh();
            let sh = (b * xi).sinh();
            // sinh(bξ)/b, regular at b = 0.
            let shb = if b > 0.0 { sh / b } else { xi };
            match k {
                0 => (ch, shb),
                1 => (b * sh, ch),
                2 => (b * b * ch, b * sh),
                _ => (b * b * b * sh, b * b * ch),
            }
        } else {
            let e3 = (-b * xi).exp();
            let e4 = (-b * (1.0 - xi)).exp();
            let bk = b.powi(k as i32);
            let sign = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
            (sign * bk * e3, bk * e4)
        };
        [ak * trig[0], ak * trig[1], h3, h4]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Residual of the dimensionless field equation v'''' + n v'' − Ω² v = 0 through the
    /// relation a⁴ − n a² − Ω² = 0 and b⁴ + n b² − Ω² = 0.
    #[test]
    fn wavenumbers_solve_the_dispersion_relation() {
        for &(n, w) in &[(0.0, 1.0), (3.0, 0.01), (9.0, 50.0), (0.5, 4000.0)] {
            let bb = BoomBasis::new(n, w);
            let ra = bb.a.powi(4) - n * bb.a * bb.a - w * w;
            let rb = bb.b.powi(4) + n * bb.b * bb.b - w * w;
            let scale = w * w + n * bb.a * bb.a + 1e-300;
            assert!(ra.abs() < 1e-12 * scale, "{ra}");
            assert!(rb.abs() < 1e-12 * scale, "{rb}");
        }
    }

    /// The two bases give the same scaled determinant (so χ is continuous where the basis
    /// switches): any 4×4 matrix of boundary values, here rows v(0), v′(0), v″(1), v‴(1) at
    /// b = 0.3, 1 and 4, agrees to 1e-12 relative.
    #[test]
    fn bases_give_the_same_scaled_determinant() {
        for &(n, w) in &[(2.0, 0.5), (1.0, 1.4), (5.0, 25.0)] {
            let base = BoomBasis::new(n, w);
            let det = |hyperbolic: bool| {
                let bb = BoomBasis { hyperbolic, ..base };
                let r = [
                    bb.eval(0, 0.0),
                    bb.eval(1, 0.0),
                    bb.eval(2, 1.0),
                    bb.eval(3, 1.0),
                ];
                let m = nalgebra::Matrix4::from_fn(|i, j| r[i][j]);
                m.determinant() * bb.det_scale()
            };
            let (h, e) = (det(true), det(false));
            assert!(
                (h - e).abs() <= 1e-12 * h.abs().max(e.abs()),
                "b = {}: {h} vs {e}",
                base.b
            );
        }
    }

    /// The batched derivatives equal the one-at-a-time ones.
    #[test]
    fn batched_derivatives_agree() {
        for &(n, w) in &[(2.0, 0.3), (2.0, 30.0)] {
            let bb = BoomBasis::new(n, w);
            let all = bb.derivatives(0.7);
            for k in 0..4 {
                let one = bb.eval(k, 0.7);
                for j in 0..4 {
                    assert!((all[k][j] - one[j]).abs() <= 1e-14 * (1.0 + one[j].abs()));
                }
            }
        }
    }

    /// Derivatives agree with central differences of the lower derivative (both bases).
    #[test]
    fn derivatives_match_finite_differences() {
        for &(n, w) in &[(2.0, 0.3), (2.0, 30.0)] {
            let bb = BoomBasis::new(n, w);
            let h = 1e-6;
            for k in 0..3 {
                let lo = bb.eval(k, 0.4 - h);
                let hi = bb.eval(k, 0.4 + h);
                let d = bb.eval(k + 1, 0.4);
                for j in 0..4 {
                    let fd = (hi[j] - lo[j]) / (2.0 * h);
                    assert!((fd - d[j]).abs() < 1e-5 * (1.0 + d[j].abs()), "k={k} j={j}");
                }
            }
        }
    }
}
