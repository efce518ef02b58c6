//! The nutation eigenvalue(s) as a function of one parameter, tracked continuously.
//!
//! The *nutation family* is the (up to) two oscillatory modes with the largest α̇
//! participation: the nutation mode and, with a tuned damper, its hybrid partner (for a lightly
//! damped tuned damper the two share the nutation energy almost equally and either may be the
//! one that crosses the axis). [`NutationPath::growth`] returns the larger Re λ of the family
//! at a parameter value; each evaluation refines the family from the nearest point already
//! evaluated by Rayleigh-quotient iteration ([`crate::track`]), one factorization per step, and
//! falls back on a full eigendecomposition only to start or when a tracked mode loses its α̇
//! content (a mode switch).

use crate::analysis::participation;
use crate::config::{BodyMode, SatelliteConfig};
use crate::eigen::{Solver, eigenpairs};
use crate::error::StabilityError;
use crate::linalg::{C64, dot_h, mat_vec};
use crate::model::{Group, StateSystem};
use crate::satellite::Satellite;
use crate::track::{Tracked, left_vector, refine};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// A scalar parameter of the satellite.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Parameter {
    /// Damper coefficient c_d [N·s/m].
    DamperCoefficient,
    /// Inertia ratio R (by the rotor radius).
    InertiaRatio,
    /// Rotor spin rate ω_s [rad/s] (the damper stays tuned, the fuel c_f follows Ω_n).
    SpinRate,
}

/// The configuration with one parameter set to `x` (SI).
#[must_use]
pub fn with_parameter(cfg: &SatelliteConfig, p: Parameter, x: f64) -> SatelliteConfig {
    let mut c = cfg.clone();
    match p {
        Parameter::DamperCoefficient => c.damper.damping_coefficient = x,
        Parameter::InertiaRatio => c.rotor.inertia_ratio = Some(x),
        Parameter::SpinRate => c.spin_rate = x,
    }
    c
}

/// Smallest α̇ share for a mode to count as a member of the nutation family.
const FAMILY_SHARE: f64 = 1e-3;

/// Tracks the nutation family along one parameter of a base configuration.
#[derive(Debug, Clone)]
pub struct NutationPath {
    base: SatelliteConfig,
    param: Parameter,
    /// Satellite resolved once when only the damper coefficient varies.
    fixed: Option<Satellite>,
    points: Vec<(f64, Vec<Tracked>, DMatrix<f64>)>,
    /// Parameter evaluations so far.
    pub evaluations: usize,
    /// Full eigendecompositions so far.
    pub decompositions: usize,
    /// LU factorizations so far.
    pub factorizations: usize,
}

impl NutationPath {
    /// A path along `param` from `base`.
    ///
    /// # Errors
    /// Configuration errors of the base (for the damper-coefficient path, which resolves the
    /// satellite once).
    pub fn new(base: &SatelliteConfig, param: Parameter) -> Result<Self, StabilityError> {
        let base = &crate::flexible::prepared(base)?;
        let fixed = match param {
            Parameter::DamperCoefficient => {
                if base.damper.mode != BodyMode::Active {
                    return Err(StabilityError::InvalidSetting {
                        field: "satellite.damper.mode".into(),
                        constraint: "a damper-coefficient path needs an active damper".into(),
                    });
                }
                Some(Satellite::new(base)?)
            }
            _ => None,
        };
        Ok(Self {
            base: base.clone(),
            param,
            fixed,
            points: Vec::new(),
            evaluations: 0,
            decompositions: 0,
            factorizations: 0,
        })
    }

    /// The satellite resolved once for a damper-coefficient path (`None` for other paths).
    #[must_use]
    pub fn fixed_satellite(&self) -> Option<&Satellite> {
        self.fixed.as_ref()
    }

    /// The resolved satellite and reduced state system at parameter value `x`.
    ///
    /// # Errors
    /// Configuration, equilibrium, decoupling or reduction errors.
    pub fn system(&self, x: f64) -> Result<(Satellite, StateSystem), StabilityError> {
        let sat = match (&self.fixed, self.param) {
            (Some(s), Parameter::DamperCoefficient) => {
                crate::error::non_negative("satellite.damper.damping_coefficient", x)?;
                let mut s = s.clone();
                if let Some(d) = s.damper.as_mut() {
                    d.damping_coefficient = x;
                }
                s
            }
            _ => Satellite::new(&with_parameter(&self.base, self.param, x))?,
        };
        let sys = crate::flexible::model_of(&self.base, &sat)?.reduce()?;
        Ok((sat, sys))
    }

    fn share(sys: &StateSystem, v: &[C64]) -> f64 {
        participation(sys, v)
            .get(&Group::Nutation)
            .copied()
            .unwrap_or(0.0)
    }

    fn start(&mut self, sys: &StateSystem) -> Result<Vec<Tracked>, StabilityError> {
        self.decompositions += 1;
        let tol = self.base.analysis.residual_tolerance;
        let pairs = eigenpairs(&sys.a, Solver::Auto, tol)?;
        let mut cand: Vec<(f64, usize)> = (0..pairs.values.len())
            .filter(|&k| pairs.values[k].im > 0.0)
            .map(|k| (Self::share(sys, &pairs.vectors[k]), k))
            .filter(|(s, _)| *s >= FAMILY_SHARE)
            .collect();
        cand.sort_by(|a, b| b.0.total_cmp(&a.0));
        if cand.is_empty() {
            return Err(StabilityError::NoNutationMode);
        }
        cand.truncate(2);
        cand.iter()
            .map(|&(_, k)| {
                let l = pairs.values[k];
                Ok(Tracked {
                    lambda: l,
                    right: pairs.vectors[k].clone(),
                    left: left_vector(&sys.a, l)?,
                    factorizations: 0,
                })
            })
            .collect()
    }

    /// The tracked family at `x`, ordered by decreasing α̇ share (first = nutation mode N).
    ///
    /// # Errors
    /// Model or eigen-solver failures.
    pub fn family(&mut self, x: f64) -> Result<(Vec<Tracked>, Vec<f64>), StabilityError> {
        self.evaluations += 1;
        let (_, sys) = self.system(x)?;
        let tol = self.base.analysis.residual_tolerance;
        let nearest = self
            .points
            .iter()
            .min_by(|a, b| (a.0 - x).abs().total_cmp(&(b.0 - x).abs()))
            .map(|p| (p.1.clone(), &p.2));
        let tracked = match nearest {
            Some((prev, a_prev)) => {
                let mut out = Vec::with_capacity(prev.len());
                let mut ok = true;
                let da = &sys.a - a_prev;
                for t in &prev {
                    // First-order predictor λ + wᴴ ΔA v / wᴴ v (no factorization), so that one
                    // Rayleigh step usually suffices.
                    let mut t0 = t.clone();
                    let den = dot_h(&t.left, &t.right);
                    if den.norm() > 1e-8 {
                        t0.lambda += dot_h(&t.left, &mat_vec(&da, &t.right)) / den;
                    }
                    match refine(&sys.a, &t0, tol) {
                        Ok(r) => {
                            self.factorizations += r.factorizations;
                            out.push(r);
                        }
                        Err(_) => {
                            ok = false;
                            break;
                        }
                    }
                }
                let distinct = out.len() < 2
                    || (out[0].lambda - out[1].lambda).norm() > 1e-7 * (out[0].lambda.norm() + 1.0);
                let keeps = out
                    .first()
                    .is_some_and(|t| Self::share(&sys, &t.right) >= 0.05);
                if ok && distinct && keeps && out.iter().all(|t| t.lambda.im > 0.0) {
                    out
                } else {
                    self.start(&sys)?
                }
            }
            None => self.start(&sys)?,
        };
        let mut shares: Vec<(f64, Tracked)> = tracked
            .into_iter()
            .map(|t| (Self::share(&sys, &t.right), t))
            .collect();
        shares.sort_by(|a, b| b.0.total_cmp(&a.0));
        let (s, t): (Vec<f64>, Vec<Tracked>) = shares.into_iter().unzip();
        self.points.push((x, t.clone(), sys.a.clone()));
        Ok((t, s))
    }

    /// The largest Re λ of the nutation family at `x` [1/s].
    ///
    /// # Errors
    /// Model or eigen-solver failures.
    pub fn growth(&mut self, x: f64) -> Result<f64, StabilityError> {
        let (t, s) = self.family(x)?;
        Ok(t.iter()
            .zip(&s)
            .filter(|(_, s)| **s >= FAMILY_SHARE)
            .map(|(t, _)| t.lambda.re)
            .fold(f64::NEG_INFINITY, f64::max))
    }

    /// The nutation eigenvalue N (the family member with the largest α̇ share) at `x`.
    ///
    /// # Errors
    /// Model or eigen-solver failures.
    pub fn nutation(&mut self, x: f64) -> Result<C64, StabilityError> {
        let (t, _) = self.family(x)?;
        t.first()
            .map(|t| t.lambda)
            .ok_or(StabilityError::NoNutationMode)
    }
}
