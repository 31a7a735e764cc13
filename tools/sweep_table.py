#!/usr/bin/env python3
"""Markdown tables of a sweep's sweep.csv for the README: per planner and
point, the success rate and collisions per episode averaged over the cells
(map x agents), with the range over the cells.

  python3 tools/sweep_table.py results/pedestrian_speed/sweep.csv [AXIS]

AXIS (default: the first axis column) labels the table's columns.
"""
import csv
import sys


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    columns = list(rows[0].keys())
    axis = sys.argv[2] if len(sys.argv) > 2 else columns[1]
    points = list(dict.fromkeys(r["point"] for r in rows))
    label = {r["point"]: r[axis] for r in rows}
    planners = list(dict.fromkeys(r["planner"] for r in rows))
    n = len([r for r in rows if r["point"] == points[0] and r["planner"] == planners[0]])
    print(f"Success / collisions per episode, mean over the {n} cells (lowest cell's "
          f"success), by {axis}:\n")
    print("| planner | " + " | ".join(label[p] for p in points) + " |")
    print("|---|" + "---|" * len(points))
    for planner in planners:
        cells = []
        for p in points:
            v = [r for r in rows if r["point"] == p and r["planner"] == planner]
            if not v:
                cells.append("–")
                continue
            s = sum(float(r["success_rate"]) for r in v) / len(v)
            c = sum(float(r["collisions_per_episode"]) for r in v) / len(v)
            lo = min(float(r["success_rate"]) for r in v)
            cells.append(f"{s:.2f} / {c:.2f} ({lo:.2f})")
        print(f"| {planner} | " + " | ".join(cells) + " |")
    print()
    for metric, title in (("success_rate", "Success rate"),
                          ("collisions_per_episode", "Collisions per episode")):
        n = len([r for r in rows if r["point"] == points[0] and r["planner"] == planners[0]])
        print(f"{title}: mean over the {n} cells (lowest–highest cell), by {axis}:\n")
        print("| planner | " + " | ".join(label[p] for p in points) + " |")
        print("|---|" + "---|" * len(points))
        for planner in planners:
            cells = []
            for p in points:
                v = [float(r[metric]) for r in rows if r["point"] == p and r["planner"] == planner]
                cells.append(f"{sum(v) / len(v):.2f} ({min(v):.2f}–{max(v):.2f})" if v else "–")
            print(f"| {planner} | " + " | ".join(cells) + " |")
        print()


if __name__ == "__main__":
    main()
