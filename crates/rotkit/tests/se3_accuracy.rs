//! Spatial rigid displacements against the arbitrary-precision reference (docs/CONVENTIONS.md,
//! "Numerical standards"): exp and log of twists, the screw form, dual quaternions and the
//! operations, on angles `10^-k` and `pi - 10^-k` (k up to 17), the double nearest pi,
//! coordinate, near-coordinate and random axes, translations from 1e-150 to 1e150 (1e-30 to
//! 1e30 in f32), and nearly pure translations (tiny angles with large translations); f64 and
//! f32.
//!
//! Measures (units of eps = 2^-52 for f64, 2^-23 for f32; bound 4 everywhere):
//! - rotations (quaternions): the largest component error, over the sign;
//! - rotation vectors `w`, translations, twists' linear parts, screw points:
//!   `|x - x_ref| / |x_ref|`;
//! - screw axes: `|n - n_ref|`; angles: the absolute error; the translation along the axis:
//!   the error over `|t|` (it is `n . t`, conditioned by `|t|`);
//! - dual parts: the largest component error over `|q_d|`;
//! - Jacobians and their inverses (elements): the angular blocks absolute (entries of order
//!   1), the block linear in `v` over `|v|`;
//! - points displaced, compositions, inverses: the error over the size of the terms added
//!   (`|R p| + |t|`, the points measure carried over).
//!
//! The reference takes the exact bits of the input: a twist's six numbers, a displacement's
//! quaternion normalised exactly and its exact translation.
//!
//! The table: `cargo test -p rotkit --all-features --test se3_accuracy -- --ignored --nocapture report`.

#[allow(clippy::needless_range_loop)]
mod reference;
#[allow(dead_code)]
#[path = "reference/se3.rs"]
mod se3_ref;

use reference::{Q, R, V3, abs_err, quat_err, rel_err, vec_abs_err};
use rotkit::{Displacement3, Real, Screw, Twist3, UnitQuaternion, UnitVector3, Vector3};
use std::collections::BTreeMap;
use std::f64::consts::PI;

fn v3<T: Real>(v: Vector3<T>) -> V3 {
    V3::from_f64([v.x.to_f64(), v.y.to_f64(), v.z.to_f64()])
}

fn arr<T: Real>(v: Vector3<T>) -> [f64; 3] {
    [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()]
}

fn q_ref<T: Real>(q: UnitQuaternion<T>) -> Q {
    let [w, x, y, z] = q.to_wxyz();
    Q::from_wxyz_f64([w.to_f64(), x.to_f64(), y.to_f64(), z.to_f64()]).normalized()
}

fn q_arr<T: Real>(q: UnitQuaternion<T>) -> [f64; 4] {
    let [w, x, y, z] = q.to_wxyz();
    [w.to_f64(), x.to_f64(), y.to_f64(), z.to_f64()]
}

/// `|out - r| / scale`.
fn scaled_err(out: [f64; 3], r: &V3, scale: &R, eps: f64) -> f64 {
    if !out.iter().all(|x| x.is_finite()) {
        return f64::INFINITY;
    }
    if scale.is_zero() {
        return if V3::from_f64(out).sub(r).is_zero() {
            0.0
        } else {
            f64::INFINITY
        };
    }
    (V3::from_f64(out).sub(r).norm() / scale).to_f64() / eps
}

#[derive(Default)]
struct Tally(BTreeMap<&'static str, (f64, String, usize)>);

impl Tally {
    fn add(&mut self, f: &'static str, err: f64, input: &dyn std::fmt::Debug) {
        let e = self.0.entry(f).or_insert((0.0, String::new(), 0));
        e.2 += 1;
        if err > e.0 || err.is_nan() {
            *e = (err, format!("{input:?}"), e.2);
        }
    }
    fn table(&self) -> String {
        let mut s = String::from(
            "| function | max error (eps) | cases | worst input |\n|---|---|---|---|\n",
        );
        for (f, (e, i, n)) in &self.0 {
            s += &format!("| {f} | {e:.2} | {n} | {i} |\n");
        }
        s
    }
    fn assert_within(&self, bound: f64) {
        let bad: Vec<_> = self
            .0
            .iter()
            .filter(|(_, (e, _, _))| e.is_nan() || *e > bound)
            .collect();
        assert!(bad.is_empty(), "over {bound} eps:\n{}", self.table());
    }
}

fn angles() -> Vec<f64> {
    let mut a = vec![0.0, PI, 1.0, 2.0, 2.5, 3.0, PI / 2.0];
    for k in 1..=17 {
        let e = 10f64.powi(-k);
        a.push(e);
        a.push(PI - e);
    }
    let mut g = 0x9e37_79b9_7f4a_7c15_u64;
    for _ in 0..4 {
        g = g
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        a.push((g >> 11) as f64 / (1u64 << 53) as f64 * PI);
    }
    a
}

fn axes() -> Vec<[f64; 3]> {
    vec![
        [0.0, 0.0, 1.0],
        [1e-9, -2e-9, 1.0],
        [-0.6172, 0.3086, 0.7236],
    ]
}

fn translations(max_exp: i32) -> Vec<[f64; 3]> {
    let dirs = [[0.3, -1.2, 0.7], [1.0, 0.0, 0.0], [-0.05, 0.4, 2.0]];
    let mut t = vec![[0.0; 3]];
    for e in [-150i32, -30, -10, 0, 10, 30, 150] {
        if e.abs() > max_exp {
            continue;
        }
        let s = 10f64.powi(e);
        for d in dirs {
            t.push([d[0] * s, d[1] * s, d[2] * s]);
        }
    }
    t
}

fn vec_t<T: Real>(a: [f64; 3]) -> Vector3<T> {
    Vector3::new(T::from_f64(a[0]), T::from_f64(a[1]), T::from_f64(a[2]))
}

fn run<T: Real>(eps: f64, max_exp: i32) -> Tally {
    let mut tally = Tally::default();
    for angle in angles() {
        for axis in axes() {
            let n = vec_t::<T>(axis).normalize().unwrap();
            let w = n.into_inner() * T::from_f64(angle);
            let q = UnitQuaternion::from_axis_angle(n, T::from_f64(angle));
            for (ti, t) in translations(max_exp).into_iter().enumerate() {
                let tv = vec_t::<T>(t);
                let input = (arr(w), t);
                // exp of the twist (w, t).
                let xi = Twist3::new(w, tv);
                let d = Displacement3::exp(xi);
                let (wr, vr) = (v3(w), v3(tv));
                let qr = Q::from_rotation_vector(&wr);
                tally.add(
                    "exp: rotation",
                    quat_err(q_arr(d.rotation()), &qr, eps),
                    &input,
                );
                let tr = se3_ref::exp_translation(&wr, &vr);
                tally.add(
                    "exp: translation",
                    rel_err(arr(d.translation()), &tr, eps),
                    &input,
                );

                // The Jacobians, elements: the blocks J and J^-1 absolute (entries of order 1),
                // the blocks linear in v over |v|.
                // (Every other translation: the run stays short.)
                if ti % 2 == 0 {
                    for (name, out, exact) in [
                        (
                            "left_jacobian",
                            xi.left_jacobian(),
                            se3_ref::left_jacobian(&wr, &vr),
                        ),
                        (
                            "left_jacobian_inverse",
                            xi.left_jacobian_inverse(),
                            se3_ref::left_jacobian_inverse(&wr, &vr),
                        ),
                    ] {
                        let vn = vr.norm();
                        let mut e = 0.0f64;
                        for i in 0..6 {
                            for k in 0..6 {
                                let d = (R::from_f64(out[i][k].to_f64()) - &exact[i][k]).abs();
                                let d = if i >= 3 && k < 3 {
                                    if vn.is_zero() {
                                        if d.is_zero() { 0.0 } else { f64::INFINITY }
                                    } else {
                                        (d / &vn).to_f64()
                                    }
                                } else {
                                    d.to_f64()
                                };
                                e = e.max(if out[i][k].is_finite() {
                                    d
                                } else {
                                    f64::INFINITY
                                });
                            }
                        }
                        tally.add(name, e / eps, &input);
                    }
                }

                // log of the displacement (q, t).
                let disp = Displacement3::new(q, tv);
                let qe = q_ref(q);
                let lg = disp.log();
                let mut best = (f64::INFINITY, f64::INFINITY);
                for wr in [qe.log(), qe.log_other_sign()] {
                    if wr.norm() > R::pi() + R::from_f64(1e-10) && !qe.w.is_zero() {
                        continue;
                    }
                    let ew = rel_err(arr(lg.angular), &wr, eps);
                    let ev = rel_err(arr(lg.linear), &se3_ref::log_linear(&wr, &vr), eps);
                    if ew.max(ev) < best.0.max(best.1) {
                        best = (ew, ev);
                    }
                }
                tally.add("log: angular", best.0, &input);
                tally.add("log: linear", best.1, &input);

                // Screw.
                if !qe.v.is_zero() {
                    let (nr, pr, ar, dr) = se3_ref::screw(&qe, &vr);
                    match disp.to_screw() {
                        Ok(Screw::Rotation {
                            axis,
                            point,
                            angle,
                            translation,
                        }) => {
                            // At exactly pi the axis has two signs.
                            let (nr, pr, dr) = if nr.dot(&v3(axis.into_inner())).is_negative() {
                                (nr.neg(), pr, -dr)
                            } else {
                                (nr, pr, dr)
                            };
                            tally.add(
                                "screw: axis",
                                vec_abs_err(arr(axis.into_inner()), &nr, eps),
                                &input,
                            );
                            tally.add("screw: angle", abs_err(angle.to_f64(), &ar, eps), &input);
                            tally.add("screw: point", rel_err(arr(point), &pr, eps), &input);
                            let tn = vr.norm();
                            let ed = if tn.is_zero() {
                                abs_err(translation.to_f64(), &dr, eps)
                            } else {
                                ((R::from_f64(translation.to_f64()) - &dr).abs() / &tn).to_f64()
                                    / eps
                            };
                            tally.add("screw: translation along axis", ed, &input);
                            // And back: from the (rounded) screw, the translation.
                            let back = Displacement3::from_screw(Screw::Rotation {
                                axis,
                                point,
                                angle,
                                translation,
                            })
                            .unwrap();
                            // The reference of (I - R) p + d n from the screw's exact bits.
                            let qs = Q::from_axis_angle(
                                &v3(axis.into_inner()),
                                &R::from_f64(angle.to_f64()),
                            );
                            let pp = v3(point);
                            let tb = pp.sub(&qs.rotate(&pp)).add(
                                &v3(axis.into_inner()).scale(&R::from_f64(translation.to_f64())),
                            );
                            let scale = pp.sub(&qs.rotate(&pp)).norm()
                                + R::from_f64(translation.to_f64()).abs();
                            tally.add(
                                "from_screw: translation",
                                scaled_err(arr(back.translation()), &tb, &scale, eps),
                                &input,
                            );
                        }
                        // An error only where the exact point lies beyond the largest float.
                        Err(rotkit::Error::PoleOverflow { .. })
                            if pr.max_abs() > R::from_f64(T::MAX.to_f64()) => {}
                        other => tally.add(
                            "screw: point",
                            f64::INFINITY,
                            &(input, format!("{other:?}")),
                        ),
                    }
                }

                // Dual quaternion, both ways.
                let dq = disp.to_dual_quaternion();
                let real = [dq[0], dq[1], dq[2], dq[3]].map(|x| x.to_f64());
                tally.add("dual: real part", quat_err(real, &qe, eps), &input);
                // Compare with the reference of the same sign as the output's real part.
                let qs = if (R::from_f64(real[0]) * &qe.w
                    + R::from_f64(real[1]) * qe.v.x()
                    + R::from_f64(real[2]) * qe.v.y()
                    + R::from_f64(real[3]) * qe.v.z())
                .is_negative()
                {
                    qe.neg()
                } else {
                    qe.clone()
                };
                let dr = se3_ref::dual_part(&qs, &vr);
                let scale = vr.norm() * 0.5;
                let out = [dq[4], dq[5], dq[6], dq[7]].map(|x| x.to_f64());
                let dw = (R::from_f64(out[0]) - &dr.w).abs();
                let dv = V3::from_f64([out[1], out[2], out[3]]).sub(&dr.v).max_abs();
                let e = if scale.is_zero() {
                    if dw.is_zero() && dv.is_zero() {
                        0.0
                    } else {
                        f64::INFINITY
                    }
                } else {
                    (dw.max(dv) / &scale).to_f64() / eps
                };
                tally.add("dual: dual part", e, &input);
                let back = Displacement3::<T>::from_dual_quaternion(dq).unwrap();
                let dqr = Q::from_wxyz_f64(real);
                let dqd = Q::from_wxyz_f64(out);
                let tb = se3_ref::dual_translation(&dqr, &dqd);
                tally.add(
                    "from_dual: translation",
                    rel_err(arr(back.translation()), &tb, eps),
                    &input,
                );

                // Operations: a point, the inverse, a product with a fixed second displacement.
                let p = vec_t::<T>([0.7, -0.2, 1.1]);
                let pr = v3(p);
                let out = disp.transform_point(p);
                let rp = qe.rotate(&pr);
                let exact = rp.add(&vr);
                let scale = rp.norm() + vr.norm();
                tally.add(
                    "transform_point",
                    scaled_err(arr(out), &exact, &scale, eps),
                    &input,
                );
                let inv = disp.inverse();
                let ti = qe.conj().rotate(&vr).neg();
                tally.add(
                    "inverse: translation",
                    rel_err(arr(inv.translation()), &ti, eps),
                    &input,
                );
                let other = Displacement3::new(
                    UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), T::from_f64(0.3)),
                    p,
                );
                let prod = disp * other;
                let qo = q_ref(other.rotation());
                tally.add(
                    "compose: rotation",
                    quat_err(q_arr(prod.rotation()), &qe.mul(&qo), eps),
                    &input,
                );
                let tp = qe.rotate(&pr).add(&vr);
                tally.add(
                    "compose: translation",
                    scaled_err(arr(prod.translation()), &tp, &scale, eps),
                    &input,
                );
            }
        }
    }
    tally
}

#[test]
fn f64_within_4_eps() {
    run::<f64>(f64::EPSILON, 150).assert_within(4.0);
}

#[test]
fn f32_within_4_eps() {
    run::<f32>(f64::from(f32::EPSILON), 30).assert_within(4.0);
}

#[test]
#[ignore = "prints the table of docs/ACCURACY.md"]
fn report() {
    println!("f64\n{}", run::<f64>(f64::EPSILON, 150).table());
    println!("f32\n{}", run::<f32>(f64::from(f32::EPSILON), 30).table());
}
