//! The complex vector operations of eigenvalue tracking (n ≈ 10–300): normalization, a real
//! matrix times a complex vector, and the Hermitian inner product. The factorizations come
//! from [`nutate_eigen::ComplexLu`].

use crate::error::StabilityError;
use nalgebra::DMatrix;
use nutate_eigen::{C64, EigenError};

/// Normalizes a complex vector to unit 2-norm.
///
/// # Errors
/// [`StabilityError::Eigen`] ([`EigenError::Unnormalizable`]) for a zero or non-finite
/// vector.
pub(crate) fn normalize(v: &mut [C64]) -> Result<(), StabilityError> {
    let norm = v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
    if !(norm.is_finite() && norm > 0.0) {
        return Err(EigenError::Unnormalizable { norm }.into());
    }
    for x in v.iter_mut() {
        *x /= norm;
    }
    Ok(())
}

/// A·v for real A and complex v.
#[must_use]
pub(crate) fn mat_vec(a: &DMatrix<f64>, v: &[C64]) -> Vec<C64> {
    let mut out = vec![C64::new(0.0, 0.0); a.nrows()];
    mat_vec_into(a, v, &mut out);
    out
}

/// A·v for real A and complex v into `out` (length `a.nrows()`): each entry the sum over
/// j = 0, 1, … of v_j a_ij from zero, in that order (the same roundings as a `sum()` of the
/// terms), read along the row of the column-major storage without bounds checks per term.
pub(crate) fn mat_vec_into(a: &DMatrix<f64>, v: &[C64], out: &mut [C64]) {
    let n = a.nrows();
    let s = a.as_slice();
    for (i, o) in out.iter_mut().enumerate().take(n) {
        *o = s[i..]
            .iter()
            .step_by(n.max(1))
            .zip(v)
            .fold(C64::new(0.0, 0.0), |acc, (&x, &vj)| acc + vj * x);
    }
}

/// Hermitian inner product wᴴ v.
#[must_use]
pub(crate) fn dot_h(w: &[C64], v: &[C64]) -> C64 {
    w.iter().zip(v).map(|(a, b)| a.conj() * b).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_zero_vector_cannot_be_normalized() {
        let mut v = vec![C64::new(0.0, 0.0); 3];
        assert!(matches!(
            normalize(&mut v),
            Err(StabilityError::Eigen(EigenError::Unnormalizable { .. }))
        ));
        let mut w = vec![C64::new(3.0, 0.0), C64::new(0.0, 4.0)];
        normalize(&mut w).unwrap();
        assert!((dot_h(&w, &w).re - 1.0).abs() < 1e-15);
    }

    #[test]
    fn mat_vec_is_the_indexed_sum_bit_for_bit() {
        // A non-square matrix with entries of mixed scales: each entry of A·v must be the
        // `sum()` of v_j a_ij over j in order, as the tracking loop computed it before.
        let a = DMatrix::from_fn(4, 3, |i, j| {
            (1.0 + i as f64).powi(3) * (0.3 - j as f64) * 10f64.powi(i as i32 - 2 * j as i32)
        });
        let v = [
            C64::new(0.7, -1e-3),
            C64::new(-2.0, 3.5e4),
            C64::new(1e-9, 0.25),
        ];
        let out = mat_vec(&a, &v);
        for (i, o) in out.iter().enumerate() {
            let expected: C64 = (0..3).map(|j| v[j] * a[(i, j)]).sum();
            assert_eq!(o.re.to_bits(), expected.re.to_bits(), "row {i}");
            assert_eq!(o.im.to_bits(), expected.im.to_bits(), "row {i}");
        }
    }
}
