//! `Rotation`'s batch functions: the representations both ways and the operations.

use pyo3::prelude::*;
use rotkit::batch::Isa;
use rotkit::degrees::radians_to_degrees;
use rotkit::f64::{
    Matrix3, Mrp, RotationMatrix, RotationVector, UnitQuaternion, UnitVector3, Vector3,
};
use rotkit::{Error, EulerAxes, EulerConvention, Frame};

use crate::buffers::*;

/// Normalised quaternions (x, y, z, w) from raw ones in either order.
#[pyfunction]
pub(crate) fn from_quat<'py>(
    py: Python<'py>,
    q: Arr<'py>,
    scalar_first: bool,
) -> PyResult<Out<'py>> {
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
pub(crate) fn canonical<'py>(py: Python<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let v = map::<4, 4, _>(py, LIGHT, slice(&q)?, "quaternion", |x| {
        Ok(quat(x).canonical().to_xyzw())
    })?;
    Ok(out(py, v))
}

/// Rotation matrices, by rows. A fused scalar loop: the batch kernel `quat_to_matrix` (with
/// the reorder into rotkit's layout and the transpose of its column-major output) measured
/// 1.5x slower; the loop's time is mostly the first writes to the fresh output's pages.
#[pyfunction]
pub(crate) fn as_matrix<'py>(py: Python<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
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
pub(crate) fn from_matrix<'py>(
    py: Python<'py>,
    m: Arr<'py>,
    assume_valid: bool,
) -> PyResult<Out<'py>> {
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
pub(crate) fn shepperd_sign(q: UnitQuaternion) -> [f64; 4] {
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
pub(crate) fn from_rotvec<'py>(py: Python<'py>, v: Arr<'py>, degrees: bool) -> PyResult<Out<'py>> {
    // The scalar loop, not the batch kernel `exp`: on AVX2 that is within 4 eps of the
    // reference but not the scalar's bits, and this package returns the library's bits.
    let x = slice(&v)?;
    let o = map::<3, 4, _>(py, HEAVY, x, "rotation vector", |x| {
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
pub(crate) fn as_rotvec<'py>(py: Python<'py>, q: Arr<'py>, degrees: bool) -> PyResult<Out<'py>> {
    let x = slice(&q)?;
    let n = records(x.len(), 4, "quaternion")?;
    if !degrees && n >= KERNEL {
        // The batch kernel `log` (AVX2 where the CPU has it): rotkit's rotation vector.
        let isa = Isa::best();
        let r = filled_records(py, n, 3, HEAVY, |k0, o| {
            let mut qb = [UnitQuaternion::IDENTITY; CHUNK];
            let mut vb = [Vector3::ZERO; CHUNK];
            let part = &x[4 * k0..4 * (k0 + o.len() / 3)];
            for (qc, oc) in part.chunks(4 * CHUNK).zip(o.chunks_mut(3 * CHUNK)) {
                let qs = load_quats(qc, false, &mut qb);
                let vs = &mut vb[..qs.len()];
                isa.log(qs, vs).map_err(|_| ())?;
                put_points(vs, oc)?;
            }
            Ok(())
        })?;
        return r
            .map(|(a, _)| a)
            .map_err(|()| value_error("internal: non-finite rotation vector"));
    }
    let o = map::<4, 3, _>(py, HEAVY, x, "quaternion", |x| {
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
pub(crate) fn euler_degrees(axes: EulerAxes, x: &[f64]) -> Result<[f64; 4], Error> {
    let e = axes.to_euler_angles(x)?;
    Ok(UnitQuaternion::from_euler_degrees(e.angles(), e.convention()).to_xyzw())
}

#[pyfunction]
pub(crate) fn from_mrp<'py>(py: Python<'py>, v: Arr<'py>) -> PyResult<Out<'py>> {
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
pub(crate) fn as_mrp<'py>(py: Python<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<4, 3, _>(py, HEAVY, slice(&q)?, "quaternion", |x| {
        Ok(v3(Mrp::from_quaternion(quat(x)).vector()))
    })?;
    Ok(out(py, o))
}

/// Quaternions of Euler angles: `seq` one to three letters as scipy spells them, `angles` in
/// radians, `len(seq)` per rotation.
#[pyfunction]
pub(crate) fn from_euler<'py>(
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
pub(crate) fn as_euler<'py>(
    py: Python<'py>,
    seq: &str,
    q: Arr<'py>,
    degrees: bool,
) -> PyResult<(Out<'py>, f64)> {
    let c: EulerConvention = seq.parse().map_err(value_error)?;
    let x = slice(&q)?;
    let n = records(x.len(), 4, "quaternion")?;
    let proper = c.sequence.is_proper();
    let isa = Isa::best();
    let (o, nears) = filled_records(py, n, 3, HEAVY, |k0, o| {
        let mut near = f64::INFINITY;
        let mut qb = [UnitQuaternion::IDENTITY; CHUNK];
        let mut ab = [[0.0f64; 3]; CHUNK];
        let part = &x[4 * k0..4 * (k0 + o.len() / 3)];
        for (qc, oc) in part.chunks(4 * CHUNK).zip(o.chunks_mut(3 * CHUNK)) {
            let qs = load_quats(qc, false, &mut qb);
            let a = &mut ab[..qs.len()];
            isa.euler_from_quat(qs, c, a).map_err(|_| ())?;
            for (ai, oi) in a.iter().zip(oc.chunks_exact_mut(3)) {
                near = near.min(middle_lock_distance(ai[1], proper));
                put(
                    oi,
                    &if degrees {
                        ai.map(radians_to_degrees)
                    } else {
                        *ai
                    },
                );
            }
        }
        Ok::<f64, ()>(near)
    })?
    .map_err(|()| value_error("internal"))?;
    let near = nears.into_iter().fold(f64::INFINITY, f64::min);
    Ok((o, near))
}

/// Radians from gimbal lock of a middle angle in its canonical range (`[0, pi]` for proper
/// sequences, `[-pi/2, pi/2]` for Tait-Bryan), as rotkit's `EulerAngles::lock_distance` forms
/// it from the angle (within an ulp of the value extraction reports, which only decides
/// scipy's warning at 1e-7 rad here).
fn middle_lock_distance(b: f64, proper: bool) -> f64 {
    use std::f64::consts::{FRAC_PI_2, PI};
    const PI_LO: f64 = 1.224_646_799_147_353_2e-16;
    let r = b.abs();
    if proper {
        r.min((PI - r) + PI_LO)
    } else {
        ((FRAC_PI_2 - r) + PI_LO / 2.0).abs()
    }
}

/// Radians from gimbal lock of each quaternion's Euler angles in a three-axis convention.
#[pyfunction]
pub(crate) fn lock_distance<'py>(py: Python<'py>, seq: &str, q: Arr<'py>) -> PyResult<Out<'py>> {
    let c: EulerConvention = seq.parse().map_err(value_error)?;
    let o = map::<4, 1, _>(py, HEAVY, slice(&q)?, "quaternion", |x| {
        Ok([rotkit::EulerAngles::from_quaternion(quat(x), c).lock_distance()])
    })?;
    Ok(out(py, o))
}

pub(crate) fn davenport_axes(
    axes: &[f64],
    intrinsic: bool,
) -> Result<rotkit::DavenportAxes, Error> {
    let unit = |k: usize| UnitVector3::new(axes[3 * k], axes[3 * k + 1], axes[3 * k + 2]);
    let frame = if intrinsic {
        Frame::Intrinsic
    } else {
        Frame::Extrinsic
    };
    rotkit::DavenportAxes::new([unit(0)?, unit(1)?, unit(2)?], frame)
}

pub(crate) fn finite_angles(x: &[f64]) -> Result<(), Error> {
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
pub(crate) fn from_davenport<'py>(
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
pub(crate) fn as_davenport<'py>(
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
pub(crate) fn multiply<'py>(py: Python<'py>, p: Arr<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map2::<4, 4, 4, _>(py, LIGHT, slice(&p)?, slice(&q)?, "quaternion", |a, b| {
        // Renormalised: the product of unit quaternions drifts by about an eps per step.
        Ok((quat(a) * quat(b)).renormalize().to_xyzw())
    })?;
    Ok(out(py, o))
}

/// Rotated vectors (by the inverse rotations if `inverse`), checked record by record.
pub(crate) fn apply_checked<'py>(
    py: Python<'py>,
    q: &[f64],
    v: &[f64],
    inverse: bool,
) -> PyResult<Out<'py>> {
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
pub(crate) fn apply<'py>(
    py: Python<'py>,
    q: Arr<'py>,
    v: Arr<'py>,
    inverse: bool,
) -> PyResult<Out<'py>> {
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
        let m = o.len() / 3;
        for ((qc, pc), oc) in qx[4 * k0..4 * (k0 + m)]
            .chunks(4 * CHUNK)
            .zip(pts[k0..k0 + m].chunks(CHUNK))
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
pub(crate) fn apply_one<'py>(
    py: Python<'py>,
    q: Arr<'py>,
    v: Arr<'py>,
    inverse: bool,
) -> PyResult<Out<'py>> {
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
        let count = o.len() / 3;
        for (pc, oc) in pts[k0..k0 + count]
            .chunks(CHUNK)
            .zip(o.chunks_mut(3 * CHUNK))
        {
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
pub(crate) fn magnitude<'py>(py: Python<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<4, 1, _>(py, HEAVY, slice(&q)?, "quaternion", |x| {
        Ok([quat(x).angle()])
    })?;
    Ok(out(py, o))
}

/// Angles between pairs of rotations.
#[pyfunction]
pub(crate) fn angle_between<'py>(py: Python<'py>, p: Arr<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map2::<4, 4, 1, _>(py, HEAVY, slice(&p)?, slice(&q)?, "quaternion", |a, b| {
        Ok([quat(a).angle_to(quat(b))])
    })?;
    Ok(out(py, o))
}

/// `q^t` elementwise (the rotation about the same axis by t times the angle in (-pi, pi]).
#[pyfunction]
pub(crate) fn power<'py>(py: Python<'py>, q: Arr<'py>, t: f64) -> PyResult<Out<'py>> {
    if !t.is_finite() {
        return Err(value_error(format!("exponent must be finite, got {t}")));
    }
    let o = map::<4, 4, _>(py, HEAVY, slice(&q)?, "quaternion", |x| {
        Ok(quat(x).powf(t).to_xyzw())
    })?;
    Ok(out(py, o))
}

pub(crate) fn weights_of<'a>(w: &'a Option<Arr<'_>>) -> PyResult<Option<&'a [f64]>> {
    w.as_ref().map(|w| slice(w)).transpose()
}

/// The chordal L2 mean (scipy's `mean`), weighted.
#[pyfunction]
#[pyo3(signature = (q, weights=None))]
pub(crate) fn mean<'py>(
    py: Python<'py>,
    q: Arr<'py>,
    weights: Option<Arr<'py>>,
) -> PyResult<Out<'py>> {
    let qs = quats(slice(&q)?);
    let w = weights_of(&weights)?;
    let m = rotkit::uses::average::chordal_mean(&qs, w).map_err(value_error)?;
    Ok(out(py, m.to_xyzw().to_vec()))
}

/// The geodesic (Karcher) mean, weighted.
#[pyfunction]
#[pyo3(signature = (q, weights=None))]
pub(crate) fn geodesic_mean<'py>(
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
pub(crate) fn median<'py>(
    py: Python<'py>,
    q: Arr<'py>,
    weights: Option<Arr<'py>>,
) -> PyResult<Out<'py>> {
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
pub(crate) fn align_vectors<'py>(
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
