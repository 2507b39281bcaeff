#!/usr/bin/env python3
"""`rot convert` against a numpy/scipy pipeline doing the same conversion file to file.

Writes 10^6 random unit quaternions (w x y z, repr precision) to a temporary file, then times
(child CPU time, best of --reps runs) `rot convert --from quat --to matrix` and `--to euler:ZYX`
into a file, and the numpy/scipy pipeline: np.loadtxt, Rotation.from_quat(q, scalar_first=True)
.as_matrix() or .as_euler("ZYX"), np.savetxt with "%.17g" (round-trip precision). Prints lines
per second and the ratio.

Run: cargo build -p rot --release && python3 benches/scipy_convert.py [--rot PATH] [--reps N]
Needs numpy and scipy (pip install --user numpy scipy).
"""
import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.spatial.transform import Rotation


def pipeline(src, dst, to):
    q = np.loadtxt(src)
    r = Rotation.from_quat(q, scalar_first=True)
    out = r.as_matrix().reshape(-1, 9) if to == "matrix" else r.as_euler("ZYX")
    np.savetxt(dst, out, fmt="%.17g")


def cpu_time(cmd, reps):
    best = (float("inf"), float("inf"))
    for _ in range(reps):
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        w0 = time.perf_counter()
        subprocess.run(cmd, shell=True, check=True)
        w1 = time.perf_counter()
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
        best = min(best, (cpu, w1 - w0))
    return best


def main():
    if len(sys.argv) == 5 and sys.argv[1] == "--pipeline":
        pipeline(sys.argv[2], sys.argv[3], sys.argv[4])
        return
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser()
    ap.add_argument("--rot", default=os.path.join(root, "target", "release", "rot"))
    ap.add_argument("--lines", type=int, default=1_000_000)
    ap.add_argument("--reps", type=int, default=3)
    a = ap.parse_args()
    rng = np.random.default_rng(14)
    q = rng.normal(size=(a.lines, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    with tempfile.TemporaryDirectory() as d:
        src = os.path.join(d, "q.txt")
        with open(src, "w") as f:
            f.writelines(" ".join(repr(float(x)) for x in row) + "\n" for row in q)
        me = os.path.abspath(__file__)
        for to, kind in [("matrix", "matrix"), ("euler:ZYX", "euler")]:
            out = os.path.join(d, "out.txt")
            rot = cpu_time(f"{a.rot} convert --from quat --to {to} < {src} > {out}", a.reps)
            py = cpu_time(f"{sys.executable} {me} --pipeline {src} {out} {kind}", a.reps)
            print(
                f"{to}: rot {a.lines / rot[0]:.3g} lines/s, numpy/scipy {a.lines / py[0]:.3g} "
                f"lines/s (CPU time); rot / scipy {py[0] / rot[0]:.1f}x "
                f"(wall {rot[1]:.2f} s, {py[1]:.2f} s)"
            )


if __name__ == "__main__":
    main()
