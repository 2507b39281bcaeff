//! Exponential coordinates: Jacobians and their coefficients against the arbitrary-precision
//! reference and against finite differences.

mod reference;
use reference::*;
use rotkit::uses::calculus::{
    coef_a, coef_b, coef_g, left_jacobian, left_jacobian_inverse, right_jacobian,
    right_jacobian_inverse,
};
use rotkit::{Matrix3, UnitQuaternion, Vector3};
use std::f64::consts::PI;

const EPS: f64 = f64::EPSILON;

fn exact_a(t: &R) -> R {
    (R::one() - t.cos()) / t.sq()
}
fn exact_b(t: &R) -> R {
    (t - &t.sin()) / (t.sq() * t)
}
fn exact_g(t: &R) -> R {
    let h = t / 2.0;
    (R::one() - &h * &(h.cos() / h.sin())) / t.sq()
}

fn angles() -> Vec<f64> {
    let mut t = vec![
        PI,
        1.0,
        2.0,
        2.5,
        2.4999999999999996,
        0.999_999_999_999_999_9,
        3.0,
    ];
    for k in 0..=17 {
        t.push(10f64.powi(-k));
        t.push(PI - 10f64.powi(-k));
        t.push(2.5 * (1.0 + 10f64.powi(-k)));
    }
    let mut x = 0.123_456_789_f64;
    for _ in 0..300 {
        x = (x * 9301.0 + 0.49297).fract();
        t.push(x * PI);
    }
    t.retain(|&t| t > 0.0 && t <= PI);
    t
}

#[test]
fn coefficients_are_within_4_eps() {
    let mut worst = [0.0f64; 3];
    for t in angles() {
        let tr = R::from_f64(t);
        for (k, (got, exact)) in [
            (coef_a(t), exact_a(&tr)),
            (coef_b(t), exact_b(&tr)),
            (coef_g(t), exact_g(&tr)),
        ]
        .into_iter()
        .enumerate()
        {
            let e = scalar_rel_err(got, &exact, EPS);
            worst[k] = worst[k].max(e);
            assert!(e <= 4.0, "coefficient {k} at t = {t:e}: {e} eps");
        }
    }
    println!(
        "worst relative error (eps): a {:.2}, b {:.2}, g {:.2}",
        worst[0], worst[1], worst[2]
    );
}

/// The exact J_r(v) = I - a V + b V^2 and J_r^-1 = I + V/2 + g V^2.
fn exact_jacobians(v: [f64; 3]) -> (M3, M3) {
    let vr = V3::from_f64(v);
    let t = vr.norm();
    let h = M3::hat(&vr);
    let h2 = h.mul(&h);
    let jr = M3::identity()
        .sub(&h.scale(&exact_a(&t)))
        .add(&h2.scale(&exact_b(&t)));
    let ji = M3::identity()
        .add(&h.scale(&R::from_f64(0.5)))
        .add(&h2.scale(&exact_g(&t)));
    (jr, ji)
}

#[test]
fn jacobians_are_within_4_eps() {
    let axes: [[f64; 3]; 5] = [
        [1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.6, 0.8, 0.0],
        [0.48, 0.6, 0.64],
        [1.0, 1e-9, -1e-9],
    ];
    let mut worst = [0.0f64; 4];
    for t in angles() {
        for n in axes {
            let nn = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            let v = [n[0] / nn * t, n[1] / nn * t, n[2] / nn * t];
            let (jr, ji) = exact_jacobians(v);
            let (jl, jli) = exact_jacobians([-v[0], -v[1], -v[2]]);
            let vv = Vector3::from_array(v);
            for (k, (got, exact)) in [
                (right_jacobian(vv), &jr),
                (right_jacobian_inverse(vv), &ji),
                (left_jacobian(vv), &jl),
                (left_jacobian_inverse(vv), &jli),
            ]
            .into_iter()
            .enumerate()
            {
                let e = mat_err(got.to_rows(), exact, EPS);
                worst[k] = worst[k].max(e);
                assert!(e <= 4.0, "Jacobian {k} at v = {v:?}: {e} eps");
            }
        }
    }
    println!(
        "worst element error (eps): J_r {:.2}, J_r^-1 {:.2}, J_l {:.2}, J_l^-1 {:.2}",
        worst[0], worst[1], worst[2], worst[3]
    );
}

#[test]
fn jacobians_match_finite_differences_and_identities() {
    let mut x = 0.3f64;
    for _ in 0..200 {
        let mut r = || {
            x = (x * 9301.0 + 0.49297).fract();
            2.0 * x - 1.0
        };
        let v = Vector3::new(r(), r(), r()) * 1.5;
        let q = UnitQuaternion::exp(v);
        let h = 1e-6;
        let jr = right_jacobian(v);
        let jl = left_jacobian(v);
        for (i, e) in [Vector3::X, Vector3::Y, Vector3::Z].into_iter().enumerate() {
            // exp(v + h e) = exp(v) exp(J_r h e) = exp(J_l h e) exp(v), central differences.
            let (qp, qm) = (
                UnitQuaternion::exp(v + e * h),
                UnitQuaternion::exp(v - e * h),
            );
            let right = (qm.inverse() * qp).log() / (2.0 * h);
            let left = (qp * qm.inverse()).log() / (2.0 * h);
            assert!(
                (right - jr.col(i)).norm() < 1e-8,
                "{right:?} vs {:?}",
                jr.col(i)
            );
            assert!((left - jl.col(i)).norm() < 1e-8);
        }
        // J_l = R J_r, and the inverses invert.
        let d = jl - q.to_rotation_matrix().matrix() * jr;
        assert!(d.max_abs() < 1e-15);
        let close_to_identity = |m: Matrix3| (m - Matrix3::IDENTITY).max_abs() < 1e-14;
        assert!(close_to_identity(right_jacobian_inverse(v) * jr));
        assert!(close_to_identity(left_jacobian_inverse(v) * jl));
    }
}

#[test]
fn boxplus_boxminus_and_adjoint() {
    let a = UnitQuaternion::from_wxyz([0.2, -0.5, 0.7, 0.1]).unwrap();
    let b = UnitQuaternion::from_wxyz([-0.6, 0.1, 0.3, 0.7]).unwrap();
    let d = b.boxminus(a);
    assert!(a.boxplus(d).angle_to(b) < 1e-15);
    assert!(d.norm() <= PI);
    let v = Vector3::new(0.3, -0.1, 0.2);
    let lhs = a * UnitQuaternion::exp(v);
    let rhs = UnitQuaternion::exp(a.adjoint() * v) * a;
    assert!(lhs.angle_to(rhs) < 1e-15);
}
