//! Thresholds that scale with the type and tolerances that cannot be fooled: NaN tolerances in
//! every matrix constructor (spatial and planar), the nearest-rotation iteration on matrices up
//! to the accepted condition number in f64 and f32, and the planar means with weights that
//! differ, at the ends of the range and in f32, against an independent 192-bit reference.

mod common;
mod reference;

use common::Rng;
use reference::{M3, R, mat_err};
use rotkit::planar::mean::{chordal_mean, circular_mean, group_mean, intrinsic_mean};
use rotkit::planar::rotation2::check_orthonormal2;
use rotkit::spatial::matrix::check_orthonormal;
use rotkit::uses::nearest::nearest_rotation;
use rotkit::{Displacement2, Error, Matrix3, Real, Rotation2, RotationMatrix, UnitQuaternion};

fn tolerance_error<T>(r: rotkit::Result<T>) -> bool {
    matches!(r, Err(Error::NotFinite { what: "tolerance" }))
}

fn nan_tolerances<T: Real>() {
    let nan = T::from_f64(f64::NAN);
    let (one, two, zero) = (T::ONE, T::TWO, T::ZERO);
    // The defect: both returned Ok for a matrix that is not a rotation.
    let doubled = [[two, zero], [zero, two]];
    assert!(tolerance_error(Rotation2::from_rows_with_tolerance(
        doubled, nan
    )));
    assert!(tolerance_error(check_orthonormal2(doubled, nan)));
    let h = [[two, zero, zero], [zero, two, zero], [zero, zero, one]];
    assert!(tolerance_error(
        Displacement2::from_homogeneous_with_tolerance(h, nan)
    ));
    // A NaN tolerance is an error even for a perfect matrix, in every constructor alike.
    let id2 = [[one, zero], [zero, one]];
    let id3 = [[one, zero, zero], [zero, one, zero], [zero, zero, one]];
    assert!(tolerance_error(Rotation2::from_rows_with_tolerance(
        id2, nan
    )));
    assert!(tolerance_error(
        Displacement2::from_homogeneous_with_tolerance(id3, nan)
    ));
    assert!(tolerance_error(RotationMatrix::from_matrix(
        Matrix3::from_rows(id3),
        nan
    )));
    assert!(tolerance_error(check_orthonormal(
        Matrix3::from_rows(id3),
        nan
    )));
    // An infinite tolerance accepts any matrix with a positive determinant, in both.
    let inf = T::from_f64(f64::INFINITY);
    assert!(Rotation2::from_rows_with_tolerance(doubled, inf).is_ok());
    assert!(RotationMatrix::from_matrix(Matrix3::IDENTITY.scale(two), inf).is_ok());
    // A finite tolerance still names the constraint.
    let e = Rotation2::from_rows_with_tolerance(doubled, T::from_f64(1e-3)).unwrap_err();
    assert!(matches!(e, Error::NotOrthonormal { .. }), "{e}");
    let e = Displacement2::from_homogeneous_with_tolerance(
        [[one, zero, zero], [zero, one, zero], [zero, two, one]],
        T::from_f64(1e-3),
    )
    .unwrap_err();
    assert!(matches!(e, Error::NotHomogeneous { .. }), "{e}");
}

#[test]
fn nan_tolerance_is_an_error_in_every_constructor() {
    nan_tolerances::<f64>();
    nan_tolerances::<f32>();
}

/// Random rotations times diag(1, s, s^k) times random rotations, for singular values down to
/// and past 1 / eps: the nearest rotation is found (orthonormal to a few eps) or the matrix is
/// singular to working precision; the iteration cap is never what ends it.
fn nearest<T: Real>(seed: u64) -> f64 {
    let mut rng = Rng(seed);
    let mut worst = 0.0f64;
    let eps = T::EPSILON.to_f64();
    for i in 0..400 {
        let (u, v) = (rng.uniform_quaternion(), rng.uniform_quaternion());
        let k = i % 20;
        // Condition numbers from 1 to about 10 / eps.
        let small = (10.0 * eps).powf(k as f64 / 19.0);
        let mid = small.powf(rng.next());
        let d = Matrix3::from_rows([[1.0, 0.0, 0.0], [0.0, mid, 0.0], [0.0, 0.0, small]]);
        let m = u.to_rotation_matrix().matrix() * d * v.to_rotation_matrix().matrix();
        let m: Matrix3<T> = m.cast();
        match nearest_rotation(m) {
            Ok(r) => {
                let defect = r.orthonormality_defect().to_f64();
                assert!(
                    defect <= 8.0 * eps,
                    "cond {:e}: defect {defect:e}",
                    1.0 / small
                );
                // And it is the polar factor of the matrix as given, to its conditioning: a
                // perturbation eps |M| moves the factor by up to 2 eps |M| / (s2 + s3).
                let rows = m.to_rows().map(|r| r.map(|x| x.to_f64()));
                let polar = M3::from_rows_f64(rows).polar();
                let got = r.matrix().to_rows().map(|r| r.map(|x| x.to_f64()));
                let err = mat_err(got, &polar, eps);
                let bound = 8.0 * (1.0 + 1.0 / (mid + small));
                worst = worst.max(err / bound);
                assert!(
                    err <= bound,
                    "cond {:e}: {err} eps, bound {bound}",
                    1.0 / small
                );
            }
            Err(Error::Singular { .. } | Error::Reflection { .. }) => {
                // Only near the limit (the rounded matrix may have lost its sign).
                assert!(
                    1.0 / small > 1e-3 / eps,
                    "cond {:e}: {:?}",
                    1.0 / small,
                    nearest_rotation(m)
                );
            }
            Err(e) => panic!("cond {:e}: {e}", 1.0 / small),
        }
    }
    worst
}

#[test]
fn nearest_rotation_converges_or_says_singular_f64_and_f32() {
    // The defect: a matrix of condition 4e11 (singular values 1, 1e-7, 3e-12) was called a
    // reflection, the determinant formula's rounding (eps) being above det (3e-19).
    let (w64, w32) = (nearest::<f64>(61), nearest::<f32>(62));
    println!("nearest rotation, worst error over its bound: f64 {w64:.3}, f32 {w32:.3}");
}

// ---- planar means ----

/// The weighted mean of angles that lie within a half circle of `center`, in 192 bits: the
/// intrinsic mean (each difference the short way round).
fn intrinsic_reference(angles: &[f64], w: &[f64], center: f64) -> f64 {
    let (mut num, mut den) = (R::zero(), R::zero());
    let c = R::from_f64(center);
    let (pi, two_pi) = (R::pi(), R::pi() * 2.0);
    for (&a, &wi) in angles.iter().zip(w) {
        let mut d = R::from_f64(a) - &c;
        while d > pi {
            d = d - &two_pi;
        }
        while d < -pi.clone() {
            d = d + &two_pi;
        }
        num = num + d * &R::from_f64(wi);
        den = den + R::from_f64(wi);
    }
    (c + num / den).to_f64()
}

/// The circular mean `atan2(sum w sin, sum w cos)` in 192 bits.
fn circular_reference(angles: &[f64], w: &[f64]) -> f64 {
    let (mut s, mut c) = (R::zero(), R::zero());
    for (&a, &wi) in angles.iter().zip(w) {
        let a = R::from_f64(a);
        s = s + a.sin() * &R::from_f64(wi);
        c = c + a.cos() * &R::from_f64(wi);
    }
    s.atan2(&c).to_f64()
}

fn wrap(x: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let y = x.rem_euclid(t);
    if y > std::f64::consts::PI { y - t } else { y }
}

/// (method, reference, unweighted reference, weighted mean, unweighted mean).
type Case<T> = (usize, f64, f64, Rotation2<T>, Rotation2<T>);

/// Planar means with differing weights against the references, in units of eps of `T`; an
/// implementation that ignored the weights is checked to be far off.
fn planar<T: Real>(seed: u64) -> [f64; 2] {
    let mut rng = Rng(seed);
    let eps = T::EPSILON.to_f64();
    let mut worst = [0.0f64; 2];
    let (mut discriminating, mut counted) = (0, 0);
    for _ in 0..200 {
        let center = rng.range(-3.1, 3.1);
        let n = 2 + (rng.next() * 8.0) as usize;
        let angles: Vec<T> = (0..n)
            .map(|_| T::from_f64(wrap(center + rng.range(-1.4, 1.4))))
            .collect();
        let w: Vec<T> = (0..n).map(|_| T::from_f64(rng.range(0.0, 10.0))).collect();
        let (a64, w64): (Vec<f64>, Vec<f64>) = (
            angles.iter().map(|x| x.to_f64()).collect(),
            w.iter().map(|x| x.to_f64()).collect(),
        );
        let r: Vec<Rotation2<T>> = angles.iter().map(|&a| Rotation2::from_angle(a)).collect();
        let ones = vec![1.0; n];
        let cases: [Case<T>; 2] = [
            (
                0,
                intrinsic_reference(&a64, &w64, center),
                intrinsic_reference(&a64, &ones, center),
                intrinsic_mean(&r, Some(&w)).unwrap(),
                intrinsic_mean(&r, None).unwrap(),
            ),
            (
                1,
                circular_reference(&a64, &w64),
                circular_reference(&a64, &ones),
                circular_mean(&r, Some(&w)).unwrap(),
                circular_mean(&r, None).unwrap(),
            ),
        ];
        for (k, want, want_unweighted, got, unweighted) in cases {
            let err = wrap(got.angle().to_f64() - want).abs() / eps;
            worst[k] = worst[k].max(err);
            // The unweighted mean matches the unweighted reference, not the weighted one.
            let u = wrap(unweighted.angle().to_f64() - want_unweighted).abs() / eps;
            worst[k] = worst[k].max(u);
            let off = wrap(unweighted.angle().to_f64() - want).abs() / eps;
            if off > 16.0 {
                discriminating += 1;
            }
            counted += 1;
        }
    }
    // An implementation that ignored the weights would fail (almost) every case.
    assert!(
        discriminating * 20 >= counted * 19,
        "{discriminating} of {counted}"
    );
    worst
}

#[test]
fn planar_weighted_means_match_the_reference_f64_and_f32() {
    let w64 = planar::<f64>(71);
    let w32 = planar::<f32>(72);
    println!(
        "planar worst (eps): f64 intrinsic {:.2} circular {:.2}; f32 intrinsic {:.2} circular {:.2}",
        w64[0], w64[1], w32[0], w32[1]
    );
    for w in [w64, w32] {
        assert!(w[0] <= 8.0 && w[1] <= 8.0, "{w:?}");
    }
}

#[test]
fn planar_weights_at_the_ends_of_the_range_and_f32() {
    let d: Vec<Displacement2> = [(0.0, 1.0, 0.1), (2.0, -1.0, 0.5), (1.0, 3.0, -0.3)]
        .iter()
        .map(|&(x, y, t)| Displacement2::from_pose(x, y, t).unwrap())
        .collect();
    let r: Vec<Rotation2> = d.iter().map(|x| x.rotation()).collect();
    let unit = [1.0, 3.0, 0.5];
    let close = |a: &Displacement2, b: &Displacement2| {
        let (p, q) = (a.to_pose(), b.to_pose());
        (0..3).all(|i| (p[i] - q[i]).abs() <= 8.0 * f64::EPSILON * (1.0 + q[i].abs()))
    };
    for scale in [
        1e308 / 3.0,
        f64::MAX / 4.0,
        2f64.powi(-1000) * 2f64.powi(-60),
    ] {
        let w: Vec<f64> = unit.iter().map(|x| x * scale).collect();
        assert!(close(
            &group_mean(&d, Some(&w)).unwrap(),
            &group_mean(&d, Some(&unit)).unwrap()
        ));
        assert!(close(
            &chordal_mean(&d, Some(&w)).unwrap(),
            &chordal_mean(&d, Some(&unit)).unwrap()
        ));
        let (a, b) = (
            intrinsic_mean(&r, Some(&w)).unwrap(),
            intrinsic_mean(&r, Some(&unit)).unwrap(),
        );
        assert!((a.angle() - b.angle()).abs() <= 4.0 * f64::EPSILON);
        let (a, b) = (
            circular_mean(&r, Some(&w)).unwrap(),
            circular_mean(&r, Some(&unit)).unwrap(),
        );
        assert!((a.angle() - b.angle()).abs() <= 4.0 * f64::EPSILON);
    }
    let big = [1e308, 1e308, 1e308];
    assert!(close(
        &group_mean(&d, Some(&big)).unwrap(),
        &group_mean(&d, None).unwrap()
    ));
    // f32: weights near f32::MAX, and two opposite angles have no mean.
    let r32: Vec<Rotation2<f32>> = [0.1f32, 0.5, -0.3].map(Rotation2::from_angle).to_vec();
    let a = intrinsic_mean(&r32, Some(&[3e38, 3e38, 3e38])).unwrap();
    let b = intrinsic_mean(&r32, None).unwrap();
    assert!((a.angle() - b.angle()).abs() <= 4.0 * f32::EPSILON);
    let opposite = [
        Rotation2::from_angle(0.3f32),
        Rotation2::from_angle(0.3f32 + std::f32::consts::PI),
    ];
    for e in [
        circular_mean(&opposite, None),
        intrinsic_mean(&opposite, None),
    ] {
        assert!(matches!(e, Err(Error::MeanUndefined { .. })), "{e:?}");
    }
    // And a spatial f32 check that the tie threshold is not too eager: a 1e-3 gap is a mean.
    let q = [
        UnitQuaternion::<f32>::identity(),
        UnitQuaternion::from_wxyz([0.03, 1.0, 0.0, 0.0]).unwrap(),
    ];
    assert!(rotkit::uses::average::chordal_mean(&q, None).is_ok());
}
