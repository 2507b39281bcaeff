//! Differentiating and integrating spatial motion: twists from timed samples (second and
//! fourth order, uneven steps), and the displacement reached by moving with twists (exact
//! constant-twist steps).
//!
//! Twists come in two frames ([`VelocityFrame`]): the space (fixed-frame) twist
//! `xi_s = D' D^-1` and the body twist `xi_b = D^-1 D'`, related by the adjoint,
//! `xi_s = Ad_D xi_b` ([`Displacement3::transform_twist`]). Moving with a constant space twist
//! gives `D(t) = exp(t xi_s) D(0)`; with a constant body twist `D(t) = D(0) exp(t xi_b)`.

use crate::rigid::group::exp_scaled;
use crate::uses::motion::{
    Stencil, difference_stencils, nearest_turns, turns_angle, unwrapped_window,
};
use crate::{Displacement3, Error, Real, Result, Twist3, Vector3, VelocityFrame};
use alloc::vec::Vec;

/// The constant twist that carries `from` to `to` in time `dt`: `log(to from^-1) / dt` (space)
/// or `log(from^-1 to) / dt` (body) ([`crate::group::velocity`]). Exact for motion at a
/// constant twist that turns by less than half a turn over the interval. Errors: `dt` not
/// positive and finite ([`Error::BadTimeStep`]), a twist beyond the largest number.
///
/// ```
/// use rotkit::{rigid::calculus::velocity, Displacement3, Twist3, VelocityFrame};
/// let xi = Twist3::from_array([0.1, 0.2, 0.3, 1.0, 0.0, -1.0]);
/// let d0 = Displacement3::exp(Twist3::from_array([1.0, 0.0, 0.0, 0.0, 5.0, 0.0]));
/// let d1 = d0 * Displacement3::exp(xi * 0.1);
/// assert!((velocity(d0, d1, 0.1, VelocityFrame::Body)? - xi).max_abs() < 1e-14);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn velocity<T: Real>(
    from: Displacement3<T>,
    to: Displacement3<T>,
    dt: T,
    frame: VelocityFrame,
) -> Result<Twist3<T>> {
    crate::group::velocity(from, to, dt, frame)
}

/// The twist at every sample of a timed sequence `(t_i, D_i)`, second order, written to `out`
/// (the same length, at least 2): the interval twists combined by the three-point formula for
/// uneven spacing ([`crate::group::differentiate`], the algorithm and signature of
/// [`planar::calculus::differentiate`](crate::planar::calculus::differentiate)). Exact for
/// motion at a constant twist. For fourth order see [`twist_from_samples`].
///
/// ```
/// use rotkit::{rigid::calculus::differentiate, Displacement3, Twist3, VelocityFrame};
/// let xi = Twist3::from_array([0.0, 0.0, 1.0, 2.0, 0.0, 0.5]);
/// let samples = [0.0, 0.1, 0.3, 0.35].map(|t| (t, Displacement3::exp(xi * t)));
/// let mut out = [Twist3::ZERO; 4];
/// differentiate(&samples, VelocityFrame::Space, &mut out)?;
/// assert!(out.iter().all(|o| (*o - xi).max_abs() < 1e-13));
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn differentiate<T: Real>(
    samples: &[(T, Displacement3<T>)],
    frame: VelocityFrame,
    out: &mut [Twist3<T>],
) -> Result<()> {
    crate::group::differentiate(samples, frame, out)
}

/// The twist at every sample of a timed sequence of displacements, by finite differences on
/// the group, mirroring
/// [`uses::motion::angular_velocity_from_samples`](crate::uses::motion::angular_velocity_from_samples):
/// at sample `i` the neighbours are mapped to the tangent space, `u_j = log(D_i^-1 D_j)` (a
/// curve through 0 whose derivative is the body twist), and differentiated with Fornberg's
/// weights on the actual (possibly uneven) times; the space twist is `Ad_{D_i}` of it. `order`
/// 2 uses 3 samples, `order` 4 uses 5 (one-sided at the ends).
///
/// The window may turn by more than pi: the logs are unwrapped along it, walking outwards
/// from `i`, each `u_j` the twist of `D_i^-1 D_j` whose angular part (angle `theta + 2 pi k`,
/// any integer `k`) is nearest its neighbour's towards `i`, with the linear part
/// `V(omega')^-1 t` for that angle. The one condition: consecutive samples
/// turn by less than pi relative to each other (closer is better: the sampling must resolve
/// the motion). Then motion at a constant twist gives it exactly, to rounding; that rounding
/// grows as `eps / d^2` where a window sample is a small angle `d` from `m >= 1` whole turns
/// from sample `i` (the axis of `D_i^-1 D_j` is known to `eps / d`, and `V^-1` there has size
/// `2 pi m / d`: the twist of a whole turn is not determined by the displacement).
///
/// Errors: [`Error::Unsupported`] (order), [`Error::TooFewSamples`], the time checks
/// ([`Error::WrongLength`], [`Error::NotFinite`], [`Error::UnsortedKeyframes`]), and
/// [`Error::TooLarge`] for a twist beyond the largest number, unusable weights, or a window
/// sample exactly whole turns (not 0) from sample `i`.
///
/// ```
/// use rotkit::{rigid::calculus::twist_from_samples, Displacement3, Twist3, VelocityFrame};
/// let xi = Twist3::from_array([0.3, -0.1, 0.5, 1.0, 2.0, 0.0]);
/// let times: Vec<f64> = (0..8).map(|i| 0.1 * i as f64).collect();
/// let ds: Vec<_> = times.iter().map(|&t| Displacement3::exp(xi * t)).collect();
/// let rates = twist_from_samples(&times, &ds, 4, VelocityFrame::Body)?;
/// assert!((rates[3] - xi).max_abs() < 1e-13);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[doc(alias("differentiate", "velocity_from_samples"))]
pub fn twist_from_samples<T: Real>(
    times: &[T],
    displacements: &[Displacement3<T>],
    order: usize,
    frame: VelocityFrame,
) -> Result<Vec<Twist3<T>>> {
    let mut out = Vec::with_capacity(displacements.len());
    for Stencil {
        i,
        window: idx,
        weights: w,
        p,
        factor,
    } in difference_stencils(times, displacements.len(), order)?
    {
        let di = displacements[i];
        let dinv = di.inverse();
        let u = unwrapped_window(i, idx.clone(), Twist3::ZERO, |j, prev: Twist3<T>| {
            let d = dinv * displacements[j];
            let k = nearest_turns(d.log().angular, prev.angular);
            log_branch(d, k).ok_or(Error::TooLarge {
                what: "twist of a window sample (whole turns from sample i: a full turn's \
                       twist is not determined by the displacement)",
                value: f64::INFINITY,
                limit: f64::MAX,
            })
        })?;
        let mut body = Twist3::ZERO;
        for (k, u) in u.iter().enumerate() {
            body = body + *u * w[k];
        }
        let body = body * p;
        let body = Twist3::new(body.angular / factor, body.linear / factor);
        let v = match frame {
            VelocityFrame::Body => body,
            VelocityFrame::Space => di.transform_twist(body),
        };
        if !v.is_finite() {
            return Err(Error::TooLarge {
                what: "twist (per unit time; the samples are too close in time for the motion)",
                value: f64::INFINITY,
                limit: f64::MAX,
            });
        }
        out.push(v);
    }
    Ok(out)
}

/// The twist of `d` whose rotation angle is `theta + 2 pi k` (`theta` in `[0, pi]` the
/// principal angle, `k` any integer, a negative angle being the flipped axis): `k = 0` is
/// [`Displacement3::log`]; otherwise, with `n` the axis and `theta' = theta + 2 pi k`,
/// `omega' = theta' n` and `v' = V(omega')^-1 t`, where (Barfoot and Furgale, "Associating
/// uncertainty with three-dimensional poses", IEEE T-RO 30, 2014, eq. 102; Sola et al., "A
/// micro Lie theory", 2018, eq. 174) `V^-1 = I - [omega']x / 2 + (1 - c) / theta'^2
/// [omega']x^2`, `c = (theta' / 2) cot(theta' / 2)`. Written on the axis (`[n]x^2 = n n^T - I`)
/// it is `v' = t_par + c t_perp - (theta' / 2) n x t`: the part along the axis exact, no
/// `1 - c` to cancel, and `cot(theta' / 2) = cot(theta / 2) = q_w / |q_v|` (period pi), so no
/// angle near a multiple of 2 pi is ever formed. `c` is large near whole turns (`2 pi / theta`
/// for small `theta`), so `t_perp` and `n x t` are formed from the quaternion's own `q_v`, not
/// the rounded axis, by products accurate to twice the precision (Dot2): `q_v x t` and
/// `t_perp = -q_v x (q_v x t) / |q_v|^2` (a rounded axis would cost `c eps |t|`). `None` where
/// `theta' / 2` is a multiple of pi (the rotation is the identity, `k != 0`) or the twist is
/// not finite; never for `k = 0`.
#[must_use]
pub(crate) fn log_branch<T: Real>(d: Displacement3<T>, k: i64) -> Option<Twist3<T>> {
    use crate::vector::dot2;
    if k == 0 {
        return Some(d.log());
    }
    let q = d.rotation().canonical();
    let a = q.vector();
    let s = a.norm();
    if s == T::ZERO {
        return None;
    }
    let half = s.atan2(q.w()) + turns_angle::<T>(k) * T::HALF;
    let c = half * (q.w() / s);
    // V^-1 is linear: t scaled to a largest component near 1 (a power of two, exact), so that
    // the split products neither overflow nor underflow.
    let t = d.translation();
    let p = t.max_abs().pow2_recip();
    if !p.is_finite() {
        // t = 0 (or not finite): the twist's linear part is 0 (or not finite, refused below).
        let xi = Twist3::new(a * (half * T::TWO / s), t);
        return xi.is_finite().then_some(xi);
    }
    let t = t * p;
    let cross = |u: Vector3<T>, v: Vector3<T>| {
        let e = |x: (T, T)| x.0 + x.1;
        Vector3::new(
            e(dot2([u.y, -u.z], [v.z, v.y])),
            e(dot2([u.z, -u.x], [v.x, v.z])),
            e(dot2([u.x, -u.y], [v.y, v.x])),
        )
    };
    let s2 = s * s;
    let at = cross(a, t); // |q_v| (n x t)
    let perp = -cross(a, at) / s2;
    let along = a * (a.dot(t) / s2);
    let v = (along + perp * c - at * (half / s)) / p;
    let xi = Twist3::new(a * (half * T::TWO / s), v);
    xi.is_finite().then_some(xi)
}

/// The displacement reached from `start` by moving with the constant twist `xi` for
/// `duration`: `exp(duration xi) start` (space twist) or `start exp(duration xi)` (body
/// twist), renormalised. Exact: the closed-form exponential. Where `duration xi` overflows
/// the motion is still formed (the translation across the axis is at most
/// `2 |v_perp| / |w|`, an angle beyond the largest number is taken as that number).
///
/// Error [`Error::TooLarge`] where the result is beyond the largest number (the translation
/// along the screw axis, `duration (n . v)`, or the composition with `start`): unlike the
/// planar [`integrate`](crate::planar::calculus::integrate), the exact result can overflow.
///
/// ```
/// use rotkit::{rigid::calculus::integrate, Displacement3, Twist3, Vector3, VelocityFrame};
/// use std::f64::consts::PI;
/// // A screw: a full turn about z at 1 rad/s while rising at 0.5 along it.
/// let xi = Twist3::new(Vector3::new(0.0, 0.0, 1.0), Vector3::new(0.0, 0.0, 0.5));
/// let end = integrate(Displacement3::identity(), xi, 2.0 * PI, VelocityFrame::Body)?;
/// assert!((end.translation() - Vector3::new(0.0, 0.0, PI)).norm() < 1e-15);
/// assert!(integrate(Displacement3::identity(), xi * 8.0, 1e308, VelocityFrame::Body).is_err());
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn integrate<T: Real>(
    start: Displacement3<T>,
    xi: Twist3<T>,
    duration: T,
    frame: VelocityFrame,
) -> Result<Displacement3<T>> {
    if !(xi.is_finite() && duration.is_finite()) {
        return Err(Error::NotFinite {
            what: "twist or duration",
        });
    }
    let step = exp_scaled(xi, duration);
    let d = match frame {
        VelocityFrame::Space => step * start,
        VelocityFrame::Body => start * step,
    }
    .renormalize();
    if !d.is_finite() {
        return Err(Error::TooLarge {
            what: "translation after moving with the twist (beyond the largest finite number)",
            value: f64::INFINITY,
            limit: f64::MAX,
        });
    }
    Ok(d)
}

/// The displacement reached from `start` by a sequence of steps `(dt_i, xi_i)`, each a
/// constant twist held for `dt_i` (zero-order hold): the exact exponential per step, so the
/// result is exact for piecewise-constant twists (odometry, IMU preintegration with constant
/// rates). Errors for a negative or non-finite step, a non-finite twist, or a result beyond
/// the largest number ([`crate::group::integrate_steps`]).
///
/// ```
/// use rotkit::{rigid::calculus::integrate_steps, Displacement3, Twist3, Vector3, VelocityFrame};
/// use std::f64::consts::FRAC_PI_2;
/// // Forward 1 along x, turn a quarter about z, forward 1 (now along y).
/// let steps = [
///     (1.0, Twist3::from_array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0])),
///     (1.0, Twist3::from_array([0.0, 0.0, FRAC_PI_2, 0.0, 0.0, 0.0])),
///     (1.0, Twist3::from_array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0])),
/// ];
/// let end = integrate_steps(Displacement3::identity(), &steps, VelocityFrame::Body)?;
/// assert!((end.translation() - Vector3::new(1.0, 1.0, 0.0)).norm() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn integrate_steps<T: Real>(
    start: Displacement3<T>,
    steps: &[(T, Twist3<T>)],
    frame: VelocityFrame,
) -> Result<Displacement3<T>> {
    crate::group::integrate_steps(start, steps, frame)
}

// The 192-bit reference of the accuracy tests (tests/reference), for `log_branch` (crate-private).
#[cfg(all(test, feature = "std"))]
#[allow(clippy::needless_range_loop, missing_docs)]
#[path = "../../tests/reference/mod.rs"]
mod reference;

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::reference::{R, V3};
    use super::*;
    use crate::UnitQuaternion;

    fn v3(v: Vector3<f64>) -> V3 {
        V3::from_f64(v.to_array())
    }

    // The other branches' twist against the reference: angle `theta + 2 pi k` about the exact
    // axis of the quaternion's bits, `V(omega')^-1 t` at 192 bits (the formula of
    // tests/reference/se3.rs `log_linear`). Relative errors in eps, and `|c|`, the factor
    // `(theta'/2) cot(theta/2)` that a rounded axis would meet (2.4 eps |c| before Dot2).
    fn branch_errors(q: UnitQuaternion<f64>, t: Vector3<f64>, k: i64) -> (f64, f64, f64) {
        let eps = f64::EPSILON;
        let d = Displacement3::new(q, t);
        let xi = log_branch(d, k).expect("a finite branch");
        let q = q.canonical();
        let qv = v3(q.vector());
        let s = qv.norm();
        let n = qv.scale(&(R::one() / &s));
        let theta = s.atan2(&R::from_f64(q.w())) * 2.0 + R::pi() * (2.0 * k as f64);
        let w = n.scale(&theta);
        let h = &theta * 0.5;
        let c = &h * h.cos() / h.sin();
        let g = (R::one() - &c) / theta.sq();
        let tr = v3(t);
        let v = tr
            .scale(&c)
            .sub(&w.cross(&tr).scale(&R::from_f64(0.5)))
            .add(&w.scale(&(g * w.dot(&tr))));
        let ea = (v3(xi.angular).sub(&w).norm() / w.norm()).to_f64() / eps;
        let el = (v3(xi.linear).sub(&v).norm() / v.norm()).to_f64() / eps;
        (ea, el, c.abs().to_f64())
    }

    #[test]
    fn log_branch_is_accurate_and_inverts_exp() {
        let axes = [
            Vector3::new(0.0, 0.0, 1.0),
            Vector3::new(0.3, -0.5, 0.8),
            Vector3::new(1.0, 1e-9, 0.0),
        ];
        let angles = [
            1e-15,
            1e-8,
            1e-3,
            0.1,
            0.5,
            1.0,
            2.0,
            3.0,
            3.1,
            core::f64::consts::PI - 1e-9,
        ];
        let (mut worst_a, mut worst_l, mut worst_l_over_c) = (0.0f64, 0.0f64, 0.0f64);
        for a in axes {
            let n = a / a.norm();
            let perp = n.cross(Vector3::new(0.6, 0.0, -0.8));
            for theta in angles {
                let q = UnitQuaternion::exp(n * theta);
                for scale in [1e-100, 1.0, 1e100] {
                    for t in [n, perp, n + perp * 0.3, Vector3::new(1.0, 2.0, -3.0)] {
                        for k in [-2, -1, 1, 2] {
                            let (ea, el, c) = branch_errors(q, t * scale, k);
                            worst_a = worst_a.max(ea);
                            worst_l = worst_l.max(el);
                            worst_l_over_c = worst_l_over_c.max(el / c.max(1.0));
                            // The twist is a log: exp gives the displacement back.
                            let d = Displacement3::new(q, t * scale);
                            let back = Displacement3::exp(log_branch(d, k).unwrap());
                            let dq = (back.rotation().inverse() * q).angle();
                            let dt = (back.translation() - t * scale).norm() / (t * scale).norm();
                            // exp rounds the angle theta' (up to 4 pi + pi here) first: an ulp of it.
                            let big = theta + 2.0 * core::f64::consts::PI * k.abs() as f64;
                            assert!(
                                dq < 4.0 * f64::EPSILON * big
                                    && dt < 1e-15 * (1.0 + 4.0 * c / theta.max(1.0)),
                                "{theta} {k} {t:?}: {dq} {dt}"
                            );
                        }
                    }
                }
            }
        }
        std::eprintln!(
            "log_branch: angular {worst_a:.2} eps, linear {worst_l:.2} eps, linear / max(1, |c|) {worst_l_over_c:.2} eps"
        );
        assert!(worst_a <= 4.0, "{worst_a}");
        assert!(
            worst_l <= 4.0,
            "{worst_l} (over max(1, |c|): {worst_l_over_c})"
        );
    }

    #[test]
    fn log_branch_keeps_the_principal_log_and_refuses_a_whole_turn() {
        let d = Displacement3::new(
            UnitQuaternion::exp(Vector3::new(0.0, 3.0, 0.0)),
            Vector3::new(1.0, 2.0, 3.0),
        );
        assert_eq!(log_branch(d, 0), Some(d.log()));
        let whole = Displacement3::new(UnitQuaternion::identity(), Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(log_branch(whole, 1), None);
        assert_eq!(log_branch(whole, 0), Some(whole.log()));
    }
}
