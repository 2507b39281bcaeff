//! Frames in the types: the lecture's `^A_B R` notation checked by the compiler, at zero cost.
//!
//! The lecture's frame notation lets a reader check a chain of transforms by matching sub- and
//! superscripts: `^A_C R = ^A_B R ^B_C R` and `^A p = ^A_B R ^B p`. This module lets the
//! compiler do the matching. A frame is a zero-sized type declared in one line with
//! [`frame!`](crate::frame); the wrappers carry frames as type parameters:
//!
//! | notation | type | meaning |
//! |---|---|---|
//! | `^A_B R` | [`Rot<A, B, R>`](Rot) | maps coordinates in `B` to coordinates in `A`: `^A x = ^A_B R ^B x` (any representation `R`, default [`UnitQuaternion`](crate::UnitQuaternion)) |
//! | `^A_B D` | [`Disp2<A, B>`](Disp2) | a planar displacement mapping `B` coordinates to `A` coordinates |
//! | `^A p`, `^A v` | [`Point3<A>`], [`Vec3<A>`] ([`Point2`], [`Vec2`]) | a point, a free vector, in coordinates of `A` |
//! | `^A w` | [`AngVel<A>`] | an angular velocity expressed in `A` |
//! | `^A xi` | [`PlanarTwist<A>`] | a planar twist expressed in `A` |
//!
//! This is the convention of the [`conventions`](crate::conventions) page read with the frames
//! named: there `^B x = ^B_A R ^A x`, here `Rot<B, A>` applied to a `Point3<A>` gives a
//! `Point3<B>`. The rules, each a compile error when broken:
//! - `Rot<A, B> * Rot<B, C>` is a `Rot<A, C>`; frames that do not meet do not compose.
//! - `inverse()` swaps the tags: `Rot<A, B>` becomes `Rot<B, A>`.
//! - `Rot<A, B> * Point3<B>` is a `Point3<A>`; a point in another frame is refused.
//! - `Point3<A> - Point3<A>` is a `Vec3<A>`; `Point3<A> + Vec3<A>` is a `Point3<A>`; two points
//!   never add, and nothing mixes frames.
//! - A pose `Rot<S, B>` (body `B` in space `S`) integrates a space-frame rate `AngVel<S>` with
//!   [`Rot::integrate_space`] and a body-frame rate `AngVel<B>` with [`Rot::integrate_body`];
//!   the other is refused.
//! - [`Rot::in_frame`], the lecture's change of coordinates of a rotation, takes a motion
//!   written in `B` (`Rot<B, B>`) to the same motion written in `A` (`Rot<A, A>`).
//!
//! The uses keep the frames: [`Rot::slerp`], [`chordal_mean`], [`geodesic_mean`] of `A<-B`
//! values are `A<-B` values; [`angular_velocity_space`] and [`angular_velocity_body`] give rates
//! tagged with the frame they are expressed in (likewise [`twists_space`], [`twists_body`] for
//! planar displacements).
//!
//! **Doors**: `from_untagged` and `into_untagged` on every wrapper are the only ways in and out
//! of the untagged types; they are where a user asserts the frames of raw numbers.
//!
//! **Zero cost**: every wrapper is `#[repr(transparent)]` over the untagged value with a
//! `PhantomData<fn() -> (A, B)>` (so the markers do not change `Send`, `Sync` or any other auto
//! trait), and every method is `#[inline]`; the `frames` bench compares tagged and untagged.
//!
//! **serde** (feature `serde`): a tagged value is written exactly as its untagged value; the
//! frames are not written. The type at the reading site names the frames, as it does for a value
//! built with `from_untagged`.
//!
//! ## The lecture's example: `^B_A R` sends y to z
//! ```
//! use rotkit::frames::{Point3, Rot};
//! use rotkit::{RotationMatrix, Vector3};
//! rotkit::frame!(A, B);
//! let b_a: Rot<B, A, RotationMatrix> = Rot::from_untagged(RotationMatrix::from_rows([
//!     [1.0, 0.0, 0.0],
//!     [0.0, 0.0, -1.0],
//!     [0.0, 1.0, 0.0],
//! ])?);
//! let y_in_a: Point3<A> = Point3::new(0.0, 1.0, 0.0);
//! let in_b: Point3<B> = b_a * y_in_a; // ^B x = ^B_A R ^A x
//! assert_eq!(in_b.into_untagged(), Vector3::Z);
//! // And back: ^A_B R = (^B_A R)^-1.
//! let a_b: Rot<A, B, RotationMatrix> = b_a.inverse();
//! assert_eq!((a_b * in_b).into_untagged(), Vector3::Y);
//! # Ok::<(), rotkit::Error>(())
//! ```
//!
//! ## A robot chain: world <- base <- wrist <- tool
//! ```
//! use rotkit::frames::{Point3, Rot};
//! use rotkit::{UnitQuaternion, UnitVector3, Vector3};
//! rotkit::frame!(World, Base, Wrist, Tool);
//! let z = UnitVector3::z_axis();
//! let x = UnitVector3::x_axis();
//! let world_base: Rot<World, Base> = Rot::from_untagged(UnitQuaternion::from_axis_angle(z, 0.3));
//! let base_wrist: Rot<Base, Wrist> = Rot::from_untagged(UnitQuaternion::from_axis_angle(x, -0.7));
//! let wrist_tool: Rot<Wrist, Tool> = Rot::from_untagged(UnitQuaternion::from_axis_angle(z, 1.1));
//! // ^W_T R = ^W_B R ^B_Wr R ^Wr_T R: the sub- and superscripts meet.
//! let world_tool: Rot<World, Tool> = world_base * base_wrist * wrist_tool;
//! let tip: Point3<Tool> = Point3::new(0.0, 0.0, 0.1);
//! let tip_in_world: Point3<World> = world_tool * tip;
//! let untagged = world_base.into_untagged() * base_wrist.into_untagged() * wrist_tool.into_untagged();
//! assert!((tip_in_world.into_untagged() - untagged * Vector3::new(0.0, 0.0, 0.1)).norm() < 1e-16);
//! // The tool's point in the base frame, through the inverse: ^B p = (^W_B R)^-1 ^W p.
//! let tip_in_base: Point3<Base> = world_base.inverse() * tip_in_world;
//! assert!((tip_in_base - base_wrist * (wrist_tool * tip)).norm() < 1e-16);
//! // `world_base * wrist_tool` would not compile: Base and Wrist do not meet.
//! ```
//!
//! ## An IMU: body rates and space rates
//! ```
//! use rotkit::frames::{AngVel, Rot};
//! rotkit::frame!(Space, Body);
//! let mut attitude: Rot<Space, Body> = Rot::aligned();
//! // A gyro measures the angular velocity in the body frame.
//! let gyro: AngVel<Body> = AngVel::new(0.0, 0.0, 0.5);
//! for _ in 0..100 {
//!     attitude = attitude.integrate_body(gyro, 0.01);
//! }
//! assert!((attitude.angle() - 0.5).abs() < 1e-14);
//! // The same rate expressed in space: ^S w = ^S_B R ^B w.
//! let in_space: AngVel<Space> = attitude * gyro;
//! let again = Rot::<Space, Body>::aligned().integrate_space(in_space, 1.0);
//! assert!(again.angle_to(attitude) < 1e-15);
//! // `attitude.integrate_space(gyro, 0.01)` would not compile: the gyro's rate is in Body.
//! ```

// docs/FRAMES.md's examples run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../../../../docs/FRAMES.md")]
struct FramesDocDoctests;

mod planar;
mod point;
mod rotation;
#[cfg(feature = "serde")]
mod serde_impls;
mod spatial;
#[cfg(feature = "alloc")]
mod uses;
mod velocity;

pub use planar::Disp2;
pub use point::{Point2, Point3, Vec2, Vec3};
pub use rotation::{Repr, Rot};
pub use spatial::Disp3;
#[cfg(feature = "alloc")]
pub use uses::{
    angular_velocity_body, angular_velocity_space, chordal_mean, geodesic_mean, twists_body,
    twists_space,
};
pub use velocity::{AngVel, PlanarTwist};

/// A coordinate frame: a zero-sized marker type that tags values with the frame their
/// coordinates are in. Declare one with [`frame!`](crate::frame) (`rotkit::frame!(World);`) or
/// by hand: `struct World; impl rotkit::frames::Frame for World { const NAME: &'static str =
/// "World"; }`.
///
/// ```
/// use rotkit::frames::Frame;
/// rotkit::frame!(World);
/// assert_eq!(World::NAME, "World");
/// ```
pub trait Frame: 'static {
    /// The frame's name (for `Debug` output of tagged values).
    const NAME: &'static str;
}

/// Declares frames: zero-sized marker types implementing [`Frame`](crate::frames::Frame), in
/// one line. `rotkit::frame!(World, Base);` declares private `World` and `Base`;
/// `rotkit::frame!(pub World);` a public one. Doc comments and attributes may precede a name.
///
/// ```
/// rotkit::frame!(
///     /// The fixed frame.
///     pub World,
///     Base,
/// );
/// let _: (World, Base) = (World, Base);
/// ```
#[macro_export]
macro_rules! frame {
    ($($(#[$meta:meta])* $vis:vis $name:ident),+ $(,)?) => {
        $(
            $(#[$meta])*
            #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
            $vis struct $name;
            impl $crate::frames::Frame for $name {
                const NAME: &'static str = stringify!($name);
            }
        )+
    };
}

// Clone, Copy, PartialEq and Debug for a wrapper without bounds on its frame parameters (the
// derives would demand them of the markers).
macro_rules! tagged_common {
    ($ty:ident < $($f:ident),+ ; $p:ident >, $label:expr) => {
        impl<$($f,)+ $p: Copy> Clone for $ty<$($f,)+ $p> {
            #[inline]
            fn clone(&self) -> Self {
                *self
            }
        }
        impl<$($f,)+ $p: Copy> Copy for $ty<$($f,)+ $p> {}
        impl<$($f,)+ $p: PartialEq> PartialEq for $ty<$($f,)+ $p> {
            #[inline]
            fn eq(&self, o: &Self) -> bool {
                self.inner == o.inner
            }
        }
        impl<$($f: $crate::frames::Frame,)+ $p: core::fmt::Debug> core::fmt::Debug
            for $ty<$($f,)+ $p>
        {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                let names = [$($f::NAME),+];
                write!(f, "{}<", $label)?;
                for (i, n) in names.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    f.write_str(n)?;
                }
                write!(f, ">({:?})", self.inner)
            }
        }
    };
}
pub(crate) use tagged_common;
