//! The uses of a representation (the lecture's list), one module each:
//!
//! | use | module | what is there |
//! |---|---|---|
//! | interpolate | [`interpolate`] | slerp, nlerp, powf; `Slerp` and `RotationSpline` through timed keyframes |
//! | sample | [`sample`] | uniform random rotations, super-Fibonacci sets, Hopf grids, set quality |
//! | average | [`average`] | chordal mean, geodesic (Karcher) mean, Weiszfeld median |
//! | smooth | [`smooth`] | tangent-space Savitzky-Golay smoothing of timed samples |
//! | differentiate | [`motion`] | angular velocity from timed samples, quaternion rates |
//! | integrate | [`motion`] | exact constant-rate steps, 4th-order Magnus for sampled rates |
//! | calculus | [`calculus`] | exp and log coordinates, boxplus/boxminus, adjoint, Jacobians and their inverses |
//! | fit | [`align`] | the rotation between two vectors; Wahba's problem for weighted vector pairs |
//! | repair | [`nearest`] | the nearest rotation to a measured matrix |
//! | register | [`register`] | the rigid displacement (Kabsch) or similarity (Umeyama) between weighted point sets |
//!
//! The planar counterparts are in [`crate::planar`].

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
pub mod register;
#[cfg(feature = "alloc")]
pub mod sample;
#[cfg(feature = "alloc")]
pub mod smooth;
pub(crate) mod svd3;

/// A seeded generator for the unit tests of the fitting modules (align, register).
#[cfg(test)]
pub(crate) mod test_lcg {
    use crate::Vector3;

    /// Knuth's MMIX linear congruential generator.
    pub(crate) struct Lcg(pub(crate) u64);

    impl Lcg {
        /// Uniform in [-1, 1).
        pub(crate) fn f(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        }

        pub(crate) fn v(&mut self) -> Vector3 {
            Vector3::new(self.f(), self.f(), self.f())
        }
    }
}

use crate::{Error, Real, Result};

/// Checks a series of sample times: `n` of them (as many as the samples), at least `min`,
/// finite and strictly increasing. Shared by the keyframe curves (`min` 2: the times are
/// keyframes' and errors say so) and differentiation and smoothing (`min` 0: samples').
#[cfg_attr(not(feature = "alloc"), allow(dead_code))]
pub(crate) fn check_times<T: Real>(times: &[T], n: usize, min: usize) -> Result<()> {
    let what = if min > 0 { "keyframe" } else { "sample" };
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
                what: if min > 0 {
                    "keyframe times"
                } else {
                    "sample times"
                },
            });
        }
        if w[1] <= w[0] {
            return Err(Error::UnsortedKeyframes {
                index: i + 1,
                previous: w[0].to_f64(),
                time: w[1].to_f64(),
                what,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::check_times;
    use crate::Error;

    #[test]
    fn unsorted_times_are_named_by_what_they_belong_to() {
        let e = check_times(&[0.0, 2.0, 1.0], 3, 2).unwrap_err();
        assert_eq!(
            e.to_string(),
            "keyframe times must be strictly increasing: keyframe 2 has time 1, not after 2 \
             (counting from 0)"
        );
        let e = check_times(&[0.0, 1e300, 1e300], 3, 0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "sample times must be strictly increasing: sample 2 has time 1e300, not after 1e300 \
             (counting from 0)"
        );
        let e = check_times(&[0.0, f64::NAN], 2, 0).unwrap_err();
        assert_eq!(
            e,
            Error::NotFinite {
                what: "sample times"
            }
        );
    }

    #[test]
    fn messages_print_numbers_readably() {
        let e = Error::TooLarge {
            what: "half_window",
            value: 1e300,
            limit: 4.0,
        };
        assert_eq!(e.to_string(), "half_window 1e300 is too large (at most 4)");
        let e = Error::OutOfRange {
            what: "angle",
            value: -1e-300,
            low: 0.0,
            high: 3.5,
        };
        assert_eq!(e.to_string(), "angle -1e-300 is outside (0, 3.5]");
        let e = Error::BadWeight {
            index: 1,
            weight: -1.5e308,
        };
        assert!(e.to_string().starts_with("weight 1 is -1.5e308: "), "{e}");
        let e = Error::BadTimeStep {
            index: 0,
            step: 5e-324,
        };
        assert!(e.to_string().starts_with("time step 0 is 5e-324: "), "{e}");
        let e = Error::Unsupported {
            what: "order",
            value: 1e20,
            allowed: "2 or 4",
        };
        assert_eq!(e.to_string(), "order 1e20 is not supported (use 2 or 4)");
        let e = Error::GimbalLock { middle: 1e-200 };
        assert!(e.to_string().contains("(middle angle 1e-200 rad)"), "{e}");
    }
}
