//! # rotkit: representing rotation
//!
//! Rotations and rigid displacements after M. T. Mason's lecture "Representing Rotation"
//! (Mechanics of Manipulation, lecture 7). Every representation the lecture names, every
//! conversion between them, exact to a few units in the last place on every input, including the
//! hard ones (angles near 0 and pi, nearly orthonormal matrices).
//!
//! ## Which representation for which job (the lecture's preview)
//!
//! | representation | rotkit type | good for |
//! |---|---|---|
//! | axis-angle `rot(n, theta)` | [`AxisAngle`] | communication, geometrical insight; Rodrigues's formula |
//! | rotation vector `theta n` | [`RotationVector`] | exponential coordinates; small rotations add as vectors |
//! | modified Rodrigues parameters | [`Mrp`] | three numbers, singular only at `2 pi` |
//! | rotation matrix | [`RotationMatrix`] | operating on points, composition, analytical insight |
//! | unit quaternion (Euler parameters) | [`UnitQuaternion`] | composition, analytical insight, sampling |
//! | Euler angles (24 conventions) | [`EulerAngles`], [`EulerConvention`] | communication, geometrical insight |
//! | Davenport angles | [`DavenportAxes`] | Euler angles about any suitable axes |
//! | angular velocity | [`AngularVelocity`] | differential rotations: `dx = w x x dt` |
//! | planar rotation, displacement | [`Rotation2`], [`Displacement2`] | the lecture's opening: `(dx, dy, theta)`, poles, homogeneous matrices |
//!
//! The lecture's uses of a representation live in [`uses`]: interpolate
//! ([`uses::interpolate`]), sample ([`uses::sample`]), average ([`uses::average`]), smooth
//! ([`uses::smooth`]), differentiate and integrate ([`uses::calculus`], [`uses::motion`]), fit
//! ([`uses::align`], [`uses::nearest`]); the planar ones in [`planar`].
//!
//! Every spatial representation implements [`Rotation`]: the same operations under the same
//! names (identity, inverse, compose, then, rotate, angle, `to_*` for every other type), and
//! `From` between every pair.
//!
//! ## Conventions
//! - Rotations are **active**: they move points, `x' = R x`, column vectors. The columns of a
//!   rotation matrix are the images of the frame's axes.
//! - **Composition**: `b * a` applies `a` first (the lecture's `{R1; R2} = R2 R1`);
//!   `a.then(b)` reads in the lecture's order.
//! - **Frames**: `^B_A R` rotates frame B onto frame A and transforms coordinates from A to B,
//!   `^B x = ^B_A R ^A x`. The lecture's example `[[1,0,0],[0,0,-1],[0,1,0]]` sends y to z.
//! - **Quaternions**: Hamilton, `ij = k`, `x' = q x q*`; arrays name their order (`from_wxyz`,
//!   `from_xyzw`); `q == -q` as rotations; canonical form `w > 0` (or `w = 0` and the first
//!   non-zero of `x, y, z` positive) on output.
//! - **Ranges on output**: axis-angle angle in `[0, pi]`, rotation vectors `|v| <= pi`, MRPs
//!   `|p| <= 1`. Angles are radians.
//! - Scalars: generic over `f64` (the default type parameter) and `f32` through [`Real`].
//!
//! ## Validation
//! Constructors that take raw numbers check them and return a [`Result`] whose [`Error`] says
//! what is wrong and by how much; `_unchecked` constructors skip the checks for hot paths.
//!
//! ```
//! use rotkit::{AxisAngle, Rotation, RotationMatrix, UnitQuaternion, UnitVector3, Vector3};
//! // The lecture's example: ^B_A R sends y to z.
//! let r = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])?;
//! assert_eq!(r * Vector3::Y, Vector3::Z);
//! let aa = r.to_axis_angle();
//! assert_eq!(aa.axis(), Some(UnitVector3::x_axis()));
//! assert!((aa.angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
//! // Rodrigues's formula agrees with the matrix.
//! let p = Vector3::new(1.0, 2.0, 3.0);
//! assert!((aa.rotate(p) - r * p).norm() < 1e-15);
//! # Ok::<(), rotkit::Error>(())
//! ```
//!
//! ## Features
//! `std` (default; without it enable `libm`), `serde`, `approx`, `mint`, `nalgebra`, `glam`.

#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!(
    "rotkit needs either the `std` feature (default) or the `libm` feature for its maths"
);

pub mod degrees;
pub mod display;
pub mod error;
mod interop;
mod matrix3;
pub mod planar;
pub mod scalar;
pub mod spatial;
pub mod uses;
mod vector;

pub use error::{Constraint, Error, Result};
pub use matrix3::Matrix3;
pub use planar::{Displacement2, Pole, Rotation2, Twist2, Vector2};
pub use scalar::Real;
pub use spatial::differential::AngularVelocity;
pub use spatial::{
    Axis, AxisAngle, DavenportAxes, EulerAngles, EulerAxes, EulerConvention, Frame, GimbalLock,
    LockPolicy, Mrp, Rotation, RotationMatrix, RotationVector, Sequence, UnitQuaternion,
    VelocityFrame,
};
pub use vector::{UnitVector3, Vector3};

// The README's example runs as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
struct ReadmeDoctests;

/// Everything a typical user needs, in one `use rotkit::prelude::*`.
pub mod prelude {
    pub use crate::{
        AngularVelocity, AxisAngle, Error, Matrix3, Mrp, Real, Rotation, RotationMatrix,
        RotationVector, UnitQuaternion, UnitVector3, Vector3,
    };
    pub use crate::{Displacement2, Pole, Rotation2, Twist2, Vector2};
}
