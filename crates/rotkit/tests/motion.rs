//! Differentiating and integrating rotational motion against a closed-form coning motion.

mod common;

use rotkit::uses::interpolate::RotationSpline;
use rotkit::uses::motion::{
    angular_velocity_from_rate, angular_velocity_from_samples, integrate_constant,
    integrate_magnus, quaternion_rate,
};
use rotkit::{EulerAngles, EulerConvention, UnitQuaternion, Vector3, VelocityFrame};

/// A coning motion in closed form: R(t) = Rz(a t) Ry(b) Rz(c t), whose angular velocity follows
/// from the Euler rates (a, 0, c).
struct Coning {
    a: f64,
    b: f64,
    c: f64,
}
impl Coning {
    fn zyz() -> EulerConvention {
        "ZYZ".parse().unwrap()
    }
    fn rotation(&self, t: f64) -> UnitQuaternion {
        EulerAngles::new([self.a * t, self.b, self.c * t], Self::zyz()).to_quaternion()
    }
    fn rate(&self, t: f64, frame: VelocityFrame) -> Vector3 {
        EulerAngles::new([self.a * t, self.b, self.c * t], Self::zyz())
            .angular_velocity([self.a, 0.0, self.c], frame)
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
