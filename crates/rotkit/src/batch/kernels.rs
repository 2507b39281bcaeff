//! The portable kernels: fixed-size chunks of [`L`] elements, gathered into
//! structure-of-arrays lanes, computed lane by lane with the scalar library's own functions,
//! and scattered back. The lane loops have a constant trip count and no branches, so LLVM
//! vectorises them (with the baseline SSE2 here, with AVX2 when `super::x86` compiles the
//! same code under `#[target_feature]`). Rust never contracts `a * b + c` into a fused
//! multiply-add, so every lane computes exactly the scalar function's operations in its order:
//! the results are bit-for-bit those of the scalar functions.

// The lane loops index several arrays at one lane index: the shape LLVM vectorises.
#![allow(clippy::needless_range_loop)]

use crate::{Real, RotationMatrix, UnitQuaternion, Vector3};

/// Elements per chunk: two AVX2 registers of f64, one of f32.
pub(crate) const L: usize = 8;

// One chunk of vectors as three lanes.
#[inline(always)]
fn gather3<T: Real>(s: &[Vector3<T>]) -> [[T; L]; 3] {
    let mut a = [[T::ZERO; L]; 3];
    for (l, p) in s.iter().take(L).enumerate() {
        a[0][l] = p.x;
        a[1][l] = p.y;
        a[2][l] = p.z;
    }
    a
}

#[inline(always)]
fn scatter3<T: Real>(a: &[[T; L]; 3], d: &mut [Vector3<T>]) {
    for (l, p) in d.iter_mut().take(L).enumerate() {
        *p = Vector3::new(a[0][l], a[1][l], a[2][l]);
    }
}

#[inline(always)]
fn gather4<T: Real>(s: &[UnitQuaternion<T>]) -> [[T; L]; 4] {
    let mut a = [[T::ZERO; L]; 4];
    for (l, q) in s.iter().take(L).enumerate() {
        let c = q.to_wxyz();
        a[0][l] = c[0];
        a[1][l] = c[1];
        a[2][l] = c[2];
        a[3][l] = c[3];
    }
    a
}

#[inline(always)]
fn scatter4<T: Real>(a: &[[T; L]; 4], d: &mut [UnitQuaternion<T>]) {
    for (l, q) in d.iter_mut().take(L).enumerate() {
        *q = UnitQuaternion::from_wxyz_unchecked([a[0][l], a[1][l], a[2][l], a[3][l]]);
    }
}

#[inline(always)]
fn vec_at<T: Real>(a: &[[T; L]; 3], l: usize) -> Vector3<T> {
    Vector3::new(a[0][l], a[1][l], a[2][l])
}

#[inline(always)]
fn quat_at<T: Real>(a: &[[T; L]; 4], l: usize) -> UnitQuaternion<T> {
    UnitQuaternion::from_wxyz_unchecked([a[0][l], a[1][l], a[2][l], a[3][l]])
}

/// `dst[i] = f(src[i])` for points, in chunks of SoA lanes.
#[inline(always)]
pub(crate) fn map_points<T: Real, F: Fn(Vector3<T>) -> Vector3<T>>(
    src: &[Vector3<T>],
    dst: &mut [Vector3<T>],
    f: F,
) {
    let mut si = src.chunks_exact(L);
    let mut di = dst.chunks_exact_mut(L);
    for (s, d) in (&mut si).zip(&mut di) {
        let a = gather3(s);
        let mut o = [[T::ZERO; L]; 3];
        for l in 0..L {
            let r = f(vec_at(&a, l));
            o[0][l] = r.x;
            o[1][l] = r.y;
            o[2][l] = r.z;
        }
        scatter3(&o, d);
    }
    for (s, d) in si.remainder().iter().zip(di.into_remainder()) {
        *d = f(*s);
    }
}

/// `dst[i] = R src[i]` on structure-of-arrays points (no gathering at all).
#[inline(always)]
pub(crate) fn rotate_soa<T: Real>(r: RotationMatrix<T>, src: [&[T]; 3], dst: [&mut [T]; 3]) {
    let [sx, sy, sz] = src;
    let [dx, dy, dz] = dst;
    let n = sx.len();
    let (sx, sy, sz) = (&sx[..n], &sy[..n], &sz[..n]);
    let (dx, dy, dz) = (&mut dx[..n], &mut dy[..n], &mut dz[..n]);
    for i in 0..n {
        let p = r * Vector3::new(sx[i], sy[i], sz[i]);
        dx[i] = p.x;
        dy[i] = p.y;
        dz[i] = p.z;
    }
}

/// `dst[i] = qs[i] src[i]` (each point by its own rotation, the 15-operation form).
#[inline(always)]
pub(crate) fn rotate_each<T: Real>(
    qs: &[UnitQuaternion<T>],
    src: &[Vector3<T>],
    dst: &mut [Vector3<T>],
) {
    let mut qi = qs.chunks_exact(L);
    let mut si = src.chunks_exact(L);
    let mut di = dst.chunks_exact_mut(L);
    for ((q, s), d) in (&mut qi).zip(&mut si).zip(&mut di) {
        let qa = gather4(q);
        let a = gather3(s);
        let mut o = [[T::ZERO; L]; 3];
        for l in 0..L {
            let r = quat_at(&qa, l).rotate(vec_at(&a, l));
            o[0][l] = r.x;
            o[1][l] = r.y;
            o[2][l] = r.z;
        }
        scatter3(&o, d);
    }
    for ((q, s), d) in qi
        .remainder()
        .iter()
        .zip(si.remainder())
        .zip(di.into_remainder())
    {
        *d = q.rotate(*s);
    }
}

/// `out[i] = a[i] * b[i]` (Hamilton product: `b[i]` first).
#[inline(always)]
pub(crate) fn compose<T: Real>(
    a: &[UnitQuaternion<T>],
    b: &[UnitQuaternion<T>],
    out: &mut [UnitQuaternion<T>],
) {
    let mut ai = a.chunks_exact(L);
    let mut bi = b.chunks_exact(L);
    let mut oi = out.chunks_exact_mut(L);
    for ((x, y), d) in (&mut ai).zip(&mut bi).zip(&mut oi) {
        let xa = gather4(x);
        let ya = gather4(y);
        let mut o = [[T::ZERO; L]; 4];
        for l in 0..L {
            let r = quat_at(&xa, l).mul_quat(quat_at(&ya, l)).to_wxyz();
            for (k, c) in r.into_iter().enumerate() {
                o[k][l] = c;
            }
        }
        scatter4(&o, d);
    }
    for ((x, y), d) in ai
        .remainder()
        .iter()
        .zip(bi.remainder())
        .zip(oi.into_remainder())
    {
        *d = x.mul_quat(*y);
    }
}

/// `out[i] = qs[i].to_rotation_matrix()`.
#[inline(always)]
pub(crate) fn quat_to_matrix<T: Real>(qs: &[UnitQuaternion<T>], out: &mut [RotationMatrix<T>]) {
    let mut qi = qs.chunks_exact(L);
    let mut oi = out.chunks_exact_mut(L);
    for (q, d) in (&mut qi).zip(&mut oi) {
        let qa = gather4(q);
        let mut o = [[T::ZERO; L]; 9];
        for l in 0..L {
            let c = quat_at(&qa, l).to_rotation_matrix().to_cols();
            for (k, x) in c.into_iter().flatten().enumerate() {
                o[k][l] = x;
            }
        }
        for (l, m) in d.iter_mut().take(L).enumerate() {
            *m = RotationMatrix::from_cols_unchecked([
                [o[0][l], o[1][l], o[2][l]],
                [o[3][l], o[4][l], o[5][l]],
                [o[6][l], o[7][l], o[8][l]],
            ]);
        }
    }
    for (q, d) in qi.remainder().iter().zip(oi.into_remainder()) {
        *d = q.to_rotation_matrix();
    }
}

// Knuth's TwoSum: `s + e = a + b` exactly, branch-free (6 operations), so the lanes vectorise
// (Neumaier's variant in `uses::average` branches on `|s| >= |x|`).
#[inline(always)]
fn two_sum<T: Real>(a: T, b: T) -> (T, T) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// The pairs `(i, j)`, `i <= j`, of the outer-product sum, in its output order.
pub(crate) const IJ: [(usize, usize); 10] = [
    (0, 0),
    (0, 1),
    (0, 2),
    (0, 3),
    (1, 1),
    (1, 2),
    (1, 3),
    (2, 2),
    (2, 3),
    (3, 3),
];

/// Matrices to quaternions: the scalar function per element (its four-way branch).
pub(crate) fn matrix_to_quat<T: Real>(rs: &[RotationMatrix<T>], out: &mut [UnitQuaternion<T>]) {
    for (o, r) in out.iter_mut().zip(rs) {
        *o = r.to_quaternion();
    }
}

/// The weighted sum of outer products `sum w_i q_i q_i^T` (upper triangle, row-major order
/// `ww, wx, wy, wz, xx, xy, xz, yy, yz, zz`), compensated per lane: element `i` of the full
/// chunks goes to lane `i mod L`.
#[inline(always)]
pub(crate) fn outer_sum<T: Real>(qs: &[UnitQuaternion<T>], w: Option<&[T]>) -> [T; 10] {
    let mut s = [[T::ZERO; L]; 10];
    let mut c = [[T::ZERO; L]; 10];
    let ones = [T::ONE; L];
    let mut qi = qs.chunks_exact(L);
    let mut k = 0;
    for q in &mut qi {
        let a = gather4(q);
        let wl: [T; L] = match w {
            Some(w) => {
                let mut x = [T::ZERO; L];
                for (l, v) in w.iter().skip(k).take(L).enumerate() {
                    x[l] = *v;
                }
                x
            }
            None => ones,
        };
        for (e, &(i, j)) in IJ.iter().enumerate() {
            for l in 0..L {
                let t = wl[l] * a[i][l] * a[j][l];
                let (sum, err) = two_sum(s[e][l], t);
                s[e][l] = sum;
                c[e][l] += err;
            }
        }
        k += L;
    }
    outer_finish(&s, &c, qi.remainder(), w.map(|w| w.get(k..).unwrap_or(&[])))
}

/// The end of [`outer_sum`] (shared with the AVX2 kernel, so both give the same bits): the
/// lanes in order, then the tail's terms, one compensated sum per entry.
#[inline(always)]
pub(crate) fn outer_finish<T: Real>(
    s: &[[T; L]; 10],
    c: &[[T; L]; 10],
    tail: &[UnitQuaternion<T>],
    tail_w: Option<&[T]>,
) -> [T; 10] {
    let mut out = [T::ZERO; 10];
    for (e, &(i, j)) in IJ.iter().enumerate() {
        let (mut sum, mut comp) = (T::ZERO, T::ZERO);
        for l in 0..L {
            let (t, err) = two_sum(sum, s[e][l]);
            sum = t;
            comp += err + c[e][l];
        }
        for (m, q) in tail.iter().enumerate() {
            let a = q.to_wxyz();
            let wm = tail_w.and_then(|w| w.get(m).copied()).unwrap_or(T::ONE);
            let (t, err) = two_sum(sum, wm * a[i] * a[j]);
            sum = t;
            comp += err;
        }
        out[e] = sum + comp;
    }
    out
}
