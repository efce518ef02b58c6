//! The data series of the paper's rigid-array figures: Fig. 5 (c_d stability band vs R for
//! each spin rate), Fig. 7 (−Re N at c_d = 0.015 lb-s/ft vs R) and Fig. 10 rigid (rotor-only
//! damping R boundary vs spin rate), on the tracked nutation family of `nutate-stability`.
//!
//! Every function takes a progress callback `progress(done, total)`, called from worker
//! threads as points finish.

use nutate_spacecraft::{AssemblyKind, Spacecraft};
use nutate_stability::boundary::{
    BoundaryOptions, CdBand, cd_band_of, lowest_stabilizable_ratio_of, ratio_boundary,
};
use nutate_stability::path::NutationPath;
use nutate_stability::sweep::{Progress, counter};
use nutate_stability::{Family, Parameter, StabilityError, with_parameter};
use rayon::prelude::*;
use serde::Serialize;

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
    cfg: &Spacecraft,
    ratios: &[f64],
    spin_rates: &[f64],
    opts: &BoundaryOptions,
    progress: Progress<'_>,
) -> Result<Vec<Fig5Series>, StabilityError> {
    fig5_by(
        cfg,
        ratios,
        spin_rates,
        opts,
        progress,
        AssemblyKind::Lagrange,
    )
}

/// [`fig5`] with the members assembled by `assembly` (the component builder with its
/// recorded linear maps, or the hand-derived oracle where it covers the description; the
/// same bands to the boundary tolerance).
///
/// # Errors
/// The first failing point.
pub fn fig5_by(
    cfg: &Spacecraft,
    ratios: &[f64],
    spin_rates: &[f64],
    opts: &BoundaryOptions,
    progress: Progress<'_>,
    assembly: AssemblyKind,
) -> Result<Vec<Fig5Series>, StabilityError> {
    let jobs: Vec<(usize, f64)> = (0..spin_rates.len())
        .flat_map(|s| ratios.iter().map(move |&r| (s, r)))
        .collect();
    let tick = counter(jobs.len() + spin_rates.len(), progress);
    let lb = nutate_units::n_s_per_m_to_lbf_s_per_ft;
    // One family: the description is validated once, each point only resolves its (R, ω_s).
    let family = Family::new(cfg, assembly)?;
    let points: Vec<Fig5Point> = jobs
        .par_iter()
        .map(|&(s, r)| {
            let member = family
                .with_parameter(Parameter::SpinRate, spin_rates[s])
                .with_parameter(Parameter::InertiaRatio, r);
            let band = cd_band_of(&member, opts)?;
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
            let spin_family = family.with_parameter(Parameter::SpinRate, w);
            let lo = opts.ratio_range.0.min(rmin);
            let lowest = lowest_stabilizable_ratio_of(&spin_family, opts, lo, rmax).ok();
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
    cfg: &Spacecraft,
    ratios: &[f64],
    spin_rates: &[f64],
    progress: Progress<'_>,
) -> Result<Vec<Vec<Fig7Point>>, StabilityError> {
    let tick = counter(ratios.len() * spin_rates.len(), progress);
    spin_rates
        .par_iter()
        .map(|&w| {
            let c = with_parameter(cfg, Parameter::SpinRate, w);
            let mut path = NutationPath::of(&c, Parameter::InertiaRatio)?;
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
pub fn rules_at(cfg: &Spacecraft, r: f64) -> Result<(f64, f64, f64), StabilityError> {
    let s = with_parameter(cfg, Parameter::InertiaRatio, r).resolve()?;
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
/// use `SatelliteConfig::fig10_rigid`) over spin rates.
///
/// # Errors
/// The first failing point.
pub fn fig10_rigid(
    cfg: &Spacecraft,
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
