#!/usr/bin/env bash
# bazel run //experiments:plot -- --run=DIR : the plots of a run (plot.py),
# with Debian's python3 and python3-matplotlib (tools/setup.sh installs it).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
script="${here}/plot.py"
[[ -f "$script" ]] || script="$0.runfiles/aio_nav/experiments/plot.py"
exec /usr/bin/python3 "$script" "$@"
