//! A modal appendage on a spinning frame (the spin integrals E_i, F_ij) against the same
//! Lagrangian built from a particle on two sliders with coordinate springs: a tip mass on the
//! spin axis moving across it (centrifugal softening, Coriolis coupling of its two modes) and
//! a balanced pair off the axis moving along it (the shape-moment term), on a spinning hub.

use approx::assert_relative_eq;
use nalgebra::{Matrix3, Vector3};
use nutate_core::SpinIntegrals;
use nutate_lagrange::components::{
    AppendageMode, CoordinateSpring, ModalAppendage, ModalData, Particle, RigidBody,
};
use nutate_lagrange::{
    Angle, EulerSequence, FrameDef, FrameId, LagrangeError, MatrixKind, Offset, System,
};

const SPIN: f64 = 2.5;

/// One particle (mass, position, slider directions with their stiffnesses).
struct Slider {
    mass: f64,
    position: Vector3<f64>,
    axes: Vec<(Vector3<f64>, f64)>,
}

fn sliders() -> Vec<Slider> {
    vec![
        Slider {
            mass: 3.0,
            position: Vector3::new(0.0, 0.0, 1.4),
            axes: vec![(Vector3::x(), 40.0), (Vector3::y(), 55.0)],
        },
        // A balanced pair (the spin axis stays principal through the mass centre).
        Slider {
            mass: 2.0,
            position: Vector3::new(0.7, 0.0, 0.2),
            axes: vec![(Vector3::z(), 30.0)],
        },
        Slider {
            mass: 2.0,
            position: Vector3::new(-0.7, 0.0, 0.2),
            axes: vec![(Vector3::z(), 33.0)],
        },
    ]
}

/// A hub spinning at `SPIN` about its axis 3 (3-2-1 angles, the first spinning).
fn hub() -> (System, FrameId) {
    let mut sys = System::new();
    let a3 = sys.add_coordinate("alpha3", "spin").unwrap();
    let a2 = sys.add_coordinate("alpha2", "nutation").unwrap();
    let a1 = sys.add_coordinate("alpha1", "nutation").unwrap();
    let spin = Angle::Spinning {
        rate: SPIN,
        phase: 0.0,
        perturbation: Some(a3),
    };
    let f = sys
        .add_frame(FrameDef::new("hub", None).euler(
            EulerSequence::S321,
            [spin, Angle::Coordinate(a2), Angle::Coordinate(a1)],
        ))
        .unwrap();
    let j = Matrix3::from_diagonal(&Vector3::new(10.0, 12.0, 16.0));
    sys.add(RigidBody::new("hub", f, 50.0, Vector3::zeros(), j).unwrap());
    sys.about_mass_centre(true);
    (sys, f)
}

/// The sliders as particles with coordinate springs (the first method).
fn as_particles() -> System {
    let (mut sys, f) = hub();
    for (p, s) in sliders().iter().enumerate() {
        let mut at = Offset::fixed(s.position.x, s.position.y, s.position.z);
        for (k, (e, stiffness)) in s.axes.iter().enumerate() {
            let q = sys
                .add_coordinate(&format!("tip.p{p}m{k}"), "appendage")
                .unwrap();
            at = at.with(q, *e);
            sys.add(CoordinateSpring::new(q, *stiffness, 0.0).unwrap());
        }
        sys.add(Particle::new(&format!("particle {p}"), f, s.mass, at).unwrap());
    }
    sys
}

/// The sliders as one modal appendage: each slider direction is a mode whose shape is that
/// direction at its particle (mass-orthogonal: different particles, or orthogonal directions).
fn modal_data(with_spin: bool) -> ModalData {
    let all = sliders();
    let mut modes = Vec::new();
    let mut shapes = Vec::new(); // (particle, direction)
    let (mut mass, mut first, mut inertia) = (0.0, Vector3::zeros(), Matrix3::zeros());
    for (p, s) in all.iter().enumerate() {
        let r = s.position;
        mass += s.mass;
        first += s.mass * r;
        inertia += s.mass * (r.norm_squared() * Matrix3::identity() - r * r.transpose());
        for (k, (e, stiffness)) in s.axes.iter().enumerate() {
            modes.push(AppendageMode {
                name: format!("p{p}m{k}"),
                frequency: (stiffness / s.mass).sqrt(),
                modal_mass: s.mass,
                momentum: s.mass * e,
                angular_momentum: s.mass * r.cross(e),
            });
            shapes.push((p, *e));
        }
    }
    let n = shapes.len();
    let spin_integrals = with_spin.then(|| SpinIntegrals {
        shape_moments: shapes
            .iter()
            .map(|(p, e)| all[*p].mass * all[*p].position * e.transpose())
            .collect(),
        shape_products: (0..n * n)
            .map(|k| {
                let ((pi, ei), (pj, ej)) = (shapes[k / n], shapes[k % n]);
                if pi == pj {
                    all[pi].mass * ei * ej.transpose()
                } else {
                    Matrix3::zeros()
                }
            })
            .collect(),
    });
    ModalData {
        mass,
        first_moment: first,
        inertia,
        modes,
        spin_integrals,
    }
}

fn as_appendage(with_spin: bool) -> System {
    let (mut sys, f) = hub();
    let app = ModalAppendage::new(&mut sys, "tip", "appendage", f, modal_data(with_spin)).unwrap();
    sys.add(app);
    sys
}

#[test]
fn spin_integrals_give_the_particle_lagrangian() {
    let a = as_particles().linearize().unwrap();
    let b = as_appendage(true).linearize().unwrap();
    assert_eq!(a.model.names(), b.model.names());
    // Both are exact second-order expansions of the same Lagrangian, summed in a different
    // order: agreement to rounding of the largest entry (k ≈ 55 N/m, J ≈ 20 kg m²).
    let scale = a.model.stiffness.amax().max(a.model.mass.amax());
    assert!(
        a.model.max_difference(&b.model) < 1e-12 * scale,
        "difference {:e}",
        a.model.max_difference(&b.model)
    );
    // Something spin-specific is compared: the tip mass's transverse stiffness is softened by
    // the centrifugal term, k − μ Ω² (its position is on the axis, r ⟂ e), and its two modes
    // are coupled gyroscopically by 2 μ Ω (Coriolis), with μ = m (M − m)/M the reduced mass
    // about the system mass centre (total M = 57 kg).
    let mu = 3.0 * 54.0 / 57.0;
    let k = b
        .entry(MatrixKind::Stiffness, "tip.p0m0", "tip.p0m0")
        .unwrap();
    assert_relative_eq!(k, 40.0 - mu * SPIN * SPIN, max_relative = 1e-12);
    let g = b
        .entry(MatrixKind::Gyroscopic, "tip.p0m0", "tip.p0m1")
        .unwrap();
    assert_relative_eq!(g.abs(), 2.0 * mu * SPIN, max_relative = 1e-12);
}

#[test]
fn a_spinning_frame_without_spin_integrals_is_refused() {
    let e = as_appendage(false).linearize().unwrap_err();
    assert!(matches!(e, LagrangeError::Unsupported { .. }), "{e}");
    assert!(e.to_string().contains("spin integrals"), "{e}");
}
