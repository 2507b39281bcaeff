//! Sampling rotations (the lecture: quaternions are "good for sampling"): uniform random
//! rotations (`rand` feature), deterministic low-discrepancy sets (super-Fibonacci spirals,
//! Hopf-fibration grids), and measures of a set's quality.

use crate::{Error, Real, Result, UnitQuaternion};
use alloc::vec::Vec;

/// The super-Fibonacci spiral of `n` rotations (Alexa, "Super-Fibonacci spirals: fast,
/// low-discrepancy sampling of SO(3)", CVPR 2022): for `s = i + 1/2`, `r = sqrt(s / n)`,
/// `R = sqrt(1 - s / n)`, `a = 2 pi s / sqrt 2`, `b = 2 pi s / psi` with `psi^4 = psi + 4`,
/// `q_i = (r sin a, r cos a, R sin b, R cos b)`. Any `n`; canonical signs.
///
/// ```
/// use rotkit::uses::sample::{min_separation, super_fibonacci};
/// let set = super_fibonacci::<f64>(1000);
/// assert_eq!(set.len(), 1000);
/// assert!(min_separation(&set).unwrap().to_degrees() > 15.0);
/// ```
#[must_use]
pub fn super_fibonacci<T: Real>(n: usize) -> Vec<UnitQuaternion<T>> {
    // psi: the real root of psi^4 = psi + 4 (Alexa 2022, eq. 6).
    const PSI: f64 = 1.533_751_168_755_204_3;
    let nf = n as f64;
    (0..n)
        .map(|i| {
            // Phases in f64 and reduced modulo 1 before scaling by 2 pi, so that they stay
            // exact for large i.
            let s = i as f64 + 0.5;
            let t = s / nf;
            let frac = |x: f64| x - libm_floor(x);
            let a = core::f64::consts::TAU * frac(s / core::f64::consts::SQRT_2);
            let b = core::f64::consts::TAU * frac(s / PSI);
            let (r, rr) = (t.sqrt(), (1.0 - t).sqrt());
            let c = |x: f64| T::from_f64(x);
            let (sa, ca) = (c(a).sin(), c(a).cos());
            let (sb, cb) = (c(b).sin(), c(b).cos());
            let (r, rr) = (c(r), c(rr));
            UnitQuaternion::new_normalize(r * sa, r * ca, rr * sb, rr * cb)
                .unwrap_or(UnitQuaternion::IDENTITY)
                .canonical()
        })
        .collect()
}

// floor without std (for x >= 0 and moderate size).
fn libm_floor(x: f64) -> f64 {
    let t = x as i64 as f64;
    if t > x { t - 1.0 } else { t }
}

/// The HEALPix pixel centres at resolution `n_side` (Gorski et al., ApJ 622, 2005), as
/// `(z = cos theta, phi)`: `12 n_side^2` points of equal area on the sphere.
fn healpix_centres(n_side: usize) -> Vec<(f64, f64)> {
    let ns = n_side as f64;
    let mut out = Vec::with_capacity(12 * n_side * n_side);
    for i in 1..4 * n_side {
        let fi = i as f64;
        if i < n_side || i > 3 * n_side {
            // Polar caps: ring i (or its mirror) has 4 i' pixels.
            let ip = if i < n_side { i } else { 4 * n_side - i };
            let fip = ip as f64;
            let z = 1.0 - fip * fip / (3.0 * ns * ns);
            let z = if i < n_side { z } else { -z };
            for j in 1..=4 * ip {
                out.push((z, core::f64::consts::PI / (2.0 * fip) * (j as f64 - 0.5)));
            }
        } else {
            let z = 4.0 / 3.0 - 2.0 * fi / (3.0 * ns);
            let shift = ((i - n_side + 1) % 2) as f64;
            for j in 1..=4 * n_side {
                out.push((
                    z,
                    core::f64::consts::PI / (2.0 * ns) * (j as f64 - shift / 2.0),
                ));
            }
        }
    }
    out
}

/// A Hopf-fibration grid at resolution `level` (Yershova, Jain, LaValle, Mitchell,
/// "Generating uniform incremental grids on SO(3) using the Hopf fibration", IJRR 29(7),
/// 2010): HEALPix points `(theta, phi)` on the sphere at `n_side = 2^level` times `6 * 2^level`
/// angles `psi` on the circle, `72 * 8^level` rotations,
/// `q = (cos(theta/2) cos(psi/2), cos(theta/2) sin(psi/2), sin(theta/2) cos(phi + psi/2),
/// sin(theta/2) sin(phi + psi/2))`. Levels above 6 (18.9 million rotations) are an error.
///
/// ```
/// use rotkit::uses::sample::hopf_grid;
/// assert_eq!(hopf_grid::<f64>(0)?.len(), 72);
/// assert_eq!(hopf_grid::<f64>(1)?.len(), 576);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn hopf_grid<T: Real>(level: u32) -> Result<Vec<UnitQuaternion<T>>> {
    if level > 6 {
        return Err(Error::TooLarge {
            what: "Hopf grid level",
            value: level as f64,
            limit: 6.0,
        });
    }
    let n_side = 1usize << level;
    let n_psi = 6 * n_side;
    let sphere = healpix_centres(n_side);
    let mut out = Vec::with_capacity(sphere.len() * n_psi);
    for &(z, phi) in &sphere {
        // Half-angle cosines and sines of theta from z = cos theta, without acos.
        let (ch, sh) = (((1.0 + z) / 2.0).sqrt(), ((1.0 - z) / 2.0).sqrt());
        for k in 0..n_psi {
            let psi = core::f64::consts::TAU * (k as f64 + 0.5) / n_psi as f64;
            let c = |x: f64| T::from_f64(x);
            let (sp, cp) = c(psi / 2.0).sin_cos();
            let (sq, cq) = c(phi + psi / 2.0).sin_cos();
            let (ch, sh) = (c(ch), c(sh));
            let q = UnitQuaternion::new_normalize(ch * cp, ch * sp, sh * cq, sh * sq)?;
            out.push(q.canonical());
        }
    }
    Ok(out)
}

/// The smallest rotation angle between two members of a set (radians); an error for fewer than
/// two rotations. `O(n^2)`: a second for 30 000 rotations.
///
/// ```
/// use rotkit::{uses::sample::min_separation, UnitQuaternion, UnitVector3};
/// let z: UnitVector3 = UnitVector3::z_axis();
/// let set = [UnitQuaternion::identity(), UnitQuaternion::from_axis_angle(z, 0.5)];
/// assert!((min_separation(&set)? - 0.5).abs() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn min_separation<T: Real>(set: &[UnitQuaternion<T>]) -> Result<T> {
    if set.len() < 2 {
        return Err(Error::EmptyInput {
            what: "pairs of rotations (need at least two)",
        });
    }
    let mut best = (0, 1, T::ZERO);
    for i in 0..set.len() {
        for j in i + 1..set.len() {
            // The largest |q_i . q_j| is the closest pair (the angle is 2 acos |dot|).
            let d = set[i].dot(set[j]).abs();
            if d > best.2 {
                best = (i, j, d);
            }
        }
    }
    Ok(set[best.0].angle_to(set[best.1]))
}

/// The covering radius of `set` estimated on `probes`: the largest, over the probes, of the
/// rotation angle to the nearest member of the set (radians). A lower bound of the true
/// covering radius that tightens as the probes get denser; use many uniform random probes, or
/// [`super_fibonacci`] with a different count. Errors for an empty set or no probes.
///
/// ```
/// use rotkit::uses::sample::{covering_radius, super_fibonacci};
/// let set = super_fibonacci::<f64>(200);
/// let probes = super_fibonacci::<f64>(5003);
/// let r = covering_radius(&set, &probes)?;
/// assert!(r.to_degrees() > 20.0 && r.to_degrees() < 60.0);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn covering_radius<T: Real>(
    set: &[UnitQuaternion<T>],
    probes: &[UnitQuaternion<T>],
) -> Result<T> {
    if set.is_empty() {
        return Err(Error::EmptyInput {
            what: "rotations in the set",
        });
    }
    if probes.is_empty() {
        return Err(Error::EmptyInput {
            what: "probe rotations",
        });
    }
    let mut worst = (0, 0, T::ONE + T::ONE);
    for (pi, p) in probes.iter().enumerate() {
        let (mut best_j, mut best) = (0, T::ZERO);
        for (j, q) in set.iter().enumerate() {
            let d = p.dot(*q).abs();
            if d > best {
                (best_j, best) = (j, d);
            }
        }
        if best < worst.2 {
            worst = (pi, best_j, best);
        }
    }
    Ok(probes[worst.0].angle_to(set[worst.1]))
}

#[cfg(feature = "rand")]
mod random {
    use super::*;
    use crate::{RotationVector, UnitVector3, Vector3};
    use rand::Rng;
    use rand::distr::Distribution;

    /// Uniformly distributed rotations (the Haar measure), by Shoemake's method ("Uniform
    /// random rotations", Graphics Gems III, 1992): from three uniform numbers `u1, u2, u3`,
    /// `q = (sqrt(1-u1) sin 2 pi u2, sqrt(1-u1) cos 2 pi u2, sqrt(u1) sin 2 pi u3,
    /// sqrt(u1) cos 2 pi u3)`. Reproducible with a seeded generator.
    ///
    /// ```
    /// use rand::{SeedableRng, distr::Distribution, rngs::StdRng};
    /// use rotkit::{uses::sample::UniformRotation, UnitQuaternion};
    /// let mut rng = StdRng::seed_from_u64(7);
    /// let q: UnitQuaternion = UniformRotation.sample(&mut rng);
    /// assert!(q.angle() <= std::f64::consts::PI);
    /// ```
    #[derive(Clone, Copy, Debug, Default)]
    pub struct UniformRotation;

    fn uniform<T: Real, R: Rng + ?Sized>(rng: &mut R) -> T {
        T::from_f64(rng.random::<f64>())
    }

    impl<T: Real> Distribution<UnitQuaternion<T>> for UniformRotation {
        fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> UnitQuaternion<T> {
            let (u1, u2, u3): (T, T, T) = (uniform(rng), uniform(rng), uniform(rng));
            let tau = T::PI + T::PI;
            let (a, b) = ((T::ONE - u1).sqrt(), u1.sqrt());
            let (s2, c2) = (tau * u2).sin_cos();
            let (s3, c3) = (tau * u3).sin_cos();
            UnitQuaternion::new_normalize(a * s2, a * c2, b * s3, b * c3)
                .unwrap_or(UnitQuaternion::IDENTITY)
        }
    }

    /// Rotations distributed uniformly (by the Haar measure) over the ball of rotations within
    /// `max_angle` of `center`: a uniform axis, an angle with density proportional to
    /// `1 - cos t` on `[0, max_angle]` (inverted by bisection on its CDF `t - sin t`), and
    /// `center * exp(t n)`.
    ///
    /// ```
    /// use rand::{SeedableRng, distr::Distribution, rngs::StdRng};
    /// use rotkit::{uses::sample::RotationsNear, UnitQuaternion};
    /// let center: UnitQuaternion = UnitQuaternion::identity();
    /// let d = RotationsNear::new(center, 0.1)?;
    /// let mut rng = StdRng::seed_from_u64(1);
    /// let q: UnitQuaternion = d.sample(&mut rng);
    /// assert!(q.angle_to(center) <= 0.1 + 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[derive(Clone, Copy, Debug)]
    pub struct RotationsNear<T = f64> {
        center: UnitQuaternion<T>,
        max_angle: T,
    }

    impl<T: Real> RotationsNear<T> {
        /// The ball of radius `max_angle` (radians, in `(0, pi]`) about `center`.
        ///
        /// ```
        /// use rotkit::{uses::sample::RotationsNear, UnitQuaternion};
        /// assert!(RotationsNear::new(UnitQuaternion::<f64>::identity(), 4.0).is_err());
        /// ```
        pub fn new(center: UnitQuaternion<T>, max_angle: T) -> Result<Self> {
            if !(max_angle > T::ZERO && max_angle <= T::PI) {
                return Err(Error::OutOfRange {
                    what: "maximum angle",
                    value: max_angle.to_f64(),
                    low: 0.0,
                    high: core::f64::consts::PI,
                });
            }
            Ok(Self { center, max_angle })
        }
    }

    impl<T: Real> Distribution<UnitQuaternion<T>> for RotationsNear<T> {
        fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> UnitQuaternion<T> {
            // A uniform axis: a normalised Gaussian-free method (uniform z and azimuth).
            let z = T::TWO * uniform::<T, R>(rng) - T::ONE;
            let phi = (T::PI + T::PI) * uniform::<T, R>(rng);
            let r = (T::ONE - z * z).max(T::ZERO).sqrt();
            let (sp, cp) = phi.sin_cos();
            let axis = UnitVector3::new_unchecked(Vector3::new(r * cp, r * sp, z));
            // Invert F(t) = (t - sin t) / (T - sin T) by bisection (monotone, 60 halvings).
            let cdf = |t: T| t - t.sin();
            let target = uniform::<T, R>(rng) * cdf(self.max_angle);
            let (mut lo, mut hi) = (T::ZERO, self.max_angle);
            for _ in 0..60 {
                let mid = (lo + hi) * T::HALF;
                if cdf(mid) < target {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            let t = (lo + hi) * T::HALF;
            self.center * RotationVector::new_unchecked(axis.into_inner() * t).to_quaternion()
        }
    }
}

#[cfg(feature = "rand")]
pub use random::{RotationsNear, UniformRotation};
