//! Differential rotations and angular velocity (the lecture's "Rodrigues's formula for
//! differential rotations").

use crate::{Matrix3, Real, RotationVector, UnitQuaternion, Vector3};

/// An angular velocity `w = n * (angular speed)`, radians per unit time.
///
/// For a differential rotation `rot(n, dt)` Rodrigues's formula reduces to `x' = (I + dt N) x`,
/// so `dx = w x x dt`: differential rotations are vectors, they scale and add.
///
/// ```
/// use rotkit::{AngularVelocity, Vector3};
/// let w = AngularVelocity::new(Vector3::new(0.0, 0.0, 2.0));
/// assert_eq!(w.point_velocity(Vector3::X), Vector3::new(0.0, 2.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(transparent)]
pub struct AngularVelocity<T = f64>(pub Vector3<T>);

impl<T: Real> AngularVelocity<T> {
    /// From the vector `n * speed`.
    ///
    /// ```
    /// let w = rotkit::AngularVelocity::new(rotkit::Vector3::new(1.0, 0.0, 0.0));
    /// assert_eq!(w.vector().x, 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(w: Vector3<T>) -> Self {
        Self(w)
    }

    /// The vector `n * speed`.
    ///
    /// ```
    /// assert_eq!(rotkit::AngularVelocity::<f64>::default().vector(), rotkit::Vector3::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub const fn vector(self) -> Vector3<T> {
        self.0
    }

    /// The velocity of a point rotating about the origin: `w x x`.
    ///
    /// ```
    /// use rotkit::{AngularVelocity, Vector3};
    /// let w = AngularVelocity::new(Vector3::new(1.0, 0.0, 0.0));
    /// assert_eq!(w.point_velocity(Vector3::Y), Vector3::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn point_velocity(self, x: Vector3<T>) -> Vector3<T> {
        self.0.cross(x)
    }

    /// The first-order displacement of a point over `dt`: `dx = w x x dt`.
    ///
    /// ```
    /// use rotkit::{AngularVelocity, Vector3};
    /// let w = AngularVelocity::new(Vector3::new(0.0, 0.0, 1.0));
    /// assert_eq!(w.displacement(Vector3::X, 0.5), Vector3::new(0.0, 0.5, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn displacement(self, x: Vector3<T>, dt: T) -> Vector3<T> {
        self.0.cross(x) * dt
    }

    /// The first-order rotation matrix over `dt`, `I + dt N`: a rotation only to first order
    /// (its columns have length `sqrt(1 + O(dt^2))`), which is why it is a [`Matrix3`].
    ///
    /// ```
    /// use rotkit::{AngularVelocity, Matrix3, Vector3};
    /// let m = AngularVelocity::new(Vector3::new(0.0, 0.0, 1.0)).first_order_matrix(1e-3);
    /// assert_eq!(m.get(1, 0), 1e-3);
    /// ```
    #[must_use]
    pub fn first_order_matrix(self, dt: T) -> Matrix3<T> {
        Matrix3::IDENTITY + (self.0 * dt).hat()
    }

    /// The exact rotation after turning at this constant rate for `dt`: `exp(w dt)`.
    ///
    /// ```
    /// use rotkit::{AngularVelocity, Vector3};
    /// let w = AngularVelocity::new(Vector3::new(0.0, 0.0, std::f64::consts::PI));
    /// let q = w.rotation_after(0.5);
    /// assert!((q.angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn rotation_after(self, dt: T) -> UnitQuaternion<T> {
        RotationVector::new_unchecked(self.0 * dt).to_quaternion()
    }
}

impl<T: Real> From<Vector3<T>> for AngularVelocity<T> {
    fn from(v: Vector3<T>) -> Self {
        Self(v)
    }
}

impl<T: Real> From<AngularVelocity<T>> for Vector3<T> {
    /// The vector `n * speed` (as [`AngularVelocity::vector`]): the form the motion functions
    /// take and return.
    fn from(w: AngularVelocity<T>) -> Self {
        w.0
    }
}
