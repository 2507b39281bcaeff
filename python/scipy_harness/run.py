"""Copies scipy's spatial.transform test files (unmodified) into a temporary directory beside
the harness conftest and runs pytest there: `python run.py [FILE ...] [-- PYTEST ARGS]`."""

import os
import shutil
import sys
import tempfile

import pytest
import scipy.spatial.transform.tests as scipy_tests

FILES = [
    "test_rotation.py",
    "test_rotation_spline.py",
    "test_rotation_groups.py",
    "test_rigid_transform.py",
]


def main(argv):
    files, extra = argv, []
    if "--" in argv:
        k = argv.index("--")
        files, extra = argv[:k], argv[k + 1:]
    files = files or FILES
    src = os.path.dirname(scipy_tests.__file__)
    here = os.path.dirname(os.path.abspath(__file__))
    with tempfile.TemporaryDirectory(prefix="rotkit-scipy-tests-") as d:
        shutil.copy(os.path.join(here, "conftest.py"), d)
        shutil.copy(os.path.join(here, "known_failures.py"), d)
        for f in files:
            shutil.copy(os.path.join(src, f), d)
        return pytest.main(["-q", "-p", "no:cacheprovider", "--rootdir", d, *extra, d])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
