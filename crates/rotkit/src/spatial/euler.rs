//! [`EulerAngles`]: the 12 axis sequences, intrinsic (moving frame) and extrinsic (fixed frame).

use crate::{Error, Matrix3, Real, Result, RotationMatrix, UnitQuaternion};
use core::fmt;
use core::str::FromStr;

/// A coordinate axis.
///
/// ```
/// use rotkit::Axis;
/// assert_eq!(Axis::Y.index(), 1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    /// 0, 1 or 2.
    ///
    /// ```
    /// assert_eq!(rotkit::Axis::Z.index(), 2);
    /// ```
    #[inline]
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The upper-case letter, `'X'`, `'Y'` or `'Z'`.
    ///
    /// ```
    /// assert_eq!(rotkit::Axis::X.letter(), 'X');
    /// ```
    #[must_use]
    pub const fn letter(self) -> char {
        match self {
            Axis::X => 'X',
            Axis::Y => 'Y',
            Axis::Z => 'Z',
        }
    }
}

/// The 12 Euler axis sequences: 6 proper (first and third axis equal) and 6 Tait-Bryan (all
/// three different). Angles are always given in the order the rotations are applied.
///
/// ```
/// use rotkit::{Axis, Sequence};
/// assert!(Sequence::ZYZ.is_proper());
/// assert_eq!(Sequence::XYZ.axes(), [Axis::X, Axis::Y, Axis::Z]);
/// ```
#[allow(clippy::upper_case_acronyms)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Sequence {
    /// Proper: z, y, z (the lecture's).
    ZYZ,
    /// Proper: z, x, z.
    ZXZ,
    /// Proper: y, z, y.
    YZY,
    /// Proper: y, x, y.
    YXY,
    /// Proper: x, z, x.
    XZX,
    /// Proper: x, y, x.
    XYX,
    /// Tait-Bryan: x, y, z.
    XYZ,
    /// Tait-Bryan: x, z, y.
    XZY,
    /// Tait-Bryan: y, x, z.
    YXZ,
    /// Tait-Bryan: y, z, x.
    YZX,
    /// Tait-Bryan: z, x, y.
    ZXY,
    /// Tait-Bryan: z, y, x (yaw, pitch, roll when intrinsic).
    ZYX,
}

impl Sequence {
    /// All twelve, proper first.
    pub const ALL: [Sequence; 12] = [
        Sequence::ZYZ,
        Sequence::ZXZ,
        Sequence::YZY,
        Sequence::YXY,
        Sequence::XZX,
        Sequence::XYX,
        Sequence::XYZ,
        Sequence::XZY,
        Sequence::YXZ,
        Sequence::YZX,
        Sequence::ZXY,
        Sequence::ZYX,
    ];

    /// The three axes in the order the rotations are applied.
    ///
    /// ```
    /// use rotkit::{Axis, Sequence};
    /// assert_eq!(Sequence::ZXY.axes(), [Axis::Z, Axis::X, Axis::Y]);
    /// ```
    #[must_use]
    pub const fn axes(self) -> [Axis; 3] {
        use Axis::*;
        match self {
            Sequence::ZYZ => [Z, Y, Z],
            Sequence::ZXZ => [Z, X, Z],
            Sequence::YZY => [Y, Z, Y],
            Sequence::YXY => [Y, X, Y],
            Sequence::XZX => [X, Z, X],
            Sequence::XYX => [X, Y, X],
            Sequence::XYZ => [X, Y, Z],
            Sequence::XZY => [X, Z, Y],
            Sequence::YXZ => [Y, X, Z],
            Sequence::YZX => [Y, Z, X],
            Sequence::ZXY => [Z, X, Y],
            Sequence::ZYX => [Z, Y, X],
        }
    }

    /// The sequence of three axes; an error if two consecutive axes are equal.
    ///
    /// ```
    /// use rotkit::{Axis, Sequence};
    /// assert_eq!(Sequence::from_axes([Axis::Z, Axis::Y, Axis::Z]), Ok(Sequence::ZYZ));
    /// assert!(Sequence::from_axes([Axis::Z, Axis::Z, Axis::Y]).is_err());
    /// ```
    pub fn from_axes(axes: [Axis; 3]) -> Result<Self> {
        Self::ALL
            .iter()
            .copied()
            .find(|s| s.axes() == axes)
            .ok_or(Error::InvalidSequence {
                reason: "consecutive axes must differ",
            })
    }

    /// True for the proper sequences (first axis = third axis).
    ///
    /// ```
    /// assert!(!rotkit::Sequence::ZYX.is_proper());
    /// ```
    #[must_use]
    pub const fn is_proper(self) -> bool {
        let a = self.axes();
        a[0] as usize == a[2] as usize
    }
}

/// Whether the rotations are about the moving frame's axes or the fixed frame's.
///
/// ```
/// use rotkit::Frame;
/// assert_ne!(Frame::Intrinsic, Frame::Extrinsic);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Frame {
    /// About the moving (body) frame's axes: z, then the new y', then z''. Written upper case
    /// (`"ZYZ"`), as scipy does.
    Intrinsic,
    /// About the fixed (space) frame's axes. Written lower case (`"zyz"`).
    Extrinsic,
}

/// An Euler-angle convention: an axis sequence and a frame.
///
/// Intrinsic ZYZ `(a, b, c)` is `R = Rz(a) Ry(b) Rz(c)` (rotate `a` about z, then `b` about the
/// new y', then `c` about z''); extrinsic zyz `(a, b, c)` is `R = Rz(c) Ry(b) Rz(a)` (the lecture:
/// "switch frames and switch the order"). Parsed from scipy's spelling: upper case intrinsic,
/// lower case extrinsic.
///
/// ```
/// use rotkit::{EulerConvention, Frame, Sequence};
/// let c: EulerConvention = "ZYZ".parse()?;
/// assert_eq!(c, EulerConvention::new(Sequence::ZYZ, Frame::Intrinsic));
/// assert_eq!("zyx".parse::<EulerConvention>()?.to_string(), "zyx");
/// assert!("ZYz".parse::<EulerConvention>().is_err());
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerConvention {
    /// The axes.
    pub sequence: Sequence,
    /// Moving or fixed frame.
    pub frame: Frame,
}

impl EulerConvention {
    /// A convention from its sequence and frame.
    ///
    /// ```
    /// use rotkit::{EulerConvention, Frame, Sequence};
    /// let c = EulerConvention::new(Sequence::XYZ, Frame::Extrinsic);
    /// assert_eq!(c.to_string(), "xyz");
    /// ```
    #[must_use]
    pub const fn new(sequence: Sequence, frame: Frame) -> Self {
        Self { sequence, frame }
    }

    /// All 24 conventions.
    ///
    /// ```
    /// assert_eq!(rotkit::EulerConvention::all().count(), 24);
    /// ```
    pub fn all() -> impl Iterator<Item = Self> {
        Sequence::ALL.into_iter().flat_map(|s| {
            [Frame::Intrinsic, Frame::Extrinsic]
                .into_iter()
                .map(move |f| Self::new(s, f))
        })
    }

    // The axes in the order the rotations act in the fixed frame (reversed for intrinsic).
    fn extrinsic_axes(self) -> [usize; 3] {
        let a = self.sequence.axes();
        match self.frame {
            Frame::Extrinsic => [a[0].index(), a[1].index(), a[2].index()],
            Frame::Intrinsic => [a[2].index(), a[1].index(), a[0].index()],
        }
    }
}

impl fmt::Display for EulerConvention {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for a in self.sequence.axes() {
            let c = a.letter();
            let c = if self.frame == Frame::Extrinsic {
                c.to_ascii_lowercase()
            } else {
                c
            };
            write!(f, "{c}")?;
        }
        Ok(())
    }
}

impl FromStr for EulerConvention {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        let b = s.as_bytes();
        if b.len() != 3 {
            return Err(Error::InvalidSequence {
                reason: "a sequence is three letters from x, y, z",
            });
        }
        let frame = if b.iter().all(u8::is_ascii_uppercase) {
            Frame::Intrinsic
        } else if b.iter().all(u8::is_ascii_lowercase) {
            Frame::Extrinsic
        } else {
            return Err(Error::InvalidSequence {
                reason: "use all upper case (intrinsic, \"ZYZ\") or all lower case (extrinsic, \"zyz\")",
            });
        };
        let mut axes = [Axis::X; 3];
        for (a, c) in axes.iter_mut().zip(b) {
            *a = match c.to_ascii_lowercase() {
                b'x' => Axis::X,
                b'y' => Axis::Y,
                b'z' => Axis::Z,
                _ => {
                    return Err(Error::InvalidSequence {
                        reason: "axes are x, y and z",
                    });
                }
            };
        }
        Ok(Self::new(Sequence::from_axes(axes)?, frame))
    }
}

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
    /// Only `first + third` is determined (it is split equally between them).
    Sum,
    /// Only `first - third` is determined (split equally: `third = -first`).
    Difference,
}

/// Three Euler angles in a stated convention.
///
/// Angles are radians, in the order the rotations are applied. Output ranges (from
/// [`from_quaternion`](Self::from_quaternion) and [`from_rotation_matrix`](Self::from_rotation_matrix)):
/// first and third in `(-pi, pi]`, middle in `[0, pi]` (proper) or `[-pi/2, pi/2]` (Tait-Bryan).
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
    /// determines. `None` otherwise, and for angles made with [`new`](Self::new).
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
    /// convention states (intrinsic `q1 q2 q3`, extrinsic `q3 q2 q1`).
    ///
    /// ```
    /// use rotkit::{EulerAngles, UnitQuaternion, UnitVector3};
    /// let e = EulerAngles::new([0.3, 0.0, 0.0], "ZYX".parse()?);
    /// let q: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.3);
    /// assert!(e.to_quaternion().angle_to(q) < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn to_quaternion(self) -> UnitQuaternion<T> {
        let ax = self.convention.sequence.axes();
        let e = |i: usize| elementary_quaternion(ax[i].index(), self.angles[i]);
        match self.convention.frame {
            Frame::Intrinsic => e(0) * e(1) * e(2),
            Frame::Extrinsic => e(2) * e(1) * e(0),
        }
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
    /// is no threshold and no band around the lock. At an exact lock `atan2(0, 0) = 0` makes the
    /// undetermined half-angle 0, the outer angles share the determined combination equally,
    /// and [`gimbal_lock`](Self::gimbal_lock) says which. For f32 the computation is done in
    /// f64 and each angle rounded once (within half an ulp).
    ///
    /// ```
    /// use rotkit::{EulerAngles, UnitQuaternion, UnitVector3};
    /// // Within 1e-12 of the lock: still exact, no snapping.
    /// let e: EulerAngles = EulerAngles::new([0.4, 1e-12, -0.1], "ZYZ".parse()?);
    /// let back = EulerAngles::from_quaternion(e.to_quaternion(), e.convention());
    /// assert!((back.angles()[1] - 1e-12).abs() < 1e-27);
    /// assert_eq!(back.gimbal_lock(), None);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn from_quaternion(q: UnitQuaternion<T>, convention: EulerConvention) -> Self {
        if narrower_than_f64::<T>() {
            // f32 (exactly widened): computed in f64 and rounded once per angle, within half
            // an ulp of each angle, where f32's own atan2 and hypot would add their errors.
            let q64 = UnitQuaternion::from_wxyz_unchecked(q.to_wxyz().map(T::to_f64));
            return EulerAngles::<f64>::from_quaternion(q64, convention).narrowed();
        }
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
            // (scaled by sqrt 2, which atan2 ignores).
            (w - v[j], v[i] + v[k] * sign, v[j] + w, v[k] * sign - v[i])
        };
        let r_ab = a.hypot(b);
        let r_cd = c.hypot(d);
        let middle = if proper {
            T::TWO * r_cd.atan2(r_ab)
        } else {
            // 2 atan2(r_cd, r_ab) - pi/2, written without the cancellation.
            T::TWO * (r_cd - r_ab).atan2(r_cd + r_ab)
        };
        let (mut first, mut third, mut lock) = outer_angles(a, b, c, d, false);
        if !proper && sign < T::ZERO {
            third = -third;
            lock = lock.map(|l| match l {
                GimbalLock::Sum => GimbalLock::Difference,
                GimbalLock::Difference => GimbalLock::Sum,
            });
        }
        if convention.frame == Frame::Intrinsic {
            core::mem::swap(&mut first, &mut third);
        }
        // An atan2 of (-0, negative) is -pi, a negated pi too: wrap_angle folds both onto pi.
        Self {
            angles: [wrap_angle(first), middle, wrap_angle(third)],
            convention,
            lock,
        }
    }

    /// The outer angles through the quaternion (Shepperd's method): the lecture's sigma/delta
    /// formulas on the matrix entries lose about `eps / sin(middle)` near the lock; the
    /// quaternion's half-angle forms do not. The middle angle from the matrix entries directly
    /// (an `atan2` of a sine and a cosine, accurate everywhere).
    ///
    /// ```
    /// use rotkit::{EulerAngles, RotationMatrix};
    /// let r = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])?;
    /// let e = EulerAngles::from_rotation_matrix(r, "xyz".parse()?);
    /// assert!((e.angles()[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn from_rotation_matrix(r: RotationMatrix<T>, convention: EulerConvention) -> Self {
        if narrower_than_f64::<T>() {
            // As in from_quaternion: through f64, one rounding per angle.
            let m = r.matrix();
            let rows: [[f64; 3]; 3] =
                core::array::from_fn(|i| core::array::from_fn(|j| m.get(i, j).to_f64()));
            let r64 = RotationMatrix::from_rows_unchecked(rows);
            return EulerAngles::<f64>::from_rotation_matrix(r64, convention).narrowed();
        }
        // A matrix is orthonormal only to rounding; one Newton-Schulz step, X = M (3I - M^T M) / 2,
        // takes it to its nearest rotation to second order (the defect is ~eps, so the
        // correction is computed almost exactly), and the angles below are those of that rotation.
        let m0 = r.matrix();
        let defect = m0.transpose() * m0 - crate::Matrix3::IDENTITY;
        let x = m0 - (m0 * defect).scale(T::HALF);
        let xr = RotationMatrix::from_matrix_unchecked(x);
        let mut e = Self::from_quaternion(xr.to_quaternion(), convention);
        // The middle angle straight from the matrix: it is an atan2 of entries (row f of
        // E_f E_s E_t holds its cosine and sine), while through the quaternion the conversion's
        // rounding would be doubled by the half-angle. The outer angles stay with the
        // quaternion, whose half-angle forms are what keeps them accurate near the lock.
        let ext = convention.extrinsic_axes();
        let (f, s, t) = (ext[2], ext[1], ext[0]);
        let m = |i: usize, j: usize| x.get(i, j);
        e.angles[1] = if f == t {
            let o = 3 - f - s;
            m(f, s).hypot(m(f, o)).atan2(m(f, f))
        } else {
            let sign = if (f + 1) % 3 == s { T::ONE } else { -T::ONE };
            (sign * m(f, t)).atan2(m(f, f).hypot(m(f, s)))
        };
        e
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
    /// Rounded to T, each angle once; the outer angles folded into `(-PI, PI]` of T (the f32
    /// nearest pi is above pi, so an f64 angle near -pi can round to -PI of f32).
    fn narrowed<T: Real>(self) -> EulerAngles<T> {
        let [a, b, c] = self.angles.map(T::from_f64);
        EulerAngles {
            angles: [wrap_angle(a), b, wrap_angle(c)],
            convention: self.convention,
            lock: self.lock,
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
    let flip = |x: T| if other { -x } else { x };
    // The outer angles are half_sum -+ half_diff with half_sum = atan2(b, a) and
    // half_diff = atan2(d, c). Each is taken as one atan2 of the product
    // (a + ib)(c -+ id), which lands in (-pi, pi] directly: adding two rounded half-angles
    // and wrapping would round three times. At an exact lock one factor is 0 and the
    // product says nothing, so the determined half-angle is used alone (atan2(0, 0) = 0
    // for the other, as the lecture says).
    if c == T::ZERO && d == T::ZERO {
        let hs = flip(b).atan2(flip(a));
        (hs, hs, Some(GimbalLock::Sum))
    } else if a == T::ZERO && b == T::ZERO {
        // -hd, hd; the other solution pi - hd, hd + pi.
        let first = if other { d.atan2(-c) } else { -d.atan2(c) };
        (first, flip(d).atan2(flip(c)), Some(GimbalLock::Difference))
    } else {
        // Each pair scaled by a power of two (exact) to a largest component in [1, 2):
        // atan2 ignores the scale, and the products then cannot underflow, which for
        // subnormal components would leave them with only a few significant bits.
        let s_ab = a.abs().max(b.abs()).pow2_recip();
        let s_cd = c.abs().max(d.abs()).pow2_recip();
        let (a, b, c, d) = (a * s_ab, b * s_ab, c * s_cd, d * s_cd);
        (
            flip(b * c - a * d).atan2(flip(a * c + b * d)),
            flip(b * c + a * d).atan2(flip(a * c - b * d)),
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

fn elementary_quaternion<T: Real>(axis: usize, angle: T) -> UnitQuaternion<T> {
    let (s, c) = (angle * T::HALF).sin_cos();
    let mut q = [c, T::ZERO, T::ZERO, T::ZERO];
    q[axis + 1] = s;
    UnitQuaternion::from_wxyz_unchecked(q)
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
            Ok(EulerAngles {
                lock: lock_at(r.angles[1], r.convention),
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
