//! The batch kernels (`rotkit::batch`) beside the per-element loops of glam, nalgebra and
//! rotkit's own scalar functions, in one run, on 256 elements (in L1), 1024 (in L1 and L2) and
//! 10^6 (past the L2, in or near the last-level cache), with a plain copy of the same number of bytes for the
//! memory-bound kernels and a measured FMA peak for the FMA-count limit.
//!
//! Per group (`batch_<kernel>_<n>`): `batch` (`Isa::best()`, AVX2 + FMA here), `portable`
//! (`Isa::Portable`), `scalar` (rotkit's scalar function in a loop), `glam`, `nalgebra`, and for
//! the arithmetic kernels `copy` (`copy_from_slice` of as many bytes as the kernel reads and
//! writes), and `fma_limit`: the element count times the kernel's FMA count (R v 9, q v 15,
//! q q 16) as independent FMAs, in the group's own passes: the FMA-count limit under the same
//! load. `fma_peak/lane_fma` times the same chains alone: ns per lane-FMA.
//!
//! Run: `cargo bench -p rotkit-benches --bench batch -- --warm-up-time 1 --measurement-time 2`,
//! then `cargo run -p rotkit-benches --release --bin bench_report` (its batch-kernel section).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::{DMat3, DMat4, DQuat, DVec3, DVec4, EulerRot};
use nalgebra as na;
use rotkit::batch::Isa;
use rotkit::{EulerConvention, RotationMatrix, UnitQuaternion, Vector3};
use rotkit_benches::{Job, binary, points, quaternions, run_passes, unary};
use std::hint::black_box;

type NaQuat = na::UnitQuaternion<f64>;
type NaVec = na::Vector3<f64>;

struct In {
    q: Vec<UnitQuaternion>,
    q2: Vec<UnitQuaternion>,
    m: Vec<RotationMatrix>,
    p: Vec<Vector3>,
    v: Vec<Vector3>,
    e: Vec<[f64; 3]>,
    t: Vec<f64>,
    gq: Vec<DQuat>,
    gq2: Vec<DQuat>,
    gm: Vec<DMat3>,
    gp: Vec<DVec3>,
    nq: Vec<NaQuat>,
    nq2: Vec<NaQuat>,
    nm: Vec<na::Rotation3<f64>>,
    np: Vec<NaVec>,
}

fn inputs(n: usize) -> In {
    let qa = quaternions(n, 0xba7c_0001);
    let qb = quaternions(n, 0xba7c_0002);
    let pa = points(n, 0xba7c_0003);
    let q: Vec<UnitQuaternion> = qa
        .iter()
        .map(|c| UnitQuaternion::from_wxyz_unchecked(*c))
        .collect();
    let q2: Vec<UnitQuaternion> = qb
        .iter()
        .map(|c| UnitQuaternion::from_wxyz_unchecked(*c))
        .collect();
    let m: Vec<RotationMatrix> = q.iter().map(|q| q.to_rotation_matrix()).collect();
    let zyx: EulerConvention = "ZYX".parse().unwrap();
    let e = q
        .iter()
        .map(|q| rotkit::EulerAngles::from_quaternion(*q, zyx).angles())
        .collect();
    let gq: Vec<DQuat> = qa
        .iter()
        .map(|c| DQuat::from_xyzw(c[1], c[2], c[3], c[0]))
        .collect();
    let nq: Vec<NaQuat> = qa
        .iter()
        .map(|c| NaQuat::new_unchecked(na::Quaternion::new(c[0], c[1], c[2], c[3])))
        .collect();
    In {
        v: q.iter().map(|q| q.log()).collect(),
        t: (0..n).map(|i| i as f64 / n as f64).collect(),
        gm: gq.iter().map(|q| DMat3::from_quat(*q)).collect(),
        nm: nq.iter().map(|q| q.to_rotation_matrix()).collect(),
        gq2: qb
            .iter()
            .map(|c| DQuat::from_xyzw(c[1], c[2], c[3], c[0]))
            .collect(),
        nq2: qb
            .iter()
            .map(|c| NaQuat::new_unchecked(na::Quaternion::new(c[0], c[1], c[2], c[3])))
            .collect(),
        gp: pa.iter().map(|p| DVec3::from_array(*p)).collect(),
        np: pa.iter().map(|p| NaVec::new(p[0], p[1], p[2])).collect(),
        p: pa.iter().map(|p| Vector3::from_array(*p)).collect(),
        q,
        q2,
        m,
        e,
        gq,
        nq,
    }
}

/// A job timing `f(&mut out)` on an output buffer of its own.
fn job<'a, O: Clone + 'a>(
    name: &'static str,
    n: usize,
    init: O,
    f: impl Fn(&mut [O]) + 'a,
) -> Job<'a> {
    let mut out = vec![init; n];
    (
        name,
        Box::new(move |b| b.iter(|| f(black_box(&mut out[..])))),
    )
}

/// `copy_from_slice` of `bytes / 2` bytes (so `bytes` moved in all), in 8-byte words.
fn copy_job<'a>(bytes: usize) -> Job<'a> {
    let src = vec![1.0f64; bytes / 16];
    let mut dst = vec![0.0f64; bytes / 16];
    (
        "copy",
        Box::new(move |b| b.iter(|| black_box(&mut dst[..]).copy_from_slice(black_box(&src)))),
    )
}

fn group<'a>(
    c: &'a mut Criterion,
    name: &str,
    n: usize,
) -> criterion::BenchmarkGroup<'a, criterion::measurement::WallTime> {
    let mut g = c.benchmark_group(format!("batch_{name}_{n}"));
    g.throughput(Throughput::Elements(n as u64));
    g.sample_size(if n > 10_000 { 10 } else { 30 });
    g
}

/// A job timing a reduction.
fn red<'a>(name: &'static str, f: Box<dyn Fn() -> f64 + 'a>) -> Job<'a> {
    (name, Box::new(move |bch| bch.iter(|| black_box(f()))))
}

fn kernels(c: &mut Criterion, n: usize) {
    let i = inputs(n);
    let best = Isa::best();
    let p0 = Vector3::ZERO;
    let q0 = UnitQuaternion::IDENTITY;
    let (q, gq, nq) = (i.q[0], i.gq[0], i.nq[0]);
    let v24 = 24 * n;

    // Many points by one rotation: rotkit's batch through the matrix; the peers and rotkit's
    // scalar loop also through the matrix (their faster way).
    let r = q.to_rotation_matrix();
    let (gm, nm) = (DMat3::from_quat(gq), nq.to_rotation_matrix());
    let (xs, ys, zs): (Vec<f64>, Vec<f64>, Vec<f64>) = (
        i.p.iter().map(|p| p.x).collect(),
        i.p.iter().map(|p| p.y).collect(),
        i.p.iter().map(|p| p.z).collect(),
    );
    let mut soa_out = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    run_passes(
        group(c, "rotate_points", n),
        vec![
            job("batch", n, p0, |o| {
                best.rotate_points_quat(q, black_box(&i.p), o).unwrap();
            }),
            job("portable", n, p0, |o| {
                Isa::Portable
                    .rotate_points_quat(q, black_box(&i.p), o)
                    .unwrap();
            }),
            (
                "batch_soa",
                Box::new(move |b| {
                    b.iter(|| {
                        let (a, bb, cc) = &mut soa_out;
                        best.rotate_points_soa(
                            r,
                            [black_box(&xs), black_box(&ys), black_box(&zs)],
                            [a, bb, cc],
                        )
                        .unwrap();
                    });
                }),
            ),
            unary("scalar", &i.p, move |p| r * p),
            unary("glam", &i.gp, move |p| gm * p),
            unary("nalgebra", &i.np, move |p| nm * p),
            copy_job(2 * v24),
        ]
        .into_iter()
        .chain(fma_limit(n, 9, 4))
        .collect(),
    );

    run_passes(
        group(c, "rotate_each", n),
        vec![
            job("batch", n, p0, |o| best.rotate_each(&i.q, &i.p, o).unwrap()),
            job("portable", n, p0, |o| {
                Isa::Portable.rotate_each(&i.q, &i.p, o).unwrap();
            }),
            binary("scalar", &i.q, &i.p, |q, p| q.rotate(p)),
            binary("glam", &i.gq, &i.gp, |q, p| q * p),
            binary("nalgebra", &i.nq, &i.np, |q, p| q * p),
            copy_job(32 * n + 2 * v24),
        ]
        .into_iter()
        .chain(fma_limit(n, 15, 4))
        .collect(),
    );

    run_passes(
        group(c, "compose", n),
        vec![
            job("batch", n, q0, |o| best.compose(&i.q, &i.q2, o).unwrap()),
            job("portable", n, q0, |o| {
                Isa::Portable.compose(&i.q, &i.q2, o).unwrap();
            }),
            binary("scalar", &i.q, &i.q2, |a, b| a * b),
            binary("glam", &i.gq, &i.gq2, |a, b| a * b),
            binary("nalgebra", &i.nq, &i.nq2, |a, b| a * b),
            copy_job(3 * 32 * n),
        ]
        .into_iter()
        .chain(fma_limit(n, 16, 4))
        .collect(),
    );

    let m0 = RotationMatrix::identity();
    run_passes(
        group(c, "quat_to_matrix", n),
        vec![
            job("batch", n, m0, |o| best.quat_to_matrix(&i.q, o).unwrap()),
            job("portable", n, m0, |o| {
                Isa::Portable.quat_to_matrix(&i.q, o).unwrap();
            }),
            unary("scalar", &i.q, |q| q.to_rotation_matrix()),
            unary("glam", &i.gq, DMat3::from_quat),
            unary("nalgebra", &i.nq, |q| q.to_rotation_matrix()),
            copy_job(32 * n + 72 * n),
        ],
    );

    run_passes(
        group(c, "matrix_to_quat", n),
        vec![
            job("batch", n, q0, |o| best.matrix_to_quat(&i.m, o).unwrap()),
            unary("scalar", &i.m, |m| m.to_quaternion()),
            unary("glam", &i.gm, |m| DQuat::from_mat3(&m)),
            unary("nalgebra", &i.nm, |m| NaQuat::from_rotation_matrix(&m)),
        ],
    );

    run_passes(
        group(c, "exp", n),
        vec![
            job("batch", n, q0, |o| best.exp(&i.v, o).unwrap()),
            unary("scalar", &i.v, UnitQuaternion::exp),
            unary("glam", &i.v, |v| {
                DQuat::from_scaled_axis(DVec3::new(v.x, v.y, v.z))
            }),
            unary("nalgebra", &i.v, |v| {
                NaQuat::from_scaled_axis(NaVec::new(v.x, v.y, v.z))
            }),
        ],
    );

    run_passes(
        group(c, "log", n),
        vec![
            job("batch", n, p0, |o| best.log(&i.q, o).unwrap()),
            unary("scalar", &i.q, |q| q.log()),
            unary("glam", &i.gq, |q| q.to_scaled_axis()),
            unary("nalgebra", &i.nq, |q| q.scaled_axis()),
        ],
    );

    let zyx: EulerConvention = "ZYX".parse().unwrap();
    let zyz: EulerConvention = "ZYZ".parse().unwrap();
    run_passes(
        group(c, "euler_from_quat_zyx", n),
        vec![
            job("batch", n, [0.0; 3], |o| {
                best.euler_from_quat(&i.q, zyx, o).unwrap();
            }),
            unary("scalar", &i.q, move |q| {
                rotkit::EulerAngles::from_quaternion(q, zyx).angles()
            }),
            unary("glam", &i.gq, |q| q.to_euler(EulerRot::ZYX)),
            // nalgebra's (roll, pitch, yaw) are extrinsic xyz = intrinsic ZYX.
            unary("nalgebra", &i.nq, |q| q.euler_angles()),
        ],
    );
    run_passes(
        group(c, "euler_from_quat_zyz", n),
        vec![
            job("batch", n, [0.0; 3], |o| {
                best.euler_from_quat(&i.q, zyz, o).unwrap();
            }),
            unary("scalar", &i.q, move |q| {
                rotkit::EulerAngles::from_quaternion(q, zyz).angles()
            }),
            unary("glam", &i.gq, |q| q.to_euler(EulerRot::ZYZ)),
        ],
    );
    run_passes(
        group(c, "euler_to_quat_zyx", n),
        vec![
            job("batch", n, q0, |o| {
                best.euler_to_quat(&i.e, zyx, o).unwrap()
            }),
            unary("scalar", &i.e, move |e| {
                rotkit::EulerAngles::new(e, zyx).to_quaternion()
            }),
            unary("glam", &i.e, |e| {
                DQuat::from_euler(EulerRot::ZYX, e[0], e[1], e[2])
            }),
            unary("nalgebra", &i.e, |e| {
                NaQuat::from_euler_angles(e[2], e[1], e[0])
            }),
        ],
    );

    let e_zyz: Vec<[f64; 3]> =
        i.q.iter()
            .map(|q| rotkit::EulerAngles::from_quaternion(*q, zyz).angles())
            .collect();
    run_passes(
        group(c, "euler_to_quat_zyz", n),
        vec![
            job("batch", n, q0, |o| {
                best.euler_to_quat(&e_zyz, zyz, o).unwrap()
            }),
            unary("scalar", &e_zyz, move |e| {
                rotkit::EulerAngles::new(e, zyz).to_quaternion()
            }),
            unary("glam", &e_zyz, |e| {
                DQuat::from_euler(EulerRot::ZYZ, e[0], e[1], e[2])
            }),
        ],
    );

    let (a, b) = (i.q[0], i.q2[0]);
    let (ga, gb) = (i.gq[0], i.gq2[0]);
    let (na_a, na_b) = (i.nq[0], i.nq2[0]);
    run_passes(
        group(c, "slerp", n),
        vec![
            job("batch", n, q0, |o| best.slerp(a, b, &i.t, o).unwrap()),
            unary("scalar", &i.t, move |t| a.slerp(b, t)),
            unary("glam", &i.t, move |t| ga.slerp(gb, t)),
            unary("nalgebra", &i.t, move |t| na_a.slerp(&na_b, t)),
        ],
    );

    // The chordal mean's accumulation: sum q q^T (unweighted), a reduction; every entry is
    // passed to `black_box`, so that no loop computes only the entry it returns.
    run_passes(
        group(c, "outer_product_sum", n),
        vec![
            red(
                "batch",
                Box::new(|| {
                    black_box(best.outer_product_sum(black_box(&i.q), None).unwrap())[0][1]
                }),
            ),
            red(
                "portable",
                Box::new(|| {
                    black_box(
                        Isa::Portable
                            .outer_product_sum(black_box(&i.q), None)
                            .unwrap(),
                    )[0][1]
                }),
            ),
            red(
                "scalar",
                Box::new(|| {
                    // rotkit's scalar chordal mean sums the same way (Neumaier, per element).
                    let mut s = [[0.0f64; 4]; 4];
                    let mut comp = [[0.0f64; 4]; 4];
                    for q in black_box(&i.q) {
                        let a = q.to_wxyz();
                        for r in 0..4 {
                            for c in r..4 {
                                let x = a[r] * a[c];
                                let t = s[r][c] + x;
                                comp[r][c] += if s[r][c].abs() >= x.abs() {
                                    (s[r][c] - t) + x
                                } else {
                                    (x - t) + s[r][c]
                                };
                                s[r][c] = t;
                            }
                        }
                    }
                    // Every entry is used (else the loop computes only the returned one).
                    black_box((&s, &comp));
                    s[0][1] + comp[0][1]
                }),
            ),
            red(
                "glam",
                Box::new(|| {
                    let mut m = DMat4::ZERO;
                    for q in black_box(&i.gq) {
                        let v = DVec4::new(q.w, q.x, q.y, q.z);
                        m += DMat4::from_cols(v * v.x, v * v.y, v * v.z, v * v.w);
                    }
                    black_box(&m);
                    m.x_axis.y
                }),
            ),
            red(
                "nalgebra",
                Box::new(|| {
                    let mut m = na::Matrix4::<f64>::zeros();
                    for q in black_box(&i.nq) {
                        let v = q.coords;
                        m += v * v.transpose();
                    }
                    black_box(&m);
                    m[(0, 1)]
                }),
            ),
        ],
    );
}

// Independent 4-wide f64 FMAs: 8 chains, so that latency is hidden and the FMA ports bound.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn fma_chains(x: &mut [[f64; 4]; 8], reps: usize) {
    let (a, b) = (black_box(0.999_999), black_box(1e-9));
    for _ in 0..reps {
        for v in x.iter_mut() {
            for l in v.iter_mut() {
                *l = l.mul_add(a, b);
            }
        }
    }
}

/// The FMA-count limit of `n` elements of `fmas` FMAs each, as a job of the kernel's own
/// group (timed in the same passes, so under the same load): `n fmas` lane-FMAs of `lanes`
/// per register (4 for f64, 8 for f32) in the chains of `fma_chains`. None without AVX2 + FMA.
fn fma_limit<'a>(n: usize, fmas: usize, lanes: usize) -> Option<Job<'a>> {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
        // One rep of `fma_chains` is 8 registers, so 8 x lanes lane-FMAs.
        let reps = (n * fmas).div_ceil(8 * lanes);
        let mut x = [[1.0f64; 4]; 8];
        return Some((
            "fma_limit",
            Box::new(move |b| {
                // SAFETY: AVX2 and FMA were detected just above.
                b.iter(|| unsafe { fma_chains(black_box(&mut x), reps) })
            }),
        ));
    }
    let _ = (n, fmas, lanes);
    None
}

fn fma_peak(c: &mut Criterion) {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
        const REPS: usize = 4096;
        let mut g = c.benchmark_group("fma_peak");
        // Lane-FMAs per iteration.
        g.throughput(Throughput::Elements((REPS * 32) as u64));
        g.sample_size(30);
        let mut x = [[1.0f64; 4]; 8];
        g.bench_function("lane_fma", |b| {
            b.iter(|| {
                // SAFETY: AVX2 and FMA were detected just above.
                unsafe { fma_chains(black_box(&mut x), REPS) }
            })
        });
        g.finish();
    }
}

/// The f32 kernels beside glam's SIMD f32 types (`Mat3A`, `Vec3A`, `Quat`) and nalgebra's f32.
fn kernels_f32(c: &mut Criterion, n: usize) {
    let best = Isa::best();
    let qa = quaternions(n, 0xba7c_0011);
    let qb = quaternions(n, 0xba7c_0012);
    let pa = points(n, 0xba7c_0013);
    let f = |x: f64| x as f32;
    let q: Vec<UnitQuaternion<f32>> = qa
        .iter()
        .map(|c| UnitQuaternion::from_wxyz_unchecked(c.map(f)))
        .collect();
    let q2: Vec<UnitQuaternion<f32>> = qb
        .iter()
        .map(|c| UnitQuaternion::from_wxyz_unchecked(c.map(f)))
        .collect();
    let p: Vec<Vector3<f32>> = pa.iter().map(|p| Vector3::from_array(p.map(f))).collect();
    let gq: Vec<glam::Quat> = qa
        .iter()
        .map(|c| glam::Quat::from_xyzw(f(c[1]), f(c[2]), f(c[3]), f(c[0])))
        .collect();
    let gq2: Vec<glam::Quat> = qb
        .iter()
        .map(|c| glam::Quat::from_xyzw(f(c[1]), f(c[2]), f(c[3]), f(c[0])))
        .collect();
    let gp: Vec<glam::Vec3A> = pa
        .iter()
        .map(|p| glam::Vec3A::new(f(p[0]), f(p[1]), f(p[2])))
        .collect();
    let np: Vec<na::Vector3<f32>> = pa
        .iter()
        .map(|p| na::Vector3::new(f(p[0]), f(p[1]), f(p[2])))
        .collect();
    let nq: Vec<na::UnitQuaternion<f32>> = qa
        .iter()
        .map(|c| {
            na::UnitQuaternion::new_unchecked(na::Quaternion::new(
                f(c[0]),
                f(c[1]),
                f(c[2]),
                f(c[3]),
            ))
        })
        .collect();
    let nq2: Vec<na::UnitQuaternion<f32>> = qb
        .iter()
        .map(|c| {
            na::UnitQuaternion::new_unchecked(na::Quaternion::new(
                f(c[0]),
                f(c[1]),
                f(c[2]),
                f(c[3]),
            ))
        })
        .collect();
    let r = q[0].to_rotation_matrix();
    let gm = glam::Mat3A::from_quat(gq[0]);
    let nm = nq[0].to_rotation_matrix();
    let p0 = Vector3::<f32>::ZERO;
    run_passes(
        group(c, "rotate_points_f32", n),
        vec![
            job("batch", n, p0, |o| {
                best.rotate_points_quat(q[0], &p, o).unwrap()
            }),
            job("portable", n, p0, |o| {
                Isa::Portable.rotate_points_quat(q[0], &p, o).unwrap();
            }),
            unary("scalar", &p, move |x| r * x),
            unary("glam", &gp, move |x| gm * x),
            unary("nalgebra", &np, move |x| nm * x),
            copy_job(2 * 12 * n),
        ]
        .into_iter()
        .chain(fma_limit(n, 9, 8))
        .collect(),
    );
    run_passes(
        group(c, "rotate_each_f32", n),
        vec![
            job("batch", n, p0, |o| best.rotate_each(&q, &p, o).unwrap()),
            binary("scalar", &q, &p, |a, x| a.rotate(x)),
            binary("glam", &gq, &gp, |a, x| a * x),
            binary("nalgebra", &nq, &np, |a, x| a * x),
            copy_job(16 * n + 2 * 12 * n),
        ]
        .into_iter()
        .chain(fma_limit(n, 15, 8))
        .collect(),
    );
    let q0 = UnitQuaternion::<f32>::IDENTITY;
    run_passes(
        group(c, "compose_f32", n),
        vec![
            job("batch", n, q0, |o| best.compose(&q, &q2, o).unwrap()),
            binary("scalar", &q, &q2, |a, b| a * b),
            binary("glam", &gq, &gq2, |a, b| a * b),
            binary("nalgebra", &nq, &nq2, |a, b| a * b),
            copy_job(3 * 16 * n),
        ]
        .into_iter()
        .chain(fma_limit(n, 16, 8))
        .collect(),
    );

    // The transcendental kernels at f32 (computed in f64 lanes, rounded once) beside glam's and
    // nalgebra's f32 loops.
    let v: Vec<Vector3<f32>> = q.iter().map(|q| q.log()).collect();
    let gv: Vec<glam::Vec3> = v.iter().map(|v| glam::Vec3::new(v.x, v.y, v.z)).collect();
    let nv: Vec<na::Vector3<f32>> = v.iter().map(|v| na::Vector3::new(v.x, v.y, v.z)).collect();
    run_passes(
        group(c, "exp_f32", n),
        vec![
            job("batch", n, q0, |o| best.exp(&v, o).unwrap()),
            unary("scalar", &v, UnitQuaternion::exp),
            unary("glam", &gv, glam::Quat::from_scaled_axis),
            unary("nalgebra", &nv, na::UnitQuaternion::from_scaled_axis),
        ],
    );
    run_passes(
        group(c, "log_f32", n),
        vec![
            job("batch", n, p0, |o| best.log(&q, o).unwrap()),
            unary("scalar", &q, |q| q.log()),
            unary("glam", &gq, |q| q.to_scaled_axis()),
            unary("nalgebra", &nq, |q| q.scaled_axis()),
        ],
    );
    let zyx: EulerConvention = "ZYX".parse().unwrap();
    let e: Vec<[f32; 3]> = q
        .iter()
        .map(|q| rotkit::EulerAngles::from_quaternion(*q, zyx).angles())
        .collect();
    run_passes(
        group(c, "euler_from_quat_zyx_f32", n),
        vec![
            job("batch", n, [0.0f32; 3], |o| {
                best.euler_from_quat(&q, zyx, o).unwrap();
            }),
            unary("scalar", &q, move |q| {
                rotkit::EulerAngles::from_quaternion(q, zyx).angles()
            }),
            unary("glam", &gq, |q| q.to_euler(EulerRot::ZYX)),
            unary("nalgebra", &nq, |q| q.euler_angles()),
        ],
    );
    run_passes(
        group(c, "euler_to_quat_zyx_f32", n),
        vec![
            job("batch", n, q0, |o| best.euler_to_quat(&e, zyx, o).unwrap()),
            unary("scalar", &e, move |e| {
                rotkit::EulerAngles::new(e, zyx).to_quaternion()
            }),
            unary("glam", &e, |e| {
                glam::Quat::from_euler(EulerRot::ZYX, e[0], e[1], e[2])
            }),
            unary("nalgebra", &e, |e| {
                na::UnitQuaternion::from_euler_angles(e[2], e[1], e[0])
            }),
        ],
    );
}

fn small(c: &mut Criterion) {
    // 256: inputs and outputs together in L1 (12 KB of f64 points in and out), where the
    // FMA-count limit is the bound; 1024: 48 KB of f64 points, L1's size, partly from L2.
    kernels(c, 256);
    kernels_f32(c, 256);
    kernels(c, 1024);
    kernels_f32(c, 1024);
}

fn large(c: &mut Criterion) {
    kernels(c, 1_000_000);
    kernels_f32(c, 1_000_000);
}

/// Matrix to quaternion on 65536 random matrices, in cache: Shepperd's branch is data
/// dependent, and a branch predictor learns the outcomes of a 1024-long sequence repeated
/// every iteration (the rows above), which flatters the branchy per-element loops; a
/// sequence this long it cannot learn.
fn unlearnable(c: &mut Criterion) {
    let n = 65536;
    let i = inputs(n);
    let best = Isa::best();
    let q0 = UnitQuaternion::IDENTITY;
    run_passes(
        group(c, "matrix_to_quat", n),
        vec![
            job("batch", n, q0, |o| best.matrix_to_quat(&i.m, o).unwrap()),
            unary("scalar", &i.m, |m| m.to_quaternion()),
            unary("glam", &i.gm, |m| DQuat::from_mat3(&m)),
            unary("nalgebra", &i.nm, |m| NaQuat::from_rotation_matrix(&m)),
        ],
    );
}

criterion_group!(benches, fma_peak, small, unlearnable, large);
criterion_main!(benches);
