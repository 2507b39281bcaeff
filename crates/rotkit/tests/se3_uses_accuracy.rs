//! The SE(3) uses against the arbitrary-precision reference (192 bits, tests/reference): the
//! screw interpolation `sclerp` and the bi-invariant mean, on relative angles `10^-k` and
//! `pi - 10^-k`, translations from 1e-150 to 1e150, and nearly pure translations (tiny angles
//! with large translations); f64.
//!
//! Measures (units of eps = 2^-52):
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

use reference::{M3, Q, R, V3, quat_err};
use rotkit::rigid::interpolate::sclerp;
use rotkit::rigid::mean::bi_invariant_mean;
use rotkit::{Displacement3, Twist3, UnitQuaternion, Vector3};
use std::f64::consts::PI;

const EPS: f64 = f64::EPSILON;

fn v3(v: Vector3) -> V3 {
    V3::from_f64(v.to_array())
}

fn q_ref(q: UnitQuaternion) -> Q {
    Q::from_wxyz_f64(q.to_wxyz()).normalized()
}

/// The reference `a exp(t log(a^-1 b))`: rotation and translation.
fn sclerp_ref(a: Displacement3, b: Displacement3, t: f64) -> (Q, V3) {
    let (qa, qb) = (q_ref(a.rotation()), q_ref(b.rotation()));
    let (ta, tb) = (v3(a.translation()), v3(b.translation()));
    let qi = qa.conj();
    let q_rel = qi.mul(&qb);
    let t_rel = qi.rotate(&tb.sub(&ta));
    let w = q_rel.log();
    let v = se3_ref::log_linear(&w, &t_rel);
    let s = R::from_f64(t);
    let (ws, vs) = (w.scale(&s), v.scale(&s));
    let q_s = Q::from_rotation_vector(&ws);
    let t_s = se3_ref::exp_translation(&ws, &vs);
    (qa.mul(&q_s), qa.rotate(&t_s).add(&ta))
}

/// The reference exponential barycenter: the rotations' Karcher mean by the fixed point
/// `m <- m exp(sum w_i log(m^-1 q_i) / W)` from rotkit's answer (it converges linearly at a
/// rate of the data's spread squared, at most about 0.1 here: 80 steps are beyond 192 bits), then the
/// linear system `sum w_i V^-1(phi_i) (R^T t_i - u) = 0` solved by Cramer's rule.
fn mean_ref(ds: &[Displacement3], w: &[f64], start: UnitQuaternion) -> (Q, V3) {
    let qs: Vec<Q> = ds.iter().map(|d| q_ref(d.rotation())).collect();
    let ws: Vec<R> = w.iter().map(|&x| R::from_f64(x)).collect();
    let total = ws.iter().fold(R::zero(), |s, x| s + x);
    let mut m = q_ref(start);
    for _ in 0..80 {
        let mi = m.conj();
        let mut step = V3::zero();
        for (q, wi) in qs.iter().zip(&ws) {
            step = step.add(&mi.mul(q).log().scale(wi));
        }
        let step = step.scale(&(R::one() / &total));
        m = m.mul(&Q::from_rotation_vector(&step)).normalized();
    }
    let mi = m.conj();
    let mut a = M3::from_fn(|_, _| R::zero());
    let mut b = V3::zero();
    for ((d, q), wi) in ds.iter().zip(&qs).zip(&ws) {
        let phi = mi.mul(q).log();
        let cols: Vec<V3> = (0..3)
            .map(|j| se3_ref::log_linear(&phi, &V3::axis(j)))
            .collect();
        let vi = M3::from_fn(|r, c| {
            let col = &cols[c];
            [col.x(), col.y(), col.z()][r].clone()
        });
        a = a.add(&vi.scale(wi));
        let u = mi.rotate(&v3(d.translation()));
        b = b.add(&se3_ref::log_linear(&phi, &u).scale(wi));
    }
    // u = A^-1 b = cofactor(A)^T b / det(A).
    let u = a
        .cofactor()
        .transpose()
        .mul_vec(&b)
        .scale(&(R::one() / a.det()));
    let t = m.rotate(&u);
    (m, t)
}

fn err_over(out: Vector3, r: &V3, scale: &R) -> f64 {
    if !out.is_finite() {
        return f64::INFINITY;
    }
    let d = V3::from_f64(out.to_array()).sub(r).norm();
    if scale.is_zero() {
        return if d.is_zero() { 0.0 } else { f64::INFINITY };
    }
    (d / scale).to_f64() / EPS
}

fn hard_angles() -> Vec<f64> {
    let mut a = vec![1.0, 2.0, 3.0, PI / 2.0];
    for k in [1, 3, 6, 9, 12, 15, 17] {
        let e = 10f64.powi(-k);
        a.push(e);
        a.push(PI - e);
    }
    a
}

fn scales() -> Vec<f64> {
    [-150, -30, 0, 30, 150]
        .iter()
        .map(|&e| 10f64.powi(e))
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

#[test]
fn sclerp_against_the_reference() {
    let axis = Vector3::new(-0.6172, 0.3086, 0.7236);
    let n = axis / axis.norm();
    let (mut rot, mut tra) = (Worst(0.0, String::new()), Worst(0.0, String::new()));
    for angle in hard_angles() {
        for s in scales() {
            // a, and b = a exp(xi) with the relative angle and a translation of size s.
            let a = Displacement3::exp(Twist3::new(
                Vector3::new(0.3, -0.2, 0.4),
                Vector3::new(1.0, -2.0, 0.5) * s,
            ));
            for lin in [Vector3::new(0.3, -1.2, 0.7), n * 2.0] {
                let xi = Twist3::new(n * angle, lin * s);
                let b = a * Displacement3::exp(xi);
                for t in [1e-3, 0.25, 0.5, 0.7, 0.999] {
                    let out = sclerp(a, b, t);
                    let (qr, tr) = sclerp_ref(a, b, t);
                    let what = || format!("angle {angle:e}, scale {s:e}, t {t}, linear {lin:?}");
                    rot.add(quat_err(out.rotation().to_wxyz(), &qr, EPS), what);
                    let ta = v3(a.translation());
                    let scale = ta.norm() + tr.sub(&ta).norm();
                    tra.add(err_over(out.translation(), &tr, &scale), what);
                }
            }
        }
    }
    println!(
        "sclerp: rotation {:.2} eps ({}), translation {:.2} eps ({})",
        rot.0, rot.1, tra.0, tra.1
    );
    assert!(
        rot.0 <= 4.0 && tra.0 <= 4.0,
        "rotation {} ({}), translation {} ({})",
        rot.0,
        rot.1,
        tra.0,
        tra.1
    );
}

#[test]
fn bi_invariant_mean_against_the_reference() {
    let (mut rot, mut tra) = (Worst(0.0, String::new()), Worst(0.0, String::new()));
    let spreads = [1e-12, 1e-6, 0.1, 0.5];
    for centre_angle in [0.0, 1e-9, 1.0, 2.5, PI - 1e-3, PI - 1e-9] {
        for spread in spreads {
            for s in scales() {
                let c = Displacement3::exp(Twist3::new(
                    Vector3::new(0.0, 0.6, 0.8) * centre_angle,
                    Vector3::new(1.0, 2.0, -1.0) * s,
                ));
                let offsets = [
                    [1.0, 0.0, 0.0, 0.2, 0.0, 1.0],
                    [0.0, -1.0, 0.5, -1.0, 0.3, 0.0],
                    [-0.7, 0.4, 0.1, 0.5, -0.5, 0.2],
                ];
                let ds: Vec<Displacement3> = offsets
                    .iter()
                    .map(|o| {
                        let x = Twist3::from_array(*o);
                        c * Displacement3::exp(Twist3::new(x.angular * spread, x.linear * s))
                    })
                    .collect();
                let w = [1.0, 2.0, 0.5];
                let m = bi_invariant_mean(&ds, Some(&w)).unwrap();
                let (qr, tr) = mean_ref(&ds, &w, m.rotation());
                let what =
                    || format!("centre angle {centre_angle:e}, spread {spread:e}, scale {s:e}");
                rot.add(quat_err(m.rotation().to_wxyz(), &qr, EPS), what);
                let scale = ds
                    .iter()
                    .map(|d| v3(d.translation()).norm())
                    .fold(R::zero(), R::max);
                tra.add(err_over(m.translation(), &tr, &scale), what);
            }
        }
    }
    println!(
        "bi-invariant mean: rotation {:.2} eps ({}), translation {:.2} eps ({})",
        rot.0, rot.1, tra.0, tra.1
    );
    assert!(
        rot.0 <= 4.0 && tra.0 <= 4.0,
        "rotation {} ({}), translation {} ({})",
        rot.0,
        rot.1,
        tra.0,
        tra.1
    );
}
