//! The uses of a representation (the lecture's list): interpolate ([`interpolate`]), sample
//! ([`sample`]), average ([`average`]), differentiate ([`calculus`]), fit to vector data ([`align`]) and bring
//! a measured matrix back to a rotation ([`nearest`]).

pub mod align;
#[cfg(feature = "alloc")]
pub mod average;
pub mod calculus;
#[cfg(feature = "alloc")]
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
pub(crate) mod svd3;

use crate::{Error, Real, Result};

/// Checks a series of sample times: `n` of them (as many as the samples), at least `min`,
/// finite and strictly increasing. Shared by the keyframe curves, differentiation and
/// smoothing.
#[cfg_attr(not(feature = "alloc"), allow(dead_code))]
pub(crate) fn check_times<T: Real>(times: &[T], n: usize, min: usize) -> Result<()> {
    if times.len() != n {
        return Err(Error::WrongLength {
            what: "sample times",
            expected: n,
            got: times.len(),
        });
    }
    if n < min {
        return Err(Error::TooFewKeyframes { got: n });
    }
    for (i, w) in times.windows(2).enumerate() {
        if !(w[0].is_finite() && w[1].is_finite()) {
            return Err(Error::NotFinite {
                what: "sample times",
            });
        }
        if w[1] <= w[0] {
            return Err(Error::UnsortedKeyframes {
                index: i + 1,
                previous: w[0].to_f64(),
                time: w[1].to_f64(),
            });
        }
    }
    Ok(())
}
