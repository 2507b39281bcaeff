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
#[inline]
pub fn write_number(w: &mut impl Write, buf: &mut ryu::Buffer, x: f64) -> io::Result<()> {
    // ryu prints integers as "1.0"; trim to "1" for readability (still exact).
    let s = buf.format_finite(x);
    let s = s.strip_suffix(".0").unwrap_or(s);
    w.write_all(s.as_bytes())
}

/// The CSV header for the requested representations, e.g. `quat_w,quat_x,...`.
pub fn csv_header(reprs: &[Repr], degrees: bool) -> String {
    let mut cols = Vec::new();
    for r in reprs {
        for (i, f) in r.fields().iter().enumerate() {
            let unit = if degrees && r.is_angle(i) { "_deg" } else { "" };
            cols.push(format!("{}_{f}{unit}", r.name().replace(['-', ':'], "_")));
        }
    }
    cols.join(",")
}

/// Writes one record: `values` holds the numbers of `reprs` concatenated.
pub fn write_record(
    w: &mut impl Write,
    format: Format,
    reprs: &[Repr],
    values: &[f64],
    buf: &mut ryu::Buffer,
) -> io::Result<()> {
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
            for (k, r) in reprs.iter().enumerate() {
                if k > 0 {
                    w.write_all(b",")?;
                }
                write!(w, "\"{}\":[", r.name())?;
                for (i, &x) in values[at..at + r.len()].iter().enumerate() {
                    if i > 0 {
                        w.write_all(b",")?;
                    }
                    write_number(w, buf, x)?;
                }
                w.write_all(b"]")?;
                at += r.len();
            }
            w.write_all(b"}")?;
        }
    }
    w.write_all(b"\n")
}
