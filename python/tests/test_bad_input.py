"""Bad input: a ValueError naming what is wrong, never a crash, never a NaN in a result."""

import numpy as np
import pytest

import rotkit
from rotkit import Rotation, Slerp, extras

NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize(
    "make, match",
    [
        (lambda: Rotation.from_quat([0, 0, 0, 0]), "quaternion 0"),
        (lambda: Rotation.from_quat([[0, 0, 0, 1], [NAN, 0, 0, 1]]), "quaternion 1: .*non-finite"),
        (lambda: Rotation.from_quat([INF, 0, 0, 1]), "non-finite"),
        (lambda: Rotation.from_quat([1, 2, 3]), "shape"),
        (lambda: Rotation([0, 0, 0, 2.0], normalize=False), r"quaternion 0 has \|q\|\^2 = 4"),
        (lambda: Rotation([[0, 0, 0, 1.0], [NAN, 0, 0, 1]], normalize=False), "quaternion 1"),
        (lambda: Rotation.from_rotvec([INF, 0, 0]), "rotation vector 0"),
        (lambda: Rotation.from_matrix(np.diag([1e300, 1e300, 1e-300])), "singular"),
        (lambda: Rotation.from_mrp([NAN, 0, 0]), "MRP"),
        (lambda: Rotation.from_matrix(np.diag([1.0, 1.0, -1.0])), "Non-positive determinant"),
        (lambda: Rotation.from_matrix(np.zeros((3, 3))), "Non-positive determinant"),
        (lambda: Rotation.from_matrix(np.full((3, 3), NAN)), "rotation matrix 0: .*non-finite"),
        (lambda: Rotation.from_euler("xyz", [0, NAN, 0]), "Euler angles 0"),
        (lambda: Rotation.from_euler("xxz", [0, 0, 0]), "consecutive axes"),
        (lambda: Rotation.from_euler("xYz", [0, 0, 0]), "Expected axes"),
        (lambda: Rotation.identity().as_euler("xy"), "Expected 3 axes"),
        (lambda: Rotation.from_davenport(np.eye(3), "e", [0, NAN, 0]), "Davenport angles 0"),
        (lambda: Rotation.from_davenport([[1, 0, 0], [1, 1, 0], [0, 0, 1]], "e", [0, 0, 0]), "orthogonal"),
        (lambda: Rotation.identity() ** NAN, "exponent"),
        (lambda: Rotation.random(2).mean(weights=[1, NAN]), "weight"),
        (lambda: Rotation.random(2).mean(weights=[0, 0]), "weight"),
        (lambda: Rotation.align_vectors([[1, 0, 0], [0, 1, 0]], [[NAN, 0, 0], [0, 1, 0]]), "non-finite"),
        (lambda: Rotation.align_vectors([[1, 0, 0]], [[0, 0, 0]]), "zero length"),
        (lambda: Slerp([0, 0], Rotation.random(2)), "strictly increasing"),
        (lambda: Slerp([0, 1e-310], Rotation.from_rotvec([[0, 0, 0], [1, 0, 0]])), "rate"),
        (lambda: Slerp([0, 1], Rotation.random(2))(2.0), "within the range"),
        (lambda: Slerp([0, 1], Rotation.random(2))(NAN), "within the range"),
        (lambda: rotkit.RotationSpline([0, 1, 2], Rotation.random(3))(NAN), "time 0: .*non-finite"),
        (lambda: rotkit.RotationSpline([0, 1e-300, 2e-300], Rotation.from_rotvec([[0, 0, 0], [1, 0, 0], [0, 0, 0]])), "too large|overflow|not a float|exceeds"),
        (lambda: extras.hopf_grid(7), "Hopf grid level"),
        (lambda: extras.geodesic_mean(Rotation.from_rotvec([[0, 0, 0], [np.pi, 0, 0]])), "mean"),
        (lambda: extras.smooth([0, 1, 2], Rotation.random(3), 5, 2), "window|samples"),
        (lambda: extras.angular_velocity_from_samples([0, 1, 2], Rotation.random(3), order=3), "order"),
        (lambda: extras.integrate_magnus(Rotation.identity(), [0, 1], np.zeros((2, 3))), "four"),
        (lambda: extras.integrate_magnus(Rotation.identity(), np.arange(4.0), np.full((4, 3), NAN)), "non-finite"),
    ],
)
def test_bad_input_is_a_value_error_naming_it(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_messages_say_by_how_much():
    with pytest.raises(ValueError) as e:
        Rotation.from_matrix(np.diag([1.0, 1.0, -1.0]))
    assert "determinant is -1" in str(e.value)


def test_no_nan_from_extreme_finite_input():
    big = np.array([[1e308, -1e308, 1e308, 1e308], [1e-320, 0, 0, 1e-320], [1, 1e-300, 0, 0]])
    r = Rotation.from_quat(big)
    for out in (r.as_quat(), r.as_matrix(), r.as_rotvec(), r.as_mrp(), r.magnitude(),
                r.as_euler("ZYZ", suppress_warnings=True), r.apply([1e300, -1e300, 1e300]),
                (r * r).as_quat(), (r ** 0.3).as_quat()):
        assert np.all(np.isfinite(out))
    m = Rotation.from_matrix(np.array([[1e300, -1e299, 0], [1e299, 1e300, 0], [0, 0, 1e300]]))
    assert np.all(np.isfinite(m.as_quat()))
    v = Rotation.from_rotvec([1e308, 1e308, 0])  # a finite length: a rotation
    assert np.all(np.isfinite(v.as_quat()))
    s = Slerp([-1e308, 1e308], Rotation.from_rotvec([[0, 0, 0], [0, 0, 1]]))
    assert np.all(np.isfinite(s([-1e308, 0.0, 1e308]).as_quat()))
