//! Golden-section search for the minimum of a unimodal function on a bracket.

use crate::{Options, RootError};

/// The conjugate golden ratio (√5 − 1)/2: the bracket shrinks by this factor per evaluation.
const INV_PHI: f64 = 0.618_033_988_749_894_8;

/// A minimum located by [`golden_section`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Minimum {
    /// The better of the two interior points of the last bracket (units of x).
    pub x: f64,
    /// f(x) (units of f).
    pub fx: f64,
    /// Lower end of the final bracket (units of x).
    pub lo: f64,
    /// Upper end of the final bracket (units of x).
    pub hi: f64,
    /// Bracket reductions performed (one evaluation each, after the first two).
    pub iterations: usize,
}

/// Minimum of a fallible unimodal `f` on [a, b] by golden-section search: two interior points
/// at the golden sections; each step keeps the sub-bracket holding the smaller value (on a
/// tie, the upper one) and evaluates once. It stops when the bracket is no wider than
/// `xtol + rtol·max(|lo|, |hi|)`. For a maximum, minimise −f.
///
/// # Errors
/// [`RootError::InvalidInterval`] for a non-finite or empty interval;
/// [`RootError::InvalidTolerance`] for tolerances out of range ([`Options::validate`]);
/// [`RootError::NonFinite`] when f returns NaN or ±∞; [`RootError::NoConvergence`] with the
/// last bracket after `max_iter` reductions; [`RootError::Function`] with f's own error.
///
/// # Example
/// ```
/// use nutate_roots::{Options, golden_section};
/// // (x − 2)² + 1 on [0, 5]: minimum 1 at x = 2.
/// let opts = Options::default().with_xtol(1e-9);
/// let m = golden_section(|x: f64| Ok::<_, ()>((x - 2.0).powi(2) + 1.0), 0.0, 5.0, opts).unwrap();
/// assert!(m.hi - m.lo <= 1e-9 + opts.rtol * m.hi.abs());
/// // At a flat minimum f is resolved only to ~ε, so x only to ~√ε (not to the bracket width).
/// assert!((m.x - 2.0).abs() < 1e-7 && (m.fx - 1.0).abs() < 1e-14);
/// ```
pub fn golden_section<F, E>(
    mut f: F,
    a: f64,
    b: f64,
    options: Options,
) -> Result<Minimum, RootError<E>>
where
    F: FnMut(f64) -> Result<f64, E>,
{
    options.validate()?;
    if !(a.is_finite() && b.is_finite() && a < b) {
        return Err(RootError::InvalidInterval { a, b });
    }
    let mut eval = |x: f64| match f(x) {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(value) => Err(RootError::NonFinite { x, value }),
        Err(source) => Err(RootError::Function { x, source }),
    };
    let (mut lo, mut hi) = (a, b);
    let mut c = hi - INV_PHI * (hi - lo);
    let mut d = lo + INV_PHI * (hi - lo);
    let (mut fc, mut fd) = (eval(c)?, eval(d)?);
    let mut iterations = 0;
    while hi - lo > options.xtol + options.rtol * lo.abs().max(hi.abs()) {
        if iterations == options.max_iter {
            return Err(RootError::NoConvergence { iterations, lo, hi });
        }
        if fc < fd {
            hi = d;
            d = c;
            fd = fc;
            c = hi - INV_PHI * (hi - lo);
            fc = eval(c)?;
        } else {
            lo = c;
            c = d;
            fc = fd;
            d = lo + INV_PHI * (hi - lo);
            fd = eval(d)?;
        }
        iterations += 1;
    }
    let (x, fx) = if fc < fd { (c, fc) } else { (d, fd) };
    Ok(Minimum {
        x,
        fx,
        lo,
        hi,
        iterations,
    })
}
