//! The Lagrange-builder assembly against the hand-derived model, and its decoupling check.
#![allow(clippy::field_reassign_with_default)] // tests build variants of the default

use nutate_stability::assembly::assemble;
use nutate_stability::reference::rigid_model;
use nutate_stability::*;

fn both(cfg: &SatelliteConfig) -> (MatrixModel, MatrixModel) {
    let sat = Satellite::new(cfg).unwrap();
    let lag = assemble(cfg, &sat).unwrap().transverse;
    let hand = rigid_model(&sat).unwrap();
    (lag, hand)
}

fn variants() -> Vec<(&'static str, SatelliteConfig)> {
    let mut out = vec![
        ("default", SatelliteConfig::default()),
        ("fig10", SatelliteConfig::fig10_rigid()),
    ];
    let mut c = SatelliteConfig::default();
    c.fuel.mode = BodyMode::Locked;
    c.damper.mode = BodyMode::Absent;
    out.push(("rigid gyrostat", c));
    let mut c = SatelliteConfig::default();
    c.fuel.body = FuelBodyModel::NapkinRing;
    c.rotor.inertia_ratio = Some(1.1);
    c.spin_rate = 9.65;
    out.push(("napkin ring, R 1.1", c));
    let mut c = SatelliteConfig::default();
    // A transverse product of inertia stays inside the transverse block.
    c.platform.inertia[0][1] = -12.0;
    c.platform.inertia[1][0] = -12.0;
    out.push(("platform J12", c));
    out
}

#[test]
fn builder_and_hand_model_give_the_same_matrices() {
    for (name, c) in variants() {
        let (lag, hand) = both(&c);
        assert_eq!(lag.names, hand.names, "{name}");
        // Scale: the largest entry (~1e3 kg m², ~1e4 N m s); the builder's series arithmetic
        // and the parallel-axis sums differ only by round-off.
        let scale = hand.mass.abs().max().max(hand.gyroscopic.abs().max());
        let diff = lag.max_difference(&hand);
        assert!(
            diff < 1e-11 * scale,
            "{name}: max |Δ| = {diff:e} (scale {scale:e})"
        );
    }
}

#[test]
fn both_assemblies_give_the_same_spectrum() {
    let c = SatelliteConfig::default();
    let sat = Satellite::new(&c).unwrap();
    let lag = assemble(&c, &sat).unwrap().transverse;
    let a = analyze_model(&sat, &lag, &c, eigen::Solver::Auto).unwrap();
    let b = analyze(&c).unwrap();
    let (x, y) = (a.nutation(), b.nutation());
    assert!((x.re - y.re).abs() < 1e-12 && (x.im - y.im).abs() < 1e-10);
}

#[test]
fn builder_reports_decoupling_and_refuses_coupled_configurations() {
    let c = SatelliteConfig::default();
    let sat = Satellite::new(&c).unwrap();
    let asm = assemble(&c, &sat).unwrap();
    for g in ["nutation", "fuel", "damper"] {
        assert!(
            asm.coupling.decoupled("despin", g) && asm.coupling.decoupled("spin", g),
            "{g}"
        );
    }
    let mut c = SatelliteConfig::default();
    c.platform.cm_position[0] = 0.05; // x_ac ≠ 0
    let sat = Satellite::new(&c).unwrap();
    let e = assemble(&c, &sat).unwrap_err();
    assert!(matches!(e, StabilityError::NotDecoupled { .. }), "{e}");
    // The hand model's inertia-product test agrees.
    assert!(!sat.decoupling.decoupled);
}
