//! Reference (192-bit) rigid displacements for tests/se3_accuracy.rs: exp and log of twists,
//! the screw form and dual quaternions, each from the exact bits of its input.

use crate::reference::{Q, R, V3};

/// `(sinc t, (1 - cos t) / t^2, (t - sin t) / t^3)` exactly (`t > 0`; 192 bits leave more than
/// 70 after the cancellation of `t - sin t` for `t >= 1e-17`).
fn v_coefficients(t: &R) -> (R, R, R) {
    let s = t.sin();
    let t2 = t.sq();
    // 1 - cos t = 2 sin^2(t/2): no cancellation (the central differences below step the
    // angle by 1e-25 and need every digit of (1 - cos t) / t^2 near t = 1e-17).
    let sh = (t * 0.5).sin();
    (&s / t, sh.sq() * 2.0 / &t2, (t - &s) / (t2 * t))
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

/// A displacement at 192 bits: `p' = q p q* + t`.
#[derive(Clone)]
pub struct D3 {
    pub q: Q,
    pub t: V3,
}

impl D3 {
    pub fn exp(w: &V3, v: &V3) -> D3 {
        D3 {
            q: Q::from_rotation_vector(w),
            t: exp_translation(w, v),
        }
    }
    pub fn mul(&self, o: &D3) -> D3 {
        D3 {
            q: self.q.mul(&o.q),
            t: self.q.rotate(&o.t).add(&self.t),
        }
    }
    pub fn inv(&self) -> D3 {
        let qi = self.q.conj();
        D3 {
            t: qi.rotate(&self.t).neg(),
            q: qi,
        }
    }
    /// The logarithm with `|w| <= pi` (canonical sign).
    pub fn log(&self) -> (V3, V3) {
        let w = self.q.normalized().log();
        let v = log_linear(&w, &self.t);
        (w, v)
    }
}

/// A 6x6 matrix at 192 bits, by rows.
pub type M6 = [[R; 6]; 6];

/// The SE(3) Jacobian by 192-bit central differences (an independent check of the closed
/// forms): left `d/dd log(exp(xi + d) exp(xi)^-1)`, right `d/dd log(exp(xi)^-1 exp(xi + d))`,
/// at d = 0. Steps `h = 1e-25` on the angular part and `h max(1, |v|)` on the linear part
/// (the translation is linear in `v`): truncation `h^2 = 1e-50`, rounding `2^-192 / h`, about
/// 1e-33, relative to the entries' scale.
pub fn jacobian_fd(w: &V3, v: &V3, left: bool) -> M6 {
    let h = R::from_f64(1e-25);
    let e = D3::exp(w, v);
    let ei = e.inv();
    let vn = v.norm().max(R::one());
    let mut cols: Vec<[R; 6]> = Vec::new();
    for k in 0..6 {
        let s = if k < 3 { h.clone() } else { &h * &vn };
        let at = |sign: f64| {
            let d = V3::axis(k % 3).scale(&(&s * sign));
            let (wp, vp) = if k < 3 {
                (w.add(&d), v.clone())
            } else {
                (w.clone(), v.add(&d))
            };
            let x = D3::exp(&wp, &vp);
            let rel = if left { x.mul(&ei) } else { ei.mul(&x) };
            rel.log()
        };
        let ((wp, vp), (wm, vm)) = (at(1.0), at(-1.0));
        let k2 = R::one() / (&s * 2.0);
        let dw = wp.sub(&wm).scale(&k2);
        let dv = vp.sub(&vm).scale(&k2);
        cols.push([
            dw.x().clone(),
            dw.y().clone(),
            dw.z().clone(),
            dv.x().clone(),
            dv.y().clone(),
            dv.z().clone(),
        ]);
    }
    core::array::from_fn(|i| core::array::from_fn(|k| cols[k][i].clone()))
}

fn inv3(m: &crate::reference::M3) -> crate::reference::M3 {
    m.cofactor().transpose().scale(&(R::one() / m.det()))
}

/// The inverse of a block lower-triangular 6x6 `[[A, 0], [B, C]]` (the Jacobians' form):
/// `[[A^-1, 0], [-C^-1 B A^-1, C^-1]]`; the upper-right block is taken as zero.
pub fn inv6_lower(m: &M6) -> M6 {
    use crate::reference::M3;
    let a = M3::from_fn(|i, k| m[i][k].clone());
    let b = M3::from_fn(|i, k| m[i + 3][k].clone());
    let c = M3::from_fn(|i, k| m[i + 3][k + 3].clone());
    let (ai, ci) = (inv3(&a), inv3(&c));
    let bb = ci.mul(&b).mul(&ai);
    core::array::from_fn(|i| {
        core::array::from_fn(|k| match (i < 3, k < 3) {
            (true, true) => ai.get(i, k).clone(),
            (true, false) => R::zero(),
            (false, true) => -bb.get(i - 3, k),
            (false, false) => ci.get(i - 3, k - 3).clone(),
        })
    })
}

/// A planar displacement at 192 bits: the angle (exact sums) and the translation.
#[derive(Clone)]
pub struct D2 {
    pub a: R,
    pub t: [R; 2],
}

impl D2 {
    fn rot(a: &R, p: &[R; 2]) -> [R; 2] {
        let (s, c) = (a.sin(), a.cos());
        [&c * &p[0] - &s * &p[1], &s * &p[0] + &c * &p[1]]
    }
    /// `exp(vx, vy, omega)`: `t = V v`, `V = [[s, -(1 - c)], [1 - c, s]] / omega`, with
    /// `1 - c = 2 sin^2(omega / 2)`.
    pub fn exp(x: &[R; 3]) -> D2 {
        let om = &x[2];
        if om.is_zero() {
            return D2 {
                a: R::zero(),
                t: [x[0].clone(), x[1].clone()],
            };
        }
        let s = om.sin() / om;
        let c1 = (om * 0.5).sin().sq() * 2.0 / om;
        D2 {
            a: om.clone(),
            t: [&s * &x[0] - &c1 * &x[1], &c1 * &x[0] + &s * &x[1]],
        }
    }
    pub fn mul(&self, o: &D2) -> D2 {
        let r = D2::rot(&self.a, &o.t);
        D2 {
            a: &self.a + &o.a,
            t: [&r[0] + &self.t[0], &r[1] + &self.t[1]],
        }
    }
    pub fn inv(&self) -> D2 {
        let a = -&self.a;
        let r = D2::rot(&a, &self.t);
        D2 {
            a,
            t: [-&r[0], -&r[1]],
        }
    }
    /// The logarithm (of a displacement whose angle is within pi of 0):
    /// `v = [[k, om/2], [-om/2, k]] t`, `k = (om/2) cot(om/2)`.
    pub fn log(&self) -> [R; 3] {
        let om = self.a.sin().atan2(&self.a.cos());
        let h = &om * 0.5;
        let k = if om.is_zero() {
            R::one()
        } else {
            &h * h.cos() / h.sin()
        };
        [
            &k * &self.t[0] + &h * &self.t[1],
            -(&h * &self.t[0]) + &k * &self.t[1],
            om,
        ]
    }
}

/// The SE(2) Jacobian on `(vx, vy, omega)` by 192-bit central differences, as
/// [`jacobian_fd`].
pub fn jacobian2_fd(x: &[R; 3], left: bool) -> [[R; 3]; 3] {
    let h = R::from_f64(1e-25);
    let e = D2::exp(x);
    let ei = e.inv();
    let vn = (x[0].sq() + x[1].sq()).sqrt().max(R::one());
    let mut cols: Vec<[R; 3]> = Vec::new();
    for k in 0..3 {
        let s = if k == 2 { h.clone() } else { &h * &vn };
        let at = |sign: f64| {
            let mut y = x.clone();
            y[k] = &y[k] + &(&s * sign);
            let d = D2::exp(&y);
            let rel = if left { d.mul(&ei) } else { ei.mul(&d) };
            rel.log()
        };
        let (p, m) = (at(1.0), at(-1.0));
        let k2 = R::one() / (&s * 2.0);
        cols.push(core::array::from_fn(|i| (&p[i] - &m[i]) * &k2));
    }
    core::array::from_fn(|i| core::array::from_fn(|k| cols[k][i].clone()))
}

/// The inverse of a 3x3 at 192 bits.
pub fn inverse3(m: &[[R; 3]; 3]) -> [[R; 3]; 3] {
    let m = crate::reference::M3::from_fn(|i, k| m[i][k].clone());
    let i = inv3(&m);
    core::array::from_fn(|r| core::array::from_fn(|c| i.get(r, c).clone()))
}

// ---- The uses' references, from rotkit's rounded inputs (their exact bits).

use rotkit::{Displacement3, Real, UnitQuaternion, Vector3};

fn v3_of<T: Real>(v: Vector3<T>) -> V3 {
    V3::from_f64(v.to_array().map(|x| x.to_f64()))
}

fn q_of<T: Real>(q: UnitQuaternion<T>) -> Q {
    Q::from_wxyz_f64(q.to_wxyz().map(|x| x.to_f64())).normalized()
}

/// The reference `a exp(t log(a^-1 b))`: rotation and translation.
pub fn sclerp_ref<T: Real>(a: Displacement3<T>, b: Displacement3<T>, t: T) -> (Q, V3) {
    let (qa, qb) = (q_of(a.rotation()), q_of(b.rotation()));
    let (ta, tb) = (v3_of(a.translation()), v3_of(b.translation()));
    let qi = qa.conj();
    let q_rel = qi.mul(&qb);
    let t_rel = qi.rotate(&tb.sub(&ta));
    let w = q_rel.log();
    let v = log_linear(&w, &t_rel);
    let s = R::from_f64(t.to_f64());
    let (ws, vs) = (w.scale(&s), v.scale(&s));
    let q_s = Q::from_rotation_vector(&ws);
    let t_s = exp_translation(&ws, &vs);
    (qa.mul(&q_s), qa.rotate(&t_s).add(&ta))
}

/// The reference exponential barycenter: the rotations' Karcher mean by the fixed point
/// `m <- m exp(sum w_i log(m^-1 q_i) / W)` from rotkit's answer (it converges linearly at a
/// rate of the data's spread squared, at most about 0.1 here: 60 steps are beyond 192 bits), then the
/// linear system `sum w_i V^-1(phi_i) (R^T t_i - u) = 0` solved by Cramer's rule.
pub fn mean_ref<T: Real>(ds: &[Displacement3<T>], w: &[T], start: UnitQuaternion<T>) -> (Q, V3) {
    let qs: Vec<Q> = ds.iter().map(|d| q_of(d.rotation())).collect();
    let ws: Vec<R> = w.iter().map(|&x| R::from_f64(x.to_f64())).collect();
    let total = ws.iter().fold(R::zero(), |s, x| s + x);
    let mut m = q_of(start);
    for _ in 0..60 {
        let mi = m.conj();
        let mut step = V3::zero();
        for (q, wi) in qs.iter().zip(&ws) {
            step = step.add(&mi.mul(q).log().scale(wi));
        }
        let step = step.scale(&(R::one() / &total));
        m = m.mul(&Q::from_rotation_vector(&step)).normalized();
    }
    let mi = m.conj();
    let mut a = crate::reference::M3::from_fn(|_, _| R::zero());
    let mut b = V3::zero();
    for ((d, q), wi) in ds.iter().zip(&qs).zip(&ws) {
        let phi = mi.mul(q).log();
        let cols: Vec<V3> = (0..3).map(|j| log_linear(&phi, &V3::axis(j))).collect();
        let vi = crate::reference::M3::from_fn(|r, c| {
            let col = &cols[c];
            [col.x(), col.y(), col.z()][r].clone()
        });
        a = a.add(&vi.scale(wi));
        let u = mi.rotate(&v3_of(d.translation()));
        b = b.add(&log_linear(&phi, &u).scale(wi));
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

/// The reference chordal mean (the top eigenvector of the weighted scatter `sum w_i q_i q_i^T`)
/// by power iteration from rotkit's answer (the ratio of the two largest eigenvalues is about
/// the data's spread squared, at most about 0.3 here: 120 steps are beyond 2^-192), and the
/// weighted mean of the translations.
pub fn decoupled_mean_ref<T: Real>(
    ds: &[Displacement3<T>],
    w: &[T],
    start: UnitQuaternion<T>,
) -> (Q, V3) {
    let qs: Vec<Q> = ds.iter().map(|d| q_of(d.rotation())).collect();
    let ws: Vec<R> = w.iter().map(|&x| R::from_f64(x.to_f64())).collect();
    let mut m = q_of(start);
    for _ in 0..120 {
        let mut acc = Q::new(R::zero(), V3::zero());
        for (q, wi) in qs.iter().zip(&ws) {
            let k = q.dot(&m) * wi;
            acc = Q::new(&acc.w + &(&q.w * &k), acc.v.add(&q.v.scale(&k)));
        }
        m = acc.normalized();
    }
    let total = ws.iter().fold(R::zero(), |s, x| s + x);
    let mut t = V3::zero();
    for (d, wi) in ds.iter().zip(&ws) {
        t = t.add(&v3_of(d.translation()).scale(wi));
    }
    (m, t.scale(&(R::one() / total)))
}

/// The registration optimum at 192 bits (as in tests/register.rs): exact weighted centroids,
/// Wahba's problem on the exactly centred sets by Newton's iteration from `start` (a
/// positive definite Hessian at the end makes it the global optimum), Umeyama's scale and the
/// translation. Returns `(q, scale, t, condition number of the rotation's fit)`.
pub fn register_optimum(
    from: &[[f64; 3]],
    to: &[[f64; 3]],
    w: &[f64],
    start: [f64; 4],
    sim: bool,
) -> (Q, R, V3, f64) {
    use crate::reference::M3;
    let wr: Vec<R> = w.iter().map(|x| R::from_f64(*x)).collect();
    let total = wr.iter().fold(R::zero(), |s, x| &s + x);
    let centroid = |p: &[[f64; 3]]| {
        let mut c = V3::zero();
        for (pi, wi) in p.iter().zip(&wr) {
            c = c.add(&V3::from_f64(*pi).scale(wi));
        }
        c.scale(&(R::one() / &total))
    };
    let (ca, cb) = (centroid(from), centroid(to));
    let a: Vec<V3> = from.iter().map(|p| V3::from_f64(*p).sub(&ca)).collect();
    let b: Vec<V3> = to.iter().map(|p| V3::from_f64(*p).sub(&cb)).collect();
    let mut bm = M3::from_fn(|_, _| R::zero());
    for i in 0..a.len() {
        bm = bm.add(&M3::from_fn(|r, c| &(&b[i].0[r] * &a[i].0[c]) * &wr[i]));
    }
    let (q, cond) = crate::reference::wahba_newton(&bm, Q::from_wxyz_f64(start).normalized(), 60)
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
    (q, scale, t, cond)
}
