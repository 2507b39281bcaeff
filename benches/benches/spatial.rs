//! rotkit beside glam and nalgebra, the same work on the same inputs, in one run.
//!
//! Every small operation is timed over [`BATCH`] varied inputs per iteration (so nothing is
//! constant-folded and the branchy conversions meet every branch), reading the inputs through
//! `black_box` and writing every result to an output slice; each library's loop is its own
//! non-inlined function. The conversions with data-dependent branches run again over
//! [`UNPREDICTABLE`] inputs, and beside them the proposed arrangements of
//! `rotkit_benches::candidates` (the `candidate` functions). The batch groups rotate 10^6 and
//! 10^7 points and compare with a plain copy of the same bytes.
//!
//! Run: `cargo bench -p rotkit-benches --bench spatial`, then
//! `cargo run -p rotkit-benches --release --bin bench_report` writes docs/BENCHMARKS.md.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::{DMat3, DQuat, DVec3, EulerRot};
use nalgebra as na;
use rotkit::{
    AxisAngle, DavenportAxes, EulerAngles, EulerConvention, Frame, Mrp, RotationMatrix,
    RotationVector, UnitQuaternion, UnitVector3, Vector3,
};
use rotkit_benches::{
    BATCH, Job, UNPREDICTABLE, axis_angles, binary, candidates, matrix_rows, points, quaternions,
    run_passes, small_group, unary,
};
use std::cell::Cell;
use std::hint::black_box;
use std::time::Duration;

type NaQuat = na::UnitQuaternion<f64>;
type NaRot = na::Rotation3<f64>;
type NaVec = na::Vector3<f64>;

/// The same inputs in each library's types.
struct Inputs {
    rk_q: Vec<UnitQuaternion>,
    rk_q2: Vec<UnitQuaternion>,
    rk_m: Vec<RotationMatrix>,
    rk_m2: Vec<RotationMatrix>,
    rk_p: Vec<Vector3>,
    rk_aa: Vec<AxisAngle>,
    gl_q: Vec<DQuat>,
    gl_q2: Vec<DQuat>,
    gl_m: Vec<DMat3>,
    gl_m2: Vec<DMat3>,
    gl_p: Vec<DVec3>,
    gl_aa: Vec<(DVec3, f64)>,
    na_q: Vec<NaQuat>,
    na_q2: Vec<NaQuat>,
    na_m: Vec<NaRot>,
    na_m2: Vec<NaRot>,
    na_p: Vec<NaVec>,
    na_aa: Vec<(na::Unit<NaVec>, f64)>,
}

fn rk_quat(q: [f64; 4]) -> UnitQuaternion {
    UnitQuaternion::from_wxyz_unchecked(q)
}
fn gl_quat(q: [f64; 4]) -> DQuat {
    DQuat::from_xyzw(q[1], q[2], q[3], q[0])
}
fn na_quat(q: [f64; 4]) -> NaQuat {
    NaQuat::new_unchecked(na::Quaternion::new(q[0], q[1], q[2], q[3]))
}
fn rk_mat(r: [[f64; 3]; 3]) -> RotationMatrix {
    RotationMatrix::from_rows_unchecked(r)
}
fn gl_mat(r: [[f64; 3]; 3]) -> DMat3 {
    DMat3::from_cols_array_2d(&[
        [r[0][0], r[1][0], r[2][0]],
        [r[0][1], r[1][1], r[2][1]],
        [r[0][2], r[1][2], r[2][2]],
    ])
}
fn na_mat(r: [[f64; 3]; 3]) -> NaRot {
    NaRot::from_matrix_unchecked(na::Matrix3::new(
        r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
    ))
}

impl Inputs {
    fn new(n: usize) -> Self {
        let q = quaternions(n, 0x5eed_0001);
        let q2 = quaternions(n, 0x5eed_0002);
        let m: Vec<_> = q.iter().map(|&q| matrix_rows(q)).collect();
        let m2: Vec<_> = q2.iter().map(|&q| matrix_rows(q)).collect();
        let p = points(n, 0x5eed_0003);
        let aa = axis_angles(n, 0x5eed_0004);
        Self {
            rk_q: q.iter().map(|&q| rk_quat(q)).collect(),
            rk_q2: q2.iter().map(|&q| rk_quat(q)).collect(),
            rk_m: m.iter().map(|&r| rk_mat(r)).collect(),
            rk_m2: m2.iter().map(|&r| rk_mat(r)).collect(),
            rk_p: p.iter().map(|&p| Vector3::from_array(p)).collect(),
            rk_aa: aa
                .iter()
                .map(|&(n, t)| {
                    AxisAngle::new(UnitVector3::new_unchecked(Vector3::from_array(n)), t)
                })
                .collect(),
            gl_q: q.iter().map(|&q| gl_quat(q)).collect(),
            gl_q2: q2.iter().map(|&q| gl_quat(q)).collect(),
            gl_m: m.iter().map(|&r| gl_mat(r)).collect(),
            gl_m2: m2.iter().map(|&r| gl_mat(r)).collect(),
            gl_p: p.iter().map(|&p| DVec3::from_array(p)).collect(),
            gl_aa: aa.iter().map(|&(n, t)| (DVec3::from_array(n), t)).collect(),
            na_q: q.iter().map(|&q| na_quat(q)).collect(),
            na_q2: q2.iter().map(|&q| na_quat(q)).collect(),
            na_m: m.iter().map(|&r| na_mat(r)).collect(),
            na_m2: m2.iter().map(|&r| na_mat(r)).collect(),
            na_p: p.iter().map(|&p| NaVec::new(p[0], p[1], p[2])).collect(),
            na_aa: aa
                .iter()
                .map(|&(n, t)| (na::Unit::new_unchecked(NaVec::new(n[0], n[1], n[2])), t))
                .collect(),
        }
    }
}

fn small_ops(c: &mut Criterion) {
    let i = Inputs::new(BATCH);
    let n = BATCH;

    let jobs = vec![
        binary("rotkit", &i.rk_q, &i.rk_p, |q, p| q * p),
        binary("glam", &i.gl_q, &i.gl_p, |q, p| q * p),
        binary("nalgebra", &i.na_q, &i.na_p, |q, p| q * p),
    ];
    run_passes(small_group(c, "quat_mul_vec", n), jobs);

    let jobs = vec![
        binary("rotkit", &i.rk_m, &i.rk_p, |m, p| m * p),
        binary("glam", &i.gl_m, &i.gl_p, |m, p| m * p),
        binary("nalgebra", &i.na_m, &i.na_p, |m, p| m * p),
    ];
    run_passes(small_group(c, "mat_mul_vec", n), jobs);

    let jobs = vec![
        binary("rotkit", &i.rk_q, &i.rk_q2, |a, b| a * b),
        binary("glam", &i.gl_q, &i.gl_q2, |a, b| a * b),
        binary("nalgebra", &i.na_q, &i.na_q2, |a, b| a * b),
    ];
    run_passes(small_group(c, "quat_mul_quat", n), jobs);

    let jobs = vec![
        binary("rotkit", &i.rk_m, &i.rk_m2, |a, b| a * b),
        binary("glam", &i.gl_m, &i.gl_m2, |a, b| a * b),
        binary("nalgebra", &i.na_m, &i.na_m2, |a, b| a * b),
    ];
    run_passes(small_group(c, "mat_mul_mat", n), jobs);

    let jobs = vec![
        unary("rotkit", &i.rk_q, UnitQuaternion::to_rotation_matrix),
        unary("glam", &i.gl_q, DMat3::from_quat),
        unary("nalgebra", &i.na_q, |q| q.to_rotation_matrix()),
    ];
    run_passes(small_group(c, "quat_to_mat", n), jobs);

    mat_to_quat(c, "mat_to_quat", &i);

    let jobs = vec![
        unary("rotkit", &i.rk_aa, |aa| aa.to_quaternion()),
        unary("glam", &i.gl_aa, |(n, t)| DQuat::from_axis_angle(n, t)),
        unary("nalgebra", &i.na_aa, |(n, t)| {
            NaQuat::from_axis_angle(&n, t)
        }),
    ];
    run_passes(small_group(c, "axis_angle_to_quat", n), jobs);

    quat_to_rotvec(c, "quat_to_rotvec", &i);
}

/// Matrix to quaternion in the three libraries, and the branchless arrangement for batches.
fn mat_to_quat(c: &mut Criterion, name: &str, i: &Inputs) {
    let jobs = vec![
        unary("rotkit", &i.rk_m, |m| m.to_quaternion()),
        unary("glam", &i.gl_m, |m| DQuat::from_mat3(&m)),
        unary("nalgebra", &i.na_m, |m| NaQuat::from_rotation_matrix(&m)),
        unary("candidate_branchless", &i.rk_m, |m| {
            candidates::mat_to_quat_branchless(&m)
        }),
    ];
    run_passes(small_group(c, name, i.rk_m.len()), jobs);
}

/// Quaternion to rotation vector in the three libraries, and the proposed arrangement.
fn quat_to_rotvec(c: &mut Criterion, name: &str, i: &Inputs) {
    let jobs = vec![
        unary("rotkit", &i.rk_q, RotationVector::from_quaternion),
        unary("glam", &i.gl_q, DQuat::to_scaled_axis),
        unary("nalgebra", &i.na_q, |q| q.scaled_axis()),
        unary("candidate", &i.rk_q, candidates::quat_to_rotvec),
    ];
    run_passes(small_group(c, name, i.rk_q.len()), jobs);
}

/// The conversions whose cost depends on the data (branches on the largest diagonal entry, on
/// the sign of `w`), again over [`UNPREDICTABLE`] random inputs: a branch predictor learns the
/// outcomes of a sequence of 1024 repeated inputs, which flatters branchy code; it cannot learn
/// 65536 (the matrices are L2/L3-resident; the kernels are far from bandwidth-bound).
fn branchy_ops(c: &mut Criterion) {
    let i = Inputs::new(UNPREDICTABLE);
    mat_to_quat(c, "mat_to_quat_64k", &i);
    quat_to_rotvec(c, "quat_to_rotvec_64k", &i);
}

// The batch kernels, each its own function (see `map1`).
#[inline(never)]
fn rk_into(m: &RotationMatrix, src: &[Vector3], dst: &mut [Vector3]) {
    m.rotate_into(src, dst).unwrap();
}
#[inline(never)]
fn rk_in_place(m: &RotationMatrix, pts: &mut [Vector3]) {
    m.rotate_slice(pts);
}
#[inline(never)]
fn gl_into(m: &DMat3, src: &[DVec3], dst: &mut [DVec3]) {
    for (d, s) in dst.iter_mut().zip(src) {
        *d = *m * *s;
    }
}
#[inline(never)]
fn gl_in_place(m: &DMat3, pts: &mut [DVec3]) {
    for p in pts {
        *p = *m * *p;
    }
}
#[inline(never)]
fn na_into(m: &NaRot, src: &[NaVec], dst: &mut [NaVec]) {
    for (d, s) in dst.iter_mut().zip(src) {
        *d = m * s;
    }
}
#[inline(never)]
fn na_in_place(m: &NaRot, pts: &mut [NaVec]) {
    for p in pts {
        *p = m * *p;
    }
}
#[inline(never)]
fn copy(src: &[Vector3], dst: &mut [Vector3]) {
    dst.copy_from_slice(src);
}

/// `a` and `b` on alternate calls.
fn alternate<'a, T>(flip: &Cell<bool>, a: &'a T, b: &'a T) -> &'a T {
    flip.set(!flip.get());
    black_box(if flip.get() { a } else { b })
}

/// Rotation of `n` points by one matrix, beside a copy of the same bytes.
fn batch(c: &mut Criterion, n: usize, name: &str, in_place: bool, samples: usize, secs: u64) {
    let q = quaternions(1, 0x5eed_0005)[0];
    let r = matrix_rows(q);
    let (rk, gl, na) = (rk_mat(r), gl_mat(r), na_mat(r));
    // In place, rotate by r and by its inverse alternately, which keeps the points bounded.
    let (rk_inv, gl_inv, na_inv) = (rk.inverse(), gl.transpose(), na.inverse());
    let p = points(n, 0x5eed_0006);
    let rk_src: Vec<Vector3> = p.iter().map(|&p| Vector3::from_array(p)).collect();
    let gl_src: Vec<DVec3> = p.iter().map(|&p| DVec3::from_array(p)).collect();
    let na_src: Vec<NaVec> = p.iter().map(|&p| NaVec::new(p[0], p[1], p[2])).collect();
    let (mut rk_dst, mut gl_dst, mut na_dst) = (rk_src.clone(), gl_src.clone(), na_src.clone());
    let (copy_src, mut copy_dst) = (rk_src.clone(), rk_src.clone());
    drop(p);

    let mut g = c.benchmark_group(name);
    // Bytes moved: every point read once and written once.
    g.throughput(Throughput::Bytes((2 * n * size_of::<Vector3>()) as u64));
    g.warm_up_time(Duration::from_secs(1));
    g.measurement_time(Duration::from_secs(secs));
    g.sample_size(samples);

    // `copy` is the bound: the same bytes copied (read src, write dst), in buffers of its own.
    let flip = Cell::new(false);
    let flip = &flip;
    let jobs: Vec<Job<'_>> = if in_place {
        vec![
            (
                "copy",
                Box::new(|b| b.iter(|| copy(black_box(&copy_src), black_box(&mut copy_dst)))),
            ),
            (
                "rotkit",
                Box::new(|b| {
                    b.iter(|| rk_in_place(alternate(flip, &rk, &rk_inv), black_box(&mut rk_dst)));
                }),
            ),
            (
                "glam",
                Box::new(|b| {
                    b.iter(|| gl_in_place(alternate(flip, &gl, &gl_inv), black_box(&mut gl_dst)));
                }),
            ),
            (
                "nalgebra",
                Box::new(|b| {
                    b.iter(|| na_in_place(alternate(flip, &na, &na_inv), black_box(&mut na_dst)));
                }),
            ),
        ]
    } else {
        vec![
            (
                "copy",
                Box::new(|b| b.iter(|| copy(black_box(&copy_src), black_box(&mut copy_dst)))),
            ),
            (
                "rotkit",
                Box::new(|b| {
                    b.iter(|| rk_into(black_box(&rk), black_box(&rk_src), black_box(&mut rk_dst)));
                }),
            ),
            (
                "glam",
                Box::new(|b| {
                    b.iter(|| gl_into(black_box(&gl), black_box(&gl_src), black_box(&mut gl_dst)));
                }),
            ),
            (
                "nalgebra",
                Box::new(|b| {
                    b.iter(|| na_into(black_box(&na), black_box(&na_src), black_box(&mut na_dst)));
                }),
            ),
        ]
    };
    run_passes(g, jobs);
}

fn batch_ops(c: &mut Criterion) {
    batch(c, 1_000_000, "batch_rotate_into_1e6", false, 30, 3);
    batch(c, 1_000_000, "batch_rotate_in_place_1e6", true, 30, 3);
    // Past every cache of this machine (480 MB of traffic): the memory-bound case.
    batch(c, 10_000_000, "batch_rotate_into_1e7", false, 10, 4);
}

/// Triples of angles uniform in `[-pi, pi)`.
fn angle_triples(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut g = rotkit_benches::SplitMix64::new(seed);
    let pi = std::f64::consts::PI;
    (0..n)
        .map(|_| [g.range(-pi, pi), g.range(-pi, pi), g.range(-pi, pi)])
        .collect()
}

/// MRPs from a quaternion by the textbook `v / (1 + w)` with the sign `w >= 0`, and back by
/// `((1 - |p|^2), 2 p) / (1 + |p|^2)`: what a glam or nalgebra user writes (neither has MRPs).
fn gl_to_mrp(q: DQuat) -> DVec3 {
    let q = if q.w < 0.0 { -q } else { q };
    DVec3::new(q.x, q.y, q.z) / (1.0 + q.w)
}
fn gl_from_mrp(p: DVec3) -> DQuat {
    let n2 = p.length_squared();
    let d = 1.0 + n2;
    let v = p * (2.0 / d);
    DQuat::from_xyzw(v.x, v.y, v.z, (1.0 - n2) / d)
}
fn na_to_mrp(q: NaQuat) -> NaVec {
    let q = if q.w < 0.0 {
        -q.into_inner()
    } else {
        q.into_inner()
    };
    q.imag() / (1.0 + q.w)
}
fn na_from_mrp(p: NaVec) -> NaQuat {
    let n2 = p.norm_squared();
    let d = 1.0 + n2;
    let v = p * (2.0 / d);
    NaQuat::new_unchecked(na::Quaternion::new((1.0 - n2) / d, v.x, v.y, v.z))
}

/// Interpolation, angles, Euler angles of the four convention shapes (Tait-Bryan and proper,
/// intrinsic and extrinsic), MRPs and Davenport angles.
fn more_ops(c: &mut Criterion) {
    let i = Inputs::new(BATCH);
    let n = BATCH;

    let t = 0.3;
    let jobs = vec![
        binary("rotkit", &i.rk_q, &i.rk_q2, move |a, b| a.slerp(b, t)),
        binary("glam", &i.gl_q, &i.gl_q2, move |a, b| a.slerp(b, t)),
        binary("nalgebra", &i.na_q, &i.na_q2, move |a, b| a.slerp(&b, t)),
    ];
    run_passes(small_group(c, "slerp", n), jobs);

    let jobs = vec![
        binary("rotkit", &i.rk_q, &i.rk_q2, UnitQuaternion::angle_to),
        binary("glam", &i.gl_q, &i.gl_q2, DQuat::angle_between),
        binary("nalgebra", &i.na_q, &i.na_q2, |a, b| a.angle_to(&b)),
    ];
    run_passes(small_group(c, "angle_to", n), jobs);

    let jobs = vec![
        unary("rotkit", &i.rk_q, UnitQuaternion::angle),
        unary("glam", &i.gl_q, |q| q.to_axis_angle().1),
        unary("nalgebra", &i.na_q, |q| q.angle()),
    ];
    run_passes(small_group(c, "angle", n), jobs);

    let e = angle_triples(n, 0x5eed_0007);
    // (group suffix, rotkit convention, glam's, nalgebra's angle order if it has the shape:
    // nalgebra's only sequence is roll-pitch-yaw, `Rz(yaw) Ry(pitch) Rx(roll)`.)
    type NaOrder = Option<fn([f64; 3]) -> (f64, f64, f64)>;
    let shapes: [(&str, &str, EulerRot, NaOrder); 4] = [
        ("zyx", "ZYX", EulerRot::ZYX, Some(|a| (a[2], a[1], a[0]))),
        (
            "xyz_ex",
            "xyz",
            EulerRot::XYZEx,
            Some(|a| (a[0], a[1], a[2])),
        ),
        ("zyz", "ZYZ", EulerRot::ZYZ, None),
        ("zxz_ex", "zxz", EulerRot::ZXZEx, None),
    ];
    for (suffix, conv, rot, na_order) in shapes {
        let conv: EulerConvention = conv.parse().unwrap();
        let mut jobs = vec![
            unary("rotkit", &e, move |a| {
                EulerAngles::new(a, conv).to_quaternion()
            }),
            unary("glam", &e, move |a| {
                DQuat::from_euler(rot, a[0], a[1], a[2])
            }),
        ];
        if let Some(order) = na_order {
            jobs.push(unary("nalgebra", &e, move |a| {
                let (r, p, y) = order(a);
                NaQuat::from_euler_angles(r, p, y)
            }));
        }
        run_passes(small_group(c, &format!("euler_to_quat_{suffix}"), n), jobs);

        let mut jobs = vec![
            unary("rotkit", &i.rk_q, move |q| {
                EulerAngles::from_quaternion(q, conv).angles()
            }),
            unary("glam", &i.gl_q, move |q| {
                let (a, b, c) = q.to_euler(rot);
                [a, b, c]
            }),
        ];
        if let Some(order) = na_order {
            // The same triple back in rotkit's order (the map is its own inverse).
            jobs.push(unary("nalgebra", &i.na_q, move |q| {
                let (r, p, y) = q.euler_angles();
                let (a, b, c) = order([r, p, y]);
                [a, b, c]
            }));
        }
        run_passes(small_group(c, &format!("quat_to_euler_{suffix}"), n), jobs);
    }

    let rk_p: Vec<Mrp> = i.rk_q.iter().map(|&q| Mrp::from_quaternion(q)).collect();
    let gl_p: Vec<DVec3> = i.gl_q.iter().map(|&q| gl_to_mrp(q)).collect();
    let na_p: Vec<NaVec> = i.na_q.iter().map(|&q| na_to_mrp(q)).collect();
    let jobs = vec![
        unary("rotkit", &i.rk_q, Mrp::from_quaternion),
        unary("glam", &i.gl_q, gl_to_mrp),
        unary("nalgebra", &i.na_q, na_to_mrp),
    ];
    run_passes(small_group(c, "quat_to_mrp", n), jobs);
    let jobs = vec![
        unary("rotkit", &rk_p, Mrp::to_quaternion),
        unary("glam", &gl_p, gl_from_mrp),
        unary("nalgebra", &na_p, na_from_mrp),
    ];
    run_passes(small_group(c, "mrp_to_quat", n), jobs);

    // Davenport angles about axes that are no Euler axes (the first and third 45 degrees
    // apart, each orthogonal to the middle one): the peers' product of three axis-angle
    // rotations.
    let h = 0.5f64.sqrt();
    let (a0, a1, a2) = ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [h, 0.0, h]);
    let uv = |a: [f64; 3]| UnitVector3::new_unchecked(Vector3::from_array(a));
    let dav = DavenportAxes::new([uv(a0), uv(a1), uv(a2)], Frame::Intrinsic).unwrap();
    let (g0, g1, g2) = (
        DVec3::from_array(a0),
        DVec3::from_array(a1),
        DVec3::from_array(a2),
    );
    let nu = |a: [f64; 3]| na::Unit::new_unchecked(NaVec::new(a[0], a[1], a[2]));
    let (n0, n1, n2) = (nu(a0), nu(a1), nu(a2));
    let jobs = vec![
        unary("rotkit", &e, move |a| dav.to_quaternion(a)),
        unary("glam", &e, move |a| {
            DQuat::from_axis_angle(g0, a[0])
                * DQuat::from_axis_angle(g1, a[1])
                * DQuat::from_axis_angle(g2, a[2])
        }),
        unary("nalgebra", &e, move |a| {
            NaQuat::from_axis_angle(&n0, a[0])
                * NaQuat::from_axis_angle(&n1, a[1])
                * NaQuat::from_axis_angle(&n2, a[2])
        }),
    ];
    run_passes(small_group(c, "davenport_to_quat", n), jobs);
    // From a quaternion: neither peer extracts about general axes, so the axes here are z, y, x
    // (intrinsic), the peers' ZYX extraction, and rotkit's general Davenport algorithm.
    let zyx = DavenportAxes::new(
        [
            UnitVector3::z_axis(),
            UnitVector3::y_axis(),
            UnitVector3::x_axis(),
        ],
        Frame::Intrinsic,
    )
    .unwrap();
    let jobs = vec![
        unary("rotkit", &i.rk_q, move |q| zyx.from_quaternion(q).0),
        unary("glam", &i.gl_q, |q| {
            let (a, b, c) = q.to_euler(EulerRot::ZYX);
            [a, b, c]
        }),
        unary("nalgebra", &i.na_q, |q| {
            let (r, p, y) = q.euler_angles();
            [y, p, r]
        }),
    ];
    run_passes(small_group(c, "davenport_from_quat", n), jobs);
}

criterion_group!(benches, small_ops, more_ops, branchy_ops, batch_ops);
criterion_main!(benches);
