//! Accuracy of the batch kernels (`rotkit::batch`, on the instruction set `Isa::best()` picks:
//! AVX2 + FMA where the CPU has it) against the arbitrary-precision reference, f64 and f32, in
//! the measures of tests/accuracy.rs (eps = 2^-52 or 2^-23; bound 4): quaternions, the largest
//! component error over the better sign; matrices, the largest entry error; points,
//! `|x' - x'_ref| / |x|`; rotation vectors, `|v - v_ref| / |v_ref|`; Euler angles extracted
//! from a quaternion, the angle between the rotation of the printed angles (exactly) and the
//! input; the outer-product sum, `|M - M_ref|` per entry over the sum of the terms' magnitudes.
//! Inputs: random rotations and the hard ones (angles near 0 and near pi, w = 0; for matrix to
//! quaternion also the cube's rotations with signed zeros, diagonal ties and one-branch runs).
//!
//! The worst errors are printed (`cargo test -p rotkit --all-features --test batch_accuracy --
//! --nocapture`).

mod reference;

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use reference::{M3, Q, R, V3, mat_err, point_err, quat_err, rel_err};
use rotkit::batch::Isa;
use rotkit::{EulerConvention, Frame, Real, RotationMatrix, UnitQuaternion, Vector3};

const BOUND: f64 = 4.0;
const N: usize = 203; // chunks and a tail

fn eps_of<T: Real>() -> f64 {
    T::EPSILON.to_f64()
}

fn f4<T: Real>(q: UnitQuaternion<T>) -> [f64; 4] {
    q.to_wxyz().map(T::to_f64)
}
fn f3<T: Real>(v: Vector3<T>) -> [f64; 3] {
    v.to_array().map(T::to_f64)
}

// Random rotations; every third near identity (angles down to 1e-12) or near pi.
fn quats<T: Real>(rng: &mut StdRng) -> Vec<UnitQuaternion<T>> {
    (0..N)
        .map(|i| {
            let mut c = [0.0f64; 4];
            for x in &mut c {
                *x = rng.random_range(-1.0..1.0);
            }
            match i % 6 {
                0 => c[0] = 10f64.powf(rng.random_range(0.0..12.0)),
                3 => c[0] = 10f64.powf(-rng.random_range(0.0..12.0)),
                5 => c[0] = 0.0,
                _ => {}
            }
            let s = c.iter().map(|x| x * x).sum::<f64>().sqrt();
            UnitQuaternion::from_wxyz_unchecked(c.map(|x| T::from_f64(x / s)))
        })
        .collect()
}

fn points<T: Real>(rng: &mut StdRng) -> Vec<Vector3<T>> {
    (0..N)
        .map(|_| {
            let c = [(); 3].map(|_| T::from_f64(rng.random_range(-2.0..2.0)));
            Vector3::new(c[0], c[1], c[2])
        })
        .collect()
}

fn hard_matrices<T: Real>(rng: &mut StdRng) -> Vec<RotationMatrix<T>> {
    let mut v: Vec<[[f64; 3]; 3]> = Vec::new();
    for p in [
        [0, 1, 2],
        [1, 2, 0],
        [2, 0, 1],
        [0, 2, 1],
        [2, 1, 0],
        [1, 0, 2],
    ] {
        let odd = p != [0, 1, 2] && p != [1, 2, 0] && p != [2, 0, 1];
        for s in 0..8 {
            let sg = [0, 1, 2].map(|i| if s & (1 << i) != 0 { -1.0 } else { 1.0 });
            if (sg[0] * sg[1] * sg[2] < 0.0) != odd {
                continue; // a reflection
            }
            let (mut m, mut mz) = ([[0.0; 3]; 3], [[-0.0; 3]; 3]);
            for i in 0..3 {
                m[i][p[i]] = sg[i];
                mz[i][p[i]] = sg[i];
            }
            v.push(m);
            v.push(mz);
        }
    }
    let quat = |c: [f64; 4]| {
        let s = c.iter().map(|x| x * x).sum::<f64>().sqrt();
        UnitQuaternion::from_wxyz_unchecked(c.map(|x| x / s))
            .to_rotation_matrix()
            .to_rows()
    };
    for w in [0.0, 1e-17, -1e-17, 1e-9, 1e-300] {
        for _ in 0..4 {
            let c = [(); 3].map(|_| rng.random_range(-1.0..1.0));
            v.push(quat([w, c[0], c[1], c[2]]));
        }
    }
    // Ties of two diagonal entries (half turns about (1, 1, 0) and (0, 1, 1), and near them).
    for e in [0.0, 1e-9, 1e-17] {
        v.push(quat([e, 1.0, 1.0, 0.0]));
        v.push(quat([e, 0.0, 1.0, 1.0]));
        v.push(quat([e, 1.0, 0.0, 1.0]));
    }
    for k in 0..4 {
        for _ in 0..12 {
            let mut c = [(); 4].map(|_| rng.random_range(-0.3..0.3));
            c[k] = rng.random_range(0.8..1.0);
            v.push(quat(c));
        }
    }
    v.into_iter()
        .map(|m| RotationMatrix::from_rows_unchecked(m.map(|r| r.map(T::from_f64))))
        .collect()
}

fn exact_q<T: Real>(q: UnitQuaternion<T>) -> Q {
    Q::from_wxyz_f64(f4(q)).normalized()
}

fn exact_rotation(angles: [f64; 3], c: EulerConvention) -> Q {
    let ax: Vec<usize> = c.sequence.axes().iter().map(|a| a.index()).collect();
    let e = |i: usize| Q::about(ax[i], &R::from_f64(angles[i]));
    match c.frame {
        Frame::Intrinsic => e(0).mul(&e(1)).mul(&e(2)),
        Frame::Extrinsic => e(2).mul(&e(1)).mul(&e(0)),
    }
}

#[derive(Default)]
struct Worst(Vec<(&'static str, f64)>);

impl Worst {
    fn add(&mut self, k: &'static str, e: f64) {
        match self.0.iter_mut().find(|(n, _)| *n == k) {
            Some((_, w)) => *w = w.max(e),
            None => self.0.push((k, e)),
        }
    }
}

fn measure<T: Real>(seed: u64) -> Worst {
    let mut rng = StdRng::seed_from_u64(seed);
    let eps = eps_of::<T>();
    let isa = Isa::best();
    let qs = quats::<T>(&mut rng);
    let qs2 = quats::<T>(&mut rng);
    let ps = points::<T>(&mut rng);
    let eq: Vec<Q> = qs.iter().map(|q| exact_q(*q)).collect();
    let mut w = Worst::default();

    let mut out = vec![Vector3::ZERO; N];
    for (k, q) in qs.iter().take(5).enumerate() {
        isa.rotate_points_quat(*q, &ps, &mut out).unwrap();
        for (o, p) in out.iter().zip(&ps) {
            let x = V3::from_f64(f3(*p));
            w.add(
                "rotate_points_quat",
                point_err(f3(*o), &eq[k].rotate(&x), &x, eps),
            );
        }
        let r = q.to_rotation_matrix();
        isa.rotate_points_matrix(r, &ps, &mut out).unwrap();
        let m = M3::from_rows_f64(r.to_rows().map(|row| row.map(T::to_f64))).polar();
        for (o, p) in out.iter().zip(&ps) {
            let x = V3::from_f64(f3(*p));
            w.add(
                "rotate_points_matrix",
                point_err(f3(*o), &m.mul_vec(&x), &x, eps),
            );
        }
        let xyz: [Vec<T>; 3] = [0, 1, 2].map(|j| ps.iter().map(|p| p.to_array()[j]).collect());
        let mut soa: [Vec<T>; 3] = [(); 3].map(|_| vec![T::ZERO; N]);
        let [a, b, c] = &mut soa;
        isa.rotate_points_soa(r, [&xyz[0], &xyz[1], &xyz[2]], [a, b, c])
            .unwrap();
        for (i, p) in ps.iter().enumerate() {
            let x = V3::from_f64(f3(*p));
            let o = [soa[0][i], soa[1][i], soa[2][i]].map(T::to_f64);
            w.add("rotate_points_soa", point_err(o, &m.mul_vec(&x), &x, eps));
        }
    }
    isa.rotate_each(&qs, &ps, &mut out).unwrap();
    for i in 0..N {
        let x = V3::from_f64(f3(ps[i]));
        w.add(
            "rotate_each",
            point_err(f3(out[i]), &eq[i].rotate(&x), &x, eps),
        );
    }
    let mut oq = vec![UnitQuaternion::IDENTITY; N];
    isa.compose(&qs, &qs2, &mut oq).unwrap();
    for i in 0..N {
        let e = eq[i].mul(&exact_q(qs2[i]));
        w.add("compose", quat_err(f4(oq[i]), &e, eps));
    }
    let mut om = vec![RotationMatrix::identity(); N];
    isa.quat_to_matrix(&qs, &mut om).unwrap();
    for i in 0..N {
        let rows = om[i].to_rows().map(|row| row.map(T::to_f64));
        w.add("quat_to_matrix", mat_err(rows, &eq[i].to_matrix(), eps));
    }
    isa.matrix_to_quat(&om, &mut oq).unwrap();
    for i in 0..N {
        let m = M3::from_rows_f64(om[i].to_rows().map(|row| row.map(T::to_f64)));
        w.add(
            "matrix_to_quat",
            quat_err(f4(oq[i]), &Q::from_matrix_nearest(&m), eps),
        );
    }
    // Shepperd's hard cases on the batch path: the 24 rotations of the cube (half and third
    // turns, ties of the trace and the diagonal) with +0 and -0 zeros, half turns and near half
    // turns about random axes, two-entry ties, and runs of four or more in one branch.
    let hard = hard_matrices::<T>(&mut rng);
    let mut oh = vec![UnitQuaternion::IDENTITY; hard.len()];
    isa.matrix_to_quat(&hard, &mut oh).unwrap();
    for (o, r) in oh.iter().zip(&hard) {
        let m = M3::from_rows_f64(r.to_rows().map(|row| row.map(T::to_f64)));
        w.add(
            "matrix_to_quat (hard)",
            quat_err(f4(*o), &Q::from_matrix_nearest(&m), eps),
        );
    }
    let vs: Vec<Vector3<T>> = qs.iter().map(|q| q.log()).collect();
    isa.exp(&vs, &mut oq).unwrap();
    for i in 0..N {
        let e = Q::from_rotation_vector(&V3::from_f64(f3(vs[i])));
        w.add("exp", quat_err(f4(oq[i]), &e, eps));
    }
    isa.log(&qs, &mut out).unwrap();
    for i in 0..N {
        let o = f3(out[i]);
        let e = rel_err(o, &eq[i].log(), eps).min(rel_err(o, &eq[i].log_other_sign(), eps));
        w.add("log", e);
    }
    // All 24 conventions, on the random and hard rotations and on rotations next to and at
    // each convention's lock (middle angles within 1e-k of 0, pi or +-pi/2: the AVX2 kernel's
    // masked lanes); angles to quaternions also on angles of many turns (the vectorised
    // sin_cos's reduction).
    for s in [
        "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
    ] {
        for c in [s.to_string(), s.to_lowercase()] {
            let c: EulerConvention = c.parse().unwrap();
            let lock = if c.sequence.is_proper() {
                [0.0, std::f64::consts::PI]
            } else {
                [-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2]
            };
            let near: Vec<UnitQuaternion<T>> = (0..N)
                .map(|i| {
                    let mut a = [(); 3].map(|_| rng.random_range(-3.0..3.0));
                    a[1] = lock[i % 2] + [0.0, 1e-3, -1e-8, 1e-15, -1e-30][(i / 2) % 5];
                    UnitQuaternion::from_wxyz_unchecked(
                        exact_rotation(a, c)
                            .normalized()
                            .to_wxyz_f64()
                            .map(T::from_f64),
                    )
                })
                .collect();
            for input in [&qs, &near] {
                let mut angles = vec![[T::ZERO; 3]; N];
                isa.euler_from_quat(input, c, &mut angles).unwrap();
                for i in 0..N {
                    let back = exact_rotation(angles[i].map(T::to_f64), c);
                    let e = f(&back.angle_between(&exact_q(input[i]))) / eps;
                    w.add("euler_from_quat", e);
                }
                let turns: Vec<[T; 3]> = angles
                    .iter()
                    .enumerate()
                    .map(|(i, a)| {
                        let k = [0.0, 1.0, -3.0, 1000.0][i % 4] * 2.0 * std::f64::consts::TAU;
                        a.map(|x| T::from_f64(x.to_f64() + k))
                    })
                    .collect();
                for a in [&angles, &turns] {
                    isa.euler_to_quat(a, c, &mut oq).unwrap();
                    for i in 0..N {
                        let e = exact_rotation(a[i].map(T::to_f64), c);
                        w.add("euler_to_quat", quat_err(f4(oq[i]), &e, eps));
                    }
                }
            }
        }
    }
    let ts: Vec<T> = (0..N)
        .map(|_| T::from_f64(rng.random_range(-0.5..1.5)))
        .collect();
    for k in 0..4 {
        let (a, b) = (qs[k], qs2[k]);
        isa.slerp(a, b, &ts, &mut oq).unwrap();
        let (ea, eb) = (exact_q(a), exact_q(b));
        let eb = if ea.dot(&eb).is_negative() {
            eb.neg()
        } else {
            eb
        };
        let v = ea.conj().mul(&eb).log();
        for (o, t) in oq.iter().zip(&ts) {
            let e = ea.mul(&Q::from_rotation_vector(&v.scale(&R::from_f64(t.to_f64()))));
            w.add("slerp", quat_err(f4(*o), &e, eps));
        }
    }
    let weights: Vec<T> = (0..N)
        .map(|_| T::from_f64(rng.random_range(0.0..2.0)))
        .collect();
    for wts in [None, Some(&weights[..])] {
        let m = isa.outer_product_sum(&qs, wts).unwrap();
        for i in 0..4 {
            for j in 0..4 {
                let (mut s, mut mag) = (R::zero(), R::zero());
                for (k, q) in qs.iter().enumerate() {
                    let a = f4(*q);
                    let wk = R::from_f64(wts.map_or(1.0, |w| w[k].to_f64()));
                    let t = wk * R::from_f64(a[i]) * R::from_f64(a[j]);
                    mag = mag + t.abs();
                    s = s + t;
                }
                let d = (R::from_f64(m[i][j].to_f64()) - s).abs() / mag;
                w.add("outer_product_sum", f(&d) / eps);
            }
        }
    }
    w
}

fn f(x: &R) -> f64 {
    x.to_f64()
}

#[test]
fn batch_kernels_within_the_bound() {
    for (name, worst) in [("f64", measure::<f64>(11)), ("f32", measure::<f32>(12))] {
        println!("batch accuracy ({name}, {:?}), worst in eps:", Isa::best());
        for (k, e) in &worst.0 {
            println!("  {k:22} {e:.3}");
        }
        for (k, e) in &worst.0 {
            assert!(*e <= BOUND, "{name} {k}: {e:.3} eps > {BOUND}");
        }
        assert_eq!(worst.0.len(), 14, "every kernel measured");
    }
}
