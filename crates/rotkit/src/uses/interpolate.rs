//! Interpolation (the lecture's list of uses): curves through timed keyframes (piecewise slerp
//! and a C2 spline). Between two rotations: [`UnitQuaternion::slerp`],
//! [`UnitQuaternion::nlerp`] and powers, [`UnitQuaternion::powf`] (in the quaternion's file).

use crate::spatial::euler::VelocityFrame;
use crate::uses::calculus::{right_jacobian, right_jacobian_inverse, right_jacobian_rate_term};
use crate::{Error, Matrix3, Real, Result, UnitQuaternion, Vector3};

use alloc::{vec, vec::Vec};

// The segment holding `t`: the last keyframe index i with times[i] <= t, clamped to 0..n-2.
pub(crate) fn segment<T: Real>(times: &[T], t: T) -> usize {
    let n = times.len();
    let i = times.partition_point(|&x| x <= t);
    i.saturating_sub(1).min(n - 2)
}

// `(b - a) / 2`, finite for any finite `a`, `b` (the full difference overflows for times such as
// -1e308 and 1e308).
pub(crate) fn half_diff<T: Real>(a: T, b: T) -> T {
    let d = b - a;
    if d.is_finite() {
        d * T::HALF
    } else {
        b * T::HALF - a * T::HALF
    }
}

// `(t - a) / (b - a)` without overflow of either difference; infinite only when the true
// quotient is beyond the float range.
pub(crate) fn fraction<T: Real>(a: T, b: T, t: T) -> T {
    let (num, den) = (t - a, b - a);
    if num.is_finite() && den.is_finite() {
        num / den
    } else {
        half_diff(a, t) / half_diff(a, b)
    }
}

// The angular rate `v / (b - a)` of a segment, checked to be finite: the speed needed to turn
// by `v` in the time step must be a float.
fn segment_rate<T: Real>(v: Vector3<T>, a: T, b: T) -> Result<Vector3<T>> {
    let w = (v * T::HALF) / half_diff(a, b);
    // At most MAX / 8, so that the rate can still be rotated into the space frame (the
    // quaternion action forms `2 v x w`, up to twice the length) without overflowing.
    let limit = T::MAX / T::from_f64(8.0);
    let n = w.norm();
    if w.x.is_finite() && w.y.is_finite() && w.z.is_finite() && n.is_finite() && n <= limit {
        Ok(w)
    } else {
        Err(Error::TooLarge {
            what: "angular rate between keyframes (rad per time unit; the time step is too short for the turn)",
            value: v.norm().to_f64() / (b.to_f64() - a.to_f64()),
            limit: limit.to_f64(),
        })
    }
}

/// Piecewise slerp through timed keyframes: constant angular velocity on each segment,
/// continuous rotation, rate jumping at the keyframes.
///
/// ```
/// use rotkit::{uses::interpolate::Slerp, UnitQuaternion, UnitVector3};
/// let keys: [UnitQuaternion; 2] = [UnitQuaternion::identity(), UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1.0)];
/// let s = Slerp::new(&[0.0, 2.0], &keys)?;
/// assert!((s.rotation(0.5).angle() - 0.25).abs() < 1e-16);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Slerp<T = f64> {
    times: Vec<T>,
    rotations: Vec<UnitQuaternion<T>>,
    // Body angular rate of each segment.
    rates: Vec<Vector3<T>>,
}

impl<T: Real> Slerp<T> {
    /// Keyframes `(times[i], rotations[i])`; times strictly increasing, at least two. An error
    /// ([`Error::TooLarge`]) also when a time step is too short for its turn: the angular rate
    /// would not be a float (a turn of 1 rad in 1e-310 s).
    ///
    /// ```
    /// use rotkit::{uses::interpolate::Slerp, UnitQuaternion, UnitVector3};
    /// let q = UnitQuaternion::<f64>::identity();
    /// assert!(Slerp::new(&[0.0, 0.0], &[q, q]).is_err()); // repeated time
    /// let r = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 1.0);
    /// assert!(Slerp::new(&[0.0, 1e-310], &[q, r]).is_err()); // the rate overflows
    /// ```
    pub fn new(times: &[T], rotations: &[UnitQuaternion<T>]) -> Result<Self> {
        super::check_times(times, rotations.len(), 2)?;
        // Align signs along the sequence so every segment takes the short way.
        let mut r: Vec<UnitQuaternion<T>> = rotations.to_vec();
        for i in 1..r.len() {
            if r[i - 1].dot(r[i]) < T::ZERO {
                r[i] = r[i].negated();
            }
        }
        let rates = (0..r.len() - 1)
            .map(|i| segment_rate((r[i].inverse() * r[i + 1]).log(), times[i], times[i + 1]))
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            times: times.to_vec(),
            rotations: r,
            rates,
        })
    }

    /// The rotation at time `t` (beyond the ends, the end segments are extended). Finite for
    /// every finite `t`, also for times near the float range's ends.
    ///
    /// ```
    /// use rotkit::{uses::interpolate::Slerp, UnitQuaternion, UnitVector3};
    /// let keys: [UnitQuaternion; 2] = [UnitQuaternion::identity(), UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1.0)];
    /// let s = Slerp::new(&[-1e308, 1e308], &keys)?;
    /// assert!((s.rotation(0.0).angle() - 0.5).abs() < 1e-15); // the midpoint
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn rotation(&self, t: T) -> UnitQuaternion<T> {
        let i = segment(&self.times, t);
        let (a, b) = (self.times[i], self.times[i + 1]);
        let u = fraction(a, b, t);
        if u.is_finite() {
            self.rotations[i].slerp(self.rotations[i + 1], u)
        } else {
            // Far beyond an end: the end segment's rate for the elapsed time (twice its half).
            self.rotations[i] * UnitQuaternion::exp_scaled(self.rates[i], half_diff(a, t), 1)
        }
    }

    /// The angular velocity at time `t` (constant on each segment; at a keyframe, the one of
    /// the segment that starts there).
    ///
    /// ```
    /// use rotkit::{uses::interpolate::Slerp, UnitQuaternion, UnitVector3, VelocityFrame};
    /// let keys: [UnitQuaternion; 2] = [UnitQuaternion::identity(), UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1.0)];
    /// let s = Slerp::new(&[0.0, 2.0], &keys)?;
    /// assert!((s.angular_velocity(1.0, VelocityFrame::Space).z - 0.5).abs() < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn angular_velocity(&self, t: T, frame: VelocityFrame) -> Vector3<T> {
        let i = segment(&self.times, t);
        let body = self.rates[i];
        match frame {
            // The body rate is constant along the segment, and so is R w_b (w_b is the axis).
            VelocityFrame::Body => body,
            VelocityFrame::Space => self.rotations[i] * body,
        }
    }
}

/// The end conditions of a [`RotationSpline`].
///
/// ```
/// use rotkit::uses::interpolate::{RotationSpline, SplineEnds};
/// use rotkit::{UnitQuaternion, UnitVector3, VelocityFrame};
/// let x = UnitVector3::x_axis();
/// let keys: Vec<UnitQuaternion> = [0.0, 0.5, 1.5].iter().map(|&a| UnitQuaternion::from_axis_angle(x, a)).collect();
/// let s = RotationSpline::with_ends(&[0.0, 1.0, 2.0], &keys, SplineEnds::Scipy)?;
/// // scipy's ends: the first rate is that of slerp over the first segment.
/// assert!((s.angular_velocity(0.0, VelocityFrame::Body).x - 0.5).abs() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SplineEnds {
    /// Zero angular acceleration at the first and the last keyframe (the natural cubic
    /// spline's ends); beyond them the curve continues at constant angular velocity and stays
    /// C2.
    #[default]
    Natural,
    /// The angular velocity at the first (last) keyframe is that of slerp over the first (last)
    /// segment, as in scipy's `RotationSpline`: the same curve between the first and the last
    /// keyframe. Beyond them this spline continues at constant angular velocity (scipy extends
    /// the end cubics), so it is C1 there.
    Scipy,
}

/// A C2 interpolating spline through timed keyframes: continuous rotation, angular rate and
/// angular acceleration (the construction of scipy's `RotationSpline`).
///
/// On segment `i`, `R(t) = R_i exp(v_i(t - t_i))` with `v_i` a cubic, `v_i(0) = 0`,
/// `v_i(dt_i) = log(R_i^-1 R_i+1)` (N. Mayorov, "Smooth Attitude Interpolation", 2019, the
/// note of scipy's `RotationSpline`, scipy pull request 9831:
/// <https://github.com/scipy/scipy/files/2932755/attitude_interpolation.pdf>). The body
/// angular velocity is `w = J_r(v) v'`, so given the rates `w_k` at the keyframes each cubic is
/// a Hermite cubic, and continuity of the angular acceleration `w' = J_r(v) v'' + (d/dt J_r(v))
/// v'` at the interior keyframes is a block tridiagonal system in the rates, nonlinear through
/// its last term. It is solved by Newton's method to rounding level (an error if it does not
/// get there), with each row scaled by its shorter neighbouring time step so that uneven steps
/// (1 and 1e6, or 1e-300) and any time unit give the same curve. The ends are chosen by
/// [`SplineEnds`]: natural by default. Two keyframes give exactly slerp.
///
/// ```
/// use rotkit::{uses::interpolate::RotationSpline, UnitQuaternion, UnitVector3, VelocityFrame};
/// let z = UnitVector3::z_axis();
/// let keys: Vec<UnitQuaternion> = (0..5).map(|i| UnitQuaternion::from_axis_angle(z, 0.3 * i as f64)).collect();
/// let s = RotationSpline::new(&[0.0, 1.0, 2.0, 3.0, 4.0], &keys)?;
/// // A rotation about a fixed axis at constant rate is reproduced exactly.
/// assert!((s.rotation(2.5).angle() - 0.75).abs() < 1e-15);
/// assert!((s.angular_velocity(2.5, VelocityFrame::Body).z - 0.3).abs() < 1e-14);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct RotationSpline<T = f64> {
    times: Vec<T>,
    // The times times `scale` (1, or 1/2 when a time step overflows), and their steps.
    scale: T,
    knots: Vec<T>,
    steps: Vec<T>,
    rotations: Vec<UnitQuaternion<T>>,
    // Per segment, in s = (t - t_i) / dt_i in [0, 1], the Hermite data [d, c, u]:
    // v(s) = d (3 - 2 s) s^2 + c s (1 - s)^2 - u s^2 (1 - s), with d = v(1), c = v_s(0),
    // u = v_s(1). The form makes v(1) = d exactly.
    segments: Vec<[Vector3<T>; 3]>,
    // Body rates at the two ends (scaled time units) for the extension beyond them.
    rate_first: Vector3<T>,
    rate_last: Vector3<T>,
}

// 3x3 block tridiagonal solve (block Thomas, the block LU factorisation of Golub and Van Loan,
// Matrix Computations, 4.5): lower[k] x[k-1] + diag[k] x[k] + upper[k] x[k+1] = rhs[k]. The scaled C2 system is block diagonally dominant (diagonal 4 (a + b), a, b <= 1
// and one of them 1; off-diagonal 2 a |J_r| + 2 b |J_r^-1| <= 2 a + pi b), so no pivoting is
// needed. `None` if a pivot block is singular or anything overflows.
fn solve_block_tridiagonal<T: Real>(
    lower: &[Matrix3<T>],
    diag: &[Matrix3<T>],
    upper: &[Matrix3<T>],
    rhs: &[Vector3<T>],
) -> Option<Vec<Vector3<T>>> {
    let n = diag.len();
    let inv = |m: &Matrix3<T>| {
        let det = m.determinant();
        let i = m.cofactor().transpose().scale(T::ONE / det);
        (det != T::ZERO && i.max_abs().is_finite()).then_some(i)
    };
    let mut c = Vec::with_capacity(n);
    let mut d = Vec::with_capacity(n);
    let mut m_inv = inv(&diag[0])?;
    c.push(m_inv * upper[0]);
    d.push(m_inv * rhs[0]);
    for k in 1..n {
        let m = diag[k] - lower[k] * c[k - 1];
        m_inv = inv(&m)?;
        c.push(m_inv * upper[k]);
        d.push(m_inv * (rhs[k] - lower[k] * d[k - 1]));
    }
    let mut x = d;
    for k in (0..n - 1).rev() {
        x[k] = x[k] - c[k] * x[k + 1];
    }
    x.iter().all(|v| v.max_abs().is_finite()).then_some(x)
}

// The derivative in `x` of `right_jacobian_rate_term(v, x)`, a quadratic form Q in `x`:
// by polarisation, D Q(x) e = (Q(x + e) - Q(x - e)) / 2 exactly, taken at |e| = |x|.
fn rate_term_jacobian<T: Real>(v: Vector3<T>, x: Vector3<T>) -> Matrix3<T> {
    let s = x.max_abs();
    if s == T::ZERO {
        return Matrix3::ZERO;
    }
    let col = |e: Vector3<T>| {
        let e = e * s;
        (right_jacobian_rate_term(v, x + e) - right_jacobian_rate_term(v, x - e)) * (T::HALF / s)
    };
    Matrix3::from_col_vectors(col(Vector3::X), col(Vector3::Y), col(Vector3::Z))
}

// The Hermite cubic's s^3 and s^2 coefficients, (c - d) + (u - d) and 2 (d - c) + (d - u):
// differences first, so that a slerp segment (c = u = d) has exactly zero ones.
fn power_form<T: Real>(d: Vector3<T>, c: Vector3<T>, u: Vector3<T>) -> (Vector3<T>, Vector3<T>) {
    let (dc, du) = (d - c, d - u);
    (-(dc + du), dc * T::TWO + du)
}

fn finite3<T: Real>(v: Vector3<T>) -> bool {
    v.max_abs().is_finite()
}

// The Newton iteration cap: from the linear solution it converges quadratically in a handful
// of steps; 50 without reaching rounding level means it is not converging.
const NEWTON_CAP: usize = 50;

impl<T: Real> RotationSpline<T> {
    /// Fits the spline with natural ends ([`SplineEnds::Natural`]); times strictly increasing,
    /// at least two keyframes, all finite. See [`with_ends`](Self::with_ends) for the errors.
    ///
    /// ```
    /// use rotkit::{uses::interpolate::RotationSpline, Error, UnitQuaternion};
    /// let q = UnitQuaternion::<f64>::identity();
    /// assert!(matches!(RotationSpline::new(&[1.0, 0.0], &[q, q]), Err(Error::UnsortedKeyframes { .. })));
    /// assert!(matches!(RotationSpline::new(&[1.0], &[q]), Err(Error::TooFewKeyframes { .. })));
    /// ```
    pub fn new(times: &[T], rotations: &[UnitQuaternion<T>]) -> Result<Self> {
        Self::with_ends(times, rotations, SplineEnds::Natural)
    }

    /// Fits the spline with the given end conditions. Errors: the keyframe checks of
    /// [`new`](Self::new); [`Error::TooLarge`] when the curve's angular rate or acceleration
    /// would not be a float (keyframes too close in time for the turn between them, such as a
    /// turn of 1 rad in 1e-300 s, whose acceleration is near 1e600); [`Error::NotConverged`] if
    /// Newton's method on the C2 conditions does not reach rounding level in 50 steps.
    ///
    /// ```
    /// use rotkit::uses::interpolate::{RotationSpline, SplineEnds};
    /// use rotkit::{Error, UnitQuaternion, UnitVector3};
    /// let q = UnitQuaternion::<f64>::identity();
    /// let r = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 1.0);
    /// assert!(RotationSpline::with_ends(&[0.0, 1.0, 900.0], &[q, r, q], SplineEnds::Scipy).is_ok());
    /// let e = RotationSpline::with_ends(&[0.0, 1e-300, 2e-300], &[q, r, q], SplineEnds::Natural);
    /// assert!(matches!(e, Err(Error::TooLarge { .. })));
    /// ```
    pub fn with_ends(
        times: &[T],
        rotations: &[UnitQuaternion<T>],
        ends: SplineEnds,
    ) -> Result<Self> {
        super::check_times(times, rotations.len(), 2)?;
        let n = times.len();
        let (scale, knots, steps) = time_unit(times)?;
        let rot: Vec<UnitQuaternion<T>> = rotations.to_vec();
        let d: Vec<Vector3<T>> = (0..n - 1)
            .map(|i| (rot[i].inverse() * rot[i + 1]).log())
            .collect();
        // Chord (slerp) rates, checked to be floats.
        for i in 0..n - 1 {
            segment_rate(d[i], times[i], times[i + 1])?;
        }
        let chord: Vec<Vector3<T>> = (0..n - 1).map(|i| d[i] / steps[i]).collect();
        let (w, seg) = hermite_segments(&steps, &d, &chord, ends)?;
        let spline = Self {
            times: times.to_vec(),
            scale,
            knots,
            steps,
            rotations: rot,
            segments: seg,
            rate_first: w[0],
            rate_last: w[n - 1],
        };
        spline.check_bounds()?;
        Ok(spline)
    }

    // Every rate and acceleration the curve can return is a float. On a segment, in
    // s = (t - t_i) / dt: |w| <= |v_s| / dt (|J_r| <= 1) and |w'| <= (|v_ss| + |rate term|) /
    // dt^2, where |rate term| <= f(|v|) |v_s| |v x v_s| with f = |a'| + t |b'| + b < 0.34 at
    // every angle (J_r = I - a V + b V^2), and |v x v_s| <= 3 (|d x c| + |d x u| + |c x u|) (the
    // Hermite basis and its derivative are below 1 and 3/2 on [0, 1]). Slerp segments have
    // v x v_s = 0.
    fn check_bounds(&self) -> Result<()> {
        let three = T::from_f64(3.0);
        let six = three + three;
        let limit = T::MAX / T::from_f64(64.0);
        for (i, &[d, c, u]) in self.segments.iter().enumerate() {
            let h = self.steps[i];
            let (a3, a2) = power_form(d, c, u);
            let vs = (a3 * three).max_abs() + (a2 * T::TWO).max_abs() + c.max_abs();
            let vss = (a3 * six).max_abs() + (a2 * T::TWO).max_abs();
            let cross = three * (d.cross(c).norm() + d.cross(u).norm() + c.cross(u).norm());
            // In the caller's time unit (the segments are stored in scaled time `t p`), so
            // that the rates and accelerations `eval` returns are bounded too.
            let p = self.scale;
            let rate = (T::TWO * vs / h) * p;
            let acc = ((T::TWO * ((vss + vs * cross) / h) / h) * p) * p;
            // `eval` scales by `p / h`, which must stay a float (a step near the subnormals has
            // no finite reciprocal).
            let ok = (p / h).is_finite()
                && [d, c, u]
                    .iter()
                    .all(|&x| finite3(x) && x.max_abs() <= limit);
            if !(ok && rate <= limit && acc <= limit) {
                let s = self.scale.to_f64();
                return Err(Error::TooLarge {
                    what: "spline angular acceleration (rad per time unit squared; keyframes too close in time for the turn between them)",
                    value: {
                        let v = ((vss + vs * cross).to_f64() / h.to_f64()) / h.to_f64() * s * s;
                        if v.is_nan() { f64::INFINITY } else { v }
                    },
                    limit: limit.to_f64(),
                });
            }
        }
        if !(finite3(self.rate_first) && finite3(self.rate_last)) {
            return Err(Error::TooLarge {
                what: "spline angular rate at an end (rad per time unit)",
                value: f64::INFINITY,
                limit: limit.to_f64(),
            });
        }
        Ok(())
    }

    // (R(t), v, v', v'') at time t (derivatives per unit of the caller's time); beyond the ends
    // a constant-rate extension.
    // (R(t), v, v_s, v_ss, k): the derivatives in segment units and the factor `k` to the
    // caller's time unit (v' = v_s k, v'' = v_ss k^2).
    // The last element says the motion there is a constant rate about a fixed axis (slerp's
    // segments and the constant-rate extensions), whose acceleration is exactly zero.
    #[allow(clippy::type_complexity)]
    fn eval(
        &self,
        t: T,
    ) -> (
        UnitQuaternion<T>,
        Vector3<T>,
        Vector3<T>,
        Vector3<T>,
        T,
        bool,
    ) {
        let n = self.times.len();
        let p = self.scale;
        let tp = t * p;
        if t < self.times[0] || t > self.times[n - 1] {
            let (k, i, r) = if t < self.times[0] {
                (0, 0, self.rate_first)
            } else {
                (n - 1, n - 2, self.rate_last)
            };
            // v = r (t - t_k): as a fraction of the end step first (so that two keyframes give
            // slerp's extension), else at twice the half elapsed time.
            let h = self.steps[i];
            let s = (tp - self.knots[k]) / h;
            let s = if s.is_finite() {
                s
            } else {
                half_diff(self.knots[k], tp) / h * T::TWO
            };
            // The end derivative in segment units: exactly d for a slerp segment.
            let [d, c, u] = self.segments[i];
            let e = if k == 0 {
                c
            } else if c == d && u == d {
                d
            } else {
                r * h
            };
            let v = e * s;
            let q = if s.is_finite() && finite3(v) && v.norm().is_finite() {
                self.rotations[k] * UnitQuaternion::exp(v)
            } else {
                self.rotations[k]
                    * UnitQuaternion::exp_scaled(r * p, half_diff(self.times[k], t), 1)
            };
            // v is parallel to the rate, so J_r(v) r = r: report v = 0 for the Jacobians.
            return (q, Vector3::ZERO, r * p, Vector3::ZERO, T::ONE, true);
        }
        let i = segment(&self.knots, tp);
        let h = self.steps[i];
        // s and r = 1 - s, each from its own time difference: near either end of a long
        // segment the nearer one is exact, so the curve there moves with the time itself.
        let (s, r) = if t == self.times[n - 1] {
            (T::ONE, T::ZERO)
        } else {
            ((tp - self.knots[i]) / h, (self.knots[i + 1] - tp) / h)
        };
        let [d, c, u] = self.segments[i];
        let (two, three, four, six) =
            (T::TWO, T::from_f64(3.0), T::from_f64(4.0), T::from_f64(6.0));
        // The Hermite basis and its derivatives in s and r (1 - 3s = r - 2s, 2 - 3s = 2r - s,
        // 6 - 12s = 6 (r - s), ...).
        let (v, vs, vss) = if c == d && u == d {
            (d * s, d, Vector3::ZERO)
        } else {
            (
                d * ((s + three * r) * s * s) + c * (s * r * r) - u * (s * s * r),
                d * (six * s * r) + c * (r * (r - two * s)) - u * (s * (two * r - s)),
                d * (six * (r - s)) + c * (two * s - four * r) - u * (two * r - four * s),
            )
        };
        let q = if t == self.times[n - 1] {
            self.rotations[n - 1]
        } else {
            self.rotations[i] * UnitQuaternion::exp(v)
        };
        (q, v, vs, vss, p / h, c == d && u == d)
    }

    /// The rotation at time `t`: each keyframe exactly at its time, and a finite unit
    /// quaternion for every finite `t`.
    ///
    /// ```
    /// use rotkit::{uses::interpolate::RotationSpline, UnitQuaternion, UnitVector3};
    /// let keys: [UnitQuaternion; 2] = [UnitQuaternion::identity(), UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 1.0)];
    /// let s = RotationSpline::new(&[0.0, 1.0], &keys)?;
    /// assert_eq!(s.rotation(1.0), keys[1]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn rotation(&self, t: T) -> UnitQuaternion<T> {
        self.eval(t).0
    }

    /// The angular velocity at time `t`, in the body or the space frame.
    ///
    /// ```
    /// use rotkit::{uses::interpolate::RotationSpline, UnitQuaternion, UnitVector3, VelocityFrame};
    /// let keys: [UnitQuaternion; 2] = [UnitQuaternion::identity(), UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 1.0)];
    /// let s = RotationSpline::new(&[0.0, 2.0], &keys)?;
    /// assert!((s.angular_velocity(0.7, VelocityFrame::Space).x - 0.5).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn angular_velocity(&self, t: T, frame: VelocityFrame) -> Vector3<T> {
        let (q, v, vs, _, k, _) = self.eval(t);
        let dv = vs * k;
        let body = right_jacobian(v) * dv;
        match frame {
            VelocityFrame::Body => body,
            VelocityFrame::Space => q * body,
        }
    }

    /// The angular acceleration at time `t`, in the body or the space frame (the two are
    /// related by the rotation, since `d/dt (R w_b) = R w_b'`).
    ///
    /// ```
    /// use rotkit::{uses::interpolate::RotationSpline, UnitQuaternion, UnitVector3, VelocityFrame};
    /// let keys: [UnitQuaternion; 2] = [UnitQuaternion::identity(), UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 1.0)];
    /// let s = RotationSpline::new(&[0.0, 2.0], &keys)?;
    /// assert!(s.angular_acceleration(0.7, VelocityFrame::Body).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn angular_acceleration(&self, t: T, frame: VelocityFrame) -> Vector3<T> {
        let (q, v, vs, vss, k, constant_rate) = self.eval(t);
        if constant_rate {
            return Vector3::ZERO;
        }
        let body = right_jacobian(v) * ((vss * k) * k) + right_jacobian_rate_term(v, vs * k);
        match frame {
            VelocityFrame::Body => body,
            VelocityFrame::Space => q * body,
        }
    }

    /// The keyframe times.
    ///
    /// ```
    /// use rotkit::{uses::interpolate::RotationSpline, UnitQuaternion};
    /// let q = UnitQuaternion::<f64>::identity();
    /// assert_eq!(RotationSpline::new(&[0.0, 1.0], &[q, q])?.times(), &[0.0, 1.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn times(&self) -> &[T] {
        &self.times
    }
}

// A power-of-two time unit in which every step is finite: the scale (1, or 1/2 when a time
// step overflows), the times in it (the knots) and their steps.
fn time_unit<T: Real>(times: &[T]) -> Result<(T, Vec<T>, Vec<T>)> {
    let all_finite = times.windows(2).all(|w| (w[1] - w[0]).is_finite());
    let scale = if all_finite { T::ONE } else { T::HALF };
    let knots: Vec<T> = times.iter().map(|&t| t * scale).collect();
    let steps: Vec<T> = knots.windows(2).map(|w| w[1] - w[0]).collect();
    if steps.iter().any(|&h| h <= T::ZERO) {
        // Halving lost a subnormal step next to a time span beyond the float range.
        return Err(Error::TooLarge {
            what: "ratio of the keyframe time span to its shortest step",
            value: f64::INFINITY,
            limit: (T::MAX / T::MIN_POSITIVE).to_f64(),
        });
    }
    Ok((scale, knots, steps))
}

// The body rates at the keyframes, and per segment the Hermite data [d, c, u] (see
// `RotationSpline::segments`).
type RatesAndSegments<T> = (Vec<Vector3<T>>, Vec<[Vector3<T>; 3]>);

// The body rates at the keyframes and each segment's Hermite data [d, c, u] (see
// `RotationSpline`) from the chords `d` and chord rates of the segments.
fn hermite_segments<T: Real>(
    steps: &[T],
    d: &[Vector3<T>],
    chord: &[Vector3<T>],
    ends: SplineEnds,
) -> Result<RatesAndSegments<T>> {
    let n = steps.len() + 1;
    let (w, mut seg) = if n == 2 {
        // Slerp: v(s) = d s.
        (vec![chord[0], chord[0]], vec![[d[0], d[0], d[0]]])
    } else {
        let w = solve_rates(steps, d, chord, ends)?;
        let seg = (0..n - 1)
            .map(|i| {
                let c = w[i] * steps[i];
                let u = right_jacobian_inverse(d[i]) * w[i + 1] * steps[i];
                [d[i], c, u]
            })
            .collect::<Vec<_>>();
        (w, seg)
    };
    if ends == SplineEnds::Scipy {
        // The end rates are the chord rates: the end derivatives are d exactly.
        seg[0][1] = d[0];
        seg[n - 2][2] = d[n - 2];
    }
    Ok((w, seg))
}

// The body rates at the keyframes (scaled time units): Newton's method on the C2 conditions.
// Row k, scaled by m = min(dt_k-1, dt_k) with a = m / dt_k-1, b = m / dt_k (a term is absent
// at an end):
//   2 a J_r(d_k-1) w_k-1 + 4 (a + b) w_k + 2 b J_r^-1(d_k) w_k+1 - 6 a d_k-1 / dt_k-1
//     - 6 b d_k / dt_k + rate_term(d_k-1, m J_r^-1(d_k-1) w_k) / m = 0
// (the acceleration at the end of segment k-1 minus that at the start of segment k, times m;
// the rate term is quadratic, so m^2 of it is taken inside). Natural ends use rows 0 and n-1
// as written (zero acceleration); scipy's fix w_0 and w_n-1 at the chord rates.
fn solve_rates<T: Real>(
    steps: &[T],
    d: &[Vector3<T>],
    chord: &[Vector3<T>],
    ends: SplineEnds,
) -> Result<Vec<Vector3<T>>> {
    let n = steps.len() + 1;
    let (first, last) = match ends {
        SplineEnds::Natural => (0, n - 1),
        SplineEnds::Scipy => (1, n - 2),
    };
    let sys = C2System {
        steps,
        d,
        chord,
        jr: d.iter().map(|&v| right_jacobian(v)).collect(),
        ji: d.iter().map(|&v| right_jacobian_inverse(v)).collect(),
        first,
        last,
    };
    let mut w = vec![Vector3::ZERO; n];
    if ends == SplineEnds::Scipy {
        w[0] = chord[0];
        w[n - 1] = chord[n - 2];
    }
    // From the linear solution; if Newton does not converge from there (a long segment next
    // to a short one, turning fast), by continuation: the nonlinear term switched on in eight
    // stages, each started from the last (E. L. Allgower and K. Georg, "Numerical
    // Continuation Methods", 1990, ch. 1).
    let failed = |rel: T| Error::NotConverged {
        what: "spline angular rates (Newton on the C2 conditions, with continuation; the keyframes turn too fast for their time steps)",
        iterations: NEWTON_CAP,
        residual: rel.to_f64(),
    };
    match sys.newton(w.clone(), T::ONE) {
        Ok((w, _)) => Ok(w),
        Err(_) => {
            let stages = 8;
            for stage in 1..=stages {
                let mu = T::from_f64(stage as f64 / stages as f64);
                w = sys.newton(w, mu).map_err(failed)?.0;
            }
            Ok(w)
        }
    }
}

// The C2 conditions of `solve_rates`: the segments' steps, chords `d` and chord rates, the
// right Jacobians of the chords and their inverses, and the rows solved for (`first..=last`:
// all for natural ends, the interior for scipy's).
struct C2System<'x, T: Real> {
    steps: &'x [T],
    d: &'x [Vector3<T>],
    chord: &'x [Vector3<T>],
    jr: Vec<Matrix3<T>>,
    ji: Vec<Matrix3<T>>,
    first: usize,
    last: usize,
}

impl<T: Real> C2System<'_, T> {
    // Row weights (a, b, m) of knot k.
    fn weights(&self, k: usize) -> (T, T, T) {
        let (steps, n) = (self.steps, self.steps.len() + 1);
        let m = match (k > 0, k < n - 1) {
            (true, true) => steps[k - 1].min(steps[k]),
            (true, false) => steps[k - 1],
            _ => steps[k],
        };
        let a = if k > 0 { m / steps[k - 1] } else { T::ZERO };
        let b = if k < n - 1 { m / steps[k] } else { T::ZERO };
        (a, b, m)
    }

    // The natural size of the rate at knot k, for the convergence test.
    fn size(&self, k: usize, w: &[Vector3<T>]) -> T {
        let (chord, n) = (self.chord, self.steps.len() + 1);
        let mut s = w[k].max_abs();
        if k > 0 {
            s = s.max(chord[k - 1].max_abs());
        }
        if k < n - 1 {
            s = s.max(chord[k].max_abs());
        }
        s
    }

    // The residual of row k; `mu` scales the nonlinear term (1 for the spline; below 1 on a
    // continuation path).
    fn residual(&self, k: usize, w: &[Vector3<T>], mu: T) -> Vector3<T> {
        let (jr, ji, d, chord, n) = (&self.jr, &self.ji, self.d, self.chord, self.steps.len() + 1);
        let (two, four, six) = (T::TWO, T::from_f64(4.0), T::from_f64(6.0));
        let (a, b, m) = self.weights(k);
        let mut f = Vector3::ZERO;
        if k > 0 {
            let x = ji[k - 1] * w[k] * m;
            f += jr[k - 1] * w[k - 1] * (two * a) + w[k] * (four * a) - chord[k - 1] * (six * a)
                + right_jacobian_rate_term(d[k - 1], x) * (mu / m);
        }
        if k < n - 1 {
            f += w[k] * (four * b) + ji[k] * w[k + 1] * (two * b) - chord[k] * (six * b);
        }
        f
    }

    // The sum of the sizes of the terms of row k: a residual below a few eps of it is at
    // rounding level (a backward error).
    fn row_size(&self, k: usize, w: &[Vector3<T>], mu: T) -> T {
        let (jr, ji, d, chord, n) = (&self.jr, &self.ji, self.d, self.chord, self.steps.len() + 1);
        let (two, four, six) = (T::TWO, T::from_f64(4.0), T::from_f64(6.0));
        let (a, b, m) = self.weights(k);
        let mut t = T::ZERO;
        if k > 0 {
            let x = ji[k - 1] * w[k] * m;
            t += (jr[k - 1] * w[k - 1]).max_abs() * (two * a)
                + w[k].max_abs() * (four * a)
                + chord[k - 1].max_abs() * (six * a)
                + right_jacobian_rate_term(d[k - 1], x).max_abs() * (mu / m);
        }
        if k < n - 1 {
            t += w[k].max_abs() * (four * b)
                + (ji[k] * w[k + 1]).max_abs() * (two * b)
                + chord[k].max_abs() * (six * b);
        }
        t
    }

    // Newton's method from `w` on the system with the nonlinear term scaled by `mu`; the last
    // step's size (relative) if it does not reach rounding level.
    fn newton(
        &self,
        mut w: Vec<Vector3<T>>,
        mu: T,
    ) -> core::result::Result<(Vec<Vector3<T>>, T), T> {
        let (jr, ji, d, n) = (&self.jr, &self.ji, self.d, self.steps.len() + 1);
        let (first, last) = (self.first, self.last);
        let (two, four) = (T::TWO, T::from_f64(4.0));
        let rows = last + 1 - first;
        // Converged: each row's residual within 8 eps of the sum of its terms' sizes (a
        // backward error at rounding level: the terms are formed to a few eps each). Where a
        // fast turn |x| (radians) on a segment makes the rate term's rounding larger, a step
        // that no longer halves (Newton's steps shrink quadratically until rounding stops
        // them) with step and backward error within 64 eps max(1, |x|) is at rounding level
        // too.
        let base_tol = T::EPSILON * T::from_f64(64.0);
        let mut rel = T::MAX;
        let mut prev = T::MAX;
        for _ in 0..NEWTON_CAP {
            let mut lower = vec![Matrix3::ZERO; rows];
            let mut diag = vec![Matrix3::ZERO; rows];
            let mut upper = vec![Matrix3::ZERO; rows];
            let mut rhs = vec![Vector3::ZERO; rows];
            for (r, k) in (first..=last).enumerate() {
                let (a, b, m) = self.weights(k);
                diag[r] = Matrix3::IDENTITY.scale(four * (a + b));
                if k > 0 {
                    lower[r] = jr[k - 1].scale(two * a);
                    let x = ji[k - 1] * w[k] * m;
                    diag[r] = diag[r] + (rate_term_jacobian(d[k - 1], x) * ji[k - 1]).scale(mu);
                }
                if k < n - 1 {
                    upper[r] = ji[k].scale(two * b);
                }
                rhs[r] = -self.residual(k, &w, mu);
            }
            let Some(step) = solve_block_tridiagonal(&lower, &diag, &upper, &rhs) else {
                return Err(rel);
            };
            rel = T::ZERO;
            let mut turn = T::ONE;
            for (r, k) in (first..=last).enumerate() {
                w[k] += step[r];
                let sz = self.size(k, &w);
                let e = step[r].max_abs();
                rel = rel.max(if e == T::ZERO { T::ZERO } else { e / sz });
                if k > 0 {
                    turn = turn.max((ji[k - 1] * w[k] * self.weights(k).2).max_abs());
                }
            }
            if !(w.iter().all(|&x| finite3(x))) {
                break;
            }
            let backward = (first..=last).fold(T::ZERO, |m, k| {
                let sz = self.row_size(k, &w, mu);
                let f = self.residual(k, &w, mu).max_abs();
                m.max(if f == T::ZERO { T::ZERO } else { f / sz })
            });
            if backward <= T::EPSILON * T::from_f64(8.0)
                || (rel <= base_tol * turn && rel > prev * T::HALF && backward <= base_tol * turn)
            {
                return Ok((w, rel));
            }
            prev = rel;
        }
        Err(rel)
    }
}
