//! Smoothing a noisy sequence of rotations (the lecture's list of uses).

use crate::{Error, Real, Result, UnitQuaternion, Vector3};
use alloc::vec::Vec;

/// Smooths a timed sequence of rotations with a local polynomial filter on the tangent space:
/// at each sample `q_i`, the samples within `half_window` places are mapped to
/// `u_j = log(q_i^-1 q_j)`, a polynomial of `degree` in `t_j - t_i` is fitted to them by least
/// squares, and its value at `t_i` moves the estimate, `q_i exp(p(0))`; a second pass re-centres
/// the fit at the estimate. This is Savitzky and Golay's filter (Anal. Chem. 36, 1964) carried to
/// the rotation group through its exponential map, on the actual (uneven) times.
///
/// Strength: a wider window (`half_window`) averages more noise away (the error of white noise
/// falls roughly as `1 / sqrt(2 half_window + 1)`), a higher `degree` follows faster motion with
/// less bias. Motion that is polynomial in the tangent space up to `degree` (for example a
/// constant angular velocity, degree 1) passes unchanged. Errors: mismatched or unsorted input
/// ([`Error::WrongLength`], [`Error::UnsortedKeyframes`]), fewer samples than
/// `2 half_window + 1` ([`Error::TooFewSamples`], or [`Error::TooLarge`] when that number does
/// not fit a `usize`), or `degree >= 2 half_window + 1` ([`Error::TooLarge`]).
///
/// ```
/// use rotkit::{uses::smooth::smooth, UnitQuaternion, Vector3};
/// let times: Vec<f64> = (0..50).map(|i| 0.02 * i as f64).collect();
/// let w = Vector3::new(0.5, 0.2, -0.3);
/// let qs: Vec<UnitQuaternion> = times.iter().map(|&t| UnitQuaternion::exp(w * t)).collect();
/// let s = smooth(&times, &qs, 5, 2)?;
/// assert!(s.iter().zip(&qs).all(|(a, b)| a.angle_to(*b) < 1e-13));
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn smooth<T: Real>(
    times: &[T],
    rotations: &[UnitQuaternion<T>],
    half_window: usize,
    degree: usize,
) -> Result<Vec<UnitQuaternion<T>>> {
    let n = rotations.len();
    super::check_times(times, n, 0)?;
    // 2 half_window + 1 would wrap for half_window >= 2^63 (on 64 bits).
    let Some(width) = half_window.checked_mul(2).and_then(|w| w.checked_add(1)) else {
        return Err(Error::TooLarge {
            what: "half_window (the window 2 half_window + 1 must fit the samples)",
            value: half_window as f64,
            limit: (n.saturating_sub(1) / 2) as f64,
        });
    };
    if degree >= width {
        return Err(Error::TooLarge {
            what: "polynomial degree (below the window size 2 half_window + 1)",
            value: degree as f64,
            limit: (width - 1) as f64,
        });
    }
    if n < width {
        return Err(Error::TooFewSamples {
            what: "the smoothing window (2 half_window + 1)",
            needed: width,
            got: n,
        });
    }
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let start = i.saturating_sub(half_window).min(n - width);
        let mut centre = rotations[i];
        for _pass in 0..2 {
            let inv = centre.inverse();
            let u: Vec<Vector3<T>> = (start..start + width)
                .map(|j| (inv * rotations[j]).log())
                .collect();
            // The value at 0 does not depend on the time unit: offsets scaled to about 1, so
            // that none overflows (times near both ends of the range).
            let (tau, _, _) = super::motion::scaled_offsets(&times[start..start + width], times[i]);
            let step = fit_at_zero(&tau, &u, degree);
            if !step.is_finite() {
                return Err(Error::NotFinite {
                    what: "the local polynomial fit (sample times too unevenly spaced for the degree)",
                });
            }
            centre *= UnitQuaternion::exp(step);
        }
        out.push(centre);
    }
    Ok(out)
}

// The least-squares polynomial of `degree` through (tau_j, u_j), evaluated at 0, for each of the
// three components. Times are scaled to [-1, 1] and the normal equations solved by Gaussian
// elimination with partial pivoting (at most 5 unknowns, well conditioned after scaling).
fn fit_at_zero<T: Real>(tau: &[T], u: &[Vector3<T>], degree: usize) -> Vector3<T> {
    let m = degree + 1;
    let scale = tau
        .iter()
        .fold(T::ZERO, |a, t| a.max(t.abs()))
        .max(T::MIN_POSITIVE);
    let mut a = alloc::vec![alloc::vec![T::ZERO; m + 3]; m];
    for (t, v) in tau.iter().zip(u) {
        let x = *t / scale;
        let mut pow = alloc::vec![T::ONE; 2 * m];
        for k in 1..2 * m {
            pow[k] = pow[k - 1] * x;
        }
        for r in 0..m {
            for c in 0..m {
                a[r][c] += pow[r + c];
            }
            a[r][m] += pow[r] * v.x;
            a[r][m + 1] += pow[r] * v.y;
            a[r][m + 2] += pow[r] * v.z;
        }
    }
    for col in 0..m {
        let piv = (col..m)
            .max_by(|&p, &q| {
                a[p][col]
                    .abs()
                    .partial_cmp(&a[q][col].abs())
                    .unwrap_or(core::cmp::Ordering::Equal)
            })
            .unwrap_or(col);
        a.swap(col, piv);
        let d = a[col][col];
        if d == T::ZERO {
            continue;
        }
        let pivot_row = a[col].clone();
        for (r, row) in a.iter_mut().enumerate() {
            if r != col {
                let f = row[col] / d;
                if f != T::ZERO {
                    for (x, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                        *x -= f * *p;
                    }
                }
            }
        }
    }
    // The constant coefficient is the value at 0.
    let d = a[0][0];
    if d == T::ZERO {
        return Vector3::ZERO;
    }
    Vector3::new(a[0][m] / d, a[0][m + 1] / d, a[0][m + 2] / d)
}
