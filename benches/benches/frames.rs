//! Frames in the types cost nothing: tagged (`rotkit::frames`) against untagged compose, act
//! and inverse, on the same inputs, in one run. Each pair times the same kernel
//! (`rotkit_benches::map1`/`map2`, never inlined) over [`BATCH`] varied inputs, the untagged
//! value and its tagged wrapper; the ratio tagged / untagged should be 1.0.
//!
//! Run: `cargo bench -p rotkit-benches --bench frames`.

use criterion::{Bencher, Criterion, criterion_group, criterion_main, measurement::WallTime};
use rotkit::frames::{Disp2, Point2, Point3, Rot};
use rotkit::{Displacement2, RotationMatrix, UnitQuaternion, Vector2, Vector3};
use rotkit_benches::{
    BATCH, Job, map1, map2, matrix_rows, points, quaternions, run_passes, small_group,
};
use std::hint::black_box;

rotkit::frame!(World, Base, Tool);

/// Times `out[i] = f(a[i])`; `zero` fills the output (tagged values have no `Default`).
fn unary<'a, A: Copy, O: Copy + 'a>(
    name: &'static str,
    a: &'a [A],
    zero: O,
    f: impl Fn(A) -> O + 'a,
) -> Job<'a> {
    let mut out = vec![zero; a.len()];
    let body = move |b: &mut Bencher<'_, WallTime>| {
        b.iter(|| map1(black_box(&mut out), black_box(a), &f));
    };
    (name, Box::new(body))
}

/// Times `out[i] = f(a[i], b[i])`, as [`unary`].
fn binary<'a, A: Copy, B: Copy, O: Copy + 'a>(
    name: &'static str,
    a: &'a [A],
    b: &'a [B],
    zero: O,
    f: impl Fn(A, B) -> O + 'a,
) -> Job<'a> {
    let mut out = vec![zero; a.len()];
    let body = move |bench: &mut Bencher<'_, WallTime>| {
        bench.iter(|| map2(black_box(&mut out), black_box(a), black_box(b), &f));
    };
    (name, Box::new(body))
}

struct Inputs {
    q: Vec<UnitQuaternion>,
    q2: Vec<UnitQuaternion>,
    m: Vec<RotationMatrix>,
    m2: Vec<RotationMatrix>,
    p: Vec<Vector3>,
    d: Vec<Displacement2>,
    d2: Vec<Displacement2>,
    p2: Vec<Vector2>,
    tq: Vec<Rot<World, Base>>,
    tq2: Vec<Rot<Base, Tool>>,
    tm: Vec<Rot<World, Base, RotationMatrix>>,
    tm2: Vec<Rot<Base, Tool, RotationMatrix>>,
    tp: Vec<Point3<Base>>,
    td: Vec<Disp2<World, Base>>,
    td2: Vec<Disp2<Base, Tool>>,
    tp2: Vec<Point2<Base>>,
}

impl Inputs {
    fn new(n: usize) -> Self {
        let q: Vec<_> = quaternions(n, 0x5eed_0001)
            .into_iter()
            .map(UnitQuaternion::from_wxyz_unchecked)
            .collect();
        let q2: Vec<_> = quaternions(n, 0x5eed_0002)
            .into_iter()
            .map(UnitQuaternion::from_wxyz_unchecked)
            .collect();
        let rows = |q: &[UnitQuaternion]| -> Vec<RotationMatrix> {
            q.iter()
                .map(|q| RotationMatrix::from_rows_unchecked(matrix_rows(q.to_wxyz())))
                .collect()
        };
        let (m, m2) = (rows(&q), rows(&q2));
        let p: Vec<_> = points(n, 0x5eed_0003)
            .into_iter()
            .map(Vector3::from_array)
            .collect();
        let pose = |p: &[Vector3], s: f64| -> Vec<Displacement2> {
            p.iter()
                .map(|v| Displacement2::from_pose_unchecked(v.x, v.y, s * v.z))
                .collect()
        };
        let d = pose(&p, 3.0);
        let d2 = pose(
            &p[1..].iter().chain(&p[..1]).copied().collect::<Vec<_>>(),
            -2.0,
        );
        let p2: Vec<_> = p.iter().map(|v| Vector2::new(v.z, v.x)).collect();
        Self {
            tq: q.iter().map(|&x| Rot::from_untagged(x)).collect(),
            tq2: q2.iter().map(|&x| Rot::from_untagged(x)).collect(),
            tm: m.iter().map(|&x| Rot::from_untagged(x)).collect(),
            tm2: m2.iter().map(|&x| Rot::from_untagged(x)).collect(),
            tp: p.iter().map(|&x| Point3::from_untagged(x)).collect(),
            td: d.iter().map(|&x| Disp2::from_untagged(x)).collect(),
            td2: d2.iter().map(|&x| Disp2::from_untagged(x)).collect(),
            tp2: p2.iter().map(|&x| Point2::from_untagged(x)).collect(),
            q,
            q2,
            m,
            m2,
            p,
            d,
            d2,
            p2,
        }
    }
}

fn frames(c: &mut Criterion) {
    let i = Inputs::new(BATCH);
    let n = BATCH;
    let (uq, um, ud) = (
        UnitQuaternion::identity(),
        RotationMatrix::identity(),
        Displacement2::IDENTITY,
    );

    let jobs = vec![
        binary("untagged", &i.q, &i.q2, uq, |a, b| a * b),
        binary("tagged", &i.tq, &i.tq2, Rot::aligned(), |a, b| a * b),
    ];
    run_passes(small_group(c, "frames_compose_quat", n), jobs);
    let jobs = vec![
        binary("untagged", &i.m, &i.m2, um, |a, b| a * b),
        binary("tagged", &i.tm, &i.tm2, Rot::aligned(), |a, b| a * b),
    ];
    run_passes(small_group(c, "frames_compose_matrix", n), jobs);
    let jobs = vec![
        binary("untagged", &i.d, &i.d2, ud, |a, b| a * b),
        binary("tagged", &i.td, &i.td2, Disp2::aligned(), |a, b| a * b),
    ];
    run_passes(small_group(c, "frames_compose_planar", n), jobs);

    let jobs = vec![
        binary("untagged", &i.q, &i.p, Vector3::ZERO, |a, p| a * p),
        binary("tagged", &i.tq, &i.tp, Point3::origin(), |a, p| a * p),
    ];
    run_passes(small_group(c, "frames_act_quat", n), jobs);
    let jobs = vec![
        binary("untagged", &i.m, &i.p, Vector3::ZERO, |a, p| a * p),
        binary("tagged", &i.tm, &i.tp, Point3::origin(), |a, p| a * p),
    ];
    run_passes(small_group(c, "frames_act_matrix", n), jobs);
    let jobs = vec![
        binary("untagged", &i.d, &i.p2, Vector2::ZERO, |a, p| {
            a.transform_point(p)
        }),
        binary("tagged", &i.td, &i.tp2, Point2::origin(), |a, p| a * p),
    ];
    run_passes(small_group(c, "frames_act_planar", n), jobs);

    let jobs = vec![
        unary("untagged", &i.q, uq, |a| a.inverse()),
        unary("tagged", &i.tq, Rot::aligned(), |a| a.inverse()),
    ];
    run_passes(small_group(c, "frames_inverse_quat", n), jobs);
    let jobs = vec![
        unary("untagged", &i.m, um, |a| a.inverse()),
        unary("tagged", &i.tm, Rot::aligned(), |a| a.inverse()),
    ];
    run_passes(small_group(c, "frames_inverse_matrix", n), jobs);
    let jobs = vec![
        unary("untagged", &i.d, ud, |a| a.inverse()),
        unary("tagged", &i.td, Disp2::aligned(), |a| a.inverse()),
    ];
    run_passes(small_group(c, "frames_inverse_planar", n), jobs);
}

criterion_group!(benches, frames);
criterion_main!(benches);
