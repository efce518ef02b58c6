//! Quaternions: conventions, round trips with DCMs and Euler angles, composition, bad input.

use crate::common::{any_angles, config, max_diff, sequence, unit_quaternion};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use nutate_kinematics::{
    KinematicsError, compose_quaternions, dcm_from_quaternion, quaternion_from_dcm, rot1, rot2,
    rot3, unit_quaternion as validate_quaternion,
};
use proptest::prelude::*;

#[test]
fn axis_angle_quaternion_is_elementary_frame_rotation() {
    let t = 0.83_f64;
    let cases = [
        (Vector3::x_axis(), rot1(&t)),
        (Vector3::y_axis(), rot2(&t)),
        (Vector3::z_axis(), rot3(&t)),
    ];
    for (axis, c) in cases {
        let q = UnitQuaternion::from_axis_angle(&axis, t);
        assert!(max_diff(&dcm_from_quaternion(&q), &c) < 1e-15);
    }
}

#[test]
fn non_unit_quaternions_are_rejected_with_norm() {
    match validate_quaternion(&Quaternion::new(1.0, 0.1, 0.0, 0.0)) {
        Err(KinematicsError::NonUnitQuaternion { norm, .. }) => {
            assert!((norm - 1.01_f64.sqrt()).abs() < 1e-15);
        }
        other => panic!("expected NonUnitQuaternion, got {other:?}"),
    }
    assert!(matches!(
        validate_quaternion(&Quaternion::new(f64::NAN, 0.0, 0.0, 0.0)),
        Err(KinematicsError::NonFinite { .. })
    ));
    // Within tolerance: accepted and renormalised.
    let q = validate_quaternion(&Quaternion::new(0.6, 0.8 + 1e-11, 0.0, 0.0)).unwrap();
    assert!((q.norm() - 1.0).abs() < 1e-15);
}

proptest! {
    #![proptest_config(config())]

    /// Half-turns (scalar part 0, where trace-based conversions lose accuracy) and rotations
    /// within 1e-6 rad of them still round-trip to round-off.
    #[test]
    fn half_turn_round_trip(axis in proptest::array::uniform3(-1.0..1.0f64), d in -1e-6..1e-6f64) {
        let v = Vector3::from(axis);
        prop_assume!(v.norm() > 0.1);
        let q = UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_normalize(v), core::f64::consts::PI + d);
        let c = dcm_from_quaternion(&q);
        let back = quaternion_from_dcm(&c).unwrap();
        prop_assert!(max_diff(&dcm_from_quaternion(&back), &c) < 1e-14);
    }
}

proptest! {
    #![proptest_config(config())]

    /// DCM → quaternion → DCM, and quaternion → DCM → quaternion (up to sign).
    #[test]
    fn quaternion_dcm_round_trip(r in unit_quaternion()) {
        let c = dcm_from_quaternion(&r);
        let q = quaternion_from_dcm(&c).unwrap();
        prop_assert!(q.w >= 0.0);
        prop_assert!(max_diff(&dcm_from_quaternion(&q), &c) < 1e-14);
        let same = (q.coords - r.coords).amax().min((q.coords + r.coords).amax());
        prop_assert!(same < 1e-14);
    }

    /// The Euler-sequence quaternion has the Euler-sequence DCM, and angles come back from it.
    #[test]
    fn euler_quaternion_matches_dcm(s in sequence(), a in any_angles()) {
        let q = s.quaternion(&a).unwrap();
        prop_assert!(max_diff(&dcm_from_quaternion(&q), &s.dcm(&a).unwrap()) < 1e-14);
        let d = s.angles_from_quaternion(&q).unwrap();
        prop_assert!(max_diff(&s.dcm(&d.angles).unwrap(), &s.dcm(&a).unwrap()) < 1e-13);
    }

    /// Quaternion composition matches the DCM product C_CA = C_CB C_BA.
    #[test]
    fn quaternion_composition_is_dcm_product(q_ba in unit_quaternion(), q_cb in unit_quaternion()) {
        let q_ca = compose_quaternions(&q_cb, &q_ba);
        let c_ca = dcm_from_quaternion(&q_cb) * dcm_from_quaternion(&q_ba);
        prop_assert!(max_diff(&dcm_from_quaternion(&q_ca), &c_ca) < 1e-14);
    }
}
