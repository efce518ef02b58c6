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

use crate::affine::AffineInCd;
use crate::analysis::{nutation_share, state_space};
use crate::eigen::C64;
use crate::eigen::{Solver, eigenpairs};
use crate::error::StabilityError;
use crate::family::{Family, Parameter};
use crate::linalg::{dot_h, mat_vec};
use crate::track::{Tracked, left_vector, refine_in};
use nalgebra::DMatrix;
use nutate_core::StateSpace;
use nutate_damping::BodyMode;
use nutate_eigen::ComplexLu;
use nutate_spacecraft::{AssemblyKind, Satellite, Spacecraft};

/// Smallest α̇ share for a mode to count as a member of the nutation family.
const FAMILY_SHARE: f64 = 1e-3;

/// Tracks the nutation family along one parameter of a spacecraft family.
#[derive(Debug, Clone)]
pub struct NutationPath {
    family: Family,
    param: Parameter,
    /// Satellite resolved once when only the damper coefficient varies.
    fixed: Option<Satellite>,
    /// The damper-coefficient path's A(c), when it is affine (then a step costs no assembly).
    affine: Option<AffineInCd>,
    points: Vec<(f64, Vec<Tracked>, DMatrix<f64>)>,
    /// Parameter evaluations so far.
    pub evaluations: usize,
    /// Full eigendecompositions so far.
    pub decompositions: usize,
    /// LU factorizations so far.
    pub factorizations: usize,
    /// The Rayleigh steps' factorization buffers, reused from point to point.
    lu: ComplexLu,
}

impl NutationPath {
    /// A path along `param` through `family` (assembled as the family is: the component
    /// builder on the main path, the hand-derived model when a test asks for the oracle).
    ///
    /// # Errors
    /// [`StabilityError::InvalidSetting`] for a damper-coefficient path without an active
    /// damper; resolution errors of the base (the damper-coefficient path resolves the
    /// satellite once).
    pub fn new(family: Family, param: Parameter) -> Result<Self, StabilityError> {
        let fixed = match param {
            Parameter::DamperCoefficient => {
                if family.base().satellite.damper.mode != BodyMode::Active {
                    return Err(StabilityError::InvalidSetting {
                        field: "satellite.damper.mode".into(),
                        constraint: "a damper-coefficient path needs an active damper".into(),
                    });
                }
                Some(family.resolve(family.base())?)
            }
            _ => None,
        };
        let affine = match &fixed {
            Some(sat) => AffineInCd::new(&family, sat)?,
            None => None,
        };
        Ok(Self {
            family,
            param,
            fixed,
            affine,
            points: Vec::new(),
            evaluations: 0,
            decompositions: 0,
            factorizations: 0,
            lu: ComplexLu::new(),
        })
    }

    /// A path along `param` from the description `base`, assembled by the component builder (the main path).
    ///
    /// # Errors
    /// As [`Family::new`] and [`Self::new`].
    pub fn of(base: &Spacecraft, param: Parameter) -> Result<Self, StabilityError> {
        Self::new(Family::new(base, AssemblyKind::Lagrange)?, param)
    }

    /// The satellite resolved once for a damper-coefficient path (`None` for other paths).
    #[must_use]
    pub fn fixed_satellite(&self) -> Option<&Satellite> {
        self.fixed.as_ref()
    }

    /// The spacecraft family the path runs through.
    #[must_use]
    pub fn spacecraft_family(&self) -> &Family {
        &self.family
    }

    /// The resolved satellite and reduced state system at parameter value `x`.
    ///
    /// # Errors
    /// Resolution, equilibrium, decoupling or reduction errors.
    pub fn system(&self, x: f64) -> Result<(Satellite, StateSpace), StabilityError> {
        let sat = match (&self.fixed, self.param) {
            (Some(s), Parameter::DamperCoefficient) => s.with_damper_coefficient(x)?,
            _ => self.family.member(self.param, x)?,
        };
        let sys = state_space(&self.family.model(&sat)?.model)?;
        Ok((sat, sys))
    }

    fn share(sys: &StateSpace, v: &[C64]) -> f64 {
        nutation_share(sys, v)
    }

    fn tolerance(&self) -> f64 {
        self.family.base().satellite.analysis.residual_tolerance
    }

    /// The family from a full eigendecomposition of `a` (weights and groups from `sys`).
    fn start(sys: &StateSpace, a: &DMatrix<f64>, tol: f64) -> Result<Vec<Tracked>, StabilityError> {
        let pairs = eigenpairs(a, Solver::Auto, tol)?;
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
                    left: left_vector(a, l)?,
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
        let tol = self.tolerance();
        let fresh;
        let (sys, a) = match &self.affine {
            Some(l) => (&l.sys, l.at(x)),
            None => {
                fresh = self.system(x)?.1;
                (&fresh, fresh.a.clone())
            }
        };
        let nearest = self
            .points
            .iter()
            .min_by(|p, q| (p.0 - x).abs().total_cmp(&(q.0 - x).abs()));
        let tracked = match nearest.map(|p| (Self::predict(p, &a), &p.1)) {
            Some((predicted, prev)) => {
                let mut out = Vec::with_capacity(prev.len());
                let mut ok = true;
                for t0 in predicted {
                    match refine_in(&mut self.lu, &a, &t0, tol) {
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
                    .is_some_and(|t| Self::share(sys, &t.right) >= 0.05);
                if ok && distinct && keeps && out.iter().all(|t| t.lambda.im > 0.0) {
                    out
                } else {
                    self.decompositions += 1;
                    Self::start(sys, &a, tol)?
                }
            }
            None => {
                self.decompositions += 1;
                Self::start(sys, &a, tol)?
            }
        };
        let mut shares: Vec<(f64, Tracked)> = tracked
            .into_iter()
            .map(|t| (Self::share(sys, &t.right), t))
            .collect();
        shares.sort_by(|p, q| q.0.total_cmp(&p.0));
        let (s, t): (Vec<f64>, Vec<Tracked>) = shares.into_iter().unzip();
        self.points.push((x, t.clone(), a));
        Ok((t, s))
    }

    /// The tracked family of an earlier point moved to the matrix `a` by the first-order
    /// predictor λ + wᴴ ΔA v / wᴴ v (no factorization), so that one Rayleigh step usually
    /// suffices.
    fn predict(point: &(f64, Vec<Tracked>, DMatrix<f64>), a: &DMatrix<f64>) -> Vec<Tracked> {
        let da = a - &point.2;
        point
            .1
            .iter()
            .map(|t| {
                let mut t0 = t.clone();
                let den = dot_h(&t.left, &t.right);
                if den.norm() > 1e-8 {
                    t0.lambda += dot_h(&t.left, &mat_vec(&da, &t.right)) / den;
                }
                t0
            })
            .collect()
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
