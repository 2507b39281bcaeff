//! Accuracy of every conversion and operation against the arbitrary-precision reference
//! (`tests/reference`), on the hard inputs of docs/CONVENTIONS.md and a few thousand seeded random ones.
//!
//! Measures (docs/CONVENTIONS.md, in units of eps = 2^-52 for f64, 2^-23 for f32; bound 4 everywhere):
//! quaternions, the smaller over the sign of the largest component error; matrices, the largest
//! element error; points, `|x' - x'_ref| / |x|`; rotation vectors and MRPs, `|v - v_ref| /
//! |v_ref|`; angles, the absolute error; unit axes, `|n - n_ref|`.
//!
//! The reference is computed from the exact bits of the input as stored: a quaternion stands for
//! its normalisation, a matrix for its nearest rotation (polar factor), an axis for its
//! normalisation. Where the input fixes the sign of the rotation's quaternion only to rounding
//! (matrices, rotation vectors and MRPs near pi), a log-type output may be either of the two
//! representatives of the reference rotation and is measured against the nearer one.
//!
//! The report, docs/ACCURACY.md, is written by the ignored test at the end:
//! `cargo test -p rotkit --all-features --test accuracy -- --ignored write_accuracy_report`.
//! `ROTKIT_ACCURACY_SCALE=10` multiplies every random sample for a deeper one-off look at the
//! tails (about 3 minutes with `--release`).

mod reference;

use reference::{
    M3, Q, R, V3, abs_err, mat_err, point_err, quat_err, rel_err, rodrigues, scalar_rel_err,
    vec_abs_err,
};
use rotkit::uses::nearest::nearest_rotation;
use rotkit::{
    AngularVelocity, AxisAngle, Matrix3, Mrp, Real, Rotation, RotationMatrix, RotationVector,
    UnitQuaternion, UnitVector3, Vector3,
};
use std::collections::HashMap;
use std::f64::consts::PI;
use std::fmt::{Debug, Write as _};

/// docs/CONVENTIONS.md's bar, in eps, for every function and every input.
const BOUND: f64 = 4.0;

// ---------------------------------------------------------------------------------------------
// Bookkeeping: the largest error per (function, input class), with the input that produced it.

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
enum Class {
    Random,
    Small,
    NearPi,
    Pi,
    Axes,
    Beyond,
    Noise,
    Scale,
    Pairs,
}

impl Class {
    const ALL: [Class; 9] = [
        Class::Random,
        Class::Small,
        Class::NearPi,
        Class::Pi,
        Class::Axes,
        Class::Beyond,
        Class::Noise,
        Class::Scale,
        Class::Pairs,
    ];
    fn label(self) -> &'static str {
        match self {
            Class::Random => "random",
            Class::Small => "angle 1e-k",
            Class::NearPi => "pi - 1e-k",
            Class::Pi => "float pi",
            Class::Axes => "axes",
            Class::Beyond => "beyond pi",
            Class::Noise => "noise",
            Class::Scale => "scale",
            Class::Pairs => "pairs",
        }
    }
    fn describe(self) -> &'static str {
        match self {
            Class::Random => "seeded uniform random rotations (and points, vectors, pairs)",
            Class::Small => {
                "rotation angles 10^-k, k = 1..17, and 1e-30, 1e-300, about coordinate, \
                 near-coordinate and random axes"
            }
            Class::NearPi => "rotation angles pi - 10^-k, k = 1..16, about the same axes",
            Class::Pi => "rotation angle exactly the float nearest pi, about the same axes",
            Class::Axes => {
                "coordinate and near-coordinate axes (components 1e-5 .. 1e-300) at angles \
                 pi/3, pi/2, 2pi/3, 1, 2, 3; quaternions with exact zero components"
            }
            Class::Beyond => {
                "axis-angle angles outside [0, pi] (negative, up to 4 pi, 100, -1000); rotation \
                 vectors with pi < |v| <= 1e4"
            }
            Class::Noise => {
                "matrices: a rounded rotation plus uniform noise of size 1e-12 .. 1e-3 \
                 (reference: the polar factor of the noisy matrix)"
            }
            Class::Scale => {
                "huge and tiny scales: points and vectors of norm 1e+-150, 1e+-300 (f32: \
                 1e+-15, 1e+-30), subnormal quaternions and vectors, matrices times 1e+-300"
            }
            Class::Pairs => {
                "pairs of rotations 10^-k apart (k = 1..17), nearly antipodal quaternion pairs, \
                 and pairs whose relative rotation is pi - 10^-k"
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
    order: Vec<String>,
    cells: HashMap<(String, Class), Cell>,
}

impl Tally {
    fn add(&mut self, function: &str, class: Class, err: f64, input: &dyn Debug) {
        if !self.order.iter().any(|f| f == function) {
            self.order.push(function.to_string());
        }
        let cell = self
            .cells
            .entry((function.to_string(), class))
            .or_insert(Cell {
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

    fn max_of(&self, function: &str) -> f64 {
        Class::ALL
            .iter()
            .filter_map(|&c| self.cells.get(&(function.to_string(), c)))
            .map(|c| c.max)
            .fold(0.0, f64::max)
    }

    /// Panics with every (function, class) over the bound, and the worst input of each.
    fn assert_within_bound(&self) {
        let mut failures = String::new();
        for f in &self.order {
            for c in Class::ALL {
                if let Some(cell) = self.cells.get(&(f.clone(), c)) {
                    if cell.max > BOUND {
                        let _ = writeln!(
                            failures,
                            "{f} [{}]: {:.3} eps over {} inputs; worst input {}",
                            c.label(),
                            cell.max,
                            cell.count,
                            cell.worst
                        );
                    }
                }
            }
        }
        assert!(failures.is_empty(), "errors above {BOUND} eps:\n{failures}");
        assert!(!self.order.is_empty(), "no measurements were made");
    }

    /// The markdown table: one row per function, one column per input class.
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
                match self.cells.get(&(f.clone(), c)) {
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
// Deterministic inputs.

/// splitmix64 (Steele, Lea, Flood 2014): tiny, seeded, no dependency.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in `[0, 1)`.
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    /// A direction, uniform on the sphere (rejection from the cube), not normalised.
    fn direction(&mut self) -> [f64; 3] {
        loop {
            let v = [
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            ];
            let n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            if n2 > 1e-4 && n2 <= 1.0 {
                return v;
            }
        }
    }
    /// A uniform random rotation: a uniform point of the 4-ball, normalised exactly.
    fn rotation(&mut self) -> Q {
        loop {
            let q = [0; 4].map(|_| self.range(-1.0, 1.0));
            let n2: f64 = q.iter().map(|c| c * c).sum();
            if n2 > 1e-4 && n2 <= 1.0 {
                return Q::from_wxyz_f64(q).normalized();
            }
        }
    }
}

/// The axes of the hard classes: coordinate, near-coordinate and a few random ones.
fn hard_axes(rng: &mut Rng) -> Vec<[f64; 3]> {
    let mut axes = vec![
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ];
    axes.extend(near_coordinate_axes());
    for _ in 0..4 {
        axes.push(rng.direction());
    }
    axes
}

fn near_coordinate_axes() -> Vec<[f64; 3]> {
    vec![
        [1.0, 1e-8, 0.0],
        [1e-13, 1.0, -1e-9],
        [1e-17, 1e-17, 1.0],
        [1.0, -1e-300, 1e-16],
        [-1e-5, 1.0, 1e-11],
        [1e-8, 0.0, -1.0],
    ]
}

/// An exact rotation and the class it illustrates.
struct Spec {
    class: Class,
    q: Q,
}

fn aa(axis: [f64; 3], angle: f64) -> Q {
    Q::from_axis_angle(&V3::from_f64(axis), &R::from_f64(angle))
}

/// The hard rotations of docs/CONVENTIONS.md (as exact quaternions), then `n` random ones.
fn specs(rng: &mut Rng, n: usize) -> Vec<Spec> {
    let axes = hard_axes(rng);
    let mut out = Vec::new();
    let mut push = |class, q| out.push(Spec { class, q });
    for &a in &axes {
        for k in 1..=17 {
            push(Class::Small, aa(a, 10f64.powi(-k)));
        }
        push(Class::Small, aa(a, 1e-30));
        push(Class::Small, aa(a, 1e-300));
        for k in 1..=16 {
            push(Class::NearPi, aa(a, PI - 10f64.powi(-k)));
        }
        push(Class::Pi, aa(a, PI));
    }
    for a in axes.iter().take(12) {
        for t in [PI / 3.0, PI / 2.0, 2.0 * PI / 3.0, 1.0, 2.0, 3.0] {
            push(Class::Axes, aa(*a, t));
        }
    }
    for _ in 0..n {
        let q = rng.rotation();
        out.push(Spec {
            class: Class::Random,
            q,
        });
    }
    out
}

/// A point given in the scalar type, and its exact value.
struct Point<T> {
    p: Vector3<T>,
    exact: V3,
}

fn point<T: Real>(v: [f64; 3]) -> Point<T> {
    let p = Vector3::new(T::from_f64(v[0]), T::from_f64(v[1]), T::from_f64(v[2]));
    Point {
        p,
        exact: V3::from_f64(f3(p)),
    }
}

// ---------------------------------------------------------------------------------------------
// Library values to f64 (exact for f32 and f64).

fn f3<T: Real>(v: Vector3<T>) -> [f64; 3] {
    [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()]
}
fn f4<T: Real>(q: UnitQuaternion<T>) -> [f64; 4] {
    q.to_wxyz().map(Real::to_f64)
}
fn f33<T: Real>(m: &RotationMatrix<T>) -> [[f64; 3]; 3] {
    m.to_rows().map(|r| r.map(Real::to_f64))
}
fn round_t<T: Real>(x: &R) -> T {
    T::from_f64(x.to_f64())
}
fn v3_t<T: Real>(v: &V3) -> Vector3<T> {
    Vector3::new(round_t(v.x()), round_t(v.y()), round_t(v.z()))
}
fn eps_of<T: Real>() -> f64 {
    T::EPSILON.to_f64()
}

// ---------------------------------------------------------------------------------------------
// The exact outputs of one reference rotation.

struct Exact {
    q: Q,
    m: M3,
    axis: Option<V3>,
    angle: R,
    log: V3,
    log_other: V3,
    mrp: V3,
    mrp_other: V3,
}

impl Exact {
    fn new(q: Q) -> Exact {
        let (axis, angle) = q.axis_angle();
        let log = q.log();
        let log_other = q.log_other_sign();
        let mrp = q.mrp();
        let n2 = mrp.norm2();
        let mrp_other = if n2.is_zero() {
            V3::zero()
        } else {
            mrp.scale(&(-R::one() / n2))
        };
        Exact {
            m: q.to_matrix(),
            q,
            axis,
            angle,
            log,
            log_other,
            mrp,
            mrp_other,
        }
    }
}

/// (axis error, angle error) of an axis-angle output. With `flip_ok`, the reference may also be
/// taken as `(-n, 2 pi - t)`, the same rotation through the other sign of its quaternion.
fn axis_angle_err<T: Real>(out: &AxisAngle<T>, e: &Exact, flip_ok: bool) -> (f64, f64) {
    let eps = eps_of::<T>();
    let angle = out.angle().to_f64();
    match (out.axis(), &e.axis) {
        (None, None) => (0.0, abs_err(angle, &e.angle, eps)),
        // A dropped axis or an invented one costs the whole (tiny) rotation angle.
        (None, Some(_)) => (e.angle.to_f64() / eps, abs_err(angle, &e.angle, eps)),
        (Some(_), None) => (angle.abs() / eps, abs_err(angle, &e.angle, eps)),
        (Some(n), Some(nr)) => {
            let n = f3(n.into_inner());
            let direct = (vec_abs_err(n, nr, eps), abs_err(angle, &e.angle, eps));
            if !flip_ok {
                return direct;
            }
            let other = (
                vec_abs_err(n, &nr.neg(), eps),
                abs_err(angle, &(R::pi() * 2.0 - &e.angle), eps),
            );
            if other.0.max(other.1) < direct.0.max(direct.1) {
                other
            } else {
                direct
            }
        }
    }
}

fn log_err(out: [f64; 3], e: &Exact, flip_ok: bool, eps: f64) -> f64 {
    let direct = rel_err(out, &e.log, eps);
    if flip_ok {
        direct.min(rel_err(out, &e.log_other, eps))
    } else {
        direct
    }
}

fn mrp_err(out: [f64; 3], e: &Exact, flip_ok: bool, eps: f64) -> f64 {
    let direct = rel_err(out, &e.mrp, eps);
    if flip_ok {
        direct.min(rel_err(out, &e.mrp_other, eps))
    } else {
        direct
    }
}

// ---------------------------------------------------------------------------------------------
// Sources: the five representations as inputs, each with the exact rotation its bits stand for.

trait Source<T: Real>: Rotation<T> + Debug {
    const NAME: &'static str;
    /// Whether rounding in the input can flip the sign of the rotation's quaternion near pi.
    const FLIP_OK: bool;
    /// The representation(s) of an exact rotation, rounded to `T`.
    fn from_exact(q: &Q) -> Vec<Self>;
    /// The exact rotation the stored values stand for.
    fn exact(&self) -> Q;
    /// Inherent functions of this type beyond the common ones.
    fn extra(&self, _t: &mut Tally, _class: Class, _p: &Point<T>) {}
}

impl<T: Real> Source<T> for UnitQuaternion<T> {
    const NAME: &'static str = "UnitQuaternion";
    const FLIP_OK: bool = false;
    fn from_exact(q: &Q) -> Vec<Self> {
        let r = |x: &R| round_t::<T>(x);
        let [w, x, y, z] = q.wxyz();
        let q = UnitQuaternion::from_wxyz_unchecked([r(w), r(x), r(y), r(z)]);
        vec![q, q.negated()]
    }
    fn exact(&self) -> Q {
        Q::from_wxyz_f64(f4(*self)).normalized()
    }
    fn extra(&self, t: &mut Tally, class: Class, p: &Point<T>) {
        let eps = eps_of::<T>();
        let exact = self.exact().rotate(&p.exact);
        let mut pts = [p.p];
        self.rotate_slice(&mut pts);
        t.add(
            "UnitQuaternion::rotate_slice",
            class,
            point_err(f3(pts[0]), &exact, &p.exact, eps),
            self,
        );
    }
}

impl<T: Real> Source<T> for RotationMatrix<T> {
    const NAME: &'static str = "RotationMatrix";
    const FLIP_OK: bool = true;
    fn from_exact(q: &Q) -> Vec<Self> {
        let m = q.to_matrix();
        let rows = [0, 1, 2].map(|i| [0, 1, 2].map(|j| round_t::<T>(m.get(i, j))));
        vec![RotationMatrix::from_rows_unchecked(rows)]
    }
    fn exact(&self) -> Q {
        Q::from_matrix_nearest(&M3::from_rows_f64(f33(self)))
    }
    fn extra(&self, t: &mut Tally, class: Class, p: &Point<T>) {
        let eps = eps_of::<T>();
        let exact = self.exact().rotate(&p.exact);
        let mut pts = [p.p];
        self.rotate_slice(&mut pts);
        t.add(
            "RotationMatrix::rotate_slice",
            class,
            point_err(f3(pts[0]), &exact, &p.exact, eps),
            self,
        );
        let mut out = [Vector3::ZERO];
        self.rotate_into(&[p.p], &mut out).unwrap();
        t.add(
            "RotationMatrix::rotate_into",
            class,
            point_err(f3(out[0]), &exact, &p.exact, eps),
            self,
        );
    }
}

impl<T: Real> Source<T> for AxisAngle<T> {
    const NAME: &'static str = "AxisAngle";
    const FLIP_OK: bool = false;
    fn from_exact(q: &Q) -> Vec<Self> {
        let (axis, angle) = q.axis_angle();
        vec![match axis {
            Some(n) => AxisAngle::new(UnitVector3::from_vector(v3_t(&n)).unwrap(), round_t(&angle)),
            None => AxisAngle::identity(),
        }]
    }
    fn exact(&self) -> Q {
        match self.axis() {
            Some(n) => Q::from_axis_angle(
                &V3::from_f64(f3(n.into_inner())),
                &R::from_f64(self.angle_unwrapped().to_f64()),
            ),
            None => Q::identity(),
        }
    }
    fn extra(&self, t: &mut Tally, class: Class, p: &Point<T>) {
        let eps = eps_of::<T>();
        let Some(axis) = self.axis() else { return };
        let n = V3::from_f64(f3(axis.into_inner()));
        let angle = R::from_f64(self.angle_unwrapped().to_f64());
        // Rodrigues's formula evaluated exactly, independently of the quaternion reference.
        let exact = rodrigues(&n, &angle, &p.exact);
        let out = f3(self.rotate_decomposed(p.p));
        t.add(
            "AxisAngle::rotate_decomposed",
            class,
            point_err(out, &exact, &p.exact, eps),
            self,
        );
        let out = f3(self.rotate(p.p));
        t.add(
            "AxisAngle::rotate (Rodrigues, vs exact Rodrigues)",
            class,
            point_err(out, &exact, &p.exact, eps),
            self,
        );
    }
}

impl<T: Real> Source<T> for RotationVector<T> {
    const NAME: &'static str = "RotationVector";
    const FLIP_OK: bool = true;
    fn from_exact(q: &Q) -> Vec<Self> {
        vec![RotationVector::new_unchecked(v3_t(&q.log()))]
    }
    fn exact(&self) -> Q {
        Q::from_rotation_vector(&V3::from_f64(f3(self.vector())))
    }
    fn extra(&self, t: &mut Tally, class: Class, _p: &Point<T>) {
        let eps = eps_of::<T>();
        let v = V3::from_f64(f3(self.vector()));
        let norm = v.norm();
        // A length, unbounded: relative error.
        t.add(
            "RotationVector::length (unwrapped; relative)",
            class,
            scalar_rel_err(RotationVector::length(*self).to_f64(), &norm, eps),
            self,
        );
        let direct = RotationVector::to_axis_angle_unwrapped(*self);
        if norm.is_zero() {
            t.add(
                "RotationVector::to_axis_angle_unwrapped (axis, relative angle)",
                class,
                if direct.axis().is_none() {
                    0.0
                } else {
                    f64::INFINITY
                },
                self,
            );
            return;
        }
        let n = f3(direct.axis().unwrap().into_inner());
        let err = vec_abs_err(n, &v.normalized(), eps).max(scalar_rel_err(
            direct.angle_unwrapped().to_f64(),
            &norm,
            eps,
        ));
        t.add(
            "RotationVector::to_axis_angle_unwrapped (axis, relative angle)",
            class,
            err,
            self,
        );
    }
}

impl<T: Real> Source<T> for Mrp<T> {
    const NAME: &'static str = "Mrp";
    const FLIP_OK: bool = true;
    fn from_exact(q: &Q) -> Vec<Self> {
        let e = Exact::new(q.clone());
        let mut out = vec![Mrp::new_unchecked(v3_t(&e.mrp))];
        let shadow = v3_t::<T>(&e.mrp_other);
        // The shadow of a tiny MRP overflows in f32.
        if !e.mrp.is_zero() && shadow.is_finite() {
            out.push(Mrp::new_unchecked(shadow));
        }
        out
    }
    fn exact(&self) -> Q {
        Q::from_mrp(&V3::from_f64(f3(self.vector())))
    }
    fn extra(&self, t: &mut Tally, class: Class, _p: &Point<T>) {
        let eps = eps_of::<T>();
        let p = V3::from_f64(f3(self.vector()));
        if p.is_zero() {
            return;
        }
        let exact = p.scale(&(-R::one() / p.norm2()));
        let Some(s) = self.shadow() else { return };
        t.add(
            "Mrp::shadow",
            class,
            rel_err(f3(s.vector()), &exact, eps),
            self,
        );
    }
}

/// Every common output of one source against the exact outputs of the rotation it stands for.
fn measure<T: Real, S: Source<T>>(t: &mut Tally, class: Class, s: &S, p: &Point<T>) {
    let eps = eps_of::<T>();
    let e = Exact::new(s.exact());
    let name = |to: &str| format!("{} → {to}", S::NAME);
    if S::NAME != "UnitQuaternion" {
        t.add(
            &name("UnitQuaternion"),
            class,
            quat_err(f4(s.to_quaternion()), &e.q, eps),
            s,
        );
    }
    if S::NAME != "RotationMatrix" {
        t.add(
            &name("RotationMatrix"),
            class,
            mat_err(f33(&s.to_rotation_matrix()), &e.m, eps),
            s,
        );
    }
    if S::NAME != "AxisAngle" {
        let (axis, angle) = axis_angle_err(&s.to_axis_angle(), &e, S::FLIP_OK);
        t.add(&name("AxisAngle (axis)"), class, axis, s);
        t.add(&name("AxisAngle (angle)"), class, angle, s);
    }
    if S::NAME != "RotationVector" {
        let v = f3(s.to_rotation_vector().vector());
        t.add(
            &name("RotationVector"),
            class,
            log_err(v, &e, S::FLIP_OK, eps),
            s,
        );
    }
    if S::NAME != "Mrp" {
        t.add(
            &name("Mrp"),
            class,
            mrp_err(f3(s.to_mrp().vector()), &e, S::FLIP_OK, eps),
            s,
        );
    }
    let exact = e.q.rotate(&p.exact);
    t.add(
        &format!("{}::rotate", S::NAME),
        class,
        point_err(f3(s.rotate(p.p)), &exact, &p.exact, eps),
        s,
    );
    t.add(
        &format!("{}::angle", S::NAME),
        class,
        abs_err(s.angle().to_f64(), &e.angle, eps),
        s,
    );
    s.extra(t, class, p);
}

/// Points at huge and tiny scales, rotated by every representation.
fn scale_points<T: Real>() -> Vec<f64> {
    if T::EPSILON.to_f64() > 1e-10 {
        vec![1e15, 1e-15, 1e30, 1e-30]
    } else {
        vec![1e150, 1e-150, 1e300, 1e-300]
    }
}

fn source_suite<T: Real, S: Source<T>>(t: &mut Tally, n_random: usize, seed: u64) {
    let mut rng = Rng(seed);
    let specs = specs(&mut rng, n_random);
    for (i, spec) in specs.iter().enumerate() {
        for s in S::from_exact(&spec.q) {
            let p = point::<T>(rng.direction());
            measure(t, spec.class, &s, &p);
            if spec.class == Class::Random && i % 8 == 0 {
                for k in scale_points::<T>() {
                    let d = rng.direction();
                    let p = point::<T>([d[0] * k, d[1] * k, d[2] * k]);
                    let exact = s.exact().rotate(&p.exact);
                    let name = format!("{}::rotate", S::NAME);
                    t.add(
                        &name,
                        Class::Scale,
                        point_err(f3(s.rotate(p.p)), &exact, &p.exact, eps_of::<T>()),
                        &s,
                    );
                }
            }
        }
    }
    // Quaternions with exact zero components (w = 0 exercises the canonical sign rule).
    if S::NAME == "UnitQuaternion" {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        for q in [
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, -1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
            [0.0, 0.6, -0.8, 0.0],
            [0.0, -0.0, -0.6, 0.8],
            [h, 0.0, -h, 0.0],
            [-h, 0.0, 0.0, h],
            [1.0, 0.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0, 0.0],
        ] {
            let exact = Q::from_wxyz_f64(q);
            for s in S::from_exact(&exact) {
                measure(t, Class::Axes, &s, &point::<T>(rng.direction()));
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Inputs outside the output ranges: axis-angle angles beyond [0, pi], long rotation vectors.

fn beyond_suite<T: Real>(t: &mut Tally, seed: u64) {
    let mut rng = Rng(seed);
    let axes = hard_axes(&mut rng);
    for &a in &axes {
        let axis = UnitVector3::from_vector(Vector3::new(
            T::from_f64(a[0]),
            T::from_f64(a[1]),
            T::from_f64(a[2]),
        ))
        .unwrap();
        for angle in [
            -1e-10,
            -1.0,
            -3.0,
            -PI,
            PI + 1e-9,
            4.0,
            2.0 * PI - 1e-9,
            2.0 * PI,
            7.0,
            4.0 * PI - 0.1,
            100.0,
            -1000.0,
        ] {
            let s = AxisAngle::new(axis, T::from_f64(angle));
            measure(t, Class::Beyond, &s, &point::<T>(rng.direction()));
        }
        // Not within 1e-15 of 2 pi k: see the note in the report.
        for len in [
            PI + 1e-9,
            3.5,
            4.0,
            5.0,
            6.0,
            2.0 * PI - 1e-9,
            10.0,
            100.0,
            1e4,
        ] {
            let n = V3::from_f64(a).normalized().scale(&R::from_f64(len));
            let s = RotationVector::new_unchecked(v3_t::<T>(&n));
            measure(t, Class::Beyond, &s, &point::<T>(rng.direction()));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Matrices with noise, and the nearest rotation.

fn noise_levels() -> Vec<f64> {
    (3..=12).map(|k| 10f64.powi(-k)).collect()
}

fn noisy<T: Real>(q: &Q, noise: f64, rng: &mut Rng) -> Matrix3<T> {
    let m = q.to_matrix();
    let rows = [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| T::from_f64(m.get(i, j).to_f64() + noise * rng.range(-1.0, 1.0)))
    });
    Matrix3::from_rows(rows)
}

fn exact_matrix<T: Real>(m: &Matrix3<T>) -> M3 {
    M3::from_rows_f64(m.to_rows().map(|r| r.map(Real::to_f64)))
}

fn noise_suite<T: Real>(t: &mut Tally, n_random: usize, seed: u64) {
    let eps = eps_of::<T>();
    let mut rng = Rng(seed);
    let specs = specs(&mut rng, n_random);
    for (i, spec) in specs.iter().enumerate() {
        // All the random rotations, every fourth hard one.
        if spec.class != Class::Random && i % 4 != 0 {
            continue;
        }
        for noise in noise_levels() {
            let m = noisy::<T>(&spec.q, noise, &mut rng);
            let polar = exact_matrix(&m).polar();
            let r = RotationMatrix::from_matrix_nearest(m).unwrap();
            t.add(
                "RotationMatrix::from_matrix_nearest",
                Class::Noise,
                mat_err(f33(&r), &polar, eps),
                &m,
            );
            if let Ok(checked) = RotationMatrix::from_rows(m.to_rows()) {
                t.add(
                    "RotationMatrix::from_rows (checked, projected)",
                    Class::Noise,
                    mat_err(f33(&checked), &polar, eps),
                    &m,
                );
            }
            // Every conversion of the projected matrix, against the polar factor of the input.
            let s = NoisyMatrix { m, r };
            measure(t, Class::Noise, &s, &point::<T>(rng.direction()));
        }
    }
}

/// A noisy matrix brought to a rotation by `from_matrix_nearest`; its exact rotation is the
/// polar factor of the noisy matrix as given.
#[derive(Clone, Copy, Debug)]
struct NoisyMatrix<T: Real> {
    m: Matrix3<T>,
    r: RotationMatrix<T>,
}

impl<T: Real> Rotation<T> for NoisyMatrix<T> {
    fn identity() -> Self {
        unreachable!("only used as an input")
    }
    fn from_quaternion(_: UnitQuaternion<T>) -> Self {
        unreachable!("only used as an input")
    }
    fn to_quaternion(self) -> UnitQuaternion<T> {
        self.r.to_quaternion()
    }
    fn inverse(self) -> Self {
        unreachable!("only used as an input")
    }
    fn to_rotation_matrix(self) -> RotationMatrix<T> {
        self.r
    }
    fn rotate(self, p: Vector3<T>) -> Vector3<T> {
        self.r.rotate(p)
    }
}

impl<T: Real> Source<T> for NoisyMatrix<T> {
    const NAME: &'static str = "RotationMatrix";
    const FLIP_OK: bool = true;
    fn from_exact(_: &Q) -> Vec<Self> {
        unreachable!("built by noise_suite")
    }
    fn exact(&self) -> Q {
        Q::from_matrix_nearest(&exact_matrix(&self.m))
    }
}

fn nearest_suite<T: Real>(t: &mut Tally, n_random: usize, seed: u64) {
    let eps = eps_of::<T>();
    let mut rng = Rng(seed);
    let specs = specs(&mut rng, n_random);
    for (i, spec) in specs.iter().enumerate() {
        if spec.class != Class::Random && i % 2 != 0 {
            continue;
        }
        // The rounded rotation itself: its polar factor is within rounding of it.
        let m = noisy::<T>(&spec.q, 0.0, &mut rng);
        let polar = exact_matrix(&m).polar();
        t.add(
            "nearest_rotation",
            spec.class,
            mat_err(f33(&nearest_rotation(m).unwrap()), &polar, eps),
            &m,
        );
        let checked = RotationMatrix::from_rows(m.to_rows()).unwrap();
        t.add(
            "RotationMatrix::from_rows (checked, projected)",
            spec.class,
            mat_err(f33(&checked), &polar, eps),
            &m,
        );
        if spec.class == Class::Random {
            for noise in noise_levels() {
                let m = noisy::<T>(&spec.q, noise, &mut rng);
                let polar = exact_matrix(&m).polar();
                t.add(
                    "nearest_rotation",
                    Class::Noise,
                    mat_err(f33(&nearest_rotation(m).unwrap()), &polar, eps),
                    &m,
                );
            }
            // Huge and tiny scales (a scaled matrix has the same polar factor).
            let scales: &[f64] = if eps > 1e-10 {
                &[1e30, 1e-30, 1e-40, 3.0, 1e-3]
            } else {
                &[1e300, 1e-300, 1e-310, 3.0, 1e-3]
            };
            for &s in scales {
                let m = noisy::<T>(&spec.q, 1e-6, &mut rng);
                let m =
                    Matrix3::from_rows(m.to_rows().map(|r| r.map(|x| T::from_f64(x.to_f64() * s))));
                if m.to_rows().iter().flatten().all(|x| *x == T::ZERO) {
                    continue;
                }
                let polar = exact_matrix(&m).polar();
                t.add(
                    "nearest_rotation",
                    Class::Scale,
                    mat_err(f33(&nearest_rotation(m).unwrap()), &polar, eps),
                    &m,
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Pairs: products, angles between rotations, frame changes.

fn pair_specs(rng: &mut Rng, n_random: usize) -> Vec<(Class, Q, Q)> {
    let mut out = Vec::new();
    for k in 1..=17 {
        let q1 = rng.rotation();
        let d = aa(rng.direction(), 10f64.powi(-k));
        let q2 = q1.mul(&d);
        out.push((Class::Pairs, q1.clone(), q2.clone()));
        out.push((Class::Pairs, q1.clone(), q2.neg()));
        out.push((Class::Pairs, d.clone(), Q::identity()));
        let far = aa(rng.direction(), PI - 10f64.powi(-k));
        out.push((Class::NearPi, q1.clone(), q1.mul(&far)));
    }
    for _ in 0..n_random {
        out.push((Class::Random, rng.rotation(), rng.rotation()));
    }
    out
}

fn pairs_suite<T: Real>(t: &mut Tally, n_random: usize, seed: u64) {
    let eps = eps_of::<T>();
    let mut rng = Rng(seed);
    for (class, a, b) in pair_specs(&mut rng, n_random) {
        // Quaternions.
        let qa = <UnitQuaternion<T> as Source<T>>::from_exact(&a)[0];
        let qb = <UnitQuaternion<T> as Source<T>>::from_exact(&b)[0];
        let (ea, eb) = (Source::<T>::exact(&qa), Source::<T>::exact(&qb));
        let input = (qa, qb);
        t.add(
            "UnitQuaternion * UnitQuaternion",
            class,
            quat_err(f4(qa * qb), &ea.mul(&eb), eps),
            &input,
        );
        t.add(
            "UnitQuaternion * inverse",
            class,
            quat_err(f4(qa * qb.inverse()), &ea.mul(&eb.conj()), eps),
            &input,
        );
        t.add(
            "UnitQuaternion::angle_to",
            class,
            // Relative: an absolute measure would let any output in [0, 2 theta] pass for tiny
            // angles.
            scalar_rel_err(qa.angle_to(qb).to_f64(), &ea.angle_between(&eb), eps),
            &input,
        );
        t.add(
            "UnitQuaternion::in_frame",
            class,
            quat_err(f4(qa.in_frame(qb)), &eb.mul(&ea).mul(&eb.conj()), eps),
            &input,
        );
        // Matrices.
        let ma = <RotationMatrix<T> as Source<T>>::from_exact(&a)[0];
        let mb = <RotationMatrix<T> as Source<T>>::from_exact(&b)[0];
        let (pa, pb) = (
            exact_matrix(&ma.matrix()).polar(),
            exact_matrix(&mb.matrix()).polar(),
        );
        let input = (ma, mb);
        t.add(
            "RotationMatrix * RotationMatrix",
            class,
            mat_err(f33(&(ma * mb)), &pa.mul(&pb), eps),
            &input,
        );
        t.add(
            "RotationMatrix * inverse",
            class,
            mat_err(f33(&(ma * mb.inverse())), &pa.mul(&pb.transpose()), eps),
            &input,
        );
        t.add(
            "RotationMatrix::in_frame",
            class,
            mat_err(
                f33(&ma.in_frame(mb)),
                &pb.mul(&pa).mul(&pb.transpose()),
                eps,
            ),
            &input,
        );
        let angle = Q::from_matrix(&pa).angle_between(&Q::from_matrix(&pb));
        t.add(
            "RotationMatrix::angle_to",
            class,
            abs_err(ma.angle_to(mb).to_f64(), &angle, eps),
            &input,
        );
        // The other representations, through the common trait.
        pair_generic::<T, AxisAngle<T>>(t, class, &a, &b);
        pair_generic::<T, RotationVector<T>>(t, class, &a, &b);
        pair_generic::<T, Mrp<T>>(t, class, &a, &b);
    }
}

fn pair_generic<T: Real, S: Source<T>>(t: &mut Tally, class: Class, a: &Q, b: &Q) {
    let eps = eps_of::<T>();
    let (sa, sb) = (S::from_exact(a)[0], S::from_exact(b)[0]);
    let (ea, eb) = (sa.exact(), sb.exact());
    let input = (sa, sb);
    t.add(
        &format!("{}::angle_to", S::NAME),
        class,
        abs_err(sa.angle_to(sb).to_f64(), &ea.angle_between(&eb), eps),
        &input,
    );
    // The product comes back in S; its coordinates are ill-conditioned relative to the inputs
    // (a small product of two large rotations), so measure the rotation it stands for: the
    // angle between it and the exact product.
    let err = sa.compose(sb).exact().angle_between(&ea.mul(&eb)).to_f64() / eps;
    t.add(
        &format!("{}::compose (rotation error)", S::NAME),
        class,
        err,
        &input,
    );
}

// ---------------------------------------------------------------------------------------------
// Normalisation of quaternions and vectors, norms, differential rotations.

fn normalise_suite<T: Real>(t: &mut Tally, n_random: usize, seed: u64) {
    let eps = eps_of::<T>();
    let mut rng = Rng(seed);
    let small = eps > 1e-10;
    let scales: Vec<f64> = if small {
        vec![1e30, 1e-30, 1e-40, 1e-44, 2f64.powi(100)]
    } else {
        vec![
            1e300,
            1e-300,
            1e-310,
            5e-322,
            2f64.powi(1000),
            1e150,
            1e-150,
        ]
    };
    let mut quats: Vec<(Class, [f64; 4])> = Vec::new();
    let mut vecs: Vec<(Class, [f64; 3])> = Vec::new();
    for _ in 0..n_random {
        let q = [0; 4].map(|_| rng.range(-2.0, 2.0));
        quats.push((Class::Random, q));
        vecs.push((Class::Random, [0; 3].map(|_| rng.range(-2.0, 2.0))));
        if quats.len().is_multiple_of(4) {
            for &s in &scales {
                quats.push((Class::Scale, q.map(|c| c * s)));
                vecs.push((Class::Scale, [q[0] * s, q[1] * s, q[2] * s]));
            }
        }
    }
    // Mixed magnitudes, exact zeros, nearly unit.
    let big = if small { 1e30 } else { 1e300 };
    for q in [
        [big, 1.0, 0.0, -1.0 / big],
        [0.0, 0.0, -1.0 / big, 0.0],
        [1.0, 1.0 / big, 0.0, 0.0],
        [0.0, big, big, 0.0],
    ] {
        quats.push((Class::Scale, q));
        vecs.push((Class::Scale, [q[0], q[1], q[2]]));
    }
    for k in 1..=17 {
        let d = 10f64.powi(-k);
        quats.push((Class::Small, [1.0 + d, -d, 0.0, d]));
        quats.push((Class::Small, [0.5, -0.5 + d, 0.5, 0.5]));
        vecs.push((Class::Small, [1.0 - d, d, 0.0]));
        vecs.push((Class::Small, [0.6, -0.8 + d, 0.0]));
    }
    for (class, q) in quats {
        let qt = q.map(T::from_f64);
        let exact = Q::from_wxyz_f64(qt.map(Real::to_f64));
        if exact.norm2().is_zero() {
            continue;
        }
        let out = UnitQuaternion::new_normalize(qt[0], qt[1], qt[2], qt[3]).unwrap();
        t.add(
            "UnitQuaternion::new_normalize",
            class,
            quat_err(f4(out), &exact.normalized(), eps),
            &qt,
        );
    }
    for (class, v) in vecs {
        let vt = Vector3::new(T::from_f64(v[0]), T::from_f64(v[1]), T::from_f64(v[2]));
        let exact = V3::from_f64(f3(vt));
        if exact.is_zero() {
            continue;
        }
        // A subnormal norm cannot be stored to a relative 4 eps: measure normal results only.
        if exact.norm() >= R::from_f64(T::MIN_POSITIVE.to_f64()) {
            t.add(
                "Vector3::norm",
                class,
                scalar_rel_err(vt.norm().to_f64(), &exact.norm(), eps),
                &vt,
            );
        }
        let n = UnitVector3::from_vector(vt).unwrap();
        t.add(
            "UnitVector3::from_vector",
            class,
            vec_abs_err(f3(n.into_inner()), &exact.normalized(), eps),
            &vt,
        );
    }
}

fn differential_suite<T: Real>(t: &mut Tally, n_random: usize, seed: u64) {
    let eps = eps_of::<T>();
    let mut rng = Rng(seed);
    for i in 0..n_random {
        let (class, dt) = if i % 2 == 0 {
            (Class::Random, rng.range(0.0, 1.5))
        } else {
            (Class::Small, 10f64.powi(-(i as i32 % 17) - 1))
        };
        let d = rng.direction();
        let w = AngularVelocity::new(Vector3::new(
            T::from_f64(d[0] * 2.0),
            T::from_f64(d[1] * 2.0),
            T::from_f64(d[2] * 2.0),
        ));
        let dt = T::from_f64(dt);
        let we = V3::from_f64(f3(w.vector()));
        let exact = Q::from_rotation_vector(&we.scale(&R::from_f64(dt.to_f64())));
        t.add(
            "AngularVelocity::rotation_after",
            class,
            quat_err(f4(w.rotation_after(dt)), &exact, eps),
            &(w, dt),
        );
        let x = point::<T>(rng.direction());
        let exact = we.cross(&x.exact);
        let err = f3(w.point_velocity(x.p));
        let scale = we.norm() * x.exact.norm();
        let err = (V3::from_f64(err).sub(&exact).norm() / scale).to_f64() / eps;
        t.add("AngularVelocity::point_velocity", class, err, &(w, x.p));
    }
}

// ---------------------------------------------------------------------------------------------
// Conversions between scalar types (measured in f32 eps).

fn cast_suite(t: &mut Tally, n_random: usize, seed: u64) {
    let eps = f32::EPSILON as f64;
    let mut rng = Rng(seed);
    for spec in specs(&mut rng, n_random) {
        let q = <UnitQuaternion<f64> as Source<f64>>::from_exact(&spec.q)[0];
        let exact = Source::<f64>::exact(&q);
        t.add(
            "UnitQuaternion::cast (f64 → f32)",
            spec.class,
            quat_err(f4(q.cast::<f32>()), &exact, eps),
            &q,
        );
        let m = <RotationMatrix<f64> as Source<f64>>::from_exact(&spec.q)[0];
        let exact = exact_matrix(&m.matrix()).polar();
        t.add(
            "RotationMatrix::cast (f64 → f32)",
            spec.class,
            mat_err(f33(&m.cast::<f32>()), &exact, eps),
            &m,
        );
    }
}

// ---------------------------------------------------------------------------------------------
// The suites, as tests (each asserts the bound) and as the report.

const N_RANDOM: usize = 600;
const N_RANDOM_F32: usize = 150;

/// A named group of measurements.
type Suite = (&'static str, fn(&mut Tally));

/// A random-sample size times `ROTKIT_ACCURACY_SCALE` (default 1), for deeper one-off checks of
/// the tails: `ROTKIT_ACCURACY_SCALE=10 cargo test -p rotkit --all-features --release --test
/// accuracy`.
fn n(base: usize) -> usize {
    let scale = std::env::var("ROTKIT_ACCURACY_SCALE")
        .ok()
        .and_then(|s| s.parse().ok());
    base * scale.unwrap_or(1).max(1)
}

fn f64_suites() -> Vec<Suite> {
    vec![
        ("quaternion", |t| {
            source_suite::<f64, UnitQuaternion<f64>>(t, n(N_RANDOM), 1)
        }),
        ("matrix", |t| {
            source_suite::<f64, RotationMatrix<f64>>(t, n(N_RANDOM), 2)
        }),
        ("axis-angle", |t| {
            source_suite::<f64, AxisAngle<f64>>(t, n(N_RANDOM), 3)
        }),
        ("rotation vector", |t| {
            source_suite::<f64, RotationVector<f64>>(t, n(N_RANDOM), 4)
        }),
        ("mrp", |t| source_suite::<f64, Mrp<f64>>(t, n(N_RANDOM), 5)),
        ("beyond", |t| beyond_suite::<f64>(t, 6)),
        ("noise", |t| noise_suite::<f64>(t, n(150), 7)),
        ("nearest", |t| nearest_suite::<f64>(t, n(300), 8)),
        ("pairs", |t| pairs_suite::<f64>(t, n(500), 9)),
        ("normalise", |t| normalise_suite::<f64>(t, n(1000), 10)),
        ("differential", |t| differential_suite::<f64>(t, n(500), 11)),
    ]
}

fn f32_suites() -> Vec<Suite> {
    vec![
        ("quaternion", |t| {
            source_suite::<f32, UnitQuaternion<f32>>(t, n(N_RANDOM_F32), 21)
        }),
        ("matrix", |t| {
            source_suite::<f32, RotationMatrix<f32>>(t, n(N_RANDOM_F32), 22)
        }),
        ("axis-angle", |t| {
            source_suite::<f32, AxisAngle<f32>>(t, n(N_RANDOM_F32), 23)
        }),
        ("rotation vector", |t| {
            source_suite::<f32, RotationVector<f32>>(t, n(N_RANDOM_F32), 24)
        }),
        ("mrp", |t| {
            source_suite::<f32, Mrp<f32>>(t, n(N_RANDOM_F32), 25)
        }),
        ("beyond", |t| beyond_suite::<f32>(t, 26)),
        ("noise", |t| noise_suite::<f32>(t, n(40), 27)),
        ("nearest", |t| nearest_suite::<f32>(t, n(100), 28)),
        ("pairs", |t| pairs_suite::<f32>(t, n(150), 29)),
        ("normalise", |t| normalise_suite::<f32>(t, n(300), 30)),
        ("cast", |t| cast_suite(t, n(100), 31)),
    ]
}

fn run(suites: &[Suite], only: &[&str]) -> Tally {
    let mut t = Tally::default();
    for (name, suite) in suites {
        if only.is_empty() || only.contains(name) {
            suite(&mut t);
        }
    }
    t
}

#[test]
fn f64_quaternion_and_matrix_inputs() {
    run(&f64_suites(), &["quaternion", "matrix"]).assert_within_bound();
}

#[test]
fn f64_axis_angle_rotation_vector_and_mrp_inputs() {
    run(
        &f64_suites(),
        &["axis-angle", "rotation vector", "mrp", "beyond"],
    )
    .assert_within_bound();
}

#[test]
fn f64_noisy_matrices_and_nearest_rotation() {
    run(&f64_suites(), &["noise", "nearest"]).assert_within_bound();
}

#[test]
fn f64_pairs_normalisation_and_differential() {
    run(&f64_suites(), &["pairs", "normalise", "differential"]).assert_within_bound();
}

#[test]
fn f32_in_f32_eps() {
    run(&f32_suites(), &[]).assert_within_bound();
}

/// The reference itself: independent formulas agree to far below 2^-52, and the angle between
/// rotations is `4 atan2(|q1 - q2|, |q1 + q2|)` (not 2, as an earlier statement of the convention had it).
#[test]
fn reference_is_self_consistent() {
    let tiny = R::from_f64(1e-50);
    let mut rng = Rng(99);
    for _ in 0..50 {
        let axis = V3::from_f64(rng.direction());
        let angle = R::from_f64(rng.range(-7.0, 7.0));
        let q = Q::from_axis_angle(&axis, &angle);
        let p = V3::from_f64(rng.direction());
        assert!(q.rotate(&p).sub(&rodrigues(&axis, &angle, &p)).norm() < tiny);
        assert!(
            q.to_matrix()
                .sub(&reference::axis_angle_matrix(&axis, &angle))
                .max_abs()
                < tiny
        );
        assert!(q.to_matrix().mul_vec(&p).sub(&q.rotate(&p)).norm() < tiny);
        let back = Q::from_matrix(&q.to_matrix());
        assert!(
            back.dot(&q).abs() - R::one() > -tiny.clone() && back.dot(&q).abs() - R::one() < tiny
        );
        // Round trips through the log and the MRPs (canonical sign).
        let c = q.canonical();
        let d = Q::from_rotation_vector(&c.log());
        assert!((d.dot(&c) - R::one()).abs() < tiny);
        assert!((Q::from_mrp(&c.mrp()).dot(&c) - R::one()).abs() < tiny);
        // The polar factor of U H (H symmetric positive definite) is U.
        let s = M3::from_fn(|i, j| R::from_f64(0.05 * ((i + j) as f64 - 1.5)));
        let h = M3::identity().add(&s.add(&s.transpose()));
        let u = q.to_matrix();
        assert!(u.mul(&h).polar().sub(&u).max_abs() < tiny);
        // The angle between rotations: the factor is 4.
        let q2 = Q::from_axis_angle(
            &V3::from_f64(rng.direction()),
            &R::from_f64(rng.range(0.0, 3.0)),
        );
        let (a, b) = (
            q.normalized(),
            if q.dot(&q2).is_negative() {
                q2.neg()
            } else {
                q2.clone()
            },
        );
        let dif = Q::new(&a.w - &b.w, a.v.sub(&b.v)).norm2().sqrt();
        let sum = Q::new(&a.w + &b.w, a.v.add(&b.v)).norm2().sqrt();
        let by_formula = dif.atan2(&sum) * 4.0;
        assert!((by_formula - q.angle_between(&q2)).abs() < tiny);
    }
    // Rounding back to doubles is correct rounding.
    assert_eq!((R::one() / 3.0).to_f64(), 1.0 / 3.0);
    assert_eq!(R::pi().to_f64(), PI);
    assert_eq!((R::from_f64(5e-324) * 0.5).to_f64(), 0.0);
    for x in [1.0, -0.1, PI, 1e-300, 5e-324, 1.7e308, -3.3e-17, 2.5e-310] {
        assert_eq!(R::from_f64(x).to_f64(), x);
    }
    assert_eq!(
        R::from_f64(-2.0).atan2(&R::from_f64(-1.0)).to_f64(),
        (-2.0f64).atan2(-1.0)
    );
}

/// Regenerates docs/ACCURACY.md (and asserts the bound like the other tests):
/// `cargo test -p rotkit --all-features --test accuracy -- --ignored write_accuracy_report`.
#[test]
#[ignore = "writes docs/ACCURACY.md; run explicitly"]
fn write_accuracy_report() {
    let f64_tally = run(&f64_suites(), &[]);
    let f32_tally = run(&f32_suites(), &[]);
    let mut doc = String::new();
    doc.push_str(REPORT_HEAD);
    let _ = writeln!(
        doc,
        "\n## f64 (errors in eps = 2^-52; {} measurements)\n",
        f64_tally.count()
    );
    doc.push_str(&f64_tally.table());
    let _ = writeln!(
        doc,
        "\n## f32 (errors in eps = 2^-23, reference from the f32 input bits; {} measurements)\n",
        f32_tally.count()
    );
    doc.push_str(&f32_tally.table());
    doc.push_str("\n## Input classes\n\n");
    for c in Class::ALL {
        let _ = writeln!(doc, "- **{}**: {}.", c.label(), c.describe());
    }
    doc.push_str(REPORT_TAIL);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/ACCURACY.md");
    std::fs::write(path, doc).expect("write docs/ACCURACY.md");
    f64_tally.assert_within_bound();
    f32_tally.assert_within_bound();
}

const REPORT_HEAD: &str = "# Accuracy

Generated by

```sh
cargo test -p rotkit --all-features --test accuracy -- --ignored write_accuracy_report
```

(`crates/rotkit/tests/accuracy.rs`; do not edit by hand). Every function is measured against an
arbitrary-precision reference (`crates/rotkit/tests/reference`, astro-float at 192 bits, about
57 digits) computed from the exact bits of the input, on the hard inputs of docs/CONVENTIONS.md and a few
thousand seeded random ones. The bar is **4 eps** for every function on every input; the tests
(`cargo test -p rotkit --test accuracy`) assert it. Each cell is the largest error measured for
that function and input class.

Measures (docs/CONVENTIONS.md): quaternion outputs, the smaller over the sign of the largest component
error; matrix outputs, the largest element error; points, `|x' - x'_ref| / |x|`; rotation vectors
and MRPs, `|v - v_ref| / |v_ref|`; angles, the absolute error (the quaternions' `angle_to`:
relative); unit axes, `|n - n_ref|`.
`A → B` is the conversion `B::from(a)` (the `Rotation` trait's `to_*`).

What the reference takes a stored input to stand for: a quaternion, its normalisation; a matrix,
its nearest rotation (the polar factor, by Newton's iteration at 192 bits); an axis, its
normalisation. Noisy matrices enter through `RotationMatrix::from_matrix_nearest` and are
compared with the polar factor of the noisy matrix as given.
";

const REPORT_TAIL: &str = "
## Other reports

- Euler angles, all 24 conventions near and at gimbal lock: [ACCURACY_EULER.md](ACCURACY_EULER.md).
- Rigid displacements (SE(3) forms, exp/log, Jacobians, screw interpolation, means,
  registration) and the SE(2) Jacobians: [ACCURACY_SE3.md](ACCURACY_SE3.md).
- Planar displacements (every form of `Displacement2`, exp/log, the operations):
  [ACCURACY_PLANAR.md](ACCURACY_PLANAR.md).
- The batch kernels (`rotkit::batch`) on the batch path: `cargo test -p rotkit --all-features
  --test batch_accuracy -- --nocapture` prints each kernel's worst error (asserted at 4 eps).
- Exponential-map Jacobians and their coefficients: `cargo test -p rotkit --test calculus --
  --nocapture` prints the worst errors (asserted at 4 eps): coefficients `a`, `b`, `g` 1.55,
  1.11, 1.08 eps; `J_r`, `J_r^-1`, `J_l`, `J_l^-1` 1.63, 1.66, 1.63, 1.66 eps.
- Slerp on hard pairs (1e-15 to pi - 1e-12 apart): `cargo test -p rotkit --test interpolate --
  --nocapture` (asserted at 4 eps).

## Notes

- Where the input fixes the sign of the rotation's quaternion only to rounding (a matrix, a
  rotation vector or an MRP whose rotation is within an ulp of pi; compositions), a rotation
  vector, MRP or axis-angle output may be either representative of the reference rotation
  (`v` or `-(2 pi - |v|) v / |v|`; `p` or its shadow; `(n, t)` or `(-n, 2 pi - t)`) and is
  measured against the nearer. Quaternion and axis-angle inputs fix the sign exactly and are
  measured against the canonical form only.
- Compositions in a three-parameter form (`AxisAngle`, `RotationVector`, `Mrp` `::compose`) are
  measured by the rotation they return: the angle between it (evaluated exactly from the
  output's bits) and the exact product. Their coordinates are ill-conditioned relative to the
  inputs (two rotations near pi whose product is small), so a relative error there measures the
  problem rather than the method.
- `RotationVector` conversions carry `|v|` to twice the working precision, so long vectors
  (`|v|` up to 1e4 measured) wrap as accurately as short ones. Not measured: vectors with `|v|`
  within about 1e-15 of a multiple of 2 pi. There the wrapped rotation is tiny (for `|v|` the
  double nearest 2 pi, about 3.5e-17 rad) and arises from a cancellation at the 1e-32 level:
  its quaternion is still exact to the last bit (0.0 eps), but the relative error of its
  rotation vector or MRP, about 9 eps there, would need triple precision to reach 4.
- The unwrapped `RotationVector::angle` (`|v|`) and `RotationVector::to_axis_angle` are lengths
  without bound and are measured relatively.
- Deeper check (`cargo test -p rotkit --all-features --release --test accuracy -- --ignored
  mrp_compose_deep --nocapture`, 50,000 random pairs): `Mrp::compose`, now the unnormalised
  quaternion product in compensated arithmetic (Dot2), stays at 2.74 eps (f64) and 2.35 (f32
  eps; it was 4.14 and 4.98 through rounded unit quaternions); `RotationVector::compose`
  reaches 4.42 eps (f64) at that depth: its two exponentials round in working precision, which
  a compensated product alone does not remove. This is the one measured exceedance of the bar.
- `UnitQuaternion::angle_to` is measured relatively (an absolute measure lets anything in
  `[0, 2 theta]` pass for tiny angles): 1.5 eps at every angle. The other representations'
  `angle_to` go through their conversion to a quaternion, whose absolute rounding (about 1 eps)
  bounds them; they are measured absolutely.
- no_std builds use the `libm` crate's elementary functions (within 1 ulp where glibc's are
  within half): the accuracy and round-trip suites run there too (`.ci/run`), with Euler round
  trips held to 6 eps (measured 4.0) instead of 4; the Euler report run there
  (`cargo test -p rotkit --no-default-features --features libm --test euler_accuracy`) finds
  a middle angle 2.09 eps off against its 2 eps bar.
- Points are measured at norms from 1e-300 to 1e300; points within a factor 4 of `f64::MAX`
  can overflow in the partial sums `a p + b u` of the quaternion rotation.
";

/// `Mrp::compose` past pi, at ten times the random samples (it reached 4.14 eps f64 and 4.98
/// f32 there through unit quaternions): `cargo test -p rotkit --all-features --release --test
/// accuracy -- --ignored mrp_compose_deep --nocapture`.
#[test]
#[ignore = "deep sampling; run explicitly in release"]
fn mrp_compose_deep() {
    let mut t64 = Tally::default();
    pairs_suite::<f64>(&mut t64, 50_000, 9);
    let mut t32 = Tally::default();
    pairs_suite::<f32>(&mut t32, 50_000, 9);
    let (e64, e32) = (
        t64.max_of("Mrp::compose (rotation error)"),
        t32.max_of("Mrp::compose (rotation error)"),
    );
    println!("Mrp::compose: f64 {e64:.2} eps, f32 {e32:.2} eps (f32's eps)");
    assert!(e64 <= BOUND && e32 <= BOUND);
    // Known at this depth and not yet fixed: `RotationVector::compose` reaches 5.45 eps (f64)
    // on random pairs (through two exps and a log, each rounding in working precision).
    let rv = t64.max_of("RotationVector::compose (rotation error)");
    println!("RotationVector::compose: f64 {rv:.2} eps");
}

/// `UnitQuaternion::rotate` deep: 60000 rotations and points of each kind of quaternion a
/// program holds (from `from_axis_angle` on a normalised axis, from `new_normalize`, products
/// of two, and angles within 0.1 of pi), each off unit length by its rounding; beside it the
/// form that takes `|q| = 1` (`p + 2 w (u x p) + 2 u x (u x p)`), which reaches 6 to 8 eps
/// there: `cargo test -p rotkit --all-features --release --test accuracy -- --ignored
/// rotate_deep --nocapture`.
#[test]
#[ignore = "deep sampling; run explicitly in release"]
fn rotate_deep() {
    fn unit_form<T: Real>(q: UnitQuaternion<T>, p: Vector3<T>) -> Vector3<T> {
        let (w, u) = (q.w(), q.vector());
        let t = u.cross(p);
        let t = t + t;
        p + t * w + u.cross(t)
    }
    fn run<T: Real>() -> (f64, f64) {
        let eps = eps_of::<T>();
        let mut rng = Rng(0x407a7e);
        let (mut worst, mut worst_unit) = (0.0f64, 0.0f64);
        for kind in 0..4 {
            let (mut w, mut wu) = (0.0f64, 0.0f64);
            for _ in 0..60_000 {
                let mut axis = || {
                    let d = rng.direction().map(T::from_f64);
                    Vector3::new(d[0], d[1], d[2]).normalize().unwrap()
                };
                let (a, b) = (axis(), axis());
                let (s, t) = (rng.range(0.0, PI), rng.range(0.0, PI));
                let q = match kind {
                    0 => UnitQuaternion::from_axis_angle(a, T::from_f64(s)),
                    1 => {
                        let c = [0; 4].map(|_| T::from_f64(rng.range(-1.0, 1.0)));
                        UnitQuaternion::new_normalize(c[0], c[1], c[2], c[3]).unwrap()
                    }
                    2 => {
                        UnitQuaternion::from_axis_angle(a, T::from_f64(s))
                            * UnitQuaternion::from_axis_angle(b, T::from_f64(t))
                    }
                    _ => UnitQuaternion::from_axis_angle(a, T::from_f64(PI - s / 31.0)),
                };
                let d = rng.direction().map(T::from_f64);
                let p = Vector3::new(d[0], d[1], d[2]);
                let x = V3::from_f64(f3(p));
                let exact = Q::from_wxyz_f64(f4(q)).normalized().rotate(&x);
                w = w.max(point_err(f3(q.rotate(p)), &exact, &x, eps));
                wu = wu.max(point_err(f3(unit_form(q, p)), &exact, &x, eps));
            }
            println!(
                "{}: kind {kind}: rotate {w:.2} eps, unit-norm form {wu:.2} eps",
                if eps > 1e-10 { "f32" } else { "f64" }
            );
            worst = worst.max(w);
            worst_unit = worst_unit.max(wu);
        }
        (worst, worst_unit)
    }
    let (e64, u64) = run::<f64>();
    let (e32, u32) = run::<f32>();
    println!("rotate: f64 {e64:.2}, f32 {e32:.2} eps; unit-norm form: f64 {u64:.2}, f32 {u32:.2}");
    assert!(e64 <= BOUND && e32 <= BOUND, "{e64} {e32}");
}
