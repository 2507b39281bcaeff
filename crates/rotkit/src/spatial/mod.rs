//! Spatial rotations: one file per representation, and the [`Rotation`] trait that gives them
//! all the same shape.
//!
//! | representation | type | the lecture: good for |
//! |---|---|---|
//! | axis-angle `rot(n, t)` | [`AxisAngle`] | communication, geometrical insight |
//! | rotation vector `t n` | [`RotationVector`] | exponential coordinates, small rotations as vectors |
//! | modified Rodrigues parameters | [`Mrp`] | three numbers without a singularity short of `2 pi` |
//! | rotation matrix | [`RotationMatrix`] | operating on points, composition, analytical insight |
//! | unit quaternion | [`UnitQuaternion`] | composition, analytical insight, sampling |

pub(crate) mod atan;
pub mod axis_angle;
pub mod davenport;
pub mod differential;
pub mod displacement3;
pub mod euler;
pub mod matrix;
pub mod mrp;
pub mod quaternion;
pub mod rotation_vector;
pub mod twist3;

use crate::{Real, Vector3};
pub use axis_angle::AxisAngle;
pub use davenport::DavenportAxes;
pub use displacement3::{Displacement3, Screw};
pub use euler::{
    Axis, EulerAngles, EulerAxes, EulerConvention, Frame, GimbalLock, LockPolicy, Sequence,
    VelocityFrame,
};
pub use matrix::RotationMatrix;
pub use mrp::Mrp;
pub use quaternion::UnitQuaternion;
pub use rotation_vector::RotationVector;
pub use twist3::Twist3;

/// What every spatial rotation representation offers, under the same names (as Sophus and manif
/// do for their groups): identity, inverse, composition, action on points, angle, and the
/// conversions to every other representation.
///
/// Composition (docs/CONVENTIONS.md): `a.compose(b)` is `a * b`, which applies `b` first;
/// `a.then(b)` applies `a` first (the lecture's `{a; b}`).
///
/// ```
/// use rotkit::{AxisAngle, Mrp, Rotation, RotationMatrix, UnitQuaternion, UnitVector3, Vector3};
/// let aa = AxisAngle::new(UnitVector3::z_axis(), 0.5);
/// let p = Vector3::new(1.0, 2.0, 3.0);
/// let by_matrix = aa.to_rotation_matrix().rotate(p);
/// let by_mrp = aa.to_mrp().rotate(p);
/// assert!((by_matrix - by_mrp).norm() < 1e-15);
/// assert!(aa.then(aa.inverse()).angle() < 1e-16);
/// ```
pub trait Rotation<T: Real>: Copy + Sized {
    /// The identity rotation.
    #[must_use]
    fn identity() -> Self;
    /// The rotation of a unit quaternion, in this representation.
    #[must_use]
    fn from_quaternion(q: UnitQuaternion<T>) -> Self;
    /// The unit quaternion of this rotation (not necessarily canonical).
    #[must_use]
    fn to_quaternion(self) -> UnitQuaternion<T>;
    #[doc(alias = "inv")]
    /// The inverse rotation.
    #[must_use]
    fn inverse(self) -> Self;

    /// The rotation matrix.
    #[must_use]
    fn to_rotation_matrix(self) -> RotationMatrix<T> {
        self.to_quaternion().to_rotation_matrix()
    }
    /// Axis and angle (angle in `[0, pi]`, no axis at angle 0).
    #[must_use]
    fn to_axis_angle(self) -> AxisAngle<T> {
        AxisAngle::from_quaternion(self.to_quaternion())
    }
    #[doc(alias("scaled_axis", "to_scaled_axis", "as_rotvec"))]
    /// The rotation vector (`|v| <= pi`).
    #[must_use]
    fn to_rotation_vector(self) -> RotationVector<T> {
        RotationVector::from_quaternion(self.to_quaternion())
    }
    /// The modified Rodrigues parameters (`|p| <= 1`).
    #[must_use]
    fn to_mrp(self) -> Mrp<T> {
        Mrp::from_quaternion(self.to_quaternion())
    }
    /// `self * rhs`: apply `rhs` first, then `self`.
    #[must_use]
    fn compose(self, rhs: Self) -> Self {
        Self::from_quaternion(self.to_quaternion() * rhs.to_quaternion())
    }
    /// `self` first, then `next`, with `next` expressed in the fixed (space) frame:
    /// `next * self` (the lecture's `{self; next}`).
    #[must_use]
    fn then(self, next: Self) -> Self {
        next.compose(self)
    }
    #[doc(alias("then_body", "compose_local"))]
    /// `self` first, then `next`, with `next` expressed in `self`'s body frame: `self * next`
    /// (gyro increments, odometry steps).
    #[must_use]
    fn then_local(self, next: Self) -> Self {
        self.compose(next)
    }
    #[doc(alias("transform_point", "transform_vector"))]
    /// Rotates a point (or free vector).
    #[must_use]
    fn rotate(self, p: Vector3<T>) -> Vector3<T> {
        self.to_quaternion().rotate(p)
    }
    #[doc(alias = "magnitude")]
    /// The rotation angle, in `[0, pi]`.
    #[must_use]
    fn angle(self) -> T {
        self.to_quaternion().angle()
    }
    #[doc(alias = "approx_equal")]
    /// The angle of the rotation taking `self` to `other`, in `[0, pi]`.
    #[must_use]
    fn angle_to(self, other: Self) -> T {
        self.to_quaternion().angle_to(other.to_quaternion())
    }
}

impl<T: Real> Rotation<T> for UnitQuaternion<T> {
    fn identity() -> Self {
        Self::IDENTITY
    }
    fn from_quaternion(q: UnitQuaternion<T>) -> Self {
        q
    }
    fn to_quaternion(self) -> UnitQuaternion<T> {
        self
    }
    fn inverse(self) -> Self {
        UnitQuaternion::inverse(self)
    }
    fn to_rotation_matrix(self) -> RotationMatrix<T> {
        UnitQuaternion::to_rotation_matrix(self)
    }
    fn compose(self, rhs: Self) -> Self {
        self * rhs
    }
}

impl<T: Real> Rotation<T> for RotationMatrix<T> {
    fn identity() -> Self {
        RotationMatrix::identity()
    }
    fn from_quaternion(q: UnitQuaternion<T>) -> Self {
        q.to_rotation_matrix()
    }
    fn to_quaternion(self) -> UnitQuaternion<T> {
        UnitQuaternion::from_rotation_matrix(self)
    }
    fn inverse(self) -> Self {
        RotationMatrix::inverse(self)
    }
    fn to_rotation_matrix(self) -> RotationMatrix<T> {
        self
    }
    fn compose(self, rhs: Self) -> Self {
        self * rhs
    }
    fn rotate(self, p: Vector3<T>) -> Vector3<T> {
        RotationMatrix::rotate(self, p)
    }
}

impl<T: Real> Rotation<T> for AxisAngle<T> {
    fn identity() -> Self {
        AxisAngle::identity()
    }
    fn from_quaternion(q: UnitQuaternion<T>) -> Self {
        AxisAngle::from_quaternion(q)
    }
    fn to_quaternion(self) -> UnitQuaternion<T> {
        AxisAngle::to_quaternion(self)
    }
    fn inverse(self) -> Self {
        AxisAngle::inverse(self)
    }
    fn to_rotation_matrix(self) -> RotationMatrix<T> {
        AxisAngle::to_rotation_matrix(self)
    }
    fn to_rotation_vector(self) -> RotationVector<T> {
        // Direct, but wrapped into |v| <= pi like every other conversion.
        RotationVector::from_quaternion(AxisAngle::to_quaternion(self))
    }
    fn rotate(self, p: Vector3<T>) -> Vector3<T> {
        AxisAngle::rotate(self, p)
    }
}

impl<T: Real> Rotation<T> for RotationVector<T> {
    fn identity() -> Self {
        RotationVector::identity()
    }
    fn from_quaternion(q: UnitQuaternion<T>) -> Self {
        RotationVector::from_quaternion(q)
    }
    fn to_quaternion(self) -> UnitQuaternion<T> {
        RotationVector::to_quaternion(self)
    }
    fn inverse(self) -> Self {
        RotationVector::inverse(self)
    }
    fn compose(self, rhs: Self) -> Self {
        RotationVector::compose(self, rhs)
    }
    // Straight from the half-angle (|v| to twice the working precision): through a rounded
    // quaternion or a rounded angle the errors would add up past 4 eps.
    fn to_rotation_matrix(self) -> RotationMatrix<T> {
        let (n, sh, ch) = self.half_angle();
        axis_angle::rodrigues_matrix(n, sh, ch)
    }
    fn rotate(self, p: Vector3<T>) -> Vector3<T> {
        let (n, sh, ch) = self.half_angle();
        axis_angle::rodrigues_rotate(n, sh, ch, p)
    }
}

impl<T: Real> Rotation<T> for Mrp<T> {
    fn identity() -> Self {
        Mrp::identity()
    }
    fn from_quaternion(q: UnitQuaternion<T>) -> Self {
        Mrp::from_quaternion(q)
    }
    fn to_quaternion(self) -> UnitQuaternion<T> {
        Mrp::to_quaternion(self)
    }
    fn inverse(self) -> Self {
        Mrp::inverse(self)
    }
    fn compose(self, rhs: Self) -> Self {
        Mrp::compose(self, rhs)
    }
    // Directly (through a rounded quaternion the errors add up past 4 eps).
    fn to_rotation_matrix(self) -> RotationMatrix<T> {
        self.rotation_matrix_direct()
            .unwrap_or_else(|| Mrp::to_quaternion(self).to_rotation_matrix())
    }
    fn rotate(self, p: Vector3<T>) -> Vector3<T> {
        let (n, sh, ch) = self.half_angle();
        axis_angle::rodrigues_rotate(n, sh, ch, p)
    }
}

// Every ordered pair of representations converts with `From`, through the trait's best path.
macro_rules! convert {
    ($from:ident => $($to:ident),+) => {$(
        impl<T: Real> From<$from<T>> for $to<T> {
            #[inline]
            fn from(r: $from<T>) -> Self {
                convert!(@one r, $to)
            }
        }
    )+};
    (@one $r:ident, RotationMatrix) => { Rotation::to_rotation_matrix($r) };
    (@one $r:ident, UnitQuaternion) => { Rotation::to_quaternion($r) };
    (@one $r:ident, AxisAngle) => { Rotation::to_axis_angle($r) };
    (@one $r:ident, RotationVector) => { Rotation::to_rotation_vector($r) };
    (@one $r:ident, Mrp) => { Rotation::to_mrp($r) };
}
convert!(UnitQuaternion => RotationMatrix, AxisAngle, RotationVector, Mrp);
convert!(RotationMatrix => UnitQuaternion, AxisAngle, RotationVector, Mrp);
convert!(AxisAngle => UnitQuaternion, RotationMatrix, RotationVector, Mrp);
convert!(RotationVector => UnitQuaternion, RotationMatrix, AxisAngle, Mrp);
convert!(Mrp => UnitQuaternion, RotationMatrix, AxisAngle, RotationVector);
