//! Stability boundaries: the c_d band [c_d1, c_d2] at fixed R and ω_s (Figs. 5 and 6), the
//! inertia-ratio boundary at fixed c_d (Fig. 10), and the lowest R at which any c_d
//! stabilizes. A boundary is where a growth rate g(x) (1/s) crosses a threshold: the solvers
//! here search any [`GrowthRate`] problem, and the satellite enters only through the problem.
//!
//! Two growth rates are offered, for rigid and flexible satellites alike:
//! * [`NutationPath`] — the larger Re λ of the tracked *nutation family* (the nutation mode
//!   and, with a tuned damper, its hybrid partner), refined from point to point by
//!   Rayleigh-quotient iteration: fast and smooth, the paper's rigid-array boundaries
//!   (threshold 0, Fig. 5; 1e-6, Fig. 10);
//! * [`AllModes`] — the largest Re λ over *all* modes by a full eigenvalue computation at
//!   every point, with the paper's ε device (stable ⇔ max Re λ ≤ ε): near an array resonance
//!   the nutation mode and an array mode exchange identity and the boundary is where *any*
//!   mode crosses (Figs. 6 and 10 flexible). Undamped purely-appendage modes (Re λ = 0 up to
//!   rounding ~1e-15 s⁻¹) and the neutral co-rotating fuel mode never count as unstable for
//!   ε > 0.

use crate::affine::AffineInCd;
use crate::error::StabilityError;
use crate::family::{Family, Parameter};
use crate::path::NutationPath;
use crate::roots::{brent, golden_min};
use nutate_core::GrowthRate;
use nutate_spacecraft::{AssemblyKind, Satellite, Spacecraft};
use serde::{Deserialize, Serialize};

impl GrowthRate for NutationPath {
    type Error = StabilityError;
    fn growth(&mut self, x: f64) -> Result<f64, StabilityError> {
        NutationPath::growth(self, x)
    }
    fn evaluations(&self) -> usize {
        self.evaluations
    }
}

/// The largest Re λ over all modes (1/s) of the members of a family along one parameter:
/// for the damper coefficient the satellite is resolved once, otherwise at every point.
#[derive(Debug, Clone)]
pub struct AllModes<'a> {
    family: &'a Family,
    parameter: Parameter,
    fixed: Option<Satellite>,
    /// The damper-coefficient growth's A(c), when it is affine.
    affine: Option<AffineInCd>,
    evaluations: usize,
}

impl<'a> AllModes<'a> {
    /// The growth along `parameter` of `family`'s members.
    ///
    /// # Errors
    /// Resolution errors of the base (resolved once for the damper coefficient).
    pub fn new(family: &'a Family, parameter: Parameter) -> Result<Self, StabilityError> {
        match parameter {
            Parameter::DamperCoefficient => {
                Self::damper_coefficient(family, family.resolve(family.base())?)
            }
            _ => Ok(Self {
                family,
                parameter,
                fixed: None,
                affine: None,
                evaluations: 0,
            }),
        }
    }

    /// The growth along c_d of an already resolved member `sat`.
    ///
    /// # Errors
    /// Assembly or reduction failures of `sat` (its state matrix is formed at three c_d to
    /// use the affine dependence on c_d).
    pub fn damper_coefficient(family: &'a Family, sat: Satellite) -> Result<Self, StabilityError> {
        Ok(Self {
            family,
            parameter: Parameter::DamperCoefficient,
            affine: AffineInCd::new(family, &sat)?,
            fixed: Some(sat),
            evaluations: 0,
        })
    }
}

impl GrowthRate for AllModes<'_> {
    type Error = StabilityError;
    fn growth(&mut self, x: f64) -> Result<f64, StabilityError> {
        self.evaluations += 1;
        if let Some(affine) = &self.affine {
            return affine.max_real_eigenvalue(x);
        }
        let sat = match (&self.fixed, self.parameter) {
            (Some(s), Parameter::DamperCoefficient) => s.with_damper_coefficient(x)?,
            _ => self.family.member(self.parameter, x)?,
        };
        self.family.max_growth(&sat)
    }
    fn evaluations(&self) -> usize {
        self.evaluations
    }
}

// ---------------------------------------------------------------------------------------
// The tracked nutation family: c_d band, R boundary, lowest stabilizable R.
// ---------------------------------------------------------------------------------------

/// Search settings of the tracked-family boundaries.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BoundaryOptions {
    /// Smallest damper coefficient searched (N·s/m); below it the band is "open below".
    pub cd_min: f64,
    /// Largest damper coefficient searched (N·s/m); above it the band is "unbounded above".
    pub cd_max: f64,
    /// Relative tolerance of a c_d boundary (absolute in ln c_d).
    pub cd_rel_tol: f64,
    /// Inertia-ratio search interval.
    pub ratio_range: (f64, f64),
    /// Absolute tolerance of an inertia-ratio boundary.
    pub ratio_tol: f64,
    /// The paper's ε (1/s): the boundary is where the largest nutation-family Re λ equals it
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
    /// Spin rate ω_s (rad/s).
    pub spin_rate: f64,
    /// Whether some c_d in the search range stabilizes the nutation family.
    pub stable_somewhere: bool,
    /// Lower limit c_d1 (N·s/m); `None` if stable down to `cd_min` (or never stable).
    pub lower: Option<f64>,
    /// Upper limit c_d2 (N·s/m); `None` if stable up to `cd_max` (or never stable).
    pub upper: Option<f64>,
    /// The most stabilizing c_d found (N·s/m) and its growth rate (1/s).
    pub best: (f64, f64),
    /// Parameter evaluations used.
    pub evaluations: usize,
}

/// Cloutier-optimal damper coefficient estimate c_opt = 2 m_d ω_d √(2ε), ε = m_d L1²/√(I1I2)
/// (N·s/m), the starting point of the band search (Cloutier's tuning, the paper's ref. 27;
/// derivation in `docs/damping.md`).
#[must_use]
pub fn optimal_cd_estimate(sat: &Satellite) -> Option<f64> {
    let d = sat.damper.as_ref()?;
    let i = (sat.transverse_inertias.0 * sat.transverse_inertias.1).sqrt();
    let eps = d.mass * d.particle_lever * d.particle_lever / i;
    Some(2.0 * d.mass * d.natural_frequency * (2.0 * eps).sqrt())
}

/// The growth as a function of ln x.
fn in_ln<G: GrowthRate<Error = StabilityError>>(
    g: &mut G,
) -> impl FnMut(f64) -> Result<f64, StabilityError> + '_ {
    move |y: f64| g.growth(y.exp())
}

/// Walks in ln x from a stable `x0` by `step` until the growth reaches `eps` or `limit` is
/// passed, then refines the crossing by Brent (`None`: stable up to the limit).
fn crossing<G: GrowthRate<Error = StabilityError>>(
    g: &mut G,
    eps: f64,
    x0: f64,
    step: f64,
    limit: f64,
    tol: f64,
) -> Result<Option<f64>, StabilityError> {
    let mut f = in_ln(g);
    let mut x = x0;
    loop {
        let next = x + step;
        if (step > 0.0 && next > limit) || (step < 0.0 && next < limit) {
            if f(limit)? - eps < 0.0 {
                return Ok(None);
            }
            return brent(|y| Ok(f(y)? - eps), x, limit, tol, 200, "c_d boundary").map(Some);
        }
        if f(next)? - eps >= 0.0 {
            return brent(|y| Ok(f(y)? - eps), x, next, tol, 200, "c_d boundary").map(Some);
        }
        x = next;
    }
}

/// A search over c_d at the description's R and ω_s: the path, its satellite, the ln c_d
/// range and the starting ln c_d (the optimal-c_d estimate, clamped, else mid-range).
struct CdSearch {
    path: NutationPath,
    sat: Satellite,
    lo: f64,
    hi: f64,
    x0: f64,
}

impl CdSearch {
    /// The search at the base of `family` (validated once, when the family was made).
    fn new(family: &Family, opts: &BoundaryOptions) -> Result<Self, StabilityError> {
        let path = NutationPath::new(family.clone(), Parameter::DamperCoefficient)?;
        // Resolved once by the path (the rotor-radius solve for a target R is the costly part).
        let sat = match path.fixed_satellite() {
            Some(s) => s.clone(),
            None => family.resolve(family.base())?,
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

/// The c_d band at the description's R and ω_s (every other parameter as configured), on
/// the tracked nutation family.
///
/// # Errors
/// Description or eigen failures.
pub fn cd_band(desc: &Spacecraft, opts: &BoundaryOptions) -> Result<CdBand, StabilityError> {
    cd_band_of(&Family::new(desc, AssemblyKind::Lagrange)?, opts)
}

/// The c_d band at the R and ω_s of `family`'s base, for sweeps that make the family (and
/// validate the description) once and vary R and ω_s with [`Family::with_parameter`].
///
/// # Errors
/// Resolution or eigen failures.
pub fn cd_band_of(family: &Family, opts: &BoundaryOptions) -> Result<CdBand, StabilityError> {
    let CdSearch {
        mut path,
        sat,
        lo,
        hi,
        x0,
    } = CdSearch::new(family, opts)?;
    let mut best = (x0, path.growth(x0.exp())?);
    if best.1 >= opts.threshold {
        best = golden_min(
            in_ln(&mut path),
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

/// The inertia-ratio boundary of a growth rate in R: the largest R in `range` below which the
/// growth exceeds `threshold`, scanning down from the top in steps of `step` and refining by
/// Brent to `tol` (`None` if stable over the whole range).
///
/// # Errors
/// [`StabilityError::NoBracket`] if the top of the range is itself unstable; evaluation
/// failures.
pub fn ratio_boundary_of<G: GrowthRate<Error = StabilityError>>(
    g: &mut G,
    range: (f64, f64),
    threshold: f64,
    step: f64,
    tol: f64,
    unstable_at: impl Fn(f64) -> bool,
) -> Result<Option<f64>, StabilityError> {
    let (lo, hi) = range;
    let g_hi = g.growth(hi)? - threshold;
    if unstable_at(g_hi) {
        return Err(StabilityError::NoBracket {
            what: "stability (growth rate − threshold, 1/s) at the top of the inertia-ratio range"
                .into(),
            lo,
            hi,
            f_lo: None,
            f_hi: Some(g_hi),
        });
    }
    let mut x = hi;
    while x > lo {
        let next = (x - step).max(lo);
        if unstable_at(g.growth(next)? - threshold) {
            return brent(
                |r| Ok(g.growth(r)? - threshold),
                next,
                x,
                tol,
                200,
                "inertia-ratio boundary",
            )
            .map(Some);
        }
        x = next;
    }
    Ok(None)
}

/// The inertia-ratio boundary at the description's c_d and ω_s on the tracked nutation
/// family: the largest R in the options' range below which the family is unstable (`None` if
/// stable over the whole range).
///
/// # Errors
/// [`StabilityError::NoBracket`] if the top of the range is itself unstable; model or eigen
/// failures.
pub fn ratio_boundary(
    desc: &Spacecraft,
    opts: &BoundaryOptions,
) -> Result<Option<f64>, StabilityError> {
    let mut path = NutationPath::of(desc, Parameter::InertiaRatio)?;
    let (lo, hi) = opts.ratio_range;
    // The tracked family steps by 2 % of the range from the top and stops at the last step
    // that stays inside it.
    let step = 0.02 * (hi - lo).max(1e-3);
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

/// The most stabilizing growth rate min_{c_d} Re(N) at the description's R and ω_s (1/s),
/// with its c_d (N·s/m).
///
/// # Errors
/// Model or eigen failures.
pub fn best_growth(
    desc: &Spacecraft,
    opts: &BoundaryOptions,
) -> Result<(f64, f64), StabilityError> {
    best_growth_of(&Family::new(desc, AssemblyKind::Lagrange)?, opts)
}

/// [`best_growth`] at the base of an existing family.
///
/// # Errors
/// Resolution or eigen failures.
pub fn best_growth_of(
    family: &Family,
    opts: &BoundaryOptions,
) -> Result<(f64, f64), StabilityError> {
    let CdSearch {
        mut path,
        lo,
        hi,
        x0,
        ..
    } = CdSearch::new(family, opts)?;
    let (x, g) = golden_min(
        in_ln(&mut path),
        (x0 - 8.0).max(lo),
        (x0 + 8.0).min(hi),
        1e-4,
        "most stabilizing ln c_d",
    )?;
    Ok((x.exp(), g))
}

/// The lowest inertia ratio at which *some* c_d stabilizes (Fig. 5's lower R limit), by Brent
/// on R of min_{c_d} Re(N) within `[lo, hi]`.
///
/// # Errors
/// [`StabilityError::NoBracket`] if the range does not contain the limit.
pub fn lowest_stabilizable_ratio(
    desc: &Spacecraft,
    opts: &BoundaryOptions,
    lo: f64,
    hi: f64,
) -> Result<f64, StabilityError> {
    lowest_stabilizable_ratio_of(&Family::new(desc, AssemblyKind::Lagrange)?, opts, lo, hi)
}

/// [`lowest_stabilizable_ratio`] of a family (its assembly and wing modes).
///
/// # Errors
/// As [`lowest_stabilizable_ratio`].
pub fn lowest_stabilizable_ratio_of(
    family: &Family,
    opts: &BoundaryOptions,
    lo: f64,
    hi: f64,
) -> Result<f64, StabilityError> {
    let f = |r: f64| {
        let member = family.with_parameter(Parameter::InertiaRatio, r);
        best_growth_of(&member, opts).map(|b| b.1 - opts.threshold)
    };
    brent(f, lo, hi, 1e-7, 100, "lowest stabilizable inertia ratio")
}

// ---------------------------------------------------------------------------------------
// All modes with the ε device: scanned c_d boundaries and R boundary.
// ---------------------------------------------------------------------------------------

/// Scan settings of the all-modes boundaries.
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

/// The c_d boundaries of `family` at (R, ω_s) over all modes: a scan of `cd_per_decade`
/// points per decade, each sign change of max Re λ − ε refined by Brent.
///
/// # Errors
/// Model or eigen failures.
pub fn cd_boundaries(
    family: &Family,
    ratio: f64,
    spin: f64,
    opts: &ScanOptions,
) -> Result<CdBoundaries, StabilityError> {
    let sat = family.satellite(Some(ratio), Some(spin))?;
    let (i_ratio, omega_n) = (sat.inertia_ratio, sat.nutation_frequency);
    let mut growth = AllModes::damper_coefficient(family, sat)?;
    let mut g = |x: f64| growth.growth(x.exp()).map(|r| r - opts.epsilon);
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
            // Brent starts by evaluating both ends, which the scan already did: the growth is
            // a function of c_d alone (the same matrix, the same solve), so the scanned values
            // are exactly what it would compute again.
            let (ends, values) = ((xs[i], xs[i + 1]), (gs[i], gs[i + 1]));
            let known = |x: f64| {
                if x.to_bits() == ends.0.to_bits() {
                    Some(values.0)
                } else if x.to_bits() == ends.1.to_bits() {
                    Some(values.1)
                } else {
                    None
                }
            };
            let bracketed = |x: f64| known(x).map_or_else(|| g(x), Ok);
            crossings
                .push(brent(bracketed, ends.0, ends.1, opts.cd_tol, 200, "c_d boundary")?.exp());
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
        inertia_ratio: i_ratio,
        spin_rate: spin,
        nutation_frequency_hz: omega_n / std::f64::consts::TAU,
        lower: if stable_somewhere { lower } else { None },
        upper: if stable_somewhere { upper } else { None },
        crossings,
        stable_somewhere,
    })
}

/// The inertia-ratio boundary of `family` at spin rate `spin` (configured c_d) over all
/// modes: scanning down from the top of `range`, the first R whose satellite is unstable
/// (max Re λ > ε), refined by Brent — the R* above which every scanned R is stable. `None`
/// if the whole range is stable.
///
/// # Errors
/// [`StabilityError::NoBracket`] if the top of the range is unstable; model or eigen failures.
pub fn scan_ratio_boundary(
    family: &Family,
    spin: f64,
    range: (f64, f64),
    opts: &ScanOptions,
) -> Result<Option<f64>, StabilityError> {
    let at_spin = family.with_parameter(Parameter::SpinRate, spin);
    let mut g = AllModes::new(&at_spin, Parameter::InertiaRatio)?;
    ratio_boundary_of(
        &mut g,
        range,
        opts.epsilon,
        opts.ratio_step,
        opts.ratio_tol,
        |x| x > 0.0,
    )
}
