#!/usr/bin/env bash
# Soak: runs experiments/specs/soak.textproto (10,000 episodes of cheap
# planners) and samples the runner's resident memory every second into
# OUT/rss.csv (seconds, episodes done, RSS in MiB), then prints the growth
# after the first 10% of the episodes and plots OUT/rss.png.
#   tools/soak.sh [OUT]          (default results/soak)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/soak}
bazel build //experiments:run
mkdir -p "$out"
rm -f "$out/episodes.partial.csv"
bazel-bin/experiments/run --spec=experiments/specs/soak.textproto --out="$out" \
  --threads=2 > "$out/run.log" 2>&1 &
pid=$!
echo "seconds,episodes,rss_mib" > "$out/rss.csv"
start=$(date +%s)
while kill -0 "$pid" 2> /dev/null; do
  rss=$(awk '/^VmRSS/ {print $2}' "/proc/$pid/status" 2> /dev/null || true)
  done_rows=0
  [ -f "$out/episodes.partial.csv" ] && done_rows=$(($(wc -l < "$out/episodes.partial.csv") - 1))
  [ -n "$rss" ] && echo "$(($(date +%s) - start)),$done_rows,$(awk -v k="$rss" 'BEGIN {printf "%.1f", k / 1024}')" >> "$out/rss.csv"
  sleep 1
done
wait "$pid"
/usr/bin/python3 - "$out" <<'PY'
import csv, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
rows = [r for r in csv.DictReader(open(os.path.join(out, "rss.csv"))) if int(r["episodes"]) > 0]
total = sum(1 for _ in open(os.path.join(out, "episodes.csv"))) - 1
after10 = next(float(r["rss_mib"]) for r in rows if int(r["episodes"]) >= total / 10)
peak = max(float(r["rss_mib"]) for r in rows)
last = float(rows[-1]["rss_mib"])
print(f"soak: {total} episodes; RSS after 10%: {after10:.1f} MiB, at the end: {last:.1f} MiB, "
      f"peak {peak:.1f} MiB; growth after 10%: {last - after10:+.1f} MiB")
fig, ax = plt.subplots(figsize=(6, 3))
ax.plot([int(r["episodes"]) for r in rows], [float(r["rss_mib"]) for r in rows])
ax.set_xlabel("episodes finished")
ax.set_ylabel("resident memory (MiB)")
ax.set_ylim(0, peak * 1.2)
ax.grid(alpha=0.3)
ax.set_title(f"soak: {total} episodes (straight_line + dwa), //experiments:run", fontsize=9)
fig.tight_layout()
fig.savefig(os.path.join(out, "rss.png"), dpi=120)
PY
