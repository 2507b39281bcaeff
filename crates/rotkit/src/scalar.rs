//! The one scalar trait: [`Real`], implemented for `f64` and `f32`.

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A floating-point scalar: `f64` (the default everywhere) or `f32`.
///
/// The trait is sealed and deliberately small, so that a dual-number type for automatic
/// differentiation can implement it later without dragging in a numeric tower.
///
/// ```
/// use rotkit::Real;
/// fn half<T: Real>(x: T) -> T { x * T::HALF }
/// assert_eq!(half(3.0_f64), 1.5);
/// assert_eq!(half(3.0_f32), 1.5);
/// ```
pub trait Real:
    sealed::Sealed
    + Copy
    + Default
    + Debug
    + Display
    + PartialEq
    + PartialOrd
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 2.
    const TWO: Self;
    /// 1/2.
    const HALF: Self;
    /// The double (or single) nearest pi.
    const PI: Self;
    /// `pi - PI` rounded: with [`Real::PI`] it gives pi to twice the working precision
    /// (for exact range reduction of angles).
    const PI_LO: Self;
    /// The unit roundoff times two: `2^-52` for f64, `2^-23` for f32 (the `eps` of docs/CONVENTIONS.md).
    const EPSILON: Self;
    /// The largest finite value.
    const MAX: Self;
    /// The smallest positive normal value.
    const MIN_POSITIVE: Self;

    /// Converts from `f64`, rounding to nearest.
    #[must_use]
    fn from_f64(x: f64) -> Self;
    /// Converts to `f64` (exact for both implementations).
    #[must_use]
    fn to_f64(self) -> f64;
    /// Square root.
    #[must_use]
    fn sqrt(self) -> Self;
    /// Sine.
    #[must_use]
    fn sin(self) -> Self;
    /// Cosine.
    #[must_use]
    fn cos(self) -> Self;
    /// Sine and cosine together.
    #[must_use]
    fn sin_cos(self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
    /// Four-quadrant arctangent of `self / x`, with `atan2(0, 0) = 0`.
    #[must_use]
    fn atan2(self, x: Self) -> Self;
    /// Absolute value.
    #[must_use]
    fn abs(self) -> Self;
    /// `sqrt(self^2 + y^2)` without undue overflow or underflow.
    #[must_use]
    fn hypot(self, y: Self) -> Self;
    /// True unless infinite or NaN.
    #[must_use]
    fn is_finite(self) -> bool;
    /// A power of two `p` with `self * p` in `[1, 2)` for normal positive `self` (clamped to
    /// the normal range at the extremes): an exact scale factor for over- and underflow guards.
    #[doc(hidden)]
    #[must_use]
    fn pow2_recip(self) -> Self;
    /// The larger of two values (NaN-ignoring as `f64::max`).
    #[must_use]
    fn max(self, other: Self) -> Self;
    /// The smaller of two values (NaN-ignoring as `f64::min`).
    #[must_use]
    fn min(self, other: Self) -> Self;
    /// Converts degrees to radians.
    #[must_use]
    fn to_radians(self) -> Self {
        self * (Self::PI / Self::from_f64(180.0))
    }
    /// Converts radians to degrees.
    #[must_use]
    fn to_degrees(self) -> Self {
        self * (Self::from_f64(180.0) / Self::PI)
    }
}

macro_rules! impl_real {
    ($t:ident, $pilo:expr, $bits:ty, $mant:expr, $emask:expr, $libm_sqrt:ident, $libm_sin:ident, $libm_cos:ident, $libm_atan2:ident, $libm_hypot:ident) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const HALF: Self = 0.5;
            const PI: Self = core::$t::consts::PI;
            const PI_LO: Self = $pilo;
            const EPSILON: Self = $t::EPSILON;
            const MAX: Self = $t::MAX;
            const MIN_POSITIVE: Self = $t::MIN_POSITIVE;

            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                #[cfg(feature = "std")]
                {
                    $t::sqrt(self)
                }
                #[cfg(not(feature = "std"))]
                {
                    libm::$libm_sqrt(self)
                }
            }
            #[inline(always)]
            fn sin(self) -> Self {
                #[cfg(feature = "std")]
                {
                    $t::sin(self)
                }
                #[cfg(not(feature = "std"))]
                {
                    libm::$libm_sin(self)
                }
            }
            #[inline(always)]
            fn cos(self) -> Self {
                #[cfg(feature = "std")]
                {
                    $t::cos(self)
                }
                #[cfg(not(feature = "std"))]
                {
                    libm::$libm_cos(self)
                }
            }
            #[inline(always)]
            fn sin_cos(self) -> (Self, Self) {
                #[cfg(feature = "std")]
                {
                    $t::sin_cos(self)
                }
                #[cfg(not(feature = "std"))]
                {
                    (libm::$libm_sin(self), libm::$libm_cos(self))
                }
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                #[cfg(feature = "std")]
                {
                    $t::atan2(self, x)
                }
                #[cfg(not(feature = "std"))]
                {
                    libm::$libm_atan2(self, x)
                }
            }
            #[inline(always)]
            fn abs(self) -> Self {
                $t::abs(self)
            }
            #[inline(always)]
            fn hypot(self, y: Self) -> Self {
                #[cfg(feature = "std")]
                {
                    $t::hypot(self, y)
                }
                #[cfg(not(feature = "std"))]
                {
                    libm::$libm_hypot(self, y)
                }
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                $t::is_finite(self)
            }
            #[inline]
            fn pow2_recip(self) -> Self {
                let e = ((self.to_bits() >> $mant) & $emask) as i64;
                let biased = ($emask as i64 - 1 - e).clamp(1, $emask as i64 - 1);
                $t::from_bits((biased as $bits) << $mant)
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                $t::max(self, other)
            }
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                $t::min(self, other)
            }
        }
    };
}

impl_real!(
    f64,
    1.224_646_799_147_353_2e-16,
    u64,
    52,
    0x7ff,
    sqrt,
    sin,
    cos,
    atan2,
    hypot
);
impl_real!(
    f32,
    -8.742_278e-8,
    u32,
    23,
    0xff,
    sqrtf,
    sinf,
    cosf,
    atan2f,
    hypotf
);
