//! Gimbal lock: which combination is determined, the policy for choosing among the
//! solutions at and near it, and the distance from it.

use super::*;

/// Which combination of the outer angles a gimbal-locked rotation determines.
///
/// ```
/// use rotkit::{EulerAngles, GimbalLock, UnitQuaternion};
/// let e = EulerAngles::from_quaternion(UnitQuaternion::<f64>::identity(), "ZYZ".parse()?);
/// assert_eq!(e.gimbal_lock(), Some(GimbalLock::Sum));
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum GimbalLock {
    /// Only `first + third` is determined.
    Sum,
    /// Only `first - third` is determined.
    Difference,
}

/// How [`EulerAngles::from_quaternion_with`] (and
/// [`from_rotation_matrix_with`](EulerAngles::from_rotation_matrix_with)) chooses among the
/// triples that describe the same rotation.
///
/// Away from gimbal lock a rotation has two triples, the canonical one (in the documented
/// ranges) and its [`alternate`](EulerAngles::alternate); at the lock a one-parameter family,
/// of which only the sum (or difference) of the outer angles is fixed.
///
/// ```
/// use rotkit::{EulerAngles, LockPolicy, UnitQuaternion, UnitVector3};
/// let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.5);
/// let zyz = "ZYZ".parse()?;
/// // Default (as scipy and glam): all on the first angle.
/// assert_eq!(EulerAngles::from_quaternion(q, zyz).angles(), [0.5, 0.0, 0.0]);
/// let split = EulerAngles::from_quaternion_with(q, zyz, LockPolicy::Split)?;
/// assert_eq!(split.angles(), [0.25, 0.0, 0.25]);
/// let near: EulerAngles = EulerAngles::from_quaternion_with(q, zyz, LockPolicy::Nearest([0.1, 0.0, 0.3]))?;
/// assert!((near.angles()[0] - 0.15).abs() < 1e-15 && (near.angles()[2] - 0.35).abs() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum LockPolicy<T = f64> {
    /// At the lock the whole determined sum (or difference) on the first angle, the third 0
    /// (scipy's `as_euler` and glam do the same). Elsewhere the canonical triple. The default.
    #[default]
    First,
    /// At the lock the determined combination split equally between the outer angles
    /// (`third = first` for a sum, `third = -first` for a difference). Elsewhere the canonical
    /// triple.
    Split,
    /// For joint continuity: the triple nearest a previous one (a hint), each angle compared
    /// modulo `2 pi`, distance the sum of squares. Away from the lock, the canonical triple or
    /// its [`alternate`](EulerAngles::alternate), whichever is nearer (ties: the canonical);
    /// at the lock, the determined combination distributed over the outer angles so that the
    /// triple is nearest the hint. There is no threshold: next to the lock the two exact
    /// solutions are chosen between, never replaced.
    Nearest([T; 3]),
}

impl<T: Real> LockPolicy<T> {
    pub(crate) fn to_f64(self) -> LockPolicy<f64> {
        match self {
            LockPolicy::First => LockPolicy::First,
            LockPolicy::Split => LockPolicy::Split,
            LockPolicy::Nearest(h) => LockPolicy::Nearest(h.map(T::to_f64)),
        }
    }
}

/// An error unless the hint of [`LockPolicy::Nearest`] is finite (the distance to a
/// non-finite hint means nothing, and would make the outer angles NaN at a lock).
pub(crate) fn check_hint<T: Real>(policy: LockPolicy<T>) -> Result<()> {
    match policy {
        LockPolicy::Nearest(h) if !h.iter().all(|x| x.is_finite()) => Err(Error::NotFinite {
            what: "the hint of LockPolicy::Nearest",
        }),
        _ => Ok(()),
    }
}

/// The solutions of one extraction, before a policy chooses among them.
pub(crate) struct Solutions<T> {
    /// The canonical triple (at a lock, the split one).
    pub(super) angles: [T; 3],
    pub(super) lock: Option<GimbalLock>,
    pub(super) distance: T,
    pub(super) convention: EulerConvention,
    /// The proper extrinsic half-angle form `(a, b, c, d)`, for the alternate's outer angles.
    pub(super) half: [T; 4],
    /// Tait-Bryan with an odd permutation: the third angle is negated.
    pub(super) negate_third: bool,
}

impl<T: Real> Solutions<T> {
    pub(super) fn of_quaternion(q: UnitQuaternion<T>, convention: EulerConvention) -> Self {
        let [i, j, k0] = convention.extrinsic_axes();
        let proper = i == k0;
        let k = if proper { 3 - i - j } else { k0 };
        // +1 for an even permutation (i, j, k) of (0, 1, 2), -1 for odd.
        let sign = if (i + 1) % 3 == j { T::ONE } else { -T::ONE };
        let w = q.w();
        let v = [q.x(), q.y(), q.z()];
        let (a, b, c, d) = if proper {
            (w, v[i], v[j], v[k] * sign)
        } else {
            // The quarter turn about axis j that makes the sequence proper, applied to q
            // (scaled by sqrt 2, which atan2 ignores). Where a sum cancels (next to the
            // lock) its terms are within a factor 2 of each other, so it is exact (Sterbenz).
            (w - v[j], v[i] + v[k] * sign, v[j] + w, v[k] * sign - v[i])
        };
        // The middle angle with plain square roots and the crate's atan2 (1.5 ulp): each
        // radius within 1 ulp, the angle within 4 eps (measured at most 3 eps relative; the
        // Euler report, tests/euler_accuracy.rs). libm's hypot (four times a square root) only
        // where a sum of squares is so small that its terms lose bits to underflow (then the
        // square roots would lose the small radius, and the angle next to the lock its digits).
        let (s_ab, s_cd) = (a * a + b * b, c * c + d * d);
        let tiny = T::MIN_POSITIVE / T::EPSILON;
        let (r_ab, r_cd) = if s_ab >= tiny && s_cd >= tiny {
            (s_ab.sqrt(), s_cd.sqrt())
        } else {
            (a.hypot(b), c.hypot(d))
        };
        let middle = if proper {
            T::TWO * crate::spatial::atan::atan2(r_cd, r_ab)
        } else {
            // 2 atan2(r_cd, r_ab) - pi/2, written without the cancellation.
            T::TWO * crate::spatial::atan::atan2(r_cd - r_ab, r_cd + r_ab)
        };
        // The lock is at r_cd = 0 or r_ab = 0 (the middle angle of the proper form 0 or pi):
        // its distance is twice the half-angle of the smaller over the larger, first order in
        // the small components and so relatively accurate, where pi - middle is not.
        let distance = T::TWO * crate::spatial::atan::atan2(r_ab.min(r_cd), r_ab.max(r_cd));
        let negate_third = !proper && sign < T::ZERO;
        let mut s = Self {
            angles: [T::ZERO, middle, T::ZERO],
            lock: None,
            distance,
            convention,
            half: [a, b, c, d],
            negate_third,
        };
        let (first, third, lock) = s.outer(false);
        s.angles = [first, middle, third];
        s.lock = lock;
        s
    }

    /// The outer angles in the convention's order, wrapped; of the alternate with `other`.
    pub(super) fn outer(&self, other: bool) -> (T, T, Option<GimbalLock>) {
        let [a, b, c, d] = self.half;
        let (mut first, mut third, mut lock) = outer_angles(a, b, c, d, other);
        if self.negate_third {
            third = -third;
            lock = lock.map(|l| match l {
                GimbalLock::Sum => GimbalLock::Difference,
                GimbalLock::Difference => GimbalLock::Sum,
            });
        }
        if self.convention.frame == Frame::Intrinsic {
            core::mem::swap(&mut first, &mut third);
        }
        // An atan2 of (-0, negative) is -pi, a negated pi too: wrap_angle folds both onto pi.
        (wrap_angle(first), wrap_angle(third), lock)
    }

    /// The alternate triple, its outer angles straight from the half-angle form (no rounding
    /// of a shift by pi), its middle from the middle angle and the distance.
    pub(super) fn alternate(&self) -> [T; 3] {
        let (first, third, _) = self.outer(true);
        let b = self.angles[1];
        let middle = if self.convention.sequence.is_proper() {
            -b
        } else {
            // pi - b wrapped: sign(b) (pi/2 + distance), pi/2 in two parts.
            let m = T::PI * T::HALF + (self.distance + T::PI_LO * T::HALF);
            if b < T::ZERO { -m } else { m }
        };
        [first, middle, third]
    }

    pub(super) fn choose(self, policy: LockPolicy<T>) -> EulerAngles<T> {
        let angles = apply_policy(self.angles, self.lock, policy, || self.alternate());
        EulerAngles {
            angles,
            convention: self.convention,
            lock: self.lock,
            distance: self.distance,
        }
    }
}

/// The triple `policy` chooses, from the canonical one (split at a lock) and its alternate
/// (asked for only by [`LockPolicy::Nearest`] away from the lock). The hint is finite.
pub(crate) fn apply_policy<T: Real>(
    angles: [T; 3],
    lock: Option<GimbalLock>,
    policy: LockPolicy<T>,
    alternate: impl FnOnce() -> [T; 3],
) -> [T; 3] {
    let [first, middle, _] = angles;
    match (lock, policy) {
        (_, LockPolicy::Split) | (None, LockPolicy::First) => angles,
        // The split triple has third = +-first, so the determined combination is 2 first.
        (Some(_), LockPolicy::First) => [wrap_angle(first + first), middle, T::ZERO],
        (Some(lock), LockPolicy::Nearest(h)) => {
            // first = h1 + t and third = h3 + s t with first + s third = k (mod 2 pi):
            // t = (k - h1 - s h3) / 2, reduced so that |t| <= pi/2 (the smallest move).
            let s = match lock {
                GimbalLock::Sum => T::ONE,
                GimbalLock::Difference => -T::ONE,
            };
            let (h1, h3) = (reduce_angle(h[0]), reduce_angle(h[2]));
            let t = reduce_angle(first + first - h1 - s * h3) * T::HALF;
            [reduce_angle(h1 + t), middle, reduce_angle(h3 + s * t)]
        }
        (None, LockPolicy::Nearest(h)) => {
            let alt = alternate();
            if distance2(alt, h) < distance2(angles, h) {
                alt
            } else {
                angles
            }
        }
    }
}

/// The squared distance between two triples, each angle compared modulo `2 pi`.
fn distance2<T: Real>(x: [T; 3], h: [T; 3]) -> T {
    let mut sum = T::ZERO;
    for (a, b) in x.into_iter().zip(h) {
        let d = reduce_angle(a - b);
        sum += d * d;
    }
    sum
}

/// Any finite angle reduced to `(-PI, PI]`: within a turn of the range by
/// [`wrap_angle`] (one rounding); farther, by the nearest whole number of turns, `2 pi`
/// taken in two parts (exact while `k 2 PI` is, about `2^50` turns for f64; beyond that an
/// f64 angle has no meaningful fraction of a turn, and the result is only in range).
pub(crate) fn reduce_angle<T: Real>(x: T) -> T {
    let tau = T::PI + T::PI;
    if x.abs() <= tau + T::PI {
        return wrap_angle(x);
    }
    let k = x.to_f64() / core::f64::consts::TAU;
    // Round half away from zero; `as` saturates, and the result is clamped below.
    let k = if k < 0.0 {
        -((0.5 - k) as i64 as f64)
    } else {
        (k + 0.5) as i64 as f64
    };
    let k = T::from_f64(k);
    let r = wrap_angle((x - k * tau) - k * (T::PI_LO + T::PI_LO));
    if r.abs() <= T::PI { r } else { T::ZERO }
}

/// `x + pi` reduced to `(-PI, PI]`, pi in two parts (one rounding).
pub(crate) fn half_turn_plus<T: Real>(x: T) -> T {
    let x = reduce_angle(x);
    wrap_angle(if x > T::ZERO {
        (x - T::PI) - T::PI_LO
    } else {
        (x + T::PI) + T::PI_LO
    })
}

/// `pi - x` reduced to `(-PI, PI]`.
pub(crate) fn half_turn_minus<T: Real>(x: T) -> T {
    half_turn_plus(-x)
}

/// The distance of a middle angle (any finite value) from the nearest lock: `k pi` for
/// proper sequences, `pi/2 + k pi` for Tait-Bryan; pi in two parts.
pub(crate) fn middle_lock_distance<T: Real>(b: T, proper: bool) -> T {
    let r = reduce_angle(b).abs();
    if proper {
        r.min((T::PI - r) + T::PI_LO)
    } else {
        ((T::PI * T::HALF - r) + T::PI_LO * T::HALF).abs()
    }
}
