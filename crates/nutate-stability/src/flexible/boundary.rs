//! Stability boundaries of the rigid or flexible satellite by scanning and root finding on the
//! largest growth rate over *all* modes, with the paper's ε device: stable ⇔ max Re λ ≤ ε.
//!
//! Undamped purely-appendage modes (Re λ = 0 exactly, up to rounding ~1e-15 s⁻¹) and the
//! neutral co-rotating fuel mode never count as unstable for ε > 0. Every evaluation is a full
//! eigenvalue computation (no mode tracking: near an array resonance the nutation mode and an
//! array mode exchange identity, and the boundary is where *any* mode crosses).

use super::{ArrayModes, FlexibleConfig, FlexibleModel};
use crate::config::SatelliteConfig;
use crate::eigen::{faer_eigenvalues, schur_eigenvalues};
use crate::error::StabilityError;
use crate::model::MatrixModel;
use crate::roots::brent;
use crate::satellite::Satellite;
use serde::Serialize;

/// A rigid or flexible satellite family over (R, ω_s, c_d) with everything else fixed.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluator {
    /// The base configuration (rigid wings synced to the array when flexible).
    pub base: SatelliteConfig,
    /// The wing modes; `None` for the rigid array.
    pub modes: Option<ArrayModes>,
    /// Structural damping ratio ζ of each wing mode (fraction of critical), in the order of
    /// `modes.wing`; empty for the rigid array.
    pub damping_ratios: Vec<f64>,
}

impl Evaluator {
    /// A rigid-array family on `base`.
    #[must_use]
    pub fn rigid(base: &SatelliteConfig) -> Self {
        Self {
            base: base.clone(),
            modes: None,
            damping_ratios: Vec::new(),
        }
    }

    /// A flexible family: `base` with its wings synced to the modes' array, every wing mode
    /// damped at ζ = `damping_ratio` (fraction of critical).
    #[must_use]
    pub fn flexible(base: &SatelliteConfig, modes: ArrayModes, damping_ratio: f64) -> Self {
        let damping_ratios = vec![damping_ratio; modes.wing.len()];
        Self {
            base: super::synced_config(base, &modes.array),
            modes: Some(modes),
            damping_ratios,
        }
    }

    /// The flexible family a configuration section names, with its per-mode damping
    /// ([`FlexibleConfig::wing_damping_ratios`]).
    ///
    /// # Errors
    /// An invalid section or `nutate-modes` failures.
    pub fn from_config(
        base: &SatelliteConfig,
        flex: &FlexibleConfig,
    ) -> Result<Self, StabilityError> {
        let modes = ArrayModes::new(flex)?;
        let damping_ratios = flex.wing_damping_ratios(&modes.wing);
        Ok(Self {
            base: super::synced_config(base, &modes.array),
            modes: Some(modes),
            damping_ratios,
        })
    }

    /// The same family with rigid wings of the same geometry (for rigid/flexible comparisons).
    #[must_use]
    pub fn rigid_twin(&self) -> Self {
        Self {
            base: self.base.clone(),
            modes: None,
            damping_ratios: Vec::new(),
        }
    }

    /// The configuration at inertia ratio `ratio` (by the rotor radius) and spin rate `spin`.
    #[must_use]
    pub fn config(&self, ratio: Option<f64>, spin: Option<f64>) -> SatelliteConfig {
        let mut c = self.base.clone();
        if let Some(r) = ratio {
            c.rotor.inertia_ratio = Some(r);
        }
        if let Some(w) = spin {
            c.spin_rate = w;
        }
        c
    }

    /// The resolved satellite at (R, ω_s).
    ///
    /// # Errors
    /// Configuration failures.
    pub fn satellite(
        &self,
        ratio: Option<f64>,
        spin: Option<f64>,
    ) -> Result<(SatelliteConfig, Satellite), StabilityError> {
        let c = self.config(ratio, spin);
        let s = Satellite::new(&c)?;
        Ok((c, s))
    }

    /// The model of a resolved satellite.
    ///
    /// # Errors
    /// Model failures.
    pub fn model(
        &self,
        cfg: &SatelliteConfig,
        sat: &Satellite,
    ) -> Result<MatrixModel, StabilityError> {
        match &self.modes {
            None => crate::reference::rigid_model(sat),
            Some(m) => Ok(FlexibleModel::build(cfg, sat, m, &self.damping_ratios)?.model),
        }
    }

    /// Largest Re λ over all modes (1/s) of a resolved satellite with damper coefficient
    /// `cd` (N·s/m) (`None`: as resolved).
    ///
    /// # Errors
    /// Model, reduction or eigenvalue failures.
    pub fn growth(
        &self,
        cfg: &SatelliteConfig,
        sat: &Satellite,
        cd: Option<f64>,
    ) -> Result<f64, StabilityError> {
        let mut s = sat.clone();
        if let (Some(c), Some(d)) = (cd, s.damper.as_mut()) {
            d.damping_coefficient = c;
        }
        max_growth(&self.model(cfg, &s)?)
    }
}

/// Largest real part of the eigenvalues of a model's reduced state matrix (1/s).
///
/// # Errors
/// Reduction or eigenvalue failures.
pub fn max_growth(model: &MatrixModel) -> Result<f64, StabilityError> {
    let sys = model.reduce()?;
    let ev = match schur_eigenvalues(&sys.a) {
        Some(v) => v,
        None => faer_eigenvalues(&sys.a)?,
    };
    Ok(ev.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max))
}

/// Scan settings for boundaries.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScanOptions {
    /// The paper's ε (1/s): stable ⇔ max Re λ ≤ ε.
    pub epsilon: f64,
    /// Damper-coefficient range (N·s/m).
    pub cd_range: (f64, f64),
    /// Scan points per decade of c_d.
    pub cd_per_decade: usize,
    /// Relative tolerance of a c_d boundary (absolute in ln c_d).
    pub cd_tol: f64,
    /// Inertia-ratio scan step.
    pub ratio_step: f64,
    /// Absolute tolerance of an inertia-ratio boundary.
    pub ratio_tol: f64,
}

impl Default for ScanOptions {
    fn default() -> Self {
        Self {
            epsilon: 1e-4,
            cd_range: (1e-7, 1e2),
            cd_per_decade: 4,
            cd_tol: 1e-6,
            ratio_step: 0.02,
            ratio_tol: 1e-7,
        }
    }
}

/// The stabilizing c_d set at one (R, ω_s).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CdBoundaries {
    /// Inertia ratio R.
    pub inertia_ratio: f64,
    /// Spin rate ω_s (rad/s).
    pub spin_rate: f64,
    /// Eq. 3 rigid nutation frequency (Hz).
    pub nutation_frequency_hz: f64,
    /// Lower boundary c_d1 (N·s/m) (`None`: stable down to the range's end, or never stable).
    pub lower: Option<f64>,
    /// Upper boundary c_d2 (N·s/m) (`None`: stable up to the range's end, or never stable).
    pub upper: Option<f64>,
    /// Every crossing found, ascending (N·s/m) (more than two: the stable set is not one
    /// interval).
    pub crossings: Vec<f64>,
    /// Whether any scanned c_d is stable.
    pub stable_somewhere: bool,
}

/// The c_d boundaries of `ev` at (R, ω_s).
///
/// # Errors
/// Model or eigen failures.
pub fn cd_boundaries(
    ev: &Evaluator,
    ratio: f64,
    spin: f64,
    opts: &ScanOptions,
) -> Result<CdBoundaries, StabilityError> {
    let (cfg, sat) = ev.satellite(Some(ratio), Some(spin))?;
    let g = |x: f64| {
        ev.growth(&cfg, &sat, Some(x.exp()))
            .map(|r| r - opts.epsilon)
    };
    let (lo, hi) = (opts.cd_range.0.ln(), opts.cd_range.1.ln());
    let n = ((hi - lo) / std::f64::consts::LN_10 * opts.cd_per_decade as f64)
        .ceil()
        .max(2.0) as usize;
    let xs: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .collect();
    let gs = xs.iter().map(|&x| g(x)).collect::<Result<Vec<_>, _>>()?;
    let mut crossings = Vec::new();
    for i in 0..n {
        if (gs[i] > 0.0) != (gs[i + 1] > 0.0) {
            crossings.push(brent(g, xs[i], xs[i + 1], opts.cd_tol, 200, "c_d boundary")?.exp());
        }
    }
    let stable_somewhere = gs.iter().any(|v| *v <= 0.0);
    let lower = if gs[0] > 0.0 {
        crossings.first().copied()
    } else {
        None
    };
    let upper = if gs[n] > 0.0 {
        crossings.last().copied()
    } else {
        None
    };
    Ok(CdBoundaries {
        inertia_ratio: sat.inertia_ratio,
        spin_rate: spin,
        nutation_frequency_hz: sat.nutation_frequency / std::f64::consts::TAU,
        lower: if stable_somewhere { lower } else { None },
        upper: if stable_somewhere { upper } else { None },
        crossings,
        stable_somewhere,
    })
}

/// The inertia-ratio boundary at spin rate `spin` (configured c_d): scanning down from the top
/// of `range`, the first R whose satellite is unstable, refined by Brent — the R* above which
/// every scanned R is stable. `None` if the whole range is stable.
///
/// # Errors
/// [`StabilityError::NoBracket`] if the top of the range is unstable; model or eigen failures.
pub fn ratio_boundary(
    ev: &Evaluator,
    spin: f64,
    range: (f64, f64),
    opts: &ScanOptions,
) -> Result<Option<f64>, StabilityError> {
    let g = |r: f64| {
        let (c, s) = ev.satellite(Some(r), Some(spin))?;
        ev.growth(&c, &s, None).map(|x| x - opts.epsilon)
    };
    let (lo, hi) = range;
    let g_hi = g(hi)?;
    if g_hi > 0.0 {
        return Err(StabilityError::NoBracket {
            what: "stability (max Re λ − ε, 1/s) at the top of the inertia-ratio range".into(),
            lo,
            hi,
            f_lo: None,
            f_hi: Some(g_hi),
        });
    }
    let mut x = hi;
    while x > lo {
        let next = (x - opts.ratio_step).max(lo);
        if g(next)? > 0.0 {
            return brent(g, next, x, opts.ratio_tol, 200, "inertia-ratio boundary").map(Some);
        }
        x = next;
    }
    Ok(None)
}
