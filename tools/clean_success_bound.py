#!/usr/bin/env python3
"""How often a clean success is possible at all where the people ignore the robot.

People who ignore the robot (force_factor_robot 0) walk the same way whatever
the robot does, so one recording of an episode's pedestrians (a run with
--trajectories) fixes its whole future. This tool asks, for every recorded
episode of a world whose people ignore the robot: is there any way from the
start to the goal, within the episode's time limit, that never comes within
the collision range of a wall or a person? It searches all ways at once (the
set of places the robot can be at each 0.1 s, grown by the robot's top speed
and cut by the walls and by the people where they are at that moment) for a
robot that

  * knows where every person will be (perfect prediction),
  * moves in any direction at up to --speed (no heading, no acceleration
    limit: a differential drive robot can only do less), along an
    octagon-shaped step pattern (0.3 m/s along the axes, up to 6-12 % more
    off them).

So the share of episodes with such a way is an upper bound on the clean
success of any planner in that world; where it is low, the target is out of
reach for the scene, not for the planners.

The recording must cover the time limit: record with a robot that never
arrives (e.g. the spec with `episode { goal_radius_m: 0.01 }`, any planner),
so that every episode times out. Episodes that ended sooner are searched
only up to their end (counted "short" when no way is found by then).

  /usr/bin/python3 tools/clean_success_bound.py RUN [--worlds=door_090,door_100]
      [--speed=0.3] [--clearance=0.355] [--goal_radius=0.5] [--csv=FILE]

RUN holds spec.textproto, episodes.csv and trajectories/. Prints a markdown
table per world: episodes, ways found, the bound with its 95 % Wilson
interval, and the earliest arrival of the clean ways (median). Needs numpy
(python3-numpy, with python3-matplotlib from tools/setup.sh).
"""

import argparse
import csv
import glob
import json
import math
import os
import re
import sys

import numpy as np

STEP_S = 0.1  # the recordings' step
CELL_M = 0.05  # the search's cells (coarser maps are split into these)
# Of every 5 steps (0.5 s) the robot moves one cell on 3: 0.15 m per 0.5 s
# = 0.3 m/s along the axes at 0.05 m cells; scaled for other speeds below.
FOUR = [(1, 0), (-1, 0), (0, 1), (0, -1)]
EIGHT = FOUR + [(1, 1), (1, -1), (-1, 1), (-1, -1)]


def dilate(mask, offsets):
    """mask grown by each (dx, dy) of offsets (cells; nothing wraps round)."""
    out = mask.copy()
    h, w = mask.shape
    for dx, dy in offsets:
        ys = slice(max(0, dy), h + min(0, dy))
        yd = slice(max(0, -dy), h + min(0, -dy))
        xs = slice(max(0, dx), w + min(0, dx))
        xd = slice(max(0, -dx), w + min(0, -dx))
        out[ys, xs] |= mask[yd, xd]
    return out


def near_walls(occupied, res, clearance):
    """Cells whose centre is within `clearance` of a wall cell's edge."""
    reach = clearance + res / 2.0  # centre to the wall cell's centre
    n = int(math.ceil(reach / res))
    disc = [(dx, dy) for dx in range(-n, n + 1) for dy in range(-n, n + 1)
            if (dx or dy) and math.hypot(dx, dy) * res <= reach]
    return dilate(occupied, disc)


def parse_spec_worlds(spec_text):
    """[(name, json_path, force_factor_robot)], one per `worlds` block in the
    spec's order (a world's index in the trajectory file names); json_path
    None for a world that is not an arena scenario."""
    worlds = []
    for m in re.finditer(r'(?m)^\s*worlds\s*\{', spec_text):
        depth, end = 0, m.end() - 1
        for end in range(m.end() - 1, len(spec_text)):
            depth += {"{": 1, "}": -1}.get(spec_text[end], 0)
            if depth == 0:
                break
        body = spec_text[m.end():end]
        name = re.search(r'^\s*name:\s*"([^"]+)"', body, re.M)
        path = re.search(r'json_path:\s*"([^"]+)"', body)
        force = re.search(r'force_factor_robot:\s*([-0-9.eE]+)', body)
        worlds.append((name.group(1) if name else "",
                       path.group(1) if path else None,
                       float(force.group(1)) if force else 0.0))
    return worlds


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    # P5 header: magic, width, height, maxval, with comments.
    tokens, pos = [], 0
    while len(tokens) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            while data[pos:pos + 1] not in (b"\n", b""):
                pos += 1
            continue
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        tokens.append(data[start:pos])
    if tokens[0] != b"P5":
        sys.exit("%s: not a binary PGM (P5)" % path)
    width, height, maxval = int(tokens[1]), int(tokens[2]), int(tokens[3])
    pixels = np.frombuffer(data[pos + 1:pos + 1 + width * height], dtype=np.uint8)
    return pixels.reshape(height, width).astype(float) / maxval


def load_map(root, json_path):
    """(occupied[y, x] with y up, resolution, origin_x, origin_y)."""
    with open(os.path.join(root, json_path)) as f:
        scenario = json.load(f)
    yaml_path = os.path.join(root, scenario["map_path"])
    if not os.path.exists(yaml_path):
        # The arena files name a map on their authors' machine; as the C++
        # loader (formats/arena_scenario.h), the file's stem without
        # "_obsNN" names a folder of <json dir>/../maps holding map.yaml.
        stem = re.sub(r"_obs\d+$", "", os.path.splitext(os.path.basename(json_path))[0])
        yaml_path = os.path.join(root, os.path.dirname(json_path), "..", "maps", stem, "map.yaml")
    fields = {}
    with open(yaml_path) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if ":" in line:
                key, value = line.split(":", 1)
                fields[key.strip()] = value.strip()
    image_path = os.path.join(os.path.dirname(yaml_path), fields["image"])
    if image_path.lower().endswith(".png"):
        import matplotlib.image  # the arena maps; python3-matplotlib
        image = matplotlib.image.imread(image_path).astype(float)
        if image.ndim == 3:
            image = image[:, :, :3].mean(axis=2)
    else:
        image = read_pgm(image_path)
    occupancy = image if int(fields.get("negate", "0")) else 1.0 - image
    occupied = occupancy > float(fields.get("occupied_thresh", "0.65"))
    origin = [float(v) for v in fields["origin"].strip("[]").split(",")]
    res = float(fields["resolution"])
    # The search moves the robot a cell at a time: a coarse map (the arena
    # maps' 0.3 m) is split into CELL_M cells, each pixel a block of them.
    factor = int(round(res / CELL_M))
    if factor > 1:
        occupied = np.kron(occupied, np.ones((factor, factor), dtype=bool))
        res /= factor
    return np.flipud(occupied), res, origin[0], origin[1]


def episode_rows(run):
    rows = {}
    with open(os.path.join(run, "episodes.csv")) as f:
        for r in csv.DictReader(f):
            rows[(r["planner"], int(r["world_index"]), int(r["episode"]))] = r
    return rows


def load_agents(path):
    by_step = {}
    with open(path) as f:
        for a in csv.DictReader(f):
            k = int(round(float(a["time_s"]) / STEP_S))
            by_step.setdefault(k, []).append(
                (float(a["x_m"]), float(a["y_m"]), float(a["radius_m"])))
    return by_step


def search(occupied, res, ox, oy, start, goal, agents, limit_s, speed, clearance,
           goal_radius):
    """Earliest time (s) a clean way reaches the goal, or None."""
    h, w = occupied.shape
    free = ~near_walls(occupied, res, clearance)
    xs = ox + (np.arange(w) + 0.5) * res
    ys = oy + (np.arange(h) + 0.5) * res
    gx, gy = np.meshgrid(xs, ys)
    at_goal = (gx - goal[0]) ** 2 + (gy - goal[1]) ** 2 <= goal_radius ** 2
    reach = np.zeros((h, w), dtype=bool)
    cx = int((start[0] - ox) / res)
    cy = int((start[1] - oy) / res)
    if not (0 <= cx < w and 0 <= cy < h):
        return None
    reach[cy, cx] = True
    # Cells per step: 3 moves in 5 steps at 0.3 m/s and 0.05 m cells.
    moves_per_step = speed * STEP_S / res
    credit, move_index = 0.0, 0
    steps = int(round(limit_s / STEP_S))
    for k in range(1, steps + 1):
        credit += moves_per_step
        if credit >= 1.0 - 1e-9:
            credit -= 1.0
            reach = dilate(reach, EIGHT if move_index % 2 == 0 else FOUR)
            move_index += 1
        mask = free.copy()
        for (px, py, pr) in agents.get(k, ()):
            reach_m = pr + clearance
            x0 = max(0, int((px - reach_m - ox) / res))
            x1 = min(w, int((px + reach_m - ox) / res) + 2)
            y0 = max(0, int((py - reach_m - oy) / res))
            y1 = min(h, int((py + reach_m - oy) / res) + 2)
            if x0 >= x1 or y0 >= y1:
                continue
            near = ((gx[y0:y1, x0:x1] - px) ** 2 + (gy[y0:y1, x0:x1] - py) ** 2
                    < reach_m ** 2)
            mask[y0:y1, x0:x1] &= ~near
        reach &= mask
        if not reach.any():
            return None
        if (reach & at_goal).any():
            return k * STEP_S
    return None


def wilson(k, n, z=1.96):
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - half), min(1.0, c + half))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--root", default=".", help="workspace root (maps, scenarios)")
    ap.add_argument("--worlds", default="", help="only these worlds (comma-separated)")
    ap.add_argument("--speed", type=float, default=0.3, help="top speed (m/s)")
    ap.add_argument("--clearance", type=float, default=0.355,
                    help="collision range from the robot's centre (m)")
    ap.add_argument("--goal_radius", type=float, default=0.5)
    ap.add_argument("--csv", default="", help="also write one row per episode here")
    args = ap.parse_args()

    with open(os.path.join(args.run, "spec.textproto")) as f:
        worlds = parse_spec_worlds(f.read())
    rows = episode_rows(args.run)
    wanted = set(w for w in args.worlds.split(",") if w)
    pattern = re.compile(r"(.+)_w(\d+)_(.+)_(\d+)_e(\d+)\.csv$")
    files = sorted(f for f in glob.glob(os.path.join(args.run, "trajectories", "*.csv"))
                   if not f.endswith("_agents.csv"))
    maps, results = {}, []
    names = [w[0] for w in worlds]

    def label(world, agents):
        # Worlds of one name (the arena cells) are told apart by their agents.
        return world if names.count(world) == 1 else "%s %s agents" % (world, agents)

    for path in files:
        m = pattern.match(os.path.basename(path))
        if not m:
            continue
        planner, index, world, episode = m.group(1), int(m.group(2)), m.group(3), int(m.group(5))
        if (wanted and world not in wanted) or index >= len(worlds):
            continue
        _, json_path, force = worlds[index]
        if force > 0 or json_path is None:
            continue  # people who avoid the robot: their future depends on it
        row = rows.get((planner, index, episode))
        if row is None:
            continue
        if json_path not in maps:
            maps[json_path] = load_map(args.root, json_path)
        occupied, res, ox, oy = maps[json_path]
        agents = load_agents(path[:-4] + "_agents.csv")
        limit = float(row["travel_time_s"])
        found = search(occupied, res, ox, oy,
                       (float(row["start_x_m"]), float(row["start_y_m"])),
                       (float(row["goal_x_m"]), float(row["goal_y_m"])),
                       agents, limit, args.speed, args.clearance, args.goal_radius)
        full = row["outcome"] == "timeout"
        results.append((label(world, m.group(4)), index, episode, found, full, limit))
        print("%s e%03d: %s" % (results[-1][0], episode,
                                "clean way, arrives %.1f s" % found if found is not None
                                else ("no clean way in %.0f s" % limit if full
                                      else "none by the recording's end (%.0f s)" % limit)),
              file=sys.stderr)

    print("| world | episodes | clean way | bound [95% CI] | short recordings | median arrival (s) |")
    print("|---|---|---|---|---|---|")
    for world in sorted({r[0] for r in results}, key=lambda w: min(r[1] for r in results if r[0] == w)):
        mine = [r for r in results if r[0] == world]
        n = len(mine)
        k = sum(1 for r in mine if r[3] is not None)
        short = sum(1 for r in mine if r[3] is None and not r[4])
        lo, hi = wilson(k, n)
        times = sorted(r[3] for r in mine if r[3] is not None)
        median = times[len(times) // 2] if times else float("nan")
        print("| %s | %d | %d | %.2f [%.2f, %.2f] | %d | %.1f |" % (
            world, n, k, k / n if n else float("nan"), lo, hi, short, median))
    if args.csv:
        tmp = args.csv + ".tmp"
        with open(tmp, "w") as f:
            f.write("world,episode,clean_way,arrival_s,recorded_s,full_recording\n")
            for world, _, episode, found, full, limit in results:
                f.write("%s,%d,%d,%s,%.1f,%d\n" % (world, episode, found is not None,
                                                  "%.1f" % found if found is not None else "",
                                                  limit, full))
        os.replace(tmp, args.csv)


if __name__ == "__main__":
    main()
