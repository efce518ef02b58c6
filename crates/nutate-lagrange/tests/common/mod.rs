//! Shared helpers for the integration tests: model builders and eigenvalues.
#![allow(dead_code)]

use nalgebra::{Complex, Matrix3, Vector3};
use nutate_kinematics::Real;
use nutate_lagrange::components::RigidBody;
use nutate_lagrange::{Angle, Axis, EulerSequence, FrameDef, LinearSystem, System};

/// Eigenvalues of the state matrix, sorted by (imaginary part, real part).
pub fn eigenvalues(lin: &LinearSystem) -> Vec<Complex<f64>> {
    let a = lin.state_matrix().expect("state matrix");
    let mut ev: Vec<Complex<f64>> = a.complex_eigenvalues().iter().copied().collect();
    ev.sort_by(|x, y| x.im.total_cmp(&y.im).then(x.re.total_cmp(&y.re)));
    ev
}

/// Whether some eigenvalue is within `tol` of `target`.
pub fn has_eigenvalue(ev: &[Complex<f64>], target: Complex<f64>, tol: f64) -> bool {
    ev.iter().any(|e| (e - target).norm() <= tol)
}

/// A torque-free rigid body spinning at `omega` about its body axis 3 (aligned with inertial
/// 3): body frame = R3(ω t + β) then R1(θ1), R2(θ2). Coordinates beta, theta1, theta2.
pub fn spinning_body(inertia: [f64; 3], omega: f64) -> System {
    let mut sys = System::new();
    let beta = sys.add_coordinate("beta", "spin").unwrap();
    let t1 = sys.add_coordinate("theta1", "transverse").unwrap();
    let t2 = sys.add_coordinate("theta2", "transverse").unwrap();
    let f = sys
        .add_frame(
            FrameDef::new("body", None)
                .rotate(
                    Axis::Three,
                    Angle::Spinning {
                        rate: omega,
                        phase: 0.3,
                        perturbation: Some(beta),
                    },
                )
                .rotate(Axis::One, Angle::Coordinate(t1))
                .rotate(Axis::Two, Angle::Coordinate(t2)),
        )
        .unwrap();
    let i = Matrix3::from_diagonal(&Vector3::from(inertia));
    sys.add(RigidBody::new("body", f, 10.0, Vector3::zeros(), i).unwrap());
    sys
}

/// Gyrostat parameters: platform (despun) and symmetric rotor on the platform's axis 3.
#[derive(Debug, Clone, Copy)]
pub struct Gyrostat {
    /// Platform principal inertias (kg m²).
    pub platform: [f64; 3],
    /// Rotor transverse inertia (kg m²).
    pub rotor_transverse: f64,
    /// Rotor axial inertia I_s (kg m²).
    pub rotor_axial: f64,
    /// Rotor spin rate relative to the platform ω_s (rad/s).
    pub spin: f64,
    /// Rotor mass-centre offset along platform axis 3 (m).
    pub rotor_offset: f64,
    /// Masses of platform and rotor (kg).
    pub masses: [f64; 2],
    /// Nominal platform attitude (α3, α2, α1) (rad).
    pub attitude: [f64; 3],
}

/// The gyrostat as a system: platform frame by 3-2-1 Euler angles (alpha3, alpha2, alpha1),
/// rotor frame = platform rotated about 3 by ω_s t + β.
pub fn gyrostat(g: &Gyrostat) -> System {
    let mut sys = System::new();
    let a3 = sys
        .add_coordinate_at("alpha3", "spin", g.attitude[0])
        .unwrap();
    let a2 = sys
        .add_coordinate_at("alpha2", "nutation", g.attitude[1])
        .unwrap();
    let a1 = sys
        .add_coordinate_at("alpha1", "nutation", g.attitude[2])
        .unwrap();
    let beta = sys.add_coordinate("beta", "spin").unwrap();
    let p = sys
        .add_frame(FrameDef::new("platform", None).euler(
            EulerSequence::S321,
            [
                Angle::Coordinate(a3),
                Angle::Coordinate(a2),
                Angle::Coordinate(a1),
            ],
        ))
        .unwrap();
    let r = sys
        .add_frame(FrameDef::new("rotor", Some(p)).rotate(
            Axis::Three,
            Angle::Spinning {
                rate: g.spin,
                phase: 0.0,
                perturbation: Some(beta),
            },
        ))
        .unwrap();
    let ip = Matrix3::from_diagonal(&Vector3::from(g.platform));
    let ir = Matrix3::from_diagonal(&Vector3::new(
        g.rotor_transverse,
        g.rotor_transverse,
        g.rotor_axial,
    ));
    sys.add(RigidBody::new("platform", p, g.masses[0], Vector3::zeros(), ip).unwrap());
    sys.add(
        RigidBody::new(
            "rotor",
            r,
            g.masses[1],
            Vector3::new(0.0, 0.0, g.rotor_offset),
            ir,
        )
        .unwrap(),
    );
    sys
}

/// Hand-written passive elementary rotation about axis 1, 2 or 3 (independent of the crate's
/// kinematics, for the second-method tests).
pub fn rot<S: Real>(axis: usize, a: &S) -> Matrix3<S> {
    let (c, s) = (a.cos(), a.sin());
    let (o, z) = (S::one(), S::zero());
    match axis {
        1 => Matrix3::new(
            o,
            z.clone(),
            z.clone(),
            z.clone(),
            c.clone(),
            s.clone(),
            z,
            -s,
            c,
        ),
        2 => Matrix3::new(
            c.clone(),
            z.clone(),
            -s.clone(),
            z.clone(),
            o,
            z.clone(),
            s,
            z,
            c,
        ),
        _ => Matrix3::new(
            c.clone(),
            s.clone(),
            z.clone(),
            -s,
            c,
            z.clone(),
            z.clone(),
            z,
            o,
        ),
    }
}
