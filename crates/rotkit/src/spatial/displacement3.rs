//! [`Displacement3`]: rigid displacements in space (SE(3)) in every form, and [`Screw`], the
//! screw form of Chasles's theorem (a rotation about an axis with a translation along it, or a
//! pure translation).

use crate::spatial::matrix::{default_orthonormality_tolerance, within_tolerance};
use crate::uses::calculus::{coef_a, coef_b, coef_g};
use crate::{
    Error, Real, Result, Rotation, RotationMatrix, Twist3, UnitQuaternion, UnitVector3, Vector3,
};
use core::ops::{Mul, MulAssign};

/// A rigid displacement in space (an element of SE(3)): rotate about the origin by `R`, then
/// translate by `t`:
///
/// `p' = R p + t`, homogeneous form `[[R, t], [0, 1]]`.
///
/// The rotation is stored as a unit quaternion; the forms, each both ways:
///
/// | form | from | to |
/// |---|---|---|
/// | rotation (any representation) and translation | [`from_parts`](Self::from_parts), [`new`](Self::new) | [`rotation`](Self::rotation), [`rotation_as`](Self::rotation_as), [`translation`](Self::translation) |
/// | pose, 7 numbers (quaternion and translation) | [`from_pose_wxyz`](Self::from_pose_wxyz), [`from_pose_xyzw`](Self::from_pose_xyzw) | [`to_pose_wxyz`](Self::to_pose_wxyz), [`to_pose_xyzw`](Self::to_pose_xyzw) |
/// | homogeneous 4x4 matrix | [`from_homogeneous`](Self::from_homogeneous) (and `_with_tolerance`, `_nearest`) | [`to_homogeneous`](Self::to_homogeneous) |
/// | twist `(w, v)` (exponential coordinates) | [`exp`](Self::exp) | [`log`](Self::log) |
/// | screw (Chasles): axis, point, angle, translation along the axis | [`from_screw`](Self::from_screw) | [`to_screw`](Self::to_screw) |
/// | unit dual quaternion (8 numbers) | [`from_dual_quaternion`](Self::from_dual_quaternion) | [`to_dual_quaternion`](Self::to_dual_quaternion) |
///
/// Conventions (docs/CONVENTIONS.md):
/// - Displacements are active: they move points. `b * a` applies `a` first, then `b`;
///   [`then`](Self::then) is `b * a` with `b` in the fixed frame, and
///   [`then_local`](Self::then_local) is `a * b` with `b` in `a`'s body frame.
/// - Frames: `^B_A D` moves frame B onto frame A and transforms coordinates from A to B,
///   `^B p = ^B_A D ^A p`: its rotation is A's orientation and its translation A's origin, both
///   written in B.
/// - Twists put the angular part first: `(w, v)`.
///
/// ```
/// use rotkit::{Displacement3, UnitQuaternion, UnitVector3, Vector3};
/// use std::f64::consts::FRAC_PI_2;
/// // A robot wrist: base -> shoulder -> wrist, each a rotation and a translation.
/// let shoulder = Displacement3::from_parts(
///     UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), FRAC_PI_2),
///     Vector3::new(0.0, 0.0, 1.0),
/// )?;
/// let wrist = Displacement3::from_parts(UnitQuaternion::IDENTITY, Vector3::new(0.5, 0.0, 0.0))?;
/// // The wrist's origin in the base frame: R_s (0.5, 0, 0) + (0, 0, 1).
/// let p = (shoulder * wrist).transform_point(Vector3::ZERO);
/// assert!((p - Vector3::new(0.0, 0.5, 1.0)).norm() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: Real + serde::Serialize",
        deserialize = "T: Real + serde::Deserialize<'de>"
    ))
)]
#[cfg_attr(feature = "serde", serde(try_from = "Parts<T>"))]
#[repr(C)]
pub struct Displacement3<T = f64> {
    rotation: UnitQuaternion<T>,
    translation: Vector3<T>,
}

// What serde reads: the rotation (validated by its own deserializer) and the translation,
// checked finite.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
#[serde(bound(deserialize = "T: Real + serde::Deserialize<'de>"))]
struct Parts<T> {
    rotation: UnitQuaternion<T>,
    translation: Vector3<T>,
}

#[cfg(feature = "serde")]
impl<T: Real> TryFrom<Parts<T>> for Displacement3<T> {
    type Error = Error;
    fn try_from(p: Parts<T>) -> Result<Self> {
        Self::from_parts(p.rotation, p.translation)
    }
}

// Equal as displacements: the rotations compare as rotations (q and -q are equal).
impl<T: Real> PartialEq for Displacement3<T> {
    fn eq(&self, o: &Self) -> bool {
        self.rotation == o.rotation && self.translation == o.translation
    }
}

impl<T: Real> Default for Displacement3<T> {
    fn default() -> Self {
        Self::IDENTITY
    }
}

mod screw;
pub use screw::Screw;

impl<T: Real> Displacement3<T> {
    /// The identity displacement.
    pub const IDENTITY: Self = Self {
        rotation: UnitQuaternion::IDENTITY,
        translation: Vector3::ZERO,
    };

    /// The identity.
    ///
    /// ```
    /// use rotkit::{Displacement3, Vector3};
    /// assert_eq!(Displacement3::<f64>::identity().translation(), Vector3::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub const fn identity() -> Self {
        Self::IDENTITY
    }

    /// From a unit quaternion and a translation, with no check (see
    /// [`from_parts`](Self::from_parts) for the checked form with any rotation type).
    ///
    /// ```
    /// use rotkit::{Displacement3, UnitQuaternion, Vector3};
    /// let d = Displacement3::new(UnitQuaternion::IDENTITY, Vector3::new(1.0, 2.0, 3.0));
    /// assert_eq!(d.translation().z, 3.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(rotation: UnitQuaternion<T>, translation: Vector3<T>) -> Self {
        Self {
            rotation,
            translation,
        }
    }

    /// From a rotation in any representation and a translation: rotate about the origin, then
    /// translate. An error if the translation is not finite.
    ///
    /// ```
    /// use rotkit::{Displacement3, RotationMatrix, Vector3};
    /// let r = RotationMatrix::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])?;
    /// let d = Displacement3::from_parts(r, Vector3::new(1.0, 0.0, 0.0))?;
    /// assert!((d.transform_point(Vector3::X) - Vector3::new(1.0, 1.0, 0.0)).norm() < 1e-15);
    /// assert!(Displacement3::from_parts(r, Vector3::new(f64::NAN, 0.0, 0.0)).is_err());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_parts<R: Rotation<T>>(rotation: R, translation: Vector3<T>) -> Result<Self> {
        if !translation.is_finite() {
            return Err(Error::NotFinite {
                what: "translation",
            });
        }
        let q = rotation.to_quaternion();
        if !q.vector().is_finite() || !q.w().is_finite() {
            return Err(Error::NotFinite { what: "rotation" });
        }
        Ok(Self::new(q, translation))
    }

    /// From 7 numbers `w, x, y, z, tx, ty, tz`: the rotation's quaternion (scalar first,
    /// normalised; an error if zero or not finite) and the translation (finite).
    ///
    /// ```
    /// use rotkit::{Displacement3, Vector3};
    /// let d = Displacement3::from_pose_wxyz([2.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0])?;
    /// assert!(d.is_translation() && d.translation() == Vector3::new(1.0, 2.0, 3.0));
    /// assert!(Displacement3::from_pose_wxyz([0.0; 7]).is_err());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_pose_wxyz(p: [T; 7]) -> Result<Self> {
        let q = UnitQuaternion::from_wxyz([p[0], p[1], p[2], p[3]])?;
        Self::from_parts(q, Vector3::new(p[4], p[5], p[6]))
    }

    /// `[w, x, y, z, tx, ty, tz]`: the canonical quaternion (scalar first) and the translation.
    ///
    /// ```
    /// use rotkit::{Displacement3, Vector3};
    /// let d = Displacement3::from_translation(Vector3::new(1.0, 2.0, 3.0));
    /// assert_eq!(d.to_pose_wxyz(), [1.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0]);
    /// ```
    #[must_use]
    pub fn to_pose_wxyz(self) -> [T; 7] {
        let [w, x, y, z] = self.rotation.canonical().to_wxyz();
        let t = self.translation;
        [w, x, y, z, t.x, t.y, t.z]
    }

    /// From 7 numbers `x, y, z, w, tx, ty, tz` (the quaternion scalar last, as scipy and glam).
    ///
    /// ```
    /// use rotkit::Displacement3;
    /// let d = Displacement3::from_pose_xyzw([0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0])?;
    /// assert_eq!(d.to_pose_xyzw(), [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_pose_xyzw(p: [T; 7]) -> Result<Self> {
        Self::from_pose_wxyz([p[3], p[0], p[1], p[2], p[4], p[5], p[6]])
    }

    /// `[x, y, z, w, tx, ty, tz]`: the canonical quaternion (scalar last) and the translation.
    ///
    /// ```
    /// use rotkit::{Displacement3, Vector3};
    /// let d = Displacement3::from_translation(Vector3::new(1.0, 2.0, 3.0));
    /// assert_eq!(d.to_pose_xyzw(), [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0]);
    /// ```
    #[must_use]
    pub fn to_pose_xyzw(self) -> [T; 7] {
        let [w, x, y, z, tx, ty, tz] = self.to_pose_wxyz();
        [x, y, z, w, tx, ty, tz]
    }

    /// A pure translation by `t`.
    ///
    /// ```
    /// use rotkit::{Displacement3, Vector3};
    /// let d = Displacement3::from_translation(Vector3::new(1.0, 2.0, 3.0));
    /// assert_eq!(d.transform_point(Vector3::ZERO), Vector3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_translation(t: Vector3<T>) -> Self {
        Self::new(UnitQuaternion::IDENTITY, t)
    }

    /// A rotation about the origin, in any representation.
    ///
    /// ```
    /// use rotkit::f64::{AxisAngle, Displacement3, UnitVector3, Vector3};
    /// let d = Displacement3::from_rotation(AxisAngle::new(UnitVector3::z_axis(), 0.5));
    /// assert_eq!(d.translation(), Vector3::ZERO);
    /// assert!((d.angle() - 0.5).abs() < 1e-16);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation<R: Rotation<T>>(rotation: R) -> Self {
        Self::new(rotation.to_quaternion(), Vector3::ZERO)
    }

    /// The rotation part (about the origin), as a unit quaternion.
    ///
    /// ```
    /// use rotkit::f64::{Displacement3, UnitQuaternion, Vector3};
    /// let d = Displacement3::from_translation(Vector3::X);
    /// assert_eq!(d.rotation(), UnitQuaternion::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub const fn rotation(self) -> UnitQuaternion<T> {
        self.rotation
    }

    /// The rotation part in the representation of your choice.
    ///
    /// ```
    /// use rotkit::{Displacement3, RotationMatrix, RotationVector, Vector3};
    /// let d = Displacement3::from_rotation(RotationVector::new(Vector3::new(0.0, 0.0, 0.5))?);
    /// let m: RotationMatrix = d.rotation_as();
    /// assert!((m.angle() - 0.5).abs() < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn rotation_as<R: Rotation<T>>(self) -> R {
        R::from_quaternion(self.rotation)
    }

    /// The translation part `t`: where the origin goes.
    ///
    /// ```
    /// use rotkit::f64::{Displacement3, Vector3};
    /// assert_eq!(Displacement3::from_translation(Vector3::Y).translation(), Vector3::Y);
    /// ```
    #[inline]
    #[must_use]
    pub const fn translation(self) -> Vector3<T> {
        self.translation
    }

    /// The rotation angle, in `[0, pi]`.
    ///
    /// ```
    /// use rotkit::f64::{Displacement3, UnitQuaternion, UnitVector3};
    /// let d = Displacement3::from_rotation(UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 2.0));
    /// assert!((d.angle() - 2.0).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn angle(self) -> T {
        self.rotation.angle()
    }

    /// True when the rotation is exactly the identity.
    ///
    /// ```
    /// use rotkit::f64::{Displacement3, Vector3};
    /// assert!(Displacement3::from_translation(Vector3::X).is_translation());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_translation(self) -> bool {
        self.rotation.vector() == Vector3::ZERO
    }

    /// The homogeneous matrix by rows, `[[R, t], [0, 0, 0, 1]]`: `(p', 1) = H (p, 1)`.
    ///
    /// ```
    /// use rotkit::{Displacement3, Vector3};
    /// let h = Displacement3::from_translation(Vector3::new(1.0, 2.0, 3.0)).to_homogeneous();
    /// assert_eq!(h[0], [1.0, 0.0, 0.0, 1.0]);
    /// assert_eq!(h[3], [0.0, 0.0, 0.0, 1.0]);
    /// ```
    #[must_use]
    pub fn to_homogeneous(self) -> [[T; 4]; 4] {
        let r = self.rotation.to_rotation_matrix().to_rows();
        let t = self.translation.to_array();
        let (z, o) = (T::ZERO, T::ONE);
        [
            [r[0][0], r[0][1], r[0][2], t[0]],
            [r[1][0], r[1][1], r[1][2], t[1]],
            [r[2][0], r[2][1], r[2][2], t[2]],
            [z, z, z, o],
        ]
    }

    /// From a homogeneous 4x4 matrix by rows, validated: every entry finite, the last row
    /// `(0, 0, 0, 1)` and the rotation block orthonormal with determinant +1, both to the
    /// [default tolerance](crate::spatial::matrix::default_orthonormality_tolerance) (1e-6); the
    /// block is then replaced by its nearest rotation.
    ///
    /// The error says what is wrong and by how much: [`Error::NotHomogeneous`] with the last
    /// row's deviation, [`Error::NotOrthonormal`] with the worst constraint,
    /// [`Error::Reflection`] with the determinant.
    ///
    /// ```
    /// use rotkit::{Displacement3, Error, Vector3};
    /// let d = Displacement3::from_homogeneous([
    ///     [0.0, -1.0, 0.0, 1.0],
    ///     [1.0, 0.0, 0.0, 2.0],
    ///     [0.0, 0.0, 1.0, 3.0],
    ///     [0.0, 0.0, 0.0, 1.0],
    /// ])?;
    /// assert_eq!(d.translation(), Vector3::new(1.0, 2.0, 3.0));
    /// let mut bad = d.to_homogeneous();
    /// bad[3][0] = 0.25;
    /// assert_eq!(Displacement3::from_homogeneous(bad), Err(Error::NotHomogeneous { deviation: 0.25 }));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_homogeneous(rows: [[T; 4]; 4]) -> Result<Self> {
        Self::from_homogeneous_with_tolerance(rows, default_orthonormality_tolerance())
    }

    /// As [`from_homogeneous`](Self::from_homogeneous) with a tolerance of your choice (on the
    /// last row and on the largest entry of `|R^T R - I|`), for measured matrices.
    ///
    /// ```
    /// use rotkit::Displacement3;
    /// let m = [[1.0, 1e-4, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    /// assert!(Displacement3::from_homogeneous_with_tolerance(m, 1e-6).is_err());
    /// assert!(Displacement3::from_homogeneous_with_tolerance(m, 1e-3).is_ok());
    /// ```
    pub fn from_homogeneous_with_tolerance(rows: [[T; 4]; 4], tolerance: T) -> Result<Self> {
        check_homogeneous(rows, tolerance)?;
        let r = RotationMatrix::from_rows_with_tolerance(block(rows), tolerance)?;
        Ok(Self::new(r.to_quaternion(), column(rows)))
    }

    /// From a homogeneous matrix whose rotation block may be far from orthonormal: any block
    /// with positive determinant is replaced by its nearest rotation (the polar factor); the
    /// last row must still be `(0, 0, 0, 1)` to the default tolerance.
    ///
    /// ```
    /// use rotkit::{Displacement3, Vector3};
    /// let m = [[2.0, 0.0, 0.0, 1.0], [0.0, 0.5, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    /// let d = Displacement3::from_homogeneous_nearest(m)?;
    /// assert!(d.is_translation() && d.translation() == Vector3::X);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_homogeneous_nearest(rows: [[T; 4]; 4]) -> Result<Self> {
        check_homogeneous(rows, default_orthonormality_tolerance())?;
        let r = RotationMatrix::from_rows_nearest(block(rows))?;
        Ok(Self::new(r.to_quaternion(), column(rows)))
    }

    /// The exponential map (Murray, Li, Sastry 1994, eq. 2.36): the displacement reached from
    /// the identity by moving with the constant twist `xi = (w, v)` for unit time,
    /// `R = exp(hat(w))`, `t = V v` with `V = I + a W + b W^2` (`W = hat(w)`, `theta = |w|`,
    /// `a = (1 - cos theta) / theta^2`, `b = (theta - sin theta) / theta^3`; `V` is the left
    /// Jacobian of the rotation group).
    ///
    /// `V v` is formed as `sinc(theta) v + a (w x v) + b (w . v) w` (`W^2 = w w^T - theta^2 I`),
    /// so the diagonal carries no `1 - b theta^2` to cancel; `a` in half-angle form and `b` by
    /// its series below `theta = 1` ([`crate::uses::calculus`]); above, on the direction
    /// `n = w / theta` (no power of `theta` to overflow).
    ///
    /// ```
    /// use rotkit::{Displacement3, Twist3, Vector3};
    /// use std::f64::consts::PI;
    /// // Moving at unit speed along x while turning by pi about z: a half circle.
    /// let d = Displacement3::exp(Twist3::new(Vector3::new(0.0, 0.0, PI), Vector3::X));
    /// assert!((d.translation() - Vector3::new(0.0, 2.0 / PI, 0.0)).norm() < 1e-16);
    /// ```
    #[must_use]
    pub fn exp(xi: Twist3<T>) -> Self {
        let (w, v) = (xi.angular, xi.linear);
        let s2 = w.norm_squared();
        if s2 >= T::MIN_POSITIVE && s2 < T::from_f64(16.0) {
            // Up to 4 rad (the canonical range and past it), one sin_cos of the half angle
            // gives both the rotation and V: sin(t) = 2 sh ch, 1 - cos(t) = 2 sh^2. The
            // rotation and the half angle come from `RotationVector`'s own exponential (the
            // rotation is `UnitQuaternion::exp(w)` bit for bit); from 2 rad on the half angle
            // is that of the double-length |w|.
            let (theta, ch, kh, rotation) =
                crate::RotationVector::new_unchecked(w).exp_half_angle(s2);
            // With kh = sh / t (below 2 rad the rotation's own factor, sh times 1 / t):
            // a = (1 - cos t) / t^2 = 2 kh^2; b = (t - sin t) / t^3 by its series below 2 rad
            // ((1 - sinc) / t^2 above, where 1 - sinc > 1/2 does not cancel), and
            // sinc = 1 - t^2 b below 1 rad (no cancellation: t^2 b <= 1/6), 2 kh ch above.
            // (Both sincs are formed and one selected, without a branch, which random angles
            // would mispredict.)
            let a = T::TWO * kh * kh;
            let series = exp_b_series(s2.min(T::from_f64(4.0)));
            let sinc_half = T::TWO * kh * ch;
            let sinc = if theta < T::ONE {
                T::ONE - s2 * series
            } else {
                sinc_half
            };
            let b = if theta < T::TWO {
                series
            } else {
                (T::ONE - sinc_half) / s2
            };
            let apply = |v: Vector3<T>| v * sinc + w.cross(v) * a + w * (b * w.dot(v));
            let mut t = apply(v);
            if !t.is_finite() && v.is_finite() {
                // A partial sum overflows (|v| near the largest number) where |V v| <= |v|
                // may not: scale v to a largest component in [1, 2) (a power of two, exact
                // here) and back.
                let p = v.max_abs().pow2_recip();
                t = apply(v * p) / p;
            }
            return Self::new(rotation, t);
        }
        Self::exp_general(w, v)
    }

    // exp for angles of 0, below sqrt(MIN_POSITIVE) or of 4 rad and more: on the direction
    // w / |w| above 1 rad (no power of the angle to overflow).
    #[cold]
    fn exp_general(w: Vector3<T>, v: Vector3<T>) -> Self {
        let rotation = UnitQuaternion::exp(w);
        let theta = w.norm();
        let apply = |v: Vector3<T>| {
            if theta < T::ONE {
                let sinc = if theta == T::ZERO {
                    T::ONE
                } else {
                    theta.sin() / theta
                };
                v * sinc + w.cross(v) * coef_a(theta) + w * (coef_b(theta) * w.dot(v))
            } else {
                // On n = w / theta: a W = ((1 - cos) / theta) N, b W^2 = (1 - sinc) N^2, from
                // the half angle (1 - cos = 2 sin^2(theta/2)).
                let n = direction(w);
                let theta = theta.min(T::MAX);
                let (sh, ch) = (theta * T::HALF).sin_cos();
                let sinc = T::TWO * sh * ch / theta;
                let a = T::TWO * sh * sh / theta;
                v * sinc + n.cross(v) * a + n * ((T::ONE - sinc) * n.dot(v))
            }
        };
        let mut t = apply(v);
        if !t.is_finite() && v.is_finite() {
            let p = v.max_abs().pow2_recip();
            t = apply(v * p) / p;
        }
        Self::new(rotation, t)
    }

    /// The logarithm (Murray, Li, Sastry 1994, section 2.3, the inverse of eq. 2.36): the twist
    /// `(w, v)` with `|w| <= pi` whose exponential is this displacement, `w = log R` and
    /// `v = V^-1 t`, `V^-1 = I - W/2 + g W^2`, `g = (1 - (theta/2) cot(theta/2)) / theta^2`.
    ///
    /// `V^-1 t` is formed as `c t - (w x t) / 2 + g (w . t) w` with `c = (theta/2)
    /// cot(theta/2)`, where `cot(theta/2) = q_w / |q_v|` is read off the quaternion (exact
    /// near pi, where `theta/2` would round away the small cosine); `g` by its series below
    /// 2.5 rad. `|v|` is at most `(pi/2) |t|`, and infinite only where the exact one exceeds the
    /// largest finite number (translations within a factor of about 2 of it, turning by more
    /// than a quarter turn); [`try_log`](Self::try_log) says so with an error instead.
    ///
    /// ```
    /// use rotkit::{Displacement3, Twist3};
    /// let xi = Twist3::from_array([0.3, -0.2, 0.9, 1.0, 2.0, -3.0]);
    /// assert!((Displacement3::exp(xi).log() - xi).max_abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn log(self) -> Twist3<T> {
        let q = self.rotation.canonical();
        let t = self.translation;
        // w = log q as `RotationVector::from_quaternion`, with its half angle kept.
        let u = q.vector();
        let s = u.norm();
        if s == T::ZERO {
            return Twist3::new(Vector3::ZERO, t);
        }
        let half = s.atan2(q.w());
        let w = u * (T::TWO * half / s);
        let theta = T::TWO * half;
        // half / s (near 1) first: q_w / s overflows for an |q_v| below 1 / MAX (subnormal in f32).
        let c = (half / s) * q.w();
        let g = if theta < T::from_f64(2.5) {
            coef_g(theta)
        } else {
            (T::ONE - c) / theta / theta
        };
        let apply = |t: Vector3<T>| t * c - w.cross(t) * T::HALF + w * (g * w.dot(t));
        let v = apply(t);
        if v.is_finite() {
            return Twist3::new(w, v);
        }
        // w x t or w . t overflows (|w| up to pi) where the sum may not: scale t to a largest
        // component in [1, 2) (a power of two, exact here) and back.
        let p = t.max_abs().pow2_recip();
        Twist3::new(w, apply(t * p) / p)
    }

    /// [`log`](Self::log), or [`Error::TooLarge`] where its linear part `V^-1 t` exceeds the
    /// largest finite number (finite in, finite out): the error gives the translation's
    /// largest component and the largest it could be along the same direction, with the same
    /// rotation.
    ///
    /// ```
    /// use rotkit::{Displacement3, UnitQuaternion, UnitVector3, Vector3};
    /// let turn = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 3.0);
    /// let d = Displacement3::new(turn, Vector3::new(1.0, 2.0, 3.0));
    /// assert_eq!(d.try_log()?, d.log());
    /// let far = Displacement3::new(turn, Vector3::new(f64::MAX, 0.0, 0.0));
    /// assert!(!far.log().linear.is_finite()); // |V^-1 t| is about 1.5 |t| here
    /// let e = far.try_log().unwrap_err().to_string();
    /// assert!(e.contains("too large"), "{e}");
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn try_log(self) -> Result<Twist3<T>> {
        let xi = self.log();
        if xi.linear.is_finite() {
            return Ok(xi);
        }
        // V^-1 is linear: at the translation scaled to a largest component in [1, 2) (a power
        // of two, exact) the linear part is finite, and the ratio of the two largest
        // components gives the limit.
        let t = self.translation;
        let p = t.max_abs().pow2_recip();
        let v = Self::new(self.rotation, t * p).log().linear;
        Err(Error::TooLarge {
            what: "largest translation component for the logarithm",
            value: t.max_abs().to_f64(),
            limit: T::MAX.to_f64() * ((t * p).max_abs() / v.max_abs()).to_f64(),
        })
    }

    /// `exp(s log D)`: the fraction `s` of this displacement along its constant-twist screw
    /// path.
    ///
    /// The translation is `s V(s w) V(w)^-1 t` in closed form, not through the twist: on the
    /// axis `n` it is `s (n . t)`, across it (`W` acts there as `i theta`) the factor
    /// `(e^(i s theta) - 1) / (e^(i theta) - 1)`, that is a turn by `(s - 1) theta / 2` and the
    /// scale `sin(s theta / 2) / sin(theta / 2)`, with `sin(theta / 2) = |q_v|` read off the
    /// quaternion. Going through `v = V^-1 t` would carry `v`'s rounding (it is up to
    /// `pi/2 |t|`) into a result that can be smaller (near pi, by about 4.4 eps at `s = 1.5`).
    ///
    /// ```
    /// use rotkit::{Displacement3, Twist3};
    /// let d = Displacement3::exp(Twist3::from_array([0.1, 0.2, 0.3, 1.0, 0.0, 0.0]));
    /// let half = d.powf(0.5);
    /// assert!(((half * half).log() - d.log()).max_abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn powf(self, s: T) -> Self {
        let q = self.rotation.canonical();
        let rotation = UnitQuaternion::exp(q.log() * s);
        let t = self.translation;
        let qv = q.vector();
        let sh = qv.norm();
        if sh == T::ZERO {
            return Self::new(rotation, t * s);
        }
        let n = qv / sh;
        // theta / 2 in [0, pi/2].
        let h = sh.atan2(q.w());
        let rho = (s * h).sin() / sh;
        let (sp, cp) = ((s - T::ONE) * h).sin_cos();
        let apply = |t: Vector3<T>| {
            let along = n.dot(t);
            let perp = t - n * along;
            n * (along * s) + (perp * cp + n.cross(t) * sp) * rho
        };
        let mut out = apply(t);
        if !out.is_finite() && t.is_finite() {
            // A partial sum overflows (components near the largest number) where the result
            // may not: scale t to a largest component in [1, 2) (a power of two, exact) and
            // back.
            let p = t.max_abs().pow2_recip();
            out = apply(t * p) / p;
        }
        Self::new(rotation, out)
    }

    /// Displaces a point: `R p + t`.
    ///
    /// ```
    /// use rotkit::{Displacement3, Vector3};
    /// let d = Displacement3::from_translation(Vector3::X);
    /// assert_eq!(d.transform_point(Vector3::Y), Vector3::new(1.0, 1.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_point(self, p: Vector3<T>) -> Vector3<T> {
        self.rotation.rotate(p) + self.translation
    }

    /// Displaces a free vector (a direction, a difference of points): `R v`, not translated.
    ///
    /// ```
    /// use rotkit::f64::{Displacement3, Vector3};
    /// let d = Displacement3::from_translation(Vector3::X);
    /// assert_eq!(d.transform_vector(Vector3::Y), Vector3::Y);
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_vector(self, v: Vector3<T>) -> Vector3<T> {
        self.rotation.rotate(v)
    }

    /// The point that this displacement sends to `p`: `R^T (p - t)`.
    ///
    /// ```
    /// use rotkit::f64::{Displacement3, Vector3};
    /// let d = Displacement3::from_translation(Vector3::X);
    /// assert_eq!(d.inverse_transform_point(Vector3::X), Vector3::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse_transform_point(self, p: Vector3<T>) -> Vector3<T> {
        self.rotation.inverse().rotate(p - self.translation)
    }

    /// The free vector that this displacement sends to `v`: `R^T v`.
    ///
    /// ```
    /// use rotkit::f64::{Displacement3, Vector3};
    /// let d = Displacement3::from_translation(Vector3::X);
    /// assert_eq!(d.inverse_transform_vector(Vector3::Z), Vector3::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse_transform_vector(self, v: Vector3<T>) -> Vector3<T> {
        self.rotation.inverse().rotate(v)
    }

    /// The product `self * rhs`: apply `rhs` first, then `self`
    /// (`R = R1 R2`, `t = R1 t2 + t1`, the product of the homogeneous matrices).
    ///
    /// ```
    /// use rotkit::{Displacement3, UnitQuaternion, UnitVector3, Vector3};
    /// let a = Displacement3::from_translation(Vector3::X);
    /// let b = Displacement3::from_rotation(UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::FRAC_PI_2));
    /// // Translate, then turn: the origin goes to (1, 0, 0), then to (0, 1, 0).
    /// assert!((b.mul_displacement(a).transform_point(Vector3::ZERO) - Vector3::Y).norm() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn mul_displacement(self, rhs: Self) -> Self {
        Self {
            rotation: self.rotation * rhs.rotation,
            translation: self.rotation.rotate(rhs.translation) + self.translation,
        }
    }

    /// `self` first, then `next`, with `next` expressed in the **fixed (space) frame**: equal
    /// to `next * self`. For steps measured in the moving body's own frame (odometry, a
    /// joint's motion relative to its parent link) use [`then_local`](Self::then_local).
    ///
    /// ```
    /// use rotkit::{Displacement3, Twist3};
    /// let a = Displacement3::exp(Twist3::from_array([0.1, 0.0, 0.2, 1.0, 0.0, 0.0]));
    /// let b = Displacement3::exp(Twist3::from_array([0.0, 0.3, 0.0, 0.0, 2.0, 0.0]));
    /// assert_eq!(a.then(b), b * a);
    /// ```
    #[inline]
    #[must_use]
    pub fn then(self, next: Self) -> Self {
        next.mul_displacement(self)
    }

    #[doc(alias("then_body", "compose_local", "odometry"))]
    /// `self` first, then `next`, with `next` expressed in **`self`'s body frame**: equal to
    /// `self * next` (a kinematic chain: base to link, then link to the next link).
    ///
    /// ```
    /// use rotkit::{Displacement3, UnitQuaternion, UnitVector3, Vector3};
    /// use std::f64::consts::FRAC_PI_2;
    /// let turned = Displacement3::from_rotation(UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), FRAC_PI_2));
    /// // One step forward (x) in the turned body frame is along y in the fixed frame.
    /// let p = turned.then_local(Displacement3::from_translation(Vector3::X)).translation();
    /// assert!((p - Vector3::Y).norm() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn then_local(self, next: Self) -> Self {
        self.mul_displacement(next)
    }

    #[doc(alias = "inv")]
    /// The inverse: `R^T`, `-R^T t`.
    ///
    /// ```
    /// use rotkit::{Displacement3, Twist3};
    /// let d = Displacement3::exp(Twist3::from_array([0.1, 0.2, 0.3, 1.0, 2.0, 3.0]));
    /// assert!((d.inverse() * d).log().max_abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Self {
        // -R^T t by `UnitQuaternion::rotate`'s formula for the conjugate (u -> -u:
        // `a t + b u - c (u x t)`), negated with the signs folded in: bit for bit
        // `-(q*.rotate(t))` (negation is exact and rounding symmetric), with no negation of
        // a vector.
        let (w, u, t) = (self.rotation.w(), self.rotation.vector(), self.translation);
        let uu = u.dot(u);
        let k = (T::TWO - (w * w + uu)) * T::TWO;
        let (a, b, c) = (T::ONE - k * uu, k * u.dot(t), k * w);
        Self {
            rotation: self.rotation.inverse(),
            translation: t * (-a) - u * b + u.cross(t) * c,
        }
    }

    /// The same displacement written in another frame: with `self = ^B D` written in frame B
    /// and `a_b = ^A_B D`, returns `^A D = ^A_B D ^B D ^B_A D`.
    ///
    /// ```
    /// use rotkit::{Displacement3, UnitQuaternion, UnitVector3, Vector3};
    /// // A half turn about B's z axis; B's origin is at (5, 0, 0) in A.
    /// let in_b = Displacement3::from_rotation(UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::PI));
    /// let a_b = Displacement3::from_translation(Vector3::new(5.0, 0.0, 0.0));
    /// let in_a = in_b.in_frame(a_b);
    /// assert!((in_a.transform_point(Vector3::ZERO) - Vector3::new(10.0, 0.0, 0.0)).norm() < 1e-14);
    /// ```
    #[must_use]
    pub fn in_frame(self, a_b: Self) -> Self {
        a_b * self * a_b.inverse()
    }

    /// The 6x6 adjoint matrix by rows, acting on twists `(w, v)` (angular part first):
    /// `[[R, 0], [hat(t) R, R]]`, so that `D exp(xi) D^-1 = exp(Ad_D xi)` (Murray, Li, Sastry
    /// 1994, eq. 2.58 with the blocks swapped for the angular-first order).
    ///
    /// ```
    /// use rotkit::{Displacement3, Vector3};
    /// let ad = Displacement3::from_translation(Vector3::new(1.0, 2.0, 3.0)).adjoint();
    /// assert_eq!(ad[3], [0.0, -3.0, 2.0, 1.0, 0.0, 0.0]);
    /// assert_eq!(ad[0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn adjoint(self) -> [[T; 6]; 6] {
        let r = self.rotation.to_rotation_matrix().matrix();
        let tr = self.translation.hat() * r;
        let (r, tr) = (r.to_rows(), tr.to_rows());
        let mut ad = [[T::ZERO; 6]; 6];
        for i in 0..3 {
            for j in 0..3 {
                ad[i][j] = r[i][j];
                ad[i + 3][j + 3] = r[i][j];
                ad[i + 3][j] = tr[i][j];
            }
        }
        ad
    }

    /// The adjoint applied to a twist, `Ad_D (w, v) = (R w, R v + t x R w)`: a body twist of a
    /// frame at `D` expressed in the fixed frame (`xi_s = Ad_D xi_b`).
    ///
    /// ```
    /// use rotkit::{Displacement3, Twist3};
    /// let d = Displacement3::exp(Twist3::from_array([0.1, 0.2, 0.3, 1.0, 2.0, 3.0]));
    /// let xi = Twist3::from_array([0.5, -0.25, 0.75, 0.1, 0.2, 0.3]);
    /// let lhs = d * Displacement3::exp(xi) * d.inverse();
    /// let rhs = Displacement3::exp(d.transform_twist(xi));
    /// assert!((lhs.log() - rhs.log()).max_abs() < 1e-14);
    /// ```
    #[must_use]
    pub fn transform_twist(self, xi: Twist3<T>) -> Twist3<T> {
        let w = self.rotation.rotate(xi.angular);
        let v = self.rotation.rotate(xi.linear) + self.translation.cross(w);
        Twist3::new(w, v)
    }

    /// The same displacement with its quaternion rescaled to unit length (after long products,
    /// whose roundings let it drift from unit length by about `eps` per step).
    ///
    /// ```
    /// use rotkit::f64::{Displacement3, Twist3};
    /// let step = Displacement3::exp(Twist3::from_array([0.01, 0.02, 0.03, 0.1, 0.0, 0.0]));
    /// let mut d = Displacement3::identity();
    /// for _ in 0..1000 {
    ///     d = (d * step).renormalize();
    /// }
    /// let [w, x, y, z] = d.rotation().to_wxyz();
    /// assert!((w * w + x * x + y * y + z * z - 1.0).abs() < 4.0 * f64::EPSILON);
    /// ```
    #[must_use]
    pub fn renormalize(self) -> Self {
        let [w, x, y, z] = self.rotation.to_wxyz();
        let q = UnitQuaternion::new_normalize(w, x, y, z).unwrap_or(self.rotation);
        Self::new(q, self.translation)
    }

    /// True unless a number is infinite or NaN.
    ///
    /// ```
    /// assert!(rotkit::Displacement3::<f64>::identity().is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        let [w, x, y, z] = self.rotation.to_wxyz();
        w.is_finite()
            && x.is_finite()
            && y.is_finite()
            && z.is_finite()
            && self.translation.is_finite()
    }

    /// Converts to another scalar type (the rotation renormalised).
    ///
    /// ```
    /// use rotkit::{Displacement3, Vector3};
    /// let d: Displacement3<f32> = Displacement3::from_translation(Vector3::new(1.0, 2.0, 3.0)).cast();
    /// assert_eq!(d.translation().x, 1.0f32);
    /// ```
    #[must_use]
    pub fn cast<U: Real>(self) -> Displacement3<U> {
        Displacement3::new(self.rotation.cast(), self.translation.cast())
    }
}

/// `b(t) = (t - sin t) / t^3` from `x = t^2 < 4`: its Taylor series
/// `sum (-1)^k x^k / (2k + 3)!` to `k = 11` (the next term is below `eps b / 100` at `t = 2`),
/// by Estrin's scheme (independent pairs, a short dependency chain).
#[inline]
fn exp_b_series<T: Real>(x: T) -> T {
    const C: [f64; 12] = [
        0.166_666_666_666_666_66,
        -0.008_333_333_333_333_333,
        0.000_198_412_698_412_698_4,
        -2.755_731_922_398_589_3e-6,
        2.505_210_838_544_172e-8,
        -1.605_904_383_682_161_3e-10,
        7.647_163_731_819_816e-13,
        -2.811_457_254_345_520_6e-15,
        8.220_635_246_624_33e-18,
        -1.957_294_106_339_126_3e-20,
        3.868_170_170_630_684e-23,
        -6.446_950_284_384_474e-26,
    ];
    let c = |k: usize| T::from_f64(C[k]);
    let (x2, x4) = (x * x, x * x * (x * x));
    let pair = |k: usize| c(k) + c(k + 1) * x;
    let q0 = pair(0) + pair(2) * x2;
    let q1 = pair(4) + pair(6) * x2;
    let q2 = pair(8) + pair(10) * x2;
    q0 + (q1 + q2 * x4) * x4
}

// v / |v| for v != 0, also where |v| overflows.
fn direction<T: Real>(v: Vector3<T>) -> Vector3<T> {
    let u = v * v.max_abs().pow2_recip();
    u / u.norm()
}

fn block<T: Real>(rows: [[T; 4]; 4]) -> [[T; 3]; 3] {
    [
        [rows[0][0], rows[0][1], rows[0][2]],
        [rows[1][0], rows[1][1], rows[1][2]],
        [rows[2][0], rows[2][1], rows[2][2]],
    ]
}

fn column<T: Real>(rows: [[T; 4]; 4]) -> Vector3<T> {
    Vector3::new(rows[0][3], rows[1][3], rows[2][3])
}

// Finite entries and a last row of (0, 0, 0, 1) to `tolerance`.
fn check_homogeneous<T: Real>(rows: [[T; 4]; 4], tolerance: T) -> Result<()> {
    if !rows.iter().flatten().all(|x| x.is_finite()) {
        return Err(Error::NotFinite { what: "matrix" });
    }
    let last = rows[3];
    let dev = last[0]
        .abs()
        .max(last[1].abs())
        .max(last[2].abs())
        .max((last[3] - T::ONE).abs());
    if !within_tolerance(dev, tolerance)? {
        return Err(Error::NotHomogeneous {
            deviation: dev.to_f64(),
        });
    }
    Ok(())
}

impl<T: Real> Mul for Displacement3<T> {
    type Output = Self;
    /// `b * a` applies `a` first.
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        self.mul_displacement(rhs)
    }
}

impl<T: Real> MulAssign for Displacement3<T> {
    #[inline]
    fn mul_assign(&mut self, rhs: Self) {
        *self = self.mul_displacement(rhs);
    }
}

impl<T: Real> Mul<Vector3<T>> for Displacement3<T> {
    type Output = Vector3<T>;
    /// Displaces a *point* (`R p + t`); for a free vector use
    /// [`Displacement3::transform_vector`].
    #[inline]
    fn mul(self, p: Vector3<T>) -> Vector3<T> {
        self.transform_point(p)
    }
}

impl<T: Real> From<UnitQuaternion<T>> for Displacement3<T> {
    #[inline]
    fn from(q: UnitQuaternion<T>) -> Self {
        Self::from_rotation(q)
    }
}

impl<T: Real> From<RotationMatrix<T>> for Displacement3<T> {
    #[inline]
    fn from(r: RotationMatrix<T>) -> Self {
        Self::from_rotation(r)
    }
}

impl<T: Real> TryFrom<[[T; 4]; 4]> for Displacement3<T> {
    type Error = Error;
    /// Validated as [`Displacement3::from_homogeneous`].
    fn try_from(rows: [[T; 4]; 4]) -> Result<Self> {
        Self::from_homogeneous(rows)
    }
}

impl<T: Real> From<Displacement3<T>> for [[T; 4]; 4] {
    #[inline]
    fn from(d: Displacement3<T>) -> Self {
        d.to_homogeneous()
    }
}

#[cfg(feature = "approx")]
mod approx_impl {
    use super::Displacement3;
    use approx::{AbsDiffEq, RelativeEq, UlpsEq};

    // The rotation compares as a rotation (q and -q equal), the translation element by element.
    macro_rules! impl_approx {
        ($t:ty) => {
            impl AbsDiffEq for Displacement3<$t> {
                type Epsilon = $t;
                fn default_epsilon() -> $t {
                    <$t>::default_epsilon()
                }
                fn abs_diff_eq(&self, o: &Self, eps: $t) -> bool {
                    self.rotation.abs_diff_eq(&o.rotation, eps)
                        && self
                            .translation
                            .to_array()
                            .abs_diff_eq(&o.translation.to_array(), eps)
                }
            }
            impl RelativeEq for Displacement3<$t> {
                fn default_max_relative() -> $t {
                    <$t>::default_max_relative()
                }
                fn relative_eq(&self, o: &Self, eps: $t, rel: $t) -> bool {
                    self.rotation.relative_eq(&o.rotation, eps, rel)
                        && self.translation.to_array().relative_eq(
                            &o.translation.to_array(),
                            eps,
                            rel,
                        )
                }
            }
            impl UlpsEq for Displacement3<$t> {
                fn default_max_ulps() -> u32 {
                    <$t>::default_max_ulps()
                }
                fn ulps_eq(&self, o: &Self, eps: $t, ulps: u32) -> bool {
                    self.rotation.ulps_eq(&o.rotation, eps, ulps)
                        && self
                            .translation
                            .to_array()
                            .ulps_eq(&o.translation.to_array(), eps, ulps)
                }
            }
        };
    }
    impl_approx!(f64);
    impl_approx!(f32);
}

#[cfg(test)]
mod hot_path_tests {
    use super::{Displacement3, exp_b_series};
    use crate::uses::calculus::coef_b;
    use crate::{Twist3, UnitQuaternion, Vector3};

    /// Angles across exp's branch points (1 and 2 rad, pi, 4 rad), on a few axes.
    fn twists() -> impl Iterator<Item = Twist3> {
        let axes = [
            Vector3::new(0.0, 0.0, 1.0),
            Vector3::new(-0.6172, 0.3086, 0.7236),
            Vector3::new(1e-9, -2e-9, 1.0),
        ];
        (0..3000).flat_map(move |i| {
            let angle = 4.5 * f64::from(i) / 3000.0;
            axes.map(|a| {
                let w = a * (angle / a.norm());
                Twist3::new(w, Vector3::new(0.3, -1.2, 0.7) * (1.0 + angle))
            })
        })
    }

    #[test]
    fn exp_rotation_is_the_quaternion_exp_bit_for_bit() {
        for xi in twists() {
            let d = Displacement3::exp(xi);
            let q = UnitQuaternion::exp(xi.angular);
            assert_eq!(d.rotation().to_wxyz(), q.to_wxyz(), "{xi:?}");
        }
    }

    #[test]
    fn exp_b_series_is_the_long_series_to_an_eps() {
        for i in 0..=2000 {
            let t = 2.0 * f64::from(i) / 2000.0;
            let (short, long) = (exp_b_series(t * t), coef_b(t));
            assert!(
                (short - long).abs() <= f64::EPSILON * long,
                "{t}: {short} {long}"
            );
        }
    }

    #[test]
    fn inverse_translation_is_the_conjugate_rotation_negated_bit_for_bit() {
        for xi in twists() {
            let d = Displacement3::exp(xi);
            let r = d.rotation().inverse();
            assert_eq!(d.inverse().translation(), -r.rotate(d.translation()));
        }
    }
}
