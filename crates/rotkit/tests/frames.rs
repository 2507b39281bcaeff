//! Frames in the types: the passing counterpart of every compile-fail rule in tests/frames_ui,
//! and the checks that tagging changes nothing (the same numbers, the same size, the same auto
//! traits, serde the same bytes).

use rotkit::frames::{AngVel, Disp2, Frame, PlanarTwist, Point2, Point3, Rot, Vec2, Vec3};
// The uses need a heap (feature `alloc`, on with `std`), as their untagged counterparts do.
#[cfg(feature = "alloc")]
use rotkit::frames::{
    angular_velocity_body, angular_velocity_space, chordal_mean, geodesic_mean, twists_body,
    twists_space,
};
use rotkit::{
    AngularVelocity, Displacement2, RotationMatrix, RotationVector, Twist2, UnitQuaternion,
    UnitVector3, Vector2, Vector3,
};

rotkit::frame!(World, Base, Wrist, Tool, Space, Body);

fn q(axis: UnitVector3, angle: f64) -> UnitQuaternion {
    UnitQuaternion::from_axis_angle(axis, angle)
}

fn close(a: Vector3, b: Vector3) -> bool {
    (a - b).norm() <= 4.0 * f64::EPSILON * (1.0 + b.norm())
}

// A frame that is neither Send nor Sync nor Unpin-relevant: the markers must not leak into the
// wrappers' auto traits.
struct Raw(#[allow(dead_code)] *const ());
impl Frame for Raw {
    const NAME: &'static str = "Raw";
}

#[test]
fn composition_matches_the_untagged_product_and_the_chain_meets() {
    let (wb, bw, wt) = (
        q(UnitVector3::z_axis(), 0.3),
        q(UnitVector3::x_axis(), -0.7),
        q(UnitVector3::y_axis(), 1.1),
    );
    let world_base: Rot<World, Base> = Rot::from_untagged(wb);
    let base_wrist: Rot<Base, Wrist> = Rot::from_untagged(bw);
    let wrist_tool: Rot<Wrist, Tool> = Rot::from_untagged(wt);
    let world_tool: Rot<World, Tool> = world_base * base_wrist * wrist_tool;
    assert_eq!(world_tool.into_untagged(), wb * bw * wt);
    // Every representation: the same chain in matrices.
    let m: Rot<World, Tool, RotationMatrix> =
        world_base.to_repr::<RotationMatrix>() * base_wrist.to_repr() * wrist_tool.to_repr();
    assert!(m.to_repr::<UnitQuaternion>().angle_to(world_tool) < 4.0 * f64::EPSILON);
    let v: Rot<World, Tool, RotationVector> = world_tool.to_repr();
    assert!(v.angle_to(world_tool.to_repr()) < 4.0 * f64::EPSILON);
}

#[test]
fn inverse_swaps_the_tags_and_acting_gives_the_target_frame() {
    let r = q(UnitVector3::new(1.0, 2.0, 3.0).unwrap(), 0.8);
    let a_b: Rot<World, Body> = Rot::from_untagged(r);
    let b_a: Rot<Body, World> = a_b.inverse();
    assert_eq!(b_a.into_untagged(), r.inverse());
    let p_b: Point3<Body> = Point3::new(1.0, -2.0, 0.5);
    let p_w: Point3<World> = a_b * p_b;
    assert_eq!(p_w.into_untagged(), r * Vector3::new(1.0, -2.0, 0.5));
    let back: Point3<Body> = b_a * p_w;
    assert!(close(back.into_untagged(), p_b.into_untagged()));
    let v: Vec3<World> = a_b * Vec3::<Body>::new(0.0, 0.0, 1.0);
    assert_eq!(v.into_untagged(), r * Vector3::Z);
    assert_eq!(Rot::<World, World>::identity() * p_w, p_w);
}

#[test]
fn point_and_vector_algebra_within_one_frame() {
    let p: Point3<World> = Point3::new(1.0, 2.0, 3.0);
    let r: Point3<World> = Point3::new(0.5, 0.5, 0.5);
    let d: Vec3<World> = p - r;
    assert_eq!(d.into_untagged(), Vector3::new(0.5, 1.5, 2.5));
    assert_eq!(r + d, p);
    assert_eq!(p - d, r);
    assert_eq!((d + d - d * 2.0).norm(), 0.0);
    assert_eq!((-d).dot(d), -d.dot(d));
    assert_eq!(Point3::<World>::origin() + d - d, Point3::origin());
    let p2: Point2<Base> = Point2::new(1.0, 1.0);
    let v2: Vec2<Base> = p2 - Point2::origin();
    assert_eq!(v2.into_untagged(), Vector2::new(1.0, 1.0));
}

#[cfg(feature = "alloc")]
#[test]
fn body_and_space_rates_integrate_to_the_same_pose() {
    let a_b: Rot<Space, Body> = Rot::from_untagged(q(UnitVector3::x_axis(), 0.4));
    let gyro: AngVel<Body> = AngVel::new(0.1, -0.2, 0.3);
    let in_space: AngVel<Space> = a_b * gyro;
    let by_body = a_b.integrate_body(gyro, 0.5);
    let by_space = a_b.integrate_space(in_space, 0.5);
    assert!(by_body.angle_to(by_space) < 4.0 * f64::EPSILON);
    // The untagged counterpart: body increments right, space increments left.
    let step = UnitQuaternion::exp(Vector3::new(0.1, -0.2, 0.3) * 0.5);
    assert!(by_body.into_untagged().angle_to(a_b.into_untagged() * step) < 4.0 * f64::EPSILON);
    // A point of the body moves with w x p.
    let pv: Vec3<Body> = gyro.point_velocity(Point3::new(1.0, 0.0, 0.0));
    assert_eq!(
        pv.into_untagged(),
        Vector3::new(0.1, -0.2, 0.3).cross(Vector3::X)
    );
}

#[test]
fn then_is_fixed_frame_and_then_local_is_body_frame() {
    let (r, m) = (q(UnitVector3::x_axis(), 0.4), q(UnitVector3::z_axis(), 0.9));
    let a_b: Rot<World, Body> = Rot::from_untagged(r);
    let in_world: Rot<World, World> = Rot::from_untagged(m);
    let in_body: Rot<Body, Body> = Rot::from_untagged(m);
    assert_eq!(a_b.then(in_world).into_untagged(), r.then(m));
    assert_eq!(a_b.then_local(in_body).into_untagged(), r.then_local(m));
}

#[test]
fn in_frame_changes_the_tags_and_agrees_with_the_untagged_method() {
    let (ab, mb) = (q(UnitVector3::y_axis(), 0.6), q(UnitVector3::z_axis(), 0.9));
    let a_b: Rot<World, Body> = Rot::from_untagged(ab);
    let in_b: Rot<Body, Body> = Rot::from_untagged(mb);
    let in_a: Rot<World, World> = in_b.in_frame(a_b);
    assert_eq!(in_a.into_untagged(), mb.in_frame(ab));
    let p: Point3<Body> = Point3::new(0.3, 0.2, 0.1);
    assert!(close(
        (in_a * (a_b * p)).into_untagged(),
        (a_b * (in_b * p)).into_untagged()
    ));
}

#[cfg(feature = "alloc")]
#[test]
fn the_uses_keep_the_frames() {
    let z = UnitVector3::z_axis();
    let rs: Vec<Rot<World, Base>> = [0.1, 0.3, 0.5]
        .iter()
        .map(|&a| Rot::from_untagged(q(z, a)))
        .collect();
    let mid: Rot<World, Base> = rs[0].slerp(rs[2], 0.5);
    assert!((mid.angle() - 0.3).abs() < 4.0 * f64::EPSILON);
    let c: Rot<World, Base> = chordal_mean(&rs, None).unwrap();
    let g: Rot<World, Base> = geodesic_mean(&rs, Some(&[1.0, 1.0, 1.0])).unwrap();
    assert!(c.angle_to(mid) < 4.0 * f64::EPSILON && g.angle_to(mid) < 4.0 * f64::EPSILON);
    // Errors pass through untouched.
    assert!(chordal_mean::<World, Base, f64>(&[], None).is_err());

    let times: Vec<f64> = (0..8).map(|i| 0.1 * i as f64).collect();
    let w = Vector3::new(0.2, 0.1, -0.4);
    let start = q(UnitVector3::x_axis(), 1.0);
    let poses: Vec<Rot<Space, Body>> = times
        .iter()
        .map(|&t| Rot::from_untagged(start * UnitQuaternion::exp(w * t)))
        .collect();
    let body: Vec<AngVel<Body>> = angular_velocity_body(&times, &poses, 4).unwrap();
    let space: Vec<AngVel<Space>> = angular_velocity_space(&times, &poses, 4).unwrap();
    for ((b, s), pose) in body.iter().zip(&space).zip(&poses) {
        assert!((b.into_untagged().0 - w).norm() < 1e-13);
        // The space rate is the body rate written in space.
        let mapped: AngVel<Space> = *pose * *b;
        assert!((mapped.into_untagged().0 - s.into_untagged().0).norm() < 1e-13);
    }
    assert!(angular_velocity_body(&times, &poses, 3).is_err());

    let xi = Twist2::new(1.0, 0.5, 0.7);
    let d0 = Displacement2::from_pose(1.0, 2.0, 0.3).unwrap();
    let samples: Vec<(f64, Disp2<World, Body>)> = [0.0, 0.2, 0.5, 0.6]
        .iter()
        .map(|&t| (t, Disp2::from_untagged(d0 * Displacement2::exp(xi * t))))
        .collect();
    let tb: Vec<PlanarTwist<Body>> = twists_body(&samples).unwrap();
    let ts: Vec<PlanarTwist<World>> = twists_space(&samples).unwrap();
    for ((b, s), (_, d)) in tb.iter().zip(&ts).zip(&samples) {
        assert!(
            (b.into_untagged() - xi)
                .to_array()
                .iter()
                .all(|e| e.abs() < 1e-13)
        );
        let mapped: PlanarTwist<World> = d.transform_twist(*b);
        let diff = (mapped - *s).into_untagged().to_array();
        assert!(diff.iter().all(|e| e.abs() < 1e-12), "{diff:?}");
    }
}

#[test]
fn planar_chain_and_odometry() {
    let map_odom: Disp2<World, Base> =
        Disp2::from_untagged(Displacement2::from_pose(1.0, 0.0, 0.5).unwrap());
    let odom_robot: Disp2<Base, Body> =
        Disp2::from_untagged(Displacement2::from_pose(0.0, 2.0, -0.2).unwrap());
    let map_robot: Disp2<World, Body> = map_odom * odom_robot;
    assert_eq!(
        map_robot.into_untagged(),
        map_odom.into_untagged() * odom_robot.into_untagged()
    );
    let p: Point2<World> = map_robot * Point2::<Body>::new(1.0, 0.0);
    assert_eq!(
        p.into_untagged(),
        map_robot.into_untagged().transform_point(Vector2::X)
    );
    let back: Point2<Body> = map_robot.inverse() * p;
    assert!((back.into_untagged() - Vector2::X).norm() < 1e-15);
    // Free vectors only rotate.
    let v: Vec2<World> = map_robot * Vec2::<Body>::new(1.0, 0.0);
    assert!((v.norm() - 1.0).abs() < 1e-15);
    // Odometry: body steps; a body twist integrated in the body frame.
    let step: Disp2<Body, Body> =
        Disp2::from_untagged(Displacement2::from_pose(0.1, 0.0, 0.05).unwrap());
    let moved = map_robot.then_local(step);
    assert_eq!(moved, map_robot * step);
    let xi: PlanarTwist<Body> = PlanarTwist::new(0.1, 0.0, 0.05);
    let by_body = map_robot.integrate_body(xi, 1.0);
    let by_space = map_robot.integrate_space(map_robot.transform_twist(xi), 1.0);
    let d = (
        by_body.into_untagged().to_pose(),
        by_space.into_untagged().to_pose(),
    );
    assert!(
        d.0.iter().zip(&d.1).all(|(a, b)| (a - b).abs() < 1e-14),
        "{d:?}"
    );
    let half: Disp2<Body, Body> =
        Disp2::from_untagged(Displacement2::from_pose(0.0, 0.0, 1.0).unwrap());
    let in_world: Disp2<World, World> = half.in_frame(map_robot);
    assert_eq!(
        in_world.into_untagged(),
        half.into_untagged().in_frame(map_robot.into_untagged())
    );
    let mid = Disp2::<World, Body>::aligned().interpolate(map_robot, 0.5);
    assert!((mid.angle() - map_robot.angle() / 2.0).abs() < 1e-15);
}

#[test]
fn tagging_costs_no_size_and_changes_no_auto_trait() {
    use core::mem::size_of;
    assert_eq!(size_of::<Rot<Raw, Raw>>(), size_of::<UnitQuaternion>());
    assert_eq!(
        size_of::<Rot<Raw, Raw, RotationMatrix<f32>>>(),
        size_of::<RotationMatrix<f32>>()
    );
    assert_eq!(size_of::<Disp2<Raw, Raw>>(), size_of::<Displacement2>());
    assert_eq!(size_of::<Point3<Raw>>(), size_of::<Vector3>());
    assert_eq!(size_of::<AngVel<Raw>>(), size_of::<AngularVelocity>());
    assert_eq!(size_of::<PlanarTwist<Raw>>(), size_of::<Twist2>());
    fn send_sync<X: Send + Sync + Unpin + Copy + 'static>() {}
    send_sync::<Rot<Raw, Raw>>();
    send_sync::<Disp2<Raw, Raw>>();
    send_sync::<Point3<Raw>>();
    send_sync::<Vec2<Raw>>();
    send_sync::<AngVel<Raw>>();
    send_sync::<PlanarTwist<Raw>>();
}

#[test]
fn debug_names_the_frames_and_f32_works() {
    let r: Rot<World, Tool> = Rot::identity_like();
    let s = format!("{r:?}");
    assert!(s.starts_with("Rot<World, Tool>("), "{s}");
    let p: Point3<Base, f32> = Point3::new(1.0, 2.0, 3.0);
    assert!(format!("{p:?}").starts_with("Point3<Base>("));
    let r32: Rot<Base, Body, UnitQuaternion<f32>> =
        Rot::from_untagged(UnitQuaternion::<f32>::identity());
    let _: Point3<Base, f32> = r32 * Point3::<Body, f32>::new(1.0, 0.0, 0.0);
}

trait IdentityLike {
    fn identity_like() -> Self;
}
impl<A, B> IdentityLike for Rot<A, B> {
    fn identity_like() -> Self {
        Rot::aligned()
    }
}

#[cfg(feature = "serde")]
#[test]
fn serde_writes_the_untagged_value_and_reads_it_back() {
    let r = q(UnitVector3::y_axis(), 0.25);
    let tagged: Rot<World, Body> = Rot::from_untagged(r);
    let json = serde_json::to_string(&tagged).unwrap();
    assert_eq!(json, serde_json::to_string(&r).unwrap());
    // Reading goes through the untagged type's own check (which renormalises).
    let back: Rot<World, Body> = serde_json::from_str(&json).unwrap();
    let untagged: UnitQuaternion = serde_json::from_str(&json).unwrap();
    assert_eq!(back.into_untagged(), untagged);
    let d: Disp2<World, Body> =
        Disp2::from_untagged(Displacement2::from_pose(1.0, 2.0, 0.5).unwrap());
    let back: Disp2<World, Body> =
        serde_json::from_str(&serde_json::to_string(&d).unwrap()).unwrap();
    assert_eq!(back, d);
    let w: AngVel<Body> = AngVel::new(1.0, 2.0, 3.0);
    let json = serde_json::to_string(&w).unwrap();
    assert_eq!(json, serde_json::to_string(&w.into_untagged()).unwrap());
    assert_eq!(serde_json::from_str::<AngVel<Body>>(&json).unwrap(), w);
    let p: Point3<World> = Point3::new(1.0, 2.0, 3.0);
    let json = serde_json::to_string(&p).unwrap();
    assert_eq!(
        json,
        serde_json::to_string(&Vector3::new(1.0, 2.0, 3.0)).unwrap()
    );
    assert_eq!(serde_json::from_str::<Point3<World>>(&json).unwrap(), p);
    // A bad value is refused as the untagged type refuses it.
    let bad = json_of_zero_quaternion();
    assert!(serde_json::from_str::<UnitQuaternion>(&bad).is_err());
    assert!(serde_json::from_str::<Rot<World, Body>>(&bad).is_err());
}

#[cfg(feature = "serde")]
fn json_of_zero_quaternion() -> String {
    let json = serde_json::to_string(&UnitQuaternion::<f64>::identity()).unwrap();
    json.replace("1.0", "0.0")
}

/// Spatial displacements: the chain composes as the lecture's notation reads, and the tags
/// follow inverse, points, vectors and the rotation part.
#[test]
fn spatial_displacement_chain() {
    use rotkit::frames::{Disp3, Point3, Rot, Vec3};
    use rotkit::{Displacement3, UnitQuaternion, UnitVector3, Vector3};
    rotkit::frame!(World, Base, Tool);
    let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.3);
    let world_base: Disp3<World, Base> =
        Disp3::from_untagged(Displacement3::new(q, Vector3::new(1.0, 2.0, 3.0)));
    let base_tool: Disp3<Base, Tool> =
        Disp3::from_untagged(Displacement3::from_translation(Vector3::new(0.5, 0.0, 0.0)));
    let world_tool: Disp3<World, Tool> = world_base * base_tool;
    let untagged = world_base.into_untagged() * base_tool.into_untagged();
    assert_eq!(world_tool.into_untagged(), untagged);
    let p: Point3<World> = world_tool * Point3::<Tool>::new(0.0, 1.0, 0.0);
    assert_eq!(p.into_untagged(), untagged.transform_point(Vector3::Y));
    let v: Vec3<World> = world_tool * Vec3::<Tool>::new(0.0, 1.0, 0.0);
    assert_eq!(v.into_untagged(), untagged.transform_vector(Vector3::Y));
    let back: Disp3<Tool, World> = world_tool.inverse();
    let id = (back * world_tool).into_untagged();
    assert!(id.angle() < 1e-15 && id.translation().norm() < 1e-15);
    let r: Rot<World, Base> = world_base.rotation();
    assert_eq!(r.into_untagged(), q);
    assert_eq!(world_base.origin(), world_base * Point3::<Base>::origin());
    let step: Disp3<Base, Base> = Disp3::from_untagged(Displacement3::from_translation(Vector3::X));
    assert_eq!(world_base.then_local(step), world_base * step);
    let m: Disp3<World, World> = step.in_frame(world_base);
    assert_eq!(world_base.then(m), m * world_base);
}
