//! Differentiating and integrating planar motion: the velocity twist from timed samples, and
//! the displacement reached by moving with a twist.
//!
//! Twists come in two frames ([`VelocityFrame`]): the space (fixed-frame) twist
//! `xi_s = D' D^-1` and the body twist `xi_b = D^-1 D'`, related by the adjoint,
//! `xi_s = Ad_D xi_b` ([`Displacement2::transform_twist`]). Moving with a constant space twist
//! gives `D(t) = exp(t xi_s) D(0)`; with a constant body twist `D(t) = D(0) exp(t xi_b)`.

use crate::{Displacement2, Error, Real, Result, Twist2, VelocityFrame};

fn check_interval<T: Real>(dt: T) -> Result<()> {
    if dt.is_finite() && dt > T::ZERO {
        Ok(())
    } else {
        Err(Error::BadTimeStep {
            index: 1,
            step: dt.to_f64(),
        })
    }
}

/// The constant twist that carries `from` to `to` in time `dt`: `log(to from^-1) / dt` (space)
/// or `log(from^-1 to) / dt` (body). Exact for motion at a constant twist that turns by less
/// than half a turn over the interval. Error: `dt` not positive and finite.
///
/// ```
/// use rotkit::{planar::calculus::velocity, Displacement2, Twist2, VelocityFrame};
/// let xi: Twist2 = Twist2::new(1.0, 0.0, 0.5);
/// let d0 = Displacement2::from_pose(3.0, 1.0, 0.2)?;
/// let d1 = d0 * Displacement2::exp(xi * 0.1); // moving with body twist xi for 0.1 s
/// let back = velocity(d0, d1, 0.1, VelocityFrame::Body)?;
/// assert!((back - xi).to_array().iter().all(|e| e.abs() < 1e-14));
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn velocity<T: Real>(
    from: Displacement2<T>,
    to: Displacement2<T>,
    dt: T,
    frame: VelocityFrame,
) -> Result<Twist2<T>> {
    check_interval(dt)?;
    let rel = match frame {
        VelocityFrame::Space => to * from.inverse(),
        VelocityFrame::Body => from.inverse() * to,
    };
    let xi = rel.log();
    // Divided, not multiplied by 1 / dt, which overflows for subnormal dt.
    let xi = Twist2::new(xi.vx / dt, xi.vy / dt, xi.omega / dt);
    if !xi.is_finite() {
        return Err(Error::TooLarge {
            what: "velocity twist (the displacement over a time step this short)",
            value: f64::INFINITY,
            limit: f64::MAX,
        });
    }
    Ok(xi)
}

/// The velocity twist at every sample of a timed sequence `(t_i, D_i)`, written to `out`
/// (the same length, at least 2). Times must increase strictly.
///
/// Each interval gives its constant twist `xi_{i+1/2}` ([`velocity`]), a second-order estimate
/// of the twist at the interval's midpoint; at an interior sample the two neighbours are
/// combined as the three-point formula for uneven spacing does,
/// `xi_i = (h_- xi_{i+1/2} + h_+ xi_{i-1/2}) / (h_- + h_+)`, second order; the end samples
/// take their one interval. For motion at a constant twist every output is exact.
///
/// ```
/// use rotkit::{planar::calculus::differentiate, Displacement2, Twist2, VelocityFrame};
/// let xi: Twist2 = Twist2::new(2.0, 0.0, 1.0);
/// let times = [0.0, 0.1, 0.3, 0.35];
/// let samples = times.map(|t| (t, Displacement2::exp(xi * t)));
/// let mut out = [Twist2::ZERO; 4];
/// differentiate(&samples, VelocityFrame::Space, &mut out)?;
/// assert!(out.iter().all(|o| (*o - xi).to_array().iter().all(|e| e.abs() < 1e-13)));
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn differentiate<T: Real>(
    samples: &[(T, Displacement2<T>)],
    frame: VelocityFrame,
    out: &mut [Twist2<T>],
) -> Result<()> {
    // The same mathematics as for every group: written once, over `LieGroup`.
    crate::group::differentiate(samples, frame, out)
}

/// The displacement reached from `start` by moving with the constant twist `xi` for
/// `duration`: `exp(duration xi) start` (space twist) or `start exp(duration xi)` (body
/// twist), its rotation [renormalised](Displacement2::renormalize) so that chains of steps stay
/// unit. Exact: the exponential is the closed form, not a numerical integration. Where
/// `duration xi` overflows the translation is still formed (it is at most `2 |v| / |omega|`);
/// an angle `omega duration` beyond the largest number is taken as that number.
///
/// ```
/// use rotkit::{planar::calculus::integrate, Displacement2, Twist2, Vector2, VelocityFrame};
/// use std::f64::consts::PI;
/// // Driving forward at 1 m/s while turning at pi rad/s: a circle of radius 1/pi, back in 2 s.
/// let xi = Twist2::new(1.0, 0.0, PI);
/// let end = integrate(Displacement2::identity(), xi, 2.0, VelocityFrame::Body);
/// assert!(end.translation().norm() < 1e-15);
/// let half = integrate(Displacement2::identity(), xi, 1.0, VelocityFrame::Body);
/// assert!((half.translation() - Vector2::new(0.0, 2.0 / PI)).norm() < 1e-15);
/// ```
#[must_use]
pub fn integrate<T: Real>(
    start: Displacement2<T>,
    xi: Twist2<T>,
    duration: T,
    frame: VelocityFrame,
) -> Displacement2<T> {
    let step = exp_product(xi, duration);
    let d = match frame {
        VelocityFrame::Space => step * start,
        VelocityFrame::Body => start * step,
    };
    // Each product adds about an eps of drift to the rotation's length; renormalised (a Newton
    // step, only where the drift shows) so that chains of steps stay unit.
    d.renormalize()
}

// exp(duration xi), also where duration xi overflows: with theta = omega duration the
// translation is [[sin, -(1 - cos)], [1 - cos, sin]] (v / omega), which needs no product
// v duration; an angle beyond the largest number (many turns below its own rounding) is taken as
// that number, as integrate_constant does for spatial rotations.
fn exp_product<T: Real>(xi: Twist2<T>, duration: T) -> Displacement2<T> {
    let p = xi * duration;
    if p.is_finite() || xi.omega == T::ZERO || !(xi.is_finite() && duration.is_finite()) {
        return Displacement2::exp(p);
    }
    let theta = xi.omega * duration;
    let theta = if theta.is_finite() {
        theta
    } else if theta > T::ZERO {
        T::MAX
    } else {
        -T::MAX
    };
    let (s, c) = theta.sin_cos();
    let (ux, uy) = (xi.vx / xi.omega, xi.vy / xi.omega);
    let k = T::ONE - c;
    Displacement2::new(
        crate::Rotation2::from_cos_sin_unchecked(c, s),
        crate::Vector2::new(s * ux - k * uy, k * ux + s * uy),
    )
}

/// The displacement reached from `start` by a sequence of steps `(dt_i, xi_i)`, each a
/// constant twist held for `dt_i` (zero-order hold): the exact exponential per step, so the
/// result is exact for piecewise-constant twists (odometry). Errors for a negative or
/// non-finite step.
///
/// ```
/// use rotkit::{planar::calculus::integrate_steps, Displacement2, Twist2, VelocityFrame};
/// use std::f64::consts::FRAC_PI_2;
/// // Forward 1, turn left a quarter, forward 1.
/// let steps = [
///     (1.0, Twist2::new(1.0, 0.0, 0.0)),
///     (1.0, Twist2::new(0.0, 0.0, FRAC_PI_2)),
///     (1.0, Twist2::new(1.0, 0.0, 0.0)),
/// ];
/// let end = integrate_steps(Displacement2::identity(), &steps, VelocityFrame::Body)?;
/// let [x, y, theta] = end.to_pose();
/// assert!((x - 1.0).abs() < 1e-15 && (y - 1.0).abs() < 1e-15 && (theta - FRAC_PI_2).abs() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn integrate_steps<T: Real>(
    start: Displacement2<T>,
    steps: &[(T, Twist2<T>)],
    frame: VelocityFrame,
) -> Result<Displacement2<T>> {
    let mut d = start;
    for (i, &(dt, xi)) in steps.iter().enumerate() {
        if !(dt.is_finite() && dt >= T::ZERO) {
            return Err(Error::BadTimeStep {
                index: i,
                step: dt.to_f64(),
            });
        }
        if !xi.is_finite() {
            return Err(Error::NotFinite { what: "twist" });
        }
        d = integrate(d, xi, dt, frame);
        if !d.is_finite() {
            return Err(Error::TooLarge {
                what: "translation after a step (beyond the largest finite number)",
                value: f64::INFINITY,
                limit: f64::MAX,
            });
        }
    }
    Ok(d)
}
