//! The series scalar against exact functions (truncation error is third order), explicit time
//! dependence handled exactly, and every bad input rejected with a typed error.

use approx::assert_relative_eq;
use nalgebra::{Matrix3, Vector3};
use nutate_kinematics::Real;
use nutate_lagrange::components::{
    AppendageMode, CoordinateInertia, CoordinateSpring, ModalAppendage, ModalData, PointSpring,
    RigidBody,
};
use nutate_lagrange::{
    Angle, Axis, Component, Context, Contribution, EulerSequence, FrameDef, Jet, LagrangeError,
    Series, System,
};
use proptest::prelude::*;

/// f(x) = sin(a + x0)·cos(x1 − x2) / (2 + x0 x1) + sqrt(3 + x2 + x0²), in series and in f64.
fn f_series(a: f64, x: &[Series; 3]) -> Series {
    let num = (x[0].clone() + a).sin() * (x[1].clone() - x[2].clone()).cos();
    let den = x[0].clone() * x[1].clone() + 2.0;
    num / den + (x[2].clone() + x[0].clone() * x[0].clone() + 3.0).sqrt()
}

fn f_exact(a: f64, x: &[f64; 3]) -> f64 {
    (a + x[0]).sin() * (x[1] - x[2]).cos() / (2.0 + x[0] * x[1]) + (3.0 + x[2] + x[0] * x[0]).sqrt()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// The series agrees with the function to third order: |error| ≤ C ε³ at ε = 1e-1, 1e-2,
    /// 1e-3 along a direction of norm ≤ √3. The third derivatives of f are below ~10 on this
    /// domain, so C = 50 is a safe bound, while any wrong first- or second-order coefficient c
    /// shows as c ε or c ε² and fails at ε = 1e-3 unless |c| < 5e-5.
    #[test]
    fn series_is_the_second_order_taylor_polynomial(
        a in -3.0..3.0f64,
        d in prop::array::uniform3(-1.0..1.0f64),
    ) {
        let x: [Series; 3] = core::array::from_fn(|i| Series::variable(3, i, 0.0));
        let s = f_series(a, &x);
        assert_relative_eq!(s.value(), f_exact(a, &[0.0; 3]), max_relative = 1e-15);
        for eps in [1e-1, 1e-2, 1e-3] {
            let p = [d[0] * eps, d[1] * eps, d[2] * eps];
            let err = (s.eval(&p) - f_exact(a, &p)).abs();
            prop_assert!(err <= 50.0 * eps * eps * eps + 1e-15, "error {err} at ε = {eps}");
        }
    }
}

#[test]
fn series_derivatives_and_singular_operations() {
    let x = Series::variable(2, 0, 1.0);
    let y = Series::variable(2, 1, 0.0);
    let f = x.clone() * x.clone() * y.clone() + x.clone() * y.clone();
    // f = (1+δx)²δy + (1+δx)δy → gradient (0, 2), Hessian xy entry 3 (cubic dropped).
    assert!(f.gradient(0).abs() < 1e-15);
    assert_relative_eq!(f.gradient(1), 2.0);
    assert_relative_eq!(f.hessian(0, 1), 3.0);
    assert_relative_eq!(f.partial(1).gradient(0), 3.0);
    // Division by a series with zero constant term and sqrt of zero are flagged non-finite.
    assert!(!(x.clone() / y.clone()).is_finite());
    assert!(!y.sqrt().is_finite());
    assert!((x.clone() / (x.clone() + 1.0)).is_finite());
}

/// L = ½q̇² − ½q² + d/dt(½ a(t) q²): the total derivative must not change the equation
/// q̈ + q = 0 although it puts periodic terms into L.
struct TotalDerivative {
    q: nutate_lagrange::CoordId,
    omega: f64,
}

impl Component for TotalDerivative {
    fn name(&self) -> &str {
        "total derivative"
    }
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let t = ctx.time();
        let (a, adot) = ((self.omega * t).sin(), self.omega * (self.omega * t).cos());
        let q = ctx.q(self.q)?;
        let qd = ctx.qdot(self.q)?;
        out.add_kinetic((&q * &qd).scale(a) + (&q * &q).scale(0.5 * adot));
        Ok(())
    }
}

#[test]
fn explicit_time_dependence_of_a_total_derivative_cancels() {
    let mut sys = System::new();
    let q = sys.add_coordinate("q", "osc").unwrap();
    sys.add(CoordinateInertia::new(q, 1.0).unwrap());
    sys.add(CoordinateSpring::new(q, 1.0, 0.0).unwrap());
    sys.add(TotalDerivative { q, omega: 2.3 });
    sys.set_reference_time(0.4);
    let lin = sys.linearize().unwrap();
    // Richardson time differences: error ~1e-12 of ω·a (see System::time_step).
    assert_relative_eq!(lin.stiffness[(0, 0)], 1.0, max_relative = 1e-9);
    assert!(lin.damping[(0, 0)].abs() < 1e-9);
}

#[test]
fn bad_inputs_are_typed_errors() {
    let mut sys = System::new();
    let a = sys.add_coordinate("a", "g").unwrap();
    assert!(matches!(
        sys.add_coordinate("a", "h"),
        Err(LagrangeError::DuplicateName { .. })
    ));
    let f = sys.add_frame(FrameDef::new("f", None)).unwrap();
    assert!(matches!(
        sys.add_frame(FrameDef::new("f", None)),
        Err(LagrangeError::DuplicateName { .. })
    ));
    let later = nutate_lagrange::FrameId(7);
    assert!(matches!(
        sys.add_frame(FrameDef::new("g", Some(later))),
        Err(LagrangeError::FrameOrder { .. })
    ));
    // Degenerate inertia: triangle inequality, negative moment, asymmetry.
    for i in [
        Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 3.0)),
        Matrix3::from_diagonal(&Vector3::new(-1.0, 2.0, 2.0)),
        Matrix3::new(1.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        Matrix3::zeros(),
    ] {
        assert!(matches!(
            RigidBody::new("b", f, 1.0, Vector3::zeros(), i),
            Err(LagrangeError::DegenerateInertia { .. })
        ));
    }
    assert!(matches!(
        RigidBody::new("b", f, 0.0, Vector3::zeros(), Matrix3::identity()),
        Err(LagrangeError::InvalidParameter { .. })
    ));
    // Modal data with a non-positive modal mass.
    let data = ModalData {
        mass: 10.0,
        first_moment: Vector3::zeros(),
        inertia: Matrix3::new(5.0, 0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 8.0),
        modes: vec![AppendageMode {
            name: "m1".into(),
            frequency: 1.0,
            modal_mass: 0.0,
            momentum: Vector3::zeros(),
            angular_momentum: Vector3::zeros(),
        }],
        spin_integrals: None,
    };
    match ModalAppendage::new(&mut sys, "w", "array", f, data) {
        Err(LagrangeError::NonPositiveModalMass {
            mode: 0,
            modal_mass,
            ..
        }) => assert!(modal_mass <= 0.0),
        other => panic!("{other:?}"),
    }
    // A coordinate nothing gives inertia to: the mass matrix is singular.
    sys.add(CoordinateSpring::new(a, 1.0, 0.0).unwrap());
    assert!(matches!(
        sys.linearize(),
        Err(LagrangeError::SingularMassMatrix { .. })
    ));
}

#[test]
fn expansions_about_singular_points_are_errors() {
    // 3-2-1 Euler angles at gimbal lock (α2 = π/2): α1 and α3 turn about the same axis.
    let mut sys = System::new();
    let ids: Vec<_> = ["a3", "a2", "a1"]
        .iter()
        .zip([0.0, std::f64::consts::FRAC_PI_2, 0.0])
        .map(|(n, v)| sys.add_coordinate_at(n, "att", v).unwrap())
        .collect();
    let f = sys
        .add_frame(FrameDef::new("body", None).euler(
            EulerSequence::S321,
            [
                Angle::Coordinate(ids[0]),
                Angle::Coordinate(ids[1]),
                Angle::Coordinate(ids[2]),
            ],
        ))
        .unwrap();
    sys.add(
        RigidBody::new(
            "b",
            f,
            1.0,
            Vector3::zeros(),
            Matrix3::from_diagonal(&Vector3::new(2.0, 3.0, 4.0)),
        )
        .unwrap(),
    );
    match sys.linearize() {
        Err(LagrangeError::SingularMassMatrix { min_eigenvalue, .. }) => {
            assert!(min_eigenvalue.abs() < 1e-12)
        }
        other => panic!("{other:?}"),
    }
    // A spring whose ends coincide: its length has no expansion.
    let mut sys = System::new();
    let x = sys.add_coordinate("x", "g").unwrap();
    let g = sys
        .add_frame(FrameDef::new("g", None).rotate(Axis::One, Angle::Coordinate(x)))
        .unwrap();
    sys.add(CoordinateInertia::new(x, 1.0).unwrap());
    sys.add(
        PointSpring::new(
            "s",
            (g, Vector3::zeros()),
            (g, Vector3::zeros()),
            1.0,
            0.0,
            0.0,
        )
        .unwrap(),
    );
    assert!(matches!(
        sys.linearize(),
        Err(LagrangeError::SingularExpansion { .. })
    ));
    // A spinning attachment for modal data is refused rather than silently wrong.
    let mut sys = System::new();
    let s = sys
        .add_frame(FrameDef::new("s", None).rotate(
            Axis::Three,
            Angle::Spinning {
                rate: 1.0,
                phase: 0.0,
                perturbation: None,
            },
        ))
        .unwrap();
    let data = ModalData {
        mass: 1.0,
        first_moment: Vector3::zeros(),
        inertia: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.5),
        modes: vec![AppendageMode {
            name: "m".into(),
            frequency: 1.0,
            modal_mass: 1.0,
            momentum: Vector3::zeros(),
            angular_momentum: Vector3::new(1.0, 0.0, 0.0),
        }],
        spin_integrals: None,
    };
    let app = ModalAppendage::new(&mut sys, "w", "array", s, data).unwrap();
    sys.add(app);
    assert!(matches!(
        sys.linearize(),
        Err(LagrangeError::Unsupported { .. })
    ));
}

/// Every coefficient of `s` over `n` variables by its bits (with the variable count): the
/// comparison that tells −0 from 0.
fn bits(s: &Series, n: usize) -> Vec<u64> {
    let mut v = vec![s.nvars() as u64, s.constant_term().to_bits()];
    for i in 0..n {
        v.push(s.gradient(i).to_bits());
        for j in i..n {
            v.push(s.hessian(i, j).to_bits());
        }
    }
    v
}

/// A series in 4 variables on a support chosen by `mask` (constant for mask 0), or a signed
/// zero constant: the operand kinds whose combinations the owned-operand paths treat apart.
fn operand(mask: u8, c: f64, k: f64) -> Series {
    if mask == 0 {
        return Series::constant(c);
    }
    let mut s = Series::constant(c);
    for i in 0..4 {
        if mask & (1 << i) != 0 {
            let x = Series::variable(4, i, 0.1 * i as f64);
            s = &s + &(&x * &x.scale(k + i as f64));
        }
    }
    s
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The operators on owned series (which reuse an operand's storage) give the coefficients
    /// of the same operators on borrowed series bit for bit, for constants, signed zeros and
    /// series on overlapping or disjoint supports, and so do the jets built on them.
    #[test]
    fn owned_operands_round_as_borrowed_ones(
        ma in 0u8..16, mb in 0u8..16,
        ca in prop_oneof![Just(0.0), Just(-0.0), -2.0..2.0f64],
        cb in prop_oneof![Just(0.0), Just(-0.0), -2.0..2.0f64],
        k in prop_oneof![Just(0.0), Just(-0.0), Just(1.0), Just(-1.0), -3.0..3.0f64],
    ) {
        let (a, b) = (operand(ma, ca, 0.7), operand(mb, cb, -1.3));
        prop_assert_eq!(bits(&(a.clone() * b.clone()), 4), bits(&(&a * &b), 4));
        prop_assert_eq!(bits(&(a.clone() + b.clone()), 4), bits(&(&a + &b), 4));
        prop_assert_eq!(bits(&(a.clone() - b.clone()), 4), bits(&(&a - &b), 4));
        let mut m = a.clone();
        m *= b.clone();
        prop_assert_eq!(bits(&m, 4), bits(&(&a * &b), 4));
        let mut s = a.clone();
        s += b.clone();
        let mut s_ref = a.clone();
        s_ref += &b;
        prop_assert_eq!(bits(&s, 4), bits(&s_ref, 4));
        s -= b.clone();
        s_ref -= &b;
        prop_assert_eq!(bits(&s, 4), bits(&s_ref, 4));
        let (x, y) = (Jet::new(a.clone(), b.clone()), Jet::new(b.scale(k), a.clone()));
        let (owned, borrowed) = (x.clone() * y.clone(), &x * &y);
        prop_assert_eq!(bits(&owned.value, 4), bits(&borrowed.value, 4));
        prop_assert_eq!(bits(&owned.rate, 4), bits(&borrowed.rate, 4));
        let (owned, borrowed) = (x.clone() * k, x.scale(k));
        prop_assert_eq!(bits(&owned.value, 4), bits(&borrowed.value, 4));
        prop_assert_eq!(bits(&owned.rate, 4), bits(&borrowed.rate, 4));
        let mut z = x.clone();
        z *= y.clone();
        prop_assert_eq!(bits(&z.rate, 4), bits(&(&x * &y).rate, 4));
        // Constant jets and jets with a constant part on either side (nalgebra's products
        // multiply by the constant one and zero).
        let kinds = [
            Jet::constant(ca),
            Jet::new(Series::constant(cb), a.clone()),
            Jet::new(b.clone(), Series::constant(0.0)),
            x.clone(),
        ];
        for p in &kinds {
            for q in &kinds {
                let (owned, borrowed) = (p.clone() * q.clone(), p * q);
                prop_assert_eq!(bits(&owned.value, 4), bits(&borrowed.value, 4));
                prop_assert_eq!(bits(&owned.rate, 4), bits(&borrowed.rate, 4));
            }
        }
    }
}
