//! The data series of the paper's flexible figures, for plotting (`nutate reproduce`). The
//! paper's two arrays are named configurations of the one wing type: the low-frequency array
//! `ArrayConfig::default()` and the high-frequency array `ArrayConfig::high_frequency()`.
//!
//! * [`fig6`]: c_d stability boundaries vs R, rigid and flexible (low and high arrays, one mode
//!   per class), criterion Re > ε = 1e-4 (Fig. 6), each curve adaptively refined in R to a
//!   plot tolerance of 0.01 decade of c_d (`nutate_stability::refine`).
//! * [`performance`]: −Re(N) of the main nutation mode vs R at c_d = 0.015 lb-s/ft, rigid
//!   (Fig. 7) or flexible; [`fig8`] (low array, (2,2,1), ζ = 0) and [`fig9`] (ζ = 0.002).
//! * [`fig10`]: the rotor-only-damping inertia-ratio boundary vs ω_s, rigid (R_rigid) and
//!   flexible (R*, high array, (1,1,1), ζ = 0), criterion Re > 1e-6 (Fig. 10).
//!
//! Units: R dimensionless, ω_s rad/s, frequencies Hz, c_d N·s/m, rates 1/s.

use nutate_modes::ArrayConfig;
use nutate_spacecraft::{
    AssemblyKind, FlexibleConfig, ModeCounts, Satellite, SatelliteConfig, Spacecraft, Transverse,
    groups,
};
use nutate_stability::boundary::{CdBoundaries, ScanOptions, cd_boundaries, scan_ratio_boundary};
use nutate_stability::refine::{RefineOptions, RefineReport, refine_curve};
use nutate_stability::{EigenReport, Family, StabilityError};
use rayon::prelude::*;
use serde::Serialize;
use std::f64::consts::TAU;

/// Which array a curve belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ArrayKind {
    /// Rigid array.
    Rigid,
    /// Low-frequency flexible array.
    Low,
    /// High-frequency flexible array.
    High,
}

impl ArrayKind {
    /// The family of this array on `base`: the low array's wing, rigid, for the rigid curve;
    /// the preset's wing with `counts` modes damped at ζ = `zeta` otherwise.
    ///
    /// # Errors
    /// Description or `nutate-modes` failures.
    pub fn family(
        self,
        base: &SatelliteConfig,
        counts: ModeCounts,
        zeta: f64,
    ) -> Result<Family, StabilityError> {
        let (array, flexible) = match self {
            Self::Rigid => (ArrayConfig::default(), None),
            Self::Low => (
                ArrayConfig::default(),
                Some(FlexibleConfig::new(counts, zeta)),
            ),
            Self::High => (
                ArrayConfig::high_frequency(),
                Some(FlexibleConfig::new(counts, zeta)),
            ),
        };
        let mut satellite = base.clone();
        satellite.flexible = flexible.unwrap_or_default();
        Family::new(&Spacecraft::new(satellite, array), AssemblyKind::Lagrange)
    }
}

/// One c_d-boundary curve of Fig. 6.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BoundaryCurve {
    /// The array.
    pub array: ArrayKind,
    /// Spin rate (rad/s).
    pub spin_rate: f64,
    /// R points the curve needed (each one full c_d boundary search).
    pub point_count: usize,
    /// What the adaptive refinement did (`None`: the uniform grid as given).
    pub refinement: Option<RefineReport>,
    /// Points in increasing R.
    pub points: Vec<CdBoundaries>,
}

/// Settings of the Fig. 6 series.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fig6Options {
    /// Spin rates (rad/s) (paper: 7.65 and 9.65).
    pub spin_rates: Vec<f64>,
    /// Inertia ratios: the grid itself, or the start grid of the refinement.
    pub ratios: Vec<f64>,
    /// Adaptive R refinement (`nutate_stability::refine`); `None`: the uniform `ratios` only.
    pub refine: Option<RefineOptions>,
    /// Arrays.
    pub arrays: Vec<ArrayKind>,
    /// Modes per class (paper: one of each).
    pub counts: ModeCounts,
    /// Scan settings (ε = 1e-4, the paper's).
    pub scan: ScanOptions,
}

/// The uniform R grid of Fig. 6: 0.3 to 1.0 by 0.025 (29 points).
#[must_use]
pub fn fig6_uniform_ratios() -> Vec<f64> {
    (0..=28).map(|i| 0.3 + 0.025 * f64::from(i)).collect()
}

/// The start grid of the refined Fig. 6: 0.3 to 1.0 by 0.05 (15 points); two bisection levels
/// are always tested, so every point of [`fig6_uniform_ratios`] is computed too.
#[must_use]
pub fn fig6_start_ratios() -> Vec<f64> {
    (0..=14).map(|i| 0.3 + 0.05 * f64::from(i)).collect()
}

impl Default for Fig6Options {
    /// The paper's spin rates, rigid/low/high arrays, (1,1,1), ε = 1e-4, and the 15-point
    /// [`fig6_start_ratios`] refined to 0.01 decade ([`RefineOptions::default`]).
    fn default() -> Self {
        Self {
            spin_rates: vec![7.65, 9.65],
            ratios: fig6_start_ratios(),
            refine: Some(RefineOptions::default()),
            arrays: vec![ArrayKind::Rigid, ArrayKind::Low, ArrayKind::High],
            counts: ModeCounts::new(1, 1, 1),
            scan: ScanOptions::default(),
        }
    }
}

/// The Fig. 6 series on the default satellite: one curve per array and spin rate, in that
/// order; curves are computed in parallel, and so are the R points of each.
///
/// # Errors
/// Model or eigen failures; invalid refinement settings.
pub fn fig6(
    base: &SatelliteConfig,
    opts: &Fig6Options,
) -> Result<Vec<BoundaryCurve>, StabilityError> {
    let evaluators = opts
        .arrays
        .iter()
        .map(|&a| Ok((a, a.family(base, opts.counts, 0.0)?)))
        .collect::<Result<Vec<_>, StabilityError>>()?;
    let jobs: Vec<(ArrayKind, &Family, f64)> = evaluators
        .iter()
        .flat_map(|(a, ev)| opts.spin_rates.iter().map(move |&w| (*a, ev, w)))
        .collect();
    jobs.par_iter()
        .map(|&(array, ev, w)| boundary_curve(ev, array, w, opts))
        .collect()
}

/// One curve of [`fig6`]: `opts.ratios`, refined if `opts.refine` is set.
///
/// # Errors
/// Model or eigen failures; invalid refinement settings.
pub fn boundary_curve(
    ev: &Family,
    array: ArrayKind,
    spin: f64,
    opts: &Fig6Options,
) -> Result<BoundaryCurve, StabilityError> {
    let eval = |r: f64| cd_boundaries(ev, r, spin, &opts.scan);
    let (points, refinement) = match &opts.refine {
        Some(ro) => {
            let (p, rep) = refine_curve(&opts.ratios, ro, eval)?;
            (p, Some(rep))
        }
        None => (
            opts.ratios
                .par_iter()
                .map(|&r| eval(r))
                .collect::<Result<Vec<_>, _>>()?,
            None,
        ),
    };
    Ok(BoundaryCurve {
        array,
        spin_rate: spin,
        point_count: points.len(),
        refinement,
        points,
    })
}

/// One point of a performance curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PerformancePoint {
    /// Inertia ratio R.
    pub inertia_ratio: f64,
    /// Eq. 3 rigid nutation frequency (Hz).
    pub eq3_frequency_hz: f64,
    /// Frequency of the identified nutation mode (Hz).
    pub nutation_frequency_hz: f64,
    /// −Re(N) of the nutation mode (1/s) (positive: decaying).
    pub minus_re_n: f64,
    /// Largest Re λ over all modes (1/s).
    pub max_growth_rate: f64,
    /// No mode with Re λ > ε.
    pub stable: bool,
}

/// A performance curve (−Re(N) vs R at one spin rate).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PerformanceCurve {
    /// Spin rate (rad/s).
    pub spin_rate: f64,
    /// Points in increasing R.
    pub points: Vec<PerformancePoint>,
}

/// −Re(N) vs R for each spin rate, at the configured c_d (default 0.015 lb-s/ft), for the
/// low-frequency array with the flexibility `flex` (`None` or disabled: the rigid Fig. 7 with
/// the same wing).
///
/// # Errors
/// Model or eigen failures.
pub fn performance(
    base: &SatelliteConfig,
    flex: Option<&FlexibleConfig>,
    spin_rates: &[f64],
    ratios: &[f64],
) -> Result<Vec<PerformanceCurve>, StabilityError> {
    let mut satellite = base.clone();
    satellite.flexible = flex.filter(|f| f.enabled).cloned().unwrap_or_default();
    let ev = Family::new(
        &Spacecraft::new(satellite, ArrayConfig::default()),
        AssemblyKind::Lagrange,
    )?;
    spin_rates
        .iter()
        .map(|&w| {
            let points = ratios
                .par_iter()
                .map(|&r| performance_point(&ev, r, w))
                .collect::<Result<Vec<_>, _>>()?;
            Ok(PerformanceCurve {
                spin_rate: w,
                points,
            })
        })
        .collect()
}

/// One performance point of an evaluator at (R, ω_s).
///
/// # Errors
/// Model or eigen failures.
pub fn performance_point(
    ev: &Family,
    ratio: f64,
    spin: f64,
) -> Result<PerformancePoint, StabilityError> {
    let (sat, rep) = eigen_report(ev, ratio, spin, None)?;
    let n = rep.nutation();
    Ok(PerformancePoint {
        inertia_ratio: sat.inertia_ratio,
        eq3_frequency_hz: sat.nutation_frequency / TAU,
        nutation_frequency_hz: n.frequency / TAU,
        minus_re_n: -n.re,
        max_growth_rate: rep.verdict.max_growth_rate,
        stable: rep.verdict.is_stable(),
    })
}

/// The resolved satellite and its eigen-analysis at (R, ω_s), damper coefficient `cd` (N·s/m;
/// `None`: as configured).
fn eigen_report(
    ev: &Family,
    ratio: f64,
    spin: f64,
    cd: Option<f64>,
) -> Result<(Satellite, EigenReport), StabilityError> {
    let mut sat = ev.satellite(Some(ratio), Some(spin))?;
    if let Some(c) = cd {
        sat = sat.with_damper_coefficient(c)?;
    }
    let rep = ev.analyze(&sat)?;
    Ok((sat, rep))
}

/// One limit of the stabilizing c_d band.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Limit {
    /// The lower limit c_d1.
    Lower,
    /// The upper limit c_d2.
    Upper,
}

impl Limit {
    fn of(self, p: &CdBoundaries) -> Option<f64> {
        match self {
            Self::Lower => p.lower,
            Self::Upper => p.upper,
        }
    }
}

/// A mode of the satellite at a boundary point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeAt {
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// Re λ (1/s).
    pub growth_rate: f64,
    /// Share of the nutation (α, β) coordinates in the mode's kinetic energy.
    pub nutation_share: f64,
}

/// The sharpest corner of one limit of a boundary curve (the paper's "inflection point" of the
/// low-array curves) and the satellite's modes there.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BoundaryCorner {
    /// The limit.
    pub limit: Limit,
    /// Inertia ratio R of the curve point at the corner.
    pub inertia_ratio: f64,
    /// Spin rate (rad/s).
    pub spin_rate: f64,
    /// The limit there (N·s/m).
    pub damping_coefficient: f64,
    /// Change of slope of log10 c_d across the point (decades per unit R).
    pub slope_change: f64,
    /// Eq. 3 rigid nutation frequency (Hz).
    pub eq3_frequency_hz: f64,
    /// The main nutation mode (largest nutation share) there.
    pub nutation_mode: ModeAt,
    /// The modes that set the boundary: Re λ above ε/2 (at a corner two modes reach ε).
    pub critical_modes: Vec<ModeAt>,
}

/// The point of `curve` in `window` (R range) where `limit`'s plotted slope (log10 c_d per
/// unit R) changes most, with the modes of `ev` there at c_d = the limit; `None` if no interior
/// point has the limit on both sides. On a refined curve a corner is located to the
/// refinement's minimum spacing.
///
/// # Errors
/// Model or eigen failures.
pub fn sharpest_corner(
    ev: &Family,
    curve: &BoundaryCurve,
    limit: Limit,
    window: (f64, f64),
    epsilon: f64,
) -> Result<Option<BoundaryCorner>, StabilityError> {
    let p: Vec<&CdBoundaries> = curve
        .points
        .iter()
        .filter(|q| q.inertia_ratio >= window.0 && q.inertia_ratio <= window.1)
        .collect();
    let slope = |a: &CdBoundaries, b: &CdBoundaries| {
        Some((limit.of(b)?.log10() - limit.of(a)?.log10()) / (b.inertia_ratio - a.inertia_ratio))
    };
    let best = (1..p.len().saturating_sub(1))
        .filter_map(|i| Some((i, (slope(p[i], p[i + 1])? - slope(p[i - 1], p[i])?).abs())))
        .max_by(|a, b| a.1.total_cmp(&b.1));
    let Some((i, slope_change)) = best else {
        return Ok(None);
    };
    let q = p[i];
    // Present: the slopes on either side of q used it.
    let Some(cd) = limit.of(q) else {
        return Ok(None);
    };
    let (sat, rep) = eigen_report(ev, q.inertia_ratio, curve.spin_rate, Some(cd))?;
    let at = |m: &nutate_stability::Mode| ModeAt {
        frequency_hz: m.frequency / TAU,
        growth_rate: m.re,
        nutation_share: m
            .participation
            .get(groups::NUTATION)
            .copied()
            .unwrap_or(0.0),
    };
    Ok(Some(BoundaryCorner {
        limit,
        inertia_ratio: q.inertia_ratio,
        spin_rate: curve.spin_rate,
        damping_coefficient: cd,
        slope_change,
        eq3_frequency_hz: sat.nutation_frequency / TAU,
        nutation_mode: at(rep.nutation()),
        critical_modes: rep
            .modes
            .iter()
            .filter(|m| m.im > 0.0 && m.re > 0.5 * epsilon)
            .map(at)
            .collect(),
    }))
}

/// The paper's spin rates for Figs. 7–9 (rad/s).
pub const PERFORMANCE_SPIN_RATES: [f64; 3] = [5.65, 7.65, 9.65];

/// The default R grid of Figs. 7–9 (0.25 to 1.05 by 0.01).
#[must_use]
pub fn performance_ratios() -> Vec<f64> {
    (0..=80).map(|i| 0.25 + 0.01 * f64::from(i)).collect()
}

/// Fig. 8: low-frequency array, (2,2,1), 0 % array damping.
///
/// # Errors
/// Model or eigen failures.
pub fn fig8(
    base: &SatelliteConfig,
    ratios: &[f64],
) -> Result<Vec<PerformanceCurve>, StabilityError> {
    let f = FlexibleConfig::new(ModeCounts::new(2, 2, 1), 0.0);
    performance(base, Some(&f), &PERFORMANCE_SPIN_RATES, ratios)
}

/// Fig. 9: as Fig. 8 with 0.2 % critical damping in every array mode.
///
/// # Errors
/// Model or eigen failures.
pub fn fig9(
    base: &SatelliteConfig,
    ratios: &[f64],
) -> Result<Vec<PerformanceCurve>, StabilityError> {
    let f = FlexibleConfig::new(ModeCounts::new(2, 2, 1), 0.002);
    performance(base, Some(&f), &PERFORMANCE_SPIN_RATES, ratios)
}

/// One spin rate of Fig. 10.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fig10Point {
    /// Spin rate (rad/s).
    pub spin_rate: f64,
    /// Rigid boundary R_rigid (`None`: stable over the whole range).
    pub rigid: Option<f64>,
    /// Flexible boundary R* (`None`: stable over the whole range).
    pub flexible: Option<f64>,
}

/// Settings of Fig. 10.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fig10Options {
    /// Spin rates (rad/s).
    pub spin_rates: Vec<f64>,
    /// Inertia-ratio search range.
    pub ratio_range: (f64, f64),
    /// Scan settings (ε = 1e-6, the paper's).
    pub scan: ScanOptions,
    /// Modes per class (paper: (1,1,1)).
    pub counts: ModeCounts,
}

impl Default for Fig10Options {
    fn default() -> Self {
        Self {
            spin_rates: (0..=10).map(|i| 3.65 + f64::from(i)).collect(),
            ratio_range: (0.6, 1.6),
            scan: ScanOptions {
                epsilon: 1e-6,
                ratio_step: 0.01,
                ..ScanOptions::default()
            },
            counts: ModeCounts::new(1, 1, 1),
        }
    }
}

/// Fig. 10: rotor-only damping (`SatelliteConfig::fig10_rigid`: damper locked), R boundary vs
/// ω_s, rigid and with the undamped high-frequency array.
///
/// # Errors
/// Model or eigen failures.
pub fn fig10(
    base: &SatelliteConfig,
    opts: &Fig10Options,
) -> Result<Vec<Fig10Point>, StabilityError> {
    let flex = ArrayKind::High.family(base, opts.counts, 0.0)?;
    let rigid = flex.rigid_twin();
    opts.spin_rates
        .par_iter()
        .map(|&w| {
            Ok(Fig10Point {
                spin_rate: w,
                rigid: scan_ratio_boundary(&rigid, w, opts.ratio_range, &opts.scan)?,
                flexible: scan_ratio_boundary(&flex, w, opts.ratio_range, &opts.scan)?,
            })
        })
        .collect()
}

/// The transverse model of a family member at (R, ω_s), for inspection.
///
/// # Errors
/// Resolution or assembly failures.
pub fn model_at(ev: &Family, ratio: f64, spin: f64) -> Result<Transverse, StabilityError> {
    let sat = ev.satellite(Some(ratio), Some(spin))?;
    ev.model(&sat)
}
