//! Angular velocities and planar twists tagged with the frame they are expressed in.

use super::{Point2, Point3, Vec2, Vec3, tagged_common};
use crate::{AngularVelocity, Real, Twist2, Vector3};
use core::marker::PhantomData;
use core::ops::{Add, Mul, Neg, Sub};

/// An angular velocity expressed in frame `F` (the lecture's `^F w`; `dx = w x x dt`). For a
/// pose `Rot<S, B>` a rate in `S` is a space-frame rate and a rate in `B` a body-frame rate
/// (a gyro's): [`Rot::integrate_space`](super::Rot::integrate_space) takes the one,
/// [`Rot::integrate_body`](super::Rot::integrate_body) the other.
///
/// ```
/// use rotkit::frames::{AngVel, Point3};
/// rotkit::frame!(Body);
/// let w: AngVel<Body> = AngVel::new(0.0, 0.0, 1.0);
/// let v = w.point_velocity(Point3::new(1.0, 0.0, 0.0));
/// assert_eq!(v.into_untagged(), rotkit::Vector3::Y);
/// ```
#[repr(transparent)]
pub struct AngVel<F, T = f64> {
    pub(super) inner: AngularVelocity<T>,
    pub(super) tag: PhantomData<fn() -> F>,
}

tagged_common!(AngVel<F; T>, "AngVel");

impl<F, T: Real> AngVel<F, T> {
    /// An angular velocity from its components in `F` (radians per unit time).
    ///
    /// ```
    /// use rotkit::frames::AngVel;
    /// rotkit::frame!(Body);
    /// let w: AngVel<Body> = AngVel::new(0.0, 0.0, 2.0);
    /// assert_eq!(w.into_untagged().0, rotkit::Vector3::new(0.0, 0.0, 2.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(x: T, y: T, z: T) -> Self {
        Self::from_untagged(AngularVelocity(Vector3::new(x, y, z)))
    }

    /// The door in: asserts that `w` is expressed in `F`.
    ///
    /// ```
    /// use rotkit::{frames::AngVel, AngularVelocity, Vector3};
    /// rotkit::frame!(Space);
    /// let w: AngVel<Space> = AngVel::from_untagged(AngularVelocity(Vector3::Z));
    /// assert_eq!(w.into_untagged(), AngularVelocity(Vector3::Z));
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_untagged(w: AngularVelocity<T>) -> Self {
        Self {
            inner: w,
            tag: PhantomData,
        }
    }

    /// The door out: the untagged angular velocity (the frame is forgotten).
    ///
    /// ```
    /// use rotkit::frames::AngVel;
    /// rotkit::frame!(Space);
    /// assert_eq!(AngVel::<Space>::new(1.0, 0.0, 0.0).into_untagged().0, rotkit::Vector3::X);
    /// ```
    #[inline]
    #[must_use]
    pub fn into_untagged(self) -> AngularVelocity<T> {
        self.inner
    }

    /// The velocity `w x p` of the point `p` of `F` (both in `F`).
    ///
    /// ```
    /// use rotkit::frames::{AngVel, Point3};
    /// rotkit::frame!(F);
    /// let w: AngVel<F> = AngVel::new(0.0, 0.0, 1.0);
    /// assert_eq!(w.point_velocity(Point3::new(0.0, 1.0, 0.0)).into_untagged(), -rotkit::Vector3::X);
    /// ```
    #[inline]
    #[must_use]
    pub fn point_velocity(self, p: Point3<F, T>) -> Vec3<F, T> {
        Vec3::from_untagged(self.inner.point_velocity(p.into_untagged()))
    }
}

/// A planar twist `(vx, vy, omega)` expressed in frame `F`: for a planar pose
/// [`Disp2<S, B>`](super::Disp2) a twist in `S` is a space twist, one in `B` a body twist.
///
/// ```
/// use rotkit::frames::{PlanarTwist, Point2};
/// rotkit::frame!(Plane);
/// let xi: PlanarTwist<Plane> = PlanarTwist::new(1.0, 0.0, 0.0);
/// assert_eq!(xi.point_velocity(Point2::origin()).into_untagged(), rotkit::Vector2::X);
/// ```
#[repr(transparent)]
pub struct PlanarTwist<F, T = f64> {
    pub(super) inner: Twist2<T>,
    pub(super) tag: PhantomData<fn() -> F>,
}

tagged_common!(PlanarTwist<F; T>, "PlanarTwist");

impl<F, T: Real> PlanarTwist<F, T> {
    /// A twist from its components in `F`.
    ///
    /// ```
    /// use rotkit::frames::PlanarTwist;
    /// rotkit::frame!(F);
    /// let xi: PlanarTwist<F> = PlanarTwist::new(1.0, 2.0, 3.0);
    /// assert_eq!(xi.into_untagged().to_array(), [1.0, 2.0, 3.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(vx: T, vy: T, omega: T) -> Self {
        Self::from_untagged(Twist2::new(vx, vy, omega))
    }

    /// The door in: asserts that `xi` is expressed in `F`.
    ///
    /// ```
    /// use rotkit::{frames::PlanarTwist, Twist2};
    /// rotkit::frame!(F);
    /// let xi: PlanarTwist<F> = PlanarTwist::from_untagged(Twist2::new(1.0, 2.0, 3.0));
    /// assert_eq!(xi.into_untagged(), Twist2::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_untagged(xi: Twist2<T>) -> Self {
        Self {
            inner: xi,
            tag: PhantomData,
        }
    }

    /// The door out: the untagged twist (the frame is forgotten).
    ///
    /// ```
    /// use rotkit::{frames::PlanarTwist, Twist2};
    /// rotkit::frame!(F);
    /// assert_eq!(PlanarTwist::<F>::new(1.0, 0.0, 0.0).into_untagged(), Twist2::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn into_untagged(self) -> Twist2<T> {
        self.inner
    }

    /// The velocity of the point `p` of `F` moving with this twist (both in `F`).
    ///
    /// ```
    /// use rotkit::frames::{PlanarTwist, Point2};
    /// rotkit::frame!(F);
    /// let xi: PlanarTwist<F> = PlanarTwist::new(0.0, 0.0, 1.0);
    /// assert_eq!(xi.point_velocity(Point2::new(1.0, 0.0)).into_untagged(), rotkit::Vector2::Y);
    /// ```
    #[inline]
    #[must_use]
    pub fn point_velocity(self, p: Point2<F, T>) -> Vec2<F, T> {
        Vec2::from_untagged(self.inner.point_velocity(p.into_untagged()))
    }
}

macro_rules! linear {
    ($ty:ident, $wrap:expr, $un:expr) => {
        impl<F, T: Real> Add for $ty<F, T> {
            type Output = Self;
            #[inline]
            fn add(self, o: Self) -> Self {
                Self::from_untagged($wrap($un(self.inner) + $un(o.inner)))
            }
        }
        impl<F, T: Real> Sub for $ty<F, T> {
            type Output = Self;
            #[inline]
            fn sub(self, o: Self) -> Self {
                Self::from_untagged($wrap($un(self.inner) - $un(o.inner)))
            }
        }
        impl<F, T: Real> Neg for $ty<F, T> {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                Self::from_untagged($wrap(-$un(self.inner)))
            }
        }
        impl<F, T: Real> Mul<T> for $ty<F, T> {
            type Output = Self;
            #[inline]
            fn mul(self, s: T) -> Self {
                Self::from_untagged($wrap($un(self.inner) * s))
            }
        }
    };
}
linear!(AngVel, AngularVelocity, |w: AngularVelocity<T>| w.0);
linear!(PlanarTwist, |x| x, |x| x);
