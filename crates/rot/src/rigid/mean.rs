//! `rot rigid mean`: the average of displacements: the bi-invariant mean (the exponential
//! barycenter) or the decoupled mean (rotations and translations averaged apart).

use super::{InputArgs, ToRepr, Writer, expand, parse_displacement, parse_to, stdout};
use crate::output::Format;
use crate::records::{RecordError, fail, number, read_records, report};
use clap::Args;
use rotkit::rigid::mean::{bi_invariant_mean, decoupled_mean};
use std::io::{self, Write};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args)]
#[command(after_long_help = MEAN_HELP)]
pub(super) struct MeanArgs {
    #[command(flatten)]
    input: InputArgs,
    /// File of weights, one non-negative number per line, one per displacement.
    #[arg(long, value_name = "FILE")]
    weights: Option<PathBuf>,
    /// The decoupled mean: the rotations' chordal mean and the translations' weighted mean, apart
    /// (instead of the bi-invariant mean).
    #[arg(long)]
    decoupled: bool,
    /// Output forms, comma-separated; `all` for pose,matrix,twist,screw,dual-quat.
    #[arg(long, value_name = "REPR[,REPR...]", value_delimiter = ',', default_value = "pose", value_parser = parse_to)]
    to: Vec<ToRepr>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

const MEAN_HELP: &str = "\
Displacements: one per line on stdin in the --from form (blank and '#' lines skipped). Weights
(optional): a file with one non-negative number per line, as many as displacements. Prints one
line: the mean.

  bi-invariant (the default)  the exponential barycenter M: the weighted sum of log(M^-1 D_i)
                              is zero; unchanged by moving every D_i by the same displacement
                              on either side (a change of world or of body frame)
  --decoupled                 the rotations' chordal mean and the translations' weighted mean,
                              computed apart (depends on the choice of the origin)

Errors: every bad record is reported with its line and field, exit status 2, nothing is printed.

Example:
  printf '1 0 0 0 0 0 0\\n0.7071067811865476 0 0 0.7071067811865476 2 0 0\\n' | rot rigid mean --to pose,screw";

pub(super) fn run(a: MeanArgs) -> io::Result<ExitCode> {
    let mut buf = Vec::new();
    let input = a.input;
    let ds = match read_records(None, |line, toks| {
        parse_displacement(input, line, toks.into_iter(), &mut buf)
    })? {
        Ok(d) => d.into_iter().map(|(_, d)| d).collect::<Vec<_>>(),
        Err(bad) => return Ok(report(&bad, "displacements", "nothing was written")),
    };
    let weights = match &a.weights {
        None => None,
        Some(p) => match read_records(Some(p), |line, toks| {
            if toks.len() != 1 {
                return Err(RecordError {
                    line,
                    field: None,
                    message: format!("a weight is one number, got {}", toks.len()),
                });
            }
            let w = number(line, 1, "weight", toks.first().copied())?;
            // Checked here so that the message names the line (the library's, an index).
            if w < 0.0 {
                return Err(RecordError {
                    line,
                    field: Some((1, "weight")),
                    message: format!("weight {w} is negative: weights must be non-negative"),
                });
            }
            Ok(w)
        })? {
            Ok(w) => Some(w.into_iter().map(|(_, w)| w).collect::<Vec<f64>>()),
            Err(bad) => return Ok(report(&bad, "weights", "nothing was written")),
        },
    };
    if let Some(w) = &weights {
        if w.len() != ds.len() {
            return Ok(fail(format!(
                "--weights: {} weight(s) for {} displacement(s): give one weight per displacement",
                w.len(),
                ds.len()
            )));
        }
    }
    let mean = if a.decoupled {
        decoupled_mean(&ds, weights.as_deref())
    } else {
        bi_invariant_mean(&ds, weights.as_deref())
    };
    let m = match mean {
        Ok(m) => m,
        Err(e) => return Ok(fail(e)),
    };
    let mut w = Writer::new(expand(&a.to), a.format, input.degrees);
    let mut out = stdout();
    if let Err(message) = w.prepare(&m) {
        return Ok(fail(format!("the mean: {message}")));
    }
    w.header(&mut out)?;
    w.write(&mut out)?;
    out.flush()?;
    Ok(ExitCode::SUCCESS)
}
