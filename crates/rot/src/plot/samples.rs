//! `rot plot samples`: a sample set on the sphere, with its angle histogram.

use super::draw::*;
use super::*;
use crate::records::{fail, parse_record, read_records};
use crate::repr::{ReadOptions, Repr};
use clap::{Args, ValueEnum};
use rand::SeedableRng;
use rand::distr::Distribution;
use rotkit::uses::sample::{UniformRotation, hopf_grid, min_separation, super_fibonacci};
use rotkit::{AxisAngle, UnitQuaternion, Vector3};
use std::f64::consts::PI;
use std::io::{self};
use std::path::PathBuf;
use std::process::ExitCode;
use svg::node::element::{Circle, Group, Rectangle};

// ---- samples -----------------------------------------------------------------------------

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(super) enum SampleMethod {
    /// Uniform random rotations (as `rot sample --method random`), reproducible with --seed.
    Random,
    /// Super-Fibonacci spiral (Alexa 2022).
    SuperFibonacci,
    /// Hopf-fibration grid (Yershova et al. 2010), 72 * 8^level rotations.
    Hopf,
}

/// What of each rotation is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(super) enum Show {
    /// The image of the body x axis, R x, on the sphere.
    X,
    /// The image of the body y axis.
    Y,
    /// The image of the body z axis.
    Z,
    /// The rotation vector scaled by 1/pi: the axis, at a distance from the centre given by
    /// the angle (the ball of rotations).
    Rotvec,
}

#[derive(Args)]
#[command(after_long_help = "\
Each set is one panel: its points on the sphere (filled in front, hollow behind) and, below, a
histogram of its rotation angles against the uniform (Haar) density (1 - cos t) / pi, so that
coverage is seen at a glance: random clumps and leaves holes, the spiral and the grid do not.

Example:
  rot plot samples --method random,super-fibonacci,hopf --level 1 --show z -o samples.svg")]
pub(super) struct SamplesArgs {
    /// Sample sets to draw side by side, comma-separated (as `rot sample --method`).
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "super-fibonacci"
    )]
    method: Vec<SampleMethod>,
    /// Rotations in the random and super-Fibonacci sets (default: the Hopf grid's size).
    #[arg(long)]
    count: Option<usize>,
    /// Level of the Hopf grid.
    #[arg(long)]
    level: Option<u32>,
    /// Seed of the random set.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Draw rotations read from --file (or stdin) instead, in this representation.
    #[arg(long, value_name = "REPR")]
    from: Option<Repr>,
    /// File of rotations for --from (default: stdin).
    #[arg(long, value_name = "FILE")]
    file: Option<PathBuf>,
    /// Input angles in degrees (with --from).
    #[arg(long)]
    degrees: bool,
    /// What to draw of each rotation.
    #[arg(long, value_enum, default_value_t = Show::Z)]
    show: Show,
    #[command(flatten)]
    view: ViewArg,
    #[command(flatten)]
    output: OutputArg,
}

/// The most points a panel draws: more is a grey disc, not a picture.
pub(super) const MAX_POINTS: usize = 20_000;

pub(super) fn samples(a: SamplesArgs) -> io::Result<ExitCode> {
    let mut sets: Vec<(String, Vec<UnitQuaternion>)> = Vec::new();
    if let Some(from) = a.from {
        let opts = ReadOptions {
            degrees: a.degrees,
            orthonormalize: false,
        };
        let mut buf = Vec::new();
        let recs = match read_records(a.file.as_ref(), |line, toks| {
            parse_record(from, line, toks.into_iter(), opts, &mut buf).map(|r| r.quaternion())
        })? {
            Ok(r) => r,
            Err(bad) => return Ok(report(&bad)),
        };
        let name = match &a.file {
            Some(p) => p.display().to_string(),
            None => "stdin".into(),
        };
        sets.push((name, recs.into_iter().map(|(_, q)| q).collect()));
    } else {
        let mut methods = a.method.clone();
        methods.dedup();
        let hopf = methods.contains(&SampleMethod::Hopf);
        let grid = match (hopf, a.level) {
            (true, Some(l)) if l > 3 => {
                return Ok(fail(format!(
                    "--level {l} is 72 * 8^{l} rotations: too many to draw (level 3 at most)"
                )));
            }
            (true, Some(l)) => match hopf_grid::<f64>(l) {
                Ok(g) => Some(g),
                Err(e) => return Ok(fail(e)),
            },
            (true, None) => return Ok(fail("--method hopf needs --level L (72 * 8^L rotations)")),
            (false, Some(_)) => return Ok(fail("--level is only for --method hopf")),
            (false, None) => None,
        };
        let count = match (a.count, &grid) {
            (Some(n), _) => Some(n),
            (None, Some(g)) => Some(g.len()),
            (None, None) => None,
        };
        for m in methods {
            let set = match m {
                SampleMethod::Hopf => (
                    "Hopf grid, level ".to_string() + &a.level.unwrap_or(0).to_string(),
                    grid.clone().unwrap_or_default(),
                ),
                _ => {
                    let Some(n) = count else {
                        return Ok(fail("give the number of rotations with --count N"));
                    };
                    if n > MAX_POINTS {
                        return Ok(fail(format!(
                            "--count {n}: too many points to draw ({MAX_POINTS} at most)"
                        )));
                    }
                    if m == SampleMethod::Random {
                        let mut rng = rand::rngs::StdRng::seed_from_u64(a.seed);
                        (
                            format!("uniform random, seed {}", a.seed),
                            (0..n).map(|_| UniformRotation.sample(&mut rng)).collect(),
                        )
                    } else {
                        ("super-Fibonacci".to_string(), super_fibonacci(n))
                    }
                }
            };
            sets.push(set);
        }
    }
    if let Some((name, set)) = sets
        .iter()
        .find(|(_, s)| s.is_empty() || s.len() > MAX_POINTS)
    {
        return Ok(fail(format!(
            "{name}: {} rotations; a panel draws 1 to {MAX_POINTS}",
            set.len()
        )));
    }
    let view = a.view.view;
    let pw = 340.0;
    let mut page = Page::new(pw * sets.len() as f64, 600.0);
    let shown = match a.show {
        Show::X => "the image R x of the body x axis of each rotation",
        Show::Y => "the image R y of the body y axis of each rotation",
        Show::Z => "the image R z of the body z axis of each rotation",
        Show::Rotvec => {
            "each rotation's axis n at distance θ/π from the centre (the ball of rotation vectors)"
        }
    };
    page.header(&[
        if sets.len() > 1 {
            "Sample sets compared".to_string()
        } else {
            "Sample set".to_string()
        },
        format!("points: {shown}"),
    ]);
    for (j, (name, set)) in sets.iter().enumerate() {
        samples_panel(&mut page, j, name, set, a.show, view, pw * j as f64, pw);
    }
    page.footer(&[format!(
        "filled: in front;  hollow: behind;  orthographic projection {}",
        view.describe()
    )]);
    write_svg(&page.finish("rot plot samples"), &a.output.output)
}

#[allow(clippy::too_many_arguments)]
pub(super) fn samples_panel(
    page: &mut Page,
    j: usize,
    name: &str,
    set: &[UnitQuaternion],
    show: Show,
    view: View,
    x0: f64,
    pw: f64,
) {
    let prefix = format!("p{j}-");
    let mut s = Scene::new(view, P::new(x0 + pw / 2.0, 225.0), 135.0, &prefix);
    s.sphere(true);
    let colour = match show {
        Show::X => RED,
        Show::Y => GREEN,
        Show::Z | Show::Rotvec => BLUE,
    };
    let mut front = Group::new()
        .set("fill", colour)
        .set("stroke", "white")
        .set("stroke-width", 0.4);
    let mut behind = Group::new()
        .set("fill", "white")
        .set("stroke", colour)
        .set("stroke-width", 0.8)
        .set("stroke-opacity", 0.55);
    let r = if set.len() > 3000 { 1.4 } else { 2.2 };
    for (i, q) in set.iter().enumerate() {
        let p = match show {
            Show::X | Show::Y | Show::Z => *q * axis_vector(show as usize),
            Show::Rotvec => {
                let aa = AxisAngle::from_quaternion(*q);
                aa.axis().map_or(Vector3::ZERO, Vector3::from) * (aa.angle() / PI)
            }
        };
        let at = s.at(p);
        let c = Circle::new()
            .set("id", format!("{prefix}pt{i}"))
            .set("cx", px(at.x))
            .set("cy", px(at.y))
            .set("r", r);
        if view.depth(p) >= 0.0 {
            front = front.add(c);
        } else {
            behind = behind.add(c);
        }
    }
    s.push(-1.0, behind);
    s.push(1.0, front);
    page.add(s.into_group());
    let mut sub = format!("N = {}", set.len());
    if (2..=5000).contains(&set.len()) {
        if let Ok(d) = min_separation(set) {
            sub += &format!(", closest pair {}", deg(d));
        }
    }
    page.add(
        text(P::new(x0 + pw / 2.0, 70.0), name, 14.0, INK)
            .set("text-anchor", "middle")
            .set("font-weight", "bold"),
    );
    page.add(text(P::new(x0 + pw / 2.0, 86.0), &sub, 11.5, "#444444").set("text-anchor", "middle"));
    angle_histogram(page, &prefix, set, x0 + 30.0, 395.0, pw - 60.0, 120.0);
}

/// Bars: the observed share of rotation angles per 10° bin; line: the uniform (Haar) share.
pub(super) fn angle_histogram(
    page: &mut Page,
    prefix: &str,
    set: &[UnitQuaternion],
    x0: f64,
    y0: f64,
    w: f64,
    h: f64,
) {
    const BINS: usize = 18;
    let mut counts = [0usize; BINS];
    for q in set {
        let t = q.angle();
        counts[((t / PI * BINS as f64) as usize).min(BINS - 1)] += 1;
    }
    let n = set.len() as f64;
    let share = |k: usize| {
        let (a, b) = (
            PI * k as f64 / BINS as f64,
            PI * (k + 1) as f64 / BINS as f64,
        );
        (b - a - (b.sin() - a.sin())) / PI
    };
    let top = (0..BINS)
        .map(|k| (counts[k] as f64 / n).max(share(k)))
        .fold(0.0, f64::max)
        * 1.1;
    let bw = w / BINS as f64;
    let y = |v: f64| y0 + h - h * v / top;
    let mut bars = Group::new()
        .set("id", format!("{prefix}hist"))
        .set("fill", "#9ab8d8");
    for (k, &c) in counts.iter().enumerate() {
        let v = c as f64 / n;
        bars = bars.add(
            Rectangle::new()
                .set("x", px(x0 + bw * k as f64 + 0.5))
                .set("y", px(y(v)))
                .set("width", px(bw - 1.0))
                .set("height", px(h * v / top)),
        );
    }
    page.add(bars);
    let mut expected = Vec::new();
    for k in 0..BINS {
        expected.push(P::new(x0 + bw * k as f64, y(share(k))));
        expected.push(P::new(x0 + bw * (k + 1) as f64, y(share(k))));
    }
    page.add(polyline(&expected, Stroke::solid(INK, 1.3)).set("id", format!("{prefix}haar")));
    page.add(line(
        P::new(x0, y0 + h),
        P::new(x0 + w, y0 + h),
        Stroke::solid(GREY, 1.0),
    ));
    for (k, t) in ["0°", "90°", "180°"].iter().enumerate() {
        page.add(
            text(
                P::new(x0 + w * k as f64 / 2.0, y0 + h + 14.0),
                t,
                10.5,
                "#555555",
            )
            .set("text-anchor", "middle"),
        );
    }
    page.add(
        text(
            P::new(x0 + w / 2.0, y0 - 8.0),
            "rotation angles: bars observed, line uniform (Haar)",
            10.5,
            "#555555",
        )
        .set("text-anchor", "middle"),
    );
}
