//! `rot mean`: the average of rotations (chordal mean, geodesic mean, L1 median).

use super::common::{OutputArgs, Writer, read_all, report};
use crate::records::{RecordError, fail, number, parse_record};
use crate::repr::{ReadOptions, Repr};
use clap::{Args, ValueEnum};
use rotkit::uses::average::{chordal_mean, geodesic_mean, median};

use std::io::{self, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Averaging method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MeanMethod {
    /// Chordal L2 mean (Markley et al. 2007): closed form, the usual choice.
    Chordal,
    /// Geodesic (Karcher) L2 mean: minimises the squared rotation angles.
    Geodesic,
    /// L1 median (Weiszfeld): robust to outliers.
    Median,
}

#[derive(Args)]
#[command(after_long_help = "\
Rotations: one per line on stdin in the --from representation. Weights (optional): a file with
one non-negative number per line, as many as rotations. Prints one line: the mean.")]
pub struct MeanArgs {
    /// Representation of the input rotations.
    #[arg(long, value_name = "REPR")]
    from: Repr,
    /// Averaging method.
    #[arg(long, value_enum, default_value_t = MeanMethod::Chordal)]
    method: MeanMethod,
    /// File of weights, one per line.
    #[arg(long, value_name = "FILE")]
    weights: Option<PathBuf>,
    /// Accept any matrix with positive determinant (its nearest rotation), as in `rot convert`.
    #[arg(long)]
    orthonormalize: bool,
    #[command(flatten)]
    output: OutputArgs,
}

/// `rot mean`.
pub fn mean(a: MeanArgs) -> io::Result<ExitCode> {
    let opts = ReadOptions {
        degrees: a.output.degrees,
        orthonormalize: a.orthonormalize,
    };
    let mut buf = Vec::new();
    let rots = match read_all(None, |line, toks| {
        parse_record(a.from, line, toks.into_iter(), opts, &mut buf).map(|r| r.quaternion())
    })? {
        Ok(r) => r,
        Err(bad) => return Ok(report(&bad, "rotations")),
    };
    let weights = match &a.weights {
        None => None,
        Some(p) => match read_all(Some(p), |line, toks| {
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
            Ok(w) => Some(w),
            Err(bad) => return Ok(report(&bad, "weights")),
        },
    };
    if let Some(w) = &weights {
        if w.len() != rots.len() {
            // Counted here: the library's count error speaks of numbers.
            return Ok(fail(format!(
                "--weights: {} weight(s) for {} rotation(s): give one weight per rotation",
                w.len(),
                rots.len()
            )));
        }
    }
    let f = match a.method {
        MeanMethod::Chordal => chordal_mean,
        MeanMethod::Geodesic => geodesic_mean,
        MeanMethod::Median => median,
    };
    let m = match f(&rots, weights.as_deref()) {
        Ok(m) => m,
        Err(e) => return Ok(fail(e)),
    };
    let mut w = match Writer::new(&a.output, Vec::new(), Vec::new()) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    w.row(&[], m, &[])?;
    w.out.flush()?;
    Ok(ExitCode::SUCCESS)
}
