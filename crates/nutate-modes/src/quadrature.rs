//! Composite Gauss–Legendre quadrature on [0, 1] for the modal integrals.

use std::sync::OnceLock;

/// Points per panel.
const ORDER: usize = 12;

/// Nodes and weights of the ORDER-point Gauss–Legendre rule on [−1, 1] (Newton on P_n).
fn rule() -> &'static [(f64, f64); ORDER] {
    static RULE: OnceLock<[(f64, f64); ORDER]> = OnceLock::new();
    RULE.get_or_init(|| {
        let n = ORDER;
        let mut out = [(0.0, 0.0); ORDER];
        for (i, slot) in out.iter_mut().enumerate() {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            *slot = (x, 2.0 / ((1.0 - x * x) * dp * dp));
        }
        out
    })
}

/// ∫₀¹ f(ξ) dξ by `panels` equal panels of the 12-point rule (exact for polynomials of
/// degree 23 per panel; the callers choose ≥ 2 panels per half-wavelength).
pub(crate) fn integrate<const K: usize>(
    panels: usize,
    mut f: impl FnMut(f64) -> [f64; K],
) -> [f64; K] {
    let mut acc = [0.0; K];
    let h = 1.0 / panels as f64;
    for p in 0..panels {
        let mid = (p as f64 + 0.5) * h;
        for &(x, w) in rule() {
            let v = f(mid + 0.5 * h * x);
            for k in 0..K {
                acc[k] += 0.5 * h * w * v[k];
            }
        }
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_polynomials_and_oscillations() {
        let [a, b] = integrate(1, |x| [x.powi(23), 1.0]);
        assert!((a - 1.0 / 24.0).abs() < 1e-15);
        assert!((b - 1.0).abs() < 1e-15);
        // ∫ sin²(20πξ) = 1/2 with 2 panels per half-wavelength... 40 panels.
        let [s] = integrate(40, |x| [(20.0 * std::f64::consts::PI * x).sin().powi(2)]);
        assert!((s - 0.5).abs() < 1e-14, "{s}");
    }
}
