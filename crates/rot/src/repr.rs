//! The representations `rot` reads and writes, and their number layouts.

use rotkit::{
    AxisAngle, Error, EulerAngles, EulerConvention, Matrix3, Mrp, Rotation, RotationMatrix,
    RotationVector, UnitQuaternion, UnitVector3, Vector3,
};
use std::borrow::Cow;
use std::fmt;
use std::str::FromStr;

/// A representation named on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Repr {
    /// `quat`: w x y z (scalar first).
    Quat,
    /// `quat-xyzw`: x y z w (scalar last, as scipy).
    QuatXyzw,
    /// `matrix`: r11 r12 r13 r21 r22 r23 r31 r32 r33 (row-major).
    Matrix,
    /// `axis-angle`: nx ny nz angle.
    AxisAngle,
    /// `rotvec`: the rotation vector, angle times unit axis.
    Rotvec,
    /// `mrp`: modified Rodrigues parameters.
    Mrp,
    /// `euler:SEQ`: three Euler angles in the order applied; `ZYZ` intrinsic, `zyz` extrinsic.
    Euler(EulerConvention),
}

/// Every representation without a parameter, in the order `--to all` prints them.
pub const ALL: [Repr; 6] = [
    Repr::Quat,
    Repr::QuatXyzw,
    Repr::Matrix,
    Repr::AxisAngle,
    Repr::Rotvec,
    Repr::Mrp,
];

/// The list shown in help and error messages.
pub const NAMES: &str = "quat, quat-xyzw, matrix, axis-angle, rotvec, mrp, euler:SEQ";

impl Repr {
    /// The name as written on the command line (and as the JSON key).
    pub fn name(self) -> Cow<'static, str> {
        Cow::Borrowed(match self {
            Repr::Quat => "quat",
            Repr::QuatXyzw => "quat-xyzw",
            Repr::Matrix => "matrix",
            Repr::AxisAngle => "axis-angle",
            Repr::Rotvec => "rotvec",
            Repr::Mrp => "mrp",
            Repr::Euler(c) => return Cow::Owned(format!("euler:{c}")),
        })
    }

    /// The field names, in order (CSV headers and error messages).
    pub fn fields(self) -> &'static [&'static str] {
        match self {
            Repr::Quat => &["w", "x", "y", "z"],
            Repr::QuatXyzw => &["x", "y", "z", "w"],
            Repr::Matrix => &[
                "r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33",
            ],
            Repr::AxisAngle => &["nx", "ny", "nz", "angle"],
            Repr::Rotvec => &["x", "y", "z"],
            Repr::Mrp => &["x", "y", "z"],
            Repr::Euler(_) => &["angle1", "angle2", "angle3"],
        }
    }

    /// True for the fields that are angles (converted by `--degrees`).
    pub fn is_angle(self, field: usize) -> bool {
        match self {
            Repr::AxisAngle => field == 3,
            Repr::Euler(_) => true,
            _ => false,
        }
    }

    /// How many numbers one rotation takes.
    pub fn len(self) -> usize {
        self.fields().len()
    }
}

impl fmt::Display for Repr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

impl FromStr for Repr {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        if let Some(seq) = s.strip_prefix("euler:") {
            return seq
                .parse()
                .map(Repr::Euler)
                .map_err(|e| format!("'{s}': {e}"));
        }
        if s == "euler" {
            return Err("'euler' needs a sequence: euler:ZYZ (intrinsic, upper case) or euler:zyz (extrinsic, lower case)".into());
        }
        ALL.iter()
            .copied()
            .find(|r| r.name() == s)
            .ok_or_else(|| format!("unknown representation '{s}' (expected one of: {NAMES})"))
    }
}

/// A parsed rotation, kept in the representation it came in so that every output takes the
/// most direct conversion path.
#[derive(Clone, Copy, Debug)]
pub enum Rot {
    Quat(UnitQuaternion),
    Matrix(RotationMatrix),
    AxisAngle(AxisAngle),
    Rotvec(RotationVector),
    Mrp(Mrp),
    Euler(EulerAngles),
}

/// What went wrong with one record, before the line number is attached.
#[derive(Debug, PartialEq)]
pub struct FieldError {
    /// 1-based field index, or `None` for the record as a whole.
    pub field: Option<usize>,
    pub message: String,
}

/// Options that change how numbers are read.
#[derive(Clone, Copy, Debug, Default)]
pub struct ReadOptions {
    pub degrees: bool,
    pub orthonormalize: bool,
}

/// The CLI's tolerance on `|R^T R - I|` for accepted matrices.
pub const MATRIX_TOLERANCE: f64 = 1e-6;

fn whole(message: String) -> FieldError {
    FieldError {
        field: None,
        message,
    }
}

impl Rot {
    /// Builds a rotation from exactly `repr.len()` finite numbers.
    pub fn from_numbers(repr: Repr, x: &[f64], opts: ReadOptions) -> Result<Self, FieldError> {
        debug_assert_eq!(x.len(), repr.len());
        let deg = |a: f64| if opts.degrees { a.to_radians() } else { a };
        Ok(match repr {
            Repr::Quat | Repr::QuatXyzw => {
                let q = if repr == Repr::Quat {
                    UnitQuaternion::from_wxyz([x[0], x[1], x[2], x[3]])
                } else {
                    UnitQuaternion::from_xyzw([x[0], x[1], x[2], x[3]])
                };
                Rot::Quat(q.map_err(|e| whole(e.to_string()))?)
            }
            Repr::Matrix => {
                let m = Matrix3::from_rows([
                    [x[0], x[1], x[2]],
                    [x[3], x[4], x[5]],
                    [x[6], x[7], x[8]],
                ]);
                let r = if opts.orthonormalize {
                    RotationMatrix::from_matrix_nearest(m)
                } else {
                    RotationMatrix::from_matrix(m, MATRIX_TOLERANCE)
                };
                Rot::Matrix(r.map_err(|e| {
                    let hint = match e {
                        Error::NotOrthonormal { .. } => {
                            " (use --orthonormalize to take the nearest rotation)"
                        }
                        _ => "",
                    };
                    whole(format!("{e}{hint}"))
                })?)
            }
            Repr::AxisAngle => {
                let angle = deg(x[3]);
                if x[0] == 0.0 && x[1] == 0.0 && x[2] == 0.0 && angle == 0.0 {
                    // `0 0 0 0` is how `rot` writes the identity, whose axis is undefined.
                    Rot::AxisAngle(AxisAngle::identity())
                } else {
                    let n = UnitVector3::new(x[0], x[1], x[2]).map_err(|e| FieldError {
                        field: Some(1),
                        message: format!("{e} (only the identity, 0 0 0 0, may have a zero axis)"),
                    })?;
                    Rot::AxisAngle(AxisAngle::new(n, angle))
                }
            }
            Repr::Rotvec => {
                let v = Vector3::new(x[0], x[1], x[2]);
                let v = if opts.degrees {
                    v * 1f64.to_radians()
                } else {
                    v
                };
                Rot::Rotvec(RotationVector::new(v).map_err(|e| whole(e.to_string()))?)
            }
            Repr::Euler(c) => Rot::Euler(EulerAngles::new([deg(x[0]), deg(x[1]), deg(x[2])], c)),
            Repr::Mrp => Rot::Mrp(
                Mrp::new(Vector3::new(x[0], x[1], x[2])).map_err(|e| whole(e.to_string()))?,
            ),
        })
    }

    /// The rotation as a unit quaternion.
    pub fn quaternion(&self) -> UnitQuaternion {
        match self {
            Rot::Quat(q) => *q,
            Rot::Matrix(r) => r.to_quaternion(),
            Rot::AxisAngle(a) => a.to_quaternion(),
            Rot::Rotvec(v) => v.to_quaternion(),
            Rot::Mrp(p) => p.to_quaternion(),
            Rot::Euler(e) => e.to_quaternion(),
        }
    }

    fn matrix(&self) -> RotationMatrix {
        match self {
            Rot::Quat(q) => q.to_rotation_matrix(),
            Rot::Matrix(r) => *r,
            Rot::AxisAngle(a) => a.to_rotation_matrix(),
            Rot::Rotvec(v) => Rotation::to_rotation_matrix(*v),
            Rot::Mrp(p) => Rotation::to_rotation_matrix(*p),
            Rot::Euler(e) => e.to_rotation_matrix(),
        }
    }

    /// Appends the numbers of `repr` (canonical forms, DESIGN.md) to `out`.
    pub fn write_numbers(&self, repr: Repr, degrees: bool, out: &mut Vec<f64>) {
        let deg = |a: f64| if degrees { a.to_degrees() } else { a };
        let start = out.len();
        match repr {
            Repr::Quat => out.extend(self.quaternion().canonical().to_wxyz()),
            Repr::QuatXyzw => out.extend(self.quaternion().canonical().to_xyzw()),
            Repr::Matrix => out.extend(self.matrix().to_rows().into_iter().flatten()),
            Repr::AxisAngle => {
                let aa = AxisAngle::from_quaternion(self.quaternion());
                let n = aa.axis().map_or([0.0; 3], UnitVector3::to_array);
                out.extend(n);
                out.push(deg(aa.angle()));
            }
            Repr::Rotvec => {
                let v = RotationVector::from_quaternion(self.quaternion()).vector();
                let v = if degrees { v * 1f64.to_degrees() } else { v };
                out.extend(v.to_array());
            }
            Repr::Mrp => out.extend(Mrp::from_quaternion(self.quaternion()).vector().to_array()),
            Repr::Euler(c) => {
                out.extend(
                    EulerAngles::from_quaternion(self.quaternion(), c)
                        .angles()
                        .map(deg),
                );
            }
        }
        // Never print "-0": it parses back equal but reads as a sign error.
        for v in &mut out[start..] {
            *v += 0.0;
        }
    }
}
