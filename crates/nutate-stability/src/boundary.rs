//! Stability boundaries by root finding on the tracked nutation growth rate: the c_d band
//! [c_d1(R), c_d2(R)] at fixed R and ω_s (Fig. 5), the inertia-ratio boundary at fixed c_d,
//! and the lowest R at which any c_d stabilizes.

use crate::config::SatelliteConfig;
use crate::error::StabilityError;
use crate::path::{NutationPath, Parameter};
use crate::roots::{brent, golden_min};
use crate::satellite::Satellite;
use serde::{Deserialize, Serialize};

/// Search settings for boundaries.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BoundaryOptions {
    /// Smallest damper coefficient searched [N·s/m]; below it the band is "open below".
    pub cd_min: f64,
    /// Largest damper coefficient searched [N·s/m]; above it the band is "unbounded above".
    pub cd_max: f64,
    /// Relative tolerance of a c_d boundary (absolute in ln c_d).
    pub cd_rel_tol: f64,
    /// Inertia-ratio search interval.
    pub ratio_range: (f64, f64),
    /// Absolute tolerance of an inertia-ratio boundary.
    pub ratio_tol: f64,
    /// The paper's ε [1/s]: the boundary is where the largest nutation-family Re λ equals it
    /// (0 for Fig. 5; Fig. 10 also uses 1e-6).
    pub threshold: f64,
}

impl Default for BoundaryOptions {
    fn default() -> Self {
        let lbs = nutate_units::lbf_s_per_ft_to_n_s_per_m;
        Self {
            cd_min: lbs(1e-9),
            cd_max: lbs(1e4),
            cd_rel_tol: 1e-8,
            ratio_range: (0.05, 1.6),
            ratio_tol: 1e-10,
            threshold: 0.0,
        }
    }
}

/// The band of stabilizing damper coefficients at one (R, ω_s).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CdBand {
    /// Inertia ratio R.
    pub inertia_ratio: f64,
    /// Spin rate ω_s [rad/s].
    pub spin_rate: f64,
    /// Whether some c_d in the search range stabilizes the nutation family.
    pub stable_somewhere: bool,
    /// Lower limit c_d1 [N·s/m]; `None` if stable down to `cd_min` (or never stable).
    pub lower: Option<f64>,
    /// Upper limit c_d2 [N·s/m]; `None` if stable up to `cd_max` (or never stable).
    pub upper: Option<f64>,
    /// The most stabilizing c_d found [N·s/m] and its growth rate [1/s].
    pub best: (f64, f64),
    /// Parameter evaluations used.
    pub evaluations: usize,
}

/// Cloutier-optimal damper coefficient estimate c_opt = 2 m_d ω_d √(2ε), ε = m_d L1²/√(I1I2)
/// (physics notes §4.5) [N·s/m], the starting point of the band search.
#[must_use]
pub fn optimal_cd_estimate(sat: &Satellite) -> Option<f64> {
    let d = sat.damper.as_ref()?;
    let i = (sat.transverse_inertias.0 * sat.transverse_inertias.1).sqrt();
    let eps = d.mass * d.particle_lever * d.particle_lever / i;
    Some(2.0 * d.mass * d.natural_frequency * (2.0 * eps).sqrt())
}

/// Walks from a stable `x0` (ln c_d) by `step` until the growth is ≥ 0 or `limit` is passed,
/// then refines the crossing by Brent.
fn crossing(
    path: &mut NutationPath,
    eps: f64,
    x0: f64,
    step: f64,
    limit: f64,
    tol: f64,
) -> Result<Option<f64>, StabilityError> {
    let mut x = x0;
    loop {
        let next = x + step;
        if (step > 0.0 && next > limit) || (step < 0.0 && next < limit) {
            let g = path.growth(limit.exp())? - eps;
            if g < 0.0 {
                return Ok(None);
            }
            return brent(
                |y| Ok(path.growth(y.exp())? - eps),
                x,
                limit,
                tol,
                200,
                "c_d boundary",
            )
            .map(Some);
        }
        if path.growth(next.exp())? - eps >= 0.0 {
            return brent(
                |y| Ok(path.growth(y.exp())? - eps),
                x,
                next,
                tol,
                200,
                "c_d boundary",
            )
            .map(Some);
        }
        x = next;
    }
}

/// A search over c_d at the configuration's R and ω_s: the path, its satellite, the ln c_d
/// range and the starting ln c_d (the optimal-c_d estimate, clamped, else mid-range).
struct CdSearch {
    path: NutationPath,
    sat: Satellite,
    lo: f64,
    hi: f64,
    x0: f64,
}

impl CdSearch {
    fn new(cfg: &SatelliteConfig, opts: &BoundaryOptions) -> Result<Self, StabilityError> {
        let path = NutationPath::new(cfg, Parameter::DamperCoefficient)?;
        // Resolved once by the path (the rotor-radius solve for a target R is the costly part).
        let sat = match path.fixed_satellite() {
            Some(s) => s.clone(),
            None => Satellite::new(cfg)?,
        };
        let (lo, hi) = (opts.cd_min.ln(), opts.cd_max.ln());
        let x0 = optimal_cd_estimate(&sat).map_or(0.5 * (lo + hi), |c| c.ln().clamp(lo, hi));
        Ok(Self {
            path,
            sat,
            lo,
            hi,
            x0,
        })
    }
}

/// The c_d band at the configuration's R and ω_s (every other parameter as configured).
///
/// # Errors
/// Configuration or eigen failures.
pub fn cd_band(cfg: &SatelliteConfig, opts: &BoundaryOptions) -> Result<CdBand, StabilityError> {
    let CdSearch {
        mut path,
        sat,
        lo,
        hi,
        x0,
    } = CdSearch::new(cfg, opts)?;
    let mut best = (x0, path.growth(x0.exp())?);
    if best.1 >= opts.threshold {
        best = golden_min(
            |y| path.growth(y.exp()),
            (x0 - 8.0).max(lo),
            (x0 + 8.0).min(hi),
            1e-3,
            "most stabilizing ln c_d",
        )?;
    }
    let make = |stable, lower, upper, best: (f64, f64), n| CdBand {
        inertia_ratio: sat.inertia_ratio,
        spin_rate: sat.spin_rate,
        stable_somewhere: stable,
        lower,
        upper,
        best: (best.0.exp(), best.1),
        evaluations: n,
    };
    if best.1 >= opts.threshold {
        return Ok(make(false, None, None, best, path.evaluations));
    }
    let step = std::f64::consts::LN_10 / 2.0;
    let upper = crossing(&mut path, opts.threshold, best.0, step, hi, opts.cd_rel_tol)?;
    let lower = crossing(
        &mut path,
        opts.threshold,
        best.0,
        -step,
        lo,
        opts.cd_rel_tol,
    )?;
    Ok(make(
        true,
        lower.map(f64::exp),
        upper.map(f64::exp),
        best,
        path.evaluations,
    ))
}

/// The inertia-ratio boundary at the configuration's c_d and ω_s: the largest R in the search
/// range below which the nutation family is unstable (`None` if stable over the whole range).
///
/// # Errors
/// [`StabilityError::NoBracket`] if the top of the range is itself unstable; model or eigen
/// failures.
pub fn ratio_boundary(
    cfg: &SatelliteConfig,
    opts: &BoundaryOptions,
) -> Result<Option<f64>, StabilityError> {
    let mut path = NutationPath::new(cfg, Parameter::InertiaRatio)?;
    let (lo, hi) = opts.ratio_range;
    let eps = opts.threshold;
    let g_hi = path.growth(hi)? - eps;
    if g_hi >= 0.0 {
        return Err(StabilityError::NoBracket {
            what: "stability (Re N − threshold, 1/s) at the top of the inertia-ratio range".into(),
            lo,
            hi,
            f_lo: None,
            f_hi: Some(g_hi),
        });
    }
    let step = 0.02 * (hi - lo).max(1e-3);
    let mut x = hi;
    while x - step >= lo {
        let next = x - step;
        if path.growth(next)? - eps >= 0.0 {
            return brent(
                |r| Ok(path.growth(r)? - eps),
                next,
                x,
                opts.ratio_tol,
                200,
                "inertia-ratio boundary",
            )
            .map(Some);
        }
        x = next;
    }
    Ok(None)
}

/// The most stabilizing growth rate min_{c_d} Re(N) at the configuration's R and ω_s [1/s],
/// with its c_d [N·s/m].
///
/// # Errors
/// Model or eigen failures.
pub fn best_growth(
    cfg: &SatelliteConfig,
    opts: &BoundaryOptions,
) -> Result<(f64, f64), StabilityError> {
    let CdSearch {
        mut path,
        lo,
        hi,
        x0,
        ..
    } = CdSearch::new(cfg, opts)?;
    let (x, g) = golden_min(
        |y| path.growth(y.exp()),
        (x0 - 8.0).max(lo),
        (x0 + 8.0).min(hi),
        1e-4,
        "most stabilizing ln c_d",
    )?;
    Ok((x.exp(), g))
}

/// The lowest inertia ratio at which *some* c_d stabilizes (Fig. 5's lower R limit), by Brent
/// on R of min_{c_d} Re(N) within `[lo, hi]` of the options' ratio range.
///
/// # Errors
/// [`StabilityError::NoBracket`] if the range does not contain the limit.
pub fn lowest_stabilizable_ratio(
    cfg: &SatelliteConfig,
    opts: &BoundaryOptions,
    lo: f64,
    hi: f64,
) -> Result<f64, StabilityError> {
    let f = |r: f64| {
        let mut c = cfg.clone();
        c.rotor.inertia_ratio = Some(r);
        best_growth(&c, opts).map(|b| b.1 - opts.threshold)
    };
    brent(f, lo, hi, 1e-7, 100, "lowest stabilizable inertia ratio")
}
