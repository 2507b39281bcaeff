//! The batch kernels against the scalar functions, on both instruction sets, f64 and f32, at
//! lengths that exercise the chunk tails, on random and adversarial inputs: `Isa::Portable`
//! bit for bit; `Isa::Avx2Fma` (fused multiply-adds in the point rotations and products,
//! one rounding where the scalar code rounds twice) within `near`'s bound of the scalar
//! result, and bit for bit where it keeps the scalar operations (quaternion to matrix and back, Euler
//! extraction, f64 log; exp and Euler to quaternion, whose vectorised `sin_cos` is not libm's,
//! and f32 log, computed in f64, are near).

use proptest::prelude::*;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rotkit::batch::Isa;
use rotkit::{
    Error, EulerAngles, EulerConvention, Real, RotationMatrix, UnitQuaternion, UnitVector3, Vector3,
};

const LENGTHS: [usize; 8] = [0, 1, 3, 7, 8, 9, 17, 1025];

fn isas() -> Vec<Isa> {
    let mut v = vec![Isa::Portable];
    if Isa::Avx2Fma.is_available() {
        v.push(Isa::Avx2Fma);
    }
    v
}

fn t<T: Real>(x: f64) -> T {
    T::from_f64(x)
}

// Random and adversarial quaternions: exact quarter and half turns, tiny and near-pi angles,
// w = 0, negative w (non-canonical sign), subnormal components, slightly non-unit storage.
fn quats<T: Real>(rng: &mut StdRng, n: usize) -> Vec<UnitQuaternion<T>> {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let special: [[f64; 4]; 10] = [
        [1.0, 0.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, -1.0, 0.0],
        [h, h, 0.0, 0.0],
        [h, 0.0, 0.0, -h],
        [1.0, 1e-300, -1e-310, 5e-324],
        [1e-17, 0.6, 0.0, -0.8],
        [-0.5, 0.5, -0.5, 0.5],
        [1.0 + 4.0 * f64::EPSILON, 0.0, 0.0, 0.0],
    ];
    (0..n)
        .map(|i| {
            let c = if i % 5 == 4 {
                special[(i / 5) % special.len()]
            } else {
                let mut c = [0.0f64; 4];
                for x in &mut c {
                    *x = rng.random_range(-1.0..1.0);
                }
                let s = c.iter().map(|x| x * x).sum::<f64>().sqrt();
                c.map(|x| x / s)
            };
            UnitQuaternion::from_wxyz_unchecked(c.map(t::<T>))
        })
        .collect()
}

fn points<T: Real>(rng: &mut StdRng, n: usize) -> Vec<Vector3<T>> {
    (0..n)
        .map(|i| {
            let scale = match i % 7 {
                0 => 1e-300,
                1 => 1e30,
                2 => 0.0,
                _ => 1.0,
            };
            let c = [(); 3].map(|_| rng.random_range(-1.0..1.0) * scale);
            Vector3::new(t(c[0]), t(c[1]), t(c[2]))
        })
        .collect()
}

fn bits3<T: Real>(v: Vector3<T>) -> [u64; 3] {
    v.to_array().map(|x| x.to_f64().to_bits())
}

fn bits4<T: Real>(q: UnitQuaternion<T>) -> [u64; 4] {
    q.to_wxyz().map(|x| x.to_f64().to_bits())
}

fn bits9<T: Real>(r: RotationMatrix<T>) -> [[u64; 3]; 3] {
    r.to_rows().map(|row| row.map(|x| x.to_f64().to_bits()))
}

/// Asserts `got` within `4 eps m + 16 tiny` of `want` per component (`m` the magnitude of the
/// exact value, `tiny` the smallest subnormal) or bit for bit on the portable path. Why 4 eps:
/// the scalar functions' rounding error in these kernels (at most two or three roundings of
/// terms bounded by `m`, each `eps / 2` relative) is below `2 eps m`, and the FMA kernels'
/// is no larger (fewer roundings), so the two differ by less than `4 eps m`; the 16 tiny
/// covers products that underflow into the subnormals. Returns the largest difference in
/// units of `eps m`, for the measured figure.
fn near<T: Real>(isa: Isa, got: &[T], want: &[T], m: f64, ctx: &str) -> f64 {
    let eps = T::EPSILON.to_f64();
    let tiny = T::MIN_POSITIVE.to_f64() * eps;
    let mut worst = 0.0f64;
    for (g, w) in got.iter().zip(want) {
        let (g, w) = (g.to_f64(), w.to_f64());
        if isa == Isa::Portable {
            assert_eq!(
                g.to_bits(),
                w.to_bits(),
                "{ctx}: {g:e} vs {w:e}, bits differ"
            );
        } else {
            let d = (g - w).abs();
            assert!(
                d <= 4.0 * eps * m + 16.0 * tiny,
                "{ctx}: {g:e} vs {w:e}: {:.2} eps from the scalar",
                d / (eps * m)
            );
            if m > 0.0 {
                worst = worst.max(d / (eps * m));
            }
        }
    }
    worst
}

fn norm<T: Real>(p: Vector3<T>) -> f64 {
    // Scaled by the largest component, so that tiny points do not underflow to a zero norm.
    let c = p.to_array().map(T::to_f64);
    let s = c.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    if s == 0.0 {
        return 0.0;
    }
    s * c.iter().map(|x| (x / s) * (x / s)).sum::<f64>().sqrt()
}

fn check_arithmetic<T: Real>(seed: u64) -> f64 {
    let mut worst = 0.0f64;
    let mut rng = StdRng::seed_from_u64(seed);
    for &n in &LENGTHS {
        let qs = quats::<T>(&mut rng, n);
        let qs2 = quats::<T>(&mut rng, n);
        let ps = points::<T>(&mut rng, n);
        let q = qs.get(n / 2).copied().unwrap_or(UnitQuaternion::IDENTITY);
        let r = q.to_rotation_matrix();
        for isa in isas() {
            let ctx = |k: &str, i: usize| format!("{k}, {isa:?}, n = {n}, element {i}");
            let mut out = vec![Vector3::ZERO; n];
            isa.rotate_points_quat(q, &ps, &mut out).unwrap();
            for (i, (o, p)) in out.iter().zip(&ps).enumerate() {
                let (g, w) = (o.to_array(), (r * *p).to_array());
                let d = near(isa, &g, &w, norm(*p), &ctx("rotate_points_quat", i));
                worst = worst.max(d);
            }
            let mut out = vec![Vector3::ZERO; n];
            isa.rotate_points_matrix(r, &ps, &mut out).unwrap();
            for (i, (o, p)) in out.iter().zip(&ps).enumerate() {
                let (g, w) = (o.to_array(), r.rotate(*p).to_array());
                worst = worst.max(near(isa, &g, &w, norm(*p), &ctx("rotate_points", i)));
            }
            let (x, y, z): (Vec<T>, Vec<T>, Vec<T>) = (
                ps.iter().map(|p| p.x).collect(),
                ps.iter().map(|p| p.y).collect(),
                ps.iter().map(|p| p.z).collect(),
            );
            let (mut a, mut b, mut c) = (vec![T::ZERO; n], vec![T::ZERO; n], vec![T::ZERO; n]);
            isa.rotate_points_soa(r, [&x, &y, &z], [&mut a, &mut b, &mut c])
                .unwrap();
            for (i, p) in ps.iter().enumerate() {
                let o = Vector3::new(a[i], b[i], c[i]);
                let (g, w) = (o.to_array(), (r * *p).to_array());
                let d = near(isa, &g, &w, norm(*p), &ctx("rotate_points_soa", i));
                worst = worst.max(d);
            }
            let mut out = vec![Vector3::ZERO; n];
            isa.rotate_each(&qs, &ps, &mut out).unwrap();
            for (i, o) in out.iter().enumerate() {
                // |q|^2 |p|: the stored quaternions are within a few eps of unit length.
                let w = qs[i].rotate(ps[i]);
                let d = near(
                    isa,
                    &o.to_array(),
                    &w.to_array(),
                    norm(ps[i]),
                    &ctx("rotate_each", i),
                );
                worst = worst.max(d);
            }
            let mut out = vec![UnitQuaternion::IDENTITY; n];
            isa.compose(&qs, &qs2, &mut out).unwrap();
            for (i, o) in out.iter().enumerate() {
                let w = (qs[i] * qs2[i]).to_wxyz();
                worst = worst.max(near(isa, &o.to_wxyz(), &w, 1.0, &ctx("compose", i)));
            }
            let mut out = vec![RotationMatrix::identity(); n];
            isa.quat_to_matrix(&qs, &mut out).unwrap();
            for (i, o) in out.iter().enumerate() {
                assert_eq!(
                    bits9(*o),
                    bits9(qs[i].to_rotation_matrix()),
                    "{}",
                    ctx("quat_to_matrix", i)
                );
            }
        }
    }
    worst
}

// The measured largest difference is printed (`cargo test --test batch -- --nocapture`).
#[test]
fn arithmetic_kernels_near_scalar_f64() {
    let w = check_arithmetic::<f64>(1);
    println!("f64: FMA kernels within {w:.2} eps (of the magnitude) of the scalar results");
}

#[test]
fn arithmetic_kernels_near_scalar_f32() {
    let w = check_arithmetic::<f32>(2);
    println!("f32: FMA kernels within {w:.2} eps (of the magnitude) of the scalar results");
}

#[test]
fn the_simd_path_is_exercised_where_the_cpu_has_it() {
    // On x86_64 with AVX2 and FMA the best set is that one (so the tests above ran both).
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
        assert_eq!(Isa::best(), Isa::Avx2Fma);
    }
    assert!(Isa::best().is_available());
    assert_eq!(Isa::Portable.active(), Isa::Portable);
}

fn conventions() -> Vec<EulerConvention> {
    // All 24: Tait-Bryan and proper, intrinsic and extrinsic.
    let mut v = Vec::new();
    for s in [
        "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
    ] {
        v.push(s.parse().unwrap());
        v.push(s.to_lowercase().parse().unwrap());
    }
    v
}

// Euler inputs that take each lane path: random triples, exact and near locks for every
// convention (middle angles 0, pi, +-pi/2 and within 1e-k of them: the scalar's hypot and
// lock treatment, which the AVX2 kernel's mask must hand back), and angles beyond the
// vectorised sin_cos's range (2^21 and more) or of many turns.
fn euler_inputs<T: Real>(rng: &mut StdRng, n: usize, c: EulerConvention) -> Vec<[T; 3]> {
    let proper = c.sequence.is_proper();
    (0..n)
        .map(|i| {
            let mut a = [(); 3].map(|_| rng.random_range(-3.2..3.2));
            match i % 6 {
                1 => {
                    let lock = if proper {
                        [0.0, std::f64::consts::PI][i % 2]
                    } else {
                        [-1.0, 1.0][i % 2] * std::f64::consts::FRAC_PI_2
                    };
                    a[1] = lock + [0.0, 1e-9, -1e-17, 1e-160, -1e-300][(i / 2) % 5];
                }
                3 => a[i % 3] *= [1e7, 3e6, 1e300, 1e-300][(i / 3) % 4],
                _ => {}
            }
            a.map(t::<T>)
        })
        .collect()
}

fn check_transcendental<T: Real>(seed: u64) {
    let mut rng = StdRng::seed_from_u64(seed);
    for &n in &LENGTHS {
        let qs = quats::<T>(&mut rng, n);
        let ps = points::<T>(&mut rng, n);
        // Rotation vectors of every length class: the logs (|v| <= pi), longer ones (the
        // scalar's double-length path), tiny and huge ones.
        let vs: Vec<Vector3<T>> = qs
            .iter()
            .zip(&ps)
            .enumerate()
            .map(|(i, (q, p))| match i % 3 {
                0 => q.log(),
                1 => q.log() * t::<T>(1.0 + (i % 7) as f64 * 0.5),
                _ => *p,
            })
            .collect();
        let rs: Vec<_> = qs.iter().map(|q| q.to_rotation_matrix()).collect();
        for isa in isas() {
            let ctx = format!("{isa:?} n = {n}");
            let mut out = vec![UnitQuaternion::IDENTITY; n];
            isa.matrix_to_quat(&rs, &mut out).unwrap();
            for (o, r) in out.iter().zip(&rs) {
                assert_eq!(bits4(*o), bits4(r.to_quaternion()));
            }
            // exp: the AVX2 kernel's sin_cos is not libm's, so near (4 eps, unit components).
            let mut out = vec![UnitQuaternion::IDENTITY; n];
            isa.exp(&vs, &mut out).unwrap();
            for (o, v) in out.iter().zip(&vs) {
                let e = UnitQuaternion::exp(*v);
                near(
                    isa,
                    &o.to_wxyz(),
                    &e.to_wxyz(),
                    1.0,
                    &format!("exp {ctx} {v:?}"),
                );
            }
            // log: bit for bit at f64 (its atan2 is the scalar's); f32 is computed in f64 and
            // rounded once, so near (4 eps of |v|).
            let mut out = vec![Vector3::ZERO; n];
            isa.log(&qs, &mut out).unwrap();
            for (o, q) in out.iter().zip(&qs) {
                let e = q.log();
                if isa == Isa::Portable || T::EPSILON.to_f64() == f64::EPSILON {
                    assert_eq!(bits3(*o), bits3(e), "log {ctx} {q:?}");
                } else {
                    let m = norm(e);
                    near(
                        isa,
                        &o.to_array(),
                        &e.to_array(),
                        m,
                        &format!("log {ctx} {q:?}"),
                    );
                }
            }
            for c in conventions() {
                // Extraction: bit for bit on every instruction set (the AVX2 kernel is the
                // scalar's operations; its special lanes are the scalar function).
                let mut angles = vec![[T::ZERO; 3]; n];
                isa.euler_from_quat(&qs, c, &mut angles).unwrap();
                for i in 0..n {
                    let e = EulerAngles::from_quaternion(qs[i], c);
                    assert_eq!(
                        angles[i].map(|x| x.to_f64().to_bits()),
                        e.angles().map(|x| x.to_f64().to_bits()),
                        "euler_from_quat {c} {ctx} {:?}",
                        qs[i]
                    );
                }
                let ins = euler_inputs::<T>(&mut rng, n, c);
                let locked: Vec<_> = ins
                    .iter()
                    .map(|a| EulerAngles::new(*a, c).to_quaternion())
                    .collect();
                isa.euler_from_quat(&locked, c, &mut angles).unwrap();
                for i in 0..n {
                    let e = EulerAngles::from_quaternion(locked[i], c);
                    assert_eq!(
                        angles[i].map(|x| x.to_f64().to_bits()),
                        e.angles().map(|x| x.to_f64().to_bits()),
                        "euler_from_quat {c} {ctx} {:?} (from {:?})",
                        locked[i],
                        ins[i]
                    );
                }
                // Angles to quaternions: near (the AVX2 sin_cos), unit components.
                let mut back = vec![UnitQuaternion::IDENTITY; n];
                isa.euler_to_quat(&ins, c, &mut back).unwrap();
                for i in 0..n {
                    let e = EulerAngles::new(ins[i], c).to_quaternion();
                    near(
                        isa,
                        &back[i].to_wxyz(),
                        &e.to_wxyz(),
                        1.0,
                        &format!("euler_to_quat {c} {ctx} {:?}", ins[i]),
                    );
                }
            }
        }
    }
}

#[test]
fn transcendental_kernels_agree_with_scalar() {
    check_transcendental::<f64>(3);
    check_transcendental::<f32>(4);
}

// The batch slerp hoists the pair's terms; it follows the scalar slerp's steps, so it agrees with
// it to the last bits (asserted within 2 eps per component, so that a rewrite of the scalar
// formula with a different rounding still passes while a wrong one fails), and exactly at the
// ends.
fn check_slerp<T: Real>(seed: u64) {
    let mut rng = StdRng::seed_from_u64(seed);
    let eps = T::EPSILON.to_f64();
    for &n in &LENGTHS {
        let qs = quats::<T>(&mut rng, 6);
        let mut ts: Vec<T> = (0..n)
            .map(|i| match i % 9 {
                0 => T::ZERO,
                1 => T::ONE,
                2 => T::HALF,
                3 => t(-3.5),
                4 => t(1e300_f64.min(T::MAX.to_f64())),
                5 => t(0.5 + 1e-9),
                _ => t(rng.random_range(-0.5..1.5)),
            })
            .collect();
        ts.reverse();
        for w in qs.windows(2) {
            let (a, b) = (w[0], w[1]);
            for isa in isas() {
                let mut out = vec![UnitQuaternion::IDENTITY; n];
                isa.slerp(a, b, &ts, &mut out).unwrap();
                for (o, &ti) in out.iter().zip(&ts) {
                    let s = a.slerp(b, ti);
                    let d = o
                        .to_wxyz()
                        .iter()
                        .zip(s.to_wxyz())
                        .map(|(x, y)| (x.to_f64() - y.to_f64()).abs())
                        .fold(0.0, f64::max);
                    assert!(d <= 2.0 * eps, "slerp t = {ti}: {d:e} from the scalar");
                    if ti == T::ZERO || ti == T::ONE {
                        assert_eq!(bits4(*o), bits4(s));
                    }
                }
            }
        }
    }
}

#[test]
fn slerp_many_times_equals_scalar() {
    check_slerp::<f64>(5);
    check_slerp::<f32>(6);
}

// The outer-product sum against the same sum in a wider type (f32 inputs summed in f64 is
// exact to about 2^-50 relative of the terms): within 2 eps of the result plus n eps^2 of the
// terms, the compensated bound.
#[test]
fn outer_product_sum_is_compensated() {
    let mut rng = StdRng::seed_from_u64(7);
    for &n in &LENGTHS {
        let qs = quats::<f32>(&mut rng, n);
        let w: Vec<f32> = (0..n).map(|_| rng.random_range(0.0..3.0)).collect();
        for weights in [None, Some(&w[..])] {
            let mut exact = [[0.0f64; 4]; 4];
            let mut mag = [[0.0f64; 4]; 4];
            for (k, q) in qs.iter().enumerate() {
                let a = q.to_wxyz();
                let wk = weights.map_or(1.0, |w| w[k]);
                for i in 0..4 {
                    for j in 0..4 {
                        // The rounded f32 term, as the kernel forms it, then summed exactly.
                        let term = wk * a[i.min(j)] * a[i.max(j)];
                        exact[i][j] += f64::from(term);
                        mag[i][j] += f64::from(term).abs();
                    }
                }
            }
            let eps = f64::from(f32::EPSILON);
            let mut results = Vec::new();
            for isa in isas() {
                let m = isa.outer_product_sum(&qs, weights).unwrap();
                for i in 0..4 {
                    for j in 0..4 {
                        let d = (f64::from(m[i][j]) - exact[i][j]).abs();
                        let bound = 2.0 * eps * exact[i][j].abs()
                            + 4.0 * (n as f64) * eps * eps * mag[i][j]
                            + 1e-40;
                        assert!(d <= bound, "{isa:?} n = {n} [{i}][{j}]: {d:e} > {bound:e}");
                        assert_eq!(m[i][j], m[j][i]);
                    }
                }
                results.push(m);
            }
            // Both instruction sets run the same operations: the same bits.
            assert!(results.windows(2).all(|w| w[0] == w[1]));
        }
    }
}

#[test]
fn lengths_must_match() {
    let q = UnitQuaternion::<f64>::IDENTITY;
    let mut out = vec![Vector3::ZERO; 2];
    for isa in isas() {
        let e = isa
            .rotate_points_quat(q, &[Vector3::X; 3], &mut out)
            .unwrap_err();
        assert_eq!(
            e,
            Error::WrongLength {
                what: "batch output or second input (counted in elements)",
                expected: 3,
                got: 2
            }
        );
        assert!(isa.compose(&[q; 2], &[q; 3], &mut [q; 2]).is_err());
        assert!(
            isa.rotate_each(&[q; 2], &[Vector3::X; 2], &mut [Vector3::X; 1])
                .is_err()
        );
        assert!(isa.outer_product_sum(&[q; 2], Some(&[1.0])).is_err());
        let (a, b) = ([0.0; 2], [0.0; 3]);
        let (mut c, mut d, mut e) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        let r = RotationMatrix::identity();
        assert!(
            isa.rotate_points_soa(r, [&a, &a, &b], [&mut c, &mut d, &mut e])
                .is_err()
        );
        assert_eq!(out, vec![Vector3::ZERO; 2], "nothing written on an error");
    }
}

proptest! {
    // Any rotation, any points, any length: the batch rotation is the scalar one, and rotating
    // back with the inverse batch recovers the points to a few eps.
    #[test]
    fn batch_rotation_round_trip(
        axis in prop::array::uniform3(-1.0f64..1.0),
        angle in -10.0f64..10.0,
        pts in prop::collection::vec(prop::array::uniform3(-1e3f64..1e3), 0..40),
    ) {
        let Ok(u) = UnitVector3::new(axis[0], axis[1], axis[2]) else { return Ok(()); };
        let q = UnitQuaternion::from_axis_angle(u, angle);
        let ps: Vec<Vector3> = pts.iter().map(|p| Vector3::from_array(*p)).collect();
        let mut a = vec![Vector3::ZERO; ps.len()];
        let mut b = vec![Vector3::ZERO; ps.len()];
        Isa::best().rotate_points_quat(q, &ps, &mut a).unwrap();
        Isa::Portable.rotate_points_quat(q.inverse(), &a, &mut b).unwrap();
        for (p, back) in ps.iter().zip(&b) {
            prop_assert!((*p - *back).norm() <= 8.0 * f64::EPSILON * p.norm().max(1e-300));
        }
    }
}

// Outputs of 2 MiB or more are streamed (non-temporal stores after an aligning lead): long
// slices, at every offset of the output from its allocation's alignment, against the scalar.
fn check_streamed<T: Real>(seed: u64) {
    let mut rng = StdRng::seed_from_u64(seed);
    let n = 200_003; // past 2 MiB of f32 points (12 bytes each), and a tail
    let qs = quats::<T>(&mut rng, n);
    let qs2 = quats::<T>(&mut rng, n);
    let ps = points::<T>(&mut rng, n);
    let isa = Isa::best();
    let r = qs[7].to_rotation_matrix();
    for off in 0..3 {
        let ctx = |k: &str, i: usize| format!("{k} streamed, offset {off}, element {i}");
        let mut buf = vec![Vector3::ZERO; n + off];
        isa.rotate_points_matrix(r, &ps, &mut buf[off..]).unwrap();
        for (i, (o, p)) in buf[off..].iter().zip(&ps).enumerate() {
            let (g, w) = (o.to_array(), (r * *p).to_array());
            near(isa, &g, &w, norm(*p), &ctx("rotate_points", i));
        }
        isa.rotate_each(&qs, &ps, &mut buf[off..]).unwrap();
        for (i, o) in buf[off..].iter().enumerate() {
            let w = qs[i].rotate(ps[i]).to_array();
            near(isa, &o.to_array(), &w, norm(ps[i]), &ctx("rotate_each", i));
        }
        let mut qbuf = vec![UnitQuaternion::IDENTITY; n + off];
        isa.compose(&qs, &qs2, &mut qbuf[off..]).unwrap();
        for (i, o) in qbuf[off..].iter().enumerate() {
            let w = (qs[i] * qs2[i]).to_wxyz();
            near(isa, &o.to_wxyz(), &w, 1.0, &ctx("compose", i));
        }
    }
}

#[test]
fn streamed_outputs_near_scalar() {
    check_streamed::<f64>(3);
    check_streamed::<f32>(4);
}

// Matrices for Shepperd's branch: the 24 rotations of the cube (exact half and third turns,
// every tie of the trace and the diagonal), the same with their zeros negated (-0 entries),
// half turns and near-half turns about random axes, ties of two diagonal entries, random
// rotations, and lanes the scalar treats specially or that are not finite (NaN, inf, entries
// whose squared norm overflows).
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
            let mut m = [[0.0; 3]; 3];
            let mut mz = [[-0.0; 3]; 3];
            for i in 0..3 {
                m[i][p[i]] = sg[i];
                mz[i][p[i]] = sg[i];
            }
            v.push(m);
            v.push(mz);
        }
    }
    let h = std::f64::consts::FRAC_1_SQRT_2;
    for w in [0.0, 1e-17, -1e-17, 1e-9, 1e-300, 0.3] {
        for _ in 0..4 {
            let mut c = [w, 0.0, 0.0, 0.0];
            for x in &mut c[1..] {
                *x = rng.random_range(-1.0..1.0);
            }
            let s = c[1..].iter().map(|x| x * x).sum::<f64>().sqrt();
            let c = [c[0], c[1] / s, c[2] / s, c[3] / s];
            v.push(
                UnitQuaternion::from_wxyz_unchecked(c)
                    .to_rotation_matrix()
                    .to_rows(),
            );
        }
    }
    // Runs of twelve in one branch each (the kernel's path for four lanes that agree).
    for k in 0..4 {
        for _ in 0..12 {
            let mut c = [(); 4].map(|_| rng.random_range(-0.3..0.3));
            c[k] = rng.random_range(0.8..1.0) * [1.0, -1.0][rng.random_range(0..2)];
            let s = c.iter().map(|x| x * x).sum::<f64>().sqrt();
            v.push(
                UnitQuaternion::from_wxyz_unchecked(c.map(|x| x / s))
                    .to_rotation_matrix()
                    .to_rows(),
            );
        }
    }
    // m00 = m11 (a half turn about (1, 1, 0) / sqrt 2), m11 = m22, and a quarter turn.
    v.push([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]);
    v.push([[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]);
    v.push([[1.0, 0.0, 0.0], [0.0, 0.0, -h], [0.0, h, 0.0]]);
    let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e200];
    for (k, b) in bad.into_iter().enumerate() {
        for e in [0, 4, 5, 8] {
            let mut m = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
            m[e / 3][e % 3] = b;
            if k == 3 {
                m[(e + 1) % 3][(e + 2) % 3] = -b;
            }
            v.push(m);
        }
    }
    let hard = v.len();
    (0..1025 + hard)
        .map(|i| {
            let m = if i < hard {
                v[i]
            } else {
                let mut c = [0.0f64; 4];
                for x in &mut c {
                    *x = rng.random_range(-1.0..1.0);
                }
                let s = c.iter().map(|x| x * x).sum::<f64>().sqrt();
                UnitQuaternion::from_wxyz_unchecked(c.map(|x| x / s))
                    .to_rotation_matrix()
                    .to_rows()
            };
            RotationMatrix::from_rows_unchecked(m.map(|r| r.map(t::<T>)))
        })
        .collect()
}

fn check_matrix_to_quat<T: Real>(seed: u64) {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut rs = hard_matrices::<T>(&mut rng);
    // Every hard matrix in every lane position and in the tail.
    let k = rs.len() - 1025;
    rs.rotate_left(k / 2);
    let want: Vec<_> = rs.iter().map(|r| bits4(r.to_quaternion())).collect();
    for isa in isas() {
        for start in 0..4 {
            for n in (0..=1025).filter(|n| start == 0 || n % 64 < 9) {
                let src = &rs[start..start + n];
                let mut out = vec![UnitQuaternion::IDENTITY; n];
                isa.matrix_to_quat(src, &mut out).unwrap();
                for (i, o) in out.iter().enumerate() {
                    assert_eq!(
                        bits4(*o),
                        want[start + i],
                        "{isa:?} n = {n} start = {start} i = {i} {:?}",
                        src[i].to_rows()
                    );
                }
            }
        }
    }
}

#[test]
fn matrix_to_quat_equals_scalar_f64() {
    check_matrix_to_quat::<f64>(11);
}

#[test]
fn matrix_to_quat_equals_scalar_f32() {
    check_matrix_to_quat::<f32>(12);
}
