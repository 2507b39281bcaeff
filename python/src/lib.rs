//! The Python extension `rotkit._rotkit`: batch functions over flat, C-contiguous float64
//! buffers (the Python package `rotkit` shapes, broadcasts and checks them), and the keyframe
//! classes. Quaternions cross the boundary scalar last (`x, y, z, w`), as scipy stores them;
//! matrices by rows. Every number comes from the `rotkit` library; a rotkit `Error` becomes a
//! `ValueError` carrying its message and the index of the element it concerns.

use pyo3::prelude::*;

mod buffers;
mod extras;
mod keyframes;
mod rigid;
mod rotation;

use extras::*;
use keyframes::*;
use rigid::*;
use rotation::*;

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
