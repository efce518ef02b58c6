//! Modal files on disk: the format from the content, reading, checking and writing.

use crate::error::ModalFileError;
use crate::integrals::Reduction;
use crate::node_table::NodeTable;
use crate::sum_rules::SumRuleReport;
use nutate_core::ModalData;
use serde::Serialize;
use std::path::Path;

/// The form of a modal file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Format {
    /// JSON document, schema `nutate/modal/1` ([`crate::json`]).
    Json,
    /// Modal CSV with `[rigid]` and `[modes]` sections ([`crate::modal_csv`]).
    Csv,
    /// Node/shape table with `[nodes]`, `[frequencies]` and `[shapes]` sections
    /// ([`NodeTable`]), converted to modal data on reading.
    NodeTable,
}

impl Format {
    /// The format of `text` from its content: JSON when it starts with `{`, otherwise the
    /// first section marker (`[rigid]`/`[modes]`: modal CSV; `[nodes]`: node table).
    #[must_use]
    pub fn detect(text: &str) -> Option<Self> {
        let body = text.trim_start_matches('\u{feff}').trim_start();
        if body.starts_with('{') {
            return Some(Self::Json);
        }
        let marker = body
            .lines()
            .map(str::trim)
            .find(|l| !l.is_empty() && !l.starts_with('#'))?;
        let name = marker.trim_end_matches(',').trim();
        match name {
            "[rigid]" | "[modes]" | "[shape_moments]" | "[shape_products]" => Some(Self::Csv),
            "[nodes]" | "[frequencies]" | "[shapes]" => Some(Self::NodeTable),
            _ => None,
        }
    }
}

/// An appendage read from a modal file and checked: the data, the form they came in and
/// their sum-rule report.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedAppendage {
    /// The modal data (SI, mount axes, about the mount point).
    pub data: ModalData,
    /// The form of the file.
    pub format: Format,
    /// The effective-mass sums (all within the rules, or loading would have failed).
    pub sum_rules: SumRuleReport,
}

/// Parses `text` in any of the three forms ([`Format::detect`]); a node table is converted
/// with `reduction`. Not checked physically: see [`check`].
///
/// # Errors
/// [`ModalFileError::UnknownFormat`], or the parse errors of the form.
pub fn parse(
    text: &str,
    origin: &str,
    reduction: Reduction,
) -> Result<(Format, ModalData), ModalFileError> {
    let format = Format::detect(text).ok_or_else(|| ModalFileError::UnknownFormat {
        origin: origin.into(),
    })?;
    let data = match format {
        Format::Json => crate::json::from_json(text, origin)?,
        Format::Csv => crate::modal_csv::from_csv(text, origin)?,
        Format::NodeTable => NodeTable::from_csv(text, origin)?.modal_data(origin, reduction)?,
    };
    Ok((format, data))
}

/// Checks modal data of the appendage `appendage`: [`ModalData::validate`] (positive mass,
/// physical inertia, positive modal masses, unique names, spin integrals consistent and
/// mass-orthogonal) and the effective-mass sum rules ([`SumRuleReport::check`]).
///
/// # Errors
/// [`ModalFileError::Invalid`] or [`ModalFileError::SumRule`], naming `appendage`.
pub fn check(data: &ModalData, appendage: &str) -> Result<SumRuleReport, ModalFileError> {
    data.validate(appendage)
        .map_err(|source| ModalFileError::Invalid {
            appendage: appendage.into(),
            source,
        })?;
    let report = SumRuleReport::of(data);
    report.check(appendage)?;
    Ok(report)
}

/// The text of the regular file `path` (a directory or FIFO is refused, never waited on).
fn read_text(path: &Path) -> Result<String, ModalFileError> {
    let io = |source| ModalFileError::Io {
        path: path.to_path_buf(),
        action: "reading",
        source,
    };
    if !std::fs::metadata(path).map_err(io)?.is_file() {
        return Err(ModalFileError::NotAFile {
            path: path.to_path_buf(),
        });
    }
    std::fs::read_to_string(path).map_err(io)
}

/// Reads the modal file `path` (any form), converts a node table with `reduction`, and
/// checks the result as the appendage `appendage` ([`check`]). This is the one call a
/// spacecraft description needs for a `modal` appendage.
///
/// # Errors
/// Every error of reading, parsing and checking, naming the file (and line, field) or the
/// appendage.
pub fn load_with(
    path: &Path,
    appendage: &str,
    reduction: Reduction,
) -> Result<LoadedAppendage, ModalFileError> {
    let text = read_text(path)?;
    let (format, data) = parse(&text, &path.display().to_string(), reduction)?;
    let sum_rules = check(&data, appendage)?;
    Ok(LoadedAppendage {
        data,
        format,
        sum_rules,
    })
}

/// [`load_with`] with the shapes of a node table used as given (no mass normalisation):
/// the checked modal data of the appendage `appendage` from the file `path`.
///
/// # Errors
/// As [`load_with`].
pub fn load(path: &Path, appendage: &str) -> Result<ModalData, ModalFileError> {
    load_with(path, appendage, Reduction::default()).map(|l| l.data)
}

/// The form [`to_text`] and [`write()`] write modal data in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WriteFormat {
    /// JSON document, schema `nutate/modal/1`.
    Json,
    /// Modal CSV.
    Csv,
}

/// The text of `data` as a modal file in `format`; reading it back gives `data` bit for
/// bit.
///
/// # Errors
/// [`ModalFileError::Invalid`] for data that fail validation.
pub fn to_text(
    data: &ModalData,
    appendage: &str,
    format: WriteFormat,
) -> Result<String, ModalFileError> {
    match format {
        WriteFormat::Json => crate::json::to_json(data, appendage),
        WriteFormat::Csv => crate::modal_csv::to_csv(data, appendage),
    }
}

/// Writes `data` to `path` as a modal file in `format` ([`to_text`]).
///
/// # Errors
/// [`ModalFileError::Invalid`] for invalid data, [`ModalFileError::Io`] when writing fails.
pub fn write(
    path: &Path,
    data: &ModalData,
    appendage: &str,
    format: WriteFormat,
) -> Result<(), ModalFileError> {
    let text = to_text(data, appendage, format)?;
    std::fs::write(path, text).map_err(|source| ModalFileError::Io {
        path: path.to_path_buf(),
        action: "writing",
        source,
    })
}
