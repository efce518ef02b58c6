//! A discrete model of an appendage (lumped masses, optionally lumped rotary inertias, any
//! symmetric positive definite stiffness) and ALL its fixed-base modes from nalgebra's
//! symmetric eigensolver: the test oracle of the sum rules.

use nalgebra::{DMatrix, Matrix3, Vector3};
use nutate_modal::{Node, NodeMode, NodeTable};

/// A small deterministic generator (splitmix64) for reproducible stiffness matrices.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        // Uniform in [-1, 1).
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// The degrees of freedom of `nodes`: (node, 0..3 translation / 3..6 rotation).
pub fn dofs(nodes: &[Node]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (k, n) in nodes.iter().enumerate() {
        out.extend((0..3).map(|c| (k, c)));
        if n.rotary_inertia.is_some() {
            out.extend((3..6).map(|c| (k, c)));
        }
    }
    out
}

/// The block-diagonal lumped mass matrix (m𝟙 per node, J per node with rotary inertia).
pub fn mass_matrix(nodes: &[Node]) -> DMatrix<f64> {
    let d = dofs(nodes);
    DMatrix::from_fn(d.len(), d.len(), |a, b| {
        let ((ka, ca), (kb, cb)) = (d[a], d[b]);
        if ka != kb {
            return 0.0;
        }
        match (ca < 3, cb < 3) {
            (true, true) if ca == cb => nodes[ka].mass,
            (false, false) => nodes[ka].rotary_inertia.unwrap()[(ca - 3, cb - 3)],
            _ => 0.0,
        }
    })
}

/// A random SPD stiffness K = BᵀB + 0.1 𝟙 (N/m-like units; the sum rules hold for any).
pub fn random_stiffness(n: usize, rng: &mut Rng) -> DMatrix<f64> {
    let b = DMatrix::from_fn(n, n, |_, _| rng.next());
    b.transpose() * &b + DMatrix::identity(n, n) * 0.1
}

/// All modes of (K, M), lowest first, mass-normalised (φᵀMφ = 1), as a node table; keep
/// the first `keep` (all when `None`).
pub fn modes(nodes: Vec<Node>, k: &DMatrix<f64>, keep: Option<usize>) -> NodeTable {
    let m = mass_matrix(&nodes);
    let l = m.clone().cholesky().expect("M SPD").l();
    let l_inv = l.clone().try_inverse().unwrap();
    let a = &l_inv * k * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let d = dofs(&nodes);
    let count = keep.unwrap_or(order.len());
    let modes = order[..count]
        .iter()
        .enumerate()
        .map(|(i, &col)| {
            let phi = l_inv.transpose() * eig.eigenvectors.column(col);
            let mut translation = vec![Vector3::zeros(); nodes.len()];
            let mut rotation = vec![Vector3::zeros(); nodes.len()];
            for (row, &(node, c)) in d.iter().enumerate() {
                if c < 3 {
                    translation[node][c] = phi[row];
                } else {
                    rotation[node][c - 3] = phi[row];
                }
            }
            NodeMode {
                name: format!("mode{}", i + 1),
                frequency: eig.eigenvalues[col].max(0.0).sqrt(),
                translation,
                rotation,
            }
        })
        .collect();
    NodeTable { nodes, modes }
}

/// A physical inertia tensor J = tr(S)𝟙 − S from a second moment S = AAᵀ + s𝟙 (kg·m²).
pub fn inertia_from(a: &Matrix3<f64>, s: f64) -> Matrix3<f64> {
    let sm = a * a.transpose() + Matrix3::identity() * s;
    Matrix3::identity() * sm.trace() - sm
}

/// A chain of `n` nodes along x (spacing 0.5 m) with masses and, if `rotary`, rotary
/// inertias, all random but physical.
pub fn chain(n: usize, rotary: bool, rng: &mut Rng) -> Vec<Node> {
    (0..n)
        .map(|k| {
            let a = Matrix3::from_fn(|_, _| 0.1 * rng.next());
            Node {
                id: format!("n{}", k + 1),
                position: Vector3::new(0.5 * (k + 1) as f64, 0.1 * rng.next(), 0.1 * rng.next()),
                mass: 1.0 + 0.5 * rng.next(),
                rotary_inertia: rotary.then(|| inertia_from(&a, 0.01)),
            }
        })
        .collect()
}
