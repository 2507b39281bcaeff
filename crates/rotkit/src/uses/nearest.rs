//! Nearest rotation to a matrix (orthonormalisation): the lecture's "so many numbers" made good.

use crate::{Error, Matrix3, Real, Result, RotationMatrix};

/// The rotation nearest to `m` in the Frobenius norm: the orthogonal factor `U` of the polar
/// decomposition `m = U H`, for any finite matrix with positive determinant.
///
/// Method: Newton's iteration for the polar factor, `X <- (g X + X^-T / g) / 2`, with Higham's
/// Frobenius-norm scaling `g = sqrt(|X^-1|_F / |X|_F)` while far from convergence (N. J. Higham,
/// "Computing the polar decomposition, with applications", SIAM J. Sci. Stat. Comput. 7, 1986).
/// It converges quadratically from any non-singular start, in 1 to 3 steps for the nearly
/// orthonormal matrices met in practice and under 10 for `cond(m) = 1e8`. `X^-T` is the
/// cofactor matrix over the determinant (three cross products).
///
/// Errors: a non-finite entry, a negative determinant ([`Error::Reflection`]), or a matrix
/// singular to working precision, with a condition number above `1 / eps`
/// ([`Error::Singular`]).
///
/// ```
/// use rotkit::{uses::nearest::nearest_rotation, Matrix3};
/// let noisy = Matrix3::from_rows([[1.0, 1e-3, 0.0], [0.0, 1.0, -2e-3], [1e-3, 0.0, 1.0]]);
/// let r = nearest_rotation(&noisy)?;
/// assert!(r.orthonormality_defect() < 1e-15);
/// assert!(nearest_rotation(&Matrix3::<f64>::ZERO).is_err());
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn nearest_rotation<T: Real>(m: &Matrix3<T>) -> Result<RotationMatrix<T>> {
    if !m.is_finite() {
        return Err(Error::NotFinite { what: "matrix" });
    }
    let scale = m.max_abs();
    if scale == T::ZERO {
        return Err(Error::Singular { determinant: 0.0 });
    }
    // Work on m times a power of two (exact) that brings its largest entry into [1, 2), so that
    // neither the determinant nor the cofactors over- or underflow at any input scale.
    let mut x = m.scale(scale.pow2_recip());
    let det0 = x.determinant();
    // Report the matrix's own determinant unless it over- or underflows; then the scaled one's.
    let reported = |d: T| {
        let own = m.determinant();
        if own.is_finite() && own != T::ZERO {
            own.to_f64()
        } else {
            d.to_f64()
        }
    };
    if det0 < T::ZERO {
        return Err(Error::Reflection {
            determinant: reported(det0),
        });
    }
    // Singular to working precision when cond_F = |X|_F |X^-1|_F = |X|_F |cof X|_F / det
    // exceeds 1 / eps (NaN-safe: a failed comparison counts as singular).
    let cond = x.frobenius_norm() * x.cofactor().frobenius_norm() / det0;
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let singular = !(det0 > T::ZERO && cond < T::ONE / T::EPSILON);
    if singular {
        return Err(Error::Singular {
            determinant: reported(det0),
        });
    }
    let converged = T::EPSILON * T::from_f64(8.0);
    let mut last = T::MAX;
    for _ in 0..100 {
        let det = x.determinant();
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        let lost = !(det > T::ZERO);
        if lost {
            return Err(Error::Singular {
                determinant: reported(det0),
            });
        }
        let inv_t = x.cofactor().scale(T::ONE / det);
        let fx = x.frobenius_norm();
        let fy = inv_t.frobenius_norm();
        // Scaling helps only far from convergence; near it, plain Newton is quadratic.
        let g = if last > T::from_f64(1e-2) {
            (fy / fx).sqrt()
        } else {
            T::ONE
        };
        let next = (x.scale(g) + inv_t.scale(T::ONE / g)).scale(T::HALF);
        let step = (next - x).max_abs();
        x = next;
        if step <= converged || (step >= last && last < T::from_f64(1e-6)) {
            break;
        }
        last = step;
    }
    Ok(RotationMatrix::from_matrix_unchecked(x))
}
