//! Interpolation: slerp, nlerp, powers, piecewise slerp and the C2 spline.

mod common;
use common::Rng;

mod reference;
use reference::*;
use rotkit::uses::interpolate::{RotationSpline, Slerp, SplineEnds};
use rotkit::{Error, RotationVector, UnitQuaternion, UnitVector3, Vector3, VelocityFrame};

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
        // C2 to 1e-12 relative (this once allowed jumps of 1e-5).
        assert_c2(&s, &rots, 1e-12);
        // Natural ends, relative to the end rate over the end step.
        for (t, h) in [
            (times[0], times[1] - times[0]),
            (times[7], times[7] - times[6]),
        ] {
            let a = s.angular_acceleration(t, VelocityFrame::Body).norm();
            let w = s.angular_velocity(t, VelocityFrame::Body).norm();
            assert!(a <= 1e-12 * w / h, "end {t}: {a:e}");
        }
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

// ---- issue 10: signs, huge parameters, and the spline's defects ----

/// The float just below `t` (f64::next_down needs Rust 1.86).
fn below(t: f64) -> f64 {
    if t > 0.0 {
        f64::from_bits(t.to_bits() - 1)
    } else if t < 0.0 {
        f64::from_bits(t.to_bits() + 1)
    } else {
        -f64::from_bits(1)
    }
}

fn finite_unit(q: UnitQuaternion) -> bool {
    let w = q.to_wxyz();
    // A product of unit quaternions is unit to a few eps.
    w.iter().all(|x| x.is_finite())
        && (w.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() <= 8.0 * EPS
}

/// A rotation with w < 0 (the generator's `quaternion` always gives w >= 0).
fn negative_w(rng: &mut Rng) -> UnitQuaternion {
    let q = rng.uniform_quaternion();
    if q.w() < 0.0 { q } else { q.negated() }
}

#[test]
fn powf_nlerp_slerp_with_negative_w_match_the_reference() {
    let mut rng = Rng(11);
    let mut worst = [0.0f64; 3];
    for _ in 0..300 {
        let (a, b) = (negative_w(&mut rng), negative_w(&mut rng));
        assert!(a.w() < 0.0 && b.w() < 0.0);
        let (qa, qb) = (
            Q::from_wxyz_f64(a.to_wxyz()).normalized(),
            Q::from_wxyz_f64(b.to_wxyz()).normalized(),
        );
        for t in [0.3, 0.5, 0.9, 1.7, -0.4] {
            // q^t = exp(t log q), log with the canonical sign (the angle in [0, pi]).
            let p = Q::from_rotation_vector(&qa.log().scale(&R::from_f64(t)));
            let e_pow = quat_err(a.powf(t).to_wxyz(), &p, EPS);
            // nlerp: normalise((1 - t) a + t b) with b's sign aligned to a.
            let qb_al = if qa.dot(&qb).is_negative() {
                qb.neg()
            } else {
                qb.clone()
            };
            let (s, tt) = (R::from_f64(1.0 - t), R::from_f64(t));
            let wa = qa.wxyz();
            let wb = qb_al.wxyz();
            let lin = Q::new(
                wa[0] * &s + wb[0] * &tt,
                V3([0, 1, 2].map(|i| wa[i + 1] * &s + wb[i + 1] * &tt)),
            )
            .normalized();
            let e_nlerp = quat_err(a.nlerp(b, t).to_wxyz(), &lin, EPS);
            let e_slerp = quat_err(a.slerp(b, t).to_wxyz(), &exact_slerp(&qa, &qb, t), EPS);
            worst = [
                worst[0].max(e_pow),
                worst[1].max(e_nlerp),
                worst[2].max(e_slerp),
            ];
            assert!(
                e_pow <= 4.0 && e_nlerp <= 4.0 && e_slerp <= 4.0,
                "t {t}: {e_pow} {e_nlerp} {e_slerp}"
            );
        }
        // The power of q and of -q is the same rotation, the angle in [0, pi] taken.
        assert!(a.powf(0.5).angle_to(a.negated().powf(0.5)) <= 2.0 * EPS);
        assert!((a.powf(0.5).angle() - a.angle() / 2.0).abs() <= 4.0 * EPS);
    }
    println!(
        "w < 0: powf {:.2}, nlerp {:.2}, slerp {:.2} eps",
        worst[0], worst[1], worst[2]
    );
}

#[test]
fn slerp_powf_nlerp_stay_finite_for_huge_parameters() {
    // Before: t x angle overflowed to inf and exp gave NaN.
    let mut rng = Rng(12);
    for _ in 0..100 {
        let (a, b) = (rng.uniform_quaternion(), rng.uniform_quaternion());
        for t in [1e300, 1e308, -1e308, f64::MAX, -f64::MAX, 1.7e308] {
            assert!(finite_unit(a.slerp(b, t)), "slerp {t}");
            assert!(finite_unit(a.powf(t)), "powf {t}");
            assert!(finite_unit(a.nlerp(b, t)), "nlerp {t}");
            // q^t keeps the axis of q.
            let (v, p) = (a.canonical().vector(), a.powf(t).vector());
            assert!(
                v.cross(p).norm() <= 8.0 * EPS * v.norm() * p.norm().max(EPS),
                "axis {t}"
            );
        }
        // nlerp far out tends to the direction of b - a.
        let far = a.nlerp(b, 1e300).to_wxyz();
        let bb = if a.dot(b) < 0.0 { b.negated() } else { b };
        let dir = UnitQuaternion::new_normalize(
            bb.w() - a.w(),
            bb.x() - a.x(),
            bb.y() - a.y(),
            bb.z() - a.z(),
        )
        .unwrap()
        .to_wxyz();
        assert!(
            (0..4).all(|i| (far[i] - dir[i]).abs() < 1e-12),
            "{far:?} {dir:?}"
        );
    }
    // f32: the same.
    let q = UnitQuaternion::<f32>::from_axis_angle(UnitVector3::new(1.0, 2.0, 3.0).unwrap(), 3.0);
    let w = q.powf(f32::MAX).to_wxyz();
    assert!(w.iter().all(|x| x.is_finite()));
    let w = q.slerp(UnitQuaternion::identity(), -f32::MAX).to_wxyz();
    assert!(w.iter().all(|x| x.is_finite()));
}

#[test]
fn slerp_curve_over_the_whole_float_range() {
    // Before: the span 2e308 overflowed and rotation(0) was the first keyframe.
    let a = UnitQuaternion::from_axis_angle(UnitVector3::new(1.0, -2.0, 0.5).unwrap(), 0.3);
    let b = a * UnitQuaternion::from_axis_angle(UnitVector3::new(0.0, 1.0, 1.0).unwrap(), 1.2);
    let s = Slerp::new(&[-1e308, 1e308], &[a, b]).unwrap();
    let (qa, qb) = (Q::from_wxyz_f64(a.to_wxyz()), Q::from_wxyz_f64(b.to_wxyz()));
    let e = quat_err(s.rotation(0.0).to_wxyz(), &exact_slerp(&qa, &qb, 0.5), EPS);
    assert!(e <= 4.0, "midpoint {e} eps");
    let e = quat_err(
        s.rotation(5e307).to_wxyz(),
        &exact_slerp(&qa, &qb, 0.75),
        EPS,
    );
    assert!(e <= 4.0, "three quarters {e} eps");
    for t in [-1e308, -5e307, 1.0, 1e308, f64::MAX, -f64::MAX, -1.5e308] {
        assert!(finite_unit(s.rotation(t)), "{t}");
        let w = s.angular_velocity(t, VelocityFrame::Space);
        assert!(
            (w.norm() - 0.6e-308).abs() <= 1e-15 * 0.6e-308,
            "{t}: {w:?}"
        );
    }
    // A step too short for the turn: the rate is not a float, an error instead of inf.
    let e = Slerp::new(&[0.0, 1e-310], &[a, b]).unwrap_err();
    assert!(matches!(e, Error::TooLarge { .. }), "{e}");
    // Far beyond the ends of a short segment: elapsed / step overflows.
    let s = Slerp::new(&[0.0, 1e-300], &[a, b]).unwrap();
    assert!(finite_unit(s.rotation(1e300)) && finite_unit(s.rotation(-f64::MAX)));
}

/// The angular rate and acceleration jumps at knot `t`. The left limits are extrapolated
/// linearly from the two floats below `t` (so the curve's motion over one ulp of time, large
/// next to a short segment, is not counted as a jump).
fn jumps(s: &RotationSpline, t: f64) -> (f64, f64, f64, f64) {
    let f = VelocityFrame::Body;
    let (b1, b2) = (below(t), below(below(t)));
    let x = (t - b1) / (b1 - b2);
    let left = |g: &dyn Fn(f64) -> Vector3| g(b1) + (g(b1) - g(b2)) * x;
    let wl = left(&|u| s.angular_velocity(u, f));
    let al = left(&|u| s.angular_acceleration(u, f));
    let (wr, ar) = (s.angular_velocity(t, f), s.angular_acceleration(t, f));
    (
        (wl - wr).norm(),
        wl.norm().max(wr.norm()),
        (al - ar).norm(),
        al.norm().max(ar.norm()),
    )
}

/// The largest angular rate and acceleration on segment `k`, sampled, and the segment's turn
/// (the rate times the step: the size of the rotation vector the curve is built from).
fn segment_size(s: &RotationSpline, k: usize) -> (f64, f64, f64) {
    let (t0, t1) = (s.times()[k], s.times()[k + 1]);
    let (mut w, mut a): (f64, f64) = (0.0, 0.0);
    for j in 0..=16 {
        let t = t0 + (t1 - t0) * j as f64 / 16.0;
        w = w.max(s.angular_velocity(t, VelocityFrame::Body).norm());
        a = a.max(s.angular_acceleration(t, VelocityFrame::Body).norm());
    }
    (w, a, w * (t1 - t0))
}

/// Asserts C2 at every interior knot and returns the worst relative jump: relative to the
/// curve's size on the two segments that meet there, its largest rate `w` and acceleration,
/// at least the sizes of the acceleration's terms, `w / dt` and `w^2` (a fast spin's body
/// acceleration is a small difference of the two terms of `J_r v'' + (d/dt J_r) v'`).
fn assert_c2(s: &RotationSpline, rots: &[UnitQuaternion], rel: f64) -> f64 {
    let times = s.times();
    let mut worst: f64 = 0.0;
    for k in 1..times.len() - 1 {
        let t = times[k];
        let (dw, _, da, a) = jumps(s, t);
        let (h0, h1) = (t - times[k - 1], times[k + 1] - t);
        let (d0, d1) = (rots[k - 1].angle_to(rots[k]), rots[k].angle_to(rots[k + 1]));
        let (w0, a0, _) = segment_size(s, k - 1);
        let (w1, a1, _) = segment_size(s, k);
        let w_scale = w0.max(w1).max(d0 / h0).max(d1 / h1).max(1e-300);
        let a_scale = a0
            .max(a1)
            .max(w0 / h0)
            .max(w1 / h1)
            .max(w0 * w0)
            .max(w1 * w1)
            .max(1e-300);
        let (rw, ra) = (dw / w_scale, da / a_scale);
        worst = worst.max(rw).max(ra);
        assert!(
            rw <= rel && ra <= rel,
            "knot {k} at {t}: rate jump {rw:.2e}, acceleration jump {ra:.2e} (steps {h0:e}, {h1:e}, turns {d0}, {d1}, |a| {a:e}, scale {a_scale:e})"
        );
    }
    worst
}

fn keyframes_with(rng: &mut Rng, steps: &[f64], angles: &[f64]) -> (Vec<f64>, Vec<UnitQuaternion>) {
    let mut times = vec![0.0];
    let mut rots = vec![rng.uniform_quaternion()];
    for (&h, &a) in steps.iter().zip(angles) {
        times.push(times.last().unwrap() + h);
        rots.push(*rots.last().unwrap() * UnitQuaternion::from_axis_angle(rng.unit(), a));
    }
    (times, rots)
}

#[test]
fn spline_uneven_spacing_has_no_nan() {
    // Before: NaN at t = 0.5 for times 0, 1, 900.
    let keys = [
        UnitQuaternion::from_wxyz([1.0, 0.0, 0.0, 0.0]).unwrap(),
        UnitQuaternion::from_wxyz([0.9, 0.1, 0.0, 0.0]).unwrap(),
        UnitQuaternion::from_wxyz([0.8, 0.2, 0.1, 0.0]).unwrap(),
    ];
    for ends in [SplineEnds::Natural, SplineEnds::Scipy] {
        let s = RotationSpline::with_ends(&[0.0, 1.0, 900.0], &keys, ends).unwrap();
        for t in [0.5, 1.0, 2.0, 450.0, 899.0, 900.0, 1e4] {
            assert!(finite_unit(s.rotation(t)), "{t}");
            assert!(finite3(s.angular_acceleration(t, VelocityFrame::Body)));
        }
        assert_c2(&s, &keys, 1e-12);
    }
    // Random keyframes at 0, 1, 1 + g (before: NaN in 28% of sets at g = 10, all at 1000).
    let mut rng = Rng(13);
    for g in [10.0, 1e3, 1e4, 1e6] {
        for _ in 0..20 {
            let (times, rots) = (
                vec![0.0, 1.0, 1.0 + g],
                vec![
                    rng.uniform_quaternion(),
                    rng.uniform_quaternion(),
                    rng.uniform_quaternion(),
                ],
            );
            for ends in [SplineEnds::Natural, SplineEnds::Scipy] {
                let s = RotationSpline::with_ends(&times, &rots, ends).unwrap();
                for k in 0..=20 {
                    let t = (1.0 + g) * k as f64 / 20.0;
                    assert!(finite_unit(s.rotation(t)), "g {g}, t {t}");
                }
                for (t, q) in times.iter().zip(&rots) {
                    assert!(s.rotation(*t).angle_to(*q) <= 4.0 * EPS);
                }
                assert_c2(&s, &rots, 1e-12);
            }
        }
    }
}

fn finite3(v: Vector3) -> bool {
    v.x.is_finite() && v.y.is_finite() && v.z.is_finite()
}

#[test]
fn spline_keyframes_1e300_apart() {
    // Before: NaN. A slow turn sampled 1e-300 apart is an ordinary curve ...
    let z = UnitVector3::new(0.2, 0.3, 1.0).unwrap();
    let times: Vec<f64> = (0..5).map(|k| k as f64 * 1e-300).collect();
    // About 1 rad/s, the rate varying by 1% a step: accelerations near 1e298.
    let angles = [0.0, 1e-300, 2.01e-300, 3e-300, 4.02e-300];
    let rots: Vec<UnitQuaternion> = angles
        .iter()
        .map(|&a| UnitQuaternion::from_axis_angle(z, a))
        .collect();
    let s = RotationSpline::new(&times, &rots).unwrap();
    for t in [0.5e-300, 2.5e-300, 3.9e-300, 1e-299] {
        assert!(finite_unit(s.rotation(t)));
        let (w, a) = (
            s.angular_velocity(t, VelocityFrame::Body),
            s.angular_acceleration(t, VelocityFrame::Body),
        );
        assert!(finite3(w) && finite3(a) && w.norm() < 10.0, "{w:?} {a:?}");
    }
    // ... with the same shape as at unit spacing (rates in units of 1e-300).
    let unit: Vec<f64> = (0..5).map(|k| k as f64).collect();
    let rots1: Vec<UnitQuaternion> = angles
        .iter()
        .map(|&a| UnitQuaternion::from_axis_angle(z, a * 1e300))
        .collect();
    let s1 = RotationSpline::new(&unit, &rots1).unwrap();
    let (w, w1) = (
        s.angular_velocity(2.5e-300, VelocityFrame::Body),
        s1.angular_velocity(2.5, VelocityFrame::Body),
    );
    assert!((w - w1).norm() <= 1e-14 * w1.norm(), "{w:?} {w1:?}");
    // A turn of 1 rad in 1e-300 has an acceleration near 1e600: an error, not NaN or inf.
    let q = UnitQuaternion::from_axis_angle(z, 1.0);
    let e = RotationSpline::new(&times[..3], &[rots[0], q, rots[0]]).unwrap_err();
    assert!(matches!(e, Error::TooLarge { .. }), "{e}");
    // Two keyframes 1e-300 apart are slerp, whose rate 1e300 is a float.
    let s = RotationSpline::new(&times[..2], &[rots[0], q]).unwrap();
    assert!((s.angular_velocity(0.5e-300, VelocityFrame::Body).norm() - 1e300).abs() < 1e286);
    assert!(s.angular_acceleration(0.5e-300, VelocityFrame::Body).norm() == 0.0);
}

#[test]
fn spline_is_invariant_under_a_change_of_time_unit() {
    // Dyadic times and queries, so that times 1e6 and 1e-6 (and powers of two) are exact:
    // the curve, not the rounding of its input, is compared.
    let base = [0.0, 0.3125, 2.3125, 2.375, 3.375, 4.375, 11.375];
    let mut rng = Rng(14);
    let mut worst: f64 = 0.0;
    for _ in 0..20 {
        let rots: Vec<UnitQuaternion> = {
            let mut q = rng.uniform_quaternion();
            (0..base.len())
                .map(|_| {
                    q *= UnitQuaternion::from_axis_angle(rng.unit(), rng.range(0.1, 2.5));
                    q
                })
                .collect()
        };
        for ends in [SplineEnds::Natural, SplineEnds::Scipy] {
            let s = RotationSpline::with_ends(&base, &rots, ends).unwrap();
            let big: Vec<f64> = base.iter().map(|t| t * 1e6).collect();
            let sb = RotationSpline::with_ends(&big, &rots, ends).unwrap();
            // 1e-6 as the unit, from the 1e6 times (exactly the base times again).
            let small: Vec<f64> = big.iter().map(|t| t * 1e-6).collect();
            assert_eq!(small, base);
            // The curve is evaluated from rotation vectors as large as its turn on a segment:
            // rounding is a few eps of that.
            let turn = (0..base.len() - 1)
                .map(|k| segment_size(&s, k).2)
                .fold(1.0, f64::max);
            let tol = 4.0 * EPS * turn;
            for (c, sc) in [
                (1e6, &sb),
                (
                    2f64.powi(-100),
                    &RotationSpline::with_ends(&base.map(|t| t * 2f64.powi(-100)), &rots, ends)
                        .unwrap(),
                ),
                (
                    2f64.powi(900),
                    &RotationSpline::with_ends(&base.map(|t| t * 2f64.powi(900)), &rots, ends)
                        .unwrap(),
                ),
            ] {
                for j in 0..=12 * 32 {
                    let t = j as f64 / 32.0;
                    let d = s.rotation(t).angle_to(sc.rotation(t * c));
                    worst = worst.max(d / (EPS * turn));
                    assert!(d <= tol, "unit {c}, t {t}: {d:e}, turn {turn}");
                }
            }
            for j in 0..=12 * 32 {
                let t = j as f64 / 32.0 * 1e6;
                let d = sb.rotation(t).angle_to(s.rotation(t * 1e-6));
                assert!(d <= tol, "unit 1e-6, t {t}: {d:e}");
            }
            // 1e-300 as the unit would need accelerations near 1e600: an error, not NaN.
            let tiny: Vec<f64> = base.iter().map(|t| t * 1e-300).collect();
            let e = RotationSpline::with_ends(&tiny, &rots, ends).unwrap_err();
            assert!(matches!(e, Error::TooLarge { .. }), "{e}");
        }
    }
    println!("time unit change: worst {worst:.2} eps x turn");
}

#[test]
fn spline_hits_its_keyframes_after_long_gaps() {
    // Before: the last keyframe missed by 1.1e-8 rad at T = 1e8, 1.1e-2 at 1e14.
    let x = UnitVector3::x_axis();
    let keys = [
        UnitQuaternion::identity(),
        UnitQuaternion::from_axis_angle(x, 1.0),
        UnitQuaternion::from_axis_angle(x, 1.0),
    ];
    for big in [1e8, 1e14, 1e200] {
        for ends in [SplineEnds::Natural, SplineEnds::Scipy] {
            let s = RotationSpline::with_ends(&[0.0, 1.0, big], &keys, ends).unwrap();
            for (t, q) in [0.0, 1.0, big].iter().zip(&keys) {
                let e = quat_err(
                    s.rotation(*t).to_wxyz(),
                    &Q::from_wxyz_f64(q.to_wxyz()),
                    EPS,
                );
                assert!(e <= 4.0, "T {big}, t {t}: {e} eps");
            }
            // Approaching the last keyframe continuously: one ulp of time before it the curve
            // is the rate times that ulp away.
            let w = s.angular_velocity(big, VelocityFrame::Body).norm();
            let a = s.angular_acceleration(big, VelocityFrame::Body).norm();
            let (d, u) = (s.rotation(below(big)).angle_to(keys[2]), big - below(big));
            assert!(d <= 2.0 * (w * u + a * u * u) + 4.0 * EPS, "T {big}: {d:e}");
        }
    }
}

#[test]
fn spline_is_c2_to_1e12_from_tiny_steps_to_near_pi_and_uneven_times() {
    // Before: 50 fixed-point passes stopped short (steps 2.04, 2.58 rad: end acceleration
    // 1.1e-3, a jump of 8e-6 at the middle knot).
    let mut rng = Rng(15);
    let x = UnitVector3::x_axis();
    let y = UnitVector3::y_axis();
    let q0 = UnitQuaternion::identity();
    let q1 = UnitQuaternion::from_axis_angle(x, 2.04);
    let q2 = q1 * UnitQuaternion::from_axis_angle(y, 2.58);
    let s = RotationSpline::new(&[0.0, 1.0, 2.0], &[q0, q1, q2]).unwrap();
    assert_c2(&s, &[q0, q1, q2], 1e-12);
    for t in [0.0, 2.0] {
        let a = s.angular_acceleration(t, VelocityFrame::Body).norm();
        assert!(a <= 1e-12 * 2.58, "natural end at {t}: {a:e}");
    }
    let pi = std::f64::consts::PI;
    let mut worst: f64 = 0.0;
    for angle_range in [
        (1e-8, 1e-7),
        (1e-3, 0.1),
        (0.5, 2.0),
        (2.0, 2.9),
        (2.9, pi - 1e-3),
    ] {
        for _ in 0..10 {
            let n = 7;
            let steps: Vec<f64> = (0..n - 1)
                .map(|_| 10f64.powf(rng.range(-3.0, 3.0)))
                .collect();
            let angles: Vec<f64> = (0..n - 1)
                .map(|_| rng.range(angle_range.0, angle_range.1))
                .collect();
            let (times, rots) = keyframes_with(&mut rng, &steps, &angles);
            for ends in [SplineEnds::Natural, SplineEnds::Scipy] {
                let s = RotationSpline::with_ends(&times, &rots, ends).unwrap();
                worst = worst.max(assert_c2(&s, &rots, 1e-12));
                for (t, q) in times.iter().zip(&rots) {
                    assert!(s.rotation(*t).angle_to(*q) <= 4.0 * EPS);
                }
                if ends == SplineEnds::Natural {
                    for (k, t) in [(0, times[0]), (n - 2, times[n - 1])] {
                        let a = s.angular_acceleration(t, VelocityFrame::Body).norm();
                        let w = s.angular_velocity(t, VelocityFrame::Body).norm();
                        let h = times[k + 1] - times[k];
                        // The acceleration's own scale is w/h and w^2 (the end rate's change
                        // over the segment, and the rate squared in the rotation's curvature).
                        let scale = w / h + w * w;
                        assert!(
                            a <= 1e-12 * scale + 1e-300,
                            "natural end {t}: {a:e} vs {scale:e}"
                        );
                    }
                }
            }
        }
    }
    println!("C2: worst relative jump {worst:.2e}");
}

#[test]
fn two_keyframe_spline_is_slerp_to_a_few_eps() {
    let mut rng = Rng(16);
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let (a, b) = (rng.uniform_quaternion(), rng.uniform_quaternion());
        let (qa, qb) = (Q::from_wxyz_f64(a.to_wxyz()), Q::from_wxyz_f64(b.to_wxyz()));
        for ends in [SplineEnds::Natural, SplineEnds::Scipy] {
            let s = RotationSpline::with_ends(&[1.0, 3.0], &[a, b], ends).unwrap();
            for k in -8..=16 {
                // t = 1 + 2u, exact, u = k / 8 (extension beyond both ends included).
                let u = k as f64 / 8.0;
                let e = quat_err(
                    s.rotation(1.0 + 2.0 * u).to_wxyz(),
                    &exact_slerp(&qa, &qb, u),
                    EPS,
                );
                worst = worst.max(e);
                assert!(e <= 4.0, "u {u}: {e} eps");
            }
        }
    }
    println!("two-keyframe spline vs slerp: worst {worst:.2} eps");
}

// Reference values from crates/rotkit/tests/interpolate_scipy.py (scipy's RotationSpline run to
// convergence); regenerate with
// `python3 crates/rotkit/tests/interpolate_scipy.py > crates/rotkit/tests/interpolate_scipy.in`.
mod scipy_reference {
    include!("interpolate_scipy.in");
}

#[test]
fn spline_with_scipy_ends_matches_scipy() {
    use scipy_reference::*;
    type Case<'a> = (&'a [f64], &'a [[f64; 4]], &'a [Sample]);
    let cases: [Case; 2] = [
        (&DOCSTRING_TIMES, &DOCSTRING_KEYS, &DOCSTRING_CURVE),
        (&UNEVEN_TIMES, &UNEVEN_KEYS, &UNEVEN_CURVE),
    ];
    let mut worst = [0.0f64; 3];
    for (times, keys, curve) in cases {
        let rots: Vec<UnitQuaternion> = keys
            .iter()
            .map(|q| UnitQuaternion::from_wxyz(*q).unwrap())
            .collect();
        let s = RotationSpline::with_ends(times, &rots, SplineEnds::Scipy).unwrap();
        let natural = RotationSpline::new(times, &rots).unwrap();
        let (rate_scale, acc_scale) = curve.iter().fold((0.0f64, 0.0f64), |(r, a), c| {
            (
                r.max(Vector3::from(c.2).norm()),
                a.max(Vector3::from(c.3).norm()),
            )
        });
        let mut natural_differs = false;
        for (t, q, w, a) in curve {
            let got = s.rotation(*t).to_wxyz();
            let eq = (0..4)
                .map(|i| (got[i] - q[i]).abs())
                .fold(0.0, f64::max)
                .min((0..4).map(|i| (got[i] + q[i]).abs()).fold(0.0, f64::max));
            let ew = (s.angular_velocity(*t, VelocityFrame::Body) - Vector3::from(*w)).norm()
                / rate_scale;
            let ea = (s.angular_acceleration(*t, VelocityFrame::Body) - Vector3::from(*a)).norm()
                / acc_scale;
            worst = [worst[0].max(eq), worst[1].max(ew), worst[2].max(ea)];
            assert!(
                eq <= 1e-12 && ew <= 1e-12 && ea <= 1e-12,
                "t {t}: {eq:e} {ew:e} {ea:e}"
            );
            natural_differs |= natural.rotation(*t).angle_to(s.rotation(*t)) > 1e-6;
        }
        assert!(natural_differs, "the natural ends are another curve");
    }
    println!(
        "scipy ends vs scipy: quaternion {:.1e}, rate {:.1e}, acceleration {:.1e} (relative)",
        worst[0], worst[1], worst[2]
    );
}

#[test]
fn spline_f32_is_c2_to_its_own_precision() {
    let x = UnitVector3::<f32>::x_axis();
    let y = UnitVector3::<f32>::y_axis();
    let q0 = UnitQuaternion::<f32>::identity();
    let q1 = UnitQuaternion::from_axis_angle(x, 2.0);
    let q2 = q1 * UnitQuaternion::from_axis_angle(y, 2.5);
    let q3 = q2 * UnitQuaternion::from_axis_angle(x, 0.5);
    let times = [0.0f32, 1.0, 1.5, 4.0];
    let s = RotationSpline::new(&times, &[q0, q1, q2, q3]).unwrap();
    let f = VelocityFrame::Body;
    for &t in &times[1..3] {
        let tb = f32::from_bits(t.to_bits() - 1);
        let (al, ar) = (s.angular_acceleration(tb, f), s.angular_acceleration(t, f));
        let scale = al.norm().max(ar.norm()).max(1.0);
        // A few hundred f32 eps: rounding of the solve and ulp(t) of the left limit.
        assert!(
            (al - ar).norm() <= 256.0 * f32::EPSILON * scale,
            "{al:?} {ar:?}"
        );
    }
    for (t, q) in times.iter().zip([q0, q1, q2, q3]) {
        assert!(s.rotation(*t).angle_to(q) <= 4.0 * f32::EPSILON);
    }
}

#[test]
fn spline_on_hard_keyframes_is_c2_or_says_it_did_not_converge() {
    // Steps of 2.5 to pi rad at time steps spread over 1e-4..1e4: every Ok is C2 to 1e-12 and
    // hits its keyframes; the rest are NotConverged (never NaN, never a silent result).
    let mut rng = Rng(17);
    let (mut ok, mut not_converged) = (0, 0);
    for trial in 0..300 {
        let n = 3 + trial % 6;
        let steps: Vec<f64> = (0..n - 1)
            .map(|_| 10f64.powf(rng.range(-4.0, 4.0)))
            .collect();
        let angles: Vec<f64> = (0..n - 1)
            .map(|_| rng.range(2.5, std::f64::consts::PI))
            .collect();
        let (times, rots) = keyframes_with(&mut rng, &steps, &angles);
        for ends in [SplineEnds::Natural, SplineEnds::Scipy] {
            match RotationSpline::with_ends(&times, &rots, ends) {
                Ok(s) => {
                    ok += 1;
                    assert_c2(&s, &rots, 1e-12);
                    for (t, q) in times.iter().zip(&rots) {
                        assert!(s.rotation(*t).angle_to(*q) <= 4.0 * EPS);
                    }
                }
                Err(Error::NotConverged { .. }) => not_converged += 1,
                Err(e) => panic!("{times:?}: {e}"),
            }
        }
    }
    println!("hard keyframes: {ok} C2, {not_converged} not converged");
    assert!(
        not_converged * 50 < ok,
        "{not_converged} of {}",
        ok + not_converged
    );
}

#[test]
fn spline_over_the_whole_float_range() {
    // The span 2e308 overflows: the spline works in half the time unit, exactly.
    let mut rng = Rng(18);
    let rots = [
        rng.uniform_quaternion(),
        rng.uniform_quaternion(),
        rng.uniform_quaternion(),
    ];
    let times = [-1e308, 0.0, 1e308];
    for ends in [SplineEnds::Natural, SplineEnds::Scipy] {
        let s = RotationSpline::with_ends(&times, &rots, ends).unwrap();
        for (t, q) in times.iter().zip(&rots) {
            assert!(s.rotation(*t).angle_to(*q) <= 4.0 * EPS);
        }
        // The same curve as at times -1, 0, 1, at the same fractions.
        let unit = RotationSpline::with_ends(&[-1.0, 0.0, 1.0], &rots, ends).unwrap();
        for x in [-0.75, -0.5, 0.25, 0.5, 0.875] {
            let d = s.rotation(x * 1e308).angle_to(unit.rotation(x));
            assert!(d <= 1e-13, "{x}: {d:e}");
        }
        for t in [f64::MAX, -f64::MAX, 1.5e308] {
            assert!(finite_unit(s.rotation(t)), "{t}");
            assert!(finite3(s.angular_acceleration(t, VelocityFrame::Space)));
        }
    }
}

/// The chaos test's last finds (finite in, finite out): rates that could not be rotated into
/// the space frame, steps whose reciprocal is infinite, and accelerations formed from rates
/// that square past the largest float. Each failed before its fix.
#[test]
fn rates_and_accelerations_are_finite_or_refused_at_the_extremes() {
    let z = UnitVector3::z_axis();
    let (i, turn) = (
        UnitQuaternion::identity(),
        UnitQuaternion::from_axis_angle(z, 3.0),
    );
    // Slerp: a rate of 1.5e308 is a float but its space-frame image overflowed (NaN).
    assert!(matches!(
        Slerp::new(&[0.0, 1e-308], &[i, turn]),
        Err(Error::TooLarge { .. })
    ));
    let s = Slerp::new(&[0.0, 1e-300], &[i, turn]).unwrap();
    assert!(finite3(s.angular_velocity(0.5e-300, VelocityFrame::Space)));
    // A spline step near the subnormals has no finite reciprocal: refused, not NaN.
    let q = UnitQuaternion::from_wxyz([2.2e-153, 2.2e-153, -4.4e-153, 1.0]).unwrap();
    assert!(matches!(
        RotationSpline::new(&[0.0, 2.17972602075707e-309], &[i, q]),
        Err(Error::TooLarge { .. })
    ));
    // Two keyframes 4e-253 apart are slerp: its acceleration is exactly zero, where the rate
    // squared would overflow.
    let s = RotationSpline::new(&[0.0, 4.032626748900287e-253], &[i, turn]).unwrap();
    let a = s.angular_acceleration(1e-253, VelocityFrame::Body);
    assert_eq!(a.norm(), 0.0);
    // A long last segment after a fast first one: finite acceleration along it.
    let keys = [
        UnitQuaternion::from_wxyz([
            -0.028747600332273655,
            -0.5805982471547098,
            0.0,
            -0.8136825246224809,
        ])
        .unwrap(),
        i,
        UnitQuaternion::from_wxyz([-1.0, -0.0, -5.441705674091777e-304, 2.491078523205011e-304])
            .unwrap(),
    ];
    let times = [-1.0, -0.16029905804349098, 2.7423733858957243e193];
    match RotationSpline::new(&times, &keys) {
        Ok(s) => {
            for t in [0.0, 1e100, 1.1490623922194063e193, 2.7e193] {
                assert!(
                    finite3(s.angular_acceleration(t, VelocityFrame::Space)),
                    "{t:e}"
                );
                assert!(
                    finite3(s.angular_velocity(t, VelocityFrame::Space)),
                    "{t:e}"
                );
            }
        }
        Err(e) => {
            assert!(matches!(e, Error::TooLarge { .. }), "{e}");
            assert!(!e.to_string().contains("NaN"), "{e}");
        }
    }
}
