//! Planar displacements: rotkit's `Displacement2` beside nalgebra's `Isometry2<f64>` /
//! `UnitComplex<f64>` and glam's `DAffine2`, the same work on the same inputs, in one run.
//!
//! Every operation runs over [`BATCH`] varied inputs per iteration (angles uniform in
//! `[-pi, pi)`, translations and points uniform in `[-10, 10)^2`), read through `black_box`,
//! results written to a `black_box`ed slice, as in `spatial.rs`. nalgebra and glam have no SE(2)
//! exponential or logarithm: those groups time the textbook formulas written with each library's
//! own types (`a = sin w / w`, `b = (1 - cos w) / w`; `alpha = (w/2) sin w / (1 - cos w)`, with
//! the usual small-angle branch), which is what a user of either would write.
//!
//! Run: `cargo bench -p rotkit-benches --bench planar`.

use criterion::{
    BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main, measurement::WallTime,
};
use glam::{DAffine2, DMat2, DVec2};
use nalgebra as na;
use rotkit::{Displacement2, Rotation2, Twist2, Vector2};
use rotkit_benches::{BATCH, SplitMix64};
use std::f64::consts::PI;
use std::hint::black_box;
use std::time::Duration;

type NaIso = na::Isometry2<f64>;
type NaRot = na::UnitComplex<f64>;
type NaPt = na::Point2<f64>;
type NaVec = na::Vector2<f64>;

/// The same inputs in each library's types.
struct Inputs {
    rk_a: Vec<Displacement2>,
    rk_b: Vec<Displacement2>,
    rk_p: Vec<Vector2>,
    rk_xi: Vec<Twist2>,
    rk_angle: Vec<f64>,
    rk_rot: Vec<Rotation2>,
    na_a: Vec<NaIso>,
    na_b: Vec<NaIso>,
    na_p: Vec<NaPt>,
    na_xi: Vec<(NaVec, f64)>,
    na_rot: Vec<NaRot>,
    gl_a: Vec<DAffine2>,
    gl_b: Vec<DAffine2>,
    gl_p: Vec<DVec2>,
    gl_xi: Vec<(DVec2, f64)>,
    gl_rot: Vec<DMat2>,
}

/// `n` poses `(dx, dy, theta)`.
fn poses(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut g = SplitMix64::new(seed);
    (0..n)
        .map(|_| [g.range(-10.0, 10.0), g.range(-10.0, 10.0), g.range(-PI, PI)])
        .collect()
}

fn rk(p: [f64; 3]) -> Displacement2 {
    Displacement2::from_pose_unchecked(p[0], p[1], p[2])
}
fn na_iso(p: [f64; 3]) -> NaIso {
    NaIso::new(NaVec::new(p[0], p[1]), p[2])
}
fn gl(p: [f64; 3]) -> DAffine2 {
    DAffine2::from_angle_translation(p[2], DVec2::new(p[0], p[1]))
}

impl Inputs {
    fn new(n: usize) -> Self {
        let a = poses(n, 0x91a_0001);
        let b = poses(n, 0x91a_0002);
        let p = poses(n, 0x91a_0003);
        let xi = poses(n, 0x91a_0004);
        Self {
            rk_a: a.iter().map(|&p| rk(p)).collect(),
            rk_b: b.iter().map(|&p| rk(p)).collect(),
            rk_p: p.iter().map(|p| Vector2::new(p[0], p[1])).collect(),
            rk_xi: xi.iter().map(|x| Twist2::new(x[0], x[1], x[2])).collect(),
            rk_angle: xi.iter().map(|x| x[2]).collect(),
            rk_rot: a.iter().map(|p| Rotation2::from_angle(p[2])).collect(),
            na_a: a.iter().map(|&p| na_iso(p)).collect(),
            na_b: b.iter().map(|&p| na_iso(p)).collect(),
            na_p: p.iter().map(|p| NaPt::new(p[0], p[1])).collect(),
            na_xi: xi.iter().map(|x| (NaVec::new(x[0], x[1]), x[2])).collect(),
            na_rot: a.iter().map(|p| NaRot::new(p[2])).collect(),
            gl_a: a.iter().map(|&p| gl(p)).collect(),
            gl_b: b.iter().map(|&p| gl(p)).collect(),
            gl_p: p.iter().map(|p| DVec2::new(p[0], p[1])).collect(),
            gl_xi: xi.iter().map(|x| (DVec2::new(x[0], x[1]), x[2])).collect(),
            gl_rot: a.iter().map(|p| DMat2::from_angle(p[2])).collect(),
        }
    }
}

/// Times `out[i] = f(a[i])` over the whole slice.
fn unary<A: Copy, O: Copy>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    a: &[A],
    zero: O,
    f: impl Fn(A) -> O,
) {
    let mut out = vec![zero; a.len()];
    g.bench_function(name, |b| {
        b.iter(|| {
            let a = black_box(a);
            for (o, &x) in out.iter_mut().zip(a) {
                *o = f(x);
            }
            black_box(&mut out);
        });
    });
}

/// Times `out[i] = f(a[i], b[i])` over the whole slices.
fn binary<A: Copy, B: Copy, O: Copy>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    a: &[A],
    b: &[B],
    zero: O,
    f: impl Fn(A, B) -> O,
) {
    let mut out = vec![zero; a.len()];
    g.bench_function(name, |bench| {
        bench.iter(|| {
            let (a, b) = (black_box(a), black_box(b));
            for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
                *o = f(x, y);
            }
            black_box(&mut out);
        });
    });
}

fn group<'a>(c: &'a mut Criterion, name: &str) -> BenchmarkGroup<'a, WallTime> {
    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(BATCH as u64));
    g.warm_up_time(Duration::from_millis(500));
    g.measurement_time(Duration::from_secs(2));
    g.sample_size(50);
    g
}

// The textbook SE(2) exponential on nalgebra's and glam's types: one sin_cos, two divisions,
// a Taylor branch near 0.
#[inline]
fn textbook_v(w: f64) -> (f64, f64, f64, f64) {
    let (s, c) = w.sin_cos();
    let (a, b) = if w.abs() < 1e-8 {
        (1.0 - w * w / 6.0, w / 2.0)
    } else {
        (s / w, (1.0 - c) / w)
    };
    (s, c, a, b)
}

fn na_exp(v: NaVec, w: f64) -> NaIso {
    let (s, c, a, b) = textbook_v(w);
    let t = NaVec::new(a * v.x - b * v.y, b * v.x + a * v.y);
    NaIso::from_parts(
        na::Translation2::from(t),
        NaRot::from_cos_sin_unchecked(c, s),
    )
}

fn gl_exp(v: DVec2, w: f64) -> DAffine2 {
    let (s, c, a, b) = textbook_v(w);
    DAffine2 {
        matrix2: DMat2::from_cols(DVec2::new(c, s), DVec2::new(-s, c)),
        translation: DVec2::new(a * v.x - b * v.y, b * v.x + a * v.y),
    }
}

// The textbook logarithm: the angle, then alpha = (w/2) sin w / (1 - cos w) with a Taylor
// branch near 0.
#[inline]
fn textbook_log(c: f64, s: f64, t: (f64, f64)) -> (f64, f64, f64) {
    let w = s.atan2(c);
    let half = 0.5 * w;
    let alpha = if w.abs() < 1e-8 {
        1.0 - w * w / 12.0
    } else {
        half * s / (1.0 - c)
    };
    (alpha * t.0 + half * t.1, alpha * t.1 - half * t.0, w)
}

fn ops(c: &mut Criterion) {
    let i = Inputs::new(BATCH);
    let (rk0, na0, gl0) = (
        Displacement2::identity(),
        NaIso::identity(),
        DAffine2::IDENTITY,
    );

    let mut g = group(c, "planar_compose");
    binary(&mut g, "rotkit", &i.rk_a, &i.rk_b, rk0, |a, b| a * b);
    binary(&mut g, "glam", &i.gl_a, &i.gl_b, gl0, |a, b| a * b);
    binary(&mut g, "nalgebra", &i.na_a, &i.na_b, na0, |a, b| a * b);
    g.finish();

    let mut g = group(c, "planar_act_point");
    binary(&mut g, "rotkit", &i.rk_a, &i.rk_p, Vector2::ZERO, |d, p| {
        d * p
    });
    binary(&mut g, "glam", &i.gl_a, &i.gl_p, DVec2::ZERO, |d, p| {
        d.transform_point2(p)
    });
    binary(
        &mut g,
        "nalgebra",
        &i.na_a,
        &i.na_p,
        NaPt::origin(),
        |d, p| d * p,
    );
    g.finish();

    let mut g = group(c, "planar_act_vector");
    binary(&mut g, "rotkit", &i.rk_a, &i.rk_p, Vector2::ZERO, |d, p| {
        d.transform_vector(p)
    });
    binary(&mut g, "glam", &i.gl_a, &i.gl_p, DVec2::ZERO, |d, p| {
        d.transform_vector2(p)
    });
    binary(
        &mut g,
        "nalgebra",
        &i.na_a,
        &i.na_p,
        NaVec::zeros(),
        |d, p| d * p.coords,
    );
    g.finish();

    let mut g = group(c, "planar_inverse");
    unary(&mut g, "rotkit", &i.rk_a, rk0, |d| d.inverse());
    unary(&mut g, "glam", &i.gl_a, gl0, |d| d.inverse());
    unary(&mut g, "nalgebra", &i.na_a, na0, |d| d.inverse());
    g.finish();

    let mut g = group(c, "planar_exp");
    unary(&mut g, "rotkit", &i.rk_xi, rk0, Displacement2::exp);
    unary(&mut g, "glam", &i.gl_xi, gl0, |(v, w)| gl_exp(v, w));
    unary(&mut g, "nalgebra", &i.na_xi, na0, |(v, w)| na_exp(v, w));
    g.finish();

    let mut g = group(c, "planar_log");
    unary(&mut g, "rotkit", &i.rk_a, Twist2::ZERO, |d| d.log());
    unary(&mut g, "glam", &i.gl_a, (0.0, 0.0, 0.0), |d| {
        let m = d.matrix2.x_axis;
        textbook_log(m.x, m.y, (d.translation.x, d.translation.y))
    });
    unary(&mut g, "nalgebra", &i.na_a, (0.0, 0.0, 0.0), |d| {
        let r = d.rotation;
        textbook_log(r.re, r.im, (d.translation.x, d.translation.y))
    });
    g.finish();

    let mut g = group(c, "planar_rotation_from_angle");
    unary(
        &mut g,
        "rotkit",
        &i.rk_angle,
        Rotation2::IDENTITY,
        Rotation2::from_angle,
    );
    unary(
        &mut g,
        "glam",
        &i.rk_angle,
        DMat2::IDENTITY,
        DMat2::from_angle,
    );
    unary(
        &mut g,
        "nalgebra",
        &i.rk_angle,
        NaRot::identity(),
        NaRot::new,
    );
    g.finish();

    let mut g = group(c, "planar_rotation_angle");
    unary(&mut g, "rotkit", &i.rk_rot, 0.0, |r| r.angle());
    unary(&mut g, "glam", &i.gl_rot, 0.0, |m| {
        m.x_axis.y.atan2(m.x_axis.x)
    });
    unary(&mut g, "nalgebra", &i.na_rot, 0.0, |r| r.angle());
    g.finish();
}

/// Displacing 10^6 points by one displacement, beside a copy of the same bytes.
fn batch(c: &mut Criterion) {
    let n = 1_000_000;
    let p = poses(n, 0x91a_0005);
    let d = poses(1, 0x91a_0006)[0];
    let (rk_d, na_d, gl_d) = (rk(d), na_iso(d), gl(d));
    let rk_src: Vec<Vector2> = p.iter().map(|p| Vector2::new(p[0], p[1])).collect();
    let na_src: Vec<NaPt> = p.iter().map(|p| NaPt::new(p[0], p[1])).collect();
    let gl_src: Vec<DVec2> = p.iter().map(|p| DVec2::new(p[0], p[1])).collect();
    let (mut rk_dst, mut na_dst, mut gl_dst) = (rk_src.clone(), na_src.clone(), gl_src.clone());
    let mut g = c.benchmark_group("planar_batch_transform_1e6");
    g.throughput(Throughput::Bytes((2 * n * size_of::<Vector2>()) as u64));
    g.warm_up_time(Duration::from_secs(1));
    g.measurement_time(Duration::from_secs(3));
    g.sample_size(30);
    let copy_src = rk_src.clone();
    let mut copy_dst = rk_src.clone();
    g.bench_function("copy", |b| {
        b.iter(|| {
            copy_dst.copy_from_slice(black_box(&copy_src));
            black_box(&mut copy_dst);
        });
    });
    g.bench_function("rotkit", |b| {
        b.iter(|| {
            black_box(&rk_d)
                .transform_points_into(black_box(&rk_src), &mut rk_dst)
                .unwrap();
            black_box(&mut rk_dst);
        });
    });
    g.bench_function("glam", |b| {
        b.iter(|| {
            let m = *black_box(&gl_d);
            for (o, s) in gl_dst.iter_mut().zip(black_box(&gl_src)) {
                *o = m.transform_point2(*s);
            }
            black_box(&mut gl_dst);
        });
    });
    g.bench_function("nalgebra", |b| {
        b.iter(|| {
            let m = *black_box(&na_d);
            for (o, s) in na_dst.iter_mut().zip(black_box(&na_src)) {
                *o = m * *s;
            }
            black_box(&mut na_dst);
        });
    });
    g.finish();
}

criterion_group!(benches, ops, batch);
criterion_main!(benches);
