//! Invariants of the general description over random spacecraft: a despun bus with random
//! rigid bodies, rotors on random axes, rigid appendages at random mounts and pendulum
//! dampers with random hinges and arms (every such vehicle has the nominal motion as a
//! solution: nothing spins but symmetric rotors about their own axes). Checked: M symmetric
//! positive definite, G skew, D symmetric ⪰ 0, K symmetric; the undamped spectrum closed
//! under λ → −λ; the spectrum unchanged by rotating the whole description (about a3 when it has
//! pendulum dampers, whose hinge axes are the carrier's a1, a2) and by relabelling (reordering)
//! its parts; the rigid nutation frequency's closed form equal to the rigid vehicle's only
//! oscillatory eigenvalue.
#![allow(clippy::field_reassign_with_default)]

use nalgebra::{DMatrix, Matrix3, Rotation3, Vector3};
use nutate_damping::{BodyMode, DamperConfig, DamperSpring};
use nutate_spacecraft::Vehicle;
use nutate_spacecraft::vehicle::{
    Appendage, AppendageModel, Body, Bus, Orientation, PendulumDamper, Rotor,
};
use nutate_stability::C64;
use nutate_stability::eigen::{Solver, eigenvalues};
use nutate_stability::vehicle::vehicle_state_space;
use proptest::prelude::*;

fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|r| [m[(r, 0)], m[(r, 1)], m[(r, 2)]])
}

/// A physical inertia tensor: principal moments (a, b, c) obeying the triangle inequality,
/// turned by `angles`.
fn inertia(moments: [f64; 3], angles: [f64; 3]) -> Matrix3<f64> {
    let [a, b, c] = moments;
    let m = [a + b, b + c, a + c]; // I_i ≤ I_j + I_k for any a, b, c ≥ 0
    let r = Rotation3::from_euler_angles(angles[0], angles[1], angles[2]);
    r.matrix() * Matrix3::from_diagonal(&Vector3::from(m)) * r.matrix().transpose()
}

prop_compose! {
    fn vec3(scale: f64)(x in -1.0..1.0f64, y in -1.0..1.0f64, z in -1.0..1.0f64) -> [f64; 3] {
        [scale * x, scale * y, scale * z]
    }
}

prop_compose! {
    fn angles()(x in -3.0..3.0f64, y in -1.5..1.5f64, z in -3.0..3.0f64) -> [f64; 3] { [x, y, z] }
}

prop_compose! {
    fn body(i: usize)(mass in 1.0..50.0f64, at in vec3(2.0), m in vec3(1.0), a in angles()) -> Body {
        let j = inertia(m.map(|x| 1.0 + 2.0 * x.abs()), a);
        Body { name: format!("box{i}"), mass, centre: at, inertia: rows(&j) }
    }
}

prop_compose! {
    fn rotor(i: usize)(axis in vec3(1.0), at in vec3(1.0), mass in 5.0..50.0f64, ia in 1.0..20.0f64, ratio in 0.55..2.0f64, rate in -20.0..20.0f64, free in any::<bool>()) -> Rotor {
        let axis = if axis.iter().all(|x| x.abs() < 0.1) { [0.0, 0.0, 1.0] } else { axis };
        Rotor { name: format!("rotor{i}"), position: at, axis, mass, axial_inertia: ia, transverse_inertia: ratio * ia, spin_rate: if rate.abs() < 0.5 { 5.0 } else { rate }, free }
    }
}

prop_compose! {
    fn appendage(i: usize)(at in vec3(2.0), a in angles(), mass in 1.0..20.0f64, c in vec3(1.5), m in vec3(1.0), ja in angles()) -> Appendage {
        Appendage {
            name: format!("panel{i}"),
            on: "bus".into(),
            position: at,
            orientation: Orientation::Euler { sequence: nutate_kinematics::EulerSequence::S321, angles: a },
            damping_ratios: Vec::new(),
            retained_modes: None,
            residual_flexibility: false,
            model: AppendageModel::Rigid { mass, centre: c, inertia: rows(&inertia(m.map(f64::abs), ja)) },
        }
    }
}

prop_compose! {
    fn damper(i: usize)(hinge in vec3(1.5), arm in vec3(1.0), k in 0.5..20.0f64, cd in 0.0..5.0f64) -> PendulumDamper {
        // The arm needs a component along a3 (nutate-damping's rule).
        let arm = [arm[0], arm[1], if arm[2].abs() < 0.2 { 0.5 } else { arm[2] }];
        PendulumDamper {
            name: format!("damper{i}"),
            on: "bus".into(),
            pendulum: DamperConfig { mode: BodyMode::Active, mass: 1.0, arm_length: 0.3, hinge_position: hinge, arm_direction: arm, spring: DamperSpring::Stiffness(k), damping_coefficient: cd },
        }
    }
}

prop_compose! {
    fn vehicle()(
        bm in vec3(1.0), ba in angles(), bc in vec3(0.5),
        bodies in prop::collection::vec(body(0), 0..3),
        rotors in prop::collection::vec(rotor(0), 1..3),
        apps in prop::collection::vec(appendage(0), 0..3),
        dampers in prop::collection::vec(damper(0), 0..3),
    ) -> Vehicle {
        let rename = |i: usize, s: &str| format!("{s}{i}");
        Vehicle {
            name: "random".into(),
            bus: Bus { mass: 200.0, centre: bc, inertia: rows(&inertia(bm.map(|x| 40.0 + 30.0 * x.abs()), ba)), spin_rate: 0.0 },
            bodies: bodies.into_iter().enumerate().map(|(i, b)| Body { name: rename(i, "box"), ..b }).collect(),
            rotors: rotors.into_iter().enumerate().map(|(i, r)| Rotor { name: rename(i, "rotor"), ..r }).collect(),
            appendages: apps.into_iter().enumerate().map(|(i, a)| Appendage { name: rename(i, "panel"), ..a }).collect(),
            dampers: dampers.into_iter().enumerate().map(|(i, d)| PendulumDamper { name: rename(i, "damper"), ..d }).collect(),
            fuel: Vec::new(),
        }
    }
}

/// The whole description turned by R (bus axes rotated: every vector and tensor of the
/// description expressed in the turned axes).
fn rotated(v: &Vehicle, r: &Matrix3<f64>) -> Vehicle {
    let vec = |x: [f64; 3]| -> [f64; 3] { (r * Vector3::from(x)).into() };
    let ten = |j: [[f64; 3]; 3]| rows(&(r * Matrix3::from_fn(|a, b| j[a][b]) * r.transpose()));
    let mut w = v.clone();
    w.bus.centre = vec(w.bus.centre);
    w.bus.inertia = ten(w.bus.inertia);
    for b in &mut w.bodies {
        b.centre = vec(b.centre);
        b.inertia = ten(b.inertia);
    }
    for rt in &mut w.rotors {
        rt.position = vec(rt.position);
        rt.axis = vec(rt.axis);
    }
    for a in &mut w.appendages {
        a.position = vec(a.position);
        let c = a.orientation.dcm("x").unwrap() * r.transpose();
        a.orientation = Orientation::Dcm { dcm: rows(&c) };
    }
    for d in &mut w.dampers {
        d.pendulum.hinge_position = vec(d.pendulum.hinge_position);
        d.pendulum.arm_direction = vec(d.pendulum.arm_direction);
    }
    w
}

fn spectrum(v: &Vehicle) -> Vec<C64> {
    let (sys, _) = vehicle_state_space(v).unwrap();
    eigenvalues(&sys.a, Solver::Auto).unwrap()
}

/// Each eigenvalue of `a` has a partner in `b` within `tol` of the largest |λ|.
fn same_spectrum(a: &[C64], b: &[C64], tol: f64) -> Result<(), TestCaseError> {
    let scale = a.iter().map(|z| z.norm()).fold(1.0, f64::max);
    prop_assert_eq!(a.len(), b.len());
    for l in a {
        let d = b
            .iter()
            .map(|x| (x - l).norm())
            .fold(f64::INFINITY, f64::min);
        prop_assert!(
            d <= tol * scale,
            "{} has no partner within {:e} (nearest {:e})",
            l,
            tol * scale,
            d
        );
    }
    Ok(())
}

fn sym_err(m: &DMatrix<f64>, skew: bool) -> f64 {
    let t = if skew {
        m + m.transpose()
    } else {
        m - m.transpose()
    };
    t.amax() / m.amax().max(1e-300)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn matrices_have_their_structure(v in vehicle()) {
        let lin = v.linearize().unwrap();
        let m = &lin.model;
        // The builder forms each matrix from a quadratic form's Hessian (symmetric by
        // construction) or its antisymmetric part: rounding only, 1e-12 relative.
        prop_assert!(sym_err(&m.mass, false) < 1e-12);
        prop_assert!(sym_err(&m.stiffness, false) < 1e-12);
        prop_assert!(sym_err(&m.damping, false) < 1e-12);
        prop_assert!(m.gyroscopic.amax() == 0.0 || sym_err(&m.gyroscopic, true) < 1e-12);
        let e = m.mass.clone().symmetric_eigen().eigenvalues;
        prop_assert!(e.min() > 0.0, "M not positive definite: {}", e.min());
        let d = m.damping.clone().symmetric_eigen().eigenvalues;
        prop_assert!(d.min() >= -1e-12 * m.damping.amax().max(1e-300), "D not PSD: {}", d.min());
    }

    #[test]
    fn undamped_spectra_are_symmetric_and_placement_free(v in vehicle(), a in angles()) {
        let mut free = v.clone();
        for d in &mut free.dampers { d.pendulum.damping_coefficient = 0.0; }
        let s = spectrum(&free);
        let mirrored: Vec<C64> = s.iter().map(|z| -z).collect();
        // Eigenvalue condition numbers of these small models stay below ~1e4: 1e-9 of the
        // largest |λ| is rounding, not physics.
        same_spectrum(&s, &mirrored, 1e-9)?;
        // A pendulum damper swings about its carrier's axes a1 and a2 (the paper's damper, as
        // nutate-damping defines it), not about axes tied to its arm: with dampers only turns
        // about a3 leave the model unchanged.
        let r = if v.dampers.is_empty() {
            *Rotation3::from_euler_angles(a[0], a[1], a[2]).matrix()
        } else {
            *Rotation3::from_axis_angle(&Vector3::z_axis(), a[0]).matrix()
        };
        same_spectrum(&spectrum(&v), &spectrum(&rotated(&v, &r)), 1e-9)?;
        let mut shuffled = v.clone();
        shuffled.bodies.reverse();
        shuffled.rotors.reverse();
        shuffled.appendages.reverse();
        shuffled.dampers.reverse();
        same_spectrum(&spectrum(&v), &spectrum(&shuffled), 1e-9)?;
    }

    /// The rigid vehicle (dampers removed) has one oscillatory mode, the nutation of the
    /// torque-free gyrostat, and `inertial_nutation_frequency` (its closed form, the bus at
    /// rest here) is that mode's frequency for rotors on any axes, held or free: the 3 × 3
    /// gyrostat formula against the eigenvalues of the builder's whole model. Tolerance as
    /// above: 1e-9 of the frequency is rounding in models of condition ≤ 1e4.
    #[test]
    fn the_rigid_nutation_frequency_is_the_gyrostat_eigenvalue(v in vehicle()) {
        let mut rigid = v.clone();
        rigid.dampers.clear();
        let omega = rigid.inertial_nutation_frequency().unwrap();
        let top = spectrum(&rigid).iter().map(|z| z.im.abs()).fold(0.0, f64::max);
        prop_assert!((top - omega).abs() <= 1e-9 * omega, "eigenvalue {top}, formula {omega}");
    }
}
