//! The singular value decomposition of a 3x3 matrix, in the form Wahba's problem needs.

use crate::{Error, Matrix3, Real, Result, Vector3};

/// `m = U diag(s) V^T` with `U`, `V` proper rotations (determinant +1) and
/// `s0 >= s1 >= |s2|`: the sign of `det m` is carried by `s2` (Markley 1988's SVD method for
/// Wahba's problem wants exactly this: the optimal rotation is `U V^T`, and `s0 + s1 + s2` is
/// the optimal gain).
pub(crate) struct Svd3<T: Real> {
    /// Left singular vectors (columns).
    pub u: [Vector3<T>; 3],
    /// Right singular vectors (columns).
    pub v: [Vector3<T>; 3],
    /// Singular values, the last one signed.
    pub s: [T; 3],
}

/// One-sided (Hestenes) Jacobi: rotate pairs of columns of `X = m V` until they are orthogonal
/// to working precision; then `|x_j|` are the singular values and `x_j / |x_j|` the left vectors.
/// It works on `m` itself, never on `m^T m`, so the singular vectors are as accurate as `m`'s
/// rounding allows (Demmel and Veselic, "Jacobi's method is more accurate than QR", SIAM J.
/// Matrix Anal. Appl. 13, 1992).
pub(crate) fn svd3<T: Real>(m: &Matrix3<T>) -> Result<Svd3<T>> {
    // Work on m times the power of two that brings its largest entry into [1, 2) (exact), so
    // that no Gram entry over- or underflows.
    let big = m.max_abs();
    let p = if big > T::ZERO {
        big.pow2_recip()
    } else {
        T::ONE
    };
    let ms = m.scale(p);
    let mut x = [ms.col(0), ms.col(1), ms.col(2)];
    let mut v = [Vector3::X, Vector3::Y, Vector3::Z];
    // Columns count as orthogonal when their cosine is below 4 eps: a further rotation would
    // change them by less than their rounding. (Not eps: the rotated columns carry up to a
    // few eps of rounding, so their computed cosine can stay at eps and the sweeps cycle.)
    let tol = T::from_f64(4.0) * T::EPSILON;
    const SWEEPS: usize = 40;
    let mut converged = false;
    let mut last = T::ZERO;
    for _ in 0..SWEEPS {
        let mut rotated = false;
        last = T::ZERO;
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            let alpha = x[p].norm_squared();
            let beta = x[q].norm_squared();
            let gamma = x[p].dot(x[q]);
            if gamma == T::ZERO || alpha == T::ZERO || beta == T::ZERO {
                continue;
            }
            // The cosine test as `gamma^2 <= tol^2 alpha beta` (no square root or division on
            // the path of every rotation) where the product is normal; else the cosine
            // divided in turn, so that tiny columns do not underflow it.
            let ab = alpha * beta;
            let cosine = if ab >= T::MIN_POSITIVE / (tol * tol) {
                if gamma * gamma <= tol * tol * ab {
                    continue;
                }
                gamma.abs() / ab.sqrt()
            } else {
                let cosine = (gamma.abs() / alpha.sqrt()) / beta.sqrt();
                if cosine <= tol {
                    continue;
                }
                cosine
            };
            // The rotation that zeroes the off-diagonal entry of the 2x2 Gram matrix
            // (Golub and Van Loan, Matrix Computations, sec. 8.5.2), with the small angle.
            let zeta = (beta - alpha) / (T::TWO * gamma);
            // sqrt(1 + zeta^2) directly (hypot is slow) unless zeta^2 could overflow; then
            // t = 1 / (2 zeta) to working precision.
            let za = zeta.abs();
            let t = if za < T::ONE / T::EPSILON {
                T::ONE / (za + (T::ONE + za * za).sqrt())
            } else {
                T::HALF / za
            };
            let t = if zeta < T::ZERO { -t } else { t };
            if t == T::ZERO {
                // Below rounding (a column so small that its Gram entries underflow).
                continue;
            }
            rotated = true;
            last = last.max(cosine);
            let c = T::ONE / (T::ONE + t * t).sqrt();
            let s = c * t;
            let (xp, xq) = (x[p], x[q]);
            x[p] = xp * c - xq * s;
            x[q] = xp * s + xq * c;
            let (vp, vq) = (v[p], v[q]);
            v[p] = vp * c - vq * s;
            v[q] = vp * s + vq * c;
        }
        if !rotated {
            converged = true;
            break;
        }
    }
    if !converged {
        return Err(Error::NotConverged {
            what: "3x3 singular value decomposition (Jacobi)",
            iterations: SWEEPS,
            residual: last.to_f64(),
        });
    }
    // Sort by decreasing column length.
    let mut idx = [0usize, 1, 2];
    let norms = [x[0].norm(), x[1].norm(), x[2].norm()];
    idx.sort_unstable_by(|&i, &j| {
        norms[j]
            .partial_cmp(&norms[i])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let (x, mut v, s) = (idx.map(|i| x[i]), idx.map(|i| v[i]), idx.map(|i| norms[i]));
    // A proper V: flipping v2 flips x2 = m v2 with it.
    let mut x2 = x[2];
    if v[0].dot(v[1].cross(v[2])) < T::ZERO {
        v[2] = -v[2];
        x2 = -x2;
    }
    let u0 = unit_or(x[0], Vector3::X);
    let u1 = unit_or(x[1] - u0 * u0.dot(x[1]), perpendicular(u0));
    let u2 = u0.cross(u1);
    // The third value with the sign that makes U proper: m v2 = s2 u2.
    let s2 = x2.dot(u2);
    Ok(Svd3 {
        u: [u0, u1, u2],
        v,
        s: [s[0] / p, s[1] / p, s2 / p],
    })
}

fn unit_or<T: Real>(x: Vector3<T>, fallback: Vector3<T>) -> Vector3<T> {
    let n = x.norm();
    if n > T::ZERO && n.is_finite() {
        x / n
    } else {
        fallback
    }
}

/// A unit vector perpendicular to the unit vector `n`.
pub(crate) fn perpendicular<T: Real>(n: Vector3<T>) -> Vector3<T> {
    let (ax, ay, az) = (n.x.abs(), n.y.abs(), n.z.abs());
    let e = if ax <= ay && ax <= az {
        Vector3::X
    } else if ay <= az {
        Vector3::Y
    } else {
        Vector3::Z
    };
    let p = n.cross(e);
    p / p.norm()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reconstructs_and_is_proper() {
        let ms = [
            Matrix3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 10.0]]),
            Matrix3::from_rows([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 0.5]]),
            Matrix3::from_rows([[1.0, 1.0, 0.0], [1.0, 1.0, 0.0], [0.0, 0.0, 0.0]]),
            Matrix3::ZERO,
        ];
        for m in ms {
            let d = svd3(&m).unwrap();
            let mut r = Matrix3::ZERO;
            for k in 0..3 {
                let uk = d.u[k] * d.s[k];
                r = r + Matrix3::from_col_vectors(uk * d.v[k].x, uk * d.v[k].y, uk * d.v[k].z);
            }
            assert!((r - m).max_abs() < 1e-14, "{r:?} vs {m:?}");
            let det = |w: [Vector3<f64>; 3]| w[0].dot(w[1].cross(w[2]));
            assert!((det(d.u) - 1.0).abs() < 1e-14 && (det(d.v) - 1.0).abs() < 1e-14);
            assert!(d.s[0] >= d.s[1] && d.s[1] >= d.s[2].abs());
        }
    }
}
