//! The Francis double-shift implicit QR iteration on an upper Hessenberg matrix (Francis
//! 1961; Golub & Van Loan, 4th ed., Algorithms 7.5.1–7.5.2), with the refinements of LAPACK's
//! `dlahqr` (Anderson et al., LAPACK Users' Guide; Ahues & Tisseur, LAPACK Working Note 122):
//!
//! - deflation: a subdiagonal entry is set to zero when it is negligible by the conservative
//!   Ahues–Tisseur test (it perturbs the eigenvalues by no more than the rounding of the
//!   neighbouring entries would);
//! - the bulge is started at the lowest row m where two consecutive small subdiagonal
//!   entries make the implicit-Q restart cheap;
//! - exceptional shifts every 10 iterations without deflation (which is what breaks the
//!   cycling of, e.g., cyclic companion matrices);
//! - a bounded iteration budget: 30·max(10, m) iterations per deflation by default, then a
//!   typed failure, never an endless loop;
//! - 2×2 blocks are put in standard form ([`standardize`]), so that a complex pair has equal
//!   diagonal entries and off-diagonals of opposite sign.
//!
//! Without Schur vectors only the active block (the rows and columns still coupled) is
//! updated; with them the whole of H and the accumulated Z are.

use crate::householder::small_reflector;

/// The QR iteration stopped with the block ending at `index` not deflated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Stall {
    pub index: usize,
    pub iterations: usize,
}

/// Exceptional shift every `EXCEPTIONAL` iterations without deflation.
const EXCEPTIONAL: usize = 10;

#[inline(always)]
const fn at(n: usize, i: usize, j: usize) -> usize {
    i + j * n
}

/// Runs the iteration on `h` (order n, Hessenberg in ilo..=ihi, entries outside the block
/// already triangular). Eigenvalues go to `wr`, `wi` (a complex pair as two consecutive
/// entries, positive imaginary part first). With `z = Some(..)`, H becomes the real Schur
/// form T and the rotations are accumulated into z (Z ← Z Q). Returns the number of sweeps.
pub(crate) fn francis_qr(
    h: &mut [f64],
    n: usize,
    ilo: usize,
    ihi: usize,
    wr: &mut [f64],
    wi: &mut [f64],
    z: Option<&mut [f64]>,
    iteration_factor: usize,
) -> Result<usize, Stall> {
    for j in (0..ilo).chain(ihi + 1..n) {
        wr[j] = h[at(n, j, j)];
        wi[j] = 0.0;
    }
    francis_block(h, n, ilo, ihi, wr, wi, z, iteration_factor)
}

/// [`francis_qr`] on the block ilo..=ihi only: the eigenvalues outside it (`wr`, `wi`
/// there) are left as they are. With `z = Some(..)` the whole of H and Z are updated (the
/// Schur form); without, only the block.
#[allow(clippy::too_many_arguments)]
pub(crate) fn francis_block(
    h: &mut [f64],
    n: usize,
    ilo: usize,
    ihi: usize,
    wr: &mut [f64],
    wi: &mut [f64],
    mut z: Option<&mut [f64]>,
    iteration_factor: usize,
) -> Result<usize, Stall> {
    let wantt = z.is_some();
    if ilo == ihi {
        wr[ilo] = h[at(n, ilo, ilo)];
        wi[ilo] = 0.0;
        return Ok(0);
    }
    // The bulge reaches three rows below the diagonal: those entries must start at zero.
    for j in ilo..ihi.saturating_sub(2) {
        h[at(n, j + 2, j)] = 0.0;
        h[at(n, j + 3, j)] = 0.0;
    }
    if ilo + 2 <= ihi {
        h[at(n, ihi, ihi - 2)] = 0.0;
    }
    let nh = ihi - ilo + 1;
    let ulp = f64::EPSILON;
    let smlnum = f64::MIN_POSITIVE * (nh as f64 / ulp);
    let itmax = iteration_factor * nh.max(10);
    let (mut i1, mut i2) = (0, n - 1);
    let mut kdefl = 0usize;
    let mut sweeps = 0usize;
    let mut i = ihi;
    loop {
        let mut l = ilo;
        let mut deflated = false;
        for _ in 0..=itmax {
            l = deflation_point(h, n, ilo, ihi, l, i, smlnum, ulp);
            if l > ilo {
                h[at(n, l, l - 1)] = 0.0;
            }
            if l + 1 >= i {
                deflated = true;
                break;
            }
            kdefl += 1;
            if !wantt {
                i1 = l;
                i2 = i;
            }
            let shifts = shifts(h, n, l, i, kdefl);
            let (m, v) = bulge_start(h, n, l, i, shifts, ulp);
            sweep(h, n, m, l, i, i1, i2, v, z.as_deref_mut());
            sweeps += 1;
        }
        if !deflated {
            return Err(Stall {
                index: i,
                iterations: itmax,
            });
        }
        if l == i {
            wr[i] = h[at(n, i, i)];
            wi[i] = 0.0;
        } else {
            // l == i − 1: a 2×2 block; standardize it and carry the rotation along.
            let p = i - 1;
            let (a, b, c, d) = (
                h[at(n, p, p)],
                h[at(n, p, i)],
                h[at(n, i, p)],
                h[at(n, i, i)],
            );
            let s = standardize(a, b, c, d);
            h[at(n, p, p)] = s.a;
            h[at(n, p, i)] = s.b;
            h[at(n, i, p)] = s.c;
            h[at(n, i, i)] = s.d;
            wr[p] = s.rt1r;
            wi[p] = s.rt1i;
            wr[i] = s.rt2r;
            wi[i] = s.rt2i;
            if wantt {
                // Rows p, i right of the block; columns p, i above it.
                for j in i + 1..=i2 {
                    let (x, y) = (h[at(n, p, j)], h[at(n, i, j)]);
                    h[at(n, p, j)] = s.cs * x + s.sn * y;
                    h[at(n, i, j)] = s.cs * y - s.sn * x;
                }
                let (left, right) = h.split_at_mut(i * n);
                let cp = &mut left[p * n + i1..p * n + p];
                let ci = &mut right[i1..p];
                rotate(cp, ci, s.cs, s.sn);
            }
            if let Some(z) = z.as_deref_mut() {
                let (left, right) = z.split_at_mut(i * n);
                rotate(&mut left[p * n..p * n + n], &mut right[..n], s.cs, s.sn);
            }
        }
        kdefl = 0;
        if l <= ilo + 1 {
            if l == ilo + 1 {
                // A single eigenvalue left at the top of the block.
                wr[ilo] = h[at(n, ilo, ilo)];
                wi[ilo] = 0.0;
            }
            return Ok(sweeps);
        }
        i = l - 1;
    }
}

/// x ← c x + s y, y ← c y − s x.
#[inline]
fn rotate(x: &mut [f64], y: &mut [f64], c: f64, s: f64) {
    for (a, b) in x.iter_mut().zip(y.iter_mut()) {
        let (p, q) = (*a, *b);
        *a = c * p + s * q;
        *b = c * q - s * p;
    }
}

/// The highest k in l..=i with a negligible subdiagonal h[k, k−1] (k = l when none is).
#[inline]
#[allow(clippy::too_many_arguments)]
pub(crate) fn deflation_point(
    h: &[f64],
    n: usize,
    ilo: usize,
    ihi: usize,
    l: usize,
    i: usize,
    smlnum: f64,
    ulp: f64,
) -> usize {
    let mut k = i;
    while k > l {
        let sub = h[at(n, k, k - 1)].abs();
        if sub <= smlnum {
            break;
        }
        let hkk = h[at(n, k, k)].abs();
        let hpp = h[at(n, k - 1, k - 1)];
        let mut tst = hpp.abs() + hkk;
        if tst == 0.0 {
            if k >= ilo + 2 {
                tst += h[at(n, k - 1, k - 2)].abs();
            }
            if k < ihi {
                tst += h[at(n, k + 1, k)].abs();
            }
        }
        if sub <= ulp * tst {
            // Ahues & Tisseur: compare the product of the off-diagonals with that of the
            // diagonal gap, both scaled, so that deflating moves no eigenvalue by more than
            // a rounding error of the block.
            let up = h[at(n, k - 1, k)].abs();
            let ab = sub.max(up);
            let ba = sub.min(up);
            let gap = (hpp - h[at(n, k, k)]).abs();
            let aa = hkk.max(gap);
            let bb = hkk.min(gap);
            let s = aa + ab;
            if ba * (ab / s) <= smlnum.max(ulp * (bb * (aa / s))) {
                break;
            }
        }
        k -= 1;
    }
    k
}

/// The two shifts (rt1r + i rt1i, rt2r + i rt2i) for the active block l..=i.
#[derive(Debug, Clone, Copy)]
struct Shifts {
    rt1r: f64,
    rt1i: f64,
    rt2r: f64,
    rt2i: f64,
}

/// Wilkinson's double shift (the eigenvalues of the trailing 2×2), or an exceptional shift
/// after 10 (from the bottom) or 20 (from the top) iterations without deflation, with
/// `dlahqr`'s constants 3/4 and −0.4375.
fn shifts(h: &[f64], n: usize, l: usize, i: usize, kdefl: usize) -> Shifts {
    const DAT1: f64 = 0.75;
    const DAT2: f64 = -0.4375;
    let (h11, h12, h21, h22);
    if kdefl.is_multiple_of(2 * EXCEPTIONAL) {
        let s = h[at(n, i, i - 1)].abs() + h[at(n, i - 1, i - 2)].abs();
        h11 = DAT1 * s + h[at(n, i, i)];
        h12 = DAT2 * s;
        h21 = s;
        h22 = h11;
    } else if kdefl.is_multiple_of(EXCEPTIONAL) {
        let s = h[at(n, l + 1, l)].abs() + h[at(n, l + 2, l + 1)].abs();
        h11 = DAT1 * s + h[at(n, l, l)];
        h12 = DAT2 * s;
        h21 = s;
        h22 = h11;
    } else {
        h11 = h[at(n, i - 1, i - 1)];
        h21 = h[at(n, i, i - 1)];
        h12 = h[at(n, i - 1, i)];
        h22 = h[at(n, i, i)];
    }
    let s = h11.abs() + h12.abs() + h21.abs() + h22.abs();
    if s == 0.0 {
        return Shifts {
            rt1r: 0.0,
            rt1i: 0.0,
            rt2r: 0.0,
            rt2i: 0.0,
        };
    }
    let (h11, h12, h21, h22) = (h11 / s, h12 / s, h21 / s, h22 / s);
    let tr = (h11 + h22) / 2.0;
    let det = (h11 - tr) * (h22 - tr) - h12 * h21;
    let rtdisc = det.abs().sqrt();
    if det >= 0.0 {
        // A complex conjugate pair.
        Shifts {
            rt1r: tr * s,
            rt1i: rtdisc * s,
            rt2r: tr * s,
            rt2i: -rtdisc * s,
        }
    } else {
        // Two real shifts: use the one closer to h22 twice.
        let (r1, r2) = (tr + rtdisc, tr - rtdisc);
        let r = if (r1 - h22).abs() <= (r2 - h22).abs() {
            r1
        } else {
            r2
        } * s;
        Shifts {
            rt1r: r,
            rt1i: 0.0,
            rt2r: r,
            rt2i: 0.0,
        }
    }
}

/// Where to start the bulge: the largest m in l..=i−2 at which h[m, m−1] is small enough
/// relative to the first column of (H − σ₁)(H − σ₂) that restarting there changes nothing
/// beyond rounding; and that first column (scaled).
fn bulge_start(h: &[f64], n: usize, l: usize, i: usize, s: Shifts, ulp: f64) -> (usize, [f64; 3]) {
    let mut m = i - 2;
    loop {
        let hmm = h[at(n, m, m)];
        let h21 = h[at(n, m + 1, m)];
        let sc = (hmm - s.rt2r).abs() + s.rt2i.abs() + h21.abs();
        let h21s = h21 / sc;
        let mut v = [
            h21s * h[at(n, m, m + 1)] + (hmm - s.rt1r) * ((hmm - s.rt2r) / sc)
                - s.rt1i * (s.rt2i / sc),
            h21s * (hmm + h[at(n, m + 1, m + 1)] - s.rt1r - s.rt2r),
            h21s * h[at(n, m + 2, m + 1)],
        ];
        let sv = v[0].abs() + v[1].abs() + v[2].abs();
        for x in &mut v {
            *x /= sv;
        }
        if m == l {
            return (m, v);
        }
        let h00 = h[at(n, m, m - 1)].abs() * (v[1].abs() + v[2].abs());
        let h01 =
            v[0].abs() * (h[at(n, m - 1, m - 1)].abs() + hmm.abs() + h[at(n, m + 1, m + 1)].abs());
        if h00 <= ulp * h01 {
            return (m, v);
        }
        m -= 1;
    }
}

/// One implicit double-shift sweep from row m to row i, chasing the bulge with 3×3 (last:
/// 2×2) reflectors; rows are updated in columns k..=i2, columns in rows i1..=min(k+3, i).
#[allow(clippy::too_many_arguments)]
pub(crate) fn sweep(
    h: &mut [f64],
    n: usize,
    m: usize,
    l: usize,
    i: usize,
    i1: usize,
    i2: usize,
    start: [f64; 3],
    mut z: Option<&mut [f64]>,
) {
    let mut v = start;
    for k in m..i {
        let nr = 3.min(i - k + 1);
        if k > m {
            for r in 0..nr {
                v[r] = h[at(n, k + r, k - 1)];
            }
        }
        let t1 = small_reflector(&mut v[..nr]);
        if k > m {
            h[at(n, k, k - 1)] = v[0];
            h[at(n, k + 1, k - 1)] = 0.0;
            if k + 1 < i {
                h[at(n, k + 2, k - 1)] = 0.0;
            }
        } else if m > l {
            // Scaling by (1 − τ) rather than negating avoids a sign error when v₁, v₂ underflow
            // (the note in `dlahqr`).
            h[at(n, k, k - 1)] *= 1.0 - t1;
        }
        if t1 == 0.0 {
            continue;
        }
        let v2 = v[1];
        let t2 = t1 * v2;
        if nr == 3 {
            let v3 = v[2];
            let t3 = t1 * v3;
            // Rows k..k+2, columns k..=i2.
            for col in h[k * n..(i2 + 1) * n].chunks_exact_mut(n) {
                let c = &mut col[k..k + 3];
                let sum = c[0] + v2 * c[1] + v3 * c[2];
                c[0] -= sum * t1;
                c[1] -= sum * t2;
                c[2] -= sum * t3;
            }
            // Columns k..k+2, rows i1..=min(k+3, i).
            let rend = (k + 3).min(i) + 1;
            let (c0, rest) = h[k * n..(k + 3) * n].split_at_mut(n);
            let (c1, c2) = rest.split_at_mut(n);
            for ((a, b), c) in c0[i1..rend]
                .iter_mut()
                .zip(&mut c1[i1..rend])
                .zip(&mut c2[i1..rend])
            {
                let sum = *a + v2 * *b + v3 * *c;
                *a -= sum * t1;
                *b -= sum * t2;
                *c -= sum * t3;
            }
            if let Some(z) = z.as_deref_mut() {
                let (c0, rest) = z[k * n..(k + 3) * n].split_at_mut(n);
                let (c1, c2) = rest.split_at_mut(n);
                for ((a, b), c) in c0.iter_mut().zip(c1.iter_mut()).zip(c2.iter_mut()) {
                    let sum = *a + v2 * *b + v3 * *c;
                    *a -= sum * t1;
                    *b -= sum * t2;
                    *c -= sum * t3;
                }
            }
        } else {
            for col in h[k * n..(i2 + 1) * n].chunks_exact_mut(n) {
                let c = &mut col[k..k + 2];
                let sum = c[0] + v2 * c[1];
                c[0] -= sum * t1;
                c[1] -= sum * t2;
            }
            let (c0, c1) = h[k * n..(k + 2) * n].split_at_mut(n);
            for (a, b) in c0[i1..=i].iter_mut().zip(&mut c1[i1..=i]) {
                let sum = *a + v2 * *b;
                *a -= sum * t1;
                *b -= sum * t2;
            }
            if let Some(z) = z.as_deref_mut() {
                let (c0, c1) = z[k * n..(k + 2) * n].split_at_mut(n);
                for (a, b) in c0.iter_mut().zip(c1.iter_mut()) {
                    let sum = *a + v2 * *b;
                    *a -= sum * t1;
                    *b -= sum * t2;
                }
            }
        }
    }
}

/// The standardized real Schur form of a 2×2 block (LAPACK `dlanv2`'s contract):
/// [a b; c d] = [cs −sn; sn cs] [a' b'; c' d'] [cs sn; −sn cs] with either c' = 0 (real
/// eigenvalues a', d') or a' = d' and b' c' < 0 (eigenvalues a' ± i√(−b'c')).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Standard2 {
    pub a: f64,
    pub b: f64,
    pub c: f64,
    pub d: f64,
    pub rt1r: f64,
    pub rt1i: f64,
    pub rt2r: f64,
    pub rt2i: f64,
    pub cs: f64,
    pub sn: f64,
}

/// Computes [`Standard2`] by one rotation (real eigenvalues: the one that zeroes c; a
/// complex pair: the one that equalizes the diagonal), as in Golub & Van Loan §7.4.
pub(crate) fn standardize(a: f64, b: f64, c: f64, d: f64) -> Standard2 {
    let eps = f64::EPSILON * 0.5;
    let (mut a, mut b, mut c, mut d) = (a, b, c, d);
    let (mut cs, mut sn) = (1.0, 0.0);
    if c == 0.0 {
    } else if b == 0.0 {
        // Swap rows and columns.
        cs = 0.0;
        sn = 1.0;
        std::mem::swap(&mut a, &mut d);
        b = -c;
        c = 0.0;
    } else if a - d == 0.0 && b.signum() != c.signum() {
        // Already standard.
    } else {
        let temp = a - d;
        let mut p = 0.5 * temp;
        let bcmax = b.abs().max(c.abs());
        let bcmis = b.abs().min(c.abs()) * b.signum() * c.signum();
        let scale = p.abs().max(bcmax);
        let mut zz = p / scale * p + bcmax / scale * bcmis;
        if zz >= 4.0 * eps {
            // Real eigenvalues: zero c.
            zz = p + (scale.sqrt() * zz.sqrt()).copysign(p);
            a = d + zz;
            d -= bcmax / zz * bcmis;
            let tau = c.hypot(zz);
            cs = zz / tau;
            sn = c / tau;
            b -= c;
            c = 0.0;
        } else {
            // Complex or nearly equal real eigenvalues: equalize the diagonal.
            let sigma = b + c;
            let tau = sigma.hypot(temp);
            cs = (0.5 * (1.0 + sigma.abs() / tau)).sqrt();
            sn = -(p / (tau * cs)) * sigma.signum();
            let aa = a * cs + b * sn;
            let bb = -a * sn + b * cs;
            let cc = c * cs + d * sn;
            let dd = -c * sn + d * cs;
            a = aa * cs + cc * sn;
            b = bb * cs + dd * sn;
            c = -aa * sn + cc * cs;
            d = -bb * sn + dd * cs;
            let mid = 0.5 * (a + d);
            a = mid;
            d = mid;
            if c != 0.0 {
                if b == 0.0 {
                    b = -c;
                    c = 0.0;
                    let t = cs;
                    cs = -sn;
                    sn = t;
                } else if b.signum() == c.signum() {
                    // Real eigenvalues after all: make the block upper triangular.
                    let sab = b.abs().sqrt();
                    let sac = c.abs().sqrt();
                    p = (sab * sac).copysign(c);
                    let tau1 = 1.0 / (b + c).abs().sqrt();
                    a = mid + p;
                    d = mid - p;
                    b -= c;
                    c = 0.0;
                    let cs1 = sab * tau1;
                    let sn1 = sac * tau1;
                    let t = cs * cs1 - sn * sn1;
                    sn = cs * sn1 + sn * cs1;
                    cs = t;
                }
            }
        }
    }
    let (rt1i, rt2i) = if c == 0.0 {
        (0.0, 0.0)
    } else {
        let w = b.abs().sqrt() * c.abs().sqrt();
        (w, -w)
    };
    Standard2 {
        a,
        b,
        c,
        d,
        rt1r: a,
        rt1i,
        rt2r: d,
        rt2i,
        cs,
        sn,
    }
}
