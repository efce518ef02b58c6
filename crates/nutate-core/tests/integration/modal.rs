//! Appendage modal data: validation and the file form.

use nalgebra::{Matrix3, Vector3};
use nutate_core::{AppendageMode, CoreError, ModalData};

fn rod() -> ModalData {
    // A uniform 2 m, 3 kg rod along x from the mount: first moment 3 kg·m, inertia about
    // the mount m L²/3 = 4 kg·m² about y and z.
    ModalData {
        mass: 3.0,
        first_moment: Vector3::new(3.0, 0.0, 0.0),
        inertia: Matrix3::from_diagonal(&Vector3::new(0.0, 4.0, 4.0)),
        modes: vec![AppendageMode {
            name: "bending1".into(),
            frequency: 2.0,
            modal_mass: 1.0,
            momentum: Vector3::new(0.0, 0.0, 1.2),
            angular_momentum: Vector3::new(0.0, -1.9, 0.0),
        }],
        spin_integrals: None,
    }
}

#[test]
fn a_valid_appendage_passes_and_stiffness_is_m_omega_squared() {
    let r = rod();
    r.validate("boom").unwrap();
    assert_eq!(r.modes[0].modal_stiffness().to_bits(), 4f64.to_bits());
}

#[test]
fn bad_values_are_named() {
    let mut r = rod();
    r.modes[0].modal_mass = 0.0;
    let e = r.validate("boom").unwrap_err();
    assert!(e.to_string().contains("boom.modes[0].modal_mass"), "{e}");
    let mut r = rod();
    r.inertia[(0, 0)] = 10.0; // 10 > 4 + 4: no body has these moments
    let e = r.validate("boom").unwrap_err();
    assert!(e.to_string().contains("triangle"), "{e}");
    let mut r = rod();
    r.modes.push(r.modes[0].clone());
    assert!(matches!(
        r.validate("boom"),
        Err(CoreError::Coordinate { .. })
    ));
}

#[test]
fn json_form_has_inertia_rows_and_refuses_unknown_fields() {
    let r = rod();
    let v = serde_json::to_value(&r).unwrap();
    assert_eq!(v["inertia"][1][1], 4.0);
    assert_eq!(v["modes"][0]["momentum"][2], 1.2);
    let back: ModalData = serde_json::from_value(v.clone()).unwrap();
    assert_eq!(back, r);
    let mut extra = v;
    extra["modes"][0]["colour"] = serde_json::json!("red");
    assert!(serde_json::from_value::<ModalData>(extra).is_err());
}

/// Placing is exact: placed twice (p1, C1 then p2, C2) equals placed once by the composed
/// motion (p2 + C2 p1, C2 C1), and placing by the identity changes nothing. The placed rod's
/// integrals against a direct evaluation: a uniform rod along x turned to y and moved by p has
/// J_zz about the new origin = m L²/3 + m|p|² + 2 m p·(centre) (the parallel-axis rule).
#[test]
fn placing_composes_and_matches_the_parallel_axis_rule() {
    use nalgebra::Rotation3;
    let r = rod();
    let same = r.placed(&Vector3::zeros(), &Matrix3::identity());
    assert_eq!(same, r);
    let c1 = *Rotation3::from_euler_angles(0.3, -0.2, 1.1).matrix();
    let c2 = *Rotation3::from_euler_angles(-0.7, 0.4, 0.25).matrix();
    let (p1, p2) = (Vector3::new(0.5, -1.0, 2.0), Vector3::new(-0.3, 0.2, 0.9));
    let twice = r.placed(&p1, &c1).placed(&p2, &c2);
    let once = r.placed(&(p2 + c2 * p1), &(c2 * c1));
    // Rounding: a few products of O(1) numbers, each to 1 ulp; 1e-13 of the largest entry.
    approx::assert_relative_eq!(twice.inertia, once.inertia, epsilon = 1e-13 * 30.0);
    approx::assert_relative_eq!(
        twice.first_moment,
        once.first_moment,
        epsilon = 1e-13 * 10.0
    );
    let (a, b) = (&twice.modes[0], &once.modes[0]);
    approx::assert_relative_eq!(
        a.angular_momentum,
        b.angular_momentum,
        epsilon = 1e-13 * 10.0
    );
    // A quarter turn about z takes the rod from x to y; moved by p = (1, 0, 0) its centre is
    // at (1, 1, 0): J_zz = m L²/3 + m|p|² + 2 m p·c = 4 + 3 + 0 (p ⟂ c) = 7.
    let quarter =
        *Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2).matrix();
    let moved = r.placed(&Vector3::new(1.0, 0.0, 0.0), &quarter);
    approx::assert_relative_eq!(moved.inertia[(2, 2)], 7.0, epsilon = 1e-14 * 7.0);
    approx::assert_relative_eq!(
        moved.first_moment,
        Vector3::new(3.0, 3.0, 0.0),
        epsilon = 1e-14 * 3.0
    );
    moved.validate("boom").unwrap();
}
