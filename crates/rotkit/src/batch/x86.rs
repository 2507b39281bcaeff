//! The AVX2 + FMA path: the portable kernels compiled under
//! `#[target_feature(enable = "avx2,fma")]`, so that LLVM vectorises their lane loops with
//! 256-bit registers (4 f64 or 8 f32 per instruction) instead of the baseline SSE2. The
//! arithmetic is unchanged (Rust does not contract `a * b + c` into an FMA), so the results
//! stay bit-for-bit those of the scalar functions.
//!
//! The only `unsafe` in rotkit is here: calling a `#[target_feature]` function is sound only on
//! a CPU that has the features. [`Avx2`] is a proof token: the one way to make it,
//! [`Avx2::detect`], runs `is_x86_feature_detected!` for both features, so every method of an
//! existing token calls its kernel on a CPU that has them. The kernels themselves are safe
//! code (slice iterators; no raw loads or stores), so there is no bounds proof to make.
#![allow(unsafe_code)]

use super::kernels;
use crate::{Real, RotationMatrix, UnitQuaternion, Vector3};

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
        => kernels::map_points(src, dst, |p| r * p);
    /// Points by one matrix, SoA.
    fn rotate_soa<T>(r: RotationMatrix<T>, src: [&[T]; 3], dst: [&mut [T]; 3])
        => kernels::rotate_soa(r, src, dst);
    /// Each point by its own quaternion.
    fn rotate_each<T>(qs: &[UnitQuaternion<T>], src: &[Vector3<T>], dst: &mut [Vector3<T>])
        => kernels::rotate_each(qs, src, dst);
    /// Elementwise products.
    fn compose<T>(a: &[UnitQuaternion<T>], b: &[UnitQuaternion<T>], out: &mut [UnitQuaternion<T>])
        => kernels::compose(a, b, out);
    /// Quaternions to matrices.
    fn quat_to_matrix<T>(qs: &[UnitQuaternion<T>], out: &mut [RotationMatrix<T>])
        => kernels::quat_to_matrix(qs, out);
    /// The outer-product sum.
    fn outer_sum<T>(qs: &[UnitQuaternion<T>], w: Option<&[T]>) -> [T; 10]
        => kernels::outer_sum(qs, w);
}
