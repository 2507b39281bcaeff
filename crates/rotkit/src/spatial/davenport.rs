//! Davenport angles: rotations about three arbitrary axes, the first and second and the second
//! and third orthogonal (scipy's `from_davenport` / `as_davenport`).

use crate::spatial::atan::{atan2, hypot};
use crate::spatial::euler::{
    Frame, GimbalLock, LockPolicy, apply_policy, check_hint, narrower_than_f64, outer_angles,
    wrap_angle,
};
use crate::{Error, Real, Result, UnitQuaternion, UnitVector3};

/// Three rotation axes for Davenport angles, with `n1 . n2 = 0` and `n2 . n3 = 0`, and a frame:
/// extrinsic `R = R(n3, c) R(n2, b) R(n1, a)`, intrinsic `R = R(n1, a) R(n2, b) R(n3, c)`.
///
/// Euler angles are the special case of coordinate axes. Extraction follows Shuster and
/// Markley, "Generalization of Euler angles", J. Astronaut. Sci. 51(2), 2003: with `lambda` the
/// angle from `n1` to `n3` about `n2`, `R(n2, -lambda) R` is a proper Euler sequence about `n1`,
/// `n2`, `n1`, solved by the same half-angle method as
/// [`EulerAngles::from_quaternion`](crate::EulerAngles::from_quaternion).
///
/// Accuracy (tests/euler_accuracy.rs, against a 192-bit reference): on exactly orthogonal
/// axes the angles reproduce the rotation within 4 eps (measured 2.8). Axes computed in
/// floating point are orthogonal only to a few eps: [`new`](Self::new) accepts them up to
/// 4 eps and makes the first and third exactly orthogonal to the second (to rounding), so the
/// angles and the rotation built from them use the same axes; on such general axes the
/// measured worst is 4.3 eps (the frame change of the method rounds once more).
///
/// ```
/// use rotkit::{DavenportAxes, Frame, UnitQuaternion, UnitVector3};
/// let n1: UnitVector3 = UnitVector3::new(1.0, 1.0, 0.0)?;
/// let n2 = UnitVector3::z_axis();
/// let n3 = UnitVector3::new(1.0, -1.0, 0.0)?;
/// let axes = DavenportAxes::new([n1, n2, n3], Frame::Extrinsic)?;
/// let q = axes.to_quaternion([0.3, 1.0, -0.2]);
/// let (angles, _lock) = axes.from_quaternion(q);
/// assert!((angles[0] - 0.3).abs() < 1e-14 && (angles[1] - 1.0).abs() < 1e-14);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DavenportAxes<T = f64> {
    axes: [UnitVector3<T>; 3],
    frame: Frame,
    // (lambda, sin, cos(lambda / 2)) of the extrinsic order: derived from the axes once, not
    // at every extraction (an atan2 and a sin_cos).
    turn: [T; 3],
}

impl<T: Real> DavenportAxes<T> {
    /// Checks that `n1 . n2` and `n2 . n3` are zero to within `4 eps`; an
    /// [`Error::AxesNotOrthogonal`] says which pair fails and by how much.
    ///
    /// The extraction needs the pairs exactly orthogonal (a dot product `d` would cost about
    /// `2 |d|` radians in the rotation the angles describe): the tolerance admits axes that are
    /// orthogonal up to the rounding of their components (computed with cross products and
    /// normalised), and the accepted first and third axes lose their component along the
    /// second (at most 4 eps) and are renormalised; [`axes`](Self::axes) returns them.
    ///
    /// ```
    /// use rotkit::{DavenportAxes, Frame, UnitVector3};
    /// let (x, z) = (UnitVector3::x_axis(), UnitVector3::z_axis());
    /// let off = UnitVector3::new(1e-9, 1.0, 0.0)?; // n1 . n2 = 1e-9
    /// assert!(DavenportAxes::new([x, off, x], Frame::Extrinsic).is_err());
    /// assert!(DavenportAxes::new([x, UnitVector3::y_axis(), z], Frame::Extrinsic).is_ok());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn new(axes: [UnitVector3<T>; 3], frame: Frame) -> Result<Self> {
        // 4 eps: a few roundings of unit components; each unit of eps in a dot product costs
        // about 2 eps of rotation (see above); past this it would outweigh the extraction's own
        // rounding. Derived from the scalar's eps, so f32 axes get f32's tolerance.
        let tol = T::EPSILON * T::from_f64(4.0);
        for (i, j) in [(0, 1), (1, 2)] {
            let dot = axes[i].into_inner().dot(axes[j].into_inner());
            if dot.abs() > tol {
                return Err(Error::AxesNotOrthogonal {
                    first: i + 1,
                    second: j + 1,
                    dot: dot.to_f64(),
                    tolerance: tol.to_f64(),
                });
            }
        }
        // Accepted axes are made orthogonal to the middle one to rounding (the first and third
        // each lose their component along n2, at most 4 eps, and are renormalised), so that the
        // angles extracted and the rotation built from them use the same, orthogonal, axes: the
        // round trip then holds to the extraction's own bound instead of 2 |d|.
        let n2 = axes[1].into_inner();
        // Axes already orthogonal to within 2 eps are kept as they are, so that the projection
        // is idempotent (a value read back from serde is bit-identical).
        let project = |n: UnitVector3<T>| {
            let v = n.into_inner();
            let d = v.dot(n2);
            if d.abs() <= T::EPSILON * T::TWO {
                return n;
            }
            UnitVector3::from_vector(v - n2 * d).unwrap_or(n)
        };
        let axes = [project(axes[0]), axes[1], project(axes[2])];
        Ok(Self::with_turn(axes, frame))
    }

    // The axes with their turn lambda (the angle from n1 to n3 about n2, extrinsic order).
    fn with_turn(axes: [UnitVector3<T>; 3], frame: Frame) -> Self {
        let [n1, n2, n3] = match frame {
            Frame::Extrinsic => axes,
            Frame::Intrinsic => [axes[2], axes[1], axes[0]],
        };
        let (u1, u2, u3) = (n1.into_inner(), n2.into_inner(), n3.into_inner());
        // Once per set of axes, so libm's atan2 (half an ulp).
        let lambda = u1.cross(u3).dot(u2).atan2(u1.dot(u3));
        let (sh, ch) = (lambda * T::HALF).sin_cos();
        Self {
            axes,
            frame,
            turn: [lambda, sh, ch],
        }
    }

    /// The axes `[n1, n2, n3]`.
    ///
    /// ```
    /// use rotkit::{DavenportAxes, Frame, UnitVector3};
    /// let a: [UnitVector3; 3] = [UnitVector3::z_axis(), UnitVector3::y_axis(), UnitVector3::z_axis()];
    /// assert_eq!(DavenportAxes::new(a, Frame::Intrinsic)?.axes(), a);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub const fn axes(self) -> [UnitVector3<T>; 3] {
        self.axes
    }

    /// The frame (intrinsic or extrinsic).
    ///
    /// ```
    /// use rotkit::{DavenportAxes, Frame, UnitVector3};
    /// let a: [UnitVector3; 3] = [UnitVector3::z_axis(), UnitVector3::y_axis(), UnitVector3::z_axis()];
    /// assert_eq!(DavenportAxes::new(a, Frame::Extrinsic)?.frame(), Frame::Extrinsic);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub const fn frame(self) -> Frame {
        self.frame
    }

    /// The rotation of the angles `[a, b, c]` (applied in that order).
    ///
    /// ```
    /// use rotkit::{DavenportAxes, EulerAngles, Frame, UnitVector3};
    /// let zyz = [UnitVector3::z_axis(), UnitVector3::y_axis(), UnitVector3::z_axis()];
    /// let q = DavenportAxes::new(zyz, Frame::Intrinsic)?.to_quaternion([0.1, 0.2, 0.3]);
    /// let e: EulerAngles = EulerAngles::new([0.1, 0.2, 0.3], "ZYZ".parse()?);
    /// assert!(q.angle_to(e.to_quaternion()) < 1e-16);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn to_quaternion(self, angles: [T; 3]) -> UnitQuaternion<T> {
        let e = |i: usize| UnitQuaternion::from_axis_angle(self.axes[i], angles[i]);
        match self.frame {
            Frame::Intrinsic => e(0) * e(1) * e(2),
            Frame::Extrinsic => e(2) * e(1) * e(0),
        }
    }

    /// The angles of a rotation, first and third in `(-pi, pi]`, the middle in
    /// `[lambda, lambda + pi]` for `lambda <= 0` and `[lambda - pi, lambda]` for `lambda > 0`
    /// (`lambda` the angle from `n1` to `n3` about `n2`), so that Euler axes give Euler ranges
    /// (`[0, pi]` proper, `[-pi/2, pi/2]` Tait-Bryan); and the gimbal lock if the rotation is
    /// exactly at one (the middle angle at an end of its range). At the lock the whole
    /// determined sum or difference is on the first angle and the third is 0, as scipy's
    /// `as_davenport`; [`from_quaternion_with`](Self::from_quaternion_with) chooses otherwise.
    ///
    /// ```
    /// use rotkit::{DavenportAxes, Frame, UnitQuaternion, UnitVector3};
    /// let a = [UnitVector3::x_axis(), UnitVector3::y_axis(), UnitVector3::x_axis()];
    /// let (angles, lock) = DavenportAxes::new(a, Frame::Extrinsic)?.from_quaternion(UnitQuaternion::identity());
    /// assert_eq!((angles, lock.is_some()), ([0.0, 0.0, 0.0], true));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[doc(alias = "as_davenport")]
    #[must_use]
    pub fn from_quaternion(self, q: UnitQuaternion<T>) -> ([T; 3], Option<GimbalLock>) {
        self.extract(q, LockPolicy::First)
    }

    /// As [`from_quaternion`](Self::from_quaternion), with the triple chosen by `policy` (see
    /// [`LockPolicy`]; the alternate of `(a, b, c)` is `(a + pi, 2 lambda - b, c + pi)`); an
    /// error only if the hint of [`LockPolicy::Nearest`] is not finite.
    ///
    /// ```
    /// use rotkit::{DavenportAxes, Frame, LockPolicy, UnitQuaternion, UnitVector3};
    /// let a = [UnitVector3::z_axis(), UnitVector3::y_axis(), UnitVector3::z_axis()];
    /// let axes: DavenportAxes = DavenportAxes::new(a, Frame::Intrinsic)?;
    /// let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.5);
    /// let (split, _) = axes.from_quaternion_with(q, LockPolicy::Split)?;
    /// assert!((split[0] - 0.25).abs() < 1e-15 && (split[2] - 0.25).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_quaternion_with(
        self,
        q: UnitQuaternion<T>,
        policy: LockPolicy<T>,
    ) -> Result<([T; 3], Option<GimbalLock>)> {
        check_hint(policy)?;
        Ok(self.extract(q, policy))
    }

    /// Radians from gimbal lock (the middle angle's distance from the nearer end of its
    /// range), in `[0, pi/2]`, from the half-angle components: relatively accurate near the
    /// lock when `n3 = +-n1` (as [`EulerAngles::lock_distance`](crate::EulerAngles::lock_distance)),
    /// otherwise within a few eps absolute (the turn by `lambda` that makes the axes proper
    /// is rounded, and an exact lock about such axes is found only to that rounding).
    ///
    /// ```
    /// use rotkit::{DavenportAxes, Frame, UnitQuaternion, UnitVector3};
    /// let a = [UnitVector3::z_axis(), UnitVector3::y_axis(), UnitVector3::z_axis()];
    /// let axes: DavenportAxes = DavenportAxes::new(a, Frame::Intrinsic)?;
    /// let q = axes.to_quaternion([0.3, 1e-9, 0.2]);
    /// assert!((axes.lock_distance(q) - 1e-9).abs() < 1e-22);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    #[must_use]
    pub fn lock_distance(self, q: UnitQuaternion<T>) -> T {
        let h = self.half_angles(q);
        let (r_ab, r_cd) = (hypot(h.a, h.b), hypot(h.c, h.d));
        T::TWO * atan2(r_ab.min(r_cd), r_ab.max(r_cd))
    }

    // The proper half-angle form of the rotation, after the turn by -lambda about n2.
    fn half_angles(self, q: UnitQuaternion<T>) -> HalfAngles<T> {
        // Work extrinsically: intrinsic (n1, n2, n3; a, b, c) is extrinsic (n3, n2, n1; c, b, a).
        let [n1, n2] = match self.frame {
            Frame::Extrinsic => [self.axes[0], self.axes[1]],
            Frame::Intrinsic => [self.axes[2], self.axes[1]],
        };
        let (u1, u2) = (n1.into_inner(), n2.into_inner());
        // R(n2, -lambda) R, written in the frame whose x, y axes are n1, n2. The half-angle
        // pair (cos, sin)(lambda / 2) is kept: adding lambda back through the same pair
        // undoes exactly the rotation applied, not the slightly different one of lambda.
        let [lambda, sh, ch] = self.turn;
        let pre = UnitQuaternion::from_wxyz_unchecked([ch, -sh * u2.x, -sh * u2.y, -sh * u2.z]);
        let q1 = pre * q;
        let v = q1.vector();
        let u12 = u1.cross(u2);
        // Extrinsic x, y, x on (w, x, y, z): the half-angle form is (a, b, c, d) as is.
        HalfAngles {
            a: q1.w(),
            b: u1.dot(v),
            c: u2.dot(v),
            d: u12.dot(v),
            lambda,
            sh,
            ch,
        }
    }

    fn extract(self, q: UnitQuaternion<T>, policy: LockPolicy<T>) -> ([T; 3], Option<GimbalLock>) {
        if narrower_than_f64::<T>() {
            // f32 (exactly widened): computed in f64 and rounded once per angle, as for
            // Euler angles.
            // Renormalised in f64: an f32 unit vector is of unit length only to f32 rounding,
            // which the extraction would otherwise take as a change of frame.
            let wide = |n: UnitVector3<T>| {
                let v = crate::Vector3::from_array(n.to_array().map(T::to_f64));
                UnitVector3::from_vector(v).unwrap_or(UnitVector3::new_unchecked(v))
            };
            let axes = DavenportAxes::with_turn(self.axes.map(wide), self.frame);
            let q64 = UnitQuaternion::from_wxyz_unchecked(q.to_wxyz().map(T::to_f64));
            let (a, lock) = axes.extract(q64, policy.to_f64());
            let [a, b, c] = a.map(T::from_f64);
            return ([wrap_angle(a), wrap_angle(b), wrap_angle(c)], lock);
        }
        let h = self.half_angles(q);
        let (a, b, c, d) = (h.a, h.b, h.c, h.d);
        // For lambda > 0 the other solution, (a + pi, -beta, c + pi), puts the middle angle in
        // [lambda - pi, lambda]: for Euler axes that is [-pi/2, pi/2] as for Tait-Bryan. Taken
        // directly (outer_angles with `other`), so the shift by pi adds no rounding.
        let other = h.lambda > T::ZERO;
        // libm's hypot and atan2 for the middle angle (half an ulp each): the general-axes
        // bound has the least room (4.5 of 5 eps measured with the crate's faster pair).
        let (r_ab, r_cd) = (a.hypot(b), c.hypot(d));
        // The middle angle beta + lambda (or lambda - beta) as one atan2: its half is the
        // argument of (r_ab +- i r_cd)(ch + i sh), with beta = 2 atan2(r_cd, r_ab).
        let middle_of = |other: bool| {
            let r_cd = if other { -r_cd } else { r_cd };
            wrap_angle(T::TWO * (r_ab * h.sh + r_cd * h.ch).atan2(r_ab * h.ch - r_cd * h.sh))
        };
        let order = |(first, third): (T, T), middle: T| {
            let (a, c) = (wrap_angle(first), wrap_angle(third));
            match self.frame {
                Frame::Extrinsic => [a, middle, c],
                Frame::Intrinsic => [c, middle, a],
            }
        };
        let (first, third, lock) = outer_angles(a, b, c, d, other);
        let angles = order((first, third), middle_of(other));
        let alternate = || {
            let (first, third, _) = outer_angles(a, b, c, d, !other);
            order((first, third), middle_of(!other))
        };
        (apply_policy(angles, lock, policy, alternate), lock)
    }
}

/// The proper half-angle form `(a, b, c, d)` of a rotation about Davenport axes, with the
/// angle `lambda` from `n1` to `n3` and its half-angle sine and cosine.
struct HalfAngles<T> {
    a: T,
    b: T,
    c: T,
    d: T,
    lambda: T,
    sh: T,
    ch: T,
}
