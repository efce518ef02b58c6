//! Malformed files are refused with the line, the field and the offending value.

use nutate_modal::{ModalFileError, NodeTable, Reduction, WriteFormat, load, parse, to_text};

fn sample_json() -> String {
    let text = crate::forms_sample_csv();
    let (_, d) = parse(&text, "s", Reduction::default()).unwrap();
    to_text(&d, "s", WriteFormat::Json).unwrap()
}

fn refused(text: &str, needles: &[&str]) -> ModalFileError {
    let e = parse(text, "f.txt", Reduction::default()).unwrap_err();
    // The message with its chain of sources, as `nutate` prints it.
    let mut msg = e.to_string();
    let mut cause = std::error::Error::source(&e);
    while let Some(c) = cause {
        msg.push_str(&format!(": {c}"));
        cause = c.source();
    }
    for n in needles {
        assert!(msg.contains(n), "{n:?} not in {msg:?}");
    }
    e
}

#[test]
fn json_errors_name_line_column_and_field() {
    let good = sample_json();
    let unknown = good.replacen("\"modal_mass\": 1.0", "\"modal_mas\": 1.0", 1);
    let e = refused(
        &unknown,
        &["f.txt", "appendage.modes[0]", "unknown field `modal_mas`"],
    );
    assert!(matches!(e, ModalFileError::Json { line, .. } if line > 1));
    refused(
        &good.replacen("\"rad/s\"", "\"Hz\"", 1),
        &["units.frequency", "\"Hz\"", "rad/s"],
    );
    refused(
        &good.replacen("nutate/modal/1", "nutate/modal/2", 1),
        &["nutate/modal/2"],
    );
    let bad_value = good.replacen("\"modal_mass\": 1.0", "\"modal_mass\": \"heavy\"", 1);
    refused(&bad_value, &["appendage.modes[0].modal_mass", "heavy"]);
    let cut = &good[..good.len() / 2];
    let e = refused(cut, &["f.txt", "line"]);
    assert!(matches!(e, ModalFileError::Json { .. }));
    refused("{}", &["missing field `schema`"]);
    refused("[rigid]\n", &["no header"]);
    refused("hello", &["not a modal file"]);
}

#[test]
fn modal_csv_errors_name_the_line_and_column() {
    let good = crate::forms_sample_csv();
    refused(
        &good.replace("modal_mass_kg", "modal_mass"),
        &["line 10", "[modes] header", "modal_mass_kg"],
    );
    refused(
        &good.replace("b1,6.25,1", "b1,6.25,one"),
        &["line 11", "modal_mass_kg", "\"one\"", "not a number"],
    );
    refused(
        &good.replace("b1,6.25,1", "b1,inf,1"),
        &["line 11", "frequency_rad_s", "finite"],
    );
    refused(
        &good.replace("mass_kg,2", "mass_kg,2,3"),
        &["line 4", "3 fields"],
    );
    refused(
        &good.replace("inertia_kg_m2,0,0,2\n", ""),
        &["inertia_kg_m2", "3 rows"],
    );
    refused(
        &good.replace("[modes]", "[mode]"),
        &["\"mode\"", "line 9", "unknown section"],
    );
    // Frequencies may be given in Hz, converted by 2π.
    let hz = good.replace("frequency_rad_s", "frequency_hz");
    let (_, d) = parse(&hz, "hz", Reduction::default()).unwrap();
    // Exactly the product 6.25·2π (one rounding), not an approximation of it.
    assert_eq!(
        d.modes[0].frequency.to_bits(),
        (6.25 * 2.0 * std::f64::consts::PI).to_bits()
    );
}

#[test]
fn node_table_errors_name_node_mode_and_line() {
    let good = "[nodes]\nid,x_m,y_m,z_m,mass_kg\n1,1,0,0,2\n2,2,0,0,1\n\
                [frequencies]\nmode,frequency_hz\nb,1\n\
                [shapes]\nmode,node,dx_m,dy_m,dz_m\nb,1,0,0,0.5\nb,2,0,0,1\n";
    NodeTable::from_csv(good, "t").unwrap();
    let e = |t: &str, needles: &[&str]| refused(t, needles);
    e(
        &good.replace("b,2,0,0,1", "b,3,0,0,1"),
        &["line 11", "node", "\"3\"", "not in [nodes]"],
    );
    e(
        &good.replace("b,2,0,0,1", "c,2,0,0,1"),
        &["line 11", "mode", "not in [frequencies]"],
    );
    e(
        &good.replace("b,2,0,0,1", "b,1,0,0,1"),
        &["line 11", "listed twice"],
    );
    e(
        &good.replace("2,2,0,0,1", "2,2,0,0,-1"),
        &["node 2.mass", "-1"],
    );
    e(
        &good.replace("2,2,0,0,1", "1,2,0,0,1"),
        &["line 4", "node listed twice"],
    );
    // A node with rotary inertia needs the rotation columns in [shapes].
    let rot = good
        .replace(
            "mass_kg\n",
            "mass_kg,jxx_kg_m2,jyy_kg_m2,jzz_kg_m2,jxy_kg_m2,jxz_kg_m2,jyz_kg_m2\n",
        )
        .replace("2,2,0,0,1\n", "2,2,0,0,1,1,1,1,0,0,0\n");
    e(&rot, &["rx_rad", "rotary inertia"]);
    // An impossible inertia (I_x > I_y + I_z).
    let rot_ok = rot
        .replace("dz_m\n", "dz_m,rx_rad,ry_rad,rz_rad\n")
        .replace("b,1,0,0,0.5", "b,1,0,0,0.5,0,0,0")
        .replace("b,2,0,0,1", "b,2,0,0,1,0,0.1,0");
    parse(&rot_ok, "ok", Reduction::default()).unwrap();
    e(
        &rot_ok.replace("2,2,0,0,1,1,1,1", "2,2,0,0,1,3,1,1"),
        &["node 2.rotary_inertia", "I_i <= I_j + I_k"],
    );
    // A shape that moves no mass.
    e(
        &good
            .replace("0,0,0.5", "0,0,0")
            .replace("b,2,0,0,1", "b,2,0,0,0"),
        &["mode b.modal_mass", "moves no mass"],
    );
}

#[test]
fn files_that_are_not_regular_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let e = load(dir.path(), "x").unwrap_err();
    assert!(matches!(e, ModalFileError::NotAFile { .. }), "{e:?}");
    let e = load(&dir.path().join("absent.json"), "x").unwrap_err();
    assert!(matches!(e, ModalFileError::Io { .. }), "{e:?}");
    assert!(std::error::Error::source(&e).is_some());
}
