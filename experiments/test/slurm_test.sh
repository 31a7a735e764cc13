#!/usr/bin/env bash
# The Slurm launcher against a real single-node cluster (munged, slurmctld,
# slurmd from Debian's slurm-wlm and munge, started and stopped here): a
# 4-shard experiment and a 3-point sweep go through //experiments:slurm, run
# as array jobs with a merge job after them, and the merged summary equals
# the single-machine run's (timing columns aside). Only what this test
# started is stopped.
set -euo pipefail

if [ "$(id -u)" -ne 0 ]; then
  echo "slurm_test needs root (it starts slurmctld/slurmd/munged)" >&2
  exit 1
fi
for tool in sbatch squeue slurmctld slurmd munged; do
  command -v $tool > /dev/null || { echo "missing $tool: run tools/setup.sh" >&2; exit 1; }
done

work="$TEST_TMPDIR"
# munge's socket path must be short: not under the (long) test tmpdir.
export AIO_SLURM_DIR
AIO_SLURM_DIR=$(mktemp -d /tmp/aio-slurm-test.XXXXXX)
export AIO_SLURM_PORT=$((20000 + RANDOM % 20000))
cluster=tools/slurm/local_cluster.sh
cleanup() {
  "$cluster" stop || true
  rm -rf "$AIO_SLURM_DIR"
}
trap cleanup EXIT
eval "$("$cluster" start)"

# Timing columns (wall clock) differ between any two runs.
without_timing() {
  /usr/bin/python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
keep = [i for i, c in enumerate(rows[0]) if "_ms_" not in c]
for r in rows:
    print(",".join(r[i] for i in keep))
PY
}

spec=experiments/test/testdata/slurm_tiny.textproto
experiments/run --spec="$spec" --out="$work/single" --threads=1 > /dev/null 2>&1
experiments/slurm --spec="$spec" --out="$work/cluster" --shards=4 --wait --wait_timeout_s=300
for i in 0 1 2 3; do
  test "$(cat "$work/cluster/slurm/status/task-$i")" = 0
done
diff <(without_timing "$work/single/summary.csv") <(without_timing "$work/cluster/summary.csv")
test "$(wc -l < "$work/cluster/episodes.csv")" = "$(wc -l < "$work/single/episodes.csv")"
test -s "$work/cluster/spec.textproto"
echo "ok: 4-shard experiment merged equal to the single-machine run"

sweep=experiments/test/testdata/slurm_tiny_sweep.textproto
experiments/sweep --sweep="$sweep" --out="$work/sweep_single" --threads=1 --quiet > /dev/null
experiments/slurm --sweep="$sweep" --out="$work/sweep_cluster" --wait --wait_timeout_s=300
diff <(without_timing "$work/sweep_single/sweep.csv") <(without_timing "$work/sweep_cluster/sweep.csv")
echo "ok: 3-point sweep merged equal to the single-machine sweep"

# --dry_run prints both scripts and submits nothing.
before=$(squeue -h | wc -l)
experiments/slurm --spec="$spec" --out="$work/dry" --shards=2 --dry_run --partition=p1 > "$work/dry.txt"
grep -q -- "--array=0-1" "$work/dry.txt"
grep -q -- "--partition=p1" "$work/dry.txt"
grep -q -- "afterok" "$work/dry.txt"
test "$(squeue -h | wc -l)" = "$before"
echo "ok: dry run"
