//! Property tests (proptest): every round trip and identity of the spatial representations.
//!
//! Error measures are docs/CONVENTIONS.md's, computed here independently of the library (in f64 from the
//! stored values): quaternions by the smaller over the sign of the largest component error,
//! matrices by the largest element error, points by `|x' - x'_ref| / |x|`. Bounds are a few
//! `eps` (the scalar type's own) per operation in the chain being tested.
//!
//! Strategies mix uniform draws with docs/CONVENTIONS.md's hard inputs: angles `10^-k` and `pi - 10^-k`
//! for `k` up to 17, exactly 0, pi/2 and the double nearest pi, angles outside `[0, pi]`,
//! exact and nearly exact coordinate axes, and quaternions with exactly zero components.

#![allow(clippy::needless_range_loop)] // index loops read as the matrix formulas do

use core::f64::consts::PI;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use rotkit::uses::nearest::nearest_rotation;
use rotkit::{
    AngularVelocity, AxisAngle, Matrix3, Mrp, Real, Rotation, RotationMatrix, RotationVector,
    UnitQuaternion, UnitVector3, Vector3,
};

// ---------------------------------------------------------------------------------------------
// Measures (in f64, from the stored values).

fn eps<T: Real>() -> f64 {
    T::EPSILON.to_f64()
}

/// docs/CONVENTIONS.md's quaternion measure: the smaller over the sign of the largest component error.
fn qdist<T: Real>(a: UnitQuaternion<T>, b: UnitQuaternion<T>) -> f64 {
    let (a, b) = (a.to_wxyz(), b.to_wxyz());
    let (mut same, mut opposite) = (0.0f64, 0.0f64);
    for i in 0..4 {
        same = same.max((a[i].to_f64() - b[i].to_f64()).abs());
        opposite = opposite.max((a[i].to_f64() + b[i].to_f64()).abs());
    }
    same.min(opposite)
}

/// The largest element error between two matrices.
fn mdist<T: Real>(a: &RotationMatrix<T>, b: &RotationMatrix<T>) -> f64 {
    let mut d = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            d = d.max((a.get(i, j).to_f64() - b.get(i, j).to_f64()).abs());
        }
    }
    d
}

fn v64<T: Real>(v: Vector3<T>) -> [f64; 3] {
    [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()]
}

fn norm64(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn vnorm<T: Real>(v: Vector3<T>) -> f64 {
    norm64(v64(v))
}

fn vdist<T: Real>(a: Vector3<T>, b: Vector3<T>) -> f64 {
    let (a, b) = (v64(a), v64(b));
    norm64([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

/// `(largest entry of |R^T R - I|, |det R - 1|)`, computed in f64 from the stored entries.
fn defect<T: Real>(r: &RotationMatrix<T>) -> (f64, f64) {
    let m: Vec<Vec<f64>> = (0..3)
        .map(|i| (0..3).map(|j| r.get(i, j).to_f64()).collect())
        .collect();
    let mut dev = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            let d: f64 = (0..3).map(|k| m[k][i] * m[k][j]).sum();
            let target = if i == j { 1.0 } else { 0.0 };
            dev = dev.max((d - target).abs());
        }
    }
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    (dev, (det - 1.0).abs())
}

/// Asserts that `r` is a rotation to within `bound` eps (on `|R^T R - I|` and `|det R - 1|`).
///
/// A conversion whose elements are within 4 eps of the exact rotation (docs/CONVENTIONS.md's bar) of an
/// input that is itself unit only to rounding can show a defect of about 10 eps (measured: 8.3
/// through the quaternion, 13 through Rodrigues's matrix form); the projection to the nearest
/// rotation (`from_rows`, `nearest_rotation`) brings it down to about 3 eps.
fn assert_rotation_matrix<T: Real>(
    r: &RotationMatrix<T>,
    bound: f64,
    what: &str,
) -> Result<(), TestCaseError> {
    let (dev, det) = defect(r);
    let e = eps::<T>();
    prop_assert!(
        dev <= bound * e,
        "{what}: |R^T R - I| = {dev:e} ({} eps)",
        dev / e
    );
    prop_assert!(
        det <= bound * e,
        "{what}: |det R - 1| = {det:e} ({} eps)",
        det / e
    );
    Ok(())
}

fn cast3<T: Real>(a: [f64; 3]) -> Vector3<T> {
    Vector3::new(T::from_f64(a[0]), T::from_f64(a[1]), T::from_f64(a[2]))
}

fn quat<T: Real>(c: [f64; 4]) -> UnitQuaternion<T> {
    UnitQuaternion::from_wxyz(c.map(T::from_f64)).expect("strategies give non-zero quaternions")
}

fn axis<T: Real>(a: [f64; 3]) -> UnitVector3<T> {
    UnitVector3::from_vector(cast3(a)).expect("strategies give non-zero axes")
}

/// `cases` cases (or `PROPTEST_CASES`), from a fixed seed (or `PROPTEST_RNG_SEED`) so that the
/// suite is reproducible; no regression files are written.
fn cfg(cases: u32) -> Config {
    let mut c = Config::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = cases;
    }
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        c.rng_seed = RngSeed::Fixed(0x0007_5EED);
    }
    c.failure_persistence = None;
    c
}

// ---------------------------------------------------------------------------------------------
// Strategies (f64 parameters; each test converts them to its scalar type).

/// Angles in `[0, pi]` with the hard ones heavily weighted.
fn angle_hard() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 0.0..=PI,
        2 => (0i32..=17).prop_map(|k| 10f64.powi(-k)),
        2 => (0i32..=17).prop_map(|k| PI - 10f64.powi(-k)),
        1 => Just(0.0),
        1 => Just(PI),
        1 => Just(PI / 2.0),
    ]
}

/// Any angle an input may carry: negative, beyond pi, beyond 2 pi.
fn angle_any() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => angle_hard(),
        2 => angle_hard().prop_map(|a| -a),
        2 => -4.0 * PI..4.0 * PI,
        1 => angle_hard().prop_map(|a| 2.0 * PI - a),
        1 => angle_hard().prop_map(|a| a + 2.0 * PI),
    ]
}

fn unit_axis(i: usize, positive: bool) -> [f64; 3] {
    let mut a = [0.0; 3];
    a[i] = if positive { 1.0 } else { -1.0 };
    a
}

/// Axes (not necessarily normalised): uniform, exact, nearly exact, diagonal.
fn axis_raw() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        4 => [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64].prop_filter("non-zero", |a| norm64(*a) > 1e-3),
        2 => (0usize..3, any::<bool>()).prop_map(|(i, s)| unit_axis(i, s)),
        2 => (0usize..3, any::<bool>(), 1i32..=17, 1i32..=17, any::<bool>(), any::<bool>()).prop_map(
            |(i, s, j, k, sj, sk)| {
                let mut a = unit_axis(i, s);
                a[(i + 1) % 3] = if sj { 1.0 } else { -1.0 } * 10f64.powi(-j);
                a[(i + 2) % 3] = if sk { 1.0 } else { -1.0 } * 10f64.powi(-k);
                a
            }
        ),
        1 => [prop_oneof![Just(-1.0), Just(0.0), Just(1.0)], prop_oneof![Just(-1.0), Just(0.0), Just(1.0)], prop_oneof![Just(-1.0), Just(0.0), Just(1.0)]]
            .prop_filter("non-zero", |a| norm64(*a) > 0.0),
    ]
}

fn normalized(a: [f64; 3]) -> [f64; 3] {
    let n = norm64(a);
    [a[0] / n, a[1] / n, a[2] / n]
}

/// Quaternion components (non-zero, not necessarily normalised, either sign).
fn quat_raw() -> impl Strategy<Value = [f64; 4]> {
    let comp = || prop_oneof![3 => -1.0..1.0f64, 1 => Just(0.0), 1 => Just(-0.0), 1 => Just(1.0), 1 => Just(-1.0)];
    prop_oneof![
        4 => (axis_raw(), angle_any()).prop_map(|(a, t)| {
            let n = normalized(a);
            let (s, c) = (t / 2.0).sin_cos();
            [c, n[0] * s, n[1] * s, n[2] * s]
        }),
        2 => [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64]
            .prop_filter("non-zero", |q| q.iter().map(|c| c * c).sum::<f64>() > 1e-6),
        1 => [comp(), comp(), comp(), comp()].prop_filter("non-zero", |q| q.iter().any(|c| *c != 0.0)),
    ]
}

/// Points, including coordinate axes and large and small magnitudes.
fn point() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        4 => [-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64],
        1 => (0usize..3, any::<bool>()).prop_map(|(i, s)| unit_axis(i, s)),
        1 => ([-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64], -15i32..=15)
            .prop_map(|(p, k)| p.map(|c| c * 10f64.powi(k))),
    ]
    .prop_filter("non-zero", |p| norm64(*p) > 0.0)
}

/// Rotation vectors of any length up to 3 pi (so wrapping is exercised).
fn rotvec_raw() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        (axis_raw(), angle_any()).prop_map(|(a, t)| normalized(a).map(|c| c * t)),
        [
            -3.0 * PI..3.0 * PI,
            -3.0 * PI..3.0 * PI,
            -3.0 * PI..3.0 * PI
        ],
        Just([0.0; 3]),
    ]
}

/// MRPs, including the shadow set (`|p| > 1`) and the boundary `|p| = 1`.
fn mrp_raw() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        [-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64],
        axis_raw().prop_map(normalized),
        (axis_raw(), -20i32..=20).prop_map(|(a, k)| normalized(a).map(|c| c * 10f64.powi(k))),
        Just([0.0; 3]),
    ]
}

// ---------------------------------------------------------------------------------------------
// Round trips.

/// `A -> B -> A` through `From`, and through the `Rotation` trait, is the same rotation, and the
/// rotation moves points the same way in both representations.
fn pair<T: Real, A, B>(a: A, p: Vector3<T>, steps: f64) -> Result<(), TestCaseError>
where
    A: Rotation<T> + From<B> + core::fmt::Debug,
    B: Rotation<T> + From<A> + core::fmt::Debug,
{
    let e = eps::<T>();
    let tol = 4.0 * steps * e;
    let qa = a.to_quaternion();

    let b = B::from(a);
    let back = A::from(b);
    let d = qdist(qa, b.to_quaternion());
    prop_assert!(d <= tol, "From {a:?} -> {b:?}: {} eps", d / e);
    let d = qdist(qa, back.to_quaternion());
    prop_assert!(
        d <= 2.0 * tol,
        "From round trip {a:?} -> {b:?} -> {back:?}: {} eps",
        d / e
    );

    let b2 = B::from_quaternion(qa);
    let back2 = A::from_quaternion(b2.to_quaternion());
    let d = qdist(qa, b2.to_quaternion());
    prop_assert!(d <= tol, "from_quaternion {a:?} -> {b2:?}: {} eps", d / e);
    let d = qdist(qa, back2.to_quaternion());
    prop_assert!(
        d <= 2.0 * tol,
        "trait round trip {a:?} -> {back2:?}: {} eps",
        d / e
    );

    let (pa, pb) = (a.rotate(p), b.rotate(p));
    let d = vdist(pa, pb) / vnorm(p);
    prop_assert!(d <= 2.0 * tol, "point images {a:?} vs {b:?}: {} eps", d / e);
    let d = mdist(&a.to_rotation_matrix(), &b.to_rotation_matrix());
    prop_assert!(d <= 2.0 * tol, "matrices {a:?} vs {b:?}: {} eps", d / e);
    Ok(())
}

/// Every ordered pair of the five representations, starting from `A`.
fn all_pairs_from<T: Real, A>(a: A, p: Vector3<T>) -> Result<(), TestCaseError>
where
    A: Rotation<T>
        + core::fmt::Debug
        + From<UnitQuaternion<T>>
        + From<RotationMatrix<T>>
        + From<AxisAngle<T>>
        + From<RotationVector<T>>
        + From<Mrp<T>>,
    UnitQuaternion<T>: From<A>,
    RotationMatrix<T>: From<A>,
    AxisAngle<T>: From<A>,
    RotationVector<T>: From<A>,
    Mrp<T>: From<A>,
{
    pair::<T, A, UnitQuaternion<T>>(a, p, 1.0)?;
    pair::<T, A, RotationMatrix<T>>(a, p, 2.0)?;
    pair::<T, A, AxisAngle<T>>(a, p, 2.0)?;
    pair::<T, A, RotationVector<T>>(a, p, 2.0)?;
    pair::<T, A, Mrp<T>>(a, p, 2.0)?;
    Ok(())
}

/// The five representations of one rotation built from raw numbers (not from a quaternion).
/// One rotation in each of the five representations.
type Five<T> = (
    UnitQuaternion<T>,
    RotationMatrix<T>,
    AxisAngle<T>,
    RotationVector<T>,
    Mrp<T>,
);

fn sources<T: Real>(q: [f64; 4], (ax, t): ([f64; 3], f64), rv: [f64; 3], p: [f64; 3]) -> Five<T> {
    let q = quat::<T>(q);
    let r = RotationMatrix::from_rows(q.to_rotation_matrix().to_rows()).expect("a rotation");
    let aa = AxisAngle::new(axis::<T>(ax), T::from_f64(t));
    let rv = RotationVector::new(cast3(rv)).expect("finite");
    let mrp = Mrp::new(cast3(p)).expect("finite");
    (q, r, aa, rv, mrp)
}

fn check_all_pairs<T: Real>(
    q: [f64; 4],
    aa: ([f64; 3], f64),
    rv: [f64; 3],
    mrp: [f64; 3],
    p: [f64; 3],
) -> Result<(), TestCaseError> {
    let (q, r, aa, rv, mrp) = sources::<T>(q, aa, rv, mrp);
    let p = cast3::<T>(p);
    all_pairs_from(q, p)?;
    all_pairs_from(r, p)?;
    all_pairs_from(aa, p)?;
    all_pairs_from(rv, p)?;
    all_pairs_from(mrp, p)?;
    Ok(())
}

/// The chain quaternion -> matrix -> axis-angle -> rotation vector -> MRP -> quaternion, and the
/// direct (inherent) conversions, with their values compared where they are unique.
fn check_chain<T: Real>(q: [f64; 4]) -> Result<(), TestCaseError> {
    let e = eps::<T>();
    let q = quat::<T>(q);
    let r = q.to_rotation_matrix();
    let q_r = UnitQuaternion::from_rotation_matrix(r);
    prop_assert!(
        qdist(q, q_r) <= 8.0 * e,
        "q -> R -> q: {} eps",
        qdist(q, q_r) / e
    );
    prop_assert!(q_r.is_canonical());

    let aa = AxisAngle::from_rotation_matrix(r);
    let rv: RotationVector<T> = aa.into();
    let mrp: Mrp<T> = rv.into();
    let q_back: UnitQuaternion<T> = mrp.into();
    let d = qdist(q, q_back);
    prop_assert!(d <= 24.0 * e, "chain: {} eps", d / e);

    // Values: the angle (unique) and, away from pi, the axis, vector and MRP (unique there).
    let t = q.angle().to_f64();
    let d = (aa.angle().to_f64() - t).abs();
    prop_assert!(
        d <= 8.0 * e * t.max(e),
        "axis-angle angle {} vs {t}: {} eps",
        aa.angle(),
        d / e
    );
    let aa_q = AxisAngle::from_quaternion(q);
    let rv_q = RotationVector::from_quaternion(q);
    prop_assert!((rv_q.angle().to_f64() - t).abs() <= 4.0 * e * t.max(e));
    if t > 0.0 && t < PI - 1e-3 {
        let n = aa_q.axis().expect("an axis away from 0");
        let rv_direct = rv_q.vector();
        let expected = n.into_inner() * aa_q.angle();
        let d = vdist(rv_direct, expected) / vnorm(expected);
        prop_assert!(d <= 4.0 * e, "rotvec vs axis * angle: {} eps", d / e);
        let back = rv_q.to_axis_angle();
        prop_assert!((back.angle().to_f64() - aa_q.angle().to_f64()).abs() <= 4.0 * e * t);
        let d = vdist(back.axis().unwrap().into_inner(), n.into_inner());
        prop_assert!(d <= 4.0 * e, "rotvec -> axis: {} eps", d / e);
        let m = Mrp::from_quaternion(q).vector();
        let m_expected = n.into_inner() * T::from_f64((t / 4.0).tan());
        let d = vdist(m, m_expected) / vnorm(m_expected);
        prop_assert!(d <= 8.0 * e, "MRP vs n tan(t/4): {} eps", d / e);
    }
    Ok(())
}

proptest! {
    #![proptest_config(cfg(256))]

    #[test]
    fn all_pairs_round_trip_f64(q in quat_raw(), aa in (axis_raw(), angle_any()), rv in rotvec_raw(), m in mrp_raw(), p in point()) {
        check_all_pairs::<f64>(q, aa, rv, m, p)?;
    }

    #[test]
    fn all_pairs_round_trip_f32(q in quat_raw(), aa in (axis_raw(), angle_any()), rv in rotvec_raw(), m in mrp_raw(), p in point()) {
        check_all_pairs::<f32>(q, aa, rv, m, p)?;
    }

    #[test]
    fn conversion_chain_f64(q in quat_raw()) {
        check_chain::<f64>(q)?;
    }

    #[test]
    fn conversion_chain_f32(q in quat_raw()) {
        check_chain::<f32>(q)?;
    }
}

// ---------------------------------------------------------------------------------------------
// Every produced matrix is a rotation.

fn check_produced_matrices<T: Real>(
    q1: [f64; 4],
    q2: [f64; 4],
    (ax, t): ([f64; 3], f64),
    rv: [f64; 3],
    m: [f64; 3],
) -> Result<(), TestCaseError> {
    let (a, b) = (quat::<T>(q1), quat::<T>(q2));
    let ra = a.to_rotation_matrix();
    let rb = b.to_rotation_matrix();
    assert_rotation_matrix(&ra, 10.0, "quaternion to matrix")?;
    let aa = AxisAngle::new(axis::<T>(ax), T::from_f64(t));
    assert_rotation_matrix(
        &aa.to_rotation_matrix(),
        16.0,
        "axis-angle to matrix (Rodrigues)",
    )?;
    let rv = RotationVector::new(cast3::<T>(rv)).unwrap();
    assert_rotation_matrix(
        &Rotation::to_rotation_matrix(rv),
        16.0,
        "rotation vector to matrix",
    )?;
    assert_rotation_matrix(&RotationMatrix::from(rv), 16.0, "From<RotationVector>")?;
    let m = Mrp::new(cast3::<T>(m)).unwrap();
    assert_rotation_matrix(&RotationMatrix::from(m), 12.0, "From<Mrp>")?;
    assert_rotation_matrix(&(ra * rb), 20.0, "product")?;
    assert_rotation_matrix(&ra.inverse(), 10.0, "inverse")?;
    assert_rotation_matrix(&ra.in_frame(rb), 32.0, "in_frame")?;
    assert_rotation_matrix(&(a * b).to_rotation_matrix(), 20.0, "matrix of a product")?;
    let checked = RotationMatrix::from_rows(ra.to_rows()).unwrap();
    assert_rotation_matrix(&checked, 4.0, "from_rows")?;
    let checked = RotationMatrix::from_cols(ra.to_cols()).unwrap();
    assert_rotation_matrix(&checked, 4.0, "from_cols")?;
    assert_rotation_matrix(
        &nearest_rotation(ra.matrix()).unwrap(),
        4.0,
        "nearest_rotation",
    )?;
    // A long product drifts by at most about 10 eps a product (rounding of 3-term sums): 8 factors.
    let mut prod = ra;
    for _ in 0..7 {
        prod *= rb;
    }
    let (dev, det) = defect(&prod);
    prop_assert!(
        dev <= 80.0 * eps::<T>() && det <= 80.0 * eps::<T>(),
        "8-fold product: {dev:e} {det:e}"
    );
    Ok(())
}

proptest! {
    #![proptest_config(cfg(256))]

    #[test]
    fn produced_matrices_are_rotations_f64(q1 in quat_raw(), q2 in quat_raw(), aa in (axis_raw(), angle_any()), rv in rotvec_raw(), m in mrp_raw()) {
        check_produced_matrices::<f64>(q1, q2, aa, rv, m)?;
    }

    #[test]
    fn produced_matrices_are_rotations_f32(q1 in quat_raw(), q2 in quat_raw(), aa in (axis_raw(), angle_any()), rv in rotvec_raw(), m in mrp_raw()) {
        check_produced_matrices::<f32>(q1, q2, aa, rv, m)?;
    }

    #[test]
    fn noisy_matrices_within_tolerance_are_projected(q in quat_raw(), noise in [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64], k in 9i32..=15) {
        // Noise 1e-9 .. 1e-15 per entry keeps |R^T R - I| under the 1e-6 tolerance.
        let r = quat::<f64>(q).to_rotation_matrix();
        let mut rows = r.to_rows();
        for i in 0..3 { for j in 0..3 { rows[i][j] += noise[3 * i + j] * 10f64.powi(-k); } }
        let p = RotationMatrix::from_rows(rows).unwrap();
        assert_rotation_matrix(&p, 6.0, "projected noisy matrix")?;
        let d = mdist(&p, &r);
        prop_assert!(d <= 3.0 * 10f64.powi(-k) + 8.0 * f64::EPSILON, "moved {d:e} for noise 1e-{k}");
    }
}

// ---------------------------------------------------------------------------------------------
// q and -q.

fn check_sign<T: Real>(q: [f64; 4], p: [f64; 3]) -> Result<(), TestCaseError> {
    let q = quat::<T>(q);
    let n = q.negated();
    let p = cast3::<T>(p);
    prop_assert_eq!(q, n);
    prop_assert_eq!(n, q);
    prop_assert_eq!(-q, q);
    // Same images, same matrix, same canonical form and conversions: exactly.
    prop_assert_eq!(q.to_rotation_matrix(), n.to_rotation_matrix());
    prop_assert_eq!(q.rotate(p), n.rotate(p));
    prop_assert_eq!(q * p, n * p);
    prop_assert_eq!(q.canonical().to_wxyz(), n.canonical().to_wxyz());
    prop_assert_eq!(AxisAngle::from_quaternion(q), AxisAngle::from_quaternion(n));
    prop_assert_eq!(
        RotationVector::from_quaternion(q),
        RotationVector::from_quaternion(n)
    );
    prop_assert_eq!(Mrp::from_quaternion(q), Mrp::from_quaternion(n));
    prop_assert_eq!(q.angle(), n.angle());
    prop_assert_eq!(q.angle_to(n), T::ZERO);
    let mut pts = [p, p];
    let mut pts_n = pts;
    q.rotate_slice(&mut pts);
    n.rotate_slice(&mut pts_n);
    prop_assert_eq!(pts, pts_n);
    Ok(())
}

proptest! {
    #![proptest_config(cfg(256))]

    #[test]
    fn q_and_minus_q_are_one_rotation_f64(q in quat_raw(), p in point()) {
        check_sign::<f64>(q, p)?;
    }

    #[test]
    fn q_and_minus_q_are_one_rotation_f32(q in quat_raw(), p in point()) {
        check_sign::<f32>(q, p)?;
    }

    #[test]
    fn different_rotations_are_not_equal(q in quat_raw(), t in 1e-6..PI) {
        let q = quat::<f64>(q);
        let other = q * UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), t);
        prop_assert_ne!(q, other);
        prop_assert_ne!(q.negated(), other);
    }
}

// ---------------------------------------------------------------------------------------------
// Acting on points: Rodrigues's two forms, the matrix form and the quaternion agree.

fn check_point_forms<T: Real>((ax, t): ([f64; 3], f64), p: [f64; 3]) -> Result<(), TestCaseError> {
    let e = eps::<T>();
    let aa = AxisAngle::new(axis::<T>(ax), T::from_f64(t));
    let p = cast3::<T>(p);
    let np = vnorm(p);
    let by_rodrigues = aa.rotate(p);
    let by_decomposition = aa.rotate_decomposed(p);
    let r = aa.to_rotation_matrix();
    let by_matrix = r * p;
    let q = aa.to_quaternion();
    let by_quaternion = q.rotate(p);
    let by_quaternion_matrix = q.to_rotation_matrix().rotate(p);
    for (name, x) in [
        ("rotate_decomposed", by_decomposition),
        ("matrix form", by_matrix),
        ("quaternion", by_quaternion),
        ("quaternion's matrix", by_quaternion_matrix),
    ] {
        let d = vdist(by_rodrigues, x) / np;
        prop_assert!(
            d <= 8.0 * e,
            "{aa:?} on {p:?}: rotate vs {name}: {} eps",
            d / e
        );
    }
    // Lengths are kept.
    let d = (vnorm(by_rodrigues) - np).abs() / np;
    prop_assert!(d <= 8.0 * e, "length changed by {} eps", d / e);
    // The Rotation trait's rotate is the same for every representation.
    // (Through two conversions and the quaternion: four operations.)
    let d = vdist(Rotation::rotate(aa, p), RotationVector::from(aa).rotate(p)) / np;
    prop_assert!(d <= 16.0 * e, "rotation vector: {} eps", d / e);
    let d = vdist(Rotation::rotate(aa, p), Mrp::from(aa).rotate(p)) / np;
    prop_assert!(d <= 16.0 * e, "MRP: {} eps", d / e);
    // The matrix is the rotation's: its columns are the images of the axes.
    for (j, ej) in [Vector3::X, Vector3::Y, Vector3::Z].into_iter().enumerate() {
        let img = aa.rotate(ej);
        let col = r.matrix().col(j);
        prop_assert!(vdist(img, col) <= 8.0 * e, "column {j}");
    }
    Ok(())
}

proptest! {
    #![proptest_config(cfg(512))]

    #[test]
    fn point_rotation_forms_agree_f64(aa in (axis_raw(), angle_any()), p in point()) {
        check_point_forms::<f64>(aa, p)?;
    }

    #[test]
    fn point_rotation_forms_agree_f32(aa in (axis_raw(), angle_any()), p in point()) {
        check_point_forms::<f32>(aa, p)?;
    }

    #[test]
    fn quaternion_rotation_agrees_with_matrix(q in quat_raw(), p in point()) {
        let q = quat::<f64>(q);
        let p = cast3::<f64>(p);
        let d = vdist(q.rotate(p), q.to_rotation_matrix() * p) / vnorm(p);
        prop_assert!(d <= 8.0 * f64::EPSILON, "{} eps", d / f64::EPSILON);
        let mut pts = [p, p * 2.0, -p];
        q.rotate_slice(&mut pts);
        let d = vdist(pts[1], q.rotate(p * 2.0)) / vnorm(p * 2.0);
        prop_assert!(d <= 8.0 * f64::EPSILON);
        let mut out = [Vector3::ZERO; 3];
        q.to_rotation_matrix().rotate_into(&[p, p * 2.0, -p], &mut out).unwrap();
        prop_assert_eq!(out, pts);
    }
}

// ---------------------------------------------------------------------------------------------
// Composition, inverse, then.

proptest! {
    #![proptest_config(cfg(256))]

    #[test]
    fn composition_is_associative(a in quat_raw(), b in quat_raw(), c in quat_raw(), p in point()) {
        let e = f64::EPSILON;
        let (a, b, c) = (quat::<f64>(a), quat::<f64>(b), quat::<f64>(c));
        let d = qdist((a * b) * c, a * (b * c));
        prop_assert!(d <= 8.0 * e, "quaternions: {} eps", d / e);
        let (ra, rb, rc) = (a.to_rotation_matrix(), b.to_rotation_matrix(), c.to_rotation_matrix());
        let d = mdist(&((ra * rb) * rc), &(ra * (rb * rc)));
        prop_assert!(d <= 8.0 * e, "matrices: {} eps", d / e);
        // The product is the composition of the actions: (a * b) p = a (b p).
        let p = cast3::<f64>(p);
        let d = vdist((a * b) * p, a * (b * p)) / vnorm(p);
        prop_assert!(d <= 12.0 * e, "quaternion action: {} eps", d / e);
        let d = vdist((ra * rb) * p, ra * (rb * p)) / vnorm(p);
        prop_assert!(d <= 12.0 * e, "matrix action: {} eps", d / e);
        // The two products are the same rotation.
        let d = mdist(&(a * b).to_rotation_matrix(), &(ra * rb));
        prop_assert!(d <= 12.0 * e, "q product vs R product: {} eps", d / e);
    }

    #[test]
    fn composition_is_associative_f32(a in quat_raw(), b in quat_raw(), c in quat_raw()) {
        let e = f32::EPSILON as f64;
        let (a, b, c) = (quat::<f32>(a), quat::<f32>(b), quat::<f32>(c));
        prop_assert!(qdist((a * b) * c, a * (b * c)) <= 8.0 * e);
        let (ra, rb, rc) = (a.to_rotation_matrix(), b.to_rotation_matrix(), c.to_rotation_matrix());
        prop_assert!(mdist(&((ra * rb) * rc), &(ra * (rb * rc))) <= 8.0 * e);
    }

    #[test]
    fn trait_composition_is_associative(a in quat_raw(), b in quat_raw(), c in quat_raw()) {
        fn check<R: Rotation<f64> + From<UnitQuaternion<f64>>>(a: UnitQuaternion<f64>, b: UnitQuaternion<f64>, c: UnitQuaternion<f64>) -> Result<(), TestCaseError> {
            let (ra, rb, rc) = (R::from(a), R::from(b), R::from(c));
            let left = ra.compose(rb).compose(rc);
            let right = ra.compose(rb.compose(rc));
            let d = qdist(left.to_quaternion(), right.to_quaternion());
            prop_assert!(d <= 32.0 * f64::EPSILON, "{} eps", d / f64::EPSILON);
            let d = qdist(left.to_quaternion(), a * b * c);
            prop_assert!(d <= 32.0 * f64::EPSILON, "vs quaternion product: {} eps", d / f64::EPSILON);
            Ok(())
        }
        let (a, b, c) = (quat::<f64>(a), quat::<f64>(b), quat::<f64>(c));
        check::<UnitQuaternion<f64>>(a, b, c)?;
        check::<RotationMatrix<f64>>(a, b, c)?;
        check::<AxisAngle<f64>>(a, b, c)?;
        check::<RotationVector<f64>>(a, b, c)?;
        check::<Mrp<f64>>(a, b, c)?;
    }

    #[test]
    fn inverse_composes_to_identity(q in quat_raw(), aa in (axis_raw(), angle_any()), rv in rotvec_raw(), m in mrp_raw(), p in point()) {
        let e = f64::EPSILON;
        let (q, r, aa, rv, m) = sources::<f64>(q, aa, rv, m);
        let id = UnitQuaternion::<f64>::identity();
        prop_assert!(qdist(q * q.inverse(), id) <= 4.0 * e);
        prop_assert!(qdist(q.inverse() * q, id) <= 4.0 * e);
        prop_assert!(mdist(&(r * r.inverse()), &RotationMatrix::identity()) <= 4.0 * e);
        prop_assert!(mdist(&(r.inverse() * r), &RotationMatrix::identity()) <= 4.0 * e);
        prop_assert_eq!(r.inverse().matrix(), r.matrix().transpose());
        prop_assert_eq!(q.inverse().to_rotation_matrix().matrix(), q.to_rotation_matrix().matrix().transpose());
        fn check<R: Rotation<f64> + core::fmt::Debug>(a: R, p: Vector3<f64>) -> Result<(), TestCaseError> {
            let e = f64::EPSILON;
            for x in [a.compose(a.inverse()), a.inverse().compose(a), a.then(a.inverse())] {
                let d = qdist(x.to_quaternion(), UnitQuaternion::identity());
                prop_assert!(d <= 16.0 * e, "{a:?}: {} eps", d / e);
                prop_assert!(x.angle() <= 32.0 * e);
            }
            let d = vdist(a.inverse().rotate(a.rotate(p)), p) / vnorm(p);
            prop_assert!(d <= 16.0 * e, "{a:?}: inverse(rotate(p)) {} eps", d / e);
            prop_assert!(R::identity().angle() == 0.0);
            let d = vdist(R::identity().rotate(p), p) / vnorm(p);
            prop_assert!(d == 0.0, "identity moves points");
            Ok(())
        }
        let p = cast3::<f64>(p);
        check(q, p)?;
        check(r, p)?;
        check(aa, p)?;
        check(rv, p)?;
        check(m, p)?;
    }

    #[test]
    fn then_is_reversed_product(a in quat_raw(), b in quat_raw(), p in point()) {
        let (a, b) = (quat::<f64>(a), quat::<f64>(b));
        prop_assert_eq!(a.then(b).to_wxyz(), (b * a).to_wxyz());
        prop_assert_eq!(Rotation::then(a, b).to_wxyz(), (b * a).to_wxyz());
        let (ra, rb) = (a.to_rotation_matrix(), b.to_rotation_matrix());
        prop_assert_eq!(ra.then(rb), rb * ra);
        prop_assert_eq!(Rotation::then(ra, rb), rb * ra);
        let mut m = rb;
        m *= ra;
        prop_assert_eq!(m, rb * ra);
        let mut c = b;
        c *= a;
        prop_assert_eq!(c.to_wxyz(), (b * a).to_wxyz());
        // "a first, then b" on a point.
        let p = cast3::<f64>(p);
        let d = vdist(a.then(b) * p, b * (a * p)) / vnorm(p);
        prop_assert!(d <= 12.0 * f64::EPSILON);
        let aa = AxisAngle::from(a);
        let bb = AxisAngle::from(b);
        let d = qdist(aa.then(bb).to_quaternion(), b * a);
        prop_assert!(d <= 24.0 * f64::EPSILON, "axis-angle then: {} eps", d / f64::EPSILON);
    }
}

// ---------------------------------------------------------------------------------------------
// Canonical form, output ranges, angles.

fn check_canonical<T: Real>(q: [f64; 4]) -> Result<(), TestCaseError> {
    let q = quat::<T>(q);
    let c = q.canonical();
    prop_assert!(c.is_canonical(), "{c:?} from {q:?}");
    // Canonical by docs/CONVENTIONS.md's definition, checked here independently.
    let [w, x, y, z] = c.to_wxyz();
    let first_nonzero = [w, x, y, z].into_iter().find(|v| *v != T::ZERO);
    prop_assert!(first_nonzero.is_some_and(|v| v > T::ZERO), "{c:?}");
    prop_assert!(
        c.to_wxyz()
            .iter()
            .all(|v| v.to_f64().to_bits() != (-0.0f64).to_bits()),
        "negative zero in {c:?}"
    );
    prop_assert_eq!(c.canonical().to_wxyz(), c.to_wxyz());
    prop_assert_eq!(c, q);
    prop_assert_eq!(c.to_rotation_matrix(), q.to_rotation_matrix());
    prop_assert_eq!(q.is_canonical(), c.to_wxyz() == q.to_wxyz());
    prop_assert!(q.is_canonical() != q.negated().is_canonical());
    Ok(())
}

fn check_ranges<T: Real>(
    q: [f64; 4],
    (ax, t): ([f64; 3], f64),
    rv: [f64; 3],
    m: [f64; 3],
) -> Result<(), TestCaseError> {
    let e = eps::<T>();
    let (q, r, aa, rv, m) = sources::<T>(q, (ax, t), rv, m);
    fn ranges<T: Real, R: Rotation<T> + core::fmt::Debug>(a: R) -> Result<(), TestCaseError> {
        let e = eps::<T>();
        let aa = a.to_axis_angle();
        prop_assert!(
            aa.angle() >= T::ZERO && aa.angle() <= T::PI,
            "{a:?}: axis-angle angle {:?}",
            aa.angle()
        );
        prop_assert_eq!(
            aa.axis().is_none(),
            aa.angle() == T::ZERO,
            "{:?}: axis only at non-zero angle",
            aa
        );
        if let Some(n) = aa.axis() {
            prop_assert!((vnorm(n.into_inner()) - 1.0).abs() <= 2.0 * e);
        }
        let v = vnorm(a.to_rotation_vector().vector());
        prop_assert!(v <= PI * (1.0 + 2.0 * e), "{a:?}: |rotvec| = {v} > pi");
        let p = vnorm(a.to_mrp().vector());
        prop_assert!(p <= 1.0 + 2.0 * e, "{a:?}: |mrp| = {p} > 1");
        let t = a.angle();
        prop_assert!(t >= T::ZERO && t <= T::PI, "{a:?}: angle {t:?}");
        let q = a.to_quaternion();
        let qn = q
            .to_wxyz()
            .iter()
            .map(|c| c.to_f64() * c.to_f64())
            .sum::<f64>()
            .sqrt();
        prop_assert!((qn - 1.0).abs() <= 4.0 * e, "{a:?}: |q| - 1 = {}", qn - 1.0);
        Ok(())
    }
    ranges::<T, _>(q)?;
    ranges::<T, _>(r)?;
    ranges::<T, _>(aa)?;
    ranges::<T, _>(rv)?;
    ranges::<T, _>(m)?;
    // The `From` conversions land in range too.
    prop_assert!(AxisAngle::from(rv).angle() <= T::PI);
    prop_assert!(vnorm(RotationVector::from(aa).vector()) <= PI * (1.0 + 2.0 * e));
    prop_assert!(vnorm(Mrp::from(aa).vector()) <= 1.0 + 2.0 * e);
    Ok(())
}

proptest! {
    #![proptest_config(cfg(512))]

    #[test]
    fn canonical_form_f64(q in quat_raw()) {
        check_canonical::<f64>(q)?;
    }

    #[test]
    fn canonical_form_f32(q in quat_raw()) {
        check_canonical::<f32>(q)?;
    }

    #[test]
    fn output_ranges_f64(q in quat_raw(), aa in (axis_raw(), angle_any()), rv in rotvec_raw(), m in mrp_raw()) {
        check_ranges::<f64>(q, aa, rv, m)?;
    }

    #[test]
    fn output_ranges_f32(q in quat_raw(), aa in (axis_raw(), angle_any()), rv in rotvec_raw(), m in mrp_raw()) {
        check_ranges::<f32>(q, aa, rv, m)?;
    }

    #[test]
    fn angle_of_axis_angle_input(ax in axis_raw(), t in angle_any()) {
        // The angle of rot(n, t) is |t| reduced to [0, pi] (to rounding of t itself).
        let e = f64::EPSILON;
        let aa = AxisAngle::new(axis::<f64>(ax), t);
        let reduced = {
            let r = t.abs() % (2.0 * PI);
            if r > PI { 2.0 * PI - r } else { r }
        };
        let got = Rotation::angle(aa);
        prop_assert!((got - reduced).abs() <= 8.0 * e * t.abs().max(1e-300), "angle {got} for {t} (expected {reduced})");
    }

    #[test]
    fn angle_to_is_the_angle_of_the_difference(a in quat_raw(), b in quat_raw()) {
        let e = f64::EPSILON;
        let (a, b) = (quat::<f64>(a), quat::<f64>(b));
        let t = a.angle_to(b);
        // In [0, pi] up to one ulp: angle_to can return the double after pi, see
        // `angle_to_never_exceeds_pi` below.
        prop_assert!((0.0..=PI * (1.0 + e)).contains(&t), "{t}");
        prop_assert!((t - b.angle_to(a)).abs() <= 4.0 * e);
        let diff = (a.inverse() * b).angle();
        prop_assert!((t - diff).abs() <= 8.0 * e, "angle_to {t} vs angle of a^-1 b {diff}");
        prop_assert!(a.angle_to(a) == 0.0 && a.angle_to(a.negated()) == 0.0);
        let ra = a.to_rotation_matrix();
        let rb = b.to_rotation_matrix();
        prop_assert!((Rotation::angle_to(ra, rb) - t).abs() <= 16.0 * e);
    }

    #[test]
    fn angle_to_is_accurate_for_close_rotations(q in quat_raw(), ax in axis_raw(), k in 1i32..=15) {
        // docs/CONVENTIONS.md: 2 atan2 form keeps relative accuracy where acos of the dot loses 1e-8 rad.
        let a = quat::<f64>(q);
        let delta = 10f64.powi(-k);
        let step = UnitQuaternion::from_axis_angle(axis::<f64>(ax), delta);
        let b = a * step;
        let t = a.angle_to(b);
        // b as stored is a * step rounded: its distance to a differs from delta by about eps.
        prop_assert!((t - delta).abs() <= 8.0 * f64::EPSILON, "{t} vs {delta}");
    }
}

// ---------------------------------------------------------------------------------------------
// The coordinate transform of a rotation: ^A R = ^A_B R ^B R ^B_A R.

proptest! {
    #![proptest_config(cfg(256))]

    #[test]
    fn in_frame_matches_definition(q in quat_raw(), ab in quat_raw(), p in point(), ax in axis_raw(), t in angle_hard()) {
        let e = f64::EPSILON;
        let (rot_b, a_b) = (quat::<f64>(q), quat::<f64>(ab));
        let rot_a = rot_b.in_frame(a_b);
        let p = cast3::<f64>(p);
        // Acting on A-coordinates: to B, rotate there, back to A.
        let expected = a_b * (rot_b * (a_b.inverse() * p));
        let d = vdist(rot_a * p, expected) / vnorm(p);
        prop_assert!(d <= 24.0 * e, "quaternion in_frame: {} eps", d / e);
        // The same with matrices, and the two agree.
        let (mb, mab) = (rot_b.to_rotation_matrix(), a_b.to_rotation_matrix());
        let ma = mb.in_frame(mab);
        let d = vdist(ma * p, mab * (mb * (mab.inverse() * p))) / vnorm(p);
        prop_assert!(d <= 24.0 * e, "matrix in_frame: {} eps", d / e);
        let d = mdist(&ma, &rot_a.to_rotation_matrix());
        prop_assert!(d <= 24.0 * e, "matrix vs quaternion in_frame: {} eps", d / e);
        // Geometrically: rot(n, t) written in B is rot(^A_B R n, t) written in A.
        let n = axis::<f64>(ax);
        let in_b = UnitQuaternion::from_axis_angle(n, t);
        let n_a = UnitVector3::from_vector(a_b * n.into_inner()).unwrap();
        let d = qdist(in_b.in_frame(a_b), UnitQuaternion::from_axis_angle(n_a, t));
        prop_assert!(d <= 24.0 * e, "rot(n, t) in frame A: {} eps", d / e);
        // The angle of a rotation does not depend on the frame.
        prop_assert!((rot_a.angle() - rot_b.angle()).abs() <= 16.0 * e);
        // Transforming back is the inverse transform.
        let d = qdist(rot_a.in_frame(a_b.inverse()), rot_b);
        prop_assert!(d <= 24.0 * e);
    }
}

// ---------------------------------------------------------------------------------------------
// hat / vee and the decomposition about an axis.

proptest! {
    #![proptest_config(cfg(512))]

    #[test]
    fn hat_vee(n in point(), x in point()) {
        let e = f64::EPSILON;
        let (n, x) = (cast3::<f64>(n), cast3::<f64>(x));
        let h = n.hat();
        prop_assert_eq!(h.vee(), n);
        prop_assert_eq!(h.transpose(), -h, "hat(n) is skew");
        let d = vdist(h * x, n.cross(x));
        prop_assert!(d <= 2.0 * e * vnorm(n) * vnorm(x), "hat(n) x vs n x x: {d:e}");
        // N^2 = n n^T - |n|^2 I.
        let h2 = h * h;
        let s = vnorm(n) * vnorm(n);
        for i in 0..3 { for j in 0..3 {
            let expected = n[i] * n[j] - if i == j { n.norm_squared() } else { 0.0 };
            prop_assert!((h2.get(i, j) - expected).abs() <= 4.0 * e * s);
        } }
        // vee takes the skew part of a matrix: vee(hat(n) + symmetric) = n.
        let sym = Matrix3::from_rows([[x.x, x.y, x.z], [x.y, n.x, x.x], [x.z, x.x, n.z]]);
        let v = (h + sym).vee();
        prop_assert!(vdist(v, n) <= 2.0 * e * (vnorm(n) + vnorm(x)));
    }

    #[test]
    fn hat_vee_f32(n in point(), x in point()) {
        let (n, x) = (cast3::<f32>(n), cast3::<f32>(x));
        prop_assert_eq!(n.hat().vee(), n);
        let d = vdist(n.hat() * x, n.cross(x));
        prop_assert!(d <= 2.0 * f32::EPSILON as f64 * vnorm(n) * vnorm(x));
    }

    #[test]
    fn decomposition_parts(ax in axis_raw(), x in point()) {
        fn check<T: Real>(ax: [f64; 3], x: [f64; 3]) -> Result<(), TestCaseError> {
            let e = eps::<T>();
            let n = axis::<T>(ax);
            let x = cast3::<T>(x);
            let nx = vnorm(x);
            let (par, perp) = x.decompose(n);
            let d = vdist(par + perp, x) / nx;
            prop_assert!(d <= 6.0 * e, "par + perp - x: {} eps", d / e);
            let d = vnorm(par.cross(n.into_inner())) / nx;
            prop_assert!(d <= 6.0 * e, "par not parallel to n: {} eps", d / e);
            let d = (v64(perp).iter().zip(v64(n.into_inner())).map(|(a, b)| a * b).sum::<f64>()).abs() / nx;
            prop_assert!(d <= 6.0 * e, "perp not perpendicular to n: {} eps", d / e);
            // Rotation keeps the parallel part and turns the perpendicular one.
            let aa = AxisAngle::new(n, T::from_f64(1.0));
            let (par2, perp2) = aa.rotate(x).decompose(n);
            prop_assert!(vdist(par2, par) / nx <= 12.0 * e);
            prop_assert!((vnorm(perp2) - vnorm(perp)).abs() / nx <= 12.0 * e);
            Ok(())
        }
        check::<f64>(ax, x)?;
        check::<f32>(ax, x)?;
    }
}

// ---------------------------------------------------------------------------------------------
// Nearest rotation.

/// A symmetric positive definite matrix `Q diag(s) Q^T`.
fn spd(q: UnitQuaternion<f64>, s: [f64; 3]) -> Matrix3<f64> {
    let qm = q.to_rotation_matrix().matrix();
    let d = Matrix3::from_rows([[s[0], 0.0, 0.0], [0.0, s[1], 0.0], [0.0, 0.0, s[2]]]);
    qm * d * qm.transpose()
}

proptest! {
    #![proptest_config(cfg(256))]

    #[test]
    fn nearest_rotation_of_a_rotation_is_itself(q in quat_raw(), k in -300i32..=300) {
        fn check<T: Real>(r: RotationMatrix<T>, scale: T) -> Result<(), TestCaseError> {
            let e = eps::<T>();
            // `r` is a rotation only to rounding: its polar factor differs from it by about
            // 1.5 times its defect (U = R (I - E / 2) to first order, E = R^T R - I).
            let bound = 1.5 * defect(&r).0 + 3.0 * e;
            let n = nearest_rotation(r.matrix()).unwrap();
            let d = mdist(&n, &r);
            prop_assert!(d <= bound, "{} eps (bound {} eps)", d / e, bound / e);
            let n = RotationMatrix::from_matrix_nearest(r.matrix()).unwrap();
            prop_assert!(mdist(&n, &r) <= bound);
            // Any positive multiple (huge and tiny scales included) has the same polar factor.
            let n = nearest_rotation(r.matrix().scale(scale)).unwrap();
            let d = mdist(&n, &r);
            prop_assert!(d <= bound + e, "scale {scale:?}: {} eps", d / e);
            Ok(())
        }
        check(quat::<f64>(q).to_rotation_matrix(), 10f64.powi(k))?;
        check(quat::<f32>(q).to_rotation_matrix(), 10f32.powi(k / 10))?;
    }

    #[test]
    fn nearest_rotation_of_rotation_times_spd(q in quat_raw(), qs in quat_raw(), s in [0.1..10.0f64, 0.1..10.0f64, 0.1..10.0f64]) {
        let e = f64::EPSILON;
        let r = quat::<f64>(q).to_rotation_matrix();
        let sym = spd(quat::<f64>(qs), s);
        let m = r.matrix() * sym;
        let cond = s.iter().cloned().fold(0.0, f64::max) / s.iter().cloned().fold(f64::MAX, f64::min);
        let n = nearest_rotation(m).unwrap();
        assert_rotation_matrix(&n, 6.0, "polar factor")?;
        let d = mdist(&n, &r);
        prop_assert!(d <= 8.0 * e * cond, "{} eps (cond {cond})", d / e);
        // The residual factor R^T M is symmetric (positive definite).
        let h = n.inverse().matrix() * m;
        let asym = (h - h.transpose()).max_abs();
        prop_assert!(asym <= 16.0 * e * cond * h.max_abs(), "R^T M not symmetric: {asym:e}");
    }

    #[test]
    fn nearest_rotation_of_noisy_rotation(q in quat_raw(), noise in [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64], k in 3i32..=12) {
        // Noise 1e-12 .. 1e-3: the result is a rotation within about the noise of the input.
        let r = quat::<f64>(q).to_rotation_matrix();
        let mut rows = r.to_rows();
        for i in 0..3 { for j in 0..3 { rows[i][j] += noise[3 * i + j] * 10f64.powi(-k); } }
        let n = RotationMatrix::from_matrix_nearest(Matrix3::from_rows(rows)).unwrap();
        assert_rotation_matrix(&n, 6.0, "nearest of noisy")?;
        prop_assert!(mdist(&n, &r) <= 3.0 * 10f64.powi(-k));
    }
}

// ---------------------------------------------------------------------------------------------
// Differential rotations.

/// `(error at dt, error at dt / 2)` for a quantity that should be `O(dt^2)`.
fn halving(f: impl Fn(f64) -> f64, dt: f64) -> (f64, f64) {
    (f(dt), f(dt / 2.0))
}

fn check_differential(w1: [f64; 3], w2: [f64; 3], x: [f64; 3]) -> Result<(), TestCaseError> {
    let (w1, w2, x) = (cast3::<f64>(w1), cast3::<f64>(w2), cast3::<f64>(x));
    let (a, b) = (AngularVelocity::new(w1), AngularVelocity::new(w2));
    let sum = AngularVelocity::new(w1 + w2);
    let cross = vnorm(w1.cross(w2));
    let scale = vnorm(w1).max(vnorm(w2));
    // Small rotations compose as their vectors add, to first order: the error is the
    // commutator, |w1 x w2| dt^2 / 2 (Baker-Campbell-Hausdorff).
    let composition_error = |dt: f64| {
        sum.rotation_after(dt)
            .angle_to(a.rotation_after(dt) * b.rotation_after(dt))
    };
    for dt in [1e-2, 1e-3] {
        let dt = dt / scale;
        let (e1, e2) = halving(composition_error, dt);
        let ratio = e1 / e2;
        prop_assert!(
            (3.8..=4.2).contains(&ratio),
            "composition error ratio {ratio} at dt {dt} ({e1:e}, {e2:e})"
        );
        let predicted = 0.5 * cross * dt * dt;
        prop_assert!(
            (e1 / predicted - 1.0).abs() < 0.05,
            "error {e1:e} vs |w1 x w2| dt^2 / 2 = {predicted:e}"
        );
        // Both orders agree to first order too.
        let other = b.rotation_after(dt) * a.rotation_after(dt);
        let d = other.angle_to(a.rotation_after(dt) * b.rotation_after(dt));
        prop_assert!((d / (2.0 * predicted) - 1.0).abs() < 0.05);
    }
    // The displacement w x x dt is the first-order part of R(dt) x - x.
    let nx = vnorm(x);
    let displacement_error = |dt: f64| {
        let exact = sum.rotation_after(dt) * x - x;
        vdist(exact, sum.displacement(x, dt)) / nx
    };
    let ws = sum.vector();
    let curvature = vnorm(ws.cross(ws.cross(x))) / nx;
    for dt in [1e-2, 1e-3] {
        let dt = dt / vnorm(ws);
        let (e1, e2) = halving(displacement_error, dt);
        let ratio = e1 / e2;
        prop_assert!(
            (3.8..=4.2).contains(&ratio),
            "displacement error ratio {ratio} at dt {dt}"
        );
        let predicted = 0.5 * curvature * dt * dt;
        prop_assert!(
            (e1 / predicted - 1.0).abs() < 0.05,
            "displacement error {e1:e} vs {predicted:e}"
        );
        // The first-order matrix gives the same displacement, and point_velocity is its rate.
        let m = sum.first_order_matrix(dt);
        let d = vdist(m * x - x, sum.displacement(x, dt)) / nx;
        prop_assert!(d <= 4.0 * f64::EPSILON);
        let d = vdist(sum.point_velocity(x) * dt, sum.displacement(x, dt)) / nx;
        prop_assert!(d <= 4.0 * f64::EPSILON * vnorm(ws) * dt);
    }
    // rotation_after is exact: exp(w dt) for any dt, i.e. the rotation vector w dt.
    let q = sum.rotation_after(0.5);
    let d = qdist(q, RotationVector::new(ws * 0.5).unwrap().to_quaternion());
    prop_assert!(d == 0.0);
    Ok(())
}

/// Angular velocities with a non-negligible commutator, and a point off the rotation axis.
fn differential_inputs() -> impl Strategy<Value = ([f64; 3], [f64; 3], [f64; 3])> {
    (
        [-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64],
        [-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64],
        point(),
    )
        .prop_filter("non-parallel, off-axis", |(a, b, x)| {
            let c = [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ];
            let s = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
            let sx = [
                s[1] * x[2] - s[2] * x[1],
                s[2] * x[0] - s[0] * x[2],
                s[0] * x[1] - s[1] * x[0],
            ];
            norm64(c) > 0.1 * norm64(*a) * norm64(*b)
                && norm64(*a) > 0.1
                && norm64(*b) > 0.1
                && norm64(sx) > 0.1 * norm64(s) * norm64(*x)
                && norm64(s) > 0.1
        })
}

#[test]
fn differential_rotations_lecture_example() {
    // Two rates about x and y: the commutator is about z.
    check_differential([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 2.0, 3.0]).unwrap();
    check_differential([0.0, 0.0, 3.0], [0.5, -1.0, 0.0], [0.0, 1.0, 0.0]).unwrap();
}

proptest! {
    #![proptest_config(cfg(64))]

    #[test]
    fn differential_rotations(inputs in differential_inputs()) {
        let (w1, w2, x) = inputs;
        check_differential(w1, w2, x)?;
    }
}

// ---------------------------------------------------------------------------------------------
// Known defects: each test shows one; see the report for the suggested fix.

#[test]
fn axis_angle_to_rotation_vector_is_in_range() {
    let aa = AxisAngle::new(UnitVector3::z_axis(), 5.0);
    let inherent = aa.to_rotation_vector();
    let via_trait = Rotation::to_rotation_vector(aa);
    assert!(via_trait.vector().norm() <= PI);
    assert!(
        inherent.vector().norm() <= PI,
        "|v| = {} (trait gives {:?})",
        inherent.vector().norm(),
        via_trait
    );
}

#[test]
fn angle_to_never_exceeds_pi() {
    // Two rotations pi apart (orthogonal as 4-vectors): 4 atan2(|a - b|, |a + b|) rounds up.
    let a = UnitQuaternion::from_wxyz_unchecked([
        -0.4533602658754578,
        0.7480554190180849,
        -0.44120703251165666,
        0.20053407158203715,
    ]);
    let b = UnitQuaternion::from_wxyz_unchecked([
        -0.38686172938588503,
        0.3022520320880966,
        0.6426165894003312,
        -0.5882394329375281,
    ]);
    let t = a.angle_to(b);
    assert!(t <= PI, "angle_to = {t:?} > pi = {PI:?}");
    assert!(Rotation::angle_to(a.to_rotation_matrix(), b.to_rotation_matrix()) <= PI);
}
