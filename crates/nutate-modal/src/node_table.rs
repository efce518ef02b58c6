//! The generic node/shape table of a discrete (lumped-mass or finite-element) model of a
//! cantilevered appendage: nodes with lumped mass (and optionally a lumped rotary inertia),
//! natural frequencies and mode shapes at the nodes, in one CSV file with the sections
//! `[nodes]`, `[frequencies]` and `[shapes]` (layout in `docs/modal.md`). The hybrid-coordinate
//! integrals are computed from it by [`NodeTable::modal_data`].

use crate::csv::{Record, num, only, require, sections, text_field};
use crate::error::{ModalFileError, csv_error};
use nalgebra::{Matrix3, Vector3};
use std::collections::HashMap;

/// One node of the discrete model: a lumped rigid body at `position` that moves with the
/// node's translation and (if it has rotary inertia) small rotation.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// Node label (a finite-element grid id or any text), unique in the table.
    pub id: String,
    /// Position r of the node from the mount point, mount axes (m).
    pub position: Vector3<f64>,
    /// Lumped mass (kg, ≥ 0).
    pub mass: f64,
    /// Lumped inertia tensor J about the node itself, mount axes (kg·m²; tensor entries, so
    /// J_xy = −∫xy dm); `None` for a point mass.
    pub rotary_inertia: Option<Matrix3<f64>>,
}

/// One fixed-base natural mode of the discrete model.
#[derive(Debug, Clone, PartialEq)]
pub struct NodeMode {
    /// Mode label, unique in the table.
    pub name: String,
    /// Natural frequency ω_i (rad/s).
    pub frequency: f64,
    /// Translation φ_i at every node, in the order of [`NodeTable::nodes`] (m per unit η;
    /// zero at a node the table does not list for this mode, e.g. a clamped one).
    pub translation: Vec<Vector3<f64>>,
    /// Small rotation θ_i at every node, same order (rad per unit η; only nodes with rotary
    /// inertia carry mass through it).
    pub rotation: Vec<Vector3<f64>>,
}

/// Nodes and mode shapes of a discrete model of an appendage, about its mount point in
/// mount axes.
#[derive(Debug, Clone, PartialEq)]
pub struct NodeTable {
    /// The nodes.
    pub nodes: Vec<Node>,
    /// The modes, in the order of the `[frequencies]` section.
    pub modes: Vec<NodeMode>,
}

const NODE_HEADER: [&str; 5] = ["id", "x_m", "y_m", "z_m", "mass_kg"];
const ROTARY_HEADER: [&str; 6] = [
    "jxx_kg_m2",
    "jyy_kg_m2",
    "jzz_kg_m2",
    "jxy_kg_m2",
    "jxz_kg_m2",
    "jyz_kg_m2",
];
const SHAPE_HEADER: [&str; 5] = ["mode", "node", "dx_m", "dy_m", "dz_m"];
const ROTATION_HEADER: [&str; 3] = ["rx_rad", "ry_rad", "rz_rad"];
const SECTIONS: [&str; 3] = ["nodes", "frequencies", "shapes"];

/// `header` followed by `extra`.
fn joined(header: &[&'static str], extra: &[&'static str]) -> Vec<&'static str> {
    header.iter().chain(extra).copied().collect()
}

impl NodeTable {
    /// Reads a node table (`origin` names it in errors). Frequencies are in rad/s under the
    /// header `frequency_rad_s` or in Hz under `frequency_hz`. A (mode, node) pair the
    /// `[shapes]` section does not list is a zero displacement (a clamped node need not be
    /// listed); an unknown node or mode, a pair listed twice or a mode without any shape line
    /// is refused.
    ///
    /// # Errors
    /// [`ModalFileError::Csv`] with the line, the column and the offending text.
    pub fn from_csv(text: &str, origin: &str) -> Result<Self, ModalFileError> {
        let secs = sections(text, origin)?;
        only(&secs, &SECTIONS, origin)?;
        let nodes = read_nodes(require(&secs, "nodes", origin)?, origin)?;
        let freq = require(&secs, "frequencies", origin)?;
        let hz = freq.header.fields.get(1).map(String::as_str) == Some("frequency_hz");
        let (unit, scale) = if hz {
            ("frequency_hz", 2.0 * std::f64::consts::PI)
        } else {
            ("frequency_rad_s", 1.0)
        };
        freq.expect_header(origin, &["mode", unit])?;
        let mut modes: Vec<NodeMode> = Vec::with_capacity(freq.rows.len());
        for r in &freq.rows {
            r.expect_len(origin, 2)?;
            if modes.iter().any(|m| m.name == r.fields[0]) {
                return Err(csv_error(
                    origin,
                    r.line,
                    "mode",
                    &r.fields[0],
                    "listed twice",
                ));
            }
            modes.push(NodeMode {
                name: r.fields[0].clone(),
                frequency: r.number(origin, 1, unit)? * scale,
                translation: vec![Vector3::zeros(); nodes.len()],
                rotation: vec![Vector3::zeros(); nodes.len()],
            });
        }
        read_shapes(
            require(&secs, "shapes", origin)?,
            &nodes,
            &mut modes,
            origin,
        )?;
        Ok(Self { nodes, modes })
    }

    /// The table as node-table CSV (rotary-inertia and rotation columns only when some node
    /// has rotary inertia; frequencies in rad/s; shortest round-trip decimals, so
    /// [`NodeTable::from_csv`] gives the table back bit for bit, except that a rotation
    /// at a table without rotary inertia is not written).
    #[must_use]
    pub fn to_csv(&self) -> String {
        let rotary = self.nodes.iter().any(|n| n.rotary_inertia.is_some());
        let v = |x: &Vector3<f64>| format!("{},{},{}", num(x.x), num(x.y), num(x.z));
        let mut out =
            String::from("# nutate node table: mount axes, SI units (docs/modal.md)\n[nodes]\n");
        let header = if rotary {
            joined(&NODE_HEADER, &ROTARY_HEADER)
        } else {
            NODE_HEADER.to_vec()
        };
        out.push_str(&format!("{}\n", header.join(",")));
        for n in &self.nodes {
            out.push_str(&format!(
                "{},{},{}",
                text_field(&n.id),
                v(&n.position),
                num(n.mass)
            ));
            if let Some(j) = &n.rotary_inertia {
                let e = [
                    j[(0, 0)],
                    j[(1, 1)],
                    j[(2, 2)],
                    j[(0, 1)],
                    j[(0, 2)],
                    j[(1, 2)],
                ];
                for x in e {
                    out.push_str(&format!(",{}", num(x)));
                }
            }
            out.push('\n');
        }
        out.push_str("[frequencies]\nmode,frequency_rad_s\n");
        for m in &self.modes {
            out.push_str(&format!("{},{}\n", text_field(&m.name), num(m.frequency)));
        }
        let header = if rotary {
            joined(&SHAPE_HEADER, &ROTATION_HEADER)
        } else {
            SHAPE_HEADER.to_vec()
        };
        out.push_str(&format!("[shapes]\n{}\n", header.join(",")));
        for m in &self.modes {
            for (k, n) in self.nodes.iter().enumerate() {
                out.push_str(&format!(
                    "{},{},{}",
                    text_field(&m.name),
                    text_field(&n.id),
                    v(&m.translation[k])
                ));
                if rotary {
                    out.push_str(&format!(",{}", v(&m.rotation[k])));
                }
                out.push('\n');
            }
        }
        out
    }
}

fn read_nodes(s: &crate::csv::Section, origin: &str) -> Result<Vec<Node>, ModalFileError> {
    let rotary = s.header.fields.len() > NODE_HEADER.len();
    if rotary {
        s.expect_header(origin, &joined(&NODE_HEADER, &ROTARY_HEADER))?;
    } else {
        s.expect_header(origin, &NODE_HEADER)?;
    }
    let mut nodes: Vec<Node> = Vec::with_capacity(s.rows.len());
    for r in &s.rows {
        // A node row may stop after the mass (a point mass) even where the header has the
        // rotary-inertia columns.
        if !(r.fields.len() == 5 || (rotary && r.fields.len() == 11)) {
            r.expect_len(origin, if rotary { 11 } else { 5 })?;
        }
        if nodes.iter().any(|n| n.id == r.fields[0]) {
            return Err(csv_error(
                origin,
                r.line,
                "id",
                &r.fields[0],
                "node listed twice",
            ));
        }
        let rotary_inertia = if r.fields.len() == 11 {
            let c = |i: usize| r.number(origin, 5 + i, ROTARY_HEADER[i]);
            let (xx, yy, zz, xy, xz, yz) = (c(0)?, c(1)?, c(2)?, c(3)?, c(4)?, c(5)?);
            Some(Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz))
        } else {
            None
        };
        nodes.push(Node {
            id: r.fields[0].clone(),
            position: Vector3::new(
                r.number(origin, 1, "x_m")?,
                r.number(origin, 2, "y_m")?,
                r.number(origin, 3, "z_m")?,
            ),
            mass: r.number(origin, 4, "mass_kg")?,
            rotary_inertia,
        });
    }
    Ok(nodes)
}

fn read_shapes(
    s: &crate::csv::Section,
    nodes: &[Node],
    modes: &mut [NodeMode],
    origin: &str,
) -> Result<(), ModalFileError> {
    let rotary = s.header.fields.len() > SHAPE_HEADER.len();
    let width = if rotary {
        s.expect_header(origin, &joined(&SHAPE_HEADER, &ROTATION_HEADER))?;
        8
    } else {
        s.expect_header(origin, &SHAPE_HEADER)?;
        5
    };
    let node_index: HashMap<&str, usize> = nodes
        .iter()
        .enumerate()
        .map(|(i, n)| (n.id.as_str(), i))
        .collect();
    let mode_index: HashMap<String, usize> = modes
        .iter()
        .enumerate()
        .map(|(i, m)| (m.name.clone(), i))
        .collect();
    let mut seen = vec![vec![false; nodes.len()]; modes.len()];
    let vec3 = |r: &Record, at: usize, names: [&str; 3]| -> Result<Vector3<f64>, ModalFileError> {
        Ok(Vector3::new(
            r.number(origin, at, names[0])?,
            r.number(origin, at + 1, names[1])?,
            r.number(origin, at + 2, names[2])?,
        ))
    };
    for r in &s.rows {
        r.expect_len(origin, width)?;
        let i = *mode_index.get(&r.fields[0]).ok_or_else(|| {
            csv_error(origin, r.line, "mode", &r.fields[0], "not in [frequencies]")
        })?;
        let k = *node_index
            .get(r.fields[1].as_str())
            .ok_or_else(|| csv_error(origin, r.line, "node", &r.fields[1], "not in [nodes]"))?;
        if std::mem::replace(&mut seen[i][k], true) {
            return Err(csv_error(
                origin,
                r.line,
                "mode,node",
                &format!("{},{}", r.fields[0], r.fields[1]),
                "listed twice",
            ));
        }
        modes[i].translation[k] = vec3(r, 2, ["dx_m", "dy_m", "dz_m"])?;
        if rotary {
            modes[i].rotation[k] = vec3(r, 5, ROTATION_HEADER)?;
        }
    }
    if let Some(i) = seen.iter().position(|row| !row.contains(&true)) {
        return Err(csv_error(
            origin,
            s.line,
            "[shapes]",
            &modes[i].name,
            "mode has no shape line",
        ));
    }
    if !rotary && let Some(n) = nodes.iter().find(|n| n.rotary_inertia.is_some()) {
        return Err(csv_error(
            origin,
            s.header.line,
            "[shapes] header",
            &n.id,
            "this node has rotary inertia: the shapes need the columns rx_rad,ry_rad,rz_rad",
        ));
    }
    Ok(())
}
