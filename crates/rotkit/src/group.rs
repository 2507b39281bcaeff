//! One Lie-group interface for the rotation and displacement groups, in the manner of Sophus
//! and manif, and the uses written once over it.
//!
//! [`LieGroup`] names the operations every group has (identity, compose, inverse, act on points,
//! exp and log, adjoint, the Jacobians of exp and their inverses); it is implemented by calling
//! each type's own methods:
//!
//! | group | type | tangent ([`LieGroup::Tangent`]) | points | adjoint, Jacobians |
//! |---|---|---|---|---|
//! | SO(3) | [`UnitQuaternion`] | [`Vector3`] (rotation vector) | [`Vector3`] | [`Matrix3`] |
//! | SO(2) | [`Rotation2`] | `T` (the angle) | [`Vector2`] | `T` (all 1) |
//! | SE(2) | [`Displacement2`] | [`Twist2`] `(vx, vy, omega)` | [`Vector2`] | [`Matrix3`] on `(vx, vy, omega)` |
//! | SE(3) | [`Displacement3`](crate::Displacement3) | [`Twist3`](crate::Twist3) `(w, v)` | [`Vector3`] | `[[T; 6]; 6]` by rows on `(w, v)` ([`rigid::group`](crate::rigid::group)) |
//!
//! Conventions (docs/CONVENTIONS.md): `a.compose(b)` is `a * b` and applies `b` first;
//! `exp(v + dv) = exp(v) exp(J_r(v) dv) = exp(J_l(v) dv) exp(v)` to first order;
//! `g exp(v) g^-1 = exp(Ad_g v)`. These are the definitions of J. Sola, J. Deray and
//! D. Atchuthan, "A micro Lie theory for state estimation in robotics" (2018), whose tangent order
//! `(rho, theta)` for SE(2) is [`Twist2`]'s `(vx, vy, omega)`.
//!
//! ## The uses, once for every group
//!
//! | use | generic (this module) | SO(3) | SO(2) | SE(2) | SE(3) |
//! |---|---|---|---|---|---|
//! | interpolate, `a exp(t log(a^-1 b))` | [`interpolate`] | [`UnitQuaternion::slerp`] | [`Rotation2::slerp`] | [`Displacement2::interpolate`] | [`rigid::interpolate::sclerp`](crate::rigid::interpolate::sclerp) |
//! | weighted mean, `sum w_i log(m^-1 g_i) = 0` | [`geodesic_mean`] | [`uses::average::geodesic_mean`](crate::uses::average::geodesic_mean) | [`planar::mean::intrinsic_mean`](crate::planar::mean::intrinsic_mean) | [`planar::mean::group_mean`](crate::planar::mean::group_mean) | [`rigid::mean::bi_invariant_mean`](crate::rigid::mean::bi_invariant_mean) |
//! | velocity over one interval | [`velocity`] | [`so3::velocity`] | [`so2::velocity`] | [`planar::calculus::velocity`](crate::planar::calculus::velocity) | [`rigid::calculus::velocity`](crate::rigid::calculus::velocity) |
//! | velocity at every timed sample | [`differentiate`] | [`so3::differentiate`] (and the higher-order [`uses::motion::angular_velocity_from_samples`](crate::uses::motion::angular_velocity_from_samples)) | [`so2::differentiate`] | [`planar::calculus::differentiate`](crate::planar::calculus::differentiate) | [`rigid::calculus::differentiate`](crate::rigid::calculus::differentiate) (and the higher-order [`rigid::calculus::twist_from_samples`](crate::rigid::calculus::twist_from_samples)) |
//! | move with a constant velocity | [`integrate`] | [`uses::motion::integrate_constant`](crate::uses::motion::integrate_constant) | [`so2::integrate`] | [`planar::calculus::integrate`](crate::planar::calculus::integrate) | [`rigid::calculus::integrate`](crate::rigid::calculus::integrate) |
//! | piecewise-constant velocities | [`integrate_steps`] | [`so3::integrate_steps`] | [`so2::integrate_steps`] | [`planar::calculus::integrate_steps`](crate::planar::calculus::integrate_steps) | [`rigid::calculus::integrate_steps`](crate::rigid::calculus::integrate_steps) |
//! | Jacobians of exp | [`LieGroup::right_jacobian`], ... | [`uses::calculus`](crate::uses::calculus) | 1 | [`se2::right_jacobian`], ... | [`Twist3::right_jacobian`](crate::Twist3::right_jacobian), ... |
//!
//! The modules [`so3`], [`so2`], [`se2`] and [`se3`] hold each group's entry points under the same
//! names (`geodesic_mean` and its alias `group_mean`, `interpolate`, `velocity`,
//! `differentiate`, `integrate`, `integrate_steps`, the Jacobians), each a thin call of the
//! function in the table. Smoothing differs on purpose: [`uses::smooth`](crate::uses::smooth)
//! fits local polynomials in the tangent space (and gives rates), while
//! [`planar::mean::smooth`](crate::planar::mean::smooth) is a moving group mean.
//!
//! Weights (of the means) are optional (`None` is equal weights) and must be finite and
//! non-negative with a positive total; sample times must be finite and strictly increasing.
//!
//! With both [`Rotation`](crate::Rotation) and [`LieGroup`] in scope, the methods they share
//! (`compose`, `identity`) are ambiguous for [`UnitQuaternion`]; they mean the same, so write
//! `LieGroup::compose(a, b)` (or `a * b`). `LieGroup` is not in the prelude for this reason.
//!
//! ```
//! use rotkit::group::{geodesic_mean, interpolate, LieGroup};
//! use rotkit::{Displacement2, UnitQuaternion, UnitVector3};
//! // The same call for rotations and for displacements.
//! let z = UnitVector3::z_axis();
//! let qs = [0.1, 0.2, 0.6].map(|a| UnitQuaternion::from_axis_angle(z, a));
//! assert!(geodesic_mean(&qs, None)?.angle_to(UnitQuaternion::from_axis_angle(z, 0.3)) < 1e-15);
//! let ds: [Displacement2; 2] = [(0.0, 0.0, 0.1), (2.0, 0.0, 0.5)].map(|(x, y, t)| Displacement2::from_pose_unchecked(x, y, t));
//! let mid = interpolate(ds[0], ds[1], 0.5);
//! assert!((mid.angle() - 0.3).abs() < 1e-15);
//! // exp and log are each other's inverse, for every group.
//! let v = LieGroup::log(ds[1]);
//! assert!((Displacement2::exp(v).to_pose()[0] - 2.0).abs() < 1e-15);
//! # Ok::<(), rotkit::Error>(())
//! ```

use crate::uses::calculus::{coef_a, coef_b, coef_g};
use crate::{
    Displacement2, Error, Matrix3, Real, Result, Rotation2, Twist2, UnitQuaternion, Vector2,
    Vector3, VelocityFrame,
};
use core::ops::{Add, Mul, Neg, Sub};

/// The coordinates of a tangent vector (an element of the Lie algebra): they add, subtract and
/// scale. Implemented by [`Vector3`] (so(3)), [`Twist2`] (se(2)) and the scalars (so(2)).
///
/// ```
/// use rotkit::{group::Tangent, Twist2};
/// assert_eq!(<Twist2 as Tangent<f64>>::DIM, 3);
/// assert_eq!(Tangent::norm(Twist2::new(3.0, 0.0, 4.0)), 5.0);
/// ```
pub trait Tangent<T: Real>:
    Copy + Add<Output = Self> + Sub<Output = Self> + Neg<Output = Self> + Mul<T, Output = Self>
{
    /// The number of coordinates (the group's degrees of freedom).
    const DIM: usize;
    /// The zero vector.
    #[must_use]
    fn zero() -> Self;
    /// The Euclidean norm of the coordinates.
    #[must_use]
    fn norm(self) -> T;
    /// `self / s` (divided, not multiplied by `1 / s`, which overflows for tiny `s`).
    #[must_use]
    fn div_scalar(self, s: T) -> Self;
    /// True unless a coordinate is infinite or NaN.
    #[must_use]
    fn is_finite(self) -> bool;
}

impl<T: Real> Tangent<T> for T {
    const DIM: usize = 1;
    fn zero() -> Self {
        T::ZERO
    }
    fn norm(self) -> T {
        self.abs()
    }
    fn div_scalar(self, s: T) -> Self {
        self / s
    }
    fn is_finite(self) -> bool {
        Real::is_finite(self)
    }
}

impl<T: Real> Tangent<T> for Vector3<T> {
    const DIM: usize = 3;
    fn zero() -> Self {
        Vector3::ZERO
    }
    fn norm(self) -> T {
        Vector3::norm(self)
    }
    fn div_scalar(self, s: T) -> Self {
        self / s
    }
    fn is_finite(self) -> bool {
        Vector3::is_finite(self)
    }
}

impl<T: Real> Tangent<T> for Twist2<T> {
    const DIM: usize = 3;
    fn zero() -> Self {
        Twist2::ZERO
    }
    fn norm(self) -> T {
        Vector3::new(self.vx, self.vy, self.omega).norm()
    }
    fn div_scalar(self, s: T) -> Self {
        Twist2::new(self.vx / s, self.vy / s, self.omega / s)
    }
    fn is_finite(self) -> bool {
        Twist2::is_finite(self)
    }
}

/// A linear map of tangent vectors: the adjoint and the Jacobians. [`Matrix3`] on [`Vector3`]
/// and on [`Twist2`] (as the column `(vx, vy, omega)`), a scalar on scalars.
///
/// ```
/// use rotkit::{group::TangentMap, Matrix3, Twist2};
/// let m = Matrix3::from_rows([[1.0, 0.0, 2.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
/// assert_eq!(m.apply(Twist2::new(0.0, 0.0, 1.0)), Twist2::new(2.0, 0.0, 1.0));
/// ```
pub trait TangentMap<T: Real, V>: Copy {
    /// The identity map.
    #[must_use]
    fn identity() -> Self;
    /// The map applied to `v`.
    #[must_use]
    fn apply(self, v: V) -> V;
    /// The composite map `self rhs` (apply `rhs` first).
    #[must_use]
    fn product(self, rhs: Self) -> Self;
    /// The largest absolute difference of the entries of two maps.
    #[must_use]
    fn max_abs_diff(self, other: Self) -> T;
}

impl<T: Real> TangentMap<T, T> for T {
    fn identity() -> Self {
        T::ONE
    }
    fn apply(self, v: T) -> T {
        self * v
    }
    fn product(self, rhs: Self) -> Self {
        self * rhs
    }
    fn max_abs_diff(self, other: Self) -> T {
        (self - other).abs()
    }
}

impl<T: Real> TangentMap<T, Vector3<T>> for Matrix3<T> {
    fn identity() -> Self {
        Matrix3::IDENTITY
    }
    fn apply(self, v: Vector3<T>) -> Vector3<T> {
        self * v
    }
    fn product(self, rhs: Self) -> Self {
        self * rhs
    }
    fn max_abs_diff(self, other: Self) -> T {
        (self - other).max_abs()
    }
}

impl<T: Real> TangentMap<T, Twist2<T>> for Matrix3<T> {
    fn identity() -> Self {
        Matrix3::IDENTITY
    }
    fn apply(self, v: Twist2<T>) -> Twist2<T> {
        let w = self * Vector3::new(v.vx, v.vy, v.omega);
        Twist2::new(w.x, w.y, w.z)
    }
    fn product(self, rhs: Self) -> Self {
        self * rhs
    }
    fn max_abs_diff(self, other: Self) -> T {
        (self - other).max_abs()
    }
}

/// A matrix Lie group, with the operations of Sophus and manif under their names.
///
/// Implemented for [`UnitQuaternion`] (SO(3)), [`Rotation2`] (SO(2)), [`Displacement2`]
/// (SE(2)) and [`Displacement3`](crate::Displacement3) (SE(3), in [`rigid::group`](crate::rigid::group)); see the [module notes](self) for the conventions and the uses written over it.
///
/// ```
/// use rotkit::group::{LieGroup, TangentMap};
/// use rotkit::{Displacement2, Twist2};
/// let g = Displacement2::from_pose_unchecked(1.0, -2.0, 0.7);
/// let v = Twist2::new(0.3, 0.1, -0.2);
/// // The adjoint: g exp(v) g^-1 = exp(Ad_g v).
/// let lhs = LieGroup::compose(LieGroup::compose(g, Displacement2::exp(v)), LieGroup::inverse(g));
/// let rhs = <Displacement2 as LieGroup<f64>>::exp(LieGroup::adjoint(g).apply(v));
/// assert!(lhs.to_pose().iter().zip(rhs.to_pose()).all(|(a, b)| (a - b).abs() < 1e-15));
/// ```
pub trait LieGroup<T: Real>: Copy + Sized {
    /// The tangent space (Lie algebra) coordinates: the argument of [`exp`](Self::exp).
    type Tangent: Tangent<T>;
    /// What the group acts on (points of the space).
    type Point: Copy;
    /// The matrix of a linear map of tangent vectors ([`adjoint`](Self::adjoint), Jacobians).
    type Matrix: TangentMap<T, Self::Tangent>;

    /// The identity element.
    #[must_use]
    fn identity() -> Self;
    /// `self * rhs`: apply `rhs` first.
    #[must_use]
    fn compose(self, rhs: Self) -> Self;
    /// The inverse element.
    #[must_use]
    fn inverse(self) -> Self;
    /// The action on a point (rotate, or rotate and translate).
    #[must_use]
    fn act(self, p: Self::Point) -> Self::Point;
    /// The exponential map.
    #[must_use]
    fn exp(v: Self::Tangent) -> Self;
    /// The logarithm, the inverse of [`exp`](Self::exp) with the rotation angle in `[-pi, pi]`.
    #[must_use]
    fn log(self) -> Self::Tangent;
    /// The adjoint, `self exp(v) self^-1 = exp(Ad v)`.
    #[must_use]
    fn adjoint(self) -> Self::Matrix;
    /// The right Jacobian of exp: `exp(v + dv) = exp(v) exp(J_r(v) dv)` to first order.
    #[must_use]
    fn right_jacobian(v: Self::Tangent) -> Self::Matrix;
    /// The left Jacobian of exp: `exp(v + dv) = exp(J_l(v) dv) exp(v)` to first order.
    #[must_use]
    fn left_jacobian(v: Self::Tangent) -> Self::Matrix;
    /// The inverse of the right Jacobian (for rotation angles below `2 pi`).
    #[must_use]
    fn right_jacobian_inverse(v: Self::Tangent) -> Self::Matrix;
    /// The inverse of the left Jacobian (for rotation angles below `2 pi`).
    #[must_use]
    fn left_jacobian_inverse(v: Self::Tangent) -> Self::Matrix;
    /// True unless a number is infinite or NaN.
    #[must_use]
    fn is_finite(self) -> bool;

    /// `exp(s v)`, finite for every finite `v` and `s`, also where `s v` overflows (then as
    /// the group's integrator takes it: the angle as the largest finite number).
    #[must_use]
    fn exp_scaled(v: Self::Tangent, s: T) -> Self {
        Self::exp(v * s)
    }
    /// Back onto the group after many products (a unit quaternion renormalised); the
    /// identity map for the types whose products stay on the group.
    #[must_use]
    fn renormalize(self) -> Self {
        self
    }
    /// `self^-1 other`: the element that takes `self` to `other` in the body frame.
    #[must_use]
    fn between(self, other: Self) -> Self {
        self.inverse().compose(other)
    }
    /// `self exp(v)`: a step `v` in the body frame (Sola et al.'s right plus).
    #[must_use]
    fn boxplus(self, v: Self::Tangent) -> Self {
        self.compose(Self::exp(v))
    }
    /// `log(other^-1 self)` (Sola et al.'s right minus): `other.boxplus(self.boxminus(other))`
    /// is `self`.
    #[must_use]
    fn boxminus(self, other: Self) -> Self::Tangent {
        other.between(self).log()
    }
}

impl<T: Real> LieGroup<T> for UnitQuaternion<T> {
    type Tangent = Vector3<T>;
    type Point = Vector3<T>;
    type Matrix = Matrix3<T>;
    fn identity() -> Self {
        UnitQuaternion::IDENTITY
    }
    fn compose(self, rhs: Self) -> Self {
        self * rhs
    }
    fn inverse(self) -> Self {
        UnitQuaternion::inverse(self)
    }
    fn act(self, p: Vector3<T>) -> Vector3<T> {
        UnitQuaternion::rotate(self, p)
    }
    fn exp(v: Vector3<T>) -> Self {
        UnitQuaternion::exp(v)
    }
    fn log(self) -> Vector3<T> {
        UnitQuaternion::log(self)
    }
    fn adjoint(self) -> Matrix3<T> {
        UnitQuaternion::adjoint(self)
    }
    fn right_jacobian(v: Vector3<T>) -> Matrix3<T> {
        crate::uses::calculus::right_jacobian(v)
    }
    fn left_jacobian(v: Vector3<T>) -> Matrix3<T> {
        crate::uses::calculus::left_jacobian(v)
    }
    fn right_jacobian_inverse(v: Vector3<T>) -> Matrix3<T> {
        crate::uses::calculus::right_jacobian_inverse(v)
    }
    fn left_jacobian_inverse(v: Vector3<T>) -> Matrix3<T> {
        crate::uses::calculus::left_jacobian_inverse(v)
    }
    fn is_finite(self) -> bool {
        self.to_wxyz().iter().all(|c| c.is_finite())
    }
    #[cfg(feature = "alloc")]
    fn exp_scaled(v: Vector3<T>, s: T) -> Self {
        crate::uses::motion::integrate_constant(Self::IDENTITY, v, s, VelocityFrame::Body)
    }
    fn renormalize(self) -> Self {
        let [w, x, y, z] = self.to_wxyz();
        UnitQuaternion::new_normalize(w, x, y, z).unwrap_or(self)
    }
}

impl<T: Real> LieGroup<T> for Rotation2<T> {
    type Tangent = T;
    type Point = Vector2<T>;
    type Matrix = T;
    fn identity() -> Self {
        Rotation2::IDENTITY
    }
    fn compose(self, rhs: Self) -> Self {
        self.mul_rotation(rhs)
    }
    fn inverse(self) -> Self {
        Rotation2::inverse(self)
    }
    fn act(self, p: Vector2<T>) -> Vector2<T> {
        Rotation2::rotate(self, p)
    }
    fn exp(v: T) -> Self {
        Rotation2::exp(v)
    }
    fn log(self) -> T {
        Rotation2::log(self)
    }
    // SO(2) is commutative: the adjoint and all the Jacobians are 1.
    fn adjoint(self) -> T {
        T::ONE
    }
    fn right_jacobian(_: T) -> T {
        T::ONE
    }
    fn left_jacobian(_: T) -> T {
        T::ONE
    }
    fn right_jacobian_inverse(_: T) -> T {
        T::ONE
    }
    fn left_jacobian_inverse(_: T) -> T {
        T::ONE
    }
    fn is_finite(self) -> bool {
        Rotation2::is_finite(self)
    }
    fn exp_scaled(v: T, s: T) -> Self {
        // An angle beyond the largest number is taken as that number (as the SO(3) and SE(2)
        // integrators do): finite in, finite out.
        let a = v * s;
        if a.is_finite() || !(v.is_finite() && s.is_finite()) {
            return Rotation2::exp(a);
        }
        Rotation2::exp(if a > T::ZERO { T::MAX } else { -T::MAX })
    }
}

impl<T: Real> LieGroup<T> for Displacement2<T> {
    type Tangent = Twist2<T>;
    type Point = Vector2<T>;
    type Matrix = Matrix3<T>;
    fn identity() -> Self {
        Displacement2::IDENTITY
    }
    fn compose(self, rhs: Self) -> Self {
        self.mul_displacement(rhs)
    }
    fn inverse(self) -> Self {
        Displacement2::inverse(self)
    }
    fn act(self, p: Vector2<T>) -> Vector2<T> {
        self.transform_point(p)
    }
    fn exp(v: Twist2<T>) -> Self {
        Displacement2::exp(v)
    }
    fn log(self) -> Twist2<T> {
        Displacement2::log(self)
    }
    fn adjoint(self) -> Matrix3<T> {
        Displacement2::adjoint(self)
    }
    fn right_jacobian(v: Twist2<T>) -> Matrix3<T> {
        se2::right_jacobian(v)
    }
    fn left_jacobian(v: Twist2<T>) -> Matrix3<T> {
        se2::left_jacobian(v)
    }
    fn right_jacobian_inverse(v: Twist2<T>) -> Matrix3<T> {
        se2::right_jacobian_inverse(v)
    }
    fn left_jacobian_inverse(v: Twist2<T>) -> Matrix3<T> {
        se2::left_jacobian_inverse(v)
    }
    fn is_finite(self) -> bool {
        Displacement2::is_finite(self)
    }
    fn exp_scaled(v: Twist2<T>, s: T) -> Self {
        crate::planar::calculus::integrate(Self::IDENTITY, v, s, VelocityFrame::Body)
    }
}

// ---- the uses, once -----------------------------------------------------------------------

/// The most fixed-point steps of [`geodesic_mean`]; it converges linearly (in practice in a
/// handful of steps for data within a quarter turn). A cap that is reached is
/// [`Error::NotConverged`], never a silent result.
const MAX_ITERATIONS: usize = 1000;

/// The geodesic interpolation `a exp(t log(a^-1 b))`: `a` at `t = 0`, `b` at `t = 1`, at a
/// constant velocity in between (the short way round: `log` takes rotation angles in
/// `[-pi, pi]`). Slerp for rotations, the screw path for displacements.
///
/// ```
/// use rotkit::{group::interpolate, Rotation2, UnitQuaternion, UnitVector3};
/// let x = UnitVector3::x_axis();
/// let (a, b) = (UnitQuaternion::from_axis_angle(x, 0.2), UnitQuaternion::from_axis_angle(x, 1.0));
/// assert!(interpolate(a, b, 0.25).angle_to(UnitQuaternion::from_axis_angle(x, 0.4)) < 1e-16);
/// let r = interpolate(Rotation2::from_angle(3.0), Rotation2::from_angle(-3.0), 0.5);
/// assert!((r.angle() - std::f64::consts::PI).abs() < 1e-15); // across the seam
/// ```
#[doc(alias("slerp", "geodesic", "lerp"))]
#[must_use]
pub fn interpolate<T: Real, G: LieGroup<T>>(a: G, b: G, t: T) -> G {
    a.compose(G::exp(a.between(b).log() * t))
}

// Checked weights: the largest scaled to [1, 2) by a power of two (exact), so that their sum
// cannot overflow whatever their size, and the total of the scaled weights.
pub(crate) fn check_weights<T: Real>(n: usize, weights: Option<&[T]>) -> Result<(T, T)> {
    if n == 0 {
        return Err(Error::EmptyInput {
            what: "elements to average",
        });
    }
    let Some(w) = weights else {
        return Ok((T::ONE, T::from_f64(n as f64)));
    };
    if w.len() != n {
        return Err(Error::WrongLength {
            what: "weights",
            expected: n,
            got: w.len(),
        });
    }
    let mut largest = T::ZERO;
    for (i, &x) in w.iter().enumerate() {
        if !(x.is_finite() && x >= T::ZERO) {
            return Err(Error::BadWeight {
                index: i,
                weight: x.to_f64(),
            });
        }
        largest = largest.max(x);
    }
    if largest == T::ZERO {
        return Err(Error::ZeroTotalWeight);
    }
    let scale = largest.pow2_recip();
    let total = w.iter().fold(T::ZERO, |s, &x| s + x * scale);
    Ok((scale, total))
}

/// The weighted exponential barycenter: the element `m` with `sum w_i log(m^-1 g_i) = 0`, by
/// the fixed-point iteration `m <- m exp(sum w_i log(m^-1 g_i) / sum w_i)` from the element of
/// largest weight (X. Pennec and V. Arsigny, "Exponential barycenters of the canonical Cartan
/// connection and invariant means on Lie groups", 2013). For rotations it is the geodesic
/// (Karcher) mean; for displacements the bi-invariant group mean, `mean(g d_i h) =
/// g mean(d_i) h`. Unique when the data lie within a quarter turn of one another.
///
/// Errors: no elements, [`Error::WrongLength`], [`Error::BadWeight`] (negative or not finite),
/// [`Error::ZeroTotalWeight`], and [`Error::NotConverged`] (with the last step) when the steps
/// have not settled to rounding after 1000 iterations (data spread too widely).
///
/// ```
/// use rotkit::{group::geodesic_mean, Displacement2, Rotation2};
/// let r: [Rotation2; 3] = [0.0, 0.1, 0.5].map(Rotation2::from_angle);
/// assert!((geodesic_mean(&r, None)?.angle() - 0.2).abs() < 1e-16);
/// let d: [Displacement2; 2] = [Displacement2::from_pose(0.0, 0.0, 0.2)?, Displacement2::from_pose(2.0, 0.0, -0.2)?];
/// let m = geodesic_mean(&d, Some(&[1.0, 3.0]))?;
/// assert!((m.angle() + 0.1).abs() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[doc(alias(
    "group_mean",
    "karcher_mean",
    "intrinsic_mean",
    "exponential_barycenter"
))]
pub fn geodesic_mean<T: Real, G: LieGroup<T>>(elements: &[G], weights: Option<&[T]>) -> Result<G> {
    let (scale, total) = check_weights(elements.len(), weights)?;
    let weight = |i: usize| weights.map_or(T::ONE, |w| w[i] * scale);
    let start =
        (0..elements.len()).fold(0, |best, i| if weight(i) > weight(best) { i } else { best });
    let mut m = elements[start];
    let mut last = T::MAX;
    for _ in 0..MAX_ITERATIONS {
        let mi = m.inverse();
        let (mut num, mut spread) = (G::Tangent::zero(), T::ZERO);
        for (i, g) in elements.iter().enumerate() {
            let w = weight(i);
            if w == T::ZERO {
                continue;
            }
            let v = mi.compose(*g).log();
            num = num + v * w;
            spread += w * v.norm();
        }
        let step = num.div_scalar(total);
        m = m.compose(G::exp(step)).renormalize();
        // At the solution the step is rounding noise: each log is good to a few eps absolute
        // plus about an eps of its length, so the noise is a few eps of one plus the weighted
        // mean distance. Stop there, or where the steps stop shrinking near it.
        let size = step.norm();
        let noise = T::EPSILON * (T::ONE + spread / total);
        let four = T::from_f64(4.0);
        if size <= four * noise || (size >= last && size <= T::from_f64(64.0) * noise) {
            return Ok(m);
        }
        last = size;
    }
    Err(Error::NotConverged {
        what: "geodesic mean (are the elements spread beyond a quarter turn of one another?)",
        iterations: MAX_ITERATIONS,
        residual: last.to_f64(),
    })
}

fn check_step<T: Real>(index: usize, dt: T) -> Result<()> {
    if dt.is_finite() && dt > T::ZERO {
        Ok(())
    } else {
        Err(Error::BadTimeStep {
            index,
            step: dt.to_f64(),
        })
    }
}

/// The constant velocity that carries `from` to `to` in time `dt`: `log(to from^-1) / dt`
/// (space frame) or `log(from^-1 to) / dt` (body frame). Exact for motion at a constant
/// velocity that turns by less than half a turn over the interval. Errors: `dt` not positive
/// and finite, or a velocity beyond the largest number.
///
/// ```
/// use rotkit::{group::velocity, UnitQuaternion, Vector3, VelocityFrame};
/// let w = Vector3::new(0.1, 0.2, -0.3);
/// let q0 = UnitQuaternion::exp(Vector3::new(1.0, 0.0, 0.0));
/// let q1 = q0 * UnitQuaternion::exp(w * 0.5);
/// assert!((velocity(q0, q1, 0.5, VelocityFrame::Body)? - w).norm() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn velocity<T: Real, G: LieGroup<T>>(
    from: G,
    to: G,
    dt: T,
    frame: VelocityFrame,
) -> Result<G::Tangent> {
    check_step(1, dt)?;
    let rel = match frame {
        VelocityFrame::Space => to.compose(from.inverse()),
        VelocityFrame::Body => from.between(to),
    };
    let v = rel.log().div_scalar(dt);
    if !v.is_finite() {
        return Err(Error::TooLarge {
            what: "velocity (the motion over a time step this short)",
            value: f64::INFINITY,
            limit: f64::MAX,
        });
    }
    Ok(v)
}

/// The velocity at every sample of a timed sequence `(t_i, g_i)`, written to `out` (the same
/// length, at least 2); times must increase strictly. Each interval gives its constant
/// velocity ([`velocity`]), a second-order estimate at its midpoint; an interior sample
/// combines its two intervals as the three-point formula for uneven spacing does,
/// `v_i = (h_- v_{i+1/2} + h_+ v_{i-1/2}) / (h_- + h_+)`; the end samples take their one
/// interval. Exact for motion at a constant velocity. The same algorithm and signature as
/// [`planar::calculus::differentiate`](crate::planar::calculus::differentiate), for every
/// group.
///
/// ```
/// use rotkit::{group::differentiate, UnitQuaternion, Vector3, VelocityFrame};
/// let w = Vector3::new(0.3, -0.1, 0.5);
/// let samples = [0.0, 0.1, 0.3, 0.35].map(|t| (t, UnitQuaternion::exp(w * t)));
/// let mut out = [Vector3::ZERO; 4];
/// differentiate(&samples, VelocityFrame::Space, &mut out)?;
/// assert!(out.iter().all(|v| (*v - w).norm() < 1e-14));
/// # Ok::<(), rotkit::Error>(())
/// ```
#[doc(alias("angular_velocity_from_samples", "rates"))]
pub fn differentiate<T: Real, G: LieGroup<T>>(
    samples: &[(T, G)],
    frame: VelocityFrame,
    out: &mut [G::Tangent],
) -> Result<()> {
    let n = samples.len();
    if n < 2 {
        return Err(Error::WrongLength {
            what: "timed samples (at least two)",
            expected: 2,
            got: n,
        });
    }
    if out.len() != n {
        return Err(Error::WrongLength {
            what: "output slice",
            expected: n,
            got: out.len(),
        });
    }
    for (i, w) in samples.windows(2).enumerate() {
        check_step(i + 1, w[1].0 - w[0].0)?;
    }
    // Interval velocities first (out[i] holds v_{i+1/2} for i < n - 1), then combined in place.
    for i in 0..n - 1 {
        let ((t0, g0), (t1, g1)) = (samples[i], samples[i + 1]);
        out[i] = velocity(g0, g1, t1 - t0, frame)?;
    }
    let mut prev = out[0];
    for i in 1..n - 1 {
        let (hm, hp) = (
            samples[i].0 - samples[i - 1].0,
            samples[i + 1].0 - samples[i].0,
        );
        let next = out[i];
        // The weights hm / (hm + hp), hp / (hm + hp), halved first if the sum overflows.
        let (hm, hp) = if (hm + hp).is_finite() {
            (hm, hp)
        } else {
            (hm * T::HALF, hp * T::HALF)
        };
        let sum = hm + hp;
        out[i] = next * (hm / sum) + prev * (hp / sum);
        prev = next;
    }
    out[n - 1] = prev;
    Ok(())
}

/// The element reached from `start` by moving with the constant velocity `v` for `duration`:
/// `exp(duration v) start` (space frame) or `start exp(duration v)` (body frame). Exact (the
/// closed-form exponential), and finite for any finite input ([`LieGroup::exp_scaled`]).
///
/// ```
/// use rotkit::{group::integrate, Displacement2, Twist2, UnitQuaternion, Vector3, VelocityFrame};
/// let q: UnitQuaternion = integrate(UnitQuaternion::identity(), Vector3::new(0.0, 0.0, 1.0), 0.5, VelocityFrame::Body);
/// assert!((q.angle() - 0.5).abs() < 1e-16);
/// let d: Displacement2 = integrate(Displacement2::identity(), Twist2::new(1.0, 0.0, 0.0), 2.0, VelocityFrame::Body);
/// assert_eq!(d.to_pose(), [2.0, 0.0, 0.0]);
/// ```
#[doc(alias = "integrate_constant")]
#[must_use]
pub fn integrate<T: Real, G: LieGroup<T>>(
    start: G,
    v: G::Tangent,
    duration: T,
    frame: VelocityFrame,
) -> G {
    let step = G::exp_scaled(v, duration);
    match frame {
        VelocityFrame::Space => step.compose(start),
        VelocityFrame::Body => start.compose(step),
    }
}

/// The element reached from `start` by a sequence of steps `(dt_i, v_i)`, each a constant
/// velocity held for `dt_i` (zero-order hold): the exact exponential per step, so the result
/// is exact for piecewise-constant velocities (odometry, gyro increments). Errors for a
/// negative or non-finite step, a non-finite velocity, or a result beyond the largest number.
///
/// ```
/// use rotkit::{group::integrate_steps, UnitQuaternion, Vector3, VelocityFrame};
/// use std::f64::consts::FRAC_PI_2;
/// let steps = [(1.0, Vector3::new(FRAC_PI_2, 0.0, 0.0)), (1.0, Vector3::new(0.0, FRAC_PI_2, 0.0))];
/// let q = integrate_steps(UnitQuaternion::identity(), &steps, VelocityFrame::Body)?;
/// // About x, then about the body's y (which is now the world's z).
/// assert!((q.rotate(Vector3::Z) - Vector3::X).norm() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn integrate_steps<T: Real, G: LieGroup<T>>(
    start: G,
    steps: &[(T, G::Tangent)],
    frame: VelocityFrame,
) -> Result<G> {
    let mut g = start;
    for (i, &(dt, v)) in steps.iter().enumerate() {
        if !(dt.is_finite() && dt >= T::ZERO) {
            return Err(Error::BadTimeStep {
                index: i,
                step: dt.to_f64(),
            });
        }
        if !v.is_finite() {
            return Err(Error::NotFinite { what: "velocity" });
        }
        g = integrate(g, v, dt, frame).renormalize();
        if !g.is_finite() {
            return Err(Error::TooLarge {
                what: "element after a step (beyond the largest finite number)",
                value: f64::INFINITY,
                limit: f64::MAX,
            });
        }
    }
    Ok(g)
}

// ---- each group's entry points under the shared names ------------------------------------

/// SO(3) ([`UnitQuaternion`]) under the shared names of the [module map](super).
#[cfg(feature = "alloc")]
pub mod so3 {
    use crate::{Real, Result, UnitQuaternion, Vector3, VelocityFrame};

    pub use crate::uses::average::geodesic_mean;
    pub use crate::uses::calculus::{
        left_jacobian, left_jacobian_inverse, right_jacobian, right_jacobian_inverse,
    };
    pub use crate::uses::motion::integrate_constant as integrate;

    /// The geodesic (Karcher) mean of rotations, the exponential barycenter of SO(3): the same
    /// as [`geodesic_mean`] (the name the planar displacements use for theirs).
    ///
    /// ```
    /// use rotkit::{group::so3, UnitQuaternion, UnitVector3};
    /// let z = UnitVector3::z_axis();
    /// let qs = [0.1, 0.5].map(|a| UnitQuaternion::from_axis_angle(z, a));
    /// assert!(so3::group_mean(&qs, None)?.angle_to(UnitQuaternion::from_axis_angle(z, 0.3)) < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias("karcher_mean", "exponential_barycenter"))]
    pub fn group_mean<T: Real>(
        rotations: &[UnitQuaternion<T>],
        weights: Option<&[T]>,
    ) -> Result<UnitQuaternion<T>> {
        geodesic_mean(rotations, weights)
    }

    /// Slerp, `a exp(t log(a^-1 b))` ([`UnitQuaternion::slerp`]).
    ///
    /// ```
    /// use rotkit::{group::so3, UnitQuaternion, UnitVector3};
    /// let z = UnitVector3::z_axis();
    /// let m: UnitQuaternion = so3::interpolate(UnitQuaternion::identity(), UnitQuaternion::from_axis_angle(z, 1.0), 0.5);
    /// assert!((m.angle() - 0.5).abs() < 1e-16);
    /// ```
    #[doc(alias = "slerp")]
    #[must_use]
    pub fn interpolate<T: Real>(
        a: UnitQuaternion<T>,
        b: UnitQuaternion<T>,
        t: T,
    ) -> UnitQuaternion<T> {
        a.slerp(b, t)
    }

    /// The constant angular velocity from `from` to `to` in time `dt` ([`super::velocity`]).
    ///
    /// ```
    /// use rotkit::{group::so3, UnitQuaternion, Vector3, VelocityFrame};
    /// let q: UnitQuaternion = UnitQuaternion::exp(Vector3::new(0.0, 0.0, 0.2));
    /// let w = so3::velocity(UnitQuaternion::identity(), q, 0.1, VelocityFrame::Space)?;
    /// assert!((w.z - 2.0).abs() < 1e-14);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn velocity<T: Real>(
        from: UnitQuaternion<T>,
        to: UnitQuaternion<T>,
        dt: T,
        frame: VelocityFrame,
    ) -> Result<Vector3<T>> {
        super::velocity(from, to, dt, frame)
    }

    /// The angular velocity at every timed sample, second order, with the signature of
    /// [`planar::calculus::differentiate`](crate::planar::calculus::differentiate)
    /// ([`super::differentiate`]; for fourth order see
    /// [`uses::motion::angular_velocity_from_samples`](crate::uses::motion::angular_velocity_from_samples)).
    ///
    /// ```
    /// use rotkit::{group::so3, UnitQuaternion, Vector3, VelocityFrame};
    /// let w = Vector3::new(0.0, 1.0, 0.0);
    /// let s = [0.0, 0.5, 1.0].map(|t| (t, UnitQuaternion::exp(w * t)));
    /// let mut out = [Vector3::ZERO; 3];
    /// so3::differentiate(&s, VelocityFrame::Body, &mut out)?;
    /// assert!((out[1] - w).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "angular_velocity_from_samples")]
    pub fn differentiate<T: Real>(
        samples: &[(T, UnitQuaternion<T>)],
        frame: VelocityFrame,
        out: &mut [Vector3<T>],
    ) -> Result<()> {
        super::differentiate(samples, frame, out)
    }

    /// Piecewise-constant angular velocities `(dt_i, w_i)` integrated exactly
    /// ([`super::integrate_steps`]): gyro increments.
    ///
    /// ```
    /// use rotkit::{group::so3, UnitQuaternion, Vector3, VelocityFrame};
    /// let steps = [(0.5, Vector3::new(0.0, 0.0, 1.0)); 4];
    /// let q: UnitQuaternion = so3::integrate_steps(UnitQuaternion::identity(), &steps, VelocityFrame::Body)?;
    /// assert!((q.angle() - 2.0).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn integrate_steps<T: Real>(
        start: UnitQuaternion<T>,
        steps: &[(T, Vector3<T>)],
        frame: VelocityFrame,
    ) -> Result<UnitQuaternion<T>> {
        super::integrate_steps(start, steps, frame)
    }
}

/// SO(2) ([`Rotation2`]) under the shared names of the [module map](super).
pub mod so2 {
    use crate::{Real, Result, Rotation2, VelocityFrame};

    /// The intrinsic (arc-length, Karcher) mean of planar rotations, the exponential
    /// barycenter of SO(2) ([`planar::mean::intrinsic_mean`](crate::planar::mean::intrinsic_mean)).
    ///
    /// ```
    /// use rotkit::{group::so2, Rotation2};
    /// let r: [Rotation2; 3] = [0.0, 0.1, 0.5].map(Rotation2::from_angle);
    /// assert!((so2::geodesic_mean(&r, None)?.angle() - 0.2).abs() < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias("intrinsic_mean", "group_mean", "karcher_mean"))]
    pub fn geodesic_mean<T: Real>(
        rotations: &[Rotation2<T>],
        weights: Option<&[T]>,
    ) -> Result<Rotation2<T>> {
        crate::planar::mean::intrinsic_mean(rotations, weights)
    }

    /// The same as [`geodesic_mean`] (the planar displacements' name).
    ///
    /// ```
    /// use rotkit::{group::so2, Rotation2};
    /// let r: [Rotation2; 2] = [0.2, 0.4].map(Rotation2::from_angle);
    /// assert!((so2::group_mean(&r, None)?.angle() - 0.3).abs() < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn group_mean<T: Real>(
        rotations: &[Rotation2<T>],
        weights: Option<&[T]>,
    ) -> Result<Rotation2<T>> {
        geodesic_mean(rotations, weights)
    }

    /// Slerp of planar rotations, the short way round ([`Rotation2::slerp`]).
    ///
    /// ```
    /// use rotkit::{group::so2, Rotation2};
    /// let m: Rotation2 = so2::interpolate(Rotation2::from_angle(0.5), Rotation2::from_angle(1.5), 0.25);
    /// assert!((m.angle() - 0.75).abs() < 1e-15);
    /// ```
    #[doc(alias = "slerp")]
    #[must_use]
    pub fn interpolate<T: Real>(a: Rotation2<T>, b: Rotation2<T>, t: T) -> Rotation2<T> {
        a.slerp(b, t)
    }

    /// The constant angular rate from `from` to `to` in time `dt` ([`super::velocity`]; the
    /// body and space rates agree in the plane).
    ///
    /// ```
    /// use rotkit::{group::so2, Rotation2, VelocityFrame};
    /// let w: f64 = so2::velocity(Rotation2::from_angle(0.1), Rotation2::from_angle(0.3), 0.1, VelocityFrame::Body)?;
    /// assert!((w - 2.0).abs() < 1e-14);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn velocity<T: Real>(
        from: Rotation2<T>,
        to: Rotation2<T>,
        dt: T,
        frame: VelocityFrame,
    ) -> Result<T> {
        super::velocity(from, to, dt, frame)
    }

    /// The angular rate at every timed sample ([`super::differentiate`]).
    ///
    /// ```
    /// use rotkit::{group::so2, Rotation2, VelocityFrame};
    /// let s = [0.0, 0.5, 1.0].map(|t| (t, Rotation2::from_angle(2.0 * t)));
    /// let mut out = [0.0_f64; 3];
    /// so2::differentiate(&s, VelocityFrame::Body, &mut out)?;
    /// assert!(out.iter().all(|w| (w - 2.0).abs() < 1e-15));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn differentiate<T: Real>(
        samples: &[(T, Rotation2<T>)],
        frame: VelocityFrame,
        out: &mut [T],
    ) -> Result<()> {
        super::differentiate(samples, frame, out)
    }

    /// The rotation reached by turning at the rate `w` for `duration` ([`super::integrate`]).
    ///
    /// ```
    /// use rotkit::{group::so2, Rotation2, VelocityFrame};
    /// let r: Rotation2 = so2::integrate(Rotation2::from_angle(0.5), 2.0, 0.25, VelocityFrame::Body);
    /// assert!((r.angle() - 1.0).abs() < 1e-16);
    /// ```
    #[must_use]
    pub fn integrate<T: Real>(
        start: Rotation2<T>,
        w: T,
        duration: T,
        frame: VelocityFrame,
    ) -> Rotation2<T> {
        super::integrate(start, w, duration, frame)
    }

    /// Piecewise-constant rates `(dt_i, w_i)` ([`super::integrate_steps`]).
    ///
    /// ```
    /// use rotkit::{group::so2, Rotation2, VelocityFrame};
    /// let r: Rotation2 = so2::integrate_steps(Rotation2::identity(), &[(1.0, 0.25), (2.0, 0.5)], VelocityFrame::Body)?;
    /// assert!((r.angle() - 1.25).abs() < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn integrate_steps<T: Real>(
        start: Rotation2<T>,
        steps: &[(T, T)],
        frame: VelocityFrame,
    ) -> Result<Rotation2<T>> {
        super::integrate_steps(start, steps, frame)
    }
}

pub use crate::rigid::se3;

/// SE(2) ([`Displacement2`]) under the shared names of the [module map](super), and its
/// Jacobians of exp.
///
/// The Jacobians (J. Sola, J. Deray, D. Atchuthan, "A micro Lie theory for state estimation in
/// robotics", 2018, eqs. 163-164), for the twist `(rho, theta) = (vx, vy, omega)`:
///
/// `J_r = [[a, b, c rho_1 - d rho_2], [-b, a, d rho_1 + c rho_2], [0, 0, 1]]` and
/// `J_l(xi) = J_r(-xi)`, with `a = sin(theta)/theta`, `b = (1 - cos theta)/theta`,
/// `c = (theta - sin theta)/theta^2`, `d = (1 - cos theta)/theta^2`. The closed forms cancel
/// near `theta = 0`; here `a = sinc(theta/2) cos(theta/2)`, `b = sinc(theta/2) sin(theta/2)`,
/// `d = sinc^2(theta/2) / 2` (no cancellation anywhere) and `c = theta (theta - sin
/// theta)/theta^3` with the series of [`coef_b`] below 1.
///
/// The inverses, from the block form `[[A, u], [0, 1]]^-1 = [[A^-1, -A^-1 u], [0, 1]]` with
/// `A` a rotation-scaling: `J_r^-1 = [[al, -theta/2, theta g rho_1 + rho_2/2],
/// [theta/2, al, theta g rho_2 - rho_1/2], [0, 0, 1]]`, `al = (theta/2) cot(theta/2)` (formed
/// as `cos(theta/2) / sinc(theta/2)`, exact at 0 and pi) and
/// `g = (1 - (theta/2) cot(theta/2)) / theta^2` ([`coef_g`],
/// series below 1); valid for `|theta| < 2 pi`.
pub mod se2 {
    use super::{coef_a, coef_b, coef_g};
    use crate::{Displacement2, Matrix3, Real, Result, Twist2};

    pub use crate::planar::calculus::{differentiate, integrate, integrate_steps, velocity};
    pub use crate::planar::mean::group_mean;

    /// The bi-invariant group mean of displacements, the exponential barycenter of SE(2): the
    /// same as [`group_mean`] (the name the spatial rotations use for theirs).
    ///
    /// ```
    /// use rotkit::{group::se2, Displacement2, Vector2};
    /// let c = Vector2::new(3.0, 1.0);
    /// let d: [Displacement2; 2] = [Displacement2::from_rotation_about(c, 0.5)?, Displacement2::from_rotation_about(c, -0.5)?];
    /// assert!(se2::geodesic_mean(&d, None)?.to_pose().iter().all(|e| e.abs() < 1e-15));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias("group_mean", "exponential_barycenter"))]
    pub fn geodesic_mean<T: Real>(
        displacements: &[Displacement2<T>],
        weights: Option<&[T]>,
    ) -> Result<Displacement2<T>> {
        group_mean(displacements, weights)
    }

    /// The screw path `a exp(t log(a^-1 b))` ([`Displacement2::interpolate`]).
    ///
    /// ```
    /// use rotkit::{group::se2, Displacement2};
    /// let b = Displacement2::from_pose(2.0, 0.0, 0.0)?;
    /// assert_eq!(se2::interpolate(Displacement2::identity(), b, 0.5).to_pose(), [1.0, 0.0, 0.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "slerp")]
    #[must_use]
    pub fn interpolate<T: Real>(
        a: Displacement2<T>,
        b: Displacement2<T>,
        t: T,
    ) -> Displacement2<T> {
        a.interpolate(b, t)
    }

    // (a, b, c, d) of the module notes, from one sin_cos of theta / 2.
    fn coefficients<T: Real>(theta: T) -> (T, T, T, T) {
        let h = theta * T::HALF;
        let (sh, ch) = h.sin_cos();
        let k = if h == T::ZERO { T::ONE } else { sh / h };
        (k * ch, k * sh, theta * coef_b(theta), coef_a(theta))
    }

    /// The right Jacobian of the exponential map of SE(2): for `D(t) = D0 exp(xi(t))` the body
    /// twist is `J_r(xi) xi'`, and `exp(xi + dxi) = exp(xi) exp(J_r(xi) dxi)` to first order.
    /// A matrix on the column `(vx, vy, omega)`; the formulas are in the
    /// [module notes](self).
    ///
    /// ```
    /// use rotkit::{group::se2, Matrix3, Twist2};
    /// assert_eq!(se2::right_jacobian(Twist2::<f64>::ZERO), Matrix3::IDENTITY);
    /// let j = se2::right_jacobian(Twist2::new(1.0, 0.0, 1e-20));
    /// assert_eq!(j.get(1, 2), 0.5); // d rho_1 at theta -> 0
    /// ```
    #[must_use]
    pub fn right_jacobian<T: Real>(xi: Twist2<T>) -> Matrix3<T> {
        let (a, b, c, d) = coefficients(xi.omega);
        let (r1, r2) = (xi.vx, xi.vy);
        Matrix3::from_rows([
            [a, b, c * r1 - d * r2],
            [-b, a, d * r1 + c * r2],
            [T::ZERO, T::ZERO, T::ONE],
        ])
    }

    /// The left Jacobian, `J_l(xi) = J_r(-xi)`: `exp(xi + dxi) = exp(J_l(xi) dxi) exp(xi)` to
    /// first order; also `J_l(xi) = Ad_{exp xi} J_r(xi)`.
    ///
    /// ```
    /// use rotkit::{group::se2, Twist2};
    /// let xi = Twist2::new(0.3, -0.2, 0.9);
    /// assert_eq!(se2::left_jacobian(xi), se2::right_jacobian(-xi));
    /// ```
    #[must_use]
    pub fn left_jacobian<T: Real>(xi: Twist2<T>) -> Matrix3<T> {
        let (a, b, c, d) = coefficients(xi.omega);
        let (r1, r2) = (xi.vx, xi.vy);
        Matrix3::from_rows([
            [a, -b, c * r1 + d * r2],
            [b, a, -d * r1 + c * r2],
            [T::ZERO, T::ZERO, T::ONE],
        ])
    }

    // ((theta/2) cot(theta/2), theta g(theta)) for the inverses.
    fn inverse_coefficients<T: Real>(theta: T) -> (T, T) {
        let h = theta * T::HALF;
        let (sh, ch) = h.sin_cos();
        let k = if h == T::ZERO { T::ONE } else { sh / h };
        (ch / k, theta * coef_g(theta))
    }

    /// The inverse of the right Jacobian (for `|omega| < 2 pi`; the logarithm gives
    /// `|omega| <= pi`): the body twist `w` of `D0 exp(xi(t))` gives `xi' = J_r^-1(xi) w`.
    ///
    /// ```
    /// use rotkit::{group::se2, Twist2};
    /// let xi = Twist2::new(0.3_f64, -0.2, 2.5);
    /// let p = se2::right_jacobian(xi) * se2::right_jacobian_inverse(xi);
    /// assert!((p - rotkit::Matrix3::IDENTITY).max_abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn right_jacobian_inverse<T: Real>(xi: Twist2<T>) -> Matrix3<T> {
        let (al, e) = inverse_coefficients(xi.omega);
        let h = xi.omega * T::HALF;
        let (r1, r2) = (xi.vx, xi.vy);
        Matrix3::from_rows([
            [al, -h, e * r1 + r2 * T::HALF],
            [h, al, e * r2 - r1 * T::HALF],
            [T::ZERO, T::ZERO, T::ONE],
        ])
    }

    /// The inverse of the left Jacobian, `J_l^-1(xi) = J_r^-1(-xi)` (for `|omega| < 2 pi`).
    ///
    /// ```
    /// use rotkit::{group::se2, Twist2};
    /// let xi = Twist2::new(-1.0_f64, 2.0, 0.5);
    /// let p = se2::left_jacobian_inverse(xi) * se2::left_jacobian(xi);
    /// assert!((p - rotkit::Matrix3::IDENTITY).max_abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn left_jacobian_inverse<T: Real>(xi: Twist2<T>) -> Matrix3<T> {
        let (al, e) = inverse_coefficients(xi.omega);
        let h = xi.omega * T::HALF;
        let (r1, r2) = (xi.vx, xi.vy);
        Matrix3::from_rows([
            [al, h, e * r1 - r2 * T::HALF],
            [-h, al, e * r2 + r1 * T::HALF],
            [T::ZERO, T::ZERO, T::ONE],
        ])
    }
}
