//! Degrees reduced exactly (`rotkit::degrees`): exact 0, 1 and -1 at every multiple of 90
//! degrees, and accuracy elsewhere against the 192-bit reference (the sine of the exact input
//! angle, reduced modulo 360 in the reference's own arithmetic) and beside
//! `sin(x.to_radians())`.
//!
//! The measured maxima: `cargo test -p rotkit --test degrees -- --nocapture`.

#[allow(clippy::needless_range_loop)]
mod reference;

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use reference::R;
use rotkit::degrees::{cosd, radians_to_degrees, sin_cos_degrees, sind};
use rotkit::{
    AxisAngle, DavenportAxes, Displacement2, EulerAngles, EulerConvention, Frame, Rotation2,
    RotationMatrix, UnitQuaternion, UnitVector3, Vector2,
};

/// The exact sine and cosine of `x` degrees: `x mod 360` is exact in f64 (IEEE remainder), the
/// nearest quarter turn `k` is taken off in 192-bit arithmetic (exact there), and the sine and
/// cosine of what is left (at most 45 degrees, so that a zero of the result is an exact zero and
/// not a rounding of pi) are mapped to the quadrant.
fn reference(x: f64) -> (R, R) {
    let r = x % 360.0;
    let k = (r / 90.0).round();
    let d = &R::from_f64(r) - &R::from_f64(90.0 * k);
    let y = &(&d * &R::pi()) / &R::int(180);
    let (s, c) = (y.sin(), y.cos());
    match (k as i32).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// `|got - want|` in units of the last place of `want` (rounded to f64; below the normal range
/// the ulp of the subnormals, so that a zero result is measured absolutely).
fn ulps(got: f64, want: &R) -> f64 {
    let w = want.to_f64().abs();
    let ulp = if w < f64::MIN_POSITIVE {
        f64::from_bits(1)
    } else {
        // 2^(exponent of w) * 2^-52.
        f64::from_bits(w.to_bits() & 0x7ff0_0000_0000_0000) * f64::EPSILON
    };
    (&R::from_f64(got) - want).abs().to_f64() / ulp
}

fn ulps32(got: f32, want: &R) -> f64 {
    let w = want.to_f64().abs().max(f64::from(f32::MIN_POSITIVE));
    let ulp = 2f64.powi((w * f64::from(f32::EPSILON)).log2().floor() as i32);
    (&R::from_f32(got) - want).abs().to_f64() / ulp
}

/// The inputs: every integer degree of a turn and a half either way, near-multiples of 90
/// (a few ulps off), tiny and huge angles, and seeded random ones.
fn inputs() -> Vec<f64> {
    let mut v: Vec<f64> = (-540..=540).step_by(3).map(f64::from).collect();
    for k in -8..=8 {
        let m = 90.0 * f64::from(k);
        let mut a = m;
        let mut b = m;
        for _ in 0..3 {
            // About an ulp each step (at 0, the smallest normal steps).
            let step = (m.abs() * f64::EPSILON).max(f64::MIN_POSITIVE);
            a += step;
            b -= step;
            v.extend([a, b]);
        }
    }
    for k in 1..=17 {
        let t = 10f64.powi(-k);
        v.extend([t, -t, 90.0 + t, 180.0 - t, 45.0 + t]);
    }
    v.extend([
        1e-300,
        5e-324,
        -2.5e-320,
        1e10 + 0.5,
        1e15 + 0.25,
        1e17,
        9e18,
        1e300,
        -1e300,
    ]);
    let mut rng = StdRng::seed_from_u64(11);
    for _ in 0..300 {
        v.push(rng.random_range(-1000.0..1000.0));
    }
    v
}

#[test]
fn multiples_of_90_are_exact() {
    let cases: [(f64, f64, f64); 14] = [
        (0.0, 0.0, 1.0),
        (90.0, 1.0, 0.0),
        (180.0, 0.0, -1.0),
        (270.0, -1.0, 0.0),
        (360.0, 0.0, 1.0),
        (-90.0, -1.0, 0.0),
        (-180.0, 0.0, -1.0),
        (-270.0, 1.0, 0.0),
        (450.0, 1.0, 0.0),
        (-450.0, -1.0, 0.0),
        (540.0, 0.0, -1.0),
        (720.0, 0.0, 1.0),
        (9e18, 0.0, 1.0),
        // An odd number of quarter turns near 2^52 (exact: below 2^53).
        (90.0 * (2f64.powi(46) + 1.0), 1.0, 0.0),
    ];
    for (x, s, c) in cases {
        let (gs, gc) = sin_cos_degrees(x);
        // Bit-exact, and no -0 (it prints as a sign error).
        assert_eq!(
            (gs.to_bits(), gc.to_bits()),
            (s.to_bits(), c.to_bits()),
            "x = {x}"
        );
        assert_eq!((sind(x), cosd(x)), (s, c));
        if f64::from(x as f32) == x {
            let (fs, fc) = sin_cos_degrees(x as f32);
            assert_eq!((fs, fc), (s as f32, c as f32), "f32 x = {x}");
        }
    }
    // The naive path is not exact: the reason for all this.
    assert_ne!(90f64.to_radians().cos(), 0.0);
    // 30, 45 and 60 degrees: correctly rounded.
    assert_eq!(sin_cos_degrees(30.0), (0.5, 0.75f64.sqrt()));
    assert_eq!(sin_cos_degrees(45.0), (0.5f64.sqrt(), 0.5f64.sqrt()));
    assert_eq!(sin_cos_degrees(-60.0), (-(0.75f64.sqrt()), 0.5));
    assert_eq!(sin_cos_degrees(150.0), (0.5, -(0.75f64.sqrt())));
    // sin(-0) = -0 is kept; non-finite in, NaN out.
    assert_eq!(sind(-0.0f64).to_bits(), (-0.0f64).to_bits());
    assert!(sind(f64::INFINITY).is_nan() && cosd(f64::NAN).is_nan());
}

#[test]
fn accuracy_against_the_reference() {
    let (mut worst, mut worst32) = (0.0f64, 0.0f64);
    let (mut at, mut naive_worst, mut abs_worst) = (0.0, 0.0f64, 0.0f64);
    let xs = inputs();
    assert!(xs.len() > 700);
    for &x in &xs {
        let (rs, rc) = reference(x);
        let (s, c) = sin_cos_degrees(x);
        let e = ulps(s, &rs).max(ulps(c, &rc));
        if e > worst {
            worst = e;
            at = x;
        }
        let x32 = x as f32;
        if x32.is_finite() {
            let (rs32, rc32) = reference(f64::from(x32));
            let (s32, c32) = sin_cos_degrees(x32);
            worst32 = worst32.max(ulps32(s32, &rs32).max(ulps32(c32, &rc32)));
        }
        if x.abs() <= 720.0 {
            // Beside the naive conversion: its own error is the rounding of x pi/180 (about
            // |y| eps/2, times the derivative) plus one of the sine.
            let y = x.to_radians();
            let (ns, nc) = (y.sin(), y.cos());
            let tol = 2.0 * (s.abs().max(c.abs()) * f64::EPSILON) + y.abs() * f64::EPSILON;
            assert!(
                (s - ns).abs() <= tol && (c - nc).abs() <= tol,
                "x = {x}: {s} vs {ns}, {c} vs {nc}"
            );
            let abs = |g: f64, w: &R| (&R::from_f64(g) - w).abs().to_f64() / f64::EPSILON;
            naive_worst = naive_worst.max(abs(ns, &rs).max(abs(nc, &rc)));
            abs_worst = abs_worst.max(abs(s, &rs).max(abs(c, &rc)));
        }
    }
    println!(
        "sin_cos_degrees over {} inputs: f64 max {worst:.3} ulp (at {at}), f32 max {worst32:.3} ulp; \
         for |x| <= 720 the absolute error is at most {abs_worst:.3} eps here, {naive_worst:.3} eps \
         for sin(x.to_radians())",
        xs.len()
    );
    assert!(worst <= 1.0, "f64: {worst} ulp at {at}");
    assert!(worst32 <= 0.51, "f32: {worst32} ulp");
}

#[test]
fn radians_to_degrees_rounds_once() {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    assert_eq!(radians_to_degrees(FRAC_PI_2), 90.0);
    assert_eq!(radians_to_degrees(PI), 180.0);
    assert_eq!(radians_to_degrees(-FRAC_PI_4), -45.0);
    assert_eq!(radians_to_degrees(FRAC_PI_2 as f32), 90.0f32);
    let mut rng = StdRng::seed_from_u64(12);
    let mut worst = 0.0f64;
    for _ in 0..300 {
        let x: f64 = rng.random_range(-7.0..7.0);
        let want = &(&R::from_f64(x) * &R::int(180)) / &R::pi();
        worst = worst.max(ulps(radians_to_degrees(x), &want));
    }
    println!("radians_to_degrees: max {worst:.3} ulp");
    assert!(worst <= 0.51, "{worst} ulp");
    assert_eq!(radians_to_degrees(1e300), 1e300 * (180.0 / PI));
}

#[test]
fn constructors_are_exact_at_quarter_turns() {
    let axes = [
        UnitVector3::x_axis(),
        UnitVector3::y_axis(),
        UnitVector3::z_axis(),
    ];
    for n in axes {
        for k in -5..=5 {
            let t = 90.0 * f64::from(k);
            let m = RotationMatrix::from_axis_angle_degrees(n, t).to_rows();
            assert!(
                m.iter()
                    .flatten()
                    .all(|&e| e == 0.0 || e == 1.0 || e == -1.0),
                "{t} deg: {m:?}"
            );
            // The same matrix the quaternion gives, to rounding.
            let q = UnitQuaternion::from_axis_angle_degrees(n, t);
            let mq = q.to_rotation_matrix().to_rows();
            for i in 0..3 {
                for j in 0..3 {
                    assert!((mq[i][j] - m[i][j]).abs() < 4e-16);
                }
            }
            if k % 2 != 0 {
                // 90 degrees: w and |v| equal.
                let [w, x, y, z] = q.to_wxyz();
                assert_eq!(w.abs(), x.abs().max(y.abs()).max(z.abs()));
            } else {
                // 180 degrees and multiples: exact components.
                assert!(q.to_wxyz().iter().all(|&e| e == 0.0 || e.abs() == 1.0));
            }
        }
    }
    // The lecture's example.
    assert_eq!(
        RotationMatrix::from_axis_angle_degrees(UnitVector3::x_axis(), 90.0).to_rows(),
        [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]
    );
    // Euler and Davenport angles, and the planar forms.
    let zyx: EulerConvention = "ZYX".parse().unwrap();
    let m: [[f64; 3]; 3] = RotationMatrix::from_euler_degrees([90.0, -90.0, 180.0], zyx).to_rows();
    assert!(
        m.iter().flatten().all(|&e| e == 0.0 || e.abs() == 1.0),
        "{m:?}"
    );
    let e = EulerAngles::new(
        [
            90f64.to_radians(),
            (-90f64).to_radians(),
            180f64.to_radians(),
        ],
        zyx,
    );
    let me = e.to_rotation_matrix().to_rows();
    for i in 0..3 {
        for j in 0..3 {
            assert!((me[i][j] - m[i][j]).abs() < 1e-15);
        }
    }
    let q = UnitQuaternion::from_euler_degrees([90.0, -90.0, 180.0], zyx);
    assert!(q.angle_to(e.to_quaternion()) < 1e-15);
    let d = DavenportAxes::new([axes[2], axes[1], axes[0]], Frame::Intrinsic).unwrap();
    assert_eq!(
        d.to_rotation_matrix_degrees([90.0, -90.0, 180.0]).to_rows(),
        m
    );
    assert!(d.to_quaternion_degrees([90.0, -90.0, 180.0]).angle_to(q) < 1e-15);
    assert_eq!(
        Rotation2::from_degrees(270.0).to_rows(),
        [[0.0, 1.0], [-1.0, 0.0]]
    );
    assert_eq!(
        Rotation2::from_degrees(-450.0).to_rows(),
        [[0.0, 1.0], [-1.0, 0.0]]
    );
    assert!(Rotation2::try_from_degrees(f64::INFINITY).is_err());
    let p = Displacement2::from_pose_degrees(1.0, -1.0, 90.0).unwrap();
    assert_eq!(
        p.to_homogeneous(),
        [[0.0, -1.0, 1.0], [1.0, 0.0, -1.0], [0.0, 0.0, 1.0]]
    );
    assert!(Displacement2::from_pose_degrees(f64::NAN, 0.0, 0.0).is_err());
    let pole = Displacement2::from_rotation_about_degrees(Vector2::new(1.0, 0.0), 90.0).unwrap();
    assert_eq!(
        pole.transform_point(Vector2::new(1.0, 0.0)),
        Vector2::new(1.0, 0.0)
    );
    assert_eq!(pole.transform_point(Vector2::ZERO), Vector2::new(1.0, -1.0));
}

#[test]
fn constructors_agree_with_radians_elsewhere() {
    let mut rng = StdRng::seed_from_u64(13);
    for _ in 0..300 {
        let n = UnitVector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        )
        .unwrap();
        let t: f64 = rng.random_range(-400.0..400.0);
        let aa = AxisAngle::new(n, t.to_radians());
        let m = RotationMatrix::from_axis_angle_degrees(n, t).to_rows();
        let ma = aa.to_rotation_matrix().to_rows();
        for i in 0..3 {
            for j in 0..3 {
                // Both within a few eps of the exact rotation; t.to_radians() itself is off by
                // up to |t| pi/180 eps/2.
                assert!((m[i][j] - ma[i][j]).abs() < 8e-16 + 1e-17 * t.abs(), "{t}");
            }
        }
        let q = UnitQuaternion::from_axis_angle_degrees(n, t);
        assert!(q.angle_to(aa.to_quaternion()) < 1e-15 + 2e-17 * t.abs());
        let r = Rotation2::from_degrees(t);
        assert!((r.angle() - Rotation2::from_angle(t.to_radians()).angle()).abs() < 1e-15);
    }
    // Small angles keep their relative accuracy in the matrix.
    let m = RotationMatrix::from_axis_angle_degrees(UnitVector3::z_axis(), 1e-10).to_rows();
    let want = (1e-10f64).to_radians();
    assert!((m[1][0] - want).abs() <= want * 2.0 * f64::EPSILON);
}

#[test]
fn constructors_against_the_reference() {
    // Matrix: largest element error; quaternion: largest component error (up to sign); in eps.
    let mut rng = StdRng::seed_from_u64(14);
    let (mut worst_m, mut worst_q) = (0.0f64, 0.0f64);
    let mut angles: Vec<f64> = (0..200).map(|_| rng.random_range(-720.0..720.0)).collect();
    angles.extend([
        1e-10,
        -1e-5,
        0.001,
        29.9,
        30.0,
        45.0,
        59.99,
        60.0,
        89.999,
        179.9,
        1e6 + 0.5,
    ]);
    for t in angles {
        let n = UnitVector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        )
        .unwrap();
        let u = n.to_array();
        let len = u
            .iter()
            .map(|&x| R::from_f64(x).sq())
            .fold(R::zero(), |a, b| &a + &b)
            .sqrt();
        let nr: Vec<R> = u.iter().map(|&x| &R::from_f64(x) / &len).collect();
        let (s, c) = reference(t);
        let one_c = &R::one() - &c;
        let m = RotationMatrix::from_axis_angle_degrees(n, t).to_rows();
        for i in 0..3 {
            for j in 0..3 {
                let mut e = &(&one_c * &nr[i]) * &nr[j];
                if i == j {
                    e = &e + &c;
                } else {
                    // The cross-product matrix: N[i][j] = -eps_ijk n_k.
                    let k = 3 - i - j;
                    let sign = if (i + 1) % 3 == j { -1.0 } else { 1.0 };
                    e = &e + &(&(&s * &nr[k]) * sign);
                }
                let err = (&R::from_f64(m[i][j]) - &e).abs().to_f64() / f64::EPSILON;
                worst_m = worst_m.max(err);
            }
        }
        let (sh, ch) = reference(t / 2.0);
        let q = UnitQuaternion::from_axis_angle_degrees(n, t).to_wxyz();
        let want = [ch, &sh * &nr[0], &sh * &nr[1], &sh * &nr[2]];
        let err = |sign: f64| {
            (0..4)
                .map(|i| (&R::from_f64(sign * q[i]) - &want[i]).abs().to_f64())
                .fold(0.0, f64::max)
                / f64::EPSILON
        };
        worst_q = worst_q.max(err(1.0).min(err(-1.0)));
    }
    println!(
        "from_axis_angle_degrees: matrix max {worst_m:.3} eps, quaternion max {worst_q:.3} eps"
    );
    assert!(worst_m <= 4.0 && worst_q <= 4.0, "{worst_m} {worst_q}");
}
