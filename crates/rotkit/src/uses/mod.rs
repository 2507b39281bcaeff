//! The uses of a representation (the lecture's list): so far, bringing a measured matrix back to
//! a rotation ([`nearest`]). Interpolation, sampling, averaging, smoothing and calculus follow.

#[cfg(feature = "alloc")]
pub mod average;
pub mod calculus;
#[cfg(feature = "alloc")]
pub mod interpolate;
pub mod nearest;
