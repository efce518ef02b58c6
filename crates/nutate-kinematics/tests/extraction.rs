//! Euler angles from a DCM: round trips for all twelve sequences, gimbal lock, bad input.

use crate::common::{angle_diff, config, max_diff, sequence, unit_quaternion};
use core::f64::consts::{FRAC_PI_2, PI};
use nalgebra::Matrix3;
use nutate_kinematics::{EulerSequence, GimbalState, KinematicsError, dcm_from_quaternion};
use proptest::prelude::*;

/// Middle angle at the lock: ±π/2 (Tait-Bryan), 0 or π (proper).
fn lock_angle(q: EulerSequence, upper: bool) -> f64 {
    match (q.is_proper(), upper) {
        (false, true) => FRAC_PI_2,
        (false, false) => -FRAC_PI_2,
        (true, true) => PI,
        (true, false) => 0.0,
    }
}

/// A middle angle at least 0.05 rad from the lock, inside the returned range.
fn regular_middle(q: EulerSequence, u: f64) -> f64 {
    if q.is_proper() {
        0.05 + u * (PI - 0.1)
    } else {
        -FRAC_PI_2 + 0.05 + u * (PI - 0.1)
    }
}

proptest! {
    #![proptest_config(config())]

    /// Angles → DCM → angles returns the same angles (θ1, θ3 modulo 2π) away from the lock.
    /// θ1 and θ3 have condition ~1/|cos θ2| ≤ 20 here, so 1e-12 is far above round-off.
    #[test]
    fn euler_round_trip_away_from_lock(
        q in sequence(), a1 in -3.1..3.1f64, u in 0.0..1.0f64, a3 in -3.1..3.1f64,
    ) {
        let a = [a1, regular_middle(q, u), a3];
        let d = q.angles_from_dcm(&q.dcm(&a).unwrap()).unwrap();
        prop_assert_eq!(d.gimbal, GimbalState::Regular);
        prop_assert!((d.angles[1] - a[1]).abs() < 1e-12);
        prop_assert!(angle_diff(d.angles[0], a[0]).abs() < 1e-12);
        prop_assert!(angle_diff(d.angles[2], a[2]).abs() < 1e-12);
    }

    /// At the lock the result is defined: flagged, θ3 = 0, and its DCM equals the input.
    #[test]
    fn euler_at_lock_is_defined(
        q in sequence(), a1 in -3.1..3.1f64, upper in any::<bool>(), a3 in -3.1..3.1f64,
    ) {
        let c = q.dcm(&[a1, lock_angle(q, upper), a3]).unwrap();
        let d = q.angles_from_dcm(&c).unwrap();
        prop_assert_eq!(d.gimbal, GimbalState::Locked);
        prop_assert!(d.angles[2] == 0.0, "θ3 = {}", d.angles[2]);
        prop_assert!(max_diff(&q.dcm(&d.angles).unwrap(), &c) < 1e-14);
        // The combination θ1 ± θ3 is what the lock preserves.
        prop_assert!((d.angles[1] - lock_angle(q, upper)).abs() < 1e-14);
    }

    /// Just outside the lock tolerance (|cos θ2| ~ 1e-11..1e-6) the regular branch still
    /// rebuilds the input to round-off: θ3 is fitted to the returned θ1.
    #[test]
    fn euler_near_lock_rebuilds_input(
        q in sequence(), a1 in -3.1..3.1f64, log_gap in -11.0..-6.0f64, a3 in -3.1..3.1f64,
    ) {
        let gap = 10f64.powf(log_gap);
        let c = q.dcm(&[a1, lock_angle(q, true) - gap, a3]).unwrap();
        let d = q.angles_from_dcm(&c).unwrap();
        prop_assert!(max_diff(&q.dcm(&d.angles).unwrap(), &c) < 1e-13);
    }

    /// Any rotation (random quaternion) decomposes in every sequence and rebuilds exactly.
    #[test]
    fn any_dcm_rebuilds_in_every_sequence(q in sequence(), r in unit_quaternion()) {
        let c = dcm_from_quaternion(&r);
        let d = q.angles_from_dcm(&c).unwrap();
        prop_assert!(max_diff(&q.dcm(&d.angles).unwrap(), &c) < 1e-13);
        let (lo, hi) = if q.is_proper() { (0.0, PI) } else { (-FRAC_PI_2, FRAC_PI_2) };
        prop_assert!(d.angles[1] >= lo && d.angles[1] <= hi);
    }
}

#[test]
fn non_orthonormal_matrices_are_rejected() {
    let scaled = Matrix3::identity() * 1.001;
    assert!(matches!(
        EulerSequence::S321.angles_from_dcm(&scaled),
        Err(KinematicsError::NonOrthonormal { .. })
    ));
    // A reflection is orthogonal but has det −1.
    let reflection = Matrix3::from_diagonal(&nalgebra::Vector3::new(1.0, 1.0, -1.0));
    match EulerSequence::S313.angles_from_dcm(&reflection) {
        Err(KinematicsError::NonOrthonormal { determinant, .. }) => {
            assert!((determinant + 1.0).abs() < 1e-15);
        }
        other => panic!("expected NonOrthonormal, got {other:?}"),
    }
    let mut nan = Matrix3::identity();
    nan[(0, 1)] = f64::NAN;
    assert!(EulerSequence::S123.angles_from_dcm(&nan).is_err());
}
