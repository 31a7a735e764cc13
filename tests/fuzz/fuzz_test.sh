#!/usr/bin/env bash
# Runs every fuzz target for FUZZ_SECONDS (default 3) from a corpus of the
# shipped files (specs, sweeps, maps, scenarios, models) plus a checkpoint
# and an episodes.csv made here; any crash fails the test and leaves the
# input in the test's undeclared outputs.
#   bazel test //tests/fuzz:fuzz_test --test_env=FUZZ_SECONDS=600   # the release run
set -euo pipefail
bin=tests/fuzz
seconds=${FUZZ_SECONDS:-3}
work="$TEST_TMPDIR"
crash="${TEST_UNDECLARED_OUTPUTS_DIR:-$work}"
learning/train --spec=tests/fuzz/testdata/tiny_train.textproto --out="$work/train" > /dev/null 2>&1
experiments/run --spec=tests/testdata/kill_resume.textproto --out="$work/run" --episodes=2 --threads=1 > /dev/null 2>&1
mkdir -p "$work/maps" "$work/ckpt" "$work/csv"
for m in data/arena_eval/maps/*/; do
  name=$(basename "$m")
  cp "$m/map.yaml" "$work/maps/$name.yaml"
  cp "$m"/*.png "$work/maps/"
done
printf 'P5\n4 3\n255\n\xff\x00\xff\x00\xff\xff\x00\x00\xff\xff\xff\xff' > "$work/maps/tiny.pgm"
cp "$work"/train/checkpoints/*.ckpt "$work/ckpt/"
cp "$work/run/episodes.csv" "$work/run/episodes.partial.csv" "$work/csv/"
run() {
  local target=$1; shift
  "$bin/$target" --seconds="$seconds" --seed=1 --crash_dir="$crash" "$@"
}
run spec_text_fuzz experiments/specs experiments/sweeps tests/fuzz/testdata
run ros_map_fuzz "$work/maps"
run arena_scenario_fuzz data/arena_eval/scenarios
run policy_fuzz learning/models
run checkpoint_fuzz "$work/ckpt"
run episodes_csv_fuzz "$work/csv"
