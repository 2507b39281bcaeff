//! [`Twist3`]: spatial twists `(w, v)`, the Lie algebra `se(3)`: velocities of a moving body,
//! and the exponential coordinates of rigid displacements ([`Displacement3`]).

use crate::uses::calculus::coef_b;
use crate::{Displacement3, Error, Matrix3, Real, Result, Vector3};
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

// ---- Jacobians of the exponential map ---------------------------------------------------

// Taylor coefficients in powers of theta^2, highest first (exact rationals rounded once):
// c3 = (theta^2 + 2 cos theta - 2) / (2 theta^4) = sum_{k>=2} (-1)^k theta^(2k-4) / (2k)!
const C3: [f64; 18] = [
    -1.911963205040282e-45,
    2.6882202662866363e-42,
    -3.387157535521162e-39,
    3.8003907548547434e-36,
    -3.7699876288159054e-33,
    3.279889237069838e-30,
    -2.4795962632247976e-27,
    1.6117375710961184e-24,
    -8.896791392450574e-22,
    4.110317623312165e-19,
    -1.5619206968586225e-16,
    4.779477332387385e-14,
    -1.1470745597729725e-11,
    2.08767569878681e-09,
    -2.755731922398589e-07,
    2.48015873015873e-05,
    -0.001388888888888889,
    0.041666666666666664,
];
// c4 = (2 theta - 3 sin theta + theta cos theta) / (2 theta^5)
//    = sum_{k>=2} (-1)^k (k - 1) theta^(2k-4) / (2k+1)!
const C4: [f64; 18] = [
    -8.824445561724379e-46,
    1.2351282304560222e-42,
    -1.5484148733811025e-39,
    1.7274503431157927e-36,
    -1.7025750581749252e-33,
    1.4702951752382032e-30,
    -1.1020427836554655e-27,
    7.091645312822921e-25,
    -3.868170170630684e-22,
    1.7615646957052136e-19,
    -6.576508197299464e-17,
    1.9680200780418645e-14,
    -4.58829823909189e-12,
    8.029521918410807e-10,
    -1.0020843354176688e-07,
    8.267195767195768e-06,
    -0.0003968253968253968,
    0.008333333333333333,
];
// Below this angle the series (the closed forms of c2, c3, c4 cancel by factors up to 25 at
// 1 rad, at most 4 at 2.5 rad; the series' terms stay below their sum's size up to here).
const SERIES_BELOW: f64 = 2.5;

fn horner<T: Real>(x: T, coeffs: &[f64]) -> T {
    coeffs
        .iter()
        .fold(T::ZERO, |acc, &c| acc * x + T::from_f64(c))
}

// Q(v, w) of the SE(3) left Jacobian (Barfoot and Furgale 2014, "Associating uncertainty with three-dimensional poses"; Sola, Deray,
// Atchuthan 2018, appendix on SE(3)), with V = hat(v), W = hat(w), theta = |w|:
// Q = V/2 + c2 (WV + VW + WVW) + c3 (WWV + VWW - 3 WVW) + c4 (WVWW + WWVW),
// c2 = (theta - sin) / theta^3, c3 and c4 above. Above 2.5 rad on the direction n = w / theta,
// with the coefficients times the powers of theta (all bounded: no overflow for large theta).
fn q_block<T: Real>(w: Vector3<T>, v: Vector3<T>) -> Matrix3<T> {
    let theta = w.norm();
    let (n, k2, k2b, k3, k4) = if theta < T::from_f64(SERIES_BELOW) {
        let x = theta * theta;
        let c2 = coef_b(theta);
        (w, c2, c2, horner(x, &C3), horner(x, &C4))
    } else {
        let n = direction(w);
        let t = theta.min(T::MAX);
        let (s, c) = t.sin_cos();
        let sinc = s / t;
        // c2 theta, c2 theta^2, c3 theta^2, c4 theta^3.
        (
            n,
            (T::ONE - sinc) / t,
            T::ONE - sinc,
            T::HALF + (c - T::ONE) / t / t,
            (T::TWO + c - T::from_f64(3.0) * sinc) * T::HALF / t,
        )
    };
    let (wm, vm) = (n.hat(), v.hat());
    let wv = wm * vm;
    let vw = vm * wm;
    let wvw = wm * vw;
    let wwv = wm * wv;
    let vww = vw * wm;
    let wvww = wvw * wm;
    let wwvw = wm * wvw;
    vm.scale(T::HALF)
        + (wv + vw).scale(k2)
        + wvw.scale(k2b - T::from_f64(3.0) * k3)
        + (wwv + vww).scale(k3)
        + (wvww + wwvw).scale(k4)
}

// v / |v| for v != 0, also where |v| overflows.
fn direction<T: Real>(v: Vector3<T>) -> Vector3<T> {
    let u = v * v.max_abs().pow2_recip();
    u / u.norm()
}

fn blocks<T: Real>(a: Matrix3<T>, b: Matrix3<T>, c: Matrix3<T>) -> [[T; 6]; 6] {
    // [[a, 0], [b, c]]
    let (a, b, c) = (a.to_rows(), b.to_rows(), c.to_rows());
    let mut m = [[T::ZERO; 6]; 6];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = a[i][j];
            m[i + 3][j] = b[i][j];
            m[i + 3][j + 3] = c[i][j];
        }
    }
    m
}

impl<T: Real> Twist3<T> {
    /// The left Jacobian of the SE(3) exponential (Sola, Deray, Atchuthan, "A micro Lie theory
    /// for state estimation in robotics", 2018, appendix on SE(3), in the angular-first order):
    /// `exp(xi + d) = exp(J_l(xi) d) exp(xi)` to first order, by rows,
    /// `[[J_l(w), 0], [Q(v, w), J_l(w)]]` with `J_l(w)` the rotation group's left Jacobian
    /// ([`crate::uses::calculus::left_jacobian`]) and `Q` the block given there (Barfoot and
    /// Furgale 2014), whose coefficients are
    /// evaluated by their series below 2.5 rad (no cancellation) and in closed form above.
    ///
    /// ```
    /// use rotkit::{Displacement3, Twist3};
    /// let xi = Twist3::from_array([0.3, -0.2, 0.5, 1.0, 2.0, -1.0]);
    /// let d = Twist3::from_array([1e-7, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// let lhs = Displacement3::exp(xi + d) * Displacement3::exp(xi).inverse();
    /// let j = xi.left_jacobian();
    /// let jd: Vec<f64> = (0..6).map(|i| j[i][0] * 1e-7).collect();
    /// let got = lhs.log().to_array();
    /// assert!((0..6).all(|i| (got[i] - jd[i]).abs() < 1e-13));
    /// ```
    #[must_use]
    pub fn left_jacobian(self) -> [[T; 6]; 6] {
        let j = crate::uses::calculus::left_jacobian(self.angular);
        blocks(j, q_block(self.angular, self.linear), j)
    }

    /// The right Jacobian of the SE(3) exponential, `J_r(xi) = J_l(-xi)`:
    /// `exp(xi + d) = exp(xi) exp(J_r(xi) d)` to first order.
    ///
    /// ```
    /// use rotkit::Twist3;
    /// let xi = Twist3::from_array([0.3, -0.2, 0.5, 1.0, 2.0, -1.0]);
    /// assert_eq!(xi.right_jacobian(), (-xi).left_jacobian());
    /// ```
    #[must_use]
    pub fn right_jacobian(self) -> [[T; 6]; 6] {
        (-self).left_jacobian()
    }

    /// The inverse of the left Jacobian (for `|w| < 2 pi`):
    /// `[[J_l(w)^-1, 0], [-J_l(w)^-1 Q J_l(w)^-1, J_l(w)^-1]]`.
    ///
    /// ```
    /// use rotkit::Twist3;
    /// let xi = Twist3::from_array([0.3, -0.2, 0.5, 1.0, 2.0, -1.0]);
    /// let (j, ji) = (xi.left_jacobian(), xi.left_jacobian_inverse());
    /// let p = |i: usize, k: usize| (0..6).map(|m| j[i][m] * ji[m][k]).sum::<f64>();
    /// assert!((0..6).all(|i| (0..6).all(|k| (p(i, k) - if i == k { 1.0 } else { 0.0 }).abs() < 1e-15)));
    /// ```
    #[must_use]
    pub fn left_jacobian_inverse(self) -> [[T; 6]; 6] {
        let ji = crate::uses::calculus::left_jacobian_inverse(self.angular);
        let q = q_block(self.angular, self.linear);
        blocks(ji, -(ji * q * ji), ji)
    }

    /// The inverse of the right Jacobian, `J_r(xi)^-1 = J_l(-xi)^-1`.
    ///
    /// ```
    /// use rotkit::Twist3;
    /// let xi = Twist3::from_array([0.3, -0.2, 0.5, 1.0, 2.0, -1.0]);
    /// assert_eq!(xi.right_jacobian_inverse(), (-xi).left_jacobian_inverse());
    /// ```
    #[must_use]
    pub fn right_jacobian_inverse(self) -> [[T; 6]; 6] {
        (-self).left_jacobian_inverse()
    }
}
