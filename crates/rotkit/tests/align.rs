//! Wahba's problem and the rotation between two vectors.

mod common;
mod reference;
use common::Rng;

use rotkit::uses::align::align_vectors;
use rotkit::uses::nearest::nearest_rotation;
use rotkit::{Error, Matrix3, UnitQuaternion, UnitVector3, Vector3};

#[test]
fn exact_data_is_recovered() {
    let mut rng = Rng(1);
    for _ in 0..200 {
        let r = rng.box_quaternion();
        let b: Vec<Vector3> = (0..5).map(|_| rng.vector()).collect();
        let a: Vec<Vector3> = b.iter().map(|v| r * *v).collect();
        let fit = align_vectors(&a, &b, None).unwrap();
        assert!(
            fit.rotation.angle_to(r) < 1e-14,
            "{}",
            fit.rotation.angle_to(r)
        );
        assert!(fit.rssd < 1e-14);
        assert!(fit.sensitivity.is_some());
    }
}

#[test]
fn noisy_data_matches_the_polar_factor_of_b() {
    // For det B > 0 the optimum is the orthogonal polar factor of B = sum w a b^T (Kabsch).
    let mut rng = Rng(2);
    for _ in 0..200 {
        let r = rng.box_quaternion();
        let n = 8;
        let b: Vec<Vector3> = (0..n).map(|_| rng.vector()).collect();
        let a: Vec<Vector3> = b.iter().map(|v| r * *v + rng.vector() * 0.05).collect();
        let w: Vec<f64> = (0..n).map(|_| rng.range(0.2, 2.0)).collect();
        let mut bm = Matrix3::ZERO;
        for i in 0..n {
            bm = bm
                + Matrix3::from_col_vectors(a[i] * b[i].x, a[i] * b[i].y, a[i] * b[i].z)
                    .scale(w[i]);
        }
        if bm.determinant() <= 0.0 {
            continue;
        }
        let kabsch = nearest_rotation(bm).unwrap().to_quaternion();
        let fit = align_vectors(&a, &b, Some(&w)).unwrap();
        assert!(
            fit.rotation.angle_to(kabsch) < 1e-12,
            "{}",
            fit.rotation.angle_to(kabsch)
        );
        // And it is a minimum: small perturbations do not lower the loss.
        let loss = |q: UnitQuaternion| {
            (0..n)
                .map(|i| w[i] * (a[i] - q * b[i]).norm_squared())
                .sum::<f64>()
        };
        let best = loss(fit.rotation);
        assert!((best.sqrt() - fit.rssd).abs() < 1e-12);
        for _ in 0..10 {
            let axis = UnitVector3::from_vector(rng.vector()).unwrap();
            let q = fit.rotation * UnitQuaternion::from_axis_angle(axis, 1e-4);
            assert!(loss(q) >= best);
        }
    }
}

#[test]
fn single_and_parallel_pairs_give_the_smallest_rotation() {
    let a = [Vector3::new(0.0, 0.0, 2.0)];
    let b = [Vector3::new(1.0, 0.0, 0.0)];
    let fit = align_vectors(&a, &b, None).unwrap();
    assert!((fit.rotation * Vector3::X - Vector3::Z).norm() < 1e-15);
    assert!((fit.rotation.angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!(fit.sensitivity.is_none());
    // Antiparallel single pair: a half turn.
    let fit = align_vectors(&[Vector3::new(-1.0, 0.0, 0.0)], &[Vector3::X], None).unwrap();
    assert!((fit.rotation * Vector3::X + Vector3::X).norm() < 1e-15);
    assert!(fit.rssd < 1e-15);
    // Antiparallel pairs among others are fine.
    let r = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::PI);
    let b = [Vector3::X, Vector3::Y, Vector3::new(1.0, 1.0, 1.0)];
    let a = b.map(|v| r * v);
    let fit = align_vectors(&a, &b, None).unwrap();
    assert!(fit.rotation.angle_to(r) < 1e-14);
}

#[test]
fn sensitivity_of_an_orthonormal_triad() {
    let b: [Vector3; 3] = [Vector3::X, Vector3::Y, Vector3::Z];
    let fit = align_vectors(&b, &b, None).unwrap();
    let s = fit.sensitivity.unwrap();
    for i in 0..3 {
        for j in 0..3 {
            let e = if i == j { 0.5 } else { 0.0 };
            assert!((s.get(i, j) - e).abs() < 1e-15, "{s:?}");
        }
    }
}

#[test]
fn rotation_arc_is_accurate_for_nearly_parallel_and_opposite_vectors() {
    let mut rng = Rng(3);
    for _ in 0..500 {
        let f = rng.vector();
        for t in [
            f * 3.0,
            -f,
            f + rng.vector() * 1e-9,
            -f + rng.vector() * 1e-9,
            rng.vector(),
        ] {
            let q = UnitQuaternion::from_rotation_arc(f, t).unwrap();
            let got = q * (f / f.norm());
            assert!(
                (got - t / t.norm()).norm() < 1e-14,
                "{got:?} vs {:?} f {f:?} t {t:?} q {:?}",
                t / t.norm(),
                q.to_wxyz()
            );
        }
    }
    assert!(UnitQuaternion::from_rotation_arc(Vector3::<f64>::ZERO, Vector3::X).is_err());
}

#[test]
fn bad_input_is_an_error() {
    let v: [Vector3; 1] = [Vector3::X];
    assert!(matches!(
        align_vectors::<f64>(&[], &[], None),
        Err(Error::EmptyInput { .. })
    ));
    assert!(matches!(
        align_vectors(&v, &[Vector3::X, Vector3::Y], None),
        Err(Error::WrongLength { .. })
    ));
    assert!(matches!(
        align_vectors(&v, &v, Some(&[-1.0])),
        Err(Error::BadWeight { .. })
    ));
    assert!(matches!(
        align_vectors(&v, &v, Some(&[0.0])),
        Err(Error::ZeroTotalWeight)
    ));
    assert!(matches!(
        align_vectors(&[Vector3::new(f64::NAN, 0.0, 0.0)], &v, None),
        Err(Error::NotFinite { .. })
    ));
    assert!(matches!(
        align_vectors(&[Vector3::<f64>::ZERO], &[Vector3::ZERO], None),
        Err(Error::ZeroNorm { .. })
    ));
}

mod nearest {
    //! The nearest rotation to a noisy matrix against the arbitrary-precision polar factor
    //! (the SVD optimum), for noise from 1e-12 to 1e-1.
    use crate::Rng;
    use crate::reference::{M3, mat_err};
    use rotkit::Matrix3;
    use rotkit::uses::nearest::nearest_rotation;

    #[test]
    fn within_1e_14_of_the_optimum_for_noise_up_to_1e_1() {
        let mut rng = Rng(77);
        for k in [12, 9, 6, 3, 2, 1] {
            let noise = 10f64.powi(-k);
            let mut worst = 0.0f64;
            for _ in 0..40 {
                let r = rng.box_quaternion().to_rotation_matrix().to_rows();
                let mut m = r;
                for row in &mut m {
                    for x in row.iter_mut() {
                        *x += noise * rng.range(-1.0, 1.0);
                    }
                }
                let got = nearest_rotation(Matrix3::from_rows(m)).unwrap().to_rows();
                let exact = M3::from_rows_f64(m).polar();
                worst = worst.max(mat_err(got, &exact, 1.0));
            }
            println!("noise 1e-{k}: largest entry error {worst:.2e}");
            assert!(worst < 1e-14, "noise 1e-{k}: {worst:e}");
        }
    }
}
