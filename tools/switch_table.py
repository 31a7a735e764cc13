#!/usr/bin/env python3
"""Markdown tables of a run's summary.csv for the README: success (95% Wilson
interval) and collisions per episode per planner and cell, with the
original's numbers (data/arena_eval/reference_results.csv) where they exist.

  python3 tools/switch_table.py results/aio/summary.csv [planner ...] [--digits=3] [--orig=aio_learned,aio_rule]

--digits: decimals of the success rates and their intervals (default 2).
--orig: the original's planners to show beside ours (default its learned
and rule switches; any of aio_learned, aio_rule, teb, mpc, dwa, drl, rlca;
--orig= for none).
--tables: which tables, of success, collisions, time (mean travel time of
the successful episodes, as the original reports it), usage (default
success,collisions,usage).
"""
import csv
import sys


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    digits = next((int(a.split("=")[1]) for a in sys.argv[1:] if a.startswith("--digits=")), 2)
    orig = next(([o for o in a.split("=")[1].split(",") if o]
                 for a in sys.argv[1:] if a.startswith("--orig=")),
                ["aio_learned", "aio_rule"])
    tables = next((a.split("=")[1].split(",") for a in sys.argv[1:] if a.startswith("--tables=")),
                  ["success", "collisions", "usage"])
    names = {"aio_learned": "learned", "aio_rule": "rule"}
    summary = list(csv.DictReader(open(args[0])))
    planners = args[1:] or list(dict.fromkeys(r["planner"] for r in summary))
    ref = {}
    for r in csv.DictReader(open("data/arena_eval/reference_results.csv")):
        ref[(r["map"], r["agents"], r["planner"])] = r
    cells = list(dict.fromkeys((r["map"], r["agents"]) for r in summary))
    rows = {(r["map"], r["agents"], r["planner"]): r for r in summary}
    known = {"success": ("success_rate", "Success (95% interval) [episodes]"),
             "collisions": ("collisions_per_episode", "Collisions per episode"),
             "time": ("travel_time_s", "Travel time of the successful episodes (s)"),
             "usage": ("planner_usage", "Usage shares")}
    for table in tables:
        if table not in known:
            sys.exit(f"--tables: unknown table {table!r} (one of {', '.join(known)})")
    for metric, title in (known[t] for t in tables):
        print(f"{title}, ours:\n")
        print("| map | agents | " + " | ".join(planners) + "".join(
            f" | orig. {names.get(o, o.upper())}" for o in orig) + " |")
        print("|---|---|" + "---|" * (len(planners) + len(orig)))
        for m, a in cells:
            out = []
            for p in planners:
                r = rows.get((m, a, p))
                if r is None:
                    out.append("")
                elif metric == "success_rate":
                    out.append(f"{float(r[metric]):.{digits}f} ({float(r['success_rate_lo']):.{digits}f}"
                               f"–{float(r['success_rate_hi']):.{digits}f}) [{r['episodes']}]")
                elif metric == "planner_usage":
                    out.append(r[metric].replace(";", " "))
                elif metric == "travel_time_s":
                    out.append(f"{float(r[metric]):.1f}")
                else:
                    out.append(f"{float(r[metric]):.3f}")
            col = "share_drl" if metric == "planner_usage" else metric
            fmt = (lambda v: f"drl:{float(v):.2f}") if metric == "planner_usage" else (
                (lambda v: f"{float(v):.1f}") if metric == "travel_time_s" else (
                    lambda v: f"{float(v):.2f}"))
            for o in orig:
                # The original's rule switch is reported per map type only.
                r = ref.get((m, "" if o == "aio_rule" else a, o))
                out.append(fmt(r[col]) if r and r.get(col) else "")
            print(f"| {m.replace('eval_', '')} | {a} | " + " | ".join(out) + " |")
        print()


if __name__ == "__main__":
    main()
