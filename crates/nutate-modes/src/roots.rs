//! Root finding that cannot miss a root: Wittrick–Williams bisection isolates each natural
//! frequency, Brent's method refines it on the pole-free characteristic function.

use crate::class::ClassModel;
use crate::dynamic::{characteristic, mode_count};
use crate::error::ModesError;

/// Relative tolerance of every computed natural frequency.
pub const FREQUENCY_RTOL: f64 = 1e-12;

/// Brent's method (Brent 1973, `zero`) for a root of `f` in `[a, b]` where `f(a)`, `f(b)`
/// differ in sign; `tol` is the absolute x tolerance. `None` without a sign change.
pub fn brent<F: FnMut(f64) -> f64>(
    mut f: F,
    a: f64,
    b: f64,
    tol: f64,
    max_iter: usize,
) -> Option<f64> {
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (f(a), f(b));
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if !(fa.is_finite() && fb.is_finite()) || fa.signum() == fb.signum() {
        return None;
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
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
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return Some(b);
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a.to_bits() == c.to_bits() {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            let min1 = 3.0 * xm * q - (tol1 * q).abs();
            let min2 = (e * q).abs();
            if 2.0 * p < min1.min(min2) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b);
        if !fb.is_finite() {
            return None;
        }
    }
    None
}

/// The first `n` natural frequencies (rad/s, ascending, repeated ones repeated) of a class
/// model whose tension is below its critical value (the caller checks).
///
/// # Errors
/// [`ModesError::NoConvergence`] if no frequency bound containing n modes is found.
pub fn first_frequencies(m: &ClassModel, n: usize) -> Result<Vec<f64>, ModesError> {
    let count = |w: f64| mode_count(m, w).total();
    // Upper bound: start at the n-th string frequency, double until n modes are below.
    let mut hi = (n as f64 + 1.0) * std::f64::consts::PI * m.string_wave_speed() / m.length;
    let mut j_hi = count(hi);
    let mut guard = 0;
    while j_hi < n {
        hi *= 2.0;
        j_hi = count(hi);
        guard += 1;
        if guard > 200 || !hi.is_finite() {
            return Err(ModesError::NoConvergence {
                procedure: "mode-count upper bound".into(),
                detail: format!("J({hi}) = {j_hi} < {n}"),
            });
        }
    }
    let mut out = Vec::with_capacity(n);
    isolate(m, &count, 0.0, 0, hi, j_hi, n, &mut out)?;
    out.truncate(n);
    Ok(out)
}

/// Recursive Wittrick–Williams bisection of [lo, hi] (counts j_lo, j_hi), pushing roots with
/// index < n in ascending order.
fn isolate(
    m: &ClassModel,
    count: &dyn Fn(f64) -> usize,
    lo: f64,
    j_lo: usize,
    hi: f64,
    j_hi: usize,
    n: usize,
    out: &mut Vec<f64>,
) -> Result<(), ModesError> {
    if j_hi == j_lo || j_lo >= n {
        return Ok(());
    }
    let width = hi - lo;
    if width <= FREQUENCY_RTOL * 0.1 * hi {
        // A multiple root: the count jumps by more than one inside a tolerance-sized interval.
        let w = 0.5 * (lo + hi);
        out.extend(std::iter::repeat_n(w, j_hi - j_lo));
        return Ok(());
    }
    if lo == 0.0 {
        if hi < 1e-200 {
            return Err(ModesError::NoConvergence {
                procedure: "Wittrick-Williams bisection".into(),
                detail: format!(
                    "{} modes counted below {hi} rad/s (tension above critical?)",
                    j_hi - j_lo
                ),
            });
        }
        // χ(0) = 0 identically (the blanket column vanishes), so never bracket from 0: step
        // the lower end up by a factor 1000 while it stays below the first root.
        let probe = 1e-3 * hi;
        let j_probe = count(probe);
        isolate(m, count, 0.0, j_lo, probe, j_probe, n, out)?;
        return isolate(m, count, probe, j_probe, hi, j_hi, n, out);
    }
    if j_hi - j_lo == 1 {
        // lo < root, so this is below 1e-13 of the root itself.
        let tol = 0.1 * FREQUENCY_RTOL * lo;
        if let Some(w) = brent(|w| characteristic(m, w), lo, hi, tol, 200) {
            out.push(w);
            return Ok(());
        }
    }
    let mid = 0.5 * (lo + hi);
    let j_mid = count(mid);
    isolate(m, count, lo, j_lo, mid, j_mid, n, out)?;
    isolate(m, count, mid, j_mid, hi, j_hi, n, out)
}
