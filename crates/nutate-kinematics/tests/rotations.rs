//! DCMs of all twelve sequences: orthonormality, elementary rotations, composition.

use crate::common::{any_angles, config, max_diff, sequence};
use approx::assert_relative_eq;
use nalgebra::{Matrix3, Vector3};
use nutate_kinematics::{Axis, EulerSequence, compose, frame_rotation, rot1, rot2, rot3, skew};
use proptest::prelude::*;

#[test]
fn elementary_rotation_is_passive() {
    // Rotating the frame by +90° about 3 makes the old axis 1 appear as −2 in the new frame
    // ... and old axis 2 as +1: v_B = C_BA v_A with b1 = a2.
    let c = rot3(&core::f64::consts::FRAC_PI_2);
    let v = c * Vector3::new(0.0, 1.0, 0.0);
    assert_relative_eq!(v, Vector3::new(1.0, 0.0, 0.0), epsilon = 1e-15);
    let c = rot1(&core::f64::consts::FRAC_PI_2);
    assert_relative_eq!(c * Vector3::z(), Vector3::y(), epsilon = 1e-15);
    let c = rot2(&core::f64::consts::FRAC_PI_2);
    assert_relative_eq!(c * Vector3::x(), Vector3::z(), epsilon = 1e-15);
}

#[test]
fn paper_321_matches_textbook_matrix() {
    // Closed form of C = R1(φ) R2(θ) R3(ψ) (e.g. Hughes, Spacecraft Attitude Dynamics).
    let (psi, theta, phi) = (0.3_f64, -0.4_f64, 1.1_f64);
    let (sp, cp) = psi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sf, cf) = phi.sin_cos();
    let expected = Matrix3::new(
        ct * cp,
        ct * sp,
        -st,
        sf * st * cp - cf * sp,
        sf * st * sp + cf * cp,
        sf * ct,
        cf * st * cp + sf * sp,
        cf * st * sp - sf * cp,
        cf * ct,
    );
    let c = EulerSequence::S321.dcm(&[psi, theta, phi]).unwrap();
    assert!(max_diff(&c, &expected) < 1e-15);
}

#[test]
fn skew_is_cross_product() {
    let a = Vector3::new(0.3, -1.2, 2.0);
    let b = Vector3::new(-0.7, 0.1, 0.4);
    assert_relative_eq!(skew(&a) * b, a.cross(&b), epsilon = 1e-15);
}

#[test]
fn non_finite_angle_is_rejected() {
    let err = EulerSequence::S313.dcm(&[0.0, f64::NAN, 0.0]).unwrap_err();
    assert!(matches!(
        err,
        nutate_kinematics::KinematicsError::NonFinite { index: 1, .. }
    ));
    assert!(EulerSequence::S123.dcm(&[f64::INFINITY, 0.0, 0.0]).is_err());
}

#[test]
fn sequence_names_round_trip() {
    for q in EulerSequence::ALL {
        let s = q.to_string();
        assert_eq!(s.parse::<EulerSequence>().unwrap(), q);
        assert_eq!(q.is_proper(), q.axes()[0] == q.axes()[2]);
    }
    assert_eq!(
        EulerSequence::ALL.iter().filter(|q| q.is_proper()).count(),
        6
    );
    assert!("3-3-1".parse::<EulerSequence>().is_err());
}

proptest! {
    #![proptest_config(config())]

    /// CᵀC = I and det C = +1 for every sequence (entries are O(1), products of three
    /// rotations accumulate a few ulps: 1e-14 is ample and still catches any sign error).
    #[test]
    fn dcm_is_proper_orthonormal(q in sequence(), a in any_angles()) {
        let c = q.dcm(&a).unwrap();
        prop_assert!(max_diff(&(c.transpose() * c), &Matrix3::identity()) < 1e-14);
        prop_assert!((c.determinant() - 1.0).abs() < 1e-14);
    }

    /// The sequence DCM equals the product of its elementary rotations, applied in order.
    #[test]
    fn dcm_is_product_of_elementary_rotations(q in sequence(), a in any_angles()) {
        let [a1, a2, a3] = q.axes();
        let step1 = frame_rotation(a1, &a[0]);
        let step2 = compose(&frame_rotation(a2, &a[1]), &step1);
        let step3 = compose(&frame_rotation(a3, &a[2]), &step2);
        prop_assert!(max_diff(&q.dcm(&a).unwrap(), &step3) < 1e-15);
    }

    /// Composition equals the matrix product, and rotation by +θ then −θ about one axis is I.
    #[test]
    fn composition_is_matrix_product(q in sequence(), a in any_angles(), b in any_angles()) {
        let ca = q.dcm(&a).unwrap();
        let cb = q.dcm(&b).unwrap();
        prop_assert!(max_diff(&compose(&cb, &ca), &(cb * ca)) < 1e-15);
        for axis in [Axis::One, Axis::Two, Axis::Three] {
            let back = compose(&frame_rotation(axis, &-a[0]), &frame_rotation(axis, &a[0]));
            prop_assert!(max_diff(&back, &Matrix3::identity()) < 1e-15);
        }
    }
}
