"""The extension's functions, called directly with any lengths and any numbers (NaN, inf,
huge, tiny), raise ValueError or return finite numbers: never a Rust panic, never a NaN.
Functions that take stored rotations (unit quaternions, or transforms made of them) get them
as the package does, from `from_quat` of the garbage; raw numbers go everywhere else."""

import numpy as np
import pytest

from rotkit import _rotkit as rk

SPECIAL = np.array([0.0, -0.0, 1.0, -1.0, 1e-320, 1e308, -1e308, np.nan, np.inf, -np.inf, 0.5, 3.0])


def garbage(rng, n):
    x = rng.normal(size=n) * 10.0 ** rng.integers(-5, 5, size=n)
    mask = rng.random(n) < 0.2
    x[mask] = rng.choice(SPECIAL, size=mask.sum())
    return np.ascontiguousarray(x)


def unit(a):
    """Whole quaternions of `a`, normalised by rotkit (ValueError for bad ones)."""
    a = a[: len(a) // 4 * 4]
    return rk.from_quat(np.ascontiguousarray(a), False)


def pose(a):
    """Whole (quaternion, translation) records of `a`, the quaternions normalised."""
    a = a[: len(a) // 7 * 7].reshape(-1, 7).copy()
    a[:, :4] = unit(a[:, :4].reshape(-1)).reshape(-1, 4)
    if not np.all(np.isfinite(a)):
        raise ValueError("translation not finite")
    return np.ascontiguousarray(a.reshape(-1))


CALLS = [
    lambda a, b: rk.from_quat(a, False),
    lambda a, b: rk.from_quat(a, True),
    lambda a, b: rk.canonical(unit(a)),
    lambda a, b: rk.as_matrix(unit(a)),
    lambda a, b: rk.from_matrix(a, False),
    lambda a, b: rk.from_matrix(a, True),
    lambda a, b: rk.from_rotvec(a, False),
    lambda a, b: rk.from_rotvec(a, True),
    lambda a, b: rk.as_rotvec(unit(a), True),
    lambda a, b: rk.from_mrp(a),
    lambda a, b: rk.as_mrp(unit(a)),
    lambda a, b: rk.from_euler("ZYX", a, False),
    lambda a, b: rk.from_euler("x", a, True),
    lambda a, b: rk.as_euler("zxz", unit(a), True)[0],
    lambda a, b: rk.from_davenport(b[:9], 3, True, a),
    lambda a, b: rk.from_davenport(b[:9], 2, False, a),
    lambda a, b: rk.as_davenport(b[:9], True, unit(a)),
    lambda a, b: rk.multiply(unit(a), unit(b)),
    lambda a, b: rk.apply(unit(a), b, False),
    lambda a, b: rk.apply_one(unit(a)[:4], b[: len(b) // 3 * 3], True),
    lambda a, b: rk.magnitude(unit(a)),
    lambda a, b: rk.angle_between(unit(a), unit(b)),
    lambda a, b: rk.power(unit(a), 0.3),
    lambda a, b: rk.mean(unit(a), None),
    lambda a, b: rk.geodesic_mean(unit(a), None),
    lambda a, b: rk.median(unit(a), None),
    lambda a, b: rk.align_vectors(a, b, None)[0],
    lambda a, b: rk.SlerpCore(b[:2], unit(a[:8])).rotations(b),
    lambda a, b: rk.SplineCore(b[:3], unit(a[:12]), False).evaluate(b, 1, "body"),
    lambda a, b: rk.covering_radius(unit(a), unit(b)),
    lambda a, b: rk.min_separation(unit(a)),
    lambda a, b: rk.smooth(b[:5], unit(a[:20]), 1, 1, "space"),
    lambda a, b: rk.angular_velocity_from_samples(b[:5], unit(a[:20]), 2, "body"),
    lambda a, b: rk.integrate_magnus(a[:4], b[:4], a[:12], "body"),
    lambda a, b: rk.rt_from_matrix(a),
    lambda a, b: rk.rt_as_matrix(pose(a)),
    lambda a, b: rk.rt_from_exp_coords(a),
    lambda a, b: rk.rt_as_exp_coords(pose(a)),
    lambda a, b: rk.rt_from_dual_quat(a),
    lambda a, b: rk.rt_as_dual_quat(pose(a)),
    lambda a, b: rk.rt_multiply(pose(a), pose(b)),
    lambda a, b: rk.rt_inverse(pose(a)),
    lambda a, b: rk.rt_apply(pose(a), b, True),
]


@pytest.mark.parametrize("k", range(len(CALLS)))
def test_direct_calls_never_panic_nor_return_nan(k):
    rng = np.random.default_rng(k)
    for trial in range(60):
        a = garbage(rng, int(rng.integers(0, 40)))
        b = garbage(rng, int(rng.integers(0, 40)))
        try:
            out = CALLS[k](a, b)
        except ValueError:
            continue
        if isinstance(out, tuple):
            out = out[0]
        assert np.all(np.isfinite(out)), (k, a, b, out)
