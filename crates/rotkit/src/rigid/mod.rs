//! The uses of spatial rigid displacements ([`Displacement3`](crate::Displacement3), SE(3)), as for rotations
//! ([`crate::uses`]) and planar displacements ([`crate::planar`]):
//!
//! | use | where | what is there |
//! |---|---|---|
//! | the group | [`group`], [`se3`] | [`LieGroup`](crate::LieGroup) for `Displacement3` (tangent `Twist3`, 6x6 maps); the uses under the shared names |
//! | interpolate | [`interpolate`] | [`sclerp`](interpolate::sclerp) (screw path), [`decoupled`](interpolate::decoupled) (slerp plus a line); [`RigidSlerp`](interpolate::RigidSlerp), [`RigidSpline`](interpolate::RigidSpline) (C2) through timed keyframes |
//! | average | [`mean`] | [`bi_invariant_mean`](mean::bi_invariant_mean) (exponential barycenter), [`decoupled_mean`](mean::decoupled_mean) |
//! | sample | [`sample`] (`rand`) | uniform rotation times a uniform translation in a box or a ball |
//! | differentiate, integrate | [`calculus`] | twists from timed samples (order 2 and 4), exact constant-twist steps |
//!
//! The forms (pose, matrix, twist, screw, dual quaternion), composition, the adjoint and the
//! Jacobians are on the types themselves ([`Displacement3`](crate::Displacement3),
//! [`Twist3`](crate::Twist3)).
//!
//! ```
//! use rotkit::rigid::{interpolate::sclerp, mean::bi_invariant_mean};
//! use rotkit::{Displacement3, Twist3};
//! let a = Displacement3::exp(Twist3::from_array([0.0, 0.0, 0.2, 1.0, 0.0, 0.0]));
//! let b = Displacement3::exp(Twist3::from_array([0.0, 0.0, 0.6, 1.0, 2.0, 0.0]));
//! // The midpoint of the screw path is the mean of its two ends.
//! let mid = sclerp(a, b, 0.5);
//! let mean = bi_invariant_mean(&[a, b], None)?;
//! assert!((mid.inverse() * mean).log().max_abs() < 1e-15);
//! # Ok::<(), rotkit::Error>(())
//! ```

#[cfg(feature = "alloc")]
pub mod calculus;
pub mod group;
#[cfg(feature = "alloc")]
pub mod interpolate;
#[cfg(feature = "alloc")]
pub mod mean;
#[cfg(all(feature = "rand", feature = "alloc"))]
pub mod sample;

pub use group::se3;
