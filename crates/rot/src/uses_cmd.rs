//! `rot interpolate`, `rot sample`, `rot mean`: the lecture's uses, from the command line.

use crate::output::{self, Format, Group};
use crate::records::{
    RecordError, check_increasing, fail, number, parse_record, read_records, tokens,
};
use crate::repr::{ReadOptions, Repr, Rot};
use clap::{Args, ValueEnum};
use rand::SeedableRng;
use rand::distr::Distribution;
use rotkit::uses::average::{chordal_mean, geodesic_mean, median};
use rotkit::uses::interpolate::{RotationSpline, Slerp, SplineEnds};
use rotkit::uses::sample::{UniformRotation, hopf_grid, super_fibonacci};
use rotkit::{UnitQuaternion, Vector3, VelocityFrame};

use std::io::{self, BufWriter, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Every record's value, without line numbers (see [`read_records`]).
fn read_all<R>(
    path: Option<&PathBuf>,
    parse: impl FnMut(usize, Vec<&str>) -> Result<R, RecordError>,
) -> io::Result<Result<Vec<R>, Vec<RecordError>>> {
    Ok(read_records(path, parse)?.map(|v| v.into_iter().map(|(_, r)| r).collect()))
}

fn report(bad: &[RecordError], what: &str) -> ExitCode {
    crate::records::report(bad, what, "nothing was written")
}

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
    /// Records written so far (for the message of one that cannot be).
    written: usize,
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
            written: 0,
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
        self.written += 1;
        if let Err(mut e) = output::check_finite(&self.groups, &self.values) {
            // Name the record: its number and, for a timed one, its time.
            e.context = match (self.groups.first(), lead.first()) {
                (Some(g), Some(t)) if g.name == "t" => {
                    format!(
                        "output record {} (t = {})",
                        self.written,
                        crate::records::num_text(*t)
                    )
                }
                _ => format!("output record {}", self.written),
            };
            return Err(e.into());
        }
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
    // Sets are built in memory (32 bytes a rotation): refuse sizes that cannot fit.
    const MAX_COUNT: usize = 50_000_000;
    if let Some(n) = a.count.filter(|&n| n > MAX_COUNT) {
        return Ok(fail(format!(
            "--count {n} is too large (at most {MAX_COUNT})"
        )));
    }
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

/// Timed rotations with their input lines, or every bad record.
type Timed = Result<(Vec<usize>, Vec<f64>, Vec<UnitQuaternion>), Vec<RecordError>>;

/// Reads `time` + rotation records, checking that the times increase strictly (an error names
/// the line and field).
fn read_timed(path: Option<&PathBuf>, from: Repr, opts: ReadOptions) -> io::Result<Timed> {
    let mut buf = Vec::new();
    let r = read_records(path, |line, toks| {
        let t = number(line, 1, "time", toks.first().copied())?;
        let rot = parse_record(from, line, toks.iter().skip(1).copied(), opts, &mut buf).map_err(
            |mut e| {
                e.field = e.field.map(|(i, n)| (i + 1, n));
                e
            },
        )?;
        Ok((t, rot.quaternion()))
    })?;
    Ok(r.and_then(|v| {
        let mut lines = Vec::with_capacity(v.len());
        let mut times = Vec::with_capacity(v.len());
        let mut qs = Vec::with_capacity(v.len());
        for (line, (t, q)) in v {
            lines.push(line);
            times.push(t);
            qs.push(q);
        }
        check_increasing(&lines, &times).map_err(|e| vec![e])?;
        Ok((lines, times, qs))
    }))
}

/// The error (exit status 2) when `n` samples are fewer than the `width` that the option
/// described by `why` needs; counted here because the library's count error speaks of keyframes.
fn too_few(n: usize, width: usize, why: &str) -> Option<ExitCode> {
    (n < width).then(|| fail(format!("{why} needs at least {width} samples, got {n}")))
}

fn velocity_frame(f: RateFrame) -> VelocityFrame {
    match f {
        RateFrame::Body => VelocityFrame::Body,
        RateFrame::Space => VelocityFrame::Space,
    }
}

#[derive(Args)]
#[command(after_long_help = "\
Input: one sample per line on stdin, the time and then the rotation in the --from
representation; times strictly increasing. Output: one line per sample, the time and the
angular velocity (x y z; degrees per unit time with --degrees).")]
pub struct DifferentiateArgs {
    /// Representation of the rotations.
    #[arg(long, value_name = "REPR")]
    from: Repr,
    /// Order of the finite differences: 2 (3 samples) or 4 (5 samples).
    #[arg(long, default_value_t = 4)]
    order: usize,
    /// Frame of the printed angular velocity.
    #[arg(long, value_enum, default_value_t = RateFrame::Body)]
    frame: RateFrame,
    /// Angles in degrees (input rotations and output rates).
    #[arg(long)]
    degrees: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

fn write_rows(
    format: Format,
    groups: &[Group],
    rows: impl Iterator<Item = Vec<f64>>,
) -> io::Result<()> {
    let mut out = BufWriter::new(io::stdout().lock());
    if format == Format::Csv {
        writeln!(out, "{}", output::csv_header(groups))?;
    }
    let mut ryu = ryu::Buffer::new();
    for (k, r) in rows.enumerate() {
        if let Err(mut e) = output::check_finite(groups, &r) {
            e.context = format!(
                "output record {} (t = {})",
                k + 1,
                crate::records::num_text(r[0])
            );
            out.flush()?;
            return Err(e.into());
        }
        output::write_record(&mut out, format, groups, &r, &mut ryu)?;
    }
    out.flush()
}

/// `rot differentiate`.
pub fn differentiate(a: DifferentiateArgs) -> io::Result<ExitCode> {
    let opts = ReadOptions {
        degrees: a.degrees,
        orthonormalize: false,
    };
    let (_, times, qs) = match read_timed(None, a.from, opts)? {
        Ok(x) => x,
        Err(bad) => return Ok(report(&bad, "samples")),
    };
    let width = match a.order {
        2 => 3,
        4 => 5,
        k => return Ok(fail(format!("--order {k}: the order is 2 or 4"))),
    };
    let why = format!("--order {} (a stencil of {width} samples)", a.order);
    if let Some(code) = too_few(times.len(), width, &why) {
        return Ok(code);
    }
    let w = match rotkit::uses::motion::angular_velocity_from_samples(
        &times,
        &qs,
        a.order,
        velocity_frame(a.frame),
    ) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    let scale = if a.degrees { 1f64.to_degrees() } else { 1.0 };
    let groups = [
        Group::new("t", &["t"]),
        Group::new("rate", &["x", "y", "z"]),
    ];
    write_rows(
        a.format,
        &groups,
        times.iter().zip(&w).map(|(t, w)| {
            let mut r = vec![*t];
            r.extend((*w * scale).to_array());
            r
        }),
    )?;
    Ok(ExitCode::SUCCESS)
}

/// Integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum IntegrateMethod {
    /// Fourth-order Magnus with rates interpolated at Gauss points (needs 4 or more samples).
    Magnus,
    /// Exact exponential per step, the rate held at its value at the start of the step.
    Exact,
}

#[derive(Args)]
#[command(after_long_help = "\
Input: one sample per line on stdin, the time and the angular velocity (x y z; degrees per unit
time with --degrees); times strictly increasing. Output: one line per sample, the time and the
rotation reached, starting from --initial (the identity by default) at the first time.")]
pub struct IntegrateArgs {
    /// Representation of --initial.
    #[arg(long, value_name = "REPR", default_value = "quat")]
    from: Repr,
    /// The rotation at the first time, in the --from representation (comma- or space-separated).
    #[arg(long, value_name = "NUMBERS", allow_hyphen_values = true)]
    initial: Option<String>,
    /// Frame of the angular velocities.
    #[arg(long, value_enum, default_value_t = RateFrame::Body)]
    frame: RateFrame,
    /// Integration method.
    #[arg(long, value_enum, default_value_t = IntegrateMethod::Magnus)]
    method: IntegrateMethod,
    #[command(flatten)]
    output: OutputArgs,
}

/// `rot integrate`.
pub fn integrate(a: IntegrateArgs) -> io::Result<ExitCode> {
    let opts = ReadOptions {
        degrees: a.output.degrees,
        orthonormalize: false,
    };
    let q0 = match &a.initial {
        None => UnitQuaternion::identity(),
        Some(s) => {
            let mut buf = Vec::new();
            match parse_record(a.from, 0, tokens(s).into_iter().flatten(), opts, &mut buf) {
                Ok(r) => r.quaternion(),
                Err(e) => return Ok(fail(format!("--initial: {e}"))),
            }
        }
    };
    let scale = if a.output.degrees {
        1f64.to_radians()
    } else {
        1.0
    };
    let rows = read_records(None, |line, toks| {
        let t = number(line, 1, "time", toks.first().copied())?;
        if toks.len() != 4 {
            return Err(RecordError {
                line,
                field: None,
                message: format!(
                    "a sample is the time and 3 rate components, got {} numbers",
                    toks.len()
                ),
            });
        }
        let names = ["x", "y", "z"];
        let mut w = [0.0; 3];
        for k in 0..3 {
            w[k] = number(line, k + 2, names[k], toks.get(k + 1).copied())? * scale;
        }
        Ok((t, Vector3::from_array(w)))
    })?;
    let (lines, (times, rates)): (Vec<usize>, (Vec<f64>, Vec<Vector3>)) = match rows {
        Ok(r) => r.into_iter().unzip(),
        Err(bad) => return Ok(report(&bad, "samples")),
    };
    if let Err(e) = check_increasing(&lines, &times) {
        return Ok(report(&[e], "samples"));
    }
    if a.method == IntegrateMethod::Magnus {
        let why = "--method magnus (rates interpolated through 4 samples)";
        if let Some(code) = too_few(times.len(), 4, why) {
            return Ok(code);
        }
    }
    let frame = velocity_frame(a.frame);
    let qs = match a.method {
        IntegrateMethod::Magnus => {
            match rotkit::uses::motion::integrate_magnus(q0, &times, &rates, frame) {
                Ok(q) => q,
                Err(e) => return Ok(fail(e)),
            }
        }
        IntegrateMethod::Exact => {
            let mut q = q0;
            let mut out = Vec::with_capacity(times.len());
            for k in 0..times.len() {
                if k > 0 {
                    q = rotkit::uses::motion::integrate_constant(
                        q,
                        rates[k - 1],
                        times[k] - times[k - 1],
                        frame,
                    );
                }
                out.push(q);
            }
            out
        }
    };
    let mut w = match Writer::new(&a.output, vec![Group::new("t", &["t"])], Vec::new()) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    for (t, q) in times.iter().zip(qs) {
        w.row(&[*t], q, &[])?;
    }
    w.out.flush()?;
    Ok(ExitCode::SUCCESS)
}

#[derive(Args)]
#[command(after_long_help = "\
Input: one sample per line on stdin, the time and the rotation in the --from representation;
times strictly increasing. Output: the smoothed sequence, one line per sample (time and
rotation). The filter is a local polynomial fit on the tangent space (Savitzky-Golay on the
rotation group): a wider --half-window removes more noise, a higher --degree follows faster
motion.")]
pub struct SmoothArgs {
    /// Representation of the input rotations.
    #[arg(long, value_name = "REPR")]
    from: Repr,
    /// Samples on each side of the one being smoothed (the strength).
    #[arg(long, default_value_t = 5)]
    half_window: usize,
    /// Degree of the local polynomial (below 2 half-window + 1).
    #[arg(long, default_value_t = 2)]
    degree: usize,
    #[command(flatten)]
    output: OutputArgs,
}

/// `rot smooth`.
pub fn smooth(a: SmoothArgs) -> io::Result<ExitCode> {
    let opts = ReadOptions {
        degrees: a.output.degrees,
        orthonormalize: false,
    };
    let (_, times, qs) = match read_timed(None, a.from, opts)? {
        Ok(x) => x,
        Err(bad) => return Ok(report(&bad, "samples")),
    };
    // The window is 2 half-window + 1 samples: a half-window that large cannot fit any input
    // (and 2 h + 1 would wrap).
    let Some(width) = a.half_window.checked_mul(2).and_then(|w| w.checked_add(1)) else {
        return Ok(fail(format!(
            "--half-window {} is too large: the window of 2 half-window + 1 samples overflows \
             (the input has {} sample(s))",
            a.half_window,
            times.len()
        )));
    };
    if a.degree >= width {
        return Ok(fail(format!(
            "--degree {} must be below the window size 2 half-window + 1 = {width}",
            a.degree
        )));
    }
    let why = format!("--half-window {} (a window of {width})", a.half_window);
    if let Some(code) = too_few(times.len(), width, &why) {
        return Ok(code);
    }
    let s = match rotkit::uses::smooth::smooth(&times, &qs, a.half_window, a.degree) {
        Ok(s) => s,
        Err(e) => return Ok(fail(e)),
    };
    let mut w = match Writer::new(&a.output, vec![Group::new("t", &["t"])], Vec::new()) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    for (t, q) in times.iter().zip(s) {
        w.row(&[*t], q, &[])?;
    }
    w.out.flush()?;
    Ok(ExitCode::SUCCESS)
}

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
