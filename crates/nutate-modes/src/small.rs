//! Tiny dense linear algebra on stack arrays (Gaussian elimination with partial pivoting):
//! the characteristic determinant and the tip stiffness are evaluated tens of times per
//! root, so they avoid general-purpose matrix machinery.

/// Determinant of an N×N matrix by Gaussian elimination with partial pivoting.
pub(crate) fn det<const N: usize>(mut a: [[f64; N]; N]) -> f64 {
    let mut d = 1.0;
    for col in 0..N {
        let mut piv = col;
        for r in col + 1..N {
            if a[r][col].abs() > a[piv][col].abs() {
                piv = r;
            }
        }
        if a[piv][col] == 0.0 {
            return 0.0;
        }
        if piv != col {
            a.swap(piv, col);
            d = -d;
        }
        let p = a[col][col];
        d *= p;
        for r in col + 1..N {
            let f = a[r][col] / p;
            if f != 0.0 {
                for c in col..N {
                    a[r][c] -= f * a[col][c];
                }
            }
        }
    }
    d
}

/// Solves A X = B for K right-hand sides (columns of `b`); `None` if A is singular.
pub(crate) fn solve<const N: usize, const K: usize>(
    mut a: [[f64; N]; N],
    mut b: [[f64; K]; N],
) -> Option<[[f64; K]; N]> {
    for col in 0..N {
        let mut piv = col;
        for r in col + 1..N {
            if a[r][col].abs() > a[piv][col].abs() {
                piv = r;
            }
        }
        if a[piv][col] == 0.0 || !a[piv][col].is_finite() {
            return None;
        }
        a.swap(piv, col);
        b.swap(piv, col);
        let p = a[col][col];
        for r in col + 1..N {
            let f = a[r][col] / p;
            for c in col..N {
                a[r][c] -= f * a[col][c];
            }
            for k in 0..K {
                b[r][k] -= f * b[col][k];
            }
        }
    }
    for col in (0..N).rev() {
        for k in 0..K {
            let mut s = b[col][k];
            for c in col + 1..N {
                s -= a[col][c] * b[c][k];
            }
            b[col][k] = s / a[col][col];
        }
    }
    Some(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn det_and_solve_match_nalgebra() {
        let a = [
            [2.0, -1.0, 0.5, 3.0, 1.0],
            [0.1, 4.0, -2.0, 0.0, 1.5],
            [1.0, 1.0, 1.0, -1.0, 0.0],
            [0.0, 2.0, 0.3, 1.0, -2.0],
            [5.0, 0.0, 1.0, 0.2, 0.7],
        ];
        let m = nalgebra::Matrix5::from_fn(|i, j| a[i][j]);
        assert!((det(a) - m.determinant()).abs() < 1e-12 * m.determinant().abs());
        let b = [[1.0], [2.0], [3.0], [4.0], [5.0]];
        let x = solve(a, b).unwrap();
        let r = m * nalgebra::Vector5::from_fn(|i, _| x[i][0])
            - nalgebra::Vector5::new(1.0, 2.0, 3.0, 4.0, 5.0);
        assert!(r.norm() < 1e-12);
        assert!(solve([[1.0, 2.0], [2.0, 4.0]], [[1.0], [1.0]]).is_none());
    }
}
