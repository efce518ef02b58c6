//! Settings of the eigen-solver.

use crate::EigenError;

/// Which similarity transformations prepare the matrix before the Hessenberg reduction
/// (Parlett & Reinsch 1969; LAPACK `dgebal`'s `job`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Balancing {
    /// No balancing.
    None,
    /// Only the permutation that isolates eigenvalues already on the diagonal.
    Permute,
    /// Only the diagonal power-of-two scaling that equalizes row and column norms.
    Scale,
    /// Both (the default, as `numpy.linalg.eig`/LAPACK `dgeev` do).
    #[default]
    Both,
}

impl Balancing {
    pub(crate) const fn permutes(self) -> bool {
        matches!(self, Self::Permute | Self::Both)
    }

    pub(crate) const fn scales(self) -> bool {
        matches!(self, Self::Scale | Self::Both)
    }
}

/// Which solver the checked entry points try first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum SolverChoice {
    /// The solver the measured decision table ([`crate::DECISION_TABLE`]) names for this order.
    #[default]
    Auto,
    /// This crate's Hessenberg–QR first.
    Nutate,
    /// faer's general eigendecomposition first.
    Faer,
}

/// Settings of one eigen-analysis.
///
/// Defaults: `balancing = Both`, `iteration_factor = 30` (LAPACK `dlahqr`'s budget of
/// 30·max(10, m) QR iterations for each eigenvalue split off an active block of order m),
/// `residual_tolerance = 1e-10`, `fallback = true`, `solver = Auto`, `split_blocks = true`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[must_use]
pub struct Options {
    /// Balancing before the reduction.
    pub balancing: Balancing,
    /// QR iterations allowed per deflation, as a multiple of max(10, m) for an active block
    /// of order m; in 1..=1000. The iteration stops with
    /// [`EigenError::NoConvergence`] when it is spent: it never loops forever.
    pub iteration_factor: usize,
    /// Largest accepted relative residual ‖Av − λv‖/(‖A‖_F‖v‖) in the checked entry points;
    /// finite and in (0, 1). A backward-stable solver leaves O(n ε) ≈ 7e-14 at n = 300;
    /// the back-transformation of the balancing can raise that by the spread of its scale
    /// factors, for which 1e-10 keeps three orders of magnitude of margin.
    pub residual_tolerance: f64,
    /// Whether the checked entry points retry with the other solver when the first one
    /// fails to converge or fails the residual check.
    pub fallback: bool,
    /// Which solver the checked entry points try first.
    pub solver: SolverChoice,
    /// Whether [`Workspace::eigenvalues`](crate::Workspace::eigenvalues) splits a reducible
    /// matrix into its irreducible diagonal blocks ([`Components`](crate::Components)) and
    /// solves each alone (the same eigenvalues, each block's to its own rounding).
    #[cfg_attr(feature = "serde", serde(default = "split_by_default"))]
    pub split_blocks: bool,
}

#[cfg(feature = "serde")]
const fn split_by_default() -> bool {
    true
}

impl Default for Options {
    fn default() -> Self {
        Self {
            balancing: Balancing::Both,
            iteration_factor: 30,
            residual_tolerance: 1e-10,
            fallback: true,
            solver: SolverChoice::Auto,
            split_blocks: true,
        }
    }
}

impl Options {
    /// These options with balancing `balancing`.
    pub const fn with_balancing(self, balancing: Balancing) -> Self {
        Self { balancing, ..self }
    }

    /// These options with QR iteration factor `iteration_factor`.
    pub const fn with_iteration_factor(self, iteration_factor: usize) -> Self {
        Self {
            iteration_factor,
            ..self
        }
    }

    /// These options with residual tolerance `residual_tolerance`.
    pub const fn with_residual_tolerance(self, residual_tolerance: f64) -> Self {
        Self {
            residual_tolerance,
            ..self
        }
    }

    /// These options with (or without) the fallback solver.
    pub const fn with_fallback(self, fallback: bool) -> Self {
        Self { fallback, ..self }
    }

    /// These options with first solver `solver`.
    pub const fn with_solver(self, solver: SolverChoice) -> Self {
        Self { solver, ..self }
    }

    /// These options with (or without) the split into irreducible blocks.
    pub const fn with_split_blocks(self, split_blocks: bool) -> Self {
        Self {
            split_blocks,
            ..self
        }
    }

    /// Checks the ranges of the fields.
    ///
    /// # Errors
    /// [`EigenError::InvalidOption`] naming the first field out of range.
    pub fn validate(&self) -> Result<(), EigenError> {
        if !(1..=1000).contains(&self.iteration_factor) {
            return Err(EigenError::InvalidOption {
                name: "iteration_factor",
                value: self.iteration_factor as f64,
                constraint: "must be in 1..=1000",
            });
        }
        let t = self.residual_tolerance;
        if !(t.is_finite() && t > 0.0 && t < 1.0) {
            return Err(EigenError::InvalidOption {
                name: "residual_tolerance",
                value: t,
                constraint: "must be finite and in (0, 1)",
            });
        }
        Ok(())
    }
}
