"""Generates the scipy reference values in tests/align.rs (`scipy_cases`).

Run: python3 crates/rotkit/tests/data/align_scipy.py  (numpy, scipy; printed with scipy 1.17.1)
Prints Rust constants: per case a, b, weights, then scipy's quaternion (w, x, y, z), rssd and
sensitivity matrix.
"""
import numpy as np
import scipy
from scipy.spatial.transform import Rotation as R

rng = np.random.default_rng(20261214)


def case(name, a, b, w):
    rot, rssd, sens = R.align_vectors(a, b, weights=w, return_sensitivity=True)
    x, y, z, s = rot.as_quat()
    print(f"    // {name}")
    print("    Case {")
    print("        a: &[" + ", ".join(f"[{float(v[0])!r}, {float(v[1])!r}, {float(v[2])!r}]" for v in a) + "],")
    print("        b: &[" + ", ".join(f"[{float(v[0])!r}, {float(v[1])!r}, {float(v[2])!r}]" for v in b) + "],")
    print("        w: &[" + ", ".join(f"{float(v)!r}" for v in w) + "],")
    print(f"        q: [{float(s)!r}, {float(x)!r}, {float(y)!r}, {float(z)!r}],")
    print(f"        rssd: {float(rssd)!r},")
    print("        sens: [" + ", ".join("[" + ", ".join(f"{float(v)!r}" for v in row) + "]" for row in sens) + "],")
    print("    },")


print(f"// scipy {scipy.__version__}, numpy {np.__version__}")
for n, noise in [(6, 0.1), (4, 0.01), (10, 0.3), (3, 0.05)]:
    r = R.random(random_state=rng)
    b = rng.normal(size=(n, 3))
    a = r.apply(b) + noise * rng.normal(size=(n, 3))
    w = rng.uniform(0.2, 3.0, size=n)
    case(f"{n} pairs, noise {noise}", a, b, w)
# det B < 0: a is a reflection of b (plus noise).
b = rng.normal(size=(5, 3))
a = b * np.array([1.0, 1.0, -1.0]) + 0.05 * rng.normal(size=(5, 3))
case("det B < 0 (reflected data)", a, b, np.ones(5))
