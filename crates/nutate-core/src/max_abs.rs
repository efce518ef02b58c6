//! The largest magnitude of a list of numbers, in a form the compiler vectorizes.

/// The largest |x| over `values`, 0 for an empty slice: the same number as nalgebra's
/// `Matrix::amax` over the same entries in storage order, which scans one entry at a time
/// through the matrix iterator with `acc = if acc >= |x| { acc } else { |x| }`.
///
/// Without NaN that is the exact maximum, which no order of comparison can change: four
/// running maxima are kept instead of one, and the compiler vectorizes them. A NaN makes the
/// sequential result depend on its position (the scan restarts after it), so a list with one
/// is scanned again in order, exactly as nalgebra does.
///
/// ```
/// use nutate_core::max_abs;
/// assert_eq!(max_abs(&[1.0, -3.5, 2.0, -0.0]), 3.5);
/// assert_eq!(max_abs(&[]), 0.0);
/// assert_eq!(max_abs(&[5.0, f64::NAN, 1.0]), 1.0); // as nalgebra's amax
/// ```
#[must_use]
pub fn max_abs(values: &[f64]) -> f64 {
    let Some(first) = values.first() else {
        return 0.0;
    };
    let ge = |a: f64, b: f64| if a >= b { a } else { b };
    let mut acc = [first.abs(); 4];
    let mut nan = first.is_nan();
    let mut chunks = values[1..].chunks_exact(4);
    for c in &mut chunks {
        for (a, x) in acc.iter_mut().zip(c) {
            nan |= x.is_nan();
            *a = ge(*a, x.abs());
        }
    }
    for (a, x) in acc.iter_mut().zip(chunks.remainder()) {
        nan |= x.is_nan();
        *a = ge(*a, x.abs());
    }
    if nan {
        return values[1..].iter().fold(first.abs(), |a, x| ge(a, x.abs()));
    }
    ge(ge(acc[0], acc[1]), ge(acc[2], acc[3]))
}

#[cfg(test)]
mod tests {
    use super::max_abs;
    use nalgebra::DVector;
    use proptest::prelude::*;

    fn entry() -> impl Strategy<Value = f64> {
        prop_oneof![
            8 => -1e3..1e3f64,
            1 => Just(f64::NAN),
            1 => Just(-0.0),
            1 => Just(0.0),
            1 => Just(f64::NEG_INFINITY),
        ]
    }

    proptest! {
        /// Bit for bit nalgebra's sequential `amax`, on lists with NaN, ±0 and infinities.
        #[test]
        fn equals_nalgebra_amax(v in proptest::collection::vec(entry(), 0..40)) {
            let seq = DVector::from_vec(v.clone()).amax();
            let ours = max_abs(&v);
            prop_assert!(seq.to_bits() == ours.to_bits(), "{ours} against {seq} for {v:?}");
        }
    }

    #[test]
    fn all_nan_is_nan() {
        assert!(max_abs(&[f64::NAN; 6]).is_nan());
    }
}
