//! Property tests (proptest) for planar rotations and displacements: every round trip between
//! the forms, the group laws, the frame and adjoint identities, interpolation, the means,
//! calculus and sampling, and the errors (bad input never panics and never gives NaN).
//!
//! Distances are measured in f64 from the stored values: angles by the wrapped difference,
//! translations relative to the size of the numbers involved. Strategies mix uniform draws with
//! docs/CONVENTIONS.md's hard inputs: angles `10^-k` and `pi - 10^-k` for `k` up to 17, exactly 0, pi/2 and
//! the double nearest pi, angles outside `(-pi, pi]`.

use core::f64::consts::{FRAC_PI_2, PI};
use proptest::prelude::*;
use rotkit::planar::calculus::{differentiate, integrate, integrate_steps, velocity};
use rotkit::planar::mean::{chordal_mean, circular_mean, group_mean, intrinsic_mean, smooth};
use rotkit::{Displacement2, Error, Pole, Rotation2, Twist2, Vector2, VelocityFrame};

// ---- measures ---------------------------------------------------------------------------

const EPS: f64 = f64::EPSILON;

/// The wrapped difference of two angles, in `[0, pi]`.
fn angle_dist(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d)
}

fn vdist(a: Vector2, b: Vector2) -> f64 {
    (a - b).norm()
}

/// Angle distance, and translation distance over `1 + |t|`.
fn dist(a: &Displacement2, b: &Displacement2) -> (f64, f64) {
    let scale = 1.0 + a.translation().norm().max(b.translation().norm());
    (
        angle_dist(a.angle(), b.angle()),
        vdist(a.translation(), b.translation()) / scale,
    )
}

fn assert_close(a: &Displacement2, b: &Displacement2, tol: f64, what: &str) {
    let (da, dt) = dist(a, b);
    assert!(
        da <= tol && dt <= tol,
        "{what}: {a:?} vs {b:?}: angle {:.2} eps, translation {:.2} eps",
        da / EPS,
        dt / EPS
    );
}

fn twist_close(a: Twist2, b: Twist2, tol: f64, what: &str) {
    let scale = 1.0 + a.linear().norm().max(b.linear().norm());
    let dv = vdist(a.linear(), b.linear()) / scale;
    let dw = (a.omega - b.omega).abs() / (1.0 + a.omega.abs());
    assert!(dv <= tol && dw <= tol, "{what}: {a:?} vs {b:?}");
}

// ---- strategies -------------------------------------------------------------------------

fn hard_angle() -> impl Strategy<Value = f64> {
    (0..=17i32, any::<bool>(), 0..5u8).prop_map(|(k, neg, kind)| {
        let e = 10f64.powi(-k);
        let a = match kind {
            0 => e,
            1 => PI - e,
            2 => PI + e,
            3 => 2.0 * PI - e,
            _ => [0.0, FRAC_PI_2, PI, 1e-300][k as usize % 4],
        };
        if neg { -a } else { a }
    })
}

fn angle() -> impl Strategy<Value = f64> {
    prop_oneof![3 => -10.0..10.0f64, 2 => hard_angle()]
}

fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![4 => -100.0..100.0f64, 1 => Just(0.0), 1 => -1e-6..1e-6f64]
}

fn vec2() -> impl Strategy<Value = Vector2> {
    (coord(), coord()).prop_map(|(x, y)| Vector2::new(x, y))
}

fn displacement() -> impl Strategy<Value = Displacement2> {
    (coord(), coord(), angle()).prop_map(|(x, y, t)| Displacement2::from_pose(x, y, t).unwrap())
}

/// Displacements whose angles lie within `spread` of `base` (for the means).
fn cluster(n: usize, spread: f64) -> impl Strategy<Value = Vec<Displacement2>> {
    (
        -PI..PI,
        prop::collection::vec((coord(), coord(), -1.0..1.0f64), 1..=n),
    )
        .prop_map(move |(base, v)| {
            v.into_iter()
                .map(|(x, y, u)| Displacement2::from_pose(x, y, base + spread * u).unwrap())
                .collect()
        })
}

fn twist() -> impl Strategy<Value = Twist2> {
    (
        coord(),
        coord(),
        prop_oneof![-3.1..3.1f64, hard_angle().prop_map(|a| a.clamp(-3.1, 3.1))],
    )
        .prop_map(|(x, y, w)| Twist2::new(x, y, w))
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 512,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    // ---- round trips between the forms ----

    #[test]
    fn pose_round_trip(dx in coord(), dy in coord(), theta in angle()) {
        let d = Displacement2::from_pose(dx, dy, theta).unwrap();
        let [x, y, t] = d.to_pose();
        prop_assert_eq!((x, y), (dx, dy));
        prop_assert!((-PI..=PI).contains(&t)); // -PI is the double just above -pi
        prop_assert!(angle_dist(t, theta) <= 2.0 * EPS * (1.0 + theta.abs()));
        let again = Displacement2::from_pose(x, y, t).unwrap();
        assert_close(&again, &d, 4.0 * EPS, "pose again");
    }

    #[test]
    fn homogeneous_round_trip(d in displacement()) {
        let h = d.to_homogeneous();
        prop_assert_eq!(h[2], [0.0, 0.0, 1.0]);
        let back = Displacement2::from_homogeneous(h).unwrap();
        assert_close(&back, &d, 2.0 * EPS, "homogeneous");
        prop_assert_eq!(Displacement2::from_homogeneous_unchecked(h), d);
        let m: rotkit::Matrix3 = d.into();
        prop_assert_eq!(Displacement2::try_from(m).unwrap().translation(), d.translation());
    }

    #[test]
    fn pole_round_trip(d in displacement()) {
        match d.to_pole().unwrap() {
            Pole::Translation(t) => {
                prop_assert!(d.is_translation());
                prop_assert_eq!(t, d.translation());
                prop_assert_eq!(Displacement2::from_pole(Pole::Translation(t)).unwrap(), d);
            }
            Pole::Rotation { center, angle } => {
                prop_assert!(!d.is_translation());
                prop_assert!((-PI..=PI).contains(&angle) && angle != 0.0);
                // The center is fixed, to its own size.
                let moved = d.transform_point(center);
                prop_assert!(
                    vdist(moved, center) <= 8.0 * EPS * (center.norm() + d.translation().norm()),
                    "{:?} moves its center {:?} to {:?}", d, center, moved
                );
                let back = Displacement2::from_pole(Pole::Rotation { center, angle }).unwrap();
                let (da, _) = dist(&back, &d);
                prop_assert!(da <= 2.0 * EPS);
                let dt = vdist(back.translation(), d.translation());
                prop_assert!(dt <= 8.0 * EPS * d.translation().norm().max(f64::MIN_POSITIVE),
                    "{:?} -> {:?}: {:.2} eps", d, back, dt / EPS / d.translation().norm());
            }
        }
    }

    #[test]
    fn pose_about_round_trip(d in displacement(), o in vec2()) {
        let [dx, dy, theta] = d.to_pose_about(o);
        let back = Displacement2::from_pose_about(o, dx, dy, theta).unwrap();
        let scale = 1.0 + d.translation().norm() + 2.0 * o.norm();
        let (da, _) = dist(&back, &d);
        prop_assert!(da <= 2.0 * EPS);
        prop_assert!(vdist(back.translation(), d.translation()) <= 8.0 * EPS * scale);
        // The point at O moves by exactly (dx, dy).
        let moved = d.transform_point(o) - o;
        prop_assert!(vdist(moved, Vector2::new(dx, dy)) <= 8.0 * EPS * scale);
        // About the origin it is the plain pose.
        let [x0, y0, t0] = d.to_pose_about(Vector2::ZERO);
        prop_assert_eq!([x0, y0, t0], d.to_pose());
    }

    #[test]
    fn log_exp_round_trip(d in displacement()) {
        let xi = d.log();
        prop_assert!(xi.is_finite());
        prop_assert!((-PI..=PI).contains(&xi.omega));
        let back = Displacement2::exp(xi);
        assert_close(&back, &d, 8.0 * EPS, "exp(log d)");
    }

    #[test]
    fn exp_log_round_trip(xi in twist()) {
        let back = Displacement2::exp(xi).log();
        twist_close(back, xi, 8.0 * EPS, "log(exp xi)");
        prop_assert_eq!(xi.exp(), Displacement2::exp(xi));
    }

    #[test]
    fn exp_is_a_one_parameter_group(xi in twist(), s in -1.0..1.0f64, t in -1.0..1.0f64) {
        let a = Displacement2::exp(xi * s) * Displacement2::exp(xi * t);
        let b = Displacement2::exp(xi * (s + t));
        // The two halves may nearly cancel: errors scale with |v|, not with the result.
        assert_close(&a, &b, 16.0 * EPS * (1.0 + xi.linear().norm()), "exp(s xi) exp(t xi)");
        // The instantaneous center stays fixed along the motion.
        if let Some(c) = xi.instantaneous_center() {
            let moved = Displacement2::exp(xi * s).transform_point(c);
            prop_assert!(vdist(moved, c) <= 16.0 * EPS * (1.0 + c.norm()));
        }
    }

    #[test]
    fn rotation_forms(theta in angle(), k in 0.5..3.0f64) {
        let r = Rotation2::from_angle(theta);
        let [c, s] = r.to_cos_sin();
        prop_assert!(angle_dist(Rotation2::from_cos_sin(c * k, s * k).unwrap().angle(), r.angle()) <= 2.0 * EPS);
        let m = Rotation2::from_rows(r.to_rows()).unwrap();
        prop_assert!(angle_dist(m.angle(), r.angle()) <= 2.0 * EPS);
        prop_assert_eq!(Rotation2::from_rows_unchecked(r.to_rows()), r);
        prop_assert!(angle_dist(r.inverse().angle(), -theta) <= 4.0 * EPS * (1.0 + theta.abs()));
        prop_assert!(angle_dist(Rotation2::exp(r.log()).angle(), r.angle()) <= 2.0 * EPS);
    }

    // ---- the group ----

    #[test]
    fn composition_acts_in_order(a in displacement(), b in displacement(), p in vec2()) {
        let scale = 1.0 + p.norm() + a.translation().norm() + b.translation().norm();
        let both = b * a;
        prop_assert_eq!(a.then(b), both);
        prop_assert!(vdist(both.transform_point(p), b.transform_point(a.transform_point(p))) <= 8.0 * EPS * scale);
        prop_assert!(vdist(both * p, b * (a * p)) <= 8.0 * EPS * scale);
        // The product of the homogeneous matrices.
        let m = (b.to_matrix3() * a.to_matrix3()).to_rows();
        let h = both.to_homogeneous();
        for i in 0..3 {
            for j in 0..3 {
                prop_assert!((m[i][j] - h[i][j]).abs() <= 4.0 * EPS * scale);
            }
        }
        let mut c = b;
        c *= a;
        prop_assert_eq!(c, both);
    }

    #[test]
    fn associativity_and_inverse(a in displacement(), b in displacement(), c in displacement()) {
        assert_close(&((a * b) * c), &(a * (b * c)), 16.0 * EPS * 100.0, "associativity");
        assert_close(&(a * a.inverse()), &Displacement2::identity(), 8.0 * EPS * 100.0, "a a^-1");
        assert_close(&(a.inverse() * a), &Displacement2::identity(), 8.0 * EPS * 100.0, "a^-1 a");
    }

    #[test]
    fn vectors_are_not_translated(d in displacement(), p in vec2(), q in vec2()) {
        let scale = 1.0 + p.norm() + q.norm() + d.translation().norm();
        let v = d.transform_vector(p - q);
        prop_assert!(vdist(v, d.transform_point(p) - d.transform_point(q)) <= 8.0 * EPS * scale);
        prop_assert!(vdist(d.inverse_transform_vector(v), p - q) <= 8.0 * EPS * scale);
        prop_assert!(vdist(d.inverse_transform_point(d.transform_point(p)), p) <= 8.0 * EPS * scale);
        let mut pts = [p, q];
        d.transform_points(&mut pts);
        prop_assert_eq!(pts, [d.transform_point(p), d.transform_point(q)]);
        let mut out = [Vector2::ZERO; 2];
        d.transform_points_into(&[p, q], &mut out).unwrap();
        prop_assert_eq!(out, pts);
    }

    #[test]
    fn frames(d in displacement(), a_b in displacement(), p in vec2()) {
        // ^A D ^A p = ^A_B D (^B D (^B_A D ^A p))
        let in_a = d.in_frame(a_b);
        let lhs = in_a.transform_point(p);
        let rhs = a_b.transform_point(d.transform_point(a_b.inverse_transform_point(p)));
        let scale = 1.0 + p.norm() + 2.0 * a_b.translation().norm() + d.translation().norm();
        prop_assert!(vdist(lhs, rhs) <= 16.0 * EPS * scale);
        // Conjugation keeps the angle.
        prop_assert!(angle_dist(in_a.angle(), d.angle()) <= 4.0 * EPS);
    }

    #[test]
    fn adjoint(d in displacement(), xi in twist()) {
        let ad = d.adjoint();
        let by_matrix = ad * rotkit::Vector3::new(xi.vx, xi.vy, xi.omega);
        let by_fn = d.transform_twist(xi);
        let scale = 1.0 + xi.linear().norm() + xi.omega.abs() * d.translation().norm();
        prop_assert!(vdist(Vector2::new(by_matrix.x, by_matrix.y), by_fn.linear()) <= 4.0 * EPS * scale);
        prop_assert_eq!(by_matrix.z, by_fn.omega);
        let lhs = d * Displacement2::exp(xi) * d.inverse();
        let rhs = Displacement2::exp(by_fn);
        let scale = 1.0 + d.translation().norm();
        let (da, dt) = dist(&lhs, &rhs);
        prop_assert!(da <= 16.0 * EPS && dt <= 64.0 * EPS * scale, "{:?} {:?}", lhs, rhs);
    }

    // ---- interpolation ----

    #[test]
    fn interpolation_endpoints_and_pole(a in displacement(), b in displacement(), s in 0.0..1.0f64) {
        let tol = 64.0 * EPS * (1.0 + a.translation().norm() + b.translation().norm());
        assert_close(&a.interpolate(b, 0.0), &a, tol, "s = 0");
        let rel = b * a.inverse();
        if rel.angle().abs() < 3.0 {
            assert_close(&a.interpolate(b, 1.0), &b, tol, "s = 1");
            // The screw path: the relative displacement's pole stays fixed all along.
            if let Ok(Pole::Rotation { center, .. }) = rel.to_pole() {
                if center.norm() < 1e6 {
                    let m = a.interpolate(b, s) * a.inverse();
                    prop_assert!(vdist(m.transform_point(center), center) <= tol * (1.0 + center.norm()));
                    // With the origin at the pole, interpolate_about is the screw path.
                    let about = a.interpolate_about(b, s, center);
                    assert_close(&about, &a.interpolate(b, s), tol * (1.0 + center.norm()), "about the pole");
                }
            }
            // The body form a exp(s log(a^-1 b)) is the same path.
            let body = a * (a.inverse() * b).powf(s);
            assert_close(&body, &a.interpolate(b, s), tol * 4.0, "body form");
        }
    }

    #[test]
    fn interpolation_about_an_origin(a in displacement(), b in displacement(), s in 0.0..1.0f64, o in vec2()) {
        let tol = 64.0 * EPS * (1.0 + a.translation().norm() + b.translation().norm() + o.norm());
        let m = a.interpolate_about(b, s, o);
        assert_close(&a.interpolate_about(b, 0.0, o), &a, tol, "about, s = 0");
        if (b * a.inverse()).angle().abs() < 3.0 {
            assert_close(&a.interpolate_about(b, 1.0, o), &b, tol, "about, s = 1");
        }
        // The body point that starts at O moves on a straight line.
        let p = a.inverse_transform_point(o);
        let expected = o.lerp(b.transform_point(p), s);
        prop_assert!(vdist(m.transform_point(p), expected) <= tol * 4.0);
        // lerp is interpolate_about with O at a's translation.
        assert_close(&a.lerp(b, s), &a.interpolate_about(b, s, a.translation()), tol * 4.0, "lerp");
        let r = a.rotation().slerp(b.rotation(), s);
        prop_assert!(angle_dist(m.angle(), r.angle()) <= 8.0 * EPS);
    }

    // ---- means ----

    #[test]
    fn mean_of_copies_is_the_item(d in displacement(), n in 1usize..6) {
        let v = vec![d; n];
        let tol = 16.0 * EPS * 100.0;
        assert_close(&chordal_mean(&v, None).unwrap(), &d, tol, "chordal");
        assert_close(&group_mean(&v, None).unwrap(), &d, tol, "group");
    }

    #[test]
    fn chordal_mean_is_left_invariant(v in cluster(6, 1.0), g in displacement()) {
        let m = chordal_mean(&v, None).unwrap();
        let gv: Vec<_> = v.iter().map(|d| g * *d).collect();
        let gm = chordal_mean(&gv, None).unwrap();
        assert_close(&gm, &(g * m), 1e-12, "chordal, left");
    }

    #[test]
    fn group_mean_is_bi_invariant(v in cluster(6, 1.2), g in displacement(), h in displacement()) {
        let m = group_mean(&v, None).unwrap();
        let ghv: Vec<_> = v.iter().map(|d| g * *d * h).collect();
        let ghm = group_mean(&ghv, None).unwrap();
        assert_close(&ghm, &(g * m * h), 1e-10, "group, both sides");
        // The defining condition: sum log(m^-1 d_i) = 0.
        let sum = v.iter().fold(Twist2::ZERO, |s, d| s + (m.inverse() * *d).log());
        let scale = 1.0 + v.iter().map(|d| d.translation().norm()).fold(0.0, f64::max);
        prop_assert!(sum.linear().norm() <= 1e-11 * scale && sum.omega.abs() <= 1e-12, "{:?}", sum);
    }

    #[test]
    fn weights(v in cluster(5, 1.0), extra in displacement()) {
        // A zero weight ignores its item; equal weights are the unweighted mean.
        let mut with = v.clone();
        with.push(extra);
        let mut w = vec![2.5; v.len()];
        w.push(0.0);
        let tol = 1e-12;
        assert_close(&group_mean(&with, Some(&w)).unwrap(), &group_mean(&v, None).unwrap(), tol, "group weights");
        assert_close(&chordal_mean(&with, Some(&w)).unwrap(), &chordal_mean(&v, None).unwrap(), tol, "chordal weights");
        // Huge weights do not overflow.
        let big = vec![1e308; v.len()];
        assert_close(&group_mean(&v, Some(&big)).unwrap(), &group_mean(&v, None).unwrap(), tol, "huge weights");
    }

    #[test]
    fn rotation_means(base in -PI..PI, u in prop::collection::vec(-1.0..1.0f64, 1..8)) {
        let r: Vec<_> = u.iter().map(|x| Rotation2::from_angle(base + 1.2 * x)).collect();
        let exact = base + 1.2 * u.iter().sum::<f64>() / u.len() as f64;
        let m = intrinsic_mean(&r, None).unwrap();
        prop_assert!(angle_dist(m.angle(), exact) <= 1e-14);
        let c = circular_mean(&r, None).unwrap();
        prop_assert!(angle_dist(c.angle(), exact) <= 0.5);
    }

    // ---- calculus ----

    #[test]
    fn differentiate_constant_twists(xi in twist(), d0 in displacement(), h in prop::collection::vec(0.01..0.3f64, 1..6)) {
        let xi = Twist2::new(xi.vx, xi.vy, xi.omega.clamp(-3.0, 3.0));
        let mut t = 0.0;
        let mut samples = vec![(0.0, d0)];
        for dt in &h {
            t += dt;
            samples.push((t, d0 * Displacement2::exp(xi * t)));
        }
        let mut out = vec![Twist2::ZERO; samples.len()];
        differentiate(&samples, VelocityFrame::Body, &mut out).unwrap();
        for o in &out {
            twist_close(*o, xi, 1e-11 * (1.0 + d0.translation().norm()), "body twist");
        }
        // The same motion as a space twist.
        differentiate(&samples, VelocityFrame::Space, &mut out).unwrap();
        let xs = d0.transform_twist(xi);
        for o in &out {
            twist_close(*o, xs, 1e-10 * (1.0 + d0.translation().norm()).powi(2), "space twist");
        }
        // Integrating it back reaches the last sample.
        let end = integrate(d0, xi, t, VelocityFrame::Body);
        assert_close(&end, &samples.last().unwrap().1, 1e-12 * (1.0 + d0.translation().norm()), "integrate");
        let steps: Vec<_> = h.iter().map(|dt| (*dt, xi)).collect();
        let end2 = integrate_steps(d0, &steps, VelocityFrame::Body).unwrap();
        assert_close(&end2, &end, 1e-12 * (1.0 + d0.translation().norm()), "integrate_steps");
        let end3 = integrate(d0, xs, t, VelocityFrame::Space);
        assert_close(&end3, &end, 1e-10 * (1.0 + d0.translation().norm()).powi(2), "space integrate");
    }

    // ---- never a panic, never a NaN ----

    #[test]
    fn bad_numbers_are_errors_not_nans(bits in prop::array::uniform9(any::<u64>()), pick in prop::array::uniform9(0..4u8)) {
        let special = [f64::NAN, f64::INFINITY, -0.0, 1e308];
        let x: Vec<f64> = bits.iter().zip(pick).map(|(b, p)| {
            if p == 0 { special[(*b % 4) as usize] } else { f64::from_bits(*b) }
        }).collect();
        let finite_or_err = |d: Result<Displacement2, Error>| match d {
            // The log may overflow (|v| <= |t| pi / 2), but never to a NaN.
            Ok(d) => d.is_finite() && !d.log().to_array().iter().any(|x| x.is_nan()) && d.to_pole().map_or(true, |p| match p {
                Pole::Rotation { center, angle } => center.is_finite() && angle.is_finite(),
                Pole::Translation(t) => t.is_finite(),
            }),
            Err(_) => true,
        };
        prop_assert!(finite_or_err(Displacement2::from_pose(x[0], x[1], x[2])));
        prop_assert!(finite_or_err(Displacement2::from_rotation_about(Vector2::new(x[3], x[4]), x[5])));
        prop_assert!(finite_or_err(Displacement2::from_pose_about(Vector2::new(x[6], x[7]), x[0], x[1], x[8])));
        let rows = [[x[0], x[1], x[2]], [x[3], x[4], x[5]], [x[6], x[7], x[8]]];
        prop_assert!(finite_or_err(Displacement2::from_homogeneous(rows)));
        prop_assert!(finite_or_err(Displacement2::from_homogeneous_nearest(rows)));
        prop_assert!(finite_or_err(Displacement2::from_homogeneous_nearest([[x[0], x[1], 0.0], [x[3], x[4], 0.0], [0.0, 0.0, 1.0]])));
        if let Ok(r) = Rotation2::from_cos_sin(x[0], x[1]) {
            prop_assert!(r.is_finite() && r.angle().is_finite());
            prop_assert!((r.cos().hypot(r.sin()) - 1.0).abs() <= 2.0 * EPS);
        }
    }
}

// ---- fixed cases --------------------------------------------------------------------------

#[test]
fn errors_say_what_is_wrong() {
    let e = Displacement2::from_homogeneous([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]);
    assert_eq!(e, Err(Error::Reflection { determinant: -1.0 }));
    let e = Displacement2::from_homogeneous([[1.0, 0.0, 0.0], [0.0, 1.01, 0.0], [0.0, 0.0, 1.0]])
        .unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("column 2 has length 1.01"), "{msg}");
    let e = Displacement2::from_homogeneous([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1e-3, 1.0]])
        .unwrap_err();
    assert_eq!(e, Error::NotHomogeneous { deviation: 1e-3 });
    assert!(e.to_string().contains("1.000e-3"));
    assert!(matches!(
        Displacement2::from_homogeneous([[f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
        Err(Error::NotFinite { .. })
    ));
    assert!(matches!(
        Displacement2::from_homogeneous_nearest([[0.0; 3], [0.0; 3], [0.0, 0.0, 1.0]]),
        Err(Error::Singular { .. })
    ));
    assert!(Displacement2::from_pose(0.0, 0.0, f64::INFINITY).is_err());
    // A pole beyond the largest number.
    let far = Displacement2::from_pose(1e300, 0.0, 1e-10).unwrap();
    let e = far.to_pole().unwrap_err();
    assert!(matches!(e, Error::PoleOverflow { .. }));
    assert!(
        e.to_string().contains("beyond the largest finite number"),
        "{e}"
    );
    // ... but a tiny angle with a tiny translation is fine.
    let near = Displacement2::from_pose(1e-300, 0.0, 1e-300).unwrap();
    let Ok(Pole::Rotation { center, .. }) = near.to_pole() else {
        panic!()
    };
    assert!((center - Vector2::new(0.5e-300, 1.0)).norm() < 1e-15);
}

#[test]
fn mean_errors() {
    let none: [Displacement2; 0] = [];
    assert!(matches!(
        group_mean(&none, None),
        Err(Error::EmptyInput { .. })
    ));
    assert!(matches!(
        chordal_mean(&none, None),
        Err(Error::EmptyInput { .. })
    ));
    let d = [
        Displacement2::identity(),
        Displacement2::from_pose(1.0, 0.0, PI).unwrap(),
    ];
    assert!(matches!(
        chordal_mean(&d, None),
        Err(Error::MeanUndefined { .. })
    ));
    assert!(matches!(
        group_mean(&d, None),
        Err(Error::MeanUndefined { .. })
    ));
    assert_eq!(
        group_mean(&d, Some(&[0.0, 0.0])),
        Err(Error::ZeroTotalWeight)
    );
    assert_eq!(
        group_mean(&d, Some(&[1.0, -1.0])),
        Err(Error::BadWeight {
            index: 1,
            weight: -1.0
        })
    );
    assert!(matches!(
        group_mean(&d, Some(&[1.0])),
        Err(Error::WrongLength {
            expected: 2,
            got: 1,
            ..
        })
    ));
    assert!(matches!(
        group_mean(&d, Some(&[1.0, f64::NAN])),
        Err(Error::BadWeight { index: 1, .. })
    ));
    // One weight zero: the other item alone.
    assert_eq!(group_mean(&d, Some(&[0.0, 1.0])).unwrap().angle(), PI);
    let msg = chordal_mean(&d, None).unwrap_err().to_string();
    assert!(msg.contains("cancel"), "{msg}");
    // Angles spread around the whole circle have no intrinsic mean to converge to, or a
    // vanishing resultant: either way an error, never a made-up answer or a hang.
    let r: Vec<_> = (0..3)
        .map(|i| Rotation2::from_angle(2.0 * PI * i as f64 / 3.0))
        .collect();
    assert!(intrinsic_mean(&r, None).is_err());
}

#[test]
fn smoothing_damps_noise() {
    let samples: Vec<_> = (0..20)
        .map(|i| {
            let noise = if i % 2 == 0 { 0.05 } else { -0.05 };
            Displacement2::from_pose(i as f64, noise, 0.1 * i as f64 + noise).unwrap()
        })
        .collect();
    let mut out = vec![Displacement2::identity(); 20];
    smooth(&samples, 2, &mut out).unwrap();
    for (i, o) in out.iter().enumerate().take(18).skip(2) {
        assert!(angle_dist(o.angle(), 0.1 * i as f64) < 0.02, "{i}: {:?}", o);
    }
    let mut short = vec![Displacement2::identity(); 3];
    assert!(smooth(&samples, 1, &mut short).is_err());
}

#[test]
fn calculus_errors() {
    let d = Displacement2::identity();
    assert!(matches!(
        velocity(d, d, 0.0, VelocityFrame::Body),
        Err(Error::BadTimeStep { .. })
    ));
    let samples = [(0.0, d), (0.0, d)];
    let mut out = [Twist2::ZERO; 2];
    assert_eq!(
        differentiate(&samples, VelocityFrame::Body, &mut out),
        Err(Error::BadTimeStep {
            index: 1,
            step: 0.0
        })
    );
    assert!(differentiate(&samples[..1], VelocityFrame::Body, &mut out[..1]).is_err());
    assert!(integrate_steps(d, &[(-1.0, Twist2::ZERO)], VelocityFrame::Body).is_err());
    assert!(
        integrate_steps(
            d,
            &[(1.0, Twist2::new(f64::NAN, 0.0, 0.0))],
            VelocityFrame::Body
        )
        .is_err()
    );
}

#[test]
fn exact_special_values() {
    // -1 + 0i is +pi, with either sign of zero.
    assert_eq!(Rotation2::from_cos_sin(-1.0, -0.0).unwrap().angle(), PI);
    assert_eq!(Rotation2::from_cos_sin(-1.0, 0.0).unwrap().angle(), PI);
    // exp and log have exact limits at omega = 0.
    let d = Displacement2::exp(Twist2::new(3.0, -4.0, 0.0));
    assert_eq!(d.to_pose(), [3.0, -4.0, 0.0]);
    assert_eq!(d.log(), Twist2::new(3.0, -4.0, 0.0));
    // and at pi: v = (pi/2) J^T t... for t = (0, 2): v = (pi, 0).
    let h = Displacement2::from_pose(0.0, 2.0, PI).unwrap();
    let xi = h.log();
    assert!((xi.vx - PI).abs() < 4.0 * EPS && xi.vy.abs() < 4.0 * EPS && xi.omega == PI);
    // Tiny angles keep full relative accuracy in log.
    let tiny = Displacement2::from_pose(1.0, 0.0, 1e-17).unwrap().log();
    assert_eq!(tiny, Twist2::new(1.0, -5e-18, 1e-17));
}

#[test]
fn f32_works_too() {
    let d: Displacement2<f32> = Displacement2::from_pose(1.0, 2.0, 0.5).unwrap();
    let back = Displacement2::exp(d.log());
    assert!((back.translation() - d.translation()).norm() < 4.0 * f32::EPSILON * 3.0);
    let c: Displacement2<f32> = Displacement2::<f64>::from_pose(1.0, 2.0, 0.5)
        .unwrap()
        .cast();
    assert!((c.angle() - 0.5).abs() <= f32::EPSILON);
    let m = group_mean(&[d, d.inverse()], None).unwrap();
    assert!(m.angle().abs() < 4.0 * f32::EPSILON);
}

#[cfg(feature = "rand")]
#[test]
fn sampling_is_uniform_in_the_region() {
    use rand::{SeedableRng, distr::Distribution, rngs::StdRng};
    use rotkit::planar::sample::{UniformDisplacement2, UniformRotation2};
    let mut rng = StdRng::seed_from_u64(42);
    let n = 20000;
    let rect = UniformDisplacement2::in_rectangle(Vector2::new(-1.0, 2.0), Vector2::new(3.0, 4.0))
        .unwrap();
    let (mut c, mut s, mut t) = (0.0, 0.0, Vector2::ZERO);
    for _ in 0..n {
        let d: Displacement2 = rect.sample(&mut rng);
        let p = d.translation();
        assert!((-1.0..=3.0).contains(&p.x) && (2.0..=4.0).contains(&p.y));
        c += d.rotation().cos();
        s += d.rotation().sin();
        t += p;
    }
    let nf = n as f64;
    // Uniform angles: the mean of (cos, sin) is 0 (standard error 1/sqrt(2n) = 0.005).
    assert!((c / nf).abs() < 0.03 && (s / nf).abs() < 0.03, "{c} {s}");
    assert!(vdist(t / nf, Vector2::new(1.0, 3.0)) < 0.05);
    let disk = UniformDisplacement2::in_disk(Vector2::new(5.0, 5.0), 2.0).unwrap();
    let mut inner = 0;
    for _ in 0..n {
        let d: Displacement2 = disk.sample(&mut rng);
        let r = vdist(d.translation(), Vector2::new(5.0, 5.0));
        assert!(r <= 2.0 + 1e-12);
        if r < 1.0 {
            inner += 1;
        }
    }
    // A quarter of the area lies within half the radius.
    assert!((inner as f64 / nf - 0.25).abs() < 0.02, "{inner}");
    let r: Rotation2<f32> = UniformRotation2.sample(&mut rng);
    assert!(r.is_finite());
    assert!(UniformDisplacement2::in_disk(Vector2::ZERO, f64::NAN).is_err());
    assert!(
        UniformDisplacement2::in_rectangle(Vector2::new(0.0, 0.0), Vector2::new(-1.0, 1.0))
            .is_err()
    );
}
