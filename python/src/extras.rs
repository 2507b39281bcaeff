//! `rotkit.extras`: rotkit's own uses (point sets, smoothing, angular velocity, integration).

use numpy::PyArrayMethods;
use pyo3::prelude::*;
use rotkit::f64::UnitQuaternion;

use crate::buffers::*;

/// `n` rotations spread evenly (Alexa's super-Fibonacci spirals).
#[pyfunction]
pub(crate) fn super_fibonacci<'py>(py: Python<'py>, n: usize) -> Out<'py> {
    let s = py.detach(|| rotkit::uses::sample::super_fibonacci::<f64>(n));
    out(py, flat_quats(&s))
}

/// The Hopf-fibration grid at a resolution level (72 * 8^level rotations).
#[pyfunction]
pub(crate) fn hopf_grid<'py>(py: Python<'py>, level: u32) -> PyResult<Out<'py>> {
    let s = rotkit::uses::sample::hopf_grid::<f64>(level).map_err(value_error)?;
    Ok(out(py, flat_quats(&s)))
}

/// The largest angle from a probe to its nearest member of the set.
#[pyfunction]
pub(crate) fn covering_radius(py: Python<'_>, set: Arr<'_>, probes: Arr<'_>) -> PyResult<f64> {
    let (s, p) = (quats(slice(&set)?), quats(slice(&probes)?));
    py.detach(|| rotkit::uses::sample::covering_radius(&s, &p))
        .map_err(value_error)
}

/// The smallest angle between two members of the set.
#[pyfunction]
pub(crate) fn min_separation(py: Python<'_>, set: Arr<'_>) -> PyResult<f64> {
    let s = quats(slice(&set)?);
    py.detach(|| rotkit::uses::sample::min_separation(&s))
        .map_err(value_error)
}

/// Local polynomial smoothing on the group; with `rates`, also the angular velocity and
/// acceleration per sample (10 numbers each: quaternion, velocity, acceleration).
#[pyfunction]
pub(crate) fn smooth<'py>(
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
pub(crate) fn angular_velocity_from_samples<'py>(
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
pub(crate) fn integrate_magnus<'py>(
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
