//! The uses of a representation (the lecture's list): interpolate ([`interpolate`]), sample
//! ([`sample`]), average ([`average`]), differentiate ([`calculus`]) and bring a measured matrix
//! back to a rotation ([`nearest`]).

#[cfg(feature = "alloc")]
pub mod average;
pub mod calculus;
#[cfg(feature = "alloc")]
pub mod interpolate;
pub mod nearest;
#[cfg(feature = "alloc")]
pub mod sample;
