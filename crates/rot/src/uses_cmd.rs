//! `rot interpolate`, `rot sample`, `rot mean`: the lecture's uses, from the command line.

use crate::output::{self, Format, Group};
use crate::records::{RecordError, parse_record, tokens};
use crate::repr::{ReadOptions, Repr, Rot};
use clap::{Args, ValueEnum};
use rand::SeedableRng;
use rand::distr::Distribution;
use rotkit::uses::average::{chordal_mean, geodesic_mean, median};
use rotkit::uses::interpolate::{RotationSpline, Slerp};
use rotkit::uses::sample::{UniformRotation, hopf_grid, super_fibonacci};
use rotkit::{UnitQuaternion, Vector3, VelocityFrame};
use std::fs::File;
use std::io::{self, BufRead, BufReader, BufWriter, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Representations to print: a list, or `all`.
fn expand(to: &[String]) -> Result<Vec<Repr>, String> {
    let mut out = Vec::new();
    for t in to {
        if t == "all" {
            out.extend(crate::repr::ALL);
        } else {
            out.push(t.parse()?);
        }
    }
    Ok(out)
}

/// Reads every record of a file (or stdin), one per line, through `parse`; all bad records are
/// collected so one run reports them all.
fn read_all<R>(
    path: Option<&PathBuf>,
    mut parse: impl FnMut(usize, Vec<&str>) -> Result<R, RecordError>,
) -> io::Result<Result<Vec<R>, Vec<RecordError>>> {
    let reader: Box<dyn BufRead> = match path {
        Some(p) => Box::new(BufReader::new(File::open(p).map_err(|e| {
            io::Error::new(e.kind(), format!("cannot open {}: {e}", p.display()))
        })?)),
        None => Box::new(io::stdin().lock()),
    };
    let mut good = Vec::new();
    let mut bad = Vec::new();
    for (i, line) in reader.lines().enumerate() {
        let line = match line {
            Ok(l) => l,
            Err(e) if e.kind() == io::ErrorKind::InvalidData => {
                bad.push(RecordError {
                    line: i + 1,
                    field: None,
                    message: "not valid UTF-8".into(),
                });
                continue;
            }
            Err(e) => return Err(e),
        };
        let Some(toks) = tokens(&line) else { continue };
        match parse(i + 1, toks.collect()) {
            Ok(r) => good.push(r),
            Err(e) => bad.push(e),
        }
    }
    Ok(if bad.is_empty() { Ok(good) } else { Err(bad) })
}

fn report(bad: &[RecordError], what: &str) -> ExitCode {
    for e in bad.iter().take(20) {
        eprintln!("rot: {e}");
    }
    if bad.len() > 20 {
        eprintln!("rot: {} more bad records not shown", bad.len() - 20);
    }
    eprintln!(
        "rot: {} bad record(s) in the {what}; nothing was written",
        bad.len()
    );
    ExitCode::from(2)
}

fn fail(message: impl std::fmt::Display) -> ExitCode {
    eprintln!("rot: {message}");
    ExitCode::from(2)
}

/// Parses a plain number field (a time or a weight).
fn number(
    line: usize,
    field: usize,
    name: &'static str,
    tok: Option<&str>,
) -> Result<f64, RecordError> {
    let err = |message: String| RecordError {
        line,
        field: Some((field, name)),
        message,
    };
    let tok = tok.ok_or_else(|| err(format!("missing {name}")))?;
    let x: f64 = tok
        .parse()
        .map_err(|_| err(format!("'{tok}' is not a number")))?;
    if !x.is_finite() {
        return Err(err(format!("'{tok}' is not finite")));
    }
    Ok(x)
}

/// The shared output options.
#[derive(Args)]
pub struct OutputArgs {
    /// Output representations, comma-separated, in this order; `all` for every one.
    #[arg(
        long,
        value_name = "REPR[,REPR...]",
        value_delimiter = ',',
        default_value = "quat"
    )]
    to: Vec<String>,
    /// Angles in degrees (axis-angle angles, rotation-vector lengths, Euler angles, rates), in and out.
    #[arg(long)]
    degrees: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

/// Writes rows of `(extra values, rotation, trailing values)` under the requested reprs.
struct Writer {
    reprs: Vec<Repr>,
    groups: Vec<Group>,
    format: Format,
    degrees: bool,
    out: BufWriter<io::StdoutLock<'static>>,
    values: Vec<f64>,
    ryu: ryu::Buffer,
}

impl Writer {
    fn new(o: &OutputArgs, lead: Vec<Group>, trail: Vec<Group>) -> Result<Self, String> {
        let reprs = expand(&o.to)?;
        let mut groups = lead;
        groups.extend(reprs.iter().map(|&r| Group::of_repr(r, o.degrees)));
        groups.extend(trail);
        let mut out = BufWriter::new(io::stdout().lock());
        if o.format == Format::Csv {
            writeln!(out, "{}", output::csv_header(&groups)).map_err(|e| e.to_string())?;
        }
        Ok(Self {
            reprs,
            groups,
            format: o.format,
            degrees: o.degrees,
            out,
            values: Vec::new(),
            ryu: ryu::Buffer::new(),
        })
    }

    fn row(&mut self, lead: &[f64], q: UnitQuaternion, trail: &[f64]) -> io::Result<()> {
        self.values.clear();
        self.values.extend_from_slice(lead);
        let rot = Rot::Quat(q);
        for &r in &self.reprs {
            rot.write_numbers(r, self.degrees, &mut self.values);
        }
        self.values.extend_from_slice(trail);
        output::write_record(
            &mut self.out,
            self.format,
            &self.groups,
            &self.values,
            &mut self.ryu,
        )
    }
}

/// Interpolation method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum InterpMethod {
    /// Piecewise slerp: constant angular velocity between keyframes.
    Slerp,
    /// C2 spline: continuous angular rate and acceleration (natural ends).
    Spline,
}

/// The frame for printed angular rates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RateFrame {
    /// The moving (body) frame.
    Body,
    /// The fixed (space) frame.
    Space,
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
    let (kt, kq): (Vec<f64>, Vec<UnitQuaternion>) = keys.into_iter().unzip();
    let curve = match a.method {
        InterpMethod::Slerp => Slerp::new(&kt, &kq).map(Curve::Slerp),
        InterpMethod::Spline => RotationSpline::new(&kt, &kq).map(Curve::Spline),
    };
    let curve = match curve {
        Ok(c) => c,
        Err(e) => return Ok(fail(format!("keyframes: {e}"))),
    };
    let frame = match a.rate {
        Some(RateFrame::Space) => VelocityFrame::Space,
        _ => VelocityFrame::Body,
    };
    let mut trail = Vec::new();
    if a.rate.is_some() {
        trail.push(Group::new("rate", &["x", "y", "z"]));
    }
    if a.acceleration {
        trail.push(Group::new("acceleration", &["x", "y", "z"]));
    }
    let mut w = match Writer::new(&a.output, vec![Group::new("t", &["t"])], trail) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    let scale = if a.output.degrees {
        1f64.to_degrees()
    } else {
        1.0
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

/// Sampling method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SampleMethod {
    /// Uniform random rotations (Haar measure, Shoemake 1992), reproducible with --seed.
    Random,
    /// Super-Fibonacci spiral (Alexa 2022): deterministic, low discrepancy, any count.
    SuperFibonacci,
    /// Hopf-fibration grid (Yershova et al. 2010): 72 * 8^level rotations; give --level.
    Hopf,
}

#[derive(Args)]
pub struct SampleArgs {
    /// How many rotations (random and super-fibonacci).
    #[arg(long)]
    count: Option<usize>,
    /// Sampling method.
    #[arg(long, value_enum, default_value_t = SampleMethod::SuperFibonacci)]
    method: SampleMethod,
    /// Resolution level of the Hopf grid (0 to 6: 72 to 18.9 million rotations).
    #[arg(long)]
    level: Option<u32>,
    /// Seed of the random generator (random only).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[command(flatten)]
    output: OutputArgs,
}

/// `rot sample`.
pub fn sample(a: SampleArgs) -> io::Result<ExitCode> {
    let set: Vec<UnitQuaternion> = match (a.method, a.count, a.level) {
        (SampleMethod::Hopf, None, Some(level)) => match hopf_grid(level) {
            Ok(s) => s,
            Err(e) => return Ok(fail(e)),
        },
        (SampleMethod::Hopf, _, None) => {
            return Ok(fail("--method hopf needs --level L (72 * 8^L rotations)"));
        }
        (SampleMethod::Hopf, Some(_), Some(_)) => {
            return Ok(fail(
                "--method hopf takes --level, not --count (the grid size is 72 * 8^level)",
            ));
        }
        (_, None, _) => return Ok(fail("give the number of rotations with --count N")),
        (_, Some(_), Some(_)) => return Ok(fail("--level is only for --method hopf")),
        (SampleMethod::SuperFibonacci, Some(n), None) => super_fibonacci(n),
        (SampleMethod::Random, Some(n), None) => {
            let mut rng = rand::rngs::StdRng::seed_from_u64(a.seed);
            (0..n).map(|_| UniformRotation.sample(&mut rng)).collect()
        }
    };
    let mut w = match Writer::new(&a.output, Vec::new(), Vec::new()) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    for q in set {
        w.row(&[], q, &[])?;
    }
    w.out.flush()?;
    Ok(ExitCode::SUCCESS)
}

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
            number(line, 1, "weight", toks.first().copied())
        })? {
            Ok(w) => Some(w),
            Err(bad) => return Ok(report(&bad, "weights")),
        },
    };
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
