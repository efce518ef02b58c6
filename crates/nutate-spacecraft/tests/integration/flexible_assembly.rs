//! The flexible satellite through the main (nutate-lagrange component) assembly against the
//! hand-derived hybrid-coordinate model, whole: every entry of M, G, D, K, H, the coordinate
//! names and groups, the spectra, and the balance-condition errors.
#![allow(clippy::field_reassign_with_default)] // tests build variants of the default

use nutate_core::{Assembler, LinearModel, MatrixKind};
use nutate_damping::BodyMode;
use nutate_modes::ArrayConfig;
use nutate_spacecraft::{
    ComponentAssembly, FlexibleConfig, ModeCounts, ReferenceAssembly, Spacecraft, SpacecraftError,
    groups,
};

/// The (hand, Lagrange) transverse models of a description.
fn both(desc: &Spacecraft) -> (LinearModel, LinearModel) {
    let sat = desc.resolve().unwrap();
    let hand = ReferenceAssembly.assemble(&sat).unwrap().model;
    let lag = ComponentAssembly.assemble(&sat).unwrap().model;
    (hand, lag)
}

/// Which of the paper's arrays.
#[derive(Clone, Copy)]
enum Preset {
    Low,
    High,
}

fn flexible(array: Preset, counts: (usize, usize, usize), zeta: f64) -> Spacecraft {
    let mut c = Spacecraft::default();
    c.array = match array {
        Preset::Low => ArrayConfig::default(),
        Preset::High => ArrayConfig::high_frequency(),
    };
    c.satellite.flexible = FlexibleConfig::new(ModeCounts::new(counts.0, counts.1, counts.2), zeta);
    c
}

/// A platform product of inertia that cancels the satellite's J_k3 (k = 0: J13, 1: J23), so
/// that the rigid balance holds and only the modes can break the decoupling.
fn cancel_product(c: &mut Spacecraft, k: usize) {
    let sat = c.resolve().unwrap();
    let j = sat.inertia[(k, 2)];
    c.satellite.platform.inertia[k][2] -= j;
    c.satellite.platform.inertia[2][k] -= j;
}

fn reference_eigenvalues(m: &LinearModel) -> Vec<nalgebra::Complex<f64>> {
    let ss = m.state_space(|c| c.group == groups::NUTATION).unwrap();
    ss.a.complex_eigenvalues().iter().copied().collect()
}

fn cases() -> Vec<(&'static str, Spacecraft)> {
    let mut out = vec![
        ("low (1,1,1)", flexible(Preset::Low, (1, 1, 1), 0.0)),
        ("low (2,2,1)", flexible(Preset::Low, (2, 2, 1), 0.0)),
        ("low (3,3,2)", flexible(Preset::Low, (3, 3, 2), 0.0)),
        ("high (1,1,1)", flexible(Preset::High, (1, 1, 1), 0.0)),
        ("high (3,3,2)", flexible(Preset::High, (3, 3, 2), 0.002)),
    ];
    // Near resonance (f_N ≈ the first bending frequency) with 0.2 % and per-mode damping.
    let mut c = flexible(Preset::Low, (2, 2, 1), 0.002);
    c.satellite.rotor.inertia_ratio = Some(0.42);
    c.satellite.flexible.mode_damping.bending = vec![0.01, 0.03];
    c.satellite.flexible.mode_damping.lateral = vec![0.05];
    out.push(("low (2,2,1), R 0.42, per-mode ζ", c));
    // Another balanced mount: higher and farther out, fast spin.
    let mut c = flexible(Preset::Low, (2, 2, 1), 0.002);
    c.satellite.array_mount.height = 1.3;
    c.satellite.array_mount.root_radius = 2.0;
    c.satellite.spin_rate = 9.65;
    out.push(("low (2,2,1), mount 1.3 m high, root 2 m", c));
    // The mount offset along a2 with the damper locked (an active damper off the spin axis
    // would couple to α3) and J23 cancelled by the platform: still decoupled, and now the
    // symmetric lateral mode couples to α1 through the offset.
    let mut c = flexible(Preset::High, (2, 2, 1), 0.0);
    c.satellite.array_mount.offset = [0.0, 0.25];
    c.satellite.damper.mode = BodyMode::Locked;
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
        assert_eq!(lag.coordinates, hand.coordinates, "{name}");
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
    let sat = c.resolve().unwrap();
    let asm = ComponentAssembly.assemble(&sat).unwrap();
    let split = asm.modal_decoupling.clone().unwrap();
    assert!(split.transverse.iter().any(|n| n == "nu1_sym"), "{split:?}");
    let hand = ReferenceAssembly.assemble(&sat).unwrap();
    assert_eq!(hand.modal_decoupling.unwrap(), split);
    let m = &asm.model;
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
/// The builder's transverse model has the hand model's exact zeros, off the diagonal, entry
/// for entry (M, G, D, K, H), on every case and the rigid satellite: the rounding-level
/// couplings of the frames and the wing combinations are dropped
/// (`LinearModel::drop_rounding_couplings`) and nothing real is (the hand model through the
/// same floor, which finds rounding in it only where a case subtracts a product of inertia). The drop is the last step of
/// the assembly: the full system's rows, picked and cleaned here, give the model bit for bit.
#[test]
fn the_builder_has_the_hands_exact_zeros() {
    let mut all = cases();
    all.push(("rigid", Spacecraft::default()));
    for (name, desc) in all {
        let sat = desc.resolve().unwrap();
        let mut hand = ReferenceAssembly.assemble(&sat).unwrap().model;
        // The hand model has its own rounding where a case cancels a product of inertia by
        // subtraction (M[α1, α2] = −7e-15 kg·m² with the offset mount): the same floor.
        let hand_dropped = hand.drop_rounding_couplings();
        let lag = ComponentAssembly.assemble(&sat).unwrap();
        assert_eq!(hand.coordinates, lag.model.coordinates, "{name}");
        let n = hand.dof();
        for kind in MatrixKind::ALL {
            let (h, l) = (hand.matrix(kind), lag.model.matrix(kind));
            for i in 0..n {
                for j in (0..n).filter(|&j| j != i) {
                    assert_eq!(
                        h[(i, j)] == 0.0,
                        l[(i, j)] == 0.0,
                        "{name}: {}[{}, {}] hand {:e}, builder {:e}",
                        kind.symbol(),
                        hand.coordinates[i].name,
                        hand.coordinates[j].name,
                        h[(i, j)],
                        l[(i, j)]
                    );
                }
            }
        }
        let full = lag.full.expect("a fresh build keeps the full system").model;
        let picked: Vec<usize> = hand
            .coordinates
            .iter()
            .map(|c| full.index(&c.name).unwrap())
            .collect();
        let mut raw = full.select(&picked).unwrap();
        let dropped = raw.drop_rounding_couplings();
        println!(
            "{name}: {dropped} rounding-level entries dropped ({hand_dropped} in the hand model)"
        );
        assert_eq!(raw, lag.model, "{name}");
        // The flexible cases' mirror wing always leaves some; each is a pair.
        assert!(dropped % 2 == 0, "{name}: {dropped}");
    }
}

#[test]
fn lagrange_and_hand_flexible_models_have_the_same_spectrum() {
    for (name, c) in cases() {
        let (hand, lag) = both(&c);
        let (a, mut b) = (reference_eigenvalues(&hand), reference_eigenvalues(&lag));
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

/// The builder's coupling report of the flexible satellite shows the appendage coupled to the
/// nutation group and, through the antisymmetric bending, to the despin group.
#[test]
fn builder_coupling_report_of_the_flexible_satellite() {
    let mut c = flexible(Preset::Low, (2, 2, 1), 0.002);
    c.satellite.rotor.inertia_ratio = Some(0.42);
    let sat = c.resolve().unwrap();
    let report = ComponentAssembly
        .assemble(&sat)
        .unwrap()
        .builder_coupling
        .unwrap();
    // Two blocks: the spin subsystem with the antisymmetric bending, the transverse one with
    // the kept modes.
    assert!(!report.decoupled("appendage", "nutation"));
    assert!(report.decoupled("appendage", "despin"));
    assert!(!report.decoupled("spin_appendage", "despin"));
    assert!(report.decoupled("despin", "nutation"));
    assert_eq!(report.blocks.len(), 2, "{:?}", report.blocks);
}

fn not_decoupled(r: Result<impl std::fmt::Debug, SpacecraftError>) -> (String, f64) {
    match r {
        Err(SpacecraftError::NotDecoupled { term, value }) => (term, value),
        other => panic!("expected NotDecoupled, got {other:?}"),
    }
}

/// Unbalanced mounts: both paths refuse with the typed `NotDecoupled`. With the rigid balance
/// restored by a platform product of inertia, the modal split itself refuses, and both paths
/// name the same mode and the same H3 (to the matrix tolerance).
#[test]
fn unbalanced_mounts_are_not_decoupled_in_either_path() {
    let hand = |c: &Spacecraft| ReferenceAssembly.assemble(&c.resolve().unwrap());
    let lag = |c: &Spacecraft| ComponentAssembly.assemble(&c.resolve().unwrap());
    // Offset along a2 at the default height: the rigid J23 already couples.
    let mut c = flexible(Preset::Low, (1, 1, 1), 0.0);
    c.satellite.array_mount.offset = [0.0, 0.2];
    let (h, l) = (not_decoupled(hand(&c)), not_decoupled(lag(&c)));
    println!("a2 offset: hand {h:?}, lagrange {l:?}");
    // A cant (rigid J23 cancelled) and an a1 offset (J13 cancelled, damper locked).
    let mut canted = flexible(Preset::Low, (2, 2, 1), 0.0);
    canted.satellite.array_mount.cant_angle = 0.05;
    cancel_product(&mut canted, 1);
    let mut shifted = flexible(Preset::High, (1, 1, 1), 0.0);
    shifted.satellite.array_mount.offset = [0.15, 0.0];
    shifted.satellite.damper.mode = BodyMode::Locked;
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

/// Wing modes resolved for another array are refused, not silently mixed.
#[test]
fn wing_modes_of_another_array_are_refused() {
    let c = flexible(Preset::Low, (1, 1, 1), 0.0);
    let other = flexible(Preset::High, (1, 1, 1), 0.0).wing_modes().unwrap();
    assert!(matches!(
        c.resolve_with(other),
        Err(SpacecraftError::InvalidSetting { .. })
    ));
    // And rigid wings with modes.
    let rigid = Spacecraft::default();
    let modes = c.wing_modes().unwrap();
    assert!(rigid.resolve_with(modes).is_err());
}

/// A recorded rebuild (`transverse_reusing`, the path of sweeps and boundaries: the
/// equations summed from recorded linear maps) gives the fresh assembly's transverse model to
/// rounding and the same modal split, and the same numbers bit for bit every time (the sum
/// does not depend on what was visited before), without the full system and its coupling
/// report;
/// the fresh one keeps the full system, whose energies' Hessians are in the same
/// (combination) coordinates as its matrices and whose mass matrix is their kinetic energy's
/// rate block.
///
/// Tolerance: each entry is a sum of a few dozen products added in another order than the
/// fresh build's, a rounding of ~1e-15 of the largest entry of its matrix; 1e-12 leaves a
/// thousandfold margin and still fails on any physical difference.
#[test]
fn a_recorded_rebuild_is_the_fresh_one_without_the_full_system() {
    use nutate_core::MatrixKind;
    for (name, desc) in [
        ("rigid", Spacecraft::default()),
        ("(2,2,1)", flexible(Preset::Low, (2, 2, 1), 0.0)),
    ] {
        let sat = desc.resolve().unwrap();
        let fresh = nutate_spacecraft::component::transverse(&sat).unwrap();
        let mut cache = nutate_lagrange::ExpansionCache::new();
        let first = nutate_spacecraft::component::transverse_reusing(&sat, &mut cache).unwrap();
        for _ in 0..2 {
            let recorded =
                nutate_spacecraft::component::transverse_reusing(&sat, &mut cache).unwrap();
            assert_eq!(
                recorded.model, first.model,
                "{name}: the same sum every time"
            );
            assert_eq!(
                recorded.model.coordinates, fresh.model.coordinates,
                "{name}"
            );
            for kind in MatrixKind::ALL {
                let (a, b) = (recorded.model.matrix(kind), fresh.model.matrix(kind));
                let scale = b.amax().max(f64::MIN_POSITIVE);
                assert!((a - b).amax() <= 1e-12 * scale, "{name}: {kind:?}");
            }
            assert_eq!(recorded.modal_decoupling, fresh.modal_decoupling, "{name}");
            assert!(recorded.full.is_none(), "{name}");
            assert!(recorded.builder_coupling.is_none(), "{name}");
        }
        assert!(cache.re_evaluated() >= 3, "{name}: summed from the maps");
        let full = fresh
            .full
            .expect("the fresh assembly keeps the full system");
        let n = full.dof();
        assert_eq!(full.kinetic.hessian.nrows(), 2 * n, "{name}");
        // T = ½ q̇ᵀ M q̇ + …: the rate block of T's Hessian is M (to rounding of the
        // congruences, which are applied to both separately).
        let m_t = full.kinetic.hessian.view((n, n), (n, n)).into_owned();
        let scale = full.mass.amax();
        assert!((&m_t - &full.mass).amax() <= 1e-12 * scale, "{name}");
    }
}
