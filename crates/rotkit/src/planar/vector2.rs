//! [`Vector2`]: planar points and free vectors.

use crate::{Error, Real, Result};
use core::ops::{Add, AddAssign, Div, Index, Mul, Neg, Sub, SubAssign};

/// A 2-vector: a point's coordinates `(x, y)` or a free vector in the plane.
///
/// The type does not say which; the displacement's methods do:
/// [`transform_point`](crate::Displacement2::transform_point) rotates and translates,
/// [`transform_vector`](crate::Displacement2::transform_vector) only rotates.
///
/// ```
/// use rotkit::Vector2;
/// let a = Vector2::new(1.0, 2.0);
/// assert_eq!(a + Vector2::new(3.0, -2.0), Vector2::new(4.0, 0.0));
/// assert_eq!(a.perp(), Vector2::new(-2.0, 1.0)); // a quarter turn
/// assert_eq!(a.perp_dot(Vector2::X), -2.0);      // the planar cross product
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[repr(C)]
pub struct Vector2<T = f64> {
    /// First coordinate.
    pub x: T,
    /// Second coordinate.
    pub y: T,
}

impl<T: Real> Vector2<T> {
    /// The zero vector (the origin).
    pub const ZERO: Self = Self {
        x: T::ZERO,
        y: T::ZERO,
    };
    /// The first coordinate axis.
    pub const X: Self = Self {
        x: T::ONE,
        y: T::ZERO,
    };
    /// The second coordinate axis.
    pub const Y: Self = Self {
        x: T::ZERO,
        y: T::ONE,
    };

    /// A vector from its coordinates.
    ///
    /// ```
    /// assert_eq!(rotkit::Vector2::new(1.0, 2.0).y, 2.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(x: T, y: T) -> Self {
        Self { x, y }
    }

    /// A vector from `[x, y]`.
    ///
    /// ```
    /// assert_eq!(rotkit::Vector2::from_array([1.0, 2.0]).x, 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_array(a: [T; 2]) -> Self {
        Self { x: a[0], y: a[1] }
    }

    /// `[x, y]`.
    ///
    /// ```
    /// assert_eq!(rotkit::Vector2::new(1.0, 2.0).to_array(), [1.0, 2.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_array(self) -> [T; 2] {
        [self.x, self.y]
    }

    /// A vector from a slice of exactly two numbers; an error for any other length.
    ///
    /// ```
    /// use rotkit::Vector2;
    /// assert!(Vector2::try_from_slice(&[1.0, 2.0]).is_ok());
    /// assert!(Vector2::<f64>::try_from_slice(&[1.0]).is_err());
    /// ```
    pub fn try_from_slice(s: &[T]) -> Result<Self> {
        match *s {
            [x, y] => Ok(Self { x, y }),
            _ => Err(Error::WrongLength {
                what: "planar vector",
                expected: 2,
                got: s.len(),
            }),
        }
    }

    /// Dot product.
    ///
    /// ```
    /// assert_eq!(rotkit::Vector2::new(1.0, 2.0).dot(rotkit::Vector2::new(3.0, 4.0)), 11.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y
    }

    /// The planar cross product `self x o = x o.y - y o.x` (the z component of the 3D one).
    ///
    /// ```
    /// use rotkit::Vector2;
    /// assert_eq!(Vector2::<f64>::X.perp_dot(Vector2::Y), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn perp_dot(self, o: Self) -> T {
        self.x * o.y - self.y * o.x
    }

    /// The vector turned a quarter turn counter-clockwise, `J v = (-y, x)`: the velocity of
    /// the point `v` under a unit rate of rotation about the origin.
    ///
    /// ```
    /// use rotkit::Vector2;
    /// assert_eq!(Vector2::<f64>::X.perp(), Vector2::Y);
    /// ```
    #[inline]
    #[must_use]
    pub fn perp(self) -> Self {
        Self {
            x: -self.y,
            y: self.x,
        }
    }

    /// Squared length.
    ///
    /// ```
    /// assert_eq!(rotkit::Vector2::new(3.0, 4.0).norm_squared(), 25.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn norm_squared(self) -> T {
        self.dot(self)
    }

    /// Length, without overflow or underflow for any finite vector.
    ///
    /// ```
    /// use rotkit::Vector2;
    /// assert_eq!(Vector2::new(3.0, 4.0).norm(), 5.0);
    /// assert!((Vector2::new(3e200_f64, 4e200).norm() / 5e200 - 1.0).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn norm(self) -> T {
        let s = self.norm_squared();
        if s.is_finite() && s >= T::MIN_POSITIVE {
            s.sqrt()
        } else {
            self.x.hypot(self.y)
        }
    }

    /// The largest absolute coordinate.
    ///
    /// ```
    /// assert_eq!(rotkit::Vector2::new(1.0, -5.0).max_abs(), 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn max_abs(self) -> T {
        self.x.abs().max(self.y.abs())
    }

    /// True when both coordinates are finite.
    ///
    /// ```
    /// assert!(!rotkit::Vector2::new(1.0, f64::NAN).is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }

    /// The point a fraction `s` of the way from `self` to `o`: `self + s (o - self)`.
    ///
    /// ```
    /// use rotkit::Vector2;
    /// assert_eq!(Vector2::new(0.0, 2.0).lerp(Vector2::new(4.0, 2.0), 0.25), Vector2::new(1.0, 2.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn lerp(self, o: Self, s: T) -> Self {
        self + (o - self) * s
    }

    /// Converts both coordinates to another scalar type (rounding to nearest).
    ///
    /// ```
    /// let v: rotkit::Vector2<f32> = rotkit::Vector2::new(1.0, 2.0).cast();
    /// assert_eq!(v.y, 2.0f32);
    /// ```
    #[must_use]
    pub fn cast<U: Real>(self) -> Vector2<U> {
        Vector2::new(U::from_f64(self.x.to_f64()), U::from_f64(self.y.to_f64()))
    }
}

impl<T: Real> Add for Vector2<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y)
    }
}

impl<T: Real> AddAssign for Vector2<T> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl<T: Real> Sub for Vector2<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y)
    }
}

impl<T: Real> SubAssign for Vector2<T> {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl<T: Real> Neg for Vector2<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y)
    }
}

impl<T: Real> Mul<T> for Vector2<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s)
    }
}

// Scalar on the left, `2.0 * v`, as on the right (one impl per scalar type: a generic
// `impl<T> Mul<Vector2<T>> for T` is not allowed for a foreign `T`).
macro_rules! scalar_left_vector2 {
    ($($t:ty),*) => {$(
        impl Mul<Vector2<$t>> for $t {
            type Output = Vector2<$t>;
            #[inline]
            fn mul(self, v: Vector2<$t>) -> Vector2<$t> {
                v * self
            }
        }
    )*};
}
scalar_left_vector2!(f32, f64);

impl<T: Real> Div<T> for Vector2<T> {
    type Output = Self;
    #[inline]
    fn div(self, s: T) -> Self {
        Self::new(self.x / s, self.y / s)
    }
}

impl<T> Index<usize> for Vector2<T> {
    type Output = T;
    /// Coordinate `i` (0 or 1); panics otherwise.
    fn index(&self, i: usize) -> &T {
        match i {
            0 => &self.x,
            1 => &self.y,
            _ => panic!("Vector2 index {i} out of range (0 or 1)"),
        }
    }
}

impl<T: Real> From<[T; 2]> for Vector2<T> {
    #[inline]
    fn from(a: [T; 2]) -> Self {
        Self::from_array(a)
    }
}

impl<T: Real> From<Vector2<T>> for [T; 2] {
    #[inline]
    fn from(v: Vector2<T>) -> Self {
        v.to_array()
    }
}
