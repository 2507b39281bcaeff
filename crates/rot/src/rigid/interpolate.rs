//! `rot rigid interpolate`: a displacement at query times, through timed keyframes: the screw
//! motion between consecutive keyframes (ScLERP, a constant twist) or the decoupled motion
//! (slerp of the rotation, linear translation).

use super::{InputArgs, ToRepr, Writer, expand, parse_displacement, parse_to, stdout};
use crate::output::Format;
use crate::records::{RecordError, check_increasing, fail, num_text, number, read_records};
use clap::Args;
use rotkit::{Displacement3, Vector3};
use std::io::{self, Write};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args)]
#[command(after_long_help = INTERPOLATE_HELP)]
pub(super) struct InterpolateArgs {
    #[command(flatten)]
    input: InputArgs,
    /// Keyframe file (default: stdin).
    #[arg(long, value_name = "FILE")]
    keyframes: Option<PathBuf>,
    /// Query times, comma-separated.
    #[arg(
        long,
        value_name = "T[,T...]",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    at: Vec<f64>,
    /// File of query times, one per line.
    #[arg(long, value_name = "FILE")]
    at_file: Option<PathBuf>,
    /// Decoupled interpolation: slerp of the rotation and linear interpolation of the
    /// translation (the origin moves on a straight line), instead of the screw motion.
    #[arg(long)]
    decoupled: bool,
    /// Output forms, comma-separated; `all` for pose,matrix,twist,screw,dual-quat.
    #[arg(long, value_name = "REPR[,REPR...]", value_delimiter = ',', default_value = "pose", value_parser = parse_to)]
    to: Vec<ToRepr>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

const INTERPOLATE_HELP: &str = "\
Keyframes: one per line, the time and then the displacement's numbers in the --from form (e.g.
`0.5 1 0 0 0 1 2 3` for --from pose: w x y z tx ty tz), at least two, times strictly
increasing; blank lines and '#' comments are skipped. Query times come from --at
(comma-separated) or --at-file (one per line). Each output line is the query time, then the
displacement in the --to forms.

Between consecutive keyframes A (time ta) and B (time tb) the displacement at t is, with
s = (t - ta) / (tb - ta):
  screw motion (ScLERP, the default)  A (A^-1 B)^s = A exp(s log(A^-1 B)): a constant twist in
                                      A's body frame; every point moves on a helix about the
                                      screw axis of A^-1 B (the dual-quaternion ScLERP)
  --decoupled                         rotation slerp(R_A, R_B, s), translation
                                      (1 - s) t_A + s t_B: the origin moves on a straight line
At a keyframe's time the keyframe is given exactly. Before the first keyframe and after the last
the motion of the end segment continues (s < 0 or s > 1).

Errors: a bad keyframe is reported with its line and field (fields counted with the time as
field 1), exit status 2, nothing is printed. A query whose result overflows stops the output
there (exit status 2).

Example:
  printf '0 1 0 0 0 0 0 0\\n1 0 0 0 1 2 0 0\\n' | rot rigid interpolate --at 0,0.25,0.5,1 --to pose,screw";

/// One stretch between consecutive keyframes.
struct Segment {
    a: Displacement3,
    b: Displacement3,
    /// `A^-1 B`, the relative displacement the screw motion takes fractions of.
    rel: Displacement3,
}

/// `s = (t - ta) / (tb - ta)`, halved first where the differences would overflow.
fn fraction(t: f64, ta: f64, tb: f64) -> f64 {
    let (num, den) = (t - ta, tb - ta);
    if num.is_finite() && den.is_finite() {
        num / den
    } else {
        (t * 0.5 - ta * 0.5) / (tb * 0.5 - ta * 0.5)
    }
}

fn at(seg: &Segment, s: f64, decoupled: bool) -> Displacement3 {
    if decoupled {
        let q = seg.a.rotation().slerp(seg.b.rotation(), s);
        let t: Vector3 = seg.a.translation() * (1.0 - s) + seg.b.translation() * s;
        Displacement3::new(q, t)
    } else {
        seg.a * seg.rel.powf(s)
    }
}

pub(super) fn run(a: InterpolateArgs) -> io::Result<ExitCode> {
    let input = a.input;
    let mut buf = Vec::new();
    let keys = read_records(a.keyframes.as_ref(), |line, toks| {
        let t = number(line, 1, "time", toks.first().copied())?;
        let d = parse_displacement(input, line, toks.iter().skip(1).copied(), &mut buf).map_err(
            |mut e: RecordError| {
                // Field numbers after the time.
                e.field = e.field.map(|(i, n)| (i + 1, n));
                e
            },
        )?;
        Ok((t, d))
    })?;
    let keys = match keys {
        Ok(k) => k,
        Err(bad) => {
            return Ok(crate::records::report(
                &bad,
                "keyframes",
                "nothing was written",
            ));
        }
    };
    if keys.len() < 2 {
        return Ok(fail(format!(
            "keyframes: {} given; interpolation needs at least 2",
            keys.len()
        )));
    }
    let lines: Vec<usize> = keys.iter().map(|(l, _)| *l).collect();
    let times: Vec<f64> = keys.iter().map(|(_, (t, _))| *t).collect();
    if let Err(e) = check_increasing(&lines, &times) {
        return Ok(crate::records::report(
            &[e],
            "keyframes",
            "nothing was written",
        ));
    }
    let disps: Vec<Displacement3> = keys.iter().map(|(_, (_, d))| *d).collect();
    let segments: Vec<Segment> = disps
        .windows(2)
        .map(|w| Segment {
            a: w[0],
            b: w[1],
            rel: w[0].inverse() * w[1],
        })
        .collect();

    let mut queries = a.at.clone();
    if let Some(p) = &a.at_file {
        match read_records(Some(p), |line, toks| {
            number(line, 1, "time", toks.first().copied())
        })? {
            Ok(t) => queries.extend(t.into_iter().map(|(_, t)| t)),
            Err(bad) => {
                return Ok(crate::records::report(
                    &bad,
                    "query times",
                    "nothing was written",
                ));
            }
        }
    }
    if queries.is_empty() {
        return Ok(fail(
            "no query times: give them with --at T,T,... or --at-file FILE",
        ));
    }
    if let Some(t) = queries.iter().find(|t| !t.is_finite()) {
        return Ok(fail(format!("query time {t} is not finite")));
    }

    let mut w = Writer::with_values(&["t"], expand(&a.to), &[], a.format, input.degrees);
    let mut out = stdout();
    w.header(&mut out)?;
    let n = times.len();
    for (k, &t) in queries.iter().enumerate() {
        let d = if let Some(i) = times.iter().position(|&tk| tk == t) {
            disps[i]
        } else {
            // The segment whose start is the last keyframe at or before t (the end ones beyond).
            let i = times.partition_point(|&tk| tk <= t).clamp(1, n - 1) - 1;
            let s = fraction(t, times[i], times[i + 1]);
            at(&segments[i], s, a.decoupled)
        };
        let r = if d.is_finite() {
            w.prepare_with(&[t], &d, &[])
        } else {
            Err("the result overflows (a number is beyond the largest finite f64)".into())
        };
        if let Err(message) = r {
            out.flush()?;
            return Ok(fail(format!(
                "query {} (t = {}): {message}; output stops before it",
                k + 1,
                num_text(t)
            )));
        }
        w.write(&mut out)?;
    }
    out.flush()?;
    Ok(ExitCode::SUCCESS)
}
