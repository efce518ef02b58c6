//! The state matrix of a damper-coefficient path as an affine function of c_d.
//!
//! c_d enters only the dissipation function, so the damping matrix D, and with it the block
//! −M⁻¹D of the state matrix, is linear in it: A(c) = A(c_ref) + (c − c_ref)·∂A/∂c. A boundary
//! search in c_d then costs one matrix update per step instead of an assembly and a reduction.
//! The form is built from the reduced systems at c_ref and 2 c_ref and accepted only if the
//! system at c_ref/2 agrees with it.

use crate::analysis::state_space;
use crate::blocks::{Blocks, max_real_eigenvalue};
use crate::error::StabilityError;
use crate::family::Family;
use nalgebra::DMatrix;
use nutate_core::StateSpace;
use nutate_spacecraft::Satellite;

/// A(c) of one resolved satellite as c_d varies.
#[derive(Debug, Clone)]
pub(crate) struct AffineInCd {
    /// The reduced system at `c_ref` (its coordinates, weights and A).
    pub sys: StateSpace,
    /// The reference coefficient (N·s/m).
    c_ref: f64,
    /// ∂A/∂c (1/s per N·s/m).
    slope: DMatrix<f64>,
    /// The irreducible blocks of A(c), when there are several (`crate::blocks`).
    blocks: Option<Blocks>,
}

impl AffineInCd {
    /// The affine form for `sat` (c_ref its configured c_d, or 1 N·s/m if that is 0), or
    /// `None` when the system at c_ref/2 misses the interpolation by more than 1e-12 of its
    /// largest entry: the rounding of the M⁻¹ products is ~1e-15 of it, and a model in which
    /// c_d entered anywhere but D would miss by far more. `None` keeps the caller on full
    /// assemblies.
    ///
    /// # Errors
    /// Assembly or reduction failures at the three coefficients.
    pub fn new(family: &Family, sat: &Satellite) -> Result<Option<Self>, StabilityError> {
        let configured = sat.config().damper.damping_coefficient;
        let c_ref = if configured > 0.0 { configured } else { 1.0 };
        let system = |c: f64| -> Result<StateSpace, StabilityError> {
            state_space(&family.model(&sat.with_damper_coefficient(c)?)?.model)
        };
        let sys = system(c_ref)?;
        let twice = system(2.0 * c_ref)?;
        let slope = (&twice.a - &sys.a) / c_ref;
        let half = system(0.5 * c_ref)?;
        let predicted = &sys.a - &slope * (0.5 * c_ref);
        let scale = half.a.amax().max(f64::MIN_POSITIVE);
        if (&half.a - predicted).amax() > 1e-12 * scale {
            return Ok(None);
        }
        let blocks = Blocks::new(&sys.a, &slope)?;
        Ok(Some(Self {
            sys,
            c_ref,
            slope,
            blocks,
        }))
    }

    /// A at c_d = `c` (N·s/m).
    pub fn at(&self, c: f64) -> DMatrix<f64> {
        // One pass, entry by entry a + s·Δc: the roundings of `&a + &slope * Δc`, one
        // allocation instead of two.
        let dc = c - self.c_ref;
        self.sys.a.zip_map(&self.slope, |a, s| a + s * dc)
    }

    /// Largest Re λ over all modes at c_d = `c` (N·s/m) (1/s): the c-dependent irreducible
    /// blocks solved, the others' eigenvalues taken from construction (exactly the
    /// eigenvalues of A(c), `crate::blocks`).
    ///
    /// # Errors
    /// Eigenvalue failures.
    pub fn max_real_eigenvalue(&self, c: f64) -> Result<f64, StabilityError> {
        let a = self.at(c);
        match &self.blocks {
            Some(b) => b.max_real_eigenvalue(&a),
            None => max_real_eigenvalue(&a),
        }
    }
}
