//! Differentiating and integrating spatial motion: twists from timed samples (second and
//! fourth order, uneven steps), and the displacement reached by moving with twists (exact
//! constant-twist steps).
//!
//! Twists come in two frames ([`VelocityFrame`]): the space (fixed-frame) twist
//! `xi_s = D' D^-1` and the body twist `xi_b = D^-1 D'`, related by the adjoint,
//! `xi_s = Ad_D xi_b` ([`Displacement3::transform_twist`]). Moving with a constant space twist
//! gives `D(t) = exp(t xi_s) D(0)`; with a constant body twist `D(t) = D(0) exp(t xi_b)`.

use crate::rigid::group::exp_scaled;
use crate::uses::motion::{Stencil, difference_stencils};
use crate::{Displacement3, Error, Real, Result, Twist3, VelocityFrame};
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
/// 2 uses 3 samples, `order` 4 uses 5 (one-sided at the ends). Consecutive samples must turn
/// by less than pi (closer is better: the sampling must resolve the motion). Exact (to
/// rounding) for motion at a constant twist, at either order.
///
/// Errors: [`Error::Unsupported`] (order), [`Error::TooFewSamples`], the time checks
/// ([`Error::WrongLength`], [`Error::NotFinite`], [`Error::UnsortedKeyframes`]), and
/// [`Error::TooLarge`] for a twist beyond the largest number or unusable weights.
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
        let mut body = Twist3::ZERO;
        for (k, j) in idx.enumerate() {
            body = body + (dinv * displacements[j]).log() * w[k];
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
