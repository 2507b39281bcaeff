"""Runs scipy's own spatial.transform test files against rotkit's classes.

`run.py` copies the files, unmodified, from the installed scipy next to this conftest (as
conftest.py) in a temporary directory. Loaded before the test modules are imported, it puts
rotkit's classes in their place in `scipy.spatial.transform`, so the tests' own
`from scipy.spatial.transform import Rotation, Slerp, ...` get rotkit's. scipy's conftest is
loaded as a plugin for its `xp` fixture and markers; without SCIPY_ARRAY_API it yields numpy
only. The failures that remain are listed in known_failures.py, each with its reason, and
marked as expected failures (strict: a test that starts passing is reported).
"""

import os
import sys

import pytest
import scipy.spatial.transform as sst

import rotkit

sys.path.insert(0, os.path.dirname(__file__))
from known_failures import KNOWN  # noqa: E402

from scipy._lib import _array_api as _aa  # noqa: E402

_PAIRS = [("Rotation", rotkit.Rotation), ("Slerp", rotkit.Slerp),
          ("RotationSpline", rotkit.RotationSpline), ("RigidTransform", rotkit.RigidTransform)]
for _name, _new in _PAIRS:
    _old = getattr(sst, _name)
    # scipy's tests read the array-API capabilities of the methods they test (for their
    # skip marks) from a table keyed by function: give rotkit's methods scipy's entries.
    for _attr in dir(_old):
        _f = getattr(_old, _attr, None)
        _g = getattr(_new, _attr, None)
        try:
            if _f in _aa.xp_capabilities_table and _g is not None:
                _aa.xp_capabilities_table[_g] = _aa.xp_capabilities_table[_f]
        except TypeError:
            pass
    setattr(sst, _name, _new)

pytest_plugins = ["scipy.conftest"]


def pytest_collection_modifyitems(config, items):
    # The test modules must hold rotkit's classes, not scipy's.
    for item in items:
        mod = getattr(item, "module", None)
        for name, cls in _PAIRS:
            if mod is not None and hasattr(mod, name) and getattr(mod, name) is not cls:
                raise RuntimeError(f"{mod.__name__}.{name} is not rotkit's")
    for item in items:
        name = item.nodeid.split("::", 1)[-1]
        file = os.path.basename(item.nodeid.split("::", 1)[0])
        reason = KNOWN.get((file, name)) or KNOWN.get((file, name.split("[", 1)[0]))
        if reason is not None:
            item.add_marker(pytest.mark.xfail(reason=reason, strict=True))
