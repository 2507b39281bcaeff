//! Exponential coordinates, one integration step and vector alignment: rotkit beside glam and
//! nalgebra in one run, where they have the operation, and beside the textbook formula written
//! with their types where they do not (the right Jacobian: neither library has it).
//!
//! Run: `cargo bench -p rotkit-benches --bench calculus`, then the report
//! (`cargo run -p rotkit-benches --release --bin bench_report`).

use criterion::{Criterion, criterion_group, criterion_main};
use glam::{DQuat, DVec3};
use nalgebra as na;
use rotkit::uses::align::align_vectors;
use rotkit::uses::average::chordal_mean;
use rotkit::uses::calculus::right_jacobian;
use rotkit::uses::interpolate::RotationSpline;
use rotkit::{Matrix3, UnitQuaternion, Vector3};
use rotkit_benches::{
    BATCH, SplitMix64, binary, points, quaternions, run_passes, small_group, unary,
};
use std::hint::black_box;

type NaQuat = na::UnitQuaternion<f64>;
type NaVec = na::Vector3<f64>;

/// Rotation vectors of every length in [0, pi], on random axes.
fn rotvecs(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut r = SplitMix64::new(seed);
    points(n, seed)
        .into_iter()
        .map(|p| {
            let len = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt().max(1e-300);
            let t = r.range(0.0, std::f64::consts::PI);
            [p[0] / len * t, p[1] / len * t, p[2] / len * t]
        })
        .collect()
}

/// The right Jacobian from its textbook closed form, with nalgebra's types (what a nalgebra user
/// writes): `I - (1 - cos t)/t^2 V + (t - sin t)/t^3 V^2`, with a short series below 1e-4.
fn na_right_jacobian(v: NaVec) -> na::Matrix3<f64> {
    let t = v.norm();
    let h = v.cross_matrix();
    let (a, b) = if t < 1e-4 {
        (0.5 - t * t / 24.0, 1.0 / 6.0 - t * t / 120.0)
    } else {
        ((1.0 - t.cos()) / (t * t), (t - t.sin()) / (t * t * t))
    };
    na::Matrix3::identity() - h * a + h * h * b
}

/// The same with glam's types.
fn gl_right_jacobian(v: DVec3) -> glam::DMat3 {
    let t = v.length();
    let h = glam::DMat3::from_cols(
        DVec3::new(0.0, v.z, -v.y),
        DVec3::new(-v.z, 0.0, v.x),
        DVec3::new(v.y, -v.x, 0.0),
    );
    let (a, b) = if t < 1e-4 {
        (0.5 - t * t / 24.0, 1.0 / 6.0 - t * t / 120.0)
    } else {
        ((1.0 - t.cos()) / (t * t), (t - t.sin()) / (t * t * t))
    };
    glam::DMat3::IDENTITY - h * a + h * h * b
}

fn ops(c: &mut Criterion) {
    let n = BATCH;
    let v = rotvecs(n, 0x5eed_0101);
    let q = quaternions(n, 0x5eed_0102);
    let rk_v: Vec<Vector3> = v.iter().map(|&v| Vector3::from_array(v)).collect();
    let gl_v: Vec<DVec3> = v.iter().map(|&v| DVec3::from_array(v)).collect();
    let na_v: Vec<NaVec> = v.iter().map(|&v| NaVec::new(v[0], v[1], v[2])).collect();
    let rk_q: Vec<UnitQuaternion> = q
        .iter()
        .map(|&q| UnitQuaternion::from_wxyz_unchecked(q))
        .collect();
    let gl_q: Vec<DQuat> = q
        .iter()
        .map(|&q| DQuat::from_xyzw(q[1], q[2], q[3], q[0]))
        .collect();
    let na_q: Vec<NaQuat> = q
        .iter()
        .map(|&q| NaQuat::new_unchecked(na::Quaternion::new(q[0], q[1], q[2], q[3])))
        .collect();

    run_passes(
        small_group(c, "exp", n),
        vec![
            unary("rotkit", &rk_v, UnitQuaternion::exp),
            unary("glam", &gl_v, DQuat::from_scaled_axis),
            unary("nalgebra", &na_v, NaQuat::from_scaled_axis),
        ],
    );
    run_passes(
        small_group(c, "log", n),
        vec![
            unary("rotkit", &rk_q, |q| q.log()),
            unary("glam", &gl_q, |q| q.to_scaled_axis()),
            unary("nalgebra", &na_q, |q| q.scaled_axis()),
        ],
    );
    run_passes(
        small_group(c, "right_jacobian", n),
        vec![
            unary("rotkit", &rk_v, |v| -> Matrix3 { right_jacobian(v) }),
            unary("glam", &gl_v, gl_right_jacobian),
            unary("nalgebra", &na_v, na_right_jacobian),
        ],
    );
    // One exact integration step of a constant body rate: q exp(w dt).
    let dt = 1e-2;
    run_passes(
        small_group(c, "integrate_step", n),
        vec![
            binary("rotkit", &rk_q, &rk_v, move |q, w| {
                q * UnitQuaternion::exp(w * dt)
            }),
            binary("glam", &gl_q, &gl_v, move |q, w| {
                q * DQuat::from_scaled_axis(w * dt)
            }),
            binary("nalgebra", &na_q, &na_v, move |q, w| {
                q * NaQuat::from_scaled_axis(w * dt)
            }),
        ],
    );
}

/// Wahba's problem on 16 vector pairs: rotkit's fit (SVD, then Newton) beside the SVD (Kabsch) solution a
/// nalgebra user writes; glam has no decomposition to write it with.
fn align(c: &mut Criterion) {
    let m = 16;
    let sets = 64;
    let r = quaternions(sets, 0x5eed_0201);
    let b = points(m * sets, 0x5eed_0202);
    let rk: Vec<(Vec<Vector3>, Vec<Vector3>)> = (0..sets)
        .map(|s| {
            let q = UnitQuaternion::from_wxyz_unchecked(r[s]);
            let bs: Vec<Vector3> = b[s * m..(s + 1) * m]
                .iter()
                .map(|&p| Vector3::from_array(p))
                .collect();
            let as_: Vec<Vector3> = bs.iter().map(|p| q * *p).collect();
            (as_, bs)
        })
        .collect();
    let na_sets: Vec<(Vec<NaVec>, Vec<NaVec>)> = rk
        .iter()
        .map(|(a, b)| {
            let f = |v: &Vector3| NaVec::new(v.x, v.y, v.z);
            (a.iter().map(f).collect(), b.iter().map(f).collect())
        })
        .collect();
    let mut g = small_group(c, "align_vectors", sets);
    g.bench_function("rotkit", |bench| {
        bench.iter(|| {
            for (a, b) in black_box(&rk) {
                black_box(align_vectors(a, b, None).map(|f| f.rotation).ok());
            }
        })
    });
    g.bench_function("nalgebra", |bench| {
        bench.iter(|| {
            for (a, b) in black_box(&na_sets) {
                let mut h = na::Matrix3::zeros();
                for (x, y) in a.iter().zip(b) {
                    h += x * y.transpose();
                }
                let svd = h.svd(true, true);
                let (u, vt) = (svd.u.unwrap(), svd.v_t.unwrap());
                let d = (u * vt).determinant().signum();
                let r = u * na::Matrix3::from_diagonal(&NaVec::new(1.0, 1.0, d)) * vt;
                black_box(na::Rotation3::from_matrix_unchecked(r));
            }
        })
    });
    g.finish();
}

/// The chordal mean of 1000 rotations (the top eigenvector of `sum q q^T`): nalgebra's
/// `SymmetricEigen` of the same 4x4 sum is what a nalgebra user writes; glam has no
/// eigensolver.
fn chordal(c: &mut Criterion) {
    let n = 1000;
    // Rotations scattered about one mean (within about 0.5 rad), with both signs.
    let base = UnitQuaternion::from_wxyz_unchecked(quaternions(1, 0x5eed_0301)[0]);
    let off = rotvecs(n, 0x5eed_0302);
    let rk: Vec<UnitQuaternion> = off
        .iter()
        .enumerate()
        .map(|(k, v)| {
            let q =
                base * UnitQuaternion::exp(Vector3::from_array(*v) * (0.5 / std::f64::consts::PI));
            if k % 2 == 0 { q } else { q.negated() }
        })
        .collect();
    let na_q: Vec<na::Vector4<f64>> = rk
        .iter()
        .map(|q| na::Vector4::new(q.w(), q.x(), q.y(), q.z()))
        .collect();
    let mut g = small_group(c, "chordal_mean_1000", 1);
    g.bench_function("rotkit", |bench| {
        bench.iter(|| black_box(chordal_mean(black_box(&rk), None).ok()));
    });
    g.bench_function("nalgebra", |bench| {
        bench.iter(|| {
            let mut m = na::Matrix4::<f64>::zeros();
            for q in black_box(&na_q) {
                m += q * q.transpose();
            }
            let e = m.symmetric_eigen();
            let k = e.eigenvalues.imax();
            let v = e.eigenvectors.column(k).into_owned();
            black_box(NaQuat::new_normalize(na::Quaternion::new(
                v[0], v[1], v[2], v[3],
            )))
        });
    });
    g.finish();
}

/// Squad (Shoemake's spherical quadrangle curve) with precomputed inner points: the C1 curve a
/// glam or nalgebra user writes from three slerps per evaluation (neither has a rotation
/// spline; rotkit's is C2, scipy's `RotationSpline`).
struct Squad<Q> {
    keys: Vec<Q>,
    inner: Vec<Q>,
}

fn gl_squad(keys: &[DQuat]) -> Squad<DQuat> {
    let n = keys.len();
    let inner = (0..n)
        .map(|i| {
            let q = keys[i];
            let (p, r) = (keys[i.saturating_sub(1)], keys[(i + 1).min(n - 1)]);
            let lp = (q.inverse() * p).to_scaled_axis();
            let lr = (q.inverse() * r).to_scaled_axis();
            q * DQuat::from_scaled_axis(-(lp + lr) * 0.25)
        })
        .collect();
    Squad {
        keys: keys.to_vec(),
        inner,
    }
}

fn na_squad(keys: &[NaQuat]) -> Squad<NaQuat> {
    let n = keys.len();
    let inner = (0..n)
        .map(|i| {
            let q = keys[i];
            let (p, r) = (keys[i.saturating_sub(1)], keys[(i + 1).min(n - 1)]);
            let lp = (q.inverse() * p).scaled_axis();
            let lr = (q.inverse() * r).scaled_axis();
            q * NaQuat::from_scaled_axis(-(lp + lr) * 0.25)
        })
        .collect();
    Squad {
        keys: keys.to_vec(),
        inner,
    }
}

/// Evaluation of a rotation spline through 32 keyframes (one per unit of time) at 1024 times.
fn spline(c: &mut Criterion) {
    let k = 32;
    let times: Vec<f64> = (0..k).map(|i| i as f64).collect();
    let steps = rotvecs(k, 0x5eed_0401);
    let mut q = UnitQuaternion::IDENTITY;
    let rk_keys: Vec<UnitQuaternion> = steps
        .iter()
        .map(|v| {
            q *= UnitQuaternion::exp(Vector3::from_array(*v) * 0.3);
            q
        })
        .collect();
    let rk = RotationSpline::new(&times, &rk_keys).unwrap();
    let gl = gl_squad(
        &rk_keys
            .iter()
            .map(|q| {
                let [w, x, y, z] = q.to_wxyz();
                DQuat::from_xyzw(x, y, z, w)
            })
            .collect::<Vec<_>>(),
    );
    let na = na_squad(
        &rk_keys
            .iter()
            .map(|q| {
                let [w, x, y, z] = q.to_wxyz();
                NaQuat::new_unchecked(na::Quaternion::new(w, x, y, z))
            })
            .collect::<Vec<_>>(),
    );
    let mut r = SplitMix64::new(0x5eed_0402);
    let at: Vec<f64> = (0..BATCH).map(|_| r.range(0.0, (k - 1) as f64)).collect();
    let seg = |t: f64| ((t as usize).min(k - 2), t - t.floor());
    run_passes(
        small_group(c, "spline_eval", BATCH),
        vec![
            unary("rotkit", &at, |t| rk.rotation(t)),
            unary("glam", &at, |t| {
                let (i, u) = seg(t);
                let a = gl.keys[i].slerp(gl.keys[i + 1], u);
                let b = gl.inner[i].slerp(gl.inner[i + 1], u);
                a.slerp(b, 2.0 * u * (1.0 - u))
            }),
            unary("nalgebra", &at, |t| {
                let (i, u) = seg(t);
                let a = na.keys[i].slerp(&na.keys[i + 1], u);
                let b = na.inner[i].slerp(&na.inner[i + 1], u);
                a.slerp(&b, 2.0 * u * (1.0 - u))
            }),
        ],
    );
}

criterion_group!(benches, ops, align, chordal, spline);
criterion_main!(benches);
