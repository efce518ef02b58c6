//! The residual-flexibility option on the paper's satellite with flexible wings (ζ = 0):
//! the static correction of the truncated wing modes against the 20-modes-per-class answer.

use nutate_spacecraft::vehicle::AppendageModel;
use nutate_spacecraft::{FlexibleConfig, ModeCounts, Spacecraft, SpacecraftError, Vehicle};
use nutate_stability::vehicle::{mode_convergence_study, truncated_with_residual};
use nutate_stability::{VehicleOptions, analyze_vehicle};

fn paper() -> Vehicle {
    let mut flex = Spacecraft::default();
    flex.satellite.flexible = FlexibleConfig::new(ModeCounts::new(1, 1, 1), 0.0);
    Vehicle::from_satellite(&flex.resolve().unwrap()).unwrap()
}

/// With k modes per class plus the residual modes of the others the nutation decay rate is
/// closer to the 20-per-class answer than with k modes alone, at every k (the gain itself is
/// printed and recorded in docs/spacecraft.md §6, not asserted). Both models are Rayleigh–Ritz
/// reductions of the same 20-per-class model and the residual basis contains the plain one,
/// so the ordering is what the method must deliver; no tolerance enters it.
#[test]
fn residual_flexibility_brings_the_nutation_closer_to_the_reference() {
    let s = mode_convergence_study(&paper(), 6, &VehicleOptions::default()).unwrap();
    assert_eq!(s.reference.total_modes, 120);
    for st in &s.steps {
        let (plain, corrected) = (st.re_error.unwrap(), st.residual.re_error.unwrap());
        eprintln!(
            "k = {}: Re N error {plain:.3e} plain ({} modes), {corrected:.3e} with residual \
             ({} modes), gain {:.0}",
            st.modes_per_appendage,
            st.total_modes,
            st.residual.total_modes,
            plain / corrected
        );
        assert!(corrected < plain, "{st:?}");
        // Five residual modes per wing: P_y, P_z, H_x, H_y, H_z carry flexibility, P_x none.
        assert_eq!(st.residual.total_modes, st.total_modes + 10);
    }
}

/// With 19 modes per class kept, one mode per class is truncated and its residual mode is
/// that mode itself (`nutate-modal`'s test), so the model is the 20-per-class one and the
/// nutation eigenvalue equals the reference. Tolerance: the mode data agree to ~1e-12
/// relative and the nutation eigenvalue's condition is ≲ 1e4 (as for the preset test), so
/// 1e-8 of |N|.
#[test]
fn one_truncated_mode_per_class_gives_the_reference() {
    let v = paper();
    let opts = VehicleOptions::default();
    let s = mode_convergence_study(&v, 1, &opts).unwrap();
    let rep = analyze_vehicle(&truncated_with_residual(&v, 19), &opts).unwrap();
    let n = rep.nutation();
    let (dr, di) = (n.re - s.reference.re, n.im - s.reference.im);
    assert!(
        dr.hypot(di) < 1e-8 * s.reference.im.abs(),
        "{n:?} vs {:?}",
        s.reference
    );
}

fn wing_as_modal(v: &mut Vehicle) {
    let AppendageModel::Frusa { array, .. } = &v.appendages[0].model else {
        panic!("the preset's wings are FRUSA");
    };
    let data = nutate_modes::Wing::new(array, [20, 20, 20])
        .unwrap()
        .modal_data();
    v.appendages[0].model = AppendageModel::Modal { data };
    v.appendages[0].damping_ratios.clear();
}

/// Where the correction cannot apply the description is refused naming the field: modal data
/// with no modes beyond those kept, a FRUSA wing at 20 per class, a rigid appendage; and
/// `retained_modes` only for modal data, at most the modes given.
#[test]
fn residual_flexibility_without_truncated_modes_is_refused() {
    let mut v = paper();
    wing_as_modal(&mut v);
    v.appendages[0].residual_flexibility = true;
    let e = v.check().unwrap_err();
    assert!(
        matches!(
            &e,
            SpacecraftError::NoTruncatedModes { field, kept: 60, available: 60 }
                if field == "vehicle.appendages[0].residual_flexibility"
        ),
        "{e}"
    );
    v.appendages[0].retained_modes = Some(61);
    assert!(
        v.check()
            .unwrap_err()
            .to_string()
            .contains("retained_modes")
    );
    v.appendages[0].retained_modes = Some(6);
    v.check().unwrap();
    assert!(analyze_vehicle(&v, &VehicleOptions::default()).is_ok());

    let mut v = paper();
    v.appendages[1].residual_flexibility = true;
    if let AppendageModel::Frusa { modes, .. } = &mut v.appendages[1].model {
        *modes = [20, 20, 0];
    }
    let e = v.check().unwrap_err();
    assert!(
        matches!(
            &e,
            SpacecraftError::NoTruncatedModes {
                kept: 40,
                available: 40,
                ..
            }
        ),
        "{e}"
    );
    v.appendages[1].retained_modes = Some(3);
    let all = v.validate();
    assert!(
        all.iter().any(|e| e
            .to_string()
            .contains("vehicle.appendages[1].retained_modes")),
        "{all:?}"
    );
}
