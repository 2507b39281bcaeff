"""rotkit's Python package agrees with the Rust library to the bit: the `rot` command-line
tool (the same library, built by cargo) converts the same inputs, and its shortest
round-trip numbers must parse to exactly the floats the Python side returns."""

import os
import shutil
import subprocess

import numpy as np
import pytest

import rotkit

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

pytestmark = pytest.mark.skipif(shutil.which("cargo") is None, reason="needs cargo")


def rot(args, lines):
    r = subprocess.run(
        ["cargo", "run", "-q", "-p", "rot", "--", "convert", *args],
        input="\n".join(lines) + "\n",
        capture_output=True,
        text=True,
        cwd=ROOT,
        env={**os.environ, "CARGO_INCREMENTAL": "0"},
        timeout=600,
    )
    assert r.returncode == 0, r.stderr
    return np.array([[float(x) for x in line.split()] for line in r.stdout.splitlines()])


def inputs():
    rng = np.random.default_rng(15)
    # 300 records: past the batch-kernel threshold (64), with a tail off the chunk (256).
    q = rng.normal(size=(300, 4))
    # Hard cases: tiny angles, angles near pi, axes, gimbal lock.
    q[0] = [1e-17, 0, 0, 1]
    q[1] = [1, 1e-9, 0, 1e-12]
    q[2] = [0, 0, 1, 0]
    q[3] = [0.5, 0.5, 0.5, 0.5]
    q[4] = [0, np.sin(np.pi / 4 - 1e-9), 0, np.cos(np.pi / 4 - 1e-9)]
    return q


def lines(a):
    return [" ".join(repr(float(x)) for x in row) for row in a]


def test_quaternion_outputs_match_the_cli_bit_for_bit():
    q = inputs()
    cli = rot(["--from", "quat-xyzw", "--to", "quat-xyzw,matrix,rotvec,mrp,angle"], lines(q))
    r = rotkit.Rotation.from_quat(q)
    py = np.concatenate(
        [
            r.as_quat(canonical=True),
            r.as_matrix().reshape(-1, 9),
            r.as_rotvec(),
            r.as_mrp(),
            r.magnitude()[:, None],
        ],
        axis=1,
    )
    np.testing.assert_array_equal(py, cli)


@pytest.mark.parametrize("seq", ["ZYZ", "xyz", "ZYX", "yxy"])
def test_euler_matches_the_cli_bit_for_bit(seq):
    q = inputs()
    cli = rot(["--from", "quat-xyzw", "--to", f"euler:{seq}"], lines(q))
    py = rotkit.Rotation.from_quat(q).as_euler(seq, suppress_warnings=True)
    np.testing.assert_array_equal(py, cli)
    back = rot(["--from", f"euler:{seq}", "--to", "quat-xyzw"], lines(py))
    np.testing.assert_array_equal(rotkit.Rotation.from_euler(seq, py).as_quat(canonical=True), back)


def test_from_rotvec_and_mrp_match_the_cli_bit_for_bit():
    rng = np.random.default_rng(3)
    v = rng.normal(size=(300, 3)) * 2.0
    v[0] = [1e-12, 0, 0]
    v[1] = [0, 0, np.pi - 1e-9]
    for rep, make in (("rotvec", rotkit.Rotation.from_rotvec), ("mrp", rotkit.Rotation.from_mrp)):
        cli = rot(["--from", rep, "--to", "quat-xyzw"], lines(v))
        np.testing.assert_array_equal(make(v).as_quat(canonical=True), cli)


def test_matrix_input_matches_the_cli_bit_for_bit():
    rng = np.random.default_rng(4)
    m = rotkit.Rotation.from_quat(rng.normal(size=(20, 4))).as_matrix()
    m = m + rng.normal(size=m.shape) * 1e-4  # measured matrices: the nearest rotation
    cli = rot(["--from", "matrix", "--orthonormalize", "--to", "quat-xyzw"], lines(m.reshape(-1, 9)))
    np.testing.assert_array_equal(rotkit.Rotation.from_matrix(m).as_quat(canonical=True), cli)


@pytest.mark.parametrize("seq", ["ZYX", "zxz", "XY", "y"])
def test_degrees_match_the_cli_bit_for_bit(seq):
    rng = np.random.default_rng(5)
    a = rng.uniform(-180, 180, size=(20, len(seq))).round(1)
    a[0] = 90.0
    a[1] = [180.0, -90.0, 45.0][: len(seq)]
    cli = rot(["--from", f"euler:{seq}", "--degrees", "--to", "quat-xyzw,rotvec"], lines(a))
    r = rotkit.Rotation.from_euler(seq, a, degrees=True)
    py = np.concatenate([r.as_quat(canonical=True), r.as_rotvec(degrees=True)], axis=1)
    np.testing.assert_array_equal(py, cli)
    if len(seq) == 3:
        q = r.as_quat(canonical=True)
        back = rot(["--from", "quat-xyzw", "--degrees", "--to", f"euler:{seq}"], lines(q))
        np.testing.assert_array_equal(
            rotkit.Rotation.from_quat(q).as_euler(seq, degrees=True, suppress_warnings=True), back
        )


def test_multiples_of_90_degrees_are_exact():
    r = rotkit.Rotation.from_euler("ZYX", [90, 0, 0], degrees=True)
    np.testing.assert_array_equal(r.as_matrix(), [[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    np.testing.assert_array_equal(r.as_euler("ZYX", degrees=True), [90, 0, 0])
    np.testing.assert_array_equal(rotkit.Rotation.from_rotvec([0, 180, 0], degrees=True).as_quat(), [0, 1, 0, 0])
