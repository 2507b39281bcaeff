//! Point-set registration: the rigid displacement (Kabsch) or similarity (Umeyama) that best
//! maps one weighted point set onto another.
//!
//! Both centre the sets on their weighted centroids and fit the rotation of the centred sets
//! with Wahba's solver ([`crate::uses::align`]: SVD, Newton refinement on the loss), so
//! reflections (`det <= 0`) give the best proper rotation and ill-conditioned sets are fitted
//! to the accuracy of their data. Well-conditioned sets take a fast path of two passes over
//! the points (three for the similarity); the rest, and any input the fast path's checks
//! decline, the careful one, where each set is scaled by a power of two first (exact), so
//! coordinates anywhere in the finite range work.

use alloc::vec::Vec;

use super::align::{
    align_determined, fast_newton, ldexp, log2_floor, svd_rotation, well_conditioned,
};
use super::svd3::svd3;
use crate::{Displacement3, Error, Matrix3, Real, Result, UnitQuaternion, Vector3};

/// The result of [`register_rigid`] or [`register_similarity`]: `to_i ~ s R from_i + t`.
///
/// ```
/// use rotkit::{uses::register::register_rigid, Vector3};
/// // Points on a line: the rotation about it is not determined, and the flag says so.
/// let from: Vec<Vector3> = (0..4).map(|i| Vector3::X * f64::from(i)).collect();
/// let to: Vec<Vector3> = from.iter().map(|p| *p + Vector3::Y).collect();
/// let fit = register_rigid(&from, &to, None)?;
/// assert!(!fit.determined && fit.rssd < 1e-15);
/// assert!((fit.transform_point(Vector3::X * 2.0) - to[2]).norm() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Registration<T: Real = f64> {
    /// The rotation `R` and translation `t`.
    pub displacement: Displacement3<T>,
    /// The scale `s` (exactly 1 for [`register_rigid`]; positive).
    pub scale: T,
    /// `sqrt(sum w_i |s R from_i + t - to_i|^2)` at the fit, summed from the residuals of the
    /// centred sets (so a translation far larger than the spread costs no accuracy).
    pub rssd: T,
    /// Whether the rotation is determined: `false` when the centred points are all on one line
    /// through the centroid (or all at it) to working precision, in either set. Then the
    /// rotation about that line is arbitrary: the smallest rotation taking the heaviest point's
    /// direction in `from` to its direction in `to` is returned (the identity when a set has no
    /// spread at all), and the translation and scale fit that rotation.
    pub determined: bool,
}

impl<T: Real> Registration<T> {
    /// Maps a point of the `from` set's frame: `s R p + t`.
    ///
    /// ```
    /// use rotkit::{uses::register::register_similarity, Vector3};
    /// let from = [Vector3::ZERO, Vector3::X, Vector3::Y, Vector3::Z];
    /// let to = from.map(|p| p * 2.0 + Vector3::new(1.0, 0.0, 0.0));
    /// let fit = register_similarity(&from, &to, None)?;
    /// assert!((fit.transform_point(Vector3::Z) - to[3]).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn transform_point(self, p: Vector3<T>) -> Vector3<T> {
        self.displacement.rotation().rotate(p) * self.scale + self.displacement.translation()
    }

    /// The inverse map, `p -> R^T (p - t) / s`, with its rssd (`rssd / s`: each residual is
    /// the forward one mapped back). For exact data it is the registration of `to` onto
    /// `from`; for noisy data a similarity fit is not symmetric (Umeyama's loss is measured in
    /// `to`), a rigid one is.
    ///
    /// Errors: the inverse scale, translation or rssd overflows ([`Error::TooLarge`]).
    ///
    /// ```
    /// use rotkit::{uses::register::register_rigid, Vector3};
    /// let from: [Vector3; 3] = [Vector3::ZERO, Vector3::X, Vector3::Y];
    /// let to = from.map(|p| p + Vector3::Z);
    /// let back = register_rigid(&from, &to, None)?.inverse()?;
    /// assert!((back.transform_point(to[1]) - from[1]).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn inverse(self) -> Result<Self> {
        let scale = T::ONE / self.scale;
        let d = self.displacement.inverse();
        let t = d.translation() * scale;
        let rssd = self.rssd * scale;
        if !(scale.is_finite() && t.is_finite() && rssd.is_finite()) {
            return Err(Error::TooLarge {
                what: "inverse of the registration (its scale 1/s)",
                value: scale.to_f64(),
                limit: T::MAX.to_f64(),
            });
        }
        Ok(Self {
            displacement: Displacement3::new(d.rotation(), t),
            scale,
            rssd,
            determined: self.determined,
        })
    }
}

/// The rigid displacement that best maps `from` onto `to` (`to_i ~ R from_i + t`, least
/// squares, weighted; Kabsch's problem), with `R` a proper rotation.
///
/// Method: weighted centroids in two passes, the second by compensated sums of the points
/// less the first (so each centred point carries only its own rounding, and the centroid is
/// a double-word `hi + lo`); `R` from Wahba's problem on the centred sets (Markley's SVD of
/// `B = sum w (to_i - c_to)(from_i - c_from)^T` with the `det` correction, then Newton
/// refinement on the loss from the residuals); `t = c_to - R c_from`. When B's singular values
/// say the fit is well conditioned (`(s0 + s1) / (s1 + s2) <= 1024`) and the magnitudes are
/// moderate, B comes from the first pass (about the first points) and a single Newton step,
/// with the Hessian from B's singular values, from the second: two passes in all, the rssd
/// from the second by the step's quadratic model. Otherwise the careful path scales the sets
/// and runs [`crate::uses::align::align_vectors`]' refinement. Exact data come back exact to a
/// few eps at any scale and weight ratio on either path.
///
/// Errors: unequal lengths ([`Error::WrongLength`]), fewer than 3 points
/// ([`Error::TooFewSamples`]), a non-finite coordinate ([`Error::NotFinite`]), a negative,
/// NaN or infinite weight ([`Error::BadWeight`]), weights summing to zero
/// ([`Error::ZeroTotalWeight`]), a translation or rssd beyond the largest finite number
/// ([`Error::TooLarge`]). Points on a line give [`Registration::determined`] `false`.
///
/// ```
/// use rotkit::{uses::register::register_rigid, Displacement3, Twist3, Vector3};
/// let d = Displacement3::exp(Twist3::from_array([0.1, 0.2, 0.3, 1.0, 2.0, 3.0]));
/// let from = [Vector3::ZERO, Vector3::X, Vector3::Y, Vector3::new(1.0, 1.0, 1.0)];
/// let to = from.map(|p| d.transform_point(p));
/// let fit = register_rigid(&from, &to, None)?;
/// assert!(fit.displacement.rotation().angle_to(d.rotation()) < 1e-15);
/// assert!((fit.displacement.translation() - d.translation()).norm() < 1e-15);
/// assert!(fit.rssd < 1e-15 && fit.scale == 1.0 && fit.determined);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn register_rigid<T: Real>(
    from: &[Vector3<T>],
    to: &[Vector3<T>],
    weights: Option<&[T]>,
) -> Result<Registration<T>> {
    register(from, to, weights, false)
}

/// The similarity that best maps `from` onto `to` (`to_i ~ s R from_i + t`, least squares in
/// `to`, weighted): Umeyama, "Least-squares estimation of transformation parameters between
/// two point patterns", IEEE PAMI 13(4), 1991.
///
/// The rotation is that of [`register_rigid`] (the scale does not change it); the scale is
/// Umeyama's `tr(D S) / sigma_from^2`, written as `sum w (R a_i).b_i / sum w |a_i|^2` over the
/// centred points (equal at the optimum, and with no cancellation for data that fit), and
/// `t = c_to - s R c_from`.
///
/// Errors: those of [`register_rigid`], and `from` with no spread (every point at its
/// centroid: [`Error::ZeroNorm`]) or a scale that is not positive and finite (a `to` with no
/// spread, or uncorrelated with `from`: [`Error::OutOfRange`]).
///
/// ```
/// use rotkit::{uses::register::register_similarity, UnitQuaternion, UnitVector3, Vector3};
/// let r: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::new(1.0, 1.0, 0.0)?, 0.5);
/// let from = [Vector3::ZERO, Vector3::X, Vector3::Y, Vector3::Z];
/// let to = from.map(|p| r * p * 3.0 + Vector3::new(0.0, 0.0, 5.0));
/// let fit = register_similarity(&from, &to, None)?;
/// assert!((fit.scale - 3.0).abs() < 1e-14 && fit.rssd < 1e-14);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn register_similarity<T: Real>(
    from: &[Vector3<T>],
    to: &[Vector3<T>],
    weights: Option<&[T]>,
) -> Result<Registration<T>> {
    register(from, to, weights, true)
}

/// The checks, in the documented order; the weights scaled by a power of two to a largest in
/// `[1, 2)` (the fit depends only on their ratios), and that power's exponent, made even so
/// that its square root is exact.
fn check<T: Real>(
    from: &[Vector3<T>],
    to: &[Vector3<T>],
    weights: Option<&[T]>,
) -> Result<(Vec<T>, i32)> {
    let n = from.len();
    if to.len() != n {
        return Err(Error::WrongLength {
            what: "target points",
            expected: n,
            got: to.len(),
        });
    }
    if let Some(w) = weights {
        if w.len() != n {
            return Err(Error::WrongLength {
                what: "weights",
                expected: n,
                got: w.len(),
            });
        }
    }
    if n < 3 {
        return Err(Error::TooFewSamples {
            what: "point-set registration",
            needed: 3,
            got: n,
        });
    }
    if !(from.iter().all(|p| p.is_finite()) && to.iter().all(|p| p.is_finite())) {
        return Err(Error::NotFinite {
            what: "points to register",
        });
    }
    let raw = |i: usize| weights.map_or(T::ONE, |w| w[i]);
    let mut top = T::ZERO;
    for i in 0..n {
        let w = raw(i);
        // (Written to catch NaN too.)
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(w >= T::ZERO && w <= T::MAX) {
            return Err(Error::BadWeight {
                index: i,
                weight: w.to_f64(),
            });
        }
        if w > top {
            top = w; // (not `max`, whose NaN handling chains the iterations)
        }
    }
    if top == T::ZERO {
        return Err(Error::ZeroTotalWeight);
    }
    let mut ew = log2_floor(top);
    ew += ew & 1;
    let w = match weights {
        None => alloc::vec![T::ONE; n],
        Some(w) if ew == 0 => w.to_vec(),
        Some(w) => w.iter().map(|x| ldexp(*x, -ew)).collect(),
    };
    Ok((w, ew))
}

/// A compensated sum: the running sum and its accumulated error, each addition's error
/// exact by Knuth's branch-free two-sum (Ogita, Rump, Oishi's Sum2: as accurate as if
/// computed in twice the precision, then rounded).
#[derive(Clone, Copy)]
struct Sum<T: Real>(T, T);

impl<T: Real> Sum<T> {
    fn add(&mut self, x: T) {
        let s = self.0 + x;
        let bb = s - self.0;
        self.1 += (self.0 - (s - bb)) + (x - bb);
        self.0 = s;
    }
    fn value(self) -> T {
        self.0 + self.1
    }
}

/// Sums of `w_i v_i` (componentwise, compensated) and of `w_i`, over the points of non-zero
/// weight; `w` is in `[0, 2)` and `v` at most 4 in magnitude, so nothing overflows.
fn weighted_mean<T: Real>(v: &[Vector3<T>], w: &[T]) -> Vector3<T> {
    let (mut x, mut y, mut z, mut total) = (
        Sum(T::ZERO, T::ZERO),
        Sum(T::ZERO, T::ZERO),
        Sum(T::ZERO, T::ZERO),
        Sum(T::ZERO, T::ZERO),
    );
    for (p, &wi) in v.iter().zip(w) {
        if wi != T::ZERO {
            x.add(wi * p.x);
            y.add(wi * p.y);
            z.add(wi * p.z);
            total.add(wi);
        }
    }
    let total = total.value();
    Vector3::new(x.value() / total, y.value() / total, z.value() / total)
}

/// `v 2^k` (exact unless subnormal): one multiplication by the power of two where it is
/// representable in both f32 and f64 (`|k| <= 100`), else [`ldexp`]'s steps.
fn scale_vec<T: Real>(v: Vector3<T>, k: i32) -> Vector3<T> {
    if k == 0 {
        return v;
    }
    if (-100..=100).contains(&k) {
        return v * T::from_f64(f64::from_bits(((k + 1023) as u64) << 52));
    }
    Vector3::new(ldexp(v.x, k), ldexp(v.y, k), ldexp(v.z, k))
}

/// The exponent of the largest coordinate over the points of non-zero weight (0 for none).
fn top_exponent<T: Real>(v: &[Vector3<T>], w: &[T]) -> Option<i32> {
    let big = v
        .iter()
        .zip(w)
        .filter(|(_, wi)| **wi != T::ZERO)
        .fold(T::ZERO, |m, (p, _)| m.max(p.max_abs()));
    (big > T::ZERO).then(|| log2_floor(big))
}

/// A point set centred on its weighted centroid: `points[i] 2^exp` is the centred point,
/// `(hi + lo) 2^cexp` the centroid.
struct Centred<T: Real> {
    points: Vec<Vector3<T>>,
    exp: i32,
    hi: Vector3<T>,
    lo: Vector3<T>,
    cexp: i32,
    /// Some point of non-zero weight is off the centroid.
    spread: bool,
}

impl<T: Real> Centred<T> {
    /// Two passes: the centroid `c1` of the set scaled to a largest coordinate in [1, 2)
    /// (compensated, so to a few eps of the largest coordinate), the points less `c1` (each
    /// difference rounded once, relative to itself), then their own centroid `m` (now to a few
    /// eps of the spread) taken off again. The centred points carry only their own roundings;
    /// a single pass would shift them all by `c1`'s rounding, which is eps times the distance
    /// of the set from the origin and can be far above the spread. Finally the centred points
    /// are rescaled to a largest coordinate in [1, 2).
    fn new(v: &[Vector3<T>], w: &[T]) -> Self {
        let cexp = top_exponent(v, w).unwrap_or(0);
        // (Points of zero weight take no part: zero here, so that one far outside the range
        // of the others cannot overflow.)
        let scaled: Vec<Vector3<T>> = v
            .iter()
            .zip(w)
            .map(|(p, wi)| {
                if *wi == T::ZERO {
                    Vector3::ZERO
                } else {
                    scale_vec(*p, -cexp)
                }
            })
            .collect();
        let hi = weighted_mean(&scaled, w);
        let mut points: Vec<Vector3<T>> = scaled.iter().map(|p| *p - hi).collect();
        let lo = weighted_mean(&points, w);
        for (p, wi) in points.iter_mut().zip(w) {
            *p = if *wi == T::ZERO {
                Vector3::ZERO
            } else {
                *p - lo
            };
        }
        let (exp, spread) = match top_exponent(&points, w) {
            Some(e) => (e, true),
            None => (0, false),
        };
        for p in &mut points {
            *p = scale_vec(*p, -exp);
        }
        Centred {
            points,
            exp: exp + cexp,
            hi,
            lo,
            cexp,
            spread,
        }
    }
}

fn too_large<T: Real>(what: &'static str, value: T) -> Error {
    Error::TooLarge {
        what,
        value: value.to_f64(),
        limit: T::MAX.to_f64(),
    }
}

fn register<T: Real>(
    from: &[Vector3<T>],
    to: &[Vector3<T>],
    weights: Option<&[T]>,
    similarity: bool,
) -> Result<Registration<T>> {
    let sized = to.len() == from.len() && weights.is_none_or(|w| w.len() == from.len());
    if sized && from.len() >= 3 {
        if let Some(fit) = register_fast(from, to, weights, similarity) {
            return Ok(fit);
        }
    }
    register_careful(from, to, weights, similarity)
}

/// The careful path of [`register`]: every input, checked in the documented order.
fn register_careful<T: Real>(
    from: &[Vector3<T>],
    to: &[Vector3<T>],
    weights: Option<&[T]>,
    similarity: bool,
) -> Result<Registration<T>> {
    let (w, ew) = check(from, to, weights)?;
    let a = Centred::new(from, &w);
    let b = Centred::new(to, &w);
    if similarity && !a.spread {
        return Err(Error::ZeroNorm {
            what: "the source points' spread about their centroid (needed for the scale)",
        });
    }
    // The rotation of the centred sets: b_i ~ R a_i (align_vectors fits its first set as R
    // times its second). Without spread in a set, or with B = sum w b a^T exactly zero (the
    // sets' nonzero points on disjoint points), every rotation fits equally: identity.
    let (rotation, mut determined) = if a.spread && b.spread {
        match align_determined(&b.points, &a.points, Some(&w)) {
            // Renormalised: the fit's quaternion can be 5 eps off unit for weights near 1e301.
            Ok((fit, det)) => (fit.rotation.renormalize(), det),
            Err(Error::ZeroNorm { .. }) => (UnitQuaternion::IDENTITY, false),
            Err(e) => return Err(e),
        }
    } else {
        (UnitQuaternion::IDENTITY, false)
    };
    determined &= a.spread && b.spread;
    let ra: Vec<Vector3<T>> = a.points.iter().map(|p| rotation.rotate(*p)).collect();
    // The scale in the centred units (b ~ s' R a, s = s' 2^(b.exp - a.exp)), and the exponent
    // of `s R a` in those units: for the rigid fit s' = 1 with R a in units 2^a.exp.
    let (s_unit, ra_exp) = if similarity {
        let (mut num, mut den) = (Sum(T::ZERO, T::ZERO), Sum(T::ZERO, T::ZERO));
        for i in 0..w.len() {
            num.add(w[i] * ra[i].dot(b.points[i]));
            den.add(w[i] * a.points[i].norm_squared());
        }
        let s_unit = num.value() / den.value();
        let scale = ldexp(s_unit, b.exp - a.exp);
        if !(scale > T::ZERO && scale <= T::MAX) {
            return Err(Error::OutOfRange {
                what: if s_unit > T::ZERO {
                    "fitted scale (beyond the floating-point range)"
                } else {
                    "fitted scale (the target points have no spread or do not follow the source)"
                },
                value: scale.to_f64(),
                low: 0.0,
                high: T::MAX.to_f64(),
            });
        }
        (s_unit, b.exp)
    } else {
        (T::ONE, a.exp)
    };
    let scale = if similarity {
        ldexp(s_unit, b.exp - a.exp)
    } else {
        T::ONE
    };
    let translation = translation(rotation, s_unit, ra_exp, &a, &b)?;
    let rssd = rssd(&ra, &b, &w, s_unit, ra_exp, ew)?;
    Ok(Registration {
        displacement: Displacement3::new(rotation, translation),
        scale,
        rssd,
        determined,
    })
}

/// `t = c_to - s R c_from`, both terms brought to one exponent first (no intermediate over-
/// or underflow), the centroids' two parts each; `s R a` is in units `2^ra_exp` after the
/// factor `s_unit` (see [`register`]).
fn translation<T: Real>(
    rotation: UnitQuaternion<T>,
    s_unit: T,
    ra_exp: i32,
    a: &Centred<T>,
    b: &Centred<T>,
) -> Result<Vector3<T>> {
    let rc_exp = ra_exp - a.exp + a.cexp; // s R c_from = s' R (hi + lo) 2^rc_exp
    let big = b.cexp.max(rc_exp);
    let part = |v: Vector3<T>, k: i32| scale_vec(v, k - big);
    let (rh, rl) = (
        rotation.rotate(a.hi) * s_unit,
        rotation.rotate(a.lo) * s_unit,
    );
    let t = (part(b.hi, b.cexp) - part(rh, rc_exp)) + (part(b.lo, b.cexp) - part(rl, rc_exp));
    let translation = scale_vec(t, big);
    if translation.is_finite() {
        Ok(translation)
    } else {
        Err(too_large(
            "translation of the registration",
            translation.max_abs(),
        ))
    }
}

/// The fast path of [`register`], `None` where it does not apply (then the careful path
/// runs, and reports any error): every coordinate and weight finite, no weight negative, the
/// fit well conditioned ([`well_conditioned`]: `(s0 + s1) / (s1 + s2) <= 1024` from B's
/// singular values) with `s1 + s2` at least `MIN_POSITIVE / eps^4` (so the gradient's terms
/// and the squared residuals, `eps` and `eps^2` of B's, stay normal), B's rounding about
/// the first points within `64 eps (s0 + s1)` (see the test after pass 2), and every result
/// finite. Nothing is scaled: an overflow anywhere gives an infinity or NaN that one of those
/// tests catches (a NaN fails every comparison, and each test is written to fail then).
/// Two passes for the rigid fit, nothing stored:
/// 1. the checks (a non-finite coordinate makes a sum NaN), plain weighted sums for the
///    first centroids `hi` (an anchor only: `lo` takes off what they miss, the centroid being
///    `hi + lo`) and B about the first points `y` (`B = B_y - W (c_b - y_b)(c_a - y_a)^T`
///    exactly; it needs only enough accuracy to start Newton within its reach, and a start
///    outside it falls back, so the cancellation of a far first point costs nothing);
/// 2. the second centroids `lo` of `d = p - hi` by compensated sums (as [`Centred::new`]: the
///    translation carries their accuracy), and the gain's gradient at Markley's optimum from
///    the residuals `sigma R d_a - d_b` (`sigma` the similarity's scale estimate, 1 for the
///    rigid fit, so that they are small for data that fit: no cancellation), corrected
///    exactly for `lo` (`g = sum w r_d x d_b - W r_lo x lo_b`, since `sum w d = W lo`); one
///    Newton step ([`fast_newton`]) then makes the fit as accurate as the careful path's
///    refinement (B's rounding times the condition would otherwise be the error);
/// 3. for the similarity only, the scale as the careful path forms it, and the residuals at
///    the fit for the rssd (the rigid fit's rssd comes from the second pass; see below).
fn register_fast<T: Real>(
    from: &[Vector3<T>],
    to: &[Vector3<T>],
    weights: Option<&[T]>,
    similarity: bool,
) -> Option<Registration<T>> {
    let n = from.len();
    let weight = |i: usize| weights.map_or(T::ONE, |w| w[i]);
    let (ya, yb) = (from[0], to[0]);
    let (mut wmin, mut total) = (T::ZERO, T::ZERO);
    let (mut pa, mut pb) = (Vector3::ZERO, Vector3::ZERO);
    let mut cols = [Vector3::ZERO; 3];
    let mut yaa = T::ZERO;
    for i in 0..n {
        let (p, q, wi) = (from[i], to[i], weight(i));
        if wi < wmin {
            wmin = wi;
        }
        // (No test for a zero weight: its terms are zeros for finite points. A non-finite
        // coordinate or weight makes `pa` or `pb` infinite or NaN, even at weight zero, as
        // `0 inf` is NaN: that is the check of the input's finiteness; a sum beyond the
        // range is a false alarm that only costs the careful path.)
        pa += p * wi;
        pb += q * wi;
        total += wi;
        let (da, db) = (p - ya, (q - yb) * wi);
        cols[0] += db * da.x;
        cols[1] += db * da.y;
        cols[2] += db * da.z;
        // (For the similarity's scale, and for the test of B's rounding after pass 2.)
        yaa += wi * da.norm_squared();
    }
    if !(pa.is_finite() && pb.is_finite() && total.is_finite() && wmin >= T::ZERO) {
        return None;
    }
    let (hi_a, hi_b) = (pa / total, pb / total);
    let (ea, eb) = (hi_a - ya, (hi_b - yb) * total);
    let bm = Matrix3::from_col_vectors(
        cols[0] - eb * ea.x,
        cols[1] - eb * ea.y,
        cols[2] - eb * ea.z,
    );
    let svd = svd3(&bm).ok()?;
    let eps2 = T::EPSILON * T::EPSILON;
    if !well_conditioned(&svd, T::MIN_POSITIVE / (eps2 * eps2)) {
        return None;
    }
    let sigma = if similarity {
        (svd.s[0] + svd.s[1] + svd.s[2]) / (yaa - total * ea.norm_squared())
    } else {
        T::ONE
    };
    if !(sigma > T::ZERO && sigma.is_finite()) {
        return None;
    }
    let q0 = svd_rotation(&svd).ok()?;
    let m0 = q0.to_rotation_matrix().matrix().scale(sigma);
    let zero = Sum(T::ZERO, T::ZERO);
    let (mut sa, mut sb) = ([zero; 3], [zero; 3]);
    let (mut g, mut l0) = (Vector3::ZERO, T::ZERO);
    for i in 0..n {
        let wi = weight(i);
        let (da, db) = (from[i] - hi_a, to[i] - hi_b);
        sa[0].add(wi * da.x);
        sa[1].add(wi * da.y);
        sa[2].add(wi * da.z);
        sb[0].add(wi * db.x);
        sb[1].add(wi * db.y);
        sb[2].add(wi * db.z);
        let r = m0 * da - db;
        g += r.cross(db) * wi;
        l0 += wi * r.norm_squared();
    }
    // B about `y` carries the rounding of its terms, eps sum w |p - y_a| |q - y_b|, below
    // eps sqrt(yaa ybb) (Cauchy-Schwarz; ybb = sum w |q - y_b|^2). That is a few s0 when `y`
    // is among the points, but swamps B when `y` is far from them and (nearly) weightless:
    // then the SVD, its Hessian and the conditioning test are noise, and a noise Hessian far
    // above the true one makes Newton's step look small (rotations 1-3 rad off on exact
    // data). ybb without a sum of its own: `sum w |q - hi_b|^2` is at most
    // `(sqrt(l0) + sigma sqrt(yaa))^2` (q - hi_b = m0 (p - hi_a) - r, and `hi_a` is nearer
    // the centroid than `y_a`), plus `W |hi_b - y_b|^2`. Within 64 (s0 + s1) that rounding
    // is under 2^16 eps of s1 + s2 (with the conditioning test).
    let (ra, ma) = (yaa.sqrt(), sigma * yaa.sqrt());
    let hb = hi_b - yb;
    let ybb = (l0.sqrt() + ma) * (l0.sqrt() + ma) + total * hb.norm_squared();
    // (Written to be true for NaN too.)
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if !(ra * ybb.sqrt() <= T::from_f64(64.0) * (svd.s[0] + svd.s[1])) {
        return None;
    }
    let mean = |s: [Sum<T>; 3]| Vector3::new(s[0].value(), s[1].value(), s[2].value()) / total;
    let (lo_a, lo_b) = (mean(sa), mean(sb));
    let k = m0 * lo_a - lo_b;
    let g = (g - k.cross(lo_b) * total) / sigma;
    let (q, delta) = fast_newton(q0, &svd, g).ok()??;
    let rotation = q.canonical().renormalize();
    // The rigid fit's rssd without a further pass: the loss at q0 (`sum w |r_d - k|^2 =
    // sum w |r_d|^2 - W |k|^2`, as `sum w r_d = W k`) less the step's gain, exactly
    // `2 delta.g - delta^T H delta = delta.g` for Newton's step on the loss's quadratic
    // expansion (H = U diag(s1 + s2, s0 + s2, s0 + s1) U^T); the rest is `O(|delta|^3 |B|)`,
    // below `eps^(9/4) |B|` for steps up to `eps^(3/4)`, far under the rounding of the
    // residuals' squares. (Its cancellation, for exact data whose start is a few eps off,
    // costs `eps` of the loss at q0, which is itself at the rounding level.)
    let quarter = T::EPSILON.sqrt() * T::EPSILON.sqrt().sqrt();
    if !similarity && delta.norm() <= quarter {
        // (Written to be true for NaN too.)
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(l0 >= T::MIN_POSITIVE / T::EPSILON) {
            // Squares near underflow (or all zero: exact data whose residuals vanish, rare):
            // the careful path's scaled sum.
            return None;
        }
        let loss = l0 - total * k.norm_squared() - delta.dot(g);
        if !loss.is_finite() {
            return None;
        }
        return fast_fit(
            rotation,
            T::ONE,
            loss.max(T::ZERO).sqrt(),
            [hi_a, lo_a, hi_b, lo_b],
        );
    }
    let r = rotation.to_rotation_matrix().matrix();
    let s_unit = if similarity {
        let (mut num, mut den) = (zero, zero);
        for i in 0..n {
            let wi = weight(i);
            let a = (from[i] - hi_a) - lo_a;
            let b = (to[i] - hi_b) - lo_b;
            num.add(wi * (r * a).dot(b));
            den.add(wi * a.norm_squared());
        }
        let s_unit = num.value() / den.value();
        if !(s_unit > T::ZERO && s_unit <= T::MAX) {
            return None; // (the careful path says which error)
        }
        s_unit
    } else {
        T::ONE
    };
    let mk = r.scale(s_unit);
    let shift = mk * lo_a - lo_b;
    let mut sum = T::ZERO;
    for i in 0..n {
        let res = (mk * (from[i] - hi_a) - (to[i] - hi_b)) - shift;
        sum += weight(i) * res.norm_squared();
    }
    if !(sum >= T::MIN_POSITIVE / T::EPSILON && sum.is_finite()) {
        return None; // squares near underflow (or all zero): the careful path's scaled sum
    }
    fast_fit(rotation, s_unit, sum.sqrt(), [hi_a, lo_a, hi_b, lo_b])
}

/// The fast path's result: the translation from the two-part centroids `[hi_a, lo_a, hi_b,
/// lo_b]` (unscaled sets: exponents 0) for the fitted rotation and scale.
fn fast_fit<T: Real>(
    rotation: UnitQuaternion<T>,
    scale: T,
    rssd: T,
    [hi_a, lo_a, hi_b, lo_b]: [Vector3<T>; 4],
) -> Option<Registration<T>> {
    let centroid = |hi, lo| Centred {
        points: Vec::new(),
        exp: 0,
        hi,
        lo,
        cexp: 0,
        spread: true,
    };
    let (a, b) = (centroid(hi_a, lo_a), centroid(hi_b, lo_b));
    let translation = translation(rotation, scale, 0, &a, &b).ok()?;
    Some(Registration {
        displacement: Displacement3::new(rotation, translation),
        scale,
        rssd,
        determined: true,
    })
}

/// `sqrt(sum w |s R a_i - b_i|^2)` from the centred residuals (`ra` = `R a_i` in units
/// `2^ra_exp` after the factor `s_unit`), each term `sqrt(w) |r_i|` at one common exponent,
/// then their norm relative to the largest (no over- or underflow of the squares).
fn rssd<T: Real>(
    ra: &[Vector3<T>],
    b: &Centred<T>,
    w: &[T],
    s_unit: T,
    ra_exp: i32,
    ew: i32,
) -> Result<T> {
    let e = ra_exp.max(b.exp);
    let terms: Vec<T> = (0..w.len())
        .map(|i| {
            let r = scale_vec(ra[i] * s_unit, ra_exp - e) - scale_vec(b.points[i], b.exp - e);
            r.norm() * w[i].sqrt()
        })
        .collect();
    let big = terms.iter().fold(T::ZERO, |m, x| m.max(*x));
    let mut sum = T::ZERO;
    if big > T::ZERO {
        for x in &terms {
            let x = *x / big;
            sum += x * x;
        }
    }
    let rssd = ldexp(big * sum.sqrt(), e + ew / 2);
    if rssd.is_finite() {
        Ok(rssd)
    } else {
        Err(too_large("root sum of squared distances", rssd))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::uses::test_lcg::Lcg;

    /// A set of `n` points spread `(1, thin, thin)` about `offset`, and its image under a
    /// random similarity (scale `s`) plus noise; weights in [0.5, 2].
    fn set(
        g: &mut Lcg,
        n: usize,
        thin: f64,
        offset: f64,
        s: f64,
        noise: f64,
    ) -> (Vec<Vector3>, Vec<Vector3>, Vec<f64>, UnitQuaternion) {
        let q = UnitQuaternion::new_normalize(g.f(), g.f(), g.f(), g.f()).unwrap();
        let t = g.v() * 3.0;
        let o = g.v() * offset;
        let from: Vec<Vector3> = (0..n)
            .map(|_| {
                let v = g.v();
                Vector3::new(v.x, v.y * thin, v.z * thin) + o
            })
            .collect();
        let to = from
            .iter()
            .map(|p| q.rotate(*p) * s + t + g.v() * noise)
            .collect();
        let w = (0..n).map(|_| 1.25 + 0.75 * g.f()).collect();
        (from, to, w, q)
    }

    // The fast path is taken for well-conditioned sets, and agrees with the careful path to
    // within their roundings: rotation and translation to a few eps, rssd and scale to a
    // few eps relative (or of the data's rounding for exact data).
    #[test]
    fn fast_path_agrees_with_the_careful_path() {
        let eps = f64::EPSILON;
        let mut g = Lcg(11);
        let mut taken = 0;
        for case in 0..240 {
            let n = [3, 4, 10, 100, 1000][case % 5];
            let noise = [0.0, 1e-9, 1e-3, 0.1][case / 5 % 4];
            let sim = case / 20 % 2 == 1;
            let offset = [0.0, 1.0, 1e3][case / 40 % 3];
            let s = if sim { 2.5 } else { 1.0 };
            let (from, to, w, q) = set(&mut g, n, 0.5, offset, s, noise);
            let Some(fast) = register_fast(&from, &to, Some(&w), sim) else {
                continue;
            };
            taken += 1;
            let slow = register_careful(&from, &to, Some(&w), sim).unwrap();
            assert!(fast.determined && slow.determined);
            let (rf, rs) = (fast.displacement.rotation(), slow.displacement.rotation());
            assert!(
                rf.angle_to(rs) <= 8.0 * eps,
                "case {case}: {}",
                rf.angle_to(rs)
            );
            // (The data's own rounding, eps of the offset, moves the optimum from q.)
            assert!(
                rf.angle_to(q) <= 1e-12 * (1.0 + offset) + 50.0 * noise,
                "case {case}"
            );
            let size = offset * 2.0 + 3.0 * s + 2.0;
            let dt = (fast.displacement.translation() - slow.displacement.translation()).norm();
            assert!(dt <= 16.0 * eps * size, "case {case}: {dt}");
            assert!((fast.scale - slow.scale).abs() <= 8.0 * eps * slow.scale);
            let floor = 16.0 * eps * s * (n as f64 * 2.0).sqrt();
            assert!(
                (fast.rssd - slow.rssd).abs() <= 1e-12 * slow.rssd + floor,
                "case {case}: {} {}",
                fast.rssd,
                slow.rssd
            );
        }
        assert!(taken > 200, "{taken}");
    }

    // Ill-conditioned sets, exactly fitting ones (zero residuals), non-finite or negative
    // input and extreme magnitudes leave the fast path to the careful one, which gives the
    // documented answer.
    #[test]
    fn fast_path_declines_what_it_cannot_do_and_the_careful_path_answers() {
        let mut g = Lcg(12);
        let mut switched = [0usize; 2];
        // Across the switch: thinner sets are more ill-conditioned; both sides are fitted to
        // the careful path's accuracy.
        for k in 0..60 {
            let thin = 10f64.powf(-(k as f64) / 6.0);
            let (from, to, w, q) = set(&mut g, 20, thin, 1.0, 1.0, 0.0);
            let fast = register_fast(&from, &to, Some(&w), false);
            switched[usize::from(fast.is_some())] += 1;
            let fit = register_rigid(&from, &to, Some(&w)).unwrap();
            let cond = 1.0 / (thin * thin);
            let err = fit.displacement.rotation().angle_to(q) / f64::EPSILON;
            assert!(err <= 8.0 + 4.0 * cond, "thin {thin}: {err} eps");
        }
        assert!(switched[0] > 10 && switched[1] > 10, "{switched:?}");
        let (from, to, w, _) = set(&mut g, 10, 1.0, 0.0, 1.0, 0.0);
        // Collinear: not determined, and said so.
        let line: Vec<Vector3> = (0..5).map(|i| Vector3::X * f64::from(i)).collect();
        assert!(register_fast(&line, &line, None, false).is_none());
        assert!(!register_rigid(&line, &line, None).unwrap().determined);
        // Zero residuals: the careful path's scaled rssd.
        let cube: [Vector3; 4] = [Vector3::ZERO, Vector3::X, Vector3::Y, Vector3::Z];
        assert!(register_fast(&cube, &cube, None, false).is_none());
        // A non-finite point of zero weight, a NaN or negative weight: errors.
        let mut bad = from.clone();
        bad[3] = Vector3::new(f64::INFINITY, 0.0, 0.0);
        let mut w0 = w.clone();
        w0[3] = 0.0;
        assert!(register_fast(&bad, &to, Some(&w0), false).is_none());
        assert!(matches!(
            register_rigid(&bad, &to, Some(&w0)),
            Err(Error::NotFinite { .. })
        ));
        for x in [f64::NAN, -1.0, f64::INFINITY] {
            let mut wb = w.clone();
            wb[2] = x;
            assert!(register_fast(&from, &to, Some(&wb), false).is_none());
            assert!(matches!(
                register_rigid(&from, &to, Some(&wb)),
                Err(Error::BadWeight { index: 2, .. })
            ));
        }
        // Squares beyond the range, or below it: scaled by the careful path.
        for k in [1e200, 1e-200] {
            let big: Vec<Vector3> = from.iter().map(|p| *p * k).collect();
            let tb: Vec<Vector3> = to.iter().map(|p| *p * k).collect();
            assert!(register_fast(&big, &tb, Some(&w), false).is_none());
            let fit = register_rigid(&big, &tb, Some(&w)).unwrap();
            let small = register_rigid(&from, &to, Some(&w)).unwrap();
            let d = fit.displacement.rotation();
            assert!(d.angle_to(small.displacement.rotation()) < 1e-14);
        }
    }

    #[test]
    fn fast_path_in_f32() {
        let mut g = Lcg(13);
        for _ in 0..50 {
            let (from, to, _, q) = set(&mut g, 50, 0.7, 1.0, 1.0, 0.0);
            let (from, to): (Vec<Vector3<f32>>, Vec<Vector3<f32>>) = (
                from.iter().map(|p| p.cast()).collect(),
                to.iter().map(|p| p.cast()).collect(),
            );
            let fit = register_fast(&from, &to, None, false).expect("fast path");
            let slow = register_careful(&from, &to, None, false).unwrap();
            let r = fit.displacement.rotation();
            assert!(r.angle_to(slow.displacement.rotation()) <= 8.0 * f32::EPSILON);
            // (The data's own rounding to f32 moves the optimum by about eps.)
            assert!(r.cast::<f64>().angle_to(q) <= 1e-6);
        }
    }
}
