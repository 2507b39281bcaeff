//! [`Rotation2`]: planar rotations, as an angle or a unit complex number `cos t + i sin t`.

use crate::spatial::matrix::{default_orthonormality_tolerance, within_tolerance};
use crate::{Constraint, Error, Real, Result, Vector2};
use core::ops::{Mul, MulAssign};

/// A rotation of the plane about the origin by an angle `t` (radians, counter-clockwise).
///
/// Stored as the unit complex number `cos t + i sin t` (the first column of the matrix
/// `[[cos t, -sin t], [sin t, cos t]]`), so composing is a complex product and rotating a point
/// four multiplies; [`angle`](Self::angle) gives the angle back in `(-pi, pi]`.
///
/// Conventions (docs/CONVENTIONS.md): rotations are active, `p' = R p`, column vectors; `b * a` applies
/// `a` first, [`then`](Self::then) reads in the lecture's order (`{a; b} = b a`). Planar
/// rotations commute, so the order only matters once translations join in
/// ([`Displacement2`](crate::Displacement2)).
///
/// ```
/// use rotkit::{Rotation2, Vector2};
/// use std::f64::consts::FRAC_PI_2;
/// let r = Rotation2::from_angle(FRAC_PI_2);
/// assert!((r * Vector2::X - Vector2::Y).norm() < 1e-16);
/// assert!((r.then(r).angle() - 2.0 * FRAC_PI_2).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Rotation2<T = f64> {
    cos: T,
    sin: T,
}

impl<T: Real> Default for Rotation2<T> {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> Rotation2<T> {
    /// The identity, angle 0.
    pub const IDENTITY: Self = Self {
        cos: T::ONE,
        sin: T::ZERO,
    };

    /// The identity.
    ///
    /// ```
    /// assert_eq!(rotkit::Rotation2::<f64>::identity().angle(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn identity() -> Self {
        Self::IDENTITY
    }

    /// The rotation by `angle` radians (any finite value; a non-finite angle is the caller's
    /// error: use [`try_from_angle`](Self::try_from_angle) for data).
    ///
    /// ```
    /// let r = rotkit::Rotation2::from_angle(std::f64::consts::PI);
    /// assert_eq!(r.cos(), -1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_angle(angle: T) -> Self {
        let (sin, cos) = angle.sin_cos();
        Self { cos, sin }
    }

    /// The rotation by `angle` radians; an error if the angle is not finite.
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// assert!(Rotation2::try_from_angle(1.0).is_ok());
    /// assert!(Rotation2::try_from_angle(f64::NAN).is_err());
    /// ```
    pub fn try_from_angle(angle: T) -> Result<Self> {
        if angle.is_finite() {
            Ok(Self::from_angle(angle))
        } else {
            Err(Error::NotFinite { what: "angle" })
        }
    }

    /// The exponential map of the Lie algebra `so(2)`: the same as
    /// [`from_angle`](Self::from_angle).
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// assert_eq!(Rotation2::exp(0.5), Rotation2::from_angle(0.5));
    /// ```
    #[inline]
    #[must_use]
    pub fn exp(angle: T) -> Self {
        Self::from_angle(angle)
    }

    /// From the unit complex number `re + i im` (`cos t`, `sin t`), normalised: any non-zero
    /// finite length is accepted. Errors for a zero or non-finite pair.
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// let r = Rotation2::from_cos_sin(0.0, 2.0)?;
    /// assert_eq!(r.angle(), std::f64::consts::FRAC_PI_2);
    /// assert!(Rotation2::from_cos_sin(0.0, 0.0).is_err());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_cos_sin(cos: T, sin: T) -> Result<Self> {
        if !(cos.is_finite() && sin.is_finite()) {
            return Err(Error::NotFinite {
                what: "unit complex number",
            });
        }
        let m = cos.abs().max(sin.abs());
        if m == T::ZERO {
            return Err(Error::ZeroNorm {
                what: "unit complex number",
            });
        }
        let n2 = cos * cos + sin * sin;
        if n2 == T::ONE {
            return Ok(Self { cos, sin });
        }
        // Rescale by a power of two first so the squares neither overflow nor underflow.
        let p = m.pow2_recip();
        let (c, s) = (cos * p, sin * p);
        let n = (c * c + s * s).sqrt();
        Ok(Self {
            cos: c / n,
            sin: s / n,
        })
    }

    /// From `cos t, sin t` the caller knows to be of unit length; no check (for hot paths).
    ///
    /// ```
    /// let r = rotkit::Rotation2::from_cos_sin_unchecked(0.0, 1.0);
    /// assert_eq!(r.sin(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_cos_sin_unchecked(cos: T, sin: T) -> Self {
        Self { cos, sin }
    }

    #[doc(alias = "normalize")]
    /// The same rotation brought back to unit length, for a unit complex number that drifted
    /// through many unchecked operations: afterwards `|cos^2 + sin^2 - 1|` is at most 4 eps. A
    /// value already within rounding of unit (`cos^2 + sin^2` computed within 2 eps of 1) is
    /// returned unchanged, bit for bit.
    ///
    /// With `cos^2 + sin^2 = 1 + d`: for `d^2 <= eps` one Newton step for `1 / sqrt(1 + d)`
    /// from 1, `(1 - d / 2)` (Newton's iteration `y <- y (3 - s y^2) / 2` for `y = 1 / sqrt(s)`,
    /// error `3 d^2 / 8`, below rounding there); further off, the division by the length (as
    /// [`from_cos_sin`](Self::from_cos_sin)). A zero or non-finite value is returned as it is.
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// let step = Rotation2::from_angle(1e-3_f32);
    /// let mut r = Rotation2::identity();
    /// for _ in 0..100_000 {
    ///     r = r * step; // unchecked products: the length drifts
    /// }
    /// let r = r.renormalize();
    /// let n2 = f64::from(r.cos()).powi(2) + f64::from(r.sin()).powi(2);
    /// assert!((n2 - 1.0).abs() <= 4.0 * f64::from(f32::EPSILON));
    /// assert_eq!(r.renormalize(), r); // a no-op once unit
    /// ```
    #[must_use]
    #[inline]
    pub fn renormalize(self) -> Self {
        let d = (self.cos * self.cos + self.sin * self.sin) - T::ONE;
        // The sum of squares is rounded by up to about 2 eps: within that, leave it.
        if d.abs() <= T::TWO * T::EPSILON {
            return self;
        }
        if d * d <= T::EPSILON {
            let k = T::ONE - d * T::HALF;
            return Self {
                cos: self.cos * k,
                sin: self.sin * k,
            };
        }
        Self::from_cos_sin(self.cos, self.sin).unwrap_or(self)
    }

    /// `cos t`, the real part.
    ///
    /// ```
    /// assert_eq!(rotkit::Rotation2::<f64>::identity().cos(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn cos(self) -> T {
        self.cos
    }

    /// `sin t`, the imaginary part.
    ///
    /// ```
    /// assert_eq!(rotkit::Rotation2::<f64>::identity().sin(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn sin(self) -> T {
        self.sin
    }

    /// `[cos t, sin t]`: the unit complex number, real part first.
    ///
    /// ```
    /// assert_eq!(rotkit::Rotation2::<f64>::identity().to_cos_sin(), [1.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_cos_sin(self) -> [T; 2] {
        [self.cos, self.sin]
    }

    /// The angle in `(-pi, pi]`: `atan2(sin, cos)`, accurate to about an ulp at every angle
    /// (never `acos(cos)`, which loses half the digits near 0 and pi).
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// assert_eq!(Rotation2::from_angle(1e-20).angle(), 1e-20);
    /// assert_eq!(Rotation2::from_angle(-std::f64::consts::PI).angle(), -std::f64::consts::PI);
    /// assert!((Rotation2::from_angle(4.0).angle() - (4.0 - 2.0 * std::f64::consts::PI)).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn angle(self) -> T {
        // `+ 0` turns a sine of -0 into +0, so that exactly -1 + 0i gives +pi, not -pi.
        crate::spatial::atan::atan2(self.sin + T::ZERO, self.cos)
    }

    /// The logarithm into `so(2)`: the angle in `(-pi, pi]`, as [`angle`](Self::angle).
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// assert!((Rotation2::<f64>::exp(0.25).log() - 0.25).abs() < 1e-16);
    /// ```
    #[inline]
    #[must_use]
    pub fn log(self) -> T {
        self.angle()
    }

    /// The 2x2 matrix by rows, `[[cos t, -sin t], [sin t, cos t]]`: its columns are the images
    /// of the x and y axes.
    ///
    /// ```
    /// let m = rotkit::Rotation2::from_angle(std::f64::consts::FRAC_PI_2).to_rows();
    /// assert_eq!((m[1][0], m[0][1]), (1.0, -1.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn to_rows(self) -> [[T; 2]; 2] {
        [[self.cos, -self.sin], [self.sin, self.cos]]
    }

    /// From a 2x2 matrix by rows, checked against the
    /// [default tolerance](crate::spatial::matrix::default_orthonormality_tolerance) (1e-6 on
    /// the largest entry of `|R^T R - I|`) and replaced by its nearest rotation.
    ///
    /// Errors: a non-finite entry, a reflection (`det < 0`), a singular matrix, or a defect
    /// larger than the tolerance (the error names the worst constraint and its size).
    ///
    /// ```
    /// use rotkit::{Error, Rotation2};
    /// let r = Rotation2::from_rows([[0.0, -1.0], [1.0, 0.0]])?;
    /// assert_eq!(r.angle(), std::f64::consts::FRAC_PI_2);
    /// let e = Rotation2::from_rows([[1.0, 0.0], [0.0, -1.0]]);
    /// assert_eq!(e, Err(Error::Reflection { determinant: -1.0 }));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_rows(rows: [[T; 2]; 2]) -> Result<Self> {
        Self::from_rows_with_tolerance(rows, default_orthonormality_tolerance())
    }

    /// From a 2x2 matrix by rows, accepted when the largest entry of `|M^T M - I|` is at most
    /// `tolerance` and `det M > 0`; returns the nearest rotation.
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// let m = [[1.0, 1e-4], [0.0, 1.0]];
    /// assert!(Rotation2::from_rows_with_tolerance(m, 1e-6).is_err());
    /// assert!(Rotation2::from_rows_with_tolerance(m, 1e-3).is_ok());
    /// ```
    pub fn from_rows_with_tolerance(rows: [[T; 2]; 2], tolerance: T) -> Result<Self> {
        check_orthonormal2(rows, tolerance)?;
        Self::from_rows_nearest(rows)
    }

    /// The rotation nearest (in the Frobenius norm: the orthogonal polar factor) to any 2x2
    /// matrix with positive determinant. For `M = [[a, b], [c, d]]` it is the normalised
    /// rotation part `(a + d) + i (c - b)` (M is that rotation-and-scaling plus a reflection
    /// part `[[a - d, b + c], [b + c, d - a]] / 2`, which the polar factor drops).
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// let r = Rotation2::from_rows_nearest([[2.0, -2.1], [2.0, 1.9]])?;
    /// assert!((r.angle() - (4.1f64).atan2(3.9)).abs() < 1e-16);
    /// assert!(Rotation2::from_rows_nearest([[1.0, 0.0], [0.0, -1.0]]).is_err());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_rows_nearest(rows: [[T; 2]; 2]) -> Result<Self> {
        let [[a, b], [c, d]] = rows;
        if !(a.is_finite() && b.is_finite() && c.is_finite() && d.is_finite()) {
            return Err(Error::NotFinite { what: "matrix" });
        }
        let det = det2(rows);
        if det < T::ZERO {
            return Err(Error::Reflection {
                determinant: det.to_f64(),
            });
        }
        // Halved first so that the sums cannot overflow (the scale does not matter).
        let h = T::HALF;
        Self::from_cos_sin(a * h + d * h, c * h - b * h).map_err(|_| Error::Singular {
            determinant: det.to_f64(),
        })
    }

    /// From a 2x2 matrix by rows the caller knows to be a rotation: its first column is taken
    /// as `(cos t, sin t)`, no check.
    ///
    /// ```
    /// let r = rotkit::Rotation2::from_rows_unchecked([[0.0, -1.0], [1.0, 0.0]]);
    /// assert_eq!(r.sin(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_rows_unchecked(rows: [[T; 2]; 2]) -> Self {
        Self {
            cos: rows[0][0],
            sin: rows[1][0],
        }
    }

    #[doc(alias = "inv")]
    /// The inverse, the rotation by `-t` (the conjugate, the transpose).
    ///
    /// ```
    /// let r = rotkit::Rotation2::from_angle(0.3);
    /// assert_eq!(r.inverse().angle(), -r.angle());
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Self {
        Self {
            cos: self.cos,
            sin: -self.sin,
        }
    }

    /// The product `self * rhs` (apply `rhs` first): the complex product.
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// let r: Rotation2 = Rotation2::from_angle(0.25).mul_rotation(Rotation2::from_angle(0.5));
    /// assert!((r.angle() - 0.75).abs() < 1e-16);
    /// ```
    #[inline]
    #[must_use]
    pub fn mul_rotation(self, rhs: Self) -> Self {
        Self {
            cos: self.cos * rhs.cos - self.sin * rhs.sin,
            sin: self.sin * rhs.cos + self.cos * rhs.sin,
        }
    }

    /// `self` first, then `next`: the lecture's `{self; next}`, equal to `next * self`. (Planar
    /// rotations commute, so [`then_local`](Self::then_local) gives the same rotation; the two
    /// differ for displacements.)
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// let (a, b) = (Rotation2::from_angle(0.25), Rotation2::from_angle(1.0));
    /// assert_eq!(a.then(b), b * a);
    /// ```
    #[inline]
    #[must_use]
    pub fn then(self, next: Self) -> Self {
        next.mul_rotation(self)
    }

    #[doc(alias("then_body", "compose_local"))]
    /// `self` first, then `next` in `self`'s body frame: `self * next`.
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// let (a, b) = (Rotation2::from_angle(0.25), Rotation2::from_angle(1.0));
    /// assert_eq!(a.then_local(b), a * b);
    /// ```
    #[inline]
    #[must_use]
    pub fn then_local(self, next: Self) -> Self {
        self.mul_rotation(next)
    }

    #[doc(alias("transform_point", "transform_vector"))]
    /// Rotates a point (or free vector): `R p`.
    ///
    /// ```
    /// use rotkit::{Rotation2, Vector2};
    /// let r = Rotation2::from_cos_sin(0.0, 1.0)?;
    /// assert_eq!(r.rotate(Vector2::new(1.0, 2.0)), Vector2::new(-2.0, 1.0));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn rotate(self, p: Vector2<T>) -> Vector2<T> {
        Vector2::new(
            self.cos * p.x - self.sin * p.y,
            self.sin * p.x + self.cos * p.y,
        )
    }

    /// Rotates by the inverse: `R^T p`.
    ///
    /// ```
    /// use rotkit::{Rotation2, Vector2};
    /// let r = Rotation2::from_angle(0.7);
    /// let p = Vector2::new(1.0, 2.0);
    /// assert!((r.inverse_rotate(r.rotate(p)) - p).norm() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse_rotate(self, p: Vector2<T>) -> Vector2<T> {
        Vector2::new(
            self.cos * p.x + self.sin * p.y,
            self.cos * p.y - self.sin * p.x,
        )
    }

    /// The signed angle from `self` to `other` in `(-pi, pi]`: the angle of `other * self^-1`,
    /// the shortest turn that takes one onto the other (`+pi` for exactly opposite ones).
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// let a = Rotation2::from_angle(3.0);
    /// let b = Rotation2::from_angle(-3.0);
    /// let d = a.angle_to(b); // through pi, not the long way round
    /// assert!((d - (2.0 * std::f64::consts::PI - 6.0)).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn angle_to(self, other: Self) -> T {
        other.mul_rotation(self.inverse()).angle()
    }

    /// The rotation a fraction `s` of the shortest way from `self` to `other` (constant angular
    /// rate; `s` outside `[0, 1]` extrapolates): `R(s d) self` with `d = self.angle_to(other)`.
    ///
    /// ```
    /// use rotkit::Rotation2;
    /// let m: Rotation2 = Rotation2::from_angle(0.5).slerp(Rotation2::from_angle(1.5), 0.25);
    /// assert!((m.angle() - 0.75).abs() < 1e-15);
    /// ```
    ///
    /// For any finite `s` the result is a unit complex number: where `s d` passes the largest
    /// float the angle is formed at `s / 2^j` and doubled back (see [`powf`](Self::powf)).
    #[must_use]
    pub fn slerp(self, other: Self, s: T) -> Self {
        Self::from_angle_times(self.angle_to(other), s).mul_rotation(self)
    }

    /// The rotation by `s` times this one's angle in `(-pi, pi]`: `exp(s log R)`.
    ///
    /// For any finite `s` the result is a unit complex number: where `s` times the angle passes
    /// the largest float, the angle is formed at `s / 2^j` and doubled back `j` times
    /// (`sin 2b = 2 sin b cos b`), which gives the rotation by the rounded angle as if the
    /// exponent range were wider (valid, not meaningful), as the spatial `slerp` does.
    ///
    /// ```
    /// let r: rotkit::Rotation2 = rotkit::Rotation2::from_angle(1.0).powf(0.5);
    /// assert!((r.angle() - 0.5).abs() < 1e-16);
    /// assert!(rotkit::Rotation2::from_angle(-2.96).powf(f64::MAX).is_finite());
    /// ```
    #[must_use]
    pub fn powf(self, s: T) -> Self {
        Self::from_angle_times(self.angle(), s)
    }

    // The rotation by `angle * s` for finite `angle` and `s`, never NaN: where the product
    // overflows, the angle `angle s 2^-j` (the smallest `j` that keeps it finite) is doubled
    // back by `j` double-angle steps, `sin 2b = 2 sin b cos b`, `cos 2b = (cos b - sin b)(cos b
    // + sin b)`, and renormalised.
    pub(crate) fn from_angle_times(angle: T, s: T) -> Self {
        let p = angle * s;
        if p.is_finite() || !(angle.is_finite() && s.is_finite()) {
            return Self::from_angle(p);
        }
        // |angle| > 1 here (s <= MAX), so halving s stays exact until the product is finite.
        let (mut s, mut j) = (s, 0u32);
        let mut b = angle * s;
        while !b.is_finite() {
            s *= T::HALF;
            j += 1;
            b = angle * s;
        }
        let (mut sn, mut c) = b.sin_cos();
        for _ in 0..j {
            (sn, c) = (T::TWO * sn * c, (c - sn) * (c + sn));
        }
        Self::from_cos_sin(c, sn).unwrap_or(Self::IDENTITY)
    }

    /// True unless a component is infinite or NaN.
    ///
    /// ```
    /// assert!(rotkit::Rotation2::<f64>::identity().is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.cos.is_finite() && self.sin.is_finite()
    }

    /// Converts to another scalar type, renormalised.
    ///
    /// ```
    /// let r: rotkit::Rotation2<f32> = rotkit::Rotation2::from_angle(0.5).cast();
    /// assert!((r.angle() - 0.5).abs() < 1e-7);
    /// ```
    #[must_use]
    pub fn cast<U: Real>(self) -> Rotation2<U> {
        let c = |t: T| U::from_f64(t.to_f64());
        Rotation2::from_cos_sin(c(self.cos), c(self.sin)).unwrap_or(Rotation2::IDENTITY)
    }

    /// `1 - cos t` without cancellation: `sin^2 t / (1 + cos t)` (the half-angle identity
    /// `1 - cos t = 2 sin^2(t/2)`) while `cos t >= 0`, else `1 - cos t` directly.
    #[inline]
    pub(crate) fn one_minus_cos(self) -> T {
        if self.cos >= T::ZERO {
            self.sin * self.sin / (T::ONE + self.cos)
        } else {
            T::ONE - self.cos
        }
    }

    /// `(I - R) v`, accurate as `t -> 0`: `((1 - cos) vx + sin vy, (1 - cos) vy - sin vx)`.
    #[inline]
    pub(crate) fn one_minus_apply(self, v: Vector2<T>) -> Vector2<T> {
        let h = self.one_minus_cos();
        Vector2::new(h * v.x + self.sin * v.y, h * v.y - self.sin * v.x)
    }
}

fn det2<T: Real>(m: [[T; 2]; 2]) -> T {
    m[0][0] * m[1][1] - m[0][1] * m[1][0]
}

/// Checks the invariant of a 2x2 rotation matrix given by rows: finite, `det > 0`, largest
/// entry of `|M^T M - I|` at most `tolerance` (the error names the worst of the three
/// constraints: two unit columns, orthogonal to each other). A NaN tolerance is
/// [`Error::NotFinite`], as for 3x3 matrices.
///
/// ```
/// use rotkit::planar::rotation2::check_orthonormal2;
/// assert!(check_orthonormal2([[1.0, 0.0], [0.0, 1.0]], 1e-12).is_ok());
/// assert!(check_orthonormal2([[1.0, 0.0], [0.0, 1.1]], 1e-12).is_err());
/// ```
pub fn check_orthonormal2<T: Real>(rows: [[T; 2]; 2], tolerance: T) -> Result<()> {
    if !rows.iter().flatten().all(|x| x.is_finite()) {
        return Err(Error::NotFinite { what: "matrix" });
    }
    let det = det2(rows);
    if det < T::ZERO {
        return Err(Error::Reflection {
            determinant: det.to_f64(),
        });
    }
    let col = |j: usize| Vector2::new(rows[0][j], rows[1][j]);
    let (c1, c2) = (col(0), col(1));
    let (n1, n2, d) = (c1.norm_squared(), c2.norm_squared(), c1.dot(c2));
    let mut worst = (
        (n1 - T::ONE).abs(),
        Constraint::UnitColumn {
            column: 1,
            norm: n1.sqrt().to_f64(),
        },
    );
    if (n2 - T::ONE).abs() > worst.0 {
        worst = (
            (n2 - T::ONE).abs(),
            Constraint::UnitColumn {
                column: 2,
                norm: n2.sqrt().to_f64(),
            },
        );
    }
    if d.abs() > worst.0 {
        worst = (
            d.abs(),
            Constraint::Orthogonal {
                first: 1,
                second: 2,
                dot: d.to_f64(),
            },
        );
    }
    if !within_tolerance(worst.0, tolerance)? || det == T::ZERO {
        return Err(Error::NotOrthonormal {
            deviation: worst.0.to_f64(),
            tolerance: tolerance.to_f64(),
            constraint: worst.1,
            determinant: det.to_f64(),
        });
    }
    Ok(())
}

impl<T: Real> Mul for Rotation2<T> {
    type Output = Self;
    /// `b * a` applies `a` first.
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        self.mul_rotation(rhs)
    }
}

impl<T: Real> MulAssign for Rotation2<T> {
    #[inline]
    fn mul_assign(&mut self, rhs: Self) {
        *self = self.mul_rotation(rhs);
    }
}

impl<T: Real> Mul<Vector2<T>> for Rotation2<T> {
    type Output = Vector2<T>;
    #[inline]
    fn mul(self, p: Vector2<T>) -> Vector2<T> {
        self.rotate(p)
    }
}
