//! `rot rigid align`: the rigid displacement (or similarity, with --scale) that best maps one
//! point set onto another, from point pairs.

use super::{ToRepr, Writer, expand, parse_to, stdout};
use crate::output::{Format, Group};
use crate::records::{RecordError, fail, number, read_records, report};
use clap::Args;
use rotkit::Vector3;
use rotkit::uses::register::{register_rigid, register_similarity};
use std::io::{self, Write};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args)]
#[command(after_long_help = ALIGN_HELP)]
pub(super) struct AlignArgs {
    /// File of point pairs (default: stdin).
    #[arg(long, value_name = "FILE")]
    pairs: Option<PathBuf>,
    /// Fit a similarity (rotation, translation and a uniform scale: Umeyama) instead of a
    /// rigid displacement.
    #[arg(long)]
    scale: bool,
    /// Output forms of the displacement, comma-separated; `all` for
    /// pose,matrix,twist,screw,dual-quat.
    #[arg(long, value_name = "REPR[,REPR...]", value_delimiter = ',', default_value = "pose", value_parser = parse_to)]
    to: Vec<ToRepr>,
    /// Angles in degrees on output (the twist's wx wy wz, the screw's angle).
    #[arg(long)]
    degrees: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

const ALIGN_HELP: &str = "\
Point pairs: one per line, `fx fy fz tx ty tz` (a point of the set to move, then the point it
should land on) and optionally a weight `w` (non-negative) as a 7th number: every line has a
weight or none does. Blank and '#' lines skipped.

With p_i = (fx, fy, fz) and q_i = (tx, ty, tz), finds the displacement D (rotation R,
translation t) that minimises sum w_i |q_i - (R p_i + t)|^2 (Kabsch), or with --scale the
similarity q_i ~ s R p_i + t (Umeyama); R is always a proper rotation. Prints one
line: D in the --to forms, then with --scale the scale s, then the residual rssd (the square
root of the weighted sum of squared distances).

Errors: every bad line is reported with its line and field, exit status 2, nothing is printed;
fewer than 3 pairs, weights summing to zero, or (with --scale) a set with no spread are errors
that say why. Points all on one line leave the turn about it free: a note on stderr says so,
and the smallest rotation that fits is printed.

Example:
  printf '0 0 0 1 2 3\\n1 0 0 1 3 3\\n0 1 0 0 2 3\\n0 0 1 1 2 4\\n' | rot rigid align --to pose,screw";

const FIELDS: [&str; 7] = ["fx", "fy", "fz", "tx", "ty", "tz", "w"];

pub(super) fn run(a: AlignArgs) -> io::Result<ExitCode> {
    let pairs = match read_records(a.pairs.as_ref(), |line, toks| {
        if toks.len() != 6 && toks.len() != 7 {
            return Err(RecordError {
                line,
                field: None,
                message: format!(
                    "a point pair is 6 numbers (fx fy fz tx ty tz) or 7 with a weight, got {}",
                    toks.len()
                ),
            });
        }
        let mut v = [0.0; 7];
        for (k, tok) in toks.iter().enumerate() {
            v[k] = number(line, k + 1, FIELDS[k], Some(tok))?;
        }
        if toks.len() == 7 && v[6] < 0.0 {
            return Err(RecordError {
                line,
                field: Some((7, "w")),
                message: format!("weight {} is negative: weights must be non-negative", v[6]),
            });
        }
        Ok((v, toks.len() == 7))
    })? {
        Ok(p) => p,
        Err(bad) => return Ok(report(&bad, "point pairs", "nothing was written")),
    };
    let weighted = pairs.first().is_some_and(|(_, (_, w))| *w);
    if let Some((line, _)) = pairs.iter().find(|(_, (_, w))| *w != weighted) {
        let first = pairs[0].0;
        return Ok(report(
            &[RecordError {
                line: *line,
                field: None,
                message: format!(
                    "{} but line {first} {}: give a weight on every line or on none",
                    if weighted {
                        "has no weight"
                    } else {
                        "has a weight"
                    },
                    if weighted { "has one" } else { "has none" }
                ),
            }],
            "point pairs",
            "nothing was written",
        ));
    }
    let from: Vec<Vector3> = pairs
        .iter()
        .map(|(_, (v, _))| Vector3::new(v[0], v[1], v[2]))
        .collect();
    let to: Vec<Vector3> = pairs
        .iter()
        .map(|(_, (v, _))| Vector3::new(v[3], v[4], v[5]))
        .collect();
    let weights: Option<Vec<f64>> =
        weighted.then(|| pairs.iter().map(|(_, (v, _))| v[6]).collect());
    let fit = if a.scale {
        register_similarity(&from, &to, weights.as_deref())
    } else {
        register_rigid(&from, &to, weights.as_deref())
    };
    let fit = match fit {
        Ok(f) => f,
        Err(e) => return Ok(fail(format!("point pairs: {e}"))),
    };
    let trail: &[&str] = if a.scale {
        &["scale", "rssd"]
    } else {
        &["rssd"]
    };
    let trail = trail.iter().map(|n| Group::new(*n, &[n])).collect();
    let mut w = Writer::with_values(&[], expand(&a.to), trail, a.format, a.degrees);
    let values: Vec<f64> = if a.scale {
        vec![fit.scale, fit.rssd]
    } else {
        vec![fit.rssd]
    };
    if let Err(message) = w.prepare_with(&[], &fit.displacement, &values) {
        return Ok(fail(format!("the fit: {message}")));
    }
    if !fit.determined {
        eprintln!(
            "rot: the rotation is not determined: the points of a set lie on one line (or at \
             one point), so any turn about it fits as well; printed is the smallest rotation \
             that lines up the heaviest point's direction"
        );
    }
    let mut out = stdout();
    w.header(&mut out)?;
    w.write(&mut out)?;
    out.flush()?;
    Ok(ExitCode::SUCCESS)
}
