//! [`Displacement2`]: planar rigid displacements, in every form the lecture gives, and
//! [`Pole`], the lecture's "obvious idea 1" (a rotation about a center, or a translation).

use crate::spatial::matrix::default_orthonormality_tolerance;
use crate::{Error, Matrix3, Real, Result, Rotation2, Twist2, Vector2};
use core::ops::{Mul, MulAssign};

/// A planar rigid displacement (an element of SE(2)): rotate about the origin by `theta`, then
/// translate by `t = (dx, dy)`:
///
/// `p' = R(theta) p + t`, homogeneous form `[[c, -s, dx], [s, c, dy], [0, 0, 1]]`.
///
/// The lecture's forms, each both ways:
///
/// | form | from | to |
/// |---|---|---|
/// | `(dx, dy, theta)` ("obvious idea 2") | [`from_pose`](Self::from_pose) | [`to_pose`](Self::to_pose) |
/// | the same about a chosen origin `O` | [`from_pose_about`](Self::from_pose_about) | [`to_pose_about`](Self::to_pose_about) |
/// | rotation about a center, `((x, y), theta)` ("obvious idea 1") | [`from_rotation_about`](Self::from_rotation_about), [`from_pole`](Self::from_pole) | [`to_pole`](Self::to_pole) |
/// | pure translation `(dx, dy)` | [`from_translation`](Self::from_translation) | [`as_translation`](Self::as_translation) |
/// | homogeneous 3x3 matrix (for operating on points) | [`from_homogeneous`](Self::from_homogeneous) | [`to_homogeneous`](Self::to_homogeneous) |
/// | twist `(vx, vy, omega)` (exponential coordinates) | [`exp`](Self::exp) | [`log`](Self::log) |
///
/// Conventions (docs/CONVENTIONS.md):
/// - Displacements are active: they move points. `b * a` applies `a` first, then `b`;
///   [`then`](Self::then) reads in the lecture's order, `{a; b} = b * a`.
/// - Frames: `^B_A D` moves frame B onto frame A and, read the other way, transforms
///   coordinates from A to B, `^B p = ^B_A D ^A p`. Its pose `(dx, dy, theta)` is frame A's
///   origin and orientation written in frame B.
/// - Angles are radians; on output in `(-pi, pi]`.
///
/// ```
/// use rotkit::{Displacement2, Pole, Vector2};
/// use std::f64::consts::FRAC_PI_2;
/// // A quarter turn about the point (1, 0) ...
/// let d = Displacement2::from_rotation_about(Vector2::new(1.0, 0.0), FRAC_PI_2)?;
/// // ... is a quarter turn about the origin followed by the translation (1, -1).
/// let [dx, dy, theta] = d.to_pose();
/// assert!((dx - 1.0).abs() < 1e-15 && (dy + 1.0).abs() < 1e-15 && theta == FRAC_PI_2);
/// // The center is the fixed point, and the pole form gives it back.
/// assert!((d.transform_point(Vector2::new(1.0, 0.0)) - Vector2::new(1.0, 0.0)).norm() < 1e-15);
/// let Pole::Rotation { center, angle } = d.to_pole()? else { unreachable!() };
/// assert!((center - Vector2::new(1.0, 0.0)).norm() < 1e-15 && angle == FRAC_PI_2);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Displacement2<T = f64> {
    rotation: Rotation2<T>,
    translation: Vector2<T>,
}

impl<T: Real> Default for Displacement2<T> {
    fn default() -> Self {
        Self::IDENTITY
    }
}

/// The lecture's "obvious idea 1": a planar displacement is a rotation about a fixed center
/// (the pole) or a pure translation, which has no fixed point.
///
/// [`Displacement2::to_pole`] returns this tagged result, never a center at infinity or a
/// division by zero: `Translation` exactly when the rotation is the identity, and otherwise the
/// center, accurate however small the angle (the center then lies far away, at a distance
/// `|t| / (2 |sin(theta/2)|)`).
///
/// ```
/// use rotkit::{Displacement2, Pole, Vector2};
/// let slide = Displacement2::from_translation(Vector2::new(2.0, 0.0));
/// assert_eq!(slide.to_pole()?, Pole::Translation(Vector2::new(2.0, 0.0)));
/// let nearly: Displacement2 = Displacement2::from_pose(2.0, 0.0, 1e-12)?;
/// let Pole::Rotation { center, angle } = nearly.to_pole()? else { unreachable!() };
/// assert!((center.y - 2e12).abs() < 1e-3 && angle == 1e-12);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Pole<T = f64> {
    /// A rotation by `angle` (radians, in `(-pi, pi]` on output, non-zero) about `center`.
    Rotation {
        /// The fixed point.
        center: Vector2<T>,
        /// The angle of rotation.
        angle: T,
    },
    /// A pure translation by the given vector.
    Translation(Vector2<T>),
}

impl<T: Real> Displacement2<T> {
    /// The identity displacement.
    pub const IDENTITY: Self = Self {
        rotation: Rotation2::IDENTITY,
        translation: Vector2::ZERO,
    };

    /// The identity.
    ///
    /// ```
    /// assert_eq!(rotkit::Displacement2::<f64>::identity().to_pose(), [0.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn identity() -> Self {
        Self::IDENTITY
    }

    /// From its parts: rotate about the origin by `rotation`, then translate by `translation`.
    ///
    /// ```
    /// use rotkit::{Displacement2, Rotation2, Vector2};
    /// let d = Displacement2::new(Rotation2::from_angle(0.5), Vector2::new(1.0, 2.0));
    /// assert_eq!(d.translation(), Vector2::new(1.0, 2.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(rotation: Rotation2<T>, translation: Vector2<T>) -> Self {
        Self {
            rotation,
            translation,
        }
    }

    /// From `(dx, dy, theta)` (the lecture's "obvious idea 2"): rotate about the origin by
    /// `theta` radians, then translate by `(dx, dy)`. An error if a number is not finite.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d = Displacement2::from_pose(1.0, 2.0, std::f64::consts::PI)?;
    /// assert_eq!(d.transform_point(Vector2::new(1.0, 0.0)), Vector2::new(0.0, 2.0));
    /// assert!(Displacement2::from_pose(f64::NAN, 0.0, 0.0).is_err());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_pose(dx: T, dy: T, theta: T) -> Result<Self> {
        if !(dx.is_finite() && dy.is_finite()) {
            return Err(Error::NotFinite {
                what: "translation",
            });
        }
        Ok(Self::new(
            Rotation2::try_from_angle(theta)?,
            Vector2::new(dx, dy),
        ))
    }

    /// From `(dx, dy, theta)` the caller knows to be finite; no check.
    ///
    /// ```
    /// let d = rotkit::Displacement2::from_pose_unchecked(1.0, 2.0, 0.0);
    /// assert_eq!(d.to_pose(), [1.0, 2.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_pose_unchecked(dx: T, dy: T, theta: T) -> Self {
        Self::new(Rotation2::from_angle(theta), Vector2::new(dx, dy))
    }

    #[doc(alias = "normalize")]
    /// The same displacement with its rotation brought back to unit length
    /// ([`Rotation2::renormalize`]), for one that drifted through many unchecked products; the
    /// translation is kept. A rotation already within rounding of unit is left unchanged.
    ///
    /// ```
    /// use rotkit::{Displacement2, Twist2};
    /// let step = Displacement2::exp(Twist2::new(0.01_f32, 0.0, 1e-3));
    /// let mut d = Displacement2::identity();
    /// for _ in 0..100_000 {
    ///     d = d * step; // unchecked products: the rotation's length drifts
    /// }
    /// let r = d.renormalize().rotation();
    /// let n2 = f64::from(r.cos()).powi(2) + f64::from(r.sin()).powi(2);
    /// assert!((n2 - 1.0).abs() <= 4.0 * f64::from(f32::EPSILON));
    /// assert_eq!(d.renormalize().translation(), d.translation());
    /// ```
    #[must_use]
    #[inline]
    pub fn renormalize(self) -> Self {
        Self {
            rotation: self.rotation.renormalize(),
            translation: self.translation,
        }
    }

    /// `[dx, dy, theta]` with `theta` in `(-pi, pi]`: the translation and the angle.
    ///
    /// ```
    /// let d = rotkit::Displacement2::from_pose(1.0, 2.0, 0.5)?;
    /// assert_eq!(d.to_pose(), [1.0, 2.0, 0.5]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn to_pose(self) -> [T; 3] {
        [
            self.translation.x,
            self.translation.y,
            self.rotation.angle(),
        ]
    }

    /// From `(dx, dy, theta)` about a chosen origin `O` (the lecture's "given O, a
    /// displacement is a rotation about O, then a translation"): `p' = O + R (p - O) + d`.
    /// With `O` at the origin this is [`from_pose`](Self::from_pose).
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let o = Vector2::new(1.0, 1.0);
    /// let d = Displacement2::from_pose_about(o, 2.0, 0.0, std::f64::consts::FRAC_PI_2)?;
    /// // O itself just translates by d.
    /// assert!((d.transform_point(o) - Vector2::new(3.0, 1.0)).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_pose_about(origin: Vector2<T>, dx: T, dy: T, theta: T) -> Result<Self> {
        if !origin.is_finite() {
            return Err(Error::NotFinite { what: "origin" });
        }
        let d = Self::from_pose(dx, dy, theta)?;
        // t = d + (I - R) O.
        let t = d.translation + d.rotation.one_minus_apply(origin);
        if !t.is_finite() {
            return Err(Error::NotFinite {
                what: "translation (overflow)",
            });
        }
        Ok(Self::new(d.rotation, t))
    }

    /// `[dx, dy, theta]` about a chosen origin `O`: the displacement as a rotation about `O`
    /// by `theta`, then a translation by `(dx, dy) = t - (I - R) O` (the motion of the point
    /// at `O`). The numbers depend on `O`, which is why the lecture calls them "good for
    /// communication" only once `O` is agreed.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d: Displacement2 = Displacement2::from_rotation_about(Vector2::new(3.0, 4.0), 1.0)?;
    /// // About its own center a rotation does not translate at all.
    /// let [dx, dy, theta] = d.to_pose_about(Vector2::new(3.0, 4.0));
    /// assert!(dx.abs() < 1e-15 && dy.abs() < 1e-15 && theta == 1.0);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn to_pose_about(self, origin: Vector2<T>) -> [T; 3] {
        let d = self.translation - self.rotation.one_minus_apply(origin);
        [d.x, d.y, self.rotation.angle()]
    }

    /// A pure translation by `t`.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d = Displacement2::from_translation(Vector2::new(1.0, -1.0));
    /// assert_eq!(d.transform_point(Vector2::ZERO), Vector2::new(1.0, -1.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_translation(t: Vector2<T>) -> Self {
        Self::new(Rotation2::IDENTITY, t)
    }

    /// A rotation about the origin.
    ///
    /// ```
    /// use rotkit::{Displacement2, Rotation2};
    /// let d = Displacement2::from_rotation(Rotation2::from_angle(0.5));
    /// assert_eq!(d.to_pose(), [0.0, 0.0, 0.5]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_rotation(rotation: Rotation2<T>) -> Self {
        Self::new(rotation, Vector2::ZERO)
    }

    /// The rotation by `angle` radians about `center` (the lecture's `((x, y), theta)`):
    /// `p' = c + R (p - c)`, so `t = (I - R) c`, computed with `1 - cos` in half-angle form so
    /// that small angles keep full relative accuracy. An angle of 0 gives the identity.
    ///
    /// Errors: a non-finite number, or a translation that overflows (a center beyond half the
    /// largest finite number).
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let c = Vector2::new(2.0, 0.0);
    /// let d = Displacement2::from_rotation_about(c, std::f64::consts::PI)?;
    /// assert!((d.transform_point(Vector2::ZERO) - Vector2::new(4.0, 0.0)).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_rotation_about(center: Vector2<T>, angle: T) -> Result<Self> {
        if !center.is_finite() {
            return Err(Error::NotFinite { what: "center" });
        }
        let r = Rotation2::try_from_angle(angle)?;
        let t = r.one_minus_apply(center);
        if !t.is_finite() {
            return Err(Error::NotFinite {
                what: "translation (overflow)",
            });
        }
        Ok(Self::new(r, t))
    }

    /// From the tagged pole form: a rotation about a center, or a translation.
    ///
    /// ```
    /// use rotkit::{Displacement2, Pole, Vector2};
    /// let p = Pole::Rotation { center: Vector2::new(1.0, 2.0), angle: 0.5 };
    /// let d = Displacement2::from_pole(p)?;
    /// assert!((d.transform_point(Vector2::new(1.0, 2.0)) - Vector2::new(1.0, 2.0)).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_pole(pole: Pole<T>) -> Result<Self> {
        match pole {
            Pole::Rotation { center, angle } => Self::from_rotation_about(center, angle),
            Pole::Translation(t) if t.is_finite() => Ok(Self::from_translation(t)),
            Pole::Translation(_) => Err(Error::NotFinite {
                what: "translation",
            }),
        }
    }

    /// The pole form: the fixed center and angle of a displacement that is not a translation,
    /// or the translation of one that is (the rotation exactly the identity). See [`Pole`].
    ///
    /// The center solves `(I - R) c = t`: `c = (t + cot(theta/2) J t) / 2` with `J` the
    /// quarter turn. `cot(theta/2)` is `(1 + cos) / sin` for `cos >= 0` and `sin / (1 - cos)`
    /// otherwise, the form without cancellation in each range, so the center is accurate to a
    /// few ulps (relative to its distance from the origin) however close `theta` is to 0 or pi.
    ///
    /// Error: [`Error::PoleOverflow`] when the center lies beyond the largest finite number
    /// (a tiny angle with a large translation, `|t| / (2 |sin(theta/2)|) > MAX`).
    ///
    /// ```
    /// use rotkit::{Displacement2, Pole, Vector2};
    /// // A half turn, then a step of 2 up: a half turn about (0, 1).
    /// let d = Displacement2::from_pose(0.0, 2.0, std::f64::consts::PI)?;
    /// let Pole::Rotation { center, angle } = d.to_pole()? else { unreachable!() };
    /// assert!((center - Vector2::new(0.0, 1.0)).norm() < 1e-16 && angle == std::f64::consts::PI);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn to_pole(self) -> Result<Pole<T>> {
        let (c, s) = (self.rotation.cos(), self.rotation.sin());
        let t = self.translation;
        if s == T::ZERO && c > T::ZERO {
            return Ok(Pole::Translation(t));
        }
        let angle = self.rotation.angle();
        let center = if t == Vector2::ZERO {
            Vector2::ZERO
        } else if c >= T::ZERO {
            // (k / 2) t with k = cot(theta/2) = (1 + c) / s; the order of the operations lets an
            // intermediate overflow only when the center itself does.
            let h = (T::ONE + c) * T::HALF;
            let kt = if t.max_abs() <= T::ONE {
                (t / s) * h
            } else {
                t * (h / s)
            };
            Vector2::new(t.x * T::HALF - kt.y, t.y * T::HALF + kt.x)
        } else {
            // k / 2 = sin / (2 (1 - cos)), at most 1/2 in size here.
            let h = s / (T::ONE - c) * T::HALF;
            Vector2::new(t.x * T::HALF - h * t.y, t.y * T::HALF + h * t.x)
        };
        if !center.is_finite() {
            return Err(Error::PoleOverflow {
                angle: angle.to_f64(),
                translation: t.norm().to_f64(),
            });
        }
        Ok(Pole::Rotation { center, angle })
    }

    /// The translation, if this is a pure translation (the rotation exactly the identity);
    /// `None` otherwise.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// assert_eq!(Displacement2::from_translation(Vector2::new(1.0, 2.0)).as_translation(), Some(Vector2::new(1.0, 2.0)));
    /// assert_eq!(Displacement2::from_pose(1.0, 2.0, 0.1)?.as_translation(), None);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn as_translation(self) -> Option<Vector2<T>> {
        if self.is_translation() {
            Some(self.translation)
        } else {
            None
        }
    }

    /// True when the rotation is exactly the identity.
    ///
    /// ```
    /// assert!(rotkit::Displacement2::<f64>::identity().is_translation());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_translation(self) -> bool {
        self.rotation.sin() == T::ZERO && self.rotation.cos() > T::ZERO
    }

    /// The rotation part (about the origin).
    ///
    /// ```
    /// let d = rotkit::Displacement2::from_pose(1.0, 2.0, 0.5)?;
    /// assert_eq!(d.rotation().angle(), 0.5);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub const fn rotation(self) -> Rotation2<T> {
        self.rotation
    }

    /// The translation part `t`: where the origin goes.
    ///
    /// ```
    /// let d = rotkit::Displacement2::from_pose(1.0, 2.0, 0.5)?;
    /// assert_eq!(d.translation(), rotkit::Vector2::new(1.0, 2.0));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub const fn translation(self) -> Vector2<T> {
        self.translation
    }

    /// The rotation angle in `(-pi, pi]`.
    ///
    /// ```
    /// assert_eq!(rotkit::Displacement2::from_pose(1.0, 2.0, -0.5)?.angle(), -0.5);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn angle(self) -> T {
        self.rotation.angle()
    }

    /// The homogeneous matrix by rows, `[[c, -s, dx], [s, c, dy], [0, 0, 1]]`: the lecture's
    /// "tidy it up using homogeneous coordinates", `(p', 1) = H (p, 1)`.
    ///
    /// ```
    /// let h = rotkit::Displacement2::from_pose(1.0, 2.0, 0.0)?.to_homogeneous();
    /// assert_eq!(h, [[1.0, 0.0, 1.0], [0.0, 1.0, 2.0], [0.0, 0.0, 1.0]]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn to_homogeneous(self) -> [[T; 3]; 3] {
        let [[a, b], [c, d]] = self.rotation.to_rows();
        let t = self.translation;
        [[a, b, t.x], [c, d, t.y], [T::ZERO, T::ZERO, T::ONE]]
    }

    /// The homogeneous matrix as a general [`Matrix3`].
    ///
    /// ```
    /// use rotkit::{Displacement2, Matrix3};
    /// assert_eq!(Displacement2::<f64>::identity().to_matrix3(), Matrix3::IDENTITY);
    /// ```
    #[must_use]
    pub fn to_matrix3(self) -> Matrix3<T> {
        Matrix3::from_rows(self.to_homogeneous())
    }

    /// From a homogeneous 3x3 matrix by rows, validated: every entry finite, the last row
    /// `(0, 0, 1)` and the rotation block orthonormal with determinant +1, both to the
    /// [default tolerance](crate::spatial::matrix::default_orthonormality_tolerance) (1e-6); the
    /// block is then replaced by its nearest rotation.
    ///
    /// The error says what is wrong and by how much: [`Error::NotHomogeneous`] with the last
    /// row's deviation, [`Error::NotOrthonormal`] with the worst constraint,
    /// [`Error::Reflection`] with the determinant.
    ///
    /// ```
    /// use rotkit::{Displacement2, Error};
    /// let d = Displacement2::from_homogeneous([[0.0, -1.0, 1.0], [1.0, 0.0, 2.0], [0.0, 0.0, 1.0]])?;
    /// assert_eq!(d.to_pose(), [1.0, 2.0, std::f64::consts::FRAC_PI_2]);
    /// let bad = Displacement2::from_homogeneous([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.5, 0.0, 1.0]]);
    /// assert_eq!(bad, Err(Error::NotHomogeneous { deviation: 0.5 }));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_homogeneous(rows: [[T; 3]; 3]) -> Result<Self> {
        Self::from_homogeneous_with_tolerance(rows, default_orthonormality_tolerance())
    }

    /// As [`from_homogeneous`](Self::from_homogeneous) with a tolerance of your choice (on the
    /// last row and on `|R^T R - I|`).
    ///
    /// ```
    /// use rotkit::Displacement2;
    /// let m = [[1.0, 1e-4, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    /// assert!(Displacement2::from_homogeneous_with_tolerance(m, 1e-6).is_err());
    /// assert!(Displacement2::from_homogeneous_with_tolerance(m, 1e-3).is_ok());
    /// ```
    pub fn from_homogeneous_with_tolerance(rows: [[T; 3]; 3], tolerance: T) -> Result<Self> {
        check_homogeneous(rows, tolerance)?;
        let r = Rotation2::from_rows_with_tolerance(block(rows), tolerance)?;
        Ok(Self::new(r, Vector2::new(rows[0][2], rows[1][2])))
    }

    /// From a homogeneous matrix whose rotation block may be far from orthonormal: any block
    /// with positive determinant is replaced by its nearest rotation (the polar factor); the
    /// last row must still be `(0, 0, 1)` to the default tolerance.
    ///
    /// ```
    /// use rotkit::Displacement2;
    /// let d = Displacement2::from_homogeneous_nearest([[2.0, 0.0, 1.0], [0.0, 0.5, 0.0], [0.0, 0.0, 1.0]])?;
    /// assert_eq!(d.to_pose(), [1.0, 0.0, 0.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_homogeneous_nearest(rows: [[T; 3]; 3]) -> Result<Self> {
        check_homogeneous(rows, default_orthonormality_tolerance())?;
        let r = Rotation2::from_rows_nearest(block(rows))?;
        Ok(Self::new(r, Vector2::new(rows[0][2], rows[1][2])))
    }

    /// From a homogeneous matrix the caller knows to be a displacement; no check (the first
    /// column is taken as `(cos, sin)`, the last as the translation).
    ///
    /// ```
    /// let d = rotkit::Displacement2::from_homogeneous_unchecked([[1.0, 0.0, 3.0], [0.0, 1.0, 4.0], [0.0, 0.0, 1.0]]);
    /// assert_eq!(d.translation().y, 4.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_homogeneous_unchecked(rows: [[T; 3]; 3]) -> Self {
        Self::new(
            Rotation2::from_cos_sin_unchecked(rows[0][0], rows[1][0]),
            Vector2::new(rows[0][2], rows[1][2]),
        )
    }

    /// Displaces a point: `R p + t`.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d = Displacement2::from_pose(1.0, 0.0, std::f64::consts::FRAC_PI_2)?;
    /// assert!((d.transform_point(Vector2::X) - Vector2::new(1.0, 1.0)).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_point(self, p: Vector2<T>) -> Vector2<T> {
        self.rotation.rotate(p) + self.translation
    }

    /// Displaces a free vector (a direction, a difference of points): `R v`, not translated.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d = Displacement2::from_pose(5.0, 5.0, 0.0)?;
    /// assert_eq!(d.transform_vector(Vector2::X), Vector2::X);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_vector(self, v: Vector2<T>) -> Vector2<T> {
        self.rotation.rotate(v)
    }

    /// The inverse applied to a point, `R^T (p - t)`, without forming the inverse: with
    /// `self = ^B_A D`, coordinates in B to coordinates in A.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d = Displacement2::from_pose(1.0, 2.0, 0.7)?;
    /// let p = Vector2::new(-3.0, 0.5);
    /// assert!((d.inverse_transform_point(d.transform_point(p)) - p).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse_transform_point(self, p: Vector2<T>) -> Vector2<T> {
        self.rotation.inverse_rotate(p - self.translation)
    }

    /// The inverse applied to a free vector, `R^T v`.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d = Displacement2::from_pose(1.0, 2.0, std::f64::consts::FRAC_PI_2)?;
    /// assert!((d.inverse_transform_vector(Vector2::Y) - Vector2::X).norm() < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse_transform_vector(self, v: Vector2<T>) -> Vector2<T> {
        self.rotation.inverse_rotate(v)
    }

    /// Displaces every point of a slice in place (a batch kernel; the loop vectorises).
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d = Displacement2::from_translation(Vector2::new(1.0, 0.0));
    /// let mut pts = [Vector2::ZERO, Vector2::Y];
    /// d.transform_points(&mut pts);
    /// assert_eq!(pts, [Vector2::new(1.0, 0.0), Vector2::new(1.0, 1.0)]);
    /// ```
    pub fn transform_points(self, points: &mut [Vector2<T>]) {
        let d = self;
        for p in points.iter_mut() {
            *p = d.transform_point(*p);
        }
    }

    /// Displaces `src` into `dst` (equal lengths; an error otherwise).
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d = Displacement2::from_translation(Vector2::new(0.0, 1.0));
    /// let mut out = [Vector2::ZERO; 2];
    /// d.transform_points_into(&[Vector2::ZERO, Vector2::X], &mut out)?;
    /// assert_eq!(out[1], Vector2::new(1.0, 1.0));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn transform_points_into(self, src: &[Vector2<T>], dst: &mut [Vector2<T>]) -> Result<()> {
        if src.len() != dst.len() {
            return Err(Error::WrongLength {
                what: "output slice",
                expected: src.len(),
                got: dst.len(),
            });
        }
        let d = self;
        for (o, p) in dst.iter_mut().zip(src) {
            *o = d.transform_point(*p);
        }
        Ok(())
    }

    /// The product `self * rhs`: apply `rhs` first, then `self`
    /// (`R = R1 R2`, `t = R1 t2 + t1`, the product of the homogeneous matrices).
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let a = Displacement2::from_pose(1.0, 0.0, 0.0)?;
    /// let b = Displacement2::from_pose(0.0, 0.0, std::f64::consts::FRAC_PI_2)?;
    /// // Translate, then turn: the origin goes to (1, 0), then to (0, 1).
    /// assert!((b.mul_displacement(a).transform_point(Vector2::ZERO) - Vector2::Y).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn mul_displacement(self, rhs: Self) -> Self {
        Self {
            rotation: self.rotation.mul_rotation(rhs.rotation),
            translation: self.rotation.rotate(rhs.translation) + self.translation,
        }
    }

    /// `self` first, then `next`, with `next` expressed in the **fixed (space) frame**: the
    /// lecture's `{self; next}`, equal to `next * self`. This is *not* odometry: a step
    /// "drive 1 m, then turn" measured by the robot is in its body frame; compose those with
    /// [`then_local`](Self::then_local).
    ///
    /// ```
    /// use rotkit::Displacement2;
    /// let a = Displacement2::from_pose(1.0, 0.0, 0.5)?;
    /// let b = Displacement2::from_pose(0.0, 2.0, -1.0)?;
    /// assert_eq!(a.then(b), b * a);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn then(self, next: Self) -> Self {
        next.mul_displacement(self)
    }

    #[doc(alias("then_body", "compose_local", "odometry"))]
    /// `self` first, then `next`, with `next` expressed in **`self`'s body frame**: equal to
    /// `self * next`. Odometry: each step `(dx, dy, dtheta)` is measured by the robot from
    /// where it stands.
    ///
    /// ```
    /// use rotkit::Displacement2;
    /// use std::f64::consts::FRAC_PI_2;
    /// // Drive 1 m, turn left a quarter turn, drive 2 m, then a short arc.
    /// let steps = [(1.0, 0.0, 0.0), (0.0, 0.0, FRAC_PI_2), (2.0, 0.0, 0.0), (0.1, 0.0, 0.3)];
    /// let mut pose = Displacement2::identity();
    /// for (dx, dy, dt) in steps {
    ///     pose = pose.then_local(Displacement2::from_pose(dx, dy, dt)?);
    /// }
    /// let [x, y, theta] = pose.to_pose();
    /// // 1 m along x, then 2.1 m along the new heading (y).
    /// assert!((x - 1.0).abs() < 1e-15 && (y - 2.1).abs() < 1e-15);
    /// assert!((theta - (FRAC_PI_2 + 0.3)).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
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
    /// use rotkit::Displacement2;
    /// let d: Displacement2 = Displacement2::from_pose(1.0, 2.0, 0.5)?;
    /// let [dx, dy, theta] = (d.inverse() * d).to_pose();
    /// assert!(dx.abs() < 1e-15 && dy.abs() < 1e-15 && theta.abs() < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Self {
        let (c, s) = (self.rotation.cos(), self.rotation.sin());
        let t = self.translation;
        // -R^T t, written out so that only the first component needs a negation.
        Self {
            rotation: Rotation2::from_cos_sin_unchecked(c, -s),
            translation: Vector2::new(-(c * t.x + s * t.y), s * t.x - c * t.y),
        }
    }

    /// The same displacement written in another frame (the lecture's coordinate transform of a
    /// transform): with `self = ^B D` written in frame B and `a_b = ^A_B D`, returns
    /// `^A D = ^A_B D ^B D ^B_A D`.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// // A half turn about B's origin; B's origin is at (5, 0) in A.
    /// let in_b = Displacement2::from_pose(0.0, 0.0, std::f64::consts::PI)?;
    /// let a_b = Displacement2::from_translation(Vector2::new(5.0, 0.0));
    /// let in_a = in_b.in_frame(a_b);
    /// // In A it is a half turn about (5, 0).
    /// assert!((in_a.transform_point(Vector2::ZERO) - Vector2::new(10.0, 0.0)).norm() < 1e-14);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn in_frame(self, a_b: Self) -> Self {
        a_b * self * a_b.inverse()
    }

    /// The exponential map: the displacement reached from the identity by moving with the
    /// constant twist `xi = (vx, vy, omega)` for unit time,
    /// `R = R(omega)`, `t = V v` with `V = [[a, -b], [b, a]]`, `a = sin(omega) / omega`,
    /// `b = (1 - cos omega) / omega`.
    ///
    /// Computed from one `sin_cos` of `omega / 2`: `a = sinc(omega/2) cos(omega/2)`,
    /// `b = sinc(omega/2) sin(omega/2)`, `sin = 2 sin(omega/2) cos(omega/2)` and
    /// `cos = 1 - 2 sin^2(omega/2)` (or `2 cos^2(omega/2) - 1` past a quarter turn): no
    /// cancellation anywhere, no series, exact limits at `omega = 0`. The translation's length is
    /// at most `|v|`: it overflows only where the exact one exceeds the largest finite number.
    ///
    /// ```
    /// use rotkit::{Displacement2, Twist2, Vector2};
    /// use std::f64::consts::PI;
    /// // Moving at unit speed along x while turning by pi: a half circle of radius 1/pi.
    /// let d = Displacement2::exp(Twist2::new(1.0, 0.0, PI));
    /// assert!((d.translation() - Vector2::new(0.0, 2.0 / PI)).norm() < 1e-16);
    /// assert_eq!(Displacement2::exp(Twist2::new(1.0, 2.0, 0.0)).to_pose(), [1.0, 2.0, 0.0]);
    /// ```
    #[must_use]
    pub fn exp(xi: Twist2<T>) -> Self {
        let h = xi.omega * T::HALF;
        let (sh, ch) = h.sin_cos();
        let k = if h == T::ZERO { T::ONE } else { sh / h };
        let (a, b) = (k * ch, k * sh);
        let sin = T::TWO * sh * ch;
        let sh2 = sh * sh;
        let cos = if sh2 <= T::HALF {
            T::ONE - T::TWO * sh2
        } else {
            T::TWO * ch * ch - T::ONE
        };
        Self {
            rotation: Rotation2::from_cos_sin_unchecked(cos, sin),
            translation: Vector2::new(a * xi.vx - b * xi.vy, b * xi.vx + a * xi.vy),
        }
    }

    /// The logarithm: the twist `(vx, vy, omega)` with `omega` in `(-pi, pi]` whose
    /// exponential is this displacement, `v = V^-1 t` with
    /// `V^-1 = [[alpha, omega/2], [-omega/2, alpha]]`, `alpha = (omega/2) cot(omega/2)`.
    ///
    /// `alpha` is `(omega / sin) (1 + cos) / 2` for `cos >= 0` and
    /// `(omega / 2) sin / (1 - cos)` otherwise: both free of cancellation, exact limits (1 at
    /// `omega = 0`, 0 at pi), no series. `|v| <= (pi/2) |t|`, and `v` is infinite only where
    /// the exact one exceeds the largest finite number (no intermediate overflows first).
    ///
    /// ```
    /// use rotkit::{Displacement2, Twist2};
    /// let xi: Twist2 = Twist2::new(0.5, -1.0, 2.0);
    /// let back = Displacement2::exp(xi).log();
    /// assert!((back - xi).to_array().iter().all(|e| e.abs() < 1e-15));
    /// ```
    #[must_use]
    pub fn log(self) -> Twist2<T> {
        let (alpha, half, w) = log_coefficients(self.rotation);
        let t = self.translation;
        let v = Vector2::new(alpha * t.x + half * t.y, alpha * t.y - half * t.x);
        if v.is_finite() {
            return Twist2::from_parts(v, w);
        }
        // half * t overflows (|half| up to pi/2) where the sum may not: halve t (exact here).
        // Still infinite only when the exact |v| <= (pi/2) |t| exceeds the largest number.
        let t = t * T::HALF;
        let v = Vector2::new(alpha * t.x + half * t.y, alpha * t.y - half * t.x);
        Twist2::from_parts(v * T::TWO, w)
    }

    /// `exp(s log D)`: the fraction `s` of this displacement along its constant-velocity screw
    /// path (a rotation about the pole at a constant rate, or a straight translation).
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d: Displacement2 = Displacement2::from_rotation_about(Vector2::new(1.0, 1.0), 1.0)?;
    /// let half = d.powf(0.5);
    /// assert!((half * half).to_pose().iter().zip(d.to_pose()).all(|(a, b)| (a - b).abs() < 1e-15));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    ///
    /// For finite `s` the result is finite wherever the exact one is (for `|s| <= 1` always: the
    /// translation is then no longer than this one's), also where the twist `s log D` itself
    /// overflows: there the translation is `t (e^(i s w) - 1) / (e^(i w) - 1)` as a complex
    /// product, `= t e^(i (s - 1) w / 2) sin(s w / 2) / sin(w / 2)`.
    #[must_use]
    pub fn powf(self, s: T) -> Self {
        let xi = self.log() * s;
        if xi.is_finite() || !s.is_finite() {
            return Self::exp(xi);
        }
        self.powf_beyond_max(s)
    }

    // D^s where s log D overflows: V(s w) s V(w)^-1 is, as complex numbers,
    // (e^(i s w) - 1) / (e^(i w) - 1) (V(w) = (e^(i w) - 1) / (i w)), computed from half angles.
    #[cold]
    fn powf_beyond_max(self, s: T) -> Self {
        let rotation = self.rotation.powf(s);
        let w = self.rotation.angle();
        let t = self.translation;
        let h = Rotation2::from_angle(w * T::HALF);
        if h.sin() == T::ZERO {
            // No rotation: a straight line, t s (infinite only where the exact one is).
            return Self {
                rotation,
                translation: t * s,
            };
        }
        let hs = Rotation2::from_angle_times(w * T::HALF, s);
        let k = hs.sin() / h.sin();
        // Halving a large t first keeps the rotation of it from overflowing where k t does not.
        let big = t.max_abs() > T::ONE;
        let t = if big { t * T::HALF } else { t };
        let p = hs.mul_rotation(h.inverse()).rotate(t) * k;
        Self {
            rotation,
            translation: if big { p * T::TWO } else { p },
        }
    }

    /// The adjoint matrix `Ad_D`, acting on twists `(vx, vy, omega)`:
    /// `[[c, -s, ty], [s, c, -tx], [0, 0, 1]]`, so that `D exp(xi) D^-1 = exp(Ad_D xi)`. It
    /// carries a twist written in one frame into another (see
    /// [`transform_twist`](Self::transform_twist)).
    ///
    /// ```
    /// use rotkit::Displacement2;
    /// let ad = Displacement2::from_pose(1.0, 2.0, 0.0)?.adjoint().to_rows();
    /// assert_eq!(ad, [[1.0, 0.0, 2.0], [0.0, 1.0, -1.0], [0.0, 0.0, 1.0]]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn adjoint(self) -> Matrix3<T> {
        let [[a, b], [c, d]] = self.rotation.to_rows();
        let t = self.translation;
        Matrix3::from_rows([[a, b, t.y], [c, d, -t.x], [T::ZERO, T::ZERO, T::ONE]])
    }

    /// The adjoint applied to a twist, `Ad_D xi = (R v + omega (ty, -tx), omega)`: a body twist
    /// of a frame at `D` expressed in the fixed frame (`xi_s = Ad_D xi_b`).
    ///
    /// ```
    /// use rotkit::{Displacement2, Twist2};
    /// let d: Displacement2 = Displacement2::from_pose(1.0, 2.0, 0.3)?;
    /// let xi = Twist2::new(0.5, -0.25, 0.75);
    /// let lhs = d * Displacement2::exp(xi) * d.inverse();
    /// let rhs = Displacement2::exp(d.transform_twist(xi));
    /// assert!(lhs.to_pose().iter().zip(rhs.to_pose()).all(|(a, b)| (a - b).abs() < 1e-15));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn transform_twist(self, xi: Twist2<T>) -> Twist2<T> {
        let v = self.rotation.rotate(xi.linear());
        let t = self.translation;
        Twist2::new(v.x + xi.omega * t.y, v.y - xi.omega * t.x, xi.omega)
    }

    /// True unless a number is infinite or NaN.
    ///
    /// ```
    /// assert!(rotkit::Displacement2::<f64>::identity().is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.rotation.is_finite() && self.translation.is_finite()
    }

    /// Converts to another scalar type (the rotation renormalised).
    ///
    /// ```
    /// let d: rotkit::Displacement2<f32> = rotkit::Displacement2::from_pose(1.0, 2.0, 0.5)?.cast();
    /// assert_eq!(d.translation().x, 1.0f32);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn cast<U: Real>(self) -> Displacement2<U> {
        Displacement2::new(self.rotation.cast(), self.translation.cast())
    }
}

/// `(alpha, omega / 2, omega)` of `V^-1 = [[alpha, omega/2], [-omega/2, alpha]]` for the rotation's
/// angle `omega` in `(-pi, pi]`, `alpha = (omega/2) cot(omega/2)`: `(omega / sin) (1 + cos) / 2`
/// for `cos >= 0`, `(omega / 2) sin / (1 - cos)` otherwise (no cancellation, no series).
#[inline]
pub(crate) fn log_coefficients<T: Real>(r: Rotation2<T>) -> (T, T, T) {
    let (c, s) = (r.cos(), r.sin());
    let w = r.angle();
    let half = w * T::HALF;
    let alpha = if c >= T::ZERO {
        if s == T::ZERO {
            T::ONE
        } else {
            (w / s) * ((T::ONE + c) * T::HALF)
        }
    } else {
        half * (s / (T::ONE - c))
    };
    (alpha, half, w)
}

fn block<T: Real>(rows: [[T; 3]; 3]) -> [[T; 2]; 2] {
    [[rows[0][0], rows[0][1]], [rows[1][0], rows[1][1]]]
}

// Finite entries and a last row of (0, 0, 1) to `tolerance`.
fn check_homogeneous<T: Real>(rows: [[T; 3]; 3], tolerance: T) -> Result<()> {
    if !rows.iter().flatten().all(|x| x.is_finite()) {
        return Err(Error::NotFinite { what: "matrix" });
    }
    let last = rows[2];
    let dev = last[0]
        .abs()
        .max(last[1].abs())
        .max((last[2] - T::ONE).abs());
    if !crate::spatial::matrix::within_tolerance(dev, tolerance)? {
        return Err(Error::NotHomogeneous {
            deviation: dev.to_f64(),
        });
    }
    Ok(())
}

impl<T: Real> Mul for Displacement2<T> {
    type Output = Self;
    /// `b * a` applies `a` first.
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        self.mul_displacement(rhs)
    }
}

impl<T: Real> MulAssign for Displacement2<T> {
    #[inline]
    fn mul_assign(&mut self, rhs: Self) {
        *self = self.mul_displacement(rhs);
    }
}

impl<T: Real> Mul<Vector2<T>> for Displacement2<T> {
    type Output = Vector2<T>;
    /// Displaces a *point* (`R p + t`); for a free vector use
    /// [`Displacement2::transform_vector`].
    #[inline]
    fn mul(self, p: Vector2<T>) -> Vector2<T> {
        self.transform_point(p)
    }
}

impl<T: Real> From<Rotation2<T>> for Displacement2<T> {
    #[inline]
    fn from(r: Rotation2<T>) -> Self {
        Self::from_rotation(r)
    }
}

impl<T: Real> From<Displacement2<T>> for Matrix3<T> {
    #[inline]
    fn from(d: Displacement2<T>) -> Self {
        d.to_matrix3()
    }
}

impl<T: Real> TryFrom<Matrix3<T>> for Displacement2<T> {
    type Error = Error;
    /// Validated as [`Displacement2::from_homogeneous`].
    fn try_from(m: Matrix3<T>) -> Result<Self> {
        Self::from_homogeneous(m.to_rows())
    }
}
