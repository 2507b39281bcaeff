//! Point-set registration (Kabsch and Umeyama) against exact data, the arbitrary-precision
//! optimum, and by properties.

mod common;
mod reference;
use common::Rng;

use proptest::prelude::*;
use reference::{M3, Q, R, V3};
use rotkit::uses::register::{Registration, register_rigid, register_similarity};
use rotkit::{Displacement3, Error, UnitQuaternion, UnitVector3, Vector3};

const EPS: f64 = f64::EPSILON;

/// The optimum at 192 bits: exact weighted centroids, Wahba's problem on the exactly centred
/// sets by Newton's iteration from `start` (as in tests/align.rs; a positive definite Hessian
/// at the end makes it the global optimum), Umeyama's scale and the translation. Returns the
/// rotation, scale, translation and the condition number of the rotation's fit.
struct Optimum {
    q: Q,
    scale: R,
    t: V3,
    cond: f64,
}

fn optimum(
    from: &[Vector3],
    to: &[Vector3],
    w: &[f64],
    start: UnitQuaternion,
    sim: bool,
) -> Optimum {
    let v3 = |v: Vector3| V3::from_f64([v.x, v.y, v.z]);
    let wr: Vec<R> = w.iter().map(|x| R::from_f64(*x)).collect();
    let total = wr.iter().fold(R::zero(), |s, x| &s + x);
    let centroid = |p: &[Vector3]| {
        let mut c = V3::zero();
        for (pi, wi) in p.iter().zip(&wr) {
            c = c.add(&v3(*pi).scale(wi));
        }
        c.scale(&(R::one() / &total))
    };
    let (ca, cb) = (centroid(from), centroid(to));
    let a: Vec<V3> = from.iter().map(|p| v3(*p).sub(&ca)).collect();
    let b: Vec<V3> = to.iter().map(|p| v3(*p).sub(&cb)).collect();
    let mut bm = M3::from_fn(|_, _| R::zero());
    for i in 0..a.len() {
        bm = bm.add(&M3::from_fn(|r, c| &(&b[i].0[r] * &a[i].0[c]) * &wr[i]));
    }
    let s0 = start.to_wxyz();
    let (q, cond) = reference::wahba_newton(&bm, Q::from_wxyz_f64(s0).normalized(), 60)
        .expect("reference fit did not converge");
    let m = q.to_matrix();
    let scale = if sim {
        let (mut num, mut den) = (R::zero(), R::zero());
        for i in 0..a.len() {
            num = &num + &(&m.mul_vec(&a[i]).dot(&b[i]) * &wr[i]);
            den = &den + &(&a[i].norm2() * &wr[i]);
        }
        &num / &den
    } else {
        R::one()
    };
    let t = cb.sub(&m.mul_vec(&ca).scale(&scale));
    Optimum { q, scale, t, cond }
}

fn angle_err(q: UnitQuaternion, r: &Q) -> f64 {
    Q::from_wxyz_f64(q.to_wxyz()).angle_between(r).to_f64() / EPS
}

/// `|t - t*|` over `eps (|c_to| + s |c_from|)`: the rounding of the centroids bounds any
/// floating-point translation to that.
fn translation_err(
    fit: &Registration,
    o: &Optimum,
    from: &[Vector3],
    to: &[Vector3],
    w: &[f64],
) -> f64 {
    let total: f64 = w.iter().sum();
    let c = |p: &[Vector3]| {
        p.iter()
            .zip(w)
            .fold(Vector3::ZERO, |s, (x, wi)| s + *x * *wi)
            / total
    };
    let t = fit.displacement.translation();
    let d = V3::from_f64([t.x, t.y, t.z]).sub(&o.t).norm().to_f64();
    d / (EPS * (c(to).norm() + fit.scale * c(from).norm()))
}

/// The rational rotation of tests/align.rs: q = (1, 2, 2, 4) / 5 gives R = M / 25 with
/// integer M, so `from = 25 k` and `to = M k` are exact for integer k.
fn rational() -> (UnitQuaternion, [[f64; 3]; 3], Q) {
    let q = UnitQuaternion::from_wxyz([0.2, 0.4, 0.4, 0.8]).unwrap();
    let m = q
        .to_rotation_matrix()
        .to_rows()
        .map(|row| row.map(|x: f64| (x * 25.0).round()));
    (q, m, Q::from_wxyz_f64([1.0, 2.0, 2.0, 4.0]).normalized())
}

fn apply(m: &[[f64; 3]; 3], v: [f64; 3]) -> Vector3 {
    Vector3::from(m.map(|r| r[0] * v[0] + r[1] * v[1] + r[2] * v[2]))
}

#[test]
fn exact_data_at_every_scale_translation_and_weight_ratio() {
    // from = 25 k 2^ea, to = M k 2^eb + t exactly: the rotation is exact, the scale
    // 2^(eb - ea), the translation t; coordinates 2^-660..2^660 (1e-200..1e200),
    // translations from 2^-30 to 2^40 of the spread, weights over 1e15.
    let (_, m, exact) = rational();
    let mut rng = Rng(1);
    let (mut worst_r, mut worst_t, mut worst_s) = (0.0f64, 0.0f64, 0.0f64);
    let mut tested = 0;
    for case in 0..600 {
        let n = 4 + case % 5;
        let k: Vec<[f64; 3]> = (0..n)
            .map(|_| [0, 1, 2].map(|_| rng.range(-20.0, 20.0).round()))
            .collect();
        let ea = rng.range(-660.0, 660.0) as i32;
        let eb = if case % 2 == 0 {
            ea
        } else {
            (ea + rng.range(-400.0, 400.0) as i32).clamp(-660, 660)
        };
        let shift = [rng.range(-30.0, 40.0) as i32, 0][case % 3 / 2];
        let tk = [0, 1, 2].map(|_| rng.range(-8.0, 8.0).round());
        let t = Vector3::from(tk) * 2f64.powi(eb + shift);
        let from: Vec<Vector3> = k
            .iter()
            .map(|v| Vector3::from(*v) * (25.0 * 2f64.powi(ea)))
            .collect();
        let to: Vec<Vector3> = k
            .iter()
            .map(|v| apply(&m, *v) * 2f64.powi(eb) + t)
            .collect();
        let w: Vec<f64> = (0..n).map(|_| 10f64.powf(rng.range(0.0, 15.0))).collect();
        let weights = [None, Some(&w[..])][case % 4 / 2];
        let sim = eb != ea || case % 4 == 1;
        let fit = if sim {
            register_similarity(&from, &to, weights).unwrap()
        } else {
            register_rigid(&from, &to, weights).unwrap()
        };
        // Only well-spread sets: a nearly collinear integer set is ill-conditioned for any
        // method (the rounding of the centred points times the condition).
        let c = Vector3::from(k[0]);
        if k.iter()
            .all(|v| (Vector3::from(*v) - c).cross(Vector3::from(k[1]) - c) == Vector3::ZERO)
        {
            continue;
        }
        let wv = weights.map_or(vec![1.0; n], <[f64]>::to_vec);
        let o = optimum(&from, &to, &wv, fit.displacement.rotation(), sim);
        if o.cond > 30.0 {
            continue;
        }
        assert!(fit.determined);
        tested += 1;
        let er = angle_err(fit.displacement.rotation(), &exact);
        let et = translation_err(&fit, &o, &from, &to, &wv);
        let scale = if sim { 2f64.powi(eb - ea) } else { 1.0 };
        let es = (fit.scale / scale - 1.0).abs() / EPS;
        worst_r = worst_r.max(er);
        worst_t = worst_t.max(et);
        worst_s = worst_s.max(es);
        assert!(
            er <= 4.0 && et <= 4.0 && es <= 4.0,
            "case {case}: {er} {et} {es} eps"
        );
        let spread = to.iter().fold(0.0f64, |mx, p| mx.max((*p - t).norm()));
        assert!(
            fit.rssd <= 16.0 * EPS * spread * wv.iter().sum::<f64>().sqrt(),
            "case {case}"
        );
    }
    println!(
        "{tested} sets; worst: rotation {worst_r:.2} eps, translation {worst_t:.2}, scale {worst_s:.2}"
    );
    assert!(tested > 300, "{tested}");
}

#[test]
fn noisy_and_ill_conditioned_sets_are_the_optimum() {
    // Nearly collinear and nearly coplanar sets, noise, far from the origin, weights: the
    // error is within a few eps times the fit's condition number of the 192-bit optimum.
    let mut rng = Rng(2);
    let mut ratios = Vec::new();
    for case in 0..300 {
        let n = 3 + case % 8;
        let d = Displacement3::new(
            rng.uniform_quaternion(),
            rng.vector() * 10f64.powi((case % 7) as i32 - 2),
        );
        let (thin, flat) = (10f64.powf(-rng.range(0.0, 7.0)), case % 3 == 0);
        let offset = rng.vector() * 10f64.powi((case % 5) as i32);
        let from: Vec<Vector3> = (0..n)
            .map(|_| {
                let v = rng.vector();
                let v = if flat {
                    Vector3::new(v.x, v.y, v.z * thin)
                } else {
                    Vector3::new(v.x, v.y * thin, v.z * thin)
                };
                v + offset
            })
            .collect();
        let noise = [0.0, 1e-9, 1e-3, 0.3][case % 4];
        let sim = case % 2 == 1;
        let s = if sim { rng.range(0.1, 10.0) } else { 1.0 };
        let to: Vec<Vector3> = from
            .iter()
            .map(|p| d.rotation().rotate(*p) * s + d.translation() + rng.vector() * noise)
            .collect();
        let w: Vec<f64> = (0..n).map(|_| rng.range(0.1, 3.0)).collect();
        let fit = if sim {
            register_similarity(&from, &to, Some(&w))
        } else {
            register_rigid(&from, &to, Some(&w))
        }
        .unwrap();
        if !fit.determined {
            continue;
        }
        let o = optimum(&from, &to, &w, fit.displacement.rotation(), sim);
        let er = angle_err(fit.displacement.rotation(), &o.q);
        assert!(
            er <= 4.0 + 4.0 * o.cond,
            "case {case}: {er} eps, condition {:.3e}",
            o.cond
        );
        let es = (R::from_f64(fit.scale) / &o.scale - R::one())
            .abs()
            .to_f64()
            / EPS;
        assert!(es <= 8.0 + 4.0 * o.cond, "case {case}: scale {es} eps");
        let et = translation_err(&fit, &o, &from, &to, &w);
        assert!(
            et <= 8.0 + 4.0 * o.cond,
            "case {case}: translation {et} eps"
        );
        ratios.push(er / o.cond.max(1.0));
    }
    ratios.sort_by(f64::total_cmp);
    println!(
        "rotation error / condition: median {:.3}, worst {:.3} eps",
        ratios[ratios.len() / 2],
        ratios[ratios.len() - 1]
    );
    assert!(ratios.len() > 200);
}

#[test]
fn reflected_data_give_the_best_proper_rotation() {
    // det B < 0: `to` is a mirror image of `from`; the fit is a rotation, the reference's.
    let mut rng = Rng(3);
    for _ in 0..50 {
        let from: Vec<Vector3> = (0..6).map(|_| rng.vector()).collect();
        let to: Vec<Vector3> = from
            .iter()
            .map(|p| Vector3::new(p.x, p.y, -p.z) + rng.vector() * 0.01)
            .collect();
        let w = vec![1.0; 6];
        let fit = register_rigid(&from, &to, None).unwrap();
        let o = optimum(&from, &to, &w, fit.displacement.rotation(), false);
        assert!(angle_err(fit.displacement.rotation(), &o.q) <= 4.0 + 4.0 * o.cond);
        let m = fit.displacement.rotation().to_rotation_matrix().matrix();
        assert!((m.determinant() - 1.0).abs() < 1e-14);
    }
}

#[test]
fn collinear_and_coincident_sets_are_flagged_not_determined() {
    let line: Vec<Vector3> = (0..5)
        .map(|i| Vector3::new(1.0, 2.0, 3.0) * f64::from(i))
        .collect();
    let r = UnitQuaternion::from_axis_angle(UnitVector3::new(0.3, -1.0, 0.2).unwrap(), 1.1);
    let to: Vec<Vector3> = line.iter().map(|p| r * *p + Vector3::X).collect();
    for scale in [1e-200, 1.0, 1e200] {
        let from: Vec<Vector3> = line.iter().map(|p| *p * scale).collect();
        let to: Vec<Vector3> = to.iter().map(|p| *p * scale).collect();
        let fit = register_rigid(&from, &to, None).unwrap();
        assert!(!fit.determined);
        // It still maps the line onto the line exactly.
        for (p, q) in from.iter().zip(&to) {
            assert!((fit.transform_point(*p) - *q).norm() <= 16.0 * EPS * scale * 20.0);
        }
        assert!(fit.rssd <= 16.0 * EPS * scale * 20.0);
    }
    // All of `to` at one point: every rotation fits; the identity, not determined.
    let from = [Vector3::X, Vector3::Y, Vector3::Z];
    let to = [Vector3::new(1.0, 2.0, 3.0); 3];
    let fit = register_rigid(&from, &to, None).unwrap();
    assert!(!fit.determined && fit.displacement.rotation() == UnitQuaternion::IDENTITY);
    assert!(
        (fit.displacement.translation() - (to[0] - (from[0] + from[1] + from[2]) / 3.0)).norm()
            < 1e-15
    );
    // A similarity onto one point has scale 0: refused.
    let e = register_similarity(&from, &to, None).unwrap_err();
    assert!(
        matches!(e, Error::OutOfRange { value, .. } if value == 0.0),
        "{e}"
    );
    // A point of zero weight takes no part, even far outside the others' range.
    let tiny = [
        Vector3::X * 1e-300,
        Vector3::Y * 1e-300,
        Vector3::Z * 1e-300,
        Vector3::X * 1e300,
    ];
    let moved = tiny.map(|p| r * p + Vector3::Z * 1e-300);
    let fit = register_similarity(&tiny, &moved, Some(&[1.0, 1.0, 1.0, 0.0])).unwrap();
    assert!(fit.displacement.rotation().angle_to(r) < 1e-15 && (fit.scale - 1.0).abs() < 1e-15);
    assert!(fit.rssd < 1e-314 && fit.determined);
    // Only two points of non-zero weight: a line.
    let fit = register_rigid(&from, &from, Some(&[1.0, 1.0, 0.0])).unwrap();
    assert!(!fit.determined);
}

#[test]
fn bad_input_is_an_error_that_says_what() {
    let p = [Vector3::X, Vector3::Y, Vector3::Z];
    let e = register_rigid(&p, &p[..2], None).unwrap_err();
    assert_eq!(
        e,
        Error::WrongLength {
            what: "target points",
            expected: 3,
            got: 2
        }
    );
    let e = register_rigid(&p, &p, Some(&[1.0, 2.0])).unwrap_err();
    assert_eq!(
        e,
        Error::WrongLength {
            what: "weights",
            expected: 3,
            got: 2
        }
    );
    let e = register_rigid(&p[..2], &p[..2], None).unwrap_err();
    assert_eq!(
        e.to_string(),
        "point-set registration needs at least 3 samples, got 2"
    );
    let mut q = p;
    q[1].y = f64::NAN;
    assert!(matches!(
        register_rigid(&p, &q, None),
        Err(Error::NotFinite { .. })
    ));
    q[1].y = f64::INFINITY;
    assert!(matches!(
        register_similarity(&q, &p, None),
        Err(Error::NotFinite { .. })
    ));
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        let e = register_rigid(&p, &p, Some(&[1.0, bad, 1.0])).unwrap_err();
        assert!(matches!(e, Error::BadWeight { index: 1, .. }), "{e}");
    }
    let e = register_rigid(&p, &p, Some(&[0.0; 3])).unwrap_err();
    assert_eq!(e, Error::ZeroTotalWeight);
    let e = register_similarity(&[Vector3::X; 3], &p, None).unwrap_err();
    assert!(matches!(e, Error::ZeroNorm { .. }), "{e}");
    // A scale beyond the largest number: from spread 1e-300, to spread 1e300.
    let tiny = p.map(|v| v * 1e-300);
    let huge = p.map(|v| v * 1e300);
    let e = register_similarity(&tiny, &huge, None).unwrap_err();
    assert!(
        matches!(e, Error::OutOfRange { value, .. } if value.is_infinite()),
        "{e}"
    );
    // The rigid fit of the same is finite.
    let fit = register_rigid(&tiny, &huge, None).unwrap();
    assert!(fit.rssd.is_finite() && fit.displacement.is_finite());
    // Coordinates near the largest number: the translation overflows, and says so.
    let big = [
        Vector3::new(f64::MAX, 0.0, 0.0),
        Vector3::new(f64::MAX, 1e300, 0.0),
        Vector3::new(f64::MAX, 0.0, 1e300),
    ];
    let neg = big.map(|v| Vector3::new(-v.x, v.y, v.z));
    let e = register_rigid(&big, &neg, None).unwrap_err();
    assert!(matches!(e, Error::TooLarge { .. }), "{e}");
}

#[test]
fn f32_registration() {
    let mut rng = Rng(5);
    for _ in 0..100 {
        let d = Displacement3::new(rng.uniform_quaternion(), rng.vector() * 5.0).cast::<f32>();
        let from: Vec<Vector3<f32>> = (0..6).map(|_| rng.vector().cast::<f32>()).collect();
        let to: Vec<Vector3<f32>> = from.iter().map(|p| d.transform_point(*p) * 1e30).collect();
        let from: Vec<Vector3<f32>> = from.iter().map(|p| *p * 1e30).collect();
        let fit = register_rigid(&from, &to, None).unwrap();
        assert!(fit.displacement.rotation().angle_to(d.rotation()) < 20.0 * f32::EPSILON);
        assert!(
            (fit.displacement.translation() / 1e30 - d.translation()).norm() < 40.0 * f32::EPSILON
        );
    }
}

fn point() -> impl Strategy<Value = Vector3> {
    (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

fn displacement() -> impl Strategy<Value = Displacement3> {
    (
        -1.0..1.0f64,
        -1.0..1.0f64,
        -1.0..1.0f64,
        -1.0..1.0f64,
        point(),
    )
        .prop_filter_map("unit", |(w, x, y, z, t)| {
            let q = UnitQuaternion::new_normalize(w, x, y, z).ok()?;
            Some(Displacement3::new(q, t * 100.0))
        })
}

/// A set that determines the rotation: the centred points span a plane with room to spare.
fn spread(p: &[Vector3]) -> bool {
    let c = p.iter().fold(Vector3::ZERO, |s, x| s + *x) / p.len() as f64;
    p.iter()
        .any(|a| p.iter().any(|b| (*a - c).cross(*b - c).norm() > 1.0))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn recovers_the_displacement_its_inverse_and_ignores_order(
        d in displacement(),
        pts in prop::collection::vec(point(), 4..12),
        s in 0.1..10.0f64,
        rot in 0usize..12,
    ) {
        prop_assume!(spread(&pts));
        let to: Vec<Vector3> = pts.iter().map(|p| d.rotation().rotate(*p) * s + d.translation()).collect();
        let fit = register_similarity(&pts, &to, None).unwrap();
        let size = 100.0 * s + 20.0;
        prop_assert!(fit.determined);
        prop_assert!(fit.displacement.rotation().angle_to(d.rotation()) < 1e-13);
        prop_assert!((fit.scale - s).abs() < 1e-13 * s);
        prop_assert!((fit.displacement.translation() - d.translation()).norm() < 1e-13 * size);
        prop_assert!(fit.rssd < 1e-12 * size);
        // Registering back gives the inverse.
        let back = register_similarity(&to, &pts, None).unwrap();
        let inv = fit.inverse().unwrap();
        prop_assert!(back.displacement.rotation().angle_to(inv.displacement.rotation()) < 1e-13);
        prop_assert!((back.scale - inv.scale).abs() < 1e-13 / s);
        prop_assert!((back.displacement.translation() - inv.displacement.translation()).norm() < 1e-13 * size / s);
        // Relabelling the points (a rotation of the order) changes nothing but rounding.
        let k = rot % pts.len();
        let (mut p2, mut t2) = (pts.clone(), to.clone());
        p2.rotate_left(k);
        t2.rotate_left(k);
        let again = register_rigid(&p2, &t2, None).unwrap();
        let first = register_rigid(&pts, &to, None).unwrap();
        prop_assert!(again.displacement.rotation().angle_to(first.displacement.rotation()) < 1e-14);
        prop_assert!((again.rssd - first.rssd).abs() <= 1e-12 * (1.0 + first.rssd));
        // The rigid fit of exact rigid data.
        let rigid: Vec<Vector3> = pts.iter().map(|p| d.transform_point(*p)).collect();
        let fit = register_rigid(&pts, &rigid, None).unwrap();
        prop_assert!(fit.displacement.rotation().angle_to(d.rotation()) < 1e-13);
        prop_assert!(fit.scale == 1.0 && fit.rssd < 1e-12 * size);
    }
}

/// Accuracy against scipy (`Rotation.align_vectors` on numpy-centred points, numpy Umeyama
/// scale), both measured against the 192-bit optimum. Needs the problem file:
/// `python3 crates/rotkit/tests/data/register_sweep.py 2000 /tmp/register_sweep.txt`, then
/// `REGISTER_SWEEP=/tmp/register_sweep.txt cargo test -p rotkit --all-features --release --test register -- --ignored --nocapture sweep`.
#[test]
#[ignore]
fn sweep_against_scipy() {
    let path = std::env::var("REGISTER_SWEEP").unwrap_or_else(|_| "/tmp/register_sweep.txt".into());
    let text = std::fs::read_to_string(&path).expect("problem file (see the comment)");
    let mut rows: [Vec<f64>; 6] = Default::default();
    let mut skipped = 0;
    for line in text.lines() {
        let x: Vec<f64> = line.split(' ').map(|t| t.parse().unwrap()).collect();
        let n = x[0] as usize;
        let pts = |o: usize| -> Vec<Vector3> {
            (0..n)
                .map(|i| Vector3::new(x[o + 3 * i], x[o + 3 * i + 1], x[o + 3 * i + 2]))
                .collect()
        };
        let (from, to) = (pts(1), pts(1 + 3 * n));
        let w = &x[1 + 6 * n..1 + 7 * n];
        let q = &x[1 + 7 * n..1 + 7 * n + 4];
        let scipy_scale = x[1 + 7 * n + 4];
        let scipy = UnitQuaternion::from_wxyz([q[0], q[1], q[2], q[3]]).unwrap();
        let fit = register_similarity(&from, &to, Some(w)).unwrap();
        if !fit.determined {
            skipped += 1;
            continue;
        }
        let o = optimum(&from, &to, w, fit.displacement.rotation(), true);
        rows[0].push(angle_err(fit.displacement.rotation(), &o.q));
        rows[1].push(angle_err(scipy, &o.q));
        let rel = |s: f64| (R::from_f64(s) / &o.scale - R::one()).abs().to_f64() / EPS;
        rows[2].push(rel(fit.scale));
        rows[3].push(rel(scipy_scale));
        rows[4].push(angle_err(fit.displacement.rotation(), &o.q) / o.cond.max(1.0));
        rows[5].push(angle_err(scipy, &o.q) / o.cond.max(1.0));
    }
    for r in &mut rows {
        r.sort_by(f64::total_cmp);
    }
    let med = |r: &Vec<f64>| r[r.len() / 2];
    let worst = |r: &Vec<f64>| r[r.len() - 1];
    println!(
        "{} problems ({skipped} not determined, skipped)",
        rows[0].len()
    );
    println!(
        "rotation: rotkit median {:.3} eps, worst {:.3e}; scipy median {:.3}, worst {:.3e}",
        med(&rows[0]),
        worst(&rows[0]),
        med(&rows[1]),
        worst(&rows[1])
    );
    println!(
        "scale:    rotkit median {:.3} eps, worst {:.3e}; numpy median {:.3}, worst {:.3e}",
        med(&rows[2]),
        worst(&rows[2]),
        med(&rows[3]),
        worst(&rows[3])
    );
    println!(
        "rotation / condition: rotkit worst {:.3}, scipy worst {:.3}",
        worst(&rows[4]),
        worst(&rows[5])
    );
    assert!(worst(&rows[0]) <= worst(&rows[1]) && worst(&rows[2]) <= worst(&rows[3]).max(8.0));
}

/// A proptest find: exact similarity data on which the 3x3 Jacobi SVD cycled with its columns'
/// cosine at eps (its stopping test was below the rounding of the rotated columns).
#[test]
fn exact_data_that_made_the_svd_cycle() {
    let q = UnitQuaternion::new_normalize(
        -0.48140898041954205,
        -0.6739878078605848,
        0.45825151679280596,
        -0.3224769383751236,
    )
    .unwrap();
    let d = Displacement3::new(
        q,
        Vector3::new(815.0570450449351, 759.3530063290175, -781.5160026713737),
    );
    let pts = [
        [-1.7786882218494482, 8.33043136125964, 9.0154626434018],
        [-8.862163588003964, 7.027855900207014, 6.685540128017899],
        [7.044236610007533, -6.797966802518556, -3.421533142151451],
        [-9.355955477601606, -9.81042608862442, -9.39711231853313],
        [
            -2.3287805316425447,
            -1.0300492778917003,
            -1.1453459429114605,
        ],
        [-0.5701753011894024, 7.513704706152549, 6.60215969378501],
        [-4.498355329117786, -6.241236548469569, 8.793579868042562],
        [-8.92512481169531, 2.799181781611975, 6.552958681991178],
    ]
    .map(Vector3::from);
    let s = 0.773433498938637;
    let to = pts.map(|p| d.rotation().rotate(p) * s + d.translation());
    let fit = register_similarity(&pts, &to, None).unwrap();
    // (`to` is rounded at |t| ~ 1400 for a spread of ~10: the optimum, not `d`, is the bar.)
    let o = optimum(&pts, &to, &[1.0; 8], fit.displacement.rotation(), true);
    let er = angle_err(fit.displacement.rotation(), &o.q);
    let es = (R::from_f64(fit.scale) / &o.scale - R::one())
        .abs()
        .to_f64()
        / EPS;
    assert!(
        er <= 4.0 && es <= 4.0,
        "{er} {es} eps, condition {}",
        o.cond
    );
}

#[test]
fn exact_data_near_the_ends_of_the_range_with_extreme_weights() {
    // Coordinates near 1e298 and 1e-298 (2^+-990), weights from 1e-300 to 1e300: the centroids'
    // sums would overflow or underflow unscaled.
    let (_, m, exact) = rational();
    let k = [
        [3.0, -1.0, 2.0],
        [-4.0, 5.0, 1.0],
        [2.0, 2.0, -6.0],
        [-1.0, -3.0, 4.0],
    ];
    for e in [-990, -500, 0, 500, 990] {
        for w in [
            [1e300, 1e300, 1e300, 1e300],
            [1e-300, 1e-300, 2e-300, 1e-300],
            [1e15, 1.0, 3.0, 1e-15],
        ] {
            let sc = 2f64.powi(e);
            let from: Vec<Vector3> = k.iter().map(|v| Vector3::from(*v) * (25.0 * sc)).collect();
            let t = Vector3::new(7.0, -3.0, 5.0) * (sc * 16.0);
            let to: Vec<Vector3> = k.iter().map(|v| apply(&m, *v) * sc + t).collect();
            if e == 990 && w[0] == 1e300 {
                // The residuals' rounding, eps 1e298, times sqrt(1e300): the rssd itself is
                // beyond the largest number, and that is the error.
                let err = register_rigid(&from, &to, Some(&w)).unwrap_err();
                assert!(
                    matches!(
                        err,
                        Error::TooLarge {
                            what: "root sum of squared distances",
                            ..
                        }
                    ),
                    "{err}"
                );
                continue;
            }
            let fit = register_rigid(&from, &to, Some(&w)).unwrap();
            let er = angle_err(fit.displacement.rotation(), &exact);
            let et = (fit.displacement.translation() - t).norm() / (EPS * t.norm());
            assert!(er <= 4.0 && et <= 4.0, "2^{e}, {w:?}: {er} {et} eps");
            assert!(
                fit.determined && fit.rssd <= 64.0 * EPS * sc * 25.0 * 8.0 * w[0].max(1.0).sqrt()
            );
            let sim = register_similarity(&from, &to, Some(&w)).unwrap();
            assert!((sim.scale - 1.0).abs() <= 4.0 * EPS, "{}", sim.scale);
        }
    }
}

/// Random hostile input (magnitudes from 1e-300 to 1e300 per point and per weight, zero
/// weights, coincident points): a finite registration or an error, never NaN or infinity,
/// never a panic.
#[test]
fn hostile_inputs_give_a_finite_fit_or_an_error() {
    let mut rng = Rng(9);
    let (mut ok, mut err) = (0, 0);
    for case in 0..4000 {
        let n = 3 + case % 6;
        let mag = |rng: &mut Rng| 10f64.powf(rng.range(-300.0, 300.0));
        let pt = |rng: &mut Rng| {
            let m = mag(rng);
            if rng.next() < 0.1 {
                Vector3::ZERO
            } else {
                rng.vector() * m
            }
        };
        let from: Vec<Vector3> = (0..n).map(|_| pt(&mut rng)).collect();
        let to: Vec<Vector3> = if case % 3 == 0 {
            from.iter().map(|p| *p * 3.0 + Vector3::X * 1e200).collect()
        } else {
            (0..n).map(|_| pt(&mut rng)).collect()
        };
        let w: Vec<f64> = (0..n)
            .map(|_| if rng.next() < 0.2 { 0.0 } else { mag(&mut rng) })
            .collect();
        for sim in [false, true] {
            let r = if sim {
                register_similarity(&from, &to, Some(&w))
            } else {
                register_rigid(&from, &to, Some(&w))
            };
            match r {
                Ok(f) => {
                    ok += 1;
                    assert!(
                        f.displacement.is_finite() && f.rssd.is_finite() && f.rssd >= 0.0,
                        "case {case}: {f:?}"
                    );
                    assert!(f.scale.is_finite() && f.scale > 0.0, "case {case}: {f:?}");
                }
                Err(e) => {
                    err += 1;
                    // Results beyond the range, no spread, no weight; and (3 of 8000, weight
                    // ratios near 1e100) the Newton refinement of the Wahba fit at its cap.
                    assert!(
                        matches!(
                            e,
                            Error::TooLarge { .. }
                                | Error::OutOfRange { .. }
                                | Error::ZeroNorm { .. }
                                | Error::ZeroTotalWeight
                                | Error::NotConverged { .. }
                        ),
                        "case {case}: {e}"
                    );
                }
            }
        }
    }
    println!("{ok} fits, {err} errors");
    assert!(ok > 4000, "{ok} fits, {err} errors");
}
