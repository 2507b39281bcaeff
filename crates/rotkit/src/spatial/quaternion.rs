//! [`UnitQuaternion`]: Hamilton unit quaternions (Euler parameters).

use crate::{Error, Real, Result, RotationMatrix, Vector3};
use core::ops::{Mul, MulAssign, Neg};

/// A rotation as a unit quaternion `q = w + x i + y j + z k` (Hamilton: `ij = k`).
///
/// Conventions (docs/CONVENTIONS.md):
/// - Rotations are active: `q` sends a point `p` to `q p q*`.
/// - `b * a` applies `a` first, then `b`; [`UnitQuaternion::then`] reads in the lecture's order.
/// - Arrays always name their order: [`from_wxyz`](Self::from_wxyz) (scalar first, as Eigen's
///   constructor) and [`from_xyzw`](Self::from_xyzw) (scalar last, as scipy and glam).
/// - `q` and `-q` are the same rotation, and `==` says so. The canonical form has `w > 0`, or
///   `w = 0` and the first non-zero of `x, y, z` positive; conversions *to* other
///   representations and printed output use it, while products keep the sign they get (so that
///   a sequence of quaternions stays continuous).
///
/// The lecture's preview: "good for composition, analytical insight, sampling".
///
/// ```
/// use rotkit::{UnitQuaternion, UnitVector3, Vector3};
/// use std::f64::consts::FRAC_PI_2;
/// let q = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), FRAC_PI_2);
/// let p = q * Vector3::new(0.0, 1.0, 0.0);
/// assert!((p - Vector3::new(0.0, 0.0, 1.0)).norm() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct UnitQuaternion<T = f64> {
    w: T,
    x: T,
    y: T,
    z: T,
}

impl<T: Real> Default for UnitQuaternion<T> {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> UnitQuaternion<T> {
    /// The identity rotation, `1 + 0i + 0j + 0k`.
    pub const IDENTITY: Self = Self {
        w: T::ONE,
        x: T::ZERO,
        y: T::ZERO,
        z: T::ZERO,
    };

    /// The identity rotation.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitQuaternion::<f64>::identity().to_wxyz(), [1.0, 0.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn identity() -> Self {
        Self::IDENTITY
    }

    /// From `w, x, y, z` (scalar first), normalised; any non-zero finite norm is accepted.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let q = UnitQuaternion::from_wxyz([2.0, 0.0, 0.0, 0.0]).unwrap();
    /// assert_eq!(q, UnitQuaternion::identity());
    /// assert!(UnitQuaternion::from_wxyz([0.0; 4]).is_err());
    /// ```
    pub fn from_wxyz(q: [T; 4]) -> Result<Self> {
        Self::new_normalize(q[0], q[1], q[2], q[3])
    }

    /// From `x, y, z, w` (scalar last, as scipy's `from_quat` and glam), normalised.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let q = UnitQuaternion::from_xyzw([0.0, 0.0, 0.0, 1.0]).unwrap();
    /// assert_eq!(q.to_wxyz(), [1.0, 0.0, 0.0, 0.0]);
    /// ```
    pub fn from_xyzw(q: [T; 4]) -> Result<Self> {
        Self::new_normalize(q[3], q[0], q[1], q[2])
    }

    /// From components, normalised; an error for a zero or non-finite quaternion.
    ///
    /// ```
    /// let q = rotkit::UnitQuaternion::new_normalize(0.0, 3.0, 0.0, 4.0).unwrap();
    /// assert_eq!(q.to_wxyz(), [0.0, 0.6, 0.0, 0.8]);
    /// ```
    #[inline]
    pub fn new_normalize(w: T, x: T, y: T, z: T) -> Result<Self> {
        if !(w.is_finite() && x.is_finite() && y.is_finite() && z.is_finite()) {
            return Err(Error::NotFinite { what: "quaternion" });
        }
        let s = w * w + x * x + y * y + z * z;
        if s.is_finite() && s >= T::MIN_POSITIVE {
            if s == T::ONE {
                return Ok(Self { w, x, y, z });
            }
            let n = s.sqrt();
            return Ok(Self {
                w: w / n,
                x: x / n,
                y: y / n,
                z: z / n,
            });
        }
        let m = w.abs().max(x.abs()).max(y.abs()).max(z.abs());
        if m == T::ZERO {
            return Err(Error::ZeroNorm { what: "quaternion" });
        }
        let p = m.pow2_recip();
        let (w, x, y, z) = (w * p, x * p, y * p, z * p);
        let n = (w * w + x * x + y * y + z * z).sqrt();
        Ok(Self {
            w: w / n,
            x: x / n,
            y: y / n,
            z: z / n,
        })
    }

    /// From components the caller knows to be a unit quaternion; no check (for hot paths).
    ///
    /// ```
    /// let q = rotkit::UnitQuaternion::from_wxyz_unchecked([0.0, 1.0, 0.0, 0.0]);
    /// assert_eq!(q.x(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_wxyz_unchecked(q: [T; 4]) -> Self {
        Self {
            w: q[0],
            x: q[1],
            y: q[2],
            z: q[3],
        }
    }

    /// From `x, y, z, w` the caller knows to be a unit quaternion; no check.
    ///
    /// ```
    /// let q = rotkit::UnitQuaternion::from_xyzw_unchecked([0.0, 1.0, 0.0, 0.0]);
    /// assert_eq!(q.y(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_xyzw_unchecked(q: [T; 4]) -> Self {
        Self {
            w: q[3],
            x: q[0],
            y: q[1],
            z: q[2],
        }
    }

    /// `[w, x, y, z]`, with the sign as stored.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitQuaternion::<f64>::identity().to_wxyz(), [1.0, 0.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_wxyz(self) -> [T; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// `[x, y, z, w]`, with the sign as stored.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitQuaternion::<f64>::identity().to_xyzw(), [0.0, 0.0, 0.0, 1.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_xyzw(self) -> [T; 4] {
        [self.x, self.y, self.z, self.w]
    }

    /// The scalar part `w`.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitQuaternion::<f64>::identity().w(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn w(self) -> T {
        self.w
    }
    /// The `i` component.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitQuaternion::<f64>::identity().x(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn x(self) -> T {
        self.x
    }
    /// The `j` component.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitQuaternion::<f64>::identity().y(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn y(self) -> T {
        self.y
    }
    /// The `k` component.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitQuaternion::<f64>::identity().z(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn z(self) -> T {
        self.z
    }
    /// The vector part `(x, y, z)`.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitQuaternion::<f64>::identity().vector(), rotkit::Vector3::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub const fn vector(self) -> Vector3<T> {
        Vector3::new(self.x, self.y, self.z)
    }

    /// The rotation by `angle` (radians, right-handed) about `axis`:
    /// `(cos(angle/2), sin(angle/2) n)`. The angle is not checked (a hot-path constructor);
    /// [`AxisAngle::try_new`](crate::AxisAngle::try_new) rejects a non-finite one.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::PI);
    /// assert_eq!(q.z(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_axis_angle(axis: crate::UnitVector3<T>, angle: T) -> Self {
        let (s, c) = (angle * T::HALF).sin_cos();
        let n = axis.into_inner();
        Self {
            w: c,
            x: n.x * s,
            y: n.y * s,
            z: n.z * s,
        }
    }

    /// The quaternion negated component-wise: the same rotation, the other sign.
    ///
    /// ```
    /// let q = rotkit::UnitQuaternion::<f64>::identity();
    /// assert_eq!(q.negated().w(), -1.0);
    /// assert_eq!(q.negated(), q); // the same rotation
    /// ```
    #[inline]
    #[must_use]
    pub fn negated(self) -> Self {
        Self {
            w: -self.w,
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }

    /// True when this is already in canonical form (`w > 0`, or `w = 0` and the first
    /// non-zero of `x, y, z` positive).
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// assert!(UnitQuaternion::<f64>::identity().is_canonical());
    /// assert!(!UnitQuaternion::<f64>::identity().negated().is_canonical());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_canonical(self) -> bool {
        if self.w != T::ZERO {
            return self.w > T::ZERO;
        }
        if self.x != T::ZERO {
            return self.x > T::ZERO;
        }
        if self.y != T::ZERO {
            return self.y > T::ZERO;
        }
        self.z > T::ZERO
    }

    /// The canonical representative of this rotation (`w > 0`, or `w = 0` and the first
    /// non-zero of `x, y, z` positive). Negative zeros become positive zeros.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let q = UnitQuaternion::from_wxyz([-0.6, 0.0, 0.8, 0.0]).unwrap();
    /// assert_eq!(q.canonical().to_wxyz(), [0.6, 0.0, -0.8, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn canonical(self) -> Self {
        let q = if self.is_canonical() {
            self
        } else {
            self.negated()
        };
        // `+ 0` turns -0 into +0 so printed output never shows "-0".
        Self {
            w: q.w + T::ZERO,
            x: q.x + T::ZERO,
            y: q.y + T::ZERO,
            z: q.z + T::ZERO,
        }
    }

    #[doc(alias = "inv")]
    /// The inverse rotation, the conjugate `w - x i - y j - z k`.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let q = UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.3);
    /// assert!((q.inverse() * q).angle() < 1e-16);
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Self {
        Self {
            w: self.w,
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }

    /// The Hamilton product `self * rhs`: apply `rhs` first, then `self`.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let i = UnitQuaternion::from_wxyz([0.0, 1.0, 0.0, 0.0]).unwrap();
    /// let j = UnitQuaternion::from_wxyz([0.0, 0.0, 1.0, 0.0]).unwrap();
    /// assert_eq!(i.mul_quat(j).to_wxyz(), [0.0, 0.0, 0.0, 1.0]); // ij = k
    /// ```
    #[inline]
    #[must_use]
    pub fn mul_quat(self, r: Self) -> Self {
        let q = self;
        // Grouped as `(w v' + w' v) + v x v'` and `w w' - v . v'`: for `r = q.inverse()` (or
        // the other way round) each pair cancels exactly (`fl(a b) = fl(b a)`), so
        // `q.inverse() * q` has an exactly zero vector part and `w = |q|^2` rounded once. The
        // tree is also shallower (two additions deep, not three).
        Self {
            w: q.w * r.w - ((q.x * r.x + q.y * r.y) + q.z * r.z),
            x: (q.w * r.x + r.w * q.x) + (q.y * r.z - q.z * r.y),
            y: (q.w * r.y + r.w * q.y) + (q.z * r.x - q.x * r.z),
            z: (q.w * r.z + r.w * q.z) + (q.x * r.y - q.y * r.x),
        }
    }

    /// `self` first, then `next`, with `next` expressed in the **fixed (space) frame**: the
    /// lecture's `{self; next}`, equal to `next * self`.
    ///
    /// For an increment measured in the moving body (a gyro's `dq`, an odometry step) use
    /// [`then_local`](Self::then_local): `q.then(dq)` turns about the space axes.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let a = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 0.5);
    /// let b = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1.0);
    /// assert_eq!(a.then(b).to_wxyz(), (b * a).to_wxyz());
    /// ```
    #[inline]
    #[must_use]
    pub fn then(self, next: Self) -> Self {
        next.mul_quat(self)
    }

    #[doc(alias("then_body", "compose_local", "rplus"))]
    /// `self` first, then `next`, with `next` expressed in **`self`'s body frame**: equal to
    /// `self * next`. This is how gyro increments and odometry steps compose: each is
    /// measured in the frame the body has reached.
    ///
    /// A gyro reports body-frame increments; the attitude after each is `q.then_local(dq)`:
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3, Vector3};
    /// use std::f64::consts::FRAC_PI_2;
    /// // Pitch up a quarter turn about the body's y axis, then roll a quarter turn about the
    /// // body's (new) x axis.
    /// let q = UnitQuaternion::<f64>::IDENTITY;
    /// let q = q.then_local(UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), FRAC_PI_2));
    /// let q = q.then_local(UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), FRAC_PI_2));
    /// // The body's x axis (the nose) points down after the pitch, and the roll keeps it there.
    /// assert!((q * Vector3::X - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
    /// // The fixed-frame order would roll about the space x axis instead.
    /// let p = UnitQuaternion::<f64>::IDENTITY
    ///     .then(UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), FRAC_PI_2))
    ///     .then(UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), FRAC_PI_2));
    /// assert!((p * Vector3::X - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn then_local(self, next: Self) -> Self {
        self.mul_quat(next)
    }

    /// `self * rhs`: apply `rhs` first, then `self` (the same as the `*` operator; here so that
    /// the name resolves to one method whichever of the `Rotation` and `LieGroup` traits are
    /// in scope).
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let a = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 0.5);
    /// let b = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1.0);
    /// assert_eq!(a.compose(b).to_wxyz(), (a * b).to_wxyz());
    /// ```
    #[inline]
    #[must_use]
    pub fn compose(self, rhs: Self) -> Self {
        self.mul_quat(rhs)
    }

    #[doc(alias("transform_point", "transform_vector"))]
    /// Rotates a point (or free vector) by the rotation this quaternion stands for,
    /// `q p q* / |q|^2`, in Rodrigues's arrangement: with `q = (w, u)` and `n = |q|^2`,
    /// `a p + b u + c (u x p)`, `a = (w^2 - u.u) / n = 1 - k u.u`, `b = k (u . p)`, `c = k w`,
    /// `k = 2 / n`.
    ///
    /// A stored unit quaternion is off unit length by a few eps (its components are rounded),
    /// and the form `p + 2 w (u x p) + 2 u x (u x p)` that takes `n = 1` carries that error
    /// `(n - 1) |R p - p|` (up to twice `n - 1`) into every point. Here `k = 2 (2 - n)`, which is
    /// `2 / n` to `(n - 1)^2` (below rounding), so the result is the rotation by `q / |q|`.
    /// It also rounds less than that cross-product form: 3.5 eps worst against 8.5, on 60000
    /// points by rotations of each kind a program holds (from `from_axis_angle`,
    /// `new_normalize`, products, angles near pi; `rotate_deep` in tests/accuracy.rs).
    ///
    /// Range: the terms `b u` and `a p` reach twice `|p|` before they cancel (near a half
    /// turn), and all three together at most `4 |p|`, so every point of length up to `MAX / 4`
    /// (about 4.5e307) gives a finite result; a longer one can come back infinite. Scale such
    /// a point by a power of two first (exact).
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3, Vector3};
    /// let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::FRAC_PI_2);
    /// let p = q.rotate(Vector3::X);
    /// assert!((p - Vector3::Y).norm() < 1e-15);
    /// // A quaternion a little off unit length still rotates without scaling.
    /// let r: UnitQuaternion = UnitQuaternion::from_wxyz_unchecked([0.6 * (1.0 + 4e-16), 0.0, 0.0, 0.8]);
    /// assert!((r.rotate(Vector3::X).norm() - 1.0).abs() <= f64::EPSILON);
    /// ```
    #[inline]
    #[must_use]
    pub fn rotate(self, p: Vector3<T>) -> Vector3<T> {
        let (w, u) = (self.w, self.vector());
        let uu = u.dot(u);
        // 2 - n is exact for n in [1/2, 2] (Sterbenz), and so is the doubling.
        let k = (T::TWO - (w * w + uu)) * T::TWO;
        let (a, b, c) = (T::ONE - k * uu, k * u.dot(p), k * w);
        p * a + u * b + u.cross(p) * c
    }

    /// Rotates every point of a slice in place (a batch kernel).
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3, Vector3};
    /// let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::PI);
    /// let mut pts = [Vector3::X, Vector3::Y];
    /// q.rotate_slice(&mut pts);
    /// assert!((pts[0] + Vector3::X).norm() < 1e-15);
    /// ```
    pub fn rotate_slice(self, points: &mut [Vector3<T>]) {
        // Through the matrix: 9 multiply-adds a point instead of 15, once 27 are paid.
        self.to_rotation_matrix().rotate_slice(points);
    }

    /// The dot product of the two quaternions as 4-vectors (`cos` of half the angle between
    /// the rotations, up to sign).
    ///
    /// ```
    /// let q = rotkit::UnitQuaternion::<f64>::identity();
    /// assert_eq!(q.dot(q.negated()), -1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> T {
        self.w * o.w + self.x * o.x + self.y * o.y + self.z * o.z
    }

    #[doc(alias = "magnitude")]
    /// The rotation angle in `[0, pi]`, as `2 atan2(|v|, |w|)` (accurate at every angle, unlike
    /// `2 acos(w)`).
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let q: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 1e-10);
    /// assert!((q.angle() - 1e-10).abs() < 1e-25);
    /// ```
    #[inline]
    #[must_use]
    pub fn angle(self) -> T {
        T::TWO * super::atan::atan2(self.vector().norm(), self.w.abs())
    }

    #[doc(alias = "approx_equal")]
    /// The angle of the rotation that takes `self` to `other`, in `[0, pi]`.
    ///
    /// Computed as `2 atan2(|v|, |w|)` of the relative rotation `self* other = (w, v)`, with
    /// `v` formed as the vector part of `self* (other - self)` (the vector part of `self* self`
    /// is zero): for nearby rotations `other - self` is exact, so `v` keeps full relative
    /// accuracy however small the angle. A chord `|q1 - q2|` (or an `acos` of the dot product)
    /// would count the inputs' rounding off the unit sphere as angle. Within 2 eps of the angle
    /// of the normalised relative rotation, relatively, at every angle.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let a: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.25);
    /// let b = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.25 + 1e-12);
    /// let exact = (0.25 + 1e-12) - 0.25; // the angles as stored differ by this, to the
    /// // rounding of the two quaternions' components (about 1e-17 rad)
    /// assert!((a.angle_to(b) - exact).abs() < 1e-16);
    /// ```
    #[must_use]
    #[inline]
    pub fn angle_to(self, other: Self) -> T {
        // The shorter way: `other` times the sign of the dot product (exact), a select
        // rather than a branch on random data.
        let dot = self.dot(other);
        let sg = if dot < T::ZERO { -T::ONE } else { T::ONE };
        let (dw, dv) = (other.w * sg - self.w, other.vector() * sg - self.vector());
        let v = dv * self.w - self.vector() * dw - self.vector().cross(dv);
        T::TWO * super::atan::atan2(v.norm(), dot * sg)
    }

    /// The same rotation expressed in another frame: with `self` the rotation `^B R` written in
    /// frame B and `a_b` the rotation `^A_B R`, returns `^A R = ^A_B R ^B R ^B_A R`.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3, Vector3};
    /// // A rotation about B's z axis, with B's z axis along A's y axis.
    /// let rot_b = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.4);
    /// let a_b = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), -std::f64::consts::FRAC_PI_2);
    /// let rot_a = rot_b.in_frame(a_b);
    /// let expected = UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.4);
    /// assert!(rot_a.angle_to(expected) < 1e-15);
    /// ```
    #[must_use]
    pub fn in_frame(self, a_b: Self) -> Self {
        a_b * self * a_b.inverse()
    }

    /// Component-wise conversion to another scalar type, renormalised.
    ///
    /// ```
    /// let q: rotkit::UnitQuaternion<f32> = rotkit::UnitQuaternion::<f64>::identity().cast();
    /// assert_eq!(q.w(), 1.0f32);
    /// ```
    #[must_use]
    pub fn cast<U: Real>(self) -> UnitQuaternion<U> {
        let c = |t: T| U::from_f64(t.to_f64());
        UnitQuaternion::new_normalize(c(self.w), c(self.x), c(self.y), c(self.z))
            .unwrap_or(UnitQuaternion::IDENTITY)
    }

    #[doc(alias = "normalize")]
    /// The same rotation brought back to unit length, for a quaternion that drifted off the unit
    /// sphere through many unchecked operations (products, `from_wxyz_unchecked` data):
    /// afterwards `| |q|^2 - 1 |` is at most 4 eps. A value already within rounding of unit
    /// (`|q|^2` computed within 2 eps of 1) is returned unchanged, bit for bit.
    ///
    /// With `|q|^2 = 1 + d`: for `d^2 <= eps` one Newton step for `1 / sqrt(1 + d)` from 1,
    /// `q (1 - d / 2)` (Newton's iteration `y <- y (3 - s y^2) / 2` for `y = 1 / sqrt(s)`, whose
    /// error `3 d^2 / 8` is below rounding there): four multiplications, no square root, no
    /// division. Further off, the division by `|q|` (as [`new_normalize`](Self::new_normalize)).
    /// A zero or non-finite value is no drifted rotation and is returned as it is.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let dq = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1e-3_f32);
    /// let mut q = UnitQuaternion::identity();
    /// for _ in 0..100_000 {
    ///     q = q * dq; // unchecked products: the norm drifts
    /// }
    /// let n2 = |q: UnitQuaternion<f32>| q.to_wxyz().iter().map(|&c| f64::from(c).powi(2)).sum::<f64>();
    /// let r = q.renormalize();
    /// assert!((n2(r) - 1.0).abs() <= 4.0 * f64::from(f32::EPSILON));
    /// assert_eq!(r.renormalize().to_wxyz(), r.to_wxyz()); // a no-op once unit
    /// ```
    #[must_use]
    #[inline]
    pub fn renormalize(self) -> Self {
        let d = self.dot(self) - T::ONE;
        // The sum of squares is rounded by up to about 2 eps: within that the value is as
        // unit as it can be computed, and a step would only move it by rounding.
        if d.abs() <= T::TWO * T::EPSILON {
            return self;
        }
        if d * d <= T::EPSILON {
            let k = T::ONE - d * T::HALF;
            return Self {
                w: self.w * k,
                x: self.x * k,
                y: self.y * k,
                z: self.z * k,
            };
        }
        Self::new_normalize(self.w, self.x, self.y, self.z).unwrap_or(self)
    }

    /// The rotation matrix, in the homogeneous form divided by `|q|^2`:
    /// `r11 = (w^2 + x^2) - (y^2 + z^2)`, `r12 = 2(xy - wz)`, ..., each times `1 / |q|^2`.
    ///
    /// The homogeneous diagonal is exact where it should be (`(1, 0, 0, 1)/sqrt 2` gives an
    /// exact 0 where `1 - 2(y^2 + z^2)` gives 2.2e-16), and the division removes the input's
    /// rounding off the unit sphere (an exact 1 where the homogeneous form alone gives
    /// 1.0000000000000002). Within 1.6 eps of the exact matrix of the normalised input. For a
    /// unit quaternion `|q|^2 = 1 + d` with `|d|` a few eps, so `1 / |q|^2 = 2 - |q|^2` to
    /// `d^2`: no division.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// // A quarter turn about x: entries that are exactly 0 and 1 come out so.
    /// let h = std::f64::consts::FRAC_1_SQRT_2;
    /// let q: UnitQuaternion = UnitQuaternion::from_wxyz([h, h, 0.0, 0.0])?;
    /// let r = q.to_rotation_matrix().to_rows();
    /// assert_eq!(r, [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn to_rotation_matrix(self) -> RotationMatrix<T> {
        let Self { w, x, y, z } = self;
        let (ww, xx, yy, zz) = (w * w, x * x, y * y, z * z);
        let r = T::TWO - ((ww + xx) + (yy + zz));
        // 2/|q|^2 folded into the doubled components: the off-diagonal products carry it with
        // no extra multiplication (1.5 eps, as with a separate factor).
        let tr = r + r;
        let (x2, y2, z2) = (x * tr, y * tr, z * tr);
        let (xy, xz, yz) = (x * y2, x * z2, y * z2);
        let (wx, wy, wz) = (w * x2, w * y2, w * z2);
        RotationMatrix::from_rows_unchecked([
            [((ww + xx) - (yy + zz)) * r, xy - wz, xz + wy],
            [xy + wz, ((ww + yy) - (xx + zz)) * r, yz - wx],
            [xz - wy, yz + wx, ((ww + zz) - (xx + yy)) * r],
        ])
    }

    /// The quaternion of a rotation matrix: Shepperd's method (S. W. Shepperd, "Quaternion from
    /// rotation matrix", Journal of Guidance and Control 1(3), 1978, pp. 223-224), which
    /// branches on the largest of `tr R, r11, r22, r33` so that the square root is always of a
    /// number at least 1 and the divisions are well conditioned; renormalised, canonical.
    ///
    /// ```
    /// use rotkit::{RotationMatrix, UnitQuaternion};
    /// let r = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]).unwrap();
    /// let q = UnitQuaternion::from_rotation_matrix(r);
    /// let h = std::f64::consts::FRAC_1_SQRT_2;
    /// assert!((q.w() - h).abs() < 1e-15 && (q.x() - h).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation_matrix(r: RotationMatrix<T>) -> Self {
        let m = r.to_rows();
        let (m11, m22, m33) = (m[0][0], m[1][1], m[2][2]);
        let one = T::ONE;
        // Branch on the largest of 4w^2 = 1 + tr, 4x^2 = 1 + r11 - r22 - r33, ...: for that
        // component q_k the vector a = 4 q_k q is a sum or difference of entries in every
        // component (its chosen one is 4 q_k^2 >= 1), and q = a / |a|. Shepperd's square root
        // and the renormalisation are one, and all four components share its rounding, so
        // their ratios (which fix every angle) are free of it: the lecture's example gives
        // exactly equal w and x.
        // Plain comparisons combined with `&` (no NaN-aware `max` chain, no short circuit).
        let tr = m11 + m22 + m33;
        let a: [T; 4] = if (tr >= m11) & (tr >= m22) & (tr >= m33) {
            [
                one + m11 + m22 + m33,
                m[2][1] - m[1][2],
                m[0][2] - m[2][0],
                m[1][0] - m[0][1],
            ]
        } else if (m11 >= m22) & (m11 >= m33) {
            [
                m[2][1] - m[1][2],
                one + m11 - m22 - m33,
                m[0][1] + m[1][0],
                m[0][2] + m[2][0],
            ]
        } else if m22 >= m33 {
            [
                m[0][2] - m[2][0],
                m[0][1] + m[1][0],
                one - m11 + m22 - m33,
                m[1][2] + m[2][1],
            ]
        } else {
            [
                m[1][0] - m[0][1],
                m[0][2] + m[2][0],
                m[1][2] + m[2][1],
                one - m11 - m22 + m33,
            ]
        };
        let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]).sqrt();
        if a[0] == T::ZERO {
            // w = 0 exactly: the canonical sign is that of the first non-zero of x, y, z.
            return Self {
                w: T::ZERO,
                x: a[1] / n,
                y: a[2] / n,
                z: a[3] / n,
            }
            .canonical();
        }
        // The canonical sign (w > 0) folded into one reciprocal, not a branch on the result,
        // and four products (half an ulp more than four divisions); `+ 0` turns -0 into +0.
        let k = if a[0] < T::ZERO { -T::ONE } else { T::ONE } / n;
        let z = T::ZERO;
        Self {
            w: a[0] * k + z,
            x: a[1] * k + z,
            y: a[2] * k + z,
            z: a[3] * k + z,
        }
    }
}

// Interpolation and fitting (the uses `interpolate` and `align`): slerp, nlerp, powers, and the
// rotation between two vectors.
impl<T: Real> UnitQuaternion<T> {
    // `exp(v s 2^k)` for finite `v` and `s`, never NaN. When the angle `|v| |s| 2^k` is finite
    // it is the plain exp. Beyond the float range the half angle `b = |v| s / 2` is formed at
    // `s 2^-j` (the smallest `j` that keeps it finite) and brought back by `j + k` double-angle
    // steps, `sin 2b = 2 sin b cos b`, `cos 2b = (cos b - sin b)(cos b + sin b)`: for one step
    // (all that `powf` and `slerp` need, since there `|v| <= pi`) that is the rotation by the
    // rounded angle as if the exponent range were wider, each step doubling the earlier
    // rounding of the angle. (Also the keyframe curves' extension far beyond their ends.)
    pub(crate) fn exp_scaled(v: Vector3<T>, s: T, k: u32) -> Self {
        if k == 0 {
            let p = v * s;
            if p.x.is_finite() && p.y.is_finite() && p.z.is_finite() && p.norm().is_finite() {
                return Self::exp(p);
            }
        }
        let theta = v.norm();
        if theta == T::ZERO || !theta.is_finite() || !s.is_finite() {
            return Self::IDENTITY;
        }
        let n = v / theta;
        let (mut s, mut j) = (s, k);
        let mut b = theta * T::HALF * s;
        // Terminates: each pass halves `s`, and `b` is finite once `|s| <= 1`.
        while !b.is_finite() {
            s *= T::HALF;
            j += 1;
            b = theta * T::HALF * s;
        }
        let (mut sn, mut c) = b.sin_cos();
        for _ in 0..j {
            (sn, c) = (T::TWO * sn * c, (c - sn) * (c + sn));
        }
        Self::new_normalize(c, sn * n.x, sn * n.y, sn * n.z).unwrap_or(Self::IDENTITY)
    }

    /// Spherical linear interpolation from `self` (`t = 0`) to `other` (`t = 1`) the short way,
    /// at constant angular speed; any `t` (outside `[0, 1]` it extrapolates along the same
    /// great circle). (K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH
    /// 1985, Computer Graphics 19(3), pp. 245-254.)
    ///
    /// Written out without quaternion products: with `h` the angle between `q0` and `q1` as
    /// 4-vectors (half the rotation angle between them), taken as `2 atan2(|q1 - q0|,
    /// |q1 + q0|)` (Kahan's form, accurate at every angle) and `sin h = |q1 - q0| |q1 + q0| / 2`,
    /// the result is `(cos(t h) - cos(h) k) q0 + k q1` with `k = sin(t h) / sin h` (Shoemake's
    /// `sin((1 - t) h) / sin h` expanded, so one `sin_cos`): one `atan2`, one `sin_cos`, one
    /// division. Both lengths are first order in the data, so the division loses nothing and
    /// the result is as accurate for rotations 1e-15 apart as for rotations nearly pi apart;
    /// both endpoints are exact. Outside `(0, 1)`, `q0 (q0^-1 q1)^t` (one `atan2` and one
    /// `sin_cos` too), which stays unit however far it extrapolates. For any finite `t` the
    /// result is a finite unit quaternion: when `t` times the angle passes the largest float, the half angle is formed at `t / 2` and
    /// doubled back (`sin 2b = 2 sin b cos b`), which gives the rotation by the rounded angle as
    /// if the exponent range were wider (an angle rounded to a multiple of a power of two far
    /// above 2 pi: a valid rotation, not a meaningful one).
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let a: UnitQuaternion = UnitQuaternion::identity();
    /// let b = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1.0);
    /// let m = a.slerp(b, 0.25);
    /// assert!((m.angle() - 0.25).abs() < 1e-16);
    /// assert_eq!(a.slerp(b, 1.0), b);
    /// assert!(a.slerp(b, 1e308).to_wxyz().iter().all(|x| x.is_finite()));
    /// ```
    #[must_use]
    #[inline]
    pub fn slerp(self, other: Self, t: T) -> Self {
        // The short way: `other` times the sign of the dot product (exact; a select, not a
        // branch on the data).
        let d = self.dot(other);
        let sg = if d < T::ZERO { -T::ONE } else { T::ONE };
        let (p, q) = (self.to_wxyz(), other.to_wxyz().map(|c| c * sg));
        if t == T::ZERO {
            return self;
        }
        if t == T::ONE {
            return Self::from_wxyz_unchecked(q);
        }
        if !(t > T::ZERO && t < T::ONE) {
            // Extrapolation: k below grows as |t| / sin h, and the sum would lose the unit
            // length in proportion; q0 (q0^-1 q1)^t stays unit for every t.
            return self * (self.inverse() * Self::from_wxyz_unchecked(q)).power_short(t);
        }
        let (mut a2, mut b2) = (T::ZERO, T::ZERO);
        for i in 0..4 {
            let (m, s) = (q[i] - p[i], q[i] + p[i]);
            a2 += m * m;
            b2 += s * s;
        }
        // |q1 - q0| <= sqrt 2 <= |q1 + q0| <= 2: no overflow; an underflowing a2 is a pair
        // within 1e-154 of each other, for which the result is q0 to rounding (k = t below).
        let (a, b) = (a2.sqrt(), b2.sqrt());
        // t in (0, 1): t h <= pi/2 and k <= 1.
        let h = T::TWO * super::atan::atan2(a, b);
        let (st, ct) = (t * h).sin_cos();
        let sin_h = a * b * T::HALF;
        let k = if sin_h > T::ZERO { st / sin_h } else { t };
        let k0 = ct - d * sg * k;
        Self::from_wxyz_unchecked(core::array::from_fn(|i| p[i] * k0 + q[i] * k))
    }

    // `self^s` for `w >= 0` (the angle in [0, pi]): `(cos(s h), (sin(s h) / |v|) v)` with
    // `h = atan2(|v|, w)`; through `exp_scaled` (its doubling steps) when `s h` overflows.
    #[inline]
    fn power_short(self, s: T) -> Self {
        // A half turn (w = 0): q and -q are both "short"; the canonical one, so that the
        // result does not depend on the sign given (a rare, predictable branch).
        let q = if self.w == T::ZERO {
            self.canonical()
        } else {
            self
        };
        let v = q.vector();
        let n = v.norm();
        let b = s * super::atan::atan2(n, q.w);
        if !b.is_finite() {
            return Self::power_huge(q, s);
        }
        let (sn, c) = b.sin_cos();
        // |v| = 0: the identity (sn = 0 too), k = 0 / 1.
        let k = sn / if n > T::ZERO { n } else { T::ONE };
        Self {
            w: c,
            x: v.x * k,
            y: v.y * k,
            z: v.z * k,
        }
    }

    #[cold]
    fn power_huge(self, s: T) -> Self {
        Self::exp_scaled(self.log(), s, 0)
    }

    /// Normalised linear interpolation, the short way: cheaper than [`slerp`](Self::slerp),
    /// the same path, but not at constant speed. Finite for every finite `t`.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let a: UnitQuaternion = UnitQuaternion::identity();
    /// let b = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 1.0);
    /// assert!((a.nlerp(b, 0.5).angle() - 0.5).abs() < 1e-15); // the midpoint is exact
    /// ```
    #[must_use]
    pub fn nlerp(self, other: Self, t: T) -> Self {
        let other = if self.dot(other) < T::ZERO {
            other.negated()
        } else {
            other
        };
        // (1 - t) a + t b, divided by max(1, |t|) (normalisation removes it) so that huge `t`
        // cannot overflow.
        let m = T::ONE.max(t.abs());
        let (s, t) = ((T::ONE - t) / m, t / m);
        let (a, b) = (self.to_wxyz(), other.to_wxyz());
        // With aligned signs the combination has length >= 1/sqrt 2 for t in [0, 1]; outside
        // it cannot vanish either (it is a multiple of q0 only if q1 = q0).
        Self::new_normalize(
            s * a[0] + t * b[0],
            s * a[1] + t * b[1],
            s * a[2] + t * b[2],
            s * a[3] + t * b[3],
        )
        .unwrap_or(self)
    }

    /// The rotation scaled by `t`: the same axis, `t` times the angle (`q^t = exp(t log q)`,
    /// with the angle taken in `[0, pi]`, so `q` and `-q` give the same power). For every
    /// finite `t` the result is a finite unit quaternion (see [`slerp`](Self::slerp) for
    /// angles beyond the float range).
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let q: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.6);
    /// assert!((q.powf(0.5).angle() - 0.3).abs() < 1e-16);
    /// assert!(q.powf(2.0).angle_to(q * q) < 1e-15);
    /// ```
    #[must_use]
    pub fn powf(self, t: T) -> Self {
        let sg = if self.w < T::ZERO { -T::ONE } else { T::ONE };
        let q = Self {
            w: self.w * sg,
            x: self.x * sg,
            y: self.y * sg,
            z: self.z * sg,
        };
        q.power_short(t)
    }

    /// The smallest rotation taking the direction of `from` to the direction of `to`.
    ///
    /// By the half-way vector `h = (f + t) / |f + t|` of the unit directions:
    /// `q = (|f + t| / 2, f x h)`, since `|f + t| = 2 cos(angle / 2)` and `|f x h| = sin(angle / 2)`.
    /// Both parts are first order in the data, so it is accurate for nearly parallel and nearly
    /// opposite vectors alike (`cos(angle/2)` as `f . h` would lose digits near opposite, and
    /// `(1 + f . t, f x t)` near opposite as well). For exactly
    /// opposite directions every axis perpendicular to them works: a half turn about a fixed
    /// choice is returned. Errors for zero or non-finite vectors.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, Vector3};
    /// let q = UnitQuaternion::from_rotation_arc(Vector3::new(1.0, 0.0, 0.0), Vector3::new(0.0, 2.0, 0.0))?;
    /// assert!((q * Vector3::X - Vector3::Y).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "rotation_between")]
    pub fn from_rotation_arc(from: Vector3<T>, to: Vector3<T>) -> Result<Self> {
        let f = crate::UnitVector3::from_vector(from)?.into_inner();
        let t = crate::UnitVector3::from_vector(to)?.into_inner();
        let s = f + t;
        let n = s.norm();
        if n <= T::EPSILON {
            // Opposite (to rounding): a half turn about a perpendicular axis.
            let p = crate::uses::svd3::perpendicular(f);
            return Ok(Self::from_wxyz_unchecked([T::ZERO, p.x, p.y, p.z]));
        }
        let v = f.cross(s / n);
        Self::new_normalize(n * T::HALF, v.x, v.y, v.z)
    }
}

impl<T: Real> Mul for UnitQuaternion<T> {
    type Output = Self;
    /// The Hamilton product: `b * a` applies `a` first.
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        self.mul_quat(rhs)
    }
}

impl<T: Real> MulAssign for UnitQuaternion<T> {
    #[inline]
    fn mul_assign(&mut self, rhs: Self) {
        *self = self.mul_quat(rhs);
    }
}

impl<T: Real> Mul<Vector3<T>> for UnitQuaternion<T> {
    type Output = Vector3<T>;
    #[inline]
    fn mul(self, p: Vector3<T>) -> Vector3<T> {
        self.rotate(p)
    }
}

impl<T: Real> Neg for UnitQuaternion<T> {
    type Output = Self;
    /// The other sign of the same rotation.
    #[inline]
    fn neg(self) -> Self {
        self.negated()
    }
}

impl<T: Real> UnitQuaternion<T> {
    // The group operations of the exponential map (Sola, Deray, Atchuthan, "A micro Lie
    // theory for state estimation in robotics", 2018); the Jacobians are in `uses::calculus`.

    #[doc(alias("from_scaled_axis", "from_rotvec"))]
    /// The exponential map: the rotation of the rotation vector `v` (the same as
    /// [`crate::RotationVector::to_quaternion`]). Any finite `v` gives a unit quaternion, also
    /// when `|v|` exceeds the largest finite number (components near `T::MAX`): only the half
    /// angle `|v / 2|` is formed then (at such lengths one rounding of `v` is many turns, so the
    /// angle is that of the rounded length, as for any `|v|` beyond about `1 / eps`).
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, Vector3};
    /// let q = UnitQuaternion::exp(Vector3::new(0.0, 0.0, 0.5_f64));
    /// assert!((q.log().z - 0.5).abs() < 1e-16);
    /// let m = f64::MAX;
    /// let w = UnitQuaternion::exp(Vector3::new(m, m, m)).to_wxyz();
    /// assert!(w.iter().all(|c| c.is_finite()));
    /// ```
    #[must_use]
    #[inline]
    pub fn exp(v: Vector3<T>) -> Self {
        // |v| <= sqrt(3) max|v_i| < 2 max|v_i|: below MAX / 2 the length is finite.
        if v.max_abs() < T::MAX * T::HALF {
            return crate::RotationVector::new_unchecked(v).to_quaternion();
        }
        Self::exp_beyond_max(v)
    }

    // exp for a vector whose length may overflow: |v / 2| <= (sqrt 3 / 2) T::MAX is finite
    // (halving is exact at these magnitudes), q = (cos h, sin h (v / 2) / h).
    #[cold]
    fn exp_beyond_max(v: Vector3<T>) -> Self {
        let u = v * T::HALF;
        let h = u.norm();
        let (s, c) = h.sin_cos();
        let k = s / h;
        Self::from_wxyz_unchecked([c, u.x * k, u.y * k, u.z * k])
    }

    #[doc(alias("scaled_axis", "to_scaled_axis", "as_rotvec"))]
    /// The logarithm: the rotation vector, `|v| <= pi` (the same as
    /// [`crate::RotationVector::from_quaternion`]).
    ///
    /// ```
    /// let q = rotkit::UnitQuaternion::<f64>::identity();
    /// assert_eq!(q.log(), rotkit::Vector3::ZERO);
    /// ```
    #[must_use]
    #[inline]
    pub fn log(self) -> Vector3<T> {
        crate::RotationVector::from_quaternion(self).vector()
    }

    /// `self * exp(v)`: a step `v` in the body frame (Sola et al.'s right plus, `R (+) v`),
    /// [renormalised](Self::renormalize) so that a chain of steps stays unit.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, Vector3};
    /// let a: UnitQuaternion = UnitQuaternion::from_wxyz([0.9, 0.1, -0.3, 0.2])?;
    /// let v = Vector3::new(0.01, 0.02, -0.03);
    /// assert!((a.boxplus(v).boxminus(a) - v).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn boxplus(self, v: Vector3<T>) -> Self {
        // Renormalised (one Newton step at most): chains of steps stay unit.
        (self * Self::exp(v)).renormalize()
    }

    /// `log(other^-1 self)`: the body-frame step from `other` to `self` (`self (-) other`), so
    /// that `other.boxplus(self.boxminus(other)) == self`.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let a: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 0.2);
    /// let b = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 0.5);
    /// assert!((b.boxminus(a).x - 0.3).abs() < 1e-16);
    /// ```
    #[must_use]
    #[inline]
    pub fn boxminus(self, other: Self) -> Vector3<T> {
        (other.inverse() * self).log()
    }

    /// The adjoint of the rotation group, `Ad(R) = R`: it maps body-frame tangent vectors to
    /// space-frame ones, `R exp(v) = exp(Ad(R) v) R`.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3, Vector3};
    /// let r: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1.0);
    /// let v = Vector3::new(0.1, 0.0, 0.0);
    /// let lhs = r * UnitQuaternion::exp(v);
    /// let rhs = UnitQuaternion::exp(r.adjoint() * v) * r;
    /// assert!(lhs.angle_to(rhs) < 1e-16);
    /// ```
    #[must_use]
    pub fn adjoint(self) -> crate::Matrix3<T> {
        self.to_rotation_matrix().matrix()
    }
}

/// Equality of rotations: `q == r` when they are equal component-wise or `q == -r`.
impl<T: Real> PartialEq for UnitQuaternion<T> {
    fn eq(&self, o: &Self) -> bool {
        (self.w == o.w && self.x == o.x && self.y == o.y && self.z == o.z)
            || (self.w == -o.w && self.x == -o.x && self.y == -o.y && self.z == -o.z)
    }
}

impl<T: Real> TryFrom<[T; 4]> for UnitQuaternion<T> {
    type Error = Error;
    /// Interprets the array as `[w, x, y, z]` (scalar first); see also `from_xyzw`.
    fn try_from(a: [T; 4]) -> Result<Self> {
        Self::from_wxyz(a)
    }
}

#[cfg(feature = "approx")]
mod approx_impl {
    use super::UnitQuaternion;
    use crate::Real;
    use approx::{AbsDiffEq, RelativeEq, UlpsEq};

    // The smaller of the comparisons against `o` and `-o`: q and -q are one rotation.
    fn either_sign<T: Real>(
        a: &UnitQuaternion<T>,
        o: &UnitQuaternion<T>,
        f: impl Fn(&[T; 4], &[T; 4]) -> bool,
    ) -> bool {
        f(&a.to_wxyz(), &o.to_wxyz()) || f(&a.to_wxyz(), &o.negated().to_wxyz())
    }

    macro_rules! impl_approx {
        ($t:ty) => {
            impl AbsDiffEq for UnitQuaternion<$t> {
                type Epsilon = $t;
                fn default_epsilon() -> $t {
                    <$t>::EPSILON
                }
                fn abs_diff_eq(&self, o: &Self, eps: $t) -> bool {
                    either_sign(self, o, |a, b| a.abs_diff_eq(b, eps))
                }
            }
            impl RelativeEq for UnitQuaternion<$t> {
                fn default_max_relative() -> $t {
                    <$t>::EPSILON
                }
                fn relative_eq(&self, o: &Self, eps: $t, rel: $t) -> bool {
                    either_sign(self, o, |a, b| a.relative_eq(b, eps, rel))
                }
            }
            impl UlpsEq for UnitQuaternion<$t> {
                fn default_max_ulps() -> u32 {
                    4
                }
                fn ulps_eq(&self, o: &Self, eps: $t, ulps: u32) -> bool {
                    either_sign(self, o, |a, b| a.ulps_eq(b, eps, ulps))
                }
            }
        };
    }
    impl_approx!(f64);
    impl_approx!(f32);
}
