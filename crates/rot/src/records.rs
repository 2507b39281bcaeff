//! Reading records: one rotation per line, numbers separated by spaces and/or commas.

use crate::repr::{FieldError, ReadOptions, Repr, Rot};
use std::fmt;
use std::fs::File;
use std::io::{self, BufRead, BufReader};
use std::path::PathBuf;
use std::process::ExitCode;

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
            .map_err(|_| err(Some(i + 1), format!("'{}' is not a number", shown(tok))))?;
        if !x.is_finite() {
            return Err(err(Some(i + 1), format!("'{}' is not finite", shown(tok))));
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

/// Good records with their line numbers, or every bad record.
pub type Records<R> = Result<Vec<(usize, R)>, Vec<RecordError>>;

/// Every record of a file (or stdin), one per line, through `parse`; all bad records are
/// collected so that one run reports them all (the rule of the commands that read everything
/// before writing anything).
pub fn read_records<R>(
    path: Option<&PathBuf>,
    mut parse: impl FnMut(usize, Vec<&str>) -> Result<R, RecordError>,
) -> io::Result<Records<R>> {
    let reader: Box<dyn BufRead> = match path {
        Some(p) => Box::new(BufReader::new(File::open(p).map_err(|e| {
            io::Error::new(e.kind(), format!("cannot open {}: {e}", p.display()))
        })?)),
        None => Box::new(io::stdin().lock()),
    };
    let mut good = Vec::new();
    let mut bad = Vec::new();
    for (i, line) in reader.lines().enumerate() {
        let line = match line {
            Ok(l) => l,
            Err(e) if e.kind() == io::ErrorKind::InvalidData => {
                bad.push(RecordError {
                    line: i + 1,
                    field: None,
                    message: "not valid UTF-8".into(),
                });
                continue;
            }
            Err(e) => return Err(e),
        };
        let Some(toks) = tokens(&line) else { continue };
        match parse(i + 1, toks.collect()) {
            Ok(r) => good.push((i + 1, r)),
            Err(e) => bad.push(e),
        }
    }
    Ok(if bad.is_empty() { Ok(good) } else { Err(bad) })
}

/// One plain number field (a time, a weight, a rate component): present, a number, finite.
pub fn number(
    line: usize,
    field: usize,
    name: &'static str,
    tok: Option<&str>,
) -> Result<f64, RecordError> {
    let err = |message: String| RecordError {
        line,
        field: Some((field, name)),
        message,
    };
    let tok = tok.ok_or_else(|| err(format!("missing {name}")))?;
    let x: f64 = tok
        .parse()
        .map_err(|_| err(format!("'{}' is not a number", shown(tok))))?;
    if !x.is_finite() {
        return Err(err(format!("'{}' is not finite", shown(tok))));
    }
    Ok(x)
}

/// Reports bad records on stderr (the first 20 in full) and gives exit status 2.
pub fn report(bad: &[RecordError], what: &str, consequence: &str) -> ExitCode {
    for e in bad.iter().take(MAX_REPORTED) {
        eprintln!("rot: {e}");
    }
    if bad.len() > MAX_REPORTED {
        eprintln!(
            "rot: {} more bad records not shown",
            bad.len() - MAX_REPORTED
        );
    }
    eprintln!(
        "rot: {} bad record(s) in the {what}; {consequence}",
        bad.len()
    );
    ExitCode::from(2)
}

/// A usage or data error that is not one record's: message on stderr, exit status 2.
pub fn fail(message: impl fmt::Display) -> ExitCode {
    eprintln!("rot: {message}");
    ExitCode::from(2)
}

/// How many bad records a streaming command describes in full before it only counts them.
pub const MAX_REPORTED: usize = 20;

/// Counts one bad record and describes it on stderr (the first [`MAX_REPORTED`] in full).
pub fn report_one(bad: &mut usize, e: &RecordError) {
    *bad += 1;
    if *bad <= MAX_REPORTED {
        eprintln!("rot: {e}");
    }
}

/// Runs `f(line, tokens, writing)` on every record of stdin, reporting bad records on stderr
/// (`writing` is false once one was bad: check only). Returns the number of bad records.
pub fn each_stdin_record(
    mut f: impl FnMut(
        usize,
        &mut dyn Iterator<Item = &str>,
        bool,
    ) -> io::Result<Result<(), RecordError>>,
) -> io::Result<usize> {
    let stdin = io::stdin();
    let mut input = stdin.lock();
    let mut bytes = Vec::new();
    let mut n = 0;
    let mut bad = 0usize;
    loop {
        // One line as bytes, then checked: an invalid line is reported and consumed alone, so
        // the next line is read and the line numbers stay true.
        bytes.clear();
        if input.read_until(b'\n', &mut bytes)? == 0 {
            break;
        }
        n += 1;
        let Ok(line) = std::str::from_utf8(&bytes) else {
            report_one(
                &mut bad,
                &RecordError {
                    line: n,
                    field: None,
                    message: "not valid UTF-8".into(),
                },
            );
            continue;
        };
        let Some(mut toks) = tokens(line) else {
            continue;
        };
        if let Err(e) = f(n, &mut toks, bad == 0)? {
            report_one(&mut bad, &e);
        }
    }
    Ok(bad)
}

/// The exit status and closing messages after `bad` bad records.
pub fn finish(bad: usize, stopped: &str) -> ExitCode {
    if bad > MAX_REPORTED {
        eprintln!(
            "rot: {} more bad records not shown ({bad} in all)",
            bad - MAX_REPORTED
        );
    }
    if bad > 0 {
        eprintln!("rot: {stopped}; {bad} bad record(s)");
        return ExitCode::from(2);
    }
    ExitCode::SUCCESS
}

/// Checks that the times of timed records increase strictly. `lines` are the records' input
/// lines (comments and blank lines counted), `times` their times (field 1); the error names the
/// line of the first time that is not after the one before it.
pub fn check_increasing(lines: &[usize], times: &[f64]) -> Result<(), RecordError> {
    for k in 1..times.len().min(lines.len()) {
        if times[k] <= times[k - 1] {
            let how = if times[k] == times[k - 1] {
                "repeats"
            } else {
                "comes before"
            };
            return Err(RecordError {
                line: lines[k],
                field: Some((1, "time")),
                message: format!(
                    "time {} {how} the time {} of line {}: times must increase strictly",
                    num_text(times[k]),
                    num_text(times[k - 1]),
                    lines[k - 1]
                ),
            });
        }
    }
    Ok(())
}

/// A token as shown in a message: long tokens are cut (a megabyte of garbage is not echoed) and
/// control characters escaped.
pub fn shown(tok: &str) -> String {
    const MAX: usize = 40;
    let mut s: String = tok.chars().take(MAX).flat_map(char::escape_debug).collect();
    let n = tok.chars().count();
    if n > MAX {
        s.push_str(&format!("... ({n} characters)"));
    }
    s
}

/// A number for a message: plain between 1e-4 and 1e6, scientific outside (a time of 1e300
/// should not print 300 zeros). Exact either way (shortest round trip).
pub fn num_text(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (1e-4..1e6).contains(&a) || !a.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}
