//! Matrix–matrix products on blocks of a column-major matrix, for the level-3 updates of
//! aggressive early deflation and of the multishift sweep: a block M of `a` (leading
//! dimension `ld`) is replaced by M·U or Uᵀ·M with U a small square orthogonal matrix.
//! The product goes through nalgebra's `gemm` on strided views (matrixmultiply's kernels)
//! into a scratch buffer, then is copied back; below order 6 plain loops do it.

use nalgebra::{DMatrixView, DMatrixViewMut, Dyn};

type Strided<'a> = DMatrixView<'a, f64, Dyn, Dyn>;

/// The view of rows r0..r0+rows, columns c0..c0+cols of `a` (leading dimension `ld`).
fn block(a: &[f64], ld: usize, r0: usize, c0: usize, rows: usize, cols: usize) -> Strided<'_> {
    let start = r0 + c0 * ld;
    let len = (rows - 1) + (cols - 1) * ld + 1;
    Strided::from_slice_with_strides(&a[start..start + len], rows, cols, 1, ld)
}

fn copy_back(
    a: &mut [f64],
    ld: usize,
    r0: usize,
    c0: usize,
    rows: usize,
    cols: usize,
    src: &[f64],
) {
    for j in 0..cols {
        let dst = &mut a[r0 + (c0 + j) * ld..r0 + (c0 + j) * ld + rows];
        dst.copy_from_slice(&src[j * rows..(j + 1) * rows]);
    }
}

/// nalgebra hands products with a dimension ≤ 5 to its own loops, which assume unit row
/// strides (wrong for the transposed view); those sizes are done here.
const GEMM_MIN: usize = 5;

fn fit(tmp: &mut Vec<f64>, len: usize) {
    if tmp.len() < len {
        tmp.resize(len, 0.0);
    }
}

/// M ← M·U for M = a[r0..r0+rows, c0..c0+k], U of order k (column-major, leading
/// dimension `ldu`).
pub(crate) fn mul_right(
    a: &mut [f64],
    ld: usize,
    r0: usize,
    c0: usize,
    rows: usize,
    k: usize,
    u: &[f64],
    ldu: usize,
    tmp: &mut Vec<f64>,
) {
    if rows == 0 || k == 0 {
        return;
    }
    fit(tmp, rows * k);
    if rows <= GEMM_MIN || k <= GEMM_MIN {
        for j in 0..k {
            let out = &mut tmp[j * rows..(j + 1) * rows];
            out.fill(0.0);
            for p in 0..k {
                let f = u[p + j * ldu];
                let col = &a[r0 + (c0 + p) * ld..r0 + (c0 + p) * ld + rows];
                for (o, &x) in out.iter_mut().zip(col) {
                    *o += x * f;
                }
            }
        }
    } else {
        let m = block(a, ld, r0, c0, rows, k);
        let uv = block(u, ldu, 0, 0, k, k);
        let mut out = DMatrixViewMut::from_slice(&mut tmp[..rows * k], rows, k);
        out.gemm(1.0, &m, &uv, 0.0);
    }
    copy_back(a, ld, r0, c0, rows, k, tmp);
}

/// M ← Uᵀ·M for M = a[r0..r0+k, c0..c0+cols], U of order k (leading dimension `ldu`).
pub(crate) fn mul_left_transposed(
    a: &mut [f64],
    ld: usize,
    r0: usize,
    c0: usize,
    k: usize,
    cols: usize,
    u: &[f64],
    ldu: usize,
    tmp: &mut Vec<f64>,
) {
    if cols == 0 || k == 0 {
        return;
    }
    fit(tmp, k * cols);
    if k <= GEMM_MIN || cols <= GEMM_MIN {
        for j in 0..cols {
            let col = &a[r0 + (c0 + j) * ld..r0 + (c0 + j) * ld + k];
            for i in 0..k {
                tmp[i + j * k] = crate::householder::dot(&u[i * ldu..i * ldu + k], col);
            }
        }
    } else {
        let m = block(a, ld, r0, c0, k, cols);
        // Uᵀ as a view: element (i, j) is u[j + i ldu].
        let len = (k - 1) * ldu + k;
        let ut = Strided::from_slice_with_strides(&u[..len], k, k, ldu, 1);
        let mut out = DMatrixViewMut::from_slice(&mut tmp[..k * cols], k, cols);
        out.gemm(1.0, &ut, &m, 0.0);
    }
    copy_back(a, ld, r0, c0, k, cols, tmp);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn block_products_match_the_definition() {
        let (ld, n) = (9, 9);
        let a: Vec<f64> = (0..ld * n).map(|k| ((k * 37 % 11) as f64) - 5.0).collect();
        let k = 7;
        let u: Vec<f64> = (0..k * k)
            .map(|i| ((i * 13 % 7) as f64) * 0.5 - 1.0)
            .collect();
        let mut tmp = Vec::new();
        // Right: rows 1..3, columns 2..9.
        let mut r = a.clone();
        mul_right(&mut r, ld, 1, 2, 2, k, &u, k, &mut tmp);
        let mut l = a.clone();
        mul_left_transposed(&mut l, ld, 2, 1, k, 3, &u, k, &mut tmp);
        for i in 0..ld {
            for j in 0..n {
                let right = if (1..3).contains(&i) && (2..9).contains(&j) {
                    (0..k)
                        .map(|p| a[i + (2 + p) * ld] * u[p + (j - 2) * k])
                        .sum()
                } else {
                    a[i + j * ld]
                };
                let left = if (2..9).contains(&i) && (1..4).contains(&j) {
                    (0..k).map(|p| u[p + (i - 2) * k] * a[2 + p + j * ld]).sum()
                } else {
                    a[i + j * ld]
                };
                assert!((r[i + j * ld] - right).abs() < 1e-12, "right ({i}, {j})");
                assert!((l[i + j * ld] - left).abs() < 1e-12, "left ({i}, {j})");
            }
        }
    }
}
