//! [`Mrp`]: modified Rodrigues parameters, `p = n tan(theta / 4)`.

use crate::{Error, Real, Result, UnitQuaternion, Vector3};

/// A rotation as modified Rodrigues parameters `p = n tan(theta / 4) = u / (1 + w)`.
///
/// Any finite vector is a rotation; `p` and its shadow `-p / |p|^2` are the same rotation.
/// Conversions *to* MRPs take the shadow set so that `|p| <= 1` (`theta <= pi`).
///
/// ```
/// use rotkit::{Mrp, UnitQuaternion, UnitVector3};
/// let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::PI);
/// assert_eq!(Mrp::from_quaternion(q).vector().z, 1.0); // tan(pi/4)
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[repr(transparent)]
pub struct Mrp<T = f64>(Vector3<T>);

impl<T: Real> Mrp<T> {
    /// From a vector; an error if it is not finite.
    ///
    /// ```
    /// assert!(rotkit::Mrp::new(rotkit::Vector3::new(0.1, 0.2, 0.3)).is_ok());
    /// ```
    pub fn new(p: Vector3<T>) -> Result<Self> {
        if p.is_finite() {
            Ok(Self(p))
        } else {
            Err(Error::NotFinite { what: "MRP" })
        }
    }

    /// From a vector the caller knows to be finite.
    ///
    /// ```
    /// let p = rotkit::Mrp::new_unchecked(rotkit::Vector3::new(0.1, 0.0, 0.0));
    /// assert_eq!(p.vector().x, 0.1);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new_unchecked(p: Vector3<T>) -> Self {
        Self(p)
    }

    /// The identity, `p = 0`.
    ///
    /// ```
    /// assert_eq!(rotkit::Mrp::<f64>::identity().vector(), rotkit::Vector3::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub fn identity() -> Self {
        Self(Vector3::ZERO)
    }

    /// The parameters `p`.
    ///
    /// ```
    /// assert_eq!(rotkit::Mrp::<f64>::identity().vector().x, 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn vector(&self) -> Vector3<T> {
        self.0
    }

    /// The shadow parameters `-p / |p|^2`, the same rotation; `None` when they are not
    /// representable (the zero vector has no shadow, and one shorter than `1 / sqrt(MAX)` has
    /// an infinite one).
    ///
    /// ```
    /// let p = rotkit::Mrp::new(rotkit::Vector3::new(2.0, 0.0, 0.0))?;
    /// assert_eq!(p.shadow().unwrap().vector().x, -0.5);
    /// assert!(rotkit::Mrp::<f64>::identity().shadow().is_none());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn shadow(&self) -> Option<Self> {
        let n = self.0.norm();
        if n == T::ZERO {
            return None;
        }
        let s = -(self.0 / n) / n;
        s.is_finite().then_some(Self(s))
    }

    /// The quaternion `((1 - |p|^2), 2 p) / (1 + |p|^2)`, computed from the short member of
    /// `{p, shadow}` so that nothing overflows.
    ///
    /// ```
    /// let p = rotkit::Mrp::new(rotkit::Vector3::new(0.0, 0.0, 1.0))?;
    /// assert_eq!(p.to_quaternion().to_wxyz(), [0.0, 0.0, 0.0, 1.0]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn to_quaternion(&self) -> UnitQuaternion<T> {
        // Any |p| > 1 has a finite shadow, shorter than 1.
        let p = match self.shadow() {
            Some(s) if self.0.norm() > T::ONE => s.0,
            _ => self.0,
        };
        let n2 = p.norm_squared();
        let d = T::ONE / (T::ONE + n2);
        let u = p * (T::TWO * d);
        UnitQuaternion::from_wxyz_unchecked([(T::ONE - n2) * d, u.x, u.y, u.z])
    }

    /// The MRPs of a quaternion, `u / (1 + w)` with the canonical sign `w >= 0` (so `|p| <= 1`).
    ///
    /// ```
    /// use rotkit::{Mrp, UnitQuaternion};
    /// assert_eq!(Mrp::from_quaternion(UnitQuaternion::<f64>::identity()).vector().norm(), 0.0);
    /// ```
    #[must_use]
    pub fn from_quaternion(q: UnitQuaternion<T>) -> Self {
        let q = q.canonical();
        Self(q.vector() / (T::ONE + q.w()))
    }

    /// The inverse, `-p`.
    ///
    /// ```
    /// let p = rotkit::Mrp::new(rotkit::Vector3::new(0.1, 0.0, 0.0))?;
    /// assert_eq!(p.inverse().vector().x, -0.1);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(&self) -> Self {
        Self(-self.0)
    }
}

impl<T: Real> TryFrom<Vector3<T>> for Mrp<T> {
    type Error = Error;
    fn try_from(v: Vector3<T>) -> Result<Self> {
        Self::new(v)
    }
}

#[cfg(feature = "serde")]
impl<'de, T: Real + serde::Deserialize<'de>> serde::Deserialize<'de> for Mrp<T> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        Self::new(Vector3::<T>::deserialize(d)?).map_err(serde::de::Error::custom)
    }
}
