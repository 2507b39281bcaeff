//! [`EulerAngles`]: the 12 axis sequences, intrinsic (moving frame) and extrinsic (fixed frame).

use crate::{Error, Matrix3, Real, Result, RotationMatrix, UnitQuaternion};
use core::fmt;
use core::str::FromStr;

mod convention;
mod lock;
pub use convention::{Axis, EulerAxes, EulerConvention, Frame, Sequence};
pub use lock::{GimbalLock, LockPolicy};
pub(crate) use lock::{
    Solutions, apply_policy, check_hint, half_turn_minus, half_turn_plus, middle_lock_distance,
};

/// Three Euler angles in a stated convention.
///
/// Angles are radians, in the order the rotations are applied. Output ranges (from
/// [`from_quaternion`](Self::from_quaternion) and [`from_rotation_matrix`](Self::from_rotation_matrix)):
/// first and third in `(-pi, pi]`, middle in `[0, pi]` (proper) or `[-pi/2, pi/2]` (Tait-Bryan).
/// At gimbal lock the determined sum (or difference) of the outer angles is on the first and
/// the third is 0, as in scipy; [`LockPolicy`] chooses otherwise (the even split, or the
/// triple nearest a previous one, which may be the [`alternate`](Self::alternate) with its
/// middle angle outside these ranges).
///
/// The lecture's ZYZ closed form, `^0_3 R = Rz(a) Ry(b) Rz(c)`:
/// ```text
/// [ ca cb cc - sa sc   -ca cb sc - sa cc   ca sb ]
/// [ sa cb cc + ca sc   -sa cb sc + ca cc   sa sb ]
/// [ -sb cc              sb sc              cb    ]
/// ```
///
/// ```
/// use rotkit::{EulerAngles, Rotation};
/// let e: EulerAngles = EulerAngles::new([0.1, 0.2, 0.3], "ZYZ".parse()?);
/// let back = EulerAngles::from_quaternion(e.to_quaternion(), e.convention());
/// for (x, y) in back.angles().iter().zip(e.angles()) {
///     assert!((x - y).abs() < 1e-15);
/// }
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerAngles<T = f64> {
    angles: [T; 3],
    convention: EulerConvention,
    lock: Option<GimbalLock>,
    // Radians from the lock; derived (from the quaternion's half-angle components when
    // extracted, from the middle angle otherwise).
    distance: T,
}

impl<T: Real> EulerAngles<T> {
    /// Angles (any finite values) in a convention; not checked (see
    /// [`try_new`](Self::try_new)).
    ///
    /// ```
    /// let e = rotkit::EulerAngles::new([0.0, 0.5, 0.0], "XYZ".parse()?);
    /// assert_eq!(e.angles()[1], 0.5);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn new(angles: [T; 3], convention: EulerConvention) -> Self {
        Self {
            angles,
            convention,
            lock: None,
            distance: middle_lock_distance(angles[1], convention.sequence.is_proper()),
        }
    }

    /// Angles in a convention; an error if one is not finite.
    ///
    /// ```
    /// assert!(rotkit::EulerAngles::try_new([0.0, f64::NAN, 0.0], "XYZ".parse()?).is_err());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn try_new(angles: [T; 3], convention: EulerConvention) -> Result<Self> {
        if angles.iter().all(|a| a.is_finite()) {
            Ok(Self::new(angles, convention))
        } else {
            Err(Error::NotFinite {
                what: "Euler angles",
            })
        }
    }

    /// The three angles, in the order applied.
    ///
    /// ```
    /// let e = rotkit::EulerAngles::new([1.0, 2.0, 3.0], "zyz".parse()?);
    /// assert_eq!(e.angles(), [1.0, 2.0, 3.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub const fn angles(self) -> [T; 3] {
        self.angles
    }

    /// The convention.
    ///
    /// ```
    /// let e = rotkit::EulerAngles::new([1.0, 2.0, 3.0], "zyz".parse()?);
    /// assert_eq!(e.convention().to_string(), "zyz");
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub const fn convention(self) -> EulerConvention {
        self.convention
    }

    /// For extracted angles: whether the rotation was exactly at gimbal lock (middle angle 0 or
    /// pi for proper sequences, `+-pi/2` for Tait-Bryan), and which outer combination it
    /// determines. `None` otherwise, and for angles made with [`new`](Self::new). How near the
    /// lock a rotation is (for a threshold of your own) is [`lock_distance`](Self::lock_distance).
    ///
    /// ```
    /// use rotkit::{EulerAngles, GimbalLock, UnitQuaternion};
    /// let q = UnitQuaternion::from_wxyz([0.0, 1.0, 0.0, 0.0])?; // half turn about x
    /// let e = EulerAngles::from_quaternion(q, "ZYZ".parse()?);
    /// assert_eq!(e.gimbal_lock(), Some(GimbalLock::Difference));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub const fn gimbal_lock(self) -> Option<GimbalLock> {
        self.lock
    }

    /// The unit quaternion: the product of the three elementary rotations, in the order the
    /// convention states (intrinsic `q1 q2 q3`, extrinsic `q3 q2 q1`), written out as the
    /// product of the three half-angle phasors `(cos, sin)(angle / 2)` (one `sin_cos` each) for
    /// the convention's shape (Tait-Bryan or proper), in the right-handed frame of its axes.
    ///
    /// ```
    /// use rotkit::{EulerAngles, UnitQuaternion, UnitVector3};
    /// let e = EulerAngles::new([0.3, 0.0, 0.0], "ZYX".parse()?);
    /// let q: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.3);
    /// assert!(e.to_quaternion().angle_to(q) < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "from_euler_angles", alias = "from_euler")]
    #[must_use]
    #[inline]
    pub fn to_quaternion(self) -> UnitQuaternion<T> {
        let ax = self.convention.sequence.axes();
        let [a0, a1, a2] = self.angles;
        // As the intrinsic product e_i(a) e_j(b) e_k(c): extrinsic is the reverse order.
        let (i, j, k, a, b, c) = match self.convention.frame {
            Frame::Intrinsic => (ax[0].index(), ax[1].index(), ax[2].index(), a0, a1, a2),
            Frame::Extrinsic => (ax[2].index(), ax[1].index(), ax[0].index(), a2, a1, a0),
        };
        let half = |t: T| (t * T::HALF).sin_cos();
        let ((sa, ca), (sb, cb), (sc, cc)) = (half(a), half(b), half(c));
        // In the frame u1 = e_i, u2 = e_j, u3 = s e_m (m the axis that is neither, s = +-1 the
        // parity of (i, j, m)), which is right-handed: u1 u2 = u3 as quaternions.
        let m = 3 - i - j;
        let s = if (i + 1) % 3 == j { T::ONE } else { -T::ONE };
        let (w, x, y, z) = if i == k {
            // q_x(a) q_y(b) q_x(c) = (cb cos(a+c)/2, cb sin(a+c)/2, sb cos(a-c)/2, sb sin(a-c)/2),
            // the sum and difference phasors as products of the half-angle ones.
            let (cp, sp) = (ca * cc - sa * sc, ca * sc + sa * cc);
            let (cm, sm) = (ca * cc + sa * sc, sa * cc - ca * sc);
            (cb * cp, cb * sp, sb * cm, sb * sm)
        } else {
            // q_x(a) q_y(b) q_z(s c), e_k = s u3.
            let sc = sc * s;
            let (cacb, sasb, sacb, casb) = (ca * cb, sa * sb, sa * cb, ca * sb);
            (
                cacb * cc - sasb * sc,
                sacb * cc + casb * sc,
                casb * cc - sacb * sc,
                cacb * sc + sasb * cc,
            )
        };
        let mut v = [T::ZERO; 3];
        v[i] = x;
        v[j] = y;
        v[m] = z * s;
        UnitQuaternion::from_wxyz_unchecked([w, v[0], v[1], v[2]])
    }

    /// The rotation matrix: the product of the three elementary rotation matrices, in the order
    /// the convention states (for intrinsic ZYZ the lecture's `Rz(a) Ry(b) Rz(c)`).
    ///
    /// ```
    /// use rotkit::EulerAngles;
    /// let (a, b, c) = (0.1f64, 0.2f64, 0.3f64);
    /// let r = EulerAngles::new([a, b, c], "ZYZ".parse()?).to_rotation_matrix();
    /// // The lecture's closed form, entry r13 = ca sb and r33 = cb:
    /// assert!((r.get(0, 2) - a.cos() * b.sin()).abs() < 1e-16);
    /// assert!((r.get(2, 2) - b.cos()).abs() < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "from_euler_angles", alias = "from_euler")]
    #[must_use]
    pub fn to_rotation_matrix(self) -> RotationMatrix<T> {
        let ax = self.convention.sequence.axes();
        let e = |i: usize| elementary_matrix(ax[i].index(), self.angles[i]);
        let m = match self.convention.frame {
            Frame::Intrinsic => e(0) * e(1) * e(2),
            Frame::Extrinsic => e(2) * e(1) * e(0),
        };
        RotationMatrix::from_matrix_unchecked(m)
    }

    /// The Euler angles of a quaternion in any convention: the lecture's "clean way" on
    /// half-angles, after Bernardes and Viollet, "Quaternion to Euler angles conversion: a
    /// direct, general and computationally efficient method", PLoS ONE 17(11), 2022.
    ///
    /// With the quaternion's components permuted (and, for Tait-Bryan sequences, rotated by a
    /// quarter turn) into `(a, b, c, d)`, the half sum and half difference of the outer angles
    /// are `atan2(b, a)` and `atan2(d, c)`, and the middle angle is
    /// `2 atan2(|(c, d)|, |(a, b)|)`: every quantity is first order in the components, so there
    /// is no threshold and no band around the lock. At an exact lock
    /// ([`gimbal_lock`](Self::gimbal_lock) says which combination is determined) the whole
    /// determined sum or difference is put on the first angle and the third is 0, as scipy's
    /// `as_euler` and glam do; [`from_quaternion_with`](Self::from_quaternion_with) chooses
    /// otherwise. [`lock_distance`](Self::lock_distance) says how near the lock the rotation
    /// is. For f32 the computation is done in f64 and each angle rounded once (within half an
    /// ulp).
    ///
    /// ```
    /// use rotkit::{EulerAngles, UnitQuaternion, UnitVector3};
    /// // Within 1e-12 of the lock: still exact, no snapping.
    /// let e: EulerAngles = EulerAngles::new([0.4, 1e-12, -0.1], "ZYZ".parse()?);
    /// let back = EulerAngles::from_quaternion(e.to_quaternion(), e.convention());
    /// assert!((back.angles()[1] - 1e-12).abs() < 1e-27);
    /// assert_eq!(back.gimbal_lock(), None);
    /// // At the lock: the sum on the first angle.
    /// let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.5);
    /// assert_eq!(EulerAngles::from_quaternion(q, "ZYZ".parse()?).angles(), [0.5, 0.0, 0.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "euler_angles", alias = "as_euler", alias = "to_euler")]
    #[must_use]
    pub fn from_quaternion(q: UnitQuaternion<T>, convention: EulerConvention) -> Self {
        Self::extract(q, convention, LockPolicy::First)
    }

    /// As [`from_quaternion`](Self::from_quaternion), with the triple chosen by `policy` (see
    /// [`LockPolicy`]); an error only if the hint of [`LockPolicy::Nearest`] is not finite.
    ///
    /// ```
    /// use rotkit::{EulerAngles, LockPolicy, UnitQuaternion, UnitVector3};
    /// // A wrist passing by the lock: keep the joints near their previous values.
    /// let zyz = "ZYZ".parse()?;
    /// let prev = [1.0, 0.2, -0.5];
    /// let q = EulerAngles::new([1.01, -0.01, -0.49], zyz).to_quaternion(); // middle < 0
    /// let e: EulerAngles = EulerAngles::from_quaternion_with(q, zyz, LockPolicy::Nearest(prev))?;
    /// assert!((e.angles()[1] + 0.01).abs() < 1e-15); // the alternate triple, continuous
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "euler_angles", alias = "as_euler", alias = "to_euler")]
    pub fn from_quaternion_with(
        q: UnitQuaternion<T>,
        convention: EulerConvention,
        policy: LockPolicy<T>,
    ) -> Result<Self> {
        check_hint(policy)?;
        Ok(Self::extract(q, convention, policy))
    }

    // The extraction, for a policy whose hint is finite.
    fn extract(q: UnitQuaternion<T>, convention: EulerConvention, policy: LockPolicy<T>) -> Self {
        if narrower_than_f64::<T>() {
            // f32 (exactly widened): computed in f64 and rounded once per angle, within half
            // an ulp of each angle, where f32's own atan2 and hypot would add their errors.
            let q64 = UnitQuaternion::from_wxyz_unchecked(q.to_wxyz().map(T::to_f64));
            return EulerAngles::<f64>::extract(q64, convention, policy.to_f64()).narrowed();
        }
        Solutions::of_quaternion(q, convention).choose(policy)
    }

    /// The outer angles through the quaternion (Shepperd's method): the lecture's sigma/delta
    /// formulas on the matrix entries lose about `eps / sin(middle)` near the lock; the
    /// quaternion's half-angle forms do not. The middle angle (and the
    /// [`lock_distance`](Self::lock_distance)) from the matrix entries directly (an `atan2`
    /// of a sine and a cosine, accurate everywhere). At the lock as
    /// [`from_quaternion`](Self::from_quaternion): the determined combination on the first
    /// angle.
    ///
    /// ```
    /// use rotkit::{EulerAngles, RotationMatrix};
    /// let r = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])?;
    /// let e = EulerAngles::from_rotation_matrix(r, "xyz".parse()?);
    /// assert!((e.angles()[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "euler_angles", alias = "as_euler", alias = "to_euler")]
    #[must_use]
    pub fn from_rotation_matrix(r: RotationMatrix<T>, convention: EulerConvention) -> Self {
        Self::extract_matrix(r, convention, LockPolicy::First)
    }

    /// As [`from_rotation_matrix`](Self::from_rotation_matrix), with the triple chosen by
    /// `policy` (see [`LockPolicy`]); an error only if the hint of [`LockPolicy::Nearest`] is
    /// not finite.
    ///
    /// ```
    /// use rotkit::{EulerAngles, LockPolicy, RotationMatrix};
    /// let r = RotationMatrix::<f64>::identity();
    /// let e = EulerAngles::from_rotation_matrix_with(r, "ZYZ".parse()?, LockPolicy::Nearest([0.3, 0.0, -0.3]))?;
    /// assert_eq!(e.angles(), [0.3, 0.0, -0.3]); // sum 0, as the hint's
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "euler_angles", alias = "as_euler", alias = "to_euler")]
    pub fn from_rotation_matrix_with(
        r: RotationMatrix<T>,
        convention: EulerConvention,
        policy: LockPolicy<T>,
    ) -> Result<Self> {
        check_hint(policy)?;
        Ok(Self::extract_matrix(r, convention, policy))
    }

    fn extract_matrix(
        r: RotationMatrix<T>,
        convention: EulerConvention,
        policy: LockPolicy<T>,
    ) -> Self {
        if narrower_than_f64::<T>() {
            // As in from_quaternion: through f64, one rounding per angle.
            let m = r.matrix();
            let rows: [[f64; 3]; 3] =
                core::array::from_fn(|i| core::array::from_fn(|j| m.get(i, j).to_f64()));
            let r64 = RotationMatrix::from_rows_unchecked(rows);
            return EulerAngles::<f64>::extract_matrix(r64, convention, policy.to_f64()).narrowed();
        }
        // A matrix is orthonormal only to rounding; one Newton-Schulz step, X = M (3I - M^T M) / 2,
        // takes it to its nearest rotation to second order (the defect is ~eps, so the
        // correction is computed almost exactly), and the angles below are those of that rotation.
        let m0 = r.matrix();
        let defect = m0.transpose() * m0 - crate::Matrix3::IDENTITY;
        let x = m0 - (m0 * defect).scale(T::HALF);
        let xr = RotationMatrix::from_matrix_unchecked(x);
        let mut s = Solutions::of_quaternion(xr.to_quaternion(), convention);
        // The middle angle straight from the matrix: it is an atan2 of entries (row f of
        // E_f E_s E_t holds its cosine and sine), while through the quaternion the conversion's
        // rounding would be doubled by the half-angle. The outer angles stay with the
        // quaternion, whose half-angle forms are what keeps them accurate near the lock.
        let ext = convention.extrinsic_axes();
        let (f, s_, t) = (ext[2], ext[1], ext[0]);
        let m = |i: usize, j: usize| x.get(i, j);
        if f == t {
            let o = 3 - f - s_;
            let (sin, cos) = (m(f, s_).hypot(m(f, o)), m(f, f));
            s.angles[1] = sin.atan2(cos);
            // min(b, pi - b), for sin >= 0.
            s.distance = sin.atan2(cos.abs());
        } else {
            let sign = if (f + 1) % 3 == s_ { T::ONE } else { -T::ONE };
            let (sin, cos) = (sign * m(f, t), m(f, f).hypot(m(f, s_)));
            s.angles[1] = sin.atan2(cos);
            // pi/2 - |b|, for cos >= 0.
            s.distance = cos.atan2(sin.abs());
        }
        s.choose(policy)
    }

    /// Radians from gimbal lock: how far the middle angle is from its singular value (0 or pi
    /// for proper sequences, `+-pi/2` for Tait-Bryan), in `[0, pi/2]`. The outer angles are
    /// ill-conditioned in proportion to `1 / lock_distance`: pick a threshold for your sensor.
    ///
    /// For extracted angles it is computed from the quaternion's half-angle components (or the
    /// matrix entries), not from the rounded middle angle, so it is accurate relative to its
    /// own size also next to a lock at `pi` or `+-pi/2` (where `pi - middle` would have lost
    /// the digits below the ulp of pi). For angles made with [`new`](Self::new), from the
    /// middle angle, reduced modulo `2 pi`. It is 0 exactly when
    /// [`gimbal_lock`](Self::gimbal_lock) is `Some` (for extracted angles).
    ///
    /// ```
    /// use rotkit::EulerAngles;
    /// let zyx = "ZYX".parse()?;
    /// let q = EulerAngles::new([0.3, std::f64::consts::FRAC_PI_2 - 1e-10, 0.2], zyx).to_quaternion();
    /// let e = EulerAngles::from_quaternion(q, zyx);
    /// assert!((e.lock_distance() - 1e-10).abs() < 1e-15);
    /// assert_eq!(e.gimbal_lock(), None);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn lock_distance(self) -> T {
        self.distance
    }

    /// The other triple of the same rotation: `(a + pi, -b, c + pi)` for proper sequences and
    /// `(a + pi, pi - b, c + pi)` for Tait-Bryan, the outer angles wrapped to `(-pi, pi]`.
    ///
    /// Its middle angle is outside the canonical range (necessarily: the canonical ranges
    /// hold one triple per rotation away from the lock): `-b`, in `[-pi, 0]`, for proper
    /// sequences; `pi - b` wrapped to `(-pi, pi]`, so `|middle| >= pi/2`, for Tait-Bryan.
    /// At a lock it is another member of the same family (same sum or difference). The
    /// lock and [`lock_distance`](Self::lock_distance) are those of `self` (the rotation is
    /// the same).
    ///
    /// Computed from the angles, so each outer angle plus pi is rounded once more (up to 1
    /// eps each: measured 4.3 eps of rotation next to a lock, tests/euler_lock.rs). Extracted
    /// from the rotation with [`LockPolicy::Nearest`] the shift by pi is exact (2.1 eps).
    ///
    /// ```
    /// use rotkit::{EulerAngles, Rotation};
    /// let e: EulerAngles = EulerAngles::new([0.1, 0.2, 0.3], "ZYZ".parse()?);
    /// let f = e.alternate();
    /// assert!(f.to_quaternion().angle_to(e.to_quaternion()) < 1e-15);
    /// assert_eq!(f.angles()[1], -0.2);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn alternate(self) -> Self {
        let [a, b, c] = self.angles;
        let middle = if self.convention.sequence.is_proper() {
            -b
        } else if b.abs() <= T::PI * T::HALF {
            // pi - b = sign(b) (pi/2 + distance): for extracted angles the distance is exact
            // to its own size, where pi - b would add the rounding of b's complement.
            let m = T::PI * T::HALF + (self.distance + T::PI_LO * T::HALF);
            if b < T::ZERO { -m } else { m }
        } else {
            half_turn_minus(b)
        };
        Self {
            angles: [half_turn_plus(a), middle, half_turn_plus(c)],
            ..self
        }
    }

    /// The same rotation in another convention.
    ///
    /// ```
    /// use rotkit::EulerAngles;
    /// let e: EulerAngles = EulerAngles::new([0.1, 0.2, 0.3], "ZYX".parse()?);
    /// // Switch frames and switch the order: fixed-frame x, y, z with the angles reversed.
    /// let f = e.to_convention("xyz".parse()?);
    /// let [a, b, c] = e.angles();
    /// let [x, y, z] = f.angles();
    /// assert!((x - c).abs() < 1e-15 && (y - b).abs() < 1e-15 && (z - a).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn to_convention(self, convention: EulerConvention) -> Self {
        Self::from_quaternion(self.to_quaternion(), convention)
    }
}

/// The frame an angular velocity is written in.
///
/// ```
/// use rotkit::VelocityFrame;
/// assert_ne!(VelocityFrame::Body, VelocityFrame::Space);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum VelocityFrame {
    /// The moving (body) frame: `w_b = R^T w_s`.
    Body,
    /// The fixed (space) frame.
    Space,
}

impl<T: Real> EulerAngles<T> {
    // Columns: the angular velocity of a unit rate of each angle, in the space frame.
    fn rate_matrix(self, frame: VelocityFrame) -> Matrix3<T> {
        let ax = self.convention.sequence.axes();
        // Order the rotations as they multiply, left to right: R = E_l(.) E_m(.) E_r(.).
        let (idx, ang) = match self.convention.frame {
            Frame::Intrinsic => ([0, 1, 2], self.angles),
            Frame::Extrinsic => ([2, 1, 0], [self.angles[2], self.angles[1], self.angles[0]]),
        };
        let unit = |i: usize| {
            crate::Vector3::from_array({
                let mut e = [T::ZERO; 3];
                e[ax[idx[i]].index()] = T::ONE;
                e
            })
        };
        let e0 = elementary_matrix(ax[idx[0]].index(), ang[0]);
        let e01 = e0 * elementary_matrix(ax[idx[1]].index(), ang[1]);
        // In the space frame, the k-th factor's axis is carried by the factors to its left.
        let mut cols = [unit(0), e0 * unit(1), e01 * unit(2)];
        if frame == VelocityFrame::Body {
            let rt = (e01 * elementary_matrix(ax[idx[2]].index(), ang[2])).transpose();
            for c in &mut cols {
                *c = rt * *c;
            }
        }
        // Column i belongs to the i-th factor from the left; put it under its angle's index.
        let mut by_angle = [cols[0]; 3];
        for (i, c) in idx.iter().zip(cols) {
            by_angle[*i] = c;
        }
        Matrix3::from_col_vectors(by_angle[0], by_angle[1], by_angle[2])
    }

    /// The angular velocity produced by the angle rates `[a', b', c']` (radians per unit time)
    /// at these angles, written in the body or the space frame.
    ///
    /// ```
    /// use rotkit::{EulerAngles, Vector3, VelocityFrame};
    /// let e: EulerAngles = EulerAngles::new([0.0, 0.0, 0.0], "ZYX".parse()?);
    /// let w = e.angular_velocity([1.0, 0.0, 0.0], VelocityFrame::Space);
    /// assert_eq!(w, Vector3::new(0.0, 0.0, 1.0)); // yaw rate turns about z
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn angular_velocity(self, rates: [T; 3], frame: VelocityFrame) -> crate::Vector3<T> {
        self.rate_matrix(frame) * crate::Vector3::from_array(rates)
    }

    /// The angle rates that produce the angular velocity `w` (written in `frame`) at these
    /// angles. At gimbal lock the rates are not defined: an [`Error::GimbalLock`], never a
    /// division by zero; near it they are large but exact, and an error if they overflow.
    ///
    /// ```
    /// use rotkit::{Error, EulerAngles, Vector3, VelocityFrame};
    /// let e: EulerAngles = EulerAngles::new([0.3, 0.4, 0.5], "ZYZ".parse()?);
    /// let w = Vector3::new(0.1, -0.2, 0.3);
    /// let rates = e.rates_from_angular_velocity(w, VelocityFrame::Body)?;
    /// assert!((e.angular_velocity(rates, VelocityFrame::Body) - w).norm() < 1e-15);
    /// let locked: EulerAngles = EulerAngles::new([0.3, 0.0, 0.5], "ZYZ".parse()?);
    /// assert!(matches!(locked.rates_from_angular_velocity(w, VelocityFrame::Body), Err(Error::GimbalLock { .. })));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn rates_from_angular_velocity(
        &self,
        w: crate::Vector3<T>,
        frame: VelocityFrame,
    ) -> Result<[T; 3]> {
        let m = self.rate_matrix(frame);
        let det = m.determinant();
        let lock = Error::GimbalLock {
            middle: self.angles[1].to_f64(),
        };
        if det == T::ZERO || !det.is_finite() {
            return Err(lock);
        }
        // Cramer's rule through the cofactors: x = cof(M)^T w / det.
        let x = m.cofactor().transpose() * w;
        let rates = [x.x / det, x.y / det, x.z / det];
        if rates.iter().all(|r| r.is_finite()) {
            Ok(rates)
        } else {
            Err(lock)
        }
    }
}

/// True for a scalar with less precision than f64 (f32), whose extractions are computed in f64.
pub(crate) fn narrower_than_f64<T: Real>() -> bool {
    T::EPSILON.to_f64() > f64::EPSILON
}

impl EulerAngles<f64> {
    /// Rounded to T, each angle once; the outer angles (and a Tait-Bryan middle angle, which
    /// an alternate triple takes near `+-pi`) folded into `(-PI, PI]` of T (the f32 nearest pi
    /// is above pi, so an f64 angle near -pi can round to -PI of f32).
    fn narrowed<T: Real>(self) -> EulerAngles<T> {
        let [a, b, c] = self.angles.map(T::from_f64);
        let b = if self.convention.sequence.is_proper() {
            b
        } else {
            wrap_angle(b)
        };
        EulerAngles {
            angles: [wrap_angle(a), b, wrap_angle(c)],
            convention: self.convention,
            lock: self.lock,
            distance: T::from_f64(self.distance),
        }
    }
}

/// The outer angles `(first, third)` of the proper extrinsic half-angle form `(a, b, c, d)`
/// (Bernardes and Viollet), and the lock if exactly at one. With `other`, those of the second
/// solution `(first + pi, -middle, third + pi)`, exactly: atan2 of both arguments negated is
/// the angle plus pi with one rounding, where adding pi would round again.
pub(crate) fn outer_angles<T: Real>(
    a: T,
    b: T,
    c: T,
    d: T,
    other: bool,
) -> (T, T, Option<GimbalLock>) {
    use crate::spatial::atan::atan2;
    let flip = |x: T| if other { -x } else { x };
    // The outer angles are half_sum -+ half_diff with half_sum = atan2(b, a) and
    // half_diff = atan2(d, c). Each is taken as one atan2 of the product
    // (a + ib)(c -+ id), which lands in (-pi, pi] directly: adding two rounded half-angles
    // and wrapping would round three times. At an exact lock one factor is 0 and the
    // product says nothing, so the determined half-angle is used alone (atan2(0, 0) = 0
    // for the other, as the lecture says).
    if c == T::ZERO && d == T::ZERO {
        let hs = atan2(flip(b), flip(a));
        (hs, hs, Some(GimbalLock::Sum))
    } else if a == T::ZERO && b == T::ZERO {
        // -hd, hd; the other solution pi - hd, hd + pi.
        let first = if other { atan2(d, -c) } else { -atan2(d, c) };
        (first, atan2(flip(d), flip(c)), Some(GimbalLock::Difference))
    } else {
        // Each pair scaled by a power of two (exact) to a largest component in [1, 2):
        // atan2 ignores the scale, and the products then cannot underflow, which for
        // subnormal components would leave them with only a few significant bits.
        let s_ab = a.abs().max(b.abs()).pow2_recip();
        let s_cd = c.abs().max(d.abs()).pow2_recip();
        let (a, b, c, d) = (a * s_ab, b * s_ab, c * s_cd, d * s_cd);
        (
            atan2(flip(b * c - a * d), flip(a * c + b * d)),
            atan2(flip(b * c + a * d), flip(a * c - b * d)),
            None,
        )
    }
}

/// `angle` (within a turn of the range) reduced to `(-PI, PI]`, subtracting `2 pi` in two parts
/// so the reduction adds no error of its own beyond one rounding.
pub(crate) fn wrap_angle<T: Real>(angle: T) -> T {
    let (hi, lo) = (T::PI + T::PI, T::PI_LO + T::PI_LO);
    let r = if angle > T::PI {
        (angle - hi) - lo
    } else if angle <= -T::PI {
        (angle + hi) + lo
    } else {
        angle
    };
    // A value within a rounding of the half turn can still land on -PI (atan2(-0, -1), a
    // negated pi) or, reduced from there, just above PI (-PI + 2 pi rounds up when PI is
    // below pi, as for f64). Both are the half turn: PI is the nearest value in range, and
    // moves the angle by at most 2 |pi - PI| (1.1 eps for f64, 1.5 for f32).
    if r > T::PI || r <= -T::PI { T::PI } else { r }
}

fn elementary_matrix<T: Real>(axis: usize, angle: T) -> Matrix3<T> {
    let (s, c) = angle.sin_cos();
    let (o, z) = (T::ONE, T::ZERO);
    match axis {
        0 => Matrix3::from_rows([[o, z, z], [z, c, -s], [z, s, c]]),
        1 => Matrix3::from_rows([[c, z, s], [z, o, z], [-s, z, c]]),
        _ => Matrix3::from_rows([[c, -s, z], [s, c, z], [z, z, o]]),
    }
}

impl<T: Real> From<EulerAngles<T>> for UnitQuaternion<T> {
    fn from(e: EulerAngles<T>) -> Self {
        e.to_quaternion()
    }
}

impl<T: Real> From<EulerAngles<T>> for RotationMatrix<T> {
    fn from(e: EulerAngles<T>) -> Self {
        e.to_rotation_matrix()
    }
}

// serde (feature `serde`): `{"convention": "ZYZ", "angles": [a, b, c]}` (docs/SERDE.md). The lock
// is derived, so it is neither written nor read: on reading it is recomputed from the angles.
#[cfg(feature = "serde")]
mod serde_impl {
    use super::{EulerAngles, EulerConvention, GimbalLock};
    use crate::Real;
    use serde::ser::SerializeStruct;

    impl<T: Real + serde::Serialize> serde::Serialize for EulerAngles<T> {
        fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            let mut st = s.serialize_struct("EulerAngles", 2)?;
            st.serialize_field("convention", &self.convention)?;
            st.serialize_field("angles", &self.angles)?;
            st.end()
        }
    }

    impl<'de, T: Real + serde::Deserialize<'de>> serde::Deserialize<'de> for EulerAngles<T> {
        fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            #[derive(serde::Deserialize)]
            #[serde(deny_unknown_fields, rename = "EulerAngles")]
            struct Raw<T> {
                convention: EulerConvention,
                angles: [T; 3],
            }
            let r = Raw::<T>::deserialize(d)?;
            let e =
                EulerAngles::try_new(r.angles, r.convention).map_err(serde::de::Error::custom)?;
            // Derived fields are recomputed, never read: a middle angle exactly at a singular
            // value is a lock (distance 0), as extraction reports it.
            let lock = lock_at(r.angles[1], r.convention);
            let distance = if lock.is_some() { T::ZERO } else { e.distance };
            Ok(EulerAngles {
                lock,
                distance,
                ..e
            })
        }
    }

    /// The lock of a middle angle exactly at a singular value, as extraction reports it: proper
    /// sequences lock at 0 (the sum is determined) and pi (the difference); Tait-Bryan at
    /// `-pi/2` and `pi/2`, Sum and Difference for an even permutation of the fixed-frame axes
    /// and the other way round for an odd one.
    fn lock_at<T: Real>(middle: T, c: EulerConvention) -> Option<GimbalLock> {
        let (sum, difference) = if c.sequence.is_proper() {
            (middle == T::ZERO, middle == T::PI || middle == -T::PI)
        } else {
            let quarter = T::PI * T::HALF;
            let [i, j, _] = c.extrinsic_axes();
            let even = (i + 1) % 3 == j;
            let (s, d) = (middle == -quarter, middle == quarter);
            if even { (s, d) } else { (d, s) }
        };
        match (sum, difference) {
            (true, _) => Some(GimbalLock::Sum),
            (_, true) => Some(GimbalLock::Difference),
            _ => None,
        }
    }
}
