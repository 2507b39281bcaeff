#!/usr/bin/env bash
# Builds and installs the rotkit Python package into python/.venv, then runs rotkit's pytest
# suite and scipy's own spatial.transform test files against rotkit's classes.
#   bash python/run-tests.sh            # from the repository root (or anywhere)
#   ROTKIT_PY_PROFILE=release bash python/run-tests.sh   # optimised build (for bench.py)
# Needs: Rust, Python >= 3.9 with pip and venv; fetches numpy, scipy 1.17, pytest and maturin
# from PyPI into the venv when they are missing.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
venv="$here/.venv"
py="${PYTHON:-python3}"
export CARGO_INCREMENTAL=0
if [ ! -x "$venv/bin/python" ]; then
    "$py" -m venv "$venv"
fi
vpy="$venv/bin/python"
if ! "$vpy" -c 'import numpy, scipy, pytest, maturin' 2>/dev/null; then
    "$vpy" -m pip install -q --disable-pip-version-check 'numpy>=1.25' 'scipy>=1.17,<1.18' pytest 'maturin>=1.5,<2'
fi
# The extension: debug-free dev build for the tests unless asked otherwise (a release build
# is for the benchmark). `maturin develop` installs it into the venv, editable.
profile="${ROTKIT_PY_PROFILE:-dev-fast}"
(cd "$here" && VIRTUAL_ENV="$venv" PATH="$venv/bin:$PATH" \
    "$venv/bin/maturin" develop -q --profile "$profile" 2>&1 | grep -v '^📦\|^🔗\|^🐍\|^🔨\|^💻\|^📖' || true)
"$vpy" -c 'import rotkit; rotkit.Rotation.identity()' \
    || { echo "rotkit failed to build or import" >&2; exit 1; }
# rotkit's own suite, then scipy's test files (copied from the installed scipy, unmodified)
# run against rotkit's classes by scipy_harness/.
"$vpy" -m pytest -q -p no:cacheprovider "$here/tests" "$@"
"$vpy" "$here/scipy_harness/run.py" -- "$@"
