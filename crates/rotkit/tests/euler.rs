//! Euler angles: every convention, the lecture's ZYZ forms, gimbal lock, rates.

mod common;
use common::Rng;

use rotkit::{
    Error, EulerAngles, EulerConvention, Frame, GimbalLock, LockPolicy, Rotation, RotationMatrix,
    RotationVector, Sequence, UnitQuaternion, Vector3, VelocityFrame,
};
use std::f64::consts::{FRAC_PI_2, PI};

const EPS: f64 = f64::EPSILON;
/// The round-trip bound in eps. With `std` the platform's `atan2` is within half an ulp; the
/// `libm` crate's (no_std builds) within one ulp, which costs up to about one eps per outer
/// angle of the extraction, so those builds are held to 6 eps (measured 4.0).
const ROUND_TRIP: f64 = if cfg!(feature = "std") { 4.0 } else { 6.0 };

fn middle_range(c: EulerConvention) -> (f64, f64) {
    if c.sequence.is_proper() {
        (0.0, PI)
    } else {
        (-FRAC_PI_2, FRAC_PI_2)
    }
}

/// The lecture's closed form of intrinsic ZYZ.
fn lecture_zyz(a: f64, b: f64, c: f64) -> [[f64; 3]; 3] {
    let (sa, ca) = a.sin_cos();
    let (sb, cb) = b.sin_cos();
    let (sc, cc) = c.sin_cos();
    [
        [ca * cb * cc - sa * sc, -ca * cb * sc - sa * cc, ca * sb],
        [sa * cb * cc + ca * sc, -sa * cb * sc + ca * cc, sa * sb],
        [-sb * cc, sb * sc, cb],
    ]
}

/// The lecture's "ugly way" for ZYZ: its two special cases and the generic case
/// (beta from the third column, alpha from the third column, gamma from the third row).
fn ugly_zyz(r: &[[f64; 3]; 3]) -> [f64; 3] {
    if r[2][2] >= 1.0 {
        // Case 1: beta = 0, only alpha + gamma is determined; take gamma = 0.
        [r[1][0].atan2(r[0][0]), 0.0, 0.0]
    } else if r[2][2] <= -1.0 {
        // Case 2: beta = pi, only alpha - gamma is determined; take gamma = 0.
        [(-r[0][1]).atan2(-r[1][1]), PI, 0.0]
    } else {
        let beta = r[2][2].acos();
        let alpha = r[1][2].atan2(r[0][2]);
        let gamma = r[2][1].atan2(-r[2][0]);
        [alpha, beta, gamma]
    }
}

#[test]
fn lecture_closed_form_matches_the_general_code() {
    let mut rng = Rng(1);
    for _ in 0..1000 {
        let (a, b, c) = (rng.range(-PI, PI), rng.range(0.0, PI), rng.range(-PI, PI));
        let r = EulerAngles::new([a, b, c], "ZYZ".parse().unwrap())
            .to_rotation_matrix()
            .to_rows();
        let l = lecture_zyz(a, b, c);
        for i in 0..3 {
            for j in 0..3 {
                assert!(
                    (r[i][j] - l[i][j]).abs() <= 4.0 * EPS,
                    "{i}{j}: {} vs {}",
                    r[i][j],
                    l[i][j]
                );
            }
        }
    }
}

#[test]
fn parse_all_24_and_reject_the_rest() {
    let mut names: Vec<String> = EulerConvention::all().map(|c| c.to_string()).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), 24);
    for n in &names {
        assert_eq!(n.parse::<EulerConvention>().unwrap().to_string(), *n);
    }
    for bad in ["", "ZY", "ZZY", "zYz", "ABC", "ZYZX", "xxy"] {
        let e = bad.parse::<EulerConvention>().unwrap_err();
        assert!(
            e.to_string().contains("invalid Euler sequence"),
            "{bad}: {e}"
        );
    }
}

#[test]
fn intrinsic_is_extrinsic_reversed() {
    // The lecture: switch between moving and fixed frame by switching the order.
    let mut rng = Rng(2);
    for seq in Sequence::ALL {
        let ax = seq.axes();
        let rev = Sequence::from_axes([ax[2], ax[1], ax[0]]).unwrap();
        for _ in 0..50 {
            let a = [
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
            ];
            let q1 =
                EulerAngles::new(a, EulerConvention::new(seq, Frame::Intrinsic)).to_quaternion();
            let q2 = EulerAngles::new(
                [a[2], a[1], a[0]],
                EulerConvention::new(rev, Frame::Extrinsic),
            )
            .to_quaternion();
            assert!(q1.angle_to(q2) <= 4.0 * EPS);
        }
    }
}

#[test]
fn round_trip_every_convention_in_range() {
    let mut rng = Rng(3);
    for conv in EulerConvention::all() {
        let (lo, hi) = middle_range(conv);
        for _ in 0..300 {
            let a = [rng.range(-PI, PI), rng.range(lo, hi), rng.range(-PI, PI)];
            let e = EulerAngles::new(a, conv);
            let back = EulerAngles::from_quaternion(e.to_quaternion(), conv);
            let m = back.angles();
            assert!(
                m[1] >= lo && m[1] <= hi,
                "{conv}: middle {} out of range",
                m[1]
            );
            for x in [m[0], m[2]] {
                assert!(x > -PI && x <= PI, "{conv}: outer {x} out of range");
            }
            // The rotation is reproduced (this holds at and near the lock too).
            assert!(
                back.to_quaternion().angle_to(e.to_quaternion()) <= 8.0 * EPS,
                "{conv} {a:?}"
            );
            // Away from the lock the angles themselves come back.
            let dist = if conv.sequence.is_proper() {
                a[1].min(PI - a[1])
            } else {
                FRAC_PI_2 - a[1].abs()
            };
            if dist > 1e-3 {
                for k in 0..3 {
                    assert!((m[k] - a[k]).abs() < 1e-12, "{conv} {a:?} -> {m:?}");
                }
            }
        }
    }
}

#[test]
fn random_rotations_every_convention_from_quaternion_and_matrix() {
    let mut rng = Rng(4);
    for conv in EulerConvention::all() {
        for _ in 0..300 {
            let q = rng.uniform_quaternion();
            let e = EulerAngles::from_quaternion(q, conv);
            assert!(e.to_quaternion().angle_to(q) <= 8.0 * EPS, "{conv}");
            let r = q.to_rotation_matrix();
            let f = EulerAngles::from_rotation_matrix(r, conv);
            assert!(f.to_quaternion().angle_to(q) <= 12.0 * EPS, "{conv}");
            // Matrix path agrees with the direct matrix product too.
            let rr = f.to_rotation_matrix().to_rows();
            let rows = r.to_rows();
            for i in 0..3 {
                for j in 0..3 {
                    assert!((rr[i][j] - rows[i][j]).abs() <= 16.0 * EPS);
                }
            }
        }
    }
}

#[test]
fn exact_lock_is_reported_and_the_first_angle_takes_the_combination() {
    for conv in EulerConvention::all() {
        let locks: Vec<f64> = if conv.sequence.is_proper() {
            vec![0.0, PI]
        } else {
            vec![FRAC_PI_2, -FRAC_PI_2]
        };
        for mid in locks {
            // Build the locked rotation exactly from quaternions: axis angles (0.7, mid, 0.2).
            let e = EulerAngles::new([0.7, mid, 0.2], conv);
            let q = e.to_quaternion();
            let back = EulerAngles::from_quaternion(q, conv);
            assert!(
                back.to_quaternion().angle_to(q) <= 8.0 * EPS,
                "{conv} {mid}"
            );
            // The rotation is only exactly locked if the f64 middle angle makes it so; when
            // reported, the third angle is 0 by default, and split equally on request.
            if let Some(lock) = back.gimbal_lock() {
                assert_eq!(back.angles()[2], 0.0, "{conv}");
                assert_eq!(back.lock_distance(), 0.0, "{conv}");
                let split = EulerAngles::from_quaternion_with(q, conv, LockPolicy::Split).unwrap();
                let [a, _, c] = split.angles();
                match lock {
                    GimbalLock::Sum => assert!((a - c).abs() < 1e-15, "{conv}: {a} {c}"),
                    GimbalLock::Difference => assert!((a + c).abs() < 1e-15, "{conv}: {a} {c}"),
                }
                assert!(split.to_quaternion().angle_to(q) <= 8.0 * EPS, "{conv}");
            }
        }
    }
    // Exactly locked inputs, made from the matrices (no rounding in the middle angle).
    let ident = UnitQuaternion::<f64>::identity();
    for conv in EulerConvention::all().filter(|c| c.sequence.is_proper()) {
        let e = EulerAngles::from_quaternion(ident, conv);
        assert_eq!(e.gimbal_lock(), Some(GimbalLock::Sum));
        assert_eq!(e.angles(), [0.0, 0.0, 0.0]);
    }
    // A quarter turn about z: ZYZ locked, alpha = pi/2 and gamma = 0 (alpha = gamma = pi/4
    // when split).
    let q = UnitQuaternion::from_wxyz([1.0, 0.0, 0.0, 1.0]).unwrap();
    let e = EulerAngles::from_quaternion(q, "ZYZ".parse().unwrap());
    assert_eq!(e.gimbal_lock(), Some(GimbalLock::Sum));
    assert!((e.angles()[0] - PI / 2.0).abs() <= EPS && e.angles()[2] == 0.0);
    let e =
        EulerAngles::from_quaternion_with(q, "ZYZ".parse().unwrap(), LockPolicy::Split).unwrap();
    assert!((e.angles()[0] - PI / 4.0).abs() <= EPS && (e.angles()[2] - PI / 4.0).abs() <= EPS);
    // Tait-Bryan ZYX at pitch exactly +pi/2 (quaternion of a quarter turn about y): locked.
    let q = UnitQuaternion::from_wxyz([1.0, 0.0, 1.0, 0.0]).unwrap();
    let e = EulerAngles::from_quaternion(q, "ZYX".parse().unwrap());
    assert!(e.gimbal_lock().is_some());
    assert!((e.angles()[1] - FRAC_PI_2).abs() <= EPS);
    assert!(e.to_quaternion().angle_to(q) <= 4.0 * EPS);
}

#[test]
fn clean_way_beats_the_ugly_way_near_the_lock() {
    let conv: EulerConvention = "ZYZ".parse().unwrap();
    // Away from the lock the two agree.
    let mut rng = Rng(5);
    for _ in 0..500 {
        let a = [
            rng.range(-3.0, 3.0),
            rng.range(0.1, 3.0),
            rng.range(-3.0, 3.0),
        ];
        let r = EulerAngles::new(a, conv).to_rotation_matrix();
        let ugly = ugly_zyz(&r.to_rows());
        let clean = EulerAngles::from_rotation_matrix(r, conv).angles();
        for k in 0..3 {
            assert!(
                (ugly[k] - clean[k]).abs() < 1e-12,
                "{a:?}: {ugly:?} vs {clean:?}"
            );
        }
    }
    // Near it the ugly way loses (acos of r33 near 1), the clean way does not.
    let mut worst_ugly: f64 = 0.0;
    let mut worst_clean: f64 = 0.0;
    for k in 4..=16 {
        let b = 10f64.powi(-k);
        let e = EulerAngles::new([0.3, b, 0.5], conv);
        let q = e.to_quaternion();
        let r = e.to_rotation_matrix();
        let ugly = EulerAngles::new(ugly_zyz(&r.to_rows()), conv);
        let clean = EulerAngles::from_quaternion(q, conv);
        worst_ugly = worst_ugly.max(ugly.to_quaternion().angle_to(q));
        worst_clean = worst_clean.max(clean.to_quaternion().angle_to(q));
        // The middle angle itself, relative.
        assert!(
            (clean.angles()[1] - b).abs() <= 4.0 * EPS * b,
            "beta {b}: {}",
            clean.angles()[1]
        );
    }
    assert!(worst_clean <= 4.0 * EPS, "clean {worst_clean}");
    assert!(
        worst_ugly > 1e3 * worst_clean.max(EPS),
        "ugly {worst_ugly} vs clean {worst_clean}"
    );
}

/// The space-frame angular velocity of `t -> e(t)` by central differences.
fn numeric_velocity(
    conv: EulerConvention,
    a: [f64; 3],
    rates: [f64; 3],
    frame: VelocityFrame,
) -> Vector3 {
    let h = 1e-6;
    let at = |s: f64| {
        EulerAngles::new(
            [
                a[0] + rates[0] * s,
                a[1] + rates[1] * s,
                a[2] + rates[2] * s,
            ],
            conv,
        )
        .to_quaternion()
    };
    let (qp, qm) = (at(h), at(-h));
    let d = match frame {
        VelocityFrame::Space => qp * qm.inverse(),
        VelocityFrame::Body => qm.inverse() * qp,
    };
    RotationVector::from_quaternion(d).vector() / (2.0 * h)
}

#[test]
fn rates_and_angular_velocity_both_ways_every_convention() {
    let mut rng = Rng(6);
    for conv in EulerConvention::all() {
        let (lo, hi) = middle_range(conv);
        for _ in 0..40 {
            let a = [
                rng.range(-3.0, 3.0),
                rng.range(lo + 0.1, hi - 0.1),
                rng.range(-3.0, 3.0),
            ];
            let rates = [
                rng.range(-2.0, 2.0),
                rng.range(-2.0, 2.0),
                rng.range(-2.0, 2.0),
            ];
            let e = EulerAngles::new(a, conv);
            for frame in [VelocityFrame::Body, VelocityFrame::Space] {
                let w = e.angular_velocity(rates, frame);
                let n = numeric_velocity(conv, a, rates, frame);
                assert!((w - n).norm() < 1e-8, "{conv} {frame:?}: {w:?} vs {n:?}");
                let back = e.rates_from_angular_velocity(w, frame).unwrap();
                for k in 0..3 {
                    assert!((back[k] - rates[k]).abs() < 1e-12, "{conv} {frame:?}");
                }
            }
            // Body and space velocities are related by the rotation.
            let ws = e.angular_velocity(rates, VelocityFrame::Space);
            let wb = e.angular_velocity(rates, VelocityFrame::Body);
            assert!((e.to_quaternion().rotate(wb) - ws).norm() < 1e-14);
        }
        // At the lock: a clear error, not a division by zero.
        let locked = EulerAngles::from_quaternion(UnitQuaternion::identity(), conv);
        if locked.gimbal_lock().is_some() {
            let r = locked
                .rates_from_angular_velocity(Vector3::new(0.1, 0.2, 0.3), VelocityFrame::Body);
            assert!(matches!(r, Err(Error::GimbalLock { .. })), "{conv}: {r:?}");
        }
    }
    let e = EulerAngles::new([0.1, FRAC_PI_2, 0.2], "ZYX".parse().unwrap());
    let r = e.rates_from_angular_velocity(Vector3::new(0.0, 0.0, 1.0), VelocityFrame::Space);
    // pi/2 in f64 is not exactly pi/2: the rates are huge but finite, or an error; never NaN.
    if let Ok(r) = r {
        assert!(r.iter().all(|x| x.is_finite()));
    }
}

/// Outer angles in `(-PI, PI]` from quaternion and matrix input, at half turns: a component
/// that is 0 (of either sign) makes an atan2 of -0 and a negative number, -pi, and wrapping
/// -pi added 2 pi and rounded up to the double above PI (issue: `rot convert --to euler:ZYX
/// 2.642169986342905e-12 0 -1 0` printed 3.1415926535897936).
#[test]
fn outer_angles_stay_in_range_at_half_turns_every_convention() {
    let q = UnitQuaternion::from_wxyz([2.642169986342905e-12, 0.0, -1.0, 0.0]).unwrap();
    let e = EulerAngles::from_quaternion(q, "ZYX".parse().unwrap());
    assert_eq!((e.angles()[0], e.angles()[2]), (PI, PI));
    let values = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        2.642169986342905e-12,
        -1e-12,
        0.5,
        -0.5,
    ];
    let mut rng = Rng(21);
    for conv in EulerConvention::all() {
        let (lo, hi) = middle_range(conv);
        for _ in 0..400 {
            let c = [0; 4].map(|_| values[(rng.next() * values.len() as f64) as usize]);
            let Ok(q) = UnitQuaternion::from_wxyz(c) else {
                continue;
            };
            for (path, e) in [
                ("quaternion", EulerAngles::from_quaternion(q, conv)),
                (
                    "matrix",
                    EulerAngles::from_rotation_matrix(q.to_rotation_matrix(), conv),
                ),
            ] {
                let a = e.angles();
                for x in [a[0], a[2]] {
                    assert!(x > -PI && x <= PI, "{conv} {c:?} from {path}: {a:?}");
                }
                assert!(a[1] >= lo && a[1] <= hi, "{conv} {c:?} from {path}: {a:?}");
                assert!(e.to_quaternion().angle_to(q) <= 8.0 * EPS, "{conv} {c:?}");
            }
        }
    }
}

/// Subnormal components: the products of the half-angle forms underflowed and kept a few bits
/// (issue: zxz round-tripped 1.28e-10 rad off).
#[test]
fn subnormal_components_round_trip_every_convention() {
    let q = UnitQuaternion::from_wxyz([
        0.7803097837007309,
        0.0,
        -1.8830684914e-314,
        0.6253931894903546,
    ])
    .unwrap();
    let e = EulerAngles::from_quaternion(q, "zxz".parse().unwrap());
    assert!(
        e.to_quaternion().angle_to(q) <= ROUND_TRIP * EPS,
        "{:e}",
        e.to_quaternion().angle_to(q)
    );
    let mut rng = Rng(22);
    for conv in EulerConvention::all() {
        for _ in 0..200 {
            let mut c = rng.uniform_quaternion().to_wxyz();
            // One or two components subnormal.
            for _ in 0..2 {
                c[(rng.next() * 4.0) as usize] = rng.range(-1.0, 1.0) * 1e-310;
            }
            let Ok(q) = UnitQuaternion::from_wxyz(c) else {
                continue;
            };
            let e = EulerAngles::from_quaternion(q, conv);
            assert!(
                e.to_quaternion().angle_to(q) <= ROUND_TRIP * EPS,
                "{conv} {c:?}"
            );
        }
    }
}

/// f32: the same half-angle method with f32's rounding, within 4 f32 eps (the reference
/// measurement is in tests/euler_accuracy.rs; here a round trip through f64 products).
#[test]
fn f32_round_trip_every_convention() {
    let mut rng = Rng(23);
    let eps32 = f64::from(f32::EPSILON);
    for conv in EulerConvention::all() {
        for _ in 0..200 {
            let q32: UnitQuaternion<f32> = rng.uniform_quaternion().cast();
            let q = q32.cast::<f64>();
            for e in [
                EulerAngles::from_quaternion(q32, conv),
                EulerAngles::from_rotation_matrix(q32.to_rotation_matrix(), conv),
            ] {
                let back = EulerAngles::new(e.angles().map(f64::from), conv).to_quaternion();
                let err = back.angle_to(q);
                assert!(err <= 4.0 * eps32, "{conv}: {} f32 eps", err / eps32);
                let pi = std::f32::consts::PI;
                let a = e.angles();
                assert!(
                    a[0] > -pi && a[0] <= pi && a[2] > -pi && a[2] <= pi,
                    "{a:?}"
                );
            }
        }
    }
}

#[test]
fn matrix_input_is_taken_through_the_quaternion() {
    let r =
        RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]).unwrap();
    let e = EulerAngles::from_rotation_matrix(r, "xyz".parse().unwrap());
    assert!((e.angles()[0] - FRAC_PI_2).abs() <= EPS);
    assert!(e.angles()[1].abs() <= EPS && e.angles()[2].abs() <= EPS);
    assert!(Rotation::angle_to(e.to_quaternion(), r.to_quaternion()) <= 4.0 * EPS);
}

mod davenport {
    use super::*;
    use rotkit::{Axis, DavenportAxes, Error, UnitVector3};

    fn unit(a: Axis) -> UnitVector3 {
        match a {
            Axis::X => UnitVector3::x_axis(),
            Axis::Y => UnitVector3::y_axis(),
            Axis::Z => UnitVector3::z_axis(),
        }
    }

    #[test]
    fn coordinate_axes_give_the_euler_angles() {
        let mut rng = Rng(7);
        for conv in EulerConvention::all() {
            let axes = DavenportAxes::new(conv.sequence.axes().map(unit), conv.frame).unwrap();
            for _ in 0..100 {
                let q = rng.uniform_quaternion();
                let e = EulerAngles::from_quaternion(q, conv).angles();
                let (d, _) = axes.from_quaternion(q);
                for k in 0..3 {
                    let diff = (d[k] - e[k]).abs();
                    // Equal up to the representation of +-pi.
                    assert!(
                        diff < 1e-13 || (diff - 2.0 * PI).abs() < 1e-13,
                        "{conv}: {d:?} vs {e:?}"
                    );
                }
                assert!(axes.to_quaternion(d).angle_to(q) <= 8.0 * EPS);
            }
        }
    }

    #[test]
    fn arbitrary_axes_round_trip() {
        let mut rng = Rng(8);
        for _ in 0..200 {
            let r = |rng: &mut Rng| {
                Vector3::new(
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                )
            };
            let n1 = UnitVector3::from_vector(r(&mut rng)).unwrap();
            let n2 = UnitVector3::from_vector(n1.into_inner().cross(r(&mut rng))).unwrap();
            let n3 = UnitVector3::from_vector(n2.into_inner().cross(r(&mut rng))).unwrap();
            for frame in [Frame::Intrinsic, Frame::Extrinsic] {
                let axes = DavenportAxes::new([n1, n2, n3], frame).unwrap();
                let q = rng.uniform_quaternion();
                let (a, _) = axes.from_quaternion(q);
                assert!(axes.to_quaternion(a).angle_to(q) <= 16.0 * EPS, "{a:?}");
                // Angles in range come back.
                let (b, _) = axes.from_quaternion(axes.to_quaternion(a));
                for k in 0..3 {
                    let d = (a[k] - b[k]).abs();
                    assert!(d < 1e-9 || (d - 2.0 * PI).abs() < 1e-9, "{a:?} vs {b:?}");
                }
            }
        }
    }

    /// Axes 1e-9 off orthogonal were accepted (tolerance sqrt(eps)) and round-tripped 2e-9
    /// rad off; the tolerance is now 4 eps (of the scalar type), and the error gives the dot
    /// product and the tolerance.
    #[test]
    fn nearly_orthogonal_axes_are_refused_at_4_eps() {
        let x = UnitVector3::x_axis();
        let off = UnitVector3::new(1e-9, 1.0, 0.0).unwrap();
        let e = DavenportAxes::new([x, off, x], Frame::Extrinsic).unwrap_err();
        match e {
            Error::AxesNotOrthogonal {
                first: 1,
                second: 2,
                dot,
                tolerance,
            } => {
                assert!((dot - 1e-9).abs() < 1e-20, "{dot}");
                assert_eq!(tolerance, 4.0 * EPS);
            }
            _ => panic!("{e:?}"),
        }
        assert!(e.to_string().contains("1.000e-9"), "{e}");
        // Second pair, and f32 with f32's tolerance.
        let z = UnitVector3::z_axis();
        let off3 = UnitVector3::new(0.0, 1e-15, 1.0).unwrap();
        let y = UnitVector3::y_axis();
        assert!(matches!(
            DavenportAxes::new([x, y, off3], Frame::Intrinsic),
            Err(Error::AxesNotOrthogonal {
                first: 2,
                second: 3,
                ..
            })
        ));
        assert!(DavenportAxes::new([x, y, z], Frame::Intrinsic).is_ok());
        let off32 = UnitVector3::new(1e-6f32, 1.0, 0.0).unwrap();
        let x32 = UnitVector3::<f32>::x_axis();
        match DavenportAxes::new([x32, off32, x32], Frame::Extrinsic) {
            Err(Error::AxesNotOrthogonal { tolerance, .. }) => {
                assert_eq!(tolerance, 4.0 * f64::from(f32::EPSILON));
            }
            r => panic!("{r:?}"),
        }
    }

    /// f32 axes: round trip within a few f32 eps (the reference measurement is in
    /// tests/euler_accuracy.rs).
    #[test]
    fn f32_axes_round_trip() {
        let mut rng = Rng(24);
        let eps32 = f64::from(f32::EPSILON);
        for _ in 0..300 {
            let lambda = rng.range(-3.1, 3.1) as f32;
            let n3 = UnitVector3::new(lambda.cos(), 0.0, -lambda.sin()).unwrap();
            // z, y and a third axis in the x-z plane: exactly orthogonal in f32.
            let axes = [UnitVector3::z_axis(), UnitVector3::y_axis(), n3];
            for frame in [Frame::Intrinsic, Frame::Extrinsic] {
                let d = DavenportAxes::new(axes, frame).unwrap();
                let q: UnitQuaternion<f32> = rng.uniform_quaternion().cast();
                let (a, _) = d.from_quaternion(q);
                let back = d.to_quaternion(a);
                let err = f64::from(back.angle_to(q));
                // The forward product rounds too: 4 eps for the extraction, 4 for the product.
                assert!(err <= 8.0 * eps32, "{} f32 eps", err / eps32);
            }
        }
    }

    #[test]
    fn non_orthogonal_axes_are_an_error_that_says_by_how_much() {
        let x = UnitVector3::x_axis();
        let tilted = UnitVector3::new(0.1, 1.0, 0.0).unwrap();
        let e = DavenportAxes::new([x, tilted, x], Frame::Extrinsic).unwrap_err();
        assert!(matches!(
            e,
            Error::AxesNotOrthogonal {
                first: 1,
                second: 2,
                ..
            }
        ));
        assert!(e.to_string().contains("9.950e-2"), "{e}");
    }
}
