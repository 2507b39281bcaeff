//! Uniform random spatial displacements (`rand` feature).
//!
//! SE(3) is unimodular and its Haar measure is the product of the rotations' Haar measure and
//! the Lebesgue measure of the translations (`dR dt`), so "uniform over the displacements whose
//! translation lies in a region" is a uniform rotation times a uniform point of the region,
//! independently (as in the plane, [`crate::planar::sample`]). Reproducible with a seeded
//! generator.

use crate::uses::sample::UniformRotation;
use crate::{Displacement3, Error, Real, Result, UnitQuaternion, Vector3};
use rand::Rng;
use rand::distr::Distribution;

fn uniform<T: Real, R: Rng + ?Sized>(rng: &mut R) -> T {
    T::from_f64(rng.random::<f64>())
}

// A uniform number in [-1, 1).
fn symmetric<T: Real, R: Rng + ?Sized>(rng: &mut R) -> T {
    let u: T = uniform(rng);
    u + u - T::ONE
}

fn check_extent<T: Real>(what: &'static str, x: T) -> Result<()> {
    if x >= T::ZERO && x.is_finite() {
        Ok(())
    } else {
        Err(Error::OutOfRange {
            what,
            value: x.to_f64(),
            low: 0.0,
            high: f64::MAX,
        })
    }
}

/// A uniformly distributed displacement (by the Haar measure of SE(3)) among those whose
/// translation lies in the axis-aligned box `[-h, h]` (`h = half_extents`, each non-negative
/// and finite; a zero extent is allowed): a [uniform rotation](UniformRotation) and an
/// independent uniform point of the box.
///
/// Errors: [`Error::OutOfRange`] for a negative, infinite or NaN half extent (naming which
/// one and its value).
///
/// ```
/// use rand::{SeedableRng, rngs::StdRng};
/// use rotkit::{rigid::sample::random_displacement_in_box, Vector3};
/// let mut rng = StdRng::seed_from_u64(3);
/// let d: rotkit::Displacement3 = random_displacement_in_box(&mut rng, Vector3::new(1.0, 2.0, 0.0))?;
/// let t = d.translation();
/// assert!(t.x.abs() <= 1.0 && t.y.abs() <= 2.0 && t.z == 0.0);
/// assert!(random_displacement_in_box(&mut rng, Vector3::new(1.0, -2.0, 0.0)).is_err());
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn random_displacement_in_box<T: Real, R: Rng + ?Sized>(
    rng: &mut R,
    half_extents: Vector3<T>,
) -> Result<Displacement3<T>> {
    check_extent("box half extent x", half_extents.x)?;
    check_extent("box half extent y", half_extents.y)?;
    check_extent("box half extent z", half_extents.z)?;
    let r: UnitQuaternion<T> = UniformRotation.sample(rng);
    let (x, y, z): (T, T, T) = (symmetric(rng), symmetric(rng), symmetric(rng));
    let t = Vector3::new(x * half_extents.x, y * half_extents.y, z * half_extents.z);
    Ok(Displacement3::new(r, t))
}

/// A uniformly distributed displacement (by the Haar measure of SE(3)) among those whose
/// translation lies in the ball of `radius` (non-negative, finite) about the origin: a
/// [uniform rotation](UniformRotation) and an independent uniform point of the ball (by
/// rejection from the cube `[-1, 1]^3`, exact in distribution; on average 1.91 tries).
///
/// Errors: [`Error::OutOfRange`] for a negative, infinite or NaN radius.
///
/// ```
/// use rand::{SeedableRng, rngs::StdRng};
/// use rotkit::rigid::sample::random_displacement_in_ball;
/// let mut rng = StdRng::seed_from_u64(5);
/// let d = random_displacement_in_ball(&mut rng, 2.0)?;
/// assert!(d.translation().norm() <= 2.0);
/// assert!(random_displacement_in_ball(&mut rng, f64::NAN).is_err());
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn random_displacement_in_ball<T: Real, R: Rng + ?Sized>(
    rng: &mut R,
    radius: T,
) -> Result<Displacement3<T>> {
    check_extent("ball radius", radius)?;
    let r: UnitQuaternion<T> = UniformRotation.sample(rng);
    // At most 64 tries (a fair generator fails them all with probability 0.524^64 < 1e-17);
    // a degenerate one (constant output) then gets the point scaled onto the unit sphere
    // rather than a loop without end.
    let mut p = Vector3::ZERO;
    for _ in 0..64 {
        p = Vector3::new(symmetric(rng), symmetric(rng), symmetric(rng));
        if p.norm_squared() <= T::ONE {
            break;
        }
    }
    if p.norm_squared() > T::ONE {
        p = p / p.norm();
    }
    // Scaled by the radius with the norm clamped (rounding of p * radius cannot leave the
    // ball by more than an ulp, but the promise is `<= radius`).
    let t = p * radius;
    let n = t.norm();
    let t = if n > radius { t * (radius / n) } else { t };
    Ok(Displacement3::new(r, t))
}
