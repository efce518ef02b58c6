//! The error type of the crate.

use std::path::PathBuf;

/// Which effective-mass sum rule a modal data set violates (see [`crate::sum_rules`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SumRule {
    /// Σ_i P_i P_iᵀ / m_i ≼ m 𝟙 (translational effective mass ≤ the appendage's mass).
    Translation,
    /// Σ_i H_i H_iᵀ / m_i ≼ J_mount (rotational effective inertia ≤ the inertia about the
    /// mount).
    Rotation,
}

impl SumRule {
    /// The rule as a formula, for messages.
    #[must_use]
    pub fn formula(self) -> &'static str {
        match self {
            Self::Translation => "sum_i P_i P_i^T / m_i <= m 1",
            Self::Rotation => "sum_i H_i H_i^T / m_i <= J_mount",
        }
    }
}

/// What can go wrong while reading, writing, converting or checking a modal data file.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ModalFileError {
    /// The file could not be read or written.
    #[error("{path}: {action}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What was being done (`reading`, `writing`).
        action: &'static str,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// The path is not a regular file (a directory or a FIFO is refused, never waited on).
    #[error("{path} is not a regular file")]
    NotAFile {
        /// The path.
        path: PathBuf,
    },
    /// The JSON text is not a modal document: a syntax error, an unknown or missing key or a
    /// value of the wrong type.
    #[error("{origin}: line {line}, column {column}: at `{field}`")]
    Json {
        /// File name or other origin of the text.
        origin: String,
        /// 1-based line of the error.
        line: usize,
        /// 1-based column of the error.
        column: usize,
        /// Dotted path of the offending field (`appendage.modes[0].frequency`; `.` for the
        /// document itself).
        field: String,
        /// serde_json's error: it names the offending key or value.
        #[source]
        source: serde_json::Error,
    },
    /// The document's `schema` is not one this reader knows.
    #[error("{origin}: schema = {found:?}, expected {expected:?}")]
    Schema {
        /// Origin of the text.
        origin: String,
        /// The schema found.
        found: String,
        /// The schema this crate reads.
        expected: &'static str,
    },
    /// A unit in the document's `units` block is not the SI unit the field is stored in
    /// (the reader never converts: a file in other units is refused, not misread).
    #[error("{origin}: units.{field} = {found:?}, expected {expected:?}")]
    Unit {
        /// Origin of the text.
        origin: String,
        /// The field of the units block.
        field: &'static str,
        /// The unit found.
        found: String,
        /// The unit the field is stored in.
        expected: &'static str,
    },
    /// A CSV file (modal CSV or node table) is malformed at one line.
    #[error("{origin}: line {line}: {field} = {value:?}: {problem}")]
    Csv {
        /// Origin of the text.
        origin: String,
        /// 1-based line number (0 when the problem is the file as a whole, e.g. a missing
        /// section).
        line: usize,
        /// The column, key or section concerned.
        field: String,
        /// The offending text.
        value: String,
        /// What is wrong.
        problem: String,
    },
    /// The text is neither a JSON modal document, a modal CSV nor a node table.
    #[error(
        "{origin}: not a modal file (expected a JSON document with schema nutate/modal/1, or a \
         CSV with a [rigid] or [nodes] section)"
    )]
    UnknownFormat {
        /// Origin of the text.
        origin: String,
    },
    /// A node table is inconsistent (a node without mass properties it needs, a mode
    /// without shape, a physically impossible node inertia).
    #[error("node table {origin}: {field} = {value:e}: {problem}")]
    NodeTable {
        /// Origin of the table.
        origin: String,
        /// The node or mode concerned (`node 12.rotary_inertia`, `mode bend1`).
        field: String,
        /// The offending value (SI).
        value: f64,
        /// What is wrong.
        problem: String,
    },
    /// The modal data fail the checks of [`nutate_core::ModalData::validate`].
    #[error("appendage {appendage}: invalid modal data")]
    Invalid {
        /// Name of the appendage.
        appendage: String,
        /// The check that failed.
        #[source]
        source: nutate_core::CoreError,
    },
    /// The participation factors carry more mass or inertia than the appendage has.
    #[error(
        "appendage {appendage}: sum rule {} violated: the largest eigenvalue of the \
         difference is {excess:e} {unit} above zero (tolerance {tolerance:e} {unit}); the \
         participation factors exceed the rigid-body mass properties",
        rule.formula()
    )]
    SumRule {
        /// Name of the appendage.
        appendage: String,
        /// The rule.
        rule: SumRule,
        /// Largest eigenvalue of Σ P Pᵀ/m_i − m𝟙 (kg) or Σ H Hᵀ/m_i − J (kg·m²).
        excess: f64,
        /// The tolerance it exceeds, same unit.
        tolerance: f64,
        /// `kg` or `kg m^2`.
        unit: &'static str,
    },
    /// The residual-flexibility correction cannot be formed ([`crate::residual`]).
    #[error("appendage {appendage}: residual flexibility: {mode} = {value:e}: {problem}")]
    Residual {
        /// Name of the appendage.
        appendage: String,
        /// The mode or entry concerned (`kept[2]`, a mode's name).
        mode: String,
        /// The offending value (an index, or a frequency in rad/s).
        value: f64,
        /// What is wrong.
        problem: String,
    },
    /// The modal data could not be serialised (never for validated data; kept typed).
    #[error("serialising the modal document")]
    Serialize(#[source] serde_json::Error),
}

/// A [`ModalFileError::Csv`].
pub(crate) fn csv_error(
    origin: &str,
    line: usize,
    field: &str,
    value: &str,
    problem: impl Into<String>,
) -> ModalFileError {
    ModalFileError::Csv {
        origin: origin.into(),
        line,
        field: field.into(),
        value: value.into(),
        problem: problem.into(),
    }
}
