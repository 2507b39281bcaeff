//! `Disp2<A, B>`: a planar displacement between frames.

use super::{PlanarTwist, Point2, Vec2, tagged_common};
use crate::{Displacement2, Real};
use core::marker::PhantomData;
use core::ops::Mul;

/// The planar `^A_B D`: the displacement that maps coordinates in frame `B` to coordinates in
/// frame `A`, `^A p = ^A_B D ^B p = R(theta) ^B p + t` (the pose of `B` in `A`: `B`'s origin is
/// at `t` in `A`, its x axis at angle `theta`).
///
/// ```
/// use rotkit::frames::{Disp2, Point2};
/// use rotkit::{Displacement2, Vector2};
/// rotkit::frame!(Map, Robot);
/// let map_robot: Disp2<Map, Robot> =
///     Disp2::from_untagged(Displacement2::from_pose(2.0, 1.0, std::f64::consts::FRAC_PI_2)?);
/// // One metre ahead of the robot, in the map.
/// let ahead: Point2<Map> = map_robot * Point2::<Robot>::new(1.0, 0.0);
/// assert!((ahead.into_untagged() - Vector2::new(2.0, 2.0)).norm() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[repr(transparent)]
pub struct Disp2<A, B, T = f64> {
    pub(super) inner: Displacement2<T>,
    pub(super) tag: PhantomData<fn() -> (A, B)>,
}

tagged_common!(Disp2<A, B; T>, "Disp2");

impl<A, T: Real> Disp2<A, A, T> {
    /// `^A_A D`, the identity.
    ///
    /// ```
    /// use rotkit::{frames::Disp2, Displacement2};
    /// rotkit::frame!(A);
    /// assert_eq!(Disp2::<A, A>::identity().into_untagged(), Displacement2::default());
    /// ```
    #[inline]
    #[must_use]
    pub fn identity() -> Self {
        Self::from_untagged(Displacement2::IDENTITY)
    }
}

impl<B, T: Real> Disp2<B, B, T> {
    /// The lecture's coordinate change: this motion written in `B` is written in `A` as
    /// `^A D = ^A_B D ^B D ^B_A D`.
    ///
    /// ```
    /// use rotkit::frames::{Disp2, Point2};
    /// use rotkit::{Displacement2, Vector2};
    /// rotkit::frame!(A, B);
    /// let a_b: Disp2<A, B> = Disp2::from_untagged(Displacement2::from_pose(5.0, 0.0, 0.0)?);
    /// let half_turn: Disp2<B, B> = Disp2::from_untagged(Displacement2::from_pose(0.0, 0.0, std::f64::consts::PI)?);
    /// let in_a: Disp2<A, A> = half_turn.in_frame(a_b);
    /// assert!((in_a * Point2::origin() - Point2::new(10.0, 0.0)).norm() < 1e-14);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn in_frame<A>(self, a_b: Disp2<A, B, T>) -> Disp2<A, A, T> {
        a_b * self * a_b.inverse()
    }
}

impl<A, B, T: Real> Disp2<A, B, T> {
    /// The door in: asserts that `d` maps coordinates in `B` to coordinates in `A`.
    ///
    /// ```
    /// use rotkit::{frames::Disp2, Displacement2};
    /// rotkit::frame!(A, B);
    /// let d: Disp2<A, B> = Disp2::from_untagged(Displacement2::from_pose(1.0, 2.0, 0.5)?);
    /// assert_eq!(d.into_untagged().to_pose(), [1.0, 2.0, 0.5]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_untagged(d: Displacement2<T>) -> Self {
        Self {
            inner: d,
            tag: PhantomData,
        }
    }

    /// The door out: the untagged displacement (the frames are forgotten).
    ///
    /// ```
    /// use rotkit::{frames::Disp2, Displacement2};
    /// rotkit::frame!(A, B);
    /// assert_eq!(Disp2::<A, B>::aligned().into_untagged(), Displacement2::default());
    /// ```
    #[inline]
    #[must_use]
    pub fn into_untagged(self) -> Displacement2<T> {
        self.inner
    }

    /// The displacement of frames that coincide: asserts that `B` is `A` at this instant.
    ///
    /// ```
    /// use rotkit::{frames::Disp2, Displacement2};
    /// rotkit::frame!(A, B);
    /// assert_eq!(Disp2::<A, B>::aligned().into_untagged(), Displacement2::default());
    /// ```
    #[inline]
    #[must_use]
    pub fn aligned() -> Self {
        Self::from_untagged(Displacement2::IDENTITY)
    }

    /// `^B_A D = (^A_B D)^-1`: the tags swap.
    ///
    /// ```
    /// use rotkit::{frames::Disp2, Displacement2};
    /// rotkit::frame!(A, B);
    /// let a_b: Disp2<A, B> = Disp2::from_untagged(Displacement2::from_pose(1.0, 2.0, 0.5)?);
    /// let b_a: Disp2<B, A> = a_b.inverse();
    /// assert!((a_b * b_a).into_untagged().to_pose().iter().all(|e| e.abs() < 1e-15));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Disp2<B, A, T> {
        Disp2::from_untagged(self.inner.inverse())
    }

    /// Fixed-frame composition: the motion `m`, written in `A`, after this one: `m * self`.
    ///
    /// ```
    /// use rotkit::{frames::Disp2, Displacement2};
    /// rotkit::frame!(A, B);
    /// let a_b: Disp2<A, B> = Disp2::from_untagged(Displacement2::from_pose(1.0, 2.0, 0.5)?);
    /// let m: Disp2<A, A> = Disp2::from_untagged(Displacement2::from_pose(0.0, 1.0, 0.0)?);
    /// assert_eq!(a_b.then(m), m * a_b);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn then(self, m: Disp2<A, A, T>) -> Self {
        m * self
    }

    /// Body-frame composition: the motion `m`, written in `B` (an odometry step), after this
    /// one: `self * m`.
    ///
    /// ```
    /// use rotkit::{frames::Disp2, Displacement2};
    /// rotkit::frame!(A, B);
    /// let a_b: Disp2<A, B> = Disp2::from_untagged(Displacement2::from_pose(1.0, 2.0, 0.5)?);
    /// let step: Disp2<B, B> = Disp2::from_untagged(Displacement2::from_pose(0.1, 0.0, 0.0)?);
    /// assert_eq!(a_b.then_local(step), a_b * step);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn then_local(self, m: Disp2<B, B, T>) -> Self {
        self * m
    }

    /// The rotation angle in `(-pi, pi]`.
    ///
    /// ```
    /// use rotkit::{frames::Disp2, Displacement2};
    /// rotkit::frame!(A, B);
    /// let a_b: Disp2<A, B> = Disp2::from_untagged(Displacement2::from_pose(1.0, 2.0, 0.5)?);
    /// assert!((a_b.angle() - 0.5).abs() < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn angle(self) -> T {
        self.inner.angle()
    }

    /// Interpolates between two `A <- B` displacements along the constant-twist motion
    /// ([`Displacement2::interpolate`]); the result is an `A <- B` value.
    ///
    /// ```
    /// use rotkit::{frames::Disp2, Displacement2};
    /// rotkit::frame!(A, B);
    /// let a: Disp2<A, B> = Disp2::aligned();
    /// let b: Disp2<A, B> = Disp2::from_untagged(Displacement2::from_pose(2.0, 0.0, 0.0)?);
    /// assert!((a.interpolate(b, 0.5).into_untagged().to_pose()[0] - 1.0).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn interpolate(self, other: Self, s: T) -> Self {
        Self::from_untagged(self.inner.interpolate(other.inner, s))
    }

    /// A body twist written in `A`: `^A xi = Ad(^A_B D) ^B xi`.
    ///
    /// ```
    /// use rotkit::frames::{Disp2, PlanarTwist};
    /// use rotkit::Displacement2;
    /// rotkit::frame!(A, B);
    /// let a_b: Disp2<A, B> = Disp2::from_untagged(Displacement2::from_pose(0.0, 0.0, std::f64::consts::FRAC_PI_2)?);
    /// let body: PlanarTwist<B> = PlanarTwist::new(1.0, 0.0, 0.0);
    /// let space: PlanarTwist<A> = a_b.transform_twist(body);
    /// assert!((space.into_untagged().to_array()[1] - 1.0).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_twist(self, xi: PlanarTwist<B, T>) -> PlanarTwist<A, T> {
        PlanarTwist::from_untagged(self.inner.transform_twist(xi.into_untagged()))
    }

    /// Moves for `dt` with a constant twist expressed in the space frame `A`:
    /// `exp(^A xi dt) ^A_B D`. A twist in `B` goes to [`Disp2::integrate_body`].
    ///
    /// ```
    /// use rotkit::frames::{Disp2, PlanarTwist};
    /// rotkit::frame!(A, B);
    /// let d = Disp2::<A, B>::aligned().integrate_space(PlanarTwist::new(1.0, 0.0, 0.0), 2.0);
    /// assert!((d.into_untagged().to_pose()[0] - 2.0).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn integrate_space(self, xi: PlanarTwist<A, T>, dt: T) -> Self {
        Self::from_untagged(Displacement2::exp(xi.into_untagged() * dt) * self.inner)
    }

    /// Moves for `dt` with a constant twist expressed in the body frame `B`:
    /// `^A_B D exp(^B xi dt)`.
    ///
    /// ```
    /// use rotkit::frames::{Disp2, PlanarTwist};
    /// rotkit::frame!(A, B);
    /// let d = Disp2::<A, B>::aligned().integrate_body(PlanarTwist::new(1.0, 0.0, 0.0), 2.0);
    /// assert!((d.into_untagged().to_pose()[0] - 2.0).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn integrate_body(self, xi: PlanarTwist<B, T>, dt: T) -> Self {
        Self::from_untagged(self.inner * Displacement2::exp(xi.into_untagged() * dt))
    }
}

impl<A, B, C, T: Real> Mul<Disp2<B, C, T>> for Disp2<A, B, T> {
    type Output = Disp2<A, C, T>;
    /// `^A_C D = ^A_B D ^B_C D`.
    #[inline]
    fn mul(self, rhs: Disp2<B, C, T>) -> Disp2<A, C, T> {
        Disp2::from_untagged(self.inner * rhs.inner)
    }
}

impl<A, B, T: Real> Mul<Point2<B, T>> for Disp2<A, B, T> {
    type Output = Point2<A, T>;
    /// `^A p = R ^B p + t`.
    #[inline]
    fn mul(self, p: Point2<B, T>) -> Point2<A, T> {
        Point2::from_untagged(self.inner.transform_point(p.into_untagged()))
    }
}

impl<A, B, T: Real> Mul<Vec2<B, T>> for Disp2<A, B, T> {
    type Output = Vec2<A, T>;
    /// `^A v = R ^B v`: free vectors only rotate.
    #[inline]
    fn mul(self, v: Vec2<B, T>) -> Vec2<A, T> {
        Vec2::from_untagged(self.inner.transform_vector(v.into_untagged()))
    }
}
