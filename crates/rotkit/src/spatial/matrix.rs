//! [`RotationMatrix`]: orthonormal 3x3 matrices with determinant +1.

use crate::{Constraint, Error, Matrix3, Real, Result, UnitQuaternion, Vector3};
use core::ops::{Mul, MulAssign};

/// A rotation as an orthonormal matrix with determinant +1.
///
/// The columns are the images of the frame's axes, the lecture's `A = (u1' | u2' | u3')`, and a
/// point rotates by ordinary multiplication, `x' = A x`.
///
/// Frame notation (the lecture's super/subscripts): `^B_A R` rotates frame B onto frame A and,
/// read the other way, transforms coordinates from A to B, `^B x = ^B_A R ^A x`. The lecture's
/// example `^B_A R = [[1,0,0],[0,0,-1],[0,1,0]]` sends y to z:
///
/// ```
/// use rotkit::{RotationMatrix, Vector3};
/// let b_a = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])?;
/// assert_eq!(b_a * Vector3::Y, Vector3::Z);
/// // Composition {R1; R2} = R2 R1, and the inverse is the transpose.
/// assert_eq!((b_a.inverse() * b_a).to_rows(), RotationMatrix::<f64>::identity().to_rows());
/// # Ok::<(), rotkit::Error>(())
/// ```
///
/// The invariant (the lecture's six constraints, `R^T R = I`, plus `det R = +1`) is checked at
/// construction by [`from_rows`](Self::from_rows) / [`from_cols`](Self::from_cols) with a
/// tolerance, and the accepted matrix is replaced by its nearest rotation, so later results are
/// those of an exact rotation. [`from_matrix_nearest`](Self::from_matrix_nearest) takes any
/// matrix with positive determinant to its nearest rotation; the `_unchecked` constructors trust
/// the caller. A measured matrix (one printed to 4 decimals is `1e-4` from orthonormal) fails the
/// default `1e-6`: [`from_rows_with_tolerance`](Self::from_rows_with_tolerance) takes the
/// tolerance the measurement allows, [`from_rows_nearest`](Self::from_rows_nearest) takes the
/// nearest rotation whatever the defect.
#[derive(Clone, Copy, PartialEq)]
#[repr(transparent)]
pub struct RotationMatrix<T = f64>(Matrix3<T>);

impl<T: Real> Default for RotationMatrix<T> {
    fn default() -> Self {
        Self::identity()
    }
}

/// The default tolerance on the largest entry of `|R^T R - I|`: `1e-6`, or `64 eps` where that
/// is larger (f32).
#[must_use]
pub fn default_orthonormality_tolerance<T: Real>() -> T {
    T::from_f64(1e-6).max(T::EPSILON * T::from_f64(64.0))
}

impl<T: Real> RotationMatrix<T> {
    /// The identity.
    ///
    /// ```
    /// assert_eq!(rotkit::RotationMatrix::<f64>::identity().to_rows()[1], [0.0, 1.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn identity() -> Self {
        Self(Matrix3::IDENTITY)
    }

    /// From rows (`rows[i][j]` = row i, column j), checked with the
    /// [default tolerance](default_orthonormality_tolerance) and replaced by the nearest rotation.
    ///
    /// Errors: a non-finite entry, a reflection (`det < 0`), a singular matrix, or a defect
    /// larger than the tolerance (the error names the worst constraint and its size).
    ///
    /// ```
    /// use rotkit::{Error, RotationMatrix};
    /// assert!(RotationMatrix::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]).is_ok());
    /// let e = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]);
    /// assert_eq!(e, Err(Error::Reflection { determinant: -1.0 }));
    /// ```
    pub fn from_rows(rows: [[T; 3]; 3]) -> Result<Self> {
        Self::from_matrix(Matrix3::from_rows(rows), default_orthonormality_tolerance())
    }

    /// From columns (`cols[j]` = the image of axis j), checked and projected as
    /// [`from_rows`](Self::from_rows).
    ///
    /// ```
    /// let r = rotkit::RotationMatrix::from_cols([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])?;
    /// assert_eq!(r.to_rows()[0], [0.0, -1.0, 0.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_cols(cols: [[T; 3]; 3]) -> Result<Self> {
        Self::from_matrix(Matrix3::from_cols(cols), default_orthonormality_tolerance())
    }

    /// From rows, accepted when the largest entry of `|M^T M - I|` is at most `tolerance` and
    /// `det M > 0`, and replaced by the nearest rotation: for a measured matrix, whose defect
    /// the measurement bounds. A matrix printed to 4 decimals is off by up to `5e-5` per entry,
    /// about `1e-4` in `M^T M`: a tolerance of `1e-3` accepts it, the default `1e-6` does not.
    ///
    /// Errors as [`from_rows`](Self::from_rows).
    ///
    /// ```
    /// use rotkit::RotationMatrix;
    /// // A rotation by 0.3 about z, printed to 4 decimals.
    /// let rows: [[f64; 3]; 3] = [[0.9553, -0.2955, 0.0], [0.2955, 0.9553, 0.0], [0.0, 0.0, 1.0]];
    /// assert!(RotationMatrix::from_rows(rows).is_err());
    /// let r = RotationMatrix::from_rows_with_tolerance(rows, 1e-3)?;
    /// assert!(r.orthonormality_defect() < 1e-15);
    /// assert!((r.angle() - 0.3).abs() < 1e-4);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_rows_with_tolerance(rows: [[T; 3]; 3], tolerance: T) -> Result<Self> {
        Self::from_matrix(Matrix3::from_rows(rows), tolerance)
    }

    /// From rows of any matrix with positive determinant: its nearest rotation (in the Frobenius
    /// norm, the orthogonal polar factor), however far from orthonormal it is. Errors for
    /// non-finite, singular or reflecting matrices. See
    /// [`from_rows_with_tolerance`](Self::from_rows_with_tolerance) to bound the defect instead.
    ///
    /// ```
    /// use rotkit::RotationMatrix;
    /// let rows: [[f64; 3]; 3] = [[0.9553, -0.2955, 0.0], [0.2955, 0.9553, 0.0], [0.0, 0.0, 1.0]];
    /// let r = RotationMatrix::from_rows_nearest(rows)?;
    /// assert!((r.angle() - 0.3).abs() < 1e-4);
    /// assert!(RotationMatrix::from_rows_nearest([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]).is_err());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_rows_nearest(rows: [[T; 3]; 3]) -> Result<Self> {
        Self::from_matrix_nearest(Matrix3::from_rows(rows))
    }

    /// From a general matrix, accepted when the largest entry of `|M^T M - I|` is at most
    /// `tolerance` and `det M > 0`; returns the nearest rotation to `M`.
    ///
    /// ```
    /// use rotkit::{Matrix3, RotationMatrix};
    /// let m = Matrix3::from_rows([[1.0, 1e-4, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    /// assert!(RotationMatrix::from_matrix(m, 1e-6).is_err());
    /// assert!(RotationMatrix::from_matrix(m, 1e-3).is_ok());
    /// ```
    pub fn from_matrix(m: Matrix3<T>, tolerance: T) -> Result<Self> {
        check_orthonormal(m, tolerance)?;
        crate::uses::nearest::nearest_rotation(m)
    }

    /// The nearest rotation (in the Frobenius norm: the orthogonal polar factor) to any matrix
    /// with positive determinant. Errors for non-finite, singular or reflecting matrices.
    ///
    /// See [`crate::uses::nearest::nearest_rotation`] for the method.
    ///
    /// ```
    /// use rotkit::{Matrix3, RotationMatrix};
    /// let m = Matrix3::from_rows([[2.0, 0.1, 0.0], [0.0, 1.0, 0.3], [0.0, 0.0, 0.5]]);
    /// let r = RotationMatrix::from_matrix_nearest(m)?;
    /// assert!(r.orthonormality_defect() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_matrix_nearest(m: Matrix3<T>) -> Result<Self> {
        crate::uses::nearest::nearest_rotation(m)
    }

    /// From rows the caller knows to be a rotation; no check, no projection (for hot paths).
    ///
    /// ```
    /// let r = rotkit::RotationMatrix::from_rows_unchecked([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    /// assert_eq!(r, rotkit::RotationMatrix::identity());
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_rows_unchecked(rows: [[T; 3]; 3]) -> Self {
        Self(Matrix3::from_rows(rows))
    }

    /// From columns the caller knows to be a rotation; no check, no projection.
    ///
    /// ```
    /// let r = rotkit::RotationMatrix::from_cols_unchecked([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    /// assert_eq!(r, rotkit::RotationMatrix::identity());
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_cols_unchecked(cols: [[T; 3]; 3]) -> Self {
        Self(Matrix3::from_cols(cols))
    }

    /// Wraps a general matrix the caller knows to be a rotation; no check.
    ///
    /// ```
    /// let r = rotkit::RotationMatrix::from_matrix_unchecked(rotkit::Matrix3::<f64>::IDENTITY);
    /// assert_eq!(r, rotkit::RotationMatrix::identity());
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_matrix_unchecked(m: Matrix3<T>) -> Self {
        Self(m)
    }

    /// The rows.
    ///
    /// ```
    /// assert_eq!(rotkit::RotationMatrix::<f64>::identity().to_rows()[2], [0.0, 0.0, 1.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_rows(self) -> [[T; 3]; 3] {
        self.0.to_rows()
    }

    /// The columns: the images of the x, y and z axes.
    ///
    /// ```
    /// assert_eq!(rotkit::RotationMatrix::<f64>::identity().to_cols()[0], [1.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_cols(self) -> [[T; 3]; 3] {
        self.0.to_cols()
    }

    /// The matrix as a general [`Matrix3`].
    ///
    /// ```
    /// assert_eq!(rotkit::RotationMatrix::<f64>::identity().matrix(), rotkit::Matrix3::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub const fn matrix(self) -> Matrix3<T> {
        self.0
    }

    /// The entry in row `i`, column `j` (0-based); panics out of range.
    ///
    /// ```
    /// assert_eq!(rotkit::RotationMatrix::<f64>::identity().get(1, 1), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn get(self, i: usize, j: usize) -> T {
        self.0.get(i, j)
    }

    #[doc(alias = "inv")]
    /// The inverse: the transpose (`^B_A R^-1 = ^A_B R = ^B_A R^T`).
    ///
    /// ```
    /// let r = rotkit::RotationMatrix::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])?;
    /// assert_eq!(r.inverse().to_rows(), r.matrix().transpose().to_rows());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Self {
        Self(self.0.transpose())
    }

    #[doc(alias("transform_point", "transform_vector"))]
    /// Rotates a point: `R x` (9 multiply-adds).
    ///
    /// ```
    /// use rotkit::{RotationMatrix, Vector3};
    /// let r = RotationMatrix::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])?;
    /// assert_eq!(r.rotate(Vector3::X), Vector3::Y);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn rotate(self, p: Vector3<T>) -> Vector3<T> {
        self.0 * p
    }

    /// Rotates every point of a slice in place; the loop vectorises.
    ///
    /// ```
    /// use rotkit::{RotationMatrix, Vector3};
    /// let r = RotationMatrix::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])?;
    /// let mut pts = vec![Vector3::X; 4];
    /// r.rotate_slice(&mut pts);
    /// assert!(pts.iter().all(|p| *p == Vector3::Y));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn rotate_slice(self, points: &mut [Vector3<T>]) {
        let m = self.0;
        for p in points.iter_mut() {
            *p = m * *p;
        }
    }

    /// Rotates `src` into `dst` (equal lengths; an error otherwise).
    ///
    /// ```
    /// use rotkit::{RotationMatrix, Vector3};
    /// let r = RotationMatrix::<f64>::identity();
    /// let mut out = [Vector3::ZERO; 2];
    /// r.rotate_into(&[Vector3::X, Vector3::Y], &mut out)?;
    /// assert_eq!(out[1], Vector3::Y);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn rotate_into(self, src: &[Vector3<T>], dst: &mut [Vector3<T>]) -> Result<()> {
        if src.len() != dst.len() {
            return Err(Error::WrongLength {
                what: "output slice",
                expected: src.len(),
                got: dst.len(),
            });
        }
        let m = self.0;
        for (d, s) in dst.iter_mut().zip(src) {
            *d = m * *s;
        }
        Ok(())
    }

    /// `self` first, then `next`, with `next` expressed in the **fixed (space) frame**: the
    /// lecture's `{R1; R2} = R2 R1`. For a step measured in the body frame, see
    /// [`then_local`](Self::then_local).
    ///
    /// ```
    /// use rotkit::RotationMatrix;
    /// let a = RotationMatrix::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])?;
    /// let b = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])?;
    /// assert_eq!(a.then(b), b * a);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn then(self, next: Self) -> Self {
        next * self
    }

    #[doc(alias("then_body", "compose_local"))]
    /// `self` first, then `next`, with `next` expressed in **`self`'s body frame**: `self * next`.
    ///
    /// ```
    /// use rotkit::RotationMatrix;
    /// let a = RotationMatrix::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])?;
    /// let b = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])?;
    /// assert_eq!(a.then_local(b), a * b);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn then_local(self, next: Self) -> Self {
        self * next
    }

    /// The coordinate transform of a rotation (the lecture's `^A R = ^A_B R ^B R ^B_A R`): with
    /// `self = ^B R`, a rotation written in frame B, and `a_b = ^A_B R`, the same rotation
    /// written in frame A.
    ///
    /// ```
    /// use rotkit::{RotationMatrix, Vector3};
    /// let b_a = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])?;
    /// // Quarter turn about B's z axis, written in A: a quarter turn about A's y axis.
    /// let quarter_z = RotationMatrix::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])?;
    /// let in_a = quarter_z.in_frame(b_a.inverse());
    /// assert_eq!(in_a * Vector3::Z, Vector3::X);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn in_frame(self, a_b: Self) -> Self {
        a_b * self * a_b.inverse()
    }

    /// The largest entry of `|R^T R - I|`: how far from orthonormal this matrix is.
    ///
    /// ```
    /// assert_eq!(rotkit::RotationMatrix::<f64>::identity().orthonormality_defect(), 0.0);
    /// ```
    #[must_use]
    pub fn orthonormality_defect(self) -> T {
        orthonormality(&self.0).0
    }

    #[doc(alias = "normalize")]
    /// The nearest rotation again, for a matrix that drifted from orthonormal through many
    /// unchecked operations (products, `_unchecked` data): afterwards the
    /// [defect](Self::orthonormality_defect) is at most 4 eps. A matrix already within 4 eps is
    /// returned unchanged, bit for bit.
    ///
    /// One or two Newton-Schulz steps, `X <- X (3 I - X^T X) / 2`, written `X - X E / 2` with
    /// `E = X^T X - I` (Bjorck and Bowie, "An iterative algorithm for computing the best
    /// estimate of an orthogonal matrix", SIAM J. Numer. Anal. 8, 1971; Higham, "Functions of
    /// Matrices", 2008, ch. 8): each step squares the defect (`E' = -3/4 E^2 + E^3 / 4`) and
    /// converges to the polar factor, the nearest rotation; 27 multiply-adds for `E` and 27 for
    /// the step. A defect beyond `1/4`, or one two steps do not remove, goes to Higham's scaled
    /// Newton iteration ([`from_matrix_nearest`](Self::from_matrix_nearest)). A matrix that is
    /// no drifted rotation (singular, a reflection, not finite) is returned as it is.
    ///
    /// ```
    /// use rotkit::{RotationMatrix, UnitQuaternion, UnitVector3};
    /// let step = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 0.01_f32).to_rotation_matrix();
    /// let mut r = RotationMatrix::identity();
    /// for _ in 0..10_000 {
    ///     r = r * step; // unchecked products: the columns drift
    /// }
    /// assert!(r.orthonormality_defect() > 4.0 * f32::EPSILON);
    /// let r = r.renormalize();
    /// assert!(r.orthonormality_defect() <= 4.0 * f32::EPSILON);
    /// assert_eq!(r.renormalize(), r); // a no-op once orthonormal
    /// ```
    #[must_use]
    pub fn renormalize(self) -> Self {
        // Entries of X^T X are dot products of three, rounded by up to about 2 eps: within
        // 4 eps the matrix is as orthonormal as it can be checked.
        let tol = T::from_f64(4.0) * T::EPSILON;
        let mut x = self.0;
        for step in 0..=2 {
            let e = x.transpose() * x - Matrix3::IDENTITY;
            let defect = e.max_abs();
            if defect <= tol {
                return Self(x);
            }
            // Newton-Schulz converges for |E| < 1 but slowly far off: from 1e-2 two steps
            // reach 1e-4 and 1e-8; beyond 1/4 (or after two steps) Higham's iteration.
            if step == 2 || !defect.is_finite() || defect > T::from_f64(0.25) {
                break;
            }
            x = x - (x * e).scale(T::HALF);
        }
        crate::uses::nearest::nearest_rotation(x).unwrap_or(self)
    }

    /// The quaternion (Shepperd's method); see [`UnitQuaternion::from_rotation_matrix`].
    ///
    /// ```
    /// let q = rotkit::RotationMatrix::<f64>::identity().to_quaternion();
    /// assert_eq!(q.to_wxyz(), [1.0, 0.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_quaternion(self) -> UnitQuaternion<T> {
        UnitQuaternion::from_rotation_matrix(self)
    }

    #[doc(alias = "magnitude")]
    /// The rotation angle in `[0, pi]`, through the quaternion (never `acos((tr - 1) / 2)`,
    /// which loses half the digits near 0 and pi).
    ///
    /// ```
    /// let r = rotkit::RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])?;
    /// assert_eq!(r.angle(), std::f64::consts::PI);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn angle(self) -> T {
        self.to_quaternion().angle()
    }

    /// Converts to another scalar type (re-projected to the nearest rotation if rounding breaks
    /// the invariant noticeably).
    ///
    /// ```
    /// let r: rotkit::RotationMatrix<f32> = rotkit::RotationMatrix::<f64>::identity().cast();
    /// assert_eq!(r.get(0, 0), 1.0f32);
    /// ```
    #[must_use]
    pub fn cast<U: Real>(self) -> RotationMatrix<U> {
        let m = self.0.cast::<U>();
        crate::uses::nearest::nearest_rotation(m).unwrap_or(RotationMatrix(m))
    }
}

// (largest |R^T R - I| entry, the constraint it belongs to).
fn orthonormality<T: Real>(m: &Matrix3<T>) -> (T, Constraint) {
    let mut worst = (
        T::ZERO,
        Constraint::UnitColumn {
            column: 1,
            norm: 1.0,
        },
    );
    for i in 0..3 {
        for j in i..3 {
            let d = m.col(i).dot(m.col(j));
            let dev = if i == j { (d - T::ONE).abs() } else { d.abs() };
            if dev > worst.0 || (i == 0 && j == 0) {
                let c = if i == j {
                    Constraint::UnitColumn {
                        column: i + 1,
                        norm: d.sqrt().to_f64(),
                    }
                } else {
                    Constraint::Orthogonal {
                        first: i + 1,
                        second: j + 1,
                        dot: d.to_f64(),
                    }
                };
                worst = (dev, c);
            }
        }
    }
    worst
}

/// Whether a deviation is within a tolerance, NaN-safe: a NaN tolerance is an error (no
/// comparison with it means anything), a NaN deviation is never within. The one check of every
/// matrix constructor with a tolerance (spatial and planar).
pub(crate) fn within_tolerance<T: Real>(deviation: T, tolerance: T) -> Result<bool> {
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let nan = !(tolerance >= T::ZERO || tolerance < T::ZERO);
    if nan {
        return Err(Error::NotFinite { what: "tolerance" });
    }
    Ok(deviation <= tolerance)
}

/// Checks the invariant of a rotation matrix: finite, `det > 0`, largest entry of
/// `|M^T M - I|` at most `tolerance` (a NaN tolerance is [`Error::NotFinite`]). Used by the
/// constructors; public for validation of data.
///
/// ```
/// use rotkit::{spatial::matrix::check_orthonormal, Matrix3};
/// assert!(check_orthonormal(Matrix3::<f64>::IDENTITY, 1e-12).is_ok());
/// assert!(check_orthonormal(Matrix3::<f64>::IDENTITY.scale(1.1), 1e-12).is_err());
/// ```
pub fn check_orthonormal<T: Real>(m: Matrix3<T>, tolerance: T) -> Result<()> {
    if !m.is_finite() {
        return Err(Error::NotFinite { what: "matrix" });
    }
    let det = m.determinant();
    if det < T::ZERO {
        return Err(Error::Reflection {
            determinant: det.to_f64(),
        });
    }
    let (dev, constraint) = orthonormality(&m);
    if !within_tolerance(dev, tolerance)? || det == T::ZERO {
        return Err(Error::NotOrthonormal {
            deviation: dev.to_f64(),
            tolerance: tolerance.to_f64(),
            constraint,
            determinant: det.to_f64(),
        });
    }
    Ok(())
}

impl<T: Real> Mul for RotationMatrix<T> {
    type Output = Self;
    /// `b * a` applies `a` first (27 multiply-adds).
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        Self(self.0 * rhs.0)
    }
}

impl<T: Real> MulAssign for RotationMatrix<T> {
    #[inline]
    fn mul_assign(&mut self, rhs: Self) {
        *self = *self * rhs;
    }
}

impl<T: Real> Mul<Vector3<T>> for RotationMatrix<T> {
    type Output = Vector3<T>;
    #[inline]
    fn mul(self, p: Vector3<T>) -> Vector3<T> {
        self.0 * p
    }
}

impl<T: Real> TryFrom<Matrix3<T>> for RotationMatrix<T> {
    type Error = Error;
    /// Checked with the default tolerance and projected, as [`RotationMatrix::from_rows`].
    fn try_from(m: Matrix3<T>) -> Result<Self> {
        Self::from_matrix(m, default_orthonormality_tolerance())
    }
}

impl<T: Real> From<RotationMatrix<T>> for Matrix3<T> {
    #[inline]
    fn from(r: RotationMatrix<T>) -> Self {
        r.0
    }
}
