//! Parallel sweeps (rayon) and the data series of the paper's rigid-array figures:
//! Fig. 5 (c_d stability band vs R for each spin rate), Fig. 7 (−Re N at c_d = 0.015 lb-s/ft
//! vs R) and Fig. 10 rigid (rotor-only damping R boundary vs spin rate).
//!
//! Every function takes a progress callback `progress(done, total)`, called from worker
//! threads as points finish.

use crate::analysis::analyze;
use crate::boundary::{
    BoundaryOptions, CdBand, cd_band, lowest_stabilizable_ratio, ratio_boundary,
};
use crate::config::SatelliteConfig;
use crate::error::StabilityError;
use crate::path::{NutationPath, Parameter, with_parameter};
use crate::satellite::Satellite;
use rayon::prelude::*;
use serde::Serialize;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A progress callback: (points done, points total).
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

/// A no-op progress callback.
pub fn no_progress(_: usize, _: usize) {}

/// `n` evenly spaced values from `a` to `b` inclusive.
#[must_use]
pub fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![a],
        _ => (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect(),
    }
}

fn counter<'a>(total: usize, progress: Progress<'a>) -> impl Fn() + Sync + 'a {
    let done = AtomicUsize::new(0);
    move || progress(done.fetch_add(1, Ordering::Relaxed) + 1, total)
}

/// One point of Fig. 5: the c_d band at (ω_s, R), also in lb-s/ft.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fig5Point {
    /// The band (SI).
    pub band: CdBand,
    /// Lower limit [lb-s/ft].
    pub lower_lb_s_per_ft: Option<f64>,
    /// Upper limit [lb-s/ft].
    pub upper_lb_s_per_ft: Option<f64>,
}

/// Fig. 5 for one spin rate: the band over R and the lowest stabilizable R.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fig5Series {
    /// Spin rate [rad/s].
    pub spin_rate: f64,
    /// Lowest R at which some c_d stabilizes (`None` if outside the searched R range).
    pub lowest_ratio: Option<f64>,
    /// The band at each R.
    pub points: Vec<Fig5Point>,
}

/// Fig. 5: c_d bands over `ratios` for each of `spin_rates` (rigid array, tuned damper).
///
/// # Errors
/// The first failing point.
pub fn fig5(
    cfg: &SatelliteConfig,
    ratios: &[f64],
    spin_rates: &[f64],
    opts: &BoundaryOptions,
    progress: Progress<'_>,
) -> Result<Vec<Fig5Series>, StabilityError> {
    let jobs: Vec<(usize, f64)> = (0..spin_rates.len())
        .flat_map(|s| ratios.iter().map(move |&r| (s, r)))
        .collect();
    let tick = counter(jobs.len() + spin_rates.len(), progress);
    let lb = nutate_units::n_s_per_m_to_lbf_s_per_ft;
    let points: Vec<Fig5Point> = jobs
        .par_iter()
        .map(|&(s, r)| {
            let c = with_parameter(
                &with_parameter(cfg, Parameter::SpinRate, spin_rates[s]),
                Parameter::InertiaRatio,
                r,
            );
            let band = cd_band(&c, opts)?;
            tick();
            Ok(Fig5Point {
                lower_lb_s_per_ft: band.lower.map(lb),
                upper_lb_s_per_ft: band.upper.map(lb),
                band,
            })
        })
        .collect::<Result<_, StabilityError>>()?;
    let (rmin, rmax) = ratios
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &r| {
            (a.min(r), b.max(r))
        });
    spin_rates
        .par_iter()
        .enumerate()
        .map(|(s, &w)| {
            let c = with_parameter(cfg, Parameter::SpinRate, w);
            let lowest =
                lowest_stabilizable_ratio(&c, opts, opts.ratio_range.0.min(rmin), rmax).ok();
            tick();
            Ok(Fig5Series {
                spin_rate: w,
                lowest_ratio: lowest,
                points: points[s * ratios.len()..(s + 1) * ratios.len()].to_vec(),
            })
        })
        .collect()
}

/// One point of Fig. 7.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fig7Point {
    /// Spin rate [rad/s].
    pub spin_rate: f64,
    /// Inertia ratio R.
    pub inertia_ratio: f64,
    /// Re N [1/s].
    pub growth_rate: f64,
    /// −Re N [1/s] (the plotted performance).
    pub decay_rate: f64,
    /// −1/Re N \[s\].
    pub decay_time: f64,
    /// Im N [rad/s].
    pub frequency: f64,
}

/// Fig. 7: −Re N of the nutation mode over `ratios` for each spin rate at the configuration's
/// c_d (0.015 lb-s/ft by default); each spin rate is one tracked path in R.
///
/// # Errors
/// The first failing point.
pub fn fig7(
    cfg: &SatelliteConfig,
    ratios: &[f64],
    spin_rates: &[f64],
    progress: Progress<'_>,
) -> Result<Vec<Vec<Fig7Point>>, StabilityError> {
    let tick = counter(ratios.len() * spin_rates.len(), progress);
    spin_rates
        .par_iter()
        .map(|&w| {
            let c = with_parameter(cfg, Parameter::SpinRate, w);
            let mut path = NutationPath::new(&c, Parameter::InertiaRatio)?;
            ratios
                .iter()
                .map(|&r| {
                    let n = path.nutation(r)?;
                    tick();
                    Ok(Fig7Point {
                        spin_rate: w,
                        inertia_ratio: r,
                        growth_rate: n.re,
                        decay_rate: -n.re,
                        decay_time: -1.0 / n.re,
                        frequency: n.im,
                    })
                })
                .collect()
        })
        .collect()
}

/// One point of Fig. 10 (rigid): the rotor-only-damping R boundary at one spin rate beside the
/// closed-form candidates evaluated with the inertias *at* that boundary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fig10Point {
    /// Spin rate [rad/s].
    pub spin_rate: f64,
    /// Boundary with Re N > 0 as the instability test.
    pub boundary: Option<f64>,
    /// Boundary with the paper's Re N > 1e-6 s⁻¹.
    pub boundary_eps: Option<f64>,
    /// Harmonic-mean rule 2√(I1I2)/(I1+I2) at the boundary (first-order perturbation), with
    /// the main-body inertias (fuel body as a point mass, as in the perturbation argument).
    pub harmonic_rule: Option<f64>,
    /// The main-body ratio h_r/(ω_s √(I1 I2)) at the boundary, the quantity the harmonic rule
    /// bounds (equal to `harmonic_rule` in the weak-coupling limit).
    pub main_body_ratio: Option<f64>,
    /// Energy-sink rule (I1+I2)/(2√(I1I2)) at the boundary (Eq. 1).
    pub energy_sink_rule: Option<f64>,
    /// Geometric-mean rule (Eq. 2): 1.
    pub geometric_rule: f64,
}

/// The closed-form rules at inertia ratio `r`: (harmonic rule 2√(I1I2)/(I1+I2), energy-sink
/// rule (I1+I2)/(2√(I1I2)), main-body ratio h_r/(ω_s√(I1I2))), all with the main-body
/// transverse inertias (the fuel body's own inertia I_ft removed, its mass kept).
///
/// # Errors
/// Configuration errors.
pub fn rules_at(cfg: &SatelliteConfig, r: f64) -> Result<(f64, f64, f64), StabilityError> {
    let s = Satellite::new(&with_parameter(cfg, Parameter::InertiaRatio, r))?;
    let it = s.fuel.as_ref().map_or(0.0, |f| f.transverse_inertia);
    let j = s.inertia;
    let tt = nalgebra::Matrix2::new(j[(0, 0)] - it, j[(0, 1)], j[(1, 0)], j[(1, 1)] - it);
    let e = tt.symmetric_eigen().eigenvalues;
    let (i1, i2) = (e[0], e[1]);
    let g = (i1 * i2).sqrt();
    Ok((
        2.0 * g / (i1 + i2),
        (i1 + i2) / (2.0 * g),
        s.rotor_momentum() / (s.spin_rate * g),
    ))
}

/// Fig. 10 rigid: the R boundary with damping only in the rotor (the configuration as given —
/// use [`SatelliteConfig::fig10_rigid`]) over spin rates.
///
/// # Errors
/// The first failing point.
pub fn fig10_rigid(
    cfg: &SatelliteConfig,
    spin_rates: &[f64],
    opts: &BoundaryOptions,
    progress: Progress<'_>,
) -> Result<Vec<Fig10Point>, StabilityError> {
    let tick = counter(spin_rates.len(), progress);
    spin_rates
        .par_iter()
        .map(|&w| {
            let c = with_parameter(cfg, Parameter::SpinRate, w);
            let boundary = ratio_boundary(&c, opts)?;
            let eps_opts = BoundaryOptions {
                threshold: 1e-6,
                ..*opts
            };
            let boundary_eps = ratio_boundary(&c, &eps_opts)?;
            let rules = boundary.map(|r| rules_at(&c, r)).transpose()?;
            tick();
            Ok(Fig10Point {
                spin_rate: w,
                boundary,
                boundary_eps,
                harmonic_rule: rules.map(|r| r.0),
                main_body_ratio: rules.map(|r| r.2),
                energy_sink_rule: rules.map(|r| r.1),
                geometric_rule: 1.0,
            })
        })
        .collect()
}

/// One point of a grid sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepPoint {
    /// Inertia ratio R.
    pub inertia_ratio: f64,
    /// Spin rate [rad/s].
    pub spin_rate: f64,
    /// Damper coefficient [N·s/m].
    pub damping_coefficient: f64,
    /// Re N [1/s].
    pub nutation_re: f64,
    /// Im N [rad/s].
    pub nutation_im: f64,
    /// Largest Re λ over all modes [1/s].
    pub max_growth_rate: f64,
    /// ε verdict.
    pub stable: bool,
}

/// Full eigen-analysis on the grid R × ω_s × c_d (every combination), in parallel.
///
/// # Errors
/// The first failing point.
pub fn grid(
    cfg: &SatelliteConfig,
    ratios: &[f64],
    spin_rates: &[f64],
    cds: &[f64],
    progress: Progress<'_>,
) -> Result<Vec<SweepPoint>, StabilityError> {
    let mut jobs = Vec::new();
    for &r in ratios {
        for &w in spin_rates {
            for &c in cds {
                jobs.push((r, w, c));
            }
        }
    }
    let tick = counter(jobs.len(), progress);
    jobs.par_iter()
        .map(|&(r, w, c)| {
            let mut k = with_parameter(cfg, Parameter::InertiaRatio, r);
            k.spin_rate = w;
            k.damper.damping_coefficient = c;
            let rep = analyze(&k)?;
            tick();
            let n = rep.nutation();
            Ok(SweepPoint {
                inertia_ratio: r,
                spin_rate: w,
                damping_coefficient: c,
                nutation_re: n.re,
                nutation_im: n.im,
                max_growth_rate: rep.verdict.max_growth_rate,
                stable: rep.verdict.is_stable(),
            })
        })
        .collect()
}
