//! `rot planar`: planar displacements in every form of the lecture, applied to points and
//! composed. Same input, output, degree, format and error rules as `rot convert`.

use crate::compose::Order;
use crate::output::{self, Format, Group};
use crate::records::{RecordError, read_numbers, record_error, tokens};
use crate::repr::{FieldError, MATRIX_TOLERANCE};
use clap::{Args, Subcommand};
use rotkit::degrees::radians_to_degrees;
use rotkit::{Displacement2, Error, Pole, Twist2, Vector2};
use std::fmt;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;
use std::str::FromStr;

/// The `rot planar` subcommands.
#[derive(Args)]
#[command(after_long_help = FORMS_HELP)]
pub struct PlanarArgs {
    #[command(subcommand)]
    command: PlanarCommand,
}

#[derive(Subcommand)]
enum PlanarCommand {
    /// Convert planar displacements between forms: pose, pole, translation, matrix, twist.
    Convert(ConvertArgs),
    /// Displace points (or free vectors) read from stdin by one displacement given on the
    /// command line.
    Apply(ApplyArgs),
    /// Compose a sequence of displacements in the order given ("do x then y").
    Compose(ComposeArgs),
}

const FORMS_HELP: &str = "\
Forms (REPR), as the lecture gives them; a displacement rotates about the origin by theta, then
translates: p' = R(theta) p + (dx, dy).
  pose         dx dy theta          rotation about the origin, then translation (\"obvious idea 2\")
  pole         cx cy angle          rotation by angle about the fixed center (cx, cy) (\"obvious idea 1\")
  translation  dx dy                a pure translation (no fixed point)
  matrix       9 numbers, row-major the homogeneous matrix [[c, -s, dx], [s, c, dy], [0, 0, 1]]
  twist        vx vy omega          exponential coordinates: move with this velocity for unit time

Every displacement has a pose, a matrix and a twist (`--to all` prints those three). Only a
displacement that rotates has a pole, and only a pure translation has a translation form:
asking for the other is an error for that record. Angles are radians, or degrees with
--degrees; on output in (-pi, pi].";

/// A planar form named on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlanarRepr {
    Pose,
    Pole,
    Translation,
    Matrix,
    Twist,
}

const ALL: [PlanarRepr; 3] = [PlanarRepr::Pose, PlanarRepr::Matrix, PlanarRepr::Twist];
const NAMES: &str = "pose, pole, translation, matrix, twist";

impl PlanarRepr {
    fn name(self) -> &'static str {
        match self {
            PlanarRepr::Pose => "pose",
            PlanarRepr::Pole => "pole",
            PlanarRepr::Translation => "translation",
            PlanarRepr::Matrix => "matrix",
            PlanarRepr::Twist => "twist",
        }
    }

    fn fields(self) -> &'static [&'static str] {
        match self {
            PlanarRepr::Pose => &["dx", "dy", "theta"],
            PlanarRepr::Pole => &["cx", "cy", "angle"],
            PlanarRepr::Translation => &["dx", "dy"],
            PlanarRepr::Matrix => &[
                "m11", "m12", "m13", "m21", "m22", "m23", "m31", "m32", "m33",
            ],
            PlanarRepr::Twist => &["vx", "vy", "omega"],
        }
    }

    /// True for the fields converted by `--degrees`.
    fn is_angle(self, field: usize) -> bool {
        matches!(
            self,
            PlanarRepr::Pose | PlanarRepr::Pole | PlanarRepr::Twist
        ) && field == 2
    }

    fn group(self, degrees: bool) -> Group {
        let fields: Vec<String> = self
            .fields()
            .iter()
            .enumerate()
            .map(|(i, f)| {
                if degrees && self.is_angle(i) {
                    format!("{f}_deg")
                } else {
                    (*f).to_string()
                }
            })
            .collect();
        Group {
            name: self.name().to_string(),
            fields,
        }
    }
}

impl fmt::Display for PlanarRepr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for PlanarRepr {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        [
            PlanarRepr::Pose,
            PlanarRepr::Pole,
            PlanarRepr::Translation,
            PlanarRepr::Matrix,
            PlanarRepr::Twist,
        ]
        .into_iter()
        .find(|r| r.name() == s)
        .ok_or_else(|| format!("unknown planar form '{s}' (expected one of: {NAMES})"))
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum ToRepr {
    One(PlanarRepr),
    All,
}

fn parse_to(s: &str) -> Result<ToRepr, String> {
    if s == "all" {
        Ok(ToRepr::All)
    } else {
        s.parse().map(ToRepr::One)
    }
}

fn expand(to: &[ToRepr]) -> Vec<PlanarRepr> {
    let mut v = Vec::new();
    for t in to {
        match t {
            ToRepr::One(r) => v.push(*r),
            ToRepr::All => v.extend(ALL),
        }
    }
    v
}

/// How displacements are read.
#[derive(Args, Clone, Copy)]
struct InputArgs {
    /// Input form: pose (dx dy theta), pole (cx cy angle), translation (dx dy), matrix (9
    /// numbers, row-major homogeneous), twist (vx vy omega).
    #[arg(long, value_name = "REPR", default_value = "pose")]
    from: PlanarRepr,
    /// Angles in degrees (theta, the pole's angle, omega), in and out.
    #[arg(long)]
    degrees: bool,
    /// Accept a matrix whose rotation block is any matrix with positive determinant and use its
    /// nearest rotation (by default the block must be orthonormal to 1e-6).
    #[arg(long)]
    orthonormalize: bool,
}

#[derive(Args)]
#[command(after_long_help = CONVERT_HELP)]
struct ConvertArgs {
    #[command(flatten)]
    input: InputArgs,
    /// Output forms, comma-separated, printed in this order; `all` for pose,matrix,twist.
    #[arg(long, value_name = "REPR[,REPR...]", value_delimiter = ',', required = true, value_parser = parse_to)]
    to: Vec<ToRepr>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// One displacement's numbers; without them, displacements are read from stdin, one per
    /// line.
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true)]
    numbers: Vec<String>,
}

const CONVERT_HELP: &str = "\
Input: numbers on the command line are one displacement. Without them, stdin holds one per line,
numbers separated by spaces and/or commas; blank lines and lines starting with '#' are skipped.

Checks: numbers must be finite. A matrix's last row must be 0 0 1 and its rotation block
orthonormal with determinant +1, both to 1e-6 (the block is then replaced by its nearest
rotation); --orthonormalize accepts any block with positive determinant. A pole with angle 0 is
the identity.

Output: one line per input record, in input order; angles in (-pi, pi]. The pole is accurate
however small the angle (its center is then far away). Every number parses back to the same f64.

Errors: a bad record is reported on stderr with its line and field, and the exit status is 2.
Output stops at the first bad record, so that line i of the output is always record i of the
input; the rest of the input is still checked and every bad record is reported (the first 20 in
full).

Examples:
  rot planar convert --from pose --to pole,matrix --degrees 1 -1 90
  rot planar convert --from pole --to pose,twist 1 0 1.5707963267948966
  rot planar convert --from matrix --to pose --format json < matrices.txt";

#[derive(Args)]
#[command(after_long_help = APPLY_HELP)]
struct ApplyArgs {
    #[command(flatten)]
    input: InputArgs,
    /// Treat the input as free vectors (directions, differences of points): rotated, not
    /// translated.
    #[arg(long)]
    vectors: bool,
    /// Apply the inverse displacement (with the displacement ^B_A D: coordinates in B to
    /// coordinates in A).
    #[arg(long)]
    inverse: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// The displacement, in the --from form (required).
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true, required = true)]
    numbers: Vec<String>,
}

const APPLY_HELP: &str = "\
The displacement is given on the command line, in the --from form (default pose: dx dy theta).
Points are read from stdin, one `x y` per line (spaces and/or commas; blank and '#' lines
skipped), and written as `x' y'` with x' = R p + t (a point) or R p (--vectors).

Frames: the pose of frame A written in frame B is the displacement ^B_A D, which transforms
coordinates from A to B: ^B p = ^B_A D ^A p; --inverse goes from B to A.

Errors as for `rot planar convert`: a bad point is reported with its line and field, output stops
before it, exit status 2.

Examples:
  rot planar apply --degrees 1 2 90 < points.txt
  rot planar apply --from pole --degrees 1 0 180 < points.txt
  rot planar apply --from matrix 0 -1 1 1 0 2 0 0 1 --vectors < directions.txt";

#[derive(Args)]
#[command(after_long_help = COMPOSE_HELP)]
struct ComposeArgs {
    #[command(flatten)]
    input: InputArgs,
    /// Output forms, comma-separated; `all` for pose,matrix,twist.
    #[arg(long, value_name = "REPR[,REPR...]", value_delimiter = ',', default_value = "pose", value_parser = parse_to)]
    to: Vec<ToRepr>,
    /// Print every partial composition {D1; ...; Di}, one line per input record, instead of the
    /// final one only.
    #[arg(long)]
    running: bool,
    /// The frame each next displacement is in: fixed (the lecture's {D1; D2} = D2 D1) or body
    /// (D1 D2: odometry, each step from where the robot is).
    #[arg(long, value_enum, default_value_t = Order::Fixed)]
    order: Order,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Displacements separated by the word `then`; without them, read from stdin, one per line.
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true)]
    numbers: Vec<String>,
}

const COMPOSE_HELP: &str = "\
Composes the displacements in the order given, the lecture's {D1; D2; ...; Dn}: first D1, then
D2, and so on, which is the matrix product Dn ... D2 D1: each next displacement in the fixed
frame. With --order body each next displacement is in the frame the previous ones moved (the
robot's), the product D1 D2 ... Dn: odometry, \"drive 1, then turn, then drive 2 from where I
am\". Without --running one record is printed, the whole composition (the identity for no
input); with --running line i is the composition of records 1 to i, as an odometer prints it.

Input: on the command line, the displacements separated by the word `then`; otherwise stdin, one
per line. Errors as for `rot planar convert` (without --running nothing is printed if any record
is bad).

Examples:
  rot planar compose --degrees 0 0 90 then 1 0 0
  rot planar compose --from twist --running < steps.txt
  rot planar compose --order body --running --degrees < odometry-steps.txt";

/// Runs `rot planar ...`.
pub fn run(args: PlanarArgs) -> io::Result<ExitCode> {
    match args.command {
        PlanarCommand::Convert(a) => convert(a),
        PlanarCommand::Apply(a) => apply(a),
        PlanarCommand::Compose(a) => compose(a),
    }
}

// ---- reading ----------------------------------------------------------------------------

fn whole(message: String) -> FieldError {
    FieldError {
        field: None,
        message,
    }
}

fn read_displacement(
    repr: PlanarRepr,
    x: &[f64],
    input: InputArgs,
) -> Result<Displacement2, FieldError> {
    let degrees = input.degrees;
    let matrix_hint = |e: Error| {
        let hint = match e {
            Error::NotOrthonormal { .. } => " (use --orthonormalize to take the nearest rotation)",
            _ => "",
        };
        whole(format!("{e}{hint}"))
    };
    let other = |e: Error| whole(e.to_string());
    match repr {
        // Degrees reduced exactly (rotkit::degrees): quarter turns give exact 0 and 1.
        PlanarRepr::Pose if degrees => {
            Displacement2::from_pose_degrees(x[0], x[1], x[2]).map_err(other)
        }
        PlanarRepr::Pose => Displacement2::from_pose(x[0], x[1], x[2]).map_err(other),
        PlanarRepr::Pole if degrees => {
            Displacement2::from_rotation_about_degrees(Vector2::new(x[0], x[1]), x[2])
                .map_err(other)
        }
        PlanarRepr::Pole => {
            Displacement2::from_rotation_about(Vector2::new(x[0], x[1]), x[2]).map_err(other)
        }
        PlanarRepr::Translation => Ok(Displacement2::from_translation(Vector2::new(x[0], x[1]))),
        PlanarRepr::Matrix => {
            let rows = [[x[0], x[1], x[2]], [x[3], x[4], x[5]], [x[6], x[7], x[8]]];
            if input.orthonormalize {
                Displacement2::from_homogeneous_nearest(rows).map_err(other)
            } else {
                Displacement2::from_homogeneous_with_tolerance(rows, MATRIX_TOLERANCE)
                    .map_err(matrix_hint)
            }
        }
        PlanarRepr::Twist if degrees => Ok(Displacement2::exp_degrees(x[0], x[1], x[2])),
        PlanarRepr::Twist => Ok(Displacement2::exp(Twist2::new(x[0], x[1], x[2]))),
    }
}

/// Parses one displacement record.
fn parse_displacement<'a>(
    input: InputArgs,
    line: usize,
    toks: impl Iterator<Item = &'a str>,
    buf: &mut Vec<f64>,
) -> Result<Displacement2, RecordError> {
    let fields = input.from.fields();
    read_numbers(&input.from, fields, line, toks, buf)?;
    read_displacement(input.from, buf, input)
        .map_err(|FieldError { field, message }| record_error(line, fields, field, message))
}

// ---- writing ----------------------------------------------------------------------------

/// Appends the numbers of `repr` for `d`; an error (for the record) when the form does not
/// exist for this displacement or a number overflows.
fn write_numbers(
    d: &Displacement2,
    repr: PlanarRepr,
    degrees: bool,
    out: &mut Vec<f64>,
) -> Result<(), String> {
    // Rounded once, so that the double nearest pi/2 prints as 90.
    let deg = |a: f64| if degrees { radians_to_degrees(a) } else { a };
    let start = out.len();
    match repr {
        PlanarRepr::Pose => {
            let [x, y, t] = d.to_pose();
            out.extend([x, y, deg(t)]);
        }
        PlanarRepr::Pole => match d.to_pole().map_err(|e| e.to_string())? {
            Pole::Rotation { center, angle } => out.extend([center.x, center.y, deg(angle)]),
            Pole::Translation(t) => {
                return Err(format!(
                    "a pure translation (by {}, {}) has no pole (no fixed point); use --to pose or translation",
                    t.x, t.y
                ));
            }
        },
        PlanarRepr::Translation => match d.as_translation() {
            Some(t) => out.extend([t.x, t.y]),
            None => {
                return Err(format!(
                    "not a pure translation: it also rotates by {} {}; use --to pose or pole",
                    deg(d.angle()),
                    if degrees { "degrees" } else { "rad" }
                ));
            }
        },
        PlanarRepr::Matrix => out.extend(d.to_homogeneous().into_iter().flatten()),
        PlanarRepr::Twist => {
            let xi = d.log();
            out.extend([xi.vx, xi.vy, deg(xi.omega)]);
        }
    }
    finite(&mut out[start..])
}

/// Checks that every number is finite and turns -0 into 0 (it reads as a sign error).
fn finite(values: &mut [f64]) -> Result<(), String> {
    if values.iter().any(|v| !v.is_finite()) {
        return Err("the result overflows (a number is beyond the largest finite f64)".into());
    }
    for v in values {
        *v += 0.0;
    }
    Ok(())
}

/// Writes displacements under the requested forms, with reusable buffers.
struct Writer {
    to: Vec<PlanarRepr>,
    groups: Vec<Group>,
    format: Format,
    degrees: bool,
    values: Vec<f64>,
    ryu: ryu::Buffer,
}

impl Writer {
    fn new(to: Vec<PlanarRepr>, format: Format, degrees: bool) -> Self {
        let groups = to.iter().map(|r| r.group(degrees)).collect();
        Self {
            to,
            groups,
            format,
            degrees,
            values: Vec::new(),
            ryu: ryu::Buffer::new(),
        }
    }

    fn header(&self, out: &mut impl Write) -> io::Result<()> {
        if self.format == Format::Csv {
            writeln!(out, "{}", output::csv_header(&self.groups))?;
        }
        Ok(())
    }

    /// The numbers of one record, or the message of why it cannot be written.
    fn prepare(&mut self, d: &Displacement2) -> Result<(), String> {
        self.values.clear();
        for &r in &self.to {
            write_numbers(d, r, self.degrees, &mut self.values)?;
        }
        Ok(())
    }

    fn write(&mut self, out: &mut impl Write) -> io::Result<()> {
        output::write_record(out, self.format, &self.groups, &self.values, &mut self.ryu)
    }
}

fn stdout() -> BufWriter<io::StdoutLock<'static>> {
    BufWriter::with_capacity(1 << 16, io::stdout().lock())
}

/// The exit status of a single record given on the command line.
fn single(r: Result<(), RecordError>) -> ExitCode {
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("rot: {e}");
            ExitCode::from(2)
        }
    }
}

// ---- the commands -----------------------------------------------------------------------

fn convert(a: ConvertArgs) -> io::Result<ExitCode> {
    let mut w = Writer::new(expand(&a.to), a.format, a.input.degrees);
    let mut out = stdout();
    w.header(&mut out)?;
    let mut buf = Vec::new();
    let input = a.input;
    let mut one = |line: usize,
                   toks: &mut dyn Iterator<Item = &str>,
                   writing: bool,
                   out: &mut BufWriter<io::StdoutLock<'static>>|
     -> io::Result<Result<(), RecordError>> {
        let d = match parse_displacement(input, line, toks, &mut buf) {
            Ok(d) => d,
            Err(e) => return Ok(Err(e)),
        };
        if let Err(message) = w.prepare(&d) {
            return Ok(Err(RecordError {
                line,
                field: None,
                message,
            }));
        }
        if writing {
            w.write(out)?;
        }
        Ok(Ok(()))
    };
    if !a.numbers.is_empty() {
        let joined = a.numbers.join(" ");
        let mut toks = tokens(&joined).into_iter().flatten();
        let r = one(0, &mut toks, true, &mut out)?;
        out.flush()?;
        return Ok(single(r));
    }
    let bad = crate::records::each_stdin_record(|line, toks, writing| {
        one(line, toks, writing, &mut out)
    })?;
    out.flush()?;
    Ok(crate::records::finish(
        bad,
        "output stops before the first bad record",
    ))
}

fn apply(a: ApplyArgs) -> io::Result<ExitCode> {
    let joined = a.numbers.join(" ");
    let toks = tokens(&joined).into_iter().flatten();
    let mut buf = Vec::new();
    let d = match parse_displacement(a.input, 0, toks, &mut buf) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("rot: {e}");
            return Ok(ExitCode::from(2));
        }
    };
    let d = if a.inverse { d.inverse() } else { d };
    const POINT: &[&str] = &["x", "y"];
    let name = if a.vectors { "vector" } else { "point" };
    let groups = [Group::new(name, POINT)];
    let mut out = stdout();
    if a.format == Format::Csv {
        writeln!(out, "{}", output::csv_header(&groups))?;
    }
    let mut ryu = ryu::Buffer::new();
    let bad = crate::records::each_stdin_record(|line, toks, writing| {
        if let Err(e) = read_numbers(&name, POINT, line, toks, &mut buf) {
            return Ok(Err(e));
        }
        let p = Vector2::new(buf[0], buf[1]);
        let q = if a.vectors {
            d.transform_vector(p)
        } else {
            d.transform_point(p)
        };
        let mut v = q.to_array();
        if let Err(message) = finite(&mut v) {
            return Ok(Err(RecordError {
                line,
                field: None,
                message,
            }));
        }
        if writing {
            output::write_record(&mut out, a.format, &groups, &v, &mut ryu)?;
        }
        Ok(Ok(()))
    })?;
    out.flush()?;
    Ok(crate::records::finish(
        bad,
        "output stops before the first bad record",
    ))
}

fn compose(a: ComposeArgs) -> io::Result<ExitCode> {
    let mut w = Writer::new(expand(&a.to), a.format, a.input.degrees);
    let mut out = stdout();
    w.header(&mut out)?;
    let mut buf = Vec::new();
    let mut total = Displacement2::identity();
    let (input, running, order) = (a.input, a.running, a.order);
    // Composes one more record, {total; d}; writes it with --running.
    let mut one = |line: usize,
                   toks: &mut dyn Iterator<Item = &str>,
                   writing: bool,
                   out: &mut BufWriter<io::StdoutLock<'static>>|
     -> io::Result<Result<(), RecordError>> {
        let d = match parse_displacement(input, line, toks, &mut buf) {
            Ok(d) => d,
            Err(e) => return Ok(Err(e)),
        };
        total = match order {
            Order::Fixed => d * total,
            Order::Body => total * d,
        };
        if running {
            if let Err(message) = w.prepare(&total) {
                return Ok(Err(RecordError {
                    line,
                    field: None,
                    message,
                }));
            }
            if writing {
                w.write(out)?;
            }
        }
        Ok(Ok(()))
    };
    let mut bad = 0usize;
    if !a.numbers.is_empty() {
        // Displacements on the command line, separated by `then`.
        for (k, chunk) in a.numbers.split(|s| s == "then").enumerate() {
            let joined = chunk.join(" ");
            let mut toks = tokens(&joined).into_iter().flatten();
            if let Err(mut e) = one(0, &mut toks, bad == 0, &mut out)? {
                e.message = format!("displacement {}: {}", k + 1, e.message);
                crate::records::report_one(&mut bad, &e);
            }
        }
    } else {
        bad = crate::records::each_stdin_record(|line, toks, writing| {
            one(line, toks, writing, &mut out)
        })?;
    }
    if bad == 0 && !running {
        match w.prepare(&total) {
            Ok(()) => w.write(&mut out)?,
            Err(message) => {
                out.flush()?;
                eprintln!("rot: the composition: {message}");
                return Ok(ExitCode::from(2));
            }
        }
    }
    out.flush()?;
    let stopped = if running {
        "output stops before the first bad record"
    } else {
        "no composition printed"
    };
    Ok(crate::records::finish(bad, stopped))
}
