//! Lagrange's equations read off an expansion: the coefficients at one instant, and the
//! energies the linear system keeps from the reference instant.

use super::Expansion;
use crate::component::Contribution;
use crate::coords::CoordinateRegistry;
use crate::linear::{LinearSystem, QuadraticForm};
use crate::series::{OnAll, Series};
use nalgebra::{DMatrix, DVector};
use nutate_core::{LinearModel, max_abs};

/// Raw coefficients before splitting: M, C (velocity), Kt (displacement), f0, and the nominal
/// generalized momenta p0 = ∂L/∂q̇ (compared in time as well).
#[derive(Clone)]
pub(super) struct Raw {
    pub(super) time: f64,
    pub(super) m: DMatrix<f64>,
    pub(super) c: DMatrix<f64>,
    pub(super) k: DMatrix<f64>,
    pub(super) f0: DVector<f64>,
    pub(super) p0: DVector<f64>,
}

/// T, U and R of one expansion as dense quadratic forms.
#[derive(Clone)]
pub(super) struct Energies {
    kinetic: QuadraticForm,
    potential: QuadraticForm,
    dissipation: QuadraticForm,
}

/// The energies of `e` over its system's 2·n variables.
pub(super) fn energies(registry: &CoordinateRegistry, e: &Expansion) -> Energies {
    let nv = 2 * registry.len();
    Energies {
        kinetic: quadratic(&e.total.kinetic, nv),
        potential: quadratic(&e.total.potential, nv),
        dissipation: quadratic(&e.total.dissipation, nv),
    }
}

fn quadratic(s: &Series, nv: usize) -> QuadraticForm {
    let (gradient, hessian) = s.dense(nv);
    QuadraticForm {
        constant: s.constant_term(),
        gradient,
        hessian,
    }
}

/// The blocks of Lagrange's equations with L = T − U: `(M, C, Kt, f0, p0)` before the
/// generalized forces.
type Blocks = (
    DMatrix<f64>,
    DMatrix<f64>,
    DMatrix<f64>,
    DVector<f64>,
    DVector<f64>,
);

/// Lagrange's equations (Eq. 4) for a second-order Lagrangian L = T − U, dissipation R and
/// forces Q (see docs/lagrange.md): with x = (q, q̇),
/// `M = L_q̇q̇`, `C = L_q̇q − (L_q̇q)ᵀ + R_q̇q̇ − Q_q̇`, `Kt = −L_qq + R_q̇q − Q_q`,
/// `f0 = L_q + Q(0) − R_q̇(0)`.
pub(super) fn extract(registry: &CoordinateRegistry, e: &Expansion) -> Raw {
    let n = registry.len();
    let nv = 2 * n;
    let t = &e.total;
    let (m, mut c, mut k, mut f0, p0) = match (
        t.kinetic.on_all(nv),
        t.potential.on_all(nv),
        t.dissipation.on_all(nv),
    ) {
        (Some(kin), Some(pot), Some(dis)) => by_index(n, &kin, &pot, &dis),
        _ => by_dense(n, t),
    };
    for (i, q) in t.forces.iter().enumerate() {
        f0[i] += q.constant_term();
        for j in q.support() {
            let d = q.gradient(j);
            if j < n {
                k[(i, j)] -= d;
            } else if j < nv {
                c[(i, j - n)] -= d;
            }
        }
    }
    Raw {
        time: e.time,
        m,
        c,
        k,
        f0,
        p0,
    }
}

/// The blocks read entry by entry from totals stored on every variable: each entry is the
/// same operations on the same numbers as in [`by_dense`], without the 2n × 2n arrays.
fn by_index(n: usize, kin: &OnAll<'_>, pot: &OnAll<'_>, dis: &OnAll<'_>) -> Blocks {
    let lh = |i: usize, j: usize| kin.hessian(i, j) - pot.hessian(i, j);
    let lg = |i: usize| kin.gradient(i) - pot.gradient(i);
    let m = DMatrix::from_fn(n, n, |i, j| lh(n + i, n + j));
    let b = DMatrix::from_fn(n, n, |i, j| lh(n + i, j));
    let c = DMatrix::from_fn(n, n, |i, j| {
        (b[(i, j)] - b[(j, i)]) + dis.hessian(n + i, n + j)
    });
    let k = DMatrix::from_fn(n, n, |i, j| -lh(i, j) + dis.hessian(n + i, j));
    let f0 = DVector::from_fn(n, |i, _| lg(i) - dis.gradient(n + i));
    let p0 = DVector::from_fn(n, |i, _| lg(n + i));
    (m, c, k, f0, p0)
}

/// The blocks through the dense gradient and Hessian of T, U and R.
fn by_dense(n: usize, t: &Contribution) -> Blocks {
    let nv = 2 * n;
    let (kg, kh) = t.kinetic.dense(nv);
    let (ug, uh) = t.potential.dense(nv);
    let (rg, rh) = t.dissipation.dense(nv);
    // L = T − U entry by entry: the same numbers as the dense form of the series T − U.
    let lg = &kg - &ug;
    let lh = &kh - &uh;
    let m = lh.view((n, n), (n, n)).into_owned();
    let b = lh.view((n, 0), (n, n)).into_owned();
    let c = &b - b.transpose() + rh.view((n, n), (n, n));
    let k = -lh.view((0, 0), (n, n)) + rh.view((n, 0), (n, n));
    let f0 = DVector::from_fn(n, |i, _| lg[i] - rg[n + i]);
    (m, c, k, f0, lg.rows(n, n).into_owned())
}

impl Energies {
    /// The constants, gradients and Hessians of T, U and R, as slices.
    pub(super) fn fields(&self) -> [&[f64]; 9] {
        let [t, u, r] = [&self.kinetic, &self.potential, &self.dissipation];
        [
            core::slice::from_ref(&t.constant),
            t.gradient.as_slice(),
            t.hessian.as_slice(),
            core::slice::from_ref(&u.constant),
            u.gradient.as_slice(),
            u.hessian.as_slice(),
            core::slice::from_ref(&r.constant),
            r.gradient.as_slice(),
            r.hessian.as_slice(),
        ]
    }

    /// [`fields`](Self::fields), mutable.
    pub(super) fn fields_mut(&mut self) -> [&mut [f64]; 9] {
        let [t, u, r] = [
            &mut self.kinetic,
            &mut self.potential,
            &mut self.dissipation,
        ];
        [
            core::slice::from_mut(&mut t.constant),
            t.gradient.as_mut_slice(),
            t.hessian.as_mut_slice(),
            core::slice::from_mut(&mut u.constant),
            u.gradient.as_mut_slice(),
            u.hessian.as_mut_slice(),
            core::slice::from_mut(&mut r.constant),
            r.gradient.as_mut_slice(),
            r.hessian.as_mut_slice(),
        ]
    }
}

impl Raw {
    /// M, C, Kt, f0 and p0 as slices.
    pub(super) fn fields(&self) -> [&[f64]; 5] {
        [
            self.m.as_slice(),
            self.c.as_slice(),
            self.k.as_slice(),
            self.f0.as_slice(),
            self.p0.as_slice(),
        ]
    }

    /// [`fields`](Self::fields), mutable.
    pub(super) fn fields_mut(&mut self) -> [&mut [f64]; 5] {
        [
            self.m.as_mut_slice(),
            self.c.as_mut_slice(),
            self.k.as_mut_slice(),
            self.f0.as_mut_slice(),
            self.p0.as_mut_slice(),
        ]
    }

    /// The linear system: M, G, D, K, H split from the raw blocks, with the energies of the
    /// same instant.
    pub(super) fn into_linear(self, registry: &CoordinateRegistry, e: Energies) -> LinearSystem {
        let sym = |a: &DMatrix<f64>| (a + a.transpose()) * 0.5;
        let skew = |a: &DMatrix<f64>| (a - a.transpose()) * 0.5;
        LinearSystem {
            model: LinearModel {
                coordinates: registry.coordinates().to_vec(),
                mass: sym(&self.m),
                gyroscopic: skew(&self.c),
                damping: sym(&self.c),
                stiffness: sym(&self.k),
                circulatory: skew(&self.k),
            },
            nominal_force: self.f0,
            kinetic: e.kinetic,
            potential: e.potential,
            dissipation: e.dissipation,
            time: self.time,
        }
    }
}

/// The parts of ∂L/∂q̇ = p₀ + B q + M q̇ whose explicit time derivative enters the equations
/// (column-major n × n M and B, and p₀), read straight from the stored coefficients of T and
/// U: each entry is T's minus U's, exactly the entry of the dense L = T − U.
#[derive(Clone)]
pub(super) struct MomentumParts {
    pub(super) m: DMatrix<f64>,
    pub(super) b: DMatrix<f64>,
    pub(super) p0: DVector<f64>,
}

impl MomentumParts {
    /// The parts of the expansion total `t` of a system of `n` coordinates.
    pub(super) fn of(t: &Contribution, n: usize) -> Self {
        // `vec!` zeroes by calloc, which a fresh buffer needs anyway.
        let zeros = |r: usize, c: usize| DMatrix::from_vec(r, c, vec![0.0; r * c]);
        let mut parts = Self {
            m: zeros(n, n),
            b: zeros(n, n),
            p0: DVector::from_vec(vec![0.0; n]),
        };
        parts.add(t);
        parts
    }

    /// The parts of `t`, replacing the previous contents.
    pub(super) fn refill(&mut self, t: &Contribution) {
        for x in self.parts_mut() {
            x.fill(0.0);
        }
        self.add(t);
    }

    fn add(&mut self, t: &Contribution) {
        let n = self.p0.len();
        for (s, sign) in [(&t.kinetic, 1.0), (&t.potential, -1.0)] {
            s.add_rate_rows(
                n,
                sign,
                self.m.as_mut_slice(),
                self.b.as_mut_slice(),
                self.p0.as_mut_slice(),
            );
        }
        // Each upper entry sums the same terms in the same order as its mirror image.
        self.m.fill_upper_triangle_with_lower_triangle();
    }

    /// M, B and p₀ as slices.
    pub(super) fn fields(&self) -> [&[f64]; 3] {
        self.parts()
    }

    /// [`fields`](Self::fields), mutable.
    pub(super) fn fields_mut(&mut self) -> [&mut [f64]; 3] {
        self.parts_mut()
    }

    /// Whether every entry is zero.
    pub(super) fn is_zero(&self) -> bool {
        self.parts().iter().all(|x| x.iter().all(|&v| v == 0.0))
    }

    /// `self = f(self, other)` entry by entry.
    pub(super) fn combine(&mut self, other: &Self, f: impl Fn(f64, f64) -> f64) {
        for (x, y) in self.parts_mut().into_iter().zip(other.parts()) {
            for (a, &b) in x.iter_mut().zip(y) {
                *a = f(*a, b);
            }
        }
    }

    /// The largest magnitude of M, B and p₀.
    pub(super) fn amax(&self) -> f64 {
        let [m, b, p0] = self.parts().map(max_abs);
        m.max(b).max(p0)
    }

    /// Sets every entry of magnitude at most `floor` to zero.
    pub(super) fn clean(&mut self, floor: f64) {
        for x in self.parts_mut() {
            x.iter_mut()
                .filter(|v| v.abs() <= floor)
                .for_each(|v| *v = 0.0);
        }
    }

    fn parts(&self) -> [&[f64]; 3] {
        [self.m.as_slice(), self.b.as_slice(), self.p0.as_slice()]
    }

    fn parts_mut(&mut self) -> [&mut [f64]; 3] {
        [
            self.m.as_mut_slice(),
            self.b.as_mut_slice(),
            self.p0.as_mut_slice(),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::{by_dense, by_index};
    use crate::component::Contribution;
    use crate::series::Series;
    use proptest::prelude::*;

    fn coefficient() -> impl Strategy<Value = f64> {
        prop_oneof![6 => -10.0..10.0f64, 1 => Just(0.0), 1 => Just(-0.0)]
    }

    /// A series stored on every one of `nv` variables with the given quadratic and linear
    /// terms (as the system's totals are).
    /// Quadratic terms k·x_a·x_b and linear terms g·x_i.
    type Terms = (Vec<(usize, usize, f64)>, Vec<(usize, f64)>);

    fn total(nv: usize, terms: &[(usize, usize, f64)], linear: &[(usize, f64)]) -> Series {
        let mut s = Series::zero_on_all(nv);
        let x = |i: usize| Series::variable(nv, i % nv, 0.0);
        for &(a, b, k) in terms {
            s.add_product(&x(a), &x(b), k);
        }
        for &(i, g) in linear {
            s.add_scaled(&x(i), g);
        }
        s
    }

    fn terms() -> impl Strategy<Value = Terms> {
        (
            proptest::collection::vec((0..10usize, 0..10usize, coefficient()), 0..30),
            proptest::collection::vec((0..10usize, coefficient()), 0..10),
        )
    }

    proptest! {
        /// The entry-by-entry reading of Lagrange's blocks is bit for bit the one through the
        /// dense 2n × 2n forms, with exact zeros among the coefficients.
        #[test]
        fn reading_by_index_is_reading_through_dense_forms(
            n in 1..5usize, t in terms(), u in terms(), r in terms(),
        ) {
            let nv = 2 * n;
            let mut c = Contribution::new(n);
            c.kinetic = total(nv, &t.0, &t.1);
            c.potential = total(nv, &u.0, &u.1);
            c.dissipation = total(nv, &r.0, &r.1);
            let (kin, pot, dis) = (
                c.kinetic.on_all(nv).unwrap(),
                c.potential.on_all(nv).unwrap(),
                c.dissipation.on_all(nv).unwrap(),
            );
            let a = by_index(n, &kin, &pot, &dis);
            let b = by_dense(n, &c);
            let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            prop_assert_eq!(bits(a.0.as_slice()), bits(b.0.as_slice()));
            prop_assert_eq!(bits(a.1.as_slice()), bits(b.1.as_slice()));
            prop_assert_eq!(bits(a.2.as_slice()), bits(b.2.as_slice()));
            prop_assert_eq!(bits(a.3.as_slice()), bits(b.3.as_slice()));
            prop_assert_eq!(bits(a.4.as_slice()), bits(b.4.as_slice()));
        }
    }
}
