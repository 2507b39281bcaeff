//! How each type prints: `Display` for every value type, and the row-wise `Debug` of the
//! matrices.
//!
//! Each number is formatted with the caller's formatter, so precision (`{:.3}`), width
//! (`{:8.3}`: per number, which aligns matrix columns) and sign (`{:+}`) apply to every entry;
//! plain `{}` prints each number in the shortest form that reads back to the same value. Names
//! (conventions, frames) take the width but are never cut by a precision. `core::fmt` only, no
//! allocation.
//!
//! ```
//! use rotkit::{Displacement2, RotationMatrix, UnitQuaternion, UnitVector3};
//! let q = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), std::f64::consts::FRAC_PI_2);
//! assert_eq!(format!("{q:.3}"), "wxyz(0.707, 0.707, 0.000, 0.000)");
//! let r = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])?;
//! assert_eq!(format!("{r:#4.1}"), "[[ 1.0,  0.0,  0.0],\n [ 0.0,  0.0, -1.0],\n [ 0.0,  1.0,  0.0]]");
//! assert_eq!(format!("{r:?}"), "RotationMatrix { rows: [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]] }");
//! assert_eq!(Displacement2::from_pose(1.0, 2.0, 0.5)?.to_string(), "pose(1, 2, 0.5)");
//! # Ok::<(), rotkit::Error>(())
//! ```
//!
//! [`Debug`](core::fmt::Debug) of [`Matrix3`] and [`RotationMatrix`] prints rows too
//! (`RotationMatrix { rows: [[..], [..], [..]] }`); that of [`Error`](crate::Error) is its
//! message.
//!
//! | type | printed with `{:.1}` |
//! |---|---|
//! | [`Vector3`], [`UnitVector3`], [`Vector2`] | `(1.0, 2.0, 3.0)`, `(1.0, 2.0)` |
//! | [`Matrix3`], [`RotationMatrix`] | `[[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]` (rows; `{:#}` one row per line) |
//! | [`UnitQuaternion`] | `wxyz(0.7, 0.7, 0.0, 0.0)` (scalar first, as [`UnitQuaternion::from_wxyz`]) |
//! | [`AxisAngle`] | `rot((1.0, 0.0, 0.0), 0.5)` (the lecture's `rot(n, theta)`); `rot(no axis, 0.0)` at angle 0 |
//! | [`RotationVector`], [`Mrp`], [`AngularVelocity`] | `rotvec(0.0, 0.0, 0.5)`, `mrp(..)`, `omega(..)` |
//! | [`EulerAngles`] | `ZYZ(0.1, 0.2, 0.3)` (upper case intrinsic, lower case extrinsic) |
//! | [`Axis`], [`Sequence`], [`Frame`], [`GimbalLock`], [`VelocityFrame`] | `X`, `ZYZ`, `intrinsic`, `sum`, `body` |
//! | [`DavenportAxes`] | `intrinsic axes (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)` |
//! | [`Rotation2`] | `rot(0.5)` (the angle) |
//! | [`Displacement2`] | `pose(1.0, 2.0, 0.5)`: `(dx, dy, theta)` |
//! | [`Twist2`] | `twist(1.0, 0.0, 0.5)`: `(vx, vy, omega)` |
//! | [`Pole`] | `pole((1.0, 2.0), 0.5)` (center, angle) or `translation(1.0, 2.0)` |
//! | [`Alignment`] | `wxyz(1.0, 0.0, 0.0, 0.0), rssd 0.0` |

use crate::spatial::{Axis, Frame, GimbalLock, Sequence};
use crate::uses::align::Alignment;
use crate::{
    AngularVelocity, AxisAngle, DavenportAxes, Displacement2, EulerAngles, Matrix3, Mrp, Pole,
    Real, Rotation2, RotationMatrix, RotationVector, Twist2, UnitQuaternion, UnitVector3, Vector2,
    Vector3, VelocityFrame,
};
use core::fmt::{self, Alignment as Align, Display, Formatter, Write};

// `open a, b, c close`, each number with the caller's options.
fn list<T: Display>(f: &mut Formatter<'_>, open: &str, xs: &[T], close: char) -> fmt::Result {
    f.write_str(open)?;
    for (i, x) in xs.iter().enumerate() {
        if i > 0 {
            f.write_str(", ")?;
        }
        Display::fmt(&x, f)?;
    }
    f.write_char(close)
}

// `name(a, b, c)`.
fn tuple<T: Display>(f: &mut Formatter<'_>, name: &str, xs: &[T]) -> fmt::Result {
    f.write_str(name)?;
    list(f, "(", xs, ')')
}

// Rows `[[..], [..], [..]]`; the alternate form (`{:#}`) puts each row on its own line.
fn rows<T: Display>(f: &mut Formatter<'_>, m: &[[T; 3]; 3]) -> fmt::Result {
    let sep = if f.alternate() { ",\n " } else { ", " };
    f.write_char('[')?;
    for (i, row) in m.iter().enumerate() {
        if i > 0 {
            f.write_str(sep)?;
        }
        list(f, "[", row, ']')?;
    }
    f.write_char(']')
}

// A name padded to the width, never cut: `Formatter::pad` would take a precision meant for the
// numbers of an enclosing value as a maximum length.
fn name(f: &mut Formatter<'_>, s: &str) -> fmt::Result {
    let len = s.chars().count();
    let fill = match f.width() {
        Some(w) if w > len => w - len,
        _ => return f.write_str(s),
    };
    let (before, after) = match f.align() {
        Some(Align::Right) => (fill, 0),
        Some(Align::Center) => (fill / 2, fill - fill / 2),
        _ => (0, fill),
    };
    let c = f.fill();
    for _ in 0..before {
        f.write_char(c)?;
    }
    f.write_str(s)?;
    for _ in 0..after {
        f.write_char(c)?;
    }
    Ok(())
}

/// `(x, y, z)`.
///
/// ```
/// let v = rotkit::Vector3::new(1.0, -0.5, 0.25);
/// assert_eq!(v.to_string(), "(1, -0.5, 0.25)");
/// assert_eq!(format!("{v:.2}"), "(1.00, -0.50, 0.25)");
/// ```
impl<T: Real> Display for Vector3<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        tuple(f, "", &[self.x, self.y, self.z])
    }
}

/// `(x, y, z)`, as [`Vector3`].
///
/// ```
/// assert_eq!(rotkit::UnitVector3::<f64>::z_axis().to_string(), "(0, 0, 1)");
/// ```
impl<T: Real> Display for UnitVector3<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        Display::fmt(&self.into_inner(), f)
    }
}

/// `(x, y)`.
///
/// ```
/// assert_eq!(format!("{:.1}", rotkit::Vector2::new(1.0, 2.0)), "(1.0, 2.0)");
/// ```
impl<T: Real> Display for Vector2<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        tuple(f, "", &[self.x, self.y])
    }
}

/// Rows, `[[m11, m12, m13], [m21, m22, m23], [m31, m32, m33]]`; `{:#}` puts one row per line.
///
/// ```
/// let m = rotkit::Matrix3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
/// assert_eq!(m.to_string(), "[[1, 2, 3], [4, 5, 6], [7, 8, 9]]");
/// assert_eq!(format!("{m:#.1}"), "[[1.0, 2.0, 3.0],\n [4.0, 5.0, 6.0],\n [7.0, 8.0, 9.0]]");
/// ```
impl<T: Real> Display for Matrix3<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        rows(f, &self.to_rows())
    }
}

/// Rows, as [`Matrix3`]: `{:#}` puts one row per line.
///
/// ```
/// use rotkit::RotationMatrix;
/// let r = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])?;
/// assert_eq!(r.to_string(), "[[1, 0, 0], [0, 0, -1], [0, 1, 0]]");
/// # Ok::<(), rotkit::Error>(())
/// ```
impl<T: Real> Display for RotationMatrix<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        rows(f, &self.to_rows())
    }
}

/// By rows (the storage is by columns), so that it reads as the matrix is written.
///
/// ```
/// let m = rotkit::Matrix3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
/// assert_eq!(format!("{m:?}"), "Matrix3 { rows: [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]] }");
/// ```
impl<T: Real> fmt::Debug for Matrix3<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        f.debug_struct("Matrix3")
            .field("rows", &self.to_rows())
            .finish()
    }
}

/// By rows, as [`Matrix3`]'s `Debug`.
///
/// ```
/// use rotkit::RotationMatrix;
/// let r = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])?;
/// assert_eq!(
///     format!("{r:?}"),
///     "RotationMatrix { rows: [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]] }"
/// );
/// # Ok::<(), rotkit::Error>(())
/// ```
impl<T: Real> fmt::Debug for RotationMatrix<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        f.debug_struct("RotationMatrix")
            .field("rows", &self.to_rows())
            .finish()
    }
}

/// `wxyz(w, x, y, z)`: the scalar first, the order named as in
/// [`from_wxyz`](UnitQuaternion::from_wxyz).
///
/// ```
/// use rotkit::{UnitQuaternion, UnitVector3};
/// let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::FRAC_PI_2);
/// assert_eq!(format!("{q:.4}"), "wxyz(0.7071, 0.0000, 0.0000, 0.7071)");
/// ```
impl<T: Real> Display for UnitQuaternion<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        tuple(f, "wxyz", &self.to_wxyz())
    }
}

/// `rot(axis, angle)`, the lecture's `rot(n, theta)`; `rot(no axis, angle)` when there is no
/// axis (a rotation by 0 converted from another representation).
///
/// ```
/// use rotkit::{AxisAngle, UnitVector3};
/// assert_eq!(AxisAngle::new(UnitVector3::x_axis(), 0.5).to_string(), "rot((1, 0, 0), 0.5)");
/// assert_eq!(format!("{:.2}", AxisAngle::<f64>::identity()), "rot(no axis, 0.00)");
/// ```
impl<T: Real> Display for AxisAngle<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        f.write_str("rot(")?;
        match self.axis() {
            Some(n) => Display::fmt(&n, f)?,
            None => f.write_str("no axis")?,
        }
        f.write_str(", ")?;
        Display::fmt(&self.angle_unwrapped(), f)?;
        f.write_char(')')
    }
}

/// `rotvec(x, y, z)`: `theta n`.
///
/// ```
/// let v = rotkit::RotationVector::new(rotkit::Vector3::new(0.0, 0.0, 0.5))?;
/// assert_eq!(v.to_string(), "rotvec(0, 0, 0.5)");
/// # Ok::<(), rotkit::Error>(())
/// ```
impl<T: Real> Display for RotationVector<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let v = self.vector();
        tuple(f, "rotvec", &[v.x, v.y, v.z])
    }
}

/// `mrp(x, y, z)`: `n tan(theta / 4)`.
///
/// ```
/// let p = rotkit::Mrp::new(rotkit::Vector3::new(0.0, 0.25, 0.0))?;
/// assert_eq!(p.to_string(), "mrp(0, 0.25, 0)");
/// # Ok::<(), rotkit::Error>(())
/// ```
impl<T: Real> Display for Mrp<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let v = self.vector();
        tuple(f, "mrp", &[v.x, v.y, v.z])
    }
}

/// `omega(x, y, z)`, radians per unit time.
///
/// ```
/// let w = rotkit::AngularVelocity::new(rotkit::Vector3::new(0.0, 0.0, 1.5));
/// assert_eq!(w.to_string(), "omega(0, 0, 1.5)");
/// ```
impl<T: Real> Display for AngularVelocity<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let v = self.vector();
        tuple(f, "omega", &[v.x, v.y, v.z])
    }
}

/// The convention, then the angles in the order they are applied: `ZYZ(0.1, 0.2, 0.3)`
/// (upper case intrinsic, lower case extrinsic).
///
/// ```
/// use rotkit::EulerAngles;
/// let e: EulerAngles = EulerAngles::new([0.1, 0.2, 0.3], "ZYZ".parse()?);
/// assert_eq!(e.to_string(), "ZYZ(0.1, 0.2, 0.3)");
/// let x: EulerAngles = EulerAngles::new([1.0, 0.5, -0.25], "xyz".parse()?);
/// assert_eq!(format!("{x:.2}"), "xyz(1.00, 0.50, -0.25)");
/// # Ok::<(), rotkit::Error>(())
/// ```
impl<T: Real> Display for EulerAngles<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        // The convention alone, without the precision or width meant for the angles.
        write!(f, "{}", self.convention())?;
        list(f, "(", &self.angles(), ')')
    }
}

/// `X`, `Y` or `Z`.
///
/// ```
/// assert_eq!(format!("{}", rotkit::Axis::Y), "Y");
/// ```
impl Display for Axis {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let mut buf = [0u8; 4];
        name(f, self.letter().encode_utf8(&mut buf))
    }
}

/// The three axes in upper case: `ZYZ` (the frame is [`EulerConvention`](crate::EulerConvention)'s).
///
/// ```
/// assert_eq!(rotkit::Sequence::ZYX.to_string(), "ZYX");
/// ```
impl Display for Sequence {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let mut buf = [0u8; 3];
        let mut n = 0;
        for a in self.axes() {
            if let Some(b) = buf.get_mut(n) {
                // Axis letters are ASCII.
                *b = a.letter() as u8;
                n += 1;
            }
        }
        name(f, core::str::from_utf8(&buf[..n]).unwrap_or("?"))
    }
}

/// `intrinsic` or `extrinsic`.
///
/// ```
/// assert_eq!(format!("{:>10}", rotkit::Frame::Intrinsic), " intrinsic");
/// ```
impl Display for Frame {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        name(
            f,
            match self {
                Frame::Intrinsic => "intrinsic",
                Frame::Extrinsic => "extrinsic",
            },
        )
    }
}

/// `sum` or `difference`: which combination of the outer angles is determined at the lock.
///
/// ```
/// assert_eq!(rotkit::GimbalLock::Sum.to_string(), "sum");
/// ```
impl Display for GimbalLock {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        name(
            f,
            match self {
                GimbalLock::Sum => "sum",
                GimbalLock::Difference => "difference",
            },
        )
    }
}

/// `body` or `space`.
///
/// ```
/// assert_eq!(rotkit::VelocityFrame::Body.to_string(), "body");
/// ```
impl Display for VelocityFrame {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        name(
            f,
            match self {
                VelocityFrame::Body => "body",
                VelocityFrame::Space => "space",
            },
        )
    }
}

/// The frame, then the axes in the order they are applied:
/// `intrinsic axes (1, 0, 0), (0, 1, 0), (0, 0, 1)`.
///
/// ```
/// use rotkit::{DavenportAxes, Frame, UnitVector3};
/// let axes: [UnitVector3; 3] = [UnitVector3::x_axis(), UnitVector3::y_axis(), UnitVector3::x_axis()];
/// let d = DavenportAxes::new(axes, Frame::Extrinsic)?;
/// assert_eq!(d.to_string(), "extrinsic axes (1, 0, 0), (0, 1, 0), (1, 0, 0)");
/// # Ok::<(), rotkit::Error>(())
/// ```
impl<T: Real> Display for DavenportAxes<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        write!(f, "{} axes ", self.frame())?;
        for (i, a) in self.axes().iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            Display::fmt(&a, f)?;
        }
        Ok(())
    }
}

/// `rot(angle)`, the angle in `(-pi, pi]`.
///
/// ```
/// assert_eq!(format!("{:.3}", rotkit::Rotation2::from_angle(0.5)), "rot(0.500)");
/// ```
impl<T: Real> Display for Rotation2<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        tuple(f, "rot", &[self.angle()])
    }
}

/// `pose(dx, dy, theta)`: the translation and the angle (in `(-pi, pi]`), as
/// [`from_pose`](Displacement2::from_pose) takes them.
///
/// ```
/// let d = rotkit::Displacement2::from_pose(1.0, 2.0, 0.5)?;
/// assert_eq!(d.to_string(), "pose(1, 2, 0.5)");
/// # Ok::<(), rotkit::Error>(())
/// ```
impl<T: Real> Display for Displacement2<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        tuple(f, "pose", &self.to_pose())
    }
}

/// `twist(vx, vy, omega)`.
///
/// ```
/// let t = rotkit::Twist2::new(1.0, 0.0, 0.5);
/// assert_eq!(t.to_string(), "twist(1, 0, 0.5)");
/// ```
impl<T: Real> Display for Twist2<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        tuple(f, "twist", &[self.vx, self.vy, self.omega])
    }
}

/// `pole(center, angle)` for a rotation about a fixed center, `translation(x, y)` otherwise.
///
/// ```
/// use rotkit::{Pole, Vector2};
/// let p = Pole::Rotation { center: Vector2::new(1.0, 2.0), angle: 0.5 };
/// assert_eq!(p.to_string(), "pole((1, 2), 0.5)");
/// assert_eq!(Pole::Translation(Vector2::new(3.0, 0.0)).to_string(), "translation(3, 0)");
/// ```
impl<T: Real> Display for Pole<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match *self {
            Pole::Rotation { center, angle } => {
                f.write_str("pole(")?;
                Display::fmt(&center, f)?;
                f.write_str(", ")?;
                Display::fmt(&angle, f)?;
                f.write_char(')')
            }
            Pole::Translation(t) => tuple(f, "translation", &[t.x, t.y]),
        }
    }
}

/// The rotation, then the residual: `wxyz(1, 0, 0, 0), rssd 0`.
///
/// ```
/// use rotkit::{uses::align::Alignment, UnitQuaternion};
/// let fit = Alignment { rotation: UnitQuaternion::IDENTITY, rssd: 0.01, sensitivity: None };
/// assert_eq!(format!("{fit:.2}"), "wxyz(1.00, 0.00, 0.00, 0.00), rssd 0.01");
/// ```
impl<T: Real> Display for Alignment<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        Display::fmt(&self.rotation, f)?;
        f.write_str(", rssd ")?;
        Display::fmt(&self.rssd, f)
    }
}

/// The rotation as a quaternion (canonical), then the translation:
/// `wxyz(1, 0, 0, 0), t(1, 2, 3)`.
///
/// ```
/// use rotkit::{Displacement3, Vector3};
/// let d = Displacement3::from_translation(Vector3::new(1.0, 2.0, 3.0));
/// assert_eq!(d.to_string(), "wxyz(1, 0, 0, 0), t(1, 2, 3)");
/// ```
impl<T: Real> Display for crate::Displacement3<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        Display::fmt(&self.rotation(), f)?;
        f.write_str(", ")?;
        let t = self.translation();
        tuple(f, "t", &[t.x, t.y, t.z])
    }
}

/// `twist(wx, wy, wz, vx, vy, vz)`, angular part first.
///
/// ```
/// let xi = rotkit::Twist3::from_array([0.0, 0.0, 0.5, 1.0, 0.0, 0.0]);
/// assert_eq!(xi.to_string(), "twist(0, 0, 0.5, 1, 0, 0)");
/// ```
impl<T: Real> Display for crate::Twist3<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        tuple(f, "twist", &self.to_array())
    }
}

/// `screw(axis (x, y, z), point (x, y, z), angle, translation)` for a rotation about an axis,
/// `translation(x, y, z)` otherwise.
///
/// ```
/// use rotkit::{Screw, UnitVector3, Vector3};
/// let s = Screw::Rotation { axis: UnitVector3::z_axis(), point: Vector3::X, angle: 0.5, translation: 2.0 };
/// assert_eq!(s.to_string(), "screw(axis (0, 0, 1), point (1, 0, 0), angle 0.5, translation 2)");
/// assert_eq!(Screw::Translation(Vector3::new(3.0, 0.0, 0.0)).to_string(), "translation(3, 0, 0)");
/// ```
impl<T: Real> Display for crate::Screw<T> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match *self {
            crate::Screw::Rotation {
                axis,
                point,
                angle,
                translation,
            } => {
                f.write_str("screw(axis ")?;
                Display::fmt(&axis.into_inner(), f)?;
                f.write_str(", point ")?;
                Display::fmt(&point, f)?;
                f.write_str(", angle ")?;
                Display::fmt(&angle, f)?;
                f.write_str(", translation ")?;
                Display::fmt(&translation, f)?;
                f.write_char(')')
            }
            crate::Screw::Translation(t) => tuple(f, "translation", &[t.x, t.y, t.z]),
        }
    }
}
