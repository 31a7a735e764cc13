#!/usr/bin/env python3
"""Markdown tables of a stress run's summary.csv (experiments/specs/stress.textproto):
one row per scene, one column per planner, each scene in its two modes
(people ignoring the robot / avoiding it: worlds <scene> and <scene>_avoid).

  python3 tools/stress_table.py results/stress/summary.csv            # clean success, for the README
  python3 tools/stress_table.py results/stress/summary.csv --full     # success, clean, collisions, time
  python3 tools/stress_table.py A/summary.csv B/summary.csv --planners=teb_narrow,aio_rule_safe

Several summaries: a (planner, world) row of a later file replaces the same
row of an earlier one (rows re-run into another folder). --planners: these
columns, in this order (default: every planner, in the files' order).

Clean success = the goal reached with no collision on the way.
"""
import csv
import sys


def main():
    paths = [a for a in sys.argv[1:] if not a.startswith("--")]
    if not paths:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    full = "--full" in sys.argv
    rows = []
    for path in paths:
        with open(path) as f:
            rows += list(csv.DictReader(f))
    cell = {(r["planner"], r["map"]): r for r in rows}  # later files win
    planners = list(dict.fromkeys(r["planner"] for r in rows))
    for a in sys.argv[1:]:
        if a.startswith("--planners="):
            planners = a[len("--planners="):].split(",")
            missing = [p for p in planners if not any(k[0] == p for k in cell)]
            if missing:
                print(f"--planners: no rows for {', '.join(missing)} in {', '.join(paths)}",
                      file=sys.stderr)
                return 1
    scenes = [m for m in dict.fromkeys(r["map"] for r in rows) if not m.endswith("_avoid")]
    eps = sorted({int(r["episodes"]) for (p, _), r in cell.items() if p in planners})
    print(f"Episodes per cell: {eps[0]}" + (f"-{eps[-1]}" if len(eps) > 1 else "") + "\n")
    if not full:
        print("Clean success, people ignoring the robot / avoiding it:\n")
        print("| scene | " + " | ".join(planners) + " |")
        print("|---|" + "---|" * len(planners))
        for s in scenes:
            out = []
            for p in planners:
                a, b = cell.get((p, s)), cell.get((p, s + "_avoid"))
                f = lambda r: "%.2f" % float(r["clean_success_rate"]) if r else "–"
                out.append(f"{f(a)} / {f(b)}")
            print(f"| {s} | " + " | ".join(out) + " |")
        return 0
    print("| scene | mode | planner | episodes | success | clean success (95%) | collisions/episode | time of successes (s) | timeouts |")
    print("|---|---|---|---|---|---|---|---|---|")
    for s in scenes:
        for mode, m in (("ignoring", s), ("avoiding", s + "_avoid")):
            for p in planners:
                r = cell.get((p, m))
                if not r:
                    continue
                # No success: no time of successes to show.
                time = "%.1f" % float(r["travel_time_s"]) if float(r["success_rate"]) > 0 else "–"
                print("| %s | %s | %s | %s | %.2f | %.2f (%.2f–%.2f) | %.2f | %s | %.2f |" % (
                    s, mode, p, r["episodes"], float(r["success_rate"]), float(r["clean_success_rate"]),
                    float(r["clean_success_rate_lo"]), float(r["clean_success_rate_hi"]),
                    float(r["collisions_per_episode"]), time, float(r["timeout_rate"])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
