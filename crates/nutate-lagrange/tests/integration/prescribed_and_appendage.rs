//! Prescribed rotor spin and the Eq. 11 transformation (periodic coefficients removed, Eq. 12
//! forces reproduced), the modal appendage against the one-mode closed form, and the
//! mass-centre correction of Eq. 7.

use crate::common::{
    FuelTorque, Gyrostat, base_gyrostat, despun_tilts, eigenvalues, gyrostat, has_eigenvalue,
};
use approx::assert_relative_eq;
use nalgebra::{Complex, Matrix3, Vector3};
use nutate_lagrange::components::{AppendageMode, ModalAppendage, ModalData, Particle, RigidBody};
use nutate_lagrange::{
    Angle, Axis, Context, FrameDef, FrameId, LagrangeError, MatrixKind, Offset, System,
};
use std::sync::Arc;

/// Gyrostat plus a symmetric fuel body tilting relative to the rotor, by `(φ2, φ1)` angles
/// that are either coordinates (`despun = false`) or Eq. 11 functions of ξ.
fn with_fuel(despun: bool, d_f: f64) -> System {
    let g = base_gyrostat();
    let mut sys = gyrostat(&g);
    let rotor = sys.frame_id("rotor").unwrap();
    let beta = sys.registry().find("beta").unwrap();
    let x1 = sys.add_coordinate("xi1", "fuel").unwrap();
    let x2 = sys.add_coordinate("xi2", "fuel").unwrap();
    let spin = g.spin;
    let (a1, a2) = if despun {
        let f1 = move |ctx: &Context<'_>| Ok(despun_tilts(ctx, spin, beta, [x1, x2])?[0].clone());
        let f2 = move |ctx: &Context<'_>| Ok(despun_tilts(ctx, spin, beta, [x1, x2])?[1].clone());
        (Angle::Custom(Arc::new(f1)), Angle::Custom(Arc::new(f2)))
    } else {
        (Angle::Coordinate(x1), Angle::Coordinate(x2))
    };
    let fuel = sys
        .add_frame(
            FrameDef::new("fuel", Some(rotor))
                .rotate(Axis::Two, a2)
                .rotate(Axis::One, a1),
        )
        .unwrap();
    let i_f = Matrix3::from_diagonal(&Vector3::new(6.0, 6.0, 9.0));
    sys.add(RigidBody::new("fuel", fuel, 80.0, Vector3::zeros(), i_f).unwrap());
    if despun && d_f > 0.0 {
        sys.add(FuelTorque {
            d_f,
            spin,
            beta,
            xi: [x1, x2],
        });
    }
    sys
}

#[test]
fn rotor_fixed_fuel_coordinates_have_periodic_coefficients() {
    match with_fuel(false, 0.0).linearize() {
        Err(LagrangeError::TimeDependent { .. }) => {}
        other => panic!("expected periodic coefficients, got {other:?}"),
    }
}

#[test]
fn eq11_removes_periodic_coefficients_and_gives_eq12() {
    let d_f = 2.5;
    let lin = with_fuel(true, d_f).linearize().unwrap();
    let e = |k, r, c| lin.entry(k, r, c).unwrap();
    // Fuel tilt in despun axes is b = a + ξ: M couples (α1, ξ1) and (α2, ξ2) by the fuel's
    // transverse inertia about its own centre.
    assert_relative_eq!(e(MatrixKind::Mass, "xi1", "xi1"), 6.0, max_relative = 1e-13);
    assert_relative_eq!(
        e(MatrixKind::Mass, "alpha1", "xi1").abs(),
        6.0,
        max_relative = 1e-13
    );
    assert!(e(MatrixKind::Mass, "alpha1", "xi2").abs() < 1e-12);
    // Eq. 12: Q_ξ1 = −D_f(ξ̇1 + ω_s ξ2), Q_ξ2 = −D_f(ξ̇2 − ω_s ξ1).
    assert_relative_eq!(
        e(MatrixKind::Damping, "xi1", "xi1"),
        d_f,
        max_relative = 1e-13
    );
    assert_relative_eq!(
        e(MatrixKind::Damping, "xi2", "xi2"),
        d_f,
        max_relative = 1e-13
    );
    assert_relative_eq!(
        e(MatrixKind::Circulatory, "xi1", "xi2"),
        d_f * 7.65,
        max_relative = 1e-13
    );
    assert_relative_eq!(
        e(MatrixKind::Circulatory, "xi2", "xi1"),
        -d_f * 7.65,
        max_relative = 1e-13
    );
    // The fuel's spin momentum h_f = I_f3 ω_s gyroscopically couples the despun tilts ξ.
    assert_relative_eq!(
        e(MatrixKind::Gyroscopic, "xi1", "xi2").abs(),
        9.0 * 7.65,
        max_relative = 1e-13
    );
}

#[test]
fn asymmetric_rotor_is_time_dependent() {
    let mut sys = System::new();
    let a1 = sys.add_coordinate("alpha1", "nutation").unwrap();
    let p = sys
        .add_frame(FrameDef::new("platform", None).rotate(Axis::One, Angle::Coordinate(a1)))
        .unwrap();
    let r = sys
        .add_frame(FrameDef::new("rotor", Some(p)).rotate(
            Axis::Three,
            Angle::Spinning {
                rate: 3.0,
                phase: 0.0,
                perturbation: None,
            },
        ))
        .unwrap();
    sys.add(
        RigidBody::new(
            "platform",
            p,
            1.0,
            Vector3::zeros(),
            Matrix3::identity() * 10.0,
        )
        .unwrap(),
    );
    let ir = Matrix3::from_diagonal(&Vector3::new(4.0, 5.0, 6.0));
    sys.add(RigidBody::new("rotor", r, 1.0, Vector3::zeros(), ir).unwrap());
    assert!(matches!(
        sys.linearize(),
        Err(LagrangeError::TimeDependent { .. })
    ));
    // The check can be switched off; the coefficients are then those at t = 0.
    sys.set_time_samples(0);
    assert!(sys.linearize().is_ok());
}

fn one_mode(h_coef: f64, p: [f64; 3], m_eta: f64, omega_n: f64) -> ModalData {
    ModalData {
        mass: 10.0,
        first_moment: Vector3::zeros(),
        inertia: Matrix3::new(5.0, 0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 8.0),
        modes: vec![AppendageMode {
            name: "twist1".into(),
            frequency: omega_n,
            modal_mass: m_eta,
            momentum: Vector3::from(p),
            angular_momentum: Vector3::new(h_coef, 0.0, 0.0),
        }],
        spin_integrals: None,
    }
}

#[test]
fn one_flexible_mode_on_a_gyrostat() {
    let g = Gyrostat {
        rotor_offset: 0.0,
        ..base_gyrostat()
    };
    let (hc, m_eta, wn) = (3.0, 2.0, 3.4);
    let mut sys = gyrostat(&g);
    let p = sys.frame_id("platform").unwrap();
    let app = ModalAppendage::new(
        &mut sys,
        "array",
        "array",
        p,
        one_mode(hc, [0.0; 3], m_eta, wn),
    )
    .unwrap();
    sys.add(app);
    let lin = sys.linearize().unwrap();
    let i1 = g.platform[0] + g.rotor_transverse + 5.0;
    let i2 = g.platform[1] + g.rotor_transverse + 5.0;
    let h = g.rotor_axial * g.spin;
    // (I1 mη − H²) λ² − mη(I1 ωn² + h²/I2) λ + mη ωn² h²/I2 = 0 with λ = −s² (docs/flexible.md §2.1).
    let a = i1 * m_eta - hc * hc;
    let b = -m_eta * (i1 * wn * wn + h * h / i2);
    let c = m_eta * wn * wn * h * h / i2;
    let disc = (b * b - 4.0 * a * c).sqrt();
    let ev = eigenvalues(&lin);
    for lam in [(-b + disc) / (2.0 * a), (-b - disc) / (2.0 * a)] {
        let s = Complex::new(0.0, lam.sqrt());
        assert!(has_eigenvalue(&ev, s, 1e-9), "{ev:?} lacks {s}");
    }
    assert_relative_eq!(
        lin.entry(MatrixKind::Mass, "alpha1", "array.twist1")
            .unwrap()
            .abs(),
        hc,
        max_relative = 1e-13
    );
    assert_relative_eq!(
        lin.entry(MatrixKind::Stiffness, "array.twist1", "array.twist1")
            .unwrap(),
        m_eta * wn * wn,
        max_relative = 1e-13
    );
}

/// A rigid platform of inertia `ip` about axis 3 and mass `mp`, turning about 3 by the
/// coordinate `theta`; returns the system and the platform frame.
fn turning_platform(ip: f64, mp: f64) -> (System, FrameId) {
    let mut sys = System::new();
    let th = sys.add_coordinate("theta", "spin").unwrap();
    let f = sys
        .add_frame(FrameDef::new("platform", None).rotate(Axis::Three, Angle::Coordinate(th)))
        .unwrap();
    sys.add(
        RigidBody::new(
            "platform",
            f,
            mp,
            Vector3::zeros(),
            Matrix3::identity() * ip,
        )
        .unwrap(),
    );
    (sys, f)
}

#[test]
fn mass_centre_correction_rigid_and_modal() {
    // A platform turning about 3 carrying a particle at radius r: about the combined mass
    // centre the inertia is I_p + μ r², μ = m M/(m + M).
    let (ip, mp, m, r) = (20.0, 100.0, 5.0, 1.3);
    let (mut sys, f) = turning_platform(ip, mp);
    sys.add(Particle::new("mass", f, m, Offset::fixed(r, 0.0, 0.0)).unwrap());
    let inertial = sys.linearize().unwrap();
    assert_relative_eq!(inertial.mass[(0, 0)], ip + m * r * r, max_relative = 1e-14);
    sys.about_mass_centre(true);
    let free = sys.linearize().unwrap();
    assert_relative_eq!(
        free.mass[(0, 0)],
        ip + m * mp / (m + mp) * r * r,
        max_relative = 1e-14
    );

    // Appendage modal mass about the system mass centre: mη − |P|²/m_total (docs/flexible.md §1.4).
    let pvec = [0.0, 1.5, 0.4];
    let (mut sys, f) = turning_platform(ip, mp);
    let app =
        ModalAppendage::new(&mut sys, "array", "array", f, one_mode(0.0, pvec, 2.0, 1.0)).unwrap();
    sys.add(app);
    sys.about_mass_centre(true);
    let lin = sys.linearize().unwrap();
    let p2 = pvec.iter().map(|x| x * x).sum::<f64>();
    assert_relative_eq!(
        lin.mass[(1, 1)],
        2.0 - p2 / (mp + 10.0),
        max_relative = 1e-14
    );
}
