#!/usr/bin/env bash
# Builds and installs the rotkit Python package into python/.venv, then runs rotkit's pytest
# suite (python/tests) and scipy's own spatial.transform test files against rotkit's classes
# (python/scipy_harness). Exit status non-zero if either fails.
#   bash python/run-tests.sh                               # from anywhere
#   ROTKIT_PY_PROFILE=release bash python/run-tests.sh     # optimised build (for bench.py)
# Needs Rust and Python >= 3.9 with pip and venv; numpy, scipy 1.17, pytest and maturin come
# from PyPI into the venv when missing. Extra arguments go to both pytest runs.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
venv="$here/.venv"
py="${PYTHON:-python3}"
export CARGO_INCREMENTAL=0
if [ ! -x "$venv/bin/python" ]; then
    "$py" -m venv "$venv" || { echo "run-tests: cannot create a venv with $py" >&2; exit 1; }
fi
vpy="$venv/bin/python"
if ! "$vpy" -c 'import numpy, scipy, pytest, maturin' 2>/dev/null; then
    "$vpy" -m pip install -q --disable-pip-version-check \
        'numpy>=1.25' 'scipy>=1.17,<1.18' pytest 'maturin>=1.5,<2' \
        || { echo "run-tests: pip install failed" >&2; exit 1; }
fi
# The extension, built by maturin into the venv (editable): a quick optimised build without
# debug info for the tests (profile dev-fast in python/Cargo.toml), release for benchmarks.
profile="${ROTKIT_PY_PROFILE:-dev-fast}"
(cd "$here" && VIRTUAL_ENV="$venv" PATH="$venv/bin:$PATH" \
    "$venv/bin/maturin" develop -q --profile "$profile") \
    || { echo "run-tests: the build failed" >&2; exit 1; }
"$vpy" -c 'import rotkit; rotkit.Rotation.identity()' \
    || { echo "run-tests: rotkit does not import" >&2; exit 1; }
status=0
echo "== rotkit's Python tests"
"$vpy" -m pytest -q -p no:cacheprovider "$here/tests" "$@" || status=1
echo "== scipy's spatial.transform tests against rotkit"
"$vpy" "$here/scipy_harness/run.py" -- "$@" || status=1
exit "$status"
