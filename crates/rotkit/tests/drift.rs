//! Drift off the invariant: `renormalize` on values that drifted through many unchecked
//! operations, and integrators and `boxplus` that stay unit over 10^6 steps in f32.
//!
//! The bar is 4 eps of the scalar (f32 here, where drift shows first) on `|q|^2 - 1` (the
//! squares summed in f64, exactly), the orthonormality defect of a matrix, and
//! `cos^2 + sin^2 - 1` of a planar rotation. Each 10^6-step loop takes well under a second in
//! the test profile.

mod common;

use common::Rng;
use rotkit::planar::calculus::{integrate, integrate_steps};
use rotkit::uses::motion::{integrate_constant, integrate_magnus};
use rotkit::{
    Displacement2, Matrix3, Rotation2, RotationMatrix, Twist2, UnitQuaternion, Vector3,
    VelocityFrame,
};

const STEPS: usize = 1_000_000;
const EPS32: f64 = f32::EPSILON as f64;

// |q|^2 - 1 of an f32 quaternion, exactly (f32 squares and a sum of four are exact in f64 to
// far below an f32 eps).
fn unit_defect(q: UnitQuaternion<f32>) -> f64 {
    let s: f64 = q.to_wxyz().iter().map(|&c| f64::from(c).powi(2)).sum();
    (s - 1.0).abs()
}

fn unit_defect2(r: Rotation2<f32>) -> f64 {
    (f64::from(r.cos()).powi(2) + f64::from(r.sin()).powi(2) - 1.0).abs()
}

// The orthonormality defect of an f32 matrix, in f64.
fn matrix_defect(r: RotationMatrix<f32>) -> f64 {
    let m = Matrix3::<f64>::from_rows(r.to_rows().map(|row| row.map(f64::from)));
    (m.transpose() * m - Matrix3::IDENTITY).max_abs()
}

fn step_quaternion() -> UnitQuaternion<f32> {
    UnitQuaternion::exp(Vector3::new(1.3e-3_f32, -0.7e-3, 2.1e-3))
}

// 10^6 unchecked products drift far beyond rounding; renormalize brings them back.
#[test]
fn renormalize_brings_back_a_drifted_quaternion() {
    let dq = step_quaternion();
    let mut q = UnitQuaternion::<f32>::identity();
    for _ in 0..STEPS {
        q *= dq;
    }
    let before = unit_defect(q);
    assert!(before > 100.0 * EPS32, "drift {before:e} too small to test");
    let r = q.renormalize();
    assert!(
        unit_defect(r) <= 4.0 * EPS32,
        "{:e}",
        unit_defect(r) / EPS32
    );
    // Only the length changed: the direction is the drifted one, to rounding.
    let n = q
        .to_wxyz()
        .iter()
        .map(|&c| f64::from(c).powi(2))
        .sum::<f64>()
        .sqrt();
    for (a, b) in r.to_wxyz().iter().zip(q.to_wxyz()) {
        assert!((f64::from(*a) - f64::from(b) / n).abs() <= 2.0 * EPS32);
    }
    // Once unit, a no-op.
    assert_eq!(r.renormalize().to_wxyz(), r.to_wxyz());
}

#[test]
fn renormalize_is_a_no_op_on_unit_values_and_fixes_large_drift() {
    let mut rng = Rng(11);
    let mut unchanged = 0;
    for _ in 0..10_000 {
        let q = rng.uniform_quaternion();
        let r = q.renormalize();
        if r.to_wxyz() == q.to_wxyz() {
            unchanged += 1;
        }
        let s: f64 = r.to_wxyz().iter().map(|c| c * c).sum();
        assert!((s - 1.0).abs() <= 4.0 * f64::EPSILON);
        // Idempotent: a renormalised value is left as it is.
        assert_eq!(r.renormalize().to_wxyz(), r.to_wxyz());
    }
    // Values from the checked constructors are within rounding of unit: nearly all unchanged.
    assert!(unchanged >= 9_900, "{unchanged}");
    // Far off (no Newton step would do): the division.
    let q = UnitQuaternion::from_wxyz_unchecked([1.5_f32, 0.3, -0.2, 0.1]).renormalize();
    assert!(unit_defect(q) <= 4.0 * EPS32);
    // Zero and non-finite are no drifted rotations: returned as they are, never NaN from zero.
    let z = UnitQuaternion::from_wxyz_unchecked([0.0_f64; 4]).renormalize();
    assert_eq!(z.to_wxyz(), [0.0; 4]);
}

#[test]
fn renormalize_brings_back_a_drifted_matrix() {
    let step = step_quaternion().to_rotation_matrix();
    let mut r = RotationMatrix::<f32>::identity();
    for _ in 0..STEPS {
        r *= step;
    }
    let before = matrix_defect(r);
    assert!(before > 100.0 * EPS32, "drift {before:e} too small to test");
    let n = r.renormalize();
    assert!(
        matrix_defect(n) <= 4.0 * EPS32,
        "{:e}",
        matrix_defect(n) / EPS32
    );
    assert_eq!(n.renormalize(), n);
    // The nearest rotation: the same as the polar factor computed in f64 from the same matrix.
    let m64 = Matrix3::<f64>::from_rows(r.to_rows().map(|row| row.map(f64::from)));
    let polar = RotationMatrix::from_matrix_nearest(m64).expect("a drifted rotation");
    for (a, b) in n
        .to_rows()
        .iter()
        .flatten()
        .zip(polar.to_rows().iter().flatten())
    {
        assert!((f64::from(*a) - b).abs() <= 2.0 * EPS32, "{a} {b}");
    }
    // Far off: a scaled and sheared matrix goes to its polar factor.
    let far =
        RotationMatrix::from_rows_unchecked([[1.2, 0.3, 0.0], [-0.1, 0.9, 0.2], [0.0, 0.1, 1.1]]);
    let polar = RotationMatrix::from_matrix_nearest(far.matrix()).expect("positive determinant");
    let n = far.renormalize();
    assert!(n.orthonormality_defect() <= 4.0 * f64::EPSILON);
    assert!((n.matrix() - polar.matrix()).max_abs() <= 4.0 * f64::EPSILON);
    // Unit values from the checked constructors are left as they are.
    let mut rng = Rng(5);
    for _ in 0..1000 {
        let r = rng.uniform_quaternion().to_rotation_matrix();
        assert_eq!(r.renormalize().to_rows(), r.to_rows());
    }
}

#[test]
fn renormalize_brings_back_drifted_planar_values() {
    let step = Rotation2::from_angle(1.7e-3_f32);
    let mut r = Rotation2::<f32>::identity();
    let dstep = Displacement2::exp(Twist2::new(0.01_f32, -0.02, 2.3e-3));
    let mut d = Displacement2::<f32>::identity();
    for _ in 0..STEPS {
        r *= step;
        d *= dstep;
    }
    assert!(unit_defect2(r) > 100.0 * EPS32, "{:e}", unit_defect2(r));
    assert!(unit_defect2(d.rotation()) > 100.0 * EPS32);
    let rn = r.renormalize();
    assert!(
        unit_defect2(rn) <= 4.0 * EPS32,
        "{:e}",
        unit_defect2(rn) / EPS32
    );
    assert_eq!(rn.renormalize(), rn);
    let dn = d.renormalize();
    assert!(unit_defect2(dn.rotation()) <= 4.0 * EPS32);
    assert_eq!(dn.translation(), d.translation());
    assert_eq!(dn.renormalize(), dn);
    // Far off, and checked values left alone.
    let far = Rotation2::from_cos_sin_unchecked(0.3_f32, 1.9).renormalize();
    assert!(unit_defect2(far) <= 4.0 * EPS32);
    for k in 0..1000 {
        let r = Rotation2::from_angle(0.0123 * k as f64);
        assert_eq!(r.renormalize(), r);
    }
}

#[test]
fn integrate_constant_stays_unit_over_a_million_f32_steps() {
    // Before the renormalisation, |q|^2 - 1 reached -0.019 here.
    let w = Vector3::new(0.13_f32, -0.07, 0.21);
    for frame in [VelocityFrame::Body, VelocityFrame::Space] {
        let mut q = UnitQuaternion::<f32>::identity();
        let mut worst = 0.0_f64;
        for _ in 0..STEPS {
            q = integrate_constant(q, w, 0.01, frame);
            worst = worst.max(unit_defect(q));
        }
        println!(
            "integrate_constant {frame:?}: worst {:.2} f32 eps",
            worst / EPS32
        );
        assert!(worst <= 4.0 * EPS32, "{frame:?}: {:.2} eps", worst / EPS32);
    }
}

#[test]
fn boxplus_stays_unit_over_a_million_f32_steps() {
    let v = Vector3::new(1.3e-3_f32, -0.7e-3, 2.1e-3);
    let mut q = UnitQuaternion::<f32>::identity();
    let mut worst = 0.0_f64;
    for _ in 0..STEPS {
        q = q.boxplus(v);
        worst = worst.max(unit_defect(q));
    }
    println!("boxplus: worst {:.2} f32 eps", worst / EPS32);
    assert!(worst <= 4.0 * EPS32, "{:.2} eps", worst / EPS32);
}

#[test]
fn integrate_magnus_stays_unit_over_a_million_f32_steps() {
    let times: Vec<f32> = (0..=STEPS).map(|i| i as f32 * 1e-3).collect();
    // A slowly turning rate, so that the commutator term is not zero.
    let rates: Vec<Vector3<f32>> = (0..=STEPS)
        .map(|i| {
            let t = i as f32 * 1e-3;
            Vector3::new(0.3 * (0.01 * t).cos(), 0.3 * (0.01 * t).sin(), 0.5)
        })
        .collect();
    for frame in [VelocityFrame::Body, VelocityFrame::Space] {
        let qs = integrate_magnus(UnitQuaternion::identity(), &times, &rates, frame)
            .expect("valid input");
        let worst = qs.iter().map(|&q| unit_defect(q)).fold(0.0, f64::max);
        println!(
            "integrate_magnus {frame:?}: worst {:.2} f32 eps",
            worst / EPS32
        );
        assert!(worst <= 4.0 * EPS32, "{frame:?}: {:.2} eps", worst / EPS32);
    }
}

#[test]
fn planar_integration_stays_unit_over_a_million_f32_steps() {
    let xi = Twist2::new(0.5_f32, -0.1, 0.37);
    for frame in [VelocityFrame::Body, VelocityFrame::Space] {
        let mut d = Displacement2::<f32>::identity();
        let mut worst = 0.0_f64;
        for _ in 0..STEPS {
            d = integrate(d, xi, 0.01, frame);
            worst = worst.max(unit_defect2(d.rotation()));
        }
        println!(
            "planar integrate {frame:?}: worst {:.2} f32 eps",
            worst / EPS32
        );
        assert!(worst <= 4.0 * EPS32, "{frame:?}: {:.2} eps", worst / EPS32);
        let steps = vec![(0.01_f32, xi); STEPS];
        let end = integrate_steps(Displacement2::identity(), &steps, frame).expect("valid");
        assert!(unit_defect2(end.rotation()) <= 4.0 * EPS32);
    }
}
