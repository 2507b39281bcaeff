//! Rigid displacements in space: rotkit's `Displacement3` beside nalgebra's `Isometry3<f64>` and
//! glam's `DAffine3`, the same work on the same inputs, in one run, in the style of
//! `spatial.rs` (every small operation over [`BATCH`] varied inputs per iteration, read through
//! `black_box`, each result stored; each library's loop its own non-inlined function; every job
//! run in two passes, the second in reverse order).
//!
//! Neither nalgebra nor glam has an SE(3) exponential or logarithm: those groups time the
//! textbook formulas written with each library's own types (Murray, Li, Sastry 1994, eq. 2.36:
//! `R = I + (sin t / t) W + ((1 - cos t) / t^2) W^2`, `V = I + ((1 - cos t) / t^2) W +
//! ((t - sin t) / t^3) W^2`, and `V^-1 = I - W / 2 + (1 - (t/2) cot(t/2)) / t^2 W^2`, each with
//! the usual small-angle branch), which is what a user of either would write. Registration of
//! 100 and 1000 weighted points runs beside a nalgebra Kabsch (weighted centroids, covariance,
//! `SVD`, the reflection fix).
//!
//! Run: `cargo bench -p rotkit-benches --bench rigid`.

use criterion::{Criterion, criterion_group, criterion_main};
use glam::{DAffine3, DMat3, DQuat, DVec3};
use nalgebra as na;
use rotkit::uses::register::register_rigid;
use rotkit::{Displacement3, Twist3, UnitQuaternion, Vector3};
use rotkit_benches::{
    BATCH, SplitMix64, binary, points, quaternions, run_passes, small_group, unary,
};
use std::hint::black_box;

type NaIso = na::Isometry3<f64>;
type NaQuat = na::UnitQuaternion<f64>;
type NaVec = na::Vector3<f64>;
type NaPt = na::Point3<f64>;

/// The same inputs in each library's types.
struct Inputs {
    rk_a: Vec<Displacement3>,
    rk_b: Vec<Displacement3>,
    rk_p: Vec<Vector3>,
    rk_xi: Vec<Twist3>,
    gl_a: Vec<DAffine3>,
    gl_b: Vec<DAffine3>,
    gl_p: Vec<DVec3>,
    gl_xi: Vec<(DVec3, DVec3)>,
    na_a: Vec<NaIso>,
    na_b: Vec<NaIso>,
    na_p: Vec<NaPt>,
    na_xi: Vec<(NaVec, NaVec)>,
}

/// `n` twists: a rotation vector uniform in direction with angle uniform in `[0, pi)`, and a
/// linear part in `[-10, 10)^3`.
fn twists(n: usize, seed: u64) -> Vec<[f64; 6]> {
    let mut g = SplitMix64::new(seed);
    let p = points(n, seed ^ 0x77);
    quaternions(n, seed)
        .iter()
        .zip(p)
        .map(|(q, v)| {
            let s = (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
            let angle = g.range(0.0, std::f64::consts::PI) / s;
            [q[1] * angle, q[2] * angle, q[3] * angle, v[0], v[1], v[2]]
        })
        .collect()
}

fn rk(q: [f64; 4], t: [f64; 3]) -> Displacement3 {
    Displacement3::new(
        UnitQuaternion::from_wxyz_unchecked(q),
        Vector3::from_array(t),
    )
}
fn na_iso(q: [f64; 4], t: [f64; 3]) -> NaIso {
    NaIso::from_parts(
        na::Translation3::new(t[0], t[1], t[2]),
        NaQuat::new_unchecked(na::Quaternion::new(q[0], q[1], q[2], q[3])),
    )
}
fn gl(q: [f64; 4], t: [f64; 3]) -> DAffine3 {
    DAffine3::from_rotation_translation(
        DQuat::from_xyzw(q[1], q[2], q[3], q[0]),
        DVec3::from_array(t),
    )
}

impl Inputs {
    fn new(n: usize) -> Self {
        let (qa, ta) = (quaternions(n, 0x5e3_0001), points(n, 0x5e3_0002));
        let (qb, tb) = (quaternions(n, 0x5e3_0003), points(n, 0x5e3_0004));
        let p = points(n, 0x5e3_0005);
        let xi = twists(n, 0x5e3_0006);
        let zip = |q: &[[f64; 4]], t: &[[f64; 3]]| -> Vec<([f64; 4], [f64; 3])> {
            q.iter().copied().zip(t.iter().copied()).collect()
        };
        let (a, b) = (zip(&qa, &ta), zip(&qb, &tb));
        let v3 = |x: &[f64; 6], o: usize| [x[o], x[o + 1], x[o + 2]];
        Self {
            rk_a: a.iter().map(|&(q, t)| rk(q, t)).collect(),
            rk_b: b.iter().map(|&(q, t)| rk(q, t)).collect(),
            rk_p: p.iter().map(|&p| Vector3::from_array(p)).collect(),
            rk_xi: xi.iter().map(|&x| Twist3::from_array(x)).collect(),
            gl_a: a.iter().map(|&(q, t)| gl(q, t)).collect(),
            gl_b: b.iter().map(|&(q, t)| gl(q, t)).collect(),
            gl_p: p.iter().map(|&p| DVec3::from_array(p)).collect(),
            gl_xi: xi
                .iter()
                .map(|x| (DVec3::from_array(v3(x, 0)), DVec3::from_array(v3(x, 3))))
                .collect(),
            na_a: a.iter().map(|&(q, t)| na_iso(q, t)).collect(),
            na_b: b.iter().map(|&(q, t)| na_iso(q, t)).collect(),
            na_p: p.iter().map(|&p| NaPt::new(p[0], p[1], p[2])).collect(),
            na_xi: xi
                .iter()
                .map(|x| (NaVec::from(v3(x, 0)), NaVec::from(v3(x, 3))))
                .collect(),
        }
    }
}

/// The textbook coefficients of exp: `sin t / t`, `(1 - cos t) / t^2`, `(t - sin t) / t^3`,
/// by their leading Taylor terms below `t = 1e-4`.
#[inline]
fn exp_coefs(t2: f64) -> (f64, f64, f64) {
    if t2 < 1e-8 {
        (1.0 - t2 / 6.0, 0.5 - t2 / 24.0, 1.0 / 6.0 - t2 / 120.0)
    } else {
        let t = t2.sqrt();
        let (s, c) = t.sin_cos();
        (s / t, (1.0 - c) / t2, (t - s) / (t2 * t))
    }
}

/// The textbook `(1 - (t/2) cot(t/2)) / t^2` of log's `V^-1`, 1/12 + t^2/720 below 1e-4.
#[inline]
fn log_coef(t: f64) -> f64 {
    if t < 1e-4 {
        1.0 / 12.0 + t * t / 720.0
    } else {
        let half = 0.5 * t;
        (1.0 - half * half.cos() / half.sin()) / (t * t)
    }
}

fn na_exp(w: NaVec, v: NaVec) -> NaIso {
    // (The rotation by nalgebra's own exponential, what its users call.)
    let (_, b, c) = exp_coefs(w.norm_squared());
    let wv = w.cross(&v);
    let t = v + wv * b + w.cross(&wv) * c;
    NaIso::from_parts(t.into(), NaQuat::from_scaled_axis(w))
}

fn gl_exp(w: DVec3, v: DVec3) -> DAffine3 {
    let (a, b, c) = exp_coefs(w.length_squared());
    // W and W^2 as matrices, R = I + a W + b W^2 (Rodrigues), t = V v.
    let wm = DMat3::from_cols(
        DVec3::new(0.0, w.z, -w.y),
        DVec3::new(-w.z, 0.0, w.x),
        DVec3::new(w.y, -w.x, 0.0),
    );
    let w2 = wm * wm;
    let r = DMat3::IDENTITY + wm * a + w2 * b;
    let vm = DMat3::IDENTITY + wm * b + w2 * c;
    DAffine3 {
        matrix3: r,
        translation: vm * v,
    }
}

fn na_log(d: NaIso) -> (NaVec, NaVec) {
    let w = d.rotation.scaled_axis();
    let t = d.translation.vector;
    let g = log_coef(w.norm());
    let wt = w.cross(&t);
    (w, t - wt * 0.5 + w.cross(&wt) * g)
}

fn gl_log(d: DAffine3) -> (DVec3, DVec3) {
    let w = DQuat::from_mat3(&d.matrix3).to_scaled_axis();
    let t = d.translation;
    let g = log_coef(w.length());
    let wt = w.cross(t);
    (w, t - wt * 0.5 + w.cross(wt) * g)
}

fn small_ops(c: &mut Criterion) {
    let i = Inputs::new(BATCH);
    let n = BATCH;

    let jobs = vec![
        binary("rotkit", &i.rk_a, &i.rk_b, |a, b| a * b),
        binary("glam", &i.gl_a, &i.gl_b, |a, b| a * b),
        binary("nalgebra", &i.na_a, &i.na_b, |a, b| a * b),
    ];
    run_passes(small_group(c, "rigid_compose", n), jobs);

    let jobs = vec![
        binary("rotkit", &i.rk_a, &i.rk_p, Displacement3::transform_point),
        binary("glam", &i.gl_a, &i.gl_p, |d, p| d.transform_point3(p)),
        binary("nalgebra", &i.na_a, &i.na_p, |d, p| d * p),
    ];
    run_passes(small_group(c, "rigid_act_point", n), jobs);

    let jobs = vec![
        unary("rotkit", &i.rk_a, Displacement3::inverse),
        unary("glam", &i.gl_a, |d| d.inverse()),
        unary("nalgebra", &i.na_a, |d| d.inverse()),
    ];
    run_passes(small_group(c, "rigid_inverse", n), jobs);

    let jobs = vec![
        unary("rotkit", &i.rk_xi, Displacement3::exp),
        unary("glam", &i.gl_xi, |(w, v)| gl_exp(w, v)),
        unary("nalgebra", &i.na_xi, |(w, v)| na_exp(w, v)),
    ];
    run_passes(small_group(c, "rigid_exp", n), jobs);

    let jobs = vec![
        unary("rotkit", &i.rk_a, Displacement3::log),
        unary("glam", &i.gl_a, gl_log),
        unary("nalgebra", &i.na_a, na_log),
    ];
    run_passes(small_group(c, "rigid_log", n), jobs);
}

/// The nalgebra Kabsch: weighted centroids, the weighted covariance, its SVD, the reflection
/// fix `diag(1, 1, sign det(U V^T))`, then `t = c_to - R c_from`.
#[inline(never)]
fn na_kabsch(from: &[NaVec], to: &[NaVec], w: &[f64]) -> NaIso {
    let total: f64 = w.iter().sum();
    let cf = from
        .iter()
        .zip(w)
        .fold(NaVec::zeros(), |s, (p, w)| s + p * *w)
        / total;
    let ct = to
        .iter()
        .zip(w)
        .fold(NaVec::zeros(), |s, (p, w)| s + p * *w)
        / total;
    let mut h = na::Matrix3::zeros();
    for ((a, b), wi) in from.iter().zip(to).zip(w) {
        h += (b - ct) * ((a - cf) * *wi).transpose();
    }
    let svd = h.svd(true, true);
    let (u, vt) = (svd.u.unwrap(), svd.v_t.unwrap());
    let d = (u * vt).determinant().signum();
    let r = na::Rotation3::from_matrix_unchecked(
        u * na::Matrix3::from_diagonal(&NaVec::new(1.0, 1.0, d)) * vt,
    );
    let q = NaQuat::from_rotation_matrix(&r);
    NaIso::from_parts((ct - q * cf).into(), q)
}

#[inline(never)]
fn rk_register(from: &[Vector3], to: &[Vector3], w: &[f64]) -> Option<Displacement3> {
    register_rigid(from, to, Some(w))
        .map(|f| f.displacement)
        .ok()
}

/// Registration of `sets` sets of `m` weighted points (a random displacement plus noise 0.01).
fn register(c: &mut Criterion, m: usize, sets: usize, name: &str) {
    let q = quaternions(sets, 0x5e3_0101);
    let t = points(sets, 0x5e3_0102);
    let p = points(m * sets, 0x5e3_0103);
    let noise = points(m * sets, 0x5e3_0104);
    let mut g = SplitMix64::new(0x5e3_0105);
    let rk_sets: Vec<(Vec<Vector3>, Vec<Vector3>, Vec<f64>)> = (0..sets)
        .map(|s| {
            let d = rk(q[s], t[s]);
            let from: Vec<Vector3> = p[s * m..(s + 1) * m]
                .iter()
                .map(|&x| Vector3::from_array(x))
                .collect();
            let to = from
                .iter()
                .zip(&noise[s * m..(s + 1) * m])
                .map(|(x, e)| d.transform_point(*x) + Vector3::from_array(*e) * 1e-3)
                .collect();
            let w = (0..m).map(|_| g.range(0.5, 2.0)).collect();
            (from, to, w)
        })
        .collect();
    let na_sets: Vec<(Vec<NaVec>, Vec<NaVec>, Vec<f64>)> = rk_sets
        .iter()
        .map(|(a, b, w)| {
            let f = |v: &Vector3| NaVec::new(v.x, v.y, v.z);
            (
                a.iter().map(f).collect(),
                b.iter().map(f).collect(),
                w.clone(),
            )
        })
        .collect();
    let (rk_sets, na_sets) = (&rk_sets, &na_sets);
    let jobs: Vec<rotkit_benches::Job<'_>> = vec![
        (
            "rotkit",
            Box::new(move |b| {
                b.iter(|| {
                    for (f, t, w) in black_box(rk_sets) {
                        black_box(rk_register(f, t, w));
                    }
                });
            }),
        ),
        (
            "nalgebra",
            Box::new(move |b| {
                b.iter(|| {
                    for (f, t, w) in black_box(na_sets) {
                        black_box(na_kabsch(f, t, w));
                    }
                });
            }),
        ),
    ];
    run_passes(small_group(c, name, sets), jobs);
}

fn registration(c: &mut Criterion) {
    register(c, 100, 16, "rigid_register_100");
    register(c, 1000, 4, "rigid_register_1000");
}

criterion_group!(benches, small_ops, registration);
criterion_main!(benches);
