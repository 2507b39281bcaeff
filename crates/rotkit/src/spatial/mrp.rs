//! [`Mrp`]: modified Rodrigues parameters, `p = n tan(theta / 4)`.

use crate::vector::{dot2, two_prod, two_sum};
use crate::{Error, Real, Result, RotationMatrix, UnitQuaternion, Vector3};

/// A rotation as modified Rodrigues parameters `p = n tan(theta / 4) = u / (1 + w)`.
///
/// Any finite vector is a rotation; `p` and its shadow `-p / |p|^2` are the same rotation.
/// Conversions *to* MRPs take the shadow set so that `|p| <= 1` (`theta <= pi`).
///
/// ```
/// use rotkit::{Mrp, UnitQuaternion, UnitVector3};
/// let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::PI);
/// assert_eq!(Mrp::from_quaternion(q).vector().z, 1.0); // tan(pi/4)
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(transparent)]
pub struct Mrp<T = f64>(Vector3<T>);

impl<T: Real> Mrp<T> {
    /// From a vector; an error if it is not finite.
    ///
    /// ```
    /// assert!(rotkit::Mrp::new(rotkit::Vector3::new(0.1, 0.2, 0.3)).is_ok());
    /// ```
    pub fn new(p: Vector3<T>) -> Result<Self> {
        if p.is_finite() {
            Ok(Self(p))
        } else {
            Err(Error::NotFinite { what: "MRP" })
        }
    }

    /// From a vector the caller knows to be finite.
    ///
    /// ```
    /// let p = rotkit::Mrp::new_unchecked(rotkit::Vector3::new(0.1, 0.0, 0.0));
    /// assert_eq!(p.vector().x, 0.1);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new_unchecked(p: Vector3<T>) -> Self {
        Self(p)
    }

    /// The identity, `p = 0`.
    ///
    /// ```
    /// assert_eq!(rotkit::Mrp::<f64>::identity().vector(), rotkit::Vector3::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub fn identity() -> Self {
        Self(Vector3::ZERO)
    }

    /// The parameters `p`.
    ///
    /// ```
    /// assert_eq!(rotkit::Mrp::<f64>::identity().vector().x, 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn vector(self) -> Vector3<T> {
        self.0
    }

    /// The shadow parameters `-p / |p|^2`, the same rotation; `None` when they are not
    /// representable (the zero vector has no shadow, and one shorter than `1 / sqrt(MAX)` has
    /// an infinite one).
    ///
    /// ```
    /// let p = rotkit::Mrp::new(rotkit::Vector3::new(2.0, 0.0, 0.0))?;
    /// assert_eq!(p.shadow().unwrap().vector().x, -0.5);
    /// assert!(rotkit::Mrp::<f64>::identity().shadow().is_none());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn shadow(self) -> Option<Self> {
        let n = self.0.norm();
        if n == T::ZERO {
            return None;
        }
        let s = -(self.0 / n) / n;
        s.is_finite().then_some(Self(s))
    }

    /// The quaternion `((1 - |p|^2), 2 p) / (1 + |p|^2)`; for `|p| > 1` that of the shadow
    /// (`w >= 0`), `((|p|^2 - 1), -2 p) / (1 + |p|^2)`, without rounding the shadow. `|p|^2` is
    /// carried to twice the working precision (about 1 eps); huge or tiny `p` go through the
    /// short member of `{p, shadow}` so that nothing overflows.
    ///
    /// ```
    /// let p = rotkit::Mrp::new(rotkit::Vector3::new(0.0, 0.0, 1.0))?;
    /// assert_eq!(p.to_quaternion().to_wxyz(), [0.0, 0.0, 0.0, 1.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn to_quaternion(self) -> UnitQuaternion<T> {
        // ((1 - |p|^2), 2p) / (1 + |p|^2) with |p|^2 rounded: near a half turn (|p| = 1)
        // `1 - |p|^2` cancels, but its absolute error stays that of |p|^2 (about 1 eps), halved
        // by the denominator, so w is off by under 1 eps in the component measure
        // (docs/ACCURACY.md). For |p| > 1 the shadow's quaternion (w >= 0),
        // ((|p|^2 - 1), -2p) / (1 + |p|^2), without rounding the shadow.
        //
        // Branch-free, so that a loop over many MRPs vectorises (a branch to a cold path kept
        // it scalar, 6x the peers' time): beyond `big` (2^400 for f64, 2^40 for f32; below it
        // |p|^2 and 1 / (1 + |p|^2) stay normal) p is first scaled by `f` (2^-600, 2^-70, exact),
        // and the formula becomes ((g - |fp|^2), 2 fp f) / (g + |fp|^2) with g = f^2, which is
        // below rounding against |fp|^2 >= 2^-400 (2^-60) and is taken as 0.
        let f64_like = T::EPSILON < T::from_f64(1e-10);
        let (big, small_f) = if f64_like {
            (
                T::from_f64(f64::from_bits(((1023 + 400) as u64) << 52)),
                T::from_f64(f64::from_bits(((1023 - 600) as u64) << 52)),
            )
        } else {
            (
                T::from_f64(f64::from_bits(((1023 + 40) as u64) << 52)),
                T::from_f64(f64::from_bits(((1023 - 70) as u64) << 52)),
            )
        };
        // Plain comparisons (the NaN-aware `max` costs three instructions more per lane; an
        // MRP is finite).
        let v = self.0;
        let scaled = (v.x.abs() > big) | (v.y.abs() > big) | (v.z.abs() > big);
        let f = if scaled { small_f } else { T::ONE };
        let g = if scaled { T::ZERO } else { T::ONE };
        let p = self.0 * f;
        let n2 = p.norm_squared();
        // One division, then products: half an ulp more per component than four divisions
        // (w is near 0 where its relative error grows, so absolutely it stays small).
        let r = T::ONE / (g + n2);
        let t = g - n2;
        // The sign (w >= 0) as a factor, not a branch on the data.
        let s = if t < T::ZERO { -T::ONE } else { T::ONE };
        let w = t.abs() * r;
        let k = (T::TWO * s) * r;
        UnitQuaternion::from_wxyz_unchecked([w, (p.x * k) * f, (p.y * k) * f, (p.z * k) * f])
    }

    /// `self * rhs` (apply `rhs` first), without normalising in between: each MRP stands for
    /// the unnormalised quaternion `(1 - |p|^2, 2p)` of norm `1 + |p|^2` (exact up to the
    /// rounding of `1 - |p|^2`, taken from `|p|^2` in twice the working precision), their
    /// product `(W, V)` has norm `N = (1 + |p1|^2)(1 + |p2|^2)`, and the result is
    /// `V / (N + W)` (or the shadow `-V / (N - W)` when `W < 0`, so that `|p| <= 1`). Two
    /// divisions and a normalisation fewer than through unit quaternions.
    ///
    /// ```
    /// use rotkit::{Mrp, Vector3};
    /// let a: Mrp = Mrp::new(Vector3::new(0.4142135623730951, 0.0, 0.0))?; // a quarter turn about x
    /// let half = a.compose(a);
    /// assert!((half.vector().x.abs() - 1.0).abs() < 1e-15); // a half turn: |p| = 1 (either sign)
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn compose(self, rhs: Self) -> Self {
        // Beyond |p| = 4 (outside the canonical |p| <= 1, so rare) the products could
        // overflow: there through unit quaternions.
        let limit = T::from_f64(16.0);
        let (Some((n1, l1)), Some((n2, l2))) = (self.0.norm_squared_dd(), rhs.0.norm_squared_dd())
        else {
            return Self::from_quaternion(self.to_quaternion() * rhs.to_quaternion());
        };
        if n1 > limit || n2 > limit {
            return Self::from_quaternion(self.to_quaternion() * rhs.to_quaternion());
        }
        let (w1, v1) = ((T::ONE - n1) - l1, self.0 + self.0);
        let (w2, v2) = ((T::ONE - n2) - l2, rhs.0 + rhs.0);
        // The product's components in twice the working precision (each rounds once at the
        // end), and its norm N = (1 + |p1|^2)(1 + |p2|^2) likewise: the result then carries
        // about three roundings, where through unit quaternions it carried about ten.
        let (w, w_lo) = dot2([w1, -v1.x, -v1.y, -v1.z], [w2, v2.x, v2.y, v2.z]);
        let vx = dot2([v2.x, v1.x, v1.y, -v1.z], [w1, w2, v2.z, v2.y]);
        let vy = dot2([v2.y, v1.y, v1.z, -v1.x], [w1, w2, v2.x, v2.z]);
        let vz = dot2([v2.z, v1.z, v1.x, -v1.y], [w1, w2, v2.y, v2.x]);
        let (s1, e1) = two_sum(T::ONE, n1);
        let (s2, e2) = two_sum(T::ONE, n2);
        let (e1, e2) = (e1 + l1, e2 + l2);
        let (norm, norm_lo) = two_prod(s1, s2);
        let norm_lo = norm_lo + (s1 * e2 + e1 * s2);
        let v = Vector3::new(vx.0 + vx.1, vy.0 + vy.1, vz.0 + vz.1);
        // |W| <= N, so N + |W| does not cancel; W's sign picks the canonical sign.
        let (d, v, w_lo) = if w >= T::ZERO {
            (two_sum(norm, w), v, w_lo)
        } else {
            (two_sum(norm, -w), -v, -w_lo)
        };
        Self(v / (d.0 + (d.1 + (norm_lo + w_lo))))
    }

    // (axis p / |p| or zero, sin(t/2), cos(t/2)) with t = 4 atan |p|: what the Rodrigues kernels
    // take, from |p|^2 to twice the working precision as in `to_quaternion`.
    pub(crate) fn half_angle(self) -> (Vector3<T>, T, T) {
        let Some((n2, n2_lo)) = self.0.norm_squared_dd() else {
            let q = self.quaternion_scaled();
            let n = q.vector().norm();
            if n == T::ZERO {
                return (Vector3::ZERO, T::ZERO, T::ONE);
            }
            return (q.vector() / n, n, q.w());
        };
        let d = T::ONE + n2;
        let len = n2.sqrt();
        (self.0 / len, (len + len) / d, ((T::ONE - n2) - n2_lo) / d)
    }

    // The rotation matrix `I + (4 (1 - |p|^2) P + 8 P^2) / (1 + |p|^2)^2`, `P` the cross-product
    // matrix of p (Schaub and Junkins, "Analytical Mechanics of Space Systems", 2003, for the
    // active form): with `a = 4 w / d` (`w = cos(t/2)`, `d = 1 + |p|^2`) and `b = 8 / d^2`, off
    // the diagonal `b p_i p_j -+ a p_k`. On the diagonal, up to |t| = pi/2, `1 - b (p_j^2 +
    // p_k^2)`; beyond, `cos t + b p_i^2` with `b = (2 - 2 w^2) / |p|^2`, exact near pi where the
    // other forms lose the digits of `1 - cos t ~ 2`. No division by |p| (its rounding would
    // enter squared).
    pub(crate) fn rotation_matrix_direct(self) -> Option<RotationMatrix<T>> {
        let (n2, n2_lo) = self.0.norm_squared_dd()?;
        let p = self.0;
        let d = T::ONE + n2;
        let w = ((T::ONE - n2) - n2_lo) / d;
        let a = (w + w + w + w) / d;
        let (xx, yy, zz) = (p.x * p.x, p.y * p.y, p.z * p.z);
        let (b, diag);
        let w2 = w * w;
        if w2 + w2 >= T::ONE {
            b = T::from_f64(8.0) / (d * d);
            diag = [
                T::ONE - b * (yy + zz),
                T::ONE - b * (xx + zz),
                T::ONE - b * (xx + yy),
            ];
        } else {
            let c = w2 + w2 - T::ONE;
            b = (T::TWO - (w2 + w2)) / (n2 + n2_lo);
            diag = [c + b * xx, c + b * yy, c + b * zz];
        }
        let (xy, xz, yz) = (p.x * p.y * b, p.x * p.z * b, p.y * p.z * b);
        let (ax, ay, az) = (p.x * a, p.y * a, p.z * a);
        Some(RotationMatrix::from_rows_unchecked([
            [diag[0], xy - az, xz + ay],
            [xy + az, diag[1], yz - ax],
            [xz - ay, yz + ax, diag[2]],
        ]))
    }

    // Huge or tiny p, where |p|^2 or its error term over- or underflows: through the short
    // member of {p, shadow}.
    #[cold]
    fn quaternion_scaled(self) -> UnitQuaternion<T> {
        // Any |p| > 1 has a finite shadow, shorter than 1.
        let p = match self.shadow() {
            Some(s) if self.0.norm() > T::ONE => s.0,
            _ => self.0,
        };
        let n2 = p.norm_squared();
        let d = T::ONE + n2;
        let two_p = p + p;
        UnitQuaternion::from_wxyz_unchecked([
            (T::ONE - n2) / d,
            two_p.x / d,
            two_p.y / d,
            two_p.z / d,
        ])
    }

    /// The MRPs of a quaternion, `u / (1 + w)` with the canonical sign `w >= 0` (so `|p| <= 1`).
    ///
    /// ```
    /// use rotkit::{Mrp, UnitQuaternion};
    /// assert_eq!(Mrp::from_quaternion(UnitQuaternion::<f64>::identity()).vector().norm(), 0.0);
    /// ```
    #[must_use]
    #[inline]
    pub fn from_quaternion(q: UnitQuaternion<T>) -> Self {
        if q.w() == T::ZERO {
            // A half turn: |p| = 1 either way; the canonical sign decides (rare, predictable).
            let q = q.canonical();
            return Self(q.vector() / (T::ONE + q.w()));
        }
        // The canonical sign folded into one reciprocal, sign(w) / (1 + |w|), and three
        // products: no branch on the data, half an ulp more than three divisions.
        let s = if q.w() < T::ZERO { -T::ONE } else { T::ONE };
        let k = s / (T::ONE + q.w().abs());
        Self(q.vector() * k)
    }

    #[doc(alias = "inv")]
    /// The inverse, `-p`.
    ///
    /// ```
    /// let p = rotkit::Mrp::new(rotkit::Vector3::new(0.1, 0.0, 0.0))?;
    /// assert_eq!(p.inverse().vector().x, -0.1);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Self {
        Self(-self.0)
    }
}

impl<T: Real> TryFrom<Vector3<T>> for Mrp<T> {
    type Error = Error;
    fn try_from(v: Vector3<T>) -> Result<Self> {
        Self::new(v)
    }
}

#[cfg(test)]
mod tests {
    use super::Mrp;
    use crate::Vector3;

    // The rescaled lane of `to_quaternion` (|p| beyond 2^400, or 2^40 for f32): the shadow's
    // quaternion (1, -2 p / |p|^2), to an ulp, and the unscaled lane just below the switch.
    #[test]
    fn huge_mrps_give_the_shadow_quaternion() {
        let close = |a: f64, b: f64| (a - b).abs() <= 2.0 * f64::EPSILON * b.abs().max(1e-300);
        for (p, e) in [
            ([1e300, 0.0, 0.0], [1.0, -2e-300, 0.0, 0.0]),
            ([3e200, 4e200, 0.0], [1.0, -0.24e-200, -0.32e-200, 0.0]),
            ([0.0, 0.0, -f64::MAX], [1.0, 0.0, 0.0, 2.0 / f64::MAX]),
            ([0.0, 1e120, 0.0], [1.0, 0.0, -2e-120, 0.0]),
        ] {
            let q = Mrp::new(Vector3::new(p[0], p[1], p[2]))
                .unwrap()
                .to_quaternion();
            let q = q.to_wxyz();
            assert!((0..4).all(|i| close(q[i], e[i])), "{p:?}: {q:?}");
        }
        let q = Mrp::new(Vector3::new(1e30f32, 0.0, 0.0))
            .unwrap()
            .to_quaternion();
        let [w, x, y, z] = q.to_wxyz();
        assert_eq!((w, y, z), (1.0, 0.0, 0.0));
        assert!((x + 2e-30).abs() <= 2.0 * f32::EPSILON * 2e-30, "{x}");
    }
}
