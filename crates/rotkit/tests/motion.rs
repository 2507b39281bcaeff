//! Differentiating and integrating rotational motion against a closed-form coning motion.

mod common;

use rotkit::uses::interpolate::RotationSpline;
use rotkit::uses::motion::{
    angular_velocity_from_rate, angular_velocity_from_samples, integrate_constant,
    integrate_magnus, quaternion_rate,
};
use rotkit::{Error, EulerAngles, EulerConvention, UnitQuaternion, Vector3, VelocityFrame};

/// A coning motion in closed form: R(t) = Rz(a t) Ry(b) Rz(c t) (a body spinning at rate c about
/// its z axis, tilted by b, while that axis precesses at rate a about the fixed z axis). Its
/// angular velocity is the textbook one, derived by hand rather than by the library:
/// space frame `w_s = a z + c Rz(a t) Ry(b) z = (c sin b cos at, c sin b sin at, a + c cos b)`,
/// body frame `w_b = R^T w_s = (-a sin b cos ct, a sin b sin ct, c + a cos b)`.
struct Coning {
    a: f64,
    b: f64,
    c: f64,
}
impl Coning {
    // Elementary rotations as quaternions written out, not through the Euler-angle code.
    fn rz(t: f64) -> UnitQuaternion {
        UnitQuaternion::from_wxyz_unchecked([(t / 2.0).cos(), 0.0, 0.0, (t / 2.0).sin()])
    }
    fn ry(t: f64) -> UnitQuaternion {
        UnitQuaternion::from_wxyz_unchecked([(t / 2.0).cos(), 0.0, (t / 2.0).sin(), 0.0])
    }
    fn rotation(&self, t: f64) -> UnitQuaternion {
        Self::rz(self.a * t) * Self::ry(self.b) * Self::rz(self.c * t)
    }
    fn rate(&self, t: f64, frame: VelocityFrame) -> Vector3 {
        let (a, b, c) = (self.a, self.b, self.c);
        match frame {
            VelocityFrame::Space => Vector3::new(
                c * b.sin() * (a * t).cos(),
                c * b.sin() * (a * t).sin(),
                a + c * b.cos(),
            ),
            VelocityFrame::Body => Vector3::new(
                -a * b.sin() * (c * t).cos(),
                a * b.sin() * (c * t).sin(),
                c + a * b.cos(),
            ),
        }
    }
}

#[test]
fn the_closed_form_coning_rate_is_the_derivative_of_the_motion() {
    // Independent of rotkit's calculus: R' ~ (R(t + h) - R(t - h)) / 2h on the quaternion,
    // w_b = 2 vec(q* q'), w_s = 2 vec(q' q*) (Hamilton products written out).
    let mul = |p: [f64; 4], q: [f64; 4]| {
        [
            p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
            p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
            p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
            p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0],
        ]
    };
    let h = 1e-5;
    for i in 0..40 {
        let t = 0.05 * i as f64;
        let q = CONE.rotation(t).to_wxyz();
        let (qp, qm) = (
            CONE.rotation(t + h).to_wxyz(),
            CONE.rotation(t - h).to_wxyz(),
        );
        let dq: [f64; 4] = core::array::from_fn(|k| (qp[k] - qm[k]) / (2.0 * h));
        let conj = [q[0], -q[1], -q[2], -q[3]];
        let b = mul(conj, dq);
        let s = mul(dq, conj);
        for (frame, v) in [(VelocityFrame::Body, b), (VelocityFrame::Space, s)] {
            let num = Vector3::new(2.0 * v[1], 2.0 * v[2], 2.0 * v[3]);
            let e = (num - CONE.rate(t, frame)).norm();
            assert!(e < 1e-8, "{frame:?} at {t}: {e}");
        }
        // And rotkit's Euler-angle rates agree with it (ZYZ angles (a t, b, c t), rates (a, 0, c)).
        let zyz: EulerConvention = "ZYZ".parse().unwrap();
        let e = EulerAngles::new([CONE.a * t, CONE.b, CONE.c * t], zyz);
        for frame in [VelocityFrame::Body, VelocityFrame::Space] {
            let w = e.angular_velocity([CONE.a, 0.0, CONE.c], frame);
            assert!((w - CONE.rate(t, frame)).norm() < 1e-14);
        }
    }
}
const CONE: Coning = Coning {
    a: 1.3,
    b: 0.7,
    c: -2.1,
};

fn max_rate_error(n: usize, order: usize, frame: VelocityFrame, jitter: bool) -> f64 {
    let t_end = 2.0;
    let times: Vec<f64> = (0..=n)
        .map(|i| {
            let h = t_end / n as f64;
            let j = if jitter && i > 0 && i < n {
                0.2 * h * ((i * 7919) % 13) as f64 / 13.0
            } else {
                0.0
            };
            i as f64 * h + j
        })
        .collect();
    let qs: Vec<UnitQuaternion> = times.iter().map(|&t| CONE.rotation(t)).collect();
    let w = angular_velocity_from_samples(&times, &qs, order, frame).unwrap();
    times
        .iter()
        .zip(&w)
        .map(|(&t, w)| (*w - CONE.rate(t, frame)).norm())
        .fold(0.0, f64::max)
}

#[test]
fn differentiation_converges_at_the_stated_order() {
    for frame in [VelocityFrame::Body, VelocityFrame::Space] {
        for jitter in [false, true] {
            for (order, expect) in [(2, 4.0), (4, 16.0)] {
                let (e1, e2) = (
                    max_rate_error(100, order, frame, jitter),
                    max_rate_error(200, order, frame, jitter),
                );
                let ratio = e1 / e2;
                println!(
                    "order {order} {frame:?} jitter {jitter}: {e1:.3e} -> {e2:.3e}, ratio {ratio:.2}"
                );
                assert!(
                    ratio > 0.7 * expect && ratio < 1.4 * expect,
                    "order {order}: ratio {ratio}"
                );
            }
        }
    }
}

fn magnus_error(n: usize, frame: VelocityFrame) -> f64 {
    let t_end = 2.0;
    let times: Vec<f64> = (0..=n).map(|i| i as f64 * t_end / n as f64).collect();
    let rates: Vec<Vector3> = times.iter().map(|&t| CONE.rate(t, frame)).collect();
    let qs = integrate_magnus(CONE.rotation(0.0), &times, &rates, frame).unwrap();
    times
        .iter()
        .zip(&qs)
        .map(|(&t, q)| q.angle_to(CONE.rotation(t)))
        .fold(0.0, f64::max)
}

#[test]
fn magnus_is_fourth_order() {
    for frame in [VelocityFrame::Body, VelocityFrame::Space] {
        let e: Vec<f64> = [25, 50, 100]
            .iter()
            .map(|&n| magnus_error(n, frame))
            .collect();
        println!(
            "Magnus {frame:?}: {:.3e} {:.3e} {:.3e}, ratios {:.2} {:.2}",
            e[0],
            e[1],
            e[2],
            e[0] / e[1],
            e[1] / e[2]
        );
        for r in [e[0] / e[1], e[1] / e[2]] {
            assert!(
                r > 12.0 && r < 20.0,
                "{frame:?}: error ratio {r} (expected 16)"
            );
        }
    }
}

#[test]
fn integration_stays_on_the_group_without_drift() {
    let n = 20_000;
    let times: Vec<f64> = (0..=n).map(|i| i as f64 * 1e-3).collect();
    let rates: Vec<Vector3> = times
        .iter()
        .map(|&t| CONE.rate(t, VelocityFrame::Body))
        .collect();
    let qs = integrate_magnus(
        UnitQuaternion::identity() * CONE.rotation(0.0),
        &times,
        &rates,
        VelocityFrame::Body,
    )
    .unwrap();
    let q = qs.last().unwrap().to_wxyz();
    let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    assert!((norm - 1.0).abs() < 1e-14, "norm {norm}");
    assert!(qs.last().unwrap().angle_to(CONE.rotation(20.0)) < 1e-9);
    // Constant rate: exact steps reproduce the exponential exactly, whatever the step.
    let w = Vector3::new(0.4, -0.3, 1.1);
    let mut q = UnitQuaternion::identity();
    for _ in 0..1000 {
        q = integrate_constant(q, w, 0.01, VelocityFrame::Space);
    }
    assert!(q.angle_to(UnitQuaternion::exp(w * 10.0)) < 1e-12);
}

#[test]
fn quaternion_rates_and_the_spline_agree_with_the_closed_form() {
    for i in 0..50 {
        let t = i as f64 * 0.04;
        let q = CONE.rotation(t);
        for frame in [VelocityFrame::Body, VelocityFrame::Space] {
            let w = CONE.rate(t, frame);
            let dq = quaternion_rate(q, w, frame);
            assert!((angular_velocity_from_rate(q, dq, frame) - w).norm() < 1e-14);
            // The rate is the derivative of the quaternion, by central differences.
            let h = 1e-6;
            let (qp, qm) = (
                CONE.rotation(t + h).to_wxyz(),
                CONE.rotation(t - h).to_wxyz(),
            );
            let qq = q.to_wxyz();
            let sign = if qp.iter().zip(&qq).map(|(a, b)| a * b).sum::<f64>() < 0.0 {
                -1.0
            } else {
                1.0
            };
            for k in 0..4 {
                let num = sign * (qp[k] - qm[k]) / (2.0 * h);
                assert!(
                    (num - dq[k]).abs() < 1e-8,
                    "{frame:?} component {k}: {num} vs {}",
                    dq[k]
                );
            }
        }
    }
    // From the spline of the interpolation issue, on dense keyframes.
    let times: Vec<f64> = (0..=80).map(|i| i as f64 * 0.025).collect();
    let qs: Vec<UnitQuaternion> = times.iter().map(|&t| CONE.rotation(t)).collect();
    let s = RotationSpline::new(&times, &qs).unwrap();
    for t in [0.5, 1.0, 1.3] {
        let e =
            (s.angular_velocity(t, VelocityFrame::Body) - CONE.rate(t, VelocityFrame::Body)).norm();
        assert!(e < 1e-4, "spline rate error {e}");
    }
}

#[test]
fn bad_input_is_an_error() {
    let q = UnitQuaternion::<f64>::identity();
    let z = Vector3::<f64>::ZERO;
    assert!(angular_velocity_from_samples(&[0.0, 1.0], &[q, q], 2, VelocityFrame::Body).is_err());
    assert!(
        angular_velocity_from_samples(&[0.0, 1.0, 2.0], &[q, q, q], 3, VelocityFrame::Body)
            .is_err()
    );
    assert!(
        angular_velocity_from_samples(&[0.0, 2.0, 1.0], &[q, q, q], 2, VelocityFrame::Body)
            .is_err()
    );
    assert!(integrate_magnus(q, &[0.0, 1.0, 2.0], &[z, z, z], VelocityFrame::Body).is_err());
    assert!(
        integrate_magnus(
            q,
            &[0.0, 1.0, 2.0, 3.0],
            &[z, z, z, Vector3::new(f64::NAN, 0.0, 0.0)],
            VelocityFrame::Body
        )
        .is_err()
    );
}

mod smoothing {
    use super::*;
    use crate::common::Rng;
    use rotkit::uses::smooth::smooth;

    fn rms(a: &[UnitQuaternion], b: &[UnitQuaternion]) -> f64 {
        (a.iter()
            .zip(b)
            .map(|(x, y)| x.angle_to(*y).powi(2))
            .sum::<f64>()
            / a.len() as f64)
            .sqrt()
    }

    #[test]
    fn smoothing_reduces_the_error_of_noisy_coning_motion() {
        let mut rng = Rng(9);
        let times: Vec<f64> = (0..=400).map(|i| i as f64 * 0.005).collect();
        let truth: Vec<UnitQuaternion> = times.iter().map(|&t| CONE.rotation(t)).collect();
        let sigma = 0.01;
        let noisy: Vec<UnitQuaternion> = truth
            .iter()
            .map(|q| {
                *q * UnitQuaternion::exp(
                    Vector3::new(rng.normal(), rng.normal(), rng.normal()) * sigma,
                )
            })
            .collect();
        let before = rms(&noisy, &truth);
        // Savitzky-Golay theory for white noise: 2.2x, 3.0x and 4.3x at these windows.
        for (k, degree, factor) in [(5, 2, 2.0), (10, 2, 2.8), (20, 3, 3.8)] {
            let s = smooth(&times, &noisy, k, degree).unwrap();
            let after = rms(&s, &truth);
            println!(
                "half window {k}, degree {degree}: rms error {before:.2e} -> {after:.2e} ({:.1}x)",
                before / after
            );
            assert!(
                before / after > factor,
                "{k} {degree}: only {:.2}x",
                before / after
            );
        }
        // Uniformly rotating motion passes through unchanged.
        let w = Vector3::new(0.3, -1.0, 0.2);
        let spin: Vec<UnitQuaternion> = times.iter().map(|&t| UnitQuaternion::exp(w * t)).collect();
        let s = smooth(&times, &spin, 7, 1).unwrap();
        assert!(rms(&s, &spin) < 1e-13);
    }

    #[test]
    fn bad_smoothing_parameters_are_errors() {
        let q = UnitQuaternion::<f64>::identity();
        let t = [0.0, 1.0, 2.0];
        assert!(smooth(&t, &[q, q, q], 2, 1).is_err()); // window 5 > 3 samples
        assert!(smooth(&t, &[q, q, q], 1, 3).is_err()); // degree >= window
        assert!(smooth(&[0.0, 2.0, 1.0], &[q, q, q], 1, 1).is_err());
    }
}

/// Finite input gives a finite, valid result or a true error (issue 10, item 14).
mod finite_in_finite_out {
    use super::*;
    use rotkit::uses::smooth::smooth;

    fn unit(q: UnitQuaternion) -> bool {
        let n = q.to_wxyz().iter().map(|c| c * c).sum::<f64>().sqrt();
        (n - 1.0).abs() < 4.0 * f64::EPSILON
    }

    #[test]
    fn exp_of_a_vector_longer_than_the_largest_number_is_a_unit_quaternion() {
        let m = f64::MAX;
        for v in [
            Vector3::new(m, m, m),
            Vector3::new(m, -m, 0.0),
            Vector3::new(0.0, 0.0, -m),
            Vector3::new(m, 1.0, 1e-300),
        ] {
            let q = UnitQuaternion::exp(v);
            assert!(unit(q), "{v:?}: {:?}", q.to_wxyz());
            // About the direction of v: the vector part is parallel to it.
            let [_, x, y, z] = q.to_wxyz();
            let c = Vector3::new(x, y, z).cross(v / m).norm();
            assert!(c < 1e-15, "{v:?}: off axis by {c}");
        }
        // Where the length is finite, the same as before (the half-angle path agrees).
        let v = Vector3::new(0.8e308, 0.0, 0.0);
        let a = UnitQuaternion::exp(v).to_wxyz();
        let h: f64 = 0.4e308;
        for (x, y) in a.iter().zip([h.cos(), h.sin(), 0.0, 0.0]) {
            assert!((x - y).abs() <= f64::EPSILON, "{a:?}");
        }
        // f32 too.
        let q = UnitQuaternion::<f32>::exp(Vector3::new(f32::MAX, f32::MAX, 0.0));
        assert!(q.to_wxyz().iter().all(|c| c.is_finite()));
    }

    #[test]
    fn integrate_constant_with_an_overflowing_step_is_a_rotation_about_the_axis() {
        let w = Vector3::new(1e300, -2e300, 0.0);
        for dt in [1e300, -1e300, f64::MAX] {
            for frame in [VelocityFrame::Body, VelocityFrame::Space] {
                let q = integrate_constant(UnitQuaternion::identity(), w, dt, frame);
                assert!(unit(q), "{dt}: {:?}", q.to_wxyz());
                let [_, x, y, z] = q.to_wxyz();
                assert!(Vector3::new(x, y, z).cross(w / 2e300).norm() < 1e-15);
            }
        }
    }

    #[test]
    fn finite_differences_at_extreme_spacings() {
        let q0 = UnitQuaternion::<f64>::identity();
        // Subnormal spacing: a rate of 1e300 rad/s is finite and found to rounding.
        let w = Vector3::new(1e300, 0.0, -2e300);
        let times = [0.0, 5e-324, 1e-323, 1.5e-323, 2e-323];
        let qs: Vec<UnitQuaternion> = times.iter().map(|&t| UnitQuaternion::exp(w * t)).collect();
        for order in [2, 4] {
            let r = angular_velocity_from_samples(&times, &qs, order, VelocityFrame::Body).unwrap();
            for v in &r {
                assert!((*v - w).norm() < 1e-12 * w.norm(), "order {order}: {v:?}");
            }
        }
        // A rotation of 0.1 rad in 5e-324 s is a rate beyond the largest number: a true error.
        let q1 = UnitQuaternion::exp(Vector3::new(0.1, 0.0, 0.0));
        let e = angular_velocity_from_samples(&times[..3], &[q0, q1, q0], 2, VelocityFrame::Body)
            .unwrap_err();
        assert!(matches!(e, Error::TooLarge { .. }), "{e}");
        // No motion at that spacing: zero, not 0 / 0.
        let r =
            angular_velocity_from_samples(&times[..3], &[q0; 3], 2, VelocityFrame::Space).unwrap();
        assert!(r.iter().all(|v| *v == Vector3::ZERO), "{r:?}");
        // Times spanning more than the largest number: the differences overflow, the rate not.
        let times = [-1.5e308, -0.5e308, 0.5e308, 1.5e308];
        let w = Vector3::new(0.0, 1e-308, 0.0);
        let qs: Vec<UnitQuaternion> = times.iter().map(|&t| UnitQuaternion::exp(w * t)).collect();
        let r = angular_velocity_from_samples(&times, &qs, 2, VelocityFrame::Body).unwrap();
        for v in &r {
            assert!((*v - w).norm() < 1e-13 * w.norm(), "{v:?}");
        }
    }

    #[test]
    fn magnus_with_huge_rates_or_times() {
        let q0 = UnitQuaternion::<f64>::identity();
        let times: Vec<f64> = (0..6).map(f64::from).collect();
        // Parallel rates of 1e200 rad/s: a rotation per step (about the axis of w; the angle,
        // 1e200 rad, is many turns below its own rounding), finite and unit.
        let w = Vector3::new(1e200, 2e200, -1e200);
        let qs = integrate_magnus(q0, &times, &[w; 6], VelocityFrame::Body).unwrap();
        for q in &qs {
            assert!(unit(*q));
            let [_, x, y, z] = q.to_wxyz();
            assert!(Vector3::new(x, y, z).cross(w / 2e200).norm() < 1e-15);
        }
        // Non-parallel rates of 1e200: the Magnus vector's commutator term is 1e400 rad: an
        // error that says so, not "quaternion contains a non-finite number".
        let mut rates = [w; 6];
        rates[2] = Vector3::new(-1e200, 1e200, 3e200);
        let e = integrate_magnus(q0, &times, &rates, VelocityFrame::Body).unwrap_err();
        assert!(matches!(e, Error::TooLarge { .. }), "{e}");
        assert!(e.to_string().contains("Magnus step"), "{e}");
        // Times across the whole range: offsets from a step's middle overflow, the result not.
        let times = [-1.5e308, 0.0, 1.5e308, 1.6e308];
        let w = Vector3::new(1e-308, 0.0, 0.0);
        let start = UnitQuaternion::exp(w * times[0]);
        let qs = integrate_magnus(start, &times, &[w; 4], VelocityFrame::Space).unwrap();
        for (t, q) in times.iter().zip(&qs) {
            assert!(q.angle_to(UnitQuaternion::exp(w * *t)) < 1e-15, "{t}");
        }
    }

    #[test]
    fn smooth_with_a_half_window_that_would_wrap_is_an_error() {
        let q = UnitQuaternion::<f64>::identity();
        let times: Vec<f64> = (0..10).map(f64::from).collect();
        let qs = vec![q; 10];
        for h in [1usize << (usize::BITS - 1), usize::MAX] {
            let e = smooth(&times, &qs, h, 1).unwrap_err();
            assert!(matches!(e, Error::TooLarge { .. }), "{h}: {e}");
        }
        let e = smooth(&times, &qs, usize::MAX / 2, 1).unwrap_err();
        assert!(
            matches!(
                e,
                Error::TooFewSamples {
                    needed: usize::MAX,
                    got: 10,
                    ..
                }
            ),
            "{e}"
        );
        // Times spanning more than the largest number still smooth (unchanged uniform motion).
        let times = [-1.5e308, -1e308, 0.0, 1e308, 1.5e308];
        let w = Vector3::new(0.0, 0.0, 1e-308);
        let qs: Vec<UnitQuaternion> = times.iter().map(|&t| UnitQuaternion::exp(w * t)).collect();
        let s = smooth(&times, &qs, 2, 1).unwrap();
        for (a, b) in s.iter().zip(&qs) {
            assert!(a.angle_to(*b) < 1e-15);
        }
    }

    #[test]
    fn messages_say_true_things() {
        let q = UnitQuaternion::<f64>::identity();
        let e = angular_velocity_from_samples(&[0.0, 1.0], &[q, q], 2, VelocityFrame::Body)
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "finite differences of order 2 needs at least 3 samples, got 2"
        );
        let t4 = [0.0, 1.0, 2.0, 3.0];
        let e = angular_velocity_from_samples(&t4, &[q; 4], 4, VelocityFrame::Body).unwrap_err();
        assert_eq!(
            e,
            Error::TooFewSamples {
                what: "finite differences of order 4",
                needed: 5,
                got: 4
            }
        );
        let e =
            angular_velocity_from_samples(&t4[..3], &[q; 3], 3, VelocityFrame::Body).unwrap_err();
        assert_eq!(
            e.to_string(),
            "finite-difference order 3 is not supported (use 2 or 4)"
        );
        let e = smooth(&t4, &[q; 4], 2, 1).unwrap_err();
        assert_eq!(
            e.to_string(),
            "the smoothing window (2 half_window + 1) needs at least 5 samples, got 4"
        );
        let e = smooth(&t4, &[q; 4], 1, 3).unwrap_err();
        assert_eq!(
            e.to_string(),
            "polynomial degree (below the window size 2 half_window + 1) 3 is too large (at most 2)"
        );
        // Degree 0 is accepted (a moving average).
        assert!(smooth(&t4, &[q; 4], 1, 0).is_ok());
        let e =
            integrate_magnus(q, &t4[..3], &[Vector3::ZERO; 3], VelocityFrame::Body).unwrap_err();
        assert!(
            matches!(
                e,
                Error::TooFewSamples {
                    needed: 4,
                    got: 3,
                    ..
                }
            ),
            "{e}"
        );
    }
}

/// The same functions in f32: thresholds and scalings derive from the scalar's epsilon.
#[test]
fn motion_in_f32() {
    use rotkit::uses::smooth::smooth;
    let eps = f32::EPSILON;
    let h = 0.05f32;
    let times: Vec<f32> = (0..40).map(|i| h * i as f32).collect();
    let w = Vector3::new(0.3f32, -0.2, 0.5);
    let qs: Vec<UnitQuaternion<f32>> = times.iter().map(|&t| UnitQuaternion::exp(w * t)).collect();
    for order in [2, 4] {
        for frame in [VelocityFrame::Body, VelocityFrame::Space] {
            let r = angular_velocity_from_samples(&times, &qs, order, frame).unwrap();
            // Exact for uniform rotation but for rounding: a few eps of angle over a step h.
            for v in &r {
                assert!((*v - w).norm() < 16.0 * eps / h, "order {order}: {v:?}");
            }
        }
    }
    let back = integrate_magnus(
        UnitQuaternion::identity(),
        &times,
        &[w; 40],
        VelocityFrame::Body,
    )
    .unwrap();
    for (t, q) in times.iter().zip(&back) {
        // Exact steps: rounding grows by a few eps per step over 40 steps.
        assert!(q.angle_to(UnitQuaternion::exp(w * *t)) < 160.0 * eps, "{t}");
    }
    let s = smooth(&times, &qs, 3, 1).unwrap();
    for (a, b) in s.iter().zip(&qs) {
        assert!(a.angle_to(*b) < 16.0 * eps);
    }
    let e = angular_velocity_from_samples(&times[..2], &qs[..2], 2, VelocityFrame::Body);
    assert!(matches!(
        e,
        Err(Error::TooFewSamples {
            needed: 3,
            got: 2,
            ..
        })
    ));
    let q = integrate_constant(
        UnitQuaternion::<f32>::identity(),
        Vector3::new(f32::MAX, 1.0, 0.0),
        4.0,
        VelocityFrame::Body,
    );
    assert!(q.to_wxyz().iter().all(|c| c.is_finite()));
}

// Angular velocities are plain vectors in `motion` (as in nalgebra, glam and scipy);
// `AngularVelocity`, the differential rotation, converts both ways.
#[test]
fn angular_velocity_and_vectors_convert_both_ways() {
    use rotkit::AngularVelocity;
    let times: Vec<f64> = (0..6).map(|i| 0.1 * i as f64).collect();
    let w = Vector3::new(0.3, -0.1, 0.5);
    let qs: Vec<UnitQuaternion> = times.iter().map(|&t| UnitQuaternion::exp(w * t)).collect();
    let rates = angular_velocity_from_samples(&times, &qs, 4, VelocityFrame::Body).unwrap();
    let omega: AngularVelocity = rates[2].into();
    assert!((omega.rotation_after(0.1).angle_to(qs[1]) - 0.0).abs() < 1e-13);
    // Back into the motion functions.
    let back: Vector3 = omega.into();
    assert_eq!(back, rates[2]);
    let q = integrate_constant(
        UnitQuaternion::identity(),
        omega.into(),
        0.1,
        VelocityFrame::Body,
    );
    assert!(q.angle_to(qs[1]) < 1e-13);
    let dq = quaternion_rate(q, AngularVelocity::new(w).into(), VelocityFrame::Space);
    let w_back: AngularVelocity = angular_velocity_from_rate(q, dq, VelocityFrame::Space).into();
    assert!((w_back.vector() - w).norm() < 1e-15);
}
