//! `RigidTransform`'s batch functions (poses `x y z w tx ty tz` over the boundary).

use pyo3::prelude::*;
use rotkit::Error;
use rotkit::f64::{Displacement3, Twist3};

use crate::buffers::*;

pub(crate) fn disp(x: &[f64]) -> Displacement3 {
    // Stored as (x, y, z, w, tx, ty, tz), the quaternion unit (made by rotkit).
    Displacement3::new(quat(&x[0..4]), vec3(&x[4..7]))
}

pub(crate) fn pose(d: Displacement3) -> [f64; 7] {
    let (q, t) = (d.rotation().to_xyzw(), d.translation());
    [q[0], q[1], q[2], q[3], t.x, t.y, t.z]
}

/// Displacements from 4x4 homogeneous matrices (by rows), the rotation part projected to the
/// nearest rotation; each as (quaternion xyzw, translation).
#[pyfunction]
pub(crate) fn rt_from_matrix<'py>(py: Python<'py>, m: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<16, 7, _>(py, LIGHT, slice(&m)?, "matrix", |x| {
        let rows: [[f64; 4]; 4] = core::array::from_fn(|i| core::array::from_fn(|j| x[4 * i + j]));
        Ok(pose(Displacement3::from_homogeneous_nearest(rows)?))
    })?;
    Ok(out(py, o))
}

#[pyfunction]
pub(crate) fn rt_as_matrix<'py>(py: Python<'py>, d: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<7, 16, _>(py, LIGHT, slice(&d)?, "transform", |x| {
        let h = disp(x).to_homogeneous();
        Ok(core::array::from_fn(|k| h[k / 4][k % 4]))
    })?;
    Ok(out(py, o))
}

#[pyfunction]
pub(crate) fn rt_from_exp_coords<'py>(py: Python<'py>, v: Arr<'py>) -> PyResult<Out<'py>> {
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
pub(crate) fn rt_as_exp_coords<'py>(py: Python<'py>, d: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<7, 6, _>(py, HEAVY, slice(&d)?, "transform", |x| {
        let xi = disp(x).log();
        let (w, v) = (v3(xi.angular), v3(xi.linear));
        Ok([w[0], w[1], w[2], v[0], v[1], v[2]])
    })?;
    Ok(out(py, o))
}

/// From unit dual quaternions, scipy's layout: real part then dual part, each (x, y, z, w).
#[pyfunction]
pub(crate) fn rt_from_dual_quat<'py>(py: Python<'py>, dq: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<8, 7, _>(py, LIGHT, slice(&dq)?, "dual quaternion", |x| {
        // rotkit's layout: real (w, x, y, z), dual (w, x, y, z).
        let r = [x[3], x[0], x[1], x[2], x[7], x[4], x[5], x[6]];
        Ok(pose(Displacement3::from_dual_quaternion(r)?))
    })?;
    Ok(out(py, o))
}

#[pyfunction]
pub(crate) fn rt_as_dual_quat<'py>(py: Python<'py>, d: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<7, 8, _>(py, LIGHT, slice(&d)?, "transform", |x| {
        let r = disp(x).to_dual_quaternion();
        Ok([r[1], r[2], r[3], r[0], r[5], r[6], r[7], r[4]])
    })?;
    Ok(out(py, o))
}

#[pyfunction]
pub(crate) fn rt_multiply<'py>(py: Python<'py>, a: Arr<'py>, b: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map2::<7, 7, 7, _>(py, LIGHT, slice(&a)?, slice(&b)?, "transform", |x, y| {
        let d = (disp(x) * disp(y)).renormalize();
        point_out(d.translation(), &x[4..7])?;
        Ok(pose(d))
    })?;
    Ok(out(py, o))
}

#[pyfunction]
pub(crate) fn rt_inverse<'py>(py: Python<'py>, d: Arr<'py>) -> PyResult<Out<'py>> {
    let o = map::<7, 7, _>(py, LIGHT, slice(&d)?, "transform", |x| {
        let d = disp(x).inverse();
        point_out(d.translation(), &x[4..7])?;
        Ok(pose(d))
    })?;
    Ok(out(py, o))
}

#[pyfunction]
pub(crate) fn rt_apply<'py>(
    py: Python<'py>,
    d: Arr<'py>,
    v: Arr<'py>,
    inverse: bool,
) -> PyResult<Out<'py>> {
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
