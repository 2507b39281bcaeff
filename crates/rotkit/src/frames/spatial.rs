//! `Disp3<A, B>`: a rigid displacement in space between frames.

use super::{Frame, Point3, Rot, Vec3};
use crate::{Displacement3, Real, UnitQuaternion};
use core::marker::PhantomData;
use core::ops::Mul;

/// The spatial `^A_B T`: the rigid displacement that maps coordinates in frame `B` to
/// coordinates in frame `A`, `^A p = ^A_B T ^B p = ^A_B R ^B p + t` (the pose of `B` in `A`:
/// `B`'s origin is at `t` in `A`, its axes are the columns of `^A_B R`).
///
/// A robot chain reads as the lecture's notation does, subscripts meeting superscripts:
///
/// ```
/// use rotkit::frames::{Disp3, Point3};
/// use rotkit::{Displacement3, UnitQuaternion, UnitVector3, Vector3};
/// rotkit::frame!(World, Base, Wrist, Tool);
/// let z_quarter = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::FRAC_PI_2);
/// let world_base: Disp3<World, Base> =
///     Disp3::from_untagged(Displacement3::new(z_quarter, Vector3::new(1.0, 0.0, 0.0)));
/// let base_wrist: Disp3<Base, Wrist> =
///     Disp3::from_untagged(Displacement3::from_translation(Vector3::new(0.0, 0.0, 0.5)));
/// let wrist_tool: Disp3<Wrist, Tool> =
///     Disp3::from_untagged(Displacement3::from_translation(Vector3::new(0.2, 0.0, 0.0)));
/// let world_tool: Disp3<World, Tool> = world_base * base_wrist * wrist_tool;
/// // The tool's tip, in the world: 0.2 along the base's x, which the quarter turn sends to y.
/// let tip: Point3<World> = world_tool * Point3::<Tool>::origin();
/// assert!((tip.into_untagged() - Vector3::new(1.0, 0.2, 0.5)).norm() < 1e-15);
/// ```
///
/// Frames that do not meet do not compile (`Base <- Wrist` cannot follow `Wrist <- Tool`'s
/// place: the compiler expects `Disp3<Base, _>` and finds `Disp3<Wrist, Tool>`):
///
/// ```compile_fail
/// use rotkit::frames::Disp3;
/// rotkit::frame!(World, Base, Wrist, Tool);
/// let world_base = Disp3::<World, Base>::aligned();
/// let wrist_tool = Disp3::<Wrist, Tool>::aligned();
/// let wrong = world_base * wrist_tool;
/// ```
#[repr(transparent)]
pub struct Disp3<A, B, T = f64> {
    inner: Displacement3<T>,
    tag: PhantomData<fn() -> (A, B)>,
}

impl<A, B, T: Real> Clone for Disp3<A, B, T> {
    #[inline]
    fn clone(&self) -> Self {
        *self
    }
}
impl<A, B, T: Real> Copy for Disp3<A, B, T> {}
impl<A, B, T: Real> PartialEq for Disp3<A, B, T> {
    #[inline]
    fn eq(&self, o: &Self) -> bool {
        self.inner == o.inner
    }
}
impl<A: Frame, B: Frame, T: Real + core::fmt::Debug> core::fmt::Debug for Disp3<A, B, T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "Disp3<{}, {}>({:?})", A::NAME, B::NAME, self.inner)
    }
}

impl<A, T: Real> Disp3<A, A, T> {
    /// `^A_A T`, the identity.
    ///
    /// ```
    /// use rotkit::{frames::Disp3, Displacement3};
    /// rotkit::frame!(A);
    /// assert_eq!(Disp3::<A, A>::identity().into_untagged(), Displacement3::identity());
    /// ```
    #[inline]
    #[must_use]
    pub fn identity() -> Self {
        Self::from_untagged(Displacement3::identity())
    }
}

impl<B, T: Real> Disp3<B, B, T> {
    /// The lecture's coordinate change: this motion written in `B` is written in `A` as
    /// `^A T = ^A_B T ^B T ^B_A T`.
    ///
    /// ```
    /// use rotkit::frames::{Disp3, Point3};
    /// use rotkit::{Displacement3, UnitQuaternion, UnitVector3, Vector3};
    /// rotkit::frame!(A, B);
    /// let a_b: Disp3<A, B> = Disp3::from_untagged(Displacement3::from_translation(Vector3::new(5.0, 0.0, 0.0)));
    /// let half_turn: Disp3<B, B> = Disp3::from_untagged(Displacement3::from_rotation(
    ///     UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::PI),
    /// ));
    /// let in_a: Disp3<A, A> = half_turn.in_frame(a_b);
    /// assert!(((in_a * Point3::origin()).into_untagged() - Vector3::new(10.0, 0.0, 0.0)).norm() < 1e-14);
    /// ```
    #[inline]
    #[must_use]
    pub fn in_frame<A>(self, a_b: Disp3<A, B, T>) -> Disp3<A, A, T> {
        a_b * self * a_b.inverse()
    }
}

impl<A, B, T: Real> Disp3<A, B, T> {
    /// The door in: asserts that `d` maps coordinates in `B` to coordinates in `A`.
    ///
    /// ```
    /// use rotkit::{frames::Disp3, Displacement3, Vector3};
    /// rotkit::frame!(A, B);
    /// let d = Displacement3::from_translation(Vector3::new(1.0, 2.0, 3.0));
    /// assert_eq!(Disp3::<A, B>::from_untagged(d).into_untagged(), d);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_untagged(d: Displacement3<T>) -> Self {
        Self {
            inner: d,
            tag: PhantomData,
        }
    }

    /// The door out: the untagged displacement (the frames are forgotten).
    ///
    /// ```
    /// use rotkit::{frames::Disp3, Displacement3};
    /// rotkit::frame!(A, B);
    /// assert_eq!(Disp3::<A, B>::aligned().into_untagged(), Displacement3::identity());
    /// ```
    #[inline]
    #[must_use]
    pub fn into_untagged(self) -> Displacement3<T> {
        self.inner
    }

    /// The displacement of frames that coincide: asserts that `B` is `A` at this instant.
    ///
    /// ```
    /// use rotkit::{frames::Disp3, Displacement3};
    /// rotkit::frame!(A, B);
    /// assert_eq!(Disp3::<A, B>::aligned().into_untagged(), Displacement3::identity());
    /// ```
    #[inline]
    #[must_use]
    pub fn aligned() -> Self {
        Self::from_untagged(Displacement3::identity())
    }

    /// `^B_A T = (^A_B T)^-1`: the tags swap.
    ///
    /// ```
    /// use rotkit::{frames::Disp3, Displacement3, Vector3};
    /// rotkit::frame!(A, B);
    /// let a_b: Disp3<A, B> = Disp3::from_untagged(Displacement3::from_translation(Vector3::new(1.0, 2.0, 3.0)));
    /// let b_a: Disp3<B, A> = a_b.inverse();
    /// assert_eq!((a_b * b_a).into_untagged(), Displacement3::identity());
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Disp3<B, A, T> {
        Disp3::from_untagged(self.inner.inverse())
    }

    /// Fixed-frame composition: the motion `m`, written in `A`, after this one: `m * self`.
    ///
    /// ```
    /// use rotkit::{frames::Disp3, Displacement3, Vector3};
    /// rotkit::frame!(A, B);
    /// let a_b: Disp3<A, B> = Disp3::from_untagged(Displacement3::from_translation(Vector3::X));
    /// let m: Disp3<A, A> = Disp3::from_untagged(Displacement3::from_translation(Vector3::Y));
    /// assert_eq!(a_b.then(m), m * a_b);
    /// ```
    #[inline]
    #[must_use]
    pub fn then(self, m: Disp3<A, A, T>) -> Self {
        m * self
    }

    /// Body-frame composition: the motion `m`, written in `B`, after this one: `self * m`.
    ///
    /// ```
    /// use rotkit::{frames::Disp3, Displacement3, Vector3};
    /// rotkit::frame!(A, B);
    /// let a_b: Disp3<A, B> = Disp3::from_untagged(Displacement3::from_translation(Vector3::X));
    /// let step: Disp3<B, B> = Disp3::from_untagged(Displacement3::from_translation(Vector3::Z));
    /// assert_eq!(a_b.then_local(step), a_b * step);
    /// ```
    #[inline]
    #[must_use]
    pub fn then_local(self, m: Disp3<B, B, T>) -> Self {
        self * m
    }

    /// The rotation part `^A_B R` (a tagged quaternion).
    ///
    /// ```
    /// use rotkit::{frames::{Disp3, Rot}, Displacement3, UnitQuaternion};
    /// rotkit::frame!(A, B);
    /// let r: Rot<A, B> = Disp3::<A, B>::aligned().rotation();
    /// assert_eq!(r.into_untagged(), UnitQuaternion::identity());
    /// ```
    #[inline]
    #[must_use]
    pub fn rotation(self) -> Rot<A, B, UnitQuaternion<T>> {
        Rot::from_untagged(self.inner.rotation())
    }

    /// The translation: `B`'s origin, written in `A`.
    ///
    /// ```
    /// use rotkit::{frames::{Disp3, Point3}, Displacement3, Vector3};
    /// rotkit::frame!(A, B);
    /// let a_b: Disp3<A, B> = Disp3::from_untagged(Displacement3::from_translation(Vector3::X));
    /// assert_eq!(a_b.origin(), a_b * Point3::<B>::origin());
    /// ```
    #[inline]
    #[must_use]
    pub fn origin(self) -> Point3<A, T> {
        Point3::from_untagged(self.inner.translation())
    }

    /// The rotation angle in `[0, pi]`.
    ///
    /// ```
    /// use rotkit::{frames::Disp3, Displacement3};
    /// rotkit::frame!(A, B);
    /// assert_eq!(Disp3::<A, B>::aligned().angle(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn angle(self) -> T {
        self.inner.angle()
    }
}

impl<A, B, C, T: Real> Mul<Disp3<B, C, T>> for Disp3<A, B, T> {
    type Output = Disp3<A, C, T>;
    /// `^A_C T = ^A_B T ^B_C T`.
    #[inline]
    fn mul(self, rhs: Disp3<B, C, T>) -> Disp3<A, C, T> {
        Disp3::from_untagged(self.inner * rhs.inner)
    }
}

impl<A, B, T: Real> Mul<Point3<B, T>> for Disp3<A, B, T> {
    type Output = Point3<A, T>;
    /// `^A p = R ^B p + t`.
    #[inline]
    fn mul(self, p: Point3<B, T>) -> Point3<A, T> {
        Point3::from_untagged(self.inner.transform_point(p.into_untagged()))
    }
}

impl<A, B, T: Real> Mul<Vec3<B, T>> for Disp3<A, B, T> {
    type Output = Vec3<A, T>;
    /// `^A v = R ^B v`: free vectors only rotate.
    #[inline]
    fn mul(self, v: Vec3<B, T>) -> Vec3<A, T> {
        Vec3::from_untagged(self.inner.transform_vector(v.into_untagged()))
    }
}
