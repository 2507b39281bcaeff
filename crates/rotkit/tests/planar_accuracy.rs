//! Planar displacements against the arbitrary-precision reference (docs/CONVENTIONS.md, "Numerical
//! standards"): every conversion between the forms, exp and log, and the operations, on angles
//! within 10^-k of 0 and of pi (k up to 17), the doubles nearest pi and pi/2, huge and tiny
//! translations, noisy homogeneous matrices and seeded random inputs; in f64 and in f32.
//!
//! Measures (units of eps = 2^-52 for f64, 2^-23 for f32; bound 4 everywhere):
//! - angles (every output `theta`, `omega`): the absolute error against the exact angle of the
//!   input wrapped into `(-pi, pi]`;
//! - matrices: the largest element error;
//! - translations, pole centers, twists' linear parts: `|v - v_ref| / |v_ref|`;
//! - points displaced, compositions, inverses, poses about an origin: the error over the size of
//!   the terms that are added (`|R p| + |t|`: a rigid displacement adds a rotated point and a
//!   translation, so this is the points measure `|x' - x'_ref| / |x|` of docs/CONVENTIONS.md carried over).
//!
//! The reference takes the exact bits of the input: a pose `(dx, dy, theta)` stands for the
//! exact rotation by `theta`, a homogeneous matrix for the nearest rotation (polar factor) of its
//! block, `normalize(m11 + m22, m21 - m12)`, and its exact translation.
//!
//! The table, docs/ACCURACY_PLANAR.md: `cargo test -p rotkit --release --test planar_accuracy -- --ignored report`.

// (`reference` belongs to the spatial accuracy tests; its index loops read as the formulas do.)
#[allow(clippy::needless_range_loop)]
mod reference;

use reference::{M3, R, abs_err, mat_err};
use rotkit::{Displacement2, Pole, Real, Twist2, Vector2};
use std::collections::BTreeMap;
use std::f64::consts::{FRAC_PI_2, PI};

// ---- planar reference helpers -----------------------------------------------------------

/// A 2-vector of reference reals.
#[derive(Clone, Debug)]
struct V2(R, R);

impl V2 {
    fn from_f64(x: f64, y: f64) -> V2 {
        V2(R::from_f64(x), R::from_f64(y))
    }
    fn add(&self, o: &V2) -> V2 {
        V2(&self.0 + &o.0, &self.1 + &o.1)
    }
    fn sub(&self, o: &V2) -> V2 {
        V2(&self.0 - &o.0, &self.1 - &o.1)
    }
    fn scale(&self, k: &R) -> V2 {
        V2(&self.0 * k, &self.1 * k)
    }
    fn perp(&self) -> V2 {
        V2(-&self.1, self.0.clone())
    }
    fn norm(&self) -> R {
        (self.0.sq() + self.1.sq()).sqrt()
    }
    fn is_zero(&self) -> bool {
        self.0.is_zero() && self.1.is_zero()
    }
}

/// The exact rotation by an angle: `(cos, sin)`, and the angle wrapped into `(-pi, pi]`.
#[derive(Clone, Debug)]
struct Rot {
    c: R,
    s: R,
    angle: R,
}

impl Rot {
    fn from_angle(theta: &R) -> Rot {
        Rot {
            c: theta.cos(),
            s: theta.sin(),
            angle: wrap(theta),
        }
    }
    /// The polar factor of a 2x2 block: the normalised rotation part `(a + d, c - b)`.
    fn from_block(a: f64, b: f64, c: f64, d: f64) -> Rot {
        let re = R::from_f64(a) + R::from_f64(d);
        let im = R::from_f64(c) - R::from_f64(b);
        let n = (re.sq() + im.sq()).sqrt();
        let angle = im.atan2(&re);
        Rot {
            c: re / &n,
            s: im / n,
            angle,
        }
    }
    fn rotate(&self, v: &V2) -> V2 {
        V2(
            &self.c * &v.0 - &self.s * &v.1,
            &self.s * &v.0 + &self.c * &v.1,
        )
    }
    fn inverse_rotate(&self, v: &V2) -> V2 {
        V2(
            &self.c * &v.0 + &self.s * &v.1,
            &self.c * &v.1 - &self.s * &v.0,
        )
    }
}

/// `x` wrapped into `(-pi, pi]`.
fn wrap(x: &R) -> R {
    let pi = R::pi();
    let two_pi = &pi * 2.0;
    let k = (x.to_f64() / (2.0 * PI)).round();
    let mut r = x - &two_pi * k;
    while r > pi {
        r = r - &two_pi;
    }
    while r <= -&pi {
        r = r + &two_pi;
    }
    r
}

/// `(I - R(theta)) v` by the half-angle form `1 - cos = 2 sin^2(theta/2)`: even the reference's
/// 192 bits cannot afford `v - R v` when `theta` is 1e-300.
fn one_minus(theta: &R, v: &V2) -> V2 {
    let h = (theta * 0.5).sin();
    let omc = h.sq() * 2.0;
    let s = theta.sin();
    V2(&omc * &v.0 + &s * &v.1, &omc * &v.1 - &s * &v.0)
}

/// The pole of `(R, t)`: `c = (I - R)^-1 t = (t + cot(theta/2) J t) / 2`.
fn pole_center(theta: &R, t: &V2) -> V2 {
    let h = theta * 0.5;
    let cot = h.cos() / h.sin();
    t.add(&t.perp().scale(&cot)).scale(&R::from_f64(0.5))
}

/// `V(w) v` with `a = sin w / w`, `b = 2 sin^2(w/2) / w`.
fn exp_translation(w: &R, v: &V2) -> V2 {
    if w.is_zero() {
        return v.clone();
    }
    let a = w.sin() / w;
    let h = (w * 0.5).sin();
    let b = h.sq() * 2.0 / w;
    V2(&a * &v.0 - &b * &v.1, &b * &v.0 + &a * &v.1)
}

/// `V(w)^-1 t` with `alpha = (w/2) cot(w/2)` (1 at w = 0).
fn log_linear(w: &R, t: &V2) -> V2 {
    let half = w * 0.5;
    let alpha = if w.is_zero() {
        R::one()
    } else {
        &half * half.cos() / half.sin()
    };
    V2(&alpha * &t.0 + &half * &t.1, &alpha * &t.1 - &half * &t.0)
}

// ---- error measures ---------------------------------------------------------------------

fn v2<T: Real>(v: Vector2<T>) -> V2 {
    V2::from_f64(v.x.to_f64(), v.y.to_f64())
}

/// `|out - r| / |r|` (0 when both are zero). Below the normal range the denominator stops at
/// the smallest normal number: a subnormal result cannot be relatively accurate, and an error of
/// one subnormal ulp then counts as one eps (the ulp measure's convention).
fn rel2<T: Real>(out: Vector2<T>, r: &V2, eps: f64) -> f64 {
    scaled2(out, r, &r.norm(), eps)
}

/// `|out - r| / max(scale, smallest normal)` (0 when both are zero).
fn scaled2<T: Real>(out: Vector2<T>, r: &V2, scale: &R, eps: f64) -> f64 {
    let d = v2(out).sub(r).norm();
    if d.is_zero() {
        return 0.0;
    }
    let floor = R::from_f64(T::MIN_POSITIVE.to_f64());
    (d / scale.clone().max(floor)).to_f64() / eps
}

fn angle_err<T: Real>(out: T, r: &R, eps: f64) -> f64 {
    abs_err(out.to_f64(), r, eps)
}

// ---- the tally --------------------------------------------------------------------------

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Class {
    Near0,
    NearPi,
    Special,
    Random,
    Scale,
    Noisy,
}

impl Class {
    const ALL: [Class; 6] = [
        Class::Near0,
        Class::NearPi,
        Class::Special,
        Class::Random,
        Class::Scale,
        Class::Noisy,
    ];
    fn label(self) -> &'static str {
        match self {
            Class::Near0 => "theta within 1e-k of 0",
            Class::NearPi => "within 1e-k of +-pi",
            Class::Special => "0, +-pi, +-pi/2, subnormal",
            Class::Random => "random",
            Class::Scale => "translations 1e+-10, 1e+-300",
            Class::Noisy => "matrix noise 1e-15..1e-7",
        }
    }
}

#[derive(Default)]
struct Tally {
    order: Vec<&'static str>,
    cells: BTreeMap<(&'static str, Class), (f64, usize, String)>,
}

impl Tally {
    fn add(&mut self, f: &'static str, class: Class, err: f64, input: &dyn std::fmt::Debug) {
        if !self.order.contains(&f) {
            self.order.push(f);
        }
        let cell = self
            .cells
            .entry((f, class))
            .or_insert((0.0, 0, String::new()));
        cell.1 += 1;
        let err = if err.is_nan() { f64::INFINITY } else { err };
        if err > cell.0 || cell.1 == 1 {
            cell.0 = err;
            cell.2 = format!("{input:?}");
        }
    }
    fn max_of(&self, f: &str) -> (f64, String) {
        self.cells
            .iter()
            .filter(|((g, _), _)| *g == f)
            .map(|(_, (m, _, w))| (*m, w.clone()))
            .fold((0.0, String::new()), |a, b| if b.0 > a.0 { b } else { a })
    }
    fn table(&self) -> String {
        use std::fmt::Write;
        let mut s = String::from("| function | max |");
        let used: Vec<Class> = Class::ALL
            .into_iter()
            .filter(|c| self.cells.keys().any(|(_, k)| k == c))
            .collect();
        for c in &used {
            let _ = write!(s, " {} |", c.label());
        }
        s.push_str("\n|---|---|");
        for _ in &used {
            s.push_str("---|");
        }
        s.push('\n');
        for f in &self.order {
            let _ = write!(s, "| {f} | **{:.2}** |", self.max_of(f).0);
            for c in &used {
                match self.cells.get(&(f, *c)) {
                    Some((m, _, _)) => {
                        let _ = write!(s, " {m:.2} |");
                    }
                    None => s.push_str(" |"),
                }
            }
            s.push('\n');
        }
        s
    }
    fn count(&self) -> usize {
        self.cells.values().map(|c| c.1).sum()
    }
    fn assert_within(&self, bound: f64) {
        let mut bad = Vec::new();
        for f in &self.order {
            let (m, w) = self.max_of(f);
            if m.is_nan() || m > bound {
                bad.push(format!("{f}: {m:.2} eps at {w}"));
            }
        }
        assert!(bad.is_empty(), "over {bound} eps:\n{}", bad.join("\n"));
    }
}

// ---- inputs -----------------------------------------------------------------------------

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// The hard angles and a random sweep, each with its class.
fn angles(random: usize) -> Vec<(f64, Class)> {
    let mut v = Vec::new();
    for k in 0..=17 {
        let e = 10f64.powi(-k);
        v.extend([(e, Class::Near0), (-e, Class::Near0)]);
        v.extend([(2.0 * PI - e, Class::Near0), (-2.0 * PI + e, Class::Near0)]);
        v.extend([
            (PI - e, Class::NearPi),
            (-(PI - e), Class::NearPi),
            (PI + e, Class::NearPi),
            (-(PI + e), Class::NearPi),
        ]);
    }
    v.extend(
        [
            0.0,
            -0.0,
            PI,
            -PI,
            f64::from_bits(PI.to_bits() + 1),
            f64::from_bits(PI.to_bits() - 1),
            FRAC_PI_2,
            -FRAC_PI_2,
            3.0 * PI,
            1e-300,
            5e-324,
            -2.5e-320,
            1e3,
            -7.25e5,
        ]
        .map(|a| (a, Class::Special)),
    );
    let mut g = Rng(0x91a_0001);
    for _ in 0..random {
        v.push((g.range(-4.0 * PI, 4.0 * PI), Class::Random));
    }
    v
}

/// Translations for one angle: varied directions, axis-aligned ones, zero, and huge and tiny
/// scales (class `Scale`).
fn translations(g: &mut Rng) -> Vec<((f64, f64), Option<Class>)> {
    let (x, y) = (g.range(-10.0, 10.0), g.range(-10.0, 10.0));
    let mut v = vec![
        ((x, y), None),
        ((1.0, 0.0), None),
        ((0.0, -3.0), None),
        ((0.0, 0.0), None),
    ];
    for s in [1e-10, 1e10, 1e-300, 1e300] {
        v.push(((x * s, y * s), Some(Class::Scale)));
    }
    v
}

// ---- the checks -------------------------------------------------------------------------

fn check_pose<T: Real>(
    dx: T,
    dy: T,
    theta: T,
    class: Class,
    eps: f64,
    g: &mut Rng,
    tally: &mut Tally,
) {
    let input = (dx, dy, theta);
    let d = Displacement2::from_pose(dx, dy, theta).expect("finite pose");
    let exact_theta = R::from_f64(theta.to_f64());
    let r = Rot::from_angle(&exact_theta);
    let t = V2::from_f64(dx.to_f64(), dy.to_f64());

    // pose -> pose (the angle wrapped; the translation exact)
    let [ox, oy, oth] = d.to_pose();
    tally.add(
        "pose -> pose: theta",
        class,
        angle_err(oth, &r.angle, eps),
        &input,
    );
    tally.add(
        "pose -> pose: translation",
        class,
        rel2(Vector2::new(ox, oy), &t, eps),
        &input,
    );

    // pose -> homogeneous matrix
    let h = d.to_homogeneous();
    let z = R::zero();
    let exact_h = M3([
        [r.c.clone(), -&r.s, t.0.clone()],
        [r.s.clone(), r.c.clone(), t.1.clone()],
        [z.clone(), z, R::one()],
    ]);
    let rows = h.map(|row| row.map(|x| x.to_f64()));
    // Element errors of the rotation block (the translation column is copied exactly).
    let block = M3([
        [exact_h.0[0][0].clone(), exact_h.0[0][1].clone(), R::zero()],
        [exact_h.0[1][0].clone(), exact_h.0[1][1].clone(), R::zero()],
        [R::zero(), R::zero(), R::one()],
    ]);
    let out_block = [
        [rows[0][0], rows[0][1], 0.0],
        [rows[1][0], rows[1][1], 0.0],
        [0.0, 0.0, rows[2][2]],
    ];
    tally.add(
        "pose -> matrix",
        class,
        mat_err(out_block, &block, eps),
        &input,
    );
    tally.add(
        "pose -> matrix: translation",
        class,
        rel2(Vector2::new(h[0][2], h[1][2]), &t, eps),
        &input,
    );

    // pose -> pole
    let pole = d.to_pole();
    if theta.to_f64() == 0.0 || r.s.is_zero() && r.c.is_positive() {
        assert_eq!(
            pole,
            Ok(Pole::Translation(Vector2::new(dx, dy))),
            "{input:?}"
        );
    } else {
        let center = if t.is_zero() {
            V2::from_f64(0.0, 0.0)
        } else {
            pole_center(&exact_theta, &t)
        };
        let far = center.norm().to_f64() > T::MAX.to_f64() * 0.5;
        match pole {
            Ok(Pole::Rotation { center: c, angle }) => {
                tally.add("pose -> pole: center", class, rel2(c, &center, eps), &input);
                tally.add(
                    "pose -> pole: angle",
                    class,
                    angle_err(angle, &r.angle, eps),
                    &input,
                );
                // pole -> pose, from the library's output (exact input for the reference).
                if let Ok(back) = Displacement2::from_rotation_about(c, angle) {
                    let rc = Rot::from_angle(&R::from_f64(angle.to_f64()));
                    let tt = one_minus(&R::from_f64(angle.to_f64()), &v2(c));
                    tally.add(
                        "pole -> pose: translation",
                        class,
                        rel2(back.translation(), &tt, eps),
                        &(c, angle),
                    );
                    tally.add(
                        "pole -> pose: theta",
                        class,
                        angle_err(back.angle(), &rc.angle, eps),
                        &(c, angle),
                    );
                }
            }
            Ok(Pole::Translation(_)) => panic!("{input:?}: a rotation reported as a translation"),
            Err(e) => assert!(
                far,
                "{input:?}: {e} but the center is at {:e}",
                center.norm().to_f64()
            ),
        }
    }

    // pose -> twist (log)
    let xi = d.log();
    let w = &r.angle;
    tally.add("log: omega", class, angle_err(xi.omega, w, eps), &input);
    let lin = log_linear(w, &t);
    if lin.norm().to_f64() < T::MAX.to_f64() {
        tally.add("log: v", class, rel2(xi.linear(), &lin, eps), &input);
    }

    // twist -> pose (exp), the twist (dx, dy, theta) read as (vx, vy, omega)
    let e = Displacement2::exp(Twist2::new(dx, dy, theta));
    let et = exp_translation(&exact_theta, &t);
    tally.add(
        "exp: theta",
        class,
        angle_err(e.angle(), &r.angle, eps),
        &input,
    );
    tally.add(
        "exp: translation",
        class,
        rel2(e.translation(), &et, eps),
        &input,
    );
    let eh = e.to_homogeneous().map(|row| row.map(|x| x.to_f64()));
    let eb = [
        [eh[0][0], eh[0][1], 0.0],
        [eh[1][0], eh[1][1], 0.0],
        [0.0, 0.0, 1.0],
    ];
    tally.add("exp: matrix", class, mat_err(eb, &block, eps), &input);

    // inverse
    let inv = d.inverse();
    let it = r.inverse_rotate(&t);
    let it = V2(-&it.0, -&it.1);
    tally.add(
        "inverse: translation",
        class,
        rel2(inv.translation(), &it, eps),
        &input,
    );
    tally.add(
        "inverse: theta",
        class,
        angle_err(inv.angle(), &wrap(&(-&exact_theta)), eps),
        &input,
    );

    // act on a point and a free vector
    let p = Vector2::new(
        T::from_f64(g.range(-10.0, 10.0)),
        T::from_f64(g.range(-10.0, 10.0)),
    );
    let pe = v2(p);
    let rp = r.rotate(&pe);
    let scale = pe.norm() + t.norm();
    tally.add(
        "transform_point",
        class,
        scaled2(d.transform_point(p), &rp.add(&t), &scale, eps),
        &(input, p),
    );
    tally.add(
        "transform_vector",
        class,
        rel2(d.transform_vector(p), &rp, eps),
        &(input, p),
    );
    tally.add(
        "inverse_transform_point",
        class,
        scaled2(
            d.inverse_transform_point(p),
            &r.inverse_rotate(&pe.sub(&t)),
            &scale,
            eps,
        ),
        &(input, p),
    );

    // pose about a chosen origin, both ways
    let o = p;
    let [ax, ay, ath] = d.to_pose_about(o);
    let im = one_minus(&exact_theta, &pe);
    let about_scale = t.norm() + im.norm();
    tally.add(
        "to_pose_about: translation",
        class,
        scaled2(Vector2::new(ax, ay), &t.sub(&im), &about_scale, eps),
        &(input, o),
    );
    tally.add(
        "to_pose_about: theta",
        class,
        angle_err(ath, &r.angle, eps),
        &(input, o),
    );
    if let Ok(f) = Displacement2::from_pose_about(o, dx, dy, theta) {
        tally.add(
            "from_pose_about: translation",
            class,
            scaled2(f.translation(), &t.add(&im), &about_scale, eps),
            &(input, o),
        );
    }

    // compose with a random displacement, both orders
    let b_theta = T::from_f64(g.range(-PI, PI));
    let b_t = Vector2::new(
        T::from_f64(g.range(-5.0, 5.0)),
        T::from_f64(g.range(-5.0, 5.0)),
    );
    let b = Displacement2::new(rotkit::Rotation2::from_angle(b_theta), b_t);
    let rb = Rot::from_angle(&R::from_f64(b_theta.to_f64()));
    let bt = v2(b_t);
    // b * d: R_b t + t_b
    let ct = rb.rotate(&t).add(&bt);
    let c_scale = t.norm() + bt.norm();
    let bd = b * d;
    tally.add(
        "compose: translation",
        class,
        scaled2(bd.translation(), &ct, &c_scale, eps),
        &(input, b_theta, b_t),
    );
    tally.add(
        "compose: theta",
        class,
        angle_err(
            bd.angle(),
            &wrap(&(&exact_theta + R::from_f64(b_theta.to_f64()))),
            eps,
        ),
        &(input, b_theta),
    );
    // d * b: R t_b + t
    let ct = r.rotate(&bt).add(&t);
    tally.add(
        "compose: translation",
        class,
        scaled2((d * b).translation(), &ct, &c_scale, eps),
        &(input, b_theta, b_t),
    );
}

/// A homogeneous matrix with noise in the block, against the polar factor and the exact
/// translation; and the round trip back to a matrix.
fn check_matrix<T: Real>(
    theta: f64,
    t: (f64, f64),
    noise: f64,
    class: Class,
    eps: f64,
    g: &mut Rng,
    tally: &mut Tally,
) {
    let (s, c) = theta.sin_cos();
    let mut n = || noise * g.range(-1.0, 1.0);
    let rows = [
        [
            T::from_f64(c + n()),
            T::from_f64(-s + n()),
            T::from_f64(t.0),
        ],
        [T::from_f64(s + n()), T::from_f64(c + n()), T::from_f64(t.1)],
        [T::ZERO, T::ZERO, T::ONE],
    ];
    let f = |x: T| x.to_f64();
    let input = rows.map(|r| r.map(f));
    let Ok(d) = Displacement2::from_homogeneous(rows) else {
        assert!(noise > 1e-7, "{input:?} rejected");
        return;
    };
    let r = Rot::from_block(input[0][0], input[0][1], input[1][0], input[1][1]);
    tally.add(
        "matrix -> pose: theta",
        class,
        angle_err(d.angle(), &r.angle, eps),
        &input,
    );
    let tt = V2::from_f64(input[0][2], input[1][2]);
    tally.add(
        "matrix -> pose: translation",
        class,
        rel2(d.translation(), &tt, eps),
        &input,
    );
    let back = d.to_homogeneous().map(|r| r.map(f));
    let exact = M3([
        [r.c.clone(), -&r.s, R::zero()],
        [r.s.clone(), r.c.clone(), R::zero()],
        [R::zero(), R::zero(), R::one()],
    ]);
    let out = [
        [back[0][0], back[0][1], 0.0],
        [back[1][0], back[1][1], 0.0],
        [0.0, 0.0, back[2][2]],
    ];
    tally.add(
        "matrix -> matrix (nearest)",
        class,
        mat_err(out, &exact, eps),
        &input,
    );
    // The pole of a matrix input.
    if let Ok(Pole::Rotation { center, angle }) = d.to_pole() {
        let cref = pole_center(&r.angle, &tt);
        if !cref.is_zero() {
            tally.add(
                "matrix -> pole: center",
                class,
                rel2(center, &cref, eps),
                &input,
            );
        }
        tally.add(
            "matrix -> pole: angle",
            class,
            angle_err(angle, &r.angle, eps),
            &input,
        );
    }
}

fn translation_checks<T: Real>(eps: f64, g: &mut Rng, tally: &mut Tally) {
    for _ in 0..50 {
        let t = Vector2::new(
            T::from_f64(g.range(-1e3, 1e3)),
            T::from_f64(g.range(-1e3, 1e3)),
        );
        let d = Displacement2::from_translation(t);
        let [x, y, th] = d.to_pose();
        tally.add(
            "translation -> pose",
            Class::Random,
            rel2(Vector2::new(x, y), &v2(t), eps),
            &t,
        );
        tally.add(
            "translation -> pose: theta",
            Class::Random,
            th.to_f64().abs() / eps,
            &t,
        );
        assert_eq!(d.to_pole(), Ok(Pole::Translation(t)));
        assert_eq!(d.as_translation(), Some(t));
        let xi = d.log();
        tally.add(
            "translation -> twist",
            Class::Random,
            rel2(xi.linear(), &v2(t), eps),
            &t,
        );
    }
}

fn run<T: Real>(eps: f64, random: usize) -> Tally {
    let mut tally = Tally::default();
    let mut g = Rng(0x91a_0002);
    for (theta, class) in angles(random) {
        let th = T::from_f64(theta);
        for ((x, y), c) in translations(&mut g) {
            let (x, y) = (T::from_f64(x), T::from_f64(y));
            if !(x.is_finite() && y.is_finite()) {
                continue;
            }
            check_pose(x, y, th, c.unwrap_or(class), eps, &mut g, &mut tally);
        }
    }
    let mut h = Rng(0x91a_0003);
    for (theta, class) in angles(random / 4) {
        let t = (h.range(-10.0, 10.0), h.range(-10.0, 10.0));
        check_matrix::<T>(theta, t, 0.0, class, eps, &mut h, &mut tally);
    }
    for k in 7..=15 {
        for _ in 0..40 {
            let theta = h.range(-PI, PI);
            let t = (h.range(-10.0, 10.0), h.range(-10.0, 10.0));
            check_matrix::<T>(
                theta,
                t,
                10f64.powi(-k),
                Class::Noisy,
                eps,
                &mut h,
                &mut tally,
            );
        }
    }
    translation_checks::<T>(eps, &mut h, &mut tally);
    tally
}

#[test]
fn f64_conversions_within_4_eps() {
    let tally = run::<f64>(f64::EPSILON, 300);
    eprintln!("{}", tally.table());
    tally.assert_within(4.0);
}

#[test]
fn f32_conversions_within_4_eps() {
    let tally = run::<f32>(f64::from(f32::EPSILON), 300);
    eprintln!("{}", tally.table());
    tally.assert_within(4.0);
}

/// The planar accuracy table (markdown), for docs/ACCURACY.md:
/// Writes docs/ACCURACY_PLANAR.md (and prints it):
/// `cargo test -p rotkit --release --test planar_accuracy -- --ignored report`.
#[test]
#[ignore = "writes docs/ACCURACY_PLANAR.md; run explicitly"]
fn report() {
    let a = run::<f64>(f64::EPSILON, 2000);
    let b = run::<f32>(f64::from(f32::EPSILON), 2000);
    let doc = format!(
        "# Accuracy: planar displacements\n\nGenerated by\n\n```sh\n\
         cargo test -p rotkit --release --test planar_accuracy -- --ignored report\n```\n\n\
         (`crates/rotkit/tests/planar_accuracy.rs`; do not edit by hand). Every form, exp and \
         log, and the operations of `Displacement2`, against the arbitrary-precision reference \
         (astro-float at 192 bits) from the exact bits of the input, on angles within 10^-k of 0 \
         and of pi (k up to 17), the doubles nearest pi and pi/2, translations of 1e+-10 and \
         1e+-300, noisy homogeneous matrices and seeded random inputs. The bar is **4 eps** \
         everywhere; `cargo test -p rotkit --test planar_accuracy` asserts it on a smaller \
         sample.\n\n\
         Measures: angles, the absolute error against the exact angle wrapped into (-pi, pi]; \
         matrices, the largest element error; translations, pole centers and twists' linear \
         parts `|v - v_ref| / |v_ref|`; points displaced, compositions, inverses and poses about \
         an origin, the error over the size of the terms added (`|R p| + |t|`). A homogeneous \
         matrix stands for the nearest rotation of its block and its exact translation.\n\n\
         ## Planar displacements, f64 (eps = 2^-52; {} measurements)\n\n{}\n\
         ## Planar displacements, f32 (eps = 2^-23; {} measurements)\n\n{}",
        a.count(),
        a.table(),
        b.count(),
        b.table()
    );
    println!("{doc}");
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/ACCURACY_PLANAR.md");
    std::fs::write(&path, doc).expect("write docs/ACCURACY_PLANAR.md");
    a.assert_within(4.0);
    b.assert_within(4.0);
}
