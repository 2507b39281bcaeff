//! Differentiating and integrating rotational motion (the lecture: "differential rotations are
//! vectors"): angular velocity from sampled rotations, quaternion rates, and integration of
//! angular velocity by the exact exponential or a fourth-order Magnus method. The Jacobians of
//! the exponential map these rest on are in [`calculus`](super::calculus); smoothed rates in
//! [`smooth`](super::smooth::smooth_with_rates). Rates from samples unwrap the logs along each
//! finite-difference window, so a window may turn by more than pi as long as consecutive
//! samples are less than pi apart.
//!
//! Angular velocities here are plain [`Vector3`]s, radians per unit time, in the frame a
//! [`VelocityFrame`] names: they add, scale and feed the exponential as vectors, as in nalgebra
//! (`from_scaled_axis(w * dt)`), glam and scipy (`from_rotvec(w * dt)`). [`AngularVelocity`]
//! is the lecture's differential rotation around such a vector (point velocities `w x x`, the
//! first-order matrix `I + dt N`); it converts both ways with `From`/`Into`:
//!
//! ```
//! use rotkit::{uses::motion::angular_velocity_from_samples, AngularVelocity, UnitQuaternion, Vector3, VelocityFrame};
//! let times = [0.0, 0.1, 0.2];
//! let qs = times.map(|t| UnitQuaternion::exp(Vector3::new(0.0, 0.0, 2.0 * t)));
//! let w: AngularVelocity = angular_velocity_from_samples(&times, &qs, 2, VelocityFrame::Body)?[1].into();
//! assert!((w.point_velocity(Vector3::X) - Vector3::new(0.0, 2.0, 0.0)).norm() < 1e-14);
//! let v: Vector3 = w.into();
//! assert!((v.z - 2.0).abs() < 1e-14);
//! # Ok::<(), rotkit::Error>(())
//! ```
//!
//! [`AngularVelocity`]: crate::AngularVelocity

use crate::spatial::euler::VelocityFrame;
use crate::{Error, Real, Result, UnitQuaternion, Vector3};
use alloc::vec::Vec;

/// The quaternion derivative `q' = (1/2) q (0, w_b) = (1/2) (0, w_s) q`, as `[w, x, y, z]`
/// (not a unit quaternion).
///
/// ```
/// use rotkit::{uses::motion::quaternion_rate, UnitQuaternion, Vector3, VelocityFrame};
/// let q: UnitQuaternion = UnitQuaternion::identity();
/// assert_eq!(quaternion_rate(q, Vector3::new(0.0, 0.0, 2.0), VelocityFrame::Body), [0.0, 0.0, 0.0, 1.0]);
/// ```
#[must_use]
pub fn quaternion_rate<T: Real>(
    q: UnitQuaternion<T>,
    w: Vector3<T>,
    frame: VelocityFrame,
) -> [T; 4] {
    let p = UnitQuaternion::from_wxyz_unchecked([T::ZERO, w.x, w.y, w.z]);
    let d = match frame {
        VelocityFrame::Body => q * p,
        VelocityFrame::Space => p * q,
    };
    d.to_wxyz().map(|c| c * T::HALF)
}

/// The angular velocity of a quaternion rate: `w_b = 2 vec(q* q')`, `w_s = 2 vec(q' q*)`.
///
/// ```
/// use rotkit::{uses::motion::{angular_velocity_from_rate, quaternion_rate}, UnitQuaternion, Vector3, VelocityFrame};
/// let q: UnitQuaternion = UnitQuaternion::from_wxyz([0.8, 0.0, 0.6, 0.0])?;
/// let w = Vector3::new(0.1, -0.2, 0.3);
/// let dq = quaternion_rate(q, w, VelocityFrame::Space);
/// assert!((angular_velocity_from_rate(q, dq, VelocityFrame::Space) - w).norm() < 1e-16);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[must_use]
pub fn angular_velocity_from_rate<T: Real>(
    q: UnitQuaternion<T>,
    dq: [T; 4],
    frame: VelocityFrame,
) -> Vector3<T> {
    let d = UnitQuaternion::from_wxyz_unchecked(dq);
    let p = match frame {
        VelocityFrame::Body => q.inverse() * d,
        VelocityFrame::Space => d * q.inverse(),
    };
    p.vector() * T::TWO
}

// Fornberg's weights for the first derivative at x0 from values at xs ("Generation of finite
// difference formulas on arbitrarily spaced grids", Math. Comp. 51, 1988).
pub(crate) fn first_derivative_weights<T: Real>(x0: T, xs: &[T]) -> Vec<T> {
    let n = xs.len();
    // c[j][k]: weight of point j for derivative k (k = 0, 1).
    let mut c = alloc::vec![[T::ZERO; 2]; n];
    c[0][0] = T::ONE;
    let mut c1 = T::ONE;
    let mut c4 = xs[0] - x0;
    for i in 1..n {
        let mn = i.min(1);
        let mut c2 = T::ONE;
        let c5 = c4;
        c4 = xs[i] - x0;
        for j in 0..i {
            let c3 = xs[i] - xs[j];
            c2 *= c3;
            if j == i - 1 {
                for k in (1..=mn).rev() {
                    c[i][k] =
                        c1 * (T::from_f64(k as f64) * c[i - 1][k - 1] - c5 * c[i - 1][k]) / c2;
                }
                c[i][0] = -c1 * c5 * c[i - 1][0] / c2;
            }
            for k in (1..=mn).rev() {
                c[j][k] = (c4 * c[j][k] - T::from_f64(k as f64) * c[j][k - 1]) / c3;
            }
            c[j][0] = c4 * c[j][0] / c3;
        }
        c1 = c2;
    }
    c.into_iter().map(|w| w[1]).collect()
}

/// The angular velocity at every sample of a timed sequence of rotations, by finite
/// differences on the group: at sample `i` the neighbours are mapped to the tangent space,
/// `u_j = log(q_i^-1 q_j)` (a curve through 0 whose derivative is the body angular velocity),
/// and differentiated with Fornberg's weights on the actual (possibly uneven) times. `order` 2
/// uses 3 samples, `order` 4 uses 5 (one-sided at the ends).
///
/// The window may turn by more than pi (a fast motion, or the one-sided window at an end):
/// the logs are unwrapped along it, walking outwards from `i`, each `u_j` taken as the
/// rotation vector of `q_i^-1 q_j` (angle `theta + 2 pi k`, any integer `k`, a negative angle
/// being the flipped axis) nearest its neighbour towards `i`. The one condition: consecutive
/// samples less than pi apart (`angle_to(q_j, q_{j+1}) < pi`; closer is better, the sampling
/// must resolve the motion). Then motion at a constant angular velocity gives it exactly (to
/// rounding), whatever the window's span; where a window sample is a small angle `d` from
/// whole turns (not 0) from sample `i`, its axis, and so that sample's term, is known only to
/// about `eps / d`.
///
/// ```
/// use rotkit::{uses::motion::angular_velocity_from_samples, UnitQuaternion, Vector3, VelocityFrame};
/// let times: Vec<f64> = (0..10).map(|i| 0.1 * i as f64).collect();
/// let w = Vector3::new(0.3, -0.1, 0.5);
/// let qs: Vec<UnitQuaternion> = times.iter().map(|&t| UnitQuaternion::exp(w * t)).collect();
/// let rates = angular_velocity_from_samples(&times, &qs, 4, VelocityFrame::Body)?;
/// assert!((rates[3] - w).norm() < 1e-14);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn angular_velocity_from_samples<T: Real>(
    times: &[T],
    rotations: &[UnitQuaternion<T>],
    order: usize,
    frame: VelocityFrame,
) -> Result<Vec<Vector3<T>>> {
    let mut out = Vec::with_capacity(rotations.len());
    for Stencil {
        i,
        window: idx,
        weights: w,
        p,
        factor,
    } in difference_stencils(times, rotations.len(), order)?
    {
        let qi = rotations[i];
        let inv = qi.inverse();
        let u = unwrapped_window(i, idx.clone(), Vector3::ZERO, |j, prev| {
            Ok(unwrap_log((inv * rotations[j]).log(), prev))
        })?;
        let mut body = Vector3::ZERO;
        for (k, u) in u.iter().enumerate() {
            body += *u * w[k];
        }
        let body = body * p / factor;
        let v = match frame {
            VelocityFrame::Body => body,
            VelocityFrame::Space => qi * body,
        };
        if !v.is_finite() {
            return Err(Error::TooLarge {
                what: "angular velocity (rad per unit time; the samples are too close in time)",
                value: f64::INFINITY,
                limit: f64::MAX,
            });
        }
        out.push(v);
    }
    Ok(out)
}

/// The tangent vectors `u_j` of a window, walked outwards from its sample `i` (`u_i` from the
/// neighbour `zero`): `at(j, prev)` gives `u_j` on the branch nearest `prev`, the `u` of the
/// neighbour nearer `i`.
pub(crate) fn unwrapped_window<V: Copy>(
    i: usize,
    window: core::ops::Range<usize>,
    zero: V,
    mut at: impl FnMut(usize, V) -> Result<V>,
) -> Result<Vec<V>> {
    let start = window.start;
    let mut u = alloc::vec![zero; window.len()];
    let mut prev = zero;
    for j in i..window.end {
        prev = at(j, prev)?;
        u[j - start] = prev;
    }
    prev = u[i - start];
    for j in (start..i).rev() {
        prev = at(j, prev)?;
        u[j - start] = prev;
    }
    Ok(u)
}

/// Of the rotation vectors `(theta + 2 pi k) n` of one rotation (`u = theta n` its principal
/// log, `theta` in `[0, pi]`), the turn count `k` of the one nearest `prev`, ties to the
/// smaller `|k|` (so `prev = 0` keeps the principal log, also at `theta = pi`). The axis is
/// `prev`'s where `u = 0`. With `s = n . prev` the distance is minimal at the integer nearest
/// `(s - theta) / (2 pi)`; the candidates around it are compared exactly.
pub(crate) fn nearest_turns<T: Real>(u: Vector3<T>, prev: Vector3<T>) -> i64 {
    let theta = u.norm();
    let s = if theta > T::ZERO {
        (u / theta).dot(prev)
    } else {
        prev.norm()
    };
    let x = ((s - theta) / (T::TWO * T::PI)).to_f64();
    if !x.is_finite() {
        return 0;
    }
    // Truncation toward zero (`as` saturates); the true nearest is within one of it.
    let k0 = x as i64;
    let dist = |k: i64| (theta + turns_angle::<T>(k) - s).abs();
    let mut best: i64 = 0;
    let mut best_d = dist(0);
    for k in [k0.saturating_sub(1), k0, k0.saturating_add(1)] {
        let d = dist(k);
        if d < best_d || (d == best_d && k.unsigned_abs() < best.unsigned_abs()) {
            best = k;
            best_d = d;
        }
    }
    best
}

/// `2 pi k`, with the low part of pi (the error of `2 k PI` alone is about `k` ulps of pi).
pub(crate) fn turns_angle<T: Real>(k: i64) -> T {
    let k2 = T::from_f64(2.0 * k as f64);
    k2 * T::PI + k2 * T::PI_LO
}

/// The rotation vector of `exp(u)` (`u` a principal log) nearest `prev`
/// ([`nearest_turns`]): `(theta + 2 pi k) u / theta`.
pub(crate) fn unwrap_log<T: Real>(u: Vector3<T>, prev: Vector3<T>) -> Vector3<T> {
    let k = nearest_turns(u, prev);
    if k == 0 {
        return u;
    }
    let theta = u.norm();
    let n = if theta > T::ZERO {
        u / theta
    } else {
        prev / prev.norm()
    };
    n * (theta + turns_angle::<T>(k))
}

/// One centred finite-difference stencil of [`difference_stencils`]: sample `i`'s window of
/// samples, their weights on the scaled offsets, and the scale: the derivative at `i` is
/// `(sum_k weights[k] f(window[k])) p / factor`.
pub(crate) struct Stencil<T> {
    pub(crate) i: usize,
    pub(crate) window: core::ops::Range<usize>,
    pub(crate) weights: Vec<T>,
    pub(crate) p: T,
    pub(crate) factor: T,
}

/// The stencils of order 2 or 4 (3 or 5 samples, one-sided at the ends) at each of `n` timed
/// samples, with the checks shared by every derivative from samples: the order, the times, the
/// count, and weights that stay finite.
pub(crate) fn difference_stencils<T: Real>(
    times: &[T],
    n: usize,
    order: usize,
) -> Result<Vec<Stencil<T>>> {
    let width = match order {
        2 => 3,
        4 => 5,
        _ => {
            return Err(Error::Unsupported {
                what: "finite-difference order",
                value: order as f64,
                allowed: "2 or 4",
            });
        }
    };
    super::check_times(times, n, 0)?;
    if n < width {
        return Err(Error::TooFewSamples {
            what: if order == 2 {
                "finite differences of order 2"
            } else {
                "finite differences of order 4"
            },
            needed: width,
            got: n,
        });
    }
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let start = i.saturating_sub(width / 2).min(n - width);
        let idx = start..start + width;
        // Weights on offsets scaled by a power of two to about 1, the scale taken out at the
        // end: spacings as small as the least subnormal, or spans beyond the largest number,
        // neither over- nor underflow the weights.
        let (xs, p, factor) = scaled_offsets(&times[idx.clone()], times[i]);
        let w = first_derivative_weights(T::ZERO, &xs);
        if w.iter().any(|c| !c.is_finite()) {
            return Err(Error::TooLarge {
                what: "finite-difference weight (the sample times are too unevenly spaced)",
                value: f64::INFINITY,
                limit: f64::MAX,
            });
        }
        out.push(Stencil {
            i,
            window: idx,
            weights: w,
            p,
            factor,
        });
    }
    Ok(out)
}

/// The offsets `t_j - t0` as `(x_j, p, factor)` with `t_j - t0 = (x_j / p) factor`: `p` a power
/// of two (so the scaling is exact) that brings the largest offset to about 1, `factor` 1, or 2
/// where an offset itself overflows (times near both ends of the range).
pub(crate) fn scaled_offsets<T: Real>(ts: &[T], t0: T) -> (Vec<T>, T, T) {
    let mut d: Vec<T> = ts.iter().map(|&t| t - t0).collect();
    let mut factor = T::ONE;
    if d.iter().any(|x| !x.is_finite()) {
        // Halving is exact for numbers this large.
        d = ts.iter().map(|&t| t * T::HALF - t0 * T::HALF).collect();
        factor = T::TWO;
    }
    let p = d.iter().fold(T::ZERO, |a, x| a.max(x.abs())).pow2_recip();
    (d.into_iter().map(|x| x * p).collect(), p, factor)
}

/// Integrates a constant angular velocity over `dt` exactly: `q exp(w dt)` (body frame) or
/// `exp(w dt) q` (space frame), [renormalised](UnitQuaternion::renormalize), so that a chain of
/// steps stays unit (within 4 eps after any number of steps). Any finite `w` and `dt` give a
/// unit quaternion: where `|w dt|` exceeds the largest finite number (far beyond the
/// resolution of the angle) the rotation is about the axis of `w dt` by the angle of that
/// number.
///
/// ```
/// use rotkit::{uses::motion::integrate_constant, UnitQuaternion, Vector3, VelocityFrame};
/// let q = integrate_constant(UnitQuaternion::identity(), Vector3::new(0.0, 0.0, 1.0_f64), 0.5, VelocityFrame::Body);
/// assert!((q.angle() - 0.5).abs() < 1e-16);
/// ```
#[must_use]
pub fn integrate_constant<T: Real>(
    q: UnitQuaternion<T>,
    w: Vector3<T>,
    dt: T,
    frame: VelocityFrame,
) -> UnitQuaternion<T> {
    let step = exp_product(w, dt);
    let q = match frame {
        VelocityFrame::Body => q * step,
        VelocityFrame::Space => step * q,
    };
    // A product adds about an eps of drift off the unit sphere; the renormalisation (a Newton
    // step for 1 / |q|, only where the drift shows) keeps chains of steps unit.
    q.renormalize()
}

// exp(w dt) for finite w and dt, also where w dt overflows. Then the angle |w| |dt| exceeds the
// largest finite number: one rounding of w or dt is then more turns than can be counted, so
// the rotation is determined only up to its axis; the half-angle is taken as the largest finite
// number (the result stays a unit quaternion about the right axis, not NaN).
fn exp_product<T: Real>(w: Vector3<T>, dt: T) -> UnitQuaternion<T> {
    let v = w * dt;
    if v.is_finite() || !(w.is_finite() && dt.is_finite()) {
        return UnitQuaternion::exp(v);
    }
    // w is not zero here; scaled to a largest component of 1 its length is in [1, sqrt 3].
    let u = w / w.max_abs();
    let u = u / u.norm();
    let u = if dt < T::ZERO { -u } else { u };
    let (s, c) = T::MAX.sin_cos();
    UnitQuaternion::from_wxyz_unchecked([c, u.x * s, u.y * s, u.z * s])
}

/// Integrates sampled angular velocities `w(t_k)` from the rotation `q0` at `t_0`, returning the
/// rotation at every sample time, by the fourth-order Magnus method with two Gauss-Legendre
/// points per step (Blanes, Casas, Oteo, Ros, "The Magnus expansion and some of its
/// applications", Phys. Rep. 470, 2009, eq. 253): `W = h/2 (w1 + w2) + (sqrt 3 / 12) h^2 w1 x w2`
/// in the body frame (`q <- q exp(W)`), with the cross product reversed in the space frame
/// (`q <- exp(W) q`). The rates at the Gauss points come from the cubic through the four nearest
/// samples, so the whole is fourth order in the step; each step is an exact rotation, so there
/// is no drift off the group. At least four samples.
///
/// ```
/// use rotkit::{uses::motion::integrate_magnus, UnitQuaternion, Vector3, VelocityFrame};
/// let times: Vec<f64> = (0..=20).map(|i| 0.05 * i as f64).collect();
/// let w = Vector3::new(0.0, 0.0, 2.0);
/// let rates = vec![w; times.len()];
/// let qs = integrate_magnus(UnitQuaternion::identity(), &times, &rates, VelocityFrame::Body)?;
/// assert!((qs[20].angle() - 2.0).abs() < 1e-14);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn integrate_magnus<T: Real>(
    q0: UnitQuaternion<T>,
    times: &[T],
    rates: &[Vector3<T>],
    frame: VelocityFrame,
) -> Result<Vec<UnitQuaternion<T>>> {
    let n = rates.len();
    super::check_times(times, n, 0)?;
    if n < 4 {
        return Err(Error::TooFewSamples {
            what: "fourth-order Magnus integration (a cubic through four rates)",
            needed: 4,
            got: n,
        });
    }
    if rates.iter().any(|w| !w.is_finite()) {
        return Err(Error::NotFinite {
            what: "angular velocities",
        });
    }
    let three = T::from_f64(3.0);
    let g = three.sqrt() / (T::TWO * three); // sqrt(3) / 6
    let c = three.sqrt() / T::from_f64(12.0);
    let too_large = |what| Error::TooLarge {
        what,
        value: f64::INFINITY,
        limit: f64::MAX,
    };
    let mut out = Vec::with_capacity(n);
    let mut q = q0;
    out.push(q);
    for k in 0..n - 1 {
        let (t0, t1) = (times[k], times[k + 1]);
        let h = t1 - t0;
        if !h.is_finite() {
            return Err(too_large("time step (t[k+1] - t[k] overflows)"));
        }
        // The cubic through the four samples nearest the step (Lagrange form), on offsets from
        // the step's middle scaled to about 1 (no overflow however far apart the times are).
        let s = k.saturating_sub(1).min(n - 4);
        let mid = t0 + h * T::HALF;
        let (xs, p, factor) = scaled_offsets(&times[s..s + 4], mid);
        let at = |x: T| {
            let mut acc = Vector3::ZERO;
            for a in 0..4 {
                let mut l = T::ONE;
                for b in 0..4 {
                    if a != b {
                        l *= (x - xs[b]) / (xs[a] - xs[b]);
                    }
                }
                acc += rates[s + a] * l;
            }
            acc
        };
        let x = h * g * p / factor;
        // The step's rotation vectors at the two Gauss points, then
        // W = (a1 + a2) / 2 + (sqrt 3 / 12) a1 x a2 (no w1 + w2 or h^2 to overflow first).
        let (a1, a2) = (at(-x) * h, at(x) * h);
        // The commutator on vectors scaled by a power of two (exact): products of large
        // parallel vectors would overflow to inf - inf where the cross product is 0.
        let p = a1.max_abs().max(a2.max_abs()).pow2_recip();
        let cross = match frame {
            VelocityFrame::Body => (a1 * p).cross(a2 * p),
            VelocityFrame::Space => (a2 * p).cross(a1 * p),
        };
        let w = a1 * T::HALF + a2 * T::HALF + cross * c / p / p;
        if !w.is_finite() {
            return Err(too_large(
                "rotation in one Magnus step (rad; the rates times the step overflow)",
            ));
        }
        q = match frame {
            VelocityFrame::Body => q * UnitQuaternion::exp(w),
            VelocityFrame::Space => UnitQuaternion::exp(w) * q,
        };
        // Renormalise so that rounding cannot accumulate off the group over many steps (a
        // Newton step for 1 / |q| where the drift shows, no square root).
        q = q.renormalize();
        out.push(q);
    }
    Ok(out)
}
