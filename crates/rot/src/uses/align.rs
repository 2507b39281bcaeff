//! `rot align`: the best rotation between two vector sets (Wahba's problem).

use super::common::{OutputArgs, Writer, read_all, report};
use crate::output::Group;
use crate::records::{RecordError, fail, number};
use clap::Args;
use rotkit::Vector3;

use std::io::{self, Write};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args)]
#[command(after_long_help = "\
Finds the rotation R that best maps the vectors of B onto those of A (a_i ~ R b_i, Wahba's
problem, as scipy's align_vectors): files with one vector (x y z) per line, the same count.
Prints the rotation, then its root-sum-square residual (rssd), then with --sensitivity the 3x3
sensitivity matrix (row-major; all NaN-free: absent when the rotation is not determined, e.g.
all vectors parallel, in which case the smallest aligning rotation is printed).
One weight may be inf: that pair is aligned exactly and the rotation about it fitted to the
rest (scipy's rule); there is then no sensitivity matrix.")]
pub struct AlignArgs {
    /// File of the target vectors A.
    #[arg(long, value_name = "FILE")]
    a: PathBuf,
    /// File of the vectors B to be rotated onto A.
    #[arg(long, value_name = "FILE")]
    b: PathBuf,
    /// File of weights, one per line (non-negative; one may be inf).
    #[arg(long, value_name = "FILE")]
    weights: Option<PathBuf>,
    /// Also print the sensitivity matrix.
    #[arg(long)]
    sensitivity: bool,
    #[command(flatten)]
    output: OutputArgs,
}

fn read_vectors(p: &PathBuf) -> io::Result<Result<Vec<Vector3>, Vec<RecordError>>> {
    read_all(Some(p), |line, toks| {
        if toks.len() != 3 {
            return Err(RecordError {
                line,
                field: None,
                message: format!("a vector is 3 numbers, got {}", toks.len()),
            });
        }
        let n = ["x", "y", "z"];
        let mut v = [0.0; 3];
        for k in 0..3 {
            v[k] = number(line, k + 1, n[k], toks.get(k).copied())?;
        }
        Ok(Vector3::from_array(v))
    })
}

/// The counts of `rot align`'s files must match: a message that counts vectors (the library's
/// count error speaks of numbers).
fn align_counts(a: usize, b: usize, weights: Option<usize>) -> Option<ExitCode> {
    if a != b {
        return Some(fail(format!(
            "--b holds {b} vector(s) but --a holds {a}: give one vector of B per vector of A"
        )));
    }
    match weights {
        Some(w) if w != a => Some(fail(format!(
            "--weights holds {w} weight(s) for {a} vector pair(s): give one weight per pair"
        ))),
        _ => None,
    }
}

/// `rot align`.
pub fn align(a: AlignArgs) -> io::Result<ExitCode> {
    let va = match read_vectors(&a.a)? {
        Ok(v) => v,
        Err(bad) => return Ok(report(&bad, "vectors A")),
    };
    let vb = match read_vectors(&a.b)? {
        Ok(v) => v,
        Err(bad) => return Ok(report(&bad, "vectors B")),
    };
    let weights = match &a.weights {
        None => None,
        Some(p) => match read_all(Some(p), |line, toks| {
            // An infinite weight is meaningful here (an exact constraint); NaN is not.
            match toks.first().map(|t| t.parse::<f64>()) {
                Some(Ok(w)) if w == f64::INFINITY => Ok(w),
                _ => number(line, 1, "weight", toks.first().copied()),
            }
        })? {
            Ok(w) => Some(w),
            Err(bad) => return Ok(report(&bad, "weights")),
        },
    };
    if let Some(code) = align_counts(va.len(), vb.len(), weights.as_ref().map(Vec::len)) {
        return Ok(code);
    }
    let fit = match rotkit::uses::align::align_vectors(&va, &vb, weights.as_deref()) {
        Ok(f) => f,
        Err(e) => return Ok(fail(e)),
    };
    let mut trail = vec![Group::new("rssd", &["rssd"])];
    let mut extra = vec![fit.rssd];
    if a.sensitivity {
        match fit.sensitivity {
            Some(s) => {
                trail.push(Group::new(
                    "sensitivity",
                    &[
                        "s11", "s12", "s13", "s21", "s22", "s23", "s31", "s32", "s33",
                    ],
                ));
                extra.extend(s.to_rows().into_iter().flatten());
            }
            None => eprintln!(
                "rot: no sensitivity: the rotation is not determined by the data (all vectors \
                 parallel), one pair has an infinite or overwhelming weight, or it overflows"
            ),
        }
    }
    let mut w = match Writer::new(&a.output, Vec::new(), trail) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    w.row(&[], fit.rotation, &extra)?;
    w.out.flush()?;
    Ok(ExitCode::SUCCESS)
}
