//! The screw form of a displacement (Chasles's theorem) and the unit dual quaternion: the
//! forms built on the rotation's axis, apart from the rest of [`Displacement3`].

use super::*;

/// The screw form of a spatial displacement (Chasles's theorem: every rigid displacement is a
/// rotation about an axis combined with a translation along that axis), or a pure translation,
/// which has no axis. The spatial counterpart of the planar [`Pole`](crate::Pole).
///
/// [`Displacement3::to_screw`] returns `Translation` exactly when the rotation is the identity,
/// and otherwise the axis, accurate however small the angle (the axis then lies far away, at a
/// distance `|t_perp| / (2 sin(angle/2))`).
///
/// ```
/// use rotkit::{Displacement3, Screw, UnitQuaternion, Vector3};
/// let slide = Displacement3::from_translation(Vector3::new(1.0, 2.0, 3.0));
/// assert_eq!(slide.to_screw()?, Screw::Translation(Vector3::new(1.0, 2.0, 3.0)));
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: Real + serde::Serialize",
        deserialize = "T: Real + serde::Deserialize<'de>"
    ))
)]
pub enum Screw<T = f64> {
    /// A rotation by `angle` about the line through `point` along `axis`, with a translation by
    /// `translation` along `axis` (the pitch times the angle).
    Rotation {
        /// The direction of the screw axis.
        axis: UnitVector3<T>,
        /// A point of the axis; on output the one nearest the origin.
        point: Vector3<T>,
        /// The rotation angle, radians; on output in `(0, pi]`.
        angle: T,
        /// The translation along `axis`.
        translation: T,
    },
    /// A pure translation by the given vector.
    Translation(Vector3<T>),
}

impl<T: Real> Displacement3<T> {
    /// The screw form (Chasles's theorem; Murray, Li, Sastry 1994, section 2.2): a rotation by
    /// the angle in `(0, pi]` about the axis through the point nearest the origin, with the
    /// translation `n . t` along it; or [`Screw::Translation`] when the rotation is exactly the
    /// identity.
    ///
    /// The point solves `(I - R) p = t_perp` in the plane normal to the axis `n`:
    /// `p = (t_perp + cot(angle/2) (n x t)) / 2`, with `t_perp = (n x t) x n` and
    /// `cot(angle/2) = q_w / |q_v|` from the quaternion: no cancellation near 0 or pi.
    ///
    /// Error: [`Error::PoleOverflow`] when the point lies beyond the largest finite number (a
    /// tiny angle with a large translation across the axis).
    ///
    /// ```
    /// use rotkit::{Displacement3, Screw, Twist3, UnitVector3, Vector3};
    /// use std::f64::consts::PI;
    /// // A half turn about z followed by (0, 2, 1): a half turn about the line x = 0, y = 1,
    /// // with a translation of 1 along z.
    /// let d = Displacement3::from_parts(
    ///     rotkit::UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), PI),
    ///     Vector3::new(0.0, 2.0, 1.0),
    /// )?;
    /// let Screw::Rotation { axis, point, angle, translation } = d.to_screw()? else { unreachable!() };
    /// assert!((point - Vector3::Y).norm() < 1e-15 && (angle - PI).abs() < 1e-15);
    /// assert!((axis.into_inner() - Vector3::Z).norm() < 1e-15 && translation == 1.0);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn to_screw(self) -> Result<Screw<T>> {
        let q = self.rotation.canonical();
        let qv = q.vector();
        let t = self.translation;
        if qv == Vector3::ZERO {
            return Ok(Screw::Translation(t));
        }
        let s = qv.norm();
        let n = direction(qv);
        let angle = T::TWO * s.atan2(q.w());
        // Large translations are scaled by a power of two (exact) to a largest component in
        // [1, 2), so that n x t and (n x t) x n (up to sqrt 2 |t_i|) cannot overflow.
        // Tiny ones likewise (up), so that the products in n x t are not subnormal (their
        // absolute rounding, divided by a small angle, would spoil the point).
        let big = t.max_abs() > T::ONE;
        let tiny = t != Vector3::ZERO && t.max_abs() < T::MIN_POSITIVE / T::EPSILON;
        let at = |sc: T| {
            let ts = t * sc;
            let nt = n.cross(ts);
            let perp = nt.cross(n);
            let h = nt * T::HALF;
            // cot(angle/2) (n x t) / 2, ordered so that an intermediate overflows only when the
            // point itself does.
            let k = if big {
                h * (q.w() / s)
            } else {
                (h / s) * q.w()
            };
            ((perp * T::HALF + k) / sc, perp, ts)
        };
        let mut sc = if big || tiny {
            t.max_abs().pow2_recip()
        } else {
            T::ONE
        };
        let (mut point, mut perp, mut ts) = at(sc);
        if tiny && !point.is_finite() {
            // h / s overflowed for a rotation below 1 / MAX: unscaled, it does not.
            sc = T::ONE;
            (point, perp, ts) = at(sc);
        }
        if !point.is_finite() {
            return Err(Error::PoleOverflow {
                angle: angle.to_f64(),
                translation: (perp.norm() / sc).to_f64(),
            });
        }
        let along = n.dot(ts) / sc;
        if !along.is_finite() {
            return Err(Error::NotFinite {
                what: "translation along the screw axis (overflow)",
            });
        }
        Ok(Screw::Rotation {
            axis: UnitVector3::new_unchecked(n),
            point,
            angle,
            translation: along,
        })
    }

    /// From the screw form: the rotation by `angle` about the line through `point` along `axis`
    /// (any point of the line), then the translation by `translation` along `axis`:
    /// `t = (I - R) point + translation axis`, with `I - R` in half-angle form
    /// (`-2 q_w (q_v x p) - 2 q_v x (q_v x p)`) so that small angles keep full accuracy.
    ///
    /// Errors: a non-finite number, or a translation that overflows.
    ///
    /// ```
    /// use rotkit::{Displacement3, Screw, UnitVector3, Vector3};
    /// let screw = Screw::Rotation {
    ///     axis: UnitVector3::z_axis(),
    ///     point: Vector3::new(1.0, 0.0, 0.0),
    ///     angle: std::f64::consts::PI,
    ///     translation: 2.0,
    /// };
    /// let d = Displacement3::from_screw(screw)?;
    /// assert!((d.transform_point(Vector3::ZERO) - Vector3::new(2.0, 0.0, 2.0)).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_screw(screw: Screw<T>) -> Result<Self> {
        match screw {
            Screw::Translation(t) if t.is_finite() => Ok(Self::from_translation(t)),
            Screw::Translation(_) => Err(Error::NotFinite {
                what: "translation",
            }),
            Screw::Rotation {
                axis,
                point,
                angle,
                translation,
            } => {
                if !(point.is_finite() && translation.is_finite()) {
                    return Err(Error::NotFinite {
                        what: "screw point or translation",
                    });
                }
                if !(angle.is_finite() && axis.into_inner().is_finite()) {
                    return Err(Error::NotFinite {
                        what: "screw axis or angle",
                    });
                }
                let q = UnitQuaternion::from_axis_angle(axis, angle);
                let qv = q.vector();
                // A large point is scaled by a power of two (exact) to a largest component in
                // [1, 2): qv x p and qv x (qv x p) cannot overflow then.
                let big = point.max_abs() > T::ONE;
                let sc = if big {
                    point.max_abs().pow2_recip()
                } else {
                    T::ONE
                };
                let ps = point * sc;
                let c = qv.cross(ps);
                let ts = c * (-T::TWO * q.w()) - qv.cross(c) * T::TWO;
                let t = ts / sc + axis.into_inner() * translation;
                if !t.is_finite() {
                    return Err(Error::NotFinite {
                        what: "translation (overflow)",
                    });
                }
                Ok(Self::new(q, t))
            }
        }
    }

    /// The unit dual quaternion `q_r + eps q_d` with `q_d = t q_r / 2`, as 8 numbers: the real
    /// part `w, x, y, z` (canonical, `w >= 0`), then the dual part `w, x, y, z`.
    ///
    /// ```
    /// use rotkit::{Displacement3, Vector3};
    /// let dq = Displacement3::from_translation(Vector3::new(2.0, 0.0, 0.0)).to_dual_quaternion();
    /// assert_eq!(dq, [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn to_dual_quaternion(self) -> [T; 8] {
        let q = self.rotation.canonical();
        let (w, v) = (q.w(), q.vector());
        let t = self.translation * T::HALF;
        // (0, t) (w, v) = (-t . v, w t + t x v).
        let d = t * w + t.cross(v);
        [w, v.x, v.y, v.z, -t.dot(v), d.x, d.y, d.z]
    }

    /// From a unit dual quaternion (real `w, x, y, z`, then dual `w, x, y, z`), validated to the
    /// [default tolerance](crate::spatial::matrix::default_orthonormality_tolerance): the real
    /// part of unit length, and orthogonal to the dual part
    /// (`|q_r . q_d| <= tolerance |q_r| |q_d|`). The real part is then normalised and
    /// `t = 2 vec(q_d q_r*)`.
    ///
    /// Errors: [`Error::NotFinite`], [`Error::OutOfRange`] with the real part's norm or the
    /// normalised dot product and the accepted range.
    ///
    /// ```
    /// use rotkit::{Displacement3, Twist3};
    /// let d = Displacement3::exp(Twist3::from_array([0.1, 0.2, 0.3, 1.0, 2.0, 3.0]));
    /// let back = Displacement3::from_dual_quaternion(d.to_dual_quaternion())?;
    /// assert!((back.translation() - d.translation()).norm() < 1e-15);
    /// assert!(Displacement3::from_dual_quaternion([2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]).is_err());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_dual_quaternion(dq: [T; 8]) -> Result<Self> {
        Self::from_dual_quaternion_with_tolerance(dq, default_orthonormality_tolerance())
    }

    /// As [`from_dual_quaternion`](Self::from_dual_quaternion) with a tolerance of your choice
    /// (on `| |q_r| - 1 |` and on `|q_r . q_d| / (|q_r| |q_d|)`).
    ///
    /// ```
    /// use rotkit::Displacement3;
    /// let dq = [1.0001, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0];
    /// assert!(Displacement3::from_dual_quaternion_with_tolerance(dq, 1e-6).is_err());
    /// assert!(Displacement3::from_dual_quaternion_with_tolerance(dq, 1e-3).is_ok());
    /// ```
    pub fn from_dual_quaternion_with_tolerance(dq: [T; 8], tolerance: T) -> Result<Self> {
        if !dq.iter().all(|x| x.is_finite()) {
            return Err(Error::NotFinite {
                what: "dual quaternion",
            });
        }
        let qr = UnitQuaternion::from_wxyz([dq[0], dq[1], dq[2], dq[3]])?;
        let norm = |a: &[T]| {
            let m = a.iter().fold(T::ZERO, |m, x| m.max(x.abs()));
            if m == T::ZERO {
                return T::ZERO;
            }
            let p = m.pow2_recip();
            a.iter()
                .fold(T::ZERO, |s, x| s + (*x * p) * (*x * p))
                .sqrt()
                / p
        };
        let nr = norm(&dq[..4]);
        let dev = (nr - T::ONE).abs();
        if !within_tolerance(dev, tolerance)? {
            return Err(Error::OutOfRange {
                what: "norm of the dual quaternion's real part",
                value: nr.to_f64(),
                low: (T::ONE - tolerance).to_f64(),
                high: (T::ONE + tolerance).to_f64(),
            });
        }
        let nd = norm(&dq[4..]);
        // q_d scaled with the real part's normalisation.
        let d = [dq[4] / nr, dq[5] / nr, dq[6] / nr, dq[7] / nr];
        let (w, v) = (qr.w(), qr.vector());
        if nd > T::ZERO {
            let (dw, dv) = (d[0], Vector3::new(d[1], d[2], d[3]));
            let dot = w * dw + v.dot(dv);
            let cos = dot / (nd / nr);
            // A subnormal dual part carries absolute rounding errors of the smallest
            // subnormal (MIN_POSITIVE eps) per entry, whatever its cosine: 16 of them allowed.
            let floor = T::from_f64(16.0) * T::MIN_POSITIVE * T::EPSILON;
            if !within_tolerance(cos.abs(), tolerance)? && dot.abs() > floor {
                return Err(Error::OutOfRange {
                    what: "q_r . q_d / (|q_r| |q_d|) of the dual quaternion",
                    value: cos.to_f64(),
                    low: (-tolerance).to_f64(),
                    high: tolerance.to_f64(),
                });
            }
        }
        let (dw, dv) = (d[0], Vector3::new(d[1], d[2], d[3]));
        // t = 2 vec(q_d q_r*) = 2 (w dv - dw v + v x dv); its scalar part, q_r . q_d, is dropped.
        let t = (dv * w - v * dw + v.cross(dv)) * T::TWO;
        if !t.is_finite() {
            return Err(Error::NotFinite {
                what: "translation (overflow)",
            });
        }
        Ok(Self::new(qr, t))
    }
}
