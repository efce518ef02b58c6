//! Iterated batch weighted least squares (Gauss–Newton), solved by Householder QR of the
//! whitened, column-equilibrated Jacobian (never the normal equations, which would square a
//! condition number of ~1e5 and more), with optional a-priori information and gauge options.

use super::{
    Linearization, Problem, Residual, ResidualStats, rotation_generators, whitened_jacobian,
};
use crate::OrbitError;
use crate::config::GaugeKind;
use crate::measurement::MeasurementModel;
use crate::observability::{ObservabilityReport, analyse};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Options of the batch estimator.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchOptions {
    /// Gauge.
    pub gauge: GaugeKind,
    /// A-priori mean and covariance (used with [`GaugeKind::APriori`]).
    pub prior: Option<(DVector<f64>, DMatrix<f64>)>,
    /// Indices of states held fixed ([`GaugeKind::Fixed`]).
    pub fixed: Vec<usize>,
    /// Edit residuals beyond this many σ × max(1, weighted RMS); 0 disables.
    pub edit_sigma: f64,
    /// Maximum iterations.
    pub max_iterations: usize,
    /// Converged when every correction is below this many formal σ.
    pub convergence: f64,
    /// Relative singular-value threshold of the numerical rank.
    pub rank_tolerance: f64,
    /// Relative threshold for weak directions in the report.
    pub weak_tolerance: f64,
}

/// Result of a batch fit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BatchSolution {
    /// Estimated epoch state (6 or 12), m and m/s.
    pub state: Vec<f64>,
    /// Formal covariance (row-major, dim × dim); zero rows/columns for fixed states; the
    /// pseudo-inverse for the minimum-norm gauge.
    pub covariance: Vec<Vec<f64>>,
    /// Gauss–Newton iterations done.
    pub iterations: usize,
    /// Post-fit residuals at the solution.
    pub residuals: Vec<Residual>,
    /// Their statistics.
    pub stats: ResidualStats,
    /// Observability of the data (and prior share, if any).
    pub observability: ObservabilityReport,
    /// Gauge in force.
    pub gauge: GaugeKind,
}

impl BatchSolution {
    /// The state as a vector.
    #[must_use]
    pub fn state_vector(&self) -> DVector<f64> {
        DVector::from_column_slice(&self.state)
    }

    /// The covariance as a matrix.
    #[must_use]
    pub fn covariance_matrix(&self) -> DMatrix<f64> {
        let n = self.state.len();
        DMatrix::from_fn(n, n, |i, j| self.covariance[i][j])
    }
}

/// Converts a matrix to nested rows (for serialisation).
#[must_use]
pub fn to_rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

struct Step {
    dx: DVector<f64>,
    cov: DMatrix<f64>,
}

fn used_flags(lin: &Linearization, edit: f64, wrms: f64) -> Vec<bool> {
    (0..lin.residuals.len())
        .map(|i| {
            lin.visible[i]
                && (edit <= 0.0 || (lin.residuals[i] / lin.sigma[i]).abs() <= edit * wrms.max(1.0))
        })
        .collect()
}

/// One Gauss–Newton correction on the free columns.
fn solve_step(
    lin: &Linearization,
    used: &[bool],
    x: &DVector<f64>,
    opts: &BatchOptions,
    free: &[usize],
    lambda: f64,
) -> Result<Step, OrbitError> {
    let dim = x.len();
    let jw = whitened_jacobian(lin, used);
    let rw: Vec<f64> = (0..lin.residuals.len())
        .filter(|&i| used[i])
        .map(|i| lin.residuals[i] / lin.sigma[i])
        .collect();
    let mut rows = jw.nrows();
    let prior_rows = match (&opts.gauge, &opts.prior) {
        (GaugeKind::APriori, Some((mean, cov))) => {
            let not_pd = || OrbitError::NotPositiveDefinite {
                what: "a-priori covariance".into(),
            };
            let chol = cov.clone().cholesky().ok_or_else(not_pd)?;
            let l_inv = chol.l().try_inverse().ok_or_else(not_pd)?;
            rows += dim;
            Some((l_inv.clone(), &l_inv * (mean - x)))
        }
        (GaugeKind::APriori, None) => {
            return Err(OrbitError::Unsupported {
                reason: "gauge = a_priori needs a prior".into(),
            });
        }
        _ => None,
    };
    let nf = free.len();
    let mut a = DMatrix::zeros(rows, nf);
    let mut b = DVector::zeros(rows);
    for i in 0..jw.nrows() {
        for (c, &j) in free.iter().enumerate() {
            a[(i, c)] = jw[(i, j)];
        }
        b[i] = rw[i];
    }
    if let Some((l_inv, rp)) = &prior_rows {
        for i in 0..dim {
            for (c, &j) in free.iter().enumerate() {
                a[(jw.nrows() + i, c)] = l_inv[(i, j)];
            }
            b[jw.nrows() + i] = rp[i];
        }
    }
    let scale = DVector::from_fn(nf, |c, _| {
        let n = a.column(c).norm();
        if n > 0.0 { 1.0 / n } else { 1.0 }
    });
    for c in 0..nf {
        let s = scale[c];
        a.column_mut(c).scale_mut(s);
    }
    if lambda > 0.0 {
        // Levenberg–Marquardt rows √λ I in equilibrated coordinates (scale invariant).
        let m = a.nrows();
        a = a.resize_vertically(m + nf, 0.0);
        b = b.resize_vertically(m + nf, 0.0);
        for c in 0..nf {
            a[(m + c, c)] = lambda.sqrt();
        }
    }
    let (dx_eq, cov_eq) = if opts.gauge == GaugeKind::MinimumNorm {
        let svd = a.svd(true, true);
        let smax = svd.singular_values.max();
        let tol = opts.rank_tolerance * smax;
        let u = svd.u.as_ref().ok_or_else(|| OrbitError::Unsupported {
            reason: "SVD failed".into(),
        })?;
        let vt = svd.v_t.as_ref().ok_or_else(|| OrbitError::Unsupported {
            reason: "SVD failed".into(),
        })?;
        let mut dx = DVector::zeros(nf);
        let mut cov = DMatrix::zeros(nf, nf);
        for k in 0..svd.singular_values.len() {
            let s = svd.singular_values[k];
            if s > tol {
                let vk = vt.row(k).transpose();
                dx += &vk * (u.column(k).dot(&b) / s);
                cov += &vk * vk.transpose() / (s * s);
            }
        }
        (dx, cov)
    } else {
        if a.nrows() < nf {
            return Err(OrbitError::NoMeasurements {
                reason: format!("{} usable rows for {nf} unknowns", a.nrows()),
            });
        }
        let qr = a.qr();
        let r = qr.r();
        let mut qtb = b.clone();
        qr.q_tr_mul(&mut qtb);
        let r_inv = r
            .clone()
            .try_inverse()
            .ok_or_else(|| OrbitError::NotPositiveDefinite {
                what: "triangular factor of the information matrix".into(),
            })?;
        let dx = &r_inv * qtb.rows(0, nf);
        (dx, &r_inv * r_inv.transpose())
    };
    let mut dx = DVector::zeros(dim);
    let mut cov = DMatrix::zeros(dim, dim);
    for (c, &j) in free.iter().enumerate() {
        dx[j] = dx_eq[c] * scale[c];
        for (c2, &j2) in free.iter().enumerate() {
            cov[(j, j2)] = cov_eq[(c, c2)] * scale[c] * scale[c2];
        }
    }
    Ok(Step { dx, cov })
}

/// Fits the epoch state by iterated weighted least squares from the guess `x0`.
///
/// With [`GaugeKind::None`] (or [`GaugeKind::Fixed`] that leaves a defect) a rank-deficient
/// problem is refused with [`OrbitError::RankDeficient`], whose message names the
/// unobservable directions (e.g. "common rotation of the orbits about the polar axis").
///
/// # Errors
/// [`OrbitError::RankDeficient`], [`OrbitError::NotConverged`], [`OrbitError::NoMeasurements`],
/// propagation and measurement errors.
pub fn fit<M: MeasurementModel>(
    problem: &Problem<'_, M>,
    x0: &DVector<f64>,
    opts: &BatchOptions,
) -> Result<BatchSolution, OrbitError> {
    let dim = problem.dim();
    if x0.len() != dim {
        return Err(OrbitError::invalid(
            "initial guess length",
            x0.len() as f64,
            "must match solve_for (6 or 12)",
        ));
    }
    let fixed: Vec<usize> = if opts.gauge == GaugeKind::Fixed {
        opts.fixed.clone()
    } else {
        Vec::new()
    };
    if fixed.iter().any(|&i| i >= dim) {
        return Err(OrbitError::invalid(
            "fixed",
            dim as f64,
            "fixed state index beyond the estimated vector",
        ));
    }
    let free: Vec<usize> = (0..dim).filter(|i| !fixed.contains(i)).collect();
    let prior_info = match (&opts.gauge, &opts.prior) {
        (GaugeKind::APriori, Some((_, cov))) => cov.clone().try_inverse(),
        _ => None,
    };
    // Without a prior the joint problem's weak directions make Gauss–Newton crawl from a poor
    // guess; when a prior is supplied it is used to reach the basin first, and the requested
    // gauge then takes over from that point (the final solution carries no prior).
    let mut x = match (&opts.gauge, &opts.prior) {
        (GaugeKind::None | GaugeKind::Fixed | GaugeKind::MinimumNorm, Some(_)) => {
            let warm = BatchOptions {
                gauge: GaugeKind::APriori,
                ..opts.clone()
            };
            if matches!(opts.gauge, GaugeKind::None | GaugeKind::Fixed) {
                let lin0 = problem.linearize(x0)?;
                let used0 = used_flags(&lin0, 0.0, f64::INFINITY);
                check_rank(&lin0, &used0, x0, &free, opts)?;
            }
            let mut start = fit(problem, x0, &warm)?.state_vector();
            for &j in &fixed {
                start[j] = x0[j];
            }
            start
        }
        _ => x0.clone(),
    };
    let mut lin = problem.linearize(&x)?;
    let mut wrms = f64::INFINITY;
    let mut used = used_flags(&lin, opts.edit_sigma, wrms);
    let mut last_step = f64::INFINITY;
    let mut lambda = 0.0;
    let mut small_cost_changes = 0;
    for it in 1..=opts.max_iterations {
        if !used.iter().any(|&u| u) {
            return Err(OrbitError::NoMeasurements {
                reason: "no visible, unedited observation".into(),
            });
        }
        if it == 1 && matches!(opts.gauge, GaugeKind::None | GaugeKind::Fixed) {
            check_rank(&lin, &used, &x, &free, opts)?;
        }
        let cost = cost_of(&lin, &used, &x, opts);
        // Levenberg–Marquardt: pure Gauss–Newton while the cost falls, damped otherwise
        // (the joint problem's weak directions make the first undamped steps far too long).
        let (step, x_new, lin_new) = loop {
            let step = solve_step(&lin, &used, &x, opts, &free, lambda)?;
            let x_try = &x + &step.dx;
            let trial = problem.linearize(&x_try);
            if let Ok(lt) = trial {
                let used_try: Vec<bool> = used
                    .iter()
                    .zip(&lt.visible)
                    .map(|(u, v)| *u && *v)
                    .collect();
                if cost_of(&lt, &used_try, &x_try, opts) <= cost {
                    lambda = if lambda < 1e-6 { 0.0 } else { lambda / 10.0 };
                    break (step, x_try, lt);
                }
            }
            lambda = if lambda == 0.0 { 1e-3 } else { lambda * 10.0 };
            if lambda > 1e12 {
                return Err(OrbitError::NotConverged {
                    estimator: "batch least squares (no descent step)".into(),
                    iterations: it,
                    last_step,
                });
            }
        };
        x = x_new;
        lin = lin_new;
        let n_used = used.iter().filter(|&&u| u).count().max(1) as f64;
        wrms = ((0..lin.residuals.len())
            .filter(|&i| used[i])
            .map(|i| (lin.residuals[i] / lin.sigma[i]).powi(2))
            .sum::<f64>()
            / n_used)
            .sqrt();
        used = used_flags(&lin, opts.edit_sigma, wrms);
        last_step = free
            .iter()
            .map(|&j| {
                let s = step.cov[(j, j)].sqrt();
                if s > 0.0 { step.dx[j].abs() / s } else { 0.0 }
            })
            .fold(0.0, f64::max);
        // A χ² change below COST_TOLERANCE is statistically invisible (χ² of n ranges has a
        // spread √(2n) ≈ 50); along the J2-weak directions of the joint problem Gauss–Newton
        // otherwise crawls for many iterations through a flat, slightly curved valley.
        let new_cost = cost_of(&lin, &used, &x, opts);
        let cost_settled = (cost - new_cost).abs() < COST_TOLERANCE;
        small_cost_changes = if cost_settled {
            small_cost_changes + 1
        } else {
            0
        };
        if last_step < opts.convergence || small_cost_changes >= 2 {
            return finish(
                problem,
                &x,
                &lin,
                &used,
                opts,
                &free,
                it,
                prior_info.as_ref(),
            );
        }
    }
    Err(OrbitError::NotConverged {
        estimator: "batch least squares".into(),
        iterations: opts.max_iterations,
        last_step,
    })
}

/// Absolute change of the weighted cost χ² below which an iteration counts as settled.
pub const COST_TOLERANCE: f64 = 1e-2;

/// Weighted cost Σ (r/σ)² over `used` plus the a-priori term.
fn cost_of(lin: &Linearization, used: &[bool], x: &DVector<f64>, opts: &BatchOptions) -> f64 {
    let data: f64 = (0..lin.residuals.len())
        .filter(|&i| used[i])
        .map(|i| (lin.residuals[i] / lin.sigma[i]).powi(2))
        .sum();
    let prior = match (&opts.gauge, &opts.prior) {
        (GaugeKind::APriori, Some((mean, cov))) => {
            let d = x - mean;
            cov.clone().cholesky().map_or(0.0, |c| d.dot(&c.solve(&d)))
        }
        _ => 0.0,
    };
    data + prior
}

/// Refuses a rank-deficient problem when no gauge regularises it.
fn check_rank(
    lin: &Linearization,
    used: &[bool],
    x: &DVector<f64>,
    free: &[usize],
    opts: &BatchOptions,
) -> Result<(), OrbitError> {
    let jw = whitened_jacobian(lin, used);
    let jf = DMatrix::from_fn(jw.nrows(), free.len(), |i, c| jw[(i, free[c])]);
    let gen_full = rotation_generators(x);
    let gens = DMatrix::from_fn(free.len(), 3, |c, k| gen_full[(free[c], k)]);
    let rep = analyse(&jf, &gens, None, opts.rank_tolerance, opts.weak_tolerance);
    if rep.rank < free.len() {
        let labels: Vec<String> = rep
            .weakest
            .iter()
            .map(|w| {
                format!(
                    "{} (relative singular value {:.1e}, rotation cosine {:.6})",
                    w.label, w.relative, w.rotation_share
                )
            })
            .collect();
        return Err(OrbitError::RankDeficient {
            rank: rep.rank,
            dimension: free.len(),
            description: labels.join("; "),
        });
    }
    Ok(())
}

fn finish<M: MeasurementModel>(
    problem: &Problem<'_, M>,
    x: &DVector<f64>,
    lin: &Linearization,
    used: &[bool],
    opts: &BatchOptions,
    free: &[usize],
    iterations: usize,
    prior_info: Option<&DMatrix<f64>>,
) -> Result<BatchSolution, OrbitError> {
    let step = solve_step(lin, used, x, opts, free, 0.0)?;
    let residuals: Vec<Residual> = problem
        .observations
        .iter()
        .enumerate()
        .map(|(i, o)| Residual {
            t: o.t,
            link: o.link,
            residual: lin.residuals[i],
            sigma: o.sigma,
            used: used[i],
        })
        .collect();
    let jw = whitened_jacobian(lin, used);
    let observability = analyse(
        &jw,
        &rotation_generators(x),
        prior_info,
        opts.rank_tolerance,
        opts.weak_tolerance,
    );
    Ok(BatchSolution {
        state: x.iter().copied().collect(),
        covariance: to_rows(&step.cov),
        iterations,
        stats: ResidualStats::of(&residuals),
        residuals,
        observability,
        gauge: opts.gauge,
    })
}
