//! Interpolation of planar displacements: along the constant-velocity screw path (a rotation
//! about the fixed pole of the relative displacement), and with a chosen origin.

use crate::{Displacement2, Real, Vector2};

impl<T: Real> Displacement2<T> {
    /// The displacement a fraction `s` of the way from `self` to `other` along the
    /// constant-velocity screw path: `exp(s log(other self^-1)) self`.
    ///
    /// The relative displacement `other self^-1` is a rotation about its pole (or a
    /// translation), and the path turns about that fixed pole at a constant rate, the shorter
    /// way round (by `+pi` for exactly opposite orientations): every point of the body moves on
    /// a circular arc about the pole (or all on parallel straight lines). It equals
    /// `self exp(s log(self^-1 other))`, so it does not depend on the frame the displacements
    /// are written in, nor on the choice of body reference point. `s` outside `[0, 1]`
    /// extrapolates.
    ///
    /// ```
    /// use rotkit::{Displacement2, Pole, Vector2};
    /// use std::f64::consts::FRAC_PI_2;
    /// let a = Displacement2::identity();
    /// let b = Displacement2::from_rotation_about(Vector2::new(0.0, 1.0), FRAC_PI_2)?;
    /// let mid = a.interpolate(b, 0.5);
    /// // Half way: an eighth turn about the same pole.
    /// let Pole::Rotation { center, angle } = mid.to_pole()? else { unreachable!() };
    /// assert!((center - Vector2::new(0.0, 1.0)).norm() < 1e-15);
    /// assert!((angle - FRAC_PI_2 / 2.0).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn interpolate(self, other: Self, s: T) -> Self {
        (other * self.inverse()).powf(s) * self
    }

    /// Interpolation with a chosen origin `O` (the lecture's "obvious idea 2"): the relative
    /// displacement `other self^-1` is written as a rotation about `O` by `theta` and then a
    /// translation `d` ([`to_pose_about`](Self::to_pose_about)), and the path takes `s theta`
    /// and `s d`. The body point that starts at `O` moves on a straight line at constant speed
    /// while the body turns at a constant rate (the shorter way round).
    ///
    /// The path depends on `O`: with `O` at the pole it is the screw path of
    /// [`interpolate`](Self::interpolate); with `O` at `self`'s translation (the body origin)
    /// it is [`lerp`](Self::lerp), the linear interpolation of `(dx, dy, theta)`.
    ///
    /// ```
    /// use rotkit::{Displacement2, Vector2};
    /// let a = Displacement2::from_pose(0.0, 0.0, 0.0)?;
    /// let b = Displacement2::from_pose(2.0, 0.0, 1.0)?;
    /// let o = Vector2::new(5.0, 5.0);
    /// let mid = a.interpolate_about(b, 0.5, o);
    /// // The point at O is half way along its straight path.
    /// let expected = o.lerp(b.transform_point(o), 0.5);
    /// assert!((mid.transform_point(o) - expected).norm() < 1e-14);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn interpolate_about(self, other: Self, s: T, origin: Vector2<T>) -> Self {
        let rel = other * self.inverse();
        let [dx, dy, theta] = rel.to_pose_about(origin);
        let r = crate::Rotation2::from_angle(theta * s);
        // Rotate about O by s theta, then translate by s d: t = s d + (I - R) O.
        let step = Self::new(r, Vector2::new(dx, dy) * s + r.one_minus_apply(origin));
        step * self
    }

    /// Linear interpolation of `(dx, dy, theta)`: the translation moves on a straight line and
    /// the angle changes at a constant rate (the shorter way round). This is
    /// [`interpolate_about`](Self::interpolate_about) with `O` at `self`'s translation; unlike
    /// the screw path it depends on the choice of body reference point.
    ///
    /// ```
    /// use rotkit::Displacement2;
    /// let a: Displacement2 = Displacement2::from_pose(0.0, 0.0, 3.0)?;
    /// let b = Displacement2::from_pose(4.0, 2.0, -3.0)?;
    /// let [dx, dy, theta] = a.lerp(b, 0.5).to_pose();
    /// assert!((dx - 2.0).abs() < 1e-15 && (dy - 1.0).abs() < 1e-15);
    /// assert!((theta.abs() - std::f64::consts::PI).abs() < 1e-15); // through pi
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn lerp(self, other: Self, s: T) -> Self {
        let r = self.rotation().slerp(other.rotation(), s);
        Self::new(r, self.translation().lerp(other.translation(), s))
    }
}
