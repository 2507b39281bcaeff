//! Concrete `f64` and `f32` names over the one generic implementation.
//!
//! Rust does not use a default type parameter to infer a type from float literals, so with the
//! generic types `UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 0.5).angle().abs()`
//! needs an annotation. These modules name each type at one scalar, so that typical code needs
//! none: `use rotkit::f64::*` (or the [`prelude`](crate::prelude), which is f64) and write
//! `UnitQuaternion::from_axis_angle(..)`. Generic code imports from the crate root instead.

macro_rules! doors {
    ($t:ident, $doc:literal) => {
        #[doc = $doc]
        ///
        /// ```
        #[doc = concat!("use rotkit::", stringify!($t), "::{UnitQuaternion, UnitVector3};")]
        /// let q = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 0.5);
        /// assert!((q.angle() - 0.5).abs() < 1e-6);
        /// ```
        pub mod $t {
            /// [`crate::Vector3`] at this scalar.
            pub type Vector3 = crate::Vector3<$t>;
            /// [`crate::UnitVector3`] at this scalar.
            pub type UnitVector3 = crate::UnitVector3<$t>;
            /// [`crate::Matrix3`] at this scalar.
            pub type Matrix3 = crate::Matrix3<$t>;
            /// [`crate::RotationMatrix`] at this scalar.
            pub type RotationMatrix = crate::RotationMatrix<$t>;
            /// [`crate::UnitQuaternion`] at this scalar.
            pub type UnitQuaternion = crate::UnitQuaternion<$t>;
            /// [`crate::AxisAngle`] at this scalar.
            pub type AxisAngle = crate::AxisAngle<$t>;
            /// [`crate::RotationVector`] at this scalar.
            pub type RotationVector = crate::RotationVector<$t>;
            /// [`crate::Mrp`] at this scalar.
            pub type Mrp = crate::Mrp<$t>;
            /// [`crate::AngularVelocity`] at this scalar.
            pub type AngularVelocity = crate::AngularVelocity<$t>;
            /// [`crate::EulerAngles`] at this scalar.
            pub type EulerAngles = crate::EulerAngles<$t>;
            /// [`crate::DavenportAxes`] at this scalar.
            pub type DavenportAxes = crate::DavenportAxes<$t>;
            /// [`crate::Vector2`] at this scalar.
            pub type Vector2 = crate::Vector2<$t>;
            /// [`crate::Rotation2`] at this scalar.
            pub type Rotation2 = crate::Rotation2<$t>;
            /// [`crate::Displacement2`] at this scalar.
            pub type Displacement2 = crate::Displacement2<$t>;
            /// [`crate::Twist2`] at this scalar.
            pub type Twist2 = crate::Twist2<$t>;
            /// [`crate::Pole`] at this scalar.
            pub type Pole = crate::Pole<$t>;
            /// [`crate::Displacement3`] at this scalar.
            pub type Displacement3 = crate::Displacement3<$t>;
            /// [`crate::Twist3`] at this scalar.
            pub type Twist3 = crate::Twist3<$t>;
            /// [`crate::Screw`] at this scalar.
            pub type Screw = crate::Screw<$t>;
            /// [`crate::uses::align::Alignment`] at this scalar.
            pub type Alignment = crate::uses::align::Alignment<$t>;
            /// [`crate::uses::interpolate::Slerp`] at this scalar.
            #[cfg(feature = "alloc")]
            pub type Slerp = crate::uses::interpolate::Slerp<$t>;
            /// [`crate::uses::interpolate::RotationSpline`] at this scalar.
            #[cfg(feature = "alloc")]
            pub type RotationSpline = crate::uses::interpolate::RotationSpline<$t>;

            /// [`crate::uses::sample::super_fibonacci`] at this scalar: `n` rotations spread
            /// evenly (Alexa 2022).
            ///
            /// ```
            #[doc = concat!("let set = rotkit::", stringify!($t), "::super_fibonacci(100);")]
            /// assert_eq!(set.len(), 100);
            /// ```
            #[cfg(feature = "alloc")]
            #[must_use]
            pub fn super_fibonacci(n: usize) -> alloc::vec::Vec<UnitQuaternion> {
                crate::uses::sample::super_fibonacci(n)
            }

            /// [`crate::uses::sample::hopf_grid`] at this scalar (Yershova et al. 2010).
            ///
            /// ```
            #[doc = concat!("let grid = rotkit::", stringify!($t), "::hopf_grid(1)?;")]
            /// assert_eq!(grid.len(), 576);
            /// # Ok::<(), rotkit::Error>(())
            /// ```
            #[cfg(feature = "alloc")]
            pub fn hopf_grid(level: u32) -> crate::Result<alloc::vec::Vec<UnitQuaternion>> {
                crate::uses::sample::hopf_grid(level)
            }

            /// A uniformly distributed random rotation (the Haar measure), as
            /// [`crate::uses::sample::UniformRotation`] samples it.
            ///
            /// ```
            /// use rand::SeedableRng;
            /// let mut rng = rand::rngs::StdRng::seed_from_u64(7);
            #[doc = concat!("let q = rotkit::", stringify!($t), "::random_rotation(&mut rng);")]
            /// assert!(q.angle() >= 0.0);
            /// ```
            #[cfg(feature = "rand")]
            #[must_use]
            pub fn random_rotation<R: rand::Rng + ?Sized>(rng: &mut R) -> UnitQuaternion {
                use rand::distr::Distribution;
                crate::uses::sample::UniformRotation.sample(rng)
            }
        }
    };
}

doors!(
    f64,
    "The types at `f64`, and the entry points that have no float argument to infer from."
);
doors!(
    f32,
    "The types at `f32`, and the entry points that have no float argument to infer from."
);
