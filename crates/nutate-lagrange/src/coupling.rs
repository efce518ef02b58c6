//! Decoupling analysis: which coordinate groups are coupled, and through which matrix entries,
//! so that balance conditions (the paper's x_ac = I_a13 = I_a23 = y_pc = x_pc = λ1 = 0) can be
//! checked on any configuration.

use crate::linear::{LinearSystem, MatrixKind};
use nutate_core::LinearModel;
use serde::{Deserialize, Serialize};

/// One off-group matrix entry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CouplingEntry {
    /// Which matrix.
    pub matrix: MatrixKind,
    /// Row coordinate.
    pub row: String,
    /// Column coordinate.
    pub col: String,
    /// The entry (SI units of that matrix entry).
    pub value: f64,
}

/// The entries coupling two groups (each pair listed once, with `row` in group `a`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GroupLink {
    /// First group.
    pub a: String,
    /// Second group.
    pub b: String,
    /// The coupling entries.
    pub entries: Vec<CouplingEntry>,
}

/// Result of [`LinearSystem::coupling`] and [`CouplingReport::of`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CouplingReport {
    /// Groups in order of first appearance.
    pub groups: Vec<String>,
    /// Every coupled pair of groups with its entries.
    pub links: Vec<GroupLink>,
    /// The groups partitioned into mutually decoupled sets (connected components).
    pub blocks: Vec<Vec<String>>,
    /// Entries with |value| ≤ `relative_tolerance` × (largest |entry| of the same matrix) are
    /// treated as zero.
    pub relative_tolerance: f64,
}

impl CouplingReport {
    /// Whether groups `a` and `b` are decoupled (no significant entry links them directly).
    #[must_use]
    pub fn decoupled(&self, a: &str, b: &str) -> bool {
        !self
            .links
            .iter()
            .any(|l| (l.a == a && l.b == b) || (l.a == b && l.b == a))
    }

    /// The entries linking groups `a` and `b` (empty if decoupled).
    #[must_use]
    pub fn entries(&self, a: &str, b: &str) -> Vec<&CouplingEntry> {
        self.links
            .iter()
            .filter(|l| (l.a == a && l.b == b) || (l.a == b && l.b == a))
            .flat_map(|l| l.entries.iter())
            .collect()
    }
}

impl LinearSystem {
    /// Which coordinate groups couple, through which entries of M, G, D, K, H
    /// ([`CouplingReport::of`] its model).
    #[must_use]
    pub fn coupling(&self, relative_tolerance: f64) -> CouplingReport {
        CouplingReport::of(&self.model, relative_tolerance)
    }
}

impl CouplingReport {
    /// Which coordinate groups of `model` couple, through which entries of M, G, D, K, H.
    #[must_use]
    pub fn of(model: &LinearModel, relative_tolerance: f64) -> Self {
        Self::restricted(model, relative_tolerance, |_, _| true)
    }

    /// [`of`](Self::of) restricted to the links between the group pairs `pairs` (either
    /// order): their entries are those of the whole report, in the same order, and no other
    /// link is looked for (so `blocks` joins only the groups these links join). For a check
    /// of a few pairs, at a fraction of the whole report's cost.
    ///
    /// ```
    /// use nutate_core::{Coordinate, LinearModel};
    /// use nutate_lagrange::CouplingReport;
    /// let coords = ["x", "y", "z"].map(|n| Coordinate::new(n, n)).to_vec();
    /// let mut m = LinearModel::zeros(coords);
    /// m.mass = nalgebra::DMatrix::identity(3, 3);
    /// m.stiffness[(0, 1)] = 1.0; // x–y
    /// m.stiffness[(1, 2)] = 1.0; // y–z
    /// let some = CouplingReport::between(&m, 1e-12, &[("z", "y")]);
    /// assert_eq!(some.entries("y", "z"), CouplingReport::of(&m, 1e-12).entries("y", "z"));
    /// assert!(some.decoupled("x", "y")); // not looked for
    /// ```
    #[must_use]
    pub fn between(model: &LinearModel, relative_tolerance: f64, pairs: &[(&str, &str)]) -> Self {
        Self::restricted(model, relative_tolerance, |a, b| {
            pairs
                .iter()
                .any(|&(x, y)| (x == a && y == b) || (x == b && y == a))
        })
    }

    /// The report of the links between the groups (named) that `wanted` accepts.
    fn restricted(
        model: &LinearModel,
        relative_tolerance: f64,
        wanted: impl Fn(&str, &str) -> bool,
    ) -> Self {
        let mut groups: Vec<String> = Vec::new();
        for c in &model.coordinates {
            if !groups.contains(&c.group) {
                groups.push(c.group.clone());
            }
        }
        let gi = |i: usize| {
            groups
                .iter()
                .position(|g| *g == model.coordinates[i].group)
                .unwrap_or(0)
        };
        let ng = groups.len();
        let mut links: Vec<Vec<Vec<CouplingEntry>>> = vec![vec![Vec::new(); ng]; ng];
        let n = model.dof();
        // Group of each coordinate, looked up once (not per matrix entry).
        let group_of: Vec<usize> = (0..n).map(gi).collect();
        // The coordinates of the wanted groups after each group, ascending: the only columns
        // a row of that group is checked against.
        let later: Vec<Vec<usize>> = (0..ng)
            .map(|a| {
                let wanted: Vec<bool> = groups.iter().map(|b| wanted(&groups[a], b)).collect();
                (0..n)
                    .filter(|&j| group_of[j] > a && wanted[group_of[j]])
                    .collect()
            })
            .collect();
        for kind in MatrixKind::ALL {
            let m = model.matrix(kind);
            let floor = relative_tolerance * nutate_core::max_abs(m.as_slice());
            for i in 0..n {
                let a = group_of[i];
                for &j in &later[a] {
                    let b = group_of[j];
                    // Each unordered group pair once, row in the earlier group.
                    if m[(i, j)].abs() > floor || m[(j, i)].abs() > floor {
                        let (row, col) = if m[(i, j)].abs() > floor {
                            (i, j)
                        } else {
                            (j, i)
                        };
                        links[a][b].push(CouplingEntry {
                            matrix: kind,
                            row: model.coordinates[row].name.clone(),
                            col: model.coordinates[col].name.clone(),
                            value: m[(row, col)],
                        });
                    }
                }
            }
        }
        // Connected components by union-find over coupled group pairs.
        let mut parent: Vec<usize> = (0..ng).collect();
        fn root(p: &mut [usize], mut x: usize) -> usize {
            while p[x] != x {
                p[x] = p[p[x]];
                x = p[x];
            }
            x
        }
        let mut out_links = Vec::new();
        for a in 0..ng {
            for b in a + 1..ng {
                if !links[a][b].is_empty() {
                    let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
                    parent[ra] = rb;
                    out_links.push(GroupLink {
                        a: groups[a].clone(),
                        b: groups[b].clone(),
                        entries: core::mem::take(&mut links[a][b]),
                    });
                }
            }
        }
        let mut blocks: Vec<(usize, Vec<String>)> = Vec::new();
        for g in 0..ng {
            let r = root(&mut parent, g);
            match blocks.iter_mut().find(|(k, _)| *k == r) {
                Some((_, v)) => v.push(groups[g].clone()),
                None => blocks.push((r, vec![groups[g].clone()])),
            }
        }
        CouplingReport {
            groups,
            links: out_links,
            blocks: blocks.into_iter().map(|(_, v)| v).collect(),
            relative_tolerance,
        }
    }
}
