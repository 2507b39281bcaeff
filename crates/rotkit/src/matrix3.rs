//! [`Matrix3`]: a general 3x3 matrix (cross-product matrices, measured matrices, Jacobians).

use crate::{Real, Vector3};
use core::ops::{Add, Mul, Neg, Sub};

/// A general 3x3 matrix, stored by columns (as glam and nalgebra do).
///
/// Rotation matrices are a separate type, [`crate::RotationMatrix`], that keeps the orthonormality
/// invariant; this one has none.
///
/// ```
/// use rotkit::{Matrix3, Vector3};
/// let m = Matrix3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 10.0]]);
/// assert_eq!(m * Vector3::X, Vector3::new(1.0, 4.0, 7.0));
/// assert_eq!(m.determinant(), -3.0);
/// ```
#[derive(Clone, Copy, PartialEq)]
#[repr(C)]
pub struct Matrix3<T = f64> {
    cols: [Vector3<T>; 3],
}

impl<T: Real> Default for Matrix3<T> {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> Matrix3<T> {
    /// The identity matrix.
    pub const IDENTITY: Self = Self {
        cols: [Vector3::X, Vector3::Y, Vector3::Z],
    };
    /// The zero matrix.
    pub const ZERO: Self = Self {
        cols: [Vector3::ZERO; 3],
    };

    /// A matrix from its rows: `rows[i][j]` is the entry in row `i`, column `j`.
    ///
    /// ```
    /// let m = rotkit::Matrix3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    /// assert_eq!(m.get(0, 2), 3.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_rows(r: [[T; 3]; 3]) -> Self {
        Self {
            cols: [
                Vector3::new(r[0][0], r[1][0], r[2][0]),
                Vector3::new(r[0][1], r[1][1], r[2][1]),
                Vector3::new(r[0][2], r[1][2], r[2][2]),
            ],
        }
    }

    /// A matrix from its columns: `cols[j][i]` is the entry in row `i`, column `j`.
    ///
    /// ```
    /// let m = rotkit::Matrix3::from_cols([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    /// assert_eq!(m.get(2, 0), 3.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_cols(c: [[T; 3]; 3]) -> Self {
        Self {
            cols: [
                Vector3::from_array(c[0]),
                Vector3::from_array(c[1]),
                Vector3::from_array(c[2]),
            ],
        }
    }

    /// A matrix from three column vectors.
    ///
    /// ```
    /// use rotkit::{Matrix3, Vector3};
    /// assert_eq!(Matrix3::<f64>::from_col_vectors(Vector3::X, Vector3::Y, Vector3::Z), Matrix3::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_col_vectors(c0: Vector3<T>, c1: Vector3<T>, c2: Vector3<T>) -> Self {
        Self { cols: [c0, c1, c2] }
    }

    /// The rows, `[[r11, r12, r13], [r21, ..], [r31, ..]]`.
    ///
    /// ```
    /// let r = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]];
    /// assert_eq!(rotkit::Matrix3::from_rows(r).to_rows(), r);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_rows(self) -> [[T; 3]; 3] {
        let [a, b, c] = self.cols;
        [[a.x, b.x, c.x], [a.y, b.y, c.y], [a.z, b.z, c.z]]
    }

    /// The columns, each as an array.
    ///
    /// ```
    /// let c = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]];
    /// assert_eq!(rotkit::Matrix3::from_cols(c).to_cols(), c);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_cols(self) -> [[T; 3]; 3] {
        [
            self.cols[0].to_array(),
            self.cols[1].to_array(),
            self.cols[2].to_array(),
        ]
    }

    /// Column `j` (0-based) as a vector; panics for `j > 2`.
    ///
    /// ```
    /// assert_eq!(rotkit::Matrix3::<f64>::IDENTITY.col(1), rotkit::Vector3::Y);
    /// ```
    #[inline]
    #[must_use]
    pub fn col(self, j: usize) -> Vector3<T> {
        self.cols[j]
    }

    /// Row `i` (0-based) as a vector; panics for `i > 2`.
    ///
    /// ```
    /// assert_eq!(rotkit::Matrix3::<f64>::IDENTITY.row(2), rotkit::Vector3::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn row(self, i: usize) -> Vector3<T> {
        Vector3::new(self.cols[0][i], self.cols[1][i], self.cols[2][i])
    }

    /// Entry in row `i`, column `j` (0-based); panics out of range.
    ///
    /// ```
    /// let m = rotkit::Matrix3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    /// assert_eq!(m.get(1, 2), 6.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn get(self, i: usize, j: usize) -> T {
        self.cols[j][i]
    }

    /// The transpose.
    ///
    /// ```
    /// let m = rotkit::Matrix3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    /// assert_eq!(m.transpose().get(0, 1), 4.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn transpose(self) -> Self {
        Self::from_cols(self.to_rows())
    }

    /// The determinant, `c1 . (c2 x c3)`.
    ///
    /// ```
    /// assert_eq!(rotkit::Matrix3::<f64>::IDENTITY.determinant(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn determinant(self) -> T {
        self.cols[0].dot(self.cols[1].cross(self.cols[2]))
    }

    /// The cofactor matrix, `det(M) M^-T`, whose columns are `c2 x c3`, `c3 x c1`, `c1 x c2`.
    ///
    /// ```
    /// use rotkit::Matrix3;
    /// let m = Matrix3::from_rows([[2.0, 0.0, 0.0], [0.0, 3.0, 0.0], [0.0, 0.0, 4.0]]);
    /// assert_eq!(m.cofactor(), Matrix3::from_rows([[12.0, 0.0, 0.0], [0.0, 8.0, 0.0], [0.0, 0.0, 6.0]]));
    /// ```
    #[inline]
    #[must_use]
    pub fn cofactor(self) -> Self {
        let [a, b, c] = self.cols;
        Self {
            cols: [b.cross(c), c.cross(a), a.cross(b)],
        }
    }

    /// The Frobenius norm, `sqrt(sum of squared entries)`.
    ///
    /// ```
    /// assert_eq!(rotkit::Matrix3::<f64>::IDENTITY.frobenius_norm(), 3f64.sqrt());
    /// ```
    #[inline]
    #[must_use]
    pub fn frobenius_norm(self) -> T {
        (self.cols[0].norm_squared() + self.cols[1].norm_squared() + self.cols[2].norm_squared())
            .sqrt()
    }

    /// The largest absolute entry.
    ///
    /// ```
    /// let m = rotkit::Matrix3::from_rows([[1.0, -7.0, 3.0], [4.0, 5.0, 6.0], [0.0, 0.0, 1.0]]);
    /// assert_eq!(m.max_abs(), 7.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn max_abs(self) -> T {
        self.cols[0]
            .max_abs()
            .max(self.cols[1].max_abs())
            .max(self.cols[2].max_abs())
    }

    /// True when every entry is finite.
    ///
    /// ```
    /// assert!(rotkit::Matrix3::<f64>::IDENTITY.is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.cols.iter().all(|c| c.is_finite())
    }

    /// Every entry times `s`.
    ///
    /// ```
    /// assert_eq!(rotkit::Matrix3::<f64>::IDENTITY.scale(2.0).get(1, 1), 2.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn scale(self, s: T) -> Self {
        Self {
            cols: [self.cols[0] * s, self.cols[1] * s, self.cols[2] * s],
        }
    }

    /// The inverse of the "cross-product matrix" map: the vector `n` of a skew matrix `N`
    /// ("vee"), from the antisymmetric part (so a not-quite-skew input gives the nearest one's).
    ///
    /// ```
    /// use rotkit::Vector3;
    /// let n = Vector3::new(0.1, -0.2, 0.3);
    /// assert_eq!(n.hat().vee(), n);
    /// ```
    #[must_use]
    pub fn vee(self) -> Vector3<T> {
        // Halve before subtracting: no overflow for entries up to MAX.
        let d = |a: T, b: T| a * T::HALF - b * T::HALF;
        Vector3::new(
            d(self.get(2, 1), self.get(1, 2)),
            d(self.get(0, 2), self.get(2, 0)),
            d(self.get(1, 0), self.get(0, 1)),
        )
    }

    /// Converts every entry to another scalar type.
    ///
    /// ```
    /// let m: rotkit::Matrix3<f32> = rotkit::Matrix3::<f64>::IDENTITY.cast();
    /// assert_eq!(m.get(0, 0), 1.0f32);
    /// ```
    #[must_use]
    pub fn cast<U: Real>(self) -> Matrix3<U> {
        Matrix3 {
            cols: [
                self.cols[0].cast(),
                self.cols[1].cast(),
                self.cols[2].cast(),
            ],
        }
    }
}

impl<T: Real> Mul<Vector3<T>> for Matrix3<T> {
    type Output = Vector3<T>;
    #[inline]
    fn mul(self, v: Vector3<T>) -> Vector3<T> {
        self.cols[0] * v.x + self.cols[1] * v.y + self.cols[2] * v.z
    }
}

impl<T: Real> Mul for Matrix3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self {
            cols: [self * o.cols[0], self * o.cols[1], self * o.cols[2]],
        }
    }
}

impl<T: Real> Add for Matrix3<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self {
            cols: [
                self.cols[0] + o.cols[0],
                self.cols[1] + o.cols[1],
                self.cols[2] + o.cols[2],
            ],
        }
    }
}

impl<T: Real> Sub for Matrix3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self {
            cols: [
                self.cols[0] - o.cols[0],
                self.cols[1] - o.cols[1],
                self.cols[2] - o.cols[2],
            ],
        }
    }
}

impl<T: Real> Neg for Matrix3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self {
            cols: [-self.cols[0], -self.cols[1], -self.cols[2]],
        }
    }
}
