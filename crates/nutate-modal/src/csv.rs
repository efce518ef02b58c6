//! The CSV dialect shared by the modal CSV and the node table: comma-separated fields
//! (double quotes around a field that holds a comma, `""` for a quote inside one), `#`
//! comment lines, blank lines and trailing empty cells (a spreadsheet's padding) ignored,
//! and sections opened by a line `[name]` whose next line is the section's header.

use crate::error::{ModalFileError, csv_error};

/// One data line: its 1-based line number and its fields.
#[derive(Debug, Clone)]
pub(crate) struct Record {
    pub line: usize,
    pub fields: Vec<String>,
}

/// One `[name]` section: its header and data lines.
#[derive(Debug, Clone)]
pub(crate) struct Section {
    pub name: String,
    pub line: usize,
    pub header: Record,
    pub rows: Vec<Record>,
}

impl Section {
    /// Refuses a header other than `expected` (exact, case-sensitive: the header states the
    /// units of the columns).
    pub fn expect_header(&self, origin: &str, expected: &[&str]) -> Result<(), ModalFileError> {
        if self
            .header
            .fields
            .iter()
            .map(String::as_str)
            .eq(expected.iter().copied())
        {
            return Ok(());
        }
        Err(csv_error(
            origin,
            self.header.line,
            &format!("[{}] header", self.name),
            &self.header.fields.join(","),
            format!("expected {}", expected.join(",")),
        ))
    }
}

/// The fields of one line.
fn split(line: &str, origin: &str, number: usize) -> Result<Vec<String>, ModalFileError> {
    let mut fields = Vec::new();
    let mut chars = line.chars().peekable();
    loop {
        let mut field = String::new();
        while chars.peek().is_some_and(|c| *c == ' ' || *c == '\t') {
            chars.next();
        }
        if chars.peek() == Some(&'"') {
            chars.next();
            loop {
                match chars.next() {
                    Some('"') if chars.peek() == Some(&'"') => {
                        chars.next();
                        field.push('"');
                    }
                    Some('"') => break,
                    Some(c) => field.push(c),
                    None => {
                        return Err(csv_error(
                            origin,
                            number,
                            "quoted field",
                            &field,
                            "no closing double quote on this line",
                        ));
                    }
                }
            }
            while chars.peek().is_some_and(|c| *c == ' ' || *c == '\t') {
                chars.next();
            }
            match chars.next() {
                None => {
                    fields.push(field);
                    return Ok(fields);
                }
                Some(',') => fields.push(field),
                Some(c) => {
                    return Err(csv_error(
                        origin,
                        number,
                        "quoted field",
                        &format!("{field}\"{c}"),
                        "text after the closing double quote",
                    ));
                }
            }
        } else {
            loop {
                match chars.next() {
                    None => {
                        fields.push(field.trim().to_string());
                        return Ok(fields);
                    }
                    Some(',') => break,
                    Some(c) => field.push(c),
                }
            }
            fields.push(field.trim().to_string());
        }
    }
}

/// The sections of `text`, in order; a data line before the first section marker is an
/// error, and so is a section without header.
pub(crate) fn sections(text: &str, origin: &str) -> Result<Vec<Section>, ModalFileError> {
    let mut out: Vec<Section> = Vec::new();
    let mut open: Option<(String, usize)> = None;
    let no_header =
        |name: &str, at: usize| csv_error(origin, at, "section", name, "has no header line");
    for (i, raw) in text.lines().enumerate() {
        let number = i + 1;
        let line = raw.trim().trim_start_matches('\u{feff}');
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let mut fields = split(line, origin, number)?;
        while fields.last().is_some_and(String::is_empty) {
            fields.pop();
        }
        if fields.is_empty() {
            continue;
        }
        if fields.len() == 1 && fields[0].starts_with('[') && fields[0].ends_with(']') {
            if let Some((name, at)) = open.take() {
                return Err(no_header(&name, at));
            }
            let name = fields[0][1..fields[0].len() - 1].trim().to_string();
            if out.iter().any(|s| s.name == name) {
                return Err(csv_error(origin, number, "section", &name, "appears twice"));
            }
            open = Some((name, number));
            continue;
        }
        let record = Record {
            line: number,
            fields,
        };
        if let Some((name, at)) = open.take() {
            out.push(Section {
                name,
                line: at,
                header: record,
                rows: Vec::new(),
            });
        } else if let Some(s) = out.last_mut() {
            s.rows.push(record);
        } else {
            return Err(csv_error(
                origin,
                number,
                "line",
                line,
                "data before the first [section] marker",
            ));
        }
    }
    if let Some((name, at)) = open {
        return Err(no_header(&name, at));
    }
    Ok(out)
}

/// The section called `name`, if any.
pub(crate) fn find<'a>(sections: &'a [Section], name: &str) -> Option<&'a Section> {
    sections.iter().find(|s| s.name == name)
}

/// The section called `name`, or an error naming it.
pub(crate) fn require<'a>(
    sections: &'a [Section],
    name: &str,
    origin: &str,
) -> Result<&'a Section, ModalFileError> {
    find(sections, name).ok_or_else(|| {
        csv_error(
            origin,
            0,
            "section",
            &format!("[{name}]"),
            "missing from the file",
        )
    })
}

/// Refuses sections other than `known`.
pub(crate) fn only(
    sections: &[Section],
    known: &[&str],
    origin: &str,
) -> Result<(), ModalFileError> {
    match sections.iter().find(|s| !known.contains(&s.name.as_str())) {
        None => Ok(()),
        Some(s) => Err(csv_error(
            origin,
            s.line,
            "section",
            &s.name,
            format!("unknown section (this file type has {})", known.join(", ")),
        )),
    }
}

impl Record {
    /// Refuses a line without exactly `n` fields.
    pub fn expect_len(&self, origin: &str, n: usize) -> Result<(), ModalFileError> {
        if self.fields.len() == n {
            return Ok(());
        }
        Err(csv_error(
            origin,
            self.line,
            "line",
            &self.fields.join(","),
            format!("has {} fields, expected {n}", self.fields.len()),
        ))
    }

    /// Field `i` as a finite number; `column` names it in the error.
    pub fn number(&self, origin: &str, i: usize, column: &str) -> Result<f64, ModalFileError> {
        let text = self.fields.get(i).map_or("", String::as_str);
        match text.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(_) => Err(csv_error(
                origin,
                self.line,
                column,
                text,
                "must be a finite number",
            )),
            Err(_) => Err(csv_error(origin, self.line, column, text, "not a number")),
        }
    }
}

/// `x` as CSV text that parses back to the same bits (Rust's shortest round-trip decimal).
pub(crate) fn num(x: f64) -> String {
    format!("{x:?}")
}

/// `s` as one CSV field (quoted when it holds a comma, a quote or edge spaces).
pub(crate) fn text_field(s: &str) -> String {
    if s.contains([',', '"']) || s.trim() != s || s.starts_with('#') || s.starts_with('[') {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_fields_keep_commas_and_quotes() {
        let f = split(r#"a, "b,c" ,"d""e",  f "#, "t", 1).unwrap();
        assert_eq!(f, ["a", "b,c", "d\"e", "f"]);
        assert!(split(r#""open"#, "t", 3).is_err());
        assert!(split(r#""a"b"#, "t", 3).is_err());
    }

    #[test]
    fn sections_skip_comments_blank_lines_and_padding() {
        let s = sections("# c\n[a]\nx,y,,\n1,2\n,,\n[b]\nz\n", "t").unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!(s[0].header.fields, ["x", "y"]);
        assert_eq!(s[0].rows[0].line, 4);
        assert!(s[1].rows.is_empty());
        assert!(sections("1,2\n", "t").is_err());
        assert!(sections("[a]\n", "t").is_err());
        assert!(sections("[a]\nx\n[a]\nx\n", "t").is_err());
    }

    #[test]
    fn numbers_round_trip_and_non_finite_is_refused() {
        for x in [0.1, -0.0, 1e-300, f64::MAX, 2.0_f64.sqrt()] {
            assert_eq!(num(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
        }
        let r = Record {
            line: 7,
            fields: vec!["NaN".into(), "x".into()],
        };
        assert!(r.number("t", 0, "a").is_err());
        assert!(
            r.number("t", 1, "a")
                .unwrap_err()
                .to_string()
                .contains("line 7")
        );
    }
}
