//! Means of planar rotations and displacements, and smoothing by a moving mean.
//!
//! Which mean, and why:
//! - [`circular_mean`] of rotations: the normalised sum of the unit complex numbers
//!   `(cos t_i, sin t_i)`, the chordal L2 mean (it minimises `sum w_i |R - R_i|_F^2`). Closed
//!   form, cheap, robust; undefined when the vectors cancel (two opposite angles).
//! - [`intrinsic_mean`] of rotations: the arc-length (Karcher) mean, `sum w_i (t_i - t) = 0`
//!   with each difference taken the short way round; unique when the angles lie in an open
//!   half circle. It is the rotation part of the group mean.
//! - [`chordal_mean`] of displacements: the circular mean of the rotations plus the arithmetic
//!   mean of the translations. What most people mean by "the average pose"; it does not depend
//!   on the fixed frame (`mean(g d_i) = g mean(d_i)`), but it does depend on the body
//!   reference point: the translations are where each body's origin is.
//! - [`group_mean`] of displacements: the bi-invariant mean, `mean(g d_i h) = g mean(d_i) h`,
//!   the exponential barycenter `sum w_i log(m^-1 d_i) = 0` of V. Arsigny, X. Pennec and
//!   N. Ayache, "Bi-invariant means in Lie groups" (INRIA RR-5885, 2006) and X. Pennec and
//!   V. Arsigny, "Exponential barycenters of the canonical Cartan connection and invariant
//!   means on Lie groups" (2013). SE(2) has no bi-invariant metric, so no distance is
//!   minimised; this is the mean that commutes with every change of frame on either side.
//!
//! Weights are optional (`None` is equal weights); they must be finite and non-negative with a
//! positive total. Errors: [`Error::EmptyInput`], [`Error::WrongLength`] (weights),
//! [`Error::BadWeight`], [`Error::ZeroTotalWeight`], [`Error::MeanUndefined`] (the angles
//! cancel), [`Error::NotConverged`].

use crate::{Displacement2, Error, Real, Result, Rotation2, Vector2};

/// The largest number of fixed-point iterations of [`intrinsic_mean`] (in practice 2 to 4).
const MAX_ITERATIONS: usize = 64;

/// Checked weights: `scale * w_i` sum to `total` (the scale, an exact power of two, keeps
/// huge weights from overflowing the sum).
#[derive(Clone, Copy)]
struct Weights<'a, T> {
    w: Option<&'a [T]>,
    scale: T,
    total: T,
}

impl<T: Real> Weights<'_, T> {
    #[inline]
    fn get(&self, i: usize) -> T {
        self.w.map_or(T::ONE, |w| w[i] * self.scale)
    }
}

/// Checks the weights: finite, non-negative, as many as the items, with a positive total.
fn check_weights<'a, T: Real>(
    n: usize,
    weights: Option<&'a [T]>,
    what: &'static str,
) -> Result<Weights<'a, T>> {
    if n == 0 {
        return Err(Error::EmptyInput { what });
    }
    let Some(w) = weights else {
        return Ok(Weights {
            w: None,
            scale: T::ONE,
            total: T::from_f64(n as f64),
        });
    };
    if w.len() != n {
        return Err(Error::WrongLength {
            what: "weights",
            expected: n,
            got: w.len(),
        });
    }
    let mut largest = T::ZERO;
    for (index, &wi) in w.iter().enumerate() {
        if !(wi.is_finite() && wi >= T::ZERO) {
            return Err(Error::BadWeight {
                index,
                weight: wi.to_f64(),
            });
        }
        largest = largest.max(wi);
    }
    if largest == T::ZERO {
        return Err(Error::ZeroTotalWeight);
    }
    let scale = largest.pow2_recip();
    let total = w.iter().fold(T::ZERO, |s, &wi| s + wi * scale);
    Ok(Weights {
        w: Some(w),
        scale,
        total,
    })
}

// The weighted resultant of the unit complex numbers, normalised; an error when it cancels to
// within its rounding error.
fn circular<T: Real>(
    n: usize,
    rotation: impl Fn(usize) -> Rotation2<T>,
    w: Weights<'_, T>,
) -> Result<Rotation2<T>> {
    let (mut c, mut s) = (T::ZERO, T::ZERO);
    for i in 0..n {
        let (r, w) = (rotation(i), w.get(i));
        c += w * r.cos();
        s += w * r.sin();
    }
    let resultant = c.hypot(s) / w.total;
    // The sum's rounding error is at most about (n + 2) eps of the total weight.
    if resultant <= T::EPSILON * T::from_f64((n + 2) as f64) {
        return Err(Error::MeanUndefined {
            resultant: resultant.to_f64(),
        });
    }
    Rotation2::from_cos_sin(c, s)
}

/// The circular (chordal L2) mean of rotations: the normalised weighted sum of
/// `(cos t_i, sin t_i)`, `atan2(sum w_i sin t_i, sum w_i cos t_i)`.
///
/// Error [`Error::MeanUndefined`] (with the resultant length over the total weight) when the
/// sum vanishes to within rounding, e.g. for two opposite angles.
///
/// ```
/// use rotkit::{planar::mean::circular_mean, Rotation2};
/// use std::f64::consts::PI;
/// // Across the +-pi seam the mean is pi, not 0.
/// let r = [Rotation2::from_angle(PI - 0.1), Rotation2::from_angle(-PI + 0.1)];
/// assert!((circular_mean(&r, None)?.angle().abs() - PI).abs() < 1e-15);
/// assert!(circular_mean(&[Rotation2::from_angle(0.0), Rotation2::from_angle(PI)], None).is_err());
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn circular_mean<T: Real>(
    rotations: &[Rotation2<T>],
    weights: Option<&[T]>,
) -> Result<Rotation2<T>> {
    let w = check_weights(rotations.len(), weights, "rotations")?;
    circular(rotations.len(), |i| rotations[i], w)
}

// The arc-length mean by fixed-point iteration from the circular mean: m <- m R(sum w_i
// (t_i - m) / W), the differences the short way round. Once every difference is on its final
// branch one step is exact, so this converges in a few steps.
fn intrinsic<T: Real>(
    n: usize,
    rotation: impl Fn(usize) -> Rotation2<T>,
    w: Weights<'_, T>,
) -> Result<Rotation2<T>> {
    let mut m = circular(n, &rotation, w)?;
    let tol = T::EPSILON * T::TWO;
    let mut last = T::MAX;
    for _ in 0..MAX_ITERATIONS {
        let mut sum = T::ZERO;
        for i in 0..n {
            sum += w.get(i) * m.angle_to(rotation(i));
        }
        let step = sum / w.total;
        m = Rotation2::from_angle(step).mul_rotation(m);
        let size = step.abs();
        if size <= tol || (size >= last && size <= T::EPSILON * T::from_f64(64.0)) {
            return Ok(m);
        }
        last = size;
    }
    Err(Error::NotConverged {
        what: "intrinsic mean of the angles (are they spread over more than a half circle?)",
        iterations: MAX_ITERATIONS,
        residual: last.to_f64(),
    })
}

/// The intrinsic (arc-length, Karcher) mean of rotations: the angle `m` with
/// `sum w_i (t_i - m) = 0`, each difference taken the short way round, found by fixed-point
/// iteration from the circular mean. Unique when the angles lie in an open half circle; for
/// wider spreads it finds a local mean or reports [`Error::NotConverged`].
///
/// ```
/// use rotkit::{planar::mean::intrinsic_mean, Rotation2};
/// let r: [Rotation2; 3] = [0.0, 0.1, 0.5].map(Rotation2::from_angle);
/// assert!((intrinsic_mean(&r, None)?.angle() - 0.2).abs() < 1e-16);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn intrinsic_mean<T: Real>(
    rotations: &[Rotation2<T>],
    weights: Option<&[T]>,
) -> Result<Rotation2<T>> {
    let w = check_weights(rotations.len(), weights, "rotations")?;
    intrinsic(rotations.len(), |i| rotations[i], w)
}

/// The chordal mean of displacements: the [circular mean](circular_mean) of the rotations and
/// the arithmetic mean of the translations (see the [module notes](self) for what it does and
/// does not depend on).
///
/// ```
/// use rotkit::{planar::mean::chordal_mean, Displacement2};
/// let d: [Displacement2; 2] = [Displacement2::from_pose(0.0, 0.0, 0.2)?, Displacement2::from_pose(2.0, 4.0, -0.2)?];
/// let [dx, dy, theta] = chordal_mean(&d, None)?.to_pose();
/// assert!((dx - 1.0).abs() < 1e-15 && (dy - 2.0).abs() < 1e-15 && theta.abs() < 1e-16);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn chordal_mean<T: Real>(
    displacements: &[Displacement2<T>],
    weights: Option<&[T]>,
) -> Result<Displacement2<T>> {
    let n = displacements.len();
    let w = check_weights(n, weights, "displacements")?;
    let r = circular(n, |i| displacements[i].rotation(), w)?;
    // Summed scaled by a power of two (exact) to a largest component in [1, 4), so no partial
    // sum overflows; and, as the exact mean lies within the data's range in each component,
    // clamped to it (weights w_i / W that round to a sum above 1 could otherwise carry a mean
    // of translations near the largest number past it).
    let largest = displacements
        .iter()
        .fold(T::ZERO, |m, d| m.max(d.translation().max_abs()));
    let scale = largest.pow2_recip();
    let (mut t, mut lo, mut hi) = (
        Vector2::ZERO,
        Vector2::new(T::MAX, T::MAX),
        Vector2::new(-T::MAX, -T::MAX),
    );
    for (i, d) in displacements.iter().enumerate() {
        let ti = d.translation();
        t += ti * scale * (w.get(i) / w.total);
        (lo, hi) = (
            Vector2::new(lo.x.min(ti.x), lo.y.min(ti.y)),
            Vector2::new(hi.x.max(ti.x), hi.y.max(ti.y)),
        );
    }
    let t = t * (T::ONE / scale);
    let t = Vector2::new(t.x.max(lo.x).min(hi.x), t.y.max(lo.y).min(hi.y));
    Ok(Displacement2::new(r, t))
}

/// The bi-invariant group mean of displacements (the exponential barycenter,
/// `sum w_i log(m^-1 d_i) = 0`; see the [module notes](self)): `mean(g d_i h) = g mean(d_i) h`
/// for any displacements `g`, `h`.
///
/// Method: the rotation part of the condition involves the angles alone, so the rotation is the
/// [intrinsic mean](intrinsic_mean) of the angles. With it fixed, the translation part is
/// linear: writing `log(m^-1 d_i) = (z_i (u_i - u), phi_i)` with `phi_i` the angle of
/// `m^-1 d_i`, `u_i = R_m^T t_i`, `u = R_m^T t_m` and `z_i` the complex number of
/// `V^-1(phi_i) = [[a_i, phi_i/2], [-phi_i/2, a_i]]` (`a_i = (phi_i/2) cot(phi_i/2)`), it gives
/// `u = sum w_i z_i u_i / sum w_i z_i`, solved exactly, no iteration.
///
/// ```
/// use rotkit::{planar::mean::group_mean, Displacement2, Vector2};
/// // Two quarter turns about the same center, by +-0.5: the mean is no turn at all.
/// let c = Vector2::new(3.0, 1.0);
/// let d: [Displacement2; 2] = [Displacement2::from_rotation_about(c, 0.5)?, Displacement2::from_rotation_about(c, -0.5)?];
/// let [dx, dy, theta] = group_mean(&d, None)?.to_pose();
/// assert!(dx.abs() < 1e-15 && dy.abs() < 1e-15 && theta.abs() < 1e-16);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn group_mean<T: Real>(
    displacements: &[Displacement2<T>],
    weights: Option<&[T]>,
) -> Result<Displacement2<T>> {
    let n = displacements.len();
    let weights = check_weights(n, weights, "displacements")?;
    // The mean of copies of one displacement is that displacement, exactly (also at the ends
    // of the range, where rounding through R^T t and back could overflow).
    if displacements.iter().all(|d| *d == displacements[0]) {
        return Ok(displacements[0]);
    }
    let r = intrinsic(n, |i| displacements[i].rotation(), weights)?;
    // The translations scaled by a power of two (exact) to a largest component in [1, 4): the
    // products with z_i (|z_i| <= sqrt(1 + pi^2 / 4)) and their sum cannot overflow.
    let largest = displacements
        .iter()
        .fold(T::ZERO, |m, d| m.max(d.translation().max_abs()));
    let scale = largest.pow2_recip();
    // A = sum w z_i and b = sum w z_i u_i, as complex numbers (re, im).
    let (mut a_re, mut a_im) = (T::ZERO, T::ZERO);
    let mut b = Vector2::ZERO;
    for (i, d) in displacements.iter().enumerate() {
        let w = weights.get(i) / weights.total;
        let rel = r.inverse().mul_rotation(d.rotation());
        // (a_i, phi_i / 2), by the stable formulas of `Displacement2::log`.
        let (alpha, half, _) = super::displacement2::log_coefficients(rel);
        let z = (alpha, half);
        let u = r.inverse_rotate(d.translation() * scale);
        a_re += w * z.0;
        a_im -= w * z.1;
        // z u = (a ux + (phi/2) uy, a uy - (phi/2) ux)
        b += Vector2::new(z.0 * u.x + z.1 * u.y, z.0 * u.y - z.1 * u.x) * w;
    }
    let den = a_re * a_re + a_im * a_im;
    if den.sqrt() <= T::EPSILON * T::from_f64((n + 2) as f64) {
        return Err(Error::MeanUndefined {
            resultant: den.sqrt().to_f64(),
        });
    }
    // u = b / A: b * conj(A) / |A|^2.
    let u = Vector2::new(
        (b.x * a_re + b.y * a_im) / den,
        (b.y * a_re - b.x * a_im) / den,
    );
    let t = r.rotate(u) * (T::ONE / scale);
    if !t.is_finite() {
        // Beyond the largest number only when sum w_i z_i nearly cancels (the relative angles
        // near +-pi): say by how much. Here scale <= 1 (smaller translations cannot reach the
        // limit), so scale * MAX is finite and exact.
        return Err(Error::TooLarge {
            what: "the group mean's translation, in units of the largest finite number,",
            value: (r.rotate(u).max_abs() / (scale * T::MAX)).to_f64(),
            limit: 1.0,
        });
    }
    Ok(Displacement2::new(r, t))
}

/// Smoothing by a moving [group mean](group_mean): `out[i]` is the bi-invariant mean of the
/// samples within `half_width` of `i` (fewer at the ends). Equal lengths are required.
///
/// ```
/// use rotkit::{planar::mean::smooth, Displacement2};
/// let noisy: Vec<_> = (0..5)
///     .map(|i| Displacement2::from_pose(i as f64, if i % 2 == 0 { 0.1 } else { -0.1 }, 0.0))
///     .collect::<Result<_, _>>()?;
/// let mut out = [Displacement2::identity(); 5];
/// smooth(&noisy, 1, &mut out)?;
/// assert!(out[2].translation().y.abs() < 0.04); // the zig-zag is damped
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn smooth<T: Real>(
    samples: &[Displacement2<T>],
    half_width: usize,
    out: &mut [Displacement2<T>],
) -> Result<()> {
    if samples.len() != out.len() {
        return Err(Error::WrongLength {
            what: "output slice",
            expected: samples.len(),
            got: out.len(),
        });
    }
    for (i, o) in out.iter_mut().enumerate() {
        let lo = i.saturating_sub(half_width);
        // Saturating: `i + half_width + 1` wraps for a half width near usize::MAX.
        let hi = i
            .saturating_add(half_width)
            .saturating_add(1)
            .min(samples.len());
        *o = group_mean(&samples[lo..hi], None)?;
    }
    Ok(())
}
