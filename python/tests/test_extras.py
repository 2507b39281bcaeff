"""rotkit's own uses through Python: means, median, sample sets, smoothing, rates, Magnus
integration, gimbal-lock distance. Each checks a property the right answer has."""

import numpy as np
import pytest

import rotkit
from rotkit import Rotation, extras


def about(axis, angles):
    v = np.zeros((len(angles), 3))
    v[:, "xyz".index(axis)] = angles
    return Rotation.from_rotvec(v)


def test_geodesic_mean_of_rotations_about_one_axis_is_the_mean_angle():
    m = extras.geodesic_mean(about("x", [-0.3, 0.1, 0.5]))
    assert m.single
    assert abs(m.magnitude() - 0.1) < 1e-15
    w = extras.geodesic_mean(about("z", [0.0, 1.0]), weights=[1.0, 3.0])
    assert abs(w.as_rotvec()[2] - 0.75) < 1e-15


def test_median_ignores_an_outlier():
    r = Rotation.concatenate([about("z", 0.01 * np.arange(6)), Rotation.from_rotvec([2.5, 0, 0])])
    m = extras.median(r)
    assert (m * Rotation.from_rotvec([0, 0, 0.025]).inv()).magnitude() < 0.01
    # The chordal mean (scipy's) is pulled away by the outlier.
    assert (r.mean() * Rotation.from_rotvec([0, 0, 0.025]).inv()).magnitude() > 0.1


def test_super_fibonacci_is_unit_and_spread():
    s = extras.super_fibonacci(1000)
    assert len(s) == 1000
    assert np.allclose(np.linalg.norm(s.as_quat(), axis=1), 1.0, atol=4e-16)
    assert np.degrees(extras.min_separation(s)) > 15.0
    probes = extras.super_fibonacci(4001)
    r = extras.covering_radius(s, probes)
    assert 0.1 < r < 0.5


def test_hopf_grid_sizes():
    assert len(extras.hopf_grid(0)) == 72
    assert len(extras.hopf_grid(1)) == 576


def test_smooth_keeps_a_constant_rate_motion_and_gives_its_rates():
    t = np.linspace(0.0, 2.0, 41)
    w = np.array([0.3, -0.1, 0.5])
    r = Rotation.from_rotvec(t[:, None] * w)
    s = extras.smooth(t, r, 3, 2)
    assert np.max((s * r.inv()).magnitude()) < 1e-13
    s, vel, acc = extras.smooth(t, r, 3, 2, rates=True)
    assert np.max(np.abs(vel - w)) < 1e-12
    assert np.max(np.abs(acc)) < 1e-10


def test_angular_velocity_from_samples_and_magnus_integration_invert_each_other():
    t = np.linspace(0.0, 1.0, 21)
    w = np.array([0.3, -0.1, 0.5])
    r = Rotation.from_rotvec(t[:, None] * w)
    rates = extras.angular_velocity_from_samples(t, r, order=4)
    assert rates.shape == (21, 3)
    assert np.max(np.abs(rates - w)) < 1e-13
    back = extras.integrate_magnus(r[0], t, rates)
    assert np.max((back * r.inv()).magnitude()) < 1e-13


def test_angular_velocity_from_samples_over_windows_spanning_more_than_pi():
    # 9 rad/s, uneven steps up to 2.25 rad: the order-4 windows span up to 6.5 rad (the logs are
    # unwrapped along each window; consecutive samples stay less than pi apart).
    w = np.array([0.0, 9.0, 0.0])
    t = np.cumsum([0.0, 0.25, 0.1, 0.2, 0.15, 0.25, 0.05, 0.2, 0.1])
    r = Rotation.from_rotvec(t[:, None] * w)
    for order in (2, 4):
        for frame in ("body", "space"):
            rates = extras.angular_velocity_from_samples(t, r, order=order, frame=frame)
            assert np.max(np.abs(rates - w)) < 1e-12


def test_gimbal_lock_distance_is_relative_accurate_near_the_lock():
    r = Rotation.from_euler("ZYX", [0.3, np.pi / 2 - 1e-10, 0.2])
    d = extras.gimbal_lock_distance(r, "ZYX")
    assert abs(d - 1e-10) < 1e-15
    ds = extras.gimbal_lock_distance(Rotation.from_euler("ZYX", [[0.3, 0.2, 0.1], [0, np.pi / 2, 0]]), "ZYX")
    assert ds.shape == (2,) and ds[1] < 2e-16 and abs(ds[0] - (np.pi / 2 - 0.2)) < 1e-15


def test_rotation_spline_natural_ends_have_zero_end_acceleration():
    t = np.array([0.0, 1.0, 2.5, 4.0])
    r = Rotation.from_euler("xyz", [[0, 0, 0], [0.2, 0.1, 0.3], [0.5, -0.2, 0.4], [0.1, 0.0, 0.9]])
    nat = rotkit.RotationSpline(t, r, ends="natural")
    acc = nat(t[[0, -1]], 2)
    assert np.max(np.abs(acc)) < 1e-12
    sci = rotkit.RotationSpline(t, r)
    assert np.max(np.abs(sci(t[[0, -1]], 2))) > 1e-3
    for s in (nat, sci):
        assert np.max((s(t) * r.inv()).magnitude()) < 1e-15


def test_euler_near_gimbal_lock_is_exact_where_the_rotation_is_known():
    # Middle angle 1e-9 from the lock: scipy warns (within 1e-7) and rounds; rotkit's angles
    # give back the rotation to rounding.
    e = np.array([0.4, 1e-9, -0.1])
    r = Rotation.from_euler("ZYZ", e)
    with pytest.warns(UserWarning, match="Gimbal lock"):
        a = r.as_euler("ZYZ")
    assert (Rotation.from_euler("ZYZ", a) * r.inv()).magnitude() < 1e-15
    assert abs(a[1] - 1e-9) < 1e-24
