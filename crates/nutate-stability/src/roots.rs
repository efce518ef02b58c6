//! Scalar root finding (Brent 1973, the `zbrent` form) with typed errors.

use crate::error::StabilityError;

/// A root of `f` in `[a, b]` to absolute tolerance `xtol` (plus 4 ε|x|), given a sign change.
///
/// # Errors
/// [`StabilityError::NoBracket`] if f(a) and f(b) have the same sign;
/// [`StabilityError::NoConvergence`] after `max_iter` iterations; any error of `f`.
pub fn brent<F>(
    mut f: F,
    a: f64,
    b: f64,
    xtol: f64,
    max_iter: usize,
    what: &str,
) -> Result<f64, StabilityError>
where
    F: FnMut(f64) -> Result<f64, StabilityError>,
{
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (f(a)?, f(b)?);
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() || fa.is_nan() || fb.is_nan() {
        return Err(StabilityError::NoBracket {
            what: what.to_string(),
            lo: a,
            hi: b,
        });
    }
    let (mut c, mut fc) = (b, fb);
    let (mut d, mut e) = (b - a, b - a);
    for _ in 0..max_iter {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * xtol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            // Inverse quadratic interpolation (secant when a == c).
            let s = fb / fa;
            let (mut p, mut q);
            // a and c coincide exactly after a bisection step: the secant case.
            #[allow(clippy::float_cmp)]
            let secant = a == c;
            if secant {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b)?;
    }
    Err(StabilityError::NoConvergence {
        what: what.to_string(),
        iterations: max_iter,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_clamped_free_beam_root() {
        // 1 + cos x cosh x = 0 has its first root at 1.8751040687119611664 (Blevins).
        let r = brent(
            |x| Ok(1.0 + x.cos() * x.cosh()),
            1.0,
            3.0,
            1e-15,
            100,
            "beam",
        )
        .unwrap();
        assert!((r - 1.875_104_068_711_961).abs() < 1e-14);
    }

    #[test]
    fn refuses_a_non_bracket() {
        let e = brent(|x| Ok(x * x + 1.0), -1.0, 1.0, 1e-12, 50, "q").unwrap_err();
        assert!(matches!(e, StabilityError::NoBracket { .. }));
    }
}
