//! The API a new user meets: code written the way the README and rustdoc show must compile with
//! no annotation beyond what nalgebra needs, and the composition orders must do what they say.

use rotkit::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// Planar odometry: steps measured by the robot compose in its body frame (`then_local`,
/// `pose * step`); `then` puts each step in the fixed frame, which is a different path.
#[test]
fn odometry_composes_in_the_body_frame() {
    let steps = [
        (1.0, 0.0, 0.0),
        (0.0, 0.0, FRAC_PI_2),
        (2.0, 0.0, 0.0),
        (0.1, 0.0, 0.3),
    ];
    let (mut body, mut times, mut fixed) = (
        Displacement2::identity(),
        Displacement2::identity(),
        Displacement2::identity(),
    );
    for (dx, dy, dt) in steps {
        let step = Displacement2::from_pose(dx, dy, dt).unwrap();
        body = body.then_local(step);
        times *= step;
        fixed = fixed.then(step);
    }
    assert_eq!(body, times);
    let [x, y, t] = body.to_pose();
    assert!(
        (x - 1.0).abs() < 1e-15 && (y - 2.1).abs() < 1e-15,
        "{x} {y}"
    );
    assert!((t - (FRAC_PI_2 + 0.3)).abs() < 1e-15);
    // The fixed-frame order (the trap): (1.715, 1.546, 1.871).
    let [x, y, _] = fixed.to_pose();
    assert!(
        (x - 1.715).abs() < 1e-3 && (y - 1.546).abs() < 1e-3,
        "{x} {y}"
    );
}

/// Gyro increments: `q.then_local(dq)` turns about the body's axes, `q.then(dq)` about the
/// space axes; the trait and every representation agree.
#[test]
fn gyro_increments_compose_in_the_body_frame() {
    let pitch = UnitQuaternion::from_axis_angle(UnitVector3::y_axis(), FRAC_PI_2);
    let roll = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), FRAC_PI_2);
    let body = UnitQuaternion::IDENTITY.then_local(pitch).then_local(roll);
    assert!((body * Vector3::X - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
    let space = UnitQuaternion::IDENTITY.then(pitch).then(roll);
    assert!((space * Vector3::X - Vector3::Y).norm() < 1e-15);
    // The same through matrices and the trait.
    let (mp, mr) = (pitch.to_rotation_matrix(), roll.to_rotation_matrix());
    assert_eq!(mp.then_local(mr), mp * mr);
    let rv: RotationVector =
        Rotation::then_local(pitch.to_rotation_vector(), roll.to_rotation_vector());
    assert!(rv.to_quaternion().angle_to(body) < 1e-15);
}

/// One calling convention: with the prelude imported, iterator closures over references, the
/// trait and the inherent methods all take values; f64 code needs no annotations.
#[test]
fn prelude_code_compiles_without_annotations() {
    let q = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), 0.5);
    assert!((q.angle().abs() - 0.5).abs() < 1e-15);
    let m = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.25);
    let qs = [q, m, q * m];
    let angles: Vec<f64> = qs.iter().map(|q| q.angle_to(m)).collect();
    assert_eq!(angles[1], 0.0);
    let r =
        RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]).unwrap();
    let both = r.then(m.to_rotation_matrix());
    assert!(both.angle() > 0.0 && Rotation::angle_to(both, both) == 0.0);
    // Scalars on either side.
    let v = Vector3::new(1.0, 2.0, 3.0);
    assert_eq!(2.0 * v, v * 2.0);
    assert_eq!(0.5 * Vector2::new(2.0, 4.0), Vector2::new(1.0, 2.0));
    // Entry points with no float argument to infer from.
    let set = super_fibonacci(1000);
    assert!(set.iter().all(|q| q.angle() <= PI));
    let grid = hopf_grid(1).unwrap();
    assert_eq!(grid.len(), 576);
    use rand::SeedableRng;
    let mut rng = rand::rngs::StdRng::seed_from_u64(1);
    let u = random_rotation(&mut rng);
    assert!(u.angle() <= PI);
    // Euler angles and the uses from the prelude.
    let e = EulerAngles::from_quaternion(q, "ZYZ".parse().unwrap());
    assert!(e.to_quaternion().angle_to(q) < 1e-15);
    let mean = chordal_mean(&qs, None).unwrap();
    assert!(mean.angle() < PI);
}

/// Generic code keeps working from the crate root.
#[test]
fn generic_code_uses_the_root_types() {
    fn half<T: rotkit::Real>(q: rotkit::UnitQuaternion<T>) -> rotkit::UnitQuaternion<T> {
        q.powf(T::HALF)
    }
    let q = rotkit::f32::UnitQuaternion::from_axis_angle(rotkit::f32::UnitVector3::x_axis(), 1.0);
    assert!((half(q).angle() - 0.5).abs() < 1e-6);
    let d: rotkit::f32::Displacement2 = rotkit::Displacement2::identity();
    assert_eq!(d.then_local(d), d);
}

/// The prelude and the Lie-group trait together: the common names resolve to one method.
#[test]
fn prelude_and_lie_group_trait_together() {
    use rotkit::LieGroup;
    let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.5);
    let i = UnitQuaternion::identity();
    assert_eq!(q.compose(i), q);
    assert_eq!(q.inverse().compose(q).angle(), 0.0);
    let v = LieGroup::log(q);
    assert!((v.z - 0.5).abs() < 1e-16);
    let d = Displacement2::identity();
    assert_eq!(d.then_local(d), d);
}
