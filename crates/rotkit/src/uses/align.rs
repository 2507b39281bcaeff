//! Fitting a rotation to data: the rotation between two vectors, and Wahba's problem (aligning
//! two sets of vectors, as scipy's `align_vectors`).

use crate::uses::eigen::try_top_eigenvector4;
use crate::{Error, Matrix3, Real, Result, UnitQuaternion, UnitVector3, Vector3};

// A unit vector perpendicular to `n`: the cross product with the axis least aligned with it.
fn perpendicular<T: Real>(n: Vector3<T>) -> Vector3<T> {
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

impl<T: Real> UnitQuaternion<T> {
    /// The smallest rotation taking the direction of `from` to the direction of `to`.
    ///
    /// By the half-way vector `h = (f + t) / |f + t|` of the unit directions:
    /// `q = (|f + t| / 2, f x h)`, since `|f + t| = 2 cos(angle / 2)` and `|f x h| = sin(angle / 2)`.
    /// Both parts are first order in the data, so it is accurate for nearly parallel and nearly
    /// opposite vectors alike (`cos(angle/2)` as `f . h` would lose digits near opposite, and
    /// `(1 + f . t, f x t)` near opposite as well). For exactly
    /// opposite directions every axis perpendicular to them works: a half turn about a fixed
    /// choice is returned. Errors for zero or non-finite vectors.
    ///
    /// ```
    /// use rotkit::{UnitQuaternion, Vector3};
    /// let q = UnitQuaternion::from_rotation_arc(Vector3::new(1.0, 0.0, 0.0), Vector3::new(0.0, 2.0, 0.0))?;
    /// assert!((q * Vector3::X - Vector3::Y).norm() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_rotation_arc(from: Vector3<T>, to: Vector3<T>) -> Result<Self> {
        let f = UnitVector3::from_vector(from)?.into_inner();
        let t = UnitVector3::from_vector(to)?.into_inner();
        let s = f + t;
        let n = s.norm();
        if n <= T::EPSILON {
            // Opposite (to rounding): a half turn about a perpendicular axis.
            let p = perpendicular(f);
            return Ok(Self::from_wxyz_unchecked([T::ZERO, p.x, p.y, p.z]));
        }
        let v = f.cross(s / n);
        Self::new_normalize(n * T::HALF, v.x, v.y, v.z)
    }
}

/// The solution of Wahba's problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment<T: Real = f64> {
    /// The rotation `R` minimising `sum w_i |a_i - R b_i|^2`.
    pub rotation: UnitQuaternion<T>,
    /// The root of that sum at the optimum (scipy's `rssd`).
    pub rssd: T,
    /// The sensitivity matrix (scipy's): `mean(w) (sum w_i (|a_i|^2 I - a_i a_i^T))^-1`, the
    /// covariance of the estimate's small-angle error (a rotation vector in frame A) per unit
    /// measurement variance. `None` when the rotation is not determined by the data (all vectors
    /// parallel), so that the covariance is unbounded.
    pub sensitivity: Option<Matrix3<T>>,
}

/// The rotation that best maps the vectors `b` onto the vectors `a` (`a_i ~ R b_i`), weighted:
/// Wahba's problem, solved by Davenport's q-method (the eigenvector of the largest eigenvalue of
/// the 4x4 matrix `K` built from `B = sum w_i a_i b_i^T`; Markley and Crassidis, *Fundamentals
/// of Spacecraft Attitude Determination and Control*, 2014, sec. 5.5). Exact for any number of
/// pairs, including antiparallel ones.
///
/// When every pair is parallel (a single pair, or vectors along one line) the rotation about that
/// line is not determined: the smallest rotation aligning the heaviest pair is returned and
/// `sensitivity` is `None`. Errors: empty or unequal inputs, non-finite numbers, bad or zero
/// weights, or only zero vectors.
///
/// ```
/// use rotkit::{uses::align::align_vectors, UnitQuaternion, UnitVector3, Vector3};
/// let r: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::new(1.0, 2.0, 3.0)?, 0.7);
/// let b = [Vector3::X, Vector3::Y, Vector3::new(0.0, 1.0, 1.0)];
/// let a = b.map(|v| r * v);
/// let fit = align_vectors(&a, &b, None)?;
/// assert!(fit.rotation.angle_to(r) < 1e-15 && fit.rssd < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn align_vectors<T: Real>(
    a: &[Vector3<T>],
    b: &[Vector3<T>],
    weights: Option<&[T]>,
) -> Result<Alignment<T>> {
    if a.is_empty() {
        return Err(Error::EmptyInput {
            what: "vector pairs to align",
        });
    }
    if a.len() != b.len() {
        return Err(Error::WrongLength {
            what: "second vector set",
            expected: a.len(),
            got: b.len(),
        });
    }
    if let Some(w) = weights {
        if w.len() != a.len() {
            return Err(Error::WrongLength {
                what: "weights",
                expected: a.len(),
                got: w.len(),
            });
        }
    }
    let weight = |i: usize| weights.map_or(T::ONE, |w| w[i]);
    let mut total = T::ZERO;
    let mut bm = Matrix3::ZERO;
    let mut heaviest = None;
    let mut heaviest_size = T::ZERO;
    for i in 0..a.len() {
        let w = weight(i);
        if !w.is_finite() || w < T::ZERO {
            return Err(Error::BadWeight {
                index: i,
                weight: w.to_f64(),
            });
        }
        if !a[i].is_finite() || !b[i].is_finite() {
            return Err(Error::NotFinite {
                what: "vectors to align",
            });
        }
        total += w;
        bm = bm + Matrix3::from_col_vectors(a[i] * b[i].x, a[i] * b[i].y, a[i] * b[i].z).scale(w);
        let size = w * a[i].norm() * b[i].norm();
        if size > heaviest_size {
            (heaviest, heaviest_size) = (Some(i), size);
        }
    }
    if total <= T::ZERO {
        return Err(Error::ZeroTotalWeight);
    }
    let Some(k) = heaviest else {
        return Err(Error::ZeroNorm {
            what: "every vector pair",
        });
    };
    // K = [[tr B, z^T], [z, B + B^T - tr B I]], z = (B32 - B23, B13 - B31, B21 - B12), for the
    // active rotation a = R b (gain g(q) = tr(R B^T) = q^T K q).
    let g = |i: usize, j: usize| bm.get(i, j);
    let sigma = g(0, 0) + g(1, 1) + g(2, 2);
    let z = [g(2, 1) - g(1, 2), g(0, 2) - g(2, 0), g(1, 0) - g(0, 1)];
    let mut km = [[T::ZERO; 4]; 4];
    km[0][0] = sigma;
    for i in 0..3 {
        km[0][i + 1] = z[i];
        km[i + 1][0] = z[i];
        for j in 0..3 {
            km[i + 1][j + 1] = g(i, j) + g(j, i) - if i == j { sigma } else { T::ZERO };
        }
    }
    let (q, gap) = try_top_eigenvector4(km)?;
    // Fisher information of the small-angle error: sum w (|a|^2 I - a a^T).
    let mut info = Matrix3::ZERO;
    for (i, ai) in a.iter().enumerate() {
        let outer = Matrix3::from_col_vectors(*ai * ai.x, *ai * ai.y, *ai * ai.z);
        info = info + (Matrix3::IDENTITY.scale(ai.norm_squared()) - outer).scale(weight(i));
    }
    let det = info.determinant();
    let scale = info.max_abs();
    let determined = gap > T::from_f64(1e-12) && det > T::from_f64(1e-12) * scale * scale * scale;
    let rotation = if determined {
        UnitQuaternion::new_normalize(q[0], q[1], q[2], q[3])?.canonical()
    } else {
        UnitQuaternion::from_rotation_arc(b[k], a[k])?.canonical()
    };
    let mut sum = T::ZERO;
    for i in 0..a.len() {
        sum += weight(i) * (a[i] - rotation * b[i]).norm_squared();
    }
    let sensitivity = determined.then(|| {
        let mean = total / T::from_f64(a.len() as f64);
        info.cofactor().transpose().scale(mean / det)
    });
    Ok(Alignment {
        rotation,
        rssd: sum.sqrt(),
        sensitivity,
    })
}
