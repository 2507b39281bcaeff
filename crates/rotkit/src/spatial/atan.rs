//! A fast `atan2`: the half-angle of the rotation conversions (angles, log, slerp, Euler
//! outer angles). glibc's `atan2` was the largest cost of those conversions, and slower still
//! on the first-quadrant arguments of canonical (`w >= 0`) quaternions.

use crate::Real;
use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

// fdlibm's `atan` (Sun Microsystems, s_atan.c, 1993; also FreeBSD's msun): the odd polynomial
// atan(t) = t - t (s1 + s2) on |t| <= 7/16, with its coefficients, and its reductions
// atan(r) = atan(1/2) + atan((2r - 1) / (2 + r)) on [7/16, 11/16) and
// pi/4 + atan((r - 1) / (r + 1)) on [11/16, 1]. fdlibm's coefficients, in the shortest
// digits that round to the same doubles.
pub(crate) const AT: [f64; 11] = [
    0.3333333333333293,
    -0.19999999999876483,
    0.14285714272503466,
    -0.11111110405462356,
    0.09090887133436507,
    -0.0769187620504483,
    0.06661073137387531,
    -0.058335701337905735,
    0.049768779946159324,
    -0.036531572744216916,
    0.016285820115365782,
];

// The base angles in two parts (hi the nearest double, lo the rest; from mpmath at 200 bits),
// indexed by the reduction: [t = n/d, the atan(1/2) one, the pi/4 one], then the same three
// above the diagonal (pi/2 minus each); the second row for x < 0 (pi minus each).
pub(crate) const BASE: [[(f64, f64); 6]; 2] = [
    [
        (0.0, 0.0),
        (0.463_647_609_000_806_1, 2.269_877_745_296_168_7e-17),
        (FRAC_PI_4, 3.061_616_997_868_383e-17),
        (FRAC_PI_2, 6.123_233_995_736_766e-17),
        (1.107_148_717_794_090_4, 9.404_471_373_566_38e-17),
        (FRAC_PI_4, 3.061_616_997_868_383e-17),
    ],
    [
        (PI, 1.224_646_799_147_353_2e-16),
        (2.677_945_044_588_987, 1.552_770_536_930_314_7e-16),
        (2.356_194_490_192_345, 9.184_850_993_605_148e-17),
        (FRAC_PI_2, 6.123_233_995_736_766e-17),
        (2.034_443_935_795_702_7, 2.841_996_617_907_152e-17),
        (2.356_194_490_192_345, 9.184_850_993_605_148e-17),
    ],
];

// `if c { a } else { b }` on values already computed. On SSE2 LLVM may still lower it to a
// branch (measured: it does for the reductions below; a bit-mask form is turned back into the
// same select, and `core::hint::select_unpredictable` is newer than the crate's MSRV).
#[inline(always)]
fn select(c: bool, a: f64, b: f64) -> f64 {
    if c { a } else { b }
}

/// `atan2(y, x)` in `[-pi, pi]`, as libm's (signed zeros included: `atan2(+-0, -0) = +-pi`),
/// within 1.5 ulp (0.75 eps absolute in the first quadrant; the unit test checks it against
/// libm on hard and random arguments, and the accuracy suites check every conversion built on
/// it against the 192-bit reference). For f64 the quadrant and octant are folded into
/// fdlibm's reductions (the base angle from a table, the signs as factors): one division and
/// the polynomial, no libm call. f32 keeps its libm `atan2` (already within half an ulp).
// Always inlined: with two call sites in one function (slerp) LLVM kept it out of line, and the
// call spills the caller's live registers around it.
#[inline(always)]
pub(crate) fn atan2<T: Real>(y: T, x: T) -> T {
    if T::EPSILON.to_f64() > f64::EPSILON {
        return y.atan2(x);
    }
    T::from_f64(atan2_f64(y.to_f64(), x.to_f64()))
}

#[inline(always)]
fn atan2_f64(y: f64, x: f64) -> f64 {
    // Through `Real`, so that a no_std build takes libm's.
    let (ay, ax) = (Real::abs(y), Real::abs(x));
    if !(ay.is_finite() && ax.is_finite()) {
        return Real::atan2(y, x);
    }
    let swap = ay > ax;
    let (n, d) = (select(swap, ax, ay), select(swap, ay, ax));
    // (0, 0): t = 0 / 1, so the base angle alone (0 or pi, signed as y), as libm's. Near the
    // top of the range both scaled down by 2^-8 (exact), so that 2n and n + 2d stay finite.
    let d = select(d == 0.0, 1.0, d);
    let k = select(d > 1e300, 0.003_906_25, 1.0);
    let (n, d) = (n * k, d * k);
    // t = (n - d) / (n + d), (2n - d) / (2d + n) or n / d: each numerator is exact (Sterbenz,
    // its terms within a factor 2), so t has two roundings at most.
    let hi = n >= 0.6875 * d;
    let mid = n >= 0.4375 * d;
    let j = usize::from(hi) + usize::from(mid);
    // All three reductions formed (four additions), then chosen: no table load before the
    // division (a coefficient table measured slower on learnable data).
    let (num_hi, den_hi) = (n - d, n + d);
    let (num_mid, den_mid) = ((n + n) - d, (d + d) + n);
    let num = select(mid, select(hi, num_hi, num_mid), n);
    let den = select(mid, select(hi, den_hi, den_mid), d);
    let (c_hi, c_lo) = BASE[usize::from(x.is_sign_negative())][j + 3 * usize::from(swap)];
    // pi/2 - a above the diagonal, pi - a for x < 0, -a for y < 0: t's sign flips with each
    // (atan is odd and the polynomial is in t^2), the base's only with y's.
    let flip = swap ^ x.is_sign_negative() ^ y.is_sign_negative();
    let num = select(flip, -num, num);
    let sy = select(y.is_sign_negative(), -1.0, 1.0);
    let (c_hi, c_lo) = (c_hi * sy, c_lo * sy);
    let t = num / den;
    let z = t * t;
    let w = z * z;
    // fdlibm's split of the polynomial into even and odd powers of w (two shorter chains).
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    // c + atan(t), the small parts first (fdlibm's order).
    c_hi - ((t * (s1 + s2) - c_lo) - t)
}

/// `sqrt(a^2 + b^2)` without libm's `hypot` (four times the cost of a square root): the
/// plain form, within 1 ulp, where the sum of squares is a normal float; `hypot` (which
/// scales) only where it would under- or overflow.
#[inline]
pub(crate) fn hypot<T: Real>(a: T, b: T) -> T {
    let s = a * a + b * b;
    if s >= T::MIN_POSITIVE && s.is_finite() {
        s.sqrt()
    } else {
        a.hypot(b)
    }
}

#[cfg(test)]
mod tests {
    use super::atan2_f64;
    use crate::Real;

    #[test]
    fn agrees_with_libm_on_every_octant_and_the_signed_zeros() {
        let z = [0.0, -0.0];
        for y in z {
            for x in z {
                let (a, b) = (atan2_f64(y, x), Real::atan2(y, x));
                assert_eq!(
                    (a, a.is_sign_negative()),
                    (b, b.is_sign_negative()),
                    "{y} {x}"
                );
            }
        }
        let m = f64::MAX;
        for (y, x) in [
            (1.0, -0.0),
            (-1.0, 0.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (-0.0, 1.0),
            (m, m),
            (-m, 0.5 * m),
            (0.7 * m, -m),
            (1e-310, 3e-310),
        ] {
            assert_eq!(atan2_f64(y, x), Real::atan2(y, x), "{y} {x}");
        }
        let mut s = 0x1234_5678_9abc_def0_u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut worst = 0.0_f64;
        for k in 0..200_000 {
            let (mut y, mut x) = (next(), next());
            match k % 4 {
                // Near the reduction boundaries 7/16, 11/16 and the diagonal.
                0 => y = x * [0.4375, 0.6875, 1.0][k % 3] * (1.0 + (next() - 0.5) * 1e-12),
                1 => y *= 1e-9,
                2 => x *= 1e-300,
                _ => {}
            }
            if k & 8 != 0 {
                y = -y;
            }
            if k & 16 != 0 {
                x = -x;
            }
            let (a, b) = (atan2_f64(y, x), Real::atan2(y, x));
            let u = Real::abs(a - b) / (Real::abs(b) * f64::EPSILON).max(f64::MIN_POSITIVE);
            worst = worst.max(u);
            // 1.5 ulp from the exact value (measured: 1.45) and libm's own 0.5: 2 ulp, i.e.
            // at most 2 eps relative.
            assert!(u <= 2.0, "atan2({y}, {x}) = {a}, libm {b}: {u}");
        }
        assert!(worst > 0.0);
    }
}
