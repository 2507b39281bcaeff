//! Reading records: one rotation per line, numbers separated by spaces and/or commas.

use crate::repr::{FieldError, ReadOptions, Repr, Rot};
use std::fmt;

/// A bad record: where it is and what is wrong.
#[derive(Debug, PartialEq)]
pub struct RecordError {
    /// 1-based line number (0 for the command line).
    pub line: usize,
    /// 1-based field index with its name, if one field is to blame.
    pub field: Option<(usize, &'static str)>,
    pub message: String,
}

impl fmt::Display for RecordError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            f.write_str("command line")?;
        } else {
            write!(f, "line {}", self.line)?;
        }
        if let Some((i, name)) = self.field {
            write!(f, ", field {i} ({name})")?;
        }
        write!(f, ": {}", self.message)
    }
}

/// The numbers of a line, or `None` for a line to skip (blank, or starting with `#`).
pub fn tokens(line: &str) -> Option<impl Iterator<Item = &str>> {
    let t = line.trim_start();
    if t.is_empty() || t.starts_with('#') {
        return None;
    }
    Some(
        line.split(|c: char| c == ',' || c.is_ascii_whitespace())
            .filter(|s| !s.is_empty()),
    )
}

/// Parses one record of `repr` from its tokens; `line` is only for messages.
pub fn parse_record<'a>(
    repr: Repr,
    line: usize,
    toks: impl Iterator<Item = &'a str>,
    opts: ReadOptions,
    buf: &mut Vec<f64>,
) -> Result<Rot, RecordError> {
    let fields = repr.fields();
    read_numbers(&repr, fields, line, toks, buf)?;
    Rot::from_numbers(repr, buf, opts)
        .map_err(|FieldError { field, message }| record_error(line, fields, field, message))
}

/// The error of a record with the given fields, naming field `field` (1-based) if given.
pub fn record_error(
    line: usize,
    fields: &'static [&'static str],
    field: Option<usize>,
    message: String,
) -> RecordError {
    RecordError {
        line,
        field: field.map(|i| (i, fields.get(i - 1).copied().unwrap_or("extra"))),
        message,
    }
}

/// Reads exactly `fields.len()` finite numbers from the tokens into `buf`; `name` (the record's
/// kind) and `line` are only for messages.
pub fn read_numbers<'a>(
    name: &dyn fmt::Display,
    fields: &'static [&'static str],
    line: usize,
    toks: impl Iterator<Item = &'a str>,
    buf: &mut Vec<f64>,
) -> Result<(), RecordError> {
    let err = |field: Option<usize>, message: String| record_error(line, fields, field, message);
    buf.clear();
    for (i, tok) in toks.enumerate() {
        if i >= fields.len() {
            // Count the rest for the message.
            return Err(err(
                None,
                format!(
                    "{name} needs {} numbers, got more ({} or more)",
                    fields.len(),
                    i + 1
                ),
            ));
        }
        let x: f64 = tok
            .parse()
            .map_err(|_| err(Some(i + 1), format!("'{tok}' is not a number")))?;
        if !x.is_finite() {
            return Err(err(Some(i + 1), format!("'{tok}' is not finite")));
        }
        buf.push(x);
    }
    if buf.len() != fields.len() {
        return Err(err(
            None,
            format!(
                "{name} needs {} numbers ({}), got {}",
                fields.len(),
                fields.join(" "),
                buf.len()
            ),
        ));
    }
    Ok(())
}
