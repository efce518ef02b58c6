//! Reduction to upper Hessenberg form by Householder similarities (Golub & Van Loan, 4th
//! ed., Algorithm 7.4.2): Qᵀ B Q = H with Q = P_ilo ⋯ P_(ihi−2). Reflector k is stored below
//! the subdiagonal of column k (v₀ = 1 implicit) with its τ in `tau[k]`, so that Q can be
//! formed ([`form_q`]) or applied to vectors ([`apply_q`]) later.
//!
//! Column-major storage of order n; entry (i, j) at `h[i + j n]`.

use crate::householder::{dot, reflector};

/// How much of the matrix a reduction updates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Extent {
    /// Only the block ilo..=ihi: enough for its eigenvalues.
    Block,
    /// The whole similarity (rows above ilo, columns right of ihi): needed for the Schur
    /// form, its vectors, and inverse iteration on H.
    Full,
}

/// Reduces `h` (order n, balanced block ilo..=ihi) to upper Hessenberg form in place.
/// `work` has length ≥ 2n.
///
/// Each step k applies P_k from the left, then from the right (H ← P_k H P_k). The right
/// update of step k needs u = (P_k H) v_k, a product with the whole trailing matrix, so it is
/// deferred and fused into the next step's single pass over the columns: column j gets the
/// pending right update of step k−1, then the left reflector of step k, then contributes
/// v_k[j]·H[:, j] to the next u. One pass over the trailing matrix per step instead of three,
/// with the same floating-point operations (Golub & Van Loan's Algorithm 7.4.2 reordered).
pub(crate) fn reduce(
    h: &mut [f64],
    n: usize,
    ilo: usize,
    ihi: usize,
    tau: &mut [f64],
    work: &mut [f64],
    extent: Extent,
) {
    let (row0, col_end) = match extent {
        Extent::Block => (ilo, ihi + 1),
        Extent::Full => (0, n),
    };
    for t in tau.iter_mut() {
        *t = 0.0;
    }
    if ihi < ilo + 2 {
        return;
    }
    let (mut u_prev, mut u_cur) = work[..2 * n].split_at_mut(n);
    // The step whose right update is pending: its index and τ (its vector is stored in its
    // column, rows k+2..=ihi, with the implicit 1 at row k+1).
    let mut pending: Option<(usize, f64)> = None;
    for k in ilo..ihi - 1 {
        let (done, rest) = h.split_at_mut(k * n);
        let (colk, right) = rest.split_at_mut(n);
        if let Some((kp, tp)) = pending {
            // Column k = kp + 1, where v_kp has its implicit 1.
            for (c, &x) in colk[row0..=ihi].iter_mut().zip(&u_prev[row0..=ihi]) {
                *c -= tp * x;
            }
            debug_assert_eq!(kp + 1, k);
        }
        let (beta, t) = reflector(colk[k + 1], &mut colk[k + 2..=ihi]);
        tau[k] = t;
        let vk = &colk[k + 2..=ihi];
        let ur = &mut u_cur[row0..=ihi];
        ur.fill(0.0);
        for (jj, col) in right[..(col_end - k - 1) * n]
            .chunks_exact_mut(n)
            .enumerate()
        {
            let j = k + 1 + jj;
            if let Some((kp, tp)) = pending
                && j <= ihi
            {
                let s = tp * done[kp * n + j];
                if s != 0.0 {
                    for (c, &x) in col[row0..=ihi].iter_mut().zip(&u_prev[row0..=ihi]) {
                        *c -= s * x;
                    }
                }
            }
            if t == 0.0 {
                continue;
            }
            let tail = &mut col[k + 1..=ihi];
            let w = tail[0] + dot(&tail[1..], vk);
            let s = t * w;
            tail[0] -= s;
            for (c, &v) in tail[1..].iter_mut().zip(vk) {
                *c -= s * v;
            }
            if j <= ihi {
                let coef = if j == k + 1 { 1.0 } else { vk[j - k - 2] };
                if coef != 0.0 {
                    for (x, &c) in ur.iter_mut().zip(&col[row0..=ihi]) {
                        *x += coef * c;
                    }
                }
            }
        }
        colk[k + 1] = beta;
        pending = (t != 0.0).then_some((k, t));
        std::mem::swap(&mut u_prev, &mut u_cur);
    }
    if let Some((kp, tp)) = pending {
        let (done, rest) = h.split_at_mut((kp + 1) * n);
        for (jj, col) in rest[..(ihi - kp) * n].chunks_exact_mut(n).enumerate() {
            let j = kp + 1 + jj;
            let coef = if j == kp + 1 { 1.0 } else { done[kp * n + j] };
            let s = tp * coef;
            if s != 0.0 {
                for (c, &x) in col[row0..=ihi].iter_mut().zip(&u_prev[row0..=ihi]) {
                    *c -= s * x;
                }
            }
        }
    }
}

/// Forms Q = P_ilo ⋯ P_(ihi−2) explicitly in `q` (order n) from the reflectors that
/// [`reduce`] left in `h`, by backward accumulation (Golub & Van Loan §5.1.6).
pub(crate) fn form_q(h: &[f64], n: usize, ilo: usize, ihi: usize, tau: &[f64], q: &mut [f64]) {
    q.fill(0.0);
    for i in 0..n {
        q[i + i * n] = 1.0;
    }
    if ihi < ilo + 2 {
        return;
    }
    for k in (ilo..ihi - 1).rev() {
        let t = tau[k];
        if t == 0.0 {
            continue;
        }
        let colk = &h[k * n..k * n + n];
        // Q[k+1..=ihi, k+1..=ihi] = P_k Q[...]; v = (1, h[k+2..=ihi, k]).
        for j in k + 1..=ihi {
            let col = &mut q[j * n..j * n + n];
            let w = col[k + 1] + dot(&colk[k + 2..=ihi], &col[k + 2..=ihi]);
            let s = t * w;
            col[k + 1] -= s;
            for i in k + 2..=ihi {
                col[i] -= s * colk[i];
            }
        }
    }
}

/// Applies Q to the columns of the column-major block `x` (columns of length n):
/// x ← Q x = P_ilo(⋯(P_(ihi−2) x)).
pub(crate) fn apply_q(h: &[f64], n: usize, ilo: usize, ihi: usize, tau: &[f64], x: &mut [f64]) {
    if ihi < ilo + 2 {
        return;
    }
    for col in x.chunks_exact_mut(n) {
        for k in (ilo..ihi - 1).rev() {
            let t = tau[k];
            if t == 0.0 {
                continue;
            }
            let v = &h[k * n + k + 2..=k * n + ihi];
            let tail = &mut col[k + 1..=ihi];
            let w = tail[0] + dot(&tail[1..], v);
            let s = t * w;
            tail[0] -= s;
            for (a, &b) in tail[1..].iter_mut().zip(v) {
                *a -= s * b;
            }
        }
    }
}

/// Block order from which the eigenvalues-only path reduces with [`reduce_block_blocked`]
/// instead of [`reduce`]. Measured on the satellite's state matrices (`examples/eigen_compare`,
/// one core, quiet machine, µs per `Workspace::eigenvalues`, this crate's reduction →
/// faer's): n = 40: 117 → 138; 60: 338 → 362; 90: 955–973 → 991; 110: 1634 → 1562; 160:
/// 3941 → 3401; 210: 8437–8678 → 7158–7644; 260: 15 750 → 13 270; 300: 23 160 → 21 520.
pub(crate) const BLOCKED_FROM: usize = 100;

/// Reduces the block ilo..=ihi of `h` (order n) to upper Hessenberg form with faer's blocked
/// Householder reduction (`faer::linalg::evd::hessenberg`: panels of reflectors applied to
/// the trailing matrix as matrix products, so most of its flops run at matrix-product speed
/// where [`reduce`] makes matrix-vector passes), for the eigenvalues only. Rows and columns
/// outside the block are not updated (as [`Extent::Block`]); the reflectors are not kept
/// (not for [`form_q`]) and the entries below the block's subdiagonal are set to zero.
pub(crate) fn reduce_block_blocked(h: &mut [f64], n: usize, ilo: usize, ihi: usize) {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd::hessenberg::{hessenberg_in_place, hessenberg_in_place_scratch};
    use faer::linalg::qr::no_pivoting::factor::recommended_block_size;
    if ihi < ilo + 2 {
        return;
    }
    let m = ihi + 1 - ilo;
    let bs = recommended_block_size::<f64>(m - 1, m - 1);
    let mut householder = faer::Mat::<f64>::zeros(bs, m - 1);
    let par = faer::Par::Seq;
    let mut buf = MemBuffer::new(hessenberg_in_place_scratch::<f64>(
        m,
        bs,
        par,
        Default::default(),
    ));
    // The block as an m × m view with the matrix's column stride (its last entry, (ihi,
    // ihi), is within the slice since ihi < n).
    let block =
        faer::MatMut::from_column_major_slice_with_stride_mut(&mut h[ilo + ilo * n..], m, m, n);
    hessenberg_in_place(
        block,
        householder.as_mut(),
        par,
        MemStack::new(&mut buf),
        Default::default(),
    );
    for j in ilo..=ihi {
        if j + 2 <= ihi {
            h[j * n + j + 2..=j * n + ihi].fill(0.0);
        }
    }
}

/// Sets every entry below the subdiagonal to zero (the stored reflectors), leaving H.
pub(crate) fn clear_below_subdiagonal(h: &mut [f64], n: usize) {
    for (j, col) in h.chunks_exact_mut(n).enumerate() {
        if j + 2 < n {
            col[j + 2..].fill(0.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::reduce_block_blocked;

    /// The blocked reduction leaves an upper Hessenberg block, keeps what lies outside the
    /// block, and is an orthogonal similarity of the block: its Frobenius norm and trace are
    /// kept to rounding (‖·‖_F to 1e-13 relative, the trace to 1e-12 ‖A‖_F at n ≈ 110:
    /// O(n ε) growth of a Householder sequence, with margin).
    #[test]
    fn blocked_reduction_is_a_hessenberg_similarity_of_the_block() {
        let n = 113;
        let (ilo, ihi) = (2, 109);
        // A reproducible dense matrix with entries in (−1, 1).
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        };
        let a: Vec<f64> = (0..n * n).map(|_| next()).collect();
        let mut h = a.clone();
        reduce_block_blocked(&mut h, n, ilo, ihi);
        let block = |m: &[f64], i: usize, j: usize| m[i + j * n];
        let (mut fa, mut fh, mut ta, mut th) = (0.0, 0.0, 0.0, 0.0);
        for j in 0..n {
            for i in 0..n {
                let inside = (ilo..=ihi).contains(&i) && (ilo..=ihi).contains(&j);
                if !inside {
                    let (x, y) = (block(&h, i, j), block(&a, i, j));
                    assert_eq!(x.to_bits(), y.to_bits(), "({i}, {j}) outside the block");
                    continue;
                }
                if i > j + 1 {
                    let x = block(&h, i, j);
                    assert_eq!(x.to_bits(), 0, "({i}, {j}) below the subdiagonal: {x}");
                }
                fa += block(&a, i, j).powi(2);
                fh += block(&h, i, j).powi(2);
                if i == j {
                    ta += block(&a, i, j);
                    th += block(&h, i, j);
                }
            }
        }
        assert!(
            (fh.sqrt() - fa.sqrt()).abs() <= 1e-13 * fa.sqrt(),
            "{fh} vs {fa}"
        );
        assert!((th - ta).abs() <= 1e-12 * fa.sqrt(), "trace {th} vs {ta}");
    }
}
