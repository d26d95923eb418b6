#!/usr/bin/env bash
# Set up (first time) and run the test suite. Extra arguments go to pytest.
# The tests run on LUMBARFDK_TEST_WORKERS pytest-xdist workers (default 2; 0 = one process),
# each test group (a module, see tests/conftest.py) on one worker.
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/setup.sh
workers=${LUMBARFDK_TEST_WORKERS:-2}
xdist=()
if [ "$workers" != 0 ]; then
  xdist=(-n "$workers" --dist loadgroup --no-loadscope-reorder)
fi
.venv/bin/python -m pytest -q ${xdist[@]+"${xdist[@]}"} "$@"
