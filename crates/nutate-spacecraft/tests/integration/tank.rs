//! Fuel given by its tank (`nutate_spacecraft::vehicle::tank`): the slug parameters derived
//! from radius, fill fraction, density and kinematic viscosity, against closed forms and
//! against the paper's own fuel section describing the same tank.

use nutate_damping::FuelBodyModel;
use nutate_spacecraft::vehicle::{FuelSlug, FuelTank};
use nutate_spacecraft::{Spacecraft, SpacecraftError, Vehicle};
use std::f64::consts::PI;

fn tank(fill: f64, nu: f64) -> FuelTank {
    FuelTank {
        radius: 0.25,
        fill_fraction: fill,
        density: 1010.0,
        kinematic_viscosity: nu,
        calibration_factor: 1.0,
    }
}

fn slug(t: FuelTank) -> FuelSlug {
    FuelSlug {
        name: "fuel".into(),
        rotor: "rotor".into(),
        active: true,
        position: [0.0, 0.0, 0.1],
        mass: None,
        axial_inertia: None,
        transverse_inertia: None,
        transverse_damping: None,
        axial_damping: None,
        tank: Some(t),
    }
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

/// A full tank is the rigid sphere of liquid: m = ρ(4/3)πR³ and I = (2/5)mR² about every
/// axis (the napkin ring with no hole); a tank at fill f holds f of that mass. Tolerance:
/// a few roundings of the closed forms (1e-14).
#[test]
fn a_full_tank_is_the_rigid_sphere_and_the_fill_sets_the_mass() {
    let t = tank(1.0, 1e-6);
    assert!(t.hollow_ratio().abs() < 1e-15);
    let b = t.body([0.0; 3]);
    let m = 1010.0 * 4.0 / 3.0 * PI * 0.25_f64.powi(3);
    assert!(relative(b.mass, m) < 1e-14, "{} vs {m}", b.mass);
    for i in [b.axial_inertia, b.transverse_inertia] {
        assert!(relative(i, 0.4 * m * 0.0625) < 1e-14, "{i}");
    }
    for f in [0.05, 0.3, 0.7, 0.999] {
        let b = tank(f, 1e-6).body([0.0; 3]);
        assert!(relative(b.mass, f * m) < 1e-13, "fill {f}: {}", b.mass);
        // The hollow spins about the axis: more of the mass sits far from it, so I_a > I_t.
        assert!(b.axial_inertia > b.transverse_inertia, "fill {f}");
    }
}

/// No viscosity, no dissipation: both damping coefficients are exactly 0 at any relative
/// frequency; and c_f ∝ √ν: four times the viscosity doubles the damping (1e-14).
#[test]
fn zero_viscosity_dissipates_nothing_and_damping_grows_as_the_root_of_viscosity() {
    for w in [0.5, 4.2, 30.0] {
        assert_eq!(tank(0.6, 0.0).damping(w, "t").unwrap(), (0.0, 0.0));
    }
    let (a1, a3) = tank(0.6, 1e-6).damping(4.2, "t").unwrap();
    let (b1, b3) = tank(0.6, 4e-6).damping(4.2, "t").unwrap();
    assert!(a1 > 0.0 && a3 > 0.0);
    assert!(relative(b1, 2.0 * a1) < 1e-14 && relative(b3, 2.0 * a3) < 1e-14);
}

/// The tank form of the paper's own fuel (radius 0.8 ft, hollow ratio 0.3, hydrazine,
/// κ_f = 10, the exact napkin-ring inertia) gives the slug the paper's fuel section
/// resolves to, and the same linear model: mass and inertias to 1e-13 (the fill fraction
/// (1 − c²)^{3/2} and back through c = (1 − f^{2/3})^{1/2} loses a few ulps), the damping to
/// 1e-12 (Ω_n from the vehicle's rigid nutation estimate, which is Eq. 3's ω_N to ~1e-14),
/// every matrix entry to 1e-11 of the matrix's largest.
#[test]
fn the_tank_form_of_the_paper_fuel_is_the_paper_slug() {
    let mut desc = Spacecraft::default();
    desc.satellite.fuel.body = FuelBodyModel::NapkinRing;
    let cfg = desc.satellite.fuel.clone();
    let sat = desc.resolve().unwrap();
    let preset = Vehicle::from_satellite(&sat).unwrap();
    let given = &preset.fuel[0];
    let c = cfg.hollow_ratio;
    let mut derived = preset.clone();
    derived.fuel[0] = FuelSlug {
        tank: Some(FuelTank {
            radius: cfg.cavity_radius,
            fill_fraction: (1.0 - c * c).powf(1.5),
            density: cfg.density,
            kinematic_viscosity: cfg.viscosity / cfg.density,
            calibration_factor: cfg.calibration_factor,
        }),
        mass: None,
        axial_inertia: None,
        transverse_inertia: None,
        transverse_damping: None,
        axial_damping: None,
        ..given.clone()
    };
    assert!(derived.validate().is_empty(), "{:?}", derived.validate());
    let (b, g) = (derived.fuel[0].body().unwrap(), given.body().unwrap());
    for (x, y) in [
        (b.mass, g.mass),
        (b.axial_inertia, g.axial_inertia),
        (b.transverse_inertia, g.transverse_inertia),
    ] {
        assert!(relative(x, y) < 1e-13, "{x} vs {y}");
    }
    let omega_n = (derived.inertial_nutation_frequency().unwrap() - sat.spin_rate).abs();
    let (d1, d3) = derived.fuel[0].damping(omega_n).unwrap();
    let (g1, g3) = given.damping(omega_n).unwrap();
    assert!(
        relative(d1, g1) < 1e-12 && relative(d3, g3) < 1e-12,
        "{d1} {d3} vs {g1} {g3}"
    );
    let (x, y) = (
        derived.linearize().unwrap().model,
        preset.linearize().unwrap().model,
    );
    for (p, q) in [
        (&x.mass, &y.mass),
        (&x.gyroscopic, &y.gyroscopic),
        (&x.damping, &y.damping),
        (&x.stiffness, &y.stiffness),
        (&x.circulatory, &y.circulatory),
    ] {
        let scale = q.amax().max(1e-300);
        assert!((p - q).amax() <= 1e-11 * scale, "{p} vs {q}");
    }
}

fn problems(v: &Vehicle) -> Vec<String> {
    v.validate().iter().map(ToString::to_string).collect()
}

fn with_fuel(f: FuelSlug) -> Vehicle {
    let mut desc = Spacecraft::default();
    desc.satellite.fuel.body = FuelBodyModel::NapkinRing;
    let mut v = Vehicle::from_satellite(&desc.resolve().unwrap()).unwrap();
    v.fuel = vec![f];
    v
}

/// Out-of-range tank inputs are refused naming the field and the value; so are a tank
/// given with slug parameters, a slug missing one, and a tank off its rotor's spin axis.
#[test]
fn bad_tanks_name_their_field_and_value() {
    let cases: Vec<(FuelTank, &str, &str)> = vec![
        (tank(0.0, 1e-6), "vehicle.fuel[0].tank.fill_fraction", "0e0"),
        (
            tank(1.5, 1e-6),
            "vehicle.fuel[0].tank.fill_fraction",
            "1.5e0",
        ),
        (
            tank(0.5, -1e-6),
            "vehicle.fuel[0].tank.kinematic_viscosity",
            "-1e-6",
        ),
        (
            FuelTank {
                radius: -0.2,
                ..tank(0.5, 1e-6)
            },
            "vehicle.fuel[0].tank.radius",
            "-2e-1",
        ),
        (
            FuelTank {
                density: f64::NAN,
                ..tank(0.5, 1e-6)
            },
            "vehicle.fuel[0].tank.density",
            "NaN",
        ),
    ];
    for (t, field, value) in cases {
        let p = problems(&with_fuel(slug(t))).join("\n");
        assert!(p.contains(&format!("{field} = {value}")), "{p}");
    }
    let mut both = slug(tank(0.5, 1e-6));
    both.mass = Some(3.0);
    let p = problems(&with_fuel(both)).join("\n");
    assert!(
        p.contains("vehicle.fuel[0].tank") && p.contains("not both"),
        "{p}"
    );
    let mut half = slug(tank(0.5, 1e-6));
    half.tank = None;
    half.mass = Some(3.0);
    let p = problems(&with_fuel(half)).join("\n");
    assert!(
        p.contains("vehicle.fuel[0].axial_inertia") && p.contains("missing"),
        "{p}"
    );
    let mut off = slug(tank(0.5, 1e-6));
    off.position = [0.3, 0.0, 0.0];
    let p = problems(&with_fuel(off)).join("\n");
    assert!(p.contains("vehicle.fuel[0].position = 3e-1"), "{p}");
}

/// A viscosity so large that the Stokes layer is not thin against the liquid is refused when
/// the vehicle is built (Ω_n is known only then), naming the viscosity.
#[test]
fn a_thick_boundary_layer_is_refused() {
    let v = with_fuel(slug(tank(0.5, 1.0)));
    assert!(v.validate().is_empty());
    let e = v.linearize().unwrap_err();
    assert!(
        matches!(&e, SpacecraftError::InvalidParameter { field, .. }
            if field == "vehicle.fuel.fuel.tank.kinematic_viscosity"),
        "{e}"
    );
    assert!(e.to_string().contains("not thin"), "{e}");
}
