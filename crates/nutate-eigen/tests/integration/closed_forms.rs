//! Eigenvalues and eigenvectors of matrices whose spectra are known in closed form.

use crate::common::{
    companion, cyclic_companion, cyclic_roots, match_distances, poly_from_real_roots,
    pseudo_random, worst_match,
};
use approx::assert_relative_eq;
use nalgebra::DMatrix;
use nutate_eigen::{
    Balancing, C64, EigenError, Options, Select, Solver, SolverChoice, Workspace, eigenpairs,
    eigenvalues, relative_residual,
};

const EPS: f64 = f64::EPSILON;

fn c(re: f64, im: f64) -> C64 {
    C64::new(re, im)
}

/// Every vector of the full decomposition has a relative residual ≤ `tol`.
fn assert_all_residuals(a: &DMatrix<f64>, tol: f64) {
    let p = eigenpairs(a, &Options::default()).unwrap();
    assert_eq!(p.vectors.ncols(), a.nrows());
    for (j, r) in p.residuals(a).iter().enumerate() {
        assert!(
            *r <= tol,
            "pair {j}: λ = {} residual {r:e} > {tol:e}",
            p.values[p.indices[j]]
        );
        let norm = p.vectors.column(j).norm();
        assert_relative_eq!(norm, 1.0, epsilon = 1e-14);
    }
}

#[test]
fn companion_matrix_with_known_real_roots() {
    let roots = [1.0, -2.0, 3.0, 0.5, -0.25, 4.0];
    let a = companion(&poly_from_real_roots(&roots));
    let l = eigenvalues(&a, &Options::default()).unwrap();
    let expected: Vec<C64> = roots.iter().map(|&r| c(r, 0.0)).collect();
    // The roots are simple and separated by ≥ 0.25 but the companion matrix is non-normal:
    // condition numbers of these roots are ~1e2–1e3 and ‖A‖ ≈ 30, so the backward-stable
    // error is about 1e3·30·ε ≈ 7e-12.
    for d in match_distances(&l, &expected) {
        assert!(d < 5e-11, "root error {d:e}");
    }
    assert_all_residuals(&a, 1e-13);
}

#[test]
fn companion_matrix_with_complex_roots_of_unity() {
    // x⁸ − 1: the eighth roots of unity (a normal, orthogonal matrix: condition 1, so the
    // error is a few ε).
    let mut coeffs = vec![0.0; 8];
    coeffs[0] = -1.0;
    let a = companion(&coeffs);
    let l = eigenvalues(&a, &Options::default()).unwrap();
    let expected: Vec<C64> = (0..8)
        .map(|k| C64::from_polar(1.0, 2.0 * std::f64::consts::PI * k as f64 / 8.0))
        .collect();
    for d in match_distances(&l, &expected) {
        assert!(d < 20.0 * EPS, "root error {d:e}");
    }
    assert_all_residuals(&a, 1e-14);
}

/// The cyclic companion matrix of x¹⁰ = 1.7748, on which nalgebra 0.35's unbounded Schur
/// iteration cycles forever (its shifts keep the bulge in a cycle): the exceptional shifts
/// break the cycle, and the bounded budget would stop it in any case.
#[test]
fn cyclic_companion_x10_terminates_with_exact_moduli() {
    let n = 10;
    let a = cyclic_companion(n, 1.7748);
    let mut ws = Workspace::new();
    let l = ws.eigenvalues(&a, &Options::default()).unwrap().to_vec();
    let expected = cyclic_roots(n, 1.7748);
    // A scaled orthogonal matrix (normal): errors of a few ε‖A‖.
    for d in match_distances(&l, &expected) {
        assert!(d < 50.0 * EPS, "error {d:e}");
    }
    assert!(ws.last_sweeps() < 30 * 10, "sweeps {}", ws.last_sweeps());
    assert_all_residuals(&a, 1e-14);
}

#[test]
fn a_spent_iteration_budget_is_a_typed_error() {
    // One iteration per deflation (the smallest budget) cannot finish the cyclic matrix.
    let n = 10;
    let a = cyclic_companion(n, 1.7748);
    let opts = Options::default()
        .with_iteration_factor(1)
        .with_balancing(Balancing::None);
    let mut ws = Workspace::new();
    // Budget max(10, n)·1 = 10 iterations for the first deflation: the cyclic matrix needs
    // the exceptional shift after 10, so this fails; the checked path then uses faer.
    match ws.eigenvalues(&a, &opts) {
        Err(EigenError::NoConvergence {
            solver: Solver::Nutate,
            iterations,
            n: 10,
            ..
        }) => {
            assert_eq!(iterations, 10);
        }
        other => panic!("expected NoConvergence, got {other:?}"),
    }
    let checked = ws
        .eigenvalues_checked(&a, &opts.with_solver(SolverChoice::Nutate))
        .unwrap();
    assert_eq!(checked.solver, Solver::Faer);
    assert!(matches!(
        checked.primary_failure,
        Some(EigenError::NoConvergence { .. })
    ));
    let pairs = ws
        .eigenpairs_checked(&a, &opts.with_solver(SolverChoice::Nutate), Select::All)
        .unwrap();
    assert_eq!(pairs.pairs.solver, Solver::Faer);
    assert!(pairs.max_residual < 1e-13);
    let no_fallback = opts.with_solver(SolverChoice::Nutate).with_fallback(false);
    assert!(matches!(
        ws.eigenvalues_checked(&a, &no_fallback),
        Err(EigenError::NoConvergence { .. })
    ));
}

/// A rotation/gyroscopic block matrix: blocks [[0, ω], [−ω, 0]] mixed by an orthogonal
/// similarity have the purely imaginary spectrum ±iω.
#[test]
fn rotation_blocks_have_purely_imaginary_spectra() {
    let omegas = [0.3, 1.0, 2.5, 7.65, 40.0];
    let n = 2 * omegas.len();
    let mut b = DMatrix::zeros(n, n);
    for (k, &w) in omegas.iter().enumerate() {
        b[(2 * k, 2 * k + 1)] = w;
        b[(2 * k + 1, 2 * k)] = -w;
    }
    let q = pseudo_random(n, 7).qr().q();
    let a = &q * b * q.transpose();
    let l = eigenvalues(&a, &Options::default()).unwrap();
    let expected: Vec<C64> = omegas
        .iter()
        .flat_map(|&w| [c(0.0, w), c(0.0, -w)])
        .collect();
    // Normal matrix, ‖A‖₂ = 40: errors ≲ n ε ‖A‖ ≈ 1e-13.
    for d in match_distances(&l, &expected) {
        assert!(d < 1e-12, "error {d:e}");
    }
    for z in &l {
        assert!(z.re.abs() < 1e-12, "not imaginary: {z}");
    }
    assert_all_residuals(&a, 1e-14);
}

#[test]
fn gyroscopic_second_order_system() {
    // ẍ + 3ẏ + 2x = 0, ÿ − 3ẋ + 5y = 0: ω⁴ − 16ω² + 10 = 0.
    let a = DMatrix::from_row_slice(
        4,
        4,
        &[
            0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, -2.0, 0.0, 0.0, -3.0, 0.0, -5.0, 3.0, 0.0,
        ],
    );
    let disc = 54.0_f64.sqrt();
    let (w1, w2) = ((8.0 - disc).sqrt(), (8.0 + disc).sqrt());
    let l = eigenvalues(&a, &Options::default()).unwrap();
    let expected = [c(0.0, w1), c(0.0, -w1), c(0.0, w2), c(0.0, -w2)];
    for d in match_distances(&l, &expected) {
        assert!(d < 1e-13, "error {d:e}");
    }
    assert_all_residuals(&a, 1e-14);
}

/// J = [[1, 1], [δ, 1]] has eigenvalues 1 ± √δ: nearly defective for small δ, where a
/// perturbation η of the entries moves them by ≈ η/(2√δ).
#[test]
fn nearly_defective_two_by_two() {
    for &delta in &[1e-4_f64, 1e-8, 1e-12] {
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 1.0, delta, 1.0]);
        let l = eigenvalues(&a, &Options::default()).unwrap();
        let s = delta.sqrt();
        let expected = [c(1.0 + s, 0.0), c(1.0 - s, 0.0)];
        let tol = 4.0 * EPS / (2.0 * s) + 4.0 * EPS;
        for d in match_distances(&l, &expected) {
            assert!(d < tol, "δ = {delta:e}: error {d:e} > {tol:e}");
        }
        assert_all_residuals(&a, 1e-15);
    }
}

/// A 4×4 Jordan block with δ in the corner: eigenvalues 1 + δ^(1/4) i^k. Rounding of size
/// η ≈ ε changes δ by ~η, so |λ − 1| is δ^(1/4)(1 + O(η/δ)) — here a relative 1e-4.
#[test]
fn perturbed_jordan_block() {
    let delta = 1e-12;
    let mut a = DMatrix::identity(4, 4);
    for i in 0..3 {
        a[(i, i + 1)] = 1.0;
    }
    a[(3, 0)] = delta;
    let l = eigenvalues(&a, &Options::default()).unwrap();
    let r = delta.powf(0.25);
    let expected: Vec<C64> = (0..4)
        .map(|k| c(1.0, 0.0) + C64::from_polar(r, std::f64::consts::FRAC_PI_2 * k as f64))
        .collect();
    for d in match_distances(&l, &expected) {
        assert!(d < 1e-3 * r, "error {d:e} vs radius {r:e}");
    }
    assert_all_residuals(&a, 1e-14);
}

/// A graded similarity B = D T D⁻¹ of a dense symmetric T with D = diag(10^(2k)), entries
/// from 1e-14 to 1e14. Its eigenvalues are those of T, but their condition numbers in B are
/// ‖D u‖‖D⁻¹u‖ ≫ 1; balancing recovers D up to powers of two, so the eigenvalues come out to
/// ε‖T‖ again, while without it the error is far larger.
#[test]
fn graded_matrix_needs_balancing() {
    let m = 8;
    let r = pseudo_random(m, 21);
    let t = &r + r.transpose();
    let exact: Vec<C64> = t
        .clone()
        .symmetric_eigen()
        .eigenvalues
        .iter()
        .map(|&x| c(x, 0.0))
        .collect();
    let d: Vec<f64> = (0..m).map(|k| 10f64.powi(2 * k as i32)).collect();
    let a = DMatrix::from_fn(m, m, |i, j| d[i] * t[(i, j)] / d[j]);
    let balanced = eigenvalues(&a, &Options::default()).unwrap();
    // Symmetric T (condition 1), ‖T‖ ≈ 4: the balanced problem is within a power of two per
    // row of T, so errors of a few n ε ‖T‖ ≈ 1e-14, plus the 1e-15 of the reference.
    let worst_b = worst_match(&balanced, &exact);
    assert!(worst_b < 1e-12, "balanced error {worst_b:e}");
    let plain = eigenvalues(&a, &Options::default().with_balancing(Balancing::None)).unwrap();
    let worst_p = worst_match(&plain, &exact);
    assert!(
        worst_p > 1e3 * worst_b,
        "unbalanced error {worst_p:e} not worse than {worst_b:e}"
    );
    assert_all_residuals(&a, 1e-13);
}

#[test]
fn diagonal_with_wildly_different_scales_is_exact() {
    let diag = [1e-300, -3e-10, 1.0, 7.5e10, -2e150, 4e300];
    let a = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&diag));
    let l = eigenvalues(&a, &Options::default()).unwrap();
    let mut got: Vec<f64> = l.iter().map(|z| z.re).collect();
    got.sort_by(f64::total_cmp);
    let mut want = diag.to_vec();
    want.sort_by(f64::total_cmp);
    // The permutation isolates every entry: the eigenvalues are the entries, bit for bit.
    assert_eq!(got, want);
    assert!(l.iter().all(|z| z.im == 0.0));
    let p = eigenpairs(&a, &Options::default()).unwrap();
    for (j, &k) in p.indices.iter().enumerate() {
        let v: Vec<C64> = p.vectors.column(j).iter().copied().collect();
        assert!(relative_residual(&a, p.values[k], &v) == 0.0);
    }
}

#[test]
fn one_by_one_and_empty() {
    let a = DMatrix::from_element(1, 1, -4.25);
    let p = eigenpairs(&a, &Options::default()).unwrap();
    assert_eq!(p.values, vec![c(-4.25, 0.0)]);
    assert_eq!(p.vectors[(0, 0)], c(1.0, 0.0));
    let e = DMatrix::<f64>::zeros(0, 0);
    assert!(eigenvalues(&e, &Options::default()).unwrap().is_empty());
    assert!(
        eigenpairs(&e, &Options::default())
            .unwrap()
            .values
            .is_empty()
    );
}

#[test]
fn two_by_two_closed_forms() {
    // Complex: [[a, b], [c, d]] with (a − d)² + 4bc < 0.
    let a = DMatrix::from_row_slice(2, 2, &[1.0, -5.0, 2.0, 3.0]);
    // λ = 2 ± i√(10 − 1) = 2 ± 3i.
    let l = eigenvalues(&a, &Options::default()).unwrap();
    for d in match_distances(&l, &[c(2.0, 3.0), c(2.0, -3.0)]) {
        assert!(d < 8.0 * EPS * 5.0, "error {d:e}");
    }
    // The positive imaginary part comes first.
    assert!(l[0].im > 0.0 && l[1].im < 0.0);
    assert_all_residuals(&a, 1e-15);
    // Real: [[4, 1], [2, 3]]: 5 and 2.
    let b = DMatrix::from_row_slice(2, 2, &[4.0, 1.0, 2.0, 3.0]);
    let l = eigenvalues(&b, &Options::default()).unwrap();
    for d in match_distances(&l, &[c(5.0, 0.0), c(2.0, 0.0)]) {
        assert!(d < 8.0 * EPS * 5.0, "error {d:e}");
    }
    assert_all_residuals(&b, 1e-15);
}

#[test]
fn zero_matrix() {
    let a = DMatrix::zeros(5, 5);
    let p = eigenpairs(&a, &Options::default()).unwrap();
    assert!(p.values.iter().all(|z| *z == c(0.0, 0.0)));
    assert!(p.residuals(&a).iter().all(|r| *r == 0.0));
    for j in 0..5 {
        assert_relative_eq!(p.vectors.column(j).norm(), 1.0, epsilon = 1e-15);
    }
    let s = Workspace::new()
        .eigenpairs_selected(&a, &Options::default(), Select::Indices(&[0, 3]))
        .unwrap();
    assert_eq!(s.indices, vec![0, 3]);
}

#[test]
fn non_finite_and_non_square_input_are_typed_errors() {
    let mut a = DMatrix::from_element(3, 3, 1.0);
    a[(2, 1)] = f64::NAN;
    match eigenvalues(&a, &Options::default()) {
        Err(EigenError::NonFinite {
            row: 2,
            col: 1,
            value,
        }) => assert!(value.is_nan()),
        other => panic!("{other:?}"),
    }
    a[(2, 1)] = f64::NEG_INFINITY;
    assert!(matches!(
        eigenpairs(&a, &Options::default()),
        Err(EigenError::NonFinite { row: 2, col: 1, .. })
    ));
    assert!(matches!(
        Workspace::new().eigenpairs_checked(&a, &Options::default(), Select::All),
        Err(EigenError::NonFinite { .. })
    ));
    let r = DMatrix::<f64>::zeros(2, 3);
    assert!(matches!(
        eigenvalues(&r, &Options::default()),
        Err(EigenError::NotSquare { rows: 2, cols: 3 })
    ));
}

#[test]
fn invalid_options_are_rejected() {
    let a = DMatrix::<f64>::identity(2, 2);
    for o in [
        Options::default().with_iteration_factor(0),
        Options::default().with_residual_tolerance(0.0),
        Options::default().with_residual_tolerance(f64::NAN),
    ] {
        assert!(matches!(
            eigenvalues(&a, &o),
            Err(EigenError::InvalidOption { .. })
        ));
    }
    assert!(Options::default().validate().is_ok());
}

/// The selected vectors (Hessenberg inverse iteration) equal the full ones (Schur
/// back-substitution) up to a unit phase, for a non-normal matrix with complex pairs.
#[test]
fn selected_vectors_match_the_full_decomposition() {
    let a = pseudo_random(12, 3);
    let opts = Options::default();
    let mut ws = Workspace::new();
    let full = ws.eigenpairs(&a, &opts).unwrap();
    let pick = [0, 3, 4, 11];
    let sel = ws
        .eigenpairs_selected(&a, &opts, Select::Indices(&pick))
        .unwrap();
    assert_eq!(sel.values, full.values);
    assert_eq!(sel.indices, pick);
    for (j, &k) in sel.indices.iter().enumerate() {
        let u = sel.vectors.column(j);
        let v = full.vectors.column(k);
        // |uᴴv| = 1 for the same unit vector; random 12×12 eigenvalues are separated by
        // ~0.1 with condition ≲ 10, so the two computations agree to ~1e-13.
        let overlap = u.dotc(&v).norm();
        assert!((overlap - 1.0).abs() < 1e-10, "pair {k}: |uᴴv| = {overlap}");
    }
    for r in sel.residuals(&a) {
        assert!(r < 1e-13, "residual {r:e}");
    }
    // By predicate and by nearest target.
    let pos = ws
        .eigenpairs_selected(&a, &opts, Select::Where(&|l| l.im > 0.0))
        .unwrap();
    assert!(pos.indices.iter().all(|&k| full.values[k].im > 0.0));
    assert_eq!(
        pos.indices.len(),
        full.values.iter().filter(|l| l.im > 0.0).count()
    );
    let target = full.values[4] + c(1e-3, -1e-3);
    let near = ws
        .eigenpairs_selected(&a, &opts, Select::Nearest(&[target]))
        .unwrap();
    assert_eq!(near.indices, vec![4]);
    assert!(matches!(
        ws.eigenpairs_selected(&a, &opts, Select::Indices(&[12])),
        Err(EigenError::IndexOutOfRange { index: 12, n: 12 })
    ));
}

#[test]
fn checked_entry_reports_the_solver_and_residuals() {
    let a = pseudo_random(20, 11);
    let mut ws = Workspace::new();
    for choice in [SolverChoice::Nutate, SolverChoice::Faer, SolverChoice::Auto] {
        let opts = Options::default().with_solver(choice);
        let p = ws.eigenpairs_checked(&a, &opts, Select::All).unwrap();
        assert_eq!(p.residuals.len(), 20);
        assert!(p.max_residual < 1e-13, "{choice:?}: {:e}", p.max_residual);
        assert!(p.primary_failure.is_none());
        let expected = match choice {
            SolverChoice::Faer => Solver::Faer,
            SolverChoice::Nutate => Solver::Nutate,
            SolverChoice::Auto => nutate_eigen::preferred(nutate_eigen::Task::Eigenpairs, 20),
        };
        assert_eq!(p.pairs.solver, expected);
    }
    // A tolerance no solver meets: both fail, and the error says why each did.
    let strict = Options::default().with_residual_tolerance(1e-300);
    match ws.eigenpairs_checked(&a, &strict, Select::Indices(&[0])) {
        Err(EigenError::BothFailed { primary, fallback }) => {
            assert!(matches!(*primary, EigenError::ResidualTooLarge { .. }));
            assert!(matches!(*fallback, EigenError::ResidualTooLarge { .. }));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn workspace_reuse_gives_identical_results() {
    let mut ws = Workspace::with_order(30);
    let a = pseudo_random(30, 5);
    let b = pseudo_random(7, 9);
    let first = ws.eigenvalues(&a, &Options::default()).unwrap().to_vec();
    let _ = ws.eigenvalues(&b, &Options::default()).unwrap();
    let _ = ws.eigenpairs(&b, &Options::default()).unwrap();
    let again = ws.eigenvalues(&a, &Options::default()).unwrap().to_vec();
    assert_eq!(first, again);
}
