//! Helpers shared by the test files: a deterministic generator of hard and random inputs.
//! Use it with `mod common;`. Not every test file uses every helper.
#![allow(dead_code)]

use rotkit::{UnitQuaternion, UnitVector3, Vector3};

/// splitmix64 (Steele, Lea, Flood 2014): reproducible inputs without a dependency.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1), 53 random bits.
    pub fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }

    /// A standard normal (Box-Muller).
    pub fn normal(&mut self) -> f64 {
        let (u, v) = (self.next().max(1e-300), self.next());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }

    /// Uniform in the cube [-1, 1)^3.
    pub fn vector(&mut self) -> Vector3 {
        Vector3::new(
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
        )
    }

    /// A uniformly distributed direction (rejection from the cube).
    pub fn unit(&mut self) -> UnitVector3 {
        loop {
            let v = self.vector();
            if v.norm() > 0.1 && v.norm() < 1.0 {
                return UnitVector3::from_vector(v).unwrap();
            }
        }
    }

    /// A uniformly distributed rotation (rejection from the 4-cube).
    pub fn uniform_quaternion(&mut self) -> UnitQuaternion {
        loop {
            let v = [
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            ];
            let n: f64 = v.iter().map(|x| x * x).sum();
            if n > 0.01 && n <= 1.0 {
                return UnitQuaternion::from_wxyz(v).unwrap();
            }
        }
    }

    /// A rotation with a uniform axis and an angle uniform in [0, pi] (more small and large
    /// angles than the Haar measure gives).
    pub fn quaternion(&mut self) -> UnitQuaternion {
        let n = self.unit();
        UnitQuaternion::from_axis_angle(n, self.range(0.0, std::f64::consts::PI))
    }

    /// A rotation by at most `size` radians, about a uniform axis.
    pub fn small(&mut self, size: f64) -> UnitQuaternion {
        let n = self.unit();
        UnitQuaternion::from_axis_angle(n, self.range(0.0, size))
    }

    /// The normalisation of a point uniform in the 4-cube (not uniform on rotations).
    pub fn box_quaternion(&mut self) -> UnitQuaternion {
        UnitQuaternion::from_wxyz([
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
        ])
        .unwrap()
    }
}
