//! The kinematic matrix: ω = K(θ) θ̇ against finite differences (f64) and dual numbers, and
//! its inverse.

use crate::common::{any_angles, config, max_diff, rates, sequence};
use nalgebra::{Matrix3, Vector3};
use nutate_kinematics::{Dual, EulerSequence, KinematicsError, skew};
use proptest::prelude::*;

/// Central-difference step, rad·s/rad (time step for θ(t) = θ0 + θ̇ t).
const H: f64 = 1e-5;

/// Tolerance for a central difference of the DCM along θ(t) = θ0 + θ̇ t.
///
/// Truncation error ≤ h²/6 · max|C'''|. Each time derivative of the product of three
/// rotations brings at most a factor |θ̇1| + |θ̇2| + |θ̇3| ≤ 3 (rates in [−1, 1] rad/s, each
/// factor has unit spectral norm), so |C'''| ≤ 27 and the truncation error ≤ 4.5e-10.
/// Round-off adds ~1e-16/h = 1e-11. 1e-9 bounds the sum.
const FD_TOL: f64 = 1e-9;

fn along(a: &[f64; 3], r: &[f64; 3], t: f64) -> [f64; 3] {
    [a[0] + r[0] * t, a[1] + r[1] * t, a[2] + r[2] * t]
}

fn central_difference(q: EulerSequence, a: &[f64; 3], r: &[f64; 3]) -> Matrix3<f64> {
    let plus = q.dcm(&along(a, r, H)).unwrap();
    let minus = q.dcm(&along(a, r, -H)).unwrap();
    (plus - minus) / (2.0 * H)
}

/// Ċ = −[ω×] C.
fn dcm_rate_from_omega(q: EulerSequence, a: &[f64; 3], omega: &Vector3<f64>) -> Matrix3<f64> {
    -skew(omega) * q.dcm(a).unwrap()
}

#[test]
fn single_axis_rates_give_axis_angular_velocity() {
    // With only θ3 changing, ω is θ̇3 along the last axis, whatever the angles.
    for q in EulerSequence::ALL {
        let w = q
            .angular_velocity(&[0.4, 0.7, -1.3], &[0.0, 0.0, 2.0])
            .unwrap();
        let mut e = Vector3::zeros();
        e[q.axes()[2].index()] = 2.0;
        assert!((w - e).amax() < 1e-15, "{q}");
    }
}

#[test]
fn rates_at_gimbal_lock_are_a_typed_error() {
    let w = Vector3::new(0.1, 0.2, 0.3);
    let tb = EulerSequence::S321.euler_rates(&[0.2, core::f64::consts::FRAC_PI_2, 0.1], &w);
    assert!(matches!(
        tb,
        Err(KinematicsError::SingularKinematicMatrix { .. })
    ));
    let pe = EulerSequence::S313.euler_rates(&[0.2, 0.0, 0.1], &w);
    assert!(matches!(
        pe,
        Err(KinematicsError::SingularKinematicMatrix { .. })
    ));
    let nan = EulerSequence::S313.euler_rates(&[0.2, 1.0, 0.1], &Vector3::new(f64::NAN, 0.0, 0.0));
    assert!(matches!(nan, Err(KinematicsError::NonFinite { .. })));
}

proptest! {
    #![proptest_config(config())]

    /// Ċ from a central difference equals −[ω×]C with ω = K θ̇ (tolerance argued at FD_TOL).
    #[test]
    fn kinematic_matrix_matches_finite_difference(q in sequence(), a in any_angles(), r in rates()) {
        let omega = q.angular_velocity(&a, &r).unwrap();
        let err = max_diff(&central_difference(q, &a, &r), &dcm_rate_from_omega(q, &a, &omega));
        prop_assert!(err < FD_TOL, "{q}: {err}");
    }

    /// The same generic DCM code on dual numbers gives Ċ exactly: its derivative part equals
    /// the central difference (within FD_TOL) and −[ω×]C to round-off.
    #[test]
    fn dual_dcm_derivative_is_the_dcm_rate(q in sequence(), a in any_angles(), r in rates()) {
        let seeded = [0, 1, 2].map(|i| Dual::new(a[i], r[i]));
        let c = q.dcm(&seeded).unwrap();
        let re = c.map(|d| d.re);
        let eps = c.map(|d| d.eps);
        prop_assert!(max_diff(&re, &q.dcm(&a).unwrap()) < 1e-15);
        prop_assert!(max_diff(&eps, &central_difference(q, &a, &r)) < FD_TOL);
        let omega = q.angular_velocity(&a, &r).unwrap();
        // Exact identity, products of O(1) terms with |ω| ≤ 3: a few ulps of 3.
        prop_assert!(max_diff(&eps, &dcm_rate_from_omega(q, &a, &omega)) < 1e-14);
    }

    /// θ̇ = K⁻¹(K θ̇) away from gimbal lock.
    #[test]
    fn euler_rates_invert_angular_velocity(q in sequence(), a in any_angles(), r in rates()) {
        let det = q.kinematic_matrix(&a).unwrap().determinant().abs();
        prop_assume!(det > 0.05);
        let omega = q.angular_velocity(&a, &r).unwrap();
        let back = q.euler_rates(&a, &omega).unwrap();
        // Condition number of K is ≲ 2/|det K| ≤ 40 here; |θ̇| ≤ 1: error ≲ 40 · 1e-16 · few.
        for i in 0..3 {
            prop_assert!((back[i] - r[i]).abs() < 1e-12);
        }
        // |det K| is |cos θ2| (Tait-Bryan) or |sin θ2| (proper Euler).
        let expected = if q.is_proper() { a[1].sin().abs() } else { a[1].cos().abs() };
        prop_assert!((det - expected).abs() < 1e-14);
    }
}
