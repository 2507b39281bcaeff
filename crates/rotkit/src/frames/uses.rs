//! The uses on tagged values: means and rates keep the frames.

use super::{AngVel, Disp2, PlanarTwist, Rot};
use crate::uses::{average, motion};
use crate::{AngularVelocity, Real, Result, Twist2, UnitQuaternion, VelocityFrame};
use alloc::vec::Vec;

fn untag<A, B, T: Real>(rotations: &[Rot<A, B, UnitQuaternion<T>>]) -> Vec<UnitQuaternion<T>> {
    rotations.iter().map(|r| r.into_untagged()).collect()
}

/// The chordal mean ([`average::chordal_mean`]) of `A <- B` rotations: an `A <- B` rotation.
///
/// ```
/// use rotkit::{frames::{chordal_mean, Rot}, UnitQuaternion, UnitVector3};
/// rotkit::frame!(World, Camera);
/// let z = UnitVector3::z_axis();
/// let estimates: Vec<Rot<World, Camera>> =
///     [0.2, 0.6].iter().map(|&a| Rot::from_untagged(UnitQuaternion::from_axis_angle(z, a))).collect();
/// let m: Rot<World, Camera> = chordal_mean(&estimates, None)?;
/// assert!((m.angle() - 0.4).abs() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn chordal_mean<A, B, T: Real>(
    rotations: &[Rot<A, B, UnitQuaternion<T>>],
    weights: Option<&[T]>,
) -> Result<Rot<A, B, UnitQuaternion<T>>> {
    average::chordal_mean(&untag(rotations), weights).map(Rot::from_untagged)
}

/// The geodesic (Karcher) mean ([`average::geodesic_mean`]) of `A <- B` rotations: an
/// `A <- B` rotation.
///
/// ```
/// use rotkit::{frames::{geodesic_mean, Rot}, UnitQuaternion, UnitVector3};
/// rotkit::frame!(World, Camera);
/// let x = UnitVector3::x_axis();
/// let estimates: Vec<Rot<World, Camera>> =
///     [-0.3, 0.1, 0.5].iter().map(|&a| Rot::from_untagged(UnitQuaternion::from_axis_angle(x, a))).collect();
/// let m: Rot<World, Camera> = geodesic_mean(&estimates, None)?;
/// assert!((m.angle() - 0.1).abs() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn geodesic_mean<A, B, T: Real>(
    rotations: &[Rot<A, B, UnitQuaternion<T>>],
    weights: Option<&[T]>,
) -> Result<Rot<A, B, UnitQuaternion<T>>> {
    average::geodesic_mean(&untag(rotations), weights).map(Rot::from_untagged)
}

/// The angular velocities of sampled `S <- B` rotations expressed in the space frame `S`
/// ([`motion::angular_velocity_from_samples`] with `VelocityFrame::Space`; `order` 2 or 4).
///
/// ```
/// use rotkit::frames::{angular_velocity_space, AngVel, Rot};
/// use rotkit::{UnitQuaternion, Vector3};
/// rotkit::frame!(Space, Body);
/// let times: Vec<f64> = (0..10).map(|i| 0.1 * i as f64).collect();
/// let w = Vector3::new(0.3, -0.1, 0.5);
/// let poses: Vec<Rot<Space, Body>> =
///     times.iter().map(|&t| Rot::from_untagged(UnitQuaternion::exp(w * t))).collect();
/// let rates: Vec<AngVel<Space>> = angular_velocity_space(&times, &poses, 4)?;
/// assert!((rates[3].into_untagged().0 - w).norm() < 1e-14);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn angular_velocity_space<S, B, T: Real>(
    times: &[T],
    rotations: &[Rot<S, B, UnitQuaternion<T>>],
    order: usize,
) -> Result<Vec<AngVel<S, T>>> {
    rates(times, rotations, order, VelocityFrame::Space)
}

/// The angular velocities of sampled `S <- B` rotations expressed in the body frame `B` (what
/// a gyro fixed in `B` measures; [`motion::angular_velocity_from_samples`] with
/// `VelocityFrame::Body`).
///
/// ```
/// use rotkit::frames::{angular_velocity_body, AngVel, Rot};
/// use rotkit::{UnitQuaternion, Vector3};
/// rotkit::frame!(Space, Body);
/// let times: Vec<f64> = (0..10).map(|i| 0.1 * i as f64).collect();
/// let w = Vector3::new(0.3, -0.1, 0.5);
/// let poses: Vec<Rot<Space, Body>> =
///     times.iter().map(|&t| Rot::from_untagged(UnitQuaternion::exp(w * t))).collect();
/// let gyro: Vec<AngVel<Body>> = angular_velocity_body(&times, &poses, 4)?;
/// assert!((gyro[3].into_untagged().0 - w).norm() < 1e-14);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn angular_velocity_body<S, B, T: Real>(
    times: &[T],
    rotations: &[Rot<S, B, UnitQuaternion<T>>],
    order: usize,
) -> Result<Vec<AngVel<B, T>>> {
    rates(times, rotations, order, VelocityFrame::Body)
}

fn rates<S, B, F, T: Real>(
    times: &[T],
    rotations: &[Rot<S, B, UnitQuaternion<T>>],
    order: usize,
    frame: VelocityFrame,
) -> Result<Vec<AngVel<F, T>>> {
    let w = motion::angular_velocity_from_samples(times, &untag(rotations), order, frame)?;
    Ok(w.into_iter()
        .map(|v| AngVel::from_untagged(AngularVelocity(v)))
        .collect())
}

/// The twists of timed `S <- B` planar displacements expressed in the space frame `S`
/// ([`planar::calculus::differentiate`](crate::planar::calculus::differentiate) with
/// `VelocityFrame::Space`).
///
/// ```
/// use rotkit::frames::{twists_space, Disp2, PlanarTwist};
/// use rotkit::{Displacement2, Twist2};
/// rotkit::frame!(Map, Robot);
/// let xi = Twist2::new(2.0, 0.0, 1.0);
/// let samples: Vec<(f64, Disp2<Map, Robot>)> =
///     [0.0, 0.1, 0.3].iter().map(|&t| (t, Disp2::from_untagged(Displacement2::exp(xi * t)))).collect();
/// let out: Vec<PlanarTwist<Map>> = twists_space(&samples)?;
/// assert!(out.iter().all(|o| (o.into_untagged() - xi).to_array().iter().all(|e| e.abs() < 1e-13)));
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn twists_space<S, B, T: Real>(
    samples: &[(T, Disp2<S, B, T>)],
) -> Result<Vec<PlanarTwist<S, T>>> {
    twists(samples, VelocityFrame::Space)
}

/// The twists of timed `S <- B` planar displacements expressed in the body frame `B` (what
/// the robot's odometry measures).
///
/// ```
/// use rotkit::frames::{twists_body, Disp2, PlanarTwist};
/// use rotkit::{Displacement2, Twist2};
/// rotkit::frame!(Map, Robot);
/// let xi = Twist2::new(2.0, 0.0, 1.0);
/// let samples: Vec<(f64, Disp2<Map, Robot>)> =
///     [0.0, 0.1, 0.3].iter().map(|&t| (t, Disp2::from_untagged(Displacement2::exp(xi * t)))).collect();
/// let out: Vec<PlanarTwist<Robot>> = twists_body(&samples)?;
/// assert!(out.iter().all(|o| (o.into_untagged() - xi).to_array().iter().all(|e| e.abs() < 1e-13)));
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn twists_body<S, B, T: Real>(
    samples: &[(T, Disp2<S, B, T>)],
) -> Result<Vec<PlanarTwist<B, T>>> {
    twists(samples, VelocityFrame::Body)
}

fn twists<S, B, F, T: Real>(
    samples: &[(T, Disp2<S, B, T>)],
    frame: VelocityFrame,
) -> Result<Vec<PlanarTwist<F, T>>> {
    let raw: Vec<_> = samples
        .iter()
        .map(|&(t, d)| (t, d.into_untagged()))
        .collect();
    let mut out = alloc::vec![Twist2::ZERO; raw.len()];
    crate::planar::calculus::differentiate(&raw, frame, &mut out)?;
    Ok(out.into_iter().map(PlanarTwist::from_untagged).collect())
}
