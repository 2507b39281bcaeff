"""The finite rotation groups (scipy's `Rotation.create_group`): cyclic Cn, dihedral Dn,
tetrahedral T (12), octahedral O (24), icosahedral I (60), built from their unit quaternions
(the binary polyhedral groups, one of each pair q, -q) and rotation vectors."""

import itertools

import numpy as np

_PHI = (1.0 + 5.0**0.5) / 2.0


def _tetrahedral():
    # The 4 axis quaternions (identity and the half turns) and the 8 (+-1/2, ..., 1/2).
    q = [np.eye(4)[i] for i in range(4)]
    q += [np.array([sx, sy, sz, 1.0]) * 0.5 for sx, sy, sz in itertools.product((-1, 1), repeat=3)]
    return np.array(q)


def _octahedral():
    # Plus the 12 with two components +-1/sqrt(2) (one of each sign pair).
    c = 2.0**-0.5
    q = []
    for i, j in itertools.combinations(range(4), 2):
        for s in (1.0, -1.0):
            v = np.zeros(4)
            v[i], v[j] = c, s * c
            q.append(v)
    return np.concatenate([_tetrahedral(), np.array(q)])


def _even_permutations():
    for p in itertools.permutations(range(4)):
        inversions = sum(p[i] > p[j] for i in range(4) for j in range(i + 1, 4))
        if inversions % 2 == 0:
            yield p


def _icosahedral():
    # Plus the 48 even permutations of (phi, 1, 1/phi, 0) / 2 with signs (one of each pair).
    base = (0.5 * _PHI, 0.5, 0.5 / _PHI, 0.0)
    q = []
    for p in _even_permutations():
        for s in itertools.product((1.0, -1.0), repeat=3):
            v = np.zeros(4)
            signs = s + (1.0,)
            for k in range(4):
                v[p[k]] = base[k] * signs[k]
            q.append(v)
    q = np.array(q)
    # Each rotation appears once with each sign of its first non-zero signed entry: keep one.
    keep = []
    seen = set()
    for v in q:
        key = tuple(np.round(v if v[np.nonzero(v)[0][0]] > 0 else -v, 12))
        if key not in seen:
            seen.add(key)
            keep.append(v)
    return np.concatenate([_tetrahedral(), np.array(keep)])


def _cyclic_rotvecs(n, axis):
    rv = np.zeros((n, 3))
    rv[:, axis] = 2.0 * np.pi * np.arange(n) / n
    return rv


def _dihedral_rotvecs(n, axis):
    t = np.pi * np.arange(n) / n
    flips = np.pi * np.stack([np.zeros(n), np.cos(t), np.sin(t)], axis=1)
    return np.concatenate([_cyclic_rotvecs(n, axis), np.roll(flips, axis, axis=1)])


def create_group(cls, group, axis="Z"):
    if not isinstance(group, str):
        raise ValueError("`group` argument must be a string")
    permitted = ["x", "y", "z", "X", "Y", "Z"]
    if axis not in permitted:
        raise ValueError("`axis` must be one of " + ", ".join(permitted))
    if group in ("I", "O", "T"):
        q = {"I": _icosahedral, "O": _octahedral, "T": _tetrahedral}[group]()
        return cls.from_quat(q)
    if group[:1] in ("C", "D") and group[1:].isdigit():
        n = int(group[1:])
    else:
        raise ValueError("`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn'")
    if n < 1:
        raise ValueError("Group order must be positive")
    k = "xyz".index(axis.lower())
    rv = _cyclic_rotvecs(n, k) if group[0] == "C" else _dihedral_rotvecs(n, k)
    return cls.from_rotvec(rv)
