//! `rot rigid`: rigid displacements in space (SE(3)) in every form, applied to points,
//! composed, interpolated, averaged and fitted to point pairs. Same input, output, degree,
//! format and error rules as `rot convert` and `rot planar`.

mod align;
mod apply;
mod compose;
mod convert;
mod interpolate;
mod mean;

use crate::output::{self, Format, Group};
use crate::records::{RecordError, read_numbers, record_error};
use crate::repr::{FieldError, MATRIX_TOLERANCE};
use clap::{Args, Subcommand};
use rotkit::degrees::{radians_to_degrees, sin_cos_degrees, sind};
use rotkit::{
    AxisAngle, Displacement3, Error, Real, Screw, Twist3, UnitQuaternion, UnitVector3, Vector3,
};
use std::fmt;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;
use std::str::FromStr;

/// The `rot rigid` subcommands.
#[derive(Args)]
#[command(arg_required_else_help = true, after_help = format!("{FORMS}\n\n{EXAMPLES}"))]
pub struct RigidArgs {
    #[command(subcommand)]
    command: RigidCommand,
}

#[derive(Subcommand)]
enum RigidCommand {
    /// Convert displacements between forms: pose, pose-xyzw, matrix, twist, screw, dual-quat.
    Convert(convert::ConvertArgs),
    /// Displace points (or free vectors) read from stdin by one displacement given on the
    /// command line.
    Apply(apply::ApplyArgs),
    /// Compose a sequence of displacements (the lecture's order, or the body frame's).
    Compose(compose::ComposeArgs),
    /// Interpolate through timed keyframes: screw motion (ScLERP), decoupled, or a C2 spline.
    Interpolate(interpolate::InterpolateArgs),
    /// Average displacements read from stdin: the bi-invariant mean or the decoupled mean.
    Mean(mean::MeanArgs),
    /// The displacement (or similarity, --scale) that best maps one point set onto another,
    /// from point pairs, with the residual.
    Align(align::AlignArgs),
}

/// The forms and their number layouts, for the help texts.
const FORMS: &str = "\
A displacement rotates about the origin by R, then translates by t: p' = R p + t.

Forms (REPR) and their numbers, in this order:
  pose       w x y z tx ty tz           the rotation's unit quaternion (scalar first), then t
  pose-xyzw  x y z w tx ty tz           the same, the quaternion's scalar last (scipy, glam)
  matrix     m11 m12 ... m44            the homogeneous matrix [[R, t], [0 0 0 1]], 16 numbers
                                        row-major; its last row 0 0 0 1
  twist      wx wy wz vx vy vz          exponential coordinates, angular part first: move with
                                        angular velocity w and linear velocity v for unit time
  screw      ux uy uz px py pz angle d  Chasles: rotate by angle about the axis through p along
                                        u, slide d along u; p is the axis point nearest the
                                        origin. A pure translation is angle 0, its direction as
                                        u, d its length and p = 0 0 0 (the identity: all 0)
  dual-quat  rw rx ry rz dw dx dy dz    the unit dual quaternion q_r + eps q_d, q_d = t q_r / 2

Angles are radians, or degrees with --degrees: the twist's angular part wx wy wz (its length
is the angle) and the screw's angle; no other number changes.

Output is canonical: the quaternion and the dual quaternion's real part with w >= 0, the
twist's |w| <= pi, the screw's angle in (0, pi] (0 only for a pure translation).";

const EXAMPLES: &str = "\
Examples (no input file needed):
  rot rigid convert --from pose --to matrix,screw 0.7071067811865476 0 0 0.7071067811865476 1 2 3
  rot rigid convert --from screw --degrees --to pose,twist 0 0 1 1 0 0 90 0.5
  rot rigid compose --from twist --degrees 0 0 90 1 0 0 then 0 0 0 0 0 2 --to pose,screw
  echo 1 0 0 | rot rigid apply --from pose 0 0 0 1 0 0 5
  printf '0 1 0 0 0 0 0 0\\n1 0 0 0 1 2 0 2\\n' | rot rigid interpolate --at 0.25,0.5 --to pose,screw";

/// A spatial form named on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum RigidRepr {
    Pose,
    PoseXyzw,
    Matrix,
    Twist,
    Screw,
    DualQuat,
}

const EVERY: [RigidRepr; 6] = [
    RigidRepr::Pose,
    RigidRepr::PoseXyzw,
    RigidRepr::Matrix,
    RigidRepr::Twist,
    RigidRepr::Screw,
    RigidRepr::DualQuat,
];
/// `--to all`: every form, the scalar-last pose aside.
const ALL: [RigidRepr; 5] = [
    RigidRepr::Pose,
    RigidRepr::Matrix,
    RigidRepr::Twist,
    RigidRepr::Screw,
    RigidRepr::DualQuat,
];
const NAMES: &str = "pose, pose-xyzw, matrix, twist, screw, dual-quat";

impl RigidRepr {
    pub(crate) fn name(self) -> &'static str {
        match self {
            RigidRepr::Pose => "pose",
            RigidRepr::PoseXyzw => "pose-xyzw",
            RigidRepr::Matrix => "matrix",
            RigidRepr::Twist => "twist",
            RigidRepr::Screw => "screw",
            RigidRepr::DualQuat => "dual-quat",
        }
    }

    pub(crate) fn fields(self) -> &'static [&'static str] {
        match self {
            RigidRepr::Pose => &["w", "x", "y", "z", "tx", "ty", "tz"],
            RigidRepr::PoseXyzw => &["x", "y", "z", "w", "tx", "ty", "tz"],
            RigidRepr::Matrix => &[
                "m11", "m12", "m13", "m14", "m21", "m22", "m23", "m24", "m31", "m32", "m33", "m34",
                "m41", "m42", "m43", "m44",
            ],
            RigidRepr::Twist => &["wx", "wy", "wz", "vx", "vy", "vz"],
            RigidRepr::Screw => &["ux", "uy", "uz", "px", "py", "pz", "angle", "d"],
            RigidRepr::DualQuat => &["rw", "rx", "ry", "rz", "dw", "dx", "dy", "dz"],
        }
    }

    /// True for the fields converted by `--degrees`.
    fn is_angle(self, field: usize) -> bool {
        match self {
            RigidRepr::Twist => field < 3,
            RigidRepr::Screw => field == 6,
            _ => false,
        }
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

impl fmt::Display for RigidRepr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for RigidRepr {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        EVERY
            .into_iter()
            .find(|r| r.name() == s)
            .ok_or_else(|| format!("unknown rigid form '{s}' (expected one of: {NAMES})"))
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum ToRepr {
    One(RigidRepr),
    All,
}

fn parse_to(s: &str) -> Result<ToRepr, String> {
    if s == "all" {
        Ok(ToRepr::All)
    } else {
        s.parse().map(ToRepr::One)
    }
}

fn expand(to: &[ToRepr]) -> Vec<RigidRepr> {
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
    /// Input form: pose (w x y z tx ty tz), pose-xyzw (x y z w tx ty tz), matrix (16 numbers,
    /// row-major homogeneous, last row 0 0 0 1), twist (wx wy wz vx vy vz), screw (ux uy uz
    /// px py pz angle d), dual-quat (rw rx ry rz dw dx dy dz).
    #[arg(long, value_name = "REPR", default_value = "pose")]
    from: RigidRepr,
    /// Angles in degrees, in and out: the twist's wx wy wz (its angular part, whose length is
    /// the angle) and the screw's angle. No other number changes.
    #[arg(long)]
    degrees: bool,
    /// Accept a matrix whose rotation block is any matrix with positive determinant and use its
    /// nearest rotation (by default the block must be orthonormal to 1e-6; the last row must be
    /// 0 0 0 1 to 1e-6 either way).
    #[arg(long)]
    orthonormalize: bool,
}

/// The rules of reading, shared by the help texts.
const CHECKS_HELP: &str = "\
Checks: numbers must be finite. A pose's quaternion of any non-zero norm is normalised (zero is
an error). A matrix's last row must be 0 0 0 1 and its rotation block orthonormal with
determinant +1, both to 1e-6 (the error names the worst entry or constraint and by how much;
the block is then replaced by its nearest rotation); --orthonormalize accepts any block with
positive determinant. A dual quaternion's real part must have unit norm and be orthogonal to
the dual part, both to 1e-6. A screw's axis u is normalised; it may be 0 0 0 only for the
identity (angle 0 and d 0).";

// ---- reading ----------------------------------------------------------------------------

fn whole(message: String) -> FieldError {
    FieldError {
        field: None,
        message,
    }
}

/// `(I - R) p` for the rotation by `angle` degrees about the unit `n`, by Rodrigues' formula
/// `(I - R) p = (1 - cos) p_perp - sin (n x p)` with `p_perp = p - n (n . p)`, the sine and
/// cosine reduced exactly (`rotkit::degrees`: multiples of 90 give exact 0 and 1). `1 - cos` is
/// `2 sin^2(angle/2)` where the cosine is above 1/2 (no cancellation), `1 - cos` below. A large
/// `p` is scaled by a power of two (exact) so that the products cannot overflow.
fn fixed_point_offset_degrees(n: Vector3, angle: f64, p: Vector3) -> Vector3 {
    let sc = if p.max_abs() > 1.0 {
        p.max_abs().pow2_recip()
    } else {
        1.0
    };
    let p = p * sc;
    let (s, c) = sin_cos_degrees(angle);
    let one_minus_cos = if c > 0.5 {
        let h = sind(angle * 0.5);
        2.0 * h * h
    } else {
        1.0 - c
    };
    let perp = p - n * n.dot(p);
    (perp * one_minus_cos - n.cross(p) * s) / sc
}

/// Reads one displacement from exactly `repr.fields().len()` finite numbers.
fn read_displacement(
    repr: RigidRepr,
    x: &[f64],
    input: InputArgs,
) -> Result<Displacement3, FieldError> {
    let degrees = input.degrees;
    let other = |e: Error| whole(e.to_string());
    let arr = |k: usize| -> [f64; 8] {
        let mut a = [0.0; 8];
        a[..k].copy_from_slice(&x[..k]);
        a
    };
    let seven = |a: [f64; 8]| [a[0], a[1], a[2], a[3], a[4], a[5], a[6]];
    match repr {
        RigidRepr::Pose => Displacement3::from_pose_wxyz(seven(arr(7))).map_err(other),
        RigidRepr::PoseXyzw => Displacement3::from_pose_xyzw(seven(arr(7))).map_err(other),
        RigidRepr::Matrix => {
            let mut rows = [[0.0; 4]; 4];
            for (i, r) in rows.iter_mut().enumerate() {
                r.copy_from_slice(&x[4 * i..4 * i + 4]);
            }
            let r = if input.orthonormalize {
                Displacement3::from_homogeneous_nearest(rows)
            } else {
                Displacement3::from_homogeneous_with_tolerance(rows, MATRIX_TOLERANCE)
            };
            r.map_err(|e| match e {
                Error::NotHomogeneous { .. } => {
                    // Name the entry of the last row that is furthest from 0 0 0 1.
                    let want = [0.0, 0.0, 0.0, 1.0];
                    let worst = (0..4)
                        .max_by(|&i, &j| {
                            (x[12 + i] - want[i])
                                .abs()
                                .total_cmp(&(x[12 + j] - want[j]).abs())
                        })
                        .unwrap_or(0);
                    FieldError {
                        field: Some(13 + worst),
                        message: e.to_string(),
                    }
                }
                Error::NotOrthonormal { .. } => whole(format!(
                    "{e} (use --orthonormalize to take the nearest rotation)"
                )),
                _ => whole(e.to_string()),
            })
        }
        RigidRepr::Twist => {
            let w = Vector3::new(x[0], x[1], x[2]);
            let v = Vector3::new(x[3], x[4], x[5]);
            if !degrees {
                return Ok(Displacement3::exp(Twist3::new(w, v)));
            }
            let d = Displacement3::exp(Twist3::new(w * 1f64.to_radians(), v));
            // The rotation from the angle in degrees, reduced exactly (90 gives exact halves).
            match UnitVector3::from_vector(w) {
                Ok(n) => Ok(Displacement3::new(
                    UnitQuaternion::from_axis_angle_degrees(n, w.norm()),
                    d.translation(),
                )),
                Err(_) => Ok(d),
            }
        }
        RigidRepr::Screw => {
            let (u, p) = (
                Vector3::new(x[0], x[1], x[2]),
                Vector3::new(x[3], x[4], x[5]),
            );
            let (angle, along) = (x[6], x[7]);
            let Ok(axis) = UnitVector3::from_vector(u) else {
                if angle == 0.0 && along == 0.0 {
                    return Ok(Displacement3::IDENTITY);
                }
                return Err(whole(
                    "the screw axis ux uy uz is zero (or too small to normalise); only the \
                     identity (angle 0, d 0) may have no axis"
                        .into(),
                ));
            };
            if !degrees {
                return Displacement3::from_screw(Screw::Rotation {
                    axis,
                    point: p,
                    angle,
                    translation: along,
                })
                .map_err(other);
            }
            // Degrees: the rotation reduced exactly, then t = (I - R) p + d u.
            let q = UnitQuaternion::from_axis_angle_degrees(axis, angle);
            let n = axis.into_inner();
            let t = fixed_point_offset_degrees(n, angle, p) + n * along;
            if !t.is_finite() {
                return Err(whole(
                    "the translation overflows (beyond the largest finite f64)".into(),
                ));
            }
            Ok(Displacement3::new(q, t))
        }
        RigidRepr::DualQuat => Displacement3::from_dual_quaternion(arr(8)).map_err(other),
    }
}

/// Parses one displacement record of `from` (for `rot plot rigid`).
pub(crate) fn read_record<'a>(
    from: RigidRepr,
    degrees: bool,
    orthonormalize: bool,
    line: usize,
    toks: impl Iterator<Item = &'a str>,
    buf: &mut Vec<f64>,
) -> Result<Displacement3, RecordError> {
    let input = InputArgs {
        from,
        degrees,
        orthonormalize,
    };
    parse_displacement(input, line, toks, buf)
}

/// Parses one displacement record.
fn parse_displacement<'a>(
    input: InputArgs,
    line: usize,
    toks: impl Iterator<Item = &'a str>,
    buf: &mut Vec<f64>,
) -> Result<Displacement3, RecordError> {
    let fields = input.from.fields();
    read_numbers(&input.from, fields, line, toks, buf)?;
    read_displacement(input.from, buf, input)
        .map_err(|FieldError { field, message }| record_error(line, fields, field, message))
}

// ---- writing ----------------------------------------------------------------------------

/// Appends the numbers of `repr` for `d`; an error (for the record) when a number overflows.
fn write_numbers(
    d: &Displacement3,
    repr: RigidRepr,
    degrees: bool,
    out: &mut Vec<f64>,
) -> Result<(), String> {
    // Rounded once, so that the double nearest pi/2 prints as 90.
    let deg = |a: f64| if degrees { radians_to_degrees(a) } else { a };
    let start = out.len();
    match repr {
        RigidRepr::Pose => out.extend(d.to_pose_wxyz()),
        RigidRepr::PoseXyzw => out.extend(d.to_pose_xyzw()),
        RigidRepr::Matrix => out.extend(d.to_homogeneous().into_iter().flatten()),
        RigidRepr::Twist => {
            let xi = d.log();
            let w = xi.angular;
            if degrees {
                // The axis times the angle in degrees, as `rot convert --to rotvec` prints it
                // (a quarter turn prints 90).
                let aa = AxisAngle::from_quaternion(d.rotation());
                let n = aa.axis().map_or([0.0; 3], UnitVector3::to_array);
                let a = deg(aa.angle());
                out.extend(n.map(|c| c * a));
            } else {
                out.extend(w.to_array());
            }
            out.extend(xi.linear.to_array());
        }
        RigidRepr::Screw => match d.to_screw().map_err(|e| e.to_string())? {
            Screw::Rotation {
                axis,
                point,
                angle,
                translation,
            } => {
                out.extend(axis.to_array());
                out.extend(point.to_array());
                out.extend([deg(angle), translation]);
            }
            Screw::Translation(t) => {
                // Its direction as the axis and its length along it; the identity is all 0.
                match UnitVector3::from_vector(t) {
                    Ok(n) => {
                        let n = n.into_inner();
                        out.extend(n.to_array());
                        out.extend([0.0, 0.0, 0.0, 0.0, n.dot(t)]);
                    }
                    // Zero, or too small to normalise: the direction of the largest
                    // component scaled by a power of two (exact).
                    Err(_) if t == Vector3::ZERO => out.extend([0.0; 8]),
                    Err(_) => {
                        let p = t.max_abs().pow2_recip();
                        let s = t * p;
                        let n = s / s.norm();
                        out.extend(n.to_array());
                        out.extend([0.0, 0.0, 0.0, 0.0, n.dot(s) / p]);
                    }
                }
            }
        },
        RigidRepr::DualQuat => out.extend(d.to_dual_quaternion()),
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

/// Writes displacements under the requested forms, after optional leading single values (a
/// time) and before optional trailing ones (a scale, a residual), with reusable buffers.
struct Writer {
    to: Vec<RigidRepr>,
    groups: Vec<Group>,
    lead: usize,
    trail: usize,
    format: Format,
    degrees: bool,
    values: Vec<f64>,
    ryu: ryu::Buffer,
}

impl Writer {
    fn new(to: Vec<RigidRepr>, format: Format, degrees: bool) -> Self {
        Self::with_values(&[], to, Vec::new(), format, degrees)
    }

    /// A writer whose records start with the single values `lead` (e.g. `t`) and end with the
    /// groups `trail` (e.g. `rssd`, a velocity).
    fn with_values(
        lead: &[&str],
        to: Vec<RigidRepr>,
        trail: Vec<Group>,
        format: Format,
        degrees: bool,
    ) -> Self {
        let mut groups: Vec<Group> = lead.iter().map(|n| Group::new(*n, &[n])).collect();
        groups.extend(to.iter().map(|r| r.group(degrees)));
        let trail_len = trail.iter().map(Group::len).sum();
        groups.extend(trail);
        Self {
            to,
            groups,
            lead: lead.len(),
            trail: trail_len,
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
    fn prepare(&mut self, d: &Displacement3) -> Result<(), String> {
        self.prepare_with(&[], d, &[])
    }

    /// As [`prepare`](Self::prepare) with the leading and trailing values.
    fn prepare_with(
        &mut self,
        lead: &[f64],
        d: &Displacement3,
        trail: &[f64],
    ) -> Result<(), String> {
        debug_assert_eq!((lead.len(), trail.len()), (self.lead, self.trail));
        self.values.clear();
        self.values.extend(lead.iter().map(|v| v + 0.0));
        for &r in &self.to {
            write_numbers(d, r, self.degrees, &mut self.values)?;
        }
        let start = self.values.len();
        self.values.extend(trail);
        finite(&mut self.values[start..])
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

/// A record error for the whole record.
fn record_message(line: usize, message: String) -> RecordError {
    RecordError {
        line,
        field: None,
        message,
    }
}

/// Runs `rot rigid ...`.
pub fn run(args: RigidArgs) -> io::Result<ExitCode> {
    match args.command {
        RigidCommand::Convert(a) => convert::run(a),
        RigidCommand::Apply(a) => apply::run(a),
        RigidCommand::Compose(a) => compose::run(a),
        RigidCommand::Interpolate(a) => interpolate::run(a),
        RigidCommand::Mean(a) => mean::run(a),
        RigidCommand::Align(a) => align::run(a),
    }
}
