//! `nutate eigen` with the flexible array: mode counts and per-mode structural damping from the
//! configuration (issue 7, items 2 and 6).

use common::{json, nutate};

use crate::common;

/// (re, im) of every eigenvalue in an `eigen --json` answer.
fn eigenvalues(v: &serde_json::Value) -> Vec<(f64, f64)> {
    v["eigenvalues"]
        .as_array()
        .expect("eigenvalues")
        .iter()
        .map(|e| (e["re"].as_f64().unwrap(), e["im"].as_f64().unwrap()))
        .collect()
}

#[test]
fn per_mode_damping_on_the_command_line_moves_its_own_mode() {
    let flex = ["--set", "satellite.flexible.enabled=true"];
    let base = json(&nutate(&[&["eigen", "--json"][..], &flex].concat()));
    let damped = json(&nutate(
        &[
            &["eigen", "--json"][..],
            &flex,
            &["--set", "satellite.flexible.mode_damping.twisting=[0.05]"],
        ]
        .concat(),
    ));
    // (1,1,1): six modal coordinates less the antisymmetric bending (spin subsystem) = 5 more
    // second-order coordinates than the rigid model, each two states.
    let rigid = json(&nutate(&["eigen", "--json"]));
    assert_eq!(
        base["state_names"].as_array().unwrap().len(),
        rigid["state_names"].as_array().unwrap().len() + 2 * 5
    );
    // The first twisting frequency of the default (low) array, from `nutate modes`.
    let modes = json(&nutate(&["modes", "--json"]));
    let w = std::f64::consts::TAU * modes["twisting"][0].as_f64().unwrap();
    // The counter-rotating twisting combination couples to nothing and has no momentum: with
    // ζ = 0.05 it is the damped oscillator −ζω ± iω√(1−ζ²). The JSON carries full f64
    // precision; the eigen-solver's residual (~1e-12 relative) bounds the distance.
    let want = (-0.05 * w, w * (1.0 - 0.05f64 * 0.05).sqrt());
    let near = |ev: &[(f64, f64)]| {
        ev.iter()
            .map(|&(r, i)| ((r - want.0).powi(2) + (i - want.1).powi(2)).sqrt())
            .fold(f64::INFINITY, f64::min)
    };
    assert!(near(&eigenvalues(&damped)) < 1e-8);
    assert!(
        near(&eigenvalues(&base)) > 1e-2,
        "undamped: no such eigenvalue"
    );
}

#[test]
fn bad_per_mode_damping_is_refused_with_its_key() {
    let o = nutate(&[
        "eigen",
        "--set",
        "satellite.flexible.enabled=true",
        "--set",
        "satellite.flexible.mode_damping.bending=[0.002,-1]",
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("satellite.flexible.mode_damping.bending[1]") && err.contains("-1"),
        "{err}"
    );
}

/// `nutate linearize` with the flexible array lists the per-wing modal coordinates of the
/// component assembly, each wing's modal mass entry 1 (mass-normalised shapes) less the
/// mass-centre correction, and the wings' modal stiffness ω² on the diagonal of K.
#[test]
fn linearize_lists_the_wing_modal_coordinates() {
    let v = json(&nutate(&[
        "linearize",
        "--json",
        "--set",
        "satellite.flexible.enabled=true",
    ]));
    let names: Vec<&str> = v["system"]["coordinates"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    for want in ["wing_a.bending1", "wing_b.twisting1", "wing_b.lateral1"] {
        assert!(names.contains(&want), "{names:?}");
    }
    let k = names.iter().position(|n| *n == "wing_a.twisting1").unwrap();
    let modes = json(&nutate(&["modes", "--json"]));
    let w = std::f64::consts::TAU * modes["twisting"][0].as_f64().unwrap();
    // Matrices are nested row-major lists in the order of the coordinates.
    let n = names.len();
    assert_eq!(v["system"]["stiffness"].as_array().unwrap().len(), n);
    assert_eq!(v["system"]["stiffness"][0].as_array().unwrap().len(), n);
    let kk = v["system"]["stiffness"][k][k].as_f64().unwrap();
    // Modal stiffness m ω² with m = 1 formed from the same frequency: rounding only.
    assert!(
        (kk / (w * w) - 1.0).abs() < 1e-12,
        "K = {kk}, ω² = {}",
        w * w
    );
}

/// `nutate sweep` and `nutate boundary cd` take the flexible array from the configuration:
/// near resonance (R = 0.42, ω_s = 7.65 rad/s, f_N ≈ 0.51 Hz against the 0.513 Hz first bending
/// mode) the nutation decay rate and the lower c_d boundary differ from the rigid twin's by far
/// more than the solvers' tolerances, and with `modes.bending = 2` the (2,1,1) model's
/// boundary is close to the (1,1,1) one (the second bending mode is at 1.06 Hz).
#[test]
fn sweep_and_boundary_take_the_flexible_array() {
    let flex = ["--set", "satellite.flexible.enabled=true"];
    let sweep = |extra: &[&str]| {
        json(&nutate(
            &[
                &["sweep", "--ratios", "0.42", "--spins", "7.65", "--json"][..],
                extra,
            ]
            .concat(),
        ))["points"][0]["nutation_re"]
            .as_f64()
            .unwrap()
    };
    let (rigid, flexible) = (sweep(&[]), sweep(&flex));
    // Both decay; the array near resonance changes the rate by tens of per cent (docs/flexible.md
    // §2.2 b), far beyond the eigen-solver's ~1e-12 relative accuracy.
    assert!(rigid < 0.0 && flexible < 0.0);
    assert!(
        (flexible / rigid - 1.0).abs() > 0.1,
        "{flexible} vs {rigid}"
    );
    let lower = |extra: &[&str]| {
        json(&nutate(
            &[&["boundary", "cd", "--ratio", "0.42", "--json"][..], extra].concat(),
        ))["lower"]
            .as_f64()
            .unwrap()
    };
    let (lr, lf) = (lower(&[]), lower(&flex));
    assert!(lf > 2.0 * lr, "flexible lower c_d {lf} vs rigid {lr} N·s/m");
    let l2 = lower(&[&flex[..], &["--set", "satellite.flexible.modes.bending=2"]].concat());
    // Mode-count convergence (claim e): under 10 % near resonance.
    assert!((l2 / lf - 1.0).abs() < 0.1, "(2,1,1) {l2} vs (1,1,1) {lf}");
}

/// A class can be left out (`modes.twisting = 0`): (1,0,1) keeps ε1_sym, ν1_sym, ν1_anti
/// (ε1_anti belongs to the spin subsystem), three second-order coordinates more than rigid.
#[test]
fn a_class_left_out_is_accepted() {
    let rigid = json(&nutate(&["eigen", "--json"]));
    let v = json(&nutate(&[
        "eigen",
        "--json",
        "--set",
        "satellite.flexible.enabled=true",
        "--set",
        "satellite.flexible.modes.twisting=0",
    ]));
    let names = |v: &serde_json::Value| v["state_names"].as_array().unwrap().len();
    assert_eq!(names(&v), names(&rigid) + 2 * 3);
    assert!(
        !v["state_names"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n.as_str().unwrap().starts_with("mu"))
    );
}

/// The wing is configured once, in `[array]`: changing it changes the flexible eigenvalues
/// (the issue's `--set array.length=8` used to be ignored by the flexible model), and the
/// removed keys of the earlier configuration are refused with what replaces them.
#[test]
fn the_configured_array_reaches_the_flexible_model() {
    let flex = ["--set", "satellite.flexible.enabled=true"];
    let nutation = |extra: &[&str]| {
        let v = json(&nutate(
            &[&["eigen", "--json"][..], &flex[..], extra].concat(),
        ));
        (
            v["inertia_ratio"].as_f64().unwrap(),
            v["nutation"]["frequency"].as_f64().unwrap(),
        )
    };
    let (r0, f0) = nutation(&[]);
    let (r1, f1) = nutation(&["--set", "array.length=8"]);
    assert!(
        (r0 - r1).abs() > 1e-2 && (f0 - f1).abs() > 1e-3,
        "{r0} {f0} / {r1} {f1}"
    );
    // The flexible satellite carries the same wing as the rigid one: the same R.
    let rigid = json(&nutate(&["eigen", "--json"]));
    assert!((rigid["inertia_ratio"].as_f64().unwrap() - r0).abs() < 1e-12);
    let o = nutate(&[
        "eigen",
        "--set",
        "satellite.flexible.enabled=true",
        "--set",
        "satellite.flexible.array=\"custom\"",
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("no key 'array'"), "{err}");
    let o = nutate(&["eigen", "--set", "satellite.arrays.tip_mass=0"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("configured once, in [array]"),
        "{err}"
    );
}
