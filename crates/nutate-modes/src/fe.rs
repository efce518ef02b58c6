//! An independent finite-element model of each class, for cross-checking the exact
//! frequencies: Hermite-cubic beam-column elements (consistent mass, elastic and geometric
//! stiffness) for the reduced boom, linear string elements for the blanket, the tip mass and
//! rotary inertia on the shared tip node. The symmetric-definite problem K x = ω² M x is
//! reduced by the Cholesky factor of M (M = L Lᵀ, C = L⁻¹ K L⁻ᵀ) and solved with faer.
//!
//! Expected convergence: Hermite beam elements converge like h⁴ in ω², linear string
//! elements like h²; the blanket dominates, so the model converges at order 2 (tested).
//! With consistent mass and stiffness the model is a Rayleigh–Ritz approximation of the
//! exact energy functional, so every FE frequency is an upper bound of the exact one.

use crate::class::{BOOMS, ClassModel, TipRotation};
use crate::config::{ArrayConfig, ModeClass};
use crate::error::{ModesError, invalid};
use crate::frequencies::check_class;
use faer::{Mat, Side};

/// Global matrices of the discretised class problem.
struct Assembly {
    k: Mat<f64>,
    m: Mat<f64>,
}

/// DOF numbering: boom nodes 1..=ne carry (w, θ) at 2(i−1), 2(i−1)+1 (θ at the tip dropped
/// when clamped); string interior nodes follow; the string tip node is the boom tip w.
struct Dofs {
    ne: usize,
    ns: usize,
    tip_theta: bool,
}

impl Dofs {
    fn boom_w(&self, node: usize) -> Option<usize> {
        (node > 0).then(|| 2 * (node - 1))
    }
    fn boom_theta(&self, node: usize) -> Option<usize> {
        (node > 0 && (node < self.ne || self.tip_theta)).then(|| 2 * (node - 1) + 1)
    }
    fn boom_count(&self) -> usize {
        2 * self.ne - usize::from(!self.tip_theta)
    }
    fn string(&self, node: usize) -> Option<usize> {
        if node == 0 {
            None
        } else if node == self.ns {
            self.boom_w(self.ne)
        } else {
            Some(self.boom_count() + node - 1)
        }
    }
    fn total(&self) -> usize {
        self.boom_count() + self.ns - 1
    }
}

fn add(mat: &mut Mat<f64>, idx: &[Option<usize>], local: &[[f64; 4]; 4], n: usize, scale: f64) {
    for i in 0..n {
        for j in 0..n {
            if let (Some(gi), Some(gj)) = (idx[i], idx[j]) {
                mat[(gi, gj)] += scale * local[i][j];
            }
        }
    }
}

fn assemble(m: &ClassModel, ne: usize, ns: usize) -> Assembly {
    let dofs = Dofs {
        ne,
        ns,
        tip_theta: m.tip_rotation != TipRotation::Clamped,
    };
    let n = dofs.total();
    let mut k = Mat::<f64>::zeros(n, n);
    let mut mm = Mat::<f64>::zeros(n, n);
    let h = m.length / ne as f64;
    let (ei, nn, mb) = (m.boom_stiffness, m.compression, m.boom_line_density);
    let ke = [
        [12.0, 6.0 * h, -12.0, 6.0 * h],
        [6.0 * h, 4.0 * h * h, -6.0 * h, 2.0 * h * h],
        [-12.0, -6.0 * h, 12.0, -6.0 * h],
        [6.0 * h, 2.0 * h * h, -6.0 * h, 4.0 * h * h],
    ];
    let kg = [
        [36.0, 3.0 * h, -36.0, 3.0 * h],
        [3.0 * h, 4.0 * h * h, -3.0 * h, -h * h],
        [-36.0, -3.0 * h, 36.0, -3.0 * h],
        [3.0 * h, -h * h, -3.0 * h, 4.0 * h * h],
    ];
    let me = [
        [156.0, 22.0 * h, 54.0, -13.0 * h],
        [22.0 * h, 4.0 * h * h, 13.0 * h, -3.0 * h * h],
        [54.0, 13.0 * h, 156.0, -22.0 * h],
        [-13.0 * h, -3.0 * h * h, -22.0 * h, 4.0 * h * h],
    ];
    for e in 0..ne {
        let idx = [
            dofs.boom_w(e),
            dofs.boom_theta(e),
            dofs.boom_w(e + 1),
            dofs.boom_theta(e + 1),
        ];
        add(&mut k, &idx, &ke, 4, BOOMS * ei / h.powi(3));
        // Compression softens: −N/(30h)·Kg.
        add(&mut k, &idx, &kg, 4, -BOOMS * nn / (30.0 * h));
        add(&mut mm, &idx, &me, 4, BOOMS * mb * h / 420.0);
    }
    let hs = m.length / ns as f64;
    let ks = [
        [1.0, -1.0, 0.0, 0.0],
        [-1.0, 1.0, 0.0, 0.0],
        [0.0; 4],
        [0.0; 4],
    ];
    let ms = [
        [2.0, 1.0, 0.0, 0.0],
        [1.0, 2.0, 0.0, 0.0],
        [0.0; 4],
        [0.0; 4],
    ];
    for e in 0..ns {
        let idx = [dofs.string(e), dofs.string(e + 1), None, None];
        add(&mut k, &idx, &ks, 2, m.string_tension / hs);
        add(&mut mm, &idx, &ms, 2, m.string_line_density * hs / 6.0);
    }
    if let Some(v) = dofs.boom_w(ne) {
        mm[(v, v)] += m.tip_mass;
    }
    if let (TipRotation::Inertia(j), Some(t)) = (m.tip_rotation, dofs.boom_theta(ne)) {
        mm[(t, t)] += j;
    }
    Assembly { k, m: mm }
}

/// Generalised symmetric-definite eigenvalues (ascending) of K x = λ M x by Cholesky reduction.
fn generalized_eigenvalues(a: &Assembly) -> Result<Vec<f64>, ModesError> {
    let n = a.k.nrows();
    let llt =
        a.m.llt(Side::Lower)
            .map_err(|e| ModesError::FiniteElement(format!("mass matrix Cholesky: {e:?}")))?;
    let l = llt.L();
    let mut c = a.k.clone();
    l.solve_lower_triangular_in_place(c.as_mut());
    let mut ct = c.transpose().to_owned();
    l.solve_lower_triangular_in_place(ct.as_mut());
    let sym = Mat::from_fn(n, n, |i, j| 0.5 * (ct[(i, j)] + ct[(j, i)]));
    sym.self_adjoint_eigenvalues(Side::Lower)
        .map_err(|e| ModesError::FiniteElement(format!("symmetric eigenvalues: {e:?}")))
}

/// First `n` natural frequencies (rad/s) of `class` from the finite-element model with
/// `boom_elements` Hermite beam-column elements and `string_elements` string elements.
///
/// # Errors
/// As [`crate::natural_frequencies`]; [`ModesError::InvalidParameter`] for fewer than one
/// element or more modes than DOFs; [`ModesError::FiniteElement`] if the solver fails.
pub fn fe_frequencies(
    a: &ArrayConfig,
    class: ModeClass,
    boom_elements: usize,
    string_elements: usize,
    n: usize,
) -> Result<Vec<f64>, ModesError> {
    let m = check_class(a, class, n)?;
    if boom_elements == 0 || boom_elements > 2000 {
        return Err(invalid(
            "boom_elements",
            boom_elements as f64,
            "must be between 1 and 2000",
        ));
    }
    if string_elements == 0 || string_elements > 2000 {
        return Err(invalid(
            "string_elements",
            string_elements as f64,
            "must be between 1 and 2000",
        ));
    }
    let asm = assemble(&m, boom_elements, string_elements);
    let lambda = generalized_eigenvalues(&asm)?;
    if lambda.len() < n {
        return Err(invalid(
            "n (modes requested)",
            n as f64,
            &format!("the model has only {} DOFs", lambda.len()),
        ));
    }
    lambda[..n]
        .iter()
        .map(|&l| {
            if l > 0.0 {
                Ok(l.sqrt())
            } else {
                Err(ModesError::FiniteElement(format!(
                    "non-positive eigenvalue {l}"
                )))
            }
        })
        .collect()
}
