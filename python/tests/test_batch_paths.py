"""The long-batch paths of `apply` (rotkit's batch kernels, from 64 records) against the
short-batch scalar path, and their bad input: the first bad record named, as on
the scalar path."""

import numpy as np
import pytest

from rotkit import Rotation

N = 1000  # above the kernel threshold (64) and not a multiple of the chunk (256)
EPS = np.finfo(float).eps


def _close(long, short, v):
    # The AVX2 kernels use fused multiply-adds: each result within 2 eps of the exact one, as
    # the scalar path's, so within 4 eps of each other (relative to the vector's length).
    scale = np.linalg.norm(v, axis=-1, keepdims=True)
    assert np.all(np.abs(long - short) <= 4.0 * EPS * scale)


def _data(seed=0):
    rng = np.random.default_rng(seed)
    return Rotation.from_quat(rng.normal(size=(N, 4))), rng.normal(size=(N, 3)) * 10.0


@pytest.mark.parametrize("inverse", [False, True])
def test_apply_each_equals_scalar_path(inverse):
    r, v = _data()
    long = r.apply(v, inverse=inverse)
    short = np.concatenate([r[k : k + 10].apply(v[k : k + 10], inverse=inverse) for k in range(0, N, 10)])
    _close(long, short, v)


@pytest.mark.parametrize("inverse", [False, True])
def test_apply_one_equals_scalar_path(inverse):
    r, v = _data(1)
    one = r[3]
    long = one.apply(v, inverse=inverse)
    # Short batches (below 64) take the scalar loop over the same matrix.
    short = np.concatenate([one.apply(v[k : k + 10], inverse=inverse) for k in range(0, N, 10)])
    _close(long, short, v)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("inverse", [False, True])
def test_long_apply_names_first_bad_vector(bad, inverse):
    r, v = _data(2)
    v[700, 1] = bad
    v[900, 0] = bad
    with pytest.raises(ValueError, match="vector 700"):
        r.apply(v, inverse=inverse)
    with pytest.raises(ValueError, match="vector 700"):
        r[0].apply(v, inverse=inverse)


def test_long_apply_overflow_named():
    r, v = _data(3)
    v[321] = [1.7e308, 1.7e308, 1.7e308]  # the image's components can round over the range
    r = Rotation.from_rotvec(np.tile([0.0, 0.0, np.pi / 4], (N, 1)))
    with pytest.raises(ValueError, match="vector 321"):
        r.apply(v)
    with pytest.raises(ValueError, match="vector 321"):
        r[0].apply(v)
