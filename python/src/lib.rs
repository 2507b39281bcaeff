//! The Python extension `rotkit._rotkit`: batch functions over flat, C-contiguous float64
//! buffers (the Python package `rotkit` shapes, broadcasts and checks them), and the keyframe
//! classes. Quaternions cross the boundary scalar last (`x, y, z, w`), as scipy stores them;
//! matrices by rows. Every number comes from the `rotkit` library; a rotkit `Error` becomes a
//! `ValueError` carrying its message and the index of the element it concerns.

use std::mem::MaybeUninit;

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rotkit::batch::Isa;
use rotkit::degrees::radians_to_degrees;
use rotkit::f64::{
    Displacement3, Matrix3, Mrp, RotationMatrix, RotationSpline as RkSpline, RotationVector,
    Slerp as RkSlerp, Twist3, UnitQuaternion, UnitVector3, Vector3,
};
use rotkit::uses::interpolate::SplineEnds;
use rotkit::{Error, EulerAxes, EulerConvention, Frame, VelocityFrame};

/// Batches at least this long run with the GIL released (below it, releasing costs more than
/// the work: about a microsecond against tens of nanoseconds per element).
const DETACH: usize = 2048;

/// Batches at least this long go through rotkit's batch kernels (`rotkit::batch`, AVX2 where
/// the CPU has it; bit-for-bit the scalar functions); shorter ones, single rotations among
/// them, take the scalar loop, which has no chunk buffers to set up.
const KERNEL: usize = 64;

/// The batch kernels run on chunks of this many records, reordered from scipy's scalar-last
/// layout into stack buffers that stay in the L1 cache (256 quaternions: 8 KiB).
const CHUNK: usize = 256;

type Arr<'py> = PyReadonlyArray1<'py, f64>;
type Out<'py> = Bound<'py, PyArray1<f64>>;

fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn slice<'a>(a: &'a Arr<'_>) -> PyResult<&'a [f64]> {
    a.as_slice()
        .map_err(|_| value_error("internal: array is not contiguous"))
}

/// What a batch function returns: a numpy array filled in place ([`filled`]), or a Rust `Vec`
/// handed over to numpy (for results whose length is known only at the end).
trait IntoOut<'py> {
    fn into_out(self, py: Python<'py>) -> Out<'py>;
}

impl<'py> IntoOut<'py> for Vec<f64> {
    fn into_out(self, py: Python<'py>) -> Out<'py> {
        PyArray1::from_vec(py, self)
    }
}

impl<'py> IntoOut<'py> for Out<'py> {
    fn into_out(self, _py: Python<'py>) -> Out<'py> {
        self
    }
}

fn out<'py>(py: Python<'py>, v: impl IntoOut<'py>) -> Out<'py> {
    v.into_out(py)
}

/// A numpy array of `len` numbers, every one written by `fill` on its buffer (with the GIL
/// released for long batches). Allocated uninitialised, as `np.empty`: zeroing first would
/// be a second pass over the output (a third of the time of a 1e5 `as_matrix`).
fn filled<'py, R: Send, E: Send>(
    py: Python<'py>,
    len: usize,
    long: bool,
    fill: impl FnOnce(&mut [MaybeUninit<f64>]) -> Result<R, E> + Send,
) -> PyResult<Result<(Out<'py>, R), E>> {
    // SAFETY: `new` allocates a fresh C-contiguous array of `len` f64s that no other code has
    // seen. It is viewed as `MaybeUninit<f64>` (so nothing uninitialised is ever read through a
    // reference), only written by `fill`, and returned only when `fill` succeeds; every caller
    // writes all `len` elements on success (its records cover the output exactly). On failure
    // the array is dropped unread (f64 has no drop glue). An empty array's pointer is not
    // used.
    let arr = unsafe { PyArray1::<f64>::new(py, len, false) };
    let o: &mut [MaybeUninit<f64>] = if len == 0 {
        &mut []
    } else {
        unsafe { std::slice::from_raw_parts_mut(arr.data().cast::<MaybeUninit<f64>>(), len) }
    };
    let r = if long { py.detach(|| fill(o)) } else { fill(o) };
    Ok(r.map(|v| (arr, v)))
}

/// The fewest records a thread takes in a long batch of a function costing tens of
/// nanoseconds a record (the transcendental ones: exp, log, Euler angles, slerp): a part is
/// then some 100 us of work, against a thread's start-up of some tens of microseconds.
const HEAVY: usize = 1 << 12;

/// The same for the functions of a few nanoseconds a record (products, matrices, points),
/// which are bound by memory and by the page faults of a fresh output: measured on 10^5
/// points by one rotation, two threads were slower than one; so only batches past 10^6
/// are split.
const LIGHT: usize = 1 << 19;

/// How many threads long batches use: `ROTKIT_NUM_THREADS` if set to a positive integer,
/// else the machine's available parallelism (read once).
fn threads() -> usize {
    static N: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *N.get_or_init(|| {
        std::env::var("ROTKIT_NUM_THREADS")
            .ok()
            .and_then(|v| v.trim().parse::<usize>().ok())
            .filter(|&k| k > 0)
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |k| k.get()))
    })
}

/// As [`filled`] for `n` records of `size` numbers each: `fill(k0, part)` writes records
/// `k0 ..` into `part` (whole records). Long batches are split into contiguous parts filled on
/// scoped threads, with the GIL released; each record's numbers are the same whichever part
/// computes it (the functions are elementwise), so the result does not depend on the thread
/// count. Returns every part's result in record order (callers take the first error: the
/// one with the lowest record index, as a serial loop would report).
fn filled_records<'py, R: Send, E: Send>(
    py: Python<'py>,
    n: usize,
    size: usize,
    part: usize,
    fill: impl Fn(usize, &mut [MaybeUninit<f64>]) -> Result<R, E> + Sync,
) -> PyResult<Result<(Out<'py>, Vec<R>), E>> {
    let parts = threads().min(n / part).max(1);
    let r = filled(py, n * size, n >= DETACH, |o| {
        if parts == 1 {
            return fill(0, o).map(|r| vec![r]);
        }
        let per = n.div_ceil(parts);
        let fill = &fill;
        std::thread::scope(|s| {
            // Parts 1.. on new threads, part 0 on this one (which would otherwise only wait).
            let mut chunks = o.chunks_mut(per * size);
            let first = chunks.next().unwrap_or(&mut []);
            let handles: Vec<_> = chunks
                .enumerate()
                .map(|(i, part)| s.spawn(move || fill((i + 1) * per, part)))
                .collect();
            let mut results = vec![fill(0, first)];
            // A part that panicked re-raises here (as the serial loop would have panicked).
            results.extend(
                handles
                    .into_iter()
                    .map(|h| h.join().unwrap_or_else(|p| std::panic::resume_unwind(p))),
            );
            results.into_iter().collect::<Result<Vec<R>, E>>()
        })
    })?;
    Ok(r)
}

/// Writes a record into uninitialised output.
#[inline]
fn put(o: &mut [MaybeUninit<f64>], v: &[f64]) {
    for (d, s) in o.iter_mut().zip(v) {
        d.write(*s);
    }
}

fn quat(x: &[f64]) -> UnitQuaternion {
    // Stored quaternions are unit (made by `from_quat` or by rotkit): no check on the hot path.
    UnitQuaternion::from_xyzw_unchecked([x[0], x[1], x[2], x[3]])
}

fn vec3(x: &[f64]) -> Vector3 {
    Vector3::new(x[0], x[1], x[2])
}

fn v3(v: Vector3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// `f` over the `I`-element records of `x`, each giving `O` numbers; the GIL released for long
/// batches. An error names the record: "`what` k: message".
fn map<'py, const I: usize, const O: usize, F>(
    py: Python<'py>,
    part: usize,
    x: &[f64],
    what: &str,
    f: F,
) -> PyResult<Out<'py>>
where
    F: Fn(&[f64]) -> Result<[f64; O], Error> + Sync,
{
    map_i::<I, O, _>(py, part, x, what, |_, r| f(r))
}

/// The number of `size`-number records in a buffer of `len` numbers; an error if it is not a
/// whole number (the Python side always passes whole records; a direct caller might not).
fn records(len: usize, size: usize, what: &str) -> PyResult<usize> {
    if len % size == 0 {
        Ok(len / size)
    } else {
        Err(value_error(format!(
            "{len} numbers are not whole records of {size} ({what})"
        )))
    }
}

/// As [`map`], `f` also given the record's index.
fn map_i<'py, const I: usize, const O: usize, F>(
    py: Python<'py>,
    part: usize,
    x: &[f64],
    what: &str,
    f: F,
) -> PyResult<Out<'py>>
where
    F: Fn(usize, &[f64]) -> Result<[f64; O], Error> + Sync,
{
    records(x.len(), I, what)?;
    let n = x.len() / I;
    let r = filled_records(py, n, O, part, |k0, o| {
        let xs = x[I * k0..].chunks_exact(I);
        for (k, (xi, oi)) in xs.zip(o.chunks_exact_mut(O)).enumerate() {
            put(oi, &f(k0 + k, xi).map_err(|e| (k0 + k, e))?);
        }
        Ok(())
    })?;
    r.map(|(a, _)| a)
        .map_err(|(k, e): (usize, Error)| value_error(format!("{what} {k}: {e}")))
}

/// As [`map`] for a function that cannot fail (the loop then has no early exit).
fn map_ok<'py, const I: usize, const O: usize, F>(
    py: Python<'py>,
    part: usize,
    x: &[f64],
    f: F,
) -> PyResult<Out<'py>>
where
    F: Fn(&[f64]) -> [f64; O] + Sync,
{
    records(x.len(), I, "record")?;
    let n = x.len() / I;
    let r = filled_records(py, n, O, part, |k0, o| {
        for (xi, oi) in x[I * k0..].chunks_exact(I).zip(o.chunks_exact_mut(O)) {
            put(oi, &f(xi));
        }
        Ok::<(), ()>(())
    })?;
    r.map(|(a, _)| a).map_err(|()| value_error("internal"))
}

/// As [`map`] over pairs of records of two equally long batches.
fn map2<'py, const I: usize, const J: usize, const O: usize, F>(
    py: Python<'py>,
    part: usize,
    x: &[f64],
    y: &[f64],
    what: &str,
    f: F,
) -> PyResult<Out<'py>>
where
    F: Fn(&[f64], &[f64]) -> Result<[f64; O], Error> + Sync,
{
    let n = records(x.len(), I, what)?;
    if records(y.len(), J, what)? != n {
        return Err(value_error(format!(
            "{n} records in the first batch and {} in the second",
            y.len() / J
        )));
    }
    let r = filled_records(py, n, O, part, |k0, o| {
        for (k, ((xi, yi), oi)) in x[I * k0..]
            .chunks_exact(I)
            .zip(y[J * k0..].chunks_exact(J))
            .zip(o.chunks_exact_mut(O))
            .enumerate()
        {
            put(oi, &f(xi, yi).map_err(|e| (k0 + k, e))?);
        }
        Ok(())
    })?;
    r.map(|(a, _)| a)
        .map_err(|(k, e): (usize, Error)| value_error(format!("{what} {k}: {e}")))
}

/// A point given to be mapped: finite, or an error.
fn point_in(p: &[f64]) -> Result<Vector3, Error> {
    if p.iter().all(|c| c.is_finite()) {
        Ok(vec3(p))
    } else {
        Err(Error::NotFinite { what: "vector" })
    }
}

/// A mapped point: finite, or an error saying it overflows (a rotation keeps the length, but
/// components near the float range's end can round over it; a translation can add over it).
fn point_out(p: Vector3, given: &[f64]) -> Result<[f64; 3], Error> {
    let v = v3(p);
    if v.iter().all(|c| c.is_finite()) {
        Ok(v)
    } else {
        Err(Error::TooLarge {
            what: "vector component (its image overflows)",
            value: given.iter().fold(0.0, |m: f64, c| m.max(c.abs())),
            limit: f64::MAX,
        })
    }
}

fn frame_of(name: &str) -> PyResult<VelocityFrame> {
    match name {
        "body" => Ok(VelocityFrame::Body),
        "space" => Ok(VelocityFrame::Space),
        _ => Err(value_error(format!(
            "frame must be 'body' or 'space', got {name:?}"
        ))),
    }
}

/// A buffer of `3 n` numbers seen as `n` points, without a copy.
fn points(x: &[f64]) -> &[Vector3] {
    // SAFETY: `Vector3<f64>` is `#[repr(C)]` with exactly three `f64` fields (x, y, z), so it
    // has size 24, alignment 8 and no padding: `x.len() / 3` of them occupy the first
    // `3 * (x.len() / 3)` numbers of `x`, which are initialised, aligned to 8 (a `&[f64]`) and
    // borrowed for the returned lifetime; any bit pattern is a valid `f64`. Shared borrow in,
    // shared borrow out, so nothing is written through it.
    unsafe { std::slice::from_raw_parts(x.as_ptr().cast::<Vector3>(), x.len() / 3) }
}

/// Loads a chunk of scalar-last quaternions into rotkit's (scalar-first) order, inverted if
/// `inverse`; returns the filled part of `buf`.
fn load_quats<'b>(
    x: &[f64],
    inverse: bool,
    buf: &'b mut [UnitQuaternion; CHUNK],
) -> &'b [UnitQuaternion] {
    let m = x.len() / 4;
    for (d, s) in buf.iter_mut().zip(x.chunks_exact(4)) {
        let q = quat(s);
        *d = if inverse { q.inverse() } else { q };
    }
    &buf[..m]
}

/// Writes mapped points out, all finite; `Err` (nothing meaningful written) if one is not
/// (the caller then reruns the checked scalar path for the exact error). A plain copy and a
/// branch-free check of the whole chunk, both of which vectorise: a per-number early exit
/// cost more than the rotation itself.
fn put_points(pts: &[Vector3], o: &mut [MaybeUninit<f64>]) -> Result<(), ()> {
    // SAFETY: as in `points`: `Vector3<f64>` is `#[repr(C)]` of three `f64`, no padding, so
    // `pts` is `3 pts.len()` initialised, aligned numbers, borrowed shared for this call.
    let flat = unsafe { std::slice::from_raw_parts(pts.as_ptr().cast::<f64>(), 3 * pts.len()) };
    if !all_finite(flat) {
        return Err(());
    }
    for (d, s) in o.iter_mut().zip(flat) {
        d.write(*s);
    }
    Ok(())
}

/// Whether every number is finite: `x * 0` is 0 for a finite `x` and NaN for an infinity or
/// a NaN, summed in eight independent lanes so that the loop vectorises (a `bool` fold or an
/// early exit did not, and cost as much as the rotation it checked).
fn all_finite(xs: &[f64]) -> bool {
    let mut acc = [0.0f64; 8];
    let mut it = xs.chunks_exact(8);
    for c in &mut it {
        for (a, x) in acc.iter_mut().zip(c) {
            *a += x * 0.0;
        }
    }
    let rest = it.remainder().iter().fold(0.0, |a, x| a + x * 0.0);
    acc.iter().sum::<f64>() + rest == 0.0
}

fn quats(x: &[f64]) -> Vec<UnitQuaternion> {
    x.chunks_exact(4).map(quat).collect()
}

fn flat_quats(q: &[UnitQuaternion]) -> Vec<f64> {
    q.iter().flat_map(|q| q.to_xyzw()).collect()
}

fn vecs(x: &[f64]) -> Vec<Vector3> {
    x.chunks_exact(3).map(vec3).collect()
}

// ---------------------------------------------------------------- representations

/// Normalised quaternions (x, y, z, w) from raw ones in either order.
#[pyfunction]
fn from_quat<'py>(py: Python<'py>, q: Arr<'py>, scalar_first: bool) -> PyResult<Out<'py>> {
    let v = map::<4, 4, _>(py, LIGHT, slice(&q)?, "quaternion", |x| {
        let u = if scalar_first {
            UnitQuaternion::from_wxyz([x[0], x[1], x[2], x[3]])
        } else {
            UnitQuaternion::from_xyzw([x[0], x[1], x[2], x[3]])
        }?;
        Ok(u.to_xyzw())
    })?;
    Ok(out(py, v))
}

/// The canonical sign (w > 0, or w = 0 and the first non-zero of x, y, z positive).
#[pyfunction]
fn canonical<'py>(py: Python<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let v = map::<4, 4, _>(py, LIGHT, slice(&q)?, "quaternion", |x| {
        Ok(quat(x).canonical().to_xyzw())
    })?;
    Ok(out(py, v))
}

/// Rotation matrices, by rows. A fused scalar loop: the batch kernel `quat_to_matrix` (with
/// the reorder into rotkit's layout and the transpose of its column-major output) measured
/// 1.5x slower; the loop's time is mostly the first writes to the fresh output's pages.
#[pyfunction]
fn as_matrix<'py>(py: Python<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let v = map_ok::<4, 9, _>(py, LIGHT, slice(&q)?, |x| {
        let r = quat(x).to_rotation_matrix().to_rows();
        [
            r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
        ]
    })?;
    Ok(out(py, v))
}

/// Quaternions of matrices (by rows): of the nearest rotation (the orthogonal polar factor)
/// unless `assume_valid`.
#[pyfunction]
fn from_matrix<'py>(py: Python<'py>, m: Arr<'py>, assume_valid: bool) -> PyResult<Out<'py>> {
    let v = map::<9, 4, _>(py, LIGHT, slice(&m)?, "rotation matrix", |x| {
        let rows = [[x[0], x[1], x[2]], [x[3], x[4], x[5]], [x[6], x[7], x[8]]];
        if assume_valid {
            if !x.iter().all(|v| v.is_finite()) {
                return Err(Error::NotFinite { what: "matrix" });
            }
            // Unchecked: a matrix far from orthonormal gives a quaternion off the unit
            // sphere, normalised here.
            let q = RotationMatrix::from_rows_unchecked(rows).to_quaternion();
            return Ok(shepperd_sign(UnitQuaternion::new_normalize(
                q.w(),
                q.x(),
                q.y(),
                q.z(),
            )?));
        }
        let r = RotationMatrix::from_matrix_nearest(Matrix3::from_rows(rows))?;
        Ok(shepperd_sign(r.to_quaternion()))
    })?;
    Ok(out(py, v))
}

/// scipy's sign for a quaternion from a matrix (Shepperd's choice): the component of largest
/// magnitude positive, ties to the first of x, y, z, w. A sign only: the rotation is the same.
fn shepperd_sign(q: UnitQuaternion) -> [f64; 4] {
    let v = q.to_xyzw();
    let mut k = 0;
    for i in 1..4 {
        if v[i].abs() > v[k].abs() {
            k = i;
        }
    }
    if v[k] < 0.0 { v.map(|c| -c) } else { v }
}

/// Quaternions of rotation vectors (radians, or degrees: the length an angle in degrees,
/// its half-angle sine and cosine reduced exactly, so 90 and 180 give exact components).
#[pyfunction]
fn from_rotvec<'py>(py: Python<'py>, v: Arr<'py>, degrees: bool) -> PyResult<Out<'py>> {
    let o = map::<3, 4, _>(py, HEAVY, slice(&v)?, "rotation vector", |x| {
        let r = RotationVector::new(vec3(x))?;
        if !degrees {
            return Ok(r.to_quaternion().to_xyzw());
        }
        let len = r.length();
        if len == 0.0 {
            return Ok([0.0, 0.0, 0.0, 1.0]);
        }
        let axis = UnitVector3::new(x[0], x[1], x[2])?;
        Ok(UnitQuaternion::from_axis_angle_degrees(axis, len).to_xyzw())
    })?;
    Ok(out(py, o))
}

#[pyfunction]
fn as_rotvec<'py>(py: Python<'py>, q: Arr<'py>, degrees: bool) -> PyResult<Out<'py>> {
    let o = map::<4, 3, _>(py, HEAVY, slice(&q)?, "quaternion", |x| {
        let q = quat(x);
        if !degrees {
            return Ok(v3(RotationVector::from_quaternion(q).vector()));
        }
        // The axis times the angle in degrees (rounded once), so a quarter turn gives 90.
        let aa = rotkit::AxisAngle::from_quaternion(q);
        let a = radians_to_degrees(aa.angle());
        Ok(aa.axis().map_or([0.0; 3], |n| n.to_array().map(|c| c * a)))
    })?;
    Ok(out(py, o))
}

/// The rotation of Euler angles in degrees about 1 to 3 axes (as the `rot` tool): the
/// three-axis form with zero trailing angles, each elementary rotation with its half-angle
/// reduced exactly (multiples of 90 degrees give exact components).
fn euler_degrees(axes: EulerAxes, x: &[f64]) -> Result<[f64; 4], Error> {
    let e = axes.to_euler_angles(x)?;
    Ok(UnitQuaternion::from_euler_degrees(e.angles(), e.convention()).to_xyzw())
}

#[pyfunction]
fn from_mrp<'py>(py: Python<'py>, v: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<3, 4, _>(py, HEAVY, slice(&v)?, "MRP", |x| {
        let p = Mrp::new(vec3(x))?;
        let q = p.to_quaternion();
        // scipy's sign: w = (1 - |p|^2) / (1 + |p|^2), negative beyond |p| = 1 (the shadow).
        let s = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
        Ok(if (s > 1.0 && q.w() > 0.0) || (s < 1.0 && q.w() < 0.0) {
            q.negated()
        } else {
            q
        }
        .to_xyzw())
    })?;
    Ok(out(py, o))
}

#[pyfunction]
fn as_mrp<'py>(py: Python<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<4, 3, _>(py, HEAVY, slice(&q)?, "quaternion", |x| {
        Ok(v3(Mrp::from_quaternion(quat(x)).vector()))
    })?;
    Ok(out(py, o))
}

/// Quaternions of Euler angles: `seq` one to three letters as scipy spells them, `angles` in
/// radians, `len(seq)` per rotation.
#[pyfunction]
fn from_euler<'py>(
    py: Python<'py>,
    seq: &str,
    angles: Arr<'py>,
    degrees: bool,
) -> PyResult<Out<'py>> {
    let axes: EulerAxes = seq.parse().map_err(value_error)?;
    let a = slice(&angles)?;
    let f = |x: &[f64]| {
        if degrees {
            euler_degrees(axes, x)
        } else {
            Ok(axes.to_quaternion(x)?.to_xyzw())
        }
    };
    let o = match axes.len() {
        1 => map::<1, 4, _>(py, HEAVY, a, "Euler angles", f),
        2 => map::<2, 4, _>(py, HEAVY, a, "Euler angles", f),
        _ => map::<3, 4, _>(py, HEAVY, a, "Euler angles", f),
    }?;
    Ok(out(py, o))
}

/// Euler angles of quaternions in a three-axis convention, and the smallest distance from
/// gimbal lock among them (radians; infinity for none).
#[pyfunction]
fn as_euler<'py>(
    py: Python<'py>,
    seq: &str,
    q: Arr<'py>,
    degrees: bool,
) -> PyResult<(Out<'py>, f64)> {
    let c: EulerConvention = seq.parse().map_err(value_error)?;
    let x = slice(&q)?;
    let n = x.len() / 4;
    let (o, nears) = filled_records(py, n, 3, HEAVY, |k0, o| {
        let mut near = f64::INFINITY;
        for (r, oi) in x[4 * k0..].chunks_exact(4).zip(o.chunks_exact_mut(3)) {
            let e = rotkit::EulerAngles::from_quaternion(quat(r), c);
            let a = e.angles();
            put(
                oi,
                &if degrees {
                    a.map(radians_to_degrees)
                } else {
                    a
                },
            );
            near = near.min(e.lock_distance());
        }
        Ok::<f64, ()>(near)
    })?
    .map_err(|()| value_error("internal"))?;
    let near = nears.into_iter().fold(f64::INFINITY, f64::min);
    Ok((o, near))
}

/// Radians from gimbal lock of each quaternion's Euler angles in a three-axis convention.
#[pyfunction]
fn lock_distance<'py>(py: Python<'py>, seq: &str, q: Arr<'py>) -> PyResult<Out<'py>> {
    let c: EulerConvention = seq.parse().map_err(value_error)?;
    let o = map::<4, 1, _>(py, HEAVY, slice(&q)?, "quaternion", |x| {
        Ok([rotkit::EulerAngles::from_quaternion(quat(x), c).lock_distance()])
    })?;
    Ok(out(py, o))
}

fn davenport_axes(axes: &[f64], intrinsic: bool) -> Result<rotkit::DavenportAxes, Error> {
    let unit = |k: usize| UnitVector3::new(axes[3 * k], axes[3 * k + 1], axes[3 * k + 2]);
    let frame = if intrinsic {
        Frame::Intrinsic
    } else {
        Frame::Extrinsic
    };
    rotkit::DavenportAxes::new([unit(0)?, unit(1)?, unit(2)?], frame)
}

fn finite_angles(x: &[f64]) -> Result<(), Error> {
    if x.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::NotFinite {
            what: "Davenport angles",
        })
    }
}

/// Quaternions of Davenport angles about `k` (1 to 3) unit axes: `axes` is one set (9
/// numbers, rows past `k` ignored) for all, or one set per rotation.
#[pyfunction]
fn from_davenport<'py>(
    py: Python<'py>,
    axes: Arr<'py>,
    k: usize,
    intrinsic: bool,
    angles: Arr<'py>,
) -> PyResult<Out<'py>> {
    let ax = slice(&axes)?;
    let a = slice(&angles)?;
    if !(1..=3).contains(&k) {
        return Err(value_error(format!("Expected up to 3 axes, got {k}")));
    }
    let n = records(a.len(), k, "Davenport angles")?;
    let shared = ax.len() == 9;
    if !shared && ax.len() != 9 * n {
        return Err(value_error(format!(
            "{} axis numbers for {n} rotations (9, or 9 per rotation)",
            ax.len()
        )));
    }
    let set = |i: usize| if shared { ax } else { &ax[9 * i..9 * i + 9] };
    if k == 3 {
        let one = if shared {
            Some(davenport_axes(ax, intrinsic).map_err(value_error)?)
        } else {
            None
        };
        let o = map_i::<3, 4, _>(py, HEAVY, a, "Davenport angles", |i, x| {
            finite_angles(x)?;
            let d = match one {
                Some(d) => d,
                None => davenport_axes(set(i), intrinsic)?,
            };
            Ok(d.to_quaternion([x[0], x[1], x[2]]).to_xyzw())
        })?;
        return Ok(out(py, o));
    }
    // One or two axes: the product of the elementary rotations, in the frame's order.
    let f = |i: usize, x: &[f64]| -> Result<[f64; 4], Error> {
        finite_angles(x)?;
        let s = set(i);
        let mut q = UnitQuaternion::identity();
        for (j, &t) in x.iter().enumerate() {
            let u = UnitVector3::new(s[3 * j], s[3 * j + 1], s[3 * j + 2])?;
            let e = UnitQuaternion::from_axis_angle(u, t);
            q = if intrinsic { q * e } else { e * q };
        }
        Ok(q.to_xyzw())
    };
    let o = if k == 1 {
        map_i::<1, 4, _>(py, HEAVY, a, "Davenport angles", f)?
    } else {
        map_i::<2, 4, _>(py, HEAVY, a, "Davenport angles", f)?
    };
    Ok(out(py, o))
}

/// Davenport angles (and the distance from gimbal lock) of quaternions about three axes (one
/// set for all, or one per rotation).
#[pyfunction]
fn as_davenport<'py>(
    py: Python<'py>,
    axes: Arr<'py>,
    intrinsic: bool,
    q: Arr<'py>,
) -> PyResult<Out<'py>> {
    let ax = slice(&axes)?;
    let n = records(slice(&q)?.len(), 4, "quaternions")?;
    if ax.len() != 9 && ax.len() != 9 * n {
        return Err(value_error(format!(
            "{} axis numbers for {n} rotations (9, or 9 per rotation)",
            ax.len()
        )));
    }
    let one = if ax.len() == 9 {
        Some(davenport_axes(ax, intrinsic).map_err(value_error)?)
    } else {
        None
    };
    let o = map_i::<4, 4, _>(py, HEAVY, slice(&q)?, "quaternion", |i, x| {
        let d = match one {
            Some(d) => d,
            None => davenport_axes(&ax[9 * i..9 * i + 9], intrinsic)?,
        };
        let q = quat(x);
        let (a, _) = d.from_quaternion(q);
        Ok([a[0], a[1], a[2], d.lock_distance(q)])
    })?;
    Ok(out(py, o))
}

// ---------------------------------------------------------------- operations

/// `p * q` elementwise (q applied first). A fused scalar loop: the batch kernel `compose`
/// (with the reorder and a separate renormalising pass) measured 8% slower.
#[pyfunction]
fn multiply<'py>(py: Python<'py>, p: Arr<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map2::<4, 4, 4, _>(py, LIGHT, slice(&p)?, slice(&q)?, "quaternion", |a, b| {
        // Renormalised: the product of unit quaternions drifts by about an eps per step.
        Ok((quat(a) * quat(b)).renormalize().to_xyzw())
    })?;
    Ok(out(py, o))
}

/// Rotated vectors (by the inverse rotations if `inverse`), checked record by record.
fn apply_checked<'py>(py: Python<'py>, q: &[f64], v: &[f64], inverse: bool) -> PyResult<Out<'py>> {
    let o = map2::<4, 3, 3, _>(py, LIGHT, q, v, "vector", |a, b| {
        let r = quat(a);
        let r = if inverse { r.inverse() } else { r };
        point_out(r.rotate(point_in(b)?), b)
    })?;
    Ok(out(py, o))
}

/// Rotated vectors (by the inverse rotations if `inverse`); long batches through the batch
/// kernel `rotate_each`. A non-finite image (from a non-finite vector, or one overflowing)
/// sends the call to the checked path, which names the first bad record: every image
/// component adds its vector's component (`p + 2 w (u x p) + u x 2 (u x p)`), so a
/// non-finite vector always gives a non-finite image and the images' check sees it.
#[pyfunction]
fn apply<'py>(py: Python<'py>, q: Arr<'py>, v: Arr<'py>, inverse: bool) -> PyResult<Out<'py>> {
    let (qx, vx) = (slice(&q)?, slice(&v)?);
    let n = qx.len() / 4;
    if n < KERNEL || qx.len() % 4 != 0 || vx.len() != 3 * n {
        return apply_checked(py, qx, vx, inverse);
    }
    let pts = points(vx);
    let isa = Isa::best();
    let r = filled_records(py, n, 3, LIGHT, |k0, o| {
        let mut qb = [UnitQuaternion::IDENTITY; CHUNK];
        let mut pb = [Vector3::ZERO; CHUNK];
        for ((qc, pc), oc) in qx[4 * k0..]
            .chunks(4 * CHUNK)
            .zip(pts[k0..].chunks(CHUNK))
            .zip(o.chunks_mut(3 * CHUNK))
        {
            let qs = load_quats(qc, inverse, &mut qb);
            let ps = &mut pb[..qs.len()];
            isa.rotate_each(qs, pc, ps).map_err(|_| ())?;
            put_points(ps, oc)?;
        }
        Ok(())
    })?;
    match r {
        Ok((a, _)) => Ok(a),
        Err(()) => apply_checked(py, qx, vx, inverse),
    }
}

/// All vectors rotated by one rotation (its matrix formed once); long batches through the
/// batch kernel `rotate_points_matrix`. A non-finite image sends the call to the checked
/// path: a non-finite component `p_j` makes every image component non-finite (column `j` of
/// the matrix is a unit vector, and `0 * inf` is NaN), so the images' check sees it.
#[pyfunction]
fn apply_one<'py>(py: Python<'py>, q: Arr<'py>, v: Arr<'py>, inverse: bool) -> PyResult<Out<'py>> {
    let q = slice(&q)?;
    if q.len() != 4 {
        return Err(value_error("apply_one takes one quaternion"));
    }
    let r = quat(q);
    let r = if inverse { r.inverse() } else { r };
    let m = r.to_rotation_matrix();
    let vx = slice(&v)?;
    let checked = |py| {
        map::<3, 3, _>(py, LIGHT, vx, "vector", |x| {
            point_out(m.rotate(point_in(x)?), x)
        })
    };
    let n = vx.len() / 3;
    if n < KERNEL || vx.len() % 3 != 0 {
        return Ok(out(py, checked(py)?));
    }
    let pts = points(vx);
    let isa = Isa::best();
    let r = filled_records(py, n, 3, LIGHT, |k0, o| {
        let mut pb = [Vector3::ZERO; CHUNK];
        for (pc, oc) in pts[k0..].chunks(CHUNK).zip(o.chunks_mut(3 * CHUNK)) {
            let ps = &mut pb[..pc.len()];
            isa.rotate_points_matrix(m, pc, ps).map_err(|_| ())?;
            put_points(ps, oc)?;
        }
        Ok(())
    })?;
    match r {
        Ok((a, _)) => Ok(a),
        Err(()) => Ok(out(py, checked(py)?)),
    }
}

/// Rotation angles in [0, pi].
#[pyfunction]
fn magnitude<'py>(py: Python<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<4, 1, _>(py, HEAVY, slice(&q)?, "quaternion", |x| {
        Ok([quat(x).angle()])
    })?;
    Ok(out(py, o))
}

/// Angles between pairs of rotations.
#[pyfunction]
fn angle_between<'py>(py: Python<'py>, p: Arr<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map2::<4, 4, 1, _>(py, HEAVY, slice(&p)?, slice(&q)?, "quaternion", |a, b| {
        Ok([quat(a).angle_to(quat(b))])
    })?;
    Ok(out(py, o))
}

/// `q^t` elementwise (the rotation about the same axis by t times the angle in (-pi, pi]).
#[pyfunction]
fn power<'py>(py: Python<'py>, q: Arr<'py>, t: f64) -> PyResult<Out<'py>> {
    if !t.is_finite() {
        return Err(value_error(format!("exponent must be finite, got {t}")));
    }
    let o = map::<4, 4, _>(py, HEAVY, slice(&q)?, "quaternion", |x| {
        Ok(quat(x).powf(t).to_xyzw())
    })?;
    Ok(out(py, o))
}

fn weights_of<'a>(w: &'a Option<Arr<'_>>) -> PyResult<Option<&'a [f64]>> {
    w.as_ref().map(|w| slice(w)).transpose()
}

/// The chordal L2 mean (scipy's `mean`), weighted.
#[pyfunction]
#[pyo3(signature = (q, weights=None))]
fn mean<'py>(py: Python<'py>, q: Arr<'py>, weights: Option<Arr<'py>>) -> PyResult<Out<'py>> {
    let qs = quats(slice(&q)?);
    let w = weights_of(&weights)?;
    let m = rotkit::uses::average::chordal_mean(&qs, w).map_err(value_error)?;
    Ok(out(py, m.to_xyzw().to_vec()))
}

/// The geodesic (Karcher) mean, weighted.
#[pyfunction]
#[pyo3(signature = (q, weights=None))]
fn geodesic_mean<'py>(
    py: Python<'py>,
    q: Arr<'py>,
    weights: Option<Arr<'py>>,
) -> PyResult<Out<'py>> {
    let qs = quats(slice(&q)?);
    let w = weights_of(&weights)?;
    let m = py
        .detach(|| rotkit::uses::average::geodesic_mean(&qs, w))
        .map_err(value_error)?;
    Ok(out(py, m.to_xyzw().to_vec()))
}

/// The L1 (geodesic) median, weighted.
#[pyfunction]
#[pyo3(signature = (q, weights=None))]
fn median<'py>(py: Python<'py>, q: Arr<'py>, weights: Option<Arr<'py>>) -> PyResult<Out<'py>> {
    let qs = quats(slice(&q)?);
    let w = weights_of(&weights)?;
    let m = py
        .detach(|| rotkit::uses::average::median(&qs, w))
        .map_err(value_error)?;
    Ok(out(py, m.to_xyzw().to_vec()))
}

/// Wahba's problem: (quaternion, rssd, sensitivity by rows or None).
#[pyfunction]
#[pyo3(signature = (a, b, weights=None))]
#[allow(clippy::type_complexity)]
fn align_vectors<'py>(
    py: Python<'py>,
    a: Arr<'py>,
    b: Arr<'py>,
    weights: Option<Arr<'py>>,
) -> PyResult<(Out<'py>, f64, Option<Out<'py>>)> {
    let (va, vb) = (vecs(slice(&a)?), vecs(slice(&b)?));
    let w = weights_of(&weights)?;
    let fit = rotkit::uses::align::align_vectors(&va, &vb, w).map_err(value_error)?;
    let sens = fit.sensitivity.map(|m| {
        let r = m.to_rows();
        out(py, r.iter().flatten().copied().collect::<Vec<f64>>())
    });
    let q = shepperd_sign(fit.rotation).to_vec();
    Ok((out(py, q), fit.rssd, sens))
}

// ---------------------------------------------------------------- keyframes

/// rotkit's slerp through timed keyframes.
#[pyclass(module = "rotkit._rotkit", frozen)]
struct SlerpCore(RkSlerp);

#[pymethods]
impl SlerpCore {
    #[new]
    fn new(times: Arr<'_>, q: Arr<'_>) -> PyResult<Self> {
        let qs = quats(slice(&q)?);
        RkSlerp::new(slice(&times)?, &qs)
            .map(Self)
            .map_err(value_error)
    }

    /// Rotations at the times.
    fn rotations<'py>(&self, py: Python<'py>, t: Arr<'py>) -> PyResult<Out<'py>> {
        let o = map::<1, 4, _>(py, HEAVY, slice(&t)?, "time", |x| {
            if !x[0].is_finite() {
                return Err(Error::NotFinite { what: "time" });
            }
            Ok(self.0.rotation(x[0]).to_xyzw())
        })?;
        Ok(out(py, o))
    }
}

/// rotkit's C2 rotation spline (scipy's end conditions, or natural ends).
#[pyclass(module = "rotkit._rotkit", frozen)]
struct SplineCore(RkSpline);

#[pymethods]
impl SplineCore {
    #[new]
    fn new(times: Arr<'_>, q: Arr<'_>, natural: bool) -> PyResult<Self> {
        let qs = quats(slice(&q)?);
        let ends = if natural {
            SplineEnds::Natural
        } else {
            SplineEnds::Scipy
        };
        RkSpline::with_ends(slice(&times)?, &qs, ends)
            .map(Self)
            .map_err(value_error)
    }

    /// Rotations (order 0), angular velocities (1) or accelerations (2) at the times, in the
    /// given frame.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        t: Arr<'py>,
        order: usize,
        frame: &str,
    ) -> PyResult<Out<'py>> {
        let fr = frame_of(frame)?;
        let ts = slice(&t)?;
        let finite = |x: f64| {
            if x.is_finite() {
                Ok(x)
            } else {
                Err(Error::NotFinite { what: "time" })
            }
        };
        let o = match order {
            0 => map::<1, 4, _>(py, HEAVY, ts, "time", |x| {
                Ok(self.0.rotation(finite(x[0])?).to_xyzw())
            })?,
            1 => map::<1, 3, _>(py, HEAVY, ts, "time", |x| {
                Ok(v3(self.0.angular_velocity(finite(x[0])?, fr)))
            })?,
            2 => map::<1, 3, _>(py, HEAVY, ts, "time", |x| {
                Ok(v3(self.0.angular_acceleration(finite(x[0])?, fr)))
            })?,
            _ => {
                return Err(value_error(format!(
                    "`order` must be 0, 1 or 2, got {order}"
                )));
            }
        };
        Ok(out(py, o))
    }
}

// ---------------------------------------------------------------- rotkit's extras

/// `n` rotations spread evenly (Alexa's super-Fibonacci spirals).
#[pyfunction]
fn super_fibonacci<'py>(py: Python<'py>, n: usize) -> Out<'py> {
    let s = py.detach(|| rotkit::uses::sample::super_fibonacci::<f64>(n));
    out(py, flat_quats(&s))
}

/// The Hopf-fibration grid at a resolution level (72 * 8^level rotations).
#[pyfunction]
fn hopf_grid<'py>(py: Python<'py>, level: u32) -> PyResult<Out<'py>> {
    let s = rotkit::uses::sample::hopf_grid::<f64>(level).map_err(value_error)?;
    Ok(out(py, flat_quats(&s)))
}

/// The largest angle from a probe to its nearest member of the set.
#[pyfunction]
fn covering_radius(py: Python<'_>, set: Arr<'_>, probes: Arr<'_>) -> PyResult<f64> {
    let (s, p) = (quats(slice(&set)?), quats(slice(&probes)?));
    py.detach(|| rotkit::uses::sample::covering_radius(&s, &p))
        .map_err(value_error)
}

/// The smallest angle between two members of the set.
#[pyfunction]
fn min_separation(py: Python<'_>, set: Arr<'_>) -> PyResult<f64> {
    let s = quats(slice(&set)?);
    py.detach(|| rotkit::uses::sample::min_separation(&s))
        .map_err(value_error)
}

/// Local polynomial smoothing on the group; with `rates`, also the angular velocity and
/// acceleration per sample (10 numbers each: quaternion, velocity, acceleration).
#[pyfunction]
fn smooth<'py>(
    py: Python<'py>,
    times: Arr<'py>,
    q: Arr<'py>,
    half_window: usize,
    degree: usize,
    rates: Option<&str>,
) -> PyResult<Out<'py>> {
    let (t, qs) = (slice(&times)?, quats(slice(&q)?));
    let o = match rates {
        None => flat_quats(
            &py.detach(|| rotkit::uses::smooth::smooth(t, &qs, half_window, degree))
                .map_err(value_error)?,
        ),
        Some(f) => {
            let fr = frame_of(f)?;
            let s = py
                .detach(|| rotkit::uses::smooth::smooth_with_rates(t, &qs, half_window, degree, fr))
                .map_err(value_error)?;
            s.iter()
                .flat_map(|s| {
                    let mut r = s.rotation.to_xyzw().to_vec();
                    r.extend(v3(s.angular_velocity));
                    r.extend(v3(s.angular_acceleration));
                    r
                })
                .collect()
        }
    };
    Ok(out(py, o))
}

/// Angular velocities at the samples, by finite differences on the group (order 2 or 4).
#[pyfunction]
fn angular_velocity_from_samples<'py>(
    py: Python<'py>,
    times: Arr<'py>,
    q: Arr<'py>,
    order: usize,
    frame: &str,
) -> PyResult<Out<'py>> {
    let fr = frame_of(frame)?;
    let (t, qs) = (slice(&times)?, quats(slice(&q)?));
    let w = py
        .detach(|| rotkit::uses::motion::angular_velocity_from_samples(t, &qs, order, fr))
        .map_err(value_error)?;
    Ok(out(py, w.into_iter().flat_map(v3).collect::<Vec<f64>>()))
}

/// Fourth-order Magnus integration of sampled angular velocities from `q0`.
#[pyfunction]
fn integrate_magnus<'py>(
    py: Python<'py>,
    q0: Arr<'py>,
    times: Arr<'py>,
    rates: Arr<'py>,
    frame: &str,
) -> PyResult<Out<'py>> {
    let fr = frame_of(frame)?;
    if slice(&q0)?.len() != 4 {
        return Err(value_error("the initial rotation must be one quaternion"));
    }
    let q0 = map::<4, 4, _>(py, HEAVY, slice(&q0)?, "quaternion", |x| {
        Ok(UnitQuaternion::from_xyzw([x[0], x[1], x[2], x[3]])?.to_xyzw())
    })?;
    let q0 = quat(q0.readonly().as_slice().map_err(value_error)?);
    let (t, w) = (slice(&times)?, vecs(slice(&rates)?));
    let qs = py
        .detach(|| rotkit::uses::motion::integrate_magnus(q0, t, &w, fr))
        .map_err(value_error)?;
    Ok(out(py, flat_quats(&qs)))
}

// ---------------------------------------------------------------- rigid displacements

fn disp(x: &[f64]) -> Displacement3 {
    // Stored as (x, y, z, w, tx, ty, tz), the quaternion unit (made by rotkit).
    Displacement3::new(quat(&x[0..4]), vec3(&x[4..7]))
}

fn pose(d: Displacement3) -> [f64; 7] {
    let (q, t) = (d.rotation().to_xyzw(), d.translation());
    [q[0], q[1], q[2], q[3], t.x, t.y, t.z]
}

/// Displacements from 4x4 homogeneous matrices (by rows), the rotation part projected to the
/// nearest rotation; each as (quaternion xyzw, translation).
#[pyfunction]
fn rt_from_matrix<'py>(py: Python<'py>, m: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<16, 7, _>(py, LIGHT, slice(&m)?, "matrix", |x| {
        let rows: [[f64; 4]; 4] = core::array::from_fn(|i| core::array::from_fn(|j| x[4 * i + j]));
        Ok(pose(Displacement3::from_homogeneous_nearest(rows)?))
    })?;
    Ok(out(py, o))
}

#[pyfunction]
fn rt_as_matrix<'py>(py: Python<'py>, d: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<7, 16, _>(py, LIGHT, slice(&d)?, "transform", |x| {
        let h = disp(x).to_homogeneous();
        Ok(core::array::from_fn(|k| h[k / 4][k % 4]))
    })?;
    Ok(out(py, o))
}

#[pyfunction]
fn rt_from_exp_coords<'py>(py: Python<'py>, v: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<6, 7, _>(py, HEAVY, slice(&v)?, "exponential coordinates", |x| {
        if !x.iter().all(|v| v.is_finite()) {
            return Err(Error::NotFinite {
                what: "exponential coordinates",
            });
        }
        // scipy's order: rotation vector first, then the translational part.
        let xi = Twist3::new(vec3(&x[0..3]), vec3(&x[3..6]));
        Ok(pose(Displacement3::exp(xi)))
    })?;
    Ok(out(py, o))
}

#[pyfunction]
fn rt_as_exp_coords<'py>(py: Python<'py>, d: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<7, 6, _>(py, HEAVY, slice(&d)?, "transform", |x| {
        let xi = disp(x).log();
        let (w, v) = (v3(xi.angular), v3(xi.linear));
        Ok([w[0], w[1], w[2], v[0], v[1], v[2]])
    })?;
    Ok(out(py, o))
}

/// From unit dual quaternions, scipy's layout: real part then dual part, each (x, y, z, w).
#[pyfunction]
fn rt_from_dual_quat<'py>(py: Python<'py>, dq: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<8, 7, _>(py, LIGHT, slice(&dq)?, "dual quaternion", |x| {
        // rotkit's layout: real (w, x, y, z), dual (w, x, y, z).
        let r = [x[3], x[0], x[1], x[2], x[7], x[4], x[5], x[6]];
        Ok(pose(Displacement3::from_dual_quaternion(r)?))
    })?;
    Ok(out(py, o))
}

#[pyfunction]
fn rt_as_dual_quat<'py>(py: Python<'py>, d: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<7, 8, _>(py, LIGHT, slice(&d)?, "transform", |x| {
        let r = disp(x).to_dual_quaternion();
        Ok([r[1], r[2], r[3], r[0], r[5], r[6], r[7], r[4]])
    })?;
    Ok(out(py, o))
}

#[pyfunction]
fn rt_multiply<'py>(py: Python<'py>, a: Arr<'py>, b: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map2::<7, 7, 7, _>(py, LIGHT, slice(&a)?, slice(&b)?, "transform", |x, y| {
        let d = (disp(x) * disp(y)).renormalize();
        point_out(d.translation(), &x[4..7])?;
        Ok(pose(d))
    })?;
    Ok(out(py, o))
}

#[pyfunction]
fn rt_inverse<'py>(py: Python<'py>, d: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<7, 7, _>(py, LIGHT, slice(&d)?, "transform", |x| {
        let d = disp(x).inverse();
        point_out(d.translation(), &x[4..7])?;
        Ok(pose(d))
    })?;
    Ok(out(py, o))
}

#[pyfunction]
fn rt_apply<'py>(py: Python<'py>, d: Arr<'py>, v: Arr<'py>, inverse: bool) -> PyResult<Out<'py>> {
    let o = map2::<7, 3, 3, _>(py, LIGHT, slice(&d)?, slice(&v)?, "vector", |x, p| {
        let d = disp(x);
        let q = point_in(p)?;
        let image = if inverse {
            d.inverse_transform_point(q)
        } else {
            d.transform_point(q)
        };
        point_out(image, p)
    })?;
    Ok(out(py, o))
}

/// The module.
#[pymodule]
fn _rotkit(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(from_quat, m)?)?;
    m.add_function(wrap_pyfunction!(canonical, m)?)?;
    m.add_function(wrap_pyfunction!(as_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(from_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(as_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(from_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(as_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(from_euler, m)?)?;
    m.add_function(wrap_pyfunction!(as_euler, m)?)?;
    m.add_function(wrap_pyfunction!(lock_distance, m)?)?;
    m.add_function(wrap_pyfunction!(from_davenport, m)?)?;
    m.add_function(wrap_pyfunction!(as_davenport, m)?)?;
    m.add_function(wrap_pyfunction!(multiply, m)?)?;
    m.add_function(wrap_pyfunction!(apply, m)?)?;
    m.add_function(wrap_pyfunction!(apply_one, m)?)?;
    m.add_function(wrap_pyfunction!(magnitude, m)?)?;
    m.add_function(wrap_pyfunction!(angle_between, m)?)?;
    m.add_function(wrap_pyfunction!(power, m)?)?;
    m.add_function(wrap_pyfunction!(mean, m)?)?;
    m.add_function(wrap_pyfunction!(geodesic_mean, m)?)?;
    m.add_function(wrap_pyfunction!(median, m)?)?;
    m.add_function(wrap_pyfunction!(align_vectors, m)?)?;
    m.add_function(wrap_pyfunction!(super_fibonacci, m)?)?;
    m.add_function(wrap_pyfunction!(hopf_grid, m)?)?;
    m.add_function(wrap_pyfunction!(covering_radius, m)?)?;
    m.add_function(wrap_pyfunction!(min_separation, m)?)?;
    m.add_function(wrap_pyfunction!(smooth, m)?)?;
    m.add_function(wrap_pyfunction!(angular_velocity_from_samples, m)?)?;
    m.add_function(wrap_pyfunction!(integrate_magnus, m)?)?;
    m.add_function(wrap_pyfunction!(rt_from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(rt_as_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(rt_from_exp_coords, m)?)?;
    m.add_function(wrap_pyfunction!(rt_as_exp_coords, m)?)?;
    m.add_function(wrap_pyfunction!(rt_from_dual_quat, m)?)?;
    m.add_function(wrap_pyfunction!(rt_as_dual_quat, m)?)?;
    m.add_function(wrap_pyfunction!(rt_multiply, m)?)?;
    m.add_function(wrap_pyfunction!(rt_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(rt_apply, m)?)?;
    m.add_class::<SlerpCore>()?;
    m.add_class::<SplineCore>()?;
    Ok(())
}
