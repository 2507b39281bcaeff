//! Interpolation: slerp, nlerp, powers, piecewise slerp and the C2 spline.

mod common;
use common::Rng;

mod reference;
use reference::*;
use rotkit::uses::interpolate::{RotationSpline, Slerp};
use rotkit::{Error, RotationVector, UnitQuaternion, VelocityFrame};

const EPS: f64 = f64::EPSILON;

/// Exact slerp: q0 exp(t log(q0^-1 q1)) after aligning signs.
fn exact_slerp(q0: &Q, q1: &Q, t: f64) -> Q {
    let q1 = if q0.dot(q1).is_negative() {
        q1.neg()
    } else {
        q1.clone()
    };
    let d = q0.conj().mul(&q1);
    let v = d.log().scale(&R::from_f64(t));
    q0.mul(&Q::from_rotation_vector(&v))
}

#[test]
fn slerp_endpoints_are_exact_and_speed_is_constant() {
    let mut rng = Rng(1);
    for _ in 0..500 {
        let (a, b) = (rng.quaternion(), rng.quaternion());
        assert_eq!(a.slerp(b, 0.0).to_wxyz(), a.to_wxyz());
        assert!(a.slerp(b, 1.0) == b);
        let total = a.angle_to(b);
        for k in 0..=10 {
            let t = k as f64 / 10.0;
            let m = a.slerp(b, t);
            assert!((a.angle_to(m) - t * total).abs() < 1e-14, "t {t}");
            assert!((m.angle_to(b) - (1.0 - t) * total).abs() < 1e-14, "t {t}");
        }
        // The short way, even when given the long way round.
        assert!((a.angle_to(a.slerp(b.negated(), 0.5)) - total / 2.0).abs() < 1e-14);
        // Extrapolation stays on the same great circle.
        let e = a.slerp(b, 2.0);
        assert!(e.angle_to(b * a.inverse() * b) < 1e-13);
    }
}

#[test]
fn slerp_is_accurate_on_hard_pairs() {
    let mut rng = Rng(2);
    let mut worst: f64 = 0.0;
    for sep in [
        1e-15,
        1e-12,
        1e-8,
        1e-3,
        1.0,
        3.0,
        std::f64::consts::PI - 1e-6,
        std::f64::consts::PI - 1e-12,
    ] {
        for _ in 0..20 {
            let a = rng.quaternion();
            let b = a * UnitQuaternion::from_axis_angle(rng.unit(), sep);
            let (qa, qb) = (
                Q::from_wxyz_f64(a.to_wxyz()).normalized(),
                Q::from_wxyz_f64(b.to_wxyz()).normalized(),
            );
            for t in [0.1, 0.25, 0.5, 0.75, 0.9, 1.5, -0.5] {
                let err = quat_err(a.slerp(b, t).to_wxyz(), &exact_slerp(&qa, &qb, t), EPS);
                worst = worst.max(err);
                assert!(err <= 4.0, "separation {sep}, t {t}: {err} eps");
            }
        }
    }
    println!("slerp worst {worst:.2} eps");
}

#[test]
fn nlerp_and_powers() {
    let mut rng = Rng(3);
    for _ in 0..200 {
        let (a, b) = (rng.quaternion(), rng.quaternion());
        assert!(a.nlerp(b, 0.5).angle_to(a.slerp(b, 0.5)) < 1e-14);
        assert!(a.nlerp(b, 0.0).angle_to(a) < 1e-15 && a.nlerp(b, 1.0).angle_to(b) < 1e-15);
        let q = rng.quaternion();
        assert!(q.powf(0.0).angle() == 0.0);
        assert!(q.powf(1.0).angle_to(q) < 1e-15);
        assert!(q.powf(0.5).powf(2.0).angle_to(q) < 1e-14);
        assert!((q.powf(0.3).angle() - 0.3 * q.angle()).abs() < 1e-14);
    }
}

#[test]
fn bad_keyframes_are_errors() {
    let q = UnitQuaternion::<f64>::identity();
    assert_eq!(
        RotationSpline::new(&[0.0], &[q]).unwrap_err(),
        Error::TooFewKeyframes { got: 1 }
    );
    assert!(matches!(
        RotationSpline::new(&[0.0, 1.0, 1.0], &[q, q, q]),
        Err(Error::UnsortedKeyframes { index: 2, .. })
    ));
    assert!(matches!(
        Slerp::new(&[0.0, 2.0, 1.0], &[q, q, q]),
        Err(Error::UnsortedKeyframes { index: 2, .. })
    ));
    assert!(matches!(
        Slerp::new(&[0.0, f64::NAN], &[q, q]),
        Err(Error::NotFinite { .. })
    ));
    assert!(matches!(
        RotationSpline::new(&[0.0, 1.0], &[q]),
        Err(Error::WrongLength { .. })
    ));
    let e = RotationSpline::new(&[0.0, 2.0, 1.0], &[q, q, q]).unwrap_err();
    assert!(
        e.to_string().contains("keyframe 2 has time 1, not after 2"),
        "{e}"
    );
}

fn random_keyframes(rng: &mut Rng, n: usize) -> (Vec<f64>, Vec<UnitQuaternion>) {
    let mut t = 0.0;
    let mut times = Vec::new();
    let mut rots = Vec::new();
    let mut q = rng.quaternion();
    for _ in 0..n {
        times.push(t);
        rots.push(q);
        t += rng.range(0.3, 1.5);
        q *= UnitQuaternion::from_axis_angle(rng.unit(), rng.range(0.1, 1.5));
    }
    (times, rots)
}

#[test]
fn spline_interpolates_and_is_c2_across_knots() {
    let mut rng = Rng(4);
    for _ in 0..10 {
        let (times, rots) = random_keyframes(&mut rng, 8);
        let s = RotationSpline::new(&times, &rots).unwrap();
        for (t, q) in times.iter().zip(&rots) {
            assert!(
                s.rotation(*t).angle_to(*q) < 1e-13,
                "passes through the keyframes"
            );
        }
        let h = 1e-7;
        for &t in &times[1..times.len() - 1] {
            for frame in [VelocityFrame::Body, VelocityFrame::Space] {
                let (wl, wr) = (
                    s.angular_velocity(t - h, frame),
                    s.angular_velocity(t + h, frame),
                );
                let (al, ar) = (
                    s.angular_acceleration(t - h, frame),
                    s.angular_acceleration(t + h, frame),
                );
                assert!((wl - wr).norm() < 1e-5, "rate jumps at {t}: {wl:?} {wr:?}");
                assert!(
                    (al - ar).norm() < 1e-4,
                    "acceleration jumps at {t}: {al:?} {ar:?}"
                );
            }
        }
        // Natural ends.
        assert!(s.angular_acceleration(times[0], VelocityFrame::Body).norm() < 1e-9);
        assert!(
            s.angular_acceleration(*times.last().unwrap(), VelocityFrame::Body)
                .norm()
                < 1e-9
        );
        // The analytic rate and acceleration are the derivatives of the curve.
        for _ in 0..20 {
            let t = rng.range(times[0], *times.last().unwrap());
            let d = 1e-5;
            let (qm, qp) = (s.rotation(t - d), s.rotation(t + d));
            let w_num = RotationVector::from_quaternion(qp * qm.inverse()).vector() / (2.0 * d);
            let w = s.angular_velocity(t, VelocityFrame::Space);
            assert!(
                (w - w_num).norm() < 1e-7 * (1.0 + w.norm()),
                "{w:?} vs {w_num:?}"
            );
            let a_num = (s.angular_velocity(t + d, VelocityFrame::Space)
                - s.angular_velocity(t - d, VelocityFrame::Space))
                / (2.0 * d);
            let a = s.angular_acceleration(t, VelocityFrame::Space);
            assert!(
                (a - a_num).norm() < 1e-6 * (1.0 + a.norm()),
                "{a:?} vs {a_num:?}"
            );
        }
    }
}

#[test]
fn two_keyframe_spline_is_slerp_and_extends_at_constant_rate() {
    let mut rng = Rng(5);
    for _ in 0..50 {
        let (a, b) = (rng.quaternion(), rng.quaternion());
        let s = RotationSpline::new(&[1.0, 3.0], &[a, b]).unwrap();
        for k in 0..=8 {
            let u = k as f64 / 8.0;
            assert!(s.rotation(1.0 + 2.0 * u).angle_to(a.slerp(b, u)) < 1e-14);
        }
        let w = s.angular_velocity(0.0, VelocityFrame::Space);
        assert!((w - s.angular_velocity(2.0, VelocityFrame::Space)).norm() < 1e-14);
        assert!(s.rotation(5.0).angle_to(a.slerp(b, 2.0)) < 1e-13);
    }
}

#[test]
fn piecewise_slerp_is_continuous_with_constant_segment_rates() {
    let mut rng = Rng(6);
    let (times, rots) = random_keyframes(&mut rng, 6);
    let s = Slerp::new(&times, &rots).unwrap();
    for (t, q) in times.iter().zip(&rots) {
        assert!(s.rotation(*t).angle_to(*q) < 1e-14);
        assert!(s.rotation(*t - 1e-9).angle_to(*q) < 1e-8);
    }
    for w in times.windows(2) {
        let (a, b) = (w[0] + 0.1 * (w[1] - w[0]), w[0] + 0.9 * (w[1] - w[0]));
        let (wa, wb) = (
            s.angular_velocity(a, VelocityFrame::Space),
            s.angular_velocity(b, VelocityFrame::Space),
        );
        assert!((wa - wb).norm() < 1e-13);
    }
}
