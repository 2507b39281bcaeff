"""rotkit vs scipy.spatial.transform, in the same run, on the same inputs.

    cd python && .venv/bin/maturin develop --release && .venv/bin/python bench.py

(after `bash python/run-tests.sh` has made the venv). Prints, per operation, the best time per
call of each over several repeats and the ratio scipy / rotkit (above 1: rotkit is faster).
The machine may be loaded: only the ratios mean anything.
"""

import sys
import timeit

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as SR, Slerp as SS

import rotkit
from rotkit import Rotation as KR, Slerp as KS

N = 100_000


def best_pair(fs, fk, number, repeat=15):
    """Best time per call of each, the two timed in alternation so that both see the same
    machine load."""
    ts, tk = [], []
    for _ in range(repeat):
        ts.append(timeit.timeit(fs, number=number))
        tk.append(timeit.timeit(fk, number=number))
    return min(ts) / number, min(tk) / number


def cases():
    rng = np.random.default_rng(0)
    q1 = rng.normal(size=4)
    q1 /= np.linalg.norm(q1)
    v1 = rng.normal(size=3)
    qn = rng.normal(size=(N, 4))
    qn /= np.linalg.norm(qn, axis=1, keepdims=True)
    vn = rng.normal(size=(N, 3))
    t = np.linspace(0.0, 1.0, N)
    keys = rng.normal(size=(11, 4))
    def library(R, S):
        # One scope per library: the lambdas must not share (late-bound) loop variables.
        a, b = R.from_quat(q1), R.from_quat(q1[::-1].copy())
        A, B = R.from_quat(qn), R.from_quat(qn[::-1].copy())
        mats = A.as_matrix()
        s = S(np.linspace(0.0, 1.0, 11), R.from_quat(keys))
        return [
            ("single from_quat", lambda: R.from_quat(q1), 5000),
            ("single as_matrix", lambda: a.as_matrix(), 5000),
            ("single as_euler", lambda: a.as_euler("xyz"), 5000),
            ("single apply", lambda: a.apply(v1), 5000),
            ("single multiply", lambda: a * b, 5000),
            ("1e5 from_quat", lambda: R.from_quat(qn), 3),
            ("1e5 as_matrix", lambda: A.as_matrix(), 3),
            ("1e5 as_euler", lambda: A.as_euler("xyz"), 3),
            ("1e5 apply", lambda: A.apply(vn), 3),
            ("1e5 apply, one rotation", lambda: a.apply(vn), 3),
            ("1e5 multiply", lambda: A * B, 3),
            ("1e5 from_matrix", lambda: R.from_matrix(mats), 3),
            ("1e5 as_rotvec", lambda: A.as_rotvec(), 3),
            ("1e5 Slerp", lambda: s(t), 3),
        ]

    out = [("scipy", library(SR, SS)), ("rotkit", library(KR, KS))]
    return out


def main():
    (_, sc), (_, rk) = cases()
    print(f"scipy {scipy.__version__}, rotkit {rotkit.__version__}, numpy {np.__version__}, "
          f"python {sys.version.split()[0]}")
    print(f"| operation | scipy | rotkit | scipy / rotkit |")
    print(f"|---|---|---|---|")
    for (name, fs, n), (_, fk, _) in zip(sc, rk):
        fs(), fk()  # warm up
        ts, tk = best_pair(fs, fk, n)
        unit, k = ("us", 1e6) if ts < 1e-3 else ("ms", 1e3)
        print(f"| {name} | {ts * k:.2f} {unit} | {tk * k:.2f} {unit} | {ts / tk:.2f} |")


if __name__ == "__main__":
    main()
