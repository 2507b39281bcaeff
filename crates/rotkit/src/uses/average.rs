//! Averaging rotations (the lecture's list of uses): the chordal L2 mean, the geodesic
//! (Karcher) mean and the robust L1 (Weiszfeld) median, all weighted.

use crate::uses::eigen::try_top_eigenvector4;
use crate::vector::two_sum;
use crate::{Error, Matrix3, Real, Result, UnitQuaternion, Vector3};
use alloc::vec::Vec;

/// The most Gauss-Newton (geodesic mean) or Weiszfeld (median) steps. Both converge linearly;
/// a cap that is reached is [`Error::NotConverged`], never a silent result.
const MAX_ITERATIONS: usize = 1000;

/// The relative eigenvalue gap below which the chordal mean is not unique. The scatter matrix
/// is summed with compensation, so its entries are within about 5 eps of the exact sums
/// (independent of the number of rotations) and Jacobi adds a few eps of its norm: the computed
/// gap of an exact tie stays below 2 (5 + 4) eps < 32 eps (measured: at most 4 eps in f64 and
/// f32, tests/weights.rs). A smaller gap cannot be told from a tie, and an eigenvector for it
/// would be rounding noise.
fn gap_threshold<T: Real>() -> T {
    T::EPSILON * T::from_f64(32.0)
}

// Validated weights (all 1 when none are given), scaled by a power of two (exact) so that the
// largest is in [1, 2): their sum cannot overflow (the order of weights 1e308 and 1e308) and
// products with them stay in range; and their total.
fn weights<T: Real>(n: usize, w: Option<&[T]>) -> Result<(Vec<T>, T)> {
    if n == 0 {
        return Err(Error::EmptyInput {
            what: "rotations to average",
        });
    }
    let mut w: Vec<T> = match w {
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
    let mut largest = T::ZERO;
    for (i, &x) in w.iter().enumerate() {
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        let bad = !(x.is_finite() && x >= T::ZERO);
        if bad {
            return Err(Error::BadWeight {
                index: i,
                weight: x.to_f64(),
            });
        }
        largest = largest.max(x);
    }
    if largest == T::ZERO {
        return Err(Error::ZeroTotalWeight);
    }
    let scale = largest.pow2_recip();
    let mut total = T::ZERO;
    for x in &mut w {
        *x *= scale;
        total += *x;
    }
    Ok((w, total))
}

// The chordal mean of validated weights.
// The scatter matrix is left unnormalised (sum w q q^T, not divided by the total weight):
// the eigenvector and the relative gap do not depend on the scale, the weights are in [1, 2)
// so the sums cannot overflow, and each term is one rounding shorter.
fn chordal<T: Real>(
    rotations: &[UnitQuaternion<T>],
    w: impl Iterator<Item = T>,
) -> Result<UnitQuaternion<T>> {
    // The ten distinct entries of sum w q q^T as flat arrays, each step the same operations
    // on all ten (so the compiler packs them into vector registers), compensated by Knuth's
    // TwoSum: each addition's rounding error, exactly, kept apart in `c`.
    const PAIRS: [(usize, usize); 10] = [
        (0, 0),
        (0, 1),
        (0, 2),
        (0, 3),
        (1, 1),
        (1, 2),
        (1, 3),
        (2, 2),
        (2, 3),
        (3, 3),
    ];
    let mut s = [T::ZERO; 10];
    let mut c = [T::ZERO; 10];
    for (q, wi) in rotations.iter().zip(w) {
        let a = q.to_wxyz();
        let wa = [wi * a[0], wi * a[1], wi * a[2], wi * a[3]];
        for k in 0..10 {
            let (i, j) = PAIRS[k];
            let (t, e) = two_sum(s[k], wa[i] * a[j]);
            s[k] = t;
            c[k] += e;
        }
    }
    let mut m = [[T::ZERO; 4]; 4];
    for k in 0..10 {
        let (i, j) = PAIRS[k];
        m[i][j] = s[k] + c[k];
        m[j][i] = m[i][j];
    }
    let (v, gap) = try_top_eigenvector4(m)?;
    if gap <= gap_threshold() {
        return Err(Error::MeanNotUnique { gap: gap.to_f64() });
    }
    let q = UnitQuaternion::new_normalize(v[0], v[1], v[2], v[3])?;
    Ok(q.canonical())
}

/// The chordal L2 mean: the rotation minimising the weighted sum of squared chordal distances
/// `|R - R_i|_F^2`, which is the eigenvector of the largest eigenvalue of `sum w_i q_i q_i^T`
/// (Markley, Cheng, Crassidis, Oshman, "Averaging quaternions", J. Guidance 30(4), 2007).
/// Insensitive to the signs of the `q_i`; canonical output. Weights of any finite size work
/// (they are scaled by the largest before they are summed).
///
/// Errors: no rotations, bad or zero weights, and [`Error::MeanNotUnique`] when the two largest
/// eigenvalues tie to within rounding (a relative gap of at most 32 eps; for example two
/// rotations pi apart): then every rotation on a whole circle is a mean, and the remedy is to
/// add data or use weights that break the tie.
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
    // Without weights, all 1: no weight vector to build.
    if weights_in.is_none() && !rotations.is_empty() {
        return chordal(rotations, core::iter::repeat(T::ONE));
    }
    let (w, _) = weights(rotations.len(), weights_in)?;
    chordal(rotations, w.iter().copied())
}

fn renormalize<T: Real>(m: UnitQuaternion<T>) -> Result<UnitQuaternion<T>> {
    UnitQuaternion::new_normalize(m.w(), m.x(), m.y(), m.z())
}

// Whether an iteration has settled: the step is within a few times its rounding noise, or has
// stopped shrinking at the rounding level.
fn settled<T: Real>(size: T, last: T, noise: T) -> bool {
    size <= T::from_f64(4.0) * noise || (size >= last && size <= T::from_f64(64.0) * noise)
}

// The Karcher mean by Gauss-Newton on the tangent space from `start`: m <- m exp(sum w v / W),
// v = log(m^-1 q) (Hartley et al. 2013; Manton, ICARCV 2004, for its convergence).
fn karcher<T: Real>(
    rotations: &[UnitQuaternion<T>],
    w: &[T],
    total: T,
    start: UnitQuaternion<T>,
) -> Result<UnitQuaternion<T>> {
    let mut m = start;
    let mut last = T::MAX;
    for _ in 0..MAX_ITERATIONS {
        let mi = m.inverse();
        let (mut num, mut spread) = (Vector3::ZERO, T::ZERO);
        for (q, &wi) in rotations.iter().zip(w) {
            let v = (mi * *q).log();
            num += v * wi;
            spread += wi * v.norm();
        }
        let step = num / total;
        m = renormalize(m * UnitQuaternion::exp(step))?;
        // At the solution the computed step is rounding noise: each log is accurate to a few
        // eps absolute plus about 1.3 eps of its length, so the noise is a few eps times one
        // plus the weighted mean distance.
        let size = step.norm();
        if settled(size, last, T::EPSILON * (T::ONE + spread / total)) {
            return Ok(m.canonical());
        }
        last = size;
    }
    Err(Error::NotConverged {
        what: "geodesic mean of rotations (are they spread beyond pi/2 of one another?)",
        iterations: MAX_ITERATIONS,
        residual: last.to_f64(),
    })
}

// What the median iteration needs at `m`: the pull `sum w u` of the unit directions u to the
// data (minus the gradient of the cost `sum w d`), Weiszfeld's `S = sum w / d`, the Hessian
// `H = sum w (1/2) cot(d/2) (I - u u^T)` of the cost (the distance's Hessian on SO(3), which has
// the curvature of a 3-sphere of radius 2), and the data within rounding of `m`.
#[derive(Clone, Copy)]
struct MedianState<T> {
    pull: Vector3<T>,
    s: T,
    hessian: Matrix3<T>,
    at: T,
    at_point: UnitQuaternion<T>,
    // The datum with the largest Weiszfeld weight w / d, and that weight.
    nearest: usize,
    nearest_k: T,
}

fn median_state<T: Real>(
    rotations: &[UnitQuaternion<T>],
    w: &[T],
    m: UnitQuaternion<T>,
) -> MedianState<T> {
    let mi = m.inverse();
    let mut st = MedianState {
        pull: Vector3::ZERO,
        s: T::ZERO,
        hessian: Matrix3::ZERO,
        at: T::ZERO,
        at_point: m,
        nearest: 0,
        nearest_k: T::ZERO,
    };
    for (i, (q, &wi)) in rotations.iter().zip(w).enumerate() {
        if wi == T::ZERO {
            continue;
        }
        let v = (mi * *q).log();
        let d = v.norm();
        // m^-1 q is rounded by about 2 eps and its log doubles that: a distance of 8 eps is "at
        // the data point", where the direction is noise and Weiszfeld's weight infinite.
        if d <= T::EPSILON * T::from_f64(8.0) {
            st.at += wi;
            st.at_point = *q;
            continue;
        }
        let u = v / d;
        st.pull += u * wi;
        st.s += wi / d;
        if wi / d > st.nearest_k {
            (st.nearest, st.nearest_k) = (i, wi / d);
        }
        let (sin, cos) = (d * T::HALF).sin_cos();
        let c = wi * T::HALF * cos / sin;
        let outer = Matrix3::from_col_vectors(u * (u.x * c), u * (u.y * c), u * (u.z * c));
        st.hessian = st.hessian + Matrix3::IDENTITY.scale(c) - outer;
    }
    st
}

// The L1 median from `start`: Newton steps on the cost `sum w d` where the Hessian is positive
// definite and the step reduces the gradient, Weiszfeld steps `pull / S` (a majorise-minimise
// step that always descends) otherwise, Vardi and Zhang's rule at data points ("The
// multivariate L1-median and associated data depth", PNAS 97, 2000). Weiszfeld alone converges
// linearly, slowly where the data are nearly collinear; the Newton steps finish in a few.
fn weiszfeld<T: Real>(
    rotations: &[UnitQuaternion<T>],
    w: &[T],
    total: T,
    start: UnitQuaternion<T>,
) -> Result<UnitQuaternion<T>> {
    let mut m = start;
    // The last Newton and Weiszfeld step sizes: the stall rule compares like with like.
    let (mut last, mut last_newton) = (T::MAX, T::MAX);
    // The point and its state before a Newton step, to fall back on if the step fails.
    let mut before: Option<(UnitQuaternion<T>, MedianState<T>)> = None;
    let mut result = Err(Error::NotConverged {
        what: "Weiszfeld median of rotations",
        iterations: MAX_ITERATIONS,
        residual: 0.0,
    });
    for _ in 0..MAX_ITERATIONS {
        let mut st = median_state(rotations, w, m);
        let mut newton_allowed = true;
        if let Some((m0, st0)) = before.take() {
            if st.at == T::ZERO && st.pull.norm() >= st0.pull.norm() {
                // The Newton step did not reduce the gradient: back to a Weiszfeld step.
                (m, st, newton_allowed) = (m0, st0, false);
            }
        }
        if st.s == T::ZERO {
            // Every weighted datum is at m.
            result = Ok(st.at_point);
            break;
        }
        if st.nearest_k >= st.s * T::HALF {
            // Close to one datum (it has half of Weiszfeld's weight): Weiszfeld converges to a
            // data point only linearly, at the rate of the others' pull over its weight, so
            // test the datum itself.
            let q = rotations[st.nearest];
            let at_q = median_state(rotations, w, q);
            if at_q.pull.norm() <= at_q.at {
                result = Ok(q);
                break;
            }
        }
        let weiszfeld_step = st.pull / st.s;
        let r = st.pull.norm();
        if st.at > T::ZERO {
            // Vardi-Zhang: a data point of weight `at` is the median when the others' pull does
            // not exceed it; otherwise the Weiszfeld step is shortened by at / |pull|.
            if r <= st.at {
                result = Ok(st.at_point);
                break;
            }
            let step = weiszfeld_step * (T::ONE - st.at / r);
            m = renormalize(m * UnitQuaternion::exp(step))?;
            // The median is then within rounding of the data point but not on it (in f32 8 eps
            // is 1e-6 rad): stop when the steps settle, as Weiszfeld's elsewhere.
            let size = step.norm();
            if settled(size, last, T::EPSILON * (T::ONE + total / st.s)) {
                result = Ok(m);
                break;
            }
            last = size;
            continue;
        }
        let det = st.hessian.determinant();
        let inv = st.hessian.cofactor().transpose().scale(T::ONE / det);
        // Gradient rounding is about eps S (each direction is good to eps / d), and the step's
        // that times |H^-1|; Weiszfeld's (H replaced by S I) is about eps (1 + W / S). Newton is
        // trusted while its own rounding is below sqrt(eps): beyond, H is too nearly singular
        // (data nearly on one geodesic) for its step to mean anything.
        let inv_norm = inv.frobenius_norm();
        let newton_noise = T::EPSILON * st.s * inv_norm;
        let conditioned = det > T::ZERO && inv.is_finite() && newton_noise < T::EPSILON.sqrt();
        let newton = inv * st.pull;
        // Newton within a trust radius of 1 rad; Weiszfeld's small step says little about the
        // error where Newton is possible, so only a Newton step (or Weiszfeld's where Newton is
        // not) can end the iteration.
        let is_newton = newton_allowed && conditioned && newton.norm() <= T::ONE;
        let (step, noise) = if is_newton {
            before = Some((m, st));
            (newton, newton_noise)
        } else {
            (weiszfeld_step, T::EPSILON * (T::ONE + total / st.s))
        };
        m = renormalize(m * UnitQuaternion::exp(step))?;
        let size = step.norm();
        let previous = if is_newton { last_newton } else { last };
        if (is_newton || !conditioned) && settled(size, previous, noise) {
            result = Ok(m);
            break;
        }
        if is_newton {
            last_newton = size;
        } else {
            last = size;
        }
    }
    if let Err(Error::NotConverged { residual, .. }) = &mut result {
        *residual = last.min(last_newton).to_f64();
    }
    let m = result?;
    // The nearest data point is the median, exactly, when the others' unit pulls there do not
    // exceed its weight (the subgradient condition).
    let nearest = (0..rotations.len())
        .filter(|&i| w[i] > T::ZERO)
        .min_by(|&i, &j| {
            m.angle_to(rotations[i])
                .partial_cmp(&m.angle_to(rotations[j]))
                .unwrap_or(core::cmp::Ordering::Equal)
        });
    if let Some(j) = nearest {
        let q = rotations[j];
        let st = median_state(rotations, w, q);
        if st.pull.norm() <= st.at {
            return Ok(q.canonical());
        }
    }
    Ok(m.canonical())
}

/// The geodesic (Karcher) L2 mean: the rotation minimising the weighted sum of squared rotation
/// angles to the data, by Gauss-Newton on the tangent space started from the chordal mean
/// (Hartley, Trumpf, Dai, Li, "Rotation averaging", IJCV 103, 2013). Unique and found when the
/// data lie within a ball of radius pi/2.
///
/// Errors: those of [`chordal_mean`], and [`Error::NotConverged`] (with the last step) when
/// the iteration has not settled to rounding after 1000 steps (data spread too widely).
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
    let (w, total) = weights(rotations.len(), weights_in)?;
    let start = chordal(rotations, w.iter().copied())?;
    karcher(rotations, &w, total, start)
}

/// The L1 median: the rotation minimising the weighted sum of rotation angles to the data, by
/// Weiszfeld's algorithm on the rotation group (Hartley, Aftab, Trumpf, "L1 rotation
/// averaging using the Weiszfeld algorithm", CVPR 2011), with Vardi and Zhang's rule at data
/// points (2000): a rotation that carries at least the pull of all the others is returned
/// exactly. Robust: up to half the weight can be outliers.
///
/// Errors: those of [`chordal_mean`] (its starting point), and [`Error::NotConverged`] (with
/// the last step) when the iteration has not settled to rounding after 1000 steps.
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
    let (w, total) = weights(rotations.len(), weights_in)?;
    let start = chordal(rotations, w.iter().copied())?;
    weiszfeld(rotations, &w, total, start)
}
