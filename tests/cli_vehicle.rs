//! Issue 17: `boundary`, `sweep` and `simulate` take a `[vehicle]` description, and fuel can
//! be given by its tank. The paper's satellite written as a vehicle (`nutate config
//! vehicle`) must give the paper's answers; options that do not apply to a general vehicle
//! are refused with the keys to vary instead; bad input names its field and value.

use crate::common;

use common::{json, nutate, stderr, stdout};
use std::path::{Path, PathBuf};

fn example(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/spacecraft")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

/// `nutate config vehicle` of the configuration `set` written to a file in `dir`.
fn vehicle_file(dir: &Path, name: &str, set: &[&str]) -> PathBuf {
    let args = [set, &["config", "vehicle"]].concat();
    let o = nutate(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let path = dir.join(name);
    std::fs::write(&path, &o.stdout).unwrap();
    path
}

fn f(v: &serde_json::Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("{k} in {v}"))
}

/// `boundary cd` on the paper's satellite written as a `[vehicle]` finds the band of `boundary
/// cd` on the paper's configuration: rigid wings (the default), R = 0.6, and the shipped
/// `examples/spacecraft/paper.toml` (flexible wings) against `satellite.flexible.enabled`.
/// Tolerance: each search stops at 1e-8 in ln c_d (1e-8 relative in c_d), so the two differ by
/// at most 2e-8 plus what the models' difference moves a crossing (their matrices agree to
/// ~1e-13, vehicle tests); measured ≤ 2.3e-9; checked at 1e-7 — another nutation-family
/// member (the hybrid partner, a fuel mode) or a wrong key would be off by O(1).
#[test]
fn boundary_cd_of_the_paper_vehicle_is_the_paper_band() {
    let dir = tempfile::tempdir().unwrap();
    let shipped = PathBuf::from(example("paper.toml"));
    let flexible = ["--set", "satellite.flexible.enabled=true"];
    let cases: Vec<(&[&str], PathBuf)> = vec![
        (&[], vehicle_file(dir.path(), "rigid.toml", &[])),
        (
            &["--set", "satellite.rotor.inertia_ratio=0.6"],
            vehicle_file(
                dir.path(),
                "r06.toml",
                &["--set", "satellite.rotor.inertia_ratio=0.6"],
            ),
        ),
        (&flexible, shipped),
    ];
    for (set, file) in cases {
        let paper = json(&nutate(&[set, &["boundary", "cd", "--json"]].concat()));
        let v = json(&nutate(&[
            "boundary",
            "cd",
            "--json",
            "--config",
            file.to_str().unwrap(),
        ]));
        assert_eq!(v["schema"], "nutate/boundary-cd-vehicle/1");
        assert_eq!(v["damper"], "damper");
        assert_eq!(v["key"], "vehicle.dampers.0.pendulum.damping_coefficient");
        assert_eq!(v["stable_somewhere"], paper["stable_somewhere"]);
        for k in ["lower", "upper", "lower_lb_s_per_ft", "upper_lb_s_per_ft"] {
            let (x, y) = (f(&v, k), f(&paper, k));
            assert!((x / y - 1.0).abs() < 1e-7, "{set:?} {k}: {x} vs {y}");
        }
    }
}

/// `--spin` on a vehicle sets its only rotor's spin rate: the band at `--spin 9` equals the
/// band of the vehicle file with that spin rate set (the same search on the same
/// configuration: bit for bit).
#[test]
fn boundary_cd_spin_sets_the_only_rotor() {
    let dir = tempfile::tempdir().unwrap();
    let file = vehicle_file(dir.path(), "paper.toml", &[]);
    let c = file.to_str().unwrap();
    let a = json(&nutate(&[
        "boundary", "cd", "--json", "--config", c, "--spin", "9",
    ]));
    let b = json(&nutate(&[
        "boundary",
        "cd",
        "--json",
        "--config",
        c,
        "--set",
        "vehicle.rotors.0.spin_rate=9",
    ]));
    assert_eq!(a["lower"], b["lower"]);
    assert_eq!(a["upper"], b["upper"]);
}

/// A vehicle with two dampers needs `--damper`; an unknown name is refused naming it and the
/// dampers there are; the inertia-ratio options are refused with the keys `nutate vary`
/// takes instead.
#[test]
fn vehicle_boundaries_refuse_what_does_not_apply() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(example("single_spin_sink.toml")).unwrap();
    let two = text.clone()
        + "\n[[vehicle.dampers]]\nname = \"second\"\non = \"bus\"\n\n\
           [vehicle.dampers.pendulum]\nmode = \"active\"\nmass = 1.0\narm_length = 0.1\n\
           hinge_position = [0.0, 0.0, -0.6]\narm_direction = [0.0, 0.0, -1.0]\n\
           spring = { stiffness = 2.0 }\ndamping_coefficient = 5.0\n";
    let path = dir.path().join("two.toml");
    std::fs::write(&path, two).unwrap();
    let c = path.to_str().unwrap();
    let o = nutate(&["boundary", "cd", "--config", c]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("several pendulum dampers") && e.contains("sink, second"),
        "{e}"
    );
    let o = nutate(&["boundary", "cd", "--config", c, "--damper", "nosuch"]);
    let e = stderr(&o);
    assert!(!o.status.success());
    assert!(
        e.contains("--damper nosuch") && e.contains("vehicle.dampers[].name): sink, second"),
        "{e}"
    );
    let v = json(&nutate(&[
        "boundary", "cd", "--config", c, "--damper", "second", "--json",
    ]));
    assert_eq!(v["key"], "vehicle.dampers.1.pendulum.damping_coefficient");
    let paper = example("paper.toml");
    for args in [
        vec!["boundary", "ratio", "--config", &paper],
        vec!["boundary", "cd", "--ratio", "0.8", "--config", &paper],
        vec!["sweep", "--ratios", "0.4,0.8", "--config", &paper],
    ] {
        let o = nutate(&args);
        assert!(!o.status.success(), "{args:?}");
        let e = stderr(&o);
        assert!(
            e.contains("does not apply to a [vehicle]")
                && e.contains("nutate vary boundary --key")
                && e.contains("vehicle.rotors.0.axial_inertia"),
            "{args:?}: {e}"
        );
    }
    // `--damper` selects a part of a vehicle: refused on the paper's satellite.
    let o = nutate(&["boundary", "cd", "--damper", "damper"]);
    assert!(!o.status.success() && stderr(&o).contains("--damper damper"));
}

/// `sweep` on a vehicle: the grid spin rate × c_d, each point the eigen-analysis of the
/// configuration with those values set; the configured point equals `nutate eigen` on the
/// file to rounding (same analysis; the nutation family has one member here). CSV has one
/// column per key.
#[test]
fn vehicle_sweep_is_the_grid_of_its_keys() {
    let c = example("single_spin_sink.toml");
    let v = json(&nutate(&[
        "sweep", "--config", &c, "--spins", "2,3", "--cds", "10,20", "--json",
    ]));
    assert_eq!(v["schema"], "nutate/sweep-vehicle/1");
    assert_eq!(
        v["keys"],
        serde_json::json!([
            "vehicle.bus.spin_rate",
            "vehicle.dampers.0.pendulum.damping_coefficient"
        ])
    );
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 4);
    let last = &pts[3];
    assert_eq!(last["values"], serde_json::json!([3.0, 20.0]));
    let e = json(&nutate(&["eigen", "--config", &c, "--json"]));
    for (k, x) in [("re", f(last, "re")), ("im", f(last, "im"))] {
        let y = f(&e["nutation"], k);
        assert!((x - y).abs() <= 1e-12 * y.abs(), "{k}: {x} vs {y}");
    }
    assert_eq!(last["stable"], true);
    let o = nutate(&["sweep", "--config", &c, "--cds", "10,20,40"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some(
            "vehicle.dampers.0.pendulum.damping_coefficient,nutation_re_per_s,\
             nutation_im_rad_s,max_growth_rate_per_s,stable"
        )
    );
    assert_eq!(lines.count(), 3);
}

/// `simulate` on a vehicle integrates its full linear equations: the fitted decay rate and
/// frequency are the nutation eigenvalue N as RK4 propagates it, ln R(N h)/h, to rounding
/// (a fit of one pure damped mode is exact; 1e-9 relative leaves the rounding of 20 000 steps
/// and of the least squares), and N itself to RK4's error: for N ≈ −6.4e-3 ± 1.09i at
/// h = 0.01 s, −Re(λ⁵)h⁴/120 + Re(λ⁶)h⁵/144 ≈ +2.6e-12 1/s (4e-10 relative), checked at 1e-8.
/// A mislabelled mode or a reduction that lost a force would be off by O(1).
#[test]
fn vehicle_simulate_follows_the_nutation_eigenvalue() {
    let c = example("single_spin_sink.toml");
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("t.csv");
    let v = json(&nutate(&[
        "simulate",
        "--config",
        &c,
        "--duration",
        "200",
        "--json",
        "-q",
        "--csv",
        csv.to_str().unwrap(),
    ]));
    assert_eq!(v["schema"], "nutate/simulate-vehicle/1");
    assert_eq!(v["model"], "linear");
    let (re, im) = (f(&v["linear"], "re"), f(&v["linear"], "im"));
    let e = json(&nutate(&["eigen", "--config", &c, "--json"]));
    assert!((re - f(&e["nutation"], "re")).abs() <= 1e-12 * re.abs());
    assert!(re < 0.0);
    let (fr, fi) = (f(&v["fit"], "growth_rate"), f(&v["fit"], "frequency"));
    let (kr, ki) = (f(&v["rk4"], "re"), f(&v["rk4"], "im"));
    assert!((fr / kr - 1.0).abs() < 1e-9, "{fr} vs RK4 image {kr}");
    assert!((fi / ki - 1.0).abs() < 1e-9, "{fi} vs RK4 image {ki}");
    assert!((fr / re - 1.0).abs() < 1e-8, "{fr} vs {re}");
    assert!((fi / im - 1.0).abs() < 1e-8, "{fi} vs {im}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    assert!(
        header.starts_with("time_s,alpha3,alpha2,alpha1,sink.delta1"),
        "{header}"
    );
    assert!(header.ends_with("sink.delta2_dot"), "{header}");
    // A step beyond RK4's stability for the fastest mode is refused, naming the step needed.
    let o = nutate(&["simulate", "--config", &c, "--step", "5", "-q"]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("invalid parameter step = 5e0") && e.contains("RK4"),
        "{e}"
    );
}

/// The dual-spin example with its fuel given by the tank runs, its fuel parameters are those
/// of the tank, and a fill fraction out of (0, 1] is refused naming the field and value.
#[test]
fn fuel_by_tank_runs_and_bad_fill_is_named() {
    let c = example("dual_spin_tank.toml");
    let v = json(&nutate(&["eigen", "--config", &c, "--json"]));
    assert!(
        v["state_names"]
            .as_array()
            .unwrap()
            .iter()
            .any(|s| s == "propellant.xi1_dot")
    );
    for (set, field) in [
        (
            "vehicle.fuel.0.tank.fill_fraction=1.2",
            "vehicle.fuel[0].tank.fill_fraction = 1.2e0",
        ),
        (
            "vehicle.fuel.0.tank.kinematic_viscosity=-1e-6",
            "vehicle.fuel[0].tank.kinematic_viscosity = -1e-6",
        ),
    ] {
        let o = nutate(&["eigen", "--config", &c, "--set", set]);
        assert!(!o.status.success(), "{set}");
        let e = stderr(&o);
        assert!(e.contains(field), "{set}: {e}");
    }
}

/// `montecarlo` on a `[vehicle]`: the single spinner with an energy sink, its spin-axis
/// moment I3 drawn uniformly. The energy-sink rule decides every sample: with I1 = I2 =
/// 100 kg m² (plus the damper's ≈ 2 kg m² about the mass centre), I3 ∈ [60, 90] kg m² is a
/// minor-axis spin and every sample grows, I3 ∈ [115, 140] kg m² a major-axis spin and every
/// sample decays. The nominal outcome is `nutate eigen`'s, to rounding.
#[test]
fn vehicle_montecarlo_follows_the_major_axis_rule() {
    let file = example("single_spin_sink.toml");
    let run = |low: f64, high: f64| {
        let params = format!(
            "montecarlo.parameters=[{{\"key\": \"vehicle.bus.inertia.2.2\", \"distribution\": \
             \"uniform\", \"low\": {low}, \"high\": {high}}}]"
        );
        json(&nutate(&[
            "--config",
            &file,
            "--set",
            &params,
            "montecarlo",
            "--samples",
            "24",
            "--seed",
            "4",
            "--json",
        ]))
    };
    let minor = run(60.0, 90.0);
    assert_eq!(minor["summary"]["unstable"], 24, "{minor}");
    let major = run(115.0, 140.0);
    assert_eq!(major["summary"]["unstable"], 0, "{major}");
    let eigen = json(&nutate(&["--config", &file, "eigen", "--json"]));
    let nominal = &major["nominal"];
    assert_eq!(nominal["stable"], eigen["verdict"]["stable"], "{eigen}");
    // The run re-evaluates recorded linear maps: `eigen`'s fresh build to rounding (matrices
    // to 1e-12 of their largest entry; 1e-9 relative is a thousandfold margin).
    let (a, b) = (f(nominal, "nutation_re"), f(&eigen["nutation"], "re"));
    assert!((a - b).abs() <= 1e-9 * b.abs(), "{a:e} vs {b:e}: {eigen}");
    // A paper key on a vehicle is refused, naming the prefix to use.
    let o = nutate(&[
        "--config",
        &file,
        "--set",
        "montecarlo.parameters=[{\"key\": \"satellite.damper.mass\", \"distribution\": \"normal\", \"std\": 0.1}]",
        "montecarlo",
        "--samples",
        "2",
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("\"vehicle.\""), "{}", stderr(&o));
}
