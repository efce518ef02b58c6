//! Brent's method (R. P. Brent, *Algorithms for Minimization without Derivatives*, 1973,
//! ch. 4, procedure `zero`): inverse quadratic interpolation, secant steps and bisection,
//! always keeping a bracket [b, c] with f(b), f(c) of opposite signs.

use crate::{Options, RootError};
use std::convert::Infallible;

/// A root and how it was reached.
#[derive(Debug, Clone, Copy, PartialEq)]
#[must_use]
pub struct Root {
    /// The root: the end of the final bracket with the smaller |f| (units of x).
    pub x: f64,
    /// f(x) (units of f).
    pub fx: f64,
    /// Function evaluations after the two at the interval ends.
    pub iterations: usize,
    /// Width of the final interval known to hold the sign change, ≤ `xtol + rtol·|x|`
    /// (units of x); 0 when f(x) = 0 exactly.
    pub bracket_width: f64,
}

/// A root of `f` in `[a, b]` (either order) where f(a) and f(b) differ in sign, by Brent's
/// method; see [`try_brent`] for a function that can fail.
///
/// # Errors
/// [`RootError::NotBracketed`], [`RootError::NonFinite`], [`RootError::InvalidInterval`],
/// [`RootError::InvalidTolerance`], [`RootError::NoConvergence`], as for [`try_brent`].
///
/// # Example
/// ```
/// use nutate_roots::{Options, brent};
/// let root = brent(|x| x * x - 2.0, 0.0, 2.0, Options::default())?;
/// assert!((root.x - 2f64.sqrt()).abs() <= root.bracket_width);
/// # Ok::<(), nutate_roots::RootError>(())
/// ```
pub fn brent<F>(mut f: F, a: f64, b: f64, options: Options) -> Result<Root, RootError>
where
    F: FnMut(f64) -> f64,
{
    try_brent(|x| Ok::<f64, Infallible>(f(x)), a, b, options)
}

/// As [`brent`], for a function that may fail: its error stops the search and comes back as
/// [`RootError::Function`] (use [`RootError::solver_error`] to take it out again).
///
/// The function is evaluated at `a` and `b` first; an exact zero at either end is returned
/// at once (with `bracket_width` 0), the left end first.
///
/// # Errors
/// - [`RootError::InvalidTolerance`] if `options` fail [`Options::validate`];
/// - [`RootError::InvalidInterval`] if `a` or `b` is not finite;
/// - [`RootError::Function`] if `f` fails (nothing else is evaluated after);
/// - [`RootError::NonFinite`] if `f` returns NaN or ±∞ anywhere it is evaluated;
/// - [`RootError::NotBracketed`] if f(a), f(b) are non-zero with the same sign;
/// - [`RootError::NoConvergence`] if the bracket is still too wide after
///   `options.max_iter` evaluations.
pub fn try_brent<F, E>(mut f: F, a: f64, b: f64, options: Options) -> Result<Root, RootError<E>>
where
    F: FnMut(f64) -> Result<f64, E>,
{
    options.validate()?;
    if !(a.is_finite() && b.is_finite()) {
        return Err(RootError::InvalidInterval { a, b });
    }
    let mut eval = |x: f64| match f(x) {
        Ok(value) if value.is_finite() => Ok(value),
        Ok(value) => Err(RootError::NonFinite { x, value }),
        Err(source) => Err(RootError::Function { x, source }),
    };
    let (mut fa, mut fb) = (eval(a)?, eval(b)?);
    for (x, fx) in [(a, fa), (b, fb)] {
        if fx == 0.0 {
            return Ok(Root {
                x,
                fx,
                iterations: 0,
                bracket_width: 0.0,
            });
        }
    }
    if fa.signum() == fb.signum() {
        return Err(RootError::NotBracketed { a, b, fa, fb });
    }
    let (mut a, mut b) = (a, b);
    // b: best point so far; c: the other end of the bracket; a: the previous b.
    let (mut c, mut fc) = (a, fa);
    // d: the last step; e: the step before it (a step must halve the one before last).
    let mut d = b - a;
    let mut e = d;
    let mut iterations = 0;
    loop {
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
        let tol1 = options.half_tolerance(b);
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            let bracket_width = if fb == 0.0 { 0.0 } else { (c - b).abs() };
            return Ok(Root {
                x: b,
                fx: fb,
                iterations,
                bracket_width,
            });
        }
        if iterations == options.max_iter {
            return Err(RootError::NoConvergence {
                iterations,
                lo: b.min(c),
                hi: b.max(c),
            });
        }
        (d, e) = next_step(StepState {
            a,
            b,
            c,
            fa,
            fb,
            fc,
            d,
            e,
            xm,
            tol1,
        });
        a = b;
        fa = fb;
        // Never a step below tol1: near convergence it is what closes the bracket.
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = eval(b)?;
        iterations += 1;
    }
}

/// The three points and two last steps from which Brent chooses the next step.
struct StepState {
    a: f64,
    b: f64,
    c: f64,
    fa: f64,
    fb: f64,
    fc: f64,
    d: f64,
    e: f64,
    xm: f64,
    tol1: f64,
}

/// The next (step, previous step): interpolation if it lands well inside the bracket and
/// the steps are shrinking fast enough, bisection otherwise.
fn next_step(s: StepState) -> (f64, f64) {
    let StepState {
        a,
        b,
        c,
        fa,
        fb,
        fc,
        d,
        e,
        xm,
        tol1,
    } = s;
    if e.abs() < tol1 || fa.abs() <= fb.abs() {
        return (xm, xm);
    }
    let s = fb / fa;
    // a and c are the same point after a bisection: only two points, so a secant step.
    #[allow(clippy::float_cmp)]
    let secant = a == c;
    let (mut p, mut q) = if secant {
        (2.0 * xm * s, 1.0 - s)
    } else {
        let qq = fa / fc;
        let r = fb / fc;
        (
            s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0)),
            (qq - 1.0) * (r - 1.0) * (s - 1.0),
        )
    };
    if p > 0.0 {
        q = -q;
    }
    p = p.abs();
    // Accept the interpolation only inside 3/4 of the bracket and below half the step
    // before last; otherwise bisect.
    if 2.0 * p < (3.0 * xm * q - (tol1 * q).abs()).min((e * q).abs()) {
        (p / q, d)
    } else {
        (xm, xm)
    }
}
