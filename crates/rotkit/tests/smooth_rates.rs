//! The rates of the smoothing fit (`smooth_with_rates`) against a closed-form coning motion,
//! whose angular velocity and acceleration are derived by hand, not by the library.

mod common;

use common::Rng;
use rotkit::uses::motion::angular_velocity_from_samples;
use rotkit::uses::smooth::{smooth, smooth_with_rates};
use rotkit::{Error, UnitQuaternion, Vector3, VelocityFrame};

/// R(t) = Rz(a t) Ry(b) Rz(c t): space frame
/// `w_s = (c sin b cos at, c sin b sin at, a + c cos b)`, `w_s' = a c sin b (-sin at, cos at, 0)`;
/// body frame `w_b = (-a sin b cos ct, a sin b sin ct, c + a cos b)`,
/// `w_b' = a c sin b (sin ct, cos ct, 0)`.
const A: f64 = 0.7;
const B: f64 = 0.4;
const C: f64 = -1.3;

fn rotation(t: f64) -> UnitQuaternion {
    let rz =
        |t: f64| UnitQuaternion::from_wxyz_unchecked([(t / 2.0).cos(), 0.0, 0.0, (t / 2.0).sin()]);
    let ry =
        |t: f64| UnitQuaternion::from_wxyz_unchecked([(t / 2.0).cos(), 0.0, (t / 2.0).sin(), 0.0]);
    rz(A * t) * ry(B) * rz(C * t)
}

fn rates(t: f64, frame: VelocityFrame) -> (Vector3, Vector3) {
    let k = A * C * B.sin();
    match frame {
        VelocityFrame::Space => (
            Vector3::new(
                C * B.sin() * (A * t).cos(),
                C * B.sin() * (A * t).sin(),
                A + C * B.cos(),
            ),
            Vector3::new(-k * (A * t).sin(), k * (A * t).cos(), 0.0),
        ),
        VelocityFrame::Body => (
            Vector3::new(
                -A * B.sin() * (C * t).cos(),
                A * B.sin() * (C * t).sin(),
                C + A * B.cos(),
            ),
            Vector3::new(k * (C * t).sin(), k * (C * t).cos(), 0.0),
        ),
    }
}

#[test]
fn rates_of_the_fit_match_the_closed_form() {
    // Uneven times, 2 ms apart on average.
    let mut rng = Rng(3);
    let mut t = 0.0;
    let times: Vec<f64> = (0..200)
        .map(|_| {
            t += 0.002 * rng.range(0.7, 1.3);
            t
        })
        .collect();
    let qs: Vec<UnitQuaternion> = times.iter().map(|&t| rotation(t)).collect();
    let plain = smooth(&times, &qs, 4, 4).expect("valid");
    for frame in [VelocityFrame::Body, VelocityFrame::Space] {
        let s = smooth_with_rates(&times, &qs, 4, 4, frame).expect("valid");
        let (mut ew, mut ea) = (0.0_f64, 0.0_f64);
        for (i, si) in s.iter().enumerate() {
            // The rotations are smooth's, bit for bit.
            assert_eq!(si.rotation.to_wxyz(), plain[i].to_wxyz());
            let (w, a) = rates(times[i], frame);
            ew = ew.max((si.angular_velocity - w).norm());
            ea = ea.max((si.angular_acceleration - a).norm());
        }
        // Degree 4 over a window of 9 samples 2 ms apart: the fit's bias (measured 1.1e-11 in
        // the rate, 1.1e-8 in the acceleration, largest at the one-sided ends).
        assert!(ew < 1e-10, "{frame:?}: rate error {ew:e}");
        assert!(ea < 1e-7, "{frame:?}: acceleration error {ea:e}");
    }
}

#[test]
fn a_constant_rate_passes_exactly_and_noise_is_smoothed_out_of_the_rates() {
    let times: Vec<f64> = (0..100).map(|i| 0.01 * i as f64).collect();
    let w = Vector3::new(0.5, 0.2, -0.3);
    let q0 = UnitQuaternion::from_wxyz([0.9, 0.1, -0.3, 0.2]).expect("non-zero");
    let qs: Vec<UnitQuaternion> = times
        .iter()
        .map(|&t| q0 * UnitQuaternion::exp(w * t))
        .collect();
    let s = smooth_with_rates(&times, &qs, 3, 2, VelocityFrame::Body).expect("valid");
    for si in &s {
        assert!(
            (si.angular_velocity - w).norm() < 1e-12,
            "{:?}",
            si.angular_velocity
        );
        assert!(
            si.angular_acceleration.norm() < 1e-9,
            "{:?}",
            si.angular_acceleration
        );
    }
    let s = smooth_with_rates(&times, &qs, 3, 2, VelocityFrame::Space).expect("valid");
    for si in &s {
        assert!((si.angular_velocity - si.rotation * w).norm() < 1e-12);
    }
    // Noise of 1e-3 rad: the fit's rate is far closer to w than finite differences of the raw
    // samples are.
    let mut rng = Rng(17);
    let noisy: Vec<UnitQuaternion> = qs
        .iter()
        .map(|&q| q * UnitQuaternion::exp(rng.vector() * 1e-3))
        .collect();
    let raw = angular_velocity_from_samples(&times, &noisy, 2, VelocityFrame::Body).expect("valid");
    let s = smooth_with_rates(&times, &noisy, 10, 1, VelocityFrame::Body).expect("valid");
    let rms = |it: &mut dyn Iterator<Item = Vector3>| {
        let v: Vec<f64> = it.map(|e| (e - w).norm_squared()).collect();
        (v.iter().sum::<f64>() / v.len() as f64).sqrt()
    };
    let e_raw = rms(&mut raw.iter().copied());
    let e_fit = rms(&mut s.iter().map(|si| si.angular_velocity));
    assert!(e_fit < e_raw / 5.0, "fit {e_fit:e} raw {e_raw:e}");
}

#[test]
fn rates_need_a_slope_and_finite_numbers() {
    let times = [0.0, 1.0, 2.0];
    let q = UnitQuaternion::<f64>::identity();
    let e = smooth_with_rates(&times, &[q; 3], 1, 0, VelocityFrame::Body).unwrap_err();
    assert!(matches!(e, Error::Unsupported { .. }), "{e}");
    // The checks of smooth hold too.
    assert!(smooth_with_rates(&times, &[q; 2], 1, 1, VelocityFrame::Body).is_err());
    assert!(smooth_with_rates(&times, &[q; 3], 2, 1, VelocityFrame::Body).is_err());
    // Samples a subnormal time apart turning by 1 rad: the rate overflows, an error.
    let tiny = f64::from_bits(1);
    let times = [0.0, tiny, 2.0 * tiny];
    let qs = [0.0, 1.0, 2.0].map(|a| UnitQuaternion::exp(Vector3::new(0.0, 0.0, a)));
    let r = smooth_with_rates(&times, &qs, 1, 1, VelocityFrame::Body);
    assert!(matches!(r, Err(Error::TooLarge { .. })), "{r:?}");
    // At ordinary spacing the same turns give 1 rad per unit time.
    let s = smooth_with_rates(&[0.0, 1.0, 2.0], &qs, 1, 1, VelocityFrame::Body).expect("valid");
    assert!(
        s.iter()
            .all(|si| (si.angular_velocity.z - 1.0).abs() < 1e-15)
    );
    // f32 works the same.
    let qs32: Vec<UnitQuaternion<f32>> = qs.iter().map(|q| q.cast()).collect();
    let s =
        smooth_with_rates(&[0.0_f32, 1.0, 2.0], &qs32, 1, 1, VelocityFrame::Space).expect("valid");
    assert!(
        s.iter()
            .all(|si| (si.angular_velocity.z - 1.0).abs() < 1e-6)
    );
}
