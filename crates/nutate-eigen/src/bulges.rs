//! The small-bulge multishift QR sweep (Braman, Byers & Mathias, "The multishift QR
//! algorithm. Part I: Maintaining well-focused shifts and level 3 performance", *SIAM J.
//! Matrix Anal. Appl.* 23(4), 2002, 929–947; the contract of LAPACK `dlaqr5`).
//!
//! Instead of one double-shift bulge per sweep, ns/2 bulges of order 3, each carrying one
//! pair of shifts, are chased down the active block together, three rows apart (a tightly
//! packed chain). Moving every bulge one column down in each step, lowest first, applies
//! exactly the transformations of ns/2 successive double-shift sweeps — the reflectors of
//! two bulges act on disjoint rows and columns and read no entry the other one writes in
//! the same step — so convergence is that of the double-shift iteration with the same shifts.
//!
//! What changes is the memory traffic. The steps are grouped into chunks; during a chunk
//! the reflectors touch only a window W of rows/columns, and they are applied at once only
//! near the diagonal (W's own rows and columns). Their product U (orthogonal, order |W|) is
//! accumulated and applied to the far parts — the rows of W right of it, the columns of W
//! above it, and Z — at the end of the chunk as matrix–matrix products, instead of three
//! strided row updates per reflector across the whole matrix.

use crate::dense::{mul_left_transposed, mul_right};
use crate::householder::small_reflector;

#[inline(always)]
const fn at(n: usize, i: usize, j: usize) -> usize {
    i + j * n
}

/// A pair of shifts σ₁ = sr1 + i si1, σ₂ = sr2 + i si2 (a complex conjugate pair or two
/// reals).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ShiftPair {
    pub sr1: f64,
    pub si1: f64,
    pub sr2: f64,
    pub si2: f64,
}

/// A multiple of (H − σ₁)(H − σ₂)e₁ for the 3×3 block of `h` at rows/columns k..k+2 (LAPACK
/// `dlaqr1`'s formula, scaled against overflow): the first reflector of a bulge.
pub(crate) fn first_column(h: &[f64], n: usize, k: usize, s: ShiftPair) -> [f64; 3] {
    let (h11, h21, h31) = (h[at(n, k, k)], h[at(n, k + 1, k)], h[at(n, k + 2, k)]);
    let (h12, h22, h32) = (
        h[at(n, k, k + 1)],
        h[at(n, k + 1, k + 1)],
        h[at(n, k + 2, k + 1)],
    );
    let (h13, h23, h33) = (
        h[at(n, k, k + 2)],
        h[at(n, k + 1, k + 2)],
        h[at(n, k + 2, k + 2)],
    );
    let sc = (h11 - s.sr2).abs() + s.si2.abs() + h21.abs() + h31.abs();
    if sc == 0.0 {
        return [0.0; 3];
    }
    let h21s = h21 / sc;
    let h31s = h31 / sc;
    [
        (h11 - s.sr1) * ((h11 - s.sr2) / sc) - s.si1 * (s.si2 / sc) + h12 * h21s + h13 * h31s,
        h21s * (h11 + h22 - s.sr1 - s.sr2) + h23 * h31s,
        h31s * (h11 + h33 - s.sr1 - s.sr2) + h21s * h32,
    ]
}

/// Buffers of the sweep, reused between calls.
#[derive(Debug, Clone, Default)]
pub(crate) struct SweepScratch {
    u: Vec<f64>,
    tmp: Vec<f64>,
}

/// Rows r..r+m (m = 2 or 3) ← (𝟙 − τ v vᵀ) rows, columns c0..=c1; v[0] = 1.
#[inline]
fn left(h: &mut [f64], n: usize, r: usize, m: usize, v: &[f64; 3], tau: f64, c0: usize, c1: usize) {
    if m == 3 {
        let (t1, t2, t3) = (tau, tau * v[1], tau * v[2]);
        for col in h[c0 * n..(c1 + 1) * n].chunks_exact_mut(n) {
            let c = &mut col[r..r + 3];
            let sum = c[0] + v[1] * c[1] + v[2] * c[2];
            c[0] -= sum * t1;
            c[1] -= sum * t2;
            c[2] -= sum * t3;
        }
    } else {
        let (t1, t2) = (tau, tau * v[1]);
        for col in h[c0 * n..(c1 + 1) * n].chunks_exact_mut(n) {
            let c = &mut col[r..r + 2];
            let sum = c[0] + v[1] * c[1];
            c[0] -= sum * t1;
            c[1] -= sum * t2;
        }
    }
}

/// Columns c..c+m ← columns (𝟙 − τ v vᵀ), rows r0..=r1, of a matrix with leading
/// dimension ld.
#[inline]
fn right(
    a: &mut [f64],
    ld: usize,
    c: usize,
    m: usize,
    v: &[f64; 3],
    tau: f64,
    r0: usize,
    r1: usize,
) {
    if m == 3 {
        let (t1, t2, t3) = (tau, tau * v[1], tau * v[2]);
        let (c0, rest) = a[c * ld..(c + 3) * ld].split_at_mut(ld);
        let (c1, c2) = rest.split_at_mut(ld);
        for ((x, y), z) in c0[r0..=r1]
            .iter_mut()
            .zip(&mut c1[r0..=r1])
            .zip(&mut c2[r0..=r1])
        {
            let sum = *x + v[1] * *y + v[2] * *z;
            *x -= sum * t1;
            *y -= sum * t2;
            *z -= sum * t3;
        }
    } else {
        let (t1, t2) = (tau, tau * v[1]);
        let (c0, c1) = a[c * ld..(c + 2) * ld].split_at_mut(ld);
        for (x, y) in c0[r0..=r1].iter_mut().zip(&mut c1[r0..=r1]) {
            let sum = *x + v[1] * *y;
            *x -= sum * t1;
            *y -= sum * t2;
        }
    }
}

/// One multishift sweep over the active block ktop..=kbot of `h` (order n, Hessenberg
/// there, kbot ≥ ktop + 2) with the shift pairs `pairs` (the last pair is applied first).
/// `wantt`: update the whole of H (Schur form wanted); `z`: Z ← Z Q.
pub(crate) fn multishift_sweep(
    h: &mut [f64],
    n: usize,
    ktop: usize,
    kbot: usize,
    pairs: &[ShiftPair],
    wantt: bool,
    mut z: Option<&mut [f64]>,
    s: &mut SweepScratch,
) {
    let nb = pairs.len();
    if nb == 0 || kbot < ktop + 2 {
        return;
    }
    let ulp = f64::EPSILON;
    let (jtop, jbot) = if wantt { (0, n - 1) } else { (ktop, kbot) };
    // Bulge b (0 = introduced first) has its reflector on rows r = ktop + step − 3b ...
    let last_step = (kbot - 1 - ktop) + 3 * (nb - 1);
    let accumulate = nb >= 2;
    let chunk = if accumulate {
        3 * nb - 2
    } else {
        last_step + 1
    };
    let mut s0 = 0;
    while s0 <= last_step {
        let s1 = (s0 + chunk - 1).min(last_step);
        // The rows/columns the chunk's reflectors touch.
        let (r0, r1) = if accumulate {
            (
                ktop + s0.saturating_sub(3 * (nb - 1)),
                (ktop + s1 + 2).min(kbot),
            )
        } else {
            (jtop, jbot)
        };
        let w = r1 - r0 + 1;
        if accumulate {
            if s.u.len() < w * w {
                s.u.resize(w * w, 0.0);
            }
            let u = &mut s.u[..w * w];
            u.fill(0.0);
            for i in 0..w {
                u[at(w, i, i)] = 1.0;
            }
        }
        for step in s0..=s1 {
            // Rows of U that can be non-zero in the columns of this step's reflectors: from
            // where the bulge stood at the chunk's start, down to the lowest bulge's reach
            // (`dlaqr5`'s row limits; U is otherwise the identity there).
            let u_hi = (ktop + step + 2 - r0).min(w - 1);
            for b in 0..nb {
                if step < 3 * b {
                    break;
                }
                let r = ktop + step - 3 * b;
                if r >= kbot {
                    continue;
                }
                let shifts = pairs[nb - 1 - b];
                let m = if r + 2 <= kbot { 3 } else { 2 };
                let mut v = [0.0_f64; 3];
                let mut tau;
                if r == ktop {
                    v = first_column(h, n, ktop, shifts);
                    tau = small_reflector(&mut v[..m]);
                } else {
                    for i in 0..m {
                        v[i] = h[at(n, r + i, r - 1)];
                    }
                    tau = small_reflector(&mut v[..m]);
                    let beta = v[0];
                    let collapsed = m == 3
                        && h[at(n, r + 2, r - 1)] == 0.0
                        && h[at(n, r + 2, r)] == 0.0
                        && h[at(n, r + 2, r + 1)] != 0.0;
                    let mut fresh = false;
                    if collapsed {
                        // The bulge has vanished (vigilant deflation or underflow): start a
                        // new one here when that creates only negligible fill (`dlaqr5`).
                        let mut vt = first_column(h, n, r, shifts);
                        let tt = small_reflector(&mut vt);
                        let refsum = tt * (h[at(n, r, r - 1)] + vt[1] * h[at(n, r + 1, r - 1)]);
                        let fill = (h[at(n, r + 1, r - 1)] - refsum * vt[1]).abs()
                            + (refsum * vt[2]).abs();
                        let near = h[at(n, r - 1, r - 1)].abs()
                            + h[at(n, r, r)].abs()
                            + h[at(n, r + 1, r + 1)].abs();
                        if fill <= ulp * near {
                            h[at(n, r, r - 1)] -= refsum;
                            h[at(n, r + 1, r - 1)] = 0.0;
                            h[at(n, r + 2, r - 1)] = 0.0;
                            v = vt;
                            tau = tt;
                            fresh = true;
                        }
                    }
                    if !fresh {
                        h[at(n, r, r - 1)] = beta;
                        h[at(n, r + 1, r - 1)] = 0.0;
                        if m == 3 {
                            h[at(n, r + 2, r - 1)] = 0.0;
                        }
                    }
                }
                if tau == 0.0 {
                    continue;
                }
                v[0] = 1.0;
                left(h, n, r, m, &v, tau, r, r1);
                right(h, n, r, m, &v, tau, r0, (r + 3).min(kbot));
                if accumulate {
                    let c = r - r0;
                    let lo = (c + s0).saturating_sub(step);
                    right(&mut s.u, w, c, m, &v, tau, lo, u_hi);
                } else if let Some(z) = z.as_deref_mut() {
                    right(z, n, r, m, &v, tau, 0, n - 1);
                }
            }
        }
        if accumulate {
            let u = &s.u[..w * w];
            if r1 < jbot {
                mul_left_transposed(h, n, r0, r1 + 1, w, jbot - r1, u, w, &mut s.tmp);
            }
            if r0 > jtop {
                mul_right(h, n, jtop, r0, r0 - jtop, w, u, w, &mut s.tmp);
            }
            if let Some(z) = z.as_deref_mut() {
                mul_right(z, n, 0, r0, n, w, u, w, &mut s.tmp);
            }
        }
        s0 = s1 + 1;
    }
}
