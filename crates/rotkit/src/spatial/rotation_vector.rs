//! [`RotationVector`]: `v = theta n`, the exponential coordinates of a rotation.

use crate::vector::dot2;
use crate::{AxisAngle, Error, Real, Result, UnitQuaternion, UnitVector3, Vector3};

/// A rotation as the vector `v = theta n` (exponential coordinates, scipy's "rotvec").
///
/// Any finite vector is a rotation (lengths above pi wrap); conversions *to* a rotation vector
/// give `|v| <= pi`. At `v = 0` it is the identity, with no special case.
///
/// ```
/// use rotkit::{RotationVector, Vector3};
/// let v: RotationVector = RotationVector::new(Vector3::new(0.0, 0.0, 0.5))?;
/// let q = v.to_quaternion();
/// assert!((q.angle() - 0.5).abs() < 1e-16);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(transparent)]
pub struct RotationVector<T = f64>(Vector3<T>);

impl<T: Real> RotationVector<T> {
    #[doc(alias("from_rotvec", "from_scaled_axis"))]
    /// From a vector; an error if it or its length is not finite.
    ///
    /// ```
    /// use rotkit::{RotationVector, Vector3};
    /// assert!(RotationVector::new(Vector3::new(f64::INFINITY, 0.0, 0.0)).is_err());
    /// ```
    pub fn new(v: Vector3<T>) -> Result<Self> {
        if !v.is_finite() {
            return Err(Error::NotFinite {
                what: "rotation vector",
            });
        }
        // Finite components can still have an infinite length, whose angle is undefined.
        if !v.norm().is_finite() {
            return Err(Error::NotFinite {
                what: "rotation vector length",
            });
        }
        Ok(Self(v))
    }

    /// From a vector the caller knows to be finite.
    ///
    /// ```
    /// let v = rotkit::RotationVector::new_unchecked(rotkit::Vector3::new(0.1, 0.0, 0.0));
    /// assert_eq!(v.vector().x, 0.1);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new_unchecked(v: Vector3<T>) -> Self {
        Self(v)
    }

    /// The identity, `v = 0`.
    ///
    /// ```
    /// assert_eq!(rotkit::RotationVector::<f64>::identity().angle(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn identity() -> Self {
        Self(Vector3::ZERO)
    }

    /// The vector `theta n`.
    ///
    /// ```
    /// assert_eq!(rotkit::RotationVector::<f64>::identity().vector(), rotkit::Vector3::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub const fn vector(self) -> Vector3<T> {
        self.0
    }

    #[doc(alias("norm", "magnitude_unwrapped"))]
    /// The length `|v|`: the angle turned about `v / |v|`, any whole turns kept (it may exceed
    /// pi). The rotation angle in `[0, pi]` is [`angle`](Self::angle).
    ///
    /// ```
    /// let v = rotkit::RotationVector::new(rotkit::Vector3::new(0.0, 3.0, 4.0))?;
    /// assert_eq!(v.length(), 5.0);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn length(self) -> T {
        // Rounded to nearest (a plain sqrt of the rounded sum of squares is up to 0.75 eps off).
        self.0.norm_dd().0
    }

    #[doc(alias = "magnitude")]
    /// The rotation angle, in `[0, pi]`, as [`Rotation::angle`](crate::Rotation::angle) of every
    /// representation: `|v|` up to pi, and beyond it the angle of the wrapped rotation (a
    /// vector of length 5 is a rotation by `2 pi - 5`). The length itself is
    /// [`length`](Self::length).
    ///
    /// ```
    /// let v = rotkit::RotationVector::new(rotkit::Vector3::new(0.0, 0.3, 0.4))?;
    /// assert_eq!(v.angle(), 0.5);
    /// let v = rotkit::RotationVector::new(rotkit::Vector3::new(0.0, 3.0, 4.0))?;
    /// assert!((v.angle() - (2.0 * std::f64::consts::PI - 5.0)).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn angle(self) -> T {
        let t = self.length();
        if t <= T::PI {
            return t;
        }
        self.to_quaternion().angle()
    }

    /// The quaternion `(cos(t/2), (sin(t/2) / t) v)` with `t = |v|` (the limit `1/2` at `t = 0`);
    /// the exponential map. `t` is carried to twice the working precision (Dekker's exact
    /// products), so the result is accurate to about 1 eps for any `|v|`, including `|v| > pi`.
    ///
    /// ```
    /// let v = rotkit::RotationVector::new(rotkit::Vector3::new(1e-20, 0.0, 0.0))?;
    /// assert_eq!(v.to_quaternion().x(), 5e-21);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn to_quaternion(self) -> UnitQuaternion<T> {
        // Up to |v| = 3.2 (every canonical rotation vector) the plain length is accurate
        // enough (its rounding moves the rotation by at most an eps there, docs/ACCURACY.md's
        // "pi - 1e-k" and "float pi" columns) and twice as fast; beyond, where the rounding of
        // a long length grows with it, the double-length one.
        let s2 = self.0.norm_squared();
        // Both paths end in (cos(t/2), sin(t/2) / t), so that they meet in two registers.
        let (c, k) = if s2 < T::from_f64(10.24) && s2 >= T::MIN_POSITIVE {
            let (_, _, c, k) = self.half_angle_plain(s2);
            (c, k)
        } else {
            Self::half_angle_long(self.0.x, self.0.y, self.0.z, s2)
        };
        self.scaled(c, k)
    }

    // `to_quaternion`'s `(cos(t/2), sin(t/2) / t)` from 3.2 rad on (and at zero, subnormal and
    // overflowing lengths): out of line, so that the common path stays small enough to inline
    // into callers' loops. The components by value (in registers): a vector passed by
    // reference is stored for the call, and the hot path's reload of it then missed the store
    // forwarding (integrate_step ran at twice its time).
    #[inline(never)]
    fn half_angle_long(x: T, y: T, z: T, s2: T) -> (T, T) {
        let v = Self(Vector3::new(x, y, z));
        v.half_angle_long_of(s2)
    }

    #[inline(always)]
    fn half_angle_long_of(self, s2: T) -> (T, T) {
        if s2.is_finite() && s2 >= T::MIN_POSITIVE {
            let (plain, sh, ch, _) = self.half_angle_plain(s2);
            let (t, t_lo, s, c) = Self::refine_half_angle(self.0.norm_dd(), plain, sh, ch);
            return (c, Self::k_dd(t, t_lo, s));
        }
        let (t, t_lo, s, c) = self.half_angle_dd();
        if t == T::ZERO {
            return (T::ONE, T::ZERO);
        }
        (c, Self::k_dd(t, t_lo, s))
    }

    // The exponential's half angle, for `s2 = |v|^2` in `[MIN_POSITIVE, 16)`, shared with
    // `Displacement3::exp` (one copy, so that its rotation is `to_quaternion` bit for bit):
    // `(t, cos(t/2), sin(t/2) / t, exp(v))` with `t` the plain length below 2 rad
    // and the double-length one from 2 rad on (where its rounding shows in `sin t`), the
    // quaternion from the plain length below 3.2 rad, as `to_quaternion`.
    #[inline]
    pub(crate) fn exp_half_angle(self, s2: T) -> (T, T, T, UnitQuaternion<T>) {
        let (plain, sh, ch, k) = self.half_angle_plain(s2);
        let q = self.scaled(ch, k);
        if s2 < T::from_f64(4.0) {
            return (plain, ch, k, q);
        }
        let (t, t_lo, sh, ch) = Self::refine_half_angle(self.0.norm_dd(), plain, sh, ch);
        let k = sh / t;
        if s2 < T::from_f64(10.24) {
            return (t, ch, k, q);
        }
        (t, ch, k, self.scaled(ch, Self::k_dd(t, t_lo, sh)))
    }

    // (plain |v|, sin, cos of half of it, their sin / |v|), for `s2 = |v|^2` at least
    // `MIN_POSITIVE` and finite; the quaternion is `scaled(cos, sin / |v|)`. 1 / t before the
    // sin_cos call, so that the division runs beside it rather than after it (one more
    // rounding of the vector part, half an ulp).
    #[inline(always)]
    fn half_angle_plain(self, s2: T) -> (T, T, T, T) {
        let t = s2.sqrt();
        let r = T::ONE / t;
        let (s, c) = (t * T::HALF).sin_cos();
        (t, s, c, s * r)
    }

    // The quaternion `(c, k v)`.
    #[inline(always)]
    fn scaled(self, c: T, k: T) -> UnitQuaternion<T> {
        let v = self.0 * k;
        UnitQuaternion::from_wxyz_unchecked([c, v.x, v.y, v.z])
    }

    // sin(t/2) / t with `t = hi + lo`, from `s = sin(t/2)`.
    #[inline]
    fn k_dd(t: T, t_lo: T, s: T) -> T {
        let k = s / t;
        k - k * (t_lo / t)
    }

    // (|v| as hi + lo, sin(|v|/2), cos(|v|/2)). Even a correctly rounded |v| is 1 eps off near
    // pi and the rotation would inherit that: sin and cos of (hi + lo) / 2, to first order in lo,
    // recover it (and stay accurate for |v| beyond pi, where the rotation wraps).
    fn half_angle_dd(self) -> (T, T, T, T) {
        let (t, t_lo) = self.0.norm_dd();
        let (s, c) = (t * T::HALF).sin_cos();
        Self::refine_half_angle((t, t_lo), t, s, c)
    }

    // `(hi, lo, sin, cos)` of half the double-length `|v| = hi + lo` (`norm_dd`), from `(s, c)`, the sine
    // and cosine of `base / 2` for a `base` within a few ulps of `hi`: rotated by the small
    // angle `h = (hi + lo - base) / 2` to second order (`hi - base` is exact), so that a
    // plain length's sin_cos serves and no second one is needed. For astronomically long
    // vectors `h` is no small angle (nor is the input's angle known to it): sin_cos of
    // `hi / 2`, no correction.
    #[inline]
    fn refine_half_angle((t, t_lo): (T, T), base: T, s: T, c: T) -> (T, T, T, T) {
        let h = ((t - base) + t_lo) * T::HALF;
        let h2 = h * h;
        if h2 < T::EPSILON {
            let g = T::ONE - h2 * T::HALF;
            return (t, t_lo, s * g + c * h, c * g - s * h);
        }
        let (s, c) = if t == base {
            (s, c)
        } else {
            (t * T::HALF).sin_cos()
        };
        (t, t_lo, s, c)
    }

    // (axis v / |v| or zero, sin(|v|/2), cos(|v|/2)): what the Rodrigues kernels take.
    pub(crate) fn half_angle(self) -> (Vector3<T>, T, T) {
        let (t, _, s, c) = self.half_angle_dd();
        if t == T::ZERO {
            return (Vector3::ZERO, T::ZERO, T::ONE);
        }
        (self.0 / t, s, c)
    }

    /// The rotation vector of a quaternion (the logarithm), `|v| <= pi`: with the canonical sign
    /// (`w >= 0`), `t = 2 atan2(|u|, w)` and `v = (t / |u|) u`, or `(2 / w) u` when `|u| = 0`: no
    /// Taylor branch, about 1.3 eps everywhere.
    ///
    /// ```
    /// use rotkit::{RotationVector, UnitQuaternion, UnitVector3};
    /// let q: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 3.0);
    /// assert!((RotationVector::from_quaternion(q).vector().x - 3.0).abs() < 1e-15);
    /// ```
    #[must_use]
    #[inline]
    pub fn from_quaternion(q: UnitQuaternion<T>) -> Self {
        let w = q.w();
        if w == T::ZERO {
            // A half turn: the canonical sign is that of the first non-zero of x, y, z (rare,
            // predictable).
            let u = q.canonical().vector();
            return Self(u * (T::PI / u.norm()));
        }
        // The canonical sign (w > 0) folded into the scale: no branch on the sign of w, which
        // random data would mispredict half the time; `+ 0` turns -0 into +0.
        let sg = if w < T::ZERO { -T::ONE } else { T::ONE };
        let (u, aw) = (q.vector(), w.abs());
        let n = u.norm();
        let k = if n == T::ZERO {
            T::TWO / aw
        } else {
            T::TWO * super::atan::atan2(n, aw) / n
        };
        let v = u * (k * sg);
        Self(Vector3::new(v.x + T::ZERO, v.y + T::ZERO, v.z + T::ZERO))
    }

    /// `self * rhs` (apply `rhs` first): the product of the two exponentials with each
    /// component in twice the working precision (Ogita, Rump and Oishi's Dot2), and its
    /// logarithm, with `|v| <= pi`.
    ///
    /// ```
    /// use rotkit::{RotationVector, Vector3};
    /// let a: RotationVector = RotationVector::new(Vector3::new(0.0, 0.0, 1.0))?;
    /// assert!((a.compose(a).vector().z - 2.0).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn compose(self, rhs: Self) -> Self {
        let (a, b) = (
            self.to_quaternion().to_wxyz(),
            rhs.to_quaternion().to_wxyz(),
        );
        let w = dot2([a[0], -a[1], -a[2], -a[3]], [b[0], b[1], b[2], b[3]]);
        let x = dot2([a[0], a[1], a[2], -a[3]], [b[1], b[0], b[3], b[2]]);
        let y = dot2([a[0], a[2], a[3], -a[1]], [b[2], b[0], b[1], b[3]]);
        let z = dot2([a[0], a[3], a[1], -a[2]], [b[3], b[0], b[2], b[1]]);
        let (w, u) = (w.0 + w.1, Vector3::new(x.0 + x.1, y.0 + y.1, z.0 + z.1));
        // The logarithm of the (unit to rounding) product, canonical sign: as `from_quaternion`.
        let (w, u) = if w < T::ZERO { (-w, -u) } else { (w, u) };
        let n = u.norm();
        if n == T::ZERO {
            return Self::identity();
        }
        Self(u * (T::TWO * n.atan2(w) / n))
    }

    /// The axis-angle form with the angle in `[0, pi]`, as
    /// [`Rotation::to_axis_angle`](crate::Rotation::to_axis_angle) of every representation:
    /// `(v / |v|, |v|)` up to `|v| = pi`, the wrapped rotation beyond; no axis at `v = 0`. The
    /// unwrapped form is [`to_axis_angle_unwrapped`](Self::to_axis_angle_unwrapped).
    ///
    /// ```
    /// let v = rotkit::RotationVector::new(rotkit::Vector3::new(0.0, 0.0, -2.0))?;
    /// let aa = v.to_axis_angle();
    /// assert_eq!((aa.axis().unwrap().z(), aa.angle()), (-1.0, 2.0));
    /// // Beyond pi: a rotation by 5 about -z is one by 2 pi - 5 about +z.
    /// let v = rotkit::RotationVector::new(rotkit::Vector3::new(0.0, 0.0, -5.0))?;
    /// let aa = v.to_axis_angle();
    /// assert_eq!(aa.axis().unwrap().z(), 1.0);
    /// assert!((aa.angle() - (2.0 * std::f64::consts::PI - 5.0)).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn to_axis_angle(self) -> AxisAngle<T> {
        if self.length() <= T::PI {
            return self.to_axis_angle_unwrapped();
        }
        AxisAngle::from_quaternion(self.to_quaternion())
    }

    /// The axis-angle form `(v / |v|, |v|)` as it stands, the length kept even beyond pi (no
    /// axis at `v = 0`); [`to_axis_angle`](Self::to_axis_angle) wraps it into `[0, pi]`.
    ///
    /// ```
    /// let v = rotkit::RotationVector::new(rotkit::Vector3::new(0.0, 0.0, -5.0))?;
    /// let aa = v.to_axis_angle_unwrapped();
    /// assert_eq!((aa.axis().unwrap().z(), aa.angle_unwrapped()), (-1.0, 5.0));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn to_axis_angle_unwrapped(self) -> AxisAngle<T> {
        match UnitVector3::from_vector(self.0) {
            Ok(n) => AxisAngle::new(n, self.length()),
            Err(_) => AxisAngle::identity(),
        }
    }

    #[doc(alias = "inv")]
    /// The inverse, `-v`.
    ///
    /// ```
    /// let v = rotkit::RotationVector::new(rotkit::Vector3::new(0.1, 0.0, 0.0))?;
    /// assert_eq!(v.inverse().vector().x, -0.1);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Self {
        Self(-self.0)
    }
}

impl<T: Real> TryFrom<Vector3<T>> for RotationVector<T> {
    type Error = Error;
    fn try_from(v: Vector3<T>) -> Result<Self> {
        Self::new(v)
    }
}

impl<T: Real> From<RotationVector<T>> for Vector3<T> {
    fn from(v: RotationVector<T>) -> Self {
        v.0
    }
}
