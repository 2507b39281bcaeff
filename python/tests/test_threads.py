"""Long batches are split across threads (`ROTKIT_NUM_THREADS`, default the machine's cores):
the results must be the same bits whatever the thread count, and a bad record is named as the
serial loop names it (the first one), wherever its part is. Each count runs in its own
interpreter, since the count is read once per process."""

import os
import subprocess
import sys

import numpy as np
# Enough records to split both kinds of function (the cheap ones from 2^19 a part).
SCRIPT = r"""
import sys, numpy as np
from rotkit import Rotation, Slerp
rng = np.random.default_rng(7)
# Halves of 550001 records: a boundary off every group of 4 or 8 unless the split rounds it.
n = 1_100_002
q = rng.normal(size=(n, 4))
v = rng.normal(size=(n, 3))
r = Rotation.from_quat(q)
out = [r.as_quat(), r.as_matrix(), r.as_rotvec(), r.as_euler("zyx"), r.as_mrp(),
       r.magnitude(), r.apply(v), r[5].apply(v), (r * r[::-1]).as_quat(),
       Rotation.from_rotvec(v).as_quat(), Rotation.from_euler("xyz", v).as_quat()]
s = Slerp([0.0, 1.0], r[:2])
out.append(s(np.linspace(0.0, 1.0, 70_000)).as_quat())
errs = []
for ks in ((3,), (600_001,), (n - 1,), (3, 600_001), (600_001, 1_000_000)):
    k = ks[0]
    bad = q.copy()
    bad[list(ks)] = np.nan
    try:
        Rotation.from_quat(bad)
    except ValueError as e:
        errs.append(str(e))
    bv = v.copy()
    bv[list(ks), 1] = np.inf
    try:
        Rotation.from_rotvec(bv)
    except ValueError as e:
        errs.append(str(e))
np.savez(sys.argv[1], *out)
open(sys.argv[1] + ".txt", "w").write("\n".join(errs))
"""


def _run(tmp_path, threads):
    path = str(tmp_path / f"t{threads}.npz")
    env = dict(os.environ, ROTKIT_NUM_THREADS=str(threads))
    subprocess.run([sys.executable, "-c", SCRIPT, path], check=True, env=env)
    with np.load(path) as z:
        arrays = [z[k] for k in sorted(z.files, key=lambda s: int(s.split("_")[1]))]
    return arrays, open(path + ".txt").read()


def test_thread_count_changes_no_bit(tmp_path):
    one, e1 = _run(tmp_path, 1)
    for t in (2, 3):
        many, et = _run(tmp_path, t)
        assert len(many) == len(one)
        for a, b in zip(one, many):
            assert a.shape == b.shape
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64))
        assert et == e1
    # The first bad record is the one named, in every part.
    names = [line.split(":")[0].split()[-1] for line in e1.splitlines()]
    assert names == ["3", "3", "600001", "600001", "1100001", "1100001", "3", "3", "600001", "600001"], e1
