//! Weighted means and the median, f64 and f32, against an independent reference: one Newton
//! step in 192-bit arithmetic on each method's own optimality condition, from the library's
//! answer (the step's length is the answer's error, to second order). Weights differ, so an
//! implementation that ignored them fails (each test checks that the unweighted answer is far
//! off). Also: integer weights against duplicated samples, weights at the ends of the range,
//! ties (f64 and f32) and the median at a heavy data point.
//!
//! Measured maxima are printed with `cargo test -p rotkit --all-features --test weights --
//! --nocapture`; the heavy sweep (about a minute) adds `--include-ignored`.

mod common;
mod reference;

use common::Rng;
use reference::{M3, Q, R, V3};
use rotkit::uses::average::{chordal_mean, geodesic_mean, median};
use rotkit::{Error, Real, UnitQuaternion, UnitVector3};

const EPS64: f64 = f64::EPSILON;
const EPS32: f64 = f32::EPSILON as f64;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Method {
    Chordal,
    Geodesic,
    Median,
}
const METHODS: [Method; 3] = [Method::Chordal, Method::Geodesic, Method::Median];

fn run<T: Real>(
    method: Method,
    qs: &[UnitQuaternion<T>],
    w: Option<&[T]>,
) -> rotkit::Result<UnitQuaternion<T>> {
    match method {
        Method::Chordal => chordal_mean(qs, w),
        Method::Geodesic => geodesic_mean(qs, w),
        Method::Median => median(qs, w),
    }
}

/// The exact rotation a stored quaternion stands for.
fn exact<T: Real>(q: UnitQuaternion<T>) -> Q {
    Q::from_wxyz_f64(q.to_wxyz().map(Real::to_f64)).normalized()
}

/// `m exp(x)`, exactly.
fn moved(m: &Q, x: &V3) -> Q {
    m.mul(&Q::from_rotation_vector(x)).normalized()
}

/// The gradient of each method's cost at `m` in body coordinates (`x` in `m exp(x)`):
/// chordal `sum w (1 - (m.q)^2)` (a quarter of the squared chordal distance of the matrices,
/// `|R - R_i|_F^2 = 8 (1 - (m.q)^2)`), geodesic `sum w theta^2`, median `sum w theta`.
fn gradient(method: Method, m: &Q, qs: &[Q], w: &[R]) -> V3 {
    let mut g = V3::zero();
    for (q, wi) in qs.iter().zip(w) {
        if wi.is_zero() {
            continue;
        }
        let rel = m.conj().mul(q);
        let term = match method {
            // d/dx (m exp(x) . q)^2 = (m.q) vec(m* q).
            Method::Chordal => rel.v.scale(&-(wi * &m.dot(q))),
            // d/dx theta^2 = -2 log(m* q).
            Method::Geodesic => rel.log().scale(&(wi * -2.0)),
            // d/dx theta = -log(m* q) / theta.
            Method::Median => {
                let l = rel.log();
                let n = l.norm();
                l.scale(&(-wi.clone() / n))
            }
        };
        g = g.add(&term);
    }
    g
}

/// The length (radians) of the Newton step `-H^-1 g` from `m`: the distance from `m` to the
/// true optimum, to second order. `H` by central differences of the gradient (h = 1e-12: the
/// truncation error is 1e-24 relative, far below what is measured).
fn newton_error(method: Method, m: &Q, qs: &[Q], w: &[R]) -> f64 {
    if method == Method::Median {
        // At a data point the cost has a kink: the point is the median exactly when the others'
        // unit pulls there do not exceed its weight (the subgradient condition).
        let at: Vec<usize> = (0..qs.len())
            .filter(|&i| !w[i].is_zero() && m.conj().mul(&qs[i]).log().is_zero())
            .collect();
        if !at.is_empty() {
            let weight = at.iter().fold(R::zero(), |s, &i| s + &w[i]);
            let others: Vec<R> = (0..qs.len())
                .map(|i| {
                    if at.contains(&i) {
                        R::zero()
                    } else {
                        w[i].clone()
                    }
                })
                .collect();
            let pull = gradient(method, m, qs, &others).norm();
            return if pull <= weight { 0.0 } else { f64::INFINITY };
        }
    }
    let g = gradient(method, m, qs, w);
    let h = R::from_f64(1e-12);
    let cols: Vec<V3> = (0..3)
        .map(|k| {
            let e = V3::axis(k).scale(&h);
            let gp = gradient(method, &moved(m, &e), qs, w);
            let gm = gradient(method, &moved(m, &e.neg()), qs, w);
            gp.sub(&gm).scale(&(R::one() / (&h * 2.0)))
        })
        .collect();
    let hm = M3::from_fn(|i, j| cols[j].0[i].clone());
    // H^-1 = cof(H)^T / det H.
    let step = hm.cofactor().transpose().mul_vec(&g);
    (step.norm() / hm.det().abs()).to_f64()
}

/// A weighted data set: a cluster of `n` about a random center with spread `spread`, a
/// fraction `outliers` of them replaced by rotations 1.5 to 2.5 rad off on one side, and
/// weights uniform in [0, 10] (about one in ten exactly 0).
fn data(rng: &mut Rng, n: usize, spread: f64, outliers: f64) -> (Vec<UnitQuaternion>, Vec<f64>) {
    let c = rng.quaternion();
    let side = rng.unit();
    let qs = (0..n)
        .map(|i| {
            if (i as f64) < outliers * n as f64 {
                c * UnitQuaternion::from_axis_angle(side, rng.range(1.5, 2.5)) * rng.small(0.3)
            } else {
                c * rng.small(spread)
            }
        })
        .collect();
    let w = (0..n)
        .map(|_| {
            if rng.next() < 0.1 {
                0.0
            } else {
                rng.range(0.0, 10.0)
            }
        })
        .collect();
    (qs, w)
}

/// The sets of the accuracy tests: (label, n, spread, outlier fraction).
const SETS: [(&str, usize, f64, f64); 4] = [
    ("cluster 1e-3", 30, 1e-3, 0.0),
    ("cluster 1e-3 + 30% outliers", 30, 1e-3, 0.3),
    ("cluster 0.5 rad", 20, 0.5, 0.0),
    ("cluster 1.2 rad", 20, 1.2, 0.0),
];

/// Errors (in eps of `T`) of the weighted methods over the sets, and checks that ignoring the
/// weights would have been caught. Returns the largest error per method.
fn accuracy<T: Real>(seed: u64, cases: usize, eps: f64) -> [f64; 3] {
    let mut rng = Rng(seed);
    let mut worst = [0.0f64; 3];
    let (mut far, mut counted) = ([0usize; 3], [0usize; 3]);
    for (label, n, spread, outliers) in SETS {
        for _ in 0..cases {
            let (qs64, w64) = data(&mut rng, n, spread, outliers);
            let qs: Vec<UnitQuaternion<T>> = qs64
                .iter()
                .map(|q| UnitQuaternion::from_wxyz(q.to_wxyz().map(T::from_f64)).unwrap())
                .collect();
            let w: Vec<T> = w64.iter().map(|&x| T::from_f64(x)).collect();
            let rq: Vec<Q> = qs.iter().map(|&q| exact(q)).collect();
            let rw: Vec<R> = w.iter().map(|&x| R::from_f64(x.to_f64())).collect();
            for (k, method) in METHODS.into_iter().enumerate() {
                if method != Method::Median && outliers > 0.0 {
                    continue; // the means are not robust: nothing to learn there
                }
                let m = run(method, &qs, Some(&w)).unwrap();
                let err = newton_error(method, &exact(m), &rq, &rw) / eps;
                assert!(err <= BAR, "{label} {method:?}: {err} eps");
                worst[k] = worst[k].max(err);
                // The test can fail: the unweighted answer is far from the weighted optimum
                // (always for the means; for the median, unless both are the same data point).
                let ignored = run(method, &qs, None).unwrap();
                let off = newton_error(method, &exact(ignored), &rq, &rw) / eps;
                if off > 2.0 * BAR {
                    far[k] += 1;
                }
                counted[k] += 1;
            }
        }
    }
    assert_eq!(
        far[..2],
        counted[..2],
        "means: ignoring weights is not caught"
    );
    assert!(
        far[2] * 10 >= counted[2] * 9,
        "median: {} of {}",
        far[2],
        counted[2]
    );
    worst
}

// The bar. Measured (chordal, geodesic, median): f64 1.4, 0.8, 0.9 eps and f32 2.7, 0.8, 1.1
// here; over the ignored sweep (400 sets each) f64 3.7, 1.2, 1.1 and f32 3.5, 1.1, 4.8. The
// inherent limit is about eps |M| / gap for the chordal mean and the rounding of the step for
// the iterations.
const BAR: f64 = 8.0;

#[test]
fn weighted_means_match_the_reference_f64() {
    let worst = accuracy::<f64>(11, 4, EPS64);
    println!(
        "f64 worst (eps): chordal {:.2}, geodesic {:.2}, median {:.2}",
        worst[0], worst[1], worst[2]
    );
    for (k, method) in METHODS.into_iter().enumerate() {
        assert!(worst[k] <= BAR, "{method:?}: {} eps", worst[k]);
    }
}

#[test]
fn weighted_means_match_the_reference_f32() {
    let worst = accuracy::<f32>(12, 4, EPS32);
    println!(
        "f32 worst (eps): chordal {:.2}, geodesic {:.2}, median {:.2}",
        worst[0], worst[1], worst[2]
    );
    for (k, method) in METHODS.into_iter().enumerate() {
        assert!(worst[k] <= BAR, "{method:?}: {} eps", worst[k]);
    }
}

/// Integer weights are the same as repeating each sample that many times (the unweighted path,
/// which shares no weight code with the weighted one).
fn duplicates<T: Real>(seed: u64, tol: f64) {
    let mut rng = Rng(seed);
    // How many cases an implementation that ignored the weights would fail, for the means and
    // the median (a median at a data point may not move with the weights: the data-point rule
    // and the reference tests above cover it).
    let (mut discriminating, mut cases) = ([0; 2], [0; 2]);
    for spread in [1e-3, 0.3, 1.0] {
        for _ in 0..10 {
            let c = rng.quaternion();
            let n = 10;
            let qs: Vec<UnitQuaternion<T>> = (0..n)
                .map(|_| {
                    let q = c * rng.small(spread);
                    UnitQuaternion::from_wxyz(q.to_wxyz().map(T::from_f64)).unwrap()
                })
                .collect();
            let counts: Vec<usize> = (0..n).map(|i| [0, 1, 2, 5, 3, 7, 1, 4, 2, 6][i]).collect();
            let w: Vec<T> = counts.iter().map(|&k| T::from_f64(k as f64)).collect();
            let repeated: Vec<UnitQuaternion<T>> = qs
                .iter()
                .zip(&counts)
                .flat_map(|(q, &k)| std::iter::repeat_n(*q, k))
                .collect();
            for method in METHODS {
                let a = run(method, &qs, Some(&w)).unwrap();
                let b = run(method, &repeated, None).unwrap();
                let u = run(method, &qs, None).unwrap();
                let d = a.angle_to(b).to_f64();
                assert!(d <= tol, "{method:?} spread {spread}: {d}");
                let k = (method == Method::Median) as usize;
                if u.angle_to(b).to_f64() > 10.0 * tol {
                    discriminating[k] += 1;
                }
                cases[k] += 1;
            }
        }
    }
    assert_eq!(
        discriminating[0], cases[0],
        "means: {discriminating:?} of {cases:?}"
    );
    assert!(
        discriminating[1] * 2 >= cases[1],
        "median: {discriminating:?} of {cases:?}"
    );
}

#[test]
fn integer_weights_equal_duplicated_samples() {
    duplicates::<f64>(21, 16.0 * EPS64);
    duplicates::<f32>(22, 16.0 * EPS32);
}

#[test]
fn weights_at_the_ends_of_the_range() {
    let mut rng = Rng(31);
    for _ in 0..10 {
        let qs: Vec<UnitQuaternion> = (0..3).map(|_| rng.small(1.0)).collect();
        let unit = [1.0, 1.0, 0.5];
        for method in METHODS {
            let want = run(method, &qs, Some(&unit)).unwrap();
            // 1e308 + 1e308 overflows; f64::MAX; subnormal weights; all a power of two apart
            // from `unit`, so the answer is the same to the last bit or nearly.
            for scale in [1e308, f64::MAX, 2f64.powi(-1000) * 2f64.powi(-60)] {
                let w: Vec<f64> = unit.iter().map(|x| x * scale).collect();
                let got = run(method, &qs, Some(&w));
                let got = got.unwrap_or_else(|e| panic!("{method:?} weights {w:?}: {e}"));
                assert!(got.angle_to(want) <= 8.0 * EPS64, "{method:?} {w:?}");
            }
            let big = [1e308, 1e308, 1e308];
            let eq = run(method, &qs, None).unwrap();
            assert!(run(method, &qs, Some(&big)).unwrap().angle_to(eq) <= 8.0 * EPS64);
        }
        let qs32: Vec<UnitQuaternion<f32>> = qs
            .iter()
            .map(|q| UnitQuaternion::from_wxyz(q.to_wxyz().map(|x| x as f32)).unwrap())
            .collect();
        for method in METHODS {
            let eq = run(method, &qs32, None).unwrap();
            let big = run(method, &qs32, Some(&[3e38, 3e38, 3e38])).unwrap();
            assert!(big.angle_to(eq) <= 8.0 * f32::EPSILON, "{method:?}");
        }
    }
}

/// Sets whose two top eigenvalues tie exactly (in exact arithmetic on the rounded inputs or
/// nearly so): two rotations pi apart, and `k` rotations evenly spread over a full turn about
/// one axis. Returns the largest computed gap that was reported, in eps.
fn ties<T: Real>(seed: u64) -> f64 {
    let mut rng = Rng(seed);
    let mut largest = 0.0f64;
    let cvt =
        |q: UnitQuaternion| UnitQuaternion::<T>::from_wxyz(q.to_wxyz().map(T::from_f64)).unwrap();
    for case in 0..200 {
        let (c, axis) = (rng.quaternion(), rng.unit());
        let k = [2, 3, 4, 7, 100, 1000][case % 6];
        let qs: Vec<UnitQuaternion<T>> = (0..k)
            .map(|j| {
                let t = T::TWO * T::PI * T::from_f64(j as f64) / T::from_f64(k as f64);
                let a = UnitVector3::<T>::new(
                    T::from_f64(axis.x()),
                    T::from_f64(axis.y()),
                    T::from_f64(axis.z()),
                )
                .unwrap();
                cvt(c) * UnitQuaternion::from_axis_angle(a, t)
            })
            .collect();
        for method in METHODS {
            match run(method, &qs, None) {
                Err(Error::MeanNotUnique { gap }) => {
                    largest = largest.max(gap / T::EPSILON.to_f64())
                }
                other => panic!("{method:?}, {k} rotations over a full turn: {other:?}"),
            }
        }
    }
    largest
}

#[test]
fn ties_are_not_unique_in_f64_and_f32() {
    // The defect: the f32 mean of two rotations pi apart was a rotation (a 1e-12 threshold on
    // a gap whose rounding is 1e-7).
    let x = UnitVector3::<f32>::x_axis();
    let y = UnitVector3::<f32>::new(0.3, -0.5, 0.8).unwrap();
    let c = UnitQuaternion::<f32>::from_axis_angle(y, 0.7);
    let two = [
        c,
        c * UnitQuaternion::from_axis_angle(x, core::f32::consts::PI),
    ];
    for method in METHODS {
        let e = run(method, &two, None);
        assert!(
            matches!(e, Err(Error::MeanNotUnique { .. })),
            "{method:?}: {e:?}"
        );
    }
    let g64 = ties::<f64>(41);
    let g32 = ties::<f32>(42);
    println!("largest gap of a tie: f64 {g64:.2} eps, f32 {g32:.2} eps (threshold 32)");
    // A real gap of 1e-3 (weights 1 and 1 + 2e-3) has a mean, near the heavier rotation.
    let w32 = [1.0f32, 1.002];
    let m = chordal_mean(&two, Some(&w32)).unwrap();
    assert!(m.angle_to(two[1]) < 1e-4, "{m:?}");
}

#[test]
fn median_at_a_heavy_data_point_is_that_point() {
    // A point carrying more weight than all the others together is the L1 median, exactly
    // (the Vardi-Zhang rule). Ignoring the weights gives an interior point instead.
    let mut rng = Rng(51);
    for _ in 0..50 {
        let qs: Vec<UnitQuaternion> = (0..4).map(|_| rng.small(1.0)).collect();
        let w = [3.5, 1.0, 1.0, 1.0];
        let m = median(&qs, Some(&w)).unwrap();
        assert!(m.angle_to(qs[0]) <= 2.0 * EPS64, "{}", m.angle_to(qs[0]));
        // Not only for dominant weight: the point is the median when the unit pulls of the others
        // sum to at most its weight; 3 unit pulls are at most 3 < 3.5.
        let u = median(&qs, None).unwrap();
        assert!(u.angle_to(qs[0]) > 1e-6);
    }
}

/// The heavy sweep behind the figures in the module docs:
/// `cargo test -p rotkit --all-features --test weights -- --ignored --nocapture`.
#[test]
#[ignore]
fn weighted_means_sweep() {
    let w64 = accuracy::<f64>(101, 100, EPS64);
    let w32 = accuracy::<f32>(102, 100, EPS32);
    println!(
        "sweep f64 worst (eps): chordal {:.2}, geodesic {:.2}, median {:.2}",
        w64[0], w64[1], w64[2]
    );
    println!(
        "sweep f32 worst (eps): chordal {:.2}, geodesic {:.2}, median {:.2}",
        w32[0], w32[1], w32[2]
    );
    for w in [w64, w32] {
        assert!(w.iter().all(|&x| x <= BAR), "{w:?}");
    }
}
