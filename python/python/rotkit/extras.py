"""rotkit's own uses, numpy in and out. Rotations are `rotkit.Rotation` (or anything with
`as_quat()`, such as scipy's) or (N, 4) quaternion arrays scalar last; results are
`rotkit.Rotation` objects and float64 arrays. Errors are ValueErrors with rotkit's message."""

import numpy as np

from . import _rotkit as _rk
from ._rotation import Rotation

__all__ = [
    "geodesic_mean",
    "median",
    "super_fibonacci",
    "hopf_grid",
    "covering_radius",
    "min_separation",
    "smooth",
    "angular_velocity_from_samples",
    "integrate_magnus",
    "gimbal_lock_distance",
]


def _quats(r, what="rotations"):
    if isinstance(r, Rotation):
        q = r._quat
    elif hasattr(r, "as_quat"):
        q = np.asarray(r.as_quat(), dtype=np.float64)
    else:
        q = Rotation.from_quat(r)._quat
    q = np.ascontiguousarray(np.atleast_2d(q).reshape(-1, 4))
    return q.reshape(-1)


def _weights(w, n):
    if w is None:
        return None
    w = np.ascontiguousarray(w, dtype=np.float64).reshape(-1)
    if w.shape[0] != n:
        raise ValueError(f"Expected {n} weights (one per rotation), got {w.shape[0]}")
    return w


def _times(t):
    t = np.ascontiguousarray(t, dtype=np.float64)
    if t.ndim != 1:
        raise ValueError(f"Expected `times` to be 1-dimensional, got shape {t.shape}")
    return t


def geodesic_mean(rotations, weights=None):
    """The Karcher (geodesic L2) mean: the rotation minimising the weighted sum of squared
    rotation angles to the data (unique within a ball of radius pi/2)."""
    q = _quats(rotations)
    return Rotation._raw(_rk.geodesic_mean(q, _weights(weights, q.size // 4)))


def median(rotations, weights=None):
    """The L1 median (Weiszfeld on the rotation group): robust to up to half outliers."""
    q = _quats(rotations)
    return Rotation._raw(_rk.median(q, _weights(weights, q.size // 4)))


def super_fibonacci(n):
    """`n` rotations spread evenly over SO(3) (Alexa's super-Fibonacci spirals, 2022)."""
    n = int(n)
    if n < 0:
        raise ValueError(f"the number of rotations must be non-negative, got {n}")
    return Rotation._raw(_rk.super_fibonacci(n).reshape(-1, 4))


def hopf_grid(level):
    """The Hopf-fibration grid (Yershova et al. 2010): 72 * 8**level rotations, level 0..6."""
    level = int(level)
    if level < 0:
        raise ValueError(f"the Hopf grid level must be 0 to 6, got {level}")
    return Rotation._raw(_rk.hopf_grid(level).reshape(-1, 4))


def covering_radius(rotations, probes):
    """The largest angle (radians) from a probe to its nearest member of the set: a lower
    bound of the set's covering radius, tight for dense probes."""
    return _rk.covering_radius(_quats(rotations), _quats(probes, "probes"))


def min_separation(rotations):
    """The smallest rotation angle (radians) between two members of the set."""
    return _rk.min_separation(_quats(rotations))


def smooth(times, rotations, half_window, degree=2, *, rates=False, frame="body"):
    """Local polynomial smoothing on the rotation group (a Savitzky-Golay filter in the
    tangent space of each sample). With `rates`, also returns the angular velocity and
    acceleration of the local fit at every sample, (N, 3) arrays in `frame`."""
    t = _times(times)
    q = _quats(rotations)
    if not rates:
        return Rotation._raw(_rk.smooth(t, q, int(half_window), int(degree), None).reshape(-1, 4))
    r = _rk.smooth(t, q, int(half_window), int(degree), frame).reshape(-1, 10)
    return Rotation._raw(np.ascontiguousarray(r[:, :4])), r[:, 4:7].copy(), r[:, 7:].copy()


def angular_velocity_from_samples(times, rotations, order=4, frame="body"):
    """Angular velocity (N, 3) at every sample, by finite differences on the group with
    Fornberg's weights on the actual times (order 2 or 4).

    Consecutive samples must be less than pi apart (the sampling must resolve the motion);
    a difference window may span more (its logs are unwrapped along it), so a constant rate
    comes back exact whatever the window's span."""
    t = _times(times)
    return _rk.angular_velocity_from_samples(t, _quats(rotations), int(order), frame).reshape(-1, 3)


def integrate_magnus(initial, times, rates, frame="body"):
    """Integrates sampled angular velocities (N, 3) from `initial` with the fourth-order
    Magnus method; the rotations at the sample times."""
    t = _times(times)
    w = np.ascontiguousarray(rates, dtype=np.float64)
    if w.ndim != 2 or w.shape[1] != 3:
        raise ValueError(f"Expected `rates` to have shape (N, 3), got {w.shape}")
    q0 = _quats(initial)
    if q0.size != 4:
        raise ValueError("`initial` must be a single rotation")
    return Rotation._raw(_rk.integrate_magnus(q0, t, w.reshape(-1), frame).reshape(-1, 4))


def gimbal_lock_distance(rotations, seq):
    """Radians from gimbal lock of each rotation's Euler angles in `seq` (three axes as
    scipy spells them): the distance of the middle angle from its singular value. The outer
    angles are ill-conditioned in proportion to its reciprocal."""
    r = rotations if isinstance(rotations, Rotation) else Rotation.from_quat(rotations)
    from ._rotation import _check_seq

    _check_seq(seq, True)
    d = _rk.lock_distance(seq, r._quat.reshape(-1)).reshape(r._quat.shape[:-1])
    return d[()] if r.single else d
