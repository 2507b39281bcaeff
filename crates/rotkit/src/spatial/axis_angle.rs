//! [`AxisAngle`]: `rot(n, theta)`, and Rodrigues's formula (O. Rodrigues, "Des lois
//! géométriques qui régissent les déplacements d'un système solide dans l'espace", J. Math.
//! Pures Appl. 5, 1840, pp. 380-440).

use crate::{Real, RotationMatrix, UnitQuaternion, UnitVector3, Vector3};

/// A rotation as an axis and an angle, the lecture's `rot(n, theta)`: "good for communication,
/// geometrical insight".
///
/// The axis is a [`UnitVector3`]; the angle is in radians, right-handed about the axis, any
/// finite value on input. Conversions *to* axis-angle give an angle in `[0, pi]`, and at angle
/// 0, where the axis is undefined, [`axis`](Self::axis) is `None`: never a NaN, never an
/// invented axis.
///
/// ```
/// use rotkit::{AxisAngle, UnitQuaternion, UnitVector3};
/// let aa = AxisAngle::new(UnitVector3::z_axis(), 0.5);
/// assert_eq!(aa.axis(), Some(UnitVector3::z_axis()));
/// let identity = AxisAngle::from_quaternion(UnitQuaternion::<f64>::identity());
/// assert_eq!((identity.axis(), identity.angle()), (None, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisAngle<T = f64> {
    axis: Option<UnitVector3<T>>,
    angle: T,
}

impl<T: Real> AxisAngle<T> {
    /// The rotation by `angle` radians about `axis` (the angle is not checked: see
    /// [`try_new`](Self::try_new)).
    ///
    /// ```
    /// let aa = rotkit::AxisAngle::new(rotkit::UnitVector3::x_axis(), 1.0);
    /// assert_eq!(aa.angle(), 1.0);
    /// // Any angle is accepted and kept; `angle()` is the rotation's, in [0, pi].
    /// let aa = rotkit::AxisAngle::new(rotkit::UnitVector3::x_axis(), -4.0);
    /// assert_eq!(aa.angle_unwrapped(), -4.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(axis: UnitVector3<T>, angle: T) -> Self {
        Self {
            axis: Some(axis),
            angle,
        }
    }

    /// The rotation by `angle` radians about `axis`; an error if the angle is not finite
    /// ([`new`](Self::new) does not check it).
    ///
    /// ```
    /// use rotkit::{AxisAngle, UnitVector3};
    /// assert!(AxisAngle::try_new(UnitVector3::x_axis(), f64::NAN).is_err());
    /// assert!(AxisAngle::try_new(UnitVector3::x_axis(), 1.0).is_ok());
    /// ```
    pub fn try_new(axis: UnitVector3<T>, angle: T) -> crate::Result<Self> {
        if angle.is_finite() {
            Ok(Self::new(axis, angle))
        } else {
            Err(crate::Error::NotFinite { what: "angle" })
        }
    }

    /// The identity: angle 0, no axis.
    ///
    /// ```
    /// assert_eq!(rotkit::AxisAngle::<f64>::identity().axis(), None);
    /// ```
    #[inline]
    #[must_use]
    pub fn identity() -> Self {
        Self {
            axis: None,
            angle: T::ZERO,
        }
    }

    /// The axis; `None` for a rotation by 0 that came from another representation.
    ///
    /// ```
    /// assert!(rotkit::AxisAngle::new(rotkit::UnitVector3::x_axis(), 1.0).axis().is_some());
    /// ```
    #[inline]
    #[must_use]
    pub const fn axis(self) -> Option<UnitVector3<T>> {
        self.axis
    }

    #[doc(alias = "magnitude")]
    /// The rotation angle, in `[0, pi]`, as [`Rotation::angle`](crate::Rotation::angle) of every
    /// representation: the stored angle folded into `[0, pi]` (a rotation by 5 rad about `n` is
    /// one by `2 pi - 5` about `-n`). The stored angle itself is
    /// [`angle_unwrapped`](Self::angle_unwrapped).
    ///
    /// ```
    /// use rotkit::{AxisAngle, UnitVector3};
    /// assert_eq!(AxisAngle::<f64>::identity().angle(), 0.0);
    /// assert_eq!(AxisAngle::new(UnitVector3::x_axis(), -0.5).angle(), 0.5);
    /// let aa = AxisAngle::new(UnitVector3::x_axis(), 5.0);
    /// assert!((aa.angle() - (2.0 * std::f64::consts::PI - 5.0)).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn angle(self) -> T {
        let a = self.angle.abs();
        if a <= T::PI {
            // Already the rotation angle (exact: no round trip through the quaternion).
            return a;
        }
        self.to_quaternion().angle()
    }

    #[doc(alias("raw_angle", "signed_angle"))]
    /// The angle as stored, radians: any finite value, the sign and any whole turns kept (what
    /// [`new`](Self::new) was given; conversions *to* axis-angle store it in `[0, pi]`). The
    /// rotation angle in `[0, pi]` is [`angle`](Self::angle).
    ///
    /// ```
    /// use rotkit::{AxisAngle, UnitVector3};
    /// let aa = AxisAngle::new(UnitVector3::x_axis(), 5.0);
    /// assert_eq!(aa.angle_unwrapped(), 5.0);
    /// assert_eq!(aa.inverse().angle_unwrapped(), -5.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn angle_unwrapped(self) -> T {
        self.angle
    }

    // (axis or zero, sin(t/2), cos(t/2)): what the Rodrigues kernels take.
    #[inline]
    fn half_angle(self) -> (Vector3<T>, T, T) {
        let n = self.axis.map_or(Vector3::ZERO, UnitVector3::into_inner);
        let (sh, ch) = (self.angle * T::HALF).sin_cos();
        (n, sh, ch)
    }

    #[doc(alias("transform_point", "transform_vector"))]
    /// Rotates a point by Rodrigues's formula in the lecture's common variation,
    /// `x' = x + sin(t) n x x + (1 - cos t) n x (n x x)`, with `1 - cos t` computed as
    /// `2 sin^2(t/2)` (no cancellation for small angles); beyond `|t| = pi/2` in the geometric
    /// form (see [`rotate_decomposed`](Self::rotate_decomposed)), which does not double the
    /// rounding error of `n x (n x x)`. About 3 eps.
    ///
    /// ```
    /// use rotkit::{AxisAngle, UnitVector3, Vector3};
    /// let aa = AxisAngle::new(UnitVector3::x_axis(), std::f64::consts::FRAC_PI_2);
    /// assert!((aa.rotate(Vector3::Y) - Vector3::Z).norm() < 1e-15);
    /// ```
    #[must_use]
    #[inline]
    pub fn rotate(self, x: Vector3<T>) -> Vector3<T> {
        let (n, sh, ch) = self.half_angle();
        rodrigues_rotate(n, sh, ch, x)
    }

    /// Rotates a point by Rodrigues's formula in its first, geometric form: only the part of `x`
    /// perpendicular to the axis turns,
    /// `x' = n (n . x) + sin(t) n x x - cos(t) n x (n x x)`.
    ///
    /// ```
    /// use rotkit::{AxisAngle, UnitVector3, Vector3};
    /// let aa = AxisAngle::new(UnitVector3::z_axis(), std::f64::consts::FRAC_PI_2);
    /// let p = Vector3::new(1.0, 0.0, 5.0);
    /// assert!((aa.rotate_decomposed(p) - Vector3::new(0.0, 1.0, 5.0)).norm() < 1e-15);
    /// assert!((aa.rotate_decomposed(p) - aa.rotate(p)).norm() < 1e-15);
    /// ```
    #[must_use]
    pub fn rotate_decomposed(self, x: Vector3<T>) -> Vector3<T> {
        let Some(axis) = self.axis else { return x };
        let (par, perp) = x.decompose(axis);
        let (s, c) = self.angle.sin_cos();
        par + axis.into_inner().cross(x) * s + perp * c
    }

    /// The rotation matrix by Rodrigues's formula in matrix form, `R = I + sin(t) N + (1 - cos t) N^2`
    /// with `N` the cross-product matrix of the axis, arranged stably: up to `|t| = pi/2`,
    /// `1 - cos t = 2 sin^2(t/2)` and the diagonal `1 - h (1 - n_i^2)` with `1 - n_i^2` written as
    /// the sum of the other two squares; beyond, `1 - cos t = 2 - 2 cos^2(t/2)` and the diagonal
    /// `cos t + h n_i^2`. About 3.7 eps.
    ///
    /// ```
    /// use rotkit::{AxisAngle, UnitVector3};
    /// let r = AxisAngle::new(UnitVector3::x_axis(), std::f64::consts::FRAC_PI_2).to_rotation_matrix();
    /// let e = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];
    /// for i in 0..3 { for j in 0..3 { assert!((r.get(i, j) - e[i][j]).abs() < 1e-15); } }
    /// ```
    #[must_use]
    #[inline]
    pub fn to_rotation_matrix(self) -> RotationMatrix<T> {
        let (n, sh, ch) = self.half_angle();
        rodrigues_matrix(n, sh, ch)
    }

    /// The quaternion `(cos(t/2), sin(t/2) n)` (not canonicalised: an angle above pi gives
    /// `w < 0`).
    ///
    /// ```
    /// let q = rotkit::AxisAngle::new(rotkit::UnitVector3::z_axis(), std::f64::consts::PI).to_quaternion();
    /// assert_eq!(q.z(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_quaternion(self) -> UnitQuaternion<T> {
        match self.axis {
            Some(n) => UnitQuaternion::from_axis_angle(n, self.angle),
            None => UnitQuaternion::IDENTITY,
        }
    }

    /// The axis and angle of a quaternion: canonical sign, `t = 2 atan2(|v|, w)` in `[0, pi]`,
    /// axis `v / |v|`, or `None` when `v = 0`.
    ///
    /// ```
    /// use rotkit::{AxisAngle, UnitQuaternion, UnitVector3};
    /// let q: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), -0.5);
    /// let aa = AxisAngle::from_quaternion(q);
    /// assert!((aa.angle() - 0.5).abs() < 1e-16);
    /// assert_eq!(aa.axis().unwrap().y(), -1.0);
    /// ```
    #[must_use]
    #[inline]
    pub fn from_quaternion(q: UnitQuaternion<T>) -> Self {
        let q = q.canonical();
        let v = q.vector();
        let n = v.norm();
        if n == T::ZERO {
            return Self::identity();
        }
        let angle = T::TWO * n.atan2(q.w());
        let axis = UnitVector3::from_vector(v).ok();
        Self { axis, angle }
    }

    /// Through the quaternion, as the lecture advises (the axis is undefined at angle 0).
    ///
    /// ```
    /// let aa = rotkit::AxisAngle::from_rotation_matrix(rotkit::RotationMatrix::<f64>::identity());
    /// assert_eq!(aa.axis(), None);
    /// ```
    #[must_use]
    pub fn from_rotation_matrix(r: RotationMatrix<T>) -> Self {
        Self::from_quaternion(r.to_quaternion())
    }

    #[doc(alias = "inv")]
    /// The inverse: the same axis, the negated angle.
    ///
    /// ```
    /// let aa = rotkit::AxisAngle::new(rotkit::UnitVector3::z_axis(), 0.5);
    /// assert_eq!(aa.inverse().angle_unwrapped(), -0.5);
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Self {
        Self {
            axis: self.axis,
            angle: -self.angle,
        }
    }

    /// The rotation vector `t n`.
    ///
    /// ```
    /// let v = rotkit::AxisAngle::new(rotkit::UnitVector3::z_axis(), 0.5).to_rotation_vector();
    /// assert_eq!(v.vector().z, 0.5);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_rotation_vector(self) -> crate::RotationVector<T> {
        // Through the quaternion, so that the result is wrapped to |v| <= pi like every other
        // conversion (and the `Rotation` trait's method, which this one shadows).
        crate::RotationVector::from_quaternion(self.to_quaternion())
    }
}

/// Rodrigues's formula for a point, from the unit axis `n` (or zero) and `sin(t/2)`, `cos(t/2)`.
///
/// Up to `|t| = pi/2` the common form `x + sin t n x x + (1 - cos t) n x (n x x)`, whose last term
/// is small; beyond, the geometric form `n (n . x) + sin t n x x - cos t n x (n x x)`, in which
/// the error of the double cross product is not doubled by `1 - cos t ~ 2`, with
/// `cos t = 2 cos^2(t/2) - 1`, accurate near pi. Shared by every representation that has its
/// half-angle to hand (axis-angle, rotation vectors, MRPs).
#[inline]
pub(crate) fn rodrigues_rotate<T: Real>(n: Vector3<T>, sh: T, ch: T, x: Vector3<T>) -> Vector3<T> {
    let s = T::TWO * sh * ch;
    let nx = n.cross(x);
    if sh.abs() <= ch.abs() {
        let h = T::TWO * sh * sh;
        x + nx * s + n.cross(nx) * h
    } else {
        let c = T::TWO * ch * ch - T::ONE;
        n * n.dot(x) + nx * s - n.cross(nx) * c
    }
}

/// Rodrigues's formula in matrix form, `I + sin t N + (1 - cos t) N^2`, from the unit axis `n` (or
/// zero) and `sin(t/2)`, `cos(t/2)`: with `h = 1 - cos t`, off the diagonal `h n_i n_j -+ sin t n_k`;
/// on it `1 - h (n_j^2 + n_k^2)` up to `|t| = pi/2`, and beyond `cos t + h n_i^2` with
/// `h = 2 - 2 cos^2(t/2)` (each form where its terms are small or exact).
#[inline]
pub(crate) fn rodrigues_matrix<T: Real>(n: Vector3<T>, sh: T, ch: T) -> RotationMatrix<T> {
    let s = T::TWO * sh * ch;
    let (xx, yy, zz) = (n.x * n.x, n.y * n.y, n.z * n.z);
    let (h, d);
    if sh.abs() <= ch.abs() {
        h = T::TWO * sh * sh;
        d = [
            T::ONE - h * (yy + zz),
            T::ONE - h * (xx + zz),
            T::ONE - h * (xx + yy),
        ];
    } else {
        let g = T::TWO * ch * ch;
        h = T::TWO - g;
        let c = g - T::ONE;
        d = [c + h * xx, c + h * yy, c + h * zz];
    }
    let (xy, xz, yz) = (n.x * n.y * h, n.x * n.z * h, n.y * n.z * h);
    let (sx, sy, sz) = (n.x * s, n.y * s, n.z * s);
    RotationMatrix::from_rows_unchecked([
        [d[0], xy - sz, xz + sy],
        [xy + sz, d[1], yz - sx],
        [xz - sy, yz + sx, d[2]],
    ])
}
