//! Other arrangements of the same arithmetic, benchmarked beside the library (the `candidate`
//! rows of docs/BENCHMARKS.md). (The first of them, a one-normalisation matrix-to-quaternion,
//! is now the library's `UnitQuaternion::from_rotation_matrix`.) Each computes the
//! same value as the library function it shadows (the tests below check agreement to a few ulp
//! and the exact canonical sign); the library's accuracy harness is the judge before one lands.
//!
//! They use rotkit's public API only, generic over the scalar as the library is.

use rotkit::{Real, RotationMatrix, RotationVector, UnitQuaternion, Vector3};

#[inline(always)]
fn select<T>(c: bool, a: T, b: T) -> T {
    if c { a } else { b }
}

/// Matrix to quaternion without a branch, for batch kernels: as the library's
/// `UnitQuaternion::from_rotation_matrix` (`a = 4 q_k q`, `q = a / |a|`), with all ten
/// sums formed and the chosen four taken by selects, and the canonical sign that of the first
/// non-zero component. A loop over a slice of these vectorises; its speed does not depend on the
/// data.
#[inline]
#[must_use]
pub fn mat_to_quat_branchless<T: Real>(r: &RotationMatrix<T>) -> UnitQuaternion<T> {
    let m = r.to_rows();
    let (m11, m22, m33) = (m[0][0], m[1][1], m[2][2]);
    let (d1, d2, d3) = (m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]);
    let (s1, s2, s3) = (m[0][1] + m[1][0], m[0][2] + m[2][0], m[1][2] + m[2][1]);
    let tr = m11 + m22 + m33;
    let cw = tr >= m11.max(m22).max(m33);
    let cx = !cw & (m11 >= m22) & (m11 >= m33);
    let cy = !cw & !cx & (m22 >= m33);
    let one = T::ONE;
    let tw = one + tr;
    let tx = one + m11 - m22 - m33;
    let ty = one - m11 + m22 - m33;
    let tz = one - m11 - m22 + m33;
    let a0 = select(cw, tw, select(cx, d1, select(cy, d2, d3)));
    let a1 = select(cw, d1, select(cx, tx, select(cy, s1, s2)));
    let a2 = select(cw, d2, select(cx, s1, select(cy, ty, s3)));
    let a3 = select(cw, d3, select(cx, s2, select(cy, s3, tz)));
    let n = (a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3).sqrt();
    let z = T::ZERO;
    let lead = select(a0 != z, a0, select(a1 != z, a1, select(a2 != z, a2, a3)));
    let n = select(lead < z, -n, n);
    UnitQuaternion::from_wxyz_unchecked([a0 / n + z, a1 / n + z, a2 / n + z, a3 / n + z])
}

/// Quaternion to rotation vector with the canonical sign folded into the scale:
/// `k = 2 atan2(|u|, |w|) / |u|` (`2 / |w|` at `|u| = 0`), `v = +-k u`, instead of negating the
/// quaternion behind a branch on the sign of `w`. The library's path is kept for `w == 0`
/// exactly. The library now does the same with its own `atan2`; this one calls libm's (glibc's),
/// so the row beside it measures that `atan2` alone (docs/BENCHMARKS.md, recommendation 2).
#[inline]
#[must_use]
pub fn quat_to_rotvec<T: Real>(q: UnitQuaternion<T>) -> RotationVector<T> {
    let w = q.w();
    if w == T::ZERO {
        return RotationVector::from_quaternion(q);
    }
    let u = q.vector();
    let n = u.norm();
    let aw = w.abs();
    let k = if n == T::ZERO {
        T::TWO / aw
    } else {
        T::TWO * n.atan2(aw) / n
    };
    let k = if w < T::ZERO { -k } else { k };
    let v = u * k;
    // `+ 0` turns -0 into +0, as the library's canonical() does.
    let z = T::ZERO;
    RotationVector::new_unchecked(Vector3::new(v.x + z, v.y + z, v.z + z))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{matrix_rows, quaternions};
    use rotkit::{AxisAngle, UnitVector3};

    fn ulps(a: f64, b: f64) -> f64 {
        (a - b).abs() / f64::EPSILON
    }

    fn special_matrices() -> Vec<RotationMatrix> {
        let axes = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [-1.0, 0.0, 0.0],
            [0.0, 0.0, -1.0],
            [1.0, -1.0, 0.0],
            [-1.0, 1.0, 0.0],
            [0.0, -1.0, 1.0],
            [0.0, 1.0, -1.0],
            [-1.0, -1.0, 1.0],
            [-3.0, 0.0, 4.0],
            [1.0, -2.0, 3.0],
        ];
        let pi = std::f64::consts::PI;
        let angles = [
            0.0,
            1e-300,
            1e-20,
            1e-8,
            0.5,
            1.0,
            2.0,
            3.0,
            pi - 1e-8,
            pi,
            -pi,
            4.0,
            6.0,
        ];
        let mut ms = Vec::new();
        for a in axes {
            for t in angles {
                let n = UnitVector3::new(a[0], a[1], a[2]).unwrap();
                ms.push(AxisAngle::new(n, t).to_rotation_matrix());
            }
        }
        let exact = [
            [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
            [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]],
            [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]],
            [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]],
            [[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]],
            [[-0.0, -1.0, 0.0], [1.0, -0.0, -0.0], [0.0, 0.0, 1.0]],
            [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            [[1.0, -0.0, 0.0], [0.0, 1.0, -0.0], [-0.0, 0.0, 1.0]],
        ];
        ms.extend(
            exact
                .iter()
                .map(|&r| RotationMatrix::from_rows_unchecked(r)),
        );
        ms.extend(
            quaternions(20_000, 11)
                .into_iter()
                .map(|q| RotationMatrix::from_rows_unchecked(matrix_rows(q))),
        );
        ms
    }

    /// Same value as the library to a few ulp, and bit for bit the same sign on every component
    /// (so the canonical form, the -0 rule included, is kept).
    fn agrees(lib: [f64; 4], cand: [f64; 4]) -> bool {
        lib.iter()
            .zip(cand)
            .all(|(&a, b)| ulps(a, b) <= 2.0 && (a.is_sign_negative() == b.is_sign_negative()))
    }

    #[test]
    fn mat_to_quat_candidates_agree_with_the_library() {
        for m in special_matrices() {
            let lib = m.to_quaternion().to_wxyz();
            let b = mat_to_quat_branchless(&m).to_wxyz();
            assert!(agrees(lib, b), "{:?}: {lib:?} vs {b:?}", m.to_rows());
        }
    }

    #[test]
    fn quat_to_rotvec_candidate_agrees_with_the_library() {
        let mut qs: Vec<UnitQuaternion> = quaternions(20_000, 12)
            .into_iter()
            .map(UnitQuaternion::from_wxyz_unchecked)
            .collect();
        for q in [
            [0.0, 1.0, 0.0, 0.0],
            [0.0, -0.6, 0.0, 0.8],
            [-1.0, 0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
        ] {
            qs.push(UnitQuaternion::from_wxyz_unchecked(q));
        }
        for q in qs {
            let (a, b) = (
                RotationVector::from_quaternion(q).vector(),
                quat_to_rotvec(q).vector(),
            );
            // The same arithmetic, but for the library's own atan2 (within 1.5 ulp, libm's
            // within 0.5), whose difference the division and the product after it may each
            // round apart by one more ulp: 4 eps relative, and the same signs (the canonical
            // form).
            for (x, y) in a.to_array().into_iter().zip(b.to_array()) {
                let rel = (x - y).abs() / (f64::EPSILON * x.abs().max(f64::MIN_POSITIVE));
                assert!(rel <= 4.0, "{q:?}: {a:?} vs {b:?}");
                assert_eq!(x.is_sign_negative(), y.is_sign_negative(), "{q:?}");
            }
        }
    }
}
