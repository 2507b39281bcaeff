//! Calculus on the rotation group: the right and left Jacobians of the exponential map and
//! their inverses (Sola, Deray, Atchuthan, "A micro Lie theory for state estimation in
//! robotics", 2018, eqs. 143-146), and their coefficients. The group operations they go with
//! (`exp`, `log`, `boxplus`, `boxminus`, `adjoint`) are methods of
//! [`UnitQuaternion`](crate::UnitQuaternion); differentiating and integrating sampled motion
//! is in [`motion`](super::motion).
//!
//! With `V = hat(v)` and `t = |v|`:
//! `J_r(v) = I - a(t) V + b(t) V^2`, `J_r(v)^-1 = I + V / 2 + g(t) V^2`, `J_l(v) = J_r(-v)`, with
//! `a = (1 - cos t) / t^2`, `b = (t - sin t) / t^3`, `g = (1 - (t/2) cot(t/2)) / t^2`. Each
//! coefficient is evaluated by its Taylor series below `t = 1` (where the closed forms cancel)
//! and in closed form above.

use crate::{Matrix3, Real, Vector3};

// sum c_k x^k by Horner, coefficients from the highest power down.
fn horner<T: Real>(x: T, coeffs: &[f64]) -> T {
    coeffs
        .iter()
        .fold(T::ZERO, |acc, &c| acc * x + T::from_f64(c))
}

// Below these angles the series are used (truncated below 1e-20 relative there), because the
// closed forms cancel: `t - sin t` and `1 - (t/2) cot(t/2)` lose a factor 6 and 12 at t = 1.
// Above them the closed forms lose less than a factor 2. The derivative terms serve the spline,
// which needs no more than 1e-15.
const SERIES_BELOW: f64 = 1.0;
const LONG_SERIES_BELOW: f64 = 2.5;
// Above this length the Jacobians are formed on the direction v / |v|: the products
// `b v_i v_j` (b ~ 1 / t^2) lose b to underflow and overflow in t^2 well before f64::MAX; 2^30
// is far below both limits for f32 too, and the direction form is as accurate there.
const LONG_VECTOR: f64 = 1_073_741_824.0;

// Taylor coefficients in powers of t^2, highest first (computed exactly, rounded once).
// (t - sin t) / t^3 = sum (-1)^k t^2k / (2k+3)!
const B: [f64; 20] = [
    -2.989_310_827_142_404_6e-50,
    4.902_469_756_513_544e-47,
    -7.265_460_179_153_071e-44,
    9.677_592_958_631_89e-41,
    -1.151_633_562_077_195e-37,
    1.216_125_041_553_518e-34,
    -1.130_996_288_644_771_6e-31,
    9.183_689_863_795_546e-29,
    -6.446_950_284_384_474e-26,
    3.868_170_170_630_684e-23,
    -1.957_294_106_339_126_3e-20,
    8.220_635_246_624_33e-18,
    -2.811_457_254_345_520_6e-15,
    7.647_163_731_819_816e-13,
    -1.605_904_383_682_161_3e-10,
    2.505_210_838_544_172e-8,
    -2.755_731_922_398_589_3e-6,
    1.984_126_984_126_984e-4,
    -8.333_333_333_333_333e-3,
    1.666_666_666_666_666_6e-1,
];
// a'(t) / t = sum_{k>=1} (-1)^k 2k t^(2k-2) / (2k+2)!
const AP: [f64; 10] = [
    1.779_358_278_490_114_6e-20,
    -7.398_571_721_961_897e-18,
    2.499_073_114_973_796e-15,
    -6.691_268_265_342_339e-13,
    1.376_489_471_727_567e-10,
    -2.087_675_698_786_81e-8,
    2.204_585_537_918_871e-6,
    -1.488_095_238_095_238_2e-4,
    5.555_555_555_555_556e-3,
    -8.333_333_333_333_333e-2,
];
// b'(t) / t = sum_{k>=1} (-1)^k 2k t^(2k-2) / (2k+3)!
const BP: [f64; 10] = [
    7.736_340_341_261_368e-22,
    -3.523_129_391_410_427e-19,
    1.315_301_639_459_892_7e-16,
    -3.936_040_156_083_729e-14,
    9.176_596_478_183_78e-12,
    -1.605_904_383_682_161_5e-9,
    2.004_168_670_835_337_6e-7,
    -1.653_439_153_439_153_6e-5,
    7.936_507_936_507_937e-4,
    -1.666_666_666_666_666_6e-2,
];
// (1 - (t/2) cot(t/2)) / t^2 = sum_{k>=1} |B_2k| t^(2k-2) / (2k)!  (Bernoulli numbers)
const G: [f64; 26] = [
    6.247_076_741_820_743e-42,
    2.466_247_044_200_681e-40,
    9.736_353_072_646_691e-39,
    3.843_758_125_454_189e-37,
    1.517_454_884_468_290_3e-35,
    5.990_671_762_482_134e-34,
    2.365_022_415_700_63e-32,
    9.336_734_257_095_045e-31,
    3.685_994_940_665_310_3e-29,
    1.455_172_475_614_865e-27,
    5.744_790_668_872_202e-26,
    2.267_952_452_337_683e-24,
    8.953_517_427_037_546e-23,
    3.534_707_039_629_467e-21,
    1.395_446_468_581_252_2e-19,
    5.509_002_828_360_229_5e-18,
    2.174_868_698_558_062e-16,
    8.586_062_056_277_845e-15,
    3.389_680_296_322_582_7e-13,
    1.338_253_653_068_467_9e-11,
    5.284_190_138_687_493e-10,
    2.087_675_698_786_81e-8,
    8.267_195_767_195_768e-7,
    3.306_878_306_878_307e-5,
    1.388_888_888_888_889e-3,
    8.333_333_333_333_333e-2,
];

fn small<T: Real>(t: T) -> bool {
    t.abs() < T::from_f64(SERIES_BELOW)
}

/// `a(t) = (1 - cos t) / t^2`, computed as `(1/2) sinc^2(t/2)` (no cancellation anywhere).
///
/// ```
/// assert_eq!(rotkit::uses::calculus::coef_a(0.0_f64), 0.5);
/// ```
#[must_use]
#[inline]
pub fn coef_a<T: Real>(t: T) -> T {
    let h = t * T::HALF;
    if h == T::ZERO {
        return T::HALF;
    }
    let s = h.sin() / h;
    T::HALF * s * s
}

/// `b(t) = (t - sin t) / t^3` (`1/6` at 0).
///
/// ```
/// assert_eq!(rotkit::uses::calculus::coef_b(0.0_f64), 1.0 / 6.0);
/// ```
#[must_use]
#[inline]
pub fn coef_b<T: Real>(t: T) -> T {
    if t.abs() < T::from_f64(LONG_SERIES_BELOW) {
        return horner(t * t, &B);
    }
    // Divided in steps: t^3 overflows from |t| = 5.6e102 (f64), where b ~ 1 / t^2 does not.
    (T::ONE - t.sin() / t) / t / t
}

/// `g(t) = (1 - (t/2) cot(t/2)) / t^2` (`1/12` at 0), the coefficient of the inverse Jacobian;
/// valid for `|t| < 2 pi`.
///
/// ```
/// assert_eq!(rotkit::uses::calculus::coef_g(0.0_f64), 1.0 / 12.0);
/// ```
#[must_use]
#[inline]
pub fn coef_g<T: Real>(t: T) -> T {
    if t.abs() < T::from_f64(LONG_SERIES_BELOW) {
        return horner(t * t, &G);
    }
    let h = t * T::HALF;
    let (s, c) = h.sin_cos();
    (T::ONE - h * c / s) / (t * t)
}

/// `a'(t) / t` (`-1/12` at 0), for derivatives of the Jacobians.
///
/// ```
/// assert_eq!(rotkit::uses::calculus::coef_a_prime_over_t(0.0_f64), -1.0 / 12.0);
/// ```
#[must_use]
pub fn coef_a_prime_over_t<T: Real>(t: T) -> T {
    if small(t) {
        return horner(t * t, &AP);
    }
    let (s, c) = t.sin_cos();
    // (t sin t - 2 (1 - cos t)) / t^4, divided in steps so that nothing overflows for large t.
    ((s - T::TWO * (T::ONE - c) / t) / t) / (t * t)
}

/// `b'(t) / t` (`-1/60` at 0), for derivatives of the Jacobians.
///
/// ```
/// assert_eq!(rotkit::uses::calculus::coef_b_prime_over_t(0.0_f64), -1.0 / 60.0);
/// ```
#[must_use]
pub fn coef_b_prime_over_t<T: Real>(t: T) -> T {
    if small(t) {
        return horner(t * t, &BP);
    }
    let (s, c) = t.sin_cos();
    let t2 = t * t;
    // ((1 - cos t) - 3 (t - sin t) / t) / t^4, with 3 (t - sin t) not formed (it overflows).
    ((T::ONE - c) - T::from_f64(3.0) * (T::ONE - s / t)) / t2 / t2
}

/// `(d/dt J_r(v(t))) v'`: the term of the body angular acceleration
/// `w' = J_r(v) v'' + (d/dt J_r(v)) v'` that is quadratic in `v'`.
///
/// ```
/// use rotkit::{uses::calculus::right_jacobian_rate_term, Vector3};
/// // Zero when v' is parallel to v (a rotation about a fixed axis).
/// let v = Vector3::new(0.0, 0.0, 1.0);
/// assert_eq!(right_jacobian_rate_term(v, v * 2.0), Vector3::ZERO);
/// ```
#[must_use]
pub fn right_jacobian_rate_term<T: Real>(v: Vector3<T>, dv: Vector3<T>) -> Vector3<T> {
    let t = v.norm();
    if !small(t) {
        return rate_term_unit(v, dv);
    }
    let vd = v.dot(dv);
    let c1 = v.cross(dv);
    let c2 = v.cross(c1);
    // J_r = I - a V + b V^2; d/dt gives -a' t' V - a V' + b' t' V^2 + b (V' V + V V'), with
    // t' = (v . v') / t; applied to v', V' v' = 0.
    c1 * (-coef_a_prime_over_t(t) * vd)
        + c2 * (coef_b_prime_over_t(t) * vd)
        + dv.cross(c1) * coef_b(t)
}

// The same as right_jacobian_rate_term for |v| >= 1, on the direction n = v / |v| so that no
// product of |v|'s overflows: with v = t n the three terms are
// (n x v') (-A (n . v')) + n x (n x v') (B (n . v')) + v' x (n x v') C, where
// A = t^2 a'(t) / t, B = t^3 b'(t) / t and C = t b(t), all at most of order 1.
#[cold]
fn rate_term_unit<T: Real>(v: Vector3<T>, dv: Vector3<T>) -> Vector3<T> {
    let (n, t) = direction(v);
    let (s, c) = t.sin_cos();
    let a = (s - T::TWO * (T::ONE - c) / t) / t;
    let b = ((T::ONE - c) - T::from_f64(3.0) * (T::ONE - s / t)) / t;
    let cc = (T::ONE - s / t) / t;
    let nd = n.dot(dv);
    let c1 = n.cross(dv);
    c1 * (-a * nd) + n.cross(c1) * (b * nd) + dv.cross(c1) * cc
}

// (v / |v|, |v|) for v != 0, also where |v| overflows (then the length is taken as T::MAX: the
// coefficients that use it are at their limits there).
fn direction<T: Real>(v: Vector3<T>) -> (Vector3<T>, T) {
    let p = v.max_abs().pow2_recip();
    let u = v * p;
    (u / u.norm(), v.norm().min(T::MAX))
}

/// `sin(t) / t` (1 at 0).
fn sinc<T: Real>(t: T) -> T {
    if t == T::ZERO { T::ONE } else { t.sin() / t }
}

/// `(t/2) cot(t/2)` (1 at 0).
fn half_cot<T: Real>(t: T) -> T {
    let h = t * T::HALF;
    if h == T::ZERO {
        return T::ONE;
    }
    let (s, c) = h.sin_cos();
    h * c / s
}

// I + c1 V + c2 V^2 with V = hat(v), where `diag` is 1 - c2 |v|^2 computed without
// cancellation by the caller: V^2 = v v^T - |v|^2 I.
fn jacobian_form<T: Real>(v: Vector3<T>, c1: T, c2: T, diag: T) -> Matrix3<T> {
    let outer = Matrix3::from_col_vectors(v * (v.x * c2), v * (v.y * c2), v * (v.z * c2));
    Matrix3::IDENTITY.scale(diag) + v.hat().scale(c1) + outer
}

/// The right Jacobian of the exponential map, `J_r(v) = I - a V + b V^2`: for
/// `R(t) = R0 exp(v(t))` the body angular velocity is `J_r(v) v'`, and
/// `exp(v + dv) = exp(v) exp(J_r(v) dv)` to first order. The diagonal is formed as
/// `sin(t)/t + b v_i^2` (not `1 - b t^2 + ...`, which cancels at `t = pi`).
///
/// ```
/// use rotkit::{uses::calculus::right_jacobian, Matrix3, Vector3};
/// assert_eq!(right_jacobian(Vector3::<f64>::ZERO), Matrix3::IDENTITY);
/// ```
#[must_use]
#[inline]
pub fn right_jacobian<T: Real>(v: Vector3<T>) -> Matrix3<T> {
    let t = v.norm();
    if t > T::from_f64(LONG_VECTOR) {
        // On the direction n: V = t N, so -a V = -(a t) N and b V^2 = (b t^2) (n n^T - I),
        // with a t = (1 - cos t) / t and b t^2 = 1 - sin(t) / t (no t^2 to overflow).
        let (n, t) = direction(v);
        let (s, c) = t.sin_cos();
        return jacobian_form(n, -(T::ONE - c) / t, T::ONE - s / t, s / t);
    }
    jacobian_form(v, -coef_a(t), coef_b(t), sinc(t))
}

/// The left Jacobian, `J_l(v) = J_r(-v) = I + a V + b V^2 = R(v) J_r(v)`:
/// `exp(v + dv) = exp(J_l(v) dv) exp(v)` to first order.
///
/// ```
/// use rotkit::{uses::calculus::{left_jacobian, right_jacobian}, Vector3};
/// let v = Vector3::new(0.1_f64, 0.2, 0.3);
/// assert_eq!(left_jacobian(v), right_jacobian(-v));
/// ```
#[must_use]
#[inline]
pub fn left_jacobian<T: Real>(v: Vector3<T>) -> Matrix3<T> {
    right_jacobian(-v)
}

/// The inverse of the right Jacobian, `J_r(v)^-1 = I + V/2 + g(t) V^2` (for `|v| < 2 pi`), with
/// the diagonal formed as `(t/2) cot(t/2) + g v_i^2`.
///
/// ```
/// use rotkit::{uses::calculus::{right_jacobian, right_jacobian_inverse}, Vector3};
/// let v = Vector3::new(0.3_f64, -0.2, 0.9);
/// let p = right_jacobian(v) * right_jacobian_inverse(v);
/// assert!((p.get(0, 0) - 1.0).abs() < 1e-15 && p.get(0, 1).abs() < 1e-15);
/// ```
#[must_use]
#[inline]
pub fn right_jacobian_inverse<T: Real>(v: Vector3<T>) -> Matrix3<T> {
    let t = v.norm();
    if t > T::from_f64(LONG_VECTOR) {
        // On the direction: V / 2 = (t / 2) N, g V^2 = (g t^2) (n n^T - I).
        let (n, t) = direction(v);
        let h = half_cot(t);
        return jacobian_form(n, t * T::HALF, T::ONE - h, h);
    }
    jacobian_form(v, T::HALF, coef_g(t), half_cot(t))
}

/// The inverse of the left Jacobian, `J_l(v)^-1 = J_r(-v)^-1 = I - V/2 + g(t) V^2`.
///
/// ```
/// use rotkit::{uses::calculus::{left_jacobian, left_jacobian_inverse}, Vector3};
/// let v = Vector3::new(-1.0_f64, 2.0, 0.5);
/// let p = left_jacobian_inverse(v) * left_jacobian(v);
/// assert!((p.get(2, 2) - 1.0).abs() < 1e-15 && p.get(1, 0).abs() < 1e-15);
/// ```
#[must_use]
#[inline]
pub fn left_jacobian_inverse<T: Real>(v: Vector3<T>) -> Matrix3<T> {
    right_jacobian_inverse(-v)
}
