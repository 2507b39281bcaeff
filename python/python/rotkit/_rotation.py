"""rotkit.Rotation: scipy.spatial.transform.Rotation's interface over rotkit's Rust library.

The rotation is stored as an (..., 4) float64 array of unit quaternions, scalar last, as scipy
stores it; a single rotation has shape (4,). Shapes, broadcasting and scipy's argument checks
are done here with numpy; every number is computed by rotkit (`rotkit._rotkit`) over the flat
buffer, with no Python loop, the GIL released for long batches.
"""

from __future__ import annotations

import re
import warnings

import numpy as np

from . import _rotkit as _rk

__all__ = ["Rotation", "Slerp"]

_F64 = np.float64
# scipy's threshold for its gimbal-lock warning: the middle angle within 1e-7 rad of its
# singular value (rotkit reports the distance; the angles themselves are exact either way).
_LOCK_WARN = 1e-7


def _f64(x):
    """x as a C-contiguous float64 array (float32 and integers converted, as scipy does)."""
    a = np.asarray(x)
    if a.dtype != _F64 or not a.flags.c_contiguous:
        if a.dtype.kind == "c":
            raise TypeError(f"complex input is not a rotation: got dtype {a.dtype}")
        a = np.asarray(a, dtype=_F64, order="C")
    return a


def _flat(a):
    """The numbers of `a` as a 1-d C-contiguous array (a view where it can be)."""
    if a.ndim == 1 and a.flags.c_contiguous:
        return a
    return np.ascontiguousarray(a).reshape(-1)


def _broadcastable(s1, s2):
    try:
        np.broadcast_shapes(s1, s2)
    except ValueError:
        return False
    return True


def _pair(p, q):
    """Two (..., k) batches broadcast against each other, flat and contiguous."""
    shape = np.broadcast_shapes(p.shape[:-1], q.shape[:-1])
    if p.shape[:-1] != shape:
        p = np.ascontiguousarray(np.broadcast_to(p, shape + p.shape[-1:]))
    if q.shape[:-1] != shape:
        q = np.ascontiguousarray(np.broadcast_to(q, shape + q.shape[-1:]))
    return shape, _flat(p), _flat(q)


def _check_seq(seq, three):
    if not isinstance(seq, str):
        raise TypeError(f"`seq` must be a string, got {type(seq).__name__}")
    n = len(seq)
    if three and n != 3:
        raise ValueError(f"Expected 3 axes, got {seq}.")
    if n < 1 or n > 3:
        raise ValueError(
            "Expected axis specification to be a non-empty "
            f"string of up to 3 characters, got {seq}"
        )
    if not (re.match(r"^[XYZ]{1,3}$", seq) or re.match(r"^[xyz]{1,3}$", seq)):
        raise ValueError(
            "Expected axes from `seq` to be from ['x', 'y', 'z'] or ['X', 'Y', 'Z'], "
            f"got {seq}"
        )
    if any(seq[i] == seq[i + 1] for i in range(n - 1)):
        raise ValueError(f"Expected consecutive axes to be different, got {seq}")


def _order(order):
    if order in ("e", "extrinsic"):
        return False
    if order in ("i", "intrinsic"):
        return True
    raise ValueError(
        "order should be 'e'/'extrinsic' for extrinsic sequences or 'i'/'intrinsic'"
        f" for intrinsic sequences, got {order}"
    )


# The three-axis sequences already checked (a dozen at most).
_SEQ3 = set()


def _warn_lock(dist, suppress):
    if not suppress and dist.size and np.any(dist <= _LOCK_WARN):
        # scipy's warning and threshold; the text says what rotkit does instead of scipy's
        # "setting third angle to zero".
        warnings.warn(
            "Gimbal lock detected: a middle angle is within 1e-7 rad of its singular value, "
            "where only the sum (or difference) of the outer angles is well conditioned; "
            "rotkit returns exact angles (the third angle 0 only exactly at the lock).",
            stacklevel=3,
        )


def _orthogonal_axes(ax, k, signed=False):
    """Unit axes, consecutive ones orthogonal to within scipy's 1e-7 (else its error), then
    made orthogonal to rounding (rotkit's extraction needs that): the first and third lose
    their component along the middle one. Exact axes are unchanged."""
    ax = ax / np.linalg.norm(ax, axis=-1, keepdims=True)
    if k < 2:
        return ax
    dots = [np.sum(ax[..., i, :] * ax[..., i + 1, :], axis=-1) for i in range(k - 1)]
    bad = [(d >= 1e-7) if signed else (np.abs(d) > 1e-7) for d in dots]
    if any(np.any(b) for b in bad):
        raise ValueError("Consecutive axes must be orthogonal.")
    ax = ax.copy()
    for i, d in ((0, dots[0]), (2, dots[1] if k > 2 else None)):
        if d is None or not np.any(d):
            continue
        v = ax[..., i, :] - d[..., None] * ax[..., 1, :]
        ax[..., i, :] = v / np.linalg.norm(v, axis=-1, keepdims=True)
    return ax


def _shape_arg(num, shape):
    if num is not None and shape is not None:
        raise ValueError("Only one of `num` or `shape` can be specified.")
    if shape is None:
        return None if num is None else (int(num),)
    if isinstance(shape, (int, np.integer)):
        return (int(shape),)
    if isinstance(shape, tuple) and all(isinstance(s, (int, np.integer)) for s in shape):
        return tuple(int(s) for s in shape)
    raise ValueError("`shape` must be an int or a tuple of ints.")


class Rotation:
    """A rotation or an N-d batch of rotations, with scipy's `Rotation` interface.

    >>> import rotkit
    >>> r = rotkit.Rotation.from_euler("z", 90, degrees=True)
    >>> r.apply([1.0, 0.0, 0.0]).round(15)
    array([0., 1., 0.])
    """

    __slots__ = ("_quat", "_single")

    def __init__(self, quat, normalize=True, copy=True, scalar_first=False):
        q = _f64(quat)
        if q.ndim == 0 or q.shape[-1] != 4:
            raise ValueError(f"Expected `quat` to have shape (..., 4), got {q.shape}.")
        if normalize:
            q = _rk.from_quat(_flat(q), bool(scalar_first)).reshape(q.shape)
        else:
            if scalar_first:
                q = q[..., [1, 2, 3, 0]]
            elif copy:
                q = q.copy()
            q = np.ascontiguousarray(q)
            # Taken as given, so it must be a unit quaternion (to rotkit's default tolerance):
            # rotkit's operations on stored rotations rely on it (finite in, finite out).
            n2 = np.einsum("...i,...i", q, q)
            bad = ~(np.abs(n2 - 1.0) <= 1e-6)
            if np.any(bad):
                k = int(np.argmax(bad.reshape(-1)))
                raise ValueError(
                    f"normalize=False needs unit quaternions: quaternion {k} has |q|^2 = "
                    f"{float(n2.reshape(-1)[k])!r} (accepted: within 1e-6 of 1)"
                )
        self._quat = q
        self._single = q.ndim == 1

    @classmethod
    def _raw(cls, q):
        r = cls.__new__(cls)
        r._quat = q
        r._single = q.ndim == 1
        return r

    def _out(self, flat, tail):
        return flat.reshape(self._quat.shape[:-1] + tail)

    # ------------------------------------------------------------ constructors

    @staticmethod
    def from_quat(quat, *, scalar_first=False):
        """Rotations from quaternions (..., 4), scalar last (or first with `scalar_first`),
        normalised by rotkit; ValueError for a zero or non-finite one.
        """
        return Rotation(quat, normalize=True, scalar_first=scalar_first)

    @staticmethod
    def from_matrix(matrix, *, assume_valid=False):
        """Rotations from matrices (..., 3, 3): the nearest rotation (rotkit's polar factor) of
        each, or the matrix as given with `assume_valid`; ValueError for a non-positive
        determinant or non-finite entries.
        """
        m = _f64(matrix)
        if m.ndim < 2 or m.shape[-2:] != (3, 3):
            raise ValueError(
                f"Expected `matrix` to have shape (3, 3) or (..., 3, 3), got {m.shape}"
            )
        try:
            q = _rk.from_matrix(_flat(m), bool(assume_valid))
        except ValueError as e:
            with np.errstate(invalid="ignore", over="ignore"):
                det = np.linalg.det(m.reshape(-1, 3, 3)) if m.size else np.empty(0)
            bad = np.nonzero(np.isfinite(det) & (det <= 0))[0]
            if bad.size:
                k = int(bad[0])
                raise ValueError(
                    "Non-positive determinant (left-handed or null coordinate frame) in "
                    f"rotation matrix {k}: {m.reshape(-1, 3, 3)[k]}. ({e})"
                ) from None
            raise
        return Rotation._raw(q.reshape(m.shape[:-2] + (4,)))

    @staticmethod
    def from_rotvec(rotvec, degrees=False):
        """Rotations from rotation vectors (..., 3), in radians or `degrees` (reduced exactly:
        90 and 180 give exact components).
        """
        v = _f64(rotvec)
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected `rot_vec` to have shape (..., 3), got {v.shape}")
        q = _rk.from_rotvec(_flat(v), bool(degrees))
        return Rotation._raw(q.reshape(v.shape[:-1] + (4,)))

    @staticmethod
    def from_mrp(mrp):
        """Rotations from modified Rodrigues parameters (..., 3)."""
        v = _f64(mrp)
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected `mrp` to have shape (..., 3), got {v.shape}")
        return Rotation._raw(_rk.from_mrp(_flat(v)).reshape(v.shape[:-1] + (4,)))

    @staticmethod
    def from_euler(seq, angles, degrees=False):
        """Rotations from Euler angles about 1 to 3 axes: `seq` upper case intrinsic, lower case
        extrinsic (as scipy), angles (..., len(seq)) in radians or `degrees` (reduced
        exactly).
        """
        _check_seq(seq, False)
        a = _f64(angles)
        n = len(seq)
        if a.ndim == 0:
            a = a.reshape(1)
        if a.shape[-1] != n:
            raise ValueError(
                "Expected last dimension of `angles` to match number of sequence axes "
                f"specified, got {a.shape[-1]}."
            )
        q = _rk.from_euler(seq, _flat(np.ascontiguousarray(a)), bool(degrees))
        return Rotation._raw(q.reshape(a.shape[:-1] + (4,)))

    @staticmethod
    def from_davenport(axes, order, angles, degrees=False):
        """Rotations from Davenport angles about 1 to 3 axes (consecutive ones orthogonal to
        within 1e-7), `order` 'e'/'extrinsic' or 'i'/'intrinsic'.
        """
        intrinsic = _order(order)
        ax = _f64(axes)
        if ax.shape[-1:] != (3,):
            raise ValueError("Axes must be vectors of length 3.")
        ax = np.atleast_2d(ax)
        k = ax.shape[-2]
        if k < 1 or k > 3:
            raise ValueError(f"Expected up to 3 axes, got {k}")
        ax = _orthogonal_axes(ax, k)
        a = _f64(angles)
        if degrees:
            a = np.deg2rad(a)
        a = np.atleast_1d(a)
        if not _broadcastable(ax.shape[:-1], a.shape) or a.shape[-1] != k:
            raise ValueError(
                f"Expected `angles` to match number of axes, got {a.shape} angles "
                f"and {ax.shape} axes."
            )
        pad = np.zeros(ax.shape[:-2] + (3, 3))
        pad[..., :k, :] = ax
        if ax.ndim == 2:
            shape = a.shape[:-1]
            fa, fx = _flat(np.ascontiguousarray(a)), _flat(pad)
        else:
            shape = np.broadcast_shapes(ax.shape[:-2], a.shape[:-1])
            fa = _flat(np.ascontiguousarray(np.broadcast_to(a, shape + (k,))))
            fx = _flat(np.ascontiguousarray(np.broadcast_to(pad, shape + (3, 3))))
        q = _rk.from_davenport(fx, k, intrinsic, fa)
        return Rotation._raw(q.reshape(shape + (4,)))

    @staticmethod
    def identity(num=None, *, shape=None):
        """The identity (a single one, `num` of them, or a batch of `shape`)."""
        s = _shape_arg(num, shape)
        q = np.zeros((() if s is None else s) + (4,))
        q[..., 3] = 1.0
        return Rotation._raw(q)

    @staticmethod
    def random(num=None, rng=None, *, shape=None, random_state=None):
        """Uniformly random rotations (scipy's sampling: normal 4-vectors normalised), from
        `rng` (a seed or a numpy Generator).
        """
        s = _shape_arg(num, shape)
        if rng is None and random_state is not None:
            rng = random_state
        if not isinstance(rng, (np.random.Generator, np.random.RandomState)):
            rng = np.random.default_rng(rng)
        sample = rng.normal(size=(() if s is None else s) + (4,))
        return Rotation(sample, normalize=True, copy=False)

    @staticmethod
    def concatenate(rotations):
        """One batch of the given rotations, in order."""
        if isinstance(rotations, Rotation):
            return Rotation(rotations.as_quat(), normalize=False, copy=True)
        rotations = list(rotations)
        if not all(isinstance(x, Rotation) for x in rotations):
            raise TypeError("input must contain Rotation objects only")
        q = np.concatenate([np.atleast_2d(x._quat) for x in rotations])
        return Rotation._raw(np.ascontiguousarray(q))

    @classmethod
    def create_group(cls, group, axis="Z"):
        """The finite rotation group `group`: 'I' (60), 'O' (24), 'T' (12), 'Cn' or 'Dn' about
        `axis`.
        """
        from ._groups import create_group

        return create_group(cls, group, axis=axis)

    @staticmethod
    def align_vectors(a, b, weights=None, return_sensitivity=False):
        """The rotation that best maps vectors `b` onto `a` (Wahba's problem, rotkit's SVD and
        Newton refinement): (rotation, rssd) or, with `return_sensitivity`, also the
        sensitivity matrix. An infinite weight aligns its pair exactly.
        """
        a0, b0 = _f64(a), _f64(b)
        a2, b2 = np.atleast_2d(a0), np.atleast_2d(b0)
        if a2.ndim > 2 or b2.ndim > 2:
            raise ValueError(
                "Expected inputs `a` and `b` to have shape (3,) or (N, 3), got "
                f"{a0.shape} and {b0.shape} respectively."
            )
        if a2.ndim != 2 or a2.shape[-1] != 3:
            raise ValueError(f"Expected input `a` to have shape (3,) or (N, 3), got {a0.shape}")
        if b2.ndim != 2 or b2.shape[-1] != 3:
            raise ValueError(f"Expected input `b` to have shape (3,) or (N, 3), got {b0.shape}")
        if a2.shape != b2.shape:
            raise ValueError(
                "Expected inputs `a` and `b` to have same shapes"
                f", got {a0.shape} and {b0.shape} respectively."
            )
        n = a2.shape[0]
        w = None
        if weights is not None:
            w = np.ascontiguousarray(weights, dtype=_F64)
            if w.ndim != 1:
                raise ValueError(f"Expected `weights` to be 1 dimensional, got shape {w.shape}.")
            if n > 1 and w.shape[0] != n:
                raise ValueError(
                    "Expected `weights` to have number of values equal to number of input "
                    f"vectors, got {w.shape[0]} values and {n} vectors."
                )
            if np.any(w < 0):
                raise ValueError("`weights` may not contain negative values")
            if n == 1:
                w = w[:1]
            n_inf = int(np.sum(np.isinf(w)))
        else:
            n_inf = 0
        if n_inf > 1:
            raise ValueError("Only one infinite weight is allowed")
        if (n_inf == 1 or n == 1) and return_sensitivity:
            raise ValueError(
                "Cannot return sensitivity matrix with an infinite weight or one vector pair"
            )
        if n_inf == 1 or n == 1:
            k = int(np.argmax(np.isinf(w))) if n_inf else 0
            if not np.any(a2[k]) or not np.any(b2[k]):
                raise ValueError("Cannot align zero length primary vectors")
        q, rssd, sens = _rk.align_vectors(_flat(a2), _flat(b2), w)
        rot = Rotation._raw(q)
        if return_sensitivity:
            if sens is None:
                # rotkit: the rotation is not determined by the data (all pairs parallel):
                # the covariance is unbounded.
                sens = np.full((3, 3), np.inf)
            else:
                sens = sens.reshape(3, 3)
            return rot, rssd, sens
        return rot, rssd

    # ------------------------------------------------------------ representations

    def as_quat(self, canonical=False, *, scalar_first=False):
        """Quaternions (..., 4), scalar last (or first); `canonical`: w > 0 (or w = 0 and the
        first non-zero of x, y, z positive).
        """
        q = self._quat
        if canonical:
            q = self._out(_rk.canonical(_flat(q)), (4,))
        else:
            q = q.copy()
        if scalar_first:
            q = q[..., [3, 0, 1, 2]]
        return q

    def as_matrix(self):
        """Rotation matrices (..., 3, 3)."""
        return self._out(_rk.as_matrix(_flat(self._quat)), (3, 3))

    def as_rotvec(self, degrees=False):
        """Rotation vectors (..., 3), length in [0, pi] (or degrees)."""
        return self._out(_rk.as_rotvec(_flat(self._quat), bool(degrees)), (3,))

    def as_mrp(self):
        """Modified Rodrigues parameters (..., 3), length at most 1."""
        return self._out(_rk.as_mrp(_flat(self._quat)), (3,))

    def as_euler(self, seq, degrees=False, *, suppress_warnings=False):
        """Euler angles (..., 3) in a three-axis sequence, exact up to and at gimbal lock.

        Warns as scipy does when a middle angle is within 1e-7 rad of the lock; the angles stay
        exact there (the third is set to 0 only exactly at the lock, the determined sum or
        difference then on the first).
        """
        if seq not in _SEQ3:
            _check_seq(seq, True)
            _SEQ3.add(seq)
        q = self._quat
        a, near = _rk.as_euler(seq, q if q.ndim == 1 else q.reshape(-1), bool(degrees))
        if near <= _LOCK_WARN and not suppress_warnings:
            _warn_lock(np.zeros(1), False)
        if q.ndim != 1:
            a = a.reshape(q.shape[:-1] + (3,))
        return a

    def as_davenport(self, axes, order, degrees=False, *, suppress_warnings=False):
        """Davenport angles (..., 3) about three axes (consecutive ones orthogonal), warning
        near gimbal lock as `as_euler`.
        """
        intrinsic = _order(order)
        ax = _f64(axes)
        if ax.ndim < 2 or ax.shape[-2] != 3:
            raise ValueError(f"Expected 3 axes, got {ax.shape}.")
        if ax.shape[-1] != 3:
            raise ValueError("Axes must be vectors of length 3.")
        q = self._quat
        if not _broadcastable(ax.shape[:-2], q.shape[:-1]):
            raise ValueError(
                f"Expected `axes` to match number of rotations, got {ax.shape} axes "
                f"and {q.shape} rotations."
            )
        ax = _orthogonal_axes(ax, 3, signed=True)
        if ax.ndim == 2:
            shape, fq, fx = q.shape[:-1], _flat(q), _flat(ax)
        else:
            shape = np.broadcast_shapes(ax.shape[:-2], q.shape[:-1])
            fq = _flat(np.ascontiguousarray(np.broadcast_to(q, shape + (4,))))
            fx = _flat(np.ascontiguousarray(np.broadcast_to(ax, shape + (3, 3))))
        r = _rk.as_davenport(fx, intrinsic, fq).reshape(shape + (4,))
        _warn_lock(r[..., 3], suppress_warnings)
        a = np.ascontiguousarray(r[..., :3])
        return np.rad2deg(a) if degrees else a

    # ------------------------------------------------------------ operations

    def apply(self, vectors, inverse=False):
        """The vectors (..., 3) rotated (by the inverse with `inverse`), broadcast against the
        rotations.
        """
        v = _f64(vectors)
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected input of shape (..., 3), got {v.shape}.")
        q = self._quat
        if q.ndim == 1:
            if v.ndim == 1:
                return _rk.apply(q, v, bool(inverse))
            return _rk.apply_one(q, _flat(v), bool(inverse)).reshape(v.shape)
        if not _broadcastable(q.shape[:-1], v.shape[:-1]):
            raise ValueError(f"Cannot broadcast {q.shape[:-1]} rotations to {v.shape[:-1]} vectors.")
        shape, fq, fv = _pair(q, v)
        return _rk.apply(fq, fv, bool(inverse)).reshape(shape + (3,))

    def __mul__(self, other):
        """The composition `self * other`: `other` applied first (broadcast)."""
        if not isinstance(other, Rotation):
            return NotImplemented
        p, q = self._quat, other._quat
        if p.ndim == 1 and q.ndim == 1:
            return Rotation._raw(_rk.multiply(p, q))
        if not _broadcastable(p.shape[:-1], q.shape[:-1]):
            raise ValueError(
                f"Cannot broadcast {p.shape[:-1]} rotations in first to {q.shape[:-1]} "
                "rotations in second object."
            )
        shape, fp, fq = _pair(p, q)
        return Rotation._raw(_rk.multiply(fp, fq).reshape(shape + (4,)))

    def __pow__(self, n, modulus=None):
        """The rotation about the same axis by `n` times the angle (in (-pi, pi])."""
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        if isinstance(n, np.ndarray) or hasattr(n, "__array__") and not np.isscalar(n):
            n = np.asarray(n)
            if n.shape == (1,):
                n = n[0]
            elif n.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
        n = float(n)
        q = self._quat
        if n == 0:
            return Rotation.identity(shape=q.shape[:-1]) if q.ndim > 1 else Rotation.identity()
        if n == 1:
            return Rotation._raw(q.copy())
        if n == -1:
            return self.inv()
        return Rotation._raw(self._out(_rk.power(_flat(q), n), (4,)))

    def inv(self):
        """The inverse rotations."""
        q = self._quat.copy()
        q[..., :3] *= -1.0
        return Rotation._raw(q)

    def magnitude(self):
        """Rotation angles in [0, pi]."""
        m = _rk.magnitude(_flat(self._quat))
        if self._quat.ndim == 1:
            return m[0]
        return m.reshape(self._quat.shape[:-1])

    def approx_equal(self, other, atol=None, degrees=False):
        """Whether each pair is within `atol` (radians, or degrees) of each other (default 1e-8
        rad).
        """
        if atol is None:
            if degrees:
                warnings.warn(
                    "atol must be set to use the degrees flag, defaulting to 1e-8 radians.",
                    stacklevel=2,
                )
            atol = 1e-8
        elif degrees:
            atol = np.deg2rad(atol)
        p, q = self._quat, other._quat
        if not _broadcastable(p.shape[:-1], q.shape[:-1]):
            raise ValueError(
                f"Expected broadcastable shapes in both rotations, got {p.shape[:-1]} "
                f"rotations in first and {q.shape[:-1]} rotations in second object."
            )
        shape, fp, fq = _pair(np.atleast_2d(p), np.atleast_2d(q))
        ang = _rk.angle_between(fp, fq).reshape(shape)
        if p.ndim == 1 and q.ndim == 1:
            return bool(ang[0] < atol)
        return ang < atol

    def mean(self, weights=None, axis=None):
        """The weighted chordal (L2) mean, scipy's, over `axis` (all by default); rotkit.extras
        has the geodesic mean and the median.
        """
        q = np.atleast_2d(self._quat)
        nd = q.ndim - 1
        if q.shape[0] == 0:
            raise ValueError("Mean of an empty rotation set is undefined.")
        all_axes = tuple(range(nd))
        if axis is None:
            axis = all_axes
        elif isinstance(axis, (int, np.integer)):
            axis = (int(axis),)
        if not isinstance(axis, tuple):
            raise ValueError("`axis` must be None, int, or tuple of ints.")
        if axis != () and (min(axis) < -nd or max(axis) > nd - 1):
            raise ValueError(
                f"axis {axis} is out of bounds for rotation with shape {q.shape[:-1]}."
            )
        axis = tuple(sorted({a % nd for a in axis}))
        w = None
        if weights is not None:
            w = np.asarray(weights, dtype=_F64)
            if np.any(w < 0):
                raise ValueError("`weights` must be non-negative.")
            if not _broadcastable(q.shape[:-1], w.shape):
                raise ValueError(
                    "Expected `weights` to be broadcastable to rotation shape, got shape "
                    f"{w.shape} for {q.shape[:-1]} rotations."
                )
            w = np.broadcast_to(w, q.shape[:-1])
        keep = tuple(i for i in all_axes if i not in axis)
        qm = np.moveaxis(q, keep + axis, all_axes)
        kshape = qm.shape[: len(keep)]
        qm = np.ascontiguousarray(qm.reshape(kshape + (-1, 4)))
        wm = None
        if w is not None:
            wm = np.ascontiguousarray(np.moveaxis(w, keep + axis, all_axes).reshape(kshape + (-1,)))
        groups = qm.reshape(-1, qm.shape[-2], 4)
        wg = None if wm is None else wm.reshape(-1, wm.shape[-1])
        res = np.empty((groups.shape[0], 4))
        for g in range(groups.shape[0]):  # one Rust call per output rotation
            res[g] = _rk.mean(_flat(groups[g]), None if wg is None else np.ascontiguousarray(wg[g]))
        return Rotation._raw(res.reshape(kshape + (4,)))

    def reduce(self, left=None, right=None, return_indices=False):
        """Each rotation composed with the elements of `left` and `right` (groups) that minimise
        its angle; with `return_indices`, also which.
        """
        if left is None and right is None:
            reduced, li, ri = Rotation._raw(self._quat.copy()), None, None
        else:
            p = np.atleast_2d(self._quat).reshape(-1, 4)
            lq = np.atleast_2d(left._quat).reshape(-1, 4) if left is not None else np.array([[0, 0, 0, 1.0]])
            rq = np.atleast_2d(right._quat).reshape(-1, 4) if right is not None else np.array([[0, 0, 0, 1.0]])
            # |w| of l p r for every l, r (rotkit products), the largest is the smallest angle.
            nl, nr, n = len(lq), len(rq), len(p)
            pr = _rk.multiply(
                _flat(np.ascontiguousarray(np.repeat(p, nr, axis=0))),
                _flat(np.ascontiguousarray(np.tile(rq, (n, 1)))),
            ).reshape(n, nr, 4)
            lpr = _rk.multiply(
                _flat(np.ascontiguousarray(np.broadcast_to(lq[None, :, None, :], (n, nl, nr, 4)))),
                _flat(np.ascontiguousarray(np.broadcast_to(pr[:, None, :, :], (n, nl, nr, 4)))),
            ).reshape(n, nl * nr, 4)
            best = np.argmax(np.abs(lpr[..., 3]), axis=1)
            li, ri = best // nr, best % nr
            out = np.ascontiguousarray(lpr[np.arange(n), best])
            if self._quat.ndim == 1:
                out = out[0]
            reduced = Rotation._raw(out)
            li = li if left is not None else None
            ri = ri if right is not None else None
        if return_indices:
            return reduced, li, ri
        return reduced

    # ------------------------------------------------------------ container

    def __getitem__(self, indexer):
        if self._quat.ndim == 1:
            raise TypeError("Single rotation is not subscriptable.")
        if isinstance(indexer, np.ndarray) and indexer.dtype.kind in "iu":
            if self._quat.shape[0] == 0:
                raise IndexError("cannot do a non-empty take from an empty axes.")
            return Rotation._raw(np.ascontiguousarray(np.take(self._quat, indexer, axis=0)))
        if isinstance(indexer, tuple):
            q = self._quat[indexer + (Ellipsis,)] if Ellipsis not in indexer else self._quat[indexer]
        else:
            q = self._quat[indexer, ...]
        return Rotation._raw(np.ascontiguousarray(q))

    def __setitem__(self, indexer, value):
        if self._quat.ndim == 1:
            raise TypeError("Single rotation is not subscriptable.")
        if not isinstance(value, Rotation):
            raise TypeError("value must be a Rotation object")
        q = self._quat.copy()
        q[indexer, ...] = value._quat
        self._quat = q

    def __len__(self):
        if self._quat.ndim == 1:
            raise TypeError("Single rotation has no len().")
        return self._quat.shape[0]

    def __iter__(self):
        if self._quat.ndim == 1:
            raise TypeError("Single rotation is not iterable.")
        for i in range(self._quat.shape[0]):
            yield Rotation._raw(self._quat[i].copy())

    def __bool__(self):
        return True

    @property
    def single(self):
        return self._quat.ndim == 1

    @property
    def shape(self):
        return self._quat.shape[:-1]

    def __getstate__(self):
        return (self._quat, self._single)

    def __setstate__(self, state):
        quat, single = state
        self._quat = np.array(quat, dtype=_F64, copy=True)
        if single and self._quat.ndim == 2 and self._quat.shape[0] == 1:
            self._quat = self._quat[0].copy()
        self._single = self._quat.ndim == 1

    def __copy__(self):
        return Rotation._raw(self._quat.copy())

    def __deepcopy__(self, memo):
        return Rotation._raw(self._quat.copy())

    def __repr__(self):
        m = f"{self.as_matrix()!r}".splitlines()
        m[1:] = [" " * 21 + line for line in m[1:]]
        return "Rotation.from_matrix(" + "\n".join(m) + ")"


class Slerp:
    """Spherical linear interpolation through timed keyframes (scipy's `Slerp`), by rotkit."""

    def __init__(self, times, rotations):
        if not isinstance(rotations, Rotation):
            raise TypeError("`rotations` must be a `Rotation` instance.")
        if rotations.single or len(rotations) <= 1:
            raise ValueError("`rotations` must be a sequence of at least 2 rotations.")
        q = rotations._quat
        if q.ndim > 2:
            raise ValueError("Rotations with more than 1 leading dimension are not supported.")
        t = np.ascontiguousarray(times, dtype=_F64)
        if t.ndim != 1:
            raise ValueError(
                f"Expected times to be specified in a 1 dimensional array, got {t.ndim} "
                "dimensions."
            )
        if t.shape[0] != len(rotations):
            raise ValueError(
                "Expected number of rotations to be equal to number of timestamps given, "
                f"got {len(rotations)} rotations and {t.shape[0]} timestamps."
            )
        if np.any(np.diff(t) <= 0):
            raise ValueError("Times must be in strictly increasing order.")
        self.times = t
        self.timedelta = np.diff(t)
        self.rotations = rotations[:-1]
        self._core = _rk.SlerpCore(t, _flat(q))

    def __call__(self, times):
        t = np.asarray(times, dtype=_F64)
        if t.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single = t.ndim == 0
        t = np.ascontiguousarray(t.reshape(-1))
        if t.size and (np.any(t < self.times[0]) or np.any(t > self.times[-1]) or np.any(np.isnan(t))):
            raise ValueError(
                f"Interpolation times must be within the range [{self.times[0]}, "
                f"{self.times[-1]}], both inclusive."
            )
        q = self._core.rotations(t).reshape(-1, 4)
        return Rotation._raw(q[0].copy() if single else q)
