"""Problems for `sweep_against_scipy` in tests/register.rs: noisy, ill-conditioned point sets
(nearly collinear, nearly coplanar, far from the origin, weighted), with scipy's rotation
(`Rotation.align_vectors` on numpy-centred points) and the textbook numpy Umeyama scale.

Run: python3 crates/rotkit/tests/data/register_sweep.py COUNT OUT
Each line: n, from (3n), to (3n), weights (n), scipy's quaternion (w x y z), numpy's scale.
"""
import sys
import numpy as np
from scipy.spatial.transform import Rotation as R

count, out = int(sys.argv[1]), sys.argv[2]
rng = np.random.default_rng(20261215)


def umeyama_scale(a, b, w):
    """Umeyama (1991), eq. 42 with weights: s = tr(D S) / sigma_a^2."""
    wn = w / w.sum()
    ca, cb = wn @ a, wn @ b
    ac, bc = a - ca, b - cb
    sigma = (bc * wn[:, None]).T @ ac
    u, d, vt = np.linalg.svd(sigma)
    s = np.ones(3)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:
        s[2] = -1.0
    var = wn @ (ac * ac).sum(axis=1)
    return float((d * s).sum() / var)


with open(out, "w") as f:
    for k in range(count):
        n = 3 + k % 10
        thin = 10.0 ** -rng.uniform(0, 8)
        shape = k % 3
        p = rng.uniform(-1, 1, size=(n, 3))
        if shape == 0:  # nearly collinear
            p[:, 1:] *= thin
        elif shape == 1:  # nearly coplanar
            p[:, 2] *= thin
        offset = rng.uniform(-1, 1, 3) * 10.0 ** rng.integers(-2, 7)
        frm = p + offset
        rot = R.random(random_state=rng)
        s = rng.uniform(0.1, 10)
        t = rng.uniform(-1, 1, 3) * 10.0 ** rng.integers(-2, 7)
        noise = [0.0, 1e-12, 1e-6, 1e-2, 0.3][k % 5]
        to = s * rot.apply(frm) + t + noise * rng.normal(size=(n, 3))
        w = rng.uniform(0.1, 3.0, n) if k % 2 else 10.0 ** rng.uniform(0, 8, n)
        wn = w / w.sum()
        ca, cb = wn @ frm, wn @ to
        q, _ = R.align_vectors(to - cb, frm - ca, weights=w)
        x, y, z, qw = q.as_quat()
        vals = [n, *frm.ravel(), *to.ravel(), *w, qw, x, y, z, umeyama_scale(frm, to, w)]
        f.write(" ".join(repr(float(v)) if i else str(v) for i, v in enumerate(vals)) + "\n")
