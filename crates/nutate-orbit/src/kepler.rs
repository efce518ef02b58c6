//! Kepler's equation and the anomaly conversions of the ellipse.
//!
//! The paper works through the eccentric anomaly E with M = n (t − T) and E − e sin E = M.
//! [`eccentric_from_mean`] solves that equation for every 0 ≤ e < 1, including e → 1 at
//! small M where plain Newton iteration from E₀ = M stalls: the iteration is Newton's method
//! safeguarded by bisection on a bracket (the residual is monotone in E), and the residual is
//! evaluated as (1 − e) sin E + (E − sin E) with a series for E − sin E, which keeps its
//! relative accuracy when e → 1 and E → 0 (the naive form cancels catastrophically there).

use crate::OrbitError;
use std::f64::consts::{PI, TAU};

/// Wraps an angle to (−π, π], rad.
#[must_use]
pub fn wrap_pi(x: f64) -> f64 {
    let y = x.rem_euclid(TAU);
    if y > PI { y - TAU } else { y }
}

/// E − sin E without cancellation for small |E| (series to E¹³ below |E| < 0.5).
fn e_minus_sin(e: f64) -> f64 {
    if e.abs() >= 0.5 {
        return e - e.sin();
    }
    // Σ_{k≥1} (−1)^{k+1} E^{2k+1}/(2k+1)!: terms fall by at least 0.25/((2k+2)(2k+3)).
    let e2 = e * e;
    let mut term = e * e2 / 6.0;
    let mut sum = term;
    let mut k = 1.0_f64;
    while term.abs() > 1e-17 * sum.abs() {
        term *= -e2 / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
        sum += term;
        k += 1.0;
        if k > 20.0 {
            break;
        }
    }
    sum
}

fn check_ecc(e: f64) -> Result<(), OrbitError> {
    if !e.is_finite() {
        return Err(OrbitError::NonFinite {
            what: "eccentricity".into(),
        });
    }
    if !(0.0..1.0).contains(&e) {
        return Err(OrbitError::invalid(
            "eccentricity",
            e,
            "an ellipse needs 0 <= e < 1",
        ));
    }
    Ok(())
}

/// Solves Kepler's equation E − e sin E = M for the eccentric anomaly E (rad), 0 ≤ e < 1.
///
/// The result lies in the same 2π revolution as `mean_anomaly` (E − M is in [−e, e]).
///
/// # Errors
/// [`OrbitError::InvalidParameter`] for e outside [0, 1), [`OrbitError::NonFinite`] for NaN.
pub fn eccentric_from_mean(mean_anomaly: f64, e: f64) -> Result<f64, OrbitError> {
    check_ecc(e)?;
    if !mean_anomaly.is_finite() {
        return Err(OrbitError::NonFinite {
            what: "mean anomaly".into(),
        });
    }
    let m_wrapped = wrap_pi(mean_anomaly);
    let offset = mean_anomaly - m_wrapped;
    // Odd symmetry: solve for |M| in [0, π].
    let sign = if m_wrapped < 0.0 { -1.0 } else { 1.0 };
    let m = m_wrapped.abs();
    if m == 0.0 {
        return Ok(offset);
    }
    // f(E) = E − e sin E − M is increasing; f(M) ≤ 0 ≤ f(min(M + e, π)).
    let resid = |x: f64| (1.0 - e) * x.sin() + e_minus_sin(x) - m;
    let mut lo = m;
    let mut hi = (m + e).min(PI);
    // Starting guess: the cubic near e → 1, M → 0 (E − e sin E ≈ (1−e)E + E³/6), else Danby's.
    let mut x = if m < 0.25 && e > 0.9 {
        cubic_start(m, e)
    } else {
        m + 0.85 * e
    }
    .clamp(lo, hi);
    for _ in 0..100 {
        let r = resid(x);
        if r == 0.0 {
            break;
        }
        if r < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let d = 1.0 - e * x.cos();
        let mut next = x - r / d;
        if !(next > lo && next < hi && next.is_finite()) {
            next = 0.5 * (lo + hi);
        }
        if (next - x).abs() <= 4.0 * f64::EPSILON * x.abs().max(1e-300) {
            x = next;
            break;
        }
        x = next;
    }
    Ok(offset + sign * x)
}

/// Real root of (1 − e) E + E³/6 = M (Cardano), the small-E limit of Kepler's equation.
fn cubic_start(m: f64, e: f64) -> f64 {
    let p = 2.0 * (1.0 - e);
    let q = 3.0 * m;
    let w = (q * q + p * p * p).sqrt();
    (q + w).cbrt() - p / (q + w).cbrt()
}

/// Mean anomaly from eccentric anomaly, M = E − e sin E (rad).
#[must_use]
pub fn mean_from_eccentric(ecc_anomaly: f64, e: f64) -> f64 {
    ecc_anomaly - e * ecc_anomaly.sin()
}

/// True anomaly ν from eccentric anomaly E (rad), same revolution.
#[must_use]
pub fn true_from_eccentric(ecc_anomaly: f64, e: f64) -> f64 {
    let half = 0.5 * ecc_anomaly;
    let nu_wrapped = 2.0 * ((1.0 + e).sqrt() * half.sin()).atan2((1.0 - e).sqrt() * half.cos());
    ecc_anomaly + wrap_pi(nu_wrapped - ecc_anomaly)
}

/// Eccentric anomaly E from true anomaly ν (rad), same revolution.
#[must_use]
pub fn eccentric_from_true(true_anomaly: f64, e: f64) -> f64 {
    let half = 0.5 * true_anomaly;
    let e_wrapped = 2.0 * ((1.0 - e).sqrt() * half.sin()).atan2((1.0 + e).sqrt() * half.cos());
    true_anomaly + wrap_pi(e_wrapped - true_anomaly)
}

/// True anomaly from mean anomaly (rad).
///
/// # Errors
/// As [`eccentric_from_mean`].
pub fn true_from_mean(mean_anomaly: f64, e: f64) -> Result<f64, OrbitError> {
    Ok(true_from_eccentric(
        eccentric_from_mean(mean_anomaly, e)?,
        e,
    ))
}

/// Mean anomaly from true anomaly (rad).
#[must_use]
pub fn mean_from_true(true_anomaly: f64, e: f64) -> f64 {
    mean_from_eccentric(eccentric_from_true(true_anomaly, e), e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn circular_orbit_anomalies_coincide() {
        for m in [-3.0, -0.5, 0.0, 1.0, 3.1] {
            let e = eccentric_from_mean(m, 0.0).unwrap();
            assert!((e - m).abs() < 1e-15);
            assert!((true_from_eccentric(e, 0.0) - m).abs() < 1e-15);
        }
    }

    #[test]
    fn rejects_hyperbolic_and_nan() {
        assert!(matches!(
            eccentric_from_mean(1.0, 1.0),
            Err(OrbitError::InvalidParameter { .. })
        ));
        assert!(matches!(
            eccentric_from_mean(1.0, f64::NAN),
            Err(OrbitError::NonFinite { .. })
        ));
        assert!(eccentric_from_mean(f64::INFINITY, 0.1).is_err());
    }

    #[test]
    fn near_parabolic_small_mean_anomaly() {
        // e = 1 − 1e-12, M = 1e-9: E ≈ (6M)^(1/3) ≈ 1.8e-3; the residual must be relative-exact.
        let e = 1.0 - 1e-12;
        let m = 1e-9;
        let ea = eccentric_from_mean(m, e).unwrap();
        let back = (1.0 - e) * ea.sin() + e_minus_sin(ea);
        assert!(
            ((back - m) / m).abs() < 1e-12,
            "relative residual {}",
            (back - m) / m
        );
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]
        #[test]
        fn kepler_residual_vanishes(m in -20.0f64..20.0, e in 0.0f64..0.999_999_999) {
            let ea = eccentric_from_mean(m, e).unwrap();
            // Residual in the cancellation-free form, relative to |M| + ε: a few ulps of E.
            let r = mean_from_eccentric(ea, e) - m;
            prop_assert!(r.abs() < 1e-13 * (1.0 + m.abs()), "residual {r}");
            prop_assert!((ea - m).abs() <= e + 1e-12);
        }

        #[test]
        fn true_mean_round_trip(nu in -10.0f64..10.0, e in 0.0f64..0.99) {
            let m = mean_from_true(nu, e);
            let back = true_from_mean(m, e).unwrap();
            prop_assert!((back - nu).abs() < 1e-9, "{nu} -> {m} -> {back}");
        }
    }
}
