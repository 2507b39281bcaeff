//! The SE(3) uses against the arbitrary-precision reference (192 bits, tests/reference): the
//! screw interpolation `sclerp` and the bi-invariant mean, on relative angles `10^-k` and
//! `pi - 10^-k`, translations from 1e-150 to 1e150, and nearly pure translations (tiny angles
//! with large translations); f64 and f32 (translations 1e-30 to 1e30, angles to pi - 1e-7).
//!
//! Measures (units of eps = 2^-52 for f64, 2^-23 for f32):
//! - rotations (quaternions): the largest component error, over the sign;
//! - `sclerp`'s translation: the error over the size of the terms added, `|t_a| + |R_a t_s|`
//!   (`t_s` the step's translation), the points measure;
//! - the mean's translation: the error over the largest input translation (the data's scale;
//!   the mean itself may be near zero by cancellation).
//!
//! The reference takes the exact bits of the inputs (each quaternion normalised exactly).
//! The bar is 4 eps on the hard inputs; the measured worst errors are printed by
//! `cargo test -p rotkit --all-features --test se3_uses_accuracy -- --nocapture`.

#[allow(clippy::needless_range_loop)]
mod reference;
#[allow(dead_code)]
#[path = "reference/se3.rs"]
mod se3_ref;

use reference::{R, V3, quat_err};
use rotkit::rigid::interpolate::sclerp;
use rotkit::rigid::mean::bi_invariant_mean;
use rotkit::{Displacement3, Real, Twist3, UnitQuaternion, Vector3};
use se3_ref::{mean_ref, sclerp_ref};
use std::f64::consts::PI;

fn v3<T: Real>(v: Vector3<T>) -> V3 {
    V3::from_f64(v.to_array().map(|x| x.to_f64()))
}

fn q_arr<T: Real>(q: UnitQuaternion<T>) -> [f64; 4] {
    q.to_wxyz().map(|x| x.to_f64())
}

fn vt<T: Real>(x: f64, y: f64, z: f64) -> Vector3<T> {
    Vector3::new(T::from_f64(x), T::from_f64(y), T::from_f64(z))
}

fn err_over<T: Real>(out: Vector3<T>, r: &V3, scale: &R, eps: f64) -> f64 {
    if !out.is_finite() {
        return f64::INFINITY;
    }
    let d = v3(out).sub(r).norm();
    if scale.is_zero() {
        return if d.is_zero() { 0.0 } else { f64::INFINITY };
    }
    (d / scale).to_f64() / eps
}

fn hard_angles(max_k: i32) -> Vec<f64> {
    let mut a = vec![1.0, 2.0, 3.0, PI / 2.0];
    for k in [1, 3, 6, 9, 12, 15, 17].into_iter().filter(|&k| k <= max_k) {
        let e = 10f64.powi(-k);
        a.push(e);
        a.push(PI - e);
    }
    a
}

fn scales(max_exp: i32) -> Vec<f64> {
    [-150, -30, 0, 30, 150]
        .into_iter()
        .filter(|e: &i32| e.abs() <= max_exp)
        .map(|e| 10f64.powi(e))
        .collect()
}

struct Worst(f64, String);

impl Worst {
    fn add(&mut self, e: f64, what: impl FnOnce() -> String) {
        if e > self.0 || e.is_nan() {
            *self = Worst(e, what());
        }
    }
}

fn run_sclerp<T: Real>(eps: f64, max_k: i32, max_exp: i32) -> (Worst, Worst) {
    let n = vt::<T>(-0.6172, 0.3086, 0.7236);
    let n = n / n.norm();
    let (mut rot, mut tra) = (Worst(0.0, String::new()), Worst(0.0, String::new()));
    for angle in hard_angles(max_k) {
        for s in scales(max_exp) {
            let s = T::from_f64(s);
            // a, and b = a exp(xi) with the relative angle and a translation of size s.
            let a =
                Displacement3::exp(Twist3::new(vt(0.3, -0.2, 0.4), vt::<T>(1.0, -2.0, 0.5) * s));
            for lin in [vt::<T>(0.3, -1.2, 0.7), n * T::TWO] {
                let xi = Twist3::new(n * T::from_f64(angle), lin * s);
                let b = a * Displacement3::exp(xi);
                for t in [1e-3, 0.5, 0.7, 0.999] {
                    let t = T::from_f64(t);
                    let out = sclerp(a, b, t);
                    let (qr, tr) = sclerp_ref(a, b, t);
                    let what = || {
                        format!(
                            "angle {angle:e}, scale {:e}, t {}, linear {:?}",
                            s.to_f64(),
                            t.to_f64(),
                            lin.to_array().map(|x| x.to_f64())
                        )
                    };
                    rot.add(quat_err(q_arr(out.rotation()), &qr, eps), what);
                    let ta = v3(a.translation());
                    let scale = ta.norm() + tr.sub(&ta).norm();
                    tra.add(err_over(out.translation(), &tr, &scale, eps), what);
                }
            }
        }
    }
    (rot, tra)
}

#[test]
fn sclerp_against_the_reference() {
    for (name, (rot, tra)) in [
        ("f64", run_sclerp::<f64>(f64::EPSILON, 17, 150)),
        ("f32", run_sclerp::<f32>(f32::EPSILON as f64, 7, 30)),
    ] {
        println!(
            "sclerp {name}: rotation {:.2} eps ({}), translation {:.2} eps ({})",
            rot.0, rot.1, tra.0, tra.1
        );
        assert!(
            rot.0 <= 4.0 && tra.0 <= 4.0,
            "{name}: rotation {} ({}), translation {} ({})",
            rot.0,
            rot.1,
            tra.0,
            tra.1
        );
    }
}

fn run_mean<T: Real>(eps: f64, max_k: i32, max_exp: i32) -> (Worst, Worst) {
    let (mut rot, mut tra) = (Worst(0.0, String::new()), Worst(0.0, String::new()));
    let spreads = [1e-12, 1e-6, 0.1, 0.5];
    let near_pi = [PI - 1e-3, PI - 10f64.powi(-max_k.min(9))];
    for centre_angle in [0.0, 1e-9, 1.0, 2.5, near_pi[0], near_pi[1]] {
        for spread in spreads {
            for s in scales(max_exp) {
                let (spread, s) = (T::from_f64(spread), T::from_f64(s));
                let c = Displacement3::exp(Twist3::new(
                    vt::<T>(0.0, 0.6, 0.8) * T::from_f64(centre_angle),
                    vt::<T>(1.0, 2.0, -1.0) * s,
                ));
                let offsets = [
                    [1.0, 0.0, 0.0, 0.2, 0.0, 1.0],
                    [0.0, -1.0, 0.5, -1.0, 0.3, 0.0],
                    [-0.7, 0.4, 0.1, 0.5, -0.5, 0.2],
                ];
                let ds: Vec<Displacement3<T>> = offsets
                    .iter()
                    .map(|o| {
                        let x = Twist3::from_array(o.map(T::from_f64));
                        c * Displacement3::exp(Twist3::new(x.angular * spread, x.linear * s))
                    })
                    .collect();
                let w = [1.0, 2.0, 0.5].map(T::from_f64);
                let m = bi_invariant_mean(&ds, Some(&w)).unwrap();
                let (qr, tr) = mean_ref(&ds, &w, m.rotation());
                let what = || {
                    format!(
                        "centre angle {centre_angle:e}, spread {:e}, scale {:e}",
                        spread.to_f64(),
                        s.to_f64()
                    )
                };
                rot.add(quat_err(q_arr(m.rotation()), &qr, eps), what);
                let scale = ds
                    .iter()
                    .map(|d| v3(d.translation()).norm())
                    .fold(R::zero(), R::max);
                tra.add(err_over(m.translation(), &tr, &scale, eps), what);
            }
        }
    }
    (rot, tra)
}

#[test]
fn bi_invariant_mean_against_the_reference() {
    for (name, (rot, tra)) in [
        ("f64", run_mean::<f64>(f64::EPSILON, 17, 150)),
        ("f32", run_mean::<f32>(f32::EPSILON as f64, 7, 30)),
    ] {
        println!(
            "bi-invariant mean {name}: rotation {:.2} eps ({}), translation {:.2} eps ({})",
            rot.0, rot.1, tra.0, tra.1
        );
        assert!(
            rot.0 <= 4.0 && tra.0 <= 4.0,
            "{name}: rotation {} ({}), translation {} ({})",
            rot.0,
            rot.1,
            tra.0,
            tra.1
        );
    }
}
