#!/usr/bin/env bash
# Coverage-guided fuzzing of every parser a user feeds files to, with
# Debian's clang 14 libFuzzer under ASan + UBSan (bazel --config=fuzz):
#   tools/libfuzz.sh [SECONDS_PER_TARGET=60] [OUT=results/libfuzz]
# Seeds: the shipped specs, sweeps, maps, scenarios and models, plus a
# checkpoint and an episodes.csv made here. Each target's new inputs go to
# OUT/corpus/<target>/, crashes to OUT/crashes/ (the script then fails);
# OUT/summary.txt has one line per target: runs, coverage, crashes.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
out=${2:-results/libfuzz}
mkdir -p "$out/crashes" "$out/seeds/maps" "$out/seeds/ckpt" "$out/seeds/csv"
out=$(cd "$out" && pwd)

# The corpus makers in the default (optimised gcc) build, then the targets.
bazel build //learning:train //experiments:run
opt=$(bazel info -c opt bazel-bin 2> /dev/null)
bazel build --config=fuzz //tests/fuzz:all
fuzz=bazel-out/k8-optfuzz/bin/tests/fuzz

seeds="$out/seeds"
"$opt/learning/train" --spec=tests/fuzz/testdata/tiny_train.textproto \
  --out="$seeds/train" > /dev/null 2>&1
"$opt/experiments/run" --spec=tests/testdata/kill_resume.textproto \
  --out="$seeds/run" --episodes=2 --threads=1 > /dev/null 2>&1
for m in data/arena_eval/maps/*/; do
  cp "$m/map.yaml" "$seeds/maps/$(basename "$m").yaml"
  cp "$m"/*.png "$seeds/maps/"
done
printf 'P5\n4 3\n255\n\xff\x00\xff\x00\xff\xff\x00\x00\xff\xff\xff\xff' > "$seeds/maps/tiny.pgm"
cp "$seeds"/train/checkpoints/*.ckpt "$seeds/ckpt/"
cp "$seeds/run/episodes.csv" "$seeds/run/episodes.partial.csv" "$seeds/csv/"

: > "$out/summary.txt"
failed=0
run() {
  local target=$1; shift
  local corpus="$out/corpus/$target"
  mkdir -p "$corpus"
  echo "== $target: $seconds s"
  # The first folder receives the new inputs; the seed folders are only read.
  if "$fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix="$out/crashes/$target-" "$corpus" "$@" > "$out/$target.log" 2>&1; then
    status="0 crashes"
  else
    status="CRASH (see $out/crashes, $out/$target.log)"
    failed=1
  fi
  local runs cov
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/$target.log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$out/$target.log" | tail -1 | grep -o '[0-9]*' || echo "?")
  echo "$target: $runs runs in $seconds s, coverage $cov edges, $status" | tee -a "$out/summary.txt"
}
run spec_text_fuzz experiments/specs experiments/sweeps tests/fuzz/testdata
run ros_map_fuzz "$seeds/maps"
run arena_scenario_fuzz data/arena_eval/scenarios data/stress/scenarios
run policy_fuzz learning/models
run checkpoint_fuzz "$seeds/ckpt"
run episodes_csv_fuzz "$seeds/csv"
exit $failed
