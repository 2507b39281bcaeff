//! The representations `rot` reads and writes, and their number layouts.

use rotkit::degrees::radians_to_degrees;
use rotkit::{
    AxisAngle, DavenportAxes, Error, EulerAngles, EulerAxes, EulerConvention, Frame, LockPolicy,
    Matrix3, Mrp, Rotation, RotationMatrix, RotationVector, UnitQuaternion, UnitVector3, Vector3,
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
    /// On output, at gimbal lock the determined sum or difference on the first angle.
    Euler(EulerConvention),
    /// `euler:SEQ` on output under `--lock split`: at gimbal lock the determined combination
    /// split equally between the outer angles.
    EulerSplit(EulerConvention),
    /// `euler:SEQ` with one or two axes (`euler:z`, `euler:ZX`): input only, as scipy's
    /// `from_euler` (extraction needs three axes, as its `as_euler`).
    EulerAxes(EulerAxes),
    /// `lock-distance:SEQ` (or `--lock-distance` after each `euler:SEQ`): radians from gimbal
    /// lock in that convention, in `[0, pi/2]`; an output only.
    LockDistance(EulerConvention),
    /// `davenport:intrinsic` or `davenport:extrinsic`: three angles about the axes of `--axes`.
    Davenport(Davenport),
    /// `angle`: the rotation's angle (magnitude) in `[0, pi]`; an output only.
    Angle,
}

/// The Davenport form: its frame from the name, its axes from `--axes` (filled in by
/// [`Repr::with_axes`] once the command line is read).
#[derive(Clone, Copy, Debug)]
pub struct Davenport {
    pub frame: Frame,
    pub axes: Option<DavenportAxes>,
}

// Axes are unit vectors of finite numbers, so `==` is an equivalence.
impl PartialEq for Davenport {
    fn eq(&self, other: &Self) -> bool {
        self.frame == other.frame && self.axes == other.axes
    }
}
impl Eq for Davenport {}

impl Davenport {
    fn frame_name(self) -> &'static str {
        match self.frame {
            Frame::Intrinsic => "davenport:intrinsic",
            Frame::Extrinsic => "davenport:extrinsic",
        }
    }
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
pub const NAMES: &str = "quat, quat-xyzw, matrix, axis-angle, rotvec, mrp, euler:SEQ, \
                         davenport:intrinsic, davenport:extrinsic, angle and \
                         lock-distance:SEQ (output only)";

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
            Repr::Euler(c) | Repr::EulerSplit(c) => return Cow::Owned(format!("euler:{c}")),
            Repr::EulerAxes(a) => return Cow::Owned(format!("euler:{a}")),
            Repr::LockDistance(c) => return Cow::Owned(format!("lock-distance:{c}")),
            Repr::Davenport(d) => d.frame_name(),
            Repr::Angle => "angle",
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
            Repr::Euler(_) | Repr::EulerSplit(_) | Repr::Davenport(_) => {
                &["angle1", "angle2", "angle3"]
            }
            Repr::EulerAxes(a) => &["angle1", "angle2", "angle3"][..a.len()],
            Repr::LockDistance(_) => &["distance"],
            Repr::Angle => &["angle"],
        }
    }

    /// True for the fields that are angles (converted by `--degrees`).
    pub fn is_angle(self, field: usize) -> bool {
        match self {
            Repr::AxisAngle => field == 3,
            Repr::Euler(_)
            | Repr::EulerSplit(_)
            | Repr::EulerAxes(_)
            | Repr::LockDistance(_)
            | Repr::Davenport(_)
            | Repr::Angle => true,
            _ => false,
        }
    }

    /// How many numbers one rotation takes.
    pub fn len(self) -> usize {
        self.fields().len()
    }

    /// The representation with the Davenport axes of `--axes` filled in; an error (for the
    /// command line) when a Davenport form has none.
    pub fn with_axes(self, axes: Option<[UnitVector3; 3]>) -> Result<Self, String> {
        let Repr::Davenport(d) = self else {
            return Ok(self);
        };
        let Some(axes) = axes else {
            return Err(format!(
                "{} needs its axes: --axes N1,N2,N3, each axis x, y, z, -x, -y, -z or three \
                 numbers (e.g. --axes x,y,x or --axes 1,1,0,0,0,1,1,-1,0)",
                d.frame_name()
            ));
        };
        let axes = DavenportAxes::new(axes, d.frame).map_err(|e| format!("--axes: {e}"))?;
        Ok(Repr::Davenport(Davenport {
            frame: d.frame,
            axes: Some(axes),
        }))
    }
}

impl Repr {
    /// The representation as an output; an error for the input-only forms with fewer than
    /// three Euler axes.
    pub fn output(self) -> Result<Self, String> {
        match self {
            Repr::EulerAxes(a) => Err(format!(
                "'euler:{a}': Euler angles are extracted in three-axis sequences only (as scipy's \
                 as_euler; a rotation is in general no product of {} elementary rotations): use \
                 e.g. euler:{}",
                a.len(),
                if a.frame() == Frame::Intrinsic {
                    "ZXZ"
                } else {
                    "zxz"
                }
            )),
            r => Ok(r),
        }
    }
}

/// `--lock`: how Euler outputs choose the outer angles at gimbal lock.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LockArg {
    /// The whole determined sum (or difference) on the first angle, the third 0 (as scipy).
    #[default]
    First,
    /// Split equally between the first and third angle.
    Split,
}

/// Applies `--lock` and `--lock-distance` to the outputs: Euler outputs take the policy, and
/// each is followed by its lock distance. An error when either is given and there is no
/// Euler output.
pub fn euler_options(
    reprs: &mut Vec<Repr>,
    lock: Option<LockArg>,
    distance: bool,
) -> Result<(), String> {
    let any = reprs
        .iter()
        .any(|r| matches!(r, Repr::Euler(_) | Repr::EulerSplit(_)));
    if !any && (lock.is_some() || distance) {
        let flag = if distance {
            "--lock-distance"
        } else {
            "--lock"
        };
        return Err(format!(
            "{flag} is for Euler outputs: name euler:SEQ (three axes) in --to"
        ));
    }
    let mut out = Vec::with_capacity(reprs.len() * 2);
    for &r in reprs.iter() {
        let r = match (r, lock) {
            (Repr::Euler(c), Some(LockArg::Split)) => Repr::EulerSplit(c),
            (Repr::EulerSplit(c), Some(LockArg::First)) => Repr::Euler(c),
            _ => r,
        };
        out.push(r);
        if let (true, Repr::Euler(c) | Repr::EulerSplit(c)) = (distance, r) {
            out.push(Repr::LockDistance(c));
        }
    }
    *reprs = out;
    Ok(())
}

/// The `--axes` option of the commands that read or write Davenport angles.
#[derive(clap::Args, Clone, Copy, Debug, Default)]
pub struct AxesArg {
    /// The Davenport axes n1,n2,n3 (for davenport:intrinsic / davenport:extrinsic): each axis
    /// x, y, z, -x, -y, -z or three numbers, all comma-separated, n1 . n2 = n2 . n3 = 0 (e.g.
    /// x,y,x or 1,1,0,0,0,1,1,-1,0).
    #[arg(long, value_name = "N1,N2,N3", value_parser = parse_axes, allow_hyphen_values = true)]
    pub axes: Option<[UnitVector3; 3]>,
}

impl AxesArg {
    /// `reprs` with the axes filled in; an error when a Davenport form has none, or when axes
    /// are given and no Davenport form uses them.
    pub fn fill(self, reprs: &mut [Repr]) -> Result<(), String> {
        let mut used = false;
        for r in reprs.iter_mut() {
            used |= matches!(r, Repr::Davenport(_));
            *r = r.with_axes(self.axes)?;
        }
        if self.axes.is_some() && !used {
            return Err(
                "--axes is for Davenport angles: name davenport:intrinsic or davenport:extrinsic in --from or --to"
                    .into(),
            );
        }
        Ok(())
    }
}

/// Parses `--axes`: three axes, each `x`, `y`, `z` (or negated) or three numbers, all
/// separated by commas (9 numbers, or letters for some of them: `x,0,1,1,z`). Each axis is
/// normalised; a zero axis is an error.
pub fn parse_axes(s: &str) -> Result<[UnitVector3; 3], String> {
    let mut numbers = Vec::new();
    for tok in s.split(',').map(str::trim) {
        let unit = match tok {
            "x" | "+x" => Some([1.0, 0.0, 0.0]),
            "y" | "+y" => Some([0.0, 1.0, 0.0]),
            "z" | "+z" => Some([0.0, 0.0, 1.0]),
            "-x" => Some([-1.0, 0.0, 0.0]),
            "-y" => Some([0.0, -1.0, 0.0]),
            "-z" => Some([0.0, 0.0, -1.0]),
            _ => None,
        };
        if let Some(u) = unit {
            if numbers.len() % 3 != 0 {
                return Err(format!(
                    "'{tok}' starts an axis in the middle of one: give each axis as a letter \
                     or as three numbers"
                ));
            }
            numbers.extend(u);
            continue;
        }
        let x: f64 = tok.parse().map_err(|_| {
            format!("'{tok}' is neither a number nor an axis (x, y, z, -x, -y, -z)")
        })?;
        if !x.is_finite() {
            return Err(format!("'{tok}' is not finite"));
        }
        numbers.push(x);
    }
    if numbers.len() != 9 {
        return Err(format!(
            "three axes are needed (9 numbers, or a letter x/y/z per axis), got {} numbers",
            numbers.len()
        ));
    }
    let mut axes = [UnitVector3::x_axis(); 3];
    for (i, a) in axes.iter_mut().enumerate() {
        let [x, y, z] = [numbers[3 * i], numbers[3 * i + 1], numbers[3 * i + 2]];
        *a = UnitVector3::new(x, y, z).map_err(|e| format!("axis {}: {e}", i + 1))?;
    }
    Ok(axes)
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
            let axes: EulerAxes = seq.parse().map_err(|e| format!("'{s}': {e}"))?;
            return Ok(axes.convention().map_or(Repr::EulerAxes(axes), Repr::Euler));
        }
        if let Some(seq) = s.strip_prefix("lock-distance:") {
            return seq.parse().map(Repr::LockDistance).map_err(|e| {
                format!("'{s}': {e} (lock-distance:SEQ takes a three-axis sequence)")
            });
        }
        if s == "lock-distance" {
            return Err(
                "'lock-distance' needs a sequence: lock-distance:ZYZ, or --lock-distance \
                        for a column after each euler:SEQ output"
                    .into(),
            );
        }
        if s.starts_with("davenport") {
            // Only the commands with --axes read this name (`parse_with_davenport`).
            return Err(format!(
                "'{s}': Davenport angles need --axes, which only rot convert, compose and apply take"
            ));
        }
        if s == "angle" {
            return Ok(Repr::Angle);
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

/// Parses a representation name, Davenport forms included (for the commands that take
/// `--axes`: their axes are filled in by [`AxesArg::fill`]).
pub fn parse_with_davenport(s: &str) -> Result<Repr, String> {
    if let Some(frame) = s.strip_prefix("davenport:") {
        let frame = match frame {
            "intrinsic" | "i" => Frame::Intrinsic,
            "extrinsic" | "e" => Frame::Extrinsic,
            _ => {
                return Err(format!(
                    "'{s}': the frame is intrinsic or extrinsic (davenport:intrinsic, davenport:extrinsic)"
                ));
            }
        };
        return Ok(Repr::Davenport(Davenport { frame, axes: None }));
    }
    if s == "davenport" {
        return Err("'davenport' needs a frame: davenport:intrinsic (R = R(n1,a) R(n2,b) R(n3,c)) or davenport:extrinsic (R = R(n3,c) R(n2,b) R(n1,a)), with --axes".into());
    }
    s.parse()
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
    /// A rotation given in degrees, both as the quaternion of its half angles and the matrix of
    /// its full angles, each from the exactly reduced degrees (`rotkit::degrees`): so that a
    /// quarter turn prints exact 0 and 1 in the matrix and equal components in the quaternion.
    Both(UnitQuaternion, RotationMatrix),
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
                    if opts.degrees {
                        Rot::Both(
                            UnitQuaternion::from_axis_angle_degrees(n, x[3]),
                            RotationMatrix::from_axis_angle_degrees(n, x[3]),
                        )
                    } else {
                        Rot::AxisAngle(AxisAngle::new(n, angle))
                    }
                }
            }
            Repr::Rotvec => {
                let v = Vector3::new(x[0], x[1], x[2]);
                let len = v.norm();
                if opts.degrees && len.is_finite() {
                    // Axis and angle in degrees, the angle reduced exactly.
                    return Ok(match UnitVector3::new(x[0], x[1], x[2]) {
                        Ok(n) => Rot::Both(
                            UnitQuaternion::from_axis_angle_degrees(n, len),
                            RotationMatrix::from_axis_angle_degrees(n, len),
                        ),
                        Err(_) => Rot::Quat(UnitQuaternion::identity()),
                    });
                }
                let v = if opts.degrees {
                    v * 1f64.to_radians()
                } else {
                    v
                };
                Rot::Rotvec(RotationVector::new(v).map_err(|e| whole(e.to_string()))?)
            }
            Repr::Euler(c) | Repr::EulerSplit(c) if opts.degrees => {
                let a = [x[0], x[1], x[2]];
                Rot::Both(
                    UnitQuaternion::from_euler_degrees(a, c),
                    RotationMatrix::from_euler_degrees(a, c),
                )
            }
            Repr::Euler(c) | Repr::EulerSplit(c) => {
                Rot::Euler(EulerAngles::new([x[0], x[1], x[2]], c))
            }
            Repr::EulerAxes(axes) => {
                // The three-axis form with zero trailing angles (exactly the same rotation).
                let e = axes.to_euler_angles(x).map_err(|e| whole(e.to_string()))?;
                if opts.degrees {
                    let c = e.convention();
                    Rot::Both(
                        UnitQuaternion::from_euler_degrees(e.angles(), c),
                        RotationMatrix::from_euler_degrees(e.angles(), c),
                    )
                } else {
                    Rot::Euler(e)
                }
            }
            Repr::LockDistance(_) => {
                return Err(whole(
                    "a lock distance is not a rotation: `lock-distance` is an output only".into(),
                ));
            }
            Repr::Davenport(d) => {
                let axes = d.axes.ok_or_else(|| {
                    whole("Davenport angles need --axes, which this command does not take".into())
                })?;
                let a = [x[0], x[1], x[2]];
                if opts.degrees {
                    Rot::Both(
                        axes.to_quaternion_degrees(a),
                        axes.to_rotation_matrix_degrees(a),
                    )
                } else {
                    Rot::Quat(axes.to_quaternion(a))
                }
            }
            Repr::Angle => {
                return Err(whole(
                    "an angle alone is not a rotation (it has no axis): `angle` is an output only"
                        .into(),
                ));
            }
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
            Rot::Both(q, _) => *q,
        }
    }

    /// The inverse rotation, in the same representation where that is exact (a matrix's
    /// transpose, a quaternion's conjugate, a negated vector), else as a quaternion.
    #[must_use]
    pub fn inverse(&self) -> Self {
        match self {
            Rot::Quat(q) => Rot::Quat(q.inverse()),
            Rot::Matrix(r) => Rot::Matrix(r.inverse()),
            Rot::Rotvec(v) => Rot::Rotvec(v.inverse()),
            Rot::Mrp(p) => Rot::Mrp(p.inverse()),
            Rot::Both(q, m) => Rot::Both(q.inverse(), m.inverse()),
            _ => Rot::Quat(self.quaternion().inverse()),
        }
    }

    /// The image of the point (or free vector) `p`: by the matrix itself for a matrix, through
    /// the quaternion otherwise.
    #[must_use]
    pub fn rotate(&self, p: Vector3) -> Vector3 {
        match self {
            Rot::Matrix(r) | Rot::Both(_, r) => *r * p,
            _ => self.quaternion().rotate(p),
        }
    }

    /// The rotation as a matrix.
    pub fn matrix(&self) -> RotationMatrix {
        match self {
            Rot::Quat(q) => q.to_rotation_matrix(),
            Rot::Matrix(r) => *r,
            Rot::AxisAngle(a) => a.to_rotation_matrix(),
            Rot::Rotvec(v) => Rotation::to_rotation_matrix(*v),
            Rot::Mrp(p) => Rotation::to_rotation_matrix(*p),
            Rot::Euler(e) => e.to_rotation_matrix(),
            Rot::Both(_, m) => *m,
        }
    }

    /// Appends the numbers of `repr` (canonical forms, docs/CONVENTIONS.md) to `out`.
    pub fn write_numbers(&self, repr: Repr, degrees: bool, out: &mut Vec<f64>) {
        // Rounded once, so that the double nearest pi/2 prints as 90.
        let deg = |a: f64| if degrees { radians_to_degrees(a) } else { a };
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
            Repr::Rotvec if degrees => {
                // The axis times the angle in degrees, so that a quarter turn prints 90.
                let aa = AxisAngle::from_quaternion(self.quaternion());
                let n = aa.axis().map_or([0.0; 3], UnitVector3::to_array);
                let a = deg(aa.angle());
                out.extend(n.map(|c| c * a));
            }
            Repr::Rotvec => {
                let v = RotationVector::from_quaternion(self.quaternion()).vector();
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
            Repr::EulerSplit(c) => {
                // The policy's only error is a non-finite hint; Split has none.
                let e = EulerAngles::from_quaternion_with(self.quaternion(), c, LockPolicy::Split)
                    .unwrap_or_else(|_| EulerAngles::from_quaternion(self.quaternion(), c));
                out.extend(e.angles().map(deg));
            }
            Repr::LockDistance(c) => {
                out.push(deg(
                    EulerAngles::from_quaternion(self.quaternion(), c).lock_distance()
                ));
            }
            // Not reached (`--to` refuses it, see `Repr::output`); NaN is never printed.
            Repr::EulerAxes(_) => out.extend([f64::NAN; 3]),
            Repr::Davenport(d) => match d.axes {
                Some(axes) => out.extend(axes.from_quaternion(self.quaternion()).0.map(deg)),
                // Not reached (the command line fills the axes in); NaN is never printed.
                None => out.extend([f64::NAN; 3]),
            },
            Repr::Angle => out.push(deg(self.quaternion().angle())),
        }
        // Never print "-0": it parses back equal but reads as a sign error.
        for v in &mut out[start..] {
            *v += 0.0;
        }
    }
}
