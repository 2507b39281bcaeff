//! Uniform random planar rotations and displacements (`rand` feature), as
//! [`rand::distr::Distribution`]s.
//!
//! SE(2) is unimodular and its Haar measure is the product `dx dy dtheta`, so "uniform over the
//! displacements whose translation lies in a region" is a uniform angle times a uniform point
//! of the region, independently. Reproducible with a seeded generator.

use crate::{Displacement2, Error, Real, Result, Rotation2, Vector2};
use rand::Rng;
use rand::distr::Distribution;

fn uniform<T: Real, R: Rng + ?Sized>(rng: &mut R) -> T {
    T::from_f64(rng.random::<f64>())
}

fn angle<T: Real, R: Rng + ?Sized>(rng: &mut R) -> Rotation2<T> {
    // theta uniform in [-pi, pi).
    let u: T = uniform(rng);
    Rotation2::from_angle((u + u - T::ONE) * T::PI)
}

/// Uniformly distributed planar rotations: the angle uniform in `[-pi, pi)`.
///
/// ```
/// use rand::{SeedableRng, distr::Distribution, rngs::StdRng};
/// use rotkit::{planar::sample::UniformRotation2, Rotation2};
/// let mut rng = StdRng::seed_from_u64(7);
/// let r: Rotation2 = UniformRotation2.sample(&mut rng);
/// assert!(r.angle().abs() <= std::f64::consts::PI);
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct UniformRotation2;

impl<T: Real> Distribution<Rotation2<T>> for UniformRotation2 {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Rotation2<T> {
        angle(rng)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Region<T> {
    Rectangle { min: Vector2<T>, size: Vector2<T> },
    Disk { center: Vector2<T>, radius: T },
}

/// Displacements distributed uniformly (by the Haar measure of SE(2)) over those whose
/// translation lies in a region: an axis-aligned rectangle or a disk. The angle is uniform in
/// `[-pi, pi)` and independent of the translation.
///
/// ```
/// use rand::{SeedableRng, distr::Distribution, rngs::StdRng};
/// use rotkit::{planar::sample::UniformDisplacement2, Displacement2, Vector2};
/// let region = UniformDisplacement2::in_rectangle(Vector2::new(0.0, 0.0), Vector2::new(2.0, 1.0))?;
/// let mut rng = StdRng::seed_from_u64(1);
/// let d: Displacement2 = region.sample(&mut rng);
/// let t = d.translation();
/// assert!((0.0..=2.0).contains(&t.x) && (0.0..=1.0).contains(&t.y));
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UniformDisplacement2<T = f64> {
    region: Region<T>,
}

impl<T: Real> UniformDisplacement2<T> {
    /// Translations uniform in the rectangle with corners `min` and `max` (`min <= max` in each
    /// coordinate; a zero width is allowed).
    ///
    /// ```
    /// use rotkit::{planar::sample::UniformDisplacement2, Vector2};
    /// assert!(UniformDisplacement2::in_rectangle(Vector2::new(1.0, 0.0), Vector2::new(0.0, 1.0)).is_err());
    /// ```
    pub fn in_rectangle(min: Vector2<T>, max: Vector2<T>) -> Result<Self> {
        if !(min.is_finite() && max.is_finite()) {
            return Err(Error::NotFinite { what: "rectangle" });
        }
        let size = max - min;
        for (what, w) in [("rectangle width", size.x), ("rectangle height", size.y)] {
            if !(w >= T::ZERO && w.is_finite()) {
                return Err(Error::OutOfRange {
                    what,
                    value: w.to_f64(),
                    low: 0.0,
                    high: f64::MAX,
                });
            }
        }
        Ok(Self {
            region: Region::Rectangle { min, size },
        })
    }

    /// Translations uniform in the disk of `radius` (non-negative) about `center`.
    ///
    /// ```
    /// use rotkit::{planar::sample::UniformDisplacement2, Vector2};
    /// assert!(UniformDisplacement2::in_disk(Vector2::ZERO, 1.0).is_ok());
    /// assert!(UniformDisplacement2::in_disk(Vector2::ZERO, -1.0).is_err());
    /// ```
    pub fn in_disk(center: Vector2<T>, radius: T) -> Result<Self> {
        if !center.is_finite() {
            return Err(Error::NotFinite {
                what: "disk center",
            });
        }
        if !(radius >= T::ZERO && radius.is_finite()) {
            return Err(Error::OutOfRange {
                what: "disk radius",
                value: radius.to_f64(),
                low: 0.0,
                high: f64::MAX,
            });
        }
        Ok(Self {
            region: Region::Disk { center, radius },
        })
    }
}

impl<T: Real> Distribution<Displacement2<T>> for UniformDisplacement2<T> {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Displacement2<T> {
        let r = angle(rng);
        let t = match self.region {
            Region::Rectangle { min, size } => {
                let (u, v): (T, T) = (uniform(rng), uniform(rng));
                Vector2::new(min.x + size.x * u, min.y + size.y * v)
            }
            Region::Disk { center, radius } => {
                // Radius sqrt(u) R for a uniform area density, a uniform direction.
                let (u, v): (T, T) = (uniform(rng), uniform(rng));
                let (s, c) = ((v + v) * T::PI).sin_cos();
                let rho = radius * u.sqrt();
                center + Vector2::new(c, s) * rho
            }
        };
        Displacement2::new(r, t)
    }
}
