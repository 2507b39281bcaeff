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

/// `(c2, c3, c4)` of the SE(3) Jacobian's `Q` block and `(sinc, a, b)` of the rotation
/// group's, by their Taylor series below 0.5 rad (the closed forms of c3 and c4 cancel by
/// `theta^4`, more than 192 bits at 1e-17) and in closed form above.
pub fn jacobian_coefficients(t: &R) -> [R; 6] {
    let t2 = t.sq();
    if t < &R::from_f64(0.5) {
        // sum_k (-1)^k x^k / (2k+n)! for n = 1 (sinc), 2 (a), 3 (b); c3 from n = 4 (k >= 0,
        // shifted), c4 from its own terms.
        let series = |n: i32, f: &dyn Fn(i32) -> R| {
            let mut sum = R::zero();
            let mut p = R::one(); // x^k
            let mut fact = R::one(); // (2k + n)!
            for i in 1..=n {
                fact = fact * R::int(i);
            }
            for k in 0..40 {
                let term = &p * f(k) / &fact;
                sum = if k % 2 == 0 { sum + term } else { sum - term };
                p = p * &t2;
                fact = fact * R::int(2 * k + n + 1) * R::int(2 * k + n + 2);
            }
            sum
        };
        let one = |_: i32| R::one();
        let sinc = series(1, &one);
        let a = series(2, &one);
        let b = series(3, &one);
        let c3 = series(4, &one);
        // c4 = sum_{k>=0} (-1)^k (k + 1) x^k / (2k+5)!
        let c4 = series(5, &|k| R::int(k + 1));
        [b.clone(), c3, c4, sinc, a, b]
    } else {
        let (s, c) = (t.sin(), t.cos());
        let t3 = &t2 * t;
        let t4 = &t2 * &t2;
        let c2 = (t - &s) / &t3;
        let c3 = (&t2 + &c * 2.0 - 2.0) / (&t4 * 2.0);
        let c4 = (t * 2.0 - &s * 3.0 + t * &c) / (&t4 * t * 2.0);
        let a = (R::one() - &c) / &t2;
        [c2.clone(), c3, c4, &s / t, a, c2]
    }
}

/// The SE(3) left Jacobian, angular part first: `[[J, 0], [Q, J]]`.
pub fn left_jacobian(w: &V3, v: &V3) -> [[R; 6]; 6] {
    use crate::reference::M3;
    let t = w.norm();
    let [c2, c3, c4, sinc, a, b] = jacobian_coefficients(&t);
    let (wm, vm) = (M3::hat(w), M3::hat(v));
    // J = I + a W + b W^2.
    let j = M3::identity()
        .add(&wm.scale(&a))
        .add(&wm.mul(&wm).scale(&b));
    let _ = sinc;
    let wv = wm.mul(&vm);
    let vw = vm.mul(&wm);
    let wvw = wm.mul(&vw);
    let q = vm
        .scale(&R::from_f64(0.5))
        .add(&wv.add(&vw).add(&wvw).scale(&c2))
        .add(
            &wm.mul(&wv)
                .add(&vw.mul(&wm))
                .sub(&wvw.scale(&R::from_f64(3.0)))
                .scale(&c3),
        )
        .add(&wvw.mul(&wm).add(&wm.mul(&wvw)).scale(&c4));
    core::array::from_fn(|i| {
        core::array::from_fn(|k| match (i < 3, k < 3) {
            (true, true) => j.get(i, k).clone(),
            (true, false) => R::zero(),
            (false, true) => q.get(i - 3, k).clone(),
            (false, false) => j.get(i - 3, k - 3).clone(),
        })
    })
}

/// The inverse of the SE(3) left Jacobian: `[[Ji, 0], [-Ji Q Ji, Ji]]`,
/// `Ji = I - W/2 + g W^2`, `g = (1 - (t/2) cot(t/2)) / t^2`.
pub fn left_jacobian_inverse(w: &V3, v: &V3) -> [[R; 6]; 6] {
    use crate::reference::M3;
    let j = left_jacobian(w, v);
    let q = M3::from_fn(|i, k| j[i + 3][k].clone());
    let t = w.norm();
    let wm = M3::hat(w);
    let ji = if t.is_zero() {
        M3::identity()
    } else {
        let h = &t * 0.5;
        let g = (R::one() - &h * h.cos() / h.sin()) / t.sq();
        M3::identity()
            .sub(&wm.scale(&R::from_f64(0.5)))
            .add(&wm.mul(&wm).scale(&g))
    };
    let b = ji.mul(&q).mul(&ji);
    core::array::from_fn(|i| {
        core::array::from_fn(|k| match (i < 3, k < 3) {
            (true, true) => ji.get(i, k).clone(),
            (true, false) => R::zero(),
            (false, true) => -b.get(i - 3, k),
            (false, false) => ji.get(i - 3, k - 3).clone(),
        })
    })
}
