//! `rot interpolate`: a rotation (and its rates) at query times, through timed keyframes.

use super::common::{OutputArgs, RateFrame, Writer, read_all, report};
use crate::records::{fail, number, parse_record};
use crate::repr::{ReadOptions, Repr};
use clap::{Args, ValueEnum};
use rotkit::uses::interpolate::{RotationSpline, Slerp, SplineEnds};
use rotkit::{UnitQuaternion, Vector3, VelocityFrame};

use std::io::{self, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Interpolation method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum InterpMethod {
    /// Piecewise slerp: constant angular velocity between keyframes.
    Slerp,
    /// C2 spline: continuous angular rate and acceleration (end conditions from --ends).
    Spline,
}

/// End conditions of the spline.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Ends {
    /// Zero angular acceleration at the first and last keyframes; C2 also into the
    /// constant-rate continuation beyond them.
    Natural,
    /// scipy's RotationSpline: the end rates are those of slerp over the end segments (the
    /// same curve as scipy between the first and last keyframes).
    Scipy,
}

#[derive(Args)]
#[command(after_long_help = "\
Keyframes: one per line, the time and then the rotation's numbers in the --from representation,
e.g. `0.5 1 0 0 0` for --from quat; times strictly increasing. Blank lines and '#' comments are
skipped. Query times come from --at (comma-separated) or --at-file (one per line). Each output
line is the query time, the rotation in the --to representations, then the angular rate (with
--rate) and the angular acceleration (with --acceleration, spline only). Beyond the last
keyframe (or before the first) the curve continues at its end angular velocity.

Example:
  printf '0 1 0 0 0\\n1 0 1 0 0\\n2 0 0 1 0\\n' | rot interpolate --from quat --method spline --at 0.5,1.5 --rate space")]
pub struct InterpolateArgs {
    /// Representation of the keyframe rotations.
    #[arg(long, value_name = "REPR")]
    from: Repr,
    /// Interpolation method.
    #[arg(long, value_enum, default_value_t = InterpMethod::Spline)]
    method: InterpMethod,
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
    /// Also print the angular rate, in this frame.
    #[arg(long, value_enum)]
    rate: Option<RateFrame>,
    /// Also print the angular acceleration (spline only), in the --rate frame (body by default).
    #[arg(long)]
    acceleration: bool,
    /// Spline end conditions (spline only): natural (the default: zero angular acceleration at
    /// the ends, as before) or scipy (scipy's RotationSpline).
    #[arg(long, value_enum, value_name = "ENDS")]
    ends: Option<Ends>,
    #[command(flatten)]
    output: OutputArgs,
}

enum Curve {
    Slerp(Slerp),
    Spline(RotationSpline),
}

/// `rot interpolate`.
pub fn interpolate(a: InterpolateArgs) -> io::Result<ExitCode> {
    let opts = ReadOptions {
        degrees: a.output.degrees,
        orthonormalize: false,
    };
    let mut buf = Vec::new();
    let keys = read_all(a.keyframes.as_ref(), |line, toks| {
        let t = number(line, 1, "time", toks.first().copied())?;
        let rot = parse_record(a.from, line, toks[1..].iter().copied(), opts, &mut buf).map_err(
            |mut e| {
                // Field numbers after the time.
                e.field = e.field.map(|(i, n)| (i + 1, n));
                e
            },
        )?;
        Ok((t, rot.quaternion()))
    })?;
    let keys = match keys {
        Ok(k) => k,
        Err(bad) => return Ok(report(&bad, "keyframes")),
    };
    let mut times = a.at.clone();
    if let Some(p) = &a.at_file {
        match read_all(Some(p), |line, toks| {
            number(line, 1, "time", toks.first().copied())
        })? {
            Ok(t) => times.extend(t),
            Err(bad) => return Ok(report(&bad, "query times")),
        }
    }
    if times.is_empty() {
        return Ok(fail(
            "no query times: give them with --at T,T,... or --at-file FILE",
        ));
    }
    if let Some(t) = times.iter().find(|t| !t.is_finite()) {
        return Ok(fail(format!("query time {t} is not finite")));
    }
    if a.acceleration && a.method != InterpMethod::Spline {
        return Ok(fail(
            "--acceleration needs --method spline (slerp's is zero inside segments and undefined at keyframes)",
        ));
    }
    if a.ends.is_some() && a.method != InterpMethod::Spline {
        return Ok(fail(
            "--ends needs --method spline (slerp has no end conditions)",
        ));
    }
    let ends = match a.ends {
        Some(Ends::Scipy) => SplineEnds::Scipy,
        _ => SplineEnds::Natural,
    };
    let (kt, kq): (Vec<f64>, Vec<UnitQuaternion>) = keys.into_iter().unzip();
    let curve = match a.method {
        InterpMethod::Slerp => Slerp::new(&kt, &kq).map(Curve::Slerp),
        InterpMethod::Spline => RotationSpline::with_ends(&kt, &kq, ends).map(Curve::Spline),
    };
    let curve = match curve {
        Ok(c) => c,
        Err(e) => return Ok(fail(format!("keyframes: {e}"))),
    };
    let frame = match a.rate {
        Some(RateFrame::Space) => VelocityFrame::Space,
        _ => VelocityFrame::Body,
    };
    let (mut w, scale) = match Writer::timed(&a.output, a.rate.is_some(), a.acceleration) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    for t in times {
        let (q, rate, acc) = match &curve {
            Curve::Slerp(s) => (s.rotation(t), s.angular_velocity(t, frame), Vector3::ZERO),
            Curve::Spline(s) => (
                s.rotation(t),
                s.angular_velocity(t, frame),
                s.angular_acceleration(t, frame),
            ),
        };
        let mut extra = Vec::new();
        if a.rate.is_some() {
            extra.extend((rate * scale).to_array());
        }
        if a.acceleration {
            extra.extend((acc * scale).to_array());
        }
        w.row(&[t], q, &extra)?;
    }
    w.out.flush()?;
    Ok(ExitCode::SUCCESS)
}
