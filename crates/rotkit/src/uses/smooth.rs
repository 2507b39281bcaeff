//! Smoothing a noisy sequence of rotations (the lecture's list of uses).

use crate::{Error, Real, Result, UnitQuaternion, Vector3, VelocityFrame};
use alloc::vec::Vec;

/// Smooths a timed sequence of rotations with a local polynomial filter on the tangent space:
/// at each sample `q_i`, the samples within `half_window` places are mapped to
/// `u_j = log(q_i^-1 q_j)` (unwrapped outwards from `i`: each the rotation vector of
/// `q_i^-1 q_j`, of angle `theta + 2 pi k`, nearest its neighbour's towards `i`, so that a
/// window may turn by more than pi as long as consecutive samples are less than pi apart), a
/// polynomial of `degree` in `t_j - t_i` is fitted to them by least
/// squares, and its value at `t_i` moves the estimate, `q_i exp(p(0))`; a second pass re-centres
/// the fit at the estimate. This is Savitzky and Golay's filter (Anal. Chem. 36, 1964) carried to
/// the rotation group through its exponential map, on the actual (uneven) times.
///
/// Strength: a wider window (`half_window`) averages more noise away (the error of white noise
/// falls roughly as `1 / sqrt(2 half_window + 1)`), a higher `degree` follows faster motion with
/// less bias. Motion that is polynomial in the tangent space up to `degree` (for example a
/// constant angular velocity, degree 1) passes unchanged. The fit's angular velocity and
/// acceleration come with [`smooth_with_rates`]. Errors: mismatched or unsorted input
/// ([`Error::WrongLength`], [`Error::UnsortedKeyframes`]), fewer samples than
/// `2 half_window + 1` ([`Error::TooFewSamples`], or [`Error::TooLarge`] when that number does
/// not fit a `usize`), or `degree >= 2 half_window + 1` ([`Error::TooLarge`]).
///
/// ```
/// use rotkit::{uses::smooth::smooth, UnitQuaternion, Vector3};
/// let times: Vec<f64> = (0..50).map(|i| 0.02 * i as f64).collect();
/// let w = Vector3::new(0.5, 0.2, -0.3);
/// let qs: Vec<UnitQuaternion> = times.iter().map(|&t| UnitQuaternion::exp(w * t)).collect();
/// let s = smooth(&times, &qs, 5, 2)?;
/// assert!(s.iter().zip(&qs).all(|(a, b)| a.angle_to(*b) < 1e-13));
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn smooth<T: Real>(
    times: &[T],
    rotations: &[UnitQuaternion<T>],
    half_window: usize,
    degree: usize,
) -> Result<Vec<UnitQuaternion<T>>> {
    let mut out = Vec::with_capacity(rotations.len());
    smooth_each(times, rotations, half_window, degree, |q, _, _| {
        out.push(q);
        Ok(())
    })?;
    Ok(out)
}

/// One sample of [`smooth_with_rates`]: the smoothed rotation and the angular velocity and
/// acceleration of the local fit there, in the frame asked for.
///
/// ```
/// use rotkit::{uses::smooth::Smoothed, UnitQuaternion, Vector3};
/// let s: Smoothed = Smoothed {
///     rotation: UnitQuaternion::identity(),
///     angular_velocity: Vector3::Z,
///     angular_acceleration: Vector3::ZERO,
/// };
/// assert_eq!(s.angular_velocity.z, 1.0);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Smoothed<T = f64> {
    /// The smoothed rotation (the one [`smooth`] returns).
    pub rotation: UnitQuaternion<T>,
    /// The angular velocity of the fit, radians per unit time.
    pub angular_velocity: Vector3<T>,
    /// The angular acceleration of the fit, radians per unit time squared.
    pub angular_acceleration: Vector3<T>,
}

/// [`smooth`], with the angular velocity and acceleration of the local fit at every sample: the
/// fit is `q(t) = c exp(u(t))` about the (re-centred) estimate `c`, with `u` the polynomial in
/// the tangent space, so the body angular velocity is `w_b = J_r(u) u'` and its derivative
/// `w_b' = J_r(u) u'' + (d/dt J_r(u)) u'` (the right Jacobian of the exponential map; Sola,
/// Deray, Atchuthan, "A micro Lie theory", 2018, eq. 143), at `t_i`. In the space frame
/// `w_s = q w_b` and `w_s' = q w_b'` (the term `q' w_b = q (w_b x w_b)` is zero). The rotations
/// are those of [`smooth`], bit for bit. The rates are the fit's, so as smooth as the
/// rotations: noise in the samples reaches them amplified by about `1 / (window span)` (and its
/// square for the acceleration), far less than in finite differences of the raw samples. The
/// acceleration of a degree-1 fit has only the Jacobian's term (the polynomial's second
/// derivative is zero): take `degree >= 2` for it.
///
/// Errors as [`smooth`]; also `degree` 0 ([`Error::Unsupported`]: a constant fit has no rate),
/// and rates that overflow ([`Error::TooLarge`], sample times far closer than the motion).
///
/// ```
/// use rotkit::{uses::smooth::smooth_with_rates, UnitQuaternion, Vector3, VelocityFrame};
/// // A body turning about z at rate 0.5 t (angular acceleration 0.5).
/// let times: Vec<f64> = (0..50).map(|i| 0.02 * i as f64).collect();
/// let qs: Vec<UnitQuaternion> = times
///     .iter()
///     .map(|&t| UnitQuaternion::exp(Vector3::new(0.0, 0.0, 0.25 * t * t)))
///     .collect();
/// let s = smooth_with_rates(&times, &qs, 5, 2, VelocityFrame::Body)?;
/// assert!((s[20].angular_velocity - Vector3::new(0.0, 0.0, 0.5 * times[20])).norm() < 1e-12);
/// assert!((s[20].angular_acceleration - Vector3::new(0.0, 0.0, 0.5)).norm() < 1e-10);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn smooth_with_rates<T: Real>(
    times: &[T],
    rotations: &[UnitQuaternion<T>],
    half_window: usize,
    degree: usize,
    frame: VelocityFrame,
) -> Result<Vec<Smoothed<T>>> {
    if degree == 0 {
        return Err(Error::Unsupported {
            what: "polynomial degree for rates",
            value: 0.0,
            allowed: "1 or more (a constant fit has no rate)",
        });
    }
    let mut out = Vec::with_capacity(rotations.len());
    smooth_each(times, rotations, half_window, degree, |q, u, per_time| {
        let [u0, u1, u2] = u;
        // Derivatives in the fit's scaled time X = (t - t_i) per_time, taken out stepwise.
        let du = u1 * per_time;
        let ddu = u2 * per_time * per_time * T::TWO;
        let jr = crate::uses::calculus::right_jacobian(u0);
        let w = jr * du;
        let a = jr * ddu + crate::uses::calculus::right_jacobian_rate_term(u0, du);
        let (w, a) = match frame {
            VelocityFrame::Body => (w, a),
            VelocityFrame::Space => (q * w, q * a),
        };
        if !(w.is_finite() && a.is_finite()) {
            return Err(Error::TooLarge {
                what: "angular rate of the fit (rad per unit time; the sample times are too close)",
                value: f64::INFINITY,
                limit: f64::MAX,
            });
        }
        out.push(Smoothed {
            rotation: q,
            angular_velocity: w,
            angular_acceleration: a,
        });
        Ok(())
    })?;
    Ok(out)
}

// The smoothing loop shared by `smooth` and `smooth_with_rates`: for every sample, calls
// `emit(estimate, [u(0), u'(0), u''(0) / 2] in the scaled time, per_time)` with the
// coefficients of the last pass's fit, where the scaled time is `(t - t_i) * per_time`.
fn smooth_each<T: Real>(
    times: &[T],
    rotations: &[UnitQuaternion<T>],
    half_window: usize,
    degree: usize,
    mut emit: impl FnMut(UnitQuaternion<T>, [Vector3<T>; 3], T) -> Result<()>,
) -> Result<()> {
    let n = rotations.len();
    super::check_times(times, n, 0)?;
    // 2 half_window + 1 would wrap for half_window >= 2^63 (on 64 bits).
    let Some(width) = half_window.checked_mul(2).and_then(|w| w.checked_add(1)) else {
        return Err(Error::TooLarge {
            what: "half_window (the window 2 half_window + 1 must fit the samples)",
            value: half_window as f64,
            limit: (n.saturating_sub(1) / 2) as f64,
        });
    };
    if degree >= width {
        return Err(Error::TooLarge {
            what: "polynomial degree (below the window size 2 half_window + 1)",
            value: degree as f64,
            limit: (width - 1) as f64,
        });
    }
    if n < width {
        return Err(Error::TooFewSamples {
            what: "the smoothing window (2 half_window + 1)",
            needed: width,
            got: n,
        });
    }
    for i in 0..n {
        let start = i.saturating_sub(half_window).min(n - width);
        let mut centre = rotations[i];
        let mut coeffs = [Vector3::ZERO; 3];
        let mut per_time = T::ONE;
        for _pass in 0..2 {
            let inv = centre.inverse();
            // Unwrapped outwards from sample i (a window may turn by more than pi).
            let u = super::motion::unwrapped_window(
                i,
                start..start + width,
                Vector3::ZERO,
                |j, prev| Ok(super::motion::unwrap_log((inv * rotations[j]).log(), prev)),
            )?;
            // The value at 0 does not depend on the time unit: offsets scaled to about 1, so
            // that none overflows (times near both ends of the range); the scale is kept for
            // the derivatives, x = (t - t_i) p / factor.
            let (tau, p, factor) =
                super::motion::scaled_offsets(&times[start..start + width], times[i]);
            let (c, scale) = fit_low_coefficients(&tau, &u, degree);
            let step = c[0];
            if !step.is_finite() {
                return Err(Error::NotFinite {
                    what: "the local polynomial fit (sample times too unevenly spaced for the degree)",
                });
            }
            // The estimate moves to centre exp(u(0)); the derivatives are those of the fit about
            // the old centre at u(0), which is the same curve.
            coeffs = c;
            per_time = p / factor / scale;
            centre *= UnitQuaternion::exp(step);
        }
        emit(centre, coeffs, per_time)?;
    }
    Ok(())
}
// The least-squares polynomial of `degree` through (tau_j, u_j), for each of the three
// components: its coefficients of x^0, x^1, x^2 (zero above `degree`) in the scaled time
// x = tau / scale, and that scale. Times are scaled to [-1, 1] and the normal equations solved
// by Gauss-Jordan elimination with partial pivoting (at most 5 unknowns, well conditioned
// after scaling).
fn fit_low_coefficients<T: Real>(
    tau: &[T],
    u: &[Vector3<T>],
    degree: usize,
) -> ([Vector3<T>; 3], T) {
    let m = degree + 1;
    let scale = tau
        .iter()
        .fold(T::ZERO, |a, t| a.max(t.abs()))
        .max(T::MIN_POSITIVE);
    let mut a = alloc::vec![alloc::vec![T::ZERO; m + 3]; m];
    for (t, v) in tau.iter().zip(u) {
        let x = *t / scale;
        let mut pow = alloc::vec![T::ONE; 2 * m];
        for k in 1..2 * m {
            pow[k] = pow[k - 1] * x;
        }
        for r in 0..m {
            for c in 0..m {
                a[r][c] += pow[r + c];
            }
            a[r][m] += pow[r] * v.x;
            a[r][m + 1] += pow[r] * v.y;
            a[r][m + 2] += pow[r] * v.z;
        }
    }
    for col in 0..m {
        let piv = (col..m)
            .max_by(|&p, &q| {
                a[p][col]
                    .abs()
                    .partial_cmp(&a[q][col].abs())
                    .unwrap_or(core::cmp::Ordering::Equal)
            })
            .unwrap_or(col);
        a.swap(col, piv);
        let d = a[col][col];
        if d == T::ZERO {
            continue;
        }
        let pivot_row = a[col].clone();
        for (r, row) in a.iter_mut().enumerate() {
            if r != col {
                let f = row[col] / d;
                if f != T::ZERO {
                    for (x, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                        *x -= f * *p;
                    }
                }
            }
        }
    }
    // Fully reduced: row k holds the coefficient of x^k alone.
    let mut c = [Vector3::ZERO; 3];
    for (k, ck) in c.iter_mut().enumerate().take(m) {
        let d = a[k][k];
        if d != T::ZERO {
            *ck = Vector3::new(a[k][m] / d, a[k][m + 1] / d, a[k][m + 2] / d);
        }
    }
    (c, scale)
}
