//! Writing records: text, CSV or JSON lines, every number in shortest round-trip form.

use crate::repr::Repr;
use clap::ValueEnum;
use std::io::{self, Write};

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Numbers separated by single spaces, one record per line.
    Text,
    /// A header row naming the columns, then one row per record.
    Csv,
    /// One JSON object per line, keyed by representation name.
    Json,
}

/// Writes `x` so that parsing it gives back exactly the same f64 (ryu: shortest round trip).
/// A NaN or infinity is refused (an [`io::ErrorKind::InvalidData`] error holding a
/// [`NotFinite`]): it is never printed as a number.
#[inline]
pub fn write_number(w: &mut impl Write, buf: &mut ryu::Buffer, x: f64) -> io::Result<()> {
    if !x.is_finite() {
        return Err(NotFinite {
            field: "number".into(),
            value: x,
            context: String::new(),
        }
        .into());
    }
    // ryu prints integers as "1.0"; trim to "1" for readability (still exact). Adding 0
    // turns -0 into 0, which reads as what it is.
    let s = buf.format_finite(x + 0.0);
    let s = s.strip_suffix(".0").unwrap_or(s);
    w.write_all(s.as_bytes())
}

/// A result that cannot be printed because one of its numbers is NaN or infinite: the output
/// stops before the record that holds it, and `rot` exits with status 2 (bad input).
#[derive(Debug, Clone, PartialEq)]
pub struct NotFinite {
    /// The output field, e.g. `quat w` or `acceleration x`.
    pub field: String,
    /// The value (NaN or an infinity).
    pub value: f64,
    /// Which record, e.g. `output record 3 (t = 0.5)`; empty when the caller names it.
    pub context: String,
}

impl std::fmt::Display for NotFinite {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if !self.context.is_empty() {
            write!(f, "{}: ", self.context)?;
        }
        let what = if self.value.is_nan() {
            "NaN (not a number)"
        } else {
            "infinite"
        };
        write!(
            f,
            "the result's {} is {what}: the computation broke down for this input (an \
             overflow, underflow or numerical failure), so the record is not printed",
            self.field
        )
    }
}

impl std::error::Error for NotFinite {}

impl From<NotFinite> for io::Error {
    fn from(e: NotFinite) -> Self {
        io::Error::new(io::ErrorKind::InvalidData, e)
    }
}

impl NotFinite {
    /// The [`NotFinite`] an I/O error carries, if it is one.
    pub fn of(e: &io::Error) -> Option<&NotFinite> {
        e.get_ref()
            .and_then(|inner| inner.downcast_ref::<NotFinite>())
    }
}

/// The first non-finite number of a record (`values` holds the numbers of `groups`
/// concatenated), named by its group and field.
pub fn check_finite(groups: &[Group], values: &[f64]) -> Result<(), NotFinite> {
    let Some(i) = values.iter().position(|v| !v.is_finite()) else {
        return Ok(());
    };
    let mut at = 0;
    let mut field = format!("number {}", i + 1);
    for g in groups {
        if i < at + g.len() {
            let f = &g.fields[i - at];
            field = if g.fields.len() == 1 && *f == g.name {
                g.name.clone()
            } else {
                format!("{} {f}", g.name)
            };
            break;
        }
        at += g.len();
    }
    Err(NotFinite {
        field,
        value: values[i],
        context: String::new(),
    })
}

/// A named group of output columns: a representation (`quat`: w x y z) or a single value (`t`).
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    /// The JSON key, and the CSV column prefix.
    pub name: String,
    /// The column names within the group.
    pub fields: Vec<String>,
}

impl Group {
    /// A group of the given name and fields.
    pub fn new(name: impl Into<String>, fields: &[&str]) -> Self {
        Self {
            name: name.into(),
            fields: fields.iter().map(|f| (*f).to_string()).collect(),
        }
    }

    /// The columns of a representation; angle fields get a `_deg` suffix under `--degrees`
    /// (a single value, `angle`, is then named `angle_deg` throughout).
    pub fn of_repr(r: Repr, degrees: bool) -> Self {
        if r == Repr::Angle {
            let name = if degrees { "angle_deg" } else { "angle" };
            return Self::new(name, &[name]);
        }
        let fields = r
            .fields()
            .iter()
            .enumerate()
            .map(|(i, f)| {
                if degrees && r.is_angle(i) {
                    format!("{f}_deg")
                } else {
                    (*f).to_string()
                }
            })
            .collect();
        Self {
            name: r.name().into_owned(),
            fields,
        }
    }

    /// How many numbers the group holds.
    pub fn len(&self) -> usize {
        self.fields.len()
    }
}

/// The CSV header, e.g. `quat_w,quat_x,...`; a single-field group is named by itself (`t`).
pub fn csv_header(groups: &[Group]) -> String {
    let mut cols = Vec::new();
    for g in groups {
        let prefix = g.name.replace(['-', ':'], "_");
        if g.fields.len() == 1 && g.fields[0] == g.name {
            cols.push(prefix);
            continue;
        }
        for f in &g.fields {
            cols.push(format!("{prefix}_{f}"));
        }
    }
    cols.join(",")
}

/// Writes one record: `values` holds the numbers of `groups` concatenated. In JSON a group
/// with one field is a number, any other an array. A record with a NaN or infinity is not
/// written at all (not even in part): the error holds a [`NotFinite`] naming the field.
pub fn write_record(
    w: &mut impl Write,
    format: Format,
    groups: &[Group],
    values: &[f64],
    buf: &mut ryu::Buffer,
) -> io::Result<()> {
    check_finite(groups, values)?;
    match format {
        Format::Text | Format::Csv => {
            let sep = if format == Format::Text { b" " } else { b"," };
            for (i, &x) in values.iter().enumerate() {
                if i > 0 {
                    w.write_all(sep)?;
                }
                write_number(w, buf, x)?;
            }
        }
        Format::Json => {
            w.write_all(b"{")?;
            let mut at = 0;
            for (k, g) in groups.iter().enumerate() {
                if k > 0 {
                    w.write_all(b",")?;
                }
                write!(w, "\"{}\":", g.name)?;
                let vals = &values[at..at + g.len()];
                if g.fields.len() == 1 && g.fields[0] == g.name {
                    write_number(w, buf, vals[0])?;
                } else {
                    w.write_all(b"[")?;
                    for (i, &x) in vals.iter().enumerate() {
                        if i > 0 {
                            w.write_all(b",")?;
                        }
                        write_number(w, buf, x)?;
                    }
                    w.write_all(b"]")?;
                }
                at += g.len();
            }
            w.write_all(b"}")?;
        }
    }
    w.write_all(b"\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_numbers_are_refused_and_named() {
        let groups = [
            Group::new("t", &["t"]),
            Group::new("quat", &["w", "x", "y", "z"]),
            Group::new("rate", &["x", "y", "z"]),
        ];
        let mut buf = ryu::Buffer::new();
        for (i, bad) in [(0, f64::NAN), (2, f64::INFINITY), (7, f64::NEG_INFINITY)] {
            let mut v = vec![0.5, 1.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0];
            v[i] = bad;
            for format in [Format::Text, Format::Csv, Format::Json] {
                let mut out = Vec::new();
                let e = write_record(&mut out, format, &groups, &v, &mut buf).unwrap_err();
                assert!(out.is_empty(), "nothing of the record is written");
                let nf = NotFinite::of(&e).expect("a NotFinite");
                let field = ["t", "", "quat x", "", "", "", "", "rate z"][i];
                assert_eq!(nf.field, field);
                assert!(nf.value.is_nan() == bad.is_nan());
            }
        }
        let mut out = Vec::new();
        assert!(write_number(&mut out, &mut buf, f64::NAN).is_err());
        assert!(write_number(&mut out, &mut buf, f64::INFINITY).is_err());
        assert!(out.is_empty());
        write_number(&mut out, &mut buf, f64::MAX).unwrap();
        assert_eq!(String::from_utf8(out).unwrap(), "1.7976931348623157e308");
    }
}
