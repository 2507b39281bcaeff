//! Means of spatial displacements, weighted.
//!
//! Which mean, and why (as for the planar ones, [`crate::planar::mean`]):
//! - [`bi_invariant_mean`]: the exponential barycenter `sum w_i log(m^-1 d_i) = 0` (V. Arsigny,
//!   X. Pennec and N. Ayache, "Bi-invariant means in Lie groups", INRIA RR-5885, 2006;
//!   X. Pennec and V. Arsigny, "Exponential barycenters of the canonical Cartan connection and
//!   invariant means on Lie groups", 2013). `mean(g d_i h) = g mean(d_i) h` for any
//!   displacements `g`, `h`: it depends neither on the fixed frame nor on the body reference
//!   point. SE(3) has no bi-invariant metric, so no distance is minimised; unique when the
//!   rotations lie within a quarter turn of one another.
//! - [`decoupled_mean`]: the chordal mean of the rotations and the weighted arithmetic mean of
//!   the translations: closed form, what most people mean by "the average pose"; it does not
//!   depend on the fixed frame, but it does depend on the body reference point.
//!
//! Weights are optional (`None` is equal weights); they must be finite and non-negative with a
//! positive total, and are scaled by a power of two (exact) so that huge weights cannot
//! overflow their sum. Errors: [`Error::EmptyInput`], [`Error::WrongLength`] (weights),
//! [`Error::BadWeight`], [`Error::ZeroTotalWeight`], [`Error::NotConverged`] (the rotations'
//! iteration), [`Error::MeanNotUnique`] (the chordal mean), [`Error::MeanUndefined`] (the
//! translation's equations degenerate), [`Error::TooLarge`].

use crate::group::check_weights;
use crate::uses::average::{chordal_mean, geodesic_mean};
use crate::uses::calculus::coef_g;
use crate::{Displacement3, Error, Matrix3, Real, Result, UnitQuaternion, Vector3};
use alloc::vec::Vec;

fn check<T: Real>(displacements: &[Displacement3<T>], weights: Option<&[T]>) -> Result<(T, T)> {
    if displacements.is_empty() {
        return Err(Error::EmptyInput {
            what: "displacements to average",
        });
    }
    check_weights(displacements.len(), weights)
}

// A power of two bringing the largest translation component to [1, 2) (1 for no
// translation): products and sums of the scaled translations cannot overflow.
fn translation_unit<T: Real>(displacements: &[Displacement3<T>]) -> T {
    let largest = displacements
        .iter()
        .fold(T::ZERO, |m, d| m.max(d.translation().max_abs()));
    if largest == T::ZERO {
        T::ONE
    } else {
        largest.pow2_recip()
    }
}

fn finish<T: Real>(r: UnitQuaternion<T>, t: Vector3<T>, unit: T) -> Result<Displacement3<T>> {
    let t = t / unit;
    if !t.is_finite() {
        return Err(Error::TooLarge {
            what: "mean translation (beyond the largest finite number; the rotations nearly cancel the translations' equations)",
            value: f64::INFINITY,
            limit: f64::MAX,
        });
    }
    Ok(Displacement3::new(r, t))
}

/// `V^-1(phi)` of SE(3)'s log (Murray, Li, Sastry 1994, the inverse of eq. 2.36):
/// `c I - hat(phi) / 2 + g phi phi^T`, `c = (theta/2) cot(theta/2)` read off the quaternion
/// (exact near pi), `g = (1 - c) / theta^2` by its series below 2.5 rad, as
/// [`Displacement3::log`] forms it.
fn v_inverse<T: Real>(q: UnitQuaternion<T>) -> Matrix3<T> {
    let q = q.canonical();
    let phi = q.log();
    let theta = phi.norm();
    if theta == T::ZERO {
        return Matrix3::IDENTITY;
    }
    let c = theta * T::HALF * (q.w() / q.vector().norm());
    let g = if theta < T::from_f64(2.5) {
        coef_g(theta)
    } else {
        (T::ONE - c) / theta / theta
    };
    let p = phi.to_array();
    let h = phi.hat().to_rows();
    let mut m = [[T::ZERO; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let diag = if i == j { c } else { T::ZERO };
            m[i][j] = diag - h[i][j] * T::HALF + g * p[i] * p[j];
        }
    }
    Matrix3::from_rows(m)
}

// Solves a x = b by Gaussian elimination with partial pivoting, and one step of iterative
// refinement; the smallest pivot relative to the largest entry comes back for the check.
fn solve3<T: Real>(a: Matrix3<T>, b: Vector3<T>) -> (Vector3<T>, T) {
    let elim = |b: Vector3<T>| {
        let mut m = a.to_rows();
        let mut r = b.to_array();
        let mut smallest = T::MAX;
        for k in 0..3 {
            let p = (k..3).fold(k, |p, i| if m[i][k].abs() > m[p][k].abs() { i } else { p });
            m.swap(k, p);
            r.swap(k, p);
            smallest = smallest.min(m[k][k].abs());
            if m[k][k] == T::ZERO {
                return (Vector3::ZERO, T::ZERO);
            }
            let (pivot_row, rk) = (m[k], r[k]);
            for i in k + 1..3 {
                let f = m[i][k] / pivot_row[k];
                for (mij, &mkj) in m[i].iter_mut().zip(pivot_row.iter()).skip(k) {
                    *mij -= f * mkj;
                }
                r[i] -= f * rk;
            }
        }
        let mut x = [T::ZERO; 3];
        for k in (0..3).rev() {
            let s = (k + 1..3).fold(r[k], |s, j| s - m[k][j] * x[j]);
            x[k] = s / m[k][k];
        }
        (Vector3::from_array(x), smallest)
    };
    let (x, pivot) = elim(b);
    if pivot == T::ZERO {
        return (x, pivot);
    }
    let (dx, _) = elim(b - a * x);
    let scale = a.max_abs();
    (
        x + dx,
        if scale > T::ZERO {
            pivot / scale
        } else {
            T::ZERO
        },
    )
}

/// The bi-invariant mean of displacements, the exponential barycenter
/// `sum w_i log(m^-1 d_i) = 0` (see the [module notes](self)): `mean(g d_i h) =
/// g mean(d_i) h`.
///
/// Method (the spatial form of [`planar::mean::group_mean`](crate::planar::mean::group_mean)):
/// the rotation part of `log(m^-1 d_i)` is `log(R_m^T R_i)`, which involves the rotations
/// alone, so `R_m` is their weighted geodesic (Karcher) mean
/// ([`uses::average::geodesic_mean`](crate::uses::average::geodesic_mean), Gauss-Newton with
/// an iteration cap that is an [`Error::NotConverged`]). With `R_m` fixed the translation part
/// is linear: `sum w_i V^-1(phi_i) (R_m^T t_i - u) = 0` with `phi_i = log(R_m^T R_i)` and
/// `u = R_m^T t_m`, a 3x3 system solved directly (partial pivoting, one refinement step): the
/// Gauss-Newton step of the full problem, exact in one step because the problem is linear in
/// `u`. Translations are scaled by a power of two first, so any size from the subnormals to
/// the largest number works.
///
/// Errors: see the [module notes](self); [`Error::MeanUndefined`] when the translation's
/// system is singular to rounding (rotations near a half turn whose `V^-1` cancel).
///
/// ```
/// use rotkit::{rigid::mean::bi_invariant_mean, Displacement3, Twist3};
/// let g = Displacement3::exp(Twist3::from_array([0.3, -0.2, 0.1, 1.0, 2.0, 3.0]));
/// let xi = Twist3::from_array([0.1, 0.2, -0.3, 0.5, 0.0, 1.0]);
/// // g exp(xi) and g exp(-xi): the mean is g.
/// let d = [g * Displacement3::exp(xi), g * Displacement3::exp(-xi)];
/// let m = bi_invariant_mean(&d, None)?;
/// assert!((m.inverse() * g).log().max_abs() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[doc(alias(
    "group_mean",
    "geodesic_mean",
    "exponential_barycenter",
    "karcher_mean"
))]
pub fn bi_invariant_mean<T: Real>(
    displacements: &[Displacement3<T>],
    weights: Option<&[T]>,
) -> Result<Displacement3<T>> {
    let (scale, total) = check(displacements, weights)?;
    // The mean of copies of one displacement is that displacement, exactly.
    if displacements.iter().all(|d| *d == displacements[0]) {
        return Ok(displacements[0]);
    }
    let rots: Vec<UnitQuaternion<T>> = displacements.iter().map(|d| d.rotation()).collect();
    let r = geodesic_mean(&rots, weights)?;
    let unit = translation_unit(displacements);
    let ri = r.inverse();
    let (mut a, mut b) = (Matrix3::ZERO, Vector3::ZERO);
    for (i, d) in displacements.iter().enumerate() {
        let w = weights.map_or(T::ONE, |w| w[i] * scale) / total;
        if w == T::ZERO {
            continue;
        }
        let vi = v_inverse(ri * d.rotation()).scale(w);
        a = a + vi;
        b += vi * ri.rotate(d.translation() * unit);
    }
    let (u, pivot) = solve3(a, b);
    // The sums carry a few eps of rounding per term: a relative pivot below that is a tie.
    let n = displacements.len();
    if pivot <= T::EPSILON * T::from_f64((n + 2) as f64) {
        return Err(Error::MeanUndefined {
            resultant: pivot.to_f64(),
        });
    }
    finish(r, r.rotate(u), unit)
}

/// The decoupled mean: the [chordal mean](crate::uses::average::chordal_mean) of the rotations
/// (closed form, the eigenvector of the weighted quaternion scatter) and the weighted
/// arithmetic mean of the translations (see the [module notes](self) for what it does and does
/// not depend on).
///
/// ```
/// use rotkit::{rigid::mean::decoupled_mean, Displacement3, UnitQuaternion, UnitVector3, Vector3};
/// let z = UnitVector3::z_axis();
/// let d = [
///     Displacement3::new(UnitQuaternion::from_axis_angle(z, 0.2), Vector3::new(0.0, 0.0, 0.0)),
///     Displacement3::new(UnitQuaternion::from_axis_angle(z, 0.6), Vector3::new(4.0, 0.0, 0.0)),
/// ];
/// let m: Displacement3 = decoupled_mean(&d, Some(&[3.0, 1.0]))?;
/// assert_eq!(m.translation(), Vector3::new(1.0, 0.0, 0.0));
/// // The chordal mean about one axis: the angle of the weighted resultant of (cos a, sin a).
/// let a = (3.0 * 0.2f64.sin() + 0.6f64.sin()).atan2(3.0 * 0.2f64.cos() + 0.6f64.cos());
/// assert!((m.angle() - a).abs() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[doc(alias("chordal_mean", "average_pose"))]
pub fn decoupled_mean<T: Real>(
    displacements: &[Displacement3<T>],
    weights: Option<&[T]>,
) -> Result<Displacement3<T>> {
    let (scale, total) = check(displacements, weights)?;
    if displacements.iter().all(|d| *d == displacements[0]) {
        return Ok(displacements[0]);
    }
    let rots: Vec<UnitQuaternion<T>> = displacements.iter().map(|d| d.rotation()).collect();
    let r = chordal_mean(&rots, weights)?;
    let unit = translation_unit(displacements);
    let mut t = Vector3::ZERO;
    for (i, d) in displacements.iter().enumerate() {
        let w = weights.map_or(T::ONE, |w| w[i] * scale);
        t += d.translation() * unit * w;
    }
    finish(r, t / total, unit)
}
