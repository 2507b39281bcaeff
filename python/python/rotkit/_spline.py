"""rotkit.RotationSpline: scipy's `RotationSpline` interface over rotkit's C2 spline."""

import numpy as np

from . import _rotkit as _rk
from ._rotation import Rotation

__all__ = ["RotationSpline"]


class RotationSpline:
    """A C2 interpolating rotation spline through timed keyframes.

    `ends="scipy"` (the default) gives scipy's end conditions, so scipy code gets scipy's
    curve between the first and the last keyframe; `ends="natural"` gives rotkit's natural
    ends (zero angular acceleration at both ends). Beyond the keyframes the curve continues
    at its end angular velocity (scipy extends its end cubics instead). Angular rates and
    accelerations are in the body frame by default, as scipy's (`frame="space"` for the
    fixed frame).
    """

    def __init__(self, times, rotations, *, ends="scipy"):
        if not isinstance(rotations, Rotation):
            raise TypeError("`rotations` must be a `Rotation` instance.")
        if rotations.single:
            raise ValueError("`rotations` must be a sequence of rotations.")
        if rotations._quat.ndim > 2:
            raise ValueError("Rotations with more than 1 leading dimension are not supported.")
        if len(rotations) == 1:
            raise ValueError("`rotations` must contain at least 2 rotations.")
        t = np.ascontiguousarray(times, dtype=np.float64)
        if t.ndim != 1:
            raise ValueError("`times` must be 1-dimensional.")
        if len(t) != len(rotations):
            raise ValueError(
                "Expected number of rotations to be equal to number of timestamps given, "
                f"got {len(rotations)} rotations and {len(t)} timestamps."
            )
        if np.any(np.diff(t) <= 0):
            raise ValueError("Values in `times` must be in a strictly increasing order.")
        if ends not in ("scipy", "natural"):
            raise ValueError(f"`ends` must be 'scipy' or 'natural', got {ends!r}")
        self.times = t
        self.rotations = rotations
        self.ends = ends
        self._core = _rk.SplineCore(t, rotations._quat.reshape(-1), ends == "natural")

    def __call__(self, times, order=0, *, frame="body"):
        if order not in (0, 1, 2):
            raise ValueError("`order` must be 0, 1 or 2.")
        t = np.asarray(times, dtype=np.float64)
        if t.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single = t.ndim == 0
        t = np.ascontiguousarray(t.reshape(-1))
        r = self._core.evaluate(t, order, frame)
        if order == 0:
            q = r.reshape(-1, 4)
            return Rotation._raw(q[0].copy() if single else q)
        v = r.reshape(-1, 3)
        return v[0].copy() if single else v
