//! Buffers between numpy and rotkit: the output arrays, the record maps (with the GIL
//! released and long batches split across threads), the conversions of records.

use std::mem::MaybeUninit;

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rotkit::f64::{UnitQuaternion, Vector3};
use rotkit::{Error, VelocityFrame};

/// Batches at least this long run with the GIL released (below it, releasing costs more than
/// the work: about a microsecond against tens of nanoseconds per element).
pub(crate) const DETACH: usize = 2048;

/// Batches at least this long go through rotkit's batch kernels (`rotkit::batch`, AVX2 where
/// the CPU has it; the scalar functions' bits, but for the point rotations' fused
/// multiply-adds, within 4 eps of them); shorter ones, single rotations among them, take the
/// scalar loop, which has no chunk buffers to set up.
pub(crate) const KERNEL: usize = 64;

/// The batch kernels run on chunks of this many records, reordered from scipy's scalar-last
/// layout into stack buffers that stay in the L1 cache (256 quaternions: 8 KiB).
pub(crate) const CHUNK: usize = 256;

pub(crate) type Arr<'py> = PyReadonlyArray1<'py, f64>;
pub(crate) type Out<'py> = Bound<'py, PyArray1<f64>>;

pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

pub(crate) fn slice<'a>(a: &'a Arr<'_>) -> PyResult<&'a [f64]> {
    a.as_slice()
        .map_err(|_| value_error("internal: array is not contiguous"))
}

/// What a batch function returns: a numpy array filled in place ([`filled`]), or a Rust `Vec`
/// handed over to numpy (for results whose length is known only at the end).
pub(crate) trait IntoOut<'py> {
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

pub(crate) fn out<'py>(py: Python<'py>, v: impl IntoOut<'py>) -> Out<'py> {
    v.into_out(py)
}

/// A numpy array of `len` numbers, every one written by `fill` on its buffer (with the GIL
/// released for long batches). Allocated uninitialised, as `np.empty`: zeroing first would
/// be a second pass over the output (a third of the time of a 1e5 `as_matrix`).
pub(crate) fn filled<'py, R: Send, E: Send>(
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
pub(crate) const HEAVY: usize = 1 << 12;

/// The same for the functions of a few nanoseconds a record (products, matrices, points),
/// which are bound by memory and by the page faults of a fresh output: measured on 10^5
/// points by one rotation, two threads were slower than one; so only batches past 10^6
/// are split.
pub(crate) const LIGHT: usize = 1 << 19;

/// How many threads long batches use: `ROTKIT_NUM_THREADS` if set to a positive integer,
/// else the machine's available parallelism (read once).
pub(crate) fn threads() -> usize {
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
pub(crate) fn filled_records<'py, R: Send, E: Send>(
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
        // Parts of whole chunks: the kernels start their groups (of 4 or 8) at each chunk and
        // finish a chunk's leftover records with the scalar function, so a part boundary
        // inside a chunk would change which records a kernel computes with fused
        // multiply-adds, and so their bits.
        let per = n.div_ceil(parts).next_multiple_of(CHUNK);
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
pub(crate) fn put(o: &mut [MaybeUninit<f64>], v: &[f64]) {
    for (d, s) in o.iter_mut().zip(v) {
        d.write(*s);
    }
}

pub(crate) fn quat(x: &[f64]) -> UnitQuaternion {
    // Stored quaternions are unit (made by `from_quat` or by rotkit): no check on the hot path.
    UnitQuaternion::from_xyzw_unchecked([x[0], x[1], x[2], x[3]])
}

pub(crate) fn vec3(x: &[f64]) -> Vector3 {
    Vector3::new(x[0], x[1], x[2])
}

pub(crate) fn v3(v: Vector3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// `f` over the `I`-element records of `x`, each giving `O` numbers; the GIL released for long
/// batches. An error names the record: "`what` k: message".
pub(crate) fn map<'py, const I: usize, const O: usize, F>(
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
pub(crate) fn records(len: usize, size: usize, what: &str) -> PyResult<usize> {
    if len % size == 0 {
        Ok(len / size)
    } else {
        Err(value_error(format!(
            "{len} numbers are not whole records of {size} ({what})"
        )))
    }
}

/// As [`map`], `f` also given the record's index.
pub(crate) fn map_i<'py, const I: usize, const O: usize, F>(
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
pub(crate) fn map_ok<'py, const I: usize, const O: usize, F>(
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
pub(crate) fn map2<'py, const I: usize, const J: usize, const O: usize, F>(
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
pub(crate) fn point_in(p: &[f64]) -> Result<Vector3, Error> {
    if p.iter().all(|c| c.is_finite()) {
        Ok(vec3(p))
    } else {
        Err(Error::NotFinite { what: "vector" })
    }
}

/// A mapped point: finite, or an error saying it overflows (a rotation keeps the length, but
/// components near the float range's end can round over it; a translation can add over it).
pub(crate) fn point_out(p: Vector3, given: &[f64]) -> Result<[f64; 3], Error> {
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

pub(crate) fn frame_of(name: &str) -> PyResult<VelocityFrame> {
    match name {
        "body" => Ok(VelocityFrame::Body),
        "space" => Ok(VelocityFrame::Space),
        _ => Err(value_error(format!(
            "frame must be 'body' or 'space', got {name:?}"
        ))),
    }
}

/// A buffer of `3 n` numbers seen as `n` points, without a copy.
pub(crate) fn points(x: &[f64]) -> &[Vector3] {
    // SAFETY: `Vector3<f64>` is `#[repr(C)]` with exactly three `f64` fields (x, y, z), so it
    // has size 24, alignment 8 and no padding: `x.len() / 3` of them occupy the first
    // `3 * (x.len() / 3)` numbers of `x`, which are initialised, aligned to 8 (a `&[f64]`) and
    // borrowed for the returned lifetime; any bit pattern is a valid `f64`. Shared borrow in,
    // shared borrow out, so nothing is written through it.
    unsafe { std::slice::from_raw_parts(x.as_ptr().cast::<Vector3>(), x.len() / 3) }
}

/// Loads a chunk of scalar-last quaternions into rotkit's (scalar-first) order, inverted if
/// `inverse`; returns the filled part of `buf`.
pub(crate) fn load_quats<'b>(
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
pub(crate) fn put_points(pts: &[Vector3], o: &mut [MaybeUninit<f64>]) -> Result<(), ()> {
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
pub(crate) fn all_finite(xs: &[f64]) -> bool {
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

pub(crate) fn quats(x: &[f64]) -> Vec<UnitQuaternion> {
    x.chunks_exact(4).map(quat).collect()
}

pub(crate) fn flat_quats(q: &[UnitQuaternion]) -> Vec<f64> {
    q.iter().flat_map(|q| q.to_xyzw()).collect()
}

pub(crate) fn vecs(x: &[f64]) -> Vec<Vector3> {
    x.chunks_exact(3).map(vec3).collect()
}
