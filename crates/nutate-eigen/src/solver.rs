//! Solver labels and the measured decision table.

/// An eigen-solver of this crate's checked entry points.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Solver {
    /// This crate: balancing, Hessenberg reduction, Francis double-shift QR, and Schur
    /// back-substitution or Hessenberg inverse iteration for the vectors.
    Nutate,
    /// faer's general eigendecomposition (`Mat::eigenvalues`, `Mat::eigen`).
    Faer,
}

impl Solver {
    /// Lower-case name (`"nutate"`, `"faer"`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Nutate => "nutate",
            Self::Faer => "faer",
        }
    }

    /// The other solver (the fallback).
    #[must_use]
    pub const fn other(self) -> Self {
        match self {
            Self::Nutate => Self::Faer,
            Self::Faer => Self::Nutate,
        }
    }
}

impl std::fmt::Display for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// What is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Task {
    /// Eigenvalues only.
    Eigenvalues,
    /// Eigenvalues and every eigenvector.
    Eigenpairs,
    /// Eigenvalues and the eigenvectors of a few selected eigenvalues.
    Selected,
}

/// The measured decision table: for each task, rows (largest order n, fastest solver) in
/// increasing n; the first row with n ≤ its bound applies. Measured with
/// `cargo bench --bench eigen` on the satellite state matrices (n = 10 … 300) on a 2-core
/// AMD EPYC (Zen 1) shared with other builds; docs/eigen.md has the numbers:
///
/// - eigenvalues: this crate at every order measured (1.1–2× faster than faer, 1.5–3× than
///   nalgebra's `try_schur` above n = 20; level with nalgebra at n = 10);
/// - all eigenpairs: this crate up to n = 100, faer's blocked multishift QR above (faer
///   wins at n = 110 and from n = 160 on in every run, by 1.3–1.6× at n ≥ 210; between 90
///   and 150 the order changes from run to run, within ±20 %). Re-measured after this
///   crate's own multishift iteration with aggressive early deflation (used for the Schur
///   form from n = 60): faer is still 11–49 % faster at n = 110 and 140–300, level at
///   120–130, so the row stays;
/// - selected eigenpairs: this crate (eigenvalues plus O(n²) per vector; faer has no
///   selective path).
pub const DECISION_TABLE: &[(Task, usize, Solver)] = &[
    (Task::Eigenvalues, usize::MAX, Solver::Nutate),
    (Task::Eigenpairs, 100, Solver::Nutate),
    (Task::Eigenpairs, usize::MAX, Solver::Faer),
    (Task::Selected, usize::MAX, Solver::Nutate),
];

/// The solver [`DECISION_TABLE`] names for a task at order n.
#[must_use]
pub fn preferred(task: Task, n: usize) -> Solver {
    DECISION_TABLE
        .iter()
        .find(|(t, bound, _)| *t == task && n <= *bound)
        .map_or(Solver::Nutate, |r| r.2)
}
