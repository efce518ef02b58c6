//! The general spacecraft description (`Vehicle`) through the component builder: the paper's
//! satellite as a preset against its transverse model, and closed forms of other topologies.
#![allow(clippy::field_reassign_with_default)] // tests build variants of the default

use nalgebra::{Matrix3, Vector3};
use nutate_core::Assembler;
use nutate_damping::{DamperConfig, DamperSpring};
use nutate_spacecraft::vehicle::{
    Appendage, AppendageModel, Body, Bus, Orientation, PendulumDamper, Rotor,
};
use nutate_spacecraft::{
    ComponentAssembly, FlexibleConfig, ModeCounts, ReferenceAssembly, Spacecraft, SpacecraftError,
    Vehicle,
};
use nutate_stability::analysis::state_space;
use nutate_stability::eigen::eigenvalues;
use nutate_stability::vehicle::vehicle_state_space;
use nutate_stability::{C64, Solver, VehicleOptions, analyze_vehicle};

fn spectrum(v: &Vehicle) -> Vec<C64> {
    let (sys, _) = vehicle_state_space(v).unwrap();
    eigenvalues(&sys.a, Solver::Auto).unwrap()
}

/// Every eigenvalue of `sub` has a partner in `all` within `tol`·max(1, |λ|).
fn contains(all: &[C64], sub: &[C64], tol: f64) {
    for l in sub {
        let best = all
            .iter()
            .map(|x| (x - l).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            best <= tol * l.norm().max(1.0),
            "{l} missing (nearest at {best:e}) in {all:?}"
        );
    }
}

fn diag(a: f64, b: f64, c: f64) -> [[f64; 3]; 3] {
    [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]]
}

/// A rigid single spinner: a 400 kg bus with inertia `inertia` (kg m², about its mass centre
/// at the origin) spinning at `spin` (rad/s) about a3, nothing else.
fn spinner(inertia: [[f64; 3]; 3], spin: f64) -> Vehicle {
    Vehicle {
        bus: Bus {
            mass: 400.0,
            centre: [0.0; 3],
            inertia,
            spin_rate: spin,
        },
        ..Vehicle::default()
    }
}

/// The paper's satellite as a `Vehicle` (whole model: transverse and spin subsystems
/// together) has every eigenvalue of its transverse model, rigid and flexible. Tolerance: the
/// two assemblies' matrices agree to ~1e-13 (different energy bookkeeping, same Lagrangian);
/// eigenvalue condition numbers up to 1e4 near the damper/nutation avoided crossing give
/// ~1e-9; checked at 1e-8 relative.
#[test]
fn the_paper_preset_has_the_transverse_spectrum() {
    let mut flexible = Spacecraft::default();
    flexible.satellite.flexible = FlexibleConfig::new(ModeCounts::new(2, 2, 1), 0.002);
    for desc in [Spacecraft::default(), flexible] {
        let sat = desc.resolve().unwrap();
        let v = Vehicle::from_satellite(&sat).unwrap();
        let all = spectrum(&v);
        for t in [
            ComponentAssembly.assemble(&sat).unwrap(),
            ReferenceAssembly.assemble(&sat).unwrap(),
        ] {
            let sys = state_space(&t.model).unwrap();
            contains(&all, &eigenvalues(&sys.a, Solver::Auto).unwrap(), 1e-8);
        }
        // And the report's nutation mode is the paper model's.
        let rep = analyze_vehicle(&v, &VehicleOptions::default()).unwrap();
        let paper = nutate_stability::analyze(&desc, &Default::default()).unwrap();
        let (a, b) = (rep.nutation(), paper.nutation());
        assert!(
            (a.re - b.re).abs() < 1e-8 * b.frequency && (a.im - b.im).abs() < 1e-8 * b.frequency,
            "{a:?} vs {b:?}"
        );
        assert!((rep.inertial_nutation_frequency / sat.nutation_frequency - 1.0).abs() < 1e-12);
    }
}

/// A gyrostat (despun bus, rotor along a3, nothing else): the undamped nutation frequency is
/// h/√(I1 I2) exactly (Eq. 3 with the rotor's momentum h = I_a ω_s; I1, I2 about the mass
/// centre include the rotor's transverse inertia).
/// An appendage `name` of `model` mounted at the origin of `on`, unrotated, undamped.
fn mounted(name: &str, on: &str, model: AppendageModel) -> Appendage {
    Appendage {
        name: name.into(),
        on: on.into(),
        position: [0.0; 3],
        orientation: Orientation::default(),
        damping_ratios: Vec::new(),
        retained_modes: None,
        residual_flexibility: false,
        model,
    }
}

fn gyrostat() -> Vehicle {
    Vehicle {
        bus: Bus {
            mass: 300.0,
            centre: [0.0, 0.0, 0.4],
            inertia: diag(120.0, 150.0, 90.0),
            spin_rate: 0.0,
        },
        rotors: vec![Rotor {
            name: "rotor".into(),
            mass: 200.0,
            axial_inertia: 80.0,
            transverse_inertia: 50.0,
            spin_rate: 6.0,
            ..Rotor::default()
        }],
        ..Vehicle::default()
    }
}

#[test]
fn a_gyrostat_nutates_at_eq3s_frequency() {
    let v = gyrostat();
    // Mass centre at z = 300·0.4/500 = 0.24 m: I1 = 120 + 50 + 300·0.16² + 200·0.24² … by
    // the parallel-axis rule, computed here independently of the builder.
    let (mb, mr, zb): (f64, f64, f64) = (300.0, 200.0, 0.4);
    let zc = mb * zb / (mb + mr);
    let shift = mb * (zb - zc) * (zb - zc) + mr * zc * zc;
    let (i1, i2) = (120.0 + 50.0 + shift, 150.0 + 50.0 + shift);
    let omega = 80.0 * 6.0 / (i1 * i2).sqrt();
    let rep = analyze_vehicle(&v, &VehicleOptions::default()).unwrap();
    approx::assert_relative_eq!(rep.nutation().frequency, omega, max_relative = 1e-12);
    approx::assert_relative_eq!(rep.inertial_nutation_frequency, omega, max_relative = 1e-12);
    assert_eq!(rep.cyclic, ["alpha3", "alpha2", "alpha1", "rotor.beta"]);
}

/// A bus at rest with a wheel whose axis u is tilted from a3 (a V-wheel): the rigid gyrostat
/// nutates at √(hᵀ J h / det J), h = I_a ω u, not at the a3 share of h over √(I1 I2). J is
/// the inertia about the mass centre, computed here by the parallel-axis rule: with the wheel
/// held at its rate by a speed loop it includes the wheel's axial inertia I_a u uᵀ; with the
/// wheel free it does not (the bus turns about u without turning the wheel), 0.45 % apart
/// here. Both the eigen-analysis of the builder's whole model and the reported frequency are
/// checked against the closed form. Tolerance 1e-12: both sides are a few dozen roundings
/// of O(1)-conditioned quantities (measured 4e-16).
#[test]
fn a_tilted_wheel_nutates_at_the_gyrostat_frequency() {
    for free in [true, false] {
        let mut v = gyrostat();
        let axis = Vector3::new(0.3, -0.2, 1.0);
        v.rotors[0].axis = axis.into();
        v.rotors[0].free = free;
        let u = axis.normalize();
        let (mb, mr) = (300.0, 200.0);
        let zc = mb * 0.4 / (mb + mr);
        let shift = |m: f64, d: Vector3<f64>| {
            (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * m
        };
        let axial = if free { 0.0 } else { 80.0 };
        let j = Matrix3::from_diagonal(&Vector3::new(120.0, 150.0, 90.0))
            + shift(mb, Vector3::new(0.0, 0.0, 0.4 - zc))
            + (Matrix3::identity() - u * u.transpose()) * 50.0
            + u * u.transpose() * axial
            + shift(mr, Vector3::new(0.0, 0.0, -zc));
        let h = u * (80.0 * 6.0);
        let omega = (h.dot(&(j * h)) / j.determinant()).sqrt();
        let rep = analyze_vehicle(&v, &VehicleOptions::default()).unwrap();
        approx::assert_relative_eq!(rep.nutation().frequency, omega, max_relative = 1e-12);
        approx::assert_relative_eq!(rep.inertial_nutation_frequency, omega, max_relative = 1e-12);
    }
}

/// A rigid single spinner about its major axis with unequal transverse moments
/// (I = diag(100, 120, 150) kg m², Ω = 2 rad/s): the body sees the nutation at
/// ν = Ω √((I3 − I1)(I3 − I2)/(I1 I2)) (Euler's equations linearized), prograde, so the
/// inertial frequency is Ω + ν; about the minor axis (I3 = 80) it is retrograde, Ω − ν. The
/// eigen-analysis gives ν; the report's inertial frequency must be Ω ± ν (the a3 momentum
/// over √(I1 I2) is 1.2 % off here).
#[test]
fn an_asymmetric_spinner_nutates_at_eulers_frequency() {
    for (i3, sense) in [(150.0, 1.0), (80.0, -1.0)] {
        let (i1, i2, spin): (f64, f64, f64) = (100.0, 120.0, 2.0);
        let v = spinner(diag(i1, i2, i3), spin);
        let nu = spin * ((i3 - i1) * (i3 - i2) / (i1 * i2)).sqrt();
        let rep = analyze_vehicle(&v, &VehicleOptions::default()).unwrap();
        approx::assert_relative_eq!(rep.nutation().frequency, nu, max_relative = 1e-12);
        approx::assert_relative_eq!(
            rep.inertial_nutation_frequency,
            spin + sense * nu,
            max_relative = 1e-12
        );
    }
}

/// A rigid spin about the intermediate axis (I = diag(100, 120, 110) kg m², Ω = 2 rad/s) has
/// no nutation oscillation: the linearized gyrostat's c₂ = Ω²(I3 − I1)(I3 − I2)/(I1 I2) is
/// negative, the eigen-analysis finds a real pair ±Ω√(−c₂/Ω²) (the tumbling instability), and
/// the frequency falls back to the documented estimate |H·a3|/√(I1 I2) = I3 Ω/√(I1 I2).
#[test]
fn an_intermediate_axis_spin_falls_back_to_the_a3_estimate() {
    let (i1, i2, i3, spin): (f64, f64, f64, f64) = (100.0, 120.0, 110.0, 2.0);
    let v = spinner(diag(i1, i2, i3), spin);
    approx::assert_relative_eq!(
        v.inertial_nutation_frequency().unwrap(),
        i3 * spin / (i1 * i2).sqrt(),
        max_relative = 1e-12
    );
    let growth = spin * ((i3 - i1) * (i2 - i3) / (i1 * i2)).sqrt();
    let top = spectrum(&v)
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max);
    approx::assert_relative_eq!(top, growth, max_relative = 1e-9);
}

/// The paper's satellite as a vehicle with its fuel locked in the rotor: the locked fuel
/// spins with the rotor, so its axial inertia is in the rotor's momentum and the frequency
/// is the paper's ω_N = R ω_s (Eq. 3) as with active fuel.
#[test]
fn locked_fuel_spins_with_its_rotor() {
    let mut desc = Spacecraft::default();
    desc.satellite.fuel.mode = nutate_damping::BodyMode::Locked;
    let sat = desc.resolve().unwrap();
    let v = Vehicle::from_satellite(&sat).unwrap();
    approx::assert_relative_eq!(
        v.inertial_nutation_frequency().unwrap(),
        sat.nutation_frequency,
        max_relative = 1e-12
    );
}

/// A pendulum damper on the spin axis of a spinner (2 kg on a 0.2 m arm hinged 0.8 m up,
/// k = 5 N m/rad, c_d = 20 N s/m): an energy sink.
fn sink(mode: nutate_damping::BodyMode) -> PendulumDamper {
    PendulumDamper {
        name: "sink".into(),
        on: "bus".into(),
        pendulum: DamperConfig {
            mode,
            mass: 2.0,
            arm_length: 0.2,
            hinge_position: [0.0, 0.0, 0.8],
            arm_direction: [0.0, 0.0, 1.0],
            spring: DamperSpring::Stiffness(5.0),
            damping_coefficient: 20.0,
        },
    }
}

/// A single-spin rigid body with a pendulum damper on its spin axis (an energy sink): spin
/// about the major axis is asymptotically stable, about the minor axis the nutation grows
/// (the energy-sink rule; Likins 1967), and with the damper locked the body-frame nutation
/// frequency is |I3/I_t − 1| Ω (torque-free symmetric top, about the system mass centre).
#[test]
fn a_single_spinner_obeys_the_major_axis_rule() {
    let spinner = |i3: f64, mode: nutate_damping::BodyMode| Vehicle {
        dampers: vec![sink(mode)],
        ..spinner(diag(100.0, 100.0, i3), 3.0)
    };
    use nutate_damping::BodyMode::{Active, Locked};
    let opts = VehicleOptions::default();
    let major = analyze_vehicle(&spinner(140.0, Active), &opts).unwrap();
    let minor = analyze_vehicle(&spinner(70.0, Active), &opts).unwrap();
    assert!(
        major.nutation().re < 0.0 && major.verdict.unstable_modes.is_empty(),
        "{:?}",
        major.nutation()
    );
    assert!(
        minor.nutation().re > 0.0 && !minor.verdict.unstable_modes.is_empty(),
        "{:?}",
        minor.nutation()
    );
    for i3 in [140.0, 70.0] {
        let locked = spinner(i3, Locked);
        let mp = locked.mass_properties().unwrap();
        let j = mp.inertia.matrix();
        let want = (j[(2, 2)] / j[(0, 0)] - 1.0).abs() * 3.0;
        let rep = analyze_vehicle(&locked, &opts).unwrap();
        approx::assert_relative_eq!(rep.nutation().frequency, want, max_relative = 1e-10);
        assert!(rep.nutation().re.abs() < 1e-12, "{:?}", rep.nutation());
    }
}

/// A rigid appendage equals the same mass properties added to the bus as a body.
#[test]
fn a_rigid_appendage_equals_the_same_mass_as_a_body() {
    let turn = nutate_kinematics::EulerSequence::S321;
    let angles = [0.3, -0.2, 0.5];
    let (mass, centre, j) = (
        12.0,
        Vector3::new(1.5, 0.1, 0.0),
        Matrix3::from_diagonal(&Vector3::new(0.4, 9.0, 9.2)),
    );
    // Balance: two opposite appendages keep the spin axis principal.
    let app = |name: &str, at: [f64; 3], angles: [f64; 3]| Appendage {
        name: name.into(),
        on: "bus".into(),
        position: at,
        orientation: Orientation::Euler {
            sequence: turn,
            angles,
        },
        damping_ratios: Vec::new(),
        retained_modes: None,
        residual_flexibility: false,
        model: AppendageModel::Rigid {
            mass,
            centre: centre.into(),
            inertia: [0, 1, 2].map(|r| [j[(r, 0)], j[(r, 1)], j[(r, 2)]]),
        },
    };
    let mut a = gyrostat();
    let neg = [angles[0] + std::f64::consts::PI, -angles[1], -angles[2]];
    a.appendages = vec![
        app("a", [0.8, 0.0, 0.3], angles),
        app("b", [-0.8, 0.0, 0.3], neg),
    ];
    let mut b = gyrostat();
    for p in &a.appendages {
        let cp = p.orientation.dcm("x").unwrap();
        let at = Vector3::from(p.position) + cp.transpose() * centre;
        let jj = cp.transpose() * j * cp;
        b.bodies.push(Body {
            name: p.name.clone(),
            mass,
            centre: at.into(),
            inertia: [0, 1, 2].map(|r| [jj[(r, 0)], jj[(r, 1)], jj[(r, 2)]]),
        });
    }
    let (sa, sb) = (spectrum(&a), spectrum(&b));
    contains(&sa, &sb, 1e-11);
    contains(&sb, &sa, 1e-11);
}

/// Bad input is refused naming the field: a bus inertia that is not positive definite, a
/// rotor axis of zero length, an appendage on an unknown carrier, a repeated name, a
/// non-orthonormal DCM.
/// A part on a rotor turns with it relative to the bus: off the spin axis its equations are
/// periodic, and the refusal names its mount and says why, with the builder's finding as the
/// source. The same part on the axis, axisymmetric about it, linearizes.
#[test]
fn a_part_turning_with_a_rotor_off_its_axis_is_refused_as_periodic() {
    let with_box = |centre: [f64; 3]| {
        let mut v = gyrostat();
        v.appendages.push(mounted(
            "box",
            "rotor",
            AppendageModel::Rigid {
                mass: 5.0,
                centre,
                inertia: diag(0.1, 0.1, 0.2),
            },
        ));
        v
    };
    let err = with_box([0.5, 0.0, 0.0]).linearize().unwrap_err();
    match &err {
        SpacecraftError::Periodic {
            field,
            part,
            rotor,
            source,
        } => {
            assert_eq!(field, "vehicle.appendages[0].on");
            assert_eq!((part.as_str(), rotor.as_str()), ("box", "rotor"));
            assert!(
                matches!(
                    **source,
                    nutate_lagrange::LagrangeError::TimeDependent { .. }
                ),
                "{source}"
            );
        }
        other => panic!("expected a periodic-equations refusal, got {other}"),
    }
    assert!(err.to_string().contains("periodic in time"), "{err}");
    with_box([0.0, 0.0, 0.3]).linearize().unwrap();
}

#[test]
fn bad_descriptions_name_their_field() {
    let problems = |v: &Vehicle| {
        v.validate()
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("\n")
    };
    let mut v = gyrostat();
    v.bus.inertia = diag(10.0, 10.0, 0.0);
    assert!(
        problems(&v).contains("vehicle.bus.inertia"),
        "{}",
        problems(&v)
    );
    let mut v = gyrostat();
    v.rotors[0].axis = [0.0; 3];
    assert!(
        problems(&v).contains("vehicle.rotors[0].axis"),
        "{}",
        problems(&v)
    );
    let mut v = gyrostat();
    let rigid = AppendageModel::Rigid {
        mass: 1.0,
        centre: [1.0, 0.0, 0.0],
        inertia: diag(0.0, 0.1, 0.1),
    };
    v.appendages.push(mounted("mast", "arm", rigid.clone()));
    assert!(
        problems(&v).contains("vehicle.appendages[0].on"),
        "{}",
        problems(&v)
    );
    v.appendages[0].on = "rotor".into();
    v.appendages[0].name = "rotor".into();
    assert!(
        problems(&v).contains("vehicle.appendages[0].name"),
        "{}",
        problems(&v)
    );
    v.appendages[0].name = "mast".into();
    v.appendages[0].orientation = Orientation::Dcm {
        dcm: diag(1.0, 1.0, 1.1),
    };
    assert!(
        problems(&v).contains("vehicle.appendages[0].orientation"),
        "{}",
        problems(&v)
    );
    // An active pendulum damper on a rotor would turn relative to the bus: refused by name
    // (the builder would only find periodic coefficients); locked, it is a point mass there.
    let mut w = gyrostat();
    w.dampers.push(PendulumDamper {
        on: "rotor".into(),
        ..sink(nutate_damping::BodyMode::Active)
    });
    assert!(
        problems(&w).contains("vehicle.dampers[0].on") && problems(&w).contains("periodic"),
        "{}",
        problems(&w)
    );
    w.dampers[0].pendulum.mode = nutate_damping::BodyMode::Locked;
    assert!(problems(&w).is_empty(), "{}", problems(&w));
    assert!(w.linearize().is_ok());
    // And the builder is never reached with them: the first problem is the error.
    assert!(
        v.linearize()
            .unwrap_err()
            .to_string()
            .contains("vehicle.appendages[0].orientation")
    );
}

/// Each step of the mode-convergence study is the paper model with that many modes per class
/// (an independent path: the hand-derived transverse model), and the reported change is the
/// step's relative difference.
#[test]
fn mode_convergence_steps_are_the_truncated_models() {
    let mut flex = Spacecraft::default();
    flex.satellite.flexible = FlexibleConfig::new(ModeCounts::new(1, 1, 1), 0.0);
    let v = Vehicle::from_satellite(&flex.resolve().unwrap()).unwrap();
    let steps =
        nutate_stability::vehicle::mode_convergence(&v, 3, &VehicleOptions::default()).unwrap();
    assert_eq!(
        steps.iter().map(|s| s.total_modes).collect::<Vec<_>>(),
        [6, 12, 18]
    );
    for (k, s) in steps.iter().enumerate() {
        let mut d = flex.clone();
        d.satellite.flexible.modes = ModeCounts::new(k + 1, k + 1, k + 1);
        let opts = nutate_stability::AnalysisOptions {
            assembly: nutate_spacecraft::AssemblyKind::Reference,
            ..Default::default()
        };
        let n = nutate_stability::analyze(&d, &opts)
            .unwrap()
            .nutation()
            .clone();
        assert!(
            (s.re - n.re).abs() < 1e-8 * n.frequency && (s.im - n.im).abs() < 1e-8 * n.frequency,
            "{s:?} vs {n:?}"
        );
    }
    let (a, b) = (&steps[0], &steps[1]);
    let want = (b.re - a.re).hypot(b.im - a.im) / b.re.hypot(b.im);
    approx::assert_relative_eq!(b.change.unwrap(), want, max_relative = 1e-12);
    assert!(a.change.is_none());
}

/// A modal appendage with very stiff modes equals its rigid version: a 4 kg tip body on a
/// massless boom along the spin axis of a spinner with an energy sink, its two transverse
/// modes at ω_b, against the same mass as a rigid appendage. The modes' quasi-static response
/// changes the nutation eigenvalue by O((ω_N/ω_b)²); with ω_b = 1e4 rad/s and ω_N ≈ 1 rad/s
/// that is ~1e-8, checked at 1e-6. With ω_b = 3 rad/s (near the nutation) the answer moves
/// by far more: the check can fail.
#[test]
fn a_stiff_modal_appendage_equals_its_rigid_version() {
    use nutate_core::{AppendageMode, ModalData, SpinIntegrals};
    // The tip a small sphere (radius 5 cm): the builder takes no body with a zero moment.
    let (m, z) = (4.0, 1.2);
    let j_tip = 0.4 * m * 0.05 * 0.05;
    let tip = |omega_b: f64| {
        let r = Vector3::new(0.0, 0.0, z);
        let modes: Vec<AppendageMode> = [Vector3::x(), Vector3::y()]
            .iter()
            .enumerate()
            .map(|(i, e)| AppendageMode {
                name: format!("bend{i}"),
                frequency: omega_b,
                modal_mass: m,
                momentum: m * e,
                angular_momentum: m * r.cross(e),
            })
            .collect();
        let dirs = [Vector3::x(), Vector3::y()];
        let spin_integrals = Some(SpinIntegrals {
            shape_moments: dirs.iter().map(|e| m * r * e.transpose()).collect(),
            shape_products: (0..4)
                .map(|k| m * dirs[k / 2] * dirs[k % 2].transpose())
                .collect(),
        });
        let point = m * (r.norm_squared() * Matrix3::identity() - r * r.transpose());
        let data = ModalData {
            mass: m,
            first_moment: m * r,
            inertia: point + Matrix3::identity() * j_tip,
            modes,
            spin_integrals,
        };
        AppendageModel::Modal { data }
    };
    let spinner = |model: AppendageModel| Vehicle {
        bus: Bus {
            mass: 400.0,
            centre: [0.0; 3],
            inertia: diag(100.0, 100.0, 140.0),
            spin_rate: 3.0,
        },
        appendages: vec![Appendage {
            name: "boom".into(),
            on: "bus".into(),
            position: [0.0, 0.0, 0.5],
            orientation: Orientation::default(),
            damping_ratios: vec![0.01],
            retained_modes: None,
            residual_flexibility: false,
            model,
        }],
        dampers: vec![sink(nutate_damping::BodyMode::Active)],
        ..Vehicle::default()
    };
    let rigid = spinner(AppendageModel::Rigid {
        mass: m,
        centre: [0.0, 0.0, z],
        inertia: diag(j_tip, j_tip, j_tip),
    });
    let opts = VehicleOptions::default();
    let n_rigid = analyze_vehicle(&rigid, &opts).unwrap().nutation().clone();
    let close = |omega_b: f64| {
        let n = analyze_vehicle(&spinner(tip(omega_b)), &opts)
            .unwrap()
            .nutation()
            .clone();
        (n.re - n_rigid.re).hypot(n.im - n_rigid.im) / n_rigid.frequency
    };
    assert!(close(1e4) < 1e-6, "{}", close(1e4));
    assert!(close(3.0) > 1e-3, "{}", close(3.0));
}
