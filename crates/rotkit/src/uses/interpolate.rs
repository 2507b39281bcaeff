//! Interpolation (the lecture's list of uses): slerp, nlerp, powers, and curves through timed
//! keyframes (piecewise slerp and a C2 spline).

use crate::spatial::euler::VelocityFrame;
use crate::uses::calculus::{right_jacobian, right_jacobian_inverse, right_jacobian_rate_term};
use crate::{Matrix3, Real, Result, RotationVector, UnitQuaternion, Vector3};

use alloc::{vec, vec::Vec};

fn exp<T: Real>(v: Vector3<T>) -> UnitQuaternion<T> {
    RotationVector::new_unchecked(v).to_quaternion()
}

fn log<T: Real>(q: UnitQuaternion<T>) -> Vector3<T> {
    RotationVector::from_quaternion(q).vector()
}

impl<T: Real> UnitQuaternion<T> {
    /// Spherical linear interpolation from `self` (`t = 0`) to `other` (`t = 1`) the short way,
    /// at constant angular speed; any `t` (outside `[0, 1]` it extrapolates along the same
    /// great circle).
    ///
    /// Computed as `q0 exp(t log(q0^-1 q1))` from the nearer end, with the accurate log and exp
    /// of this crate: no division by `sin` of the angle, so it is as accurate for rotations
    /// 1e-15 apart as for rotations nearly pi apart, and both endpoints are exact.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let a: UnitQuaternion = UnitQuaternion::identity();
    /// let b = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1.0);
    /// let m = a.slerp(b, 0.25);
    /// assert!((m.angle() - 0.25).abs() < 1e-16);
    /// assert_eq!(a.slerp(b, 1.0), b);
    /// ```
    #[must_use]
    pub fn slerp(self, other: Self, t: T) -> Self {
        let other = if self.dot(other) < T::ZERO {
            other.negated()
        } else {
            other
        };
        if t == T::ZERO {
            return self;
        }
        if t == T::ONE {
            return other;
        }
        if t <= T::HALF {
            self * exp(log(self.inverse() * other) * t)
        } else {
            other * exp(log(other.inverse() * self) * (T::ONE - t))
        }
    }

    /// Normalised linear interpolation, the short way: cheaper than [`slerp`](Self::slerp),
    /// the same path, but not at constant speed.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let a: UnitQuaternion = UnitQuaternion::identity();
    /// let b = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 1.0);
    /// assert!((a.nlerp(b, 0.5).angle() - 0.5).abs() < 1e-15); // the midpoint is exact
    /// ```
    #[must_use]
    pub fn nlerp(self, other: Self, t: T) -> Self {
        let other = if self.dot(other) < T::ZERO {
            other.negated()
        } else {
            other
        };
        let s = T::ONE - t;
        let (a, b) = (self.to_wxyz(), other.to_wxyz());
        // With aligned signs the combination has length >= 1/sqrt 2 for t in [0, 1]; outside
        // it cannot vanish either (it is a multiple of q0 only if q1 = q0).
        Self::new_normalize(
            s * a[0] + t * b[0],
            s * a[1] + t * b[1],
            s * a[2] + t * b[2],
            s * a[3] + t * b[3],
        )
        .unwrap_or(self)
    }

    /// The rotation scaled by `t`: the same axis, `t` times the angle (`q^t = exp(t log q)`,
    /// with the angle taken in `[0, pi]`).
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let q: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.6);
    /// assert!((q.powf(0.5).angle() - 0.3).abs() < 1e-16);
    /// assert!(q.powf(2.0).angle_to(q * q) < 1e-15);
    /// ```
    #[must_use]
    pub fn powf(self, t: T) -> Self {
        exp(log(self) * t)
    }
}

// The segment holding `t`: the last keyframe index i with times[i] <= t, clamped to 0..n-2.
fn segment<T: Real>(times: &[T], t: T) -> usize {
    let n = times.len();
    let i = times.partition_point(|&x| x <= t);
    i.saturating_sub(1).min(n - 2)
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
}

impl<T: Real> Slerp<T> {
    /// Keyframes `(times[i], rotations[i])`; times strictly increasing, at least two.
    ///
    /// ```
    /// use rotkit::{uses::interpolate::Slerp, UnitQuaternion};
    /// let q = UnitQuaternion::<f64>::identity();
    /// assert!(Slerp::new(&[0.0, 0.0], &[q, q]).is_err()); // repeated time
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
        Ok(Self {
            times: times.to_vec(),
            rotations: r,
        })
    }

    /// The rotation at time `t` (beyond the ends, the end segments are extended).
    ///
    /// ```
    /// use rotkit::{uses::interpolate::Slerp, UnitQuaternion};
    /// let q = UnitQuaternion::<f64>::identity();
    /// let s = Slerp::new(&[0.0, 1.0], &[q, q])?;
    /// assert_eq!(s.rotation(0.3), q);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn rotation(&self, t: T) -> UnitQuaternion<T> {
        let i = segment(&self.times, t);
        let u = (t - self.times[i]) / (self.times[i + 1] - self.times[i]);
        self.rotations[i].slerp(self.rotations[i + 1], u)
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
        let (q0, q1) = (self.rotations[i], self.rotations[i + 1]);
        let body = log(q0.inverse() * q1) / (self.times[i + 1] - self.times[i]);
        match frame {
            // The body rate is constant along the segment, and so is R w_b (w_b is the axis).
            VelocityFrame::Body => body,
            VelocityFrame::Space => q0 * body,
        }
    }
}

/// A C2 interpolating spline through timed keyframes: continuous rotation, angular rate and
/// angular acceleration (as scipy's `RotationSpline`).
///
/// On segment `i`, `R(t) = R_i exp(v_i(t - t_i))` with `v_i` a cubic, `v_i(0) = 0`,
/// `v_i(dt_i) = log(R_i^-1 R_i+1)`. The body angular velocity is `w = J_r(v) v'`, so given the
/// rates `w_k` at the keyframes each cubic is a Hermite cubic, and continuity of the angular
/// acceleration `w' = J_r(v) v'' + (d/dt J_r(v)) v'` at the interior keyframes is a block
/// tridiagonal system in the rates, solved by a few fixed-point passes on its one nonlinear
/// term. The ends are natural (zero angular acceleration); beyond them the spline continues at
/// constant angular velocity, which keeps it C2. Two keyframes give exactly slerp.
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
    rotations: Vec<UnitQuaternion<T>>,
    // Per segment: v(s) = a s^3 + b s^2 + c s.
    coeffs: Vec<[Vector3<T>; 3]>,
    // Body rates at the two ends (for extension beyond them).
    rate_first: Vector3<T>,
    rate_last: Vector3<T>,
}

// 3x3 block tridiagonal solve (block Thomas): lower[k] x[k-1] + diag[k] x[k] + upper[k] x[k+1]
// = rhs[k]. The system is block diagonally dominant (diagonal 4/dt + 4/dt', off-diagonal
// 2/dt times near-orthogonal matrices), so no pivoting is needed.
fn solve_block_tridiagonal<T: Real>(
    lower: &[Matrix3<T>],
    diag: &[Matrix3<T>],
    upper: &[Matrix3<T>],
    rhs: &[Vector3<T>],
) -> Vec<Vector3<T>> {
    let n = diag.len();
    let inv = |m: &Matrix3<T>| m.cofactor().transpose().scale(T::ONE / m.determinant());
    let mut c = Vec::with_capacity(n);
    let mut d = Vec::with_capacity(n);
    let mut m_inv = inv(&diag[0]);
    c.push(m_inv * upper[0]);
    d.push(m_inv * rhs[0]);
    for k in 1..n {
        let m = diag[k] - lower[k] * c[k - 1];
        m_inv = inv(&m);
        c.push(m_inv * upper[k]);
        d.push(m_inv * (rhs[k] - lower[k] * d[k - 1]));
    }
    let mut x = d;
    for k in (0..n - 1).rev() {
        x[k] = x[k] - c[k] * x[k + 1];
    }
    x
}

impl<T: Real> RotationSpline<T> {
    /// Fits the spline; times strictly increasing, at least two keyframes, all finite.
    ///
    /// ```
    /// use rotkit::{uses::interpolate::RotationSpline, Error, UnitQuaternion};
    /// let q = UnitQuaternion::<f64>::identity();
    /// assert!(matches!(RotationSpline::new(&[1.0, 0.0], &[q, q]), Err(Error::UnsortedKeyframes { .. })));
    /// assert!(matches!(RotationSpline::new(&[1.0], &[q]), Err(Error::TooFewKeyframes { .. })));
    /// ```
    pub fn new(times: &[T], rotations: &[UnitQuaternion<T>]) -> Result<Self> {
        super::check_times(times, rotations.len(), 2)?;
        let n = times.len();
        let rot: Vec<UnitQuaternion<T>> = rotations.to_vec();
        let dt: Vec<T> = times.windows(2).map(|w| w[1] - w[0]).collect();
        let dth: Vec<Vector3<T>> = (0..n - 1)
            .map(|i| log(rot[i].inverse() * rot[i + 1]))
            .collect();
        let jr: Vec<Matrix3<T>> = dth.iter().map(|&v| right_jacobian(v)).collect();
        let jr_inv: Vec<Matrix3<T>> = dth.iter().map(|&v| right_jacobian_inverse(v)).collect();
        let two = T::TWO;
        let four = two + two;
        let six = four + two;

        // Rows: k = 0 (start, natural), 1..n-2 (C2), n-1 (end, natural).
        let zero = Matrix3::ZERO;
        let mut lower = vec![zero; n];
        let mut diag = vec![zero; n];
        let mut upper = vec![zero; n];
        let mut base = vec![Vector3::ZERO; n];
        diag[0] = Matrix3::IDENTITY.scale(four / dt[0]);
        upper[0] = jr_inv[0].scale(two / dt[0]);
        base[0] = dth[0] * (six / (dt[0] * dt[0]));
        for k in 1..n {
            let (p, dp) = (k - 1, dt[k - 1]);
            lower[k] = jr[p].scale(two / dp);
            diag[k] = Matrix3::IDENTITY.scale(four / dp);
            base[k] = dth[p] * (six / (dp * dp));
            if k < n - 1 {
                diag[k] = diag[k] + Matrix3::IDENTITY.scale(four / dt[k]);
                upper[k] = jr_inv[k].scale(two / dt[k]);
                base[k] += dth[k] * (six / (dt[k] * dt[k]));
            }
        }
        // Fixed point on the nonlinear term (d/dt J_r) v' at the end of each segment.
        let mut rates = solve_block_tridiagonal(&lower, &diag, &upper, &base);
        let tol = T::EPSILON * T::from_f64(16.0);
        for _ in 0..50 {
            let mut rhs = base.clone();
            for k in 1..n {
                let u = jr_inv[k - 1] * rates[k];
                rhs[k] -= right_jacobian_rate_term(dth[k - 1], u);
            }
            let next = solve_block_tridiagonal(&lower, &diag, &upper, &rhs);
            let scale = next
                .iter()
                .fold(T::ZERO, |m, r| m.max(r.max_abs()))
                .max(T::MIN_POSITIVE);
            let change = next
                .iter()
                .zip(&rates)
                .fold(T::ZERO, |m, (a, b)| m.max((*a - *b).max_abs()));
            rates = next;
            if change <= tol * scale {
                break;
            }
        }
        let coeffs = (0..n - 1)
            .map(|i| {
                let (h, c, u, d) = (dt[i], rates[i], jr_inv[i] * rates[i + 1], dth[i]);
                let three = T::from_f64(3.0);
                let b = (d * three - c * (two * h) - u * h) / (h * h);
                let a = (c * h + u * h - d * two) / (h * h * h);
                [a, b, c]
            })
            .collect();
        Ok(Self {
            times: times.to_vec(),
            rotations: rot,
            coeffs,
            rate_first: rates[0],
            rate_last: rates[n - 1],
        })
    }

    // (R(t), v, v', v'') at time t; beyond the ends a constant-rate extension.
    fn eval(&self, t: T) -> (UnitQuaternion<T>, Vector3<T>, Vector3<T>, Vector3<T>) {
        let n = self.times.len();
        let (r0, v, dv, ddv) = if t < self.times[0] {
            let s = t - self.times[0];
            (
                self.rotations[0],
                self.rate_first * s,
                self.rate_first,
                Vector3::ZERO,
            )
        } else if t > self.times[n - 1] {
            let s = t - self.times[n - 1];
            (
                self.rotations[n - 1],
                self.rate_last * s,
                self.rate_last,
                Vector3::ZERO,
            )
        } else {
            let i = segment(&self.times, t);
            let s = t - self.times[i];
            let [a, b, c] = self.coeffs[i];
            let three = T::from_f64(3.0);
            let v = ((a * s + b) * s + c) * s;
            let dv = (a * (three * s) + b * T::TWO) * s + c;
            let ddv = a * (three * T::TWO * s) + b * T::TWO;
            (self.rotations[i], v, dv, ddv)
        };
        (r0 * exp(v), v, dv, ddv)
    }

    /// The rotation at time `t`.
    ///
    /// ```
    /// use rotkit::{uses::interpolate::RotationSpline, UnitQuaternion, UnitVector3};
    /// let keys: [UnitQuaternion; 2] = [UnitQuaternion::identity(), UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 1.0)];
    /// let s = RotationSpline::new(&[0.0, 1.0], &keys)?;
    /// assert!(s.rotation(1.0).angle_to(keys[1]) < 1e-15);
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
        let (q, v, dv, _) = self.eval(t);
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
        let (q, v, dv, ddv) = self.eval(t);
        let body = right_jacobian(v) * ddv + right_jacobian_rate_term(v, dv);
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
