//! `rot rigid interpolate`: a displacement at query times, through timed keyframes: the screw
//! motion between consecutive keyframes (ScLERP, a constant twist), the decoupled motion
//! (slerp of the rotation, linear translation) or a C2 spline.

use super::{InputArgs, ToRepr, Writer, expand, parse_displacement, parse_to, stdout};
use crate::output::{Format, Group};
use crate::records::{RecordError, check_increasing, fail, num_text, number, read_records};
use clap::{Args, ValueEnum};
use rotkit::rigid::interpolate::{RigidPath, RigidSlerp, RigidSpline};
use rotkit::{Displacement3, Twist3, VelocityFrame};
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
    #[arg(long, conflicts_with = "spline")]
    decoupled: bool,
    /// A C2 spline through the keyframes (decoupled form: the rotation spline of `rot
    /// interpolate` and the natural cubic spline of the translations).
    #[arg(long)]
    spline: bool,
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
  screw motion (ScLERP, the default)  A (A^-1 B)^s = A exp(s log(A^-1 B)): a constant twist;
                                      every point moves on a helix about the screw axis of
                                      A^-1 B (the dual-quaternion ScLERP); the curve does not
                                      depend on the fixed frame nor on the body's origin
  --decoupled                         rotation slerp(R_A, R_B, s), translation
                                      (1 - s) t_A + s t_B: the origin moves on a straight line
  --spline                            C2 through all keyframes: the rotation spline of `rot
                                      interpolate` (natural ends) and the natural cubic spline
                                      of the translations (the velocity is continuous)
The screw motion's body velocity is constant on each segment, log(A^-1 B) / (tb - ta); the
decoupled motion's angular velocity in the body and the translation's velocity are. The space
velocity is Ad_D of the body one. At a keyframe's time the keyframe is given exactly (with the
velocity of the segment that starts there; the last one's ends there). Before the first
keyframe and after the last the motion of the end segment continues.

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

enum Curve {
    Slerp(RigidSlerp),
    Spline(Box<RigidSpline>),
}

impl Curve {
    // Beyond the keyframes the translation can leave the float range: an error that says by
    // how much (the time past the end).
    fn displacement(&self, t: f64) -> rotkit::Result<Displacement3> {
        match self {
            Curve::Slerp(c) => c.displacement(t),
            Curve::Spline(c) => c.displacement(t),
        }
    }
    fn twist(&self, t: f64, frame: VelocityFrame) -> rotkit::Result<Twist3> {
        match self {
            Curve::Slerp(c) => c.twist(t, frame),
            Curve::Spline(c) => c.twist(t, frame),
        }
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
    let curve = if a.spline {
        RigidSpline::new(&times, &disps).map(|s| Curve::Spline(Box::new(s)))
    } else {
        let path = if a.decoupled {
            RigidPath::Decoupled
        } else {
            RigidPath::Screw
        };
        RigidSlerp::with_path(&times, &disps, path).map(Curve::Slerp)
    };
    let curve = match curve {
        Ok(c) => c,
        Err(e) => return Ok(fail(format!("keyframes: {e}"))),
    };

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
    for (k, &t) in queries.iter().enumerate() {
        let d = curve.displacement(t);
        let mut extra = Vec::new();
        let mut twist_err = None;
        if let Some(f) = a.velocity {
            let frame = match f {
                RateFrame::Body => VelocityFrame::Body,
                RateFrame::Space => VelocityFrame::Space,
            };
            match curve.twist(t, frame) {
                Ok(xi) => {
                    let deg = if input.degrees {
                        1f64.to_degrees()
                    } else {
                        1.0
                    };
                    extra.extend((xi.angular * deg).to_array());
                    extra.extend(xi.linear.to_array());
                }
                Err(e) => twist_err = Some(e.to_string()),
            }
        }
        let r = match (d, twist_err) {
            (Err(e), _) => Err(e.to_string()),
            (Ok(_), Some(e)) => Err(e),
            (Ok(d), None) if d.is_finite() => w.prepare_with(&[t], &d, &extra),
            (Ok(_), None) => {
                Err("the result overflows (a number is beyond the largest finite f64)".into())
            }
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
