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
//! ([`uses::smooth`]), differentiate and integrate ([`uses::motion`]), exponential coordinates
//! and Jacobians ([`uses::calculus`]), fit ([`uses::align`], [`uses::nearest`]); the planar ones
//! in [`planar`]. The groups SO(3), SO(2) and SE(2) share one [`LieGroup`] trait, and the uses that
//! are the same mathematics for each are written once over it in [`group`] (with the map of
//! which function does what).
//!
//! Every spatial representation implements [`Rotation`]: the same operations under the same
//! names (identity, inverse, compose, then, rotate, angle, `to_*` for every other type), and
//! `From` between every pair.
//!
//! ## Conventions
//! The full list, with the numerical standards, is the [`conventions`] page (the project's
//! docs/CONVENTIONS.md).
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
//! ## Serde
//! With the `serde` feature every type reads and writes the shapes of `docs/SERDE.md`: matrices
//! by rows (`[[1,0,0],[0,0,-1],[0,1,0]]`), quaternions `{"w":..,"x":..,"y":..,"z":..}`, Euler
//! conventions as scipy spells them (`"ZYZ"` intrinsic, `"zyz"` extrinsic), Euler angles
//! `{"convention":"ZYZ","angles":[a,b,c]}`, `Displacement2` as its homogeneous matrix by rows.
//! What rotkit writes it reads back bit for bit (serde_json needs its `float_roundtrip`
//! feature). Reading checks the data: a value within 16 eps of unit length or orthonormal is kept
//! as it is, one within the constructors' default tolerance is normalised or projected, anything
//! else is an error with the library's message.
//!
//! ```
//! # #[cfg(feature = "serde")] {
//! use rotkit::{RotationMatrix, UnitQuaternion, Vector3};
//! let r: RotationMatrix = serde_json::from_str("[[1,0,0],[0,0,-1],[0,1,0]]").unwrap();
//! assert_eq!(r * Vector3::Y, Vector3::Z);
//! assert_eq!(serde_json::to_string(&r).unwrap(), "[[1.0,0.0,0.0],[0.0,0.0,-1.0],[0.0,1.0,0.0]]");
//! let err = serde_json::from_str::<UnitQuaternion>(r#"{"w":2,"x":0,"y":0,"z":0}"#).unwrap_err();
//! assert!(err.to_string().contains("|q|^2 4 is outside"));
//! # }
//! ```
//!
//! ## Features
//! `std` (default; without it enable `libm`), `serde`, `approx`, `mint`, `nalgebra`, `glam`.

#![cfg_attr(not(feature = "std"), no_std)]
// `deny`, not `forbid`: the one exception is `batch::x86` (AVX2 kernels called after run-time
// detection, their raw loads and stores, slices renamed after a TypeId check; each with its
// proof).
#![deny(unsafe_code)]
#![warn(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!(
    "rotkit needs either the `std` feature (default) or the `libm` feature for its maths"
);

pub mod batch;
pub mod degrees;
pub mod display;
mod doors;
pub mod error;
pub mod frames;
pub mod group;
mod interop;
mod matrix3;
pub mod planar;
pub mod rigid;
pub mod scalar;
#[cfg(feature = "serde")]
mod serde_impl;
pub mod spatial;
pub mod uses;
mod vector;

pub use doors::{f32, f64};
pub use error::{Constraint, Error, Result};
pub use group::LieGroup;
pub use matrix3::Matrix3;
pub use planar::{Displacement2, Pole, Rotation2, Twist2, Vector2};
pub use scalar::Real;
pub use spatial::differential::AngularVelocity;
pub use spatial::{
    Axis, AxisAngle, DavenportAxes, EulerAngles, EulerAxes, EulerConvention, Frame, GimbalLock,
    LockPolicy, Mrp, Rotation, RotationMatrix, RotationVector, Sequence, UnitQuaternion,
    VelocityFrame,
};
pub use spatial::{Displacement3, Screw, Twist3};
pub use vector::{UnitVector3, Vector3};

/// rotkit's conventions and numerical standards (docs/CONVENTIONS.md of the project).
#[doc = include_str!("../../../docs/CONVENTIONS.md")]
pub mod conventions {}

// The README's example runs as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
struct ReadmeDoctests;

/// Everything a typical f64 program needs, in one `use rotkit::prelude::*`: the types at `f64`
/// (from [`crate::f64`]; so no annotations are needed), the traits, the conventions' enums
/// and the uses' entry points. For f32 use `rotkit::f32::*`; for generic code import the
/// generic types from the crate root.
///
/// ```
/// use rotkit::prelude::*;
/// let q = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 0.5);
/// let m = UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), 0.25);
/// let qs = vec![q, m];
/// let angles: Vec<f64> = qs.iter().map(|q| q.angle_to(m)).collect();
/// assert!((angles[1]).abs() < 1e-16 && (q.angle() - 0.5).abs() < 1e-15);
/// let e = EulerAngles::from_quaternion(q, "ZYX".parse()?);
/// assert!(e.to_quaternion().angle_to(q) < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub mod prelude {
    pub use crate::f64::*;
    pub use crate::spatial::{
        Axis, EulerAxes, EulerConvention, Frame, GimbalLock, LockPolicy, Sequence, VelocityFrame,
    };
    #[cfg(feature = "alloc")]
    pub use crate::uses::{
        align::align_vectors,
        average::{chordal_mean, geodesic_mean, median},
        interpolate::SplineEnds,
        motion::{angular_velocity_from_samples, integrate_constant, integrate_magnus},
        register::{Registration, register_rigid, register_similarity},
        smooth::{smooth, smooth_with_rates},
    };
    pub use crate::{Error, Real, Result, Rotation};
}
