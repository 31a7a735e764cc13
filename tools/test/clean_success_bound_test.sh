#!/usr/bin/env bash
# tools/clean_success_bound.py's search, with Debian's python3 and numpy
# (run from the workspace root, as bazel runs tests).
set -euo pipefail
exec /usr/bin/python3 tools/test/clean_success_bound_test.py
