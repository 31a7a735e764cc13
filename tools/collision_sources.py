#!/usr/bin/env python3
"""What the robot collided with: walls or people, from recorded trajectories.

    python3 tools/collision_sources.py RUN_DIR [RUN_DIR ...]

RUN_DIR is a run folder written with `//experiments:run -- --trajectories=N`
(its trajectories/ holds <planner>_w<i>_<world>_<agents>_e<k>.csv and the
matching *_agents.csv). A collision onset is a step at which the episode's
collision count goes up after a step without one; it is put down to the
nearest thing at that step: the person whose surface is nearest the robot's
centre, or a wall when the nearest scan return (min_range_m) is nearer than
every person (by more than 0.02 m, the scan's cell). Prints, per planner and
world (and over all worlds), the episodes, the collision onsets and how many
were walls / people; with several runs, planners are named <planner>@<run>.
"""

import collections
import csv
import glob
import math
import os
import re
import sys

NAME = re.compile(r"^(?P<planner>.+)_w(?P<world_index>\d+)_(?P<world>.+)_(?P<agents>\d+)_e(?P<episode>\d+)\.csv$")


def onsets(path):
    """(wall, people) collision onsets of one episode's trajectory."""
    with open(path) as f:
        steps = list(csv.DictReader(f))
    agents = collections.defaultdict(list)
    with open(path[: -len(".csv")] + "_agents.csv") as f:
        for row in csv.DictReader(f):
            agents[row["time_s"]].append(row)
    wall = people = 0
    previous, touching = 0, False
    for step in steps:
        count = int(step["collisions"])
        new, previous = count > previous, count
        if not new:
            touching = False
            continue
        if touching:
            continue
        touching = True
        x, y = float(step["x_m"]), float(step["y_m"])
        nearest_person = min(
            (math.hypot(float(a["x_m"]) - x, float(a["y_m"]) - y) - float(a["radius_m"])
             for a in agents.get(step["time_s"], [])),
            default=math.inf)
        if float(step["min_range_m"]) < nearest_person - 0.02:
            wall += 1
        else:
            people += 1
    return wall, people


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    table = collections.OrderedDict()
    for run in argv[1:]:
        files = sorted(glob.glob(os.path.join(run, "trajectories", "*.csv")))
        files = [f for f in files if not f.endswith("_agents.csv")]
        if not files:
            print(f"{run}: no trajectories/ (run with --trajectories=N)", file=sys.stderr)
            return 1
        for path in files:
            m = NAME.match(os.path.basename(path))
            if not m:
                continue
            planner = m["planner"]
            if len(argv) > 2:  # several runs: name the run, as //experiments:compare does
                planner += "@" + os.path.basename(os.path.normpath(run))
            key = (planner, int(m["world_index"]), m["world"])
            wall, people = onsets(path)
            t = table.setdefault(key, [0, 0, 0])
            t[0] += 1
            t[1] += wall
            t[2] += people
    print("| planner | world | episodes | collision onsets | walls | people |")
    print("|---|---|---|---|---|---|")
    order = list(dict.fromkeys(k[0] for k in table))  # planners as first seen
    totals = collections.OrderedDict((p, [0, 0, 0]) for p in order)
    for key in sorted(table, key=lambda k: (order.index(k[0]), k[1])):
        planner, _, world = key
        episodes, wall, people = table[key]
        print(f"| {planner} | {world} | {episodes} | {wall + people} | {wall} | {people} |")
        for i, v in enumerate((episodes, wall, people)):
            totals[planner][i] += v
    for planner, (episodes, wall, people) in totals.items():
        print(f"| {planner} | all | {episodes} | {wall + people} | {wall} | {people} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
