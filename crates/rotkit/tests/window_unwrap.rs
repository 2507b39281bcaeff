//! Derivatives from samples whose finite-difference window turns by more than pi: the logs
//! `log(q_i^-1 q_j)` are unwrapped along the window (each the branch nearest its neighbour
//! towards `i`), so constant rates stay exact whatever the span, as long as consecutive samples
//! are less than pi apart. Rotations (`angular_velocity_from_samples`, `smooth`), SE(3)
//! (`twist_from_samples`), and the interval-based `differentiate` of SO(3), SE(2), SE(3)
//! (which never needed it: a check that it stays so).

use proptest::prelude::*;
use rotkit::rigid::calculus::{integrate, twist_from_samples};
use rotkit::uses::motion::angular_velocity_from_samples;
use rotkit::uses::smooth::{smooth, smooth_with_rates};
use rotkit::{
    Displacement2, Displacement3, Twist2, Twist3, UnitQuaternion, Vector3, VelocityFrame,
};

const FRAMES: [VelocityFrame; 2] = [VelocityFrame::Body, VelocityFrame::Space];

/// A unit direction from a cube sample (`None` too near the origin).
fn direction(v: [f64; 3]) -> Option<Vector3> {
    let v = Vector3::from_array(v);
    let n = v.norm();
    (n > 1e-3).then(|| v / n)
}

/// Times from the step angles `steps` (rad) at the rate `rate` (rad per unit time).
fn times_of(steps: &[f64], rate: f64) -> Vec<f64> {
    let mut t = vec![0.0];
    for s in steps {
        t.push(t.last().unwrap() + s / rate);
    }
    t
}

/// Step angles: a base in `[0.2, 2.5]` rad times factors in `[0.4, 1]` (uneven, within a factor
/// 2.5 of each other: far more uneven windows amplify rounding by their weights, unwrapped or
/// not).
fn step_angles() -> impl Strategy<Value = Vec<f64>> {
    (0.2..2.5f64, prop::collection::vec(0.4..1.0f64, 5..10))
        .prop_map(|(b, f)| f.into_iter().map(|x| b * x).collect())
}

/// The tolerance factor for windows with a sample near whole turns (not 0) from the centre: the
/// axis of a near-identity relative rotation, and so the unwrapped `2 pi m n`, is only known to
/// about `eps / residual`; for SE(3) that tilt is then multiplied by `V^-1`, of size about
/// `2 pi / residual`: `(c / residual)^power` with `(c, power)` = (1e-3, 1) for rotations,
/// (0.05, 2) for displacements (measured: 1e-11 at a residual of 0.015 rad). 1 elsewhere.
fn full_turn_factor(times: &[f64], rate: f64, order: usize, (c, power): (f64, i32)) -> f64 {
    let n = times.len();
    let width = order + 1;
    let mut resid = f64::INFINITY;
    for i in 0..n {
        let start = i.saturating_sub(width / 2).min(n - width);
        for j in start..start + width {
            let a = rate * (times[j] - times[i]).abs();
            let m = (a / std::f64::consts::TAU).round();
            if m >= 1.0 {
                resid = resid.min((a - m * std::f64::consts::TAU).abs());
            }
        }
    }
    (c / resid).powi(power).max(1.0)
}

/// The angle spanned by the widest order-4 window (four consecutive steps).
fn widest_window(steps: &[f64]) -> f64 {
    steps
        .windows(4)
        .map(|w| w.iter().sum::<f64>())
        .fold(0.0, f64::max)
}

fn rotate(start: UnitQuaternion, w: Vector3, t: f64, frame: VelocityFrame) -> UnitQuaternion {
    match frame {
        VelocityFrame::Body => start * UnitQuaternion::exp(w * t),
        VelocityFrame::Space => UnitQuaternion::exp(w * t) * start,
    }
}

/// The right Jacobian `J_r(u) x = x - (1 - cos t)/t^2 (u x x) + (t - sin t)/t^3 u x (u x x)`:
/// `d/dt exp(u(t)) = exp(u) (J_r(u) u')^`, the body angular velocity (any |u|, |u| > 0.1 here).
fn right_jacobian_apply(u: Vector3, x: Vector3) -> Vector3 {
    let t = u.norm();
    if t == 0.0 {
        return x;
    }
    let a = (1.0 - t.cos()) / (t * t);
    let b = (t - t.sin()) / (t * t * t);
    x - u.cross(x) * a + u.cross(u.cross(x)) * b
}

#[test]
fn the_regression_case_the_issue_reported() {
    // tests/se3_uses.proptest-regressions: 2.996 rad/s about z, a one-sided order-4 window
    // spanning 3.4 rad; the twist was 7.06 rad/s.
    let xi = Twist3::new(Vector3::new(0.0, 0.0, 2.9962020751419884), Vector3::ZERO);
    let dts = [
        0.01,
        0.2895306121846108,
        0.25577175528768353,
        0.29021185178738684,
        0.22680362299981788,
    ];
    let times = times_of(&dts, 1.0);
    for frame in FRAMES {
        let ds: Vec<Displacement3> = times
            .iter()
            .map(|&t| integrate(Displacement3::identity(), xi, t, frame).unwrap())
            .collect();
        for order in [2, 4] {
            for r in twist_from_samples(&times, &ds, order, frame).unwrap() {
                assert!((r - xi).max_abs() < 1e-14, "order {order}: {r:?}");
            }
        }
        let qs: Vec<UnitQuaternion> = ds.iter().map(|d| d.rotation()).collect();
        for order in [2, 4] {
            for r in angular_velocity_from_samples(&times, &qs, order, frame).unwrap() {
                assert!((r - xi.angular).norm() < 1e-14, "order {order}: {r:?}");
            }
        }
    }
}

#[test]
fn a_window_of_nearly_two_turns_at_order_four() {
    // Steps of 2.5 rad (less than pi): the one-sided windows span 10 rad, more than 1.5 turns.
    let w = Vector3::new(0.0, 3.0, 4.0); // 5 rad/s
    let times = times_of(&[2.5; 8], 5.0);
    let start = UnitQuaternion::exp(Vector3::new(0.3, -1.0, 2.0));
    for frame in FRAMES {
        let qs: Vec<UnitQuaternion> = times.iter().map(|&t| rotate(start, w, t, frame)).collect();
        for order in [2, 4] {
            for r in angular_velocity_from_samples(&times, &qs, order, frame).unwrap() {
                assert!((r - w).norm() < 1e-12 * 5.0, "order {order}: {r:?}");
            }
        }
    }
}

#[test]
fn rates_from_non_constant_motion_converge_at_the_order() {
    // u(t) = b t + a t^2 (q = exp(u)): w_b = J_r(u) u', w_s = q w_b, at 13.6 rad/s. Steps
    // alternate h and 0.6 h, so each window scales exactly with h; measured at t = 0 (the
    // one-sided window: 1.6 h for order 2, 3.2 h for order 4) and at t = 0.8 (centred). At
    // h = 0.2 (order 2) and 0.1 (order 4) the one-sided windows span 4.4 rad: the old code was
    // off there by 11.8 and 90 rad/s.
    let b = Vector3::new(2.0, -6.0, 12.0);
    let a = Vector3::new(1.5, 1.0, -0.5);
    let u = |t: f64| b * t + a * (t * t);
    let du = |t: f64| b + a * (2.0 * t);
    for frame in FRAMES {
        for (order, hs, bound) in [
            (2, [0.2, 0.1, 0.05, 0.025f64], 0.05),
            (4, [0.1, 0.05, 0.025, 0.0125f64], 0.01),
        ] {
            let mut errors = Vec::new();
            for h in hs {
                let pairs = (0.5 / h).round() as usize; // t = 0.8 at sample 2 pairs
                let mut times = vec![0.0];
                for k in 0..4 * pairs {
                    let step = if k % 2 == 0 { h } else { 0.6 * h };
                    times.push(times.last().unwrap() + step);
                }
                let qs: Vec<UnitQuaternion> =
                    times.iter().map(|&t| UnitQuaternion::exp(u(t))).collect();
                let rates = angular_velocity_from_samples(&times, &qs, order, frame).unwrap();
                let mut worst: f64 = 0.0;
                for k in [0, 2 * pairs] {
                    let t = times[k];
                    let wb = right_jacobian_apply(u(t), du(t));
                    let exact = match frame {
                        VelocityFrame::Body => wb,
                        VelocityFrame::Space => qs[k] * wb,
                    };
                    let e = (rates[k] - exact).norm();
                    assert!(e.is_finite(), "{rates:?}");
                    worst = worst.max(e);
                }
                errors.push(worst);
            }
            // Halving the step divides the error by about 2^order (at least 0.6 of it) on the
            // finer steps; on the coarsest, whose windows span more than pi, the error stays
            // that of an unresolved but unwrapped motion (below `bound`, not radians per second).
            let gain = 0.6 * f64::powi(2.0, order as i32);
            for k in 1..3 {
                assert!(
                    errors[k] / errors[k + 1] > gain,
                    "order {order}: {errors:?}"
                );
            }
            assert!(errors[0] < bound, "order {order}: {errors:?}");
        }
    }
}

#[test]
fn smoothing_passes_a_constant_rate_through_a_window_of_more_than_pi() {
    // 8 rad/s, steps of 0.8 rad; half_window 3 spans 4.8 rad.
    let w = Vector3::new(8.0, 0.0, 0.0);
    let times: Vec<f64> = (0..20).map(|i| 0.1 * i as f64).collect();
    let qs: Vec<UnitQuaternion> = times.iter().map(|&t| UnitQuaternion::exp(w * t)).collect();
    let s = smooth(&times, &qs, 3, 2).unwrap();
    assert!(s.iter().zip(&qs).all(|(a, b)| a.angle_to(*b) < 1e-12));
    for r in smooth_with_rates(&times, &qs, 3, 2, VelocityFrame::Body).unwrap() {
        assert!(
            (r.angular_velocity - w).norm() < 1e-11,
            "{:?}",
            r.angular_velocity
        );
        assert!(
            r.angular_acceleration.norm() < 1e-10,
            "{:?}",
            r.angular_acceleration
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn constant_angular_velocity_is_exact_over_any_window(
        axis in prop::array::uniform3(-1.0..1.0f64),
        rate in 0.5..8.0f64,
        start in prop::array::uniform3(-2.0..2.0f64),
        steps in step_angles(),
    ) {
        let Some(n) = direction(axis) else { return Ok(()) };
        let w = n * rate;
        let times = times_of(&steps, rate);
        let start = UnitQuaternion::exp(Vector3::from_array(start));
        for frame in FRAMES {
            let qs: Vec<UnitQuaternion> = times.iter().map(|&t| rotate(start, w, t, frame)).collect();
            for order in [2, 4] {
                let rates = angular_velocity_from_samples(&times, &qs, order, frame).unwrap();
                let tol = 1e-12 * rate * full_turn_factor(&times, rate, order, (1e-3, 1));
                for r in &rates {
                    prop_assert!((*r - w).norm() < tol,
                        "order {} {:?}: {:?} vs {:?} (widest window {} rad)", order, frame, r, w, widest_window(&steps));
                }
            }
        }
    }

    #[test]
    fn constant_twist_is_exact_over_any_window(
        axis in prop::array::uniform3(-1.0..1.0f64),
        rate in 0.5..8.0f64,
        linear in prop::array::uniform3(-5.0..5.0f64),
        start in (prop::array::uniform3(-2.0..2.0f64), prop::array::uniform3(-10.0..10.0f64)),
        steps in step_angles(),
    ) {
        let Some(n) = direction(axis) else { return Ok(()) };
        let xi = Twist3::new(n * rate, Vector3::from_array(linear));
        let times = times_of(&steps, rate);
        let start = Displacement3::exp(Twist3::new(Vector3::from_array(start.0), Vector3::from_array(start.1)));
        for frame in FRAMES {
            let ds: Vec<Displacement3> = times.iter().map(|&t| integrate(start, xi, t, frame).unwrap()).collect();
            for order in [2, 4] {
                let rates = twist_from_samples(&times, &ds, order, frame).unwrap();
                for r in &rates {
                    // Relative to the twist and, in the space frame, the lever arm of the start.
                    let scale = xi.max_abs() * (1.0 + start.translation().norm()) * full_turn_factor(&times, rate, order, (0.05, 2));
                    prop_assert!((*r - xi).max_abs() < 1e-12 * scale,
                        "order {} {:?}: {:?} vs {:?} (widest window {} rad)", order, frame, r, xi, widest_window(&steps));
                }
            }
        }
    }

    #[test]
    fn interval_differentiation_is_exact_for_steps_up_to_three_radians(
        rate in 0.5..8.0f64,
        lin in (-5.0..5.0f64, -5.0..5.0f64),
        steps in prop::collection::vec(0.05..3.0f64, 2..10),
    ) {
        // SE(2) (and SE(3), SO(3) through the same generic code): each interval's log only.
        let xi = Twist2::new(lin.0, lin.1, rate);
        let times = times_of(&steps, rate);
        for frame in FRAMES {
            let start = Displacement2::from_pose(1.0, -2.0, 0.7).unwrap();
            let samples: Vec<(f64, Displacement2)> = times
                .iter()
                .map(|&t| (t, rotkit::planar::calculus::integrate(start, xi, t, frame)))
                .collect();
            let mut out = vec![Twist2::ZERO; samples.len()];
            rotkit::planar::calculus::differentiate(&samples, frame, &mut out).unwrap();
            for o in &out {
                prop_assert!((*o - xi).to_array().iter().all(|e| e.abs() < 1e-12 * 10.0 * (1.0 + rate)), "{:?} vs {:?}", o, xi);
            }
        }
    }
}
