//! `nutate modes`: the lateral frequency accepted as direct input (issue 3).

use common::nutate;

mod common;

#[test]
fn lateral_frequency_as_direct_input_is_honoured() {
    let o = nutate(&["modes", "--lateral-hz", "8.375", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let f1 = v["lateral"][0].as_f64().unwrap();
    // G·t is solved by Brent to 1e-12 relative in frequency; 1e-9 leaves room for the
    // re-evaluation of the root in the output path.
    assert!((f1 / 8.375 - 1.0).abs() < 1e-9, "first lateral {f1} Hz");
    // Bending and twisting do not involve the blanket's in-plane stiffness.
    let o = nutate(&["modes", "--json"]);
    let d: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["bending"], d["bending"]);
    assert_eq!(v["twisting"], d["twisting"]);
    let gt = v["array"]["blanket_shear_stiffness"].as_f64().unwrap();
    let gt0 = d["array"]["blanket_shear_stiffness"].as_f64().unwrap();
    assert!(
        gt > gt0,
        "a higher lateral frequency needs a stiffer blanket: {gt} vs {gt0}"
    );
}

#[test]
fn unreachable_lateral_frequency_is_a_named_error() {
    let o = nutate(&["modes", "--lateral-hz", "0.1"]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--lateral-hz 0.1") && err.contains("unreachable"),
        "{err}"
    );
}
