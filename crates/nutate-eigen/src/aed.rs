//! Aggressive early deflation (Braman, Byers & Mathias, "The multishift QR algorithm.
//! Part II: Aggressive early deflation", *SIAM J. Matrix Anal. Appl.* 23(4), 2002, 948–973;
//! Kressner, "The effect of aggressive early deflation on the convergence of the QR
//! algorithm", *SIAM J. Matrix Anal. Appl.* 30(2), 2008; the contract of LAPACK `dlaqr3`).
//!
//! The trailing jw×jw window W of the active block, coupled to the rest only through the
//! single subdiagonal entry s = h[kwtop, kwtop−1], is brought to real Schur form
//! W = V T Vᵀ (the double-shift iteration of [`crate::qr`], with V). In the basis V the
//! coupling becomes the *spike* s·V(0, :)ᵀ, one column below T. An eigenvalue at the bottom
//! of T whose spike entry is negligible (|s v| ≤ ε|λ|, the Ahues–Tisseur scale) deflates:
//! setting it to zero perturbs H by less than its rounding. One that does not is moved to the
//! top of T by swapping diagonal blocks ([`crate::reorder`]), which brings the next one to
//! the bottom to be tested; so every eigenvalue of the window is tested, not only the ones
//! that happen to sit at the bottom. The undeflated part (T's top ns×ns block with its spike)
//! is reduced back to Hessenberg form by a reflector that folds the spike into one entry
//! and a Hessenberg reduction, and the window's orthogonal transformation is applied to the
//! rest of H (and Z) by matrix–matrix products. The undeflated eigenvalues are returned as
//! shifts for the next sweep.

use crate::dense::{mul_left_transposed, mul_right};
use crate::hessenberg::{Extent, clear_below_subdiagonal, form_q, reduce};
use crate::householder::{dot, reflector};
use crate::qr::{francis_qr, standardize};
use crate::reorder::move_up;

#[inline(always)]
const fn at(n: usize, i: usize, j: usize) -> usize {
    i + j * n
}

/// Buffers of the deflation window, reused between calls.
#[derive(Debug, Clone, Default)]
pub(crate) struct AedScratch {
    t: Vec<f64>,
    v: Vec<f64>,
    q: Vec<f64>,
    tmp: Vec<f64>,
    tau: Vec<f64>,
    work: Vec<f64>,
}

fn fit(v: &mut Vec<f64>, len: usize) {
    if v.len() < len {
        v.resize(len, 0.0);
    }
}

/// What one deflation window did: `deflated` eigenvalues at the bottom of the active block
/// are final (their values in `wr`, `wi`); the `shifts` undeflated window eigenvalues just
/// above them are in `wr`, `wi` as shifts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Deflation {
    pub deflated: usize,
    pub shifts: usize,
}

/// Aggressive early deflation on the trailing window of order min(nw, kbot − ktop + 1) of
/// the active block ktop..=kbot of `h` (order n, upper Hessenberg there, h[ktop, ktop−1] = 0).
/// `wantt`: keep the whole of H a Schur form (update the rows left of and the columns right
/// of the block too); `z`: accumulate the transformation (Z ← Z V). None when the window's
/// own QR iteration did not converge within its budget; H and Z are then unchanged.
pub(crate) fn aggressive_early_deflation(
    h: &mut [f64],
    n: usize,
    ktop: usize,
    kbot: usize,
    nw: usize,
    wantt: bool,
    z: Option<&mut [f64]>,
    wr: &mut [f64],
    wi: &mut [f64],
    s: &mut AedScratch,
    iteration_factor: usize,
) -> Option<Deflation> {
    let ulp = f64::EPSILON;
    let smlnum = f64::MIN_POSITIVE * (n as f64 / ulp);
    let jw = nw.min(kbot - ktop + 1).max(1);
    let kwtop = kbot + 1 - jw;
    let mut spike = if kwtop == ktop {
        0.0
    } else {
        h[at(n, kwtop, kwtop - 1)]
    };
    if jw == 1 {
        wr[kwtop] = h[at(n, kwtop, kwtop)];
        wi[kwtop] = 0.0;
        if spike.abs() <= smlnum.max(ulp * h[at(n, kwtop, kwtop)].abs()) {
            if kwtop > ktop {
                h[at(n, kwtop, kwtop - 1)] = 0.0;
            }
            return Some(Deflation {
                deflated: 1,
                shifts: 0,
            });
        }
        return Some(Deflation {
            deflated: 0,
            shifts: 1,
        });
    }
    fit(&mut s.t, jw * jw);
    fit(&mut s.v, jw * jw);
    fit(&mut s.q, jw * jw);
    fit(&mut s.tau, jw);
    fit(&mut s.work, 2 * jw);
    let t = &mut s.t[..jw * jw];
    let v = &mut s.v[..jw * jw];
    t.fill(0.0);
    for j in 0..jw {
        for i in 0..=(j + 1).min(jw - 1) {
            t[at(jw, i, j)] = h[at(n, kwtop + i, kwtop + j)];
        }
    }
    v.fill(0.0);
    for i in 0..jw {
        v[at(jw, i, i)] = 1.0;
    }
    francis_qr(
        t,
        jw,
        0,
        jw - 1,
        &mut wr[kwtop..=kbot],
        &mut wi[kwtop..=kbot],
        Some(v),
        iteration_factor,
    )
    .ok()?;
    clear_below_subdiagonal(t, jw);

    // Deflation detection: test the bottom block; deflate it, or move it to the top (ilst).
    let mut ns = jw;
    let mut ilst = 0;
    while ilst < ns {
        let pair = ns >= 2 && t[at(jw, ns - 1, ns - 2)] != 0.0;
        if pair {
            let mut scale = t[at(jw, ns - 1, ns - 1)].abs()
                + t[at(jw, ns - 1, ns - 2)].abs().sqrt() * t[at(jw, ns - 2, ns - 1)].abs().sqrt();
            if scale == 0.0 {
                scale = spike.abs();
            }
            let tip = (spike * v[at(jw, 0, ns - 1)])
                .abs()
                .max((spike * v[at(jw, 0, ns - 2)]).abs());
            if tip <= smlnum.max(ulp * scale) {
                ns -= 2;
            } else {
                let (Ok(p) | Err(p)) = move_up(t, jw, Some(v), ns - 2, ilst);
                ilst = p + 2;
            }
        } else {
            let mut scale = t[at(jw, ns - 1, ns - 1)].abs();
            if scale == 0.0 {
                scale = spike.abs();
            }
            if (spike * v[at(jw, 0, ns - 1)]).abs() <= smlnum.max(ulp * scale) {
                ns -= 1;
            } else {
                let (Ok(p) | Err(p)) = move_up(t, jw, Some(v), ns - 1, ilst);
                ilst = p + 1;
            }
        }
    }
    if ns == 0 {
        spike = 0.0;
    }

    // The window's eigenvalues, bottom up, from its (standardized) diagonal blocks.
    let mut i = jw;
    while i > 0 {
        if i == 1 || t[at(jw, i - 1, i - 2)] == 0.0 {
            wr[kwtop + i - 1] = t[at(jw, i - 1, i - 1)];
            wi[kwtop + i - 1] = 0.0;
            i -= 1;
        } else {
            let b = standardize(
                t[at(jw, i - 2, i - 2)],
                t[at(jw, i - 2, i - 1)],
                t[at(jw, i - 1, i - 2)],
                t[at(jw, i - 1, i - 1)],
            );
            wr[kwtop + i - 2] = b.rt1r;
            wi[kwtop + i - 2] = b.rt1i;
            wr[kwtop + i - 1] = b.rt2r;
            wi[kwtop + i - 1] = b.rt2i;
            i -= 2;
        }
    }

    if ns < jw || spike == 0.0 {
        if ns > 1 && spike != 0.0 {
            // Fold the spike s·V(0, 0..ns) into its first entry with one reflector
            // P = 𝟙 − τ w wᵀ on the leading ns rows/columns, then bring T's leading block
            // back to Hessenberg form; V ← V P Q.
            let w = &mut s.work[..ns];
            for (j, x) in w.iter_mut().enumerate() {
                *x = v[at(jw, 0, j)];
            }
            let (_, tau) = reflector(w[0], &mut w[1..]);
            w[0] = 1.0;
            for col in t.chunks_exact_mut(jw) {
                let c = &mut col[..ns];
                let d = tau * dot(c, w);
                for (x, &y) in c.iter_mut().zip(w.iter()) {
                    *x -= d * y;
                }
            }
            reflect_columns(t, jw, ns, ns, w, tau);
            reflect_columns(v, jw, jw, ns, w, tau);
            reduce(t, jw, 0, ns - 1, &mut s.tau, &mut s.work, Extent::Full);
            form_q(t, jw, 0, ns - 1, &s.tau, &mut s.q[..jw * jw]);
            clear_below_subdiagonal(t, jw);
            mul_right(v, jw, 0, 0, jw, jw, &s.q, jw, &mut s.tmp);
        }
        if kwtop > 0 {
            h[at(n, kwtop, kwtop - 1)] = spike * v[at(jw, 0, 0)];
        }
        for j in 0..jw {
            for i in 0..=(j + 1).min(jw - 1) {
                h[at(n, kwtop + i, kwtop + j)] = t[at(jw, i, j)];
            }
        }
        let ltop = if wantt { 0 } else { ktop };
        if kwtop > ltop {
            mul_right(h, n, ltop, kwtop, kwtop - ltop, jw, v, jw, &mut s.tmp);
        }
        if wantt && kbot + 1 < n {
            mul_left_transposed(h, n, kwtop, kbot + 1, jw, n - kbot - 1, v, jw, &mut s.tmp);
        }
        if let Some(z) = z {
            mul_right(z, n, 0, kwtop, n, jw, v, jw, &mut s.tmp);
        }
    }
    Some(Deflation {
        deflated: jw - ns,
        shifts: ns,
    })
}

/// Columns 0..ns of the m-row matrix `a` (leading dimension ld) ← columns (𝟙 − τ w wᵀ).
fn reflect_columns(a: &mut [f64], ld: usize, m: usize, ns: usize, w: &[f64], tau: f64) {
    for i in 0..m {
        let mut d = 0.0;
        for (j, &wj) in w.iter().enumerate().take(ns) {
            d += a[i + j * ld] * wj;
        }
        let d = tau * d;
        for (j, &wj) in w.iter().enumerate().take(ns) {
            a[i + j * ld] -= d * wj;
        }
    }
}
