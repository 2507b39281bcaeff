//! `rot rigid interpolate`: a displacement at query times, through timed keyframes: the screw
//! motion between consecutive keyframes (ScLERP, a constant twist) or the decoupled motion
//! (slerp of the rotation, linear translation).

use super::{InputArgs, ToRepr, Writer, expand, parse_displacement, parse_to, stdout};
use crate::output::{Format, Group};
use crate::records::{RecordError, check_increasing, fail, num_text, number, read_records};
use clap::{Args, ValueEnum};
use rotkit::{Displacement3, Twist3, Vector3};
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
    /// Also print the velocity twist (wx wy wz vx vy vz, per unit time) in this frame: body
    /// (D^-1 dD/dt) or space (dD/dt D^-1).
    #[arg(long, value_enum, value_name = "FRAME")]
    velocity: Option<RateFrame>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

const INTERPOLATE_HELP: &str = "\
Keyframes: one per line, the time and then the displacement's numbers in the --from form (e.g.
`0.5 1 0 0 0 1 2 3` for --from pose: w x y z tx ty tz), at least two, times strictly
increasing; blank lines and '#' comments are skipped. Query times come from --at
(comma-separated) or --at-file (one per line). Each output line is the query time, then the
displacement in the --to forms, then with --velocity the velocity twist (angular part in
degrees per unit time with --degrees).

Between consecutive keyframes A (time ta) and B (time tb) the displacement at t is, with
s = (t - ta) / (tb - ta):
  screw motion (ScLERP, the default)  A (A^-1 B)^s = A exp(s log(A^-1 B)): a constant twist in
                                      A's body frame; every point moves on a helix about the
                                      screw axis of A^-1 B (the dual-quaternion ScLERP)
  --decoupled                         rotation slerp(R_A, R_B, s), translation
                                      (1 - s) t_A + s t_B: the origin moves on a straight line
The screw motion's body velocity is constant on each segment, log(A^-1 B) / (tb - ta); the
decoupled motion's is (w_b, R^T dt/dt) with w_b = log(R_A^T R_B) / (tb - ta) constant. The
space velocity is Ad_D of the body one. At a keyframe's time the keyframe is given exactly
(with the velocity of the segment that starts there; the last one's ends there). Before the first keyframe and after the last
the motion of the end segment continues (s < 0 or s > 1).

Errors: a bad keyframe is reported with its line and field (fields counted with the time as
field 1), exit status 2, nothing is printed. A query whose result overflows stops the output
there (exit status 2).

Example:
  printf '0 1 0 0 0 0 0 0\\n1 0 0 0 1 2 0 0\\n' | rot rigid interpolate --at 0,0.25,0.5,1 --to pose,screw";

/// The frame of a velocity twist.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(super) enum RateFrame {
    /// D^-1 dD/dt: the moving frame's velocity in its own axes.
    Body,
    /// dD/dt D^-1: the velocity in the fixed frame (angular velocity, and the velocity of the
    /// fixed point at the origin).
    Space,
}

/// One stretch between consecutive keyframes.
struct Segment {
    a: Displacement3,
    b: Displacement3,
    /// `A^-1 B`, the relative displacement the screw motion takes fractions of.
    rel: Displacement3,
    /// `tb - ta`.
    dt: f64,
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

/// The body velocity twist at `d` (reached at fraction `s`) on the segment, per unit time.
fn body_velocity(seg: &Segment, d: Displacement3, decoupled: bool) -> Twist3 {
    if decoupled {
        let w = (seg.a.rotation().inverse() * seg.b.rotation())
            .canonical()
            .log()
            / seg.dt;
        let v = fraction_of_difference(seg.b.translation(), seg.a.translation(), seg.dt);
        Twist3::new(w, d.rotation().inverse() * v)
    } else {
        seg.rel.log() * (1.0 / seg.dt)
    }
}

/// `(b - a) / dt`, halved first where the difference would overflow.
fn fraction_of_difference(b: Vector3, a: Vector3, dt: f64) -> Vector3 {
    let d = b - a;
    if d.is_finite() {
        d / dt
    } else {
        (b * 0.5 - a * 0.5) * (2.0 / dt)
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
    let mut segments: Vec<Segment> = disps
        .windows(2)
        .map(|w| Segment {
            a: w[0],
            b: w[1],
            rel: w[0].inverse() * w[1],
            dt: 0.0,
        })
        .collect();
    for (k, seg) in segments.iter_mut().enumerate() {
        seg.dt = times[k + 1] - times[k];
    }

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

    let trail = match a.velocity {
        None => Vec::new(),
        Some(f) => {
            let name = match f {
                RateFrame::Body => "body-velocity",
                RateFrame::Space => "space-velocity",
            };
            let fields: &[&str] = if input.degrees {
                &["wx_deg", "wy_deg", "wz_deg", "vx", "vy", "vz"]
            } else {
                &["wx", "wy", "wz", "vx", "vy", "vz"]
            };
            vec![Group::new(name, fields)]
        }
    };
    let mut w = Writer::with_values(&["t"], expand(&a.to), trail, a.format, input.degrees);
    let mut out = stdout();
    w.header(&mut out)?;
    let n = times.len();
    for (k, &t) in queries.iter().enumerate() {
        // The segment whose start is the last keyframe at or before t (the end ones beyond).
        let i = times.partition_point(|&tk| tk <= t).clamp(1, n - 1) - 1;
        let d = if let Some(k) = times.iter().position(|&tk| tk == t) {
            disps[k]
        } else {
            at(
                &segments[i],
                fraction(t, times[i], times[i + 1]),
                a.decoupled,
            )
        };
        let mut extra = Vec::new();
        if let Some(f) = a.velocity {
            let body = body_velocity(&segments[i], d, a.decoupled);
            let xi = match f {
                RateFrame::Body => body,
                RateFrame::Space => d.transform_twist(body),
            };
            let k = if input.degrees {
                1f64.to_degrees()
            } else {
                1.0
            };
            extra.extend((xi.angular * k).to_array());
            extra.extend(xi.linear.to_array());
        }
        let r = if d.is_finite() {
            w.prepare_with(&[t], &d, &extra)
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
