//! The paper's recursive estimator: a sequential extended Kalman filter that rectifies the
//! nominal orbit after every range ("a recursive algorithm for rectification of the nominal
//! orbit after processing each observation").
//!
//! Between observations the estimated satellites are propagated with their STMs from the
//! rectified state (so the reference is re-linearized every time), P⁻ = Φ P Φᵀ + Q with
//! optional white-acceleration process noise (SNC, PSD q in m²/s³:
//! Q = q [[Δt³/3 I, Δt²/2 I], [Δt²/2 I, Δt I]] per satellite). The update uses the Joseph
//! form P = (I − K H) P⁻ (I − K H)ᵀ + K σ² Kᵀ, which stays symmetric positive semi-definite
//! for any gain. An innovation larger than `edit_sigma` √(H P⁻ Hᵀ + σ²) is rejected.

use super::{
    Problem, Residual, ResidualStats, dimension, rotation_generators, split_states,
    whitened_jacobian,
};
use crate::config::{GaugeKind, SolveFor};
use crate::measurement::MeasurementModel;
use crate::observability::{ObservabilityReport, analyse};
use crate::{Matrix6, OrbitError, State6};
use nalgebra::{DMatrix, DVector};

/// Options of the filter.
#[derive(Debug, Clone, PartialEq)]
pub struct EkfOptions {
    /// Gauge: [`GaugeKind::APriori`] (the P₀ regularises), [`GaugeKind::Fixed`] (zero P₀ rows
    /// for `fixed`), or [`GaugeKind::None`] (refused when the data leave a null space).
    pub gauge: GaugeKind,
    /// Indices held fixed with [`GaugeKind::Fixed`].
    pub fixed: Vec<usize>,
    /// White-acceleration PSD, m²/s³ (0 = none).
    pub process_noise: f64,
    /// Innovation gate in σ (0 disables editing).
    pub edit_sigma: f64,
    /// Rank threshold for the observability report.
    pub rank_tolerance: f64,
    /// Weak-direction threshold for the report.
    pub weak_tolerance: f64,
}

/// One step of the filter (step 0 is the epoch, before any data).
#[derive(Debug, Clone, PartialEq)]
pub struct FilterStep {
    /// Time, s.
    pub t: f64,
    /// Predicted state.
    pub x_pred: DVector<f64>,
    /// Predicted covariance.
    pub p_pred: DMatrix<f64>,
    /// Updated (rectified) state.
    pub x: DVector<f64>,
    /// Updated covariance.
    pub p: DMatrix<f64>,
    /// Transition matrix from the previous step.
    pub phi: DMatrix<f64>,
    /// Index of the observation processed (None at the epoch).
    pub observation: Option<usize>,
    /// Pre-fit residual (innovation), m.
    pub innovation: f64,
    /// Innovation standard deviation √(H P⁻ Hᵀ + σ²), m.
    pub innovation_sigma: f64,
    /// Post-fit residual, m.
    pub postfit: f64,
    /// Whether the observation was used.
    pub accepted: bool,
    /// Whether process noise was added in the time update (P⁻ ≠ Φ P Φᵀ).
    pub process_noise_added: bool,
}

/// A whole filter run.
#[derive(Debug, Clone, PartialEq)]
pub struct FilterRun {
    /// Every step, in time order.
    pub steps: Vec<FilterStep>,
    /// Innovations (pre-fit residuals).
    pub residuals: Vec<Residual>,
    /// Innovation statistics.
    pub stats: ResidualStats,
    /// Observability of the data (with the prior share of each weak direction).
    pub observability: ObservabilityReport,
    /// Normalised innovation squared averaged over the used observations (≈ 1).
    pub mean_nis: f64,
    /// Self-consistency of the single pass: the χ² decrease one Gauss–Newton step would still
    /// achieve from the filter's epoch estimate on the same data and prior (≈ 0 when the
    /// filter reached the least-squares optimum; large when early linearization about a poor
    /// nominal left errors the data cannot remove). None for the fixed gauge.
    pub optimality_gap: Option<f64>,
}

fn block_diag(blocks: &[Matrix6]) -> DMatrix<f64> {
    let n = 6 * blocks.len();
    let mut m = DMatrix::zeros(n, n);
    for (b, blk) in blocks.iter().enumerate() {
        m.view_mut((6 * b, 6 * b), (6, 6)).copy_from(blk);
    }
    m
}

fn process_noise(q: f64, dt: f64, sats: usize) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(6 * sats, 6 * sats);
    let dt = dt.abs();
    for s in 0..sats {
        for i in 0..3 {
            let (a, b) = (6 * s + i, 6 * s + 3 + i);
            m[(a, a)] = q * dt.powi(3) / 3.0;
            m[(a, b)] = q * dt * dt / 2.0;
            m[(b, a)] = q * dt * dt / 2.0;
            m[(b, b)] = q * dt;
        }
    }
    m
}

/// Pushes one estimated vector through [t0, t1]: new vector and block-diagonal Φ.
fn propagate<M: MeasurementModel>(
    problem: &Problem<'_, M>,
    x: &DVector<f64>,
    t0: f64,
    t1: f64,
) -> Result<(DVector<f64>, DMatrix<f64>), OrbitError> {
    let mut out = x.clone();
    let mut blocks = Vec::new();
    for b in 0..x.len() / 6 {
        let s = State6::from_column_slice(&x.as_slice()[6 * b..6 * b + 6]);
        let (s1, phi) = if (t1 - t0).abs() == 0.0 {
            (s, Matrix6::identity())
        } else {
            problem.propagator.state_stm_at(&s, t0, t1)?
        };
        out.rows_mut(6 * b, 6).copy_from(&s1);
        blocks.push(phi);
    }
    Ok((out, block_diag(&blocks)))
}

/// Runs the filter from the epoch guess `x0` with covariance `p0`.
///
/// # Errors
/// [`OrbitError::RankDeficient`] when `gauge = none` and the data leave a null space;
/// [`OrbitError::Unsupported`] for the minimum-norm gauge; [`OrbitError::NoMeasurements`]
/// when every observation is occulted or edited; propagation errors.
pub fn run<M: MeasurementModel>(
    problem: &Problem<'_, M>,
    x0: &DVector<f64>,
    p0: &DMatrix<f64>,
    opts: &EkfOptions,
) -> Result<FilterRun, OrbitError> {
    let dim = dimension(problem.solve_for);
    if x0.len() != dim || p0.nrows() != dim || p0.ncols() != dim {
        return Err(OrbitError::invalid(
            "initial guess length",
            x0.len() as f64,
            "must match solve_for (6 or 12)",
        ));
    }
    let mut p = p0.clone();
    match opts.gauge {
        GaugeKind::MinimumNorm => {
            return Err(OrbitError::Unsupported {
                reason: "the minimum-norm gauge needs the batch estimator".into(),
            });
        }
        GaugeKind::Fixed => {
            for &i in &opts.fixed {
                if i >= dim {
                    return Err(OrbitError::invalid(
                        "fixed",
                        i as f64,
                        "index beyond the estimated vector",
                    ));
                }
                p.row_mut(i).fill(0.0);
                p.column_mut(i).fill(0.0);
            }
        }
        GaugeKind::None => {
            // No regularisation is accepted silently: check the data's own rank first.
            let lin = problem.linearize(x0)?;
            let jw = whitened_jacobian(&lin, &lin.visible);
            let rep = analyse(
                &jw,
                &rotation_generators(x0),
                None,
                opts.rank_tolerance,
                opts.weak_tolerance,
            );
            if rep.rank < dim {
                let labels: Vec<String> = rep.weakest.iter().map(|w| w.label.clone()).collect();
                return Err(OrbitError::RankDeficient {
                    rank: rep.rank,
                    dimension: dim,
                    description: labels.join("; "),
                });
            }
        }
        GaugeKind::APriori => {}
    }
    let mut steps = Vec::with_capacity(problem.observations.len() + 1);
    steps.push(FilterStep {
        t: 0.0,
        x_pred: x0.clone(),
        p_pred: p.clone(),
        x: x0.clone(),
        p: p.clone(),
        phi: DMatrix::identity(dim, dim),
        observation: None,
        innovation: 0.0,
        innovation_sigma: 0.0,
        postfit: 0.0,
        accepted: false,
        process_noise_added: false,
    });
    let mut x = x0.clone();
    let mut t = 0.0;
    let mut residuals = Vec::new();
    let mut nis_sum = 0.0;
    for k in 0..problem.observations.len() {
        let st = step(problem, &x, &p, t, k, opts)?;
        let o = &problem.observations[k];
        if st.accepted {
            nis_sum += st.innovation * st.innovation / (st.innovation_sigma * st.innovation_sigma);
        }
        residuals.push(Residual {
            t: o.t,
            link: o.link,
            residual: st.innovation,
            sigma: o.sigma,
            used: st.accepted,
        });
        x = st.x.clone();
        p = st.p.clone();
        t = st.t;
        steps.push(st);
    }
    let stats = ResidualStats::of(&residuals);
    if stats.used == 0 {
        return Err(OrbitError::NoMeasurements {
            reason: "every observation was occulted or edited".into(),
        });
    }
    // Observability of the data, linearized about the final estimate mapped back to the epoch.
    let (x_epoch, _) = propagate(problem, &x, t, 0.0)?;
    let lin = problem.linearize(&x_epoch)?;
    let used: Vec<bool> = residuals.iter().map(|r| r.used).collect();
    let jw = whitened_jacobian(&lin, &used);
    let prior_info = match opts.gauge {
        GaugeKind::APriori => p0.clone().try_inverse(),
        _ => None,
    };
    let observability = analyse(
        &jw,
        &rotation_generators(&x_epoch),
        prior_info.as_ref(),
        opts.rank_tolerance,
        opts.weak_tolerance,
    );
    let optimality_gap = match opts.gauge {
        GaugeKind::APriori | GaugeKind::None => {
            let rw: Vec<f64> = (0..lin.residuals.len())
                .filter(|&i| used[i])
                .map(|i| lin.residuals[i] / lin.sigma[i])
                .collect();
            let prior = (opts.gauge == GaugeKind::APriori).then(|| (x0.clone(), p0.clone()));
            Some(optimality_gap(&jw, &rw, &x_epoch, prior.as_ref()))
        }
        _ => None,
    };
    Ok(FilterRun {
        optimality_gap,
        mean_nis: nis_sum / stats.used as f64,
        steps,
        residuals,
        stats,
        observability,
    })
}

/// One recursive step: propagate the rectified state (x, P) at time `t` to observation `k`,
/// then the Joseph-form update with that range (or none if occulted or edited).
///
/// # Errors
/// Propagation and measurement errors.
pub fn step<M: MeasurementModel>(
    problem: &Problem<'_, M>,
    x: &DVector<f64>,
    p: &DMatrix<f64>,
    t: f64,
    k: usize,
    opts: &EkfOptions,
) -> Result<FilterStep, OrbitError> {
    let dim = x.len();
    let o = problem
        .observations
        .get(k)
        .ok_or_else(|| OrbitError::invalid("observation index", k as f64, "beyond the data"))?;
    let (xp, phi) = propagate(problem, x, t, o.t)?;
    let mut pp = &phi * p * phi.transpose();
    let noise = opts.process_noise > 0.0 && o.t > t;
    if noise {
        pp += process_noise(opts.process_noise, o.t - t, dim / 6);
    }
    let tracker_known = problem
        .known_tracker(k)
        .copied()
        .unwrap_or(problem.tracker0);
    let pred_of = |xv: &DVector<f64>| {
        let (s, tg) = split_states(problem.solve_for, xv, &tracker_known);
        problem.model.predict(o.t, &o.link, &s, &tg)
    };
    let pred = pred_of(&xp)?;
    let mut h = DMatrix::zeros(1, dim);
    match problem.solve_for {
        SolveFor::Target => h.row_mut(0).copy_from_slice(pred.d_target.as_slice()),
        SolveFor::Both => {
            for j in 0..6 {
                h[(0, j)] = pred.d_tracker[j];
                h[(0, 6 + j)] = pred.d_target[j];
            }
        }
    }
    let innov = o.range - pred.range;
    let s = (&h * &pp * h.transpose())[(0, 0)] + o.sigma * o.sigma;
    let accepted =
        pred.visible && (opts.edit_sigma <= 0.0 || innov.abs() <= opts.edit_sigma * s.sqrt());
    let (xu, pu, post) = if accepted {
        let (xu, pu) = joseph_update(&xp, &pp, &h, innov, o.sigma);
        let post = o.range - pred_of(&xu)?.range;
        (xu, pu, post)
    } else {
        (xp.clone(), pp.clone(), innov)
    };
    Ok(FilterStep {
        t: o.t,
        x_pred: xp,
        p_pred: pp,
        x: xu,
        p: pu,
        phi,
        observation: Some(k),
        innovation: innov,
        innovation_sigma: s.sqrt(),
        postfit: post,
        accepted,
        process_noise_added: noise,
    })
}

/// Joseph-form scalar measurement update: K = P⁻Hᵀ/S, x = x⁻ + K ν,
/// P = (I − KH) P⁻ (I − KH)ᵀ + K σ² Kᵀ (symmetrised).
#[must_use]
pub fn joseph_update(
    xp: &DVector<f64>,
    pp: &DMatrix<f64>,
    h: &DMatrix<f64>,
    innovation: f64,
    sigma: f64,
) -> (DVector<f64>, DMatrix<f64>) {
    let dim = xp.len();
    let s = (h * pp * h.transpose())[(0, 0)] + sigma * sigma;
    let kgain = pp * h.transpose() / s;
    let xu = xp + &kgain * innovation;
    let ikh = DMatrix::<f64>::identity(dim, dim) - &kgain * h;
    let pu = &ikh * pp * ikh.transpose() + &kgain * kgain.transpose() * (sigma * sigma);
    let pu = (&pu + pu.transpose()) * 0.5;
    (xu, pu)
}

/// Predicted χ² decrease of one Gauss–Newton step from `x` on the whitened data (`jw`, `rw`)
/// and optional prior (mean, covariance): ‖P_A b‖², the part of the whitened residual vector
/// b that the columns of A = [J_w; L⁻¹] can still explain.
fn optimality_gap(
    jw: &DMatrix<f64>,
    rw: &[f64],
    x: &DVector<f64>,
    prior: Option<&(DVector<f64>, DMatrix<f64>)>,
) -> f64 {
    let dim = jw.ncols();
    let mut a = jw.clone();
    let mut b = DVector::from_column_slice(rw);
    let l_inv = prior.and_then(|(mean, cov)| {
        let l = cov.clone().cholesky().and_then(|c| c.l().try_inverse())?;
        let r = &l * (mean - x);
        Some((l, r))
    });
    if let Some((l, r)) = l_inv {
        let m = a.nrows();
        a = a.resize_vertically(m + dim, 0.0);
        b = b.resize_vertically(m + dim, 0.0);
        a.view_mut((m, 0), (dim, dim)).copy_from(&l);
        b.rows_mut(m, dim).copy_from(&r);
    }
    let svd = a.svd(true, false);
    let smax = svd.singular_values.max();
    let Some(u) = svd.u.as_ref() else {
        return f64::NAN;
    };
    (0..svd.singular_values.len())
        .filter(|&k| svd.singular_values[k] > 1e-9 * smax)
        .map(|k| u.column(k).dot(&b).powi(2))
        .sum()
}
