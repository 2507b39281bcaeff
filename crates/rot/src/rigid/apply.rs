//! `rot rigid apply`: displace points (or free vectors) read from stdin by one displacement.

use super::{InputArgs, finite, parse_displacement, record_message, stdout};
use crate::output::{self, Format, Group};
use crate::records::{read_numbers, tokens};
use clap::Args;
use rotkit::Vector3;
use std::io::{self, Write};
use std::process::ExitCode;

#[derive(Args)]
#[command(after_long_help = APPLY_HELP)]
pub(super) struct ApplyArgs {
    #[command(flatten)]
    input: InputArgs,
    /// Treat the input as free vectors (directions, differences of points, velocities):
    /// rotated, not translated.
    #[arg(long)]
    vectors: bool,
    /// Apply the inverse displacement (with the displacement ^B_A D: coordinates in B to
    /// coordinates in A).
    #[arg(long)]
    inverse: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// The displacement, in the --from form (required).
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true, required = true)]
    numbers: Vec<String>,
}

const APPLY_HELP: &str = "\
The displacement is given on the command line, in the --from form (default pose: w x y z tx ty
tz; the forms are listed by `rot rigid --help`). Points are read from stdin, one `x y z` per line
(spaces and/or commas; blank and '#' lines skipped), and written as `x' y' z'` with
p' = R p + t (a point) or R p (--vectors).

Frames: the pose of frame A written in frame B is the displacement ^B_A D, which transforms
coordinates from A to B: ^B p = ^B_A D ^A p; --inverse goes from B to A, p = R^T (p' - t).

Errors as for `rot rigid convert`: a bad point is reported with its line and field, output stops
before it, exit status 2.

Examples:
  echo 1 0 0 | rot rigid apply --from pose 0 0 0 1 0 0 5
  rot rigid apply --from screw --degrees 0 0 1 1 0 0 90 0.5 < points.txt
  rot rigid apply --from matrix 0 -1 0 1 1 0 0 2 0 0 1 3 0 0 0 1 --inverse < points.txt
  rot rigid apply --from twist 0 0 1 1 0 0 --vectors --format json < directions.txt";

pub(super) fn run(a: ApplyArgs) -> io::Result<ExitCode> {
    let joined = a.numbers.join(" ");
    let toks = tokens(&joined).into_iter().flatten();
    let mut buf = Vec::new();
    let d = match parse_displacement(a.input, 0, toks, &mut buf) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("rot: {e}");
            return Ok(ExitCode::from(2));
        }
    };
    const POINT: &[&str] = &["x", "y", "z"];
    let name = if a.vectors { "vector" } else { "point" };
    let groups = [Group::new(name, POINT)];
    let mut out = stdout();
    if a.format == Format::Csv {
        writeln!(out, "{}", output::csv_header(&groups))?;
    }
    let mut ryu = ryu::Buffer::new();
    let bad = crate::records::each_stdin_record(|line, toks, writing| {
        if let Err(e) = read_numbers(&name, POINT, line, toks, &mut buf) {
            return Ok(Err(e));
        }
        let p = Vector3::new(buf[0], buf[1], buf[2]);
        // The inverse applied directly (R^T (p - t)), not through an inverted displacement.
        let q = match (a.vectors, a.inverse) {
            (false, false) => d.transform_point(p),
            (true, false) => d.transform_vector(p),
            (false, true) => d.inverse_transform_point(p),
            (true, true) => d.inverse_transform_vector(p),
        };
        let mut v = q.to_array();
        if let Err(message) = finite(&mut v) {
            return Ok(Err(record_message(line, message)));
        }
        if writing {
            output::write_record(&mut out, a.format, &groups, &v, &mut ryu)?;
        }
        Ok(Ok(()))
    })?;
    out.flush()?;
    Ok(crate::records::finish(
        bad,
        "output stops before the first bad record",
    ))
}
