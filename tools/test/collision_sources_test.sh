#!/usr/bin/env bash
# tools/collision_sources.py's onsets, with Debian's python3 (run from the
# workspace root, as bazel runs tests).
set -euo pipefail
exec /usr/bin/python3 tools/test/collision_sources_test.py
