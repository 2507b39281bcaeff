"""Noisy, ill-conditioned Wahba problems with scipy's answers, for the ignored sweep
`align::sweep_against_scipy` in tests/align.rs.

Run: python3 crates/rotkit/tests/data/align_sweep.py 10000 /tmp/align_sweep.txt
then: ALIGN_SWEEP=/tmp/align_sweep.txt cargo test -p rotkit --all-features --test align -- --ignored --nocapture sweep
One problem per line: n, a (3n numbers), b (3n), weights (n), scipy's quaternion (w x y z).
Families: vectors spread in all directions, nearly collinear (spread 1e-5..1), nearly coplanar
(thickness 1e-6..1); noise 1e-6..0.3; weight ratios 1..1e6.
"""
import sys
import numpy as np
from scipy.spatial.transform import Rotation as R

count, path = int(sys.argv[1]), sys.argv[2]
rng = np.random.default_rng(10)
with open(path, "w") as out:
    for t in range(count):
        n = int(rng.integers(3, 13))
        family = t % 3
        b = rng.normal(size=(n, 3))
        if family == 1:
            line = rng.normal(size=3)
            b = line + 10 ** rng.uniform(-5, 0) * rng.normal(size=(n, 3))
        elif family == 2:
            b[:, 2] *= 10 ** rng.uniform(-6, 0)
        rot = R.random(random_state=rng)
        noise = 10 ** rng.uniform(-6, -0.5)
        a = rot.apply(b) + noise * rng.normal(size=(n, 3)) * np.linalg.norm(b, axis=1)[:, None]
        w = 10 ** rng.uniform(0, 6 * rng.uniform(), size=n)
        q, _ = R.align_vectors(a, b, weights=w)
        x, y, z, s = q.as_quat()
        nums = [n, *a.ravel(), *b.ravel(), *w, s, x, y, z]
        out.write(" ".join(repr(float(v)) for v in nums) + "\n")
