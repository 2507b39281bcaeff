//! Nearest rotation to a matrix (orthonormalisation): the lecture's "so many numbers" made good.

use crate::{Error, Matrix3, Real, Result, RotationMatrix};

/// The most Newton steps: under 10 are needed up to the accepted condition number of 1 / eps;
/// reaching the cap is [`Error::NotConverged`], never a silent result.
const MAX_STEPS: usize = 100;

/// Householder QR of a 3x3 matrix (Golub and Van Loan, Matrix Computations, 5.2): `x = Q R`,
/// `Q` a rotation (the sign of R's last row is chosen so), `R` upper triangular. Backward
/// stable: `R` is exactly that of `x + E` with `|E|` a few eps of `|x|`.
#[allow(clippy::needless_range_loop)]
fn householder_qr<T: Real>(x: Matrix3<T>) -> (Matrix3<T>, Matrix3<T>) {
    let mut r = x.to_rows();
    let mut q = [[T::ZERO; 3]; 3];
    for (i, row) in q.iter_mut().enumerate() {
        row[i] = T::ONE;
    }
    let mut det_q = T::ONE;
    for k in 0..2 {
        // The reflection I - 2 u u^T / u^T u that maps column k below the diagonal onto e_k.
        let norm = (k..3).fold(T::ZERO, |s, i| s.hypot(r[i][k]));
        if norm == T::ZERO {
            continue;
        }
        let alpha = if r[k][k] > T::ZERO { -norm } else { norm };
        let mut u = [T::ZERO; 3];
        for i in k..3 {
            u[i] = r[i][k];
        }
        u[k] -= alpha;
        let uu = (k..3).fold(T::ZERO, |s, i| s + u[i] * u[i]);
        if uu == T::ZERO {
            continue;
        }
        for j in 0..3 {
            let f = T::TWO * (k..3).fold(T::ZERO, |s, i| s + u[i] * r[i][j]) / uu;
            for i in k..3 {
                r[i][j] -= f * u[i];
            }
        }
        // Q <- Q H: columns k.. of Q.
        for row in q.iter_mut() {
            let f = T::TWO * (k..3).fold(T::ZERO, |s, i| s + row[i] * u[i]) / uu;
            for i in k..3 {
                row[i] -= f * u[i];
            }
        }
        det_q = -det_q;
    }
    if det_q < T::ZERO {
        // Q diag(1, 1, -1) and diag(1, 1, -1) R: the same product, Q a rotation.
        for row in q.iter_mut() {
            row[2] = -row[2];
        }
        for v in r[2].iter_mut() {
            *v = -*v;
        }
    }
    (Matrix3::from_rows(q), Matrix3::from_rows(r))
}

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
/// ([`Error::Singular`]); [`Error::NotConverged`] if the iteration had not settled after 100
/// steps (not seen: it would be a defect).
///
/// ```
/// use rotkit::{uses::nearest::nearest_rotation, Matrix3};
/// let noisy = Matrix3::from_rows([[1.0, 1e-3, 0.0], [0.0, 1.0, -2e-3], [1e-3, 0.0, 1.0]]);
/// let r = nearest_rotation(noisy)?;
/// assert!(r.orthonormality_defect() < 1e-15);
/// assert!(nearest_rotation(Matrix3::<f64>::ZERO).is_err());
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn nearest_rotation<T: Real>(m: Matrix3<T>) -> Result<RotationMatrix<T>> {
    if !m.is_finite() {
        return Err(Error::NotFinite { what: "matrix" });
    }
    let scale = m.max_abs();
    if scale == T::ZERO {
        return Err(Error::Singular { determinant: 0.0 });
    }
    // Work on m times a power of two (exact) that brings its largest entry into [1, 2), so that
    // neither the determinant nor the cofactors over- or underflow at any input scale.
    let p = scale.pow2_recip();
    let mut x = m.scale(p);
    let mut q = Matrix3::IDENTITY;
    let mut det0 = x.determinant();
    // The determinant formula's rounding is a few eps |x1| |x2| |x3| (the columns' lengths),
    // which swamps det X (and may flip its sign) once two singular values are small, though the
    // condition number is far below 1 / eps. Then work on R of X = Q R: R's diagonal gives
    // det(X + E), |E| ~ eps |X|, and the polar factor of X is Q times that of R.
    let columns = x.col(0).norm() * x.col(1).norm() * x.col(2).norm();
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let unreliable = !(det0.abs() > T::from_f64(16.0) * T::EPSILON * columns);
    if unreliable {
        (q, x) = householder_qr(x);
        det0 = x.get(0, 0) * x.get(1, 1) * x.get(2, 2);
    }
    // Report the matrix's own determinant unless it over- or underflows; then the scaled one's.
    let reported = |d: T| {
        let own = d / p / p / p;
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
    // Converged when a step moves no entry by more than its rounding (a few eps of an entry of
    // size 1); or when it stops shrinking once below sqrt(eps), where quadratic convergence
    // has put the iterate at the rounding level and further steps are noise.
    let converged = T::EPSILON * T::from_f64(8.0);
    let mut last = T::MAX;
    for _ in 0..MAX_STEPS {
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
        // Scaling helps only far from convergence (Higham 1986, section 3: near it, plain
        // Newton is quadratic and the scaling factor is 1 to first order); a step of 1e-2 is a
        // dimensionless switch, not a precision threshold.
        let g = if last > T::from_f64(1e-2) {
            (fy / fx).sqrt()
        } else {
            T::ONE
        };
        let next = (x.scale(g) + inv_t.scale(T::ONE / g)).scale(T::HALF);
        let step = (next - x).max_abs();
        x = next;
        if step <= converged || (step >= last && last < T::EPSILON.sqrt()) {
            return Ok(RotationMatrix::from_matrix_unchecked(q * x));
        }
        last = step;
    }
    Err(Error::NotConverged {
        what: "nearest rotation (Newton polar iteration)",
        iterations: MAX_STEPS,
        residual: last.to_f64(),
    })
}
