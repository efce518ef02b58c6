//! The CSV form of a modal file, for data from a spreadsheet or a finite-element
//! post-processor: one file with the sections `[rigid]` and `[modes]`, optionally
//! `[shape_moments]` and `[shape_products]` (the spin integrals); every header names the
//! SI unit of its column. The layout is documented field by field in `docs/modal.md`.

use crate::csv::{Record, Section, num, only, require, sections, text_field};
use crate::error::{ModalFileError, csv_error};
use nalgebra::{Matrix3, Vector3};
use nutate_core::{AppendageMode, ModalData, SpinIntegrals};
use std::collections::HashMap;

const RIGID_HEADER: [&str; 4] = ["quantity", "x", "y", "z"];
const MODES_HEADER_RAD: [&str; 9] = [
    "name",
    "frequency_rad_s",
    "modal_mass_kg",
    "px_kg",
    "py_kg",
    "pz_kg",
    "hx_kg_m",
    "hy_kg_m",
    "hz_kg_m",
];
const MOMENTS_HEADER: [&str; 5] = ["mode", "row", "x", "y", "z"];
const PRODUCTS_HEADER: [&str; 6] = ["mode_i", "mode_j", "row", "x", "y", "z"];
const SECTIONS: [&str; 4] = ["rigid", "modes", "shape_moments", "shape_products"];

/// `2π`, for a modes header in Hz.
const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// Reads a modal CSV (`origin` names it in errors). Frequencies are in rad/s under the
/// header `frequency_rad_s` or in Hz under `frequency_hz` (converted by 2π). The data are
/// only parsed here, not checked physically: see [`crate::check`].
///
/// # Errors
/// [`ModalFileError::Csv`] with the line, the column or key and the offending text.
pub fn from_csv(text: &str, origin: &str) -> Result<ModalData, ModalFileError> {
    let secs = sections(text, origin)?;
    only(&secs, &SECTIONS, origin)?;
    let (mass, first_moment, inertia) = rigid(require(&secs, "rigid", origin)?, origin)?;
    let modes = modes(require(&secs, "modes", origin)?, origin)?;
    let spin_integrals = spin(&secs, &modes, origin)?;
    Ok(ModalData {
        mass,
        first_moment,
        inertia,
        modes,
        spin_integrals,
    })
}

fn vector(r: &Record, origin: &str, from: usize) -> Result<Vector3<f64>, ModalFileError> {
    let c = |k: usize| r.number(origin, from + k, ["x", "y", "z"][k]);
    Ok(Vector3::new(c(0)?, c(1)?, c(2)?))
}

fn rigid(s: &Section, origin: &str) -> Result<(f64, Vector3<f64>, Matrix3<f64>), ModalFileError> {
    s.expect_header(origin, &RIGID_HEADER)?;
    let (mut mass, mut first) = (None, None);
    let mut inertia = Vec::new();
    for r in &s.rows {
        let key = r.fields[0].as_str();
        let seen = match key {
            "mass_kg" => {
                r.expect_len(origin, 2)?;
                mass.replace(r.number(origin, 1, "mass_kg")?).is_some()
            }
            "first_moment_kg_m" => {
                r.expect_len(origin, 4)?;
                first.replace(vector(r, origin, 1)?).is_some()
            }
            "inertia_kg_m2" => {
                r.expect_len(origin, 4)?;
                inertia.push(vector(r, origin, 1)?);
                inertia.len() > 3
            }
            _ => {
                return Err(csv_error(
                    origin,
                    r.line,
                    "[rigid] quantity",
                    key,
                    "expected mass_kg, first_moment_kg_m or inertia_kg_m2",
                ));
            }
        };
        if seen {
            return Err(csv_error(
                origin,
                r.line,
                "[rigid] quantity",
                key,
                "given too often",
            ));
        }
    }
    let missing = |what: &str| csv_error(origin, s.line, "[rigid]", what, "missing");
    let mass = mass.ok_or_else(|| missing("mass_kg"))?;
    let first = first.ok_or_else(|| missing("first_moment_kg_m"))?;
    if inertia.len() != 3 {
        return Err(csv_error(
            origin,
            s.line,
            "[rigid]",
            "inertia_kg_m2",
            format!("needs 3 rows (x, y, z), found {}", inertia.len()),
        ));
    }
    let j = Matrix3::from_rows(&[
        inertia[0].transpose(),
        inertia[1].transpose(),
        inertia[2].transpose(),
    ]);
    Ok((mass, first, j))
}

fn modes(s: &Section, origin: &str) -> Result<Vec<AppendageMode>, ModalFileError> {
    let mut hz = MODES_HEADER_RAD;
    hz[1] = "frequency_hz";
    let scale = if s.header.fields.get(1).map(String::as_str) == Some("frequency_hz") {
        s.expect_header(origin, &hz)?;
        TWO_PI
    } else {
        s.expect_header(origin, &MODES_HEADER_RAD)?;
        1.0
    };
    s.rows
        .iter()
        .map(|r| {
            r.expect_len(origin, 9)?;
            Ok(AppendageMode {
                name: r.fields[0].clone(),
                frequency: r.number(origin, 1, &s.header.fields[1])? * scale,
                modal_mass: r.number(origin, 2, "modal_mass_kg")?,
                momentum: Vector3::new(
                    r.number(origin, 3, "px_kg")?,
                    r.number(origin, 4, "py_kg")?,
                    r.number(origin, 5, "pz_kg")?,
                ),
                angular_momentum: Vector3::new(
                    r.number(origin, 6, "hx_kg_m")?,
                    r.number(origin, 7, "hy_kg_m")?,
                    r.number(origin, 8, "hz_kg_m")?,
                ),
            })
        })
        .collect()
}

/// 3 × 3 matrices given row by row, keyed by mode names; every row exactly once.
struct RowFill {
    m: Vec<Matrix3<f64>>,
    seen: Vec<[bool; 3]>,
}

impl RowFill {
    fn new(n: usize) -> Self {
        Self {
            m: vec![Matrix3::zeros(); n],
            seen: vec![[false; 3]; n],
        }
    }

    fn put(
        &mut self,
        k: usize,
        r: &Record,
        row_at: usize,
        origin: &str,
    ) -> Result<(), ModalFileError> {
        let row = match r.fields[row_at].as_str() {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            other => {
                return Err(csv_error(
                    origin,
                    r.line,
                    "row",
                    other,
                    "expected x, y or z",
                ));
            }
        };
        if std::mem::replace(&mut self.seen[k][row], true) {
            return Err(csv_error(
                origin,
                r.line,
                "row",
                &r.fields[row_at],
                "given twice",
            ));
        }
        let v = vector(r, origin, row_at + 1)?;
        self.m[k].set_row(row, &v.transpose());
        Ok(())
    }

    fn finish(self, s: &Section, origin: &str) -> Result<Vec<Matrix3<f64>>, ModalFileError> {
        match self.seen.iter().position(|rows| rows.contains(&false)) {
            None => Ok(self.m),
            Some(k) => Err(csv_error(
                origin,
                s.line,
                &format!("[{}]", s.name),
                &format!("matrix {k}"),
                "rows x, y and z all needed",
            )),
        }
    }
}

fn spin(
    secs: &[Section],
    modes: &[AppendageMode],
    origin: &str,
) -> Result<Option<SpinIntegrals>, ModalFileError> {
    let (moments, products) = (
        crate::csv::find(secs, "shape_moments"),
        crate::csv::find(secs, "shape_products"),
    );
    let (Some(ms), Some(ps)) = (moments, products) else {
        if let Some(s) = moments.or(products) {
            return Err(csv_error(
                origin,
                s.line,
                "section",
                &s.name,
                "[shape_moments] and [shape_products] come together",
            ));
        }
        return Ok(None);
    };
    let index: HashMap<&str, usize> = modes
        .iter()
        .enumerate()
        .map(|(i, m)| (m.name.as_str(), i))
        .collect();
    let mode = |r: &Record, at: usize| {
        index.get(r.fields[at].as_str()).copied().ok_or_else(|| {
            csv_error(
                origin,
                r.line,
                "mode",
                &r.fields[at],
                "not a mode of [modes]",
            )
        })
    };
    let n = modes.len();
    ms.expect_header(origin, &MOMENTS_HEADER)?;
    let mut e = RowFill::new(n);
    for r in &ms.rows {
        r.expect_len(origin, 5)?;
        e.put(mode(r, 0)?, r, 1, origin)?;
    }
    ps.expect_header(origin, &PRODUCTS_HEADER)?;
    let mut f = RowFill::new(n * n);
    for r in &ps.rows {
        r.expect_len(origin, 6)?;
        f.put(mode(r, 0)? * n + mode(r, 1)?, r, 2, origin)?;
    }
    Ok(Some(SpinIntegrals {
        shape_moments: e.finish(ms, origin)?,
        shape_products: f.finish(ps, origin)?,
    }))
}

/// The modal CSV of `data` (frequencies in rad/s, numbers as shortest round-trip decimals,
/// so reading it back gives `data` bit for bit). The data are validated first.
///
/// # Errors
/// [`ModalFileError::Invalid`] for data that fail `ModalData::validate`.
pub fn to_csv(data: &ModalData, appendage: &str) -> Result<String, ModalFileError> {
    data.validate(appendage)
        .map_err(|source| ModalFileError::Invalid {
            appendage: appendage.into(),
            source,
        })?;
    let v = |x: &Vector3<f64>| format!("{},{},{}", num(x.x), num(x.y), num(x.z));
    let row = |m: &Matrix3<f64>, i: usize| v(&m.row(i).transpose());
    let mut out = format!(
        "# nutate modal CSV: appendage {appendage} about its mount point, mount axes, SI units \
         (docs/modal.md)\n[rigid]\n{}\nmass_kg,{}\nfirst_moment_kg_m,{}\n",
        RIGID_HEADER.join(","),
        num(data.mass),
        v(&data.first_moment)
    );
    for i in 0..3 {
        out.push_str(&format!("inertia_kg_m2,{}\n", row(&data.inertia, i)));
    }
    out.push_str(&format!("[modes]\n{}\n", MODES_HEADER_RAD.join(",")));
    for m in &data.modes {
        out.push_str(&format!(
            "{},{},{},{},{}\n",
            text_field(&m.name),
            num(m.frequency),
            num(m.modal_mass),
            v(&m.momentum),
            v(&m.angular_momentum)
        ));
    }
    if let Some(si) = &data.spin_integrals {
        let names: Vec<String> = data.modes.iter().map(|m| text_field(&m.name)).collect();
        out.push_str(&format!("[shape_moments]\n{}\n", MOMENTS_HEADER.join(",")));
        for (name, e) in names.iter().zip(&si.shape_moments) {
            for (i, axis) in ["x", "y", "z"].iter().enumerate() {
                out.push_str(&format!("{name},{axis},{}\n", row(e, i)));
            }
        }
        out.push_str(&format!(
            "[shape_products]\n{}\n",
            PRODUCTS_HEADER.join(",")
        ));
        for (a, ni) in names.iter().enumerate() {
            for (b, nj) in names.iter().enumerate() {
                let f = si.product(a, b);
                for (i, axis) in ["x", "y", "z"].iter().enumerate() {
                    out.push_str(&format!("{ni},{nj},{axis},{}\n", row(f, i)));
                }
            }
        }
    }
    Ok(out)
}
