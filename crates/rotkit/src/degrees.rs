//! Angles in degrees, reduced exactly: `sind`, `cosd` and the `_degrees` constructors.
//!
//! `(90.0f64).to_radians().cos()` is `6.1e-17`, not 0: `pi/2` has no exact double, and the
//! error of the conversion reaches every result. Here, as in Julia's `sind`/`cosd`, the angle is
//! reduced in degrees first, where the reduction is exact: `x % 360` is exact in floating point
//! (IEEE remainder of two doubles), and so is `r - 90 n` for the nearest quarter turn `n`. What is
//! left, `|d| <= 45`, is converted to radians with `pi/180` in double-double (Dekker's product),
//! and its sine and cosine are mapped to the quadrant. So every multiple of 90 degrees gives exact
//! 0, 1 and -1, at any magnitude (`sind(1e300)` is exact too: the reduction loses nothing), and
//! 30, 45 and 60 degrees give the correctly rounded `1/2`, `sqrt(1/2)`, `sqrt(3)/2`. Elsewhere the
//! result is within about one ulp of the true sine (tests/degrees.rs measures it against a
//! 192-bit reference).
//!
//! The work is done in f64 for both scalars (an f32 widens exactly, and the f64 result rounds
//! once to f32).
//!
//! ```
//! use rotkit::{UnitQuaternion, RotationMatrix, UnitVector3, degrees::{cosd, sind}};
//! assert_eq!((sind(90.0), cosd(90.0)), (1.0, 0.0));
//! assert_eq!((sind(-450.0), cosd(180.0), sind(30.0)), (-1.0, -1.0, 0.5));
//! // The lecture's example, exactly: a quarter turn about x sends y to z.
//! let r = RotationMatrix::from_axis_angle_degrees(UnitVector3::x_axis(), 90.0);
//! assert_eq!(r.to_rows(), [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]);
//! let q = UnitQuaternion::from_axis_angle_degrees(UnitVector3::z_axis(), 180.0);
//! assert_eq!(q.to_wxyz(), [0.0, 0.0, 0.0, 1.0]);
//! ```

use crate::{
    DavenportAxes, Displacement2, EulerConvention, Frame, Real, Result, Rotation2, RotationMatrix,
    UnitQuaternion, UnitVector3, Vector2, Vector3,
};

/// `pi/180` as a double-double: `PI_180_HI + PI_180_LO` (from 300-bit arithmetic).
const PI_180_HI: f64 = 0.017_453_292_519_943_295;
const PI_180_LO: f64 = 2.948_652_270_870_168_7e-19;
/// `180/pi` as a double-double.
const DEG_HI: f64 = 57.295_779_513_082_32;
const DEG_LO: f64 = -1.987_849_567_057_628_3e-15;

/// `a * b` as an unevaluated sum `hi + lo` exactly (Dekker, "A floating-point technique for
/// extending the available precision", Numer. Math. 18, 1971: Veltkamp's split into 26-bit
/// halves). `a` must be below about 1e300 in magnitude so that the split does not overflow.
fn two_product(a: f64, b: f64) -> (f64, f64) {
    const SPLIT: f64 = 134_217_729.0; // 2^27 + 1
    let split = |x: f64| {
        let t = SPLIT * x;
        let hi = t - (t - x);
        (hi, x - hi)
    };
    let p = a * b;
    let ((ah, al), (bh, bl)) = (split(a), split(b));
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

/// Sine and cosine of `d` degrees, `|d| <= 45`: exact at 0, correctly rounded at 30 and 45,
/// otherwise `sin(y + e) = sin y + e cos y` with `y + e` the double-double of `d pi/180`.
fn sin_cos_reduced(d: f64) -> (f64, f64) {
    let a = d.abs();
    if d == 0.0 {
        return (d, 1.0);
    }
    if a == 45.0 {
        let h = <f64 as Real>::sqrt(0.5);
        return (if d < 0.0 { -h } else { h }, h);
    }
    if a == 30.0 {
        return (if d < 0.0 { -0.5 } else { 0.5 }, <f64 as Real>::sqrt(0.75));
    }
    let (y, e) = two_product(d, PI_180_HI);
    let e = e + d * PI_180_LO;
    let (s, c) = <f64 as Real>::sin_cos(y);
    // First order in e (|e| <= ulp(y)): the second-order term is below 2^-100 relative.
    (s + e * c, c - e * s)
}

/// Sine and cosine of `x` degrees, reduced exactly (Julia's `sind`/`cosd`): multiples of 90
/// give exact 0, 1 and -1 at any magnitude, 30, 45 and 60 degrees the correctly rounded values,
/// and every other angle a result within about one ulp. A NaN or infinite `x` gives NaN.
///
/// ```
/// use rotkit::degrees::sin_cos_degrees;
/// assert_eq!(sin_cos_degrees(270.0), (-1.0, 0.0));
/// assert_eq!(sin_cos_degrees(-90.0f32), (-1.0, 0.0));
/// assert_eq!(sin_cos_degrees(60.0), (0.75f64.sqrt(), 0.5));
/// let (s, c) = sin_cos_degrees(1.0);
/// assert!((s - 1f64.to_radians().sin()).abs() < 4e-18 && (c - 1f64.to_radians().cos()).abs() < 2e-16);
/// ```
#[must_use]
pub fn sin_cos_degrees<T: Real>(x: T) -> (T, T) {
    let x = x.to_f64();
    if !x.is_finite() {
        return (T::from_f64(f64::NAN), T::from_f64(f64::NAN));
    }
    // Exact: the IEEE remainder of two doubles is representable, |r| < 360.
    let r = x % 360.0;
    // The nearest quarter turn n (|n| <= 4); d = r - 90 n is exact (a multiple of ulp(r), no
    // larger than r) and |d| <= 45.
    let mut n = (r / 90.0) as i32;
    let mut d = r - 90.0 * f64::from(n);
    if d > 45.0 {
        n += 1;
        d -= 90.0;
    } else if d < -45.0 {
        n -= 1;
        d += 90.0;
    }
    let (s, c) = sin_cos_reduced(d);
    let (s, c) = match n.rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    };
    if d == 0.0 && n != 0 {
        // A non-zero multiple of 90: no -0 (sin(-0) = -0 is kept for x = -0 alone).
        return (T::from_f64(s + 0.0), T::from_f64(c + 0.0));
    }
    (T::from_f64(s), T::from_f64(c))
}

/// Sine of `x` degrees, reduced exactly: see [`sin_cos_degrees`].
///
/// ```
/// use rotkit::degrees::sind;
/// assert_eq!(sind(180.0), 0.0);
/// assert_eq!(sind(-90.0), -1.0);
/// assert_eq!(sind(450.0), 1.0);
/// // 9e18 is a multiple of 360, exactly; its conversion to radians is not.
/// assert_eq!(sind(9e18), 0.0);
/// assert!(9e18f64.to_radians().sin().abs() > 0.1);
/// ```
#[must_use]
pub fn sind<T: Real>(x: T) -> T {
    sin_cos_degrees(x).0
}

/// Cosine of `x` degrees, reduced exactly: see [`sin_cos_degrees`].
///
/// ```
/// use rotkit::degrees::cosd;
/// assert_eq!(cosd(90.0), 0.0);
/// assert_eq!(cosd(180.0), -1.0);
/// assert_eq!(cosd(60.0), 0.5);
/// ```
#[must_use]
pub fn cosd<T: Real>(x: T) -> T {
    sin_cos_degrees(x).1
}

/// Radians to degrees with `180/pi` in double-double, so the result is rounded about once:
/// the double nearest `pi/2` gives exactly 90 (where `x.to_degrees()` may give
/// 89.99999999999999). Beyond 1e290 in magnitude (no angle), a plain product.
///
/// ```
/// use rotkit::degrees::radians_to_degrees;
/// assert_eq!(radians_to_degrees(std::f64::consts::FRAC_PI_2), 90.0);
/// assert_eq!(radians_to_degrees(std::f64::consts::PI), 180.0);
/// assert_eq!(radians_to_degrees(-std::f64::consts::FRAC_PI_4), -45.0);
/// ```
#[must_use]
pub fn radians_to_degrees<T: Real>(x: T) -> T {
    T::from_f64(times_double_double(x.to_f64(), DEG_HI, DEG_LO))
}

/// The unit vector of a coordinate axis (0, 1, 2).
fn axis_vector<T: Real>(i: usize) -> UnitVector3<T> {
    match i {
        0 => UnitVector3::x_axis(),
        1 => UnitVector3::y_axis(),
        _ => UnitVector3::z_axis(),
    }
}

impl<T: Real> UnitQuaternion<T> {
    /// The rotation by `angle` degrees about `axis`: `(cos(t/2), sin(t/2) n)` with the half
    /// angle reduced exactly ([`sin_cos_degrees`]), so that 180 degrees gives exactly
    /// `(0, n)` and 90 degrees equal `w` and `|v|`.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, UnitVector3};
    /// let q = UnitQuaternion::from_axis_angle_degrees(UnitVector3::x_axis(), 90.0);
    /// assert_eq!(q.to_wxyz(), [0.5f64.sqrt(), 0.5f64.sqrt(), 0.0, 0.0]);
    /// let h = UnitQuaternion::from_axis_angle_degrees(UnitVector3::y_axis(), -180.0);
    /// assert_eq!(h.to_wxyz(), [0.0, 0.0, -1.0, 0.0]);
    /// ```
    #[must_use]
    pub fn from_axis_angle_degrees(axis: UnitVector3<T>, angle: T) -> Self {
        // Halving is exact (short of the subnormal range, where the sine is the argument).
        let (s, c) = sin_cos_degrees(angle * T::HALF);
        let n = axis.into_inner();
        Self::from_wxyz_unchecked([c, n.x * s, n.y * s, n.z * s])
    }

    /// The rotation of Euler angles given in degrees: the product of the elementary
    /// quaternions of [`from_axis_angle_degrees`](Self::from_axis_angle_degrees) in the order
    /// of the convention (intrinsic ZYZ `(a, b, c)` is `Rz(a) Ry(b) Rz(c)`).
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, EulerConvention};
    /// let zyz: EulerConvention = "ZYZ".parse()?;
    /// // Rz(180) Ry(90): a half turn times a quarter turn, exactly.
    /// let q = UnitQuaternion::from_euler_degrees([180.0, 90.0, 0.0], zyz);
    /// let h = 0.5f64.sqrt();
    /// assert_eq!(q.to_wxyz(), [0.0, -h, 0.0, h]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn from_euler_degrees(angles: [T; 3], convention: EulerConvention) -> Self {
        let ax = convention.sequence.axes();
        let e = |i: usize| Self::from_axis_angle_degrees(axis_vector(ax[i].index()), angles[i]);
        match convention.frame {
            Frame::Intrinsic => e(0) * e(1) * e(2),
            Frame::Extrinsic => e(2) * e(1) * e(0),
        }
    }
}

impl<T: Real> RotationMatrix<T> {
    /// The rotation by `angle` degrees about `axis`, by Rodrigues's formula
    /// `R = cos t I + sin t N + (1 - cos t) n n^T` with `sin t`, `cos t` reduced exactly
    /// ([`sin_cos_degrees`]): about a coordinate axis every multiple of 90 degrees gives a
    /// matrix of exact 0, 1 and -1, and 30, 45, 60 degrees the correctly rounded sines and
    /// cosines. Below about 26 degrees (`cos t > 0.9`) `1 - cos t` is `2 sin^2(t/2)` and the
    /// diagonal `1 - (1 - cos t)(1 - n_i^2)` (the other two squares), so that small angles keep
    /// full relative accuracy; beyond, `1 - cos t` is exact (Sterbenz) and at least 0.1, so the
    /// rounding of `cos t` costs it at most a few eps relative.
    ///
    /// ```
    /// use rotkit::{RotationMatrix, UnitVector3};
    /// let r = RotationMatrix::from_axis_angle_degrees(UnitVector3::z_axis(), -90.0);
    /// assert_eq!(r.to_rows(), [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
    /// ```
    #[must_use]
    pub fn from_axis_angle_degrees(axis: UnitVector3<T>, angle: T) -> Self {
        let (s, c) = sin_cos_degrees(angle);
        let n: Vector3<T> = axis.into_inner();
        let (xx, yy, zz) = (n.x * n.x, n.y * n.y, n.z * n.z);
        let (h, d);
        if c > T::from_f64(0.9) {
            let sh = sind(angle * T::HALF);
            h = T::TWO * sh * sh;
            d = [
                T::ONE - h * (yy + zz),
                T::ONE - h * (xx + zz),
                T::ONE - h * (xx + yy),
            ];
        } else {
            h = T::ONE - c;
            d = [c + h * xx, c + h * yy, c + h * zz];
        }
        let (xy, xz, yz) = (n.x * n.y * h, n.x * n.z * h, n.y * n.z * h);
        let (sx, sy, sz) = (n.x * s, n.y * s, n.z * s);
        Self::from_rows_unchecked([
            [d[0], xy - sz, xz + sy],
            [xy + sz, d[1], yz - sx],
            [xz - sy, yz + sx, d[2]],
        ])
    }

    /// The rotation matrix of Euler angles given in degrees: the product of the elementary
    /// matrices in the order of the convention, each exact at multiples of 90 degrees (so is
    /// their product).
    ///
    /// ```
    /// use rotkit::{RotationMatrix, EulerConvention};
    /// let zyx: EulerConvention = "ZYX".parse()?;
    /// let r = RotationMatrix::from_euler_degrees([90.0, 0.0, 0.0], zyx);
    /// assert_eq!(r.to_rows(), [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn from_euler_degrees(angles: [T; 3], convention: EulerConvention) -> Self {
        let ax = convention.sequence.axes();
        let e = |i: usize| Self::from_axis_angle_degrees(axis_vector(ax[i].index()), angles[i]);
        match convention.frame {
            Frame::Intrinsic => e(0) * e(1) * e(2),
            Frame::Extrinsic => e(2) * e(1) * e(0),
        }
    }
}

impl<T: Real> DavenportAxes<T> {
    /// The rotation of Davenport angles given in degrees (applied in order), each elementary
    /// rotation from [`UnitQuaternion::from_axis_angle_degrees`].
    ///
    /// ```
    /// use rotkit::{DavenportAxes, Frame, UnitVector3};
    /// let a = [UnitVector3::x_axis(), UnitVector3::y_axis(), UnitVector3::x_axis()];
    /// let q = DavenportAxes::new(a, Frame::Extrinsic)?.to_quaternion_degrees([180.0, 0.0, 0.0]);
    /// assert_eq!(q.to_wxyz(), [0.0, 1.0, 0.0, 0.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn to_quaternion_degrees(&self, angles: [T; 3]) -> UnitQuaternion<T> {
        let axes = self.axes();
        let e = |i: usize| UnitQuaternion::from_axis_angle_degrees(axes[i], angles[i]);
        match self.frame() {
            Frame::Intrinsic => e(0) * e(1) * e(2),
            Frame::Extrinsic => e(2) * e(1) * e(0),
        }
    }

    /// The rotation matrix of Davenport angles given in degrees, each elementary rotation from
    /// [`RotationMatrix::from_axis_angle_degrees`].
    ///
    /// ```
    /// use rotkit::{DavenportAxes, Frame, UnitVector3};
    /// let a = [UnitVector3::z_axis(), UnitVector3::y_axis(), UnitVector3::z_axis()];
    /// let r = DavenportAxes::new(a, Frame::Intrinsic)?.to_rotation_matrix_degrees([90.0, 0.0, 0.0]);
    /// assert_eq!(r.to_rows(), [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn to_rotation_matrix_degrees(&self, angles: [T; 3]) -> RotationMatrix<T> {
        let axes = self.axes();
        let e = |i: usize| RotationMatrix::from_axis_angle_degrees(axes[i], angles[i]);
        match self.frame() {
            Frame::Intrinsic => e(0) * e(1) * e(2),
            Frame::Extrinsic => e(2) * e(1) * e(0),
        }
    }
}

impl<T: Real> Rotation2<T> {
    /// The planar rotation by `angle` degrees, `cos t + i sin t` reduced exactly
    /// ([`sin_cos_degrees`]): multiples of 90 degrees give exact 0, 1 and -1. The caller
    /// knows `angle` is finite (as for [`from_angle`](Self::from_angle));
    /// [`try_from_degrees`](Self::try_from_degrees) checks.
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// assert_eq!(Rotation2::from_degrees(90.0).to_rows(), [[0.0, -1.0], [1.0, 0.0]]);
    /// assert_eq!(Rotation2::from_degrees(-540.0).to_rows(), [[-1.0, 0.0], [0.0, -1.0]]);
    /// ```
    #[must_use]
    pub fn from_degrees(angle: T) -> Self {
        let (s, c) = sin_cos_degrees(angle);
        Self::from_cos_sin_unchecked(c, s)
    }

    /// As [`from_degrees`](Self::from_degrees), an error for a non-finite angle.
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// assert_eq!(Rotation2::try_from_degrees(180.0)?.to_rows(), [[-1.0, 0.0], [0.0, -1.0]]);
    /// assert!(Rotation2::try_from_degrees(f64::NAN).is_err());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn try_from_degrees(angle: T) -> Result<Self> {
        if !angle.is_finite() {
            return Err(crate::Error::NotFinite { what: "angle" });
        }
        Ok(Self::from_degrees(angle))
    }
}

impl<T: Real> Displacement2<T> {
    /// From `(dx, dy, theta)` with `theta` in degrees, reduced exactly
    /// ([`Rotation2::from_degrees`]); an error if a number is not finite.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d = Displacement2::from_pose_degrees(1.0, -1.0, 90.0)?;
    /// assert_eq!(d.to_homogeneous(), [[0.0, -1.0, 1.0], [1.0, 0.0, -1.0], [0.0, 0.0, 1.0]]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_pose_degrees(dx: T, dy: T, theta: T) -> Result<Self> {
        if !(dx.is_finite() && dy.is_finite()) {
            return Err(crate::Error::NotFinite {
                what: "translation",
            });
        }
        Ok(Self::new(
            Rotation2::try_from_degrees(theta)?,
            Vector2::new(dx, dy),
        ))
    }

    /// The rotation by `angle` degrees about `center` (the pole form), the angle reduced
    /// exactly; as [`from_rotation_about`](Self::from_rotation_about) otherwise.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let d = Displacement2::from_rotation_about_degrees(Vector2::new(1.0, 0.0), 180.0)?;
    /// assert_eq!(d.transform_point(Vector2::ZERO), Vector2::new(2.0, 0.0));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_rotation_about_degrees(center: Vector2<T>, angle: T) -> Result<Self> {
        if !center.is_finite() {
            return Err(crate::Error::NotFinite { what: "center" });
        }
        let r = Rotation2::try_from_degrees(angle)?;
        let t = r.one_minus_apply(center);
        if !t.is_finite() {
            return Err(crate::Error::NotFinite {
                what: "translation (overflow)",
            });
        }
        Ok(Self::new(r, t))
    }

    /// The exponential of the twist `(vx, vy, omega)` with `omega` in degrees (per unit time):
    /// as [`exp`](Self::exp), with the rotation and the half-angle sine and cosine reduced
    /// exactly, so that a quarter turn's rotation is exact.
    ///
    /// ```
    /// use rotkit::Displacement2;
    /// let d = Displacement2::exp_degrees(0.0, 0.0, 90.0);
    /// assert_eq!(d.to_homogeneous(), [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
    /// let e = Displacement2::exp(rotkit::Twist2::new(1.0, 0.5, 0.3f64.to_radians()));
    /// let f = Displacement2::exp_degrees(1.0, 0.5, 0.3);
    /// assert!((e.translation() - f.translation()).norm() < 1e-15);
    /// ```
    #[must_use]
    pub fn exp_degrees(vx: T, vy: T, omega: T) -> Self {
        let half = omega * T::HALF;
        let (sh, ch) = sin_cos_degrees(half);
        let h = radians(half);
        // V = [[a, -b], [b, a]] with a = sin(omega) / omega, b = (1 - cos omega) / omega, in
        // half angles: a = k cos(h), b = k sin(h), k = sin(h) / h.
        let k = if h == T::ZERO { T::ONE } else { sh / h };
        let (a, b) = (k * ch, k * sh);
        Self::new(
            Rotation2::from_degrees(omega),
            Vector2::new(a * vx - b * vy, b * vx + a * vy),
        )
    }
}

/// Degrees to radians with `pi/180` in double-double (rounded about once).
fn radians<T: Real>(x: T) -> T {
    T::from_f64(times_double_double(x.to_f64(), PI_180_HI, PI_180_LO))
}

/// `x (hi + lo)` rounded about once; beyond 1e290 (where the split would overflow; no angle is
/// that large) and for non-finite `x` a plain product.
fn times_double_double(x: f64, hi: f64, lo: f64) -> f64 {
    if !x.is_finite() || x.abs() >= 1e290 {
        return x * hi;
    }
    let (p, e) = two_product(x, hi);
    p + (e + x * lo)
}
