//! Points and free vectors tagged with the frame their coordinates are in.

use super::tagged_common;
use crate::{Real, Vector2, Vector3};
use core::marker::PhantomData;
use core::ops::{Add, Mul, Neg, Sub};

macro_rules! point_and_vector {
    ($point:ident, $vec:ident, $inner:ident, $n:literal, $ex:literal, $($c:ident),+) => {
        #[doc = concat!("A point in ", $n, "D, in coordinates of frame `F` (the lecture's `^F p`). ")]
        /// Points do not add: `p - q` of two points of the same frame is a free vector, `p + v`
        /// moves a point by a vector; nothing mixes frames.
        ///
        /// ```
        #[doc = concat!("use rotkit::frames::{", stringify!($point), ", ", stringify!($vec), "};")]
        /// rotkit::frame!(A);
        #[doc = concat!("let p: ", stringify!($point), "<A> = ", stringify!($point), "::from_untagged(rotkit::", stringify!($inner), "::ZERO);")]
        #[doc = concat!("let v: ", stringify!($vec), "<A> = (p + ", stringify!($vec), "::from_untagged(rotkit::", stringify!($inner), "::X)) - p;")]
        #[doc = concat!("assert_eq!(v.into_untagged(), rotkit::", stringify!($inner), "::X);")]
        /// ```
        #[repr(transparent)]
        pub struct $point<F, T = f64> {
            pub(super) inner: $inner<T>,
            pub(super) tag: PhantomData<fn() -> F>,
        }

        #[doc = concat!("A free vector in ", $n, "D (a direction, a displacement, a velocity), in coordinates of frame `F` ")]
        /// (the lecture's `^F v`). Vectors of one frame add, subtract and scale.
        ///
        /// ```
        #[doc = concat!("use rotkit::frames::", stringify!($vec), ";")]
        /// rotkit::frame!(A);
        #[doc = concat!("let v: ", stringify!($vec), "<A> = ", stringify!($vec), "::from_untagged(rotkit::", stringify!($inner), "::X);")]
        /// assert_eq!((v + v - v * 2.0).norm(), 0.0);
        /// ```
        #[repr(transparent)]
        pub struct $vec<F, T = f64> {
            pub(super) inner: $inner<T>,
            pub(super) tag: PhantomData<fn() -> F>,
        }

        tagged_common!($point<F; T>, stringify!($point));
        tagged_common!($vec<F; T>, stringify!($vec));

        impl<F, T: Real> $point<F, T> {
            /// A point from its coordinates in `F`.
            ///
            /// ```
            #[doc = concat!("use rotkit::frames::", stringify!($point), ";")]
            /// rotkit::frame!(A);
            #[doc = concat!("let p: ", stringify!($point), "<A> = ", stringify!($point), "::new(", $ex, ");")]
            #[doc = concat!("assert_eq!(p.into_untagged(), rotkit::", stringify!($inner), "::new(", $ex, "));")]
            /// ```
            #[inline]
            #[must_use]
            pub const fn new($($c: T),+) -> Self {
                Self::from_untagged($inner::new($($c),+))
            }

            /// The origin of `F`.
            ///
            /// ```
            #[doc = concat!("use rotkit::frames::", stringify!($point), ";")]
            /// rotkit::frame!(A);
            #[doc = concat!("assert_eq!(", stringify!($point), "::<A>::origin().into_untagged(), rotkit::", stringify!($inner), "::ZERO);")]
            /// ```
            #[inline]
            #[must_use]
            pub const fn origin() -> Self {
                Self::from_untagged($inner::ZERO)
            }

            /// The door in: asserts that `p` holds coordinates in `F`.
            ///
            /// ```
            #[doc = concat!("use rotkit::frames::", stringify!($point), ";")]
            /// rotkit::frame!(A);
            #[doc = concat!("let p: ", stringify!($point), "<A> = ", stringify!($point), "::from_untagged(rotkit::", stringify!($inner), "::X);")]
            #[doc = concat!("assert_eq!(p.into_untagged(), rotkit::", stringify!($inner), "::X);")]
            /// ```
            #[inline]
            #[must_use]
            pub const fn from_untagged(p: $inner<T>) -> Self {
                Self { inner: p, tag: PhantomData }
            }

            /// The door out: the coordinates (the frame is forgotten).
            ///
            /// ```
            #[doc = concat!("use rotkit::frames::", stringify!($point), ";")]
            /// rotkit::frame!(A);
            #[doc = concat!("assert_eq!(", stringify!($point), "::<A>::origin().into_untagged(), rotkit::", stringify!($inner), "::ZERO);")]
            /// ```
            #[inline]
            #[must_use]
            pub fn into_untagged(self) -> $inner<T> {
                self.inner
            }
        }

        impl<F, T: Real> $vec<F, T> {
            /// A vector from its coordinates in `F`.
            ///
            /// ```
            #[doc = concat!("use rotkit::frames::", stringify!($vec), ";")]
            /// rotkit::frame!(A);
            #[doc = concat!("let v: ", stringify!($vec), "<A> = ", stringify!($vec), "::new(", $ex, ");")]
            #[doc = concat!("assert_eq!(v.into_untagged(), rotkit::", stringify!($inner), "::new(", $ex, "));")]
            /// ```
            #[inline]
            #[must_use]
            pub const fn new($($c: T),+) -> Self {
                Self::from_untagged($inner::new($($c),+))
            }

            /// The door in: asserts that `v` holds coordinates in `F`.
            ///
            /// ```
            #[doc = concat!("use rotkit::frames::", stringify!($vec), ";")]
            /// rotkit::frame!(A);
            #[doc = concat!("let v: ", stringify!($vec), "<A> = ", stringify!($vec), "::from_untagged(rotkit::", stringify!($inner), "::X);")]
            #[doc = concat!("assert_eq!(v.into_untagged(), rotkit::", stringify!($inner), "::X);")]
            /// ```
            #[inline]
            #[must_use]
            pub const fn from_untagged(v: $inner<T>) -> Self {
                Self { inner: v, tag: PhantomData }
            }

            /// The door out: the coordinates (the frame is forgotten).
            ///
            /// ```
            #[doc = concat!("use rotkit::frames::", stringify!($vec), ";")]
            /// rotkit::frame!(A);
            #[doc = concat!("let v: ", stringify!($vec), "<A> = ", stringify!($vec), "::from_untagged(rotkit::", stringify!($inner), "::X);")]
            #[doc = concat!("assert_eq!(v.into_untagged(), rotkit::", stringify!($inner), "::X);")]
            /// ```
            #[inline]
            #[must_use]
            pub fn into_untagged(self) -> $inner<T> {
                self.inner
            }

            /// The Euclidean length (the same in every frame).
            ///
            /// ```
            #[doc = concat!("use rotkit::frames::", stringify!($vec), ";")]
            /// rotkit::frame!(A);
            #[doc = concat!("assert_eq!(", stringify!($vec), "::<A>::from_untagged(rotkit::", stringify!($inner), "::X).norm(), 1.0);")]
            /// ```
            #[inline]
            #[must_use]
            pub fn norm(self) -> T {
                self.inner.norm()
            }

            /// The dot product of two vectors of the same frame.
            ///
            /// ```
            #[doc = concat!("use rotkit::frames::", stringify!($vec), ";")]
            /// rotkit::frame!(A);
            #[doc = concat!("let v: ", stringify!($vec), "<A> = ", stringify!($vec), "::from_untagged(rotkit::", stringify!($inner), "::X);")]
            /// assert_eq!(v.dot(v), 1.0);
            /// ```
            #[inline]
            #[must_use]
            pub fn dot(self, o: Self) -> T {
                self.inner.dot(o.inner)
            }
        }

        impl<F, T: Real> Sub for $point<F, T> {
            type Output = $vec<F, T>;
            /// Point minus point (of one frame) is the free vector between them.
            #[inline]
            fn sub(self, o: Self) -> $vec<F, T> {
                $vec::from_untagged(self.inner - o.inner)
            }
        }
        impl<F, T: Real> Add<$vec<F, T>> for $point<F, T> {
            type Output = Self;
            #[inline]
            fn add(self, v: $vec<F, T>) -> Self {
                Self::from_untagged(self.inner + v.inner)
            }
        }
        impl<F, T: Real> Sub<$vec<F, T>> for $point<F, T> {
            type Output = Self;
            #[inline]
            fn sub(self, v: $vec<F, T>) -> Self {
                Self::from_untagged(self.inner - v.inner)
            }
        }
        impl<F, T: Real> Add for $vec<F, T> {
            type Output = Self;
            #[inline]
            fn add(self, v: Self) -> Self {
                Self::from_untagged(self.inner + v.inner)
            }
        }
        impl<F, T: Real> Sub for $vec<F, T> {
            type Output = Self;
            #[inline]
            fn sub(self, v: Self) -> Self {
                Self::from_untagged(self.inner - v.inner)
            }
        }
        impl<F, T: Real> Neg for $vec<F, T> {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                Self::from_untagged(-self.inner)
            }
        }
        impl<F, T: Real> Mul<T> for $vec<F, T> {
            type Output = Self;
            #[inline]
            fn mul(self, s: T) -> Self {
                Self::from_untagged(self.inner * s)
            }
        }
    };
}

point_and_vector!(Point3, Vec3, Vector3, "3", "1.0, 2.0, 3.0", x, y, z);
point_and_vector!(Point2, Vec2, Vector2, "2", "1.0, 2.0", x, y);

impl<F, T: Real> Vec3<F, T> {
    /// The cross product of two vectors of the same frame.
    ///
    /// ```
    /// use rotkit::frames::Vec3;
    /// rotkit::frame!(A);
    /// let x: Vec3<A> = Vec3::new(1.0, 0.0, 0.0);
    /// let y: Vec3<A> = Vec3::new(0.0, 1.0, 0.0);
    /// assert_eq!(x.cross(y).into_untagged(), rotkit::Vector3::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn cross(self, o: Self) -> Self {
        Self::from_untagged(self.inner.cross(o.inner))
    }
}
