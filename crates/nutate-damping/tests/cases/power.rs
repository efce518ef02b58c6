//! Dissipated power: never negative, equal to the physical heat, consistent with the forces.

use nalgebra::DMatrix;
use nutate_damping::{
    DamperConfig, DamperSpring, Dissipator, FuelConfig, ModalDampingConfig, rayleigh_power_factor,
};
use proptest::prelude::*;

fn vec4() -> impl Strategy<Value = [f64; 3]> {
    [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn fuel_power_is_non_negative_and_is_the_slip_heat(
        radius in 0.01..2.0f64, c in 0.0..0.999f64, rho in 1.0..2000.0f64,
        mu in 0.0..0.1f64, kappa in 0.0..100.0f64, w_n in -20.0..20.0f64, w_s in -20.0..20.0f64,
        xi in vec4(), xi_dot in vec4(),
    ) {
        let cfg = FuelConfig { cavity_radius: radius, hollow_ratio: c, density: rho,
            viscosity: mu, calibration_factor: kappa, ..FuelConfig::default() };
        let d = cfg.damper(w_n, w_s, ["x1", "x2"]).unwrap().with_axial("x3");
        let p = d.dissipated_power(&xi, &xi_dot).unwrap();
        prop_assert!(p >= 0.0);
        let d_f = d.transverse_damping();
        let slip = [xi_dot[0] + w_s * xi[1], xi_dot[1] - w_s * xi[0]];
        let heat = d_f * (slip[0] * slip[0] + slip[1] * slip[1]) + d.axial_damping() * xi_dot[2] * xi_dot[2];
        prop_assert!((p - heat).abs() <= 1e-12 * heat.max(1e-300) + 1e-300);
    }

    #[test]
    fn damper_and_modal_power_is_minus_force_dot_rate(
        m in 1e-3..10.0f64, b in 1e-3..2.0f64, k in 0.0..10.0f64, c_d in 0.0..10.0f64,
        q in [-1.0..1.0f64, -1.0..1.0f64], q_dot in [-1.0..1.0f64, -1.0..1.0f64],
        zeta in 0.0..0.5f64, w in 0.0..50.0f64, mm in 1e-3..100.0f64,
    ) {
        let cfg = DamperConfig { mass: m, arm_length: b, spring: DamperSpring::Stiffness(k),
            damping_coefficient: c_d, ..DamperConfig::default() };
        let d = cfg.damper(0.0, ["d1", "d2"]).unwrap();
        let p = d.dissipated_power(&q, &q_dot).unwrap();
        prop_assert!(p >= 0.0);
        let f = d.generalized_force(&q, &q_dot).unwrap();
        let minus_q_dot = -(f[0] * q_dot[0] + f[1] * q_dot[1]);
        prop_assert!((p - minus_q_dot).abs() <= 1e-12 * p.max(1e-300));
        let expected = c_d * b * b * (q_dot[0] * q_dot[0] + q_dot[1] * q_dot[1]);
        prop_assert!((p - expected).abs() <= 1e-12 * expected.max(1e-300));
        let modal = ModalDampingConfig { damping_ratio: zeta, per_mode: vec![] }
            .damper(&["e1", "e2"], &[mm, 2.0 * mm], &[w, 0.5 * w]).unwrap();
        let pm = modal.dissipated_power(&q, &q_dot).unwrap();
        prop_assert!(pm >= 0.0);
        let e = 2.0 * zeta * w * mm * (q_dot[0].powi(2) + 0.5 * 2.0 * q_dot[1].powi(2));
        prop_assert!((pm - e).abs() <= 1e-12 * e.max(1e-300));
    }

    #[test]
    fn rayleigh_factor_of_any_psd_matrix_reproduces_it(
        a in proptest::collection::vec(-1.0..1.0f64, 9), x in proptest::collection::vec(-1.0..1.0f64, 6),
    ) {
        // D = AᵀA is symmetric positive semidefinite and full (not diagonal).
        let a = DMatrix::from_column_slice(3, 3, &a);
        let d = a.transpose() * &a;
        let b = rayleigh_power_factor(&d);
        let w = b.transpose() * &b;
        let lower = w.view((3, 3), (3, 3)).into_owned();
        prop_assert!((lower - &d).norm() <= 1e-12 * d.norm().max(1e-300));
        let xv = nalgebra::DVector::from_column_slice(&x);
        prop_assert!((&b * xv).norm_squared() >= 0.0);
    }
}

#[test]
fn scatter_places_blocks_by_name_and_rejects_strangers() {
    let fuel = FuelConfig::default()
        .damper(3.441, 7.65, ["x1", "x2"])
        .unwrap();
    let names: Vec<String> = ["a1", "a2", "x1", "x2"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let (d, h) = fuel.scatter(&names).unwrap();
    // Copied entries, exact.
    assert!((d[(2, 2)] - fuel.transverse_damping()).abs() < 1e-300);
    assert!((h[(2, 3)] - fuel.transverse_damping() * 7.65).abs() < 1e-300);
    assert!(d[(0, 0)].abs() < 1e-300);
    assert!(fuel.scatter(&names[..3]).is_err());
    assert!(fuel.dissipated_power(&[0.0], &[0.0, 1.0]).is_err());
}
