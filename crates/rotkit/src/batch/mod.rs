//! Batch kernels: the common operations over whole slices, with SIMD where it pays.
//!
//! Every kernel is a method of [`Isa`], the instruction set to use: [`Isa::best`] picks the
//! fastest one the running CPU has (AVX2 with FMA on x86_64 with the `std` feature, checked
//! once at run time), [`Isa::Portable`] forces the portable path (which LLVM vectorises with
//! the compile-time target's baseline). A requested set the CPU lacks falls back to the
//! portable path, so any `Isa` is safe to pass anywhere.
//!
//! | kernel | what | SIMD | equals |
//! |---|---|---|---|
//! | [`rotate_points_quat`](Isa::rotate_points_quat) | many points by one quaternion (through its matrix) | yes | `q.to_rotation_matrix() * p` |
//! | [`rotate_points_matrix`](Isa::rotate_points_matrix) | many points by one matrix | yes | `r * p` |
//! | [`rotate_points_soa`](Isa::rotate_points_soa) | the same on x, y, z arrays | yes | `r * p` |
//! | [`rotate_each`](Isa::rotate_each) | each point by its own quaternion | yes | `q.rotate(p)` |
//! | [`compose`](Isa::compose) | elementwise products | yes | `a * b` |
//! | [`quat_to_matrix`](Isa::quat_to_matrix) | quaternions to matrices | yes | `q.to_rotation_matrix()` |
//! | [`matrix_to_quat`](Isa::matrix_to_quat) | matrices to quaternions | yes (f64) | `r.to_quaternion()` |
//! | [`exp`](Isa::exp), [`log`](Isa::log) | rotation vectors to and from quaternions | yes | `UnitQuaternion::exp`, `log` |
//! | [`euler_from_quat`](Isa::euler_from_quat), [`euler_to_quat`](Isa::euler_to_quat) | Euler angles, any of the 24 conventions | yes | `EulerAngles` |
//! | [`slerp`](Isa::slerp) | one pair at many times | scalar loop, the pair's terms hoisted | `a.slerp(b, t)` |
//! | [`outer_product_sum`](Isa::outer_product_sum) | `sum w q q^T` (the chordal mean's matrix) | yes | compensated sum |
//!
//! "yes" under SIMD: with AVX2, f64 and f32 by hand-written `core::arch` kernels (four or
//! eight elements a register, transposed in registers; fused multiply-adds; outputs of 2 MiB
//! or more written with non-temporal stores, past the caches), the SoA rotation by whole
//! registers; without it, the portable kernels at the target's baseline.
//!
//! **Accuracy.** The portable kernels run the scalar functions' own operations in their order
//! lane by lane, with separate multiplies and adds, so they are bit-for-bit the scalar results.
//! The AVX2 point rotations and products use fused multiply-adds (one rounding where the scalar
//! code rounds twice): their results differ from the scalar ones in the last bits (within 2.1
//! eps of the magnitude, measured), and stay within the scalar functions' bound of 4 eps of the
//! arbitrary-precision reference (docs/ACCURACY.md); the AVX2 quaternion-to-matrix,
//! matrix-to-quaternion (f64: Shepperd's four candidates blended by the scalar's own
//! comparisons) and outer-product kernels keep the scalar operations. tests/batch.rs checks the
//! equality and the difference, and tests/batch_accuracy.rs the bounds on the batch path. The
//! AVX2 transcendental kernels (f64 lanes; f32 widened, computed in f64 and rounded once) run
//! on a vectorised `atan2` that is the scalar one's operations (so its bits) and a vectorised
//! `sin_cos` (fdlibm's kernels after a three-part Cody-Waite reduction, within 2 ulp, measured
//! 1 ulp from libm; for f32 outputs fdlibm's float kernels in f64, within `2^-33`): Euler
//! extraction (f64 and f32) and the f64 log give the scalar results bit for bit; exp, Euler to
//! quaternion and the f32 log are within a few eps of them (their `sin_cos` is not libm's, or
//! their f32 arithmetic is f64 here), all within the scalar bound of 4 eps of the reference.
//! Lanes that need the scalar functions' special treatment (at or next to a gimbal lock where a
//! pair radius is below `MIN_POSITIVE / eps`, `w = 0` in the log, `|v|^2` outside
//! `[MIN_POSITIVE, 10.24)` in exp, angles beyond `2^21`, non-finite input; the full list in
//! x86_trig.rs) are found by a mask and recomputed by the scalar function.
//! [`slerp`](Isa::slerp) computes what depends only on the pair (the short-way sign, the half
//! angle between them, its sine) once and then per time one `sin_cos` and the scalar `slerp`'s
//! own multiply-adds, so its bits. The outer-product sum is compensated (TwoSum per lane, then
//! across the lanes): within 2 eps of the exact sum of the rounded terms plus `O(n eps^2)` of
//! the terms' magnitudes, as the scalar chordal mean's Neumaier sum; it differs from that sum
//! in the last bits only.
//!
//! **Lengths.** Inputs and outputs must have equal lengths; otherwise nothing is written and
//! the error ([`Error::WrongLength`]) says both lengths.
//!
//! ```
//! use rotkit::batch::Isa;
//! use rotkit::{UnitQuaternion, UnitVector3, Vector3};
//! let q = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::FRAC_PI_2);
//! let pts = vec![Vector3::X; 1000];
//! let mut out = vec![Vector3::ZERO; 1000];
//! Isa::best().rotate_points_quat(q, &pts, &mut out)?;
//! assert!(out.iter().all(|p| (*p - Vector3::Y).norm() < 1e-15));
//! # Ok::<(), rotkit::Error>(())
//! ```

mod kernels;
#[cfg(all(feature = "std", target_arch = "x86_64"))]
mod x86;

use crate::{
    Error, EulerAngles, EulerConvention, Real, Result, RotationMatrix, UnitQuaternion, Vector3,
};

/// An instruction set for the batch kernels.
///
/// ```
/// use rotkit::batch::Isa;
/// let isa = Isa::best();
/// assert!(isa.is_available());
/// assert!(Isa::Portable.is_available());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Isa {
    /// Plain Rust that LLVM vectorises for the compile-time target; everywhere, also no_std.
    Portable,
    /// AVX2 and FMA (x86_64 with the `std` feature, detected at run time).
    Avx2Fma,
}

fn check_len(expected: usize, got: usize) -> Result<()> {
    if expected == got {
        Ok(())
    } else {
        Err(Error::WrongLength {
            what: "batch output or second input (counted in elements)",
            expected,
            got,
        })
    }
}

impl Isa {
    /// The fastest instruction set of the running CPU.
    ///
    /// ```
    /// let isa = rotkit::batch::Isa::best();
    /// assert_eq!(isa.active(), isa);
    /// ```
    #[must_use]
    pub fn best() -> Self {
        if Isa::Avx2Fma.is_available() {
            Isa::Avx2Fma
        } else {
            Isa::Portable
        }
    }

    /// Whether this CPU (and build) can run the instruction set.
    ///
    /// ```
    /// assert!(rotkit::batch::Isa::Portable.is_available());
    /// ```
    #[must_use]
    pub fn is_available(self) -> bool {
        match self {
            Isa::Portable => true,
            #[cfg(all(feature = "std", target_arch = "x86_64"))]
            Isa::Avx2Fma => x86::Avx2::detect().is_some(),
            #[cfg(not(all(feature = "std", target_arch = "x86_64")))]
            Isa::Avx2Fma => false,
        }
    }

    /// The instruction set the kernels will actually use for `self`: itself if available,
    /// else [`Isa::Portable`].
    ///
    /// ```
    /// assert_eq!(rotkit::batch::Isa::Portable.active(), rotkit::batch::Isa::Portable);
    /// ```
    #[must_use]
    pub fn active(self) -> Self {
        if self.is_available() {
            self
        } else {
            Isa::Portable
        }
    }

    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    #[inline]
    fn avx2(self) -> Option<x86::Avx2> {
        match self {
            Isa::Avx2Fma => x86::Avx2::detect(),
            Isa::Portable => None,
        }
    }

    /// `dst[i] = q src[i]`, through the matrix of `q` (9 multiply-adds a point once 27 are
    /// paid; the same as `q.rotate_slice`).
    ///
    /// ```
    /// use rotkit::{batch::Isa, UnitQuaternion, Vector3};
    /// let q: UnitQuaternion = UnitQuaternion::from_wxyz([0.0, 0.0, 0.0, 1.0])?;
    /// let mut out = [Vector3::ZERO; 3];
    /// Isa::best().rotate_points_quat(q, &[Vector3::X; 3], &mut out)?;
    /// assert_eq!(out, [-Vector3::X; 3]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn rotate_points_quat<T: Real>(
        self,
        q: UnitQuaternion<T>,
        src: &[Vector3<T>],
        dst: &mut [Vector3<T>],
    ) -> Result<()> {
        self.rotate_points_matrix(q.to_rotation_matrix(), src, dst)
    }

    /// `dst[i] = r src[i]`.
    ///
    /// ```
    /// use rotkit::{batch::Isa, RotationMatrix, Vector3};
    /// let r = RotationMatrix::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])?;
    /// let mut out = [Vector3::ZERO; 2];
    /// Isa::best().rotate_points_matrix(r, &[Vector3::X, Vector3::Y], &mut out)?;
    /// assert_eq!(out, [Vector3::Y, -Vector3::X]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn rotate_points_matrix<T: Real>(
        self,
        r: RotationMatrix<T>,
        src: &[Vector3<T>],
        dst: &mut [Vector3<T>],
    ) -> Result<()> {
        check_len(src.len(), dst.len())?;
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        if let Some(t) = self.avx2() {
            t.rotate_points(r, src, dst);
            return Ok(());
        }
        kernels::map_points(src, dst, |p| r * p);
        Ok(())
    }

    /// `dst[i] = r src[i]` on points stored as three coordinate arrays `[x, y, z]`
    /// (structure of arrays: no gathering, the fastest form). All six lengths must be equal.
    ///
    /// ```
    /// use rotkit::{batch::Isa, RotationMatrix};
    /// let r = RotationMatrix::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])?;
    /// let (x, y, z) = ([1.0, 0.0], [0.0, 1.0], [0.0, 0.0]);
    /// let (mut a, mut b, mut c) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    /// Isa::best().rotate_points_soa(r, [&x, &y, &z], [&mut a, &mut b, &mut c])?;
    /// assert_eq!((a, b), ([0.0, -1.0], [1.0, 0.0]));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn rotate_points_soa<T: Real>(
        self,
        r: RotationMatrix<T>,
        src: [&[T]; 3],
        dst: [&mut [T]; 3],
    ) -> Result<()> {
        let n = src[0].len();
        for s in &src[1..] {
            check_len(n, s.len())?;
        }
        for d in &dst {
            check_len(n, d.len())?;
        }
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        if let Some(t) = self.avx2() {
            t.rotate_soa(r, src, dst);
            return Ok(());
        }
        kernels::rotate_soa(r, src, dst);
        Ok(())
    }

    /// `dst[i] = qs[i] src[i]`: each point by its own rotation (`q.rotate`, Rodrigues's arrangement with the
    /// quaternion's `1 / |q|^2`).
    ///
    /// ```
    /// use rotkit::{batch::Isa, UnitQuaternion, Vector3};
    /// let q: UnitQuaternion = UnitQuaternion::from_wxyz([0.0, 1.0, 0.0, 0.0])?;
    /// let mut out = [Vector3::ZERO; 2];
    /// Isa::best().rotate_each(&[q, UnitQuaternion::IDENTITY], &[Vector3::Y; 2], &mut out)?;
    /// assert_eq!(out, [-Vector3::Y, Vector3::Y]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn rotate_each<T: Real>(
        self,
        qs: &[UnitQuaternion<T>],
        src: &[Vector3<T>],
        dst: &mut [Vector3<T>],
    ) -> Result<()> {
        check_len(qs.len(), src.len())?;
        check_len(qs.len(), dst.len())?;
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        if let Some(t) = self.avx2() {
            t.rotate_each(qs, src, dst);
            return Ok(());
        }
        kernels::rotate_each(qs, src, dst);
        Ok(())
    }

    /// `out[i] = a[i] * b[i]`: `b[i]` first, then `a[i]` (the Hamilton product, signs kept).
    ///
    /// ```
    /// use rotkit::{batch::Isa, UnitQuaternion};
    /// let i: UnitQuaternion = UnitQuaternion::from_wxyz([0.0, 1.0, 0.0, 0.0])?;
    /// let j = UnitQuaternion::from_wxyz([0.0, 0.0, 1.0, 0.0])?;
    /// let mut out = [UnitQuaternion::IDENTITY; 1];
    /// Isa::best().compose(&[i], &[j], &mut out)?;
    /// assert_eq!(out[0].to_wxyz(), [0.0, 0.0, 0.0, 1.0]); // ij = k
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn compose<T: Real>(
        self,
        a: &[UnitQuaternion<T>],
        b: &[UnitQuaternion<T>],
        out: &mut [UnitQuaternion<T>],
    ) -> Result<()> {
        check_len(a.len(), b.len())?;
        check_len(a.len(), out.len())?;
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        if let Some(t) = self.avx2() {
            t.compose(a, b, out);
            return Ok(());
        }
        kernels::compose(a, b, out);
        Ok(())
    }

    /// `out[i] = qs[i].to_rotation_matrix()`.
    ///
    /// ```
    /// use rotkit::{batch::Isa, RotationMatrix, UnitQuaternion};
    /// let h = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = UnitQuaternion::from_wxyz([h, h, 0.0, 0.0])?;
    /// let mut out = [RotationMatrix::identity(); 1];
    /// Isa::best().quat_to_matrix(&[q], &mut out)?;
    /// assert_eq!(out[0].to_rows(), [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn quat_to_matrix<T: Real>(
        self,
        qs: &[UnitQuaternion<T>],
        out: &mut [RotationMatrix<T>],
    ) -> Result<()> {
        check_len(qs.len(), out.len())?;
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        if let Some(t) = self.avx2() {
            t.quat_to_matrix(qs, out);
            return Ok(());
        }
        kernels::quat_to_matrix(qs, out);
        Ok(())
    }

    /// `out[i] = rs[i].to_quaternion()` (Shepperd's method, canonical), bit for bit. With AVX2
    /// (f64) four matrices at a time without a branch: the four candidates blended by the
    /// scalar's comparisons (ties and NaN pick as it does), only one formed where the four
    /// lanes agree; lanes with `w = 0` exactly or a norm that is not finite go to the scalar
    /// function. f32 is the scalar loop.
    ///
    /// ```
    /// use rotkit::{batch::Isa, RotationMatrix, UnitQuaternion};
    /// let r = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])?;
    /// let mut out = [UnitQuaternion::IDENTITY; 1];
    /// Isa::best().matrix_to_quat(&[r], &mut out)?;
    /// assert_eq!(out[0].to_wxyz(), r.to_quaternion().to_wxyz());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn matrix_to_quat<T: Real>(
        self,
        rs: &[RotationMatrix<T>],
        out: &mut [UnitQuaternion<T>],
    ) -> Result<()> {
        check_len(rs.len(), out.len())?;
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        if let Some(t) = self.avx2() {
            t.matrix_to_quat(rs, out);
            return Ok(());
        }
        kernels::matrix_to_quat(rs, out);
        Ok(())
    }

    /// `out[i] = UnitQuaternion::exp(vs[i])`: rotation vectors to quaternions (with AVX2 a
    /// vectorised `sin_cos`: within a few eps of the scalar results, see the module docs).
    ///
    /// ```
    /// use rotkit::{batch::Isa, UnitQuaternion, Vector3};
    /// let v = Vector3::new(0.0, 0.0, 0.5_f64);
    /// let mut out = [UnitQuaternion::IDENTITY; 5];
    /// Isa::best().exp(&[v; 5], &mut out)?;
    /// assert!(out.iter().all(|o| o.angle_to(UnitQuaternion::exp(v)) < 1e-15));
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn exp<T: Real>(self, vs: &[Vector3<T>], out: &mut [UnitQuaternion<T>]) -> Result<()> {
        check_len(vs.len(), out.len())?;
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        if let Some(t) = self.avx2() {
            t.exp(vs, out);
            return Ok(());
        }
        for (o, v) in out.iter_mut().zip(vs) {
            *o = UnitQuaternion::exp(*v);
        }
        Ok(())
    }

    /// `out[i] = qs[i].log()`: quaternions to rotation vectors, `|v| <= pi` (f64: the scalar
    /// results' bits on every instruction set; f32 with AVX2 within a few eps of them).
    ///
    /// ```
    /// use rotkit::{batch::Isa, UnitQuaternion, Vector3};
    /// let mut out = [Vector3::X; 1];
    /// Isa::best().log(&[UnitQuaternion::<f64>::IDENTITY], &mut out)?;
    /// assert_eq!(out[0], Vector3::ZERO);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn log<T: Real>(self, qs: &[UnitQuaternion<T>], out: &mut [Vector3<T>]) -> Result<()> {
        check_len(qs.len(), out.len())?;
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        if let Some(t) = self.avx2() {
            t.log(qs, out);
            return Ok(());
        }
        for (o, q) in out.iter_mut().zip(qs) {
            *o = q.log();
        }
        Ok(())
    }

    /// The Euler angles of each quaternion in `convention` (any of the 24, Tait-Bryan or
    /// proper, intrinsic or extrinsic), as `EulerAngles::from_quaternion`: its bits on every
    /// instruction set (the AVX2 kernel is its operations, four lanes at a time, and hands the
    /// lanes at or next to a lock back to it).
    ///
    /// ```
    /// use rotkit::{batch::Isa, EulerAngles, UnitQuaternion};
    /// let zyx = "ZYX".parse()?;
    /// let q = EulerAngles::new([0.1, 0.2, 0.3], zyx).to_quaternion();
    /// let mut out = [[0.0f64; 3]; 1];
    /// Isa::best().euler_from_quat(&[q], zyx, &mut out)?;
    /// assert!((out[0][1] - 0.2).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn euler_from_quat<T: Real>(
        self,
        qs: &[UnitQuaternion<T>],
        convention: EulerConvention,
        out: &mut [[T; 3]],
    ) -> Result<()> {
        check_len(qs.len(), out.len())?;
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        if let Some(t) = self.avx2() {
            t.euler_from_quat(qs, convention, out);
            return Ok(());
        }
        for (o, q) in out.iter_mut().zip(qs) {
            *o = EulerAngles::from_quaternion(*q, convention).angles();
        }
        Ok(())
    }

    /// The quaternion of each angle triple in `convention`, as `EulerAngles::to_quaternion`
    /// (with AVX2 a vectorised `sin_cos`: within a few eps of the scalar results).
    ///
    /// ```
    /// use rotkit::{batch::Isa, EulerAngles, UnitQuaternion};
    /// let zyz = "ZYZ".parse()?;
    /// let mut out = [UnitQuaternion::IDENTITY; 5];
    /// Isa::best().euler_to_quat(&[[0.1, 0.2, 0.3]; 5], zyz, &mut out)?;
    /// let q = EulerAngles::new([0.1, 0.2, 0.3], zyz).to_quaternion();
    /// assert!(out[4].angle_to(q) < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn euler_to_quat<T: Real>(
        self,
        angles: &[[T; 3]],
        convention: EulerConvention,
        out: &mut [UnitQuaternion<T>],
    ) -> Result<()> {
        check_len(angles.len(), out.len())?;
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        if let Some(t) = self.avx2() {
            t.euler_to_quat(angles, convention, out);
            return Ok(());
        }
        for (o, a) in out.iter_mut().zip(angles) {
            *o = EulerAngles::new(*a, convention).to_quaternion();
        }
        Ok(())
    }

    /// `out[i] = a.slerp(b, ts[i])`: one pair at many times. What depends only on the pair
    /// (the short-way sign, the half angle `h` between them, `sin h`) is computed once; each
    /// time in `(0, 1)` then costs one `sin_cos` and eight multiply-adds, the same operations
    /// as the scalar [`UnitQuaternion::slerp`] in the same order, so the results are its bits.
    /// Times outside `(0, 1)` (extrapolation) call the scalar function.
    ///
    /// ```
    /// use rotkit::{batch::Isa, UnitQuaternion, UnitVector3};
    /// let a: UnitQuaternion = UnitQuaternion::identity();
    /// let b = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 1.0);
    /// let mut out = [a; 3];
    /// Isa::best().slerp(a, b, &[0.0, 0.25, 1.0], &mut out)?;
    /// assert!((out[1].angle() - 0.25).abs() < 1e-16);
    /// assert_eq!(out[2].to_wxyz(), b.to_wxyz());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn slerp<T: Real>(
        self,
        a: UnitQuaternion<T>,
        b: UnitQuaternion<T>,
        ts: &[T],
        out: &mut [UnitQuaternion<T>],
    ) -> Result<()> {
        check_len(ts.len(), out.len())?;
        // The scalar slerp's pair terms (quaternion.rs), hoisted out of the loop.
        let d = a.dot(b);
        let sg = if d < T::ZERO { -T::ONE } else { T::ONE };
        let (p, q) = (a.to_wxyz(), b.to_wxyz().map(|c| c * sg));
        let (mut a2, mut b2) = (T::ZERO, T::ZERO);
        for i in 0..4 {
            let (m, s) = (q[i] - p[i], q[i] + p[i]);
            a2 += m * m;
            b2 += s * s;
        }
        let (sa, sb) = (a2.sqrt(), b2.sqrt());
        let h = T::TWO * crate::spatial::atan::atan2(sa, sb);
        let sin_h = sa * sb * T::HALF;
        let dsg = d * sg;
        for (o, &t) in out.iter_mut().zip(ts) {
            *o = if t > T::ZERO && t < T::ONE {
                let (st, ct) = (t * h).sin_cos();
                let k = if sin_h > T::ZERO { st / sin_h } else { t };
                let k0 = ct - dsg * k;
                UnitQuaternion::from_wxyz_unchecked(core::array::from_fn(|i| p[i] * k0 + q[i] * k))
            } else {
                a.slerp(b, t)
            };
        }
        Ok(())
    }

    /// The weighted sum of outer products `M = sum w_i q_i q_i^T` (all weights 1 if `None`):
    /// the symmetric 4x4 matrix (order w, x, y, z) whose top eigenvector is the chordal mean.
    /// Compensated: within 2 eps of the exact sum of the rounded terms plus `O(n eps^2)` of
    /// their magnitudes. Weights are used as given (finite; the caller normalises).
    ///
    /// ```
    /// use rotkit::{batch::Isa, UnitQuaternion};
    /// let q: UnitQuaternion = UnitQuaternion::from_wxyz([0.6, 0.8, 0.0, 0.0])?;
    /// let m = Isa::best().outer_product_sum(&[q; 3], None)?;
    /// assert!((m[0][1] - 3.0 * 0.48).abs() < 1e-15 && m[1][0] == m[0][1]);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn outer_product_sum<T: Real>(
        self,
        qs: &[UnitQuaternion<T>],
        weights: Option<&[T]>,
    ) -> Result<[[T; 4]; 4]> {
        if let Some(w) = weights {
            check_len(qs.len(), w.len())?;
        }
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        let u = match self.avx2() {
            Some(t) => t.outer_sum(qs, weights),
            None => kernels::outer_sum(qs, weights),
        };
        #[cfg(not(all(feature = "std", target_arch = "x86_64")))]
        let u = kernels::outer_sum(qs, weights);
        Ok([
            [u[0], u[1], u[2], u[3]],
            [u[1], u[4], u[5], u[6]],
            [u[2], u[5], u[7], u[8]],
            [u[3], u[6], u[8], u[9]],
        ])
    }
}
