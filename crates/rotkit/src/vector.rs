//! [`Vector3`], [`UnitVector3`] and the cross-product matrix (hat and vee).

use crate::{Error, Matrix3, Real, Result};
use core::ops::{Add, AddAssign, Div, Index, Mul, Neg, Sub, SubAssign};

/// A 3-vector: a point's coordinates, a free vector, an angular velocity.
///
/// ```
/// use rotkit::Vector3;
/// let a = Vector3::new(1.0, 0.0, 0.0);
/// let b = Vector3::new(0.0, 1.0, 0.0);
/// assert_eq!(a.cross(b), Vector3::new(0.0, 0.0, 1.0));
/// assert_eq!((a + b).dot(a), 1.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[repr(C)]
pub struct Vector3<T = f64> {
    /// First coordinate.
    pub x: T,
    /// Second coordinate.
    pub y: T,
    /// Third coordinate.
    pub z: T,
}

impl<T: Real> Vector3<T> {
    /// The zero vector.
    pub const ZERO: Self = Self {
        x: T::ZERO,
        y: T::ZERO,
        z: T::ZERO,
    };
    /// The first coordinate axis.
    pub const X: Self = Self {
        x: T::ONE,
        y: T::ZERO,
        z: T::ZERO,
    };
    /// The second coordinate axis.
    pub const Y: Self = Self {
        x: T::ZERO,
        y: T::ONE,
        z: T::ZERO,
    };
    /// The third coordinate axis.
    pub const Z: Self = Self {
        x: T::ZERO,
        y: T::ZERO,
        z: T::ONE,
    };

    /// A vector from its coordinates.
    ///
    /// ```
    /// let v = rotkit::Vector3::new(1.0, 2.0, 3.0);
    /// assert_eq!(v.y, 2.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(x: T, y: T, z: T) -> Self {
        Self { x, y, z }
    }

    /// A vector from `[x, y, z]`.
    ///
    /// ```
    /// assert_eq!(rotkit::Vector3::from_array([1.0, 2.0, 3.0]).z, 3.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_array(a: [T; 3]) -> Self {
        Self {
            x: a[0],
            y: a[1],
            z: a[2],
        }
    }

    /// `[x, y, z]`.
    ///
    /// ```
    /// assert_eq!(rotkit::Vector3::new(1.0, 2.0, 3.0).to_array(), [1.0, 2.0, 3.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_array(self) -> [T; 3] {
        [self.x, self.y, self.z]
    }

    /// A vector from the first three elements of a slice; an error for any other length.
    ///
    /// ```
    /// use rotkit::Vector3;
    /// assert!(Vector3::try_from_slice(&[1.0, 2.0, 3.0]).is_ok());
    /// assert!(Vector3::<f64>::try_from_slice(&[1.0, 2.0]).is_err());
    /// ```
    pub fn try_from_slice(s: &[T]) -> Result<Self> {
        match *s {
            [x, y, z] => Ok(Self { x, y, z }),
            _ => Err(Error::WrongLength {
                what: "vector",
                expected: 3,
                got: s.len(),
            }),
        }
    }

    /// Dot product.
    ///
    /// ```
    /// use rotkit::Vector3;
    /// assert_eq!(Vector3::new(1.0, 2.0, 3.0).dot(Vector3::new(4.0, 5.0, 6.0)), 32.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Cross product `self x o`.
    ///
    /// ```
    /// use rotkit::Vector3;
    /// assert_eq!(Vector3::<f64>::Y.cross(Vector3::Z), Vector3::X);
    /// ```
    #[inline]
    #[must_use]
    pub fn cross(self, o: Self) -> Self {
        Self {
            x: self.y * o.z - self.z * o.y,
            y: self.z * o.x - self.x * o.z,
            z: self.x * o.y - self.y * o.x,
        }
    }

    /// Squared length.
    ///
    /// ```
    /// assert_eq!(rotkit::Vector3::new(1.0, 2.0, 2.0).norm_squared(), 9.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn norm_squared(self) -> T {
        self.dot(self)
    }

    /// Length, without overflow or underflow for any finite vector.
    ///
    /// ```
    /// use rotkit::Vector3;
    /// assert_eq!(Vector3::new(1.0, 2.0, 2.0).norm(), 3.0);
    /// assert!((Vector3::new(3e200_f64, 4e200, 0.0).norm() / 5e200 - 1.0).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn norm(self) -> T {
        let s = self.norm_squared();
        if s.is_finite() && s >= T::MIN_POSITIVE {
            s.sqrt()
        } else {
            self.norm_scaled()
        }
    }

    /// `|v|^2` as an unevaluated sum `hi + lo`, exact to about `eps^2` relative: Dekker's exact
    /// products with Veltkamp's splitting and Knuth's two-sum (T. J. Dekker, "A floating-point
    /// technique for extending the available precision", Numer. Math. 18, 1971). No `mul_add`,
    /// which is a slow libm call without the `fma` target feature. `None` where the squares or
    /// their error terms would over- or underflow.
    #[inline]
    pub(crate) fn norm_squared_dd(self) -> Option<(T, T)> {
        let (px, ex) = two_square(self.x);
        let (py, ey) = two_square(self.y);
        let (pz, ez) = two_square(self.z);
        let (s1, e1) = two_sum(px, py);
        let (s, e2) = two_sum(s1, pz);
        let tiny = T::MIN_POSITIVE / (T::EPSILON * T::EPSILON);
        if !(s < T::MAX * T::EPSILON && s > tiny) {
            return None;
        }
        Some((s, e1 + e2 + ex + ey + ez))
    }

    /// `|v|` as `hi + lo`: `hi` the length rounded to nearest (or within a hair of it), `lo` its
    /// rounding error, together exact to about `eps^2`; `(norm, 0)` at extreme scales.
    #[inline]
    pub(crate) fn norm_dd(self) -> (T, T) {
        let Some((s, s_lo)) = self.norm_squared_dd() else {
            return (self.norm(), T::ZERO);
        };
        // One Newton step on the square root with an exact residual.
        let t = s.sqrt();
        let (tt, et) = two_square(t);
        let r = ((s - tt) - et) + s_lo;
        let lo = r / (t + t);
        let hi = t + lo;
        (hi, lo - (hi - t))
    }

    // Rescaled so the squares neither overflow nor underflow.
    #[cold]
    fn norm_scaled(self) -> T {
        let m = self.max_abs();
        if m == T::ZERO || !m.is_finite() {
            return m;
        }
        let p = m.pow2_recip();
        (self * p).norm_squared().sqrt() / p
    }

    /// The largest absolute coordinate.
    ///
    /// ```
    /// assert_eq!(rotkit::Vector3::new(1.0, -5.0, 2.0).max_abs(), 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn max_abs(self) -> T {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// True when every coordinate is finite.
    ///
    /// ```
    /// assert!(!rotkit::Vector3::new(1.0, f64::NAN, 0.0).is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// The unit vector in this direction; an error for a zero or non-finite vector.
    ///
    /// ```
    /// use rotkit::Vector3;
    /// let n = Vector3::new(0.0, 3.0, 4.0).normalize().unwrap();
    /// assert_eq!(n.into_inner(), Vector3::new(0.0, 0.6, 0.8));
    /// ```
    #[inline]
    pub fn normalize(self) -> Result<UnitVector3<T>> {
        UnitVector3::from_vector(self)
    }

    /// The cross-product matrix `N` of the lecture ("hat"): `N x = self x x`.
    ///
    /// `N = [[0, -n3, n2], [n3, 0, -n1], [-n2, n1, 0]]`.
    ///
    /// ```
    /// use rotkit::Vector3;
    /// let n = Vector3::new(1.0, 2.0, 3.0);
    /// let x = Vector3::new(-1.0, 0.5, 2.0);
    /// assert_eq!(n.hat() * x, n.cross(x));
    /// assert_eq!(n.hat().vee(), n);
    /// ```
    #[must_use]
    pub fn hat(self) -> Matrix3<T> {
        let z = T::ZERO;
        Matrix3::from_rows([
            [z, -self.z, self.y],
            [self.z, z, -self.x],
            [-self.y, self.x, z],
        ])
    }

    /// The lecture's decomposition of a point about an axis: `(x_par, x_perp)` with
    /// `x_par = n (n . x)` and `x_perp = -n x (n x x)`, so `x = x_par + x_perp`.
    ///
    /// ```
    /// use rotkit::{UnitVector3, Vector3};
    /// let (par, perp) = Vector3::new(1.0, 2.0, 3.0).decompose(UnitVector3::z_axis());
    /// assert_eq!(par, Vector3::new(0.0, 0.0, 3.0));
    /// assert_eq!(perp, Vector3::new(1.0, 2.0, 0.0));
    /// ```
    #[must_use]
    pub fn decompose(self, axis: UnitVector3<T>) -> (Self, Self) {
        let n = axis.into_inner();
        let par = n * n.dot(self);
        let perp = -n.cross(n.cross(self));
        (par, perp)
    }

    /// Converts every coordinate to another scalar type (rounding to nearest).
    ///
    /// ```
    /// let v: rotkit::Vector3<f32> = rotkit::Vector3::new(1.0, 2.0, 3.0).cast();
    /// assert_eq!(v.x, 1.0f32);
    /// ```
    #[must_use]
    pub fn cast<U: Real>(self) -> Vector3<U> {
        Vector3::new(
            U::from_f64(self.x.to_f64()),
            U::from_f64(self.y.to_f64()),
            U::from_f64(self.z.to_f64()),
        )
    }
}

// `a^2` exactly as `p + e` (Dekker; Veltkamp's split into halves of the mantissa).
#[inline]
fn two_square<T: Real>(a: T) -> (T, T) {
    // 2^27 + 1 for f64, 2^12 + 1 for f32.
    let split = if T::EPSILON < T::from_f64(1e-10) {
        T::from_f64(134_217_729.0)
    } else {
        T::from_f64(4097.0)
    };
    let p = a * a;
    let c = split * a;
    let hi = c - (c - a);
    let lo = a - hi;
    (p, ((hi * hi - p) + T::TWO * hi * lo) + lo * lo)
}

// `a b` exactly as `p + e` (Dekker's product with Veltkamp's split; no `mul_add`, which is a
// slow libm call without the `fma` target feature).
#[inline]
pub(crate) fn two_prod<T: Real>(a: T, b: T) -> (T, T) {
    let split = if T::EPSILON < T::from_f64(1e-10) {
        T::from_f64(134_217_729.0)
    } else {
        T::from_f64(4097.0)
    };
    let p = a * b;
    let (ca, cb) = (split * a, split * b);
    let (ah, bh) = (ca - (ca - a), cb - (cb - b));
    let (al, bl) = (a - ah, b - bh);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// `sum a_i b_i` as an unevaluated `hi + lo`, as accurate as if computed in twice the working
/// precision: Ogita, Rump and Oishi's Dot2 ("Accurate sum and dot product", SIAM J. Sci.
/// Comput. 26, 2005). For operands of moderate size (the products must not overflow).
#[inline]
pub(crate) fn dot2<T: Real, const N: usize>(a: [T; N], b: [T; N]) -> (T, T) {
    let (mut s, mut c) = two_prod(a[0], b[0]);
    for i in 1..N {
        let (p, e) = two_prod(a[i], b[i]);
        let (t, f) = two_sum(s, p);
        s = t;
        c += e + f;
    }
    let (hi, lo) = two_sum(s, c);
    (hi, lo)
}

// `a + b` exactly as `s + e` (Knuth's two-sum).
#[inline]
pub(crate) fn two_sum<T: Real>(a: T, b: T) -> (T, T) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

impl<T: Real> Add for Vector3<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}
impl<T: Real> AddAssign for Vector3<T> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl<T: Real> Sub for Vector3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}
impl<T: Real> SubAssign for Vector3<T> {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}
impl<T: Real> Neg for Vector3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}
impl<T: Real> Mul<T> for Vector3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}
// Scalar on the left, `2.0 * v`, as on the right (one impl per scalar type: a generic
// `impl<T> Mul<Vector3<T>> for T` is not allowed for a foreign `T`).
macro_rules! scalar_left_vector3 {
    ($($t:ty),*) => {$(
        impl Mul<Vector3<$t>> for $t {
            type Output = Vector3<$t>;
            #[inline]
            fn mul(self, v: Vector3<$t>) -> Vector3<$t> {
                v * self
            }
        }
    )*};
}
scalar_left_vector3!(f32, f64);

impl<T: Real> Div<T> for Vector3<T> {
    type Output = Self;
    #[inline]
    fn div(self, s: T) -> Self {
        Self::new(self.x / s, self.y / s, self.z / s)
    }
}
impl<T> Index<usize> for Vector3<T> {
    type Output = T;
    /// Coordinate `i` (0-based); panics for `i > 2`, as slices do.
    #[inline]
    fn index(&self, i: usize) -> &T {
        match i {
            0 => &self.x,
            1 => &self.y,
            2 => &self.z,
            _ => panic!("Vector3 index {i} out of range 0..3"),
        }
    }
}
impl<T: Real> From<[T; 3]> for Vector3<T> {
    #[inline]
    fn from(a: [T; 3]) -> Self {
        Self::from_array(a)
    }
}
impl<T: Real> From<Vector3<T>> for [T; 3] {
    #[inline]
    fn from(v: Vector3<T>) -> Self {
        v.to_array()
    }
}

/// A vector of unit length: a rotation axis, a direction.
///
/// The invariant `|n| = 1` (to rounding) is established at construction: [`UnitVector3::new`]
/// normalises any non-zero finite vector and rejects the rest.
///
/// ```
/// use rotkit::{Error, UnitVector3};
/// let n = UnitVector3::new(0.0, 0.0, 2.0).unwrap();
/// assert_eq!(n.z(), 1.0);
/// assert_eq!(UnitVector3::new(f64::NAN, 0.0, 1.0), Err(Error::NotFinite { what: "axis" }));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct UnitVector3<T = f64>(Vector3<T>);

impl<T: Real> UnitVector3<T> {
    /// Normalises `(x, y, z)`; an error if it is zero or not finite.
    ///
    /// ```
    /// let n = rotkit::UnitVector3::new(3.0, 0.0, 4.0).unwrap();
    /// assert_eq!((n.x(), n.z()), (0.6, 0.8));
    /// ```
    pub fn new(x: T, y: T, z: T) -> Result<Self> {
        Self::from_vector(Vector3::new(x, y, z))
    }

    /// Normalises a vector; an error if it is zero or not finite.
    ///
    /// ```
    /// use rotkit::{UnitVector3, Vector3};
    /// assert!(UnitVector3::from_vector(Vector3::new(1e-300, 0.0, 0.0)).is_ok());
    /// ```
    #[inline]
    pub fn from_vector(v: Vector3<T>) -> Result<Self> {
        if !v.is_finite() {
            return Err(Error::NotFinite { what: "axis" });
        }
        let s = v.norm_squared();
        if s.is_finite() && s >= T::MIN_POSITIVE {
            return Ok(if s == T::ONE {
                Self(v)
            } else {
                Self(v / s.sqrt())
            });
        }
        // Squares overflow or underflow: rescale first.
        let m = v.max_abs();
        if m == T::ZERO {
            return Err(Error::ZeroNorm { what: "axis" });
        }
        let v = v * m.pow2_recip();
        Ok(Self(v / v.norm()))
    }

    /// Wraps a vector the caller knows to be of unit length; no check (for hot paths).
    ///
    /// ```
    /// let n = rotkit::UnitVector3::new_unchecked(rotkit::Vector3::new(0.0, 1.0, 0.0));
    /// assert_eq!(n.y(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new_unchecked(v: Vector3<T>) -> Self {
        Self(v)
    }

    /// The x axis.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitVector3::<f64>::x_axis().x(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn x_axis() -> Self {
        Self(Vector3::X)
    }
    /// The y axis.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitVector3::<f64>::y_axis().y(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn y_axis() -> Self {
        Self(Vector3::Y)
    }
    /// The z axis.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitVector3::<f64>::z_axis().z(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn z_axis() -> Self {
        Self(Vector3::Z)
    }

    /// The vector itself.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitVector3::<f64>::z_axis().into_inner(), rotkit::Vector3::Z);
    /// ```
    #[inline]
    #[must_use]
    pub const fn into_inner(self) -> Vector3<T> {
        self.0
    }
    /// First coordinate.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitVector3::<f64>::x_axis().x(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn x(self) -> T {
        self.0.x
    }
    /// Second coordinate.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitVector3::<f64>::x_axis().y(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn y(self) -> T {
        self.0.y
    }
    /// Third coordinate.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitVector3::<f64>::x_axis().z(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn z(self) -> T {
        self.0.z
    }
    /// `[x, y, z]`.
    ///
    /// ```
    /// assert_eq!(rotkit::UnitVector3::<f64>::y_axis().to_array(), [0.0, 1.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_array(self) -> [T; 3] {
        self.0.to_array()
    }
}

impl<T: Real> Neg for UnitVector3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self(-self.0)
    }
}

impl<T: Real> TryFrom<Vector3<T>> for UnitVector3<T> {
    type Error = Error;
    fn try_from(v: Vector3<T>) -> Result<Self> {
        Self::from_vector(v)
    }
}

impl<T: Real> From<UnitVector3<T>> for Vector3<T> {
    #[inline]
    fn from(n: UnitVector3<T>) -> Self {
        n.0
    }
}
