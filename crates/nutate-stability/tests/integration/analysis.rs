//! The one analysis entry point: either assembly, rigid or flexible wings, and the wing
//! configured once (a change of `[array]` reaches every model; stiff modes give the rigid
//! answer).
#![allow(clippy::field_reassign_with_default)] // tests build variants of the default

use nutate_modes::ArrayConfig;
use nutate_spacecraft::{AssemblyKind, FlexibleConfig, ModeCounts, Spacecraft};
use nutate_stability::boundary::{BoundaryOptions, cd_band};
use nutate_stability::{AnalysisOptions, EigenReport, Solver, analyze};

fn with(assembly: AssemblyKind) -> AnalysisOptions {
    AnalysisOptions {
        assembly,
        solver: Solver::Auto,
    }
}

fn flexible(counts: (usize, usize, usize), zeta: f64) -> Spacecraft {
    let mut c = Spacecraft::default();
    c.satellite.flexible = FlexibleConfig::new(ModeCounts::new(counts.0, counts.1, counts.2), zeta);
    c
}

/// Same tolerance argument as the assemblies' spectrum test (`nutate-spacecraft`): matrices
/// equal to ~1e-13, eigenvalue condition numbers up to 1e5 at the avoided crossing.
fn same_nutation(a: &EigenReport, b: &EigenReport) {
    let (x, y) = (a.nutation(), b.nutation());
    assert!(
        (x.re - y.re).abs() < 1e-8 * x.frequency && (x.im - y.im).abs() < 1e-8 * x.frequency,
        "{x:?} vs {y:?}"
    );
}

#[test]
fn both_assemblies_give_the_same_analysis_rigid_and_flexible() {
    let mut near = flexible((2, 2, 1), 0.002);
    near.satellite.rotor.inertia_ratio = Some(0.42);
    for desc in [Spacecraft::default(), near] {
        let lag = analyze(&desc, &with(AssemblyKind::Lagrange)).unwrap();
        let hand = analyze(&desc, &with(AssemblyKind::Reference)).unwrap();
        assert_eq!(
            (lag.assembly, hand.assembly),
            (AssemblyKind::Lagrange, AssemblyKind::Reference)
        );
        assert_eq!(lag.state_names, hand.state_names);
        same_nutation(&lag, &hand);
        assert!(lag.builder_coupling.is_some() && hand.builder_coupling.is_none());
    }
}

/// `satellite.flexible.enabled` switches the analysis (and the tracked boundaries) to the
/// hybrid-coordinate model; with flexible wings of the same array the satellite's mass
/// properties, R and Eq. 3's ω_N are those of the rigid one.
#[test]
fn flexibility_switches_every_entry_point_and_keeps_the_wing() {
    let mut rigid = Spacecraft::default();
    rigid.satellite.rotor.inertia_ratio = Some(0.42);
    let mut flex = rigid.clone();
    flex.satellite.flexible = FlexibleConfig::new(ModeCounts::new(2, 2, 1), 0.0);
    let opts = AnalysisOptions::default();
    let (r, f) = (
        analyze(&rigid, &opts).unwrap(),
        analyze(&flex, &opts).unwrap(),
    );
    // 2 + 2 + 2 rigid coordinates and 8 modal ones (5 transverse + 3 uncoupled; the two
    // antisymmetric bending modes belong to the spin subsystem).
    assert_eq!(f.state_names.len(), r.state_names.len() + 2 * 8);
    assert!(f.state_names.iter().any(|n| n == "mu1_anti"));
    // One wing: the same R, ω_N from the same mass properties (to the radius solve's 1e-14).
    assert!((f.inertia_ratio - r.inertia_ratio).abs() < 1e-12);
    assert!((f.eq3_nutation_frequency / r.eq3_nutation_frequency - 1.0).abs() < 1e-12);
    // Near resonance the tracked lower c_d boundary differs from the rigid one by far more
    // than its 1e-8 tolerance.
    let b = BoundaryOptions::default();
    let (bf, br) = (cd_band(&flex, &b).unwrap(), cd_band(&rigid, &b).unwrap());
    let (lf, lr) = (bf.lower.unwrap(), br.lower.unwrap());
    assert!((lf / lr - 1.0).abs() > 0.1, "{lf} vs {lr}");
}

/// The flexible model uses the configured array: a shorter wing changes the flexible
/// eigenvalues (its modes and its rigid inertia both), rigid or flexible alike.
#[test]
fn the_configured_array_reaches_the_flexible_model() {
    let base = flexible((1, 1, 1), 0.0);
    let mut short = base.clone();
    short.array.length = 8.0;
    let opts = AnalysisOptions::default();
    let (a, b) = (
        analyze(&base, &opts).unwrap(),
        analyze(&short, &opts).unwrap(),
    );
    // 18.2 ft → 8 m changes the transverse inertia by a third: R moves by far more than any
    // rounding, and so does the nutation eigenvalue.
    assert!((a.inertia_ratio - b.inertia_ratio).abs() > 1e-2);
    assert!((a.nutation().frequency - b.nutation().frequency).abs() > 1e-3);
    // A change that leaves the mass properties alone (the boom stiffness) still reaches the
    // flexible eigenvalues through the modes.
    let mut stiff = base.clone();
    stiff.array.boom_bending_stiffness *= 1.5;
    let c = analyze(&stiff, &opts).unwrap();
    // The boom stiffness enters no mass property: R is bit-identical.
    assert_eq!(c.inertia_ratio.to_bits(), a.inertia_ratio.to_bits());
    assert!((c.nutation().re - a.nutation().re).abs() > 1e-9);
}

/// One wing: with very stiff modes the flexible model tends to the rigid one, for a custom tip
/// piece that is not a uniform bar. Scaling tension, boom stiffness and blanket shear stiffness
/// together by s keeps P/P_cr and multiplies every frequency by √s: the modes' effect on the
/// nutation eigenvalue falls as (ω_N/ω_i)² ∝ 1/s, so the difference must shrink 100× per 100×
/// in s towards zero, which it only can if the rigid part of the flexible wing is exactly the
/// rigid wing (a tip inertia missing from either would leave a constant offset of ~1e-3 of
/// N). Measured: ΔIm N = 3.17e-4, 3.15e-5, 3.16e-6 rad/s at s = 1e2, 1e3, 1e4. Beyond
/// s ≈ 1e5 (ω_i² ≈ 1e7 s⁻² in the state matrix beside entries of 1e-3) the eigen-solve's own
/// rounding, ~1e-6 of N, takes over; the test stays below that.
#[test]
fn stiff_modes_give_the_rigid_answer_for_a_custom_tip_piece() {
    let mut rigid = Spacecraft::default();
    rigid.array.tip_mass = 1.5;
    rigid.array.tip_roll_inertia = 1.0;
    rigid.array.tip_pitch_inertia = 0.05;
    let opts = AnalysisOptions::default();
    let n_rigid = analyze(&rigid, &opts).unwrap().nutation().clone();
    let diff = |s: f64| {
        let mut f = rigid.clone();
        let a: &mut ArrayConfig = &mut f.array;
        a.tension_per_width *= s;
        a.boom_bending_stiffness *= s;
        a.blanket_shear_stiffness *= s;
        f.satellite.flexible = FlexibleConfig::new(ModeCounts::new(2, 2, 1), 0.0);
        let n = analyze(&f, &opts).unwrap().nutation().clone();
        ((n.re - n_rigid.re).abs(), (n.im - n_rigid.im).abs())
    };
    let (d2, d4) = (diff(1e2), diff(1e4));
    println!("stiffness ×1e2: |ΔRe N|, |ΔIm N| = {d2:?}; ×1e4: {d4:?}");
    // Convergence at the predicted rate 1/s (within a factor 1.5: the lateral mode and the
    // rounding of the component assembly, 5e-9, are the slack), and the limit itself: at
    // s = 1e4 the frequencies are ~50 Hz against f_N = 0.55 Hz.
    for (a, b) in [(d2.0, d4.0), (d2.1, d4.1)] {
        assert!(b < a / 66.0 && b > a / 150.0, "{d2:?} {d4:?}");
    }
    assert!(
        d4.1 < 2e-6 * n_rigid.im && d4.0 < 1e-5 * n_rigid.re.abs(),
        "{d4:?}"
    );
}

/// A damper arm pointing along −a3 is outside the hand-derived model (arm along +a3); the
/// boundary search then runs on the component assembly (issue 15: a description `config
/// check` accepts is not refused by `boundary`). Second method: the particle at hinge h − b a3
/// swinging on an arm along −a3 has, under δ → −δ, the Lagrangian of an arm along +a3 hinged
/// at h − 2b a3 (same particle position, same arm length, same spring and dashpot), which the
/// hand model covers. The two bands agree to the root finder's tolerance (`cd_rel_tol` 1e-8
/// in ln c_d) plus the assemblies' rounding (matrices equal to ~1e-13); checked at 1e-6.
#[test]
fn a_reversed_damper_arm_gets_its_band_from_the_component_assembly() {
    let mut up = Spacecraft::default();
    up.satellite.rotor.inertia_ratio = Some(0.5);
    let b = up.satellite.damper.arm_length;
    let mut down = up.clone();
    down.satellite.damper.arm_direction = [0.0, 0.0, -1.0];
    up.satellite.damper.hinge_position[2] -= 2.0 * b;
    let opts = BoundaryOptions::default();
    let (a, r) = (cd_band(&down, &opts).unwrap(), cd_band(&up, &opts).unwrap());
    let rep = analyze(&down, &AnalysisOptions::default()).unwrap();
    assert_eq!(rep.assembly, AssemblyKind::Lagrange);
    assert_eq!(a.lower.is_some(), r.lower.is_some());
    assert_eq!(a.upper.is_some(), r.upper.is_some());
    let limits = [(a.lower, r.lower), (a.upper, r.upper)];
    for (x, y) in limits.into_iter().filter_map(|(x, y)| x.zip(y)) {
        assert!((x - y).abs() < 1e-6 * y, "{x} vs {y}");
    }
    assert!(a.lower.is_some(), "R = 0.5 has a lower limit");
}
