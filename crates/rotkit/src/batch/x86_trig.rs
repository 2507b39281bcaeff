//! The AVX2 transcendental kernels: quaternion to Euler angles (any of the 24 conventions), log,
//! exp and Euler angles to quaternion, four f64 lanes a register (f32 widened exactly to f64,
//! computed there and rounded once), over a vectorised `atan2` and `sin_cos`.
//!
//! - [`atan2_pd`] is the scalar `spatial::atan::atan2` (fdlibm's polynomial and reductions,
//!   the base angle in two parts) lane by lane: the same operations in the same order with
//!   separate multiplies and adds, the table read by a gather instead of an index, the
//!   branches as blends, so its bits; hence within the scalar's 1.5 ulp (tested against it
//!   and libm below).
//! - [`sin_cos_pd`] is fdlibm's `__kernel_sin` / `__kernel_cos` (FreeBSD msun k_sin.c,
//!   k_cos.c: polynomials within 2^-58 of sin and cos on `|r| <= pi/4`) after a Cody-Waite
//!   reduction `r = x - n pi/2` with `pi/2` in three parts and fused multiply-adds: the first
//!   step `x - n P1` is exact (its value is a multiple of `2^-52` (`2^-53` below 1) smaller
//!   than 1), the next two round once each, so `r` is within `2^-52 |r|` plus `n 2^-160` of
//!   `x - n pi/2`. With `r cot r <= 1` that moves `sin` and `cos` by at most `2^-52` relative,
//!   and the kernels add at most one ulp: within 2 ulp of the exact values for `|x| <= 2^20`
//!   (tested against libm below; beyond, the callers take the scalar path). For results that
//!   are rounded to f32 it takes fdlibm's float kernels instead (k_sinf.c, k_cosf.c, evaluated
//!   in f64 as there: within `2^-37.5` and `2^-34.1`) and the first two parts of `pi/2`:
//!   within `2^-33` relative (tested), a few thousandths of an f32 ulp before the rounding.
//!
//! Lanes that need a special path keep exactly the scalar's treatment: they are found with a
//! mask and recomputed by the scalar function (Euler: a pair radius `|(a, b)|^2` or
//! `|(c, d)|^2` below `MIN_POSITIVE / eps` (the exact locks, where only the sum or difference
//! is determined, and where the scalar takes `hypot`) or above `2^1000`, or a non-finite
//! component; log: `w = 0` (the half turn's canonical sign), `|v|^2` not a normal finite
//! number, `|w|` not finite; exp: `|v|^2` outside `[MIN_POSITIVE, 10.24)` (the scalar's
//! double-length path); Euler to quaternion: a half angle beyond `2^20` or not finite).
//!
//! Bits: Euler extraction and log (f64), and Euler extraction (f32, which the scalar also
//! computes in f64) are the scalar results bit for bit; exp, Euler to quaternion (their
//! `sin_cos` is not libm's) and f32 log, exp and Euler to quaternion (rounded once from f64)
//! are within a few eps of them and within 4 eps of the reference (tests/batch.rs,
//! tests/batch_accuracy.rs).
#![allow(unsafe_code)]

use super::*;
use crate::spatial::atan::{AT, BASE};
use crate::{EulerAngles, EulerConvention, Frame};
use core::arch::x86_64::*;

type V = __m256d;

// ---- Lane helpers (every one needs only AVX2 and FMA, which its callers have) ----

#[inline]
#[target_feature(enable = "avx2,fma")]
fn splat(x: f64) -> V {
    _mm256_set1_pd(x)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn div(a: V, b: V) -> V {
    _mm256_div_pd(a, b)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn fma(a: V, b: V, c: V) -> V {
    _mm256_fmadd_pd(a, b, c)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn fnma(a: V, b: V, c: V) -> V {
    _mm256_fnmadd_pd(a, b, c)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn and(a: V, b: V) -> V {
    _mm256_and_pd(a, b)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn or(a: V, b: V) -> V {
    _mm256_or_pd(a, b)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn xor(a: V, b: V) -> V {
    _mm256_xor_pd(a, b)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn abs(x: V) -> V {
    _mm256_andnot_pd(splat(-0.0), x)
}
/// `-x` (the sign bit flipped: what scalar negation does).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn neg(x: V) -> V {
    xor(x, splat(-0.0))
}
/// `if m { a } else { b }` per lane (`m` a comparison mask).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn sel(m: V, a: V, b: V) -> V {
    _mm256_blendv_pd(b, a, m)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn gt(a: V, b: V) -> V {
    _mm256_cmp_pd::<_CMP_GT_OQ>(a, b)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn ge(a: V, b: V) -> V {
    _mm256_cmp_pd::<_CMP_GE_OQ>(a, b)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn lt(a: V, b: V) -> V {
    _mm256_cmp_pd::<_CMP_LT_OQ>(a, b)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn le(a: V, b: V) -> V {
    _mm256_cmp_pd::<_CMP_LE_OQ>(a, b)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn eq(a: V, b: V) -> V {
    _mm256_cmp_pd::<_CMP_EQ_OQ>(a, b)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn ne(a: V, b: V) -> V {
    _mm256_cmp_pd::<_CMP_NEQ_OQ>(a, b)
}
/// `v` where the mask `m` is set, else 0, as 64-bit integers.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn mask_bits(m: V, v: i64) -> __m256i {
    _mm256_and_si256(_mm256_castpd_si256(m), _mm256_set1_epi64x(v))
}
/// The lanes whose mask is false, as bits.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn failed(ok: V) -> u32 {
    (!_mm256_movemask_pd(ok) & 0xf) as u32
}

// The base angles flattened for the gather: index `6 [x < 0] + 3 [above the diagonal] + j`.
static BASE_HI: [f64; 12] = flat_base(false);
static BASE_LO: [f64; 12] = flat_base(true);

const fn flat_base(lo: bool) -> [f64; 12] {
    let mut t = [0.0; 12];
    let mut k = 0;
    while k < 12 {
        let (h, l) = BASE[k / 6][k % 6];
        t[k] = if lo { l } else { h };
        k += 1;
    }
    t
}

/// `c + atan(num / den)`: the scalar `atan2`'s division, polynomial and sum (fdlibm's).
///
/// # Safety
/// The CPU has AVX2 and FMA.
#[inline(always)]
unsafe fn atan_tail(num: V, den: V, c_hi: V, c_lo: V) -> V {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        let t = div(num, den);
        let z = mul(t, t);
        let w = mul(z, z);
        // No closures in these always-inlined functions: a closure lacks the target features,
        // so its intrinsics would stay calls.
        let c: [V; 11] = [
            splat(AT[0]),
            splat(AT[1]),
            splat(AT[2]),
            splat(AT[3]),
            splat(AT[4]),
            splat(AT[5]),
            splat(AT[6]),
            splat(AT[7]),
            splat(AT[8]),
            splat(AT[9]),
            splat(AT[10]),
        ];
        let s1 = mul(
            z,
            add(
                c[0],
                mul(
                    w,
                    add(
                        c[2],
                        mul(
                            w,
                            add(c[4], mul(w, add(c[6], mul(w, add(c[8], mul(w, c[10])))))),
                        ),
                    ),
                ),
            ),
        );
        let s2 = mul(
            w,
            add(
                c[1],
                mul(
                    w,
                    add(c[3], mul(w, add(c[5], mul(w, add(c[7], mul(w, c[9])))))),
                ),
            ),
        );
        sub(c_hi, sub(sub(mul(t, add(s1, s2)), c_lo), t))
    }
}

/// [`atan2_pd`] for arguments with a clear sign bit (`+0` or positive, finite), as the log's
/// and the proper middle angle's: the same operations where the signs are known (its bits),
/// the base angle chosen by blends from the six first-quadrant entries (no gather).
///
/// # Safety
/// The CPU has AVX2 and FMA.
#[inline(always)]
pub(super) unsafe fn atan2_q1_pd(y: V, x: V) -> V {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        let zero = _mm256_setzero_pd();
        let swap = gt(y, x);
        let (n, d) = (sel(swap, x, y), sel(swap, y, x));
        let d = sel(eq(d, zero), splat(1.0), d);
        let k = sel(gt(d, splat(1e300)), splat(0.003_906_25), splat(1.0));
        let (n, d) = (mul(n, k), mul(d, k));
        let hi = ge(n, mul(splat(0.6875), d));
        let mid = ge(n, mul(splat(0.4375), d));
        let num = sel(mid, sel(hi, sub(n, d), sub(add(n, n), d)), n);
        let den = sel(mid, sel(hi, add(n, d), add(add(d, d), n)), d);
        // Row 0 of the table (x >= 0), entry j + 3 swap; y >= 0 flips no base.
        let b = BASE[0];
        let (t0, t1, t2) = (
            (splat(b[0].0), splat(b[0].1)),
            (splat(b[1].0), splat(b[1].1)),
            (splat(b[2].0), splat(b[2].1)),
        );
        let (u0, u1, u2) = (
            (splat(b[3].0), splat(b[3].1)),
            (splat(b[4].0), splat(b[4].1)),
            (splat(b[5].0), splat(b[5].1)),
        );
        let b0 = (sel(swap, u0.0, t0.0), sel(swap, u0.1, t0.1));
        let b1 = (sel(swap, u1.0, t1.0), sel(swap, u1.1, t1.1));
        let b2 = (sel(swap, u2.0, t2.0), sel(swap, u2.1, t2.1));
        let c_hi = sel(mid, sel(hi, b2.0, b1.0), b0.0);
        let c_lo = sel(mid, sel(hi, b2.1, b1.1), b0.1);
        // Above the diagonal t's sign flips (pi/2 - a); x and y flip nothing.
        let num = xor(num, and(swap, splat(-0.0)));
        atan_tail(num, den, c_hi, c_lo)
    }
}

/// `atan2(y, x)` per lane for finite arguments: the scalar `atan2` (spatial/atan.rs) step for
/// step, so its bits (within 1.5 ulp; 0.75 eps absolute in the first quadrant). Non-finite
/// lanes give some value (the scalar calls libm there): callers mask them out.
///
/// # Safety
/// The CPU has AVX2 and FMA (the callers are `#[target_feature]` kernels or hold an
/// [`Avx2`] token). Inlined always, so that the kernels get it whole.
#[inline(always)]
pub(super) unsafe fn atan2_pd(y: V, x: V) -> V {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need, but for the
    // gathers' reads, in bounds (below).
    unsafe {
        let zero = _mm256_setzero_pd();
        let sign = splat(-0.0);
        let (ay, ax) = (abs(y), abs(x));
        let swap = gt(ay, ax);
        let (n, d) = (sel(swap, ax, ay), sel(swap, ay, ax));
        let d = sel(eq(d, zero), splat(1.0), d);
        let k = sel(gt(d, splat(1e300)), splat(0.003_906_25), splat(1.0));
        let (n, d) = (mul(n, k), mul(d, k));
        let hi = ge(n, mul(splat(0.6875), d));
        let mid = ge(n, mul(splat(0.4375), d));
        let num = sel(mid, sel(hi, sub(n, d), sub(add(n, n), d)), n);
        let den = sel(mid, sel(hi, add(n, d), add(add(d, d), n)), d);
        // The table index j + 3 swap + 6 [x < 0] from the all-ones masks.

        let xneg = _mm256_cmpgt_epi64(_mm256_setzero_si256(), _mm256_castpd_si256(x));
        let idx = _mm256_add_epi64(
            _mm256_add_epi64(mask_bits(hi, 1), mask_bits(mid, 1)),
            _mm256_add_epi64(
                mask_bits(swap, 3),
                _mm256_and_si256(xneg, _mm256_set1_epi64x(6)),
            ),
        );
        // The gathers are in bounds: every lane of `idx` is a sum of 0 or 1, 0 or 1, 0 or 3 and
        // 0 or 6, at most 11, inside the 12-entry tables; they read nothing else.
        let (c_hi, c_lo) = (
            _mm256_i64gather_pd::<8>(BASE_HI.as_ptr(), idx),
            _mm256_i64gather_pd::<8>(BASE_LO.as_ptr(), idx),
        );
        // The scalar's sign factors as sign-bit flips (multiplying by -1 flips the sign bit, also
        // of a zero).
        let ysgn = and(y, sign);
        let flip = xor(xor(and(swap, sign), and(x, sign)), ysgn);
        let num = xor(num, flip);
        let (c_hi, c_lo) = (xor(c_hi, ysgn), xor(c_lo, ysgn));
        atan_tail(num, den, c_hi, c_lo)
    }
}

/// `(sin r, cos r)` for `|r| <= pi/4` to about `2^-33` relative: fdlibm's float kernels,
/// evaluated in f64 as they are there (FreeBSD msun k_sinf.c, `|sin(x)/x - s(x)| < 2^-37.5`, and
/// k_cosf.c, `|cos(x) - c(x)| < 2^-34.1`), for results that are rounded to f32 (0.002 ulp of f32
/// on top of the one rounding).
///
/// # Safety
/// The CPU has AVX2 and FMA.
#[inline(always)]
unsafe fn kernels_for_f32(r: V) -> (V, V) {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        let z = mul(r, r);
        let w = mul(z, z);
        let s = mul(z, r);
        let sr = fma(
            z,
            splat(2.718_311_493_989_822e-6),
            splat(-1.983_933_483_609_663_2e-4),
        );
        let sin_r = fma(
            mul(s, w),
            sr,
            fma(
                s,
                fma(
                    z,
                    splat(8.333_329_385_889_463e-3),
                    splat(-1.666_666_664_162_652_4e-1),
                ),
                r,
            ),
        );
        let cr = fma(
            z,
            splat(2.439_044_879_627_741e-5),
            splat(-1.388_676_377_460_993e-3),
        );
        let cos_r = fma(
            mul(w, z),
            cr,
            fma(
                w,
                splat(4.166_662_332_373_906e-2),
                fma(z, splat(-4.999_999_972_510_31e-1), splat(1.0)),
            ),
        );
        (sin_r, cos_r)
    }
}

/// Largest `|x|` that [`sin_cos_pd`] takes (see the module docs).
pub(super) const SIN_COS_BOUND: f64 = 1_048_576.0;

/// `(sin x, cos x)` per lane for `|x| <= SIN_COS_BOUND`, within 2 ulp (module docs).
///
/// # Safety
/// The CPU has AVX2 and FMA (the callers are `#[target_feature]` kernels or hold an
/// [`Avx2`] token). Inlined always, so that the kernels get it whole.
#[inline(always)]
pub(super) unsafe fn sin_cos_pd<const FOR_F32: bool>(x: V) -> (V, V) {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        // pi/2 = P1 + P2 + P3 (+ 5.6e-50), from a 120-digit pi.
        const P1: f64 = core::f64::consts::FRAC_PI_2;
        const P2: f64 = 6.123_233_995_736_766e-17;
        const P3: f64 = -1.497_384_904_859_169_8e-33;
        // 1.5 2^52: adding it rounds to an integer (to nearest, even) below 2^51, left in the low
        // bits of the sum, whose two lowest are n mod 4 (1.5 2^52 is a multiple of 4).
        const MAGIC: f64 = 6_755_399_441_055_744.0;
        let t = add(mul(x, splat(core::f64::consts::FRAC_2_PI)), splat(MAGIC));
        let n = sub(t, splat(MAGIC));
        let r = fnma(n, splat(P1), x);
        let r = fnma(n, splat(P2), r);
        // For f32 results the third part is below the need (as the shorter kernels' error).
        let r = if FOR_F32 { r } else { fnma(n, splat(P3), r) };
        let (sin_r, cos_r) = if FOR_F32 {
            kernels_for_f32(r)
        } else {
            // fdlibm's kernels with the tail y = 0 (FreeBSD msun k_sin.c, k_cos.c), Horner steps fused.
            let z = mul(r, r);
            let w = mul(z, z);
            let sr = fma(
                mul(z, w),
                fma(
                    z,
                    splat(1.589_690_995_211_55e-10),
                    splat(-2.505_076_025_340_686_3e-8),
                ),
                fma(
                    z,
                    fma(
                        z,
                        splat(2.755_731_370_707_006_8e-6),
                        splat(-1.984_126_982_985_795e-4),
                    ),
                    splat(8.333_333_333_322_49e-3),
                ),
            );
            let v = mul(z, r);
            let sin_r = fma(v, fma(z, sr, splat(-1.666_666_666_666_663_2e-1)), r);
            let cr = fma(
                z,
                fma(
                    z,
                    fma(
                        z,
                        splat(2.480_158_728_947_673e-5),
                        splat(-1.388_888_888_887_411e-3),
                    ),
                    splat(4.166_666_666_666_66e-2),
                ),
                mul(
                    mul(w, w),
                    fma(
                        z,
                        fma(
                            z,
                            splat(-1.135_964_755_778_819_5e-11),
                            splat(2.087_572_321_298_175e-9),
                        ),
                        splat(-2.755_731_435_139_066_3e-7),
                    ),
                ),
            );
            let hz = mul(splat(0.5), z);
            let one = splat(1.0);
            let wc = sub(one, hz);
            // w + (((1 - w) - hz) + z r): the rounding of 1 - hz recovered (k_cos.c).
            let cos_r = add(wc, fma(z, cr, sub(sub(one, wc), hz)));
            (sin_r, cos_r)
        };
        // Quadrant n mod 4: odd swaps sin and cos; sin is negated for 2, 3; cos for 1, 2.
        let ti = _mm256_castpd_si256(t);
        let odd = _mm256_castsi256_pd(_mm256_slli_epi64::<63>(ti));
        let s_neg = and(
            _mm256_castsi256_pd(_mm256_slli_epi64::<62>(ti)),
            splat(-0.0),
        );
        let c_neg = and(
            _mm256_castsi256_pd(_mm256_slli_epi64::<62>(_mm256_add_epi64(
                ti,
                _mm256_set1_epi64x(1),
            ))),
            splat(-0.0),
        );
        let s = _mm256_blendv_pd(sin_r, cos_r, odd);
        let c = _mm256_blendv_pd(cos_r, sin_r, odd);
        // sin(+-0) = +-0 (the reduction's last step and r + v p turn -0 into +0).
        let s = sel(eq(x, _mm256_setzero_pd()), x, xor(s, s_neg));
        (s, xor(c, c_neg))
    }
}

/// `angle` folded into `(-PI, PI]` as the scalar `wrap_angle` (spatial/euler/mod.rs).
///
/// # Safety
/// The CPU has AVX2 and FMA (the callers are `#[target_feature]` kernels or hold an
/// [`Avx2`] token). Inlined always, so that the kernels get it whole.
#[inline(always)]
unsafe fn wrap_pd(angle: V) -> V {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        let pi = splat(core::f64::consts::PI);
        let (hi, lo) = (
            splat(2.0 * core::f64::consts::PI),
            splat(2.0 * <f64 as Real>::PI_LO),
        );
        let r = sel(
            gt(angle, pi),
            sub(sub(angle, hi), lo),
            sel(le(angle, neg(pi)), add(add(angle, hi), lo), angle),
        );
        sel(or(gt(r, pi), le(r, neg(pi))), pi, r)
    }
}

/// The f32 `wrap_angle`.
///
/// # Safety
/// The CPU has AVX2 and FMA (the callers are `#[target_feature]` kernels or hold an
/// [`Avx2`] token). Inlined always, so that the kernels get it whole.
#[inline(always)]
unsafe fn wrap_ps(angle: __m256) -> __m256 {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        let pi = _mm256_set1_ps(core::f32::consts::PI);
        let npi = _mm256_set1_ps(-core::f32::consts::PI);
        let hi = _mm256_set1_ps(2.0 * core::f32::consts::PI);
        let lo = _mm256_set1_ps(2.0 * <f32 as Real>::PI_LO);
        let up = _mm256_sub_ps(_mm256_sub_ps(angle, hi), lo);
        let down = _mm256_add_ps(_mm256_add_ps(angle, hi), lo);
        let r = _mm256_blendv_ps(
            _mm256_blendv_ps(angle, down, _mm256_cmp_ps::<_CMP_LE_OQ>(angle, npi)),
            up,
            _mm256_cmp_ps::<_CMP_GT_OQ>(angle, pi),
        );
        let out = _mm256_or_ps(
            _mm256_cmp_ps::<_CMP_GT_OQ>(r, pi),
            _mm256_cmp_ps::<_CMP_LE_OQ>(r, npi),
        );
        _mm256_blendv_ps(r, pi, out)
    }
}

/// `pow2_recip` of positive normal values below `2^1023`: `2^-e` for `x` in `[2^e, 2^(e+1))`,
/// from the exponent bits (the scalar's, whose clamp does not act there).
///
/// # Safety
/// The CPU has AVX2 and FMA (the callers are `#[target_feature]` kernels or hold an
/// [`Avx2`] token). Inlined always, so that the kernels get it whole.
#[inline(always)]
unsafe fn pow2_recip_pd(x: V) -> V {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        let e = _mm256_srli_epi64::<52>(_mm256_castpd_si256(x));
        let b = _mm256_sub_epi64(_mm256_set1_epi64x(2046), e);
        _mm256_castsi256_pd(_mm256_slli_epi64::<52>(b))
    }
}

// ---- Quaternion to Euler angles ----

/// A convention as the scalar extraction (`Solutions::of_quaternion`) uses it.
#[derive(Clone, Copy)]
struct FromCfg {
    i: usize,
    j: usize,
    k: usize,
    proper: bool,
    sign: f64,
    negate_third: bool,
    intrinsic: bool,
}

impl FromCfg {
    fn new(c: EulerConvention) -> Self {
        let [i, j, k0] = c.extrinsic_axes();
        let proper = i == k0;
        let sign = if (i + 1) % 3 == j { 1.0 } else { -1.0 };
        FromCfg {
            i,
            j,
            k: if proper { 3 - i - j } else { k0 },
            proper,
            sign,
            negate_third: !proper && sign < 0.0,
            intrinsic: c.frame == Frame::Intrinsic,
        }
    }
}

/// The canonical angles of four quaternions (`[w, x, y, z]` lanes) with the default lock
/// policy, as `Solutions::of_quaternion` and `outer_angles` compute them away from a lock, and
/// the lanes that need the scalar function (module docs).
///
/// # Safety
/// The CPU has AVX2 and FMA (the callers are `#[target_feature]` kernels or hold an
/// [`Avx2`] token). Inlined always, so that the kernels get it whole.
#[inline(always)]
unsafe fn euler_core(q: [V; 4], c: FromCfg) -> ([V; 3], u32) {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        let [w, x, y, z] = q;
        let v = [x, y, z];
        let vk = mul(v[c.k], splat(c.sign));
        let (a, b, cc, d) = if c.proper {
            (w, v[c.i], v[c.j], vk)
        } else {
            (
                sub(w, v[c.j]),
                add(v[c.i], vk),
                add(v[c.j], w),
                sub(vk, v[c.i]),
            )
        };
        let s_ab = add(mul(a, a), mul(b, b));
        let s_cd = add(mul(cc, cc), mul(d, d));
        let (tiny, huge) = (
            splat(f64::MIN_POSITIVE / f64::EPSILON),
            splat(f64::from_bits(2023 << 52)),
        );
        let ok = and(
            and(ge(s_ab, tiny), le(s_ab, huge)),
            and(ge(s_cd, tiny), le(s_cd, huge)),
        );
        let (r_ab, r_cd) = (_mm256_sqrt_pd(s_ab), _mm256_sqrt_pd(s_cd));
        let two = splat(2.0);
        let middle = if c.proper {
            mul(two, atan2_q1_pd(r_cd, r_ab))
        } else {
            mul(two, atan2_pd(sub(r_cd, r_ab), add(r_cd, r_ab)))
        };
        // outer_angles away from the lock: each pair scaled by a power of two to a largest
        // component in [1, 2), then one atan2 of each product phasor.
        let p_ab = pow2_recip_pd(_mm256_max_pd(abs(a), abs(b)));
        let p_cd = pow2_recip_pd(_mm256_max_pd(abs(cc), abs(d)));
        let (a, b, cc, d) = (mul(a, p_ab), mul(b, p_ab), mul(cc, p_cd), mul(d, p_cd));
        let first = atan2_pd(sub(mul(b, cc), mul(a, d)), add(mul(a, cc), mul(b, d)));
        let third = atan2_pd(add(mul(b, cc), mul(a, d)), sub(mul(a, cc), mul(b, d)));
        let third = if c.negate_third { neg(third) } else { third };
        let (first, third) = if c.intrinsic {
            (third, first)
        } else {
            (first, third)
        };
        ([wrap_pd(first), middle, wrap_pd(third)], failed(ok))
    }
}

/// The two f64 halves (elements 0-3, 4-7) of eight f32 lanes, exactly.
///
/// # Safety
/// The CPU has AVX2 and FMA (the callers are `#[target_feature]` kernels or hold an
/// [`Avx2`] token). Inlined always, so that the kernels get it whole.
#[inline(always)]
unsafe fn widen(x: __m256) -> [V; 2] {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        [
            _mm256_cvtps_pd(_mm256_castps256_ps128(x)),
            _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(x)),
        ]
    }
}

/// Eight f64 lanes (two halves) rounded to f32 once each, in order.
///
/// # Safety
/// The CPU has AVX2 and FMA (the callers are `#[target_feature]` kernels or hold an
/// [`Avx2`] token). Inlined always, so that the kernels get it whole.
#[inline(always)]
unsafe fn narrow(lo: V, hi: V) -> __m256 {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe { _mm256_set_m128(_mm256_cvtpd_ps(hi), _mm256_cvtpd_ps(lo)) }
}

// ---- Log ----

/// `RotationVector::from_quaternion` on four lanes away from its special cases (module docs).
///
/// # Safety
/// The CPU has AVX2 and FMA (the callers are `#[target_feature]` kernels or hold an
/// [`Avx2`] token). Inlined always, so that the kernels get it whole.
#[inline(always)]
unsafe fn log_core([w, x, y, z]: [V; 4]) -> ([V; 3], u32) {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        let zero = _mm256_setzero_pd();
        let s = add(add(mul(x, x), mul(y, y)), mul(z, z));
        let aw = abs(w);
        let big = splat(f64::MAX);
        let ok = and(
            and(ne(w, zero), le(aw, big)),
            and(ge(s, splat(f64::MIN_POSITIVE)), le(s, big)),
        );
        let n = _mm256_sqrt_pd(s);
        let k = div(mul(splat(2.0), atan2_q1_pd(n, aw)), n);
        let k = mul(k, sel(lt(w, zero), splat(-1.0), splat(1.0)));
        // `+ 0` turns -0 into +0, as the scalar.
        (
            [
                add(mul(x, k), zero),
                add(mul(y, k), zero),
                add(mul(z, k), zero),
            ],
            failed(ok),
        )
    }
}

// ---- Exp ----

/// `RotationVector::to_quaternion`'s short path (`|v|^2 < 10.24`) on four lanes.
///
/// # Safety
/// The CPU has AVX2 and FMA (the callers are `#[target_feature]` kernels or hold an
/// [`Avx2`] token). Inlined always, so that the kernels get it whole.
#[inline(always)]
unsafe fn exp_core<const FOR_F32: bool>([x, y, z]: [V; 3]) -> ([V; 4], u32) {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        let s2 = add(add(mul(x, x), mul(y, y)), mul(z, z));
        let ok = and(lt(s2, splat(10.24)), ge(s2, splat(f64::MIN_POSITIVE)));
        let t = _mm256_sqrt_pd(s2);
        let r = div(splat(1.0), t);
        let (s, c) = sin_cos_pd::<FOR_F32>(mul(t, splat(0.5)));
        let k = mul(s, r);
        ([c, mul(x, k), mul(y, k), mul(z, k)], failed(ok))
    }
}

// ---- Euler angles to quaternion ----

/// A convention as `EulerAngles::to_quaternion` uses it: the intrinsic product
/// `e_i(a) e_j(b) e_k(c)` of the angles `order`.
#[derive(Clone, Copy)]
struct ToCfg {
    i: usize,
    j: usize,
    proper: bool,
    order: [usize; 3],
    sign: f64,
}

impl ToCfg {
    fn new(c: EulerConvention) -> Self {
        let ax = c.sequence.axes().map(|a| a.index());
        let (i, j, k, order) = match c.frame {
            Frame::Intrinsic => (ax[0], ax[1], ax[2], [0, 1, 2]),
            Frame::Extrinsic => (ax[2], ax[1], ax[0], [2, 1, 0]),
        };
        ToCfg {
            i,
            j,
            proper: i == k,
            order,
            sign: if (i + 1) % 3 == j { 1.0 } else { -1.0 },
        }
    }
}

/// `EulerAngles::to_quaternion` on four lanes of angle triples.
///
/// # Safety
/// The CPU has AVX2 and FMA (the callers are `#[target_feature]` kernels or hold an
/// [`Avx2`] token). Inlined always, so that the kernels get it whole.
#[inline(always)]
unsafe fn to_quat_core<const FOR_F32: bool>(angles: [V; 3], c: ToCfg) -> ([V; 4], u32) {
    // SAFETY: the contract: AVX2 and FMA are all that these operations need.
    unsafe {
        let bound = splat(2.0 * SIN_COS_BOUND);
        let ok = and(
            le(abs(angles[0]), bound),
            and(le(abs(angles[1]), bound), le(abs(angles[2]), bound)),
        );
        let [a, b, cc] = [angles[c.order[0]], angles[c.order[1]], angles[c.order[2]]];
        let h = splat(0.5);
        let (sa, ca) = sin_cos_pd::<FOR_F32>(mul(a, h));
        let (sb, cb) = sin_cos_pd::<FOR_F32>(mul(b, h));
        let (sc, ccos) = sin_cos_pd::<FOR_F32>(mul(cc, h));
        let s = splat(c.sign);
        let (w, x, y, z) = if c.proper {
            let (cp, sp) = (
                sub(mul(ca, ccos), mul(sa, sc)),
                add(mul(ca, sc), mul(sa, ccos)),
            );
            let (cm, sm) = (
                add(mul(ca, ccos), mul(sa, sc)),
                sub(mul(sa, ccos), mul(ca, sc)),
            );
            (mul(cb, cp), mul(cb, sp), mul(sb, cm), mul(sb, sm))
        } else {
            let sc = mul(sc, s);
            let (cacb, sasb, sacb, casb) = (mul(ca, cb), mul(sa, sb), mul(sa, cb), mul(ca, sb));
            (
                sub(mul(cacb, ccos), mul(sasb, sc)),
                add(mul(sacb, ccos), mul(casb, sc)),
                sub(mul(casb, ccos), mul(sacb, sc)),
                add(mul(cacb, sc), mul(sasb, ccos)),
            )
        };
        let mut v = [x; 3];
        v[c.i] = x;
        v[c.j] = y;
        v[3 - c.i - c.j] = mul(z, s);
        ([w, v[0], v[1], v[2]], failed(ok))
    }
}

// ---- The kernels: whole groups of four (f64) or eight (f32) elements, two groups an
// iteration (each group is one long dependent chain of square roots, divisions and
// polynomials: two side by side keep the units busy), the special lanes recomputed by the
// scalar function out of line, the tail by the scalar function. ----

/// Runs the block `group` with `k` bound to each of `groups` group indices (it computes and
/// stores group `k` of `per` elements and gives its special lanes as bits), two an iteration,
/// and `fix` with `at` and `s` bound to a first element and lanes where some lane is special;
/// gives the number of elements done. A macro, so that the group's code is inlined into the
/// kernel (a closure was not, and re-broadcast its constants at every call).
macro_rules! run_groups {
    ($groups:expr, $per:expr, |$k:ident| $group:block, |$at:ident, $s:ident| $fix:expr) => {{
        let (groups, per): (usize, usize) = ($groups, $per);
        let mut g = 0;
        while g + 2 <= groups {
            let s0: u32 = {
                let $k = g;
                $group
            };
            let s1: u32 = {
                let $k = g + 1;
                $group
            };
            if s0 | s1 != 0 {
                let ($at, $s) = (per * g, s0 | s1 << per);
                $fix;
            }
            g += 2;
        }
        if g < groups {
            let s: u32 = {
                let $k = g;
                $group
            };
            if s != 0 {
                let ($at, $s) = (per * g, s);
                $fix;
            }
        }
        per * groups
    }};
}

/// `dst[at + l] = f(src[at + l])` for each bit `l` set in `special` (the scalar function for
/// the lanes that need it).
///
/// # Safety
/// Those elements are in `src`, and `dst` points to at least as many writable `O`s.
#[cold]
#[inline(never)]
unsafe fn fix<I: Copy, O>(src: &[I], dst: *mut O, at: usize, special: u32, f: impl Fn(I) -> O) {
    for l in 0..32 {
        if special >> l & 1 != 0 {
            // SAFETY: the contract.
            unsafe { dst.add(at + l).write_unaligned(f(src[at + l])) }
        }
    }
}

// In each kernel below, the element types are `repr(C)` (or arrays) of 3 or 4 scalars, so
// group `k < n / N` of `N` elements reads and writes scalars `3 N k .. 3 N (k + 1) <= 3 n` or
// `4 N k .. 4 N (k + 1) <= 4 n` of slices of `n` elements; `fix` writes elements below
// `N (k + 2) <= n` of the output (a unique borrow, written only through its pointer until
// the tail). That is the proof of every raw load and store in them.

/// f64: angles stored as four `[f64; 3]` (the points' layout).
#[target_feature(enable = "avx2,fma")]
fn euler_from_quat_f64(qs: &[UnitQuaternion<f64>], conv: EulerConvention, out: &mut [[f64; 3]]) {
    let n = qs.len().min(out.len());
    let c = FromCfg::new(conv);
    let (qp, o) = (qs.as_ptr().cast::<f64>(), out.as_mut_ptr());
    let op = o.cast::<f64>();
    let scalar = |q| EulerAngles::from_quaternion(q, conv).angles();
    let done = run_groups!(
        n / 4,
        4,
        |k| {
            // SAFETY: in bounds (above); this function has AVX2 and FMA.
            unsafe {
                let (angles, special) = euler_core(load_quats4(qp, 16 * k), c);
                store_points4::<false>(op, 12 * k, angles);
                special
            }
        },
        // SAFETY: in bounds (above).
        |at, s| unsafe { fix(qs, o, at, s, scalar) }
    );
    for i in done..n {
        out[i] = scalar(qs[i]);
    }
}

/// f32: each half of eight computed in f64 as the scalar f32 extraction does (then rounded
/// once and wrapped: its `narrowed`), so its bits.
#[target_feature(enable = "avx2,fma")]
fn euler_from_quat_f32(qs: &[UnitQuaternion<f32>], conv: EulerConvention, out: &mut [[f32; 3]]) {
    let n = qs.len().min(out.len());
    let c = FromCfg::new(conv);
    let (qp, o) = (qs.as_ptr().cast::<f32>(), out.as_mut_ptr());
    let op = o.cast::<f32>();
    let scalar = |q| EulerAngles::from_quaternion(q, conv).angles();
    let done = run_groups!(
        n / 8,
        8,
        |k| {
            // SAFETY: in bounds (above); this function has AVX2 and FMA.
            unsafe {
                let h = <__m256 as Lanes>::load_quats(qp, 32 * k).map(|v| widen(v));
                let (a0, s0) = euler_core([h[0][0], h[1][0], h[2][0], h[3][0]], c);
                let (a1, s1) = euler_core([h[0][1], h[1][1], h[2][1], h[3][1]], c);
                let m = narrow(a0[1], a1[1]);
                let angles = [
                    wrap_ps(narrow(a0[0], a1[0])),
                    if c.proper { m } else { wrap_ps(m) },
                    wrap_ps(narrow(a0[2], a1[2])),
                ];
                <__m256 as Lanes>::store_points::<false>(op, 24 * k, angles);
                s0 | s1 << 4
            }
        },
        // SAFETY: in bounds (above).
        |at, s| unsafe { fix(qs, o, at, s, scalar) }
    );
    for i in done..n {
        out[i] = scalar(qs[i]);
    }
}

#[target_feature(enable = "avx2,fma")]
fn log_f64(qs: &[UnitQuaternion<f64>], out: &mut [Vector3<f64>]) {
    let n = qs.len().min(out.len());
    let (qp, o) = (qs.as_ptr().cast::<f64>(), out.as_mut_ptr());
    let op = o.cast::<f64>();
    let done = run_groups!(
        n / 4,
        4,
        |k| {
            // SAFETY: in bounds (above); this function has AVX2 and FMA.
            unsafe {
                let (v, special) = log_core(load_quats4(qp, 16 * k));
                store_points4::<false>(op, 12 * k, v);
                special
            }
        },
        // SAFETY: in bounds (above).
        |at, s| unsafe { fix(qs, o, at, s, |q| q.log()) }
    );
    for i in done..n {
        out[i] = qs[i].log();
    }
}

/// f32: computed in f64 and rounded once.
#[target_feature(enable = "avx2,fma")]
fn log_f32(qs: &[UnitQuaternion<f32>], out: &mut [Vector3<f32>]) {
    let n = qs.len().min(out.len());
    let (qp, o) = (qs.as_ptr().cast::<f32>(), out.as_mut_ptr());
    let op = o.cast::<f32>();
    let done = run_groups!(
        n / 8,
        8,
        |k| {
            // SAFETY: in bounds (above); this function has AVX2 and FMA.
            unsafe {
                let h = <__m256 as Lanes>::load_quats(qp, 32 * k).map(|v| widen(v));
                let (v0, s0) = log_core([h[0][0], h[1][0], h[2][0], h[3][0]]);
                let (v1, s1) = log_core([h[0][1], h[1][1], h[2][1], h[3][1]]);
                let v = [0, 1, 2].map(|j| narrow(v0[j], v1[j]));
                <__m256 as Lanes>::store_points::<false>(op, 24 * k, v);
                s0 | s1 << 4
            }
        },
        // SAFETY: in bounds (above).
        |at, s| unsafe { fix(qs, o, at, s, |q| q.log()) }
    );
    for i in done..n {
        out[i] = qs[i].log();
    }
}

#[target_feature(enable = "avx2,fma")]
fn exp_f64(vs: &[Vector3<f64>], out: &mut [UnitQuaternion<f64>]) {
    let n = vs.len().min(out.len());
    let (vp, o) = (vs.as_ptr().cast::<f64>(), out.as_mut_ptr());
    let op = o.cast::<f64>();
    let done = run_groups!(
        n / 4,
        4,
        |k| {
            // SAFETY: in bounds (above); this function has AVX2 and FMA.
            unsafe {
                let (q, special) = exp_core::<false>(load_points4(vp, 12 * k));
                store_quats4::<false>(op, 16 * k, q);
                special
            }
        },
        // SAFETY: in bounds (above).
        |at, s| unsafe { fix(vs, o, at, s, UnitQuaternion::exp) }
    );
    for i in done..n {
        out[i] = UnitQuaternion::exp(vs[i]);
    }
}

/// f32: computed in f64 and rounded once.
#[target_feature(enable = "avx2,fma")]
fn exp_f32(vs: &[Vector3<f32>], out: &mut [UnitQuaternion<f32>]) {
    let n = vs.len().min(out.len());
    let (vp, o) = (vs.as_ptr().cast::<f32>(), out.as_mut_ptr());
    let op = o.cast::<f32>();
    let done = run_groups!(
        n / 8,
        8,
        |k| {
            // SAFETY: in bounds (above); this function has AVX2 and FMA.
            unsafe {
                let h = <__m256 as Lanes>::load_points(vp, 24 * k).map(|v| widen(v));
                let (q0, s0) = exp_core::<true>([h[0][0], h[1][0], h[2][0]]);
                let (q1, s1) = exp_core::<true>([h[0][1], h[1][1], h[2][1]]);
                let q = [0, 1, 2, 3].map(|j| narrow(q0[j], q1[j]));
                <__m256 as Lanes>::store_quats::<false>(op, 32 * k, q);
                s0 | s1 << 4
            }
        },
        // SAFETY: in bounds (above).
        |at, s| unsafe { fix(vs, o, at, s, UnitQuaternion::exp) }
    );
    for i in done..n {
        out[i] = UnitQuaternion::exp(vs[i]);
    }
}

/// f64: angle triples read as four points.
#[target_feature(enable = "avx2,fma")]
fn euler_to_quat_f64(angles: &[[f64; 3]], conv: EulerConvention, out: &mut [UnitQuaternion<f64>]) {
    let n = angles.len().min(out.len());
    let c = ToCfg::new(conv);
    let (ap, o) = (angles.as_ptr().cast::<f64>(), out.as_mut_ptr());
    let op = o.cast::<f64>();
    let scalar = |a| EulerAngles::new(a, conv).to_quaternion();
    let done = run_groups!(
        n / 4,
        4,
        |k| {
            // SAFETY: in bounds (above); this function has AVX2 and FMA.
            unsafe {
                let (q, special) = to_quat_core::<false>(load_points4(ap, 12 * k), c);
                store_quats4::<false>(op, 16 * k, q);
                special
            }
        },
        // SAFETY: in bounds (above).
        |at, s| unsafe { fix(angles, o, at, s, scalar) }
    );
    for i in done..n {
        out[i] = scalar(angles[i]);
    }
}

/// f32: computed in f64 and rounded once.
#[target_feature(enable = "avx2,fma")]
fn euler_to_quat_f32(angles: &[[f32; 3]], conv: EulerConvention, out: &mut [UnitQuaternion<f32>]) {
    let n = angles.len().min(out.len());
    let c = ToCfg::new(conv);
    let (ap, o) = (angles.as_ptr().cast::<f32>(), out.as_mut_ptr());
    let op = o.cast::<f32>();
    let scalar = |a| EulerAngles::new(a, conv).to_quaternion();
    let done = run_groups!(
        n / 8,
        8,
        |k| {
            // SAFETY: in bounds (above); this function has AVX2 and FMA.
            unsafe {
                let h = <__m256 as Lanes>::load_points(ap, 24 * k).map(|v| widen(v));
                let (q0, s0) = to_quat_core::<true>([h[0][0], h[1][0], h[2][0]], c);
                let (q1, s1) = to_quat_core::<true>([h[0][1], h[1][1], h[2][1]], c);
                let q = [0, 1, 2, 3].map(|j| narrow(q0[j], q1[j]));
                <__m256 as Lanes>::store_quats::<false>(op, 32 * k, q);
                s0 | s1 << 4
            }
        },
        // SAFETY: in bounds (above).
        |at, s| unsafe { fix(angles, o, at, s, scalar) }
    );
    for i in done..n {
        out[i] = scalar(angles[i]);
    }
}

// ---- Entry points ----

/// `[[T; 3]]` at a concrete type, if `T` is it.
macro_rules! cast_arrays {
    ($f:ident, $name:ident, $name_mut:ident) => {
        #[inline(always)]
        fn $name<T: Real>(s: &[[T; 3]]) -> Option<&[[$f; 3]]> {
            // SAFETY: `T` is `$f` (same TypeId): the same type, so the cast only renames it.
            is_type::<T, $f>().then(|| unsafe { &*(s as *const [[T; 3]] as *const [[$f; 3]]) })
        }
        #[inline(always)]
        fn $name_mut<T: Real>(s: &mut [[T; 3]]) -> Option<&mut [[$f; 3]]> {
            // SAFETY: as above; the unique borrow is moved into the result.
            is_type::<T, $f>().then(|| unsafe { &mut *(s as *mut [[T; 3]] as *mut [[$f; 3]]) })
        }
    };
}
cast_arrays!(f64, arrays_f64, arrays_f64_mut);
cast_arrays!(f32, arrays_f32, arrays_f32_mut);

impl Avx2 {
    /// Quaternions to Euler angles.
    pub(crate) fn euler_from_quat<T: Real>(
        self,
        qs: &[UnitQuaternion<T>],
        c: EulerConvention,
        out: &mut [[T; 3]],
    ) {
        // SAFETY (each call): `self` exists only if `Avx2::detect` found AVX2 and FMA on this
        // CPU, all that the `#[target_feature]` kernels require.
        if let (Some(q), Some(o)) = (quats_f64(qs), arrays_f64_mut(&mut *out)) {
            unsafe { euler_from_quat_f64(q, c, o) }
        } else if let (Some(q), Some(o)) = (quats_f32(qs), arrays_f32_mut(&mut *out)) {
            unsafe { euler_from_quat_f32(q, c, o) }
        } else {
            for (o, q) in out.iter_mut().zip(qs) {
                *o = EulerAngles::from_quaternion(*q, c).angles();
            }
        }
    }

    /// Euler angles to quaternions.
    pub(crate) fn euler_to_quat<T: Real>(
        self,
        angles: &[[T; 3]],
        c: EulerConvention,
        out: &mut [UnitQuaternion<T>],
    ) {
        // SAFETY (each call): as in `euler_from_quat`.
        if let (Some(a), Some(o)) = (arrays_f64(angles), quats_f64_mut(&mut *out)) {
            unsafe { euler_to_quat_f64(a, c, o) }
        } else if let (Some(a), Some(o)) = (arrays_f32(angles), quats_f32_mut(&mut *out)) {
            unsafe { euler_to_quat_f32(a, c, o) }
        } else {
            for (o, a) in out.iter_mut().zip(angles) {
                *o = EulerAngles::new(*a, c).to_quaternion();
            }
        }
    }

    /// Quaternions to rotation vectors.
    pub(crate) fn log<T: Real>(self, qs: &[UnitQuaternion<T>], out: &mut [Vector3<T>]) {
        // SAFETY (each call): as in `euler_from_quat`.
        if let (Some(q), Some(o)) = (quats_f64(qs), vecs_f64_mut(&mut *out)) {
            unsafe { log_f64(q, o) }
        } else if let (Some(q), Some(o)) = (quats_f32(qs), vecs_f32_mut(&mut *out)) {
            unsafe { log_f32(q, o) }
        } else {
            for (o, q) in out.iter_mut().zip(qs) {
                *o = q.log();
            }
        }
    }

    /// Rotation vectors to quaternions.
    pub(crate) fn exp<T: Real>(self, vs: &[Vector3<T>], out: &mut [UnitQuaternion<T>]) {
        // SAFETY (each call): as in `euler_from_quat`.
        if let (Some(v), Some(o)) = (vecs_f64(vs), quats_f64_mut(&mut *out)) {
            unsafe { exp_f64(v, o) }
        } else if let (Some(v), Some(o)) = (vecs_f32(vs), quats_f32_mut(&mut *out)) {
            unsafe { exp_f32(v, o) }
        } else {
            for (o, v) in out.iter_mut().zip(vs) {
                *o = UnitQuaternion::exp(*v);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lanes(v: V) -> [f64; 4] {
        let mut o = [0.0; 4];
        // SAFETY: `o` holds four doubles.
        unsafe { _mm256_storeu_pd(o.as_mut_ptr(), v) };
        o
    }

    #[target_feature(enable = "avx2,fma")]
    fn atan2_lanes(y: [f64; 4], x: [f64; 4]) -> [f64; 4] {
        // SAFETY: four doubles each.
        let (y, x) = unsafe { (_mm256_loadu_pd(y.as_ptr()), _mm256_loadu_pd(x.as_ptr())) };
        // SAFETY: this function has AVX2 and FMA.
        lanes(unsafe { atan2_pd(y, x) })
    }

    #[target_feature(enable = "avx2,fma")]
    fn atan2_q1_lanes(y: [f64; 4], x: [f64; 4]) -> [f64; 4] {
        // SAFETY: four doubles each; this function has AVX2 and FMA.
        unsafe {
            lanes(atan2_q1_pd(
                _mm256_loadu_pd(y.as_ptr()),
                _mm256_loadu_pd(x.as_ptr()),
            ))
        }
    }

    #[target_feature(enable = "avx2,fma")]
    fn sin_cos_f32_lanes(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
        // SAFETY: four doubles.
        let (s, c) = unsafe { sin_cos_pd::<true>(_mm256_loadu_pd(x.as_ptr())) };
        (lanes(s), lanes(c))
    }

    #[test]
    fn sin_cos_for_f32_within_2_to_the_minus_33() {
        let Some(_) = Avx2::detect() else { return };
        let mut next = xorshift(0xf32f_5eed);
        let mut worst = 0.0f64;
        for k in 0..400_000 {
            // f32 arguments (as the f32 kernels pass them, halved exactly), near multiples of
            // pi/2 too.
            let x = match k % 3 {
                0 => (next() * 2000.0).round() * core::f64::consts::FRAC_PI_2,
                1 => next() * 8.0,
                _ => next() * SIN_COS_BOUND,
            };
            let x = f64::from((if k & 8 != 0 { -x } else { x }) as f32) * 0.5;
            // SAFETY: `detect` found AVX2 and FMA.
            let (s, c) = unsafe { sin_cos_f32_lanes([x; 4]) };
            let (es, ec) = x.sin_cos();
            for (g, e) in [(s[0], es), (c[0], ec)] {
                let rel = (g - e).abs() / e.abs().max(f64::MIN_POSITIVE);
                worst = worst.max(rel);
                assert!(
                    rel <= 2f64.powi(-33),
                    "sin_cos({x}) for f32: {rel:e} relative"
                );
            }
        }
        assert!(worst > 0.0);
    }

    #[target_feature(enable = "avx2,fma")]
    fn sin_cos_lanes(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
        // SAFETY: four doubles.
        let (s, c) = unsafe { sin_cos_pd::<false>(_mm256_loadu_pd(x.as_ptr())) };
        (lanes(s), lanes(c))
    }

    fn xorshift(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Error in ulps of the reference `b` (libm's, within half an ulp of the exact value).
    fn ulps(a: f64, b: f64) -> f64 {
        let ulp = if b == 0.0 {
            f64::MIN_POSITIVE * f64::EPSILON
        } else {
            let e = b.abs().log2().floor();
            2f64.powf(e - 52.0).max(f64::MIN_POSITIVE * f64::EPSILON)
        };
        (a - b).abs() / ulp
    }

    #[test]
    fn atan2_is_the_scalar_bit_for_bit_and_within_its_bound_of_libm() {
        let Some(_) = Avx2::detect() else { return };
        let m = f64::MAX;
        let tiny = f64::MIN_POSITIVE * f64::EPSILON;
        let mut args: Vec<(f64, f64)> = vec![
            (0.0, 0.0),
            (-0.0, 0.0),
            (0.0, -0.0),
            (-0.0, -0.0),
            (1.0, -0.0),
            (-1.0, 0.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (-0.0, 1.0),
            (m, m),
            (-m, 0.5 * m),
            (0.7 * m, -m),
            (1e-310, 3e-310),
            (tiny, 1.0),
            (1.0, tiny),
            (-tiny, -tiny),
            (1e-300, 1e300),
            (1e300, -1e-300),
        ];
        let mut next = xorshift(0x5eed_a7a2);
        for k in 0..400_000 {
            let (mut y, mut x) = (next(), next());
            match k % 6 {
                // The reduction boundaries 7/16, 11/16 and the diagonal, both sides.
                0 => y = x * [0.4375, 0.6875, 1.0][k % 3] * (1.0 + (next() - 0.5) * 1e-14),
                1 => x = y * [0.4375, 0.6875, 1.0][k % 3] * (1.0 + (next() - 0.5) * 1e-14),
                2 => y *= 1e-9,
                3 => x *= 1e-300,
                4 => (y, x) = (y * 1e-310, x * 1e-310),
                _ => {}
            }
            if k & 8 != 0 {
                y = -y;
            }
            if k & 16 != 0 {
                x = -x;
            }
            args.push((y, x));
        }
        let mut worst = 0.0f64;
        for c in args.chunks(4) {
            let mut y = [0.0; 4];
            let mut x = [0.0; 4];
            for (l, &(a, b)) in c.iter().enumerate() {
                (y[l], x[l]) = (a, b);
            }
            // SAFETY: `detect` found AVX2 and FMA.
            let got = unsafe { atan2_lanes(y, x) };
            let (ay, ax) = (y.map(f64::abs), x.map(f64::abs));
            // SAFETY: as above.
            let got_q1 = unsafe { atan2_q1_lanes(ay, ax) };
            for l in 0..c.len() {
                let scalar = crate::spatial::atan::atan2(y[l], x[l]);
                let q1 = crate::spatial::atan::atan2(ay[l], ax[l]);
                assert_eq!(
                    got_q1[l].to_bits(),
                    q1.to_bits(),
                    "atan2({}, {})",
                    ay[l],
                    ax[l]
                );
                assert_eq!(
                    got[l].to_bits(),
                    scalar.to_bits(),
                    "atan2({}, {})",
                    y[l],
                    x[l]
                );
                let u = ulps(got[l], Real::atan2(y[l], x[l]));
                worst = worst.max(u);
                // The scalar's 1.5 ulp from the exact value and libm's 0.5.
                assert!(u <= 2.0, "atan2({}, {}) = {}: {u} ulp", y[l], x[l], got[l]);
            }
        }
        assert!(worst > 0.0);
    }

    #[test]
    fn sin_cos_within_two_ulp_of_libm() {
        let Some(_) = Avx2::detect() else { return };
        let h = core::f64::consts::FRAC_PI_2;
        let mut args: Vec<f64> = vec![
            0.0,
            -0.0,
            5e-324,
            -1e-310,
            1e-20,
            0.5,
            h,
            -h,
            2.0 * h,
            3.0 * h,
            4.0 * h,
            core::f64::consts::FRAC_PI_4,
            SIN_COS_BOUND,
            -SIN_COS_BOUND,
        ];
        let mut next = xorshift(0x51c0_5eed);
        for k in 0..400_000 {
            let x = match k % 5 {
                // Near multiples of pi/2 (the reduction's cancellation) and pi/4 (its
                // boundaries).
                0 => (next() * 2000.0).round() * h * (1.0 + (next() - 0.5) * 1e-15),
                1 => ((next() * 200.0).round() + 0.5) * h * (1.0 + (next() - 0.5) * 1e-12),
                2 => next() * 4.0,
                3 => next() * SIN_COS_BOUND,
                _ => next() * 1e-8,
            };
            args.push(if k & 8 != 0 { -x } else { x });
        }
        let (mut ws, mut wc) = (0.0f64, 0.0f64);
        for c in args.chunks(4) {
            let mut x = [0.0; 4];
            x[..c.len()].copy_from_slice(c);
            // SAFETY: `detect` found AVX2 and FMA.
            let (s, co) = unsafe { sin_cos_lanes(x) };
            for l in 0..c.len() {
                let (es, ec) = x[l].sin_cos();
                let (us, uc) = (ulps(s[l], es), ulps(co[l], ec));
                ws = ws.max(us);
                wc = wc.max(uc);
                assert!(us <= 2.0 && uc <= 2.0, "sin_cos({}): {us} {uc} ulp", x[l]);
                assert_eq!(s[l].is_sign_negative(), es.is_sign_negative(), "{}", x[l]);
            }
        }
        assert!(ws > 0.0 && wc > 0.0);
        std::println!("sin_cos_pd: worst {ws:.3} ulp (sin), {wc:.3} ulp (cos) from libm");
    }
}
