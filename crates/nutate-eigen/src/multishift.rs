//! The QR iteration for larger Hessenberg matrices: aggressive early deflation
//! ([`crate::aed`]) each iteration, and a small-bulge multishift sweep ([`crate::bulges`])
//! with the undeflated window eigenvalues as shifts — the structure of LAPACK's `dlaqr0`
//! (Braman, Byers & Mathias, SIAM J. Matrix Anal. Appl. 23(4), 2002, Parts I and II), whose
//! documented parameters are used: windows and shift counts from `iparmq`, a sweep skipped
//! when AED deflated more than 14 % of its window (`NIBBLE`), the window varied after 5
//! iterations without deflation, exceptional shifts after every 6.
//!
//! Active blocks below [`Params::small`] are finished by the double-shift iteration of
//! [`crate::qr`]. The iteration budget is that of [`crate::qr`]: at most
//! `iteration_factor`·max(10, m) iterations (m the block's order) between two deflations,
//! then a typed [`Stall`]; there is no unbounded loop.

use crate::aed::{AedScratch, Deflation, aggressive_early_deflation};
use crate::bulges::{ShiftPair, SweepScratch, multishift_sweep};
use crate::qr::{Stall, deflation_point, francis_block, francis_qr, standardize};

#[inline(always)]
const fn at(n: usize, i: usize, j: usize) -> usize {
    i + j * n
}

/// Below these orders (of the balanced block) the whole matrix goes to the double-shift
/// iteration ([`crate::qr`]). Measured on the satellite state matrices (instruction counts
/// and side-by-side times, docs/eigen.md): with the Schur form the multishift path does
/// fewer instructions from n = 60 on (5 % at 60, 12–14 % at 90–110, 23 % at 160, 33 % at
/// 300); for eigenvalues only — where the double-shift iteration updates only the active
/// block and AED still needs the window's Schur vectors — it does 5–15 % more up to
/// n = 210 and breaks even around 250 (−3 % at 260).
pub(crate) const CROSSOVER_SCHUR: usize = 60;
/// See [`CROSSOVER_SCHUR`]: the crossover without Schur vectors.
pub(crate) const CROSSOVER_VALUES: usize = 250;

/// Active blocks below this order (the top of the matrix, once the bottom has deflated)
/// are finished by the double-shift iteration in place: for them the window's Schur
/// factorization costs more than it saves. Measured (docs/eigen.md).
pub(crate) const SMALL_BLOCK: usize = 40;

/// Iterations without deflation after which the window size is varied (`dlaqr0` KEXNW).
const KEXNW: usize = 5;
/// Iterations without deflation after which exceptional shifts are used (`dlaqr0` KEXSH).
const KEXSH: usize = 6;
/// Skip the sweep when AED deflated more than this percentage of the window (`NIBBLE`).
const NIBBLE: usize = 14;

/// Tuning of the iteration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Params {
    /// Matrices whose balanced block is of order below this go to the double-shift
    /// iteration entirely.
    pub crossover: usize,
    /// Active blocks of order below this are finished by the double-shift iteration.
    pub small: usize,
    /// Deflation window (before the `dlaqr0` adjustments).
    pub window: usize,
    /// Number of simultaneous shifts (even).
    pub shifts: usize,
}

impl Params {
    /// `iparmq`'s recommendations for an active block of order nh (shifts: 2 below 30, 4
    /// below 60, 10 below 150, then nh / round(log₂ nh); the window equal to the shift
    /// count up to nh = 500, 3/2 of it above), and the double-shift iteration below
    /// [`CROSSOVER_SCHUR`] (`schur`: the Schur form is wanted) or [`CROSSOVER_VALUES`].
    pub(crate) fn for_order(nh: usize, schur: bool) -> Self {
        let mut ns = if nh < 30 {
            2
        } else if nh < 60 {
            4
        } else if nh < 150 {
            10
        } else if nh < 590 {
            let l = (nh as f64).log2().round().max(1.0) as usize;
            (nh / l).max(10)
        } else {
            64
        };
        ns = (ns - ns % 2).max(2);
        let window = if nh <= 500 { ns } else { 3 * ns / 2 };
        Self {
            crossover: if schur {
                CROSSOVER_SCHUR
            } else {
                CROSSOVER_VALUES
            },
            small: SMALL_BLOCK,
            window,
            shifts: ns,
        }
    }
}

/// Buffers of the iteration, reused between calls.
#[derive(Debug, Clone, Default)]
pub(crate) struct Scratch {
    aed: AedScratch,
    sweep: SweepScratch,
    block: Vec<f64>,
    pairs: Vec<ShiftPair>,
}

/// The QR iteration on `h` (order n, Hessenberg in ilo..=ihi, triangular outside), as
/// [`crate::qr::francis_qr`]: eigenvalues to `wr`, `wi`; with `z`, H becomes the real Schur
/// form and Z ← Z Q. Returns the number of multishift and double-shift sweeps.
pub(crate) fn multishift_qr(
    h: &mut [f64],
    n: usize,
    ilo: usize,
    ihi: usize,
    wr: &mut [f64],
    wi: &mut [f64],
    mut z: Option<&mut [f64]>,
    iteration_factor: usize,
    params: Params,
    scratch: &mut Scratch,
) -> Result<usize, Stall> {
    let nh0 = ihi + 1 - ilo;
    if nh0 < params.crossover.max(12) {
        return francis_qr(h, n, ilo, ihi, wr, wi, z, iteration_factor);
    }
    let wantt = z.is_some();
    for j in (0..ilo).chain(ihi + 1..n) {
        wr[j] = h[at(n, j, j)];
        wi[j] = 0.0;
    }
    // The bulges reach three rows below the diagonal: those entries must start at zero.
    for j in ilo..ihi.saturating_sub(2) {
        h[at(n, j + 2, j)] = 0.0;
        h[at(n, j + 3, j)] = 0.0;
    }
    if ilo + 2 <= ihi {
        h[at(n, ihi, ihi - 2)] = 0.0;
    }
    let ulp = f64::EPSILON;
    let smlnum = f64::MIN_POSITIVE * (nh0 as f64 / ulp);
    let itmax = iteration_factor * nh0.max(10);
    let nwmax = ((n - 1) / 3).max(2);
    let nwr = params.window.max(2).min(nwmax);
    let nsmax = ((n - 3) / 6).max(2);
    let nsr = (params.shifts.min(nsmax) & !1).max(2);
    let mut sweeps = 0usize;
    let mut ndfl = 1usize;
    let mut nw = nwr;
    let mut ndec: isize = -1;
    // Active block ktop..=kbot; `kend` = kbot + 1 (exclusive, so that the top can be ilo = 0).
    let mut kend = ihi + 1;
    while kend > ilo {
        let kbot = kend - 1;
        let ktop = deflation_point(h, n, ilo, ihi, ilo, kbot, smlnum, ulp);
        if ktop > ilo {
            h[at(n, ktop, ktop - 1)] = 0.0;
        }
        let nh = kbot + 1 - ktop;
        if nh < params.small.max(12) {
            sweeps += francis_block(h, n, ktop, kbot, wr, wi, z.as_deref_mut(), iteration_factor)?;
            kend = ktop;
            ndfl = 1;
            continue;
        }
        // The deflation window (`dlaqr0`'s choice).
        let nwupbd = nh.min(nwmax);
        nw = if ndfl < KEXNW {
            nwupbd.min(nwr)
        } else {
            nwupbd.min(2 * nw)
        };
        if nw < nwmax {
            if nw + 1 >= nh {
                nw = nh;
            } else {
                let kwtop = kbot + 1 - nw;
                if h[at(n, kwtop, kwtop - 1)].abs() > h[at(n, kwtop - 1, kwtop - 2)].abs() {
                    nw += 1;
                }
            }
        }
        if ndfl < KEXNW {
            ndec = -1;
        } else if ndec >= 0 || nw >= nwupbd {
            ndec += 1;
            if (nw as isize) - ndec < 2 {
                ndec = 0;
            }
            nw = (nw as isize - ndec) as usize;
        }
        let d = aggressive_early_deflation(
            h,
            n,
            ktop,
            kbot,
            nw,
            wantt,
            z.as_deref_mut(),
            wr,
            wi,
            &mut scratch.aed,
            iteration_factor,
        )
        .unwrap_or(Deflation {
            deflated: 0,
            shifts: 0,
        });
        let ld = d.deflated;
        kend = kbot + 1 - ld;
        let remaining = kend - ktop;
        let kbot = kend.saturating_sub(1);
        let sweep_now =
            ld == 0 || (100 * ld <= nw * NIBBLE && remaining > params.small.min(nwmax).max(12));
        if sweep_now && remaining >= 3 {
            let mut ns = nsr.min((kbot - ktop).max(2));
            ns -= ns % 2;
            let mut ks = kbot + 1 - d.shifts;
            if ndfl.is_multiple_of(KEXSH) {
                exceptional_shifts(h, n, ktop, kbot, ns, wr, wi);
                ks = kbot + 1 - ns;
            } else {
                if kbot + 1 - ks <= ns / 2 {
                    ks = kbot + 1 - ns;
                    trailing_shifts(h, n, ks, kbot, wr, wi, &mut scratch.block, iteration_factor);
                }
                if kbot + 1 - ks > ns {
                    sort_shifts(&mut wr[ks..=kbot], &mut wi[ks..=kbot]);
                }
                pair_shifts(&mut wr[ks..=kbot], &mut wi[ks..=kbot]);
            }
            if kbot + 1 - ks == 2 && wi[kbot] == 0.0 {
                // Two real shifts: the one nearer h[kbot, kbot], twice.
                let hb = h[at(n, kbot, kbot)];
                if (wr[kbot] - hb).abs() < (wr[kbot - 1] - hb).abs() {
                    wr[kbot - 1] = wr[kbot];
                } else {
                    wr[kbot] = wr[kbot - 1];
                }
            }
            ns = ns.min(kbot + 1 - ks);
            ns -= ns % 2;
            let ks = kbot + 1 - ns;
            scratch.pairs.clear();
            for p in (ks..=kbot).step_by(2) {
                scratch.pairs.push(ShiftPair {
                    sr1: wr[p],
                    si1: wi[p],
                    sr2: wr[p + 1],
                    si2: wi[p + 1],
                });
            }
            multishift_sweep(
                h,
                n,
                ktop,
                kbot,
                &scratch.pairs,
                wantt,
                z.as_deref_mut(),
                &mut scratch.sweep,
            );
            sweeps += 1;
        }
        if ld > 0 {
            ndfl = 1;
        } else {
            ndfl += 1;
            if ndfl > itmax {
                return Err(Stall {
                    index: kbot,
                    iterations: itmax,
                });
            }
        }
    }
    Ok(sweeps)
}

/// `dlaqr0`'s exceptional shifts: pairs from 2×2 blocks built of the subdiagonal entries
/// near the bottom (constants 3/4 and −0.4375), into wr/wi[kbot−ns+1..=kbot].
fn exceptional_shifts(
    h: &[f64],
    n: usize,
    ktop: usize,
    kbot: usize,
    ns: usize,
    wr: &mut [f64],
    wi: &mut [f64],
) {
    const WILK1: f64 = 0.75;
    const WILK2: f64 = -0.4375;
    let ks = kbot + 1 - ns;
    let mut i = kbot;
    while i >= (ks + 1).max(ktop + 2) {
        let ss = h[at(n, i, i - 1)].abs() + h[at(n, i - 1, i - 2)].abs();
        let aa = WILK1 * ss + h[at(n, i, i)];
        let b = standardize(aa, ss, WILK2 * ss, aa);
        wr[i - 1] = b.rt1r;
        wi[i - 1] = b.rt1i;
        wr[i] = b.rt2r;
        wi[i] = b.rt2i;
        if i < 2 {
            break;
        }
        i -= 2;
    }
    if ks == ktop {
        wr[ks + 1] = h[at(n, ks + 1, ks + 1)];
        wi[ks + 1] = 0.0;
        wr[ks] = wr[ks + 1];
        wi[ks] = wi[ks + 1];
    }
}

/// Shifts from the eigenvalues of the trailing block ks..=kbot (a copy, double-shift
/// iteration without vectors); on its rare failure, the trailing 2×2's eigenvalues.
fn trailing_shifts(
    h: &[f64],
    n: usize,
    ks: usize,
    kbot: usize,
    wr: &mut [f64],
    wi: &mut [f64],
    block: &mut Vec<f64>,
    iteration_factor: usize,
) {
    let m = kbot + 1 - ks;
    if block.len() < m * m {
        block.resize(m * m, 0.0);
    }
    let b = &mut block[..m * m];
    b.fill(0.0);
    for j in 0..m {
        for i in 0..=(j + 1).min(m - 1) {
            b[i + j * m] = h[at(n, ks + i, ks + j)];
        }
    }
    let ok = francis_qr(
        b,
        m,
        0,
        m - 1,
        &mut wr[ks..=kbot],
        &mut wi[ks..=kbot],
        None,
        iteration_factor,
    )
    .is_ok();
    if !ok {
        let p = kbot - 1;
        let s = standardize(
            h[at(n, p, p)],
            h[at(n, p, kbot)],
            h[at(n, kbot, p)],
            h[at(n, kbot, kbot)],
        );
        for x in &mut wr[ks..=kbot] {
            *x = s.rt1r;
        }
        for x in &mut wi[ks..=kbot] {
            *x = 0.0;
        }
        wr[kbot - 1] = s.rt1r;
        wi[kbot - 1] = s.rt1i;
        wr[kbot] = s.rt2r;
        wi[kbot] = s.rt2i;
    }
}

/// Sorts the shifts by decreasing |re| + |im| with a bubble sort, which keeps the complex
/// conjugate pairs (equal magnitudes) together; the smallest ones end at the bottom and are
/// used first.
fn sort_shifts(wr: &mut [f64], wi: &mut [f64]) {
    let m = wr.len();
    for k in (1..m).rev() {
        let mut sorted = true;
        for i in 0..k {
            if wr[i].abs() + wi[i].abs() < wr[i + 1].abs() + wi[i + 1].abs() {
                sorted = false;
                wr.swap(i, i + 1);
                wi.swap(i, i + 1);
            }
        }
        if sorted {
            break;
        }
    }
}

/// Arranges the shifts, bottom up, into pairs that are either complex conjugate or both
/// real (`dlaqr0`'s shuffle; conjugate pairs are already adjacent).
fn pair_shifts(wr: &mut [f64], wi: &mut [f64]) {
    let m = wr.len();
    let mut i = m;
    while i >= 3 {
        let (a, b) = (i - 1, i - 2);
        // Exact: the two values of a pair come from one standardized block as (w, −w).
        #[allow(clippy::float_cmp)]
        let conjugate = wi[a] == -wi[b];
        if !conjugate {
            // Rotate the three entries b−1, b, a so that a real one moves down.
            let c = i - 3;
            let (sr, si) = (wr[a], wi[a]);
            wr[a] = wr[b];
            wi[a] = wi[b];
            wr[b] = wr[c];
            wi[b] = wi[c];
            wr[c] = sr;
            wi[c] = si;
        }
        i -= 2;
    }
}
