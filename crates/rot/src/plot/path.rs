//! `rot plot path`: traces of the body axes on the unit sphere.

use super::draw::*;
use super::*;
use crate::records::{fail, parse_record, read_records};
use crate::repr::{ReadOptions, Repr};
use clap::{Args, ValueEnum};
use rotkit::uses::interpolate::{RotationSpline, Slerp};
use rotkit::{UnitQuaternion, Vector3};
use std::io::{self};
use std::path::PathBuf;
use std::process::ExitCode;
use svg::node::element::Circle;

// ---- path --------------------------------------------------------------------------------

/// How the path between records is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(super) enum PathMethod {
    /// C2 spline through the keyframes (as `rot interpolate --method spline`).
    Spline,
    /// Piecewise slerp (as `rot interpolate --method slerp`).
    Slerp,
    /// The records as given, joined in order: a sampled or integrated sequence.
    None,
}

#[derive(Args)]
#[command(after_long_help = "\
Records: one per line, the time and then the rotation in the --from representation (the keyframe
format of `rot interpolate`, and what `rot integrate` and `rot smooth` print); with --untimed the
rotation alone (what `rot sample` prints). Times strictly increasing for spline and slerp.

Example:
  rot integrate --to quat < rates.txt | rot plot path --from quat --method none -o path.svg")]
pub(super) struct PathArgs {
    /// Representation of the rotations.
    #[arg(long, value_name = "REPR", default_value = "quat")]
    from: Repr,
    /// How to join the records.
    #[arg(long, value_enum, default_value_t = PathMethod::Spline)]
    method: PathMethod,
    /// File of records (default: stdin).
    #[arg(long, value_name = "FILE")]
    keyframes: Option<PathBuf>,
    /// Records carry no time (only with --method none).
    #[arg(long)]
    untimed: bool,
    /// Points sampled along an interpolated path.
    #[arg(long, default_value_t = 240)]
    steps: usize,
    /// Body axes whose traces are drawn, comma-separated.
    #[arg(
        long,
        value_name = "AXES",
        value_delimiter = ',',
        default_value = "x,y,z"
    )]
    axes: Vec<AxisName>,
    /// Input angles in degrees.
    #[arg(long)]
    degrees: bool,
    #[command(flatten)]
    view: ViewArg,
    #[command(flatten)]
    output: OutputArg,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(super) enum AxisName {
    X,
    Y,
    Z,
}

impl AxisName {
    fn index(self) -> usize {
        self as usize
    }
}

pub(super) fn path(a: PathArgs) -> io::Result<ExitCode> {
    if a.untimed && a.method != PathMethod::None {
        return Ok(fail(
            "--untimed needs --method none (interpolation needs times)",
        ));
    }
    if !(2..=100_000).contains(&a.steps) {
        return Ok(fail(format!(
            "--steps must be 2 to 100000, got {}",
            a.steps
        )));
    }
    let opts = ReadOptions {
        degrees: a.degrees,
        orthonormalize: false,
    };
    let mut buf = Vec::new();
    let mut count = 0.0;
    let recs = read_records(a.keyframes.as_ref(), |line, toks| {
        if a.untimed {
            count += 1.0;
            let r = parse_record(a.from, line, toks.into_iter(), opts, &mut buf)?;
            return Ok((count - 1.0, r.quaternion()));
        }
        let t = time(line, toks.first().copied())?;
        let r = parse_record(a.from, line, toks.iter().skip(1).copied(), opts, &mut buf).map_err(
            |mut e| {
                e.field = e.field.map(|(i, n)| (i + 1, n));
                e
            },
        )?;
        Ok((t, r.quaternion()))
    })?;
    let recs = match recs {
        Ok(r) => r,
        Err(bad) => return Ok(report(&bad)),
    };
    if recs.is_empty() {
        return Ok(fail(
            "no records: give the keyframes on stdin or with --keyframes FILE",
        ));
    }
    let (lines, (times, keys)): (Vec<usize>, (Vec<f64>, Vec<UnitQuaternion>)) =
        recs.into_iter().unzip();
    if a.method != PathMethod::None {
        if let Err(e) = crate::records::check_increasing(&lines, &times) {
            return Ok(report(&[e]));
        }
    }
    let curve: Vec<UnitQuaternion> = match a.method {
        PathMethod::None => keys.clone(),
        m => {
            let (t0, t1) = (times[0], times[times.len() - 1]);
            // Weighted, not t0 + (t1 - t0) s: the span overflows for times near +-f64::MAX.
            let at = |k: usize| {
                let s = k as f64 / (a.steps - 1) as f64;
                (t0 * (1.0 - s) + t1 * s).clamp(t0, t1)
            };
            let r = if m == PathMethod::Slerp {
                Slerp::new(&times, &keys).map(|s| (0..a.steps).map(|k| s.rotation(at(k))).collect())
            } else {
                RotationSpline::new(&times, &keys)
                    .map(|s| (0..a.steps).map(|k| s.rotation(at(k))).collect())
            };
            let c: Vec<UnitQuaternion> = match r {
                Ok(c) => c,
                Err(e) => return Ok(fail(format!("keyframes: {e}"))),
            };
            // A curve that is not finite somewhere is not drawn (SVG never gets a NaN).
            if let Some(k) = c
                .iter()
                .position(|q| !q.to_wxyz().iter().all(|x| x.is_finite()))
            {
                return Ok(fail(format!(
                    "the {} through these keyframes is not finite at t = {} (a numerical failure \
                     for this spacing of the keyframes); nothing was drawn",
                    if m == PathMethod::Slerp {
                        "slerp"
                    } else {
                        "spline"
                    },
                    crate::records::num_text(at(k))
                )));
            }
            c
        }
    };
    let view = a.view.view;
    let mut page = Page::new(640.0, 660.0);
    let what = match a.method {
        PathMethod::Spline => format!("C2 spline through {} keyframes", keys.len()),
        PathMethod::Slerp => format!("piecewise slerp through {} keyframes", keys.len()),
        PathMethod::None => format!("a sequence of {} rotations", keys.len()),
    };
    let span = if a.untimed {
        String::new()
    } else {
        format!(", t = {} to {}", num(times[0]), num(times[times.len() - 1]))
    };
    page.header(&[
        format!("Path: {what}{span}"),
        "the traces of the body axes x′ = R(t) x, y′ = R(t) y, z′ = R(t) z on the unit sphere"
            .into(),
    ]);
    let mut s = Scene::new(view, P::new(320.0, 345.0), 230.0, "");
    s.sphere(true);
    let mut axes = a.axes.clone();
    axes.dedup();
    for (n, ax) in axes.iter().enumerate() {
        let i = ax.index();
        let pts: Vec<Vector3> = curve.iter().map(|q| *q * axis_vector(i)).collect();
        s.curve(
            &pts,
            Stroke::solid(AXIS_COLOURS[i], 2.4),
            &format!("trace-{}", AXIS_NAMES[i]),
            true,
        );
        // Which way the trace goes: a head just short of its end, and the axis's name.
        let proj: Vec<P> = pts.iter().map(|&p| s.at(p)).collect();
        let end = proj[proj.len() - 1];
        if let Some(from) = proj.iter().rev().find(|p| end.sub(**p).len() > 12.0) {
            let u = end.sub(*from).scale(1.0 / end.sub(*from).len());
            let g = arrow(
                end.sub(u.scale(19.0)),
                end.sub(u.scale(5.0)),
                Stroke::solid(AXIS_COLOURS[i], 2.4),
                &format!("trace-{}-end", AXIS_NAMES[i]),
            );
            s.push(0.55, g);
        }
        let last = pts[pts.len() - 1];
        s.tag(last, last, &format!("{}′", AXIS_NAMES[i]), AXIS_COLOURS[i]);
        let label_keys = keys.len() <= 16;
        for (k, q) in keys.iter().enumerate() {
            let p = *q * axis_vector(i);
            let front = view.depth(p) >= 0.0;
            let at = s.at(p);
            let mut d = Circle::new()
                .set("id", format!("key-{k}-{}", AXIS_NAMES[i]))
                .set("cx", px(at.x))
                .set("cy", px(at.y))
                .set("r", 4.2)
                .set("stroke", AXIS_COLOURS[i])
                .set("stroke-width", 1.5);
            d = if front {
                d.set("fill", AXIS_COLOURS[i])
            } else {
                d.set("fill", "white")
            };
            s.push(if front { 0.6 } else { -0.4 }, d);
            if n == 0 && (label_keys || k == 0 || k == keys.len() - 1) {
                let tag = if a.untimed {
                    format!("#{}", k + 1)
                } else {
                    format!("t={}", num(times[k]))
                };
                // Inward of the dot: axis names sit outward.
                let v = at.sub(s.centre);
                let off = if v.len() > 4.0 {
                    v.scale(-15.0 / v.len())
                } else {
                    P::new(0.0, -13.0)
                };
                s.label(p, off, &tag, 11.0, INK);
            }
        }
    }
    page.add(s.into_group());
    page.footer(&[
        "dots: the records (keyframes), filled in front of the sphere, hollow behind;  dashed: behind the sphere".into(),
        "the arrowheads show the direction of travel; the times label the first axis's records".into(),
        format!("orthographic projection {}", view.describe()),
    ]);
    write_svg(&page.finish("rot plot path"), &a.output.output)
}
