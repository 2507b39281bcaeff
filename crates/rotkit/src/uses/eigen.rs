//! Small dense eigen-problems shared by the uses (means, alignment).

use crate::Real;

// Eigen-decomposition of a symmetric 4x4 matrix by cyclic Jacobi rotations (Golub and Van
// Loan, Matrix Computations, 8.5): accurate to working precision, unconditionally convergent.
// Returns (eigenvalues, eigenvectors as columns).
pub(crate) fn symmetric_eigen4<T: Real>(mut a: [[T; 4]; 4]) -> ([T; 4], [[T; 4]; 4]) {
    let mut v = [[T::ZERO; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = T::ONE;
    }
    for _sweep in 0..50 {
        let off: T = (0..4)
            .flat_map(|i| (0..4).map(move |j| (i, j)))
            .filter(|(i, j)| i != j)
            .fold(T::ZERO, |s, (i, j)| s + a[i][j] * a[i][j]);
        let diag: T = (0..4).fold(T::ZERO, |s, i| s + a[i][i] * a[i][i]);
        if off <= T::EPSILON * T::EPSILON * diag || off == T::ZERO {
            break;
        }
        for p in 0..3 {
            for q in p + 1..4 {
                if a[p][q] == T::ZERO {
                    continue;
                }
                // The rotation that zeroes a[p][q]: t = tan(angle), chosen |angle| <= pi/4.
                let theta = (a[q][q] - a[p][p]) / (T::TWO * a[p][q]);
                let t = {
                    let s = if theta >= T::ZERO { T::ONE } else { -T::ONE };
                    s / (theta.abs() + (theta * theta + T::ONE).sqrt())
                };
                let c = T::ONE / (t * t + T::ONE).sqrt();
                let s = t * c;
                for row in a.iter_mut() {
                    let (akp, akq) = (row[p], row[q]);
                    row[p] = c * akp - s * akq;
                    row[q] = s * akp + c * akq;
                }
                let (rp, rq) = (a[p], a[q]);
                for k in 0..4 {
                    a[p][k] = c * rp[k] - s * rq[k];
                    a[q][k] = s * rp[k] + c * rq[k];
                }
                for row in v.iter_mut() {
                    let (vp, vq) = (row[p], row[q]);
                    row[p] = c * vp - s * vq;
                    row[q] = s * vp + c * vq;
                }
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2], a[3][3]], v)
}

/// The unit eigenvector of the largest eigenvalue, and the gap to the second largest
/// (relative to the largest): the chordal mean and Davenport's q-method both need this.
pub(crate) fn top_eigenvector4<T: Real>(a: [[T; 4]; 4]) -> ([T; 4], T) {
    let (vals, vecs) = symmetric_eigen4(a);
    let mut order = [0usize, 1, 2, 3];
    order.sort_unstable_by(|&i, &j| {
        vals[j]
            .partial_cmp(&vals[i])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let (top, second) = (vals[order[0]], vals[order[1]]);
    let k = order[0];
    let gap = (top - second) / top.abs().max(T::MIN_POSITIVE);
    ([vecs[0][k], vecs[1][k], vecs[2][k], vecs[3][k]], gap)
}
