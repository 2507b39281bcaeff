//! The AVX2 + FMA path. The array-of-structures kernels (points by one matrix, each point by
//! its own quaternion, products: f64 and f32; quaternion to matrix, matrix to quaternion and
//! the outer-product sum: f64) and the structure-of-arrays rotation are written with `core::arch` intrinsics: four
//! (f64) or eight (f32) elements loaded with whole- or half-register loads and transposed in
//! registers. The point rotations and products use fused multiply-adds (their results are
//! within a few eps of the scalar ones, not their bits: see the kernels' comment) and stream
//! outputs of 2 MiB or more past the caches; quaternion to matrix, matrix to quaternion and the
//! outer-product sum keep the scalar functions' operations, so their bits. The transcendental kernels (Euler
//! angles both ways, exp, log) and their vectorised `atan2` and `sin_cos` are in x86_trig.rs.
//! Everything else is the portable kernels compiled under `#[target_feature(enable = "avx2,fma")]`.
//!
//! This is the one module of rotkit with `unsafe`, for three things, each with its proof:
//! calling a `#[target_feature]` function, which is sound only on a CPU that has the features
//! ([`Avx2`] is a proof token: the one way to make it, [`Avx2::detect`], runs
//! `is_x86_feature_detected!` for both, so every method of a token runs on a CPU that has
//! them); the raw-pointer loads and stores of the kernels (in bounds by the layout of the
//! `repr(C)` types and the loop bounds, stated at each); and renaming `[X<T>]` as `[X<f64>]`
//! once `TypeId` has shown that `T` is `f64`.
#![allow(unsafe_code)]

use super::kernels;
use crate::{Real, RotationMatrix, UnitQuaternion, Vector3};

// The transcendental kernels (Euler angles, exp, log) and their vectorised atan2 and sin_cos.
#[path = "x86_trig.rs"]
mod trig;

/// Proof that the running CPU has AVX2 and FMA (see the module docs).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Avx2(());

impl Avx2 {
    /// The token, if the CPU has both features (the check is cached by std).
    #[inline]
    pub(crate) fn detect() -> Option<Self> {
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            Some(Avx2(()))
        } else {
            None
        }
    }
}

macro_rules! avx2_kernels {
    ($( $(#[$doc:meta])* fn $name:ident<T>($($arg:ident: $ty:ty),*) $(-> $ret:ty)? => $body:expr; )*) => {
        mod imp {
            #[allow(unused_imports)]
            use super::*;
            $(
                #[target_feature(enable = "avx2,fma")]
                pub(super) unsafe fn $name<T: Real>($($arg: $ty),*) $(-> $ret)? {
                    $body
                }
            )*
        }
        impl Avx2 {
            $(
                $(#[$doc])*
                #[inline]
                pub(crate) fn $name<T: Real>(self, $($arg: $ty),*) $(-> $ret)? {
                    // SAFETY: `self` exists only if `Avx2::detect` found AVX2 and FMA on this
                    // CPU, which is all the `#[target_feature]` function requires; its body
                    // is safe code.
                    unsafe { imp::$name($($arg),*) }
                }
            )*
        }
    };
}

avx2_kernels! {
    /// Points by one matrix.
    fn rotate_points<T>(r: RotationMatrix<T>, src: &[Vector3<T>], dst: &mut [Vector3<T>])
        => if let (Some(s), Some(d)) = (vecs_f64(src), vecs_f64_mut(&mut *dst)) {
            let r = RotationMatrix::from_cols_unchecked(r.to_cols().map(|c| c.map(T::to_f64)));
            // SAFETY: this function has the features that the kernel needs.
            unsafe { rotate_points_simd::<__m256d>(r, s, d) }
        } else if let (Some(s), Some(d)) = (vecs_f32(src), vecs_f32_mut(&mut *dst)) {
            // `T` is f32: `to_f64` then `as f32` is the identity.
            let r = RotationMatrix::from_cols_unchecked(
                r.to_cols().map(|c| c.map(|x| x.to_f64() as f32)),
            );
            // SAFETY: this function has the features that the kernel needs.
            unsafe { rotate_points_simd::<__m256>(r, s, d) }
        } else {
            kernels::map_points(src, dst, |p| r * p)
        };
    /// Points by one matrix, SoA.
    fn rotate_soa<T>(r: RotationMatrix<T>, src: [&[T]; 3], dst: [&mut [T]; 3])
        => if is_f64::<T>() {
            let [dx, dy, dz] = dst;
            let r = RotationMatrix::from_cols_unchecked(r.to_cols().map(|c| c.map(T::to_f64)));
            let s = src.map(|s| reals_f64(s).unwrap_or(&[]));
            let d = [reals_f64_mut(dx), reals_f64_mut(dy), reals_f64_mut(dz)];
            if let [Some(dx), Some(dy), Some(dz)] = d {
                // SAFETY: this function has the features that the kernel needs.
                unsafe { rotate_soa_simd::<__m256d>(r, s, [dx, dy, dz]) }
            }
        } else if is_type::<T, f32>() {
            let [dx, dy, dz] = dst;
            // `T` is f32: `to_f64` then `as f32` is the identity.
            let r = RotationMatrix::from_cols_unchecked(
                r.to_cols().map(|c| c.map(|x| x.to_f64() as f32)),
            );
            let s = src.map(|s| reals_f32(s).unwrap_or(&[]));
            let d = [reals_f32_mut(dx), reals_f32_mut(dy), reals_f32_mut(dz)];
            if let [Some(dx), Some(dy), Some(dz)] = d {
                // SAFETY: this function has the features that the kernel needs.
                unsafe { rotate_soa_simd::<__m256>(r, s, [dx, dy, dz]) }
            }
        } else {
            kernels::rotate_soa(r, src, dst)
        };
    /// Each point by its own quaternion.
    fn rotate_each<T>(qs: &[UnitQuaternion<T>], src: &[Vector3<T>], dst: &mut [Vector3<T>])
        => if let (Some(q), Some(s), Some(d)) =
            (quats_f64(qs), vecs_f64(src), vecs_f64_mut(&mut *dst))
        {
            // SAFETY: this function has the features that the kernel needs.
            unsafe { rotate_each_simd::<__m256d>(q, s, d) }
        } else if let (Some(q), Some(s), Some(d)) =
            (quats_f32(qs), vecs_f32(src), vecs_f32_mut(&mut *dst))
        {
            // SAFETY: this function has the features that the kernel needs.
            unsafe { rotate_each_simd::<__m256>(q, s, d) }
        } else {
            kernels::rotate_each(qs, src, dst)
        };
    /// Elementwise products.
    fn compose<T>(a: &[UnitQuaternion<T>], b: &[UnitQuaternion<T>], out: &mut [UnitQuaternion<T>])
        => if let (Some(x), Some(y), Some(o)) =
            (quats_f64(a), quats_f64(b), quats_f64_mut(&mut *out))
        {
            // SAFETY: this function has the features that the kernel needs.
            unsafe { compose_simd::<__m256d>(x, y, o) }
        } else if let (Some(x), Some(y), Some(o)) =
            (quats_f32(a), quats_f32(b), quats_f32_mut(&mut *out))
        {
            // SAFETY: this function has the features that the kernel needs.
            unsafe { compose_simd::<__m256>(x, y, o) }
        } else {
            kernels::compose(a, b, out)
        };
    /// Quaternions to matrices.
    fn quat_to_matrix<T>(qs: &[UnitQuaternion<T>], out: &mut [RotationMatrix<T>])
        => if let (Some(q), Some(o)) = (quats_f64(qs), mats_f64_mut(&mut *out)) {
            // SAFETY: this function has the features that the f64 kernel needs.
            unsafe { quat_to_matrix_f64(q, o) }
        } else {
            kernels::quat_to_matrix(qs, out)
        };
    /// Matrices to quaternions.
    fn matrix_to_quat<T>(rs: &[RotationMatrix<T>], out: &mut [UnitQuaternion<T>])
        => if let (Some(r), Some(o)) = (mats_f64(rs), quats_f64_mut(&mut *out)) {
            // SAFETY: this function has the features that the f64 kernel needs.
            unsafe { matrix_to_quat_f64(r, o) }
        } else {
            kernels::matrix_to_quat(rs, out)
        };
    /// The outer-product sum.
    fn outer_sum<T>(qs: &[UnitQuaternion<T>], w: Option<&[T]>) -> [T; 10]
        => match (quats_f64(qs), w.map(reals_f64)) {
            // SAFETY: this function has the features that the f64 kernel needs.
            (Some(q), None) => cast_back(unsafe { outer_sum_f64(q, None) }),
            (Some(q), Some(Some(w))) => cast_back(unsafe { outer_sum_f64(q, Some(w)) }),
            _ => kernels::outer_sum(qs, w),
        };
}

// ---- Hand-written kernels for the array-of-structures layouts ----
//
// LLVM does not vectorise the stride-3 and stride-4 gathers of the portable kernels well (it
// was slower than the plain scalar loop, measured in benches/benches/batch.rs), so the points
// and quaternions are loaded a register's worth at a time and transposed in registers.
// Quaternion to matrix and the outer-product sum (f64) keep the scalar functions' operations
// in their order, with separate multiplies and adds, so their bits; the point rotations and
// products use FMA (see the comment above `rotate_points_group`).

use core::any::TypeId;
use core::arch::x86_64::{
    __m256, __m256d, _CMP_EQ_OQ, _CMP_GE_OQ, _CMP_LT_OQ, _CMP_NLT_UQ, _mm_sfence, _mm_stream_pd,
    _mm_stream_ps, _mm256_add_pd, _mm256_add_ps, _mm256_and_pd, _mm256_blend_pd, _mm256_blend_ps,
    _mm256_blendv_pd, _mm256_castpd256_pd128, _mm256_castps256_ps128, _mm256_cmp_pd, _mm256_div_pd,
    _mm256_extractf128_pd, _mm256_extractf128_ps, _mm256_fmadd_pd, _mm256_fmadd_ps,
    _mm256_fmsub_pd, _mm256_fmsub_ps, _mm256_fnmadd_pd, _mm256_fnmadd_ps, _mm256_loadu_pd,
    _mm256_loadu_ps, _mm256_loadu2_m128, _mm256_loadu2_m128d, _mm256_movemask_pd, _mm256_mul_pd,
    _mm256_mul_ps, _mm256_or_pd, _mm256_permute_ps, _mm256_permute2f128_pd, _mm256_set_pd,
    _mm256_set1_pd, _mm256_set1_ps, _mm256_setzero_pd, _mm256_shuffle_pd, _mm256_shuffle_ps,
    _mm256_sqrt_pd, _mm256_storeu_pd, _mm256_storeu_ps, _mm256_storeu2_m128, _mm256_storeu2_m128d,
    _mm256_stream_pd, _mm256_sub_pd, _mm256_unpackhi_pd, _mm256_unpackhi_ps, _mm256_unpacklo_pd,
    _mm256_unpacklo_ps,
};

fn is_type<T: Real, U: 'static>() -> bool {
    TypeId::of::<T>() == TypeId::of::<U>()
}

fn is_f64<T: Real>() -> bool {
    is_type::<T, f64>()
}

macro_rules! cast_to {
    ($f:ident, $name:ident, $name_mut:ident, $ty:ident) => {
        /// The slice at the concrete type, if `T` is it.
        #[inline(always)]
        pub(super) fn $name<T: Real>(s: &[$ty<T>]) -> Option<&[$ty<$f>]> {
            // SAFETY: `T` is `$f` (same TypeId), so `$ty<T>` and `$ty<$f>` are one type: the
            // cast changes nothing but the name (same length, layout and lifetime).
            is_type::<T, $f>().then(|| unsafe { &*(s as *const [$ty<T>] as *const [$ty<$f>]) })
        }
        /// The mutable slice at the concrete type, if `T` is it.
        #[inline(always)]
        pub(super) fn $name_mut<T: Real>(s: &mut [$ty<T>]) -> Option<&mut [$ty<$f>]> {
            // SAFETY: as above; the unique borrow is moved into the result.
            is_type::<T, $f>().then(|| unsafe { &mut *(s as *mut [$ty<T>] as *mut [$ty<$f>]) })
        }
    };
}
macro_rules! cast_f64 {
    ($name:ident, $name_mut:ident, $ty:ident) => {
        cast_to!(f64, $name, $name_mut, $ty);
    };
}
cast_f64!(vecs_f64, vecs_f64_mut, Vector3);
cast_to!(f32, vecs_f32, vecs_f32_mut, Vector3);
cast_to!(f32, quats_f32, quats_f32_mut, UnitQuaternion);

/// The scalars at f64, if `T` is f64.
#[inline(always)]
fn reals_f64<T: Real>(s: &[T]) -> Option<&[f64]> {
    // SAFETY: `T` is `f64` (same TypeId): the same type, so the cast only renames it.
    is_f64::<T>().then(|| unsafe { &*(s as *const [T] as *const [f64]) })
}

/// The scalars at f64, mutable, if `T` is f64.
#[inline(always)]
fn reals_f64_mut<T: Real>(s: &mut [T]) -> Option<&mut [f64]> {
    // SAFETY: `T` is `f64` (same TypeId): the same type; the unique borrow moves into the result.
    is_f64::<T>().then(|| unsafe { &mut *(s as *mut [T] as *mut [f64]) })
}

/// The scalars at f32, if `T` is f32.
#[inline(always)]
fn reals_f32<T: Real>(s: &[T]) -> Option<&[f32]> {
    // SAFETY: `T` is `f32` (same TypeId): the same type, so the cast only renames it.
    is_type::<T, f32>().then(|| unsafe { &*(s as *const [T] as *const [f32]) })
}

/// The scalars at f32, mutable, if `T` is f32.
#[inline(always)]
fn reals_f32_mut<T: Real>(s: &mut [T]) -> Option<&mut [f32]> {
    // SAFETY: `T` is `f32` (same TypeId): the same type; the unique borrow moves into the result.
    is_type::<T, f32>().then(|| unsafe { &mut *(s as *mut [T] as *mut [f32]) })
}

/// f64 results back at `T` (only called when `T` is f64, where `from_f64` is the identity).
#[inline(always)]
fn cast_back<T: Real>(x: [f64; 10]) -> [T; 10] {
    x.map(T::from_f64)
}
cast_f64!(quats_f64, quats_f64_mut, UnitQuaternion);
cast_f64!(mats_f64, mats_f64_mut, RotationMatrix);

// Four points (12 doubles x0 y0 z0 x1 y1 z1 x2 y2 z2 x3 y3 z3 at `p + at`) as x, y, z lanes.
// Each register is loaded from two 16-byte halves (`vinsertf128` from memory: no lane-crossing
// shuffle), then one blend or in-lane shuffle per coordinate: the shuffle port, which bounds
// these kernels, is hardly used.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn load_points4(p: *const f64, at: usize) -> [__m256d; 3] {
    // SAFETY: the caller guarantees `p + at .. p + at + 12` is inside one slice.
    let (t0, t1, t2) = unsafe {
        (
            _mm256_loadu2_m128d(p.add(at + 6), p.add(at)), // x0 y0 | x2 y2
            _mm256_loadu2_m128d(p.add(at + 8), p.add(at + 2)), // z0 x1 | z2 x3
            _mm256_loadu2_m128d(p.add(at + 10), p.add(at + 4)), // y1 z1 | y3 z3
        )
    };
    [
        _mm256_blend_pd::<0b1010>(t0, t1),
        _mm256_shuffle_pd::<0b0101>(t0, t2),
        _mm256_blend_pd::<0b1010>(t1, t2),
    ]
}

// The inverse of `load_points4`: stores four points at `p + at` with three whole-register
// stores (three lane-crossing permutes: fewer instructions than six half stores).
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn store_points4<const NT: bool>(p: *mut f64, at: usize, [x, y, z]: [__m256d; 3]) {
    let t0 = _mm256_unpacklo_pd(x, y); // x0 y0 | x2 y2
    let t1 = _mm256_blend_pd::<0b1010>(z, x); // z0 x1 | z2 x3
    let t2 = _mm256_unpackhi_pd(y, z); // y1 z1 | y3 z3
    // SAFETY: the caller guarantees `p + at .. p + at + 12` is inside one slice it may write
    // (and, with `NT`, that `p + at` is 32-byte aligned).
    unsafe {
        put_pd::<NT>(p.add(at), _mm256_permute2f128_pd::<0x20>(t0, t1));
        put_pd::<NT>(p.add(at + 4), _mm256_permute2f128_pd::<0x30>(t2, t0));
        put_pd::<NT>(p.add(at + 8), _mm256_permute2f128_pd::<0x31>(t1, t2));
    }
}

// Whole-register and half-register stores, plain or non-temporal (`NT`: streamed past the
// caches, no read for ownership of the lines; needs 32- or 16-byte alignment, and an
// `_mm_sfence` before the memory is used again, which every streaming kernel does last).
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn put_pd<const NT: bool>(p: *mut f64, v: __m256d) {
    // SAFETY: the caller guarantees 4 writable doubles at `p` (32-byte aligned with `NT`).
    unsafe {
        if NT {
            _mm256_stream_pd(p, v)
        } else {
            _mm256_storeu_pd(p, v)
        }
    }
}
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn put2_pd<const NT: bool>(hi: *mut f64, lo: *mut f64, v: __m256d) {
    // SAFETY: the caller guarantees 2 writable doubles at `hi` and at `lo` (16-byte aligned
    // with `NT`).
    unsafe {
        if NT {
            _mm_stream_pd(lo, _mm256_castpd256_pd128(v));
            _mm_stream_pd(hi, _mm256_extractf128_pd::<1>(v));
        } else {
            _mm256_storeu2_m128d(hi, lo, v)
        }
    }
}
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn put2_ps<const NT: bool>(hi: *mut f32, lo: *mut f32, v: __m256) {
    // SAFETY: the caller guarantees 4 writable floats at `hi` and at `lo` (16-byte aligned
    // with `NT`).
    unsafe {
        if NT {
            _mm_stream_ps(lo, _mm256_castps256_ps128(v));
            _mm_stream_ps(hi, _mm256_extractf128_ps::<1>(v));
        } else {
            _mm256_storeu2_m128(hi, lo, v)
        }
    }
}

// Four quaternions (16 doubles, w x y z each, at `p + at`) as w, x, y, z lanes: halves
// loaded as (q0, q2) and (q1, q3) pairs, then in-lane unpacks.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn load_quats4(p: *const f64, at: usize) -> [__m256d; 4] {
    // SAFETY: the caller guarantees `p + at .. p + at + 16` is inside one slice.
    let (a, b, c, d) = unsafe {
        (
            _mm256_loadu2_m128d(p.add(at + 8), p.add(at)), // w0 x0 | w2 x2
            _mm256_loadu2_m128d(p.add(at + 12), p.add(at + 4)), // w1 x1 | w3 x3
            _mm256_loadu2_m128d(p.add(at + 10), p.add(at + 2)), // y0 z0 | y2 z2
            _mm256_loadu2_m128d(p.add(at + 14), p.add(at + 6)), // y1 z1 | y3 z3
        )
    };
    [
        _mm256_unpacklo_pd(a, b),
        _mm256_unpackhi_pd(a, b),
        _mm256_unpacklo_pd(c, d),
        _mm256_unpackhi_pd(c, d),
    ]
}

// The inverse of `load_quats4`.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn store_quats4<const NT: bool>(p: *mut f64, at: usize, [w, x, y, z]: [__m256d; 4]) {
    // SAFETY: the caller guarantees `p + at .. p + at + 16` is inside one slice it may write
    // (and, with `NT`, that `p + at` is 16-byte aligned: so is every half below).
    unsafe {
        put2_pd::<NT>(p.add(at + 8), p.add(at), _mm256_unpacklo_pd(w, x));
        put2_pd::<NT>(p.add(at + 12), p.add(at + 4), _mm256_unpackhi_pd(w, x));
        put2_pd::<NT>(p.add(at + 10), p.add(at + 2), _mm256_unpacklo_pd(y, z));
        put2_pd::<NT>(p.add(at + 14), p.add(at + 6), _mm256_unpackhi_pd(y, z));
    }
}

// Four entries `e[0..4]` of four matrices (stride 9 doubles) at `p + at + off`: entry `k` of
// matrix `i` to `p + at + 9 i + off + k`.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn store_entries4(p: *mut f64, at: usize, off: usize, e: [__m256d; 4]) {
    let a = _mm256_unpacklo_pd(e[0], e[1]); // e0 e1 of matrices 0 | 2
    let b = _mm256_unpacklo_pd(e[2], e[3]);
    let c = _mm256_unpackhi_pd(e[0], e[1]); // of matrices 1 | 3
    let d = _mm256_unpackhi_pd(e[2], e[3]);
    let q = at + off;
    // SAFETY: the caller guarantees `p + at .. p + at + 36` is inside one slice it may write
    // and `off + 4 <= 9`, so every 2-double store (at `q + 9 i + {0, 2}`, `i < 4`) is inside.
    unsafe {
        _mm256_storeu2_m128d(p.add(q + 18), p.add(q), a);
        _mm256_storeu2_m128d(p.add(q + 20), p.add(q + 2), b);
        _mm256_storeu2_m128d(p.add(q + 27), p.add(q + 9), c);
        _mm256_storeu2_m128d(p.add(q + 29), p.add(q + 11), d);
    }
}

// The inverse of `store_entries4`: entries `off .. off + 4` (column-major) of the four
// matrices at `p + at`, one register per entry.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn load_entries4(p: *const f64, at: usize, off: usize) -> [__m256d; 4] {
    let q = at + off;
    // SAFETY: the caller guarantees `p + at .. p + at + 36` is inside one slice and
    // `off + 4 <= 9`, so every 2-double load (at `q + 9 i + {0, 2}`, `i < 4`) is inside.
    let (a, b, c, d) = unsafe {
        (
            _mm256_loadu2_m128d(p.add(q + 18), p.add(q)), // e0 e1 of matrices 0 | 2
            _mm256_loadu2_m128d(p.add(q + 20), p.add(q + 2)), // e2 e3 of matrices 0 | 2
            _mm256_loadu2_m128d(p.add(q + 27), p.add(q + 9)), // e0 e1 of matrices 1 | 3
            _mm256_loadu2_m128d(p.add(q + 29), p.add(q + 11)), // e2 e3 of matrices 1 | 3
        )
    };
    [
        _mm256_unpacklo_pd(a, c),
        _mm256_unpackhi_pd(a, c),
        _mm256_unpacklo_pd(b, d),
        _mm256_unpackhi_pd(b, d),
    ]
}

#[inline]
#[target_feature(enable = "avx2,fma")]
fn add(a: __m256d, b: __m256d) -> __m256d {
    _mm256_add_pd(a, b)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn sub(a: __m256d, b: __m256d) -> __m256d {
    _mm256_sub_pd(a, b)
}
#[inline]
#[target_feature(enable = "avx2,fma")]
fn mul(a: __m256d, b: __m256d) -> __m256d {
    _mm256_mul_pd(a, b)
}

/// Quaternions to matrices, f64, as `UnitQuaternion::to_rotation_matrix` (the `2/|q|^2` folded
/// into the doubled components).
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn quat_to_matrix_f64(
    qs: &[UnitQuaternion<f64>],
    out: &mut [RotationMatrix<f64>],
) {
    let n = qs.len().min(out.len());
    let (qp, op) = (qs.as_ptr().cast::<f64>(), out.as_mut_ptr().cast::<f64>());
    let two = _mm256_set1_pd(2.0);
    for k in 0..n / 4 {
        let (aq, am) = (16 * k, 36 * k);
        // SAFETY: `UnitQuaternion<f64>` is `repr(C)` of four f64; `RotationMatrix<f64>` is
        // `repr(transparent)` over `Matrix3<f64>`, `repr(C)` of three `Vector3<f64>` columns:
        // nine contiguous f64, column-major. `aq + 16 <= 4 n`; the stores at `am + 9 i` (4
        // doubles) and `am + 9 i + 8` (the ninth entry, one double) for
        // `i < 4` end at `am + 36 <= 9 n`. `out` is a unique borrow.
        unsafe {
            let [w, x, y, z] = load_quats4(qp, aq);
            let (ww, xx, yy, zz) = (mul(w, w), mul(x, x), mul(y, y), mul(z, z));
            let r = sub(two, add(add(ww, xx), add(yy, zz)));
            let tr = add(r, r);
            let (x2, y2, z2) = (mul(x, tr), mul(y, tr), mul(z, tr));
            let (xy, xz, yz) = (mul(x, y2), mul(x, z2), mul(y, z2));
            let (wx, wy, wz) = (mul(w, x2), mul(w, y2), mul(w, z2));
            let m00 = mul(sub(add(ww, xx), add(yy, zz)), r);
            let m11 = mul(sub(add(ww, yy), add(xx, zz)), r);
            let m22 = mul(sub(add(ww, zz), add(xx, yy)), r);
            // Column-major: m00 m10 m20 m01 | m11 m21 m02 m12 | m22.
            store_entries4(op, am, 0, [m00, add(xy, wz), sub(xz, wy), sub(xy, wz)]);
            store_entries4(op, am, 4, [m11, add(yz, wx), add(xz, wy), sub(yz, wx)]);
            let mut last = [0.0f64; 4];
            _mm256_storeu_pd(last.as_mut_ptr(), m22);
            for (i, v) in last.into_iter().enumerate() {
                *op.add(am + 9 * i + 8) = v;
            }
        }
    }
    for i in 4 * (n / 4)..n {
        out[i] = qs[i].to_rotation_matrix();
    }
}

// `a >= b` lane by lane, false for NaN (as the scalar's `>=`).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn ge(a: __m256d, b: __m256d) -> __m256d {
    _mm256_cmp_pd::<_CMP_GE_OQ>(a, b)
}

// The scalar Shepperd's if-else chain on the masks `c` (trace, then m00, then m11 largest):
// `a[0]` where `c[0]`, else `a[1]` where `c[1]`, else `a[2]` where `c[2]`, else `a[3]`.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn pick(c: [__m256d; 3], a: [__m256d; 4]) -> __m256d {
    let v = _mm256_blendv_pd(a[3], a[2], c[2]);
    _mm256_blendv_pd(_mm256_blendv_pd(v, a[1], c[1]), a[0], c[0])
}

/// Matrices to quaternions, f64, as `UnitQuaternion::from_rotation_matrix` without its branch:
/// all four of Shepperd's candidate vectors are formed and the one the scalar's comparisons
/// pick (the same comparisons, so the same pick for ties and NaN) taken by blends; then the
/// scalar's norm, signed reciprocal and `+ 0`, with separate multiplies and adds, so its bits.
/// Lanes with `a_w = 0` (the scalar's canonical-sign branch) or a norm that is not finite
/// (non-finite or huge input) are recomputed by the scalar function.
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn matrix_to_quat_f64(
    rs: &[RotationMatrix<f64>],
    out: &mut [UnitQuaternion<f64>],
) {
    let n = rs.len().min(out.len());
    let (mp, qp) = (rs.as_ptr().cast::<f64>(), out.as_mut_ptr().cast::<f64>());
    let (one, zero) = (_mm256_set1_pd(1.0), _mm256_setzero_pd());
    let inf = _mm256_set1_pd(f64::INFINITY);
    for k in 0..n / 4 {
        let (am, aq) = (36 * k, 16 * k);
        // SAFETY: `RotationMatrix<f64>` is `repr(transparent)` over `Matrix3<f64>`, `repr(C)`
        // of three `Vector3<f64>` columns: nine contiguous f64, column-major; the loads read
        // `am .. am + 36 <= 9 n` (the ninth entries at `am + 9 i + 8`, `i < 4`).
        // `UnitQuaternion<f64>` is `repr(C)` of four f64: the store writes
        // `aq .. aq + 16 <= 4 n` of `out`, a unique borrow.
        let (q, special) = unsafe {
            // Column-major: m00 m10 m20 m01 | m11 m21 m02 m12 | m22.
            let [m00, m10, m20, m01] = load_entries4(mp, am, 0);
            let [m11, m21, m02, m12] = load_entries4(mp, am, 4);
            let e8 = mp.add(am + 8);
            let m22 = _mm256_set_pd(*e8.add(27), *e8.add(18), *e8.add(9), *e8);
            let tr = add(add(m00, m11), m22);
            let c0 = _mm256_and_pd(_mm256_and_pd(ge(tr, m00), ge(tr, m11)), ge(tr, m22));
            let c1 = _mm256_and_pd(ge(m00, m11), ge(m00, m22));
            let c2 = ge(m11, m22);
            // Where all four lanes take one branch (smooth sequences, rotations near the
            // identity) only its candidate is formed; otherwise all four and the blends.
            let (b0, b1, b2) = (
                _mm256_movemask_pd(c0),
                _mm256_movemask_pd(c1),
                _mm256_movemask_pd(c2),
            );
            let a = if b0 == 15 {
                let d0 = add(add(add(one, m00), m11), m22);
                [d0, sub(m21, m12), sub(m02, m20), sub(m10, m01)]
            } else if b0 == 0 && b1 == 15 {
                let d1 = sub(sub(add(one, m00), m11), m22);
                [sub(m21, m12), d1, add(m01, m10), add(m02, m20)]
            } else if (b0 | b1) == 0 && b2 == 15 {
                let d2 = sub(add(sub(one, m00), m11), m22);
                [sub(m02, m20), add(m01, m10), d2, add(m12, m21)]
            } else if (b0 | b1 | b2) == 0 {
                let d3 = add(sub(sub(one, m00), m11), m22);
                [sub(m10, m01), add(m02, m20), add(m12, m21), d3]
            } else {
                let (dx, dy, dz) = (sub(m21, m12), sub(m02, m20), sub(m10, m01));
                let (sxy, sxz, syz) = (add(m01, m10), add(m02, m20), add(m12, m21));
                let p0 = add(one, m00);
                let n0 = sub(one, m00);
                let d0 = add(add(p0, m11), m22);
                let d1 = sub(sub(p0, m11), m22);
                let d2 = sub(add(n0, m11), m22);
                let d3 = add(sub(n0, m11), m22);
                let c = [c0, c1, c2];
                [
                    pick(c, [d0, dx, dy, dz]),
                    pick(c, [dx, d1, sxy, sxz]),
                    pick(c, [dy, sxy, d2, syz]),
                    pick(c, [dz, sxz, syz, d3]),
                ]
            };
            let s = add(
                add(add(mul(a[0], a[0]), mul(a[1], a[1])), mul(a[2], a[2])),
                mul(a[3], a[3]),
            );
            let nrm = _mm256_sqrt_pd(s);
            let neg = _mm256_cmp_pd::<_CMP_LT_OQ>(a[0], zero);
            let kk = _mm256_div_pd(_mm256_blendv_pd(one, _mm256_set1_pd(-1.0), neg), nrm);
            let special = _mm256_or_pd(
                _mm256_cmp_pd::<_CMP_EQ_OQ>(a[0], zero),
                _mm256_cmp_pd::<_CMP_NLT_UQ>(nrm, inf),
            );
            let q = [
                add(mul(a[0], kk), zero),
                add(mul(a[1], kk), zero),
                add(mul(a[2], kk), zero),
                add(mul(a[3], kk), zero),
            ];
            (q, _mm256_movemask_pd(special))
        };
        // SAFETY: as above.
        unsafe { store_quats4::<false>(qp, aq, q) };
        if special != 0 {
            for i in 0..4 {
                if special & (1 << i) != 0 {
                    out[4 * k + i] = rs[4 * k + i].to_quaternion();
                }
            }
        }
    }
    for i in 4 * (n / 4)..n {
        out[i] = rs[i].to_quaternion();
    }
}

/// The outer-product sum, f64: the portable kernel's lanes (element `i` of the full chunks of
/// eight in lane `i mod 8`, as two registers of four), its TwoSum steps in its order, and its
/// end (`kernels::outer_finish`), so the same bits.
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn outer_sum_f64(qs: &[UnitQuaternion<f64>], w: Option<&[f64]>) -> [f64; 10] {
    use kernels::{IJ, L};
    let n = match w {
        Some(w) => qs.len().min(w.len()),
        None => qs.len(),
    };
    let zero = _mm256_set1_pd(0.0);
    let mut s = [[zero; 2]; 10];
    let mut c = [[zero; 2]; 10];
    let qp = qs.as_ptr().cast::<f64>();
    for k in 0..n / L {
        for h in 0..2 {
            let at = 4 * (L * k + 4 * h);
            // SAFETY: `UnitQuaternion<f64>` is `repr(C)` of four f64; the quaternions
            // `8 k + 4 h .. 8 k + 4 h + 4` are below `8 (n / 8) <= n`, so the loads at
            // `at .. at + 16 <= 4 n` are in bounds, and so are the weights' `8 k + 4 h .. + 4`.
            let (a, wv) = unsafe {
                let a = load_quats4(qp, at);
                (a, w.map(|w| _mm256_loadu_pd(w.as_ptr().add(L * k + 4 * h))))
            };
            for (e, &(i, j)) in IJ.iter().enumerate() {
                let t = match wv {
                    Some(wv) => mul(mul(wv, a[i]), a[j]),
                    // `1 * a_i` is `a_i` exactly, as in the portable kernel's `ones`.
                    None => mul(a[i], a[j]),
                };
                let sum = add(s[e][h], t);
                let bb = sub(sum, s[e][h]);
                let err = add(sub(s[e][h], sub(sum, bb)), sub(t, bb));
                s[e][h] = sum;
                c[e][h] = add(c[e][h], err);
            }
        }
    }
    let lanes = |v: &[[__m256d; 2]; 10]| {
        let mut o = [[0.0f64; L]; 10];
        for (e, r) in v.iter().enumerate() {
            for (h, x) in r.iter().enumerate() {
                let mut q = [0.0f64; 4];
                // SAFETY: `q` holds four doubles.
                unsafe { _mm256_storeu_pd(q.as_mut_ptr(), *x) };
                o[e][4 * h..4 * h + 4].copy_from_slice(&q);
            }
        }
        o
    };
    let done = L * (n / L);
    kernels::outer_finish(
        &lanes(&s),
        &lanes(&c),
        qs.get(done..n).unwrap_or(&[]),
        w.map(|w| w.get(done..n).unwrap_or(&[])),
    )
}

/// One register of lanes, f64 (4) or f32 (8), with the loads and stores of four or eight
/// points or quaternions. Every method needs AVX2 (the reason it is `unsafe`); the loads and
/// stores also need `p + at ..` plus `3 N` (points) or `4 N` (quaternions) scalars inside one
/// slice (that they may write, for stores).
trait Lanes: Copy {
    type E: Real;
    const N: usize;
    unsafe fn splat(x: Self::E) -> Self;
    unsafe fn add(a: Self, b: Self) -> Self;
    unsafe fn mul(a: Self, b: Self) -> Self;
    /// `a b + c`, one rounding.
    unsafe fn fma(a: Self, b: Self, c: Self) -> Self;
    /// `c - a b`, one rounding.
    unsafe fn fnma(a: Self, b: Self, c: Self) -> Self;
    /// `a b - c`, one rounding.
    unsafe fn fms(a: Self, b: Self, c: Self) -> Self;
    /// `N` contiguous scalars at `p + at`.
    unsafe fn load(p: *const Self::E, at: usize) -> Self;
    /// `N` contiguous scalars to `p + at`.
    unsafe fn store(p: *mut Self::E, at: usize, v: Self);
    unsafe fn load_points(p: *const Self::E, at: usize) -> [Self; 3];
    /// Byte alignment of `p + at` that the `NT` stores of a group need (the quaternions' is 16).
    const POINT_ALIGN: usize;
    unsafe fn store_points<const NT: bool>(p: *mut Self::E, at: usize, v: [Self; 3]);
    unsafe fn load_quats(p: *const Self::E, at: usize) -> [Self; 4];
    unsafe fn store_quats<const NT: bool>(p: *mut Self::E, at: usize, v: [Self; 4]);
}

impl Lanes for __m256d {
    type E = f64;
    const N: usize = 4;
    const POINT_ALIGN: usize = 32;
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn splat(x: f64) -> Self {
        _mm256_set1_pd(x)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn add(a: Self, b: Self) -> Self {
        _mm256_add_pd(a, b)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn mul(a: Self, b: Self) -> Self {
        _mm256_mul_pd(a, b)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn fma(a: Self, b: Self, c: Self) -> Self {
        _mm256_fmadd_pd(a, b, c)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn fnma(a: Self, b: Self, c: Self) -> Self {
        _mm256_fnmadd_pd(a, b, c)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn fms(a: Self, b: Self, c: Self) -> Self {
        _mm256_fmsub_pd(a, b, c)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn load(p: *const f64, at: usize) -> Self {
        // SAFETY: the trait's contract (`N` scalars at `p + at`).
        unsafe { _mm256_loadu_pd(p.add(at)) }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn store(p: *mut f64, at: usize, v: Self) {
        // SAFETY: the trait's contract (`N` writable scalars at `p + at`).
        unsafe { _mm256_storeu_pd(p.add(at), v) }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn load_points(p: *const f64, at: usize) -> [Self; 3] {
        // SAFETY: the trait's contract (12 doubles at `p + at`).
        unsafe { load_points4(p, at) }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn store_points<const NT: bool>(p: *mut f64, at: usize, v: [Self; 3]) {
        // SAFETY: the trait's contract.
        unsafe { store_points4::<NT>(p, at, v) }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn load_quats(p: *const f64, at: usize) -> [Self; 4] {
        // SAFETY: the trait's contract (16 doubles at `p + at`).
        unsafe { load_quats4(p, at) }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn store_quats<const NT: bool>(p: *mut f64, at: usize, v: [Self; 4]) {
        // SAFETY: the trait's contract.
        unsafe { store_quats4::<NT>(p, at, v) }
    }
}

// f32: lane 0 of a register holds elements 0-3, lane 1 elements 4-7; within each 128-bit lane
// the classic 4-point deinterleave (two blends and one in-lane permute per coordinate) and the
// 4x4 transpose (unpacks and in-lane shuffles).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn transpose4_ps(r: [__m256; 4]) -> [__m256; 4] {
    let t0 = _mm256_unpacklo_ps(r[0], r[1]); // a0 b0 a1 b1
    let t1 = _mm256_unpacklo_ps(r[2], r[3]); // c0 d0 c1 d1
    let t2 = _mm256_unpackhi_ps(r[0], r[1]); // a2 b2 a3 b3
    let t3 = _mm256_unpackhi_ps(r[2], r[3]); // c2 d2 c3 d3
    [
        _mm256_shuffle_ps::<0x44>(t0, t1),
        _mm256_shuffle_ps::<0xEE>(t0, t1),
        _mm256_shuffle_ps::<0x44>(t2, t3),
        _mm256_shuffle_ps::<0xEE>(t2, t3),
    ]
}

impl Lanes for __m256 {
    type E = f32;
    const N: usize = 8;
    const POINT_ALIGN: usize = 16;
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn splat(x: f32) -> Self {
        _mm256_set1_ps(x)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn add(a: Self, b: Self) -> Self {
        _mm256_add_ps(a, b)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn mul(a: Self, b: Self) -> Self {
        _mm256_mul_ps(a, b)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn fma(a: Self, b: Self, c: Self) -> Self {
        _mm256_fmadd_ps(a, b, c)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn fnma(a: Self, b: Self, c: Self) -> Self {
        _mm256_fnmadd_ps(a, b, c)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn fms(a: Self, b: Self, c: Self) -> Self {
        _mm256_fmsub_ps(a, b, c)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn load(p: *const f32, at: usize) -> Self {
        // SAFETY: the trait's contract (`N` scalars at `p + at`).
        unsafe { _mm256_loadu_ps(p.add(at)) }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn store(p: *mut f32, at: usize, v: Self) {
        // SAFETY: the trait's contract (`N` writable scalars at `p + at`).
        unsafe { _mm256_storeu_ps(p.add(at), v) }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn load_points(p: *const f32, at: usize) -> [Self; 3] {
        // SAFETY: the trait's contract: 24 floats at `p + at`.
        let (a, b, c) = unsafe {
            (
                _mm256_loadu2_m128(p.add(at + 12), p.add(at)), // x0 y0 z0 x1 per lane
                _mm256_loadu2_m128(p.add(at + 16), p.add(at + 4)), // y1 z1 x2 y2
                _mm256_loadu2_m128(p.add(at + 20), p.add(at + 8)), // z2 x3 y3 z3
            )
        };
        let x = _mm256_blend_ps::<0x22>(_mm256_blend_ps::<0x44>(a, b), c); // a0 c1 b2 a3
        let y = _mm256_blend_ps::<0x44>(_mm256_blend_ps::<0x99>(a, b), c); // b0 a1 c2 b3
        let z = _mm256_blend_ps::<0x99>(_mm256_blend_ps::<0x22>(a, b), c); // c0 b1 a2 c3
        [
            _mm256_permute_ps::<0x6C>(x),
            _mm256_permute_ps::<0xB1>(y),
            _mm256_permute_ps::<0xC6>(z),
        ]
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn store_points<const NT: bool>(p: *mut f32, at: usize, [x, y, z]: [Self; 3]) {
        // The permutes are involutions: back to a0 c1 b2 a3, b0 a1 c2 b3, c0 b1 a2 c3.
        let (x, y, z) = (
            _mm256_permute_ps::<0x6C>(x),
            _mm256_permute_ps::<0xB1>(y),
            _mm256_permute_ps::<0xC6>(z),
        );
        let a = _mm256_blend_ps::<0x44>(_mm256_blend_ps::<0x22>(x, y), z);
        let b = _mm256_blend_ps::<0x44>(_mm256_blend_ps::<0x22>(y, z), x);
        let c = _mm256_blend_ps::<0x44>(_mm256_blend_ps::<0x22>(z, x), y);
        // SAFETY: the trait's contract: 24 floats at `p + at` that may be written (16-byte
        // aligned with `NT`, and so every half).
        unsafe {
            put2_ps::<NT>(p.add(at + 12), p.add(at), a);
            put2_ps::<NT>(p.add(at + 16), p.add(at + 4), b);
            put2_ps::<NT>(p.add(at + 20), p.add(at + 8), c);
        }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn load_quats(p: *const f32, at: usize) -> [Self; 4] {
        // SAFETY: the trait's contract: 32 floats at `p + at`; quaternion k in lane 0, k + 4
        // in lane 1.
        let r = unsafe {
            [0, 1, 2, 3].map(|k| _mm256_loadu2_m128(p.add(at + 16 + 4 * k), p.add(at + 4 * k)))
        };
        transpose4_ps(r)
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn store_quats<const NT: bool>(p: *mut f32, at: usize, v: [Self; 4]) {
        let r = transpose4_ps(v);
        // SAFETY: the trait's contract: 32 floats at `p + at` that may be written (16-byte
        // aligned with `NT`, and so every half).
        unsafe {
            for (k, x) in r.into_iter().enumerate() {
                put2_ps::<NT>(p.add(at + 16 + 4 * k), p.add(at + 4 * k), x);
            }
        }
    }
}

// The kernels below use fused multiply-adds: one rounding per fused step instead of two, so
// the results differ from the scalar functions' in the last bits (tests/batch.rs bounds the
// difference, tests/batch_accuracy.rs keeps every kernel within 4 eps of the reference). Each
// loop does two groups per iteration (fewer loop instructions a group; the groups are
// independent, so the out-of-order core overlaps their FMA latencies either way).
//
// Outputs of `STREAM_BYTES` or more are written with non-temporal stores after a few scalar
// elements that align the output: past the caches, a plain store first reads the line it
// writes (read for ownership), a third more traffic than the copy the kernel is measured
// against; streamed, it does not.

/// Output size from which the kernels stream their stores: the size of a core's L2 (2 MiB on
/// the machine measured), past which the output would not stay in the near caches anyway.
const STREAM_BYTES: usize = 2 << 20;

/// How many elements of `size` bytes to write one by one from `p` so that the rest starts
/// `align`-aligned, if the kernel's output of `n` elements is large enough to stream and
/// some count below `max` does it (always, for the natural alignment of these types).
fn stream_lead<E>(p: *const E, n: usize, size: usize, align: usize, max: usize) -> Option<usize> {
    if n * size < STREAM_BYTES {
        return None;
    }
    let a = p as usize;
    (0..max)
        .find(|k| (a + k * size).is_multiple_of(align))
        .filter(|&k| k <= n)
}

/// One group of `N` points by the splatted matrix entries `m[j][i]` (column `j`, row `i`):
/// `fma(c2, z, fma(c1, y, c0 x))` per coordinate.
///
/// # Safety
/// AVX2 and FMA; `3 N` scalars at `sp + at` readable and at `dp + at` writable (with `NT`,
/// `dp + at` aligned to `V::POINT_ALIGN`).
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn rotate_points_group<V: Lanes, const NT: bool>(
    m: &[[V; 3]; 3],
    sp: *const V::E,
    dp: *mut V::E,
    at: usize,
) {
    // SAFETY: the caller's contract is the `Lanes` loads' and stores'.
    unsafe {
        let [x, y, z] = V::load_points(sp, at);
        let row = |i: usize| V::fma(m[2][i], z, V::fma(m[1][i], y, V::mul(m[0][i], x)));
        V::store_points::<NT>(dp, at, [row(0), row(1), row(2)]);
    }
}

/// The whole groups of `src`, two a loop iteration; returns how many elements they were.
///
/// # Safety
/// AVX2 and FMA; with `NT`, `dst` aligned to `V::POINT_ALIGN`.
#[target_feature(enable = "avx2,fma")]
unsafe fn rotate_points_run<V: Lanes, const NT: bool>(
    m: &[[V; 3]; 3],
    src: &[Vector3<V::E>],
    dst: &mut [Vector3<V::E>],
) -> usize {
    let groups = src.len().min(dst.len()) / V::N;
    let (sp, dp) = (src.as_ptr().cast::<V::E>(), dst.as_mut_ptr().cast::<V::E>());
    // SAFETY: `Vector3<E>` is `repr(C)` of three `E` (no padding), so both slices are `3 n`
    // contiguous scalars; group `k < n / N` covers `3 N k .. 3 N (k + 1) <= 3 n`: the loads
    // and stores are in bounds. `dst` is a unique borrow, so the stores alias nothing else.
    // With `NT`, `dp` is aligned (the caller) and each group's `3 N` scalars are a multiple
    // of the alignment (96 bytes), so is every `dp + at`.
    unsafe {
        let mut k = 0;
        while k + 2 <= groups {
            rotate_points_group::<V, NT>(m, sp, dp, 3 * V::N * k);
            rotate_points_group::<V, NT>(m, sp, dp, 3 * V::N * (k + 1));
            k += 2;
        }
        if k < groups {
            rotate_points_group::<V, NT>(m, sp, dp, 3 * V::N * k);
        }
    }
    V::N * groups
}

/// Points by one matrix, `r * p` with fused multiply-adds.
#[target_feature(enable = "avx2,fma")]
unsafe fn rotate_points_simd<V: Lanes>(
    r: RotationMatrix<V::E>,
    src: &[Vector3<V::E>],
    dst: &mut [Vector3<V::E>],
) {
    let n = src.len().min(dst.len());
    let c = r.to_cols();
    let m = [0, 1, 2].map(|j| [0, 1, 2].map(|i| splat_of::<V>(c[j][i])));
    let size = core::mem::size_of::<Vector3<V::E>>();
    let done = match stream_lead(dst.as_ptr(), n, size, V::POINT_ALIGN, V::N) {
        Some(h) => {
            for i in 0..h {
                dst[i] = r * src[i];
            }
            // SAFETY: AVX2 and FMA are enabled here; `dst[h..]` starts aligned
            // (`stream_lead`). The fence orders the streamed stores before any later access.
            unsafe {
                let d = rotate_points_run::<V, true>(&m, &src[h..n], &mut dst[h..n]);
                _mm_sfence();
                h + d
            }
        }
        // SAFETY: AVX2 and FMA are enabled here.
        None => unsafe { rotate_points_run::<V, false>(&m, &src[..n], &mut dst[..n]) },
    };
    for i in done..n {
        dst[i] = r * src[i];
    }
}

/// `V::splat` where AVX2 is enabled.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn splat_of<V: Lanes>(x: V::E) -> V {
    // SAFETY: AVX2 is enabled here, all that `splat` needs.
    unsafe { V::splat(x) }
}

/// Points by one matrix on x, y, z arrays: whole-register loads and stores, nine FMA-unit
/// operations a group.
#[target_feature(enable = "avx2,fma")]
unsafe fn rotate_soa_simd<V: Lanes>(
    r: RotationMatrix<V::E>,
    src: [&[V::E]; 3],
    dst: [&mut [V::E]; 3],
) {
    let n = src
        .iter()
        .map(|s| s.len())
        .chain(dst.iter().map(|d| d.len()))
        .min();
    let n = n.unwrap_or(0);
    let c = r.to_cols();
    let sp = src.map(|s| s.as_ptr());
    let [dx, dy, dz] = dst;
    let dp = [dx.as_mut_ptr(), dy.as_mut_ptr(), dz.as_mut_ptr()];
    // SAFETY: AVX2 and FMA are enabled here. Each of the six slices holds at least `n`
    // scalars and `N k + N <= n` for `k < n / N`, so every load and store is in bounds; the
    // three outputs are unique borrows (distinct from each other and the inputs).
    unsafe {
        let m = [0, 1, 2].map(|j| [0, 1, 2].map(|i| V::splat(c[j][i])));
        for k in 0..n / V::N {
            let at = V::N * k;
            let (x, y, z) = (V::load(sp[0], at), V::load(sp[1], at), V::load(sp[2], at));
            for (i, d) in dp.iter().enumerate() {
                V::store(
                    *d,
                    at,
                    V::fma(m[2][i], z, V::fma(m[1][i], y, V::mul(m[0][i], x))),
                );
            }
        }
    }
    for i in V::N * (n / V::N)..n {
        let p = r * Vector3::new(src[0][i], src[1][i], src[2][i]);
        dx[i] = p.x;
        dy[i] = p.y;
        dz[i] = p.z;
    }
}

/// One group of `N` points each by its own quaternion (see `rotate_each_simd`).
///
/// # Safety
/// AVX2 and FMA; `4 N` scalars at `qp + 4 N k`, `3 N` at `sp + 3 N k` readable and at
/// `dp + 3 N k` writable (with `NT`, aligned to `V::POINT_ALIGN`).
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn rotate_each_group<V: Lanes, const NT: bool>(
    qp: *const V::E,
    sp: *const V::E,
    dp: *mut V::E,
    k: usize,
) {
    // SAFETY: the caller's contract is the `Lanes` loads' and stores'.
    unsafe {
        let (add, mul, fma, fnma, fms) = (V::add, V::mul, V::fma, V::fnma, V::fms);
        let [w, qx, qy, qz] = V::load_quats(qp, 4 * V::N * k);
        let [px, py, pz] = V::load_points(sp, 3 * V::N * k);
        // `UnitQuaternion::rotate`'s coefficients: k = 2 (2 - |q|^2) (2 - n exact for n near
        // 1, the doubling exact), a = 1 - k u.u, b = k (u . p), c = k w.
        let one = V::splat(V::E::ONE);
        let uu = fma(qz, qz, fma(qy, qy, mul(qx, qx)));
        let r = fnma(one, fma(w, w, uu), V::splat(V::E::TWO));
        let kk = add(r, r);
        let a = fnma(kk, uu, one);
        let b = mul(kk, fma(qz, pz, fma(qy, py, mul(qx, px))));
        let c = mul(kk, w);
        // a p + b u + c (u x p), accumulated one fused step at a time.
        let cx = fms(qy, pz, mul(qz, py));
        let cy = fms(qz, px, mul(qx, pz));
        let cz = fms(qx, py, mul(qy, px));
        let ox = fma(cx, c, fma(qx, b, mul(px, a)));
        let oy = fma(cy, c, fma(qy, b, mul(py, a)));
        let oz = fma(cz, c, fma(qz, b, mul(pz, a)));
        V::store_points::<NT>(dp, 3 * V::N * k, [ox, oy, oz]);
    }
}

/// The whole groups, two a loop iteration; returns how many elements they were.
///
/// # Safety
/// AVX2 and FMA; with `NT`, `dst` aligned to `V::POINT_ALIGN`.
#[target_feature(enable = "avx2,fma")]
unsafe fn rotate_each_run<V: Lanes, const NT: bool>(
    qs: &[UnitQuaternion<V::E>],
    src: &[Vector3<V::E>],
    dst: &mut [Vector3<V::E>],
) -> usize {
    let groups = qs.len().min(src.len()).min(dst.len()) / V::N;
    let qp = qs.as_ptr().cast::<V::E>();
    let (sp, dp) = (src.as_ptr().cast::<V::E>(), dst.as_mut_ptr().cast::<V::E>());
    // SAFETY: `UnitQuaternion<E>` is `repr(C)` of four `E`, `Vector3<E>` of three: group
    // `k < n / N` reads `4 N k .. 4 N (k + 1) <= 4 n` quaternion scalars and
    // `3 N k .. 3 N (k + 1) <= 3 n` point scalars; `dst` is a unique borrow. With `NT`, every
    // group's output starts aligned (`dp` is, and a group is 96 bytes).
    unsafe {
        let mut k = 0;
        while k + 2 <= groups {
            rotate_each_group::<V, NT>(qp, sp, dp, k);
            rotate_each_group::<V, NT>(qp, sp, dp, k + 1);
            k += 2;
        }
        if k < groups {
            rotate_each_group::<V, NT>(qp, sp, dp, k);
        }
    }
    V::N * groups
}

/// Each point by its own quaternion: `a p + b u + c (u x p)` with the coefficients of
/// `UnitQuaternion::rotate` (its `1 / |q|^2` included), with fused multiply-adds: 27 FMA-unit
/// operations a group.
#[target_feature(enable = "avx2,fma")]
unsafe fn rotate_each_simd<V: Lanes>(
    qs: &[UnitQuaternion<V::E>],
    src: &[Vector3<V::E>],
    dst: &mut [Vector3<V::E>],
) {
    let n = qs.len().min(src.len()).min(dst.len());
    let size = core::mem::size_of::<Vector3<V::E>>();
    let done = match stream_lead(dst.as_ptr(), n, size, V::POINT_ALIGN, V::N) {
        Some(h) => {
            for i in 0..h {
                dst[i] = qs[i].rotate(src[i]);
            }
            // SAFETY: AVX2 and FMA are enabled here; `dst[h..]` starts aligned
            // (`stream_lead`). The fence orders the streamed stores before any later access.
            unsafe {
                let d = rotate_each_run::<V, true>(&qs[h..n], &src[h..n], &mut dst[h..n]);
                _mm_sfence();
                h + d
            }
        }
        // SAFETY: AVX2 and FMA are enabled here.
        None => unsafe { rotate_each_run::<V, false>(&qs[..n], &src[..n], &mut dst[..n]) },
    };
    for i in done..n {
        dst[i] = qs[i].rotate(src[i]);
    }
}

/// One group of `N` Hamilton products (see `compose_simd`).
///
/// # Safety
/// AVX2 and FMA; `4 N` scalars at `ap + at` and `bp + at` readable and at `op + at` writable
/// (16-byte aligned with `NT`).
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn compose_group<V: Lanes, const NT: bool>(
    ap: *const V::E,
    bp: *const V::E,
    op: *mut V::E,
    at: usize,
) {
    // SAFETY: the caller's contract is the `Lanes` loads' and stores'.
    unsafe {
        let (mul, fma, fnma) = (V::mul, V::fma, V::fnma);
        let [qw, qx, qy, qz] = V::load_quats(ap, at);
        let [rw, rx, ry, rz] = V::load_quats(bp, at);
        let w = fnma(qz, rz, fnma(qy, ry, fnma(qx, rx, mul(qw, rw))));
        let x = fnma(qz, ry, fma(qy, rz, fma(qx, rw, mul(qw, rx))));
        let y = fma(qz, rx, fma(qy, rw, fnma(qx, rz, mul(qw, ry))));
        let z = fma(qz, rw, fnma(qy, rx, fma(qx, ry, mul(qw, rz))));
        V::store_quats::<NT>(op, at, [w, x, y, z]);
    }
}

/// The whole groups, two a loop iteration; returns how many elements they were.
///
/// # Safety
/// AVX2 and FMA; with `NT`, `out` 16-byte aligned.
#[target_feature(enable = "avx2,fma")]
unsafe fn compose_run<V: Lanes, const NT: bool>(
    a: &[UnitQuaternion<V::E>],
    b: &[UnitQuaternion<V::E>],
    out: &mut [UnitQuaternion<V::E>],
) -> usize {
    let groups = a.len().min(b.len()).min(out.len()) / V::N;
    let (ap, bp, op) = (
        a.as_ptr().cast::<V::E>(),
        b.as_ptr().cast::<V::E>(),
        out.as_mut_ptr().cast::<V::E>(),
    );
    // SAFETY: `UnitQuaternion<E>` is `repr(C)` of four `E`: group `k < n / N` covers
    // `4 N k .. 4 N (k + 1) <= 4 n` in each slice; `out` is a unique borrow. With `NT`, every
    // element starts 16-byte aligned (`op` is, and an element is 16 or 32 bytes).
    unsafe {
        let mut k = 0;
        while k + 2 <= groups {
            compose_group::<V, NT>(ap, bp, op, 4 * V::N * k);
            compose_group::<V, NT>(ap, bp, op, 4 * V::N * (k + 1));
            k += 2;
        }
        if k < groups {
            compose_group::<V, NT>(ap, bp, op, 4 * V::N * k);
        }
    }
    V::N * groups
}

/// Elementwise Hamilton products (the formula of `UnitQuaternion::mul_quat`, its terms in its
/// order), each component one multiply and three fused steps: the 16 of the FMA count.
#[target_feature(enable = "avx2,fma")]
unsafe fn compose_simd<V: Lanes>(
    a: &[UnitQuaternion<V::E>],
    b: &[UnitQuaternion<V::E>],
    out: &mut [UnitQuaternion<V::E>],
) {
    let n = a.len().min(b.len()).min(out.len());
    let size = core::mem::size_of::<UnitQuaternion<V::E>>();
    // Elements are 16 or 32 bytes: no lead changes their 16-byte alignment, so `max` is 1.
    let done = match stream_lead(out.as_ptr(), n, size, 16, 1) {
        // SAFETY: AVX2 and FMA are enabled here; `out` is 16-byte aligned (`stream_lead`).
        // The fence orders the streamed stores before any later access.
        Some(_) => unsafe {
            let d = compose_run::<V, true>(&a[..n], &b[..n], &mut out[..n]);
            _mm_sfence();
            d
        },
        // SAFETY: AVX2 and FMA are enabled here.
        None => unsafe { compose_run::<V, false>(&a[..n], &b[..n], &mut out[..n]) },
    };
    for i in done..n {
        out[i] = a[i].mul_quat(b[i]);
    }
}
