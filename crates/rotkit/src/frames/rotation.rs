//! `Rot<A, B, R>`: the lecture's `^A_B R` in any representation.

use super::{AngVel, Point3, Vec3, tagged_common};
use crate::spatial::Rotation;
#[cfg(feature = "alloc")]
use crate::uses::motion::integrate_constant;
use crate::{AxisAngle, Mrp, Real, RotationMatrix, RotationVector, UnitQuaternion};
use core::marker::PhantomData;
use core::ops::Mul;

/// A rotation representation a [`Rot`] can wrap: every type implementing [`Rotation`], with
/// its scalar named.
///
/// ```
/// use rotkit::frames::Repr;
/// fn scalar_of<R: Repr>() -> &'static str { core::any::type_name::<R::Scalar>() }
/// assert_eq!(scalar_of::<rotkit::RotationMatrix<f32>>(), "f32");
/// ```
pub trait Repr: Rotation<<Self as Repr>::Scalar> {
    /// The scalar type (f64 or f32).
    type Scalar: Real;
}

macro_rules! repr {
    ($($t:ident),+) => {$(
        impl<T: Real> Repr for $t<T> {
            type Scalar = T;
        }
    )+};
}
repr!(
    UnitQuaternion,
    RotationMatrix,
    AxisAngle,
    RotationVector,
    Mrp
);

/// The lecture's `^A_B R`: a rotation that maps coordinates in frame `B` to coordinates in
/// frame `A`, `^A x = ^A_B R ^B x` (equivalently, it rotates frame `A` onto frame `B`). `R` is
/// the representation, any [`Repr`] (default [`UnitQuaternion`]); the frames are
/// [`Frame`](super::Frame) markers and cost nothing.
///
/// ```
/// use rotkit::frames::{Point3, Rot};
/// use rotkit::{UnitQuaternion, UnitVector3};
/// rotkit::frame!(World, Body);
/// let world_body: Rot<World, Body> =
///     Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.5));
/// let p: Point3<World> = world_body * Point3::<Body>::new(1.0, 0.0, 0.0);
/// assert!((p.into_untagged().y - 0.5f64.sin()).abs() < 1e-16);
/// ```
#[repr(transparent)]
pub struct Rot<A, B, R = UnitQuaternion<f64>> {
    pub(super) inner: R,
    pub(super) tag: PhantomData<fn() -> (A, B)>,
}

tagged_common!(Rot<A, B; R>, "Rot");

impl<A, B, R> Rot<A, B, R> {
    /// The door in: asserts that the untagged `r` maps coordinates in `B` to coordinates in
    /// `A`.
    ///
    /// ```
    /// use rotkit::{frames::Rot, UnitQuaternion};
    /// rotkit::frame!(A, B);
    /// let r: Rot<A, B> = Rot::from_untagged(UnitQuaternion::identity());
    /// assert_eq!(r.into_untagged(), UnitQuaternion::identity());
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_untagged(r: R) -> Self {
        Self {
            inner: r,
            tag: PhantomData,
        }
    }

    /// The door out: the untagged rotation (the frames are forgotten).
    ///
    /// ```
    /// use rotkit::{frames::Rot, RotationMatrix};
    /// rotkit::frame!(A, B);
    /// let r: Rot<A, B, RotationMatrix> = Rot::from_untagged(RotationMatrix::identity());
    /// assert_eq!(r.into_untagged(), RotationMatrix::identity());
    /// ```
    #[inline]
    #[must_use]
    pub fn into_untagged(self) -> R {
        self.inner
    }
}

impl<A, R: Repr> Rot<A, A, R> {
    /// `^A_A R`, the identity.
    ///
    /// ```
    /// use rotkit::{frames::Rot, UnitQuaternion};
    /// rotkit::frame!(A);
    /// assert_eq!(Rot::<A, A>::identity().into_untagged(), UnitQuaternion::identity());
    /// ```
    #[inline]
    #[must_use]
    pub fn identity() -> Self {
        Self::from_untagged(R::identity())
    }
}

impl<B, R: Repr> Rot<B, B, R> {
    /// The lecture's coordinate change of a rotation: this motion written in `B`, `^B R`, is
    /// written in `A` as `^A R = ^A_B R ^B R ^B_A R`.
    ///
    /// ```
    /// use rotkit::frames::{Point3, Rot};
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// rotkit::frame!(A, B);
    /// let a_b: Rot<A, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 0.4));
    /// let in_b: Rot<B, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.9));
    /// let in_a: Rot<A, A> = in_b.in_frame(a_b);
    /// // Moving a point in B and then writing it in A is moving it in A.
    /// let p: Point3<B> = Point3::new(1.0, 2.0, 3.0);
    /// assert!((in_a * (a_b * p) - a_b * (in_b * p)).norm() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn in_frame<A>(self, a_b: Rot<A, B, R>) -> Rot<A, A, R> {
        a_b * self * a_b.inverse()
    }
}

impl<A, B, R: Repr> Rot<A, B, R> {
    /// The rotation of frames that coincide: asserts that `B` is `A` at this instant (the
    /// start of an integration, say). Use [`Rot::identity`] for `A <- A`.
    ///
    /// ```
    /// use rotkit::{frames::Rot, UnitQuaternion};
    /// rotkit::frame!(Space, Body);
    /// assert_eq!(Rot::<Space, Body>::aligned().into_untagged(), UnitQuaternion::identity());
    /// ```
    #[inline]
    #[must_use]
    pub fn aligned() -> Self {
        Self::from_untagged(R::identity())
    }

    /// `^B_A R = (^A_B R)^-1`: the tags swap.
    ///
    /// ```
    /// use rotkit::{frames::Rot, UnitQuaternion, UnitVector3};
    /// rotkit::frame!(A, B);
    /// let a_b: Rot<A, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.3));
    /// let b_a: Rot<B, A> = a_b.inverse();
    /// assert!((a_b * b_a).angle() < 1e-16);
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Rot<B, A, R> {
        Rot::from_untagged(self.inner.inverse())
    }

    /// Fixed-frame composition: the motion `m`, written in `A`, after this one:
    /// `m * self` (the untagged [`Rotation::then`]).
    ///
    /// ```
    /// use rotkit::{frames::Rot, UnitQuaternion, UnitVector3};
    /// rotkit::frame!(A, B);
    /// let a_b: Rot<A, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.3));
    /// let m: Rot<A, A> = Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.2));
    /// assert_eq!(a_b.then(m), m * a_b);
    /// ```
    #[inline]
    #[must_use]
    pub fn then(self, m: Rot<A, A, R>) -> Self {
        m * self
    }

    /// Body-frame composition: the motion `m`, written in `B`, after this one: `self * m`
    /// (the untagged [`Rotation::then_local`]).
    ///
    /// ```
    /// use rotkit::{frames::Rot, UnitQuaternion, UnitVector3};
    /// rotkit::frame!(A, B);
    /// let a_b: Rot<A, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.3));
    /// let m: Rot<B, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.2));
    /// assert_eq!(a_b.then_local(m), a_b * m);
    /// ```
    #[inline]
    #[must_use]
    pub fn then_local(self, m: Rot<B, B, R>) -> Self {
        self * m
    }

    /// The rotation angle in `[0, pi]`.
    ///
    /// ```
    /// use rotkit::{frames::Rot, UnitQuaternion, UnitVector3};
    /// rotkit::frame!(A, B);
    /// let a_b: Rot<A, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.3));
    /// assert!((a_b.angle() - 0.3).abs() < 1e-16);
    /// ```
    #[inline]
    #[must_use]
    pub fn angle(self) -> R::Scalar {
        self.inner.angle()
    }

    /// The angle of the rotation between two `A <- B` values (how far apart two estimates of
    /// the same frame pair are).
    ///
    /// ```
    /// use rotkit::{frames::Rot, UnitQuaternion, UnitVector3};
    /// rotkit::frame!(A, B);
    /// let a: Rot<A, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.3));
    /// let b: Rot<A, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.5));
    /// assert!((a.angle_to(b) - 0.2).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn angle_to(self, other: Self) -> R::Scalar {
        self.inner.angle_to(other.inner)
    }

    /// The same `A <- B` rotation in another representation.
    ///
    /// ```
    /// use rotkit::{frames::Rot, RotationMatrix, UnitQuaternion, UnitVector3};
    /// rotkit::frame!(A, B);
    /// let q: Rot<A, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.3));
    /// let m: Rot<A, B, RotationMatrix> = q.to_repr();
    /// assert!(m.to_repr::<UnitQuaternion>().angle_to(q) < 1e-16);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_repr<R2: Repr<Scalar = R::Scalar>>(self) -> Rot<A, B, R2> {
        Rot::from_untagged(R2::from_quaternion(self.inner.to_quaternion()))
    }

    #[cfg(feature = "alloc")]
    /// Spherical linear interpolation between two `A <- B` values (through the quaternion):
    /// `t = 0` gives `self`, `t = 1` gives `other`; the result is an `A <- B` value. Feature
    /// `alloc`, as the untagged [`UnitQuaternion::slerp`].
    ///
    /// ```
    /// use rotkit::{frames::Rot, UnitQuaternion, UnitVector3};
    /// rotkit::frame!(A, B);
    /// let z = UnitVector3::z_axis();
    /// let a: Rot<A, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(z, 0.2));
    /// let b: Rot<A, B> = Rot::from_untagged(UnitQuaternion::from_axis_angle(z, 0.6));
    /// let mid: Rot<A, B> = a.slerp(b, 0.5);
    /// assert!((mid.angle() - 0.4).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn slerp(self, other: Self, t: R::Scalar) -> Self {
        let q = self
            .inner
            .to_quaternion()
            .slerp(other.inner.to_quaternion(), t);
        Self::from_untagged(R::from_quaternion(q))
    }

    #[cfg(feature = "alloc")]
    /// Integrates a constant angular velocity expressed in the space frame `A` over `dt`:
    /// `exp(^A w dt) ^A_B R` ([`integrate_constant`] with `VelocityFrame::Space`). A rate
    /// expressed in `B` (a gyro's) goes to [`Rot::integrate_body`]; passing it here does not
    /// compile. Feature `alloc`, as [`integrate_constant`].
    ///
    /// ```
    /// use rotkit::frames::{AngVel, Rot};
    /// rotkit::frame!(Space, Body);
    /// let r = Rot::<Space, Body>::aligned().integrate_space(AngVel::new(0.0, 0.0, 1.0), 0.25);
    /// assert!((r.angle() - 0.25).abs() < 1e-16);
    /// ```
    #[inline]
    #[must_use]
    pub fn integrate_space(self, w: AngVel<A, R::Scalar>, dt: R::Scalar) -> Self {
        let q = integrate_constant(
            self.inner.to_quaternion(),
            w.into_untagged().0,
            dt,
            crate::VelocityFrame::Space,
        );
        Self::from_untagged(R::from_quaternion(q))
    }

    #[cfg(feature = "alloc")]
    /// Integrates a constant angular velocity expressed in the body frame `B` over `dt`:
    /// `^A_B R exp(^B w dt)` ([`integrate_constant`] with `VelocityFrame::Body`). Feature `alloc`.
    ///
    /// ```
    /// use rotkit::frames::{AngVel, Rot};
    /// rotkit::frame!(Space, Body);
    /// let r = Rot::<Space, Body>::aligned().integrate_body(AngVel::new(0.0, 0.0, 1.0), 0.25);
    /// assert!((r.angle() - 0.25).abs() < 1e-16);
    /// ```
    #[inline]
    #[must_use]
    pub fn integrate_body(self, w: AngVel<B, R::Scalar>, dt: R::Scalar) -> Self {
        let q = integrate_constant(
            self.inner.to_quaternion(),
            w.into_untagged().0,
            dt,
            crate::VelocityFrame::Body,
        );
        Self::from_untagged(R::from_quaternion(q))
    }
}

impl<A, B, C, R: Repr> Mul<Rot<B, C, R>> for Rot<A, B, R> {
    type Output = Rot<A, C, R>;
    /// `^A_C R = ^A_B R ^B_C R`.
    #[inline]
    fn mul(self, rhs: Rot<B, C, R>) -> Rot<A, C, R> {
        Rot::from_untagged(self.inner.compose(rhs.inner))
    }
}

impl<A, B, R: Repr> Mul<Point3<B, R::Scalar>> for Rot<A, B, R> {
    type Output = Point3<A, R::Scalar>;
    /// `^A p = ^A_B R ^B p`.
    #[inline]
    fn mul(self, p: Point3<B, R::Scalar>) -> Point3<A, R::Scalar> {
        Point3::from_untagged(self.inner.rotate(p.into_untagged()))
    }
}

impl<A, B, R: Repr> Mul<Vec3<B, R::Scalar>> for Rot<A, B, R> {
    type Output = Vec3<A, R::Scalar>;
    /// `^A v = ^A_B R ^B v`.
    #[inline]
    fn mul(self, v: Vec3<B, R::Scalar>) -> Vec3<A, R::Scalar> {
        Vec3::from_untagged(self.inner.rotate(v.into_untagged()))
    }
}

impl<A, B, R: Repr> Mul<AngVel<B, R::Scalar>> for Rot<A, B, R> {
    type Output = AngVel<A, R::Scalar>;
    /// `^A w = ^A_B R ^B w`: the same angular velocity expressed in `A`.
    #[inline]
    fn mul(self, w: AngVel<B, R::Scalar>) -> AngVel<A, R::Scalar> {
        AngVel::from_untagged(crate::AngularVelocity(
            self.inner.rotate(w.into_untagged().0),
        ))
    }
}
