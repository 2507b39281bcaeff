//! Rigid displacements (SE(3), and the SE(2) Jacobians) against the arbitrary-precision
//! reference (docs/CONVENTIONS.md, "Numerical standards"): every form of `Displacement3` both
//! ways, exp, log, powf, the operations, the adjoint, the SE(3) and SE(2) Jacobians and their
//! inverses, screw interpolation and the two means; on angles `10^-k` and `pi - 10^-k`
//! (k = 1..17), the double nearest pi, coordinate, near-coordinate and random axes,
//! translations from 1e-150 to 1e150 (1e-30 to 1e30 in f32), nearly pure translations (tiny
//! angles with large translations) and seeded random inputs; f64 and f32.
//!
//! Measures (units of eps = 2^-52 for f64, 2^-23 for f32; bound 4 everywhere):
//! - rotations (quaternions): the largest component error, over the sign; rotation matrices
//!   (the homogeneous block, `rotation_as`): the largest element error;
//! - rotation vectors `w`, translations, twists' linear parts: `|x - x_ref| / |x_ref|`;
//! - screw axes: `|n - n_ref|`; angles: the absolute error; the translation along the axis:
//!   the error over `|t|` (it is `n . t`, conditioned by `|t|`); the point over the size of
//!   its terms, `|t| (1 + |cot(angle/2)|) / 2`;
//! - dual parts: the largest component error over `|q_d|`;
//! - Jacobians, their inverses and the adjoint (elements): the blocks of entries of order 1
//!   absolute, the blocks linear in `v` (or `t`) over `|v|`;
//! - points displaced, compositions, inverses, sclerp: the error over the size of the terms
//!   added (`|R p| + |t|`, the points measure carried over); the means' translations over the
//!   largest input translation (the data's scale).
//!
//! The reference takes the exact bits of the input: a twist's six numbers, a displacement's
//! quaternion normalised exactly and its exact translation, a matrix its nearest rotation
//! (polar factor). The Jacobians are checked twice: against the closed forms evaluated at 192
//! bits (SE(3)) and against 192-bit central differences of exp and log (both groups).
//!
//! The report, docs/ACCURACY_SE3.md:
//! `cargo test -p rotkit --all-features --release --test se3_accuracy -- --ignored write_se3_report`.

#[allow(clippy::needless_range_loop)]
mod reference;
#[allow(dead_code)]
#[path = "reference/se3.rs"]
mod se3_ref;

use reference::{M3, Q, R, V3, abs_err, mat_err, quat_err, rel_err, vec_abs_err};
use rotkit::group::se2;
use rotkit::rigid::interpolate::sclerp;
use rotkit::rigid::mean::{bi_invariant_mean, decoupled_mean};
use rotkit::{
    Displacement3, Real, RotationMatrix, Screw, Twist2, Twist3, UnitQuaternion, UnitVector3,
    Vector3,
};
use std::collections::HashMap;
use std::f64::consts::PI;
use std::fmt::{Debug, Write as _};

/// The bar, in eps, for every function and every input.
const BOUND: f64 = 4.0;

// ---------------------------------------------------------------------------------------------
// Bookkeeping: the largest error per (function, input class), with the input that produced it.

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Class {
    Random,
    Small,
    NearPi,
    Pi,
    Scale,
    Pure,
    Noise,
}

impl Class {
    const ALL: [Class; 7] = [
        Class::Random,
        Class::Small,
        Class::NearPi,
        Class::Pi,
        Class::Scale,
        Class::Pure,
        Class::Noise,
    ];
    fn label(self) -> &'static str {
        match self {
            Class::Random => "random",
            Class::Small => "angle 1e-k",
            Class::NearPi => "pi - 1e-k",
            Class::Pi => "float pi",
            Class::Scale => "t 1e±k",
            Class::Pure => "nearly pure t",
            Class::Noise => "noise",
        }
    }
    fn describe(self) -> &'static str {
        match self {
            Class::Random => {
                "seeded random axes and angles in (0, pi), and the angles 1, 2, 2.5, 3, pi/2, \
                 with translations of norm 1e-2 .. 1e2 (and zero); the means: data spread 1e-12 \
                 .. 0.5 about random centres"
            }
            Class::Small => {
                "rotation angles 10^-k, k = 1..17, and 0, about coordinate, near-coordinate \
                 (1e-9) and a random axis, translations of norm about 1 and zero"
            }
            Class::NearPi => "rotation angles pi - 10^-k, k = 1..17, about the same axes",
            Class::Pi => "rotation angle exactly the float nearest pi, about the same axes",
            Class::Scale => {
                "every angle above with translations of norm 1e±10, 1e±30, 1e±150 (f32: to \
                 1e±30); registration: exact data with coordinates 2^-660 .. 2^660 (about \
                 1e±200; f32 2^±90) and power-of-two weights over 2^20 (below 2^40: class random)"
            }
            Class::Pure => {
                "nearly pure translations: angles 1e-9, 1e-12, 1e-15 with translations of norm \
                 1e6 and 1e12"
            }
            Class::Noise => {
                "homogeneous matrices: a rounded rotation block plus uniform noise of size \
                 1e-12 .. 1e-3 (reference: the polar factor of the noisy block); registration: \
                 5 to 10 well-spread weighted points displaced (and scaled), with noise 1e-9 .. \
                 0.1 (reference: the 192-bit optimum, Newton's iteration on Wahba's problem)"
            }
        }
    }
}

struct Cell {
    max: f64,
    count: usize,
    worst: String,
}

#[derive(Default)]
struct Tally {
    order: Vec<&'static str>,
    cells: HashMap<(&'static str, Class), Cell>,
}

impl Tally {
    fn add(&mut self, f: &'static str, class: Class, err: f64, input: &dyn Debug) {
        if !self.order.contains(&f) {
            self.order.push(f);
        }
        let cell = self.cells.entry((f, class)).or_insert(Cell {
            max: 0.0,
            count: 0,
            worst: String::new(),
        });
        cell.count += 1;
        // NaN counts as the worst error of all.
        if err.is_nan() || err > cell.max || cell.count == 1 {
            cell.max = if err.is_nan() { f64::INFINITY } else { err };
            cell.worst = format!("{input:?}");
        }
    }

    fn max_of(&self, f: &str) -> f64 {
        Class::ALL
            .iter()
            .filter_map(|&c| self.cells.get(&(f, c)))
            .map(|c| c.max)
            .fold(0.0, f64::max)
    }

    /// Every (function, class) over the bound, with its worst input.
    fn exceedances(&self) -> String {
        let mut s = String::new();
        for f in &self.order {
            for c in Class::ALL {
                if let Some(cell) = self.cells.get(&(*f, c)) {
                    if cell.max.is_nan() || cell.max > BOUND {
                        let _ = writeln!(
                            s,
                            "- {f} [{}]: {:.2} eps over {} inputs; worst input {}",
                            c.label(),
                            cell.max,
                            cell.count,
                            cell.worst
                        );
                    }
                }
            }
        }
        s
    }

    fn assert_within_bound(&self) {
        let bad = self.exceedances();
        assert!(bad.is_empty(), "errors above {BOUND} eps:\n{bad}");
        assert!(!self.order.is_empty(), "no measurements were made");
    }

    fn table(&self) -> String {
        let used: Vec<Class> = Class::ALL
            .into_iter()
            .filter(|&c| self.cells.keys().any(|(_, k)| *k == c))
            .collect();
        let mut s = String::from("| function | max |");
        for c in &used {
            let _ = write!(s, " {} |", c.label());
        }
        s.push_str("\n|---|---|");
        for _ in &used {
            s.push_str("---|");
        }
        s.push('\n');
        for f in &self.order {
            let _ = write!(s, "| {f} | **{:.2}** |", self.max_of(f));
            for &c in &used {
                match self.cells.get(&(*f, c)) {
                    Some(cell) => {
                        let _ = write!(s, " {:.2} |", cell.max);
                    }
                    None => s.push_str(" |"),
                }
            }
            s.push('\n');
        }
        s
    }

    fn count(&self) -> usize {
        self.cells.values().map(|c| c.count).sum()
    }
}

// ---------------------------------------------------------------------------------------------
// Inputs.

/// splitmix64 (Steele, Lea, Flood 2014): tiny, seeded, no dependency.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    fn direction(&mut self) -> [f64; 3] {
        loop {
            let v = [0, 1, 2].map(|_| self.range(-1.0, 1.0));
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if n > 0.1 && n <= 1.0 {
                return v.map(|x| x / n);
            }
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct Input {
    class: Class,
    angle: f64,
    axis: [f64; 3],
    t: [f64; 3],
}

const AXES: [[f64; 3]; 3] = [
    [0.0, 0.0, 1.0],
    [1e-9, -2e-9, 1.0],
    [-0.6172, 0.3086, 0.7236],
];
const DIRS: [[f64; 3]; 3] = [[0.3, -1.2, 0.7], [1.0, 0.0, 0.0], [-0.05, 0.4, 2.0]];

fn scaled(d: [f64; 3], s: f64) -> [f64; 3] {
    d.map(|x| x * s)
}

/// The hard angles with their class, and a few moderate ones (class random).
fn angles() -> Vec<(f64, Class)> {
    let mut a = vec![(0.0, Class::Small), (PI, Class::Pi)];
    for x in [1.0, 2.0, 2.5, 3.0, PI / 2.0] {
        a.push((x, Class::Random));
    }
    for k in 1..=17 {
        let e = 10f64.powi(-k);
        a.push((e, Class::Small));
        a.push((PI - e, Class::NearPi));
    }
    a
}

/// Every hard angle about every axis with unit-size and huge/tiny translations; nearly pure
/// translations; `n_random` random inputs.
fn inputs(max_exp: i32, n_random: usize, seed: u64) -> Vec<Input> {
    let mut v = Vec::new();
    for (angle, class) in angles() {
        for axis in AXES {
            v.push(Input {
                class,
                angle,
                axis,
                t: [0.0; 3],
            });
            for e in [-150i32, -30, -10, 0, 10, 30, 150] {
                if e.abs() > max_exp {
                    continue;
                }
                for d in DIRS {
                    let class = if e == 0 { class } else { Class::Scale };
                    v.push(Input {
                        class,
                        angle,
                        axis,
                        t: scaled(d, 10f64.powi(e)),
                    });
                }
            }
        }
    }
    for angle in [1e-9, 1e-12, 1e-15] {
        for axis in AXES {
            for s in [1e6, 1e12] {
                for d in DIRS {
                    v.push(Input {
                        class: Class::Pure,
                        angle,
                        axis,
                        t: scaled(d, s),
                    });
                }
            }
        }
    }
    let mut rng = Rng(seed);
    for _ in 0..n_random {
        let axis = rng.direction();
        let angle = rng.range(0.0, PI);
        let t = scaled(rng.direction(), 10f64.powf(rng.range(-2.0, 2.0)));
        v.push(Input {
            class: Class::Random,
            angle,
            axis,
            t,
        });
    }
    v
}

// ---------------------------------------------------------------------------------------------
// Conversions between rotkit and the reference.

fn v3<T: Real>(v: Vector3<T>) -> V3 {
    V3::from_f64(arr(v))
}

fn arr<T: Real>(v: Vector3<T>) -> [f64; 3] {
    [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()]
}

fn q_ref<T: Real>(q: UnitQuaternion<T>) -> Q {
    Q::from_wxyz_f64(q_arr(q)).normalized()
}

fn q_arr<T: Real>(q: UnitQuaternion<T>) -> [f64; 4] {
    q.to_wxyz().map(|x| x.to_f64())
}

fn vec_t<T: Real>(a: [f64; 3]) -> Vector3<T> {
    Vector3::new(T::from_f64(a[0]), T::from_f64(a[1]), T::from_f64(a[2]))
}

fn m3_of<T: Real>(r: [[T; 3]; 3]) -> M3 {
    M3::from_rows_f64(r.map(|row| row.map(|x| x.to_f64())))
}

/// `|out - r| / scale` (0/0 is 0, x/0 infinite).
fn scaled_err(out: [f64; 3], r: &V3, scale: &R, eps: f64) -> f64 {
    if !out.iter().all(|x| x.is_finite()) {
        return f64::INFINITY;
    }
    let d = V3::from_f64(out).sub(r).norm();
    if scale.is_zero() {
        return if d.is_zero() { 0.0 } else { f64::INFINITY };
    }
    (d / scale).to_f64() / eps
}

/// The element error of a block matrix: entries `abs(i, k)` absolute, the others over
/// `scale` (the blocks linear in `v`).
fn block_err<const N: usize>(
    out: &[[f64; N]; N],
    exact: &[[R; N]; N],
    linear: impl Fn(usize, usize) -> bool,
    scale: &R,
    eps: f64,
) -> f64 {
    let mut e = 0.0f64;
    for i in 0..N {
        for k in 0..N {
            if !out[i][k].is_finite() {
                return f64::INFINITY;
            }
            let d = (R::from_f64(out[i][k]) - &exact[i][k]).abs();
            let d = if linear(i, k) {
                if scale.is_zero() {
                    if d.is_zero() { 0.0 } else { f64::INFINITY }
                } else {
                    (d / scale).to_f64()
                }
            } else {
                d.to_f64()
            };
            e = e.max(d);
        }
    }
    e / eps
}

fn f6<T: Real>(m: [[T; 6]; 6]) -> [[f64; 6]; 6] {
    m.map(|r| r.map(|x| x.to_f64()))
}

// The SE(3) Jacobians' blocks linear in v: rows 3..6, columns 0..3.
fn se3_linear(i: usize, k: usize) -> bool {
    i >= 3 && k < 3
}

// ---------------------------------------------------------------------------------------------
// The measurements of one input.

fn measure<T: Real>(tally: &mut Tally, inp: &Input, eps: f64, jacobians: bool) {
    let c = inp.class;
    let input = (inp.angle, inp.axis, inp.t);
    let n = vec_t::<T>(inp.axis).normalize().unwrap();
    let angle = T::from_f64(inp.angle);
    let w = n.into_inner() * angle;
    let q = UnitQuaternion::from_axis_angle(n, angle);
    let tv = vec_t::<T>(inp.t);
    let (wr, vr) = (v3(w), v3(tv));
    let qe = q_ref(q);
    let disp = Displacement3::new(q, tv);

    // Parts, both ways.
    let d = Displacement3::from_parts(q, tv).unwrap();
    let e = quat_err(q_arr(d.rotation()), &qe, eps).max(rel_err(arr(d.translation()), &vr, eps));
    tally.add("from_parts (quaternion)", c, e, &input);
    let m = RotationMatrix::from(q);
    let mr = Q::from_matrix_nearest(&m3_of(m.to_rows()));
    let d = Displacement3::from_parts(m, tv).unwrap();
    let e = quat_err(q_arr(d.rotation()), &mr, eps).max(rel_err(arr(d.translation()), &vr, eps));
    tally.add("from_parts (matrix)", c, e, &input);
    let out = disp.rotation_as::<RotationMatrix<T>>();
    let e = mat_err(
        out.to_rows().map(|r| r.map(|x| x.to_f64())),
        &qe.to_matrix(),
        eps,
    );
    tally.add("rotation_as::<RotationMatrix>", c, e, &input);

    // Pose arrays: a quaternion off unit length by a few eps (a stored pose), normalised.
    let p = disp.to_pose_wxyz();
    let k = T::ONE + T::EPSILON * T::from_f64(3.0);
    let pw = [p[0] * k, p[1] * k, p[2] * k, p[3] * k, p[4], p[5], p[6]];
    let qp = Q::from_wxyz_f64([pw[0], pw[1], pw[2], pw[3]].map(|x| x.to_f64())).normalized();
    let d = Displacement3::from_pose_wxyz(pw).unwrap();
    let e = quat_err(q_arr(d.rotation()), &qp, eps).max(rel_err(arr(d.translation()), &vr, eps));
    tally.add("from_pose_wxyz", c, e, &input);
    let px = disp.to_pose_xyzw();
    let e = quat_err([px[3], px[0], px[1], px[2]].map(|x| x.to_f64()), &qe, eps).max(rel_err(
        [px[4], px[5], px[6]].map(|x| x.to_f64()),
        &vr,
        eps,
    ));
    tally.add("to_pose_xyzw", c, e, &input);

    // Homogeneous matrix, both ways.
    let h = disp.to_homogeneous();
    let block = [0, 1, 2].map(|i| [0, 1, 2].map(|j| h[i][j]));
    let col = [h[0][3], h[1][3], h[2][3]].map(|x| x.to_f64());
    let last_ok = h[3] == [T::ZERO, T::ZERO, T::ZERO, T::ONE];
    let e = mat_err(block.map(|r| r.map(|x| x.to_f64())), &qe.to_matrix(), eps)
        .max(rel_err(col, &vr, eps));
    tally.add(
        "to_homogeneous",
        c,
        if last_ok { e } else { f64::INFINITY },
        &input,
    );
    let hr = Q::from_matrix_nearest(&m3_of(block));
    let d = Displacement3::from_homogeneous(h).unwrap();
    let e = quat_err(q_arr(d.rotation()), &hr, eps).max(rel_err(arr(d.translation()), &vr, eps));
    tally.add("from_homogeneous", c, e, &input);

    // exp of the twist (w, t).
    let xi = Twist3::new(w, tv);
    let d = Displacement3::exp(xi);
    let qr = Q::from_rotation_vector(&wr);
    tally.add(
        "exp: rotation",
        c,
        quat_err(q_arr(d.rotation()), &qr, eps),
        &input,
    );
    let tr = se3_ref::exp_translation(&wr, &vr);
    tally.add(
        "exp: translation",
        c,
        rel_err(arr(d.translation()), &tr, eps),
        &input,
    );

    // log of the displacement (q, t); at pi, either sign of the axis.
    let lg = disp.log();
    let mut best = (f64::INFINITY, f64::INFINITY);
    for wl in [qe.log(), qe.log_other_sign()] {
        if wl.norm() > R::pi() + R::from_f64(1e-10) && !qe.w.is_zero() {
            continue;
        }
        let ew = rel_err(arr(lg.angular), &wl, eps);
        let ev = rel_err(arr(lg.linear), &se3_ref::log_linear(&wl, &vr), eps);
        if ew.max(ev) < best.0.max(best.1) {
            best = (ew, ev);
        }
    }
    tally.add("log: angular", c, best.0, &input);
    tally.add("log: linear", c, best.1, &input);

    // powf: exp(s log D), against exp(s log) of the exact input.
    for s in [0.3, 0.5, -0.5, 1.5] {
        let out = disp.powf(T::from_f64(s));
        let sr = R::from_f64(T::from_f64(s).to_f64());
        let mut best = (f64::INFINITY, f64::INFINITY);
        for wl in [qe.log(), qe.log_other_sign()] {
            if wl.norm() > R::pi() + R::from_f64(1e-10) && !qe.w.is_zero() {
                continue;
            }
            let vl = se3_ref::log_linear(&wl, &vr);
            let (ws, vs) = (wl.scale(&sr), vl.scale(&sr));
            let er = quat_err(q_arr(out.rotation()), &Q::from_rotation_vector(&ws), eps);
            let et = rel_err(
                arr(out.translation()),
                &se3_ref::exp_translation(&ws, &vs),
                eps,
            );
            if er.max(et) < best.0.max(best.1) {
                best = (er, et);
            }
        }
        tally.add("powf: rotation", c, best.0, &(input, s));
        tally.add("powf: translation", c, best.1, &(input, s));
    }

    // Screw, both ways.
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
                let tn = vr.norm();
                let ed = if tn.is_zero() {
                    abs_err(translation.to_f64(), &dr, eps)
                } else {
                    ((R::from_f64(translation.to_f64()) - &dr).abs() / &tn).to_f64() / eps
                };
                tally.add(
                    "to_screw: axis",
                    c,
                    vec_abs_err(arr(axis.into_inner()), &nr, eps),
                    &input,
                );
                tally.add(
                    "to_screw: angle",
                    c,
                    abs_err(angle.to_f64(), &ar, eps),
                    &input,
                );
                // The point over the size of its terms, |t| (1 + |cot(angle/2)|) / 2: the
                // perpendicular part t - n (n . t) cancels when t is nearly along the axis,
                // and the exact point then moves with the last bits of the axis (by up to
                // |t| eps per eps of n), so |p| itself is no scale for it.
                let cot = (&qe.canonical().w / qe.v.norm()).abs();
                let sc = vr.norm() * (cot + R::one()) * 0.5;
                tally.add(
                    "to_screw: point",
                    c,
                    scaled_err(arr(point), &pr, &sc, eps),
                    &input,
                );
                tally.add("to_screw: translation along axis", c, ed, &input);
                // And back: from the (rounded) screw, against (I - R) p + d n from its bits.
                let back = Displacement3::from_screw(Screw::Rotation {
                    axis,
                    point,
                    angle,
                    translation,
                })
                .unwrap();
                let qs = Q::from_axis_angle(&v3(axis.into_inner()), &R::from_f64(angle.to_f64()));
                let pp = v3(point);
                let perp = pp.sub(&qs.rotate(&pp));
                let along = v3(axis.into_inner()).scale(&R::from_f64(translation.to_f64()));
                let scale = perp.norm() + R::from_f64(translation.to_f64()).abs();
                tally.add(
                    "from_screw: rotation",
                    c,
                    quat_err(q_arr(back.rotation()), &qs, eps),
                    &input,
                );
                tally.add(
                    "from_screw: translation",
                    c,
                    scaled_err(arr(back.translation()), &perp.add(&along), &scale, eps),
                    &input,
                );
            }
            // An error only where the exact point lies beyond the largest float.
            Err(rotkit::Error::PoleOverflow { .. })
                if pr.max_abs() > R::from_f64(T::MAX.to_f64()) => {}
            other => tally.add(
                "to_screw: point",
                c,
                f64::INFINITY,
                &(input, format!("{other:?}")),
            ),
        }
    } else {
        // The identity rotation: a pure translation, tagged as such.
        let ok = matches!(disp.to_screw(), Ok(Screw::Translation { .. }));
        tally.add(
            "to_screw: axis",
            c,
            if ok { 0.0 } else { f64::INFINITY },
            &input,
        );
        if let Ok(s) = disp.to_screw() {
            let back = Displacement3::from_screw(s).unwrap();
            tally.add(
                "from_screw: translation",
                c,
                rel_err(arr(back.translation()), &vr, eps),
                &input,
            );
        }
    }

    // Dual quaternion, both ways.
    let dq = disp.to_dual_quaternion();
    let real = [dq[0], dq[1], dq[2], dq[3]].map(|x| x.to_f64());
    tally.add(
        "to_dual_quaternion: real",
        c,
        quat_err(real, &qe, eps),
        &input,
    );
    // Against the reference of the same sign as the output's real part.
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
    tally.add("to_dual_quaternion: dual", c, e, &input);
    let back = Displacement3::<T>::from_dual_quaternion(dq).unwrap();
    let dqr = Q::from_wxyz_f64(real);
    let dqd = Q::from_wxyz_f64(out);
    let tb = se3_ref::dual_translation(&dqr, &dqd);
    tally.add(
        "from_dual_quaternion: rotation",
        c,
        quat_err(q_arr(back.rotation()), &dqr.normalized(), eps),
        &input,
    );
    tally.add(
        "from_dual_quaternion: translation",
        c,
        rel_err(arr(back.translation()), &tb, eps),
        &input,
    );

    // Operations: a point, a free vector, the inverse, a product with a fixed second
    // displacement, the adjoint.
    let p = vec_t::<T>([0.7, -0.2, 1.1]);
    let pr = v3(p);
    let rp = qe.rotate(&pr);
    let scale = rp.norm() + vr.norm();
    tally.add(
        "transform_point",
        c,
        scaled_err(arr(disp.transform_point(p)), &rp.add(&vr), &scale, eps),
        &input,
    );
    tally.add(
        "transform_vector",
        c,
        rel_err(arr(disp.transform_vector(p)), &rp, eps),
        &input,
    );
    let back = disp.inverse_transform_point(p);
    let exact = qe.conj().rotate(&pr.sub(&vr));
    let sc = pr.norm() + vr.norm();
    tally.add(
        "inverse_transform_point",
        c,
        scaled_err(arr(back), &exact, &sc, eps),
        &input,
    );
    let inv = disp.inverse();
    let ti = qe.conj().rotate(&vr).neg();
    tally.add(
        "inverse",
        c,
        quat_err(q_arr(inv.rotation()), &qe.conj(), eps).max(rel_err(
            arr(inv.translation()),
            &ti,
            eps,
        )),
        &input,
    );
    let other = Displacement3::new(
        UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), T::from_f64(0.3)),
        p,
    );
    let qo = q_ref(other.rotation());
    for (name, prod) in [
        ("compose (disp * other)", disp * other),
        ("compose (other.then(disp))", other.then(disp)),
    ] {
        let e = quat_err(q_arr(prod.rotation()), &qe.mul(&qo), eps).max(scaled_err(
            arr(prod.translation()),
            &rp.add(&vr),
            &scale,
            eps,
        ));
        tally.add(name, c, e, &input);
    }
    let ad = f6(disp.adjoint());
    let rm = qe.to_matrix();
    let tr_m = M3::hat(&vr).mul(&rm);
    let exact: [[R; 6]; 6] = core::array::from_fn(|i| {
        core::array::from_fn(|k| match (i < 3, k < 3) {
            (true, true) => rm.get(i, k).clone(),
            (true, false) => R::zero(),
            (false, true) => tr_m.get(i - 3, k).clone(),
            (false, false) => rm.get(i - 3, k - 3).clone(),
        })
    });
    tally.add(
        "adjoint",
        c,
        block_err(&ad, &exact, se3_linear, &vr.norm(), eps),
        &input,
    );

    if !jacobians {
        return;
    }
    // The SE(3) Jacobians of exp(w, t), elements: against the closed forms at 192 bits, and
    // against 192-bit central differences (skipped at angle 0: the differences' steps of 1e-25
    // then meet the reference's closed forms at 1e-25 rad, below their range).
    let vn = vr.norm();
    let exact_l = se3_ref::left_jacobian(&wr, &vr);
    let exact_li = se3_ref::left_jacobian_inverse(&wr, &vr);
    let (mw, mv) = (wr.neg(), vr.neg());
    let exact_r = se3_ref::left_jacobian(&mw, &mv);
    let exact_ri = se3_ref::left_jacobian_inverse(&mw, &mv);
    let outs = [
        ("Twist3::left_jacobian", f6(xi.left_jacobian())),
        (
            "Twist3::left_jacobian_inverse",
            f6(xi.left_jacobian_inverse()),
        ),
        ("Twist3::right_jacobian", f6(xi.right_jacobian())),
        (
            "Twist3::right_jacobian_inverse",
            f6(xi.right_jacobian_inverse()),
        ),
    ];
    for ((name, out), exact) in outs.iter().zip([&exact_l, &exact_li, &exact_r, &exact_ri]) {
        tally.add(name, c, block_err(out, exact, se3_linear, &vn, eps), &input);
    }
    if inp.angle != 0.0 {
        let fd_l = se3_ref::jacobian_fd(&wr, &vr, true);
        let fd_r = se3_ref::jacobian_fd(&wr, &vr, false);
        let fds = [
            (
                "Twist3::left_jacobian (vs central differences)",
                fd_l.clone(),
            ),
            (
                "Twist3::left_jacobian_inverse (vs central differences)",
                se3_ref::inv6_lower(&fd_l),
            ),
            (
                "Twist3::right_jacobian (vs central differences)",
                fd_r.clone(),
            ),
            (
                "Twist3::right_jacobian_inverse (vs central differences)",
                se3_ref::inv6_lower(&fd_r),
            ),
        ];
        for ((_, out), (name, exact)) in outs.iter().zip(fds) {
            tally.add(
                name,
                c,
                block_err(out, &exact, se3_linear, &vn, eps),
                &input,
            );
        }
    }

    // The SE(2) Jacobians of (vx, vy, omega) = (t_x, t_y, signed angle), against 192-bit
    // central differences (angle 0 skipped as above).
    if inp.angle != 0.0 && inp.axis == AXES[2] {
        let x = Twist2::new(tv.x, tv.y, angle);
        let xr = [x.vx, x.vy, x.omega].map(|a| R::from_f64(a.to_f64()));
        let v2 = (xr[0].sq() + xr[1].sq()).sqrt();
        let lin = |i: usize, k: usize| i < 2 && k == 2;
        let fd_l = se3_ref::jacobian2_fd(&xr, true);
        let fd_r = se3_ref::jacobian2_fd(&xr, false);
        let m = |j: rotkit::Matrix3<T>| j.to_rows().map(|r| r.map(|a| a.to_f64()));
        for (name, out, exact) in [
            ("se2::left_jacobian", m(se2::left_jacobian(x)), fd_l.clone()),
            (
                "se2::left_jacobian_inverse",
                m(se2::left_jacobian_inverse(x)),
                se3_ref::inverse3(&fd_l),
            ),
            (
                "se2::right_jacobian",
                m(se2::right_jacobian(x)),
                fd_r.clone(),
            ),
            (
                "se2::right_jacobian_inverse",
                m(se2::right_jacobian_inverse(x)),
                se3_ref::inverse3(&fd_r),
            ),
        ] {
            tally.add(name, c, block_err(&out, &exact, lin, &v2, eps), &input);
        }
    }
}

/// Homogeneous matrices with noise: `from_homogeneous_nearest` against the polar factor of
/// the noisy block (the translation column copied).
fn noise_suite<T: Real>(tally: &mut Tally, eps: f64, seed: u64, n: usize) {
    let mut rng = Rng(seed);
    for i in 0..n {
        let axis = rng.direction();
        let angle = if i % 3 == 0 {
            PI - 10f64.powf(-rng.range(1.0, 7.0))
        } else {
            rng.range(0.0, PI)
        };
        let noise = 10f64.powf(-rng.range(3.0, 12.0));
        let q = UnitQuaternion::from_axis_angle(
            vec_t::<T>(axis).normalize().unwrap(),
            T::from_f64(angle),
        );
        let tv = vec_t::<T>(scaled(rng.direction(), 10f64.powf(rng.range(-3.0, 3.0))));
        let mut h = Displacement3::new(q, tv).to_homogeneous();
        for row in h.iter_mut().take(3) {
            for x in row.iter_mut().take(3) {
                *x += T::from_f64(rng.range(-noise, noise));
            }
        }
        let block = [0, 1, 2].map(|i| [0, 1, 2].map(|j| h[i][j]));
        let exact = Q::from_matrix_nearest(&m3_of(block));
        let input = (angle, axis, noise);
        match Displacement3::from_homogeneous_nearest(h) {
            Ok(d) => {
                let e = quat_err(q_arr(d.rotation()), &exact, eps).max(rel_err(
                    arr(d.translation()),
                    &v3(tv),
                    eps,
                ));
                tally.add("from_homogeneous_nearest", Class::Noise, e, &input);
            }
            Err(e) => tally.add(
                "from_homogeneous_nearest",
                Class::Noise,
                f64::INFINITY,
                &(input, e.to_string()),
            ),
        }
    }
}

fn vt<T: Real>(x: f64, y: f64, z: f64) -> Vector3<T> {
    Vector3::new(T::from_f64(x), T::from_f64(y), T::from_f64(z))
}

fn angle_class(angle: f64) -> Class {
    if angle == PI {
        Class::Pi
    } else if angle > 3.1 {
        Class::NearPi
    } else if angle < 0.5 {
        Class::Small
    } else {
        Class::Random
    }
}

/// sclerp between `a` and `a exp(xi)`, the relative angle hard, the translation of scale `s`.
fn sclerp_suite<T: Real>(tally: &mut Tally, eps: f64, max_exp: i32) {
    let n = vt::<T>(-0.6172, 0.3086, 0.7236);
    let n = n / n.norm();
    let mut cases: Vec<(f64, f64, Class)> = Vec::new();
    for (angle, class) in angles() {
        if angle == 0.0 {
            continue;
        }
        for e in [-150i32, -30, 0, 30, 150] {
            if e.abs() <= max_exp {
                let cl = if e == 0 { class } else { Class::Scale };
                cases.push((angle, 10f64.powi(e), cl));
            }
        }
    }
    for angle in [1e-9, 1e-12, 1e-15] {
        cases.push((angle, 1e6, Class::Pure));
        cases.push((angle, 1e12, Class::Pure));
    }
    for (angle, s, class) in cases {
        let s = T::from_f64(s);
        let a = Displacement3::exp(Twist3::new(vt(0.3, -0.2, 0.4), vt::<T>(1.0, -2.0, 0.5) * s));
        for lin in [vt::<T>(0.3, -1.2, 0.7), n * T::TWO] {
            let xi = Twist3::new(n * T::from_f64(angle), lin * s);
            let b = a * Displacement3::exp(xi);
            for t in [1e-3, 0.5, 0.7, 0.999] {
                let t = T::from_f64(t);
                let out = sclerp(a, b, t);
                let (qr, tr) = se3_ref::sclerp_ref(a, b, t);
                let input = (angle, s.to_f64(), t.to_f64(), arr(lin));
                tally.add(
                    "sclerp: rotation",
                    class,
                    quat_err(q_arr(out.rotation()), &qr, eps),
                    &input,
                );
                let ta = v3(a.translation());
                let scale = ta.norm() + tr.sub(&ta).norm();
                tally.add(
                    "sclerp: translation",
                    class,
                    scaled_err(arr(out.translation()), &tr, &scale, eps),
                    &input,
                );
            }
        }
    }
}

/// The bi-invariant and decoupled means of three weighted displacements about a centre.
fn mean_suite<T: Real>(tally: &mut Tally, eps: f64, max_k: i32, max_exp: i32) {
    let near_pi = [PI - 1e-3, PI - 10f64.powi(-max_k.min(9))];
    for centre_angle in [0.0, 1e-9, 1.0, 2.5, near_pi[0], near_pi[1]] {
        for spread in [1e-12, 1e-6, 0.1, 0.5] {
            for e in [-150i32, -30, 0, 30, 150] {
                if e.abs() > max_exp {
                    continue;
                }
                let class = if e != 0 {
                    Class::Scale
                } else {
                    angle_class(centre_angle)
                };
                let (spread, s) = (T::from_f64(spread), T::from_f64(10f64.powi(e)));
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
                let input = (centre_angle, spread.to_f64(), s.to_f64());
                let scale = ds
                    .iter()
                    .map(|d| v3(d.translation()).norm())
                    .fold(R::zero(), R::max);
                let m = bi_invariant_mean(&ds, Some(&w)).unwrap();
                let (qr, tr) = se3_ref::mean_ref(&ds, &w, m.rotation());
                tally.add(
                    "bi_invariant_mean: rotation",
                    class,
                    quat_err(q_arr(m.rotation()), &qr, eps),
                    &input,
                );
                tally.add(
                    "bi_invariant_mean: translation",
                    class,
                    scaled_err(arr(m.translation()), &tr, &scale, eps),
                    &input,
                );
                let m = decoupled_mean(&ds, Some(&w)).unwrap();
                let (qr, tr) = se3_ref::decoupled_mean_ref(&ds, &w, m.rotation());
                tally.add(
                    "decoupled_mean: rotation",
                    class,
                    quat_err(q_arr(m.rotation()), &qr, eps),
                    &input,
                );
                tally.add(
                    "decoupled_mean: translation",
                    class,
                    scaled_err(arr(m.translation()), &tr, &scale, eps),
                    &input,
                );
            }
        }
    }
}

/// Point-set registration: exact data (the rational rotation q = (1, 2, 2, 4) / 5, whose
/// matrix is M / 25 with integer M, so that `from = 25 k 2^ea` and `to = M k 2^eb + t` are
/// exact) at scales 2^-660..2^660 (1e-200..1e200; f32 2^-90..2^90), fits of condition
/// number at most 30, and noisy well-spread
/// sets against the 192-bit optimum. Rotations: the angle to the reference; translations:
/// the error over the size of the terms of `t = c_to - s R c_from` (`|c_to| + s |c_from|`);
/// scales: relative.
fn register_suite<T: Real>(tally: &mut Tally, eps: f64, n_cases: usize) {
    use rotkit::uses::register::{register_rigid, register_similarity};
    let max_e = if eps > 1e-10 { 90.0 } else { 660.0 };
    let qr = Q::from_wxyz_f64([1.0, 2.0, 2.0, 4.0]).normalized();
    let m = qr
        .to_matrix()
        .to_rows_f64()
        .map(|r| r.map(|x| (x * 25.0).round()));
    let apply = |v: [f64; 3]| m.map(|r| r[0] * v[0] + r[1] * v[1] + r[2] * v[2]);
    let mut rng = Rng(0x7e9);
    let to_t = |v: [f64; 3]| vec_t::<T>(v);
    let angle_of = |q: UnitQuaternion<T>, r: &Q| q_ref(q).angle_between(r).to_f64() / eps;
    let t_err = |fit: &rotkit::uses::register::Registration<T>,
                 t: &V3,
                 from: &[[f64; 3]],
                 to: &[[f64; 3]],
                 w: &[f64]| {
        let total = w.iter().fold(R::zero(), |s, x| s + R::from_f64(*x));
        let c = |p: &[[f64; 3]]| {
            let mut c = V3::zero();
            for (x, wi) in p.iter().zip(w) {
                c = c.add(&V3::from_f64(*x).scale(&R::from_f64(*wi)));
            }
            c.scale(&(R::one() / &total)).norm()
        };
        let scale = c(to) + c(from) * R::from_f64(fit.scale.to_f64());
        scaled_err(arr(fit.displacement.translation()), t, &scale, eps)
    };
    for case in 0..n_cases {
        let n = 4 + case % 5;
        let k: Vec<[f64; 3]> = (0..n)
            .map(|_| [0, 1, 2].map(|_| rng.range(-20.0, 20.0).round()))
            .collect();
        // Well spread (no three-point degeneracy): the fit is well conditioned.
        let c0 = Vector3::from(k[0]);
        let spread = k
            .iter()
            .map(|v| {
                (Vector3::from(*v) - c0)
                    .cross(Vector3::from(k[1]) - c0)
                    .norm()
            })
            .fold(0.0, f64::max);
        if spread == 0.0 {
            continue;
        }
        let ea = rng.range(-max_e, max_e) as i32;
        let sim = case % 2 == 1;
        let eb = if sim {
            (ea + rng.range(-60.0, 60.0) as i32).clamp(-max_e as i32, max_e as i32)
        } else {
            ea
        };
        let tk = [0, 1, 2].map(|_| rng.range(-8.0, 8.0).round());
        let t = tk.map(|x| x * 2f64.powi(eb));
        let from: Vec<[f64; 3]> = k
            .iter()
            .map(|v| v.map(|x| x * 25.0 * 2f64.powi(ea)))
            .collect();
        let to: Vec<[f64; 3]> = k
            .iter()
            .map(|v| {
                let r = apply(*v);
                [0, 1, 2].map(|i| r[i] * 2f64.powi(eb) + t[i])
            })
            .collect();
        let w: Vec<f64> = (0..n)
            .map(|_| 2f64.powi(rng.range(0.0, 20.0) as i32))
            .collect();
        let (fv, tv): (Vec<Vector3<T>>, Vec<Vector3<T>>) = (
            from.iter().map(|p| to_t(*p)).collect(),
            to.iter().map(|p| to_t(*p)).collect(),
        );
        let wt: Vec<T> = w.iter().map(|x| T::from_f64(*x)).collect();
        // The data must be exact in T (f32: 24 bits hold the integer products).
        if fv.iter().zip(&from).any(|(a, b)| arr(*a) != *b)
            || tv.iter().zip(&to).any(|(a, b)| arr(*a) != *b)
        {
            continue;
        }
        let class = if ea.abs() < 40 {
            Class::Random
        } else {
            Class::Scale
        };
        let input = (case, ea, eb);
        let fit = if sim {
            register_similarity(&fv, &tv, Some(&wt))
        } else {
            register_rigid(&fv, &tv, Some(&wt))
        };
        let Ok(fit) = fit else {
            tally.add(
                "register (exact data): rotation",
                class,
                f64::INFINITY,
                &input,
            );
            continue;
        };
        // Well-conditioned fits only (as tests/register.rs): the exact data's centred points
        // round, and a fit's error is that rounding times its condition number, whatever the
        // method.
        let (_, _, _, cond) =
            se3_ref::register_optimum(&from, &to, &w, q_arr(fit.displacement.rotation()), sim);
        if cond > 30.0 {
            continue;
        }
        tally.add(
            "register (exact data): rotation",
            class,
            angle_of(fit.displacement.rotation(), &qr),
            &input,
        );
        tally.add(
            "register (exact data): translation",
            class,
            t_err(&fit, &V3::from_f64(t), &from, &to, &w),
            &input,
        );
        if sim {
            let s = 2f64.powi(eb - ea);
            tally.add(
                "register_similarity (exact data): scale",
                class,
                ((fit.scale.to_f64() / s) - 1.0).abs() / eps,
                &input,
            );
        }
    }
    // Noisy, well-spread sets against the optimum.
    for case in 0..n_cases {
        let n = 5 + case % 6;
        let q = UnitQuaternion::<T>::from_axis_angle(
            vec_t::<T>(rng.direction()).normalize().unwrap(),
            T::from_f64(rng.range(0.0, PI)),
        );
        let d = Displacement3::new(
            q,
            vec_t::<T>(scaled(rng.direction(), 10f64.powf(rng.range(-2.0, 3.0)))),
        );
        let noise = [1e-9, 1e-5, 1e-3, 0.1][case % 4];
        let sim = case % 2 == 1;
        let s = if sim { rng.range(0.2, 5.0) } else { 1.0 };
        let from: Vec<[f64; 3]> = (0..n)
            .map(|_| [0, 1, 2].map(|_| T::from_f64(rng.range(-1.0, 1.0)).to_f64()))
            .collect();
        let to: Vec<[f64; 3]> = from
            .iter()
            .map(|p| {
                let x = d.transform_point(to_t(*p)) * T::from_f64(s);
                let e = [0, 1, 2].map(|_| rng.range(-noise, noise));
                arr(x + to_t(e))
            })
            .collect();
        let w: Vec<f64> = (0..n)
            .map(|_| T::from_f64(rng.range(0.2, 3.0)).to_f64())
            .collect();
        let (fv, tv): (Vec<Vector3<T>>, Vec<Vector3<T>>) = (
            from.iter().map(|p| to_t(*p)).collect(),
            to.iter().map(|p| to_t(*p)).collect(),
        );
        let wt: Vec<T> = w.iter().map(|x| T::from_f64(*x)).collect();
        let fit = if sim {
            register_similarity(&fv, &tv, Some(&wt))
        } else {
            register_rigid(&fv, &tv, Some(&wt))
        }
        .unwrap();
        let (oq, os, ot, cond) =
            se3_ref::register_optimum(&from, &to, &w, q_arr(fit.displacement.rotation()), sim);
        let input = (case, noise, cond);
        tally.add(
            "register (noisy, vs the optimum): rotation",
            Class::Noise,
            angle_of(fit.displacement.rotation(), &oq),
            &input,
        );
        tally.add(
            "register (noisy, vs the optimum): translation",
            Class::Noise,
            t_err(&fit, &ot, &from, &to, &w),
            &input,
        );
        if sim {
            tally.add(
                "register_similarity (noisy, vs the optimum): scale",
                Class::Noise,
                ((R::from_f64(fit.scale.to_f64()) / &os) - R::one())
                    .abs()
                    .to_f64()
                    / eps,
                &input,
            );
        }
    }
}

/// Everything, in `T`: `n_random` random inputs; every `stride`-th structured input (a
/// stride prime to the 22 translations per angle and axis, so every class is visited); the
/// Jacobians on every `jac_every`-th of those.
fn run<T: Real>(n_random: usize, stride: usize, jac_every: usize) -> Tally {
    let eps = T::EPSILON.to_f64();
    let max_exp = if eps > 1e-10 { 30 } else { 150 };
    let mut tally = Tally::default();
    let all = inputs(max_exp, n_random, 0x5e3);
    for (i, inp) in all.iter().enumerate().filter(|(i, _)| i % stride == 0) {
        measure::<T>(&mut tally, inp, eps, (i / stride).is_multiple_of(jac_every));
    }
    noise_suite::<T>(&mut tally, eps, 0xa11, n_random.max(50));
    sclerp_suite::<T>(&mut tally, eps, max_exp);
    mean_suite::<T>(&mut tally, eps, if eps > 1e-10 { 7 } else { 17 }, max_exp);
    register_suite::<T>(&mut tally, eps, (n_random / 4).max(20));
    tally
}

#[test]
fn f64_within_4_eps() {
    run::<f64>(30, 7, 3).assert_within_bound();
}

#[test]
fn f32_within_4_eps() {
    run::<f32>(30, 7, 3).assert_within_bound();
}

/// The finite differences agree with the closed forms (a check of the reference itself: the
/// two are independent), to far below an eps.
#[test]
fn reference_jacobians_agree() {
    for (angle, t) in [
        (1e-17, 1.0),
        (1e-8, 1e150),
        (1.0, 1e-150),
        (PI - 1e-17, 3.0),
        (3.0, 0.0),
    ] {
        let n = V3::from_f64([-0.6172, 0.3086, 0.7236]).normalized();
        let w = n.scale(&R::from_f64(angle));
        let v = V3::from_f64(scaled([0.3, -1.2, 0.7], t));
        let a = se3_ref::left_jacobian(&w, &v);
        let b = se3_ref::jacobian_fd(&w, &v, true);
        let out = a.clone().map(|r| r.map(|x| x.to_f64()));
        let _ = out;
        let vn = v.norm();
        let mut e = 0.0f64;
        for i in 0..6 {
            for k in 0..6 {
                let d = (&a[i][k] - &b[i][k]).abs();
                let d = if se3_linear(i, k) && !vn.is_zero() {
                    d / &vn
                } else {
                    d
                };
                e = e.max(d.to_f64());
            }
        }
        assert!(e < 1e-25, "angle {angle}, t {t}: {e}");
    }
}

/// Regenerates docs/ACCURACY_SE3.md (and asserts nothing: the tests above do):
/// `cargo test -p rotkit --all-features --release --test se3_accuracy -- --ignored write_se3_report`.
#[test]
#[ignore = "writes docs/ACCURACY_SE3.md; run explicitly"]
fn write_se3_report() {
    let f64s = run::<f64>(2000, 1, 1);
    let f32s = run::<f32>(2000, 1, 1);
    let mut doc = String::from(
        "# Accuracy: rigid displacements (SE(3), and the SE(2) Jacobians)\n\nGenerated by\n\n```sh\n\
         cargo test -p rotkit --all-features --release --test se3_accuracy -- --ignored write_se3_report\n```\n\n\
         (`crates/rotkit/tests/se3_accuracy.rs`; do not edit by hand). Every function is measured \
         against the arbitrary-precision reference (`crates/rotkit/tests/reference`, astro-float \
         at 192 bits) computed from the exact bits of the input. The bar is **4 eps** for every \
         function on every input; `cargo test -p rotkit --all-features --test se3_accuracy` \
         asserts it on a smaller sample. Each cell is the largest error measured for that \
         function and input class.\n\n",
    );
    let _ = writeln!(
        doc,
        "Measures: quaternions, the smaller over the sign of the largest component error; \
         rotation matrices, the largest element error; translations, rotation vectors, twists' \
         linear parts, `|x - x_ref| / |x_ref|`; screw axes `|n - n_ref|`, angles the absolute \
         error, the translation along the axis over `|t|`, the point over the size of its \
         terms `|t| (1 + |cot(angle/2)|) / 2` (its part `t - n (n . t)` cancels when `t` is \
         nearly along the axis, where the exact point moves with the last bits of the axis); dual parts over \
         `|q_d|`; points displaced, compositions, sclerp's translation over the size of the \
         terms added (`|R p| + |t|`); the means' translations over the largest input \
         translation; Jacobians, their inverses and the adjoint, elementwise: the blocks of \
         entries of order 1 absolute, the blocks linear in the translation over `|v|`. A row \
         with two parts (`: rotation`, `: translation`) reports each; a row without, the larger.\n"
    );
    let _ = writeln!(
        doc,
        "The Jacobians' reference: the closed forms (Barfoot and Furgale 2014) at 192 bits, and \
         independently 192-bit central differences of exp and log (step 1e-25; the inverses \
         are the exact inverses of the differenced Jacobians); the two agree to below 1e-25 \
         (`reference_jacobians_agree`). SE(2) (`group::se2`, on `(vx, vy, omega)`): the \
         translation and angle of each input (about z). `compose` rows: the product with a \
         fixed second displacement, by `*` and by `then`. Powers `powf(s)` for s = 0.3, 0.5, \
         -0.5, 1.5. Registration (`uses::register`, rigid and similarity): rotations the angle \
         to the reference, translations over `|c_to| + s |c_from|` (the terms of \
         `t = c_to - s R c_from`), scales relative; exact data use the rational rotation \
         (1, 2, 2, 4) / 5, whose matrix is an integer matrix over 25, on sets whose fit has \
         a condition number of at most 30 (the rounding of the centred points times the \
         condition bounds any method).\n"
    );
    for (name, t) in [("f64", &f64s), ("f32", &f32s)] {
        let _ = writeln!(
            doc,
            "## {name} (errors in eps = 2^{}; {} measurements)\n",
            if name == "f64" { "-52" } else { "-23" },
            t.count()
        );
        doc.push_str(&t.table());
        let bad = t.exceedances();
        if bad.is_empty() {
            let _ = writeln!(doc, "\nNo measurement exceeds {BOUND} eps.\n");
        } else {
            let _ = writeln!(doc, "\nOver {BOUND} eps:\n\n{bad}");
        }
    }
    doc.push_str("## Input classes\n\n");
    for c in Class::ALL {
        let _ = writeln!(doc, "- **{}**: {}.", c.label(), c.describe());
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/ACCURACY_SE3.md");
    std::fs::write(path, &doc).expect("write docs/ACCURACY_SE3.md");
    println!("{doc}");
}

// powf's closed-form translation against the twist route, and the group law of powers.
proptest::proptest! {
    #[test]
    fn powf_is_exp_of_scaled_log(
        w in proptest::array::uniform3(-1.8f64..1.8),
        v in proptest::array::uniform3(-10.0f64..10.0),
        s in -2.0f64..2.0,
        r in -1.0f64..1.0,
    ) {
        let d = Displacement3::exp(Twist3::new(Vector3::from(w), Vector3::from(v)));
        let twist_route = Displacement3::exp(d.log() * s);
        let p = d.powf(s);
        let tol = 1e-13 * (1.0 + Vector3::from(v).norm());
        proptest::prop_assert!((p.translation() - twist_route.translation()).norm() < tol);
        proptest::prop_assert!(p.rotation().angle_to(twist_route.rotation()) < 1e-14);
        // D^s D^r = D^(s + r) (one screw, one axis).
        let sum = d.powf(s) * d.powf(r);
        let direct = d.powf(s + r);
        proptest::prop_assert!((sum.translation() - direct.translation()).norm() < 4.0 * tol);
    }
}

#[test]
fn powf_at_the_largest_translations_is_finite() {
    let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 2.0);
    let d = Displacement3::new(q, Vector3::new(f64::MAX, -f64::MAX, f64::MAX / 2.0));
    // Across the axis the factor sin(s h) / sin(h) is below 1 here: no overflow for s = 0.5.
    let p = d.powf(0.5);
    assert!(p.is_finite(), "{p:?}");
    assert_eq!(d.powf(1.0).rotation(), d.rotation().canonical());
    assert_eq!(
        Displacement3::<f64>::from_translation(Vector3::X)
            .powf(3.0)
            .translation(),
        Vector3::new(3.0, 0.0, 0.0)
    );
}
