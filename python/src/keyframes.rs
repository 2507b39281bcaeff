//! The keyframe classes behind `Slerp` and `RotationSpline`.

use pyo3::prelude::*;
use rotkit::Error;
use rotkit::f64::{RotationSpline as RkSpline, Slerp as RkSlerp};
use rotkit::uses::interpolate::SplineEnds;

use crate::buffers::*;

/// rotkit's slerp through timed keyframes.
#[pyclass(module = "rotkit._rotkit", frozen)]
pub(crate) struct SlerpCore(RkSlerp);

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
pub(crate) struct SplineCore(RkSpline);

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
