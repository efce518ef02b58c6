//! The main assembly path: the satellite as a list of `nutate-lagrange` components (rigid
//! bodies on a frame chain, the `nutate-damping` pendulum and fuel components, the wings as
//! modal appendages), linearized automatically, with the builder's decoupling analysis of spin
//! versus transverse variables.
//!
//! Frames: platform F_A from inertial by the 3-2-1 angles (α3, α2, α1); rotor F_R turned by
//! ψ3 = ω_s t + β about a3; fuel F_F inside the rotor turned by φ = C(ψ3) ξ (Eq. 11); damper
//! arm F_D from F_A by (0, δ2, δ1). Coordinate groups: `despin` (α3), `spin` (β), `nutation`
//! (α1, α2), `fuel` (ξ1, ξ2), `damper` (δ1, δ2). Kinetic energy about the system mass centre
//! (Eq. 7's −(1/2m)|Σ m ρ̇|² terms). With flexible wings they leave the rigid body and enter
//! as two modal appendages with `nutate-damping` modal damping (group `appendage`, per-wing
//! coordinates `wing_a.bending1`, …); after linearization they are changed to the
//! symmetric/antisymmetric combinations and split by the balance conditions, giving the
//! hybrid-coordinate transverse model of [`crate::reference`] by an independent route
//! (`docs/flexible.md` §1.7).

use crate::config::ArrayMountConfig;
use crate::error::SpacecraftError;
use crate::groups;
use crate::hybrid::{ModalCouplings, classify};
use crate::satellite::{FlexibleWings, Satellite, despun_bodies};
use crate::transverse::{AssemblyKind, Transverse};
use crate::wing::{Symmetry, combination_name, mirror_sign, wing_frame};
use nalgebra::{DMatrix, Matrix3, Vector3};
use nutate_core::{Coordinate, LinearModel, MatrixKind};
use nutate_damping::components::{RotorSpin, attach_fuel, attach_pendulum_damper};
use nutate_damping::fuel::FuelDamper;
use nutate_damping::{BodyMode, DamperSpring, ModalDamper, attach_dissipator};
use nutate_kinematics::MassProperties;
use nutate_lagrange::components::{ModalAppendage, Particle, RigidBody};
use nutate_lagrange::{
    Angle, Axis, CouplingReport, EulerSequence, ExpansionCache, FrameDef, FrameId, LinearSystem,
    Offset, QuadraticForm, System,
};
use nutate_modes::{ModeClass, mode_name};
use std::f64::consts::FRAC_1_SQRT_2;

/// The two wings' component names (a on +a1, b on −a1).
pub const WINGS: [&str; 2] = ["wing_a", "wing_b"];

/// The transverse coordinates in the order of the hand model.
const TRANSVERSE: [(&str, &str); 6] = [
    ("alpha1", groups::NUTATION),
    ("alpha2", groups::NUTATION),
    ("xi1", groups::FUEL),
    ("xi2", groups::FUEL),
    ("delta1", groups::DAMPER),
    ("delta2", groups::DAMPER),
];

/// The wing frame as a `nutate-lagrange` frame definition on the platform frame `platform`
/// (whose origin is the rotor mass centre): origin at the root, axes R1(λ1) (cant), then for
/// wing b R3(π), then R1(π/2) (child axes turned by +angle), so that its axes are
/// [`wing_frame`]'s.
fn wing_frame_def(
    name: &str,
    platform: FrameId,
    mount: &ArrayMountConfig,
    on_positive_side: bool,
) -> FrameDef {
    let (root, _) = wing_frame(mount, on_positive_side);
    let mut def = FrameDef::new(name, Some(platform))
        .at(Offset::fixed(root.x, root.y, root.z))
        .rotate(Axis::One, Angle::Fixed(mount.cant_angle));
    if !on_positive_side {
        def = def.rotate(Axis::Three, Angle::Fixed(std::f64::consts::PI));
    }
    def.rotate(Axis::One, Angle::Fixed(std::f64::consts::FRAC_PI_2))
}

/// The per-wing coordinate name of wing mode (`class`, `index`) on `wing`, e.g.
/// `wing_a.bending1`.
#[must_use]
pub fn wing_coordinate(wing: &str, class: ModeClass, index: usize) -> String {
    format!("{wing}.{}", mode_name(class, index))
}

/// Adds both wings as modal appendages (`wing_a` on +a1, `wing_b` on −a1, group `appendage`)
/// on the platform frame `platform` (whose origin is the rotor mass centre), placed by
/// `mount`. The caller must leave the wings out of its rigid bodies.
///
/// # Errors
/// [`SpacecraftError::Lagrange`] for a builder failure (duplicate names, invalid data).
pub fn add_wings(
    sys: &mut System,
    platform: FrameId,
    mount: &ArrayMountConfig,
    wing: &nutate_modes::Wing,
) -> Result<(), SpacecraftError> {
    let data = wing.modal_data();
    for (name, positive) in [(WINGS[0], true), (WINGS[1], false)] {
        let frame = sys.add_frame(wing_frame_def(name, platform, mount, positive))?;
        let app = ModalAppendage::new(sys, name, groups::APPENDAGE, frame, data.clone())?;
        sys.add(app);
    }
    Ok(())
}

/// The wings' structural damping: Q_η = −2 ζ_i ω_i m_i η̇_i on every per-wing coordinate (ζ of
/// `wings.damping_ratios`, both wings alike), as a `nutate-damping` [`ModalDamper`] attached
/// after [`add_wings`].
///
/// # Errors
/// [`SpacecraftError::Damping`] for invalid ratios or missing coordinates.
pub fn add_wing_damping(sys: &mut System, wings: &FlexibleWings) -> Result<(), SpacecraftError> {
    let mut names = Vec::new();
    let (mut masses, mut freqs, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
    for wing in WINGS {
        for (m, &z) in wings.wing.modes.iter().zip(&wings.damping_ratios) {
            names.push(wing_coordinate(wing, m.class, m.index));
            masses.push(m.mode.modal_mass);
            freqs.push(m.mode.frequency);
            ratios.push(z);
        }
    }
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let damper = ModalDamper::new(&refs, &masses, &freqs, &ratios)?;
    attach_dissipator(sys, "wing structural damping", &damper)?;
    Ok(())
}

/// Builds the component list of a resolved satellite.
///
/// # Errors
/// [`SpacecraftError::Lagrange`] or [`SpacecraftError::Damping`] if a component refuses its
/// parameters; mass-property failures.
pub fn build_system(sat: &Satellite) -> Result<System, SpacecraftError> {
    let desc = &sat.spacecraft;
    let cfg = &desc.satellite;
    let mut sys = System::new();
    let a3 = sys.add_coordinate("alpha3", groups::DESPIN)?;
    let a2 = sys.add_coordinate("alpha2", groups::NUTATION)?;
    let a1 = sys.add_coordinate("alpha1", groups::NUTATION)?;
    let beta = sys.add_coordinate("beta", groups::SPIN)?;
    let platform = sys.add_frame(FrameDef::new("platform", None).euler(
        EulerSequence::S321,
        [
            Angle::Coordinate(a3),
            Angle::Coordinate(a2),
            Angle::Coordinate(a1),
        ],
    ))?;
    let spin = RotorSpin {
        rate: sat.spin_rate,
        phase: 0.0,
        perturbation: Some(beta),
    };
    let rotor = sys.add_frame(FrameDef::new("rotor", Some(platform)).rotate(
        Axis::Three,
        Angle::Spinning {
            rate: spin.rate,
            phase: spin.phase,
            perturbation: spin.perturbation,
        },
    ))?;
    // Rigid: platform and wings as one rigid body (a wing's rods alone have a zero principal
    // moment, which the builder rightly refuses for a body). Flexible: the platform alone, the
    // wings (rigid part and modes) being modal appendages.
    let despun = MassProperties::composite(&despun_bodies(desc, sat.flexible.is_none())?)?;
    let body = if sat.flexible.is_some() || !cfg.array_mount.mounted {
        "platform"
    } else {
        "platform and arrays"
    };
    sys.add(RigidBody::new(
        body,
        platform,
        despun.mass,
        despun.centre,
        *despun.inertia.matrix(),
    )?);
    if let Some(wings) = &sat.flexible {
        add_wings(&mut sys, platform, &cfg.array_mount, &wings.wing)?;
        add_wing_damping(&mut sys, wings)?;
    }
    let (rt, ra) = (sat.rotor_transverse_inertia, sat.rotor_spin_inertia);
    sys.add(RigidBody::new(
        "rotor",
        rotor,
        cfg.rotor.mass,
        Vector3::zeros(),
        Matrix3::from_diagonal(&Vector3::new(rt, rt, ra)),
    )?);
    if let Some(f) = &sat.fuel {
        let body = cfg.fuel.body()?;
        match f.mode {
            BodyMode::Active => {
                let damper = FuelDamper::new(
                    f.transverse_damping,
                    f.wetted_moments.1 * f.skin_friction,
                    sat.spin_rate,
                    vec!["xi1".into(), "xi2".into()],
                )?;
                attach_fuel(&mut sys, &body, &damper, rotor, spin)?;
            }
            _ => {
                let j = Matrix3::from_diagonal(&Vector3::new(
                    f.transverse_inertia,
                    f.transverse_inertia,
                    f.axial_inertia,
                ));
                sys.add(RigidBody::new(
                    "fuel (locked)",
                    rotor,
                    f.mass,
                    Vector3::from(body.position),
                    j,
                )?);
            }
        }
    }
    if let Some(d) = &sat.damper {
        match d.mode {
            BodyMode::Active => {
                let pc = nutate_damping::DamperConfig {
                    spring: DamperSpring::Stiffness(d.stiffness),
                    damping_coefficient: d.damping_coefficient,
                    ..cfg.damper.clone()
                };
                let pd = pc.damper(sat.nutation_frequency, ["delta1", "delta2"])?;
                attach_pendulum_damper(&mut sys, &pd, platform)?;
            }
            _ => {
                let h = cfg.damper.hinge_position;
                let u = Vector3::from(cfg.damper.arm_direction).normalize();
                let p = Vector3::from(h) + u * d.arm_length;
                let at = Offset::fixed(p.x, p.y, p.z);
                sys.add(Particle::new("damper (locked)", platform, d.mass, at)?);
            }
        }
    }
    sys.about_mass_centre(true);
    Ok(sys)
}

/// Linearizes (re-evaluating `cache`'s records if given), turning a residual nominal
/// force into [`SpacecraftError::NotEquilibrium`].
fn linearize(
    sys: &System,
    cache: Option<&mut ExpansionCache>,
) -> Result<LinearSystem, SpacecraftError> {
    let linear = match cache {
        Some(c) => sys.linearize_affine(c),
        None => sys.linearize(),
    };
    match linear {
        Ok(l) => Ok(l),
        Err(nutate_lagrange::LagrangeError::NominalNotSolution { .. }) => {
            let l = sys.linearize_with_residual()?;
            let (term, value) = l
                .residuals_above(0.0)
                .into_iter()
                .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                .unwrap_or_default();
            Err(SpacecraftError::NotEquilibrium {
                term: format!("generalized force on {term}"),
                value,
                reason: "the nominal motion does not satisfy the equations of motion; it is \
                         set by satellite.rotor.imbalance, satellite.rotor.products_of_inertia, \
                         satellite.fuel.tank_position and satellite.damper.hinge_position"
                    .into(),
            })
        }
        Err(e) => Err(e.into()),
    }
}

/// [`SpacecraftError::NotDecoupled`] for the largest entry linking the spin groups to the
/// rigid transverse groups.
fn check_rigid_decoupling(model: &LinearModel) -> Result<(), SpacecraftError> {
    let others = [groups::NUTATION, groups::FUEL, groups::DAMPER];
    let pairs: Vec<(&str, &str)> = groups::SPIN_GROUPS
        .iter()
        .flat_map(|&spin| others.map(|o| (spin, o)))
        .collect();
    let coupling = CouplingReport::between(model, 1e-12, &pairs);
    for (spin, other) in pairs {
        if let Some(e) = coupling
            .entries(spin, other)
            .into_iter()
            .max_by(|a, b| a.value.abs().total_cmp(&b.value.abs()))
        {
            return Err(SpacecraftError::NotDecoupled {
                term: format!("{}[{},{}]", e.matrix.symbol(), e.row, e.col),
                value: e.value,
            });
        }
    }
    Ok(())
}

/// One symmetric or antisymmetric combination of a wing mode and the per-wing coordinates it
/// is made of: η_a = w_a η + …, η_b = w_b η + … (w = (1/√2, ±s_c/√2)).
#[derive(Debug, Clone, PartialEq)]
pub struct Combination {
    /// The combination's coordinate name (`eps1_sym`, `mu2_anti`, …).
    pub name: String,
    /// Mode class.
    pub class: ModeClass,
    /// 1-based index within the class.
    pub index: usize,
    /// Which combination.
    pub symmetry: Symmetry,
    /// The per-wing coordinates (wing a, wing b).
    pub wing_coordinates: [String; 2],
    /// Their weights (w_a, w_b): the column of the orthonormal change of coordinates.
    pub weights: [f64; 2],
}

/// The combinations of every wing mode, in the order of [`crate::wing::satellite_modes`]
/// (per wing mode: symmetric, antisymmetric).
#[must_use]
pub fn combinations(wings: &FlexibleWings) -> Vec<Combination> {
    let mut out = Vec::with_capacity(2 * wings.wing.modes.len());
    for m in &wings.wing.modes {
        let s = mirror_sign(m.class);
        for (symmetry, sign) in [(Symmetry::Symmetric, s), (Symmetry::Antisymmetric, -s)] {
            out.push(Combination {
                name: combination_name(m.class, m.index, symmetry),
                class: m.class,
                index: m.index,
                symmetry,
                wing_coordinates: WINGS.map(|w| wing_coordinate(w, m.class, m.index)),
                weights: [FRAC_1_SQRT_2, sign * FRAC_1_SQRT_2],
            });
        }
    }
    out
}

fn transform_form(b: &DMatrix<f64>, f: &QuadraticForm) -> QuadraticForm {
    QuadraticForm {
        constant: f.constant,
        gradient: b.transpose() * &f.gradient,
        hessian: b.transpose() * &f.hessian * b,
    }
}

/// The linear system in combination coordinates: every coordinate that is not a per-wing
/// modal coordinate keeps its place and name; the per-wing coordinates are replaced, at the
/// end and in the order of [`combinations`], by the combinations (group `appendage`).
/// q_old = T q_new with T orthonormal, so M, G, D, K, H and the energies' Hessians transform
/// by congruence (Tᵀ X T) and the nominal force by Tᵀ.
///
/// # Errors
/// [`SpacecraftError::InvalidSetting`] if a per-wing coordinate is missing from `lin`.
pub fn combine(lin: &LinearSystem, wings: &FlexibleWings) -> Result<LinearSystem, SpacecraftError> {
    let (t, coordinates) = combination_basis(&lin.model, &combinations(wings))?;
    let model = lin.model.transformed(&t, coordinates)?;
    Ok(combined_forms(lin, &t, model))
}

/// T of q_old = T q_new for the combinations `combos` (every other coordinate kept in place,
/// the combinations at the end) and the new coordinates, for [`combine`].
fn combination_basis(
    lin: &LinearModel,
    combos: &[Combination],
) -> Result<(DMatrix<f64>, Vec<Coordinate>), SpacecraftError> {
    let n = lin.dof();
    let missing = |what: String| SpacecraftError::InvalidSetting {
        field: "flexible wings".into(),
        constraint: what,
    };
    let find = |name: &str| {
        lin.index(name)
            .ok_or_else(|| missing(format!("the linear system has no coordinate {name}")))
    };
    let mut per_wing = vec![false; n];
    let mut cols = Vec::with_capacity(combos.len());
    for c in combos {
        let (a, b) = (find(&c.wing_coordinates[0])?, find(&c.wing_coordinates[1])?);
        per_wing[a] = true;
        per_wing[b] = true;
        cols.push([a, b]);
    }
    let kept: Vec<usize> = (0..n).filter(|&i| !per_wing[i]).collect();
    if kept.len() + combos.len() != n {
        return Err(missing(format!(
            "{} per-wing coordinates for {} combinations",
            n - kept.len(),
            combos.len()
        )));
    }
    let mut t = DMatrix::zeros(n, n);
    for (k, &i) in kept.iter().enumerate() {
        t[(i, k)] = 1.0;
    }
    for (k, (c, rows)) in combos.iter().zip(&cols).enumerate() {
        let col = kept.len() + k;
        t[(rows[0], col)] = c.weights[0];
        t[(rows[1], col)] = c.weights[1];
    }
    let coordinates = kept
        .iter()
        .map(|&i| lin.coordinates[i].clone())
        .chain(
            combos
                .iter()
                .map(|c| Coordinate::new(&c.name, groups::APPENDAGE)),
        )
        .collect();
    Ok((t, coordinates))
}

/// The linear system `lin` in the coordinates q_old = T q_new: `model` (already transformed),
/// the nominal force by Tᵀ and the energies' Hessians by congruence with diag(T, T).
fn combined_forms(lin: &LinearSystem, t: &DMatrix<f64>, model: LinearModel) -> LinearSystem {
    let n = t.nrows();
    let mut b = DMatrix::zeros(2 * n, 2 * n);
    b.view_mut((0, 0), (n, n)).copy_from(t);
    b.view_mut((n, n), (n, n)).copy_from(t);
    LinearSystem {
        model,
        nominal_force: t.transpose() * &lin.nominal_force,
        kinetic: transform_form(&b, &lin.kinetic),
        potential: transform_form(&b, &lin.potential),
        dissipation: transform_form(&b, &lin.dissipation),
        time: lin.time,
    }
}

/// The entry of largest magnitude (signed) among M, G, D, K, H at (`row`, `col`) or
/// (`col`, `row`).
fn largest(sys: &LinearModel, row: usize, col: usize) -> f64 {
    MatrixKind::ALL
        .iter()
        .flat_map(|&k| {
            let m = sys.matrix(k);
            [m[(row, col)], m[(col, row)]]
        })
        .fold(
            0.0,
            |best: f64, v| if v.abs() > best.abs() { v } else { best },
        )
}

/// The balance-condition couplings of the modal coordinates `modal` (indices into `sys`, a
/// system in combination coordinates) with the spin-subsystem coordinates `spin` (α3, β) and
/// the rigid transverse coordinates `transverse`, read off every matrix of the linear
/// equations, for [`classify`].
fn modal_couplings(
    sys: &LinearModel,
    spin: &[usize],
    transverse: &[usize],
    modal: &[usize],
) -> ModalCouplings {
    let strongest = |rows: &[usize], col: usize| {
        rows.iter()
            .map(|&r| largest(sys, r, col))
            .fold(
                0.0,
                |best: f64, v| if v.abs() > best.abs() { v } else { best },
            )
    };
    let nm = modal.len();
    ModalCouplings {
        names: modal
            .iter()
            .map(|&i| sys.coordinates[i].name.clone())
            .collect(),
        spin: modal.iter().map(|&i| strongest(spin, i)).collect(),
        transverse: modal
            .iter()
            .map(|&i| strongest(transverse, i).abs())
            .collect(),
        // Mode–mode coupling is a mass-matrix effect (−P_i·P_j/m): K and D are diagonal in the
        // modes by construction, and reading them here would judge the rounding of a large
        // modal stiffness (ω_i² m_i, up to 1e6 N/m for stiff modes) against the modal mass.
        modal: DMatrix::from_fn(nm, nm, |i, j| sys.mass[(modal[i], modal[j])]),
        modal_mass: modal.iter().map(|&i| sys.mass[(i, i)]).collect(),
    }
}

/// Assembles and linearizes through nutate-lagrange, checks the nominal motion and the
/// spin/transverse decoupling, and extracts the transverse model. With flexible wings the
/// per-wing modal coordinates are first changed to the symmetric/antisymmetric combinations
/// ([`combine`]); the modes are split by the balance conditions as in the hand model
/// (spin-subsystem modes leave the transverse model and join group `spin_appendage` of
/// `full`), and the transverse model has the hand model's names and order: rigid transverse
/// coordinates, then the kept combinations.
///
/// # Errors
/// [`SpacecraftError::NotEquilibrium`] for a residual nominal force;
/// [`SpacecraftError::NotDecoupled`] if the `despin`/`spin` groups couple to the transverse
/// ones, or a mode couples to both; builder failures.
pub fn transverse(sat: &Satellite) -> Result<Transverse, SpacecraftError> {
    transverse_of(sat, None)
}

/// [`transverse`] for another point of a sweep or a boundary, re-evaluated from what `cache`
/// recorded at an earlier call (nutate-lagrange's [`System::linearize_affine`]): a member
/// differing only in coefficients its components enter linearly (the rotor's moments of
/// inertia, the damper's k_d and c_d, the fuel's D_f: every inertia ratio and damper
/// coefficient) is a sum of recorded matrices, equal to the fresh model to rounding and the
/// same bits whatever was visited before; any other change re-expands the changed
/// components ([`System::linearize_reusing`]). Without the full system ([`Transverse::full`] is `None`: carrying its
/// energies into combination coordinates took a tenth of a flexible rebuild). Sweeps and
/// boundary searches keep one cache per thread. Without the builder's coupling report either
/// ([`Transverse::builder_coupling`] is `None`; a sweep point reads the model alone).
///
/// # Errors
/// As [`transverse`].
pub fn transverse_reusing(
    sat: &Satellite,
    cache: &mut ExpansionCache,
) -> Result<Transverse, SpacecraftError> {
    transverse_of(sat, Some(cache))
}

fn transverse_of(
    sat: &Satellite,
    cache: Option<&mut ExpansionCache>,
) -> Result<Transverse, SpacecraftError> {
    let sys = build_system(sat)?;
    // A recorded build is a point of a sweep or a boundary, which reads the transverse model
    // only: the full system's energies are not carried into combination coordinates there.
    let keep_full = cache.is_none();
    let mut lin = linearize(&sys, cache)?;
    let combos = sat.flexible.as_ref().map(combinations);
    // T of the combination coordinates, if any, and the full model in them.
    let (basis, mut full) = match &combos {
        Some(c) => {
            let (t, coordinates) = combination_basis(&lin.model, c)?;
            let full = lin.model.transformed(&t, coordinates)?;
            (Some(t), full)
        }
        // Moved out (the rest of `lin` is the full system's, if kept).
        None => (
            None,
            core::mem::replace(&mut lin.model, LinearModel::zeros(Vec::new())),
        ),
    };
    check_rigid_decoupling(&full)?;
    let mut picked: Vec<usize> = TRANSVERSE
        .iter()
        .filter_map(|(n, _)| full.index(n))
        .collect();
    let mut modal_decoupling = None;
    if let Some(combos) = &combos {
        let in_groups = |gs: &[&str]| -> Vec<usize> {
            (0..full.dof())
                .filter(|&i| gs.contains(&full.coordinates[i].group.as_str()))
                .collect()
        };
        let spin = in_groups(&groups::SPIN_GROUPS);
        let rigid = picked.clone();
        let modal: Vec<usize> = combos
            .iter()
            .map(|c| {
                full.index(&c.name)
                    .ok_or_else(|| SpacecraftError::InvalidSetting {
                        field: "flexible wings".into(),
                        constraint: format!("no combination {}", c.name),
                    })
            })
            .collect::<Result<_, _>>()?;
        let (split, keep) = classify(&modal_couplings(&full, &spin, &rigid, &modal))?;
        for (&i, &k) in modal.iter().zip(&keep) {
            if k {
                picked.push(i);
            } else {
                // So that the builder's group report shows the split: spin-subsystem modes
                // join the despin block, the rest the transverse one.
                full.coordinates[i].group = groups::SPIN_APPENDAGE.into();
            }
        }
        modal_decoupling = Some(split);
    }
    let coupling = keep_full.then(|| CouplingReport::of(&full, 1e-12));
    let mut model = full.select(&picked)?;
    // The exact zeros of the physics (which the hand model has) back where the frames and
    // the combinations left rounding: they decide the state matrix's blocks.
    model.drop_rounding_couplings();
    let full = keep_full.then(|| match &basis {
        Some(t) => combined_forms(&lin, t, full),
        None => LinearSystem { model: full, ..lin },
    });
    Ok(Transverse {
        model,
        modes: Vec::new(),
        modal_decoupling,
        builder_coupling: coupling,
        full,
        assembly: AssemblyKind::Lagrange,
    })
}
