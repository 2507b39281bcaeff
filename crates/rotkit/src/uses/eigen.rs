//! Small dense eigen-problems shared by the uses (means, alignment).

use crate::{Error, Real, Result};

/// The most cyclic Jacobi sweeps: a 4x4 matrix converges quadratically in 4 to 7 (Golub and
/// Van Loan 8.5.5); reaching the cap is an error, never a silent result.
const MAX_SWEEPS: usize = 50;

/// The eigen-decomposition of `a * scale`: eigenvalues (unsorted), eigenvectors as columns,
/// `scale` the power of two that brings the largest entry of `a` into `[1, 2)` (1 for the zero
/// matrix), and the number of sweeps it took.
struct Scaled<T> {
    vals: [T; 4],
    vecs: [[T; 4]; 4],
    #[cfg_attr(not(test), allow(dead_code))]
    scale: T,
    #[cfg_attr(not(test), allow(dead_code))]
    sweeps: usize,
}

/// Eigen-decomposition of a symmetric 4x4 matrix by cyclic Jacobi rotations with Rutishauser's
/// update formulas (Golub and Van Loan, Matrix Computations, 8.5; Numerical Recipes' `jacobi`):
/// backward stable, accurate to working precision relative to the matrix's norm.
///
/// The matrix is first scaled by a power of two (exact) to a largest entry in `[1, 2)`, so no
/// square or product over- or underflows at any input scale (the eigenvalues are returned
/// scaled: unscaled they could overflow). Errors: a non-finite entry, or
/// [`Error::NotConverged`] after [`MAX_SWEEPS`].
// Index loops: the rotations pair rows and columns p, q, r of a symmetric matrix.
#[allow(clippy::needless_range_loop)]
fn scaled_eigen4<T: Real>(mut a: [[T; 4]; 4]) -> Result<Scaled<T>> {
    if !a.iter().flatten().all(|x| x.is_finite()) {
        return Err(Error::NotFinite { what: "matrix" });
    }
    let mut v = [[T::ZERO; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = T::ONE;
    }
    let largest = a.iter().flatten().fold(T::ZERO, |m, x| m.max(x.abs()));
    if largest == T::ZERO {
        return Ok(Scaled {
            vals: [T::ZERO; 4],
            vecs: v,
            scale: T::ONE,
            sweeps: 0,
        });
    }
    let scale = largest.pow2_recip();
    for x in a.iter_mut().flatten() {
        *x *= scale;
    }
    let mut residual = T::ZERO;
    for sweep in 0..MAX_SWEEPS {
        let mut off = T::ZERO;
        for p in 0..3 {
            for q in p + 1..4 {
                off += a[p][q] * a[p][q];
            }
        }
        let diag: T = (0..4).fold(T::ZERO, |s, i| s + a[i][i] * a[i][i]);
        // Converged when the off-diagonal part is below a quarter of the rounding of the
        // diagonal (|off|_F <= eps/4 |diag|_F): the eigenvalues are then correct to working
        // precision, and the eigenvectors to eps |A| / gap, the limit of any method.
        let quarter = T::EPSILON * T::from_f64(0.25);
        if off <= quarter * quarter * diag || off == T::ZERO {
            let vals = [a[0][0], a[1][1], a[2][2], a[3][3]];
            return Ok(Scaled {
                vals,
                vecs: v,
                scale,
                sweeps: sweep,
            });
        }
        residual = (off / diag.max(T::MIN_POSITIVE)).sqrt();
        for p in 0..3 {
            for q in p + 1..4 {
                let apq = a[p][q];
                if apq == T::ZERO {
                    continue;
                }
                // The rotation that zeroes a[p][q]: t = tan(angle), |angle| <= pi/4, from
                // theta = cot(2 angle); for huge theta t = 1/(2 theta) (theta^2 would overflow).
                let theta = (a[q][q] - a[p][p]) / (T::TWO * apq);
                let t = if theta.abs() > T::ONE / T::EPSILON {
                    T::HALF / theta
                } else {
                    let sign = if theta >= T::ZERO { T::ONE } else { -T::ONE };
                    sign / (theta.abs() + (theta * theta + T::ONE).sqrt())
                };
                let c = T::ONE / (t * t + T::ONE).sqrt();
                let s = t * c;
                let tau = s / (T::ONE + c);
                // Rutishauser's form: the diagonal moves by t a_pq and a_pq becomes exactly 0,
                // so the rounding does not leave an off-diagonal floor of eps |a_pp|.
                a[p][p] -= t * apq;
                a[q][q] += t * apq;
                a[p][q] = T::ZERO;
                a[q][p] = T::ZERO;
                for r in 0..4 {
                    if r != p && r != q {
                        let (g, h) = (a[r][p], a[r][q]);
                        a[r][p] = g - s * (h + g * tau);
                        a[r][q] = h + s * (g - h * tau);
                        a[p][r] = a[r][p];
                        a[q][r] = a[r][q];
                    }
                }
                for row in v.iter_mut() {
                    let (g, h) = (row[p], row[q]);
                    row[p] = g - s * (h + g * tau);
                    row[q] = h + s * (g - h * tau);
                }
            }
        }
    }
    Err(Error::NotConverged {
        what: "symmetric 4x4 eigenproblem (cyclic Jacobi)",
        iterations: MAX_SWEEPS,
        residual: residual.to_f64(),
    })
}

/// The unit eigenvector of the largest eigenvalue, and the gap to the second largest relative
/// to the largest eigenvalue in magnitude (the matrix's 2-norm): a scale-free number whose
/// rounding error is a small multiple of eps. The chordal mean and Davenport's q-method both
/// need this. Errors: a non-finite entry, or [`Error::NotConverged`] after [`MAX_SWEEPS`].
pub(crate) fn try_top_eigenvector4<T: Real>(a: [[T; 4]; 4]) -> Result<([T; 4], T)> {
    let Scaled { vals, vecs, .. } = scaled_eigen4(a)?;
    let mut order = [0usize, 1, 2, 3];
    order.sort_unstable_by(|&i, &j| {
        vals[j]
            .partial_cmp(&vals[i])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let (top, second) = (vals[order[0]], vals[order[1]]);
    let norm = vals.iter().fold(T::ZERO, |m, x| m.max(x.abs()));
    let k = order[0];
    let gap = (top - second) / norm.max(T::MIN_POSITIVE);
    Ok(([vecs[0][k], vecs[1][k], vecs[2][k], vecs[3][k]], gap))
}

/// As [`try_top_eigenvector4`], kept for callers without a `Result`: on an error (never seen
/// for finite input) the gap is 0, which callers read as "not determined".
#[allow(dead_code)]
pub(crate) fn top_eigenvector4<T: Real>(a: [[T; 4]; 4]) -> ([T; 4], T) {
    try_top_eigenvector4(a).unwrap_or(([T::ONE, T::ZERO, T::ZERO, T::ZERO], T::ZERO))
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::*;

    // Sweeps to convergence and the largest residual |A v - lambda v| over hard matrices:
    // repeated, nearly repeated and zero eigenvalues, indefinite, huge and tiny scales.
    fn check<T: Real>(a: [[T; 4]; 4]) -> usize {
        let Scaled {
            vals,
            vecs,
            scale,
            sweeps,
        } = scaled_eigen4(a).expect("converges");
        let a = a.map(|row| row.map(|x| x * scale));
        let norm = a.iter().flatten().fold(T::ZERO, |m, x| m.max(x.abs()));
        for k in 0..4 {
            for i in 0..4 {
                let av: T = (0..4).fold(T::ZERO, |s, j| s + a[i][j] * vecs[j][k]);
                let r = (av - vals[k] * vecs[i][k]).abs();
                assert!(
                    r <= T::from_f64(64.0) * T::EPSILON * norm,
                    "residual {r} of {norm}"
                );
            }
            for l in 0..4 {
                let d: T = (0..4).fold(T::ZERO, |s, i| s + vecs[i][k] * vecs[i][l]);
                let want = if k == l { T::ONE } else { T::ZERO };
                assert!((d - want).abs() <= T::from_f64(16.0) * T::EPSILON);
            }
        }
        sweeps
    }

    #[allow(clippy::needless_range_loop)]
    fn hard<T: Real>() -> Vec<[[T; 4]; 4]> {
        let f = T::from_f64;
        let mut out = Vec::new();
        let mut seed = 7u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let scales = if T::EPSILON > f(1e-10) {
            [1.0, 1e-30, 1e30, 1e-36, 1e36]
        } else {
            [1.0, 1e-300, 1e300, 1e-30, 1e30]
        };
        for scale in scales {
            for kind in 0..6 {
                for _ in 0..50 {
                    let mut a = [[T::ZERO; 4]; 4];
                    for i in 0..4 {
                        for j in i..4 {
                            let x = match kind {
                                0 => next(),
                                1 if i == j => 1.0,
                                1 => 1e-9 * next(),
                                2 if i == j => [1.0, 1.0, 0.5, 0.0][i],
                                2 => 1e-17 * next(),
                                3 if i == j => 0.0,
                                3 => next(),
                                4 => 0.25, // rank one, triple zero eigenvalue
                                _ if i == j => 1.0 + 1e-15 * next(),
                                _ => 1e-15 * next(),
                            };
                            a[i][j] = f(x * scale);
                            a[j][i] = a[i][j];
                        }
                    }
                    out.push(a);
                }
            }
        }
        out
    }

    #[test]
    fn jacobi_converges_on_hard_matrices_f64_and_f32() {
        let mut sweeps = 0;
        for a in hard::<f64>() {
            sweeps = sweeps.max(check(a));
        }
        for a in hard::<f32>() {
            sweeps = sweeps.max(check(a));
        }
        // Far from the cap: quadratic convergence (sweeps counts those that rotated).
        assert!(sweeps <= 8, "{sweeps} sweeps");
    }

    #[test]
    fn non_finite_and_zero_matrices() {
        let mut a = [[0.0f64; 4]; 4];
        assert_eq!(
            try_top_eigenvector4(a).unwrap(),
            ([1.0, 0.0, 0.0, 0.0], 0.0)
        );
        a[1][2] = f64::NAN;
        assert!(matches!(
            try_top_eigenvector4(a),
            Err(Error::NotFinite { .. })
        ));
        // The gap is scale-free: the eigenvalue 4 MAX overflows, the gap does not.
        let b = [[f64::MAX; 4]; 4];
        let (v, gap) = try_top_eigenvector4(b).unwrap();
        assert!((gap - 1.0).abs() < 1e-15, "{gap}");
        assert!(v.iter().all(|x| (x.abs() - 0.5).abs() < 1e-15));
    }
}
