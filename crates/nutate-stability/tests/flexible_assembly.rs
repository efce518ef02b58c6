//! The flexible satellite through the main (nutate-lagrange component) assembly against the
//! hand-derived hybrid-coordinate model (`FlexibleModel::build`), whole: every entry of
//! M, G, D, K, H, the coordinate names, the spectra, and the balance-condition errors.
#![allow(clippy::field_reassign_with_default)] // tests build variants of the default

use nutate_stability::analysis::{Assembly, analyze_with};
use nutate_stability::assembly::assemble;
use nutate_stability::eigen::{Solver, eigenvalues};
use nutate_stability::flexible::{ArrayPreset, FlexibleConfig, ModeCounts, model_of, prepared};
use nutate_stability::*;

/// The prepared configuration, its satellite, and the (hand, Lagrange) transverse models.
fn both(cfg: &SatelliteConfig) -> (MatrixModel, MatrixModel) {
    let c = prepared(cfg).unwrap();
    let sat = Satellite::new(&c).unwrap();
    let hand = model_of(&c, &sat).unwrap();
    let lag = assemble(&c, &sat).unwrap().transverse;
    (hand, lag)
}

fn flexible(array: ArrayPreset, counts: (usize, usize, usize), zeta: f64) -> SatelliteConfig {
    let mut c = SatelliteConfig::default();
    c.flexible = FlexibleConfig::new(array, ModeCounts::new(counts.0, counts.1, counts.2), zeta);
    c
}

/// A platform product of inertia that cancels the satellite's J_k3 (k = 0: J13, 1: J23), so
/// that the rigid balance holds and only the modes can break the decoupling.
fn cancel_product(c: &mut SatelliteConfig, k: usize) {
    let sat = Satellite::new(&prepared(c).unwrap()).unwrap();
    let j = sat.inertia[(k, 2)];
    c.platform.inertia[k][2] -= j;
    c.platform.inertia[2][k] -= j;
}

fn cases() -> Vec<(&'static str, SatelliteConfig)> {
    let mut out = vec![
        ("low (1,1,1)", flexible(ArrayPreset::Low, (1, 1, 1), 0.0)),
        ("low (2,2,1)", flexible(ArrayPreset::Low, (2, 2, 1), 0.0)),
        ("low (3,3,2)", flexible(ArrayPreset::Low, (3, 3, 2), 0.0)),
        ("high (1,1,1)", flexible(ArrayPreset::High, (1, 1, 1), 0.0)),
        (
            "high (3,3,2)",
            flexible(ArrayPreset::High, (3, 3, 2), 0.002),
        ),
    ];
    // Near resonance (f_N ≈ the first bending frequency) with 0.2 % and per-mode damping.
    let mut c = flexible(ArrayPreset::Low, (2, 2, 1), 0.002);
    c.rotor.inertia_ratio = Some(0.42);
    c.flexible.mode_damping.bending = vec![0.01, 0.03];
    c.flexible.mode_damping.lateral = vec![0.05];
    out.push(("low (2,2,1), R 0.42, per-mode ζ", c));
    // Another balanced mount: higher and farther out, fast spin.
    let mut c = flexible(ArrayPreset::Low, (2, 2, 1), 0.002);
    c.array_mount.height = 1.3;
    c.array_mount.root_radius = 2.0;
    c.spin_rate = 9.65;
    out.push(("low (2,2,1), mount 1.3 m high, root 2 m", c));
    // The mount offset along a2 with the damper locked (an active damper off the spin axis
    // would couple to α3) and J23 cancelled by the platform: still decoupled, and now the
    // symmetric lateral mode couples to α1 through the offset.
    let mut c = flexible(ArrayPreset::High, (2, 2, 1), 0.0);
    c.array_mount.offset = [0.0, 0.25];
    c.damper.mode = BodyMode::Locked;
    cancel_product(&mut c, 1);
    out.push(("high (2,2,1), offset 0.25 m along a2, damper locked", c));
    out
}

/// Largest |Δ| over the entries of one matrix relative to that matrix's largest entry.
fn relative(a: &nalgebra::DMatrix<f64>, b: &nalgebra::DMatrix<f64>) -> f64 {
    let scale = a.amax().max(b.amax());
    if scale == 0.0 {
        0.0
    } else {
        (a - b).amax() / scale
    }
}

/// The two assemblies form every entry from the same modal integrals and rigid parts but by
/// different algebra (parallel-axis sums and a hand-written Eq. 7 versus series arithmetic of
/// Lagrange's equations, an Euler-angle chain, the builder's mass-centre correction and an
/// orthonormal change of coordinates): each entry carries a few rounding errors of the largest
/// terms it is made from, ~1e-16 × O(10) operations of O(1) relative size. 1e-10 of each
/// matrix's largest entry leaves a margin of ~1e4 over that and is still far below any
/// dropped physical term (the smallest kept couplings, the mass-centre terms P·P/m, are
/// ~1e-2 of the modal masses; a dropped term of second order would show at that level).
const MATRIX_TOL: f64 = 1e-10;

#[test]
fn lagrange_and_hand_flexible_models_agree_entry_by_entry() {
    for (name, c) in cases() {
        let (hand, lag) = both(&c);
        assert_eq!(lag.names, hand.names, "{name}");
        assert_eq!(lag.groups, hand.groups, "{name}");
        let d = [
            ("M", relative(&hand.mass, &lag.mass)),
            ("G", relative(&hand.gyroscopic, &lag.gyroscopic)),
            ("D", relative(&hand.damping, &lag.damping)),
            ("K", relative(&hand.stiffness, &lag.stiffness)),
            ("H", relative(&hand.circulatory, &lag.circulatory)),
        ];
        // Sharper for M (positive definite, |M_ij| ≤ √(M_ii M_jj)): each entry against its own
        // row and column scale, so that a modal-block entry (~1 kg) is not judged against the
        // platform inertia (~1e3 kg·m²).
        let n = hand.dof();
        let mut local: f64 = 0.0;
        for i in 0..n {
            for j in 0..n {
                let s = (hand.mass[(i, i)] * hand.mass[(j, j)]).sqrt();
                local = local.max((hand.mass[(i, j)] - lag.mass[(i, j)]).abs() / s);
            }
        }
        println!("{name}: {n} coordinates; relative |Δ| {d:?}; M entrywise {local:e}");
        for (m, r) in d {
            assert!(
                r <= MATRIX_TOL,
                "{name}: {m} differs by {r:e} of its largest entry"
            );
        }
        assert!(local <= MATRIX_TOL, "{name}: M entrywise {local:e}");
    }
}

/// The offset case really exercises a coupling that the balanced mount lacks.
#[test]
fn offset_mount_couples_the_symmetric_lateral_mode_in_both() {
    let (_, c) = cases().pop().unwrap();
    let c = prepared(&c).unwrap();
    let sat = Satellite::new(&c).unwrap();
    let asm = assemble(&c, &sat).unwrap();
    let split = asm.modal_decoupling.unwrap();
    assert!(split.transverse.iter().any(|n| n == "nu1_sym"), "{split:?}");
    let fm = nutate_stability::flexible::FlexibleModel::build(
        &c,
        &sat,
        &nutate_stability::flexible::cached_modes(&c.flexible).unwrap(),
        &c.flexible.wing_damping_ratios(
            &nutate_stability::flexible::cached_modes(&c.flexible)
                .unwrap()
                .wing,
        ),
    )
    .unwrap();
    assert_eq!(fm.decoupling, split);
    let m = &asm.transverse;
    let (i, j) = (m.index("alpha1").unwrap(), m.index("nu1_sym").unwrap());
    assert!(
        m.mass[(i, j)].abs() > 1e-3,
        "M[alpha1, nu1_sym] = {}",
        m.mass[(i, j)]
    );
}

/// Eigenvalues of the two models (nalgebra Schur of each reduced state matrix), matched
/// greedily. The matrices agree to ~1e-13 relative (test above); an eigenvalue moves by the
/// matrix perturbation times its condition number, O(1–1e3) here except at the
/// near-resonant avoided crossing (R = 0.42), where two modes are 1 % apart in frequency:
/// 1e-8 of the spectral radius covers condition numbers up to 1e5.
#[test]
fn lagrange_and_hand_flexible_models_have_the_same_spectrum() {
    for (name, c) in cases() {
        let (hand, lag) = both(&c);
        let ev = |m: &MatrixModel| eigenvalues(&m.reduce().unwrap().a, Solver::Nalgebra).unwrap();
        let (a, mut b) = (ev(&hand), ev(&lag));
        assert_eq!(a.len(), b.len(), "{name}");
        let radius = a.iter().map(|l| l.norm()).fold(0.0, f64::max);
        let mut worst: f64 = 0.0;
        for l in &a {
            let (k, d) = b
                .iter()
                .enumerate()
                .map(|(k, m)| (k, (m - l).norm()))
                .min_by(|x, y| x.1.total_cmp(&y.1))
                .unwrap();
            worst = worst.max(d);
            b.swap_remove(k);
        }
        println!(
            "{name}: {} eigenvalues, max |Δλ| = {worst:e} (radius {radius:.3e})",
            a.len()
        );
        assert!(worst <= 1e-8 * radius, "{name}: max |Δλ| {worst:e}");
    }
}

/// `analyze_with` runs the flexible configuration through either assembly and labels it; the
/// nutation eigenvalues agree and the builder coupling report shows the appendage coupled to
/// the nutation group (and, through the antisymmetric bending, to the despin group).
#[test]
fn analyze_with_takes_the_flexible_array_through_either_assembly() {
    let mut c = flexible(ArrayPreset::Low, (2, 2, 1), 0.002);
    c.rotor.inertia_ratio = Some(0.42);
    let lag = analyze_with(&c, Assembly::Lagrange, Solver::Auto).unwrap();
    let hand = analyze_with(&c, Assembly::Reference, Solver::Auto).unwrap();
    let old = analyze(&c).unwrap();
    assert_eq!(
        (lag.assembly.as_str(), hand.assembly.as_str()),
        ("lagrange", "reference")
    );
    assert_eq!(lag.state_names, hand.state_names);
    assert_eq!(hand.nutation(), old.nutation());
    let (x, y) = (lag.nutation(), hand.nutation());
    // Same tolerance argument as the spectrum test.
    assert!((x.re - y.re).abs() < 1e-8 * x.frequency && (x.im - y.im).abs() < 1e-8 * x.frequency);
    let report = lag.builder_coupling.unwrap();
    // Two blocks: the spin subsystem with the antisymmetric bending, the transverse one with
    // the kept modes.
    assert!(!report.decoupled("appendage", "nutation"));
    assert!(report.decoupled("appendage", "despin"));
    assert!(!report.decoupled("spin_appendage", "despin"));
    assert!(report.decoupled("despin", "nutation"));
    assert_eq!(report.blocks.len(), 2, "{:?}", report.blocks);
}

fn not_decoupled(r: Result<impl std::fmt::Debug, StabilityError>) -> (String, f64) {
    match r {
        Err(StabilityError::NotDecoupled { term, value }) => (term, value),
        other => panic!("expected NotDecoupled, got {other:?}"),
    }
}

/// Unbalanced mounts: both paths refuse with the typed `NotDecoupled`. With the rigid balance
/// restored by a platform product of inertia, the modal split itself refuses, and both paths
/// name the same mode and the same H3 (to the matrix tolerance).
#[test]
fn unbalanced_mounts_are_not_decoupled_in_either_path() {
    let hand = |c: &SatelliteConfig| {
        let p = prepared(c).unwrap();
        model_of(&p, &Satellite::new(&p).unwrap())
    };
    let lag = |c: &SatelliteConfig| {
        let p = prepared(c).unwrap();
        assemble(&p, &Satellite::new(&p).unwrap()).map(|a| a.transverse)
    };
    // Offset along a2 at the default height: the rigid J23 already couples.
    let mut c = flexible(ArrayPreset::Low, (1, 1, 1), 0.0);
    c.array_mount.offset = [0.0, 0.2];
    let (h, l) = (not_decoupled(hand(&c)), not_decoupled(lag(&c)));
    println!("a2 offset: hand {h:?}, lagrange {l:?}");
    // A cant (rigid J23 cancelled) and an a1 offset (J13 cancelled, damper locked).
    let mut canted = flexible(ArrayPreset::Low, (2, 2, 1), 0.0);
    canted.array_mount.cant_angle = 0.05;
    cancel_product(&mut canted, 1);
    let mut shifted = flexible(ArrayPreset::High, (1, 1, 1), 0.0);
    shifted.array_mount.offset = [0.15, 0.0];
    shifted.damper.mode = BodyMode::Locked;
    cancel_product(&mut shifted, 0);
    for (name, c, mode) in [
        ("cant", canted, "eps1_anti"),
        ("a1 offset", shifted, "eps1_sym"),
    ] {
        let (h, l) = (not_decoupled(hand(&c)), not_decoupled(lag(&c)));
        println!("{name}: hand {h:?}, lagrange {l:?}");
        assert_eq!(h.0, l.0, "{name}");
        assert!(h.0.contains(mode), "{name}: {}", h.0);
        assert!(
            (h.1 - l.1).abs() <= MATRIX_TOL * h.1.abs().max(1.0),
            "{name}"
        );
    }
}

/// A flexible configuration must be resolved from `prepared` (rigid wing synced to the modes
/// array) for the component assembly: anything else is refused, not silently mixed.
#[test]
fn unsynced_flexible_configuration_is_refused() {
    let c = flexible(ArrayPreset::Low, (1, 1, 1), 0.0);
    let sat = Satellite::new(&c).unwrap();
    assert!(matches!(
        assemble(&c, &sat),
        Err(StabilityError::Assembly(_))
    ));
}
