//! Arbitrary-precision reference for the accuracy tests (docs/CONVENTIONS.md "Numerical standards").
//!
//! Every value here is a 192-bit binary float (about 57 decimal digits) from `astro-float`,
//! built from the exact bits of the f64 (or f32) inputs; the rotation formulas on top are the
//! textbook ones, evaluated so that rounding at this precision is far below `2^-52`. A matrix
//! input stands for its nearest rotation, the orthogonal polar factor ([`M3::polar`]).
//!
//! Use it from a test file with `mod reference;`. Not every test file uses every helper.
#![allow(dead_code)]

use astro_float::{BigFloat, Consts, RoundingMode};
use core::cmp::Ordering;
use core::ops::{Add, Div, Mul, Neg, Sub};
use std::cell::RefCell;

/// Working precision in bits.
pub const PREC: usize = 192;
const RM: RoundingMode = RoundingMode::ToEven;

thread_local! {
    // The constants cache (pi, ln 2) that astro-float's transcendental functions need.
    static CONSTS: RefCell<Consts> = RefCell::new(Consts::new().expect("astro-float constants cache"));
}

fn with_consts<T>(f: impl FnOnce(&mut Consts) -> T) -> T {
    CONSTS.with(|c| f(&mut c.borrow_mut()))
}

/// A real number at [`PREC`] bits. Arithmetic rounds to nearest; NaN (an astro-float error)
/// panics at once so that a broken reference can never pass for a result.
#[derive(Clone, Debug)]
pub struct R(BigFloat);

impl R {
    fn wrap(b: BigFloat) -> R {
        assert!(
            !b.is_nan() && !b.is_inf(),
            "reference arithmetic failed: {:?}",
            b.err()
        );
        R(b)
    }
    /// 0.
    pub fn zero() -> R {
        R::from_f64(0.0)
    }
    /// 1.
    pub fn one() -> R {
        R::from_f64(1.0)
    }
    /// The exact value of a finite double.
    pub fn from_f64(x: f64) -> R {
        assert!(x.is_finite(), "reference input {x} is not finite");
        if x != 0.0 && x.abs() < f64::MIN_POSITIVE {
            // astro-float 0.9 halves subnormals in `from_f64`: scale them into the normal range
            // first (exactly, by 2^64).
            let k = 2f64.powi(64);
            return R::wrap(BigFloat::from_f64(x * k, PREC)) / k;
        }
        R::wrap(BigFloat::from_f64(x, PREC))
    }
    /// The exact value of a finite single.
    pub fn from_f32(x: f32) -> R {
        R::from_f64(f64::from(x))
    }
    /// An integer (exact for `|i| < 2^53`).
    pub fn int(i: i32) -> R {
        R::from_f64(f64::from(i))
    }
    /// Pi to working precision.
    pub fn pi() -> R {
        R::wrap(with_consts(|cc| cc.pi(PREC, RM)))
    }
    /// The double nearest to `self` (round to nearest even; subnormal results may be rounded
    /// twice, which only ever matters in the last bit of an error estimate).
    pub fn to_f64(&self) -> f64 {
        if self.0.is_zero() {
            return 0.0;
        }
        let (m, _, sign, e, _) = self.0.as_raw_parts().expect("finite");
        const _: () = assert!(core::mem::size_of::<astro_float::Word>() == 8);
        let top = m[m.len() - 1];
        // Fold the lower words into a sticky bit: 64 > 53 + 1 bits, so `as f64` then rounds
        // exactly as the full mantissa would.
        let sticky = m[..m.len() - 1].iter().any(|&w| w != 0);
        let mant = (top | u64::from(sticky)) as f64;
        // The value is 0.m * 2^e, i.e. (m as integer) * 2^(e - 64).
        let v = scale_pow2(mant, i64::from(e) - 64);
        if sign.is_negative() { -v } else { v }
    }
    /// The single nearest to `self` (through f64; the double rounding is harmless here).
    pub fn to_f32(&self) -> f32 {
        self.to_f64() as f32
    }
    /// Square root (of a non-negative number).
    pub fn sqrt(&self) -> R {
        assert!(
            !self.is_negative(),
            "square root of a negative reference value"
        );
        R::wrap(self.0.sqrt(PREC, RM))
    }
    /// Sine.
    pub fn sin(&self) -> R {
        R::wrap(with_consts(|cc| self.0.sin(PREC, RM, cc)))
    }
    /// Cosine.
    pub fn cos(&self) -> R {
        R::wrap(with_consts(|cc| self.0.cos(PREC, RM, cc)))
    }
    /// Arctangent.
    pub fn atan(&self) -> R {
        R::wrap(with_consts(|cc| self.0.atan(PREC, RM, cc)))
    }
    /// Four-quadrant arctangent of `self / x` in `(-pi, pi]`, with `atan2(0, 0) = 0`.
    pub fn atan2(&self, x: &R) -> R {
        let y = self;
        if y.is_zero() && x.is_zero() {
            return R::zero();
        }
        // atan of a ratio of magnitude at most 1 (fast and well conditioned).
        if y.abs() <= x.abs() {
            let a = (y / x).atan();
            if !x.is_negative() {
                a
            } else if y.is_negative() {
                a - R::pi()
            } else {
                a + R::pi()
            }
        } else {
            let half_pi = R::pi() * 0.5;
            let a = (x / y).atan();
            if y.is_negative() {
                -half_pi - a
            } else {
                half_pi - a
            }
        }
    }
    /// `|self|`.
    pub fn abs(&self) -> R {
        R(self.0.abs())
    }
    /// `self^2`.
    pub fn sq(&self) -> R {
        self * self
    }
    /// True for zero.
    pub fn is_zero(&self) -> bool {
        self.0.is_zero()
    }
    /// True for a value below zero.
    pub fn is_negative(&self) -> bool {
        !self.0.is_zero() && self.0.is_negative()
    }
    /// True for a value above zero.
    pub fn is_positive(&self) -> bool {
        !self.0.is_zero() && self.0.is_positive()
    }
    /// The larger of two values.
    pub fn max(self, o: R) -> R {
        if o > self { o } else { self }
    }
    /// The smaller of two values.
    pub fn min(self, o: R) -> R {
        if o < self { o } else { self }
    }
}

// x * 2^k without intermediate over- or underflow (exact unless the result is subnormal).
fn scale_pow2(mut x: f64, mut k: i64) -> f64 {
    let step = |k: i64| f64::from_bits(((k + 1023) as u64) << 52);
    while k > 1000 {
        x *= step(1000);
        k -= 1000;
    }
    while k < -1000 {
        x *= step(-1000);
        k += 1000;
    }
    x * step(k)
}

impl PartialEq for R {
    fn eq(&self, o: &R) -> bool {
        self.0 == o.0
    }
}
impl PartialOrd for R {
    fn partial_cmp(&self, o: &R) -> Option<Ordering> {
        self.0.partial_cmp(&o.0)
    }
}

impl From<f64> for R {
    fn from(x: f64) -> R {
        R::from_f64(x)
    }
}

macro_rules! binop {
    ($tr:ident, $m:ident) => {
        impl $tr<&R> for &R {
            type Output = R;
            fn $m(self, o: &R) -> R {
                R::wrap(self.0.$m(&o.0, PREC, RM))
            }
        }
        impl $tr<R> for R {
            type Output = R;
            fn $m(self, o: R) -> R {
                (&self).$m(&o)
            }
        }
        impl $tr<&R> for R {
            type Output = R;
            fn $m(self, o: &R) -> R {
                (&self).$m(o)
            }
        }
        impl $tr<R> for &R {
            type Output = R;
            fn $m(self, o: R) -> R {
                self.$m(&o)
            }
        }
        impl $tr<f64> for &R {
            type Output = R;
            fn $m(self, o: f64) -> R {
                self.$m(&R::from_f64(o))
            }
        }
        impl $tr<f64> for R {
            type Output = R;
            fn $m(self, o: f64) -> R {
                (&self).$m(&R::from_f64(o))
            }
        }
    };
}
binop!(Add, add);
binop!(Sub, sub);
binop!(Mul, mul);
binop!(Div, div);

impl Neg for R {
    type Output = R;
    fn neg(self) -> R {
        R(-self.0)
    }
}
impl Neg for &R {
    type Output = R;
    fn neg(self) -> R {
        R(-&self.0)
    }
}

/// A 3-vector of [`R`].
#[derive(Clone, Debug, PartialEq)]
pub struct V3(pub [R; 3]);

impl V3 {
    /// The zero vector.
    pub fn zero() -> V3 {
        V3([R::zero(), R::zero(), R::zero()])
    }
    /// The exact value of a double vector.
    pub fn from_f64(v: [f64; 3]) -> V3 {
        V3(v.map(R::from_f64))
    }
    /// Coordinate axis `i` (0, 1, 2).
    pub fn axis(i: usize) -> V3 {
        let mut v = [0.0; 3];
        v[i] = 1.0;
        V3::from_f64(v)
    }
    /// Rounded to doubles.
    pub fn to_f64(&self) -> [f64; 3] {
        [self.0[0].to_f64(), self.0[1].to_f64(), self.0[2].to_f64()]
    }
    pub fn x(&self) -> &R {
        &self.0[0]
    }
    pub fn y(&self) -> &R {
        &self.0[1]
    }
    pub fn z(&self) -> &R {
        &self.0[2]
    }
    pub fn dot(&self, o: &V3) -> R {
        &self.0[0] * &o.0[0] + &self.0[1] * &o.0[1] + &self.0[2] * &o.0[2]
    }
    pub fn cross(&self, o: &V3) -> V3 {
        let [a, b, c] = &self.0;
        let [d, e, f] = &o.0;
        V3([b * f - c * e, c * d - a * f, a * e - b * d])
    }
    pub fn norm2(&self) -> R {
        self.dot(self)
    }
    pub fn norm(&self) -> R {
        self.norm2().sqrt()
    }
    /// `self / |self|` (panics for zero).
    pub fn normalized(&self) -> V3 {
        let n = self.norm();
        assert!(!n.is_zero(), "normalising a zero reference vector");
        self.scale(&(R::one() / n))
    }
    pub fn scale(&self, s: &R) -> V3 {
        V3([&self.0[0] * s, &self.0[1] * s, &self.0[2] * s])
    }
    pub fn add(&self, o: &V3) -> V3 {
        V3([
            &self.0[0] + &o.0[0],
            &self.0[1] + &o.0[1],
            &self.0[2] + &o.0[2],
        ])
    }
    pub fn sub(&self, o: &V3) -> V3 {
        V3([
            &self.0[0] - &o.0[0],
            &self.0[1] - &o.0[1],
            &self.0[2] - &o.0[2],
        ])
    }
    pub fn neg(&self) -> V3 {
        V3([-&self.0[0], -&self.0[1], -&self.0[2]])
    }
    pub fn is_zero(&self) -> bool {
        self.0.iter().all(R::is_zero)
    }
    pub fn max_abs(&self) -> R {
        self.0[0].abs().max(self.0[1].abs()).max(self.0[2].abs())
    }
}

/// A 3x3 matrix of [`R`], `r[i][j]` = row i, column j.
#[derive(Clone, Debug, PartialEq)]
pub struct M3(pub [[R; 3]; 3]);

impl M3 {
    pub fn identity() -> M3 {
        M3::from_fn(|i, j| R::int(i32::from(i == j)))
    }
    pub fn from_fn(f: impl Fn(usize, usize) -> R) -> M3 {
        M3([0, 1, 2].map(|i| [0, 1, 2].map(|j| f(i, j))))
    }
    /// The exact value of a double matrix given by rows.
    pub fn from_rows_f64(r: [[f64; 3]; 3]) -> M3 {
        M3::from_fn(|i, j| R::from_f64(r[i][j]))
    }
    /// Rounded to doubles, by rows.
    pub fn to_rows_f64(&self) -> [[f64; 3]; 3] {
        [0, 1, 2].map(|i| [0, 1, 2].map(|j| self.0[i][j].to_f64()))
    }
    pub fn get(&self, i: usize, j: usize) -> &R {
        &self.0[i][j]
    }
    pub fn col(&self, j: usize) -> V3 {
        V3([
            self.0[0][j].clone(),
            self.0[1][j].clone(),
            self.0[2][j].clone(),
        ])
    }
    pub fn transpose(&self) -> M3 {
        M3::from_fn(|i, j| self.0[j][i].clone())
    }
    pub fn mul(&self, o: &M3) -> M3 {
        M3::from_fn(|i, j| {
            &self.0[i][0] * &o.0[0][j] + &self.0[i][1] * &o.0[1][j] + &self.0[i][2] * &o.0[2][j]
        })
    }
    pub fn mul_vec(&self, v: &V3) -> V3 {
        V3([0, 1, 2]
            .map(|i| &self.0[i][0] * &v.0[0] + &self.0[i][1] * &v.0[1] + &self.0[i][2] * &v.0[2]))
    }
    pub fn add(&self, o: &M3) -> M3 {
        M3::from_fn(|i, j| &self.0[i][j] + &o.0[i][j])
    }
    pub fn sub(&self, o: &M3) -> M3 {
        M3::from_fn(|i, j| &self.0[i][j] - &o.0[i][j])
    }
    pub fn scale(&self, s: &R) -> M3 {
        M3::from_fn(|i, j| &self.0[i][j] * s)
    }
    pub fn det(&self) -> R {
        self.col(0).dot(&self.col(1).cross(&self.col(2)))
    }
    /// `det(M) M^-T`: the columns are `c1 x c2`, `c2 x c0`, `c0 x c1`.
    pub fn cofactor(&self) -> M3 {
        let (a, b, c) = (self.col(0), self.col(1), self.col(2));
        let cols = [b.cross(&c), c.cross(&a), a.cross(&b)];
        M3::from_fn(|i, j| cols[j].0[i].clone())
    }
    pub fn frobenius2(&self) -> R {
        self.0.iter().flatten().fold(R::zero(), |s, x| s + x.sq())
    }
    pub fn max_abs(&self) -> R {
        self.0
            .iter()
            .flatten()
            .fold(R::zero(), |m, x| m.max(x.abs()))
    }
    /// The cross-product matrix of `v`.
    pub fn hat(v: &V3) -> M3 {
        let [x, y, z] = &v.0;
        let o = R::zero();
        M3([
            [o.clone(), -z, y.clone()],
            [z.clone(), o.clone(), -x],
            [-y, x.clone(), o],
        ])
    }

    /// The orthogonal polar factor (the nearest rotation in the Frobenius norm) of a matrix with
    /// positive determinant: Newton's iteration `X <- (g X + X^-T / g) / 2` with Higham's
    /// scaling `g = (|X^-1|_F / |X|_F)^(1/2)` (Higham 1986), run to working precision.
    pub fn polar(&self) -> M3 {
        let s = self.max_abs();
        assert!(!s.is_zero(), "polar factor of the zero matrix");
        let mut x = self.scale(&(R::one() / s));
        assert!(x.det().is_positive(), "polar reference needs det > 0");
        let tol = R::from_f64(2f64.powi(-(PREC as i32) + 16));
        let mut scaled = true;
        for _ in 0..200 {
            let det = x.det();
            let inv_t = x.cofactor().scale(&(R::one() / det));
            let g = if scaled {
                (inv_t.frobenius2() / x.frobenius2()).sqrt().sqrt()
            } else {
                R::one()
            };
            let next = x
                .scale(&g)
                .add(&inv_t.scale(&(R::one() / &g)))
                .scale(&R::from_f64(0.5));
            let step = next.sub(&x).max_abs();
            x = next;
            // Scaling only pays far from convergence; then plain Newton is quadratic.
            scaled = step > R::from_f64(1e-3);
            if step < tol {
                return x;
            }
        }
        panic!("polar reference did not converge");
    }
}

/// A quaternion `w + x i + y j + z k` of [`R`] (Hamilton).
#[derive(Clone, Debug, PartialEq)]
pub struct Q {
    pub w: R,
    pub v: V3,
}

impl Q {
    pub fn identity() -> Q {
        Q {
            w: R::one(),
            v: V3::zero(),
        }
    }
    pub fn new(w: R, v: V3) -> Q {
        Q { w, v }
    }
    /// The exact value of `[w, x, y, z]` (not normalised).
    pub fn from_wxyz_f64(q: [f64; 4]) -> Q {
        Q {
            w: R::from_f64(q[0]),
            v: V3::from_f64([q[1], q[2], q[3]]),
        }
    }
    /// `[w, x, y, z]` rounded to doubles.
    pub fn to_wxyz_f64(&self) -> [f64; 4] {
        let [x, y, z] = self.v.to_f64();
        [self.w.to_f64(), x, y, z]
    }
    /// `[w, x, y, z]` as references.
    pub fn wxyz(&self) -> [&R; 4] {
        [&self.w, &self.v.0[0], &self.v.0[1], &self.v.0[2]]
    }
    pub fn norm2(&self) -> R {
        self.w.sq() + self.v.norm2()
    }
    /// `self / |self|`: the rotation a stored (not exactly unit) quaternion stands for.
    pub fn normalized(&self) -> Q {
        let k = R::one() / self.norm2().sqrt();
        Q {
            w: &self.w * &k,
            v: self.v.scale(&k),
        }
    }
    pub fn conj(&self) -> Q {
        Q {
            w: self.w.clone(),
            v: self.v.neg(),
        }
    }
    pub fn neg(&self) -> Q {
        Q {
            w: -&self.w,
            v: self.v.neg(),
        }
    }
    pub fn dot(&self, o: &Q) -> R {
        &self.w * &o.w + self.v.dot(&o.v)
    }
    /// The Hamilton product `self * o` (apply `o` first).
    pub fn mul(&self, o: &Q) -> Q {
        let w = &self.w * &o.w - self.v.dot(&o.v);
        let v =
            o.v.scale(&self.w)
                .add(&self.v.scale(&o.w))
                .add(&self.v.cross(&o.v));
        Q { w, v }
    }
    /// The library's canonical sign: `w > 0`, or `w = 0` and the first non-zero of `x, y, z`
    /// positive.
    pub fn canonical(&self) -> Q {
        let first = self.wxyz().into_iter().find(|c| !c.is_zero());
        match first {
            Some(c) if c.is_negative() => self.neg(),
            _ => self.clone(),
        }
    }
    /// The rotation by `angle` about `axis` (normalised here).
    pub fn from_axis_angle(axis: &V3, angle: &R) -> Q {
        let h = angle * 0.5;
        Q {
            w: h.cos(),
            v: axis.normalized().scale(&h.sin()),
        }
    }
    /// The rotation by `angle` about coordinate axis `i`.
    pub fn about(i: usize, angle: &R) -> Q {
        Q::from_axis_angle(&V3::axis(i), angle)
    }
    /// The exponential map of a rotation vector.
    pub fn from_rotation_vector(v: &V3) -> Q {
        let t = v.norm();
        if t.is_zero() {
            return Q::identity();
        }
        let h = &t * 0.5;
        Q {
            w: h.cos(),
            v: v.scale(&(h.sin() / t)),
        }
    }
    /// The rotation of modified Rodrigues parameters: `((1 - |p|^2), 2 p) / (1 + |p|^2)`.
    pub fn from_mrp(p: &V3) -> Q {
        let n2 = p.norm2();
        let d = R::one() / (R::one() + &n2);
        Q {
            w: (R::one() - n2) * &d,
            v: p.scale(&(d * 2.0)),
        }
    }
    /// The quaternion of an orthogonal matrix (Shepperd's branches, normalised).
    pub fn from_matrix(m: &M3) -> Q {
        let g = |i: usize, j: usize| m.get(i, j);
        let tr = g(0, 0) + g(1, 1) + g(2, 2);
        let diag = [g(0, 0).clone(), g(1, 1).clone(), g(2, 2).clone()];
        let big = diag.iter().cloned().fold(tr.clone(), R::max);
        let one = R::one();
        let (w, x, y, z);
        if big == tr {
            let s = (&one + &tr).sqrt() * 0.5;
            let k = R::one() / (&s * 4.0);
            w = s;
            x = (g(2, 1) - g(1, 2)) * &k;
            y = (g(0, 2) - g(2, 0)) * &k;
            z = (g(1, 0) - g(0, 1)) * &k;
        } else if big == diag[0] {
            let s = (&one + g(0, 0) - g(1, 1) - g(2, 2)).sqrt() * 0.5;
            let k = R::one() / (&s * 4.0);
            x = s;
            w = (g(2, 1) - g(1, 2)) * &k;
            y = (g(0, 1) + g(1, 0)) * &k;
            z = (g(0, 2) + g(2, 0)) * &k;
        } else if big == diag[1] {
            let s = (&one - g(0, 0) + g(1, 1) - g(2, 2)).sqrt() * 0.5;
            let k = R::one() / (&s * 4.0);
            y = s;
            w = (g(0, 2) - g(2, 0)) * &k;
            x = (g(0, 1) + g(1, 0)) * &k;
            z = (g(1, 2) + g(2, 1)) * &k;
        } else {
            let s = (&one - g(0, 0) - g(1, 1) + g(2, 2)).sqrt() * 0.5;
            let k = R::one() / (&s * 4.0);
            z = s;
            w = (g(1, 0) - g(0, 1)) * &k;
            x = (g(0, 2) + g(2, 0)) * &k;
            y = (g(1, 2) + g(2, 1)) * &k;
        }
        Q {
            w,
            v: V3([x, y, z]),
        }
        .normalized()
    }
    /// The rotation of the nearest rotation (polar factor) to a matrix as given.
    pub fn from_matrix_nearest(m: &M3) -> Q {
        Q::from_matrix(&m.polar())
    }
    /// The rotation matrix of a unit quaternion.
    pub fn to_matrix(&self) -> M3 {
        let [w, x, y, z] = self.wxyz();
        let two = |a: R| a * 2.0;
        M3([
            [
                R::one() - two(y.sq() + z.sq()),
                two(x * y - w * z),
                two(x * z + w * y),
            ],
            [
                two(x * y + w * z),
                R::one() - two(x.sq() + z.sq()),
                two(y * z - w * x),
            ],
            [
                two(x * z - w * y),
                two(y * z + w * x),
                R::one() - two(x.sq() + y.sq()),
            ],
        ])
    }
    /// Rotates a point by a unit quaternion: `p + 2 w (v x p) + 2 v x (v x p)`.
    pub fn rotate(&self, p: &V3) -> V3 {
        let t = self.v.cross(p).scale(&R::from_f64(2.0));
        p.add(&t.scale(&self.w)).add(&self.v.cross(&t))
    }
    /// The rotation angle in `[0, pi]`: `2 atan2(|v|, |w|)` (any norm).
    pub fn angle(&self) -> R {
        self.v.norm().atan2(&self.w.abs()) * 2.0
    }
    /// The angle of the rotation taking `self` to `o` (both normalised here), computed
    /// independently of the library's `4 atan2(|q1 - q2|, |q1 + q2|)`: the angle of `o self*`.
    pub fn angle_between(&self, o: &Q) -> R {
        o.normalized().mul(&self.normalized().conj()).angle()
    }
    /// `(axis, angle)` of a unit quaternion taken with its canonical sign: angle in `[0, pi]`,
    /// `None` for the identity.
    pub fn axis_angle(&self) -> (Option<V3>, R) {
        let q = self.canonical();
        let n = q.v.norm();
        if n.is_zero() {
            return (None, R::zero());
        }
        (Some(q.v.scale(&(R::one() / &n))), n.atan2(&q.w) * 2.0)
    }
    /// The rotation vector (logarithm) of a unit quaternion with its canonical sign, `|v| <= pi`.
    pub fn log(&self) -> V3 {
        match self.axis_angle() {
            (Some(n), t) => n.scale(&t),
            (None, _) => V3::zero(),
        }
    }
    /// The rotation vector of the other sign, `-(2 pi - t) n`: the same rotation, `|v| >= pi`.
    pub fn log_other_sign(&self) -> V3 {
        match self.axis_angle() {
            (Some(n), t) => n.scale(&(t - R::pi() * 2.0)),
            (None, _) => V3::zero(),
        }
    }
    /// The MRPs `v / (1 + w)` of a unit quaternion with its canonical sign (`|p| <= 1`).
    pub fn mrp(&self) -> V3 {
        let q = self.canonical();
        q.v.scale(&(R::one() / (R::one() + &q.w)))
    }
}

/// Rodrigues's formula, independently of quaternions:
/// `x cos t + (n x x) sin t + n (n . x) (1 - cos t)`, `n` normalised here.
pub fn rodrigues(axis: &V3, angle: &R, x: &V3) -> V3 {
    let n = axis.normalized();
    let (s, c) = (angle.sin(), angle.cos());
    let par = n.scale(&(n.dot(x) * (R::one() - &c)));
    x.scale(&c).add(&n.cross(x).scale(&s)).add(&par)
}

/// Rodrigues's formula in matrix form, `I + sin t N + (1 - cos t) N^2`, `n` normalised here.
pub fn axis_angle_matrix(axis: &V3, angle: &R) -> M3 {
    let n = M3::hat(&axis.normalized());
    let (s, c) = (angle.sin(), angle.cos());
    M3::identity()
        .add(&n.scale(&s))
        .add(&n.mul(&n).scale(&(R::one() - c)))
}

// ---- error measures (docs/CONVENTIONS.md), in units of `eps`; a non-finite output is infinitely wrong ----

/// `|a|` as a double (for error values, where the last bit does not matter).
fn f(x: &R) -> f64 {
    x.to_f64()
}

/// Quaternion outputs: the smaller over the sign of the largest component error.
pub fn quat_err(out: [f64; 4], r: &Q, eps: f64) -> f64 {
    if !out.iter().all(|x| x.is_finite()) {
        return f64::INFINITY;
    }
    let r = r.wxyz();
    let one_sign = |s: f64| {
        (0..4)
            .map(|i| f(&(R::from_f64(out[i] * s) - r[i]).abs()))
            .fold(0.0, f64::max)
    };
    one_sign(1.0).min(one_sign(-1.0)) / eps
}

/// Matrix outputs: the largest element error.
pub fn mat_err(out: [[f64; 3]; 3], r: &M3, eps: f64) -> f64 {
    if !out.iter().flatten().all(|x| x.is_finite()) {
        return f64::INFINITY;
    }
    let mut m = 0.0f64;
    for (row, r_row) in out.iter().zip(&r.0) {
        for (x, rx) in row.iter().zip(r_row) {
            m = m.max(f(&(R::from_f64(*x) - rx).abs()));
        }
    }
    m / eps
}

/// `|out - r|`, the absolute error of a vector (for unit vectors: axes).
pub fn vec_abs_err(out: [f64; 3], r: &V3, eps: f64) -> f64 {
    if !out.iter().all(|x| x.is_finite()) {
        return f64::INFINITY;
    }
    f(&V3::from_f64(out).sub(r).norm()) / eps
}

/// Points: `|x' - x'_ref| / |x|`.
pub fn point_err(out: [f64; 3], r: &V3, x: &V3, eps: f64) -> f64 {
    if !out.iter().all(|x| x.is_finite()) {
        return f64::INFINITY;
    }
    f(&(V3::from_f64(out).sub(r).norm() / x.norm())) / eps
}

/// Rotation vectors, logs, MRPs: `|v - v_ref| / |v_ref|` (0 when both are zero, infinite when
/// only the reference is).
pub fn rel_err(out: [f64; 3], r: &V3, eps: f64) -> f64 {
    if !out.iter().all(|x| x.is_finite()) {
        return f64::INFINITY;
    }
    let d = V3::from_f64(out).sub(r).norm();
    if r.is_zero() {
        return if d.is_zero() { 0.0 } else { f64::INFINITY };
    }
    f(&(d / r.norm())) / eps
}

/// Angles and scalars: the absolute error.
pub fn abs_err(out: f64, r: &R, eps: f64) -> f64 {
    if !out.is_finite() {
        return f64::INFINITY;
    }
    f(&(R::from_f64(out) - r).abs()) / eps
}

/// Scalars: the relative error `|a - r| / |r|`.
pub fn scalar_rel_err(out: f64, r: &R, eps: f64) -> f64 {
    if !out.is_finite() {
        return f64::INFINITY;
    }
    let d = (R::from_f64(out) - r).abs();
    if r.is_zero() {
        return if d.is_zero() { 0.0 } else { f64::INFINITY };
    }
    f(&(d / r.abs())) / eps
}

/// Newton's iteration on Wahba's loss at full precision from the attitude profile matrix
/// `bm` (the weighted sum of outer products, in the caller's convention), from `start`: the
/// optimum and the Hessian's condition number, or `None` if it has not converged within
/// `max_iter` steps. The reference of the align, register and SE(3) accuracy tests.
pub fn wahba_newton(bm: &M3, start: Q, max_iter: usize) -> Option<(Q, f64)> {
    let mut q = start;
    let tol = R::from_f64(2f64.powi(-120));
    for _ in 0..max_iter {
        let s = bm.mul(&q.to_matrix().transpose());
        let g = V3([
            s.get(2, 1) - s.get(1, 2),
            s.get(0, 2) - s.get(2, 0),
            s.get(1, 0) - s.get(0, 1),
        ]);
        let tr = s.get(0, 0) + s.get(1, 1) + s.get(2, 2);
        let h = M3::from_fn(|r, c| {
            let sym = (s.get(r, c) + s.get(c, r)) * 0.5;
            if r == c { &tr - &sym } else { -sym }
        });
        let det = h.det();
        assert!(det.is_positive(), "reference Hessian not positive definite");
        let inv = h.cofactor().transpose().scale(&(R::one() / &det));
        let d = inv.mul_vec(&g);
        q = Q::from_rotation_vector(&d).mul(&q).normalized();
        if d.norm() < tol {
            return Some((q, (h.frobenius2() * inv.frobenius2()).sqrt().to_f64()));
        }
    }
    None
}
