//! Reordering of a real Schur form: swapping two adjacent diagonal blocks (1×1 or 2×2) of a
//! quasi-triangular T by an orthogonal similarity, and moving one block up past several
//! others.
//!
//! The method is Bai & Demmel's direct swap ("On swapping diagonal blocks in real Schur
//! form", *Linear Algebra Appl.* 186, 1993, 73–95), the one LAPACK's `dlaexc` and `dtrexc`
//! implement (their documentation fixes the contract; this is our own code). For
//! T = [A₁₁ A₁₂; 0 A₂₂] with blocks of orders p, q ∈ {1, 2}, the Sylvester equation
//! A₁₁ X − X A₂₂ = A₁₂ gives the invariant subspace span [−X; 𝟙] of A₂₂'s eigenvalues; an
//! orthogonal Q whose first q columns span it makes Qᵀ T Q = [A₂₂' ·; 0 A₁₁']. Two 1×1 blocks
//! are exchanged by one Givens rotation. The swap is first performed on a copy of the
//! (p+q)×(p+q) block and *rejected* (T and Z unchanged) when the entry that should vanish
//! exceeds 10 ε ‖block‖_max: that happens only when the two blocks have nearly equal
//! eigenvalues, where the exchange is ill-conditioned. Afterwards every 2×2 block is put in
//! standard form again ([`crate::qr::standardize`]).
//!
//! Column-major storage; T and Z both of order n, entry (i, j) at `t[i + j n]`.

use crate::householder::reflector;
use crate::qr::standardize;

#[inline(always)]
const fn at(n: usize, i: usize, j: usize) -> usize {
    i + j * n
}

/// A swap that was not performed: the exchanged block would have left an entry of size
/// `residual` where zero is required, above the acceptance `threshold` (both in the units
/// of T's entries).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SwapRefused {
    /// First row of the upper of the two blocks.
    pub position: usize,
    pub residual: f64,
    pub threshold: f64,
}

/// Order (1 or 2) of the diagonal block that starts at row j.
#[inline]
pub(crate) fn block_order(t: &[f64], n: usize, j: usize) -> usize {
    if j + 1 < n && t[at(n, j + 1, j)] != 0.0 {
        2
    } else {
        1
    }
}

/// x ← c x + s y, y ← c y − s x on rows `r0`, `r1` over columns `cols`, and on columns
/// `r0`, `r1` over rows `rows`.
fn rotate_rows(
    t: &mut [f64],
    n: usize,
    r0: usize,
    r1: usize,
    cols: std::ops::Range<usize>,
    c: f64,
    s: f64,
) {
    for j in cols {
        let (x, y) = (t[at(n, r0, j)], t[at(n, r1, j)]);
        t[at(n, r0, j)] = c * x + s * y;
        t[at(n, r1, j)] = c * y - s * x;
    }
}

fn rotate_cols(
    t: &mut [f64],
    n: usize,
    c0: usize,
    c1: usize,
    rows: std::ops::Range<usize>,
    c: f64,
    s: f64,
) {
    for i in rows {
        let (x, y) = (t[at(n, i, c0)], t[at(n, i, c1)]);
        t[at(n, i, c0)] = c * x + s * y;
        t[at(n, i, c1)] = c * y - s * x;
    }
}

/// Rows r0..r0+3 ← (𝟙 − τ v vᵀ) rows, over columns `cols` (leading dimension `ld`).
fn reflect_rows(
    t: &mut [f64],
    ld: usize,
    r0: usize,
    v: &[f64; 3],
    tau: f64,
    cols: std::ops::Range<usize>,
) {
    for j in cols {
        let c = &mut t[j * ld + r0..j * ld + r0 + 3];
        let s = tau * (c[0] * v[0] + c[1] * v[1] + c[2] * v[2]);
        c[0] -= s * v[0];
        c[1] -= s * v[1];
        c[2] -= s * v[2];
    }
}

/// Columns c0..c0+3 ← columns (𝟙 − τ v vᵀ), over rows `rows`.
fn reflect_cols(
    t: &mut [f64],
    ld: usize,
    c0: usize,
    v: &[f64; 3],
    tau: f64,
    rows: std::ops::Range<usize>,
) {
    for i in rows {
        let (a, b, c) = (t[c0 * ld + i], t[(c0 + 1) * ld + i], t[(c0 + 2) * ld + i]);
        let s = tau * (a * v[0] + b * v[1] + c * v[2]);
        t[c0 * ld + i] = a - s * v[0];
        t[(c0 + 1) * ld + i] = b - s * v[1];
        t[(c0 + 2) * ld + i] = c - s * v[2];
    }
}

/// Puts the 2×2 block at rows/columns p, p+1 in standard form, carrying the rotation to the
/// rest of T and to Z.
fn restandardize(t: &mut [f64], n: usize, z: Option<&mut [f64]>, p: usize) {
    let q = p + 1;
    let s = standardize(
        t[at(n, p, p)],
        t[at(n, p, q)],
        t[at(n, q, p)],
        t[at(n, q, q)],
    );
    t[at(n, p, p)] = s.a;
    t[at(n, p, q)] = s.b;
    t[at(n, q, p)] = s.c;
    t[at(n, q, q)] = s.d;
    rotate_rows(t, n, p, q, q + 1..n, s.cs, s.sn);
    rotate_cols(t, n, p, q, 0..p, s.cs, s.sn);
    if let Some(z) = z {
        rotate_cols(z, n, p, q, 0..n, s.cs, s.sn);
    }
}

/// Solves the small Sylvester equation A X − X B = C for X (p × q, p, q ∈ {1, 2}; A p×p,
/// B q×q, C p×q, all column-major) by Gaussian elimination with complete pivoting on its
/// Kronecker form (𝟙 ⊗ A − Bᵀ ⊗ 𝟙) vec X = vec C, with pivots below
/// max(ε max|entries|, tiny) raised to that size (the contract of LAPACK `dlasy2`: a nearly
/// singular equation, i.e. nearly equal eigenvalues, still gives a finite X). None when the
/// result is not finite.
fn sylvester(a: &[f64], p: usize, b: &[f64], q: usize, c: &[f64]) -> Option<[f64; 4]> {
    let m = p * q;
    let mut k = [[0.0_f64; 4]; 4];
    let mut rhs = [0.0_f64; 4];
    let mut big = 0.0_f64;
    for x in a[..p * p].iter().chain(&b[..q * q]) {
        big = big.max(x.abs());
    }
    // Unknown (i, j) at index i + j p.
    for j in 0..q {
        for i in 0..p {
            let r = i + j * p;
            rhs[r] = c[i + j * p];
            for l in 0..q {
                for kk in 0..p {
                    let col = kk + l * p;
                    let mut v = 0.0;
                    if l == j {
                        v += a[i + kk * p];
                    }
                    if kk == i {
                        v -= b[l + j * q];
                    }
                    k[r][col] = v;
                }
            }
        }
    }
    let smin = (f64::EPSILON * big).max(f64::MIN_POSITIVE / f64::EPSILON);
    let mut colperm = [0usize, 1, 2, 3];
    for s in 0..m {
        let (mut pr, mut pc, mut pv) = (s, s, -1.0);
        for r in s..m {
            for cc in s..m {
                if k[r][cc].abs() > pv {
                    pv = k[r][cc].abs();
                    pr = r;
                    pc = cc;
                }
            }
        }
        k.swap(s, pr);
        rhs.swap(s, pr);
        if pc != s {
            for row in &mut k {
                row.swap(s, pc);
            }
            colperm.swap(s, pc);
        }
        if k[s][s].abs() < smin {
            k[s][s] = smin.copysign(if k[s][s] == 0.0 { 1.0 } else { k[s][s] });
        }
        for r in s + 1..m {
            let f = k[r][s] / k[s][s];
            if f != 0.0 {
                for cc in s..m {
                    k[r][cc] -= f * k[s][cc];
                }
                rhs[r] -= f * rhs[s];
            }
        }
    }
    let mut y = [0.0_f64; 4];
    for s in (0..m).rev() {
        let mut v = rhs[s];
        for cc in s + 1..m {
            v -= k[s][cc] * y[cc];
        }
        y[s] = v / k[s][s];
    }
    let mut x = [0.0_f64; 4];
    for s in 0..m {
        x[colperm[s]] = y[s];
    }
    x[..m].iter().all(|v| v.is_finite()).then_some(x)
}

/// Exchanges the adjacent diagonal blocks of T at j1 (order n1) and j1 + n1 (order n2),
/// n1, n2 ∈ {1, 2}, by an orthogonal similarity T ← Qᵀ T Q, Z ← Z Q. T must be
/// quasi-triangular with standardized 2×2 blocks; it stays so. Refused (nothing changed) when
/// the blocks' eigenvalues are too close for a stable exchange.
pub(crate) fn swap_blocks(
    t: &mut [f64],
    n: usize,
    mut z: Option<&mut [f64]>,
    j1: usize,
    n1: usize,
    n2: usize,
) -> Result<(), SwapRefused> {
    let nd = n1 + n2;
    debug_assert!(j1 + nd <= n && (1..=2).contains(&n1) && (1..=2).contains(&n2));
    let j2 = j1 + 1;
    if n1 == 1 && n2 == 1 {
        let (t11, t22) = (t[at(n, j1, j1)], t[at(n, j2, j2)]);
        let (f, g) = (t[at(n, j1, j2)], t22 - t11);
        let r = f.hypot(g);
        if r == 0.0 {
            // Equal eigenvalues and no coupling: the blocks are already "exchanged".
            return Ok(());
        }
        let (cs, sn) = (f / r, g / r);
        rotate_rows(t, n, j1, j2, j1..n, cs, sn);
        rotate_cols(t, n, j1, j2, 0..j2 + 1, cs, sn);
        t[at(n, j1, j1)] = t22;
        t[at(n, j2, j2)] = t11;
        t[at(n, j2, j1)] = 0.0;
        if let Some(z) = z {
            rotate_cols(z, n, j1, j2, 0..n, cs, sn);
        }
        return Ok(());
    }
    // The nd×nd block, and the Sylvester equation A₁₁ X − X A₂₂ = A₁₂.
    let mut d = [0.0_f64; 16];
    let mut dnorm = 0.0_f64;
    for j in 0..nd {
        for i in 0..nd {
            d[i + j * 4] = t[at(n, j1 + i, j1 + j)];
            dnorm = dnorm.max(d[i + j * 4].abs());
        }
    }
    let mut a11 = [0.0; 4];
    let mut a22 = [0.0; 4];
    let mut a12 = [0.0; 4];
    for j in 0..n1 {
        for i in 0..n1 {
            a11[i + j * n1] = d[i + j * 4];
        }
    }
    for j in 0..n2 {
        for i in 0..n2 {
            a22[i + j * n2] = d[n1 + i + (n1 + j) * 4];
        }
        for i in 0..n1 {
            a12[i + j * n1] = d[i + (n1 + j) * 4];
        }
    }
    let refused = |residual: f64, threshold: f64| SwapRefused {
        position: j1,
        residual,
        threshold,
    };
    let thresh = (10.0 * f64::EPSILON * dnorm).max(f64::MIN_POSITIVE / f64::EPSILON);
    let x = sylvester(&a11, n1, &a22, n2, &a12).ok_or(refused(f64::INFINITY, thresh))?;
    // x is n1×n2 column-major.
    let xs = |i: usize, j: usize| x[i + j * n1];
    let j3 = j1 + 2;
    match (n1, n2) {
        (1, 2) => {
            // v ∝ (1, X)-orthogonal: the reflector maps (1, x₁₁, x₁₂) onto e₃.
            let mut u = [1.0, xs(0, 0), xs(0, 1)];
            let (_, tau) = reflector(u[2], &mut u[..2]);
            let v = [u[0], u[1], 1.0];
            let t11 = d[0];
            reflect_rows(&mut d, 4, 0, &v, tau, 0..3);
            reflect_cols(&mut d, 4, 0, &v, tau, 0..3);
            let res = d[2].abs().max(d[2 + 4].abs()).max((d[2 + 8] - t11).abs());
            if res > thresh {
                return Err(refused(res, thresh));
            }
            reflect_rows(t, n, j1, &v, tau, j1..n);
            reflect_cols(t, n, j1, &v, tau, 0..j2 + 1);
            t[at(n, j3, j1)] = 0.0;
            t[at(n, j3, j2)] = 0.0;
            t[at(n, j3, j3)] = t11;
            if let Some(z) = z.as_deref_mut() {
                reflect_cols(z, n, j1, &v, tau, 0..n);
            }
        }
        (2, 1) => {
            let mut u = [-xs(0, 0), -xs(1, 0), 1.0];
            let (_, tau) = reflector(u[0], &mut u[1..]);
            let v = [1.0, u[1], u[2]];
            let t33 = d[2 + 8];
            reflect_rows(&mut d, 4, 0, &v, tau, 0..3);
            reflect_cols(&mut d, 4, 0, &v, tau, 0..3);
            let res = d[1].abs().max(d[2].abs()).max((d[0] - t33).abs());
            if res > thresh {
                return Err(refused(res, thresh));
            }
            reflect_rows(t, n, j1, &v, tau, j1..n);
            reflect_cols(t, n, j1, &v, tau, 0..j3 + 1);
            t[at(n, j1, j1)] = t33;
            t[at(n, j2, j1)] = 0.0;
            t[at(n, j3, j1)] = 0.0;
            if let Some(z) = z.as_deref_mut() {
                reflect_cols(z, n, j1, &v, tau, 0..n);
            }
        }
        _ => {
            // Two reflectors: the first maps (−x₁₁, −x₂₁, 1) onto e₁; the second, on rows
            // 2..4, the transformed second column of [−X; 𝟙] onto e₁ of its rows.
            let mut u1 = [-xs(0, 0), -xs(1, 0), 1.0];
            let (_, tau1) = reflector(u1[0], &mut u1[1..]);
            let v1 = [1.0, u1[1], u1[2]];
            let temp = -tau1 * (xs(0, 1) + v1[1] * xs(1, 1));
            let mut u2 = [-temp * v1[1] - xs(1, 1), -temp * v1[2], 1.0];
            let (_, tau2) = reflector(u2[0], &mut u2[1..]);
            let v2 = [1.0, u2[1], u2[2]];
            reflect_rows(&mut d, 4, 0, &v1, tau1, 0..4);
            reflect_cols(&mut d, 4, 0, &v1, tau1, 0..4);
            reflect_rows(&mut d, 4, 1, &v2, tau2, 0..4);
            reflect_cols(&mut d, 4, 1, &v2, tau2, 0..4);
            let res = d[2]
                .abs()
                .max(d[3].abs())
                .max(d[2 + 4].abs())
                .max(d[3 + 4].abs());
            if res > thresh {
                return Err(refused(res, thresh));
            }
            let j4 = j1 + 3;
            reflect_rows(t, n, j1, &v1, tau1, j1..n);
            reflect_cols(t, n, j1, &v1, tau1, 0..j4 + 1);
            reflect_rows(t, n, j2, &v2, tau2, j1..n);
            reflect_cols(t, n, j2, &v2, tau2, 0..j4 + 1);
            t[at(n, j3, j1)] = 0.0;
            t[at(n, j3, j2)] = 0.0;
            t[at(n, j4, j1)] = 0.0;
            t[at(n, j4, j2)] = 0.0;
            if let Some(z) = z.as_deref_mut() {
                reflect_cols(z, n, j1, &v1, tau1, 0..n);
                reflect_cols(z, n, j2, &v2, tau2, 0..n);
            }
        }
    }
    // The block of order n2 is now at j1, the one of order n1 at j1 + n2.
    if n2 == 2 {
        restandardize(t, n, z.as_deref_mut(), j1);
    }
    if n1 == 2 {
        restandardize(t, n, z, j1 + n2);
    }
    Ok(())
}

/// Moves the diagonal block that starts at row `from` up to start at row `to` (≤ `from`,
/// a block boundary) by successive adjacent swaps (LAPACK `dtrexc`'s contract, upward only).
/// Returns the row where the block starts when it arrived; `Err(row)` with the row where it
/// stopped when a swap was refused or a 2×2 block split into two real eigenvalues on the
/// way. T stays a valid standardized Schur form and Z orthogonal in either case.
pub(crate) fn move_up(
    t: &mut [f64],
    n: usize,
    mut z: Option<&mut [f64]>,
    from: usize,
    to: usize,
) -> Result<usize, usize> {
    let nbf = block_order(t, n, from);
    let mut here = from;
    while here > to {
        let nbnext = if here >= 2 && t[at(n, here - 1, here - 2)] != 0.0 {
            2
        } else {
            1
        };
        if here < to + nbnext {
            return Err(here);
        }
        swap_blocks(t, n, z.as_deref_mut(), here - nbnext, nbnext, nbf).map_err(|_| here)?;
        here -= nbnext;
        if nbf == 2 && t[at(n, here + 1, here)] == 0.0 {
            return Err(here);
        }
    }
    Ok(here)
}
