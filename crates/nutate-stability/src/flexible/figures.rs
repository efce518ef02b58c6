//! The data series of the paper's flexible figures, for plotting (`nutate reproduce`).
//!
//! * [`fig6`]: c_d stability boundaries vs R, rigid and flexible (low and high arrays, one mode
//!   per class), criterion Re > ε = 1e-4 (Fig. 6).
//! * [`performance`]: −Re(N) of the main nutation mode vs R at c_d = 0.015 lb-s/ft, rigid
//!   (Fig. 7) or flexible; [`fig8`] (low array, (2,2,1), ζ = 0) and [`fig9`] (ζ = 0.002).
//! * [`fig10`]: the rotor-only-damping inertia-ratio boundary vs ω_s, rigid (R_rigid) and
//!   flexible (R*, high array, (1,1,1), ζ = 0), criterion Re > 1e-6 (Fig. 10).
//!
//! Units: R dimensionless, ω_s rad/s, frequencies Hz, c_d N·s/m, rates 1/s.

use super::boundary::{CdBoundaries, Evaluator, ScanOptions, cd_boundaries, ratio_boundary};
use super::{ArrayModes, ArrayPreset, FlexibleConfig, FlexibleModel, ModeCounts};
use crate::SatelliteConfig;
use crate::analysis::analyze_model;
use crate::eigen::Solver;
use crate::error::StabilityError;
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
    fn evaluator(
        self,
        base: &SatelliteConfig,
        counts: ModeCounts,
        zeta: f64,
    ) -> Result<Evaluator, StabilityError> {
        let preset = match self {
            Self::Rigid => {
                // The rigid curve carries the same (low-array) wing geometry as the flexible ones.
                let m = ArrayModes::new(&FlexibleConfig::new(ArrayPreset::Low, counts, 0.0))?;
                return Ok(Evaluator::flexible(base, m, 0.0).rigid_twin());
            }
            Self::Low => ArrayPreset::Low,
            Self::High => ArrayPreset::High,
        };
        Ok(Evaluator::flexible(
            base,
            ArrayModes::new(&FlexibleConfig::new(preset, counts, zeta))?,
            zeta,
        ))
    }
}

/// One c_d-boundary curve of Fig. 6.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BoundaryCurve {
    /// The array.
    pub array: ArrayKind,
    /// Spin rate (rad/s).
    pub spin_rate: f64,
    /// Points in increasing R.
    pub points: Vec<CdBoundaries>,
}

/// Settings of the Fig. 6 series.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fig6Options {
    /// Spin rates (rad/s) (paper: 7.65 and 9.65).
    pub spin_rates: Vec<f64>,
    /// Inertia ratios.
    pub ratios: Vec<f64>,
    /// Arrays.
    pub arrays: Vec<ArrayKind>,
    /// Modes per class (paper: one of each).
    pub counts: ModeCounts,
    /// Scan settings (ε = 1e-4, the paper's).
    pub scan: ScanOptions,
}

impl Default for Fig6Options {
    fn default() -> Self {
        Self {
            spin_rates: vec![7.65, 9.65],
            ratios: (0..=28).map(|i| 0.3 + 0.025 * f64::from(i)).collect(),
            arrays: vec![ArrayKind::Rigid, ArrayKind::Low, ArrayKind::High],
            counts: ModeCounts::new(1, 1, 1),
            scan: ScanOptions::default(),
        }
    }
}

/// The Fig. 6 series on the default satellite.
///
/// # Errors
/// Model or eigen failures.
pub fn fig6(
    base: &SatelliteConfig,
    opts: &Fig6Options,
) -> Result<Vec<BoundaryCurve>, StabilityError> {
    let mut out = Vec::new();
    for &array in &opts.arrays {
        let ev = array.evaluator(base, opts.counts, 0.0)?;
        for &w in &opts.spin_rates {
            let points = opts
                .ratios
                .par_iter()
                .map(|&r| cd_boundaries(&ev, r, w, &opts.scan))
                .collect::<Result<Vec<_>, _>>()?;
            out.push(BoundaryCurve {
                array,
                spin_rate: w,
                points,
            });
        }
    }
    Ok(out)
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

/// −Re(N) vs R for each spin rate, at the configured c_d (default 0.015 lb-s/ft); `flex`
/// `None` or disabled gives the rigid Fig. 7 with the same wing geometry as the low array.
///
/// # Errors
/// Model or eigen failures.
pub fn performance(
    base: &SatelliteConfig,
    flex: Option<&FlexibleConfig>,
    spin_rates: &[f64],
    ratios: &[f64],
) -> Result<Vec<PerformanceCurve>, StabilityError> {
    let ev = match flex.filter(|f| f.enabled) {
        Some(f) => Evaluator::from_config(base, f)?,
        None => ArrayKind::Rigid.evaluator(base, ModeCounts::default(), 0.0)?,
    };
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
    ev: &Evaluator,
    ratio: f64,
    spin: f64,
) -> Result<PerformancePoint, StabilityError> {
    let (cfg, sat) = ev.satellite(Some(ratio), Some(spin))?;
    let model = ev.model(&cfg, &sat)?;
    let rep = analyze_model(&sat, &model, &cfg, Solver::Auto)?;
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
    let f = FlexibleConfig::new(ArrayPreset::Low, ModeCounts::new(2, 2, 1), 0.0);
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
    let f = FlexibleConfig::new(ArrayPreset::Low, ModeCounts::new(2, 2, 1), 0.002);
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

/// Fig. 10: rotor-only damping ([`SatelliteConfig::fig10_rigid`]: damper locked), R boundary vs
/// ω_s, rigid and with the undamped high-frequency array.
///
/// # Errors
/// Model or eigen failures.
pub fn fig10(
    base: &SatelliteConfig,
    opts: &Fig10Options,
) -> Result<Vec<Fig10Point>, StabilityError> {
    let flex = Evaluator::flexible(
        base,
        ArrayModes::new(&FlexibleConfig::new(ArrayPreset::High, opts.counts, 0.0))?,
        0.0,
    );
    let rigid = flex.rigid_twin();
    opts.spin_rates
        .par_iter()
        .map(|&w| {
            Ok(Fig10Point {
                spin_rate: w,
                rigid: ratio_boundary(&rigid, w, opts.ratio_range, &opts.scan)?,
                flexible: ratio_boundary(&flex, w, opts.ratio_range, &opts.scan)?,
            })
        })
        .collect()
}

/// The flexible model of an evaluator at (R, ω_s), for inspection.
///
/// # Errors
/// Model failures; [`StabilityError::Assembly`] for a rigid evaluator.
pub fn model_at(ev: &Evaluator, ratio: f64, spin: f64) -> Result<FlexibleModel, StabilityError> {
    let (cfg, sat) = ev.satellite(Some(ratio), Some(spin))?;
    let m = ev
        .modes
        .as_ref()
        .ok_or_else(|| StabilityError::Assembly("a rigid evaluator has no modal model".into()))?;
    FlexibleModel::build(&cfg, &sat, m, &ev.damping_ratios)
}
