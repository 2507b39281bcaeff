//! [`Twist3`]: spatial twists `(w, v)`, the Lie algebra `se(3)`: velocities of a moving body,
//! and the exponential coordinates of rigid displacements ([`Displacement3`]).

use crate::{Displacement3, Error, Real, Result, Vector3};
use core::ops::{Add, Mul, Neg, Sub};

/// A spatial twist `xi = (w, v)`, angular part first: `w` the angular velocity (radians per unit
/// time) and `v` the velocity of the point at the origin. A point `p` of the body moves at
/// `v + w x p` (Murray, Li, Sastry, "A Mathematical Introduction to Robotic Manipulation",
/// 1994, section 2.3).
///
/// Twists are the exponential coordinates of displacements: [`Displacement3::exp`] moves with
/// the twist for unit time and [`Displacement3::log`] inverts it (`|w| <= pi`). Like
/// differential rotations, twists are vectors: they scale and add.
///
/// ```
/// use rotkit::{Displacement3, Twist3, Vector3};
/// // Spinning about z while moving along z: a screw motion.
/// let xi: Twist3 = Twist3::new(Vector3::new(0.0, 0.0, 1.0), Vector3::new(0.0, 0.0, 0.5));
/// assert_eq!(xi.point_velocity(Vector3::X), Vector3::new(0.0, 1.0, 0.5));
/// let d = xi.exp();
/// assert!((d.log() - xi).max_abs() < 1e-16);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Twist3<T = f64> {
    /// The angular velocity `w`, radians per unit time.
    pub angular: Vector3<T>,
    /// The linear velocity `v` of the point at the origin.
    pub linear: Vector3<T>,
}

impl<T: Real> Twist3<T> {
    /// The zero twist (at rest).
    pub const ZERO: Self = Self {
        angular: Vector3::ZERO,
        linear: Vector3::ZERO,
    };

    /// A twist from its angular part `w` and its linear part `v`.
    ///
    /// ```
    /// use rotkit::f64::{Twist3, Vector3};
    /// let xi = Twist3::new(Vector3::X, Vector3::Y);
    /// assert_eq!(xi.angular, Vector3::X);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(angular: Vector3<T>, linear: Vector3<T>) -> Self {
        Self { angular, linear }
    }

    /// A twist from its parts; an error if a component is not finite.
    ///
    /// ```
    /// use rotkit::{Twist3, Vector3};
    /// assert!(Twist3::try_new(Vector3::new(f64::NAN, 0.0, 0.0), Vector3::ZERO).is_err());
    /// ```
    pub fn try_new(angular: Vector3<T>, linear: Vector3<T>) -> Result<Self> {
        let xi = Self::new(angular, linear);
        if xi.is_finite() {
            Ok(xi)
        } else {
            Err(Error::NotFinite { what: "twist" })
        }
    }

    /// From `[wx, wy, wz, vx, vy, vz]` (angular part first).
    ///
    /// ```
    /// let xi = rotkit::Twist3::from_array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    /// assert_eq!(xi.linear.x, 4.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_array(a: [T; 6]) -> Self {
        Self::new(
            Vector3::new(a[0], a[1], a[2]),
            Vector3::new(a[3], a[4], a[5]),
        )
    }

    /// `[wx, wy, wz, vx, vy, vz]` (angular part first).
    ///
    /// ```
    /// let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
    /// assert_eq!(rotkit::Twist3::from_array(a).to_array(), a);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_array(self) -> [T; 6] {
        let (w, v) = (self.angular, self.linear);
        [w.x, w.y, w.z, v.x, v.y, v.z]
    }

    /// The velocity of the point at `p`: `v + w x p`.
    ///
    /// ```
    /// use rotkit::f64::{Twist3, Vector3};
    /// let xi = Twist3::new(Vector3::Z, Vector3::ZERO);
    /// assert_eq!(xi.point_velocity(Vector3::X), Vector3::Y);
    /// ```
    #[inline]
    #[must_use]
    pub fn point_velocity(self, p: Vector3<T>) -> Vector3<T> {
        self.linear + self.angular.cross(p)
    }

    /// The exponential: the displacement after moving with this twist for unit time
    /// ([`Displacement3::exp`]).
    ///
    /// ```
    /// use rotkit::{Twist3, Vector3};
    /// let d = Twist3::new(Vector3::ZERO, Vector3::new(1.0, 2.0, 3.0)).exp();
    /// assert_eq!(d.translation(), Vector3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn exp(self) -> Displacement3<T> {
        Displacement3::exp(self)
    }

    /// The matrix of the twist in homogeneous coordinates ("hat"), by rows,
    /// `[[W, v], [0, 0]]` with `W = hat(w)`: `d/dt (p, 1) = xi^ (p, 1)`.
    ///
    /// ```
    /// use rotkit::f64::{Twist3, Vector3};
    /// let m = Twist3::new(Vector3::Z, Vector3::X).to_homogeneous();
    /// assert_eq!(m[0], [0.0, -1.0, 0.0, 1.0]);
    /// assert_eq!(m[3], [0.0; 4]);
    /// ```
    #[must_use]
    pub fn to_homogeneous(self) -> [[T; 4]; 4] {
        let w = self.angular.hat().to_rows();
        let v = self.linear.to_array();
        let z = T::ZERO;
        [
            [w[0][0], w[0][1], w[0][2], v[0]],
            [w[1][0], w[1][1], w[1][2], v[1]],
            [w[2][0], w[2][1], w[2][2], v[2]],
            [z, z, z, z],
        ]
    }

    /// The Lie bracket `[self, o]` (the commutator of the hat matrices):
    /// `(w1 x w2, w1 x v2 - w2 x v1)`.
    ///
    /// ```
    /// use rotkit::f64::{Twist3, Vector3};
    /// let spin = Twist3::new(Vector3::Z, Vector3::ZERO);
    /// let slide = Twist3::new(Vector3::ZERO, Vector3::X);
    /// assert_eq!(spin.bracket(slide), Twist3::new(Vector3::ZERO, Vector3::Y));
    /// ```
    #[must_use]
    pub fn bracket(self, o: Self) -> Self {
        Self::new(
            self.angular.cross(o.angular),
            self.angular.cross(o.linear) - o.angular.cross(self.linear),
        )
    }

    /// The largest absolute component.
    ///
    /// ```
    /// assert_eq!(rotkit::Twist3::from_array([1.0, -7.0, 3.0, 4.0, 5.0, 6.0]).max_abs(), 7.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn max_abs(self) -> T {
        self.angular.max_abs().max(self.linear.max_abs())
    }

    /// True when every component is finite.
    ///
    /// ```
    /// assert!(rotkit::Twist3::<f64>::ZERO.is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.angular.is_finite() && self.linear.is_finite()
    }

    /// Converts to another scalar type.
    ///
    /// ```
    /// let xi: rotkit::Twist3<f32> = rotkit::Twist3::from_array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]).cast();
    /// assert_eq!(xi.linear.z, 6.0f32);
    /// ```
    #[must_use]
    pub fn cast<U: Real>(self) -> Twist3<U> {
        Twist3::new(self.angular.cast(), self.linear.cast())
    }
}

impl<T: Real> Add for Twist3<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.angular + o.angular, self.linear + o.linear)
    }
}

impl<T: Real> Sub for Twist3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.angular - o.angular, self.linear - o.linear)
    }
}

impl<T: Real> Neg for Twist3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.angular, -self.linear)
    }
}

impl<T: Real> Mul<T> for Twist3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.angular * s, self.linear * s)
    }
}

impl<T: Real> From<[T; 6]> for Twist3<T> {
    #[inline]
    fn from(a: [T; 6]) -> Self {
        Self::from_array(a)
    }
}

impl<T: Real> From<Twist3<T>> for [T; 6] {
    #[inline]
    fn from(xi: Twist3<T>) -> Self {
        xi.to_array()
    }
}
