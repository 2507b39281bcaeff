//! serde through serde_json (with its `float_roundtrip` feature, see docs/SERDE.md): every type
//! round-trips bit for bit over 10^4 values each, hard ones included (near identity, near pi,
//! `w < 0`, subnormal components, f32); the documented shapes are accepted as written by hand;
//! invalid values are refused with the library's message.
//!
//! `cargo test -p rotkit --features serde --test serde`

#![cfg(feature = "serde")]

use core::f64::consts::PI;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rotkit::{
    AngularVelocity, AxisAngle, DavenportAxes, Displacement2, EulerAngles, EulerConvention, Frame,
    GimbalLock, Matrix3, Mrp, Pole, Real, Rotation, Rotation2, RotationMatrix, RotationVector,
    Twist2, UnitQuaternion, UnitVector3, Vector2, Vector3,
};
use serde::{Serialize, de::DeserializeOwned};

const N: usize = 10_000;

fn json<T: Serialize>(x: &T) -> String {
    serde_json::to_string(x).expect("serialise")
}

fn back<T: Serialize + DeserializeOwned>(x: &T) -> (String, T) {
    let s = json(x);
    let b = serde_json::from_str(&s).unwrap_or_else(|e| panic!("deserialise {s}: {e}"));
    (s, b)
}

fn read<T: DeserializeOwned>(s: &str) -> T {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("deserialise {s}: {e}"))
}

/// The error message of reading `s` as a `T`.
fn refused<T: DeserializeOwned + core::fmt::Debug>(s: &str) -> String {
    match serde_json::from_str::<T>(s) {
        Ok(v) => panic!("{s} was accepted as {v:?}"),
        Err(e) => e.to_string(),
    }
}

/// The bits of a list of scalars: equal exactly when bit-identical (-0 differs from 0).
fn bits<T: Real>(xs: &[T]) -> Vec<u64> {
    xs.iter().map(|x| x.to_f64().to_bits()).collect()
}

fn v3<T: Real>(v: Vector3<T>) -> [T; 3] {
    v.to_array()
}

/// Asserts that `x` comes back with the same bits (as `key` extracts them) and `==`.
fn same<T, S>(x: T, key: impl Fn(&T) -> Vec<S>)
where
    T: Serialize + DeserializeOwned + PartialEq + core::fmt::Debug,
    S: Real,
{
    let (s, b) = back(&x);
    assert_eq!(bits(&key(&b)), bits(&key(&x)), "{x:?} -> {s} -> {b:?}");
    assert_eq!(b, x, "{s}");
}

// ---------------------------------------------------------------------------------------------
// Values, hard ones included.

fn sym(rng: &mut StdRng) -> f64 {
    rng.random_range(-1.0..1.0)
}

fn axis(rng: &mut StdRng) -> UnitVector3 {
    loop {
        if let Ok(n) = UnitVector3::new(sym(rng), sym(rng), sym(rng)) {
            return n;
        }
    }
}

/// The i-th of a mix: uniform, near identity, near pi, `w < 0`, subnormal components,
/// products, from matrices, exact quarter and half turns.
fn quaternion(rng: &mut StdRng, i: usize) -> UnitQuaternion {
    let tiny = 10f64.powi(-rng.random_range(1..=17));
    let sub = f64::from_bits(rng.random_range(1..1u64 << 52)); // subnormal
    match i % 8 {
        0 => UnitQuaternion::from_wxyz([sym(rng), sym(rng), sym(rng), sym(rng)]).unwrap(),
        1 => UnitQuaternion::from_axis_angle(axis(rng), tiny),
        2 => UnitQuaternion::from_axis_angle(axis(rng), PI - tiny),
        3 => {
            let [w, x, y, z] = quaternion(rng, 0).to_wxyz();
            UnitQuaternion::from_wxyz_unchecked([-w.abs(), x, y, z])
        }
        4 => {
            let mut q = [1.0, sub, -sub * 0.5, 0.0];
            q.rotate_right(rng.random_range(0..4));
            UnitQuaternion::from_wxyz_unchecked(q)
        }
        5 => quaternion(rng, 0) * quaternion(rng, 1) * quaternion(rng, 2),
        6 => quaternion(rng, 0).to_rotation_matrix().to_quaternion(),
        _ => {
            let h = 0.5f64.sqrt();
            let mut q = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [h, h, 0.0, 0.0]]
                [rng.random_range(0..3)];
            q.rotate_right(rng.random_range(0..4));
            if rng.random() {
                q = q.map(|c| -c);
            }
            UnitQuaternion::from_wxyz_unchecked(q)
        }
    }
}

fn vector(rng: &mut StdRng, i: usize) -> Vector3 {
    let sub = f64::from_bits(rng.random_range(1..1u64 << 52));
    match i % 4 {
        0 => Vector3::new(sym(rng), sym(rng), sym(rng)),
        1 => Vector3::new(sub, -sub, 0.0),
        2 => Vector3::new(sym(rng) * 1e300, sym(rng) * 1e-300, -0.0),
        _ => Vector3::new(sym(rng) * 4.0, sym(rng) * 4.0, sym(rng) * 4.0),
    }
}

fn wxyz<T: Real>(q: &UnitQuaternion<T>) -> Vec<T> {
    q.to_wxyz().to_vec()
}

fn rows<T: Real>(r: [[T; 3]; 3]) -> Vec<T> {
    r.concat()
}

// ---------------------------------------------------------------------------------------------
// Round trips: 10^4 values per type, bit for bit.

#[test]
fn quaternions_round_trip_bit_for_bit() {
    let mut rng = StdRng::seed_from_u64(1);
    for i in 0..N {
        let q = quaternion(&mut rng, i);
        same(q, wxyz);
        let q32: UnitQuaternion<f32> = q.cast();
        same(q32, wxyz);
        // f32 subnormal components.
        let sub = f32::from_bits(rng.random_range(1..1u32 << 23));
        let mut c = [1.0f32, sub, -sub, 0.0];
        c.rotate_right(i % 4);
        same(UnitQuaternion::from_wxyz_unchecked(c), wxyz);
    }
}

#[test]
fn matrices_round_trip_bit_for_bit() {
    let mut rng = StdRng::seed_from_u64(2);
    for i in 0..N {
        let q = quaternion(&mut rng, i);
        let r = match i % 3 {
            0 => q.to_rotation_matrix(),
            1 => q.to_rotation_matrix() * quaternion(&mut rng, i + 1).to_rotation_matrix(),
            _ => EulerAngles::new(
                [sym(&mut rng) * 4.0, sym(&mut rng), 2.0],
                "zxz".parse().unwrap(),
            )
            .to_rotation_matrix(),
        };
        same(r, |r| rows(r.to_rows()));
        let r32: RotationMatrix<f32> = q.cast::<f32>().to_rotation_matrix();
        same(r32, |r| rows(r.to_rows()));
        let m = Matrix3::from_rows([0, 1, 2].map(|_| vector(&mut rng, i).to_array()));
        same(m, |m| rows(m.to_rows()));
    }
}

#[test]
fn vectors_and_three_parameter_forms_round_trip_bit_for_bit() {
    let mut rng = StdRng::seed_from_u64(3);
    for i in 0..N {
        let v = vector(&mut rng, i);
        same(v, |v| v3(*v).to_vec());
        same(AngularVelocity::new(v), |w| v3(w.0).to_vec());
        same(RotationVector::new(v).unwrap(), |r| v3(r.vector()).to_vec());
        same(Mrp::new(v).unwrap(), |p| v3(p.vector()).to_vec());
        let n = match i % 3 {
            0 => UnitVector3::from_vector(v).unwrap(),
            1 => axis(&mut rng),
            _ => UnitVector3::new_unchecked(Vector3::new(0.0, -1.0, v.x.abs().min(1e-300))),
        };
        same(n, |n| n.to_array().to_vec());
        let q = quaternion(&mut rng, i);
        same(RotationVector::from_quaternion(q), |r| {
            v3(r.vector()).to_vec()
        });
        same(Mrp::from_quaternion(q), |p| v3(p.vector()).to_vec());
        let n32: UnitVector3<f32> =
            UnitVector3::new(sym(&mut rng) as f32, v.y as f32, 1.0).unwrap();
        same(n32, |n| n.to_array().to_vec());
    }
}

#[test]
fn axis_angles_round_trip_bit_for_bit() {
    let mut rng = StdRng::seed_from_u64(4);
    let key = |a: &AxisAngle| {
        let n = a.axis().map_or([f64::NAN; 3], |n| n.to_array());
        vec![n[0], n[1], n[2], a.angle()]
    };
    let key32 = |a: &AxisAngle<f32>| {
        let n = a.axis().map_or([f32::NAN; 3], |n| n.to_array());
        vec![n[0], n[1], n[2], a.angle()]
    };
    same(AxisAngle::identity(), key);
    for i in 0..N {
        let q = quaternion(&mut rng, i);
        same(AxisAngle::from_quaternion(q), key);
        same(AxisAngle::new(axis(&mut rng), sym(&mut rng) * 100.0), key);
        same(AxisAngle::<f32>::from_quaternion(q.cast()), key32);
    }
}

/// Angles and convention bit for bit; the lock is that of the angles (middle angle exactly
/// singular). Extraction can differ from that only where the rotation is not exactly locked but
/// its middle angle rounds onto the singular value: there the angles, which are all that is
/// written, describe a locked rotation, and the read value says so.
fn same_angles<T: Real + Serialize + DeserializeOwned>(e: EulerAngles<T>, extracted: bool) {
    let (s, b) = back(&e);
    assert_eq!(bits(&b.angles()), bits(&e.angles()), "{s}");
    assert_eq!(b.convention(), e.convention(), "{s}");
    let m = e.angles()[1];
    let (pi, half) = (T::PI, T::PI * T::HALF);
    let singular = if e.convention().sequence.is_proper() {
        m == T::ZERO || m == pi
    } else {
        m.abs() == half
    };
    assert_eq!(b.gimbal_lock().is_some(), singular, "{s}");
    // Extracted from a quaternion at an exact lock, the middle angle is exactly singular: the
    // value comes back `==`, lock included.
    if extracted && e.gimbal_lock().is_some() {
        assert_eq!(b, e, "{s}");
    }
}

#[test]
fn euler_angles_round_trip_bit_for_bit_with_the_lock_recomputed() {
    let mut rng = StdRng::seed_from_u64(5);
    let conventions: Vec<EulerConvention> = EulerConvention::all().collect();
    let mut locked = 0;
    for i in 0..N {
        let c = conventions[i % conventions.len()];
        same(c, |_| Vec::<f64>::new());
        // Extracted angles, every fourth at an exact lock (identity, half turns, their products
        // with a turn about the first axis).
        let q = if i % 4 == 0 {
            let e = EulerAngles::new([sym(&mut rng) * 3.0, 0.0, 0.0], c);
            let mid = if c.sequence.is_proper() {
                [0.0, PI][i % 8 / 4]
            } else {
                PI / 2.0
            };
            EulerAngles::new([e.angles()[0], mid, 0.0], c).to_quaternion()
        } else {
            quaternion(&mut rng, i)
        };
        let e = EulerAngles::from_quaternion(q, c);
        locked += usize::from(e.gimbal_lock().is_some());
        same_angles(e, true);
        // From a matrix the lock is taken from the quaternion while the middle angle comes from
        // the matrix entries, and the two can disagree at a lock (middle exactly pi with no
        // lock, or a lock with a middle angle an ulp off): the angles come back bit for bit,
        // the lock as the angles say.
        same_angles(
            EulerAngles::from_rotation_matrix(q.to_rotation_matrix(), c),
            false,
        );
        same_angles(EulerAngles::<f32>::from_quaternion(q.cast(), c), true);
        // Made from angles (no lock unless the middle one is exactly singular).
        let e = EulerAngles::new([sym(&mut rng) * 9.0, sym(&mut rng), sym(&mut rng)], c);
        same(e, |e| e.angles().to_vec());
        let at_lock = [sym(&mut rng), [0.0, PI, PI / 2.0][i % 3], 0.0];
        same_angles(EulerAngles::new(at_lock, c), false);
    }
    assert!(locked > N / 10, "only {locked} locked values");
}

#[test]
fn davenport_axes_round_trip_bit_for_bit() {
    let mut rng = StdRng::seed_from_u64(6);
    let key = |d: &DavenportAxes| {
        d.axes()
            .iter()
            .flat_map(|n| n.to_array())
            .collect::<Vec<_>>()
    };
    let mut made = 0;
    for i in 0..N {
        let n2 = axis(&mut rng);
        let perp = |rng: &mut StdRng| {
            UnitVector3::from_vector(n2.into_inner().cross(axis(rng).into_inner())).unwrap()
        };
        let frame = [Frame::Intrinsic, Frame::Extrinsic][i % 2];
        let (n1, n3) = (perp(&mut rng), perp(&mut rng));
        if let Ok(d) = DavenportAxes::new([n1, n2, n3], frame) {
            same(d, key);
            made += 1;
        }
        let z = UnitVector3::z_axis();
        same(
            DavenportAxes::new([z, UnitVector3::x_axis(), z], frame).unwrap(),
            key,
        );
    }
    assert!(made > N / 2, "only {made} axis sets within tolerance");
}

#[test]
fn planar_types_round_trip_bit_for_bit() {
    let mut rng = StdRng::seed_from_u64(7);
    let cs = |r: &Rotation2| vec![r.cos(), r.sin()];
    let cs32 = |r: &Rotation2<f32>| vec![r.cos(), r.sin()];
    let d_key = |d: &Displacement2| rows(d.to_homogeneous());
    for i in 0..N {
        let tiny = 10f64.powi(-rng.random_range(1..=17));
        let t = match i % 5 {
            0 => sym(&mut rng) * PI,
            1 => tiny,
            2 => PI - tiny,
            3 => -PI + tiny,
            _ => [0.0, PI / 2.0, PI, -PI / 2.0][i % 4],
        };
        let r = Rotation2::from_angle(t);
        same(r, cs);
        same(r.then(Rotation2::from_angle(sym(&mut rng))), cs);
        same(Rotation2::<f32>::from_angle(t as f32), cs32);
        let sub = f64::from_bits(rng.random_range(1..1u64 << 52));
        same(Rotation2::from_cos_sin_unchecked(-1.0, sub), cs);
        let v = vector(&mut rng, i);
        let p = Vector2::new(v.x, v.y);
        same(p, |p| vec![p.x, p.y]);
        same(Twist2::new(v.x, v.y, v.z), |x| x.to_array().to_vec());
        let d = Displacement2::new(r, p);
        same(d, d_key);
        same(
            Displacement2::from_pose(sym(&mut rng), sym(&mut rng), t).unwrap(),
            d_key,
        );
        let pole = Pole::Rotation {
            center: p,
            angle: t,
        };
        same(pole, |_| Vec::<f64>::new());
        same(Pole::Translation(p), |_| Vec::<f64>::new());
        let d32: Displacement2<f32> = Displacement2::new(r.cast(), Vector2::new(v.x as f32, 0.5));
        if d32.is_finite() {
            same(d32, |d| rows(d.to_homogeneous()));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The documented shapes, written by hand.

#[test]
fn the_documented_shapes_are_what_is_written() {
    let r =
        RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]).unwrap();
    assert_eq!(json(&r), "[[1.0,0.0,0.0],[0.0,0.0,-1.0],[0.0,1.0,0.0]]");
    let m = Matrix3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 10.0]]);
    assert_eq!(json(&m), "[[1.0,2.0,3.0],[4.0,5.0,6.0],[7.0,8.0,10.0]]");
    let q = UnitQuaternion::from_wxyz([-0.5, 0.5, 0.5, 0.5]).unwrap();
    assert_eq!(json(&q), r#"{"w":-0.5,"x":0.5,"y":0.5,"z":0.5}"#);
    assert_eq!(
        json(&UnitVector3::<f64>::z_axis()),
        r#"{"x":0.0,"y":0.0,"z":1.0}"#
    );
    let c: EulerConvention = "ZYZ".parse().unwrap();
    assert_eq!(json(&c), r#""ZYZ""#);
    assert_eq!(json(&"zyx".parse::<EulerConvention>().unwrap()), r#""zyx""#);
    let e = EulerAngles::new([0.5, 0.0, 0.0], c);
    assert_eq!(json(&e), r#"{"convention":"ZYZ","angles":[0.5,0.0,0.0]}"#);
    let aa = AxisAngle::new(UnitVector3::z_axis(), 0.5);
    assert_eq!(
        json(&aa),
        r#"{"axis":{"x":0.0,"y":0.0,"z":1.0},"angle":0.5}"#
    );
    assert_eq!(
        json(&AxisAngle::<f64>::identity()),
        r#"{"axis":null,"angle":0.0}"#
    );
    let rv = RotationVector::new(Vector3::new(0.0, 0.0, 0.5)).unwrap();
    assert_eq!(json(&rv), r#"{"x":0.0,"y":0.0,"z":0.5}"#);
    assert_eq!(
        json(&Rotation2::from_cos_sin(0.0, 1.0).unwrap()),
        r#"{"cos":0.0,"sin":1.0}"#
    );
    let d = Displacement2::from_pose(1.0, 2.0, 0.0).unwrap();
    assert_eq!(json(&d), "[[1.0,-0.0,1.0],[0.0,1.0,2.0],[0.0,0.0,1.0]]");
    assert_eq!(
        json(&Twist2::new(1.0, 0.0, 0.5)),
        r#"{"vx":1.0,"vy":0.0,"omega":0.5}"#
    );
    let pole = Pole::Rotation {
        center: Vector2::new(1.0, 2.0),
        angle: 0.5,
    };
    assert_eq!(
        json(&pole),
        r#"{"Rotation":{"center":{"x":1.0,"y":2.0},"angle":0.5}}"#
    );
    let z: UnitVector3 = UnitVector3::z_axis();
    let dav = DavenportAxes::new([z, UnitVector3::y_axis(), z], Frame::Intrinsic).unwrap();
    assert_eq!(
        json(&dav),
        r#"{"axes":[{"x":0.0,"y":0.0,"z":1.0},{"x":0.0,"y":1.0,"z":0.0},{"x":0.0,"y":0.0,"z":1.0}],"frame":"Intrinsic"}"#
    );
}

#[test]
fn hand_written_json_is_accepted() {
    // The lecture's example, by rows: it sends y to z.
    let r: RotationMatrix = read("[[1,0,0],[0,0,-1],[0,1,0]]");
    assert_eq!(r * Vector3::Y, Vector3::Z);
    let m: Matrix3 = read("[[1,2,3],[4,5,6],[7,8,10]]");
    assert_eq!(m.get(0, 2), 3.0);
    let q: UnitQuaternion = read(r#"{"z":0,"y":0,"x":1,"w":0}"#);
    assert_eq!(q.to_wxyz(), [0.0, 1.0, 0.0, 0.0]);
    let q32: UnitQuaternion<f32> = read(r#"{"w":1,"x":0,"y":0,"z":0}"#);
    assert_eq!(q32, UnitQuaternion::identity());
    let e: EulerAngles = read(r#"{"convention":"zyz","angles":[0.1,0.2,0.3]}"#);
    assert_eq!(
        (e.convention().to_string(), e.angles()),
        ("zyz".into(), [0.1, 0.2, 0.3])
    );
    let c: EulerConvention = read(r#""XYZ""#);
    assert_eq!(c.to_string(), "XYZ");
    let aa: AxisAngle = read(r#"{"axis":{"x":0,"y":0,"z":1},"angle":0.5}"#);
    assert_eq!((aa.axis(), aa.angle()), (Some(UnitVector3::z_axis()), 0.5));
    let id: AxisAngle = read(r#"{"axis":null,"angle":0}"#);
    assert_eq!(id, AxisAngle::identity());
    let mrp: Mrp = read(r#"{"x":0,"y":0,"z":1}"#);
    assert!((mrp.angle() - PI).abs() < 1e-15);
    let r2: Rotation2 = read(r#"{"cos":0,"sin":1}"#);
    assert_eq!(r2.angle(), PI / 2.0);
    let d: Displacement2 = read("[[0,-1,1],[1,0,2],[0,0,1]]");
    assert_eq!(d.to_pose(), [1.0, 2.0, PI / 2.0]);
    let pole: Pole = read(r#"{"Translation":{"x":1,"y":0}}"#);
    assert_eq!(pole, Pole::Translation(Vector2::X));
    let xi: Twist2 = read(r#"{"vx":1,"vy":0,"omega":0.5}"#);
    assert_eq!(xi, Twist2::new(1.0, 0.0, 0.5));
    let dav: DavenportAxes = read(
        r#"{"axes":[{"x":0,"y":0,"z":1},{"x":1,"y":0,"z":0},{"x":0,"y":0,"z":1}],"frame":"Extrinsic"}"#,
    );
    assert_eq!(dav.frame(), Frame::Extrinsic);

    // Printed to 8 digits (1e-8 from orthonormal): within the tolerance, projected as
    // `from_rows` does; likewise a quaternion of 9 digits is normalised.
    let r: RotationMatrix = read("[[0.95533649,-0.29552021,0],[0.29552021,0.95533649,0],[0,0,1]]");
    assert!(r.orthonormality_defect() < 4.0 * f64::EPSILON);
    assert!((r.angle() - 0.3).abs() < 1e-8);
    let q: UnitQuaternion = read(r#"{"w":0.98877108,"x":0,"y":0,"z":0.14943813}"#);
    let [w, x, y, z] = q.to_wxyz();
    assert!((w * w + x * x + y * y + z * z - 1.0).abs() <= 2.0 * f64::EPSILON);
    let n: UnitVector3 = read(r#"{"x":0.70710678,"y":0.70710678,"z":0}"#);
    assert!((n.into_inner().norm() - 1.0).abs() <= f64::EPSILON);
    let d: Displacement2 = read("[[0.95533649,-0.29552021,3],[0.29552021,0.95533649,4],[0,0,1]]");
    assert_eq!(d.translation(), Vector2::new(3.0, 4.0));
}

#[test]
fn the_lock_is_recomputed_from_the_angles_never_read() {
    let e: EulerAngles = read(r#"{"convention":"ZYZ","angles":[0.5,0,0]}"#);
    assert_eq!(e.gimbal_lock(), Some(GimbalLock::Sum));
    let e: EulerAngles = read(r#"{"convention":"ZYZ","angles":[0.5,0.2,0]}"#);
    assert_eq!(e.gimbal_lock(), None);
    let msg = refused::<EulerAngles>(r#"{"convention":"ZYZ","angles":[0.5,0.2,0],"lock":"Sum"}"#);
    assert!(msg.contains("unknown field `lock`"), "{msg}");
    // Every exact lock of every convention, as extraction reports it.
    for c in EulerConvention::all() {
        for q in [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ] {
            let e = EulerAngles::from_quaternion(UnitQuaternion::from_wxyz(q).unwrap(), c);
            let q2 = EulerAngles::new([0.0, e.angles()[1], 0.0], c).to_quaternion();
            let locked =
                EulerAngles::from_quaternion(q2 * UnitQuaternion::from_wxyz(q).unwrap(), c);
            for e in [e, locked] {
                let b: EulerAngles = back(&e).1;
                assert_eq!(b.gimbal_lock(), e.gimbal_lock(), "{c}: {e:?}");
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Invalid values: refused, with the library's message.

#[test]
fn invalid_values_are_refused_with_the_library_message() {
    let m = refused::<UnitQuaternion>(r#"{"w":2,"x":0,"y":0,"z":0}"#);
    assert!(
        m.contains("quaternion squared length |q|^2 4 is outside"),
        "{m}"
    );
    let m = refused::<UnitQuaternion>(r#"{"w":0,"x":0,"y":0,"z":0}"#);
    assert!(m.contains("zero length"), "{m}");
    let m = refused::<UnitQuaternion<f32>>(r#"{"w":0,"x":0,"y":3,"z":4}"#);
    assert!(m.contains("is outside"), "{m}");
    let m = refused::<UnitQuaternion>(r#"{"w":1,"x":0,"y":0}"#);
    assert!(m.contains("missing field `z`"), "{m}");
    let m = refused::<UnitQuaternion>(r#"{"w":1,"x":0,"y":0,"z":0,"s":1}"#);
    assert!(m.contains("unknown field `s`"), "{m}");
    assert!(serde_json::from_str::<UnitQuaternion>(r#"{"w":1e999,"x":0,"y":0,"z":0}"#).is_err());
    // An array is read as the fields in order, [w, x, y, z] (serde's rule for structs).
    let q: UnitQuaternion = read("[0,0,0,1]");
    assert_eq!(q.to_wxyz(), [0.0, 0.0, 0.0, 1.0]);
    let m = refused::<UnitQuaternion>("[1,0,0]");
    assert!(m.contains("invalid length 3"), "{m}");

    let m = refused::<RotationMatrix>("[[1,0,0],[0.1,1,0],[0,0,1]]");
    assert!(
        m.contains("not a rotation") && m.contains("columns 1 and 2"),
        "{m}"
    );
    let m = refused::<RotationMatrix>("[[1,0,0],[0,1,0],[0,0,-1]]");
    assert!(m.contains("reflection") && m.contains("-1"), "{m}");
    let m = refused::<RotationMatrix>("[[0,0,0],[0,0,0],[0,0,0]]");
    assert!(m.contains("not a rotation"), "{m}");
    let m = refused::<RotationMatrix>(
        r#"{"cols":[{"x":1,"y":0,"z":0},{"x":0,"y":1,"z":0},{"x":0,"y":0,"z":1}]}"#,
    );
    assert!(m.contains("invalid type"), "{m}");
    let m = refused::<RotationMatrix>("[[1,0,0],[0,1,0]]");
    assert!(m.contains("invalid length"), "{m}");

    let m = refused::<UnitVector3>(r#"{"x":1,"y":1,"z":0}"#);
    assert!(m.contains("axis squared length |n|^2 2 is outside"), "{m}");
    let m = refused::<UnitVector3>(r#"{"x":0,"y":0,"z":0}"#);
    assert!(m.contains("zero length"), "{m}");
    let m = refused::<Vector3>(r#"{"x":0,"y":0,"z":0,"w":1}"#);
    assert!(m.contains("unknown field `w`"), "{m}");

    for bad in [r#""ZYz""#, r#""ZZY""#, r#""abc""#, r#""""#, r#""ZYZX""#] {
        let m = refused::<EulerConvention>(bad);
        assert!(m.contains("invalid Euler sequence"), "{bad}: {m}");
    }
    let m = refused::<EulerConvention>(r#"{"sequence":"ZYZ","frame":"Intrinsic"}"#);
    assert!(m.contains("an Euler convention such as \"ZYZ\""), "{m}");
    let m = refused::<EulerAngles>(r#"{"convention":"ZYZ","angles":[0,0]}"#);
    assert!(m.contains("invalid length"), "{m}");

    let m = refused::<AxisAngle>(r#"{"axis":null,"angle":1.0}"#);
    assert!(m.contains("needs an axis"), "{m}");
    let m = refused::<AxisAngle>(r#"{"axis":{"x":0,"y":0,"z":0},"angle":1.0}"#);
    assert!(m.contains("zero length"), "{m}");
    assert!(serde_json::from_str::<RotationVector>(r#"{"x":1,"y":2}"#).is_err());
    let m = refused::<RotationVector>(r#"{"x":1.5e308,"y":1.5e308,"z":1.5e308}"#);
    assert!(
        m.contains("rotation vector length contains a non-finite number"),
        "{m}"
    );
    assert!(serde_json::from_str::<Mrp>("[1,2,3,4]").is_err());

    let m = refused::<DavenportAxes>(
        r#"{"axes":[{"x":0,"y":0,"z":1},{"x":1,"y":0,"z":1e-9},{"x":0,"y":0,"z":1}],"frame":"Extrinsic"}"#,
    );
    assert!(m.contains("must be orthogonal"), "{m}");
    let m = refused::<DavenportAxes>(r#"{"axes":[],"frame":"Extrinsic"}"#);
    assert!(m.contains("invalid length"), "{m}");

    let m = refused::<Rotation2>(r#"{"cos":2,"sin":0}"#);
    assert!(m.contains("cos^2 + sin^2 4 is outside"), "{m}");
    let m = refused::<Rotation2>(r#"{"cos":0,"sin":0}"#);
    assert!(m.contains("zero length"), "{m}");
    let m = refused::<Displacement2>("[[1,0,0],[0,1,0],[0.5,0,1]]");
    assert!(m.contains("not homogeneous"), "{m}");
    let m = refused::<Displacement2>("[[1,0,0],[0,-1,0],[0,0,1]]");
    assert!(m.contains("reflection"), "{m}");
    let m = refused::<Displacement2>("[[1,0.1,0],[0,1,0],[0,0,1]]");
    assert!(m.contains("not a rotation"), "{m}");
    let m = refused::<Twist2>(r#"{"vx":1,"vy":0,"omega":0,"w":1}"#);
    assert!(m.contains("unknown field `w`"), "{m}");
}
