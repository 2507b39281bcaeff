//! The uses of a representation (the lecture's list): interpolate ([`interpolate`]), sample
//! ([`sample`]), average ([`average`]), differentiate ([`calculus`]), fit to vector data ([`align`]) and bring
//! a measured matrix back to a rotation ([`nearest`]).

pub mod align;
#[cfg(feature = "alloc")]
pub mod average;
pub mod calculus;
mod eigen;
#[cfg(feature = "alloc")]
pub mod interpolate;
#[cfg(feature = "alloc")]
pub mod motion;
pub mod nearest;
#[cfg(feature = "alloc")]
pub mod sample;
#[cfg(feature = "alloc")]
pub mod smooth;
