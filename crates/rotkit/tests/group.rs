//! The Lie-group trait (`rotkit::group`): the group axioms for SO(3), SO(2) and SE(2), the
//! generic uses against each group's own functions, the SE(2) Jacobians against central
//! differences and the arbitrary-precision reference, in f64 and f32; and "one name, one
//! meaning" for `angle` and `to_axis_angle` beyond pi.
//!
//! The table of SE(2) Jacobian errors:
//! `cargo test -p rotkit --all-features --test group -- --nocapture se2_jacobians_against_reference`.

// (`reference` belongs to the spatial accuracy tests; its index loops read as the formulas do.)
#[allow(clippy::needless_range_loop)]
mod reference;

use reference::R;
use rotkit::group::{self, LieGroup, Tangent, TangentMap};
use rotkit::planar::{calculus as pcalc, mean as pmean};
use rotkit::uses::{average, motion};
use rotkit::{
    AxisAngle, Displacement2, Error, Matrix3, Real, Rotation, Rotation2, RotationVector, Twist2,
    UnitQuaternion, UnitVector3, Vector3, VelocityFrame,
};
use std::f64::consts::PI;

// ---- one name, one meaning -----------------------------------------------------------------

#[test]
fn angle_means_the_rotation_angle_beyond_pi() {
    let n = UnitVector3::from_vector(Vector3::new(1.0, -2.0, 0.5)).unwrap();
    // 2 pi - 5 etc. to the last bit: 2 PI is 2.4e-16 short of 2 pi.
    let tau_lo = 2.0 * 1.224_646_799_147_353_2e-16;
    let cases = [
        (5.0, 2.0 * PI - 5.0 + tau_lo),
        (-4.0, 2.0 * PI - 4.0 + tau_lo),
        (7.0, 7.0 - 2.0 * PI - tau_lo),
    ];
    for (a, expected) in cases {
        let aa = AxisAngle::new(n, a);
        assert!(
            (aa.angle() - expected).abs() < 4.0 * f64::EPSILON,
            "{a}: {}",
            aa.angle()
        );
        assert!(
            (aa.angle() - Rotation::angle(aa)).abs() < 4.0 * f64::EPSILON,
            "{a}"
        );
        assert_eq!(aa.angle_unwrapped(), a);
        // Along z the length is exact (along n it is rounded, by up to 9e-16 at 5).
        let vz = RotationVector::new(Vector3::new(0.0, 0.0, a)).unwrap();
        assert!(
            (vz.angle() - expected).abs() < 4.0 * f64::EPSILON,
            "{a}: {}",
            vz.angle()
        );
        let v = RotationVector::new(n.into_inner() * a).unwrap();
        assert!(
            (v.angle() - Rotation::angle(v)).abs() < 4.0 * f64::EPSILON,
            "{a}"
        );
        assert!((v.length() - a.abs()).abs() < 1e-15);
        // to_axis_angle: the inherent method is the trait's, wrapped into [0, pi].
        let (inh, tr) = (v.to_axis_angle(), Rotation::to_axis_angle(v));
        assert!(
            (inh.angle_unwrapped() - tr.angle_unwrapped()).abs() < 4.0 * f64::EPSILON,
            "{a}"
        );
        assert!(
            (vz.to_axis_angle().angle_unwrapped() - expected).abs() < 4.0 * f64::EPSILON,
            "{a}"
        );
        assert!((inh.angle_unwrapped() - expected).abs() < 2e-15, "{a}");
        let (ni, nt) = (
            inh.axis().unwrap().into_inner(),
            tr.axis().unwrap().into_inner(),
        );
        assert!((ni - nt).norm() < 4.0 * f64::EPSILON, "{a}");
        // The unwrapped form keeps the length and the direction of v.
        let un = v.to_axis_angle_unwrapped();
        assert!((un.angle_unwrapped() - a.abs()).abs() < 1e-15);
        let dir = n.into_inner() * a.signum();
        assert!((un.axis().unwrap().into_inner() - dir).norm() < 4.0 * f64::EPSILON);
        // Every path gives the same rotation.
        assert!(inh.to_quaternion().angle_to(v.to_quaternion()) < 1e-15);
        assert!(un.to_quaternion().angle_to(v.to_quaternion()) < 1e-15);
    }
    // Within [0, pi] nothing changes, exactly.
    let aa = AxisAngle::new(n, 3.0);
    assert_eq!((aa.angle(), aa.angle_unwrapped()), (3.0, 3.0));
    assert_eq!(AxisAngle::new(n, -0.5).angle(), 0.5);
    let v = RotationVector::new(Vector3::new(0.0, 3.0, 0.0)).unwrap();
    assert_eq!(
        (v.angle(), v.length(), v.to_axis_angle().angle()),
        (3.0, 3.0, 3.0)
    );
    // Printing shows what was stored.
    let aa = AxisAngle::new(UnitVector3::x_axis(), 5.0);
    assert_eq!(aa.to_string(), "rot((1, 0, 0), 5)");
}

#[test]
fn angle_beyond_pi_in_f32() {
    let n = UnitVector3::<f32>::z_axis();
    let tau = 2.0 * std::f32::consts::PI;
    for (a, e) in [(5.0f32, tau - 5.0), (-4.0, tau - 4.0), (7.0, 7.0 - tau)] {
        let aa = AxisAngle::new(n, a);
        assert!((aa.angle() - e).abs() < 4.0 * f32::EPSILON, "{a}");
        let v = RotationVector::new(n.into_inner() * a).unwrap();
        assert!(
            (v.angle() - Rotation::angle(v)).abs() < 4.0 * f32::EPSILON,
            "{a}"
        );
    }
}

// ---- the axioms, for every group -------------------------------------------------------------

/// The distance between two elements: the length of the tangent vector between them.
fn dist<T: Real, G: LieGroup<T>>(a: G, b: G) -> T {
    a.between(b).log().norm()
}

/// The group axioms, on elements `gs` and tangent vectors `vs` (rotation angles below pi), to
/// within `tol` (absolute, for data of unit size).
fn axioms<T: Real, G: LieGroup<T> + core::fmt::Debug>(gs: &[G], vs: &[G::Tangent], tol: T)
where
    G::Tangent: core::fmt::Debug,
{
    let e = G::identity();
    let id = <G::Matrix as TangentMap<T, G::Tangent>>::identity();
    for &a in gs {
        assert!(
            dist(a.compose(e), a) <= tol && dist(e.compose(a), a) <= tol,
            "{a:?}"
        );
        assert!(a.compose(a.inverse()).log().norm() <= tol, "{a:?}");
        assert!(a.inverse().compose(a).log().norm() <= tol, "{a:?}");
        assert!(dist(G::exp(a.log()), a) <= tol, "exp(log g) = g: {a:?}");
        for &b in gs {
            for &c in gs {
                let l = a.compose(b).compose(c);
                let r = a.compose(b.compose(c));
                assert!(dist(l, r) <= tol, "associativity");
            }
            // boxplus / boxminus are inverse.
            assert!(dist(a.boxplus(b.boxminus(a)), b) <= tol);
        }
        for &v in vs {
            // g exp(v) g^-1 = exp(Ad_g v)
            let lhs = a.compose(G::exp(v)).compose(a.inverse());
            let rhs = G::exp(a.adjoint().apply(v));
            assert!(dist(lhs, rhs) <= tol, "adjoint: {a:?} {v:?}");
        }
    }
    for &v in vs {
        assert!((G::exp(v).log() - v).norm() <= tol, "log(exp v) = v: {v:?}");
        let (jr, jl) = (G::right_jacobian(v), G::left_jacobian(v));
        let lhs = G::exp(v).adjoint().product(jr);
        assert!(lhs.max_abs_diff(jl) <= tol, "J_l = Ad J_r: {v:?}");
        let p = jr.product(G::right_jacobian_inverse(v));
        assert!(p.max_abs_diff(id) <= tol, "J_r J_r^-1 = I: {v:?}");
        let p = jl.product(G::left_jacobian_inverse(v));
        assert!(p.max_abs_diff(id) <= tol, "J_l J_l^-1 = I: {v:?}");
        // The Jacobians by central differences along each tangent direction given.
        let h = T::from_f64(T::EPSILON.to_f64().cbrt());
        let g0 = G::exp(v);
        for &d in vs {
            let d = d.div_scalar(d.norm().max(T::MIN_POSITIVE));
            let fr = (g0.between(G::exp(v + d * h)).log() - g0.between(G::exp(v - d * h)).log())
                .div_scalar(T::TWO * h);
            let fl = (G::exp(v + d * h).compose(g0.inverse()).log()
                - G::exp(v - d * h).compose(g0.inverse()).log())
            .div_scalar(T::TWO * h);
            // The central difference is good to about eps^(2/3).
            let cd = T::from_f64(64.0) * h * h;
            assert!(
                (fr - jr.apply(d)).norm() <= cd,
                "J_r by differences: {v:?} {d:?}"
            );
            assert!(
                (fl - jl.apply(d)).norm() <= cd,
                "J_l by differences: {v:?} {d:?}"
            );
        }
    }
}

fn so3_tangents<T: Real>() -> Vec<Vector3<T>> {
    let f = |x: f64, y: f64, z: f64| Vector3::new(T::from_f64(x), T::from_f64(y), T::from_f64(z));
    vec![
        f(0.0, 0.0, 0.0),
        f(1e-9, -2e-9, 0.5e-9),
        f(0.3, -0.2, 0.1),
        f(0.0, 1.5, 0.0),
        f(-1.0, 2.0, 1.5),
        f(2.0, 1.0, -1.5),
    ]
}

fn se2_tangents<T: Real>() -> Vec<Twist2<T>> {
    let f = |x: f64, y: f64, w: f64| Twist2::new(T::from_f64(x), T::from_f64(y), T::from_f64(w));
    vec![
        f(0.0, 0.0, 0.0),
        f(1.0, 0.0, 0.0),
        f(0.0, 1.0, 1e-9),
        f(0.5, -1.0, 0.3),
        f(-2.0, 1.0, 2.0),
        f(1.0, 2.0, -2.9),
    ]
}

fn so2_tangents<T: Real>() -> Vec<T> {
    [0.0, 1e-12, 0.4, -1.3, 2.9, -3.1].map(T::from_f64).to_vec()
}

fn all_axioms<T: Real>(tol: T) {
    let vs = so3_tangents::<T>();
    let gs: Vec<UnitQuaternion<T>> = vs.iter().map(|&v| UnitQuaternion::exp(v)).collect();
    axioms(&gs, &vs, tol);
    let vs = so2_tangents::<T>();
    let gs: Vec<Rotation2<T>> = vs.iter().map(|&v| Rotation2::exp(v)).collect();
    axioms(&gs, &vs, tol);
    let vs = se2_tangents::<T>();
    let gs: Vec<Displacement2<T>> = vs.iter().map(|&v| Displacement2::exp(v)).collect();
    axioms(&gs, &vs, tol);
}

#[test]
fn group_axioms_f64() {
    all_axioms::<f64>(64.0 * f64::EPSILON);
}

#[test]
fn group_axioms_f32() {
    all_axioms::<f32>(64.0 * f32::EPSILON);
}

// ---- the generic uses against each group's own functions -------------------------------------

fn se2_close(a: Displacement2, b: Displacement2, tol: f64) -> bool {
    a.to_pose()
        .iter()
        .zip(b.to_pose())
        .all(|(x, y)| (x - y).abs() <= tol)
}

#[test]
fn generic_geodesic_mean_equals_the_groups_own() {
    let eps = f64::EPSILON;
    let qs: Vec<UnitQuaternion> = so3_tangents::<f64>()
        .iter()
        .map(|&v| UnitQuaternion::exp(v * 0.4))
        .collect();
    let w = [1.0, 2.0, 0.5, 3.0, 1e-3, 1.0];
    for weights in [None, Some(&w[..])] {
        let g = group::geodesic_mean(&qs, weights).unwrap();
        let own = average::geodesic_mean(&qs, weights).unwrap();
        assert!(g.angle_to(own) <= 4.0 * eps, "{}", g.angle_to(own) / eps);
        assert!(group::so3::group_mean(&qs, weights).unwrap().angle_to(own) == 0.0);
    }
    let rs: Vec<Rotation2> = [0.1, -0.4, 0.9, 1.2, -1.0, 0.0]
        .map(Rotation2::from_angle)
        .to_vec();
    for weights in [None, Some(&w[..])] {
        let g = group::geodesic_mean(&rs, weights).unwrap();
        let own = pmean::intrinsic_mean(&rs, weights).unwrap();
        assert!(g.angle_to(own).abs() <= 4.0 * eps);
        assert_eq!(group::so2::geodesic_mean(&rs, weights).unwrap(), own);
    }
    let ds: Vec<Displacement2> = se2_tangents::<f64>()
        .iter()
        .map(|&v| Displacement2::exp(v * 0.4) * Displacement2::from_pose_unchecked(3.0, -1.0, 0.2))
        .collect();
    for weights in [None, Some(&w[..])] {
        let g = group::geodesic_mean(&ds, weights).unwrap();
        let own = pmean::group_mean(&ds, weights).unwrap();
        assert!(se2_close(g, own, 16.0 * eps), "{g:?} {own:?}");
        assert_eq!(group::se2::geodesic_mean(&ds, weights).unwrap(), own);
    }
    // f32: the same within a few of its eps.
    let qs: Vec<UnitQuaternion<f32>> = qs.iter().map(|q| q.cast()).collect();
    let g = group::geodesic_mean(&qs, None).unwrap();
    let own = average::geodesic_mean(&qs, None).unwrap();
    assert!(g.angle_to(own) <= 4.0 * f32::EPSILON);
}

#[test]
fn geodesic_mean_checks_its_input() {
    let qs = [UnitQuaternion::<f64>::identity(); 2];
    assert!(matches!(
        group::geodesic_mean::<f64, UnitQuaternion>(&[], None),
        Err(Error::EmptyInput { .. })
    ));
    assert!(matches!(
        group::geodesic_mean(&qs, Some(&[1.0])),
        Err(Error::WrongLength {
            expected: 2,
            got: 1,
            ..
        })
    ));
    assert!(matches!(
        group::geodesic_mean(&qs, Some(&[1.0, -1.0])),
        Err(Error::BadWeight { index: 1, .. })
    ));
    assert!(matches!(
        group::geodesic_mean(&qs, Some(&[0.0, f64::NAN])),
        Err(Error::BadWeight { index: 1, .. })
    ));
    assert!(matches!(
        group::geodesic_mean(&qs, Some(&[0.0, 0.0])),
        Err(Error::ZeroTotalWeight)
    ));
    // Weights of any finite size.
    let ds = [
        Displacement2::from_pose_unchecked(0.0, 0.0, 0.2),
        Displacement2::from_pose_unchecked(2.0, 0.0, -0.2),
    ];
    let m = group::geodesic_mean(&ds, Some(&[f64::MAX, f64::MAX])).unwrap();
    assert!(se2_close(m, pmean::group_mean(&ds, None).unwrap(), 1e-15));
}

#[test]
fn generic_interpolate_equals_the_groups_own() {
    let eps = f64::EPSILON;
    let vs = so3_tangents::<f64>();
    for w in vs.windows(2) {
        let (a, b) = (UnitQuaternion::exp(w[0]), UnitQuaternion::exp(w[1]));
        for t in [0.0, 0.25, 0.5, 1.0] {
            assert!(group::interpolate(a, b, t).angle_to(a.slerp(b, t)) <= 4.0 * eps);
        }
    }
    for w in so2_tangents::<f64>().windows(2) {
        let (a, b) = (Rotation2::exp(w[0]), Rotation2::exp(w[1]));
        for t in [0.0, 0.25, 0.5, 1.0] {
            assert!(group::interpolate(a, b, t).angle_to(a.slerp(b, t)).abs() <= 4.0 * eps);
        }
    }
    for w in se2_tangents::<f64>().windows(2) {
        let (a, b) = (Displacement2::exp(w[0]), Displacement2::exp(w[1]));
        for t in [0.0, 0.25, 0.5, 1.0] {
            let (g, own) = (group::interpolate(a, b, t), a.interpolate(b, t));
            assert!(se2_close(g, own, 8.0 * eps), "{g:?} {own:?}");
        }
    }
}

#[test]
fn generic_differentiate_and_integrate_equal_the_groups_own() {
    let times = [0.0, 0.1, 0.25, 0.3, 0.6, 0.65];
    // SE(2): the same algorithm as planar::calculus.
    let path = |t: f64| {
        Displacement2::exp(Twist2::new(1.0, 0.5 * t, 0.8 - t))
            * Displacement2::exp(Twist2::new(0.1, 0.0, t * t))
    };
    let s: Vec<(f64, Displacement2)> = times.iter().map(|&t| (t, path(t))).collect();
    for frame in [VelocityFrame::Body, VelocityFrame::Space] {
        let (mut a, mut b) = ([Twist2::ZERO; 6], [Twist2::ZERO; 6]);
        group::differentiate(&s, frame, &mut a).unwrap();
        pcalc::differentiate(&s, frame, &mut b).unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert!((*x - *y).norm() <= 1e-13, "{x:?} {y:?}");
        }
        let xi = Twist2::new(0.3, -1.0, 2.0);
        let d0 = path(0.3);
        assert_eq!(
            group::integrate(d0, xi, 0.7, frame),
            pcalc::integrate(d0, xi, 0.7, frame)
        );
        let steps = [(0.1, xi), (0.5, -xi), (0.0, xi * 2.0)];
        let g = group::integrate_steps(d0, &steps, frame).unwrap();
        let own = pcalc::integrate_steps(d0, &steps, frame).unwrap();
        assert!(se2_close(g, own, 4.0 * f64::EPSILON));
    }
    // SO(3): a constant angular velocity, exact by both (and by angular_velocity_from_samples).
    let w = Vector3::new(0.3, -1.1, 0.5);
    let q0 = UnitQuaternion::exp(Vector3::new(1.0, 0.5, -0.2));
    for frame in [VelocityFrame::Body, VelocityFrame::Space] {
        let qs: Vec<UnitQuaternion> = times
            .iter()
            .map(|&t| motion::integrate_constant(q0, w, t, frame))
            .collect();
        let s: Vec<(f64, UnitQuaternion)> = times.iter().copied().zip(qs.iter().copied()).collect();
        let mut out = [Vector3::ZERO; 6];
        group::so3::differentiate(&s, frame, &mut out).unwrap();
        let own = motion::angular_velocity_from_samples(&times, &qs, 2, frame).unwrap();
        for (x, y) in out.iter().zip(&own) {
            assert!(
                (*x - w).norm() <= 1e-14 && (*y - w).norm() <= 1e-14,
                "{x:?} {y:?}"
            );
        }
        assert_eq!(
            group::integrate(q0, w, 0.7, frame),
            motion::integrate_constant(q0, w, 0.7, frame)
        );
        // Gyro increments: the steps compose in the frame's order.
        let steps = [(0.2, w), (0.3, -w * 2.0)];
        let q = group::so3::integrate_steps(q0, &steps, frame).unwrap();
        let by_hand = motion::integrate_constant(
            motion::integrate_constant(q0, w, 0.2, frame),
            -w * 2.0,
            0.3,
            frame,
        );
        assert!(q.angle_to(by_hand) <= 4.0 * f64::EPSILON);
    }
    // SO(2).
    let s: Vec<(f64, Rotation2)> = times
        .iter()
        .map(|&t| (t, Rotation2::from_angle(0.2 + 3.0 * t)))
        .collect();
    let mut out = [0.0; 6];
    group::so2::differentiate(&s, VelocityFrame::Body, &mut out).unwrap();
    assert!(out.iter().all(|x| (x - 3.0).abs() <= 1e-14));
}

#[test]
fn differentiate_and_integrate_check_their_input() {
    let q = UnitQuaternion::<f64>::identity();
    let mut out = [Vector3::ZERO; 2];
    assert!(matches!(
        group::differentiate(&[(0.0, q), (0.0, q)], VelocityFrame::Body, &mut out),
        Err(Error::BadTimeStep { index: 1, .. })
    ));
    assert!(matches!(
        group::differentiate(&[(0.0, q)], VelocityFrame::Body, &mut out[..1]),
        Err(Error::WrongLength { .. })
    ));
    assert!(matches!(
        group::differentiate(&[(0.0, q), (1.0, q)], VelocityFrame::Body, &mut out[..1]),
        Err(Error::WrongLength {
            expected: 2,
            got: 1,
            ..
        })
    ));
    let far = UnitQuaternion::exp(Vector3::new(1.0, 0.0, 0.0));
    assert!(matches!(
        group::velocity(q, far, 1e-310, VelocityFrame::Body),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        group::integrate_steps(q, &[(-1.0, Vector3::X)], VelocityFrame::Body),
        Err(Error::BadTimeStep { index: 0, .. })
    ));
    assert!(matches!(
        group::integrate_steps(
            q,
            &[(1.0, Vector3::new(f64::NAN, 0.0, 0.0))],
            VelocityFrame::Body
        ),
        Err(Error::NotFinite { .. })
    ));
    // Finite in, finite out, where the angle overflows.
    let r = group::integrate(Rotation2::identity(), f64::MAX, 4.0, VelocityFrame::Body);
    assert!(r.is_finite());
    let q = group::integrate(
        q,
        Vector3::new(f64::MAX, 0.0, 0.0),
        4.0,
        VelocityFrame::Space,
    );
    assert!(q.to_wxyz().iter().all(|c| c.is_finite()));
    let d = group::integrate(
        Displacement2::identity(),
        Twist2::new(1.0, 0.0, f64::MAX),
        4.0,
        VelocityFrame::Body,
    );
    assert!(d.is_finite());
}

// ---- SE(2) Jacobians: central differences and the reference ----------------------------------

/// The right Jacobian by central differences of `log(exp(xi)^-1 exp(xi + h e_j))`, in f64.
fn se2_jr_by_differences(xi: Twist2) -> [[f64; 3]; 3] {
    let h = 1e-5;
    let g0 = Displacement2::exp(xi).inverse();
    let mut m = [[0.0; 3]; 3];
    for j in 0..3 {
        let mut e = [0.0; 3];
        e[j] = h;
        let e = Twist2::from_array(e);
        let d = ((g0 * Displacement2::exp(xi + e)).log() - (g0 * Displacement2::exp(xi - e)).log())
            .to_array();
        for i in 0..3 {
            m[i][j] = d[i] / (2.0 * h);
        }
    }
    m
}

#[test]
fn se2_jacobians_against_central_differences() {
    for &theta in &[
        1e-17,
        1e-8,
        1e-3,
        0.5,
        0.999_999_9,
        1.0,
        1.000_000_1,
        2.0,
        3.0,
        PI - 1e-6,
    ] {
        for &(r1, r2) in &[(1.0, 0.0), (0.0, 1.0), (-0.7, 1.3)] {
            for s in [1.0, -1.0] {
                let xi = Twist2::new(r1, r2, theta * s);
                let fd = se2_jr_by_differences(xi);
                let jr = group::se2::right_jacobian(xi).to_rows();
                for i in 0..3 {
                    for j in 0..3 {
                        assert!(
                            (fd[i][j] - jr[i][j]).abs() < 1e-8,
                            "{xi:?} ({i},{j}): {} {}",
                            fd[i][j],
                            jr[i][j]
                        );
                    }
                }
            }
        }
    }
}

// The reference (a, b, c, d, al, theta g) of the Jacobians, from the exact bits of theta.
fn reference_coefficients(theta: f64) -> [R; 6] {
    let t = R::from_f64(theta);
    let (s, c) = (t.sin(), t.cos());
    let one_minus_cos = R::one() - &c;
    let t2 = t.sq();
    let a = &s / &t;
    let b = &one_minus_cos / &t;
    let cc = (&t - &s) / &t2;
    let d = &one_minus_cos / &t2;
    let h = &t * 0.5;
    let al = &h * h.cos() / h.sin();
    let tg = (R::one() - &al) / &t;
    [a, b, cc, d, al, tg]
}

fn reference_jacobians(xi: [f64; 3]) -> [[[R; 3]; 3]; 4] {
    let [a, b, c, d, al, tg] = reference_coefficients(xi[2]);
    let (r1, r2) = (R::from_f64(xi[0]), R::from_f64(xi[1]));
    let (z, o) = (R::zero(), R::one());
    let half = R::from_f64(0.5);
    let h = R::from_f64(xi[2]) * 0.5;
    let jr = [
        [a.clone(), b.clone(), &c * &r1 - &d * &r2],
        [-&b, a.clone(), &d * &r1 + &c * &r2],
        [z.clone(), z.clone(), o.clone()],
    ];
    let jl = [
        [a.clone(), -&b, &c * &r1 + &d * &r2],
        [b.clone(), a.clone(), -(&d * &r1) + &c * &r2],
        [z.clone(), z.clone(), o.clone()],
    ];
    let jri = [
        [al.clone(), -&h, &tg * &r1 + &r2 * &half],
        [h.clone(), al.clone(), &tg * &r2 - &r1 * &half],
        [z.clone(), z.clone(), o.clone()],
    ];
    let jli = [
        [al.clone(), h.clone(), &tg * &r1 - &r2 * &half],
        [-&h, al.clone(), &tg * &r2 + &r1 * &half],
        [z.clone(), z, o],
    ];
    [jr, jl, jri, jli]
}

// The largest entry error over eps: absolute in the rotation block (entries at most 1), over
// |rho| in the third column (whose terms are |rho| times coefficients at most 1).
fn jac_err(out: [[f64; 3]; 3], r: &[[R; 3]; 3], rho: f64, eps: f64) -> f64 {
    let mut m = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            let e = (R::from_f64(out[i][j]) - &r[i][j]).abs().to_f64();
            let scale = if j == 2 && i < 2 { rho } else { 1.0 };
            m = m.max(e / (eps * scale));
        }
    }
    m
}

fn se2_thetas() -> Vec<f64> {
    let mut v = Vec::new();
    for k in 1..=17 {
        let x = 10f64.powi(-k);
        v.extend([x, -x, PI - x]);
    }
    v.extend([
        0.5,
        0.999_999_999_999,
        1.0,
        1.000_000_000_001,
        1.5,
        2.0,
        2.5,
        3.0,
        PI,
        -PI,
        std::f64::consts::FRAC_PI_2,
    ]);
    v.retain(|t| t.abs() <= PI);
    v
}

#[test]
fn se2_jacobians_against_reference() {
    let names = ["J_r", "J_l", "J_r^-1", "J_l^-1"];
    let (mut worst64, mut worst32) = ([0.0f64; 4], [0.0f64; 4]);
    for theta in se2_thetas() {
        for (r1, r2) in [(1.0, 0.0), (0.0, 1.0), (-0.7, 1.3), (3.0, -2.5)] {
            let xi = Twist2::new(r1, r2, theta);
            let scale = f64::hypot(r1, r2);
            let out = [
                group::se2::right_jacobian(xi),
                group::se2::left_jacobian(xi),
                group::se2::right_jacobian_inverse(xi),
                group::se2::left_jacobian_inverse(xi),
            ];
            let r = reference_jacobians(xi.to_array());
            for k in 0..4 {
                worst64[k] = worst64[k].max(jac_err(out[k].to_rows(), &r[k], scale, f64::EPSILON));
            }
            // f32: the reference from the f32 inputs' exact bits.
            let x32: Twist2<f32> = xi.cast();
            let r = reference_jacobians(x32.cast::<f64>().to_array());
            let out = [
                group::se2::right_jacobian(x32),
                group::se2::left_jacobian(x32),
                group::se2::right_jacobian_inverse(x32),
                group::se2::left_jacobian_inverse(x32),
            ];
            for k in 0..4 {
                let rows = out[k].to_rows().map(|row| row.map(f64::from));
                worst32[k] = worst32[k].max(jac_err(rows, &r[k], scale, f64::from(f32::EPSILON)));
            }
        }
    }
    for k in 0..4 {
        println!(
            "{:7} f64 {:.2} eps   f32 {:.2} eps",
            names[k], worst64[k], worst32[k]
        );
        assert!(
            worst64[k] <= 4.0 && worst32[k] <= 4.0,
            "{}: {} {}",
            names[k],
            worst64[k],
            worst32[k]
        );
    }
}

#[test]
fn associated_types_and_delegation() {
    // The associated types are what the module map says.
    assert_eq!(
        <<UnitQuaternion as LieGroup<f64>>::Tangent as Tangent<f64>>::DIM,
        3
    );
    assert_eq!(
        <<Rotation2 as LieGroup<f64>>::Tangent as Tangent<f64>>::DIM,
        1
    );
    assert_eq!(
        <<Displacement2 as LieGroup<f64>>::Tangent as Tangent<f64>>::DIM,
        3
    );
    let q = UnitQuaternion::exp(Vector3::new(0.1, 0.2, 0.3));
    assert_eq!(LieGroup::adjoint(q), q.to_rotation_matrix().matrix());
    let m: Matrix3 = <UnitQuaternion as LieGroup<f64>>::right_jacobian(Vector3::new(0.1, 0.2, 0.3));
    assert_eq!(
        m,
        rotkit::uses::calculus::right_jacobian(Vector3::new(0.1, 0.2, 0.3))
    );
    assert_eq!(LieGroup::act(q, Vector3::X), q.rotate(Vector3::X));
}

// With the prelude (the `Rotation` trait) and `LieGroup` both in scope, the inherent methods
// and the trait paths compile without annotations beyond the element type.
mod prelude_and_lie_group_together {
    use rotkit::LieGroup;
    use rotkit::prelude::*;

    #[test]
    fn mixes() {
        let q: UnitQuaternion = UnitQuaternion::exp(Vector3::new(0.1, 0.2, 0.3));
        let r = q.inverse() * q;
        assert!(r.angle() < 1e-15);
        assert!((q.log() - Vector3::new(0.1, 0.2, 0.3)).norm() < 1e-15);
        // Where both traits name the operation, the trait path says which (they agree).
        let a = LieGroup::compose(q, q);
        let b = Rotation::compose(q, q);
        assert!(a.angle_to(b) == 0.0);
        let e: UnitQuaternion = LieGroup::identity();
        assert_eq!(e, <UnitQuaternion as Rotation<f64>>::identity());
        let d = Displacement2::from_pose_unchecked(1.0, 2.0, 0.3);
        assert!(
            d.compose(d.inverse())
                .log()
                .to_array()
                .iter()
                .all(|x| x.abs() < 1e-15)
        );
        assert_eq!(d.act(Vector2::X), d.transform_point(Vector2::X));
    }
}
