//! [`Twist2`]: planar twists `(vx, vy, omega)`, the Lie algebra `se(2)`: velocities of a
//! moving plane, and the exponential coordinates of displacements.

use crate::{Displacement2, Error, Matrix3, Real, Result, Vector2};
use core::ops::{Add, Mul, Neg, Sub};

/// A planar twist `xi = (vx, vy, omega)`: the velocity of a moving plane, `omega` its angular
/// velocity (radians per unit time, counter-clockwise) and `v = (vx, vy)` the velocity of the
/// point at the origin. A point `p` of the plane moves at `v + omega J p` (`J` the quarter
/// turn).
///
/// Twists are the exponential coordinates of displacements:
/// [`Displacement2::exp`] moves with the twist for unit time and [`Displacement2::log`]
/// inverts it (`omega` in `(-pi, pi]`). Like differential rotations (the lecture), twists are
/// vectors: they scale and add.
///
/// ```
/// use rotkit::{Displacement2, Twist2, Vector2};
/// let xi: Twist2 = Twist2::new(0.0, 0.0, 1.0); // spinning about the origin
/// assert_eq!(xi.point_velocity(Vector2::X), Vector2::Y);
/// let xi: Twist2 = Twist2::new(1.0, 0.0, 0.5); // driving along x while turning left
/// assert_eq!(xi.instantaneous_center(), Some(Vector2::new(0.0, 2.0)));
/// let d = xi.exp();
/// assert!((d.log() - xi).to_array().iter().all(|e| e.abs() < 1e-16));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[repr(C)]
pub struct Twist2<T = f64> {
    /// Velocity of the origin, x.
    pub vx: T,
    /// Velocity of the origin, y.
    pub vy: T,
    /// Angular velocity, radians per unit time.
    pub omega: T,
}

impl<T: Real> Twist2<T> {
    /// The zero twist (at rest).
    pub const ZERO: Self = Self {
        vx: T::ZERO,
        vy: T::ZERO,
        omega: T::ZERO,
    };

    /// A twist from its components.
    ///
    /// ```
    /// assert_eq!(rotkit::Twist2::new(1.0, 2.0, 3.0).omega, 3.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(vx: T, vy: T, omega: T) -> Self {
        Self { vx, vy, omega }
    }

    /// A twist from its components; an error if one is not finite.
    ///
    /// ```
    /// assert!(rotkit::Twist2::try_new(1.0, f64::INFINITY, 0.0).is_err());
    /// ```
    pub fn try_new(vx: T, vy: T, omega: T) -> Result<Self> {
        let xi = Self::new(vx, vy, omega);
        if xi.is_finite() {
            Ok(xi)
        } else {
            Err(Error::NotFinite { what: "twist" })
        }
    }

    /// From the linear part `v` and the angular part `omega`.
    ///
    /// ```
    /// use rotkit::{Twist2, Vector2};
    /// assert_eq!(Twist2::from_parts(Vector2::new(1.0, 2.0), 3.0), Twist2::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_parts(v: Vector2<T>, omega: T) -> Self {
        Self::new(v.x, v.y, omega)
    }

    /// `[vx, vy, omega]`.
    ///
    /// ```
    /// assert_eq!(rotkit::Twist2::new(1.0, 2.0, 3.0).to_array(), [1.0, 2.0, 3.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_array(self) -> [T; 3] {
        [self.vx, self.vy, self.omega]
    }

    /// From `[vx, vy, omega]`.
    ///
    /// ```
    /// assert_eq!(rotkit::Twist2::from_array([1.0, 2.0, 3.0]).vy, 2.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_array(a: [T; 3]) -> Self {
        Self::new(a[0], a[1], a[2])
    }

    /// The linear part `v = (vx, vy)`, the velocity of the point at the origin.
    ///
    /// ```
    /// assert_eq!(rotkit::Twist2::new(1.0, 2.0, 3.0).linear(), rotkit::Vector2::new(1.0, 2.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn linear(self) -> Vector2<T> {
        Vector2::new(self.vx, self.vy)
    }

    /// The angular part `omega`.
    ///
    /// ```
    /// assert_eq!(rotkit::Twist2::new(1.0, 2.0, 3.0).angular(), 3.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn angular(self) -> T {
        self.omega
    }

    /// The velocity of the point at `p`: `v + omega J p = (vx - omega py, vy + omega px)`.
    ///
    /// ```
    /// use rotkit::{Twist2, Vector2};
    /// assert_eq!(Twist2::new(1.0, 0.0, 2.0).point_velocity(Vector2::new(0.0, 0.5)), Vector2::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub fn point_velocity(self, p: Vector2<T>) -> Vector2<T> {
        self.linear() + p.perp() * self.omega
    }

    /// The instantaneous center of rotation, the point at rest, `J v / omega`; `None` for a
    /// pure translation (`omega = 0`) or when the center overflows. The infinitesimal version
    /// of the lecture's pole.
    ///
    /// ```
    /// use rotkit::{Twist2, Vector2};
    /// assert_eq!(Twist2::new(0.0, 2.0, 1.0).instantaneous_center(), Some(Vector2::new(-2.0, 0.0)));
    /// assert_eq!(Twist2::new(1.0, 0.0, 0.0).instantaneous_center(), None);
    /// ```
    #[must_use]
    pub fn instantaneous_center(self) -> Option<Vector2<T>> {
        if self.omega == T::ZERO {
            return None;
        }
        let c = self.linear().perp() / self.omega;
        c.is_finite().then_some(c)
    }

    /// The exponential: the displacement after moving with this twist for unit time
    /// ([`Displacement2::exp`]).
    ///
    /// ```
    /// let d = rotkit::Twist2::new(1.0, 0.0, 0.0).exp();
    /// assert_eq!(d.to_pose(), [1.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn exp(self) -> Displacement2<T> {
        Displacement2::exp(self)
    }

    /// The matrix of the twist in homogeneous coordinates ("hat"),
    /// `[[0, -omega, vx], [omega, 0, vy], [0, 0, 0]]`: `d/dt (p, 1) = xi^ (p, 1)`.
    ///
    /// ```
    /// let m = rotkit::Twist2::new(1.0, 2.0, 3.0).to_matrix3().to_rows();
    /// assert_eq!(m, [[0.0, -3.0, 1.0], [3.0, 0.0, 2.0], [0.0, 0.0, 0.0]]);
    /// ```
    #[must_use]
    pub fn to_matrix3(self) -> Matrix3<T> {
        let z = T::ZERO;
        Matrix3::from_rows([
            [z, -self.omega, self.vx],
            [self.omega, z, self.vy],
            [z, z, z],
        ])
    }

    /// The Lie bracket `[self, o]` (the commutator of the matrices): how far the two motions
    /// fail to commute, `([w1 J] v2 - [w2 J] v1, 0)`.
    ///
    /// ```
    /// use rotkit::Twist2;
    /// let spin = Twist2::new(0.0, 0.0, 1.0);
    /// let slide = Twist2::new(1.0, 0.0, 0.0);
    /// assert_eq!(spin.bracket(slide), Twist2::new(0.0, 1.0, 0.0));
    /// ```
    #[must_use]
    pub fn bracket(self, o: Self) -> Self {
        let v = o.linear().perp() * self.omega - self.linear().perp() * o.omega;
        Self::new(v.x, v.y, T::ZERO)
    }

    /// True when every component is finite.
    ///
    /// ```
    /// assert!(rotkit::Twist2::new(1.0, 2.0, 3.0).is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.vx.is_finite() && self.vy.is_finite() && self.omega.is_finite()
    }

    /// Converts to another scalar type.
    ///
    /// ```
    /// let xi: rotkit::Twist2<f32> = rotkit::Twist2::new(1.0, 2.0, 3.0).cast();
    /// assert_eq!(xi.omega, 3.0f32);
    /// ```
    #[must_use]
    pub fn cast<U: Real>(self) -> Twist2<U> {
        let c = |t: T| U::from_f64(t.to_f64());
        Twist2::new(c(self.vx), c(self.vy), c(self.omega))
    }
}

impl<T: Real> Add for Twist2<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.vx + o.vx, self.vy + o.vy, self.omega + o.omega)
    }
}

impl<T: Real> Sub for Twist2<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.vx - o.vx, self.vy - o.vy, self.omega - o.omega)
    }
}

impl<T: Real> Neg for Twist2<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.vx, -self.vy, -self.omega)
    }
}

impl<T: Real> Mul<T> for Twist2<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.vx * s, self.vy * s, self.omega * s)
    }
}

impl<T: Real> From<[T; 3]> for Twist2<T> {
    #[inline]
    fn from(a: [T; 3]) -> Self {
        Self::from_array(a)
    }
}
