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
