//! SE(3) as a [`LieGroup`]: [`Displacement3`] with the tangent [`Twist3`] `(w, v)` (angular part
//! first) and 6x6 tangent maps `[[T; 6]; 6]` by rows (the adjoint and the Jacobians of
//! [`Displacement3::adjoint`] and [`Twist3::left_jacobian`], ...). With it the uses written once
//! in [`crate::group`] (interpolate, geodesic mean, velocity, differentiate, integrate) work
//! for spatial displacements; [`se3`] holds them under the shared names.

use crate::group::{LieGroup, Tangent, TangentMap};
use crate::{Displacement3, Real, Twist3, UnitQuaternion, UnitVector3, Vector3};

impl<T: Real> Tangent<T> for Twist3<T> {
    const DIM: usize = 6;
    fn zero() -> Self {
        Twist3::ZERO
    }
    fn norm(self) -> T {
        // Scaled by a power of two (exact) so that the squares neither overflow nor underflow.
        let m = self.max_abs();
        if m == T::ZERO || !m.is_finite() {
            return m;
        }
        let k = m.pow2_recip();
        let s = self
            .to_array()
            .iter()
            .fold(T::ZERO, |s, &x| s + (x * k) * (x * k));
        s.sqrt() / k
    }
    fn div_scalar(self, s: T) -> Self {
        Twist3::new(self.angular / s, self.linear / s)
    }
    fn is_finite(self) -> bool {
        Twist3::is_finite(self)
    }
}

/// 6x6 maps of twists by rows, on the column `(wx, wy, wz, vx, vy, vz)`.
impl<T: Real> TangentMap<T, Twist3<T>> for [[T; 6]; 6] {
    fn identity() -> Self {
        let mut m = [[T::ZERO; 6]; 6];
        for (i, row) in m.iter_mut().enumerate() {
            row[i] = T::ONE;
        }
        m
    }
    fn apply(self, v: Twist3<T>) -> Twist3<T> {
        let x = v.to_array();
        let mut y = [T::ZERO; 6];
        for (yi, row) in y.iter_mut().zip(self.iter()) {
            *yi = row
                .iter()
                .zip(x.iter())
                .fold(T::ZERO, |s, (&a, &b)| s + a * b);
        }
        Twist3::from_array(y)
    }
    fn product(self, rhs: Self) -> Self {
        let mut m = [[T::ZERO; 6]; 6];
        for i in 0..6 {
            for j in 0..6 {
                m[i][j] = (0..6).fold(T::ZERO, |s, k| s + self[i][k] * rhs[k][j]);
            }
        }
        m
    }
    fn max_abs_diff(self, other: Self) -> T {
        let mut d = T::ZERO;
        for (a, b) in self.iter().zip(other.iter()) {
            for (x, y) in a.iter().zip(b.iter()) {
                d = d.max((*x - *y).abs());
            }
        }
        d
    }
}

impl<T: Real> LieGroup<T> for Displacement3<T> {
    type Tangent = Twist3<T>;
    type Point = Vector3<T>;
    type Matrix = [[T; 6]; 6];
    fn identity() -> Self {
        Displacement3::IDENTITY
    }
    fn compose(self, rhs: Self) -> Self {
        self.mul_displacement(rhs)
    }
    fn inverse(self) -> Self {
        Displacement3::inverse(self)
    }
    fn act(self, p: Vector3<T>) -> Vector3<T> {
        self.transform_point(p)
    }
    fn exp(v: Twist3<T>) -> Self {
        Displacement3::exp(v)
    }
    fn log(self) -> Twist3<T> {
        Displacement3::log(self)
    }
    fn adjoint(self) -> [[T; 6]; 6] {
        Displacement3::adjoint(self)
    }
    fn right_jacobian(v: Twist3<T>) -> [[T; 6]; 6] {
        v.right_jacobian()
    }
    fn left_jacobian(v: Twist3<T>) -> [[T; 6]; 6] {
        v.left_jacobian()
    }
    fn right_jacobian_inverse(v: Twist3<T>) -> [[T; 6]; 6] {
        v.right_jacobian_inverse()
    }
    fn left_jacobian_inverse(v: Twist3<T>) -> [[T; 6]; 6] {
        v.left_jacobian_inverse()
    }
    fn is_finite(self) -> bool {
        Displacement3::is_finite(self)
    }
    fn exp_scaled(v: Twist3<T>, s: T) -> Self {
        exp_scaled(v, s)
    }
    fn renormalize(self) -> Self {
        Displacement3::renormalize(self)
    }
}

/// `exp(s xi)`, also where `s xi` overflows: with `n` the axis of `w`, `theta = |w| s` and
/// `v = v_par + v_perp` along and across `n`, the translation is
/// `(sin theta v_perp + (1 - cos theta) n x v_perp) / |w| + s (n . v) n` (the exp formula with
/// `s / theta = 1 / |w|` taken out), which needs no product `s v_perp`; an angle beyond the
/// largest number is taken as that number (as the SO(3) and SE(2) integrators do). Infinite
/// only where the exact translation along the axis, `s (n . v)`, is beyond the largest number.
pub(crate) fn exp_scaled<T: Real>(xi: Twist3<T>, s: T) -> Displacement3<T> {
    let p = xi * s;
    let w = xi.angular;
    if p.is_finite() || w == Vector3::ZERO || !(xi.is_finite() && s.is_finite()) {
        return Displacement3::exp(p);
    }
    let k = w.max_abs().pow2_recip();
    let wk = (w * k).norm();
    let n = (w * k) / wk;
    let theta = wk * s / k;
    let theta = if theta.is_finite() {
        theta
    } else if theta > T::ZERO {
        T::MAX
    } else {
        -T::MAX
    };
    let v = xi.linear;
    let along = n.dot(v);
    let perp = v - n * along;
    let (sn, cs) = theta.sin_cos();
    let across = (perp * sn + n.cross(perp) * (T::ONE - cs)) * k / wk;
    let rotation = UnitQuaternion::from_axis_angle(UnitVector3::new_unchecked(n), theta);
    Displacement3::new(rotation, across + n * (along * s))
}

/// SE(3) ([`Displacement3`]) under the shared names of the [module map](crate::group), and its
/// Jacobians of exp as functions (the [`Twist3`] methods).
pub mod se3 {
    #[cfg(feature = "alloc")]
    use crate::{Displacement3, Result};
    use crate::{Real, Twist3};

    #[cfg(feature = "alloc")]
    pub use crate::rigid::calculus::{
        differentiate, integrate, integrate_steps, twist_from_samples, velocity,
    };
    #[cfg(feature = "alloc")]
    pub use crate::rigid::mean::{bi_invariant_mean, decoupled_mean};

    /// The bi-invariant mean of displacements, the exponential barycenter of SE(3)
    /// ([`bi_invariant_mean`]).
    ///
    /// ```
    /// use rotkit::{rigid::se3, Displacement3, Vector3};
    /// let d = [Vector3::new(1.0, 0.0, 0.0), Vector3::new(3.0, 2.0, 0.0)].map(Displacement3::from_translation);
    /// assert_eq!(se3::geodesic_mean(&d, None)?.translation(), Vector3::new(2.0, 1.0, 0.0));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[cfg(feature = "alloc")]
    #[doc(alias("group_mean", "exponential_barycenter"))]
    pub fn geodesic_mean<T: Real>(
        displacements: &[Displacement3<T>],
        weights: Option<&[T]>,
    ) -> Result<Displacement3<T>> {
        bi_invariant_mean(displacements, weights)
    }

    /// The same as [`geodesic_mean`] (the planar displacements' name).
    ///
    /// ```
    /// use rotkit::{rigid::se3, Displacement3, Vector3};
    /// let d = [Displacement3::from_translation(Vector3::new(2.0, 0.0, 0.0))];
    /// assert_eq!(se3::group_mean(&d, None)?, d[0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[cfg(feature = "alloc")]
    pub fn group_mean<T: Real>(
        displacements: &[Displacement3<T>],
        weights: Option<&[T]>,
    ) -> Result<Displacement3<T>> {
        bi_invariant_mean(displacements, weights)
    }

    /// The screw path `a exp(t log(a^-1 b))` ([`crate::rigid::interpolate::sclerp`]).
    ///
    /// ```
    /// use rotkit::{rigid::se3, Displacement3, Vector3};
    /// let b = Displacement3::from_translation(Vector3::new(2.0, 0.0, 0.0));
    /// assert_eq!(se3::interpolate(Displacement3::identity(), b, 0.5).translation(), Vector3::X);
    /// ```
    #[cfg(feature = "alloc")]
    #[doc(alias("sclerp", "slerp"))]
    #[must_use]
    pub fn interpolate<T: Real>(
        a: Displacement3<T>,
        b: Displacement3<T>,
        t: T,
    ) -> Displacement3<T> {
        crate::rigid::interpolate::sclerp(a, b, t)
    }

    /// The right Jacobian of exp ([`Twist3::right_jacobian`]).
    ///
    /// ```
    /// use rotkit::{rigid::se3, Twist3};
    /// let j = se3::right_jacobian(Twist3::<f64>::ZERO);
    /// assert!((0..6).all(|i| j[i][i] == 1.0));
    /// ```
    #[must_use]
    pub fn right_jacobian<T: Real>(xi: Twist3<T>) -> [[T; 6]; 6] {
        xi.right_jacobian()
    }

    /// The left Jacobian of exp ([`Twist3::left_jacobian`]).
    ///
    /// ```
    /// use rotkit::{rigid::se3, Twist3};
    /// let xi = Twist3::from_array([0.1, 0.2, 0.3, 1.0, 0.0, 0.0]);
    /// assert_eq!(se3::left_jacobian(xi), se3::right_jacobian(-xi));
    /// ```
    #[must_use]
    pub fn left_jacobian<T: Real>(xi: Twist3<T>) -> [[T; 6]; 6] {
        xi.left_jacobian()
    }

    /// The inverse of the right Jacobian ([`Twist3::right_jacobian_inverse`]).
    ///
    /// ```
    /// use rotkit::{group::TangentMap, rigid::se3, Twist3};
    /// let xi = Twist3::from_array([0.1, 0.2, 0.3, 1.0, 0.0, 0.0]);
    /// let p = se3::right_jacobian(xi).product(se3::right_jacobian_inverse(xi));
    /// assert!(p.max_abs_diff(TangentMap::<f64, Twist3>::identity()) < 1e-15);
    /// ```
    #[must_use]
    pub fn right_jacobian_inverse<T: Real>(xi: Twist3<T>) -> [[T; 6]; 6] {
        xi.right_jacobian_inverse()
    }

    /// The inverse of the left Jacobian ([`Twist3::left_jacobian_inverse`]).
    ///
    /// ```
    /// use rotkit::{group::TangentMap, rigid::se3, Twist3};
    /// let xi = Twist3::from_array([0.1, 0.2, 0.3, 1.0, 0.0, 0.0]);
    /// let p = se3::left_jacobian_inverse(xi).product(se3::left_jacobian(xi));
    /// assert!(p.max_abs_diff(TangentMap::<f64, Twist3>::identity()) < 1e-15);
    /// ```
    #[must_use]
    pub fn left_jacobian_inverse<T: Real>(xi: Twist3<T>) -> [[T; 6]; 6] {
        xi.left_jacobian_inverse()
    }
}
