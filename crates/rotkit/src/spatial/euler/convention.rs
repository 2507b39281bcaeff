//! The Euler conventions: axes, the 12 sequences, the frame, and their scipy spelling.

use super::*;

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
    pub(crate) fn extrinsic_axes(self) -> [usize; 3] {
        let a = self.sequence.axes();
        match self.frame {
            Frame::Extrinsic => [a[0].index(), a[1].index(), a[2].index()],
            Frame::Intrinsic => [a[2].index(), a[1].index(), a[0].index()],
        }
    }
}

impl fmt::Display for EulerConvention {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_letters(f, self.sequence.axes(), self.frame)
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
        write_letters(f, self.axes(), self.frame)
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

/// The letters of a sequence: upper case intrinsic, lower case extrinsic (the inverse of
/// `parse_letters`).
fn write_letters(
    f: &mut fmt::Formatter<'_>,
    axes: impl IntoIterator<Item = Axis>,
    frame: Frame,
) -> fmt::Result {
    for a in axes {
        let c = a.letter();
        let c = if frame == Frame::Extrinsic {
            c.to_ascii_lowercase()
        } else {
            c
        };
        write!(f, "{c}")?;
    }
    Ok(())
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
