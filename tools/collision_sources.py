#!/usr/bin/env python3
"""What the robot collided with: walls or people, from recorded trajectories.

    python3 tools/collision_sources.py [--people] RUN_DIR [RUN_DIR ...]

RUN_DIR is a run folder written with `//experiments:run -- --trajectories=N`
(its trajectories/ holds <planner>_w<i>_<world>_<agents>_e<k>.csv and the
matching *_agents.csv). A collision onset is a step at which the episode's
collision count goes up after a step without one; it is put down to the
nearest thing at that step: the person whose surface is nearest the robot's
centre, or a wall when the nearest scan return (min_range_m) is nearer than
every person (by more than 0.02 m, the scan's cell). Prints, per planner and
world (and over all worlds), the episodes, the collision onsets and how many
were walls / people; with several runs, planners are named <planner>@<run>.

With --people, also one line per collision onset with a person: when, who,
their speed and where they came from (bearing off the robot's heading, 0 =
ahead, 180 = behind), the robot's speed, and how far from where they were a
constant-velocity prediction made 1, 2 and 3 s before put them (metres: a
small number is someone walking straight, a large one someone who turned),
and a table per planner and world of how those onsets came about (shares):
the person from behind (bearing beyond +-120 deg), the robot driving ahead
(v > 0.2 m/s), and the person off where a constant-velocity prediction made
2 s before put them by more than 0.5 m (turned, or started walking, within
2 s of the contact).
"""

import collections
import csv
import glob
import math
import os
import re
import sys

NAME = re.compile(r"^(?P<planner>.+)_w(?P<world_index>\d+)_(?P<world>.+)_(?P<agents>\d+)_e(?P<episode>\d+)\.csv$")


def _onsets(path):
    """Yields (step, people, nearest, is_wall) for each collision onset of one
    episode's trajectory: the step's row, the people then ({agent: row} by
    0.1 s tick), the agent whose surface is nearest the robot's centre (None
    when nobody is about) and whether the onset is put down to a wall."""
    with open(path) as f:
        steps = list(csv.DictReader(f))
    at = collections.defaultdict(dict)  # 0.1 s tick -> agent -> row
    with open(path[: -len(".csv")] + "_agents.csv") as f:
        for row in csv.DictReader(f):
            at[_tick(row["time_s"])][row["agent"]] = row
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
        people = at.get(_tick(step["time_s"]), {})

        def surface(k):
            a = people[k]
            return math.hypot(float(a["x_m"]) - x, float(a["y_m"]) - y) - float(a["radius_m"])

        nearest = min(people, key=surface, default=None)
        gap = surface(nearest) if nearest is not None else math.inf
        yield step, at, nearest, float(step["min_range_m"]) < gap - 0.02


def _tick(time_s):
    return round(float(time_s) * 10)


def onsets(path):
    """(wall, people) collision onsets of one episode's trajectory."""
    walls = [is_wall for _, _, _, is_wall in _onsets(path)]
    return sum(walls), len(walls) - sum(walls)


def person_onsets(path):
    """One dict per collision onset with a person in one episode's trajectory."""
    out = []
    for step, at, who, is_wall in _onsets(path):
        if is_wall:
            continue
        tick = _tick(step["time_s"])
        p = at[tick][who]
        x, y, yaw = float(step["x_m"]), float(step["y_m"]), float(step["yaw_rad"])
        px, py = float(p["x_m"]), float(p["y_m"])
        bearing = math.degrees(math.atan2(py - y, px - x) - yaw)
        errors = []
        for back in (1, 2, 3):
            b = at.get(tick - 10 * back, {}).get(who)
            errors.append(math.nan if b is None else math.hypot(
                float(b["x_m"]) + float(b["vx_mps"]) * back - px,
                float(b["y_m"]) + float(b["vy_mps"]) * back - py))
        out.append({"time_s": float(step["time_s"]), "agent": who,
                    "speed_mps": math.hypot(float(p["vx_mps"]), float(p["vy_mps"])),
                    "bearing_deg": (bearing + 180.0) % 360.0 - 180.0,
                    "robot_v_mps": float(step["v_mps"]), "cv_error_m": errors})
    return out


def anatomy(person_rows):
    """Shares of the onsets (person_onsets rows): from behind, the robot
    driving ahead, off the 2 s constant-velocity prediction by > 0.5 m (a
    missing record 2 s before counts as off: the episode had just begun)."""
    n = len(person_rows)
    if n == 0:
        return 0, math.nan, math.nan, math.nan
    behind = sum(abs(o["bearing_deg"]) > 120.0 for o in person_rows)
    driving = sum(o["robot_v_mps"] > 0.2 for o in person_rows)
    off = sum(not (o["cv_error_m"][1] <= 0.5) for o in person_rows)
    return n, behind / n, driving / n, off / n


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    detail = "--people" in argv
    argv = [a for a in argv if a != "--people"]
    table = collections.OrderedDict()
    lines = []
    kinds = collections.OrderedDict()  # (planner, world) -> person onsets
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
            if detail:
                found = person_onsets(path)
                kinds.setdefault((planner, m["world"]), []).extend(found)
                for o in found:
                    lines.append(
                        f"| {planner} | {m['world']} {m['agents']} | {int(m['episode'])} | "
                        f"{o['time_s']:.1f} | {o['agent']} | {o['speed_mps']:.2f} | "
                        f"{o['bearing_deg']:.0f} | {o['robot_v_mps']:.2f} | "
                        + " / ".join(f"{e:.2f}" for e in o["cv_error_m"]) + " |")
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
    if detail:
        print()
        print("| planner | world | episode | time (s) | person | speed (m/s) | bearing (deg) "
              "| robot v (m/s) | constant-velocity error from 1 / 2 / 3 s before (m) |")
        print("|---|---|---|---|---|---|---|---|---|")
        print("\n".join(lines))
        print()
        print("| planner | world | onsets with people | from behind | robot driving ahead "
              "| off the 2 s constant-velocity prediction by > 0.5 m |")
        print("|---|---|---|---|---|---|")
        for (planner, world), found in kinds.items():
            n, behind, driving, off = anatomy(found)
            print(f"| {planner} | {world} | {n} | {behind:.2f} | {driving:.2f} | {off:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
