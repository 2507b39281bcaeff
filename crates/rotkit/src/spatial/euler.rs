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
/// lower case extrinsic. One- and two-axis sequences (`"z"`, `"zx"`) are [`EulerAxes`].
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
                reason: "a convention is three letters from x, y, z",
            });
        }
        let (frame, axes) = parse_letters(b)?;
        Ok(Self::new(Sequence::from_axes(axes)?, frame))
    }
}

/// One, two or three rotation axes and a frame, as scipy's `from_euler` accepts them (`"z"`,
/// `"zx"`, `"XY"`, `"ZYZ"`): upper case intrinsic, lower case extrinsic, consecutive axes
/// different. For the rotation of angles in such a sequence.
///
/// Extraction needs three axes, as scipy's `as_euler` does: a rotation is in general not a
/// product of one or two elementary rotations, so for 1 or 2 axes there is only the direction
/// angles to rotation (use [`EulerAngles`] with a three-axis [`EulerConvention`] to extract).
/// Fewer axes are the three-axis sequence with zero trailing angles:
/// [`to_euler_angles`](Self::to_euler_angles) gives it, exactly (an elementary rotation by 0 is
/// the identity, bit for bit).
///
/// ```
/// use rotkit::{EulerAngles, EulerAxes, Rotation};
/// let zx: EulerAxes = "zx".parse()?; // extrinsic: about z by 0.3, then about the fixed x by 0.5
/// let q = zx.to_quaternion(&[0.3, 0.5])?;
/// let same: EulerAngles = EulerAngles::new([0.3, 0.5, 0.0], "zxz".parse()?);
/// assert!(q.angle_to(same.to_quaternion()) < 1e-16);
/// assert!("zz".parse::<EulerAxes>().is_err());
/// assert!(zx.to_quaternion(&[0.3]).is_err()); // two angles needed
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerAxes {
    axes: [Axis; 3],
    len: usize,
    frame: Frame,
}

impl EulerAxes {
    /// One to three axes, consecutive ones different; an error otherwise.
    ///
    /// ```
    /// use rotkit::{Axis, EulerAxes, Frame};
    /// let a = EulerAxes::new(&[Axis::Z, Axis::X], Frame::Intrinsic)?;
    /// assert_eq!(a.to_string(), "ZX");
    /// assert!(EulerAxes::new(&[], Frame::Intrinsic).is_err());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn new(axes: &[Axis], frame: Frame) -> Result<Self> {
        if axes.is_empty() || axes.len() > 3 {
            return Err(Error::InvalidSequence {
                reason: "a sequence is one to three letters from x, y, z",
            });
        }
        if axes.windows(2).any(|w| w[0] == w[1]) {
            return Err(Error::InvalidSequence {
                reason: "consecutive axes must differ",
            });
        }
        let mut a = [Axis::X; 3];
        a[..axes.len()].copy_from_slice(axes);
        Ok(Self {
            axes: a,
            len: axes.len(),
            frame,
        })
    }

    /// The number of axes (and of angles), 1 to 3.
    ///
    /// ```
    /// assert_eq!("y".parse::<rotkit::EulerAxes>()?.len(), 1);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    #[allow(clippy::len_without_is_empty)] // never empty
    pub const fn len(self) -> usize {
        self.len
    }

    /// The axes in the order the rotations are applied.
    ///
    /// ```
    /// use rotkit::{Axis, EulerAxes};
    /// let a: EulerAxes = "XY".parse()?;
    /// assert_eq!(a.axes().collect::<Vec<_>>(), [Axis::X, Axis::Y]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn axes(self) -> impl Iterator<Item = Axis> {
        self.axes.into_iter().take(self.len)
    }

    /// Moving or fixed frame.
    ///
    /// ```
    /// assert_eq!("xy".parse::<rotkit::EulerAxes>()?.frame(), rotkit::Frame::Extrinsic);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub const fn frame(self) -> Frame {
        self.frame
    }

    /// The three-axis convention, for three axes; `None` for one or two.
    ///
    /// ```
    /// use rotkit::EulerAxes;
    /// assert_eq!("ZYX".parse::<EulerAxes>()?.convention(), Some("ZYX".parse()?));
    /// assert_eq!("ZY".parse::<EulerAxes>()?.convention(), None);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn convention(self) -> Option<EulerConvention> {
        if self.len == 3 {
            Sequence::from_axes(self.axes)
                .ok()
                .map(|s| EulerConvention::new(s, self.frame))
        } else {
            None
        }
    }

    /// The equivalent three-angle form: for `p q` the proper sequence `p q p` with the third
    /// angle 0, for `p` the sequence `p q p` (`q` the next axis) with the last two 0. An error
    /// if the number of angles is not [`len`](Self::len), or one is not finite.
    ///
    /// ```
    /// use rotkit::EulerAxes;
    /// let e = "Z".parse::<EulerAxes>()?.to_euler_angles(&[0.4])?;
    /// assert_eq!(e.angles(), [0.4, 0.0, 0.0]);
    /// assert_eq!(e.convention().to_string(), "ZXZ");
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn to_euler_angles<T: Real>(self, angles: &[T]) -> Result<EulerAngles<T>> {
        if angles.len() != self.len {
            return Err(Error::WrongLength {
                what: "Euler angles (one per axis of the sequence)",
                expected: self.len,
                got: angles.len(),
            });
        }
        let (p, q) = match self.len {
            1 => {
                let p = self.axes[0];
                let q = match p {
                    Axis::X => Axis::Y,
                    Axis::Y => Axis::Z,
                    Axis::Z => Axis::X,
                };
                (p, q)
            }
            _ => (self.axes[0], self.axes[1]),
        };
        let axes = if self.len == 3 { self.axes } else { [p, q, p] };
        let mut a = [T::ZERO; 3];
        a[..self.len].copy_from_slice(angles);
        let convention = EulerConvention::new(Sequence::from_axes(axes)?, self.frame);
        EulerAngles::try_new(a, convention)
    }

    /// The rotation of the angles (one per axis), as scipy's `from_euler`.
    ///
    /// ```
    /// use rotkit::{EulerAxes, Rotation, UnitQuaternion, UnitVector3};
    /// let q = "y".parse::<EulerAxes>()?.to_quaternion(&[0.7])?;
    /// assert!(q.angle_to(UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.7)) < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "from_euler", alias = "from_euler_angles")]
    pub fn to_quaternion<T: Real>(self, angles: &[T]) -> Result<UnitQuaternion<T>> {
        self.to_euler_angles(angles).map(EulerAngles::to_quaternion)
    }

    /// The rotation matrix of the angles (one per axis).
    ///
    /// ```
    /// use rotkit::EulerAxes;
    /// let r = "XY".parse::<EulerAxes>()?.to_rotation_matrix(&[0.0, std::f64::consts::FRAC_PI_2])?;
    /// assert!((r.get(0, 2) - 1.0).abs() < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "from_euler", alias = "from_euler_angles")]
    pub fn to_rotation_matrix<T: Real>(self, angles: &[T]) -> Result<RotationMatrix<T>> {
        self.to_euler_angles(angles)
            .map(EulerAngles::to_rotation_matrix)
    }
}

impl From<EulerConvention> for EulerAxes {
    fn from(c: EulerConvention) -> Self {
        Self {
            axes: c.sequence.axes(),
            len: 3,
            frame: c.frame,
        }
    }
}

impl fmt::Display for EulerAxes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for a in self.axes() {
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

impl FromStr for EulerAxes {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        let b = s.as_bytes();
        if b.is_empty() || b.len() > 3 {
            return Err(Error::InvalidSequence {
                reason: "a sequence is one to three letters from x, y, z",
            });
        }
        let (frame, axes) = parse_letters(b)?;
        Self::new(&axes[..b.len()], frame)
    }
}

/// The frame and axes of up to three letters (all upper or all lower case).
fn parse_letters(b: &[u8]) -> Result<(Frame, [Axis; 3])> {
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
    Ok((frame, axes))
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
    /// convention states (intrinsic `q1 q2 q3`, extrinsic `q3 q2 q1`).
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
struct Solutions<T> {
    /// The canonical triple (at a lock, the split one).
    angles: [T; 3],
    lock: Option<GimbalLock>,
    distance: T,
    convention: EulerConvention,
    /// The proper extrinsic half-angle form `(a, b, c, d)`, for the alternate's outer angles.
    half: [T; 4],
    /// Tait-Bryan with an odd permutation: the third angle is negated.
    negate_third: bool,
}

impl<T: Real> Solutions<T> {
    fn of_quaternion(q: UnitQuaternion<T>, convention: EulerConvention) -> Self {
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
        let r_ab = a.hypot(b);
        let r_cd = c.hypot(d);
        let middle = if proper {
            T::TWO * r_cd.atan2(r_ab)
        } else {
            // 2 atan2(r_cd, r_ab) - pi/2, written without the cancellation.
            T::TWO * (r_cd - r_ab).atan2(r_cd + r_ab)
        };
        // The lock is at r_cd = 0 or r_ab = 0 (the middle angle of the proper form 0 or pi):
        // its distance is twice the half-angle of the smaller over the larger, first order in
        // the small components and so relatively accurate, where pi - middle is not.
        let distance = T::TWO * r_ab.min(r_cd).atan2(r_ab.max(r_cd));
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
    fn outer(&self, other: bool) -> (T, T, Option<GimbalLock>) {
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
    fn alternate(&self) -> [T; 3] {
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

    fn choose(self, policy: LockPolicy<T>) -> EulerAngles<T> {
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
fn half_turn_plus<T: Real>(x: T) -> T {
    let x = reduce_angle(x);
    wrap_angle(if x > T::ZERO {
        (x - T::PI) - T::PI_LO
    } else {
        (x + T::PI) + T::PI_LO
    })
}

/// `pi - x` reduced to `(-PI, PI]`.
fn half_turn_minus<T: Real>(x: T) -> T {
    half_turn_plus(-x)
}

/// The distance of a middle angle (any finite value) from the nearest lock: `k pi` for
/// proper sequences, `pi/2 + k pi` for Tait-Bryan; pi in two parts.
fn middle_lock_distance<T: Real>(b: T, proper: bool) -> T {
    let r = reduce_angle(b).abs();
    if proper {
        r.min((T::PI - r) + T::PI_LO)
    } else {
        ((T::PI * T::HALF - r) + T::PI_LO * T::HALF).abs()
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
