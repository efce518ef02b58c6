//! Shared strategies and helpers.

use nalgebra::Matrix3;
use nutate_kinematics::EulerSequence;
use proptest::prelude::*;

/// Proptest configuration: modest case count (the suite must stay fast).
pub fn config() -> ProptestConfig {
    ProptestConfig::with_cases(128)
}

/// Any of the twelve sequences.
pub fn sequence() -> impl Strategy<Value = EulerSequence> {
    (0..12usize).prop_map(|i| EulerSequence::ALL[i])
}

/// Angles anywhere in (−2π, 2π), rad.
pub fn any_angles() -> impl Strategy<Value = [f64; 3]> {
    let a = -6.3..6.3f64;
    [a.clone(), a.clone(), a]
}

/// Rates in [−1, 1] rad/s.
pub fn rates() -> impl Strategy<Value = [f64; 3]> {
    let r = -1.0..1.0f64;
    [r.clone(), r.clone(), r]
}

/// Largest absolute entry of `a − b`.
pub fn max_diff(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    (a - b).amax()
}

/// `a − b` wrapped to (−π, π], rad.
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(core::f64::consts::TAU);
    if d > core::f64::consts::PI {
        d - core::f64::consts::TAU
    } else {
        d
    }
}

/// A uniformly spread unit quaternion from four normal-ish components (rejecting tiny norms).
pub fn unit_quaternion() -> impl Strategy<Value = nalgebra::UnitQuaternion<f64>> {
    let c = -1.0..1.0f64;
    [c.clone(), c.clone(), c.clone(), c]
        .prop_filter("norm bounded away from 0", |v| {
            v.iter().map(|x| x * x).sum::<f64>() > 0.01
        })
        .prop_map(|v| {
            nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
                v[0], v[1], v[2], v[3],
            ))
        })
}
