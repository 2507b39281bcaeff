//! Interpolation of spatial displacements: between two ([`sclerp`], the constant-twist screw
//! path, and [`decoupled`], slerp plus a straight line) and through timed keyframes
//! ([`RigidSlerp`], piecewise, and [`RigidSpline`], C2).
//!
//! Which path, and why:
//! - the screw path `a exp(t log(a^-1 b))` (ScLERP, K. Shoemake's slerp carried to dual
//!   quaternions by L. Kavan et al., "Geometric skinning with approximate dual quaternion
//!   blending", 2008) moves at a constant body and space twist: every body point on a helix
//!   about the fixed screw axis of `a^-1 b`. It is bi-invariant: `sclerp(g a h, g b h, t) =
//!   g sclerp(a, b, t) h`, so it depends neither on the fixed frame nor on the body reference
//!   point;
//! - the decoupled path slerps the rotation and moves the translation (the body origin) on a
//!   straight line at constant speed: what most animation and camera code does. It does not
//!   depend on the fixed frame, but it does depend on the body reference point.
//!
//! The two agree for pure rotations about the body origin and for pure translations.

use crate::rigid::group::exp_scaled;
use crate::uses::interpolate::{RotationSpline, SplineEnds, fraction, half_diff, segment};
use crate::{Displacement3, Error, Real, Result, Twist3, Vector3, VelocityFrame};
use alloc::vec::Vec;

/// The screw interpolation (ScLERP) `a exp(t log(a^-1 b))`: `a` at `t = 0` and `b` at `t = 1`
/// exactly, at a constant twist in between (the short way round: the relative rotation angle
/// is in `[0, pi]`); `t` outside `[0, 1]` extrapolates. Above `t = 1/2` it is evaluated from
/// `b`'s end, `b exp(-(1 - t) log(a^-1 b))` (the same curve, the shorter step). The
/// logarithm is accurate at angles near 0 and near pi and for nearly pure translations
/// ([`Displacement3::log`]).
///
/// ```
/// use rotkit::{rigid::interpolate::sclerp, Displacement3, Twist3, Vector3};
/// use std::f64::consts::PI;
/// // A half turn about z with a rise of 2 along it: half way is a quarter turn, a rise of 1.
/// let b = Displacement3::exp(Twist3::new(Vector3::new(0.0, 0.0, PI), Vector3::new(0.0, 0.0, 2.0)));
/// let m = sclerp(Displacement3::identity(), b, 0.5);
/// assert!((m.angle() - PI / 2.0).abs() < 1e-15 && (m.translation().z - 1.0).abs() < 1e-15);
/// assert_eq!(sclerp(Displacement3::identity(), b, 1.0), b);
/// ```
#[doc(alias("screw_interpolation", "dual_quaternion_slerp", "interpolate"))]
#[must_use]
pub fn sclerp<T: Real>(a: Displacement3<T>, b: Displacement3<T>, t: T) -> Displacement3<T> {
    if t == T::ZERO {
        return a;
    }
    if t == T::ONE {
        return b;
    }
    let xi = (a.inverse() * b).log();
    // One logarithm for both halves (at exactly pi, log(b^-1 a) may pick the other axis sign).
    if t <= T::HALF {
        a * exp_scaled(xi, t)
    } else {
        b * exp_scaled(-xi, T::ONE - t)
    }
}

/// The decoupled interpolation: the rotation by slerp ([`crate::UnitQuaternion::slerp`]) and
/// the translation on the straight line `(1 - t) t_a + t t_b`; `a` at `t = 0` and `b` at
/// `t = 1` exactly, `t` outside `[0, 1]` extrapolates.
///
/// ```
/// use rotkit::{rigid::interpolate::decoupled, Displacement3, UnitQuaternion, UnitVector3, Vector3};
/// let a: Displacement3 = Displacement3::from_translation(Vector3::new(0.0, 0.0, 0.0));
/// let b = Displacement3::new(UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1.0), Vector3::new(4.0, 0.0, 0.0));
/// let m = decoupled(a, b, 0.25);
/// assert_eq!(m.translation(), Vector3::new(1.0, 0.0, 0.0));
/// assert!((m.angle() - 0.25).abs() < 1e-16);
/// ```
#[doc(alias("lerp", "slerp_lerp"))]
#[must_use]
pub fn decoupled<T: Real>(a: Displacement3<T>, b: Displacement3<T>, t: T) -> Displacement3<T> {
    let r = a.rotation().slerp(b.rotation(), t);
    // Each end weighted by its own fraction: exact at 0 and 1, no difference to overflow.
    let p = a.translation() * (T::ONE - t) + b.translation() * t;
    Displacement3::new(r, p)
}

/// Which path a [`RigidSlerp`] takes between keyframes (see the [module notes](self)).
///
/// ```
/// use rotkit::rigid::interpolate::RigidPath;
/// assert_eq!(RigidPath::default(), RigidPath::Screw);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RigidPath {
    /// The constant-twist screw path ([`sclerp`]).
    #[default]
    Screw,
    /// Slerp of the rotation and a straight line for the translation ([`decoupled`]).
    Decoupled,
}

// A twist's rate over a step, `xi / (b - a)`, checked: at most MAX / 8 so that its image in
// the other frame (a rotation and a cross product with a translation) stays within range
// more often; the space-frame image is checked where it is formed.
fn step_rate<T: Real>(xi: Twist3<T>, a: T, b: T, what: &'static str) -> Result<Twist3<T>> {
    let h = half_diff(a, b);
    let r = Twist3::new((xi.angular * T::HALF) / h, (xi.linear * T::HALF) / h);
    let limit = T::MAX / T::from_f64(8.0);
    if r.is_finite() && r.max_abs() <= limit {
        Ok(r)
    } else {
        Err(Error::TooLarge {
            what,
            value: xi.max_abs().to_f64() / (b.to_f64() - a.to_f64()),
            limit: limit.to_f64(),
        })
    }
}

fn finite_twist<T: Real>(xi: Twist3<T>) -> Result<Twist3<T>> {
    if xi.is_finite() {
        Ok(xi)
    } else {
        Err(Error::TooLarge {
            what: "space-frame twist between keyframes (the translations are too large for the turn rate)",
            value: f64::INFINITY,
            limit: f64::MAX,
        })
    }
}

// Beyond the keyframes the translation grows without bound (the end segment extended): the
// error when a value there is not a float. `value`: the time past the nearest end keyframe;
// `limit`: the elapsed time up to which `start + speed * elapsed`, times `factor`, stays below
// the largest float (a sufficient bound: `|exp(s xi)|`'s translation is at most `s |v|`).
fn beyond_ends<T: Real>(
    what: &'static str,
    times: &[T],
    t: T,
    start: Vector3<T>,
    speed: T,
    factor: f64,
) -> Error {
    let n = times.len();
    let end = if t < times[0] { times[0] } else { times[n - 1] };
    let elapsed = (half_diff(end, t).to_f64() * 2.0).abs();
    let max = T::MAX.to_f64() / factor.max(1.0);
    let limit = ((max - start.norm().to_f64()) / speed.to_f64()).max(0.0);
    Error::TooLarge {
        what,
        value: elapsed,
        limit: if limit.is_nan() { 0.0 } else { limit },
    }
}

const PAST_END: &str = "time past the end keyframe (the translation extended beyond the keyframes would leave the float range)";
const PAST_END_TWIST: &str = "time past the end keyframe (the space-frame twist's linear part, the turn rate times the translation extended beyond the keyframes, would leave the float range)";

/// Piecewise interpolation through timed keyframes, mirroring
/// [`Slerp`](crate::uses::interpolate::Slerp): on each segment the screw path (constant twist)
/// or the decoupled path ([`RigidPath`]); continuous displacement, twist jumping at the
/// keyframes; each keyframe exactly at its time.
///
/// ```
/// use rotkit::{rigid::interpolate::RigidSlerp, Displacement3, Vector3, VelocityFrame};
/// let keys = [Displacement3::identity(), Displacement3::from_translation(Vector3::new(2.0, 0.0, 0.0))];
/// let s = RigidSlerp::new(&[0.0, 4.0], &keys)?;
/// assert_eq!(s.displacement(1.0)?.translation(), Vector3::new(0.5, 0.0, 0.0));
/// assert_eq!(s.twist(3.0, VelocityFrame::Body)?.linear, Vector3::new(0.5, 0.0, 0.0));
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct RigidSlerp<T = f64> {
    times: Vec<T>,
    keys: Vec<Displacement3<T>>,
    path: RigidPath,
    // Per segment: the screw path's body and space twists (both constant), or the decoupled
    // path's body angular rate (in `angular`) and the translation's velocity (in `linear`).
    rates: Vec<(Twist3<T>, Twist3<T>)>,
}

impl<T: Real> RigidSlerp<T> {
    /// Keyframes `(times[i], displacements[i])` on the screw path; times finite and strictly
    /// increasing, at least two. Errors as [`with_path`](Self::with_path).
    ///
    /// ```
    /// use rotkit::{rigid::interpolate::RigidSlerp, Displacement3, Error};
    /// let d = Displacement3::<f64>::identity();
    /// assert!(matches!(RigidSlerp::new(&[1.0, 0.0], &[d, d]), Err(Error::UnsortedKeyframes { .. })));
    /// assert!(matches!(RigidSlerp::new(&[1.0], &[d]), Err(Error::TooFewKeyframes { .. })));
    /// ```
    pub fn new(times: &[T], displacements: &[Displacement3<T>]) -> Result<Self> {
        Self::with_path(times, displacements, RigidPath::Screw)
    }

    /// Keyframes on the given path. Errors: [`Error::WrongLength`], [`Error::TooFewKeyframes`],
    /// [`Error::NotFinite`], [`Error::UnsortedKeyframes`] for the times, and
    /// [`Error::TooLarge`] when a segment's twist would not be a float (a turn or a move too
    /// large for its time step).
    ///
    /// ```
    /// use rotkit::{rigid::interpolate::{RigidPath, RigidSlerp}, Displacement3, Vector3};
    /// let keys = [Displacement3::identity(), Displacement3::from_translation(Vector3::new(1e300, 0.0, 0.0))];
    /// assert!(RigidSlerp::with_path(&[0.0, 1e-300], &keys, RigidPath::Decoupled).is_err());
    /// assert!(RigidSlerp::with_path(&[0.0, 1.0], &keys, RigidPath::Decoupled).is_ok());
    /// ```
    pub fn with_path(
        times: &[T],
        displacements: &[Displacement3<T>],
        path: RigidPath,
    ) -> Result<Self> {
        crate::uses::check_times(times, displacements.len(), 2)?;
        let mut rates = Vec::with_capacity(times.len() - 1);
        for i in 0..times.len() - 1 {
            let (a, b) = (displacements[i], displacements[i + 1]);
            let (t0, t1) = (times[i], times[i + 1]);
            let rate = match path {
                RigidPath::Screw => {
                    let body = step_rate(
                        (a.inverse() * b).log(),
                        t0,
                        t1,
                        "twist between keyframes (per time unit; the time step is too short for the motion)",
                    )?;
                    (body, finite_twist(a.transform_twist(body))?)
                }
                RigidPath::Decoupled => {
                    let w = (a.rotation().inverse() * b.rotation()).log();
                    let (p, q) = (a.translation(), b.translation());
                    // The difference halved first where it overflows, doubled back after the
                    // division by the time step.
                    let (dp, back) = if (q - p).is_finite() {
                        (q - p, T::ONE)
                    } else {
                        (q * T::HALF - p * T::HALF, T::TWO)
                    };
                    let r = step_rate(
                        Twist3::new(w, dp),
                        t0,
                        t1,
                        "rate between keyframes (per time unit; the time step is too short for the motion)",
                    )?;
                    let v = finite_twist(Twist3::new(r.angular, r.linear * back))?;
                    // The space twist p' - w x p(t): p(t) on the segment is at most the
                    // larger end (in f64, so that the bound itself cannot overflow for f32).
                    let size = |x: Vector3<T>| x.norm().to_f64();
                    let worst = size(v.linear) + size(v.angular) * size(p).max(size(q));
                    let limit = (T::MAX / T::from_f64(8.0)).to_f64();
                    if worst.is_nan() || worst > limit {
                        return Err(Error::TooLarge {
                            what: "space-frame twist between keyframes, linear part (the translations are too large for the turn rate)",
                            value: worst,
                            limit,
                        });
                    }
                    (v, v)
                }
            };
            rates.push(rate);
        }
        Ok(Self {
            times: times.to_vec(),
            keys: displacements.to_vec(),
            path,
            rates,
        })
    }

    /// The displacement at time `t`: each keyframe exactly at its time; beyond the ends, the
    /// end segments extended (as [`Slerp`](crate::uses::interpolate::Slerp) does).
    ///
    /// Between the keyframes it is always `Ok` (the rates are bounded at construction). Beyond
    /// them the translation grows without bound (linearly in the time past the end): where it
    /// would leave the float range, [`Error::TooLarge`] with the time past the end and a time
    /// up to which it is certainly a float.
    ///
    /// ```
    /// use rotkit::{rigid::interpolate::RigidSlerp, Displacement3, Error, Twist3, Vector3};
    /// let keys = [Displacement3::identity(), Displacement3::exp(Twist3::from_array([0.0, 0.0, 1.0, 1.0, 0.0, 0.0]))];
    /// let s = RigidSlerp::new(&[0.0, 1.0], &keys)?;
    /// assert_eq!(s.displacement(1.0)?, keys[1]);
    /// assert!((s.displacement(2.0)?.log() - Twist3::from_array([0.0, 0.0, 2.0, 2.0, 0.0, 0.0])).max_abs() < 1e-15);
    /// // A move of 1e300 per time unit, extended 1e300 time units past the end.
    /// let far = Displacement3::from_translation(Vector3::new(1e300, 0.0, 0.0));
    /// let s = RigidSlerp::new(&[0.0, 1.0], &[Displacement3::identity(), far])?;
    /// assert!(matches!(s.displacement(1e300), Err(Error::TooLarge { .. })));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn displacement(&self, t: T) -> Result<Displacement3<T>> {
        let d = self.eval(t);
        if d.is_finite() {
            return Ok(d);
        }
        let (body, _) = self.rates[segment(&self.times, t)];
        let n = self.keys.len();
        let key = if t < self.times[0] { 0 } else { n - 1 };
        Err(beyond_ends(
            PAST_END,
            &self.times,
            t,
            self.keys[key].translation(),
            body.linear.norm(),
            1.0,
        ))
    }

    // The displacement at `t`, infinite translations included (beyond the ends).
    fn eval(&self, t: T) -> Displacement3<T> {
        let i = segment(&self.times, t);
        let (a, b) = (self.times[i], self.times[i + 1]);
        let u = fraction(a, b, t);
        let (ka, kb) = (self.keys[i], self.keys[i + 1]);
        if u.is_finite() {
            return match self.path {
                RigidPath::Screw => sclerp(ka, kb, u),
                RigidPath::Decoupled => decoupled(ka, kb, u),
            };
        }
        // Far beyond an end: the end segment's rates for twice the half elapsed time.
        let h = half_diff(a, t);
        let (body, _) = self.rates[i];
        match self.path {
            RigidPath::Screw => {
                let step = exp_scaled(body, h);
                ka * step * step
            }
            RigidPath::Decoupled => {
                let r = crate::uses::motion::integrate_constant(
                    ka.rotation(),
                    body.angular,
                    h,
                    VelocityFrame::Body,
                );
                let r = crate::uses::motion::integrate_constant(
                    r,
                    body.angular,
                    h,
                    VelocityFrame::Body,
                );
                Displacement3::new(r, ka.translation() + body.linear * h + body.linear * h)
            }
        }
    }

    /// The twist at time `t`, in the body (`D^-1 D'`) or the space (`D' D^-1`) frame; at a
    /// keyframe, that of the segment starting there. On the screw path both are constant on a
    /// segment; on the decoupled path the body angular velocity and the translation's velocity
    /// are.
    ///
    /// Always `Ok` except on the decoupled path in the space frame beyond the ends: its linear
    /// part `p' - w x p` grows with the translation `p`, and where it would leave the float
    /// range, [`Error::TooLarge`] as for [`displacement`](Self::displacement).
    ///
    /// ```
    /// use rotkit::{rigid::interpolate::RigidSlerp, Displacement3, Twist3, VelocityFrame};
    /// let xi = Twist3::from_array([0.0, 0.0, 1.0, 1.0, 0.0, 0.0]);
    /// let s = RigidSlerp::new(&[0.0, 0.5], &[Displacement3::identity(), Displacement3::exp(xi * 0.5)])?;
    /// assert!((s.twist(0.2, VelocityFrame::Space)? - xi).max_abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn twist(&self, t: T, frame: VelocityFrame) -> Result<Twist3<T>> {
        let i = segment(&self.times, t);
        let (body, space) = self.rates[i];
        match (self.path, frame) {
            (RigidPath::Screw, VelocityFrame::Body) => Ok(body),
            (RigidPath::Screw, VelocityFrame::Space) => Ok(space),
            (RigidPath::Decoupled, _) => {
                let d = self.eval(t);
                let xi = decoupled_twist(d, body.angular, body.linear, frame);
                if xi.is_finite() {
                    return Ok(xi);
                }
                let key = if t < self.times[0] {
                    0
                } else {
                    self.keys.len() - 1
                };
                Err(beyond_ends(
                    PAST_END_TWIST,
                    &self.times,
                    t,
                    self.keys[key].translation(),
                    body.linear.norm(),
                    body.angular.norm().to_f64(),
                ))
            }
        }
    }

    /// The path between keyframes.
    ///
    /// ```
    /// use rotkit::{rigid::interpolate::{RigidPath, RigidSlerp}, Displacement3};
    /// let d = Displacement3::<f64>::identity();
    /// assert_eq!(RigidSlerp::new(&[0.0, 1.0], &[d, d])?.path(), RigidPath::Screw);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn path(&self) -> RigidPath {
        self.path
    }

    /// The keyframe times.
    ///
    /// ```
    /// use rotkit::{rigid::interpolate::RigidSlerp, Displacement3};
    /// let d = Displacement3::<f64>::identity();
    /// assert_eq!(RigidSlerp::new(&[0.0, 1.0], &[d, d])?.times(), &[0.0, 1.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn times(&self) -> &[T] {
        &self.times
    }
}

// The twist of a motion with body angular velocity `w_b` whose origin moves at `p'`:
// body `(w_b, R^T p')`, space `(R w_b, p' - (R w_b) x p)`.
fn decoupled_twist<T: Real>(
    d: Displacement3<T>,
    w_body: Vector3<T>,
    p_dot: Vector3<T>,
    frame: VelocityFrame,
) -> Twist3<T> {
    let r = d.rotation();
    match frame {
        VelocityFrame::Body => Twist3::new(w_body, r.inverse().rotate(p_dot)),
        VelocityFrame::Space => {
            let w = r.rotate(w_body);
            // Not turning: `w x p` is exactly zero, whatever the (possibly infinite) `p`.
            if w == Vector3::ZERO {
                return Twist3::new(w, p_dot);
            }
            Twist3::new(w, p_dot - w.cross(d.translation()))
        }
    }
}

/// A C2 spline through timed keyframes, in the decoupled form: the rotation is the
/// [`RotationSpline`] of the keyframes' rotations (natural ends) and the translation the
/// natural cubic spline of their translations, on the same (possibly uneven) times. The
/// displacement, its twist and the twist's rate are continuous; each keyframe is reproduced
/// exactly at its time; beyond the ends it continues at a constant angular velocity and a
/// constant translation velocity (C2 there too, the natural ends having no acceleration).
///
/// Why decoupled rather than a cumulative-twist spline on SE(3): the translation is then a
/// piecewise cubic in time (the path of the body origin is the textbook interpolating spline,
/// and the C2 conditions on it are a linear tridiagonal system, solved directly), the rotation
/// is the tested C2 rotation spline, and the curve does not depend on the fixed frame
/// (`g D_i` gives `g D(t)`). The price: like [`decoupled`], it depends on the body reference
/// point, which the screw path ([`RigidSlerp`] with [`RigidPath::Screw`]) does not.
///
/// ```
/// use rotkit::{rigid::interpolate::RigidSpline, Displacement3, Vector3};
/// // Translations on a parabola, x = t^2: the natural spline is C2 and exact at the keys.
/// let times = [0.0, 1.0, 2.0, 3.0];
/// let keys = times.map(|t: f64| Displacement3::from_translation(Vector3::new(t * t, 0.0, 0.0)));
/// let s = RigidSpline::new(&times, &keys)?;
/// assert_eq!(s.displacement(2.0)?, keys[2]);
/// assert!((s.displacement(1.5)?.translation().x - 2.25).abs() < 0.1);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct RigidSpline<T = f64> {
    rotation: RotationSpline<T>,
    times: Vec<T>,
    keys: Vec<Displacement3<T>>,
    // The times times `scale` (a power of two bringing the largest to [1, 2)), their steps.
    scale: T,
    knots: Vec<T>,
    steps: Vec<T>,
    // The translations times `unit` (a power of two bringing the largest to [1, 2)) and the
    // spline's second derivatives in those units per scaled time squared.
    unit: T,
    y: Vec<Vector3<T>>,
    m: Vec<Vector3<T>>,
}

impl<T: Real> RigidSpline<T> {
    /// Fits the spline. Errors: the keyframe checks of [`RigidSlerp::new`], those of
    /// [`RotationSpline::new`] for the rotations, and [`Error::TooLarge`] when the
    /// translation's velocity or acceleration would not be a float (keyframes too close in
    /// time for the move between them).
    ///
    /// ```
    /// use rotkit::{rigid::interpolate::RigidSpline, Displacement3, Error, Vector3};
    /// let a = Displacement3::<f64>::identity();
    /// let b = Displacement3::from_translation(Vector3::new(1.0, 0.0, 0.0));
    /// assert!(RigidSpline::new(&[0.0, 1.0, 3.0], &[a, b, a]).is_ok());
    /// assert!(matches!(RigidSpline::new(&[0.0, 1e-200, 2e-200], &[a, b, a]), Err(Error::TooLarge { .. })));
    /// ```
    pub fn new(times: &[T], displacements: &[Displacement3<T>]) -> Result<Self> {
        crate::uses::check_times(times, displacements.len(), 2)?;
        let rots: Vec<_> = displacements.iter().map(|d| d.rotation()).collect();
        let rotation = RotationSpline::with_ends(times, &rots, SplineEnds::Natural)?;
        // A power-of-two time unit (exact) bringing the largest time to [1, 2): the steps are
        // then at most 4 and the spline's coefficients in range whatever the caller's unit.
        let scale = times
            .iter()
            .fold(T::ZERO, |m, &t| m.max(t.abs()))
            .pow2_recip();
        let knots: Vec<T> = times.iter().map(|&t| t * scale).collect();
        let steps: Vec<T> = knots.windows(2).map(|w| w[1] - w[0]).collect();
        if let Some(i) = steps.iter().position(|&h| h <= T::ZERO) {
            // A step below the subnormals in that unit (2^-1074 of the largest time): the
            // ratio, beyond the float range, in units of 2^1000.
            let largest = times[i + 1].to_f64().abs().max(times[i].to_f64().abs());
            const TWO_POW_M1000: f64 = 9.332636185032189e-302;
            return Err(Error::TooLarge {
                what: "ratio of the largest keyframe time to a time step, in units of 2^1000,",
                value: largest * TWO_POW_M1000 / (times[i + 1].to_f64() - times[i].to_f64()),
                limit: 18889465931478580854784.0, // 2^74
            });
        }
        let largest = displacements
            .iter()
            .fold(T::ZERO, |m, d| m.max(d.translation().max_abs()));
        let unit = if largest == T::ZERO {
            T::ONE
        } else {
            largest.pow2_recip()
        };
        let y: Vec<Vector3<T>> = displacements
            .iter()
            .map(|d| d.translation() * unit)
            .collect();
        let m = natural_second_derivatives(&steps, &y);
        let spline = Self {
            rotation,
            times: times.to_vec(),
            keys: displacements.to_vec(),
            scale,
            knots,
            steps,
            unit,
            y,
            m,
        };
        spline.check_bounds()?;
        spline.check_twist_bounds()?;
        Ok(spline)
    }

    // The twists and their rates combine the rotation's rates with the translation and its
    // derivatives (`w x p`, `w x p'`, `w' x p`): bound them on each segment so that every one
    // `twist` and `twist_rate` return between the ends is a float. Bounds, in f64 in the
    // caller's units, from the rotation spline's Hermite form `v(s)` (|d| <= pi, |c| =
    // |w_i| h, |u| <= (pi/2) |w_i+1| h since |J_r^-1| <= pi/2 up to a half turn):
    // |w| <= |v_s| / h <= (1.5 pi + |c| + |u|) / h, and
    // |w'| <= (|v_ss| + 0.34 |v| |v_s|^2) / h^2 with |v_ss| <= 6 pi + 4 |c| + 4 |u| and
    // |v| <= pi + 4 (|c| + |u|) / 27 (the rate term's factor of `RotationSpline`).
    fn check_twist_bounds(&self) -> Result<()> {
        let limit = (T::MAX / T::from_f64(64.0)).to_f64();
        let pi = core::f64::consts::PI;
        let n = self.times.len();
        let rate = |i: usize| {
            self.rotation
                .angular_velocity(self.times[i], VelocityFrame::Body)
                .norm()
                .to_f64()
        };
        for i in 0..n - 1 {
            let (t0, t1) = (self.times[i].to_f64(), self.times[i + 1].to_f64());
            let h = (t1 * 0.5 - t0 * 0.5) * 2.0;
            let (wi, wj) = (rate(i), rate(i + 1));
            let w = 1.5 * pi / h + wi + 0.5 * pi * wj;
            let cu = (wi + 0.5 * pi * wj) * h;
            let v = pi + 4.0 * cu / 27.0;
            let w_dot = (6.0 * pi / h + 4.0 * wi + 2.0 * pi * wj) / h + 0.34 * v * w * w;
            let y = self.y[i].max_abs().max(self.y[i + 1].max_abs());
            let mm = self.m[i].max_abs() + self.m[i + 1].max_abs();
            let hs = self.steps[i];
            let dy = (self.y[i + 1] - self.y[i]).max_abs();
            let sq3 = 1.8; // |x| <= sqrt(3) max|x_k|
            let p = self
                .caller(y + hs * hs * mm / T::from_f64(15.0), 0)
                .to_f64()
                * sq3;
            let pv = self.caller(dy / hs + hs * mm * T::HALF, 1).to_f64() * sq3;
            let pa = self.caller(mm, 2).to_f64() * sq3;
            let worst = (pv + w * p).max(pa + w * pv).max(pa + w_dot * p + w * pv);
            if worst.is_nan() || worst > limit {
                return Err(Error::TooLarge {
                    what: "spline twist or its rate, linear part (the translations are too large for the turn rates: their products leave the float range)",
                    value: if worst.is_nan() { f64::INFINITY } else { worst },
                    limit,
                });
            }
        }
        Ok(())
    }

    // `x scale^k / unit`, the order chosen so that no intermediate over- or underflows where
    // the result would not (unit >= 1 only for translations below 2).
    fn caller(&self, x: T, k: usize) -> T {
        let mut x = if self.unit >= T::ONE {
            x / self.unit
        } else {
            x
        };
        for _ in 0..k {
            x *= self.scale;
        }
        if self.unit >= T::ONE {
            x
        } else {
            x / self.unit
        }
    }

    fn caller3(&self, v: Vector3<T>, k: usize) -> Vector3<T> {
        Vector3::new(
            self.caller(v.x, k),
            self.caller(v.y, k),
            self.caller(v.z, k),
        )
    }

    // Every translation, velocity and acceleration of the spline is a float, in the caller's
    // units. On a segment: |y| <= max(|y_i|, |y_j|) + h^2 (|M_i| + |M_j|) / 15 (the cubic's
    // part (r^3 - r) h^2 / 6 is at most 0.0642 h^2), |y'| <= |dy| / h + h (|M_i| + |M_j|) / 2
    // and |y''| <= |M_i| + |M_j|. (Uneven steps make the natural spline overshoot: a long
    // segment after a very short one can swing far beyond the keyframes.)
    fn check_bounds(&self) -> Result<()> {
        let limit = T::MAX / T::from_f64(64.0);
        // The largest translation component in the stored unit (in [1, 2), or 0).
        let largest = self
            .y
            .iter()
            .fold(T::ZERO, |m, y| m.max(y.max_abs()))
            .max(T::MIN_POSITIVE);
        for (i, &h) in self.steps.iter().enumerate() {
            let dy = (self.y[i + 1] - self.y[i]).max_abs();
            let mm = self.m[i].max_abs() + self.m[i + 1].max_abs();
            let y = self.y[i].max_abs().max(self.y[i + 1].max_abs());
            let pos = self.caller(y + h * h * mm / T::from_f64(15.0), 0);
            let vel = self.caller(dy / h + h * mm * T::HALF, 1);
            let acc = self.caller(mm, 2);
            let ok = |x: T| x.is_finite() && x <= limit;
            if !ok(pos) {
                return Err(Error::TooLarge {
                    what: "spline translation between keyframes, in units of the largest keyframe translation component (unevenly spaced keyframes make the natural spline swing beyond them)",
                    value: {
                        let v = (y + h * h * mm / T::from_f64(15.0)).to_f64() / largest.to_f64();
                        if v.is_nan() { f64::INFINITY } else { v }
                    },
                    limit: (limit * self.unit / largest).to_f64(),
                });
            }
            if !(ok(vel) && ok(acc)) {
                return Err(Error::TooLarge {
                    what: "spline translation velocity or acceleration (per time unit; keyframes too close in time for the move between them)",
                    value: {
                        let p = self.scale.to_f64();
                        let v = (mm.to_f64() / self.unit.to_f64()) * p * p;
                        let v = v.max(dy.to_f64() / h.to_f64() / self.unit.to_f64());
                        if v.is_nan() { f64::INFINITY } else { v }
                    },
                    limit: limit.to_f64(),
                });
            }
        }
        Ok(())
    }

    // The translation and its first two derivatives (caller's units) at time t.
    fn translation(&self, t: T) -> (Vector3<T>, Vector3<T>, Vector3<T>) {
        let n = self.times.len();
        let k = self.scale;
        let out = |(p, v, a): (Vector3<T>, Vector3<T>, Vector3<T>)| {
            (self.caller3(p, 0), self.caller3(v, 1), self.caller3(a, 2))
        };
        // At a keyframe (or beyond an end): the keyframe's own translation, the derivatives
        // from the segment starting there (the last: ending there).
        let key = if t <= self.times[0] {
            Some(0)
        } else if t >= self.times[n - 1] {
            Some(n - 1)
        } else {
            self.times
                .binary_search_by(|x| x.partial_cmp(&t).unwrap_or(core::cmp::Ordering::Greater))
                .ok()
        };
        if let Some(j) = key {
            let (i, s, r) = if j < n - 1 {
                (j, T::ZERO, T::ONE)
            } else {
                (n - 2, T::ONE, T::ZERO)
            };
            let (_, v, a) = out(self.at(i, s, r));
            let p = self.keys[j].translation();
            if t == self.times[j] {
                return (p, v, a);
            }
            // Beyond an end: a constant velocity (the natural ends have no acceleration), for
            // twice the half elapsed time.
            let dt = half_diff(self.times[j], t);
            return (p + v * dt + v * dt, v, Vector3::ZERO);
        }
        let tp = t * k;
        let i = segment(&self.knots, tp);
        let h = self.steps[i];
        let s = (tp - self.knots[i]) / h;
        let r = (self.knots[i + 1] - tp) / h;
        out(self.at(i, s, r))
    }

    // The spline on segment i at s (and r = 1 - s, each from its own time difference).
    fn at(&self, i: usize, s: T, r: T) -> (Vector3<T>, Vector3<T>, Vector3<T>) {
        let h = self.steps[i];
        let (mi, mj) = (self.m[i], self.m[i + 1]);
        let (yi, yj) = (self.y[i], self.y[i + 1]);
        let six = T::from_f64(6.0);
        let three = T::from_f64(3.0);
        let hh = h * h / six;
        let p = yi * r + yj * s + (mi * (r * r * r - r) + mj * (s * s * s - s)) * hh;
        let v = (yj - yi) / h
            + (mi * (T::ONE - three * r * r) + mj * (three * s * s - T::ONE)) * (h / six);
        let a = mi * r + mj * s;
        (p, v, a)
    }

    /// The displacement at time `t`: each keyframe exactly at its time.
    ///
    /// Between the keyframes it is always `Ok` (the spline is bounded at construction). Beyond
    /// them the translation grows linearly in the time past the end: where it would leave the
    /// float range, [`Error::TooLarge`] with the time past the end and a time up to which it
    /// is certainly a float.
    ///
    /// ```
    /// use rotkit::{rigid::interpolate::RigidSpline, Displacement3, Error, Twist3, Vector3};
    /// let keys: Vec<_> = (0..4).map(|i| Displacement3::exp(Twist3::from_array([0.0, 0.0, 0.3, 1.0, 0.0, 0.0]) * i as f64)).collect();
    /// let s = RigidSpline::new(&[0.0, 1.0, 2.5, 3.0], &keys)?;
    /// assert_eq!(s.displacement(2.5)?, keys[2]);
    /// let far = [0.0, 1e300].map(|x| Displacement3::from_translation(Vector3::new(x, 0.0, 0.0)));
    /// let s = RigidSpline::new(&[0.0, 1.0], &far)?;
    /// assert!(matches!(s.displacement(1e300), Err(Error::TooLarge { .. })));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn displacement(&self, t: T) -> Result<Displacement3<T>> {
        if let Ok(j) = self
            .times
            .binary_search_by(|x| x.partial_cmp(&t).unwrap_or(core::cmp::Ordering::Greater))
        {
            return Ok(self.keys[j]);
        }
        let (p, v, _) = self.translation(t);
        if p.is_finite() {
            return Ok(Displacement3::new(self.rotation.rotation(t), p));
        }
        Err(self.beyond(PAST_END, t, v, 1.0))
    }

    // The error beyond the ends, at speed `|v|` from the nearest end keyframe.
    fn beyond(&self, what: &'static str, t: T, v: Vector3<T>, factor: f64) -> Error {
        let n = self.keys.len();
        let key = if t < self.times[0] { 0 } else { n - 1 };
        beyond_ends(
            what,
            &self.times,
            t,
            self.keys[key].translation(),
            v.norm(),
            factor,
        )
    }

    /// The twist at time `t`, body `(w_b, R^T p')` or space `(w_s, p' - w_s x p)`.
    ///
    /// Always `Ok` except in the space frame beyond the ends, where `w_s x p` grows with the
    /// translation: where it would leave the float range, [`Error::TooLarge`] as for
    /// [`displacement`](Self::displacement).
    ///
    /// ```
    /// use rotkit::{rigid::interpolate::RigidSpline, Displacement3, Vector3, VelocityFrame};
    /// let keys = [0.0, 1.0, 2.0].map(|x| Displacement3::from_translation(Vector3::new(x, 0.0, 0.0)));
    /// let s = RigidSpline::new(&[0.0, 1.0, 2.0], &keys)?;
    /// assert!((s.twist(0.7, VelocityFrame::Body)?.linear - Vector3::X).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn twist(&self, t: T, frame: VelocityFrame) -> Result<Twist3<T>> {
        let (p, v, _) = self.translation(t);
        let w = self.rotation.angular_velocity(t, VelocityFrame::Body);
        let d = Displacement3::new(self.rotation.rotation(t), p);
        let xi = decoupled_twist(d, w, v, frame);
        if xi.is_finite() {
            return Ok(xi);
        }
        Err(self.beyond(PAST_END_TWIST, t, v, w.norm().to_f64()))
    }

    /// The time derivative of the [twist](Self::twist) in the same frame: body
    /// `(w_b', R^T p'' - w_b x R^T p')`, space `(w_s', p'' - w_s' x p - w_s x p')`. Continuous
    /// (the spline is C2). Always `Ok`: beyond the ends the motion has a constant angular
    /// velocity (`w_s' = 0`, so the term in `p` vanishes) and a constant translation velocity.
    ///
    /// ```
    /// use rotkit::{rigid::interpolate::RigidSpline, Displacement3, Vector3, VelocityFrame};
    /// let keys = [0.0, 1.0, 2.0].map(|x| Displacement3::from_translation(Vector3::new(x, 0.0, 0.0)));
    /// let s = RigidSpline::new(&[0.0, 1.0, 2.0], &keys)?;
    /// assert!(s.twist_rate(0.7, VelocityFrame::Space)?.max_abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn twist_rate(&self, t: T, frame: VelocityFrame) -> Result<Twist3<T>> {
        let (p, v, a) = self.translation(t);
        let q = self.rotation.rotation(t);
        let rate = match frame {
            VelocityFrame::Body => {
                let w = self.rotation.angular_velocity(t, VelocityFrame::Body);
                let dw = self.rotation.angular_acceleration(t, VelocityFrame::Body);
                let vb = q.inverse().rotate(v);
                Twist3::new(dw, q.inverse().rotate(a) - w.cross(vb))
            }
            VelocityFrame::Space => {
                let w = self.rotation.angular_velocity(t, VelocityFrame::Space);
                let dw = self.rotation.angular_acceleration(t, VelocityFrame::Space);
                // Exactly zero beyond the ends (constant rate), whatever the size of `p`.
                let turn = if dw == Vector3::ZERO {
                    Vector3::ZERO
                } else {
                    dw.cross(p)
                };
                Twist3::new(dw, a - turn - w.cross(v))
            }
        };
        if rate.is_finite() {
            return Ok(rate);
        }
        // Not reached: bounded between the ends at construction, and free of `p` beyond.
        Err(self.beyond(PAST_END_TWIST, t, v, 1.0))
    }

    /// The keyframe times.
    ///
    /// ```
    /// use rotkit::{rigid::interpolate::RigidSpline, Displacement3};
    /// let d = Displacement3::<f64>::identity();
    /// assert_eq!(RigidSpline::new(&[0.0, 1.0], &[d, d])?.times(), &[0.0, 1.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn times(&self) -> &[T] {
        &self.times
    }
}

// The natural cubic spline's second derivatives (zero at the ends). Row i, divided by
// h_{i-1} + h_i so that any time unit and uneven steps give the same well-scaled system:
// a M_{i-1} + 2 M_i + b M_{i+1} = 6 (d_i - d_{i-1}) / (h_{i-1} + h_i), a + b = 1, with
// d_i = (y_{i+1} - y_i) / h_i; diagonally dominant, solved by the Thomas algorithm.
fn natural_second_derivatives<T: Real>(h: &[T], y: &[Vector3<T>]) -> Vec<Vector3<T>> {
    let n = y.len();
    let mut m = alloc::vec![Vector3::ZERO; n];
    if n < 3 {
        return m;
    }
    let six = T::from_f64(6.0);
    let d: Vec<Vector3<T>> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    // Forward sweep over the interior unknowns 1..n-2.
    let mut c = alloc::vec![T::ZERO; n];
    let mut r = alloc::vec![Vector3::ZERO; n];
    for i in 1..n - 1 {
        let sum = h[i - 1] + h[i];
        let (a, b) = (h[i - 1] / sum, h[i] / sum);
        let rhs = (d[i] - d[i - 1]) * (six / sum);
        let denom = T::TWO - a * c[i - 1];
        c[i] = b / denom;
        r[i] = (rhs - r[i - 1] * a) / denom;
    }
    for i in (1..n - 1).rev() {
        m[i] = r[i] - m[i + 1] * c[i];
    }
    m
}
