//! Inertia tensors and mass properties: closed forms against quadrature (with convergence),
//! parallel-axis theorem, rotation invariants, principal axes, composites, bad input.

use crate::common::{config, unit_quaternion};
use core::f64::consts::TAU;
use nalgebra::{Matrix3, Vector3};
use nutate_kinematics::{InertiaTensor, KinematicsError, MassProperties, dcm_from_quaternion};
use proptest::prelude::*;

/// Largest entry of `a − b` relative to the trace of `b`.
fn rel_diff(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    (a - b).amax() / b.trace().abs().max(f64::MIN_POSITIVE)
}

/// Midpoint-rule point-mass model of a homogeneous cylinder: `n` radial and axial cells and 8
/// angular points (uniform angular sums are exact for the degree-2 trigonometric integrands).
fn cylinder_by_quadrature(mass: f64, a: f64, h: f64, n: usize) -> MassProperties {
    let mut parts = Vec::with_capacity(n * n * 8);
    let weight_total: f64 =
        (0..n).map(|i| (i as f64 + 0.5) / n as f64).sum::<f64>() * (8 * n) as f64;
    for i in 0..n {
        let r = a * (i as f64 + 0.5) / n as f64;
        let w = (i as f64 + 0.5) / n as f64; // area element ∝ r
        for j in 0..8 {
            let t = TAU * j as f64 / 8.0;
            for k in 0..n {
                let z = h * ((k as f64 + 0.5) / n as f64 - 0.5);
                let p = Vector3::new(r * t.cos(), r * t.sin(), z);
                parts.push(MassProperties::point_mass(mass * w / weight_total, p).unwrap());
            }
        }
    }
    MassProperties::composite(&parts).unwrap()
}

#[test]
fn cylinder_closed_form_matches_quadrature_with_second_order_convergence() {
    let (m, a, h) = (476.3, 1.372, 1.676);
    let exact = MassProperties::solid_cylinder(m, a, h).unwrap();
    let i = exact.inertia.matrix();
    assert!((i[(2, 2)] - m * a * a / 2.0).abs() < 1e-12 * i[(2, 2)]);
    assert!((i[(0, 0)] - m * (3.0 * a * a + h * h) / 12.0).abs() < 1e-12 * i[(0, 0)]);
    let err = |n| rel_diff(cylinder_by_quadrature(m, a, h, n).inertia.matrix(), i);
    let (coarse, fine) = (err(20), err(40));
    eprintln!("cylinder quadrature: rel. error n=20 {coarse:.3e}, n=40 {fine:.3e}");
    // Midpoint rule: error ∝ 1/n², so halving the cell size divides it by ~4.
    assert!(coarse < 1e-3, "coarse {coarse}");
    let ratio = coarse / fine;
    assert!((3.5..4.5).contains(&ratio), "ratio {ratio}");
}

#[test]
fn solid_sphere_is_a_sum_of_shells() {
    // Concentric thin shells with mass ∝ r² dr (midpoint rule), converging as 1/n².
    let (m, r) = (53.3, 0.244);
    let exact = MassProperties::solid_sphere(m, r).unwrap().inertia.matrix()[(0, 0)];
    assert!((exact - 0.4 * m * r * r).abs() < 1e-15);
    let by_shells = |n: usize| {
        let w: Vec<f64> = (0..n)
            .map(|i| ((i as f64 + 0.5) / n as f64).powi(2))
            .collect();
        let total: f64 = w.iter().sum();
        let shells: Vec<_> = (0..n)
            .map(|i| {
                let ri = r * (i as f64 + 0.5) / n as f64;
                MassProperties::hollow_sphere(m * w[i] / total, ri).unwrap()
            })
            .collect();
        let i0 = MassProperties::composite(&shells).unwrap().inertia.matrix()[(0, 0)];
        (i0 - exact).abs() / exact
    };
    let (coarse, fine) = (by_shells(50), by_shells(100));
    eprintln!("sphere from shells: rel. error n=50 {coarse:.3e}, n=100 {fine:.3e}");
    assert!(coarse < 1e-3);
    assert!((3.5..4.5).contains(&(coarse / fine)), "{coarse} {fine}");
}

#[test]
fn degenerate_solids_are_limits() {
    let (m, l, b) = (3.549, 5.547, 1.829);
    let rod = MassProperties::thin_rod(m, l).unwrap();
    let thin_cyl = MassProperties::solid_cylinder(m, 0.0, l).unwrap();
    assert!(rel_diff(rod.inertia.matrix(), thin_cyl.inertia.matrix()) < 1e-15);
    assert!(rod.inertia.require_positive_definite().is_err());
    let plate = MassProperties::thin_plate(m, l, b).unwrap();
    let pi = plate.inertia.matrix();
    // Perpendicular-axis theorem: I3 = I1 + I2 for a lamina (triangle inequality with equality).
    assert!((pi[(2, 2)] - pi[(0, 0)] - pi[(1, 1)]).abs() < 1e-14 * pi[(2, 2)]);
    assert!((pi[(0, 0)] - m * b * b / 12.0).abs() < 1e-14 * pi[(0, 0)]);
    let shell = MassProperties::hollow_sphere(m, b)
        .unwrap()
        .inertia
        .matrix()[(1, 1)];
    assert!((shell - 2.0 * m * b * b / 3.0).abs() < 1e-14 * shell);
    let point = MassProperties::point_mass(m, Vector3::new(1.0, 2.0, 3.0)).unwrap();
    let about_origin = point.inertia_about(&Vector3::zeros()).unwrap();
    assert!((about_origin.matrix()[(0, 0)] - m * 13.0).abs() < 1e-12);
    assert!((about_origin.matrix()[(0, 1)] + m * 2.0).abs() < 1e-12);
}

#[test]
fn bad_inertia_is_rejected_with_values() {
    let asym = Matrix3::new(2.0, 0.1, 0.0, 0.2, 2.0, 0.0, 0.0, 0.0, 2.0);
    assert!(matches!(
        InertiaTensor::new(asym),
        Err(KinematicsError::AsymmetricInertia { row: 0, col: 1, .. })
    ));
    match InertiaTensor::from_principal([-1.0, 2.0, 2.5]) {
        Err(KinematicsError::NotPositiveDefinite { min_moment }) => {
            assert!((min_moment + 1.0).abs() < 1e-12);
        }
        other => panic!("{other:?}"),
    }
    match InertiaTensor::from_principal([1.0, 1.0, 3.0]) {
        Err(KinematicsError::TriangleInequality {
            sum_of_two,
            largest,
            ..
        }) => {
            assert!((sum_of_two - 2.0).abs() < 1e-12 && (largest - 3.0).abs() < 1e-12);
        }
        other => panic!("{other:?}"),
    }
    let mut nan = Matrix3::identity();
    nan[(2, 1)] = f64::NAN;
    assert!(matches!(
        InertiaTensor::new(nan),
        Err(KinematicsError::NonFiniteEntry { row: 2, col: 1, .. })
    ));
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            MassProperties::solid_sphere(bad, 1.0),
            Err(KinematicsError::InvalidMass { .. })
        ));
    }
    assert!(matches!(
        MassProperties::solid_cylinder(1.0, -0.5, 1.0),
        Err(KinematicsError::InvalidLength { what: "radius", .. })
    ));
    assert!(MassProperties::composite(&[]).is_err());
    let rot = Matrix3::identity() * 2.0;
    assert!(
        InertiaTensor::from_principal([1.0, 1.0, 1.0])
            .unwrap()
            .rotated(&rot)
            .is_err()
    );
}

fn point_cloud() -> impl Strategy<Value = Vec<(f64, [f64; 3])>> {
    proptest::collection::vec(
        (0.1..100.0f64, proptest::array::uniform3(-5.0..5.0f64)),
        1..8,
    )
}

fn direct_inertia(cloud: &[(f64, [f64; 3])], about: &Vector3<f64>) -> Matrix3<f64> {
    cloud.iter().fold(Matrix3::zeros(), |acc, (m, p)| {
        let d = Vector3::from(*p) - about;
        acc + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * *m
    })
}

/// A random valid tensor: a box of random sides, rotated and offset.
fn random_body() -> impl Strategy<Value = MassProperties> {
    (
        0.1..100.0f64,
        proptest::array::uniform3(0.0..3.0f64),
        unit_quaternion(),
        proptest::array::uniform3(-2.0..2.0f64),
    )
        .prop_map(|(m, s, q, c)| {
            MassProperties::solid_cuboid(m, s[0], s[1], s[2])
                .unwrap()
                .rotated(&dcm_from_quaternion(&q))
                .unwrap()
                .translated(&Vector3::from(c))
                .unwrap()
        })
}

proptest! {
    #![proptest_config(config())]

    /// Parallel-axis theorem: the composite of point masses, shifted to any point, equals the
    /// direct sum Σ m (|r|² 1 − r rᵀ) about that point; the centre is Σ m r / Σ m. Round-off
    /// on sums of ≤ 8 terms of size ≤ 1e4: 1e-12 of the trace.
    #[test]
    fn parallel_axis_theorem(cloud in point_cloud(), about in proptest::array::uniform3(-5.0..5.0f64)) {
        let parts: Vec<_> = cloud
            .iter()
            .map(|(m, p)| MassProperties::point_mass(*m, Vector3::from(*p)).unwrap())
            .collect();
        let body = MassProperties::composite(&parts).unwrap();
        let about = Vector3::from(about);
        let direct = direct_inertia(&cloud, &about);
        prop_assert!(rel_diff(body.inertia_about(&about).unwrap().matrix(), &direct) < 1e-12);
        let mass: f64 = cloud.iter().map(|c| c.0).sum();
        let centre = cloud.iter().fold(Vector3::zeros(), |a, (m, p)| a + Vector3::from(*p) * *m) / mass;
        prop_assert!((body.centre - centre).amax() < 1e-12);
        prop_assert!((body.mass - mass).abs() < 1e-12 * mass);
    }

    /// The inverse shift recovers the central inertia of a non-degenerate body (sides ≥ 0.5 m,
    /// so the central trace is ≥ 1e-2 of the shifted one: round-off ≪ INERTIA_TOLERANCE).
    #[test]
    fn shift_round_trip(
        m in 0.1..100.0f64, s in proptest::array::uniform3(0.5..3.0f64),
        q in unit_quaternion(), d in proptest::array::uniform3(-2.0..2.0f64),
    ) {
        let body = MassProperties::solid_cuboid(m, s[0], s[1], s[2]).unwrap()
            .rotated(&dcm_from_quaternion(&q)).unwrap();
        let d = Vector3::from(d);
        let shifted = body.inertia.shifted_from_centre(m, &d).unwrap();
        let back = shifted.shifted_to_centre(m, &d).unwrap();
        prop_assert!(rel_diff(back.matrix(), body.inertia.matrix()) < 1e-12);
    }

    /// Trace, determinant and principal moments are invariant under rotation; the principal
    /// axes diagonalise the tensor and are right-handed. Relative round-off ~1e-15: 1e-12.
    #[test]
    fn rotation_invariants_and_principal_axes(body in random_body(), q in unit_quaternion()) {
        let i = body.inertia;
        let r = i.rotated(&dcm_from_quaternion(&q)).unwrap();
        let tr = i.trace();
        prop_assert!((r.trace() - tr).abs() < 1e-12 * tr);
        prop_assert!((r.determinant() - i.determinant()).abs() < 1e-12 * tr.powi(3));
        let (pi, pr) = (i.principal(), r.principal());
        for k in 0..3 {
            prop_assert!((pi.moments[k] - pr.moments[k]).abs() < 1e-12 * tr);
        }
        prop_assert!(pi.moments[0] <= pi.moments[1] && pi.moments[1] <= pi.moments[2]);
        prop_assert!((pi.axes.determinant() - 1.0).abs() < 1e-12);
        let diag = pi.axes.transpose() * i.matrix() * pi.axes;
        let expected = Matrix3::from_diagonal(&Vector3::from(pi.moments));
        prop_assert!(rel_diff(&diag, &expected) < 1e-12);
        let in_principal = i.rotated(&pi.axes.transpose()).unwrap();
        prop_assert!(rel_diff(in_principal.matrix(), &expected) < 1e-12);
    }

    /// Two halves of a cylinder (height h/2, mass m/2, centres at ±h/4) compose to the whole.
    #[test]
    fn cylinder_halves_compose_to_whole(m in 1.0..1000.0f64, a in 0.1..5.0f64, h in 0.1..5.0f64) {
        let half = MassProperties::solid_cylinder(m / 2.0, a, h / 2.0).unwrap();
        let upper = half.translated(&Vector3::new(0.0, 0.0, h / 4.0)).unwrap();
        let lower = half.translated(&Vector3::new(0.0, 0.0, -h / 4.0)).unwrap();
        let whole = MassProperties::solid_cylinder(m, a, h).unwrap();
        let sum = upper + lower;
        prop_assert!((sum.mass - m).abs() < 1e-13 * m);
        prop_assert!(sum.centre.amax() < 1e-15 * h);
        prop_assert!(rel_diff(sum.inertia.matrix(), whole.inertia.matrix()) < 1e-13);
    }

    /// Composition is commutative and associative, and commutes with rotation of the frame.
    #[test]
    fn composition_algebra(a in random_body(), b in random_body(), c in random_body(), q in unit_quaternion()) {
        let tol = 1e-12;
        let ab_c = (a + b) + c;
        let a_bc = a + (b + c);
        let tr = ab_c.inertia.trace();
        prop_assert!((ab_c.inertia.matrix() - a_bc.inertia.matrix()).amax() < tol * tr);
        prop_assert!(((a + b).inertia.matrix() - (b + a).inertia.matrix()).amax() < tol * tr);
        let rot = dcm_from_quaternion(&q);
        let rotated_sum = ab_c.rotated(&rot).unwrap();
        let sum_rotated = a.rotated(&rot).unwrap() + b.rotated(&rot).unwrap() + c.rotated(&rot).unwrap();
        prop_assert!((rotated_sum.inertia.matrix() - sum_rotated.inertia.matrix()).amax() < tol * tr);
        prop_assert!((rotated_sum.centre - sum_rotated.centre).amax() < 1e-12);
    }
}

#[test]
fn cylinder_offset_about_spin_axis_is_huygens_steiner() {
    // A rotor of mass m, radius a, displaced by d from the axis: I33 = m a²/2 + m d².
    let (m, a, h, d) = (476.3, 1.372, 1.676, 0.3);
    let c = MassProperties::solid_cylinder(m, a, h).unwrap();
    let i = c.inertia_about(&Vector3::new(d, 0.0, 0.0)).unwrap();
    assert!((i.matrix()[(2, 2)] - (m * a * a / 2.0 + m * d * d)).abs() < 1e-12 * i.trace());
    assert!((i.matrix()[(0, 0)] - m * (3.0 * a * a + h * h) / 12.0).abs() < 1e-12 * i.trace());
}

#[test]
fn serde_round_trip_validates() {
    let body = MassProperties::solid_cylinder(476.3, 1.372, 1.676)
        .unwrap()
        .translated(&Vector3::new(0.0, 0.0, 0.3))
        .unwrap();
    let json = serde_json::to_string(&body).unwrap();
    let back: MassProperties = serde_json::from_str(&json).unwrap();
    // serde_json's default float parser may be off by one ulp (no `float_roundtrip` feature).
    assert!((back.mass - body.mass).abs() < 1e-15 * body.mass);
    assert!((back.centre - body.centre).amax() < 1e-15);
    assert!(rel_diff(back.inertia.matrix(), body.inertia.matrix()) < 1e-15);
    let bad = r#"{"mass": 1.0, "centre": [0, 0, 0], "inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 3]]}"#;
    let err = serde_json::from_str::<MassProperties>(bad)
        .unwrap_err()
        .to_string();
    assert!(err.contains("triangle"), "{err}");
    let neg =
        r#"{"mass": -1.0, "centre": [0, 0, 0], "inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}"#;
    assert!(serde_json::from_str::<MassProperties>(neg).is_err());
}
