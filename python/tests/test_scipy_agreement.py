"""rotkit's classes give scipy's values (to rounding) where both are defined: the same curve
for RotationSpline with scipy's ends, the same Slerp, the same fits and means, and the same
results when called from several threads at once (the GIL is released for long batches)."""

import threading

import numpy as np
import pytest
from scipy.spatial import transform as sst

import rotkit


def keyframes(n=7, seed=1):
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.uniform(0.5, 2.0, size=n))
    q = rng.normal(size=(n, 4))
    return t, q


def angle(a, b):
    """The rotation angles between two batches of quaternions (by scipy)."""
    return (sst.Rotation.from_quat(a).inv() * sst.Rotation.from_quat(b)).magnitude()


def test_rotation_spline_with_scipy_ends_is_scipys_curve(monkeypatch):
    t, q = keyframes()
    ours = rotkit.RotationSpline(t, rotkit.Rotation.from_quat(q))
    # scipy solves the C2 conditions by a fixed-point iteration that stops after 10 steps or
    # at 1e-9 relative (2e-6 rad off the solution for these keyframes, 1.5 rad apart);
    # rotkit's Newton iteration goes to rounding. Run scipy's to convergence to compare.
    monkeypatch.setattr(sst.RotationSpline, "MAX_ITER", 200)
    monkeypatch.setattr(sst.RotationSpline, "TOL", 1e-15)
    theirs = sst.RotationSpline(t, sst.Rotation.from_quat(q))
    s = np.linspace(t[0], t[-1], 301)
    assert np.max(angle(ours(s).as_quat(), theirs(s).as_quat())) < 1e-12
    for order in (1, 2):
        a, b = ours(s, order), theirs(s, order)
        assert np.max(np.abs(a - b)) < 1e-10 * max(1.0, np.max(np.abs(b)))


def test_slerp_is_scipys():
    t, q = keyframes()
    s = np.linspace(t[0], t[-1], 301)
    ours = rotkit.Slerp(t, rotkit.Rotation.from_quat(q))(s)
    theirs = sst.Slerp(t, sst.Rotation.from_quat(q))(s)
    assert np.max(angle(ours.as_quat(), theirs.as_quat())) < 1e-14


@pytest.mark.parametrize("seq", ["xyz", "ZYZ", "XZY", "zxz"])
def test_euler_and_other_forms_agree_with_scipy_away_from_the_lock(seq):
    rng = np.random.default_rng(2)
    q = rng.normal(size=(500, 4))
    ours, theirs = rotkit.Rotation.from_quat(q), sst.Rotation.from_quat(q)
    np.testing.assert_allclose(ours.as_matrix(), theirs.as_matrix(), atol=1e-15)
    np.testing.assert_allclose(ours.as_rotvec(), theirs.as_rotvec(), atol=1e-14)
    np.testing.assert_allclose(ours.as_mrp(), theirs.as_mrp(), atol=1e-14)
    np.testing.assert_allclose(ours.as_quat(canonical=True), theirs.as_quat(canonical=True), atol=1e-15)
    np.testing.assert_allclose(ours.as_euler(seq), theirs.as_euler(seq), atol=1e-12)
    m = theirs.as_matrix()
    np.testing.assert_allclose(rotkit.Rotation.from_matrix(m).as_quat(), sst.Rotation.from_matrix(m).as_quat(), atol=1e-15)


def test_mean_and_align_agree_with_scipy():
    rng = np.random.default_rng(3)
    base = rng.normal(size=4)
    q = base + 0.1 * rng.normal(size=(50, 4))
    w = rng.uniform(0.1, 1.0, size=50)
    ours = rotkit.Rotation.from_quat(q).mean(weights=w)
    theirs = sst.Rotation.from_quat(q).mean(weights=w)
    assert angle(ours.as_quat(), theirs.as_quat()) < 1e-14
    b = rng.normal(size=(10, 3))
    a = sst.Rotation.from_quat(base).apply(b) + 1e-3 * rng.normal(size=(10, 3))
    r1, e1, s1 = rotkit.Rotation.align_vectors(a, b, weights=w[:10], return_sensitivity=True)
    r2, e2, s2 = sst.Rotation.align_vectors(a, b, weights=w[:10], return_sensitivity=True)
    assert angle(r1.as_quat(), r2.as_quat()) < 1e-13
    assert abs(e1 - e2) < 1e-9 * e2
    np.testing.assert_allclose(s1, s2, rtol=1e-9)


def test_threads_get_the_same_results():
    q = np.random.default_rng(4).normal(size=(200_000, 4))
    r = rotkit.Rotation.from_quat(q)
    expected = r.as_matrix()
    results = [None] * 4

    def work(i):
        results[i] = r.as_matrix()

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for got in results:
        np.testing.assert_array_equal(got, expected)
