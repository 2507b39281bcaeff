//! Planar rotations and displacements (the lecture's opening example).
//!
//! The lecture asks what representations are for by trying two "obvious ideas" for planar
//! displacements, then listing the uses. Here is where each lives:
//!
//! | form | type / function | good for |
//! |---|---|---|
//! | `(center, angle)` or `(dx, dy)` ("obvious idea 1") | [`Pole`], [`Displacement2::to_pole`] | geometrical insight: every displacement is a rotation about a fixed point, or a translation |
//! | `(dx, dy, theta)` about a chosen origin ("obvious idea 2") | [`Displacement2::from_pose`], [`Displacement2::to_pose_about`] | communication |
//! | rotation matrix plus translation, tidied into a homogeneous matrix | [`Displacement2::to_homogeneous`] | operating on points, composition |
//! | twist `(vx, vy, omega)`, exponential coordinates | [`Twist2`], [`Displacement2::exp`] / [`Displacement2::log`] | velocities, interpolation, averaging, calculus |
//! | the rotation alone: angle, unit complex number, 2x2 matrix | [`Rotation2`] | |
//!
//! The uses:
//! - operate on points and free vectors: [`Displacement2::transform_point`],
//!   [`Displacement2::transform_vector`]; change frames: [`Displacement2::in_frame`],
//!   [`Displacement2::adjoint`];
//! - compose: `b * a` applies `a` first, [`Displacement2::then`] in the lecture's order;
//! - interpolate: [`Displacement2::interpolate`] (the screw path about the pole),
//!   [`Displacement2::interpolate_about`] (with a chosen origin), [`Displacement2::lerp`];
//! - average and smooth: [`mean`] (which mean, and why);
//! - sample: [`sample`] (`rand` feature);
//! - differentiate and integrate: [`calculus`].
//!
//! ```
//! use rotkit::{Displacement2, Pole, Vector2};
//! use std::f64::consts::FRAC_PI_2;
//! // "Do x then y": a quarter turn about the origin, then a step of 1 along x.
//! let turn = Displacement2::from_pose(0.0, 0.0, FRAC_PI_2)?;
//! let step = Displacement2::from_pose(1.0, 0.0, 0.0)?;
//! let both = turn.then(step);
//! assert!((both.transform_point(Vector2::X) - Vector2::new(1.0, 1.0)).norm() < 1e-15);
//! // Together they are a quarter turn about (1/2, 1/2).
//! let Pole::Rotation { center, angle } = both.to_pole()? else { unreachable!() };
//! assert!((center - Vector2::new(0.5, 0.5)).norm() < 1e-15 && angle == FRAC_PI_2);
//! # Ok::<(), rotkit::Error>(())
//! ```

pub mod calculus;
pub mod displacement2;
mod interop;
mod interpolate;
pub mod mean;
pub mod rotation2;
#[cfg(feature = "rand")]
pub mod sample;
pub mod twist2;
pub mod vector2;

pub use displacement2::{Displacement2, Pole};
pub use rotation2::Rotation2;
pub use twist2::Twist2;
pub use vector2::Vector2;
