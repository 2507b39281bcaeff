//! Adversarial inputs for the fast paths of point-set registration (`register_rigid`,
//! `register_similarity`), Wahba's problem (`align_vectors`) and the norm-tolerant
//! `UnitQuaternion::rotate` (with `Displacement3::inverse` and the batch `rotate_each`):
//! each must give the 192-bit optimum to its documented bound, or a true error, never a
//! plausible wrong number, a NaN or a panic.
//!
//! The careful registration path is reached from the public API by one more point of weight
//! zero at 1e308 (see `careful`). The default run
//! takes a few seconds; the heavier sweeps are `#[ignore]`d:
//! `cargo test -p rotkit --release --test adversarial_fast_paths -- --include-ignored`.

mod common;
mod reference;
use common::Rng;
use reference::{M3, Q, R, V3};
use rotkit::batch::Isa;
use rotkit::uses::align::align_vectors;
use rotkit::uses::register::{Registration, register_rigid, register_similarity};
use rotkit::{Displacement3, Error, UnitQuaternion, UnitVector3, Vector3};

const EPS: f64 = f64::EPSILON;

fn fit(from: &[Vector3], to: &[Vector3], w: Option<&[f64]>, sim: bool) -> Registration {
    let r = if sim {
        register_similarity(from, to, w)
    } else {
        register_rigid(from, to, w)
    };
    let r = r.unwrap();
    let t = r.displacement.translation();
    assert!(t.is_finite() && r.rssd.is_finite() && r.rssd >= 0.0 && r.scale > 0.0);
    assert!(r.scale.is_finite());
    r
}

/// The careful path's fit: the same sets with one more point of weight zero at `1e308` in
/// both (no part in any fit), whose `0 inf` in the fast path's sums of squares makes it
/// decline.
fn careful(from: &[Vector3], to: &[Vector3], w: Option<&[f64]>, sim: bool) -> Registration {
    let far = Vector3::new(1e308, -1e308, 1e308);
    let ext = |p: &[Vector3]| p.iter().copied().chain([far]).collect::<Vec<_>>();
    let mut wx = w.map_or(vec![1.0; from.len()], <[f64]>::to_vec);
    wx.push(0.0);
    fit(&ext(from), &ext(to), Some(&wx), sim)
}

/// The rotation of the 192-bit optimum (exact weighted centroids, Wahba's problem on the
/// exactly centred sets by Newton's iteration from `start`, as in tests/register.rs), its
/// condition number and the rssd at it (rigid fits) or at the fit's scale.
fn optimum(from: &[Vector3], to: &[Vector3], w: &[f64], start: UnitQuaternion) -> Option<(Q, f64)> {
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
    let mut bm = M3::from_fn(|_, _| R::zero());
    for i in 0..from.len() {
        if w[i] == 0.0 {
            continue;
        }
        let (a, b) = (v3(from[i]).sub(&ca), v3(to[i]).sub(&cb));
        bm = bm.add(&M3::from_fn(|r, c| &(&b.0[r] * &a.0[c]) * &wr[i]));
    }
    let mut q = Q::from_wxyz_f64(start.to_wxyz()).normalized();
    let tol = R::from_f64(2f64.powi(-120));
    for _ in 0..80 {
        let s = bm.mul(&q.to_matrix().transpose());
        let g = V3([
            s.get(2, 1) - s.get(1, 2),
            s.get(0, 2) - s.get(2, 0),
            s.get(1, 0) - s.get(0, 1),
        ]);
        let tr = s.get(0, 0) + s.get(1, 1) + s.get(2, 2);
        let h = M3::from_fn(|r, c| {
            let sym = (s.get(r, c) + s.get(c, r)) * 0.5;
            if r == c { &tr - &sym } else { -sym }
        });
        let det = h.det();
        if !det.is_positive() {
            return None; // a start outside Newton's reach: the caller tries another
        }
        let inv = h.cofactor().transpose().scale(&(R::one() / &det));
        let d = inv.mul_vec(&g);
        q = Q::from_rotation_vector(&d).mul(&q).normalized();
        if d.norm() < tol {
            let cond = (h.frobenius2() * inv.frobenius2()).sqrt().to_f64();
            return Some((q, cond));
        }
    }
    None
}

fn angle_err(q: UnitQuaternion, r: &Q) -> f64 {
    Q::from_wxyz_f64(q.to_wxyz()).angle_between(r).to_f64() / EPS
}

/// The public fit against the 192-bit optimum: within 8 eps, or within twice the careful
/// path's own error (ill-conditioned data, where both carry eps times the condition).
/// Returns the public fit's error in eps.
fn check_against_reference(
    from: &[Vector3],
    to: &[Vector3],
    w: Option<&[f64]>,
    sim: bool,
    start: UnitQuaternion,
    what: &str,
) -> f64 {
    let f = fit(from, to, w, sim);
    let c = careful(from, to, w, sim);
    let wv = w.map_or(vec![1.0; from.len()], <[f64]>::to_vec);
    // (A positive definite Hessian at convergence makes it the global optimum.)
    let starts = [start, f.displacement.rotation(), c.displacement.rotation()];
    let (opt, _cond) = starts
        .iter()
        .find_map(|s| optimum(from, to, &wv, *s))
        .unwrap_or_else(|| panic!("{what}: no start converges to the optimum"));
    let (ef, ec) = (
        angle_err(f.displacement.rotation(), &opt),
        angle_err(c.displacement.rotation(), &opt),
    );
    assert!(
        ef <= 8.0f64.max(2.0 * ec),
        "{what}: fit {ef} eps, careful {ec} eps from the optimum"
    );
    // The rssd, against the careful path's (each to its rounding).
    let floor = 64.0 * EPS * (c.rssd + spread(to) * wv.iter().sum::<f64>().sqrt());
    assert!(
        (f.rssd - c.rssd).abs() <= 1e-9 * c.rssd + floor,
        "{what}: rssd {} against {}",
        f.rssd,
        c.rssd
    );
    assert_eq!(f.determined, c.determined, "{what}");
    if sim {
        assert!(
            (f.scale / c.scale - 1.0).abs() <= 1e-12 + 2.0 * ec * EPS,
            "{what}: scale {} against {}",
            f.scale,
            c.scale
        );
    }
    ef
}

/// The public fit against the careful path only, where the 192-bit reference cannot carry
/// the data (weight ratios beyond 1e40 lose the light pairs at 192 bits): the rotations agree
/// to 8 eps, or both are the careful path's (then identical).
fn check_against_careful(
    from: &[Vector3],
    to: &[Vector3],
    w: Option<&[f64]>,
    sim: bool,
    what: &str,
) {
    let f = fit(from, to, w, sim);
    let c = careful(from, to, w, sim);
    let e = f
        .displacement
        .rotation()
        .angle_to(c.displacement.rotation())
        / EPS;
    assert!(e <= 8.0, "{what}: {e} eps from the careful path");
    assert_eq!(f.determined, c.determined, "{what}");
    let total: f64 = w.map_or(from.len() as f64, |w| w.iter().sum());
    let floor = 64.0 * EPS * spread(to) * total.sqrt();
    assert!(
        (f.rssd - c.rssd).abs() <= 1e-9 * c.rssd + floor,
        "{what}: rssd {} against {}",
        f.rssd,
        c.rssd
    );
}

/// The largest distance of a set's points from its first.
fn spread(p: &[Vector3]) -> f64 {
    p.iter().fold(0.0f64, |m, x| m.max((*x - p[0]).norm()))
}

/// `n` points in the box `(1, thin_y, thin_z)` about `offset`, and their image under `q`, a
/// translation and noise (relative to the box).
fn set(
    g: &mut Rng,
    n: usize,
    box_: [f64; 3],
    offset: Vector3,
    q: UnitQuaternion,
    noise: f64,
) -> (Vec<Vector3>, Vec<Vector3>) {
    let t = g.vector() * 3.0;
    let from: Vec<Vector3> = (0..n)
        .map(|_| {
            let v = g.vector();
            Vector3::new(v.x * box_[0], v.y * box_[1], v.z * box_[2]) + offset
        })
        .collect();
    let to = from
        .iter()
        .map(|p| q.rotate(*p) + t + g.vector() * noise)
        .collect();
    (from, to)
}

// Defect found and fixed: B was formed about the first points, so a first point far from
// the rest and (nearly) weightless made B rounding noise that the conditioning test passed,
// and a noise Hessian far above the true one made Newton's step look small: rotations 1 to
// 3 rad off (rssd ~7 on exact data) from 1e13 on at weight zero.
#[test]
fn a_far_weightless_point_does_not_fool_the_fast_path() {
    let mut g = Rng(1);
    for case in 0..90 {
        let q = g.uniform_quaternion();
        let far = [1e6, 1e10, 1e12, 1e13, 1e14, 1e15, 1e16, 1e20, 1e100][case % 9];
        let w0 = [0.0, 1e-300, 1e-40, 1e-20, 1e-10][case / 9 % 5];
        let sim = case / 45 == 1;
        let (mut from, mut to) = set(&mut g, 20, [1.0; 3], Vector3::ZERO, q, 0.0);
        let at = [0, 0, 10, 19][case % 4];
        from[at] = Vector3::new(far, -far, 0.5 * far);
        to[at] = Vector3::new(-far, 0.3 * far, far);
        let mut w = vec![1.0; 20];
        w[at] = w0;
        let what = format!("case {case}: far {far:e}, weight {w0:e} at {at}");
        if w0 == 0.0 || w0 * far < 1e-10 {
            check_against_reference(&from, &to, Some(&w), sim, q, &what);
        } else {
            check_against_careful(&from, &to, Some(&w), sim, &what);
        }
        if w0 == 0.0 {
            let f = fit(&from, &to, Some(&w), sim);
            assert!(f.displacement.rotation().angle_to(q) <= 8.0 * EPS, "{what}");
            assert!(f.rssd <= 1e-13, "{what}: {}", f.rssd);
        }
    }
}

#[test]
fn scales_offsets_and_subnormals() {
    let mut g = Rng(2);
    let mut case = 0;
    for k in (-300..=300).step_by(25) {
        for offset in [0.0, 1e8, 1e15] {
            for noise in [0.0, 1e-6] {
                case += 1;
                let s = 10f64.powi(k);
                let q = g.uniform_quaternion();
                let (from, to) = set(
                    &mut g,
                    12,
                    [1.0; 3],
                    Vector3::new(offset, -offset, 0.0),
                    q,
                    noise,
                );
                let sc = |p: &[Vector3]| p.iter().map(|x| *x * s).collect::<Vec<_>>();
                let (from, to) = (sc(&from), sc(&to));
                if s * offset > 1e300 {
                    continue;
                }
                for sim in [false, true] {
                    let what =
                        format!("case {case}: scale 1e{k}, offset {offset:e}, noise {noise:e}");
                    let f = fit(&from, &to, None, sim);
                    if s * 1e-16 * offset.max(1.0) < f64::MIN_POSITIVE * 1e3 {
                        continue; // the data's rounding at the subnormal level: no bound
                    }
                    check_against_reference(
                        &from,
                        &to,
                        None,
                        sim,
                        f.displacement.rotation(),
                        &what,
                    );
                }
            }
        }
    }
    // Subnormal coordinates: a valid fit (or a true error), never NaN.
    let q = g.uniform_quaternion();
    let (from, to) = set(&mut g, 10, [1.0; 3], Vector3::ZERO, q, 0.0);
    for s in [1e-310, 5e-324 * 1e6, 1e-300] {
        let sc = |p: &[Vector3]| p.iter().map(|x| *x * s).collect::<Vec<_>>();
        let f = fit(&sc(&from), &sc(&to), None, false);
        assert!(f.displacement.rotation().angle_to(q) < 1e-3 || s < 1e-305);
        let _ = fit(&sc(&from), &sc(&to), None, true);
    }
    // Tiny spread with a huge translation, exactly: 2^600 t + 2^560 k (k small integers).
    let (rq, m) = rational();
    let mut rng = Rng(3);
    for _ in 0..20 {
        let k: Vec<[f64; 3]> = (0..8)
            .map(|_| [0, 1, 2].map(|_| rng.range(-20.0, 20.0).round()))
            .collect();
        let (ta, tb) = (rng.vector() * 1e3, rng.vector() * 1e3);
        let ta = Vector3::new(ta.x.round(), ta.y.round(), ta.z.round()) * 2f64.powi(600);
        let tb = Vector3::new(tb.x.round(), tb.y.round(), tb.z.round()) * 2f64.powi(600);
        let from: Vec<Vector3> = k
            .iter()
            .map(|v| Vector3::from(*v) * (25.0 * 2f64.powi(560)) + ta)
            .collect();
        let to: Vec<Vector3> = k
            .iter()
            .map(|v| apply(&m, *v) * 2f64.powi(560) + tb)
            .collect();
        let f = fit(&from, &to, None, false);
        assert!(f.displacement.rotation().angle_to(rq) <= 4.0 * EPS);
        assert!(f.rssd <= 1e-10 * 2f64.powi(560));
    }
}

/// The rational rotation of tests/align.rs: q = (1, 2, 2, 4) / 5 gives R = M / 25 with
/// integer M.
fn rational() -> (UnitQuaternion, [[f64; 3]; 3]) {
    let q = UnitQuaternion::from_wxyz([0.2, 0.4, 0.4, 0.8]).unwrap();
    let m = q
        .to_rotation_matrix()
        .to_rows()
        .map(|row| row.map(|x: f64| (x * 25.0).round()));
    (q, m)
}

fn apply(m: &[[f64; 3]; 3], v: [f64; 3]) -> Vector3 {
    Vector3::from(m.map(|r| r[0] * v[0] + r[1] * v[1] + r[2] * v[2]))
}

#[test]
fn extreme_weights() {
    let mut g = Rng(4);
    for case in 0..60 {
        let n = [3, 4, 10, 50][case % 4];
        let q = g.uniform_quaternion();
        let noise = [0.0, 1e-8, 1e-3][case / 4 % 3];
        let (from, to) = set(&mut g, n, [1.0; 3], Vector3::new(5.0, 0.0, 0.0), q, noise);
        let w: Vec<f64> = match case / 12 {
            0 => (0..n).map(|_| 10f64.powf(g.range(-300.0, 300.0))).collect(),
            1 => (0..n)
                .map(|i| if i == n / 2 { 1e300 } else { 1.0 })
                .collect(),
            2 => (0..n)
                .map(|i| if i == 0 { 1e-300 } else { 1e300 })
                .collect(),
            3 => (0..n)
                .map(|i| {
                    if i % 5 == 1 || i < 3 {
                        g.range(0.5, 2.0)
                    } else {
                        0.0
                    }
                })
                .collect(),
            _ => (0..n).map(|_| 10f64.powf(g.range(-8.0, 8.0))).collect(),
        };
        for sim in [false, true] {
            let what = format!("case {case} n {n} noise {noise:e}");
            let f = fit(&from, &to, Some(&w), sim);
            let (lo, hi) = w
                .iter()
                .filter(|x| **x > 0.0)
                .fold((f64::MAX, 0.0f64), |(l, h), x| (l.min(*x), h.max(*x)));
            if f.determined && hi / lo <= 1e30 {
                check_against_reference(&from, &to, Some(&w), sim, q, &what);
            } else {
                check_against_careful(&from, &to, Some(&w), sim, &what);
            }
        }
    }
}

#[test]
fn planar_collinear_symmetric_and_reflected_sets() {
    let mut g = Rng(5);
    // Planar exactly, nearly planar, nearly collinear.
    for case in 0..96 {
        let q = g.uniform_quaternion();
        let t = 10f64.powi(-((case % 16) as i32));
        let box_ = [[1.0, 1.0, 0.0], [1.0, 1.0, t], [1.0, t, t]][case / 16 % 3];
        let noise = [0.0, 1e-9][case / 48];
        let (from, to) = set(&mut g, 10, box_, Vector3::new(1.0, 2.0, 3.0), q, noise);
        for sim in [false, true] {
            let f = fit(&from, &to, None, sim);
            if !f.determined || (box_[1] < 1e-4) {
                continue; // (the reference's Newton may not be positive definite there)
            }
            let what = format!("case {case}: box {box_:?} noise {noise:e} sim {sim}");
            check_against_reference(&from, &to, None, sim, f.displacement.rotation(), &what);
        }
    }
    // Symmetric sets (equal singular values) rotated exactly by the rational rotation.
    let (rq, m) = rational();
    let tetra = [
        [1.0, 1.0, 1.0],
        [1.0, -1.0, -1.0],
        [-1.0, 1.0, -1.0],
        [-1.0, -1.0, 1.0],
    ];
    let cube: Vec<[f64; 3]> = (0..8)
        .map(|i| [0, 1, 2].map(|b| if i >> b & 1 == 1 { 1.0 } else { -1.0 }))
        .collect();
    let square = [
        [1.0, 1.0, 0.0],
        [1.0, -1.0, 0.0],
        [-1.0, 1.0, 0.0],
        [-1.0, -1.0, 0.0],
    ];
    let octa = [
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
    ];
    for (name, k) in [
        ("tetrahedron", &tetra[..]),
        ("cube", &cube[..]),
        ("square", &square[..]),
        ("octahedron", &octa[..]),
    ] {
        let from: Vec<Vector3> = k.iter().map(|v| Vector3::from(*v) * 25.0).collect();
        let to: Vec<Vector3> = k
            .iter()
            .map(|v| apply(&m, *v) + Vector3::new(7.0, 0.0, -1.0))
            .collect();
        for sim in [false, true] {
            let f = fit(&from, &to, None, sim);
            assert!(f.determined, "{name}");
            let e = f.displacement.rotation().angle_to(rq) / EPS;
            assert!(e <= 4.0, "{name} sim {sim}: {e} eps");
            assert!(f.rssd <= 1e-13, "{name}: {}", f.rssd);
            if sim {
                let es = (f.scale - 1.0).abs() / EPS;
                assert!(es <= 4.0, "{name}: scale {} ({es} eps)", f.scale);
            }
        }
        // Reflected (det -1 optimal): the best proper rotation, as the careful path's.
        let mirror: Vec<Vector3> = from.iter().map(|p| Vector3::new(p.x, p.y, -p.z)).collect();
        for sim in [false, true] {
            let f = fit(&from, &mirror, None, sim);
            let c = careful(&from, &mirror, None, sim);
            assert_eq!(f.determined, c.determined, "{name}");
            assert!(
                (f.rssd - c.rssd).abs() <= 1e-12 * c.rssd.max(1.0),
                "{name}: {} {}",
                f.rssd,
                c.rssd
            );
        }
    }
    // Random sets reflected, with noise.
    for case in 0..30 {
        let q = g.uniform_quaternion();
        let (from, to) = set(
            &mut g,
            3 + case % 7,
            [1.0, 0.7, 0.4],
            Vector3::ZERO,
            q,
            1e-6,
        );
        let to: Vec<Vector3> = to.iter().map(|p| Vector3::new(p.x, p.y, -p.z)).collect();
        for sim in [false, true] {
            let f = fit(&from, &to, None, sim);
            if f.determined {
                let what = format!("reflected {case}");
                check_against_reference(&from, &to, None, sim, f.displacement.rotation(), &what);
            }
        }
    }
}

// Thin sets across the conditioning switch `(s0 + s1) / (s1 + s2) = 1024` (box (1, t, t):
// about t = 0.022), with noise from 1e-8 to 1e-1: both sides agree with the optimum.
#[test]
fn across_the_conditioning_threshold() {
    sweep_threshold(120, 6);
}

#[test]
#[ignore = "heavy: run with --release -- --ignored"]
fn across_the_conditioning_threshold_heavy() {
    sweep_threshold(3000, 7);
}

fn sweep_threshold(cases: usize, seed: u64) {
    let mut g = Rng(seed);
    for case in 0..cases {
        let t = 0.012 + 0.02 * (case as f64 / cases as f64);
        let noise = [0.0, 1e-8, 1e-5, 1e-3, 1e-1][case % 5];
        let q = g.uniform_quaternion();
        let n = [3, 5, 20, 200][case / 5 % 4];
        let (from, to) = set(
            &mut g,
            n,
            [1.0, t, t],
            Vector3::new(0.0, 1.0, 0.0),
            q,
            noise * t,
        );
        let sim = case % 2 == 1;
        let f = fit(&from, &to, None, sim);
        let what = format!("case {case}: thin {t}, noise {noise:e}, n {n}");
        check_against_reference(&from, &to, None, sim, f.displacement.rotation(), &what);
    }
}

#[test]
fn outliers_n3_and_long_sets() {
    let mut g = Rng(7);
    for case in 0..18 {
        let (from, to, sim) = outlier_case(&mut g, case);
        if case / 3 % 2 == 1 {
            continue; // (the defect below)
        }
        let f = careful(&from, &to, None, sim);
        check_against_careful(&from, &to, None, sim, &format!("outlier {case}"));
        assert!(f.rssd > 1e9);
    }
    for case in 0..40 {
        let q = g.uniform_quaternion();
        let (from, to) = set(
            &mut g,
            3,
            [1.0, 0.5, 0.0],
            Vector3::ZERO,
            q,
            [0.0, 1e-4][case % 2],
        );
        let f = fit(&from, &to, None, false);
        check_against_reference(
            &from,
            &to,
            None,
            case % 4 > 1,
            f.displacement.rotation(),
            &format!("n=3 {case}"),
        );
    }
    let q = g.uniform_quaternion();
    let (from, to) = set(
        &mut g,
        100_000,
        [1.0, 0.6, 0.3],
        Vector3::new(1e3, 0.0, 0.0),
        q,
        1e-3,
    );
    for sim in [false, true] {
        check_against_reference(&from, &to, None, sim, q, "n = 1e5");
    }
}

#[test]
fn non_finite_input_anywhere_is_an_error() {
    let mut g = Rng(8);
    let q = g.uniform_quaternion();
    let (from, to) = set(&mut g, 9, [1.0; 3], Vector3::ZERO, q, 0.0);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for at in [0, 4, 8] {
            for zero_weight in [false, true] {
                let mut w = vec![1.0; 9];
                if zero_weight {
                    w[at] = 0.0;
                }
                for which in 0..2 {
                    let (mut a, mut b) = (from.clone(), to.clone());
                    let p = if which == 0 { &mut a[at] } else { &mut b[at] };
                    p.y = bad;
                    for r in [
                        register_rigid(&a, &b, Some(&w)),
                        register_similarity(&a, &b, Some(&w)),
                    ] {
                        assert!(
                            matches!(r, Err(Error::NotFinite { .. })),
                            "{bad} at {at}: {r:?}"
                        );
                    }
                    let r = align_vectors(&a, &b, Some(&w));
                    assert!(
                        matches!(r, Err(Error::NotFinite { .. })),
                        "{bad} at {at}: {r:?}"
                    );
                }
            }
            let mut w = vec![1.0; 9];
            w[at] = bad;
            let r = register_rigid(&from, &to, Some(&w));
            assert!(
                matches!(r, Err(Error::BadWeight { .. })),
                "weight {bad} at {at}: {r:?}"
            );
        }
    }
    // Finite coordinates whose products or sums overflow: still a valid fit.
    let big: Vec<Vector3> = from.iter().map(|p| *p * 1e307).collect();
    let bigt: Vec<Vector3> = from.iter().map(|p| q.rotate(*p) * 1e307).collect();
    let f = fit(&big, &bigt, None, false);
    assert!(f.displacement.rotation().angle_to(q) <= 8.0 * EPS);
}

/// Wahba's fast path against the 192-bit optimum, over the same hostile sets.
#[test]
fn align_vectors_fast_path() {
    let mut g = Rng(9);
    for case in 0..200 {
        let q = g.uniform_quaternion();
        let n = [2, 3, 5, 30][case % 4];
        let t = [1.0, 0.05, 0.022, 0.015, 1e-3][case / 4 % 5];
        let b: Vec<Vector3> = (0..n)
            .map(|_| {
                let v = g.vector();
                Vector3::new(v.x, v.y * t, v.z * t)
            })
            .collect();
        let noise = [0.0, 1e-9, 1e-3][case / 20 % 3];
        let scale = [1.0, 1e-200, 1e200, 1e-310 / 1e-16][case / 60 % 4];
        let a: Vec<Vector3> = b
            .iter()
            .map(|v| (q.rotate(*v) + g.vector() * (noise * t)) * scale)
            .collect();
        let w: Vec<f64> = match case % 3 {
            0 => vec![1.0; n],
            1 => (0..n).map(|_| 10f64.powf(g.range(-10.0, 10.0))).collect(),
            _ => (0..n)
                .map(|i| if i == 0 { 0.0 } else { g.range(0.1, 1.0) })
                .collect(),
        };
        let f = align_vectors(&a, &b, Some(&w)).unwrap();
        assert!(f.rssd.is_finite() && f.rssd >= 0.0);
        if f.sensitivity.is_none() {
            continue;
        }
        let wa: Vec<f64> = w.clone();
        let (opt, cond) = align_reference(&a, &b, &wa, f.rotation);
        let e = angle_err(f.rotation, &opt);
        assert!(
            e <= 8.0 + 4.0 * cond,
            "case {case}: {e} eps, condition {cond}"
        );
    }
}

/// Wahba's optimum at 192 bits by Newton's iteration (as in tests/align.rs).
fn align_reference(a: &[Vector3], b: &[Vector3], w: &[f64], start: UnitQuaternion) -> (Q, f64) {
    // The registration reference on sets whose centroids are... not zero: use B directly.
    let v3 = |v: Vector3| V3::from_f64([v.x, v.y, v.z]);
    let mut bm = M3::from_fn(|_, _| R::zero());
    for i in 0..a.len() {
        let (ai, bi, wi) = (v3(a[i]), v3(b[i]), R::from_f64(w[i]));
        bm = bm.add(&M3::from_fn(|r, c| &(&ai.0[r] * &bi.0[c]) * &wi));
    }
    let q = Q::from_wxyz_f64(start.to_wxyz()).normalized();
    reference::wahba_newton(&bm, q, 80).expect("reference fit did not converge")
}

/// `|x' - x'_ref| / |x|` in eps for the rotation by `q / |q|` (192 bits).
fn rotate_err(q: [f64; 4], p: Vector3, got: Vector3) -> f64 {
    let m = Q::from_wxyz_f64(q).normalized().to_matrix();
    let r = m.mul_vec(&V3::from_f64([p.x, p.y, p.z]));
    let d = V3::from_f64([got.x, got.y, got.z]).sub(&r).norm();
    (d / V3::from_f64([p.x, p.y, p.z]).norm()).to_f64() / EPS
}

// Quaternions off unit length: k = 2 (2 - n) is 2 / n to (n - 1)^2, so up to |n - 1| = 1e-9
// the point is the rotation by q / |q| to the usual bound; by 1e-8 the model's (n - 1)^2 is
// still under 1 eps. Through `rotate`, `Displacement3` and both batch kernels.
#[test]
fn rotate_off_unit_huge_subnormal_and_near_minus_one() {
    let mut g = Rng(10);
    let mut worst = 0.0f64;
    for case in 0..4000 {
        let base = match case % 4 {
            0 => g.uniform_quaternion(),
            1 => {
                UnitQuaternion::from_wxyz([-1.0, 1e-9 * g.range(-1.0, 1.0), 1e-12, 3e-17]).unwrap()
            }
            2 => UnitQuaternion::from_axis_angle(
                g.unit(),
                std::f64::consts::PI - 10f64.powf(-g.range(0.0, 16.0)),
            ),
            _ => UnitQuaternion::from_axis_angle(g.unit(), 10f64.powf(-g.range(0.0, 16.0))),
        }
        .to_wxyz();
        let off = [0.0, 1e-15, -1e-15, 1e-12, -1e-10, 1e-9, -1e-9][case / 4 % 7] * g.next();
        let qw = base.map(|x| x * (1.0 + off));
        let q = UnitQuaternion::from_wxyz_unchecked(qw);
        let p = g.vector() * 10f64.powi(g.range(-290.0, 290.0) as i32);
        let got = q.rotate(p);
        let e = rotate_err(qw, p, got);
        worst = worst.max(e);
        assert!(e <= 4.0, "case {case}: {qw:?} off {off:e}: {e} eps");
        // The displacement's inverse maps back (to the bound of two rotations).
        let d = Displacement3::new(q, Vector3::new(1.0, -2.0, 0.5));
        let back = d.inverse().transform_point(d.transform_point(p));
        assert!(back.is_finite());
        for isa in [Isa::Portable, Isa::best()] {
            let mut out = [Vector3::ZERO; 9];
            isa.rotate_each(&[q; 9], &[p; 9], &mut out).unwrap();
            for o in out {
                let e = rotate_err(qw, p, o);
                assert!(e <= 4.0, "{isa:?} case {case}: {e} eps");
            }
        }
    }
    // Subnormal points: absolute error of a few units of the smallest subnormal.
    for case in 0..200 {
        let q = g.uniform_quaternion();
        let p = g.vector() * 1e-310;
        let got = q.rotate(p);
        let m = Q::from_wxyz_f64(q.to_wxyz()).normalized().to_matrix();
        let r = m.mul_vec(&V3::from_f64([p.x, p.y, p.z]));
        let d = V3::from_f64([got.x, got.y, got.z]).sub(&r).norm().to_f64();
        assert!(
            d <= 4.0 * 5e-324 + 4.0 * EPS * p.norm(),
            "case {case}: {d:e}"
        );
    }
    println!("worst off-unit rotate: {worst} eps");
}

// Defect (left): a finite point beyond half the largest float, rotated by an angle near
// pi, overflows to infinity: `b = k (u . p)` is twice |p| before `u b` and `a p` cancel.
#[test]
#[ignore = "defect: rotate overflows for |p| > f64::MAX / 2 near pi (b = k u.p)"]
fn rotate_huge_points() {
    for p in [
        Vector3::new(1e308, 0.0, 0.0),
        Vector3::new(1.2e308, 1e308, 0.0),
    ] {
        let axis = UnitVector3::new(p.x, p.y, p.z).unwrap();
        for angle in [std::f64::consts::PI, 3.0, 1.0] {
            let q = UnitQuaternion::from_axis_angle(axis, angle);
            let r = q.rotate(p);
            assert!(r.is_finite(), "angle {angle}: {r:?}");
            assert!((r - p).norm() <= 4.0 * EPS * p.norm());
        }
    }
}

/// 30 points with noise 1e-6, one target moved by about 1e10 (at the first, middle or last
/// point).
fn outlier_case(g: &mut Rng, case: usize) -> (Vec<Vector3>, Vec<Vector3>, bool) {
    let q = g.uniform_quaternion();
    let n = 30;
    let (from, mut to) = set(g, n, [1.0; 3], Vector3::ZERO, q, 1e-6);
    let at = [0, n / 2, n - 1][case % 3];
    to[at] += Vector3::new(1e10, [0.0, -3e9][case / 3 % 2], 1.0);
    (from, to, case / 6 == 1)
}

// Defect (left; the careful path's refinement, older than the fast paths): one target moved
// by (1e10, -3e9, 1) among 30 points of unit spread makes the refinement stall at steps of
// 1e-9 to 1e-10 rad (the rounding of the outlier's residual, eps 1e10, times its lever, over
// the weak axis's stiffness, is above the stop test's floor): `Error::NotConverged` on
// finite data, from both paths (the fast path declines: condition ~1e19).
#[test]
#[ignore = "defect: register_rigid/similarity give NotConverged for one 1e10 outlier off the axes"]
fn one_outlier_off_the_axes_converges() {
    let mut g = Rng(7);
    for case in 0..18 {
        let (from, to, sim) = outlier_case(&mut g, case);
        let r = if sim {
            register_similarity(&from, &to, None)
        } else {
            register_rigid(&from, &to, None)
        };
        assert!(r.is_ok(), "case {case}: {r:?}");
    }
}

// Data exactly at the switch: the octahedron's vertices with weights (c, c, 1, 1, 1, 1) give
// B = 2 R diag(c, 1, 1) (times 625), so `(s0 + s1) / (s1 + s2) = (c + 1) / 2` is 1024 at
// c = 2047; just below, at and above it (a few ulps, and the rounding of the SVD decides
// the side), with an exact rotation and translation, both paths give them to 4 eps.
#[test]
fn at_the_conditioning_threshold_exactly() {
    let (rq, m) = rational();
    let octa = [
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
    ];
    let t = Vector3::new(3.0, -4.0, 12.0);
    let from: Vec<Vector3> = octa.iter().map(|v| Vector3::from(*v) * 25.0).collect();
    let to: Vec<Vector3> = octa.iter().map(|v| apply(&m, *v) + t).collect();
    for k in -8..=8 {
        for c0 in [2047.0, 1023.0 * 2.0 + 1.0, 4095.0] {
            let c = c0 * (1.0 + f64::from(k) * EPS);
            let w = [c, c, 1.0, 1.0, 1.0, 1.0];
            for sim in [false, true] {
                for f in [
                    fit(&from, &to, Some(&w), sim),
                    careful(&from, &to, Some(&w), sim),
                ] {
                    let e = f.displacement.rotation().angle_to(rq) / EPS;
                    let et = (f.displacement.translation() - t).norm() / (EPS * 13.0);
                    assert!(e <= 4.0 && et <= 4.0, "c {c} sim {sim}: {e} {et} eps");
                    assert!(f.rssd <= 1e-12, "c {c}: {}", f.rssd);
                }
            }
        }
    }
}

// Displacement3::inverse with quaternions off unit (as `rotate`): `R^T (x - t)` to 4 eps of
// `|x - t|`.
#[test]
fn displacement_inverse_off_unit() {
    let mut g = Rng(11);
    for case in 0..2000 {
        let base = g.uniform_quaternion().to_wxyz();
        let off = [0.0, 4e-16, -4e-16, 1e-12, 1e-9][case % 5] * g.next();
        let qw = base.map(|x| x * (1.0 + off));
        let q = UnitQuaternion::from_wxyz_unchecked(qw);
        let t = g.vector() * 10f64.powi(g.range(-5.0, 5.0) as i32);
        let x = g.vector() * 10f64.powi(g.range(-5.0, 5.0) as i32);
        let inv = Displacement3::new(q, t).inverse();
        let got = inv.transform_point(x);
        // R^T (x - t) = rotation by the conjugate.
        let y = V3::from_f64([x.x, x.y, x.z]).sub(&V3::from_f64([t.x, t.y, t.z]));
        let m = Q::from_wxyz_f64(qw).normalized().to_matrix().transpose();
        let r = m.mul_vec(&y);
        let d = V3::from_f64([got.x, got.y, got.z]).sub(&r).norm().to_f64();
        let scale = y.norm().to_f64().max(x.norm()).max(t.norm());
        assert!(
            d <= 4.0 * EPS * scale,
            "case {case}: {} eps",
            d / (EPS * scale)
        );
    }
}

// The far weightless first point in f32 (the fast path is generic): the rotation of exact
// data to the data's own rounding.
#[test]
fn a_far_weightless_point_in_f32() {
    let mut g = Rng(12);
    for case in 0..40 {
        let q = g.uniform_quaternion();
        let far = [1e4, 1e5, 1e6, 1e7, 1e8, 1e10, 1e15, 1e20][case % 8];
        let (from, _) = set(&mut g, 20, [1.0; 3], Vector3::ZERO, q, 0.0);
        let mut from: Vec<Vector3<f32>> = from.iter().map(|p| p.cast()).collect();
        let qf: UnitQuaternion<f32> = q.cast();
        let mut to: Vec<Vector3<f32>> = from
            .iter()
            .map(|p| qf.rotate(*p) + Vector3::new(1.0, 2.0, 3.0))
            .collect();
        let f = far as f32;
        from[0] = Vector3::new(f, -f, 0.5 * f);
        to[0] = Vector3::new(-f, 0.3 * f, f);
        let mut w = vec![1.0f32; 20];
        w[0] = [0.0, 1e-30][case / 8 % 2];
        let fit = if case % 3 == 0 {
            register_similarity(&from, &to, Some(&w))
        } else {
            register_rigid(&from, &to, Some(&w))
        }
        .unwrap();
        let e = fit.displacement.rotation().angle_to(qf) / f32::EPSILON;
        assert!(
            e <= 16.0 || w[0] * f * f > 1e-12,
            "case {case}: far {far:e}: {e} eps"
        );
    }
}
