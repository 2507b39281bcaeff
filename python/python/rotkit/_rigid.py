"""rotkit.RigidTransform: scipy's `RigidTransform` interface over rotkit's `Displacement3`.

Stored as scipy stores it, an (..., 4, 4) float64 homogeneous matrix (a single transform has
shape (4, 4)); the conversions, products, inverses and point maps are rotkit's, on (quaternion,
translation) records.
"""

from __future__ import annotations

import numpy as np

from . import _rotkit as _rk
from ._rotation import Rotation, _broadcastable, _f64, _flat, _pair, _shape_arg

__all__ = ["RigidTransform"]


def _poses(m):
    """(..., 4, 4) matrices with orthonormal rotation blocks -> (..., 7) records."""
    q = Rotation.from_matrix(m[..., :3, :3], assume_valid=True)._quat
    return np.ascontiguousarray(np.concatenate([q, m[..., :3, 3]], axis=-1))


def _matrices(p):
    return _rk.rt_as_matrix(_flat(np.ascontiguousarray(p))).reshape(p.shape[:-1] + (4, 4))


class RigidTransform:
    """A rigid transform (rotation then translation, `x' = R x + t`) or an N-d batch of them,
    with scipy's `RigidTransform` interface."""

    __slots__ = ("_matrix",)

    def __init__(self, matrix, normalize=True, copy=True):
        m = _f64(matrix)
        if m.ndim < 2 or m.shape[-2:] != (4, 4):
            raise ValueError(f"Expected `matrix` to have shape (..., 4, 4), got {m.shape}.")
        if normalize or copy:
            m = m.copy()
        ok = np.all(m[..., 3, :] == np.array([0, 0, 0, 1.0]), axis=-1)
        if not np.all(ok):
            idx = () if ok.shape == () else tuple(int(i[0]) for i in np.nonzero(~ok))
            raise ValueError(
                f"Expected last row of transformation matrix {idx} to be exactly "
                f"[0, 0, 0, 1], got {m[idx + (3, Ellipsis)]}"
            )
        if normalize and m.size:
            # The rotation block replaced by its nearest rotation (rotkit's polar factor).
            m[..., :3, :3] = Rotation.from_matrix(m[..., :3, :3]).as_matrix()
        self._matrix = m

    @classmethod
    def _raw(cls, m):
        t = cls.__new__(cls)
        t._matrix = m
        return t

    def __repr__(self):
        m = f"{self.as_matrix()!r}".splitlines()
        m[1:] = [" " * 27 + line for line in m[1:]]
        return "RigidTransform.from_matrix(" + "\n".join(m) + ")"

    def __reduce__(self):
        return (self.__class__.from_matrix, (self._matrix,))

    # ------------------------------------------------------------ constructors

    @staticmethod
    def from_matrix(matrix):
        return RigidTransform(matrix, normalize=True, copy=True)

    @staticmethod
    def from_rotation(rotation):
        if not isinstance(rotation, Rotation):
            raise TypeError(
                f"Expected `rotation` to be a `Rotation` instance, got {type(rotation)}."
            )
        q = rotation._quat
        p = np.concatenate([q, np.zeros(q.shape[:-1] + (3,))], axis=-1)
        return RigidTransform._raw(_matrices(p))

    @staticmethod
    def from_translation(translation):
        t = _f64(translation)
        if t.ndim == 0 or t.shape[-1] != 3:
            raise ValueError(f"Expected `translation` to have shape (..., 3), got {t.shape}.")
        m = np.zeros(t.shape[:-1] + (4, 4))
        m[...] = np.eye(4)
        m[..., :3, 3] = t
        return RigidTransform._raw(m)

    @staticmethod
    def from_components(translation, rotation):
        return RigidTransform.from_translation(translation) * RigidTransform.from_rotation(rotation)

    @staticmethod
    def from_exp_coords(exp_coords):
        v = _f64(exp_coords)
        if v.ndim == 0 or v.shape[-1] != 6:
            raise ValueError(f"Expected `exp_coords` to have shape (..., 6), got {v.shape}.")
        p = _rk.rt_from_exp_coords(_flat(v)).reshape(v.shape[:-1] + (7,))
        return RigidTransform._raw(_matrices(p))

    @staticmethod
    def from_dual_quat(dual_quat, *, scalar_first=False):
        dq = _f64(dual_quat)
        if dq.ndim == 0 or dq.shape[-1] != 8:
            raise ValueError(f"Expected `dual_quat` to have shape (..., 8), got {dq.shape}.")
        real, dual = dq[..., :4], dq[..., 4:]
        if scalar_first:
            real, dual = np.roll(real, -1, axis=-1), np.roll(dual, -1, axis=-1)
        # scipy's convention for inputs off the unit dual quaternions: divide by the real
        # part's norm (a zero real part is the identity rotation), and drop the dual part's
        # component along the real part.
        norm = np.linalg.norm(real, axis=-1, keepdims=True)
        zero = norm == 0.0
        real = np.where(zero, np.array([0, 0, 0, 1.0]), real)
        norm = np.where(zero, 1.0, norm)
        real, dual = real / norm, dual / norm
        dual = dual - np.sum(real * dual, axis=-1, keepdims=True) * real
        flat = np.ascontiguousarray(np.concatenate([real, dual], axis=-1))
        p = _rk.rt_from_dual_quat(_flat(flat)).reshape(dq.shape[:-1] + (7,))
        return RigidTransform._raw(_matrices(p))

    @staticmethod
    def identity(num=None, *, shape=None):
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` and `shape` can be specified.")
        try:
            s = _shape_arg(num, shape)
        except ValueError:
            raise ValueError("`shape` must be an int or a tuple of ints or None.") from None
        return RigidTransform._raw(np.tile(np.eye(4), (() if s is None else s) + (1, 1)))

    @staticmethod
    def concatenate(transforms):
        if isinstance(transforms, RigidTransform):
            return RigidTransform._raw(transforms.as_matrix())
        transforms = list(transforms)
        if not all(isinstance(x, RigidTransform) for x in transforms):
            raise TypeError("input must contain RigidTransform objects only")
        m = np.concatenate([x._matrix.reshape((-1, 4, 4)) if x.single else x._matrix for x in transforms])
        return RigidTransform._raw(m)

    # ------------------------------------------------------------ representations

    def as_matrix(self):
        return self._matrix.copy()

    def as_components(self):
        return self.translation, self.rotation

    def as_exp_coords(self):
        p = _poses(self._matrix)
        return _rk.rt_as_exp_coords(_flat(p)).reshape(p.shape[:-1] + (6,))

    def as_dual_quat(self, *, scalar_first=False):
        p = _poses(self._matrix)
        # scipy's sign: the real part as its quaternion from the matrix.
        d = _rk.rt_as_dual_quat(_flat(p)).reshape(p.shape[:-1] + (8,))
        if scalar_first:
            d = np.concatenate([np.roll(d[..., :4], 1, axis=-1), np.roll(d[..., 4:], 1, axis=-1)], axis=-1)
        return d

    @property
    def rotation(self):
        return Rotation.from_matrix(self._matrix[..., :3, :3])

    @property
    def translation(self):
        return self._matrix[..., :3, 3].copy()

    # ------------------------------------------------------------ operations

    def apply(self, vector, inverse=False):
        v = _f64(vector)
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected vector to have shape (..., 3), got {v.shape}.")
        p = _poses(self._matrix)
        if not _broadcastable(p.shape[:-1], v.shape[:-1]):
            raise ValueError("operands could not be broadcast together")
        shape, fp, fv = _pair(p, v)
        return _rk.rt_apply(fp, fv, bool(inverse)).reshape(shape + (3,))

    def __mul__(self, other):
        if not isinstance(other, RigidTransform):
            return NotImplemented
        a, b = self._matrix, other._matrix
        if not _broadcastable(a.shape[:-2], b.shape[:-2]):
            raise ValueError(
                f"Cannot broadcast {a.shape[:-2]} transforms in first to {b.shape[:-2]} "
                "transforms in second object."
            )
        shape, fa, fb = _pair(_poses(a), _poses(b))
        p = _rk.rt_multiply(fa, fb).reshape(shape + (7,))
        return RigidTransform._raw(_matrices(p))

    def __pow__(self, n):
        if isinstance(n, np.ndarray) or (hasattr(n, "__array__") and not np.isscalar(n)):
            n = np.asarray(n)
            if n.shape == (1,):
                n = n[0]
            elif n.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
        n = float(n)
        if not np.isfinite(n):
            raise ValueError(f"exponent must be finite, got {n}")
        if n == 0:
            return RigidTransform._raw(np.tile(np.eye(4), self._matrix.shape[:-2] + (1, 1)))
        if n == 1:
            return RigidTransform._raw(self._matrix.copy())
        if n == -1:
            return self.inv()
        return RigidTransform.from_exp_coords(self.as_exp_coords() * n)

    def inv(self):
        p = _poses(self._matrix)
        return RigidTransform._raw(_matrices(_rk.rt_inverse(_flat(p)).reshape(p.shape)))

    def mean(self, weights=None, axis=None):
        m = self._matrix
        nd = m.ndim - 2
        if nd == 0:
            m = m[None]
            nd = 1
        if m.shape[0] == 0:
            raise ValueError("Mean of an empty rotation set is undefined.")
        all_axes = tuple(range(nd))
        if axis is None:
            axis = all_axes
        elif isinstance(axis, (int, np.integer)):
            axis = (int(axis),)
        if not isinstance(axis, tuple):
            raise ValueError("`axis` must be None, int, or tuple of ints.")
        if axis != () and (min(axis) < -nd or max(axis) > nd - 1):
            raise ValueError(f"axis {axis} is out of bounds for transform with shape {m.shape[:-2]}.")
        axis = tuple(sorted({a % nd for a in axis}))
        w = None
        if weights is not None:
            w = np.asarray(weights, dtype=np.float64)
            if np.any(w < 0):
                raise ValueError("`weights` must be non-negative.")
            if w.shape != m.shape[:-2]:
                raise ValueError(
                    f"Expected `weights` to match transform shape, got shape {w.shape} for "
                    f"{m.shape[:-2]} transformations."
                )
        r = Rotation._raw(np.ascontiguousarray(_poses(m)[..., :4])).mean(weights=w, axis=axis)
        t = m[..., :3, 3]
        if w is None:
            t_mean = np.mean(t, axis=axis)
        else:
            t_mean = np.sum(t * w[..., None], axis=axis) / np.sum(w[..., None], axis=axis)
        out = np.zeros(t_mean.shape[:-1] + (4, 4))
        out[..., :3, :3] = r.as_matrix()
        out[..., :3, 3] = t_mean
        out[..., 3, 3] = 1.0
        return RigidTransform._raw(out)

    # ------------------------------------------------------------ container

    @property
    def single(self):
        return self._matrix.ndim == 2

    @property
    def shape(self):
        return self._matrix.shape[:-2]

    def __len__(self):
        if self.single:
            raise TypeError("Single transform has no len")
        return self._matrix.shape[0]

    def __getitem__(self, indexer):
        if self.single:
            raise TypeError("Single transform is not subscriptable.")
        if isinstance(indexer, np.ndarray) and indexer.dtype.kind in "iu":
            if self._matrix.shape[0] == 0:
                raise IndexError("cannot take from an empty array")
            return RigidTransform._raw(np.take(self._matrix, indexer, axis=0))
        if isinstance(indexer, np.ndarray) and indexer.dtype == bool:
            return RigidTransform._raw(self._matrix[indexer].copy())
        return RigidTransform._raw(np.ascontiguousarray(self._matrix[indexer, ...]))

    def __setitem__(self, indexer, value):
        if self.single:
            raise TypeError("Single transform is not subscriptable.")
        if not isinstance(value, RigidTransform):
            raise TypeError("value must be a RigidTransform object")
        m = self._matrix.copy()
        if indexer is Ellipsis or (isinstance(indexer, np.ndarray) and indexer.dtype == bool):
            m[indexer] = value._matrix
        else:
            m[indexer, ...] = value._matrix
        self._matrix = m

    def __iter__(self):
        if self.single:
            raise TypeError("Single transform is not iterable.")
        for i in range(self._matrix.shape[0]):
            yield RigidTransform._raw(self._matrix[i].copy())

    def __bool__(self):
        return True
