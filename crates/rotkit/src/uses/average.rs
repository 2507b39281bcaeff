//! Averaging rotations (the lecture's list of uses): the chordal L2 mean, the geodesic
//! (Karcher) mean and the robust L1 (Weiszfeld) median, all weighted.

use crate::uses::eigen::top_eigenvector4;
use crate::{Error, Real, Result, RotationVector, UnitQuaternion, Vector3};
use alloc::vec::Vec;

fn log<T: Real>(q: UnitQuaternion<T>) -> Vector3<T> {
    RotationVector::from_quaternion(q).vector()
}

fn exp<T: Real>(v: Vector3<T>) -> UnitQuaternion<T> {
    RotationVector::new_unchecked(v).to_quaternion()
}

// Validated weights (all 1 when none are given), and their total.
fn weights<T: Real>(n: usize, w: Option<&[T]>) -> Result<(Vec<T>, T)> {
    if n == 0 {
        return Err(Error::EmptyInput {
            what: "rotations to average",
        });
    }
    let w: Vec<T> = match w {
        None => alloc::vec![T::ONE; n],
        Some(w) if w.len() != n => {
            return Err(Error::WrongLength {
                what: "weights",
                expected: n,
                got: w.len(),
            });
        }
        Some(w) => w.to_vec(),
    };
    let mut total = T::ZERO;
    for (i, &x) in w.iter().enumerate() {
        if !x.is_finite() || x < T::ZERO {
            return Err(Error::BadWeight {
                index: i,
                weight: x.to_f64(),
            });
        }
        total += x;
    }
    if total <= T::ZERO || !total.is_finite() {
        return Err(Error::ZeroTotalWeight);
    }
    Ok((w, total))
}

/// The chordal L2 mean: the rotation minimising the weighted sum of squared chordal distances
/// `|R - R_i|_F^2`, which is the eigenvector of the largest eigenvalue of `sum w_i q_i q_i^T`
/// (Markley, Cheng, Crassidis, Oshman, "Averaging quaternions", J. Guidance 30(4), 2007).
/// Insensitive to the signs of the `q_i`; canonical output.
///
/// Errors: no rotations, bad or zero weights, and [`Error::MeanNotUnique`] when the two largest
/// eigenvalues tie (for example two rotations pi apart): then every rotation on a whole circle
/// is a mean, and the remedy is to add data or use weights that break the tie.
///
/// ```
/// use rotkit::{uses::average::chordal_mean, UnitQuaternion, UnitVector3};
/// let z = UnitVector3::z_axis();
/// let qs: [UnitQuaternion; 2] = [UnitQuaternion::from_axis_angle(z, 0.2), UnitQuaternion::from_axis_angle(z, 0.6)];
/// let m = chordal_mean(&qs, None)?;
/// assert!(m.angle_to(UnitQuaternion::from_axis_angle(z, 0.4)) < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn chordal_mean<T: Real>(
    rotations: &[UnitQuaternion<T>],
    weights_in: Option<&[T]>,
) -> Result<UnitQuaternion<T>> {
    let (w, total) = weights(rotations.len(), weights_in)?;
    let mut m = [[T::ZERO; 4]; 4];
    for (q, &wi) in rotations.iter().zip(&w) {
        let a = q.to_wxyz();
        for i in 0..4 {
            for j in 0..4 {
                m[i][j] += wi / total * a[i] * a[j];
            }
        }
    }
    let (v, gap) = top_eigenvector4(m);
    if gap <= T::from_f64(1e-12) {
        return Err(Error::MeanNotUnique { gap: gap.to_f64() });
    }
    let q = UnitQuaternion::new_normalize(v[0], v[1], v[2], v[3])?;
    Ok(q.canonical())
}

// Gauss-Newton steps on the tangent space from `start`; `robust` gives Weiszfeld's weights.
fn tangent_iteration<T: Real>(
    rotations: &[UnitQuaternion<T>],
    w: &[T],
    start: UnitQuaternion<T>,
    robust: bool,
) -> Result<UnitQuaternion<T>> {
    let mut m = start;
    let tol = T::EPSILON * T::from_f64(4.0);
    for _ in 0..500 {
        let mi = m.inverse();
        let mut num = Vector3::ZERO;
        let mut den = T::ZERO;
        for (q, &wi) in rotations.iter().zip(w) {
            let v = log(mi * *q);
            let k = if robust {
                let d = v.norm();
                // At a data point Weiszfeld's weight is infinite: skip it (Hartley et al. 2011's
                // modification), the others pull the estimate off or keep it there.
                if d <= tol {
                    continue;
                }
                wi / d
            } else {
                wi
            };
            num += v * k;
            den += k;
        }
        if den == T::ZERO {
            return Ok(m.canonical());
        }
        let step = num / den;
        m *= exp(step);
        if step.norm() <= tol {
            return Ok(m.canonical());
        }
    }
    Err(Error::MeanDidNotConverge)
}

/// The geodesic (Karcher) L2 mean: the rotation minimising the weighted sum of squared rotation
/// angles to the data, by Gauss-Newton on the tangent space started from the chordal mean
/// (Hartley, Trumpf, Dai, Li, "Rotation averaging", IJCV 103, 2013). Unique and found when the
/// data lie within a ball of radius pi/2.
///
/// ```
/// use rotkit::{uses::average::geodesic_mean, UnitQuaternion, UnitVector3};
/// let x = UnitVector3::x_axis();
/// let qs: Vec<UnitQuaternion> = [-0.3, 0.1, 0.5].iter().map(|&a| UnitQuaternion::from_axis_angle(x, a)).collect();
/// let m = geodesic_mean(&qs, None)?;
/// assert!(m.angle_to(UnitQuaternion::from_axis_angle(x, 0.1)) < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn geodesic_mean<T: Real>(
    rotations: &[UnitQuaternion<T>],
    weights_in: Option<&[T]>,
) -> Result<UnitQuaternion<T>> {
    let (w, _) = weights(rotations.len(), weights_in)?;
    let start = chordal_mean(rotations, weights_in)?;
    tangent_iteration(rotations, &w, start, false)
}

/// The L1 median: the rotation minimising the weighted sum of rotation angles to the data, by
/// Weiszfeld's algorithm on the rotation group (Hartley, Aftab, Trumpf, "L1 rotation
/// averaging using the Weiszfeld algorithm", CVPR 2011). Robust: up to half the weight can be
/// outliers.
///
/// ```
/// use rotkit::{uses::average::median, UnitQuaternion, UnitVector3};
/// let z = UnitVector3::z_axis();
/// let mut qs: Vec<UnitQuaternion> = (0..6).map(|i| UnitQuaternion::from_axis_angle(z, 0.01 * i as f64)).collect();
/// qs.push(UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 2.5)); // an outlier
/// let m = median(&qs, None)?;
/// assert!(m.angle_to(UnitQuaternion::from_axis_angle(z, 0.025)) < 0.01);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn median<T: Real>(
    rotations: &[UnitQuaternion<T>],
    weights_in: Option<&[T]>,
) -> Result<UnitQuaternion<T>> {
    let (w, _) = weights(rotations.len(), weights_in)?;
    let start = chordal_mean(rotations, weights_in)?;
    tangent_iteration(rotations, &w, start, true)
}
