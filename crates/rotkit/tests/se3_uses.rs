//! The uses of spatial displacements (rotkit::rigid): SE(3) as a `LieGroup`, interpolation
//! (sclerp, decoupled, keyframes, the C2 spline), means, sampling, twists from samples and
//! back. Properties (proptest), exact cases, errors, and finite output on extreme inputs.
//! Accuracy against the arbitrary-precision reference is in tests/se3_uses_accuracy.rs.

use proptest::prelude::*;
use rand::{SeedableRng, rngs::StdRng};
use rotkit::group::{self, LieGroup, TangentMap};
use rotkit::rigid::calculus::{differentiate, integrate, integrate_steps, twist_from_samples};
use rotkit::rigid::interpolate::{RigidPath, RigidSlerp, RigidSpline, decoupled, sclerp};
use rotkit::rigid::mean::{bi_invariant_mean, decoupled_mean};
use rotkit::rigid::sample::{random_displacement_in_ball, random_displacement_in_box};
use rotkit::rigid::se3;
use rotkit::{Displacement3, Error, Twist3, UnitQuaternion, UnitVector3, Vector3, VelocityFrame};
use std::f64::consts::PI;

type D = Displacement3<f64>;

/// The size of `a^-1 b` as a twist: 0 for equal displacements.
fn dist(a: D, b: D) -> f64 {
    (a.inverse() * b).log().max_abs()
}

fn twist(max_angle: f64, max_linear: f64) -> impl Strategy<Value = Twist3> {
    (
        prop::array::uniform3(-1.0..1.0f64),
        0.0..max_angle,
        prop::array::uniform3(-max_linear..max_linear),
    )
        .prop_filter_map("a direction", |(w, a, v)| {
            let w = Vector3::from_array(w);
            let n = w.norm();
            (n > 1e-3).then(|| Twist3::new(w * (a / n), Vector3::from_array(v)))
        })
}

fn disp(max_angle: f64) -> impl Strategy<Value = D> {
    twist(max_angle, 10.0).prop_map(Displacement3::exp)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn sclerp_is_exact_at_the_ends_and_a_power_between(a in disp(3.1), b in disp(3.1), t in 0.0..1.0f64) {
        prop_assert_eq!(sclerp(a, b, 0.0), a);
        prop_assert_eq!(sclerp(a, b, 1.0), b);
        let expected = a * (a.inverse() * b).powf(t);
        prop_assert!(dist(sclerp(a, b, t), expected) < 1e-12);
        // The generic interpolation over LieGroup is the same curve.
        prop_assert!(dist(group::interpolate(a, b, t), sclerp(a, b, t)) < 1e-12);
    }

    #[test]
    fn sclerp_is_bi_invariant(a in disp(1.5), b in disp(1.5), g in disp(3.0), h in disp(3.0), t in 0.0..1.0f64) {
        let lhs = sclerp(g * a * h, g * b * h, t);
        let rhs = g * sclerp(a, b, t) * h;
        prop_assert!(dist(lhs, rhs) < 1e-11, "{}", dist(lhs, rhs));
    }

    #[test]
    fn decoupled_is_left_invariant_and_exact_at_the_ends(a in disp(3.0), b in disp(3.0), g in disp(3.0), t in 0.0..1.0f64) {
        prop_assert_eq!(decoupled(a, b, 0.0), a);
        prop_assert_eq!(decoupled(a, b, 1.0), b);
        prop_assert!(dist(decoupled(g * a, g * b, t), g * decoupled(a, b, t)) < 1e-11);
        let p = decoupled(a, b, t).translation();
        let line = a.translation() + (b.translation() - a.translation()) * t;
        prop_assert!((p - line).norm() < 1e-13);
    }

    #[test]
    fn the_mean_of_one_is_itself(a in disp(3.1), w in 1e-300..1e300f64) {
        prop_assert_eq!(bi_invariant_mean(&[a], None).unwrap(), a);
        prop_assert_eq!(bi_invariant_mean(&[a, a, a], Some(&[w, 1.0, 0.0])).unwrap(), a);
        prop_assert_eq!(decoupled_mean(&[a, a], Some(&[w, w])).unwrap(), a);
    }

    #[test]
    fn the_mean_is_bi_invariant(d in prop::collection::vec(twist(0.7, 5.0), 2..6), g in disp(3.0), h in disp(3.0), w in prop::collection::vec(0.1..10.0f64, 6)) {
        let c = Displacement3::exp(Twist3::from_array([0.2, -0.1, 0.3, 1.0, 2.0, 3.0]));
        let ds: Vec<D> = d.iter().map(|x| c * Displacement3::exp(*x)).collect();
        let w = &w[..ds.len()];
        let m = bi_invariant_mean(&ds, Some(w)).unwrap();
        let moved: Vec<D> = ds.iter().map(|x| g * *x * h).collect();
        let mm = bi_invariant_mean(&moved, Some(w)).unwrap();
        prop_assert!(dist(mm, g * m * h) < 1e-11, "{}", dist(mm, g * m * h));
        // It solves sum w_i log(m^-1 d_i) = 0.
        let mut s = Twist3::ZERO;
        for (x, wi) in ds.iter().zip(w) {
            s = s + (m.inverse() * *x).log() * *wi;
        }
        prop_assert!(s.max_abs() < 1e-12 * w.iter().sum::<f64>() * 10.0);
        // The generic fixed-point mean over LieGroup finds the same element.
        let generic = group::geodesic_mean(&ds, Some(w)).unwrap();
        prop_assert!(dist(generic, m) < 1e-11);
    }

    #[test]
    fn the_weighted_mean_of_two_is_on_the_screw_path(a in disp(2.0), b in disp(2.0), t in 0.01..0.99f64) {
        prop_assume!((a.inverse() * b).angle() < 2.5);
        let m = bi_invariant_mean(&[a, b], Some(&[1.0 - t, t])).unwrap();
        prop_assert!(dist(m, sclerp(a, b, t)) < 1e-11, "{}", dist(m, sclerp(a, b, t)));
    }

    #[test]
    fn the_decoupled_mean_is_left_invariant(d in prop::collection::vec(disp(0.7), 2..5), g in disp(3.0)) {
        let m = decoupled_mean(&d, None).unwrap();
        let moved: Vec<D> = d.iter().map(|x| g * *x).collect();
        prop_assert!(dist(decoupled_mean(&moved, None).unwrap(), g * m) < 1e-11);
    }

    #[test]
    fn differentiate_inverts_integrate(xi in twist(3.0, 5.0), start in disp(3.0), dts in prop::collection::vec(0.01..0.3f64, 5..9)) {
        let mut times = vec![0.0];
        for dt in &dts {
            times.push(times.last().unwrap() + dt);
        }
        for frame in [VelocityFrame::Body, VelocityFrame::Space] {
            let ds: Vec<D> = times.iter().map(|&t| integrate(start, xi, t, frame).unwrap()).collect();
            for order in [2, 4] {
                let rates = twist_from_samples(&times, &ds, order, frame).unwrap();
                for r in &rates {
                    prop_assert!((*r - xi).max_abs() < 1e-10 * (1.0 + xi.max_abs()) * (1.0 + start.translation().norm()), "{:?} {:?}", r, xi);
                }
            }
            let samples: Vec<(f64, D)> = times.iter().copied().zip(ds.iter().copied()).collect();
            let mut out = vec![Twist3::ZERO; samples.len()];
            differentiate(&samples, frame, &mut out).unwrap();
            for r in &out {
                prop_assert!((*r - xi).max_abs() < 1e-10 * (1.0 + xi.max_abs()) * (1.0 + start.translation().norm()));
            }
            // Piecewise steps of the same twist reach the same end.
            let steps: Vec<(f64, Twist3)> = dts.iter().map(|&dt| (dt, xi)).collect();
            let end = integrate_steps(start, &steps, frame).unwrap();
            prop_assert!(dist(end, *ds.last().unwrap()) < 1e-12 * (1.0 + start.translation().norm()));
        }
    }

    #[test]
    fn group_axioms_and_the_adjoint(g in disp(3.1), h in disp(3.1), v in twist(3.0, 5.0)) {
        let lhs = LieGroup::compose(LieGroup::compose(g, Displacement3::exp(v)), LieGroup::inverse(g));
        let rhs = <D as LieGroup<f64>>::exp(LieGroup::adjoint(g).apply(v));
        prop_assert!(dist(lhs, rhs) < 1e-11);
        // Ad is a homomorphism: Ad_{gh} = Ad_g Ad_h.
        let p = LieGroup::adjoint(g).product(LieGroup::adjoint(h));
        prop_assert!(p.max_abs_diff(LieGroup::adjoint(g * h)) < 1e-12 * (1.0 + (g * h).translation().norm()));
        prop_assert!(dist(<D as LieGroup<f64>>::exp(LieGroup::log(g)), g) < 1e-13);
        // J_r J_r^-1 = I.
        let j = <D as LieGroup<f64>>::right_jacobian(v).product(<D as LieGroup<f64>>::right_jacobian_inverse(v));
        prop_assert!(j.max_abs_diff(TangentMap::<f64, Twist3>::identity()) < 1e-12 * (1.0 + v.max_abs()));
    }
}

#[test]
fn sclerp_near_pi_and_for_nearly_pure_translations() {
    let z = UnitVector3::z_axis();
    let a = D::identity();
    // A half turn (the double nearest pi) with a rise: half way a quarter turn, half the rise.
    let b = D::new(
        UnitQuaternion::from_axis_angle(z, PI),
        Vector3::new(0.0, 0.0, 2.0),
    );
    let m = sclerp(a, b, 0.5);
    assert!((m.angle() - PI / 2.0).abs() < 1e-15);
    assert!((m.translation().z - 1.0).abs() < 1e-15);
    // Nearly a translation: a turn of 1e-12 rad with a move of 1e6 along x.
    let b = D::new(
        UnitQuaternion::from_axis_angle(z, 1e-12),
        Vector3::new(1e6, 0.0, 0.0),
    );
    let m = sclerp(a, b, 0.5);
    // Half the move, and the arc's offset -x theta / 8 (up to terms of order x theta^2).
    assert!(
        (m.translation().x - 5e5).abs() < 1e-9,
        "{:?}",
        m.translation()
    );
    assert!(
        (m.translation().y + 1e6 * 1e-12 / 8.0).abs() < 1e-17,
        "{:?}",
        m.translation()
    );
}

#[test]
fn extreme_inputs_give_finite_output() {
    let z = UnitVector3::z_axis();
    let a = D::new(
        UnitQuaternion::from_axis_angle(z, 3.0),
        Vector3::new(1e300, -1e300, 1e300),
    );
    let b = D::new(
        UnitQuaternion::from_axis_angle(z, -3.0),
        Vector3::new(-1e300, 1e300, 1e300),
    );
    for t in [0.0, 1e-300, 0.3, 0.5, 0.9, 1.0] {
        assert!(sclerp(a, b, t).is_finite(), "{t}");
        assert!(decoupled(a, b, t).is_finite(), "{t}");
    }
    let m = bi_invariant_mean(&[a, b], None).unwrap();
    assert!(m.is_finite());
    assert!(
        decoupled_mean(&[a, b], Some(&[1e308, 1e308]))
            .unwrap()
            .is_finite()
    );
    let tiny = D::new(
        UnitQuaternion::from_axis_angle(z, 1e-300),
        Vector3::new(1e-300, 0.0, 5e-324),
    );
    assert!(
        bi_invariant_mean(&[tiny, D::identity()], None)
            .unwrap()
            .is_finite()
    );
    // exp_scaled over the range: a spin of 1 rad/s for 1e308 s stays on the group.
    let spin = Twist3::from_array([0.0, 0.0, 1.0, 1.0, 0.0, 0.0]);
    let d = <D as LieGroup<f64>>::exp_scaled(spin, 1e308);
    assert!(d.is_finite() && d.translation().norm() <= 2.0 + 1e-15);
    // Keyframes at the ends of the time range.
    let s = RigidSlerp::new(&[-1e308, 1e308], &[D::identity(), b]).unwrap();
    assert!(s.displacement(0.0).unwrap().is_finite());
    assert!(s.twist(0.0, VelocityFrame::Body).unwrap().is_finite());
    let s = RigidSpline::new(&[-1e308, 0.0, 1e308], &[D::identity(), a, b]).unwrap();
    assert!(
        s.displacement(1.0).unwrap().is_finite()
            && s.twist(1.0, VelocityFrame::Body).unwrap().is_finite()
    );
}

#[test]
fn means_report_bad_input() {
    let d = D::identity();
    assert!(matches!(
        bi_invariant_mean::<f64>(&[], None),
        Err(Error::EmptyInput { .. })
    ));
    assert!(matches!(
        decoupled_mean::<f64>(&[], None),
        Err(Error::EmptyInput { .. })
    ));
    assert!(matches!(
        bi_invariant_mean(&[d, d], Some(&[1.0])),
        Err(Error::WrongLength {
            expected: 2,
            got: 1,
            ..
        })
    ));
    assert!(matches!(
        bi_invariant_mean(&[d, d], Some(&[1.0, -1.0])),
        Err(Error::BadWeight { index: 1, .. })
    ));
    assert!(matches!(
        decoupled_mean(&[d, d], Some(&[f64::NAN, 1.0])),
        Err(Error::BadWeight { index: 0, .. })
    ));
    assert!(matches!(
        bi_invariant_mean(&[d, d], Some(&[0.0, 0.0])),
        Err(Error::ZeroTotalWeight)
    ));
    // Two half turns about perpendicular axes have no unique rotation mean.
    let x = D::from_rotation(UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), PI));
    let y = D::from_rotation(UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), PI));
    assert!(bi_invariant_mean(&[d, x, y], None).is_err());
    assert!(decoupled_mean(&[x, y], None).is_err());
    // Huge weights are scaled, not summed to infinity.
    let t = D::from_translation(Vector3::new(2.0, 0.0, 0.0));
    let m = bi_invariant_mean(&[d, t], Some(&[f64::MAX, f64::MAX])).unwrap();
    assert_eq!(m.translation(), Vector3::new(1.0, 0.0, 0.0));
}

#[test]
fn rigid_slerp_keyframes_twists_and_errors() {
    let xi = Twist3::from_array([0.1, -0.3, 0.5, 1.0, 0.5, -2.0]);
    let times = [0.0, 0.5, 2.0, 2.1];
    let keys: Vec<D> = times.iter().map(|&t| Displacement3::exp(xi * t)).collect();
    for path in [RigidPath::Screw, RigidPath::Decoupled] {
        let s = RigidSlerp::with_path(&times, &keys, path).unwrap();
        for (t, k) in times.iter().zip(&keys) {
            assert_eq!(s.displacement(*t).unwrap(), *k, "{path:?}");
        }
        // The twist is the derivative of the curve (central difference inside a segment).
        for t in [0.2, 1.3, 2.05] {
            let h = 1e-6;
            let (a, b) = (
                s.displacement(t - h).unwrap(),
                s.displacement(t + h).unwrap(),
            );
            let body = (a.inverse() * b).log() * (0.5 / h);
            let space = (b * a.inverse()).log() * (0.5 / h);
            assert!(
                (body - s.twist(t, VelocityFrame::Body).unwrap()).max_abs() < 1e-7,
                "{path:?} {t}"
            );
            assert!(
                (space - s.twist(t, VelocityFrame::Space).unwrap()).max_abs() < 1e-7,
                "{path:?} {t}"
            );
        }
    }
    // On a constant-twist motion the screw path is that motion.
    let s = RigidSlerp::new(&times, &keys).unwrap();
    assert!(dist(s.displacement(1.7).unwrap(), Displacement3::exp(xi * 1.7)) < 1e-14);
    assert!((s.twist(1.7, VelocityFrame::Body).unwrap() - xi).max_abs() < 1e-14);
    assert!((s.twist(1.7, VelocityFrame::Space).unwrap() - xi).max_abs() < 1e-14);
    // Errors.
    let d = D::identity();
    assert!(matches!(
        RigidSlerp::new(&[0.0, 0.0], &[d, d]),
        Err(Error::UnsortedKeyframes { .. })
    ));
    assert!(matches!(
        RigidSlerp::new(&[0.0], &[d]),
        Err(Error::TooFewKeyframes { .. })
    ));
    assert!(matches!(
        RigidSlerp::new(&[0.0, 1.0], &[d]),
        Err(Error::WrongLength { .. })
    ));
    assert!(matches!(
        RigidSlerp::new(&[0.0, f64::NAN], &[d, d]),
        Err(Error::NotFinite { .. })
    ));
    let far = D::from_translation(Vector3::new(1.0, 0.0, 0.0));
    assert!(matches!(
        RigidSlerp::new(&[0.0, 1e-310], &[d, far]),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        RigidSpline::new(&[1.0, 0.0], &[d, d]),
        Err(Error::UnsortedKeyframes { .. })
    ));
    // A long segment after a very short one: the natural spline swings far beyond the keys,
    // here beyond the largest number for keys near 1e300 (an error), not for keys near 1.
    let times = [0.0, 1e-10, 1.0];
    for (size, ok) in [(1.0, true), (1e300, false)] {
        let keys = [d, D::from_translation(Vector3::new(size, 0.0, 0.0)), d];
        let s = RigidSpline::new(&times, &keys);
        assert_eq!(s.is_ok(), ok, "{size}");
        if let Ok(s) = s {
            assert!(s.displacement(0.5).unwrap().translation().x.abs() > 1e8); // the swing
        } else {
            assert!(matches!(s, Err(Error::TooLarge { .. })));
        }
    }
}

// Keyframes of a general motion on uneven times.
fn spline_keys() -> (Vec<f64>, Vec<D>) {
    let times = vec![0.0, 0.3, 1.0, 1.1, 2.5, 4.0];
    let keys = times
        .iter()
        .map(|&t: &f64| {
            Displacement3::exp(Twist3::from_array([
                0.4 * t.sin(),
                0.3 * t,
                -0.2 * t * t,
                t.cos(),
                2.0 * t,
                -t * t * 0.5,
            ]))
        })
        .collect();
    (times, keys)
}

#[test]
fn rigid_spline_is_c2_through_uneven_keyframes() {
    let (times, keys) = spline_keys();
    let s = RigidSpline::new(&times, &keys).unwrap();
    let slerp = RigidSlerp::new(&times, &keys).unwrap();
    for (t, k) in times.iter().zip(&keys) {
        assert_eq!(s.displacement(*t).unwrap(), *k);
    }
    let h = 1e-7;
    for frame in [VelocityFrame::Body, VelocityFrame::Space] {
        let mut slerp_jump = 0.0f64;
        for &t in &times[1..times.len() - 1] {
            let jump_v =
                (s.twist(t + h, frame).unwrap() - s.twist(t - h, frame).unwrap()).max_abs();
            let jump_a = (s.twist_rate(t + h, frame).unwrap()
                - s.twist_rate(t - h, frame).unwrap())
            .max_abs();
            assert!(
                jump_v < 1e-5 && jump_a < 1e-4,
                "{frame:?} at {t}: {jump_v} {jump_a}"
            );
            slerp_jump = slerp_jump.max(
                (slerp.twist(t + h, frame).unwrap() - slerp.twist(t - h, frame).unwrap()).max_abs(),
            );
        }
        // The same measure sees the piecewise curve's jumps: the test can fail.
        assert!(slerp_jump > 0.1, "{slerp_jump}");
    }
    // The twist is the derivative of the displacement, the twist rate that of the twist.
    for t in [0.1, 0.7, 1.05, 2.0, 3.9] {
        let hh = 1e-5;
        let (a, b) = (
            s.displacement(t - hh).unwrap(),
            s.displacement(t + hh).unwrap(),
        );
        let body = (a.inverse() * b).log() * (0.5 / hh);
        assert!(
            (body - s.twist(t, VelocityFrame::Body).unwrap()).max_abs() < 1e-7,
            "{t}"
        );
        let space = (b * a.inverse()).log() * (0.5 / hh);
        assert!(
            (space - s.twist(t, VelocityFrame::Space).unwrap()).max_abs() < 1e-7,
            "{t}"
        );
        for frame in [VelocityFrame::Body, VelocityFrame::Space] {
            let d =
                (s.twist(t + hh, frame).unwrap() - s.twist(t - hh, frame).unwrap()) * (0.5 / hh);
            assert!(
                (d - s.twist_rate(t, frame).unwrap()).max_abs() < 1e-6,
                "{frame:?} {t}"
            );
        }
    }
    // Beyond the ends: constant angular and translation velocity, continuous.
    let end = *times.last().unwrap();
    let w0 = s.twist(end, VelocityFrame::Space).unwrap();
    let w1 = s.twist(end + 1e-9, VelocityFrame::Space).unwrap();
    assert!((w0 - w1).max_abs() < 1e-6);
}

#[test]
fn rigid_spline_reproduces_a_steady_turn_with_a_straight_move() {
    // Constant body angular velocity about a fixed axis, origin moving at constant velocity:
    // the rotation spline and the natural cubic both reproduce it.
    let z = UnitVector3::z_axis();
    let times = [0.0, 0.4, 1.0, 2.5, 3.0];
    let at = |t: f64| {
        D::new(
            UnitQuaternion::from_axis_angle(z, 0.7 * t),
            Vector3::new(1.0 + 2.0 * t, -t, 0.5),
        )
    };
    let keys: Vec<D> = times.iter().map(|&t| at(t)).collect();
    let s = RigidSpline::new(&times, &keys).unwrap();
    for t in [0.2, 0.9, 1.7, 2.9, 3.5, -0.5] {
        assert!(dist(s.displacement(t).unwrap(), at(t)) < 1e-14, "{t}");
        let v = s.twist(t, VelocityFrame::Body).unwrap();
        assert!(
            (v.angular - Vector3::new(0.0, 0.0, 0.7)).norm() < 1e-14,
            "{t}"
        );
    }
}

#[test]
fn calculus_reports_bad_input() {
    let d = D::identity();
    let times = [0.0, 1.0, 2.0];
    assert!(matches!(
        twist_from_samples(&times, &[d, d, d], 3, VelocityFrame::Body),
        Err(Error::Unsupported { .. })
    ));
    assert!(matches!(
        twist_from_samples(&times, &[d, d, d], 4, VelocityFrame::Body),
        Err(Error::TooFewSamples {
            needed: 5,
            got: 3,
            ..
        })
    ));
    assert!(matches!(
        twist_from_samples(&[0.0, 2.0, 1.0], &[d, d, d], 2, VelocityFrame::Body),
        Err(Error::UnsortedKeyframes { .. })
    ));
    assert!(matches!(
        integrate_steps(d, &[(-1.0, Twist3::ZERO)], VelocityFrame::Body),
        Err(Error::BadTimeStep { index: 0, .. })
    ));
    let huge = Twist3::from_array([0.0, 0.0, 1.0, 0.0, 0.0, 1e300]);
    assert!(matches!(
        integrate(d, huge, 1e10, VelocityFrame::Body),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        integrate(d, huge, f64::NAN, VelocityFrame::Body),
        Err(Error::NotFinite { .. })
    ));
    assert!(se3::velocity(d, d, 0.0, VelocityFrame::Body).is_err());
}

#[test]
fn samples_are_uniform() {
    let mut rng = StdRng::seed_from_u64(20261215);
    let n = 20_000;
    let h = Vector3::new(1.0, 2.0, 0.5);
    // Binomial fractions and coordinate means within 5 standard deviations (fixed seed: the
    // bounds are far from the sampled values, and a biased sampler falls outside them).
    let (mut quarter, mut sum, mut small_angle) = (0usize, Vector3::ZERO, 0usize);
    for _ in 0..n {
        let d: D = random_displacement_in_box(&mut rng, h).unwrap();
        let t = d.translation();
        assert!(t.x.abs() <= h.x && t.y.abs() <= h.y && t.z.abs() <= h.z);
        sum += Vector3::new(t.x / h.x, t.y / h.y, t.z / h.z);
        if t.x > 0.0 && t.x < h.x / 2.0 {
            quarter += 1;
        }
        if d.angle() <= PI / 2.0 {
            small_angle += 1;
        }
    }
    let nf = n as f64;
    let within =
        |count: usize, p: f64| ((count as f64 / nf) - p).abs() < 5.0 * (p * (1.0 - p) / nf).sqrt();
    assert!(within(quarter, 0.25), "{quarter}");
    // A uniform rotation's angle has density (1 - cos a) / pi: P(a <= pi/2) = (pi/2 - 1)/pi.
    assert!(within(small_angle, (PI / 2.0 - 1.0) / PI), "{small_angle}");
    // Each scaled coordinate is uniform on [-1, 1]: mean 0, standard deviation 1/sqrt(3).
    let sd = (1.0 / 3.0f64).sqrt() / nf.sqrt();
    assert!(
        sum.x.abs() / nf < 5.0 * sd && sum.y.abs() / nf < 5.0 * sd && sum.z.abs() / nf < 5.0 * sd
    );
    // The ball: P(|t| <= r/2) = 1/8, and |t| <= r always.
    let r = 3.0;
    let mut inner = 0;
    for _ in 0..n {
        let d: D = random_displacement_in_ball(&mut rng, r).unwrap();
        let len = d.translation().norm();
        assert!(len <= r);
        if len <= r / 2.0 {
            inner += 1;
        }
    }
    assert!(within(inner, 0.125), "{inner}");
    // Bad extents say which and how much.
    let e =
        random_displacement_in_box::<f64, _>(&mut rng, Vector3::new(1.0, -2.0, 0.0)).unwrap_err();
    assert_eq!(
        e,
        Error::OutOfRange {
            what: "box half extent y",
            value: -2.0,
            low: 0.0,
            high: f64::MAX
        }
    );
    assert!(
        random_displacement_in_box::<f64, _>(&mut rng, Vector3::new(f64::INFINITY, 0.0, 0.0))
            .is_err()
    );
    assert!(random_displacement_in_ball::<f64, _>(&mut rng, -1.0).is_err());
    assert!(random_displacement_in_ball::<f64, _>(&mut rng, f64::NAN).is_err());
    // Zero extents are allowed: a pure rotation.
    let d: D = random_displacement_in_ball(&mut rng, 0.0).unwrap();
    assert_eq!(d.translation(), Vector3::ZERO);
}

#[test]
fn f32_uses_work_from_the_same_definition() {
    let a: Displacement3<f32> =
        Displacement3::exp(Twist3::from_array([0.1, 0.2, 0.3, 1.0, 2.0, 3.0]));
    let b = Displacement3::exp(Twist3::from_array([-0.2, 0.1, 0.5, -1.0, 0.0, 1.0]));
    let m = bi_invariant_mean(&[a, b], None).unwrap();
    let mid = sclerp(a, b, 0.5f32);
    assert!((m.inverse() * mid).log().max_abs() < 1e-5);
    let s = RigidSpline::new(&[0.0f32, 1.0, 2.0], &[a, b, a]).unwrap();
    assert_eq!(s.displacement(1.0).unwrap(), b);
}

// Reference values from crates/rotkit/tests/se3_uses_scipy.py (scipy 1.17 `RigidTransform`);
// regenerate with
// `python3 crates/rotkit/tests/se3_uses_scipy.py > crates/rotkit/tests/se3_uses_scipy.in`.
#[allow(clippy::type_complexity)]
mod scipy_reference {
    include!("se3_uses_scipy.in");
}

#[test]
fn matches_scipy() {
    let pose = |p: &[f64; 7]| {
        D::new(
            UnitQuaternion::new_normalize(p[0], p[1], p[2], p[3]).unwrap(),
            Vector3::new(p[4], p[5], p[6]),
        )
    };
    // scipy's `RigidTransform.mean` is the decoupled mean (chordal rotation mean, weighted
    // translation mean).
    let mut worst_mean = 0.0f64;
    for (poses, w, expected) in scipy_reference::MEANS {
        let ds: Vec<D> = poses.iter().map(pose).collect();
        let m = decoupled_mean(&ds, Some(w)).unwrap();
        let e = pose(expected);
        let err = m
            .rotation()
            .angle_to(e.rotation())
            .max((m.translation() - e.translation()).norm() / e.translation().norm().max(1.0));
        worst_mean = worst_mean.max(err);
    }
    assert!(
        worst_mean < 1e-14,
        "decoupled mean vs scipy: {worst_mean:e}"
    );
    // scipy has no ScLERP: the screw path from its exp and log.
    let mut worst_screw = 0.0f64;
    for (a, b, t, expected) in scipy_reference::SCREWS {
        let m = sclerp(pose(a), pose(b), *t);
        let e = pose(expected);
        let err = m
            .rotation()
            .angle_to(e.rotation())
            .max((m.translation() - e.translation()).norm() / e.translation().norm().max(1.0));
        worst_screw = worst_screw.max(err);
    }
    assert!(
        worst_screw < 1e-13,
        "sclerp vs scipy exp/log: {worst_screw:e}"
    );
    println!("vs scipy: decoupled mean {worst_mean:e}, sclerp {worst_screw:e}");
}

#[test]
fn rigid_spline_of_two_keyframes_is_the_decoupled_path_and_any_time_unit_gives_one_curve() {
    let a = Displacement3::exp(Twist3::from_array([0.3, 0.1, -0.2, 1.0, 2.0, 3.0]));
    let b = Displacement3::exp(Twist3::from_array([-0.5, 0.4, 0.9, -2.0, 0.5, 1.0]));
    let s = RigidSpline::new(&[1.0, 3.0], &[a, b]).unwrap();
    for u in [0.1, 0.5, 0.9] {
        assert!(
            dist(s.displacement(1.0 + 2.0 * u).unwrap(), decoupled(a, b, u)) < 1e-14,
            "{u}"
        );
    }
    // The same keyframes on times in seconds and in units of 1e-150 s (or 1e150 s): one curve,
    // the twists scaled by the unit.
    let (times, keys) = spline_keys();
    let s = RigidSpline::new(&times, &keys).unwrap();
    for unit in [1e-150, 1e150, 3.0] {
        let scaled: Vec<f64> = times.iter().map(|t| t * unit).collect();
        let su = RigidSpline::new(&scaled, &keys).unwrap();
        for t in [0.2, 1.05, 3.3] {
            assert!(
                dist(
                    su.displacement(t * unit).unwrap(),
                    s.displacement(t).unwrap()
                ) < 1e-13,
                "{unit} {t}"
            );
            let v = su.twist(t * unit, VelocityFrame::Body).unwrap() * unit;
            assert!(
                (v - s.twist(t, VelocityFrame::Body).unwrap()).max_abs() < 1e-12,
                "{unit} {t}"
            );
        }
    }
}

#[test]
fn fourth_order_twists_converge_at_fourth_order() {
    // D(t) = exp(t xa) exp(t xb): body twist xb + Ad_{exp(-t xb)} xa, exactly.
    let xa = Twist3::from_array([0.4, -0.2, 0.3, 1.0, 0.5, -0.5]);
    let xb = Twist3::from_array([-0.1, 0.5, 0.2, 0.0, 2.0, 1.0]);
    let at = |t: f64| Displacement3::exp(xa * t) * Displacement3::exp(xb * t);
    let exact = |t: f64| xb + Displacement3::exp(xb * -t).transform_twist(xa);
    let worst = |h: f64, order: usize| {
        // Uneven: steps alternate h and 1.5 h.
        let mut times = vec![0.0];
        for i in 0..12 {
            times.push(times[i] + if i % 2 == 0 { h } else { 1.5 * h });
        }
        let ds: Vec<D> = times.iter().map(|&t| at(t)).collect();
        let rates = twist_from_samples(&times, &ds, order, VelocityFrame::Body).unwrap();
        let space = twist_from_samples(&times, &ds, order, VelocityFrame::Space).unwrap();
        let mut e = 0.0f64;
        for i in 2..times.len() - 2 {
            e = e.max((rates[i] - exact(times[i])).max_abs());
            // The space twist is the adjoint of the body twist.
            assert!((space[i] - ds[i].transform_twist(rates[i])).max_abs() < 1e-12);
        }
        e
    };
    let (e2, e2h) = (worst(0.02, 2), worst(0.01, 2));
    let (e4, e4h) = (worst(0.02, 4), worst(0.01, 4));
    // Halving the step divides the error by about 4 (order 2) and 16 (order 4).
    assert!(
        e2 / e2h > 3.0 && e2 / e2h < 5.0,
        "order 2: {e2:e} -> {e2h:e}"
    );
    assert!(
        e4 / e4h > 10.0 && e4 / e4h < 20.0,
        "order 4: {e4:e} -> {e4h:e}"
    );
    assert!(e4 < e2 / 100.0, "{e4:e} vs {e2:e}");
}

fn chaos(seed: u64, n: usize) {
    // Seeded extreme inputs: translations 1e-300..1e300, angles up to pi, times with extreme
    // spacing. Every Ok is finite; nothing panics.
    let mut rng = StdRng::seed_from_u64(seed);
    use rand::Rng;
    let pick = |rng: &mut StdRng| {
        let e: f64 = rng.random_range(-300.0..300.0);
        let t = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        ) * 10f64.powf(e);
        let w = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let a = if rng.random_bool(0.3) {
            PI - 10f64.powf(rng.random_range(-17.0..0.0))
        } else {
            rng.random_range(0.0..PI)
        };
        D::new(UnitQuaternion::exp(w * (a / w.norm())), t)
    };
    let mut oks = [0usize; 5];
    for _ in 0..n {
        let ds: Vec<D> = (0..4).map(|_| pick(&mut rng)).collect();
        let t: f64 = rng.random_range(-0.5..1.5);
        assert!(
            sclerp(ds[0], ds[1], t).is_finite()
                || (ds[0].translation().max_abs() > 1e290 || ds[1].translation().max_abs() > 1e290)
        );
        assert!(decoupled(ds[0], ds[1], t.clamp(0.0, 1.0)).is_finite());
        if let Ok(m) = bi_invariant_mean(&ds, None) {
            oks[0] += 1;
            assert!(m.is_finite());
        }
        if let Ok(m) = decoupled_mean(&ds, Some(&[1e308, 1.0, 0.0, 5e-324])) {
            oks[1] += 1;
            assert!(m.is_finite());
        }
        let mut times = vec![rng.random_range(-1e10..1e10)];
        for _ in 1..4 {
            let step = 10f64.powf(rng.random_range(-20.0..20.0));
            times.push(times.last().unwrap() + step);
        }
        for path in [RigidPath::Screw, RigidPath::Decoupled] {
            if let Ok(s) = RigidSlerp::with_path(&times, &ds, path) {
                oks[2] += 1;
                for q in [times[0], (times[1] + times[2]) / 2.0, times[3]] {
                    assert!(s.displacement(q).unwrap().is_finite(), "{path:?} {q}");
                    for frame in [VelocityFrame::Body, VelocityFrame::Space] {
                        assert!(
                            s.twist(q, frame).unwrap().is_finite(),
                            "{path:?} {frame:?} {q}"
                        );
                    }
                }
            }
        }
        if let Ok(s) = RigidSpline::new(&times, &ds) {
            oks[3] += 1;
            for q in [times[0], (times[1] + times[2]) / 2.0, times[3]] {
                assert!(
                    s.displacement(q).unwrap().is_finite(),
                    "{q} {times:?} {ds:?} {:?}",
                    s.displacement(q).unwrap()
                );
                assert!(
                    s.twist(q, VelocityFrame::Body).unwrap().is_finite(),
                    "{q} {times:?} {ds:?} {:?}",
                    s.twist(q, VelocityFrame::Body).unwrap()
                );
                for frame in [VelocityFrame::Body, VelocityFrame::Space] {
                    assert!(s.twist(q, frame).unwrap().is_finite(), "{frame:?} {q}");
                    assert!(s.twist_rate(q, frame).unwrap().is_finite(), "{frame:?} {q}");
                }
            }
        }
        if let Ok(rates) = twist_from_samples(&times, &ds, 2, VelocityFrame::Space) {
            oks[4] += 1;
            assert!(rates.iter().all(|r| r.is_finite()));
        }
    }
    // Each branch ran on inputs it accepted (the test sees what it checks).
    assert!(oks.iter().all(|&k| k >= n / 10), "{oks:?}");
    println!("accepted: {oks:?}");
}

#[test]
fn chaos_finite_in_finite_out_or_an_error() {
    chaos(7, 2000);
}

/// The long run: `cargo test -p rotkit --all-features --release --test se3_uses -- --ignored chaos_long`.
#[test]
#[ignore]
fn chaos_long() {
    for seed in 0..50 {
        chaos(seed, 20_000);
    }
}
