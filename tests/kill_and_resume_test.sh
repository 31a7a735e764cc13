#!/usr/bin/env bash
# Kill-and-resume: an evaluation, a sweep and a training run killed with
# SIGKILL at several points (seeded delays) and resumed give the identical
# episodes.csv, sweep.csv and metrics.csv / eval.csv as an uninterrupted
# run, timing columns aside -- the evaluation also when the kill lands
# mid-row (emulated by cutting the partial log at a random byte).
set -euo pipefail
run="$1"; sweep="$2"; spec="$3"; sweep_spec="$4"; train="$5"; train_spec="$6"
work="$TEST_TMPDIR"
RANDOM=2026  # the delays and cut points are the same every run

# Columns measured in wall-clock time differ between any two runs (the
# planners' milliseconds; training's wall, rollout, update, act, env and
# planner CPU seconds and its steps per second).
without_timing() {
  /usr/bin/python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
wall = {"wall_s", "steps_per_s", "rollout_s", "update_s", "act_s", "env_s",
        "planner_cpu_s"}
keep = [i for i, c in enumerate(rows[0]) if "_ms" not in c and c not in wall]
for r in sorted(rows[1:]):
    print(",".join(r[i] for i in keep))
PY
}

# Runs "$@" in the background and SIGKILLs it after $1 seconds (if still
# running); returns once it is gone.
kill_after() {
  local delay=$1; shift
  "$@" > /dev/null 2>&1 &
  local pid=$!
  sleep "$delay"
  kill -KILL "$pid" 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
}

"$run" --spec="$spec" --out="$work/whole" --threads=2 > /dev/null 2>&1
rows=$(($(wc -l < "$work/whole/episodes.csv") - 1))
echo "uninterrupted: $rows episodes"

for attempt in 1 2 3; do
  out="$work/killed_$attempt"
  # Kill it three times at random points, cut the log mid-row once, resume.
  for k in 1 2 3; do
    delay=$(awk -v r=$RANDOM 'BEGIN { printf "%.2f", 0.3 + 2.5 * r / 32767 }')
    flag=""; [ -d "$out" ] && flag="--resume"
    kill_after "$delay" "$run" --spec="$spec" --out="$out" --threads=2 $flag
  done
  partial="$out/episodes.partial.csv"
  if [ -s "$partial" ]; then
    size=$(stat -c %s "$partial")
    cut=$((size - 1 - RANDOM % 40))
    [ "$cut" -gt 0 ] && truncate -s "$cut" "$partial"
  fi
  done_before=$(($(wc -l < "$partial") - 1))
  "$run" --spec="$spec" --out="$out" --threads=2 --resume > /dev/null 2>&1
  diff <(without_timing "$work/whole/episodes.csv") <(without_timing "$out/episodes.csv")
  echo "attempt $attempt: killed 3 times, cut mid-row, $done_before rows kept, resumed: identical"
done

"$sweep" --sweep="$sweep_spec" --out="$work/sweep_whole" --threads=2 > /dev/null 2>&1
for k in 1 2 3 4; do
  delay=$(awk -v r=$RANDOM 'BEGIN { printf "%.2f", 0.5 + 4 * r / 32767 }')
  kill_after "$delay" "$sweep" --sweep="$sweep_spec" --out="$work/sweep_killed" --threads=2
done
"$sweep" --sweep="$sweep_spec" --out="$work/sweep_killed" --threads=2 > /dev/null 2>&1
diff <(without_timing "$work/sweep_whole/sweep.csv") <(without_timing "$work/sweep_killed/sweep.csv")
echo "sweep: killed 4 times, resumed: identical sweep.csv"

"$train" --spec="$train_spec" --out="$work/train_whole" > /dev/null 2>&1
for k in 1 2 3; do
  delay=$(awk -v r=$RANDOM 'BEGIN { printf "%.2f", 0.8 + 2.5 * r / 32767 }')
  flag=""; [ -d "$work/train_killed" ] && flag="--resume"
  kill_after "$delay" "$train" --spec="$train_spec" --out="$work/train_killed" $flag
done
"$train" --spec="$train_spec" --out="$work/train_killed" --resume > /dev/null 2>&1
# And killed the moment its first checkpoint (update 2) is on disk, before
# the first evaluation (update 4) has flushed a row to eval.csv: the
# resumed run must still give eval.csv its header.
"$train" --spec="$train_spec" --out="$work/train_early" > /dev/null 2>&1 &
pid=$!
while kill -0 "$pid" 2> /dev/null &&
      [ ! -e "$work/train_early/checkpoints/ckpt_00000002.ckpt" ]; do
  sleep 0.01
done
kill -KILL "$pid" 2> /dev/null || true
wait "$pid" 2> /dev/null || true
"$train" --spec="$train_spec" --out="$work/train_early" --resume > /dev/null 2>&1
for f in metrics.csv eval.csv; do
  diff <(without_timing "$work/train_whole/$f") <(without_timing "$work/train_killed/$f")
  diff <(without_timing "$work/train_whole/$f") <(without_timing "$work/train_early/$f")
done
echo "training: killed 3 times, and once after its first checkpoint, resumed: identical metrics.csv and eval.csv ($(($(wc -l < "$work/train_whole/metrics.csv") - 1)) updates)"
