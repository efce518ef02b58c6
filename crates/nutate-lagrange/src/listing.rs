//! Human-readable "symbolic-style" listings: T, U and R to second order and the linearized
//! equations, with coordinate names and numeric coefficients.

use crate::linear::{LinearSystem, MatrixKind, QuadraticForm};
use core::fmt::Write;

/// Name of series variable `i`: `q` for a coordinate, `q'` for its rate.
fn var_name(lin: &LinearSystem, i: usize) -> String {
    let n = lin.dof();
    if i < n {
        lin.coordinates[i].name.clone()
    } else {
        format!("{}'", lin.coordinates[i - n].name)
    }
}

fn term(out: &mut String, first: &mut bool, coef: f64, what: &str) {
    let sign = if coef < 0.0 { '-' } else { '+' };
    if *first {
        let lead = if coef < 0.0 { "-" } else { "" };
        let _ = write!(out, "{lead}{:.6e}·{what}", coef.abs());
        *first = false;
    } else {
        let _ = write!(out, " {sign} {:.6e}·{what}", coef.abs());
    }
}

/// One quadratic form as `c + Σ gᵢ xᵢ + Σ_{i≤j} cᵢⱼ xᵢ xⱼ`, coefficients below `floor` dropped.
#[must_use]
pub fn format_quadratic(
    lin: &LinearSystem,
    symbol: &str,
    form: &QuadraticForm,
    floor: f64,
) -> String {
    let nv = form.gradient.len();
    let mut s = format!("{symbol} = {:.6e}", form.constant);
    let mut first = false;
    for i in 0..nv {
        let g = form.gradient[i];
        if g.abs() > floor {
            term(&mut s, &mut first, g, &var_name(lin, i));
        }
    }
    for i in 0..nv {
        for j in i..nv {
            let c = if i == j {
                0.5 * form.hessian[(i, i)]
            } else {
                form.hessian[(i, j)]
            };
            if c.abs() > floor {
                let what = if i == j {
                    format!("{}²", var_name(lin, i))
                } else {
                    format!("{}·{}", var_name(lin, i), var_name(lin, j))
                };
                term(&mut s, &mut first, c, &what);
            }
        }
    }
    s
}

/// The linearized equation of each coordinate:
/// `[q_i]  Σ M q'' + Σ (G+D) q' + Σ (K+H) q = f0_i`.
#[must_use]
pub fn format_equations(lin: &LinearSystem, floor: f64) -> String {
    let n = lin.dof();
    let c = lin.velocity_matrix();
    let k = lin.displacement_matrix();
    let mut s = String::new();
    for i in 0..n {
        let _ = write!(s, "[{}]  ", lin.coordinates[i].name);
        let mut first = true;
        for (m, suffix) in [(&lin.mass, "''"), (&c, "'"), (&k, "")] {
            for j in 0..n {
                if m[(i, j)].abs() > floor {
                    let what = format!("{}{suffix}", lin.coordinates[j].name);
                    term(&mut s, &mut first, m[(i, j)], &what);
                }
            }
        }
        if first {
            s.push('0');
        }
        let _ = writeln!(s, " = {:.6e}", lin.nominal_force[i]);
    }
    s
}

/// The complete listing: coordinates, T, U, R and the equations (coefficients with magnitude
/// ≤ 1e-14 of the largest matrix entry are omitted as rounding noise).
#[must_use]
pub fn listing(lin: &LinearSystem) -> String {
    let scale = MatrixKind::ALL
        .iter()
        .map(|k| lin.matrix(*k).amax())
        .fold(lin.nominal_force.amax(), f64::max);
    let floor = 1e-14 * scale;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Generalized coordinates ({}), expansion at t = {} s:",
        lin.dof(),
        lin.time
    );
    for (i, c) in lin.coordinates.iter().enumerate() {
        let _ = writeln!(
            s,
            "  {:>3}  {:<24} group {:<12} nominal {}",
            i, c.name, c.group, c.nominal
        );
    }
    let _ = writeln!(s, "\nEnergies to second order (x' = rate of x):");
    for (sym, f) in [
        ("T", &lin.kinetic),
        ("U", &lin.potential),
        ("R", &lin.dissipation),
    ] {
        let _ = writeln!(s, "  {}", format_quadratic(lin, sym, f, floor));
    }
    let _ = writeln!(
        s,
        "\nLinearized equations  M q'' + (G + D) q' + (K + H) q = f0:"
    );
    s.push_str(&format_equations(lin, floor));
    s
}

impl LinearSystem {
    /// The human-readable listing of T, U, R and the equations (see [`listing`]).
    #[must_use]
    pub fn listing(&self) -> String {
        listing(self)
    }
}
