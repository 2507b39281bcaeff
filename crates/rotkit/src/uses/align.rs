//! Fitting a rotation to data: Wahba's problem (aligning two sets of vectors, as scipy's
//! `align_vectors`). The rotation between two vectors is
//! [`UnitQuaternion::from_rotation_arc`] (in the quaternion's file).

use crate::uses::svd3::{Svd3, svd3};
use crate::{
    Error, Matrix3, Real, Result, RotationMatrix, RotationVector, UnitQuaternion, UnitVector3,
    Vector3,
};

/// The solution of Wahba's problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment<T: Real = f64> {
    /// The rotation `R` minimising `sum w_i |a_i - R b_i|^2`.
    pub rotation: UnitQuaternion<T>,
    /// The root of that sum at the optimum (scipy's `rssd`; a pair with an infinite weight,
    /// aligned exactly by construction, counts as zero, as in scipy).
    pub rssd: T,
    /// scipy's sensitivity matrix, `mean(w) / zeta (kappa I + B B^T)` from the signed singular
    /// values `s` of `B = sum w_i a_i b_i^T` (`zeta = (s1 + s2)(s2 + s3)(s3 + s1)`,
    /// `kappa = s1 s2 + s2 s3 + s3 s1`). It equals `mean(w) H^-1`, with `H` the Hessian of
    /// the loss in the small-angle error (a rotation vector in frame A), which is how it is
    /// computed here: the covariance of that error per unit measurement variance.
    ///
    /// `None` when it is not meaningful or not representable: the rotation is not determined
    /// (all pairs parallel, or a degenerate fit; the covariance is unbounded), one pair has an
    /// infinite weight or outweighs all the others together by more than `1 / eps` (then it
    /// is aligned exactly, as scipy does for an infinite weight, and scipy refuses to give a
    /// sensitivity), there is a single pair, or an entry overflows.
    pub sensitivity: Option<Matrix3<T>>,
}

/// The rotation that best maps the vectors `b` onto the vectors `a` (`a_i ~ R b_i`), weighted:
/// Wahba's problem, with scipy's `align_vectors` semantics.
///
/// Method: the SVD of `B = sum w_i a_i b_i^T` gives the optimum `U diag(1, 1, det U V^T) V^T`
/// (Markley, "Attitude determination using vector observations and the singular value
/// decomposition", J. Astronaut. Sci. 36, 1988), which is then refined by Newton's method on
/// the loss itself: the gradient `sum w_i (R b_i) x a_i` is formed from residuals and the
/// Hessian in the basis of `B`'s left singular vectors, so that neither is limited by the
/// rounding of `B` (whose error, `eps |B|`, would move the rotation about a weakly held axis
/// by `eps` times the weight ratio). Each pair is scaled by powers of two first (exact), so
/// any finite magnitudes work, mixed freely. Exact data are fitted exactly (to a few eps) at
/// any weight ratio and any scale. When B's singular values say the fit is well conditioned
/// (`(s0 + s1) / (s1 + s2) <= 1024`), one Newton step from the residuals' gradient with the
/// Hessian from those singular values (`U diag(s1 + s2, s0 + s2, s0 + s1) U^T`) ends the
/// refinement if it is below `sqrt(eps / 16384)` (Newton's error after it is then under
/// `eps / 16`); the full iteration, with its Hessian and the levers that judge
/// ill-conditioned fits, runs otherwise.
///
/// An infinite weight (at most one) aligns its pair exactly and fits the rotation about it to
/// the other pairs (scipy's rule; "align-constrain"). A pair that outweighs all the others
/// together by more than `1 / eps` is treated the same way (the difference is below rounding).
///
/// When the rotation is not determined (all pairs parallel to working precision, or the top
/// two eigenvalues of Davenport's matrix equal to working precision), the smallest rotation
/// aligning the heaviest pair is returned and `sensitivity` is `None`; the decision uses only
/// scale-free ratios. Errors: empty or unequal inputs, non-finite vectors, negative or NaN
/// weights, more than one infinite weight ([`Error::TooLarge`]), zero total weight, only zero
/// vectors (or a zero vector in the infinitely weighted pair), or a refinement that does not
/// converge.
///
/// ```
/// use rotkit::{uses::align::align_vectors, UnitQuaternion, UnitVector3, Vector3};
/// let r: UnitQuaternion = UnitQuaternion::from_axis_angle(UnitVector3::new(1.0, 2.0, 3.0)?, 0.7);
/// let b = [Vector3::X, Vector3::Y, Vector3::new(0.0, 1.0, 1.0)];
/// let a = b.map(|v| r * v);
/// let fit = align_vectors(&a, &b, None)?;
/// assert!(fit.rotation.angle_to(r) < 1e-15 && fit.rssd < 1e-15);
/// // An infinite weight aligns its pair exactly.
/// let fit = align_vectors(&a, &b, Some(&[f64::INFINITY, 1.0, 1.0]))?;
/// assert!((fit.rotation * b[0] - a[0]).norm() < 1e-15 && fit.sensitivity.is_none());
/// # Ok::<(), rotkit::Error>(())
/// ```
pub fn align_vectors<T: Real>(
    a: &[Vector3<T>],
    b: &[Vector3<T>],
    weights: Option<&[T]>,
) -> Result<Alignment<T>> {
    align_determined(a, b, weights).map(|(fit, _)| fit)
}

/// [`align_vectors`] with whether the rotation is determined (`false` on the path that
/// returns the smallest rotation aligning the heaviest pair); for point-set registration.
pub(crate) fn align_determined<T: Real>(
    a: &[Vector3<T>],
    b: &[Vector3<T>],
    weights: Option<&[T]>,
) -> Result<(Alignment<T>, bool)> {
    align_with(a, b, weights, true).map(|(fit, det, _)| (fit, det))
}

/// [`align_determined`], with the fast path allowed or not, and whether it was taken.
fn align_with<T: Real>(
    a: &[Vector3<T>],
    b: &[Vector3<T>],
    weights: Option<&[T]>,
    fast: bool,
) -> Result<(Alignment<T>, bool, bool)> {
    let infinite = check_input(a, b, weights)?;
    let d = Data::scaled(a, b, weights);
    if let Some(k) = infinite {
        if d.a(k) == Vector3::ZERO || d.b(k) == Vector3::ZERO {
            return Err(Error::ZeroNorm {
                what: "infinitely weighted vector pair",
            });
        }
        return d.exact_pair(k).map(|f| (f, true, false));
    }
    let (k, heavy, total, bm) = weight_matrix(&d)?;
    // (Its rounding, eps total, matters only at the switch below, where both ways are good.)
    let others = total - heavy;
    let eps = T::EPSILON;
    if others <= eps * heavy {
        // One pair outweighs the rest by more than 1/eps (or is alone). Aligning it exactly
        // moves the optimum by under eps times the misfit of the rest (the others' torque over
        // its stiffness), while the fit about its axis would now carry its rounding times the
        // weight ratio: the rotation about it is fitted to the rest instead.
        return d.exact_pair(k).map(|f| (f, true, false));
    }
    let svd = svd3(&bm)?;
    // Well conditioned: Markley's optimum, one Newton step from the residuals' gradient
    // with the Hessian from B's singular values (no pass for the Hessian or for the levers
    // that judge ill-conditioned fits), the careful refinement below only if that step is
    // not small enough to be the last.
    if fast && well_conditioned(&svd, T::MIN_POSITIVE) {
        let q0 = svd_rotation(&svd)?;
        let m0 = q0.to_rotation_matrix().matrix();
        let mut g = Vector3::ZERO;
        for i in d.used() {
            // `residual`, with `|c| / |a|` from one square root.
            let (a, c) = (d.a(i), m0 * d.b(i));
            let (na, nc) = (a.norm_squared(), c.norm_squared());
            let r = if na > T::ZERO {
                c - a * (nc / na).sqrt()
            } else {
                c
            };
            g += r.cross(a) * d.w(i);
        }
        if let Some((q, _)) = fast_newton(q0, &svd, g)? {
            let rotation = q.canonical();
            let fit = Alignment {
                rotation,
                rssd: d.rssd(rotation)?,
                sensitivity: sensitivity(&d, None, &svd, false),
            };
            return Ok((fit, true, true));
        }
    }
    let q = initial_rotation(&d, &svd, others < eps.sqrt() * heavy)?;
    let Some((q, sys, by_hessian)) = refine(&d, q, &svd)? else {
        // The smallest rotation aligning the heaviest pair.
        let rotation = UnitQuaternion::from_rotation_arc(d.b(k), d.a(k))?.canonical();
        let fit = Alignment {
            rotation,
            rssd: d.rssd(rotation)?,
            sensitivity: None,
        };
        return Ok((fit, false, false));
    };
    let rotation = q.canonical();
    let fit = Alignment {
        rotation,
        rssd: d.rssd(rotation)?,
        sensitivity: sensitivity(&d, Some(&sys), &svd, by_hessian),
    };
    Ok((fit, true, false))
}

/// The checks of [`align_vectors`]' input, in its order of errors; the index of the pair with
/// an infinite weight, if any.
fn check_input<T: Real>(
    a: &[Vector3<T>],
    b: &[Vector3<T>],
    weights: Option<&[T]>,
) -> Result<Option<usize>> {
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
    let mut infinite = None;
    let mut wmax = T::ZERO;
    for i in 0..a.len() {
        let w = weight(i);
        let inf = w > T::MAX;
        if inf && infinite.is_some() {
            return Err(Error::TooLarge {
                what: "number of infinite weights",
                value: 2.0,
                limit: 1.0,
            });
        }
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        let bad = !(w >= T::ZERO);
        if bad {
            return Err(Error::BadWeight {
                index: i,
                weight: w.to_f64(),
            });
        }
        if inf {
            infinite = Some(i);
        } else {
            wmax = wmax.max(w);
        }
        if !a[i].is_finite() || !b[i].is_finite() {
            return Err(Error::NotFinite {
                what: "vectors to align",
            });
        }
    }
    if wmax == T::ZERO && infinite.is_none() {
        return Err(Error::ZeroTotalWeight);
    }
    Ok(infinite)
}

/// Build B: `B = sum w_i a_i b_i^T` over the scaled pairs, with the heaviest pair by
/// `w |a| |b|`, its size and the total size.
fn weight_matrix<T: Real>(d: &Data<'_, T>) -> Result<(usize, T, T, Matrix3<T>)> {
    let (mut k, mut heavy, mut total) = (0, T::ZERO, T::ZERO);
    let mut bm = Matrix3::ZERO;
    for i in d.used() {
        let (ai, bi, w) = (d.a(i), d.b(i), d.w(i));
        // (One square root: the scaled or plain magnitudes keep the product of squares in
        // range.)
        let size = w * (ai.norm_squared() * bi.norm_squared()).sqrt();
        total += size;
        if size > heavy {
            (k, heavy) = (i, size);
        }
        bm = bm + Matrix3::from_col_vectors(ai * bi.x, ai * bi.y, ai * bi.z).scale(w);
    }
    if heavy == T::ZERO {
        return Err(Error::ZeroNorm {
            what: "every vector pair",
        });
    }
    Ok((k, heavy, total, bm))
}

/// Solve: the optimum `U V^T` from B's SVD (`svd` carries the sign of `det U V^T`; Markley
/// 1988), then, when one pair outweighs the rest by over `1 / sqrt(eps)` (`dominant`), the
/// rotation about the weakest axis exactly.
fn initial_rotation<T: Real>(
    d: &Data<'_, T>,
    svd: &Svd3<T>,
    dominant: bool,
) -> Result<UnitQuaternion<T>> {
    let e = svd.u;
    let mut q = svd_rotation(svd)?;
    // When one pair outweighs the rest by over 1/sqrt(eps), the rotation about the weakest
    // axis (e0, B's first left singular vector) exactly: the SVD's error there grows with the
    // weight ratio, and the loss along that circle is C cos phi + S sin phi, maximal at
    // atan2(S, C). (Below that the SVD is within the refinement's reach.)
    if dominant {
        let (mut s, mut c) = (T::ZERO, T::ZERO);
        for i in d.used() {
            let (ai, ci, w) = (d.a(i), q * d.b(i), d.w(i));
            s += w * residual(ai, ci).cross(ai).dot(e[0]);
            c += w * e[0].cross(ci).dot(e[0].cross(ai));
        }
        q = UnitQuaternion::from_axis_angle(UnitVector3::from_vector(e[0])?, s.atan2(c)) * q;
    }
    Ok(q)
}

/// Markley's optimum `U V^T` from B's SVD (whose `s2` carries the sign of `det U V^T`, so
/// this is `U diag(1, 1, det U V^T) V^T` of the unsigned SVD), as a unit quaternion.
pub(crate) fn svd_rotation<T: Real>(svd: &Svd3<T>) -> Result<UnitQuaternion<T>> {
    let mut r0 = Matrix3::ZERO;
    for j in 0..3 {
        let (u, v) = (svd.u[j], svd.v[j]);
        r0 = r0 + Matrix3::from_col_vectors(u * v.x, u * v.y, u * v.z);
    }
    let q0 = RotationMatrix::from_matrix_unchecked(r0).to_quaternion();
    UnitQuaternion::new_normalize(q0.w(), q0.x(), q0.y(), q0.z())
}

/// The largest condition number `(s0 + s1) / (s1 + s2)` of B for which the fast path (one
/// Newton step with the Hessian from B's singular values) is taken.
const FAST_CONDITION: f64 = 1024.0;

/// Whether the fit is well conditioned enough for the fast path, judged from B's (signed)
/// singular values: `s1 + s2 >= (s0 + s1) / 1024`, and `s1 + s2` at least `floor` (the caller's
/// margin against underflow of the residuals' squares). Singular values carry an absolute
/// error of a few `eps s0` (any weights): with `s1 + s2 >= s0 / 1024` the test's own error is
/// below `1024 eps` relative, so a fit it passes is well conditioned. It implies
/// [`determined_by_svd`], no dominant pair (one outweighing the rest by `1 / sqrt(eps)` gives
/// `s1 + s2 <= sqrt(eps) s0`) and no collinear set.
pub(crate) fn well_conditioned<T: Real>(svd: &Svd3<T>, floor: T) -> bool {
    let (s0, s1, s2) = (svd.s[0], svd.s[1], svd.s[2]);
    let weak = s1 + s2;
    weak.is_finite() && weak >= floor && weak * T::from_f64(FAST_CONDITION) >= s0 + s1
}

/// One Newton step of the fast path from `q` (Markley's optimum from `svd`), given the gain's
/// gradient `g = sum w (R b) x a` at `q` formed from residuals (frame A). The Hessian is
/// taken from B's singular values, `H = U diag(s1 + s2, s0 + s2, s0 + s1) U^T` (its value at
/// the optimum; the refinement's own comment derives the loss's expansion). `None` when the
/// step exceeds `sqrt(eps / (16 c))` (`c` = [`FAST_CONDITION`]): Newton's error after a step
/// `t` is about `c t^2` (the Hessian's variation over its smallest eigenvalue), so below that
/// bound it is under `eps / 16`, and the step itself carries the gradient's rounding times
/// `|H^-1|`, the floor of any method. A step below `eps / 4` changes none of `q`'s
/// components beyond its own rounding and is not taken. With the new rotation, the step
/// taken (zero if none) as a rotation vector in frame A.
pub(crate) fn fast_newton<T: Real>(
    q: UnitQuaternion<T>,
    svd: &Svd3<T>,
    g: Vector3<T>,
) -> Result<Option<(UnitQuaternion<T>, Vector3<T>)>> {
    let (s0, s1, s2) = (svd.s[0], svd.s[1], svd.s[2]);
    let h = [s1 + s2, s0 + s2, s0 + s1];
    let e = svd.u;
    let delta =
        e[0] * (g.dot(e[0]) / h[0]) + e[1] * (g.dot(e[1]) / h[1]) + e[2] * (g.dot(e[2]) / h[2]);
    let t = delta.norm();
    let limit = (T::EPSILON / T::from_f64(16.0 * FAST_CONDITION)).sqrt();
    // (Written to be false for NaN too.)
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if !(t <= limit) {
        return Ok(None);
    }
    if t <= T::from_f64(0.25) * T::EPSILON {
        return Ok(Some((q, Vector3::ZERO)));
    }
    // exp(delta) = (cos(t/2), sin(t/2) n) is (1, delta/2) to within t^2/8, below 2^-69 here:
    // the step is the product with that (whose norm is 1 to within the same).
    let h = delta * T::HALF;
    let step = UnitQuaternion::from_wxyz_unchecked([T::ONE, h.x, h.y, h.z]);
    Ok(Some((step * q, delta)))
}

/// Whether B's singular values determine the fit: `s1 + s2` above `8 eps` of `s0 + s1`.
fn determined_by_svd<T: Real>(svd: &Svd3<T>) -> bool {
    let (s0, s1, s2) = (svd.s[0], svd.s[1], svd.s[2]);
    s1 + s2 > T::from_f64(8.0) * T::EPSILON * (s0 + s1)
}

/// The refined fit, Newton's system at it and whether its Hessian determines the rotation.
type Refined<T> = (UnitQuaternion<T>, System<T>, bool);

/// The refinement by Newton's method on the loss from `q`: the fit, Newton's system at it and
/// whether its Hessian determines the rotation; `None` when the rotation is not determined.
fn refine<T: Real>(
    d: &Data<'_, T>,
    mut q: UnitQuaternion<T>,
    svd: &Svd3<T>,
) -> Result<Option<Refined<T>>> {
    let e = svd.u;
    let eps = T::EPSILON;
    let mut sys = d.newton(q, &e, true);
    if sys.held == T::ZERO {
        // All pairs parallel to the weak axis (to rounding), wherever the iteration stands.
        return Ok(None);
    }
    // Maximise the gain sum w a.(R b). Along a unit rotation vector n (frame A) it is exactly
    // g0 + sin(t) n.g - (1 - cos(t)) n^T H n, with gradient g = sum w c x a (c = R b) and
    // H = sum w ((a.c) I - sym(a c^T)): each step takes Newton's direction H^-1 g (the
    // gradient where H is not positive definite) and the exact best angle along it,
    // t = atan2(n.g, n^T H n). It never lowers the gain and is Newton's step near the optimum.
    // Newton converges in a few steps; where H is not positive definite the steps are the
    // gradient's (linear convergence): extreme weight ratios (1e300) took 31 to 45 of them.
    const STEPS: usize = 100;
    let mut last = T::MAX;
    let mut converged = false;
    // Where H is not positive definite (within the noise of a fit so ill-conditioned that
    // the Hessian changes sign across it), the noise is judged from B's singular values:
    // eps times the condition (s0 + s1) / (s1 + s2).
    let (s0, s1, s2) = (svd.s[0], svd.s[1], svd.s[2]);
    let by_svd = determined_by_svd(svd);
    let floor_svd = T::from_f64(4.0) * eps * (T::ONE + (s0 + s1) / (s1 + s2).max(T::MIN_POSITIVE));
    for _ in 0..STEPS {
        let Some((n_e, floor)) = sys.direction() else {
            converged = true; // a zero gradient: at the optimum exactly
            break;
        };
        let slope = n_e[0] * sys.g[0] + n_e[1] * sys.g[1] + n_e[2] * sys.g[2];
        let mut curve = T::ZERO;
        for l in 0..3 {
            for m in 0..3 {
                curve += n_e[l] * sys.h[l][m] * n_e[m];
            }
        }
        let t = slope.atan2(curve);
        let floor = floor.unwrap_or(floor_svd);
        // A correction below a quarter of the rounding of q's components changes none of them
        // (or by an ulp, below the fit's own rounding): the fit is q, and Newton's system at q
        // the one in hand. Skipping that last pass saves a third of the time of a
        // well-conditioned fit (one system of two).
        if t.abs() <= T::from_f64(0.25) * eps && t <= floor {
            converged = true;
            last = t;
            break;
        }
        let delta = (e[0] * n_e[0] + e[1] * n_e[1] + e[2] * n_e[2]) * t;
        q = RotationVector::new(delta)?.to_quaternion() * q;
        let next = d.newton(q, &e, false);
        sys = System {
            lever: sys.lever,
            noise: sys.noise,
            held: sys.held,
            ..next
        };
        last = t;
        if t <= floor {
            converged = true;
            break;
        }
    }
    // Determined when the Hessian at the fit says so (accurate for weighted data, where B's
    // small singular values are not), or B's singular values do (accurate where the fit is so
    // ill-conditioned that the Hessian at it is noise).
    let by_hessian = sys.determined();
    if !by_hessian && !by_svd {
        return Ok(None);
    }
    if !converged {
        return Err(Error::NotConverged {
            what: "Wahba fit (Newton refinement)",
            iterations: STEPS,
            residual: last.to_f64(),
        });
    }
    Ok(Some((q, sys, by_hessian)))
}

/// Sensitivity: `mean(w) H^-1` in the data's units, or `None` (see [`Alignment::sensitivity`]).
fn sensitivity<T: Real>(
    d: &Data<'_, T>,
    sys: Option<&System<T>>,
    svd: &Svd3<T>,
    by_hessian: bool,
) -> Option<Matrix3<T>> {
    let e = svd.u;
    let eps = T::EPSILON;
    let (s0, s1, s2) = (svd.s[0], svd.s[1], svd.s[2]);
    let by_svd = determined_by_svd(svd);
    // H^-1: from B's singular values (H = U diag(s1 + s2, s0 + s2, s0 + s1) U^T at the
    // optimum; scipy's formula) when they give it well, to eps times a condition number up to
    // 1/sqrt(eps); else at the fit, in the graded basis (accurate for weighted data, whose
    // small singular values B does not carry); else from the singular values if they
    // determine the fit at all.
    let from_svd = || {
        let mut m = [[T::ZERO; 3]; 3];
        m[0][0] = T::ONE / (s1 + s2);
        m[1][1] = T::ONE / (s0 + s2);
        m[2][2] = T::ONE / (s0 + s1);
        Some(m)
    };
    let hinv = if by_svd && s1 + s2 >= eps.sqrt() * (s0 + s1) {
        from_svd()
    } else if let Some(h) = sys.and_then(System::inverse).filter(|_| by_hessian) {
        Some(h)
    } else if by_svd {
        from_svd()
    } else {
        None
    };
    hinv.and_then(|h| {
        // mean(w) H^-1 in the data's units: H is 2^top times the scaled one.
        let count = T::from_f64(d.a.len() as f64);
        let mean = d.used().fold(T::ZERO, |acc, i| acc + d.raw_w(i) / count);
        let f = ldexp(mean, -d.top);
        let mut m = Matrix3::ZERO;
        for l in 0..3 {
            for j in 0..3 {
                let el = e[l] * (h[l][j] * f);
                m = m + Matrix3::from_col_vectors(el * e[j].x, el * e[j].y, el * e[j].z);
            }
        }
        m.is_finite().then_some(m)
    })
}

/// `c - (|c| / |a|) a`: the part of `c` off the direction of `a`, small when the pair fits,
/// so that `residual(a, c) x a` (which is `c x a`) is accurate along `a` too.
fn residual<T: Real>(a: Vector3<T>, c: Vector3<T>) -> Vector3<T> {
    let na = a.norm();
    if na == T::ZERO {
        return c;
    }
    c - a * (c.norm() / na)
}

/// `floor(log2 x)` for finite `x > 0` (0 for 0), exactly, from the bits.
pub(crate) fn log2_floor<T: Real>(x: T) -> i32 {
    let bits = x.to_f64().to_bits();
    let e = ((bits >> 52) & 0x7ff) as i32;
    if e == 0 {
        let m = bits & ((1u64 << 52) - 1);
        if m == 0 {
            return 0;
        }
        return 63 - m.leading_zeros() as i32 - 1074;
    }
    e - 1023
}

/// `x 2^k`, exactly unless the result is subnormal, in steps the scalar can represent.
pub(crate) fn ldexp<T: Real>(mut x: T, mut k: i32) -> T {
    // 2^100 and 2^-100 are normal in f32 and f64 alike.
    let step = 100;
    let up = T::from_f64(f64::from_bits(((step + 1023) as u64) << 52));
    let down = T::from_f64(f64::from_bits(((1023 - step) as u64) << 52));
    if x == T::ZERO {
        return x; // (and the last factor below, 2^k with |k| <= 100, is then always finite)
    }
    while k > step {
        x *= up;
        k -= step;
    }
    while k < -step {
        x *= down;
        k += step;
    }
    x * T::from_f64(f64::from_bits(((k + 1023) as u64) << 52))
}

/// The input, each pair scaled by powers of two (see [`align_vectors`]).
struct Data<'x, T: Real> {
    a: &'x [Vector3<T>],
    b: &'x [Vector3<T>],
    weights: Option<&'x [T]>,
    /// The largest `order`.
    top: i32,
    /// No scaling needed (f64 with moderate magnitudes).
    plain: bool,
}

impl<'x, T: Real> Data<'x, T> {
    /// Each pair scaled on its own by exact powers of two: its vectors to a largest entry in
    /// [1, 2), its weight so that w |a| |b| keeps its ratio to the largest pair's, which is
    /// brought to [1, 8). The problem is unchanged (each pair enters as w a b^T), and no
    /// product over- or underflows unless a pair is negligible (2^-1000 of the largest).
    fn scaled(a: &'x [Vector3<T>], b: &'x [Vector3<T>], weights: Option<&'x [T]>) -> Self {
        let mut d = Data {
            a,
            b,
            weights,
            top: 0,
            plain: false,
        };
        // When every magnitude is within 2^+-60 (f64) no product can over- or underflow, not
        // even the Hessian's determinant (2^+-550 at most), and the scaling is skipped for
        // speed.
        let moderate = |e: i32, lim: i32| (-lim..=lim).contains(&e);
        d.plain = (0..a.len()).all(|i| {
            let w = d.raw_w(i);
            w == T::ZERO
                || (moderate(d.ea(i), 60)
                    && moderate(d.eb(i), 60)
                    && (w > T::MAX || moderate(log2_floor(w), 60)))
        }) && T::MAX > T::from_f64(1e300);
        if !d.plain {
            d.top = d.used().map(|i| d.order(i)).max().unwrap_or(0);
        }
        d
    }

    /// Pair `k` aligned exactly and the rotation about it fitted to the rest
    /// ([`constrained`]), with its residual; no sensitivity.
    fn exact_pair(&self, k: usize) -> Result<Alignment<T>> {
        let rotation = constrained(self, k)?;
        Ok(Alignment {
            rotation,
            rssd: self.rssd(rotation)?,
            sensitivity: None,
        })
    }

    #[inline(always)]
    fn raw_w(&self, i: usize) -> T {
        self.weights.map_or(T::ONE, |w| w[i])
    }
    #[inline(always)]
    fn ea(&self, i: usize) -> i32 {
        log2_floor(self.a[i].max_abs())
    }
    #[inline(always)]
    fn eb(&self, i: usize) -> i32 {
        log2_floor(self.b[i].max_abs())
    }
    /// `log2` of the pair's size `w |a|_max |b|_max`, rounded down per factor.
    fn order(&self, i: usize) -> i32 {
        log2_floor(self.raw_w(i)) + self.ea(i) + self.eb(i)
    }
    #[inline(always)]
    fn a(&self, i: usize) -> Vector3<T> {
        if self.plain {
            return self.a[i];
        }
        let k = -self.ea(i);
        let v = self.a[i];
        Vector3::new(ldexp(v.x, k), ldexp(v.y, k), ldexp(v.z, k))
    }
    #[inline(always)]
    fn b(&self, i: usize) -> Vector3<T> {
        if self.plain {
            return self.b[i];
        }
        let k = -self.eb(i);
        let v = self.b[i];
        Vector3::new(ldexp(v.x, k), ldexp(v.y, k), ldexp(v.z, k))
    }
    // The pairs of finite non-zero weight (an infinite one is handled apart).
    #[inline(always)]
    fn used(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.a.len()).filter(|&i| {
            let w = self.raw_w(i);
            w != T::ZERO && w <= T::MAX
        })
    }
    // The scaled weight, 0 for an infinite one: `w 2^(ea + eb - top)`.
    #[inline(always)]
    fn w(&self, i: usize) -> T {
        let w = self.raw_w(i);
        if w > T::MAX {
            T::ZERO
        } else if self.plain {
            w
        } else {
            ldexp(w, self.ea(i) + self.eb(i) - self.top)
        }
    }

    /// `sqrt(sum w |a - R b|^2)` over the pairs of finite weight (an infinitely weighted pair
    /// is aligned exactly by construction and counts as zero, as in scipy), each pair's term
    /// `sqrt(w) |a - R b|` formed at the pair's own scale, then their norm without overflow.
    fn rssd(&self, r: UnitQuaternion<T>) -> Result<T> {
        if self.plain {
            // Moderate magnitudes: the plain sum cannot over- or underflow.
            let sum = self.used().fold(T::ZERO, |acc, i| {
                acc + self.raw_w(i) * (self.a[i] - r * self.b[i]).norm_squared()
            });
            return Ok(sum.sqrt());
        }
        let term = |i: usize| {
            let e = self.ea(i).max(self.eb(i));
            let sc = |v: Vector3<T>| Vector3::new(ldexp(v.x, -e), ldexp(v.y, -e), ldexp(v.z, -e));
            let dist = (sc(self.a[i]) - r * sc(self.b[i])).norm();
            ldexp(dist * self.raw_w(i).sqrt(), e)
        };
        let big = self.used().fold(T::ZERO, |m, i| m.max(term(i)));
        let rssd = if big > T::ZERO && big.is_finite() {
            let mut sum = T::ZERO;
            for i in self.used() {
                let t = term(i) / big;
                sum += t * t;
            }
            big * sum.sqrt()
        } else {
            big
        };
        if rssd.is_finite() {
            Ok(rssd)
        } else {
            Err(Error::TooLarge {
                what: "root sum of squared distances",
                value: rssd.to_f64(),
                limit: T::MAX.to_f64(),
            })
        }
    }

    /// Newton's system at `q` in the orthonormal basis `e`.
    /// (`full`: also the levers, noise and hold, which hardly move between iterations.)
    fn newton(&self, q: UnitQuaternion<T>, e: &[Vector3<T>; 3], full: bool) -> System<T> {
        let mut sys = System {
            h: [[T::ZERO; 3]; 3],
            g: [T::ZERO; 3],
            lever: [T::ZERO; 3],
            held: T::ZERO,
            noise: [T::ZERO; 3],
        };
        for i in self.used() {
            let (a, w) = (self.a(i), self.w(i));
            let c = q * self.b(i);
            let t = residual(a, c).cross(a);
            // e_l^T H e_m = ((e_l x a).(e_m x c) + (e_l x c).(e_m x a)) / 2 (Binet-Cauchy):
            // in this form the entries along a nearly parallel e_l are small and accurate.
            let xa = e.map(|el| el.cross(a));
            let xc = e.map(|el| el.cross(c));
            for l in 0..3 {
                sys.g[l] += w * t.dot(e[l]);
                for m in 0..3 {
                    sys.h[l][m] += w * (xa[l].dot(xc[m]) + xc[l].dot(xa[m])) * T::HALF;
                }
            }
            if !full {
                continue;
            }
            // (Roots of products of squares: half the square roots; the scaled magnitudes keep
            // them far from over- and underflow.)
            let c2 = c.norm_squared();
            let mut off = T::ZERO;
            for l in 0..3 {
                let xa2 = xa[l].norm_squared();
                let lever = (xa2 * xc[l].norm_squared()).sqrt();
                sys.lever[l] += w * lever;
                sys.noise[l] += w * (xa2 * c2).sqrt();
                if l == 0 {
                    off = lever;
                }
            }
            // A pair holds the axis e0 if it is off it by more than rounding (both vectors at
            // angles above 8 eps, say): then the rotation about e0 is determined.
            let size = (a.norm_squared() * c2).sqrt();
            if off > T::from_f64(64.0) * T::EPSILON * T::EPSILON * size {
                sys.held += w * off;
            }
        }
        sys
    }
}

/// The Hessian `h` of the loss and the gradient `g` of the gain, in the basis of `B`'s left
/// singular vectors; `lever[l] = sum w |e_l x a| |e_l x c|`, the data's hold on the axis `e_l`,
/// and `held` the part of `lever[0]` from pairs off that axis by more than rounding;
/// `noise[l] = sum w |e_l x a| |c|`, the gradient's rounding along `e_l` over eps.
struct System<T: Real> {
    h: [[T; 3]; 3],
    g: [T; 3],
    lever: [T; 3],
    held: T,
    noise: [T; 3],
}

impl<T: Real> System<T> {
    /// Whether the rotation is determined to working precision, by scale-free ratios: some
    /// pair holds the weakest axis e0 by more than rounding (not all parallel), and the Hessian is positive definite with its smallest eigenvalues above
    /// the rounding of their own terms (`8 eps lever`): the top eigenvalues of Davenport's
    /// matrix, which differ by `2 (s2 + s3)`, are distinct.
    fn determined(&self) -> bool {
        let eps = T::EPSILON;
        let h = &self.h;
        let (p, r, s) = (h[1][1], h[2][2], h[1][2]);
        // The smaller eigenvalue of the strong 2x2 block, then the Schur complement on e0
        // (the stiffness about e0 once the strong axes relax).
        let mu = (p + r) * T::HALF - ((p - r) * T::HALF).hypot(s);
        let det2 = p * r - s * s;
        let schur = h[0][0]
            - (h[0][1] * h[0][1] * r - T::TWO * h[0][1] * h[0][2] * s + h[0][2] * h[0][2] * p)
                / det2;
        let e8 = T::from_f64(8.0) * eps;
        mu > e8 * (self.lever[1] + self.lever[2])
            && det2 > T::ZERO
            && self.held > T::ZERO
            && schur > e8 * self.lever[0]
    }

    /// `H^-1` by cofactors (accurate for a graded H, whose ill-conditioning is in the scaling
    /// of the basis: each term of the determinant carries the same scale).
    fn inverse(&self) -> Option<[[T; 3]; 3]> {
        let m = Matrix3::from_rows(self.h);
        let det = m.determinant();
        if !(det > T::ZERO && det.is_finite()) {
            return None;
        }
        let inv = m.cofactor().transpose().scale(T::ONE / det);
        inv.is_finite().then(|| inv.to_rows())
    }

    /// The unit direction of the step (in the basis `e`): Newton's, `H^-1 g`, where it goes
    /// uphill, else the gradient's; `None` for a zero gradient. With it the size of the step's
    /// rounding noise: a pair's gradient term `c x a` carries the rounding of `c`, `eps |c|`,
    /// crossed with `a`, so along `e_l` it is off by up to `eps w |c| |e_l x a|` (`noise[l]`,
    /// summed), and the step by `|H^-1|` times that (the fit's condition number times eps
    /// along each axis; a few eps for a well-conditioned fit). A step below it is convergence.
    /// (`None` where H is not positive definite.)
    fn direction(&self) -> Option<([T; 3], Option<T>)> {
        let g = self.g;
        let unit = |x: [T; 3]| {
            let n = x[0].hypot(x[1]).hypot(x[2]);
            (n > T::ZERO && n.is_finite()).then(|| x.map(|v| v / n))
        };
        let eps4 = T::from_f64(4.0) * T::EPSILON;
        if let Some(inv) = self.inverse() {
            let x: [T; 3] =
                core::array::from_fn(|l| inv[l][0] * g[0] + inv[l][1] * g[1] + inv[l][2] * g[2]);
            if x[0] * g[0] + x[1] * g[1] + x[2] * g[2] > T::ZERO {
                let mut big = T::ZERO;
                for row in &inv {
                    let t = row[0].abs() * self.noise[0]
                        + row[1].abs() * self.noise[1]
                        + row[2].abs() * self.noise[2];
                    big = big.max(t);
                }
                return unit(x).map(|n| (n, Some(eps4 * (T::ONE + big))));
            }
        }
        unit(g).map(|n| (n, None))
    }
}

/// Pair `k` aligned exactly (the smallest rotation), then the rotation about `a_k` that best
/// fits the other pairs: `atan2(sum w (c x a).n, sum w (n x c).(n x a))` with `c` the other
/// `b`s after the first rotation and `n` the unit `a_k` (scipy's rule for an infinite weight).
fn constrained<T: Real>(d: &Data<'_, T>, k: usize) -> Result<UnitQuaternion<T>> {
    let first = UnitQuaternion::from_rotation_arc(d.b(k), d.a(k))?;
    let axis = UnitVector3::from_vector(d.a(k))?;
    let nrm = axis.into_inner();
    let (mut s, mut c) = (T::ZERO, T::ZERO);
    for i in d.used().filter(|&i| i != k) {
        let (ai, ci, w) = (d.a(i), first * d.b(i), d.w(i));
        s += w * ci.cross(ai).dot(nrm);
        c += w * nrm.cross(ci).dot(nrm.cross(ai));
    }
    Ok((UnitQuaternion::from_axis_angle(axis, s.atan2(c)) * first).canonical())
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::uses::test_lcg::Lcg;

    // Well-conditioned fits take the fast path, and agree with the careful refinement to
    // within their roundings (rotation, rssd and sensitivity); nearly parallel pairs (a
    // condition above the fast path's bound) take the careful one.
    #[test]
    fn fast_path_agrees_with_the_careful_refinement_and_switches() {
        let eps = f64::EPSILON;
        let mut g = Lcg(21);
        let (mut fast, mut careful) = (0, 0);
        for case in 0..400 {
            let n = 2 + case % 30;
            let q = UnitQuaternion::new_normalize(g.f(), g.f(), g.f(), g.f()).unwrap();
            let noise = [0.0, 1e-9, 1e-2][case % 3];
            // Spread about x: 1 (well conditioned) down to 1e-5 (condition 1e10).
            let thin = 10f64.powf(-5.0 * (case / 3 % 6) as f64 / 5.0);
            let b: Vec<Vector3> = (0..n)
                .map(|_| {
                    let v = g.v();
                    Vector3::new(1.0 + v.x.abs(), v.y * thin, v.z * thin) * (2.0 + g.f())
                })
                .collect();
            let a: Vec<Vector3> = b.iter().map(|v| q * *v * 1.5 + g.v() * noise).collect();
            let w: Vec<f64> = (0..n).map(|_| 1.5 + g.f()).collect();
            let weights = [None, Some(&w[..])][case % 2];
            let (f, det_f, took) = align_with(&a, &b, weights, true).unwrap();
            let (c, det_c, _) = align_with(&a, &b, weights, false).unwrap();
            if !took {
                careful += 1;
                continue;
            }
            fast += 1;
            assert!(det_f && det_c, "case {case}");
            // Two ways of rounding: each within a few eps times the condition of the optimum.
            let d = Data::scaled(&a, &b, weights);
            let svd = svd3(&weight_matrix(&d).unwrap().3).unwrap();
            let cond = (svd.s[0] + svd.s[1]) / (svd.s[1] + svd.s[2]);
            let err = f.rotation.angle_to(c.rotation);
            assert!(err <= (4.0 + cond) * eps, "case {case}: {} eps", err / eps);
            assert!((f.rssd - c.rssd).abs() <= 1e-12 * c.rssd + 64.0 * eps * n as f64);
            let (sf, sc) = (f.sensitivity.unwrap(), c.sensitivity.unwrap());
            assert!((sf - sc).max_abs() <= 1e-10 * sc.max_abs(), "case {case}");
        }
        assert!(
            fast > 100 && careful > 100,
            "{fast} fast, {careful} careful"
        );
    }
}
