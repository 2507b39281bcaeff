//! `rot apply`: rotate points (or free vectors) read from stdin by one rotation given on the
//! command line. Same input, output, degree, format and error rules as `rot convert`.

use crate::output::{self, Format, Group};
use crate::parse_from;
use crate::records::{self, RecordError, parse_record, read_numbers, tokens};
use crate::repr::{AxesArg, ReadOptions, Repr};
use clap::Args;
use rotkit::Vector3;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

/// `rot apply`.
#[derive(Args)]
#[command(after_long_help = APPLY_HELP)]
pub struct ApplyArgs {
    /// The rotation's representation, as for `rot convert --from`.
    #[arg(long, value_name = "REPR", value_parser = parse_from)]
    from: Repr,
    /// Angles in degrees (the rotation's; points have none).
    #[arg(long)]
    degrees: bool,
    /// Accept any matrix with positive determinant and use its nearest rotation.
    #[arg(long)]
    orthonormalize: bool,
    #[command(flatten)]
    axes: AxesArg,
    /// The input is free vectors (directions, differences of points) rather than points. A
    /// rotation moves both alike; only the output's name (JSON key, CSV columns) changes.
    #[arg(long)]
    vectors: bool,
    /// Apply the inverse rotation (with the rotation ^B_A R: coordinates in B to coordinates in
    /// A).
    #[arg(long)]
    inverse: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// The rotation, in the --from representation (required).
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true, required = true)]
    numbers: Vec<String>,
}

const APPLY_HELP: &str = "\
The rotation is given on the command line, in the --from representation. Points are read from
stdin, one `x y z` per line (spaces and/or commas; blank and '#' lines skipped), and written as
`x' y' z'` with x' = R x (the rotation is active: it moves points).

Frames: the rotation ^B_A R (frame B rotated onto frame A) transforms coordinates from A to B:
^B x = ^B_A R ^A x; --inverse goes from B to A. The lecture's example, the matrix
1 0 0 0 0 -1 0 1 0, sends y to z.

Errors as for `rot convert`: a bad point is reported with its line and field, output stops
before it, and the exit status is 2; every bad point is reported.

Examples:
  rot apply --from axis-angle --degrees 0 0 1 90 < points.txt
  rot apply --from matrix 1 0 0 0 0 -1 0 1 0 --inverse < points.txt
  rot apply --from quat 0.5 0.5 0.5 0.5 --vectors --format json < directions.txt";

/// Runs `rot apply`.
pub fn run(a: ApplyArgs) -> io::Result<ExitCode> {
    let mut from = [a.from];
    if let Err(e) = a.axes.fill(&mut from) {
        return Ok(records::fail(e));
    }
    let opts = ReadOptions {
        degrees: a.degrees,
        orthonormalize: a.orthonormalize,
    };
    let joined = a.numbers.join(" ");
    let toks = tokens(&joined).into_iter().flatten();
    let mut buf = Vec::new();
    let rot = match parse_record(from[0], 0, toks, opts, &mut buf) {
        Ok(r) => r,
        Err(e) => return Ok(records::fail(e)),
    };
    let rot = if a.inverse { rot.inverse() } else { rot };
    const POINT: &[&str] = &["x", "y", "z"];
    let name = if a.vectors { "vector" } else { "point" };
    let groups = [Group::new(name, POINT)];
    let mut out = BufWriter::with_capacity(1 << 16, io::stdout().lock());
    if a.format == Format::Csv {
        writeln!(out, "{}", output::csv_header(&groups))?;
    }
    let mut ryu = ryu::Buffer::new();
    let bad = records::each_stdin_record(|line, toks, writing| {
        if let Err(e) = read_numbers(&name, POINT, line, toks, &mut buf) {
            return Ok(Err(e));
        }
        let p = rot.rotate(Vector3::new(buf[0], buf[1], buf[2]));
        // -0 reads as a sign error; adding 0 makes it 0.
        let v = p.to_array().map(|x| x + 0.0);
        if let Err(e) = output::check_finite(&groups, &v) {
            return Ok(Err(RecordError {
                line,
                field: None,
                message: e.to_string(),
            }));
        }
        if writing {
            output::write_record(&mut out, a.format, &groups, &v, &mut ryu)?;
        }
        Ok(Ok(()))
    })?;
    out.flush()?;
    Ok(records::finish(
        bad,
        "output stops before the first bad record",
    ))
}
