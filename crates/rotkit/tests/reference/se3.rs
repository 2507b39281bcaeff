//! Reference (192-bit) rigid displacements for tests/se3_accuracy.rs: exp and log of twists,
//! the screw form and dual quaternions, each from the exact bits of its input.

use crate::reference::{Q, R, V3};

/// `(sinc t, (1 - cos t) / t^2, (t - sin t) / t^3)` exactly (`t > 0`; 192 bits leave more than
/// 70 after the cancellation of `t - sin t` for `t >= 1e-17`).
fn v_coefficients(t: &R) -> (R, R, R) {
    let (s, c) = (t.sin(), t.cos());
    let t2 = t.sq();
    (&s / t, (R::one() - c) / &t2, (t - &s) / (t2 * t))
}

/// The translation of `exp(w, v)`: `V v = sinc v + a (w x v) + b (w . v) w`.
pub fn exp_translation(w: &V3, v: &V3) -> V3 {
    let t = w.norm();
    if t.is_zero() {
        return v.clone();
    }
    let (k, a, b) = v_coefficients(&t);
    v.scale(&k)
        .add(&w.cross(v).scale(&a))
        .add(&w.scale(&(b * w.dot(v))))
}

/// `V(w)^-1 t = c t - (w x t) / 2 + g (w . t) w`, `c = (t/2) cot(t/2)`, `g = (1 - c) / t^2`.
pub fn log_linear(w: &V3, t: &V3) -> V3 {
    let th = w.norm();
    if th.is_zero() {
        return t.clone();
    }
    let h = &th * 0.5;
    let c = &h * h.cos() / h.sin();
    let g = (R::one() - &c) / th.sq();
    t.scale(&c)
        .sub(&w.cross(t).scale(&R::from_f64(0.5)))
        .add(&w.scale(&(g * w.dot(t))))
}

/// The screw of `(q, t)` (q unit, not the identity): axis `n` (canonical sign), point nearest
/// the origin, angle in `(0, pi]`, translation along the axis.
pub fn screw(q: &Q, t: &V3) -> (V3, V3, R, R) {
    let q = q.canonical();
    let s = q.v.norm();
    let n = q.v.scale(&(R::one() / &s));
    let angle = s.atan2(&q.w) * 2.0;
    let nt = n.cross(t);
    let perp = t.sub(&n.scale(&n.dot(t)));
    let cot = &q.w / &s;
    let point = perp.add(&nt.scale(&cot)).scale(&R::from_f64(0.5));
    let d = n.dot(t);
    (n, point, angle, d)
}

/// The dual part `t q / 2` of the dual quaternion of `(q, t)`.
pub fn dual_part(q: &Q, t: &V3) -> Q {
    Q::new(R::zero(), t.clone())
        .mul(q)
        .scale_by(&R::from_f64(0.5))
}

/// `2 vec(q_d q_r*) / |q_r|^2`: the translation of a dual quaternion.
pub fn dual_translation(qr: &Q, qd: &Q) -> V3 {
    let p = qd.mul(&qr.conj());
    p.v.scale(&(R::from_f64(2.0) / qr.norm2()))
}

trait ScaleBy {
    fn scale_by(&self, k: &R) -> Q;
}
impl ScaleBy for Q {
    fn scale_by(&self, k: &R) -> Q {
        Q::new(&self.w * k, self.v.scale(k))
    }
}
