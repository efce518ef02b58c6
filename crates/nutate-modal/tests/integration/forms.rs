//! JSON and CSV forms: the FRUSA wing of `nutate-modes` and a node-table appendage with spin
//! integrals survive a round trip bit for bit.

use nutate_core::ModalData;
use nutate_modal::{Format, Reduction, WriteFormat, check, load, parse, to_text};
use nutate_modes::{ArrayConfig, Wing};

fn frusa_wing() -> ModalData {
    let a = ArrayConfig::default();
    Wing::new(&a, [a.bending_modes, a.twisting_modes, a.lateral_modes])
        .unwrap()
        .modal_data()
}

/// Every f64 of the data, for a bit-for-bit comparison (`==` on f64 would call -0.0 and 0.0
/// equal).
fn bits(d: &ModalData) -> Vec<u64> {
    let mut out = vec![d.mass.to_bits()];
    out.extend(
        d.first_moment
            .iter()
            .chain(d.inertia.iter())
            .map(|x| x.to_bits()),
    );
    for m in &d.modes {
        out.extend(
            [m.frequency, m.modal_mass]
                .iter()
                .chain(m.momentum.iter())
                .chain(m.angular_momentum.iter())
                .map(|x| x.to_bits()),
        );
    }
    if let Some(si) = &d.spin_integrals {
        out.extend(
            si.shape_moments
                .iter()
                .chain(&si.shape_products)
                .flat_map(|m| m.iter().map(|x| x.to_bits())),
        );
    }
    out
}

fn round_trip(d: &ModalData, format: WriteFormat) -> ModalData {
    let text = to_text(d, "wing", format).unwrap();
    let (found, back) = parse(&text, "round trip", Reduction::default()).unwrap();
    let want = match format {
        WriteFormat::Json => Format::Json,
        WriteFormat::Csv => Format::Csv,
    };
    assert_eq!(found, want);
    back
}

#[test]
fn frusa_wing_round_trips_bit_for_bit_in_json_and_csv() {
    let wing = frusa_wing();
    assert_eq!(wing.modes.len(), 9, "3 bending, 3 twisting, 3 lateral");
    for format in [WriteFormat::Json, WriteFormat::Csv] {
        let back = round_trip(&wing, format);
        assert_eq!(
            back.modes.iter().map(|m| &m.name).collect::<Vec<_>>(),
            wing.modes.iter().map(|m| &m.name).collect::<Vec<_>>()
        );
        assert_eq!(bits(&back), bits(&wing), "{format:?}");
        assert_eq!(back, wing);
    }
}

#[test]
fn frusa_wing_satisfies_the_sum_rules_with_a_partial_share() {
    let r = check(&frusa_wing(), "wing").unwrap();
    // The retained 9 modes carry most, not all, of the wing's mass normal to the array
    // (bending) and in-plane across it (lateral); they cannot carry the axial (x) mass.
    eprintln!(
        "FRUSA wing fractions: translation {:?}, rotation {:?}",
        r.translation_fraction, r.rotation_fraction
    );
    assert!(r.translation_fraction[0] < 1e-12);
    for k in [1, 2] {
        assert!(
            r.translation_fraction[k] > 0.5 && r.translation_fraction[k] < 1.0,
            "{r:?}"
        );
    }
    assert!(r.translation_missing > 0.0);
}

#[test]
fn node_table_data_with_spin_integrals_round_trip_and_load_from_disk() {
    let mut rng = crate::discrete::Rng(7);
    let nodes = crate::discrete::chain(3, true, &mut rng);
    let k = crate::discrete::random_stiffness(18, &mut rng);
    let table = crate::discrete::modes(nodes, &k, Some(5));
    let d = table.modal_data("t", Reduction::default()).unwrap();
    assert!(d.spin_integrals.is_some());
    for format in [WriteFormat::Json, WriteFormat::Csv] {
        assert_eq!(bits(&round_trip(&d, format)), bits(&d), "{format:?}");
    }
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in [
        ("a.json", to_text(&d, "a", WriteFormat::Json).unwrap()),
        ("a.csv", to_text(&d, "a", WriteFormat::Csv).unwrap()),
        ("nodes.csv", table.to_csv()),
    ] {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        assert_eq!(bits(&load(&p, "a").unwrap()), bits(&d), "{name}");
    }
    // The node table itself round-trips through its CSV.
    let back = nutate_modal::NodeTable::from_csv(&table.to_csv(), "t").unwrap();
    assert_eq!(back, table);
}
