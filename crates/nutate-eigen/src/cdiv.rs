//! Complex division without the over/underflow of the textbook formula (Smith 1962, "Algorithm
//! 116: Complex division", Comm. ACM 5(8)): num-complex divides by |d|², which is 0 or ∞ for
//! |d| below 1e-154 or above 1e154, exactly where the eigenvector code divides by tiny
//! perturbed pivots.

use crate::C64;

/// x / d by Smith's algorithm: no overflow or underflow from forming |d|² (finite for any
/// finite x and non-zero finite d whose quotient is representable).
///
/// ```
/// use nutate_eigen::{C64, cdiv};
/// let tiny = C64::new(1e-200, 1e-200);
/// // num-complex's `/` forms |d|² = 2e-400, which underflows to 0.
/// let q = cdiv(C64::new(1.0, 0.0), tiny);
/// assert!((q.re - 5e199).abs() <= 1e185 && (q.im + 5e199).abs() <= 1e185);
/// ```
#[inline]
#[must_use]
pub fn cdiv(x: C64, d: C64) -> C64 {
    if d.re.abs() >= d.im.abs() {
        let r = d.im / d.re;
        let den = d.re + d.im * r;
        C64::new((x.re + x.im * r) / den, (x.im - x.re * r) / den)
    } else {
        let r = d.re / d.im;
        let den = d.re * r + d.im;
        C64::new((x.re * r + x.im) / den, (x.im * r - x.re) / den)
    }
}
