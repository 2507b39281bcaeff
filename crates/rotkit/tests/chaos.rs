//! Chaos test: random f64 bit patterns (ordinary, subnormal, huge, NaN, infinite, zeros, near
//! multiples of pi/2) through every public constructor, conversion and use of the library.
//!
//! For every case: no panic; finite input gives a finite, valid value (unit quaternions unit to
//! 4 eps, matrices orthonormal to 14 eps (28 for a product) with determinant +1, angles in their documented ranges)
//! or an `Err` whose kind is true of the input (a constructor refuses exactly the non-finite or
//! zero inputs it documents); every `Ok` round trip between representations is within 10 eps
//! (the 4 eps bar each way, plus the unit-norm rounding of the input).
//!
//! Each case has its own seed (the case number mixed with `CHAOS_SEED`), so a failure names the
//! case and `CHAOS_CASE=n` reruns exactly that one. Counts:
//!
//! ```text
//! cargo test -p rotkit --all-features --test chaos                 # 10^5 cases (default)
//! CHAOS_CASES=100000000 cargo test -p rotkit --all-features --release --test chaos -- --nocapture
//! CHAOS_STRICT=1 ...    # also fail on the known defects listed in KNOWN_BAD
//! ```

use rotkit::planar::calculus as pcalc;
use rotkit::planar::mean as pmean;
use rotkit::uses::{align, average, calculus, motion, nearest, sample, smooth};
use rotkit::{
    AngularVelocity, AxisAngle, DavenportAxes, Displacement2, Displacement3, Error, EulerAngles,
    EulerConvention, Frame, LieGroup, Matrix3, Mrp, Pole, Real, Rotation2, RotationMatrix,
    RotationVector, Screw, Twist2, Twist3, UnitQuaternion, UnitVector3, Vector2, Vector3,
    VelocityFrame,
};
use std::collections::BTreeMap;
use std::f64::consts::FRAC_PI_2;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Functions with a known defect in code this test does not own (issue 10), by name: their
/// checks are counted and reported but do not fail the test unless `CHAOS_STRICT=1`. Remove an
/// entry once its fix is merged. Every other function is checked strictly.
// Empty: the strict 10^7 run passes (the rotation spline's acceleration at keyframes 2.4e-272
// apart, case 8307189, and the rigid curves beyond their keyframes were the last entries).
const KNOWN_BAD: &[&str] = &[];

// ---------------------------------------------------------------------------------------------
// Inputs

// f64::next_up / next_down (stable only from Rust 1.86, above the crate's MSRV), for finite x.
fn next_up(x: f64) -> f64 {
    if x == 0.0 {
        return 5e-324;
    }
    let b = x.to_bits();
    f64::from_bits(if x > 0.0 { b + 1 } else { b - 1 })
}
fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

/// splitmix64 (Steele, Lea, Flood 2014).
struct Gen(u64);

impl Gen {
    fn u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.u64() % n
    }
    fn unit(&mut self) -> f64 {
        (self.u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    fn sign(&mut self) -> f64 {
        if self.u64() & 1 == 0 { 1.0 } else { -1.0 }
    }
    fn bool(&mut self) -> bool {
        self.u64() & 1 == 0
    }

    /// One number from a mix of hostile classes.
    fn num(&mut self) -> f64 {
        const SPECIAL: [f64; 14] = [
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            -f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            -5e-324,
            1.0,
            -1.0,
            f64::EPSILON,
            0.5,
        ];
        match self.below(12) {
            // Any bit pattern at all.
            0 => f64::from_bits(self.u64()),
            // Subnormal.
            1 => f64::from_bits(self.u64() & ((1 << 52) - 1)) * self.sign(),
            // Huge: the top 50 binades.
            2 => f64::from_bits(((1997 + self.below(50)) << 52) | (self.u64() >> 12)) * self.sign(),
            3 => SPECIAL[self.below(SPECIAL.len() as u64) as usize],
            // Near a multiple of pi/2: a few ulps off, or a tiny offset.
            4 => {
                let k = self.below(17) as f64 - 8.0;
                let x = k * FRAC_PI_2;
                match self.below(3) {
                    0 => x,
                    1 => {
                        let mut y = x;
                        for _ in 0..self.below(4) {
                            y = if self.bool() {
                                next_up(y)
                            } else {
                                next_down(y)
                            };
                        }
                        y
                    }
                    _ => x + self.sign() * 10f64.powf(-self.range(8.0, 17.0)),
                }
            }
            // Tiny, any binade down to the subnormals.
            5 => self.sign() * 10f64.powf(-self.range(5.0, 320.0)),
            // Large but not near the limit.
            6 => self.sign() * 10f64.powf(self.range(3.0, 300.0)),
            7 => self.below(7) as f64 - 3.0,
            _ => self.range(-4.0, 4.0),
        }
    }
    /// A finite number from the mix.
    fn finite(&mut self) -> f64 {
        loop {
            let x = self.num();
            if x.is_finite() {
                return x;
            }
        }
    }
    /// Mostly ordinary, sometimes hostile: for inputs that must be sensible for the interesting
    /// paths to run (keyframe rotations, weights).
    fn mostly(&mut self) -> f64 {
        if self.below(4) == 0 {
            self.num()
        } else {
            self.range(-2.0, 2.0)
        }
    }
    fn vec3(&mut self) -> Vector3 {
        Vector3::new(self.num(), self.num(), self.num())
    }
    /// A quaternion's four numbers: chaos, or a unit quaternion with some entries zeroed, made
    /// subnormal or nudged, so that the nearly-valid inputs are common.
    fn quat4(&mut self) -> [f64; 4] {
        if self.below(3) == 0 {
            return [self.num(), self.num(), self.num(), self.num()];
        }
        let mut q = [0.0; 4];
        for c in &mut q {
            *c = self.range(-1.0, 1.0);
        }
        for c in &mut q {
            match self.below(8) {
                0 => *c = 0.0,
                1 => *c *= 1e-310,
                2 => *c *= 10f64.powf(-self.range(5.0, 300.0)),
                _ => {}
            }
        }
        if self.below(4) == 0 {
            let i = self.below(4) as usize;
            q[i] = self.num();
        }
        q
    }
    /// A unit quaternion (of the quat4 mix, normalised), or the identity when that fails.
    fn quat<T: Real>(&mut self) -> UnitQuaternion<T> {
        let q = self.quat4().map(T::from_f64);
        UnitQuaternion::from_wxyz(q).unwrap_or(UnitQuaternion::identity())
    }
    /// Strictly increasing finite times: random spacings, sometimes hostile.
    fn times(&mut self, n: usize) -> Vec<f64> {
        let mut t = Vec::with_capacity(n);
        let mut x = match self.below(4) {
            0 => -self.finite().abs(),
            1 => self.finite(),
            _ => 0.0,
        };
        for _ in 0..n {
            t.push(x);
            let step = match self.below(6) {
                0 => self.finite().abs(),
                1 => 5e-324,
                2 => 10f64.powf(self.range(-300.0, 300.0)),
                _ => self.range(0.01, 1.0),
            };
            let next = x + step;
            x = if next > x && next.is_finite() {
                next
            } else if next_up(x).is_finite() {
                next_up(x)
            } else {
                x
            };
        }
        // Rarely, leave them unsorted or with a non-finite entry (must be an error).
        if n > 1 && self.below(20) == 0 {
            let i = self.below(n as u64) as usize;
            t[i] = self.num();
        }
        t
    }
}

// ---------------------------------------------------------------------------------------------
// Checks

/// Per-thread bookkeeping: counts, and each failing function's failure count and first failure.
#[derive(Default)]
struct Ctx {
    case: u64,
    checks: u64,
    ok: u64,
    err: u64,
    failures: BTreeMap<&'static str, (u64, String)>,
}

impl Ctx {
    fn fail(&mut self, func: &'static str, msg: String) {
        let e = self.failures.entry(func).or_insert((0, String::new()));
        if e.0 == 0 {
            e.1 = format!("{msg} (rerun with CHAOS_CASE={})", self.case);
        }
        e.0 += 1;
    }
    fn check(&mut self, func: &'static str, ok: bool, msg: impl FnOnce() -> String) {
        self.checks += 1;
        if !ok {
            let m = msg();
            self.fail(func, m);
        }
    }
    fn result<T>(&mut self, r: &Result<T, Error>) {
        if r.is_ok() {
            self.ok += 1;
        } else {
            self.err += 1;
        }
    }
}

fn eps<T: Real>() -> f64 {
    T::EPSILON.to_f64()
}

fn finite3<T: Real>(v: Vector3<T>) -> bool {
    v.is_finite()
}

/// `|q| - 1` in f64.
fn unit_defect<T: Real>(q: UnitQuaternion<T>) -> f64 {
    let c = q.to_wxyz().map(|x| x.to_f64());
    if !c.iter().all(|x| x.is_finite()) {
        return f64::INFINITY;
    }
    (c.iter().map(|x| x * x).sum::<f64>().sqrt() - 1.0).abs()
}

fn check_unit<T: Real>(
    c: &mut Ctx,
    func: &'static str,
    q: UnitQuaternion<T>,
    input: &dyn Fn() -> String,
) {
    let d = unit_defect(q);
    c.check(func, d <= 4.0 * eps::<T>(), || {
        format!(
            "not a unit quaternion ({:?}, | |q| - 1 | = {d:e}) from {}",
            q.to_wxyz(),
            input()
        )
    });
}

/// The largest entry of `|R^T R - I|`, and the determinant, in f64.
fn orthonormal_defect<T: Real>(m: [[T; 3]; 3]) -> (f64, f64) {
    let m = m.map(|r| r.map(|x| x.to_f64()));
    let mut worst = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            let d: f64 = (0..3).map(|k| m[k][i] * m[k][j]).sum();
            let e = if i == j { d - 1.0 } else { d };
            worst = worst.max(if e.is_nan() { f64::INFINITY } else { e.abs() });
        }
    }
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    (worst, det)
}

/// Orthonormal to `k` eps: entries within 4 eps (the bar) of a rotation give `|R^T R - I|` up
/// to `2 sqrt(3) 4 = 13.9` eps (each entry of `R^T E + E^T R` is at most twice a column of the
/// error `E`); 14 for one conversion, 28 for a product of two.
fn check_rotation_matrix<T: Real>(
    c: &mut Ctx,
    func: &'static str,
    r: &RotationMatrix<T>,
    input: &dyn Fn() -> String,
) {
    check_rotation_matrix_k(c, func, r, 14.0, input);
}

fn check_rotation_matrix_k<T: Real>(
    c: &mut Ctx,
    func: &'static str,
    r: &RotationMatrix<T>,
    k: f64,
    input: &dyn Fn() -> String,
) {
    let (d, det) = orthonormal_defect(r.to_rows());
    c.check(func, d <= k * eps::<T>() && det > 0.0, || {
        format!(
            "not a rotation matrix (|R^T R - I| = {d:e}, det {det}) {:?} from {}",
            r.to_rows(),
            input()
        )
    });
}

/// The angle between two rotations, from their normalised relative quaternion (in f64).
fn dist<T: Real>(a: UnitQuaternion<T>, b: UnitQuaternion<T>) -> f64 {
    let p = a.to_wxyz().map(|x| x.to_f64());
    let q = b.to_wxyz().map(|x| x.to_f64());
    // conj(p) q
    let w = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
    let x = p[0] * q[1] - p[1] * q[0] - p[2] * q[3] + p[3] * q[2];
    let y = p[0] * q[2] + p[1] * q[3] - p[2] * q[0] - p[3] * q[1];
    let z = p[0] * q[3] - p[1] * q[2] + p[2] * q[1] - p[3] * q[0];
    let v = (x * x + y * y + z * z).sqrt();
    let a = 2.0 * v.atan2(w.abs());
    if a.is_nan() { f64::INFINITY } else { a }
}

fn check_round_trip<T: Real>(
    c: &mut Ctx,
    func: &'static str,
    a: UnitQuaternion<T>,
    b: UnitQuaternion<T>,
    input: &dyn Fn() -> String,
) {
    let d = dist(a, b);
    c.check(func, d <= 10.0 * eps::<T>(), || {
        format!(
            "round trip off by {:.2} eps ({d:e} rad): {:?} -> {:?}, from {}",
            d / eps::<T>(),
            a.to_wxyz(),
            b.to_wxyz(),
            input()
        )
    });
}

fn in_pi<T: Real>(a: T) -> bool {
    let a = a.to_f64();
    // -PI (the double) is above -pi, so it is inside (-pi, pi].
    a >= -T::PI.to_f64() && a <= T::PI.to_f64()
}

// ---------------------------------------------------------------------------------------------
// Families: one use of the library each, fed from the generator.

/// Quaternion constructors and every conversion out of and back to the quaternion.
fn quaternions<T: Real>(g: &mut Gen, c: &mut Ctx) {
    let raw = g.quat4();
    let q4 = raw.map(T::from_f64);
    let input = || format!("wxyz {q4:?}");
    let r = UnitQuaternion::from_wxyz(q4);
    c.result(&r);
    let finite = q4.iter().all(|x| x.is_finite());
    let zero = q4.iter().all(|x| *x == T::ZERO);
    match &r {
        Ok(_) => c.check("UnitQuaternion::from_wxyz", finite && !zero, || {
            format!("Ok for {}", input())
        }),
        Err(e) => c.check("UnitQuaternion::from_wxyz", !finite || zero, || {
            format!("{e} for {}", input())
        }),
    }
    let Ok(q) = r else { return };
    check_unit(c, "UnitQuaternion::from_wxyz", q, &input);
    let xyzw = UnitQuaternion::from_xyzw([q4[1], q4[2], q4[3], q4[0]]);
    c.check("UnitQuaternion::from_xyzw", xyzw == Ok(q), || {
        format!("{xyzw:?} vs {q:?}")
    });

    // Matrix and back.
    let m = q.to_rotation_matrix();
    check_rotation_matrix(c, "UnitQuaternion::to_rotation_matrix", &m, &input);
    check_round_trip(
        c,
        "UnitQuaternion::from_rotation_matrix",
        q,
        UnitQuaternion::from_rotation_matrix(m),
        &input,
    );
    let back = RotationMatrix::from_rows(m.to_rows());
    c.check("RotationMatrix::from_rows", back.is_ok(), || {
        format!("{back:?} for the matrix of {}", input())
    });
    // Axis-angle, rotation vector, MRP and back.
    let aa = AxisAngle::from_quaternion(q);
    c.check(
        "AxisAngle::from_quaternion",
        aa.angle() >= T::ZERO && aa.angle() <= T::PI && aa.angle().is_finite(),
        || format!("angle {} for {}", aa.angle(), input()),
    );
    check_round_trip(c, "AxisAngle::to_quaternion", q, aa.to_quaternion(), &input);
    check_rotation_matrix(
        c,
        "AxisAngle::to_rotation_matrix",
        &aa.to_rotation_matrix(),
        &input,
    );
    let rv = RotationVector::from_quaternion(q);
    c.check(
        "RotationVector::from_quaternion",
        rv.vector().norm().to_f64() <= T::PI.to_f64() * (1.0 + 2.0 * eps::<T>()),
        || format!("|v| = {} for {}", rv.vector().norm(), input()),
    );
    check_round_trip(
        c,
        "RotationVector::to_quaternion",
        q,
        rv.to_quaternion(),
        &input,
    );
    let p = Mrp::from_quaternion(q);
    c.check(
        "Mrp::from_quaternion",
        p.vector().norm().to_f64() <= 1.0 + 2.0 * eps::<T>(),
        || format!("|p| = {} for {}", p.vector().norm(), input()),
    );
    check_round_trip(c, "Mrp::to_quaternion", q, p.to_quaternion(), &input);
    if let Some(s) = p.shadow() {
        check_round_trip(c, "Mrp::shadow", q, s.to_quaternion(), &input);
    }
    // log / exp, canonical form, inverse, angle.
    let v = q.log();
    c.check(
        "UnitQuaternion::log",
        finite3(v) && v.norm().to_f64() <= T::PI.to_f64() * (1.0 + 2.0 * eps::<T>()),
        || format!("log {v:?} for {}", input()),
    );
    check_round_trip(c, "UnitQuaternion::exp", q, UnitQuaternion::exp(v), &input);
    let k = q.canonical();
    c.check(
        "UnitQuaternion::canonical",
        k.is_canonical()
            && k.to_wxyz().map(|x| x.to_f64().abs()) == q.to_wxyz().map(|x| x.to_f64().abs()),
        || format!("{:?} for {}", k.to_wxyz(), input()),
    );
    check_unit(c, "UnitQuaternion::inverse", q * q.inverse(), &input);
    c.check(
        "UnitQuaternion::inverse",
        dist(q * q.inverse(), UnitQuaternion::identity()) <= 4.0 * eps::<T>(),
        input,
    );
    let a = q.angle();
    c.check("UnitQuaternion::angle", a >= T::ZERO && a <= T::PI, || {
        format!("angle {a} for {}", input())
    });
    // Products and the action on a vector.
    let q2: UnitQuaternion<T> = g.quat();
    check_unit(c, "UnitQuaternion::mul", q * q2, &input);
    let at = q.angle_to(q2);
    c.check(
        "UnitQuaternion::angle_to",
        at >= T::ZERO && at <= T::PI,
        || format!("angle_to {at} for {} and {:?}", input(), q2.to_wxyz()),
    );
    let x = g.vec3().cast::<T>();
    if x.is_finite() && x.max_abs().to_f64() <= T::MAX.to_f64() / 4.0 {
        let y = q.rotate(x);
        let (nx, ny) = (x.cast::<f64>().norm(), y.cast::<f64>().norm());
        c.check(
            "UnitQuaternion::rotate",
            y.is_finite()
                && (ny - nx).abs()
                    <= 8.0 * eps::<T>() * nx + 16.0 * eps::<T>() * T::MIN_POSITIVE.to_f64(),
            || format!("{x:?} -> {y:?} by {}", input()),
        );
        let my = m.rotate(x);
        c.check("RotationMatrix::rotate", my.is_finite(), || {
            format!("{x:?} -> {my:?} by {}", input())
        });
    }
    let m2 = m * q2.to_rotation_matrix();
    check_rotation_matrix_k(c, "RotationMatrix::mul", &m2, 28.0, &input);
    check_rotation_matrix(
        c,
        "UnitQuaternion::adjoint",
        &RotationMatrix::from_matrix_unchecked(q.adjoint()),
        &input,
    );
    let bm = q.boxminus(q2);
    c.check("UnitQuaternion::boxminus", finite3(bm), input);
    check_round_trip(c, "UnitQuaternion::boxplus", q, q2.boxplus(bm), &input);
}

/// Euler angles: from quaternions and matrices in every convention (ranges and round trips),
/// from raw angles, and the angle rates.
fn euler<T: Real>(g: &mut Gen, c: &mut Ctx) {
    let conventions: Vec<EulerConvention> = EulerConvention::all().collect();
    let conv = conventions[g.below(conventions.len() as u64) as usize];
    let q: UnitQuaternion<T> = g.quat();
    let input = || format!("{conv} of {:?}", q.to_wxyz());
    let ranges = |e: &EulerAngles<T>| {
        let [a, b, cc] = e.angles();
        let mid = if conv.sequence.is_proper() {
            b >= T::ZERO && b <= T::PI
        } else {
            b.abs() <= T::PI * T::HALF
        };
        in_pi(a) && in_pi(cc) && mid
    };
    let e = EulerAngles::from_quaternion(q, conv);
    c.check("EulerAngles::from_quaternion", ranges(&e), || {
        format!("angles {:?} out of range for {}", e.angles(), input())
    });
    check_round_trip(
        c,
        "EulerAngles::from_quaternion",
        q,
        e.to_quaternion(),
        &input,
    );
    let m = q.to_rotation_matrix();
    let em = EulerAngles::from_rotation_matrix(m, conv);
    c.check("EulerAngles::from_rotation_matrix", ranges(&em), || {
        format!(
            "angles {:?} out of range for the matrix of {}",
            em.angles(),
            input()
        )
    });
    check_round_trip(
        c,
        "EulerAngles::from_rotation_matrix",
        q,
        em.to_quaternion(),
        &input,
    );
    let other = conventions[g.below(conventions.len() as u64) as usize];
    check_round_trip(
        c,
        "EulerAngles::to_convention",
        q,
        e.to_convention(other).to_quaternion(),
        &input,
    );

    // Raw angles.
    let angles = [g.num(), g.num(), g.num()].map(T::from_f64);
    let raw = || format!("{conv} angles {angles:?}");
    let r = EulerAngles::try_new(angles, conv);
    c.result(&r);
    let finite = angles.iter().all(|a| a.is_finite());
    c.check("EulerAngles::try_new", r.is_ok() == finite, || {
        format!("{r:?} for {}", raw())
    });
    let Ok(e) = r else { return };
    check_unit(c, "EulerAngles::to_quaternion", e.to_quaternion(), &raw);
    check_rotation_matrix(
        c,
        "EulerAngles::to_rotation_matrix",
        &e.to_rotation_matrix(),
        &raw,
    );
    let rates = [g.num(), g.num(), g.num()].map(T::from_f64);
    let frame = if g.bool() {
        VelocityFrame::Body
    } else {
        VelocityFrame::Space
    };
    if rates
        .iter()
        .all(|r| r.is_finite() && r.abs().to_f64() <= T::MAX.to_f64() / 4.0)
    {
        let w = e.angular_velocity(rates, frame);
        c.check("EulerAngles::angular_velocity", w.is_finite(), || {
            format!("{w:?} for rates {rates:?} at {}", raw())
        });
        if w.is_finite() {
            let back = e.rates_from_angular_velocity(w, frame);
            c.result(&back);
            match back {
                Ok(x) => c.check(
                    "EulerAngles::rates_from_angular_velocity",
                    x.iter().all(|r| r.is_finite()),
                    || format!("{x:?} at {}", raw()),
                ),
                Err(err) => c.check(
                    "EulerAngles::rates_from_angular_velocity",
                    matches!(err, Error::GimbalLock { .. } | Error::TooLarge { .. }),
                    || format!("{err} at {}", raw()),
                ),
            }
        }
    }
}

/// Matrices from raw numbers: checked, with a tolerance, and the nearest rotation.
fn matrices<T: Real>(g: &mut Gen, c: &mut Ctx) {
    // A rotation with some entries replaced, or chaos throughout.
    let base: UnitQuaternion<T> = g.quat();
    let mut rows = base
        .to_rotation_matrix()
        .to_rows()
        .map(|r| r.map(|x| x.to_f64()));
    let chaos = g.below(3) == 0;
    for r in &mut rows {
        for x in r.iter_mut() {
            if chaos || g.below(6) == 0 {
                *x = g.num();
            } else if g.below(6) == 0 {
                *x *= g.num();
            }
        }
    }
    let rows = rows.map(|r| r.map(T::from_f64));
    let input = || format!("rows {rows:?}");
    let finite = rows.iter().flatten().all(|x| x.is_finite());
    let r = RotationMatrix::from_rows(rows);
    c.result(&r);
    if let Ok(m) = &r {
        c.check("RotationMatrix::from_rows", finite, || {
            format!("Ok for {}", input())
        });
        let (d, det) = orthonormal_defect(m.to_rows());
        // The default tolerance is documented; a matrix it admits is orthonormal to it.
        c.check(
            "RotationMatrix::from_rows",
            d.is_finite() && det > 0.0,
            || format!("admitted |R^T R - I| = {d:e}, det {det}: {}", input()),
        );
        check_unit(
            c,
            "RotationMatrix::to_quaternion",
            m.to_quaternion(),
            &input,
        );
        let a = m.angle();
        c.check("RotationMatrix::angle", a >= T::ZERO && a <= T::PI, || {
            format!("{a} for {}", input())
        });
    }
    let tol = T::from_f64(g.num());
    let mm = Matrix3::from_rows(rows);
    let r = RotationMatrix::from_matrix(mm, tol);
    c.result(&r);
    if let Ok(m) = &r {
        // A NaN tolerance admits nothing; an infinite one admits any finite matrix, and what
        // is admitted is orthonormal to the tolerance.
        let (d, _) = orthonormal_defect(m.to_rows());
        c.check(
            "RotationMatrix::from_matrix",
            finite && tol >= T::ZERO && d <= 2.0 * tol.to_f64() + 8.0 * eps::<T>(),
            || format!("Ok with defect {d:e} with tolerance {tol} for {}", input()),
        );
    }
    let r = RotationMatrix::from_matrix_nearest(mm);
    c.result(&r);
    match &r {
        Ok(m) => {
            check_rotation_matrix(c, "RotationMatrix::from_matrix_nearest", m, &input);
            c.check("RotationMatrix::from_matrix_nearest", finite, || {
                format!("Ok for {}", input())
            });
        }
        Err(e) => c.check(
            "RotationMatrix::from_matrix_nearest",
            !finite
                || matches!(
                    e,
                    Error::Singular { .. }
                        | Error::Reflection { .. }
                        | Error::NotConverged { .. }
                        | Error::TooLarge { .. }
                ),
            || format!("{e} for {}", input()),
        ),
    }
    let r = nearest::nearest_rotation(mm);
    c.result(&r);
    if let Ok(m) = &r {
        check_rotation_matrix(c, "nearest_rotation", m, &input);
    }
}

/// Axis-angle, rotation vectors, MRPs and unit vectors from raw numbers.
fn vectors<T: Real>(g: &mut Gen, c: &mut Ctx) {
    let v = g.vec3().cast::<T>();
    let finite = v.is_finite();
    let zero = v == Vector3::ZERO;
    let input = || format!("{v:?}");
    let u = UnitVector3::from_vector(v);
    c.result(&u);
    c.check(
        "UnitVector3::from_vector",
        u.is_ok() == (finite && !zero),
        || format!("{u:?} for {}", input()),
    );
    if let Ok(u) = u {
        let n = u.into_inner().cast::<f64>().norm();
        c.check(
            "UnitVector3::from_vector",
            (n - 1.0).abs() <= 4.0 * eps::<T>(),
            || format!("|n| = {n} for {}", input()),
        );
        let angle = T::from_f64(g.num());
        let aa = AxisAngle::try_new(u, angle);
        c.result(&aa);
        c.check(
            "AxisAngle::try_new",
            aa.is_ok() == angle.is_finite(),
            || format!("{aa:?}"),
        );
        if let Ok(aa) = aa {
            let ai = || format!("axis {u:?} angle {angle}");
            let q = aa.to_quaternion();
            check_unit(c, "AxisAngle::to_quaternion", q, &ai);
            check_rotation_matrix(
                c,
                "AxisAngle::to_rotation_matrix",
                &aa.to_rotation_matrix(),
                &ai,
            );
            check_round_trip(
                c,
                "AxisAngle::from_quaternion",
                q,
                AxisAngle::from_quaternion(q).to_quaternion(),
                &ai,
            );
            check_unit(
                c,
                "UnitQuaternion::from_axis_angle",
                UnitQuaternion::from_axis_angle(u, angle),
                &ai,
            );
            let x = Vector3::new(T::ONE, T::from_f64(-2.0), T::HALF);
            let (a1, a2) = (aa.rotate(x), aa.rotate_decomposed(x));
            c.check(
                "AxisAngle::rotate",
                a1.is_finite() && a2.is_finite(),
                || format!("{a1:?} {a2:?} for {}", ai()),
            );
        }
        let q = UnitQuaternion::from_rotation_arc(v, g.vec3().cast::<T>());
        c.result(&q);
        if let Ok(q) = q {
            check_unit(c, "UnitQuaternion::from_rotation_arc", q, &input);
        }
    }
    let rv = RotationVector::new(v);
    c.result(&rv);
    c.check(
        "RotationVector::new",
        rv.is_ok() == (finite && v.norm().is_finite()),
        || format!("{rv:?} for {}", input()),
    );
    if let Ok(rv) = rv {
        let q = rv.to_quaternion();
        check_unit(c, "RotationVector::to_quaternion", q, &input);
        check_round_trip(
            c,
            "RotationVector::from_quaternion",
            q,
            RotationVector::from_quaternion(q).to_quaternion(),
            &input,
        );
        let a = rv.angle();
        c.check(
            "RotationVector::angle",
            a.is_finite() && a >= T::ZERO,
            || format!("{a} for {}", input()),
        );
        check_unit(
            c,
            "RotationVector::to_axis_angle",
            rv.to_axis_angle().to_quaternion(),
            &input,
        );
    }
    if finite {
        check_unit(c, "UnitQuaternion::exp", UnitQuaternion::exp(v), &input);
    }
    let p = Mrp::new(v);
    c.result(&p);
    c.check("Mrp::new", p.is_ok() == finite, || {
        format!("{p:?} for {}", input())
    });
    if let Ok(p) = p {
        let q = p.to_quaternion();
        check_unit(c, "Mrp::to_quaternion", q, &input);
        check_round_trip(
            c,
            "Mrp::from_quaternion",
            q,
            Mrp::from_quaternion(q).to_quaternion(),
            &input,
        );
        check_unit(c, "Mrp::inverse", p.inverse().to_quaternion() * q, &input);
    }
    // Differential rotations.
    let w = AngularVelocity::new(v);
    let dt = T::from_f64(g.num());
    if finite && dt.is_finite() {
        check_unit(
            c,
            "AngularVelocity::rotation_after",
            w.rotation_after(dt),
            &|| format!("{v:?} for {dt}"),
        );
    }
}

/// Davenport axes: constructor and both conversions.
fn davenport<T: Real>(g: &mut Gen, c: &mut Ctx) {
    let pick = |g: &mut Gen| -> UnitVector3<T> {
        let v = if g.below(3) == 0 {
            g.vec3()
        } else {
            let mut v = [0.0; 3];
            v[g.below(3) as usize] = 1.0;
            v[g.below(3) as usize] += g.num() * 1e-3;
            Vector3::new(v[0], v[1], v[2])
        };
        UnitVector3::from_vector(v.cast::<T>()).unwrap_or(UnitVector3::x_axis())
    };
    let axes = [pick(g), pick(g), pick(g)];
    let frame = if g.bool() {
        Frame::Intrinsic
    } else {
        Frame::Extrinsic
    };
    let d = DavenportAxes::new(axes, frame);
    c.result(&d);
    let Ok(d) = d else { return };
    let q: UnitQuaternion<T> = g.quat();
    let input = || format!("axes {axes:?} {frame:?} at {:?}", q.to_wxyz());
    let (angles, _) = d.from_quaternion(q);
    c.check(
        "DavenportAxes::from_quaternion",
        angles.iter().all(|a| a.is_finite()) && in_pi(angles[0]) && in_pi(angles[2]),
        || format!("angles {angles:?} for {}", input()),
    );
    check_round_trip(
        c,
        "DavenportAxes::from_quaternion",
        q,
        d.to_quaternion(angles),
        &input,
    );
    let raw = [g.finite(), g.finite(), g.finite()].map(T::from_f64);
    check_unit(
        c,
        "DavenportAxes::to_quaternion",
        d.to_quaternion(raw),
        &|| format!("{raw:?} about {axes:?}"),
    );
}

/// The calculus of the group: exp, Jacobians and their coefficients.
fn group_calculus(g: &mut Gen, c: &mut Ctx) {
    let v = g.vec3();
    let input = || format!("{v:?}");
    if !v.is_finite() {
        return;
    }
    check_unit(c, "UnitQuaternion::exp", UnitQuaternion::exp(v), &input);
    let t = v.x;
    for (name, f) in [
        ("coef_a", calculus::coef_a::<f64> as fn(f64) -> f64),
        ("coef_b", calculus::coef_b::<f64>),
        ("coef_a_prime_over_t", calculus::coef_a_prime_over_t::<f64>),
        ("coef_b_prime_over_t", calculus::coef_b_prime_over_t::<f64>),
    ] {
        let y = f(t);
        c.check(name, y.is_finite(), || format!("{y} at {t}"));
    }
    // g(t) = (1 - (t/2) cot(t/2)) / t^2 is documented for |t| < 2 pi.
    if t.abs() < std::f64::consts::TAU {
        let y = calculus::coef_g(t);
        c.check("coef_g", y.is_finite(), || format!("{y} at {t}"));
    }
    let finite_m = |m: Matrix3| m.to_rows().iter().flatten().all(|x| x.is_finite());
    let jr = calculus::right_jacobian(v);
    c.check("right_jacobian", finite_m(jr), || {
        format!("{jr:?} at {}", input())
    });
    let jl = calculus::left_jacobian(v);
    c.check("left_jacobian", finite_m(jl), || {
        format!("{jl:?} at {}", input())
    });
    // The Jacobian's entries are bounded by 1 + |v|/2, whatever |v|: |J_r x| <= |x|.
    let x = Vector3::new(0.6, -0.8, 0.0);
    let jx = jr * x;
    c.check("right_jacobian", jx.norm() <= 1.0 + 1e-15, || {
        format!("|J_r x| = {} at {}", jx.norm(), input())
    });
    // J_r(v) v = v, and across v it shrinks by |sinc(|v|/2)| <= min(1, 2 / |v|).
    if let Ok(n) = UnitVector3::from_vector(v) {
        let n = n.into_inner();
        let jn = jr * n;
        c.check(
            "right_jacobian",
            (jn - n).norm() <= 4.0 * f64::EPSILON,
            || format!("J_r n - n = {:?} at {}", jn - n, input()),
        );
        let u = n.cross(if n.x.abs() < 0.5 {
            Vector3::X
        } else {
            Vector3::Y
        });
        let u = u / u.norm();
        let ju = (jr * u).norm();
        let t = v.norm().min(f64::MAX);
        c.check(
            "right_jacobian",
            ju <= (2.0 / t).min(1.0) * (1.0 + 8.0 * f64::EPSILON) + 4.0 * f64::EPSILON,
            || format!("|J_r u| = {ju:e} across v at {}", input()),
        );
    }
    if v.norm() < std::f64::consts::TAU {
        let ji = calculus::right_jacobian_inverse(v);
        c.check("right_jacobian_inverse", finite_m(ji), || {
            format!("{ji:?} at {}", input())
        });
        let p = jr * ji;
        let d = (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| (p.get(i, j) - if i == j { 1.0 } else { 0.0 }).abs())
            .fold(0.0, f64::max);
        // The inverse's norm grows as 1 / (2 pi - |v|): a relative bound.
        let cond = 1.0 + 1.0 / (std::f64::consts::TAU - v.norm());
        c.check(
            "right_jacobian_inverse",
            d <= 64.0 * f64::EPSILON * cond * cond.max(v.norm()),
            || format!("|J J^-1 - I| = {d:e} at {}", input()),
        );
        let li = calculus::left_jacobian_inverse(v);
        c.check("left_jacobian_inverse", finite_m(li), || {
            format!("{li:?} at {}", input())
        });
    }
    let dv = g.vec3();
    if dv.is_finite() && dv.max_abs() < 1e150 {
        let r = calculus::right_jacobian_rate_term(v, dv);
        c.check("right_jacobian_rate_term", r.is_finite(), || {
            format!("{r:?} at {} with {dv:?}", input())
        });
    }
}

/// Angular velocity from rates and samples, integration, smoothing.
fn motion_family(g: &mut Gen, c: &mut Ctx) {
    let frame = if g.bool() {
        VelocityFrame::Body
    } else {
        VelocityFrame::Space
    };
    let q: UnitQuaternion = g.quat();
    let w = g.vec3();
    if w.is_finite() {
        let dt = g.num();
        if dt.is_finite() {
            let r = motion::integrate_constant(q, w, dt, frame);
            check_unit(c, "integrate_constant", r, &|| {
                format!("q {:?} w {w:?} dt {dt}", q.to_wxyz())
            });
        }
        if w.max_abs() < f64::MAX / 4.0 {
            let dq = motion::quaternion_rate(q, w, frame);
            c.check("quaternion_rate", dq.iter().all(|x| x.is_finite()), || {
                format!("{dq:?} for {w:?}")
            });
            let back = motion::angular_velocity_from_rate(q, dq, frame);
            c.check("angular_velocity_from_rate", back.is_finite(), || {
                format!("{back:?} for {w:?}")
            });
        }
    }
    let n = 1 + g.below(9) as usize;
    let times = g.times(n);
    let qs: Vec<UnitQuaternion> = (0..n).map(|_| g.quat()).collect();
    let input = || {
        format!(
            "times {times:?} rotations {:?}",
            qs.iter().map(|q| q.to_wxyz()).collect::<Vec<_>>()
        )
    };
    let order = [2, 4, 3, 0][g.below(4) as usize];
    let r = motion::angular_velocity_from_samples(&times, &qs, order, frame);
    c.result(&r);
    if let Ok(ws) = &r {
        c.check(
            "angular_velocity_from_samples",
            ws.iter().all(|w| w.is_finite()),
            || format!("{ws:?} for {}", input()),
        );
    }
    let rates: Vec<Vector3> = (0..n)
        .map(|_| {
            if g.bool() {
                g.vec3()
            } else {
                Vector3::new(g.mostly(), g.mostly(), g.mostly())
            }
        })
        .collect();
    let r = motion::integrate_magnus(q, &times, &rates, frame);
    c.result(&r);
    if let Ok(out) = &r {
        for p in out {
            check_unit(c, "integrate_magnus", *p, &|| {
                format!("{} rates {rates:?}", input())
            });
        }
    }
    let half = [0, 1, 2, 3, usize::MAX / 2, usize::MAX][g.below(6) as usize];
    let degree = g.below(5) as usize;
    let r = smooth::smooth(&times, &qs, half, degree);
    c.result(&r);
    if let Ok(out) = &r {
        c.check("smooth", out.len() == n, input);
        for p in out {
            check_unit(c, "smooth", *p, &|| {
                format!("{} half_window {half} degree {degree}", input())
            });
        }
    }
}

/// slerp, nlerp, powf and the keyframe curves.
fn interpolation(g: &mut Gen, c: &mut Ctx) {
    let (a, b): (UnitQuaternion, UnitQuaternion) = (g.quat(), g.quat());
    let t = g.num();
    let input = || format!("{:?} {:?} at {t}", a.to_wxyz(), b.to_wxyz());
    if t.is_finite() {
        check_unit(c, "UnitQuaternion::slerp", a.slerp(b, t), &input);
        check_unit(c, "UnitQuaternion::nlerp", a.nlerp(b, t), &input);
        check_unit(c, "UnitQuaternion::powf", a.powf(t), &input);
    }
    let n = 1 + g.below(6) as usize;
    let times = g.times(n);
    let qs: Vec<UnitQuaternion> = (0..n).map(|_| g.quat()).collect();
    let at = if g.bool() {
        g.num()
    } else {
        g.range(times[0], times[n - 1])
    };
    let frame = if g.bool() {
        VelocityFrame::Body
    } else {
        VelocityFrame::Space
    };
    let input = || {
        format!(
            "times {times:?} rotations {:?} at {at}",
            qs.iter().map(|q| q.to_wxyz()).collect::<Vec<_>>()
        )
    };
    let s = rotkit::uses::interpolate::Slerp::new(&times, &qs);
    c.result(&s);
    if let (Ok(s), true) = (&s, at.is_finite()) {
        check_unit(c, "Slerp::rotation", s.rotation(at), &input);
        let w = s.angular_velocity(at, frame);
        c.check("Slerp::angular_velocity", w.is_finite(), || {
            format!("{w:?} for {}", input())
        });
    }
    let s = rotkit::uses::interpolate::RotationSpline::new(&times, &qs);
    c.result(&s);
    if let (Ok(s), true) = (&s, at.is_finite()) {
        check_unit(c, "RotationSpline::rotation", s.rotation(at), &input);
        let w = s.angular_velocity(at, frame);
        c.check("RotationSpline::angular_velocity", w.is_finite(), || {
            format!("{w:?} for {}", input())
        });
        let w = s.angular_acceleration(at, frame);
        c.check(
            "RotationSpline::angular_acceleration",
            w.is_finite(),
            || format!("{w:?} for {}", input()),
        );
        // The curve passes through its keyframes.
        for (t, q) in times.iter().zip(&qs) {
            let d = dist(s.rotation(*t), *q);
            c.check("RotationSpline::rotation", d <= 16.0 * f64::EPSILON, || {
                format!("misses keyframe at {t} by {d:e} rad: {}", input())
            });
        }
    }
}

/// The weights of a mean: none, ordinary, or hostile.
fn weights(g: &mut Gen, n: usize) -> Option<Vec<f64>> {
    match g.below(3) {
        0 => None,
        1 => Some((0..n).map(|_| g.range(0.0, 2.0)).collect()),
        _ => Some(
            (0..n + usize::from(g.below(8) == 0))
                .map(|_| if g.bool() { g.num().abs() } else { g.num() })
                .collect(),
        ),
    }
}

/// Whether weights are as documented (finite, non-negative, one per item, not all zero).
fn good_weights(w: &Option<Vec<f64>>, n: usize) -> bool {
    match w {
        None => n > 0,
        Some(w) => {
            w.len() == n
                && n > 0
                && w.iter().all(|x| x.is_finite() && *x >= 0.0)
                && w.iter().any(|x| *x > 0.0)
        }
    }
}

/// Means and the Wahba fit.
fn means_and_fits(g: &mut Gen, c: &mut Ctx) {
    let n = g.below(6) as usize;
    let qs: Vec<UnitQuaternion> = (0..n).map(|_| g.quat()).collect();
    let w = weights(g, n);
    let good = good_weights(&w, n);
    let input = || {
        format!(
            "rotations {:?} weights {w:?}",
            qs.iter().map(|q| q.to_wxyz()).collect::<Vec<_>>()
        )
    };
    for (name, f) in [
        (
            "chordal_mean",
            average::chordal_mean::<f64>
                as fn(&[UnitQuaternion], Option<&[f64]>) -> rotkit::Result<UnitQuaternion>,
        ),
        ("geodesic_mean", average::geodesic_mean::<f64>),
        ("median", average::median::<f64>),
    ] {
        let r = f(&qs, w.as_deref());
        c.result(&r);
        match &r {
            Ok(m) => {
                c.check(name, good, || format!("Ok for {}", input()));
                check_unit(c, name, *m, &input);
            }
            // With good weights only the data can be at fault, never the weights.
            Err(e) => c.check(
                name,
                !good
                    || !matches!(
                        e,
                        Error::ZeroTotalWeight
                            | Error::BadWeight { .. }
                            | Error::EmptyInput { .. }
                            | Error::WrongLength { .. }
                    ),
                || format!("{e} for {}", input()),
            ),
        }
    }
    // Vectors: ordinary directions at hostile scales, or chaos.
    let m = 1 + g.below(4) as usize;
    let scale = if g.bool() { 1.0 } else { g.num() };
    let r: UnitQuaternion = g.quat();
    let b: Vec<Vector3> = (0..m)
        .map(|_| {
            if g.below(4) == 0 {
                g.vec3()
            } else {
                Vector3::new(g.range(-1.0, 1.0), g.range(-1.0, 1.0), g.range(-1.0, 1.0)) * scale
            }
        })
        .collect();
    let a: Vec<Vector3> = b.iter().map(|v| r * *v).collect();
    let wv = weights(g, m);
    let input = || format!("a {a:?} b {b:?} weights {wv:?}");
    let fit = align::align_vectors(&a, &b, wv.as_deref());
    c.result(&fit);
    if let Ok(fit) = &fit {
        check_unit(c, "align_vectors", fit.rotation, &input);
        c.check(
            "align_vectors",
            fit.rssd.is_finite() && fit.rssd >= 0.0,
            || format!("rssd {} for {}", fit.rssd, input()),
        );
        if let Some(s) = fit.sensitivity {
            c.check(
                "align_vectors",
                s.to_rows().iter().flatten().all(|x| x.is_finite()),
                || format!("sensitivity {s:?} for {}", input()),
            );
        }
    }
    // Sample-set quality.
    if n > 0 {
        let r = sample::min_separation(&qs);
        c.result(&r);
        if let Ok(d) = r {
            c.check(
                "min_separation",
                (0.0..=std::f64::consts::PI).contains(&d),
                || format!("{d} for {}", input()),
            );
        }
        let r = sample::covering_radius(&qs, &qs);
        c.result(&r);
        if let Ok(d) = r {
            c.check(
                "covering_radius",
                (0.0..=std::f64::consts::PI).contains(&d),
                || format!("{d} for {}", input()),
            );
        }
    }
}

/// Planar rotations.
fn planar_rotations(g: &mut Gen, c: &mut Ctx) {
    let a = g.num();
    let unit2 = |r: Rotation2| {
        let (co, si) = (r.cos(), r.sin());
        co.is_finite()
            && si.is_finite()
            && ((co * co + si * si).sqrt() - 1.0).abs() <= 4.0 * f64::EPSILON
    };
    let r = Rotation2::try_from_angle(a);
    c.result(&r);
    c.check(
        "Rotation2::try_from_angle",
        r.is_ok() == a.is_finite(),
        || format!("{r:?} for {a}"),
    );
    if let Ok(r) = r {
        c.check(
            "Rotation2::try_from_angle",
            unit2(r) && in_pi(r.angle()),
            || format!("{r:?} angle {} for {a}", r.angle()),
        );
        let s = g.num();
        if s.is_finite() {
            c.check("Rotation2::powf", unit2(r.powf(s)), || format!("{a} ^ {s}"));
            let b = Rotation2::from_angle(g.finite());
            c.check("Rotation2::slerp", unit2(r.slerp(b, s)), || {
                format!("{a} to {b:?} at {s}")
            });
            let d = r.angle_to(b);
            c.check("Rotation2::angle_to", in_pi(d), || {
                format!("{d} from {a} to {b:?}")
            });
        }
    }
    let (co, si) = (g.num(), g.num());
    let r = Rotation2::from_cos_sin(co, si);
    c.result(&r);
    if let Ok(r) = r {
        c.check("Rotation2::from_cos_sin", unit2(r), || {
            format!("{r:?} from {co}, {si}")
        });
    }
    let rows = [[g.mostly(), g.mostly()], [g.mostly(), g.mostly()]];
    let tol = g.num();
    let r = Rotation2::from_rows_with_tolerance(rows, tol);
    c.result(&r);
    if let Ok(r) = r {
        c.check(
            "Rotation2::from_rows_with_tolerance",
            tol >= 0.0 && unit2(r),
            || format!("Ok {r:?} for {rows:?} with tolerance {tol}"),
        );
    }
    let r = Rotation2::from_rows_nearest(rows);
    c.result(&r);
    if let Ok(r) = r {
        c.check("Rotation2::from_rows_nearest", unit2(r), || {
            format!("{r:?} for {rows:?}")
        });
    }
}

/// Planar displacements, twists, poles and their calculus.
fn planar_displacements(g: &mut Gen, c: &mut Ctx) {
    let (x, y, th) = (g.num(), g.num(), g.num());
    let input = || format!("pose {x}, {y}, {th}");
    let d = Displacement2::from_pose(x, y, th);
    c.result(&d);
    let finite = x.is_finite() && y.is_finite() && th.is_finite();
    c.check("Displacement2::from_pose", d.is_ok() == finite, || {
        format!("{d:?} for {}", input())
    });
    let Ok(d) = d else { return };
    let [px, py, pt] = d.to_pose();
    c.check(
        "Displacement2::to_pose",
        px == x && py == y && in_pi(pt),
        || format!("{:?} for {}", d.to_pose(), input()),
    );
    // log / exp: the twist's linear part is at most (pi/2) |t|, so it is finite for |t| below
    // 2/pi of the largest number; the round trip is exact to rounding.
    let bounded = x.abs().max(y.abs()) <= f64::MAX / 4.0;
    let xi = d.log();
    if bounded {
        c.check(
            "Displacement2::log",
            xi.is_finite() && in_pi(xi.omega),
            || format!("{xi:?} for {}", input()),
        );
        let e = Displacement2::exp(xi);
        let (t0, t1) = (d.translation(), e.translation());
        let err = (t0 - t1).norm();
        let da = (e.rotation().angle() - d.rotation().angle()).abs();
        let da = da.min(2.0 * std::f64::consts::PI - da);
        c.check(
            "Displacement2::exp",
            e.is_finite()
                && err <= 16.0 * f64::EPSILON * t0.norm().max(f64::MIN_POSITIVE)
                && da <= 4.0 * f64::EPSILON,
            || {
                format!(
                    "exp(log) = {:?} (translation off by {err:e}, angle by {da:e}) for {}",
                    e.to_pose(),
                    input()
                )
            },
        );
        let inv = d.inverse();
        c.check("Displacement2::inverse", inv.is_finite(), || {
            format!("{inv:?} for {}", input())
        });
        let s = g.mostly();
        if s.is_finite() && s.abs() <= 1.0 {
            let p = d.powf(s);
            c.check("Displacement2::powf", p.is_finite(), || {
                format!("{p:?} at {s} for {}", input())
            });
            let other = Displacement2::from_pose(
                g.range(-9.0, 9.0),
                g.range(-9.0, 9.0),
                g.range(-3.0, 3.0),
            )
            .unwrap();
            let m = d.interpolate(other, s);
            c.check("Displacement2::interpolate", m.is_finite(), || {
                format!("{m:?} at {s} for {}", input())
            });
        }
        match d.to_pole() {
            Ok(pole) => {
                let back = Displacement2::from_pole(pole);
                c.check("Displacement2::from_pole", back.is_ok(), || {
                    format!("{back:?} for {pole:?} of {}", input())
                });
                if let Pole::Rotation { center, angle } = pole {
                    c.check(
                        "Displacement2::to_pole",
                        center.is_finite() && angle != 0.0 && in_pi(angle),
                        || format!("{pole:?} for {}", input()),
                    );
                }
            }
            Err(e) => c.check(
                "Displacement2::to_pole",
                matches!(e, Error::PoleOverflow { .. }),
                || format!("{e} for {}", input()),
            ),
        }
    }
    // Twists: the exponential's translation is at most |v|, finite for |v| below the largest.
    let tw = Twist2::new(g.num(), g.num(), g.num());
    if tw.is_finite() && tw.vx.abs().max(tw.vy.abs()) <= f64::MAX / 2.0 {
        let e = tw.exp();
        c.check("Twist2::exp", e.is_finite(), || format!("{e:?} for {tw:?}"));
    }
    // Homogeneous matrices.
    let mut h = d.to_homogeneous();
    if g.bool() {
        h[g.below(3) as usize][g.below(3) as usize] = g.num();
    }
    let tol = g.num();
    let r = Displacement2::from_homogeneous_with_tolerance(h, tol);
    c.result(&r);
    if let Ok(e) = r {
        c.check(
            "Displacement2::from_homogeneous_with_tolerance",
            tol >= 0.0 && e.is_finite(),
            || format!("Ok for {h:?} with tolerance {tol}"),
        );
    }
    let r = Displacement2::from_homogeneous_nearest(h);
    c.result(&r);
    if let Ok(e) = r {
        c.check(
            "Displacement2::from_homogeneous_nearest",
            e.is_finite(),
            || format!("{e:?} for {h:?}"),
        );
    }
    // Calculus: velocity over a chaos interval, sequences, integration.
    let frame = if g.bool() {
        VelocityFrame::Body
    } else {
        VelocityFrame::Space
    };
    let d1 = Displacement2::from_pose(g.mostly(), g.mostly(), g.mostly())
        .unwrap_or(Displacement2::identity());
    let dt = g.num();
    let r = pcalc::velocity(d, d1, dt, frame);
    c.result(&r);
    if let Ok(v) = r {
        c.check("planar velocity", v.is_finite(), || {
            format!("{v:?} from {} to {d1:?} in {dt}", input())
        });
    }
    let n = 1 + g.below(5) as usize;
    let times = g.times(n);
    let samples: Vec<(f64, Displacement2)> = times
        .iter()
        .map(|&t| {
            (
                t,
                Displacement2::from_pose(g.mostly(), g.mostly(), g.mostly()).unwrap_or(d),
            )
        })
        .collect();
    let mut out = vec![Twist2::ZERO; n];
    let r = pcalc::differentiate(&samples, frame, &mut out);
    c.result(&r);
    if r.is_ok() {
        c.check(
            "planar differentiate",
            out.iter().all(|t| t.is_finite()),
            || format!("{out:?} for {samples:?}"),
        );
    }
    // Integration: finite wherever the exact translation is, |t| <= |v| min(|dt|, 2 / |omega|).
    let (tw, dur) = (Twist2::new(g.num(), g.num(), g.num()), g.num());
    if tw.is_finite() && dur.is_finite() {
        let bound = tw.vx.abs().max(tw.vy.abs()) * dur.abs().min(2.0 / tw.omega.abs());
        if bound < 1e300 {
            let e = pcalc::integrate(Displacement2::identity(), tw, dur, frame);
            c.check("planar integrate", e.is_finite(), || {
                format!("{e:?} for {tw:?} over {dur}")
            });
        }
    }
    let steps: Vec<(f64, Twist2)> = (0..n)
        .map(|_| (g.num(), Twist2::new(g.mostly(), g.mostly(), g.mostly())))
        .collect();
    let r = pcalc::integrate_steps(Displacement2::identity(), &steps, frame);
    c.result(&r);
    if let Ok(e) = r {
        c.check("planar integrate_steps", e.is_finite(), || {
            format!("{e:?} for {steps:?}")
        });
    }
    // Means and smoothing.
    let ds: Vec<Displacement2> = samples.iter().map(|s| s.1).collect();
    let rs: Vec<Rotation2> = ds.iter().map(|d| d.rotation()).collect();
    let w = weights(g, n);
    let good = good_weights(&w, n);
    let winput = || format!("{ds:?} weights {w:?}");
    for (name, r) in [
        (
            "planar circular_mean",
            pmean::circular_mean(&rs, w.as_deref()).map(Displacement2::from_rotation),
        ),
        (
            "planar intrinsic_mean",
            pmean::intrinsic_mean(&rs, w.as_deref()).map(Displacement2::from_rotation),
        ),
        (
            "planar chordal_mean",
            pmean::chordal_mean(&ds, w.as_deref()),
        ),
        ("planar group_mean", pmean::group_mean(&ds, w.as_deref())),
    ] {
        c.result(&r);
        match r {
            Ok(m) => c.check(name, good && m.is_finite(), || {
                format!("{m:?} for {}", winput())
            }),
            Err(e) => c.check(
                name,
                !good || !matches!(e, Error::ZeroTotalWeight | Error::BadWeight { .. }),
                || format!("{e} for {}", winput()),
            ),
        }
    }
    let mut out = vec![Displacement2::identity(); n];
    // Half widths near usize::MAX once overflowed (a panic).
    let halves: &[usize] = &[0, 1, 2, usize::MAX / 2, usize::MAX];
    let half = halves[g.below(halves.len() as u64) as usize];
    let r = pmean::smooth(&ds, half, &mut out);
    c.result(&r);
    if r.is_ok() {
        c.check("planar smooth", out.iter().all(|d| d.is_finite()), || {
            format!("{out:?} for {ds:?} half {half}")
        });
    }
    let p = Vector2::new(g.range(-1e3, 1e3), g.range(-1e3, 1e3));
    if bounded {
        let q = d.transform_point(p);
        c.check("Displacement2::transform_point", q.is_finite(), || {
            format!("{q:?} for {p:?} by {}", input())
        });
    }
}

/// More of the surface: the `Rotation` trait's shared methods, frames, poles about points,
/// twists, slices.
fn more_surface(g: &mut Gen, c: &mut Ctx) {
    use rotkit::Rotation;
    let (a, b): (UnitQuaternion, UnitQuaternion) = (g.quat(), g.quat());
    let input = || format!("{:?} {:?}", a.to_wxyz(), b.to_wxyz());
    check_unit(c, "UnitQuaternion::in_frame", a.in_frame(b), &input);
    check_unit(c, "UnitQuaternion::then", a.then(b), &input);
    let (ma, mb) = (a.to_rotation_matrix(), b.to_rotation_matrix());
    check_rotation_matrix_k(
        c,
        "RotationMatrix::in_frame",
        &ma.in_frame(mb),
        42.0,
        &input,
    );
    check_round_trip(
        c,
        "RotationMatrix::inverse",
        a.inverse(),
        ma.inverse().to_quaternion(),
        &input,
    );
    let (pa, pb) = (Mrp::from_quaternion(a), Mrp::from_quaternion(b));
    let pc = pa.compose(pb);
    check_unit(c, "Mrp::compose", pc.to_quaternion(), &input);
    c.check("Mrp::compose", pc.vector().is_finite(), || {
        format!("{pc:?} for {}", input())
    });
    let (ra, rb) = (
        RotationVector::from_quaternion(a),
        RotationVector::from_quaternion(b),
    );
    check_unit(
        c,
        "RotationVector::compose",
        ra.compose(rb).to_quaternion(),
        &input,
    );
    let (xa, xb) = (AxisAngle::from_quaternion(a), AxisAngle::from_quaternion(b));
    check_unit(
        c,
        "AxisAngle::compose",
        xa.compose(xb).to_quaternion(),
        &input,
    );
    let x = g.vec3();
    if x.is_finite() && x.max_abs() < f64::MAX / 4.0 {
        for (name, y) in [
            ("Mrp::rotate", pa.rotate(x)),
            ("RotationVector::rotate", ra.rotate(x)),
            ("AxisAngle::rotate", xa.rotate(x)),
        ] {
            c.check(name, y.is_finite(), || {
                format!("{y:?} for {x:?} by {}", input())
            });
        }
        let mut pts = [x, -x];
        a.rotate_slice(&mut pts);
        c.check(
            "UnitQuaternion::rotate_slice",
            pts.iter().all(|p| p.is_finite()),
            input,
        );
    }
    let nums: Vec<f64> = (0..g.below(5)).map(|_| g.num()).collect();
    let r = Vector3::try_from_slice(&nums);
    c.check(
        "Vector3::try_from_slice",
        r.is_ok() == (nums.len() == 3),
        || format!("{r:?} for {nums:?}"),
    );
    let r = Vector2::try_from_slice(&nums);
    c.check(
        "Vector2::try_from_slice",
        r.is_ok() == (nums.len() == 2),
        || format!("{r:?} for {nums:?}"),
    );
    // Planar: rotations about points, poses about points, twists.
    let center = Vector2::new(g.num(), g.num());
    let angle = g.num();
    let d = Displacement2::from_rotation_about(center, angle);
    c.result(&d);
    match &d {
        Ok(d) => c.check(
            "Displacement2::from_rotation_about",
            center.is_finite() && angle.is_finite() && d.is_finite(),
            || format!("{d:?} for {center:?} {angle}"),
        ),
        Err(e) => c.check(
            "Displacement2::from_rotation_about",
            !(center.is_finite() && angle.is_finite())
                || matches!(e, Error::TooLarge { .. } | Error::NotFinite { .. }),
            || format!("{e} for {center:?} {angle}"),
        ),
    }
    let (x, y, th) = (g.mostly(), g.mostly(), g.mostly());
    let d = Displacement2::from_pose_about(center, x, y, th);
    c.result(&d);
    if let Ok(d) = d {
        c.check("Displacement2::from_pose_about", d.is_finite(), || {
            format!("{d:?}")
        });
        if center.is_finite() && center.max_abs() < 1e150 {
            let back = d.to_pose_about(center);
            c.check(
                "Displacement2::to_pose_about",
                back.iter().all(|v| v.is_finite()) && in_pi(back[2]),
                || format!("{back:?} for {center:?} {x} {y} {th}"),
            );
        }
        let tw = Twist2::new(g.mostly(), g.mostly(), g.mostly());
        // Bounded where the exact results are: |Ad_D xi| <= |v| + |omega| |t|.
        let small = d.translation().max_abs() < 1e300;
        if tw.is_finite()
            && small
            && tw.omega.abs() * d.translation().max_abs() < 1e300
            && tw.vx.abs().max(tw.vy.abs()) < 1e300
        {
            let t2 = d.transform_twist(tw);
            c.check("Displacement2::transform_twist", t2.is_finite(), || {
                format!("{t2:?} for {tw:?} by {d:?}")
            });
            if let Some(ic) = tw.instantaneous_center() {
                c.check("Twist2::instantaneous_center", ic.is_finite(), || {
                    format!("{ic:?} for {tw:?}")
                });
            }
            let e = tw.exp();
            let other = d.in_frame(e);
            c.check(
                "Displacement2::in_frame",
                other.is_finite() || e.translation().max_abs() > 1e300,
                || format!("{other:?} for {d:?} in {e:?}"),
            );
        }
    }
    let tw = Twist2::try_new(g.num(), g.num(), g.num());
    c.result(&tw);
    if let Ok(tw) = tw {
        c.check("Twist2::try_new", tw.is_finite(), || format!("{tw:?}"));
    }
}

/// The interop conversions (glam, mint, nalgebra), as their features allow.
// Through TryFrom for nalgebra, which clippy calls unnecessary while the conversion is a From.
#[allow(unused_variables, clippy::unnecessary_fallible_conversions)]
fn interop(g: &mut Gen, c: &mut Ctx) {
    let q = g.quat4();
    let finite = q.iter().all(|x| x.is_finite());
    let zero = q.iter().all(|x| *x == 0.0);
    let input = || format!("wxyz {q:?}");
    #[cfg(feature = "glam")]
    {
        let r = UnitQuaternion::try_from(glam::DQuat::from_xyzw(q[1], q[2], q[3], q[0]));
        c.result(&r);
        c.check(
            "glam::DQuat -> UnitQuaternion",
            r.is_ok() == (finite && !zero),
            || format!("{r:?} for {}", input()),
        );
        if let Ok(u) = r {
            check_unit(c, "glam::DQuat -> UnitQuaternion", u, &input);
            let m = glam::DMat3::from(u.to_rotation_matrix());
            let back = RotationMatrix::try_from(m);
            c.check("glam::DMat3 -> RotationMatrix", back.is_ok(), || {
                format!("{back:?} for {}", input())
            });
        }
    }
    #[cfg(feature = "mint")]
    {
        let m = mint::Quaternion {
            s: q[0],
            v: mint::Vector3 {
                x: q[1],
                y: q[2],
                z: q[3],
            },
        };
        let r = UnitQuaternion::try_from(m);
        c.result(&r);
        c.check(
            "mint::Quaternion -> UnitQuaternion",
            r.is_ok() == (finite && !zero),
            || format!("{r:?} for {}", input()),
        );
    }
    #[cfg(feature = "nalgebra")]
    {
        // Through TryFrom, which a From implies, so that this holds before and after the
        // conversion becomes fallible (issue item 12).
        let n = nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(
            q[0], q[1], q[2], q[3],
        ));
        let ok = finite && !zero;
        #[allow(irrefutable_let_patterns)]
        if let Ok(u) = UnitQuaternion::try_from(n) {
            c.check("nalgebra::UnitQuaternion -> UnitQuaternion", ok, || {
                format!("Ok {:?} for {}", u.to_wxyz(), input())
            });
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Spatial displacements (SE(3), issue 12).

/// The translations and linear parts below this are far enough from the largest number that a
/// composition, an inverse or an action (at most a few sums of rotated vectors) cannot overflow.
fn small<T: Real>(v: Vector3<T>) -> bool {
    v.is_finite() && v.max_abs().to_f64() <= T::MAX.to_f64() / 16.0
}

fn finite6<T: Real>(m: &[[T; 6]; 6]) -> bool {
    m.iter().all(|r| r.iter().all(|x| x.is_finite()))
}

/// A displacement's checks: its rotation unit, its translation finite.
fn check_disp<T: Real>(
    c: &mut Ctx,
    func: &'static str,
    d: Displacement3<T>,
    input: &dyn Fn() -> String,
) {
    check_unit(c, func, d.rotation(), input);
    c.check(func, finite3(d.translation()), || {
        format!("translation {:?} from {}", d.translation(), input())
    });
}

/// `|a - b|` of two translations, against `k` eps of the larger plus the smallest normal.
fn close3<T: Real>(a: Vector3<T>, b: Vector3<T>, k: f64) -> bool {
    let (a, b) = (a.cast::<f64>(), b.cast::<f64>());
    let e = (a - b).max_abs();
    e <= k * eps::<T>() * a.max_abs().max(b.max_abs()) + k * T::MIN_POSITIVE.to_f64()
}

/// A displacement from the generator: a chaos rotation and translation, mostly valid.
fn gen_disp<T: Real>(g: &mut Gen) -> Displacement3<T> {
    let q: UnitQuaternion<T> = g.quat();
    let t = if g.bool() {
        g.vec3()
    } else {
        Vector3::new(g.mostly(), g.mostly(), g.mostly())
    }
    .cast::<T>();
    let t = if t.is_finite() { t } else { Vector3::ZERO };
    Displacement3::new(q, t)
}

/// A twist from the generator.
fn gen_twist<T: Real>(g: &mut Gen) -> Twist3<T> {
    let w = match g.below(3) {
        0 => g.vec3(),
        1 => Vector3::new(g.mostly(), g.mostly(), g.mostly()),
        _ => Vector3::new(g.range(-3.2, 3.2), 0.0, g.mostly()),
    };
    let v = if g.bool() {
        g.vec3()
    } else {
        Vector3::new(g.mostly(), g.mostly(), g.mostly())
    };
    Twist3::new(w.cast::<T>(), v.cast::<T>())
}

/// Rotation angles near pi or 0, chaos translations.
fn gen_disp_hard<T: Real>(g: &mut Gen) -> Displacement3<T> {
    let axis =
        UnitVector3::new(g.mostly(), g.mostly(), g.mostly()).unwrap_or(UnitVector3::x_axis());
    let a = match g.below(3) {
        0 => std::f64::consts::PI - 10f64.powf(-g.range(0.0, 17.0)),
        1 => 10f64.powf(-g.range(0.0, 320.0)),
        _ => g.mostly(),
    };
    let q = UnitQuaternion::from_axis_angle(axis, a);
    let q = UnitQuaternion::from_wxyz(q.to_wxyz().map(T::from_f64))
        .unwrap_or(UnitQuaternion::identity());
    let t = g.vec3().cast::<T>();
    let t = if t.is_finite() { t } else { Vector3::ZERO };
    Displacement3::new(q, t)
}

fn spatial_displacements<T: Real>(g: &mut Gen, c: &mut Ctx) {
    // Poses from 7 numbers.
    let q4 = g.quat4().map(T::from_f64);
    let t3 = if g.bool() {
        g.vec3()
    } else {
        Vector3::new(g.mostly(), g.mostly(), g.mostly())
    }
    .cast::<T>();
    let p = [q4[0], q4[1], q4[2], q4[3], t3.x, t3.y, t3.z];
    let input = || format!("pose {p:?}");
    let r = Displacement3::from_pose_wxyz(p);
    c.result(&r);
    let ok = q4.iter().all(|x| x.is_finite()) && q4.iter().any(|x| *x != T::ZERO) && t3.is_finite();
    c.check("Displacement3::from_pose_wxyz", r.is_ok() == ok, || {
        format!("{r:?} for {}", input())
    });
    let rx = Displacement3::from_pose_xyzw([p[1], p[2], p[3], p[0], p[4], p[5], p[6]]);
    c.check("Displacement3::from_pose_xyzw", rx == r, || {
        format!("{rx:?} vs {r:?}")
    });
    let rp = Displacement3::from_parts(g.quat::<T>().to_rotation_matrix(), t3);
    c.check(
        "Displacement3::from_parts",
        rp.is_ok() == t3.is_finite(),
        || format!("{rp:?} for translation {t3:?}"),
    );
    let d = match r {
        Ok(d) => {
            check_disp(c, "Displacement3::from_pose_wxyz", d, &input);
            let back = d.to_pose_wxyz();
            c.check(
                "Displacement3::to_pose_wxyz",
                back[4..] == p[4..] && back.iter().all(|x| x.is_finite()),
                || format!("{back:?} for {}", input()),
            );
            let xyzw = d.to_pose_xyzw();
            c.check(
                "Displacement3::to_pose_xyzw",
                xyzw[3] == back[0] && xyzw[..3] == back[1..4] && xyzw[4..] == back[4..],
                || format!("{xyzw:?} vs {back:?}"),
            );
            d
        }
        Err(_) => {
            if g.bool() {
                gen_disp_hard(g)
            } else {
                gen_disp(g)
            }
        }
    };
    let input = || format!("{:?}", d.to_pose_wxyz());
    let t = d.translation();
    let bounded = small(t);

    // Homogeneous matrices: exact translation, rotation round trip; perturbed, Ok means valid.
    let h = d.to_homogeneous();
    c.check(
        "Displacement3::to_homogeneous",
        h.iter().all(|r| r.iter().all(|x| x.is_finite()))
            && h[3] == [T::ZERO, T::ZERO, T::ZERO, T::ONE],
        || format!("{h:?} for {}", input()),
    );
    match Displacement3::from_homogeneous(h) {
        Ok(e) => {
            check_round_trip(
                c,
                "Displacement3::from_homogeneous",
                d.rotation(),
                e.rotation(),
                &input,
            );
            c.check(
                "Displacement3::from_homogeneous",
                e.translation() == t,
                || format!("{:?} for {}", e.translation(), input()),
            );
        }
        Err(e) => c.fail(
            "Displacement3::from_homogeneous",
            format!("{e} for the matrix of {}", input()),
        ),
    }
    let mut hb = h;
    for _ in 0..=g.below(3) {
        let (i, j) = (g.below(4) as usize, g.below(4) as usize);
        hb[i][j] = if g.bool() {
            T::from_f64(g.num())
        } else {
            hb[i][j] + T::from_f64(g.sign() * 10f64.powf(-g.range(3.0, 17.0)))
        };
    }
    let hinput = || format!("{hb:?}");
    let all_finite = hb.iter().all(|r| r.iter().all(|x| x.is_finite()));
    for (name, r) in [
        (
            "Displacement3::from_homogeneous",
            Displacement3::from_homogeneous(hb),
        ),
        (
            "Displacement3::from_homogeneous_with_tolerance",
            Displacement3::from_homogeneous_with_tolerance(hb, T::from_f64(g.num())),
        ),
        (
            "Displacement3::from_homogeneous_nearest",
            Displacement3::from_homogeneous_nearest(hb),
        ),
    ] {
        c.result(&r);
        if let Ok(e) = r {
            c.check(name, all_finite, || format!("Ok for {}", hinput()));
            check_disp(c, name, e, &hinput);
        }
    }

    // exp / log: the twist's linear part is at most (pi/2) |t|.
    let xi = d.log();
    if bounded {
        c.check(
            "Displacement3::log",
            xi.is_finite()
                && xi.angular.cast::<f64>().norm()
                    <= std::f64::consts::PI * (1.0 + 4.0 * eps::<T>()),
            || format!("{xi:?} for {}", input()),
        );
        let e = Displacement3::exp(xi);
        check_round_trip(c, "Displacement3::exp", d.rotation(), e.rotation(), &input);
        c.check(
            "Displacement3::exp",
            close3(e.translation(), t, 32.0),
            || format!("exp(log) = {:?} for {}", e.to_pose_wxyz(), input()),
        );
        let e2 = xi.exp();
        c.check("Twist3::exp", e2 == e, || format!("{e2:?} vs {e:?}"));
        let s = T::from_f64(g.mostly());
        if s.is_finite() && s.abs() <= T::ONE {
            let ps = d.powf(s);
            check_disp(c, "Displacement3::powf", ps, &|| {
                format!("{} at {s}", input())
            });
        }
        // Inverse, composition, actions.
        let inv = d.inverse();
        check_disp(c, "Displacement3::inverse", inv, &input);
        let id = d * inv;
        check_unit(c, "Displacement3::mul", id.rotation(), &input);
        c.check(
            "Displacement3::inverse",
            dist(id.rotation(), UnitQuaternion::identity()) <= 8.0 * eps::<T>()
                && id.translation().cast::<f64>().max_abs()
                    <= 32.0 * eps::<T>() * t.cast::<f64>().max_abs() + T::MIN_POSITIVE.to_f64(),
            || format!("d * d^-1 = {:?} for {}", id.to_pose_wxyz(), input()),
        );
        let o = gen_disp::<T>(g);
        if small(o.translation()) {
            for (name, m) in [
                ("Displacement3::mul", d * o),
                ("Displacement3::mul_displacement", d.mul_displacement(o)),
                ("Displacement3::then", d.then(o)),
                ("Displacement3::then_local", d.then_local(o)),
                ("Displacement3::in_frame", d.in_frame(o)),
            ] {
                check_disp(c, name, m, &|| {
                    format!("{} and {:?}", input(), o.to_pose_wxyz())
                });
            }
            c.check("Displacement3::then", d.then(o) == o * d, input);
        }
        let x = g.vec3().cast::<T>();
        if small(x) {
            let y = d.transform_point(x);
            c.check(
                "Displacement3::transform_point",
                finite3(y) && d * x == y,
                || format!("{x:?} -> {y:?} by {}", input()),
            );
            let back = d.inverse_transform_point(y);
            c.check(
                "Displacement3::inverse_transform_point",
                finite3(back),
                || format!("{y:?} -> {back:?} by {}", input()),
            );
            let v = d.transform_vector(x);
            let vb = d.inverse_transform_vector(v);
            c.check(
                "Displacement3::transform_vector",
                // Two rotations by a quaternion unit to 4 eps, each within the 4 eps bar.
                finite3(v) && finite3(vb) && close3(vb, x, 16.0),
                || format!("{x:?} -> {v:?} -> {vb:?} by {}", input()),
            );
            let lg = <Displacement3<T> as LieGroup<T>>::act(d, x);
            c.check("LieGroup::act", lg == y, || format!("{lg:?} vs {y:?}"));
        }
        let ad = d.adjoint();
        c.check("Displacement3::adjoint", finite6(&ad), || {
            format!("{ad:?} for {}", input())
        });
        let tw = gen_twist::<T>(g);
        if tw.is_finite()
            && small(tw.linear)
            && small(tw.angular)
            && tw.angular.max_abs().to_f64() * t.cast::<f64>().max_abs() <= T::MAX.to_f64() / 16.0
        {
            let mt = d.transform_twist(tw);
            c.check("Displacement3::transform_twist", mt.is_finite(), || {
                format!("{mt:?} of {tw:?} by {}", input())
            });
        }
        check_disp(c, "Displacement3::renormalize", d.renormalize(), &input);
        // The LieGroup surface.
        let lx = <Displacement3<T> as LieGroup<T>>::log(d);
        c.check("LieGroup::log", lx == xi, || format!("{lx:?} vs {xi:?}"));
        check_disp(
            c,
            "LieGroup::compose",
            <Displacement3<T> as LieGroup<T>>::compose(d, inv),
            &input,
        );
        check_disp(
            c,
            "LieGroup::inverse",
            <Displacement3<T> as LieGroup<T>>::inverse(d),
            &input,
        );
        check_disp(
            c,
            "LieGroup::exp",
            <Displacement3<T> as LieGroup<T>>::exp(xi),
            &input,
        );
        let s = T::from_f64(g.mostly());
        if s.is_finite() && s.abs() <= T::ONE {
            check_disp(
                c,
                "LieGroup::exp_scaled",
                <Displacement3<T> as LieGroup<T>>::exp_scaled(xi, s),
                &input,
            );
        }
    }

    // Screws.
    match d.to_screw() {
        Ok(sc) => {
            if let Screw::Rotation {
                axis,
                point,
                angle,
                translation,
            } = sc
            {
                let pd = point
                    .cast::<f64>()
                    .dot(axis.into_inner().cast::<f64>())
                    .abs();
                c.check(
                    "Displacement3::to_screw",
                    point.is_finite()
                        && translation.is_finite()
                        && angle > T::ZERO
                        && angle <= T::PI
                        // The point is a sum of terms of the size of t (it may be far
                        // smaller than t): its error is relative to the larger.
                        && pd
                            <= 8.0
                                * eps::<T>()
                                * point.cast::<f64>().max_abs().max(t.cast::<f64>().max_abs())
                                + T::MIN_POSITIVE.to_f64(),
                    || format!("{sc:?} for {}", input()),
                );
            } else {
                c.check("Displacement3::to_screw", d.is_translation(), || {
                    format!("{sc:?} for {}", input())
                });
            }
            match Displacement3::from_screw(sc) {
                Ok(e) => {
                    check_disp(c, "Displacement3::from_screw", e, &input);
                    if bounded {
                        check_round_trip(
                            c,
                            "Displacement3::from_screw",
                            d.rotation(),
                            e.rotation(),
                            &input,
                        );
                    }
                }
                Err(e) => c.check("Displacement3::from_screw", !bounded, || {
                    format!("{e} for {sc:?} of {}", input())
                }),
            }
        }
        Err(e) => {
            // Only a point beyond the largest number: |t_perp| / (2 sin(angle / 2)).
            let far = t.cast::<f64>().max_abs() / d.angle().to_f64() > T::MAX.to_f64() / 64.0;
            c.check("Displacement3::to_screw", far, || {
                format!("{e} for {}", input())
            });
        }
    }
    let axis = UnitVector3::new(g.num(), g.num(), g.num()).unwrap_or(UnitVector3::z_axis());
    let sc = Screw::Rotation {
        axis: UnitVector3::new(
            T::from_f64(axis.x()),
            T::from_f64(axis.y()),
            T::from_f64(axis.z()),
        )
        .unwrap_or(UnitVector3::z_axis()),
        point: g.vec3().cast::<T>(),
        angle: T::from_f64(g.num()),
        translation: T::from_f64(g.num()),
    };
    let r = Displacement3::from_screw(sc);
    c.result(&r);
    if let Ok(e) = r {
        check_disp(c, "Displacement3::from_screw", e, &|| format!("{sc:?}"));
    }
    let st = g.vec3().cast::<T>();
    let r = Displacement3::from_screw(Screw::Translation(st));
    c.check(
        "Displacement3::from_screw",
        r.is_ok() == st.is_finite(),
        || format!("{r:?} for {st:?}"),
    );

    // Dual quaternions.
    let dq = d.to_dual_quaternion();
    if bounded {
        c.check(
            "Displacement3::to_dual_quaternion",
            dq.iter().all(|x| x.is_finite()),
            || format!("{dq:?} for {}", input()),
        );
        match Displacement3::from_dual_quaternion(dq) {
            Ok(e) => {
                check_round_trip(
                    c,
                    "Displacement3::from_dual_quaternion",
                    d.rotation(),
                    e.rotation(),
                    &input,
                );
                c.check(
                    "Displacement3::from_dual_quaternion",
                    close3(e.translation(), t, 16.0),
                    || format!("{:?} for {}", e.translation(), input()),
                );
            }
            Err(e) => c.fail(
                "Displacement3::from_dual_quaternion",
                format!("{e} for {}", input()),
            ),
        }
    }
    let mut dqb = dq;
    for _ in 0..=g.below(3) {
        let i = g.below(8) as usize;
        dqb[i] = if g.bool() {
            T::from_f64(g.num())
        } else {
            dqb[i] + T::from_f64(g.sign() * 10f64.powf(-g.range(3.0, 17.0)))
        };
    }
    for (name, r) in [
        (
            "Displacement3::from_dual_quaternion",
            Displacement3::from_dual_quaternion(dqb),
        ),
        (
            "Displacement3::from_dual_quaternion_with_tolerance",
            Displacement3::from_dual_quaternion_with_tolerance(dqb, T::from_f64(g.num())),
        ),
    ] {
        c.result(&r);
        if let Ok(e) = r {
            c.check(name, dqb.iter().all(|x| x.is_finite()), || {
                format!("Ok for {dqb:?}")
            });
            check_disp(c, name, e, &|| format!("{dqb:?}"));
        }
    }
    let _ = d.cast::<f32>().is_finite();
}

/// Twists: construction, exp on any finite twist, the bracket, the Jacobians and their inverses.
fn twists<T: Real>(g: &mut Gen, c: &mut Ctx) {
    let xi = gen_twist::<T>(g);
    let input = || format!("{:?}", xi.to_array());
    let r = Twist3::try_new(xi.angular, xi.linear);
    c.result(&r);
    c.check("Twist3::try_new", r.is_ok() == xi.is_finite(), || {
        format!("{r:?} for {}", input())
    });
    c.check(
        "Twist3::from_array",
        Twist3::from_array(xi.to_array()) == xi || !xi.is_finite(),
        input,
    );
    if !xi.is_finite() {
        return;
    }
    // |V v| <= |v|: the translation of exp is finite when v is well below the largest number.
    let e = Displacement3::exp(xi);
    check_unit(c, "Displacement3::exp", e.rotation(), &input);
    if small(xi.linear) {
        c.check("Displacement3::exp", finite3(e.translation()), || {
            format!("{:?} for {}", e.to_pose_wxyz(), input())
        });
    }
    let (w, v) = (xi.angular.cast::<f64>(), xi.linear.cast::<f64>());
    let (nw, nv) = (w.max_abs(), v.max_abs());
    let lim = T::MAX.to_f64() / 64.0;
    let h = xi.to_homogeneous();
    c.check(
        "Twist3::to_homogeneous",
        h.iter().all(|r| r.iter().all(|x| x.is_finite())),
        input,
    );
    let p = g.vec3().cast::<T>();
    if small(p) && nw * p.cast::<f64>().max_abs() <= lim && nv <= lim {
        let pv = xi.point_velocity(p);
        c.check("Twist3::point_velocity", finite3(pv), || {
            format!("{pv:?} at {p:?} for {}", input())
        });
    }
    let o = gen_twist::<T>(g);
    if o.is_finite() && nw.max(nv) * o.max_abs().to_f64() <= lim {
        let b = xi.bracket(o);
        c.check("Twist3::bracket", b.is_finite(), || {
            format!("{b:?} with {o:?} for {}", input())
        });
    }
    // Jacobians: finite (the coupling block is at most of the size of v), J(xi) xi = xi.
    if nv <= lim {
        let jl = xi.left_jacobian();
        let jr = xi.right_jacobian();
        c.check("Twist3::left_jacobian", finite6(&jl), || {
            format!("{jl:?} for {}", input())
        });
        c.check("Twist3::right_jacobian", finite6(&jr), || {
            format!("{jr:?} for {}", input())
        });
        c.check(
            "se3::left_jacobian",
            rotkit::rigid::se3::left_jacobian(xi) == jl,
            input,
        );
        c.check(
            "LieGroup::right_jacobian",
            <Displacement3<T> as LieGroup<T>>::right_jacobian(xi) == jr,
            input,
        );
        if nw <= 3.1 && nv <= 1e100 {
            let a = xi.to_array().map(|x| x.to_f64());
            let scale = a.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(1e-300);
            for (name, j) in [
                ("Twist3::left_jacobian", jl),
                ("Twist3::right_jacobian", jr),
            ] {
                let ja: Vec<f64> = (0..6)
                    .map(|i| (0..6).map(|k| j[i][k].to_f64() * a[k]).sum::<f64>())
                    .collect();
                let e = (0..6).map(|i| (ja[i] - a[i]).abs()).fold(0.0, f64::max);
                c.check(name, e <= 64.0 * eps::<T>() * scale * (1.0 + nw), || {
                    format!("J xi - xi off by {e:e} for {}", input())
                });
            }
            let jli = xi.left_jacobian_inverse();
            let jri = xi.right_jacobian_inverse();
            for (name, j, ji) in [
                ("Twist3::left_jacobian_inverse", jl, jli),
                ("Twist3::right_jacobian_inverse", jr, jri),
            ] {
                c.check(name, finite6(&ji), || format!("{ji:?} for {}", input()));
                // Conditioning: the rotation block's inverse grows as 1 / (2 pi - |w|), with
                // |w| at most sqrt(3) times its largest component.
                let cond =
                    1.0 + nv.max(1.0) / (2.0 * std::f64::consts::PI - nw * 3f64.sqrt()).max(1e-3);
                let mut worst = 0.0f64;
                #[allow(clippy::needless_range_loop)]
                for i in 0..6 {
                    for k in 0..6 {
                        let pk: f64 = (0..6).map(|m| j[i][m].to_f64() * ji[m][k].to_f64()).sum();
                        let e = (pk - if i == k { 1.0 } else { 0.0 }).abs();
                        worst = worst.max(if e.is_nan() { f64::INFINITY } else { e });
                    }
                }
                c.check(
                    name,
                    worst <= 256.0 * eps::<T>() * cond * cond * (1.0 + nv),
                    || format!("|J J^-1 - I| = {worst:e} for {}", input()),
                );
            }
        }
    }
}

/// The keyframe curves' results, as a `Result` whether they return one or not (their signature
/// is changing to return an error beyond the keyframes).
trait IntoResult<X> {
    fn into_result(self) -> Result<X, Error>;
}
macro_rules! into_result {
    ($($x:ty),*) => {$(
        impl IntoResult<$x> for $x {
            fn into_result(self) -> Result<$x, Error> {
                Ok(self)
            }
        }
        #[allow(dead_code)]
        impl IntoResult<$x> for Result<$x, Error> {
            fn into_result(self) -> Result<$x, Error> {
                self
            }
        }
    )*};
}
into_result!(Displacement3, Twist3);

fn disp_input(ds: &[Displacement3]) -> String {
    format!(
        "{:?}",
        ds.iter().map(|d| d.to_pose_wxyz()).collect::<Vec<_>>()
    )
}

/// The uses: screw and decoupled interpolation, the keyframe curves, the means, sampling, the
/// calculus and registration.
fn rigid_uses(g: &mut Gen, c: &mut Ctx) {
    use rotkit::rigid::{calculus as rc, interpolate as ri, mean as rm};
    let n = 1 + g.below(5) as usize;
    let ds: Vec<Displacement3> = (0..n)
        .map(|_| {
            if g.bool() {
                gen_disp(g)
            } else {
                gen_disp_hard(g)
            }
        })
        .collect();
    let input = || disp_input(&ds);
    let bounded = ds.iter().all(|d| small(d.translation()));
    let (a, b) = (ds[0], ds[n - 1]);
    let s = g.mostly();
    if bounded && s.is_finite() && s.abs() <= 2.0 {
        let m = ri::sclerp(a, b, s);
        check_disp(c, "sclerp", m, &|| format!("{} at {s}", input()));
        let m = ri::decoupled(a, b, s);
        check_disp(c, "decoupled", m, &|| format!("{} at {s}", input()));
        let m = rotkit::rigid::se3::interpolate(a, b, s);
        check_disp(c, "se3::interpolate", m, &|| format!("{} at {s}", input()));
    }
    // Keyframe curves.
    let times = g.times(n);
    let tin = || format!("times {times:?}, {}", input());
    let tq = if g.bool() { g.mostly() } else { g.num() };
    let sorted = times.windows(2).all(|w| w[0] < w[1]) && times.iter().all(|x| x.is_finite());
    let beyond = !(sorted && tq >= times[0] && tq <= times[n - 1]);
    // Beyond the keyframes the curves extrapolate, and return an error where the value would
    // leave the float range: checked under their own names.
    let nm = |inside: &'static str, outside: &'static str| if beyond { outside } else { inside };
    let frame = if g.bool() {
        VelocityFrame::Body
    } else {
        VelocityFrame::Space
    };
    for path in [ri::RigidPath::Screw, ri::RigidPath::Decoupled] {
        let r = ri::RigidSlerp::with_path(&times, &ds, path);
        c.result(&r);
        if let Ok(sl) = r {
            if tq.is_finite() {
                if let Ok(d) = sl.displacement(tq).into_result() {
                    check_disp(
                        c,
                        nm(
                            "RigidSlerp::displacement",
                            "RigidSlerp::displacement beyond the keyframes",
                        ),
                        d,
                        &|| format!("{} at {tq}", tin()),
                    );
                }
                if let Ok(w) = sl.twist(tq, frame).into_result() {
                    c.check(
                        nm(
                            "RigidSlerp::twist",
                            "RigidSlerp::twist beyond the keyframes",
                        ),
                        w.is_finite(),
                        || format!("{w:?} at {tq} for {}", tin()),
                    );
                }
            }
        }
    }
    let r = ri::RigidSlerp::new(&times, &ds);
    c.result(&r);
    let r = ri::RigidSpline::new(&times, &ds);
    c.result(&r);
    if let Ok(sp) = r {
        for (i, (&ti, di)) in times.iter().zip(&ds).enumerate() {
            if let Ok(d) = sp.displacement(ti).into_result() {
                check_disp(c, "RigidSpline::displacement", d, &|| {
                    format!("keyframe {i} of {}", tin())
                });
                if bounded {
                    check_round_trip(
                        c,
                        "RigidSpline::displacement",
                        di.rotation(),
                        d.rotation(),
                        &|| format!("keyframe {i} of {}", tin()),
                    );
                }
            }
        }
        if tq.is_finite() {
            if let Ok(d) = sp.displacement(tq).into_result() {
                check_disp(
                    c,
                    nm(
                        "RigidSpline::displacement",
                        "RigidSpline::displacement beyond the keyframes",
                    ),
                    d,
                    &|| format!("{} at {tq}", tin()),
                );
            }
            if let Ok(w) = sp.twist(tq, frame).into_result() {
                c.check(
                    nm(
                        "RigidSpline::twist",
                        "RigidSpline::twist beyond the keyframes",
                    ),
                    w.is_finite(),
                    || format!("{w:?} at {tq} for {}", tin()),
                );
            }
            if let Ok(w) = sp.twist_rate(tq, frame).into_result() {
                c.check(
                    nm(
                        "RigidSpline::twist_rate",
                        "RigidSpline::twist_rate beyond the keyframes",
                    ),
                    w.is_finite(),
                    || format!("{w:?} at {tq} for {}", tin()),
                );
            }
        }
    }
    // Means.
    let w = weights(g, n);
    for (name, r) in [
        (
            "bi_invariant_mean",
            rm::bi_invariant_mean(&ds, w.as_deref()),
        ),
        ("decoupled_mean", rm::decoupled_mean(&ds, w.as_deref())),
        (
            "se3::geodesic_mean",
            rotkit::rigid::se3::geodesic_mean(&ds, w.as_deref()),
        ),
    ] {
        c.result(&r);
        match r {
            Ok(m) => {
                c.check(name, good_weights(&w, n), || {
                    format!("Ok for weights {w:?}")
                });
                check_disp(c, name, m, &|| format!("{} weights {w:?}", input()));
            }
            Err(e) => c.check(
                name,
                !good_weights(&w, n)
                    || !matches!(
                        e,
                        Error::BadWeight { .. }
                            | Error::ZeroTotalWeight
                            | Error::WrongLength { .. }
                    ),
                || format!("{e} for good weights {w:?} of {}", input()),
            ),
        }
    }
    // Sampling.
    #[cfg(feature = "rand")]
    {
        use rand::SeedableRng;
        let mut rng = rand::rngs::StdRng::seed_from_u64(g.u64());
        let hx = Vector3::new(g.num(), g.num(), g.num());
        let ok = [hx.x, hx.y, hx.z]
            .iter()
            .all(|x| *x >= 0.0 && x.is_finite());
        let r = rotkit::rigid::sample::random_displacement_in_box(&mut rng, hx);
        c.check("random_displacement_in_box", r.is_ok() == ok, || {
            format!("{r:?} for {hx:?}")
        });
        if let Ok(d) = r {
            check_disp(c, "random_displacement_in_box", d, &|| format!("{hx:?}"));
            let tt = d.translation();
            c.check(
                "random_displacement_in_box",
                tt.x.abs() <= hx.x && tt.y.abs() <= hx.y && tt.z.abs() <= hx.z,
                || format!("{tt:?} in {hx:?}"),
            );
        }
        let rad = g.num();
        let r = rotkit::rigid::sample::random_displacement_in_ball(&mut rng, rad);
        c.check(
            "random_displacement_in_ball",
            r.is_ok() == (rad >= 0.0 && rad.is_finite()),
            || format!("{r:?} for {rad}"),
        );
        if let Ok(d) = r {
            check_disp(c, "random_displacement_in_ball", d, &|| format!("{rad}"));
        }
    }
    // Calculus.
    let dt = g.num();
    let r = rc::velocity(a, b, dt, frame);
    c.result(&r);
    if let Ok(w) = r {
        c.check("rigid::calculus::velocity", w.is_finite(), || {
            format!("{w:?} over {dt} for {}", input())
        });
    }
    let samples: Vec<(f64, Displacement3)> =
        times.iter().copied().zip(ds.iter().copied()).collect();
    let mut out = vec![Twist3::ZERO; n];
    let r = rc::differentiate(&samples, frame, &mut out);
    c.result(&r);
    if r.is_ok() {
        c.check(
            "rigid::calculus::differentiate",
            out.iter().all(|w| w.is_finite()),
            || format!("{out:?} for {}", tin()),
        );
    }
    let order = if g.bool() { 2 } else { 4 };
    let r = rc::twist_from_samples(&times, &ds, order, frame);
    c.result(&r);
    if let Ok(ws) = r {
        c.check(
            "rigid::calculus::twist_from_samples",
            ws.len() == n && ws.iter().all(|w| w.is_finite()),
            || format!("{ws:?} for {}", tin()),
        );
    }
    let xi = gen_twist::<f64>(g);
    let dur = g.num();
    let r = rc::integrate(a, xi, dur, frame);
    c.result(&r);
    if let Ok(d) = r {
        check_disp(c, "rigid::calculus::integrate", d, &|| {
            format!("{xi:?} for {dur} from {}", input())
        });
    }
    let steps: Vec<(f64, Twist3)> = (0..n).map(|_| (g.num(), gen_twist::<f64>(g))).collect();
    let r = rc::integrate_steps(a, &steps, frame);
    c.result(&r);
    if let Ok(d) = r {
        check_disp(c, "rigid::calculus::integrate_steps", d, &|| {
            format!("{steps:?} from {}", input())
        });
    }
    // Registration: points at hostile scales, the target mostly a displaced copy.
    let m = 1 + g.below(6) as usize;
    let scale = 10f64.powf(g.range(-150.0, 150.0));
    let from: Vec<Vector3> = (0..m)
        .map(|_| {
            if g.below(4) == 0 {
                g.vec3()
            } else {
                Vector3::new(g.mostly(), g.mostly(), g.mostly()) * scale
            }
        })
        .collect();
    let to: Vec<Vector3> = from
        .iter()
        .map(|p| {
            if g.below(6) == 0 {
                g.vec3()
            } else {
                a.transform_point(*p)
            }
        })
        .collect();
    let wr = weights(g, m);
    let rin = || format!("{from:?} -> {to:?} weights {wr:?}");
    for (name, r) in [
        (
            "register_rigid",
            rotkit::uses::register::register_rigid(&from, &to, wr.as_deref()),
        ),
        (
            "register_similarity",
            rotkit::uses::register::register_similarity(&from, &to, wr.as_deref()),
        ),
    ] {
        c.result(&r);
        if let Ok(f) = r {
            check_disp(c, name, f.displacement, &rin);
            c.check(
                name,
                f.scale.is_finite() && f.scale > 0.0 && f.rssd.is_finite() && f.rssd >= 0.0,
                || format!("scale {}, rssd {} for {}", f.scale, f.rssd, rin()),
            );
            if name == "register_rigid" {
                c.check(name, f.scale == 1.0, || format!("scale {}", f.scale));
            }
            if let Ok(i) = f.inverse() {
                check_disp(c, "Registration::inverse", i.displacement, &rin);
                c.check(
                    "Registration::inverse",
                    i.scale.is_finite() && i.rssd.is_finite(),
                    || format!("{i:?} for {}", rin()),
                );
            }
            let p = from[0];
            if small(p) && small(f.displacement.translation()) && f.scale <= 1e10 {
                let y = f.transform_point(p);
                c.check(
                    "Registration::transform_point",
                    finite3(y) || p.max_abs() * f.scale > 1e290,
                    || format!("{y:?} for {}", rin()),
                );
            }
        }
    }
}

type Family = fn(&mut Gen, &mut Ctx);

const FAMILIES: &[(&str, Family)] = &[
    ("quaternions f64", quaternions::<f64>),
    ("quaternions f32", quaternions::<f32>),
    ("euler f64", euler::<f64>),
    ("euler f32", euler::<f32>),
    ("matrices f64", matrices::<f64>),
    ("matrices f32", matrices::<f32>),
    ("vectors f64", vectors::<f64>),
    ("vectors f32", vectors::<f32>),
    ("davenport f64", davenport::<f64>),
    ("group calculus", group_calculus),
    ("motion", motion_family),
    ("interpolation", interpolation),
    ("means and fits", means_and_fits),
    ("planar rotations", planar_rotations),
    ("planar displacements", planar_displacements),
    ("more surface", more_surface),
    ("interop", interop),
    ("spatial displacements f64", spatial_displacements::<f64>),
    ("spatial displacements f32", spatial_displacements::<f32>),
    ("twists f64", twists::<f64>),
    ("twists f32", twists::<f32>),
    ("rigid uses", rigid_uses),
];

fn env(name: &str) -> Option<u64> {
    std::env::var(name)
        .ok()
        .and_then(|s| s.replace('_', "").parse().ok())
}

std::thread_local! {
    static PANIC_AT: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
    // True on a chaos thread: its panics are recorded, not printed (other tests print as usual).
    static IN_CHAOS: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs one case: its family and seed follow from the case number alone. A panic is recorded
/// as a failure of the family, with the place it came from.
fn run_case(case: u64, seed: u64, c: &mut Ctx) {
    let (name, family) = FAMILIES[(case % FAMILIES.len() as u64) as usize];
    let mut g = Gen(seed ^ case.wrapping_mul(0xD1B5_4A32_D192_ED03));
    c.case = case;
    if catch_unwind(AssertUnwindSafe(|| family(&mut g, c))).is_err() {
        let at = PANIC_AT.with(|p| p.borrow().clone());
        c.fail(name, format!("panic: {at}"));
    }
}

#[test]
fn chaos() {
    let seed = env("CHAOS_SEED").unwrap_or(0x5EED_CA05);
    let strict = std::env::var("CHAOS_STRICT").is_ok_and(|s| s == "1");
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !IN_CHAOS.with(std::cell::Cell::get) {
            return default_hook(info);
        }
        let msg = info
            .payload()
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| info.payload().downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default();
        let at = info.location().map(|l| l.to_string()).unwrap_or_default();
        PANIC_AT.with(|p| *p.borrow_mut() = format!("{msg} at {at}"));
    }));
    let (first, cases) = match env("CHAOS_CASE") {
        Some(case) => (case, case + 1),
        None => (0, env("CHAOS_CASES").unwrap_or(100_000)),
    };
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
    let start = std::time::Instant::now();
    let results: Vec<Ctx> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|k| {
                s.spawn(move || {
                    IN_CHAOS.with(|f| f.set(true));
                    let mut c = Ctx::default();
                    let mut case = first + k;
                    while case < cases {
                        run_case(case, seed, &mut c);
                        case += threads;
                    }
                    c
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a chaos thread"))
            .collect()
    });
    let (mut checks, mut ok, mut err) = (0, 0, 0);
    let mut failures: BTreeMap<&str, (u64, String)> = BTreeMap::new();
    for c in results {
        checks += c.checks;
        ok += c.ok;
        err += c.err;
        for (k, (n, msg)) in c.failures {
            let e = failures.entry(k).or_insert((0, msg));
            e.0 += n;
        }
    }
    println!(
        "chaos: {} cases, {checks} checks, {ok} Ok and {err} Err results, in {:.1} s ({threads} threads, seed {seed:#x})",
        cases - first,
        start.elapsed().as_secs_f64()
    );
    let mut bad = Vec::new();
    for (k, (n, msg)) in &failures {
        let known = KNOWN_BAD.contains(k);
        println!(
            "{} {k}: {n} failures; first: {msg}",
            if known { "known defect" } else { "FAILED" }
        );
        if strict || !known {
            bad.push(*k);
        }
    }
    assert!(bad.is_empty(), "chaos failures in {bad:?} (details above)");
}

// ---------------------------------------------------------------------------------------------
// Pinned cases the chaos run found in the planar calculus (issue 10, item 14).

#[test]
fn planar_log_does_not_overflow_where_the_twist_is_finite() {
    // |t| near f64::MAX at an angle near 2: half * t overflows, the twist (about 0.4 MAX) not.
    let m = f64::MAX;
    let d = Displacement2::from_pose(m, m, 2.2).unwrap();
    let xi = d.log();
    assert!(xi.vy.is_finite(), "{xi:?}");
    // v = V^-1 t with V^-1 = [[alpha, w/2], [-w/2, alpha]]: vy = alpha ty - (w/2) tx.
    let alpha = 1.1 / 1.1f64.tan();
    assert!((xi.vy / m - (alpha - 1.1)).abs() < 1e-15, "{xi:?}");
}

#[test]
fn planar_velocity_over_the_shortest_interval() {
    let d0 = Displacement2::identity();
    // No motion in 5e-324 s: a zero twist (1 / dt is infinite; 0 * inf was NaN).
    let v = pcalc::velocity(d0, d0, 5e-324, VelocityFrame::Body).unwrap();
    assert_eq!(v, Twist2::ZERO);
    // A tiny motion over a tiny interval: the quotient, finite.
    let d1 = Displacement2::from_pose(1e-320, 0.0, 0.0).unwrap();
    let v = pcalc::velocity(d0, d1, 1e-321, VelocityFrame::Space).unwrap();
    // (subnormal: 1e-321 has three significant digits)
    assert!(
        (v.vx - 10.0).abs() < 0.05 && v.vy == 0.0 && v.omega == 0.0,
        "{v:?}"
    );
    // A real motion in 5e-324 s: a rate beyond the largest number, a true error.
    let d2 = Displacement2::from_pose(1.0, 0.0, 0.0).unwrap();
    let e = pcalc::velocity(d0, d2, 5e-324, VelocityFrame::Body).unwrap_err();
    assert!(matches!(e, Error::TooLarge { .. }), "{e}");
    // Times spanning the range: the interval weights do not overflow.
    let samples = [
        (-1.5e308, d0),
        (0.0, Displacement2::from_pose(0.0, 0.0, 1.5).unwrap()),
        (1.5e308, Displacement2::from_pose(0.0, 0.0, 3.0).unwrap()),
    ];
    let mut out = [Twist2::ZERO; 3];
    pcalc::differentiate(&samples, VelocityFrame::Body, &mut out).unwrap();
    for t in out {
        assert!((t.omega - 1e-308).abs() < 1e-322, "{t:?}");
    }
    // A twist held so long that twist * duration overflows: a circle of radius 1e10, finite.
    let steps = [(1e300, Twist2::new(1e10, 0.0, 1.0))];
    let e = pcalc::integrate_steps(d0, &steps, VelocityFrame::Body).unwrap();
    assert!(e.translation().norm() <= 2e10 * (1.0 + 1e-15), "{e:?}");
    let (s, c) = 1e300f64.sin_cos();
    assert!((e.translation() - Vector2::new(s * 1e10, (1.0 - c) * 1e10)).norm() < 1e-5);
    // One whose circle is beyond the largest number: a true error, not NaN.
    let steps = [(1e300, Twist2::new(1e300, 0.0, 1e-300))];
    let e = pcalc::integrate_steps(d0, &steps, VelocityFrame::Space).unwrap_err();
    assert!(matches!(e, Error::TooLarge { .. }), "{e}");
}

// Pinned: the Jacobians and their coefficients for long rotation vectors (uses/calculus.rs).

#[test]
fn jacobians_of_long_vectors_keep_their_structure() {
    let n = Vector3::new(0.0, 0.6, 0.8);
    for t in [1e10, 1e120, 1e200, 1e300, f64::MAX] {
        let v = n * t;
        for (name, j) in [
            ("right", calculus::right_jacobian(v)),
            ("left", calculus::left_jacobian(v)),
        ] {
            let rows = j.to_rows();
            assert!(
                rows.iter().flatten().all(|x| x.is_finite()),
                "{name} {t}: {rows:?}"
            );
            // J v = v ...
            assert!((j * n - n).norm() < 4.0 * f64::EPSILON, "{name} {t}");
            // ... and across v it shrinks by |2 sin(t/2) / t| (the V^2 term must not be lost).
            let across = (j * Vector3::X).norm();
            let expect = (2.0 * (t / 2.0).sin() / t).abs();
            assert!(
                (across - expect).abs() <= 4.0 * f64::EPSILON * expect + 1e-300,
                "{name} {t}: {across:e} vs {expect:e}"
            );
        }
        let r = calculus::right_jacobian_rate_term(v, Vector3::new(1.0, 2.0, -1.0));
        assert!(r.is_finite(), "{t}: {r:?}");
    }
    // Continuous across the switch to the direction form (2^30).
    let t = 1_073_741_824.0;
    let (a, b) = (
        calculus::right_jacobian(n * (t * (1.0 - 1e-15))),
        calculus::right_jacobian(n * (t * (1.0 + 1e-15))),
    );
    for (x, y) in a
        .to_rows()
        .iter()
        .flatten()
        .zip(b.to_rows().iter().flatten())
    {
        assert!((x - y).abs() < 1e-14, "{x} {y}");
    }
    // b(t) ~ 1 / t^2 for large t (it was 0 once t^3 overflowed).
    let b = calculus::coef_b(1e150);
    assert!((b * 1e300 - 1.0).abs() < 1e-15, "{b:e}");
    for t in [1e100, 1e200, 9e307, f64::MAX] {
        assert!(calculus::coef_a_prime_over_t(t).is_finite(), "{t}");
        assert!(calculus::coef_b_prime_over_t(t).is_finite(), "{t}");
    }
}

// Pinned: results that overflowed to NaN (issue 10, item 14) and the planar means near the ends
// of the range (spatial/differential.rs, planar/rotation2.rs, displacement2.rs, mean.rs).

#[test]
fn rotation_after_a_turn_beyond_the_largest_number() {
    for (w, dt) in [
        (Vector3::new(1e300, 0.0, 0.0), 1e10),
        (
            Vector3::new(2.1660363511646024, -4.193572548645677e303, -2.0),
            7.461e91,
        ),
        (Vector3::new(f64::MAX, f64::MAX, -f64::MAX), f64::MAX),
    ] {
        let w = AngularVelocity::new(w);
        let q = w.rotation_after(dt);
        assert!(unit_defect(q) <= 4.0 * f64::EPSILON, "{q:?} for {w:?} {dt}");
        // About the axis of w (the sine's direction), and -dt is the inverse turn.
        let axis = Vector3::new(q.x(), q.y(), q.z());
        let n = w.vector() / w.vector().max_abs();
        assert!(
            axis.cross(n).norm() <= 4.0 * f64::EPSILON * axis.norm() * n.norm(),
            "{q:?}"
        );
        assert_eq!(w.rotation_after(-dt), q.inverse());
    }
    // Below the overflow the plain exponential, unchanged.
    let w = AngularVelocity::new(Vector3::new(0.0, 0.0, 2.0));
    assert_eq!(
        w.rotation_after(0.25),
        UnitQuaternion::exp(Vector3::new(0.0, 0.0, 0.5))
    );
}

#[test]
fn planar_powers_beyond_the_largest_number() {
    let unit = |r: Rotation2| (r.cos().hypot(r.sin()) - 1.0).abs() <= 4.0 * f64::EPSILON;
    let m = f64::MAX;
    let r = Rotation2::from_angle(-0.0).slerp(Rotation2::from_angle(-2.96), m);
    assert!(unit(r), "{r:?}");
    let r = Rotation2::from_angle(-3.8061415242492327).powf(-m);
    assert!(unit(r), "{r:?}");
    // One doubling: the angle 2 MAX is MAX turned twice.
    let r = Rotation2::from_angle(2.0).powf(m);
    let twice = Rotation2::from_angle(m).mul_rotation(Rotation2::from_angle(m));
    assert!(
        unit(r) && r.angle_to(twice).abs() <= 4.0 * f64::EPSILON,
        "{r:?} {twice:?}"
    );

    // Displacement2::powf where the log overflows: D^s has translation
    // t e^(i (s - 1) w / 2) sin(s w / 2) / sin(w / 2), finite for |s| <= 1.
    let d = Displacement2::from_pose(m, 0.0, 3.0).unwrap();
    assert!(!d.log().is_finite());
    let p = d.powf(0.5);
    let k = 0.75f64.sin() / 1.5f64.sin();
    let expect = Vector2::new(m * k * 0.75f64.cos(), -m * k * 0.75f64.sin());
    let err = (p.translation() - expect).norm() / expect.norm();
    assert!(err <= 8.0 * f64::EPSILON, "{p:?} vs {expect:?}");
    assert!(p.rotation().angle_to(Rotation2::from_angle(1.5)).abs() <= f64::EPSILON);
    // The same as the plain path at a power-of-two smaller scale (powf is linear in t).
    let small = Displacement2::from_pose(m / 1024.0, 0.0, 3.0)
        .unwrap()
        .powf(0.5);
    let err = (p.translation() - small.translation() * 1024.0).norm() / expect.norm();
    assert!(err <= 8.0 * f64::EPSILON, "{p:?} vs {small:?}");
    // A straight line pushed past the largest number: infinite where the exact one is, not NaN.
    let p = Displacement2::from_pose(m, 0.0, 0.0).unwrap().powf(2.0);
    assert_eq!((p.translation().x, p.translation().y), (f64::INFINITY, 0.0));
    // A twist s log D that overflows through s alone.
    let p = Displacement2::from_pose(1.0, 2.0, 3.0).unwrap().powf(m);
    assert!(
        !p.translation().x.is_nan() && !p.translation().y.is_nan(),
        "{p:?}"
    );
}

#[test]
fn planar_group_mean_near_the_largest_number() {
    let m = f64::MAX;
    // The mean of one displacement is itself.
    let d = Displacement2::from_pose(0.0, -m, 0.5).unwrap();
    assert_eq!(pmean::group_mean(&[d], None).unwrap(), d);
    assert_eq!(pmean::group_mean(&[d, d], Some(&[1.0, 3.0])).unwrap(), d);
    // Translations scale exactly: the mean near MAX is 2^20 times the mean at MAX / 2^20.
    let k = 1048576.0;
    let ds = [
        Displacement2::from_pose(m, -m / 2.0, 0.3).unwrap(),
        Displacement2::from_pose(m / 4.0, m, -0.1).unwrap(),
        Displacement2::from_pose(-m / 2.0, 3.0, 0.2).unwrap(),
    ];
    let small: Vec<Displacement2> = ds
        .iter()
        .map(|d| Displacement2::new(d.rotation(), d.translation() / k))
        .collect();
    let big = pmean::group_mean(&ds, None).unwrap();
    let small = pmean::group_mean(&small, None).unwrap();
    assert!(big.is_finite(), "{big:?}");
    assert_eq!(big.rotation(), small.rotation());
    assert_eq!(big.translation(), small.translation() * k);
    // The chordal mean of translations at the largest number: within the data, not past them.
    let d = Displacement2::from_pose(-m, 3.0, -2.4).unwrap();
    let c = pmean::chordal_mean(&[d, d], Some(&[1.476744732098147, 1.9178263830855984])).unwrap();
    assert_eq!(c.translation(), d.translation());
    let c = pmean::chordal_mean(&ds, Some(&[1.0, 2.0, 3.0])).unwrap();
    assert!(c.is_finite(), "{c:?}");
    // Smoothing with a half width near usize::MAX: every output the mean of all samples.
    let mut out = [Displacement2::identity(); 3];
    pmean::smooth(&ds, usize::MAX, &mut out).unwrap();
    assert!(out.iter().all(|&o| o == big), "{out:?}");
}

// ---------------------------------------------------------------------------------------------
// Pinned cases the chaos run found in the spatial displacements (issue 12).

#[test]
fn spatial_log_of_a_rotation_below_one_over_the_largest_number() {
    // |q_v| = 2.6e-43 in f32 (and 2e-308 in f64): q_w / |q_v| overflowed, and the twist's
    // linear part came out NaN (also in exp(s log), sclerp and powf).
    let q = UnitQuaternion::<f32>::from_wxyz([1.0, -2.38e-43, -1.89e-43, 7.8e-44]).unwrap();
    let d = Displacement3::new(q, Vector3::ZERO);
    let xi = d.log();
    assert!(xi.is_finite() && xi.linear == Vector3::ZERO, "{xi:?}");
    let q = UnitQuaternion::from_wxyz([0.0298, 0.176, 0.984, -2.0e-308]).unwrap();
    let t = Vector3::new(0.0, 0.0, 1e-310);
    let d = Displacement3::new(
        UnitQuaternion::from_wxyz([1.0, 2e-309, 0.0, 0.0]).unwrap(),
        t,
    );
    let xi = d.log();
    assert!(xi.is_finite(), "{xi:?}");
    assert!(((Displacement3::exp(xi).translation() - t).max_abs()) <= 1e-323);
    let a = Displacement3::new(q, Vector3::new(1.65, -8.88e300, -1.0));
    let m = rotkit::rigid::interpolate::sclerp(a, a * d, 1.7);
    assert!(m.is_finite(), "{m:?}");
}

#[test]
fn dual_quaternion_with_a_subnormal_dual_part_round_trips() {
    // The dual part's entries subnormal: their rounding (absolute, MIN_POSITIVE eps) made
    // q_r . q_d / (|q_r| |q_d|) 3.4e-5, past the 1e-6 tolerance, for the image of a valid pose.
    let q = UnitQuaternion::from_wxyz([
        7.738866805036913e-13,
        0.16924191865394647,
        0.9802826913974501,
        0.10199518575355697,
    ])
    .unwrap();
    let d = Displacement3::new(q, Vector3::new(-2.8933e-319, -5e-324, 0.0));
    let e = Displacement3::from_dual_quaternion(d.to_dual_quaternion()).unwrap();
    assert!(
        (e.translation() - d.translation()).max_abs() <= 4e-323,
        "{e:?}"
    );
    // A normal dual part off by the same cosine is still refused.
    let mut dq = Displacement3::new(q, Vector3::new(1.0, 2.0, 3.0)).to_dual_quaternion();
    for i in 0..4 {
        dq[4 + i] += 1e-3 * dq[i];
    }
    assert!(Displacement3::from_dual_quaternion(dq).is_err());
}

#[test]
fn screw_of_a_subnormal_translation_keeps_its_axis_point_perpendicular() {
    // f32, translation 1.3e-41 (subnormal) and angle 6e-33: n x t was formed from subnormal
    // products, and their absolute rounding divided by the angle tilted the point (its
    // component along the axis 2e-13, for a point of length 1.8e-9).
    let q = UnitQuaternion::<f32>::from_wxyz([1.0, -2.4205717e-33, -1.4434437e-33, -1.3021374e-33])
        .unwrap();
    let d = Displacement3::new(q, Vector3::new(0.0, 1.255e-41, 0.0));
    let Ok(Screw::Rotation { axis, point, .. }) = d.to_screw() else {
        panic!("{:?}", d.to_screw())
    };
    let along = point
        .cast::<f64>()
        .dot(axis.into_inner().cast::<f64>())
        .abs();
    assert!(
        along <= 8.0 * f32::EPSILON as f64 * point.cast::<f64>().max_abs(),
        "{along:e} {point:?}"
    );
    // And below 1 / MAX, unscaled (a scaled h / s would overflow).
    let q = UnitQuaternion::from_wxyz([1.0, 1e-310, 0.0, 0.0]).unwrap();
    let d = Displacement3::new(q, Vector3::new(0.0, 1e-310, 0.0));
    assert!(
        matches!(d.to_screw(), Ok(Screw::Rotation { .. })),
        "{:?}",
        d.to_screw()
    );
}

#[test]
fn registration_at_extreme_weights_is_a_unit_rotation() {
    // Case 6848731 of the 10^7 run: weights from 2e-16 to 1.35e301, points at 1e134.
    let v = |x, y, z| Vector3::new(x, y, z);
    let from = [
        v(
            1.377809779428598e134,
            -3.6505164234061635e134,
            2.4555950987384853e132,
        ),
        v(
            -2.0402402495177373e134,
            -4.801427101516414e133,
            -4.306006821037453e134,
        ),
        v(-0.6898824471072729, -1.3818679706085835, -3.637570394836919),
        v(
            1.5673750706927929e134,
            -3.761918931202986e134,
            1.7524689668408646e134,
        ),
    ];
    let to = [
        v(-3.0, 2.0, 0.48405933697251236),
        v(
            -4.487174318994207e134,
            -1.194058830842832e134,
            1.172306350801765e134,
        ),
        v(-4.402250190775519, -0.633893313466757, -3.142959970111061),
        v(
            2.8696711875223506e134,
            -3.3819617417895913e134,
            -8.46651610080247e132,
        ),
    ];
    let w = [
        0.0018829577243755224,
        1.3500751222211845e301,
        2.543041159899337,
        2.220446049250313e-16,
    ];
    for f in [
        rotkit::uses::register::register_rigid,
        rotkit::uses::register::register_similarity,
    ] {
        let r = f(&from, &to, Some(&w)).unwrap();
        let q = r.displacement.rotation().to_wxyz();
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!(
            (n - 1.0).abs() <= 4.0 * f64::EPSILON,
            "{q:?}: {:e}",
            n - 1.0
        );
    }
}
