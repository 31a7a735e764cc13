#!/usr/bin/env python3
"""Paired comparison of two planners on the same episodes (same spec seed:
episode k of a world is the same trial for every planner), per cell.

  python3 tools/paired_outcomes.py A_EPISODES.csv:PLANNER_A B_EPISODES.csv:PLANNER_B [--episodes=N]

Both files are episodes.csv of runs with the same seed (they may be one
file). Per map x agents cell, over the episodes both have: successes of
each, the episodes only A / only B succeeded in, collisions of each, and
the two-sided exact McNemar p-value of the discordant pairs (how likely a
split at least this uneven is if neither is better). --episodes: only
episodes < N.
"""
import csv
import math
import sys


def load(arg, limit):
    path, planner = arg.rsplit(":", 1)
    rows = {}
    for r in csv.DictReader(open(path)):
        if r["planner"] != planner or (limit and int(r["episode"]) >= limit):
            continue
        rows[(r["map"], int(r["agents"]), int(r["world_index"]), int(r["episode"]))] = r
    if not rows:
        sys.exit(f"error: {path}: no episodes of planner '{planner}'")
    return planner, rows


def mcnemar_p(b, c):
    """Two-sided exact binomial test of b vs c discordant pairs."""
    n = b + c
    if n == 0:
        return 1.0
    k = min(b, c)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    limit = next((int(a.split("=")[1]) for a in sys.argv[1:] if a.startswith("--episodes=")), 0)
    if len(args) != 2:
        sys.exit(__doc__)
    name_a, a = load(args[0], limit)
    name_b, b = load(args[1], limit)
    common = sorted(set(a) & set(b))
    for key in common:
        if a[key]["seed"] != b[key]["seed"]:
            sys.exit(f"error: episode {key} has seed {a[key]['seed']} in A and "
                     f"{b[key]['seed']} in B: not the same trials")
    cells = list(dict.fromkeys((k[0], k[1]) for k in common))
    print(f"| map | agents | episodes | {name_a} success | {name_b} success | only {name_a} | "
          f"only {name_b} | {name_a} coll/ep | {name_b} coll/ep | McNemar p |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for m, ag in cells:
        keys = [k for k in common if (k[0], k[1]) == (m, ag)]
        sa = [a[k]["outcome"] == "success" for k in keys]
        sb = [b[k]["outcome"] == "success" for k in keys]
        only_a = sum(x and not y for x, y in zip(sa, sb))
        only_b = sum(y and not x for x, y in zip(sa, sb))
        ca = sum(int(a[k]["collisions"]) for k in keys) / len(keys)
        cb = sum(int(b[k]["collisions"]) for k in keys) / len(keys)
        print(f"| {m} | {ag} | {len(keys)} | {sum(sa) / len(keys):.3f} | {sum(sb) / len(keys):.3f} | "
              f"{only_a} | {only_b} | {ca:.3f} | {cb:.3f} | {mcnemar_p(only_a, only_b):.2f} |")


if __name__ == "__main__":
    main()
