//! Spatial rigid displacements (`Displacement3`, `Twist3`, `Screw`): properties on seeded random
//! inputs (group axioms, round trips between every form, `exp(log T) = T`,
//! `log(exp xi) = xi` for `|w| < pi`, the adjoint identity `T exp(xi) T^-1 = exp(Ad_T xi)`),
//! validation errors, and the edge cases of each form.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rotkit::{
    Displacement3, Error, RotationMatrix, Screw, Twist3, UnitQuaternion, UnitVector3, Vector3,
};
use std::f64::consts::PI;

const EPS: f64 = f64::EPSILON;
const N: usize = 2000;

fn vec3(rng: &mut StdRng, scale: f64) -> Vector3 {
    Vector3::new(
        rng.random_range(-1.0..1.0) * scale,
        rng.random_range(-1.0..1.0) * scale,
        rng.random_range(-1.0..1.0) * scale,
    )
}

fn quat(rng: &mut StdRng) -> UnitQuaternion {
    loop {
        let q = [
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        ];
        let n: f64 = q.iter().map(|x: &f64| x * x).sum();
        if n > 0.01 && n < 1.0 {
            return UnitQuaternion::from_wxyz(q).unwrap();
        }
    }
}

fn disp(rng: &mut StdRng) -> Displacement3 {
    Displacement3::new(quat(rng), vec3(rng, 10.0))
}

/// The largest difference between two displacements: the angle between the rotations and the
/// translation difference over the scale.
fn dist(a: Displacement3, b: Displacement3, scale: f64) -> f64 {
    let ang = a.rotation().angle_to(b.rotation());
    let dt = (a.translation() - b.translation()).norm() / scale.max(1.0);
    ang.max(dt)
}

fn twist_err(a: Twist3, b: Twist3) -> f64 {
    (a - b).max_abs() / b.max_abs().max(1.0)
}

#[test]
fn group_axioms() {
    let mut rng = StdRng::seed_from_u64(1);
    for _ in 0..N {
        let (a, b, c) = (disp(&mut rng), disp(&mut rng), disp(&mut rng));
        let p = vec3(&mut rng, 5.0);
        // Associativity.
        assert!(dist((a * b) * c, a * (b * c), 30.0) < 64.0 * EPS);
        // Identity and inverse.
        assert!(dist(a * Displacement3::IDENTITY, a, 10.0) < 4.0 * EPS);
        assert!(dist(Displacement3::IDENTITY * a, a, 10.0) < 4.0 * EPS);
        assert!(dist(a * a.inverse(), Displacement3::IDENTITY, 10.0) < 32.0 * EPS);
        assert!(dist(a.inverse() * a, Displacement3::IDENTITY, 10.0) < 32.0 * EPS);
        // `b * a` applies `a` first; `then` and `then_local`.
        let q = (b * a).transform_point(p);
        let r = b.transform_point(a.transform_point(p));
        assert!((q - r).norm() < 64.0 * EPS * 30.0);
        assert_eq!(a.then(b), b * a);
        assert_eq!(a.then_local(b), a * b);
        // Points versus free vectors.
        let v = a.transform_point(p) - a.transform_point(Vector3::ZERO);
        assert!((v - a.transform_vector(p)).norm() < 64.0 * EPS * 20.0);
        assert!((a.inverse_transform_point(a.transform_point(p)) - p).norm() < 64.0 * EPS * 20.0);
        assert!((a.inverse_transform_vector(a.transform_vector(p)) - p).norm() < 16.0 * EPS * 10.0);
        // in_frame is conjugation.
        assert!(dist(a.in_frame(b), b * a * b.inverse(), 30.0) < 4.0 * EPS);
    }
}

#[test]
fn round_trips_between_forms() {
    let mut rng = StdRng::seed_from_u64(2);
    for _ in 0..N {
        let d = disp(&mut rng);
        // Rotation in any representation plus translation.
        let m: RotationMatrix = d.rotation_as();
        let back = Displacement3::from_parts(m, d.translation()).unwrap();
        assert!(dist(back, d, 10.0) < 8.0 * EPS);
        // Pose arrays, both quaternion orders.
        let p = Displacement3::from_pose_wxyz(d.to_pose_wxyz()).unwrap();
        assert!(dist(p, d, 10.0) < 2.0 * EPS);
        let p = Displacement3::from_pose_xyzw(d.to_pose_xyzw()).unwrap();
        assert!(dist(p, d, 10.0) < 2.0 * EPS);
        // Homogeneous matrix.
        let h = Displacement3::from_homogeneous(d.to_homogeneous()).unwrap();
        assert!(dist(h, d, 10.0) < 8.0 * EPS);
        let h = Displacement3::from_homogeneous_nearest(d.to_homogeneous()).unwrap();
        assert!(dist(h, d, 10.0) < 8.0 * EPS);
        // Twist.
        let x = Displacement3::exp(d.log());
        assert!(dist(x, d, 10.0) < 16.0 * EPS, "{d}: {x}");
        // Screw.
        let s = Displacement3::from_screw(d.to_screw().unwrap()).unwrap();
        assert!(dist(s, d, 10.0) < 16.0 * EPS, "{d}: {s}");
        // Dual quaternion.
        let q = Displacement3::from_dual_quaternion(d.to_dual_quaternion()).unwrap();
        assert!(dist(q, d, 10.0) < 8.0 * EPS);
        // f32 and back.
        let f: Displacement3<f32> = d.cast();
        assert!(dist(f.cast(), d, 10.0) < 4.0 * f64::from(f32::EPSILON));
    }
}

#[test]
fn log_of_exp_below_pi() {
    let mut rng = StdRng::seed_from_u64(3);
    for i in 0..N {
        // Angles spread over [0, pi), including tiny ones.
        let dir = vec3(&mut rng, 1.0).normalize().unwrap().into_inner();
        let theta = match i % 4 {
            0 => rng.random_range(0.0..PI * 0.999),
            1 => 10f64.powi(-(rng.random_range(1..17))),
            2 => PI - 10f64.powi(-(rng.random_range(3..9))),
            _ => rng.random_range(0.0..1.0),
        };
        let xi = Twist3::new(dir * theta, vec3(&mut rng, 5.0));
        let back = Displacement3::exp(xi).log();
        assert!(twist_err(back, xi) < 16.0 * EPS, "{xi}: {back}");
    }
}

#[test]
fn adjoint_identity() {
    let mut rng = StdRng::seed_from_u64(4);
    for _ in 0..N {
        let d = disp(&mut rng);
        let xi = Twist3::new(vec3(&mut rng, 1.0), vec3(&mut rng, 3.0));
        let lhs = d * Displacement3::exp(xi) * d.inverse();
        let rhs = Displacement3::exp(d.transform_twist(xi));
        assert!(dist(lhs, rhs, 40.0) < 128.0 * EPS, "{lhs} {rhs}");
        // The matrix agrees with transform_twist.
        let ad = d.adjoint();
        let a = xi.to_array();
        let by_matrix: Vec<f64> = (0..6)
            .map(|i| (0..6).map(|j| ad[i][j] * a[j]).sum())
            .collect();
        let direct = d.transform_twist(xi).to_array();
        for k in 0..6 {
            assert!((by_matrix[k] - direct[k]).abs() < 256.0 * EPS, "{k}");
        }
        // Ad of a product is the product of the Ads (checked on a twist).
        let e = disp(&mut rng);
        let two = (d * e).transform_twist(xi);
        let one = d.transform_twist(e.transform_twist(xi));
        assert!(twist_err(two, one) < 1024.0 * EPS);
    }
}

#[test]
fn screw_form() {
    // A half turn about z at (0, 1, 0) with 1 along z.
    let d = Displacement3::new(
        UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), PI),
        Vector3::new(0.0, 2.0, 1.0),
    );
    let Screw::Rotation {
        axis,
        point,
        angle,
        translation,
    } = d.to_screw().unwrap()
    else {
        panic!()
    };
    assert!((point - Vector3::Y).norm() < 2.0 * EPS);
    assert!((angle - PI).abs() < 2.0 * EPS);
    assert!((axis.into_inner() - Vector3::Z).norm() < EPS);
    assert_eq!(translation, 1.0);
    // The point is the one of the axis nearest the origin: orthogonal to the axis, and fixed by
    // the rotation part up to the translation along the axis.
    let mut rng = StdRng::seed_from_u64(5);
    for _ in 0..N {
        let d = disp(&mut rng);
        let Screw::Rotation {
            axis,
            point,
            translation,
            ..
        } = d.to_screw().unwrap()
        else {
            panic!()
        };
        let n = axis.into_inner();
        assert!(point.dot(n).abs() < 1e-12 * point.norm().max(1.0));
        let moved = d.transform_point(point) - n * translation;
        assert!(
            (moved - point).norm() < 1e-11 * point.norm().max(1.0),
            "{d}"
        );
    }
    // Pure translations are their own case; a nearly pure one has a far axis, and one whose
    // axis lies beyond the largest float is an error that says so.
    let t = Vector3::new(1.0, 2.0, 3.0);
    assert_eq!(
        Displacement3::from_translation(t).to_screw().unwrap(),
        Screw::Translation(t)
    );
    let tiny = Displacement3::new(
        UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1e-300),
        Vector3::new(1e10, 0.0, 0.0),
    );
    assert!(matches!(tiny.to_screw(), Err(Error::PoleOverflow { .. })));
    let small = Displacement3::new(
        UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1e-12),
        Vector3::new(2.0, 0.0, 0.5),
    );
    let Screw::Rotation {
        point, translation, ..
    } = small.to_screw().unwrap()
    else {
        panic!()
    };
    assert!((point.y - 2e12_f64).abs() < 1e-3 && translation == 0.5);
}

#[test]
fn validation_says_by_how_much() {
    let id = Displacement3::<f64>::IDENTITY.to_homogeneous();
    let mut bad = id;
    bad[3][2] = 1e-3;
    assert_eq!(
        Displacement3::from_homogeneous(bad),
        Err(Error::NotHomogeneous { deviation: 1e-3 })
    );
    let mut nan = id;
    nan[0][3] = f64::NAN;
    assert!(matches!(
        Displacement3::from_homogeneous(nan),
        Err(Error::NotFinite { .. })
    ));
    let mut skew = id;
    skew[0][1] = 1e-4;
    assert!(matches!(
        Displacement3::from_homogeneous(skew),
        Err(Error::NotOrthonormal { .. })
    ));
    assert!(Displacement3::from_homogeneous_with_tolerance(skew, 1e-3).is_ok());
    let mut refl = id;
    refl[2][2] = -1.0;
    assert!(matches!(
        Displacement3::from_homogeneous(refl),
        Err(Error::Reflection { .. })
    ));
    assert!(Displacement3::from_homogeneous_nearest(refl).is_err());
    assert!(matches!(
        Displacement3::from_homogeneous_with_tolerance(id, f64::NAN),
        Err(Error::NotFinite { .. })
    ));
    // Dual quaternions: unit real part, orthogonal dual part.
    let e = Displacement3::from_dual_quaternion([1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert!(matches!(e, Err(Error::OutOfRange { value, .. }) if value == 1.5));
    let e = Displacement3::from_dual_quaternion([1.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.0, 0.0]);
    assert!(
        matches!(e, Err(Error::OutOfRange { value, .. }) if (value - 0.5f64.sqrt()).abs() < 1e-15)
    );
    assert!(Displacement3::from_dual_quaternion([0.0; 8]).is_err());
    assert!(
        Displacement3::from_dual_quaternion([1.0, 0.0, 0.0, 0.0, 0.0, f64::INFINITY, 0.0, 0.0])
            .is_err()
    );
    // Parts: the translation must be finite.
    assert!(
        Displacement3::from_parts(UnitQuaternion::IDENTITY, Vector3::new(f64::NAN, 0.0, 0.0))
            .is_err()
    );
    assert!(
        Displacement3::from_screw(Screw::Rotation {
            axis: UnitVector3::z_axis(),
            point: Vector3::new(f64::MAX, 0.0, 0.0),
            // |t| = 2 sin(angle/2) |p| > MAX.
            angle: 3.0,
            translation: 0.0
        })
        .is_err()
    );
}

#[test]
fn finite_in_finite_out_at_extremes() {
    let big = f64::MAX / 4.0;
    let xi = Twist3::new(Vector3::new(0.0, 0.0, 3.0), Vector3::new(big, big, big));
    let d = Displacement3::exp(xi);
    assert!(d.is_finite());
    let back = d.log();
    assert!(
        back.is_finite() && twist_err(back, xi) < 64.0 * EPS,
        "{back}"
    );
    // The largest translations: w . v overflows where V v (here v itself: v along the axis)
    // does not.
    let m = f64::MAX * 0.9;
    let xi = Twist3::new(Vector3::new(0.5, 0.5, 0.5), Vector3::new(m, m, m));
    let d = Displacement3::exp(xi);
    assert!(d.is_finite(), "{d}");
    assert!((d.translation() - xi.linear).max_abs() < 4.0 * EPS * m);
    // And back: w . t overflows too, by more than a factor 2.
    let d = Displacement3::new(
        UnitQuaternion::exp(Vector3::new(1.8, 1.8, 1.8)),
        Vector3::new(m, m, m),
    );
    let back = d.log();
    assert!(back.is_finite(), "{back}");
    assert!(twist_err(Displacement3::exp(back).log(), back) < 64.0 * EPS);
    // The screw of a half turn with the largest translations: n x t overflows where the point
    // (t / 2 here, t normal to the axis) does not; and back.
    let n = Vector3::new(1.0, 1.0, 1.0).normalize().unwrap();
    let d = Displacement3::new(
        UnitQuaternion::from_axis_angle(n, PI),
        Vector3::new(m, -m, 0.0),
    );
    let Screw::Rotation { point, .. } = d.to_screw().unwrap() else {
        panic!()
    };
    assert!(
        (point - Vector3::new(m, -m, 0.0) * 0.5).max_abs() < 4.0 * EPS * m,
        "{point}"
    );
    let back = Displacement3::from_screw(d.to_screw().unwrap()).unwrap();
    assert!((back.translation() - d.translation()).max_abs() < 8.0 * EPS * m);
    // Huge angles: exp on the direction.
    let xi = Twist3::new(Vector3::new(f64::MAX, f64::MAX, 0.0), Vector3::X);
    assert!(Displacement3::exp(xi).is_finite());
    let tiny = Twist3::new(
        Vector3::new(1e-300, 0.0, 0.0),
        Vector3::new(1e-300, 1e-310, 0.0),
    );
    let d = Displacement3::exp(tiny);
    assert!(twist_err(d.log(), tiny) < 4.0 * EPS);
}

#[cfg(feature = "serde")]
#[test]
fn serde_validates() {
    let d = Displacement3::exp(Twist3::from_array([0.1, 0.2, 0.3, 1.0, 2.0, 3.0]));
    let s = serde_json::to_string(&d).unwrap();
    let back: Displacement3 = serde_json::from_str(&s).unwrap();
    assert!(dist(back, d, 1.0) < 2.0 * EPS);
    let bad = s.replace(
        "\"translation\":{\"x\":",
        "\"translation\":{\"x\":1e999,\"_\":",
    );
    assert!(serde_json::from_str::<Displacement3>(&bad).is_err());
}

#[cfg(all(feature = "nalgebra", feature = "glam"))]
#[test]
fn interop() {
    let d = Displacement3::exp(Twist3::from_array([0.1, 0.2, 0.3, 1.0, 2.0, 3.0]));
    let p = Vector3::new(0.5, -1.0, 2.0);
    let iso: nalgebra::Isometry3<f64> = d.into();
    let q = iso * nalgebra::Point3::new(p.x, p.y, p.z);
    assert!((Vector3::new(q.x, q.y, q.z) - d.transform_point(p)).norm() < 1e-14);
    assert!(dist(Displacement3::try_from(iso).unwrap(), d, 1.0) < 2.0 * EPS);
    let a: glam::DAffine3 = d.into();
    let q = a.transform_point3(glam::DVec3::new(p.x, p.y, p.z));
    assert!((Vector3::new(q.x, q.y, q.z) - d.transform_point(p)).norm() < 1e-14);
    assert!(dist(Displacement3::try_from(a).unwrap(), d, 1.0) < 8.0 * EPS);
    let skew = glam::DAffine3::from_scale(glam::DVec3::new(1.0, 2.0, 1.0));
    assert!(Displacement3::try_from(skew).is_err());
}

#[cfg(feature = "approx")]
#[test]
fn approx_compares_rotations_as_rotations() {
    let q = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 0.5);
    let a = Displacement3::new(q, Vector3::X);
    let b = Displacement3::new(q.negated(), Vector3::X);
    approx::assert_relative_eq!(a, b);
    assert_eq!(a, b);
}

#[allow(clippy::needless_range_loop)]
fn mat6_mul(a: &[[f64; 6]; 6], b: &[[f64; 6]; 6]) -> [[f64; 6]; 6] {
    let mut m = [[0.0; 6]; 6];
    for i in 0..6 {
        for k in 0..6 {
            m[i][k] = (0..6).map(|j| a[i][j] * b[j][k]).sum();
        }
    }
    m
}

// (Index loops read as the matrix formulas do.)
#[allow(clippy::needless_range_loop)]
/// The Jacobians against central differences of exp (step 1e-6: truncation ~1e-12, rounding
/// ~1e-10 relative), and the inverses against the products.
#[test]
fn jacobians_against_central_differences() {
    let mut rng = StdRng::seed_from_u64(6);
    let h = 1e-6;
    for i in 0..300 {
        let theta = match i % 5 {
            0 => 10f64.powi(-(rng.random_range(1..17))),
            1 => PI - 10f64.powi(-(rng.random_range(2..6))),
            2 => rng.random_range(2.4..2.6),
            3 => rng.random_range(3.2..6.0),
            _ => rng.random_range(0.0..PI),
        };
        let dir = vec3(&mut rng, 1.0).normalize().unwrap().into_inner();
        let xi = Twist3::new(dir * theta, vec3(&mut rng, 3.0));
        let (jl, jr) = (xi.left_jacobian(), xi.right_jacobian());
        let e = Displacement3::exp(xi);
        for j in 0..6 {
            let mut d = [0.0; 6];
            d[j] = h;
            let d = Twist3::from_array(d);
            let (p, m) = (Displacement3::exp(xi + d), Displacement3::exp(xi - d));
            let left = ((p * e.inverse()).log() - (m * e.inverse()).log()) * (0.5 / h);
            let right = ((e.inverse() * p).log() - (e.inverse() * m).log()) * (0.5 / h);
            let (left, right) = (left.to_array(), right.to_array());
            for r in 0..6 {
                assert!(
                    (left[r] - jl[r][j]).abs() < 1e-7,
                    "{i} {xi}: J_l[{r}][{j}] {} vs {}",
                    jl[r][j],
                    left[r]
                );
                assert!(
                    (right[r] - jr[r][j]).abs() < 1e-7,
                    "{i} {xi}: J_r[{r}][{j}]"
                );
            }
        }
        if theta < 6.0 {
            for (j, ji) in [
                (jl, xi.left_jacobian_inverse()),
                (jr, xi.right_jacobian_inverse()),
            ] {
                let p = mat6_mul(&j, &ji);
                for r in 0..6 {
                    for c in 0..6 {
                        let id = if r == c { 1.0 } else { 0.0 };
                        assert!((p[r][c] - id).abs() < 1e-12 * (1.0 + xi.max_abs()), "{xi}");
                    }
                }
            }
        }
    }
}

/// Finite in, finite out: `try_log` turns the overflowing linear part of `log` (translations
/// near the largest number, turned by more than a quarter turn) into `Error::TooLarge`, whose
/// limit is the largest translation along that direction with a finite logarithm.
#[test]
fn try_log_reports_an_overflowing_linear_part() {
    for angle in [2.0, 3.0, PI] {
        let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), angle);
        let dir = Vector3::new(1.0, 0.5, 0.25);
        let d = Displacement3::new(q, dir * f64::MAX);
        assert!(!d.log().linear.is_finite(), "{angle}");
        let Err(rotkit::Error::TooLarge { value, limit, .. }) = d.try_log() else {
            panic!("{angle}: {:?}", d.try_log())
        };
        assert_eq!(value, f64::MAX);
        assert!(limit > 0.0 && limit < f64::MAX, "{angle}: {limit}");
        // Just below the limit the logarithm is finite (and try_log agrees with log),
        // just above it is not.
        let below = Displacement3::new(q, dir * (limit * (1.0 - 1e-12)));
        assert_eq!(below.try_log().unwrap(), below.log());
        let above = Displacement3::new(q, dir * (limit * (1.0 + 1e-12)));
        assert!(above.try_log().is_err(), "{angle}");
    }
    // A finite logarithm is returned as it is.
    let d = Displacement3::new(
        UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 1.0),
        Vector3::new(1e300, -2e300, 3e300),
    );
    assert_eq!(d.try_log().unwrap(), d.log());
}
