//! Differential rotations and angular velocity (the lecture's "Rodrigues's formula for
//! differential rotations").

use crate::{Matrix3, Real, UnitQuaternion, Vector3};

/// An angular velocity `w = n * (angular speed)`, radians per unit time.
///
/// For a differential rotation `rot(n, dt)` Rodrigues's formula reduces to `x' = (I + dt N) x`,
/// so `dx = w x x dt`: differential rotations are vectors, they scale and add.
///
/// ```
/// use rotkit::{AngularVelocity, Vector3};
/// let w = AngularVelocity::new(Vector3::new(0.0, 0.0, 2.0));
/// assert_eq!(w.point_velocity(Vector3::X), Vector3::new(0.0, 2.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(transparent)]
pub struct AngularVelocity<T = f64>(pub Vector3<T>);

impl<T: Real> AngularVelocity<T> {
    /// From the vector `n * speed`.
    ///
    /// ```
    /// let w = rotkit::AngularVelocity::new(rotkit::Vector3::new(1.0, 0.0, 0.0));
    /// assert_eq!(w.vector().x, 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(w: Vector3<T>) -> Self {
        Self(w)
    }

    /// The vector `n * speed`.
    ///
    /// ```
    /// assert_eq!(rotkit::AngularVelocity::<f64>::default().vector(), rotkit::Vector3::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub const fn vector(self) -> Vector3<T> {
        self.0
    }

    /// The velocity of a point rotating about the origin: `w x x`.
    ///
    /// ```
    /// use rotkit::{AngularVelocity, Vector3};
    /// let w = AngularVelocity::new(Vector3::new(1.0, 0.0, 0.0));
    /// assert_eq!(w.point_velocity(Vector3::Y), Vector3::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn point_velocity(self, x: Vector3<T>) -> Vector3<T> {
        self.0.cross(x)
    }

    /// The first-order displacement of a point over `dt`: `dx = w x x dt`.
    ///
    /// ```
    /// use rotkit::{AngularVelocity, Vector3};
    /// let w = AngularVelocity::new(Vector3::new(0.0, 0.0, 1.0));
    /// assert_eq!(w.displacement(Vector3::X, 0.5), Vector3::new(0.0, 0.5, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn displacement(self, x: Vector3<T>, dt: T) -> Vector3<T> {
        self.0.cross(x) * dt
    }

    /// The first-order rotation matrix over `dt`, `I + dt N`: a rotation only to first order
    /// (its columns have length `sqrt(1 + O(dt^2))`), which is why it is a [`Matrix3`].
    ///
    /// ```
    /// use rotkit::{AngularVelocity, Matrix3, Vector3};
    /// let m = AngularVelocity::new(Vector3::new(0.0, 0.0, 1.0)).first_order_matrix(1e-3);
    /// assert_eq!(m.get(1, 0), 1e-3);
    /// ```
    #[must_use]
    pub fn first_order_matrix(self, dt: T) -> Matrix3<T> {
        Matrix3::IDENTITY + (self.0 * dt).hat()
    }

    /// The exact rotation after turning at this constant rate for `dt`: `exp(w dt)`.
    ///
    /// ```
    /// use rotkit::{AngularVelocity, Vector3};
    /// let w = AngularVelocity::new(Vector3::new(0.0, 0.0, std::f64::consts::PI));
    /// let q = w.rotation_after(0.5);
    /// assert!((q.angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// // Finite in, finite out, also where w dt overflows (a valid rotation, not a meaningful one).
    /// let far = AngularVelocity::new(Vector3::new(1e300, 0.0, 0.0_f64)).rotation_after(1e10);
    /// assert!(far.to_wxyz().iter().all(|c| c.is_finite()));
    /// ```
    ///
    /// For finite `w` and `dt` the result is a unit quaternion: where `w dt` passes the largest
    /// float, the half angle is formed at `dt / 2^j` and doubled back `j` times, as
    /// [`UnitQuaternion::slerp`] does, which gives the rotation about `w` by the rounded angle as
    /// if the exponent range were wider.
    #[must_use]
    pub fn rotation_after(self, dt: T) -> UnitQuaternion<T> {
        let v = self.0 * dt;
        if v.is_finite() || !(self.0.is_finite() && dt.is_finite()) {
            return UnitQuaternion::exp(v);
        }
        rotation_beyond_max(self.0, dt)
    }
}

// exp(w dt) for finite w and dt whose product overflows: |w| |dt| is then beyond the largest
// float, so one rounding of w or dt is more turns than can be counted. The half angle
// b = |w| |dt| / 2 is formed at |dt| 2^-j (the smallest j that keeps it finite) and brought back
// by j double-angle steps, sin 2b = 2 sin b cos b, cos 2b = (cos b - sin b)(cos b + sin b): a
// unit quaternion about the axis of w (the rotation by the rounded angle, as if the exponent
// range were wider), never NaN.
#[cold]
fn rotation_beyond_max<T: Real>(w: Vector3<T>, dt: T) -> UnitQuaternion<T> {
    // w is not zero here; scaled to a largest component of 1 its length is in [1, sqrt 3].
    let m = w.max_abs();
    let u = w / m;
    let r = u.norm();
    let n = if dt < T::ZERO { -(u / r) } else { u / r };
    // r m / 2 <= (sqrt 3 / 2) T::MAX is finite; each halving of s is exact (s > 1 here).
    let k = r * T::HALF * m;
    let (mut s, mut j) = (dt.abs(), 0u32);
    let mut b = k * s;
    while !b.is_finite() {
        s *= T::HALF;
        j += 1;
        b = k * s;
    }
    let (mut sn, mut c) = b.sin_cos();
    for _ in 0..j {
        (sn, c) = (T::TWO * sn * c, (c - sn) * (c + sn));
    }
    UnitQuaternion::new_normalize(c, sn * n.x, sn * n.y, sn * n.z)
        .unwrap_or(UnitQuaternion::IDENTITY)
}

impl<T: Real> From<Vector3<T>> for AngularVelocity<T> {
    fn from(v: Vector3<T>) -> Self {
        Self(v)
    }
}

impl<T: Real> From<AngularVelocity<T>> for Vector3<T> {
    /// The vector `n * speed` (as [`AngularVelocity::vector`]): the form the motion functions
    /// take and return.
    fn from(w: AngularVelocity<T>) -> Self {
        w.0
    }
}
